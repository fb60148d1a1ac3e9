//! The brute force the planner is checked against: the ordered team's
//! product built from the mission's rules directly, every atom evaluated on
//! the robots' identities, and a cycle that closes when the configuration
//! repeats up to a permutation of interchangeable robots (the same class,
//! and neither named by the task). It shares no code with the planner.

#![allow(dead_code)] // each test binary uses part of it

use ltlteam_automata::Buchi;
use ltlteam_env::{LassoMode, Mission};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

/// The mission files of a testdata folder, sorted: (file name, text).
pub fn missions(folder: &str) -> Vec<(String, String)> {
    let dir = format!("{}/../../testdata/{folder}", env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect()
}

/// Whether atom `name` holds with the robots at `tuple` (robot order).
pub fn holds(m: &Mission, name: &str, tuple: &[usize]) -> bool {
    let env = &m.environment;
    let (head, n) = match name.split_once(">=") {
        Some((h, n)) => (h, n.parse::<usize>().unwrap()),
        None => (name, 1),
    };
    let (who, place) = match head.split_once('@') {
        Some((w, p)) => (Some(w), p),
        None => (None, head),
    };
    let inside = |r: usize| {
        env.regions[r].name == place
            || env
                .groups
                .iter()
                .any(|g| g.name == place && g.regions.iter().any(|x| x.index() == r))
    };
    let counts = |i: usize| match who {
        None => true,
        Some(w) => m.robots[i].name == w || m.classes[m.robots[i].class.index()].name == w,
    };
    (0..tuple.len())
        .filter(|&i| counts(i) && inside(tuple[i]))
        .count()
        >= n
}

fn letter(m: &Mission, ba: &Buchi, tuple: &[usize]) -> u64 {
    let mut l = 0;
    for (i, a) in ba.atoms.iter().enumerate() {
        if holds(m, a, tuple) {
            l |= 1 << i;
        }
    }
    l
}

/// Robot `i`'s moves from `p`, from its class's regions, edges and factor.
fn robot_moves(m: &Mission, i: usize, p: usize) -> Vec<(usize, u64)> {
    let env = &m.environment;
    let class = &m.classes[m.robots[i].class.index()];
    let mut out = Vec::new();
    if env.regions[p].stay {
        out.push((p, 0));
    }
    for q in 0..env.regions.len() {
        if q == p || !class.regions[q] {
            continue;
        }
        let joins = |&&(a, b, _): &&(ltlteam_env::RegionId, ltlteam_env::RegionId, u64)| {
            (a.index(), b.index()) == (p, q) || (a.index(), b.index()) == (q, p)
        };
        let raw = class
            .edges
            .iter()
            .find(joins)
            .or_else(|| env.edges.iter().find(joins))
            .map(|e| e.2);
        if let Some(c) = raw {
            let scaled = (c as u128 * class.cost_factor as u128 * 2 + 1000) / 2000;
            out.push((q, scaled as u64));
        }
    }
    out
}

/// Every joint move of the ordered team, written from the rules directly.
fn moves(m: &Mission, t: &[usize]) -> Vec<(Vec<usize>, u64)> {
    moves_under(m, t, &Rules::none(m))
}

/// A seeded xorshift generator for the tests' families.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// A small seeded workspace for the bounds' laws: 5 to 8 regions joined
/// by a random tree and up to two more edges (costs 1 to 3), 2 or 3
/// robots, and the regions in a random order (tasks name `q{regions[i]}`).
pub struct SmallGraph {
    pub n: usize,
    pub robots: usize,
    /// (a, b, cost).
    pub edges: Vec<(usize, usize, usize)>,
    pub regions: Vec<usize>,
}

impl SmallGraph {
    /// The mission text on this graph: regions `q0`, `q1`, …, its edges,
    /// the groups `groups` (name, members), `robots` robots `R1`, `R2`, …
    /// on the last regions of the order, the task and the suffix weight.
    pub fn mission(
        &self,
        robots: usize,
        groups: &[(&str, Vec<String>)],
        task: &str,
        weight: &str,
    ) -> String {
        let q = |i: usize| format!("q{}", self.regions[i]);
        let groups: String = if groups.is_empty() {
            String::new()
        } else {
            let rows: String = groups
                .iter()
                .map(|(name, members)| format!("    {name}: [{}]\n", members.join(", ")))
                .collect();
            format!("  groups:\n{rows}")
        };
        let robots: String = (0..robots)
            .map(|i| format!("  - {{name: R{}, start: {}}}\n", i + 1, q(self.n - 1 - i)))
            .collect();
        format!(
            "environment:\n  regions: [{}]\n  edges: [{}]\n{groups}robots:\n{robots}task: \"{task}\"\nobjective: {{suffix_weight: {weight}}}\n",
            (0..self.n).map(|i| format!("q{i}")).collect::<Vec<_>>().join(", "),
            self.edges
                .iter()
                .map(|(a, b, c)| format!("[q{a}, q{b}, {c}]"))
                .collect::<Vec<_>>()
                .join(", "),
        )
    }
}

pub fn small_graph(rng: &mut Rng) -> SmallGraph {
    let n = 5 + rng.below(4);
    let robots = 2 + rng.below(2);
    let mut edges = Vec::new();
    for i in 1..n {
        edges.push((rng.below(i), i, 1 + rng.below(3)));
    }
    for _ in 0..rng.below(3) {
        let (a, b) = (rng.below(n), rng.below(n));
        if a != b
            && !edges
                .iter()
                .any(|&(x, y, _)| (x, y) == (a, b) || (x, y) == (b, a))
        {
            edges.push((a, b, 1 + rng.below(3)));
        }
    }
    let mut regions: Vec<usize> = (0..n).collect();
    rng.shuffle(&mut regions);
    SmallGraph {
        n,
        robots,
        edges,
        regions,
    }
}

/// The ordered team's product, explicitly: nodes are (robot tuple,
/// automaton state), edges carry the step cost.
struct Ordered {
    nodes: Vec<(Vec<usize>, u32)>,
    succ: Vec<Vec<(usize, u64)>>,
    init: Vec<usize>,
}

fn ordered_product(m: &Mission, ba: &Buchi) -> Ordered {
    let start: Vec<usize> = m.robots.iter().map(|r| r.start.index()).collect();
    let mut index: HashMap<(Vec<usize>, u32), usize> = HashMap::new();
    let mut o = Ordered {
        nodes: Vec::new(),
        succ: Vec::new(),
        init: Vec::new(),
    };
    let l0 = letter(m, ba, &start);
    for e in &ba.state(ba.initial).edges {
        if e.label.matches(l0) && !index.contains_key(&(start.clone(), e.target.0)) {
            index.insert((start.clone(), e.target.0), o.nodes.len());
            o.init.push(o.nodes.len());
            o.nodes.push((start.clone(), e.target.0));
        }
    }
    let mut i = 0;
    while i < o.nodes.len() {
        let (t, b) = o.nodes[i].clone();
        let mut out = Vec::new();
        for (u, c) in moves(m, &t) {
            let l = letter(m, ba, &u);
            for e in &ba.states[b as usize].edges {
                if e.label.matches(l) {
                    let key = (u.clone(), e.target.0);
                    let id = *index.entry(key.clone()).or_insert_with(|| {
                        o.nodes.push(key);
                        o.nodes.len() - 1
                    });
                    out.push((id, c));
                }
            }
        }
        o.succ.push(out);
        i += 1;
    }
    o
}

type D = (u64, u64);

fn dijkstra(succ: &[Vec<(usize, u64)>], from: &[usize]) -> Vec<Option<D>> {
    let mut dist: Vec<Option<D>> = vec![None; succ.len()];
    let mut heap = BinaryHeap::new();
    for &s in from {
        dist[s] = Some((0, 0));
        heap.push(Reverse(((0u64, 0u64), s)));
    }
    while let Some(Reverse((d, v))) = heap.pop() {
        if Some(d) != dist[v] {
            continue;
        }
        for &(w, c) in &succ[v] {
            let nd = (d.0 + c, d.1 + 1);
            if dist[w].is_none_or(|x| nd < x) {
                dist[w] = Some(nd);
                heap.push(Reverse((nd, w)));
            }
        }
    }
    dist
}

/// For each robot, the representative of its set of interchangeable
/// robots: the first robot of its class that the task does not name (or
/// itself, when the task names it).
fn interchangeable(m: &Mission) -> Vec<usize> {
    let named = |i: usize| {
        let pattern = format!("{}@", m.robots[i].name);
        m.task.match_indices(&pattern).any(|(at, _)| {
            at == 0 || {
                let c = m.task.as_bytes()[at - 1];
                !(c.is_ascii_alphanumeric() || c == b'_')
            }
        })
    };
    (0..m.robots.len())
        .map(|i| {
            if named(i) {
                return i;
            }
            (0..i)
                .find(|&j| !named(j) && m.robots[j].class == m.robots[i].class)
                .unwrap_or(i)
        })
        .collect()
}

/// The brute-force optimum (objective in millionths, steps), or None.
pub fn brute_force(m: &Mission, ba: &Buchi) -> Option<(u128, u64)> {
    let o = ordered_product(m, ba);
    let n = o.nodes.len();
    assert!(
        n <= 6000,
        "the ordered product has {n} states: keep corpus missions small"
    );
    let alpha = m.objective.suffix_weight as u128;
    let from_init = dijkstra(&o.succ, &o.init);
    let reps = interchangeable(m);
    // The configuration up to permutations of interchangeable robots: per
    // representative, the sorted regions of its set.
    let key = |v: usize| {
        let t = &o.nodes[v].0;
        let mut sets: Vec<(usize, usize)> = (0..t.len()).map(|i| (reps[i], t[i])).collect();
        sets.sort();
        (sets, o.nodes[v].1)
    };
    let all: Vec<Vec<Option<D>>> = (0..n).map(|v| dijkstra(&o.succ, &[v])).collect();
    let mut class_of: HashMap<(Vec<(usize, usize)>, u32), usize> = HashMap::new();
    let class: Vec<usize> = (0..n)
        .map(|v| {
            let k = class_of.len();
            *class_of.entry(key(v)).or_insert(k)
        })
        .collect();
    let classes = class_of.len();
    let add = |x: D, y: D| (x.0 + y.0, x.1 + y.1);
    let mut best: Option<(u128, u64)> = None;
    for a in 0..n {
        if !ba.states[o.nodes[a].1 as usize].accepting {
            continue;
        }
        // back0[K]: a ~> some w in class K (zero steps allowed);
        // back1[K]: the same with at least one step.
        let mut back0: Vec<Option<D>> = vec![None; classes];
        let mut back1: Vec<Option<D>> = vec![None; classes];
        for w in 0..n {
            if let Some(d) = all[a][w] {
                back0[class[w]] = Some(back0[class[w]].map_or(d, |b: D| b.min(d)));
            }
        }
        for &(x, c) in &o.succ[a] {
            for w in 0..n {
                if let Some(d) = all[x][w] {
                    let d = (d.0 + c, d.1 + 1);
                    back1[class[w]] = Some(back1[class[w]].map_or(d, |b: D| b.min(d)));
                }
            }
        }
        for v in 0..n {
            let Some(dv) = from_init[v] else { continue };
            let cycle = if v == a {
                back1[class[v]]
            } else if m.objective.lasso == LassoMode::Accepting {
                // The cut must sit at an accepting state: the cycle starts
                // at a itself.
                continue;
            } else {
                match (all[v][a], back0[class[v]]) {
                    (Some(x), Some(y)) => Some(add(x, y)),
                    _ => None,
                }
            };
            let Some(c) = cycle else { continue };
            let key = (dv.0 as u128 * 1000 + alpha * c.0 as u128, dv.1 + c.1);
            if best.is_none_or(|b| key < b) {
                best = Some(key);
            }
        }
    }
    best
}

/// The team-run optimum (docs/plan-format.md, "The objective"), by brute
/// force over the ordered team: lassos of configurations (robot tuples up
/// to permutations of interchangeable robots) whose word the automaton
/// accepts, found by Dijkstra over prefix nodes (configuration, automaton
/// state) and cycle nodes (entry, entry state, configuration, the effect of
/// the cycle's word on the automaton: for each state, the states reached
/// and those reached through an accepting state). The objective in
/// millionths, or None.
pub fn team_run_optimum(m: &Mission, ba: &Buchi) -> Option<u128> {
    let start: Vec<usize> = m.robots.iter().map(|r| r.start.index()).collect();
    let init = image(ba, ba.initial.0 as usize, letter(m, ba, &start));
    continuation_optimum(m, ba, &start, init, &Rules::none(m))
}

/// What a revision changed, as the reference reads it: robots that stand
/// still (allowed even where staying is not), regions nobody may be in
/// after the first configuration, passages closed.
pub struct Rules {
    pub lost: Vec<bool>,
    pub blocked: Vec<bool>,
    pub closed: Vec<(usize, usize)>,
}

impl Rules {
    pub fn none(m: &Mission) -> Rules {
        Rules {
            lost: vec![false; m.robots.len()],
            blocked: vec![false; m.environment.regions.len()],
            closed: Vec::new(),
        }
    }
}

fn image(ba: &Buchi, q: usize, l: u64) -> u64 {
    ba.states[q]
        .edges
        .iter()
        .filter(|e| e.label.matches(l))
        .fold(0u64, |a, e| a | 1 << e.target.0)
}

/// The automaton states (a set) after reading the configurations `word`
/// from the initial state.
pub fn states_after(m: &Mission, ba: &Buchi, word: &[Vec<usize>]) -> u64 {
    let mut set = 1u64 << ba.initial.0;
    for t in word {
        let l = letter(m, ba, t);
        set = (0..ba.states.len())
            .filter(|&q| set >> q & 1 == 1)
            .fold(0, |a, q| a | image(ba, q, l));
    }
    set
}

/// The joint moves under a revision's rules: a lost robot only stays
/// (where staying is not allowed too); nobody enters a blocked region or
/// crosses a closed passage.
fn moves_under(m: &Mission, t: &[usize], rules: &Rules) -> Vec<(Vec<usize>, u64)> {
    let mut out = vec![(Vec::new(), 0u64)];
    for (i, &p) in t.iter().enumerate() {
        let options: Vec<(usize, u64)> = if rules.lost[i] {
            vec![(p, 0)]
        } else {
            robot_moves(m, i, p)
                .into_iter()
                .filter(|&(q, _)| {
                    !rules.blocked[q]
                        && !rules
                            .closed
                            .iter()
                            .any(|&(a, b)| (a, b) == (p, q) || (a, b) == (q, p))
                })
                .collect()
        };
        let mut next = Vec::new();
        for (partial, cost) in &out {
            for &(q, c) in &options {
                let mut v: Vec<usize> = partial.clone();
                v.push(q);
                next.push((v, cost + c));
            }
        }
        out = next;
    }
    out.retain(|(u, _)| {
        (0..u.len()).all(|i| {
            (0..u.len()).all(|j| i == j || (u[i] != u[j] && !(u[i] == t[j] && u[j] == t[i])))
        })
    });
    out
}

/// The team-run optimum of a continuation: lassos from the configuration
/// `start` whose word the automaton accepts from the states `init` (the
/// states after the start's letter), every move under `rules`.
pub fn continuation_optimum(
    m: &Mission,
    ba: &Buchi,
    start: &[usize],
    init: u64,
    rules: &Rules,
) -> Option<u128> {
    let n = ba.states.len();
    assert!(n <= 64, "the reference keeps a state set in a u64");
    let alpha = m.objective.suffix_weight as u128;
    // Lost robots are nobody's stand-ins.
    let reps: Vec<usize> = interchangeable(m)
        .into_iter()
        .enumerate()
        .map(|(i, r)| if rules.lost[i] || rules.lost[r] { i } else { r })
        .collect();
    let reps: Vec<usize> = (0..reps.len())
        .map(|i| {
            if rules.lost[i] {
                i
            } else {
                (0..i)
                    .find(|&j| !rules.lost[j] && reps[j] == j && reps[i] == reps[j])
                    .unwrap_or(reps[i])
            }
        })
        .collect();
    let key = |t: &[usize]| -> Vec<(usize, usize)> {
        let mut k: Vec<(usize, usize)> = (0..t.len()).map(|i| (reps[i], t[i])).collect();
        k.sort();
        k
    };
    let accepting = (0..n)
        .filter(|&q| ba.states[q].accepting)
        .fold(0u64, |a, q| a | 1 << q);
    let image = |q: usize, l: u64| -> u64 {
        ba.states[q]
            .edges
            .iter()
            .filter(|e| e.label.matches(l))
            .fold(0u64, |a, e| a | 1 << e.target.0)
    };
    let over = |set: u64, l: u64| {
        (0..n)
            .filter(|&q| set >> q & 1 == 1)
            .fold(0u64, |a, q| a | image(q, l))
    };
    let closes = |reach: &[u64], through: &[u64], p: usize| -> bool {
        let mut closure: Vec<u64> = (0..n).map(|q| reach[q] | 1 << q).collect();
        for _ in 0..n {
            for q in 0..n {
                let row = closure[q];
                closure[q] = (0..n)
                    .filter(|&s| row >> s & 1 == 1)
                    .fold(row, |a, s| a | closure[s]);
            }
        }
        if m.objective.lasso == ltlteam_env::LassoMode::Accepting {
            return accepting >> p & 1 == 1
                && (0..n).any(|s| reach[p] >> s & 1 == 1 && closure[s] >> p & 1 == 1);
        }
        (0..n).any(|a| {
            closure[p] >> a & 1 == 1
                && (0..n).any(|b| through[a] >> b & 1 == 1 && closure[b] >> a & 1 == 1)
        })
    };
    #[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
    enum Node {
        Prefix(Vec<(usize, usize)>, usize),
        Cycle(
            Vec<(usize, usize)>,
            usize,
            Vec<(usize, usize)>,
            Vec<u64>,
            Vec<u64>,
            bool,
        ),
    }
    // A tuple for each configuration key, to take its moves from.
    let mut tuple: HashMap<Vec<(usize, usize)>, Vec<usize>> = HashMap::new();
    let start = start.to_vec();
    tuple.insert(key(&start), start.clone());
    let mut dist: HashMap<Node, u128> = HashMap::new();
    let mut heap = BinaryHeap::new();
    let s0 = init;
    for q in (0..n).filter(|&q| s0 >> q & 1 == 1) {
        let v = Node::Prefix(key(&start), q);
        dist.insert(v.clone(), 0);
        heap.push(Reverse((0u128, v)));
    }
    while let Some(Reverse((d, v))) = heap.pop() {
        if dist.get(&v).is_some_and(|&x| x < d) {
            continue;
        }
        let mut offer = |w: Node, nd: u128, heap: &mut BinaryHeap<Reverse<(u128, Node)>>| {
            if dist.get(&w).is_none_or(|&x| nd < x) {
                dist.insert(w.clone(), nd);
                heap.push(Reverse((nd, w)));
            }
        };
        match &v {
            Node::Cycle(.., true) => return Some(d),
            Node::Prefix(c, q) => {
                let identity: Vec<u64> = (0..n).map(|i| 1u64 << i).collect();
                offer(
                    Node::Cycle(c.clone(), *q, c.clone(), identity, vec![0; n], false),
                    d,
                    &mut heap,
                );
                let t = tuple[c].clone();
                for (u, cost) in moves_under(m, &t, rules) {
                    let l = letter(m, ba, &u);
                    let k = key(&u);
                    tuple.entry(k.clone()).or_insert(u);
                    let next = image(*q, l);
                    for r in (0..n).filter(|&r| next >> r & 1 == 1) {
                        offer(
                            Node::Prefix(k.clone(), r),
                            d + cost as u128 * 1000,
                            &mut heap,
                        );
                    }
                }
            }
            Node::Cycle(e, p, c, reach, through, false) => {
                let t = tuple[c].clone();
                for (u, cost) in moves_under(m, &t, rules) {
                    let l = letter(m, ba, &u);
                    let k = key(&u);
                    tuple.entry(k.clone()).or_insert(u);
                    let r: Vec<u64> = (0..n).map(|q| over(reach[q], l)).collect();
                    let th: Vec<u64> = (0..n)
                        .map(|q| over(through[q], l) | (r[q] & accepting))
                        .collect();
                    let nd = d + alpha * cost as u128;
                    if k == *e && closes(&r, &th, *p) {
                        offer(
                            Node::Cycle(e.clone(), *p, k.clone(), r.clone(), th.clone(), true),
                            nd,
                            &mut heap,
                        );
                    }
                    offer(Node::Cycle(e.clone(), *p, k, r, th, false), nd, &mut heap);
                }
            }
        }
    }
    None
}

/// Plans `m` with both searches and checks each against the references:
/// the objective equal to the team-run optimum and never above the
/// product's optimum (the brute force over product lassos), the proven
/// bound equal to the optimum, the bound at the start never above it,
/// infeasible when the brute force finds nothing. Returns the product brute
/// force's answer and the A* run's stats.
pub fn check_both_searches(name: &str, m: &Mission) -> (Option<(u128, u64)>, ltlteam_plan::Stats) {
    use ltlteam_plan::{plan, start_lower_bound, Engine, Options, Outcome};
    let mut store = ltlteam_ltl::Store::new();
    let f = ltlteam_ltl::parse(&mut store, &m.task).unwrap();
    let ba = ltlteam_automata::Translator::new()
        .translate(&store, f)
        .unwrap();
    let expected = brute_force(m, &ba);
    let optimum = team_run_optimum(m, &ba);
    assert_eq!(
        optimum.is_some(),
        expected.is_some(),
        "{name}: team lassos exist exactly when product lassos do"
    );
    let bound = start_lower_bound(m, None).unwrap();
    if let Some(obj) = optimum {
        assert!(
            bound.is_some_and(|b| b <= obj),
            "{name}: the bound at the start, {bound:?}, is above the optimum {obj}"
        );
    }
    let mut astar_stats = None;
    for engine in [Engine::AStar, Engine::Dijkstra] {
        // plan() verifies every plan before it returns it.
        let options = Options {
            engine,
            ..Options::default()
        };
        let (outcome, stats) = plan(m, options).unwrap_or_else(|e| panic!("{name}: {e}"));
        match (&outcome, expected) {
            (Outcome::Found(p), Some((product, _))) => {
                let obj = optimum.expect("a team lasso");
                assert!(obj <= product, "{name}: a product lasso is a team lasso");
                assert_eq!(
                    p.objective, obj,
                    "{name}: {engine:?} vs the team-run optimum"
                );
                assert_eq!(stats.lower_bound, Some(obj), "{name}: {engine:?}");
            }
            (Outcome::Infeasible(_), None) => {}
            (o, e) => panic!("{name}: {engine:?} says {o:?}, brute force {e:?} ({stats:?})"),
        }
        if engine == Engine::AStar {
            astar_stats = Some(stats);
        }
    }
    (expected, astar_stats.expect("the A* search ran"))
}
