//! The shared corpus against the translator: every automaton agrees with the
//! direct semantics on the 3,392 lasso words with known answers, the
//! automata of φ and ¬φ have an empty intersection, and sizes match the
//! golden table.

use ltlteam_automata::{intersection_is_empty, Buchi, Translator};
use ltlteam_ltl::{parse, LassoWord, Store};

fn testdata(name: &str) -> String {
    let path = format!("{}/../../testdata/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The word as bitsets over the automaton's atoms.
fn letters(store: &Store, ba: &Buchi, word: &LassoWord) -> (Vec<u64>, Vec<u64>) {
    let bits = |letter: &Vec<ltlteam_ltl::AtomId>| {
        let mut b = 0u64;
        for &a in letter {
            if let Some(i) = ba.atoms.iter().position(|n| n == store.atom_name(a)) {
                b |= 1 << i;
            }
        }
        b
    };
    (
        word.prefix.iter().map(bits).collect(),
        word.cycle.iter().map(bits).collect(),
    )
}

#[test]
fn automata_agree_with_known_answers() {
    let text = testdata("formulas/words.tsv");
    let mut store = Store::new();
    let mut cache: std::collections::HashMap<String, Buchi> = Default::default();
    let mut checked = 0;
    for line in text.lines().skip(1) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (formula, prefix, cycle, expected) = (cols[2], cols[3], cols[4], cols[5] == "accept");
        let f = parse(&mut store, formula).unwrap();
        let ba = cache
            .entry(formula.to_owned())
            .or_insert_with(|| Translator::new().translate(&store, f).unwrap())
            .clone();
        let word = store.parse_word(prefix, cycle).unwrap();
        let (p, c) = letters(&store, &ba, &word);
        assert_eq!(
            ba.accepts_lasso(&p, &c),
            expected,
            "{formula} on {prefix} ({cycle})"
        );
        checked += 1;
    }
    assert_eq!(checked, 3392);
}

#[test]
fn formula_and_negation_have_disjoint_languages() {
    let text = testdata("formulas/oracle_sizes.tsv");
    let mut store = Store::new();
    for line in text.lines().skip(1) {
        let formula = line.split('\t').nth(2).unwrap();
        let f = parse(&mut store, formula).unwrap();
        let nf = store.not(f);
        let a = Translator::new().translate(&store, f).unwrap();
        let b = Translator::new().translate(&store, nf).unwrap();
        let mut atoms = a.atoms.clone();
        for x in &b.atoms {
            if !atoms.contains(x) {
                atoms.push(x.clone());
            }
        }
        let a = a.with_atoms(&atoms).unwrap();
        let b = b.with_atoms(&atoms).unwrap();
        assert!(
            intersection_is_empty(&a, &b),
            "{formula} and its negation intersect"
        );
    }
}

#[test]
fn sizes_match_the_golden_table_and_beat_the_oracles() {
    let oracle = testdata("formulas/oracle_sizes.tsv");
    let golden = testdata("golden_sizes.tsv");
    let golden: Vec<Vec<&str>> = golden
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect())
        .collect();
    let mut store = Store::new();
    let (mut ours_total, mut ltl3ba_total, mut worse_than_ltl2ba) = (0, 0, Vec::new());
    let mut spot_total = 0;
    for (line, gold) in oracle.lines().skip(1).zip(&golden) {
        let c: Vec<&str> = line.split('\t').collect();
        assert_eq!(
            (c[0], c[1]),
            (gold[0], gold[1]),
            "the golden table follows the oracle table"
        );
        let f = parse(&mut store, c[2]).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let (states, edges) = (ba.state_count(), ba.edge_count());
        assert_eq!(
            (states.to_string(), edges.to_string()),
            (gold[2].to_owned(), gold[3].to_owned()),
            "{} {}: {} changed size; update testdata/golden_sizes.tsv if it got smaller",
            c[0],
            c[1],
            c[2]
        );
        if let Ok(l2) = c[3].parse::<usize>() {
            if states > l2 {
                worse_than_ltl2ba.push(format!("{} {}", c[0], c[1]));
            }
        }
        if c[3] != "timeout" && c[8] != "timeout" && c[12] != "timeout" {
            ours_total += states;
            ltl3ba_total += c[8].parse::<usize>().unwrap();
            spot_total += c[12].parse::<usize>().unwrap();
        }
    }
    assert!(
        ours_total <= spot_total,
        "{ours_total} states in all, Spot has {spot_total}"
    );
    assert!(
        ours_total <= ltl3ba_total,
        "{ours_total} states in all, LTL3BA has {ltl3ba_total}"
    );
    assert!(
        worse_than_ltl2ba.is_empty(),
        "larger than LTL2BA on {worse_than_ltl2ba:?}"
    );
}

/// On the random formulas, in total no larger than Spot's `ltl2tgba -B`
/// (their sizes are in the file), and every automaton agrees with the
/// formula on a few lasso words.
#[test]
fn random_formulas_total_at_most_spots() {
    let text = testdata("formulas/random1000.tsv");
    let (mut ours, mut spot) = (0, 0);
    for line in text.lines().skip(1) {
        let (formula, size) = line.split_once('\t').unwrap();
        let mut store = Store::new();
        let f = parse(&mut store, formula).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        ours += ba.state_count();
        spot += size.parse::<usize>().unwrap();
        for (prefix, cycle) in [("", "{}"), ("{a,b}", "{c} {}"), ("{}", "{a,c,e} {b,d}")] {
            let word = store.parse_word(prefix, cycle).unwrap();
            let (p, c) = letters(&store, &ba, &word);
            assert_eq!(
                ba.accepts_lasso(&p, &c),
                store.evaluate(f, &word),
                "{formula} on {prefix} ({cycle})^ω"
            );
        }
    }
    assert_eq!(spot, 6_748);
    assert!(ours <= spot, "{ours} states in all, Spot has {spot}");
}

/// Inputs the fuzzer once found a panic with: each now reads cleanly (an
/// automaton that writes and reads back, or an error).
#[test]
fn fuzz_regressions_read_cleanly() {
    let dir = format!(
        "{}/../../testdata/fuzz-regressions/parse_hoa",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        let Ok(text) = String::from_utf8(bytes) else {
            continue;
        };
        if let Ok(ba) = ltlteam_automata::hoa::parse_hoa(&text) {
            let again =
                ltlteam_automata::hoa::parse_hoa(&ltlteam_automata::hoa::to_hoa(&ba, "x")).unwrap();
            assert_eq!(again.atoms, ba.atoms);
        }
        seen += 1;
    }
    assert!(seen >= 1);
}

/// Formulas that once made the translator hang: each now finishes, with an
/// automaton that agrees with the direct semantics or a clean size error.
#[test]
fn slow_formulas_finish_or_refuse() {
    let dir = format!(
        "{}/../../testdata/fuzz-regressions/translate",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut inputs: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    // Thirty atoms in a chain of xor: 2^29 cubes.
    inputs.push(
        (0..30)
            .map(|i| format!("p{i}"))
            .collect::<Vec<_>>()
            .join(" xor "),
    );
    for text in inputs {
        let mut store = Store::new();
        let f = parse(&mut store, &text).unwrap();
        match Translator::new().translate(&store, f) {
            Ok(ba) => {
                let word = store.parse_word("", "{}").unwrap();
                let (p, c) = letters(&store, &ba, &word);
                assert_eq!(ba.accepts_lasso(&p, &c), store.evaluate(f, &word));
            }
            Err(e) => assert_eq!(e, ltlteam_automata::TranslateError::TooLarge, "{text}"),
        }
    }
}
