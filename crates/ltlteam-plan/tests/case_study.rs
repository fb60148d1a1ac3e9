//! The paper's case study (section VII), on the reconstructed partition.

mod support;

use ltlteam_automata::hoa::parse_hoa;
use ltlteam_env::{parse_mission, LassoMode, Mission};
use ltlteam_plan::{plan, satisfying_starts, Options, Outcome, Plan};

fn read(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/../../testdata/case-study/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn mission() -> Mission {
    parse_mission(&read("kloetzer-belta-2006.yaml")).unwrap()
}

fn found(outcome: Outcome) -> Plan {
    match outcome {
        Outcome::Found(p) => p,
        other => panic!("expected a plan, got {other:?}"),
    }
}

fn sets(m: &Mission, configs: &[Vec<ltlteam_env::RegionId>]) -> Vec<Vec<String>> {
    configs
        .iter()
        .map(|c| {
            let mut s: Vec<String> = c
                .iter()
                .map(|r| m.environment.regions[r.index()].name.clone())
                .collect();
            s.sort_by_key(|n| n[1..].parse::<u32>().unwrap());
            s
        })
        .collect()
}

#[test]
fn team_sizes_and_satisfying_starts() {
    let m = mission();
    let (_, stats) = plan(&m, Options::default()).unwrap();
    assert_eq!((stats.team_states, stats.quotient_states), (132, 66));
    let (quotient, robots, total) = satisfying_starts(&m, None).unwrap();
    assert_eq!((quotient, robots, total), (36, 72, 66));
}

#[test]
fn the_papers_plan_with_the_ltl2ba_automaton() {
    let mut m = mission();
    m.objective.lasso = LassoMode::Accepting;
    let ba = parse_hoa(&read("ltl2ba-automaton.hoa")).unwrap();
    let (outcome, stats) = plan(
        &m,
        Options {
            automaton: Some(ba),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(stats.automaton_states, 6);
    let p = found(outcome);
    assert_eq!((p.prefix.len(), p.suffix.len(), p.suffix_cycles), (9, 2, 1));
    assert_eq!((p.prefix_cost, p.suffix_cost), (18_000, 2_000));
    let s = sets(&m, &p.prefix);
    let expected: Vec<Vec<&str>> = vec![
        vec!["q1", "q3"],
        vec!["q2", "q5"],
        vec!["q3", "q6"],
        vec!["q5", "q8"],
        vec!["q6", "q12"],
        vec!["q8", "q11"],
        vec!["q10", "q12"],
        vec!["q8", "q11"],
        vec!["q6", "q12"],
    ];
    assert_eq!(s, expected);
    assert_eq!(
        sets(&m, &p.suffix),
        vec![vec!["q5", "q8"], vec!["q6", "q8"]]
    );
    // The structure of the paper's figure 2 (1-based configurations).
    assert_eq!(s[7], s[5]);
    assert_eq!(s[8], s[4]);
    assert_eq!(sets(&m, &p.suffix)[0], s[3]);
}

#[test]
fn our_automaton_and_a_free_lasso() {
    let m = mission();
    let (outcome, stats) = plan(&m, Options::default()).unwrap();
    assert!(stats.automaton_states <= 6);
    let p = found(outcome);
    // The cheapest team lasso costs 18: a prefix of 6, then a cycle of 12
    // that reaches q10 and q12 together inside it. The product's cheapest
    // lasso (19) reaches them in the prefix, because the automaton must
    // pass that state before its accepting part.
    assert_eq!(p.objective, 18_000_000);
    assert_eq!((p.prefix_cost, p.suffix_cost), (6_000, 12_000));
    let mut store = ltlteam_ltl::Store::new();
    let f = ltlteam_ltl::parse(&mut store, &m.task).unwrap();
    let ba = ltlteam_automata::Translator::new()
        .translate(&store, f)
        .unwrap();
    assert_eq!(support::team_run_optimum(&m, &ba), Some(18_000_000));
    // The same plan on every run.
    for _ in 0..3 {
        let (again, _) = plan(&m, Options::default()).unwrap();
        assert_eq!(found(again), p);
    }
}

#[test]
fn infeasible_tasks_say_why() {
    let mut m = mission();
    let reason = |m: &Mission| match plan(m, Options::default()).unwrap().0 {
        Outcome::Infeasible(r) => r,
        other => panic!("expected infeasible, got {other:?}"),
    };
    m.task = "F(q1 & q2 & q3)".into();
    assert!(reason(&m).contains("at least 3 robots"), "{}", reason(&m));
    m.task = "G F q1 & G !q1".into();
    assert!(reason(&m).contains("unsatisfiable"), "{}", reason(&m));
    m.task = "q10 & q12".into();
    let r = reason(&m);
    assert!(
        r.contains("not from this start") && r.contains("of the 66"),
        "{r}"
    );
}
