//! `ltlteam verify`.

use ltlteam::document::PlanDocument;
use ltlteam::message;
use ltlteam::session::{self, InputError, LoadedMission};
use std::path::{Path, PathBuf};

/// Arguments of `ltlteam verify`.
#[derive(clap::Args)]
pub struct VerifyArgs {
    /// The mission file.
    mission: PathBuf,
    /// The plan file (JSON, schema ltlteam/plan/v1).
    plan: PathBuf,
    /// Print the verdict as JSON (schema ltlteam/verification/v1)
    #[arg(long)]
    json: bool,
    /// The lasso mode the plan was made under, when not the mission's:
    /// under `accepting` the paper's cut is checked too
    #[arg(long, value_name = "MODE", value_parser = ["free", "accepting"])]
    lasso: Option<String>,
    /// Check the cut of `--lasso accepting` on this automaton (HOA), the
    /// one the plan was made with, instead of the task's translation
    #[arg(long, value_name = "FILE")]
    automaton: Option<PathBuf>,
}

/// Reads a mission and a plan file, with messages that point into them.
pub fn load_mission_and_plan(
    mission: &Path,
    plan: &Path,
) -> Result<(LoadedMission, PlanDocument), InputError> {
    let loaded = session::load_mission(mission)?;
    let text = session::read_text(plan)?;
    let doc = PlanDocument::from_json(&text).map_err(|e| {
        InputError::at(
            &plan.display().to_string(),
            &text,
            e.line,
            e.column,
            e.message,
            None,
        )
    })?;
    Ok((loaded, doc))
}

/// Runs `ltlteam verify`: 0 valid, 1 invalid, 2 bad input.
pub fn run(args: VerifyArgs) -> u8 {
    let (loaded, doc) = match load_mission_and_plan(&args.mission, &args.plan) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let mut mission = loaded.mission.clone();
    match args.lasso.as_deref() {
        Some("accepting") => mission.objective.lasso = ltlteam::env::LassoMode::Accepting,
        Some(_) => mission.objective.lasso = ltlteam::env::LassoMode::Free,
        None => {}
    }
    if args.automaton.is_some() && mission.objective.lasso != ltlteam::env::LassoMode::Accepting {
        eprintln!(
            "error: --automaton is read only to check the cut of `lasso: accepting`, and the lasso is free (the mission's, or --lasso free)\n  = help: add --lasso accepting if the plan was made under it"
        );
        return 2;
    }
    let automaton = match &args.automaton {
        Some(path) => match super::settings::read_automaton(path) {
            Ok(b) => Some(b),
            Err(e) => {
                eprintln!("{e}");
                return 2;
            }
        },
        None => None,
    };
    let verdict = session::verify_with_cut(&mission, &doc, automaton, "verify --automaton FILE");
    let (code, line, cost) = match verdict {
        Err(e) => {
            eprintln!("error: {}: {e}", args.plan.display());
            return 2;
        }
        Ok(session::Verdict::Holds(r)) => {
            let line = format!(
                "valid: prefix cost {}, suffix cost {}, objective {}",
                message::thousandths(r.prefix_cost as u128),
                message::thousandths(r.suffix_cost as u128),
                message::millionths(r.objective)
            );
            let cost = serde_json::json!({
                "prefix": ltlteam::document::Thousandths(r.prefix_cost as u128),
                "suffix": ltlteam::document::Thousandths(r.suffix_cost as u128),
                "objective": ltlteam::document::Millionths(r.objective),
            });
            (0, line, Some(cost))
        }
        Ok(session::Verdict::Fails(e)) => (1, format!("invalid: {e}"), None),
    };
    if args.json {
        let doc = serde_json::json!({
            "schema": "ltlteam/verification/v1",
            "valid": code == 0,
            "message": line,
            "cost": cost,
        });
        outln!("{doc}");
    } else {
        outln!("{line}");
    }
    code
}
