//! The `ltlteam` command-line tool.

#[macro_use]
mod output;
mod cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Plan the motion of a robot team from a task in Linear Temporal Logic.
#[derive(Parser)]
#[command(name = "ltlteam", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Quiet: no progress display on stderr, and no word on stdout about a
    /// file written with -o (errors and answers on stdout still print).
    #[arg(short, long, global = true)]
    quiet: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Translate LTL formulas into Büchi automata (HOA by default).
    #[command(
        after_help = "Exit codes: 0 every formula translated; 2 bad input (a formula that does not parse, reported with its line and a caret; the other lines are still translated)."
    )]
    Translate(cmd::translate::Args),
    /// Plan the team's motion for a mission file.
    #[command(
        after_help = "Exit codes: 0 a plan was found; 1 infeasible (with a reason); 2 bad input; 3 a limit was reached (with the best plan so far, if any, and its proven gap)."
    )]
    Plan(cmd::plan::PlanArgs),
    /// Check a plan file against a mission file.
    #[command(
        after_help = "Exit codes: 0 the plan is valid; 1 it breaks the mission (the step, the robots and the rule are named); 2 bad input (a document whose fields do not agree)."
    )]
    Verify(cmd::verify::VerifyArgs),
    /// Revise a plan while the team runs: blocked regions or passages,
    /// lost or displaced robots, a new task.
    #[command(
        after_help = "Exit codes: 0 a revised plan was found; 1 no continuation exists (with a reason); 2 bad input (a plan that does not hold is refused); 3 a limit was reached."
    )]
    Revise(cmd::revise::ReviseArgs),
    /// Draw a plan over its workspace (SVG, animated HTML, waypoints).
    #[command(
        after_help = "Exit codes: 0 written; 2 bad input (a plan that does not hold is refused)."
    )]
    Render(cmd::render::RenderArgs),
    /// Write a schedule that makes a plan safe to execute without lockstep.
    #[command(
        after_help = "Exit codes: 0 written; 2 bad input (a plan that does not hold is refused)."
    )]
    Schedule(cmd::schedule::ScheduleArgs),
    /// Check a schedule exactly: every execution that respects it is safe
    /// and satisfies the task.
    #[command(
        after_help = "Exit codes: 0 the schedule is correct; 1 incorrect (with a violating execution); 2 bad input; 3 not checkable (the task uses X)."
    )]
    VerifySchedule(cmd::schedule::VerifyScheduleArgs),
    /// Simulate asynchronous executions of a plan, with random delays.
    #[command(
        after_help = "Exit codes: 0 no run collided, exchanged, violated the task or got stuck; 1 some did; 2 bad input."
    )]
    Simulate(cmd::schedule::SimulateArgs),
    /// Write the feedback controllers of a plan's moves and waits: on
    /// each region, a velocity field that drives a robot into the next
    /// region through their shared border in bounded time, or keeps it.
    #[command(
        after_help = "Exit codes: 0 written (every controller checked at its vertices); 2 bad input (a plan that does not hold, regions without outlines). See docs/motion.md."
    )]
    Controllers(cmd::motion::ControllersArgs),
    /// Run the team through a plan under its controllers, in continuous
    /// time, and check the trace.
    #[command(
        after_help = "Exit codes: 0 the trace follows the plan (its regions, no wrong facet); 1 it does not; 2 bad input. See docs/motion.md."
    )]
    Trace(cmd::motion::TraceArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    output::set_quiet(cli.quiet);
    // The formula algorithms may recurse as deep as a formula is nested
    // (the parser caps that), so run on a thread with a roomy stack.
    let worker = std::thread::Builder::new()
        .stack_size(512 << 20)
        .spawn(move || match cli.command {
            Command::Translate(args) => cmd::translate::run(args),
            Command::Plan(args) => cmd::plan::run(args),
            Command::Verify(args) => cmd::verify::run(args),
            Command::Revise(args) => cmd::revise::run(args),
            Command::Render(args) => cmd::render::run(args),
            Command::Schedule(args) => cmd::schedule::run_schedule(args),
            Command::VerifySchedule(args) => cmd::schedule::run_verify_schedule(args),
            Command::Simulate(args) => cmd::schedule::run_simulate(args),
            Command::Controllers(args) => cmd::motion::run_controllers(args),
            Command::Trace(args) => cmd::motion::run_trace(args),
        })
        .expect("spawn the worker thread");
    match worker.join() {
        Ok(code) => ExitCode::from(code),
        Err(_) => ExitCode::from(101),
    }
}
