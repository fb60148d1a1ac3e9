//! Negation normal form.
//!
//! The result uses only `true`, `false`, atoms, negated atoms, `&`, `|`, `X`,
//! `F`, `G`, `U` and `R`: `->`, `<->` and `xor` are expanded, `W` and `M` are
//! rewritten (`a W b = b R (a | b)`, `a M b = b U (a & b)`), and negations are
//! pushed down to the atoms.

use crate::formula::{FormulaId, Node, Store};
use rustc_hash::FxHashMap;

impl Store {
    /// The negation normal form of `f`.
    pub fn nnf(&mut self, f: FormulaId) -> FormulaId {
        self.nnf_both(f).0
    }

    /// The negation normal form of `!f`.
    pub fn nnf_negated(&mut self, f: FormulaId) -> FormulaId {
        self.nnf_both(f).1
    }

    /// Both polarities of `f` in negation normal form, computed bottom-up
    /// without recursion.
    fn nnf_both(&mut self, root: FormulaId) -> (FormulaId, FormulaId) {
        let mut memo: FxHashMap<FormulaId, (FormulaId, FormulaId)> = FxHashMap::default();
        for f in self.subformulas(root) {
            let node = self.node(f).clone();
            let get = |g: FormulaId| memo[&g];
            let pair = match node {
                Node::True => (self.tt(), self.ff()),
                Node::False => (self.ff(), self.tt()),
                Node::Atom(_) => (f, self.not(f)),
                Node::Not(a) => {
                    let (p, n) = get(a);
                    (n, p)
                }
                Node::Next(a) => {
                    let (p, n) = get(a);
                    (self.next(p), self.next(n))
                }
                Node::Finally(a) => {
                    let (p, n) = get(a);
                    (self.finally(p), self.globally(n))
                }
                Node::Globally(a) => {
                    let (p, n) = get(a);
                    (self.globally(p), self.finally(n))
                }
                Node::And(xs) | Node::Or(xs) => {
                    let conj = matches!(self.node(f), Node::And(_));
                    let ps: Vec<_> = xs.iter().map(|&x| get(x).0).collect();
                    let ns: Vec<_> = xs.iter().map(|&x| get(x).1).collect();
                    if conj {
                        (self.and(ps), self.or(ns))
                    } else {
                        (self.or(ps), self.and(ns))
                    }
                }
                Node::Implies(a, b) => {
                    let ((_, an), (bp, bn)) = (get(a), get(b));
                    let ap = get(a).0;
                    (self.or2(an, bp), self.and2(ap, bn))
                }
                Node::Equiv(a, b) | Node::Xor(a, b) => {
                    let ((ap, an), (bp, bn)) = (get(a), get(b));
                    let same_l = self.and2(ap, bp);
                    let same_r = self.and2(an, bn);
                    let same = self.or2(same_l, same_r);
                    let diff_l = self.and2(ap, bn);
                    let diff_r = self.and2(an, bp);
                    let diff = self.or2(diff_l, diff_r);
                    if matches!(self.node(f), Node::Equiv(..)) {
                        (same, diff)
                    } else {
                        (diff, same)
                    }
                }
                Node::Until(a, b) => {
                    let ((ap, an), (bp, bn)) = (get(a), get(b));
                    (self.until(ap, bp), self.release(an, bn))
                }
                Node::Release(a, b) => {
                    let ((ap, an), (bp, bn)) = (get(a), get(b));
                    (self.release(ap, bp), self.until(an, bn))
                }
                Node::WeakUntil(a, b) => {
                    // a W b = b R (a | b);  !(a W b) = !b U (!a & !b)
                    let ((ap, an), (bp, bn)) = (get(a), get(b));
                    let either = self.or2(ap, bp);
                    let neither = self.and2(an, bn);
                    (self.release(bp, either), self.until(bn, neither))
                }
                Node::StrongRelease(a, b) => {
                    // a M b = b U (a & b);  !(a M b) = !b R (!a | !b)
                    let ((ap, an), (bp, bn)) = (get(a), get(b));
                    let both = self.and2(ap, bp);
                    let not_both = self.or2(an, bn);
                    (self.until(bp, both), self.release(bn, not_both))
                }
            };
            memo.insert(f, pair);
        }
        memo[&root]
    }

    /// Whether `f` is in negation normal form as [`Store::nnf`] produces it.
    pub fn is_nnf(&self, f: FormulaId) -> bool {
        self.subformulas(f).into_iter().all(|g| match self.node(g) {
            Node::Not(a) => matches!(self.node(*a), Node::Atom(_)),
            Node::Implies(..)
            | Node::Equiv(..)
            | Node::Xor(..)
            | Node::WeakUntil(..)
            | Node::StrongRelease(..) => false,
            _ => true,
        })
    }
}
