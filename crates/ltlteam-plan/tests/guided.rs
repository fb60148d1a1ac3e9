//! The general planner ([`ltlteam_plan::guided_plans`]): the walks of the
//! task automaton's lassos, for tasks beside the shapes the fleet planners
//! know (until, next, nested eventualities, choices, counts, named
//! robots).
//!
//! - On small seeded grids, every plan it gives passes the verifier with
//!   its claimed costs and is never cheaper than the team-run optimum of a
//!   reference that shares no code with it (`support::team_run_optimum`);
//!   it plans most missions the reference says are feasible; the bound at
//!   the start (with the atoms a cycle must switch) never passes that
//!   optimum.
//! - On a 12 × 12 grid with 40 robots (past the explicit search), every
//!   template gets a verified plan, and `plan` under a time limit gives it
//!   out (a verified plan, never "no plan").

mod support;

use ltlteam_automata::Translator;
use ltlteam_env::{parse_mission, Mission};
use ltlteam_ltl::{parse, Store};
use ltlteam_plan::{guided_plans, plan, Options, Outcome};
use support::Rng;

/// Task templates over the cells `a` .. `e` and the group `zone`.
const TEMPLATES: [&str; 14] = [
    "(!{a} U {b}) & G F {a} & G F {c}",
    "G F (({a} & {b}) | ({c} & {d})) & G !zone",
    "G ({a} -> X !{a}) & G F {a} & G F {b}",
    "G F {a} & G F {b} & G !({a} & {b}) & G ({a} -> X ({b} | {c}))",
    "G F ({a} & F ({b} & F {c}))",
    "G ({a} -> F ({b} & F {c})) & G F {a}",
    "F ({a} & {b} & G F ({c} & {d} & F ({e} & {d}))) & G !zone",
    "G F pair>=2 & G F {b} & G !zone",
    "G F R1@{a} & G F R2@{b} & G F {c} & G !zone",
    "F G ({a} | {b}) & G F {c}",
    "G F (!zone U {a}) & G F {b}",
    "F ({a} & X {b}) & G F {c}",
    "G F ({a} & F {b}) & G !zone",
    "(G F {a} | G F {b}) & G F {c}",
];

fn cell(x: usize, y: usize) -> String {
    format!("c{x}_{y}")
}

/// An open `k` × `k` grid, `n` robots on random cells, the template `t`
/// over random cells (none on a start), the zone one random cell.
fn mission(k: usize, n: usize, t: usize, seed: u64) -> Mission {
    mission_of(k, n, TEMPLATES[t], seed, 1000)
}

/// [`mission`] of the template `template`, with the suffix weight `alpha`
/// (thousandths).
fn mission_of(k: usize, n: usize, template: &str, seed: u64, alpha: u64) -> Mission {
    let mut rng = Rng(seed);
    let mut cells: Vec<(usize, usize)> = (0..k * k).map(|c| (c % k, c / k)).collect();
    rng.shuffle(&mut cells);
    let name = |c: (usize, usize)| cell(c.0, c.1);
    let starts = &cells[..n];
    let marks: Vec<String> = cells[n..n + 5].iter().map(|&c| name(c)).collect();
    let zone = name(cells[n + 5]);
    let pair = format!("[{}, {}]", marks[3], marks[4]);
    let mut task = template.to_owned();
    for (key, m) in ["{a}", "{b}", "{c}", "{d}", "{e}"].iter().zip(&marks) {
        task = task.replace(key, m);
    }
    let mut regions = Vec::new();
    let mut edges = Vec::new();
    for y in 0..k {
        for x in 0..k {
            regions.push(cell(x, y));
            if x + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
            }
            if y + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x, y + 1)));
            }
        }
    }
    let robots: String = starts
        .iter()
        .enumerate()
        .map(|(i, &c)| format!("  - {{name: R{}, start: {}}}\n", i + 1, name(c)))
        .collect();
    let text = format!(
        "environment:\n  regions: [{}]\n  edges: [{}]\n  groups:\n    zone: [{zone}]\n    pair: {pair}\nrobots:\n{robots}task: \"{task}\"\n",
        regions.join(", "),
        edges.join(", ")
    );
    let text = format!(
        "{text}objective: {{suffix_weight: {}}}\n",
        alpha as f64 / 1000.0
    );
    parse_mission(&text).expect("a mission")
}

fn reference(m: &Mission) -> Option<u128> {
    let mut store = Store::new();
    let f = parse(&mut store, &m.task).unwrap();
    let ba = Translator::new().translate(&store, f).unwrap();
    support::team_run_optimum(m, &ba)
}

#[test]
fn small_plans_are_verified_and_never_below_the_team_run_optimum() {
    let (mut feasible, mut planned, mut optimal) = (0, 0, 0);
    let (mut bounds_checked, mut tight) = (0, 0);
    for t in 0..TEMPLATES.len() {
        for seed in 0..6u64 {
            // Named robots need two; the pair count too.
            let n = 2 + (seed % 2) as usize;
            let m = mission(3, n, t, 1000 * t as u64 + seed);
            let optimum = reference(&m);
            // The bound at the start (with the cycle's switched atoms)
            // never passes the optimum.
            if let (Some(o), Some(b)) =
                (optimum, ltlteam_plan::start_lower_bound(&m, None).unwrap())
            {
                assert!(
                    b <= o,
                    "template {t}, seed {seed}: bound {b} above the optimum {o}"
                );
                bounds_checked += 1;
                tight += usize::from(b == o);
            }
            let plans = guided_plans(&m, &Options::default()).expect("a model");
            for w in plans.windows(2) {
                assert!(w[1].objective < w[0].objective, "each plan cheaper");
            }
            match (optimum, plans.last()) {
                (None, Some(p)) => panic!(
                    "template {t}, seed {seed}: a plan of {} where the reference finds none",
                    p.objective
                ),
                (Some(o), Some(p)) => {
                    assert!(
                        p.objective >= o,
                        "template {t}, seed {seed}: {} below the optimum {o}",
                        p.objective
                    );
                    ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, p))
                        .expect("a verified plan");
                    feasible += 1;
                    planned += 1;
                    optimal += usize::from(p.objective == o);
                }
                (Some(_), None) => feasible += 1,
                (None, None) => {}
            }
        }
    }
    eprintln!(
        "{planned} of {feasible} feasible planned, {optimal} at the optimum; {bounds_checked} bounds checked, {tight} tight"
    );
    // Most feasible missions get a plan (3 × 3 grids are crowded: the
    // walks fail where robots must dodge each other), half at the
    // optimum (81 and 61 of 84 with the lassos that take demands apart
    // and the variants of each; 69 and 46 before).
    assert!(
        planned * 10 >= feasible * 9,
        "{planned} of {feasible} planned"
    );
    assert!(
        optimal * 2 >= feasible,
        "{optimal} of {feasible} at the optimum"
    );
}

/// Tasks whose cycle must switch atoms (`bounds/toggles.rs`): each must be
/// entered and left again in every round.
const SWITCHING: [&str; 6] = [
    "G F {a} & G F {b} & G !({a} & {b})",
    "G F {a} & G F {b} & G !({a} & {b}) & G ({a} -> X ({b} | {c}))",
    "G F {a} & G F {b} & G !({a} & {b}) & G ({a} -> X {c})",
    "G F {a} & G F {b} & G !({a} & {b}) & G ({b} -> X ({a} | {c} | {d}))",
    "G ({a} -> X !{a}) & G F {a} & G F {b}",
    "G F {a} & G F {b} & G F {c} & G !({a} & {b}) & G !({b} & {c}) & G !({a} & {c})",
];

/// The start bound of seeded missions of `templates` (1 to 3 robots on a
/// 3 × 3 grid, suffix weights 0.5, 1 and 2) against the brute-force
/// team-run optimum: never above it. How many were checked, and how many
/// tight.
fn bounds_below_the_optimum(templates: &[&str], seeds: u64, salt: u64) -> (usize, usize) {
    bound_below_the_optimum(templates, seeds, salt, &|m| {
        Some(
            ltlteam_plan::start_lower_bound(m, None)
                .unwrap()
                .expect("a bound"),
        )
    })
}

/// [`bounds_below_the_optimum`] for the bound `bound` gives (none: not
/// counted).
fn bound_below_the_optimum(
    templates: &[&str],
    seeds: u64,
    salt: u64,
    bound: &dyn Fn(&Mission) -> Option<u128>,
) -> (usize, usize) {
    let (mut checked, mut tight) = (0, 0);
    for (t, template) in templates.iter().enumerate() {
        for seed in 0..seeds {
            for alpha in [500, 1000, 2000] {
                let n = 1 + (seed % 3) as usize;
                let m = mission_of(3, n, template, salt * t as u64 + seed, alpha);
                let Some(o) = reference(&m) else { continue };
                let Some(b) = bound(&m) else { continue };
                assert!(
                    b <= o,
                    "{}, {n} robots, alpha {alpha}: bound {b} above the optimum {o}",
                    m.task
                );
                checked += 1;
                tight += usize::from(b == o);
            }
        }
    }
    eprintln!("{checked} bounds checked, {tight} tight");
    (checked, tight)
}

#[test]
fn the_bound_of_switched_atoms_never_passes_the_team_run_optimum() {
    let (checked, _) = bounds_below_the_optimum(&SWITCHING, 10, 97);
    assert!(checked >= 60, "{checked} feasible missions");
}

/// Tasks with demands before their cycle (`bounds/staged.rs`): the
/// paper's pattern and others like it.
const STAGED: [&str; 5] = [
    "F ({a} & {b} & G F ({c} & {d} & F ({e} & {d})))",
    "F ({a} & G F {b} & G F {c})",
    "F ({a} & F ({b} & G F ({c} & {d})))",
    "F (R1@{a} & G F ({b} & {c}))",
    "F ({a} & {b}) & G F {c} & G !zone",
];

#[test]
fn the_staged_bound_never_passes_the_team_run_optimum() {
    let (checked, _) = bounds_below_the_optimum(&STAGED, 8, 31);
    assert!(checked >= 60, "{checked} feasible missions");
}

/// Counts and visits (`bounds/visit_bound.rs`, held goals in
/// `bounds/hold_bound.rs`): a count of as many robots as its group has
/// regions takes each region.
const COUNTS: [&str; 5] = [
    "G F pair>=2 & G F {a}",
    "G F pair>=2 & G F {b} & G !zone",
    "F G pair>=2 & G F {a}",
    "G F (pair>=2 & {a})",
    "G F pair>=1 & G F R1@{c}",
];

#[test]
fn the_bound_of_counts_and_visits_never_passes_the_team_run_optimum() {
    let (checked, tight) = bound_below_the_optimum(&COUNTS, 10, 53, &|m| {
        ltlteam_plan::bounds::hold_bound::hold_bound(m)
    });
    assert!(
        checked >= 40 && tight > 0,
        "{checked} checked, {tight} tight"
    );
}

#[test]
fn every_template_is_planned_for_forty_robots_and_given_out() {
    for t in 0..TEMPLATES.len() {
        let m = mission(12, 40, t, 77 + t as u64);
        let plans = guided_plans(&m, &Options::default()).expect("a model");
        let best = plans
            .last()
            .unwrap_or_else(|| panic!("template {t}: no plan"));
        ltlteam_plan::verify::verify(&m, &ltlteam_plan::to_check(&m, best))
            .expect("a verified plan");
        let options = Options {
            limits: ltlteam_plan::limits::Limits {
                deadline: Some(std::time::Instant::now() + std::time::Duration::from_secs(2)),
                ..Default::default()
            },
            ..Options::default()
        };
        let (outcome, _) = plan(&m, options).expect("a run");
        let given = match outcome {
            Outcome::Found(p) => p,
            Outcome::Limit { plan: Some(p), .. } => p,
            other => panic!("template {t}: {other:?}"),
        };
        assert!(given.objective <= best.objective, "template {t}");
    }
}
