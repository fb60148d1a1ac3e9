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

use crate::check::{check, check_within, Verdict, MAX_STATES};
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
    minimal_within(e, negated, letter, WORK)
}

/// The states of graphs of executions that [`minimal`] explores over all
/// its checks, at most.
pub const WORK: usize = 2_000_000;

/// [`minimal`] within `work` states explored over all its checks: once they
/// are spent, every remaining weakening counts as failed, so the schedule
/// found so far (correct: each step passed the check) is the answer,
/// possibly with more orderings than a minimal one. Deterministic: it
/// counts states, not time.
pub fn minimal_within(
    e: &Execution,
    negated: &Buchi,
    letter: &dyn Fn(&[u32]) -> u64,
    work: usize,
) -> Minimal {
    let mut checks = 0;
    let mut left = work;
    let mut correct = |s: &Schedule| {
        if left == 0 {
            return false;
        }
        checks += 1;
        let mut explored = 0;
        let v = check_within(e, s, negated, letter, left.min(MAX_STATES), &mut explored);
        left = left.saturating_sub(explored.max(1));
        matches!(v, Verdict::Correct { .. })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{check, Verdict};
    use ltlteam_automata::Translator;
    use ltlteam_ltl::{parse, Store};

    fn negated(task: &str) -> Buchi {
        let mut store = Store::new();
        let f = parse(&mut store, &format!("!({task})")).unwrap();
        Translator::new().translate(&store, f).unwrap()
    }

    /// The letter of a configuration: atom `qK` holds when some robot is in
    /// region K.
    fn letter(ba: &Buchi, c: &[u32]) -> u64 {
        ba.atoms
            .iter()
            .enumerate()
            .filter(|(_, a)| c.contains(&a[1..].parse::<u32>().unwrap()))
            .fold(0u64, |l, (i, _)| l | 1 << i)
    }

    #[test]
    fn independent_robots_get_an_empty_schedule() {
        // Two robots on a line 0-1-2-3, each patrolling its own end.
        let e = Execution::new(&[], &[vec![1, 2], vec![0, 3]]).unwrap();
        let ba = negated("G F q0 & G F q3");
        let letter = |c: &[u32]| letter(&ba, c);
        let Minimal::Found { schedule, checks } = minimal(&e, &ba, &letter) else {
            panic!("the lockstep schedule is correct");
        };
        assert!(
            schedule.before.is_empty() && schedule.together.is_empty(),
            "{schedule:?}"
        );
        assert!(checks >= 1);
        assert!(matches!(
            check(&e, &schedule, &ba, &letter),
            Verdict::Correct { .. }
        ));
    }

    #[test]
    fn a_meeting_keeps_what_it_needs_and_is_minimal() {
        let e = Execution::new(&[], &[vec![1, 2], vec![0, 3]]).unwrap();
        let ba = negated("G F (q0 & q3)");
        let letter = |c: &[u32]| letter(&ba, c);
        let Minimal::Found { schedule, .. } = minimal(&e, &ba, &letter) else {
            panic!("the lockstep schedule is correct");
        };
        assert!(matches!(
            check(&e, &schedule, &ba, &letter),
            Verdict::Correct { .. }
        ));
        assert!(!schedule.before.is_empty() || !schedule.together.is_empty());
        // Dropping any one ordering breaks it.
        for i in 0..schedule.before.len() {
            let mut weaker = schedule.clone();
            weaker.before.remove(i);
            assert!(
                !matches!(check(&e, &weaker, &ba, &letter), Verdict::Correct { .. }),
                "ordering {i} of {schedule:?} is not needed"
            );
        }
        // The same input, the same schedule.
        let Minimal::Found {
            schedule: again, ..
        } = minimal(&e, &ba, &letter)
        else {
            unreachable!()
        };
        assert_eq!(format!("{schedule:?}"), format!("{again:?}"));
    }
}
