//! Planning for ltlteam.
//!
//! The pipeline's engine: the team model quotiented by robot permutations
//! ([`team`]), the product with the task's Büchi automaton built on the fly
//! and searched for a lasso of minimum cost ([`search`]), the lifting of the
//! quotient run to one run per robot ([`lift`]), and a verifier that shares
//! no code with the search ([`verify`]). Every plan [`plan`] returns has
//! passed the verifier.

#![allow(clippy::needless_range_loop)] // index loops read best in the matrix code

pub mod all_starts;
mod anytime;
pub mod astar;
pub mod atoms;
pub mod distances;
pub mod heuristic;
mod infeasible;
pub mod lift;
pub mod limits;
pub mod moves;
pub mod requirements;
pub mod routing;
pub mod search;
pub mod team;
pub mod verify;

use ltlteam_automata::{Buchi, TranslateError, Translator};
use ltlteam_env::{Mission, RegionId, COST_SCALE};
use ltlteam_ltl::{ParseError, Store};
use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;
use team::{Config, Team, TeamSpec};

/// The most robots a configuration holds (16 bits each in a `u128`).
pub const MAX_TEAM: usize = 8;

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
                all_starts::MAX_COUNTED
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

/// The task's automaton and what each of its atoms means.
pub struct TaskModel {
    /// The automaton.
    pub automaton: Buchi,
    /// `atom_regions[i]`: the regions atom `i` is about.
    pub atom_regions: Vec<Vec<usize>>,
    /// `atoms[i]`: the meaning of atom `i`.
    pub atoms: Vec<atoms::Atom>,
    /// For each robot, whether the task (or the automaton) names it.
    pub named: Vec<bool>,
}

impl TaskModel {
    /// The team the task is planned on: robots the task names in blocks of
    /// their own.
    pub fn team<'m>(&self, mission: &'m Mission) -> TeamSpec<'m> {
        TeamSpec::new(mission, &self.atoms, &self.named)
    }
}

fn find_offset(task: &str, name: &str) -> Option<usize> {
    let bytes = task.as_bytes();
    let mut from = 0;
    while let Some(i) = task[from..].find(name) {
        let at = from + i;
        let before = at.checked_sub(1).map(|j| bytes[j] as char);
        let after = bytes.get(at + name.len()).map(|&b| b as char);
        let word = |c: Option<char>| c.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
        if !word(before) && !word(after) {
            return Some(at);
        }
        from = at + name.len();
    }
    None
}

/// Parses the task, checks its atoms and builds (or takes) its automaton.
pub fn task_model(mission: &Mission, automaton: Option<Buchi>) -> Result<TaskModel, PlanError> {
    task_model_of(mission, automaton, false)
}

/// Checks that `given` accepts only words of the task `f`: its product
/// with the automaton of the task's negation must be empty; otherwise the
/// error names a word of that product.
fn check_automaton(
    store: &mut Store,
    f: ltlteam_ltl::FormulaId,
    given: &Buchi,
) -> Result<(), PlanError> {
    let not_f = store.not(f);
    let negation = Translator::new()
        .translate(store, not_f)
        .map_err(PlanError::Translate)?;
    let mut atoms = given.atoms.clone();
    for a in &negation.atoms {
        if !atoms.contains(a) {
            atoms.push(a.clone());
        }
    }
    let (Some(g), Some(n)) = (given.with_atoms(&atoms), negation.with_atoms(&atoms)) else {
        return Err(PlanError::AutomatonMismatch {
            word: format!(
                "words over {} atoms, more than can be compared",
                atoms.len()
            ),
        });
    };
    let Some((prefix, cycle)) = ltlteam_automata::intersection_witness(&g, &n) else {
        return Ok(());
    };
    let letter = |bits: &u64| {
        let names: Vec<&str> = (0..atoms.len())
            .filter(|&i| bits >> i & 1 == 1)
            .map(|i| atoms[i].as_str())
            .collect();
        format!("{{{}}}", names.join(", "))
    };
    let word = |ls: &[u64]| ls.iter().map(letter).collect::<Vec<_>>().join(" ");
    Err(PlanError::AutomatonMismatch {
        word: if prefix.is_empty() {
            format!("the word ({})^ω", word(&cycle))
        } else {
            format!("the word {} ({})^ω", word(&prefix), word(&cycle))
        },
    })
}

/// The automaton of the task's negation (the words that violate it), with
/// the same atom checks as [`task_model`], and whether the task uses `X`
/// (so that it may tell apart words that differ only by repeated letters).
pub fn negated_task_model(mission: &Mission) -> Result<(TaskModel, bool), PlanError> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).map_err(PlanError::Task)?;
    let uses_next = store
        .subformulas(f)
        .into_iter()
        .any(|g| matches!(store.node(g), ltlteam_ltl::Node::Next(_)));
    Ok((task_model_of(mission, None, true)?, uses_next))
}

fn task_model_of(
    mission: &Mission,
    automaton: Option<Buchi>,
    negate: bool,
) -> Result<TaskModel, PlanError> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).map_err(PlanError::Task)?;
    let mut named = vec![false; mission.robots.len()];
    let mut resolve = |name: &str, offset: Option<usize>| -> Result<atoms::Atom, PlanError> {
        let atom = atoms::resolve(mission, name).map_err(|e| PlanError::UnknownAtom {
            name: name.to_owned(),
            message: e.message,
            offset,
            suggestion: e.suggestion,
        })?;
        if let atoms::Who::Robot(r) = atom.who {
            named[r] = true;
        }
        Ok(atom)
    };
    // Every atom the task's text holds, also those the parser's
    // simplifications removed (`G (R1@q | !R1@q)` still names R1).
    for name in store.atom_names() {
        resolve(name, find_offset(&mission.task, name))?;
    }
    let automaton = match automaton {
        Some(b) => {
            check_automaton(&mut store, f, &b)?;
            b
        }
        None => {
            let g = if negate { store.not(f) } else { f };
            Translator::new()
                .translate(&store, g)
                .map_err(PlanError::Translate)?
        }
    };
    let mut meanings = Vec::new();
    for a in &automaton.atoms {
        meanings.push(resolve(a, None)?);
    }
    let atom_regions = meanings.iter().map(|a| a.regions.clone()).collect();
    Ok(TaskModel {
        automaton,
        atom_regions,
        atoms: meanings,
        named,
    })
}

/// Plans the mission: an optimal lasso, lifted to the robots and verified.
pub fn plan(mission: &Mission, options: Options) -> Result<(Outcome, Stats), PlanError> {
    plan_with_progress(mission, options, &mut |_| {})
}

/// [`plan`], reporting progress now and then.
pub fn plan_with_progress(
    mission: &Mission,
    options: Options,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<(Outcome, Stats), PlanError> {
    let clock = Instant::now();
    // The limits hold while the task is translated too.
    let limits = options.limits.clone();
    let translated = ltlteam_automata::stop::with_stop(
        move || limits.reached(0, 0).is_some(),
        || task_model(mission, options.automaton.clone()),
    );
    let model = match translated {
        Err(PlanError::Translate(ltlteam_automata::TranslateError::Stopped)) => {
            let reason = options
                .limits
                .reached(0, 0)
                .unwrap_or_else(|| "a limit was reached".into());
            let stats = Stats {
                engine: options.engine,
                time_ms: clock.elapsed().as_secs_f64() * 1e3,
                ..Stats::default()
            };
            return Ok((
                Outcome::Limit {
                    reason: format!("{reason} while the task was being translated"),
                    plan: None,
                    lower_bound: None,
                },
                stats,
            ));
        }
        other => other?,
    };
    let spec = model.team(mission);
    let ba = &model.automaton;
    let (quotient_states, team_states) = team::layout_counts(&spec);
    let mut stats = Stats {
        team_states,
        quotient_states,
        interchangeable: spec
            .layout
            .blocks
            .iter()
            .map(|b| b.robots.clone())
            .collect(),
        automaton_states: ba.state_count(),
        product_states: 0,
        expanded: 0,
        partial_nodes: 0,
        bytes: 0,
        bytes_per_state: 0,
        engine: options.engine,
        handed_over_at: None,
        lower_bound: None,
        improvements: Vec::new(),
        time_ms: 0.0,
        dropped_candidates: 0,
    };
    // A team beyond the explicit search (more than MAX_TEAM robots) is
    // large: it gets a routed plan first, and only the A* search after.
    let large = mission.robots.len() > MAX_TEAM;
    let timed = options.limits.deadline.is_some();
    if large && options.engine == Engine::Dijkstra {
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let outcome = Outcome::Limit {
            reason: format!(
                "the explicit search (--search dijkstra) holds teams of at most {MAX_TEAM} robots; the A* search (the default) holds more"
            ),
            plan: None,
            lower_bound: None,
        };
        return Ok((outcome, stats));
    }
    // Under a time limit, or for a large team: first plans before the
    // exact search.
    let best = if timed || large {
        anytime::first_plans(mission, &model, &spec, &mut stats, clock, progress)?
    } else {
        None
    };
    if large {
        if let Some(outcome) = anytime::settled(mission, &model, &spec, &best, &mut stats) {
            stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
            return Ok((outcome, stats));
        }
    }
    if let (true, Some(reason)) = (timed || large, options.limits.reached(0, 0)) {
        // Stopped already (time up, or interrupted): the best so far.
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let (plan, lower_bound) = match best {
            Some((p, b)) => (Some(p), Some(b)),
            None => (None, None),
        };
        let outcome = Outcome::Limit {
            reason,
            plan,
            lower_bound,
        };
        return Ok((outcome, stats));
    }
    // Under a time limit, weighted searches run on a second thread beside
    // the exact one, and stop when it answers: they give better plans while
    // it runs, and never make it come later. The memory limit counts the
    // whole process (both threads), so the exact search keeps it whole and
    // the weighted ones stop at a quarter of it.
    let weighted_on = anytime::weighted_wanted(&options);
    let weighted_memory = options.limits.memory_bytes.map(|m| m / 4);
    let stop = Arc::new(AtomicBool::new(false));
    let mut weighted_options = options.clone();
    weighted_options.limits.cancel = Some(stop.clone());
    weighted_options.limits.memory_bytes = weighted_memory;
    let template = stats.clone();
    let (exact, weighted) = std::thread::scope(|scope| {
        let helper = weighted_on.then(|| {
            let (model, spec, options, template) = (&model, &spec, &weighted_options, &template);
            std::thread::Builder::new()
                .name("ltlteam-weighted".into())
                .stack_size(64 << 20)
                .spawn_scoped(scope, move || {
                    anytime::weighted_plans(mission, model, spec, options, template, clock)
                })
                .expect("a thread for the weighted searches")
        });
        let exact = exact_search(
            mission, &model, &spec, &options, &mut stats, progress, large,
        );
        stop.store(true, Ordering::Relaxed);
        let weighted = match helper.map(|h| h.join()) {
            Some(Ok(w)) => w,
            Some(Err(panic)) => std::panic::resume_unwind(panic),
            None => Ok(anytime::Weighted::default()),
        };
        (exact, weighted)
    });
    let outcome = exact?;
    let best = anytime::merge(best, weighted?, &mut stats);
    let outcome = if timed || large {
        anytime::after_exact(outcome, best, &mut stats, clock)
    } else {
        outcome
    };
    stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
    Ok((outcome, stats))
}

/// The exact search: A* (or, where it gives way, the explicit search).
fn exact_search(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    options: &Options,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
    large: bool,
) -> Result<Outcome, PlanError> {
    let astar = match options.engine {
        Engine::AStar => plan_astar(mission, model, spec, options, stats, progress)?,
        Engine::Dijkstra => None,
    };
    let outcome = match astar {
        Some(o) => o,
        None if large => {
            let alpha = mission.objective.suffix_weight;
            let reason = if alpha == 0 || alpha > 1_000_000 {
                format!("the A* search takes suffix weights up to 1000, and the explicit search, which takes more, holds at most {MAX_TEAM} robots")
            } else {
                format!(
                    "the exact search holds at most {} robots, fewer on large maps (a state takes at most 64 words)",
                    astar::MAX_ROBOTS
                )
            };
            // The routed plan, if any, stands in (below).
            Outcome::Limit {
                reason,
                plan: None,
                lower_bound: None,
            }
        }
        None => {
            // Asked for, or the A* search could not hold a state in one
            // word, or it gave up for the explicit search.
            if stats.engine == Engine::AStar {
                stats.engine = Engine::Dijkstra;
                if stats.product_states > 0 {
                    stats.handed_over_at = Some(stats.product_states);
                }
                stats.partial_nodes = 0;
            }
            plan_dijkstra(mission, model, spec, options, stats, progress)?
        }
    };
    Ok(outcome)
}

/// The A* bound at the start: no lasso costs less (millionths). For large
/// teams (beyond the explicit search), demand sets are split exactly up to
/// 12 atoms.
pub(crate) fn start_bound(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
) -> Option<u128> {
    let ba = &model.automaton;
    let mut h = heuristic::Heuristic::new(
        spec,
        ba,
        &model.atom_regions,
        mission.objective.suffix_weight,
    );
    if mission.robots.len() > MAX_TEAM {
        h.set_exhaustive();
    }
    let start = spec.start(mission);
    let letter = spec.letter_of(&start);
    h.set_config(&start);
    let mut best: Option<u128> = None;
    for b in ba.targets(ba.initial, letter) {
        if let Some((bound, _)) = h.prefix(b) {
            best = Some(best.map_or(bound as u128, |x| x.min(bound as u128)));
        }
    }
    best
}

pub(crate) fn plan_astar(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    options: &Options,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Option<Outcome>, PlanError> {
    let env = &mission.environment;
    let ba = &model.automaton;
    let alpha = mission.objective.suffix_weight;
    // Objectives are u64 millionths here; past a suffix weight of 1000 they
    // could overflow, and the explicit search (u128) takes over.
    if alpha == 0 || alpha > 1_000_000 {
        return Ok(None);
    }
    let weight = options.suboptimal.unwrap_or(1000).max(1000);
    let heuristic = heuristic::Heuristic::new(spec, ba, &model.atom_regions, alpha);
    let goal = astar::Goal {
        alpha,
        mode: mission.objective.lasso,
        weight,
    };
    // The A* search stores (state, cycle entry) pairs: once it holds more
    // than the whole product could, exploring the product is cheaper.
    // Only the exact search switches, and only where the explicit search
    // holds the team; the bound keeps the result the same.
    let budget = (weight == 1000 && spec.n() <= MAX_TEAM).then(|| {
        let occupiable = heuristic::allowed_regions(ba, spec);
        let (configs, _) = team::layout_counts_within(spec, &occupiable);
        let product = configs.saturating_mul(ba.state_count().max(1) as u128);
        usize::try_from(product).unwrap_or(usize::MAX)
    });
    let start = spec.start(mission);
    let Some((searched, run)) = astar::search(
        env,
        ba,
        spec,
        heuristic,
        goal,
        budget,
        2,
        &start,
        &options.limits,
        progress,
    ) else {
        return Ok(None);
    };
    let figures = run.figures;
    stats.product_states = figures.stored;
    stats.expanded = figures.expanded;
    stats.partial_nodes = figures.partial;
    stats.bytes = figures.bytes;
    stats.bytes_per_state = run.bytes_per_state;
    Ok(Some(match searched {
        astar::Searched::Found(lasso, bound) => {
            let plan = lift_and_verify(
                mission,
                spec,
                &lasso.prefix,
                &lasso.cycle,
                lasso.prefix_cost,
                lasso.cycle_cost,
            )?;
            stats.lower_bound = Some(bound as u128);
            Outcome::Found(plan)
        }
        astar::Searched::OverBudget => return Ok(None),
        astar::Searched::Exhausted => {
            let mut team = Team::new(spec);
            Outcome::Infeasible(infeasible::explain(mission, model, &mut team))
        }
        astar::Searched::Stopped(lasso, bound, reason) => {
            let plan = match lasso {
                Some(l) => Some(lift_and_verify(
                    mission,
                    spec,
                    &l.prefix,
                    &l.cycle,
                    l.prefix_cost,
                    l.cycle_cost,
                )?),
                None => None,
            };
            Outcome::Limit {
                reason,
                lower_bound: Some(
                    plan.as_ref()
                        .map_or(bound as u128, |p| p.objective.min(bound as u128)),
                ),
                plan,
            }
        }
    }))
}

fn plan_dijkstra(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    options: &Options,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Outcome, PlanError> {
    let n = mission.robots.len();
    let mut team = Team::new(spec);
    let ba = &model.automaton;
    let start = Config::pack(&spec.start(mission));
    let product = match search::explore(&mut team, ba, start, &options.limits, progress) {
        Ok(p) => p,
        Err((reached, reason)) => {
            stats.product_states = reached;
            stats.expanded = reached;
            return Ok(Outcome::Limit {
                reason,
                plan: None,
                lower_bound: None,
            });
        }
    };
    stats.product_states = product.states.len();
    stats.expanded = product.states.len();
    stats.bytes = search::bytes_estimate(
        product.states.len(),
        product.succ.iter().map(Vec::len).sum(),
    );
    stats.bytes_per_state = search::BYTES_PER_STATE;
    let alpha = mission.objective.suffix_weight;
    let (lasso, stopped) = match search::best_lasso(
        &product,
        ba,
        alpha,
        mission.objective.lasso,
        &options.limits,
        progress,
    ) {
        search::Found::Optimal(l) => (l, None),
        search::Found::Stopped(l, bound, reason) => (l, Some((bound, reason))),
    };
    let Some(lasso) = lasso else {
        if let Some((bound, reason)) = stopped {
            return Ok(Outcome::Limit {
                reason,
                plan: None,
                lower_bound: Some(bound),
            });
        }
        let reason = infeasible::explain(mission, model, &mut team);
        return Ok(Outcome::Infeasible(reason));
    };
    let sets = |ids: &[u32]| -> Vec<Vec<u16>> {
        ids.iter()
            .map(|&v| product.states[v as usize].0.regions(n))
            .collect()
    };
    let plan = lift_and_verify(
        mission,
        spec,
        &sets(&lasso.prefix),
        &sets(&lasso.cycle),
        lasso.prefix_cost.0,
        lasso.cycle_cost.0,
    )?;
    Ok(match stopped {
        None => {
            stats.lower_bound = Some(plan.objective);
            Outcome::Found(plan)
        }
        Some((bound, reason)) => {
            let lower_bound = Some(bound.min(plan.objective));
            Outcome::Limit {
                reason,
                plan: Some(plan),
                lower_bound,
            }
        }
    })
}

fn lift_and_verify(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    prefix: &[Vec<u16>],
    cycle: &[Vec<u16>],
    prefix_cost: u64,
    cycle_cost: u64,
) -> Result<Plan, PlanError> {
    let starts: Vec<u16> = mission.robots.iter().map(|r| r.start.0 as u16).collect();
    let run = lift::lift(spec, &starts, prefix, cycle).ok_or_else(|| {
        PlanError::Unverified("the quotient run could not be lifted to the robots".into())
    })?;
    let to_ids = |cs: &[Vec<u16>]| -> Vec<Vec<RegionId>> {
        cs.iter()
            .map(|c| c.iter().map(|&r| RegionId(r as u32)).collect())
            .collect()
    };
    let objective = prefix_cost as u128 * COST_SCALE as u128
        + mission.objective.suffix_weight as u128 * cycle_cost as u128;
    let mut plan = Plan {
        prefix: to_ids(&run.prefix),
        suffix: to_ids(&run.suffix),
        suffix_cycles: run.suffix_cycles,
        prefix_cost,
        suffix_cost: cycle_cost,
        objective,
    };
    // The verifier recomputes the costs. A weighted (bounded-suboptimal)
    // search may state more than its path costs (a node reached again more
    // cheaply keeps its descendants' older costs): the plan is then cheaper
    // than stated, and its replayed costs are the plan's. A plan dearer
    // than the search stated is a bug.
    let mut check = to_check(mission, &plan);
    check.claimed = None;
    let replayed = verify::verify(mission, &check).map_err(|e| PlanError::Unverified(e.0))?;
    if replayed.objective > plan.objective {
        return Err(PlanError::Unverified(format!(
            "the plan costs more than the search stated (objective {} against {}, in millionths)",
            replayed.objective, plan.objective
        )));
    }
    plan.prefix_cost = replayed.prefix_cost;
    plan.suffix_cost = replayed.suffix_cost;
    plan.objective = replayed.objective;
    Ok(plan)
}

/// The plan in the verifier's terms (names, claimed costs).
pub fn to_check(mission: &Mission, plan: &Plan) -> verify::PlanToCheck {
    let env = &mission.environment;
    let names = |cs: &[Vec<RegionId>]| -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|r| env.regions[r.index()].name.clone())
                    .collect()
            })
            .collect()
    };
    verify::PlanToCheck {
        robots: mission.robots.iter().map(|r| r.name.clone()).collect(),
        prefix: names(&plan.prefix),
        suffix: names(&plan.suffix),
        suffix_cycles: plan.suffix_cycles as u64,
        claimed: Some((plan.prefix_cost, plan.suffix_cost, plan.objective)),
    }
}

/// The A* search's lower bound on the optimal objective (millionths) at
/// the start, before any search: `None` when the bound already shows that
/// no plan exists.
pub fn start_lower_bound(
    mission: &Mission,
    automaton: Option<Buchi>,
) -> Result<Option<u128>, PlanError> {
    let model = task_model(mission, automaton)?;
    let spec = model.team(mission);
    Ok(start_bound(mission, &model, &spec))
}

/// From how many starts the task can be satisfied: (quotient
/// configurations, robot-specific configurations, all quotient
/// configurations).
pub fn satisfying_starts(
    mission: &Mission,
    automaton: Option<Buchi>,
) -> Result<(u64, u128, u64), PlanError> {
    let model = task_model(mission, automaton)?;
    let spec = model.team(mission);
    let (quotient, _) = team::layout_counts(&spec);
    let product = quotient.saturating_mul(model.automaton.state_count() as u128);
    if product > all_starts::MAX_COUNTED {
        return Err(PlanError::TooManyStarts { product });
    }
    let mut team = Team::new(&spec);
    let (good, total) = all_starts::count(&mut team, &model.automaton);
    let perms: u128 = spec
        .layout
        .blocks
        .iter()
        .map(|b| (1..=b.robots.len() as u128).product::<u128>())
        .product();
    Ok((good, good as u128 * perms, total))
}
