//! The simplifier's folding rules, each on instances of its pattern: the
//! rewrite happens (the result has the folded operator's shape) and keeps
//! the meaning on every lasso word of up to two prefix and two cycle
//! letters over the atoms a, b, c.

use ltlteam_arbitrary::word;
use ltlteam_ltl::{parse, Store};

fn all_words() -> Vec<(Vec<u8>, Vec<u8>)> {
    let mut short: Vec<Vec<u8>> = vec![vec![]];
    for l in 0..8u8 {
        short.push(vec![l]);
        for m in 0..8u8 {
            short.push(vec![l, m]);
        }
    }
    let mut out = Vec::new();
    for p in &short {
        for c in short.iter().filter(|c| !c.is_empty()) {
            out.push((p.clone(), c.clone()));
        }
    }
    out
}

/// Simplifies `text`, checks that the result prints as `expected` and
/// means what `text` means.
fn check(text: &str, expected: &str) {
    let mut store = Store::new();
    let f = parse(&mut store, text).unwrap();
    let s = store.simplify(f);
    assert_eq!(store.to_spot(s), expected, "{text}");
    for (p, c) in all_words() {
        let w = word(&mut store, &p, &c);
        assert_eq!(
            store.evaluate(f, &w),
            store.evaluate(s, &w),
            "{text} on {p:?} {c:?}"
        );
    }
}

#[test]
fn until_with_its_own_globally_is_weak_until() {
    check("a U (b | G a)", "b R (a | b)");
    check("a U G a", "Ga");
    check("a R (b & F a)", "b U (a & b)");
    check("a R F a", "Fa");
}

#[test]
fn first_occurrence_with_an_eventual_rest() {
    // G !a | F(a & F b): the first a may as well be the one.
    check("G !a | F(a & F b)", "(a & Fb) R (!a | (a & Fb))");
    check("F a & G(!a | G b)", "(!a | Gb) U (a & (!a | Gb))");
    // Not eventual: no rewrite.
    check("G !a | F(a & b)", "G!a | F(a & b)");
}
