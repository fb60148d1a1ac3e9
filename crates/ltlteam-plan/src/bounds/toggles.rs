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
//!
//! A next step the task asks for weighs the case where one robot walks
//! between the atoms: with `G (a -> X (b | c))` and no move from `a` into
//! `b` or `c`, the robot leaving `a` is not the one on `b` or `c` at the
//! next step, so another robot comes too ([`next_step_regions`]).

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

/// The regions of `p` and of the atoms `Q` one of which holds at the step
/// after every step where `p` holds, in every run of the automaton that
/// can still be accepted, when no move goes from a region of `p` into one
/// of `Q`'s (nor does a region lie in both): then the robot on `p` at one
/// step is not on `Q` at the next, and another robot is. None when some
/// such step lets every atom apart from `p` be false, or `p` is never
/// read true. Every atom here, when true, has a robot on one of its
/// regions.
fn next_step_regions(
    mission: &Mission,
    ba: &Buchi,
    atoms: &[Atom],
    p: usize,
) -> Option<Vec<usize>> {
    let regions = mission.environment.regions.len();
    let mut near = vec![false; regions];
    for &r in &atoms[p].regions {
        near[r] = true;
        for c in &mission.classes {
            for &(t, _) in &c.adjacency[r] {
                near[t.index()] = true;
            }
        }
    }
    let apart: u64 = atoms
        .iter()
        .enumerate()
        .filter(|(_, a)| a.regions.iter().all(|&r| !near[r]))
        .fold(0, |m, (q, _)| m | (1u64 << q));
    let live = ba.live_states();
    let n = ba.states.len();
    let mut reached = vec![false; n];
    let mut stack = vec![ba.initial.index()];
    reached[ba.initial.index()] = true;
    while let Some(s) = stack.pop() {
        for e in &ba.states[s].edges {
            let t = e.target.index();
            if !reached[t] {
                reached[t] = true;
                stack.push(t);
            }
        }
    }
    let bit = 1u64 << p;
    let mut wanted = 0u64;
    for s in (0..n).filter(|&s| reached[s] && live[s]) {
        for first in &ba.states[s].edges {
            let mid = first.target.index();
            if first.label.neg & bit != 0 || !live[mid] {
                continue;
            }
            for second in &ba.states[mid].edges {
                if !live[second.target.index()] {
                    continue;
                }
                let pos = second.label.pos & apart;
                if pos == 0 {
                    return None;
                }
                wanted |= pos;
            }
        }
    }
    if wanted == 0 {
        return None;
    }
    let mut out = atoms[p].regions.clone();
    for (q, atom) in atoms.iter().enumerate() {
        if wanted & (1u64 << q) != 0 {
            out.extend(&atom.regions);
        }
    }
    out.sort_unstable();
    out.dedup();
    Some(out)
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
    let nexts: Vec<Vec<usize>> = visited
        .iter()
        .filter_map(|&p| next_step_regions(mission, ba, atoms, p))
        .collect();
    let with_visited = if visited.len() > switched.len() {
        walks_bound(mission, atoms, &visited, alpha, t, &nexts)
    } else {
        base
    };
    walks_bound(mission, atoms, &switched, alpha, t, &nexts).max(with_visited)
}

/// [`lasso_bound`] over the atoms `switched` (pairwise disjoint, each
/// visited by every cycle), with `t` the round's switching moves and
/// `nexts` the regions of [`next_step_regions`] of atoms every cycle
/// visits.
///
/// When one robot `T` stands on two of the atoms, at distance `D` from
/// each other, its round passes both, and the place `c` where it enters
/// the cycle: `L >= max(2 D, 2 u + D)` with `u` the distance from `c` to
/// the nearer of the two. Its prefix `x` and `u` together reach the
/// nearer atom from its start (`x + u >= delta`), so for `alpha >= 500`
/// its part `1000 x + alpha L` is at least `2 alpha D + 1000 max(0, delta
/// - D / 2)` (least at `u = D / 2`). And for each entry of `nexts`, some
/// robot other than `T` stands on those regions in every round: the
/// robot `W` on the atom, or, when `W` is `T`, the robot on the next
/// step's atoms. That robot pays at least its distance to them
/// (`min(1, 2 alpha)` times it, with the walk out and back in the cycle).
fn walks_bound(
    mission: &Mission,
    atoms: &[Atom],
    switched: &[usize],
    alpha: u64,
    t: u128,
    nexts: &[Vec<usize>],
) -> u128 {
    use crate::model::assignment::{assignment, INF};
    use crate::model::distances::{Distances, UNREACHABLE};
    let alpha = alpha as u128;
    let base = alpha * t;
    let regions = mission.environment.regions.len();
    let distances: Vec<Distances> = mission
        .classes
        .iter()
        .map(|c| Distances::with_adjacency(&c.adjacency, vec![true; regions]))
        .collect();
    // Per class, the distance to each switched atom's regions.
    let fields: Vec<Vec<Box<[u32]>>> = distances
        .iter()
        .map(|d| {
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
    // One robot on two of them: per class, the least distance between
    // each pair.
    let pairs: Vec<(usize, usize)> = (0..switched.len())
        .flat_map(|k| (k + 1..switched.len()).map(move |l| (k, l)))
        .collect();
    let apart: Vec<Vec<Option<u128>>> = fields
        .iter()
        .map(|f| {
            pairs
                .iter()
                .map(|&(k, l)| {
                    atoms[switched[l]]
                        .regions
                        .iter()
                        .filter_map(|&r| finite(f[k][r]))
                        .min()
                })
                .collect()
        })
        .collect();
    // Per entry of `nexts`, each robot's distance to its regions, and the
    // two robots nearest them (the least for a robot is the nearest other
    // one's).
    let others: Vec<[(u128, usize); 2]> = nexts
        .iter()
        .map(|regions| {
            let fields: Vec<Box<[u32]>> = distances.iter().map(|d| d.field(regions)).collect();
            let mut best = [(u128::MAX, usize::MAX); 2];
            for (i, r) in mission.robots.iter().enumerate() {
                if let Some(d) = finite(fields[r.class.index()][r.start.index()]) {
                    if d < best[0].0 {
                        best = [(d, i), best[0]];
                    } else if d < best[1].0 {
                        best[1] = (d, i);
                    }
                }
            }
            best
        })
        .collect();
    let scale = alpha.min(500) * 2;
    let mut shared: Option<u128> = None;
    for (i, r) in mission.robots.iter().enumerate() {
        let c = r.class.index();
        // Another robot on each entry of `nexts`: none, no such round.
        let mut other = 0u128;
        let mut lone = false;
        for best in &others {
            let (d, _) = if best[0].1 == i { best[1] } else { best[0] };
            if d == u128::MAX {
                lone = true;
            }
            other = other.max(d);
        }
        if lone {
            continue;
        }
        for (j, &(k, l)) in pairs.iter().enumerate() {
            let Some(d) = apart[c][j] else { continue };
            let start = r.start.index();
            let near = [fields[c][k][start], fields[c][l][start]]
                .into_iter()
                .filter_map(finite)
                .min();
            let Some(delta) = near else { continue };
            let walk = (1000 * delta).saturating_sub(500 * d);
            let part = 2 * alpha * d + walk + scale * other;
            let b = part.max(base);
            shared = Some(shared.map_or(b, |s| s.min(b)));
        }
    }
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
        // With robots at `c` and `k` of the path `a`–`k`, one robot
        // shuttling between `c` and `e` costs 4 a round. The step after
        // `c` needs a robot on `e` or `a`, and the robot leaving `c` is on
        // neither: the other robot comes to `a`, `c` or `e` too (6), or is
        // the one that shuttles and walks there first (5 more). Distinct
        // robots on `c` and `e`: 6 + (4 - 2). Without the next step, the
        // shuttle alone.
        let regions = ["a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k"];
        let m = crate::testing::path(&regions, &[], &["c", "k"], "G F c & G F e & G !(c & e)");
        let model = task_model(&m, None).expect("a model");
        assert_eq!(
            lasso_bound(&m, &model.automaton, &model.atoms, 1000),
            4_000_000
        );
        let task = "G F c & G F e & G !(c & e) & G (c -> X (e | a))";
        let m = crate::testing::path(&regions, &[], &["c", "k"], task);
        let model = task_model(&m, None).expect("a model");
        let (ba, atoms) = (&model.automaton, &model.atoms);
        let c = ba.atoms.iter().position(|a| a == "c").unwrap();
        let named = |r: &[usize]| -> Vec<String> {
            r.iter()
                .map(|&r| m.environment.regions[r].name.clone())
                .collect()
        };
        assert_eq!(
            next_step_regions(&m, ba, atoms, c).map(|r| named(&r)),
            Some(vec!["a".to_owned(), "c".to_owned(), "e".to_owned()])
        );
        let e = ba.atoms.iter().position(|a| a == "e").unwrap();
        assert_eq!(next_step_regions(&m, ba, atoms, e), None);
        assert_eq!(lasso_bound(&m, ba, atoms, 1000), 8_000_000);
        // Visits alone switch nothing: robots may rest on every one.
        let m = crate::testing::five("G F c & G F e");
        let model = task_model(&m, None).expect("a model");
        assert!(switched(&model.automaton, &model.atoms).is_empty());
    }
}
