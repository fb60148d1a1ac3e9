//! Merging the successors that read the same letter with the same marks.
//!
//! A state of the result is a set of states of the generalized automaton
//! (read as their disjunction); on a letter, the transitions of its members
//! are grouped by their acceptance marks, and each group leads to the set
//! of its targets. This is the effect of a tableau translation whose
//! states are formulas, where the branches of a disjunction that read the
//! same letter and promise the same eventualities lead to one successor
//! formula; it often gives fewer states once the usual reductions ran.
//!
//! The language is kept: a run of the merged automaton with marks `M₀ M₁ …`
//! passes through sets whose members each have a predecessor in the set
//! before with exactly those marks, so by König's lemma one run of the
//! original automaton has the same marks; conversely every run of the
//! original is shadowed member by member. A member directly simulated by
//! another member of its set is dropped (the simulating one answers each
//! of its moves with at least its marks, so the shadowing survives).

use crate::cube::{Cube, Letters};
use crate::tgba::{Tgba, TgbaEdge};
use rustc_hash::FxHashMap;

/// Up to this many states (sets are `u128`).
const MAX_INPUT_STATES: usize = 128;
/// Labels over at most this many atoms (letters are enumerated).
const MAX_LETTER_ATOMS: u32 = 6;
/// The construction gives up past this many sets ...
const MAX_SETS: usize = 200;
/// ... or this many times the input's states.
const MAX_GROWTH: usize = 3;

/// The merged automaton of `a` (whose direct simulation with marks is
/// `rel`), or `None` when `a` is too large, has nothing to merge, or the
/// construction grows past its budget.
pub fn merge_by_marks(a: &Tgba, rel: &[Vec<bool>]) -> Option<Tgba> {
    let n = a.states.len();
    if n > MAX_INPUT_STATES || n == 0 {
        return None;
    }
    let used = a
        .states
        .iter()
        .flatten()
        .fold(0u64, |m, e| m | e.label.pos | e.label.neg);
    // Nothing to merge when no two transitions of a state with the same
    // marks share a letter.
    let overlapping = a.states.iter().any(|es| {
        es.iter().enumerate().any(|(i, e)| {
            es[i + 1..]
                .iter()
                .any(|f| f.marks == e.marks && e.label.and(f.label).is_some())
        })
    });
    if !overlapping {
        return None;
    }
    let letters = Letters::over(used, MAX_LETTER_ATOMS)?;
    let prune = |set: u128| -> u128 {
        let mut out = set;
        for p in 0..n {
            if set >> p & 1 == 0 {
                continue;
            }
            let dominated =
                (0..n).any(|q| q != p && out >> q & 1 == 1 && rel[p][q] && (!rel[q][p] || q < p));
            if dominated {
                out &= !(1 << p);
            }
        }
        out
    };
    let start = prune(a.initial.iter().fold(0u128, |m, &i| m | 1 << i));
    let mut sets = vec![start];
    let mut index: FxHashMap<u128, u32> = FxHashMap::default();
    index.insert(start, 0);
    // Per set: (target set, marks) and the letters that lead there.
    let mut moves: Vec<Vec<(u32, u64, Vec<bool>)>> = Vec::new();
    let budget = MAX_SETS.min(MAX_GROWTH * n);
    let mut i = 0;
    while i < sets.len() {
        if sets.len() > budget {
            return None;
        }
        let set = sets[i];
        let mut out: Vec<(u32, u64, Vec<bool>)> = Vec::new();
        for (l, &letter) in letters.full.iter().enumerate() {
            let mut groups: Vec<(u64, u128)> = Vec::new();
            let mut rest = set;
            while rest != 0 {
                let p = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                for e in a.states[p].iter().filter(|e| e.label.matches(letter)) {
                    match groups.iter_mut().find(|g| g.0 == e.marks) {
                        Some(g) => g.1 |= 1 << e.target,
                        None => groups.push((e.marks, 1 << e.target)),
                    }
                }
            }
            for (marks, targets) in groups {
                let target = prune(targets);
                let id = *index.entry(target).or_insert_with(|| {
                    sets.push(target);
                    (sets.len() - 1) as u32
                });
                match out.iter_mut().find(|m| m.0 == id && m.1 == marks) {
                    Some(m) => m.2[l] = true,
                    None => {
                        let mut chosen = vec![false; letters.full.len()];
                        chosen[l] = true;
                        out.push((id, marks, chosen));
                    }
                }
            }
        }
        moves.push(out);
        i += 1;
    }
    let states = moves
        .into_iter()
        .map(|out| {
            let mut edges = Vec::new();
            for (target, marks, chosen) in out {
                let mut cubes: Vec<Cube> = Vec::new();
                letters.cover(&chosen, &mut cubes);
                edges.extend(cubes.into_iter().map(|label| TgbaEdge {
                    label,
                    target,
                    marks,
                }));
            }
            edges.sort_unstable();
            edges
        })
        .collect();
    Some(Tgba {
        atoms: a.atoms.clone(),
        states,
        initial: vec![0],
        sets: a.sets,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Translator;
    use ltlteam_ltl::{parse, Store};

    /// Every lasso with a prefix and a cycle of up to two letters.
    fn lassos(atoms: usize) -> Vec<(Vec<u64>, Vec<u64>)> {
        let letters: Vec<u64> = (0..1u64 << atoms).collect();
        let mut words: Vec<Vec<u64>> = vec![vec![]];
        for len in 1..=2 {
            let mut next = Vec::new();
            for w in words.iter().filter(|w| w.len() == len - 1) {
                for &l in &letters {
                    let mut v = w.clone();
                    v.push(l);
                    next.push(v);
                }
            }
            words.extend(next);
        }
        let mut out = Vec::new();
        for p in &words {
            for c in words.iter().filter(|c| !c.is_empty()) {
                out.push((p.clone(), c.clone()));
            }
        }
        out
    }

    #[test]
    fn merging_keeps_the_language() {
        let mut merged_any = false;
        for text in [
            "F((Fb & Xe) | (G!b & X!e))",
            "(X!d & (d U Ge)) | (Xd & (!d R F!e))",
            "X((e & ((b W Gd) M XXFa)) | (!e & ((!b M F!d) W XXG!a)))",
            "(Fa & (Xe | (!e R (!b & Fb)))) | (G!a & X!e & (e U (b | G!b)))",
            "GF(a | e | G(XFc | (F!d & F(!c | (c & Fa)))))",
        ] {
            let mut store = Store::new();
            let f = parse(&mut store, text).unwrap();
            let t = Translator::new().translate_tgba(&store, f).unwrap();
            let mut unbounded = u64::MAX;
            let rel = t.simulation_within(true, &mut unbounded).unwrap();
            let Some(m) = merge_by_marks(&t, &rel) else {
                continue;
            };
            merged_any = true;
            for (p, c) in lassos(t.atoms.len().min(3)) {
                assert_eq!(
                    t.accepts_lasso(&p, &c),
                    m.accepts_lasso(&p, &c),
                    "{text}: {p:?} {c:?}"
                );
            }
        }
        assert!(merged_any, "no formula had transitions to merge");
    }
}
