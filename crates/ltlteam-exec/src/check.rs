//! The exact check of a schedule.
//!
//! First, statically: a schedule deadlocks exactly when its precedence
//! relation on move occurrences has a cycle. Every edge of that relation
//! goes from an occurrence to the same or a later one (program order, a
//! lag), so a cycle stays at one occurrence and shows in the graph of the
//! first occurrences with the edges of weight 0: each robot's moves in
//! order (without the wrap around the cycle), the joined moves contracted,
//! and the constraints with lag 0 or that bind first occurrences. Without
//! such a cycle, every occurrence has finitely many predecessors, so in
//! every execution where no enabled move waits forever, every robot keeps
//! moving.
//!
//! Then the graph of executions: a state holds each robot's progress
//! (where it is in its prefix, its first cycle, or a later cycle), for
//! each constraint between two cycle moves the difference between the
//! occurrences done of the two moves (saturated to "far ahead" past a few
//! cycles), and the state of the Büchi automaton of the task's negation,
//! which reads the configuration after each event. A reachable collision
//! or exchange is a violation; so is a fair cycle through an accepting
//! state: a cycle of the graph on which every robot that still has moves
//! moves. Saturation only adds executions, so "correct" is always exact;
//! a violation found through a saturated difference could in principle be
//! spurious, and the verdict says so.

use crate::model::Execution;
use crate::schedule::{Move, Schedule};
use ltlteam_automata::scc::tarjan;
use ltlteam_automata::{Buchi, StateId};
use rustc_hash::FxHashMap;
use std::collections::VecDeque;

/// How many occurrences ahead a move may get before its difference to the
/// move that waits for it counts as "far ahead".
const SLACK: i32 = 3;
/// A saturated difference.
const FAR: i32 = i32::MAX;
/// The automaton state of executions on which the negated task has no run
/// left.
const DEAD: u32 = u32::MAX;
/// The most states the check explores.
pub const MAX_STATES: usize = 2_000_000;

/// What is wrong with a schedule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViolationKind {
    /// Two robots in one region.
    Collision,
    /// Two robots exchanging regions in one joined event.
    Exchange,
    /// Moves waiting on each other in a cycle.
    Deadlock,
    /// An execution whose word violates the task.
    Task,
}

/// A violating execution: the events from the start (`prefix`), then, for
/// a task violation, events repeated forever (`cycle`); each event with
/// the configuration (one region per robot) after it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// Which kind.
    pub kind: ViolationKind,
    /// A sentence.
    pub message: String,
    /// The configuration at the start.
    pub start: Vec<u32>,
    /// Events from the start, each with the configuration after it.
    pub prefix: Vec<(Vec<Move>, Vec<u32>)>,
    /// Events repeated forever, likewise (task violations only).
    pub cycle: Vec<(Vec<Move>, Vec<u32>)>,
    /// For deadlocks: the moves that wait on each other, in order.
    pub waiting: Vec<Move>,
    /// Whether the execution assumed a robot running more than a few cycles
    /// ahead of one that waits for it (see the module notes).
    pub saturated: bool,
}

/// The verdict on a schedule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every execution is free of collisions and exchanges and satisfies
    /// the task; `states` of the graph of executions were explored.
    Correct {
        /// States explored.
        states: usize,
    },
    /// A violating execution.
    Incorrect(Box<Violation>),
    /// The graph of executions passed [`MAX_STATES`].
    TooLarge,
}

/// Where each move sits in its robot's sequence, and what waits on what.
struct Tables<'e> {
    e: &'e Execution,
    /// For each move: the constraints it waits on (`then`), and that wait
    /// on it (`first`).
    waits_on: FxHashMap<Move, Vec<usize>>,
    waited_by: FxHashMap<Move, Vec<usize>>,
    /// For each constraint between two cycle moves, its slot among the
    /// differences; `None` for constraints that bind first occurrences.
    slot: Vec<Option<usize>>,
    /// For each move in a joined set: the set, and whether it joins every
    /// occurrence (all cycle moves) or only the first.
    joined: FxHashMap<Move, (usize, bool)>,
}

impl Tables<'_> {
    fn next_move(&self, r: usize, phase: u32) -> Option<(Move, bool)> {
        let (pre, cyc) = (&self.e.prefix_moves[r], &self.e.cycle_moves[r]);
        let p = phase as usize;
        let m = |step| Move {
            robot: r as u32,
            step,
        };
        if p < pre.len() {
            return Some((m(pre[p]), true));
        }
        if cyc.is_empty() {
            return None;
        }
        let k = (p - pre.len()) % cyc.len();
        Some((m(cyc[k]), p < pre.len() + cyc.len()))
    }

    fn advance(&self, r: usize, phase: u32) -> u32 {
        let (pre, cyc) = (self.e.prefix_moves[r].len(), self.e.cycle_moves[r].len());
        let next = phase + 1;
        if cyc > 0 && next as usize == pre + 2 * cyc {
            (pre + cyc) as u32
        } else {
            next
        }
    }

    fn region(&self, r: usize, phase: u32) -> u32 {
        let (pre, cyc) = (&self.e.prefix_moves[r], &self.e.cycle_moves[r]);
        let p = phase as usize;
        if p == 0 {
            return self.e.paths[r][0];
        }
        let last = p - 1;
        let step = if last < pre.len() {
            pre[last]
        } else {
            cyc[(last - pre.len()) % cyc.len()]
        };
        self.e.paths[r][step as usize + 1]
    }

    /// Whether the first occurrence of `m` is done at robot phase `phase`.
    fn first_done(&self, m: Move, phase: u32) -> bool {
        let r = m.robot as usize;
        let (pre, cyc) = (&self.e.prefix_moves[r], &self.e.cycle_moves[r]);
        let index = match pre.iter().position(|&s| s == m.step) {
            Some(i) => i,
            None => pre.len() + cyc.iter().position(|&s| s == m.step).unwrap_or(0),
        };
        phase as usize > index
    }
}

/// One state of the graph of executions.
#[derive(Clone, PartialEq, Eq, Hash)]
struct Node {
    phases: Vec<u32>,
    gaps: Vec<i32>,
    q: u32,
}

/// Checks `schedule` (already validated against `e`) for collisions,
/// exchanges, deadlocks and executions whose word the automaton `negated`
/// (of the task's negation) accepts; `letter` gives the letter of a
/// configuration over the automaton's atoms.
pub fn check(
    e: &Execution,
    schedule: &Schedule,
    negated: &Buchi,
    letter: &dyn Fn(&[u32]) -> u64,
) -> Verdict {
    check_within(e, schedule, negated, letter, MAX_STATES, &mut 0)
}

/// [`check`], giving up with [`Verdict::TooLarge`] past `max_states`
/// states of the graph of executions; `explored` is set to the states it
/// stored.
pub fn check_within(
    e: &Execution,
    schedule: &Schedule,
    negated: &Buchi,
    letter: &dyn Fn(&[u32]) -> u64,
    max_states: usize,
    explored: &mut usize,
) -> Verdict {
    let n = e.robots();
    // Joined sets; a set of cycle moves joins every occurrence.
    let mut joined = FxHashMap::default();
    for (i, set) in schedule.together.iter().enumerate() {
        let every = set.iter().all(|m| e.is_cycle_step(m.step as usize));
        for &m in set {
            joined.insert(m, (i, every));
        }
    }
    if let Some(cycle) = static_deadlock(e, schedule) {
        return Verdict::Incorrect(Box::new(Violation {
            kind: ViolationKind::Deadlock,
            message: format!(
                "moves wait on each other in a cycle: {}, and the last before the first",
                cycle
                    .iter()
                    .map(|m| format!("robot {} at step {}", m.robot, m.step))
                    .collect::<Vec<_>>()
                    .join(" before ")
            ),
            start: (0..n).map(|r| e.paths[r][0]).collect(),
            prefix: Vec::new(),
            cycle: Vec::new(),
            waiting: cycle,
            saturated: false,
        }));
    }
    let mut waits_on: FxHashMap<Move, Vec<usize>> = FxHashMap::default();
    let mut waited_by: FxHashMap<Move, Vec<usize>> = FxHashMap::default();
    let mut slot = Vec::new();
    let mut slots = 0;
    for (i, b) in schedule.before.iter().enumerate() {
        waits_on.entry(b.then).or_default().push(i);
        waited_by.entry(b.first).or_default().push(i);
        let both = e.is_cycle_step(b.first.step as usize) && e.is_cycle_step(b.then.step as usize);
        slot.push(both.then(|| {
            slots += 1;
            slots - 1
        }));
    }
    let t = Tables {
        e,
        waits_on,
        waited_by,
        slot,
        joined,
    };
    let before = &schedule.before;
    let config = |phases: &[u32]| -> Vec<u32> { (0..n).map(|r| t.region(r, phases[r])).collect() };
    // Whether robot r's next move (an occurrence of m, the first or not)
    // may happen in node x.
    let allowed = |x: &Node, m: Move, first: bool| -> bool {
        t.waits_on.get(&m).is_none_or(|cs| {
            cs.iter().all(|&c| match t.slot[c] {
                Some(s) => x.gaps[s] == FAR || x.gaps[s] >= 1 - before[c].lag as i32,
                None => {
                    !first || {
                        let f = before[c].first;
                        t.first_done(f, x.phases[f.robot as usize])
                    }
                }
            })
        })
    };
    // The events enabled in x: sets of (robot, move).
    let events = |x: &Node| -> Vec<Vec<Move>> {
        let mut out = Vec::new();
        for r in 0..n {
            let Some((m, first)) = t.next_move(r, x.phases[r]) else {
                continue;
            };
            match t.joined.get(&m) {
                Some(&(set, every)) if every || first => {
                    let members = &schedule.together[set];
                    if members.iter().map(|m| m.robot).min() != Some(r as u32) {
                        continue;
                    }
                    let ok = members.iter().all(|&mm| {
                        let rr = mm.robot as usize;
                        match t.next_move(rr, x.phases[rr]) {
                            Some((nm, f)) => nm == mm && (every || f) && allowed(x, mm, f),
                            None => false,
                        }
                    });
                    if ok {
                        out.push(members.clone());
                    }
                }
                _ => {
                    if allowed(x, m, first) {
                        out.push(vec![m]);
                    }
                }
            }
        }
        out
    };
    let apply = |x: &Node, ev: &[Move]| -> (Vec<u32>, Vec<i32>) {
        let mut phases = x.phases.clone();
        let mut gaps = x.gaps.clone();
        for m in ev {
            let r = m.robot as usize;
            phases[r] = t.advance(r, phases[r]);
            for &c in t.waited_by.get(m).map_or(&[][..], Vec::as_slice) {
                if let Some(s) = t.slot[c] {
                    if gaps[s] != FAR {
                        gaps[s] += 1;
                        if gaps[s] > 1 - before[c].lag as i32 + SLACK {
                            gaps[s] = FAR;
                        }
                    }
                }
            }
            for &c in t.waits_on.get(m).map_or(&[][..], Vec::as_slice) {
                if let Some(s) = t.slot[c] {
                    if gaps[s] != FAR {
                        gaps[s] -= 1;
                    }
                }
            }
        }
        (phases, gaps)
    };

    // Breadth-first exploration, with parents for counterexamples.
    let start_phases = vec![0u32; n];
    let start = config(&start_phases);
    let mut index: FxHashMap<Node, u32> = FxHashMap::default();
    let mut nodes: Vec<Node> = Vec::new();
    let mut parent: Vec<Option<(u32, Vec<Move>)>> = Vec::new();
    let mut succ: Vec<Vec<(u32, u64, usize)>> = Vec::new();
    let mut event_list: Vec<Vec<Move>> = Vec::new();
    let mut queue = VecDeque::new();
    // The automaton may have no run left (every continuation satisfies the
    // task); the executions are still explored for collisions, in a state
    // of their own.
    let after_letter = |q: u32, l: u64| -> Vec<u32> {
        let next = if q == DEAD {
            Vec::new()
        } else {
            negated.targets(StateId(q), l)
        };
        if next.is_empty() {
            vec![DEAD]
        } else {
            next
        }
    };
    let first = {
        let next = negated.targets(negated.initial, letter(&start));
        if next.is_empty() {
            vec![DEAD]
        } else {
            next
        }
    };
    for q in first {
        let x = Node {
            phases: start_phases.clone(),
            gaps: vec![0; slots],
            q,
        };
        if !index.contains_key(&x) {
            index.insert(x.clone(), nodes.len() as u32);
            queue.push_back(nodes.len() as u32);
            nodes.push(x);
            parent.push(None);
            succ.push(Vec::new());
        }
    }
    let path_to = |id: u32, parent: &[Option<(u32, Vec<Move>)>], nodes: &[Node]| {
        let mut steps = Vec::new();
        let mut at = id;
        while let Some((from, ev)) = &parent[at as usize] {
            steps.push((ev.clone(), config(&nodes[at as usize].phases)));
            at = *from;
        }
        steps.reverse();
        steps
    };
    while let Some(id) = queue.pop_front() {
        *explored = nodes.len();
        if nodes.len() > max_states {
            return Verdict::TooLarge;
        }
        let x = nodes[id as usize].clone();
        let here = config(&x.phases);
        let at_rest = (0..n).all(|r| t.next_move(r, x.phases[r]).is_none());
        let evs = if at_rest {
            vec![Vec::new()]
        } else {
            events(&x)
        };
        if evs.is_empty() {
            // Cannot happen without a static deadlock; kept as a guard.
            return Verdict::Incorrect(Box::new(Violation {
                kind: ViolationKind::Deadlock,
                message: "no move can happen, yet robots have moves left".into(),
                start: start.clone(),
                prefix: path_to(id, &parent, &nodes),
                cycle: Vec::new(),
                waiting: Vec::new(),
                saturated: x.gaps.contains(&FAR),
            }));
        }
        for ev in evs {
            let (phases, gaps) = apply(&x, &ev);
            let after = config(&phases);
            let mut kind = None;
            let mut sorted = after.clone();
            sorted.sort_unstable();
            if sorted.windows(2).any(|w| w[0] == w[1]) {
                kind = Some((ViolationKind::Collision, "two robots are in one region"));
            } else if ev.iter().any(|a| {
                ev.iter().any(|b| {
                    let (ra, rb) = (a.robot as usize, b.robot as usize);
                    ra != rb && here[ra] == after[rb] && here[rb] == after[ra]
                })
            }) {
                kind = Some((ViolationKind::Exchange, "two robots exchange regions"));
            }
            if let Some((kind, what)) = kind {
                let mut prefix = path_to(id, &parent, &nodes);
                prefix.push((ev.clone(), after));
                return Verdict::Incorrect(Box::new(Violation {
                    kind,
                    message: format!("{what} after {} events", prefix.len()),
                    start: start.clone(),
                    prefix,
                    cycle: Vec::new(),
                    waiting: Vec::new(),
                    saturated: x.gaps.contains(&FAR),
                }));
            }
            let mask = ev.iter().fold(0u64, |m, mv| m | 1 << (mv.robot % 64));
            let ev_id = event_list.len();
            event_list.push(ev.clone());
            for q in after_letter(x.q, letter(&after)) {
                let y = Node {
                    phases: phases.clone(),
                    gaps: gaps.clone(),
                    q,
                };
                let yid = match index.get(&y) {
                    Some(&i) => i,
                    None => {
                        let i = nodes.len() as u32;
                        index.insert(y.clone(), i);
                        nodes.push(y);
                        parent.push(Some((id, ev.clone())));
                        succ.push(Vec::new());
                        queue.push_back(i);
                        i
                    }
                };
                succ[id as usize].push((yid, mask, ev_id));
            }
        }
    }
    *explored = nodes.len();
    // Fair accepting cycles.
    let plain: Vec<Vec<u32>> = succ
        .iter()
        .map(|s| s.iter().map(|&(y, _, _)| y).collect())
        .collect();
    let roots: Vec<u32> = (0..nodes.len() as u32)
        .filter(|&i| parent[i as usize].is_none())
        .collect();
    let sccs = tarjan(&plain, &roots);
    let count = sccs.count as usize;
    let mut moved = vec![0u64; count];
    let mut inner = vec![false; count];
    let mut accepting = vec![None; count];
    let mut member = vec![None; count];
    for (v, out) in succ.iter().enumerate() {
        let c = sccs.component[v];
        if c == u32::MAX {
            continue;
        }
        member[c as usize].get_or_insert(v);
        if nodes[v].q != DEAD && negated.state(StateId(nodes[v].q)).accepting {
            accepting[c as usize].get_or_insert(v);
        }
        for &(y, mask, _) in out {
            if sccs.component[y as usize] == c {
                moved[c as usize] |= mask;
                inner[c as usize] = true;
            }
        }
    }
    for c in 0..count {
        let (Some(a), true) = (accepting[c], inner[c]) else {
            continue;
        };
        let v0 = member[c].expect("a component has a member");
        let needed: Vec<usize> = (0..n)
            .filter(|&r| t.next_move(r, nodes[v0].phases[r]).is_some())
            .collect();
        if !needed.iter().all(|&r| moved[c] >> (r % 64) & 1 == 1) {
            continue;
        }
        // A lasso: the path to a, then a cycle from a through a move of
        // every robot that needs one and back.
        let in_c = |v: u32| sccs.component[v as usize] == c as u32;
        let mut cycle: Vec<(Vec<Move>, Vec<u32>)> = Vec::new();
        let mut at = a as u32;
        let mut goals: Vec<Option<usize>> = needed.iter().map(|&r| Some(r)).collect();
        goals.push(None);
        for goal in goals {
            // Shortest path inside the component to an edge moving `goal`
            // (or, for None, back to a).
            let mut prev: FxHashMap<u32, (u32, usize)> = FxHashMap::default();
            let mut q = VecDeque::from([at]);
            let mut seen = rustc_hash::FxHashSet::default();
            seen.insert(at);
            let mut found = None;
            'bfs: while let Some(v) = q.pop_front() {
                for &(y, mask, ev) in &succ[v as usize] {
                    if !in_c(y) {
                        continue;
                    }
                    let hit = match goal {
                        Some(r) => mask >> (r % 64) & 1 == 1,
                        None => y == a as u32,
                    };
                    if hit {
                        prev.insert(u32::MAX, (v, ev));
                        found = Some(y);
                        break 'bfs;
                    }
                    if seen.insert(y) {
                        prev.insert(y, (v, ev));
                        q.push_back(y);
                    }
                }
            }
            let Some(end) = found else { break };
            let mut legs = Vec::new();
            let (mut v, ev) = prev[&u32::MAX];
            legs.push((event_list[ev].clone(), config(&nodes[end as usize].phases)));
            while v != at {
                let (u, ev) = prev[&v];
                legs.push((event_list[ev].clone(), config(&nodes[v as usize].phases)));
                v = u;
            }
            legs.reverse();
            cycle.extend(legs);
            at = end;
        }
        let saturated = (0..nodes.len())
            .any(|v| sccs.component[v] == c as u32 && nodes[v].gaps.contains(&FAR))
            || nodes[a].gaps.contains(&FAR);
        return Verdict::Incorrect(Box::new(Violation {
            kind: ViolationKind::Task,
            message: "an execution that respects the schedule violates the task".into(),
            start: start.clone(),
            prefix: path_to(a as u32, &parent, &nodes),
            cycle,
            waiting: Vec::new(),
            saturated,
        }));
    }
    Verdict::Correct {
        states: nodes.len(),
    }
}

/// A cycle of moves waiting on each other (see the module notes), if any.
fn static_deadlock(e: &Execution, schedule: &Schedule) -> Option<Vec<Move>> {
    // Nodes: first occurrences of moves; joined moves share a node.
    let mut id: FxHashMap<Move, u32> = FxHashMap::default();
    let mut moves: Vec<Move> = Vec::new();
    for r in 0..e.robots() {
        for &s in e.prefix_moves[r].iter().chain(&e.cycle_moves[r]) {
            let m = Move {
                robot: r as u32,
                step: s,
            };
            id.insert(m, moves.len() as u32);
            moves.push(m);
        }
    }
    let mut rep: Vec<u32> = (0..moves.len() as u32).collect();
    for set in &schedule.together {
        let ids: Vec<u32> = set.iter().filter_map(|m| id.get(m).copied()).collect();
        if let Some(&first) = ids.iter().min() {
            for &i in &ids {
                rep[i as usize] = first;
            }
        }
    }
    let mut succ: Vec<Vec<u32>> = vec![Vec::new(); moves.len()];
    let mut edge = |a: Move, b: Move| {
        if let (Some(&x), Some(&y)) = (id.get(&a), id.get(&b)) {
            succ[rep[x as usize] as usize].push(rep[y as usize]);
        }
    };
    for r in 0..e.robots() {
        let order: Vec<u32> = e.prefix_moves[r]
            .iter()
            .chain(&e.cycle_moves[r])
            .copied()
            .collect();
        for w in order.windows(2) {
            let m = |step| Move {
                robot: r as u32,
                step,
            };
            edge(m(w[0]), m(w[1]));
        }
    }
    for b in &schedule.before {
        let both = e.is_cycle_step(b.first.step as usize) && e.is_cycle_step(b.then.step as usize);
        if !both || b.lag == 0 {
            edge(b.first, b.then);
        }
    }
    let roots: Vec<u32> = (0..moves.len() as u32).collect();
    let sccs = tarjan(&succ, &roots);
    for (v, out) in succ.iter().enumerate() {
        let v = v as u32;
        let c = sccs.component[v as usize];
        let Some(&w) = out.iter().find(|&&w| sccs.component[w as usize] == c) else {
            continue;
        };
        if w == v {
            return Some(vec![moves[v as usize]]);
        }
        // The path back from w to v inside the component closes the cycle.
        let mut prev: FxHashMap<u32, u32> = FxHashMap::default();
        let mut queue = VecDeque::from([w]);
        while let Some(x) = queue.pop_front() {
            if x == v {
                break;
            }
            for &y in &succ[x as usize] {
                if sccs.component[y as usize] == c && y != w && !prev.contains_key(&y) {
                    prev.insert(y, x);
                    queue.push_back(y);
                }
            }
        }
        let mut back = vec![v];
        let mut at = v;
        while at != w {
            at = prev[&at];
            back.push(at);
        }
        back.reverse();
        // In order: v, w, ..., the move before v again.
        let mut cycle = vec![moves[v as usize]];
        cycle.extend(back[..back.len() - 1].iter().map(|&i| moves[i as usize]));
        return Some(cycle);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Before, Move};
    use ltlteam_automata::{Buchi, Translator};
    use ltlteam_ltl::{parse, Store};

    /// The automaton of the negation of `task`, and the letter of a
    /// configuration: atom `qK` holds when some robot is in region K.
    fn negated(task: &str) -> (Buchi, impl Fn(&[u32]) -> u64) {
        let mut store = Store::new();
        let f = parse(&mut store, &format!("!({task})")).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let atoms: Vec<u32> = ba.atoms.iter().map(|a| a[1..].parse().unwrap()).collect();
        let letter = move |c: &[u32]| {
            atoms
                .iter()
                .enumerate()
                .filter(|(_, r)| c.contains(r))
                .fold(0u64, |l, (i, _)| l | 1 << i)
        };
        (ba, letter)
    }

    fn mv(robot: u32, step: u32) -> Move {
        Move { robot, step }
    }

    /// No orderings, no joined moves.
    fn free() -> Schedule {
        Schedule {
            before: vec![],
            together: vec![],
        }
    }

    /// Orderings with no lag, (first, then) each.
    fn orders(pairs: &[(Move, Move)]) -> Schedule {
        Schedule {
            before: pairs
                .iter()
                .map(|&(first, then)| Before {
                    first,
                    then,
                    lag: 0,
                })
                .collect(),
            together: vec![],
        }
    }

    /// Two robots on a line 0-1-2-3: R0 from 1 to 0 and back, R1 from 2
    /// to 3 and back, forever.
    fn apart() -> Execution {
        Execution::new(&[], &[vec![1, 2], vec![0, 3]]).unwrap()
    }

    #[test]
    fn independent_robots_need_no_ordering() {
        let e = apart();
        let (ba, letter) = negated("G F q0 & G F q3");
        let free = free();
        assert!(matches!(
            check(&e, &free, &ba, &letter),
            Verdict::Correct { .. }
        ));
        assert!(matches!(
            check(&e, &Schedule::lockstep(&e), &ba, &letter),
            Verdict::Correct { .. }
        ));
    }

    #[test]
    fn a_follower_without_an_ordering_collides() {
        // R0 leaves 1 for 2 while R1 enters 1 from 0, then both come back.
        let e = Execution::new(&[], &[vec![1, 0], vec![2, 1]]).unwrap();
        let (ba, letter) = negated("true");
        let free = free();
        let Verdict::Incorrect(v) = check(&e, &free, &ba, &letter) else {
            panic!("a collision is possible");
        };
        assert_eq!(v.kind, ViolationKind::Collision);
        // R1 enters 1 only after R0 left it, and R0 goes back only after
        // R1 left again.
        let ordered = orders(&[(mv(0, 0), mv(1, 0)), (mv(1, 1), mv(0, 1))]);
        assert!(ordered.validate(&e).is_ok());
        assert!(matches!(
            check(&e, &ordered, &ba, &letter),
            Verdict::Correct { .. }
        ));
    }

    #[test]
    fn a_task_that_needs_a_meeting_is_violated_without_one() {
        // Both must be away from their homes (1 and 2) at once, infinitely
        // often: in 0 and 3 together.
        let e = apart();
        let (ba, letter) = negated("G F (q0 & q3)");
        let free = free();
        let Verdict::Incorrect(v) = check(&e, &free, &ba, &letter) else {
            panic!("a run that never meets exists");
        };
        assert_eq!(v.kind, ViolationKind::Task);
        assert!(matches!(
            check(&e, &Schedule::lockstep(&e), &ba, &letter),
            Verdict::Correct { .. }
        ));
    }

    #[test]
    fn orderings_waiting_on_each_other_deadlock() {
        let e = Execution::new(&[vec![0, 2]], &[vec![1, 3]]).unwrap();
        let (ba, letter) = negated("true");
        let circular = orders(&[(mv(0, 0), mv(1, 0)), (mv(1, 0), mv(0, 0))]);
        let Verdict::Incorrect(v) = check(&e, &circular, &ba, &letter) else {
            panic!("the moves wait on each other");
        };
        assert_eq!(v.kind, ViolationKind::Deadlock);
        assert_eq!(v.waiting.len(), 2);
    }

    #[test]
    fn a_small_budget_says_too_large() {
        let e = apart();
        let (ba, letter) = negated("G F q0 & G F q3");
        let free = free();
        let mut explored = 0;
        assert_eq!(
            check_within(&e, &free, &ba, &letter, 1, &mut explored),
            Verdict::TooLarge
        );
    }
}
