//! Schedules for plans executed without lockstep: the plan document as an
//! [`Execution`], schedule documents read and written by robot and region
//! names, and the exact check against the mission's task.

use crate::document::{BeforeRef, MoveRef, PlanDocument, ScheduleDocument, SCHEDULE_SCHEMA};
use crate::{Error, ErrorKind};
use ltlteam_env::Mission;
use ltlteam_exec::{check, minimal, Before, Execution, Minimal, Move, Schedule, Verdict};
use ltlteam_plan::atoms::{robots_letter, Atom};

/// A plan ready for scheduling: its execution and the names to write.
pub struct Scheduled {
    /// The robots' names.
    pub robots: Vec<String>,
    /// The regions' names, by index.
    pub regions: Vec<String>,
    /// The execution.
    pub execution: Execution,
    /// For a revised plan: the task in force, if a revision gave one.
    pub task: Option<String>,
    /// For a revised plan: the configurations before it that count for
    /// the task (the history since the task was given).
    pub since: ltlteam_env::Runs<Vec<u32>>,
}

/// The execution of a plan document (status `found`) in its mission.
pub fn execution(mission: &Mission, plan: &PlanDocument) -> Result<Scheduled, Error> {
    execution_text(mission, plan).map_err(|m| Error::new(ErrorKind::Document, m))
}

fn execution_text(mission: &Mission, plan: &PlanDocument) -> Result<Scheduled, String> {
    let check = plan.to_check()?;
    let env = &mission.environment;
    let ids = |configs: &[Vec<String>], what: &str| -> Result<Vec<Vec<u32>>, String> {
        configs
            .iter()
            .map(|c| {
                c.iter()
                    .map(|name| {
                        env.region(name).map(|r| r.0).ok_or_else(|| {
                            format!("the plan's {what} names an unknown region '{name}'")
                        })
                    })
                    .collect()
            })
            .collect()
    };
    let prefix = ids(&check.prefix, "prefix")?;
    let suffix = ids(&check.suffix, "suffix")?;
    let execution = Execution::new(&prefix, &suffix)?;
    if execution.robots() != check.robots.len() {
        return Err("the plan's configurations do not have one region per robot".into());
    }
    let (mut task, mut since) = (None, ltlteam_env::Runs::new());
    if let Some(rev) = &check.revision {
        let mut from = 0;
        for c in &rev.changes {
            if let ltlteam_plan::verify::ChangeKind::Task(t) = &c.kind {
                if c.at >= from {
                    from = c.at;
                    task = Some(t.clone());
                }
            }
        }
        since = rev
            .history
            .slice(from, rev.history.len())
            .try_map(|c| ids(std::slice::from_ref(c), "history").map(|mut v| v.remove(0)))?;
    }
    Ok(Scheduled {
        robots: check.robots,
        regions: env.regions.iter().map(|r| r.name.clone()).collect(),
        execution,
        task,
        since,
    })
}

impl Scheduled {
    /// The schedule as a document.
    pub fn document(&self, schedule: &Schedule) -> ScheduleDocument {
        let e = &self.execution;
        let m = |mv: &Move| MoveRef(self.robots[mv.robot as usize].clone(), mv.step as usize);
        ScheduleDocument {
            schema: SCHEDULE_SCHEMA.to_owned(),
            robots: self.robots.clone(),
            prefix_steps: e.prefix_steps,
            cycle_steps: e.cycle_steps,
            paths: e
                .paths
                .iter()
                .map(|p| {
                    p.iter()
                        .map(|&r| self.regions[r as usize].clone())
                        .collect()
                })
                .collect(),
            before: schedule
                .before
                .iter()
                .map(|b| BeforeRef {
                    first: m(&b.first),
                    then: m(&b.then),
                    lag: b.lag,
                })
                .collect(),
            together: schedule
                .together
                .iter()
                .map(|set| set.iter().map(m).collect())
                .collect(),
        }
    }

    /// The schedule a document describes, checked against this plan: the
    /// same robots, steps and paths, and moves that exist.
    pub fn schedule(&self, doc: &ScheduleDocument) -> Result<Schedule, Error> {
        self.schedule_text(doc)
            .map_err(|m| Error::new(ErrorKind::Document, m))
    }

    fn schedule_text(&self, doc: &ScheduleDocument) -> Result<Schedule, String> {
        if doc.schema != SCHEDULE_SCHEMA {
            return Err(format!(
                "the schema is '{}', not '{SCHEDULE_SCHEMA}'",
                doc.schema
            ));
        }
        if doc.robots != self.robots {
            return Err(format!(
                "the schedule's robots {:?} are not the plan's {:?}",
                doc.robots, self.robots
            ));
        }
        let e = &self.execution;
        if (doc.prefix_steps, doc.cycle_steps) != (e.prefix_steps, e.cycle_steps) {
            return Err(format!(
                "the schedule has {} prefix and {} cycle steps; the plan has {} and {}",
                doc.prefix_steps, doc.cycle_steps, e.prefix_steps, e.cycle_steps
            ));
        }
        let paths: Vec<Vec<String>> = e
            .paths
            .iter()
            .map(|p| {
                p.iter()
                    .map(|&r| self.regions[r as usize].clone())
                    .collect()
            })
            .collect();
        if doc.paths != paths {
            return Err("the schedule's paths do not agree with the plan".into());
        }
        let steps = e.prefix_steps + e.cycle_steps;
        let mv = |m: &MoveRef, what: &str| -> Result<Move, String> {
            let robot = self.robots.iter().position(|r| *r == m.0).ok_or_else(|| {
                format!(
                    "{what} names an unknown robot '{}'{}",
                    m.0,
                    ltlteam_env::suggest(&m.0, self.robots.iter().map(String::as_str))
                        .map(|s| format!("; {s}"))
                        .unwrap_or_default()
                )
            })?;
            if m.1 >= steps {
                return Err(format!(
                    "{what}: step {} is past the plan's last step, {}",
                    m.1,
                    steps - 1
                ));
            }
            if !e.is_move(robot, m.1) {
                return Err(format!(
                    "{what}: {} does not move at step {} (it stays in {})",
                    m.0, m.1, paths[robot][m.1]
                ));
            }
            Ok(Move {
                robot: robot as u32,
                step: m.1 as u32,
            })
        };
        let mut schedule = Schedule::default();
        for (i, b) in doc.before.iter().enumerate() {
            schedule.before.push(Before {
                first: mv(&b.first, &format!("before[{i}].first"))?,
                then: mv(&b.then, &format!("before[{i}].then"))?,
                lag: b.lag,
            });
        }
        for (i, set) in doc.together.iter().enumerate() {
            let set: Vec<Move> = set
                .iter()
                .enumerate()
                .map(|(j, m)| mv(m, &format!("together[{i}][{j}]")))
                .collect::<Result<_, _>>()?;
            schedule.together.push(set);
        }
        schedule
            .validate_named(e, &|r| self.robots[r as usize].clone())
            .map_err(|e| e.0)?;
        Ok(schedule)
    }
}

/// The outcome of checking a schedule.
pub enum Checked {
    /// The verdict.
    Verdict(Verdict),
    /// The task uses `X`, so the order of events is not all that matters.
    NotCheckable,
}

/// The mission with the task in force for a plan (a revision's new task,
/// if it gave one).
fn tasked(mission: &Mission, scheduled: &Scheduled) -> Mission {
    let mut m = mission.clone();
    if let Some(t) = &scheduled.task {
        m.task = t.clone();
    }
    m
}

/// The automaton of the task's negation and the meaning of its atoms (the
/// letter of a configuration is evaluated on the robots' identities),
/// after what a revised plan's history did for the task; `None` when the
/// task uses `X`.
fn negated_task(
    mission: &Mission,
    scheduled: &Scheduled,
) -> Result<Option<(ltlteam_automata::Buchi, Vec<Atom>)>, String> {
    let (model, uses_next) =
        ltlteam_plan::negated_task_model(mission).map_err(|e| e.to_string())?;
    if uses_next {
        return Ok(None);
    }
    let automaton = if scheduled.since.is_empty() {
        model.automaton
    } else {
        after_history(mission, &model.automaton, &model.atoms, &scheduled.since)
    };
    Ok(Some((automaton, model.atoms)))
}

/// The automaton of what may follow the history `since` (its blocks read
/// as often as they ran).
fn after_history(
    mission: &Mission,
    automaton: &ltlteam_automata::Buchi,
    atoms: &[Atom],
    since: &ltlteam_env::Runs<Vec<u32>>,
) -> ltlteam_automata::Buchi {
    let letters: Vec<(Vec<u64>, usize)> = since
        .runs()
        .iter()
        .map(|r| {
            let l = r.items.iter().map(|c| robots_letter(mission, atoms, c));
            (l.collect(), r.times)
        })
        .collect();
    automaton.after_runs(letters.iter().map(|(l, t)| (&l[..], *t)))
}

/// What [`schedule_for`] made.
pub struct Made {
    /// The schedule.
    pub schedule: Schedule,
    /// Why it is the lockstep schedule, when it is.
    pub lockstep_because: Option<String>,
    /// How many exact checks the construction made.
    pub checks: usize,
}

/// A minimal correct schedule for the plan (see [`ltlteam_exec::minimal`]),
/// or the lockstep schedule when the task uses `X`.
pub fn schedule_for(mission: &Mission, scheduled: &Scheduled) -> Result<Made, Error> {
    schedule_for_text(mission, scheduled).map_err(|m| Error::new(ErrorKind::Schedule, m))
}

fn schedule_for_text(mission: &Mission, scheduled: &Scheduled) -> Result<Made, String> {
    let mission = &tasked(mission, scheduled);
    let Some((automaton, atoms)) = negated_task(mission, scheduled)? else {
        return Ok(Made {
            schedule: Schedule::lockstep(&scheduled.execution),
            lockstep_because: Some(
                "the task uses X, which can tell executions apart by more than the order of events"
                    .into(),
            ),
            checks: 0,
        });
    };
    let letter = |config: &[u32]| robots_letter(mission, &atoms, config);
    match minimal(&scheduled.execution, &automaton, &letter) {
        Minimal::Found { schedule, checks } => Ok(Made {
            schedule,
            lockstep_because: None,
            checks,
        }),
        Minimal::Lockstep(schedule, verdict) => Ok(Made {
            schedule,
            lockstep_because: Some(format!(
                "the lockstep schedule itself did not pass the check ({verdict:?})"
            )),
            checks: 1,
        }),
    }
}

/// Checks a schedule against the mission's task.
pub fn check_schedule(
    mission: &Mission,
    scheduled: &Scheduled,
    schedule: &Schedule,
) -> Result<Checked, Error> {
    check_schedule_text(mission, scheduled, schedule)
        .map_err(|m| Error::new(ErrorKind::Schedule, m))
}

fn check_schedule_text(
    mission: &Mission,
    scheduled: &Scheduled,
    schedule: &Schedule,
) -> Result<Checked, String> {
    let mission = &tasked(mission, scheduled);
    let Some((automaton, atoms)) = negated_task(mission, scheduled)? else {
        return Ok(Checked::NotCheckable);
    };
    let letter = |config: &[u32]| robots_letter(mission, &atoms, config);
    Ok(Checked::Verdict(check(
        &scheduled.execution,
        schedule,
        &automaton,
        &letter,
    )))
}

/// Figures over simulated runs (`ltlteam simulate --json`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SimulationSummary {
    /// Runs made.
    pub runs: usize,
    /// Runs in which two robots were in one region at once.
    pub collisions: usize,
    /// Runs in which two robots swapped across a border.
    pub exchanges: usize,
    /// Runs whose observed configurations already violate the task: no
    /// continuation of what was observed could satisfy it (the task's
    /// automaton has no accepting run left), so each is a proof.
    pub violations: usize,
    /// Runs whose observation, read as if its part after every robot's
    /// first cycle repeated forever, does not satisfy the task. Not a
    /// proof (a finite observation cannot show what comes later, and a
    /// correct schedule can score here), so it does not fail the command;
    /// a sign of where to look.
    pub unproven: usize,
    /// Runs that stopped with moves left and none able to start.
    pub stuck: usize,
    /// When the last robot finished its prefix (seconds per thousand of
    /// cost): mean and 95th percentile.
    pub prefix_makespan: Spread,
    /// The time of one cycle, after the first.
    pub cycle_time: Spread,
}

/// A mean and a 95th percentile.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Spread {
    /// The mean.
    pub mean: f64,
    /// The 95th percentile (nearest rank).
    pub p95: f64,
}

fn spread(mut xs: Vec<f64>) -> Spread {
    if xs.is_empty() {
        return Spread {
            mean: 0.0,
            p95: 0.0,
        };
    }
    xs.sort_by(f64::total_cmp);
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    let rank = ((0.95 * xs.len() as f64).ceil() as usize).clamp(1, xs.len());
    let round = |x: f64| (x * 1e6).round() / 1e6;
    Spread {
        mean: round(mean),
        p95: round(xs[rank - 1]),
    }
}

/// Simulates `runs` executions of the plan (seeds `seed`, `seed + 1`, …)
/// over its prefix and `cycles` cycles, with log-normal delays of shape
/// `sigma`, robots waiting only where `schedule` says. A run violates the
/// task when what it observed proves it: read by the task's automaton, the
/// observed configurations leave no state from which an accepting run
/// remains (a bad prefix). A finite observation cannot prove more, so no
/// run is charged with what its window happened not to show.
pub fn simulate_runs(
    mission: &Mission,
    scheduled: &Scheduled,
    schedule: Option<&Schedule>,
    runs: usize,
    seed: u64,
    sigma: f64,
    cycles: usize,
) -> Result<SimulationSummary, Error> {
    let fail = |m: String| Error::new(ErrorKind::Schedule, m);
    let mission = &tasked(mission, scheduled);
    let env = &mission.environment;
    let model = ltlteam_plan::task_model(mission, None).map_err(|e| fail(e.to_string()))?;
    let after = after_history(mission, &model.automaton, &model.atoms, &scheduled.since);
    let ba = if scheduled.since.is_empty() {
        &model.automaton
    } else {
        &after
    };
    let live = ba.live_states();
    let letter = |config: &[u32]| -> u64 {
        model
            .atoms
            .iter()
            .enumerate()
            .filter(|(_, atom)| atom.holds(mission, config))
            .fold(0u64, |m, (i, _)| m | 1 << i)
    };
    // The formula evaluator's letters, for the lasso reading.
    let mut store = ltlteam_ltl::Store::new();
    let f = mission
        .parse_task(&mut store)
        .map_err(|e| fail(format!("the task does not parse: {e}")))?;
    let mut meanings = Vec::new();
    for a in store.atoms_of(f) {
        let name = store.atom_name(a).to_owned();
        let atom = ltlteam_plan::atoms::resolve(mission, &name).map_err(|e| fail(e.message))?;
        meanings.push((a, atom));
    }
    let observed = |config: &[u32]| -> Vec<ltlteam_ltl::AtomId> {
        meanings
            .iter()
            .filter(|(_, atom)| atom.holds(mission, config))
            .map(|(a, _)| *a)
            .collect()
    };
    // Whether the observed configurations are a bad prefix of the task.
    let violated = |configs: &[Vec<u32>]| -> bool {
        let mut states: Vec<u32> = vec![ba.initial.0];
        for c in configs {
            let l = letter(c);
            let mut next: Vec<u32> = states
                .iter()
                .flat_map(|&q| ba.targets(ltlteam_automata::StateId(q), l))
                .filter(|&t| live[t as usize])
                .collect();
            next.sort_unstable();
            next.dedup();
            if next.is_empty() {
                return true;
            }
            states = next;
        }
        false
    };
    // A move's duration follows its cost for the robot's class; exec asks
    // by regions, so the cheapest class that can make the move answers.
    let cost = |a: u32, b: u32| {
        let (a, b) = (ltlteam_env::RegionId(a), ltlteam_env::RegionId(b));
        mission
            .classes
            .iter()
            .filter_map(|c| c.move_cost(env, a, b))
            .min()
            .unwrap_or(ltlteam_env::COST_SCALE)
    };
    let mut summary = SimulationSummary {
        runs,
        collisions: 0,
        exchanges: 0,
        violations: 0,
        unproven: 0,
        stuck: 0,
        prefix_makespan: spread(Vec::new()),
        cycle_time: spread(Vec::new()),
    };
    let (mut makespans, mut cycle_times) = (Vec::new(), Vec::new());
    // The history before the runs, its repetitions read as often as
    // matter to the task.
    let since_read = scheduled.since.capped(store.repeats_that_matter(f));
    for i in 0..runs {
        let run = ltlteam_exec::simulate(
            &scheduled.execution,
            schedule,
            &cost,
            sigma,
            cycles,
            seed.wrapping_add(i as u64),
        );
        summary.collisions += usize::from(run.collision);
        summary.stuck += usize::from(run.stuck);
        summary.exchanges += usize::from(run.exchange);
        if violated(&run.configs) {
            summary.violations += 1;
        } else {
            let split = run.window.min(run.configs.len() - 1);
            let word = ltlteam_ltl::LassoWord::new(
                since_read
                    .iter()
                    .chain(&run.configs[..split])
                    .map(|c| observed(c))
                    .collect(),
                run.configs[split..].iter().map(|c| observed(c)).collect(),
            );
            if !store.evaluate(f, &word) {
                summary.unproven += 1;
            }
        }
        makespans.push(run.prefix_makespan);
        cycle_times.push(run.cycle_time);
    }
    summary.prefix_makespan = spread(makespans);
    summary.cycle_time = spread(cycle_times);
    Ok(summary)
}
