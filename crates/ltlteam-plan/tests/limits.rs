//! Limits are outcomes: the figures reached and, once the cycle search has
//! started, the best verified plan so far with a proven lower bound.

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Engine, Options, Outcome};
use std::time::Instant;

fn grid4x4_4robots() -> ltlteam_env::Mission {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/grid4x4-4robots.yaml"
    );
    parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn ladder(name: &str) -> ltlteam_env::Mission {
    let path = format!(
        "{}/../../testdata/ladder/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn dijkstra() -> Options {
    Options {
        engine: Engine::Dijkstra,
        ..Options::default()
    }
}

#[test]
fn max_states_stops_the_exploration() {
    let (optimum, _) = plan(&grid4x4_4robots(), dijkstra()).unwrap();
    let Outcome::Found(optimum) = optimum else {
        panic!("the grid has a plan")
    };
    let mut options = dijkstra();
    options.limits.max_states = Some(100);
    let (outcome, stats) = plan(&grid4x4_4robots(), options).unwrap();
    match outcome {
        Outcome::Limit {
            plan,
            lower_bound,
            reason,
        } => {
            // The first plans' best (a limit was asked for, so they ran
            // first), never below the optimum; the bound never above it.
            assert!(plan.is_none_or(|p| p.objective >= optimum.objective));
            assert!(lower_bound.is_none_or(|lb| lb <= optimum.objective));
            assert!(reason.contains("max-states"), "{reason}");
            assert!(stats.product_states > 100);
        }
        // A first plan that meets the bound known before the search is
        // the answer: the exploration is not needed.
        Outcome::Found(p) => {
            assert_eq!(p.objective, optimum.objective);
            assert!(stats.product_states <= 101, "{stats:?}");
        }
        other => panic!("expected a limit or the optimum, got {other:?}"),
    }
}

#[test]
fn a_deadline_in_the_cycle_search_gives_the_best_plan_and_a_gap() {
    let m = grid4x4_4robots();
    let (optimum, _) = plan(&m, dijkstra()).unwrap();
    let Outcome::Found(optimum) = optimum else {
        panic!("the grid has a plan")
    };
    let mut options = dijkstra();
    // Passed already: the product (under 4,096 states) is explored whole,
    // then the cycle search stops at its first check.
    options.limits.deadline = Some(Instant::now());
    let (outcome, _) = plan(&m, options).unwrap();
    match outcome {
        Outcome::Limit {
            plan,
            lower_bound: Some(lb),
            ..
        } => {
            assert!(
                lb <= optimum.objective,
                "bound {lb} above the optimum {}",
                optimum.objective
            );
            if let Some(p) = plan {
                assert!(p.objective >= optimum.objective);
                assert!(lb <= p.objective);
            }
        }
        Outcome::Found(p) => assert_eq!(p.objective, optimum.objective),
        // The limits hold while the task is translated: a deadline already
        // passed may stop the run there, before any bound.
        Outcome::Limit {
            lower_bound: None,
            plan: None,
            reason,
        } if reason.contains("while the task was being translated") => {}
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn limits_stop_the_astar_search_with_a_proven_bound() {
    // A sequence: no bound known before the search meets its optimum.
    let m = ladder("grid16x16-4robots-sequence.yaml");
    let (optimum, stats) = plan(&m, Options::default()).unwrap();
    let Outcome::Found(optimum) = optimum else {
        panic!("the grid has a plan")
    };
    assert!(stats.expanded > 2048, "{stats:?}");
    let mut options = Options::default();
    options.limits.max_states = Some(1000);
    let (outcome, stats) = plan(&m, options).unwrap();
    let Outcome::Limit {
        reason,
        lower_bound: Some(lb),
        plan: best,
    } = outcome
    else {
        panic!("expected a limit, got {outcome:?}")
    };
    assert!(reason.contains("max-states"), "{reason}");
    assert!(stats.product_states > 1000);
    assert!(lb <= optimum.objective, "{lb} > {}", optimum.objective);
    assert!(lb > 0, "the bound grows with the search");
    if let Some(p) = best {
        assert!(p.objective >= optimum.objective && lb <= p.objective);
    }
    // A passed deadline stops it at the first check.
    let mut options = Options::default();
    options.limits.deadline = Some(Instant::now());
    let (outcome, _) = plan(&m, options).unwrap();
    // (or during the translation, before any bound).
    assert!(
        matches!(&outcome, Outcome::Limit { lower_bound: Some(lb), .. } if *lb <= optimum.objective)
            || matches!(&outcome, Outcome::Limit { lower_bound: None, reason, .. } if reason.contains("translated")),
        "{outcome:?}"
    );
}

#[test]
fn a_bounded_suboptimal_plan_is_within_its_factor() {
    for name in [
        "grid9x9-3robots-surveil3.yaml",
        "grid9x9-3robots-paper.yaml",
    ] {
        let m = ladder(name);
        let exact = match plan(&m, Options::default()).unwrap().0 {
            Outcome::Found(p) => Some(p.objective),
            o => panic!("{o:?}"),
        };
        let options = Options {
            suboptimal: Some(2000),
            ..Options::default()
        };
        let (outcome, stats) = plan(&m, options).unwrap();
        let Outcome::Found(p) = outcome else {
            panic!("{name}: {outcome:?}")
        };
        let lb = stats.lower_bound.unwrap();
        assert!(lb <= p.objective, "{name}: {lb} {}", p.objective);
        // The surveillance task is planned exactly on the product; the
        // paper's pattern (81 regions, a product that is no bound on team
        // runs) has its bound from the team-run search, which the weighted
        // plan's objective prunes. Either way the factor is proven.
        assert!(p.objective <= 2 * lb, "{name}: {lb} {}", p.objective);
        if let Some(opt) = exact {
            assert!(lb <= opt && opt <= p.objective && p.objective <= 2 * opt);
        }
    }
}
