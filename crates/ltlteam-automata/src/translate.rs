//! The LTL-to-Büchi translator, of the LTL2BA family (Gastin and Oddoux):
//! formula, then very weak alternating automaton (VWAA), then transition-
//! based generalized Büchi automaton (GBA), then state-based Büchi automaton,
//! each step simplified, and the result reduced by simulation
//! ([`crate::reduce`]).
//!
//! The VWAA's states are the temporal subformulas of the formula in negation
//! normal form; a transition is a cube and a set of states (a conjunction).
//! A GBA state is such a set, and its transitions are the products of its
//! members' transitions. Transition sets are pruned by dominance after every
//! product, which is what keeps the families that make LTL2BA slow (θn)
//! small here.

use crate::buchi::{Buchi, Edge, State, StateId};
use crate::cube::{Cube, MAX_ATOMS};
use crate::error::{TranslateError, MAX_GBA_STATES, MAX_TRANSITIONS};
use crate::reduce;
use crate::tgba::{Tgba, TgbaEdge};
use ltlteam_ltl::{AtomId, FormulaId, Node, Store};
use rustc_hash::FxHashMap;
use std::rc::Rc;

/// Options of the translator.
#[derive(Clone, Copy, Debug)]
pub struct Translator {
    simplify: bool,
    reduce: bool,
    containment: bool,
}

impl Default for Translator {
    fn default() -> Self {
        Translator {
            simplify: true,
            reduce: true,
            containment: true,
        }
    }
}

type Set = Vec<u32>;
/// VWAA transitions: a label, the states to go to, and the untils that the
/// transition fulfils (their acceptance bits).
type Trans = Vec<(Cube, Set, u64)>;

impl Translator {
    /// A translator with all simplifications on.
    pub fn new() -> Translator {
        Translator::default()
    }

    /// Whether to simplify the formula first (default on).
    pub fn simplify_formula(mut self, yes: bool) -> Translator {
        self.simplify = yes;
        self
    }

    /// Whether to simplify with language-containment checks, each an
    /// emptiness check of a generalized automaton, at most
    /// 10 per formula (default on; needs
    /// `simplify_formula`).
    pub fn containment_checks(mut self, yes: bool) -> Translator {
        self.containment = yes;
        self
    }

    /// Whether to reduce the automaton by simulation (default on).
    pub fn reduce_automaton(mut self, yes: bool) -> Translator {
        self.reduce = yes;
        self
    }

    /// Translates `f` into a transition-based generalized Büchi automaton
    /// that accepts exactly the words that satisfy it: the automaton before
    /// degeneralization, reduced by direct simulation, with the states that
    /// cannot reach an accepting cycle and the acceptance sets that every
    /// accepting cycle visits anyway removed; or, when it has fewer
    /// states, that automaton with the successors that read one letter
    /// with the same marks merged.
    pub fn translate_tgba(&self, store: &Store, f: FormulaId) -> Result<Tgba, TranslateError> {
        let Generalized { mut gba, names, .. } = self.generalized(store, f)?;
        if !self.reduce {
            return Ok(gba.to_tgba(names));
        }
        gba.simulation_reduce();
        let (reduced, rel) = gba
            .to_tgba(names)
            .reduce_within(u64::MAX)
            .expect("an unbounded budget is never spent");
        Ok(rel
            .and_then(|rel| smaller_merged(&reduced, &rel))
            .unwrap_or(reduced))
    }

    /// The generalized automaton of `f` and its atoms' names.
    fn generalized(&self, store: &Store, f: FormulaId) -> Result<Generalized, TranslateError> {
        // Work on a canonical copy: the result must not depend on what else
        // the caller's store holds.
        let (mut fresh, f) = store.canonical_copy(f);
        let store = &mut fresh;
        let g = if self.simplify {
            let g = store.simplify(f);
            if self.containment {
                // The checks translate small formulas: without checks of
                // their own, and without reduction (only emptiness matters).
                let checker = Translator {
                    simplify: true,
                    reduce: false,
                    containment: false,
                };
                let h = crate::containment::simplify(store, g, checker);
                if h == g {
                    g
                } else {
                    store.simplify(h)
                }
            } else {
                g
            }
        } else {
            store.nnf(f)
        };
        let atoms = atoms_in_order(store, f);
        if atoms.len() > MAX_ATOMS {
            return Err(TranslateError::TooManyAtoms(atoms.len()));
        }
        let names: Vec<String> = atoms
            .iter()
            .map(|&a| store.atom_name(a).to_owned())
            .collect();
        let atom_index: FxHashMap<AtomId, usize> =
            atoms.iter().enumerate().map(|(i, &a)| (a, i)).collect();
        let mut vwaa = Vwaa {
            store,
            atom_index,
            state_of: FxHashMap::default(),
            formulas: Vec::new(),
            until_bit: Vec::new(),
            bits: 0,
            memo: FxHashMap::default(),
            implied: Vec::new(),
            overflow: false,
        };
        let init = vwaa.dnf(g);
        if vwaa.bits > 64 {
            return Err(TranslateError::TooManyEventualities(vwaa.bits));
        }
        let gba = Gba::build(&mut vwaa, init);
        if crate::stop::stopped() {
            return Err(TranslateError::Stopped);
        }
        let gba = gba?;
        if vwaa.overflow {
            return Err(TranslateError::TooLarge);
        }
        drop(vwaa);
        Ok(Generalized {
            gba,
            names,
            store: fresh,
            formula: g,
        })
    }

    /// Whether some word satisfies `f`, decided on its generalized automaton
    /// (no degeneralization, no reduction); `None` when it cannot be built.
    pub(crate) fn satisfiable(&self, store: &Store, f: FormulaId) -> Option<bool> {
        let Generalized { gba, .. } = self.generalized(store, f).ok()?;
        Some(!gba.is_empty())
    }

    /// Translates `f` into a Büchi automaton that accepts exactly the words
    /// that satisfy it. The atoms are listed in order of first occurrence.
    /// A conjunction of many `G F a` whose translation grows too large is
    /// built as the rest's automaton times a counter ([`crate::fairness`]).
    pub fn translate(&self, store: &Store, f: FormulaId) -> Result<Buchi, TranslateError> {
        match self.translate_direct(store, f) {
            Err(TranslateError::TooLarge) => {
                let (mut copy, g) = store.canonical_copy(f);
                let Some((fair, rest)) = crate::fairness::split(&copy, g) else {
                    return Err(TranslateError::TooLarge);
                };
                let rest = copy.and(rest);
                let rest = self.translate(&copy, rest)?;
                let ba = crate::fairness::with_counter(&rest, &fair)?;
                if crate::stop::stopped() {
                    return Err(TranslateError::Stopped);
                }
                Ok(ba)
            }
            other => other,
        }
    }

    /// [`Translator::translate`] without the fallback for large fairness
    /// conjunctions.
    fn translate_direct(&self, store: &Store, f: FormulaId) -> Result<Buchi, TranslateError> {
        let Generalized {
            gba,
            names,
            store: mut formulas,
            formula,
        } = self.generalized(store, f)?;
        if !self.reduce {
            return Ok(reduce::trim(gba.degeneralize(names)));
        }
        // (Direct simulation on the generalized automaton here would save
        // 10 states of 7,157 on random1000 for a fifth more time; the
        // transition-based pipeline below does most of it for small ones.)
        // Two pipelines: the generalized automaton as built, and its
        // transition-based reduction (one initial state, backward
        // simulation); the smaller result wins (the first on ties).
        // The second only for small automata, where it is cheap.
        let reduced = (gba.trans.len() <= MAX_PIPELINE_STATES)
            .then(|| gba.to_tgba(names.clone()).reduce_within(PIPELINE_BUDGET))
            .flatten();
        // A third: the reduced automaton with the successors that read one
        // letter with the same marks merged, when that makes it smaller.
        let merged = reduced
            .as_ref()
            .and_then(|(r, rel)| smaller_merged(r, rel.as_ref()?))
            .map(|m| Gba::from_tgba(&m));
        let reduced = reduced.map(|(t, _)| Gba::from_tgba(&t));
        let size = |b: &Buchi| (b.state_count(), b.edge_count());
        // The smallest few degeneralizations of each pipeline are reduced,
        // each automaton once (the first on ties, so the output depends
        // only on the formula).
        let mut tried: Vec<Buchi> = Vec::new();
        let mut best: Option<Buchi> = None;
        if crate::stop::stopped() {
            return Err(TranslateError::Stopped);
        }
        for mut g in std::iter::once(gba).chain(reduced).chain(merged) {
            if crate::stop::poll() {
                return Err(TranslateError::Stopped);
            }
            let mut candidates = g.degeneralizations(&names);
            // Stable: among equal sizes the earlier order comes first.
            candidates.sort_by_key(size);
            for ba in candidates.into_iter().take(REDUCED_ORDERS) {
                if tried.contains(&ba) {
                    continue;
                }
                tried.push(ba.clone());
                let ba = reduce::reduce(ba);
                if best.as_ref().is_none_or(|b| size(&ba) < size(b)) {
                    best = Some(ba);
                }
            }
        }
        let best = best.expect("at least one order");
        let mut negation = crate::negation::Negation::default();
        let best = crate::initial_loop::improve(best, &mut formulas, formula, &mut negation);
        let best = deterministic_if_smaller(best, &mut formulas, formula, &mut negation);
        // A stop during the later steps may have cut their checks short:
        // the automaton is then not trusted.
        if crate::stop::stopped() {
            return Err(TranslateError::Stopped);
        }
        Ok(best)
    }
}

/// The reduced automaton `r` (with its direct simulation `rel`) with the
/// successors that read one letter with the same marks merged, reduced
/// again, when that has fewer states than `r`.
fn smaller_merged(r: &Tgba, rel: &crate::tgba::Relation) -> Option<Tgba> {
    let m = crate::mark_subsets::merge_by_marks(r, rel)?;
    if m.state_count() >= r.state_count() {
        return None;
    }
    let m = m.reduce();
    (m.state_count() < r.state_count()).then_some(m)
}

/// `ba` (for `f`), or the minimal weak deterministic automaton of its
/// language when that is an obligation, has fewer states and passes the
/// equivalence check.
fn deterministic_if_smaller(
    ba: Buchi,
    store: &mut Store,
    f: FormulaId,
    negation: &mut crate::negation::Negation,
) -> Buchi {
    if ba.state_count() <= 1 || store.size(f) > MAX_CHECKED_FORMULA {
        return ba;
    }
    let Some(w) = crate::wdba::minimize(&ba) else {
        return ba;
    };
    let size = |b: &Buchi| (b.state_count(), b.edge_count());
    if size(&w) >= size(&ba) {
        return ba;
    }
    let Some((positive, negated)) = negation.on_common_atoms(store, f, &ba) else {
        return ba;
    };
    let Some(candidate) = w.with_atoms(&positive.atoms) else {
        return ba;
    };
    if crate::wdba::equivalent(&candidate, &positive, &negated) {
        w
    } else {
        ba
    }
}

/// Formulas up to this size get the checks that translate their negation.
const MAX_CHECKED_FORMULA: usize = 200;

/// The generalized automaton of a formula, with the store and the
/// simplified formula it was built from.
struct Generalized {
    gba: Gba,
    names: Vec<String>,
    store: Store,
    formula: FormulaId,
}

/// Up to this many generalized states, the transition-based pipelines are
/// tried ...
const MAX_PIPELINE_STATES: usize = 1000;
/// ... as long as their reduction takes at most this many transition
/// checks (a work budget, not a clock, so the output stays deterministic).
const PIPELINE_BUDGET: u64 = 4_000_000;
/// Up to this many acceptance sets, every degeneralization order is tried.
const MAX_ORDERED_BITS: usize = 4;
/// ... and only for generalized automata up to this size.
const MAX_ORDERED_STATES: usize = 64;
/// How many of the smallest degeneralized automata are reduced.
const REDUCED_ORDERS: usize = 4;

/// All orders of `items`, the given order first.
fn permutations(items: &[u32]) -> Vec<Vec<u32>> {
    if items.len() <= 1 {
        return vec![items.to_vec()];
    }
    let mut out = Vec::new();
    for i in 0..items.len() {
        let mut rest = items.to_vec();
        let first = rest.remove(i);
        for mut tail in permutations(&rest) {
            tail.insert(0, first);
            out.push(tail);
        }
    }
    out
}

/// Translates with the default options.
pub fn translate(store: &Store, f: FormulaId) -> Result<Buchi, TranslateError> {
    Translator::new().translate(store, f)
}

fn atoms_in_order(store: &Store, f: FormulaId) -> Vec<AtomId> {
    let mut out = Vec::new();
    let mut seen = rustc_hash::FxHashSet::default();
    let mut visited = rustc_hash::FxHashSet::default();
    let mut stack = vec![f];
    while let Some(g) = stack.pop() {
        if !visited.insert(g) {
            continue;
        }
        let node = store.node(g);
        if let Node::Atom(a) = node {
            if seen.insert(*a) {
                out.push(*a);
            }
        }
        let mut kids = Vec::new();
        node.for_each_child(|c| kids.push(c));
        stack.extend(kids.into_iter().rev());
    }
    out
}

struct Vwaa<'s> {
    store: &'s Store,
    atom_index: FxHashMap<AtomId, usize>,
    state_of: FxHashMap<FormulaId, u32>,
    formulas: Vec<FormulaId>,
    /// For every state, its acceptance bit if it is an until (`U`, `F`, or
    /// `G F`, which is tracked as one state with its own bit).
    until_bit: Vec<Option<u32>>,
    bits: usize,
    memo: FxHashMap<FormulaId, Rc<Trans>>,
    /// Syntactic implication between states, cached densely (it is asked
    /// for every pair of every product's target sets): `implied[a][b]` is
    /// 0 when not known yet, 1 when a does not imply b, 2 when it does.
    implied: Vec<Vec<u8>>,
    /// Set when a product passed [`MAX_TRANSITIONS`]; the translation then
    /// fails with [`TranslateError::TooLarge`].
    overflow: bool,
}

fn union_sets(a: &Set, b: &Set) -> Set {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                out.push(a[i]);
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

fn is_subset(small: &Set, big: &Set) -> bool {
    let mut j = 0;
    for &x in small {
        while j < big.len() && big[j] < x {
            j += 1;
        }
        if j == big.len() || big[j] != x {
            return false;
        }
        j += 1;
    }
    true
}

/// Removes duplicates and every transition that another one dominates:
/// weaker label, fewer obligations, and at least the same marks.
fn prune(mut t: Trans) -> Trans {
    t.sort_unstable_by(|a, b| {
        (a.1.len(), a.0.literals(), !a.2.count_ones(), &a.1, a.0, a.2).cmp(&(
            b.1.len(),
            b.0.literals(),
            !b.2.count_ones(),
            &b.1,
            b.0,
            b.2,
        ))
    });
    t.dedup();
    let mut kept: Vec<(Cube, Set, u64)> = Vec::with_capacity(t.len());
    for (c, e, a) in t {
        if crate::stop::poll() {
            break;
        }
        let dominated = kept
            .iter()
            .any(|(d, f, b)| c.implies(*d) && is_subset(f, &e) && a & !b == 0);
        if !dominated {
            kept.push((c, e, a));
        }
    }
    kept
}

impl Vwaa<'_> {
    fn state(&mut self, f: FormulaId) -> u32 {
        if let Some(&s) = self.state_of.get(&f) {
            return s;
        }
        let s = self.formulas.len() as u32;
        self.formulas.push(f);
        let until = matches!(self.store.node(f), Node::Until(..) | Node::Finally(_))
            || self.infinitely_often(f).is_some();
        self.until_bit.push(until.then(|| {
            self.bits += 1;
            (self.bits - 1) as u32
        }));
        self.state_of.insert(f, s);
        s
    }

    /// The formula as a disjunction of conjunctions of states.
    fn dnf(&mut self, f: FormulaId) -> Vec<Set> {
        let mut sets = match self.store.node(f) {
            Node::True => vec![Vec::new()],
            Node::False => Vec::new(),
            Node::And(xs) => {
                let mut acc = vec![Vec::new()];
                for &x in xs.iter() {
                    let d = self.dnf(x);
                    if self.overflow || acc.len().saturating_mul(d.len()) > MAX_TRANSITIONS {
                        self.overflow = true;
                        return Vec::new();
                    }
                    let mut next = Vec::new();
                    for a in &acc {
                        for b in &d {
                            let u = union_sets(a, b);
                            next.push(self.reduce_set(u));
                        }
                    }
                    acc = next;
                }
                acc
            }
            Node::Or(xs) => {
                let mut acc = Vec::new();
                for &x in xs.iter() {
                    acc.extend(self.dnf(x));
                }
                acc
            }
            _ => vec![vec![self.state(f)]],
        };
        sets.sort_unstable_by(|a, b| (a.len(), a).cmp(&(b.len(), b)));
        sets.dedup();
        let mut out: Vec<Set> = Vec::new();
        for s in sets {
            if !out.iter().any(|o| is_subset(o, &s)) {
                out.push(s);
            }
        }
        out
    }

    /// `Some(x)` when `f` is `G F x`.
    fn infinitely_often(&self, f: FormulaId) -> Option<FormulaId> {
        match *self.store.node(f) {
            Node::Globally(g) => match *self.store.node(g) {
                Node::Finally(x) => Some(x),
                _ => None,
            },
            _ => None,
        }
    }

    fn bit(&mut self, f: FormulaId) -> u64 {
        let s = self.state(f);
        self.until_bit[s as usize].map_or(0, |b| 1u64 << b)
    }

    /// Whether state `b` is redundant beside state `a`: both are pure safety
    /// formulas (no `U` or `F` inside) and `a` implies `b`.
    ///
    /// The restriction to safety matters: dropping an eventuality because a
    /// state that keeps spawning it implies it (as `G(F p & F !p)` implies
    /// `F p`) would defer it forever. For safety states a violation is a
    /// finite bad prefix, which the implying state also has, so nothing is
    /// lost.
    fn state_implies(&mut self, a: u32, b: u32) -> bool {
        let (ai, bi) = (a as usize, b as usize);
        if let Some(&known) = self.implied.get(ai).and_then(|row| row.get(bi)) {
            if known != 0 {
                return known == 2;
            }
        }
        let (fa, fb) = (self.formulas[a as usize], self.formulas[b as usize]);
        let safety = |f: FormulaId| {
            self.store
                .subformulas(f)
                .into_iter()
                .all(|g| !matches!(self.store.node(g), Node::Until(..) | Node::Finally(_)))
        };
        let r = safety(fa) && safety(fb) && self.store.syntactically_implies(fa, fb);
        if self.implied.len() <= ai {
            self.implied.resize_with(ai + 1, Vec::new);
        }
        let row = &mut self.implied[ai];
        if row.len() <= bi {
            row.resize(bi + 1, 0);
        }
        row[bi] = if r { 2 } else { 1 };
        r
    }

    /// Drops every member of a conjunction of states that another member
    /// implies: the conjunction keeps its language and the GBA gets fewer
    /// states.
    fn reduce_set(&mut self, set: Set) -> Set {
        if set.len() < 2 {
            return set;
        }
        let mut keep = vec![true; set.len()];
        for i in 0..set.len() {
            for j in 0..set.len() {
                if i != j && keep[j] && self.state_implies(set[j], set[i]) {
                    keep[i] = false;
                    break;
                }
            }
        }
        set.into_iter()
            .zip(keep)
            .filter(|p| p.1)
            .map(|p| p.0)
            .collect()
    }

    /// The product of two transition sets, pruned by dominance.
    fn product(&mut self, a: &Trans, b: &Trans) -> Trans {
        if crate::stop::poll() {
            self.overflow = true;
        }
        if self.overflow || a.len().saturating_mul(b.len()) > MAX_TRANSITIONS {
            self.overflow = true;
            return Vec::new();
        }
        let mut out = Vec::with_capacity(a.len() * b.len());
        for (c, e, m) in a {
            for (d, f, n) in b {
                if let Some(cd) = c.and(*d) {
                    let set = self.reduce_set(union_sets(e, f));
                    out.push((cd, set, m | n));
                }
            }
        }
        prune(out)
    }

    /// `t` with the bit `mark` added to every transition.
    fn marked(t: &Trans, mark: u64) -> Trans {
        t.iter()
            .map(|(c, e, m)| (*c, e.clone(), m | mark))
            .collect()
    }

    /// The transitions of formula `f` (a state's transitions are those of
    /// its formula).
    fn delta(&mut self, f: FormulaId) -> Rc<Trans> {
        if let Some(t) = self.memo.get(&f) {
            return t.clone();
        }
        let node = self.store.node(f).clone();
        let t: Trans = match node {
            Node::True => vec![(Cube::TRUE, Vec::new(), 0)],
            Node::False => Vec::new(),
            Node::Atom(a) => vec![(Cube::literal(self.atom_index[&a], true), Vec::new(), 0)],
            Node::Not(g) => match *self.store.node(g) {
                Node::Atom(a) => vec![(Cube::literal(self.atom_index[&a], false), Vec::new(), 0)],
                _ => unreachable!("the formula is in negation normal form"),
            },
            Node::And(xs) => {
                let mut acc: Trans = vec![(Cube::TRUE, Vec::new(), 0)];
                for &x in xs.iter() {
                    let d = self.delta(x);
                    acc = self.product(&acc, &d);
                }
                acc
            }
            Node::Or(xs) => {
                let mut acc = Vec::new();
                for &x in xs.iter() {
                    acc.extend(self.delta(x).iter().cloned());
                }
                prune(acc)
            }
            Node::Next(g) => self
                .dnf(g)
                .into_iter()
                .map(|e| (Cube::TRUE, e, 0))
                .collect(),
            Node::Until(a, b) => {
                let me = vec![(Cube::TRUE, vec![self.state(f)], 0)];
                let mark = self.bit(f);
                let da = self.delta(a);
                let mut t = Self::marked(&self.delta(b), mark);
                t.extend(self.product(&da, &me));
                prune(t)
            }
            Node::Finally(b) => {
                let me = (Cube::TRUE, vec![self.state(f)], 0);
                let mark = self.bit(f);
                let mut t = Self::marked(&self.delta(b), mark);
                t.push(me);
                prune(t)
            }
            Node::Globally(b) if self.infinitely_often(f).is_some() => {
                // G F x as one state: it always stays, and it is fulfilled
                // whenever x starts to hold.
                let x = self.infinitely_often(f).expect("checked");
                let _ = b;
                let me = vec![(Cube::TRUE, vec![self.state(f)], 0)];
                let mark = self.bit(f);
                let dx = Self::marked(&self.delta(x), mark);
                let mut t = self.product(&dx, &me);
                t.extend(me);
                prune(t)
            }
            Node::Release(a, b) => {
                let me = (Cube::TRUE, vec![self.state(f)], 0);
                let mut stay = self.delta(a).to_vec();
                stay.push(me);
                let db = self.delta(b);
                let stay = prune(stay);
                self.product(&db, &stay)
            }
            Node::Globally(b) => {
                let me = vec![(Cube::TRUE, vec![self.state(f)], 0)];
                let db = self.delta(b);
                self.product(&db, &me)
            }
            Node::Implies(..)
            | Node::Equiv(..)
            | Node::Xor(..)
            | Node::WeakUntil(..)
            | Node::StrongRelease(..) => unreachable!("the formula is in negation normal form"),
        };
        let t = Rc::new(t);
        self.memo.insert(f, t.clone());
        t
    }

    fn state_delta(&mut self, s: u32) -> Rc<Trans> {
        let f = self.formulas[s as usize];
        self.delta(f)
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
struct GTrans {
    cube: Cube,
    target: u32,
    acc: u64,
}

struct Gba {
    /// Transitions of every state.
    trans: Vec<Vec<GTrans>>,
    initial: Vec<u32>,
    /// The acceptance bits in use.
    bits: Vec<u32>,
}

/// How one strongly connected component of the GBA is degeneralized.
struct SccLevels {
    /// The acceptance bits that matter inside the component, in order; `None`
    /// when no cycle of the component can be accepting.
    bits: Option<Vec<u32>>,
}

impl Gba {
    fn build(vwaa: &mut Vwaa<'_>, init: Vec<Set>) -> Result<Gba, TranslateError> {
        let mut index: FxHashMap<Set, u32> = FxHashMap::default();
        let mut sets: Vec<Set> = Vec::new();
        let mut intern = |s: Set, sets: &mut Vec<Set>| -> u32 {
            if let Some(&i) = index.get(&s) {
                return i;
            }
            let i = sets.len() as u32;
            index.insert(s.clone(), i);
            sets.push(s);
            i
        };
        let initial: Vec<u32> = init.into_iter().map(|s| intern(s, &mut sets)).collect();
        let mut trans: Vec<Vec<GTrans>> = Vec::new();
        let mut prefixes: FxHashMap<Vec<u32>, Rc<Trans>> = FxHashMap::default();
        let mut i = 0;
        while i < sets.len() {
            if vwaa.overflow || sets.len() > MAX_GBA_STATES {
                return Err(TranslateError::TooLarge);
            }
            let e = sets[i].clone();
            // The product of the members' transitions. Each transition
            // carries the untils it fulfils: with them, dominance can prune
            // during the product without losing a transition that fulfils
            // an until.
            // States share prefixes of their (sorted) member lists, so the
            // products of prefixes are kept and reused.
            let mut start = e.len();
            while start > 0 && !prefixes.contains_key(&e[..start]) {
                start -= 1;
            }
            let mut t: Rc<Trans> = if start == 0 {
                Rc::new(vec![(Cube::TRUE, Vec::new(), 0)])
            } else {
                prefixes[&e[..start]].clone()
            };
            for k in start..e.len() {
                if t.is_empty() {
                    break;
                }
                let d = vwaa.state_delta(e[k]);
                t = Rc::new(vwaa.product(&t, &d));
                if k + 1 < e.len() {
                    prefixes.insert(e[..=k].to_vec(), t.clone());
                }
            }
            let t: Trans = Rc::unwrap_or_clone(t);
            if vwaa.bits > 64 {
                return Err(TranslateError::TooManyEventualities(vwaa.bits));
            }
            // Acceptance: the bit of until u is set unless u stays pending
            // without its own factor having fulfilled it.
            let mut kept: Vec<(Cube, Set, u64)> = t
                .into_iter()
                .map(|(cube, target, done)| {
                    let pending = target
                        .iter()
                        .filter_map(|&q| vwaa.until_bit[q as usize])
                        .fold(0u64, |m, b| m | 1 << b);
                    (cube, target, !(pending & !done))
                })
                .collect();
            // One transition per label and target, with the union of marks.
            kept.sort_unstable_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
            let mut merged: Vec<(Cube, Set, u64)> = Vec::with_capacity(kept.len());
            for (c, e2, a) in kept {
                match merged.last_mut() {
                    Some(last) if last.0 == c && last.1 == e2 => last.2 |= a,
                    _ => merged.push((c, e2, a)),
                }
            }
            let kept = prune(merged);
            let mut out: Vec<GTrans> = kept
                .into_iter()
                .map(|(cube, target, acc)| GTrans {
                    cube,
                    target: intern(target, &mut sets),
                    acc,
                })
                .collect();
            out.sort_unstable();
            trans.push(out);
            i += 1;
        }
        let mut gba = Gba {
            trans,
            initial,
            bits: (0..vwaa.bits as u32).collect(),
        };
        gba.merge_equal_states();
        Ok(gba)
    }

    /// The direct simulation preorder of the generalized automaton:
    /// `sim[p][q]` when q answers every transition of p with transitions
    /// whose labels cover it, that carry at least its acceptance marks, and
    /// that lead to states simulating its target.
    fn direct_simulation(&self) -> Vec<Vec<bool>> {
        let n = self.trans.len();
        let mut sim = vec![vec![true; n]; n];
        let mut changed = true;
        while changed {
            changed = false;
            for p in 0..n {
                for q in 0..n {
                    if p == q || !sim[p][q] {
                        continue;
                    }
                    let ok = self.trans[p].iter().all(|t| {
                        let st = &sim[t.target as usize];
                        let answers = |u: &&GTrans| t.acc & !u.acc == 0 && st[u.target as usize];
                        let qt = &self.trans[q];
                        qt.iter().filter(answers).any(|u| t.cube.implies(u.cube)) || {
                            let cubes: Vec<Cube> =
                                qt.iter().filter(answers).map(|u| u.cube).collect();
                            crate::cube::covered(t.cube, &cubes)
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

    /// Merges states that simulate each other and drops transitions to
    /// strictly simulated states where a transition of the same state with
    /// a weaker label and at least the same marks leads to a simulating one
    /// (and likewise among the initial states), then merges identical
    /// states. Quotients by direct simulation that respects acceptance
    /// marks keep the language of generalized Büchi automata.
    fn simulation_reduce(&mut self) {
        let n = self.trans.len();
        if n > reduce::MAX_SIMULATED_STATES {
            return;
        }
        let sim = self.direct_simulation();
        let mut class = vec![u32::MAX; n];
        let mut reps: Vec<usize> = Vec::new();
        for p in 0..n {
            if class[p] != u32::MAX {
                continue;
            }
            let c = reps.len() as u32;
            reps.push(p);
            for q in p..n {
                if class[q] == u32::MAX && sim[p][q] && sim[q][p] {
                    class[q] = c;
                }
            }
        }
        let below = |a: u32, b: u32| {
            let (a, b) = (reps[a as usize], reps[b as usize]);
            sim[a][b] && !sim[b][a]
        };
        let trans: Vec<Vec<GTrans>> = reps
            .iter()
            .map(|&p| {
                let mut ts: Vec<GTrans> = self.trans[p]
                    .iter()
                    .map(|t| GTrans {
                        cube: t.cube,
                        target: class[t.target as usize],
                        acc: t.acc,
                    })
                    .collect();
                ts.sort_unstable();
                ts.dedup();
                let keep: Vec<bool> = ts
                    .iter()
                    .map(|t| {
                        !ts.iter().any(|u| {
                            t.cube.implies(u.cube)
                                && t.acc & !u.acc == 0
                                && below(t.target, u.target)
                        })
                    })
                    .collect();
                let mut k = keep.iter();
                ts.retain(|_| *k.next().expect("one flag per transition"));
                ts
            })
            .collect();
        let mut initial: Vec<u32> = self.initial.iter().map(|&i| class[i as usize]).collect();
        initial.sort_unstable();
        initial.dedup();
        let all = initial.clone();
        initial.retain(|&i| !all.iter().any(|&j| below(i, j)));
        self.trans = trans;
        self.initial = initial;
        self.merge_equal_states();
    }

    /// Degeneralizes and reduces. The order in which degeneralization waits
    /// for the acceptance sets changes the result's size: with few sets,
    /// every order is tried, and the smallest reduced result kept (the
    /// first on ties, so the result is fixed). Reduction costs far more
    /// than degeneralization, so only the smallest degeneralized automata
    /// are reduced, identical ones once.
    /// The degeneralized automata (trimmed, without repeats) for every
    /// order of the acceptance sets when there are few sets and states,
    /// else for the order as built.
    fn degeneralizations(&mut self, names: &[String]) -> Vec<Buchi> {
        let orders =
            if self.bits.len() <= MAX_ORDERED_BITS && self.trans.len() <= MAX_ORDERED_STATES {
                permutations(&self.bits)
            } else {
                vec![self.bits.clone()]
            };
        let mut candidates: Vec<Buchi> = Vec::new();
        for order in orders {
            self.bits = order;
            let ba = reduce::trim(self.degeneralize(names.to_vec()));
            if !candidates.contains(&ba) {
                candidates.push(ba);
            }
        }
        candidates
    }

    /// Every state's targets, labels ignored.
    fn successors(&self) -> Vec<Vec<u32>> {
        self.trans
            .iter()
            .map(|ts| ts.iter().map(|t| t.target).collect())
            .collect()
    }

    /// Whether no run is accepting: no reachable component has an inner
    /// transition in every acceptance set in use.
    fn is_empty(&self) -> bool {
        let sccs = crate::scc::tarjan(&self.successors(), &self.initial);
        let all: u64 = self.bits.iter().fold(0, |m, &b| m | 1 << b);
        let mut seen = vec![0u64; sccs.count as usize];
        let mut inner = vec![false; sccs.count as usize];
        for (v, ts) in self.trans.iter().enumerate() {
            let c = sccs.component[v];
            if c == u32::MAX {
                continue;
            }
            for t in ts.iter().filter(|t| sccs.component[t.target as usize] == c) {
                seen[c as usize] |= t.acc;
                inner[c as usize] = true;
            }
        }
        !(0..sccs.count as usize).any(|c| inner[c] && seen[c] & all == all)
    }

    /// A generalized automaton with the states, transitions and acceptance
    /// sets of `a`.
    fn from_tgba(a: &Tgba) -> Gba {
        Gba {
            trans: a
                .states
                .iter()
                .map(|es| {
                    let mut ts: Vec<GTrans> = es
                        .iter()
                        .map(|e| GTrans {
                            cube: e.label,
                            target: e.target,
                            acc: e.marks,
                        })
                        .collect();
                    ts.sort_unstable();
                    ts
                })
                .collect(),
            initial: a.initial.clone(),
            bits: (0..a.sets).collect(),
        }
    }

    /// The automaton as a [`Tgba`] (acceptance sets numbered in the order
    /// of [`Gba::bits`]), trimmed, with marks kept only where they matter
    /// (see [`Tgba::clean_marks`]).
    fn to_tgba(&self, atoms: Vec<String>) -> Tgba {
        let remap = |acc: u64| -> u64 {
            self.bits
                .iter()
                .enumerate()
                .filter(|(_, &b)| acc >> b & 1 == 1)
                .fold(0, |m, (i, _)| m | 1 << i)
        };
        let states = self
            .trans
            .iter()
            .map(|ts| {
                ts.iter()
                    .map(|t| TgbaEdge {
                        label: t.cube,
                        target: t.target,
                        marks: remap(t.acc),
                    })
                    .collect()
            })
            .collect();
        Tgba {
            atoms,
            states,
            initial: self.initial.clone(),
            sets: self.bits.len() as u32,
        }
        .trim()
        .clean_marks()
    }

    /// Merges states whose outgoing transitions are identical, until none
    /// are left.
    fn merge_equal_states(&mut self) {
        let n = self.trans.len();
        let mut alive = vec![true; n];
        loop {
            let mut index: FxHashMap<Vec<GTrans>, u32> = FxHashMap::default();
            let mut rep: Vec<u32> = (0..n as u32).collect();
            let mut changed = false;
            for (v, ts) in self.trans.iter().enumerate() {
                if !alive[v] {
                    continue;
                }
                let r = *index.entry(ts.clone()).or_insert(v as u32);
                if r != v as u32 {
                    rep[v] = r;
                    alive[v] = false;
                    changed = true;
                }
            }
            if !changed {
                return;
            }
            for ts in &mut self.trans {
                for t in ts.iter_mut() {
                    t.target = rep[t.target as usize];
                }
                ts.sort_unstable();
                ts.dedup();
            }
            for i in &mut self.initial {
                *i = rep[*i as usize];
            }
            self.initial.sort_unstable();
            self.initial.dedup();
        }
    }

    /// Degeneralization with a level counter, component by component.
    ///
    /// Levels only matter on cycles, so each strongly connected component
    /// counts only the acceptance bits that some but not all of its inner
    /// transitions carry; a component whose inner transitions together miss
    /// a bit can never accept and gets a single, non-accepting level; and a
    /// run entering a component starts at level 0. Any choice of levels on
    /// entering a component is sound, since a run crosses components only
    /// finitely often.
    fn degeneralize(&self, atoms: Vec<String>) -> Buchi {
        let sccs = crate::scc::tarjan(&self.successors(), &self.initial);
        let mut union = vec![0u64; sccs.count as usize];
        let mut inter = vec![!0u64; sccs.count as usize];
        let mut inner = vec![false; sccs.count as usize];
        for (v, ts) in self.trans.iter().enumerate() {
            let c = sccs.component[v];
            if c == u32::MAX {
                continue;
            }
            for t in ts {
                if sccs.component[t.target as usize] == c {
                    union[c as usize] |= t.acc;
                    inter[c as usize] &= t.acc;
                    inner[c as usize] = true;
                }
            }
        }
        let all: u64 = self.bits.iter().fold(0, |m, &b| m | 1 << b);
        let levels: Vec<SccLevels> = (0..sccs.count as usize)
            .map(|c| SccLevels {
                bits: (inner[c] && union[c] & all == all).then(|| {
                    self.bits
                        .iter()
                        .copied()
                        .filter(|&b| inter[c] >> b & 1 == 0)
                        .collect()
                }),
            })
            .collect();
        let comp = |g: u32| sccs.component[g as usize] as usize;
        // The marks that every transition into a state from inside its
        // component carries count as seen on any arrival there (a cycle
        // through the state sees them anyway).
        let n = self.trans.len();
        let mut common_in = vec![!0u64; n];
        for (v, ts) in self.trans.iter().enumerate() {
            if sccs.component[v] == u32::MAX {
                continue;
            }
            for t in ts {
                if comp(t.target) == comp(v as u32) {
                    common_in[t.target as usize] &= t.acc;
                }
            }
        }
        let pulled: Vec<u64> = common_in
            .iter()
            .map(|&m| if m == !0 { 0 } else { m })
            .collect();
        // The level reached by a transition from (g, level) to target h.
        let step = |g: u32, level: usize, t: &GTrans| -> usize {
            let c = comp(t.target);
            let Some(bits) = &levels[c].bits else {
                return 0;
            };
            let k = bits.len();
            let crossing = g == u32::MAX || comp(g) != c;
            let (mut i, acc) = if crossing {
                (0, t.acc | pulled[t.target as usize])
            } else {
                let from = if level == k { 0 } else { level };
                (from, t.acc | pulled[t.target as usize])
            };
            while i < k && acc >> bits[i] & 1 == 1 {
                i += 1;
            }
            i
        };
        let accepting = |g: u32, level: usize| match &levels[comp(g)].bits {
            Some(bits) => level == bits.len(),
            None => false,
        };
        let mut index: FxHashMap<(u32, usize), u32> = FxHashMap::default();
        let mut keys: Vec<(u32, usize)> = Vec::new();
        let mut intern = |key: (u32, usize), keys: &mut Vec<(u32, usize)>| -> u32 {
            *index.entry(key).or_insert_with(|| {
                keys.push(key);
                keys.len() as u32
            })
        };
        // State 0 is a fresh initial state with the union of the initial
        // GBA states' transitions.
        let mut states: Vec<State> = vec![State::default()];
        let mut init_edges = Vec::new();
        for &g in &self.initial {
            for t in &self.trans[g as usize] {
                let id = intern((t.target, step(u32::MAX, 0, t)), &mut keys);
                init_edges.push(Edge {
                    label: t.cube,
                    target: StateId(id),
                });
            }
        }
        init_edges.sort_unstable();
        init_edges.dedup();
        states[0].edges = init_edges;
        let mut next = 0;
        while next < keys.len() {
            let (g, level) = keys[next];
            let mut edges = Vec::new();
            for t in &self.trans[g as usize] {
                let id = intern((t.target, step(g, level, t)), &mut keys);
                edges.push(Edge {
                    label: t.cube,
                    target: StateId(id),
                });
            }
            edges.sort_unstable();
            edges.dedup();
            states.push(State {
                accepting: accepting(g, level),
                edges,
            });
            next += 1;
        }
        Buchi {
            atoms,
            states,
            initial: StateId(0),
        }
    }
}
