//! Walks of the whole team at once, each robot through its waypoints to
//! its end region, planned one robot at a time in space and time around
//! the walks planned before it (prioritised planning: Silver,
//! "Cooperative Pathfinding", AIIDE 2005; the order changed when a robot
//! finds no way, as in [`crate::fleet::router`]).
//!
//! A robot's search is A* over (region, instant, waypoints done): moves
//! cost what the class says, waiting is free, and the bound is the
//! shortest way through the waypoints left. It keeps clear of the regions
//! and border crossings taken by earlier walks, of every region a robot
//! rests in after its walk, and of the starts of robots not yet planned
//! for the first two instants (they leave later walks' way after that);
//! it ends in its end region at an instant from which nobody passes there.
//! Every robot's walk starts at instant 0 and ends by the last one's end,
//! and the robots wait at their end regions after, so the walks make one
//! stretch of configurations from the starts to the ends: the prefix of a
//! tour plan (starts to homes), or a round of its cycle (homes to homes).

use crate::limits::Limits;
use crate::model::distances::{Distances, UNREACHABLE};
use ltlteam_env::Mission;
use rustc_hash::{FxHashMap, FxHashSet};
use std::borrow::Cow;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Distance fields already known, by (metric, source region).
pub(crate) type Fields = FxHashMap<(usize, usize), Box<[u32]>>;

/// One robot's walk: waypoints in order, then where it ends.
pub(crate) struct Leg {
    pub waypoints: Vec<usize>,
    pub end: usize,
}

/// Nodes one robot's search may store.
const MAX_NODES: usize = 400_000;
/// Orders tried: each after the last moved the robot that failed first.
const ATTEMPTS: usize = 16;

#[derive(Default)]
struct Table {
    taken: FxHashSet<(u16, u32)>,
    crossing: FxHashSet<(u16, u16, u32)>,
    /// The last instant each region is taken by a walk.
    last: FxHashMap<u16, u32>,
    /// Regions taken from an instant on, for good.
    rest: FxHashMap<u16, u32>,
}

impl Table {
    fn free(&self, r: u16, t: u32) -> bool {
        !self.taken.contains(&(r, t)) && self.rest.get(&r).is_none_or(|&f| t < f)
    }

    fn free_from(&self, r: u16, t: u32) -> bool {
        self.last.get(&r).is_none_or(|&l| l < t) && !self.rest.contains_key(&r)
    }

    fn add(&mut self, path: &[u16]) {
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.taken.insert((r, t));
            let l = self.last.entry(r).or_insert(t);
            *l = (*l).max(t);
            if t > 0 && path[t as usize - 1] != r {
                self.crossing.insert((path[t as usize - 1], r, t));
            }
        }
        let end = *path.last().expect("a path");
        self.rest.insert(end, path.len() as u32 - 1);
    }
}

/// The team's walks from `from` (a region per robot, distinct), each
/// robot through its leg, over the regions `allowed` for it: the
/// configurations from `from` to the ends, inclusive, and the moves' cost.
/// Robots are planned in `order`, its first `pinned` always first (a robot
/// that finds no way goes next after them in the next attempt). `None`
/// when no order tried gives a walk for all.
#[allow(clippy::too_many_arguments)]
pub(crate) fn walk_team(
    mission: &Mission,
    allowed: &[Vec<bool>],
    distances: &[&Distances],
    metric_of: &[usize],
    from: &[usize],
    legs: &[Leg],
    order: Vec<usize>,
    pinned: usize,
    known: Option<&Fields>,
    limits: &Limits,
) -> Option<(Vec<Vec<u16>>, u64)> {
    let n = from.len();
    let mut order = order;
    // Each robot's fields from its stops, kept across the attempts.
    let mut fields: Vec<Option<Vec<Cow<'_, [u32]>>>> = vec![None; n];
    let units: Vec<u32> = mission.classes.iter().map(class_unit).collect();
    for _ in 0..ATTEMPTS {
        let mut table = Table::default();
        for &s in from {
            table.taken.insert((s as u16, 0));
            table.taken.insert((s as u16, 1));
        }
        let mut paths: Vec<Vec<u16>> = vec![Vec::new(); n];
        let mut failed = None;
        for &i in &order {
            if limits.reached(0, 0).is_some() {
                return None;
            }
            let s = from[i] as u16;
            table.taken.remove(&(s, 0));
            table.taken.remove(&(s, 1));
            let d = distances[metric_of[i]];
            let own = fields[i].get_or_insert_with(|| {
                let stops = legs[i].waypoints.iter().chain([&legs[i].end]);
                stops
                    .map(|&s| match known.and_then(|k| k.get(&(metric_of[i], s))) {
                        Some(f) => Cow::Borrowed(&f[..]),
                        None => Cow::Owned(d.field(&[s]).into_vec()),
                    })
                    .collect()
            });
            let unit = units[mission.robots[i].class.index()];
            match search(
                mission,
                &allowed[i],
                own,
                i,
                from[i],
                &legs[i],
                &table,
                unit,
            ) {
                Some(path) => {
                    table.add(&path);
                    paths[i] = path;
                }
                None => {
                    failed = Some(i);
                    break;
                }
            }
        }
        let Some(i) = failed else {
            let length = paths.iter().map(Vec::len).max().unwrap_or(1);
            let mut cost = 0u64;
            let class = |i: usize| &mission.classes[mission.robots[i].class.index()].adjacency;
            for (i, p) in paths.iter().enumerate() {
                for w in p.windows(2) {
                    if w[0] != w[1] {
                        cost += class(i)[w[0] as usize]
                            .iter()
                            .find(|&&(q, _)| q.index() == w[1] as usize)?
                            .1;
                    }
                }
            }
            let configs = (0..length)
                .map(|t| {
                    paths
                        .iter()
                        .map(|p| p[t.min(p.len() - 1)])
                        .collect::<Vec<u16>>()
                })
                .collect();
            return Some((configs, cost));
        };
        let at = order.iter().position(|&j| j == i)?;
        if at < pinned {
            return None;
        }
        order.remove(at);
        order.insert(pinned, i);
    }
    None
}

/// Every robot from `from` straight to its end at once, by LaCAM over
/// PIBT ([`crate::fleet::pibt`]): for walks without waypoints in a crowd, where
/// no order of [`walk_team`] gives a walk for all. The same result
/// (configurations from `from` to `ends`, inclusive, and the moves'
/// cost); `None` when it gives up or a limit stops it.
#[allow(clippy::too_many_arguments)]
pub(crate) fn walk_team_at_once(
    mission: &Mission,
    allowed: &[Vec<bool>],
    distances: &[&Distances],
    metric_of: &[usize],
    from: &[usize],
    ends: &[usize],
    known: Option<&Fields>,
    limits: &Limits,
) -> Option<(Vec<Vec<u16>>, u64)> {
    let n = from.len();
    let env = &mission.environment;
    let class = |i: usize| mission.robots[i].class.index();
    let may_stay = crate::fleet::pibt::may_stay_by_class(mission);
    let to_end: Vec<Vec<u64>> = (0..n)
        .map(|i| {
            let d = distances[metric_of[i]];
            let own;
            let f: &[u32] = match known.and_then(|k| k.get(&(metric_of[i], ends[i]))) {
                Some(f) => f,
                None => {
                    own = d.field(&[ends[i]]);
                    &own
                }
            };
            f.iter()
                .map(|&x| if x == UNREACHABLE { u64::MAX } else { x as u64 })
                .collect()
        })
        .collect();
    if (0..n).any(|i| to_end[i][from[i]] == u64::MAX) {
        return None;
    }
    let problem = crate::fleet::pibt::Problem {
        adjacency: (0..n)
            .map(|i| &mission.classes[class(i)].adjacency[..])
            .collect(),
        may_stay: (0..n).map(|i| &may_stay[class(i)][..]).collect(),
        allowed: allowed.iter().map(|a| &a[..]).collect(),
        to_goal: to_end.iter().map(|f| &f[..]).collect(),
        starts: from.iter().map(|&r| r as u16).collect(),
        goals: ends.iter().map(|&r| r as u16).collect(),
        positive: crate::fleet::pibt::moves_cost(mission),
    };
    let max_nodes = (100_000_000 / n.max(1)).max(1000);
    let configs = crate::fleet::pibt::solve(&problem, env.regions.len(), max_nodes, &|| {
        limits.reached(0, 0).is_some()
    })?;
    let mut cost = 0u64;
    for w in configs.windows(2) {
        for i in 0..n {
            let (a, b) = (w[0][i], w[1][i]);
            if a != b {
                cost += mission.classes[class(i)].adjacency[a as usize]
                    .iter()
                    .find(|&&(q, _)| q.index() == b as usize)?
                    .1;
            }
        }
    }
    Some((configs, cost))
}

/// Robot `i`'s walk from `start` through its leg around `table` (`fields`:
/// the distances from each of its stops): its region at each instant
/// from 0 to its arrival (`unit`: the class's cheapest move).
#[allow(clippy::too_many_arguments)]
fn search(
    mission: &Mission,
    allowed: &[bool],
    fields: &[Cow<'_, [u32]>],
    i: usize,
    start: usize,
    leg: &Leg,
    table: &Table,
    unit: u32,
) -> Option<Vec<u16>> {
    let class = &mission.classes[mission.robots[i].class.index()];
    let env = &mission.environment;
    // Stops: the waypoints, then the end; the bound from each stop on.
    let stops: Vec<usize> = leg.waypoints.iter().copied().chain([leg.end]).collect();
    let mut after = vec![0u64; stops.len()];
    for k in (0..stops.len() - 1).rev() {
        let d = fields[k + 1][stops[k]];
        if d == UNREACHABLE {
            return None;
        }
        after[k] = after[k + 1] + d as u64;
    }
    let h = |r: usize, k: usize| -> Option<u64> {
        let d = fields[k][r];
        (d != UNREACHABLE).then(|| d as u64 + after[k])
    };
    // Waypoints reached by standing there.
    let advance = |r: usize, mut k: usize| {
        while k + 1 < stops.len() && stops[k] == r {
            k += 1;
        }
        k
    };
    let horizon = table.last.values().copied().max().unwrap_or(0)
        + 2 * h(start, advance(start, 0))?.min(1 << 20) as u32 / unit.max(1)
        + 64;
    // Nodes: (region, instant, stop), parent.
    let mut nodes: Vec<(u16, u32, u16, u32)> = Vec::new();
    let mut seen: FxHashSet<(u16, u32, u16)> = FxHashSet::default();
    let mut heap = BinaryHeap::new();
    let k0 = advance(start, 0);
    let h0 = h(start, k0)?;
    nodes.push((start as u16, 0, k0 as u16, u32::MAX));
    seen.insert((start as u16, 0, k0 as u16));
    heap.push(Reverse((h0, h0, 0u32, 0u64, 0usize)));
    while let Some(Reverse((_, hr, t, g, at))) = heap.pop() {
        let (r, _, k, _) = nodes[at];
        let (r, k) = (r as usize, k as usize);
        if hr == 0 && k == stops.len() - 1 && r == leg.end && table.free_from(r as u16, t) {
            let mut path = Vec::with_capacity(t as usize + 1);
            let mut x = at as u32;
            while x != u32::MAX {
                path.push(nodes[x as usize].0);
                x = nodes[x as usize].3;
            }
            path.reverse();
            return Some(path);
        }
        if t >= horizon || nodes.len() >= MAX_NODES {
            continue;
        }
        let stay = class
            .may_stay(env, ltlteam_env::RegionId(r as u32))
            .then_some((r, 0u64));
        let moves = class.adjacency[r]
            .iter()
            .filter(|(q, _)| allowed[q.index()])
            .map(|&(q, c)| (q.index(), c));
        for (q, c) in stay.into_iter().chain(moves) {
            let t1 = t + 1;
            if !table.free(q as u16, t1)
                || (q != r && table.crossing.contains(&(q as u16, r as u16, t1)))
            {
                continue;
            }
            let k1 = if q == stops[k] && k + 1 < stops.len() {
                advance(q, k + 1)
            } else {
                k
            };
            if !seen.insert((q as u16, t1, k1 as u16)) {
                continue;
            }
            let Some(hq) = h(q, k1) else { continue };
            let g1 = g + c;
            nodes.push((q as u16, t1, k1 as u16, at as u32));
            heap.push(Reverse((g1 + hq, hq, t1, g1, nodes.len() - 1)));
        }
    }
    None
}

/// The cheapest move of a class (for the horizon in instants).
fn class_unit(class: &ltlteam_env::Class) -> u32 {
    class
        .adjacency
        .iter()
        .flatten()
        .map(|&(_, c)| c)
        .min()
        .unwrap_or(1000)
        .min(u32::MAX as u64) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6 x 3 grid, crowded: twelve robots on the two outer rows trade
    /// rows. The walks at once end every robot at its end, step by step
    /// along the grid's edges, never two in one cell nor two swapping,
    /// and their cost is the moves made.
    #[test]
    fn the_team_at_once_reaches_its_ends_without_conflicts() {
        let (w, h) = (6usize, 3usize);
        let cell = |x: usize, y: usize| format!("c{x}_{y}");
        let starts: Vec<(usize, usize)> = (0..2 * w)
            .map(|k| (k % w, if k < w { 0 } else { 2 }))
            .collect();
        let m = crate::testing::grid((w, h), &starts, false, "G F c0_1", "1");
        let id = |x: usize, y: usize| m.environment.region(&cell(x, y)).unwrap().index();
        let n = 2 * w;
        let from: Vec<usize> = m.robots.iter().map(|r| r.start.index()).collect();
        // Each robot to the other outer row, mirrored.
        let ends: Vec<usize> = (0..n)
            .map(|k| {
                if k < w {
                    id(w - 1 - k, 2)
                } else {
                    id(2 * w - 1 - k, 0)
                }
            })
            .collect();
        let allowed = vec![vec![true; w * h]; n];
        let d = Distances::with_adjacency(&m.classes[0].adjacency, vec![true; w * h]);
        let metric_of = vec![0; n];
        let (configs, cost) = walk_team_at_once(
            &m,
            &allowed,
            &[&d],
            &metric_of,
            &from,
            &ends,
            None,
            &Limits::default(),
        )
        .expect("walked");
        let first: Vec<usize> = configs[0].iter().map(|&r| r as usize).collect();
        let last: Vec<usize> = configs
            .last()
            .unwrap()
            .iter()
            .map(|&r| r as usize)
            .collect();
        assert_eq!(first, from);
        assert_eq!(last, ends);
        let near = |a: u16, b: u16| {
            m.classes[0].adjacency[a as usize]
                .iter()
                .any(|&(q, _)| q.index() == b as usize)
        };
        let mut moves = 0;
        for step in configs.windows(2) {
            let (a, b) = (&step[0], &step[1]);
            let mut seen = std::collections::HashSet::new();
            for i in 0..n {
                assert!(seen.insert(b[i]), "two robots in one cell");
                assert!(a[i] == b[i] || near(a[i], b[i]), "a jump");
                moves += (a[i] != b[i]) as u64;
                for j in 0..n {
                    assert!(
                        i == j || !(a[i] == b[j] && a[j] == b[i] && a[i] != a[j]),
                        "a swap"
                    );
                }
            }
        }
        assert_eq!(cost, moves * ltlteam_env::COST_SCALE);
    }
}
