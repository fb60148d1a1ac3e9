//! ltlteam plans the motion of a robot team from a task in Linear Temporal
//! Logic. This crate is the facade over the pipeline's crates and holds the
//! `ltlteam` command-line tool.
//!
//! - [`ltl`]: formulas (parse, print, simplify, evaluate on lasso words);
//! - [`automata`]: Büchi automata (the translator, HOA, never claims, DOT);
//! - [`env`]: workspaces and mission files;
//! - [`plan`]: the team model, the product search, lifting and verification.

pub use ltlteam_automata as automata;
pub use ltlteam_env as env;
pub use ltlteam_ltl as ltl;
pub use ltlteam_plan as plan;
