//! The parser: precedence, spellings, errors, and hostile input.

use ltlteam_ltl::{parse, parse_with, Dialect, FormulaId, Node, Store, MAX_DEPTH};

fn same(a: &str, b: &str) {
    let mut s = Store::new();
    let fa = parse(&mut s, a).unwrap_or_else(|e| panic!("{a}: {e}"));
    let fb = parse(&mut s, b).unwrap_or_else(|e| panic!("{b}: {e}"));
    assert_eq!(fa, fb, "{a} vs {b}: {} vs {}", s.to_spot(fa), s.to_spot(fb));
}

#[test]
fn precedence_and_associativity_are_spots() {
    same("a | b & c", "a | (b & c)");
    same("a -> b -> c", "a -> (b -> c)");
    same("a <-> b -> c", "a <-> (b -> c)");
    same("a xor b | c", "(a xor b) | c");
    same("a | b xor c", "a | (b xor c)");
    same("a & b xor c", "(a & b) xor c");
    same("a xor b & c", "a xor (b & c)");
    same("a xor b xor c", "(a xor b) xor c");
    same("a -> b <-> c", "a -> (b <-> c)");
    same("a <-> b <-> c", "a <-> (b <-> c)");
    same("a | b -> c | d", "(a | b) -> (c | d)");
    same("a & b U c", "a & (b U c)");
    same("a U b U c", "a U (b U c)");
    same("!a U b", "(!a) U b");
    same("G a -> F b", "(G a) -> (F b)");
    same("GFa", "G(F(a))");
    same("XXp", "X(X(p))");
    same("a W b M c", "a W (b M c)");
}

fn same_ltl2ba(a: &str, b: &str) {
    let mut s = Store::new();
    let fa = parse_with(&mut s, a, Dialect::Ltl2ba).unwrap_or_else(|e| panic!("{a}: {e}"));
    let fb = parse(&mut s, b).unwrap_or_else(|e| panic!("{b}: {e}"));
    assert_eq!(fa, fb, "{a} vs {b}: {} vs {}", s.to_spot(fa), s.to_spot(fb));
}

#[test]
fn ltl2ba_reads_boolean_operators_on_one_left_associative_level() {
    same_ltl2ba("a || b && c", "(a | b) & c");
    same_ltl2ba("a && b || c", "(a & b) | c");
    same_ltl2ba("a -> b -> c", "(a -> b) -> c");
    same_ltl2ba("a -> b && c", "(a -> b) & c");
    same_ltl2ba("a <-> b -> c", "(a <-> b) -> c");
    same_ltl2ba("a U b U c", "(a U b) U c");
    same_ltl2ba("a V b U c", "(a R b) U c");
    same_ltl2ba("a && b U c", "a & (b U c)");
    same_ltl2ba("[] a -> <> b", "G a -> F b");
    same_ltl2ba("! a U b", "(!a) U b");
    // Fully parenthesised formulas read the same in both dialects.
    same_ltl2ba("(a || (b && c)) -> (d U (e U f))", "a | b & c -> d U e U f");
}

/// Spot's parser already applies a few trivial identities (`f U f = f`, and
/// likewise for `R`, `W`, `M`) and orders the operands of `xor` and `<->`;
/// ours builds what is written. Both sides of a comparison go through these
/// identities, which never merge two different groupings.
fn spot_trivial(s: &mut Store, f: FormulaId) -> FormulaId {
    let node = s.node(f).clone();
    let mut kids = Vec::new();
    node.for_each_child(|k| kids.push(k));
    let kids: Vec<FormulaId> = kids.into_iter().map(|k| spot_trivial(s, k)).collect();
    match node {
        Node::Until(..) | Node::Release(..) | Node::WeakUntil(..) | Node::StrongRelease(..)
            if kids[0] == kids[1] =>
        {
            kids[0]
        }
        Node::Xor(..) | Node::Equiv(..) => {
            let (a, b) = (kids[0].min(kids[1]), kids[0].max(kids[1]));
            s.rebuild(&node, &[a, b])
        }
        _ => s.rebuild(&node, &kids),
    }
}

/// Every row of Spot's readings of unparenthesised formulas: the text and
/// Spot's fully parenthesised reading parse to one formula.
#[test]
fn precedence_corpus_reads_as_spot_reads_it() {
    let table = include_str!("../../../testdata/formulas/precedence.tsv");
    let mut rows = 0;
    let mut wrong = Vec::new();
    for line in table.lines().skip(1) {
        let (text, reading) = line.split_once('\t').expect("two columns");
        let mut s = Store::new();
        let a = parse(&mut s, text).unwrap_or_else(|e| panic!("{text}: {e}"));
        let b = parse(&mut s, reading).unwrap_or_else(|e| panic!("{reading}: {e}"));
        let (a, b) = (spot_trivial(&mut s, a), spot_trivial(&mut s, b));
        if a != b {
            wrong.push(format!(
                "{text}\n  ours: {}\n  Spot: {}",
                s.to_spot(a),
                s.to_spot(b)
            ));
        }
        rows += 1;
    }
    assert_eq!(rows, 200);
    assert!(
        wrong.is_empty(),
        "{} rows read differently:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

#[test]
fn every_spelling_reads_the_same() {
    same("[]<> a && b || !c", "G F a & b | !c");
    same("□◇a ∧ ¬b → ○c", "G F a & !b -> X c");
    same("a /\\ b \\/ c", "a & b | c");
    same("a => b <=> c", "a -> b <-> c");
    same("a ^ b", "a xor b");
    same("~a V b", "!a R b");
    same("1 & 0 | ⊤", "true & false | true");
    same("\"my room\" U \"x\\\"y\"", "\"my room\" U \"x\\\"y\"");
}

#[test]
fn atoms_about_the_team_are_single_tokens() {
    let mut s = Store::new();
    for (text, atoms) in [
        ("F R1@q5", vec!["R1@q5"]),
        ("G G2@dock", vec!["G2@dock"]),
        (
            "G F drone@roof & F docks>=2",
            vec!["drone@roof", "docks>=2"],
        ),
        ("F ground@bays>=2 U X@y", vec!["ground@bays>=2", "X@y"]),
        ("q>=12->F a", vec!["q>=12", "a"]),
    ] {
        let f = parse(&mut s, text).unwrap_or_else(|e| panic!("{text}: {e}"));
        let names: Vec<String> = s
            .atoms_of(f)
            .iter()
            .map(|&a| s.atom_name(a).to_owned())
            .collect();
        for a in &atoms {
            assert!(names.contains(&a.to_string()), "{text}: {names:?}");
        }
        assert_eq!(names.len(), atoms.len(), "{text}: {names:?}");
    }
    // The quoted forms are the same atoms, and atoms print quoted.
    same("F R1@q5 & G \"docks>=2\"", "F \"R1@q5\" & G docks>=2");
    let f = parse(&mut s, "F R1@q5").unwrap();
    assert_eq!(s.to_spot(f), "F\"R1@q5\"");
    // Glued to an operator, the name is the robot's: FR1@q5 is one atom.
    let f = parse(&mut s, "FR1@q5").unwrap();
    assert_eq!(s.atoms_of(f).len(), 1);
    assert!(matches!(s.node(f), Node::Atom(_)));
    // Not atoms: a count with spaces or no digits, an empty place.
    let e = parse(&mut s, "q >= 2").unwrap_err();
    assert_eq!(e.column(), 3);
    assert!(e.message().contains("without spaces"), "{e}");
    assert!(parse(&mut s, "q>=").is_err());
    assert!(parse(&mut s, "R1@ & a").is_err());
}

#[test]
fn errors_point_at_the_character() {
    let mut s = Store::new();
    let e = parse(&mut s, "a & & b").unwrap_err();
    assert_eq!((e.line(), e.column()), (1, 5));
    assert!(e.to_string().contains("    ^"), "{e}");
    let e = parse(&mut s, "(a U b").unwrap_err();
    assert_eq!(e.column(), 1);
    assert!(e.message().contains("never closed"));
    let e = parse(&mut s, "a U b)").unwrap_err();
    assert_eq!(e.column(), 6);
    let e = parse(&mut s, "Abc").unwrap_err();
    assert!(e.message().contains("lowercase"), "{e}");
    let e = parse(&mut s, "a & 12").unwrap_err();
    assert!(e.message().contains("quote"), "{e}");
    let e = parse(&mut s, "").unwrap_err();
    assert!(e.message().contains("empty"));
    let e = parse(&mut s, "a $ b").unwrap_err();
    assert_eq!(e.column(), 3);
    let e = parse(&mut s, "\"open").unwrap_err();
    assert!(e.message().contains("never closed"));
}

#[test]
fn a_million_parentheses_are_fine() {
    let n = 1_000_000;
    let text = format!("{}a{}", "(".repeat(n), ")".repeat(n));
    let mut s = Store::new();
    let f = parse(&mut s, &text).unwrap();
    assert_eq!(s.to_spot(f), "a");
    let unclosed = format!("{}a", "(".repeat(n));
    assert!(parse(&mut s, &unclosed).is_err());
}

#[test]
fn deep_operator_nesting_is_refused_cleanly() {
    let mut s = Store::new();
    // As docs/formulas.md says: at most MAX_DEPTH levels of operators.
    let ok = format!("{}a", "X".repeat(MAX_DEPTH as usize));
    assert!(parse(&mut s, &ok).is_ok());
    let over = format!("{}a", "X".repeat(MAX_DEPTH as usize + 1));
    assert!(parse(&mut s, &over).is_err());
    let deep = format!("{}a", "!X".repeat(1_000_000));
    let e = parse(&mut s, &deep).unwrap_err();
    assert!(e.message().contains("nests operators"), "{e}");
    let chain = vec!["a"; 200_000].join(" U ");
    assert!(parse(&mut s, &chain).is_err());
}

#[test]
fn huge_flat_input_is_linear() {
    // 40 MB of conjunctions: one n-ary node.
    let text = vec!["a"; 10_000_000].join(" & ");
    let mut s = Store::new();
    let f = parse(&mut s, &text).unwrap();
    assert_eq!(s.to_spot(f), "a");
    let text = (0..200_000)
        .map(|i| format!("p{i}"))
        .collect::<Vec<_>>()
        .join(" | ");
    let f = parse(&mut s, &text).unwrap();
    assert_eq!(s.size(f), 200_001);
}
