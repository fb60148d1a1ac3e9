//! A bound at the start that counts the robots in the way: a named robot
//! that must reach a region walks through regions other robots start in,
//! and each of them must step out before it steps in.
//!
//! The relaxations of [`crate::bounds::heuristic`] let robots pass through
//! each other: with 200 robots on a 16 × 16 grid, a robot told to patrol a
//! far cell is charged its distance alone, while nearly every cell on its
//! way holds a robot that has to move.
//!
//! Say atom `p` holds when robot `k` is in one of the regions `T`, and
//! every accepting run of the automaton reads `p` at some step (no
//! accepting lasso is left once the edges that demand `p` are taken out).
//! Then in every team run `u v^ω` of the task, `k` walks from its start to
//! `T`. Let `W` be the least, over walks `P` from `k`'s start to `T`, of
//! the cost of `P` plus, for each other robot `j` that starts on `P` and
//! is not one of the robots counted below, the cost of `j`'s cheapest move
//! out of its start. Each such `j` leaves its start before `k` enters it:
//! in `u` (weight 1), or, if `j` is still at its start when `v` begins, in
//! `v` and back by its end (two moves, weight `α` each). A move of `k`'s
//! own in `v` is matched by one back by the end of `v` likewise (the walk
//! there and the walk back are both walks to `T`). So `k` and the robots
//! in its way pay at least `β W`, `β = min(1, 2α)`. Every other robot `i`
//! with such an atom of its own pays at least `β` times its distance to
//! it; these robots are left out of everybody's count of robots in the
//! way, so no move is counted twice. The bound is the largest, over the
//! choice of `k` and of its atom, of the sum. Or: the regions shared out
//! among the counted robots (each region to the one whose way to its
//! farthest atom it lies least off), each robot's `W` counting only the
//! robots in its own regions, summed: the robots in the way are then
//! counted once too.
//!
//! `W` is a cheapest path where entering a region another robot starts in
//! costs that robot's cheapest move more: a walk that enters a region
//! twice counts its robot twice, but the walk without its loops is no
//! dearer and counts each robot once.

use crate::bounds::heuristic::allowed_regions;
use crate::model::atoms::Who;
use crate::model::distances::{Distances, UNREACHABLE};
use crate::model::task::TaskModel;
use crate::model::team::TeamSpec;
use ltlteam_automata::Buchi;
use ltlteam_env::Mission;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Automata of more states are not read (whether an atom is demanded
/// costs a search per accepting state).
const MAX_STATES: usize = 4096;

/// The bound for `mission` (millionths) on its task's automaton, or `None`
/// when the task has none (or no robot has an atom every accepting run
/// demands).
pub fn crowd_lower_bound(mission: &Mission) -> Option<u128> {
    let model = crate::model::task::task_model(mission, None).ok()?;
    let spec = model.team(mission);
    crowd_bound(mission, &model, &spec, mission.objective.suffix_weight)
}

/// The bound (millionths), or `None` when no robot has an atom every
/// accepting run demands.
pub(crate) fn crowd_bound(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    alpha: u64,
) -> Option<u128> {
    let ba = &model.automaton;
    if ba.states.len() > MAX_STATES {
        return None;
    }
    let n = mission.robots.len();
    // Each robot's demanded atoms (plain, of it alone, not counted).
    let mut targets: Vec<Vec<&[usize]>> = vec![Vec::new(); n];
    for (p, atom) in model.atoms.iter().enumerate() {
        let Who::Robot(k) = atom.who else {
            continue;
        };
        if p >= 64
            || atom.is_compound()
            || atom.at_least != 1
            || spec.counting_mask >> p & 1 == 1
            || k >= n
            || !demanded(ba, p)
        {
            continue;
        }
        targets[k].push(&atom.regions);
    }
    if targets.iter().all(Vec::is_empty) {
        return None;
    }
    let allowed = allowed_regions(ba, spec);
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    let class_of = |i: usize| mission.robots[i].class.index();
    let adjacency = |i: usize| &spec.classes[class_of(i)].adjacency;
    // Each counted robot's distance to its farthest demanded atom, and
    // how far each region lies off its way there.
    let mut near = vec![0u64; n];
    let mut detour: Vec<(usize, &[usize], Vec<u64>)> = Vec::new();
    for i in (0..n).filter(|&i| !targets[i].is_empty()) {
        let d = Distances::with_adjacency(adjacency(i), allowed.clone());
        let field = d.field(&[starts[i]]);
        let mut far: Option<&[usize]> = None;
        for &t in &targets[i] {
            let to = t.iter().map(|&r| field[r]).min().unwrap_or(UNREACHABLE);
            if to == UNREACHABLE {
                return None;
            }
            if far.is_none() || u64::from(to) > near[i] {
                far = Some(t);
            }
            near[i] = near[i].max(u64::from(to));
        }
        let t = far.expect("a demanded atom");
        let back = d.field(t);
        let off = (0..field.len())
            .map(|r| match (field[r], back[r]) {
                (UNREACHABLE, _) | (_, UNREACHABLE) => u64::MAX,
                (a, b) => u64::from(a) + u64::from(b) - near[i],
            })
            .collect();
        detour.push((i, t, off));
    }
    // What a robot in the way pays, where it starts.
    let mut toll = vec![0u64; spec.env.regions.len()];
    for j in (0..n).filter(|&j| targets[j].is_empty()) {
        toll[starts[j]] = adjacency(j)[starts[j]]
            .iter()
            .map(|&(_, c)| c)
            .min()
            .unwrap_or(0);
    }
    // One robot's way counted: the others' distances beside it.
    let all: u64 = near.iter().sum();
    let mut best = 0u64;
    for k in (0..n).filter(|&k| !targets[k].is_empty()) {
        for t in &targets[k] {
            let w = tolled(adjacency(k), &allowed, &toll, starts[k], t)?;
            best = best.max(all - near[k] + w);
        }
    }
    // Every robot's way counted, each through the regions that lie least
    // off its own way (the first such robot's on a tie): the regions are
    // shared out, so no robot in the way is counted twice.
    if detour.len() >= 2 {
        let mut owner = vec![usize::MAX; toll.len()];
        for (r, o) in owner.iter_mut().enumerate() {
            let least = detour.iter().enumerate().min_by_key(|(k, d)| (d.2[r], *k));
            if let Some((k, _)) = least.filter(|(_, d)| d.2[r] < u64::MAX) {
                *o = k;
            }
        }
        let mut sum = 0u64;
        for (k, (i, t, _)) in detour.iter().enumerate() {
            let own: Vec<u64> = (0..toll.len())
                .map(|r| if owner[r] == k { toll[r] } else { 0 })
                .collect();
            sum += tolled(adjacency(*i), &allowed, &own, starts[*i], t)?;
        }
        best = best.max(sum);
    }
    let beta = alpha.saturating_mul(2).min(1000);
    Some(u128::from(best) * u128::from(beta))
}

/// Whether every accepting run of `ba` reads atom `p` at some step: with
/// the edges that demand `p` taken out, no accepting state on a cycle is
/// reachable from the initial state.
fn demanded(ba: &Buchi, p: usize) -> bool {
    let without = |s: usize| {
        ba.states[s]
            .edges
            .iter()
            .filter(|e| e.label.pos >> p & 1 == 0)
            .map(|e| e.target.index())
    };
    let reach = |from: &mut Vec<usize>| {
        let mut seen = vec![false; ba.states.len()];
        while let Some(s) = from.pop() {
            for t in without(s) {
                if !seen[t] {
                    seen[t] = true;
                    from.push(t);
                }
            }
        }
        seen
    };
    let mut reached = reach(&mut vec![ba.initial.index()]);
    reached[ba.initial.index()] = true;
    !(0..ba.states.len())
        .filter(|&s| reached[s] && ba.states[s].accepting)
        .any(|s| reach(&mut vec![s])[s])
}

/// The cheapest walk from `start` to one of `to` through `allowed`
/// regions, entering a region costing its `toll` more.
fn tolled(
    adjacency: &[Vec<(ltlteam_env::RegionId, u64)>],
    allowed: &[bool],
    toll: &[u64],
    start: usize,
    to: &[usize],
) -> Option<u64> {
    let mut dist = vec![u64::MAX; adjacency.len()];
    let mut heap = BinaryHeap::new();
    dist[start] = 0;
    heap.push(Reverse((0u64, start)));
    while let Some(Reverse((d, u))) = heap.pop() {
        if d > dist[u] {
            continue;
        }
        if to.contains(&u) {
            return Some(d);
        }
        for &(q, c) in &adjacency[u] {
            let r = q.index();
            let e = d.saturating_add(c).saturating_add(toll[r]);
            if allowed[r] && e < dist[r] {
                dist[r] = e;
                heap.push(Reverse((e, r)));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;
    use crate::testing::grid;

    fn bound(m: &Mission) -> Option<u128> {
        let model = task_model(m, None).expect("a model");
        let spec = model.team(m);
        crowd_bound(m, &model, &spec, m.objective.suffix_weight)
    }

    #[test]
    fn a_robot_in_the_way_of_a_named_patrol_pays_its_step_aside() {
        // A 3 × 2 grid: R0 patrols c2_0, R1 stands between (c1_0). R1 has
        // to step aside (1) and R0 walk 2, or R0 go round (4): 3.
        let m = grid((3, 2), &[(0, 0), (1, 0)], false, "G F R0@c2_0", "1");
        assert_eq!(bound(&m), Some(3_000_000));
        let model = task_model(&m, None).expect("a model");
        let spec = model.team(&m);
        let start = crate::exact::engines::start_bound(&m, &model, &spec).expect("a bound");
        assert_eq!(start, 3_000_000, "the start bound takes it");
        // Weighted ¼, the patrol may be walked in the cycle: ½ per move.
        let m = grid((3, 2), &[(0, 0), (1, 0)], false, "G F R0@c2_0", "0.25");
        assert_eq!(bound(&m), Some(1_500_000));
    }

    #[test]
    fn an_atom_some_run_does_without_counts_nothing() {
        // `G F R0@c2_0 | G F R1@c0_1`: neither is demanded by every run.
        let m = grid(
            (3, 2),
            &[(0, 0), (1, 0)],
            false,
            "G F R0@c2_0 | G F R1@c0_1",
            "1",
        );
        assert_eq!(bound(&m), None);
        // Two named patrols across the middle column, where R1 and R2
        // stand: R0 from c0_0 to c2_0 and R3 from c2_1 to c0_1, 2 moves
        // each. One way counted: 2 + 1 for the robot it passes, plus the
        // other's 2, so 5. Both, each through its own row: 3 + 3 = 6, the
        // optimum (the relaxation says 4).
        let m = grid(
            (3, 2),
            &[(0, 0), (1, 0), (1, 1), (2, 1)],
            false,
            "G F R0@c2_0 & G F R3@c0_1",
            "1",
        );
        assert_eq!(bound(&m), Some(6_000_000));
    }
}
