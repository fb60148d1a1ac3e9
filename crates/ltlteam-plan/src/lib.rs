//! Planning for ltlteam.
//!
//! The pipeline's engine: the team model quotiented by robot permutations
//! ([`team`]), the product with the task's Büchi automaton built on the fly
//! and searched for a lasso of minimum cost ([`search`]), the lifting of the
//! quotient run to one run per robot ([`lift`]), and a verifier that shares
//! no code with the search ([`verify`]). Every plan [`plan`] returns has
//! passed the verifier.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

pub mod all_starts;
mod anytime;
mod assignment;
pub mod astar;
pub mod atoms;
pub mod distances;
pub mod heuristic;
pub mod hold_bound;
mod infeasible;
pub mod lift;
pub mod limits;
mod lns;
pub mod marks;
mod meetings;
pub mod moves;
mod pibt;
pub mod quotient;
mod relabel;
mod repair;
pub mod requirements;
pub mod revise;
pub mod routing;
pub mod search;
pub mod team;
pub mod teamrun;
#[cfg(test)]
mod testing;
pub mod verify;
pub mod visit_bound;

mod engines;
mod outcome;
mod pipeline;
mod task;
mod timed_walks;
pub mod tours;

pub use engines::to_check;
pub use outcome::{Engine, Improvement, Options, Outcome, Plan, PlanError, Stats, MAX_TEAM};
pub use pipeline::{plan, plan_with_progress, satisfying_starts, start_lower_bound};
pub use task::{negated_task_model, task_model, TaskModel};
