//! The shared formula corpus: every formula parses, prints back to itself in
//! every syntax, and the evaluator agrees with the known answers of 3,392
//! lasso words, before and after simplification.

use ltlteam_ltl::{parse, Store, Syntax};

fn corpus() -> Vec<(String, String)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/formulas");
    let mut out = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ltl"))
        .collect();
    names.sort();
    for path in names {
        let text = std::fs::read_to_string(&path).unwrap();
        for (i, line) in text.lines().enumerate() {
            if !line.trim().is_empty() {
                out.push((format!("{}:{}", path.display(), i + 1), line.to_owned()));
            }
        }
    }
    out
}

#[test]
fn every_corpus_formula_parses_and_round_trips() {
    let formulas = corpus();
    assert_eq!(formulas.len(), 424);
    let mut store = Store::new();
    for (place, text) in &formulas {
        let f = parse(&mut store, text).unwrap_or_else(|e| panic!("{place}: {e}"));
        for syntax in [Syntax::Spot, Syntax::Unicode] {
            let printed = store.print(f, syntax);
            let g =
                parse(&mut store, &printed).unwrap_or_else(|e| panic!("{place}: {printed}: {e}"));
            assert_eq!(f, g, "{place}: {text} printed as {printed}");
        }
        // The corpus uses no W, M or xor, so Spin syntax round-trips too.
        let printed = store.print(f, Syntax::Spin);
        assert_eq!(
            parse(&mut store, &printed).unwrap(),
            f,
            "{place}: {printed}"
        );
    }
}

#[test]
fn evaluator_and_simplifier_agree_with_known_answers() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/formulas/words.tsv"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let mut store = Store::new();
    let mut checked = 0;
    for line in text.lines().skip(1) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (formula, prefix, cycle, expected) = (cols[2], cols[3], cols[4], cols[5]);
        let f = parse(&mut store, formula).unwrap();
        let word = store.parse_word(prefix, cycle).unwrap();
        let expected = match expected {
            "accept" => true,
            "reject" => false,
            other => panic!("bad answer {other}"),
        };
        assert_eq!(
            store.evaluate(f, &word),
            expected,
            "{formula} on {prefix} ({cycle})"
        );
        let nnf = store.nnf(f);
        assert!(store.is_nnf(nnf));
        assert_eq!(store.evaluate(nnf, &word), expected, "nnf of {formula}");
        let s = store.simplify(f);
        assert_eq!(
            store.evaluate(s, &word),
            expected,
            "{formula} simplified to {} on {prefix} ({cycle})",
            store.to_spot(s)
        );
        checked += 1;
    }
    assert_eq!(checked, 3392);
}
