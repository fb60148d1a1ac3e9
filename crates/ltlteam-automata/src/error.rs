//! Why a translation fails.

use crate::cube::MAX_ATOMS;
use std::fmt;

/// The most transitions one product may have before the translation gives up.
pub const MAX_TRANSITIONS: usize = 4_096;
/// The most states the generalized automaton may have.
pub const MAX_GBA_STATES: usize = 200_000;

/// Why a formula could not be translated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TranslateError {
    /// More distinct atoms than a cube can hold.
    TooManyAtoms(usize),
    /// More `U` and `F` subformulas than acceptance sets can track.
    TooManyEventualities(usize),
    /// The construction grew past its size budget (for example a long chain
    /// of `xor` or `<->`, whose expansion is exponential).
    TooLarge,
    /// The caller's check (see [`crate::stop`]) said stop: a time limit or
    /// Ctrl-C.
    Stopped,
}

impl fmt::Display for TranslateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TranslateError::TooManyAtoms(n) => write!(
                f,
                "the formula has {n} distinct atoms; at most {MAX_ATOMS} are supported \
                 (name sets of regions with groups to use fewer)"
            ),
            TranslateError::TooLarge => write!(
                f,
                "the formula's automaton grew past {MAX_TRANSITIONS} transitions in one step or {MAX_GBA_STATES} states: \
                 conjunctions of many F, of many responses G(a -> F b) or of many fairness conditions \
                 (G F a -> G F b), and chains of xor or <->, need exponentially many states; \
                 conjunctions of G F a (surveillance) and of F G a do not"
            ),
            TranslateError::Stopped => write!(f, "the translation was stopped (a limit was reached)"),
            TranslateError::TooManyEventualities(n) => write!(
                f,
                "the formula has {n} distinct until/eventually subformulas; at most 64 are supported"
            ),
        }
    }
}

impl std::error::Error for TranslateError {}
