//! Workspaces and missions for ltlteam.
//!
//! The pipeline's input stage: a mission file (YAML or JSON) becomes a
//! [`Mission`]: regions, adjacency with integer costs, groups, robots, the
//! task and the objective. Every problem in the file is a [`MissionError`]
//! with a line, a column and, for a near miss, a suggestion. No I/O happens
//! here: the caller reads the file.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

pub mod grid;
mod mission;
pub mod polygons;
pub mod yaml;

pub use mission::{
    parse_mission, parse_mission_with, scaled_cost, suggest, Class, ClassId, Environment, Group,
    LassoMode, Mission, MissionError, Objective, Region, RegionId, Robot, COST_SCALE,
    DEFAULT_CLASS,
};
