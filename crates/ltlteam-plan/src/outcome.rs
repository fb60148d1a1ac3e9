//! What a planning run gives: the outcome (a plan, infeasible, or a limit
//! with the best plan so far), its figures, the errors, and the options it
//! takes.

use crate::limits;
use ltlteam_automata::{Buchi, TranslateError};
use ltlteam_env::{RegionId, COST_SCALE};
use ltlteam_ltl::ParseError;
use std::fmt;

/// The most robots a configuration holds (16 bits each in a `u128`).
pub const MAX_TEAM: usize = 8;

/// The most product states (configurations times automaton states)
/// counted for the satisfying starts.
pub const MAX_COUNTED: u128 = 4_000_000;

/// Figures of one planning run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// States of the ordered team, N!/(N-n)!.
    pub team_states: u128,
    /// States of the quotient: the configurations up to permutations of
    /// interchangeable robots (C(N, n) when all are).
    pub quotient_states: u128,
    /// The sets of interchangeable robots (indices into the mission's
    /// robots), in the order of their first robot.
    pub interchangeable: Vec<Vec<usize>>,
    /// States of the task automaton.
    pub automaton_states: usize,
    /// Product states stored.
    pub product_states: usize,
    /// Product states expanded (for the explicit search, all of them).
    pub expanded: usize,
    /// Partial nodes stored by the A* search (steps in the making, one
    /// robot moved at a time).
    pub partial_nodes: usize,
    /// Bytes of the search's state at the end (estimated).
    pub bytes: u64,
    /// Bytes one stored product state takes: it grows with the team (the
    /// A* search packs a state into 2 to 64 words).
    pub bytes_per_state: u64,
    /// Which search found the result.
    pub engine: Engine,
    /// When the A* search handed over to the explicit one: the states it
    /// had stored by then.
    pub handed_over_at: Option<usize>,
    /// The proven lower bound on the optimal objective (millionths) when
    /// a plan was found.
    pub lower_bound: Option<u128>,
    /// Each better verified plan as it was found, with the bound then (an
    /// anytime run: a time limit, or a team too large for the exact
    /// search).
    pub improvements: Vec<Improvement>,
    /// Wall time in milliseconds.
    pub time_ms: f64,
    /// Anytime candidates (weighted runs) dropped because they failed
    /// verification; each would be a bug, so this is 0 in every test.
    pub dropped_candidates: usize,
}

/// A better plan found during a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Improvement {
    /// When, in milliseconds from the start of the run.
    pub time_ms: f64,
    /// Its objective, millionths.
    pub objective: u128,
    /// The proven lower bound on the optimum then, millionths.
    pub lower_bound: u128,
    /// The planner that found it.
    pub by: Planner,
}

/// The planners whose plans a run reports (docs/plan-format.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Planner {
    /// Robots routed to rest on the task's demands ([`crate::fleet::router`]).
    Routed,
    /// Robots shuttling between two demands ([`crate::fleet::shuttle`]).
    Shuttled,
    /// Tours or rounds through the task's visits ([`crate::visits`]).
    Toured,
    /// The walks of the automaton's lassos ([`crate::fleet::guided`]).
    Guided,
    /// A bounded-suboptimal search (`--suboptimal`, or those of a time
    /// limit).
    Weighted,
    /// The exact search.
    #[default]
    Exact,
}

impl Planner {
    /// Its name in documents: `routed`, `shuttled`, `toured`, `guided`,
    /// `weighted`, `exact`.
    pub fn name(self) -> &'static str {
        match self {
            Planner::Routed => "routed",
            Planner::Shuttled => "shuttled",
            Planner::Toured => "toured",
            Planner::Guided => "guided",
            Planner::Weighted => "weighted",
            Planner::Exact => "exact",
        }
    }
}

/// The search that finds the lasso.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Engine {
    /// A* over the product built on the fly, guided by lower bounds
    /// ([`astar`]).
    #[default]
    AStar,
    /// The whole reachable product, then Dijkstra ([`search`]): the
    /// reference the A* search is checked against.
    Dijkstra,
}

impl Engine {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Engine::AStar => "astar",
            Engine::Dijkstra => "dijkstra",
        }
    }
}

/// A verified plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Configurations before the cycle, regions in robot order; the first
    /// is the start (unless the prefix is empty).
    pub prefix: Vec<Vec<RegionId>>,
    /// The cycle, repeated forever.
    pub suffix: Vec<Vec<RegionId>>,
    /// How many traversals of the cycle of occupied sets the suffix holds.
    pub suffix_cycles: usize,
    /// Prefix cost in thousandths.
    pub prefix_cost: u64,
    /// Suffix cost per traversal, in thousandths.
    pub suffix_cost: u64,
    /// prefix + alpha × suffix, in millionths.
    pub objective: u128,
}

impl Plan {
    /// The objective (millionths) of a prefix and a suffix cost
    /// (thousandths) under the suffix weight `alpha` (thousandths): the one
    /// place the planner computes it (the verifier has its own).
    pub fn objective_of(prefix_cost: u64, suffix_cost: u64, alpha: u64) -> u128 {
        prefix_cost as u128 * COST_SCALE as u128 + alpha as u128 * suffix_cost as u128
    }
}

/// A lasso of the team as the first planners give it (routing, shuttles,
/// tours, rounds): configurations in robot order, regions by index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Walk {
    /// From the start to the cycle's first configuration, inclusive.
    pub configs: Vec<Vec<u16>>,
    /// The cycle, from that configuration, once round.
    pub cycle: Vec<Vec<u16>>,
    /// The cost of the moves to the cycle, thousandths.
    pub prefix_cost: u64,
    /// The cost of one round of the cycle, thousandths.
    pub cycle_cost: u64,
    /// When it was found.
    pub at: std::time::Instant,
}

impl Walk {
    /// The plan of the walk under the suffix weight `alpha` (thousandths),
    /// its costs as the planner states them (the verifier has the last
    /// word).
    pub fn plan(&self, alpha: u64) -> Plan {
        let ids = |cs: &[Vec<u16>]| -> Vec<Vec<RegionId>> {
            cs.iter()
                .map(|c| c.iter().map(|&x| RegionId(x as u32)).collect())
                .collect()
        };
        let last = self.configs.len() - 1;
        Plan {
            prefix: ids(&self.configs[..last]),
            suffix: ids(&self.cycle),
            suffix_cycles: 1,
            prefix_cost: self.prefix_cost,
            suffix_cost: self.cycle_cost,
            objective: Plan::objective_of(self.prefix_cost, self.cycle_cost, alpha),
        }
    }
}

/// A verified plan found on the way to the answer, with the lower bound
/// (millionths) proven when it was found.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Candidate {
    /// The plan.
    pub plan: Plan,
    /// The proven lower bound on the optimum.
    pub bound: u128,
    /// The planner that found it.
    pub by: Planner,
}

/// What planning found.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A verified optimal plan.
    Found(Plan),
    /// No plan exists; the reason is a sentence.
    Infeasible(String),
    /// A limit stopped the search.
    Limit {
        /// Which limit.
        reason: String,
        /// The best verified plan found so far, if any.
        plan: Option<Plan>,
        /// A proven lower bound on the optimal objective (millionths), once
        /// the cycle search had started.
        lower_bound: Option<u128>,
    },
}

/// Why planning could not start.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// The task does not parse.
    Task(ParseError),
    /// An atom of the task (at this byte offset of the task text) means
    /// nothing in the mission: an unknown region, group, robot or class,
    /// or a count of 0.
    UnknownAtom {
        /// The atom.
        name: String,
        /// What is wrong with it.
        message: String,
        /// Byte offset in the task text, if known.
        offset: Option<usize>,
        /// A near miss, if any.
        suggestion: Option<String>,
    },
    /// The translator refused the task.
    Translate(TranslateError),
    /// The plan failed verification: a bug, reported rather than printed.
    Unverified(String),
    /// The automaton given for the task (`--automaton`) accepts a word that
    /// the task rejects: plans made with it could break the task.
    AutomatonMismatch {
        /// The word, as a lasso of letters `{a, b}`: prefix, then cycle.
        word: String,
    },
    /// Counting satisfying starts would build a product this large.
    TooManyStarts {
        /// Configurations times automaton states.
        product: u128,
    },
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::Task(e) => write!(f, "the task does not parse: {e}"),
            PlanError::UnknownAtom {
                message, suggestion, ..
            } => {
                write!(f, "{message}")?;
                if let Some(s) = suggestion {
                    write!(f, "; {s}")?;
                }
                Ok(())
            }
            PlanError::Translate(e) => write!(f, "{e}"),
            PlanError::Unverified(e) => {
                write!(f, "internal error: the plan found failed verification: {e}")
            }
            PlanError::AutomatonMismatch { word } => write!(
                f,
                "the automaton given does not match the task: it accepts {word}, which the task rejects"
            ),
            PlanError::TooManyStarts { product } => write!(
                f,
                "counting satisfying starts would build a product of {product} states, more than the {} it handles",
                MAX_COUNTED
            ),
        }
    }
}

impl std::error::Error for PlanError {}

/// Options of a planning run.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Plan with this automaton instead of translating the task.
    pub automaton: Option<Buchi>,
    /// What may stop the run early with [`Outcome::Limit`].
    pub limits: limits::Limits,
    /// The search.
    pub engine: Engine,
    /// Accept a plan proven within this factor of the optimum, in
    /// thousandths (for example 1500); `None` or 1000 for an exact plan.
    /// Only the A* search uses it.
    pub suboptimal: Option<u64>,
}
