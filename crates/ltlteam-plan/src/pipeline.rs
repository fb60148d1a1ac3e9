//! The pipeline of one planning run: the task model, the first plans
//! (routed and weighted, [`crate::anytime`]), the exact search, and the
//! figures; and the counts that share its preparation.

use crate::engines::{plan_astar, plan_dijkstra, start_bound, team_run, Run};
use crate::outcome::{Engine, Options, Outcome, PlanError, Stats, MAX_TEAM};
use crate::quotient::Team;
use crate::task::{task_model, TaskModel};
use crate::team;
use crate::{all_starts, anytime, astar, limits};
use ltlteam_automata::{Buchi, TranslateError};
use ltlteam_env::Mission;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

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
    // A task of visits over more atoms or eventualities than an automaton
    // holds: robots walk tours through them, no automaton built.
    if options.automaton.is_none() {
        if let Some(v) = crate::tours::shape(mission) {
            let parts = v.forever.len()
                + v.once.len()
                + v.meetings.len()
                + v.responses.len()
                + v.chains.iter().map(Vec::len).sum::<usize>();
            let why = if v.relabelled_atoms > ltlteam_automata::MAX_ATOMS {
                Some(TranslateError::TooManyAtoms(v.atoms))
            } else if parts > 64 {
                Some(TranslateError::TooManyEventualities(parts))
            } else {
                None
            };
            if let Some(why) = why {
                return Ok(anytime::toured(mission, &v, &options, clock, &why));
            }
        }
    }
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
        // A task of visits over more atoms or eventualities than an
        // automaton holds: robots walk tours through them.
        Err(PlanError::Translate(why))
            if options.automaton.is_none()
                && matches!(
                    why,
                    TranslateError::TooManyAtoms(_)
                        | TranslateError::TooManyEventualities(_)
                        | TranslateError::TooLarge
                ) =>
        {
            return match crate::tours::shape(mission) {
                Some(v) => Ok(anytime::toured(mission, &v, &options, clock, &why)),
                None => Err(PlanError::Translate(why)),
            };
        }
        other => other?,
    };
    let mut model = model;
    let (bound, placement) = crate::hold_bound::prepared(mission);
    model.hold_bound = bound;
    model.placement = Some(placement);
    let (outcome, mut stats) = plan_model(mission, &model, options, progress, clock)?;
    let outcome = match model.hold_bound {
        Some(bound) => with_bound(outcome, &mut stats, bound),
        None => outcome,
    };
    Ok((outcome, stats))
}

/// The outcome with a further lower bound (millionths) taken in: a plan
/// that meets it is optimal.
fn with_bound(outcome: Outcome, stats: &mut Stats, bound: u128) -> Outcome {
    match outcome {
        Outcome::Found(p) => {
            let lb = stats.lower_bound.unwrap_or(p.objective).max(bound);
            stats.lower_bound = Some(lb.min(p.objective));
            Outcome::Found(p)
        }
        Outcome::Limit {
            plan: Some(p),
            lower_bound,
            reason,
        } => {
            let lb = lower_bound.unwrap_or(0).max(bound);
            if lb >= p.objective {
                stats.lower_bound = Some(p.objective);
                Outcome::Found(p)
            } else {
                Outcome::Limit {
                    plan: Some(p),
                    lower_bound: Some(lb),
                    reason,
                }
            }
        }
        Outcome::Limit {
            plan: None,
            lower_bound,
            reason,
        } => Outcome::Limit {
            plan: None,
            lower_bound: Some(lower_bound.unwrap_or(0).max(bound)),
            reason,
        },
        other => other,
    }
}

/// Plans the mission on a prepared task model (a revision's, or the
/// task's own): the first plans, the exact search and the figures; every
/// plan checked as the model says.
pub(crate) fn plan_model(
    mission: &Mission,
    model: &TaskModel,
    options: Options,
    progress: &mut dyn FnMut(limits::Progress),
    clock: Instant,
) -> Result<(Outcome, Stats), PlanError> {
    let spec = model.team(mission);
    let ba = &model.automaton;
    let mut stats = Stats {
        automaton_states: ba.state_count(),
        engine: options.engine,
        ..Stats::of_team(&spec)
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
        anytime::first_plans(
            mission,
            model,
            &spec,
            &mut stats,
            clock,
            &options.limits,
            progress,
        )?
    } else {
        None
    };
    // A first plan of a large team that meets the bound known before the
    // search is optimal. (A small team's search runs, so that a time
    // limit never changes an exact answer; it takes the bound in at the
    // end.)
    if let (true, Some(bound), Some((p, _))) = (large, model.hold_bound, &best) {
        if bound >= p.objective {
            stats.lower_bound = Some(p.objective);
            stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
            return Ok((Outcome::Found(p.clone()), stats));
        }
    }
    if large {
        if let Some(outcome) = anytime::settled(mission, model, &spec, &best, &mut stats) {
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
            let (model, spec, options, template) = (model, &spec, &weighted_options, &template);
            std::thread::Builder::new()
                .name("ltlteam-weighted".into())
                .stack_size(64 << 20)
                .spawn_scoped(scope, move || {
                    anytime::weighted_plans(mission, model, spec, options, template, clock)
                })
                .expect("a thread for the weighted searches")
        });
        let run = Run {
            mission,
            model,
            spec: &spec,
            options: &options,
        };
        let exact = exact_search(run, &mut stats, progress, large);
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
    run: Run<'_>,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
    large: bool,
) -> Result<Outcome, PlanError> {
    let Run {
        mission, options, ..
    } = run;
    let astar = match options.engine {
        Engine::AStar => plan_astar(run, stats, progress)?,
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
            plan_dijkstra(run, stats, progress)?
        }
    };
    team_run(run, stats, progress, outcome)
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
