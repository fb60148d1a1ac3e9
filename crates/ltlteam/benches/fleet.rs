//! Big fleets: the time to the first verified plan and its improvement by
//! the large-neighbourhood search (a fixed number of neighbourhoods
//! without a time limit, so the same work every run), on the missions of
//! `benches/fleet` (the MovingAI maps of `examples/movingai`, 100 and 200
//! robots, the goal forms of `scripts/movingai_mission.py`, seed 1; and
//! tours: 200 robots visiting 400 cells forever, 100 robots of which 20
//! hold goals of their own beside 200 visits; and a crowd: 200 robots on
//! an open 16 × 16 grid, two of them named patrols, from
//! `scripts/general_mission.py grid16 200 29 named`). The
//! exact search is stopped at once (`max_states` 1): what is timed is
//! routing, the search for a better plan and the verifier. The objective
//! and bound of each are printed once.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use ltlteam::env::{parse_mission_with, Mission};
use ltlteam::plan::{plan, Options, Outcome};
use std::hint::black_box;

const MISSIONS: [&str; 8] = [
    "warehouse-10-20-10-2-1-100-labeled",
    "warehouse-10-20-10-2-1-200-anonymous",
    "random-64-64-10-200-labeled",
    "den312d-200-anonymous",
    "room-64-64-8-100-counting",
    "warehouse-10-20-10-2-1-200-visits",
    "room-64-64-8-100-visits-held",
    "grid16-200-named",
];

fn mission(name: &str) -> Mission {
    let path = std::path::PathBuf::from(format!(
        "{}/benches/fleet/{name}.yaml",
        env!("CARGO_MANIFEST_DIR")
    ));
    let dir = path.parent().unwrap().to_path_buf();
    let load = move |name: &str| std::fs::read(dir.join(name)).map_err(|e| e.to_string());
    parse_mission_with(&std::fs::read_to_string(&path).unwrap(), &load).unwrap()
}

fn options() -> Options {
    let mut o = Options::default();
    o.limits.max_states = Some(1);
    o
}

fn fleets(c: &mut Criterion) {
    let mut group = c.benchmark_group("fleet");
    group.sample_size(10);
    for name in MISSIONS {
        let m = mission(name);
        let (outcome, stats) = plan(&m, options()).unwrap();
        let (objective, bound) = match &outcome {
            Outcome::Found(p) => (p.objective, p.objective),
            Outcome::Limit {
                plan: Some(p),
                lower_bound,
                ..
            } => (p.objective, lower_bound.unwrap_or(0)),
            other => panic!("{name}: {other:?}"),
        };
        eprintln!(
            "{name}: objective {}, bound {}, first plan at {:.0} ms",
            objective / 1_000_000,
            bound / 1_000_000,
            stats.improvements.first().map_or(0.0, |i| i.time_ms)
        );
        group.bench_function(name, |b| b.iter(|| plan(black_box(&m), options()).unwrap()));
    }
    group.finish();
}

criterion_group!(benches, fleets);
criterion_main!(benches);
