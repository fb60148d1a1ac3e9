//! The exact searches: A* over the product ([`astar`]), the explicit
//! product searched by Dijkstra ([`explicit`]), the team-run search
//! ([`teamrun`]), the lifting of their lassos to the robots ([`lift`]),
//! as the pipeline runs them ([`engines`]); and what the explicit product
//! tells besides: why no plan exists ([`infeasible`]), from how many
//! starts one does ([`all_starts`]).

pub(crate) mod all_starts;
pub(crate) mod astar;
pub(crate) mod engines;
pub(crate) mod explicit;
pub(crate) mod infeasible;
pub(crate) mod lift;
pub(crate) mod teamrun;
