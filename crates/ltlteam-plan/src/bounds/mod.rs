//! Lower bounds on the objective: the A* search's relaxation
//! ([`heuristic`]), goals held together ([`hold_bound`]), visits
//! forever ([`visit_bound`]), the atoms a cycle must switch
//! ([`toggles`]), the order of a lasso's two stages ([`staged`]) and the
//! robots in a named robot's way ([`crowd`]).
//! Each is a relaxation that every team run of the task satisfies.

pub mod crowd;
pub(crate) mod heuristic;
pub mod hold_bound;
pub(crate) mod staged;
pub(crate) mod toggles;
pub(crate) mod visit_bound;
