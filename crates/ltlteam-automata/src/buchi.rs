//! State-based Büchi automata with cube labels.

use crate::cube::Cube;
use crate::scc::{can_reach, tarjan};

/// The ID of a state of a [`Buchi`] automaton.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StateId(pub u32);

impl StateId {
    /// The ID as an index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A transition: on any letter of `label`, go to `target`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Edge {
    /// The letters that enable the transition.
    pub label: Cube,
    /// The state reached.
    pub target: StateId,
}

/// A state: whether it is accepting and its outgoing transitions.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct State {
    /// Whether runs that visit this state infinitely often are accepting.
    pub accepting: bool,
    /// The outgoing transitions, sorted.
    pub edges: Vec<Edge>,
}

/// A Büchi automaton over the letters `2^atoms`, with one initial state and
/// state-based acceptance.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Buchi {
    /// Atom names; bit `i` of a cube is `atoms[i]`.
    pub atoms: Vec<String>,
    /// The states.
    pub states: Vec<State>,
    /// The initial state.
    pub initial: StateId,
}

impl Buchi {
    /// The automaton with no accepted word: one non-accepting state, no
    /// transitions.
    pub fn empty(atoms: Vec<String>) -> Buchi {
        Buchi {
            atoms,
            states: vec![State::default()],
            initial: StateId(0),
        }
    }

    /// The number of states.
    pub fn state_count(&self) -> usize {
        self.states.len()
    }

    /// The number of transitions (labelled edges).
    pub fn edge_count(&self) -> usize {
        self.states.iter().map(|s| s.edges.len()).sum()
    }

    /// The state with the given ID.
    pub fn state(&self, s: StateId) -> &State {
        &self.states[s.index()]
    }

    /// The automaton of what may follow the word `letters`: a fresh
    /// initial state (not accepting, never entered again) with the
    /// transitions of every state the word leads to; no transitions when
    /// it leads nowhere.
    pub fn after(&self, letters: impl IntoIterator<Item = u64>) -> Buchi {
        let mut states = vec![self.initial.0];
        for l in letters {
            states = self.image(&states, l);
        }
        self.after_states(&states)
    }

    /// [`Buchi::after`] for a word written as blocks of letters, each
    /// read `times` over ([`Buchi::image_repeated`]).
    pub fn after_runs<'a>(&self, runs: impl IntoIterator<Item = (&'a [u64], usize)>) -> Buchi {
        let mut states = vec![self.initial.0];
        for (letters, times) in runs {
            states = self.image_repeated(&states, letters, times);
        }
        self.after_states(&states)
    }

    /// The states a set moves to on `letters` read `times` times over.
    /// The sets after each repetition come round again after at most as
    /// many repetitions as there are sets met; from the first set met
    /// twice the rest is that cycle, so a block read a million times
    /// costs as many images as sets it passes through.
    pub fn image_repeated(&self, states: &[u32], letters: &[u64], times: usize) -> Vec<u32> {
        let mut seen: std::collections::HashMap<Vec<u32>, usize> = Default::default();
        let mut order: Vec<Vec<u32>> = Vec::new();
        let mut set = states.to_vec();
        for rep in 0..times {
            if let Some(&first) = seen.get(&set) {
                let period = rep - first;
                return order[first + (times - first) % period].clone();
            }
            seen.insert(set.clone(), rep);
            order.push(set.clone());
            for &l in letters {
                set = self.image(&set, l);
            }
        }
        set
    }

    /// The automaton of what may follow a word that leads to `states`.
    fn after_states(&self, states: &[u32]) -> Buchi {
        let mut edges: Vec<Edge> = states
            .iter()
            .flat_map(|&s| self.states[s as usize].edges.iter().copied())
            .collect();
        edges.sort_unstable();
        edges.dedup();
        let mut out = self.clone();
        out.states.push(State {
            accepting: false,
            edges,
        });
        out.initial = StateId(out.states.len() as u32 - 1);
        out
    }

    /// The states a set of states moves to on `letter`, sorted, without
    /// repeats.
    pub fn image(&self, states: &[u32], letter: u64) -> Vec<u32> {
        let mut next: Vec<u32> = states
            .iter()
            .flat_map(|&s| self.targets(StateId(s), letter))
            .collect();
        next.sort_unstable();
        next.dedup();
        next
    }

    /// The states `s` moves to on `letter`, sorted, without repeats.
    pub fn targets(&self, s: StateId, letter: u64) -> Vec<u32> {
        let mut out: Vec<u32> = self
            .state(s)
            .edges
            .iter()
            .filter(|e| e.label.matches(letter))
            .map(|e| e.target.0)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The successor lists, ignoring labels.
    pub fn successors(&self) -> Vec<Vec<u32>> {
        self.states
            .iter()
            .map(|s| {
                let mut v: Vec<u32> = s.edges.iter().map(|e| e.target.0).collect();
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect()
    }

    /// The states from which some accepting cycle can be reached.
    pub fn live_states(&self) -> Vec<bool> {
        let succ = self.successors();
        let all: Vec<u32> = (0..self.states.len() as u32).collect();
        let sccs = tarjan(&succ, &all);
        let mut good_comp = vec![false; sccs.count as usize];
        for (v, s) in self.states.iter().enumerate() {
            let c = sccs.component[v] as usize;
            if s.accepting && sccs.cyclic[c] {
                good_comp[c] = true;
            }
        }
        let targets: Vec<bool> = (0..self.states.len())
            .map(|v| good_comp[sccs.component[v] as usize])
            .collect();
        can_reach(&succ, &targets)
    }

    /// Whether the automaton accepts no word.
    pub fn is_empty(&self) -> bool {
        !self.live_states()[self.initial.index()]
    }

    /// Whether the automaton accepts `prefix · cycle^ω`; letters are bitsets
    /// over [`Buchi::atoms`].
    ///
    /// # Panics
    /// If `cycle` is empty.
    pub fn accepts_lasso(&self, prefix: &[u64], cycle: &[u64]) -> bool {
        assert!(!cycle.is_empty(), "a lasso word needs a non-empty cycle");
        let p = prefix.len();
        let len = p + cycle.len();
        let letter = |i: usize| if i < p { prefix[i] } else { cycle[i - p] };
        let succ_pos = |i: usize| if i + 1 == len { p } else { i + 1 };
        let n = self.states.len();
        let node = |q: usize, i: usize| (q * len + i) as u32;
        let mut succ: Vec<Vec<u32>> = vec![Vec::new(); n * len];
        for (q, s) in self.states.iter().enumerate() {
            for i in 0..len {
                let l = letter(i);
                let out = &mut succ[node(q, i) as usize];
                for e in &s.edges {
                    if e.label.matches(l) {
                        out.push(node(e.target.index(), succ_pos(i)));
                    }
                }
            }
        }
        let sccs = tarjan(&succ, &[node(self.initial.index(), 0)]);
        (0..n).any(|q| {
            self.states[q].accepting
                && (p..len).any(|i| {
                    let c = sccs.component[node(q, i) as usize];
                    c != u32::MAX && sccs.cyclic[c as usize]
                })
        })
    }

    /// Renames atoms so that the automaton reads letters over `atoms`
    /// (which must contain all of its own atoms).
    pub fn with_atoms(&self, atoms: &[String]) -> Option<Buchi> {
        let map: Option<Vec<usize>> = self
            .atoms
            .iter()
            .map(|a| atoms.iter().position(|b| b == a))
            .collect();
        let map = map?;
        if atoms.len() > crate::cube::MAX_ATOMS {
            return None;
        }
        let remap = |bits: u64| {
            let mut out = 0u64;
            for (i, &j) in map.iter().enumerate() {
                if bits >> i & 1 == 1 {
                    out |= 1 << j;
                }
            }
            out
        };
        let mut b = self.clone();
        b.atoms = atoms.to_vec();
        for s in &mut b.states {
            for e in &mut s.edges {
                e.label = Cube {
                    pos: remap(e.label.pos),
                    neg: remap(e.label.neg),
                };
            }
            s.edges.sort_unstable();
        }
        Some(b)
    }
}

/// Whether the intersection of the languages of `a` and `b` is empty. Both
/// must read the same atoms in the same order (see [`Buchi::with_atoms`]).
pub fn intersection_is_empty(a: &Buchi, b: &Buchi) -> bool {
    intersection_witness(a, b).is_none()
}

/// A word that both `a` and `b` accept, if there is one: a lasso of
/// letters (bit sets over the shared atoms), `prefix` then `cycle`
/// repeated. Both must read the same atoms in the same order.
pub fn intersection_witness(a: &Buchi, b: &Buchi) -> Option<(Vec<u64>, Vec<u64>)> {
    assert_eq!(a.atoms, b.atoms, "both automata must read the same atoms");
    let mut index = rustc_hash::FxHashMap::default();
    let mut pairs: Vec<(StateId, StateId)> = Vec::new();
    let mut succ: Vec<Vec<(u32, u64)>> = Vec::new();
    let start = (a.initial, b.initial);
    index.insert(start, 0u32);
    pairs.push(start);
    succ.push(Vec::new());
    let mut i = 0;
    while i < pairs.len() {
        let (p, q) = pairs[i];
        let mut out = Vec::new();
        for e in &a.state(p).edges {
            for f in &b.state(q).edges {
                if let Some(both) = e.label.and(f.label) {
                    let next = (e.target, f.target);
                    let id = *index.entry(next).or_insert_with(|| {
                        pairs.push(next);
                        succ.push(Vec::new());
                        (pairs.len() - 1) as u32
                    });
                    out.push((id, both.pos));
                }
            }
        }
        succ[i] = out;
        i += 1;
    }
    let plain: Vec<Vec<u32>> = succ
        .iter()
        .map(|s| s.iter().map(|&(t, _)| t).collect())
        .collect();
    let sccs = tarjan(&plain, &[0]);
    let mut acc_a = vec![None; sccs.count as usize];
    let mut acc_b = vec![None; sccs.count as usize];
    for (v, &(p, q)) in pairs.iter().enumerate() {
        let c = sccs.component[v] as usize;
        if sccs.cyclic[c] {
            if a.state(p).accepting && acc_a[c].is_none() {
                acc_a[c] = Some(v as u32);
            }
            if b.state(q).accepting && acc_b[c].is_none() {
                acc_b[c] = Some(v as u32);
            }
        }
    }
    let c = (0..sccs.count as usize).find(|&c| acc_a[c].is_some() && acc_b[c].is_some())?;
    // A shortest path by letters from `from` to `to` (at least one letter),
    // within component `inside` when given.
    let path = |from: u32, to: u32, inside: Option<usize>| -> Option<Vec<u64>> {
        let mut back: Vec<Option<(u32, u64)>> = vec![None; pairs.len()];
        let mut queue = std::collections::VecDeque::from([from]);
        while let Some(v) = queue.pop_front() {
            for &(t, letter) in &succ[v as usize] {
                if inside.is_some_and(|c| sccs.component[t as usize] as usize != c) {
                    continue;
                }
                if back[t as usize].is_some() || (t == from && from != to) {
                    continue;
                }
                back[t as usize] = Some((v, letter));
                if t == to {
                    let mut letters = Vec::new();
                    let mut at = to;
                    loop {
                        let (u, l) = back[at as usize]?;
                        letters.push(l);
                        at = u;
                        if at == from {
                            break;
                        }
                    }
                    letters.reverse();
                    return Some(letters);
                }
                queue.push_back(t);
            }
        }
        None
    };
    let (x, y) = (acc_a[c]?, acc_b[c]?);
    let prefix = if x == 0 {
        Vec::new()
    } else {
        path(0, x, None)?
    };
    let mut cycle = if x == y {
        Vec::new()
    } else {
        path(x, y, Some(c))?
    };
    cycle.extend(if x == y {
        path(x, x, Some(c))?
    } else {
        path(y, x, Some(c))?
    });
    Some((prefix, cycle))
}
