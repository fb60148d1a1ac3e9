//! The A* search equals the explicit Dijkstra search on random missions:
//! same outcome and objective (the steps break ties within each); its bound at the
//! start never exceeds the optimum; and a bounded-suboptimal plan stays
//! within its factor.

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, start_lower_bound, Engine, Options, Outcome};
use proptest::prelude::*;

#[allow(clippy::too_many_arguments)]
/// A w x h grid with some cells forbidden through a group, robots in the
/// first free cells, and a task from a pattern.
fn mission(
    w: usize,
    h: usize,
    blocked: &[bool],
    robots: usize,
    pattern: usize,
    goals: &[usize],
    weight: u64,
    accepting: bool,
) -> Option<String> {
    let cells = w * h;
    let name = |c: usize| format!("c{}_{}", c % w, c / w);
    let free: Vec<usize> = (0..cells)
        .filter(|&c| !blocked[c % blocked.len()])
        .collect();
    if free.len() < robots + 2 {
        return None;
    }
    let g: Vec<String> = goals.iter().map(|&i| name(free[i % free.len()])).collect();
    let task = match pattern {
        0 => format!("F {} & G !walls", g[0]),
        1 => format!("F({} & F({} & F {})) & G !walls", g[0], g[1], g[2]),
        2 => format!("G F {} & G F {} & G !walls", g[0], g[1]),
        3 => format!("G F {} & G F {} & G F {}", g[0], g[1], g[2]),
        4 => format!("F({} & {}) & G F {} & G !walls", g[0], g[1], g[2]),
        5 => format!("G F({} & {}) & G F {}", g[0], g[1], g[2]),
        6 => format!("G({} -> X !{}) & G F {} & G F {}", g[0], g[0], g[0], g[1]),
        _ => format!("(!{} U {}) & G F {}", g[0], g[1], g[2]),
    };
    let mut edges = String::new();
    for c in 0..cells {
        if c % w + 1 < w {
            edges.push_str(&format!("    - [{}, {}]\n", name(c), name(c + 1)));
        }
        if c + w < cells {
            edges.push_str(&format!("    - [{}, {}]\n", name(c), name(c + w)));
        }
    }
    let walls: Vec<String> = (0..cells)
        .filter(|&c| blocked[c % blocked.len()])
        .map(name)
        .collect();
    let walls = if walls.is_empty() {
        // A group must name a region: one no task pattern reaches for.
        vec![name(free[free.len() - 1])]
    } else {
        walls
    };
    let robots: String = (0..robots)
        .map(|i| format!("  - {{name: r{i}, start: {}}}\n", name(free[i])))
        .collect();
    Some(format!(
        "environment:\n  regions: [{}]\n  edges:\n{edges}  groups:\n    walls: [{}]\nrobots:\n{robots}task: \"{task}\"\nobjective:\n  suffix_weight: {}\n  lasso: {}\n",
        (0..cells).map(name).collect::<Vec<_>>().join(", "),
        walls.join(", "),
        weight as f64 / 1000.0,
        if accepting { "accepting" } else { "free" },
    ))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn astar_equals_dijkstra(
        w in 2usize..5,
        h in 2usize..4,
        blocked in proptest::collection::vec(prop::bool::weighted(0.15), 7..13),
        robots in 1usize..4,
        pattern in 0usize..8,
        goals in proptest::collection::vec(0usize..20, 3),
        weight in prop::sample::select(vec![250u64, 1000, 2500]),
        accepting in prop::bool::weighted(0.3),
    ) {
        let Some(text) = mission(w, h, &blocked, robots, pattern, &goals, weight, accepting) else {
            return Ok(());
        };
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let run = |engine, suboptimal| {
            let options = Options { engine, suboptimal, ..Options::default() };
            plan(&m, options).unwrap_or_else(|e| panic!("{e}\n{text}"))
        };
        let (a, sa) = run(Engine::AStar, None);
        let (d, _) = run(Engine::Dijkstra, None);
        let bound = start_lower_bound(&m, None).unwrap();
        if let Outcome::Found(p) = &d {
            prop_assert!(bound.is_some_and(|b| b <= p.objective), "bound {:?} above {}\n{}", bound, p.objective, text);
        }
        match (&a, &d) {
            (Outcome::Found(pa), Outcome::Found(pd)) => {
                // The same objective; the steps only break ties within each
                // search, and lassos of equal cost may differ in length.
                prop_assert_eq!(pa.objective, pd.objective, "{}", text);
                prop_assert_eq!(sa.lower_bound, Some(pa.objective), "{}", text);
                let (s, ss) = run(Engine::AStar, Some(2000));
                let Outcome::Found(ps) = s else { panic!("suboptimal found nothing\n{text}") };
                let lb = ss.lower_bound.unwrap();
                prop_assert!(lb <= pd.objective && ps.objective <= 2 * pd.objective, "{}", text);
            }
            (Outcome::Infeasible(_), Outcome::Infeasible(_)) => {}
            _ => prop_assert!(false, "A* {:?} but Dijkstra {:?}\n{}", a, d, text),
        }
    }
}

#[test]
fn a_heavy_suffix_weight_goes_to_the_explicit_search() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/kloetzer-belta-2006.yaml"
    );
    let mut m = parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap();
    let light = plan(&m, Options::default()).unwrap();
    assert_eq!(light.1.engine, Engine::AStar);
    // A suffix weight of 5000: objectives could pass 64 bits in A*.
    m.objective.suffix_weight = 5_000_000;
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    assert_eq!(stats.engine, Engine::Dijkstra);
    let Outcome::Found(p) = outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!(
        p.objective,
        p.prefix_cost as u128 * 1000 + 5_000_000 * p.suffix_cost as u128
    );
}
