//! Laws of the formula crate, on random formulas and words.

use ltlteam_arbitrary::{tree, word, word_bits};
use ltlteam_ltl::{parse, Store, Syntax};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn print_then_parse_gives_the_formula_back(t in tree()) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        for syntax in [Syntax::Spot, Syntax::Unicode] {
            let text = store.print(f, syntax);
            let g = parse(&mut store, &text).unwrap();
            prop_assert_eq!(f, g, "{}", text);
        }
    }

    #[test]
    fn spin_printing_keeps_the_meaning(t in tree(), w in proptest::collection::vec(word_bits(), 4)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let text = store.print(f, Syntax::Spin);
        let g = parse(&mut store, &text).unwrap();
        for (p, c) in &w {
            let word = word(&mut store, p, c);
            prop_assert_eq!(store.evaluate(f, &word), store.evaluate(g, &word));
        }
    }

    #[test]
    fn nnf_and_simplification_keep_the_meaning(t in tree(), w in proptest::collection::vec(word_bits(), 6)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let n = store.nnf(f);
        prop_assert!(store.is_nnf(n));
        let s = store.simplify(f);
        prop_assert!(store.is_nnf(s));
        for (p, c) in &w {
            let word = word(&mut store, p, c);
            let expected = store.evaluate(f, &word);
            prop_assert_eq!(store.evaluate(n, &word), expected);
            prop_assert_eq!(store.evaluate(s, &word), expected, "{} simplified to {}", store.to_spot(f), store.to_spot(s));
        }
    }

    #[test]
    fn repetitions_past_those_that_matter_change_no_truth(
        t in tree(),
        x in proptest::collection::vec(0u8..8, 0..3),
        w in proptest::collection::vec(0u8..8, 1..4),
        (y, c) in word_bits(),
        extra in 1usize..4,
    ) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let m = store.repeats_that_matter(f);
        let repeated = |times: usize| -> Vec<u8> {
            let mut out = x.clone();
            for _ in 0..times {
                out.extend(&w);
            }
            out.extend(&y);
            out
        };
        let short = word(&mut store, &repeated(m), &c);
        let long = word(&mut store, &repeated(m + extra), &c);
        prop_assert_eq!(
            store.evaluate(f, &short),
            store.evaluate(f, &long),
            "{} with the block repeated {} and {} times", store.to_spot(f), m, m + extra
        );
    }
}
