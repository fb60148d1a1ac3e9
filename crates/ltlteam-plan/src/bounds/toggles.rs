//! A bound on the cycle from the atoms it must switch: an atom that no
//! accepting cycle of the automaton keeps true throughout, nor false
//! throughout, is made true and made false again in every round of every
//! team run's cycle.
//!
//! For presence atoms (some robot in one of the atom's regions) over
//! pairwise disjoint regions, a move makes at most one of them true (the
//! region it enters) and at most one false (the region it leaves), so a
//! cycle that must switch `k` of them makes at least `k` moves, and `2k`
//! when no region of one is next to a region of another; each costs at
//! least the cheapest move of any class. With `G F b & G !(a & b) & G F
//! a` and robots standing on `a` and `b`, the bound at the start (robots
//! independent, resting on a cycle's atoms for free) is 0, and this one 2
//! moves (4 when `a` and `b` are not next to each other); the start bound
//! takes the larger of the two (not their sum: a robot walking between
//! the atoms pays both at once).

use crate::model::atoms::{Atom, Who};
use ltlteam_automata::Buchi;
use ltlteam_env::Mission;

/// Whether the automaton has an accepting cycle, reachable from its
/// initial state, all of whose edges allow atom `p` to be `value`.
fn cycle_keeping(ba: &Buchi, p: usize, value: bool) -> bool {
    let bit = 1u64 << p;
    let fits = |pos: u64, neg: u64| {
        if value {
            neg & bit == 0
        } else {
            pos & bit == 0
        }
    };
    let n = ba.states.len();
    // States reachable from the initial state (any edges), then for each
    // accepting one whether it lies on a cycle of fitting edges.
    let reach = |from: usize, only_fitting: bool| {
        let mut seen = vec![false; n];
        let mut stack = vec![from];
        while let Some(s) = stack.pop() {
            for e in &ba.states[s].edges {
                let t = e.target.index();
                if (!only_fitting || fits(e.label.pos, e.label.neg)) && !seen[t] {
                    seen[t] = true;
                    stack.push(t);
                }
            }
        }
        seen
    };
    let mut reached = reach(ba.initial.index(), false);
    reached[ba.initial.index()] = true;
    (0..n).any(|a| reached[a] && ba.states[a].accepting && reach(a, true)[a])
}

/// The atoms every accepting cycle switches, among the presence atoms of
/// anyone over pairwise disjoint regions (the first of two that overlap
/// kept).
pub(crate) fn switched(ba: &Buchi, atoms: &[Atom]) -> Vec<usize> {
    let mut taken: Vec<usize> = Vec::new();
    let mut out = Vec::new();
    for (p, atom) in atoms.iter().enumerate() {
        let plain = atom.who == Who::Anyone && atom.at_least == 1 && !atom.is_compound();
        if !plain || atom.regions.iter().any(|r| taken.contains(r)) {
            continue;
        }
        if !cycle_keeping(ba, p, true) && !cycle_keeping(ba, p, false) {
            taken.extend(&atom.regions);
            out.push(p);
        }
    }
    out
}

/// The least number of moves in a round of any team run's cycle that
/// switches the atoms `switched`: each must rise (a move into one of its
/// regions) and fall (a move out of one) in every round, and one move
/// serves two of these only when it goes from a region of one switched
/// atom straight into a region of another. Atoms with no region next to
/// another's take two moves each; the others' two events share moves at
/// best in pairs, one move each.
fn switch_moves(mission: &Mission, atoms: &[Atom], switched: &[usize]) -> u64 {
    let regions = mission.environment.regions.len();
    let mut owner = vec![usize::MAX; regions];
    for &p in switched {
        for &r in &atoms[p].regions {
            owner[r] = p;
        }
    }
    let beside_another = |p: usize| {
        atoms[p].regions.iter().any(|&r| {
            mission.classes.iter().any(|c| {
                c.adjacency[r]
                    .iter()
                    .any(|&(t, _)| owner[t.index()] != usize::MAX && owner[t.index()] != p)
            })
        })
    };
    switched
        .iter()
        .map(|&p| if beside_another(p) { 1 } else { 2 })
        .sum()
}

/// The atoms every accepting cycle makes true at some point, over pairwise
/// disjoint regions: the switched ones ([`switched`]), then the others
/// (presence atoms of anyone, a robot or a class; the first of two that
/// overlap kept).
fn visited(ba: &Buchi, atoms: &[Atom]) -> Vec<usize> {
    let mut out = switched(ba, atoms);
    let mut taken: Vec<usize> = out.iter().flat_map(|&p| atoms[p].regions.clone()).collect();
    for (p, atom) in atoms.iter().enumerate() {
        if out.contains(&p)
            || atom.at_least != 1
            || atom.is_compound()
            || atom.regions.iter().any(|r| taken.contains(r))
        {
            continue;
        }
        if !cycle_keeping(ba, p, false) {
            taken.extend(&atom.regions);
            out.push(p);
        }
    }
    out
}

/// The least cost (thousandths) of a round of any team run's cycle: the
/// moves the switched atoms take ([`switch_moves`]) times the cheapest
/// move of any class; 0 when none must switch.
pub(crate) fn cycle_bound(mission: &Mission, ba: &Buchi, atoms: &[Atom]) -> u64 {
    let switched = switched(ba, atoms);
    let k = switch_moves(mission, atoms, &switched);
    if k == 0 {
        return 0;
    }
    let cheapest = mission
        .classes
        .iter()
        .flat_map(|c| c.adjacency.iter().flatten().map(|&(_, cost)| cost))
        .min()
        .unwrap_or(0);
    k * cheapest
}

/// A bound (millionths) on the objective of every team run from the
/// start, when its cycle must switch atoms: the cycle's moves
/// ([`cycle_bound`]) together with the walks that bring robots to the
/// switched atoms.
///
/// In every round some robot stands on each switched atom, and on each
/// atom every cycle visits ([`visited`]). When distinct robots `i` stand
/// on them, robot `i` enters the cycle at `c_i`: its
/// prefix costs at least `x_i = d(s_i, c_i)` and its share of the cycle
/// `2 y_i` with `y_i = d(c_i, a_i)`, and `x_i + y_i >= d(s_i, a_i)`. With
/// `A` the cheapest assignment of distinct robots to the atoms (each of a
/// robot that counts for it), `X + Y >=
/// A`, and the objective `1000 X + alpha max(T, 2 Y)` is least at `Y =
/// T / 2`: at least `1000 A + (alpha - 500) T` for `alpha >= 500` (a
/// longer walk inside the cycle costs more than it saves). When one
/// robot stands on two of them, its round alone passes both: at least
/// twice their distance. The bound is the smaller of the two cases, and
/// never below `alpha T`; taken over the switched atoms alone and with the
/// visited ones (more atoms weigh the first case and may lighten the
/// second), the larger.
pub(crate) fn lasso_bound(mission: &Mission, ba: &Buchi, atoms: &[Atom], alpha: u64) -> u128 {
    let t = cycle_bound(mission, ba, atoms) as u128;
    let base = alpha as u128 * t;
    let switched = switched(ba, atoms);
    if switched.is_empty() || alpha < 500 {
        return base;
    }
    let visited = visited(ba, atoms);
    let with_visited = if visited.len() > switched.len() {
        walks_bound(mission, atoms, &visited, alpha, t)
    } else {
        base
    };
    walks_bound(mission, atoms, &switched, alpha, t).max(with_visited)
}

/// [`lasso_bound`] over the atoms `switched` (pairwise disjoint, each
/// visited by every cycle), with `t` the round's switching moves.
fn walks_bound(mission: &Mission, atoms: &[Atom], switched: &[usize], alpha: u64, t: u128) -> u128 {
    use crate::model::assignment::{assignment, INF};
    use crate::model::distances::{Distances, UNREACHABLE};
    let alpha = alpha as u128;
    let base = alpha * t;
    let regions = mission.environment.regions.len();
    // Per class, the distance to each switched atom's regions.
    let fields: Vec<Vec<Box<[u32]>>> = mission
        .classes
        .iter()
        .map(|c| {
            let d = Distances::with_adjacency(&c.adjacency, vec![true; regions]);
            switched
                .iter()
                .map(|&p| d.field(&atoms[p].regions))
                .collect()
        })
        .collect();
    let finite = |d: u32| (d != UNREACHABLE).then_some(d as u128);
    // Distinct robots on the atoms.
    let cost: Vec<Vec<u64>> = (0..switched.len())
        .map(|k| {
            let atom = &atoms[switched[k]];
            mission
                .robots
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    if !atom.counts(mission, i) {
                        return INF;
                    }
                    finite(fields[r.class.index()][k][r.start.index()]).map_or(INF, |d| d as u64)
                })
                .collect()
        })
        .collect();
    let distinct = (switched.len() <= mission.robots.len())
        .then(|| assignment(&cost))
        .flatten()
        .map(|chosen| {
            let a: u128 = chosen
                .iter()
                .enumerate()
                .map(|(k, &i)| cost[k][i] as u128)
                .sum();
            (1000 * a + (alpha - 500) * t).max(base)
        });
    // One robot on two of them.
    let mut apart: Option<u128> = None;
    for k in 0..switched.len() {
        for (l, &q) in switched.iter().enumerate() {
            if l == k {
                continue;
            }
            for f in &fields {
                for &r in &atoms[q].regions {
                    if let Some(d) = finite(f[k][r]) {
                        apart = Some(apart.map_or(d, |a| a.min(d)));
                    }
                }
            }
        }
    }
    let shared = apart.map(|d| alpha * t.max(2 * d));
    match (distinct, shared) {
        (Some(a), Some(b)) => a.min(b),
        (Some(a), None) => a,
        (None, Some(b)) => b,
        (None, None) => base,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;

    #[test]
    fn exclusive_visits_switch_their_atoms_and_resting_ones_do_not() {
        // `c` and `e` cannot both hold, and both must hold again and
        // again: each switches. `a` may hold forever.
        let m = crate::testing::five("G F c & G F e & G !(c & e) & G F a");
        let model = task_model(&m, None).expect("a model");
        let names: Vec<&str> = switched(&model.automaton, &model.atoms)
            .into_iter()
            .map(|p| model.automaton.atoms[p].as_str())
            .collect();
        assert_eq!(names, ["c", "e"]);
        // `c` and `e` are not next to each other: four moves a round.
        assert_eq!(cycle_bound(&m, &model.automaton, &model.atoms), 4000);
        // Next to each other, a move from one into the other serves both.
        let m = crate::testing::five("G F c & G F d & G !(c & d)");
        let model = task_model(&m, None).expect("a model");
        assert_eq!(cycle_bound(&m, &model.automaton, &model.atoms), 2000);
        // Robots at `a`, `b`, `c`: R3 on `c` swinging to `e` and back
        // costs 4 a round (one robot on both: twice their distance); R2
        // walking to `e` (3) beside R3 costs 3 + (4 - 2) at least.
        let m = crate::testing::five("G F c & G F e & G !(c & e)");
        let model = task_model(&m, None).expect("a model");
        assert_eq!(
            lasso_bound(&m, &model.automaton, &model.atoms, 1000),
            4_000_000
        );
        // Weighted below a half, the cycle's moves alone.
        assert_eq!(
            lasso_bound(&m, &model.automaton, &model.atoms, 400),
            400 * 4000
        );
        // Visits alone switch nothing: robots may rest on every one.
        let m = crate::testing::five("G F c & G F e");
        let model = task_model(&m, None).expect("a model");
        assert!(switched(&model.automaton, &model.atoms).is_empty());
    }
}
