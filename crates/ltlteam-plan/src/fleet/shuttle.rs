//! Shuttles: routed plans whose cycle moves, a robot serving two demands by
//! walking between them; and the walks of one robot through waypoints, the
//! others stepping aside.

use crate::fleet::router::{demands, Clear, Router};
use crate::model::atoms::{Atom, Who};
use crate::model::distances::{Distances, UNREACHABLE};
use crate::outcome::Walk;
use ltlteam_env::Mission;
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// At most this many pairs of demands are tried for each further shuttle.
const MAX_PAIRS: usize = 6;
/// At most this many shuttles.
const MAX_SHUTTLES: usize = 4;
/// Shuttles are tried only for labels of at most this many demands.
const MAX_SHUTTLE_DEMANDS: usize = 64;

/// Plans where robots serve two demands each, shuttling between them, each
/// cheaper (prefix plus the suffix weight times the cycle) than the one
/// before, the first cheaper than `better_than` (millionths). Shuttles are
/// added greedily, the nearest pairs of demands tried first (each of one
/// robot, some robot eligible for both: a named robot patrols two of its
/// own); `accept` is the verifier's verdict, and each verified plan
/// cheaper than the last goes to `emit` at once.
pub fn shuttle(
    router: &Router<'_, '_>,
    better_than: u128,
    accept: &mut dyn FnMut(&Walk) -> bool,
    emit: &mut dyn FnMut(&Walk),
) {
    let (mission, spec) = (router.mission, router.spec);
    let objective = |s: &Walk| objective_of(mission, s);
    let Some((label, items)) = first_demands(router) else {
        return;
    };
    // Demands of one robot, and pairs of them one robot may serve both.
    let single = |p: &Atom| p.at_least == 1;
    let n = mission.robots.len();
    let shared = |a: &Atom, b: &Atom| (0..n).any(|i| a.counts(mission, i) && b.counts(mission, i));
    // Pairs (kept, dropped) by the distance between their regions.
    let unit = Distances::with_adjacency(&spec.classes[0].adjacency, router.allowed[0].clone());
    let mut pairs: Vec<(u64, usize, usize)> = Vec::new();
    for (ka, &a) in items.iter().enumerate() {
        if !single(a) {
            continue;
        }
        let field_a = unit.field(&a.regions);
        for (kb, &b) in items.iter().enumerate() {
            if ka == kb || std::ptr::eq(a, b) || !single(b) || !shared(a, b) {
                continue;
            }
            let d = b
                .regions
                .iter()
                .map(|&r| field_a[r])
                .filter(|&d| d != UNREACHABLE)
                .min();
            if let Some(d) = d {
                pairs.push((d as u64, ka, kb));
            }
        }
    }
    // Two demands of one named robot first: no resting plan serves both.
    let forced = |ka: usize, kb: usize| matches!((items[ka].who, items[kb].who), (Who::Robot(x), Who::Robot(y)) if x == y);
    pairs.sort_unstable_by_key(|&(d, ka, kb)| (!forced(ka, kb), d, ka, kb));
    let mut chosen: Vec<Shuttle> = Vec::new();
    let mut bar = better_than;
    // The last plan emitted: each round's candidates go out as soon as
    // they beat it.
    let mut emitted = better_than;
    while chosen.len() < MAX_SHUTTLES {
        // Pairs whose items are in no chosen pair.
        let fresh = |&&(_, ka, kb): &&(u64, usize, usize)| {
            chosen
                .iter()
                .all(|c| c.kept != ka && c.kept != kb && c.dropped != ka && c.dropped != kb)
        };
        let mut round: Option<((Walk, Vec<Shuttle>), Shuttle)> = None;
        for &(_, ka, kb) in pairs.iter().filter(fresh).take(MAX_PAIRS) {
            // A named robot's own pair: also as a round from wherever it
            // rests (the start, often), not parked on either.
            for round_trip in [false, true] {
                if round_trip && !forced(ka, kb) {
                    continue;
                }
                let shuttle = Shuttle {
                    kept: ka,
                    dropped: kb,
                    round_trip,
                };
                let mut pick = chosen.clone();
                pick.push(shuttle);
                // The walks' ways kept clear first (the crowd rests off
                // them), then the team resting as it may (who is in the
                // way steps aside): either may be the cheaper.
                for keep_clear in [true, false] {
                    if router.stopped() {
                        return;
                    }
                    let Some(candidate) = shuttles_for(router, label, &items, &pick, keep_clear)
                    else {
                        continue;
                    };
                    let c = objective(&candidate);
                    let cheaper =
                        c < bar && round.as_ref().is_none_or(|(r, _)| c < objective(&r.0));
                    if cheaper && accept(&candidate) {
                        if c < emitted {
                            emitted = c;
                            emit(&Walk {
                                at: std::time::Instant::now(),
                                ..candidate.clone()
                            });
                        }
                        round = Some(((candidate, pick.clone()), shuttle));
                    }
                }
            }
        }
        let Some(((best, _), pair)) = round else {
            break;
        };
        bar = objective(&best);
        chosen.push(pair);
        if router.stopped() {
            break;
        }
    }
}

/// A walk's objective (millionths) under the mission's suffix weight.
fn objective_of(mission: &Mission, w: &Walk) -> u128 {
    crate::outcome::Plan::objective_of(w.prefix_cost, w.cycle_cost, mission.objective.suffix_weight)
}

/// The first label and its demands (as in `park_on`), where shuttles and
/// tours are tried: lassos that may be entered anywhere (a shuttle's cycle
/// is not entered at an accepting state), labels of a few demands.
fn first_demands<'a>(router: &Router<'a, '_>) -> Option<(ltlteam_automata::Cube, Vec<&'a Atom>)> {
    if router.mission.objective.lasso != ltlteam_env::LassoMode::Free {
        return None;
    }
    let &label = router.labels.first()?;
    let items = demands(router.atoms, label);
    (items.len() <= MAX_SHUTTLE_DEMANDS).then_some((label, items))
}

/// At most this many sets of demands are tried as tours.
const MAX_TOURS: usize = 6;
/// At most this many robots are tried as the walker of each tour.
const MAX_WALKERS: usize = 2;

/// Plans where one robot walks a round through two or three demands of
/// the first label while the team rests on the others, entering the round
/// where it lies nearest: with three robots and `F (a & b & G F (c & d &
/// F (e & d)))`, two rest on `a` and `d` and the third goes round `b`, `c`
/// and `e` (the prefix's `a & b` is met in the cycle). Each verified plan
/// cheaper than `better_than` and than the last goes to `emit`; sets of
/// demands whose round is shortest are tried first.
pub fn tour(
    router: &Router<'_, '_>,
    better_than: u128,
    accept: &mut dyn FnMut(&Walk) -> bool,
    emit: &mut dyn FnMut(&Walk),
) {
    let (mission, spec) = (router.mission, router.spec);
    let objective = |s: &Walk| objective_of(mission, s);
    let Some((label, items)) = first_demands(router).filter(|(_, items)| items.len() >= 2) else {
        return;
    };
    let n = mission.robots.len();
    let unit = Distances::with_adjacency(&spec.classes[0].adjacency, router.allowed[0].clone());
    let fields: Vec<Box<[u32]>> = items.iter().map(|a| unit.field(&a.regions)).collect();
    // Between two items, the least distance of their regions.
    let apart = |k: usize, l: usize| -> Option<u64> {
        items[l]
            .regions
            .iter()
            .map(|&r| fields[k][r])
            .filter(|&d| d != UNREACHABLE)
            .min()
            .map(u64::from)
    };
    let single: Vec<usize> = (0..items.len())
        .filter(|&k| items[k].at_least == 1)
        .collect();
    // Sets of two or three items some robot may serve all of, with the
    // shortest round through them in its order.
    let mut sets: Vec<(u64, Vec<usize>)> = Vec::new();
    let serves = |set: &[usize]| (0..n).any(|i| set.iter().all(|&k| items[k].counts(mission, i)));
    for (x, &k) in single.iter().enumerate() {
        for (y, &l) in single.iter().enumerate().skip(x + 1) {
            let Some(kl) = apart(k, l) else { continue };
            sets.push((2 * kl, vec![k, l]));
            for &m in &single[y + 1..] {
                if let (Some(lm), Some(mk)) = (apart(l, m), apart(m, k)) {
                    // Both directions round three items cost the same.
                    sets.push((kl + lm + mk, vec![k, l, m]));
                }
            }
        }
    }
    // The walker and a robot for each other item.
    sets.retain(|(_, set)| items.len() - set.len() < n);
    sets.sort();
    let chosen = sets
        .into_iter()
        .filter(|(_, set)| serves(set))
        .take(MAX_TOURS);
    let mut bar = better_than;
    for (_, set) in chosen {
        if router.stopped() {
            return;
        }
        let Some((rest, _, _)) = router.park_on(label, &set, None, &mut |_| {}) else {
            continue;
        };
        let Some(last) = rest.configs.last().cloned() else {
            continue;
        };
        // The round's regions, robots ignored: a shortest way between
        // each item and the next, from the regions nearest each other.
        let Some(round) = round_regions(router, &items, &set) else {
            continue;
        };
        // Walkers: robots on no other item's region, eligible for the
        // set, nearest the round first.
        let on_round = unit.field(&round.iter().map(|&(r, _)| r).collect::<Vec<_>>());
        let held = |r: usize| {
            (0..items.len())
                .filter(|k| !set.contains(k))
                .any(|k| items[k].regions.contains(&r))
        };
        let mut walkers: Vec<(u32, usize)> = (0..n)
            .filter(|&i| {
                !held(last[i] as usize) && set.iter().all(|&k| items[k].counts(mission, i))
            })
            .map(|i| (on_round[last[i] as usize], i))
            .filter(|&(d, _)| d != UNREACHABLE)
            .collect();
        walkers.sort_unstable();
        for &(_, i) in walkers.iter().take(MAX_WALKERS) {
            let Some(candidate) = toured(router, &items, &set, &rest, &last, i, &round) else {
                continue;
            };
            let c = objective(&candidate);
            if c < bar && accept(&candidate) {
                bar = c;
                emit(&candidate);
            }
        }
    }
}

/// The round through the items `set` in turn and back, robots ignored:
/// each region of it with the index (into `set`) of the item it goes to
/// next, the items' regions included (each with its next one).
fn round_regions(
    router: &Router<'_, '_>,
    items: &[&Atom],
    set: &[usize],
) -> Option<Vec<(usize, usize)>> {
    let taken = vec![false; router.mission.environment.regions.len()];
    // Robot 0's class: the round is only a guide; the walker's own walk
    // is made with its own.
    let mut at: Vec<usize> = items[set[0]].regions.clone();
    let mut out = Vec::new();
    for s in 0..set.len() {
        let next = (s + 1) % set.len();
        let way = shortest_way(router, 0, &at, &items[set[next]].regions, &taken);
        if way.is_empty() {
            return None;
        }
        // `way` runs from the next item back to here: all but its first
        // (the next item's region) lead to `next`.
        for &r in way.iter().skip(1).rev() {
            out.push((r, next));
        }
        at = vec![way[0]];
    }
    Some(out)
}

/// The plan where robot `i` walks from its resting region in `last` (the
/// end of `rest`) to the region of `round` nearest it, then round the
/// items from there and back, the others resting.
fn toured(
    router: &Router<'_, '_>,
    items: &[&Atom],
    set: &[usize],
    rest: &crate::fleet::router::Routed,
    last: &[u16],
    i: usize,
    round: &[(usize, usize)],
) -> Option<Walk> {
    let mission = router.mission;
    let class = &mission.classes[mission.robots[i].class.index()].adjacency;
    let d = Distances::with_adjacency(class, router.allowed[i].clone());
    let from = d.field(&[last[i] as usize]);
    let taken: Vec<bool> = {
        let mut t = vec![false; mission.environment.regions.len()];
        for (j, &r) in last.iter().enumerate() {
            if j != i {
                t[r as usize] = true;
            }
        }
        t
    };
    // The entry: the nearest region of the round that no one rests on.
    let (entry, next) = round
        .iter()
        .copied()
        .filter(|&(r, _)| !taken[r] && from[r] != UNREACHABLE)
        .min_by_key(|&(r, _)| (from[r], r))?;
    let mut configs = rest.configs.clone();
    let mut prefix_cost = rest.cost;
    let mut start = last.to_vec();
    if entry != last[i] as usize {
        let (cost, walk) = walk_through(mission, &router.allowed, last, i, &[], entry, true)?;
        configs.extend(walk.into_iter().skip(1));
        prefix_cost += cost;
        start[i] = entry as u16;
        configs.push(start.clone());
    }
    // From the entry, the items in turn from the one it leads to.
    let targets: Vec<&[usize]> = (0..set.len())
        .map(|j| items[set[(next + j) % set.len()]].regions.as_slice())
        .collect();
    let (cycle_cost, cycle) = walk_round(router, &start, i, &targets)?;
    Some(Walk {
        configs,
        cycle,
        prefix_cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}

/// One robot's part of a shuttled cycle: from its resting region on item
/// `kept` out to item `dropped` and back, or, as a `round_trip` (a named
/// robot's own two items), from wherever it rests to both and back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Shuttle {
    kept: usize,
    dropped: usize,
    round_trip: bool,
}

/// The plan with a shuttle for each pair of `label`'s demand items: the
/// team rests on the other items, then each shuttle robot in turn goes out
/// to its dropped item (or items) and back.
fn shuttles_for(
    router: &Router<'_, '_>,
    label: ltlteam_automata::Cube,
    items: &[&Atom],
    pairs: &[Shuttle],
    keep_clear: bool,
) -> Option<Walk> {
    let mission = router.mission;
    let dropped: Vec<usize> = pairs
        .iter()
        .flat_map(|p| [Some(p.dropped), p.round_trip.then_some(p.kept)])
        .flatten()
        .collect();
    // With `keep_clear`, the walks' ways are kept clear of robots without
    // a demand (they rest elsewhere: a move or two once rather than
    // stepping aside every round).
    let clear = keep_clear.then(|| corridors(router, items, pairs));
    let (rest, _, _) = router.park_on(label, &dropped, clear.as_ref(), &mut |_| {})?;
    let last = rest.configs.last()?.clone();
    let mut used = vec![false; last.len()];
    let mut cycle = Vec::new();
    let mut cycle_cost = 0;
    for p in pairs {
        let (a, b) = (items[p.kept], items[p.dropped]);
        if p.round_trip {
            // The named robot, from its resting region to a region of
            // each item and back.
            let Who::Robot(i) = a.who else {
                return None;
            };
            let at = last[i] as usize;
            if used[i] || a.regions.contains(&at) || b.regions.contains(&at) {
                return None;
            }
            let (cost, configs) = walk_round(router, &last, i, &[&a.regions, &b.regions])?;
            used[i] = true;
            cycle_cost += cost;
            cycle.extend(configs);
            continue;
        }
        // A robot resting on a region of atom a, out to a region of atom b
        // and back, the cheapest.
        let mut found: Option<(u64, Vec<Vec<u16>>, usize)> = None;
        for (i, &at) in last.iter().enumerate() {
            if used[i]
                || !a.regions.contains(&(at as usize))
                || !a.counts(mission, i)
                || !b.counts(mission, i)
            {
                continue;
            }
            if let Some((cost, configs)) = walk_round(router, &last, i, &[&b.regions]) {
                if found.as_ref().is_none_or(|f| cost < f.0) {
                    found = Some((cost, configs, i));
                }
            }
        }
        let (cost, configs, robot) = found?;
        used[robot] = true;
        cycle_cost += cost;
        cycle.extend(configs);
    }
    Some(Walk {
        configs: rest.configs,
        cycle,
        prefix_cost: rest.cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}

/// The regions on the shuttles' shortest ways (robots ignored): for a
/// round trip from the named robot's start to its two items and back, for
/// a shuttle between its two items; and the walkers of the round trips,
/// who may rest on them.
fn corridors(router: &Router<'_, '_>, items: &[&Atom], pairs: &[Shuttle]) -> Clear {
    let mission = router.mission;
    let mut clear = Clear {
        regions: vec![false; mission.environment.regions.len()],
        walkers: Vec::new(),
    };
    // Where the team starts: a way through fewer of them moves fewer
    // robots off it.
    let mut taken = vec![false; mission.environment.regions.len()];
    for &s in &router.starts {
        taken[s as usize] = true;
    }
    for p in pairs {
        let (a, b) = (items[p.kept], items[p.dropped]);
        let walker = match a.who {
            Who::Robot(i) if p.round_trip => Some(i),
            _ => (0..mission.robots.len()).find(|&i| a.counts(mission, i) && b.counts(mission, i)),
        };
        let Some(i) = walker else { continue };
        let start = router.starts[i] as usize;
        let legs: Vec<(&[usize], &[usize])> = if p.round_trip {
            clear.walkers.push(i);
            vec![
                (std::slice::from_ref(&start), &a.regions),
                (&a.regions, &b.regions),
                (&b.regions, std::slice::from_ref(&start)),
            ]
        } else {
            vec![(&a.regions, &b.regions)]
        };
        for (from, to) in legs {
            for r in shortest_way(router, i, from, to, &taken) {
                clear.regions[r] = true;
            }
        }
    }
    clear
}

/// The regions of robot `i`'s shortest way from a region of `from` to one
/// of `to` (the others ignored), both ends included; of the shortest, one
/// through the fewest `taken` regions. Empty when there is none or `to`
/// is empty.
fn shortest_way(
    router: &Router<'_, '_>,
    i: usize,
    from: &[usize],
    to: &[usize],
    taken: &[bool],
) -> Vec<usize> {
    let mission = router.mission;
    let class = &mission.classes[mission.robots[i].class.index()].adjacency;
    let regions = mission.environment.regions.len();
    if to.is_empty() {
        return Vec::new();
    }
    // Lengths, then taken regions on the way.
    let mut dist = vec![(u64::MAX, u32::MAX); regions];
    let mut parent = vec![usize::MAX; regions];
    let mut heap = BinaryHeap::new();
    for &f in from {
        if router.allowed[i][f] {
            dist[f] = (0, 0);
            heap.push(Reverse(((0u64, 0u32), f)));
        }
    }
    while let Some(Reverse((d, v))) = heap.pop() {
        if d > dist[v] {
            continue;
        }
        if to.contains(&v) {
            let mut way = vec![v];
            let mut at = v;
            while parent[at] != usize::MAX {
                at = parent[at];
                way.push(at);
            }
            return way;
        }
        for &(w, c) in &class[v] {
            let w = w.index();
            let nd = (
                d.0 + c,
                d.1 + u32::from(taken[w] && w != router.starts[i] as usize),
            );
            if router.allowed[i][w] && nd < dist[w] {
                dist[w] = nd;
                parent[w] = v;
                heap.push(Reverse((nd, w)));
            }
        }
    }
    Vec::new()
}

/// Robot `i`'s closed walk from its resting region in `last` through a
/// region of each of `targets` in turn and back, the others resting: the
/// configurations of one round (the resting one first) and the moves'
/// cost (thousandths). A robot resting in its way steps aside to a free
/// neighbour off the walk as the walker comes and back as it leaves (the
/// walker follows it in; nobody swaps), when that is cheaper than going
/// round; the walk that goes round them all is tried when no way past
/// them is found.
fn walk_round(
    router: &Router<'_, '_>,
    last: &[u16],
    i: usize,
    targets: &[&[usize]],
) -> Option<(u64, Vec<Vec<u16>>)> {
    walk_round_with(router, last, i, targets, true)
        .or_else(|| walk_round_with(router, last, i, targets, false))
}

fn walk_round_with(
    router: &Router<'_, '_>,
    last: &[u16],
    i: usize,
    targets: &[&[usize]],
    step_aside: bool,
) -> Option<(u64, Vec<Vec<u16>>)> {
    let home = last[i] as usize;
    walk_through(
        router.mission,
        &router.allowed,
        last,
        i,
        targets,
        home,
        step_aside,
    )
}

/// Robot `i`'s walk from its region in `last` through a region of each of
/// `targets` in turn to `end`, the others resting (stepping aside as in
/// [`walk_round`] when `step_aside`), over the regions `allowed` for each
/// robot: the configurations from `last` on, all but the one at `end`,
/// and the moves' cost (thousandths). `None` when there is no such walk,
/// when it is empty, or when `end` is taken by a resting robot.
pub(crate) fn walk_through(
    mission: &Mission,
    allowed: &[Vec<bool>],
    last: &[u16],
    i: usize,
    targets: &[&[usize]],
    end: usize,
    step_aside: bool,
) -> Option<(u64, Vec<Vec<u16>>)> {
    let regions = mission.environment.regions.len();
    let adjacency = |j: usize| &mission.classes[mission.robots[j].class.index()].adjacency;
    let mut resting: Vec<Option<usize>> = vec![None; regions];
    for (j, &r) in last.iter().enumerate() {
        resting[r as usize] = Some(j);
    }
    // The free neighbours robot `j` resting at `r` may step aside to.
    let resting = &resting;
    let sides = |j: usize, r: usize| {
        adjacency(j)[r]
            .iter()
            .filter(move |&&(y, _)| resting[y.index()].is_none() && allowed[j][y.index()])
            .map(|&(y, c)| (c, y.index()))
    };
    let class = adjacency(i);
    let home = last[i] as usize;
    if end != home && resting[end].is_some() {
        return None;
    }
    let mut walk = vec![home];
    for &to in targets.iter().chain(std::iter::once(&&[end][..])) {
        let from = *walk.last()?;
        // Dijkstra from `from` to the nearest region of `to`; none needed
        // when it is there already.
        if to.contains(&from) {
            continue;
        }
        let mut dist = vec![u64::MAX; regions];
        let mut parent = vec![usize::MAX; regions];
        let mut heap = BinaryHeap::new();
        dist[from] = 0;
        heap.push(Reverse((0u64, from)));
        let mut reached = None;
        while let Some(Reverse((d, v))) = heap.pop() {
            if d > dist[v] {
                continue;
            }
            if to.contains(&v) {
                reached = Some(v);
                break;
            }
            for &(w, c) in &class[v] {
                let w = w.index();
                if !allowed[i][w] {
                    continue;
                }
                let extra = match resting[w] {
                    Some(j) if j != i => {
                        if !step_aside {
                            continue;
                        }
                        // Two free neighbours besides the one the walker
                        // comes from: one is not where it goes next.
                        let mut free: Vec<u64> = sides(j, w)
                            .filter(|&(_, y)| y != v)
                            .map(|(c, _)| c)
                            .collect();
                        if free.len() < 2 {
                            continue;
                        }
                        free.sort_unstable();
                        2 * free[1]
                    }
                    _ => 0,
                };
                let nd = d + c + extra;
                if nd < dist[w] {
                    dist[w] = nd;
                    parent[w] = v;
                    heap.push(Reverse((nd, w)));
                }
            }
        }
        let end = reached?;
        let mut leg = vec![end];
        let mut at = end;
        while parent[at] != usize::MAX && at != from {
            at = parent[at];
            leg.push(at);
        }
        leg.pop();
        leg.reverse();
        walk.extend(leg);
    }
    // walk: home, …, end; the configurations are all but the last.
    let length = walk.len() - 1;
    if length == 0 {
        return None;
    }
    let mut cost = 0u64;
    for t in 0..length {
        let (x, y) = (walk[t], walk[t + 1]);
        cost += class[x].iter().find(|&&(q, _)| q.index() == y)?.1;
    }
    // Each robot in the way steps aside to a free neighbour as the walker
    // comes in and back as it leaves (the walker follows it in; the side
    // is neither where the walker comes from nor where it goes, so nobody
    // swaps): once for all the walker's passes when a side stays off the
    // walk from the first to the last (an excursion beyond it), else once
    // a pass. No two robots share a side at once.
    let mut reserved: FxHashMap<usize, Vec<(usize, usize)>> = FxHashMap::default();
    let mut windows: Vec<(usize, usize, usize, usize)> = Vec::new(); // robot, side, from, to
    let mut visits: Vec<(usize, Vec<usize>)> = Vec::new();
    for t in 1..length {
        if let Some(j) = resting[walk[t]].filter(|&j| j != i) {
            match visits.iter_mut().find(|(k, _)| *k == j) {
                Some((_, ts)) => ts.push(t),
                None => visits.push((j, vec![t])),
            }
        }
    }
    let free_side = |j: usize,
                     r: usize,
                     from: usize,
                     to: usize,
                     reserved: &FxHashMap<usize, Vec<(usize, usize)>>| {
        sides(j, r)
            .filter(|&(_, y)| {
                !walk[from - 1..=to + 1].contains(&y)
                    && reserved
                        .get(&y)
                        .is_none_or(|w| w.iter().all(|&(a, b)| b < from || to < a))
            })
            .min()
    };
    for (j, ts) in visits {
        let r = walk[ts[0]];
        let (first, last) = (ts[0], *ts.last()?);
        let spans: Vec<(usize, usize)> = match free_side(j, r, first, last, &reserved) {
            Some(_) => vec![(first, last)],
            None => ts.iter().map(|&t| (t, t)).collect(),
        };
        for (from, to) in spans {
            let (c, side) = free_side(j, r, from, to, &reserved)?;
            cost += 2 * c;
            reserved.entry(side).or_default().push((from, to));
            windows.push((j, side, from, to));
        }
    }
    let configs = (0..length)
        .map(|t| {
            let mut config = last.to_vec();
            config[i] = walk[t] as u16;
            for &(j, side, from, to) in &windows {
                if (from..=to).contains(&t) {
                    config[j] = side as u16;
                }
            }
            config
        })
        .collect();
    Some((cost, configs))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_robot_goes_round_three_demands_while_two_rest_on_the_others() {
        // An 8 × 2 grid: `a & k` first, then `c & j` and `e & j` again and
        // again, with a, c, e, k on the bottom row (x = 0, 2, 4, 7) and j
        // above k. Three robots cannot rest on the five. R1 and R2 rest on
        // j and k (a move each) and R0 goes round a, c and e from c1_0 (8
        // a round), meeting `a & k` in the cycle. Going round c, e and k
        // costs 2 + 10; a round through j never has `e & j`.
        let task = "F (c0_0 & c7_0 & G F (c2_0 & c7_1 & F (c4_0 & c7_1)))";
        let m = crate::testing::grid((8, 2), &[(1, 0), (6, 1), (6, 0)], false, task, "1");
        crate::testing::with_router(&m, |router, _| {
            let mut plans: Vec<Walk> = Vec::new();
            let mut accept =
                |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(1000), true).is_ok();
            tour(router, u128::MAX, &mut accept, &mut |w| {
                plans.push(w.clone())
            });
            let best = plans.last().expect("a toured plan");
            assert_eq!((best.prefix_cost, best.cycle_cost), (2000, 8000));
            assert!(crate::check::verify_plan(&m, None, &best.plan(1000), true).is_ok());
            // No resting plan: five demands, three robots.
            let resting = router.park_on(router.labels[0], &[], None, &mut |_| {});
            assert!(resting.is_none());
        })
    }

    #[test]
    fn of_the_shortest_ways_the_corridor_takes_one_through_the_fewest_robots() {
        // A 5 × 3 grid: R0 at c0_0 on its way to c4_2 (six moves, many
        // ways); R1 and R2 stand at c2_0 and c2_1, R3 at c4_0.
        let m = crate::testing::grid(
            (5, 3),
            &[(0, 0), (2, 0), (2, 1), (4, 0)],
            false,
            "G F R0@c4_2",
            "1",
        );
        crate::testing::with_router(&m, |router, _| {
            let at = |name: &str| m.environment.region(name).expect("a cell").index();
            let mut taken = vec![false; m.environment.regions.len()];
            for &s in &router.starts {
                taken[s as usize] = true;
            }
            let way = shortest_way(router, 0, &[at("c0_0")], &[at("c4_2")], &taken);
            assert_eq!(way.len(), 7, "a shortest way: {way:?}");
            let through: Vec<usize> = way[..way.len() - 1]
                .iter()
                .copied()
                .filter(|&r| taken[r] && r != at("c0_0"))
                .collect();
            assert!(through.is_empty(), "through robots at {through:?}");
            // Without robots to avoid, a way of the same length.
            let free = vec![false; taken.len()];
            assert_eq!(
                shortest_way(router, 0, &[at("c0_0")], &[at("c4_2")], &free).len(),
                7
            );
        })
    }
}
