//! A bound at the start that keeps the order of a lasso's two stages: what
//! the automaton demands before its cycle, then what its cycle demands
//! again and again.
//!
//! The relaxation of [`crate::bounds::heuristic`] lets each robot walk
//! through its share of the demanded atoms in any order. For
//! `F (a & b & G F (c & d & F (e & d)))` with three robots, it may send the
//! robot that takes `a` to `c` first: on the exact families it stays well
//! below optima that the team runs reach (45 against 75 on one 16 × 16
//! grid). This bound splits the demands by when a team run `u v^ω` meets
//! them.
//!
//! For a run of the task, its automaton run passes some state `c` again
//! and again after `u`; up to the first time, it meets the groups of a
//! demand `s` of the paths from the start to `c` (`Requirements::
//! cycle_closing`), and after, on `v`'s letters alone, the groups of a
//! cycle demand `l` (`Requirements::cycle_open`). Each group of `s` is met
//! at an instant of `u` or of `v`; those of `l` in `v`. For a split of `s`
//! into `S1` (met in `u`) and the rest (met in `v`), pick for each atom of
//! a group met in `u` the robot on it at the group's instant, and for each
//! atom of a group met in `v` a robot on it at some instant of `v`
//! (distinct robots within a group: their regions are disjoint). Then
//! robot `i` walks, within `u`, through its atoms of `S1` (in some order)
//! and on to where it stands when `v` starts; its round of `v` is a closed
//! walk from there through its atoms of `v`. Its part of the objective,
//! `cost_i(u) + a cost_i(v)` (`a` the suffix weight), is at least the walk
//! through `S1`, plus `min(1, a)` times the way from there to its first
//! atom of `v`, plus `a` times the least closed walk through its atoms of
//! `v` (`Metric::part`). The bound is the least, over the
//! demands, splits and picks, of the sum over robots.
//!
//! Distances are those of each robot's class through the regions some
//! edge of the automaton lets a robot occupy, between an atom's nearest
//! regions (a lower bound on any walk through them). The picks are
//! enumerated, so the bound is computed only for small teams and few
//! atoms, within a budget of picks; it gives nothing otherwise.

use crate::bounds::heuristic::allowed_regions;
use crate::model::atoms::{Atom, Who};
use crate::model::distances::{Distances, UNREACHABLE};
use crate::model::requirements::{easier, Requirements};
use crate::model::task::TaskModel;
use crate::model::team::TeamSpec;
use ltlteam_env::Mission;

/// Teams of at most this many robots.
const MAX_ROBOTS: usize = 8;
/// At most this many atoms a robot's walk passes (Held–Karp over them).
const MAX_ITEMS: usize = 10;
/// Picks evaluated in all before the bound gives up.
const BUDGET: u64 = 400_000;

/// A distance that cannot be walked.
const FAR: u64 = u64::MAX / 8;

/// What one robot must walk through: atoms met in `u` (`first`), then atoms
/// met in `v` (`then`).
struct Share {
    first: Vec<usize>,
    then: Vec<usize>,
}

/// The distances the bound reads, per robot: from its start to each atom,
/// and between atoms (nearest regions).
struct Metric {
    from_start: Vec<Vec<u64>>,
    apart: Vec<Vec<Vec<u64>>>,
    /// Each robot's index into `apart` (its class).
    class_of: Vec<usize>,
    /// Whether the atom holds in one region only (then `apart` from it is
    /// the distance between regions, not only a lower bound on it).
    single: Vec<bool>,
}

impl Metric {
    fn new(mission: &Mission, model: &TaskModel, spec: &TeamSpec<'_>) -> Metric {
        let allowed = allowed_regions(&model.automaton, spec);
        let atoms = model.atom_regions.len();
        let mut apart = Vec::new();
        let mut fields_by_class = Vec::new();
        for class in &mission.classes {
            let d = Distances::with_adjacency(&class.adjacency, allowed.clone());
            let fields: Vec<Box<[u32]>> = model.atom_regions.iter().map(|r| d.field(r)).collect();
            let rows = (0..atoms)
                .map(|p| {
                    (0..atoms)
                        .map(|q| {
                            model.atom_regions[p]
                                .iter()
                                .map(|&r| widen(fields[q][r]))
                                .min()
                                .unwrap_or(FAR)
                        })
                        .collect()
                })
                .collect();
            apart.push(rows);
            fields_by_class.push(fields);
        }
        let class_of: Vec<usize> = mission.robots.iter().map(|r| r.class.index()).collect();
        let from_start = mission
            .robots
            .iter()
            .map(|r| {
                let f = &fields_by_class[r.class.index()];
                (0..atoms).map(|p| widen(f[p][r.start.index()])).collect()
            })
            .collect();
        let single = model.atom_regions.iter().map(|r| r.len() == 1).collect();
        Metric {
            from_start,
            apart,
            class_of,
            single,
        }
    }

    /// A lower bound (millionths) on robot `i`'s part of the objective of
    /// a lasso under the suffix weight `alpha` (thousandths), given its
    /// share.
    ///
    /// Say it walks `w` through `share.first` to the last of them, `l` (or
    /// stays at its start), then `x` on to `z`, where it stands when the
    /// cycle starts; its round of the cycle is a closed walk `T` from `z`
    /// through `share.then`. Its part is at least `w + x + alpha T`, and
    /// `x + T` is at least the open walk `P` from `l` through
    /// `share.then`, and at least `tour + g`: `tour` the least closed walk
    /// through `share.then`, and `g` what reaching it from `l` adds. With
    /// `p`, `q` the atoms `T` passes before and after `z`, the triangle
    /// inequality gives `2x + d(p, z) + d(z, q) >= d(l, p) + d(l, q)`, so
    /// `g >= (d(l, p) + d(l, q) - d(p, q)) / 2`, least over the pairs,
    /// where `d(p, q)` is exact (atoms of one region each); `g = d(l, p)`
    /// for a single atom `p`. So the part is at least
    /// `w + min(1, alpha) max(P, tour + g) + max(0, alpha - 1) tour`.
    fn part(&self, i: usize, share: &Share, alpha: u64) -> u64 {
        let apart = &self.apart[self.class_of[i]];
        // Ends of the first stage: (atom, cost), or the start itself.
        let ends: Vec<(Option<usize>, u64)> = if share.first.is_empty() {
            vec![(None, 0)]
        } else {
            let starts: Vec<u64> = share.first.iter().map(|&p| self.from_start[i][p]).collect();
            held_karp(&share.first, &starts, apart)
                .into_iter()
                .zip(&share.first)
                .map(|(c, &p)| (Some(p), c))
                .collect()
        };
        let tour = self.closed(i, &share.then);
        if tour >= FAR {
            return FAR;
        }
        let then = &share.then;
        let exact = then.iter().all(|&q| self.single[q]);
        let best = ends
            .iter()
            .map(|&(e, w)| {
                if w >= FAR {
                    return FAR;
                }
                if then.is_empty() {
                    return 1000 * w;
                }
                let from = |q: usize| match e {
                    Some(p) => apart[p][q],
                    None => self.from_start[i][q],
                };
                let starts: Vec<u64> = then.iter().map(|&q| from(q)).collect();
                let open = held_karp(then, &starts, apart)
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
                            g = g.min(sum.saturating_sub(apart[p][q]) / 2);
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

    /// The least closed walk of robot `i` through `atoms` (0 for one atom
    /// or none: it may rest there).
    fn closed(&self, i: usize, atoms: &[usize]) -> u64 {
        if atoms.len() < 2 {
            return 0;
        }
        let apart = &self.apart[self.class_of[i]];
        let (first, rest) = atoms.split_first().expect("two atoms");
        let starts: Vec<u64> = rest.iter().map(|&q| apart[*first][q]).collect();
        held_karp(rest, &starts, apart)
            .into_iter()
            .zip(rest)
            .map(|(c, &q)| c.saturating_add(apart[q][*first]))
            .min()
            .unwrap_or(FAR)
    }
}

fn widen(d: u32) -> u64 {
    if d == UNREACHABLE {
        FAR
    } else {
        d as u64
    }
}

/// Held–Karp: for each atom of `atoms`, the least walk through all of them
/// ending there, starting at atom `k` for `starts[k]`.
fn held_karp(atoms: &[usize], starts: &[u64], apart: &[Vec<u64>]) -> Vec<u64> {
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
                    let v = here.saturating_add(apart[atoms[j]][atoms[m]]);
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

/// One atom to be met: by whom, and in which stage.
#[derive(Clone, Copy)]
struct Item {
    atom: usize,
    then: bool,
    /// The group it belongs to, within its stage (distinct robots within a
    /// group).
    group: usize,
}

/// Search over the picks of one split.
struct Picks<'a> {
    items: Vec<Item>,
    eligible: Vec<Vec<usize>>,
    metric: &'a Metric,
    /// The suffix weight, thousandths.
    alpha: u64,
    pick: Vec<usize>,
    best: u64,
    budget: &'a mut u64,
}

impl Picks<'_> {
    /// The objective (millionths) of the current complete pick.
    fn cost(&self) -> u64 {
        let n = self.metric.class_of.len();
        let mut total = 0u64;
        for i in 0..n {
            let mut share = Share {
                first: Vec::new(),
                then: Vec::new(),
            };
            for (it, &who) in self.items.iter().zip(&self.pick) {
                if who == i {
                    let stage = if it.then {
                        &mut share.then
                    } else {
                        &mut share.first
                    };
                    if !stage.contains(&it.atom) {
                        stage.push(it.atom);
                    }
                }
            }
            if share.first.is_empty() && share.then.is_empty() {
                continue;
            }
            if share.first.len() + share.then.len() > MAX_ITEMS {
                return 0;
            }
            let part = self.metric.part(i, &share, self.alpha);
            if part >= FAR {
                return FAR;
            }
            total = total.saturating_add(part);
        }
        total
    }

    /// Picks a robot for item `k` onwards; false once the budget is spent.
    fn search(&mut self, k: usize) -> bool {
        if k == self.items.len() {
            if *self.budget == 0 {
                return false;
            }
            *self.budget -= 1;
            let c = self.cost();
            self.best = self.best.min(c);
            return true;
        }
        let item = self.items[k];
        for e in 0..self.eligible[k].len() {
            let i = self.eligible[k][e];
            let clash = (0..k).any(|j| {
                let o = self.items[j];
                self.pick[j] == i && o.then == item.then && o.group == item.group
            });
            if clash {
                continue;
            }
            self.pick[k] = i;
            if !self.search(k + 1) {
                return false;
            }
        }
        true
    }
}

/// The robots that can make atom `atom` true (a count asks for at least one
/// of them; a compound atom for none that this bound reads).
fn eligible(mission: &Mission, atom: &Atom) -> Vec<usize> {
    (0..mission.robots.len())
        .filter(|&i| match atom.who {
            Who::Anyone => true,
            Who::Robot(r) => r == i,
            Who::Class(c) => mission.robots[i].class == c,
        })
        .collect()
}

/// The bound (millionths) on the objective of every team run from the
/// start, under the suffix weight `alpha` (thousandths); `None` when the
/// team or the demands are too large for it, or the budget runs out.
pub(crate) fn staged_bound(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    alpha: u64,
) -> Option<u128> {
    let n = mission.robots.len();
    if n > MAX_ROBOTS || n == 0 || model.atoms.iter().any(Atom::is_compound) {
        return None;
    }
    let ba = &model.automaton;
    let disjoint = |atoms: u64| {
        let mut seen = std::collections::HashSet::new();
        (0..64)
            .filter(|&p| atoms >> p & 1 == 1)
            .flat_map(|p| &model.atom_regions[p])
            .all(|&r| seen.insert(r))
    };
    let req = Requirements::new(ba, &disjoint);
    if !req.exact {
        return None;
    }
    let metric = Metric::new(mission, model, spec);
    let eligible_of: Vec<Vec<usize>> = model.atoms.iter().map(|a| eligible(mission, a)).collect();
    let letter = spec.letter_of(&spec.start(mission));
    let mut budget = BUDGET;
    let mut best: Option<u64> = None;
    // The pairs of demands, fewest atoms first; a pair at least as hard as
    // one bounded already (each group inside one of its groups) bounds no
    // lower, and is skipped.
    let mut pairs: Vec<(&[u64], &[u64])> = Vec::new();
    for b in ba.targets(ba.initial, letter) {
        for c in 0..ba.states.len() as u32 {
            for l in req.cycle_open(c, c) {
                for s in req.cycle_closing(b, c) {
                    pairs.push((s, l));
                }
            }
        }
    }
    let weight = |d: &[u64]| d.iter().map(|g| g.count_ones()).sum::<u32>();
    pairs.sort_by_key(|&(s, l)| (weight(s) + weight(l), s.to_vec(), l.to_vec()));
    pairs.dedup();
    let mut done: Vec<(&[u64], &[u64])> = Vec::new();
    for (s, l) in pairs {
        if done.iter().any(|(s0, l0)| easier(s0, s) && easier(l0, l)) {
            continue;
        }
        let v = split_bound(s, l, &eligible_of, &metric, alpha, &mut budget)?;
        done.push((s, l));
        best = Some(best.map_or(v, |x| x.min(v)));
        if best == Some(0) {
            return Some(0);
        }
    }
    // No split can be walked: no bound from here (the task's
    // feasibility is the searches' to tell).
    best.filter(|&b| b < FAR).map(|b| b as u128)
}

/// The least over the splits of `s` (groups met in `u` or in `v`) of the
/// least pick; `None` when the budget runs out.
fn split_bound(
    s: &[u64],
    l: &[u64],
    eligible_of: &[Vec<usize>],
    metric: &Metric,
    alpha: u64,
    budget: &mut u64,
) -> Option<u64> {
    let groups = s.len();
    if groups > 12 {
        return None;
    }
    let atoms_of = |g: u64| (0..64).filter(move |&p| g >> p & 1 == 1);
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
        let eligible: Vec<Vec<usize>> = items
            .iter()
            .map(|it| eligible_of[it.atom].clone())
            .collect();
        if eligible.iter().any(Vec::is_empty) {
            // No robot can make the atom true: no run meets it this way.
            continue;
        }
        let mut picks = Picks {
            pick: vec![0; items.len()],
            items,
            eligible,
            metric,
            alpha,
            best: FAR,
            budget,
        };
        if !picks.search(0) {
            return None;
        }
        best = best.min(picks.best);
        if best == 0 {
            break;
        }
    }
    Some(best)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;

    #[test]
    fn what_comes_before_the_cycle_is_walked_before_it() {
        // One robot at `d` on the path a–e: it must reach `a` first, then
        // visit `e` forever (7 moves); in any order, 5 (d, e, then a).
        let m = crate::testing::path(&["a", "b", "c", "d", "e"], &[], &["d"], "F (a & G F e)");
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        assert_eq!(staged_bound(&m, &model, &spec, 1000), Some(7_000_000));
        let relaxed = crate::exact::engines::start_bound(&m, &model, &spec).expect("a bound");
        assert_eq!(relaxed, 7_000_000, "the start bound takes it");
        // Weighted 2, the same walk (the cycle does not move).
        assert_eq!(staged_bound(&m, &model, &spec, 2000), Some(7_000_000));
    }

    #[test]
    fn a_demand_met_in_the_cycle_costs_its_round() {
        // Two robots at `a` and `e`: `b & d` once, then `c` forever. R1 may
        // walk a -> b -> c (2) while R2 walks e -> d (1): 3; or keep `b &
        // d` in the cycle, each robot swinging: dearer.
        let m = crate::testing::path(
            &["a", "b", "c", "d", "e"],
            &[],
            &["a", "e"],
            "F (b & d & G F c)",
        );
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        assert_eq!(staged_bound(&m, &model, &spec, 1000), Some(3_000_000));
    }

    #[test]
    fn a_robot_that_shuttles_in_the_cycle_pays_its_way_there_and_its_round() {
        // One robot at `a` on the path a–e: `b` once, then `c` and `e` in
        // turn forever. It walks a -> b -> c (2), then c -> e -> c each
        // round (4): 6. Walking b -> c -> e only once, or only its round,
        // is 4; the way from `b` into the round adds
        // (d(b, c) + d(b, e) - d(c, e)) / 2 = 1 to the round's 4.
        let m = crate::testing::path(
            &["a", "b", "c", "d", "e"],
            &[],
            &["a"],
            "F (b & G F (c & F e))",
        );
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        assert_eq!(staged_bound(&m, &model, &spec, 1000), Some(6_000_000));
        // Weighted 2: 2 + 2 × 4; weighted 1/2: 1 + (1 + 4) / 2.
        assert_eq!(staged_bound(&m, &model, &spec, 2000), Some(10_000_000));
        assert_eq!(staged_bound(&m, &model, &spec, 500), Some(3_500_000));
    }
}
