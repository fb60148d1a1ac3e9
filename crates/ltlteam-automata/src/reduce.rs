//! Reductions of Büchi automata that keep the language: trimming, edge
//! clean-up, and the quotient by direct simulation with removal of
//! transitions to simulated states ("little brothers").

use crate::buchi::{Buchi, Edge, State, StateId};
use crate::cube::covered;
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
    let mut new_id: FxHashMap<StateId, u32> = FxHashMap::default();
    new_id.insert(ba.initial, 0);
    let mut i = 0;
    while i < order.len() {
        for e in &ba.state(order[i]).edges {
            if live[e.target.index()] && !new_id.contains_key(&e.target) {
                new_id.insert(e.target, order.len() as u32);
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
                .filter_map(|e| {
                    new_id.get(&e.target).map(|&t| Edge {
                        label: e.label,
                        target: StateId(t),
                    })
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
/// target, and merges pairs of cubes that differ in one literal.
pub fn clean_edges(edges: &mut Vec<Edge>) {
    loop {
        edges.sort_unstable();
        edges.dedup();
        let mut changed = false;
        // Implied edges.
        let mut keep = vec![true; edges.len()];
        for i in 0..edges.len() {
            for j in 0..edges.len() {
                if i != j
                    && keep[j]
                    && edges[i].target == edges[j].target
                    && edges[i].label.implies(edges[j].label)
                {
                    keep[i] = false;
                    changed = true;
                    break;
                }
            }
        }
        let mut k = keep.iter();
        edges.retain(|_| *k.next().expect("one flag per edge"));
        // Complementary cubes.
        'outer: for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                if edges[i].target == edges[j].target {
                    if let Some(m) = edges[i].label.merge(edges[j].label) {
                        edges[i].label = m;
                        edges.swap_remove(j);
                        changed = true;
                        break 'outer;
                    }
                }
            }
        }
        if !changed {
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
                            let answers: Vec<_> = qe
                                .iter()
                                .filter(|f| se[f.target.index()])
                                .map(|f| f.label)
                                .collect();
                            covered(e.label, &answers)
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
            let mut edges: Vec<Edge> = ba.states[p]
                .edges
                .iter()
                .map(|e| Edge {
                    label: e.label,
                    target: StateId(class[e.target.index()]),
                })
                .collect();
            edges.sort_unstable();
            edges.dedup();
            // Little brothers.
            let strictly_below = |a: u32, b: u32| {
                let (a, b) = (reps[a as usize], reps[b as usize]);
                sim[a][b] && !sim[b][a]
            };
            let keep: Vec<bool> = edges
                .iter()
                .map(|e| {
                    !edges.iter().any(|f| {
                        f.label != e.label || f.target != e.target
                    } && e.label.implies(f.label)
                        && strictly_below(e.target.0, f.target.0))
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

/// The full reduction: trim, then simulation quotients until the size no
/// longer changes.
pub fn reduce(ba: Buchi) -> Buchi {
    let mut ba = trim(ba);
    loop {
        let before = (ba.state_count(), ba.edge_count());
        ba = trim(simulation_quotient(ba));
        if (ba.state_count(), ba.edge_count()) == before {
            return ba;
        }
    }
}
