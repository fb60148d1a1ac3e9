//! Lower bounds on the objective: the A* search's relaxation
//! ([`heuristic`]), goals held together ([`hold_bound`]) and visits
//! forever ([`visit_bound`]). Each is a relaxation that every team run
//! of the task satisfies.

pub(crate) mod heuristic;
pub mod hold_bound;
pub(crate) mod visit_bound;
