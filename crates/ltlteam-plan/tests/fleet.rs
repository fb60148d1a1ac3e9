//! Fleets past the 64 atoms a letter holds: goals held together by 70 to
//! 120 robots, in the three forms users write (labelled, per robot,
//! anonymous), on seeded grids with obstacles. Every plan is verified
//! against the task's own formula once more here, costs at least the
//! assignment bound, and the runs are deterministic under a state limit
//! (the large-neighbourhood search runs a fixed number of neighbourhoods
//! without a time limit).

mod support;

use ltlteam_env::parse_mission;
use ltlteam_plan::bounds::hold_bound::hold_bound;
use ltlteam_plan::{plan, Options, Outcome};
use support::Rng;

fn cell(x: usize, y: usize) -> String {
    format!("c{x}_{y}")
}

/// A k x k 4-connected grid with about a tenth of its cells blocked
/// (kept connected: a blocked cell never has two blocked neighbours in a
/// row), `n` robots on random free cells and `n` random free goals.
fn mission(k: usize, n: usize, form: usize, seed: u64) -> String {
    let mut rng = Rng(seed);
    let mut blocked = vec![false; k * k];
    for _ in 0..k * k / 10 {
        let (x, y) = (1 + rng.below(k - 2), 1 + rng.below(k - 2));
        let near = [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)]
            .iter()
            .filter(|&&(a, b)| blocked[b * k + a])
            .count();
        if near == 0 {
            blocked[y * k + x] = true;
        }
    }
    let free: Vec<(usize, usize)> = (0..k * k)
        .filter(|&c| !blocked[c])
        .map(|c| (c % k, c / k))
        .collect();
    let mut pick: Vec<usize> = (0..free.len()).collect();
    for i in (1..pick.len()).rev() {
        pick.swap(i, rng.below(i + 1));
    }
    let starts: Vec<String> = pick[..n]
        .iter()
        .map(|&c| cell(free[c].0, free[c].1))
        .collect();
    let goals: Vec<String> = pick[n..2 * n]
        .iter()
        .map(|&c| cell(free[c].0, free[c].1))
        .collect();
    let mut edges = String::new();
    for &(x, y) in &free {
        for (a, b) in [(x + 1, y), (x, y + 1)] {
            if a < k && b < k && !blocked[b * k + a] {
                edges.push_str(&format!("    - [{}, {}]\n", cell(x, y), cell(a, b)));
            }
        }
    }
    let task = match form {
        0 => format!(
            "F G ({})",
            (0..n)
                .map(|i| format!("R{i}@{}", goals[i]))
                .collect::<Vec<_>>()
                .join(" & ")
        ),
        1 => (0..n)
            .map(|i| format!("F G R{i}@{}", goals[i]))
            .collect::<Vec<_>>()
            .join(" & "),
        _ => format!("F G ({})", goals.join(" & ")),
    };
    let regions: Vec<String> = free.iter().map(|&(x, y)| cell(x, y)).collect();
    let robots: String = (0..n)
        .map(|i| format!("  - {{name: R{i}, start: {}}}\n", starts[i]))
        .collect();
    format!(
        "environment:\n  regions: [{}]\n  edges:\n{edges}robots:\n{robots}task: \"{task}\"\n",
        regions.join(", ")
    )
}

/// Plans `text` under a state limit and checks the plan: verified once
/// more, at least the assignment bound and at most `percent` % of it, the
/// same on a second run. The outcome and the bound.
fn checked(text: &str, percent: u128, what: &str) -> (Outcome, u128) {
    let m = parse_mission(text).unwrap();
    let bound = hold_bound(&m).expect("goals held together have the assignment bound");
    let mut options = Options::default();
    options.limits.max_states = Some(2000);
    let (outcome, _) = plan(&m, options.clone()).unwrap();
    let p = match &outcome {
        Outcome::Found(p) => p,
        Outcome::Limit { plan: Some(p), .. } => p,
        other => panic!("{what}: {other:?}"),
    };
    // plan() verified it; the verifier reads the task's formula, not the
    // automaton of compound atoms, and agrees once more.
    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
    assert!(p.objective >= bound, "{what}: {} < {bound}", p.objective);
    assert!(
        p.objective * 100 <= bound * percent,
        "{what}: {} against the bound {bound}",
        p.objective
    );
    let (again, _) = plan(&m, options).unwrap();
    assert_eq!(outcome, again, "{what}: not deterministic");
    (outcome, bound)
}

#[test]
fn goals_of_more_robots_than_a_letter_holds_get_verified_plans() {
    let mut runs = 0;
    for (case, &(k, n)) in [(16, 70), (18, 90), (20, 120)].iter().enumerate() {
        for form in 0..3 {
            let text = mission(k, n, form, 0x5eed_0000 + case as u64);
            // Dense grids (a third of the cells taken): within a tenth of
            // the bound (measured: 1.03 to 1.10).
            let (outcome, bound) = checked(&text, 112, &format!("case {case} form {form}"));
            if let Outcome::Found(p) = &outcome {
                assert_eq!(p.objective, bound, "a plan is proven optimal by the bound");
            }
            runs += 1;
        }
    }
    assert_eq!(runs, 9);
}

/// Teams of 250 robots and more are routed by LaCAM first, then by
/// prioritised routing, the cheaper kept: a dense grid (three in ten cells
/// taken) in each form, verified, at least the bound, within a fifth of
/// it, and the same plan on a second run.
#[test]
fn large_teams_routed_by_lacam_first_get_verified_deterministic_plans() {
    for form in 0..3 {
        checked(
            &mission(30, 260, form, 0x5eed_0250),
            120,
            &format!("form {form}"),
        );
    }
}

#[test]
fn a_compound_atom_that_never_holds_is_named() {
    // 70 goals, one of them a cell no robot may enter (a class without it).
    let text = mission(16, 70, 2, 7);
    let goal = {
        let task = text.lines().find(|l| l.starts_with("task:")).unwrap();
        task.trim_start_matches("task: \"F G (")
            .split(" & ")
            .next()
            .unwrap()
            .to_owned()
    };
    let regions: Vec<&str> = text
        .lines()
        .find(|l| l.starts_with("  regions: ["))
        .unwrap()
        .trim_start_matches("  regions: [")
        .trim_end_matches(']')
        .split(", ")
        .filter(|r| *r != goal)
        .collect();
    let classes = format!(
        "classes:\n  default:\n    regions: [{}]\nrobots:\n",
        regions.join(", ")
    );
    let text = text.replace("robots:\n", &classes);
    let m = parse_mission(&text).unwrap_or_else(|e| panic!("{e}"));
    let (outcome, _) = plan(&m, Options::default()).unwrap();
    let Outcome::Infeasible(reason) = outcome else {
        panic!("{outcome:?}")
    };
    assert!(
        reason.contains(&format!("'{goal}' never holds")),
        "{reason}"
    );
}
