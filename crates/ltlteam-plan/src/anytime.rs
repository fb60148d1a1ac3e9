//! Anytime planning: plans before the optimum, each verified, with the best
//! proven bound so far (docs/large-teams.md).
//!
//! Under a time limit, and for large teams (beyond the explicit search),
//! prioritised routing gives a first plan; under a time limit,
//! bounded-suboptimal searches with a decreasing weight then improve on it
//! (each a fresh search with a tenth of the time left; the first that does
//! not finish ends the sequence); then the exact
//! search runs with the rest. When a limit stops it, the best plan so far
//! stands.

use crate::check::history::Check;
use crate::exact::engines::{plan_astar, start_bound, Run};
use crate::fleet::router::Router;
use crate::limits::{Limits, Progress};
use crate::model::task::TaskModel;
use crate::model::team::TeamSpec;
use crate::outcome::Walk;
use crate::outcome::{Candidate, Improvement, Options, Outcome, Plan, PlanError, Planner, Stats};
use crate::strategy::{self, Facts, Prepared, Route};
use crate::visits::shape::{self, Visits};
use crate::visits::space::Toured;
use ltlteam_env::Mission;
use std::time::Instant;

/// States each weighted search may store.
const WEIGHTED_STATES: usize = 20_000;

/// Weights (thousandths) of the searches between the first plan and the
/// exact one.
const WEIGHTS: [u64; 4] = [3000, 2000, 1500, 1200];

/// A better plan, found at `at`: counted among the improvements and
/// reported.
fn record(
    stats: &mut Stats,
    clock: Instant,
    progress: &mut dyn FnMut(Progress),
    c: &Candidate,
    at: Instant,
) {
    stats.improvements.push(Improvement {
        time_ms: at.saturating_duration_since(clock).as_secs_f64() * 1e3,
        objective: c.plan.objective,
        lower_bound: c.bound,
        by: c.by,
    });
    progress(Progress {
        states: stats.product_states,
        bytes: stats.bytes,
        best: Some(c.plan.objective),
        bound: Some(c.bound),
    });
}

/// For a large team, before the exact search: the routed plan when it
/// meets the bound (proven optimal), infeasible when the bound at the start
/// proves it, or `None`: the exact search goes on.
pub(crate) fn settled(
    run: Run<'_>,
    best: &Option<Candidate>,
    stats: &mut Stats,
) -> Option<Outcome> {
    let (mission, model, spec) = (run.mission, run.model, run.spec);
    if best.is_none() {
        if let Some(reason) = crate::exact::infeasible::never_holding(mission, model) {
            return Some(Outcome::Infeasible(reason));
        }
    }
    match best {
        Some(c) if c.bound >= c.plan.objective => {
            stats.lower_bound = Some(c.plan.objective);
            Some(Outcome::Found(c.plan.clone()))
        }
        Some(_) => None,
        None => crate::exact::engines::start_bound_within(
            mission,
            model,
            spec,
            Some(&run.options.limits),
        )
        .is_none()
        .then(|| {
            Outcome::Infeasible(
                "no plan exists from this start: even robots moving independently along shortest paths, through the regions the task tolerates, cannot satisfy the task".into(),
            )
        }),
    }
}

/// Before the exact search (under a time limit, or for a large team): the
/// routed plans. The best plan so far and the best proven bound.
pub(crate) fn first_plans(
    run: Run<'_>,
    facts: &Facts,
    prepared: &Prepared,
    route: &Route,
    stats: &mut Stats,
    clock: Instant,
    progress: &mut dyn FnMut(Progress),
) -> Result<Option<Candidate>, PlanError> {
    let (mission, model, spec) = (run.mission, run.model, run.spec);
    let limits = &run.options.limits;
    let mut best: Option<Candidate> = None;
    // A count held: the router plans the assignment's placement as single
    // goals (a stronger task, whose goals are the assignment's), and the
    // plan is checked against the task; the count itself only when that
    // gives nothing.
    if let Some(task) = &prepared.placement {
        let mut placed = mission.clone();
        placed.task = task.clone();
        if let Ok(model2) = crate::model::task::task_model(&placed, None) {
            let spec2 = model2.team(&placed);
            let bound = match prepared.hold_bound {
                Some(b) if facts.large => b,
                _ => start_bound(mission, model, spec).unwrap_or(0),
            };
            let mut emit = |c: Candidate, at: Instant| {
                let better = best
                    .as_ref()
                    .is_none_or(|b| c.plan.objective < b.plan.objective);
                if better && crate::check::verify_plan(mission, run.history, &c.plan, true).is_ok()
                {
                    // The count's bound, not the placement's.
                    let c = Candidate { bound, ..c };
                    record(stats, clock, progress, &c, at);
                    best = Some(c);
                }
            };
            // The placement is a stronger task: the count's bound holds
            // for it, and its plans are checked against it first.
            let visits = shape::shape(&placed).filter(strategy::tours_first);
            let routing = Routing {
                mission: &placed,
                model: &model2,
                spec: &spec2,
                limits,
                hold_bound: prepared.hold_bound,
                large: facts.large,
                history: None,
                visits: visits.as_ref(),
                lns_share: route.lns_share,
                guided: route.guided,
            };
            let _ = routed_plans(&routing, &mut emit);
        }
    }
    if best.is_none() {
        let routing = Routing {
            mission,
            model,
            spec,
            limits,
            hold_bound: prepared.hold_bound,
            large: facts.large,
            history: run.history,
            visits: facts.visits.as_ref().filter(|_| route.tours_first),
            lns_share: route.lns_share,
            guided: route.guided,
        };
        routed_plans(&routing, &mut |c, at| {
            // A bound proven once holds for the rest of the run.
            let bound = best.as_ref().map_or(c.bound, |b| b.bound.max(c.bound));
            match &mut best {
                Some(b) if c.plan.objective >= b.plan.objective => b.bound = bound,
                _ => {
                    let c = Candidate { bound, ..c };
                    record(stats, clock, progress, &c, at);
                    best = Some(c);
                }
            }
        })?;
    }
    Ok(best)
}

/// What the weighted searches found.
#[derive(Default)]
pub(crate) struct Weighted {
    /// The best plan and the best proven bound.
    pub best: Option<Candidate>,
    /// Each better plan, when.
    pub improvements: Vec<Improvement>,
    /// Candidates that failed verification.
    pub dropped: usize,
}

/// Bounded-suboptimal searches with decreasing weights, each a fresh
/// search within a budget of states, run before the exact search: they
/// stop at a limit of `options`, at the first that does not finish, or
/// once a plan meets the proven bound (then it is the answer).
pub(crate) fn weighted_plans(
    run: Run<'_>,
    template: &Stats,
    clock: Instant,
) -> Result<Weighted, PlanError> {
    let (mission, model, spec, options) = (run.mission, run.model, run.spec, run.options);
    let mut out = Weighted::default();
    let mut proven: Option<u128> = None;
    let mut team_bound: Option<u128> = None;
    for weight in WEIGHTS {
        let best = out.best.as_ref().map(|c| c.plan.objective);
        if best.is_some_and(|b| proven.is_some_and(|x| x >= b)) {
            break;
        }
        let mut weighted = Options {
            suboptimal: Some(weight),
            ..options.clone()
        };
        // A weighted search that stores many states competes with the
        // exact one for memory bandwidth without diving to a plan: each
        // gets a budget of states.
        weighted.limits.max_states = Some(
            options
                .limits
                .max_states
                .map_or(WEIGHTED_STATES, |m| m.min(WEIGHTED_STATES)),
        );
        if weighted.limits.reached(0, 0).is_some() {
            break;
        }
        let mut scratch = template.clone();
        // Infeasible, stopped or handed over: the exact search decides. A
        // candidate that fails verification is dropped and counted.
        let weighted_run = Run {
            options: &weighted,
            ..run
        };
        let found = match plan_astar(weighted_run, &mut scratch, &mut |_| {}) {
            Ok(found) => found,
            Err(PlanError::Unverified(_)) => {
                out.dropped += 1;
                break;
            }
            Err(e) => return Err(e),
        };
        let Some(Outcome::Found(p)) = found else {
            break;
        };
        // A product's bound holds for team runs only where the product is
        // exact (`TaskModel::exact`); elsewhere the bound at the start
        // (`engines::start_bound`), which holds for team runs.
        let lb = if model.exact {
            scratch.lower_bound.unwrap_or(0)
        } else {
            *team_bound.get_or_insert_with(|| start_bound(mission, model, spec).unwrap_or(0))
        };
        let bound = proven.map_or(lb, |x| x.max(lb));
        proven = Some(bound);
        if best.is_none_or(|b| p.objective < b) {
            out.improvements.push(Improvement {
                time_ms: clock.elapsed().as_secs_f64() * 1e3,
                objective: p.objective,
                lower_bound: bound,
                by: Planner::Weighted,
            });
            out.best = Some(Candidate {
                plan: p,
                bound,
                by: Planner::Weighted,
            });
        } else if let Some(c) = &mut out.best {
            c.bound = bound;
        }
    }
    Ok(out)
}

/// The routed plans and the weighted ones together: the better plan, the
/// better bound, and the improvements in order of time, each better than
/// the one before.
pub(crate) fn merge(
    routed: Option<Candidate>,
    weighted: Weighted,
    stats: &mut Stats,
) -> Option<Candidate> {
    stats.dropped_candidates += weighted.dropped;
    let mut all: Vec<Improvement> = stats
        .improvements
        .drain(..)
        .chain(weighted.improvements)
        .collect();
    all.sort_by(|a, b| a.time_ms.total_cmp(&b.time_ms));
    for mut i in all {
        // A bound proven earlier still holds: the list's bounds never go
        // down.
        match stats.improvements.last() {
            Some(l) if i.objective >= l.objective => continue,
            Some(l) => i.lower_bound = i.lower_bound.max(l.lower_bound).min(i.objective),
            None => {}
        }
        stats.improvements.push(i);
    }
    match (routed, weighted.best) {
        (None, w) => w,
        (r, None) => r,
        (Some(r), Some(w)) => {
            let bound = r.bound.max(w.bound);
            let (plan, by) = if w.plan.objective < r.plan.objective {
                (w.plan, w.by)
            } else {
                (r.plan, r.by)
            };
            Some(Candidate { plan, bound, by })
        }
    }
}

/// After the exact search under a time limit: when a limit stopped it, the
/// best plan so far stands in, with the best bound of all the runs; the
/// optimum closes the list of improvements.
pub(crate) fn after_exact(
    outcome: Outcome,
    best: Option<Candidate>,
    stats: &mut Stats,
    clock: Instant,
) -> Outcome {
    let outcome = match (outcome, best) {
        (
            Outcome::Limit {
                reason,
                plan,
                lower_bound,
            },
            Some(Candidate { plan: r, bound, .. }),
        ) => {
            let better = plan.as_ref().is_none_or(|p| r.objective < p.objective);
            Outcome::Limit {
                reason,
                plan: if better { Some(r) } else { plan },
                lower_bound: Some(lower_bound.map_or(bound, |b| b.max(bound))),
            }
        }
        // A plan the exact search found but could not prove (the team-run
        // search stopped below it): the first plans' bound holds for team
        // runs too, and a cheaper first plan stands in.
        (Outcome::Found(p), Some(c)) => {
            let lb = stats.lower_bound.unwrap_or(0).max(c.bound);
            let plan = if c.plan.objective < p.objective {
                c.plan
            } else {
                p
            };
            stats.lower_bound = Some(lb.min(plan.objective));
            Outcome::Found(plan)
        }
        (o, _) => o,
    };
    // The answer closes the list when it is better than the last entry: the
    // optimum, or the search's best lasso when a limit stopped it; with its
    // proven bound, never below one stated before.
    let last = match &outcome {
        Outcome::Found(p) => Some((p.objective, stats.lower_bound.unwrap_or(p.objective))),
        Outcome::Limit {
            plan: Some(p),
            lower_bound,
            ..
        } => Some((p.objective, lower_bound.unwrap_or(0))),
        _ => None,
    };
    // An answer better than every first plan is the exact search's.
    if let Some((objective, lower_bound)) = last {
        let before = stats
            .improvements
            .last()
            .map(|i| (i.objective, i.lower_bound));
        if before.is_none_or(|(o, _)| objective < o) {
            let lower_bound =
                before.map_or(lower_bound, |(_, b)| b.max(lower_bound).min(objective));
            stats.improvements.push(Improvement {
                time_ms: clock.elapsed().as_secs_f64() * 1e3,
                objective,
                lower_bound,
                by: Planner::Exact,
            });
        }
    }
    outcome
}

/// What routing is asked for: the mission (the task's own, or a held
/// count's placement), its model and team, the limits, the bound known
/// before the search, the check of its plans, the visits to tour, and the
/// large-neighbourhood search's share of the time.
struct Routing<'a> {
    mission: &'a Mission,
    model: &'a TaskModel,
    spec: &'a TeamSpec<'a>,
    limits: &'a Limits,
    hold_bound: Option<u128>,
    large: bool,
    history: Option<&'a Check>,
    visits: Option<&'a Visits>,
    lns_share: Option<u32>,
    guided: bool,
}

/// Verified plans from prioritised routing ([`crate::fleet::router`]), each
/// cheaper than the one before, given to `emit` as they come: resting on
/// the demands, then with robots shuttling between them, then the tours of
/// the visits; with the bound at the start.
fn routed_plans(
    routing: &Routing<'_>,
    emit: &mut dyn FnMut(Candidate, Instant),
) -> Result<(), PlanError> {
    let (mission, model, spec, limits) =
        (routing.mission, routing.model, routing.spec, routing.limits);
    let verified = |p: &Plan| crate::check::verify_plan(mission, routing.history, p, true).is_ok();
    // For goals held by a team past the explicit search, the assignment
    // bound (known already) stands for the bound at the start. Otherwise
    // the bound at the start comes after the first plans (its relaxation
    // may take long on large teams), which go out with the bound 0 until
    // then; where no plan comes, `settled` asks it whether one exists.
    // The robots in a named robot's way (`bounds::crowd`) cost a few
    // shortest paths: that bound goes out with the first plans.
    let known = match routing.hold_bound {
        Some(b) if routing.large => Some(b),
        _ => None,
    };
    let alpha = mission.objective.suffix_weight;
    let crowd = match routing.history {
        None => crate::bounds::crowd::crowd_bound(mission, model, spec, alpha),
        Some(_) => None,
    };
    let bound = known.unwrap_or(0).max(crowd.unwrap_or(0));
    let mut accept = |w: &Walk| verified(&w.plan(alpha));
    // Every verified plan goes out with its bound: the caller keeps the
    // cheapest and the best bound of all. The cheapest so far is kept to
    // go out again with the bound at the start.
    let settled = std::cell::Cell::new(false);
    let cheapest: std::cell::RefCell<Option<(Walk, Planner)>> = Default::default();
    let mut emit = |w: &Walk, bound: u128, by: Planner| {
        let plan = w.plan(alpha);
        settled.set(settled.get() || bound >= plan.objective);
        let mut c = cheapest.borrow_mut();
        if c.as_ref()
            .is_none_or(|(b, _)| plan.objective < b.plan(alpha).objective)
        {
            *c = Some((w.clone(), by));
        }
        drop(c);
        emit(Candidate { plan, bound, by }, w.at)
    };
    let mut router = Router::new(mission, spec, &model.automaton, &model.atoms, limits);
    if let Some(share) = routing.lns_share {
        router.set_lns_share(share);
    }
    // Each plan goes out as soon as it is verified (the first before the
    // large-neighbourhood search improves on it).
    let mut better_than = u128::MAX;
    router.park(&mut accept, &mut |w| {
        better_than = w.plan(alpha).objective;
        emit(w, bound, Planner::Routed);
    });
    // A robot shuttling between two demands may beat resting on all.
    let mut shuttled = better_than;
    crate::fleet::shuttle::shuttle(&router, better_than, &mut accept, &mut |w| {
        shuttled = shuttled.min(w.plan(alpha).objective);
        emit(w, bound, Planner::Shuttled)
    });
    // Or one robot going round two or three demands.
    crate::fleet::shuttle::tour(&router, shuttled, &mut accept, &mut |w| {
        emit(w, bound, Planner::Shuttled)
    });
    // A task of visits: robots walking tours through them (with their
    // bound, which holds for every team run of the task; not for a
    // revision's, whose history may have made some visits already).
    if let Some(visits) = routing.visits {
        if let Some(Toured::Plan(toured, tour_bound)) =
            strategy::plan_visits(mission, visits, limits)
        {
            let bound = match routing.history {
                None => bound.max(tour_bound),
                Some(_) => bound,
            };
            if verified(&toured.plan(alpha)) {
                emit(&toured, bound, Planner::Toured);
            }
        }
    }
    // Any task: the walks of the automaton's lassos, unless a plan met
    // its bound already.
    if routing.guided && !settled.get() {
        crate::fleet::guided::guided(&router, &model.automaton, &mut accept, &mut |w| {
            emit(w, bound, Planner::Guided)
        });
    }
    // The cheapest plan's cycle, entered by a way routed straight there.
    if !settled.get() {
        let best = cheapest.borrow().clone();
        if let Some((w, by)) = best {
            if let Some(short) = crate::fleet::shortcut::shortcut(&router, &w, &mut accept) {
                emit(&short, bound, by);
            }
        }
    }
    // The bound at the start, within the limits, for the cheapest plan.
    if known.is_none() {
        let start = crate::exact::engines::start_bound_within(mission, model, spec, Some(limits));
        let best = cheapest.borrow_mut().take();
        if let (Some(b), Some((w, by))) = (start, best) {
            emit(&w, b, by);
        }
    }
    Ok(())
}

/// A task of visits whose automaton could not be built (`why`): the plan
/// of robots walking tours through them ([`crate::visits::tours`]), verified, with
/// its bound; infeasible when a visit can never be made; a limit without a
/// plan when the tours find none (or a limit stops them).
pub(crate) fn toured(
    mission: &Mission,
    visits: &Visits,
    options: &Options,
    clock: Instant,
    why: &ltlteam_automata::TranslateError,
) -> (Outcome, Stats) {
    // The team's figures: robots the task names in blocks of their own.
    let mut named = vec![false; mission.robots.len()];
    let atoms = visits.forever.iter().chain(&visits.once);
    let met = visits.meetings.iter().flatten().chain(&visits.responses);
    let met = met.chain(visits.chains.iter().flatten());
    for a in atoms.chain(&visits.never).chain(&visits.held).chain(met) {
        if let crate::model::atoms::Who::Robot(i) = a.who {
            named[i] = true;
        }
    }
    let mut stats = Stats {
        engine: options.engine,
        ..Stats::of_team(&TeamSpec::new(mission, &[], &named))
    };
    let why = match why {
        ltlteam_automata::TranslateError::TooManyAtoms(n) => format!(
            "the task has {n} distinct atoms, more than the {} an automaton's letters hold",
            ltlteam_automata::MAX_ATOMS
        ),
        ltlteam_automata::TranslateError::TooManyEventualities(n) => format!(
            "the task has {n} parts to make true eventually, more than the 64 an automaton's marks track"
        ),
        _ => "the task's automaton would grow past the translator's budget".to_owned(),
    };
    let found = strategy::plan_visits(mission, visits, &options.limits);
    let rounds = !visits.meetings.is_empty() || !visits.chains.is_empty();
    let walks = if !rounds && visits.responses.is_empty() {
        "tours through the task's visits"
    } else {
        "rounds or tours through the task's meetings, sequences, responses and visits"
    };
    let finish = |mut stats: Stats, outcome: Outcome| {
        stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        (outcome, stats)
    };
    let no_plan = |reason: String| Outcome::Limit {
        reason,
        plan: None,
        lower_bound: None,
    };
    let (toured, bound) = match found {
        Some(Toured::Never(reason)) => {
            return finish(stats, Outcome::Infeasible(reason));
        }
        Some(Toured::Plan(toured, bound)) => (toured, bound),
        None => {
            let reason = match options.limits.reached(0, 0) {
                Some(limit) => format!("{limit} while the tours were planned ({why})"),
                None => format!(
                    "{why}, and the {walks} (read off the task without an automaton) found no way for the team"
                ),
            };
            return finish(stats, no_plan(reason));
        }
    };
    let p = toured.plan(mission.objective.suffix_weight);
    let check = crate::check::to_check(mission, &p);
    if let Err(e) = crate::check::verify::verify(mission, &check) {
        // Never given out; counted as a dropped candidate.
        stats.dropped_candidates += 1;
        let reason = format!("{why}, and the tours' plan did not pass the verifier ({e})");
        return finish(stats, no_plan(reason));
    }
    let bound = bound.min(p.objective);
    stats.improvements.push(Improvement {
        time_ms: toured.at.saturating_duration_since(clock).as_secs_f64() * 1e3,
        objective: p.objective,
        lower_bound: bound,
        by: Planner::Toured,
    });
    if bound >= p.objective {
        stats.lower_bound = Some(p.objective);
        return finish(stats, Outcome::Found(p));
    }
    let reason = format!(
        "{why}: the plan walks {walks}, read off the task without an automaton, and is not proven optimal"
    );
    let outcome = Outcome::Limit {
        reason,
        plan: Some(p),
        lower_bound: Some(bound),
    };
    finish(stats, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn candidate(objective: u128, bound: u128) -> Candidate {
        Candidate {
            plan: Plan {
                prefix: Vec::new(),
                suffix: Vec::new(),
                suffix_cycles: 1,
                prefix_cost: 0,
                suffix_cost: 0,
                objective,
            },
            bound,
            by: Planner::Routed,
        }
    }

    fn improvement(time_ms: f64, objective: u128) -> Improvement {
        Improvement {
            time_ms,
            objective,
            lower_bound: 0,
            by: Planner::Routed,
        }
    }

    #[test]
    fn merged_improvements_come_in_time_order_each_better() {
        let mut stats = Stats {
            improvements: vec![improvement(1.0, 30), improvement(5.0, 20)],
            ..Stats::default()
        };
        let weighted = Weighted {
            best: Some(candidate(15, 12)),
            improvements: vec![
                improvement(3.0, 25),
                improvement(4.0, 22),
                improvement(6.0, 15),
            ],
            dropped: 1,
        };
        let best = merge(Some(candidate(20, 10)), weighted, &mut stats).expect("a plan");
        // The better plan, the better bound.
        assert_eq!((best.plan.objective, best.bound), (15, 12));
        let seen: Vec<(f64, u128)> = stats
            .improvements
            .iter()
            .map(|i| (i.time_ms, i.objective))
            .collect();
        assert_eq!(
            seen,
            [(1.0, 30), (3.0, 25), (4.0, 22), (5.0, 20), (6.0, 15)]
        );
        assert_eq!(stats.dropped_candidates, 1);
    }

    #[test]
    fn after_a_limit_the_best_plan_and_bound_of_all_runs_stand() {
        let mut stats = Stats::default();
        let stopped = Outcome::Limit {
            reason: "the time limit".into(),
            plan: Some(candidate(40, 0).plan),
            lower_bound: Some(8),
        };
        let clock = Instant::now();
        let outcome = after_exact(stopped, Some(candidate(30, 11)), &mut stats, clock);
        let Outcome::Limit {
            plan: Some(p),
            lower_bound,
            ..
        } = outcome
        else {
            panic!("a limit with a plan");
        };
        assert_eq!((p.objective, lower_bound), (30, Some(11)));
        // The answer closes the list of improvements.
        assert_eq!(stats.improvements.last().map(|i| i.objective), Some(30));
    }
}
