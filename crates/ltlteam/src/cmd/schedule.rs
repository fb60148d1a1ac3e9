//! `ltlteam schedule` and `ltlteam verify-schedule`.

use crate::cmd::verify::load_mission_and_plan;
use ltlteam::document::ScheduleDocument;
use ltlteam::exec::{Move, Verdict, ViolationKind};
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
    /// of printing it.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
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
    let made = match schedule_for(&mission, &scheduled) {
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
        }
        None => out!("{text}"),
    }
    0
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
    let file = args.schedule.display().to_string();
    let doc = match session::read_text(&args.schedule).and_then(|text| {
        ScheduleDocument::from_json(&text)
            .map_err(|e| InputError::at(&file, &text, e.line, e.column, e.message, None))
    }) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let schedule = match scheduled.schedule(&doc) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {file}: {e}");
            return 2;
        }
    };
    match check_schedule(&mission, &scheduled, &schedule) {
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
