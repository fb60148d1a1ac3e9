//! Büchi automata for ltlteam.
//!
//! The pipeline's second stage: [`Translator`] turns an LTL formula into a
//! state-based [`Buchi`] automaton with cube labels; [`reduce`] shrinks
//! automata; [`Buchi::is_empty`], [`Buchi::accepts_lasso`] and
//! [`intersection_is_empty`] answer language questions; [`hoa`], [`spin`]
//! and [`dot`] read and write automata as text. No I/O happens here: readers
//! take strings and writers return them.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

mod buchi;
mod containment;
mod cube;
pub mod dot;
mod error;
mod fairness;
pub mod hoa;
mod initial_loop;
mod mark_subsets;
mod negation;
pub mod reduce;
pub mod scc;
pub mod spin;
pub mod stop;
mod tgba;
mod translate;
mod wdba;

pub use buchi::{intersection_is_empty, intersection_witness, Buchi, Edge, State, StateId};
pub use cube::{covered, Cube, MAX_ATOMS};
pub use error::TranslateError;
pub use tgba::{Tgba, TgbaEdge};
pub use translate::{translate, Translator};
