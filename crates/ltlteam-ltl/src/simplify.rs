//! Simplification of formulas in negation normal form.
//!
//! The rules are the classic ones of LTL2BA's rewriting and Spot's basic
//! rules: constant folding, idempotence, absorption through syntactic
//! implication (in the style of Somenzi and Bloem), merging of like temporal
//! operators under `&` and `|`, and the rules for purely eventual and purely
//! universal formulas (`F e = e`, `G u = u`, `F(a & s) = F a & s`, ...).
//! Every rule preserves the language; the property tests check it against
//! the direct semantics.

use crate::formula::{FormulaId, Node, Store};
use rustc_hash::FxHashMap;

/// Conjunctions and disjunctions wider than this are not checked pair by
/// pair (clashes, absorption).
const PAIRWISE_WIDTH: usize = 256;

/// Caches of the syntactic classes and of syntactic implication.
#[derive(Default)]
struct Oracle {
    implies: FxHashMap<(FormulaId, FormulaId), bool>,
}

impl Store {
    /// Whether `f` is purely eventual: `f` is equivalent to `F f` by syntax.
    pub fn is_eventual(&self, f: FormulaId) -> bool {
        match self.node(f) {
            Node::True | Node::False => true,
            Node::Finally(_) => true,
            Node::Until(a, _) => matches!(self.node(*a), Node::True),
            Node::Globally(a) | Node::Next(a) => self.is_eventual(*a),
            Node::And(xs) | Node::Or(xs) => xs.iter().all(|&x| self.is_eventual(x)),
            _ => false,
        }
    }

    /// Whether `f` is purely universal: `f` is equivalent to `G f` by syntax.
    pub fn is_universal(&self, f: FormulaId) -> bool {
        match self.node(f) {
            Node::True | Node::False => true,
            Node::Globally(_) => true,
            Node::Release(a, _) => matches!(self.node(*a), Node::False),
            Node::Finally(a) | Node::Next(a) => self.is_universal(*a),
            Node::And(xs) | Node::Or(xs) => xs.iter().all(|&x| self.is_universal(x)),
            _ => false,
        }
    }

    /// Whether `f` is both purely eventual and purely universal, so that
    /// `X f = F f = G f = f`.
    pub fn is_suspendable(&self, f: FormulaId) -> bool {
        self.is_eventual(f) && self.is_universal(f)
    }

    /// Whether `a` implies `b` by the syntactic rules (sound, not complete).
    /// Both must be in negation normal form.
    pub fn syntactically_implies(&self, a: FormulaId, b: FormulaId) -> bool {
        self.implies_cached(&mut Oracle::default(), a, b)
    }

    fn implies_cached(&self, o: &mut Oracle, a: FormulaId, b: FormulaId) -> bool {
        if a == b {
            return true;
        }
        if let Some(&r) = o.implies.get(&(a, b)) {
            return r;
        }
        // Assume false while computing, which also stops any cycle.
        o.implies.insert((a, b), false);
        let r = self.implies_rules(o, a, b);
        o.implies.insert((a, b), r);
        r
    }

    fn implies_rules(&self, o: &mut Oracle, a: FormulaId, b: FormulaId) -> bool {
        let (na, nb) = (self.node(a), self.node(b));
        if matches!(nb, Node::True) || matches!(na, Node::False) {
            return true;
        }
        // Decompose the left side's disjunctions and the right side's
        // conjunctions first: both are exact.
        if let Node::Or(xs) = na {
            return xs.clone().iter().all(|&x| self.implies_cached(o, x, b));
        }
        if let Node::And(ys) = nb {
            return ys.clone().iter().all(|&y| self.implies_cached(o, a, y));
        }
        if let Node::And(xs) = na {
            if xs.clone().iter().any(|&x| self.implies_cached(o, x, b)) {
                return true;
            }
        }
        if let Node::Or(ys) = nb {
            if ys.clone().iter().any(|&y| self.implies_cached(o, a, y)) {
                return true;
            }
        }
        match (na.clone(), nb.clone()) {
            (Node::Next(x), Node::Next(y)) if self.implies_cached(o, x, y) => return true,
            (Node::Finally(x), Node::Finally(y)) if self.implies_cached(o, x, y) => return true,
            (Node::Globally(x), Node::Globally(y)) if self.implies_cached(o, x, y) => return true,
            (Node::Until(x1, y1), Node::Until(x2, y2))
                if self.implies_cached(o, x1, x2) && self.implies_cached(o, y1, y2) =>
            {
                return true
            }
            (Node::Release(x1, y1), Node::Release(x2, y2))
                if self.implies_cached(o, x1, x2) && self.implies_cached(o, y1, y2) =>
            {
                return true
            }
            (Node::Globally(x), Node::Release(_, y)) if self.implies_cached(o, x, y) => {
                return true
            }
            (Node::Until(_, y), Node::Finally(z)) if self.implies_cached(o, y, z) => return true,
            // F G x implies G F y when x implies y.
            (Node::Finally(fx), Node::Globally(gy)) => {
                if let (Node::Globally(x), Node::Finally(y)) =
                    (self.node(fx).clone(), self.node(gy).clone())
                {
                    if self.implies_cached(o, x, y) {
                        return true;
                    }
                }
            }
            _ => {}
        }
        // Right side weaker than something that holds now.
        match nb.clone() {
            Node::Finally(y) | Node::Until(_, y) if self.implies_cached(o, a, y) => return true,
            Node::Release(x, y) if self.implies_cached(o, a, x) && self.implies_cached(o, a, y) => {
                return true
            }
            _ => {}
        }
        // Left side stronger than something it forces now.
        match na.clone() {
            Node::Globally(x) if self.implies_cached(o, x, b) => true,
            Node::Release(_, y) if self.implies_cached(o, y, b) => true,
            Node::Until(x, y) => self.implies_cached(o, x, b) && self.implies_cached(o, y, b),
            _ => false,
        }
    }

    /// Negation normal form, then simplification.
    pub fn simplify(&mut self, f: FormulaId) -> FormulaId {
        let mut current = self.nnf(f);
        // Each pass is bottom-up; a second pass catches rules enabled by the
        // first. Stop when nothing changes.
        for _ in 0..4 {
            let mut oracle = Oracle::default();
            let next = self.map_bottom_up(current, |s, node, kids| {
                s.simplify_node(&mut oracle, node, kids)
            });
            if next == current {
                break;
            }
            current = next;
        }
        current
    }

    fn simplify_node(&mut self, o: &mut Oracle, node: &Node, kids: &[FormulaId]) -> FormulaId {
        match node {
            Node::Next(_) => self.simplify_next(kids[0]),
            Node::Finally(_) => self.simplify_finally(o, kids[0]),
            Node::Globally(_) => self.simplify_globally(o, kids[0]),
            Node::Until(..) => self.simplify_until(o, kids[0], kids[1]),
            Node::Release(..) => self.simplify_release(o, kids[0], kids[1]),
            Node::And(_) => self.simplify_nary(o, true, kids.to_vec()),
            Node::Or(_) => self.simplify_nary(o, false, kids.to_vec()),
            _ => self.rebuild(node, kids),
        }
    }

    fn simplify_next(&mut self, a: FormulaId) -> FormulaId {
        match self.node(a) {
            Node::True | Node::False => a,
            _ if self.is_suspendable(a) => a,
            _ => self.next(a),
        }
    }

    fn simplify_finally(&mut self, o: &mut Oracle, a: FormulaId) -> FormulaId {
        if self.is_eventual(a) {
            return a;
        }
        match self.node(a).clone() {
            // F(x U y) = F y
            Node::Until(_, y) => self.simplify_finally(o, y),
            // F X x = X F x
            Node::Next(x) => {
                let fx = self.simplify_finally(o, x);
                self.simplify_next(fx)
            }
            // F(x | y) = F x | F y is left alone: one F is smaller.
            // F(x & s) = F x & s for suspendable s.
            Node::And(xs) => {
                let (sus, rest): (Vec<_>, Vec<_>) =
                    xs.iter().partition(|&&x| self.is_suspendable(x));
                if sus.is_empty() {
                    return self.finally(a);
                }
                let r = self.and(rest);
                let mut parts = sus;
                parts.push(self.simplify_finally(o, r));
                self.simplify_nary(o, true, parts)
            }
            Node::Or(xs) => {
                let (sus, rest): (Vec<_>, Vec<_>) = xs.iter().partition(|&&x| self.is_eventual(x));
                if sus.is_empty() {
                    return self.finally(a);
                }
                let r = self.or(rest);
                let mut parts = sus;
                parts.push(self.simplify_finally(o, r));
                self.simplify_nary(o, false, parts)
            }
            _ => self.finally(a),
        }
    }

    fn simplify_globally(&mut self, o: &mut Oracle, a: FormulaId) -> FormulaId {
        if self.is_universal(a) {
            return a;
        }
        match self.node(a).clone() {
            // G(x R y) = G y
            Node::Release(_, y) => self.simplify_globally(o, y),
            // G F(x & e) = G F x & G F e for purely eventual e: e holds
            // infinitely often, so (being eventual) always.
            Node::Finally(inner) => {
                let Node::And(xs) = self.node(inner).clone() else {
                    return self.globally(a);
                };
                let (ev, rest): (Vec<_>, Vec<_>) = xs.iter().partition(|&&x| self.is_eventual(x));
                if ev.is_empty() {
                    return self.globally(a);
                }
                let mut parts = Vec::new();
                for e in ev {
                    let fe = self.simplify_finally(o, e);
                    parts.push(self.simplify_globally(o, fe));
                }
                let r = self.and(rest);
                let fr = self.simplify_finally(o, r);
                parts.push(self.simplify_globally(o, fr));
                self.simplify_nary(o, true, parts)
            }
            Node::Next(x) => {
                let gx = self.simplify_globally(o, x);
                self.simplify_next(gx)
            }
            Node::Or(xs) => {
                let (sus, rest): (Vec<_>, Vec<_>) =
                    xs.iter().partition(|&&x| self.is_suspendable(x));
                if sus.is_empty() {
                    return self.globally(a);
                }
                let r = self.or(rest);
                let mut parts = sus;
                parts.push(self.simplify_globally(o, r));
                self.simplify_nary(o, false, parts)
            }
            Node::And(xs) => {
                // G(x & y) = G x & G y: split off the conjuncts whose G is
                // suspendable (such as G X F z = G F z), and the X ones
                // (G X z = X G z, so the automaton tracks one pending copy
                // instead of one per step); the rest stay under one G.
                let mut parts = Vec::new();
                let mut rest = Vec::new();
                for &x in xs.iter() {
                    if self.is_universal(x) {
                        parts.push(x);
                        continue;
                    }
                    let gx = match self.node(x) {
                        Node::Next(_) | Node::Finally(_) => Some(self.simplify_globally(o, x)),
                        _ => None,
                    };
                    match gx {
                        Some(g)
                            if self.is_suspendable(g) || matches!(self.node(x), Node::Next(_)) =>
                        {
                            parts.push(g)
                        }
                        _ => rest.push(x),
                    }
                }
                if parts.is_empty() {
                    return self.globally(a);
                }
                let r = self.and(rest);
                parts.push(self.simplify_globally(o, r));
                self.simplify_nary(o, true, parts)
            }
            _ => self.globally(a),
        }
    }

    fn simplify_until(&mut self, o: &mut Oracle, a: FormulaId, b: FormulaId) -> FormulaId {
        match (self.node(a), self.node(b)) {
            (_, Node::True | Node::False) => return b,
            (Node::False, _) => return b,
            (Node::True, _) => return self.simplify_finally(o, b),
            _ => {}
        }
        if self.is_eventual(b) || self.implies_cached(o, a, b) {
            return b;
        }
        if let (Node::Next(x), Node::Next(y)) = (self.node(a).clone(), self.node(b).clone()) {
            let u = self.simplify_until(o, x, y);
            return self.next(u);
        }
        // x U G x = G x, and x U (y | G x) = x W y (written y R (x | y)).
        if matches!(self.node(b), Node::Globally(g) if *g == a) {
            return b;
        }
        if let Node::Or(ds) = self.node(b).clone() {
            if let Some(i) = ds
                .iter()
                .position(|&d| matches!(self.node(d), Node::Globally(g) if *g == a))
            {
                let mut rest = ds.to_vec();
                rest.remove(i);
                let y = self.or(rest);
                let y = self.simplify_nary_if(o, false, y);
                let either = self.or2(a, y);
                let either = self.simplify_nary_if(o, false, either);
                return self.simplify_release(o, y, either);
            }
        }
        self.until(a, b)
    }

    fn simplify_release(&mut self, o: &mut Oracle, a: FormulaId, b: FormulaId) -> FormulaId {
        match (self.node(a), self.node(b)) {
            (_, Node::True | Node::False) => return b,
            (Node::True, _) => return b,
            (Node::False, _) => return self.simplify_globally(o, b),
            _ => {}
        }
        if self.is_universal(b) || self.implies_cached(o, b, a) {
            return b;
        }
        if let (Node::Next(x), Node::Next(y)) = (self.node(a).clone(), self.node(b).clone()) {
            let r = self.simplify_release(o, x, y);
            return self.next(r);
        }
        // x R F x = F x, and x R (y & F x) = x M y (written y U (x & y)).
        if matches!(self.node(b), Node::Finally(g) if *g == a) {
            return b;
        }
        if let Node::And(cs) = self.node(b).clone() {
            if let Some(i) = cs
                .iter()
                .position(|&c| matches!(self.node(c), Node::Finally(g) if *g == a))
            {
                let mut rest = cs.to_vec();
                rest.remove(i);
                let y = self.and(rest);
                let y = self.simplify_nary_if(o, true, y);
                let both = self.and2(a, y);
                let both = self.simplify_nary_if(o, true, both);
                return self.simplify_until(o, y, both);
            }
        }
        self.release(a, b)
    }

    fn simplify_nary(&mut self, o: &mut Oracle, conj: bool, parts: Vec<FormulaId>) -> FormulaId {
        let parts = if conj {
            self.drop_known_conjuncts(parts)
        } else {
            parts
        };
        let f = if conj {
            self.and(parts)
        } else {
            self.or(parts)
        };
        let xs: Vec<FormulaId> = match self.node(f) {
            Node::And(xs) if conj => xs.to_vec(),
            Node::Or(xs) if !conj => xs.to_vec(),
            _ => return f,
        };
        // x | y is true when !x implies y; x & y is false when x implies !y.
        // Both this and absorption compare every pair: past a width they
        // are left out (the result is still equivalent, only less small),
        // so that a task of thousands of parts simplifies in linear time.
        if xs.len() > PAIRWISE_WIDTH {
            let xs = self.fold_weak_and_strong(o, conj, xs);
            let xs = self.fold_first_occurrence(o, conj, xs);
            return if conj { self.and(xs) } else { self.or(xs) };
        }
        let negs: Vec<FormulaId> = xs.iter().map(|&x| self.nnf_negated(x)).collect();
        for i in 0..xs.len() {
            for j in 0..xs.len() {
                if i != j {
                    let clash = if conj {
                        self.implies_cached(o, xs[j], negs[i])
                    } else {
                        self.implies_cached(o, negs[i], xs[j])
                    };
                    if clash {
                        return self.constant(!conj);
                    }
                }
            }
        }
        // Absorption: in a conjunction drop what another conjunct implies; in
        // a disjunction drop what implies another disjunct. Ties (mutual
        // implication) keep the first.
        let mut keep = vec![true; xs.len()];
        for i in 0..xs.len() {
            for j in 0..xs.len() {
                if i == j || !keep[j] || !keep[i] {
                    continue;
                }
                let weaker_i = if conj {
                    self.implies_cached(o, xs[j], xs[i])
                } else {
                    self.implies_cached(o, xs[i], xs[j])
                };
                if weaker_i {
                    keep[i] = false;
                }
            }
        }
        let xs: Vec<FormulaId> = xs
            .into_iter()
            .zip(keep)
            .filter(|p| p.1)
            .map(|p| p.0)
            .collect();
        let xs = self.fold_weak_and_strong(o, conj, xs);
        let xs = self.fold_first_occurrence(o, conj, xs);
        // Merge like operators: G x & G y = G(x & y), X x & X y = X(x & y),
        // (x U z) & (y U z) = (x & y) U z, (x R y) & (x R z) = x R (y & z), and
        // the duals for disjunctions.
        let mut merged: Vec<FormulaId> = Vec::new();
        let mut next_kids = Vec::new();
        let mut box_kids = Vec::new(); // G under &, F under |
        let mut gf_kids = Vec::new(); // GF under |
        let mut fg_kids = Vec::new(); // FG under &
        let mut by_right: Vec<(FormulaId, Vec<FormulaId>)> = Vec::new(); // U under &, R under |
        let mut by_left: Vec<(FormulaId, Vec<FormulaId>)> = Vec::new(); // R under &, U under |
        for x in xs {
            match self.node(x).clone() {
                Node::Next(y) => next_kids.push(y),
                Node::Globally(y) if conj && !self.is_eventual(y) => box_kids.push(y),
                Node::Finally(y) if !conj => box_kids.push(y),
                Node::Globally(y) if !conj && matches!(self.node(y), Node::Finally(_)) => {
                    if let Node::Finally(z) = *self.node(y) {
                        gf_kids.push(z);
                    }
                }
                // F G x & F G y = F G (x & y): from some time on, both hold.
                Node::Finally(y) if conj && matches!(self.node(y), Node::Globally(_)) => {
                    if let Node::Globally(z) = *self.node(y) {
                        fg_kids.push(z);
                    }
                }
                Node::Until(l, r) if conj => push_group(&mut by_right, r, l),
                Node::Release(l, r) if !conj => push_group(&mut by_right, r, l),
                Node::Release(l, r) if conj => push_group(&mut by_left, l, r),
                Node::Until(l, r) if !conj => push_group(&mut by_left, l, r),
                _ => merged.push(x),
            }
        }
        let join = |s: &mut Store, v: Vec<FormulaId>| if conj { s.and(v) } else { s.or(v) };
        if !next_kids.is_empty() {
            let inner = join(self, next_kids);
            let inner = self.simplify_nary_if(o, conj, inner);
            merged.push(self.next(inner));
        }
        if !box_kids.is_empty() {
            let inner = join(self, box_kids);
            let inner = self.simplify_nary_if(o, conj, inner);
            merged.push(if conj {
                self.simplify_globally(o, inner)
            } else {
                self.simplify_finally(o, inner)
            });
        }
        if !gf_kids.is_empty() {
            let inner = self.or(gf_kids);
            let inner = self.simplify_nary_if(o, false, inner);
            let f = self.simplify_finally(o, inner);
            merged.push(self.simplify_globally(o, f));
        }
        if fg_kids.len() == 1 {
            let g = self.globally(fg_kids[0]);
            merged.push(self.finally(g));
        } else if !fg_kids.is_empty() {
            let inner = self.and(fg_kids);
            let inner = self.simplify_nary_if(o, true, inner);
            let g = self.simplify_globally(o, inner);
            merged.push(self.simplify_finally(o, g));
        }
        for (r, ls) in by_right {
            let l = join(self, ls);
            let l = self.simplify_nary_if(o, conj, l);
            merged.push(if conj {
                self.simplify_until(o, l, r)
            } else {
                self.simplify_release(o, l, r)
            });
        }
        for (l, rs) in by_left {
            let r = join(self, rs);
            let r = self.simplify_nary_if(o, conj, r);
            merged.push(if conj {
                self.simplify_release(o, l, r)
            } else {
                self.simplify_until(o, l, r)
            });
        }
        let g = join(self, merged);
        if g == f {
            return g;
        }
        // The merges may enable more absorption.
        match self.node(g) {
            Node::And(_) if conj => self.absorb_only(o, true, g),
            Node::Or(_) if !conj => self.absorb_only(o, false, g),
            _ => g,
        }
    }

    /// `(x U y) | G x = x W y`, written `y R (x | y)`, and dually
    /// `(x R y) & F x = x M y`, written `y U (x & y)`: one operator where
    /// there were two.
    fn fold_weak_and_strong(
        &mut self,
        o: &mut Oracle,
        conj: bool,
        mut xs: Vec<FormulaId>,
    ) -> Vec<FormulaId> {
        loop {
            let mut found = None;
            'search: for (i, &a) in xs.iter().enumerate() {
                let x = match (conj, self.node(a)) {
                    (false, Node::Globally(x)) | (true, Node::Finally(x)) => *x,
                    _ => continue,
                };
                for (j, &b) in xs.iter().enumerate() {
                    match (conj, self.node(b)) {
                        (false, Node::Until(l, r)) | (true, Node::Release(l, r)) if *l == x => {
                            found = Some((i, j, x, *r));
                            break 'search;
                        }
                        _ => {}
                    }
                }
            }
            let Some((i, j, x, y)) = found else {
                return xs;
            };
            let folded = self.weak_until_or_strong_release(o, conj, x, y);
            replace_pair(&mut xs, i, j, folded);
        }
    }

    /// `G x | F(!x & e) = x W (!x & e)` for a purely eventual `e` (the
    /// first `!x` may as well be the one: `e` holds there if it holds
    /// later), and dually `F y & G(!y | u) = y M (!y | u)` for a purely
    /// universal `u`.
    fn fold_first_occurrence(
        &mut self,
        o: &mut Oracle,
        conj: bool,
        mut xs: Vec<FormulaId>,
    ) -> Vec<FormulaId> {
        loop {
            let mut found = None;
            'search: for (i, &a) in xs.iter().enumerate() {
                let x = match (conj, self.node(a)) {
                    (false, Node::Globally(x)) | (true, Node::Finally(x)) => *x,
                    _ => continue,
                };
                let not_x = self.nnf_negated(x);
                for (j, &b) in xs.iter().enumerate() {
                    let c = match (conj, self.node(b)) {
                        (false, Node::Finally(c)) | (true, Node::Globally(c)) => *c,
                        _ => continue,
                    };
                    let parts: Vec<FormulaId> = match (conj, self.node(c)) {
                        (false, Node::And(ps)) | (true, Node::Or(ps)) => ps.to_vec(),
                        _ => continue,
                    };
                    let matches = parts.contains(&not_x)
                        && parts.iter().all(|&p| {
                            p == not_x
                                || if conj {
                                    self.is_universal(p)
                                } else {
                                    self.is_eventual(p)
                                }
                        });
                    if matches {
                        found = Some((i, j, x, c));
                        break 'search;
                    }
                }
            }
            let Some((i, j, x, c)) = found else {
                return xs;
            };
            let folded = self.weak_until_or_strong_release(o, conj, x, c);
            replace_pair(&mut xs, i, j, folded);
        }
    }

    /// `x M y` (written `y U (x & y)`) when `strong`, else `x W y`
    /// (written `y R (x | y)`), simplified.
    fn weak_until_or_strong_release(
        &mut self,
        o: &mut Oracle,
        strong: bool,
        x: FormulaId,
        y: FormulaId,
    ) -> FormulaId {
        if strong {
            let both = self.and2(x, y);
            let both = self.simplify_nary_if(o, true, both);
            self.simplify_until(o, y, both)
        } else {
            let either = self.or2(x, y);
            let either = self.simplify_nary_if(o, false, either);
            self.simplify_release(o, y, either)
        }
    }

    /// In `a & (a & c | d)`, `a` is known inside the disjunction, so the
    /// inner `a` can go: `a & (c | d)`.
    fn drop_known_conjuncts(&mut self, parts: Vec<FormulaId>) -> Vec<FormulaId> {
        let mut known: Vec<FormulaId> = Vec::new();
        for &p in &parts {
            match self.node(p) {
                Node::And(xs) => known.extend_from_slice(xs),
                _ => known.push(p),
            }
        }
        known.sort_unstable();
        parts
            .into_iter()
            .map(|p| {
                let Node::Or(ds) = self.node(p).clone() else {
                    return p;
                };
                let mut changed = false;
                let ds: Vec<FormulaId> = ds
                    .iter()
                    .map(|&d| match self.node(d).clone() {
                        Node::And(cs) => {
                            let rest: Vec<FormulaId> = cs
                                .iter()
                                .copied()
                                .filter(|c| known.binary_search(c).is_err())
                                .collect();
                            if rest.len() == cs.len() {
                                d
                            } else {
                                changed = true;
                                self.and(rest)
                            }
                        }
                        _ => d,
                    })
                    .collect();
                if changed {
                    self.or(ds)
                } else {
                    p
                }
            })
            .collect()
    }

    fn simplify_nary_if(&mut self, o: &mut Oracle, conj: bool, f: FormulaId) -> FormulaId {
        match self.node(f) {
            Node::And(xs) if conj => {
                let xs = xs.to_vec();
                self.simplify_nary(o, true, xs)
            }
            Node::Or(xs) if !conj => {
                let xs = xs.to_vec();
                self.simplify_nary(o, false, xs)
            }
            _ => f,
        }
    }

    fn absorb_only(&mut self, o: &mut Oracle, conj: bool, f: FormulaId) -> FormulaId {
        let xs: Vec<FormulaId> = match self.node(f) {
            Node::And(xs) | Node::Or(xs) if xs.len() <= PAIRWISE_WIDTH => xs.to_vec(),
            _ => return f,
        };
        let mut keep = vec![true; xs.len()];
        for i in 0..xs.len() {
            for j in 0..xs.len() {
                if i != j && keep[i] && keep[j] {
                    let weaker_i = if conj {
                        self.implies_cached(o, xs[j], xs[i])
                    } else {
                        self.implies_cached(o, xs[i], xs[j])
                    };
                    if weaker_i {
                        keep[i] = false;
                    }
                }
            }
        }
        let xs: Vec<FormulaId> = xs
            .into_iter()
            .zip(keep)
            .filter(|p| p.1)
            .map(|p| p.0)
            .collect();
        if conj {
            self.and(xs)
        } else {
            self.or(xs)
        }
    }
}

fn push_group(groups: &mut Vec<(FormulaId, Vec<FormulaId>)>, key: FormulaId, value: FormulaId) {
    if let Some(g) = groups.iter_mut().find(|g| g.0 == key) {
        g.1.push(value);
    } else {
        groups.push((key, vec![value]));
    }
}

/// Removes the operands at `i` and `j` and appends `folded` in their place.
fn replace_pair(xs: &mut Vec<FormulaId>, i: usize, j: usize, folded: FormulaId) {
    let (lo, hi) = (i.min(j), i.max(j));
    xs.remove(hi);
    xs.remove(lo);
    xs.push(folded);
}
