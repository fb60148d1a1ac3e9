//! Reading a mission file: the top level and the robots (`mission`), the
//! classes, the environment with one module per kind (`grid`, `geojson`,
//! `free_space`, `graph`; `environment` picks the kind and reads groups),
//! and the field readers they share (`fields`). Every problem is a
//! [`MissionError`] at its node.
//!
//! [`MissionError`]: crate::MissionError

mod classes;
mod environment;
mod fields;
mod free_space;
mod geojson;
mod graph;
mod grid;
mod mission;

pub use mission::{parse_mission, parse_mission_with};
