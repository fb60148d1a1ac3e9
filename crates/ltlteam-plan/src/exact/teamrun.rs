//! The exact search for the team-run objective: over lassos u v^ω of team
//! configurations whose word the automaton accepts, the least
//! cost(u) + α · cost(v), v one traversal of the cycle, however many passes
//! through the automaton the cycle's word needs and wherever the prefix
//! ends (docs/plan-format.md, "The objective").
//!
//! The automaton is used only as an acceptor, through the effect of the
//! cycle's word on it: a relation between its states, each pair with a
//! flag for "an accepting state was passed" (the transition monoid of the
//! automaton, as in Büchi's complementation and in the emptiness checks of
//! lasso-shaped words). Relations compose letter by letter, so the search
//! is a shortest-path problem:
//!
//! - prefix nodes (configuration, automaton state after reading it), as in
//!   the product;
//! - cycle nodes (entry configuration, entry state, configuration, the
//!   relation of the cycle's word read so far), entered at any prefix node
//!   at no cost;
//! - a cycle closes when it steps back onto its entry configuration with a
//!   relation under which the entry state reaches a cycle of the relation's
//!   graph that passes an accepting state (any number of passes of the
//!   team cycle, charged once).
//!
//! Free lassos only: with `lasso: accepting` the objective is the paper's
//! cut, the product's (docs/plan-format.md).
//!
//! A* over (objective so far plus a bound on the rest, steps), ties by
//! discovery order, so the result is deterministic; without bounds it is
//! Dijkstra's search. The bounds ([`crate::bounds::heuristic`]: the robots walk
//! independently) hold for team runs, not only for the product's lassos,
//! and need not be consistent: a node found cheaper is opened again. Given the objective
//! of a known run, only cheaper nodes are kept, and running out of them
//! proves that run optimal. The least key left in the queue when a budget
//! or a limit stops the search is a lower bound on the optimum.

use crate::bounds::heuristic::Heuristic;
use crate::limits::{Limits, Progress};
use crate::model::quotient::Team;
use crate::model::team::Config;
use ltlteam_automata::{Buchi, StateId};
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The most automaton states the relations are kept for (one bit each).
pub const MAX_STATES: usize = 64;

/// An optimal team lasso: canonical configurations of the prefix (up to,
/// not including, the cycle's first) and of one traversal of the cycle.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TeamLasso {
    /// The prefix's configurations.
    pub prefix: Vec<Config>,
    /// The cycle's configurations, from its first.
    pub cycle: Vec<Config>,
    /// The prefix's move cost, thousandths.
    pub prefix_cost: u64,
    /// One traversal's move cost, thousandths.
    pub cycle_cost: u64,
}

/// What the search found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Searched {
    /// An optimal lasso and its objective (millionths).
    Found(TeamLasso, u128),
    /// No team lasso satisfies the task.
    Infeasible,
    /// No team lasso costs less than the objective given as
    /// [`Settings::upper`]: a run of that objective is optimal.
    NoneCheaper,
    /// The search stored more nodes than its budget, or a limit stopped
    /// it: a proven lower bound on the optimum (millionths), and the
    /// limit's reason if a limit it was.
    Stopped(u128, Option<String>),
}

/// A relation of automaton states: for each state, the states a word leads
/// it to, and those among them reached through an accepting state.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct Relation {
    reach: Box<[u64]>,
    through: Box<[u64]>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Key {
    Prefix {
        config: Config,
        state: u32,
    },
    Cycle {
        entry: Config,
        state: u32,
        config: Config,
        relation: u32,
    },
}

struct Node {
    key: Key,
    parent: u32,
    /// Objective so far (millionths) and steps.
    cost: (u128, u32),
    /// The objective so far plus the bound on the rest.
    f: u128,
    /// For a cycle node: the bound (millionths) on its whole cycle, from
    /// its entry.
    floor: u64,
    /// Move cost of the prefix and of the cycle so far (thousandths).
    prefix_cost: u64,
    cycle_cost: u64,
}

const NONE: u32 = u32::MAX;

struct Relations<'a> {
    ba: &'a Buchi,
    accepting: u64,
    list: Vec<Relation>,
    index: FxHashMap<Relation, u32>,
    step: FxHashMap<(u32, u64), u32>,
    accepted: FxHashMap<(u32, u32), bool>,
}

impl<'a> Relations<'a> {
    fn new(ba: &'a Buchi) -> Relations<'a> {
        let n = ba.states.len();
        let accepting = (0..n)
            .filter(|&q| ba.states[q].accepting)
            .fold(0u64, |m, q| m | 1 << q);
        let identity = Relation {
            reach: (0..n).map(|q| 1u64 << q).collect(),
            through: vec![0u64; n].into_boxed_slice(),
        };
        let mut r = Relations {
            ba,
            accepting,
            list: Vec::new(),
            index: FxHashMap::default(),
            step: FxHashMap::default(),
            accepted: FxHashMap::default(),
        };
        r.intern(identity);
        r
    }

    fn intern(&mut self, rel: Relation) -> u32 {
        if let Some(&id) = self.index.get(&rel) {
            return id;
        }
        let id = self.list.len() as u32;
        self.list.push(rel.clone());
        self.index.insert(rel, id);
        id
    }

    /// The states `q` goes to on `letter`.
    fn image(&self, q: usize, letter: u64) -> u64 {
        self.ba.states[q]
            .edges
            .iter()
            .filter(|e| e.label.matches(letter))
            .fold(0u64, |m, e| m | 1 << e.target.0)
    }

    /// The relation `id` followed by one letter.
    fn then(&mut self, id: u32, letter: u64) -> u32 {
        if let Some(&out) = self.step.get(&(id, letter)) {
            return out;
        }
        let n = self.ba.states.len();
        let images: Vec<u64> = (0..n).map(|q| self.image(q, letter)).collect();
        let over = |set: u64| -> u64 {
            (0..n)
                .filter(|&q| set >> q & 1 == 1)
                .fold(0u64, |m, q| m | images[q])
        };
        let rel = &self.list[id as usize];
        let mut reach = vec![0u64; n];
        let mut through = vec![0u64; n];
        for q in 0..n {
            let next = over(rel.reach[q]);
            reach[q] = next;
            through[q] = over(rel.through[q]) | (next & self.accepting);
        }
        let out = self.intern(Relation {
            reach: reach.into_boxed_slice(),
            through: through.into_boxed_slice(),
        });
        self.step.insert((id, letter), out);
        out
    }

    /// Whether the lasso whose cycle has relation `id`, entered in
    /// automaton state `p`, is accepted: `p` reaches, through the
    /// relation's graph, an edge passing an accepting state that lies on a
    /// cycle of the graph.
    fn accepts(&mut self, id: u32, p: u32) -> bool {
        if let Some(&a) = self.accepted.get(&(id, p)) {
            return a;
        }
        let a = self.accepts_uncached(id, p);
        self.accepted.insert((id, p), a);
        a
    }

    fn accepts_uncached(&self, id: u32, p: u32) -> bool {
        let rel = &self.list[id as usize];
        let n = rel.reach.len();
        // Reflexive-transitive closure of the graph, row by row.
        let mut closure: Vec<u64> = (0..n).map(|q| rel.reach[q] | 1 << q).collect();
        loop {
            let mut changed = false;
            for q in 0..n {
                let mut row = closure[q];
                let mut rest = row;
                while rest != 0 {
                    let s = rest.trailing_zeros() as usize;
                    rest &= rest - 1;
                    row |= closure[s];
                }
                if row != closure[q] {
                    closure[q] = row;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let p = p as usize;
        (0..n).filter(|&a| closure[p] >> a & 1 == 1).any(|a| {
            let mut flagged = rel.through[a];
            while flagged != 0 {
                let b = flagged.trailing_zeros() as usize;
                flagged &= flagged - 1;
                if closure[b] >> a & 1 == 1 {
                    return true;
                }
            }
            false
        })
    }
}

type Cost = (u128, u32);

/// What a search may use beyond the team and the automaton.
pub struct Settings<'h> {
    /// The suffix weight (thousandths).
    pub alpha: u64,
    /// Nodes stored at most; past it the search gives up with its bound.
    pub budget: usize,
    /// Lower bounds on what a team run still costs: A* instead of
    /// Dijkstra's search.
    pub heuristic: Option<&'h mut Heuristic>,
    /// The objective (millionths) of a team run already known: only
    /// cheaper ones are searched for, and a search that runs out of nodes
    /// below it proves it optimal.
    pub upper: Option<u128>,
}

/// The nodes stored, their best costs and the queue.
struct Nodes {
    nodes: Vec<Node>,
    index: FxHashMap<Key, u32>,
    closed: Vec<bool>,
    /// (objective so far plus bound, steps, node): least first, ties by
    /// discovery order.
    heap: BinaryHeap<Reverse<(u128, u32, u32)>>,
    upper: Option<u128>,
}

impl Nodes {
    /// Offers `node` with the lower bound `h` on the rest: kept if it could
    /// beat the known run and is cheaper than the same key seen before (a
    /// closed node reopens: the bounds need not be consistent).
    fn offer(&mut self, node: Node, h: u128, at_least: u128) {
        let f = (node.cost.0 + h).max(at_least);
        if self.upper.is_some_and(|u| f >= u) {
            return;
        }
        let steps = node.cost.1;
        match self.index.get(&node.key) {
            Some(&id) => {
                let i = id as usize;
                if node.cost < self.nodes[i].cost {
                    self.nodes[i] = Node { f, ..node };
                    self.closed[i] = false;
                    self.heap.push(Reverse((f, steps, id)));
                }
            }
            None => {
                let id = self.nodes.len() as u32;
                self.index.insert(node.key, id);
                self.nodes.push(Node { f, ..node });
                self.closed.push(false);
                self.heap.push(Reverse((f, steps, id)));
            }
        }
    }
}

/// The exact search from `start` for a free lasso, below
/// `settings.upper` if given. With a heuristic it is A*: a prefix node is
/// bounded by the demands of the automaton's lassos from its state, a
/// cycle by the demands of an accepting automaton cycle it must pass
/// (once, at its entry) and by the robots' way back to the entry.
pub fn search(
    team: &mut Team<'_, '_>,
    ba: &Buchi,
    start: Config,
    settings: Settings<'_>,
    limits: &Limits,
    progress: &mut dyn FnMut(Progress),
) -> Searched {
    if ba.states.len() > MAX_STATES {
        return Searched::Stopped(0, None);
    }
    let Settings {
        alpha,
        budget,
        mut heuristic,
        upper,
    } = settings;
    let n = team.n;
    let mut relations = Relations::new(ba);
    let mut s = Nodes {
        nodes: Vec::new(),
        index: FxHashMap::default(),
        closed: Vec::new(),
        heap: BinaryHeap::new(),
        upper,
    };
    let alpha = alpha as u128;
    // The bound on the rest of a prefix from `config` in `state`.
    let prefix_bound = |h: &mut Option<&mut Heuristic>, config: Config, state: u32| match h {
        Some(h) => h
            .at(&config.regions(n))
            .prefix(state)
            .map(|(b, _)| b as u128),
        None => Some(0),
    };
    for q in ba.targets(ba.initial, team.letter(start)) {
        if let Some(h) = prefix_bound(&mut heuristic, start, q) {
            let key = Key::Prefix {
                config: start,
                state: q,
            };
            s.offer(node(key, NONE, (0, 0), 0, 0, 0), h, 0);
        }
    }
    let mut pops = 0usize;
    while let Some(Reverse((f, _, id))) = s.heap.pop() {
        let i = id as usize;
        if s.closed[i] || f != s.nodes[i].f {
            continue;
        }
        s.closed[i] = true;
        pops += 1;
        // A state limit holds exactly; the others are checked now and then.
        if limits.max_states.is_some_and(|m| s.nodes.len() > m) {
            if let Some(reason) = limits.reached(s.nodes.len(), 0) {
                return Searched::Stopped(f, Some(reason));
            }
        }
        if pops % crate::exact::astar::PROGRESS_POPS == 1 {
            let bytes = (s.nodes.len() * (std::mem::size_of::<Node>() + 48)) as u64
                + heuristic.as_ref().map_or(0, |h| h.memo_bytes());
            progress(Progress {
                states: s.nodes.len(),
                bytes,
                best: None,
                bound: Some(f),
            });
        }
        // The limits at points of their own, which progress does not move.
        if pops % 4096 == 1 {
            let bytes = (s.nodes.len() * (std::mem::size_of::<Node>() + 48)) as u64
                + heuristic.as_ref().map_or(0, |h| h.memo_bytes());
            if let Some(reason) = limits.reached(s.nodes.len(), bytes) {
                return Searched::Stopped(f, Some(reason));
            }
        }
        if s.nodes.len() > budget {
            return Searched::Stopped(f, None);
        }
        let (cost, pc, cc, floor) = {
            let x = &s.nodes[i];
            (x.cost, x.prefix_cost, x.cycle_cost, x.floor)
        };
        match s.nodes[i].key {
            Key::Prefix { config, state } => {
                // The cycle may start here, at no cost.
                let open = match &mut heuristic {
                    Some(h) => {
                        let x = config.regions(n);
                        h.in_cycle(&x, &x).team_cycle(state)
                    }
                    None => Some(0),
                };
                if let Some(open) = open {
                    let key = Key::Cycle {
                        entry: config,
                        state,
                        config,
                        relation: 0,
                    };
                    s.offer(node(key, id, cost, open, pc, 0), open as u128, f);
                }
                for &(next, step, l) in team.successors(config).iter() {
                    let c = (cost.0 + step as u128 * 1000, cost.1 + 1);
                    for t in ba.targets(StateId(state), l) {
                        let Some(h) = prefix_bound(&mut heuristic, next, t) else {
                            continue;
                        };
                        let key = Key::Prefix {
                            config: next,
                            state: t,
                        };
                        s.offer(node(key, id, c, 0, pc + step, 0), h, f);
                    }
                }
            }
            Key::Cycle {
                entry,
                state,
                config,
                relation,
            } => {
                if relation & GOAL != 0 {
                    return Searched::Found(rebuild(&s.nodes, id), cost.0);
                }
                for &(next, step, l) in team.successors(config).iter() {
                    let r = relations.then(relation, l);
                    let c = (cost.0 + alpha * step as u128, cost.1 + 1);
                    let spent = alpha * (cc + step) as u128;
                    let back = match &mut heuristic {
                        Some(h) if next != entry => {
                            match h.in_cycle(&next.regions(n), &entry.regions(n)).team_back() {
                                Some(b) => b as u128,
                                None => continue,
                            }
                        }
                        _ => 0,
                    };
                    let h = back.max((floor as u128).saturating_sub(spent));
                    if next == entry && relations.accepts(r, state) {
                        // Closing the cycle: a goal, kept apart from the
                        // open node at the entry.
                        let key = Key::Cycle {
                            entry,
                            state,
                            config: next,
                            relation: r | GOAL,
                        };
                        s.offer(node(key, id, c, floor, pc, cc + step), 0, 0);
                    }
                    let key = Key::Cycle {
                        entry,
                        state,
                        config: next,
                        relation: r,
                    };
                    s.offer(node(key, id, c, floor, pc, cc + step), h, f);
                }
            }
        }
    }
    match upper {
        Some(_) => Searched::NoneCheaper,
        None => Searched::Infeasible,
    }
}

/// A node before it is offered (its `f` is set then).
fn node(key: Key, parent: u32, cost: Cost, floor: u64, prefix_cost: u64, cycle_cost: u64) -> Node {
    Node {
        key,
        parent,
        cost,
        f: 0,
        floor,
        prefix_cost,
        cycle_cost,
    }
}

/// Marks a cycle node that closed its cycle (its relation id with this bit
/// set): the goal.
const GOAL: u32 = 1 << 31;

/// The lasso that ends at the goal node `goal`.
fn rebuild(nodes: &[Node], goal: u32) -> TeamLasso {
    let mut path = Vec::new();
    let mut v = goal;
    while v != NONE {
        path.push(v);
        v = nodes[v as usize].parent;
    }
    path.reverse();
    let mut prefix = Vec::new();
    let mut cycle = Vec::new();
    for (i, &v) in path.iter().enumerate() {
        match nodes[v as usize].key {
            Key::Prefix { config, .. } => {
                // The last prefix node's configuration opens the cycle.
                let next_is_cycle = path
                    .get(i + 1)
                    .is_some_and(|&w| matches!(nodes[w as usize].key, Key::Cycle { .. }));
                if !next_is_cycle {
                    prefix.push(config);
                }
            }
            Key::Cycle { config, .. } => {
                if v != goal {
                    cycle.push(config);
                }
            }
        }
    }
    let g = &nodes[goal as usize];
    TeamLasso {
        prefix,
        cycle,
        prefix_cost: g.prefix_cost,
        cycle_cost: g.cycle_cost,
    }
}

/// The same word as the free lasso `prefix` `cycle`, in its cheapest
/// shape: a cycle that repeats a shorter one is cut to it, and the prefix
/// gives up its last configurations while they equal the cycle's last (the
/// cycle is rotated to start one step earlier). Neither makes a cost
/// larger: the old costs stay upper bounds of the new ones.
pub fn normalize<T: PartialEq>(prefix: &mut Vec<T>, cycle: &mut Vec<T>) {
    let l = cycle.len();
    if let Some(d) = (1..l).find(|&d| l % d == 0 && (0..l).all(|i| cycle[i] == cycle[i % d])) {
        cycle.truncate(d);
    }
    while !cycle.is_empty() && prefix.last().is_some() && prefix.last() == cycle.last() {
        prefix.pop();
        cycle.rotate_right(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_env::Mission;

    /// A `w` x `h` grid mission with `task` and the starts given.
    fn grid(w: usize, h: usize, starts: &[(usize, usize)], task: &str, alpha: &str) -> Mission {
        crate::testing::grid((w, h), starts, false, task, alpha)
    }

    fn run(m: &Mission, bounded: bool, upper: Option<u128>) -> Searched {
        let model = crate::task_model(m, None).unwrap();
        let spec = model.team(m);
        let ba = &model.automaton;
        let alpha = m.objective.suffix_weight;
        let mut h = Heuristic::new(&spec, ba, &model.atom_regions, alpha);
        let mut team = Team::new(&spec);
        let start = Config::pack(&spec.start(m));
        let settings = Settings {
            alpha,
            budget: 5_000_000,
            heuristic: bounded.then_some(&mut h),
            upper,
        };
        search(
            &mut team,
            ba,
            start,
            settings,
            &Limits::default(),
            &mut |_| {},
        )
    }

    /// A* with the bounds finds the objective Dijkstra's search finds; below
    /// a known objective it finds the optimum if it is cheaper and proves
    /// the known one otherwise. Seeded tasks of the families the team-run
    /// objective matters for (the paper's pattern, sequences, response).
    #[test]
    fn astar_equals_dijkstra_and_respects_the_known_objective() {
        let tasks = [
            "F (c2_0 & c0_1 & G F (c2_2 & c1_1 & F (c0_2 & c1_1)))",
            "F (c2_1 & F (c0_2 & F c2_2)) & G F c0_0",
            "G F c2_0 & G F c0_2 & G F c2_2 & G !c1_1",
            "G (c0_2 -> F c2_0) & G F c0_2 & G !c1_0",
            "F (c1_2 & c2_0) & G F c0_0 & G F c2_2",
        ];
        let mut draws = crate::model::draws::Draws(0x2026_1217);
        let mut next = |m: usize| draws.below(m);
        let mut compared = 0;
        for round in 0..15 {
            let task = tasks[round % tasks.len()];
            let alpha = ["0.5", "1", "2"][round % 3];
            let robots = 2 + next(2);
            let mut starts: Vec<(usize, usize)> = Vec::new();
            while starts.len() < robots {
                let c = (next(3), next(3));
                if !starts.contains(&c) && c != (1, 1) {
                    starts.push(c);
                }
            }
            let m = grid(3, 3, &starts, task, alpha);
            let plain = run(&m, false, None);
            let bounded = run(&m, true, None);
            let (Searched::Found(_, want), Searched::Found(_, got)) = (&plain, &bounded) else {
                assert_eq!(plain, bounded, "{task} {starts:?}");
                continue;
            };
            assert_eq!(got, want, "{task} {starts:?} {alpha}");
            assert_eq!(run(&m, true, Some(*want)), Searched::NoneCheaper);
            match run(&m, true, Some(want + 1)) {
                Searched::Found(_, o) => assert_eq!(o, *want),
                other => panic!("{other:?}"),
            }
            compared += 1;
        }
        assert!(compared >= 10, "{compared}");
    }
}
