//! Planning speed: the case study, 4×4 grids with 2 to 4 robots, and rungs
//! of the benchmark ladder (`testdata/ladder`, made by
//! `scripts/grid_mission.py`), each by the A* search and, where it finishes
//! in seconds, by the explicit Dijkstra search it is checked against; the
//! exact targets of the large-teams work; and teams of 8 to 50 robots.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use ltlteam::env::parse_mission_with;
use ltlteam::plan::{plan, plan_with_progress, Engine, Options, Outcome};
use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn mission(path: &str) -> ltlteam::env::Mission {
    let path = std::path::PathBuf::from(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR")));
    let dir = path.parent().unwrap().to_path_buf();
    // Maps a mission names are read beside it.
    let load = move |name: &str| std::fs::read(dir.join(name)).map_err(|e| e.to_string());
    parse_mission_with(&std::fs::read_to_string(&path).unwrap(), &load).unwrap()
}

fn run(m: &ltlteam::env::Mission, engine: Engine) {
    let options = Options {
        engine,
        ..Options::default()
    };
    let (outcome, _) = plan(black_box(m), options).unwrap();
    assert!(matches!(outcome, Outcome::Found(_)));
}

fn examples(c: &mut Criterion) {
    let mut group = c.benchmark_group("plan");
    group.sample_size(20);
    for name in [
        "kloetzer-belta-2006",
        "grid4x4-2robots",
        "grid4x4-3robots",
        "grid4x4-4robots",
    ] {
        let m = mission(&format!("examples/{name}.yaml"));
        group.bench_function(name, |b| b.iter(|| run(&m, Engine::AStar)));
    }
    group.finish();
}

fn ladder(c: &mut Criterion) {
    let mut group = c.benchmark_group("ladder");
    group.sample_size(10);
    // (rung, whether the explicit search is quick enough to time too)
    for (name, dijkstra) in [
        ("grid6x6-3robots-surveil3", true),
        ("grid9x9-3robots-surveil3", true),
        ("grid9x9-3robots-sequence", false),
        ("grid9x9-3robots-paper", false),
        ("grid12x12-3robots-surveil4", false),
        ("grid16x16-4robots-sequence", false),
        ("grid16x16-4robots-surveil2", false),
        ("grid16x16-4robots-surveil3", false),
        ("grid20x20-4robots-sequence", false),
        ("grid20x20-6robots-surveil2", false),
        // A mixed team: 2 ground robots, 2 drones, one robot named; then
        // all four named (no symmetry left).
        ("grid9x9-mixed4-surveil3", false),
        ("grid9x9-mixed4-surveil3-all-named", false),
    ] {
        let m = mission(&format!("testdata/ladder/{name}.yaml"));
        group.bench_function(format!("{name}/astar"), |b| {
            b.iter(|| run(&m, Engine::AStar))
        });
        if dijkstra {
            group.bench_function(format!("{name}/dijkstra"), |b| {
                b.iter(|| run(&m, Engine::Dijkstra))
            });
        }
    }
    group.finish();
}

/// The exact targets of the large-teams work: the paper's pattern with 4
/// robots on 9x9 and 3 on 16x16, surveillance of 4 regions with 4 robots
/// on 16x16 (seconds each: ten samples, no more).
fn exact_targets(c: &mut Criterion) {
    let mut group = c.benchmark_group("exact");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    for name in [
        "grid9x9-4robots-paper",
        "grid16x16-4robots-surveil4",
        "grid16x16-3robots-paper",
    ] {
        let m = mission(&format!("testdata/ladder/{name}.yaml"));
        group.bench_function(name, |b| b.iter(|| run(&m, Engine::AStar)));
    }
    group.finish();
}

/// Large teams: the first plan (prioritised routing, verified, with the
/// bound), the run interrupted when it is reported so that it stops there; then
/// the exact search on wide states, its first 20,000 stored states.
fn large(c: &mut Criterion) {
    let mut group = c.benchmark_group("large");
    group.sample_size(10);
    for path in [
        "testdata/ladder/grid32x32-8robots-surveil6-pair.yaml",
        "testdata/ladder/grid32x32-10robots-surveil6-pair.yaml",
        "testdata/ladder/grid32x32-20robots-surveil6-pair.yaml",
        "testdata/ladder/grid32x32-50robots-surveil6-pair.yaml",
        "examples/warehouse-large/mission.yaml",
    ] {
        let m = mission(path);
        group.bench_function(format!("{path}/first-plan"), |b| {
            b.iter(|| {
                // Interrupted as soon as the first plan is reported (an
                // interruption from the start would stop the translation).
                let cancel = Arc::new(AtomicBool::new(false));
                let mut options = Options::default();
                options.limits.cancel = Some(cancel.clone());
                options.limits.deadline = Some(Instant::now() + Duration::from_secs(600));
                let mut on_progress = |p: ltlteam::plan::limits::Progress| {
                    if p.best.is_some() {
                        cancel.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                };
                let (outcome, _) = plan_with_progress(&m, options, &mut on_progress).unwrap();
                assert!(matches!(outcome, Outcome::Limit { plan: Some(_), .. }));
            })
        });
    }
    for path in [
        "testdata/ladder/grid32x32-10robots-surveil6-pair.yaml",
        "testdata/ladder/grid32x32-20robots-surveil6-pair.yaml",
    ] {
        let m = mission(path);
        group.bench_function(format!("{path}/search-20000-states"), |b| {
            b.iter(|| {
                let mut options = Options::default();
                options.limits.max_states = Some(20_000);
                let (outcome, _) = plan(&m, options).unwrap();
                assert!(matches!(outcome, Outcome::Limit { plan: Some(_), .. }));
            })
        });
    }
    group.finish();
}

criterion_group!(plan_benches, examples, ladder, exact_targets, large);
criterion_main!(plan_benches);
