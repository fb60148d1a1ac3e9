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

#[cfg(test)]
mod tests {
    use super::*;

    /// R0 goes 0 → 1 → 2 in the prefix; R1 waits in 3, then both cycle.
    fn execution() -> Execution {
        Execution::new(&[vec![0, 3], vec![1, 3]], &[vec![2, 3], vec![2, 4]]).unwrap()
    }

    fn mv(robot: u32, step: u32) -> Move {
        Move { robot, step }
    }

    #[test]
    fn lockstep_joins_each_step_and_orders_the_steps() {
        let e = execution();
        let s = Schedule::lockstep(&e);
        assert!(s.validate(&e).is_ok());
        // Moves: R0 at 0 and 1; R1 at 3 (4 → 3 back across the cycle's end).
        assert_eq!(e.prefix_moves, vec![vec![0, 1], vec![]]);
        assert_eq!(e.cycle_moves, vec![vec![], vec![2, 3]]);
        // One move a step: nothing to join; each step's move before the
        // next one's, and the last before the first of the next lap.
        assert!(s.together.is_empty());
        let chain: Vec<(Move, Move, u32)> =
            s.before.iter().map(|b| (b.first, b.then, b.lag)).collect();
        assert_eq!(
            chain,
            vec![
                (mv(0, 0), mv(0, 1), 0),
                (mv(0, 1), mv(1, 2), 0),
                (mv(1, 2), mv(1, 3), 0),
                (mv(1, 3), mv(1, 2), 1),
            ]
        );
        // Two moves at one step are joined.
        let e = Execution::new(&[vec![0, 2]], &[vec![1, 3]]).unwrap();
        let s = Schedule::lockstep(&e);
        assert!(s.together.contains(&vec![mv(0, 0), mv(1, 0)]), "{s:?}");
    }

    #[test]
    fn validation_names_what_is_wrong() {
        let e = execution();
        let bad = Schedule {
            before: vec![Before {
                first: mv(0, 0),
                then: mv(1, 0),
                lag: 0,
            }],
            together: vec![],
        };
        assert_eq!(
            bad.validate(&e).unwrap_err().0,
            "before[0].then: robot 1 does not move at step 0 (or there is no such step)"
        );
        let twice = Schedule {
            before: vec![],
            together: vec![vec![mv(0, 0), mv(0, 1)]],
        };
        assert_eq!(
            twice.validate(&e).unwrap_err().0,
            "together[0] joins two moves of robot 0"
        );
        let shared = Schedule {
            before: vec![],
            together: vec![vec![mv(0, 0)], vec![mv(0, 0), mv(1, 2)]],
        };
        let named = shared.validate_named(&e, &|r| ["R1", "R2"][r as usize].to_string());
        assert_eq!(
            named.unwrap_err().0,
            "together[1]: the move of R1 at step 0 is in two sets"
        );
    }
}
