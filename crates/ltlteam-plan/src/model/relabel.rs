//! Conjunctions of atoms taken as single atoms, for tasks over more atoms
//! than an automaton's letters hold: in `F G (R1@g1 & … & R500@g500)` the
//! conjunction becomes one compound atom `(R1@g1 ∧ … ∧ R500@g500)`
//! ([`crate::model::atoms`]), and the automaton is built over the compound atoms.
//!
//! The same idea as Spot's relabelling of Boolean subformulas (`ltlfilt
//! --relabel-bool`): a formula holds on a word exactly when the relabelled
//! formula holds on the word of the new atoms' values, so the automaton
//! of the relabelled formula, read through the compound atoms, accepts the
//! task's words and no others. Only conjunctions of two or more atoms
//! are taken (maximal within each `&`); the planner evaluates a compound
//! atom on the whole configuration, like a count.

use crate::model::atoms::{compound_name, compound_parts};
use ltlteam_ltl::{FormulaId, Node, Store};
use rustc_hash::{FxHashMap, FxHashSet};

/// The number of distinct atoms in `f`.
pub(crate) fn atom_count(store: &Store, f: FormulaId) -> usize {
    let mut seen = FxHashSet::default();
    for g in store.subformulas(f) {
        if let Node::Atom(a) = store.node(g) {
            seen.insert(*a);
        }
    }
    seen.len()
}

/// `f` with every conjunction of two or more atoms (within one `&`)
/// replaced by its compound atom.
pub(crate) fn relabel(store: &mut Store, f: FormulaId) -> FormulaId {
    let mut memo = FxHashMap::default();
    go(store, f, &mut memo)
}

fn go(store: &mut Store, f: FormulaId, memo: &mut FxHashMap<FormulaId, FormulaId>) -> FormulaId {
    if let Some(&g) = memo.get(&f) {
        return g;
    }
    let node = store.node(f).clone();
    let g = match &node {
        Node::True | Node::False | Node::Atom(_) => f,
        Node::And(parts) => {
            let kids: Vec<FormulaId> = parts.iter().map(|&p| go(store, p, memo)).collect();
            let mut names: Vec<String> = Vec::new();
            let mut rest: Vec<FormulaId> = Vec::new();
            for &k in &kids {
                match store.node(k) {
                    Node::Atom(a) if compound_parts(store.atom_name(*a)).is_none() => {
                        names.push(store.atom_name(*a).to_owned());
                    }
                    _ => rest.push(k),
                }
            }
            if names.len() >= 2 {
                let refs: Vec<&str> = names.iter().map(String::as_str).collect();
                let c = store.atom(&compound_name(&refs));
                rest.push(c);
                store.and(rest)
            } else {
                store.and(kids)
            }
        }
        _ => {
            let mut kids = Vec::new();
            node.for_each_child(|k| kids.push(k));
            let kids: Vec<FormulaId> = kids.into_iter().map(|k| go(store, k, memo)).collect();
            store.rebuild(&node, &kids)
        }
    };
    memo.insert(f, g);
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_conjunction_becomes_one_atom() {
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, "F G (a & b & c) & G F d & G !(e & f)").unwrap();
        assert_eq!(atom_count(&store, f), 6);
        let g = relabel(&mut store, f);
        assert_eq!(atom_count(&store, g), 3);
        let names: Vec<&str> = store.atom_names().collect();
        assert!(names.contains(&"(a ∧ b ∧ c)"), "{names:?}");
        assert!(names.contains(&"(e ∧ f)"), "{names:?}");
    }

    #[test]
    fn a_lone_atom_stays() {
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, "F (a & X b) & G F c").unwrap();
        let g = relabel(&mut store, f);
        assert_eq!(atom_count(&store, g), 3);
    }
}
