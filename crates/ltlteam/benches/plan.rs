//! Planning speed: the case study and 4×4 grids with 2 to 4 robots.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use ltlteam::env::parse_mission;
use ltlteam::plan::{plan, Options, Outcome};
use std::hint::black_box;

fn mission(name: &str) -> ltlteam::env::Mission {
    let path = format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"));
    parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("plan");
    group.sample_size(20);
    for name in [
        "kloetzer-belta-2006.yaml",
        "grid4x4-2robots.yaml",
        "grid4x4-3robots.yaml",
        "grid4x4-4robots.yaml",
    ] {
        let m = mission(name);
        group.bench_function(name.trim_end_matches(".yaml"), |b| {
            b.iter(|| {
                let (outcome, _) = plan(black_box(&m), Options::default()).unwrap();
                assert!(matches!(outcome, Outcome::Found(_)));
            })
        });
    }
    group.finish();
}

criterion_group!(plan_benches, benches);
criterion_main!(plan_benches);
