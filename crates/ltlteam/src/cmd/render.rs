//! `ltlteam render`.

use crate::cmd::verify::load_mission_and_plan;
use ltlteam::document::WaypointsDocument;
use ltlteam::render;
use std::path::PathBuf;

/// Arguments of `ltlteam render`.
#[derive(clap::Args)]
pub struct RenderArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Where to write: .svg (a picture), .html (an animated page), or .json
    /// / .csv (waypoints per robot in map coordinates).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: PathBuf,
    /// With .json waypoints: add this schedule's orderings (`wait_for`) and
    /// joined moves (`join`) to the waypoints; with .html: animate one
    /// simulated run in which the robots wait only where the schedule says.
    #[arg(long, value_name = "SCHEDULE.json")]
    schedule: Option<PathBuf>,
    /// Draw these continuous traces (`ltlteam trace -o trace.json`) under
    /// the plan's paths (.svg), and animate the team along them in time
    /// (.html).
    #[arg(long, value_name = "TRACE.json")]
    trace: Option<PathBuf>,
}

/// The plan's execution and the schedule a file describes.
fn read_schedule(
    mission: &ltlteam::env::Mission,
    plan: &ltlteam::document::PlanDocument,
    path: &std::path::Path,
) -> Result<(ltlteam::exec::Execution, ltlteam::exec::Schedule), String> {
    let scheduled =
        ltlteam::schedule::execution(mission, plan).map_err(|e| format!("error: {e}"))?;
    let schedule = crate::cmd::schedule::read_schedule(&scheduled, path)?;
    Ok((scheduled.execution, schedule))
}

/// The configurations of one simulated run (log-normal(0.5) delays, seed
/// 0, two cycles), as a drawing: one configuration per event, the part
/// after every robot's first cycle as the suffix.
fn simulated_drawing(
    mission: &ltlteam::env::Mission,
    drawing: &render::Drawing,
    e: &ltlteam::exec::Execution,
    s: &ltlteam::exec::Schedule,
) -> render::Drawing {
    let env = &mission.environment;
    let cost = |a: u32, b: u32| {
        env.move_cost(ltlteam::env::RegionId(a), ltlteam::env::RegionId(b))
            .unwrap_or(ltlteam::env::COST_SCALE)
    };
    let run = ltlteam::exec::simulate(e, Some(s), &cost, 0.5, 2, 0);
    let names = |cs: &[Vec<u32>]| -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|&r| env.regions[r as usize].name.clone())
                    .collect()
            })
            .collect()
    };
    let split = run.window.min(run.configs.len() - 1);
    render::Drawing {
        robots: drawing.robots.clone(),
        prefix: names(&run.configs[..split]),
        suffix: names(&run.configs[split..]),
        ..drawing.clone()
    }
}

/// Runs `ltlteam render`: 0 written, 2 bad input.
pub fn run(args: RenderArgs) -> u8 {
    let (loaded, doc) = match load_mission_and_plan(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let mission = &loaded.mission;
    if let Err(e) = ltlteam::session::require_valid(mission, &doc) {
        eprintln!("error: {}: {e}", args.plan.display());
        return 2;
    }
    let mut drawing = match doc.to_drawing(mission) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {}: {e}", args.plan.display());
            return 2;
        }
    };
    if let Some(path) = &args.trace {
        let read = ltlteam::session::read_text(path)
            .map_err(|e| e.to_string())
            .and_then(|text| {
                ltlteam::motion::read_trace(&text, &drawing.robots)
                    .map_err(|e| format!("error: {}: {e}", path.display()))
            });
        match read {
            Ok((times, positions)) => {
                drawing.trace_times = times;
                drawing.traces = positions;
            }
            Err(e) => {
                eprintln!("{e}");
                return 2;
            }
        }
    }
    let schedule = match &args.schedule {
        None => None,
        Some(path) => match read_schedule(mission, &doc, path) {
            Ok(x) => Some(x),
            Err(e) => {
                eprintln!("{e}");
                return 2;
            }
        },
    };
    let bar = super::plan::busy(format!("drawing {} robots", mission.robots.len()));
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("");
    if args.trace.is_some() && !matches!(ext, "svg" | "html" | "htm") {
        eprintln!("error: --trace applies to .svg pictures and .html pages; a .{ext} file does not draw traces");
        return 2;
    }
    if schedule.is_some() && !matches!(ext, "html" | "htm" | "json") {
        eprintln!(
            "error: --schedule applies to .html (an animated run) and .json (waypoints with wait_for) outputs; a .{ext} file has no time to show it in"
        );
        return 2;
    }
    let picture = match ext {
        "svg" => render::svg(mission, &drawing),
        "html" | "htm" => match &schedule {
            None => render::html(mission, &drawing),
            // One simulated asynchronous run: a configuration per event.
            Some((e, s)) => render::html(mission, &simulated_drawing(mission, &drawing, e, s)),
        },
        "json" | "csv" => render::waypoints::routes(mission, &drawing).map(|routes| {
            if ext == "json" {
                let mut doc = WaypointsDocument::new(&drawing, &routes);
                doc.set_classes(mission);
                if let Some((e, s)) = &schedule {
                    doc.add_schedule(e, s);
                }
                doc.to_json_pretty()
            } else {
                render::waypoints::to_csv(&drawing, &routes)
            }
        }),
        _ => Err(format!("cannot write '.{ext}' files; name an .svg, .html, .json (waypoints) or .csv (waypoints) file")),
    };
    drop(bar);
    match picture {
        Ok(s) => match std::fs::write(&args.output, s) {
            Ok(()) => {
                let what = match ext {
                    "svg" => "a picture of the plan",
                    "html" | "htm" => "an animated page of the plan",
                    _ => "each robot's waypoints",
                };
                sayln!(
                    "wrote {}: {what} ({} robots)",
                    args.output.display(),
                    mission.robots.len()
                );
                0
            }
            Err(e) => {
                eprintln!("error: cannot write {}: {e}", args.output.display());
                2
            }
        },
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}
