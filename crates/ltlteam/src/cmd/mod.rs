//! The commands of the `ltlteam` tool, one a file.

pub mod motion;
pub mod plan;
pub mod render;
pub mod revise;
pub mod schedule;
pub mod settings;
pub mod translate;
pub mod verify;
