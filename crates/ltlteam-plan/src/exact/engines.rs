//! The searches as the pipeline runs them: A* with its bounds, the explicit
//! (Dijkstra) search, and the lifting and verification of what they find,
//! shared by the exact search and the anytime searches.

use crate::bounds::heuristic;
use crate::check::history::Check;
use crate::exact::astar;
use crate::exact::explicit;
use crate::exact::infeasible;
use crate::exact::lift;
use crate::exact::teamrun;
use crate::limits;
use crate::model::quotient::Team;
use crate::model::task::TaskModel;
use crate::model::team::{self, Config, TeamSpec};
use crate::outcome::{Options, Outcome, Plan, PlanError, Stats, MAX_TEAM};
use ltlteam_env::{LassoMode, Mission, RegionId};

/// One planning run as the engines see it: the mission, its task model and
/// team, and the options.
#[derive(Clone, Copy)]
pub(crate) struct Run<'a> {
    pub mission: &'a Mission,
    pub model: &'a TaskModel,
    pub spec: &'a TeamSpec<'a>,
    pub options: &'a Options,
    /// A revision's check, when plans are not checked against the mission
    /// alone.
    pub history: Option<&'a Check>,
    /// Whether the exact A* search hands over to the explicit search once
    /// it stores more states than the whole product holds (the route's
    /// choice: where the explicit search holds the team).
    pub then_explicit: bool,
}

/// The A* bound at the start: no lasso costs less (millionths). For large
/// teams (beyond the explicit search), demand sets are split exactly up to
/// 12 atoms.
pub(crate) fn start_bound(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
) -> Option<u128> {
    start_bound_within(mission, model, spec, None)
}

/// [`start_bound`], stopping with `limits` when given: 0 when one is
/// reached before the bound is known.
pub(crate) fn start_bound_within(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    limits: Option<&limits::Limits>,
) -> Option<u128> {
    let ba = &model.automaton;
    let alpha = mission.objective.suffix_weight;
    let best = relaxed_bound(mission, model, spec, limits, alpha)?;
    // A cycle that must switch atoms makes moves every round
    // (`bounds::toggles`), which the relaxation (robots resting on a
    // cycle's atoms for free) may miss. (Not added to the relaxation's
    // bound: a robot walking between the atoms makes both at once.)
    // With the walks to the switched atoms (`toggles::lasso_bound`), and
    // the demands before the cycle met before those of the cycle
    // (`staged`, small teams).
    let toggled = crate::bounds::toggles::lasso_bound(mission, ba, &model.atoms, alpha);
    let staged = crate::bounds::staged::staged_bound(mission, model, spec, alpha).unwrap_or(0);
    // And the robots in the way of a named robot's demanded walk
    // (`crowd`).
    let crowd = crate::bounds::crowd::crowd_bound(mission, model, spec, alpha).unwrap_or(0);
    Some(best.max(toggled).max(staged).max(crowd))
}

/// The relaxation's bound at the start under the suffix weight `alpha`:
/// robots walk independently; its terms (the
/// demands of the automaton's lassos split among the robots, closed tours
/// through a cycle's atoms) hold for every team run, not only for the
/// product's lassos, so it bounds the team-run objective too.
fn relaxed_bound(
    mission: &Mission,
    model: &TaskModel,
    spec: &TeamSpec<'_>,
    limits: Option<&limits::Limits>,
    alpha: u64,
) -> Option<u128> {
    let ba = &model.automaton;
    let mut h = heuristic::Heuristic::new(spec, ba, &model.atom_regions, alpha);
    if let Some(l) = limits {
        h.set_limits(l.clone());
    }
    if mission.robots.len() > MAX_TEAM {
        h.set_exhaustive();
    }
    let start = spec.start(mission);
    let letter = spec.letter_of(&start);
    let mut at_start = h.at(&start);
    let mut best: Option<u128> = None;
    for b in ba.targets(ba.initial, letter) {
        if let Some((bound, _)) = at_start.prefix(b) {
            best = Some(best.map_or(bound as u128, |x| x.min(bound as u128)));
        }
    }
    best
}

pub(crate) fn plan_astar(
    run: Run<'_>,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Option<Outcome>, PlanError> {
    let (mission, model, spec, options) = (run.mission, run.model, run.spec, run.options);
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
    // Only the exact search switches, and only where the route has the
    // explicit search behind it; the bound keeps the result the same.
    let budget = (weight == 1000 && run.then_explicit).then(|| {
        let occupiable = heuristic::allowed_regions(ba, spec);
        let (configs, _) = team::layout_counts_within(spec, &occupiable);
        let product = configs.saturating_mul(ba.state_count().max(1) as u128);
        usize::try_from(product).unwrap_or(usize::MAX)
    });
    let start = spec.start(mission);
    let config = astar::SearchConfig {
        heuristic,
        goal,
        budget,
        min_words: astar::SearchConfig::NARROWEST,
        start: &start,
    };
    let Some((searched, searched_run)) =
        astar::search(env, ba, spec, config, &options.limits, progress)
    else {
        return Ok(None);
    };
    let figures = searched_run.figures;
    stats.product_states = figures.stored;
    stats.expanded = figures.expanded;
    stats.partial_nodes = figures.partial;
    stats.bytes = figures.bytes;
    stats.bytes_per_state = searched_run.bytes_per_state;
    Ok(Some(match searched {
        astar::Searched::Found(lasso, bound) => {
            let plan = lift_and_verify(
                run,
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
                    run,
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

pub(crate) fn plan_dijkstra(
    run: Run<'_>,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Outcome, PlanError> {
    let (mission, model, spec, options) = (run.mission, run.model, run.spec, run.options);
    let n = mission.robots.len();
    let mut team = Team::new(spec);
    let ba = &model.automaton;
    let start = Config::pack(&spec.start(mission));
    let product = match explicit::explore(&mut team, ba, start, &options.limits, progress) {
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
    stats.bytes = explicit::bytes_estimate(
        product.states.len(),
        product.succ.iter().map(Vec::len).sum(),
    );
    stats.bytes_per_state = explicit::BYTES_PER_STATE;
    let alpha = mission.objective.suffix_weight;
    let (lasso, stopped) = match explicit::best_lasso(
        &product,
        ba,
        alpha,
        mission.objective.lasso,
        &options.limits,
        progress,
    ) {
        explicit::Found::Optimal(l) => (l, None),
        explicit::Found::Stopped(l, bound, reason) => (l, Some((bound, reason))),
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
        run,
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

pub(crate) fn lift_and_verify(
    run: Run<'_>,
    prefix: &[Vec<u16>],
    cycle: &[Vec<u16>],
    prefix_cost: u64,
    cycle_cost: u64,
) -> Result<Plan, PlanError> {
    let (mission, spec, history) = (run.mission, run.spec, run.history);
    // The same word as cheaply as its shape allows (`teamrun::normalize`);
    // the stated costs stay upper bounds, and the verifier's replay below
    // gives the plan its costs. With `lasso: accepting` the cut is the
    // automaton's, as the search found it: the lasso stays as it is.
    let (mut prefix, mut cycle) = (prefix.to_vec(), cycle.to_vec());
    if mission.objective.lasso == LassoMode::Free {
        teamrun::normalize(&mut prefix, &mut cycle);
    }
    let (prefix, cycle) = (&prefix[..], &cycle[..]);
    let starts: Vec<u16> = mission.robots.iter().map(|r| r.start.0 as u16).collect();
    let lifted = lift::lift(spec, &starts, prefix, cycle).ok_or_else(|| {
        PlanError::Unverified("the quotient run could not be lifted to the robots".into())
    })?;
    let to_ids = |cs: &[Vec<u16>]| -> Vec<Vec<RegionId>> {
        cs.iter()
            .map(|c| c.iter().map(|&r| RegionId(r as u32)).collect())
            .collect()
    };
    let objective = Plan::objective_of(prefix_cost, cycle_cost, mission.objective.suffix_weight);
    let mut plan = Plan {
        prefix: to_ids(&lifted.prefix),
        suffix: to_ids(&lifted.suffix),
        suffix_cycles: lifted.suffix_cycles,
        prefix_cost,
        suffix_cost: cycle_cost,
        objective,
    };
    // The verifier recomputes the costs. A weighted (bounded-suboptimal)
    // search may state more than its path costs (a node reached again more
    // cheaply keeps its descendants' older costs): the plan is then cheaper
    // than stated, and its replayed costs are the plan's. A plan dearer
    // than the search stated is a bug.
    let replayed = crate::check::verify_plan(mission, history, &plan, false)
        .map_err(|e| PlanError::Unverified(e.0))?;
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

/// The work the team-run search may do to improve or prove a product plan:
/// stored nodes, at least this many.
const TEAM_RUN_BUDGET: usize = 200_000;
/// And at most this many.
const TEAM_RUN_MAX: usize = 2_000_000;

/// The team-run search ([`teamrun`], A* with the team-run bounds) for a
/// run cheaper than `upper`; `None` where it does not apply (teams past
/// the explicit search, automata past its relations).
fn team_search(
    run: Run<'_>,
    upper: Option<u128>,
    budget: usize,
    progress: &mut dyn FnMut(limits::Progress),
) -> Option<teamrun::Searched> {
    let (mission, model, spec, options) = (run.mission, run.model, run.spec, run.options);
    let ba = &model.automaton;
    let alpha = mission.objective.suffix_weight;
    if spec.n() > MAX_TEAM || ba.states.len() > teamrun::MAX_STATES || alpha > 1_000_000 {
        return None;
    }
    let mut team = Team::new(spec);
    let start = Config::pack(&spec.start(mission));
    let mut heuristic = heuristic::Heuristic::new(spec, ba, &model.atom_regions, alpha);
    let settings = teamrun::Settings {
        alpha,
        budget,
        heuristic: Some(&mut heuristic),
        upper,
    };
    Some(teamrun::search(
        &mut team,
        ba,
        start,
        settings,
        &options.limits,
        progress,
    ))
}

/// The team-run optimum where the product's may be dearer: the product
/// with an automaton that counts a cycle's passes (any but those of
/// [`crate::model::marks`] and one-state automata) is searched again as team
/// lassos ([`teamrun`]), within a budget. A cheaper lasso replaces the
/// product's plan; otherwise the team-run search's bound is the plan's
/// (the product's is no bound on team runs), so `optimal` holds only when
/// it is proven.
pub(crate) fn team_run(
    run: Run<'_>,
    stats: &mut Stats,
    progress: &mut dyn FnMut(limits::Progress),
    outcome: Outcome,
) -> Result<Outcome, PlanError> {
    let (mission, model, spec) = (run.mission, run.model, run.spec);
    let best = match &outcome {
        Outcome::Infeasible(_) => return Ok(outcome),
        Outcome::Found(p) => Some(p.objective),
        Outcome::Limit { plan, .. } => plan.as_ref().map(|p| p.objective),
    };
    let ba = &model.automaton;
    // Where the prefix layer alone (configurations × automaton states)
    // would crowd the budget, a search without a known run to beat could
    // not finish: it is not run.
    let fits = best.is_some()
        || stats
            .quotient_states
            .saturating_mul(ba.states.len() as u128)
            <= (TEAM_RUN_MAX / 8) as u128;
    let searched = if fits {
        let budget = TEAM_RUN_BUDGET
            .max(stats.product_states.saturating_mul(8))
            .min(TEAM_RUN_MAX);
        team_search(run, best, budget, progress)
    } else {
        None
    };
    let searched = searched.unwrap_or_else(|| {
        teamrun::Searched::Stopped(start_bound(mission, model, spec).unwrap_or(0), None)
    });
    Ok(match searched {
        teamrun::Searched::Found(l, objective) => {
            let n = spec.n();
            let sets =
                |cs: &[Config]| -> Vec<Vec<u16>> { cs.iter().map(|x| x.regions(n)).collect() };
            match best {
                Some(b) if b <= objective => {
                    stats.lower_bound = Some(b);
                    match outcome {
                        Outcome::Limit { plan: Some(p), .. } => Outcome::Found(p),
                        other => other,
                    }
                }
                _ => {
                    let plan = lift_and_verify(
                        run,
                        &sets(&l.prefix),
                        &sets(&l.cycle),
                        l.prefix_cost,
                        l.cycle_cost,
                    )?;
                    stats.lower_bound = Some(plan.objective.min(objective));
                    Outcome::Found(plan)
                }
            }
        }
        // The product found a lasso, so some team lasso exists: the
        // search cannot say infeasible; keep the product's outcome.
        teamrun::Searched::Infeasible => outcome,
        // Nothing cheaper than the product's plan: it is optimal.
        teamrun::Searched::NoneCheaper => match outcome {
            Outcome::Found(p) => {
                stats.lower_bound = Some(p.objective);
                Outcome::Found(p)
            }
            Outcome::Limit { plan: Some(p), .. } => {
                stats.lower_bound = Some(p.objective);
                Outcome::Found(p)
            }
            other => other,
        },
        teamrun::Searched::Stopped(bound, reason) => match (outcome, reason) {
            (Outcome::Found(p), None) => {
                stats.lower_bound = Some(bound.min(p.objective));
                Outcome::Found(p)
            }
            (Outcome::Found(p), Some(reason)) => Outcome::Limit {
                reason,
                lower_bound: Some(bound.min(p.objective)),
                plan: Some(p),
            },
            (Outcome::Limit { reason, plan, .. }, _) => Outcome::Limit {
                lower_bound: Some(plan.as_ref().map_or(bound, |p| bound.min(p.objective))),
                reason,
                plan,
            },
            (other, _) => other,
        },
    })
}
