//! LTL formulas for ltlteam.
//!
//! The pipeline's first stage: [`parse`] text into hash-consed formulas of a
//! [`Store`], [print](Store::print) them in Spot, Spin or Unicode syntax, put
//! them in [negation normal form](Store::nnf), [simplify](Store::simplify)
//! them, and [evaluate](Store::evaluate) them on lasso words, the oracle the
//! rest of the project is tested against. No I/O happens here.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

mod eval;
mod formula;
mod nnf;
mod parse;
mod print;
mod simplify;

pub use eval::{LassoWord, Letter, Violation};
pub use formula::{AtomId, FormulaId, Node, Store};
pub use parse::{parse, parse_declared, parse_with, Dialect, ParseError, MAX_DEPTH};
pub use print::{is_plain_atom, Syntax};
