//! `ltlteam schedule` and `ltlteam verify-schedule`.

use crate::cmd::verify::load_mission_and_plan;
use ltlteam::document::ScheduleDocument;
use ltlteam::exec::{Move, Schedule, Verdict, ViolationKind};
use ltlteam::schedule::{check_schedule, execution, schedule_for, Checked, Scheduled};
use ltlteam::session::{self, InputError};
use std::path::PathBuf;

/// Arguments of `ltlteam schedule`.
#[derive(clap::Args)]
pub struct ScheduleArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Write the schedule here (JSON, schema ltlteam/schedule/v1) instead
    /// of printing it; a line says what was written.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// Write the lockstep schedule (every step joined and ordered) instead
    /// of a minimal one.
    #[arg(long)]
    lockstep: bool,
}

/// Arguments of `ltlteam verify-schedule`.
#[derive(clap::Args)]
pub struct VerifyScheduleArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file.
    plan: PathBuf,
    /// The schedule file (JSON, schema ltlteam/schedule/v1).
    schedule: PathBuf,
}

fn load(
    mission: &std::path::Path,
    plan: &std::path::Path,
) -> Result<(ltlteam::env::Mission, Scheduled), String> {
    let (loaded, doc) = load_mission_and_plan(mission, plan).map_err(|e| e.to_string())?;
    session::require_valid(&loaded.mission, &doc)
        .map_err(|e| format!("error: {}: {e}", plan.display()))?;
    let scheduled =
        execution(&loaded.mission, &doc).map_err(|e| format!("error: {}: {e}", plan.display()))?;
    Ok((loaded.mission, scheduled))
}

/// Runs `ltlteam schedule`: 0 written, 2 bad input.
pub fn run_schedule(args: ScheduleArgs) -> u8 {
    let (mission, scheduled) = match load(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    // The construction checks orderings one by one (a minute for 1,000
    // robots): a spinner says it is at work.
    let bar = super::plan::busy(format!(
        "making a minimal schedule for {} robots",
        scheduled.robots.len()
    ));
    let made = if args.lockstep {
        Ok(ltlteam::schedule::Made {
            schedule: ltlteam::exec::Schedule::lockstep(&scheduled.execution),
            lockstep_because: None,
            checks: 0,
        })
    } else {
        schedule_for(&mission, &scheduled)
    };
    drop(bar);
    let made = match made {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    if let Some(why) = &made.lockstep_because {
        eprintln!("note: the schedule is lockstep: {why}");
    }
    let schedule = made.schedule;
    let text = scheduled.document(&schedule).to_json_pretty();
    match &args.output {
        Some(path) => {
            if let Err(e) = std::fs::write(path, text) {
                eprintln!("error: cannot write {}: {e}", path.display());
                return 2;
            }
            // As `plan -o` and `render -o` do: the file, and a word on it.
            let kind = if args.lockstep { "lockstep" } else { "minimal" };
            sayln!(
                "wrote {}: a {kind} schedule, {} orderings and {} moves made together",
                path.display(),
                schedule.before.len(),
                schedule.together.len()
            );
        }
        None => out!("{text}"),
    }
    0
}

/// Reads a schedule file and checks it against the plan, with messages that
/// point into the file.
pub fn read_schedule(scheduled: &Scheduled, path: &std::path::Path) -> Result<Schedule, String> {
    let file = path.display().to_string();
    let text = session::read_text(path).map_err(|e| e.to_string())?;
    let doc = ScheduleDocument::from_json(&text)
        .map_err(|e| InputError::at(&file, &text, e.line, e.column, e.message, None).to_string())?;
    scheduled
        .schedule(&doc)
        .map_err(|e| format!("error: {file}: {e}"))
}

fn describe(scheduled: &Scheduled, ev: &[Move]) -> String {
    ev.iter()
        .map(|m| {
            let r = m.robot as usize;
            let p = &scheduled.execution.paths[r];
            format!(
                "{} {} -> {} (step {})",
                scheduled.robots[r],
                scheduled.regions[p[m.step as usize] as usize],
                scheduled.regions[p[m.step as usize + 1] as usize],
                m.step
            )
        })
        .collect::<Vec<_>>()
        .join(" with ")
}

fn regions(scheduled: &Scheduled, config: &[u32]) -> String {
    let mut names: Vec<&str> = config
        .iter()
        .map(|&r| scheduled.regions[r as usize].as_str())
        .collect();
    names.sort_unstable();
    format!("{{{}}}", names.join(", "))
}

/// Runs `ltlteam verify-schedule`: 0 correct, 1 incorrect, 2 bad input, 3
/// not checkable.
pub fn run_verify_schedule(args: VerifyScheduleArgs) -> u8 {
    let (mission, scheduled) = match load(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let schedule = match read_schedule(&scheduled, &args.schedule) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let bar = super::plan::busy("checking every order of events".into());
    let checked = check_schedule(&mission, &scheduled, &schedule);
    drop(bar);
    match checked {
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
        Ok(Checked::NotCheckable) => {
            outln!("not checkable: the task uses X, which can tell executions apart by more than the order of events");
            3
        }
        Ok(Checked::Verdict(Verdict::TooLarge)) => {
            outln!(
                "not checkable: the graph of executions passed {} states",
                ltlteam::exec::check::MAX_STATES
            );
            3
        }
        Ok(Checked::Verdict(Verdict::Correct { states })) => {
            outln!("correct: {states} states of the graph of executions checked");
            0
        }
        Ok(Checked::Verdict(Verdict::Incorrect(v))) => {
            let kind = match v.kind {
                ViolationKind::Collision => "collision",
                ViolationKind::Exchange => "exchange",
                ViolationKind::Deadlock => "deadlock",
                ViolationKind::Task => "task violated",
            };
            if v.kind == ViolationKind::Deadlock && !v.waiting.is_empty() {
                outln!("incorrect ({kind}): moves wait on each other in a cycle, each before the next and the last before the first:");
                for m in &v.waiting {
                    outln!("  {}", describe(&scheduled, &[*m]));
                }
            } else {
                outln!("incorrect ({kind}): {}", v.message);
            }
            if !v.prefix.is_empty() || !v.cycle.is_empty() {
                outln!("  start: {}", regions(&scheduled, &v.start));
                for (ev, config) in &v.prefix {
                    outln!(
                        "  {}  => {}",
                        describe(&scheduled, ev),
                        regions(&scheduled, config)
                    );
                }
                if !v.cycle.is_empty() {
                    outln!("  then forever:");
                    for (ev, config) in &v.cycle {
                        outln!(
                            "  {}  => {}",
                            describe(&scheduled, ev),
                            regions(&scheduled, config)
                        );
                    }
                }
            }
            if v.saturated {
                outln!("  (this execution lets a robot run more than a few cycles ahead of one that waits for it; see docs/execution.md)");
            }
            1
        }
    }
}

/// Arguments of `ltlteam simulate`.
#[derive(clap::Args)]
pub struct SimulateArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file.
    plan: PathBuf,
    /// Robots wait where this schedule says; without one, they never wait.
    #[arg(long, value_name = "SCHEDULE.json")]
    schedule: Option<PathBuf>,
    /// How many runs.
    #[arg(long, default_value_t = 100)]
    runs: usize,
    /// The first run's seed (run i uses seed + i).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The delay of a move: its cost times a log-normal factor with median
    /// 1, `lognormal:SIGMA`.
    #[arg(long, default_value = "lognormal:0.5")]
    delay: String,
    /// How many cycles after the prefix each run lasts.
    #[arg(long, default_value_t = 3)]
    cycles: usize,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
}

/// Runs `ltlteam simulate`: 0 no collision and no violation, 1 some, 2 bad
/// input.
pub fn run_simulate(args: SimulateArgs) -> u8 {
    let (mission, scheduled) = match load(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let sigma = match args
        .delay
        .strip_prefix("lognormal:")
        .and_then(|s| s.parse::<f64>().ok())
    {
        Some(s) if s.is_finite() && (0.0..=10.0).contains(&s) => s,
        _ => {
            eprintln!(
                "error: --delay takes lognormal:SIGMA with SIGMA from 0 to 10, found '{}'",
                args.delay
            );
            return 2;
        }
    };
    if args.runs == 0 || args.runs > 10_000_000 {
        eprintln!("error: --runs takes a number from 1 to 10000000");
        return 2;
    }
    if args.cycles == 0 || args.cycles > 1000 {
        eprintln!("error: --cycles takes a number from 1 to 1000");
        return 2;
    }
    let schedule = match &args.schedule {
        None => None,
        Some(path) => match read_schedule(&scheduled, path) {
            Ok(s) => Some(s),
            Err(e) => {
                eprintln!("{e}");
                return 2;
            }
        },
    };
    let bar = super::plan::busy(format!("simulating {} runs", args.runs));
    let summary = match ltlteam::schedule::simulate_runs(
        &mission,
        &scheduled,
        schedule.as_ref(),
        args.runs,
        args.seed,
        sigma,
        args.cycles,
    ) {
        Ok(s) => s,
        Err(e) => {
            drop(bar);
            eprintln!("error: {e}");
            return 2;
        }
    };
    drop(bar);
    if args.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&summary).expect("summaries serialize")
        );
    } else {
        outln!(
            "{} runs: {} with a collision, {} with an exchange, {} violating the task, {} stuck ({} not shown to satisfy it within the observed cycles, which proves nothing); prefix makespan mean {} (95th percentile {}), cycle time mean {}",
            summary.runs,
            summary.collisions,
            summary.exchanges,
            summary.violations,
            summary.stuck,
            summary.unproven,
            summary.prefix_makespan.mean,
            summary.prefix_makespan.p95,
            summary.cycle_time.mean
        );
    }
    if summary.collisions + summary.exchanges + summary.violations + summary.stuck > 0 {
        1
    } else {
        0
    }
}
