//! The checks a plan passes before it leaves the planner: the verifier
//! ([`verify`], sharing no code with the searches) and, for a revision,
//! the check of the plan after the history ([`history`]).

pub(crate) mod history;
pub mod verify;

use crate::outcome::Plan;
use ltlteam_env::{Mission, RegionId};

/// Verifies a plan for `mission` (with its claimed costs when `claimed`):
/// against the mission, or for a revision with the history and changes
/// before it.
pub(crate) fn verify_plan(
    mission: &Mission,
    history: Option<&history::Check>,
    plan: &Plan,
    claimed: bool,
) -> Result<verify::Verified, verify::VerifyError> {
    match history {
        Some(check) => check.verify(plan, claimed),
        None => {
            let mut check = to_check(mission, plan);
            if !claimed {
                check.claimed = None;
            }
            verify::verify(mission, &check)
        }
    }
}

/// The plan in the verifier's terms (names, claimed costs).
pub fn to_check(mission: &Mission, plan: &Plan) -> verify::PlanToCheck {
    let env = &mission.environment;
    let names = |cs: &[Vec<RegionId>]| -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|r| env.regions[r.index()].name.clone())
                    .collect()
            })
            .collect()
    };
    verify::PlanToCheck {
        robots: mission.robots.iter().map(|r| r.name.clone()).collect(),
        prefix: names(&plan.prefix),
        suffix: names(&plan.suffix),
        suffix_cycles: plan.suffix_cycles as u64,
        claimed: Some((plan.prefix_cost, plan.suffix_cost, plan.objective)),
        revision: None,
    }
}
