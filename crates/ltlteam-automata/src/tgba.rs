//! Transition-based generalized Büchi automata: the translator's
//! intermediate automaton, reduced, for users who want the smallest
//! automaton for their own tools (`ltlteam translate --tgba`). A run
//! accepts when every acceptance set has a transition on it infinitely
//! often.

use crate::cube::Cube;
use crate::scc::tarjan;

/// A transition: a label, a target, and the acceptance sets it is in (bit
/// `i` for set `i`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct TgbaEdge {
    /// The letters it reads.
    pub label: Cube,
    /// The state it leads to.
    pub target: u32,
    /// The acceptance sets it belongs to.
    pub marks: u64,
}

/// A transition-based generalized Büchi automaton over the letters
/// `2^atoms`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tgba {
    /// The atomic propositions; bit `i` of a letter is `atoms[i]`.
    pub atoms: Vec<String>,
    /// Every state's transitions.
    pub states: Vec<Vec<TgbaEdge>>,
    /// The initial states.
    pub initial: Vec<u32>,
    /// The number of acceptance sets.
    pub sets: u32,
}

impl Tgba {
    /// The number of states.
    pub fn state_count(&self) -> usize {
        self.states.len()
    }

    /// The number of transitions.
    pub fn edge_count(&self) -> usize {
        self.states.iter().map(Vec::len).sum()
    }

    /// Whether the lasso word `prefix · cycle^ω` (letters as bitsets over
    /// [`Tgba::atoms`]) is accepted: some run reaches a cycle of the product
    /// with the lasso that visits every acceptance set.
    pub fn accepts_lasso(&self, prefix: &[u64], cycle: &[u64]) -> bool {
        assert!(!cycle.is_empty(), "a lasso word needs a non-empty cycle");
        let p = prefix.len();
        let len = p + cycle.len();
        let letter = |i: usize| if i < p { prefix[i] } else { cycle[i - p] };
        let next = |i: usize| if i + 1 == len { p } else { i + 1 };
        let node = |q: usize, i: usize| (q * len + i) as u32;
        let n = self.states.len();
        let mut succ: Vec<Vec<u32>> = vec![Vec::new(); n * len];
        let mut marked: Vec<(u32, u32, u64)> = Vec::new();
        for (q, edges) in self.states.iter().enumerate() {
            for i in 0..len {
                for e in edges.iter().filter(|e| e.label.matches(letter(i))) {
                    let (a, b) = (node(q, i), node(e.target as usize, next(i)));
                    succ[a as usize].push(b);
                    marked.push((a, b, e.marks));
                }
            }
        }
        let roots: Vec<u32> = self.initial.iter().map(|&q| node(q as usize, 0)).collect();
        let sccs = tarjan(&succ, &roots);
        let all: u64 = if self.sets >= 64 {
            !0
        } else {
            (1u64 << self.sets) - 1
        };
        let mut seen = vec![0u64; sccs.count as usize];
        let mut inner = vec![false; sccs.count as usize];
        for (a, b, m) in marked {
            let (ca, cb) = (sccs.component[a as usize], sccs.component[b as usize]);
            if ca != u32::MAX && ca == cb {
                seen[ca as usize] |= m;
                inner[ca as usize] = true;
            }
        }
        (0..sccs.count as usize).any(|c| inner[c] && seen[c] & all == all)
    }

    /// The automaton in HOA v1 with transition-based generalized Büchi
    /// acceptance.
    pub fn to_hoa(&self, name: &str) -> String {
        let escape = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"");
        let mut out = String::from("HOA: v1\n");
        out.push_str(&format!("name: \"{}\"\n", escape(name)));
        out.push_str(&format!("States: {}\n", self.states.len()));
        for i in &self.initial {
            out.push_str(&format!("Start: {i}\n"));
        }
        out.push_str(&format!("AP: {}", self.atoms.len()));
        for a in &self.atoms {
            out.push_str(&format!(" \"{}\"", escape(a)));
        }
        out.push('\n');
        match self.sets {
            0 => out.push_str("acc-name: all\nAcceptance: 0 t\n"),
            1 => out.push_str("acc-name: Buchi\nAcceptance: 1 Inf(0)\n"),
            k => {
                let sets: Vec<String> = (0..k).map(|i| format!("Inf({i})")).collect();
                out.push_str(&format!(
                    "acc-name: generalized-Buchi {k}\nAcceptance: {k} {}\n",
                    sets.join("&")
                ));
            }
        }
        out.push_str("properties: trans-labels explicit-labels trans-acc\n--BODY--\n");
        for (i, edges) in self.states.iter().enumerate() {
            out.push_str(&format!("State: {i}\n"));
            for e in edges {
                let label = crate::hoa::hoa_label(e.label, self.atoms.len());
                out.push_str(&format!("[{label}] {}", e.target));
                if e.marks != 0 {
                    let sets: Vec<String> = (0..64)
                        .filter(|b| e.marks >> b & 1 == 1)
                        .map(|b: u32| b.to_string())
                        .collect();
                    out.push_str(&format!(" {{{}}}", sets.join(" ")));
                }
                out.push('\n');
            }
        }
        out.push_str("--END--\n");
        out
    }
}

/// A relation between the states of an automaton, `rel[p][q]`.
pub(crate) type Relation = Vec<Vec<bool>>;

/// What [`Tgba::components`] finds.
struct Components {
    component: Vec<u32>,
    inter: Vec<u64>,
    inner: Vec<bool>,
    accepting: Vec<bool>,
    useful: Vec<bool>,
}

/// Above this many states, [`Tgba::reduce`] leaves the automaton as it is.
pub const MAX_REDUCED_STATES: usize = 2_000;

impl Tgba {
    /// One initial state: a fresh one with the union of the initial states'
    /// transitions, when there are several (nothing enters it, so the old
    /// initial states may become unreachable).
    fn single_initial(mut self) -> Tgba {
        if self.initial.len() <= 1 {
            return self;
        }
        let mut edges: Vec<TgbaEdge> = self
            .initial
            .iter()
            .flat_map(|&i| self.states[i as usize].iter().copied())
            .collect();
        edges.sort_unstable();
        edges.dedup();
        let fresh = self.states.len() as u32;
        self.states.push(edges);
        self.initial = vec![fresh];
        self
    }

    /// For every state its component (`u32::MAX` when unreachable), and for
    /// every component: the marks of its inner transitions together and in
    /// common, whether it has inner transitions, and whether it can reach
    /// an accepting cycle (one that visits every set).
    fn components(&self) -> Components {
        let n = self.states.len();
        let succ: Vec<Vec<u32>> = self
            .states
            .iter()
            .map(|es| es.iter().map(|e| e.target).collect())
            .collect();
        let sccs = tarjan(&succ, &self.initial);
        let count = sccs.count as usize;
        let all: u64 = if self.sets >= 64 {
            !0
        } else {
            (1u64 << self.sets) - 1
        };
        let mut union = vec![0u64; count];
        let mut inter = vec![!0u64; count];
        let mut inner = vec![false; count];
        for (v, es) in self.states.iter().enumerate() {
            let c = sccs.component[v];
            if c == u32::MAX {
                continue;
            }
            for e in es.iter().filter(|e| sccs.component[e.target as usize] == c) {
                union[c as usize] |= e.marks;
                inter[c as usize] &= e.marks;
                inner[c as usize] = true;
            }
        }
        let accepting: Vec<bool> = (0..count)
            .map(|c| inner[c] && union[c] & all == all)
            .collect();
        // Tarjan numbers a component after every component it reaches.
        let mut useful = accepting.clone();
        let mut by_component: Vec<Vec<usize>> = vec![Vec::new(); count];
        for v in 0..n {
            if sccs.component[v] != u32::MAX {
                by_component[sccs.component[v] as usize].push(v);
            }
        }
        for c in 0..count {
            if !useful[c] {
                useful[c] = by_component[c].iter().any(|&v| {
                    self.states[v].iter().any(|e| {
                        let d = sccs.component[e.target as usize] as usize;
                        d != c && useful[d]
                    })
                });
            }
        }
        Components {
            component: sccs.component,
            inter,
            inner,
            accepting,
            useful,
        }
    }

    /// Marks kept only on transitions inside accepting components, and
    /// only for the sets that some accepting component does not carry on
    /// all its inner transitions (at least one set while some cycle must
    /// stay rejecting).
    pub(crate) fn clean_marks(mut self) -> Tgba {
        self.saturate_implied_marks();
        let k = self.components();
        let count = k.accepting.len();
        let mut kept: Vec<u32> = (0..self.sets)
            .filter(|&b| (0..count).any(|c| k.accepting[c] && k.inter[c] >> b & 1 == 0))
            .collect();
        if kept.is_empty() && self.sets > 0 && (0..count).any(|c| k.inner[c] && !k.accepting[c]) {
            kept.push(0);
        }
        let remap = |m: u64| -> u64 {
            kept.iter()
                .enumerate()
                .filter(|(_, &b)| m >> b & 1 == 1)
                .fold(0, |acc, (i, _)| acc | 1 << i)
        };
        for (v, es) in self.states.iter_mut().enumerate() {
            let c = k.component[v];
            for e in es.iter_mut() {
                let inside = c != u32::MAX && k.component[e.target as usize] == c;
                e.marks = if inside && k.accepting[c as usize] {
                    remap(e.marks)
                } else {
                    0
                };
            }
            es.sort_unstable();
            es.dedup();
        }
        self.sets = kept.len() as u32;
        self
    }

    /// Within a component where every inner transition that carries set
    /// `i` also carries set `j`, a cycle that visits `i` visits `j`: `j` is
    /// put on every inner transition there, so that it no longer counts.
    fn saturate_implied_marks(&mut self) {
        if self.sets < 2 {
            return;
        }
        let k = self.components();
        let count = k.accepting.len();
        let all: u64 = if self.sets >= 64 {
            !0
        } else {
            (1u64 << self.sets) - 1
        };
        for c in 0..count {
            if !k.accepting[c] {
                continue;
            }
            let inner = |v: usize, e: &TgbaEdge| {
                k.component[v] == c as u32 && k.component[e.target as usize] == c as u32
            };
            let mut full = 0u64;
            for (v, es) in self.states.iter().enumerate() {
                if k.component[v] == c as u32 {
                    full |= es
                        .iter()
                        .filter(|e| inner(v, e))
                        .fold(0, |m, e| m | e.marks);
                }
            }
            // The sets on every inner transition (they count for nothing).
            let mut common = self
                .states
                .iter()
                .enumerate()
                .flat_map(|(v, es)| es.iter().filter(move |e| inner(v, e)))
                .fold(all, |m, e| m & e.marks);
            for i in 0..self.sets {
                for j in 0..self.sets {
                    if i == j || common >> i & 1 == 1 || common >> j & 1 == 1 {
                        continue;
                    }
                    let implied = self.states.iter().enumerate().all(|(v, es)| {
                        es.iter()
                            .filter(|e| inner(v, e) && e.marks >> i & 1 == 1)
                            .all(|e| e.marks >> j & 1 == 1)
                    });
                    if implied && full >> i & 1 == 1 {
                        for (v, es) in self.states.iter_mut().enumerate() {
                            for e in es.iter_mut() {
                                if k.component[v] == c as u32
                                    && k.component[e.target as usize] == c as u32
                                {
                                    e.marks |= 1 << j;
                                }
                            }
                        }
                        common |= 1 << j;
                    }
                }
            }
        }
    }

    /// Keeps the states that are reachable and can reach a cycle that
    /// visits every acceptance set, numbered in breadth-first order.
    pub(crate) fn trim(self) -> Tgba {
        let n = self.states.len();
        let k = self.components();
        let (component, useful) = (k.component, k.useful);
        let is_useful = |v: u32| {
            let c = component[v as usize];
            c != u32::MAX && useful[c as usize]
        };
        let mut number = vec![u32::MAX; n];
        let mut order: Vec<u32> = Vec::new();
        for &i in &self.initial {
            if is_useful(i) && number[i as usize] == u32::MAX {
                number[i as usize] = order.len() as u32;
                order.push(i);
            }
        }
        let mut k = 0;
        while k < order.len() {
            for e in &self.states[order[k] as usize] {
                if is_useful(e.target) && number[e.target as usize] == u32::MAX {
                    number[e.target as usize] = order.len() as u32;
                    order.push(e.target);
                }
            }
            k += 1;
        }
        if order.is_empty() {
            return Tgba {
                atoms: self.atoms,
                states: vec![Vec::new()],
                initial: vec![0],
                sets: 0,
            };
        }
        let states = order
            .iter()
            .map(|&v| {
                let mut es: Vec<TgbaEdge> = self.states[v as usize]
                    .iter()
                    .filter(|e| is_useful(e.target))
                    .map(|e| TgbaEdge {
                        target: number[e.target as usize],
                        ..*e
                    })
                    .collect();
                es.sort_unstable();
                es.dedup();
                es
            })
            .collect();
        let mut initial: Vec<u32> = self
            .initial
            .iter()
            .filter(|&&i| is_useful(i))
            .map(|&i| number[i as usize])
            .collect();
        initial.sort_unstable();
        initial.dedup();
        Tgba {
            atoms: self.atoms,
            states,
            initial,
            sets: self.sets,
        }
    }

    /// Whether `answers` (label, marks, target) cover the letters of
    /// `label` with at least `marks`, each to a target in `ok`.
    fn answered(label: Cube, marks: u64, answers: &[(Cube, u64, u32)], ok: &[bool]) -> bool {
        let good = |&&(_, m, t): &&(Cube, u64, u32)| marks & !m == 0 && ok[t as usize];
        answers.iter().filter(good).any(|a| label.implies(a.0)) || {
            let cubes: Vec<Cube> = answers.iter().filter(good).map(|a| a.0).collect();
            cubes.len() > 1 && crate::cube::covered(label, &cubes)
        }
    }

    /// The direct simulation (`forward`) or backward direct simulation
    /// preorder, both respecting marks: `rel[p][q]` when q answers each
    /// transition out of (or into) p with transitions that cover its label,
    /// carry at least its marks, and come from or go to related states.
    ///
    /// At most `budget` transition checks are spent; `None` when they run
    /// out.
    pub(crate) fn simulation_within(
        &self,
        forward: bool,
        budget: &mut u64,
    ) -> Option<Vec<Vec<bool>>> {
        let n = self.states.len();
        // For each state, its transitions as (label, marks, other end).
        let mut sides: Vec<Vec<(Cube, u64, u32)>> = vec![Vec::new(); n];
        for (v, es) in self.states.iter().enumerate() {
            for e in es {
                if forward {
                    sides[v].push((e.label, e.marks, e.target));
                } else {
                    sides[e.target as usize].push((e.label, e.marks, v as u32));
                }
            }
        }
        let initial: Vec<bool> = (0..n as u32).map(|v| self.initial.contains(&v)).collect();
        let mut rel: Vec<Vec<bool>> = (0..n)
            .map(|p| {
                (0..n)
                    .map(|q| forward || !initial[p] || initial[q])
                    .collect()
            })
            .collect();
        let mut changed = true;
        while changed {
            changed = false;
            for p in 0..n {
                for q in 0..n {
                    if p == q || !rel[p][q] {
                        continue;
                    }
                    let cost = (sides[p].len() * sides[q].len()) as u64;
                    *budget = budget.checked_sub(cost)?;
                    let ok = sides[p].iter().all(|&(label, marks, other)| {
                        Self::answered(label, marks, &sides[q], &rel[other as usize])
                    });
                    if !ok {
                        rel[p][q] = false;
                        changed = true;
                    }
                }
            }
        }
        Some(rel)
    }

    /// Merges the states related both ways by `rel`; a merged state has the
    /// transitions of its first member (forward) or of all its members
    /// (backward). Forward, a transition whose target is strictly below the
    /// target of another transition of the state with a weaker label and
    /// at least its marks is dropped.
    fn quotient(self, rel: &[Vec<bool>], forward: bool) -> Tgba {
        let n = self.states.len();
        let mut class = vec![u32::MAX; n];
        let mut members: Vec<Vec<usize>> = Vec::new();
        for p in 0..n {
            if class[p] != u32::MAX {
                continue;
            }
            let c = members.len() as u32;
            let mut m = Vec::new();
            for q in p..n {
                if class[q] == u32::MAX && rel[p][q] && rel[q][p] {
                    class[q] = c;
                    m.push(q);
                }
            }
            members.push(m);
        }
        let below = |a: u32, b: u32| {
            let (a, b) = (members[a as usize][0], members[b as usize][0]);
            rel[a][b] && !rel[b][a]
        };
        let states = members
            .iter()
            .map(|m| {
                let sources: &[usize] = if forward { &m[..1] } else { m };
                let mut es: Vec<TgbaEdge> = sources
                    .iter()
                    .flat_map(|&v| self.states[v].iter())
                    .map(|e| TgbaEdge {
                        target: class[e.target as usize],
                        ..*e
                    })
                    .collect();
                es.sort_unstable();
                es.dedup();
                if forward {
                    // By one big brother, or by several whose labels cover.
                    let mut brothers: Vec<Cube> = Vec::new();
                    let keep: Vec<bool> = es
                        .iter()
                        .map(|e| {
                            brothers.clear();
                            brothers.extend(
                                es.iter()
                                    .filter(|f| {
                                        e.marks & !f.marks == 0
                                            && e.label.and(f.label).is_some()
                                            && below(e.target, f.target)
                                    })
                                    .map(|f| f.label),
                            );
                            !(brothers.iter().any(|&l| e.label.implies(l))
                                || (brothers.len() > 1 && crate::cube::covered(e.label, &brothers)))
                        })
                        .collect();
                    let mut k = keep.iter();
                    es.retain(|_| *k.next().expect("one flag per transition"));
                }
                es
            })
            .collect();
        let mut initial: Vec<u32> = self.initial.iter().map(|&i| class[i as usize]).collect();
        initial.sort_unstable();
        initial.dedup();
        Tgba {
            atoms: self.atoms,
            states,
            initial,
            sets: self.sets,
        }
    }

    /// One initial state, then quotients by direct and backward direct
    /// simulation (both respecting marks; both keep the language of
    /// generalized Büchi automata) until the size no longer changes.
    pub fn reduce(self) -> Tgba {
        self.reduce_within(u64::MAX)
            .expect("an unbounded budget is never spent")
            .0
    }

    /// [`Tgba::reduce`] spending at most `budget` transition checks (`None`
    /// when they run out), with the direct simulation of the result when
    /// the reduction computed it.
    pub(crate) fn reduce_within(self, mut budget: u64) -> Option<(Tgba, Option<Relation>)> {
        let mut a = self.single_initial().trim();
        if a.state_count() > MAX_REDUCED_STATES {
            return Some((a, None));
        }
        loop {
            let before = a.clone();
            let forward = a.simulation_within(true, &mut budget)?;
            a = a.quotient(&forward, true).trim();
            let rel = a.simulation_within(false, &mut budget)?;
            a = a.quotient(&rel, false).trim();
            if a == before {
                // Nothing changed in this round: the forward relation is
                // the result's.
                return Some((a, Some(forward)));
            }
            if (a.state_count(), a.edge_count()) == (before.state_count(), before.edge_count()) {
                return Some((a, None));
            }
        }
    }
}
