//! `ltlteam controllers` and `ltlteam trace`.

use crate::cmd::verify::load_mission_and_plan;
use ltlteam::motion;
use std::path::PathBuf;

/// Arguments of `ltlteam controllers`.
#[derive(clap::Args)]
pub struct ControllersArgs {
    /// The mission file (its regions need outlines: a polygon partition,
    /// a grid map or free space).
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Where to write the controllers (JSON, schema
    /// ltlteam/controllers/v1); without it, a summary only.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// The speed bound of every velocity, in the mission's units per second.
    #[arg(long, default_value_t = 1.0, value_name = "V")]
    speed: f64,
    /// The robots' safety radius: every region's walls move in by it (the
    /// borders between regions stay), and the regions and passages left
    /// too small are named.
    #[arg(long, default_value_t = 0.0, value_name = "R")]
    radius: f64,
}

/// Arguments of `ltlteam trace`.
#[derive(clap::Args)]
pub struct TraceArgs {
    /// The mission file (its regions need outlines).
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Where to write the trace: .json (schema ltlteam/trace/v1) or .csv
    /// (t,robot,x,y,region); without it, the checks only.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// The speed bound, in the mission's units per second.
    #[arg(long, default_value_t = 1.0, value_name = "V")]
    speed: f64,
    /// The robots' safety radius (with --unicycle, the regions' walls move
    /// in by the radius plus the offset: the axle's body must stay clear).
    #[arg(long, default_value_t = 0.0, value_name = "R")]
    radius: f64,
    /// The integration and sampling step, in seconds (default: a
    /// fiftieth of the quickest move's time bound).
    #[arg(long, value_name = "T")]
    dt: Option<f64>,
    /// Robots are unicycles driven at a point this far ahead of the axle
    /// (feedback linearisation): the trace adds headings and axles, and
    /// checks the turning rate against speed / L.
    #[arg(long, value_name = "L")]
    unicycle: Option<f64>,
    /// Follow this schedule (from `ltlteam schedule`) instead of the
    /// lockstep run: each move starts once its orderings allow.
    #[arg(long, value_name = "SCHEDULE.json")]
    schedule: Option<PathBuf>,
}

fn load(
    mission: &std::path::Path,
    plan: &std::path::Path,
) -> Result<
    (
        ltlteam::session::LoadedMission,
        ltlteam::document::PlanDocument,
    ),
    u8,
> {
    let (loaded, doc) = match load_mission_and_plan(mission, plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return Err(2);
        }
    };
    if let Err(e) = ltlteam::session::require_valid(&loaded.mission, &doc) {
        eprintln!("error: {}: {e}", plan.display());
        return Err(2);
    }
    Ok((loaded, doc))
}

/// Runs `ltlteam controllers`: 0 written, 2 bad input (a plan that does
/// not hold, regions without outlines).
pub fn run_controllers(args: ControllersArgs) -> u8 {
    let (loaded, doc) = match load(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let mission = &loaded.mission;
    let made = match motion::plan_controllers(mission, &doc, args.speed, args.radius) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            eprint!("{}", unusable(mission, args.radius));
            return 2;
        }
    };
    let moves = made.controllers.iter().filter(|c| c.exit.is_some()).count();
    let cells: usize = made.controllers.iter().map(|c| c.cells.len()).sum();
    let worst = made
        .controllers
        .iter()
        .filter_map(|c| c.time_bound)
        .fold(0.0, f64::max);
    let summary = format!(
        "{} controllers ({moves} moves, {} waits), {cells} cells, each checked at its vertices; the slowest move takes at most {worst:.3} s at speed {}",
        made.controllers.len(),
        made.controllers.len() - moves,
        args.speed
    );
    let summary = summary + &said(mission, &made.workspace);
    match &args.output {
        Some(path) => {
            let doc = motion::controllers_document(mission, &made, args.speed);
            let text = serde_json::to_string_pretty(&doc).expect("controllers serialize");
            if let Err(e) = std::fs::write(path, text + "\n") {
                eprintln!("error: {}: {e}", path.display());
                return 2;
            }
            sayln!("wrote {}: {summary}", path.display());
        }
        None => outln!("{summary}"),
    }
    0
}

/// Runs `ltlteam trace`: 0 the trace follows the plan (its regions, no
/// wrong facet), 1 it does not, 2 bad input.
pub fn run_trace(args: TraceArgs) -> u8 {
    let (loaded, doc) = match load(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let mission = &loaded.mission;
    let bar = super::plan::busy(format!("tracing {} robots", mission.robots.len()));
    let reach = args.radius + args.unicycle.unwrap_or(0.0).max(0.0);
    let made = match motion::plan_controllers(mission, &doc, args.speed, reach) {
        Ok(m) => m,
        Err(e) => {
            drop(bar);
            eprintln!("error: {e}");
            eprint!("{}", unusable(mission, reach));
            return 2;
        }
    };
    let scheduled = match &args.schedule {
        None => None,
        Some(path) => {
            let run = match ltlteam::schedule::execution(mission, &doc) {
                Ok(x) => x,
                Err(e) => {
                    eprintln!("error: {e}");
                    return 2;
                }
            };
            match crate::cmd::schedule::read_schedule(&run, path) {
                Ok(s) => Some((run.execution, s)),
                Err(e) => {
                    eprintln!("{e}");
                    return 2;
                }
            }
        }
    };
    let with = scheduled.as_ref().map(|(e, s)| (e, s));
    let (_, trace) = match motion::trace(mission, &doc, &made, args.dt, args.unicycle, with) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    drop(bar);
    let c = &trace.checks;
    let total: f64 = c.step_durations.iter().sum();
    let holds = c.regions_follow_the_plan && c.wrong_facets == 0;
    let turning = c.unicycle.as_ref().map_or(String::new(), |u| {
        format!(
            "; unicycles: turning at most {:.3} rad/s (bound {:.3}), smallest distance between axles {:.4}",
            u.max_turn_rate, u.turn_rate_bound, u.min_body_distance
        )
    });
    let timing = if c.scheduled {
        format!(
            "{} robots by the schedule in {:.3} s",
            c.finish_times.len(),
            c.makespan
        )
    } else {
        format!(
            "{} steps in {total:.3} s (longest {:.3} s)",
            c.step_durations.len(),
            c.step_durations.iter().copied().fold(0.0, f64::max)
        )
    };
    let summary = format!(
        "{timing}; regions {} the plan, {} wrong facets, smallest distance between robots {:.4}{}{turning}",
        if c.regions_follow_the_plan { "follow" } else { "do not follow" },
        c.wrong_facets,
        c.min_distance,
        if c.rotations > 0 {
            format!(", {} rotations went on together", c.rotations)
        } else {
            String::new()
        }
    );
    if let Some(path) = &args.output {
        let csv = path.extension().and_then(|e| e.to_str()) == Some("csv");
        let text = if csv {
            motion::trace_csv(&trace)
        } else {
            serde_json::to_string(&trace).expect("traces serialize") + "\n"
        };
        if let Err(e) = std::fs::write(path, text) {
            eprintln!("error: {}: {e}", path.display());
            return 2;
        }
        sayln!("wrote {}: {summary}", path.display());
    } else {
        outln!("{summary}");
    }
    if holds {
        0
    } else {
        1
    }
}

/// What a reach takes away, said after a summary: the regions too small
/// and the passages closed (nothing for points).
fn said(mission: &ltlteam::env::Mission, ws: &ltlteam::motion_geometry::Workspace) -> String {
    if ws.reach <= 0.0 {
        return String::new();
    }
    let env = &mission.environment;
    let name = |q: usize| env.regions[q].name.as_str();
    let small: Vec<&str> = ws.too_small.iter().map(|&q| name(q)).collect();
    let closed: Vec<String> = ws
        .closed
        .iter()
        .map(|&(a, b)| format!("{}–{}", name(a), name(b)))
        .collect();
    let list = |v: &[String]| {
        if v.is_empty() {
            "none".to_owned()
        } else {
            v.join(", ")
        }
    };
    format!(
        "; for a reach of {}: regions too small: {}; passages closed: {}",
        ws.reach,
        list(&small.iter().map(|s| s.to_string()).collect::<Vec<_>>()),
        list(&closed)
    )
}

/// The regions and passages a reach takes away, as a note for an error
/// (empty when it takes none, or the workspace cannot be read).
fn unusable(mission: &ltlteam::env::Mission, reach: f64) -> String {
    match ltlteam::motion_geometry::Workspace::new(mission, reach) {
        Ok(ws) if ws.reach > 0.0 && !(ws.too_small.is_empty() && ws.closed.is_empty()) => {
            format!("note: {}\n", said(mission, &ws).trim_start_matches("; "))
        }
        _ => String::new(),
    }
}
