//! Executing plans without lockstep.
//!
//! A plan lists configurations that the team takes in synchronous steps.
//! Real robots move one at a time, at their own pace. This crate models
//! such executions ([`model`]): each robot follows its own region sequence,
//! an event is one robot's move (or several moves joined into one), and a
//! [`schedule::Schedule`] says which moves must precede which and which
//! are joined. [`check::check`] decides exactly whether every execution
//! that respects a schedule is free of collisions and exchanges and
//! satisfies the task (given as the Büchi automaton of its negation);
//! [`minimal::minimal`] weakens the lockstep schedule as far as the check
//! allows. No I/O happens here.
//!
//! See docs/execution.md for the model.

pub mod check;
pub mod minimal;
pub mod model;
pub mod schedule;
pub mod simulate;

pub use check::{check, Verdict, Violation, ViolationKind};
pub use minimal::{minimal, Minimal};
pub use model::Execution;
pub use schedule::{Before, Move, Schedule, ScheduleError};
pub use simulate::{simulate, Run};
