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
//! [`crate::bounds::heuristic`] guide the search; a state whose bound is infinite is
//! never expanded. States are reopened when a cheaper way to them turns up,
//! so the result is optimal for any admissible bound. With a weight W > 1
//! on the bound, the first goal is within a factor W of the optimum.
//!
//! A step of the team is made one robot at a time (operator
//! decomposition): each partial assignment is a node with its own bound,
//! so of the up to 5ⁿ joint moves only the promising ones are followed and
//! stored. Partial nodes are not merged; whole steps are, in a hash table
//! keyed by the product state.
//!
//! A node stores its product state as one word: the canonical regions (see
//! [`crate::model::team::Layout`]), a few bits each, and the automaton state
//! ([`Codec`]).

mod store;

use crate::bounds::heuristic::Heuristic;
use crate::limits::{Limits, Progress};
use crate::model::moves::Moves;
use crate::model::team::TeamSpec;
use ltlteam_automata::Buchi;
use ltlteam_env::{Environment, LassoMode};
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::hash::{Hash, Hasher};
use store::{tag, Codec, Slot, Table, DEAD};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Prefix = 0,
    Open = 1,
    Accepted = 2,
    Goal = 3,
}

const NONE: u32 = u32::MAX;
/// Queue entries for partial nodes carry this bit.
const PARTIAL: u32 = 1 << 31;
/// At most this many nodes of each kind: the entry and the phase share a
/// word in the table.
const MAX_NODES: usize = 1 << 30;
/// Progress goes out every this many pops (the limits and the budget
/// are checked every 4096).
pub(crate) const PROGRESS_POPS: usize = 1024;

/// A product state reached, in one phase (and, on the cycle, from one
/// entry).
#[derive(Clone, Copy, Debug)]
struct Node<const W: usize> {
    key: [u64; W],
    /// Objective so far, millionths. The cost of the phase so far follows
    /// from it ([`Search::phase_cost`]).
    g: u64,
    /// The bound on the rest, millionths ([`DEAD`] when infinite).
    h: u64,
    entry: u32,
    parent: u32,
    steps: u32,
    /// The bound on the steps of the rest.
    hs: u32,
    phase: Phase,
    closed: bool,
}

/// A step in the making (operator decomposition): the robots of a node's
/// configuration are moved one at a time, and each partial assignment is a
/// node of its own with its own bound, so that only promising moves are
/// followed. Partial nodes form trees under their node and are not merged.
#[derive(Clone, Copy, Debug)]
struct Partial {
    /// The node whose step this is.
    node: u32,
    /// The previous partial node (for robot `level - 2`), or [`NONE`].
    prev: u32,
    /// The region robot `level - 1` moves to.
    target: u16,
    /// How many robots have moved.
    level: u16,
    closed: bool,
    /// Cost of the moves so far, thousandths.
    cost: u64,
    letter: u64,
    alive: u64,
    /// The node's objective when this was made: stale once it improves.
    base: u64,
    h: u64,
    hs: u32,
}

/// Bytes one stored state takes with `W` words a state: the node and its
/// table slot at the table's usual load.
pub const fn bytes_per_state<const W: usize>() -> u64 {
    (std::mem::size_of::<Node<W>>() + std::mem::size_of::<Slot<W>>() * 8 / 7 + 1) as u64
}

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

/// A lasso of configurations (canonical regions).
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
    /// Product states expanded.
    pub expanded: usize,
    /// Product states stored.
    pub stored: usize,
    /// Partial nodes (steps in the making) stored.
    pub partial: usize,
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
    /// The search stored more than the budget it was given: exploring the
    /// whole product is cheaper.
    OverBudget,
}

/// A queue entry, ordered by its fields in turn: the estimate of the
/// objective, then of the steps, then the deeper entry first (smaller
/// bound), then the older.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Queued {
    /// The estimate of the lasso's objective through this entry.
    f: u64,
    /// The estimate of its synchronous steps.
    steps: u32,
    /// The bound on the rest.
    h: u64,
    /// The node, or with [`PARTIAL`] set, the partial node.
    id: u32,
}

impl Queued {
    /// The partial node's index, when the entry is one.
    fn partial(&self) -> Option<usize> {
        (self.id & PARTIAL != 0).then_some((self.id & !PARTIAL) as usize)
    }
}

/// What a step being made needs to know of its node.
struct StepContext<const W: usize, const R: usize> {
    id: u32,
    node: Node<W>,
    b: u32,
    x: [u16; R],
    /// For a cycle node: its entry's configuration, words, objective and
    /// automaton state.
    entry: [u16; R],
    entry_key: [u64; W],
    entry_g: u64,
    entry_state: u32,
}

/// The search over one mission.
pub struct Search<'a, const W: usize, const R: usize> {
    ba: &'a Buchi,
    codec: Codec<W>,
    n: usize,
    moves: Moves<'a>,
    heuristic: Heuristic,
    goal: Goal,
    table: Table<W>,
    partials: Vec<Partial>,
    queue: BinaryHeap<Reverse<Queued>>,
    incumbent: Option<u32>,
    figures: Figures,
    budget: usize,
    /// Scratch: one robot's moves.
    options: Vec<(u16, u64)>,
    /// A cost passed [`COST_GUARD`]: 64-bit sums are no longer exact, and
    /// the explicit search (128 bits) takes over.
    saturated: bool,
}

/// Costs (millionths) from which the search's 64-bit sums could overflow.
const COST_GUARD: u64 = u64::MAX / 8;

/// What [`search`] reports besides the result.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    /// The search's figures at the end.
    pub figures: Figures,
    /// Bytes one stored state takes at the width chosen.
    pub bytes_per_state: u64,
}

/// The widest team the search holds, in robots.
pub const MAX_ROBOTS: usize = 256;

/// One search at `W` words a state for up to `R` robots.
#[allow(clippy::too_many_arguments)]
fn run_at<const W: usize, const R: usize>(
    env: &Environment,
    ba: &Buchi,
    spec: &TeamSpec<'_>,
    config: SearchConfig<'_>,
    limits: &Limits,
    progress: &mut dyn FnMut(Progress),
) -> Option<(Searched, Run)> {
    let mut s = Search::<W, R>::new(env, ba, spec, config.heuristic, config.goal)?;
    if let Some(b) = config.budget {
        s.set_budget(b);
    }
    let searched = s.run(config.start, limits, progress);
    let run = Run {
        figures: s.figures(),
        bytes_per_state: bytes_per_state::<W>(),
    };
    Some((searched, run))
}

/// What one A* search is asked: its bounds, its goal, where it starts, and
/// how much it may store.
pub struct SearchConfig<'a> {
    /// The bounds, prepared for the team and the automaton.
    pub heuristic: Heuristic,
    /// The objective, the lasso mode and the weight on the bounds.
    pub goal: Goal,
    /// Give up with [`Searched::OverBudget`] past this many states.
    pub budget: Option<usize>,
    /// The fewest 64-bit words a state takes: [`SearchConfig::NARROWEST`]
    /// unless a wider layout is wanted (a test runs one search at every
    /// width).
    pub min_words: usize,
    /// The start configuration, canonical.
    pub start: &'a [u16],
}

impl SearchConfig<'_> {
    /// The narrowest state layout: two 64-bit words.
    pub const NARROWEST: usize = 2;
}

/// The widths the search comes in: words a state, and robots.
const WIDTHS: [(usize, usize); 6] = [
    (2, 8),
    (4, 16),
    (8, 32),
    (16, 64),
    (32, 128),
    (64, MAX_ROBOTS),
];

/// The words a state of `n` robots over `regions` regions and an automaton
/// of `states` states takes: the narrowest width that holds it, if any.
pub fn words(n: usize, regions: usize, states: usize) -> Option<usize> {
    let bits = |x: usize| (usize::BITS - x.max(1).leading_zeros()) as usize;
    let need = n * bits(regions) + bits(states);
    WIDTHS
        .iter()
        .find(|&&(w, r)| n <= r && need <= 64 * w)
        .map(|&(w, _)| w)
}

/// Searches as `config` says, with the narrowest state words that hold the
/// team, but at least `config.min_words`: two words (eight robots of 16-bit
/// regions) as the fast path, then 4, 8, 16, 32 or 64. `None` when even the
/// widest does not hold it.
pub fn search(
    env: &Environment,
    ba: &Buchi,
    spec: &TeamSpec<'_>,
    config: SearchConfig<'_>,
    limits: &Limits,
    progress: &mut dyn FnMut(Progress),
) -> Option<(Searched, Run)> {
    let w = words(spec.n(), env.regions.len(), ba.states.len())?.max(config.min_words);
    match w {
        2 => run_at::<2, 8>(env, ba, spec, config, limits, progress),
        3..=4 => run_at::<4, 16>(env, ba, spec, config, limits, progress),
        5..=8 => run_at::<8, 32>(env, ba, spec, config, limits, progress),
        9..=16 => run_at::<16, 64>(env, ba, spec, config, limits, progress),
        17..=32 => run_at::<32, 128>(env, ba, spec, config, limits, progress),
        _ => run_at::<64, MAX_ROBOTS>(env, ba, spec, config, limits, progress),
    }
}

fn weigh(h: u64, weight: u64) -> u64 {
    if weight == 1000 {
        h
    } else {
        (h as u128 * weight as u128 / 1000).min(u64::MAX as u128 / 2) as u64
    }
}

impl<'a, const W: usize, const R: usize> Search<'a, W, R> {
    /// A search for the team `spec`; `None` when a state does not fit one
    /// word.
    pub fn new(
        env: &'a Environment,
        ba: &'a Buchi,
        spec: &'a TeamSpec<'a>,
        heuristic: Heuristic,
        goal: Goal,
    ) -> Option<Search<'a, W, R>> {
        let n = spec.n();
        if n > R {
            return None;
        }
        let codec = Codec::new(n, env.regions.len(), ba.states.len())?;
        Some(Search {
            ba,
            codec,
            n,
            moves: Moves::new(spec),
            heuristic,
            goal,
            table: Table {
                nodes: Vec::new(),
                index: hashbrown::HashTable::new(),
            },
            partials: Vec::new(),
            queue: BinaryHeap::new(),
            incumbent: None,
            figures: Figures::default(),
            budget: usize::MAX,
            saturated: false,
            options: Vec::new(),
        })
    }

    /// Gives up with [`Searched::OverBudget`] once the states stored, plus
    /// the partial nodes counted a robot's move each, pass `states`.
    pub fn set_budget(&mut self, states: usize) {
        self.budget = states;
    }

    /// The figures so far.
    pub fn figures(&self) -> Figures {
        Figures {
            stored: self.table.nodes.len(),
            partial: self.partials.len(),
            bytes: self
                .table
                .bytes(self.partials.capacity(), self.queue.capacity())
                + self.heuristic.memo_bytes(),
            ..self.figures
        }
    }

    fn estimate(&self, g: u64, h: u64, steps: u32, hs: u32) -> (u64, u32) {
        (
            g.saturating_add(weigh(h, self.goal.weight)),
            steps.saturating_add(hs),
        )
    }

    /// The queue entry a node or partial node has now.
    fn queued(&self, id: u32) -> Queued {
        if id & PARTIAL != 0 {
            let p = &self.partials[(id & !PARTIAL) as usize];
            let n = &self.table.nodes[p.node as usize];
            let (f, fs) = self.estimate(self.partial_g(p), p.h, n.steps, p.hs);
            Queued {
                f,
                steps: fs,
                h: p.h,
                id,
            }
        } else {
            let n = &self.table.nodes[id as usize];
            let (f, fs) = self.estimate(n.g, n.h, n.steps, n.hs);
            Queued {
                f,
                steps: fs,
                h: n.h,
                id,
            }
        }
    }

    /// Whether a queue entry still describes its node.
    fn current(&self, q: &Queued) -> bool {
        if let Some(pid) = q.partial() {
            let p = &self.partials[pid];
            !p.closed && self.table.nodes[p.node as usize].g == p.base
        } else {
            let n = &self.table.nodes[q.id as usize];
            !n.closed && (q.f, q.steps) == self.estimate(n.g, n.h, n.steps, n.hs)
        }
    }

    /// The cost (thousandths) of a node's phase so far: its objective is
    /// 1000 times its prefix cost, or its entry's objective plus the suffix
    /// weight times its cycle cost.
    fn phase_cost(&self, node: &Node<W>) -> u64 {
        if node.phase == Phase::Prefix {
            node.g / 1000
        } else {
            let entry = self.table.nodes[node.entry as usize].g;
            (node.g - entry) / self.goal.alpha
        }
    }

    /// The weight of a move in the phase of `node`, thousandths.
    fn move_weight(&self, node: &Node<W>) -> u64 {
        if node.phase == Phase::Prefix {
            1000
        } else {
            self.goal.alpha
        }
    }

    fn partial_g(&self, p: &Partial) -> u64 {
        let n = &self.table.nodes[p.node as usize];
        p.base + self.move_weight(n) * p.cost
    }

    /// Offers a node; `bound` computes its bounds when it is new.
    #[allow(clippy::too_many_arguments)]
    fn offer(
        &mut self,
        key: [u64; W],
        entry: u32,
        phase: Phase,
        g: u64,
        steps: u32,
        parent: u32,
        bound: impl FnOnce(&mut Self) -> Option<(u64, u32)>,
    ) {
        if g >= COST_GUARD {
            self.saturated = true;
            return;
        }
        let t = tag(entry, phase);
        let id = match self.table.find(&key, t) {
            Some(slot) if g > slot.g => return,
            Some(slot) => {
                let id = slot.id;
                let n = &mut self.table.nodes[id as usize];
                if n.h == DEAD || (g, steps) >= (n.g, n.steps) {
                    return;
                }
                n.g = g;
                n.steps = steps;
                n.parent = parent;
                n.closed = false;
                self.table.set_g(&key, t, g);
                id
            }
            None => {
                let (h, hs) = bound(self).unwrap_or((DEAD, 0));
                let id = self.table.insert(Node {
                    key,
                    g,
                    h,
                    hs,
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
        if phase == Phase::Goal {
            let better = self.incumbent.is_none_or(|b| {
                let b = &self.table.nodes[b as usize];
                (g, steps) < (b.g, b.steps)
            });
            if better {
                self.incumbent = Some(id);
            }
        }
        let q = self.queued(id);
        self.queue.push(Reverse(q));
    }

    /// Runs from `start` (canonical) until a goal, exhaustion or a
    /// limit.
    pub fn run(
        &mut self,
        start: &[u16],
        limits: &Limits,
        progress: &mut dyn FnMut(Progress),
    ) -> Searched {
        let ba = self.ba;
        let letter = self.moves.spec().letter_of(start);
        for b in ba.targets(ba.initial, letter) {
            let key = self.codec.encode(start, b);
            self.offer(key, NONE, Phase::Prefix, 0, 0, NONE, |s| {
                s.heuristic.at(start).prefix(b)
            });
        }
        let mut pops = 0usize;
        // `--max-states` holds at every state, not only at the periodic
        // checks.
        let state_cap = limits.max_states.unwrap_or(usize::MAX);
        while let Some(Reverse(q)) = self.queue.pop() {
            if self.saturated {
                return Searched::OverBudget;
            }
            if !self.current(&q) {
                continue;
            }
            // A lasso found already that costs no more than every open
            // entry's bound is optimal: the entries left could only tie it
            // (with fewer steps), so the search ends here.
            if self.goal.weight == 1000 {
                if let Some(i) = self.incumbent {
                    let g = self.table.nodes[i as usize].g;
                    if g <= q.f {
                        return Searched::Found(self.lasso(i), g);
                    }
                }
            }
            pops += 1;
            // The clock between the full checks: a large team's pop can
            // take a millisecond.
            if pops % 64 == 0 {
                if let Some(reason) = limits.due() {
                    let bound = self.open_bound(Some(q));
                    let best = self.incumbent.map(|i| self.lasso(i));
                    return Searched::Stopped(best, bound, reason);
                }
            }
            // Progress goes out more often than the checks below, whose
            // points decide where a search stops (and must not move).
            if pops % PROGRESS_POPS == 1 {
                let figures = self.figures();
                progress(Progress {
                    states: figures.stored,
                    bytes: figures.bytes,
                    best: self
                        .incumbent
                        .map(|i| self.table.nodes[i as usize].g as u128),
                    bound: Some(q.f as u128 * 1000 / self.goal.weight as u128),
                });
            }
            if pops % 4096 == 1 || self.table.nodes.len() > state_cap {
                let figures = self.figures();
                if figures.stored + figures.partial / self.n > self.budget {
                    return Searched::OverBudget;
                }
                let too_many = (figures.stored.max(figures.partial) >= MAX_NODES)
                    .then(|| format!("the search passed {MAX_NODES} states"));
                if let Some(reason) =
                    too_many.or_else(|| limits.reached(figures.stored, figures.bytes))
                {
                    let bound = self.open_bound(Some(q));
                    let best = self.incumbent.map(|i| self.lasso(i));
                    return Searched::Stopped(best, bound, reason);
                }
            }
            if let Some(pid) = q.partial() {
                self.partials[pid].closed = true;
                self.expand_partial(pid as u32);
                continue;
            }
            let id = q.id;
            let node = self.table.nodes[id as usize];
            self.table.nodes[id as usize].closed = true;
            if node.phase == Phase::Goal {
                let bound = if self.goal.weight == 1000 {
                    node.g
                } else {
                    self.open_bound(None).min(node.g)
                };
                return Searched::Found(self.lasso(id), bound);
            }
            self.figures.expanded += 1;
            self.expand(id, node);
        }
        if self.saturated {
            return Searched::OverBudget;
        }
        Searched::Exhausted
    }

    /// The least bound over the open nodes (and `popped`): no lasso costs
    /// less.
    fn open_bound(&self, popped: Option<Queued>) -> u64 {
        let mut best = self
            .incumbent
            .map_or(u64::MAX, |i| self.table.nodes[i as usize].g);
        // Unweighted, an entry's key is its bound and the current entry
        // just popped has the least: no scan of the queue (tens of
        // millions of entries for a large team, seconds past the limit).
        if let (1000, Some(q)) = (self.goal.weight, popped.as_ref()) {
            if self.current(q) {
                return best.min(q.f);
            }
        }
        for q in self.queue.iter().map(|r| &r.0).chain(popped.as_ref()) {
            if !self.current(q) {
                continue;
            }
            let (g, h) = if let Some(pid) = q.partial() {
                let p = &self.partials[pid];
                (self.partial_g(p), p.h)
            } else {
                let n = &self.table.nodes[q.id as usize];
                (n.g, n.h)
            };
            best = best.min(g.saturating_add(h));
        }
        best
    }

    fn context(&mut self, id: u32, node: Node<W>) -> StepContext<W, R> {
        let mut x = [0u16; R];
        let b = self.codec.decode(&node.key, &mut x[..self.n]);
        let mut entry = [0u16; R];
        let (entry_key, entry_g, entry_state) = if node.phase == Phase::Prefix {
            ([0; W], 0, 0)
        } else {
            let e = self.table.nodes[node.entry as usize];
            let bv = self.codec.decode(&e.key, &mut entry[..self.n]);
            (e.key, e.g, bv)
        };
        self.moves
            .prepare(&x[..self.n], &self.ba.states[b as usize]);
        StepContext {
            id,
            node,
            b,
            x,
            entry,
            entry_key,
            entry_g,
            entry_state,
        }
    }

    fn expand(&mut self, id: u32, node: Node<W>) {
        let ctx = self.context(id, node);
        let b = ctx.b;
        let accepting = self.ba.states[b as usize].accepting;
        if node.phase == Phase::Prefix && (self.goal.mode == LassoMode::Free || accepting) {
            let phase = if accepting {
                Phase::Accepted
            } else {
                Phase::Open
            };
            let x = &ctx.x[..self.n];
            self.offer(node.key, id, phase, node.g, node.steps, id, |s| {
                s.heuristic.in_cycle(x, x).cycle(b, b, accepting)
            });
        }
        if self.ba.states[b as usize].edges.is_empty() {
            return;
        }
        let targets = [0u16; R];
        let alive = self.moves.all_edges();
        self.extend(&ctx, NONE, &targets, 0, 0, 0, alive);
    }

    fn expand_partial(&mut self, pid: u32) {
        let p = self.partials[pid as usize];
        let node = self.table.nodes[p.node as usize];
        let ctx = self.context(p.node, node);
        let mut targets = [0u16; R];
        let mut at = pid;
        while at != NONE {
            let q = &self.partials[at as usize];
            targets[q.level as usize - 1] = q.target;
            at = q.prev;
        }
        self.extend(
            &ctx,
            pid,
            &targets,
            p.level as usize,
            p.cost,
            p.letter,
            p.alive,
        );
    }

    /// Moves robot `i`, given the moves of robots `0..i`: a partial node
    /// each, or, for the last robot, the product states the step reaches.
    #[allow(clippy::too_many_arguments)]
    fn extend(
        &mut self,
        ctx: &StepContext<W, R>,
        prev: u32,
        targets: &[u16; R],
        i: usize,
        cost: u64,
        letter: u64,
        alive: u64,
    ) {
        let n = self.n;
        let x = &ctx.x[..n];
        let mut options = std::mem::take(&mut self.options);
        options.clear();
        options.extend(self.moves.moves_from(i, x[i]));
        for &(q, c) in &options {
            let Some((letter2, alive2)) = self.moves.admit(x, &targets[..i], i, q, letter, alive)
            else {
                continue;
            };
            let mut t = *targets;
            t[i] = q;
            if i + 1 == n {
                self.complete(ctx, &t[..n], cost + c, letter2, alive2);
                continue;
            }
            // The robots that moved are where they went; the others have
            // yet to move.
            let mut mixed = ctx.x;
            mixed[..=i].copy_from_slice(&t[..=i]);
            let node = ctx.node;
            let bound = if node.phase == Phase::Prefix {
                self.heuristic.at(&mixed[..n]).prefix(ctx.b)
            } else {
                self.heuristic.in_cycle(&mixed[..n], &ctx.entry[..n]).cycle(
                    ctx.b,
                    ctx.entry_state,
                    node.phase == Phase::Accepted,
                )
            };
            let Some((h, hs)) = bound else { continue };
            let pid = self.partials.len() as u32;
            self.partials.push(Partial {
                node: ctx.id,
                prev,
                target: q,
                level: (i + 1) as u16,
                closed: false,
                cost: cost + c,
                letter: letter2,
                alive: alive2,
                base: node.g,
                h,
                hs,
            });
            let qd = self.queued(pid | PARTIAL);
            self.queue.push(Reverse(qd));
        }
        self.options = options;
    }

    /// A whole step: the product states it reaches.
    fn complete(&mut self, ctx: &StepContext<W, R>, t: &[u16], cost: u64, letter: u64, alive: u64) {
        let ba = self.ba;
        let node = ctx.node;
        let mut y = [0u16; R];
        let y = &mut y[..self.n];
        y.copy_from_slice(t);
        self.moves.spec().layout.canonicalize(y);
        let y: &[u16] = y;
        let edges = &ba.states[ctx.b as usize].edges;
        let mut next: Vec<u32> = if self.moves.wide() {
            edges
                .iter()
                .filter(|e| e.label.matches(letter))
                .map(|e| e.target.0)
                .collect()
        } else {
            let mut out = Vec::new();
            let mut bits = alive;
            while bits != 0 {
                out.push(edges[bits.trailing_zeros() as usize].target.0);
                bits &= bits - 1;
            }
            out
        };
        next.sort_unstable();
        next.dedup();
        let cost = self.phase_cost(&node).saturating_add(cost);
        let steps = node.steps + 1;
        for t in next {
            let key = self.codec.encode(y, t);
            match node.phase {
                Phase::Prefix => {
                    self.offer(
                        key,
                        NONE,
                        Phase::Prefix,
                        cost.saturating_mul(1000),
                        steps,
                        ctx.id,
                        |s| s.heuristic.at(y).prefix(t),
                    );
                }
                Phase::Open | Phase::Accepted => {
                    let accepted = node.phase == Phase::Accepted || ba.states[t as usize].accepting;
                    let g = ctx
                        .entry_g
                        .saturating_add(self.goal.alpha.saturating_mul(cost));
                    if accepted && key == ctx.entry_key {
                        self.offer([0; W], node.entry, Phase::Goal, g, steps, ctx.id, |_| {
                            Some((0, 0))
                        });
                        continue;
                    }
                    let phase = if accepted {
                        Phase::Accepted
                    } else {
                        Phase::Open
                    };
                    let entry_state = ctx.entry_state;
                    let entry = &ctx.entry[..self.n];
                    self.offer(key, node.entry, phase, g, steps, ctx.id, |s| {
                        s.heuristic
                            .in_cycle(y, entry)
                            .cycle(t, entry_state, accepted)
                    });
                }
                Phase::Goal => unreachable!("goals are not expanded"),
            }
        }
    }

    /// The lasso a goal node closes.
    fn lasso(&self, goal: u32) -> Lasso {
        let nodes = &self.table.nodes;
        let g = nodes[goal as usize];
        let mut cycle = Vec::new();
        let mut i = g.parent;
        let mut regions = vec![0u16; self.n];
        while nodes[i as usize].phase != Phase::Prefix {
            self.codec.decode(&nodes[i as usize].key, &mut regions);
            cycle.push(regions.clone());
            i = nodes[i as usize].parent;
        }
        cycle.reverse();
        let entry = nodes[g.entry as usize];
        let mut prefix = Vec::new();
        let mut i = entry.parent;
        while i != NONE {
            self.codec.decode(&nodes[i as usize].key, &mut regions);
            prefix.push(regions.clone());
            i = nodes[i as usize].parent;
        }
        prefix.reverse();
        Lasso {
            prefix,
            cycle,
            prefix_cost: self.phase_cost(&entry),
            cycle_cost: self.phase_cost(&g),
            objective: g.g,
            steps: g.steps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codec_round_trips() {
        let c = Codec::<2>::new(4, 400, 13).unwrap();
        let mut out = [0u16; 4];
        for (rs, b) in [([0u16, 1, 2, 3], 0u32), ([5, 77, 300, 399], 12)] {
            let k = c.encode(&rs, b);
            assert_eq!(c.decode(&k, &mut out), b);
            assert_eq!(out, rs);
        }
        assert!(Codec::<2>::new(8, 65535, 2).is_none());
        assert!(Codec::<2>::new(8, 16383, 65535).is_some());
        // Wide states straddle words: 40 robots of 11 bits and 7 bits of
        // automaton state in 8 words.
        let c = Codec::<8>::new(40, 2000, 100).unwrap();
        let rs: Vec<u16> = (0..40).map(|i| (i * 97 % 2000) as u16).collect();
        let mut out = vec![0u16; 40];
        let k = c.encode(&rs, 99);
        assert_eq!(c.decode(&k, &mut out), 99);
        assert_eq!(out, rs);
        assert!(Codec::<4>::new(40, 2000, 100).is_none());
    }

    /// One corpus mission searched at every width: the same result and the
    /// same figures but for the bytes.
    #[test]
    fn every_width_searches_alike() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/missions");
        let mut names: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
            .collect();
        names.sort();
        let mut compared = 0;
        for path in names.iter().step_by(4) {
            let m = ltlteam_env::parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap();
            let model = crate::task_model(&m, None).unwrap();
            let spec = model.team(&m);
            let ba = &model.automaton;
            let alpha = m.objective.suffix_weight;
            if alpha == 0 || alpha > 1_000_000 {
                continue;
            }
            let goal = Goal {
                alpha,
                mode: m.objective.lasso,
                weight: 1000,
            };
            let start = spec.start(&m);
            let limits = Limits::default();
            let h = || Heuristic::new(&spec, ba, &model.atom_regions, alpha);
            let env = &m.environment;
            let run = |words: usize| {
                let config = SearchConfig {
                    heuristic: h(),
                    goal,
                    budget: None,
                    min_words: words,
                    start: &start,
                };
                let (s, run) =
                    search(env, ba, &spec, config, &limits, &mut |_| {}).expect("the team fits");
                (
                    s,
                    run.figures.expanded,
                    run.figures.stored,
                    run.figures.partial,
                )
            };
            let narrow = run(2);
            let wide = run(16);
            assert_eq!(narrow, wide, "{}", path.display());
            compared += 1;
        }
        assert!(compared > 20, "{compared}");
    }
}
