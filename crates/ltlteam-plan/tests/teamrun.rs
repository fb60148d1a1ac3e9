//! The objective is the cheapest team lasso (docs/plan-format.md, "The
//! objective"), whatever the regions are called and however the task is
//! written. A reference that shares no code with the planner finds it
//! (`support::team_run_optimum`): it builds the team's configurations and
//! moves from the mission itself, and searches lassos over them with the
//! effect of the cycle's word on an automaton of the task (a relation
//! between its states with a flag for passing an accepting state), by
//! plain Dijkstra.
//! Missions come from seeded families: surveillance, sequences, response,
//! the paper's pattern and reach-then-cycle, 2 or 3 robots on 4 to 8
//! regions, suffix weights 0.5, 1 and 2, each under three renamings of its
//! regions and with its conjuncts in another order.

mod support;

use support::Rng;

use ltlteam_automata::Translator;
use ltlteam_env::{parse_mission, Mission};
use ltlteam_ltl::{parse, Store};
use ltlteam_plan::{plan, Options, Outcome};
use std::time::{Duration, Instant};

/// A connected random graph on `n` regions with a few extra edges.
fn graph(rng: &mut Rng, n: usize) -> Vec<(usize, usize)> {
    let mut edges = Vec::new();
    for i in 1..n {
        edges.push((rng.below(i), i));
    }
    for _ in 0..rng.below(n) {
        let (a, b) = (rng.below(n), rng.below(n));
        if a != b && !edges.contains(&(a, b)) && !edges.contains(&(b, a)) {
            edges.push((a.min(b), a.max(b)));
        }
    }
    edges
}

/// A task of `family` over distinct regions `r`, as conjuncts.
fn task(family: usize, r: &[usize]) -> Vec<String> {
    let q = |i: usize| format!("@{}", r[i]);
    match family {
        0 => vec![
            format!("G F {}", q(0)),
            format!("G F {}", q(1)),
            format!("G F {}", q(2)),
        ],
        1 => vec![
            format!("G F {}", q(0)),
            format!("G F {}", q(1)),
            format!("G F {}", q(2)),
            format!("G F {}", q(3)),
        ],
        2 => vec![format!("F ({} & F ({} & F {}))", q(0), q(1), q(2))],
        3 => vec![
            format!("G ({} -> F {})", q(0), q(1)),
            format!("G F {}", q(0)),
            format!("G !{}", q(2)),
        ],
        4 => vec![
            format!("F ({} & {})", q(0), q(1)),
            format!("G F {}", q(2)),
            format!("G F {}", q(3)),
            format!("G !{}", q(4)),
        ],
        _ => vec![
            format!("F {}", q(0)),
            format!("G F {}", q(1)),
            format!("G F {}", q(2)),
        ],
    }
}

/// The mission text with region i named `names[i]`.
fn mission_text(
    n: usize,
    edges: &[(usize, usize)],
    starts: &[usize],
    conjuncts: &[String],
    weight: &str,
    names: &[String],
) -> String {
    let mut t = String::from("environment:\n  regions: [");
    // Listed in name order, so that a renaming also reorders the file.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| names[a].cmp(&names[b]));
    t.push_str(
        &order
            .iter()
            .map(|&i| names[i].clone())
            .collect::<Vec<_>>()
            .join(", "),
    );
    t.push_str("]\n  edges: [");
    t.push_str(
        &edges
            .iter()
            .map(|&(a, b)| format!("[{}, {}]", names[a], names[b]))
            .collect::<Vec<_>>()
            .join(", "),
    );
    t.push_str("]\nrobots:\n");
    for (k, &s) in starts.iter().enumerate() {
        t.push_str(&format!("  - {{name: R{}, start: {}}}\n", k + 1, names[s]));
    }
    let mut task = conjuncts.join(" & ");
    for i in (0..n).rev() {
        task = task.replace(&format!("@{i}"), &names[i]);
    }
    t.push_str(&format!(
        "task: \"{task}\"\nobjective: {{suffix_weight: {weight}}}\n"
    ));
    t
}

/// The reference: the cheapest team lasso by brute force
/// (`support::team_run_optimum`), on our translator's automaton.
fn reference(m: &Mission) -> Option<u128> {
    let mut store = Store::new();
    let f = parse(&mut store, &m.task).unwrap();
    let ba = Translator::new().translate(&store, f).unwrap();
    support::team_run_optimum(m, &ba)
}

fn planned(m: &Mission) -> (Option<u128>, bool) {
    let (outcome, stats) = plan(m, Options::default()).unwrap();
    match outcome {
        Outcome::Found(p) => (Some(p.objective), stats.lower_bound == Some(p.objective)),
        Outcome::Infeasible(_) => (None, true),
        Outcome::Limit { .. } => panic!("no limit was set"),
    }
}

/// Seeded missions of the families above: (regions, edges, starts,
/// conjuncts, suffix weight).
type Family = (
    usize,
    Vec<(usize, usize)>,
    Vec<usize>,
    Vec<String>,
    &'static str,
);

/// The next seeded mission of the families from `rng`; `index` picks its
/// suffix weight.
fn family_mission(rng: &mut Rng, index: usize) -> Family {
    let weights = ["0.5", "1", "2"];
    loop {
        let n = 4 + rng.below(5);
        let robots = 2 + rng.below(2);
        let family = rng.below(6);
        let needed = [3, 4, 3, 3, 5, 3][family];
        if needed + robots > n + 2 || needed > n {
            continue;
        }
        let edges = graph(rng, n);
        let mut regions: Vec<usize> = (0..n).collect();
        rng.shuffle(&mut regions);
        let conjuncts = task(family, &regions[..needed]);
        let mut starts: Vec<usize> = (0..n).collect();
        rng.shuffle(&mut starts);
        starts.truncate(robots);
        return (n, edges, starts, conjuncts, weights[index % 3]);
    }
}

fn family_missions(seed: u64, count: usize) -> Vec<Family> {
    let mut rng = Rng(seed);
    (0..count).map(|i| family_mission(&mut rng, i)).collect()
}

/// Under a time limit a first plan comes before the exact search, and the
/// team-run search (A*, its bounds for team runs) runs first with that
/// plan to beat: the same optimum, proven, and every bound reported on the
/// way at most the optimum.
#[test]
fn a_time_limit_gives_the_same_team_run_optimum_and_sound_bounds() {
    let mut compared = 0;
    let mut below = 0;
    for (n, edges, starts, conjuncts, weight) in family_missions(0x7eed_2026_1217, 150) {
        let names: Vec<String> = (0..n).map(|i| format!("q{i}")).collect();
        let text = mission_text(n, &edges, &starts, &conjuncts, weight, &names);
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let want = reference(&m);
        let mut options = Options::default();
        options.limits.deadline = Some(Instant::now() + Duration::from_secs(600));
        let (outcome, stats) = plan(&m, options).unwrap();
        match (outcome, want) {
            (Outcome::Found(p), Some(w)) => {
                assert_eq!(p.objective, w, "objective against the reference\n{text}");
                assert_eq!(stats.lower_bound, Some(w), "proven\n{text}");
                for i in &stats.improvements {
                    assert!(i.lower_bound <= w, "a bound above the optimum\n{text}");
                    below += usize::from(i.lower_bound > 0 && i.lower_bound < w);
                }
            }
            (Outcome::Infeasible(_), None) => {}
            (o, w) => panic!("{o:?} against {w:?}\n{text}"),
        }
        compared += 1;
    }
    assert_eq!(compared, 150);
    // The bounds are not all trivial.
    assert!(below > 0);
}

#[test]
fn objectives_equal_the_cheapest_team_lasso_under_renamings() {
    let mut rng = Rng(0x5eed_2026_1217);
    let mut missions = 0;
    let mut compared = 0;
    while missions < 300 {
        let (n, edges, starts, conjuncts, weight) = family_mission(&mut rng, missions);
        missions += 1;
        let mut seen: Option<Option<u128>> = None;
        for renaming in 0..3 {
            let mut names: Vec<String> = (0..n).map(|i| format!("q{i}")).collect();
            if renaming > 0 {
                rng.shuffle(&mut names);
            }
            let mut order = conjuncts.clone();
            if renaming == 2 {
                order.reverse();
            }
            let text = mission_text(n, &edges, &starts, &order, weight, &names);
            // The corpus as files, to compare other builds with:
            // LTLTEAM_TEAM_RUNS_DIR=dir cargo test --test teamrun.
            if let Ok(dir) = std::env::var("LTLTEAM_TEAM_RUNS_DIR") {
                let path = format!("{dir}/m{missions:03}-{renaming}.yaml");
                std::fs::write(path, &text).unwrap();
            }
            let m = parse_mission(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
            let (got, proven) = planned(&m);
            let want = reference(&m);
            assert_eq!(got, want, "objective against the reference\n{text}");
            assert!(proven, "the optimum is proven\n{text}");
            if let Some(s) = &seen {
                assert_eq!(*s, got, "renaming changed the objective\n{text}");
            }
            seen = Some(got);
            compared += 1;
        }
    }
    assert_eq!(compared, 900);
}

/// The three cases of the issue that asked for this objective.
#[test]
fn the_cases_that_motivated_the_objective() {
    let cases = [
        (
            "environment:\n  regions: [q0, q1, q2, q3, q4]\n  edges: [[q0, q3], [q0, q4], [q1, q3], [q2, q3], [q3, q4]]\nrobots:\n  - {name: R1, start: q1}\n  - {name: R2, start: q2}\ntask: \"G F q0 & G F q3 & G F q4\"\n",
            4_000_000u128,
        ),
        (
            "environment:\n  regions: [q0, q1, q2, q3, q4]\n  edges: [[q0, q1], [q0, q2], [q1, q3], [q1, q4], [q2, q3]]\nrobots:\n  - {name: R1, start: q4}\n  - {name: R2, start: q1}\ntask: \"G F q0 & G F q1 & G F q2 & G F q3\"\n",
            4_000_000,
        ),
        (
            "environment:\n  regions: [q0, q1, q2, q3, q4, q5, q6]\n  edges: [[q0, q1], [q1, q2], [q2, q3], [q3, q4], [q4, q5], [q5, q6]]\nrobots:\n  - {name: R1, start: q5}\n  - {name: R2, start: q0}\ntask: \"F (q4 & F (q5 & F q3))\"\nobjective: {suffix_weight: 0.5}\n",
            2_000_000,
        ),
    ];
    for (text, want) in cases {
        let m = parse_mission(text).unwrap();
        assert_eq!(reference(&m), Some(want), "reference\n{text}");
        assert_eq!(planned(&m), (Some(want), true), "planner\n{text}");
    }
}
