//! Stopping a translation early: the caller's limits (time, Ctrl-C) hold
//! while a task is translated.
//!
//! [`with_stop`] runs a closure with a check that the translator polls in
//! its hot loops (every [`POLL_EVERY`] calls, so the check may read the
//! clock). Once the check says stop, the translator winds down quickly and
//! returns [`crate::TranslateError::Stopped`]. The check is per thread:
//! translations on other threads are not affected.

use std::cell::{Cell, RefCell};

/// How many polls pass between two calls of the check.
pub const POLL_EVERY: u32 = 256;

thread_local! {
    static CHECK: RefCell<Option<Box<dyn Fn() -> bool>>> = const { RefCell::new(None) };
    static COUNT: Cell<u32> = const { Cell::new(0) };
    static STOPPED: Cell<bool> = const { Cell::new(false) };
}

/// Runs `f` with `check` polled by the translator: when it returns true,
/// translations under way stop with [`crate::TranslateError::Stopped`].
pub fn with_stop<T>(check: impl Fn() -> bool + 'static, f: impl FnOnce() -> T) -> T {
    let previous = CHECK.with(|c| c.replace(Some(Box::new(check))));
    let was = STOPPED.with(|s| s.replace(false));
    let out = f();
    CHECK.with(|c| *c.borrow_mut() = previous);
    STOPPED.with(|s| s.set(was));
    out
}

/// Whether the translation should stop (polls the check now and then).
pub(crate) fn poll() -> bool {
    if STOPPED.with(Cell::get) {
        return true;
    }
    let n = COUNT.with(|c| {
        let n = c.get().wrapping_add(1);
        c.set(n);
        n
    });
    if n % POLL_EVERY != 0 {
        return false;
    }
    let stop = CHECK.with(|c| c.borrow().as_ref().is_some_and(|check| check()));
    if stop {
        STOPPED.with(|s| s.set(true));
    }
    stop
}

/// Whether a stop was seen (without polling).
pub(crate) fn stopped() -> bool {
    STOPPED.with(Cell::get)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_check_that_says_stop_is_seen_within_a_poll_period() {
        let seen = with_stop(|| true, || (0..2 * POLL_EVERY).any(|_| poll()));
        assert!(seen);
        // Outside, nothing stops.
        assert!(!(0..2 * POLL_EVERY).any(|_| poll()));
        assert!(!stopped());
    }
}
