//! Large teams routed through space and time: the reservations of paths
//! ([`reservations`]), PIBT inside LaCAM ([`pibt`]), the
//! large-neighbourhood search ([`lns`]), the router that parks robots on
//! the task's demands ([`router`]) and the shuttles between two demands
//! ([`shuttle`]).

pub(crate) mod lns;
pub(crate) mod pibt;
pub(crate) mod reservations;
pub(crate) mod router;
pub(crate) mod shuttle;
