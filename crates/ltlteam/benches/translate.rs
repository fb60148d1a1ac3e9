//! Translation speed: the whole shared corpus in one process, the 1,000
//! random formulas of random1000.tsv, and the families that make LTL2BA
//! slow.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use ltlteam::automata::Translator;
use ltlteam::ltl::{parse, Store};
use std::hint::black_box;

fn corpus() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/formulas");
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ltl"))
        .collect();
    names.sort();
    names
        .iter()
        .flat_map(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .lines()
                .map(str::to_owned)
                .collect::<Vec<_>>()
        })
        .filter(|l| !l.trim().is_empty())
        .collect()
}

fn translate_all(formulas: &[String]) -> usize {
    let mut states = 0;
    for text in formulas {
        let mut store = Store::new();
        let f = parse(&mut store, text).unwrap();
        states += Translator::new()
            .translate(&store, f)
            .unwrap()
            .state_count();
    }
    states
}

fn benches(c: &mut Criterion) {
    let formulas = corpus();
    assert_eq!(formulas.len(), 424);
    let mut group = c.benchmark_group("translate");
    group.sample_size(10);
    group.bench_function("corpus_424", |b| {
        b.iter(|| black_box(translate_all(&formulas)))
    });
    let random: Vec<String> = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/formulas/random1000.tsv"
    ))
    .unwrap()
    .lines()
    .skip(1)
    .map(|l| l.split('\t').next().unwrap().to_owned())
    .collect();
    assert_eq!(random.len(), 1000);
    group.bench_function("random1000", |b| {
        b.iter(|| black_box(translate_all(&random)))
    });
    let paper = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/formulas/ltl2ba_paper.ltl"
    ))
    .unwrap();
    let lines: Vec<&str> = paper.lines().collect();
    for (name, line) in [
        ("theta8", 8),
        ("theta10", 10),
        ("not_phi10", 28),
        ("phi10", 19),
    ] {
        let one = vec![lines[line - 1].to_owned()];
        group.bench_function(name, |b| b.iter(|| black_box(translate_all(&one))));
    }
    // The slowest formula of the corpus.
    let response = vec!["G((p0 -> F p1) & (p2 -> F p3) & (p4 -> F p5) & (p6 -> F p7))".to_owned()];
    group.bench_function("response4", |b| {
        b.iter(|| black_box(translate_all(&response)))
    });
    let task = vec!["F(q10 & q12 & G F(q5 & q8 & F(q6 & q8))) & G !(q4 | q7 | q9)".to_owned()];
    group.bench_function("case_study_task", |b| {
        b.iter(|| black_box(translate_all(&task)))
    });
    group.finish();
}

criterion_group!(translate, benches);
criterion_main!(translate);
