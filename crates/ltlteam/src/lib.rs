//! ltlteam plans the motion of a robot team from a task in Linear Temporal
//! Logic. This crate is the facade over the pipeline's crates, the layer
//! that the `ltlteam` command-line tool and the Python package share, and
//! the tool itself (feature `cli`, on by default).
//!
//! - [`ltl`]: formulas (parse, print, simplify, evaluate on lasso words);
//! - [`automata`]: Büchi automata (the translator, HOA, never claims, DOT);
//! - [`env`]: workspaces and mission files;
//! - [`plan`]: the team model, the product search, lifting and verification;
//! - [`render`]: pictures and waypoints;
//! - [`document`]: the plan and waypoint documents (serde types);
//! - [`session`]: missions read from files with located errors,
//!   verification of plan documents;
//! - [`settings`]: the planning settings, one table for the command line
//!   and Python;
//! - [`error`]: the facade's error type ([`Error`]: a kind, a message,
//!   a source);
//! - [`message`]: error messages with a caret, and fixed-point decimals;
//! - [`revision`]: revising a plan document while the team runs;
//! - [`schedule`]: schedules for execution without lockstep, and their
//!   exact check ([`exec`]).

pub mod document;
pub mod error;
pub mod message;
pub mod motion;
pub mod revision;
pub mod schedule;
pub mod session;
pub mod settings;

pub use error::{Error, ErrorKind};
pub use ltlteam_automata as automata;
pub use ltlteam_env as env;
pub use ltlteam_exec as exec;
pub use ltlteam_ltl as ltl;
pub use ltlteam_motion as motion_geometry;
pub use ltlteam_plan as plan;
pub use ltlteam_render as render;
