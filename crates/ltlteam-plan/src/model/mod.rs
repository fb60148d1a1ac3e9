//! What is planned on: the task's atoms ([`atoms`], [`relabel`]) and its
//! automaton ([`task`], [`marks`], [`requirements`]), the team and its
//! quotient by robot permutations ([`team`], [`quotient`], [`moves`]),
//! and the measures on the map ([`distances`], [`assignment`]).

pub(crate) mod assignment;
pub mod atoms;
pub(crate) mod distances;
pub(crate) mod draws;
pub(crate) mod marks;
pub(crate) mod moves;
pub(crate) mod quotient;
pub(crate) mod relabel;
pub(crate) mod requirements;
pub(crate) mod task;
pub(crate) mod team;
