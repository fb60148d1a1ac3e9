//! Tasks read off their conjunction instead of an automaton: the shape
//! recognised once ([`shape`]), visits walked as tours ([`tours`]),
//! meetings and sequences walked in rounds ([`meetings`]), both over the
//! team's space-time walks ([`timed_walks`]) and the regions and metrics
//! they share ([`space`]).

pub(crate) mod meetings;
pub mod shape;
pub mod space;
pub(crate) mod timed_walks;
pub(crate) mod tour_walks;
pub(crate) mod tours;
pub(crate) mod vrp;
