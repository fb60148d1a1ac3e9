//! A minimal schedule: start from lockstep and weaken it, one change at a
//! time in a fixed order, while the exact check ([`crate::check`]) still
//! passes.
//!
//! First each joined set is split into single moves (each member taking
//! over its set's place in the order of steps); then each ordering is
//! dropped. Dropping orderings only adds executions, so one that could not
//! be dropped stays needed whatever is dropped after it; a last round
//! confirms that no single ordering can go and that no joined set can be
//! split, and starts over if one could.

use crate::check::{check, Verdict};
use crate::model::Execution;
use crate::schedule::{Before, Schedule};
use ltlteam_automata::Buchi;

/// The outcome of [`minimal`].
#[derive(Clone, Debug)]
pub enum Minimal {
    /// A correct schedule from which no ordering can be dropped and no
    /// joined set split; `checks` exact checks were made.
    Found {
        /// The schedule.
        schedule: Schedule,
        /// How many checks it took.
        checks: usize,
    },
    /// Even the lockstep schedule does not pass (or a check was too large):
    /// the lockstep schedule, and the verdict on it.
    Lockstep(Schedule, Verdict),
}

/// A minimal correct schedule for `e` against the task whose negation is
/// `negated` (letters of configurations by `letter`).
pub fn minimal(e: &Execution, negated: &Buchi, letter: &dyn Fn(&[u32]) -> u64) -> Minimal {
    let mut checks = 0;
    let mut correct = |s: &Schedule| {
        checks += 1;
        matches!(check(e, s, negated, letter), Verdict::Correct { .. })
    };
    let lockstep = Schedule::lockstep(e);
    if !correct(&lockstep) {
        let v = check(e, &lockstep, negated, letter);
        return Minimal::Lockstep(lockstep, v);
    }
    let mut s = lockstep;
    // Split joined sets: each member is ordered where its set was.
    let mut i = 0;
    while i < s.together.len() {
        let set = s.together[i].clone();
        let rep = set[0];
        let mut trial = s.clone();
        trial.together.remove(i);
        for b in &s.before {
            for &m in &set[1..] {
                if b.first == rep {
                    trial.before.push(Before { first: m, ..*b });
                }
                if b.then == rep {
                    trial.before.push(Before { then: m, ..*b });
                }
            }
        }
        if correct(&trial) {
            s = trial;
        } else {
            i += 1;
        }
    }
    loop {
        let mut changed = false;
        let mut i = 0;
        while i < s.before.len() {
            let mut trial = s.clone();
            trial.before.remove(i);
            if correct(&trial) {
                s = trial;
                changed = true;
            } else {
                i += 1;
            }
        }
        let mut i = 0;
        while i < s.together.len() {
            let mut trial = s.clone();
            trial.together.remove(i);
            if correct(&trial) {
                s = trial;
                changed = true;
            } else {
                i += 1;
            }
        }
        if !changed {
            return Minimal::Found {
                schedule: s,
                checks,
            };
        }
    }
}
