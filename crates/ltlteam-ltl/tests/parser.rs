//! The parser: precedence, spellings, errors, and hostile input.

use ltlteam_ltl::{parse, Store, MAX_DEPTH};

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
    same("a xor b | c", "a xor (b | c)");
    same("a & b U c", "a & (b U c)");
    same("a U b U c", "a U (b U c)");
    same("!a U b", "(!a) U b");
    same("G a -> F b", "(G a) -> (F b)");
    same("GFa", "G(F(a))");
    same("XXp", "X(X(p))");
    same("a W b M c", "a W (b M c)");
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
    let ok = format!("{}a", "X".repeat(MAX_DEPTH as usize - 1));
    assert!(parse(&mut s, &ok).is_ok());
    let deep = format!("{}a", "!X".repeat(1_000_000));
    let e = parse(&mut s, &deep).unwrap_err();
    assert!(e.message().contains("nested"), "{e}");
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
