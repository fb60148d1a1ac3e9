//! Teams beyond the exact search and anytime runs: a first plan by
//! prioritised routing, verified, with a bound that never exceeds the
//! optimum; a time limit never changes an exact answer.

mod support;

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Options, Outcome};
use std::time::{Duration, Instant};

fn grid_mission(k: usize, robots: usize, task: &str) -> String {
    let cell = |x: usize, y: usize| format!("c{x}_{y}");
    let mut edges = String::new();
    for y in 0..k {
        for x in 0..k {
            if x + 1 < k {
                edges.push_str(&format!("    - [{}, {}]\n", cell(x, y), cell(x + 1, y)));
            }
            if y + 1 < k {
                edges.push_str(&format!("    - [{}, {}]\n", cell(x, y), cell(x, y + 1)));
            }
        }
    }
    let regions: Vec<String> = (0..k * k).map(|c| cell(c % k, c / k)).collect();
    let robots: String = (0..robots)
        .map(|i| format!("  - {{name: R{i}, start: {}}}\n", cell(i % k, i / k)))
        .collect();
    format!(
        "environment:\n  regions: [{}]\n  edges:\n{edges}  groups:\n    hazard: [{}]\nrobots:\n{robots}task: \"{task}\"\n",
        regions.join(", "),
        cell(k - 1, k - 3),
    )
}

#[test]
fn a_team_of_twelve_gets_a_verified_routed_plan_with_its_gap() {
    let task = "G F c9_9 & G F c0_9 & G F c9_0 & F c5_7 & G F (c2_8 & c8_2) & G !hazard";
    let m = parse_mission(&grid_mission(10, 12, task)).unwrap();
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    let Outcome::Limit {
        plan: Some(p),
        lower_bound: Some(lb),
        reason,
    } = &outcome
    else {
        panic!("{outcome:?}")
    };
    assert!(reason.contains("prioritised routing"), "{reason}");
    assert!(*lb <= p.objective && *lb > 0, "{lb} {}", p.objective);
    assert_eq!(stats.improvements.len(), 1);
    assert_eq!(stats.improvements[0].objective, p.objective);
    // plan() verified it; the verifier agrees once more, and the run is
    // deterministic.
    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
    let (again, _) = plan(&m, Options::default()).unwrap();
    assert_eq!(outcome, again);
}

#[test]
fn a_start_that_breaks_the_task_is_infeasible_for_large_teams_too() {
    // R97 starts in the hazard.
    let m = parse_mission(&grid_mission(10, 98, "G F c9_9 & G !hazard")).unwrap();
    let (outcome, _) = plan(&m, Options::default()).unwrap();
    assert!(matches!(outcome, Outcome::Infeasible(_)), "{outcome:?}");
}

#[test]
fn sixty_four_robots_are_accepted() {
    let m = parse_mission(&grid_mission(10, 64, "G F c9_9 & G !hazard")).unwrap();
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    assert_eq!(m.robots.len(), 64);
    assert_eq!(stats.interchangeable, vec![(0..64).collect::<Vec<_>>()]);
    match outcome {
        Outcome::Limit { plan: Some(p), .. } | Outcome::Found(p) => {
            assert_eq!(p.prefix.first().map_or(64, Vec::len), 64);
        }
        o => panic!("{o:?}"),
    }
}

#[test]
fn a_time_limit_keeps_exact_answers_and_reports_improvements() {
    for (name, text) in support::missions("missions").into_iter().step_by(3) {
        let m = parse_mission(&text).unwrap();
        let (exact, _) = plan(&m, Options::default()).unwrap();
        let mut options = Options::default();
        options.limits.deadline = Some(Instant::now() + Duration::from_secs(600));
        let (timed, stats) = plan(&m, options).unwrap();
        assert_eq!(exact, timed, "{name}");
        if let Outcome::Found(p) = &exact {
            let last = stats.improvements.last().expect("the optimum is reported");
            assert_eq!(last.objective, p.objective, "{name}");
            for w in stats.improvements.windows(2) {
                assert!(w[1].objective < w[0].objective, "{name}");
            }
            for i in &stats.improvements {
                assert!(
                    i.lower_bound <= p.objective && i.objective >= p.objective,
                    "{name}"
                );
            }
        }
    }
}
