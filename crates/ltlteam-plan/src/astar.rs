//! Exact A* for a lasso of minimum cost over the product, built on the fly.
//!
//! A lasso is a prefix from the start to an entry state `v`, then a cycle
//! from `v` back to `v` through an accepting state. One shortest-path
//! problem covers all of them, over nodes of three phases:
//! - `Prefix(x)`: on the way from the start; closing here makes `x` the
//!   entry at no cost;
//! - `Cycle(v, x, accepted)`: on the cycle from entry `v`, with or without
//!   an accepting state behind;
//! - `Goal(v)`: back at `v` after an accepting state.
//!
//! Prefix moves weigh 1000 and cycle moves the suffix weight (thousandths),
//! so a path's cost is the lasso's objective, and the cheapest path to a
//! goal is an optimal lasso. Costs are (objective, steps) compared
//! lexicographically, as in the explicit search. The bounds of
//! [`crate::heuristic`] guide the search; a state whose bound is infinite is
//! never expanded. States are reopened when a cheaper way to them turns up,
//! so the result is optimal for any admissible bound. With a weight W > 1
//! on the bound, the first goal is within a factor W of the optimum.
//!
//! A node stores its product state as one word: the sorted regions, a few
//! bits each, and the automaton state ([`Codec`]).

use crate::heuristic::Heuristic;
use crate::limits::{Limits, Progress};
use crate::moves::Moves;
use ltlteam_automata::Buchi;
use ltlteam_env::{Environment, LassoMode};
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::hash::{BuildHasher, Hash, Hasher};

/// Packs a product state (sorted regions, automaton state) into a `u128`.
#[derive(Clone, Copy, Debug)]
pub struct Codec {
    n: usize,
    region_bits: u32,
}

impl Codec {
    /// A codec for `n` robots over `regions` regions and an automaton of
    /// `states` states, if one word holds them.
    pub fn new(n: usize, regions: usize, states: usize) -> Option<Codec> {
        let bits = |x: usize| usize::BITS - x.max(1).leading_zeros();
        let region_bits = bits(regions);
        (n as u32 * region_bits + bits(states) <= 128).then_some(Codec { n, region_bits })
    }

    /// The word of a state.
    pub fn encode(&self, regions: &[u16], b: u32) -> u128 {
        let mut key = b as u128;
        for &r in regions {
            key = key << self.region_bits | r as u128;
        }
        key
    }

    /// The regions (into `out`) and automaton state of a word.
    pub fn decode(&self, mut key: u128, out: &mut [u16]) -> u32 {
        let mask = (1u128 << self.region_bits) - 1;
        for i in (0..self.n).rev() {
            out[i] = (key & mask) as u16;
            key >>= self.region_bits;
        }
        key as u32
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Prefix,
    Open,
    Accepted,
    Goal,
}

const NONE: u32 = u32::MAX;

#[derive(Clone, Copy, Debug)]
struct Node {
    key: [u64; 2],
    /// Objective so far, millionths.
    g: u64,
    /// Cost of this phase so far (prefix or cycle), thousandths.
    cost: u64,
    /// The bound on the rest, millionths ([`DEAD`] when infinite).
    h: u64,
    entry: u32,
    parent: u32,
    steps: u32,
    phase: Phase,
    closed: bool,
}

const DEAD: u64 = u64::MAX;

fn split(k: u128) -> [u64; 2] {
    [k as u64, (k >> 64) as u64]
}

fn join(k: [u64; 2]) -> u128 {
    k[0] as u128 | (k[1] as u128) << 64
}

/// Bytes one stored state takes: the node and its hash-table slot.
pub const BYTES_PER_STATE: u64 = std::mem::size_of::<Node>() as u64 + 5;

/// What the search is for.
#[derive(Clone, Copy, Debug)]
pub struct Goal {
    /// Suffix weight, thousandths.
    pub alpha: u64,
    /// Where the cycle may be entered.
    pub mode: LassoMode,
    /// Weight on the bound, thousandths (1000: exact).
    pub weight: u64,
}

/// A lasso of configurations (sorted regions).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lasso {
    /// From the start up to, not including, the entry.
    pub prefix: Vec<Vec<u16>>,
    /// From the entry, once round.
    pub cycle: Vec<Vec<u16>>,
    /// Prefix cost, thousandths.
    pub prefix_cost: u64,
    /// Cost of one traversal of the cycle, thousandths.
    pub cycle_cost: u64,
    /// Objective, millionths.
    pub objective: u64,
    /// Synchronous steps of the prefix and one cycle.
    pub steps: u32,
}

/// Figures of a search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Figures {
    /// States expanded.
    pub expanded: usize,
    /// States stored.
    pub stored: usize,
    /// Bytes of the nodes, the table and the queue at the end.
    pub bytes: u64,
}

/// What the search found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Searched {
    /// A lasso and a proven lower bound on the optimum (millionths); the
    /// two are equal when the search was exact.
    Found(Lasso, u64),
    /// No accepting lasso is reachable.
    Exhausted,
    /// A limit stopped the search: the best lasso so far, a proven lower
    /// bound and the reason.
    Stopped(Option<Lasso>, u64, String),
}

struct Table {
    nodes: Vec<Node>,
    index: hashbrown::HashTable<u32>,
    hasher: rustc_hash::FxBuildHasher,
}

impl Table {
    fn hash(&self, key: [u64; 2], entry: u32, phase: Phase) -> u64 {
        let mut h = self.hasher.build_hasher();
        key.hash(&mut h);
        entry.hash(&mut h);
        (phase as u8).hash(&mut h);
        h.finish()
    }

    fn find(&self, key: [u64; 2], entry: u32, phase: Phase) -> Option<u32> {
        let hash = self.hash(key, entry, phase);
        let nodes = &self.nodes;
        self.index
            .find(hash, |&i| {
                let n = &nodes[i as usize];
                n.key == key && n.entry == entry && n.phase == phase
            })
            .copied()
    }

    fn insert(&mut self, node: Node) -> u32 {
        let id = self.nodes.len() as u32;
        let hash = self.hash(node.key, node.entry, node.phase);
        self.nodes.push(node);
        let nodes = &self.nodes;
        let hasher = &self.hasher;
        self.index.insert_unique(hash, id, |&i| {
            let n = &nodes[i as usize];
            let mut h = hasher.build_hasher();
            n.key.hash(&mut h);
            n.entry.hash(&mut h);
            (n.phase as u8).hash(&mut h);
            h.finish()
        });
        id
    }

    fn bytes(&self, queue: usize) -> u64 {
        (self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.index.capacity() * 5
            + queue * std::mem::size_of::<Reverse<(u64, u32, u32)>>()) as u64
    }
}

/// The search over one mission.
pub struct Search<'a> {
    ba: &'a Buchi,
    codec: Codec,
    moves: Moves<'a>,
    heuristic: Heuristic,
    goal: Goal,
    table: Table,
    queue: BinaryHeap<Reverse<(u64, u32, u32)>>,
    incumbent: Option<u32>,
    figures: Figures,
    x: Vec<u16>,
    y: Vec<u16>,
    v: Vec<u16>,
    steps: Vec<crate::moves::Step>,
}

fn weigh(h: u64, weight: u64) -> u64 {
    if weight == 1000 {
        h
    } else {
        (h as u128 * weight as u128 / 1000).min(u64::MAX as u128 / 2) as u64
    }
}

impl<'a> Search<'a> {
    /// A search for `n` robots; `None` when a state does not fit one word.
    pub fn new(
        env: &'a Environment,
        ba: &'a Buchi,
        region_atoms: &'a [u64],
        heuristic: Heuristic,
        n: usize,
        goal: Goal,
    ) -> Option<Search<'a>> {
        let codec = Codec::new(n, env.regions.len(), ba.states.len())?;
        Some(Search {
            ba,
            codec,
            moves: Moves::new(env, region_atoms),
            heuristic,
            goal,
            table: Table {
                nodes: Vec::new(),
                index: hashbrown::HashTable::new(),
                hasher: rustc_hash::FxBuildHasher,
            },
            queue: BinaryHeap::new(),
            incumbent: None,
            figures: Figures::default(),
            x: vec![0; n],
            y: vec![0; n],
            v: vec![0; n],
            steps: Vec::new(),
        })
    }

    /// The figures so far.
    pub fn figures(&self) -> Figures {
        Figures {
            stored: self.table.nodes.len(),
            bytes: self.table.bytes(self.queue.capacity()),
            ..self.figures
        }
    }

    fn f(&self, n: &Node) -> u64 {
        n.g.saturating_add(weigh(n.h, self.goal.weight))
    }

    /// Offers a node; `bound` computes its bound when it is new.
    #[allow(clippy::too_many_arguments)]
    fn offer(
        &mut self,
        key: u128,
        entry: u32,
        phase: Phase,
        g: u64,
        cost: u64,
        steps: u32,
        parent: u32,
        bound: impl FnOnce(&mut Self) -> Option<u64>,
    ) {
        let key = split(key);
        let id = match self.table.find(key, entry, phase) {
            Some(id) => {
                let n = &mut self.table.nodes[id as usize];
                if n.h == DEAD || (g, steps) >= (n.g, n.steps) {
                    return;
                }
                n.g = g;
                n.cost = cost;
                n.steps = steps;
                n.parent = parent;
                n.closed = false;
                id
            }
            None => {
                let h = bound(self).unwrap_or(DEAD);
                let id = self.table.insert(Node {
                    key,
                    g,
                    cost,
                    h,
                    entry,
                    parent,
                    steps,
                    phase,
                    closed: false,
                });
                if h == DEAD {
                    return;
                }
                id
            }
        };
        let n = self.table.nodes[id as usize];
        if phase == Phase::Goal {
            let better = match self.incumbent {
                None => true,
                Some(b) => {
                    let b = &self.table.nodes[b as usize];
                    (g, steps) < (b.g, b.steps)
                }
            };
            if better {
                self.incumbent = Some(id);
            }
        }
        self.queue.push(Reverse((self.f(&n), n.steps, id)));
    }

    /// Runs from `start` (sorted regions) until a goal, exhaustion or a
    /// limit.
    pub fn run(
        &mut self,
        start: &[u16],
        limits: &Limits,
        progress: &mut dyn FnMut(Progress),
    ) -> Searched {
        let ba = self.ba;
        let mut letter = 0u64;
        for &r in start {
            letter |= self.moves.letter_of(r);
        }
        let mut initial: Vec<u32> = ba
            .state(ba.initial)
            .edges
            .iter()
            .filter(|e| e.label.matches(letter))
            .map(|e| e.target.0)
            .collect();
        initial.sort_unstable();
        initial.dedup();
        for b in initial {
            let key = self.codec.encode(start, b);
            self.offer(key, NONE, Phase::Prefix, 0, 0, 0, NONE, |s| {
                s.heuristic.set_config(start);
                s.heuristic.prefix(b)
            });
        }
        let mut last_f;
        while let Some(Reverse((f, steps, id))) = self.queue.pop() {
            let node = self.table.nodes[id as usize];
            if node.closed || (f, steps) != (self.f(&node), node.steps) {
                continue;
            }
            last_f = f;
            self.table.nodes[id as usize].closed = true;
            if node.phase == Phase::Goal {
                let bound = if self.goal.weight == 1000 {
                    node.g
                } else {
                    self.open_bound().min(node.g)
                };
                return Searched::Found(self.lasso(id), bound);
            }
            self.figures.expanded += 1;
            if self.figures.expanded % 1024 == 0 {
                let figures = self.figures();
                progress(Progress {
                    states: figures.stored,
                    bytes: figures.bytes,
                    best: self
                        .incumbent
                        .map(|i| self.table.nodes[i as usize].g as u128),
                    bound: Some(last_f as u128 * 1000 / self.goal.weight as u128),
                });
                if let Some(reason) = limits.reached(figures.stored, figures.bytes) {
                    let bound = self.open_bound();
                    let best = self.incumbent.map(|i| self.lasso(i));
                    return Searched::Stopped(best, bound, reason);
                }
            }
            self.expand(id, node);
        }
        Searched::Exhausted
    }

    /// The least bound over the open states: no lasso costs less.
    fn open_bound(&self) -> u64 {
        let mut best = self
            .incumbent
            .map_or(u64::MAX, |i| self.table.nodes[i as usize].g);
        for Reverse((f, steps, id)) in self.queue.iter() {
            let n = &self.table.nodes[*id as usize];
            if n.closed || (*f, *steps) != (self.f(n), n.steps) {
                continue;
            }
            best = best.min(n.g.saturating_add(n.h));
        }
        best
    }

    fn expand(&mut self, id: u32, node: Node) {
        let ba = self.ba;
        let mut x = std::mem::take(&mut self.x);
        let b = self.codec.decode(join(node.key), &mut x);
        let accepting = ba.states[b as usize].accepting;
        let alpha = self.goal.alpha;
        if node.phase == Phase::Prefix && (self.goal.mode == LassoMode::Free || accepting) {
            let phase = if accepting {
                Phase::Accepted
            } else {
                Phase::Open
            };
            self.offer(join(node.key), id, phase, node.g, 0, node.steps, id, |s| {
                s.heuristic.set_entry(&x);
                s.heuristic.set_config(&x);
                s.heuristic.cycle(b, b, accepting)
            });
        }
        // The entry of a cycle node.
        let (entry_key, entry_g) = if node.phase == Phase::Prefix {
            (0, 0)
        } else {
            let e = self.table.nodes[node.entry as usize];
            let mut v = std::mem::take(&mut self.v);
            self.codec.decode(join(e.key), &mut v);
            self.heuristic.set_entry(&v);
            self.v = v;
            (join(e.key), e.g)
        };
        let mut steps = std::mem::take(&mut self.steps);
        self.moves
            .successors(&x, &ba.states[b as usize], &mut steps);
        let mut y = std::mem::take(&mut self.y);
        let mut targets: Vec<u32> = Vec::new();
        for st in &steps {
            targets.clear();
            for e in &ba.states[b as usize].edges {
                if e.label.matches(st.letter) {
                    targets.push(e.target.0);
                }
            }
            targets.sort_unstable();
            targets.dedup();
            unpack(st.config, &mut y);
            let cost = node.cost + st.cost;
            for &t in &targets {
                let key = self.codec.encode(&y, t);
                let steps = node.steps + 1;
                match node.phase {
                    Phase::Prefix => {
                        self.offer(
                            key,
                            NONE,
                            Phase::Prefix,
                            cost * 1000,
                            cost,
                            steps,
                            id,
                            |s| {
                                s.heuristic.set_config(&y);
                                s.heuristic.prefix(t)
                            },
                        );
                    }
                    Phase::Open | Phase::Accepted => {
                        let accepted =
                            node.phase == Phase::Accepted || ba.states[t as usize].accepting;
                        let g = entry_g + alpha * cost;
                        if accepted && key == entry_key {
                            self.offer(0, node.entry, Phase::Goal, g, cost, steps, id, |_| Some(0));
                            continue;
                        }
                        let phase = if accepted {
                            Phase::Accepted
                        } else {
                            Phase::Open
                        };
                        let entry_state =
                            (entry_key >> (self.codec.n as u32 * self.codec.region_bits)) as u32;
                        self.offer(key, node.entry, phase, g, cost, steps, id, |s| {
                            s.heuristic.set_config(&y);
                            s.heuristic.cycle(t, entry_state, accepted)
                        });
                    }
                    Phase::Goal => unreachable!("goals are not expanded"),
                }
            }
        }
        self.y = y;
        self.x = x;
        self.steps = steps;
    }

    /// The lasso a goal node closes.
    fn lasso(&self, goal: u32) -> Lasso {
        let nodes = &self.table.nodes;
        let g = nodes[goal as usize];
        let mut cycle = Vec::new();
        let mut i = g.parent;
        let mut regions = vec![0u16; self.codec.n];
        while nodes[i as usize].phase != Phase::Prefix {
            self.codec.decode(join(nodes[i as usize].key), &mut regions);
            cycle.push(regions.clone());
            i = nodes[i as usize].parent;
        }
        cycle.reverse();
        let entry = nodes[g.entry as usize];
        let mut prefix = Vec::new();
        let mut i = entry.parent;
        while i != NONE {
            self.codec.decode(join(nodes[i as usize].key), &mut regions);
            prefix.push(regions.clone());
            i = nodes[i as usize].parent;
        }
        prefix.reverse();
        Lasso {
            prefix,
            cycle,
            prefix_cost: entry.cost,
            cycle_cost: g.cost,
            objective: g.g,
            steps: g.steps,
        }
    }
}

fn unpack(c: crate::team::Config, out: &mut [u16]) {
    let mut key = c.0;
    for r in out.iter_mut() {
        *r = (key & 0xffff) as u16 - 1;
        key >>= 16;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codec_round_trips() {
        let c = Codec::new(4, 400, 13).unwrap();
        let mut out = [0u16; 4];
        for (rs, b) in [([0u16, 1, 2, 3], 0u32), ([5, 77, 300, 399], 12)] {
            let k = c.encode(&rs, b);
            assert_eq!(c.decode(k, &mut out), b);
            assert_eq!(out, rs);
        }
        assert!(Codec::new(8, 65535, 2).is_none());
        assert!(Codec::new(8, 16383, 65535).is_some());
    }
}
