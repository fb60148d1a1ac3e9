//! Planning for ltlteam.
//!
//! The folders are the layers, each importing only from those below it
//! (ARCHITECTURE.md states the order; `tests/layers.rs` holds it):
//!
//! - [`outcome`] and [`limits`]: what a run gives and what may stop it;
//! - [`check`]: the verifier, which shares no code with the searches, and
//!   the check of a revision's history;
//! - [`model`]: the task's atoms and automaton, the team and its quotient
//!   by robot permutations, moves, distances, assignments;
//! - [`bounds`]: lower bounds on the objective;
//! - [`exact`]: the exact searches (A*, the explicit search, the team-run
//!   search) and the lifting of their lassos to the robots;
//! - [`fleet`]: space-time routing of large teams (reservations, PIBT,
//!   the large-neighbourhood search, the router and its shuttles);
//! - [`visits`]: tasks read off their conjunction (visits, meetings,
//!   sequences), planned as tours and rounds;
//! - [`strategy`]: the facts of a run, computed once, and the route they
//!   choose;
//! - [`anytime`], [`pipeline`]: the route carried out;
//! - [`revise`]: plans revised while the team runs.
//!
//! Every plan [`plan`] returns has passed the verifier.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

pub mod limits;
mod outcome;

pub mod check;
pub mod model;

pub mod bounds;
pub(crate) mod exact;
pub(crate) mod fleet;
pub mod visits;

pub mod strategy;

mod anytime;
mod pipeline;

pub mod revise;

#[cfg(test)]
mod testing;

pub use check::{to_check, verify};
pub use model::atoms;
pub use model::task::{negated_task_model, task_model, TaskModel};
pub use outcome::{
    Engine, Improvement, Options, Outcome, Plan, PlanError, Planner, Stats, MAX_TEAM,
};
pub use pipeline::{
    forbidden_regions, guided_plans, plan, plan_with_progress, satisfying_starts, start_lower_bound,
};
