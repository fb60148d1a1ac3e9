//! Schedules on the planner's corpus: lockstep schedules are correct; the
//! exact check agrees on collisions and exchanges with a brute-force
//! enumeration of interleavings (unrolled over a few cycles, counting
//! occurrences exactly) for lockstep schedules, the empty schedule and
//! every lockstep schedule with one constraint dropped.

use ltlteam::document::PlanDocument;
use ltlteam::env::{parse_mission, Mission};
use ltlteam::exec::{Execution, Move, Schedule, Verdict, ViolationKind};
use ltlteam::plan::{plan, Options, Outcome};
use ltlteam::schedule::{check_schedule, execution, schedule_for, Checked, Scheduled};
use std::collections::HashSet;

fn corpus() -> Vec<(String, Mission)> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let mut files: Vec<_> = std::fs::read_dir(format!("{root}/testdata/missions"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files.push(format!("{root}/examples/kloetzer-belta-2006.yaml").into());
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                parse_mission(&text).unwrap(),
            )
        })
        .collect()
}

fn planned(m: &Mission) -> Option<Scheduled> {
    let (outcome, stats) = plan(m, Options::default()).unwrap();
    if !matches!(outcome, Outcome::Found(_)) {
        return None;
    }
    let doc = PlanDocument::new(m, &outcome, &stats, None);
    Some(execution(m, &doc).unwrap())
}

fn verdict(m: &Mission, s: &Scheduled, schedule: &Schedule) -> Option<Verdict> {
    match check_schedule(m, s, schedule).unwrap() {
        Checked::Verdict(v) => Some(v),
        Checked::NotCheckable => None,
    }
}

#[test]
fn lockstep_schedules_are_correct_on_the_corpus() {
    let (mut checked, mut with_next) = (0, 0);
    for (name, m) in corpus() {
        let Some(s) = planned(&m) else { continue };
        let lockstep = Schedule::lockstep(&s.execution);
        lockstep.validate(&s.execution).unwrap();
        // The document round trip gives the same schedule back.
        let doc = s.document(&lockstep);
        let text = doc.to_json_pretty();
        let back = ltlteam::document::ScheduleDocument::from_json(&text).unwrap();
        assert_eq!(s.schedule(&back).unwrap(), lockstep, "{name}");
        match verdict(&m, &s, &lockstep) {
            Some(Verdict::Correct { .. }) => checked += 1,
            None => with_next += 1,
            Some(v) => panic!("{name}: the lockstep schedule is not correct: {v:?}"),
        }
    }
    println!("{checked} lockstep schedules correct, {with_next} tasks with X");
    assert!(checked >= 100, "{checked} checked, {with_next} with X");
}

#[test]
fn no_synchronisation_breaks_the_case_study() {
    let (_, m) = corpus().pop().unwrap();
    let s = planned(&m).unwrap();
    match verdict(&m, &s, &Schedule::default()) {
        Some(Verdict::Incorrect(v)) => assert_eq!(v.kind, ViolationKind::Collision),
        other => panic!("{other:?}"),
    }
}

/// Whether some interleaving of at most `depth` events that respects the
/// schedule reaches a collision or an exchange: counts of moves done,
/// occurrences compared exactly.
fn brute_force_unsafe(e: &Execution, schedule: &Schedule, depth: usize) -> bool {
    let n = e.robots();
    // Robot r's j-th move: (step, occurrence).
    let nth = |r: usize, j: usize| -> Option<(u32, usize)> {
        let (pre, cyc) = (&e.prefix_moves[r], &e.cycle_moves[r]);
        if j < pre.len() {
            Some((pre[j], 0))
        } else if cyc.is_empty() {
            None
        } else {
            let k = j - pre.len();
            Some((cyc[k % cyc.len()], k / cyc.len()))
        }
    };
    let region = |r: usize, j: usize| -> u32 {
        if j == 0 {
            e.paths[r][0]
        } else {
            e.paths[r][nth(r, j - 1).unwrap().0 as usize + 1]
        }
    };
    // Occurrences of (r, step) done after j moves.
    let done = |r: usize, step: u32, j: usize| -> usize {
        (0..j).filter(|&i| nth(r, i).unwrap().0 == step).count()
    };
    let cycle = |t: u32| e.is_cycle_step(t as usize);
    let allowed = |counts: &[usize], m: Move, occ: usize| -> bool {
        schedule.before.iter().filter(|b| b.then == m).all(|b| {
            let a = b.first.robot as usize;
            let have = done(a, b.first.step, counts[a]);
            if cycle(b.first.step) && cycle(b.then.step) {
                occ < b.lag as usize || have > occ - b.lag as usize
            } else {
                occ > 0 || have > 0
            }
        })
    };
    let mut seen: HashSet<Vec<usize>> = HashSet::new();
    let mut frontier = vec![vec![0usize; n]];
    for _ in 0..depth {
        let mut next = Vec::new();
        for counts in frontier {
            for r in 0..n {
                let Some((step, occ)) = nth(r, counts[r]) else {
                    continue;
                };
                let m = Move {
                    robot: r as u32,
                    step,
                };
                let set = schedule
                    .together
                    .iter()
                    .find(|s| s.contains(&m))
                    .filter(|s| occ == 0 || s.iter().all(|x| cycle(x.step)));
                let event: Vec<Move> = match set {
                    Some(s) => s.clone(),
                    None => vec![m],
                };
                if event.iter().map(|x| x.robot).min() != Some(r as u32) {
                    continue;
                }
                let ok = event.iter().all(|x| {
                    let rr = x.robot as usize;
                    matches!(nth(rr, counts[rr]), Some((st, o)) if st == x.step && (set.is_none() || o == occ))
                        && allowed(&counts, *x, nth(rr, counts[rr]).unwrap().1)
                });
                if !ok {
                    continue;
                }
                let mut after = counts.clone();
                for x in &event {
                    after[x.robot as usize] += 1;
                }
                let before_regions: Vec<u32> = (0..n).map(|r| region(r, counts[r])).collect();
                let regions: Vec<u32> = (0..n).map(|r| region(r, after[r])).collect();
                let distinct: HashSet<u32> = regions.iter().copied().collect();
                if distinct.len() < n {
                    return true;
                }
                for a in &event {
                    for b in &event {
                        let (x, y) = (a.robot as usize, b.robot as usize);
                        if x != y
                            && before_regions[x] == regions[y]
                            && before_regions[y] == regions[x]
                        {
                            return true;
                        }
                    }
                }
                if seen.insert(after.clone()) {
                    next.push(after);
                }
            }
        }
        frontier = next;
    }
    false
}

#[test]
fn collisions_agree_with_brute_force_on_small_plans() {
    let mut compared = 0;
    let mut unsafe_found = 0;
    let mut small_plans = 0;
    for (name, m) in corpus() {
        let Some(s) = planned(&m) else { continue };
        let e = &s.execution;
        let moves: usize = (0..e.robots())
            .map(|r| e.prefix_moves[r].len() + 3 * e.cycle_moves[r].len())
            .sum();
        if e.robots() > 4 || moves > 36 {
            continue;
        }
        small_plans += 1;
        let lockstep = Schedule::lockstep(e);
        let mut variants = vec![lockstep.clone(), Schedule::default()];
        for i in 0..lockstep.before.len() {
            let mut v = lockstep.clone();
            v.before.remove(i);
            variants.push(v);
        }
        let made = schedule_for(&m, &s).unwrap();
        for i in 0..made.schedule.before.len() {
            let mut v = made.schedule.clone();
            v.before.remove(i);
            variants.push(v);
        }
        for i in 0..made.schedule.together.len() {
            let mut v = made.schedule.clone();
            v.together.remove(i);
            variants.push(v);
        }
        variants.push(made.schedule);
        for schedule in variants {
            let Some(v) = verdict(&m, &s, &schedule) else {
                break;
            };
            let exact_unsafe = matches!(&v, Verdict::Incorrect(x) if matches!(x.kind, ViolationKind::Collision | ViolationKind::Exchange));
            let deadlock = matches!(&v, Verdict::Incorrect(x) if x.kind == ViolationKind::Deadlock);
            if deadlock {
                continue;
            }
            let brute = brute_force_unsafe(e, &schedule, moves);
            assert_eq!(exact_unsafe, brute, "{name}: {schedule:?}: {v:?}");
            compared += 1;
            unsafe_found += usize::from(brute);
        }
    }
    println!("{compared} schedules of {small_plans} small plans compared with brute force, {unsafe_found} unsafe");
    assert!(small_plans >= 100, "{small_plans} small plans");
    assert!(compared >= 100, "{compared} compared");
    assert!(unsafe_found >= 10, "{unsafe_found} unsafe");
}

#[test]
fn minimal_schedules_are_correct_and_minimal_on_the_corpus() {
    let (mut plans, mut weaker) = (0, 0);
    for (name, m) in corpus() {
        let Some(s) = planned(&m) else { continue };
        let made = schedule_for(&m, &s).unwrap();
        if made.lockstep_because.is_some() {
            continue;
        }
        let schedule = made.schedule;
        assert!(
            matches!(verdict(&m, &s, &schedule), Some(Verdict::Correct { .. })),
            "{name}: the minimal schedule is not correct"
        );
        for i in 0..schedule.before.len() {
            let mut v = schedule.clone();
            v.before.remove(i);
            assert!(
                matches!(verdict(&m, &s, &v), Some(Verdict::Incorrect(_))),
                "{name}: before[{i}] can be dropped"
            );
            weaker += 1;
        }
        for i in 0..schedule.together.len() {
            let mut v = schedule.clone();
            v.together.remove(i);
            assert!(
                matches!(verdict(&m, &s, &v), Some(Verdict::Incorrect(_))),
                "{name}: together[{i}] can be split"
            );
            weaker += 1;
        }
        plans += 1;
    }
    println!("{plans} minimal schedules, {weaker} one-step-weaker variants, all incorrect");
    assert!(plans >= 100, "{plans} plans");
    // Many corpus plans need no synchronisation at all (one robot, or
    // robots that never meet); 45 constraints were counted when written.
    assert!(weaker >= 40, "{weaker} weaker variants");
}

/// Simulated runs with log-normal(0.5) delays over the whole corpus: with
/// their minimal schedules, no run collides or violates the task.
#[test]
fn simulated_runs_with_minimal_schedules_are_safe_and_satisfy_the_task() {
    let (mut runs, mut plans) = (0, 0);
    for (name, m) in corpus() {
        let Some(s) = planned(&m) else { continue };
        let made = schedule_for(&m, &s).unwrap();
        let summary =
            ltlteam::schedule::simulate_runs(&m, &s, Some(&made.schedule), 100, 7, 0.5, 3).unwrap();
        assert_eq!(
            (summary.collisions, summary.violations, summary.stuck),
            (0, 0, 0),
            "{name}: {summary:?}"
        );
        runs += summary.runs;
        plans += 1;
    }
    println!("{runs} simulated runs over {plans} plans");
    assert!(runs >= 10_000, "{runs} runs over {plans} plans");
}

/// Without a schedule, the robots of the case study collide in most runs.
#[test]
fn without_a_schedule_the_case_study_goes_wrong() {
    let (_, m) = corpus().pop().unwrap();
    let s = planned(&m).unwrap();
    let summary = ltlteam::schedule::simulate_runs(&m, &s, None, 1000, 1, 0.5, 3).unwrap();
    assert!(summary.collisions > 500, "{summary:?}");
    // Violations are counted only where the observed configurations prove
    // them (a bad prefix of the task); the lasso reading of the rest still
    // shows that many runs miss the task (a quarter of them with this plan,
    // whose cycle holds the meeting at q10 and q12).
    assert!(summary.unproven > 200, "{summary:?}");
}

/// The task's atoms made true by each region, for the formula evaluator.
fn word_of(
    m: &Mission,
) -> (
    ltlteam::ltl::Store,
    ltlteam::ltl::FormulaId,
    Vec<Vec<ltlteam::ltl::AtomId>>,
) {
    let mut store = ltlteam::ltl::Store::new();
    let f = m.parse_task(&mut store).unwrap();
    let env = &m.environment;
    let mut atoms = vec![Vec::new(); env.regions.len()];
    for a in store.atoms_of(f) {
        let name = store.atom_name(a).to_owned();
        for (i, r) in env.regions.iter().enumerate() {
            if r.name == name
                || env
                    .groups
                    .iter()
                    .any(|g| g.name == name && g.regions.iter().any(|x| x.index() == i))
            {
                atoms[i].push(a);
            }
        }
    }
    (store, f, atoms)
}

/// Every task violation the check reports is a real one: its execution
/// respects the schedule (replayed with exact counts) and its word, read
/// by the formula evaluator, violates the task. And on small plans, every
/// lasso-shaped execution found by brute force (a prefix of events, then a
/// round in which every robot does its cycle once, repeated) that violates
/// the task is caught by the check.
#[test]
fn task_violations_agree_with_the_formula_evaluator() {
    let (mut reported, mut enumerated) = (0, 0);
    for (name, m) in corpus() {
        let Some(s) = planned(&m) else { continue };
        let e = &s.execution;
        let (store, f, atoms) = word_of(&m);
        let letter = |c: &[u32]| -> Vec<ltlteam::ltl::AtomId> {
            c.iter()
                .flat_map(|&r| atoms[r as usize].iter().copied())
                .collect()
        };
        let mut variants = vec![Schedule::default()];
        let made = schedule_for(&m, &s).unwrap();
        for i in 0..made.schedule.before.len() {
            let mut v = made.schedule.clone();
            v.before.remove(i);
            variants.push(v);
        }
        for schedule in &variants {
            let Some(v) = verdict(&m, &s, schedule) else {
                break;
            };
            if let Verdict::Incorrect(x) = &v {
                if x.kind == ViolationKind::Task && !x.saturated {
                    let mut prefix = vec![letter(&x.start)];
                    prefix.extend(x.prefix.iter().map(|(_, c)| letter(c)));
                    let cycle: Vec<_> = x.cycle.iter().map(|(_, c)| letter(c)).collect();
                    assert!(!cycle.is_empty(), "{name}");
                    let word = ltlteam::ltl::LassoWord::new(prefix, cycle);
                    assert!(
                        !store.evaluate(f, &word),
                        "{name}: the reported execution satisfies the task"
                    );
                    reported += 1;
                }
            }
            // Brute force on small plans: lassos whose round moves every
            // robot through its cycle once, from the end of a lockstep-like
            // prefix (every robot through its prefix and first cycle in
            // the schedule's own order, found by the same search).
            let total: usize = (0..e.robots()).map(|r| e.cycle_moves[r].len()).sum();
            if e.robots() > 4 || total == 0 || total > 14 {
                continue;
            }
            if let Some(bad) = brute_force_violating_round(e, schedule, &letter, &store, f) {
                enumerated += 1;
                assert!(
                    matches!(&v, Verdict::Incorrect(_)),
                    "{name}: brute force found a violating execution {bad:?}, the check says {v:?}"
                );
            }
        }
    }
    println!(
        "{reported} reported task violations confirmed, {enumerated} brute-force violations caught"
    );
    assert!(reported >= 5, "{reported} reported task violations checked");
    // 2 were found when this was written (most corpus tasks hold in any
    // collision-free order).
    assert!(enumerated >= 2, "{enumerated} brute-force violations");
}

/// Called with each complete round (its moves and configurations); true
/// stops the search.
type RoundDone<'a> = dyn FnMut(&[Move], &[Vec<u32>]) -> bool + 'a;

/// From the configuration after every robot's prefix and first cycle (in
/// the lockstep order, which every schedule here allows), all orders of one
/// round of cycle moves that respect the schedule's orderings within the
/// round; the first whose lasso word violates the task.
fn brute_force_violating_round(
    e: &Execution,
    schedule: &Schedule,
    letter: &dyn Fn(&[u32]) -> Vec<ltlteam::ltl::AtomId>,
    store: &ltlteam::ltl::Store,
    f: ltlteam::ltl::FormulaId,
) -> Option<Vec<Move>> {
    let n = e.robots();
    let steps = e.prefix_steps + e.cycle_steps;
    // The lockstep prefix: the plan's configurations through the first cycle.
    let prefix: Vec<Vec<u32>> = (0..=steps)
        .map(|t| (0..n).map(|r| e.paths[r][t]).collect())
        .collect();
    let start: Vec<u32> = prefix.last().unwrap().clone();
    let mut best = None;
    let mut order = Vec::new();
    let mut k = vec![0usize; n];
    let mut configs = vec![start.clone()];
    fn go(
        e: &Execution,
        schedule: &Schedule,
        k: &mut Vec<usize>,
        order: &mut Vec<Move>,
        configs: &mut Vec<Vec<u32>>,
        done: &mut RoundDone<'_>,
    ) -> bool {
        let n = e.robots();
        if (0..n).all(|r| k[r] == e.cycle_moves[r].len()) {
            return done(order, configs);
        }
        for r in 0..n {
            if k[r] == e.cycle_moves[r].len() {
                continue;
            }
            let m = Move {
                robot: r as u32,
                step: e.cycle_moves[r][k[r]],
            };
            // Orderings between cycle moves with lag 0 bind within a round;
            // joined moves are left to the exact check (skip such plans).
            let waits = schedule.before.iter().any(|b| {
                b.then == m && b.lag == 0 && e.is_cycle_step(b.first.step as usize) && {
                    let a = b.first.robot as usize;
                    let pos = e.cycle_moves[a]
                        .iter()
                        .position(|&s| s == b.first.step)
                        .unwrap();
                    k[a] <= pos
                }
            });
            if waits || schedule.together.iter().any(|s| s.contains(&m)) {
                continue;
            }
            let mut c = configs.last().unwrap().clone();
            c[r] = e.paths[r][m.step as usize + 1];
            k[r] += 1;
            order.push(m);
            configs.push(c);
            if go(e, schedule, k, order, configs, done) {
                return true;
            }
            configs.pop();
            order.pop();
            k[r] -= 1;
        }
        false
    }
    let mut done = |order: &[Move], configs: &[Vec<u32>]| -> bool {
        // Collisions are the other tests' business; only collision-free
        // rounds count here.
        if configs.iter().any(|c| {
            let mut s = c.clone();
            s.sort_unstable();
            s.windows(2).any(|w| w[0] == w[1])
        }) {
            return false;
        }
        let word = ltlteam::ltl::LassoWord::new(
            prefix.iter().map(|c| letter(c)).collect(),
            configs[1..].iter().map(|c| letter(c)).collect(),
        );
        if store.evaluate(f, &word) {
            false
        } else {
            best = Some(order.to_vec());
            true
        }
    };
    go(e, schedule, &mut k, &mut order, &mut configs, &mut done);
    best
}
