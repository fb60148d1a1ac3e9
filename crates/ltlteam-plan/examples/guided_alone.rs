//! The general planner alone on a mission file, for comparing it with the
//! route the strategy takes on the same instance
//! (`scripts/shapes_vs_general.py`):
//!
//! ```text
//! cargo run --release -p ltlteam-plan --example guided_alone -- MISSION [SECONDS]
//! ```
//!
//! Prints one line of JSON: the last (cheapest) verified plan's objective,
//! the number of plans, and the wall time in seconds.

use ltlteam_env::parse_mission_with;
use ltlteam_plan::{guided_plans, Options};
use std::path::Path;
use std::time::{Duration, Instant};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: guided_alone MISSION [SECONDS]");
        std::process::exit(2);
    };
    let seconds: f64 = match args.get(1).map(|s| s.parse()) {
        None => 10.0,
        Some(Ok(s)) => s,
        Some(Err(_)) => {
            eprintln!("guided_alone: SECONDS takes a number, found '{}'", args[1]);
            std::process::exit(2);
        }
    };
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("guided_alone: cannot read '{path}': {e}");
            std::process::exit(2);
        }
    };
    let dir = Path::new(path)
        .parent()
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let load = move |name: &str| std::fs::read(dir.join(name)).map_err(|e| e.to_string());
    let mission = match parse_mission_with(&text, &load) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("guided_alone: {path}: {e}");
            std::process::exit(2);
        }
    };
    let start = Instant::now();
    let mut options = Options::default();
    options.limits.deadline = Some(start + Duration::from_secs_f64(seconds));
    match guided_plans(&mission, &options) {
        Ok(plans) => {
            let objective = plans.last().map(|p| p.objective as f64 / 1e6);
            println!(
                "{{\"objective\": {}, \"plans\": {}, \"wall\": {:.3}}}",
                objective.map_or("null".to_string(), |o| o.to_string()),
                plans.len(),
                start.elapsed().as_secs_f64()
            );
        }
        Err(e) => {
            eprintln!("guided_alone: {e}");
            std::process::exit(1);
        }
    }
}
