//! The product of the team quotient and the task automaton, explored from
//! the start, and the search for a lasso of minimum cost.
//!
//! Costs are pairs (cost, steps) compared lexicographically, so ties go to
//! fewer synchronous steps; remaining ties go to the lowest product state
//! IDs, which are given in a deterministic breadth-first order.

use crate::limits::{Limits, Progress};
use crate::model::quotient::Team;
use crate::model::team::Config;
use ltlteam_automata::scc::tarjan;
use ltlteam_automata::Buchi;
use ltlteam_env::LassoMode;
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A cost and a number of steps.
pub type Dist = (u64, u32);

const INF: Dist = (u64::MAX, u32::MAX);

/// The explored product.
pub struct Product {
    /// (configuration, automaton state) of every product state.
    pub states: Vec<(Config, u32)>,
    /// Successors with the cost of the step.
    pub succ: Vec<Vec<(u32, u64)>>,
    /// The initial product states.
    pub initial: Vec<u32>,
}

/// Bytes stored per product state (the state, its index entry and its
/// successor list's header) and per edge.
pub const BYTES_PER_STATE: u64 =
    (std::mem::size_of::<(Config, u32)>() * 2 + 8 + std::mem::size_of::<Vec<(u32, u64)>>()) as u64;
/// Bytes stored per product edge, counting (generously) the team's cached
/// successor lists, which hold an entry for about every edge.
pub const BYTES_PER_EDGE: u64 =
    (std::mem::size_of::<(u32, u64)>() + std::mem::size_of::<(Config, u64, u64)>()) as u64;

/// The estimated memory of a product.
pub fn bytes_estimate(states: usize, edges: usize) -> u64 {
    states as u64 * BYTES_PER_STATE + edges as u64 * BYTES_PER_EDGE
}

/// Builds the product reachable from `start` on the fly, breadth first.
pub fn explore(
    team: &mut Team<'_, '_>,
    ba: &Buchi,
    start: Config,
    limits: &Limits,
    progress: &mut dyn FnMut(Progress),
) -> Result<Product, (usize, String)> {
    let mut index: FxHashMap<(Config, u32), u32> = FxHashMap::default();
    let mut p = Product {
        states: Vec::new(),
        succ: Vec::new(),
        initial: Vec::new(),
    };
    let letter = team.letter(start);
    for b in ba.targets(ba.initial, letter) {
        let id = p.states.len() as u32;
        index.insert((start, b), id);
        p.states.push((start, b));
        p.initial.push(id);
    }
    let mut i = 0;
    let mut edges = 0usize;
    while i < p.states.len() {
        let (c, b) = p.states[i];
        let mut out: Vec<(u32, u64)> = Vec::new();
        for &(c2, cost, l) in team.successors(c).iter() {
            for e in &ba.state(ltlteam_automata::StateId(b)).edges {
                if e.label.matches(l) {
                    let key = (c2, e.target.0);
                    let id = match index.get(&key) {
                        Some(&id) => id,
                        None => {
                            if limits.max_states.is_some_and(|m| p.states.len() >= m) {
                                let reason =
                                    limits.reached(p.states.len() + 1, 0).unwrap_or_default();
                                return Err((p.states.len() + 1, reason));
                            }
                            let id = p.states.len() as u32;
                            index.insert(key, id);
                            p.states.push(key);
                            id
                        }
                    };
                    out.push((id, cost));
                }
            }
        }
        out.sort_unstable();
        out.dedup_by_key(|e| e.0);
        edges += out.len();
        p.succ.push(out);
        i += 1;
        if i % 256 == 1 {
            let bytes = bytes_estimate(p.states.len(), edges);
            progress(Progress {
                states: p.states.len(),
                bytes,
                best: None,
                bound: None,
            });
            if let Some(reason) = limits.reached(p.states.len(), bytes) {
                return Err((p.states.len(), reason));
            }
        }
    }
    Ok(p)
}

/// Dijkstra with reusable arrays: a run resets only what the previous run
/// touched, so many small searches over a large product stay cheap.
struct Search {
    dist: Vec<Dist>,
    parent: Vec<u32>,
    touched: Vec<u32>,
    heap: BinaryHeap<Reverse<(Dist, u32)>>,
}

impl Search {
    fn new(n: usize) -> Search {
        Search {
            dist: vec![INF; n],
            parent: vec![u32::MAX; n],
            touched: Vec::new(),
            heap: BinaryHeap::new(),
        }
    }

    /// Distances from `sources` over `succ`, through nodes where `allowed`
    /// holds and up to cost `limit`.
    fn run(
        &mut self,
        succ: &[Vec<(u32, u64)>],
        sources: &[u32],
        allowed: impl Fn(u32) -> bool,
        limit: u64,
    ) {
        for &v in &self.touched {
            self.dist[v as usize] = INF;
            self.parent[v as usize] = u32::MAX;
        }
        self.touched.clear();
        self.heap.clear();
        for &s in sources {
            self.dist[s as usize] = (0, 0);
            self.touched.push(s);
            self.heap.push(Reverse(((0u64, 0u32), s)));
        }
        while let Some(Reverse((d, v))) = self.heap.pop() {
            if d > self.dist[v as usize] {
                continue;
            }
            for &(w, c) in &succ[v as usize] {
                if !allowed(w) {
                    continue;
                }
                let nd = (d.0 + c, d.1 + 1);
                let old = self.dist[w as usize];
                if nd.0 <= limit && nd < old {
                    if old == INF {
                        self.touched.push(w);
                    }
                    self.dist[w as usize] = nd;
                    self.parent[w as usize] = v;
                    self.heap.push(Reverse((nd, w)));
                }
            }
        }
    }
}

/// An optimal lasso of the product: the prefix (product states from an
/// initial state up to, not including, the cycle's entry) and the cycle
/// (starting at its entry).
pub struct Lasso {
    /// Product states of the prefix.
    pub prefix: Vec<u32>,
    /// Product states of the cycle, from its entry.
    pub cycle: Vec<u32>,
    /// Cost and steps of the prefix.
    pub prefix_cost: Dist,
    /// Cost and steps of one traversal of the cycle.
    pub cycle_cost: Dist,
}

fn path_to(parent: &[u32], to: u32) -> Vec<u32> {
    let mut path = vec![to];
    let mut v = to;
    while parent[v as usize] != u32::MAX {
        v = parent[v as usize];
        path.push(v);
    }
    path.reverse();
    path
}

/// The objective of a lasso in millionths: prefix + alpha × suffix, with
/// steps as the tie-breaker.
fn objective(prefix: Dist, cycle: Dist, alpha: u64) -> (u128, u64) {
    (
        prefix.0 as u128 * 1000 + alpha as u128 * cycle.0 as u128,
        prefix.1 as u64 + cycle.1 as u64,
    )
}

/// What the lasso search found.
pub enum Found {
    /// The optimum, or `None` when no accepting cycle is reachable.
    Optimal(Option<Lasso>),
    /// A limit stopped the search: the best lasso so far (if any), the
    /// proven lower bound on the objective, and the reason.
    Stopped(Option<Lasso>, u128, String),
}

/// Finds a lasso of minimum objective.
pub fn best_lasso(
    p: &Product,
    ba: &Buchi,
    alpha: u64,
    mode: LassoMode,
    limits: &Limits,
    progress: &mut dyn FnMut(Progress),
) -> Found {
    let n = p.states.len();
    let mut main = Search::new(n);
    main.run(&p.succ, &p.initial, |_| true, u64::MAX);
    let (dist, parent) = (&main.dist, &main.parent);
    let mut fwd_search = Search::new(n);
    let mut bwd_search = Search::new(n);
    let all: Vec<u32> = (0..n as u32).collect();
    let plain: Vec<Vec<u32>> = p
        .succ
        .iter()
        .map(|ws| ws.iter().map(|e| e.0).collect())
        .collect();
    let sccs = tarjan(&plain, &all);
    let mut pred: Vec<Vec<(u32, u64)>> = vec![Vec::new(); n];
    for (v, ws) in p.succ.iter().enumerate() {
        for &(w, c) in ws {
            pred[w as usize].push((v as u32, c));
        }
    }
    let mut accepting: Vec<u32> = (0..n as u32)
        .filter(|&v| {
            let (_, b) = p.states[v as usize];
            ba.states[b as usize].accepting && sccs.cyclic[sccs.component[v as usize] as usize]
        })
        .collect();
    accepting.sort_by_key(|&v| (dist[v as usize], v));
    let mut best: Option<((u128, u64), Lasso)> = None;
    let mut searched = 0usize;
    let lower_weight = alpha.min(1000) as u128;
    for a in accepting {
        let da = dist[a as usize];
        let bound = match mode {
            LassoMode::Accepting => da.0 as u128 * 1000,
            LassoMode::Free => da.0 as u128 * lower_weight,
        };
        if let Some((b, _)) = &best {
            if bound > b.0 {
                // Accepting states come in order of distance: none later
                // can do better either.
                break;
            }
        }
        searched += 1;
        if searched % 64 == 0 {
            let bytes = bytes_estimate(n, 0);
            progress(Progress {
                states: n,
                bytes,
                best: best.as_ref().map(|b| b.0 .0),
                bound: Some(bound),
            });
        }
        // Each accepting state may start two searches: check before each.
        if let Some(reason) = limits.reached(0, 0) {
            // Every lasso not yet considered costs at least `bound`.
            return Found::Stopped(best.map(|(_, l)| l), bound, reason);
        }
        let comp = sccs.component[a as usize];
        let same = |w: u32| sccs.component[w as usize] == comp;
        // Any lasso through a costs at least bound + alpha * d(a, v), so the
        // search from a can stop where that reaches the best so far.
        let limit = match &best {
            None => u64::MAX,
            Some((b, _)) => {
                u64::try_from(b.0.saturating_sub(bound) / alpha as u128).unwrap_or(u64::MAX)
            }
        };
        fwd_search.run(&p.succ, &[a], same, limit);
        let (fwd, fwd_parent) = (&fwd_search.dist, &fwd_search.parent);
        // The way back from a candidate v costs at most
        // (best - d(i, v)) / alpha.
        let nearest = fwd_search
            .touched
            .iter()
            .map(|&v| dist[v as usize].0)
            .min()
            .unwrap_or(0);
        let back_limit = match &best {
            None => u64::MAX,
            Some((b, _)) => {
                u64::try_from(b.0.saturating_sub(nearest as u128 * 1000) / alpha as u128)
                    .unwrap_or(u64::MAX)
            }
        };
        // The cheapest cycle through a: a ~> q -> a.
        let mut cycle_a: Option<(Dist, u32)> = None;
        for &(q, c) in &pred[a as usize] {
            if same(q) && fwd[q as usize] != INF {
                let d = (fwd[q as usize].0 + c, fwd[q as usize].1 + 1);
                if cycle_a.is_none_or(|(bd, _)| d < bd) {
                    cycle_a = Some((d, q));
                }
            }
        }
        let mut consider = |key: (u128, u64), make: &dyn Fn() -> Lasso| {
            if best.as_ref().is_none_or(|(b, _)| key < *b) {
                best = Some((key, make()));
            }
        };
        // Within the limits, a cycle through a itself may not exist while
        // one through a and a cheaper entry does: both are considered.
        if let Some((cyc, last)) = cycle_a {
            let cycle_through_a = || {
                let mut c = path_to(fwd_parent, last);
                // path_to starts at a (the source).
                debug_assert_eq!(c[0], a);
                c.dedup();
                c
            };
            consider(objective(da, cyc, alpha), &|| {
                let mut prefix = path_to(parent, a);
                prefix.pop();
                Lasso {
                    prefix,
                    cycle: cycle_through_a(),
                    prefix_cost: da,
                    cycle_cost: cyc,
                }
            });
        }
        if mode == LassoMode::Free {
            bwd_search.run(&pred, &[a], same, back_limit);
            let (bwd, bwd_next) = (&bwd_search.dist, &bwd_search.parent);
            for &v in &fwd_search.touched {
                if v == a || dist[v as usize] == INF {
                    continue;
                }
                let (f, b) = (fwd[v as usize], bwd[v as usize]);
                if f == INF || b == INF {
                    continue;
                }
                let c = (f.0 + b.0, f.1 + b.1);
                let dv = dist[v as usize];
                consider(objective(dv, c, alpha), &|| {
                    let mut prefix = path_to(parent, v);
                    prefix.pop();
                    // v ~> a along the backward tree, then a ~> v forward.
                    let mut cycle = vec![v];
                    let mut x = v;
                    while x != a {
                        x = bwd_next[x as usize];
                        cycle.push(x);
                    }
                    let mut back = path_to(fwd_parent, v);
                    back.pop();
                    cycle.extend(back.into_iter().skip(1));
                    Lasso {
                        prefix,
                        cycle,
                        prefix_cost: dv,
                        cycle_cost: c,
                    }
                });
            }
        }
    }
    Found::Optimal(best.map(|(_, l)| l))
}
