//! Limits on a planning run: states, time, memory and cancellation. Reaching
//! one is an outcome ([`crate::Outcome::Limit`]), not an error.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// What may stop a run early.
#[derive(Clone, Debug, Default)]
pub struct Limits {
    /// Stop beyond this many product states.
    pub max_states: Option<usize>,
    /// Stop at this instant.
    pub deadline: Option<Instant>,
    /// Stop when the product's estimated memory passes this many bytes.
    pub memory_bytes: Option<u64>,
    /// Stop when this flag is set (for example by Ctrl-C).
    pub cancel: Option<Arc<AtomicBool>>,
}

/// How far a run got, for progress reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Product states stored.
    pub states: usize,
    /// Estimated bytes of the product.
    pub bytes: u64,
    /// The best objective so far (millionths), once a plan is known.
    pub best: Option<u128>,
    /// The proven lower bound on the objective (millionths), in the cycle
    /// phase.
    pub bound: Option<u128>,
}

impl Limits {
    /// The reason to stop, if any.
    pub fn reached(&self, states: usize, bytes: u64) -> Option<String> {
        if let Some(m) = self.max_states {
            if states > m {
                return Some(format!("the product grew past {m} states (--max-states)"));
            }
        }
        if let Some(m) = self.memory_bytes {
            if bytes > m {
                return Some(format!(
                    "the product's memory passed {} MiB (--memory-limit)",
                    m >> 20
                ));
            }
        }
        if let Some(d) = self.deadline {
            if Instant::now() >= d {
                return Some("the time limit was reached (--time-limit)".into());
            }
        }
        if let Some(c) = &self.cancel {
            if c.load(Ordering::Relaxed) {
                return Some("the run was interrupted".into());
            }
        }
        None
    }
}
