//! `ltlteam revise`.

use ltlteam::document::PlanDocument;
use ltlteam::plan::PlanError;
use ltlteam::revision::{self, Request, Spelling};
use ltlteam::session;
use ltlteam::settings::Caller;
use std::path::PathBuf;

/// Arguments of `ltlteam revise`.
#[derive(clap::Args)]
pub struct ReviseArgs {
    /// The mission file (YAML or JSON).
    mission: PathBuf,
    /// The plan the team is executing (JSON, schema ltlteam/plan/v1; a
    /// revised plan too).
    plan: PathBuf,
    /// The configuration of the plan's run the team has reached (0 is its
    /// first; the cycle repeats, so it may lie past the first lap).
    #[arg(long, value_name = "STEP")]
    at: usize,
    /// A region nobody may enter or stay in any more (repeatable).
    #[arg(long, value_name = "REGION")]
    block: Vec<String>,
    /// A passage closed both ways, as A,B (repeatable).
    #[arg(long = "block-edge", value_name = "A,B", value_parser = revision::parse_edge)]
    block_edge: Vec<(String, String)>,
    /// A robot that stops for good where it is (repeatable).
    #[arg(long, value_name = "ROBOT")]
    lose: Vec<String>,
    /// A robot that is not where the plan says, as ROBOT=REGION
    /// (repeatable).
    #[arg(long = "at-region", value_name = "ROBOT=REGION", value_parser = revision::parse_placement)]
    at_region: Vec<(String, String)>,
    /// A new task from now on (the history does not count for it).
    #[arg(long, value_name = "FORMULA")]
    task: Option<String>,
    /// Speed first: keep the old plan where it holds, or rejoin it by the
    /// cheapest detour found; the gap to the optimum is reported when
    /// known.
    #[arg(long)]
    repair: bool,
    /// Print the revised plan as JSON.
    #[arg(long)]
    json: bool,
    /// Write the revised plan (JSON) to this file.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// The planning settings (one table: `ltlteam::settings`).
    #[command(flatten)]
    settings: super::settings::RevisionSettingArgs,
}

/// Runs `ltlteam revise`: 0 found, 1 infeasible, 2 bad input, 3 limit.
pub fn run(args: ReviseArgs) -> u8 {
    let loaded = match session::load_mission(&args.mission) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let file = args.plan.display().to_string();
    let doc = match session::read_text(&args.plan).and_then(|t| {
        PlanDocument::from_json(&t)
            .map_err(|e| session::InputError::at(&file, &t, e.line, e.column, e.message, None))
    }) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let mut mission = loaded.mission.clone();
    let mut options = match args.settings.settings.apply(&mut mission, Caller::Cli) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    // The plan was made with its own suffix weight, unless one is given.
    if args.settings.settings.suffix_weight.is_none() {
        if let Some(w) = doc
            .cost
            .as_ref()
            .and_then(|c| u64::try_from(c.suffix_weight.0).ok())
            .filter(|&w| w > 0)
        {
            mission.objective.suffix_weight = w;
        }
    }
    options.limits.cancel = Some(super::plan::on_ctrl_c());
    let bar = super::plan::spinner(crate::output::quiet());
    let clock = std::time::Instant::now();
    let mut report = |p| super::plan::show_progress(&bar, clock, p);
    let req = Request {
        at: args.at,
        block: args.block,
        block_edges: args.block_edge,
        lose: args.lose,
        at_region: args.at_region,
        task: args.task,
        repair: args.repair,
        of: Some(file),
    };
    let result = revision::revise(&mission, &doc, &req, options, Spelling::Cli, &mut report);
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let revised = match result {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            let source = std::error::Error::source(&e).and_then(|s| s.downcast_ref::<PlanError>());
            return if matches!(source, Some(PlanError::Unverified(_))) {
                70
            } else {
                2
            };
        }
    };
    let out = &revised.document;
    let pretty = out.to_json_pretty();
    if let Some(path) = &args.output {
        if let Err(e) = std::fs::write(path, &pretty) {
            eprintln!("error: cannot write {}: {e}", path.display());
            return 2;
        }
    }
    if args.json {
        out!("{pretty}");
    } else if args.output.is_some() && crate::output::quiet() {
        // The file is the answer.
    } else {
        let r = out.revision.as_ref().expect("a revision");
        let history = ltlteam::document::history_runs(&r.history).map_or(0, |h| h.len());
        outln!(
            "revised at step {} ({}, {} configurations of history, {} changes), {:.3} ms",
            r.at,
            r.method,
            history,
            r.changes.len(),
            r.time_ms
        );
        super::plan::print_outcome(&mission, &revised.outcome, &revised.stats, None);
        if let (Some(lb), Some(gap)) = (out.lower_bound, out.gap) {
            if out.optimal == Some(false) {
                outln!("repair: the optimum is at least {lb}, so this plan is within {gap} of it");
            }
        }
    }
    match out.status {
        ltlteam::document::Status::Found => 0,
        ltlteam::document::Status::Infeasible => 1,
        ltlteam::document::Status::Limit => 3,
    }
}
