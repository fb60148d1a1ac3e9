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
//! space and time that avoids the regions and border crossings of the
//! robots routed before it, waits where it must, and stays at its goal once
//! it arrives. The plan is then the route as a prefix and the final
//! configuration as a cycle of one step, and it goes to the independent
//! verifier like every other plan; when the verifier refuses it (the
//! transit broke the task), the next label is tried.
//!
//! This is a heuristic: it finds a plan or gives up, never proves one
//! optimal. The caller reports its gap to the A* bound.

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

/// The cost from every region to the nearest of `sources` for robots of
/// class `class` (the search's distance fields), [`INF`] where unreachable.
fn field(spec: &TeamSpec<'_>, class: usize, allowed: &[bool], sources: &[usize]) -> Vec<u64> {
    let distances = Distances::with_adjacency(&spec.classes[class].adjacency, allowed.to_vec());
    distances
        .field(sources)
        .iter()
        .map(|&d| if d == UNREACHABLE { INF } else { d as u64 })
        .collect()
}

/// Space-time reservations of the robots routed so far.
#[derive(Default)]
struct Reservations {
    /// (region, time) taken.
    at: FxHashSet<(u16, u32)>,
    /// (from, to, time of arrival): a robot crossed that border then.
    crossing: FxHashSet<(u16, u16, u32)>,
    /// Regions taken for good from a time on (a parked robot).
    parked: FxHashMap<u16, u32>,
    /// The last time each region is taken by a moving robot.
    last_use: FxHashMap<u16, u32>,
}

impl Reservations {
    fn free(&self, r: u16, t: u32) -> bool {
        !self.at.contains(&(r, t)) && self.parked.get(&r).is_none_or(|&from| t < from)
    }

    fn add(&mut self, path: &[u16]) {
        let last = path.len() as u32 - 1;
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.at.insert((r, t));
            let e = self.last_use.entry(r).or_insert(0);
            *e = (*e).max(t);
            if t > 0 && path[t as usize - 1] != r {
                self.crossing.insert((path[t as usize - 1], r, t));
            }
        }
        self.parked.insert(path[last as usize], last);
    }
}

/// The cheapest path in space and time for the robot of class `class` from
/// `start` to `goal`, waiting allowed where the region allows it, avoiding
/// the reservations, and arriving when nobody will pass the goal later.
#[allow(clippy::too_many_arguments)]
fn route(
    spec: &TeamSpec<'_>,
    class: usize,
    allowed: &[bool],
    start: u16,
    goal: u16,
    to_goal: &[u64],
    taken: &Reservations,
    horizon: u32,
) -> Option<(Vec<u16>, u64)> {
    let env = spec.env;
    let c = &spec.classes[class];
    let settle = taken.last_use.get(&goal).map_or(0, |&t| t + 1);
    // Nodes: (region, time); g = (cost, time); h = remaining cost along the
    // static field.
    type Key = (u16, u32);
    let mut best: FxHashMap<Key, (u64, Key)> = FxHashMap::default();
    // Ordered by (f, h, t): along equal bounds, progress before waiting.
    type Entry = (u64, u64, u32, u64, u16);
    let mut heap: BinaryHeap<Reverse<Entry>> = BinaryHeap::new();
    if !taken.free(start, 0) {
        return None;
    }
    best.insert((start, 0), (0, (u16::MAX, 0)));
    let h0 = to_goal[start as usize];
    heap.push(Reverse((h0, h0, 0, 0, start)));
    let mut expanded = 0usize;
    while let Some(Reverse((_, _, t, g, r))) = heap.pop() {
        if best.get(&(r, t)).is_some_and(|&(b, _)| b < g) {
            continue;
        }
        if r == goal && t >= settle {
            let mut path = vec![r];
            let mut key = (r, t);
            while let Some(&(_, prev)) = best.get(&key) {
                if prev.0 == u16::MAX {
                    break;
                }
                path.push(prev.0);
                key = prev;
            }
            path.reverse();
            return Some((path, g));
        }
        expanded += 1;
        if t >= horizon || expanded > 4_000_000 {
            continue;
        }
        let stay = c
            .may_stay(env, ltlteam_env::RegionId(r as u32))
            .then_some((r, 0u64));
        let moves = c.adjacency[r as usize]
            .iter()
            .map(|&(q, cost)| (q.0 as u16, cost));
        for (q, cost) in stay.into_iter().chain(moves) {
            if !allowed[q as usize] || to_goal[q as usize] >= INF {
                continue;
            }
            let t2 = t + 1;
            if !taken.free(q, t2) || (q != r && taken.crossing.contains(&(q, r, t2))) {
                continue;
            }
            let g2 = g + cost;
            let key = (q, t2);
            if best.get(&key).is_some_and(|&(b, _)| b <= g2) {
                continue;
            }
            best.insert(key, (g2, (r, t)));
            let h = to_goal[q as usize];
            heap.push(Reverse((g2 + h, h, t2, g2, q)));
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
}

impl<'c, 's> Router<'c, 's> {
    /// Routing for the team `spec` of `mission`, on the task automaton `ba`
    /// whose atoms mean `atoms`.
    pub fn new(
        mission: &'c Mission,
        spec: &'c TeamSpec<'s>,
        ba: &Buchi,
        atoms: &'c [Atom],
    ) -> Router<'c, 's> {
        let robot_block = spec.layout.block_of_robot(mission.robots.len());
        Router {
            mission,
            spec,
            atoms,
            allowed: passable(mission, spec, ba, &robot_block),
            starts: mission.robots.iter().map(|r| r.start.0 as u16).collect(),
            robot_block,
            labels: labels(ba),
        }
    }

    fn park_on(&self, label: ltlteam_automata::Cube, dropped: &[usize]) -> Option<Routed> {
        park_on(
            self.mission,
            self.spec,
            self.atoms,
            label,
            &self.allowed,
            &self.starts,
            &self.robot_block,
            dropped,
        )
    }

    /// Routes the team to a configuration that repeats forever and
    /// satisfies the task, trying the automaton's labels in turn; `accept`
    /// is the verifier's verdict on a candidate. `None` when no label gives
    /// a plan.
    pub fn park(&self, accept: &mut dyn FnMut(&Routed) -> bool) -> Option<Routed> {
        self.labels
            .iter()
            .filter_map(|&label| self.park_on(label, &[]))
            .find(|routed| accept(routed))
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

/// Plans where robots serve two demands each, shuttling between them, each
/// cheaper (prefix plus the suffix weight times the cycle) than the one
/// before, the first cheaper than `better_than` (millionths). Shuttles are
/// added greedily, the nearest pairs of demands (of one robot anywhere)
/// tried first; `accept` is the verifier's verdict. Empty when none is
/// cheaper.
pub fn shuttle(
    router: &Router<'_, '_>,
    better_than: u128,
    accept: &mut dyn FnMut(&Shuttled) -> bool,
) -> Vec<Shuttled> {
    let (mission, spec, atoms) = (router.mission, router.spec, router.atoms);
    let alpha = mission.objective.suffix_weight as u128;
    let objective = |s: &Shuttled| s.prefix_cost as u128 * 1000 + alpha * s.cycle_cost as u128;
    let mut out: Vec<Shuttled> = Vec::new();
    // A shuttle's cycle is not entered at an accepting state.
    if mission.objective.lasso != ltlteam_env::LassoMode::Free {
        return out;
    }
    let Some(&label) = router.labels.first() else {
        return out;
    };
    // The demands, as in `park_on`.
    let items: Vec<usize> = (0..atoms.len())
        .filter(|&p| label.pos >> p & 1 == 1)
        .flat_map(|p| std::iter::repeat_n(p, atoms[p].at_least))
        .collect();
    let single = |p: usize| atoms[p].who == Who::Anyone && atoms[p].at_least == 1;
    // Pairs (kept, dropped) by the distance between their regions.
    let unit = Distances::with_adjacency(&spec.classes[0].adjacency, router.allowed[0].clone());
    let mut pairs: Vec<(u64, usize, usize)> = Vec::new();
    for (ka, &a) in items.iter().enumerate() {
        if !single(a) {
            continue;
        }
        let field_a = unit.field(&atoms[a].regions);
        for (kb, &b) in items.iter().enumerate() {
            if ka == kb || a == b || !single(b) {
                continue;
            }
            let d = atoms[b]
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
    pairs.sort_unstable();
    let mut chosen: Vec<(usize, usize)> = Vec::new();
    let mut bar = better_than;
    while chosen.len() < MAX_SHUTTLES {
        // Pairs whose items are in no chosen pair.
        let fresh = |&&(_, ka, kb): &&(u64, usize, usize)| {
            chosen
                .iter()
                .all(|&(a, b)| a != ka && a != kb && b != ka && b != kb)
        };
        let mut round: Option<(Shuttled, (usize, usize))> = None;
        for &(_, ka, kb) in pairs.iter().filter(fresh).take(MAX_PAIRS) {
            let mut pick = chosen.clone();
            pick.push((ka, kb));
            let Some(candidate) = shuttles_for(router, label, &items, &pick) else {
                continue;
            };
            let c = objective(&candidate);
            let cheaper = c < bar && round.as_ref().is_none_or(|(r, _)| c < objective(r));
            if cheaper && accept(&candidate) {
                round = Some((candidate, (ka, kb)));
            }
        }
        let Some((best, pair)) = round else {
            break;
        };
        bar = objective(&best);
        chosen.push(pair);
        out.push(Shuttled {
            at: std::time::Instant::now(),
            ..best
        });
    }
    out
}

/// The plan with a shuttle for each (kept, dropped) pair of `label`'s
/// demand items: the team rests on the other items, then each shuttle
/// robot in turn goes out to its dropped item and back.
fn shuttles_for(
    router: &Router<'_, '_>,
    label: ltlteam_automata::Cube,
    items: &[usize],
    pairs: &[(usize, usize)],
) -> Option<Shuttled> {
    let (mission, atoms) = (router.mission, router.atoms);
    let env = &mission.environment;
    let dropped: Vec<usize> = pairs.iter().map(|&(_, kb)| kb).collect();
    let rest = router.park_on(label, &dropped)?;
    let last = rest.configs.last()?.clone();
    let mut used = vec![false; last.len()];
    let mut cycle = Vec::new();
    let mut cycle_cost = 0;
    for &(ka, kb) in pairs {
        let (a, b) = (items[ka], items[kb]);
        // A robot resting on a region of atom a, by the cheapest way
        // through regions nobody rests on, to a region of atom b.
        let mut found: Option<(u64, usize, Vec<usize>)> = None;
        for (i, &at) in last.iter().enumerate() {
            if used[i] || !atoms[a].regions.contains(&(at as usize)) {
                continue;
            }
            let class = &mission.classes[mission.robots[i].class.index()];
            let free: Vec<bool> = (0..env.regions.len())
                .map(|r| router.allowed[i][r] && (r == at as usize || !last.contains(&(r as u16))))
                .collect();
            if let Some((cost, way)) = cheapest_way(class, &free, at as usize, &atoms[b].regions) {
                if found.as_ref().is_none_or(|f| cost < f.0) {
                    found = Some((cost, i, way));
                }
            }
        }
        let (cost, robot, way) = found?;
        used[robot] = true;
        cycle_cost += 2 * cost;
        // Out along the way, then back, without the resting region twice.
        for &r in way.iter().chain(way[1..way.len() - 1].iter().rev()) {
            let mut config = last.clone();
            config[robot] = r as u16;
            cycle.push(config);
        }
    }
    Some(Shuttled {
        configs: rest.configs,
        cycle,
        prefix_cost: rest.cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}

/// The cheapest way for a robot of `class` from `from` to a region of
/// `to`, through regions where `free` holds: its cost (thousandths) and
/// regions, `from` first.
fn cheapest_way(
    class: &ltlteam_env::Class,
    free: &[bool],
    from: usize,
    to: &[usize],
) -> Option<(u64, Vec<usize>)> {
    let mut dist = vec![u64::MAX; free.len()];
    let mut parent = vec![usize::MAX; free.len()];
    let mut heap = BinaryHeap::new();
    dist[from] = 0;
    heap.push(Reverse((0u64, from)));
    while let Some(Reverse((d, v))) = heap.pop() {
        if d > dist[v] {
            continue;
        }
        if v != from && to.contains(&v) {
            let mut path = vec![v];
            let mut at = v;
            while parent[at] != usize::MAX {
                at = parent[at];
                path.push(at);
            }
            path.reverse();
            return Some((d, path));
        }
        for &(w, c) in &class.adjacency[v] {
            let w = w.index();
            if free[w] && d + c < dist[w] {
                dist[w] = d + c;
                parent[w] = v;
                heap.push(Reverse((d + c, w)));
            }
        }
    }
    None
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

/// Routes the team to rest on `label`'s demands, all but the items
/// `dropped` (indices into the demands).
#[allow(clippy::too_many_arguments)]
fn park_on(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    atoms: &[Atom],
    label: ltlteam_automata::Cube,
    allowed: &[Vec<bool>],
    starts: &[u16],
    robot_block: &[usize],
    dropped: &[usize],
) -> Option<Routed> {
    let env = &mission.environment;
    let n = starts.len();
    let regions = env.regions.len();
    let class_of = |i: usize| mission.robots[i].class.index();
    // Where robot i may rest in the final configuration: it makes no atom
    // true that the label negates, and it may stay.
    let rest_ok = |i: usize, r: usize| {
        allowed[i][r] && env.regions[r].stay && spec.block_atoms[robot_block[i]][r] & label.neg == 0
    };
    // Demands: one item per robot an atom needs.
    let mut items: Vec<usize> = Vec::new();
    for p in 0..atoms.len() {
        if label.pos >> p & 1 == 1 {
            items.extend(std::iter::repeat_n(p, atoms[p].at_least));
        }
    }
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
    let eligible = |i: usize, p: usize| match atoms[p].who {
        Who::Anyone => true,
        Who::Robot(r) => r == i,
        Who::Class(c) => mission.robots[i].class == c,
    };
    // Each robot's distance to each demanded atom's resting regions.
    let mut from_robot: Vec<Vec<u64>> = Vec::with_capacity(n);
    for i in 0..n {
        from_robot.push(field(spec, class_of(i), &allowed[i], &[starts[i] as usize]));
    }
    let sites = |i: usize, p: usize| -> Vec<usize> {
        atoms[p]
            .regions
            .iter()
            .copied()
            .filter(|&r| rest_ok(i, r))
            .collect()
    };
    let cost: Vec<Vec<u64>> = items
        .iter()
        .map(|&p| {
            (0..n)
                .map(|i| {
                    if !eligible(i, p) {
                        return INF;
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
            .filter(|&r| !taken[r] && from_robot[i][r] < INF)
            .min_by_key(|&r| (from_robot[i][r], r))?;
        taken[site] = true;
        goal[i] = Some(site as u16);
    }
    // The others stay where they are when they may, else step to the
    // nearest region they may rest in.
    for i in 0..n {
        if goal[i].is_some() {
            continue;
        }
        let s = starts[i] as usize;
        let site = if rest_ok(i, s) && !taken[s] {
            s
        } else {
            (0..regions)
                .filter(|&r| rest_ok(i, r) && !taken[r] && from_robot[i][r] < INF)
                .min_by_key(|&r| (from_robot[i][r], r))?
        };
        taken[site] = true;
        goal[i] = Some(site as u16);
    }
    let goal: Vec<u16> = goal
        .into_iter()
        .map(|g| g.expect("every robot has a goal"))
        .collect();
    // A goal that is another robot's start: that robot has to leave first,
    // so the robots whose start is nobody's goal go first; then the
    // farthest first.
    let is_goal = |r: u16| goal.contains(&r);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| {
        (
            Reverse(!is_goal(starts[i]) && goal[i] == starts[i]),
            Reverse(from_robot[i][goal[i] as usize]),
            i,
        )
    });
    let horizon = (regions as u32)
        .saturating_mul(2)
        .saturating_add(4 * n as u32 + 64);
    let mut reservations = Reservations::default();
    let mut paths: Vec<Vec<u16>> = vec![Vec::new(); n];
    let mut total = 0u64;
    for (k, &i) in order.iter().enumerate() {
        let to_goal = field(spec, class_of(i), &allowed[i], &[goal[i] as usize]);
        // The robots still to route sit on their starts at the first two
        // instants; after that the later robot's own route keeps clear.
        let mut taken_now = std::mem::take(&mut reservations);
        let waiting: Vec<u16> = order[k + 1..].iter().map(|&j| starts[j]).collect();
        for &r in &waiting {
            taken_now.at.insert((r, 0));
            taken_now.at.insert((r, 1));
        }
        let found = route(
            spec,
            class_of(i),
            &allowed[i],
            starts[i],
            goal[i],
            &to_goal,
            &taken_now,
            horizon,
        );
        for &r in &waiting {
            taken_now.at.remove(&(r, 0));
            taken_now.at.remove(&(r, 1));
        }
        reservations = taken_now;
        let (path, c) = found?;
        reservations.add(&path);
        total += c;
        paths[i] = path;
    }
    // Every conflict was checked by the later robot of each pair against
    // the earlier one's reservations (the earlier one kept off the later
    // one's start for the first two instants).
    let steps = paths.iter().map(Vec::len).max().unwrap_or(1);
    let mut configs = Vec::with_capacity(steps);
    for t in 0..steps {
        configs.push(
            paths
                .iter()
                .map(|p| p[t.min(p.len() - 1)])
                .collect::<Vec<u16>>(),
        );
    }
    Some(Routed {
        configs,
        cost: total,
    })
}
