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
    /// Stop when the run's memory passes this many bytes: the process's
    /// resident memory above [`Limits::base_rss`] where the system tells
    /// it, else the search's own estimate.
    pub memory_bytes: Option<u64>,
    /// The process's resident memory when the run began (see
    /// [`resident_bytes`]); the memory limit counts what the run adds.
    pub base_rss: u64,
    /// Where `memory_bytes` came from when it was not asked for: the words
    /// a reason gives after its figure. Set from the machine's memory
    /// ([`Limits::with_machine_memory`]), so that a run stops with status
    /// `limit` before the system would end it, or the exact search's share
    /// for a large team ([`Limits::with_share`]). `None`: asked for
    /// (`--memory-limit`), or no memory limit.
    pub memory_implicit: Option<&'static str>,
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

/// The process's resident memory in bytes, where the system says it
/// (Linux: `/proc/self/statm`, pages of 4 KiB); `None` elsewhere.
pub fn resident_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = text.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}

/// The machine's memory in bytes (Linux: `MemTotal` of `/proc/meminfo`).
pub fn machine_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

impl Limits {
    /// Without a memory limit: nine tenths of the machine's memory, so that
    /// a run that would exhaust it stops with status `limit` instead of
    /// being ended by the system. Unchanged where the machine does not say.
    pub fn with_machine_memory(self) -> Limits {
        if self.memory_bytes.is_some() {
            return self;
        }
        match machine_bytes() {
            Some(total) => {
                let mut l = self.with_memory(total / 10 * 9);
                l.memory_implicit = Some("nine tenths of the machine's memory");
                l
            }
            None => self,
        }
    }

    /// Whether the memory limit was asked for (`--memory-limit`).
    pub fn memory_asked(&self) -> bool {
        self.memory_bytes.is_some() && self.memory_implicit.is_none()
    }

    /// A memory share that was not asked for, `why` in a reason's words
    /// after its figure: `bytes` where no memory limit was asked for and
    /// none smaller holds, counted from the same resident memory as the
    /// limit it replaces (from now where there was none).
    pub fn with_share(mut self, bytes: u64, why: &'static str) -> Limits {
        if self.memory_asked() || self.memory_bytes.is_some_and(|m| m <= bytes) {
            return self;
        }
        if self.memory_bytes.is_none() {
            self.base_rss = resident_bytes().unwrap_or(0);
        }
        self.memory_bytes = Some(bytes);
        self.memory_implicit = Some(why);
        self
    }

    /// `memory_bytes`, counted from the process's resident memory now.
    pub fn with_memory(mut self, bytes: u64) -> Limits {
        self.memory_bytes = Some(bytes);
        self.base_rss = resident_bytes().unwrap_or(0);
        self
    }

    /// The reason to stop by the clock or an interruption, if any: the
    /// cheap part of [`Limits::reached`], for loops whose steps are slow
    /// (a large team's heuristic) to check between its full checks.
    pub fn due(&self) -> Option<String> {
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            return Some("the time limit was reached (--time-limit)".into());
        }
        if self
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
        {
            return Some("the run was interrupted".into());
        }
        None
    }

    /// The reason to stop, if any.
    pub fn reached(&self, states: usize, bytes: u64) -> Option<String> {
        if let Some(m) = self.max_states {
            if states > m {
                return Some(format!("the product grew past {m} states (--max-states)"));
            }
        }
        if let Some(m) = self.memory_bytes {
            // The process's own memory where the system says it (the
            // search's estimate runs ahead of it: capacity not yet
            // touched, freed states), else the estimate.
            let grown = resident_bytes().map(|r| r.saturating_sub(self.base_rss));
            let used = grown.unwrap_or(bytes);
            if used > m {
                // A limit's figure rounded down, a measure's up: the
                // measure that passed it reads larger.
                let mib = |b: u64, up: bool| {
                    if b >= 1 << 20 {
                        format!("{} MiB", (b + if up { (1 << 20) - 1 } else { 0 }) >> 20)
                    } else {
                        format!("{b} bytes")
                    }
                };
                // Which measure passed it: the process's memory, or the
                // search's estimate of what its states take (which may
                // run ahead of the memory the system has given it yet).
                let measure = match grown {
                    Some(g) => format!("the run's resident memory ({})", mib(g, true)),
                    None => format!(
                        "the search's estimate of its states' memory ({})",
                        mib(bytes, true)
                    ),
                };
                let size = mib(m, false);
                if let Some(why) = self.memory_implicit {
                    return Some(format!(
                        "{measure} passed {size}, {why} (--memory-limit sets another limit)"
                    ));
                }
                return Some(format!("{measure} passed {size} (--memory-limit)"));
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_a_memory_limit_the_machine_gives_one() {
        let l = Limits::default().with_machine_memory();
        if let Some(total) = machine_bytes() {
            assert_eq!(l.memory_bytes, Some(total / 10 * 9));
            assert!(l.memory_implicit.is_some());
            assert!(resident_bytes().is_some());
            assert_eq!(l.reached(0, 0), None);
            // Where the process's memory is known, a search's estimate past
            // the limit does not stop the run (it runs ahead of the
            // memory used); the memory itself does, saying whose limit
            // it is.
            assert_eq!(l.reached(0, total), None);
            let tiny = Limits {
                memory_bytes: Some(1),
                base_rss: 0,
                ..l.clone()
            };
            let reason = tiny.reached(0, 0).unwrap();
            assert!(reason.contains("machine's memory"), "{reason}");
            assert!(reason.contains("resident memory"), "{reason}");
        }
        // A limit asked for stays as asked.
        let asked = Limits::default().with_memory(1 << 30).with_machine_memory();
        assert_eq!(asked.memory_bytes, Some(1 << 30));
        assert!(asked.memory_asked());
    }

    #[test]
    fn a_share_replaces_only_a_larger_limit_that_was_not_asked_for() {
        let why = "the share";
        // None asked: the share, counted from now.
        let none = Limits::default().with_share(1 << 30, why);
        assert_eq!(none.memory_bytes, Some(1 << 30));
        assert_eq!(none.memory_implicit, Some(why));
        assert!(!none.memory_asked());
        // The machine's larger limit gives way; its base stays.
        let machine = Limits {
            memory_bytes: Some(8 << 30),
            base_rss: 12345,
            memory_implicit: Some("nine tenths of the machine's memory"),
            ..Limits::default()
        };
        let shared = machine.clone().with_share(1 << 30, why);
        assert_eq!(
            (shared.memory_bytes, shared.base_rss),
            (Some(1 << 30), 12345)
        );
        let reason = Limits {
            memory_bytes: Some(1),
            base_rss: 0,
            ..shared
        }
        .reached(0, 0);
        if resident_bytes().is_some() {
            let reason = reason.expect("past one byte");
            assert!(
                reason.contains(", the share (--memory-limit sets another limit)"),
                "{reason}"
            );
        }
        // A smaller limit, or one asked for, stays.
        let small = machine.with_share(16 << 30, why);
        assert_eq!(small.memory_bytes, Some(8 << 30));
        let asked = Limits::default()
            .with_memory(4 << 30)
            .with_share(1 << 30, why);
        assert_eq!(asked.memory_bytes, Some(4 << 30));
        assert!(asked.memory_asked());
    }
}
