//! `ltlteam plan`.

use ltlteam::document::{region_names, PlanDocument};
use ltlteam::env::Mission;
use ltlteam::message;
use ltlteam::plan::{satisfying_starts, Outcome, Plan, PlanError, Stats};
use ltlteam::session;
use ltlteam::settings::{Caller, Settings};
use std::path::PathBuf;

/// Arguments of `ltlteam plan`.
#[derive(clap::Args)]
pub struct PlanArgs {
    /// The mission file (YAML or JSON).
    mission: PathBuf,
    /// Print the plan as JSON (schema ltlteam/plan/v1).
    #[arg(long)]
    json: bool,
    /// Also write the JSON plan to this file.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// Also report from how many starts the task can be satisfied.
    #[arg(long)]
    all_starts: bool,
    /// The planning settings (one table: `ltlteam::settings`).
    #[command(flatten)]
    settings: super::settings::SettingArgs,
}

fn table(mission: &Mission, p: &Plan) -> String {
    let robots: Vec<&str> = mission.robots.iter().map(|r| r.name.as_str()).collect();
    let configs: Vec<Vec<String>> = region_names(mission, &p.prefix)
        .into_iter()
        .chain(region_names(mission, &p.suffix))
        .collect();
    let width = configs
        .iter()
        .flatten()
        .map(|s| s.chars().count())
        .chain(robots.iter().map(|r| r.chars().count()))
        .max()
        .unwrap_or(2);
    let classes: Vec<&str> = (0..robots.len())
        .map(|i| mission.class_of(i).name.as_str())
        .collect();
    let width = if mission.declares_classes {
        classes
            .iter()
            .map(|c| c.chars().count())
            .max()
            .unwrap_or(0)
            .max(width)
    } else {
        width
    };
    let mut out = format!("{:>5}", "step");
    for r in &robots {
        out.push_str(&format!("  {r:<width$}"));
    }
    out.push('\n');
    if mission.declares_classes {
        out.push_str(&format!("{:>5}", "class"));
        for c in &classes {
            out.push_str(&format!("  {c:<width$}"));
        }
        out.push('\n');
    }
    for (k, c) in configs.iter().enumerate() {
        out.push_str(&format!("{k:>5}"));
        for r in c {
            out.push_str(&format!("  {r:<width$}"));
        }
        if k == 0 && !p.prefix.is_empty() {
            out.push_str("   prefix");
        }
        if k == p.prefix.len() {
            out.push_str("   suffix, repeated forever");
        }
        out.push('\n');
    }
    let alpha = message::thousandths(mission.objective.suffix_weight as u128);
    out.push_str(&format!(
        "cost: prefix {}, suffix {} per cycle{}, objective {} (prefix + {alpha} x suffix)\n",
        message::thousandths(p.prefix_cost as u128),
        message::thousandths(p.suffix_cost as u128),
        if p.suffix_cycles > 1 {
            format!(
                " (the listed suffix is {} cycles, until every robot is back)",
                p.suffix_cycles
            )
        } else {
            String::new()
        },
        message::millionths(p.objective),
    ));
    out
}

fn stats_line(s: &Stats, mission: &Mission) -> String {
    let sets = if mission.declares_classes || s.interchangeable.len() > 1 {
        let names: Vec<String> = s
            .interchangeable
            .iter()
            .map(|b| {
                let names: Vec<&str> = b.iter().map(|&r| mission.robots[r].name.as_str()).collect();
                format!("{{{}}}", names.join(" "))
            })
            .collect();
        format!(" (interchangeable: {})", names.join(" "))
    } else {
        String::new()
    };
    format!(
        "ordered team states {}, quotient states {}{sets}, automaton states {}, product states stored {}, expanded {}, partial nodes {} ({}, {} MiB), time {:.3} ms\n",
        huge(s.team_states),
        huge(s.quotient_states),
        s.automaton_states,
        s.product_states,
        s.expanded,
        s.partial_nodes,
        match s.handed_over_at {
            Some(k) => format!("dijkstra after A* stored {k} states"),
            None => s.engine.name().to_string(),
        },
        s.bytes >> 20,
        s.time_ms
    )
}

/// Runs `ltlteam plan`: 0 found, 1 infeasible, 2 bad input, 3 limit.
pub fn run(args: PlanArgs) -> u8 {
    let loaded = match session::load_mission(&args.mission) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let automaton = match &args.settings.automaton {
        Some(path) => match super::settings::read_automaton(path) {
            Ok(b) => Some(b),
            Err(e) => {
                eprintln!("{e}");
                return 2;
            }
        },
        None => None,
    };
    let settings = Settings {
        automaton,
        ..args.settings.settings.clone()
    };
    let mut mission = loaded.mission.clone();
    let mut options = match settings.apply(&mut mission, Caller::Cli) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    options.limits.cancel = Some(on_ctrl_c());
    let suboptimal = options.suboptimal;
    let bar = spinner(crate::output::quiet());
    let clock = std::time::Instant::now();
    let mut report = |p: ltlteam_plan::limits::Progress| show_progress(&bar, clock, p);
    // Counted first: when the count cannot be made, nothing is planned.
    let starts = if args.all_starts {
        match satisfying_starts(&mission, options.automaton.clone()) {
            Ok((q, r, _)) => Some((q, r)),
            Err(e) => {
                eprintln!("{}", loaded.plan_error(&e));
                return 2;
            }
        }
    } else {
        None
    };
    let result = ltlteam::plan::plan_with_progress(&mission, options, &mut report);
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let (outcome, stats) = match result {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{}", loaded.plan_error(&e));
            return if matches!(e, PlanError::Unverified(_)) {
                70
            } else {
                2
            };
        }
    };
    let pretty = PlanDocument::new(&mission, &outcome, &stats, starts).to_json_pretty();
    if let Some(out) = &args.output {
        if let Err(e) = std::fs::write(out, &pretty) {
            eprintln!("error: cannot write {}: {e}", out.display());
            return 2;
        }
    }
    if args.json {
        out!("{pretty}");
    } else if args.output.is_some() && crate::output::quiet() {
        // The file is the answer.
    } else {
        print_outcome(&mission, &outcome, &stats, suboptimal);
        if let Some((q, r)) = starts {
            outln!(
                "satisfying starts: {q} quotient configurations, {r} robot-specific configurations"
            );
        }
        out!("{}", stats_line(&stats, &mission));
    }
    exit_code(&outcome)
}

/// The exit code of an outcome: 0 found, 1 infeasible, 3 limit.
pub(super) fn exit_code(outcome: &Outcome) -> u8 {
    match outcome {
        Outcome::Found(_) => 0,
        Outcome::Infeasible(_) => 1,
        Outcome::Limit { .. } => 3,
    }
}

/// A flag that Ctrl-C sets, for the limits.
pub(super) fn on_ctrl_c() -> std::sync::Arc<std::sync::atomic::AtomicBool> {
    let cancel = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let flag = cancel.clone();
    // If a handler cannot be installed, Ctrl-C simply ends the process.
    let _ = ctrlc::set_handler(move || flag.store(true, std::sync::atomic::Ordering::Relaxed));
    cancel
}

/// The progress display on a terminal's stderr, unless `quiet`.
pub(super) fn spinner(quiet: bool) -> Option<indicatif::ProgressBar> {
    (!quiet && std::io::IsTerminal::is_terminal(&std::io::stderr())).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                .expect("a valid template"),
        );
        bar
    })
}

/// A spinner that says what a command is at (with the time it has taken),
/// for work without finer progress; cleared when dropped. None when quiet
/// or stderr is no terminal.
pub(super) fn busy(what: String) -> Option<Busy> {
    spinner(crate::output::quiet()).map(|bar| {
        bar.set_message(what);
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        Busy(bar)
    })
}

/// A [`busy`] spinner, cleared when dropped.
pub(super) struct Busy(indicatif::ProgressBar);

impl Drop for Busy {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}

/// Shows a search's progress on the spinner.
pub(super) fn show_progress(
    bar: &Option<indicatif::ProgressBar>,
    clock: std::time::Instant,
    p: ltlteam_plan::limits::Progress,
) {
    if let Some(bar) = bar {
        let secs = clock.elapsed().as_secs_f64().max(1e-3);
        let mut msg = format!(
            "{} product states, {:.0}/s, {} MiB",
            p.states,
            p.states as f64 / secs,
            p.bytes >> 20
        );
        if let Some(b) = p.bound {
            msg.push_str(&format!(", bound {}", message::millionths(b)));
        }
        if let Some(b) = p.best {
            msg.push_str(&format!(", best {}", message::millionths(b)));
        }
        bar.set_message(msg);
        bar.tick();
    }
}

/// Prints an outcome as a table (plan, bound, limit).
pub(super) fn print_outcome(
    mission: &Mission,
    outcome: &Outcome,
    stats: &Stats,
    suboptimal: Option<u64>,
) {
    match outcome {
        Outcome::Found(p) => {
            out!("{}", table(mission, p));
            if let (Some(w), Some(lb)) = (suboptimal, stats.lower_bound) {
                outln!(
                        "bounded-suboptimal (--suboptimal {}): proven within a factor {} of the optimum, which is at least {}",
                        message::thousandths(w as u128),
                        message::thousandths(w as u128),
                        message::millionths(lb)
                    );
            }
        }
        Outcome::Infeasible(r) => outln!("infeasible: {r}"),
        Outcome::Limit {
            reason,
            plan,
            lower_bound,
        } => {
            outln!("limit: {reason}");
            if let Some(p) = plan {
                out!("best plan so far:\n{}", table(mission, p));
                if let Some(lb) = lower_bound {
                    outln!(
                        "proven: the optimum is at least {}, so this plan is within {} of it",
                        message::millionths(*lb),
                        message::millionths(p.objective - lb)
                    );
                }
            } else if let Some(lb) = lower_bound {
                outln!(
                    "proven: the optimum, if any, is at least {}",
                    message::millionths(*lb)
                );
            }
        }
    }
}

/// A team size for people: sizes past 128 bits are saturated, and say so.
fn huge(n: u128) -> String {
    if n == u128::MAX {
        "over 3.4e38".to_string()
    } else {
        n.to_string()
    }
}
