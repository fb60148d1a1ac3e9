//! Workspaces and missions for ltlteam.
//!
//! The pipeline's input stage: a mission file (YAML or JSON) becomes a
//! [`Mission`]: regions, adjacency with integer costs, groups, robots, the
//! task and the objective. Every problem in the file is a [`MissionError`]
//! with a line, a column and, for a near miss, a suggestion. No I/O happens
//! here: the caller reads the file.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

mod error;
pub mod grid;
mod model;
mod parse;
pub mod polygons;
pub mod runs;
pub mod yaml;

pub use error::{suggest, MissionError};
pub use model::{
    scaled_cost, Class, ClassId, Environment, Group, LassoMode, Mission, Objective, Region,
    RegionId, Robot, COST_SCALE, DEFAULT_CLASS, MAX_MOVE_COST,
};
pub use parse::{parse_mission, parse_mission_with};
pub use runs::Runs;
