//! The mission corpus: every plan verifies, and the optimum of every search
//! (A*, the explicit Dijkstra) equals that of a brute-force search over the
//! ordered team, without the quotient; bounded-suboptimal plans stay within
//! their factor.

use ltlteam_automata::{Buchi, Translator};
use ltlteam_env::{parse_mission, LassoMode, Mission};
use ltlteam_plan::{plan, start_lower_bound, Engine, Options, Outcome};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

fn missions() -> Vec<(String, String)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/missions");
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

/// The ordered team's product, explicitly: nodes are (robot tuple,
/// automaton state), edges carry the step cost.
struct Ordered {
    nodes: Vec<(Vec<usize>, u32)>,
    succ: Vec<Vec<(usize, u64)>>,
    init: Vec<usize>,
}

fn letter(m: &Mission, ba: &Buchi, tuple: &[usize]) -> u64 {
    let env = &m.environment;
    let mut l = 0;
    for (i, a) in ba.atoms.iter().enumerate() {
        let holds = tuple.iter().any(|&r| {
            env.regions[r].name == *a
                || env
                    .groups
                    .iter()
                    .any(|g| g.name == *a && g.regions.iter().any(|x| x.index() == r))
        });
        if holds {
            l |= 1 << i;
        }
    }
    l
}

/// Every joint move of the ordered team, written from the rules directly.
fn moves(m: &Mission, t: &[usize]) -> Vec<(Vec<usize>, u64)> {
    let env = &m.environment;
    let mut out = vec![(Vec::new(), 0u64)];
    for &p in t {
        let mut options: Vec<(usize, u64)> = env.adjacency[p]
            .iter()
            .map(|&(q, c)| (q.index(), c))
            .collect();
        if env.regions[p].stay {
            options.push((p, 0));
        }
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

/// The brute-force optimum (objective in millionths, steps), or None.
fn brute_force(m: &Mission, ba: &Buchi) -> Option<(u128, u64)> {
    let o = ordered_product(m, ba);
    let n = o.nodes.len();
    assert!(
        n <= 5000,
        "the ordered product has {n} states: keep corpus missions small"
    );
    let alpha = m.objective.suffix_weight as u128;
    let from_init = dijkstra(&o.succ, &o.init);
    let set = |v: usize| {
        let mut s = o.nodes[v].0.clone();
        s.sort();
        (s, o.nodes[v].1)
    };
    let all: Vec<Vec<Option<D>>> = (0..n).map(|v| dijkstra(&o.succ, &[v])).collect();
    // Classes of nodes equal up to a permutation of robots.
    let mut class_of: HashMap<(Vec<usize>, u32), usize> = HashMap::new();
    let class: Vec<usize> = (0..n)
        .map(|v| {
            let k = class_of.len();
            *class_of.entry(set(v)).or_insert(k)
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

#[test]
fn every_plan_verifies_and_matches_brute_force() {
    let ms = missions();
    assert!(ms.len() >= 100, "the corpus has {} missions", ms.len());
    let (mut found, mut infeasible) = (0, 0);
    for (name, text) in ms {
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut store = ltlteam_ltl::Store::new();
        let f = ltlteam_ltl::parse(&mut store, &m.task).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let expected = brute_force(&m, &ba);
        let bound = start_lower_bound(&m, None).unwrap();
        if let Some((obj, _)) = expected {
            assert!(
                bound.is_some_and(|b| b <= obj),
                "{name}: the bound at the start, {bound:?}, is above the optimum {obj}"
            );
        }
        for engine in [Engine::AStar, Engine::Dijkstra] {
            // plan() verifies every plan before it returns it.
            let options = Options {
                engine,
                ..Options::default()
            };
            let (outcome, stats) = plan(&m, options).unwrap_or_else(|e| panic!("{name}: {e}"));
            match (&outcome, expected) {
                (Outcome::Found(p), Some((obj, steps))) => {
                    let our_steps = (p.prefix.len() + p.suffix.len() / p.suffix_cycles) as u64;
                    assert_eq!(
                        (p.objective, our_steps),
                        (obj, steps),
                        "{name}: {engine:?} vs brute force"
                    );
                    assert_eq!(stats.lower_bound, Some(obj), "{name}: {engine:?}");
                    if engine == Engine::AStar {
                        found += 1;
                    }
                }
                (Outcome::Infeasible(_), None) => {
                    if engine == Engine::AStar {
                        infeasible += 1;
                    }
                }
                (o, e) => panic!("{name}: {engine:?} says {o:?}, brute force {e:?} ({stats:?})"),
            }
        }
        let options = Options {
            suboptimal: Some(1500),
            ..Options::default()
        };
        let (outcome, stats) = plan(&m, options).unwrap_or_else(|e| panic!("{name}: {e}"));
        match (&outcome, expected) {
            (Outcome::Found(p), Some((obj, _))) => {
                let lb = stats.lower_bound.unwrap();
                assert!(
                    lb <= obj && obj <= p.objective && 2 * p.objective <= 3 * obj,
                    "{name}: suboptimal {} with bound {lb}, optimum {obj}",
                    p.objective
                );
            }
            (Outcome::Infeasible(_), None) => {}
            (o, e) => panic!("{name}: suboptimal says {o:?}, brute force {e:?}"),
        }
    }
    assert!(
        found >= 80 && infeasible >= 5,
        "found {found}, infeasible {infeasible}"
    );
}
