//! First plans for visits, read off the task's conjunction instead of its
//! automaton: robots walk closed tours through what the task asks to visit
//! forever (`G F a`), pass what it asks to reach once (`F a`) on their way
//! there, and never enter what it forbids (`G !a`).
//!
//! A task over hundreds of atoms (surveillance of hundreds of regions) has
//! no automaton whose letters hold its atoms, and a task with many `F` or
//! `G F` parts makes the product's search slow to its first plan; both are
//! conjunctions that say all there is to know without an automaton.
//!
//! Each part's atom becomes an item: one region where it holds (the one
//! nearest the robots it counts) and those robots. Items are handed out
//! to robots, each robot's once-items ordered into a path from its start
//! and its forever-items into a closed tour, by the local search of
//! vehicle routing: nearest-neighbour construction, 2-opt within a tour
//! (Croes, "A Method for Solving Traveling-Salesman Problems", Operations
//! Research 1958) and relocation of single items between robots, each move
//! kept when it lowers the objective (prefix + suffix weight × cycle).
//!
//! The team then moves one robot at a time, the others resting (a robot in
//! the walker's way steps aside, [`crate::fleet::router::walk_through`]): in the
//! prefix each robot in turn walks from its start through its path to its
//! home on its tour; in the cycle each in turn walks its tour from home
//! and back. The objective counts moves, not time, so walking in turn costs
//! nothing, and nobody ever shares a region or swaps. The plan then goes
//! to the verifier like every other.
//!
//! The lower bound ([`bound`]) holds for every team run: the robots' walks
//! through the prefix and one round of the cycle hold a spanning tree of
//! the starts and items, and the cycle alone a spanning forest of the
//! forever-items with at most one tree a robot.

use crate::fleet::shuttle::walk_through;
use crate::limits::Limits;
use crate::model::distances::{Distances, UNREACHABLE};
use crate::outcome::Walk;
use crate::visits::shape::{Kind, Visits};
use crate::visits::space::{allowed_of, forbidden_start, never, Metrics, Nearest, Toured};
use ltlteam_env::Mission;
use rustc_hash::FxHashMap;

/// One place to visit.
struct Item {
    /// The region visited.
    at: usize,
    kind: Kind,
    /// The robots whose visit counts, that can get there.
    eligible: Vec<usize>,
}

/// Each robot's share: once-items in the order walked, then the tour.
#[derive(Clone, Default)]
struct Share {
    path: Vec<usize>,
    tour: Vec<usize>,
    /// The item the robot holds for good after its path (then no tour).
    held: Option<usize>,
}

/// What the local search needs: items, distances, the objective's weight.
struct Problem {
    items: Vec<Item>,
    /// Per metric, distances between items' regions (`d[a * n + b]`).
    between: Vec<Vec<u32>>,
    /// Per robot, its distance to each item's region.
    from_start: Vec<Vec<u32>>,
    metric_of: Vec<usize>,
    /// The suffix weight, thousandths.
    alpha: u64,
}

const INF: u64 = u64::MAX / 4;

/// The cost of a leg between two items that no walk joins (one in a
/// corner the goals held close off, the other outside): finite, so that
/// the local search sees each such leg it takes out.
const BROKEN: u64 = 1_000_000_000_000;

impl Problem {
    fn d(&self, i: usize, a: usize, b: usize) -> u64 {
        let n = self.items.len();
        match self.between[self.metric_of[i]][a * n + b] {
            UNREACHABLE => BROKEN,
            x => x as u64,
        }
    }

    fn s(&self, i: usize, a: usize) -> u64 {
        match self.from_start[i][a] {
            UNREACHABLE => INF,
            x => x as u64,
        }
    }

    /// The tour's length (thousandths), [`INF`] if it breaks.
    fn tour_length(&self, i: usize, tour: &[usize]) -> u64 {
        if tour.len() < 2 {
            return 0;
        }
        let mut total = 0u64;
        for k in 0..tour.len() {
            total = total.saturating_add(self.d(i, tour[k], tour[(k + 1) % tour.len()]));
        }
        total.min(INF)
    }

    /// The prefix's length: from the start through the path to the tour's
    /// nearest item; and that item's position in the tour.
    fn prefix(&self, i: usize, share: &Share) -> (u64, usize) {
        let mut total = 0u64;
        let mut at: Option<usize> = None;
        for &a in &share.path {
            total = total.saturating_add(match at {
                None => self.s(i, a),
                Some(p) => self.d(i, p, a),
            });
            at = Some(a);
        }
        let mut entry = (0u64, 0usize);
        if let Some(h) = share.held {
            entry.0 = match at {
                None => self.s(i, h),
                Some(p) => self.d(i, p, h),
            };
        } else if !share.tour.is_empty() {
            entry = (INF, 0);
            for (k, &b) in share.tour.iter().enumerate() {
                let c = match at {
                    None => self.s(i, b),
                    Some(p) => self.d(i, p, b),
                };
                if c < entry.0 {
                    entry = (c, k);
                }
            }
        }
        (total.saturating_add(entry.0).min(INF), entry.1)
    }

    /// Robot `i`'s part of the objective (millionths).
    fn cost(&self, i: usize, share: &Share) -> u128 {
        let (p, _) = self.prefix(i, share);
        let t = self.tour_length(i, &share.tour);
        if p >= INF || t >= INF {
            return u128::MAX / 4;
        }
        p as u128 * 1000 + self.alpha as u128 * t as u128
    }

    /// 2-opt on robot `i`'s tour until no exchange shortens it, within
    /// `budget` evaluations.
    fn two_opt(&self, i: usize, tour: &mut [usize], budget: &mut u64) {
        let k = tour.len();
        if k < 4 {
            return;
        }
        let mut improved = true;
        while improved && *budget > 0 {
            improved = false;
            for x in 0..k - 1 {
                for y in x + 2..k {
                    if x == 0 && y == k - 1 {
                        continue;
                    }
                    *budget = budget.saturating_sub(1);
                    let (a, b) = (tour[x], tour[x + 1]);
                    let (c, e) = (tour[y], tour[(y + 1) % k]);
                    let before = self.d(i, a, b) + self.d(i, c, e);
                    let after = self.d(i, a, c) + self.d(i, b, e);
                    if after < before {
                        tour[x + 1..=y].reverse();
                        improved = true;
                    }
                }
                if *budget == 0 {
                    return;
                }
            }
        }
    }

    /// Where item `a` goes into robot `i`'s share at the least cost: the
    /// share with it, and its cost.
    fn insert(&self, i: usize, share: &Share, a: usize) -> (u128, Share) {
        let cyclic = self.items[a].kind == Kind::Forever;
        let list = if cyclic { &share.tour } else { &share.path };
        // The cheapest place by the detour, then the exact cost there.
        let mut best = (INF, list.len());
        for k in 0..=list.len() {
            if cyclic && k == list.len() && !list.is_empty() {
                break;
            }
            let detour = if cyclic {
                if list.is_empty() {
                    0
                } else {
                    let prev = list[(k + list.len() - 1) % list.len()];
                    let next = list[k % list.len()];
                    (self.d(i, prev, a) + self.d(i, a, next)).saturating_sub(self.d(i, prev, next))
                }
            } else {
                let prev = if k == 0 {
                    self.s(i, a)
                } else {
                    self.d(i, list[k - 1], a)
                };
                let next = if k < list.len() {
                    let n = list[k];
                    let old = if k == 0 {
                        self.s(i, n)
                    } else {
                        self.d(i, list[k - 1], n)
                    };
                    self.d(i, a, n).saturating_sub(old)
                } else {
                    0
                };
                prev.saturating_add(next)
            };
            if detour < best.0 {
                best = (detour, k);
            }
        }
        let mut out = share.clone();
        let list = if cyclic { &mut out.tour } else { &mut out.path };
        list.insert(best.1, a);
        (self.cost(i, &out), out)
    }
}

/// At most this many passes of relocation.
const PASSES: usize = 8;
/// Robots tried for an item in relocation: the nearest by start, and the
/// owners of the nearest items.
const CANDIDATES: usize = 6;
/// Evaluations of 2-opt over a whole search.
const TWO_OPT_BUDGET: u64 = 300_000_000;

/// A plan for the visits `v` of `mission`. `None` when a walk finds no
/// way or a limit stops it.
pub fn plan(mission: &Mission, v: &Visits, limits: &Limits) -> Option<Toured> {
    let env = &mission.environment;
    let n = mission.robots.len();
    let regions = env.regions.len();
    if regions > u16::MAX as usize || n == 0 {
        return None;
    }
    let allowed = allowed_of(mission, &v.never);
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    if let Some(never) = forbidden_start(mission, &allowed) {
        return Some(never);
    }
    let m0 = Metrics::new(mission, &allowed);
    let mut near0 = Nearest::new(mission, &allowed, &m0, &starts);
    // Held items first, each at a region of its own.
    let mut items: Vec<Item> = Vec::new();
    for (k, atom) in v.held.iter().enumerate() {
        let taken: Vec<usize> = items.iter().map(|x| x.at).collect();
        match near0.region(atom, &|r| taken.contains(&r)) {
            Some(at) => items.push(Item {
                at,
                kind: Kind::Held,
                eligible: (0..n).filter(|&i| atom.counts(mission, i)).collect(),
            }),
            // Held goals that share their regions: not for tours.
            None if atom.regions.iter().any(|r| taken.contains(r)) => return None,
            None => return Some(never(&v.names[Kind::Held as usize][k])),
        }
    }
    let holders = items.len();
    // The regions held are taken for good: the others keep off them (the
    // holders walk to their own).
    let held_regions: Vec<usize> = items.iter().map(|x| x.at).collect();
    let restricted: Vec<Vec<bool>> = allowed
        .iter()
        .map(|row| {
            let mut row = row.clone();
            for &h in &held_regions {
                row[h] = false;
            }
            row
        })
        .collect();
    let m2 = if holders == 0 {
        None
    } else {
        Some(Metrics::new(mission, &restricted))
    };
    let metrics = m2.as_ref().unwrap_or(&m0);
    let atoms = v
        .forever
        .iter()
        .enumerate()
        .map(|(k, a)| (a, Kind::Forever, k))
        .chain(v.once.iter().enumerate().map(|(k, a)| (a, Kind::Once, k)));
    for (atom, kind, k) in atoms {
        let counted: Vec<usize> = (0..n).filter(|&i| atom.counts(mission, i)).collect();
        // A visit where a goal is held by robots it counts is made.
        let made = items.iter().any(|x| {
            x.kind == Kind::Held
                && atom.regions.binary_search(&x.at).is_ok()
                && x.eligible.iter().all(|i| counted.binary_search(i).is_ok())
        });
        if made {
            continue;
        }
        let Some(at) = near0.region(atom, &|_| false) else {
            return Some(never(&v.names[kind as usize][k]));
        };
        let same = items
            .iter_mut()
            .find(|x| x.kind != Kind::Held && x.at == at && x.eligible == counted);
        match same {
            Some(x) => {
                if kind == Kind::Forever {
                    x.kind = Kind::Forever;
                }
            }
            None => items.push(Item {
                at,
                kind,
                eligible: counted,
            }),
        }
    }
    if limits.reached(0, 0).is_some() {
        return None;
    }
    // Distances between items, and from the starts (a held region, off
    // the metric, is a source of its own).
    let k = items.len();
    let mut between = vec![Vec::new(); metrics.list.len()];
    // The items' fields, kept for the walks (where the map is not too
    // large for them, and without goals held: then the walks' metrics are
    // these).
    let keep = holders == 0 && k * regions * metrics.list.len() <= KEPT_FIELD_ENTRIES;
    let mut kept: crate::visits::timed_walks::Fields = FxHashMap::default();
    let mut from_start = vec![vec![UNREACHABLE; k]; n];
    for (m, dist) in metrics.list.iter().enumerate() {
        let mut table = vec![UNREACHABLE; k * k];
        for (a, item) in items.iter().enumerate() {
            let field = if item.kind == Kind::Held {
                let mut plus = restricted[metrics.first[m]].clone();
                plus[item.at] = true;
                dist.with_allowed(plus).field(&[item.at])
            } else {
                dist.field(&[item.at])
            };
            for (b, other) in items.iter().enumerate() {
                table[a * k + b] = field[other.at];
            }
            if keep {
                kept.insert((m, item.at), field.clone());
            }
            if holders == 0 {
                for i in (0..n).filter(|&i| metrics.of[i] == m) {
                    from_start[i][a] = field[starts[i]];
                }
            }
            if a % 64 == 0 && limits.reached(0, 0).is_some() {
                return None;
            }
        }
        between[m] = table;
    }
    // With goals held, the prefix may pass where they are held later: its
    // distances from the starts are the unrestricted ones.
    if holders > 0 {
        for (m, dist) in m0.list.iter().enumerate() {
            for (a, item) in items.iter().enumerate() {
                let field = dist.field(&[item.at]);
                for i in (0..n).filter(|&i| m0.of[i] == m) {
                    from_start[i][a] = field[starts[i]];
                }
            }
            if limits.reached(0, 0).is_some() {
                return None;
            }
        }
    }
    // Robots that cannot reach an item are not eligible for it.
    for (a, item) in items.iter_mut().enumerate() {
        item.eligible.retain(|&i| from_start[i][a] != UNREACHABLE);
        if item.eligible.is_empty() {
            return None;
        }
    }
    let problem = Problem {
        items,
        between,
        from_start,
        metric_of: metrics.of.clone(),
        alpha: mission.objective.suffix_weight,
    };
    // With goals held, only the cycle's forest holds on these distances
    // (the prefix may pass where goals are held later), beside the
    // assignment bound of the held goals.
    let bound = if holders == 0 {
        bound(&problem, n, true)
    } else {
        bound(&problem, (n - holders).max(1), false)
            .max(crate::bounds::hold_bound::hold_bound(mission).unwrap_or(0))
    };
    let shares = search(&problem, n, limits)?;
    // A share with a leg no walk joins has no walk.
    if (0..n).any(|i| problem.cost(i, &shares[i]) >= BROKEN as u128) {
        return None;
    }
    // The walks: holders over the regions the others keep off, and their
    // own.
    let mut walk_allowed = restricted;
    let mut own: Vec<Distances> = Vec::new();
    let mut walk_metric = metrics.of.clone();
    for (a, item) in problem
        .items
        .iter()
        .enumerate()
        .filter(|(_, x)| x.kind == Kind::Held)
    {
        let Some(i) = shares.iter().position(|s| s.held == Some(a)) else {
            continue;
        };
        walk_allowed[i][item.at] = true;
        own.push(metrics.list[metrics.of[i]].with_allowed(walk_allowed[i].clone()));
        walk_metric[i] = metrics.list.len() + own.len() - 1;
    }
    let dists: Vec<&Distances> = metrics.list.iter().chain(&own).collect();
    let prefix_dists: Vec<&Distances> = m0.list.iter().collect();
    let walks = Walks {
        mission,
        prefix: Space {
            allowed: &allowed,
            distances: &prefix_dists,
            metric_of: &m0.of,
        },
        cycle: Space {
            allowed: &walk_allowed,
            distances: &dists,
            metric_of: &walk_metric,
        },
        starts: &starts,
        known: keep.then_some(&kept),
        limits,
    };
    let routed = walk_all(&walks, &problem, shares)?;
    Some(Toured::Plan(routed, bound))
}

/// The indices of the `keep` smallest pairs of `by` (distance, index),
/// nearest first.
fn nearest<D: Ord + Copy>(mut by: Vec<(D, usize)>, keep: usize) -> Vec<usize> {
    if keep < by.len() {
        by.select_nth_unstable(keep);
        by.truncate(keep);
    }
    by.sort_unstable();
    by.into_iter().map(|(_, i)| i).collect()
}

/// Hands the items out and orders each robot's share.
fn search(p: &Problem, n: usize, limits: &Limits) -> Option<Vec<Share>> {
    let k = p.items.len();
    let mut shares = vec![Share::default(); n];
    let mut owner = vec![usize::MAX; k];
    // Held items to robots by a minimum-cost assignment; those robots
    // take nothing else.
    let held: Vec<usize> = (0..k).filter(|&a| p.items[a].kind == Kind::Held).collect();
    let mut fixed = vec![false; n];
    if !held.is_empty() {
        let cost: Vec<Vec<u64>> = held
            .iter()
            .map(|&a| {
                (0..n)
                    .map(|i| {
                        if p.items[a].eligible.binary_search(&i).is_ok() {
                            p.s(i, a).min(crate::model::assignment::INF - 1)
                        } else {
                            crate::model::assignment::INF
                        }
                    })
                    .collect()
            })
            .collect();
        let chosen = crate::model::assignment::assignment(&cost)?;
        for (&a, &i) in held.iter().zip(&chosen) {
            if p.s(i, a) >= INF {
                return None;
            }
            owner[a] = i;
            fixed[i] = true;
            shares[i].held = Some(a);
        }
    }
    // Items that no walk joins to the others (in corners that goals held
    // close off) form groups of their own: each group but the largest
    // gets a robot of its own, by a minimum-cost assignment.
    let free: Vec<usize> = (0..k).filter(|&a| p.items[a].kind != Kind::Held).collect();
    let mut group: Vec<usize> = (0..k).collect();
    fn root(group: &mut [usize], mut a: usize) -> usize {
        while group[a] != a {
            group[a] = group[group[a]];
            a = group[a];
        }
        a
    }
    for (x, &a) in free.iter().enumerate() {
        for &b in &free[x + 1..] {
            if p.between[0][a * k + b] != UNREACHABLE {
                let (ra, rb) = (root(&mut group, a), root(&mut group, b));
                if ra != rb {
                    group[ra.max(rb)] = ra.min(rb);
                }
            }
        }
    }
    let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
    for &a in &free {
        let r = root(&mut group, a);
        match groups.iter_mut().find(|(g, _)| *g == r) {
            Some((_, members)) => members.push(a),
            None => groups.push((r, vec![a])),
        }
    }
    if groups.len() > 1 {
        groups.sort_by_key(|(r, members)| (std::cmp::Reverse(members.len()), *r));
        let corners = &groups[1..];
        let cost: Vec<Vec<u64>> = corners
            .iter()
            .map(|(_, members)| {
                (0..n)
                    .map(|i| {
                        let fits = !fixed[i]
                            && members
                                .iter()
                                .all(|&a| p.items[a].eligible.binary_search(&i).is_ok());
                        if !fits {
                            return crate::model::assignment::INF;
                        }
                        members
                            .iter()
                            .map(|&a| p.s(i, a))
                            .min()
                            .unwrap_or(INF)
                            .min(crate::model::assignment::INF - 1)
                    })
                    .collect()
            })
            .collect();
        let chosen = crate::model::assignment::assignment(&cost)?;
        for ((_, members), &i) in corners.iter().zip(&chosen) {
            fixed[i] = true;
            for &a in members {
                owner[a] = i;
                if p.items[a].kind == Kind::Forever {
                    shares[i].tour.push(a);
                } else {
                    shares[i].path.push(a);
                }
            }
        }
    }
    // Each other item to its nearest eligible robot, then
    // nearest-neighbour orders.
    for (a, item) in p.items.iter().enumerate() {
        if item.kind == Kind::Held || owner[a] != usize::MAX {
            continue;
        }
        let i = *item
            .eligible
            .iter()
            .filter(|&&i| !fixed[i])
            .min_by_key(|&&i| (p.s(i, a), i))?;
        owner[a] = i;
        if item.kind == Kind::Forever {
            shares[i].tour.push(a);
        } else {
            shares[i].path.push(a);
        }
    }
    let mut budget = TWO_OPT_BUDGET;
    for (i, share) in shares.iter_mut().enumerate() {
        share.path = nearest_order(p, i, &share.path, None);
        let from = share.path.last().copied();
        share.tour = nearest_order(p, i, &share.tour, from);
        p.two_opt(i, &mut share.tour, &mut budget);
    }
    let mut costs: Vec<u128> = (0..n).map(|i| p.cost(i, &shares[i])).collect();
    // Nearest items to each, and nearest robots by start, for the
    // candidates of relocation.
    let near_items: Vec<Vec<usize>> = (0..k)
        .map(|a| {
            let by: Vec<(u32, usize)> = (0..k)
                .filter(|&b| b != a)
                .map(|b| {
                    let d = p
                        .between
                        .iter()
                        .map(|t| t[a * k + b])
                        .min()
                        .unwrap_or(UNREACHABLE);
                    (d, b)
                })
                .collect();
            nearest(by, 4 * CANDIDATES)
        })
        .collect();
    let near_robots: Vec<Vec<usize>> = (0..k)
        .map(|a| {
            let by: Vec<(u64, usize)> = p.items[a]
                .eligible
                .iter()
                .map(|&i| (p.s(i, a), i))
                .collect();
            nearest(by, CANDIDATES + 1)
        })
        .collect();
    if limits.reached(0, 0).is_some() {
        return None;
    }
    for _ in 0..PASSES {
        let mut improved = false;
        for a in 0..k {
            if a % 64 == 0 && limits.reached(0, 0).is_some() {
                return None;
            }
            let from = owner[a];
            if fixed[from] {
                continue;
            }
            let mut without = shares[from].clone();
            without.path.retain(|&x| x != a);
            without.tour.retain(|&x| x != a);
            let saved = costs[from] as i128 - p.cost(from, &without) as i128;
            let mut candidates: Vec<usize> = near_robots[a]
                .iter()
                .copied()
                .filter(|&i| i != from && !fixed[i])
                .take(CANDIDATES)
                .collect();
            for &b in &near_items[a] {
                let o = owner[b];
                if o != from
                    && !fixed[o]
                    && !candidates.contains(&o)
                    && p.items[a].eligible.binary_search(&o).is_ok()
                {
                    candidates.push(o);
                }
            }
            let mut best: Option<(i128, u128, usize, Share)> = None;
            for &to in &candidates {
                let (c, with) = p.insert(to, &shares[to], a);
                let added = c as i128 - costs[to] as i128;
                if added < saved && best.as_ref().is_none_or(|b| added < b.0) {
                    best = Some((added, c, to, with));
                }
            }
            if let Some((_, c, to, with)) = best {
                shares[to] = with;
                costs[to] = c;
                shares[from] = without;
                costs[from] = p.cost(from, &shares[from]);
                owner[a] = to;
                improved = true;
            }
        }
        for (i, share) in shares.iter_mut().enumerate() {
            p.two_opt(i, &mut share.tour, &mut budget);
            costs[i] = p.cost(i, share);
        }
        if !improved {
            break;
        }
    }
    ruin_and_recreate(
        p,
        &mut shares,
        &mut owner,
        &fixed,
        &near_items,
        &near_robots,
        limits,
    );
    let mut budget = TWO_OPT_BUDGET;
    for (i, share) in shares.iter_mut().enumerate() {
        p.two_opt(i, &mut share.tour, &mut budget);
    }
    Some(reassigned(p, n, shares))
}

/// Rounds of [`ruin_and_recreate`], at most; items taken out in each.
const RUIN_ROUNDS: usize = 2000;
const RUIN: usize = 10;

/// Ruin and recreate (Schrimpf, Schneider, Stamm-Wilbrandt and Dueck,
/// "Record Breaking Optimization Results Using the Ruin and Recreate
/// Principle", Journal of Computational Physics 2000): an item drawn at
/// random and its nearest items are taken out of their shares and put back
/// one by one, in a random order, where each costs least; the round is
/// kept when the robots' total is lower. A fixed number of rounds from a
/// fixed seed, so the same shares every run (a limit may end it sooner).
fn ruin_and_recreate(
    p: &Problem,
    shares: &mut [Share],
    owner: &mut [usize],
    fixed: &[bool],
    near_items: &[Vec<usize>],
    near_robots: &[Vec<usize>],
    limits: &Limits,
) {
    let k = p.items.len();
    if k < 2 {
        return;
    }
    let movable = |a: usize, owner: &[usize]| p.items[a].kind != Kind::Held && !fixed[owner[a]];
    let mut costs: Vec<u128> = (0..shares.len()).map(|i| p.cost(i, &shares[i])).collect();
    let mut draws = crate::model::draws::Draws(0x7015_0000 ^ k as u64);
    for round in 0..RUIN_ROUNDS.min(4 * k) {
        if round % 32 == 0 && limits.reached(0, 0).is_some() {
            return;
        }
        let a = draws.below(k);
        if !movable(a, owner) {
            continue;
        }
        let mut taken = vec![a];
        taken.extend(
            near_items[a]
                .iter()
                .copied()
                .filter(|&b| movable(b, owner))
                .take(RUIN - 1),
        );
        // Each robot's share and cost before the round, for the undo.
        let mut undo: Vec<(usize, Share, u128)> = Vec::new();
        let keep =
            |i: usize, shares: &[Share], costs: &[u128], undo: &mut Vec<(usize, Share, u128)>| {
                if undo.iter().all(|(j, _, _)| *j != i) {
                    undo.push((i, shares[i].clone(), costs[i]));
                }
            };
        let owners: Vec<usize> = taken.iter().map(|&b| owner[b]).collect();
        for (&b, &o) in taken.iter().zip(&owners) {
            keep(o, shares, &costs, &mut undo);
            shares[o].path.retain(|&x| x != b);
            shares[o].tour.retain(|&x| x != b);
        }
        for &(i, _, _) in &undo {
            costs[i] = p.cost(i, &shares[i]);
        }
        for x in (1..taken.len()).rev() {
            taken.swap(x, draws.below(x + 1));
        }
        let mut placed = true;
        for &b in &taken {
            let mut candidates: Vec<usize> = near_robots[b]
                .iter()
                .copied()
                .filter(|&i| !fixed[i])
                .collect();
            for &c in &near_items[b] {
                let o = owner[c];
                if !fixed[o]
                    && !candidates.contains(&o)
                    && p.items[b].eligible.binary_search(&o).is_ok()
                {
                    candidates.push(o);
                }
            }
            if let Some(&o) = owners.iter().find(|&&o| !candidates.contains(&o)) {
                if p.items[b].eligible.binary_search(&o).is_ok() {
                    candidates.push(o);
                }
            }
            let mut best: Option<(i128, u128, usize, Share)> = None;
            for &to in &candidates {
                let (c, with) = p.insert(to, &shares[to], b);
                let added = c as i128 - costs[to] as i128;
                if best.as_ref().is_none_or(|x| added < x.0) {
                    best = Some((added, c, to, with));
                }
            }
            let Some((_, c, to, with)) = best else {
                placed = false;
                break;
            };
            keep(to, shares, &costs, &mut undo);
            shares[to] = with;
            costs[to] = c;
            owner[b] = to;
        }
        let before: u128 = undo.iter().map(|(_, _, c)| *c).sum();
        let after: u128 = undo.iter().map(|(i, _, _)| costs[*i]).sum();
        if !placed || after >= before {
            for (i, share, cost) in undo {
                for &b in share.path.iter().chain(&share.tour) {
                    owner[b] = i;
                }
                shares[i] = share;
                costs[i] = cost;
            }
        }
    }
}

/// The shares handed to the robots anew by a minimum-cost assignment
/// (each robot's cost of each share from its own start): robots whose
/// shares cross (one's home on another's way) trade them. Kept only when
/// it is cheaper.
fn reassigned(p: &Problem, n: usize, shares: Vec<Share>) -> Vec<Share> {
    if n < 2 {
        return shares;
    }
    let fits = |i: usize, s: &Share| {
        s.path
            .iter()
            .chain(&s.tour)
            .chain(&s.held)
            .all(|&a| p.items[a].eligible.binary_search(&i).is_ok())
    };
    let busy: Vec<usize> = (0..n)
        .filter(|&i| {
            !shares[i].path.is_empty() || !shares[i].tour.is_empty() || shares[i].held.is_some()
        })
        .collect();
    if busy.len() > EXACT_REASSIGN {
        return swapped(p, n, shares, &fits);
    }
    let cost: Vec<Vec<u64>> = busy
        .iter()
        .map(|&k| {
            (0..n)
                .map(|i| {
                    if !fits(i, &shares[k]) {
                        return crate::model::assignment::INF;
                    }
                    p.cost(i, &shares[k])
                        .min(crate::model::assignment::INF as u128 - 1) as u64
                })
                .collect()
        })
        .collect();
    let Some(chosen) = crate::model::assignment::assignment(&cost) else {
        return shares;
    };
    let before: u128 = busy
        .iter()
        .enumerate()
        .map(|(row, &k)| cost[row][k] as u128)
        .sum();
    let after: u128 = (0..busy.len())
        .map(|row| cost[row][chosen[row]] as u128)
        .sum();
    if after >= before {
        return shares;
    }
    let mut out = vec![Share::default(); n];
    for (row, &k) in busy.iter().enumerate() {
        out[chosen[row]] = shares[k].clone();
    }
    out
}

/// Teams with more busy robots than this trade shares by pairs
/// ([`swapped`]) instead of one assignment.
const EXACT_REASSIGN: usize = 300;

/// Shares traded by pairs while a trade lowers the two robots' costs: each
/// robot with the owners of the items nearest its start.
fn swapped(
    p: &Problem,
    n: usize,
    mut shares: Vec<Share>,
    fits: &dyn Fn(usize, &Share) -> bool,
) -> Vec<Share> {
    let k = p.items.len();
    let mut cost: Vec<u128> = (0..n).map(|i| p.cost(i, &shares[i])).collect();
    let mut owner = vec![usize::MAX; k];
    for (i, s) in shares.iter().enumerate() {
        for &a in s.path.iter().chain(&s.tour).chain(&s.held) {
            owner[a] = i;
        }
    }
    for _ in 0..2 {
        let mut traded = false;
        for i in 0..n {
            let near = nearest((0..k).map(|a| (p.s(i, a), a)).collect(), CANDIDATES);
            for a in near {
                let j = owner[a];
                if j == i || j == usize::MAX || !fits(i, &shares[j]) || !fits(j, &shares[i]) {
                    continue;
                }
                let (ci, cj) = (p.cost(i, &shares[j]), p.cost(j, &shares[i]));
                if ci + cj < cost[i] + cost[j] {
                    shares.swap(i, j);
                    (cost[i], cost[j]) = (ci, cj);
                    for (x, s) in [(i, &shares[i]), (j, &shares[j])] {
                        for &b in s.path.iter().chain(&s.tour).chain(&s.held) {
                            owner[b] = x;
                        }
                    }
                    traded = true;
                }
            }
        }
        if !traded {
            break;
        }
    }
    shares
}

/// `list` in nearest-neighbour order from `from` (an item; the start when
/// `None`).
fn nearest_order(p: &Problem, i: usize, list: &[usize], from: Option<usize>) -> Vec<usize> {
    let mut left: Vec<usize> = list.to_vec();
    let mut out = Vec::with_capacity(left.len());
    let mut at = from;
    while !left.is_empty() {
        let (k, _) = left
            .iter()
            .enumerate()
            .min_by_key(|&(_, &a)| {
                let d = match at {
                    None => p.s(i, a),
                    Some(x) => p.d(i, x, a),
                };
                (d, a)
            })
            .expect("items left");
        let a = left.remove(k);
        out.push(a);
        at = Some(a);
    }
    out
}

/// Where robots may walk: per robot its regions, and its distances.
struct Space<'a> {
    allowed: &'a [Vec<bool>],
    distances: &'a [&'a Distances],
    metric_of: &'a [usize],
}

/// What the team's walks are made over: the prefix's space, and the
/// cycle's (off the regions held for good, but each holder's own).
struct Walks<'a> {
    mission: &'a Mission,
    prefix: Space<'a>,
    cycle: Space<'a>,
    starts: &'a [usize],
    /// The items' fields by (metric, region), when the spaces' metrics
    /// are the items'.
    known: Option<&'a crate::visits::timed_walks::Fields>,
    limits: &'a Limits,
}

/// The team's moves for the shares: in the prefix each robot walks its
/// path to its home, in the cycle its tour.
fn walk_all(w: &Walks<'_>, p: &Problem, mut shares: Vec<Share>) -> Option<Walk> {
    let (mission, allowed, starts) = (w.mission, w.prefix.allowed, w.starts);
    let n = starts.len();
    // Homes: the tour rotated to the item nearest the path's end.
    for (i, share) in shares.iter_mut().enumerate() {
        let (_, entry) = p.prefix(i, share);
        share.tour.rotate_left(entry);
    }
    let region = |a: usize| p.items[a].at;
    let mut home: Vec<usize> = (0..n)
        .map(|i| {
            let s = &shares[i];
            match (s.held.or(s.tour.first().copied()), s.path.last()) {
                (Some(a), _) => region(a),
                (None, Some(&a)) => region(a),
                (None, None) => starts[i],
            }
        })
        .collect();
    // Two homes in one region: the later robot rests elsewhere on its
    // tour.
    for i in 0..n {
        if (0..i).all(|j| home[j] != home[i]) {
            continue;
        }
        let tour = &mut shares[i].tour;
        let free = (1..tour.len()).find(|&k| (0..i).all(|j| home[j] != region(tour[k])));
        let k = free?;
        tour.rotate_left(k);
        home[i] = region(tour[0]);
    }
    let alpha = p.alpha as u128;
    let objective = |s: &Walk| s.prefix_cost as u128 * 1000 + alpha * s.cycle_cost as u128;
    let together = walk_together(w, p, &shares, &home);
    // Small teams: also one robot at a time, the cheaper kept (not with
    // goals held: a holder may not step aside).
    let holding = shares.iter().any(|s| s.held.is_some());
    let alone = match &together {
        _ if holding => None,
        Some(_) if n > ALONE_TOO => None,
        _ => walk_alone(mission, p, allowed, starts, &shares, &home),
    };
    match (together, alone) {
        (Some(t), Some(a)) => Some(if objective(&a) < objective(&t) { a } else { t }),
        (t, a) => t.or(a),
    }
}

/// The items' fields are kept for the walks up to this many entries.
const KEPT_FIELD_ENTRIES: usize = 32 << 20;

/// Teams of at most this many robots are also walked one robot at a time.
const ALONE_TOO: usize = 64;

/// The walks all at once ([`crate::visits::timed_walks`]): the prefix from the
/// starts through the paths to the homes, the cycle's round through the
/// tours from the homes and back.
fn walk_together(w: &Walks<'_>, p: &Problem, shares: &[Share], home: &[usize]) -> Option<Walk> {
    use crate::visits::timed_walks::{walk_team, Leg};
    let (mission, starts, limits) = (w.mission, w.starts, w.limits);
    let team_within = |space: &Space<'_>,
                       from: &[usize],
                       legs: &[Leg],
                       order: Vec<usize>,
                       pinned,
                       limits: &Limits| {
        walk_team(
            mission,
            space.allowed,
            space.distances,
            space.metric_of,
            from,
            legs,
            order,
            pinned,
            w.known,
            limits,
        )
    };
    let team = |space: &Space<'_>, from: &[usize], legs: &[Leg], order: Vec<usize>, pinned| {
        team_within(space, from, legs, order, pinned, limits)
    };
    let n = starts.len();
    let region = |a: usize| p.items[a].at;
    let legs: Vec<Leg> = (0..n)
        .map(|i| Leg {
            waypoints: shares[i].path.iter().map(|&a| region(a)).collect(),
            end: home[i],
        })
        .collect();
    // Robots whose start is another's home leave first; then the longest
    // walks.
    let homes: rustc_hash::FxHashSet<usize> = home.iter().copied().collect();
    let far = |i: usize| {
        let s = &shares[i];
        s.held
            .or(s.tour.first().copied())
            .or(s.path.last().copied())
            .map_or(0, |a| p.s(i, a))
    };
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| {
        let blocks = homes.contains(&starts[i]) && home[i] != starts[i];
        (
            !blocks,
            std::cmp::Reverse((legs[i].waypoints.len(), far(i))),
            i,
        )
    });
    // In a crowd no order may give walks for all: without once-visits on
    // the way, every robot goes home at once instead, after the walks one
    // by one had a fifth of the time left (under a time limit).
    let straight = legs.iter().all(|l| l.waypoints.is_empty());
    let capped = match limits.deadline {
        Some(d) if straight => {
            let now = std::time::Instant::now();
            Limits {
                deadline: Some(now + d.saturating_duration_since(now) / 5),
                ..limits.clone()
            }
        }
        _ => limits.clone(),
    };
    let (configs, prefix_cost) =
        team_within(&w.prefix, starts, &legs, order, 0, &capped).or_else(|| {
            if !straight {
                return None;
            }
            let space = &w.prefix;
            crate::visits::timed_walks::walk_team_at_once(
                mission,
                space.allowed,
                space.distances,
                space.metric_of,
                starts,
                home,
                w.known,
                limits,
            )
        })?;
    let legs: Vec<Leg> = (0..n)
        .map(|i| Leg {
            waypoints: shares[i].tour.iter().skip(1).map(|&a| region(a)).collect(),
            end: home[i],
        })
        .collect();
    // Holders first (they stay: the others keep clear of them), then the
    // longest tours.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| {
        (
            shares[i].held.is_none(),
            std::cmp::Reverse(legs[i].waypoints.len()),
            i,
        )
    });
    let holders = shares.iter().filter(|s| s.held.is_some()).count();
    let (mut round, cycle_cost) = team(&w.cycle, home, &legs, order, holders)?;
    if round.len() > 1 {
        round.pop();
    }
    Some(Walk {
        configs,
        cycle: round,
        prefix_cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}

/// The walks one robot at a time, the others resting.
fn walk_alone(
    mission: &Mission,
    p: &Problem,
    allowed: &[Vec<bool>],
    starts: &[usize],
    shares: &[Share],
    home: &[usize],
) -> Option<Walk> {
    let n = starts.len();
    let region = |a: usize| p.items[a].at;
    let mut now: Vec<u16> = starts.iter().map(|&r| r as u16).collect();
    let mut configs: Vec<Vec<u16>> = Vec::new();
    let mut prefix_cost = 0u64;
    let mut waiting: Vec<usize> = (0..n)
        .filter(|&i| !shares[i].path.is_empty() || home[i] != starts[i])
        .collect();
    while !waiting.is_empty() {
        let mut moved = false;
        let mut k = 0;
        while k < waiting.len() {
            let i = waiting[k];
            if now
                .iter()
                .enumerate()
                .any(|(j, &r)| j != i && r as usize == home[i])
            {
                k += 1;
                continue;
            }
            let targets: Vec<[usize; 1]> = shares[i].path.iter().map(|&a| [region(a)]).collect();
            let targets: Vec<&[usize]> = targets.iter().map(|t| &t[..]).collect();
            let walked = walk_through(mission, allowed, &now, i, &targets, home[i], true)
                .or_else(|| walk_through(mission, allowed, &now, i, &targets, home[i], false));
            match walked {
                Some((cost, steps)) => {
                    prefix_cost += cost;
                    configs.extend(steps);
                    now[i] = home[i] as u16;
                    waiting.remove(k);
                    moved = true;
                }
                None if targets.is_empty() && now[i] as usize == home[i] => {
                    waiting.remove(k);
                    moved = true;
                }
                None => k += 1,
            }
        }
        if !moved && !waiting.is_empty() {
            return None;
        }
    }
    configs.push(now.clone());
    let mut cycle: Vec<Vec<u16>> = Vec::new();
    let mut cycle_cost = 0u64;
    for i in 0..n {
        let tour = &shares[i].tour;
        if tour.len() < 2 {
            continue;
        }
        let targets: Vec<[usize; 1]> = tour[1..].iter().map(|&a| [region(a)]).collect();
        let targets: Vec<&[usize]> = targets.iter().map(|t| &t[..]).collect();
        let (cost, steps) = walk_through(mission, allowed, &now, i, &targets, home[i], true)
            .or_else(|| walk_through(mission, allowed, &now, i, &targets, home[i], false))?;
        cycle_cost += cost;
        cycle.extend(steps);
    }
    if cycle.is_empty() {
        cycle.push(now);
    }
    Some(Walk {
        configs,
        cycle,
        prefix_cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}

/// A lower bound (millionths) on every team run's objective, from the
/// distances of the robots' own metrics (the least of them between two
/// items, the least eligible robot's from the starts).
///
/// Robot `i`'s walk through the prefix and one round of the cycle is
/// connected, starts at its start and visits its items: a spanning tree of
/// its start and items, its once-items' edges and the edge from the start
/// weighing at least min(1, α) times their distance and the forever-items'
/// edges (within its cycle's closed walk, which visits them all) α times
/// theirs; all robots' trees joined at a root make a spanning tree of the
/// root and all items. And the cycle's closed walks (one a robot) through
/// the forever-items hold a spanning forest of them with at most one tree
/// a robot: the minimum spanning tree less its heaviest edges, one fewer
/// than there are robots. The larger of the two.
fn bound(p: &Problem, n: usize, with_tree: bool) -> u128 {
    let k = p.items.len();
    let alpha = p.alpha as u128;
    let low = alpha.min(1000);
    let d = |a: usize, b: usize| -> u128 {
        let m = p
            .between
            .iter()
            .map(|t| t[a * k + b])
            .min()
            .unwrap_or(UNREACHABLE);
        if m == UNREACHABLE {
            u128::MAX / 8
        } else {
            m as u128
        }
    };
    let s = |a: usize| -> u128 {
        p.items[a]
            .eligible
            .iter()
            .map(|&i| p.from_start[i][a])
            .min()
            .filter(|&x| x != UNREACHABLE)
            .map_or(u128::MAX / 8, |x| x as u128)
    };
    // Prim's algorithm from the root (node k).
    let weight = |a: usize, b: usize| -> u128 {
        let forever = |a: usize| p.items[a].kind == Kind::Forever;
        let w = if forever(a) && forever(b) { alpha } else { low };
        w * d(a, b)
    };
    let mut best: Vec<u128> = (0..k).map(|a| low * s(a)).collect();
    let mut done = vec![false; k];
    let mut tree = 0u128;
    for _ in 0..k {
        let Some(a) = (0..k).filter(|&a| !done[a]).min_by_key(|&a| (best[a], a)) else {
            break;
        };
        done[a] = true;
        tree = tree.saturating_add(best[a]);
        for b in 0..k {
            if !done[b] {
                best[b] = best[b].min(weight(a, b));
            }
        }
    }
    // The forever-items' minimum spanning tree, less its heaviest edges.
    let forever: Vec<usize> = (0..k)
        .filter(|&a| p.items[a].kind == Kind::Forever)
        .collect();
    let f = forever.len();
    let mut forest = 0u128;
    if f > n {
        let mut edges = Vec::with_capacity(f);
        let mut best: Vec<u128> = vec![u128::MAX / 8; f];
        let mut done = vec![false; f];
        best[0] = 0;
        for step in 0..f {
            let Some(x) = (0..f).filter(|&x| !done[x]).min_by_key(|&x| (best[x], x)) else {
                break;
            };
            done[x] = true;
            if step > 0 {
                edges.push(best[x]);
            }
            for y in 0..f {
                if !done[y] {
                    best[y] = best[y].min(d(forever[x], forever[y]));
                }
            }
        }
        // f - 1 edges; the n - 1 heaviest go.
        edges.sort_unstable();
        let light: u128 = edges[..f - n]
            .iter()
            .fold(0u128, |t, &e| t.saturating_add(e));
        forest = alpha.saturating_mul(light);
    }
    let b = if with_tree { tree.max(forest) } else { forest };
    if b >= u128::MAX / 16 {
        0
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mission(task: &str) -> Mission {
        crate::testing::path(&["a", "b", "c", "d", "e", "f"], &[], &["a", "f"], task)
    }

    #[test]
    fn a_tour_serves_every_visit_and_passes_the_verifier() {
        let m = mission("G F b & G F c & G F d & G F e");
        let v = crate::visits::shape::shape(&m).expect("visits");
        let Some(Toured::Plan(routed, bound)) = plan(&m, &v, &Limits::default()) else {
            panic!("no plan");
        };
        let check = crate::check::verify::PlanToCheck {
            robots: vec!["R1".into(), "R2".into()],
            prefix: names(&m, &routed.configs[..routed.configs.len() - 1]),
            suffix: names(&m, &routed.cycle),
            suffix_cycles: 1,
            claimed: None,
            revision: None,
        };
        let verified = crate::check::verify::verify(&m, &check).expect("verified");
        let objective = verified.prefix_cost as u128 * 1000 + 1000 * verified.suffix_cost as u128;
        assert!(bound <= objective, "{bound} > {objective}");
        assert!(bound > 0);
    }

    fn names(m: &Mission, cs: &[Vec<u16>]) -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|&r| m.environment.regions[r as usize].name.clone())
                    .collect()
            })
            .collect()
    }
}
