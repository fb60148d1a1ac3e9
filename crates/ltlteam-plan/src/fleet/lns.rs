//! Large-neighbourhood search over a routed plan (Li, Chen, Harabor,
//! Stuckey and Koenig, "Anytime Multi-Agent Path Finding via Large
//! Neighborhood Search", IJCAI 2021): take a few robots out, route them
//! again one at a time through space and time around the others' fixed
//! paths, and keep the new paths when their moves cost less.
//!
//! Each robot keeps its goal (the routed plan's final configuration, which
//! the task asked for), so only the way there changes; the caller sends
//! the result to the verifier like every routed plan. The neighbourhoods
//! alternate between the robot delayed most (with the robots on or parked
//! along its shortest way) and robots drawn at random; the draws come from
//! a seeded generator, so a run with the same budget gives the same plan.

use crate::fleet::reservations::{route, Reservations};
use crate::model::draws::Draws;
use crate::model::team::TeamSpec;

/// A robot's route in a neighbourhood gives up after this many nodes.
const LNS_EXPANDED: usize = 200_000;

/// What the search reads of the team, per robot.
pub(crate) struct Fleet<'a> {
    pub spec: &'a TeamSpec<'a>,
    /// Per robot, its class index.
    pub class: Vec<usize>,
    pub allowed: &'a [Vec<bool>],
    pub to_goal: &'a [Vec<u64>],
    pub starts: &'a [u16],
    pub goals: &'a [u16],
}

/// How long the search may go on.
pub(crate) struct Budget<'a> {
    /// At most this many neighbourhoods.
    pub iterations: usize,
    /// Stop after this many neighbourhoods in a row without a gain.
    pub stall: usize,
    /// Robots per neighbourhood.
    pub size: usize,
    /// Whether a limit of the run was reached.
    pub stop: &'a dyn Fn() -> bool,
}

/// Figures of one run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Figures {
    pub iterations: usize,
    pub improved: usize,
}

/// Each robot's path from the configurations: up to the last arrival at
/// its goal (it stays there after).
pub(crate) fn paths_of(configs: &[Vec<u16>], goals: &[u16]) -> Vec<Vec<u16>> {
    (0..goals.len())
        .map(|i| {
            let last = configs
                .iter()
                .rposition(|c| c[i] != goals[i])
                .map_or(0, |t| t + 1);
            configs[..=last.min(configs.len() - 1)]
                .iter()
                .map(|c| c[i])
                .collect()
        })
        .collect()
}

/// The configurations of the paths, every robot staying at its last
/// region once its path ends.
pub(crate) fn configs_of(paths: &[Vec<u16>]) -> Vec<Vec<u16>> {
    let steps = paths.iter().map(Vec::len).max().unwrap_or(1);
    (0..steps)
        .map(|t| paths.iter().map(|p| p[t.min(p.len() - 1)]).collect())
        .collect()
}

/// A shortest way from `start` down the distance `field` (to 0), through
/// the `allowed` regions of `adjacency`, the first fitting neighbour taken
/// at each step: its regions, `start` first.
pub(crate) fn shortest_way(
    adjacency: &[Vec<(ltlteam_env::RegionId, u64)>],
    allowed: &[bool],
    field: &[u64],
    start: u16,
) -> Vec<u16> {
    let mut way = vec![start];
    let mut at = start as usize;
    while field[at] > 0 && way.len() <= field.len() {
        let next = adjacency[at]
            .iter()
            .find(|&&(q, c)| allowed[q.index()] && field[q.index()].saturating_add(c) == field[at]);
        match next {
            Some(&(q, _)) => {
                at = q.index();
                way.push(q.0 as u16);
            }
            None => break,
        }
    }
    way
}

/// The cost of the moves along `path` for a robot of `class`.
pub(crate) fn path_cost(spec: &TeamSpec<'_>, class: usize, path: &[u16]) -> u64 {
    let adjacency = &spec.classes[class].adjacency;
    path.windows(2)
        .filter(|w| w[0] != w[1])
        .map(|w| {
            adjacency[w[0] as usize]
                .iter()
                .find(|&&(q, _)| q.0 as u16 == w[1])
                .map_or(crate::model::assignment::INF, |&(_, c)| c)
        })
        .sum()
}

/// Improves `paths` (one per robot, each from its start to its goal, free
/// of conflicts) within `budget`; the paths and figures.
pub(crate) fn improve(
    fleet: &Fleet<'_>,
    mut paths: Vec<Vec<u16>>,
    budget: &Budget<'_>,
) -> (Vec<Vec<u16>>, Figures) {
    let n = paths.len();
    let mut figures = Figures::default();
    if n < 2 || budget.size == 0 {
        return (paths, figures);
    }
    let spec = fleet.spec;
    let regions = spec.env.regions.len();
    let horizon = (regions as u32)
        .saturating_mul(2)
        .saturating_add(4 * n as u32 + 64);
    let mut costs: Vec<u64> = (0..n)
        .map(|i| path_cost(spec, fleet.class[i], &paths[i]))
        .collect();
    let mut taken = Reservations::default();
    for p in &paths {
        taken.add(p);
    }
    let mut draws = Draws(0x6c74_6c74_6561_6d31 ^ n as u64);
    let mut tabu = vec![false; n];
    let mut since_gain = 0;
    let size = budget.size.min(n);
    let mut visitors: Vec<Vec<u32>> = vec![Vec::new(); regions];
    for it in 0..budget.iterations {
        if since_gain >= budget.stall || (budget.stop)() {
            break;
        }
        figures.iterations += 1;
        // The neighbourhood.
        let mut hood: Vec<usize> = Vec::with_capacity(size);
        let delay = |i: usize| costs[i].saturating_sub(fleet.to_goal[i][fleet.starts[i] as usize]);
        if it % 2 == 0 {
            let worst = (0..n)
                .filter(|&i| !tabu[i] && delay(i) > 0)
                .max_by_key(|&i| (delay(i), std::cmp::Reverse(i)));
            let Some(a) = worst.or_else(|| {
                tabu.iter_mut().for_each(|t| *t = false);
                (0..n)
                    .filter(|&i| delay(i) > 0)
                    .max_by_key(|&i| (delay(i), std::cmp::Reverse(i)))
            }) else {
                break;
            };
            tabu[a] = true;
            hood.push(a);
            // Who passes or parks along its shortest way.
            for v in visitors.iter_mut() {
                v.clear();
            }
            for (j, p) in paths.iter().enumerate() {
                for &r in p {
                    let list = &mut visitors[r as usize];
                    if list.last() != Some(&(j as u32)) {
                        list.push(j as u32);
                    }
                }
            }
            let way = shortest_way(
                &spec.classes[fleet.class[a]].adjacency,
                &fleet.allowed[a],
                &fleet.to_goal[a],
                fleet.starts[a],
            );
            for &at in &way {
                for &j in &visitors[at as usize] {
                    if hood.len() < size && !hood.contains(&(j as usize)) {
                        hood.push(j as usize);
                    }
                }
            }
        }
        while hood.len() < size {
            let j = draws.below(n);
            if !hood.contains(&j) {
                hood.push(j);
            }
        }
        // Route them again, in a random order.
        for k in (1..hood.len()).rev() {
            hood.swap(k, draws.below(k + 1));
        }
        let old: u64 = hood.iter().map(|&i| costs[i]).sum();
        for &i in &hood {
            taken.remove(&paths[i]);
        }
        let mut fresh: Vec<(usize, Vec<u16>, u64)> = Vec::with_capacity(hood.len());
        let mut total = 0u64;
        let mut failed = false;
        for (k, &i) in hood.iter().enumerate() {
            // The robots still to route hold their starts for two instants.
            for &j in &hood[k + 1..] {
                taken.claim_start(fleet.starts[j]);
            }
            let found = route(
                spec,
                fleet.class[i],
                &fleet.allowed[i],
                fleet.starts[i],
                fleet.goals[i],
                &fleet.to_goal[i],
                &taken,
                horizon,
                LNS_EXPANDED,
                budget.stop,
            );
            for &j in &hood[k + 1..] {
                taken.release_start(fleet.starts[j]);
            }
            let Some((path, c)) = found else {
                failed = true;
                break;
            };
            total += c;
            taken.add(&path);
            fresh.push((i, path, c));
            if total >= old {
                failed = true;
                break;
            }
        }
        if failed || total >= old {
            for (_, p, _) in &fresh {
                taken.remove(p);
            }
            for &i in &hood {
                taken.add(&paths[i]);
            }
            since_gain += 1;
            continue;
        }
        for (i, p, c) in fresh {
            paths[i] = p;
            costs[i] = c;
        }
        figures.improved += 1;
        since_gain = 0;
    }
    (paths, figures)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::atoms::resolve;

    /// A 5 x 3 grid: robot R0 takes the long way round to its goal while
    /// R1 sits still; the search finds the short way and keeps R1 put.
    #[test]
    fn a_detour_is_routed_again() {
        let cell = |x: usize, y: usize| format!("c{x}_{y}");
        let mut regions = Vec::new();
        let mut edges = Vec::new();
        for y in 0..3 {
            for x in 0..5 {
                regions.push(cell(x, y));
                if x + 1 < 5 {
                    edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
                }
                if y + 1 < 3 {
                    edges.push(format!("[{}, {}]", cell(x, y), cell(x, y + 1)));
                }
            }
        }
        let text = format!(
            "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n  - {{name: R0, start: c0_0}}\n  - {{name: R1, start: c4_2}}\ntask: \"F G (R0@c4_0 & R1@c4_2)\"\n",
            regions.join(", "),
            edges.join(", ")
        );
        let m = ltlteam_env::parse_mission(&text).unwrap();
        let atoms = vec![resolve(&m, "R0@c4_0").unwrap()];
        let spec = TeamSpec::new(&m, &atoms, &[true, true]);
        let id = |x: usize, y: usize| m.environment.region(&cell(x, y)).unwrap().0 as u16;
        let field = |g: u16| -> Vec<u64> {
            let d = crate::model::distances::class_costs(&m, 0, ltlteam_env::RegionId(g as u32));
            d.into_iter().collect()
        };
        let (g0, g1) = (id(4, 0), id(4, 2));
        let to_goal = vec![field(g0), field(g1)];
        let allowed = vec![vec![true; regions.len()]; 2];
        let starts = [id(0, 0), id(4, 2)];
        let goals = [g0, g1];
        // Down, along the middle row and up: 6 moves where 4 do.
        let long: Vec<u16> = vec![
            id(0, 0),
            id(0, 1),
            id(1, 1),
            id(2, 1),
            id(3, 1),
            id(3, 0),
            id(4, 0),
        ];
        let paths = vec![long.clone(), vec![g1]];
        let configs = configs_of(&paths);
        assert_eq!(paths_of(&configs, &goals), paths);
        let fleet = Fleet {
            spec: &spec,
            class: vec![0, 0],
            allowed: &allowed,
            to_goal: &to_goal,
            starts: &starts,
            goals: &goals,
        };
        let budget = Budget {
            iterations: 20,
            stall: 10,
            size: 2,
            stop: &|| false,
        };
        let (better, figures) = improve(&fleet, paths.clone(), &budget);
        assert!(figures.improved >= 1, "{figures:?}");
        assert_eq!(path_cost(&spec, 0, &long), 6 * ltlteam_env::COST_SCALE);
        assert_eq!(path_cost(&spec, 0, &better[0]), 4 * ltlteam_env::COST_SCALE);
        assert_eq!(better[1], vec![g1]);
        assert_eq!(better[0].last(), Some(&g0));
    }
}
