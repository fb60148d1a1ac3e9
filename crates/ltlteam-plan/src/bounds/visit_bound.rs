//! A lower bound for tasks that send robots round: where the task is a
//! conjunction with parts `G F ψ`, ψ a conjunction of atoms, every lasso's
//! cycle has, for each such part, a configuration that satisfies ψ. Each
//! atom of ψ is a *slot*: some robot (a named one, one of a class, or any)
//! in one of its regions at some instant of the cycle; the slots of one ψ
//! whose regions are apart need distinct robots (they hold at once), and
//! so do the copies of a count `q>=n` (each in its own region of `q` when
//! `q` has `n` regions: no two robots share one).
//!
//! The robots' costs add up, so the objective is at least the cheapest way
//! to hand the slots to robots, each robot paying at least what its own
//! lasso through its slots costs:
//!
//! - a robot with slots of its own (`R@q`) walks from its start to a point
//!   p of its cycle, then round through its slots' regions and back to p:
//!   at least `min over p of d(s, p) + α (d(p, S_first) + path + d(S_last, p))`
//!   over the orders of its slots, `path` the order's distances between the
//!   slots' regions (exact over p, a few robots);
//! - any other robot at least `α path` plus a lower bound, by the
//!   triangle inequality, of the cheapest prefix and return to p, from the
//!   distances between its start and the first and last slots (no search
//!   over p: cheap for thousands).
//!
//! The slots of anyone and of a class are handed out over every partition
//! into groups, one group a robot, each partition a minimum-cost
//! assignment. Other parts of the task only constrain the runs more and
//! are left out, as are slots beyond [`MAX_SHARED`] (fewer slots, a
//! weaker bound). Distances are the classes' shortest costs over their
//! undirected moves (see [`ltlteam_env::Class`]).

use crate::model::assignment::{assignment, INF};
use crate::model::atoms::{self, Who};
use ltlteam_env::{Mission, COST_SCALE};
use ltlteam_ltl::{FormulaId, Node, Store};

/// The most slots of anyone or a class that are handed out (the
/// partitions of 8 are 4,140).
const MAX_SHARED: usize = 8;
/// The most slots of one named robot that are taken.
const MAX_OWN: usize = 4;
/// The most robots the bound is computed for.
const MAX_ROBOTS: usize = 2000;
/// The most elementary steps the bound may take (about 0.1 s).
const MAX_WORK: u64 = 100_000_000;

/// One demand of a visit: some robot that `who` admits in `regions`.
#[derive(Clone, Debug)]
struct Slot {
    who: Who,
    regions: Vec<usize>,
    /// The `G F ψ` part it comes from.
    part: usize,
    /// The atom of ψ it comes from (copies of a count share it).
    atom: usize,
}

impl Slot {
    /// Whether `self` and `other` need two robots at once.
    fn apart(&self, other: &Slot) -> bool {
        if self.part != other.part {
            return false;
        }
        if self.atom == other.atom {
            return true;
        }
        !self
            .regions
            .iter()
            .any(|r| other.regions.binary_search(r).is_ok())
    }
}

/// The slots of the task's parts `G F ψ`.
fn slots(mission: &Mission, store: &Store, f: FormulaId) -> Vec<Slot> {
    let parts: Vec<FormulaId> = match store.node(f) {
        Node::And(xs) => xs.to_vec(),
        _ => vec![f],
    };
    let mut out = Vec::new();
    for (k, part) in parts.into_iter().enumerate() {
        let Node::Globally(g) = store.node(part) else {
            continue;
        };
        let Node::Finally(psi) = store.node(*g) else {
            continue;
        };
        let conj: Vec<FormulaId> = match store.node(*psi) {
            Node::And(xs) => xs.to_vec(),
            _ => vec![*psi],
        };
        // Only conjunctions of atoms: a part with more is left out whole.
        if !conj.iter().all(|&c| matches!(store.node(c), Node::Atom(_))) {
            continue;
        }
        for (j, c) in conj.into_iter().enumerate() {
            let Node::Atom(a) = store.node(c) else {
                unreachable!("checked above");
            };
            let Ok(atom) = atoms::resolve(mission, store.atom_name(*a)) else {
                continue;
            };
            if atom.is_compound() || atom.regions.is_empty() {
                continue;
            }
            // A count of as many robots as it has regions takes them all:
            // each copy its own region (no two robots share one).
            let all = atom.at_least == atom.regions.len();
            for copy in 0..atom.at_least.min(MAX_SHARED) {
                out.push(Slot {
                    who: atom.who,
                    regions: if all {
                        vec![atom.regions[copy]]
                    } else {
                        atom.regions.clone()
                    },
                    part: k,
                    atom: j,
                });
            }
        }
    }
    out
}

/// The bound (millionths), when the task has parts `G F ψ` that need
/// motion or placement; `None` when there are none, the team is too large,
/// or some slot cannot be reached (no plan, which the search says).
pub fn visit_bound(mission: &Mission) -> Option<u128> {
    let n = mission.robots.len();
    if n == 0 || n > MAX_ROBOTS {
        return None;
    }
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).ok()?;
    let all = slots(mission, &store, f);
    if all.is_empty() {
        return None;
    }
    let mut own: Vec<Vec<Slot>> = vec![Vec::new(); n];
    let mut shared: Vec<Slot> = Vec::new();
    for s in all {
        match s.who {
            Who::Robot(r) => {
                if own[r].len() < MAX_OWN && !own[r].iter().any(|o| o.regions == s.regions) {
                    own[r].push(s);
                }
            }
            _ => {
                if shared.len() < MAX_SHARED {
                    shared.push(s);
                }
            }
        }
    }
    // The work, kept below a budget (the bound comes before the search):
    // shared slots are left out from the last (a weaker bound) until it
    // fits, and with none left over budget there is no bound.
    let cells = mission.environment.regions.len() as u64;
    let work = |shared: usize| -> u64 {
        let per_named: u64 = own
            .iter()
            .filter(|o| !o.is_empty())
            .map(|o| {
                let t = (o.len() + shared) as u64;
                t * t * cells + t * t * t * (1 << t) + t * cells
            })
            .sum();
        let others = n as u64 * (1 << shared) * (shared * shared) as u64;
        let fields = (shared as u64 + 1) * cells * mission.classes.len() as u64;
        per_named + others + fields
    };
    while !shared.is_empty() && work(shared.len()) > MAX_WORK {
        shared.pop();
    }
    if work(shared.len()) > MAX_WORK {
        return None;
    }
    let w = mission.objective.suffix_weight as u128;
    let k = COST_SCALE as u128;
    let classes = mission.classes.len();
    // Per class, the distances from every shared slot's regions.
    let shared_fields: Vec<Vec<Vec<u64>>> = (0..classes)
        .map(|c| {
            if (0..n).any(|i| mission.robots[i].class.index() == c) {
                shared
                    .iter()
                    .map(|s| field(mission, c, &s.regions))
                    .collect()
            } else {
                Vec::new()
            }
        })
        .collect();
    // Robots with slots of their own: exact over the cycle's point.
    let named: Vec<usize> = (0..n).filter(|&r| !own[r].is_empty()).collect();
    let mut base = 0u128;
    // For each named robot, its bound with every subset of the shared
    // slots added (`INF` where it may not serve one).
    let mut named_costs: Vec<Vec<u128>> = Vec::new();
    for &r in &named {
        let c = mission.robots[r].class.index();
        let mut fields: Vec<Vec<u64>> = own[r]
            .iter()
            .map(|s| field(mission, c, &s.regions))
            .collect();
        fields.extend(shared_fields[c].iter().cloned());
        let from = crate::model::distances::class_costs(mission, r, mission.robots[r].start);
        let sets: Vec<&[usize]> = own[r]
            .iter()
            .chain(&shared)
            .map(|s| s.regions.as_slice())
            .collect();
        let m = own[r].len();
        let costs = own_costs(&from, &fields, &sets, m, k, w)?;
        let alone = costs[0];
        if alone >= INF as u128 {
            return None;
        }
        base += alone;
        let mut marginal = vec![INF as u128; 1 << shared.len()];
        for (b, x) in marginal.iter_mut().enumerate() {
            let serves = (0..shared.len()).filter(|&j| b >> j & 1 == 1).all(|j| {
                admits(mission, &shared[j], r) && !own[r].iter().any(|o| o.apart(&shared[j]))
            });
            if serves && costs[b] < INF as u128 {
                // Serving more never costs the robot less than serving its
                // own: the larger of the two bounds holds.
                *x = costs[b].max(alone) - alone;
            }
        }
        named_costs.push(marginal);
    }
    if shared.is_empty() {
        return (base > 0).then_some(base);
    }
    // Every other robot, per subset of the shared slots.
    let tours: Vec<Option<Tours>> = (0..classes)
        .map(|c| {
            (!shared_fields[c].is_empty()).then(|| {
                let sets: Vec<&[usize]> = shared.iter().map(|s| s.regions.as_slice()).collect();
                Tours::new(&shared_fields[c], &sets)
            })
        })
        .collect();
    let subsets = 1usize << shared.len();
    let keep = shared.len();
    // The cheapest `keep` other robots for each subset.
    let mut best: Vec<Vec<(u128, usize)>> = vec![Vec::new(); subsets];
    for r in (0..n).filter(|r| own[*r].is_empty()) {
        let c = mission.robots[r].class.index();
        let Some(t) = &tours[c] else { continue };
        let s = mission.robots[r].start.index();
        let reach: Vec<u64> = shared_fields[c].iter().map(|f| f[s]).collect();
        for (b, list) in best.iter_mut().enumerate().skip(1) {
            if (0..shared.len())
                .any(|j| b >> j & 1 == 1 && (!admits(mission, &shared[j], r) || reach[j] >= INF))
            {
                continue;
            }
            let x = t.other_cost(b, &reach, k, w);
            if x >= INF as u128 {
                continue;
            }
            list.push((x, r));
            if list.len() > 2 * keep {
                list.sort_unstable();
                list.truncate(keep);
            }
        }
    }
    for list in &mut best {
        list.sort_unstable();
        list.truncate(keep);
    }
    // Every partition of the shared slots into groups that may share a
    // robot, each group to a distinct robot.
    let mut cheapest: Option<u128> = None;
    for blocks in partitions(&shared) {
        let mut columns: Vec<usize> = (0..named.len()).map(|i| n + i).collect();
        for &b in &blocks {
            columns.extend(best[b].iter().map(|&(_, r)| r));
        }
        columns.sort_unstable();
        columns.dedup();
        if columns.len() < blocks.len() {
            continue;
        }
        let cost: Vec<Vec<u64>> = blocks
            .iter()
            .map(|&b| {
                columns
                    .iter()
                    .map(|&col| {
                        let x = if col >= n {
                            named_costs[col - n][b]
                        } else {
                            best[b]
                                .iter()
                                .find(|&&(_, r)| r == col)
                                .map_or(INF as u128, |&(x, _)| x)
                        };
                        x.min(INF as u128) as u64
                    })
                    .collect()
            })
            .collect();
        let Some(picked) = assignment(&cost) else {
            continue;
        };
        let total: u128 = picked
            .iter()
            .enumerate()
            .map(|(i, &j)| cost[i][j] as u128)
            .sum();
        cheapest = Some(cheapest.map_or(total, |c| c.min(total)));
    }
    let bound = base + cheapest?;
    (bound > 0).then_some(bound)
}

/// Whether robot `r` can serve `slot`.
fn admits(mission: &Mission, slot: &Slot, r: usize) -> bool {
    match slot.who {
        Who::Anyone => true,
        Who::Robot(x) => x == r,
        Who::Class(c) => mission.robots[r].class == c,
    }
}

/// The class's shortest costs (thousandths) from the nearest of `sources`
/// to every region ([`INF`] where it cannot get).
fn field(mission: &Mission, class: usize, sources: &[usize]) -> Vec<u64> {
    let adjacency = &mission.classes[class].adjacency;
    let allowed = &mission.classes[class].regions;
    let mut dist = vec![INF; adjacency.len()];
    let mut heap = std::collections::BinaryHeap::new();
    for &s in sources {
        if allowed[s] {
            dist[s] = 0;
            heap.push(std::cmp::Reverse((0u64, s)));
        }
    }
    while let Some(std::cmp::Reverse((d, r))) = heap.pop() {
        if d != dist[r] {
            continue;
        }
        for &(q, c) in &adjacency[r] {
            let nd = d.saturating_add(c);
            if nd < dist[q.index()] {
                dist[q.index()] = nd;
                heap.push(std::cmp::Reverse((nd, q.index())));
            }
        }
    }
    dist
}

/// The distance from set `i` (its field) to set `j`: the nearest of `j`'s
/// regions.
fn apart(field: &[u64], set: &[usize]) -> u64 {
    set.iter().map(|&q| field[q]).min().unwrap_or(INF)
}

/// `paths[first][mask][last]`: the cheapest walk (thousandths) through the
/// sets of `mask`, from set `first` to set `last`, each leg the distance
/// between the two sets (Held and Karp's recursion).
fn paths(between: &[Vec<u64>]) -> Vec<Vec<Vec<u64>>> {
    let k = between.len();
    (0..k)
        .map(|first| {
            let mut dp = vec![vec![INF; k]; 1 << k];
            dp[1 << first][first] = 0;
            for mask in 1..1usize << k {
                if mask >> first & 1 == 0 {
                    continue;
                }
                for last in 0..k {
                    let d = dp[mask][last];
                    if d >= INF {
                        continue;
                    }
                    for next in 0..k {
                        if mask >> next & 1 == 1 {
                            continue;
                        }
                        let nd = d.saturating_add(between[last][next]).min(INF);
                        let to = &mut dp[mask | 1 << next][next];
                        *to = (*to).min(nd);
                    }
                }
            }
            dp
        })
        .collect()
}

/// The distances between every two sets (their fields given).
fn between(fields: &[Vec<u64>], sets: &[&[usize]]) -> Vec<Vec<u64>> {
    fields
        .iter()
        .map(|f| sets.iter().map(|s| apart(f, s)).collect())
        .collect()
}

/// A named robot's bound (millionths) for its own `m` slots (the first
/// `m` sets) together with each subset `b` of the others (index `b`),
/// exact over the cycle's point: `min over p, first, last of K d(s, p) +
/// w (d(p, first) + path + d(last, p))`.
fn own_costs(
    from: &[u64],
    fields: &[Vec<u64>],
    sets: &[&[usize]],
    m: usize,
    k: u128,
    w: u128,
) -> Option<Vec<u128>> {
    let total = sets.len();
    let dist = between(fields, sets);
    let walks = paths(&dist);
    // ends[a][b]: min over p of K d(s, p) + w (d(p, a) + d(b, p)).
    let cells = from.len();
    let mut ends = vec![vec![INF as u128; total]; total];
    for a in 0..total {
        for b in a..total {
            let mut best = INF as u128;
            for p in 0..cells {
                let (x, y, z) = (from[p], fields[a][p], fields[b][p]);
                if x >= INF || y >= INF || z >= INF {
                    continue;
                }
                best = best.min(k * x as u128 + w * (y as u128 + z as u128));
            }
            ends[a][b] = best;
            ends[b][a] = best;
        }
    }
    let own_mask = (1usize << m) - 1;
    let out = (0..1usize << (total - m))
        .map(|b| {
            let mask = own_mask | b << m;
            let mut best = INF as u128;
            for first in 0..total {
                if mask >> first & 1 == 0 {
                    continue;
                }
                for last in 0..total {
                    let p = walks[first][mask][last];
                    if p >= INF || ends[first][last] >= INF as u128 {
                        continue;
                    }
                    best = best.min(w * p as u128 + ends[first][last]);
                }
            }
            best
        })
        .collect();
    Some(out)
}

/// The walks through the shared slots of one class, for the robots
/// without slots of their own.
struct Tours {
    walks: Vec<Vec<Vec<u64>>>,
    dist: Vec<Vec<u64>>,
}

impl Tours {
    fn new(fields: &[Vec<u64>], sets: &[&[usize]]) -> Tours {
        let dist = between(fields, sets);
        Tours {
            walks: paths(&dist),
            dist,
        }
    }

    /// The bound (millionths) of a robot at distances `reach` from the
    /// shared slots that serves the subset `b`: for each first and last
    /// slot, `w path` plus the cheapest `K x + w (y + z)` with `x + y ≥ A`,
    /// `x + z ≥ B`, `y + z ≥ D` (x the prefix to the cycle's point p, y and
    /// z its distances to the first and last slot, A and B the start's, D
    /// theirs), bounded below by four points of the dual.
    fn other_cost(&self, b: usize, reach: &[u64], k: u128, w: u128) -> u128 {
        let mut best = INF as u128;
        let slots = self.dist.len();
        for first in (0..slots).filter(|&j| b >> j & 1 == 1) {
            for last in (0..slots).filter(|&j| b >> j & 1 == 1) {
                let p = self.walks[first][b][last];
                let back = self.dist[last][first];
                if p >= INF || back >= INF || reach[first] >= INF || reach[last] >= INF {
                    continue;
                }
                let (a, bb, d) = (reach[first] as u128, reach[last] as u128, back as u128);
                let over = w.saturating_sub(k);
                let mut x = (k.min(w) * a + over * d)
                    .max(k.min(w) * bb + over * d)
                    .max(w * d);
                if 2 * w >= k {
                    x = x.max((k * (a + bb) + (2 * w - k) * d) / 2);
                }
                best = best.min(w * p as u128 + x);
            }
        }
        best
    }
}

/// The partitions of the slots into groups (bitsets) whose slots may
/// share a robot, by restricted growth strings.
fn partitions(slots: &[Slot]) -> Vec<Vec<usize>> {
    let k = slots.len();
    let mut out = Vec::new();
    let mut label = vec![0usize; k];
    fn go(
        i: usize,
        groups: usize,
        label: &mut Vec<usize>,
        slots: &[Slot],
        out: &mut Vec<Vec<usize>>,
    ) {
        if i == slots.len() {
            let mut blocks = vec![0usize; groups];
            for (j, &g) in label.iter().enumerate() {
                blocks[g] |= 1 << j;
            }
            out.push(blocks);
            return;
        }
        for g in 0..=groups {
            if (0..i).any(|j| label[j] == g && slots[j].apart(&slots[i])) {
                continue;
            }
            label[i] = g;
            go(i + 1, groups.max(g + 1), label, slots, out);
        }
    }
    go(0, 0, &mut label, slots, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::five as mission;

    #[test]
    fn visits_cost_at_least_their_cheapest_handing_out() {
        // R1 round a–e: 8 in the cycle; the start on the way.
        assert_eq!(
            visit_bound(&mission("G F R1@a & G F R1@e")),
            Some(8_000_000)
        );
        // R1 to e and back to a each cycle, R2 placed at c (1 move); R1
        // passes d on its way: 8 + 1.
        assert_eq!(
            visit_bound(&mission("G F R1@a & G F R1@e & G F (R2@c & d)")),
            Some(9_000_000)
        );
        // d and e at once: two robots, R3 to d (1) and R2 or R1 to e, or
        // R3 to e (2) and R2 to d (2); the cheapest is 1 + 3.
        assert_eq!(visit_bound(&mission("G F (d & e)")), Some(4_000_000));
        // d, then e, not at once: R3 serves both (2 to e, a cycle of 2).
        assert_eq!(visit_bound(&mission("G F d & G F e")), Some(3_000_000));
        // Already there: no bound.
        assert_eq!(visit_bound(&mission("G F a & G F c")), None);
        // Parts of other shapes are left out.
        assert_eq!(visit_bound(&mission("F G d")), None);
        assert_eq!(visit_bound(&mission("G F (d | e)")), None);
        // Two at the ends at once: both ends taken, R1 at a already and
        // R3 to e (2); not R2 to a beside R1 (1), which shares a region.
        assert_eq!(visit_bound(&mission("G F ends>=2")), Some(2_000_000));
    }

    #[test]
    fn partitions_keep_apart_slots_apart() {
        let m = mission("G F (d & e) & G F c");
        let mut store = Store::new();
        let f = m.parse_task(&mut store).unwrap();
        let s = slots(&m, &store, f);
        assert_eq!(s.len(), 3);
        // {d, e, c} into groups with d and e apart: 5 partitions of 3, less
        // the two that put d and e together.
        assert_eq!(partitions(&s).len(), 3);
    }
}
