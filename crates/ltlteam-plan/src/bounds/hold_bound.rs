//! A lower bound for tasks that hold goals together: where the task is a
//! conjunction with parts `F G φ`, φ a conjunction of atoms (`g`, `R@g`,
//! `C@g`, `g>=n`, the per-robot form `F G R1@g1 & F G R2@g2 & …` too),
//! every lasso's cycle satisfies φ in each of its configurations, so the
//! prefix alone reaches a configuration that satisfies it: a placement of
//! distinct robots on the goals. The cheapest such placement, each robot
//! going its own shortest way, is a minimum-cost assignment of robots to
//! goal regions (one Hungarian call), and no plan costs less. The other
//! parts of the task only constrain the runs more, so they are left out.
//!
//! Exact when the goals are single regions (or one counted set); with
//! several counted sets the assignment may fill one set beyond its count
//! and another below it, which only lowers the bound. Goals whose regions
//! overlap give no bound (one robot could serve two).

use crate::model::assignment::{assignment, INF};
use crate::model::atoms::{self, Atom, Who};
use ltlteam_env::{Mission, COST_SCALE};
use ltlteam_ltl::{FormulaId, Node, Store};

/// The most robots, and robot × goal-region pairs, the bound is computed
/// for: beyond, it would cost more than it is worth before a search.
const MAX_ROBOTS: usize = 2000;
const MAX_PAIRS: usize = 4_000_000;

/// The atoms φ of the task's parts `F G φ`, if every φ is a conjunction of
/// atoms.
fn held_atoms(store: &Store, f: FormulaId) -> Vec<String> {
    let parts: Vec<FormulaId> = match store.node(f) {
        Node::And(xs) => xs.to_vec(),
        _ => vec![f],
    };
    let mut out = Vec::new();
    for part in parts {
        let Node::Finally(g) = store.node(part) else {
            continue;
        };
        let Node::Globally(phi) = store.node(*g) else {
            continue;
        };
        let conj: Vec<FormulaId> = match store.node(*phi) {
            Node::And(xs) => xs.to_vec(),
            _ => vec![*phi],
        };
        let mut names = Vec::new();
        for c in conj {
            match store.node(c) {
                Node::Atom(a) => names.push(store.atom_name(*a).to_owned()),
                // A part with more than atoms: left out whole.
                _ => {
                    names.clear();
                    break;
                }
            }
        }
        out.extend(names);
    }
    out.sort();
    out.dedup();
    out
}

/// The bound (millionths) for the mission's task, when it has parts
/// `F G φ` with goals that do not overlap and the team is not too large,
/// or parts `G F R@a`, `G F R@b` that send one robot round ([`patrol_bound`]),
/// or parts `G F ψ` that send robots round ([`crate::bounds::visit_bound`]): the
/// largest.
pub fn hold_bound(mission: &Mission) -> Option<u128> {
    prepared(mission).0
}

/// [`hold_bound`] and [`placement_task`] at once, the assignment computed
/// once for both (for 1,000 robots it is most of the time before a first
/// plan).
pub(crate) fn prepared(mission: &Mission) -> (Option<u128>, Option<String>) {
    let placement = placed(mission);
    let task = placement
        .as_ref()
        .and_then(|(_, places)| placement_task_of(mission, places));
    let bound = [
        placement.map(|(bound, _)| bound),
        patrol_bound(mission),
        crate::bounds::visit_bound::visit_bound(mission),
    ]
    .into_iter()
    .flatten()
    .max();
    (bound, task)
}

/// The most regions a patrolled atom may have for [`patrol_bound`].
const MAX_PATROL_REGIONS: usize = 8;

/// For parts `G F R@a`, `G F R@b`, … of the task (one robot's own atoms,
/// at least two): every cycle of a lasso takes the robot to a region of
/// each and back, so its moves in the cycle cost at least the farthest
/// such round trip between two of them; the robots' moves add up, so the
/// sum over the robots, times the suffix weight, bounds the objective
/// (millionths).
pub fn patrol_bound(mission: &Mission) -> Option<u128> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).ok()?;
    let parts: Vec<FormulaId> = match store.node(f) {
        Node::And(xs) => xs.to_vec(),
        _ => vec![f],
    };
    let mut visits: Vec<Vec<Vec<usize>>> = vec![Vec::new(); mission.robots.len()];
    for part in parts {
        let Node::Globally(g) = store.node(part) else {
            continue;
        };
        let Node::Finally(x) = store.node(*g) else {
            continue;
        };
        let Node::Atom(a) = store.node(*x) else {
            continue;
        };
        let Ok(atom) = atoms::resolve(mission, store.atom_name(*a)) else {
            continue;
        };
        if let (Who::Robot(r), 1, false) = (atom.who, atom.at_least, atom.is_compound()) {
            if atom.regions.len() <= MAX_PATROL_REGIONS && !visits[r].contains(&atom.regions) {
                visits[r].push(atom.regions);
            }
        }
    }
    let mut total = 0u128;
    for (r, sets) in visits.iter().enumerate() {
        if sets.len() < 2 {
            continue;
        }
        // From each set to every region.
        let from: Vec<Vec<u64>> = sets
            .iter()
            .map(|set| {
                let mut best = vec![INF; mission.environment.regions.len()];
                for &q in set {
                    let d = crate::model::distances::class_costs(
                        mission,
                        r,
                        ltlteam_env::RegionId(q as u32),
                    );
                    for (b, x) in best.iter_mut().zip(d) {
                        *b = (*b).min(x);
                    }
                }
                best
            })
            .collect();
        let apart = |i: usize, j: usize| sets[j].iter().map(|&q| from[i][q]).min().unwrap_or(INF);
        let mut round = 0u64;
        for i in 0..sets.len() {
            for j in i + 1..sets.len() {
                let (a, b) = (apart(i, j), apart(j, i));
                if a >= INF || b >= INF {
                    // Never both: no plan, which the search says.
                    return None;
                }
                round = round.max(a + b);
            }
        }
        total += round as u128;
    }
    (total > 0).then(|| total * mission.objective.suffix_weight as u128)
}

/// For a task that holds a count (`F G goals>=n`, `F G C@g>=n`), the task
/// with the assignment's placement held too (`… & F G (g3 & g7 & …)`,
/// `C@g3` for a class's count): a stronger task, whose plans are plans of
/// the task, and one the router plans as single goals. `None` when no part
/// counts or the bound does not apply.
pub fn placement_task(mission: &Mission) -> Option<String> {
    placement_task_of(mission, &placed(mission)?.1)
}

/// [`placement_task`] from the assignment's placement.
fn placement_task_of(mission: &Mission, places: &[(bool, String)]) -> Option<String> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).ok()?;
    if places.iter().all(|(counted, _)| !counted) {
        return None;
    }
    let atoms: Vec<&str> = places.iter().map(|(_, a)| a.as_str()).collect();
    let held = format!("F G ({})", atoms.join(" & "));
    // The placement implies every count it fills; when the task holds
    // nothing else, it is the task to route.
    let parts: Vec<FormulaId> = match store.node(f) {
        Node::And(xs) => xs.to_vec(),
        _ => vec![f],
    };
    let only_holds = parts.iter().all(|&p| {
        matches!(store.node(p), Node::Finally(g) if matches!(store.node(*g), Node::Globally(_)))
    });
    Some(if only_holds {
        held
    } else {
        format!("({}) & {held}", mission.task)
    })
}

/// The bound and the goal atoms of the assignment's placement (with
/// whether the goal was a count).
fn placed(mission: &Mission) -> Option<(u128, Vec<(bool, String)>)> {
    let n = mission.robots.len();
    if n > MAX_ROBOTS {
        return None;
    }
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).ok()?;
    let names = held_atoms(&store, f);
    if names.is_empty() {
        return None;
    }
    let goals: Vec<Atom> = names
        .iter()
        .map(|a| atoms::resolve(mission, a).ok())
        .collect::<Option<_>>()?;
    // Goals that share a region could be served by one robot.
    let mut owner = vec![usize::MAX; mission.environment.regions.len()];
    for (k, g) in goals.iter().enumerate() {
        for &r in &g.regions {
            if owner[r] != usize::MAX {
                return None;
            }
            owner[r] = k;
        }
    }
    let needed: usize = goals.iter().map(|g| g.at_least).sum();
    if needed > n {
        return None;
    }
    let columns: Vec<(usize, usize)> = goals
        .iter()
        .enumerate()
        .flat_map(|(k, g)| g.regions.iter().map(move |&r| (k, r)))
        .collect();
    // Every goal one robot's single region: no choice to make, the bound
    // is the sum of their distances.
    let named = goals
        .iter()
        .all(|g| matches!(g.who, Who::Robot(_)) && g.regions.len() == 1 && g.at_least == 1);
    if named {
        let env = &mission.environment;
        let mut total = 0u128;
        let mut places = Vec::new();
        for g in &goals {
            let (Who::Robot(x), &[r]) = (g.who, &g.regions[..]) else {
                unreachable!("checked above");
            };
            let d = crate::model::distances::class_costs(mission, x, mission.robots[x].start)[r];
            if d >= INF {
                return None;
            }
            total += d as u128;
            places.push((
                false,
                format!("{}@{}", mission.robots[x].name, env.regions[r].name),
            ));
        }
        return Some((total * COST_SCALE as u128, places));
    }
    let dummies = n - needed;
    if columns.len() + dummies < n || n * (columns.len() + dummies) > MAX_PAIRS {
        return None;
    }
    let counts = |g: &Atom, i: usize| g.counts(mission, i);
    let cost: Vec<Vec<u64>> = (0..n)
        .map(|i| {
            let from = crate::model::distances::class_costs(mission, i, mission.robots[i].start);
            columns
                .iter()
                .map(|&(k, r)| if counts(&goals[k], i) { from[r] } else { INF })
                .chain(std::iter::repeat_n(0, dummies))
                .collect()
        })
        .collect();
    let picked = assignment(&cost)?;
    let mut total = 0u128;
    let mut places = Vec::new();
    let env = &mission.environment;
    for (i, &c) in picked.iter().enumerate() {
        let x = cost[i][c];
        if x >= INF {
            return None;
        }
        total += x as u128;
        if let Some(&(k, r)) = columns.get(c) {
            let g = &goals[k];
            let region = &env.regions[r].name;
            let atom = match g.who {
                Who::Anyone => region.clone(),
                Who::Robot(x) => format!("{}@{region}", mission.robots[x].name),
                Who::Class(cl) => format!("{}@{region}", mission.classes[cl.index()].name),
            };
            places.push((g.at_least > 1 || g.regions.len() > 1, atom));
        }
    }
    Some((total * COST_SCALE as u128, places))
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::five as mission;

    #[test]
    fn goals_held_together_cost_at_least_their_assignment() {
        // d and e: R2 and R3 go there (2 + 2), or R3 to d and R2 to e (1 + 3).
        assert_eq!(hold_bound(&mission("F G (d & e)")), Some(4_000_000));
        // The per-robot form.
        assert_eq!(hold_bound(&mission("F G R1@e & F G R3@a")), Some(6_000_000));
        // A count over a group: both ends, nearest robots R1 (0) and R3 (2).
        assert_eq!(hold_bound(&mission("F G ends>=2")), Some(2_000_000));
        // Other parts are left out; overlapping goals give none.
        assert_eq!(hold_bound(&mission("F G d & G F a")), Some(1_000_000));
        assert_eq!(hold_bound(&mission("F G (a & ends)")), None);
        // A visit forever: R3 one move to d (`visit_bound`).
        assert_eq!(hold_bound(&mission("G F d")), Some(1_000_000));
        // A count's placement: the ends, by R1 and R3.
        assert_eq!(
            placement_task(&mission("F G ends>=2")).as_deref(),
            Some("F G (a & e)")
        );
        assert_eq!(placement_task(&mission("F G (d & e)")), None);
        assert_eq!(hold_bound(&mission("F G (d | e)")), None);
    }
}
