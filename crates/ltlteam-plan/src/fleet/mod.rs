//! Large teams routed through space and time: the reservations of paths
//! ([`reservations`]), PIBT inside LaCAM ([`pibt`]), the
//! large-neighbourhood search ([`lns`]), robots pushed through a crowd
//! ([`push`]), the router that parks robots on
//! the task's demands ([`router`]), the shuttles between two demands
//! ([`shuttle`]), robots that stepped aside staying aside ([`stay`]), the
//! walks of the automaton's lassos ([`guided`]) and a shorter way into a
//! plan's cycle ([`shortcut`]).

pub(crate) mod guided;
pub(crate) mod lns;
pub(crate) mod pibt;
pub(crate) mod push;
pub(crate) mod reservations;
pub(crate) mod router;
pub(crate) mod shortcut;
pub(crate) mod shuttle;
pub(crate) mod stay;
