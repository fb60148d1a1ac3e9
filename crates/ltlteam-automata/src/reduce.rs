//! Reductions of Büchi automata that keep the language: trimming, edge
//! clean-up, and the quotient by direct simulation with removal of
//! transitions to simulated states ("little brothers").

use crate::buchi::{Buchi, Edge, State, StateId};
use crate::cube::{covered, Cube};
use rustc_hash::FxHashMap;

/// Removes the states that are unreachable or cannot reach an accepting
/// cycle, and renumbers the rest in breadth-first order from the initial
/// state. An automaton with an empty language becomes [`Buchi::empty`].
pub fn trim(ba: Buchi) -> Buchi {
    let live = ba.live_states();
    if !live[ba.initial.index()] {
        return Buchi::empty(ba.atoms);
    }
    let mut order: Vec<StateId> = vec![ba.initial];
    let mut number: Vec<u32> = vec![u32::MAX; ba.states.len()];
    number[ba.initial.index()] = 0;
    let mut i = 0;
    while i < order.len() {
        for e in &ba.state(order[i]).edges {
            if live[e.target.index()] && number[e.target.index()] == u32::MAX {
                number[e.target.index()] = order.len() as u32;
                order.push(e.target);
            }
        }
        i += 1;
    }
    let states = order
        .iter()
        .map(|&s| {
            let old = ba.state(s);
            let mut edges: Vec<Edge> = old
                .edges
                .iter()
                .filter(|e| number[e.target.index()] != u32::MAX)
                .map(|e| Edge {
                    label: e.label,
                    target: StateId(number[e.target.index()]),
                })
                .collect();
            clean_edges(&mut edges);
            State {
                accepting: old.accepting,
                edges,
            }
        })
        .collect();
    Buchi {
        atoms: ba.atoms,
        states,
        initial: StateId(0),
    }
}

/// Sorts, removes duplicates and edges implied by another edge to the same
/// target, and merges pairs of cubes that differ in one literal, until
/// nothing changes. Each merging round pairs up as many cubes as it can
/// (through a hash set of each target's cubes), so long lists shrink in a
/// few rounds.
pub fn clean_edges(edges: &mut Vec<Edge>) {
    loop {
        edges.sort_unstable();
        edges.dedup();
        let before = edges.len();
        // Implied edges, within each target's run.
        edges.sort_unstable_by_key(|e| (e.target, e.label));
        let mut keep = vec![true; edges.len()];
        let mut start = 0;
        while start < edges.len() {
            let mut end = start;
            while end < edges.len() && edges[end].target == edges[start].target {
                end += 1;
            }
            for i in start..end {
                for j in start..end {
                    if i != j
                        && keep[j]
                        && edges[i].label.implies(edges[j].label)
                        && edges[i].label != edges[j].label
                    {
                        keep[i] = false;
                        break;
                    }
                }
            }
            start = end;
        }
        let mut k = keep.iter();
        edges.retain(|_| *k.next().expect("one flag per edge"));
        edges.sort_unstable();
        // Complementary cubes: c & v and c & !v become c. The edges are
        // sorted by label, then target; lookups go through a copy sorted
        // by target, then label.
        let mut by_target: Vec<(StateId, Cube)> =
            edges.iter().map(|e| (e.target, e.label)).collect();
        by_target.sort_unstable();
        let find = |key: (StateId, Cube)| by_target.binary_search(&key).ok();
        let mut used = vec![false; by_target.len()];
        let mut merged: Vec<Edge> = Vec::new();
        for e in edges.iter() {
            let me = find((e.target, e.label)).expect("every edge is listed");
            if used[me] {
                continue;
            }
            let mut vars = e.label.pos | e.label.neg;
            let mut partner = None;
            while vars != 0 {
                let bit = vars & vars.wrapping_neg();
                vars &= vars - 1;
                let flipped = Cube {
                    pos: e.label.pos ^ bit,
                    neg: e.label.neg ^ bit,
                };
                if let Some(other) = find((e.target, flipped)) {
                    if !used[other] {
                        partner = Some((other, bit));
                        break;
                    }
                }
            }
            if let Some((other, bit)) = partner {
                used[me] = true;
                used[other] = true;
                merged.push(Edge {
                    label: Cube {
                        pos: e.label.pos & !bit,
                        neg: e.label.neg & !bit,
                    },
                    target: e.target,
                });
            }
        }
        if !merged.is_empty() {
            edges.retain(|e| !used[find((e.target, e.label)).expect("every edge is listed")]);
            edges.extend(merged);
            continue;
        }
        if edges.len() == before {
            return;
        }
    }
}

/// Whether no edge enters the initial state.
fn initial_is_free(ba: &Buchi) -> bool {
    let init = ba.initial;
    !ba.states
        .iter()
        .any(|s| s.edges.iter().any(|e| e.target == init))
}

/// The direct simulation preorder: `sim[p][q]` when `q` simulates `p`
/// (q accepts whenever p does and answers each of p's moves with a move to
/// a state that simulates p's target).
pub fn direct_simulation(ba: &Buchi) -> Vec<Vec<bool>> {
    let n = ba.states.len();
    // A state without incoming edges is visited at most once, so whether it
    // accepts does not matter: it may simulate and be simulated regardless.
    let init = ba.initial.index();
    let init_free = initial_is_free(ba);
    let mut sim: Vec<Vec<bool>> = (0..n)
        .map(|p| {
            (0..n)
                .map(|q| {
                    (init_free && (p == init || q == init))
                        || !ba.states[p].accepting
                        || ba.states[q].accepting
                })
                .collect()
        })
        .collect();
    let mut changed = true;
    let mut answers = Vec::new();
    while changed {
        changed = false;
        for p in 0..n {
            for q in 0..n {
                if p == q || !sim[p][q] {
                    continue;
                }
                let ok = ba.states[p].edges.iter().all(|e| {
                    let qe = &ba.states[q].edges;
                    let se = &sim[e.target.index()];
                    // Most moves are answered by one edge; only the rest
                    // need the cover check.
                    qe.iter()
                        .any(|f| e.label.implies(f.label) && se[f.target.index()])
                        || {
                            answers.clear();
                            answers.extend(
                                qe.iter().filter(|f| se[f.target.index()]).map(|f| f.label),
                            );
                            answers.len() > 1 && covered(e.label, &answers)
                        }
                });
                if !ok {
                    sim[p][q] = false;
                    changed = true;
                }
            }
        }
    }
    sim
}

/// Merges states that simulate each other, then drops every edge whose
/// target is strictly simulated by the target of another edge of the same
/// state with a weaker label.
pub fn simulation_quotient(ba: Buchi) -> Buchi {
    let sim = direct_simulation(&ba);
    let n = ba.states.len();
    let init = ba.initial.index();
    let init_free = initial_is_free(&ba);
    // Classes of mutual simulation among the other states first: there the
    // relation is a true preorder. The initial state, whose flag does not
    // matter when nothing enters it, then joins a class it is equivalent to.
    let mut class: Vec<u32> = vec![u32::MAX; n];
    let mut reps: Vec<usize> = Vec::new();
    let skip_init = init_free;
    for p in 0..n {
        if class[p] != u32::MAX || (skip_init && p == init) {
            continue;
        }
        let c = reps.len() as u32;
        reps.push(p);
        for q in p..n {
            if class[q] == u32::MAX && !(skip_init && q == init) && sim[p][q] && sim[q][p] {
                class[q] = c;
            }
        }
    }
    if skip_init {
        let joined = (0..reps.len()).find(|&c| sim[init][reps[c]] && sim[reps[c]][init]);
        class[init] = match joined {
            Some(c) => c as u32,
            None => {
                reps.push(init);
                (reps.len() - 1) as u32
            }
        };
    }
    let states: Vec<State> = reps
        .iter()
        .map(|&p| {
            let mut edges = edges_to_classes(&ba.states[p], &class);
            // Little brothers.
            let strictly_below = |a: u32, b: u32| {
                let (a, b) = (reps[a as usize], reps[b as usize]);
                sim[a][b] && !sim[b][a]
            };
            // An edge goes when, for each of its letters, another edge leads
            // to a state that strictly simulates its target: by one edge, or
            // by several whose labels cover it. (Strict simulation is a
            // strict order, so the big brothers are never all removed.)
            let mut brothers = Vec::new();
            let keep: Vec<bool> = edges
                .iter()
                .map(|e| {
                    brothers.clear();
                    brothers.extend(
                        edges
                            .iter()
                            .filter(|f| {
                                e.label.and(f.label).is_some()
                                    && strictly_below(e.target.0, f.target.0)
                            })
                            .map(|f| f.label),
                    );
                    !(brothers.iter().any(|&l| e.label.implies(l))
                        || (brothers.len() > 1 && covered(e.label, &brothers)))
                })
                .collect();
            let mut k = keep.iter();
            edges.retain(|_| *k.next().expect("one flag per edge"));
            clean_edges(&mut edges);
            let accepting = ba.states[p].accepting;
            State { accepting, edges }
        })
        .collect();
    Buchi {
        atoms: ba.atoms,
        states,
        initial: StateId(class[ba.initial.index()]),
    }
}

/// A state's edges redirected to the classes of their targets, sorted and
/// without duplicates.
fn edges_to_classes(state: &State, class: &[u32]) -> Vec<Edge> {
    let mut edges: Vec<Edge> = state
        .edges
        .iter()
        .map(|e| Edge {
            label: e.label,
            target: StateId(class[e.target.index()]),
        })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// The backward (reverse) direct simulation preorder: `bw[p][q]` when `q`
/// backward-simulates `p`: q accepts whenever p does, q is initial whenever
/// p is, and every edge into p, from r, is answered by edges into q from
/// states that backward-simulate r whose labels cover it. Every finite run
/// that ends in p then has a counterpart on the same word that ends in q
/// and accepts at least as often, so merging states that simulate each
/// other backwards keeps the language (quotients by backward direct
/// simulation are language-preserving for Büchi automata).
pub fn backward_simulation(ba: &Buchi) -> Vec<Vec<bool>> {
    let n = ba.states.len();
    let init = ba.initial.index();
    let mut incoming: Vec<Vec<(usize, crate::cube::Cube)>> = vec![Vec::new(); n];
    for (r, st) in ba.states.iter().enumerate() {
        for e in &st.edges {
            incoming[e.target.index()].push((r, e.label));
        }
    }
    let mut bw: Vec<Vec<bool>> = (0..n)
        .map(|p| {
            (0..n)
                .map(|q| {
                    (!ba.states[p].accepting || ba.states[q].accepting) && (p != init || q == init)
                })
                .collect()
        })
        .collect();
    let mut changed = true;
    let mut answers = Vec::new();
    while changed {
        changed = false;
        for p in 0..n {
            for q in 0..n {
                if p == q || !bw[p][q] {
                    continue;
                }
                let ok = incoming[p].iter().all(|&(r, l)| {
                    let br = &bw[r];
                    incoming[q].iter().any(|&(r2, l2)| l.implies(l2) && br[r2]) || {
                        answers.clear();
                        answers.extend(
                            incoming[q]
                                .iter()
                                .filter(|&&(r2, _)| br[r2])
                                .map(|&(_, l2)| l2),
                        );
                        answers.len() > 1 && covered(l, &answers)
                    }
                });
                if !ok {
                    bw[p][q] = false;
                    changed = true;
                }
            }
        }
    }
    bw
}

/// Merges states that simulate each other backwards (see
/// [`backward_simulation`]); a merged state has the union of its members'
/// edges.
pub fn backward_quotient(ba: Buchi) -> Buchi {
    let bw = backward_simulation(&ba);
    let n = ba.states.len();
    let mut class: Vec<u32> = vec![u32::MAX; n];
    let mut reps: Vec<Vec<usize>> = Vec::new();
    for p in 0..n {
        if class[p] != u32::MAX {
            continue;
        }
        let c = reps.len() as u32;
        let mut members = Vec::new();
        for q in p..n {
            if class[q] == u32::MAX && bw[p][q] && bw[q][p] {
                class[q] = c;
                members.push(q);
            }
        }
        reps.push(members);
    }
    if reps.len() == n {
        return ba;
    }
    let states: Vec<State> = reps
        .iter()
        .map(|members| {
            let mut edges: Vec<Edge> = members
                .iter()
                .flat_map(|&m| edges_to_classes(&ba.states[m], &class))
                .collect();
            clean_edges(&mut edges);
            State {
                accepting: ba.states[members[0]].accepting,
                edges,
            }
        })
        .collect();
    Buchi {
        atoms: ba.atoms,
        states,
        initial: StateId(class[ba.initial.index()]),
    }
}

/// Above this many states, [`reduce`] makes one round of quotients only.
pub const ONE_ROUND_ABOVE: usize = 200;

/// Above this many states, [`reduce`] skips the simulation.
pub const MAX_SIMULATED_STATES: usize = 2_000;

/// Merges states with the same acceptance and the same edges, until none
/// are left, then trims.
pub fn merge_identical(mut ba: Buchi) -> Buchi {
    loop {
        let mut index: FxHashMap<&State, u32> = FxHashMap::default();
        let mut class: Vec<u32> = Vec::with_capacity(ba.states.len());
        let mut reps: Vec<usize> = Vec::new();
        for (i, st) in ba.states.iter().enumerate() {
            let next = reps.len() as u32;
            let c = *index.entry(st).or_insert(next);
            if c == next {
                reps.push(i);
            }
            class.push(c);
        }
        if reps.len() == ba.states.len() {
            return trim(ba);
        }
        let states = reps
            .iter()
            .map(|&i| State {
                accepting: ba.states[i].accepting,
                edges: edges_to_classes(&ba.states[i], &class),
            })
            .collect();
        ba = Buchi {
            atoms: ba.atoms,
            states,
            initial: StateId(class[ba.initial.index()]),
        };
    }
}

/// The full reduction: trim, then simulation quotients until the size no
/// longer changes.
pub fn reduce(ba: Buchi) -> Buchi {
    let mut ba = trim(ba);
    if ba.state_count() > MAX_SIMULATED_STATES {
        // The simulation relation is quadratic in states; large automata
        // get the linear merge of identical states only.
        return merge_identical(ba);
    }
    loop {
        let before = (ba.state_count(), ba.edge_count());
        ba = trim(backward_quotient(trim(simulation_quotient(ba))));
        // Large automata get one round: each costs about states² × edges².
        if (ba.state_count(), ba.edge_count()) == before || before.0 > ONE_ROUND_ABOVE {
            return ba;
        }
    }
}
