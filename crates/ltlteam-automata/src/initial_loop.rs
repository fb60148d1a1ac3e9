//! A self-loop on the initial state, where the formula allows it.
//!
//! The translation starts in a fresh state that nothing enters, so it
//! cannot stay in the formula's own state: `F a | G b` becomes an initial
//! state, a state for `G b` and one for `F a`. When the formula φ is closed
//! under prepending a letter class ℓ — `(ℓ & X φ) -> φ` is valid — a loop
//! reading ℓ on the initial state adds no word: every word it allows is ℓ
//! letters followed by a word the initial state already accepts. When
//! moreover `G ℓ -> φ` is valid, the initial state may accept (the only
//! run that visits it infinitely often reads ℓ forever). Both are decided
//! with the automaton of the negation: `ℓ · L(φ)` and `ℓ^ω` must not meet
//! it. The states the loop
//! makes redundant are then removed by the usual reductions; the result is
//! kept only when smaller.
//!
//! The candidate classes are the labels of edges from the initial state to
//! states with the same self-loop, and the conjunctions of two of them.

use crate::buchi::{intersection_is_empty, Buchi, Edge, State, StateId};
use crate::cube::Cube;
use crate::negation::Negation;
use crate::reduce;
use ltlteam_ltl::{FormulaId, Store};

/// The most candidate classes tried.
const MAX_CANDIDATES: usize = 8;
/// Only automata up to this many states are tried: the negation is
/// translated once, then each candidate costs two products.
const MAX_STATES: usize = 100;
/// ... and only formulas up to this size.
const MAX_FORMULA: usize = 200;

/// `ba` (for `f`, a formula of `store`), or a smaller automaton with a
/// self-loop on its initial state.
pub fn improve(ba: Buchi, store: &mut Store, f: FormulaId, negation: &mut Negation) -> Buchi {
    let init = ba.initial;
    if ba.state_count() > MAX_STATES
        || store.size(f) > MAX_FORMULA
        || ba
            .states
            .iter()
            .any(|s| s.edges.iter().any(|e| e.target == init))
    {
        return ba;
    }
    let looped: Vec<Cube> = ba
        .state(init)
        .edges
        .iter()
        .filter(|e| {
            e.target != init
                && ba
                    .state(e.target)
                    .edges
                    .iter()
                    .any(|l| l.target == e.target && l.label == e.label)
        })
        .map(|e| e.label)
        .collect();
    let mut candidates: Vec<Cube> = looped.clone();
    for (i, a) in looped.iter().enumerate() {
        for b in &looped[i + 1..] {
            if let Some(c) = a.and(*b) {
                candidates.push(c);
            }
        }
    }
    candidates.sort_unstable();
    candidates.dedup();
    candidates.truncate(MAX_CANDIDATES);
    // The negation is translated once; each candidate is then two products.
    let Some((positive, negated)) = negation.on_common_atoms(store, f, &ba) else {
        return ba;
    };
    let atoms = positive.atoms.clone();
    let size = |b: &Buchi| (b.state_count(), b.edge_count());
    let mut best = ba.clone();
    for c in candidates {
        // ℓ · L(φ): a fresh initial state reading ℓ into the old one.
        let mut prepended = positive.clone();
        let old = prepended.initial;
        prepended.states.push(State {
            accepting: false,
            edges: vec![Edge {
                label: c,
                target: old,
            }],
        });
        prepended.initial = StateId(prepended.states.len() as u32 - 1);
        if !intersection_is_empty(&prepended, &negated) {
            continue;
        }
        // ℓ forever: one accepting state with a loop.
        let forever = Buchi {
            atoms: atoms.clone(),
            states: vec![State {
                accepting: true,
                edges: vec![Edge {
                    label: c,
                    target: StateId(0),
                }],
            }],
            initial: StateId(0),
        };
        let accepting = intersection_is_empty(&forever, &negated);
        let mut trial = ba.clone();
        let s = &mut trial.states[init.index()];
        s.edges.push(Edge {
            label: c,
            target: StateId(init.0),
        });
        s.accepting = accepting;
        let trial = reduce::reduce(trial);
        if size(&trial) < size(&best) {
            best = trial;
        }
    }
    best
}
