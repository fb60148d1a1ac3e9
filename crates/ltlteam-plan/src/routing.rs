//! A first plan for large teams without the joint product: park robots on
//! what the task demands, routed one at a time through space and time.
//!
//! The task automaton says which atoms must hold together along an
//! accepting lasso. The simplest lasso ends in a configuration that repeats
//! forever: an accepting state with a self-loop whose label the final
//! configuration makes true. For such a label, each atom it demands gets a
//! robot (a minimum-cost assignment of robots to demands, each robot of a
//! class that can make the atom true), each gets a goal region, the other
//! robots keep their start (or step to a region the label tolerates), and
//! the robots are routed by prioritised planning (Silver, "Cooperative
//! Pathfinding", AIIDE 2005): each robot in turn finds a cheapest path in
//! space and time (by safe intervals, [`route`]) that avoids the regions
//! and border crossings of the robots routed before it, waits where it
//! must, and stays at its goal once it arrives; a robot that finds no way
//! goes first in the next attempt. Where that fails, PIBT inside LaCAM
//! ([`crate::pibt`]) moves all robots at once. The plan is then the route
//! as a prefix and the final configuration as a cycle of one step, and it
//! goes to the independent verifier like every other plan; when the
//! verifier refuses it (the transit broke the task), the next label is
//! tried. A verified plan is then improved by a large-neighbourhood search
//! ([`crate::lns`]) and verified again.
//!
//! This is a heuristic: it finds a plan or gives up, never proves one
//! optimal. The caller reports its gap to the bounds.

use crate::assignment::assignment;
use crate::atoms::{Atom, Who};
use crate::distances::{Distances, UNREACHABLE};
use crate::team::TeamSpec;
use ltlteam_automata::Buchi;
use ltlteam_env::Mission;
use rustc_hash::{FxHashMap, FxHashSet};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A routed plan: configurations in robot order, from the start; the last
/// one repeats forever.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Routed {
    /// Every configuration from the start to the final one, inclusive.
    pub configs: Vec<Vec<u16>>,
    /// The cost of the moves, thousandths.
    pub cost: u64,
}

/// At most this many labels are tried.
const MAX_LABELS: usize = 8;

pub(crate) use crate::assignment::INF;

/// Space-time reservations of the robots routed so far; a robot's path
/// may be taken out again (the large-neighbourhood search does).
#[derive(Default)]
pub(crate) struct Reservations {
    /// Per region, the times it is taken, sorted (twice when claimed
    /// twice).
    times: FxHashMap<u16, Vec<u32>>,
    /// (from, to, time of arrival): a robot crossed that border then.
    crossing: FxHashMap<(u16, u16, u32), u32>,
    /// Regions taken for good from a time on (a parked robot).
    parked: FxHashMap<u16, u32>,
}

impl Reservations {
    #[cfg(test)]
    fn free(&self, r: u16, t: u32) -> bool {
        self.times
            .get(&r)
            .is_none_or(|ts| ts.binary_search(&t).is_err())
            && self.parked.get(&r).is_none_or(|&from| t < from)
    }

    fn crossed(&self, from: u16, to: u16, t: u32) -> bool {
        self.crossing.contains_key(&(from, to, t))
    }

    /// The free stretches of time of region `r`, in order: `(from, to)`
    /// inclusive, the last one open (`to` is `u32::MAX`) unless a robot
    /// parks there.
    fn intervals(&self, r: u16, out: &mut Vec<(u32, u32)>) {
        out.clear();
        let end = self.parked.get(&r).copied().unwrap_or(u32::MAX);
        let mut from = 0u32;
        if let Some(ts) = self.times.get(&r) {
            for &t in ts {
                if t >= end {
                    break;
                }
                if t > from {
                    out.push((from, t - 1));
                }
                from = from.max(t + 1);
            }
        }
        if from < end {
            out.push((from, if end == u32::MAX { u32::MAX } else { end - 1 }));
        }
    }

    fn claim(&mut self, r: u16, t: u32) {
        let ts = self.times.entry(r).or_default();
        let k = ts.partition_point(|&x| x <= t);
        ts.insert(k, t);
    }

    fn release(&mut self, r: u16, t: u32) {
        if let Some(ts) = self.times.get_mut(&r) {
            if let Ok(k) = ts.binary_search(&t) {
                ts.remove(k);
            }
        }
    }

    /// Robot start `r` held for the first two instants (a robot not yet
    /// routed sits there).
    pub(crate) fn claim_start(&mut self, r: u16) {
        self.claim(r, 0);
        self.claim(r, 1);
    }

    /// Takes back [`Reservations::claim_start`].
    pub(crate) fn release_start(&mut self, r: u16) {
        self.release(r, 0);
        self.release(r, 1);
    }

    /// A path that ends parked at its last region.
    pub(crate) fn add(&mut self, path: &[u16]) {
        let last = path.len() as u32 - 1;
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.claim(r, t);
            if t > 0 && path[t as usize - 1] != r {
                *self
                    .crossing
                    .entry((path[t as usize - 1], r, t))
                    .or_insert(0) += 1;
            }
        }
        self.parked.insert(path[last as usize], last);
    }

    /// Takes out a path given to [`Reservations::add`].
    pub(crate) fn remove(&mut self, path: &[u16]) {
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.release(r, t);
            if t > 0 && path[t as usize - 1] != r {
                let key = (path[t as usize - 1], r, t);
                if let Some(c) = self.crossing.get_mut(&key) {
                    *c -= 1;
                    if *c == 0 {
                        self.crossing.remove(&key);
                    }
                }
            }
        }
        self.parked.remove(&path[path.len() - 1]);
    }
}

/// The cheapest path in space and time for the robot of class `class` from
/// `start` to `goal`, waiting allowed where the region allows it, avoiding
/// the reservations, and arriving when nobody will pass the goal later;
/// among the cheapest, the earliest to arrive. `None` past `horizon`
/// instants, `max_expanded` nodes, or when `stop` says so.
///
/// Safe-interval path planning (Phillips and Likhachev, "SIPP: Safe
/// Interval Path Planning for Dynamic Environments", ICRA 2011): a node is
/// a region and one of its stretches of free time, reached at some
/// instant; waiting is free, so a node keeps every label (cost, arrival)
/// that no other beats in both.
#[allow(clippy::too_many_arguments)]
pub(crate) fn route(
    spec: &TeamSpec<'_>,
    class: usize,
    allowed: &[bool],
    start: u16,
    goal: u16,
    to_goal: &[u64],
    taken: &Reservations,
    horizon: u32,
    max_expanded: usize,
    stop: &dyn Fn() -> bool,
) -> Option<(Vec<u16>, u64)> {
    let env = spec.env;
    let c = &spec.classes[class];
    let mut intervals: FxHashMap<u16, Vec<(u32, u32)>> = FxHashMap::default();
    let mut scratch = Vec::new();
    let mut interval_of = |r: u16, intervals: &mut FxHashMap<u16, Vec<(u32, u32)>>| {
        if let std::collections::hash_map::Entry::Vacant(e) = intervals.entry(r) {
            taken.intervals(r, &mut scratch);
            e.insert(scratch.clone());
        }
    };
    interval_of(start, &mut intervals);
    let first = intervals[&start].first().copied();
    if first.is_none_or(|(a, _)| a > 0) {
        return None;
    }
    // Labels: (region, interval, arrival, cost, parent label).
    struct Label {
        region: u16,
        interval: u32,
        at: u32,
        cost: u64,
        parent: u32,
    }
    let mut labels: Vec<Label> = vec![Label {
        region: start,
        interval: 0,
        at: 0,
        cost: 0,
        parent: u32::MAX,
    }];
    // Per (region, interval): the labels kept, as (cost, arrival).
    let mut kept: FxHashMap<(u16, u32), Vec<(u64, u32)>> = FxHashMap::default();
    kept.insert((start, 0), vec![(0, 0)]);
    // Ordered by (f, h, arrival, label): along equal bounds, progress first.
    type Entry = (u64, u64, u32, u32);
    let mut heap: BinaryHeap<Reverse<Entry>> = BinaryHeap::new();
    let h0 = to_goal[start as usize];
    if h0 >= INF {
        return None;
    }
    heap.push(Reverse((h0, h0, 0, 0)));
    let mut expanded = 0usize;
    while let Some(Reverse((_, _, _, id))) = heap.pop() {
        let (r, k, t, g) = {
            let l = &labels[id as usize];
            (l.region, l.interval, l.at, l.cost)
        };
        // Beaten since it was pushed?
        if kept[&(r, k)]
            .iter()
            .any(|&(c2, t2)| (c2, t2) != (g, t) && c2 <= g && t2 <= t)
        {
            continue;
        }
        let (_, end) = intervals[&r][k as usize];
        if r == goal && end == u32::MAX {
            // Parked for good: unfold the waits.
            let mut stops = Vec::new();
            let mut at = id;
            while at != u32::MAX {
                let l = &labels[at as usize];
                stops.push((l.region, l.at));
                at = l.parent;
            }
            stops.reverse();
            let mut path = Vec::with_capacity(t as usize + 1);
            for w in stops.windows(2) {
                let ((r0, t0), (_, t1)) = (w[0], w[1]);
                path.extend(std::iter::repeat_n(r0, (t1 - t0) as usize));
            }
            path.push(r);
            return Some((path, g));
        }
        expanded += 1;
        if expanded % 1024 == 0 && stop() {
            return None;
        }
        if expanded > max_expanded {
            return None;
        }
        let may_wait = c.may_stay(env, ltlteam_env::RegionId(r as u32));
        let last_leave = if may_wait { end } else { t };
        for &(q, cost) in &c.adjacency[r as usize] {
            let q = q.0 as u16;
            if !allowed[q as usize] || to_goal[q as usize] >= INF {
                continue;
            }
            interval_of(q, &mut intervals);
            let qs = &intervals[&q];
            let lo = qs.partition_point(|&(_, b)| b < t + 1);
            for (qk, &(a, b)) in qs.iter().enumerate().skip(lo) {
                if a > last_leave.saturating_add(1) {
                    break;
                }
                let mut t2 = a.max(t + 1);
                // Not across a border another robot crosses the other way.
                while t2 <= b && t2 <= last_leave.saturating_add(1) && taken.crossed(q, r, t2) {
                    t2 += 1;
                }
                if t2 > b || t2 > last_leave.saturating_add(1) || t2 > horizon {
                    continue;
                }
                let g2 = g + cost;
                let list = kept.entry((q, qk as u32)).or_default();
                if list.iter().any(|&(c2, ta)| c2 <= g2 && ta <= t2) {
                    continue;
                }
                list.retain(|&(c2, ta)| !(g2 <= c2 && t2 <= ta));
                list.push((g2, t2));
                labels.push(Label {
                    region: q,
                    interval: qk as u32,
                    at: t2,
                    cost: g2,
                    parent: id,
                });
                let h = to_goal[q as usize];
                heap.push(Reverse((g2 + h, h, t2, labels.len() as u32 - 1)));
            }
        }
    }
    None
}

/// The final letters to try, as cubes: for each self-loop of an accepting
/// state, its label, with the atoms demanded on a shortest way there from
/// the initial state added (so that `F a & G F b` parks a robot on `a`
/// too); fewest demanded atoms first.
fn labels(ba: &Buchi) -> Vec<ltlteam_automata::Cube> {
    let mut out: Vec<(u32, usize, ltlteam_automata::Cube)> = Vec::new();
    for (s, state) in ba.states.iter().enumerate() {
        if !state.accepting {
            continue;
        }
        for e in &state.edges {
            if e.target.index() != s {
                continue;
            }
            let loop_label = e.label;
            // Breadth first from the initial state over edges the final
            // letter does not contradict.
            let fits = |c: ltlteam_automata::Cube| c.pos & loop_label.neg == 0;
            let mut parent: Vec<Option<(usize, u64)>> = vec![None; ba.states.len()];
            let init = ba.initial.index();
            let mut queue = std::collections::VecDeque::from([init]);
            let mut seen = vec![false; ba.states.len()];
            seen[init] = true;
            while let Some(v) = queue.pop_front() {
                for f in &ba.states[v].edges {
                    let w = f.target.index();
                    if !seen[w] && fits(f.label) {
                        seen[w] = true;
                        parent[w] = Some((v, f.label.pos));
                        queue.push_back(w);
                    }
                }
            }
            if !seen[s] {
                continue;
            }
            let mut pos = loop_label.pos;
            let mut at = s;
            while let Some((v, p)) = parent[at] {
                pos |= p;
                at = v;
            }
            let cube = ltlteam_automata::Cube {
                pos,
                neg: loop_label.neg,
            };
            out.push((cube.pos.count_ones(), s, cube));
        }
    }
    out.sort_by_key(|&(k, s, c)| (k, s, c.pos, c.neg));
    out.dedup_by_key(|x| x.2);
    out.into_iter().map(|x| x.2).take(MAX_LABELS).collect()
}

/// What routing reads of a mission, computed once for resting plans and
/// shuttles.
pub struct Router<'c, 's> {
    mission: &'c Mission,
    spec: &'c TeamSpec<'s>,
    atoms: &'c [Atom],
    /// Per robot, the regions it may pass.
    allowed: Vec<Vec<bool>>,
    starts: Vec<u16>,
    robot_block: Vec<usize>,
    /// The final letters to try, in order.
    labels: Vec<ltlteam_automata::Cube>,
    /// Distances per (class, passable regions), and each robot's.
    metrics: Vec<(usize, Vec<bool>, Distances)>,
    metric_of: Vec<usize>,
    /// Per class, whether its robots may stay in each region.
    may_stay: Vec<Vec<bool>>,
    /// The run's limits: routing stops with them.
    limits: crate::limits::Limits,
    /// Under a time limit, the share (percent) of the time left that the
    /// large-neighbourhood search may take.
    lns_share: u32,
}

impl<'c, 's> Router<'c, 's> {
    /// Lets the large-neighbourhood search take `percent` of the time left
    /// under a time limit (the default is half, leaving the rest to the
    /// searches after routing).
    pub fn set_lns_share(&mut self, percent: u32) {
        self.lns_share = percent.min(100);
    }

    /// Routing for the team `spec` of `mission`, on the task automaton `ba`
    /// whose atoms mean `atoms`.
    pub fn new(
        mission: &'c Mission,
        spec: &'c TeamSpec<'s>,
        ba: &Buchi,
        atoms: &'c [Atom],
        limits: &crate::limits::Limits,
    ) -> Router<'c, 's> {
        let robot_block = spec.layout.block_of_robot(mission.robots.len());
        let allowed = passable(mission, spec, ba, &robot_block);
        let mut metrics: Vec<(usize, Vec<bool>, Distances)> = Vec::new();
        let mut metric_of = Vec::with_capacity(allowed.len());
        for (i, a) in allowed.iter().enumerate() {
            let class = mission.robots[i].class.index();
            let k = match metrics.iter().position(|(c, b, _)| *c == class && b == a) {
                Some(k) => k,
                None => {
                    let d = Distances::with_adjacency(&spec.classes[class].adjacency, a.clone());
                    metrics.push((class, a.clone(), d));
                    metrics.len() - 1
                }
            };
            metric_of.push(k);
        }
        let may_stay = crate::pibt::may_stay_by_class(mission);
        Router {
            mission,
            spec,
            atoms,
            allowed,
            starts: mission.robots.iter().map(|r| r.start.0 as u16).collect(),
            robot_block,
            labels: labels(ba),
            metrics,
            metric_of,
            may_stay,
            limits: limits.clone(),
            lns_share: 50,
        }
    }

    /// Whether a limit of the run was reached.
    fn stopped(&self) -> bool {
        self.limits.reached(0, 0).is_some()
    }

    /// The cost from every region to the nearest of `sources` for robot
    /// `i`, [`INF`] where unreachable.
    fn field(&self, i: usize, sources: &[usize]) -> Vec<u64> {
        self.metrics[self.metric_of[i]]
            .2
            .field(sources)
            .iter()
            .map(|&d| if d == UNREACHABLE { INF } else { d as u64 })
            .collect()
    }

    /// Routes the team to a configuration that repeats forever and
    /// satisfies the task, trying the automaton's labels in turn; `accept`
    /// is the verifier's verdict on a candidate. `None` when no label gives
    /// a plan.
    /// The first plan that passes, then (when it beats it) the same after
    /// the large-neighbourhood search, each given to `found` with when it
    /// was found, the first before the search starts. For large teams the
    /// first is LaCAM's, then prioritised routing's if cheaper.
    pub fn park(
        &self,
        accept: &mut dyn FnMut(&Routed) -> bool,
        found: &mut dyn FnMut(&Routed, std::time::Instant),
    ) {
        for &label in &self.labels {
            if self.stopped() {
                break;
            }
            // The cost of the last plan shown, if one was.
            let mut shown: Option<u64> = None;
            let mut show = |r: &Routed, shown: &mut Option<u64>| {
                if shown.is_none_or(|c| r.cost < c) && accept(r) {
                    found(r, std::time::Instant::now());
                    *shown = Some(r.cost);
                }
            };
            let parked = self.park_on(label, &[], None, &mut |r| show(r, &mut shown));
            let Some((routed, goal, to_goal)) = parked else {
                continue;
            };
            show(&routed, &mut shown);
            if shown.is_none() {
                continue;
            }
            if let Some(better) = self.improve(&routed, &goal, &to_goal) {
                show(&better, &mut shown);
            }
            return;
        }
    }
}

/// A routed plan whose cycle moves: the team rests on all demands but a
/// few, and for each of those one robot shuttles from its resting region to
/// the missing demand and back, one after the other, forever.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Shuttled {
    /// From the start to the resting configuration, inclusive.
    pub configs: Vec<Vec<u16>>,
    /// The cycle, from the resting configuration, once round.
    pub cycle: Vec<Vec<u16>>,
    /// The cost of the moves to the resting configuration, thousandths.
    pub prefix_cost: u64,
    /// The cost of one round of the shuttles, thousandths.
    pub cycle_cost: u64,
    /// When it was found to be the best so far.
    pub at: std::time::Instant,
}

/// At most this many pairs of demands are tried for each further shuttle.
const MAX_PAIRS: usize = 6;
/// At most this many shuttles.
const MAX_SHUTTLES: usize = 4;
/// Shuttles are tried only for labels of at most this many demands.
const MAX_SHUTTLE_DEMANDS: usize = 64;

/// The plain atoms `label` demands, one item per robot each needs.
fn demands(atoms: &[Atom], label: ltlteam_automata::Cube) -> Vec<&Atom> {
    let mut items = Vec::new();
    for (p, atom) in atoms.iter().enumerate() {
        if label.pos >> p & 1 == 1 {
            for part in atom.demands() {
                items.extend(std::iter::repeat_n(part, part.at_least));
            }
        }
    }
    items
}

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
    accept: &mut dyn FnMut(&Shuttled) -> bool,
    emit: &mut dyn FnMut(&Shuttled),
) {
    let (mission, spec, atoms) = (router.mission, router.spec, router.atoms);
    let alpha = mission.objective.suffix_weight as u128;
    let objective = |s: &Shuttled| s.prefix_cost as u128 * 1000 + alpha * s.cycle_cost as u128;
    // A shuttle's cycle is not entered at an accepting state.
    if mission.objective.lasso != ltlteam_env::LassoMode::Free {
        return;
    }
    let Some(&label) = router.labels.first() else {
        return;
    };
    // The demands, as in `park_on`; pairs of them are tried only for a
    // few.
    let items = demands(atoms, label);
    if items.len() > MAX_SHUTTLE_DEMANDS {
        return;
    }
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
        let mut round: Option<((Shuttled, Vec<Shuttle>), Shuttle)> = None;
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
                            emit(&Shuttled {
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
) -> Option<Shuttled> {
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
    Some(Shuttled {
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
            for r in shortest_way(router, i, from, to) {
                clear.regions[r] = true;
            }
        }
    }
    clear
}

/// Regions robots without a demand may not rest on, but `walkers`.
pub(crate) struct Clear {
    regions: Vec<bool>,
    walkers: Vec<usize>,
}

/// The regions of robot `i`'s shortest way from a region of `from` to one
/// of `to` (the others ignored), both ends included; empty when there is
/// none or `to` is empty.
fn shortest_way(router: &Router<'_, '_>, i: usize, from: &[usize], to: &[usize]) -> Vec<usize> {
    let mission = router.mission;
    let class = &mission.classes[mission.robots[i].class.index()].adjacency;
    let regions = mission.environment.regions.len();
    if to.is_empty() {
        return Vec::new();
    }
    let mut dist = vec![u64::MAX; regions];
    let mut parent = vec![usize::MAX; regions];
    let mut heap = BinaryHeap::new();
    for &f in from {
        if router.allowed[i][f] {
            dist[f] = 0;
            heap.push(Reverse((0u64, f)));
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
            if router.allowed[i][w] && d + c < dist[w] {
                dist[w] = d + c;
                parent[w] = v;
                heap.push(Reverse((d + c, w)));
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

/// Regions each robot may pass: those its class may occupy and that no
/// edge of the automaton forbids for it.
fn passable(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    ba: &Buchi,
    robot_block: &[usize],
) -> Vec<Vec<bool>> {
    let n = mission.robots.len();
    let regions = mission.environment.regions.len();
    (0..n)
        .map(|i| {
            let b = robot_block[i];
            let class = &mission.classes[mission.robots[i].class.index()];
            (0..regions)
                .map(|r| {
                    class.regions[r]
                        && ba.states.iter().any(|s| {
                            s.edges
                                .iter()
                                .any(|e| e.label.neg & spec.block_atoms[b][r] == 0)
                        })
                })
                .collect()
        })
        .collect()
}

/// Attempts of prioritised routing, each with the robot that failed the
/// one before moved first.
const PRIORITISED_ATTEMPTS: usize = 16;

/// Whether the instant `until`, if any, has passed.
fn past(until: Option<std::time::Instant>) -> bool {
    until.is_some_and(|u| std::time::Instant::now() >= u)
}
/// A robot's route in prioritised routing gives up after this many nodes.
const PRIORITISED_EXPANDED: usize = 1_000_000;

/// Without a time limit: at most this many neighbourhoods of the
/// large-neighbourhood search, fewer when this many in a row gain nothing.
const LNS_ITERATIONS: usize = 400;
const LNS_STALL: usize = 100;
/// Robots per neighbourhood.
const LNS_SIZE: usize = 8;
/// Teams of at least this many robots are routed by LaCAM first, then by
/// prioritised routing.
const PIBT_FIRST: usize = 250;

impl Router<'_, '_> {
    /// Routes the team to rest on `label`'s demands, all but the items
    /// `dropped` (indices into the demands).
    /// The plan, the robots' goals and their distance fields. For large
    /// teams, `first` is shown LaCAM's plan before prioritised routing
    /// runs.
    #[allow(clippy::type_complexity)]
    fn park_on(
        &self,
        label: ltlteam_automata::Cube,
        dropped: &[usize],
        clear: Option<&Clear>,
        first: &mut dyn FnMut(&Routed),
    ) -> Option<(Routed, Vec<u16>, Vec<Vec<u64>>)> {
        let (mission, spec, atoms) = (self.mission, self.spec, self.atoms);
        let (allowed, starts, robot_block) = (&self.allowed, &self.starts, &self.robot_block);
        let env = &mission.environment;
        let n = starts.len();
        let regions = env.regions.len();
        // Where robot i may rest in the final configuration: it makes no
        // atom true that the label negates, and it may stay.
        let rest_ok = |i: usize, r: usize| {
            allowed[i][r]
                && env.regions[r].stay
                && spec.block_atoms[robot_block[i]][r] & label.neg == 0
        };
        // Demands: one item per robot an atom needs.
        let mut items = demands(atoms, label);
        if dropped.iter().any(|&k| k >= items.len()) {
            return None;
        }
        let mut k = 0;
        items.retain(|_| {
            k += 1;
            !dropped.contains(&(k - 1))
        });
        if items.len() > n {
            return None;
        }
        let eligible = |i: usize, p: &Atom| p.counts(mission, i);
        let sites = |i: usize, p: &Atom| -> Vec<usize> {
            p.regions
                .iter()
                .copied()
                .filter(|&r| rest_ok(i, r))
                .collect()
        };
        // Goals of one robot each at one region (labelled goals): the
        // distances from each goal (moves are undirected) serve both the
        // assignment and the routing to it, and the robots' own fields are
        // computed only for those that need them.
        let owners: Option<Vec<(usize, usize)>> = items
            .iter()
            .map(|&p| {
                let mut who = (0..n).filter(|&i| eligible(i, p));
                let i = who.next()?;
                let site = match sites(i, p)[..] {
                    [r] => r,
                    _ => return None,
                };
                who.next().is_none().then_some((i, site))
            })
            .collect();
        let mut goal_fields: Vec<Option<Vec<u64>>> = vec![None; n];
        if let Some(owners) = &owners {
            for &(i, site) in owners {
                if goal_fields[i].is_some() {
                    // Two goals for one robot: the general way.
                    goal_fields.iter_mut().for_each(|f| *f = None);
                    break;
                }
                goal_fields[i] = Some(self.field(i, &[site]));
            }
        }
        let single =
            owners.is_some() && goal_fields.iter().filter(|f| f.is_some()).count() == items.len();
        // Each robot's distance to each demanded atom's resting regions
        // (for labelled goals, only where a robot needs its own).
        let mut from_robot: Vec<Vec<u64>> = vec![Vec::new(); n];
        for i in 0..n {
            if !single || goal_fields[i].is_none() && !rest_ok(i, starts[i] as usize) {
                from_robot[i] = self.field(i, &[starts[i] as usize]);
            }
        }
        if self.stopped() {
            return None;
        }
        let cost: Vec<Vec<u64>> = items
            .iter()
            .enumerate()
            .map(|(k, &p)| {
                (0..n)
                    .map(|i| {
                        if !eligible(i, p) {
                            return INF;
                        }
                        if single {
                            let (owner, _) = owners.as_ref().expect("single")[k];
                            return if owner == i {
                                goal_fields[i].as_ref().expect("a goal's field")[starts[i] as usize]
                            } else {
                                INF
                            };
                        }
                        sites(i, p)
                            .iter()
                            .map(|&r| from_robot[i][r])
                            .min()
                            .unwrap_or(INF)
                    })
                    .collect()
            })
            .collect();
        // The distance from robot i's start to region r.
        let from = |i: usize, r: usize| -> u64 {
            if from_robot[i].is_empty() {
                goal_fields[i]
                    .as_ref()
                    .map_or(INF, |f| f[starts[i] as usize])
            } else {
                from_robot[i][r]
            }
        };
        let chosen = assignment(&cost)?;
        // Goals: items in order of their cost, each at its nearest free site.
        let mut goal: Vec<Option<u16>> = vec![None; n];
        let mut taken = vec![false; regions];
        let mut order: Vec<usize> = (0..items.len()).collect();
        order.sort_by_key(|&k| (cost[k][chosen[k]], k));
        for k in order {
            let (p, i) = (items[k], chosen[k]);
            let site = sites(i, p)
                .into_iter()
                .filter(|&r| !taken[r] && from(i, r) < INF)
                .min_by_key(|&r| (from(i, r), r))?;
            taken[site] = true;
            goal[i] = Some(site as u16);
        }
        // The others stay where they are when they may, else step to the
        // nearest region they may rest in (off the ways kept clear).
        let off_way =
            |i: usize, r: usize| clear.is_none_or(|c| !c.regions[r] || c.walkers.contains(&i));
        for i in 0..n {
            if goal[i].is_some() {
                continue;
            }
            let s = starts[i] as usize;
            let site = if rest_ok(i, s) && !taken[s] && off_way(i, s) {
                s
            } else {
                if from_robot[i].is_empty() {
                    from_robot[i] = self.field(i, &[s]);
                }
                let d = &from_robot[i];
                (0..regions)
                    .filter(|&r| rest_ok(i, r) && !taken[r] && off_way(i, r) && d[r] < INF)
                    .min_by_key(|&r| (d[r], r))?
            };
            taken[site] = true;
            goal[i] = Some(site as u16);
        }
        let goal: Vec<u16> = goal
            .into_iter()
            .map(|g| g.expect("every robot has a goal"))
            .collect();
        drop(from_robot);
        let to_goal: Vec<Vec<u64>> = (0..n)
            .map(|i| match goal_fields[i].take() {
                // Its goal is its one site (the field from it).
                Some(f) if single => f,
                _ => self.field(i, &[goal[i] as usize]),
            })
            .collect();
        if self.stopped() {
            return None;
        }
        // One robot at a time first (its plans are cheaper), then, where
        // that fails, all at once ([`crate::pibt`]). Large teams go all at
        // once first: prioritised routing may fail only after many
        // attempts, and LaCAM is quick; the cheaper of the two goes on.
        let routed = if n >= PIBT_FIRST {
            let quick = self.pibt(&goal, &to_goal);
            if let Some(q) = &quick {
                first(q);
            }
            // Under a time limit, a fifth of the time left: on crowded
            // maps its attempts fail one after the other, and the
            // large-neighbourhood search makes better use of the time.
            let until = self.limits.deadline.map(|d| {
                let now = std::time::Instant::now();
                now + d.saturating_duration_since(now) / 5
            });
            match (quick, self.prioritised_until(&goal, &to_goal, until)) {
                (Some(q), Some(p)) => Some(if p.cost < q.cost { p } else { q }),
                (q, p) => q.or(p),
            }
        } else {
            self.prioritised(&goal, &to_goal)
                .or_else(|| self.pibt(&goal, &to_goal))
        }?;
        Some((routed, goal, to_goal))
    }

    /// The routed plan after the large-neighbourhood search ([`crate::lns`])
    /// on its paths: without a time limit a fixed number of neighbourhoods
    /// (the same plan on every machine); under one, until half the time
    /// left (the search, and for a count its placement, have the rest);
    /// either way until it stalls.
    fn improve(&self, routed: &Routed, goal: &[u16], to_goal: &[Vec<u64>]) -> Option<Routed> {
        let mission = self.mission;
        let n = goal.len();
        let paths = crate::lns::paths_of(&routed.configs, goal);
        let fleet = crate::lns::Fleet {
            spec: self.spec,
            class: (0..n).map(|i| mission.robots[i].class.index()).collect(),
            allowed: &self.allowed,
            to_goal,
            starts: &self.starts,
            goals: goal,
        };
        let until = self.limits.deadline.map(|d| {
            let now = std::time::Instant::now();
            now + d.saturating_duration_since(now) * self.lns_share / 100
        });
        let stop = || self.stopped() || until.is_some_and(|u| std::time::Instant::now() >= u);
        let budget = crate::lns::Budget {
            iterations: if until.is_some() {
                usize::MAX
            } else {
                LNS_ITERATIONS
            },
            stall: if until.is_some() {
                20 * n + 200
            } else {
                LNS_STALL
            },
            size: LNS_SIZE,
            stop: &stop,
        };
        let (paths, _) = crate::lns::improve(&fleet, paths, &budget);
        let cost: u64 = (0..n)
            .map(|i| crate::lns::path_cost(self.spec, fleet.class[i], &paths[i]))
            .sum();
        (cost < routed.cost).then(|| Routed {
            configs: crate::lns::configs_of(&paths),
            cost,
        })
    }

    /// Every robot routed in turn through space and time to its goal,
    /// keeping clear of those routed before it.
    fn prioritised(&self, goal: &[u16], to_goal: &[Vec<u64>]) -> Option<Routed> {
        self.prioritised_until(goal, to_goal, None)
    }

    /// [`Router::prioritised`], giving up at `until` if given.
    fn prioritised_until(
        &self,
        goal: &[u16],
        to_goal: &[Vec<u64>],
        until: Option<std::time::Instant>,
    ) -> Option<Routed> {
        let starts = &self.starts;
        let n = starts.len();
        // A goal that is another robot's start: that robot has to leave
        // first, so the robots whose start is nobody's goal go first; then
        // the farthest first.
        let goals: FxHashSet<u16> = goal.iter().copied().collect();
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| {
            (
                Reverse(!goals.contains(&starts[i]) && goal[i] == starts[i]),
                Reverse(to_goal[i][starts[i] as usize]),
                i,
            )
        });
        // A robot that finds no way (others parked across it) goes, in the
        // next attempt, before the first robot whose goal lies on its
        // shortest way (or first of all).
        for _ in 0..PRIORITISED_ATTEMPTS {
            match self.prioritised_in(&order, goal, to_goal, until) {
                Ok(routed) => return Some(routed),
                Err(k) => {
                    if k == 0 || self.stopped() || past(until) {
                        return None;
                    }
                    let i = order[k];
                    let on_way = self.shortest_way(i, to_goal);
                    let before = order[..k]
                        .iter()
                        .position(|&j| on_way.contains(&goal[j]))
                        .unwrap_or(0);
                    order.remove(k);
                    order.insert(before, i);
                }
            }
        }
        None
    }

    /// The regions of a shortest way of robot `i` to its goal (down its
    /// distance field, the first neighbour in the class's order).
    fn shortest_way(&self, i: usize, to_goal: &[Vec<u64>]) -> FxHashSet<u16> {
        let class = &self.mission.classes[self.mission.robots[i].class.index()];
        crate::lns::shortest_way(
            &class.adjacency,
            &self.allowed[i],
            &to_goal[i],
            self.starts[i],
        )
        .into_iter()
        .collect()
    }

    /// Prioritised routing in `order`; `Err(k)` when the `k`-th robot of
    /// the order finds no way.
    fn prioritised_in(
        &self,
        order: &[usize],
        goal: &[u16],
        to_goal: &[Vec<u64>],
        until: Option<std::time::Instant>,
    ) -> Result<Routed, usize> {
        let (mission, spec, starts) = (self.mission, self.spec, &self.starts);
        let n = starts.len();
        let regions = mission.environment.regions.len();
        let class_of = |i: usize| mission.robots[i].class.index();
        let horizon = (regions as u32)
            .saturating_mul(2)
            .saturating_add(4 * n as u32 + 64);
        // The robots still to route sit on their starts at the first two
        // instants; after that the later robot's own route keeps clear.
        let mut reservations = Reservations::default();
        for &i in order {
            reservations.claim_start(starts[i]);
        }
        let mut paths: Vec<Vec<u16>> = vec![Vec::new(); n];
        let mut total = 0u64;
        let stop = || self.stopped() || past(until);
        for (k, &i) in order.iter().enumerate() {
            reservations.release_start(starts[i]);
            let found = route(
                spec,
                class_of(i),
                &self.allowed[i],
                starts[i],
                goal[i],
                &to_goal[i],
                &reservations,
                horizon,
                PRIORITISED_EXPANDED,
                &stop,
            );
            let Some((path, c)) = found else {
                return Err(k);
            };
            reservations.add(&path);
            total += c;
            paths[i] = path;
        }
        // Every conflict was checked by the later robot of each pair
        // against the earlier one's reservations (the earlier one kept off
        // the later one's start for the first two instants).
        Ok(Routed {
            configs: crate::lns::configs_of(&paths),
            cost: total,
        })
    }

    /// Every robot to its goal at once, step by step ([`crate::pibt`]).
    fn pibt(&self, goal: &[u16], to_goal: &[Vec<u64>]) -> Option<Routed> {
        let mission = self.mission;
        let n = self.starts.len();
        let regions = mission.environment.regions.len();
        let class_of = |i: usize| mission.robots[i].class.index();
        let problem = crate::pibt::Problem {
            adjacency: (0..n)
                .map(|i| &mission.classes[class_of(i)].adjacency[..])
                .collect(),
            may_stay: (0..n).map(|i| &self.may_stay[class_of(i)][..]).collect(),
            // One copy per (class, passable regions), shared by its robots
            // (a thousand robots' own copies miss the cache at every step).
            allowed: self
                .metric_of
                .iter()
                .map(|&k| &self.metrics[k].1[..])
                .collect(),
            to_goal: to_goal.iter().map(|f| &f[..]).collect(),
            starts: self.starts.clone(),
            goals: goal.to_vec(),
            positive: crate::pibt::moves_cost(mission),
        };
        // Configurations of the search, at most about 20 million entries.
        let max_nodes = (100_000_000 / n.max(1)).max(1000);
        let configs = crate::pibt::solve(&problem, regions, max_nodes, &|| self.stopped())?;
        let cost = (0..n)
            .map(|i| {
                let path: Vec<u16> = configs.iter().map(|c| c[i]).collect();
                crate::lns::path_cost(self.spec, class_of(i), &path)
            })
            .sum();
        Some(Routed { configs, cost })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The free stretches agree with the instant-by-instant test, after
    /// paths and start claims come and go.
    #[test]
    fn intervals_agree_with_free() {
        let mut taken = Reservations::default();
        let a: Vec<u16> = vec![0, 1, 1, 2, 3];
        let b: Vec<u16> = vec![5, 2, 1, 0];
        taken.add(&a);
        taken.add(&b);
        taken.claim_start(4);
        taken.remove(&a);
        taken.add(&a);
        taken.release_start(4);
        taken.claim_start(2);
        let mut out = Vec::new();
        for r in 0..6u16 {
            taken.intervals(r, &mut out);
            for t in 0..12u32 {
                let inside = out.iter().any(|&(x, y)| x <= t && t <= y);
                assert_eq!(inside, taken.free(r, t), "region {r} at {t}: {out:?}");
            }
            // Open to the end unless a robot parks there.
            assert_eq!(
                out.last().is_some_and(|&(_, y)| y == u32::MAX),
                r != 3 && r != 0
            );
        }
        assert!(taken.crossed(0, 1, 1) && taken.crossed(1, 0, 3) && !taken.crossed(1, 0, 1));
    }
}
