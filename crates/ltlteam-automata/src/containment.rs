//! Simplification by language containment: where the syntactic rules of
//! the formula simplifier cannot decide whether one subformula implies
//! another, the automaton of `a & !b` can (it is empty exactly when `a`
//! implies `b`). Conjuncts implied by another conjunct, disjuncts that
//! imply another disjunct, conjunctions with contradictory conjuncts,
//! disjunctions with complementary disjuncts, and formulas that are
//! tautologies are rewritten away.
//!
//! Each check builds a generalized automaton (no degeneralization, no
//! reduction), so the pass is bounded: only And/Or nodes
//! of small formulas are examined, and at most [`MAX_CHECKS`] checks are
//! made per formula (in a fixed order, so the result is deterministic).

use crate::Translator;
use ltlteam_ltl::{FormulaId, Node, Store};
use rustc_hash::FxHashMap;

/// The most containment checks made for one formula.
pub const MAX_CHECKS: usize = 10;
/// Only subformulas up to this size are compared.
const MAX_SIZE: usize = 40;
/// Only And/Or nodes with up to this many operands are examined.
const MAX_OPERANDS: usize = 8;

struct Checker {
    translator: Translator,
    cache: FxHashMap<(FormulaId, FormulaId), Option<bool>>,
    checks: usize,
}

impl Checker {
    /// Whether `a` implies `b`; `None` when unknown (over budget, too
    /// large, or refused by the translator).
    fn implies(&mut self, store: &mut Store, a: FormulaId, b: FormulaId) -> Option<bool> {
        if let Some(&known) = self.cache.get(&(a, b)) {
            return known;
        }
        if self.checks >= MAX_CHECKS || store.size(a) + store.size(b) > 2 * MAX_SIZE {
            return None;
        }
        self.checks += 1;
        let not_b = store.nnf_negated(b);
        let both = store.and2(a, not_b);
        let answer = self.translator.satisfiable(store, both).map(|sat| !sat);
        self.cache.insert((a, b), answer);
        answer
    }

    fn rewrite(&mut self, store: &mut Store, node: &Node, kids: &[FormulaId]) -> FormulaId {
        let rebuilt = store.rebuild(node, kids);
        // The rebuilt node may be of another kind than `node` (or(false, x)
        // is x): what it is now decides the rules.
        let (conj, parts): (bool, Vec<FormulaId>) = match store.node(rebuilt) {
            Node::And(xs) if xs.len() <= MAX_OPERANDS => (true, xs.to_vec()),
            Node::Or(xs) if xs.len() <= MAX_OPERANDS => (false, xs.to_vec()),
            _ => return rebuilt,
        };
        let (tt, ff) = (store.tt(), store.ff());
        let mut keep = vec![true; parts.len()];
        for i in 0..parts.len() {
            for j in 0..parts.len() {
                if i == j || !keep[j] || !keep[i] {
                    continue;
                }
                // In a conjunction, drop what another conjunct implies; in a
                // disjunction, what implies another disjunct.
                let (a, b) = if conj {
                    (parts[j], parts[i])
                } else {
                    (parts[i], parts[j])
                };
                if self.implies(store, a, b) == Some(true) {
                    keep[i] = false;
                }
            }
        }
        let kept: Vec<FormulaId> = parts
            .iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(&p, _)| p)
            .collect();
        // x & y is false when x implies !y; x | y is true when !x implies y.
        for i in 0..kept.len() {
            for j in i + 1..kept.len() {
                let (a, b) = if conj {
                    let nb = store.nnf_negated(kept[j]);
                    (kept[i], nb)
                } else {
                    (store.nnf_negated(kept[i]), kept[j])
                };
                if self.implies(store, a, b) == Some(true) {
                    return if conj { ff } else { tt };
                }
            }
        }
        if conj {
            store.and(kept)
        } else {
            store.or(kept)
        }
    }
}

/// Rewrites `f` (in negation normal form) with containment checks; the
/// result is equivalent to `f`.
pub fn simplify(store: &mut Store, f: FormulaId, translator: Translator) -> FormulaId {
    let mut checker = Checker {
        translator,
        cache: FxHashMap::default(),
        checks: 0,
    };
    let g = store.map_bottom_up(f, |s, node, kids| checker.rewrite(s, node, kids));
    // A tautology: its negation has no model.
    let tt = store.tt();
    if g != tt && checker.implies(store, tt, g) == Some(true) {
        return tt;
    }
    g
}
