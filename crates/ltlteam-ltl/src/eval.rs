//! Direct evaluation of a formula on an ultimately periodic word.
//!
//! This is the oracle the automata and the planner are tested against, so it
//! is kept as plain as possible: one truth vector per subformula over the
//! positions of `prefix · cycle`, computed bottom-up; `U` and `R` are least
//! and greatest fixpoints, which two backward passes over the cycle reach.

use crate::formula::{AtomId, FormulaId, Node, Store};
use rustc_hash::FxHashMap;

/// A letter: the atoms that hold at one position, sorted.
pub type Letter = Vec<AtomId>;

/// An ultimately periodic word `prefix · cycle^ω`. The cycle must not be empty.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LassoWord {
    /// The letters read once.
    pub prefix: Vec<Letter>,
    /// The letters repeated forever.
    pub cycle: Vec<Letter>,
}

impl LassoWord {
    /// A word; letters are sorted here.
    pub fn new(prefix: Vec<Letter>, cycle: Vec<Letter>) -> LassoWord {
        let sort = |mut l: Letter| {
            l.sort_unstable();
            l.dedup();
            l
        };
        LassoWord {
            prefix: prefix.into_iter().map(sort).collect(),
            cycle: cycle.into_iter().map(sort).collect(),
        }
    }

    fn letter(&self, i: usize) -> &Letter {
        if i < self.prefix.len() {
            &self.prefix[i]
        } else {
            &self.cycle[i - self.prefix.len()]
        }
    }
}

impl Store {
    /// Whether `word` satisfies `f` (at its first position).
    ///
    /// # Panics
    /// If the word's cycle is empty.
    pub fn evaluate(&self, f: FormulaId, word: &LassoWord) -> bool {
        self.truth(f, word)[&f][0]
    }

    /// The truth of every subformula of `f` at every position of `word`'s
    /// `prefix · cycle`.
    fn truth(&self, f: FormulaId, word: &LassoWord) -> FxHashMap<FormulaId, Vec<bool>> {
        assert!(
            !word.cycle.is_empty(),
            "a lasso word needs a non-empty cycle"
        );
        let p = word.prefix.len();
        let n = p + word.cycle.len();
        let succ = |i: usize| if i + 1 == n { p } else { i + 1 };
        let mut val: FxHashMap<FormulaId, Vec<bool>> = FxHashMap::default();
        for g in self.subformulas(f) {
            let v: Vec<bool> = match self.node(g) {
                Node::True => vec![true; n],
                Node::False => vec![false; n],
                Node::Atom(a) => (0..n)
                    .map(|i| word.letter(i).binary_search(a).is_ok())
                    .collect(),
                Node::Not(a) => val[a].iter().map(|&x| !x).collect(),
                Node::Next(a) => (0..n).map(|i| val[a][succ(i)]).collect(),
                Node::And(xs) => (0..n).map(|i| xs.iter().all(|x| val[x][i])).collect(),
                Node::Or(xs) => (0..n).map(|i| xs.iter().any(|x| val[x][i])).collect(),
                Node::Implies(a, b) => (0..n).map(|i| !val[a][i] || val[b][i]).collect(),
                Node::Equiv(a, b) => (0..n).map(|i| val[a][i] == val[b][i]).collect(),
                Node::Xor(a, b) => (0..n).map(|i| val[a][i] != val[b][i]).collect(),
                Node::Finally(a) => fixpoint(n, p, false, |_| true, |i| val[a][i]),
                Node::Globally(a) => fixpoint(n, p, true, |i| val[a][i], |_| false),
                Node::Until(a, b) => fixpoint(n, p, false, |i| val[a][i], |i| val[b][i]),
                Node::WeakUntil(a, b) => fixpoint(n, p, true, |i| val[a][i], |i| val[b][i]),
                // a R b = b & (a | X(a R b)): "stay" needs b, "release" needs a & b.
                Node::Release(a, b) => {
                    fixpoint(n, p, true, |i| val[b][i], |i| val[a][i] && val[b][i])
                }
                Node::StrongRelease(a, b) => {
                    fixpoint(n, p, false, |i| val[b][i], |i| val[a][i] && val[b][i])
                }
            };
            val.insert(g, v);
        }
        val
    }

    /// How many repetitions of a block matter to `f`: on `x · w^t · y`,
    /// every subformula holds at the positions of `x` and of `w`'s first
    /// repetition as it does on `x · w^m · y` for every `t, m` at least
    /// this number. (Counted from the block's end: atoms are the same in
    /// every repetition; `X a` settles one repetition after `a`; an until
    /// or release reads its own value one block on through a function
    /// `v ↦ A ∨ (B ∧ v)`, which is idempotent, so it settles two
    /// repetitions after its operands.) A long history of a cycle run many
    /// times over is evaluated with its repetitions capped at this.
    pub fn repeats_that_matter(&self, f: FormulaId) -> usize {
        let mut depth: FxHashMap<FormulaId, usize> = FxHashMap::default();
        for g in self.subformulas(f) {
            let of = |x: &FormulaId| depth[x];
            let d = match self.node(g) {
                Node::True | Node::False | Node::Atom(_) => 0,
                Node::Not(a) => of(a),
                Node::Next(a) => of(a) + 1,
                Node::And(xs) | Node::Or(xs) => xs.iter().map(of).max().unwrap_or(0),
                Node::Implies(a, b) | Node::Equiv(a, b) | Node::Xor(a, b) => of(a).max(of(b)),
                Node::Finally(a) | Node::Globally(a) => of(a) + 2,
                Node::Until(a, b)
                | Node::WeakUntil(a, b)
                | Node::Release(a, b)
                | Node::StrongRelease(a, b) => of(a).max(of(b)) + 2,
            };
            depth.insert(g, d);
        }
        depth[&f] + 2
    }

    /// Why `word` does not satisfy `f`: the innermost subformula that fails
    /// and where, found by following the failure down from the top (the
    /// first false conjunct, the first position where a `G` fails, the
    /// operand of a `X` one position on). `None` when the word satisfies
    /// `f`.
    pub fn explain(&self, f: FormulaId, word: &LassoWord) -> Option<Violation> {
        let val = self.truth(f, word);
        if val[&f][0] {
            return None;
        }
        let p = word.prefix.len();
        let n = p + word.cycle.len();
        let succ = |i: usize| if i + 1 == n { p } else { i + 1 };
        // The positions from `i` on, each once, in the order the word
        // visits them.
        let ahead = |i: usize| -> Vec<usize> {
            let mut out: Vec<usize> = (i..n).collect();
            if i >= p {
                out.extend(p..i);
            }
            out
        };
        let mut within = Vec::new();
        let (mut g, mut i, mut negated) = (f, 0usize, false);
        loop {
            let is = |h: FormulaId, j: usize| val[&h][j] != negated;
            let next = match (self.node(g), negated) {
                (Node::Not(a), _) => Some((*a, i, !negated)),
                (Node::And(xs), false) | (Node::Or(xs), true) => {
                    xs.iter().find(|&&x| !is(x, i)).map(|&x| (x, i, negated))
                }
                (Node::Implies(a, b), false) => Some((*b, i, false)).filter(|_| val[a][i]),
                (Node::Next(a), _) => Some((*a, succ(i), negated)),
                (Node::Globally(a), false) => ahead(i)
                    .into_iter()
                    .find(|&j| !val[a][j])
                    .map(|j| (*a, j, false)),
                (Node::Finally(a), true) => ahead(i)
                    .into_iter()
                    .find(|&j| val[a][j])
                    .map(|j| (*a, j, true)),
                _ => None,
            };
            match next {
                Some((h, j, neg)) => {
                    within.push(g);
                    (g, i, negated) = (h, j, neg);
                }
                None => {
                    return Some(Violation {
                        formula: g,
                        position: i,
                        holds: negated,
                        within,
                    })
                }
            }
        }
    }
}

/// Why a word does not satisfy a formula (see [`Store::explain`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// The innermost subformula found to fail.
    pub formula: FormulaId,
    /// Where: a position of `prefix · cycle`.
    pub position: usize,
    /// Whether it fails by holding (it sits under a negation, as `q4` in
    /// `G !q4`) rather than by not holding.
    pub holds: bool,
    /// The formulas around it, outermost first.
    pub within: Vec<FormulaId>,
}

/// Solves `x[i] = done(i) | (stay(i) & x[succ(i)])` on the lasso, as the
/// least (`greatest == false`) or greatest fixpoint.
fn fixpoint(
    n: usize,
    p: usize,
    greatest: bool,
    stay: impl Fn(usize) -> bool,
    done: impl Fn(usize) -> bool,
) -> Vec<bool> {
    let mut x = vec![greatest; n];
    let succ = |i: usize| if i + 1 == n { p } else { i + 1 };
    for _ in 0..2 {
        for i in (p..n).rev() {
            x[i] = done(i) || (stay(i) && x[succ(i)]);
        }
    }
    for i in (0..p).rev() {
        x[i] = done(i) || (stay(i) && x[i + 1]);
    }
    x
}

impl Store {
    /// Reads a word written as letters like `{a,b} {} {c}`: `prefix` may be
    /// empty, `cycle` must hold at least one letter. Atoms are interned.
    pub fn parse_word(&mut self, prefix: &str, cycle: &str) -> Result<LassoWord, String> {
        let prefix = self.parse_letters(prefix)?;
        let cycle = self.parse_letters(cycle)?;
        if cycle.is_empty() {
            return Err("the cycle of a lasso word needs at least one letter".into());
        }
        Ok(LassoWord::new(prefix, cycle))
    }

    fn parse_letters(&mut self, text: &str) -> Result<Vec<Letter>, String> {
        let mut letters = Vec::new();
        let mut rest = text.trim();
        while !rest.is_empty() {
            let Some(body) = rest.strip_prefix('{') else {
                return Err(format!("expected '{{' at '{rest}'"));
            };
            let Some(end) = body.find('}') else {
                return Err(format!("a letter is not closed with '}}' in '{text}'"));
            };
            let letter = body[..end]
                .split(',')
                .map(str::trim)
                .filter(|a| !a.is_empty())
                .map(|a| self.atom_id(a))
                .collect();
            letters.push(letter);
            rest = body[end + 1..].trim_start();
        }
        Ok(letters)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn explanations_name_the_failing_subformula_and_where() {
        let mut store = Store::new();
        let f = crate::parse(&mut store, "G F a & G !b").unwrap();
        let a = store.atom_id("a");
        let b = store.atom_id("b");
        // a never on the cycle.
        let w = LassoWord::new(vec![vec![a]], vec![vec![], vec![]]);
        let v = store.explain(f, &w).unwrap();
        assert_eq!(store.to_spot(v.formula), "Fa");
        assert_eq!(v.position, 1);
        assert!(!v.holds);
        // b at position 2.
        let w = LassoWord::new(vec![vec![a], vec![]], vec![vec![a, b]]);
        let v = store.explain(f, &w).unwrap();
        assert_eq!(store.to_spot(v.formula), "b");
        assert_eq!(v.position, 2);
        assert!(v.holds);
        // A satisfying word has no explanation.
        let w = LassoWord::new(vec![], vec![vec![a]]);
        assert_eq!(store.explain(f, &w), None);
    }
}
