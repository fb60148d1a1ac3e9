//! The check of a revision's plans: the plan of the team without its lost
//! robots, widened back to the whole team, replayed after the history and
//! under the changes made by then ([`crate::check::verify::RevisionToCheck`]).

use crate::check::verify::{self, ChangeToCheck, RevisionToCheck};
use crate::outcome::Plan;
use ltlteam_env::{Mission, RegionId};

/// How a revision's plans are checked: the plan of the team without its
/// lost robots, widened back to the whole team, after the history.
pub(crate) struct Check {
    pub(crate) mission: Mission,
    /// For every robot of the mission, its region if it is lost.
    pub(crate) lost_at: Vec<Option<RegionId>>,
    pub(crate) history: ltlteam_env::Runs<Vec<String>>,
    pub(crate) changes: Vec<ChangeToCheck>,
}

impl Check {
    /// The plan of the remaining robots as one of the whole team.
    pub(crate) fn widen(&self, plan: &Plan) -> Plan {
        let widen = |cs: &[Vec<RegionId>]| -> Vec<Vec<RegionId>> {
            cs.iter()
                .map(|c| {
                    let mut rest = c.iter();
                    self.lost_at
                        .iter()
                        .map(|l| match l {
                            Some(r) => *r,
                            None => *rest.next().expect("a region for every robot left"),
                        })
                        .collect()
                })
                .collect()
        };
        Plan {
            prefix: widen(&plan.prefix),
            suffix: widen(&plan.suffix),
            ..plan.clone()
        }
    }

    pub(crate) fn verify(
        &self,
        plan: &Plan,
        claimed: bool,
    ) -> Result<verify::Verified, verify::VerifyError> {
        let mut check = crate::check::to_check(&self.mission, &self.widen(plan));
        if !claimed {
            check.claimed = None;
        }
        check.revision = Some(RevisionToCheck {
            history: self.history.clone(),
            changes: self.changes.clone(),
        });
        verify::verify(&self.mission, &check)
    }
}
