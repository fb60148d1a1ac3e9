//! The strategy: the facts of a planning run, computed once, and the one
//! place where they choose the route.
//!
//! A run's route is decided here and nowhere else: whether the task is
//! planned without an automaton (its visits walked as tours or rounds),
//! whether first plans come before the exact search (routed, shuttled,
//! toured), whether weighted searches run beside it, which exact search
//! runs and what stands in when none holds the team, and whether the
//! team-run search follows. The planners below never call one another to
//! dispatch, and none reads the limits to decide what to do: a time limit
//! is a budget, and the route says how it is shared.

use crate::check::history::Check;
use crate::model::task::TaskModel;
use crate::outcome::{Engine, Options, MAX_TEAM};
use crate::visits::shape::{self, Kind, Visits};
use crate::visits::space::Toured;
use crate::{bounds, limits::Limits, visits};
use ltlteam_automata::TranslateError;
use ltlteam_env::Mission;
use std::sync::Arc;

/// The share (percent) of the time left that the large-neighbourhood
/// search takes for goals held by a large team.
const LNS_SHARE_HELD: u32 = 85;

/// The memory (bytes) the exact search of a large team takes where no
/// memory limit was asked for. Past the explicit search, the product's A*
/// rarely proves a plan and seldom betters the first plans after its first
/// seconds, while its states grow by gigabytes a minute (20 robots on the
/// warehouse: 3 GB in 60 s); the run ends with its best plan instead.
pub const LARGE_EXACT_MEMORY: u64 = 1536 << 20;

/// What a reason says of [`LARGE_EXACT_MEMORY`] after its figure.
pub const LARGE_EXACT_SHARE: &str = "the exact search's share for a team of more than 8 robots";
const _: () = assert!(
    MAX_TEAM == 8,
    "LARGE_EXACT_SHARE names the explicit search's team"
);

/// What is known of a run before its task is translated: the team, the
/// options, and the task's shape as visits (read once).
#[derive(Clone, Debug)]
pub struct Facts {
    /// Robots in the team.
    pub robots: usize,
    /// A team beyond the explicit search (more than [`MAX_TEAM`] robots).
    pub large: bool,
    /// A time limit was given.
    pub timed: bool,
    /// A limit was asked for: time, memory (`--memory-limit`, not the
    /// machine's share) or states (`--max-states`).
    pub limited: bool,
    /// An automaton was given for the task (`--automaton`).
    pub given_automaton: bool,
    /// The search asked for.
    pub engine: Engine,
    /// The weight asked for (`--suboptimal`), thousandths.
    pub suboptimal: Option<u64>,
    /// The task as visits, when it is a conjunction of them
    /// ([`shape::shape`]).
    pub visits: Option<Visits>,
}

impl Facts {
    /// The facts of planning `mission` with `options`.
    pub fn new(mission: &Mission, options: &Options) -> Facts {
        let robots = mission.robots.len();
        Facts {
            robots,
            large: robots > MAX_TEAM,
            timed: options.limits.deadline.is_some(),
            limited: options.limits.deadline.is_some()
                || options.limits.max_states.is_some()
                || options.limits.memory_asked(),
            given_automaton: options.automaton.is_some(),
            engine: options.engine,
            suboptimal: options.suboptimal,
            visits: shape::shape(mission),
        }
    }

    /// Whether first plans (routed, shuttled, toured) come before the
    /// exact search: under a limit asked for (a run it may stop has a
    /// plan to give), or for a large team.
    pub fn first_plans(&self) -> bool {
        self.limited || self.large
    }
}

/// What the pipeline prepares beside the task model: the bound and the
/// placement of goals held together, and the check of a revision's plans.
pub(crate) struct Prepared {
    /// The task's automaton and what its atoms mean.
    pub model: TaskModel,
    /// A lower bound (millionths) known before the search
    /// ([`bounds::hold_bound`]): a first plan that meets it ends the run.
    pub hold_bound: Option<u128>,
    /// The task with a held count's placement
    /// ([`bounds::hold_bound::placement_task`]): the router plans it as
    /// single goals.
    pub placement: Option<String>,
    /// A revision's check (the history and the changes before the plan);
    /// `None`: plans are checked against the mission alone.
    pub history: Option<Arc<Check>>,
}

impl Prepared {
    /// A task's own run: the bound and placement of its held goals,
    /// computed once for both.
    pub(crate) fn of_task(mission: &Mission, model: TaskModel) -> Prepared {
        let (hold_bound, placement) = bounds::hold_bound::prepared(mission);
        Prepared {
            model,
            hold_bound,
            placement,
            history: None,
        }
    }

    /// A revision's run (`mission`: the changed one, the team starting
    /// where it stands): the held goals' bound when the whole team
    /// remains, for `F G φ` holds of a run exactly when it holds of the
    /// run's tail, so the history makes none of it and the continuation
    /// still has to reach a placement (the rest of the task, which the
    /// history may have made, is left out of the bound as it is for a
    /// fresh plan); the placement only where first plans are made.
    pub(crate) fn of_revision(
        mission: &Mission,
        model: TaskModel,
        history: Arc<Check>,
        facts: &Facts,
        whole_team: bool,
    ) -> Prepared {
        let placement = if facts.first_plans() {
            bounds::hold_bound::placement_task(mission)
        } else {
            None
        };
        let hold_bound = if whole_team {
            bounds::hold_bound::hold_bound(mission)
        } else {
            None
        };
        Prepared {
            model,
            hold_bound,
            placement,
            history: Some(history),
        }
    }

    /// The check of this run's plans, when not the mission alone.
    pub(crate) fn history(&self) -> Option<&Check> {
        self.history.as_deref()
    }
}

/// The exact search of a route.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Exact {
    /// A* over the product; where it gives way (a suffix weight past its
    /// objectives, a product smaller than its nodes), the explicit search
    /// when `then_explicit`, else the first plans stand.
    AStar {
        /// Whether the explicit search may take over.
        then_explicit: bool,
    },
    /// The explicit product searched by Dijkstra (`--search dijkstra`).
    Explicit,
    /// No exact search holds the team as asked: the reason, given at once.
    Refused(String),
}

/// The route of one run, chosen by [`route`] from the facts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Route {
    /// First plans before the exact search (routed, shuttled, toured).
    pub first_plans: bool,
    /// A first plan of a large team that meets a bound known before the
    /// search ends the run, and so does a start bound that proves no plan
    /// exists.
    pub settle_first: bool,
    /// The tours (or rounds) of the task's visits among the first plans.
    pub tours_first: bool,
    /// The walks of the automaton's lassos among the first plans
    /// ([`crate::fleet::guided`]): for every task, after the shape
    /// planners.
    pub guided: bool,
    /// The share (percent) of the time left that the large-neighbourhood
    /// search takes after routing, when not the router's own.
    pub lns_share: Option<u32>,
    /// Weighted searches before the exact one.
    pub weighted: bool,
    /// The exact search.
    pub exact: Exact,
    /// The team-run search after the product's (where the product's
    /// optimum may be dearer than the team-run optimum).
    pub team_run: bool,
    /// The exact search's memory share (bytes) where no memory limit was
    /// asked for: [`LARGE_EXACT_MEMORY`] for a large team.
    pub exact_memory: Option<u64>,
}

/// Why a task is planned without an automaton before any is built: more
/// atoms or eventualities than an automaton holds, for a task of visits.
pub fn without_automaton(facts: &Facts) -> Option<TranslateError> {
    if facts.given_automaton {
        return None;
    }
    let v = facts.visits.as_ref()?;
    let parts = v.forever.len()
        + v.once.len()
        + v.meetings.len()
        + v.responses.len()
        + v.chains.iter().map(Vec::len).sum::<usize>();
    if v.relabelled_atoms > ltlteam_automata::MAX_ATOMS {
        Some(TranslateError::TooManyAtoms(v.atoms))
    } else if parts > 64 {
        Some(TranslateError::TooManyEventualities(parts))
    } else {
        None
    }
}

/// Whether a translation that failed with `why` leaves the task to the
/// visits' planners: a task of visits whose automaton is too large.
pub fn tours_after(facts: &Facts, why: &TranslateError) -> bool {
    !facts.given_automaton
        && facts.visits.is_some()
        && matches!(
            why,
            TranslateError::TooManyAtoms(_)
                | TranslateError::TooManyEventualities(_)
                | TranslateError::TooLarge
        )
}

/// The route of a run with a translated task.
pub(crate) fn route(facts: &Facts, prepared: &Prepared) -> Route {
    let exact = match (facts.engine, facts.large) {
        (Engine::Dijkstra, true) => Exact::Refused(format!(
            "the explicit search (--search dijkstra) holds teams of at most {MAX_TEAM} robots; the A* search (the default) holds more"
        )),
        (Engine::Dijkstra, false) => Exact::Explicit,
        (Engine::AStar, large) => Exact::AStar {
            then_explicit: !large,
        },
    };
    let tours_first = facts.visits.as_ref().is_some_and(tours_first);
    Route {
        first_plans: facts.first_plans(),
        settle_first: facts.large,
        tours_first,
        guided: facts.first_plans(),
        lns_share: (prepared.hold_bound.is_some() && facts.large).then_some(LNS_SHARE_HELD),
        weighted: facts.timed
            && facts.engine == Engine::AStar
            && facts.suboptimal.is_none_or(|w| w <= 1000),
        exact,
        team_run: !prepared.model.exact,
        exact_memory: facts.large.then_some(LARGE_EXACT_MEMORY),
    }
}

/// Whether the tours (or rounds) of a task's visits are among its first
/// plans: when it visits something again and again.
pub fn tours_first(v: &Visits) -> bool {
    !v.forever.is_empty() || !v.meetings.is_empty() || !v.responses.is_empty()
}

/// How a task of visits is planned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VisitsRoute {
    /// Responses `G (x -> F y)`: the task with every `y` as a visit, the
    /// bound that of the task without them.
    Responses,
    /// Meetings or sequences: rounds ([`visits::meetings`]).
    Rounds,
    /// Visits, once-visits, held goals: tours ([`visits::tours`]).
    Tours,
}

/// The route of a task of visits.
pub fn visits_route(v: &Visits) -> VisitsRoute {
    if !v.responses.is_empty() {
        VisitsRoute::Responses
    } else if !v.meetings.is_empty() || !v.chains.is_empty() {
        VisitsRoute::Rounds
    } else {
        VisitsRoute::Tours
    }
}

/// A plan for the visits `v` of `mission` by their route: `None` when a
/// walk finds no way or a limit stops it.
pub fn plan_visits(mission: &Mission, v: &Visits, limits: &Limits) -> Option<Toured> {
    match visits_route(v) {
        VisitsRoute::Tours => visits::tours::plan(mission, v, limits),
        VisitsRoute::Rounds => visits::meetings::plan(mission, v, limits),
        VisitsRoute::Responses => with_responses(mission, v, limits),
    }
}

/// A task with responses `G (x -> F y)`: any plan that visits every `y`
/// again and again holds them, and so does any plan that never makes an
/// `x` true; the plan is the cheaper of the task with the `y`s as visits
/// and (where every `x` is a place) the task with the `x`s never entered,
/// none when neither can be made (the task may still hold another way);
/// the bound is that of the task without the responses, which every team
/// run of the task also holds.
fn with_responses(mission: &Mission, v: &Visits, limits: &Limits) -> Option<Toured> {
    let mut strong = v.clone();
    strong.forever.append(&mut strong.responses);
    strong.names[Kind::Forever as usize].append(&mut strong.response_names);
    strong.triggers.clear();
    let visiting = match plan_visits(mission, &strong, limits) {
        Some(Toured::Plan(planned, _)) => Some(planned),
        _ => None,
    };
    let weak = Visits {
        responses: Vec::new(),
        response_names: Vec::new(),
        triggers: Vec::new(),
        ..v.clone()
    };
    let avoiding = avoid_triggers(mission, v, &weak, limits);
    let alpha = mission.objective.suffix_weight;
    let planned = match (visiting, avoiding) {
        (Some(a), Some(b)) => {
            if b.plan(alpha).objective < a.plan(alpha).objective {
                b
            } else {
                a
            }
        }
        (a, b) => a.or(b)?,
    };
    let asks = !weak.forever.is_empty() || !weak.once.is_empty() || !weak.held.is_empty();
    let bound = if asks || !weak.meetings.is_empty() {
        match plan_visits(mission, &weak, limits) {
            Some(Toured::Never(reason)) => return Some(Toured::Never(reason)),
            Some(Toured::Plan(_, bound)) => bound,
            None => 0,
        }
    } else {
        0
    };
    Some(Toured::Plan(planned, bound))
}

/// The plan of `weak` (the task without its responses) with every
/// response's trigger never entered, when every trigger is a place: the
/// team standing still where nothing else is asked.
fn avoid_triggers(
    mission: &Mission,
    v: &Visits,
    weak: &Visits,
    limits: &Limits,
) -> Option<crate::outcome::Walk> {
    let triggers: Option<Vec<_>> = v.triggers.iter().cloned().collect();
    let mut avoiding = weak.clone();
    avoiding.never.extend(triggers?);
    let asks = !weak.forever.is_empty() || !weak.once.is_empty() || !weak.held.is_empty();
    if asks || !weak.meetings.is_empty() || !weak.chains.is_empty() {
        return match plan_visits(mission, &avoiding, limits) {
            Some(Toured::Plan(planned, _)) => Some(planned),
            _ => None,
        };
    }
    // Nothing else asked: the team stays where it is, if no robot starts
    // on a trigger (the verifier has the last word on staying).
    let starts: Vec<u16> = mission.robots.iter().map(|r| r.start.0 as u16).collect();
    let on_trigger = avoiding.never.iter().any(|a| {
        starts
            .iter()
            .enumerate()
            .any(|(i, &r)| a.counts(mission, i) && a.regions.contains(&(r as usize)))
    });
    (!on_trigger).then(|| crate::outcome::Walk {
        configs: vec![starts.clone()],
        cycle: vec![starts],
        prefix_cost: 0,
        cycle_cost: 0,
        at: std::time::Instant::now(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;

    fn prepared(mission: &Mission) -> (Facts, Prepared) {
        let facts = Facts::new(mission, &Options::default());
        let model = task_model(mission, None).expect("a model");
        (facts, Prepared::of_task(mission, model))
    }

    /// A `k` × `k` grid, `n` robots in the first cells, the task `task`.
    fn grid(k: usize, n: usize, task: &str) -> Mission {
        let starts: Vec<(usize, usize)> = (0..n).map(|i| (i % k, i / k)).collect();
        crate::testing::grid((k, k), &starts, true, task, "1")
    }

    #[test]
    fn the_case_study_takes_the_exact_search_then_the_team_run_search() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/kloetzer-belta-2006.yaml"
        );
        let text = std::fs::read_to_string(path).expect("the case study");
        let mission = ltlteam_env::parse_mission(&text).expect("a mission");
        let (facts, prepared) = prepared(&mission);
        assert!(facts.visits.is_none() && without_automaton(&facts).is_none());
        let route = route(&facts, &prepared);
        assert_eq!(
            route,
            Route {
                first_plans: false,
                settle_first: false,
                tours_first: false,
                guided: false,
                lns_share: None,
                weighted: false,
                exact: Exact::AStar {
                    then_explicit: true
                },
                team_run: true,
                exact_memory: None,
            }
        );
        // Under a time limit, first plans and the weighted searches too;
        // the explicit search on request.
        let timed = Options {
            limits: crate::limits::Limits {
                deadline: Some(std::time::Instant::now()),
                ..Default::default()
            },
            ..Options::default()
        };
        let route = super::route(&Facts::new(&mission, &timed), &prepared);
        assert!(route.first_plans && route.weighted && !route.settle_first && route.guided);
        let explicit = Options {
            engine: Engine::Dijkstra,
            ..Options::default()
        };
        assert_eq!(
            super::route(&Facts::new(&mission, &explicit), &prepared).exact,
            Exact::Explicit
        );
    }

    #[test]
    fn a_labelled_fleet_is_routed_first_and_settles_on_its_bound() {
        let k = 12;
        let n = 20;
        let goals: Vec<String> = (0..n)
            .map(|i| format!("R{}@c{}_{}", i + 1, k - 1 - i % k, k - 1 - i / k))
            .collect();
        let mission = grid(k, n, &format!("F G ({})", goals.join(" & ")));
        let (facts, prepared) = prepared(&mission);
        assert!(facts.large && prepared.hold_bound.is_some());
        let route = route(&facts, &prepared);
        assert!(route.first_plans && route.settle_first);
        assert_eq!(route.lns_share, Some(LNS_SHARE_HELD));
        // The exact search keeps to its share of memory.
        assert_eq!(route.exact_memory, Some(LARGE_EXACT_MEMORY));
        assert_eq!(
            route.exact,
            Exact::AStar {
                then_explicit: false
            }
        );
        let explicit = Options {
            engine: Engine::Dijkstra,
            ..Options::default()
        };
        assert!(matches!(
            super::route(&Facts::new(&mission, &explicit), &prepared).exact,
            Exact::Refused(_)
        ));
    }

    #[test]
    fn responses_whose_triggers_can_be_avoided_cost_nothing() {
        // Nobody starts on a trigger: standing still holds every response,
        // cheaper than visiting the responses forever.
        let m = grid(6, 2, "G (c3_3 -> F c5_5) & G (c4_4 -> F c0_5)");
        let v = shape::shape(&m).expect("visits");
        assert_eq!(visits_route(&v), VisitsRoute::Responses);
        assert_eq!(v.triggers.len(), 2);
        let Some(Toured::Plan(w, bound)) = plan_visits(&m, &v, &Limits::default()) else {
            panic!("a plan");
        };
        assert_eq!((w.prefix_cost, w.cycle_cost, bound), (0, 0, 0));
        let p = w.plan(m.objective.suffix_weight);
        crate::check::verify_plan(&m, None, &p, true).expect("verified");
        // With a visit beside them, the triggers stay avoided where that
        // is cheaper, and the plan still verifies.
        let m = grid(6, 2, "G (c3_3 -> F c5_5) & G F c0_3");
        let v = shape::shape(&m).expect("visits");
        let Some(Toured::Plan(w, _)) = plan_visits(&m, &v, &Limits::default()) else {
            panic!("a plan");
        };
        let p = w.plan(m.objective.suffix_weight);
        crate::check::verify_plan(&m, None, &p, true).expect("verified");
    }

    #[test]
    fn visits_past_an_automaton_go_to_the_tours_and_shapes_to_their_planner() {
        let k = 12;
        let cells: Vec<String> = (0..70)
            .map(|i| format!("G F c{}_{}", i % k, i / k))
            .collect();
        let mission = grid(k, 10, &cells.join(" & "));
        let facts = Facts::new(&mission, &Options::default());
        assert!(matches!(
            without_automaton(&facts),
            Some(TranslateError::TooManyAtoms(70))
        ));
        let v = facts.visits.as_ref().expect("visits");
        assert_eq!(visits_route(v), VisitsRoute::Tours);
        // A given automaton is planned with, whatever the shape.
        let given = Facts {
            given_automaton: true,
            ..facts.clone()
        };
        assert!(without_automaton(&given).is_none());
        assert!(!tours_after(&given, &TranslateError::TooLarge));
        let shape_of = |task: &str| visits_route(&shape::shape(&grid(4, 2, task)).expect("visits"));
        assert_eq!(
            shape_of("G F (c0_0 & c3_3) & G F c1_1"),
            VisitsRoute::Rounds
        );
        assert_eq!(shape_of("F (c0_0 & F c3_3)"), VisitsRoute::Rounds);
        assert_eq!(
            shape_of("G (c0_0 -> F c3_3) & G F (c1_1 & c2_2)"),
            VisitsRoute::Responses
        );
        assert_eq!(shape_of("G F c0_0 & F c3_3 & G !c2_2"), VisitsRoute::Tours);
    }
}
