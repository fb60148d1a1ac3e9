//! Laws of heterogeneous teams, on random missions: renaming robots (and
//! listing them in another order) consistently in the task never changes
//! the objective; naming a robot, even in a tautology, never lowers it;
//! with one class, `C@q` plans exactly as `q`.

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Options, Outcome};
use proptest::prelude::*;

/// A random mission: a w x h grid, robots with a class each (class `slow`
/// pays double, class `low` may not enter the last row), and a task from a
/// pattern over goal cells and robot names. `order` lists the robots in
/// file order and `names` renames them; the task names robots by their
/// index, written with `names`.
#[derive(Clone, Debug)]
struct Spec {
    w: usize,
    h: usize,
    classes: Vec<usize>,
    starts: Vec<usize>,
    goals: Vec<usize>,
    pattern: usize,
}

const CLASSES: [&str; 3] = ["default", "slow", "low"];

fn task(spec: &Spec, who: &dyn Fn(usize) -> String, place: &dyn Fn(usize) -> String) -> String {
    let g = |i: usize| place(spec.goals[i]);
    let r = |i: usize| who(i % spec.classes.len());
    match spec.pattern {
        0 => format!("G F {}@{} & G F {}", r(0), g(0), g(1)),
        1 => format!("F ({}@{} & F {}@{})", r(0), g(0), r(1), g(1)),
        2 => format!("G F {} & G F {} & G F {}", g(0), g(1), g(2)),
        3 => format!("G F ({}>=2) & G F {}", "goals", g(2)),
        4 => format!("F ({} & {}) & G F {}@{}", g(0), g(1), r(1), g(2)),
        _ => format!("(!{} U {}@{}) & G F {}", g(1), r(0), g(0), g(2)),
    }
}

/// The mission text with robots in `order`, robot i called `names[i]`.
fn text(spec: &Spec, order: &[usize], names: &[String], task_text: &str) -> String {
    let (w, h) = (spec.w, spec.h);
    let cell = |c: usize| format!("c{}_{}", c % w, c / w);
    let mut edges = String::new();
    for c in 0..w * h {
        if c % w + 1 < w {
            edges.push_str(&format!("    - [{}, {}]\n", cell(c), cell(c + 1)));
        }
        if c + w < w * h {
            edges.push_str(&format!("    - [{}, {}]\n", cell(c), cell(c + w)));
        }
    }
    let low: Vec<String> = (0..w * (h - 1)).map(cell).collect();
    let goals: Vec<String> = spec.goals[..2].iter().map(|&c| cell(c)).collect();
    let robots: String = order
        .iter()
        .map(|&i| {
            format!(
                "  - {{name: {}, start: {}, class: {}}}\n",
                names[i],
                cell(spec.starts[i]),
                CLASSES[spec.classes[i]]
            )
        })
        .collect();
    format!(
        "environment:\n  regions: [{}]\n  edges:\n{edges}  groups:\n    goals: [{}]\nclasses:\n  slow:\n    cost_factor: 2\n  low:\n    regions: [{}]\nrobots:\n{robots}task: \"{task_text}\"\n",
        (0..w * h).map(cell).collect::<Vec<_>>().join(", "),
        goals.join(", "),
        low.join(", "),
    )
}

fn spec() -> impl Strategy<Value = Option<Spec>> {
    (2usize..4, 2usize..4, 1usize..4, 0usize..6).prop_flat_map(|(w, h, n, pattern)| {
        let cells = w * h;
        (
            proptest::collection::vec(0usize..3, n),
            Just((0..cells).collect::<Vec<_>>()).prop_shuffle(),
            proptest::collection::vec(0..cells, 3),
        )
            .prop_map(move |(classes, cells_order, goals)| {
                let starts: Vec<usize> = cells_order[..n].to_vec();
                // A robot of class `low` must start where it may be.
                let low_ok = starts
                    .iter()
                    .zip(&classes)
                    .all(|(&s, &c)| c != 2 || s < w * (h - 1));
                (low_ok && n < w * h).then_some(Spec {
                    w,
                    h,
                    classes,
                    starts,
                    goals,
                    pattern,
                })
            })
    })
}

fn objective(text: &str) -> Option<u128> {
    let m = parse_mission(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    match plan(&m, Options::default()).unwrap_or_else(|e| panic!("{e}\n{text}")) {
        (Outcome::Found(p), _) => Some(p.objective),
        (Outcome::Infeasible(_), _) => None,
        (o, _) => panic!("{o:?}\n{text}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn renaming_and_reordering_robots_keeps_the_objective(
        spec in spec(),
        shuffle in proptest::collection::vec(0usize..8, 4),
    ) {
        let Some(spec) = spec else { return Ok(()) };
        let n = spec.classes.len();
        let cell = |c: usize| format!("c{}_{}", c % spec.w, c / spec.w);
        let names: Vec<String> = (0..n).map(|i| format!("R{}", i + 1)).collect();
        let order: Vec<usize> = (0..n).collect();
        let base = text(&spec, &order, &names, &task(&spec, &|i| names[i].clone(), &cell));
        // Other names (a permutation of them) and another file order.
        let mut perm: Vec<usize> = (0..n).collect();
        for (k, &s) in shuffle.iter().enumerate() {
            perm.swap(k % n, s % n);
        }
        let renamed: Vec<String> = (0..n).map(|i| format!("R{}", perm[i] + 1)).collect();
        let mut order2: Vec<usize> = (0..n).collect();
        order2.reverse();
        let other = text(&spec, &order2, &renamed, &task(&spec, &|i| renamed[i].clone(), &cell));
        prop_assert_eq!(objective(&base), objective(&other), "{}\n---\n{}", base, other);
    }

    #[test]
    fn naming_a_robot_never_lowers_the_objective(spec in spec(), who in 0usize..4) {
        let Some(spec) = spec else { return Ok(()) };
        let n = spec.classes.len();
        let cell = |c: usize| format!("c{}_{}", c % spec.w, c / spec.w);
        let names: Vec<String> = (0..n).map(|i| format!("R{}", i + 1)).collect();
        let order: Vec<usize> = (0..n).collect();
        let t = task(&spec, &|i| names[i].clone(), &cell);
        let base = text(&spec, &order, &names, &t);
        let r = &names[who % n];
        let q = cell(spec.goals[0]);
        let named = text(&spec, &order, &names, &format!("{t} & G ({r}@{q} | !{r}@{q})"));
        match (objective(&base), objective(&named)) {
            (Some(a), Some(b)) => prop_assert!(a <= b, "{} > {}\n{}", a, b, named),
            (None, None) => {}
            (a, b) => prop_assert!(false, "{:?} vs {:?}\n{}", a, b, named),
        }
    }

    #[test]
    fn one_class_atoms_plan_as_place_atoms(spec in spec()) {
        let Some(mut spec) = spec else { return Ok(()) };
        spec.classes.iter_mut().for_each(|c| *c = 1);
        let n = spec.classes.len();
        let cell = |c: usize| format!("c{}_{}", c % spec.w, c / spec.w);
        let names: Vec<String> = (0..n).map(|i| format!("R{}", i + 1)).collect();
        let order: Vec<usize> = (0..n).collect();
        // Patterns over places only, written with q and with slow@q.
        let g = |i: usize| cell(spec.goals[i]);
        let plain = format!("G F {} & G F {} & F ({} & X {})", g(0), g(1), g(2), g(0));
        let classed = format!("G F slow@{} & G F slow@{} & F (slow@{} & X slow@{})", g(0), g(1), g(2), g(0));
        let run = |t: &str| {
            let m = parse_mission(&text(&spec, &order, &names, t)).unwrap();
            plan(&m, Options::default()).unwrap().0
        };
        prop_assert_eq!(run(&plain), run(&classed));
    }
}
