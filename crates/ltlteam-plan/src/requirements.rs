//! What the automaton still demands: for a state, the sets of atoms that
//! must each be made true at some later step on the way to acceptance.
//!
//! A path of the automaton demands the positive literals of its edges. Of
//! all paths of a given shape only the minimal demand sets matter (an
//! antichain under inclusion), and these depend on the automaton alone, so
//! they are computed once; the search then bounds the cost of meeting a set
//! from a configuration ([`crate::heuristic`]).
//!
//! Three shapes are needed:
//! - a lasso from `q`: a path `q ->* c` and then a cycle `c ->+ c` that
//!   visits an accepting state ([`Requirements::lasso`]);
//! - the rest of a cycle that has not yet been accepting: `q ->+ c` through
//!   an accepting state ([`Requirements::cycle_open`]);
//! - the rest of a cycle that has: `q ->* c` ([`Requirements::cycle_closing`]).
//!
//! When the automaton is too large for this, every shape demands the empty
//! set, which bounds nothing but stays sound.

use ltlteam_automata::Buchi;

/// Minimal demand sets (bitsets of atoms), sorted.
pub type Antichain = Vec<u64>;

/// The demand sets of an automaton.
pub struct Requirements {
    states: usize,
    lasso: Vec<Antichain>,
    cycle_open: Vec<Antichain>,
    cycle_closing: Vec<Antichain>,
    /// Whether the sets were computed (rather than all taken as empty).
    pub exact: bool,
}

/// Adds `m` to the antichain unless a subset is there; drops supersets.
/// Returns whether it was added.
fn insert(chain: &mut Antichain, m: u64) -> bool {
    if chain.iter().any(|&x| x & !m == 0) {
        return false;
    }
    chain.retain(|&x| m & !x != 0);
    let at = chain.partition_point(|&x| x < m);
    chain.insert(at, m);
    true
}

/// Work allowed before the computation gives up (antichain insertions).
const BUDGET: usize = 4_000_000;

/// Paths from one source: for every (state, seen accepting), the minimal
/// demand sets of paths that reach it.
fn reach(ba: &Buchi, source: usize, seen0: bool, budget: &mut usize) -> Option<Vec<Antichain>> {
    let n = ba.states.len();
    let mut sets: Vec<Antichain> = vec![Vec::new(); 2 * n];
    let slot = |q: usize, seen: bool| 2 * q + usize::from(seen);
    let mut work = vec![(source, seen0, 0u64)];
    sets[slot(source, seen0)].push(0);
    while let Some((q, seen, m)) = work.pop() {
        // A set dropped since it was queued is dominated: skip it.
        if sets[slot(q, seen)].binary_search(&m).is_err() {
            continue;
        }
        for e in &ba.states[q].edges {
            let t = e.target.index();
            let s = seen || ba.states[t].accepting;
            let m2 = m | e.label.pos;
            *budget = budget.checked_sub(1)?;
            if insert(&mut sets[slot(t, s)], m2) {
                work.push((t, s, m2));
            }
        }
    }
    Some(sets)
}

fn minimal(sets: impl IntoIterator<Item = u64>) -> Antichain {
    let mut chain = Vec::new();
    for m in sets {
        insert(&mut chain, m);
    }
    chain
}

impl Requirements {
    /// The demand sets of `ba`.
    pub fn new(ba: &Buchi) -> Requirements {
        let n = ba.states.len();
        Self::compute(ba).unwrap_or_else(|| Requirements {
            states: n,
            lasso: vec![vec![0]; n],
            cycle_open: vec![vec![0]; n * n],
            cycle_closing: vec![vec![0]; n * n],
            exact: false,
        })
    }

    fn compute(ba: &Buchi) -> Option<Requirements> {
        let n = ba.states.len();
        if n > 512 {
            return None;
        }
        let mut budget = BUDGET;
        // plain[q][2c + seen]: paths q ->* c (zero edges allowed).
        let mut plain = Vec::with_capacity(n);
        // from_seen[d][c]: paths d ->* c visiting an accepting state,
        // counting d itself.
        let mut from_seen = Vec::with_capacity(n);
        for q in 0..n {
            let r = reach(ba, q, ba.states[q].accepting, &mut budget)?;
            let closing: Vec<Antichain> = (0..n)
                .map(|c| minimal(r[2 * c].iter().chain(&r[2 * c + 1]).copied()))
                .collect();
            let seen: Vec<Antichain> = (0..n).map(|c| r[2 * c + 1].clone()).collect();
            plain.push(closing);
            from_seen.push(seen);
        }
        // cycle_open[q][c]: an edge q -> d, then d ->* c seen accepting.
        let mut cycle_open = vec![Vec::new(); n * n];
        for q in 0..n {
            for e in &ba.states[q].edges {
                let d = e.target.index();
                for c in 0..n {
                    for &m in &from_seen[d][c] {
                        budget = budget.checked_sub(1)?;
                        insert(&mut cycle_open[q * n + c], m | e.label.pos);
                    }
                }
            }
        }
        let mut lasso = vec![Vec::new(); n];
        for q in 0..n {
            for c in 0..n {
                for &s in &plain[q][c] {
                    for &l in &cycle_open[c * n + c] {
                        budget = budget.checked_sub(1)?;
                        insert(&mut lasso[q], s | l);
                    }
                }
            }
        }
        let cycle_closing = plain.into_iter().flatten().collect();
        Some(Requirements {
            states: n,
            lasso,
            cycle_open,
            cycle_closing,
            exact: true,
        })
    }

    /// Demand sets of a lasso from `q`; empty when no lasso is accepting.
    pub fn lasso(&self, q: u32) -> &[u64] {
        &self.lasso[q as usize]
    }

    /// Demand sets of a path `q ->+ c` through an accepting state.
    pub fn cycle_open(&self, q: u32, c: u32) -> &[u64] {
        &self.cycle_open[q as usize * self.states + c as usize]
    }

    /// Demand sets of a path `q ->* c`.
    pub fn cycle_closing(&self, q: u32, c: u32) -> &[u64] {
        &self.cycle_closing[q as usize * self.states + c as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_automata::Translator;
    use ltlteam_ltl::Store;

    fn automaton(text: &str) -> Buchi {
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, text).unwrap();
        Translator::new().translate(&store, f).unwrap()
    }

    fn bit(ba: &Buchi, atom: &str) -> u64 {
        1 << ba.atoms.iter().position(|a| a == atom).unwrap()
    }

    #[test]
    fn antichains_keep_only_minimal_sets() {
        let mut c = Vec::new();
        assert!(insert(&mut c, 0b110));
        assert!(insert(&mut c, 0b011));
        assert!(!insert(&mut c, 0b111));
        assert!(insert(&mut c, 0b010));
        assert_eq!(c, vec![0b010]);
    }

    #[test]
    fn surveillance_demands_every_region_in_a_lasso() {
        let ba = automaton("G F a & G F b & G F c");
        let r = Requirements::new(&ba);
        assert!(r.exact);
        let all = bit(&ba, "a") | bit(&ba, "b") | bit(&ba, "c");
        assert_eq!(r.lasso(ba.initial.0), &[all]);
    }

    #[test]
    fn a_sequence_demands_its_goals() {
        let ba = automaton("F (a & F (b & F c))");
        let r = Requirements::new(&ba);
        let all = bit(&ba, "a") | bit(&ba, "b") | bit(&ba, "c");
        assert_eq!(r.lasso(ba.initial.0), &[all]);
    }

    #[test]
    fn an_unsatisfiable_task_has_no_lasso() {
        let ba = automaton("G a & F !a");
        let r = Requirements::new(&ba);
        assert!(ba.states.is_empty() || r.lasso(ba.initial.0).is_empty());
    }

    #[test]
    fn disjunctions_give_alternatives() {
        let ba = automaton("F a | F b");
        let r = Requirements::new(&ba);
        let mut expected = [bit(&ba, "a"), bit(&ba, "b")];
        expected.sort();
        assert_eq!(r.lasso(ba.initial.0), &expected[..]);
    }
}
