//! The pipeline of one planning run: the task model, the first plans
//! (routed and weighted, [`crate::anytime`]), the exact search, and the
//! figures; and the counts that share its preparation.

use crate::anytime;
use crate::exact::all_starts;
use crate::exact::astar;
use crate::exact::engines::{plan_astar, plan_dijkstra, start_bound, team_run, Run};
use crate::limits;
use crate::model::quotient::Team;
use crate::model::task::task_model;
use crate::model::team;
use crate::outcome::{Engine, Options, Outcome, Plan, PlanError, Stats, Walk, MAX_TEAM};
use crate::strategy::{self, Exact, Facts, Prepared, Route};
use ltlteam_automata::Buchi;
use ltlteam_env::Mission;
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
    let facts = Facts::new(mission, &options);
    // A task of visits over more atoms or eventualities than an automaton
    // holds: robots walk tours through them, no automaton built.
    if let Some(why) = strategy::without_automaton(&facts) {
        let v = facts.visits.as_ref().expect("a task of visits");
        return Ok(anytime::toured(mission, v, &options, clock, &why));
    }
    // The limits hold while the task is translated too; the reason is
    // kept when it is seen (memory the translation held is freed by the
    // time it has unwound).
    let limits = options.limits.clone();
    let seen = std::sync::Arc::new(std::sync::Mutex::new(None::<String>));
    let keep = seen.clone();
    let translated = ltlteam_automata::stop::with_stop(
        move || match limits.reached(0, 0) {
            Some(reason) => {
                keep.lock().expect("the reason").get_or_insert(reason);
                true
            }
            None => false,
        },
        || task_model(mission, options.automaton.clone()),
    );
    let model = match translated {
        Err(PlanError::Translate(ltlteam_automata::TranslateError::Stopped)) => {
            let reason = seen
                .lock()
                .expect("the reason")
                .take()
                .or_else(|| options.limits.reached(0, 0))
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
        // A task of visits whose automaton is too large: robots walk
        // tours through them.
        Err(PlanError::Translate(why)) if strategy::tours_after(&facts, &why) => {
            let v = facts.visits.as_ref().expect("a task of visits");
            return Ok(anytime::toured(mission, v, &options, clock, &why));
        }
        other => other?,
    };
    let prepared = Prepared::of_task(mission, model);
    let (outcome, mut stats) = plan_prepared(mission, &facts, &prepared, options, progress, clock)?;
    // Under the paper's cut, the plan's cycle must start where a run of
    // the automaton it was planned on is accepting: the verifier checks
    // that too.
    let plan = match &outcome {
        Outcome::Found(p) | Outcome::Limit { plan: Some(p), .. } => Some(p),
        _ => None,
    };
    if let Some(p) = plan.filter(|_| mission.objective.lasso == ltlteam_env::LassoMode::Accepting) {
        let check = crate::check::to_check(mission, p);
        crate::check::verify::verify_cut(mission, &check, &prepared.model.automaton)
            .map_err(|e| PlanError::Unverified(e.0))?;
    }
    let outcome = match prepared.hold_bound {
        Some(bound) => with_bound(outcome, &mut stats, bound),
        None => outcome,
    };
    Ok((outcome, stats))
}

/// The outcome with a further lower bound (millionths) taken in: a plan
/// that meets it is optimal.
pub(crate) fn with_bound(outcome: Outcome, stats: &mut Stats, bound: u128) -> Outcome {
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
/// task's own) by the route its facts choose: the first plans, the exact
/// search and the figures; every plan checked as prepared.
pub(crate) fn plan_prepared(
    mission: &Mission,
    facts: &Facts,
    prepared: &Prepared,
    options: Options,
    progress: &mut dyn FnMut(limits::Progress),
    clock: Instant,
) -> Result<(Outcome, Stats), PlanError> {
    let model = &prepared.model;
    let route = strategy::route(facts, prepared);
    let spec = model.team(mission);
    let ba = &model.automaton;
    let mut stats = Stats {
        automaton_states: ba.state_count(),
        engine: options.engine,
        ..Stats::of_team(&spec)
    };
    // No exact search holds the team as asked (`--search dijkstra` past
    // the explicit search): said at once.
    if let Exact::Refused(reason) = &route.exact {
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let outcome = Outcome::Limit {
            reason: reason.clone(),
            plan: None,
            lower_bound: None,
        };
        return Ok((outcome, stats));
    }
    let run = Run {
        mission,
        model,
        spec: &spec,
        options: &options,
        history: prepared.history(),
        then_explicit: matches!(
            route.exact,
            Exact::AStar {
                then_explicit: true
            }
        ),
    };
    let best = if route.first_plans {
        anytime::first_plans(run, facts, prepared, &route, &mut stats, clock, progress)?
    } else {
        None
    };
    // A first plan of a large team that meets the bound known before the
    // search is optimal. (A small team's search runs, so that a time
    // limit never changes an exact answer; it takes the bound in at the
    // end.)
    if let (true, Some(bound), Some(c)) = (route.settle_first, prepared.hold_bound, &best) {
        if bound >= c.plan.objective {
            stats.lower_bound = Some(c.plan.objective);
            stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
            return Ok((Outcome::Found(c.plan.clone()), stats));
        }
    }
    // A first plan that meets its proven bound is optimal, whatever the
    // team: the exact search would only find another plan of its cost.
    if let Some(c) = best.as_ref().filter(|c| c.bound >= c.plan.objective) {
        stats.lower_bound = Some(c.plan.objective);
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        return Ok((Outcome::Found(c.plan.clone()), stats));
    }
    if route.settle_first {
        if let Some(outcome) = anytime::settled(run, &best, &mut stats) {
            stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
            return Ok((outcome, stats));
        }
    }
    if let (true, Some(reason)) = (route.first_plans, options.limits.reached(0, 0)) {
        // Stopped already (time up, or interrupted): the best so far.
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let (plan, lower_bound) = match best {
            Some(c) => (Some(c.plan), Some(c.bound)),
            None => (None, None),
        };
        let outcome = Outcome::Limit {
            reason,
            plan,
            lower_bound,
        };
        return Ok((outcome, stats));
    }
    // A large team's exact search (and the weighted ones before it) keeps
    // to its memory share where no limit was asked for.
    let mut exact_options = options.clone();
    if let Some(share) = route.exact_memory {
        exact_options.limits = exact_options
            .limits
            .with_share(share, strategy::LARGE_EXACT_SHARE);
    }
    let run = Run {
        options: &exact_options,
        ..run
    };
    // Weighted searches first, each within a budget of states: they give
    // better plans at once, and one that meets its proven bound is the
    // answer. They run before the exact search, not beside it, so that
    // the answer never depends on which of two threads came first.
    let weighted = if route.weighted {
        anytime::weighted_plans(run, &stats, clock)?
    } else {
        anytime::Weighted::default()
    };
    let best = anytime::merge(best, weighted, &mut stats);
    if let Some(c) = best.as_ref().filter(|c| c.bound >= c.plan.objective) {
        stats.lower_bound = Some(c.plan.objective);
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        return Ok((Outcome::Found(c.plan.clone()), stats));
    }
    // The progress shows the best plan so far: the first plans' until the
    // search has a cheaper one.
    let first = best.as_ref().map(|c| c.plan.objective);
    let mut shown = |p: limits::Progress| {
        let best = match (p.best, first) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        progress(limits::Progress { best, ..p })
    };
    let outcome = exact_search(run, &route, &mut stats, &mut shown)?;
    let outcome = if route.first_plans {
        anytime::after_exact(outcome, best, &mut stats, clock)
    } else {
        outcome
    };
    stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
    Ok((proven(outcome, &mut stats), stats))
}

/// A plan that a limit stopped at, whose lower bound meets its objective,
/// is optimal: the search that was stopped could only have proven it.
fn proven(outcome: Outcome, stats: &mut Stats) -> Outcome {
    match outcome {
        Outcome::Limit {
            plan: Some(p),
            lower_bound: Some(lb),
            ..
        } if lb >= p.objective => {
            stats.lower_bound = Some(p.objective);
            Outcome::Found(p)
        }
        other => other,
    }
}

/// The exact search of the route: A* (or, where it gives way, the
/// explicit search), then the team-run search where the route has it.
fn exact_search(
    run: Run<'_>,
    route: &Route,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Outcome, PlanError> {
    let mission = run.mission;
    let astar = match route.exact {
        Exact::AStar { .. } => plan_astar(run, stats, progress)?,
        Exact::Explicit | Exact::Refused(_) => None,
    };
    let outcome = match (astar, &route.exact) {
        (Some(o), _) => o,
        (
            None,
            Exact::AStar {
                then_explicit: false,
            },
        ) => {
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
        // Said at once by `plan_prepared`; no search runs.
        (None, Exact::Refused(reason)) => Outcome::Limit {
            reason: reason.clone(),
            plan: None,
            lower_bound: None,
        },
        (
            None,
            Exact::AStar {
                then_explicit: true,
            }
            | Exact::Explicit,
        ) => {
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
    if !route.team_run {
        return Ok(outcome);
    }
    team_run(run, stats, progress, outcome)
}

/// The regions the task lets no robot into, ever (its `G !a` parts, as
/// the task's automaton reads them; for a task of visits past an
/// automaton, its `G !a`), by index: regions some class could enter.
/// Empty when the task cannot be translated.
pub fn forbidden_regions(mission: &Mission) -> Vec<usize> {
    let n = mission.environment.regions.len();
    let enterable = |r: usize| mission.classes.iter().any(|c| c.regions[r]);
    let facts = Facts::new(mission, &Options::default());
    if strategy::without_automaton(&facts).is_some() {
        let v = facts.visits.as_ref().expect("a task of visits");
        let mut out: Vec<usize> = v
            .never
            .iter()
            .filter(|a| matches!(a.who, crate::model::atoms::Who::Anyone))
            .flat_map(|a| a.regions.iter().copied())
            .filter(|&r| enterable(r))
            .collect();
        out.sort_unstable();
        out.dedup();
        return out;
    }
    let Ok(model) = task_model(mission, None) else {
        return Vec::new();
    };
    let spec = model.team(mission);
    let allowed = crate::bounds::heuristic::allowed_regions(&model.automaton, &spec);
    (0..n).filter(|&r| !allowed[r] && enterable(r)).collect()
}

/// The general planner's plans alone ([`crate::fleet::guided`]), each
/// verified and cheaper than the one before: the walks of the task
/// automaton's lassos, for comparing it with the other planners on the
/// same instances. Not optimal in general; never below the optimum.
pub fn guided_plans(mission: &Mission, options: &Options) -> Result<Vec<Plan>, PlanError> {
    let model = task_model(mission, options.automaton.clone())?;
    let spec = model.team(mission);
    let router = crate::fleet::router::Router::new(
        mission,
        &spec,
        &model.automaton,
        &model.atoms,
        &options.limits,
    );
    let alpha = mission.objective.suffix_weight;
    let mut plans: Vec<Plan> = Vec::new();
    let mut accept =
        |w: &Walk| crate::check::verify_plan(mission, None, &w.plan(alpha), true).is_ok();
    crate::fleet::guided::guided(&router, &model.automaton, &mut accept, &mut |w| {
        plans.push(w.plan(alpha))
    });
    Ok(plans)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outcome::Plan;

    fn mission() -> Mission {
        crate::testing::six("G F c & G F d")
    }

    #[test]
    fn both_searches_find_the_optimum_and_the_start_bound_stays_below() {
        let m = mission();
        for engine in [Engine::AStar, Engine::Dijkstra] {
            let options = Options {
                engine,
                ..Options::default()
            };
            let (outcome, stats) = plan(&m, options).expect("planned");
            let Outcome::Found(p) = outcome else {
                panic!("{engine:?}: {outcome:?}");
            };
            assert_eq!(p.objective, 4_000_000, "{engine:?}");
            assert_eq!(stats.lower_bound, Some(p.objective));
        }
        let bound = start_lower_bound(&m, None)
            .expect("a model")
            .expect("a bound");
        assert!(bound > 0 && bound <= 4_000_000, "{bound}");
    }

    #[test]
    fn a_further_bound_proves_a_limited_plan_optimal() {
        let p = Plan {
            prefix: Vec::new(),
            suffix: Vec::new(),
            suffix_cycles: 1,
            prefix_cost: 0,
            suffix_cost: 0,
            objective: 50,
        };
        let limited = |lower_bound| Outcome::Limit {
            reason: "the time limit".into(),
            plan: Some(p.clone()),
            lower_bound,
        };
        let mut stats = Stats::default();
        assert_eq!(
            with_bound(limited(Some(20)), &mut stats, 50),
            Outcome::Found(p.clone())
        );
        assert_eq!(stats.lower_bound, Some(50));
        // A weaker bound only raises the limit's.
        let Outcome::Limit { lower_bound, .. } = with_bound(limited(Some(20)), &mut stats, 30)
        else {
            panic!("still a limit");
        };
        assert_eq!(lower_bound, Some(30));
        // A limit whose own bound meets the plan's objective is a proof.
        let mut stats = Stats::default();
        assert_eq!(
            proven(limited(Some(50)), &mut stats),
            Outcome::Found(p.clone())
        );
        assert_eq!(stats.lower_bound, Some(50));
        assert_eq!(proven(limited(Some(49)), &mut stats), limited(Some(49)));
    }

    #[test]
    fn a_large_team_is_refused_by_the_explicit_search_at_once() {
        let starts = ["a", "b", "c", "d", "e", "f", "g", "h", "i"];
        let regions: Vec<String> = (0..12).map(|i| ((b'a' + i) as char).to_string()).collect();
        let names: Vec<&str> = regions.iter().map(String::as_str).collect();
        let m = crate::testing::path(&names, &[], &starts, "G F l");
        let options = Options {
            engine: Engine::Dijkstra,
            ..Options::default()
        };
        let (outcome, _) = plan(&m, options).expect("an outcome");
        let Outcome::Limit { reason, plan, .. } = outcome else {
            panic!("a limit");
        };
        assert!(
            plan.is_none() && reason.contains("--search dijkstra"),
            "{reason}"
        );
    }
}
