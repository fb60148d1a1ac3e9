//! The core of the staged bound ([`crate::bounds::staged`]): a robot's
//! part of a lasso whose prefix demands come before its cycle's, and the
//! least way to share the demanded atoms among the robots. Read through
//! [`Places`], so that the bound is taken at the start and at every
//! configuration of the search alike.

use crate::model::requirements::{easier, Demand, Requirements};

/// A distance that cannot be walked.
pub(crate) const FAR: u64 = u64::MAX / 8;

/// Where the robots are and how far apart atoms are, as the bound reads
/// it: at the start (`staged::Metric`), or at a configuration of the search
/// ([`crate::bounds::heuristic`]).
pub(crate) trait Places {
    /// Robots in the team.
    fn robots(&self) -> usize;
    /// From robot `i`'s region to the nearest region where it makes atom
    /// `p` true; [`FAR`] when it cannot.
    fn from(&self, i: usize, p: usize) -> u64;
    /// For robot `i`, from the nearest regions of `p` to those of `q`.
    fn apart(&self, i: usize, p: usize, q: usize) -> u64;
    /// Whether `p` holds for robot `i` in one region only (then
    /// [`Places::apart`] from it is a distance between regions, not only
    /// a lower bound on one).
    fn single(&self, i: usize, p: usize) -> bool;
}

/// A lower bound (millionths) on robot `i`'s part of the objective of a
/// lasso under the suffix weight `alpha` (thousandths), given its share:
/// the atoms `first` it meets before the cycle, and `then` in it.
///
/// Say it walks `w` through `first` to the last of them, `l` (or stays
/// where it is), then `x` on to `z`, where it stands when the cycle
/// starts; its round of the cycle is a closed walk `T` from `z` through
/// `then`. Its part is at least `w + x + alpha T`, and `x + T` is at least
/// the open walk `P` from `l` through `then`, and at least `tour + g`:
/// `tour` the least closed walk through `then`, and `g` what reaching it
/// from `l` adds. With `p`, `q` the atoms `T` passes before and after `z`,
/// the triangle inequality gives `2x + d(p, z) + d(z, q) >= d(l, p) + d(l,
/// q)`, so `g >= (d(l, p) + d(l, q) - d(p, q)) / 2`, least over the pairs,
/// where `d(p, q)` is exact (atoms of one region each); `g = d(l, p)` for
/// a single atom `p`. So the part is at least
/// `w + min(1, alpha) max(P, tour + g) + max(0, alpha - 1) tour`.
pub(crate) fn part<P: Places>(
    pl: &P,
    i: usize,
    first: &[usize],
    then: &[usize],
    alpha: u64,
) -> u64 {
    let apart = |p: usize, q: usize| pl.apart(i, p, q);
    // Ends of the first stage: (atom, cost), or where it is.
    let ends: Vec<(Option<usize>, u64)> = if first.is_empty() {
        vec![(None, 0)]
    } else {
        let starts: Vec<u64> = first.iter().map(|&p| pl.from(i, p)).collect();
        held_karp(first, &starts, &apart)
            .into_iter()
            .zip(first)
            .map(|(c, &p)| (Some(p), c))
            .collect()
    };
    let tour = closed(pl, i, then);
    if tour >= FAR || then.iter().any(|&q| pl.from(i, q) >= FAR) {
        return FAR;
    }
    let exact = then.iter().all(|&q| pl.single(i, q));
    let best = ends
        .iter()
        .map(|&(e, w)| {
            if w >= FAR {
                return FAR;
            }
            if then.is_empty() {
                return 1000 * w;
            }
            let starts: Vec<u64> = then
                .iter()
                .map(|&q| match e {
                    Some(p) => apart(p, q),
                    None => pl.from(i, q),
                })
                .collect();
            let open = held_karp(then, &starts, &apart)
                .into_iter()
                .min()
                .unwrap_or(FAR);
            if open >= FAR {
                return FAR;
            }
            let g = if then.len() == 1 {
                starts[0]
            } else if exact {
                let mut g = FAR;
                for (a, &p) in then.iter().enumerate() {
                    for (b, &q) in then.iter().enumerate().skip(a + 1) {
                        let sum = starts[a] + starts[b];
                        g = g.min(sum.saturating_sub(apart(p, q)) / 2);
                    }
                }
                g
            } else {
                0
            };
            let reach = open.max(tour + g);
            1000 * w + alpha.min(1000) * reach + alpha.saturating_sub(1000) * tour
        })
        .min()
        .unwrap_or(FAR);
    best.min(FAR)
}

/// The least closed walk of robot `i` through `atoms` (0 for one atom or
/// none: it may rest there).
fn closed<P: Places>(pl: &P, i: usize, atoms: &[usize]) -> u64 {
    if atoms.len() < 2 {
        return 0;
    }
    let apart = |p: usize, q: usize| pl.apart(i, p, q);
    let (first, rest) = atoms.split_first().expect("two atoms");
    let starts: Vec<u64> = rest.iter().map(|&q| apart(*first, q)).collect();
    held_karp(rest, &starts, &apart)
        .into_iter()
        .zip(rest)
        .map(|(c, &q)| c.saturating_add(apart(q, *first)))
        .min()
        .unwrap_or(FAR)
}

/// Held–Karp: for each atom of `atoms`, the least walk through all of them
/// ending there, starting at atom `k` for `starts[k]`.
fn held_karp(atoms: &[usize], starts: &[u64], apart: &dyn Fn(usize, usize) -> u64) -> Vec<u64> {
    let k = atoms.len();
    let full = (1usize << k) - 1;
    let mut dp = vec![FAR; (full + 1) * k];
    for j in 0..k {
        dp[(1 << j) * k + j] = starts[j];
    }
    for mask in 1..=full {
        for j in 0..k {
            let here = dp[mask * k + j];
            if here >= FAR || mask >> j & 1 == 0 {
                continue;
            }
            for m in 0..k {
                if mask >> m & 1 == 0 {
                    let v = here.saturating_add(apart(atoms[j], atoms[m]));
                    let slot = &mut dp[(mask | 1 << m) * k + m];
                    if v < *slot {
                        *slot = v;
                    }
                }
            }
        }
    }
    (0..k).map(|j| dp[full * k + j].min(FAR)).collect()
}

/// One atom to be met: in which stage, and in which group of it (distinct
/// robots within a group).
#[derive(Clone, Copy)]
struct Item {
    atom: usize,
    then: bool,
    group: usize,
}

/// The least sum over robots of their parts, over the ways to share
/// `items` among them (each item to one robot, the items of a group to
/// distinct robots): a dynamic program over the robots and the subsets
/// of items they take.
fn least_share<P: Places>(pl: &P, items: &[Item], alpha: u64) -> u64 {
    let m = items.len();
    let full = (1usize << m) - 1;
    // Subsets that give one robot two items of one group.
    let clash = |sub: usize| {
        let mut seen: Vec<(bool, usize)> = Vec::new();
        (0..m).filter(|&k| sub >> k & 1 == 1).any(|k| {
            let key = (items[k].then, items[k].group);
            let dup = seen.contains(&key);
            seen.push(key);
            dup
        })
    };
    let allowed: Vec<bool> = (0..=full).map(|sub| !clash(sub)).collect();
    let mut best = vec![FAR; full + 1];
    best[0] = 0;
    let mut parts = vec![FAR; full + 1];
    let (mut first, mut then) = (Vec::new(), Vec::new());
    for i in 0..pl.robots() {
        // Robot i's part for each subset it may take.
        for sub in 1..=full {
            parts[sub] = FAR;
            if !allowed[sub] {
                continue;
            }
            first.clear();
            then.clear();
            for (k, it) in items.iter().enumerate() {
                let stage = if it.then { &mut then } else { &mut first };
                if sub >> k & 1 == 1 && !stage.contains(&it.atom) {
                    stage.push(it.atom);
                }
            }
            parts[sub] = part(pl, i, &first, &then, alpha);
        }
        let before = best.clone();
        for (mask, &b) in before.iter().enumerate() {
            if b >= FAR {
                continue;
            }
            let rest = full & !mask;
            let mut sub = rest;
            while sub != 0 {
                let c = parts[sub];
                if c < FAR {
                    let slot = &mut best[mask | sub];
                    *slot = (*slot).min(b + c);
                }
                sub = (sub - 1) & rest;
            }
        }
    }
    best[full]
}

/// The pairs of demands of the rest of a run from automaton state `b`: a
/// path's `s` to a state `c`, then a cycle's `l` through `c`; fewest atoms
/// first.
pub(crate) fn pairs(req: &Requirements, states: usize, b: u32) -> Vec<(Demand, Demand)> {
    let mut pairs: Vec<(Demand, Demand)> = Vec::new();
    for c in 0..states as u32 {
        for l in req.cycle_open(c, c) {
            for s in req.cycle_closing(b, c) {
                pairs.push((s.clone(), l.clone()));
            }
        }
    }
    let weight = |d: &[u64]| d.iter().map(|g| g.count_ones()).sum::<u32>();
    pairs.sort_by(|x, y| {
        (weight(&x.0) + weight(&x.1), &x.0, &x.1).cmp(&(weight(&y.0) + weight(&y.1), &y.0, &y.1))
    });
    pairs.dedup();
    pairs
}

/// The bound (millionths) over the pairs of demands: the least, over the
/// pairs, the splits of `s` (groups met before the cycle or in it) and
/// the shares, of the sum of the robots' parts. A pair at least as hard as
/// one bounded already (each group inside one of its groups) bounds no
/// lower, and is skipped. `None` when a split has more than `max_items`
/// atoms to meet (nothing is bounded then).
pub(crate) fn least<P: Places>(
    pl: &P,
    pairs: &[(Demand, Demand)],
    alpha: u64,
    max_items: usize,
) -> Option<u64> {
    let mut best = FAR;
    let mut done: Vec<(&[u64], &[u64])> = Vec::new();
    for (s, l) in pairs {
        if done.iter().any(|(s0, l0)| easier(s0, s) && easier(l0, l)) {
            continue;
        }
        let v = split_bound(pl, s, l, alpha, max_items)?;
        done.push((s, l));
        best = best.min(v);
        if best == 0 {
            return Some(0);
        }
    }
    Some(best)
}

/// The least over the splits of `s` (groups met in `u` or in `v`) of the
/// least share; `None` past `max_items` atoms.
fn split_bound<P: Places>(
    pl: &P,
    s: &[u64],
    l: &[u64],
    alpha: u64,
    max_items: usize,
) -> Option<u64> {
    let groups = s.len();
    let atoms_of = |g: u64| (0..64).filter(move |&p| g >> p & 1 == 1);
    let count: usize = s.iter().chain(l).map(|g| g.count_ones() as usize).sum();
    if count > max_items {
        return None;
    }
    let mut best = FAR;
    for in_v in 0u32..1 << groups {
        let mut items = Vec::new();
        for (k, &g) in s.iter().enumerate() {
            let then = in_v >> k & 1 == 1;
            for p in atoms_of(g) {
                items.push(Item {
                    atom: p,
                    then,
                    group: k,
                });
            }
        }
        for (k, &g) in l.iter().enumerate() {
            for p in atoms_of(g) {
                items.push(Item {
                    atom: p,
                    then: true,
                    group: groups + k,
                });
            }
        }
        best = best.min(least_share(pl, &items, alpha));
        if best == 0 {
            break;
        }
    }
    Some(best)
}
