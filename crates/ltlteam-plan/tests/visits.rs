//! Tours for tasks of visits (`G F a`, `F a`, `G !a`, `F G a`), and rounds
//! for meetings (`G F (a & b)`): on seeded small missions, every plan
//! passes the verifier, its objective is at least the brute-force
//! team-run optimum, and the lower bound is at most that optimum (it is reported, and a plan that meets it is
//! called optimal); a task that forbids every way to a visit is found
//! infeasible exactly when the reference finds no plan.

mod support;

use support::Rng;

use ltlteam_automata::Translator;
use ltlteam_env::parse_mission;
use ltlteam_plan::strategy::plan_visits as plan;
use ltlteam_plan::verify::{verify, PlanToCheck};
use ltlteam_plan::visits::shape::shape;
use ltlteam_plan::visits::space::Toured;

#[test]
fn tours_are_verified_and_their_bound_holds() {
    let mut rng = Rng(0x7015_b0d5);
    let mut tally = Tally::default();
    for case in 0..400 {
        let g = support::small_graph(&mut rng);
        let q = |i: usize| format!("q{}", g.regions[i]);
        let task = match case % 10 {
            0 => format!("G F {} & G F {} & G F {}", q(0), q(1), q(2)),
            1 => format!("F {} & G F {} & G !{}", q(0), q(1), q(3)),
            2 => format!("G F R1@{} & G F {} & F R2@{}", q(0), q(1), q(2)),
            3 => format!("F {} & F {} & F {} & G !{}", q(0), q(1), q(2), q(3)),
            4 => format!(
                "G F ({} | {}) & G F {} & G (!{} & !{})",
                q(0),
                q(1),
                q(2),
                q(3),
                q(4)
            ),
            5 => format!("G F R1@{} & G F R1@{} & G F R2@{}", q(0), q(1), q(2)),
            6 => format!("G F {} & G F {} & G F {} & G F {}", q(0), q(1), q(2), q(3)),
            7 => format!("F G F {} & G F grp & G !{}", q(0), q(1)),
            8 => format!("F G R1@{} & G F {} & G F {}", q(0), q(1), q(2)),
            _ => format!("F G ({} & R2@{}) & G F {} & F {}", q(0), q(1), q(2), q(3)),
        };
        tally.mission(case, &g, &task);
    }
    tally.report("tours");
    let Tally {
        planned,
        checked,
        tight,
        never,
        ..
    } = tally;
    assert!(planned >= 250, "{planned} of 400 planned");
    assert!(never >= 40, "{never} of 400 found infeasible");
    assert!(tight * 10 >= checked, "{tight} of {checked} bounds tight");
}

/// Meetings (`G F (a & b)`, planned in rounds) beside visits, once-visits
/// and forbidden regions, responses (`G (a -> F b)`), sequences
/// (`F (a & F b)`) and goals held for good: the same laws.
#[test]
fn meetings_are_verified_and_their_bound_holds() {
    let mut rng = Rng(0x3ee7_1095);
    let mut tally = Tally::default();
    for case in 0..480 {
        let g = support::small_graph(&mut rng);
        let q = |i: usize| format!("q{}", g.regions[i]);
        let task = match case % 12 {
            0 => format!("G F ({} & {})", q(0), q(1)),
            1 => format!("G F ({} & {}) & G F {} & G !{}", q(0), q(1), q(2), q(3)),
            2 => format!("G F ({} & {}) & G F ({} & {})", q(0), q(1), q(2), q(3)),
            3 => format!("F {} & G F ({} & {})", q(0), q(1), q(2)),
            4 => format!("G F (R1@{} & R2@{}) & G F {}", q(0), q(1), q(2)),
            5 => format!("G F ({} & {} & {}) & G !{}", q(0), q(1), q(2), q(3)),
            6 => format!("G ({} -> F {}) & G F {} & G !{}", q(0), q(1), q(2), q(3)),
            7 => format!(
                "G ({} -> F ({} | {})) & G F ({} & {})",
                q(0),
                q(1),
                q(4),
                q(2),
                q(3)
            ),
            8 => format!("F ({} & F {}) & G F {}", q(0), q(1), q(2)),
            9 => format!(
                "F ({} & F ({} & F {})) & F {} & G !{}",
                q(0),
                q(1),
                q(2),
                q(4),
                q(3)
            ),
            10 => format!("F G R1@{} & G F ({} & {})", q(0), q(1), q(2)),
            11 => format!(
                "F G ({} & R2@{}) & G F ({} & {}) & F {}",
                q(0),
                q(1),
                q(2),
                q(3),
                q(4)
            ),
            _ => unreachable!("twelve shapes"),
        };
        tally.mission(case, &g, &task);
    }
    tally.report("meetings");
    assert!(tally.planned >= 270, "{} of 480 planned", tally.planned);
    assert!(tally.never >= 20, "{} of 480 found infeasible", tally.never);
}

/// The mission text of a small graph, its robots on the last regions.
fn mission_text(g: &support::SmallGraph, task: &str, case: usize) -> String {
    let q = |i: usize| format!("q{}", g.regions[i]);
    let weight = ["1", "0.5", "2"][case % 3];
    g.mission(g.robots, &[("grp", vec![q(2), q(4)])], task, weight)
}

/// What the missions came to.
#[derive(Default)]
struct Tally {
    planned: usize,
    checked: usize,
    tight: usize,
    never: usize,
    optimal: usize,
    ratios: Vec<f64>,
}

impl Tally {
    /// The mission of `task` on the small graph `g`, planned and checked.
    fn mission(&mut self, case: usize, g: &support::SmallGraph, task: &str) {
        let text = mission_text(g, task, case);
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        self.check(case, &m, &text);
    }

    /// Plans `m` and checks the laws against the brute-force optimum.
    fn check(&mut self, case: usize, m: &ltlteam_env::Mission, text: &str) {
        let visits = shape(m).unwrap_or_else(|| panic!("case {case}: not visits\n{text}"));
        let mut store = ltlteam_ltl::Store::new();
        let f = m.parse_task(&mut store).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let optimum = support::team_run_optimum(m, &ba);
        match plan(m, &visits, &Default::default()) {
            Some(Toured::Plan(routed, bound)) => {
                let names = |cs: &[Vec<u16>]| -> Vec<Vec<String>> {
                    cs.iter()
                        .map(|c| {
                            c.iter()
                                .map(|&r| m.environment.regions[r as usize].name.clone())
                                .collect()
                        })
                        .collect()
                };
                let last = routed.configs.len() - 1;
                let objective = routed.prefix_cost as u128 * 1000
                    + m.objective.suffix_weight as u128 * routed.cycle_cost as u128;
                let check = PlanToCheck {
                    robots: m.robots.iter().map(|r| r.name.clone()).collect(),
                    prefix: names(&routed.configs[..last]),
                    suffix: names(&routed.cycle),
                    suffix_cycles: 1,
                    claimed: Some((routed.prefix_cost, routed.cycle_cost, objective)),
                    revision: None,
                };
                verify(m, &check).unwrap_or_else(|e| panic!("case {case}: {e:?}\n{text}"));
                let optimum = optimum.unwrap_or_else(|| {
                    panic!("case {case}: a verified plan, none in the reference\n{text}")
                });
                assert!(
                    objective >= optimum,
                    "case {case}: below the optimum\n{text}"
                );
                assert!(
                    bound <= optimum,
                    "case {case}: bound {bound} above the optimum {optimum}\n{text}"
                );
                self.planned += 1;
                self.optimal += usize::from(objective == optimum);
                self.ratios.push(objective as f64 / optimum.max(1) as f64);
                self.checked += 1;
                self.tight += usize::from(bound == optimum);
            }
            Some(Toured::Never(reason)) => {
                assert!(
                        optimum.is_none(),
                        "case {case}: called infeasible ({reason}), the reference has {optimum:?}\n{text}"
                    );
                self.never += 1;
            }
            None => {}
        }
    }

    fn report(&mut self, what: &str) {
        if std::env::var_os("LTLTEAM_REPORT").is_some() {
            self.ratios.sort_by(f64::total_cmp);
            eprintln!(
                "{what}: {} planned ({} optimal; objective / optimum median {:.3}, worst {:.3}), {} bounds checked, {} tight, {} infeasible",
                self.planned,
                self.optimal,
                self.ratios.get(self.ratios.len() / 2).copied().unwrap_or(0.0),
                self.ratios.last().copied().unwrap_or(0.0),
                self.checked,
                self.tight,
                self.never
            );
        }
    }
}
