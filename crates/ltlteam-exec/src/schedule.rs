//! Schedules: which moves precede which, and which are joined.

use crate::model::Execution;
use std::fmt;

/// The move of a robot at a plan step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Move {
    /// The robot, by index.
    pub robot: u32,
    /// The plan step.
    pub step: u32,
}

/// `first` happens before `then`. When both are cycle moves, the m-th
/// occurrence of `first` precedes the (m + lag)-th of `then`; otherwise
/// the constraint binds the first occurrences.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Before {
    /// The move that comes first.
    pub first: Move,
    /// The move that waits for it.
    pub then: Move,
    /// The occurrence offset, for two cycle moves.
    pub lag: u32,
}

/// A schedule: orderings and joined moves.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Schedule {
    /// The orderings.
    pub before: Vec<Before>,
    /// Sets of moves of distinct robots executed as one event.
    pub together: Vec<Vec<Move>>,
}

/// A schedule that does not fit its plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScheduleError(pub String);

impl fmt::Display for ScheduleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ScheduleError {}

impl Schedule {
    /// The lockstep schedule, correct for every plan: the moves of each
    /// step joined, and every step that has moves before the next one that
    /// has moves (across the end of the cycle with lag 1).
    pub fn lockstep(e: &Execution) -> Schedule {
        let steps = e.prefix_steps + e.cycle_steps;
        let mut events: Vec<Vec<Move>> = Vec::new();
        for t in 0..steps {
            let moves: Vec<Move> = (0..e.robots())
                .filter(|&r| e.is_move(r, t))
                .map(|r| Move {
                    robot: r as u32,
                    step: t as u32,
                })
                .collect();
            if !moves.is_empty() {
                events.push(moves);
            }
        }
        let mut before = Vec::new();
        for w in events.windows(2) {
            before.push(Before {
                first: w[0][0],
                then: w[1][0],
                lag: 0,
            });
        }
        let cycle: Vec<&Vec<Move>> = events
            .iter()
            .filter(|ev| e.is_cycle_step(ev[0].step as usize))
            .collect();
        if let (Some(last), Some(first)) = (cycle.last(), cycle.first()) {
            before.push(Before {
                first: last[0],
                then: first[0],
                lag: 1,
            });
        }
        let together = events.into_iter().filter(|ev| ev.len() > 1).collect();
        Schedule { before, together }
    }

    /// Checks that every named move is a move of its robot, that sets join
    /// distinct robots, and that no move is in two sets. Robots are named
    /// by index (`robot 0`); see [`Schedule::validate_named`].
    pub fn validate(&self, e: &Execution) -> Result<(), ScheduleError> {
        self.validate_named(e, &|r| format!("robot {r}"))
    }

    /// [`Schedule::validate`], with robots named by `name` in messages.
    pub fn validate_named(
        &self,
        e: &Execution,
        name: &dyn Fn(u32) -> String,
    ) -> Result<(), ScheduleError> {
        let check = |m: &Move, what: &str| -> Result<(), ScheduleError> {
            if e.is_move(m.robot as usize, m.step as usize) {
                Ok(())
            } else {
                Err(ScheduleError(format!(
                    "{what}: {} does not move at step {} (or there is no such step)",
                    name(m.robot),
                    m.step
                )))
            }
        };
        for (i, b) in self.before.iter().enumerate() {
            check(&b.first, &format!("before[{i}].first"))?;
            check(&b.then, &format!("before[{i}].then"))?;
        }
        let mut seen = rustc_hash::FxHashSet::default();
        for (i, set) in self.together.iter().enumerate() {
            let mut robots = rustc_hash::FxHashSet::default();
            for m in set {
                check(m, &format!("together[{i}]"))?;
                if !robots.insert(m.robot) {
                    return Err(ScheduleError(format!(
                        "together[{i}] joins two moves of {}",
                        name(m.robot)
                    )));
                }
                if !seen.insert(*m) {
                    return Err(ScheduleError(format!(
                        "together[{i}]: the move of {} at step {} is in two sets",
                        name(m.robot),
                        m.step
                    )));
                }
            }
        }
        Ok(())
    }
}
