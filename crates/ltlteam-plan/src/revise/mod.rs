//! Revising a plan while the team runs: the team has gone through a
//! history of configurations and stands in its current one; regions or
//! passages are closed, robots are lost or displaced, or a new task is
//! given. The continuation is planned by the ordinary pipeline on a
//! changed mission and a task model that starts where the history left
//! the automaton:
//!
//! - closed passages leave the map; a blocked region nobody stands in
//!   leaves every class's regions; one a robot stands in keeps its place
//!   for that first configuration, and every later letter must deny it
//!   (the automaton's labels, after a fresh initial state, carry `!q`);
//! - a lost robot leaves the team: its region is closed to the others,
//!   and the atoms it makes true or helps count become constants or lower
//!   counts in the automaton's labels;
//! - the automaton restarts from the set of states the history leads to
//!   (a fresh initial state with their transitions); for the surveillance
//!   tasks of [`crate::model::marks`], whose residual after any unbroken history
//!   is the task itself, it stays as it is, and exact.
//!
//! Every plan is checked by the verifier on the whole run: the history,
//! then the plan, each step under the changes made by then
//! ([`crate::check::verify::RevisionToCheck`]).

pub(crate) mod repair;

use crate::check::history::Check;
use crate::check::verify::{ChangeKind, ChangeToCheck};
use crate::limits;
use crate::model::atoms::{self, Who};
use crate::model::task::{task_model, TaskModel};
use crate::outcome::{Options, Outcome, Plan, PlanError, Stats};
use crate::pipeline;
use crate::strategy::{self, Facts};
use ltlteam_automata::{Buchi, Cube, Edge, State, StateId};
use ltlteam_env::{LassoMode, Mission, RegionId};
use std::sync::Arc;
use std::time::Instant;

/// A change to the mission, by ID.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Change {
    /// Nobody may enter or stay in the region any more.
    Block(RegionId),
    /// The passage between two regions is closed both ways.
    BlockEdge(RegionId, RegionId),
    /// The robot (an index into the mission's robots) stops for good.
    Lose(usize),
    /// The robot is in this region, not where the plan says.
    AtRegion(usize, RegionId),
    /// A new task, which the history does not count for.
    Task(String),
}

/// A change and the configuration of the team's run it holds from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dated {
    /// The configuration (counted from the start of the history).
    pub at: usize,
    /// The change.
    pub change: Change,
}

/// What a revision starts from.
#[derive(Clone, Debug)]
pub struct Revision<'m> {
    /// The mission as written.
    pub mission: &'m Mission,
    /// The configurations the team went through, the first the robots'
    /// start (robot order), as runs (a cycle run many times over is one
    /// run).
    pub history: ltlteam_env::Runs<Vec<RegionId>>,
    /// Where the team stands now (robot order), displaced robots in
    /// their new regions: the first configuration of the new plan.
    pub current: Vec<RegionId>,
    /// Every change, earlier revisions' included, dated.
    pub changes: Vec<Dated>,
}

/// How a revision was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The old plan kept or rejoined by a detour (`--repair`).
    Repair,
    /// Planned afresh from the team's state.
    Replan,
}

impl Method {
    /// The name in plan documents.
    pub fn name(self) -> &'static str {
        match self {
            Method::Repair => "repair",
            Method::Replan => "replan",
        }
    }
}

/// The changes in force now.
struct InForce {
    blocked: Vec<bool>,
    closed: Vec<(RegionId, RegionId)>,
    lost: Vec<bool>,
    task: Option<(usize, String)>,
}

impl Revision<'_> {
    fn in_force(&self) -> InForce {
        let m = self.mission;
        let mut f = InForce {
            blocked: vec![false; m.environment.regions.len()],
            closed: Vec::new(),
            lost: vec![false; m.robots.len()],
            task: None,
        };
        for d in &self.changes {
            match &d.change {
                Change::Block(q) => f.blocked[q.index()] = true,
                Change::BlockEdge(a, b) => f.closed.push((*a, *b)),
                Change::Lose(r) => f.lost[*r] = true,
                Change::AtRegion(..) => {}
                Change::Task(t) => {
                    if f.task.as_ref().is_none_or(|(at, _)| *at <= d.at) {
                        f.task = Some((d.at, t.clone()));
                    }
                }
            }
        }
        f
    }

    /// The changes in the verifier's terms, by name.
    pub fn changes_to_check(&self) -> Vec<ChangeToCheck> {
        let env = &self.mission.environment;
        let region = |r: &RegionId| env.regions[r.index()].name.clone();
        let robot = |i: &usize| self.mission.robots[*i].name.clone();
        self.changes
            .iter()
            .map(|d| ChangeToCheck {
                at: d.at,
                kind: match &d.change {
                    Change::Block(q) => ChangeKind::Block(region(q)),
                    Change::BlockEdge(a, b) => ChangeKind::BlockEdge(region(a), region(b)),
                    Change::Lose(r) => ChangeKind::Lose(robot(r)),
                    Change::AtRegion(r, q) => ChangeKind::AtRegion(robot(r), region(q)),
                    Change::Task(t) => ChangeKind::Task(t.clone()),
                },
            })
            .collect()
    }
}

/// What a revision is planned on: the changed mission (the remaining
/// robots), its facts, the continuation's task model with the check of
/// its plans, and which robots of the mission remain.
struct Prepared {
    changed: Mission,
    facts: Facts,
    planned: strategy::Prepared,
    check: Arc<Check>,
    kept: Vec<usize>,
}

/// The changed mission and the continuation's model, or why no
/// continuation exists.
fn prepare(rev: &Revision<'_>, options: &Options) -> Result<Result<Prepared, String>, PlanError> {
    let mission = rev.mission;
    let env = &mission.environment;
    let force = rev.in_force();
    let h = rev.history.len();
    let none = |why: String| Ok(Err(why));
    // What the changes make impossible at once.
    for (i, &lost) in force.lost.iter().enumerate() {
        let r = rev.current[i];
        if lost && force.blocked[r.index()] {
            return none(format!(
                "{} is lost in {}, which is blocked: it can never leave",
                mission.robots[i].name,
                env.regions[r.index()].name
            ));
        }
    }
    let changed = changed_mission(rev, &force);
    for (i, &r) in rev.current.iter().enumerate() {
        if force.lost[i] || !force.blocked[r.index()] {
            continue;
        }
        let j = changed
            .robots
            .iter()
            .position(|x| x.name == mission.robots[i].name);
        let class = &changed.classes[changed.robots[j.expect("a robot left")].class.index()];
        let exits = class.adjacency[r.index()]
            .iter()
            .any(|(q, _)| !force.blocked[q.index()]);
        if !exits {
            return none(
                format!(
                    "{} stands in {}, which is blocked, and cannot leave it: every neighbour is blocked, closed off or held by a lost robot",
                    mission.robots[i].name,
                    env.regions[r.index()].name
                ),
            );
        }
    }
    // The task: the mission's, or the last one given, from where it counts.
    let (from, task) = match &force.task {
        Some((at, t)) => (*at, t.clone()),
        None => (0, mission.task.clone()),
    };
    let mut tasked = mission.clone();
    tasked.task = task.clone();
    let given = if force.task.is_none() {
        options.automaton.clone()
    } else {
        None
    };
    let model = task_model(&tasked, given)?;
    // The automaton's states after the history (from where the task
    // counts).
    let ba = &model.automaton;
    let mut states = vec![ba.initial.0];
    let since = rev.history.slice(from, h);
    for (block, &start) in since.runs().iter().zip(since.starts()) {
        let letters: Vec<u64> = block
            .items
            .iter()
            .map(|c| {
                let regions: Vec<u32> = c.iter().map(|r| r.0).collect();
                atoms::robots_letter(&tasked, &model.atoms, &regions)
            })
            .collect();
        let next = ba.image_repeated(&states, &letters, block.times);
        if next.is_empty() {
            // Where: the word leads nowhere before any set comes round
            // again, so within as many repetitions as the search read.
            let mut k = from + start;
            'find: loop {
                for &l in &letters {
                    states = ba.image(&states, l);
                    if states.is_empty() {
                        break 'find;
                    }
                    k += 1;
                }
            }
            return none(format!(
                "the history already breaks the task at its configuration {k}"
            ));
        }
        states = next;
    }
    // The surveillance automata keep their exactness: after a history
    // that broke none of its `G` parts, what is left to do is the task.
    let residual_is_task = model.exact
        && mission.objective.lasso == LassoMode::Free
        && ba.states.len() > 1
        && force.task.is_none();
    let restart = from < h && !residual_is_task;
    let occupied_blocked: Vec<usize> = (0..env.regions.len())
        .filter(|&q| {
            force.blocked[q]
                && rev
                    .current
                    .iter()
                    .zip(&force.lost)
                    .any(|(r, &l)| !l && r.index() == q)
        })
        .collect();
    let automaton = restarted(
        &model,
        &tasked,
        if restart { &states } else { &[] },
        &force.lost,
        &rev.current,
        &occupied_blocked
            .iter()
            .map(|&q| env.regions[q].name.clone())
            .collect::<Vec<_>>(),
    )?;
    let mut meanings = Vec::new();
    for a in &automaton.atoms {
        meanings.push(
            atoms::resolve(&changed, a).map_err(|e| PlanError::UnknownAtom {
                name: a.clone(),
                message: e.message,
                offset: None,
                suggestion: e.suggestion,
            })?,
        );
    }
    let kept: Vec<usize> = (0..mission.robots.len())
        .filter(|&i| !force.lost[i])
        .collect();
    let mut named: Vec<bool> = kept.iter().map(|&i| model.named[i]).collect();
    for a in &meanings {
        if let Who::Robot(r) = a.who {
            named[r] = true;
        }
    }
    let check = Arc::new(history_check(rev, &force));
    let revised = TaskModel {
        atom_regions: meanings.iter().map(|a| a.regions.clone()).collect(),
        atoms: meanings,
        named,
        exact: model.exact,
        automaton,
    };
    let facts = Facts::new(&changed, options);
    let whole_team = kept.len() == rev.mission.robots.len();
    let planned =
        strategy::Prepared::of_revision(&changed, revised, check.clone(), &facts, whole_team);
    Ok(Ok(Prepared {
        changed,
        facts,
        planned,
        check,
        kept,
    }))
}

/// The check of a revision's plans: the history, the changes, the lost
/// robots where they stand.
fn history_check(rev: &Revision<'_>, force: &InForce) -> Check {
    let mission = rev.mission;
    let env = &mission.environment;
    Check {
        mission: mission.clone(),
        lost_at: (0..mission.robots.len())
            .map(|i| force.lost[i].then_some(rev.current[i]))
            .collect(),
        history: rev.history.map(|c| {
            c.iter()
                .map(|r| env.regions[r.index()].name.clone())
                .collect()
        }),
        changes: rev.changes_to_check(),
    }
}

/// The task with the lost robots' atoms made constants or lower counts,
/// as the automaton's way makes them ([`becomes`]), simplified and written
/// in Spot's syntax: what is left for the robots that remain. `None` where
/// an atom cannot be read so.
fn held_by_lost(rev: &Revision<'_>, lost: &[bool]) -> Option<String> {
    let mission = rev.mission;
    let mut store = ltlteam_ltl::Store::new();
    let root = mission.parse_task(&mut store).ok()?;
    let mut unread = false;
    let rewritten = store.map_bottom_up(root, |st, node, kids| {
        let ltlteam_ltl::Node::Atom(a) = node else {
            return st.rebuild(node, kids);
        };
        let name = st.atom_name(*a).to_owned();
        let Ok(atom) = atoms::resolve(mission, &name) else {
            unread = true;
            return st.rebuild(node, kids);
        };
        match becomes(&name, &atom, mission, lost, &rev.current) {
            Becomes::Same => st.rebuild(node, kids),
            Becomes::Renamed(x) => st.atom(&x),
            Becomes::Constant(v) => st.constant(v),
        }
    });
    if unread {
        return None;
    }
    let simplified = store.simplify(rewritten);
    Some(store.print(simplified, ltlteam_ltl::Syntax::Spot))
}

/// A task of visits past an automaton whose parts keep no memory of the
/// run (`G F a`, `G !a`, `F G a`, meetings; no once-visits, sequences or
/// responses): after a history that kept its `G !` parts, what is left is
/// the task itself, so the continuation is the changed mission's tours
/// ([`crate::anytime::toured`]), checked with the history and widened to
/// the whole team; a lost robot standing on a part of the task holds it
/// ([`held_by_lost`]). `None` for every other task.
fn toured_revision(
    rev: &Revision<'_>,
    options: &Options,
    clock: Instant,
) -> Option<(Outcome, Stats, Method)> {
    let force = rev.in_force();
    if force.task.is_some() || options.automaton.is_some() {
        return None;
    }
    let facts = Facts::new(rev.mission, options);
    let why = strategy::without_automaton(&facts)?;
    let v = facts.visits.as_ref()?;
    if !v.once.is_empty() || !v.chains.is_empty() || !v.responses.is_empty() {
        return None;
    }
    // The same task read over the robots left, the lost robots' atoms
    // made constants or lower counts (a lost robot standing on a part of
    // the task holds it for good; one the task names elsewhere breaks it).
    let mut changed = changed_mission(rev, &force);
    if force.lost.iter().any(|&l| l) {
        changed.task = held_by_lost(rev, &force.lost)?;
        changed.syntax = ltlteam_ltl::Dialect::Spot;
    }
    let visits = crate::visits::shape::shape(&changed)?;
    let kept: Vec<usize> = (0..rev.mission.robots.len())
        .filter(|&i| !force.lost[i])
        .collect();
    let check = history_check(rev, &force);
    let (outcome, mut stats) = crate::anytime::toured(&changed, &visits, options, clock, &why);
    stats.interchangeable = stats
        .interchangeable
        .iter()
        .map(|b| b.iter().map(|&r| kept[r]).collect())
        .collect();
    let held = |p: &Plan| check.verify(p, true).is_ok().then(|| check.widen(p));
    let refused = "the tours' plan does not hold with the history and the changes";
    let outcome = match outcome {
        Outcome::Found(p) => match held(&p) {
            Some(w) => Outcome::Found(w),
            None => Outcome::Limit {
                reason: refused.into(),
                plan: None,
                lower_bound: None,
            },
        },
        Outcome::Limit {
            reason,
            plan: Some(p),
            lower_bound,
        } => match held(&p) {
            Some(w) => Outcome::Limit {
                reason,
                plan: Some(w),
                lower_bound,
            },
            None => Outcome::Limit {
                reason: format!("{reason}; {refused}"),
                plan: None,
                lower_bound,
            },
        },
        // On the map the changes leave: say which.
        Outcome::Infeasible(why) => match changes_said(rev).as_slice() {
            [] => Outcome::Infeasible(why),
            said => Outcome::Infeasible(format!("{why}, with {}", said.join(", "))),
        },
        other => other,
    };
    Some((outcome, stats, Method::Replan))
}

/// The revision's changes of the map and the team, as a sentence's parts
/// (`c4 blocked`, `a-b closed`, `R2 lost in c7`), each once.
fn changes_said(rev: &Revision<'_>) -> Vec<String> {
    let m = rev.mission;
    let env = &m.environment;
    let name = |r: RegionId| env.regions[r.index()].name.as_str();
    let mut changes: Vec<String> = Vec::new();
    for d in &rev.changes {
        let c = match &d.change {
            Change::Block(q) => format!("{} blocked", name(*q)),
            Change::BlockEdge(a, b) => format!("{}-{} closed", name(*a), name(*b)),
            Change::Lose(r) => format!("{} lost in {}", m.robots[*r].name, name(rev.current[*r])),
            Change::AtRegion(..) | Change::Task(_) => continue,
        };
        if !changes.contains(&c) {
            changes.push(c);
        }
    }
    changes
}

/// Revises a plan: the cheapest continuation from the team's state under
/// the changes, with the limits, improvements and bounds of
/// [`crate::plan`]; with `repair` (the old plan's future from the team's
/// step: its remaining prefix and its cycle), speed first: the old future
/// kept, or rejoined by a detour, where that holds. Plans are of the
/// whole team, lost robots standing still.
pub fn revise(
    rev: &Revision<'_>,
    options: Options,
    old: Option<&Future>,
    repair: bool,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<(Outcome, Stats, Method), PlanError> {
    let clock = Instant::now();
    if let Some(done) = toured_revision(rev, &options, clock) {
        return Ok(done);
    }
    let p = match prepare(rev, &options)? {
        Ok(p) => p,
        Err(why) => {
            let stats = Stats {
                engine: options.engine,
                time_ms: clock.elapsed().as_secs_f64() * 1e3,
                ..Stats::default()
            };
            return Ok((Outcome::Infeasible(why), stats, Method::Replan));
        }
    };
    if p.kept.is_empty() {
        // Every robot is lost: the team stands still, which holds or not.
        let still = Plan {
            prefix: Vec::new(),
            suffix: vec![Vec::new()],
            suffix_cycles: 1,
            prefix_cost: 0,
            suffix_cost: 0,
            objective: 0,
        };
        let stats = Stats {
            engine: options.engine,
            automaton_states: p.planned.model.automaton.state_count(),
            lower_bound: Some(0),
            time_ms: clock.elapsed().as_secs_f64() * 1e3,
            ..Stats::default()
        };
        let outcome = match p.check.verify(&still, true) {
            Ok(_) => Outcome::Found(p.check.widen(&still)),
            Err(e) => Outcome::Infeasible(format!(
                "every robot is lost, and standing still breaks the task: {e}"
            )),
        };
        return Ok((outcome, stats, Method::Replan));
    }
    // The paper's cut (`lasso: accepting`) is the automaton's: a rejoined
    // old cycle need not be one, so such plans are planned afresh.
    let old = old.filter(|_| rev.mission.objective.lasso == LassoMode::Free);
    if let Some(future) = old.filter(|_| repair) {
        // Under a time limit the detours take a third of it: a fleet's
        // replanning (first plans within a second) needs the rest.
        let mut first = options.clone();
        if let Some(d) = options.limits.deadline {
            let now = Instant::now();
            first.limits.deadline = Some(now + d.saturating_duration_since(now) / 3);
        }
        if let Some(plan) = rejoin(rev, &p, future, &first) {
            let spec = p.planned.model.team(&p.changed);
            let mut stats = Stats {
                engine: options.engine,
                automaton_states: p.planned.model.automaton.state_count(),
                ..Stats::default()
            };
            stats.lower_bound = Some(
                crate::exact::engines::start_bound(&p.changed, &p.planned.model, &spec)
                    .unwrap_or(0)
                    .min(plan.objective),
            );
            stats.time_ms = clock.elapsed().as_secs_f64() * 1e3;
            return Ok((Outcome::Found(plan), stats, Method::Repair));
        }
    }
    let rejoin_after = old.map(|f| (f, options.clone()));
    let (outcome, mut stats) =
        pipeline::plan_prepared(&p.changed, &p.facts, &p.planned, options, progress, clock)?;
    // Stopped by a limit: the old plan rejoined stands in when it is
    // better than what the search had.
    let outcome = match (outcome, rejoin_after) {
        (
            Outcome::Limit {
                reason,
                plan,
                lower_bound,
            },
            Some((future, mut options)),
        ) => {
            // A short grace past the limit, Ctrl-C still heard.
            options.limits = crate::limits::Limits {
                deadline: Some(Instant::now() + std::time::Duration::from_millis(200)),
                cancel: options.limits.cancel.clone(),
                ..crate::limits::Limits::default()
            };
            let rejoined = rejoin(rev, &p, future, &options)
                .map(|r| narrow(&p, &r))
                .filter(|r| plan.as_ref().is_none_or(|q| r.objective < q.objective));
            let plan = rejoined.or(plan);
            let lower_bound = match (&plan, lower_bound) {
                (Some(q), Some(b)) => Some(b.min(q.objective)),
                (_, b) => b,
            };
            Outcome::Limit {
                reason,
                plan,
                lower_bound,
            }
        }
        (other, _) => other,
    };
    // The held goals' bound from where the team stands, as a fresh plan
    // takes it in.
    let outcome = match p.planned.hold_bound {
        Some(bound) => pipeline::with_bound(outcome, &mut stats, bound),
        None => outcome,
    };
    let (check, kept) = (&p.check, &p.kept);
    // Back to the whole team.
    stats.interchangeable = stats
        .interchangeable
        .iter()
        .map(|b| b.iter().map(|&r| kept[r]).collect())
        .collect();
    let outcome = match outcome {
        Outcome::Found(p) => Outcome::Found(check.widen(&p)),
        Outcome::Limit {
            reason,
            plan,
            lower_bound,
        } => Outcome::Limit {
            reason,
            plan: plan.map(|p| check.widen(&p)),
            lower_bound,
        },
        Outcome::Infeasible(why) => Outcome::Infeasible(cut_off(rev, &p, why)),
    };
    Ok((outcome, stats, Method::Replan))
}

/// A plan of the whole team narrowed to the robots left (the search's
/// terms, before [`Check::widen`]).
fn narrow(p: &Prepared, plan: &Plan) -> Plan {
    let keep = |cs: &[Vec<RegionId>]| -> Vec<Vec<RegionId>> {
        cs.iter()
            .map(|c| p.kept.iter().map(|&i| c[i]).collect())
            .collect()
    };
    Plan {
        prefix: keep(&plan.prefix),
        suffix: keep(&plan.suffix),
        ..plan.clone()
    }
}

/// The old plan's future from the team's step, whole team: the rest of
/// its prefix, then its cycle.
#[derive(Clone, Debug)]
pub struct Future {
    /// The configurations before the cycle, the first the one planned
    /// for the team's step.
    pub prefix: Vec<Vec<RegionId>>,
    /// The cycle.
    pub cycle: Vec<Vec<RegionId>>,
    /// Traversals of the quotient cycle in `cycle`.
    pub suffix_cycles: usize,
}

/// The most detours a repair tries (speed first: each is a space-time
/// search per robot).
const MAX_DETOURS: usize = 12;

/// The cheapest verified plan that keeps the old future or rejoins it by
/// a detour, if one is found.
fn rejoin(rev: &Revision<'_>, p: &Prepared, future: &Future, options: &Options) -> Option<Plan> {
    let keep = |c: &Vec<RegionId>| -> Vec<RegionId> { p.kept.iter().map(|&i| c[i]).collect() };
    let all: Vec<&Vec<RegionId>> = future.prefix.iter().chain(&future.cycle).collect();
    let pr = future.prefix.len();
    let lost_stay =
        |c: &Vec<RegionId>| (0..c.len()).all(|i| p.kept.contains(&i) || c[i] == rev.current[i]);
    let current = keep(&rev.current);
    let regions = p.changed.environment.regions.len();
    let horizon = (2 * regions).clamp(16, 256) + current.len();
    // Where the old future still holds from on: every later configuration
    // and move (the cycle's closing one too) under the changes. A target
    // from which it does not cannot be rejoined.
    let blocked = rev.in_force().blocked;
    let env = &p.changed.environment;
    // The prefix's first configuration is the team's now: a blocked region
    // may still be held there.
    let fits = |c: &Vec<RegionId>, now: bool| {
        lost_stay(c)
            && p.kept.iter().enumerate().all(|(j, &i)| {
                (now || !blocked[c[i].index()]) && p.changed.class_of(j).regions[c[i].index()]
            })
    };
    let step_ok = |a: &Vec<RegionId>, b: &Vec<RegionId>| {
        p.kept
            .iter()
            .enumerate()
            .all(|(j, &i)| p.changed.class_of(j).move_cost(env, a[i], b[i]).is_some())
    };
    let n = all.len();
    let cycle_ok = (pr..n)
        .all(|k| fits(all[k], false) && step_ok(all[k], all[if k + 1 == n { pr } else { k + 1 }]));
    let mut holds = vec![cycle_ok; n];
    for k in (0..pr).rev() {
        holds[k] = holds[k + 1] && fits(all[k], k == 0) && step_ok(all[k], all[k + 1]);
    }
    // Regions the task tolerates someone in, for the detours.
    let open = crate::bounds::heuristic::allowed_regions(
        &p.planned.model.automaton,
        &p.planned.model.team(&p.changed),
    );
    // Targets in order of their bound; the old future itself first.
    let bounds = crate::revise::repair::DetourBounds::new(&p.changed, &current);
    let mut targets: Vec<(u64, usize)> = (0..all.len())
        .filter(|&k| holds[k])
        .filter_map(|k| bounds.to(&keep(all[k])).map(|b| (b, k)))
        .collect();
    targets.sort_unstable();
    let mut best: Option<Plan> = None;
    let alpha = p.changed.objective.suffix_weight;
    for &(bound, k) in targets.iter().take(MAX_DETOURS) {
        if options.limits.reached(0, 0).is_some() {
            break;
        }
        if let Some(b) = &best {
            if Plan::objective_of(bound, 0, alpha) >= b.objective {
                break;
            }
        }
        let detour = if keep(all[k]) == current {
            crate::revise::repair::Detour {
                configs: vec![current.clone()],
            }
        } else {
            let stop = || options.limits.reached(0, 0).is_some();
            let to = keep(all[k]);
            match crate::revise::repair::detour(&p.changed, &current, &to, &open, horizon, &stop) {
                Some(d) => d,
                None => continue,
            }
        };
        let lead = &detour.configs[..detour.configs.len() - 1];
        let (prefix, cycle): (Vec<Vec<RegionId>>, Vec<Vec<RegionId>>) = if k < pr {
            (
                lead.iter()
                    .cloned()
                    .chain(future.prefix[k..].iter().map(keep))
                    .collect(),
                future.cycle.iter().map(keep).collect(),
            )
        } else {
            let j = k - pr;
            (
                lead.to_vec(),
                future.cycle[j..]
                    .iter()
                    .chain(&future.cycle[..j])
                    .map(keep)
                    .collect(),
            )
        };
        let mut plan = Plan {
            prefix,
            suffix: cycle,
            suffix_cycles: future.suffix_cycles,
            prefix_cost: 0,
            suffix_cost: 0,
            objective: 0,
        };
        let Ok(v) = p.check.verify(&plan, false) else {
            continue;
        };
        plan.prefix_cost = v.prefix_cost;
        plan.suffix_cost = v.suffix_cost;
        plan.objective = v.objective;
        if best.as_ref().is_none_or(|b| plan.objective < b.objective) {
            best = Some(plan);
        }
    }
    best.map(|b| p.check.widen(&b))
}

/// Regions robot `i` of `m` can reach from `from`.
fn reach(m: &Mission, i: usize, from: RegionId, closed: &[bool]) -> Vec<bool> {
    let class = m.class_of(i);
    let mut seen = vec![false; m.environment.regions.len()];
    let mut stack = vec![from];
    seen[from.index()] = true;
    while let Some(r) = stack.pop() {
        for &(q, _) in &class.adjacency[r.index()] {
            if !seen[q.index()] && !closed[q.index()] {
                seen[q.index()] = true;
                stack.push(q);
            }
        }
    }
    seen
}

/// An infeasible revision's reason, with what the changes cut off: the
/// changes in force and, for each robot that reaches fewer regions than
/// before, the regions it still reaches.
fn cut_off(rev: &Revision<'_>, p: &Prepared, why: String) -> String {
    let m = rev.mission;
    let env = &m.environment;
    let changes = changes_said(rev);
    if changes.is_empty() {
        return why;
    }
    // Regions the task lets nobody into (its `G !` parts) are closed
    // before the changes as after.
    let tolerated = crate::bounds::heuristic::allowed_regions(
        &p.planned.model.automaton,
        &p.planned.model.team(&p.changed),
    );
    // (The continuation's automaton forbids the blocked regions too: they
    // are the changes', not the task's.)
    let in_force = rev.in_force();
    let forbidden: Vec<bool> = tolerated
        .iter()
        .zip(&in_force.blocked)
        .map(|(&ok, &b)| !ok && !b)
        .collect();
    let blocked: Vec<bool> = in_force
        .blocked
        .iter()
        .zip(&forbidden)
        .map(|(&b, &f)| b || f)
        .collect();
    let mut cut = Vec::new();
    for (j, &i) in p.kept.iter().enumerate() {
        let now = reach(&p.changed, j, rev.current[i], &blocked);
        let before = reach(m, i, rev.current[i], &forbidden);
        let lost = (0..now.len()).filter(|&r| before[r] && !now[r]).count();
        if lost == 0 {
            continue;
        }
        let left: Vec<&str> = (0..now.len())
            .filter(|&r| now[r])
            .map(|r| env.regions[r].name.as_str())
            .collect();
        cut.push(if left.len() <= 8 {
            format!("{} reaches only {}", m.robots[i].name, left.join(", "))
        } else {
            format!(
                "{} no longer reaches {lost} of the regions it could",
                m.robots[i].name
            )
        });
    }
    // An atom the blocked regions make false for good, without which the
    // task has no accepting run left: the task still needs it.
    let model = &p.planned.model;
    let mut bits = 0u64;
    let mut needed: Vec<&str> = Vec::new();
    for (k, atom) in model.atoms.iter().enumerate() {
        let dead = atom
            .demands()
            .iter()
            .find(|part| part.regions.iter().all(|&r| in_force.blocked[r]));
        if let Some(part) = dead {
            bits |= 1 << k;
            for &r in &part.regions {
                if !needed.contains(&env.regions[r].name.as_str()) {
                    needed.push(env.regions[r].name.as_str());
                }
            }
        }
    }
    // (Unless the reason names them already.)
    let named = needed.iter().any(|n| why.contains(&format!("'{n}'")));
    let why = if bits != 0 && !named && !accepts_without(&model.automaton, bits) {
        let which = if needed.len() == 1 {
            "which is"
        } else {
            "which are"
        };
        format!(
            "the task still needs {}, {which} blocked",
            needed.join(", ")
        )
    } else {
        why
    };
    let mut out = format!("{why}; after the changes ({})", changes.join(", "));
    if !cut.is_empty() {
        out.push_str(&format!(", {}", cut.join(", ")));
    }
    out
}

/// Whether the automaton accepts some word in which the atoms `bits` never
/// hold: an accepting state reachable over edges that do not demand them,
/// on a cycle of such edges.
fn accepts_without(ba: &ltlteam_automata::Buchi, bits: u64) -> bool {
    let n = ba.states.len();
    let succ = |s: usize| {
        ba.states[s]
            .edges
            .iter()
            .filter(move |e| e.label.pos & bits == 0)
            .map(|e| e.target.index())
    };
    let from = |starts: Vec<usize>| {
        let mut seen = vec![false; n];
        let mut stack = starts;
        while let Some(s) = stack.pop() {
            for t in succ(s) {
                if !seen[t] {
                    seen[t] = true;
                    stack.push(t);
                }
            }
        }
        seen
    };
    let mut reached = from(vec![ba.initial.index()]);
    reached[ba.initial.index()] = true;
    (0..n).any(|a| reached[a] && ba.states[a].accepting && from(vec![a])[a])
}

/// The mission the continuation is planned on: the remaining robots
/// starting where they stand, the map without closed passages, blocked
/// regions and the lost robots' regions.
fn changed_mission(rev: &Revision<'_>, force: &InForce) -> Mission {
    let mut m = rev.mission.clone();
    let n = m.environment.regions.len();
    let closed = |a: RegionId, b: RegionId| {
        force
            .closed
            .iter()
            .any(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
    };
    // Regions nobody new may enter: blocked ones, and where lost robots
    // stand. A blocked region a robot stands in stays open to it for this
    // first configuration; the automaton forbids it after.
    let mut shut = vec![false; n];
    for (i, r) in rev.current.iter().enumerate() {
        if force.lost[i] {
            shut[r.index()] = true;
        }
    }
    for q in 0..n {
        if force.blocked[q] {
            let stands = rev
                .current
                .iter()
                .zip(&force.lost)
                .any(|(r, &l)| !l && r.index() == q);
            if stands {
                m.environment.regions[q].stay = false;
            } else {
                shut[q] = true;
            }
        }
    }
    let env = &mut m.environment;
    env.edges.retain(|&(a, b, _)| !closed(a, b));
    let mut adjacency = vec![Vec::new(); n];
    for &(a, b, c) in &env.edges {
        adjacency[a.index()].push((b, c));
        adjacency[b.index()].push((a, c));
    }
    for adj in &mut adjacency {
        adj.sort_unstable();
    }
    env.adjacency = adjacency;
    let env = m.environment.clone();
    for class in &mut m.classes {
        class.edges.retain(|&(a, b, _)| !closed(a, b));
        for q in 0..n {
            if shut[q] {
                class.regions[q] = false;
            }
        }
        class.build_adjacency(&env);
    }
    let mut robots = Vec::new();
    for (i, r) in m.robots.iter().enumerate() {
        if !force.lost[i] {
            let mut r = r.clone();
            r.start = rev.current[i];
            robots.push(r);
        }
    }
    m.robots = robots;
    m
}

/// What an atom becomes once the lost robots are constants: the same, a
/// constant, or a lower count under another name.
enum Becomes {
    Same,
    Constant(bool),
    Renamed(String),
}

fn becomes(
    name: &str,
    atom: &atoms::Atom,
    mission: &Mission,
    lost: &[bool],
    at: &[RegionId],
) -> Becomes {
    if let (true, Some(names)) = (atom.is_compound(), atoms::compound_parts(name)) {
        // Part by part: a part made false makes it false, parts made true
        // drop out.
        let mut kept: Vec<String> = Vec::new();
        let mut changed = false;
        for (n, a) in names.iter().zip(&atom.parts) {
            match becomes(n, a, mission, lost, at) {
                Becomes::Same => kept.push((*n).to_owned()),
                Becomes::Constant(false) => return Becomes::Constant(false),
                Becomes::Constant(true) => changed = true,
                Becomes::Renamed(x) => {
                    changed = true;
                    kept.push(x);
                }
            }
        }
        return match (changed, kept.len()) {
            (false, _) => Becomes::Same,
            (true, 0) => Becomes::Constant(true),
            (true, 1) => Becomes::Renamed(kept.remove(0)),
            (true, _) => {
                let refs: Vec<&str> = kept.iter().map(String::as_str).collect();
                Becomes::Renamed(atoms::compound_name(&refs))
            }
        };
    }
    let counted = |i: usize| atom.counts(mission, i);
    let inside = (0..lost.len())
        .filter(|&i| lost[i] && counted(i) && atom.regions.binary_search(&at[i].index()).is_ok())
        .count();
    if let Who::Robot(x) = atom.who {
        if lost[x] {
            return Becomes::Constant(inside > 0);
        }
    }
    if inside == 0 {
        return Becomes::Same;
    }
    if inside >= atom.at_least {
        return Becomes::Constant(true);
    }
    let head = name.split_once(">=").map_or(name, |(h, _)| h);
    let left = atom.at_least - inside;
    Becomes::Renamed(if left == 1 {
        head.to_owned()
    } else {
        format!("{head}>={left}")
    })
}

/// The task's automaton for the continuation: restarted at `states` (none:
/// from its initial state), the lost robots' atoms made constants or
/// lower counts, and `!q` on every letter after the first for each region
/// `q` of `deny`.
fn restarted(
    model: &TaskModel,
    mission: &Mission,
    states: &[u32],
    lost: &[bool],
    at: &[RegionId],
    deny: &[String],
) -> Result<Buchi, PlanError> {
    let ba = &model.automaton;
    // Old atom bit → new atom bit, or a constant.
    let mut names: Vec<String> = Vec::new();
    let mut map: Vec<Result<usize, bool>> = Vec::new();
    let index = |names: &mut Vec<String>, n: String| match names.iter().position(|x| *x == n) {
        Some(i) => i,
        None => {
            names.push(n);
            names.len() - 1
        }
    };
    for (j, name) in ba.atoms.iter().enumerate() {
        map.push(match becomes(name, &model.atoms[j], mission, lost, at) {
            Becomes::Same => Ok(index(&mut names, name.clone())),
            Becomes::Renamed(n) => Ok(index(&mut names, n)),
            Becomes::Constant(v) => Err(v),
        });
    }
    let denied: Vec<usize> = deny.iter().map(|q| index(&mut names, q.clone())).collect();
    if names.len() > ltlteam_automata::MAX_ATOMS {
        return Err(PlanError::Translate(
            ltlteam_automata::TranslateError::TooManyAtoms(names.len()),
        ));
    }
    let relabel = |c: Cube, deny_too: bool| -> Option<Cube> {
        let mut out = Cube::TRUE;
        for j in 0..ba.atoms.len() {
            for (bits, positive) in [(c.pos, true), (c.neg, false)] {
                if bits >> j & 1 == 0 {
                    continue;
                }
                match map[j] {
                    Err(v) if v == positive => {}
                    Err(_) => return None,
                    Ok(i) => out = out.and(Cube::literal(i, positive))?,
                }
            }
        }
        if deny_too {
            for &i in &denied {
                out = out.and(Cube::literal(i, false))?;
            }
        }
        Some(out)
    };
    let edges = |s: &State, deny_too: bool| -> Vec<Edge> {
        let mut out: Vec<Edge> = s
            .edges
            .iter()
            .filter_map(|e| {
                relabel(e.label, deny_too).map(|label| Edge {
                    label,
                    target: e.target,
                })
            })
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    };
    let mut states_out: Vec<State> = ba
        .states
        .iter()
        .map(|s| State {
            accepting: s.accepting,
            edges: edges(s, !denied.is_empty()),
        })
        .collect();
    if states.is_empty() && denied.is_empty() {
        return Ok(Buchi {
            atoms: names,
            states: states_out,
            initial: ba.initial,
        });
    }
    // A fresh initial state, read once, with the transitions of the
    // states the history leads to (or of the initial state).
    let from: Vec<u32> = if states.is_empty() {
        vec![ba.initial.0]
    } else {
        states.to_vec()
    };
    let mut first: Vec<Edge> = from
        .iter()
        .flat_map(|&s| edges(&ba.states[s as usize], false))
        .collect();
    first.sort_unstable();
    first.dedup();
    states_out.push(State {
        accepting: false,
        edges: first,
    });
    Ok(Buchi {
        atoms: names,
        initial: StateId(states_out.len() as u32 - 1),
        states: states_out,
    })
}
