//! Laws of the automata crate on random formulas: the automaton accepts a
//! lasso word exactly when the formula holds on it, with and without
//! reduction, and after a HOA round trip.

use ltlteam_arbitrary::{tree, word, word_bits, ATOMS};
use ltlteam_automata::{hoa, Buchi, Translator};
use ltlteam_ltl::Store;
use proptest::prelude::*;

/// Letters over `ATOMS` as bitsets over the automaton's atoms.
fn bits(ba: &Buchi, letters: &[u8]) -> Vec<u64> {
    bits_of(&ba.atoms, letters)
}

/// Letters over `ATOMS` as bitsets over `atoms`.
fn bits_of(atoms: &[String], letters: &[u8]) -> Vec<u64> {
    letters
        .iter()
        .map(|&l| {
            let mut b = 0u64;
            for (i, name) in ATOMS.iter().enumerate() {
                if l >> i & 1 == 1 {
                    if let Some(j) = atoms.iter().position(|a| a == name) {
                        b |= 1 << j;
                    }
                }
            }
            b
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn acceptance_equals_the_direct_semantics(t in tree(), words in proptest::collection::vec(word_bits(), 4)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        // A random nest of xor and <-> may pass the translator's size
        // budget (an error it reports, `TooLarge`): nothing to compare.
        let translated = Translator::new().translate(&store, f);
        prop_assume!(!matches!(translated, Err(ltlteam_automata::TranslateError::TooLarge)));
        let ba = translated.unwrap();
        for (p, c) in &words {
            let w = word(&mut store, p, c);
            let expected = store.evaluate(f, &w);
            prop_assert_eq!(ba.accepts_lasso(&bits(&ba, p), &bits(&ba, c)), expected, "{} on {:?} {:?}", store.to_spot(f), p, c);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn reduction_and_hoa_keep_the_language(t in tree(), words in proptest::collection::vec(word_bits(), 4)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let reduced = Translator::new().translate(&store, f);
        prop_assume!(!matches!(reduced, Err(ltlteam_automata::TranslateError::TooLarge)));
        let reduced = reduced.unwrap();
        // Without simplification, a random xor/<-> nest may pass the size
        // budget: then there is nothing to compare.
        let plain = Translator::new().reduce_automaton(false).simplify_formula(false).translate(&store, f);
        prop_assume!(plain.is_ok());
        let plain = plain.unwrap();
        let back = hoa::parse_hoa(&hoa::to_hoa(&reduced, "f")).unwrap();
        for (p, c) in &words {
            let expected = reduced.accepts_lasso(&bits(&reduced, p), &bits(&reduced, c));
            prop_assert_eq!(plain.accepts_lasso(&bits(&plain, p), &bits(&plain, c)), expected);
            prop_assert_eq!(back.accepts_lasso(&bits(&back, p), &bits(&back, c)), expected);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn containment_checks_keep_the_language(t in tree(), words in proptest::collection::vec(word_bits(), 6)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let ba = Translator::new().containment_checks(true).translate(&store, f);
        prop_assume!(!matches!(ba, Err(ltlteam_automata::TranslateError::TooLarge)));
        let ba = ba.unwrap();
        for (p, c) in &words {
            let w = word(&mut store, p, c);
            let expected = store.evaluate(f, &w);
            prop_assert_eq!(ba.accepts_lasso(&bits(&ba, p), &bits(&ba, c)), expected, "{} on {:?} {:?}", store.to_spot(f), p, c);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn tgba_acceptance_equals_the_direct_semantics(t in tree(), words in proptest::collection::vec(word_bits(), 6)) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let tgba = Translator::new().translate_tgba(&store, f);
        prop_assume!(!matches!(tgba, Err(ltlteam_automata::TranslateError::TooLarge)));
        let tgba = tgba.unwrap();
        let plain = Translator::new().reduce_automaton(false).translate_tgba(&store, f);
        prop_assume!(!matches!(plain, Err(ltlteam_automata::TranslateError::TooLarge)));
        let plain = plain.unwrap();
        for (p, c) in &words {
            let w = word(&mut store, p, c);
            let expected = store.evaluate(f, &w);
            let (bp, bc) = (bits_of(&tgba.atoms, p), bits_of(&tgba.atoms, c));
            prop_assert_eq!(tgba.accepts_lasso(&bp, &bc), expected, "{} on {:?} {:?}", store.to_spot(f), p, c);
            let (bp, bc) = (bits_of(&plain.atoms, p), bits_of(&plain.atoms, c));
            prop_assert_eq!(plain.accepts_lasso(&bp, &bc), expected, "unreduced {} on {:?} {:?}", store.to_spot(f), p, c);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn a_block_read_many_times_leads_where_reading_it_letter_by_letter_does(
        t in tree(),
        x in proptest::collection::vec(0u8..8, 0..3),
        w in proptest::collection::vec(0u8..8, 1..4),
        times in 0usize..40,
    ) {
        let mut store = Store::new();
        let f = t.build(&mut store);
        let translated = Translator::new().translate(&store, f);
        prop_assume!(!matches!(translated, Err(ltlteam_automata::TranslateError::TooLarge)));
        let ba = translated.unwrap();
        let (x, w) = (bits(&ba, &x), bits(&ba, &w));
        let mut states = vec![ba.initial.0];
        for &l in &x {
            states = ba.image(&states, l);
        }
        let start = states.clone();
        for _ in 0..times {
            for &l in &w {
                states = ba.image(&states, l);
            }
        }
        prop_assert_eq!(ba.image_repeated(&start, &w, times), states);
        let by_runs = ba.after_runs([(&x[..], 1), (&w[..], times)]);
        let by_letters = ba.after(x.iter().chain((0..times).flat_map(|_| &w)).copied());
        prop_assert_eq!(by_runs.states, by_letters.states);
    }
}
