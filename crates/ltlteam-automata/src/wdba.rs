//! Minimal weak deterministic Büchi automata, for obligation properties.
//!
//! Many tasks (safety, reachability and their Boolean combinations) are
//! obligations: some weak deterministic Büchi automaton (WDBA: every
//! component all accepting or all rejecting) recognises them, and the
//! minimal one is often smaller than any nondeterministic automaton the
//! translation reaches. The construction is the powerset of the Büchi
//! automaton (Dax, Eisinger and Klaedtke), each cyclic component of it
//! accepting when one of its cycles is accepted from its set of states,
//! then Löding's normalisation (colours that decrease along paths, even for
//! accepting) and the minimisation of the result as a finite automaton.
//!
//! For a language that is not an obligation the candidate may be wrong, so
//! the caller checks it against the formula and its negation
//! ([`equivalent`]) before keeping it.

use crate::buchi::{intersection_is_empty, Buchi, Edge, State, StateId};
use crate::cube::{Cube, Letters};
use crate::reduce::clean_edges;
use crate::scc::tarjan;
use rustc_hash::FxHashMap;

/// The automaton must have at most this many states (sets are `u128`).
const MAX_INPUT_STATES: usize = 128;
/// ... and its labels at most this many atoms (letters are enumerated).
const MAX_LETTER_ATOMS: u32 = 6;
/// The powerset construction gives up past this many sets.
const MAX_SETS: usize = 256;
/// ... or past this many (set, letter) pairs.
const MAX_WORK: usize = 1 << 16;

const NONE: u32 = u32::MAX;

/// Whether some run of `ba` from a state of `from` reads `cycle` forever
/// and is accepting.
fn accepts_cycle_from(ba: &Buchi, from: u128, cycle: &[u64]) -> bool {
    let len = cycle.len();
    let node = |q: usize, i: usize| (q * len + i) as u32;
    let mut succ: Vec<Vec<u32>> = vec![Vec::new(); ba.states.len() * len];
    for (q, s) in ba.states.iter().enumerate() {
        for (i, &letter) in cycle.iter().enumerate() {
            let next = (i + 1) % len;
            succ[node(q, i) as usize] = s
                .edges
                .iter()
                .filter(|e| e.label.matches(letter))
                .map(|e| node(e.target.index(), next))
                .collect();
        }
    }
    let roots: Vec<u32> = (0..ba.states.len())
        .filter(|&q| from >> q & 1 == 1)
        .map(|q| node(q, 0))
        .collect();
    let sccs = tarjan(&succ, &roots);
    (0..ba.states.len()).any(|q| {
        ba.states[q].accepting
            && (0..len).any(|i| {
                let c = sccs.component[node(q, i) as usize];
                c != u32::MAX && sccs.cyclic[c as usize]
            })
    })
}

/// A deterministic automaton as a table: `next[state][letter]`, `NONE`
/// for no move.
struct Table {
    next: Vec<Vec<u32>>,
}

impl Table {
    fn successors(&self) -> Vec<Vec<u32>> {
        self.next
            .iter()
            .map(|row| {
                let mut v: Vec<u32> = row.iter().copied().filter(|&t| t != NONE).collect();
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect()
    }
}

/// The powerset automaton of `ba`: its table and each state's set.
fn powerset(ba: &Buchi, letters: &Letters) -> Option<(Table, Vec<u128>)> {
    let moves: Vec<Vec<u128>> = ba
        .states
        .iter()
        .map(|s| {
            letters
                .full
                .iter()
                .map(|&l| {
                    s.edges
                        .iter()
                        .filter(|e| e.label.matches(l))
                        .fold(0u128, |m, e| m | 1 << e.target.index())
                })
                .collect()
        })
        .collect();
    let mut sets: Vec<u128> = vec![1 << ba.initial.index()];
    let mut index: FxHashMap<u128, u32> = FxHashMap::default();
    index.insert(sets[0], 0);
    let mut next: Vec<Vec<u32>> = Vec::new();
    let mut i = 0;
    while i < sets.len() {
        if sets.len() > MAX_SETS.min(8 * ba.states.len() + 4)
            || sets.len() * letters.full.len() > MAX_WORK
        {
            return None;
        }
        let set = sets[i];
        let row = (0..letters.full.len())
            .map(|l| {
                let mut target = 0u128;
                let mut rest = set;
                while rest != 0 {
                    let q = rest.trailing_zeros() as usize;
                    rest &= rest - 1;
                    target |= moves[q][l];
                }
                if target == 0 {
                    return NONE;
                }
                *index.entry(target).or_insert_with(|| {
                    sets.push(target);
                    (sets.len() - 1) as u32
                })
            })
            .collect();
        next.push(row);
        i += 1;
    }
    Some((Table { next }, sets))
}

/// The minimal weak deterministic automaton for the language of `ba` if
/// that language is an obligation; for other languages a deterministic
/// automaton that may differ from `ba` (check with [`equivalent`]). `None`
/// when `ba` is too large for the construction.
pub fn minimize(ba: &Buchi) -> Option<Buchi> {
    if ba.states.len() > MAX_INPUT_STATES {
        return None;
    }
    let letters = Letters::of(ba, MAX_LETTER_ATOMS)?;
    let (table, sets) = powerset(ba, &letters)?;
    let n = table.next.len();
    let succ = table.successors();
    let sccs = tarjan(&succ, &[0]);
    let count = sccs.count as usize;
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); count];
    for v in 0..n {
        members[sccs.component[v] as usize].push(v as u32);
    }
    // Löding's colours, successors first (components are numbered in
    // reverse topological order): a transient component takes the least
    // colour of its successors, a cyclic one the greatest even (accepting)
    // or odd (rejecting) colour not above it. Components that reach no
    // accepting one are useless and dropped.
    let top = 2 * count as u32 + 2;
    let mut colour = vec![0u32; count];
    let mut useless = vec![true; count];
    for m in 0..count {
        let mut least = top;
        let mut all_useless = true;
        for &v in &members[m] {
            for &t in &succ[v as usize] {
                let c = sccs.component[t as usize] as usize;
                if c != m {
                    least = least.min(colour[c]);
                    all_useless &= useless[c];
                }
            }
        }
        if !sccs.cyclic[m] {
            colour[m] = least;
            useless[m] = all_useless;
            continue;
        }
        let start = members[m][0];
        let cycle = cycle_through(&table, &sccs.component, start);
        let word: Vec<u64> = cycle.iter().map(|&l| letters.full[l as usize]).collect();
        if accepts_cycle_from(ba, sets[start as usize], &word) {
            colour[m] = least & !1;
            useless[m] = false;
        } else {
            colour[m] = (least - 1) | 1;
            useless[m] = all_useless;
        }
    }
    if useless[sccs.component[0] as usize] {
        return Some(Buchi::empty(ba.atoms.clone()));
    }
    // Moore's refinement, useless states as the missing sink.
    let mut block: Vec<u32> = (0..n)
        .map(|v| {
            let c = sccs.component[v] as usize;
            if useless[c] {
                NONE
            } else {
                colour[c] & 1
            }
        })
        .collect();
    let mut blocks = 0;
    loop {
        let mut ids: FxHashMap<(u32, Vec<u32>), u32> = FxHashMap::default();
        let refined: Vec<u32> = (0..n)
            .map(|v| {
                if block[v] == NONE {
                    return NONE;
                }
                let row: Vec<u32> = table.next[v]
                    .iter()
                    .map(|&t| if t == NONE { NONE } else { block[t as usize] })
                    .collect();
                let fresh = ids.len() as u32;
                *ids.entry((block[v], row)).or_insert(fresh)
            })
            .collect();
        let now = ids.len();
        block = refined;
        if now == blocks {
            break;
        }
        blocks = now;
    }
    let mut states = vec![State::default(); blocks];
    let mut done = vec![false; blocks];
    for v in 0..n {
        let b = block[v];
        if b == NONE || done[b as usize] {
            continue;
        }
        done[b as usize] = true;
        let state = &mut states[b as usize];
        state.accepting = colour[sccs.component[v] as usize] & 1 == 0;
        let mut targets: Vec<u32> = table.next[v]
            .iter()
            .filter(|&&t| t != NONE && block[t as usize] != NONE)
            .map(|&t| block[t as usize])
            .collect();
        targets.sort_unstable();
        targets.dedup();
        for target in targets {
            let chosen: Vec<bool> = table.next[v]
                .iter()
                .map(|&t| t != NONE && block[t as usize] == target)
                .collect();
            let mut cubes = Vec::new();
            letters.cover(&chosen, &mut cubes);
            state.edges.extend(cubes.into_iter().map(|label| Edge {
                label,
                target: StateId(target),
            }));
        }
        clean_edges(&mut state.edges);
    }
    Some(Buchi {
        atoms: ba.atoms.clone(),
        states,
        initial: StateId(block[0]),
    })
}

/// The letters of a shortest cycle from `start` back to itself inside its
/// component (`start` lies on one: its component is cyclic).
fn cycle_through(table: &Table, component: &[u32], start: u32) -> Vec<u32> {
    let comp = component[start as usize];
    let mut parent: FxHashMap<u32, (u32, u32)> = FxHashMap::default();
    let mut queue = std::collections::VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for (l, &t) in table.next[v as usize].iter().enumerate() {
            if t == NONE || component[t as usize] != comp {
                continue;
            }
            if t == start {
                let mut word = vec![l as u32];
                let mut at = v;
                while at != start {
                    let (p, pl) = parent[&at];
                    word.push(pl);
                    at = p;
                }
                word.reverse();
                return word;
            }
            if let std::collections::hash_map::Entry::Vacant(e) = parent.entry(t) {
                e.insert((v, l as u32));
                queue.push_back(t);
            }
        }
    }
    unreachable!("a cyclic component has a cycle through each of its states")
}

/// The complement of a deterministic automaton whose cyclic components
/// are each all accepting or all rejecting; `None` for any other.
pub fn complement_weak(w: &Buchi) -> Option<Buchi> {
    if w.states.iter().any(|s| {
        s.edges.iter().enumerate().any(|(i, e)| {
            s.edges[i + 1..]
                .iter()
                .any(|f| e.label.and(f.label).is_some())
        })
    }) {
        return None;
    }
    let succ = w.successors();
    let all: Vec<u32> = (0..w.states.len() as u32).collect();
    let sccs = tarjan(&succ, &all);
    let mut accepting = vec![None; sccs.count as usize];
    for (v, s) in w.states.iter().enumerate() {
        let c = sccs.component[v] as usize;
        if !sccs.cyclic[c] {
            continue;
        }
        match accepting[c] {
            None => accepting[c] = Some(s.accepting),
            Some(a) if a != s.accepting => return None,
            _ => {}
        }
    }
    let letters = Letters::of(w, MAX_LETTER_ATOMS)?;
    let sink = StateId(w.states.len() as u32);
    let mut states: Vec<State> = w
        .states
        .iter()
        .enumerate()
        .map(|(v, s)| {
            let c = sccs.component[v] as usize;
            let missing: Vec<bool> = letters
                .full
                .iter()
                .map(|&l| !s.edges.iter().any(|e| e.label.matches(l)))
                .collect();
            let mut cubes = Vec::new();
            letters.cover(&missing, &mut cubes);
            let mut edges = s.edges.clone();
            edges.extend(cubes.into_iter().map(|label| Edge {
                label,
                target: sink,
            }));
            State {
                accepting: accepting[c] == Some(false),
                edges,
            }
        })
        .collect();
    states.push(State {
        accepting: true,
        edges: vec![Edge {
            label: Cube::TRUE,
            target: sink,
        }],
    });
    Some(Buchi {
        atoms: w.atoms.clone(),
        states,
        initial: w.initial,
    })
}

/// Whether `candidate` accepts exactly the language of `ba`, given an
/// automaton `negated` of the complement of that language; all three read
/// the same atoms.
pub fn equivalent(candidate: &Buchi, ba: &Buchi, negated: &Buchi) -> bool {
    let Some(complement) = complement_weak(candidate) else {
        return false;
    };
    intersection_is_empty(candidate, negated) && intersection_is_empty(ba, &complement)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Translator;
    use ltlteam_ltl::{parse, Store};

    fn sizes(text: &str) -> (usize, usize, bool) {
        let mut store = Store::new();
        let f = parse(&mut store, text).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let w = minimize(&ba).expect("small enough");
        let not_f = store.not(f);
        let neg = Translator::new().translate(&store, not_f).unwrap();
        let neg = neg.with_atoms(&ba.atoms).unwrap();
        (ba.state_count(), w.state_count(), equivalent(&w, &ba, &neg))
    }

    #[test]
    fn obligations_get_their_minimal_deterministic_automaton() {
        // A safety property and a guarantee: the WDBA is exact.
        let (_, w, ok) = sizes("G(a -> X b)");
        assert!(ok);
        assert_eq!(w, 2);
        let (_, w, ok) = sizes("F(a & X b)");
        assert!(ok);
        assert_eq!(w, 3);
    }

    #[test]
    fn non_obligations_fail_the_check() {
        // G F a is no obligation: no weak deterministic automaton exists.
        let (_, _, ok) = sizes("G F a");
        assert!(!ok);
        let (_, _, ok) = sizes("F G a");
        assert!(!ok);
    }

    #[test]
    fn complement_of_a_weak_automaton() {
        let mut store = Store::new();
        let f = parse(&mut store, "a U b").unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let w = minimize(&ba).unwrap();
        let c = complement_weak(&w).unwrap();
        let a = 1u64;
        let b = 2u64;
        assert!(w.accepts_lasso(&[a, b], &[0]));
        assert!(!c.accepts_lasso(&[a, b], &[0]));
        assert!(!w.accepts_lasso(&[], &[a]));
        assert!(c.accepts_lasso(&[], &[a]));
        assert!(c.accepts_lasso(&[0], &[b]));
    }
}
