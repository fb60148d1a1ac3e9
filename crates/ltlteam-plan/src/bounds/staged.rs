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
//! `v` ([`crate::bounds::heuristic::stages::part`]). The bound is the
//! least, over the demands, splits and picks, of the sum over robots.
//!
//! Distances are those of each robot's class through the regions some
//! edge of the automaton lets a robot occupy, between an atom's nearest
//! regions (a lower bound on any walk through them). The least pick is
//! found by a dynamic program over the robots and the subsets of atoms
//! they take, so the bound is computed only for small teams and few atoms;
//! it gives nothing otherwise. The search's bounds take it at every
//! configuration too ([`crate::bounds::heuristic`], through [`Places`]).

use crate::bounds::heuristic::allowed_regions;
use crate::bounds::heuristic::stages::{least, pairs, Places, FAR};
use crate::model::atoms::{Atom, Who};
use crate::model::distances::{Distances, UNREACHABLE};
use crate::model::requirements::Requirements;
use crate::model::task::TaskModel;
use crate::model::team::TeamSpec;
use ltlteam_env::Mission;

/// Teams of at most this many robots.
const MAX_ROBOTS: usize = 8;
/// At most this many atoms to be met in a split, at the start (the split
/// is a dynamic program over the subsets of them, per robot).
const MAX_ITEMS: usize = 10;

/// The distances the bound reads at the start, per robot: from its start
/// to each atom, and between atoms (nearest regions).
struct Metric {
    from_start: Vec<Vec<u64>>,
    apart: Vec<Vec<Vec<u64>>>,
    /// Each robot's index into `apart` (its class).
    class_of: Vec<usize>,
    /// Whether the atom holds in one region only.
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
            .enumerate()
            .map(|(i, r)| {
                let f = &fields_by_class[r.class.index()];
                (0..atoms)
                    .map(|p| {
                        if eligible(mission, &model.atoms[p], i) {
                            widen(f[p][r.start.index()])
                        } else {
                            FAR
                        }
                    })
                    .collect()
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
}

impl Places for Metric {
    fn robots(&self) -> usize {
        self.class_of.len()
    }
    fn from(&self, i: usize, p: usize) -> u64 {
        self.from_start[i][p]
    }
    fn apart(&self, i: usize, p: usize, q: usize) -> u64 {
        self.apart[self.class_of[i]][p][q]
    }
    fn single(&self, _: usize, p: usize) -> bool {
        self.single[p]
    }
}

fn widen(d: u32) -> u64 {
    if d == UNREACHABLE {
        FAR
    } else {
        d as u64
    }
}

/// Whether robot `i` can make `atom` true (a count asks for at least one
/// robot; a compound atom for none that this bound reads).
fn eligible(mission: &Mission, atom: &Atom, i: usize) -> bool {
    match atom.who {
        Who::Anyone => true,
        Who::Robot(r) => r == i,
        Who::Class(c) => mission.robots[i].class == c,
    }
}

/// The bound (millionths) on the objective of every team run from the
/// start, under the suffix weight `alpha` (thousandths); `None` when the
/// team or the demands are too large for it.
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
    let letter = spec.letter_of(&spec.start(mission));
    let mut best: Option<u64> = None;
    for b in ba.targets(ba.initial, letter) {
        let pairs = pairs(&req, ba.states.len(), b);
        let v = least(&metric, &pairs, alpha, MAX_ITEMS)?;
        best = Some(best.map_or(v, |x| x.min(v)));
    }
    // No split can be walked: no bound from here (the task's
    // feasibility is the searches' to tell).
    best.filter(|&b| b < FAR).map(|b| b as u128)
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
