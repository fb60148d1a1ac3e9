//! Short formulas: the translator never panics, and its automaton agrees
//! with the direct semantics on a few lasso words.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam_automata::Translator;
use ltlteam_ltl::{parse, LassoWord, Store};

fuzz_target!(|data: &[u8]| {
    if data.len() > 40 {
        return;
    }
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut store = Store::new();
    let Ok(f) = parse(&mut store, text) else { return };
    let Ok(ba) = Translator::new().translate(&store, f) else { return };
    let atoms: Vec<_> = store.atoms_of(f);
    for (p, c) in [(vec![], vec![0u64]), (vec![1], vec![2, 3]), (vec![3, 0], vec![1]), (vec![], vec![!0u64])] {
        let letter = |bits: u64| -> Vec<_> { atoms.iter().enumerate().filter(|(i, _)| bits >> (i % 64) & 1 == 1).map(|(_, &a)| a).collect() };
        let word = LassoWord::new(p.iter().map(|&b| letter(b)).collect(), c.iter().map(|&b| letter(b)).collect());
        let to_bits = |l: &Vec<ltlteam_ltl::AtomId>| -> u64 {
            l.iter().filter_map(|a| ba.atoms.iter().position(|n| n == store.atom_name(*a))).fold(0, |m, i| m | 1 << i)
        };
        let bp: Vec<u64> = word.prefix.iter().map(to_bits).collect();
        let bc: Vec<u64> = word.cycle.iter().map(to_bits).collect();
        assert_eq!(ba.accepts_lasso(&bp, &bc), store.evaluate(f, &word), "{text}");
    }
});
