//! A shorter way into a plan's cycle: the team routed straight from the
//! start to one of the cycle's configurations. A plan of the automaton's
//! lassos may walk its prefix through visits the cycle makes anyway (a
//! robot steps onto `a` and back before the cycle does the same); the
//! shorter prefix keeps the cycle, and the verifier decides whether the
//! word still satisfies the task.

use crate::fleet::router::{Router, INF};
use crate::outcome::Walk;

/// At most this many of the cycle's configurations are tried as the entry.
const MAX_ENTRIES: usize = 4;

/// The cheapest plan with `walk`'s cycle (rotated to start at one of its
/// first configurations) and a prefix routed straight there, when its
/// prefix costs less than `walk`'s and `accept` (the verifier) passes it.
/// A configuration is tried only when the robots' distances to it sum to
/// less than the prefix to beat. Not under `lasso: accepting`, whose cut
/// fixes the cycle's first configuration.
pub(crate) fn shortcut(
    router: &Router<'_, '_>,
    walk: &Walk,
    accept: &mut dyn FnMut(&Walk) -> bool,
) -> Option<Walk> {
    // The paper's cut fixes where the cycle starts.
    if router.mission.objective.lasso != ltlteam_env::LassoMode::Free {
        return None;
    }
    let n = router.starts.len();
    let mut bar = walk.prefix_cost;
    let mut best = None;
    for k in 0..walk.cycle.len().min(MAX_ENTRIES) {
        if router.stopped() || bar == 0 {
            break;
        }
        let goal = &walk.cycle[k];
        // The robots that move, and the least their moves cost.
        let mut to_goal: Vec<Option<Vec<u64>>> = vec![None; n];
        let mut least = 0u64;
        for i in 0..n {
            if goal[i] != router.starts[i] {
                let field = router.field(i, &[goal[i] as usize]);
                least = least.saturating_add(field[router.starts[i] as usize]);
                to_goal[i] = Some(field);
            }
        }
        if least >= bar || least >= INF {
            continue;
        }
        let to_goal: Vec<Vec<u64>> = to_goal
            .into_iter()
            .enumerate()
            .map(|(i, f)| f.unwrap_or_else(|| router.field(i, &[goal[i] as usize])))
            .collect();
        let Some(routed) = router.prioritised(goal, &to_goal) else {
            continue;
        };
        if routed.cost >= bar {
            continue;
        }
        let mut cycle = walk.cycle[k..].to_vec();
        cycle.extend_from_slice(&walk.cycle[..k]);
        let candidate = Walk {
            configs: routed.configs,
            cycle,
            prefix_cost: routed.cost,
            cycle_cost: walk.cycle_cost,
            at: std::time::Instant::now(),
        };
        if accept(&candidate) {
            bar = candidate.prefix_cost;
            best = Some(candidate);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_prefix_that_wanders_is_routed_straight_into_the_cycle() {
        // The path a–f, R1 at a and R2 at f; `G F c & G F e & G !(c & e)`.
        // A plan whose prefix takes R1 to c and back before the cycle:
        // the same cycle is entered for 1 move instead of 3.
        let m = crate::testing::six("G F c & G F e & G !(c & e)");
        crate::testing::with_router(&m, |router, _| {
            let at = |name: &str| m.environment.region(name).expect("a region").index() as u16;
            let (a, b, c, e, f) = (at("a"), at("b"), at("c"), at("e"), at("f"));
            // Prefix: R1 a → b → c → b; cycle: R1 b → c → b, then R2 f → e → f.
            let walk = Walk {
                configs: vec![vec![a, f], vec![b, f], vec![c, f], vec![b, f]],
                cycle: vec![vec![b, f], vec![c, f], vec![b, f], vec![b, e]],
                prefix_cost: 3000,
                cycle_cost: 4000,
                at: std::time::Instant::now(),
            };
            let mut accept =
                |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(1000), true).is_ok();
            assert!(accept(&walk), "the wandering plan is lawful");
            let short = shortcut(router, &walk, &mut accept).expect("a shorter way in");
            assert_eq!(short.prefix_cost, 1000);
            assert_eq!(short.cycle_cost, 4000);
            assert_eq!(short.configs, vec![vec![a, f], vec![b, f]]);
            // Nothing to gain once the prefix is straight.
            assert!(shortcut(router, &short, &mut accept).is_none());
        })
    }
}
