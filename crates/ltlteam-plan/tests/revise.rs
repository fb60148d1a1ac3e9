//! Revisions, checked by a brute force that shares no code with the
//! planner. Scenarios come from the mission corpora (`testdata/missions`,
//! `testdata/mixed`) and the small ladder rungs: each mission is planned,
//! the team stops at a seeded step of the plan's run (past the first lap
//! too), and one to three changes of every kind are made (blocked regions
//! and passages, mostly on the plan's way ahead; lost robots; displaced
//! robots; new tasks). For every scenario, the default revision and the
//! repair:
//!
//! - a plan's run (the history, then the plan) is replayed here: every
//!   move under the map as changed, lost robots still, no region shared, no
//!   swap, and the task (or the new one, on the plan alone) evaluated on the
//!   lasso word by the formula evaluator;
//! - the continuation's objective equals the team-run optimum of the
//!   reference (`support::continuation_optimum`: lassos from the team's
//!   configuration over the ordered team, from the automaton states the
//!   history leads to) wherever the planner says it is optimal, and is
//!   never below it; infeasible exactly when the reference finds nothing.
//!
//! `LTLTEAM_REVISIONS_REPORT=1` prints the figures of the closing note.

mod support;

use support::Rng;

use ltlteam_automata::{Buchi, Translator};
use ltlteam_env::{parse_mission, Mission, RegionId};
use ltlteam_ltl::{LassoWord, Store};
use ltlteam_plan::revise::{revise, Change, Dated, Future, Method, Revision};
use ltlteam_plan::{plan, Options, Outcome, Plan};
use std::time::Instant;

fn seed(name: &str, k: u64) -> Rng {
    let mut h = 0xcbf2_9ce4_8422_2325u64 ^ k.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    for b in name.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
    }
    Rng(h | 1)
}

fn unrolled(p: &Plan, k: usize) -> Vec<usize> {
    let c = if k < p.prefix.len() {
        &p.prefix[k]
    } else {
        &p.suffix[(k - p.prefix.len()) % p.suffix.len()]
    };
    c.iter().map(|r| r.index()).collect()
}

fn reach(m: &Mission, i: usize, from: usize) -> Vec<bool> {
    let class = m.class_of(i);
    let mut seen = vec![false; m.environment.regions.len()];
    let mut stack = vec![from];
    seen[from] = true;
    while let Some(r) = stack.pop() {
        for &(q, _) in &class.adjacency[r] {
            if !seen[q.index()] {
                seen[q.index()] = true;
                stack.push(q.index());
            }
        }
    }
    seen
}

/// The changes of one scenario, and where the team stands after them.
struct Scenario {
    step: usize,
    history: Vec<Vec<usize>>,
    current: Vec<usize>,
    changes: Vec<Change>,
}

fn scenario(m: &Mission, p: &Plan, rng: &mut Rng) -> Scenario {
    let env = &m.environment;
    let n = m.robots.len();
    let laps = p.prefix.len() + 2 * p.suffix.len();
    let step = rng.below(laps + 1);
    let history: Vec<Vec<usize>> = (0..step).map(|k| unrolled(p, k)).collect();
    let mut current = unrolled(p, step);
    let ahead: Vec<Vec<usize>> = (step + 1..step + 1 + p.prefix.len() + p.suffix.len())
        .map(|k| unrolled(p, k))
        .collect();
    let mut changes = Vec::new();
    let mut lost = vec![false; n];
    for _ in 0..1 + rng.below(3) {
        match rng.below(5) {
            0 => {
                // Mostly a region on the way ahead.
                let q = if rng.below(4) > 0 && !ahead.is_empty() {
                    let c = &ahead[rng.below(ahead.len())];
                    c[rng.below(n)]
                } else {
                    rng.below(env.regions.len())
                };
                changes.push(Change::Block(RegionId(q as u32)));
            }
            1 => {
                let used: Vec<(usize, usize)> = ahead
                    .windows(2)
                    .flat_map(|w| (0..n).map(|i| (w[0][i], w[1][i])).collect::<Vec<_>>())
                    .filter(|&(a, b)| {
                        a != b
                            && m.environment
                                .move_cost(RegionId(a as u32), RegionId(b as u32))
                                .is_some()
                    })
                    .collect();
                let (a, b) = if rng.below(4) > 0 && !used.is_empty() {
                    used[rng.below(used.len())]
                } else {
                    let e = env.edges[rng.below(env.edges.len())];
                    (e.0.index(), e.1.index())
                };
                changes.push(Change::BlockEdge(RegionId(a as u32), RegionId(b as u32)));
            }
            2 => {
                let i = rng.below(n);
                if !lost[i] {
                    lost[i] = true;
                    changes.push(Change::Lose(i));
                }
            }
            3 => {
                let i = rng.below(n);
                if lost[i]
                    || changes
                        .iter()
                        .any(|c| matches!(c, Change::AtRegion(j, _) if *j == i))
                {
                    continue;
                }
                let can = reach(m, i, current[i]);
                let free: Vec<usize> = (0..env.regions.len())
                    .filter(|&q| can[q] && !current.contains(&q))
                    .collect();
                if !free.is_empty() {
                    let q = free[rng.below(free.len())];
                    current[i] = q;
                    changes.push(Change::AtRegion(i, RegionId(q as u32)));
                }
            }
            _ => {
                let r = |rng: &mut Rng| env.regions[rng.below(env.regions.len())].name.clone();
                let t = match rng.below(4) {
                    0 => format!("G F {} & G F {}", r(rng), r(rng)),
                    1 => format!("F G {}", r(rng)),
                    2 => format!("G F {} & G !{}", r(rng), r(rng)),
                    _ => format!("F ({} & X F {})", r(rng), r(rng)),
                };
                changes.retain(|c| !matches!(c, Change::Task(_)));
                changes.push(Change::Task(t));
            }
        }
    }
    if changes.is_empty() {
        changes.push(Change::Lose(0));
    }
    // A placement moves a robot: changes are listed in the order made.
    Scenario {
        step,
        history,
        current,
        changes,
    }
}

fn automaton(m: &Mission, task: &str) -> Buchi {
    let mut store = Store::new();
    let f = m.parse_formula(&mut store, task).expect("the task parses");
    Translator::new()
        .translate(&store, f)
        .expect("a small automaton")
}

/// The run replayed from the rules: moves, changes, collisions, swaps and
/// the task on the lasso word.
fn replay(m: &Mission, s: &Scenario, task: &str, from: usize, plan: &Plan) -> Result<u64, String> {
    let env = &m.environment;
    let n = m.robots.len();
    let h = s.history.len();
    let ids = |c: &Vec<RegionId>| -> Vec<usize> { c.iter().map(|r| r.index()).collect() };
    let configs: Vec<Vec<usize>> = s
        .history
        .iter()
        .cloned()
        .chain(plan.prefix.iter().map(ids))
        .chain(plan.suffix.iter().map(ids))
        .collect();
    let p = h + plan.prefix.len();
    if configs[h] != s.current {
        return Err("the plan does not start where the team stands".into());
    }
    let mut blocked = vec![false; env.regions.len()];
    let mut closed = Vec::new();
    let mut lost = vec![false; n];
    let mut placed = vec![false; n];
    for c in &s.changes {
        match c {
            Change::Block(q) => blocked[q.index()] = true,
            Change::BlockEdge(a, b) => closed.push((a.index(), b.index())),
            Change::Lose(i) => lost[*i] = true,
            Change::AtRegion(i, _) => placed[*i] = true,
            Change::Task(_) => {}
        }
    }
    let mut cost = 0u64;
    for g in 0..configs.len() {
        let wrap = g + 1 == configs.len();
        let (a, b) = (&configs[g], &configs[if wrap { p } else { g + 1 }]);
        for i in 0..n {
            for j in 0..n {
                if i != j && (b[i] == b[j] || (a[i] == b[j] && a[j] == b[i] && a[i] != b[i])) {
                    return Err(format!("step {g}: robots {i} and {j} meet or swap"));
                }
            }
            if g + 1 == h && !wrap && placed[i] {
                continue;
            }
            let after = g >= h;
            if after && lost[i] {
                if a[i] != b[i] {
                    return Err(format!("step {g}: lost robot {i} moves"));
                }
                continue;
            }
            if after && blocked[b[i]] {
                return Err(format!("step {g}: robot {i} enters a blocked region"));
            }
            if after
                && closed
                    .iter()
                    .any(|&(x, y)| (x, y) == (a[i], b[i]) || (x, y) == (b[i], a[i]))
            {
                return Err(format!("step {g}: robot {i} crosses a closed passage"));
            }
            let c = m
                .class_of(i)
                .move_cost(env, RegionId(a[i] as u32), RegionId(b[i] as u32))
                .ok_or_else(|| format!("step {g}: robot {i} cannot move so"))?;
            if after {
                cost += c;
            }
        }
    }
    let mut store = Store::new();
    let f = m.parse_formula(&mut store, task).expect("the task parses");
    let atoms = store.atoms_of(f);
    let letter = |c: &Vec<usize>, store: &Store| -> Vec<ltlteam_ltl::AtomId> {
        atoms
            .iter()
            .copied()
            .filter(|&a| support::holds(m, store.atom_name(a), c))
            .collect()
    };
    let word = LassoWord::new(
        configs[from..p].iter().map(|c| letter(c, &store)).collect(),
        configs[p..].iter().map(|c| letter(c, &store)).collect(),
    );
    if !store.evaluate(f, &word) {
        return Err("the run breaks the task".into());
    }
    Ok(cost)
}

#[derive(Default)]
struct Figures {
    scenarios: usize,
    infeasible: usize,
    compared: usize,
    unproven: usize,
    repaired: usize,
    time_ratio: Vec<f64>,
    objective_ratio: Vec<f64>,
}

fn check_mission(name: &str, m: &Mission, per_mission: u64, figures: &mut Figures) {
    check_mission_with(name, m, per_mission, figures, Options::default);
}

/// [`check_mission`] with the revisions planned under `options()`.
fn check_mission_with(
    name: &str,
    m: &Mission,
    per_mission: u64,
    figures: &mut Figures,
    options: impl Fn() -> Options,
) {
    let Ok((Outcome::Found(p), _)) = plan(m, Options::default()) else {
        return;
    };
    for k in 0..per_mission {
        let mut rng = seed(name, k);
        let s = scenario(m, &p, &mut rng);
        let h = s.history.len();
        let changes: Vec<Dated> = s
            .changes
            .iter()
            .map(|c| Dated {
                at: h,
                change: c.clone(),
            })
            .collect();
        let rev = Revision {
            mission: m,
            history: s
                .history
                .iter()
                .map(|c| c.iter().map(|&r| RegionId(r as u32)).collect())
                .collect(),
            current: s.current.iter().map(|&r| RegionId(r as u32)).collect(),
            changes,
        };
        let (task, from) = match s.changes.iter().rev().find_map(|c| match c {
            Change::Task(t) => Some(t.clone()),
            _ => None,
        }) {
            Some(t) => (t, h),
            None => (m.task.clone(), 0),
        };
        let what = format!(
            "{name} scenario {k} (step {}, changes {:?})",
            s.step, s.changes
        );
        let clock = Instant::now();
        let (outcome, stats, method) = revise(&rev, options(), None, false, &mut |_| {})
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        let replan_time = clock.elapsed().as_secs_f64();
        assert_eq!(method, Method::Replan);
        // The reference.
        let mut tasked = m.clone();
        tasked.task = task.clone();
        let ba = automaton(&tasked, &task);
        let mut rules = support::Rules::none(m);
        for c in &s.changes {
            match c {
                Change::Block(q) => rules.blocked[q.index()] = true,
                Change::BlockEdge(a, b) => rules.closed.push((a.index(), b.index())),
                Change::Lose(i) => rules.lost[*i] = true,
                _ => {}
            }
        }
        let word: Vec<Vec<usize>> = s.history[from..]
            .iter()
            .cloned()
            .chain([s.current.clone()])
            .collect();
        let init = support::states_after(&tasked, &ba, &word);
        let lost_in_blocked =
            (0..m.robots.len()).any(|i| rules.lost[i] && rules.blocked[s.current[i]]);
        // The reference runs where the ordered team is small.
        let moving = (0..m.robots.len()).filter(|&i| !rules.lost[i]).count() as u32;
        let small = (m.environment.regions.len() as u64).saturating_pow(moving) <= 4096;
        let optimum = if lost_in_blocked {
            Some(None)
        } else if small {
            Some(support::continuation_optimum(
                &tasked, &ba, &s.current, init, &rules,
            ))
        } else {
            None
        };
        if std::env::var_os("LTLTEAM_REVISIONS_TRACE").is_some() {
            eprintln!("{what}: reference {optimum:?}");
        }
        let Some(optimum) = optimum else {
            // Too large for the reference: the run is replayed.
            figures.scenarios += 1;
            if let Outcome::Found(plan) = &outcome {
                replay(&tasked, &s, &task, from, plan).unwrap_or_else(|e| panic!("{what}: {e}"));
                figures.unproven += 1;
            }
            continue;
        };
        figures.scenarios += 1;
        let found = match &outcome {
            Outcome::Found(plan) => Some(plan.clone()),
            Outcome::Limit { plan, .. } => plan.clone(),
            Outcome::Infeasible(_) => None,
        };
        match (&found, optimum) {
            (None, None) => {
                figures.infeasible += 1;
                assert!(
                    matches!(outcome, Outcome::Infeasible(_)),
                    "{what}: {outcome:?}"
                );
            }
            (None, Some(o)) => panic!("{what}: no plan, but the reference finds one of {o}"),
            (Some(plan), None) => panic!("{what}: a plan, but the reference finds none: {plan:?}"),
            (Some(plan), Some(o)) => {
                let cost = replay(&tasked, &s, &task, from, plan)
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_eq!(
                    cost,
                    plan.prefix_cost + plan.suffix_cost * plan.suffix_cycles as u64,
                    "{what}"
                );
                assert!(
                    plan.objective >= o,
                    "{what}: {} below the optimum {o}",
                    plan.objective
                );
                // Every bound holds: never above the optimum.
                assert!(
                    stats.lower_bound.is_none_or(|b| b <= o),
                    "{what}: bound {:?} above the optimum {o}",
                    stats.lower_bound
                );
                if stats.lower_bound == Some(plan.objective) {
                    assert_eq!(
                        plan.objective, o,
                        "{what}: proven optimal, but the reference says {o}"
                    );
                    figures.compared += 1;
                } else {
                    figures.unproven += 1;
                }
            }
        }
        // The repair: verified, never cheaper than the optimum.
        let future = Future {
            prefix: (s.step..p.prefix.len())
                .map(|k| p.prefix[k].clone())
                .collect(),
            cycle: {
                let j = s.step.saturating_sub(p.prefix.len()) % p.suffix.len();
                p.suffix[j..]
                    .iter()
                    .chain(&p.suffix[..j])
                    .cloned()
                    .collect()
            },
            suffix_cycles: p.suffix_cycles,
        };
        let clock = Instant::now();
        let (repaired, _, method) =
            revise(&rev, Options::default(), Some(&future), true, &mut |_| {})
                .unwrap_or_else(|e| panic!("{what}: {e}"));
        let repair_time = clock.elapsed().as_secs_f64();
        match (&repaired, &found) {
            (Outcome::Found(r), Some(best)) => {
                replay(&tasked, &s, &task, from, r)
                    .unwrap_or_else(|e| panic!("{what} (repair): {e}"));
                assert!(
                    r.objective >= optimum.unwrap_or(0),
                    "{what}: repair {r:?} below the optimum {optimum:?} (replan {best:?})"
                );
                if method == Method::Repair {
                    figures.repaired += 1;
                    figures.time_ratio.push(repair_time / replan_time.max(1e-9));
                    if best.objective > 0 {
                        figures
                            .objective_ratio
                            .push(r.objective as f64 / best.objective as f64);
                    }
                }
            }
            (Outcome::Infeasible(_), None) => {}
            (other, _) => panic!("{what}: the repair gives {other:?}, the default {outcome:?}"),
        }
    }
}

fn quantile(xs: &mut [f64], q: f64) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    xs.sort_by(f64::total_cmp);
    xs[((xs.len() - 1) as f64 * q).round() as usize]
}

/// A 3×3 grid (cells cXY) with robots at `starts` and this task.
fn held_mission(starts: &[&str], task: &str) -> Mission {
    let mut text = String::from("environment:\n  regions: [");
    let names: Vec<String> = (0..3)
        .flat_map(|y| (0..3).map(move |x| format!("c{x}{y}")))
        .collect();
    text += &names.join(", ");
    text += "]\n  edges: [";
    let mut edges = Vec::new();
    for y in 0..3 {
        for x in 0..3 {
            if x < 2 {
                edges.push(format!("[c{x}{y}, c{}{y}]", x + 1));
            }
            if y < 2 {
                edges.push(format!("[c{x}{y}, c{x}{}]", y + 1));
            }
        }
    }
    text += &edges.join(", ");
    text += "]\nrobots:\n";
    for (i, s) in starts.iter().enumerate() {
        text += &format!("  - {{name: R{}, start: {s}}}\n", i + 1);
    }
    text += &format!("task: \"{task}\"\n");
    parse_mission(&text).unwrap()
}

#[test]
fn revisions_of_held_goals_keep_their_bound_under_the_optimum() {
    // Goals held for good (`F G`) give a revision its bound from where the
    // team stands: it must never pass the brute-force optimum.
    let mut figures = Figures::default();
    for (starts, task) in [
        (&["c00", "c22"][..], "F G (R1@c20 & R2@c02)"),
        (&["c00", "c22", "c11"][..], "F G (c20 & c02 & c12)"),
        (&["c00", "c10"][..], "F G R1@c22 & F G R2@c21 & G F c00"),
        (&["c01", "c21", "c10"][..], "F G (R1@c12 & R3@c00) & G !c11"),
        (&["c00", "c20"][..], "F G (c02 & c22) & F c11"),
    ] {
        let m = held_mission(starts, task);
        // Without a limit, and under one (first plans, which a bound met
        // ends).
        check_mission(task, &m, 6, &mut figures);
        check_mission_with(task, &m, 6, &mut figures, || {
            let mut o = Options::default();
            o.limits.deadline = Some(Instant::now() + std::time::Duration::from_secs(30));
            o
        });
    }
    assert!(figures.scenarios >= 20, "{} scenarios", figures.scenarios);
    assert!(figures.compared >= 5, "{} proven", figures.compared);
}

#[test]
fn revisions_agree_with_the_brute_force() {
    let mut figures = Figures::default();
    for (name, text) in support::missions("missions") {
        let m = parse_mission(&text).unwrap();
        check_mission(&name, &m, 2, &mut figures);
    }
    for (name, text) in support::missions("mixed") {
        let m = parse_mission(&text).unwrap();
        check_mission(&name, &m, 1, &mut figures);
    }
    for rung in [
        "grid6x6-3robots-surveil3.yaml",
        "grid9x9-3robots-sequence.yaml",
    ] {
        let path = format!(
            "{}/../../testdata/ladder/{rung}",
            env!("CARGO_MANIFEST_DIR")
        );
        let m = parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap();
        check_mission(rung, &m, 3, &mut figures);
    }
    assert!(figures.scenarios >= 200, "{} scenarios", figures.scenarios);
    assert!(
        figures.infeasible >= 10,
        "{} infeasible",
        figures.infeasible
    );
    assert!(figures.compared >= 150, "{} compared", figures.compared);
    assert!(figures.repaired >= 20, "{} repaired", figures.repaired);
    if std::env::var_os("LTLTEAM_REVISIONS_REPORT").is_some() {
        let (mut t, mut o) = (figures.time_ratio.clone(), figures.objective_ratio.clone());
        eprintln!(
            "scenarios {}, infeasible {}, proven and equal to the reference {}, not proven {}, repaired {}; repair/replan time median {:.3} worst {:.3}; objective median {:.3} worst {:.3}",
            figures.scenarios,
            figures.infeasible,
            figures.compared,
            figures.unproven,
            figures.repaired,
            quantile(&mut t, 0.5),
            quantile(&mut t, 1.0),
            quantile(&mut o, 0.5),
            quantile(&mut o, 1.0)
        );
    }
}
