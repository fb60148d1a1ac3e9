//! Limits are outcomes: the figures reached and, once the cycle search has
//! started, the best verified plan so far with a proven lower bound.

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Options, Outcome};
use std::time::Instant;

fn grid4x4_4robots() -> ltlteam_env::Mission {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/grid4x4-4robots.yaml"
    );
    parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn max_states_stops_the_exploration() {
    let mut options = Options::default();
    options.limits.max_states = Some(100);
    let (outcome, stats) = plan(&grid4x4_4robots(), options).unwrap();
    match outcome {
        Outcome::Limit {
            plan,
            lower_bound,
            reason,
        } => {
            assert!(plan.is_none() && lower_bound.is_none());
            assert!(reason.contains("max-states"), "{reason}");
        }
        other => panic!("expected a limit, got {other:?}"),
    }
    assert!(stats.product_states > 100);
}

#[test]
fn a_deadline_in_the_cycle_search_gives_the_best_plan_and_a_gap() {
    let m = grid4x4_4robots();
    let (optimum, _) = plan(&m, Options::default()).unwrap();
    let Outcome::Found(optimum) = optimum else {
        panic!("the grid has a plan")
    };
    let mut options = Options::default();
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
        other => panic!("unexpected {other:?}"),
    }
}
