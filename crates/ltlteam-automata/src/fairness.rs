//! Conjunctions of many `G F a`: the Büchi automaton built directly, as the
//! automaton of the other conjuncts times a counter over the `G F` atoms.
//!
//! The generalized automaton of `G F a1 & … & G F an` has one state and 2^n
//! transitions (each letter carries the marks of the atoms it makes true),
//! which the translator's products refuse past a few thousand transitions;
//! its degeneralization is small (n + 1 states). This builds that
//! degeneralization without the generalized automaton: state `(q, c)` is a
//! state `q` of the rest's automaton and a counter `c` of the atoms seen in
//! order; reading a letter moves the counter past every next atom the
//! letter makes true; `(q, n)` with `q` accepting is accepting, and the
//! counter starts again from there. It is the fallback for tasks whose
//! translation grows too large (surveillance of many regions).

use crate::buchi::{Buchi, Edge, State, StateId};
use crate::cube::{Cube, MAX_ATOMS};
use crate::error::TranslateError;
use ltlteam_ltl::{FormulaId, Node, Store};

/// The conjuncts of `f` that are `G F a` for an atom `a` (their atoms'
/// names, in order, without repeats) and the others; `None` when there are
/// fewer than two of the first kind.
pub(crate) fn split(store: &Store, f: FormulaId) -> Option<(Vec<String>, Vec<FormulaId>)> {
    let Node::And(xs) = store.node(f) else {
        return None;
    };
    let mut atoms: Vec<String> = Vec::new();
    let mut rest = Vec::new();
    for &x in xs.iter() {
        let atom = match store.node(x) {
            Node::Globally(y) => match store.node(*y) {
                Node::Finally(z) => match store.node(*z) {
                    Node::Atom(a) => Some(store.atom_name(*a).to_owned()),
                    _ => None,
                },
                _ => None,
            },
            _ => None,
        };
        match atom {
            Some(a) if !atoms.contains(&a) => atoms.push(a),
            Some(_) => {}
            None => rest.push(x),
        }
    }
    (atoms.len() >= 2).then_some((atoms, rest))
}

/// The automaton of `rest` (the other conjuncts' automaton) and `G F a` for
/// every atom of `fair`.
pub(crate) fn with_counter(rest: &Buchi, fair: &[String]) -> Result<Buchi, TranslateError> {
    let mut atoms = rest.atoms.clone();
    for a in fair {
        if !atoms.contains(a) {
            atoms.push(a.clone());
        }
    }
    if atoms.len() > MAX_ATOMS {
        return Err(TranslateError::TooManyAtoms(atoms.len()));
    }
    let rest = rest.with_atoms(&atoms).ok_or(TranslateError::TooLarge)?;
    let bit: Vec<usize> = fair
        .iter()
        .map(|a| atoms.iter().position(|b| b == a).expect("added above"))
        .collect();
    let k = fair.len();
    let n = rest.states.len();
    let id = |q: usize, c: usize| q * (k + 1) + c;
    let mut states: Vec<State> = Vec::with_capacity(n * (k + 1));
    for q in 0..n {
        for c in 0..=k {
            let accepting = c == k && rest.states[q].accepting;
            // From an accepting state the count starts again.
            let from = if accepting { 0 } else { c };
            let mut edges = Vec::new();
            for e in &rest.states[q].edges {
                // The letter makes atoms from..from+m true and the next
                // one false (or all of them true).
                let mut label = Some(e.label);
                for m in 0..=(k - from) {
                    let Some(l) = label else { break };
                    let to = from + m;
                    let here = if to < k {
                        l.and(Cube::literal(bit[to], false))
                    } else {
                        Some(l)
                    };
                    if let Some(h) = here {
                        edges.push(Edge {
                            label: h,
                            target: StateId(id(e.target.index(), to) as u32),
                        });
                    }
                    label = if to < k {
                        l.and(Cube::literal(bit[to], true))
                    } else {
                        None
                    };
                }
            }
            edges.sort_unstable();
            edges.dedup();
            states.push(State { accepting, edges });
        }
    }
    Ok(crate::reduce::trim(Buchi {
        atoms,
        states,
        initial: StateId(id(rest.initial.index(), 0) as u32),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_ltl::LassoWord;

    /// The counter automaton agrees with the semantics on every lasso of
    /// up to 2 + 3 letters over the atoms of `G F a & G F b & G F c & (x U
    /// y)`-like formulas.
    #[test]
    fn the_counter_automaton_accepts_what_the_formula_says() {
        for text in [
            "G F a & G F b & G F c",
            "G F a & G F b & (x U a)",
            "G F a & G F b & G !c & F G x",
            "G F a & G F a & G F b",
        ] {
            let mut store = Store::new();
            let f = ltlteam_ltl::parse(&mut store, text).unwrap();
            let (fair, rest) = split(&store, f).unwrap();
            let rest_f = store.and(rest);
            let rest_ba = crate::Translator::new().translate(&store, rest_f).unwrap();
            let ba = with_counter(&rest_ba, &fair).unwrap();
            let ids: Vec<_> = ba.atoms.iter().map(|a| store.atom_id(a)).collect();
            let m = ba.atoms.len();
            let letters: Vec<u64> = (0..1u64 << m).collect();
            let word = |ls: &[u64]| -> Vec<Vec<ltlteam_ltl::AtomId>> {
                ls.iter()
                    .map(|&l| {
                        (0..m)
                            .filter(|&i| l >> i & 1 == 1)
                            .map(|i| ids[i])
                            .collect()
                    })
                    .collect()
            };
            let mut checked = 0;
            for p in 0..=2usize {
                for c in 1..=3usize {
                    let total = p + c;
                    let count = letters.len().pow(total as u32).min(4096);
                    for code in 0..count {
                        let mut ls = Vec::new();
                        let mut x = code;
                        for _ in 0..total {
                            ls.push(letters[x % letters.len()]);
                            x /= letters.len();
                        }
                        let (pre, cyc) = ls.split_at(p);
                        let expected = store.evaluate(f, &LassoWord::new(word(pre), word(cyc)));
                        assert_eq!(
                            ba.accepts_lasso(pre, cyc),
                            expected,
                            "{text}: {pre:?} {cyc:?}"
                        );
                        checked += 1;
                    }
                }
            }
            assert!(checked > 1000);
        }
    }
}
