//! Large teams and anytime runs: a first plan by prioritised routing,
//! verified, with a bound that never exceeds the optimum; the exact search
//! on wide states agrees with the narrow one; a time limit never changes an
//! exact answer's objective.

mod support;

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Options, Outcome};
use std::time::{Duration, Instant};

fn cell(x: usize, y: usize) -> String {
    format!("c{x}_{y}")
}

/// The cells `cx_y` of a k x k grid, row by row, and its 4-connected edges
/// as YAML list items.
fn grid(k: usize) -> (Vec<String>, String) {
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
    ((0..k * k).map(|c| cell(c % k, c / k)).collect(), edges)
}

fn grid_mission(k: usize, robots: usize, task: &str) -> String {
    let (regions, edges) = grid(k);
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
fn a_team_of_twelve_gets_a_verified_plan_with_its_gap_under_a_state_limit() {
    let task = "G F c9_9 & G F c0_9 & G F c9_0 & F c5_7 & G F (c2_8 & c8_2) & G !hazard";
    let m = parse_mission(&grid_mission(10, 12, task)).unwrap();
    let mut options = Options::default();
    options.limits.max_states = Some(3000);
    let (outcome, stats) = plan(&m, options.clone()).unwrap();
    let Outcome::Limit {
        plan: Some(p),
        lower_bound: Some(lb),
        reason,
    } = &outcome
    else {
        panic!("{outcome:?}")
    };
    assert!(reason.contains("--max-states"), "{reason}");
    // `F c5_7` makes the product's bound no bound on team runs, and the
    // team-run search holds at most 8 robots: the proven bound is 0.
    assert!(*lb <= p.objective, "{lb} {}", p.objective);
    // The routed plan came first, the answer last; the search ran on wide
    // states.
    assert!(stats.improvements[0].objective >= p.objective);
    assert_eq!(stats.improvements.last().unwrap().objective, p.objective);
    assert!(stats.product_states > 3000 && stats.bytes_per_state > 64);
    // plan() verified it; the verifier agrees once more, and the run is
    // deterministic for a given state limit.
    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
    let (again, _) = plan(&m, options).unwrap();
    assert_eq!(outcome, again);
}

/// A 4 x 4 grid with the robots `active` on it, and `parked` more robots
/// each alone in a region of its own, joined to nothing: they never move
/// and change nothing.
fn with_parked_robots(active: &[&str], parked: usize, task: &str) -> String {
    let (mut regions, edges) = grid(4);
    regions.extend((0..parked).map(|i| format!("bay{i}")));
    let mut robots: String = active
        .iter()
        .enumerate()
        .map(|(i, s)| format!("  - {{name: A{i}, start: {s}}}\n"))
        .collect();
    robots.extend((0..parked).map(|i| format!("  - {{name: P{i}, start: bay{i}}}\n")));
    format!(
        "environment:\n  regions: [{}]\n  edges:\n{edges}robots:\n{robots}task: \"{task}\"\n",
        regions.join(", "),
    )
}

#[test]
fn the_exact_search_on_wide_states_agrees_with_the_narrow_one() {
    // 3 robots that move, then the same with 9 (16 words a state: 25
    // robots of 6 bits) and 61 parked robots (64 robots of 7 bits: 8
    // words) that cannot.
    let starts = ["c0_0", "c3_0", "c0_3"];
    let mut wide_runs = 0;
    for task in [
        "G F (c3_3 & c2_3) & G F c0_0 & G !c1_1",
        "F (c1_2 & c2_1 & G F (c3_3 & c0_1 & F (c3_0 & c0_1)))",
        "G F (c3_3 & c0_3) & G F (c0_0 & c3_0) & G !c1_1",
        "G F c3_3 & G F c0_3 & G F c0_0 & G F c3_0 & G !c2_2",
    ] {
        let small = parse_mission(&with_parked_robots(&starts, 0, task)).unwrap();
        let (want, small_stats) = plan(&small, Options::default()).unwrap();
        let Outcome::Found(want) = want else {
            panic!("{want:?}")
        };
        for parked in [9, 61] {
            let m = parse_mission(&with_parked_robots(&starts, parked, task)).unwrap();
            let (got, stats) = plan(&m, Options::default()).unwrap();
            let Outcome::Found(got) = got else {
                panic!("{parked}: {got:?}")
            };
            assert_eq!(got.objective, want.objective, "{task} with {parked} parked");
            if stats.product_states > 0 {
                // The search ran (the routed plan did not meet the bound).
                assert!(stats.bytes_per_state > small_stats.bytes_per_state);
                wide_runs += 1;
            }
            for c in got.prefix.iter().chain(&got.suffix) {
                assert_eq!(c.len(), 3 + parked);
            }
        }
    }
    // Where routing (resting or shuttling) meets the bound, no search runs.
    assert!(wide_runs >= 2, "{wide_runs}");
}

#[test]
fn a_start_that_breaks_the_task_is_infeasible_for_large_teams_too() {
    // R97 starts in the hazard.
    let m = parse_mission(&grid_mission(10, 98, "G F c9_9 & G !hazard")).unwrap();
    let (outcome, _) = plan(&m, Options::default()).unwrap();
    assert!(matches!(outcome, Outcome::Infeasible(_)), "{outcome:?}");
}

#[test]
fn sixty_four_robots_are_planned() {
    let m = parse_mission(&grid_mission(10, 64, "G F c9_9 & G !hazard")).unwrap();
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    assert_eq!(m.robots.len(), 64);
    assert_eq!(stats.interchangeable, vec![(0..64).collect::<Vec<_>>()]);
    // The routed plan meets the bound: proven optimal.
    let Outcome::Found(p) = outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!(p.prefix.first().map_or(64, Vec::len), 64);
    assert_eq!(stats.lower_bound, Some(p.objective));
}

#[test]
fn a_time_limit_keeps_exact_answers_and_reports_improvements() {
    for (name, text) in support::missions("missions").into_iter().step_by(3) {
        let m = parse_mission(&text).unwrap();
        let (exact, _) = plan(&m, Options::default()).unwrap();
        let mut options = Options::default();
        options.limits.deadline = Some(Instant::now() + Duration::from_secs(600));
        let (timed, stats) = plan(&m, options).unwrap();
        // The same answer; where a first plan meets its proven bound, it
        // stands for the exact search's plan of the same cost.
        match (&exact, &timed) {
            (Outcome::Found(a), Outcome::Found(b)) => {
                assert_eq!(a.objective, b.objective, "{name}")
            }
            _ => assert_eq!(exact, timed, "{name}"),
        }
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

mod random_large_teams {
    use super::*;
    use proptest::prelude::*;

    /// A random large team on a 6 x 6 grid: 9 to 16 robots on distinct
    /// cells, and a task from a few patterns over goal cells.
    fn mission(starts: &[usize], goals: &[usize], pattern: usize) -> String {
        let k = 6;
        let cell = |c: usize| format!("c{}_{}", c % k, c / k);
        let mut text = grid_mission(k, 0, "x");
        // grid_mission places robots row by row; put them where asked.
        let robots: String = starts
            .iter()
            .enumerate()
            .map(|(i, &s)| format!("  - {{name: R{i}, start: {}}}\n", cell(s)))
            .collect();
        let g = |i: usize| cell(goals[i]);
        let task = match pattern {
            0 => format!("G F {} & G F {} & G !hazard", g(0), g(1)),
            1 => format!("F ({} & {}) & G F {}", g(0), g(1), g(2)),
            2 => format!("G F ({} & {}) & G F {}", g(0), g(1), g(2)),
            _ => format!("F {} & G !{}", g(0), g(1)),
        };
        text = text.replace(
            "robots:\ntask: \"x\"\n",
            &format!("robots:\n{robots}task: \"{task}\"\n"),
        );
        text
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

        /// Every plan of a large team, routed or searched on wide states,
        /// passed the verifier (plan() refuses to return one that does
        /// not); the bound never exceeds the plan; the run is deterministic
        /// for a given state limit.
        #[test]
        fn large_team_plans_verify(
            cells in proptest::sample::subsequence((0..36usize).collect::<Vec<_>>(), 12..=19),
            pattern in 0..4usize,
        ) {
            let (goals, starts) = cells.split_at(3);
            let text = mission(starts, goals, pattern);
            let m = parse_mission(&text).unwrap();
            prop_assert!(m.robots.len() > 8);
            let mut options = Options::default();
            options.limits.max_states = Some(2000);
            let (outcome, stats) = plan(&m, options.clone()).unwrap();
            match &outcome {
                // Surveillance (patterns 0 and 2) is planned exactly on the
                // product; a plan for the others carries no proof beyond
                // the explicit search (docs/plan-format.md).
                Outcome::Found(p) if pattern % 2 == 0 => {
                    prop_assert_eq!(stats.lower_bound, Some(p.objective))
                }
                Outcome::Found(p) => prop_assert!(stats.lower_bound.is_some_and(|b| b <= p.objective)),
                Outcome::Limit { plan: Some(p), lower_bound: Some(lb), .. } => {
                    prop_assert!(*lb <= p.objective);
                }
                Outcome::Limit { plan: None, .. } | Outcome::Infeasible(_) => {}
                o => prop_assert!(false, "{o:?}"),
            }
            if let Outcome::Found(p) | Outcome::Limit { plan: Some(p), .. } = &outcome {
                ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
            }
            let (again, _) = plan(&m, options).unwrap();
            prop_assert_eq!(outcome, again);
        }
    }
}

#[test]
fn a_robot_shuttling_between_two_demands_beats_two_robots_resting() {
    // Two neighbouring cells far from the team: one robot going back and
    // forth costs 2 a round, a second robot's trip costs about 10.
    let task = "G F c5_9 & G F c6_9 & G !hazard";
    let m = parse_mission(&grid_mission(10, 12, task)).unwrap();
    let mut options = Options::default();
    options.limits.max_states = Some(500);
    let (outcome, stats) = plan(&m, options).unwrap();
    let p = match &outcome {
        Outcome::Found(p) | Outcome::Limit { plan: Some(p), .. } => p,
        o => panic!("{o:?}"),
    };
    let objectives: Vec<u128> = stats.improvements.iter().map(|i| i.objective).collect();
    assert!(objectives.len() >= 2, "{objectives:?}");
    assert!(objectives.windows(2).all(|w| w[1] < w[0]), "{objectives:?}");
    assert_eq!(*objectives.last().unwrap(), p.objective);
    // The answer's cycle moves, and it verifies (plan() checked it too).
    assert!(p.suffix_cost > 0 && p.suffix.len() >= 2, "{p:?}");
    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
    assert!(stats.lower_bound.is_none_or(|lb| lb <= p.objective));
}

#[test]
fn robots_in_a_patrols_way_rest_off_it_or_step_aside_as_it_passes() {
    // A corridor m0 … m9 with two pockets at m2 and at m7; R1 patrols its
    // ends from m5; R2 must be at m2 again and again, R3 rests on m7; six
    // more robots in bays of their own (a team past the exact search's
    // size, so the router plans first). Under a state limit the routed
    // plan is all there is: R1 goes round from where it stands, R3 rests
    // in a pocket off R1's way (one move, once), and R2, which must come
    // back to m2, steps into a pocket as R1 comes and back once R1 is by
    // again from m0 (one stretch a round): 5 + 9 + 4 moves for R1, 1 for
    // R3, 2 for R2 (the optimum).
    let regions = "m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, p2, q2, p7, q7, bay0, bay1, bay2, bay3, bay4, bay5";
    let edges = "[[m0, m1], [m1, m2], [m2, m3], [m3, m4], [m4, m5], [m5, m6], [m6, m7], [m7, m8], [m8, m9], [m2, p2], [m2, q2], [m7, p7], [m7, q7]]";
    let bays: String = (0..6)
        .map(|i| format!("  - {{name: P{i}, start: bay{i}}}\n"))
        .collect();
    let text = format!(
        "environment:\n  regions: [{regions}]\n  edges: {edges}\nrobots:\n  - {{name: R1, start: m5}}\n  - {{name: R2, start: m2}}\n  - {{name: R3, start: m7}}\n{bays}task: \"G F R1@m0 & G F R1@m9 & G F R2@m2\"\n"
    );
    let m = parse_mission(&text).unwrap();
    let mut options = Options::default();
    options.limits.max_states = Some(50);
    let (outcome, _) = plan(&m, options).unwrap();
    let p = match &outcome {
        Outcome::Found(p) | Outcome::Limit { plan: Some(p), .. } => p,
        o => panic!("{o:?}"),
    };
    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p)).unwrap();
    assert_eq!((p.prefix_cost, p.objective), (1000, 21_000_000), "{p:?}");
    let region = |name: &str| m.environment.region(name).unwrap();
    let corridor: Vec<_> = (0..10).map(|i| region(&format!("m{i}"))).collect();
    let away: Vec<usize> = (0..p.suffix.len())
        .filter(|&t| p.suffix[t][1] != region("m2"))
        .collect();
    assert!(
        !away.is_empty() && away.windows(2).all(|w| w[1] == w[0] + 1),
        "R2 steps aside for one stretch: {p:?}"
    );
    assert!(
        p.suffix.iter().all(|c| !corridor.contains(&c[2])),
        "R3 rests off the corridor: {p:?}"
    );
    // The bound: R1's round, R2 already at m2; the search finds no
    // cheaper plan.
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    let Outcome::Found(best) = outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!(best.objective, 21_000_000);
    assert_eq!(stats.lower_bound, Some(21_000_000));
}

/// The bounds of an anytime run never go down and never claim more than
/// the answer: each improvement's bound is at least the one before and at
/// most its objective, and the answer's bound is at least the last one.
/// On tasks the team-run search may not prove (next steps, until), with
/// large teams under a state limit.
#[test]
fn anytime_bounds_never_go_down_nor_pass_the_answer() {
    let k = 7;
    let tasks = [
        format!("G ({a} -> X !{a}) & G F {a}", a = cell(3, 3)),
        format!(
            "G ({a} -> X !{a}) & G F {a} & G F {b}",
            a = cell(3, 3),
            b = cell(6, 6)
        ),
        format!("(!{a} U {b}) & G F {a}", a = cell(3, 3), b = cell(0, 6)),
        format!(
            "G F {a} & G F {b} & G !hazard",
            a = cell(5, 1),
            b = cell(1, 5)
        ),
    ];
    for (t, task) in tasks.iter().enumerate() {
        for robots in [9, 12] {
            let m = parse_mission(&grid_mission(k, robots, task)).expect("a mission");
            let mut options = Options::default();
            options.limits.max_states = Some(20_000);
            let (outcome, stats) = plan(&m, options).expect("planned");
            let (objective, bound) = match &outcome {
                Outcome::Found(p) => (p.objective, stats.lower_bound.expect("a bound")),
                Outcome::Limit {
                    plan: Some(p),
                    lower_bound,
                    ..
                } => (p.objective, lower_bound.unwrap_or(0)),
                other => panic!("task {t}, {robots} robots: {other:?}"),
            };
            assert!(bound <= objective, "task {t}, {robots} robots");
            let mut before = 0;
            for i in &stats.improvements {
                assert!(
                    i.lower_bound >= before,
                    "task {t}, {robots} robots: {:?}",
                    stats.improvements
                );
                assert!(i.lower_bound <= i.objective, "task {t}: {i:?}");
                before = i.lower_bound;
            }
            assert!(
                bound >= before,
                "task {t}, {robots} robots: the answer's bound {bound} is below a stated {before}"
            );
            assert_eq!(
                stats.improvements.last().map(|i| i.objective),
                Some(objective),
                "task {t}, {robots} robots"
            );
        }
    }
}
