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

use crate::engines::{plan_astar, start_bound, Run};
use crate::limits::Progress;
use crate::outcome::{Engine, Improvement, Options, Outcome, Plan, PlanError, Stats};
use crate::task::TaskModel;
use crate::team::TeamSpec;
use ltlteam_env::{Mission, RegionId};
use std::time::Instant;

/// States each weighted search may store.
const WEIGHTED_STATES: usize = 20_000;

/// Weights (thousandths) of the searches between the first plan and the
/// exact one.
const WEIGHTS: [u64; 4] = [3000, 2000, 1500, 1200];

fn record(
    stats: &mut Stats,
    clock: Instant,
    progress: &mut dyn FnMut(Progress),
    p: &Plan,
    bound: u128,
    at: Instant,
) {
    stats.improvements.push(Improvement {
        time_ms: at.saturating_duration_since(clock).as_secs_f64() * 1e3,
        objective: p.objective,
        lower_bound: bound,
    });
    progress(Progress {
        states: stats.product_states,
        bytes: stats.bytes,
        best: Some(p.objective),
        bound: Some(bound),
    });
}

/// For a large team, before the exact search: the routed plan when it
/// meets the bound (proven optimal), infeasible when the bound at the start
/// proves it, or `None`: the exact search goes on.
pub(crate) fn settled(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    best: &Option<(Plan, u128)>,
    stats: &mut Stats,
) -> Option<Outcome> {
    if best.is_none() {
        if let Some(reason) = crate::infeasible::never_holding(mission, model) {
            return Some(Outcome::Infeasible(reason));
        }
    }
    match best {
        Some((p, bound)) if *bound >= p.objective => {
            stats.lower_bound = Some(p.objective);
            Some(Outcome::Found(p.clone()))
        }
        Some(_) => None,
        None => start_bound(mission, model, spec).is_none().then(|| {
            Outcome::Infeasible(
                "no plan exists from this start: even robots moving independently along shortest paths, through the regions the task tolerates, cannot satisfy the task".into(),
            )
        }),
    }
}

/// Before the exact search (under a time limit, or for a large team): the
/// routed plans. The best plan so far and the best proven bound.
pub(crate) fn first_plans(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    stats: &mut Stats,
    clock: Instant,
    limits: &crate::limits::Limits,
    progress: &mut dyn FnMut(Progress),
) -> Result<Option<(Plan, u128)>, PlanError> {
    let mut best: Option<(Plan, u128)> = None;
    // A count held: the router plans the assignment's placement as single
    // goals (a stronger task, whose goals are the assignment's), and the
    // plan is checked against the task; the count itself only when that
    // gives nothing.
    let placement = match &model.placement {
        Some(task) => task.clone(),
        None => crate::hold_bound::placement_task(mission),
    };
    if let Some(task) = placement {
        let mut placed = mission.clone();
        placed.task = task;
        if let Ok(mut model2) = crate::task::task_model(&placed, None) {
            // The placement is a stronger task: the count's bound holds
            // for it.
            model2.hold_bound = model.hold_bound;
            let spec2 = model2.team(&placed);
            let bound = match model.hold_bound {
                Some(b) if spec.n() > crate::MAX_TEAM => b,
                _ => start_bound(mission, model, spec).unwrap_or(0),
            };
            let mut emit = |p: Plan, _: u128, at: Instant| {
                let better = best.as_ref().is_none_or(|(b, _)| p.objective < b.objective);
                if better && crate::engines::verify_plan(mission, model, &p, true).is_ok() {
                    record(stats, clock, progress, &p, bound, at);
                    best = Some((p, bound));
                }
            };
            let _ = routed_plans(&placed, &model2, &spec2, limits, &mut emit);
        }
    }
    if best.is_none() {
        routed_plans(mission, model, spec, limits, &mut |p, bound, at| {
            record(stats, clock, progress, &p, bound, at);
            best = Some((p, bound));
        })?;
    }
    Ok(best)
}

/// Whether weighted searches run beside the exact one: under a time limit,
/// with the A* search, when no weight was asked for.
pub(crate) fn weighted_wanted(options: &Options) -> bool {
    options.limits.deadline.is_some()
        && options.engine == Engine::AStar
        && options.suboptimal.is_none_or(|w| w <= 1000)
}

/// What the weighted searches found.
#[derive(Default)]
pub(crate) struct Weighted {
    /// The best plan and the best proven bound.
    pub best: Option<(Plan, u128)>,
    /// Each better plan, when.
    pub improvements: Vec<Improvement>,
    /// Candidates that failed verification.
    pub dropped: usize,
}

/// Bounded-suboptimal searches with decreasing weights, each a fresh
/// search, run on a thread of their own beside the exact search (so a
/// generous time limit never makes the exact answer come later): they stop
/// at the deadline, when the cancel flag of `options` is set (the caller
/// sets it once the exact search has answered), or at the first that does
/// not finish. `options` carries their share of the memory limit.
pub(crate) fn weighted_plans(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    options: &Options,
    template: &Stats,
    clock: Instant,
) -> Result<Weighted, PlanError> {
    let mut out = Weighted::default();
    let mut proven: Option<u128> = None;
    let mut team_bound: Option<u128> = None;
    for weight in WEIGHTS {
        let best = out.best.as_ref().map(|(p, _)| p.objective);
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
        let run = Run {
            mission,
            model,
            spec,
            options: &weighted,
        };
        let found = match plan_astar(run, &mut scratch, &mut |_| {}) {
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
            });
            out.best = Some((p, bound));
        } else if let Some((_, b)) = &mut out.best {
            *b = bound;
        }
    }
    Ok(out)
}

/// The routed plans and the weighted ones together: the better plan, the
/// better bound, and the improvements in order of time, each better than
/// the one before.
pub(crate) fn merge(
    routed: Option<(Plan, u128)>,
    weighted: Weighted,
    stats: &mut Stats,
) -> Option<(Plan, u128)> {
    stats.dropped_candidates += weighted.dropped;
    let mut all: Vec<Improvement> = stats
        .improvements
        .drain(..)
        .chain(weighted.improvements)
        .collect();
    all.sort_by(|a, b| a.time_ms.total_cmp(&b.time_ms));
    for i in all {
        if stats
            .improvements
            .last()
            .is_none_or(|l| i.objective < l.objective)
        {
            stats.improvements.push(i);
        }
    }
    match (routed, weighted.best) {
        (None, w) => w,
        (r, None) => r,
        (Some((r, rb)), Some((w, wb))) => {
            let bound = rb.max(wb);
            Some((if w.objective < r.objective { w } else { r }, bound))
        }
    }
}

/// After the exact search under a time limit: when a limit stopped it, the
/// best plan so far stands in, with the best bound of all the runs; the
/// optimum closes the list of improvements.
pub(crate) fn after_exact(
    outcome: Outcome,
    best: Option<(Plan, u128)>,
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
            Some((r, bound)),
        ) => {
            let better = plan.as_ref().is_none_or(|p| r.objective < p.objective);
            Outcome::Limit {
                reason,
                plan: if better { Some(r) } else { plan },
                lower_bound: Some(lower_bound.map_or(bound, |b| b.max(bound))),
            }
        }
        (o, _) => o,
    };
    // The answer closes the list when it is better than the last entry: the
    // optimum, or the search's best lasso when a limit stopped it.
    let last = match &outcome {
        Outcome::Found(p) => Some((p.objective, p.objective)),
        Outcome::Limit {
            plan: Some(p),
            lower_bound,
            ..
        } => Some((p.objective, lower_bound.unwrap_or(0))),
        _ => None,
    };
    if let Some((objective, lower_bound)) = last {
        if stats
            .improvements
            .last()
            .is_none_or(|i| objective < i.objective)
        {
            stats.improvements.push(Improvement {
                time_ms: clock.elapsed().as_secs_f64() * 1e3,
                objective,
                lower_bound,
            });
        }
    }
    outcome
}

/// The share (percent) of the time left that the large-neighbourhood
/// search takes for goals held by a large team.
const LNS_SHARE_HELD: u32 = 85;

/// Verified plans from prioritised routing ([`crate::routing`]), each
/// cheaper than the one before, given to `emit` as they come: resting on
/// the demands, then with robots shuttling between them; with the bound
/// at the start.
fn routed_plans(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    limits: &crate::limits::Limits,
    emit: &mut dyn FnMut(Plan, u128, Instant),
) -> Result<(), PlanError> {
    // For goals held by a team past the explicit search, the assignment
    // bound (known already) stands for the bound at the start, whose
    // distance fields would delay the first plan; where no plan comes,
    // `settled` asks the bound at the start whether one exists.
    let bound = match model.hold_bound {
        Some(b) if spec.n() > crate::MAX_TEAM => b,
        _ => match start_bound(mission, model, spec) {
            Some(b) => b,
            None => return Ok(()),
        },
    };
    let to_plan = |r: &crate::routing::Routed| -> Plan {
        let last = r.configs.len() - 1;
        Plan {
            prefix: ids(&r.configs[..last]),
            suffix: ids(&r.configs[last..]),
            suffix_cycles: 1,
            prefix_cost: r.cost,
            suffix_cost: 0,
            objective: Plan::objective_of(r.cost, 0, mission.objective.suffix_weight),
        }
    };
    let mut accept = |r: &crate::routing::Routed| {
        crate::engines::verify_plan(mission, model, &to_plan(r), true).is_ok()
    };
    // Only plans cheaper than the last shown go out.
    let mut shown = u128::MAX;
    let mut emit = |p: Plan, bound: u128, at: Instant| {
        if p.objective < shown {
            shown = p.objective;
            emit(p, bound, at);
        }
    };
    let mut router =
        crate::routing::Router::new(mission, spec, &model.automaton, &model.atoms, limits);
    // Goals held by a team past the explicit search: the routed plan is
    // the answer (no search after routing improves it), so the
    // large-neighbourhood search takes most of the time.
    if model.hold_bound.is_some() && spec.n() > crate::MAX_TEAM {
        router.set_lns_share(LNS_SHARE_HELD);
    }
    // Each plan goes out as soon as it is verified (the first before the
    // large-neighbourhood search improves on it).
    let mut better_than = u128::MAX;
    router.park(&mut accept, &mut |r, at| {
        let p = to_plan(r);
        better_than = p.objective;
        emit(p, bound, at);
    });
    // A robot shuttling between two demands may beat resting on all.
    let shuttle_plan = |r: &crate::routing::Shuttled| shuttled_plan(mission, r);
    let mut accept = |r: &crate::routing::Shuttled| {
        crate::engines::verify_plan(mission, model, &shuttle_plan(r), true).is_ok()
    };
    crate::routing::shuttle(&router, better_than, &mut accept, &mut |r| {
        emit(shuttle_plan(r), bound, r.at)
    });
    // A task of visits: robots walking tours through them (with their
    // bound, which holds for every team run of the task; not for a
    // revision's, whose history may have made some visits already).
    if let Some(visits) = crate::tours::shape(mission)
        .filter(|v| !v.forever.is_empty() || !v.meetings.is_empty() || !v.responses.is_empty())
    {
        if let Some(crate::tours::Toured::Plan(toured, tour_bound)) =
            crate::tours::plan(mission, &visits, limits)
        {
            let p = shuttle_plan(&toured);
            let bound = match model.revision {
                None => bound.max(tour_bound),
                Some(_) => bound,
            };
            if crate::engines::verify_plan(mission, model, &p, true).is_ok() {
                emit(p, bound, toured.at);
            }
        }
    }
    Ok(())
}

/// The plan of a routed cycle.
pub(crate) fn shuttled_plan(mission: &Mission, r: &crate::routing::Shuttled) -> Plan {
    let last = r.configs.len() - 1;
    Plan {
        prefix: ids(&r.configs[..last]),
        suffix: ids(&r.cycle),
        suffix_cycles: 1,
        prefix_cost: r.prefix_cost,
        suffix_cost: r.cycle_cost,
        objective: Plan::objective_of(r.prefix_cost, r.cycle_cost, mission.objective.suffix_weight),
    }
}

/// A task of visits whose automaton could not be built (`why`): the plan
/// of robots walking tours through them ([`crate::tours`]), verified, with
/// its bound; infeasible when a visit can never be made; a limit without a
/// plan when the tours find none (or a limit stops them).
pub(crate) fn toured(
    mission: &Mission,
    visits: &crate::tours::Visits,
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
        if let crate::atoms::Who::Robot(i) = a.who {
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
    let found = crate::tours::plan(mission, visits, &options.limits);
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
        Some(crate::tours::Toured::Never(reason)) => {
            return finish(stats, Outcome::Infeasible(reason));
        }
        Some(crate::tours::Toured::Plan(toured, bound)) => (toured, bound),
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
    let p = shuttled_plan(mission, &toured);
    let check = crate::engines::to_check(mission, &p);
    if let Err(e) = crate::verify::verify(mission, &check) {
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

fn ids(cs: &[Vec<u16>]) -> Vec<Vec<RegionId>> {
    cs.iter()
        .map(|c| c.iter().map(|&x| RegionId(x as u32)).collect())
        .collect()
}
