//! Revision speed against a fresh plan: on every rung of `benches/plan.rs`
//! (the case study, the 4×4 grids and the ladder), the plan is made once,
//! the team stops at the middle of its prefix (or the cycle's start), and
//! one region on the plan's way ahead is blocked (the first whose blocking
//! leaves a plan). Timed: the fresh plan of the mission, the revision
//! (default: the optimal continuation), and the repair, side by side.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use ltlteam::env::{parse_mission_with, Mission, RegionId};
use ltlteam::plan::revise::{revise, Change, Dated, Future, Revision};
use ltlteam::plan::{plan, Options, Outcome, Plan};
use std::hint::black_box;

fn mission(path: &str) -> Mission {
    let path = std::path::PathBuf::from(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR")));
    let dir = path.parent().unwrap().to_path_buf();
    let load = move |name: &str| std::fs::read(dir.join(name)).map_err(|e| e.to_string());
    parse_mission_with(&std::fs::read_to_string(&path).unwrap(), &load).unwrap()
}

fn at(p: &Plan, k: usize) -> Vec<RegionId> {
    if k < p.prefix.len() {
        p.prefix[k].clone()
    } else {
        p.suffix[(k - p.prefix.len()) % p.suffix.len()].clone()
    }
}

/// The scenario: the revision and the old plan's future.
fn scenario<'a>(m: &'a Mission, p: &Plan) -> Option<(Revision<'a>, Future, String)> {
    let step = p.prefix.len() / 2;
    let current = at(p, step);
    let mut ahead: Vec<RegionId> = Vec::new();
    for k in step + 1..step + 1 + p.prefix.len() + p.suffix.len() {
        for r in at(p, k) {
            if !current.contains(&r) && !ahead.contains(&r) {
                ahead.push(r);
            }
        }
    }
    let future = Future {
        prefix: (step..p.prefix.len())
            .map(|k| p.prefix[k].clone())
            .collect(),
        cycle: p.suffix.clone(),
        suffix_cycles: p.suffix_cycles,
    };
    for q in ahead {
        let rev = Revision {
            mission: m,
            history: (0..step).map(|k| at(p, k)).collect(),
            current: current.clone(),
            changes: vec![Dated {
                at: step,
                change: Change::Block(q),
            }],
        };
        if let Ok((Outcome::Found(_), _, _)) =
            revise(&rev, Options::default(), None, false, &mut |_| {})
        {
            let name = m.environment.regions[q.index()].name.clone();
            return Some((rev, future, name));
        }
    }
    None
}

fn rungs(c: &mut Criterion) {
    let mut group = c.benchmark_group("revise");
    group.sample_size(10);
    let mut paths: Vec<String> = [
        "kloetzer-belta-2006",
        "grid4x4-2robots",
        "grid4x4-3robots",
        "grid4x4-4robots",
    ]
    .iter()
    .map(|n| format!("examples/{n}.yaml"))
    .collect();
    for name in [
        "grid6x6-3robots-surveil3",
        "grid9x9-3robots-surveil3",
        "grid9x9-3robots-sequence",
        "grid9x9-3robots-paper",
        "grid12x12-3robots-surveil4",
        "grid16x16-4robots-sequence",
        "grid16x16-4robots-surveil2",
        "grid16x16-4robots-surveil3",
        "grid20x20-4robots-sequence",
        "grid20x20-6robots-surveil2",
        "grid9x9-mixed4-surveil3",
        "grid9x9-mixed4-surveil3-all-named",
    ] {
        paths.push(format!("testdata/ladder/{name}.yaml"));
    }
    for path in &paths {
        let m = mission(path);
        let Ok((Outcome::Found(p), _)) = plan(&m, Options::default()) else {
            continue;
        };
        let Some((rev, future, blocked)) = scenario(&m, &p) else {
            eprintln!("{path}: no region on the way ahead can be blocked with a plan left");
            continue;
        };
        let short = path.rsplit('/').next().unwrap().trim_end_matches(".yaml");
        group.bench_function(format!("{short}/plan"), |b| {
            b.iter(|| plan(black_box(&m), Options::default()).unwrap())
        });
        group.bench_function(format!("{short}/revise-block-{blocked}"), |b| {
            b.iter(|| {
                revise(
                    black_box(&rev),
                    Options::default(),
                    Some(&future),
                    false,
                    &mut |_| {},
                )
                .unwrap()
            })
        });
        group.bench_function(format!("{short}/repair-block-{blocked}"), |b| {
            b.iter(|| {
                revise(
                    black_box(&rev),
                    Options::default(),
                    Some(&future),
                    true,
                    &mut |_| {},
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(revise_benches, rungs);
criterion_main!(revise_benches);
