//! The tours' vehicle-routing problem: items (one region a visit) handed
//! out to robots, each robot's once-items ordered into a path from its start
//! and its forever-items into a closed tour, by local search:
//! nearest-neighbour construction, 2-opt within a tour (Croes, "A Method
//! for Solving Traveling-Salesman Problems", Operations Research 1958),
//! relocation of single items between robots, ruin and recreate, and a
//! last assignment of the shares; and the spanning-tree bound that holds
//! for every team run ([`bound`]).

use crate::limits::Limits;
use crate::model::distances::UNREACHABLE;
use crate::visits::shape::Kind;

/// One place to visit.
pub(crate) struct Item {
    /// The region visited.
    pub(crate) at: usize,
    pub(crate) kind: Kind,
    /// The robots whose visit counts, that can get there.
    pub(crate) eligible: Vec<usize>,
}
/// Each robot's share: once-items in the order walked, then the tour.
#[derive(Clone, Default)]
pub(crate) struct Share {
    pub(crate) path: Vec<usize>,
    pub(crate) tour: Vec<usize>,
    /// The item the robot holds for good after its path (then no tour).
    pub(crate) held: Option<usize>,
}
/// What the local search needs: items, distances, the objective's weight.
pub(crate) struct Problem {
    pub(crate) items: Vec<Item>,
    /// Per metric, distances between items' regions (`d[a * n + b]`).
    pub(crate) between: Vec<Vec<u32>>,
    /// Per robot, its distance to each item's region.
    pub(crate) from_start: Vec<Vec<u32>>,
    pub(crate) metric_of: Vec<usize>,
    /// The suffix weight, thousandths.
    pub(crate) alpha: u64,
}
pub(crate) const INF: u64 = u64::MAX / 4;
/// The cost of a leg between two items that no walk joins (one in a
/// corner the goals held close off, the other outside): finite, so that
/// the local search sees each such leg it takes out.
pub(crate) const BROKEN: u64 = 1_000_000_000_000;
impl Problem {
    pub(crate) fn d(&self, i: usize, a: usize, b: usize) -> u64 {
        let n = self.items.len();
        match self.between[self.metric_of[i]][a * n + b] {
            UNREACHABLE => BROKEN,
            x => x as u64,
        }
    }

    pub(crate) fn s(&self, i: usize, a: usize) -> u64 {
        match self.from_start[i][a] {
            UNREACHABLE => INF,
            x => x as u64,
        }
    }

    /// The tour's length (thousandths), [`INF`] if it breaks.
    pub(crate) fn tour_length(&self, i: usize, tour: &[usize]) -> u64 {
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
    pub(crate) fn prefix(&self, i: usize, share: &Share) -> (u64, usize) {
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
    pub(crate) fn cost(&self, i: usize, share: &Share) -> u128 {
        let (p, _) = self.prefix(i, share);
        let t = self.tour_length(i, &share.tour);
        if p >= INF || t >= INF {
            return u128::MAX / 4;
        }
        p as u128 * 1000 + self.alpha as u128 * t as u128
    }

    /// 2-opt on robot `i`'s tour until no exchange shortens it, within
    /// `budget` evaluations.
    pub(crate) fn two_opt(&self, i: usize, tour: &mut [usize], budget: &mut u64) {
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
    pub(crate) fn insert(&self, i: usize, share: &Share, a: usize) -> (u128, Share) {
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
pub(crate) const PASSES: usize = 8;
/// Robots tried for an item in relocation: the nearest by start, and the
/// owners of the nearest items.
pub(crate) const CANDIDATES: usize = 6;
/// Evaluations of 2-opt over a whole search.
pub(crate) const TWO_OPT_BUDGET: u64 = 300_000_000;
/// The indices of the `keep` smallest pairs of `by` (distance, index),
/// nearest first.
pub(crate) fn nearest<D: Ord + Copy>(mut by: Vec<(D, usize)>, keep: usize) -> Vec<usize> {
    if keep < by.len() {
        by.select_nth_unstable(keep);
        by.truncate(keep);
    }
    by.sort_unstable();
    by.into_iter().map(|(_, i)| i).collect()
}
/// Hands the items out and orders each robot's share.
pub(crate) fn search(p: &Problem, n: usize, limits: &Limits) -> Option<Vec<Share>> {
    let k = p.items.len();
    let mut shares = vec![Share::default(); n];
    let mut owner = vec![usize::MAX; k];
    // Held items to robots by a minimum-cost assignment; those robots
    // take nothing else.
    let mut fixed = vec![false; n];
    holders(p, &mut shares, &mut owner, &mut fixed)?;
    // Items that no walk joins to the others (in corners that goals held
    // close off) form groups of their own: each group but the largest
    // gets a robot of its own, by a minimum-cost assignment.
    corners(p, &mut shares, &mut owner, &mut fixed)?;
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
/// The held items to robots by a minimum-cost assignment (each robot then
/// `fixed`, holding its item). `None` when no assignment exists.
fn holders(
    p: &Problem,
    shares: &mut [Share],
    owner: &mut [usize],
    fixed: &mut [bool],
) -> Option<()> {
    let (k, n) = (p.items.len(), shares.len());
    let held: Vec<usize> = (0..k).filter(|&a| p.items[a].kind == Kind::Held).collect();
    if held.is_empty() {
        return Some(());
    }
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
    Some(())
}

/// The items no walk joins to the others (in corners that goals held close
/// off), in groups: each group but the largest to a robot of its own (not
/// `fixed` already, then fixed), by a minimum-cost assignment. `None` when
/// no assignment exists.
fn corners(
    p: &Problem,
    shares: &mut [Share],
    owner: &mut [usize],
    fixed: &mut [bool],
) -> Option<()> {
    let (k, n) = (p.items.len(), shares.len());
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
    Some(())
}

/// Rounds of [`ruin_and_recreate`], at most; items taken out in each.
pub(crate) const RUIN_ROUNDS: usize = 2000;
pub(crate) const RUIN: usize = 10;
/// Ruin and recreate (Schrimpf, Schneider, Stamm-Wilbrandt and Dueck,
/// "Record Breaking Optimization Results Using the Ruin and Recreate
/// Principle", Journal of Computational Physics 2000): an item drawn at
/// random and its nearest items are taken out of their shares and put back
/// one by one, in a random order, where each costs least; the round is
/// kept when the robots' total is lower. A fixed number of rounds from a
/// fixed seed, so the same shares every run (a limit may end it sooner).
pub(crate) fn ruin_and_recreate(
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
pub(crate) fn reassigned(p: &Problem, n: usize, shares: Vec<Share>) -> Vec<Share> {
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
pub(crate) const EXACT_REASSIGN: usize = 300;
/// Shares traded by pairs while a trade lowers the two robots' costs: each
/// robot with the owners of the items nearest its start.
pub(crate) fn swapped(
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
pub(crate) fn nearest_order(
    p: &Problem,
    i: usize,
    list: &[usize],
    from: Option<usize>,
) -> Vec<usize> {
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
pub(crate) fn bound(p: &Problem, n: usize, with_tree: bool) -> u128 {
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
