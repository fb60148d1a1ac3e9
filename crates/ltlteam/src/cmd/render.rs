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
    let drawing = match doc.to_drawing() {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {}: {e}", args.plan.display());
            return 2;
        }
    };
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("");
    let picture = match ext {
        "svg" => render::svg(mission, &drawing),
        "html" | "htm" => render::html(mission, &drawing),
        "json" | "csv" => render::waypoints::routes(mission, &drawing).map(|routes| {
            if ext == "json" {
                WaypointsDocument::new(&drawing, &routes).to_json_pretty()
            } else {
                render::waypoints::to_csv(&drawing, &routes)
            }
        }),
        _ => Err(format!("cannot write '.{ext}' files; name an .svg, .html, .json (waypoints) or .csv (waypoints) file")),
    };
    match picture {
        Ok(s) => match std::fs::write(&args.output, s) {
            Ok(()) => 0,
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
