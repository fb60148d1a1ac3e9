//! Robots that step aside stay aside: a routed plan parks every robot
//! without a demand back where it started, so a robot that steps out of a
//! walker's way steps back once the walker has passed. Where the place it
//! stepped to is one nobody enters afterwards, it may as well stay there.
//!
//! Only robots whose regions from that instant on (the place included)
//! are in no atom's regions are moved, so every configuration makes the
//! same atoms true: the word, and so the automaton's run, is the same, and
//! only moves are saved. The caller sends the result to the verifier like
//! every routed plan.

use crate::fleet::lns::path_cost;
use crate::model::atoms::Atom;
use crate::model::team::TeamSpec;
use crate::outcome::Walk;
use ltlteam_env::Mission;

/// The regions in no atom's regions (nor any part's) where a robot may
/// stay.
pub(crate) fn quiet_regions(mission: &Mission, atoms: &[Atom]) -> Vec<bool> {
    let env = &mission.environment;
    let mut quiet: Vec<bool> = env.regions.iter().map(|r| r.stay).collect();
    for atom in atoms {
        for part in std::iter::once(atom).chain(&atom.parts) {
            for &r in &part.regions {
                quiet[r] = false;
            }
        }
    }
    quiet
}

/// `walk` (whose cycle is its last configuration, held) with each robot
/// that moves only through `quiet` regions after some instant staying,
/// from the earliest such instant at which nobody else enters its region
/// afterwards, where it is then. `None` when no robot gains a move.
pub(crate) fn stay_aside(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    quiet: &[bool],
    walk: &Walk,
) -> Option<Walk> {
    let configs = &walk.configs;
    let (t_end, n) = (configs.len(), configs.first()?.len());
    if walk.cycle.len() != 1 || walk.cycle[0] != *configs.last()? || t_end < 3 {
        return None;
    }
    let mut paths: Vec<Vec<u16>> = (0..n)
        .map(|i| configs.iter().map(|c| c[i]).collect())
        .collect();
    // Who is where, and when: per region, the instants and robots.
    let mut visits: Vec<Vec<(u32, u32)>> = vec![Vec::new(); quiet.len()];
    for (i, path) in paths.iter().enumerate() {
        for (t, &r) in path.iter().enumerate() {
            visits[r as usize].push((t as u32, i as u32));
        }
    }
    let mut changed = false;
    for i in 0..n {
        // The first instant from which robot i is in quiet regions only.
        let mut from = t_end;
        while from > 0 && quiet[paths[i][from - 1] as usize] {
            from -= 1;
        }
        for t in from..t_end - 1 {
            let path = &paths[i];
            if path[t + 1..].iter().all(|&r| r == path[t]) {
                break;
            }
            let here = path[t] as usize;
            let later = visits[here]
                .iter()
                .any(|&(u, j)| j as usize != i && u as usize > t);
            if later {
                continue;
            }
            // Robot i stays at `here` from t on.
            for u in t + 1..t_end {
                let was = paths[i][u] as usize;
                visits[was].retain(|&(v, j)| !(v as usize == u && j as usize == i));
                visits[here].push((u as u32, i as u32));
                paths[i][u] = here as u16;
            }
            changed = true;
            break;
        }
    }
    if !changed {
        return None;
    }
    let configs: Vec<Vec<u16>> = (0..t_end)
        .map(|t| paths.iter().map(|p| p[t]).collect())
        .collect();
    let prefix_cost: u64 = paths
        .iter()
        .enumerate()
        .map(|(i, p)| path_cost(spec, mission.robots[i].class.index(), p))
        .sum();
    (prefix_cost < walk.prefix_cost).then(|| Walk {
        cycle: vec![configs[t_end - 1].clone()],
        configs,
        prefix_cost,
        cycle_cost: 0,
        at: walk.at,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;

    #[test]
    fn a_robot_that_stepped_aside_stays_where_nobody_comes_after() {
        // The path a–e with a spur x off c: R1 walks from a to e, R2 steps
        // from c to x and back as it passes. Staying at x saves a move;
        // nobody enters x afterwards.
        let m = ltlteam_env::parse_mission(
            "environment:\n  regions: [a, b, c, d, e, x]\n  edges: [[a, b], [b, c], [c, d], [d, e], [c, x]]\n\
             robots:\n  - {name: R1, start: a}\n  - {name: R2, start: c}\ntask: \"F G R1@e\"\n",
        )
        .expect("a mission");
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        let at = |name: &str| m.environment.region(name).expect("a region").index() as u16;
        let (a, b, c, d, e, x) = (at("a"), at("b"), at("c"), at("d"), at("e"), at("x"));
        let configs = vec![vec![a, c], vec![b, x], vec![c, x], vec![d, x], vec![e, c]];
        let walk = Walk {
            cycle: vec![configs[4].clone()],
            configs,
            prefix_cost: 6000,
            cycle_cost: 0,
            at: std::time::Instant::now(),
        };
        let quiet = quiet_regions(&m, &model.atoms);
        assert!(!quiet[e as usize] && quiet[x as usize]);
        let stayed = stay_aside(&m, &spec, &quiet, &walk).expect("a move saved");
        assert_eq!(stayed.prefix_cost, 5000);
        assert_eq!(stayed.configs.last(), Some(&vec![e, x]));
        assert_eq!(stayed.cycle, vec![vec![e, x]]);
        assert!(crate::check::verify_plan(&m, None, &stayed.plan(1000), true).is_ok());
        // R2 steps to x and back; R3 enters x afterwards from y, so R2
        // does not stay there (nor at c, where R1 passes). R3 stays at y.
        let m = ltlteam_env::parse_mission(
            "environment:\n  regions: [a, b, c, d, e, x, y]\n  edges: [[a, b], [b, c], [c, d], [d, e], [c, x], [x, y]]\n\
             robots:\n  - {name: R1, start: a}\n  - {name: R2, start: c}\n  - {name: R3, start: y}\ntask: \"F G R1@e\"\n",
        )
        .expect("a mission");
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        let at = |name: &str| m.environment.region(name).expect("a region").index() as u16;
        let (a, b, c, d, e, x, y) = (
            at("a"),
            at("b"),
            at("c"),
            at("d"),
            at("e"),
            at("x"),
            at("y"),
        );
        let configs = vec![
            vec![a, c, y],
            vec![b, x, y],
            vec![c, x, y],
            vec![d, c, y],
            vec![e, c, x],
        ];
        let walk = Walk {
            cycle: vec![configs[4].clone()],
            configs,
            prefix_cost: 7000,
            cycle_cost: 0,
            at: std::time::Instant::now(),
        };
        assert!(crate::check::verify_plan(&m, None, &walk.plan(1000), true).is_ok());
        let quiet = quiet_regions(&m, &model.atoms);
        let stayed = stay_aside(&m, &spec, &quiet, &walk).expect("R3 saves a move");
        assert_eq!(stayed.prefix_cost, 6000);
        assert_eq!(stayed.cycle, vec![vec![e, c, y]]);
        assert!(crate::check::verify_plan(&m, None, &stayed.plan(1000), true).is_ok());
    }
}
