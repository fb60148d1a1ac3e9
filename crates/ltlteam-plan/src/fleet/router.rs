//! A first plan for large teams without the joint product: park robots on
//! what the task demands, routed one at a time through space and time.
//!
//! The task automaton says which atoms must hold together along an
//! accepting lasso. The simplest lasso ends in a configuration that repeats
//! forever: an accepting state with a self-loop whose label the final
//! configuration makes true. For such a label, each atom it demands gets a
//! robot (a minimum-cost assignment of robots to demands, each robot of a
//! class that can make the atom true), each gets a goal region, the other
//! robots keep their start (or step to a region the label tolerates), and
//! the robots are routed by prioritised planning (Silver, "Cooperative
//! Pathfinding", AIIDE 2005): each robot in turn finds a cheapest path in
//! space and time (by safe intervals, [`route`]) that avoids the regions
//! and border crossings of the robots routed before it, waits where it
//! must, and stays at its goal once it arrives; a robot that finds no way
//! goes first in the next attempt. Where that fails, PIBT inside LaCAM
//! ([`crate::fleet::pibt`]) moves all robots at once. The plan is then the route
//! as a prefix and the final configuration as a cycle of one step, and it
//! goes to the independent verifier like every other plan; when the
//! verifier refuses it (the transit broke the task), the next label is
//! tried. A verified plan is then improved by a large-neighbourhood search
//! ([`crate::fleet::lns`]) and verified again.
//!
//! This is a heuristic: it finds a plan or gives up, never proves one
//! optimal. The caller reports its gap to the bounds.

use crate::fleet::reservations::{route, Reservations};
use crate::model::assignment::assignment;
use crate::model::atoms::Atom;
use crate::model::distances::{Distances, UNREACHABLE};
use crate::model::team::TeamSpec;
use crate::outcome::Walk;
use ltlteam_automata::Buchi;
use ltlteam_env::Mission;
use rustc_hash::FxHashSet;
use std::cmp::Reverse;

/// A routed plan: configurations in robot order, from the start; the last
/// one repeats forever.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Routed {
    /// Every configuration from the start to the final one, inclusive.
    pub configs: Vec<Vec<u16>>,
    /// The cost of the moves, thousandths.
    pub cost: u64,
}

impl Routed {
    /// The routed plan as a walk whose cycle is its last configuration,
    /// repeated.
    pub(crate) fn walk(&self) -> Walk {
        Walk {
            configs: self.configs.clone(),
            cycle: self.configs[self.configs.len() - 1..].to_vec(),
            prefix_cost: self.cost,
            cycle_cost: 0,
            at: std::time::Instant::now(),
        }
    }
}

/// At most this many labels are tried.
const MAX_LABELS: usize = 8;

pub(crate) use crate::model::assignment::INF;

/// The final letters to try, as cubes: for each self-loop of an accepting
/// state, its label, with the atoms demanded on a shortest way there from
/// the initial state added (so that `F a & G F b` parks a robot on `a`
/// too); fewest demanded atoms first.
fn labels(ba: &Buchi) -> Vec<ltlteam_automata::Cube> {
    let mut out: Vec<(u32, usize, ltlteam_automata::Cube)> = Vec::new();
    for (s, state) in ba.states.iter().enumerate() {
        if !state.accepting {
            continue;
        }
        for e in &state.edges {
            if e.target.index() != s {
                continue;
            }
            let loop_label = e.label;
            // From the initial state over edges the final letter does not
            // contradict, fewest atoms beyond the loop's demanded first
            // (then fewest edges): `G F c & (G F a | G F b)` reaches the
            // loop `c & b` by its own edge, not by `c & a`.
            let fits = |c: ltlteam_automata::Cube| c.pos & loop_label.neg == 0;
            let extra = |c: ltlteam_automata::Cube| (c.pos & !loop_label.pos).count_ones();
            let mut parent: Vec<Option<(usize, u64)>> = vec![None; ba.states.len()];
            let init = ba.initial.index();
            let mut dist = vec![(u32::MAX, u32::MAX); ba.states.len()];
            dist[init] = (0, 0);
            let mut heap = std::collections::BinaryHeap::from([Reverse(((0u32, 0u32), init))]);
            let mut seen = vec![false; ba.states.len()];
            while let Some(Reverse((d, v))) = heap.pop() {
                if seen[v] {
                    continue;
                }
                seen[v] = true;
                for f in &ba.states[v].edges {
                    let w = f.target.index();
                    let dw = (d.0 + extra(f.label), d.1 + 1);
                    if !seen[w] && fits(f.label) && dw < dist[w] {
                        dist[w] = dw;
                        parent[w] = Some((v, f.label.pos));
                        heap.push(Reverse((dw, w)));
                    }
                }
            }
            if !seen[s] {
                continue;
            }
            let mut pos = loop_label.pos;
            let mut at = s;
            while let Some((v, p)) = parent[at] {
                pos |= p;
                at = v;
            }
            let cube = ltlteam_automata::Cube {
                pos,
                neg: loop_label.neg,
            };
            out.push((cube.pos.count_ones(), s, cube));
        }
    }
    out.sort_by_key(|&(k, s, c)| (k, s, c.pos, c.neg));
    out.dedup_by_key(|x| x.2);
    out.into_iter().map(|x| x.2).take(MAX_LABELS).collect()
}

/// What routing reads of a mission, computed once for resting plans and
/// shuttles.
pub struct Router<'c, 's> {
    pub(crate) mission: &'c Mission,
    pub(crate) spec: &'c TeamSpec<'s>,
    pub(crate) atoms: &'c [Atom],
    /// Per robot, the regions it may pass.
    pub(crate) allowed: Vec<Vec<bool>>,
    pub(crate) starts: Vec<u16>,
    pub(crate) robot_block: Vec<usize>,
    /// The final letters to try, in order.
    pub(crate) labels: Vec<ltlteam_automata::Cube>,
    /// Distances per (class, passable regions), and each robot's.
    pub(crate) metrics: Vec<(usize, Vec<bool>, Distances)>,
    pub(crate) metric_of: Vec<usize>,
    /// Per class, whether its robots may stay in each region.
    pub(crate) may_stay: Vec<Vec<bool>>,
    /// The run's limits: routing stops with them.
    pub(crate) limits: crate::limits::Limits,
    /// Under a time limit, the share (percent) of the time left that the
    /// large-neighbourhood search may take.
    pub(crate) lns_share: u32,
    /// Where each robot was before `starts` (robot order), if known: a
    /// robot that must step aside steps back there when that is as near
    /// as any other place (a walk that swings back and forth closes
    /// sooner). Empty when unknown.
    pub(crate) came_from: Vec<u16>,
}

impl<'c, 's> Router<'c, 's> {
    /// Lets the large-neighbourhood search take `percent` of the time left
    /// under a time limit (the default is half, leaving the rest to the
    /// searches after routing).
    pub fn set_lns_share(&mut self, percent: u32) {
        self.lns_share = percent.min(100);
    }

    /// Routing for the team `spec` of `mission`, on the task automaton `ba`
    /// whose atoms mean `atoms`.
    pub fn new(
        mission: &'c Mission,
        spec: &'c TeamSpec<'s>,
        ba: &Buchi,
        atoms: &'c [Atom],
        limits: &crate::limits::Limits,
    ) -> Router<'c, 's> {
        let robot_block = spec.layout.block_of_robot(mission.robots.len());
        let allowed = passable(mission, spec, ba, &robot_block);
        let (metrics, metric_of) = metrics(mission, spec, &allowed);
        let may_stay = crate::fleet::pibt::may_stay_by_class(mission);
        Router {
            mission,
            spec,
            atoms,
            allowed,
            starts: mission.robots.iter().map(|r| r.start.0 as u16).collect(),
            robot_block,
            labels: labels(ba),
            metrics,
            metric_of,
            may_stay,
            limits: limits.clone(),
            lns_share: 50,
            came_from: Vec::new(),
        }
    }

    /// The same routing from the configuration `starts` (robot order),
    /// each robot passing only the regions `allowed` gives it.
    pub(crate) fn at(&self, starts: Vec<u16>, allowed: Vec<Vec<bool>>) -> Router<'c, 's> {
        let (metrics, metric_of) = metrics(self.mission, self.spec, &allowed);
        Router {
            mission: self.mission,
            spec: self.spec,
            atoms: self.atoms,
            allowed,
            starts,
            robot_block: self.robot_block.clone(),
            labels: Vec::new(),
            metrics,
            metric_of,
            may_stay: self.may_stay.clone(),
            limits: self.limits.clone(),
            lns_share: self.lns_share,
            came_from: Vec::new(),
        }
    }

    /// The same routing reading the labels' bits as the atoms `atoms` (the
    /// task's, then atoms of the caller's own beyond them).
    pub(crate) fn with_atoms<'x>(self, atoms: &'x [Atom]) -> Router<'x, 's>
    where
        'c: 'x,
    {
        Router {
            mission: self.mission,
            spec: self.spec,
            atoms,
            allowed: self.allowed,
            starts: self.starts,
            robot_block: self.robot_block,
            labels: Vec::new(),
            metrics: self.metrics,
            metric_of: self.metric_of,
            may_stay: self.may_stay,
            limits: self.limits,
            lns_share: self.lns_share,
            came_from: self.came_from,
        }
    }

    /// The same routing, knowing where each robot was before its start.
    pub(crate) fn came_from(mut self, before: Vec<u16>) -> Self {
        self.came_from = before;
        self
    }

    /// Whether a limit of the run was reached.
    pub(crate) fn stopped(&self) -> bool {
        self.limits.reached(0, 0).is_some()
    }

    /// The cost from every region to the nearest of `sources` for robot
    /// `i`, [`INF`] where unreachable.
    pub(crate) fn field(&self, i: usize, sources: &[usize]) -> Vec<u64> {
        self.metrics[self.metric_of[i]]
            .2
            .field(sources)
            .iter()
            .map(|&d| if d == UNREACHABLE { INF } else { d as u64 })
            .collect()
    }

    /// Routes the team to a configuration that repeats forever and
    /// satisfies the task, trying the automaton's labels in turn; `accept`
    /// is the verifier's verdict on a candidate. `None` when no label gives
    /// a plan.
    /// The first plan that passes, then (when it beats it) the same after
    /// the large-neighbourhood search, each given to `found` with when it
    /// was found, the first before the search starts. For large teams the
    /// first is LaCAM's, then prioritised routing's if cheaper.
    pub fn park(&self, accept: &mut dyn FnMut(&Walk) -> bool, found: &mut dyn FnMut(&Walk)) {
        // The cost of the last plan shown, if one was; every label is
        // routed (a choice `G F a | G F b` may be cheaper by its second
        // disjunct), and the large-neighbourhood search improves the plan
        // of the label that gave the cheapest.
        // Robots that stepped aside stay aside where nobody comes after
        // (`stay`), when that verifies; else the plan as routed.
        let mut shown: Option<u64> = None;
        let quiet = crate::fleet::stay::quiet_regions(self.mission, self.atoms);
        let mut show = |r: &Routed, shown: &mut Option<u64>| {
            let routed = r.walk();
            let stayed = crate::fleet::stay::stay_aside(self.mission, self.spec, &quiet, &routed);
            for mut walk in stayed.into_iter().chain([routed]) {
                if shown.is_none_or(|c| walk.prefix_cost < c) && accept(&walk) {
                    walk.at = std::time::Instant::now();
                    found(&walk);
                    *shown = Some(walk.prefix_cost);
                    break;
                }
            }
        };
        let mut chosen: Option<(Routed, Vec<u16>, Vec<Vec<u64>>)> = None;
        for &label in &self.labels {
            if self.stopped() {
                break;
            }
            let before = shown;
            let parked = self.park_on(label, &[], None, &mut |r| show(r, &mut shown));
            let Some((routed, goal, to_goal)) = parked else {
                continue;
            };
            show(&routed, &mut shown);
            if shown != before {
                chosen = Some((routed, goal, to_goal));
            }
        }
        if let Some((routed, goal, to_goal)) = chosen {
            if let Some(better) = self.improve(&routed, &goal, &to_goal) {
                show(&better, &mut shown);
            }
        }
    }
}

/// Attempts of prioritised routing, each with the robot that failed the
/// one before moved first.
const PRIORITISED_ATTEMPTS: usize = 16;

/// Whether the instant `until`, if any, has passed.
fn past(until: Option<std::time::Instant>) -> bool {
    until.is_some_and(|u| std::time::Instant::now() >= u)
}
/// A robot's route in prioritised routing gives up after this many nodes.
const PRIORITISED_EXPANDED: usize = 1_000_000;

/// Without a time limit: at most this many neighbourhoods of the
/// large-neighbourhood search, fewer when this many in a row gain nothing.
const LNS_ITERATIONS: usize = 400;
const LNS_STALL: usize = 100;
/// Robots per neighbourhood.
const LNS_SIZE: usize = 8;
/// At most this many robots with a goal elsewhere are pushed
/// ([`Router::pushed`]).
const MAX_PUSHERS: usize = 32;
/// The pushes tried, by what a chain that ends on the way ahead costs
/// more ([`crate::fleet::push::Problem::ahead`]), in moves.
const PUSH_AHEAD: [u64; 2] = [2, 4];
/// Teams of at least this many robots are routed by LaCAM first, then by
/// prioritised routing.
pub(crate) const PIBT_FIRST: usize = 250;

impl Router<'_, '_> {
    /// Routes the team to rest on `label`'s demands, all but the items
    /// `dropped` (indices into the demands).
    /// The plan, the robots' goals and their distance fields. For large
    /// teams, `first` is shown LaCAM's plan before prioritised routing
    /// runs.
    #[allow(clippy::type_complexity)]
    pub(crate) fn park_on(
        &self,
        label: ltlteam_automata::Cube,
        dropped: &[usize],
        clear: Option<&Clear>,
        first: &mut dyn FnMut(&Routed),
    ) -> Option<(Routed, Vec<u16>, Vec<Vec<u64>>)> {
        let (mission, spec, atoms) = (self.mission, self.spec, self.atoms);
        let (allowed, starts, robot_block) = (&self.allowed, &self.starts, &self.robot_block);
        let env = &mission.environment;
        let n = starts.len();
        let regions = env.regions.len();
        // Where robot i may rest in the final configuration: it makes no
        // atom true that the label negates, and it may stay.
        let rest_ok = |i: usize, r: usize| {
            allowed[i][r]
                && env.regions[r].stay
                && spec.block_atoms[robot_block[i]][r] & label.neg == 0
        };
        // Demands: one item per robot an atom needs.
        let mut items = demands(atoms, label);
        if dropped.iter().any(|&k| k >= items.len()) {
            return None;
        }
        let mut k = 0;
        items.retain(|_| {
            k += 1;
            !dropped.contains(&(k - 1))
        });
        if items.len() > n {
            return None;
        }
        let eligible = |i: usize, p: &Atom| p.counts(mission, i);
        let sites = |i: usize, p: &Atom| -> Vec<usize> {
            p.regions
                .iter()
                .copied()
                .filter(|&r| rest_ok(i, r))
                .collect()
        };
        // Goals of one robot each at one region (labelled goals): the
        // distances from each goal (moves are undirected) serve both the
        // assignment and the routing to it, and the robots' own fields are
        // computed only for those that need them.
        let owners: Option<Vec<(usize, usize)>> = items
            .iter()
            .map(|&p| {
                let mut who = (0..n).filter(|&i| eligible(i, p));
                let i = who.next()?;
                let site = match sites(i, p)[..] {
                    [r] => r,
                    _ => return None,
                };
                who.next().is_none().then_some((i, site))
            })
            .collect();
        let mut goal_fields: Vec<Option<Vec<u64>>> = vec![None; n];
        if let Some(owners) = &owners {
            for &(i, site) in owners {
                if goal_fields[i].is_some() {
                    // Two goals for one robot: the general way.
                    goal_fields.iter_mut().for_each(|f| *f = None);
                    break;
                }
                goal_fields[i] = Some(self.field(i, &[site]));
            }
        }
        let single =
            owners.is_some() && goal_fields.iter().filter(|f| f.is_some()).count() == items.len();
        // Each robot's distance to each demanded atom's resting regions
        // (for labelled goals, only where a robot needs its own).
        let mut from_robot: Vec<Vec<u64>> = vec![Vec::new(); n];
        for i in 0..n {
            if !single || goal_fields[i].is_none() && !rest_ok(i, starts[i] as usize) {
                from_robot[i] = self.field(i, &[starts[i] as usize]);
            }
        }
        if self.stopped() {
            return None;
        }
        // A count of several robots over few regions: a row per region, and
        // stand-ins for the regions it leaves empty, so that the assignment
        // chooses the regions with the robots (the nearest robots may all
        // be nearest to one region).
        let rows: Vec<(&Atom, Option<usize>, usize)> = if single {
            items.iter().map(|&p| (p, None, 0)).collect()
        } else {
            sited(&items)
        };
        let spares: Vec<usize> = (0..rows.len())
            .flat_map(|k| std::iter::repeat_n(k, rows[k].2))
            .collect();
        let cost: Vec<Vec<u64>> = rows
            .iter()
            .enumerate()
            .map(|(k, &(p, site, _))| {
                let mut row: Vec<u64> = (0..n)
                    .map(|i| {
                        if !eligible(i, p) {
                            return INF;
                        }
                        if single {
                            let (owner, _) = owners.as_ref().expect("single")[k];
                            return if owner == i {
                                goal_fields[i].as_ref().expect("a goal's field")[starts[i] as usize]
                            } else {
                                INF
                            };
                        }
                        match site {
                            Some(r) if rest_ok(i, r) => from_robot[i][r],
                            Some(_) => INF,
                            None => sites(i, p)
                                .iter()
                                .map(|&r| from_robot[i][r])
                                .min()
                                .unwrap_or(INF),
                        }
                    })
                    .collect();
                // A stand-in serves the rows of its own count.
                row.extend(spares.iter().map(|&owner| {
                    if site.is_some() && std::ptr::eq(rows[owner].0, p) {
                        0
                    } else {
                        INF
                    }
                }));
                row
            })
            .collect();
        // The distance from robot i's start to region r.
        let from = |i: usize, r: usize| -> u64 {
            if from_robot[i].is_empty() {
                goal_fields[i]
                    .as_ref()
                    .map_or(INF, |f| f[starts[i] as usize])
            } else {
                from_robot[i][r]
            }
        };
        let chosen = assignment(&cost)?;
        // Goals: items in order of their cost, each at its region or the
        // nearest free site.
        let mut goal: Vec<Option<u16>> = vec![None; n];
        let mut demanded = vec![false; n];
        let mut taken = vec![false; regions];
        let mut order: Vec<usize> = (0..rows.len()).filter(|&k| chosen[k] < n).collect();
        order.sort_by_key(|&k| (cost[k][chosen[k]], k));
        for k in order {
            let ((p, fixed, _), i) = (rows[k], chosen[k]);
            let site = match fixed.filter(|&r| !taken[r]) {
                Some(r) => r,
                None => sites(i, p)
                    .into_iter()
                    .filter(|&r| !taken[r] && from(i, r) < INF)
                    .min_by_key(|&r| (from(i, r), r))?,
            };
            taken[site] = true;
            goal[i] = Some(site as u16);
            demanded[i] = true;
        }
        // The others stay where they are when they may, else step to the
        // nearest region they may rest in (off the ways kept clear).
        let off_way =
            |i: usize, r: usize| clear.is_none_or(|c| !c.regions[r] || c.walkers.contains(&i));
        for i in 0..n {
            if goal[i].is_some() {
                continue;
            }
            let s = starts[i] as usize;
            let site = if rest_ok(i, s) && !taken[s] && off_way(i, s) {
                s
            } else {
                if from_robot[i].is_empty() {
                    from_robot[i] = self.field(i, &[s]);
                }
                let d = &from_robot[i];
                let back = self.came_from.get(i).map(|&r| r as usize);
                (0..regions)
                    .filter(|&r| rest_ok(i, r) && !taken[r] && off_way(i, r) && d[r] < INF)
                    .min_by_key(|&r| (d[r], Some(r) != back, r))?
            };
            taken[site] = true;
            goal[i] = Some(site as u16);
        }
        let goal: Vec<u16> = goal
            .into_iter()
            .map(|g| g.expect("every robot has a goal"))
            .collect();
        drop(from_robot);
        let to_goal: Vec<Vec<u64>> = (0..n)
            .map(|i| match goal_fields[i].take() {
                // Its goal is its one site (the field from it).
                Some(f) if single => f,
                _ => self.field(i, &[goal[i] as usize]),
            })
            .collect();
        if self.stopped() {
            return None;
        }
        // One robot at a time first (its plans are cheaper), then, where
        // that fails, all at once ([`crate::fleet::pibt`]). Large teams go all at
        // once first: prioritised routing may fail only after many
        // attempts, and LaCAM is quick; the cheaper of the two goes on.
        let routed = if n >= PIBT_FIRST {
            let quick = self.pibt(&goal, &to_goal);
            if let Some(q) = &quick {
                first(q);
            }
            // Under a time limit, a fifth of the time left: on crowded
            // maps its attempts fail one after the other, and the
            // large-neighbourhood search makes better use of the time.
            let until = self.limits.deadline.map(|d| {
                let now = std::time::Instant::now();
                now + d.saturating_duration_since(now) / 5
            });
            match (quick, self.prioritised_until(&goal, &to_goal, until)) {
                (Some(q), Some(p)) => Some(if p.cost < q.cost { p } else { q }),
                (q, p) => q.or(p),
            }
        } else {
            self.prioritised(&goal, &to_goal)
                .or_else(|| self.pibt(&goal, &to_goal))
        };
        // Robots pushed through the crowd instead, where that is cheaper:
        // the others end where the pushes leave them.
        // Every robot sent elsewhere walks at least its distance, so a
        // routed plan that costs no more than those distances is not
        // beaten by pushing.
        let least: u64 = (0..n)
            .filter(|&i| goal[i] != starts[i])
            .map(|i| to_goal[i][starts[i] as usize])
            .sum();
        let rest = |i: usize, r: usize| rest_ok(i, r) && off_way(i, r);
        let pushed = match &routed {
            Some(r) if r.cost <= least => None,
            _ => self.pushed(&goal, &to_goal, &demanded, &rest),
        };
        match (routed, pushed) {
            (Some(r), Some(p)) if p.cost >= r.cost => Some((r, goal, to_goal)),
            (_, Some(p)) => {
                let end = p.configs.last().expect("the start").clone();
                let to_goal = (0..n)
                    .map(|i| {
                        if end[i] == goal[i] {
                            to_goal[i].clone()
                        } else {
                            self.field(i, &[end[i] as usize])
                        }
                    })
                    .collect();
                Some((p, end, to_goal))
            }
            (r, None) => r.map(|r| (r, goal, to_goal)),
        }
    }

    /// The robots with a goal elsewhere pushed there in turn
    /// ([`crate::fleet::push`]), nearest first and then farthest first,
    /// each with the costs of [`PUSH_AHEAD`], the cheapest kept; robots
    /// `demanded` at their goals from the start stay put, the others rest
    /// where `rest` allows. `None` when neither
    /// order gets through, some robot may not wait at its start, or more
    /// than [`MAX_PUSHERS`] robots have a goal elsewhere.
    fn pushed(
        &self,
        goal: &[u16],
        to_goal: &[Vec<u64>],
        demanded: &[bool],
        rest: &dyn Fn(usize, usize) -> bool,
    ) -> Option<Routed> {
        let (mission, starts) = (self.mission, &self.starts);
        let n = starts.len();
        let class_of = |i: usize| mission.robots[i].class.index();
        if (0..n).any(|i| !self.may_stay[class_of(i)][starts[i] as usize]) {
            return None;
        }
        let wait = |i: usize, r: usize| self.allowed[i][r] && self.may_stay[class_of(i)][r];
        let rest = |i: usize, r: usize| wait(i, r) && rest(i, r);
        let mut problem = crate::fleet::push::Problem {
            adjacency: (0..n)
                .map(|i| &mission.classes[class_of(i)].adjacency[..])
                .collect(),
            wait: &wait,
            rest: &rest,
            starts: starts.clone(),
            goals: goal.to_vec(),
            fixed: (0..n)
                .map(|i| demanded[i] && goal[i] == starts[i])
                .collect(),
            ahead: 0,
        };
        let mut order: Vec<usize> = (0..n).filter(|&i| goal[i] != starts[i]).collect();
        // Pushing is for a few robots through a crowd: many goals are
        // routed better all at once (and pushed one by one, their moves
        // times the team would pass what a plan may hold).
        if order.len() > MAX_PUSHERS {
            return None;
        }
        order.sort_by_key(|&i| (to_goal[i][starts[i] as usize], i));
        let regions = mission.environment.regions.len();
        let mut best: Option<Routed> = None;
        let back: Vec<usize> = order.iter().rev().copied().collect();
        for (ahead, order) in PUSH_AHEAD.iter().flat_map(|&a| [(a, &order), (a, &back)]) {
            problem.ahead = ahead;
            let stop = || self.stopped();
            if let Some(configs) = crate::fleet::push::solve(&problem, order, regions, &stop) {
                let cost = self.configs_cost(&configs);
                if best.as_ref().is_none_or(|b| cost < b.cost) {
                    best = Some(Routed { configs, cost });
                }
            }
        }
        best
    }

    /// The routed plan after the large-neighbourhood search ([`crate::fleet::lns`])
    /// on its paths: without a time limit a fixed number of neighbourhoods
    /// (the same plan on every machine); under one, until half the time
    /// left (the search, and for a count its placement, have the rest);
    /// either way until it stalls.
    pub(crate) fn improve(
        &self,
        routed: &Routed,
        goal: &[u16],
        to_goal: &[Vec<u64>],
    ) -> Option<Routed> {
        let mission = self.mission;
        let n = goal.len();
        let paths = crate::fleet::lns::paths_of(&routed.configs, goal);
        let fleet = crate::fleet::lns::Fleet {
            spec: self.spec,
            class: (0..n).map(|i| mission.robots[i].class.index()).collect(),
            allowed: &self.allowed,
            to_goal,
            starts: &self.starts,
            goals: goal,
        };
        let until = self.limits.deadline.map(|d| {
            let now = std::time::Instant::now();
            now + d.saturating_duration_since(now) * self.lns_share / 100
        });
        let stop = || self.stopped() || until.is_some_and(|u| std::time::Instant::now() >= u);
        let budget = crate::fleet::lns::Budget {
            iterations: if until.is_some() {
                usize::MAX
            } else {
                LNS_ITERATIONS
            },
            stall: if until.is_some() {
                20 * n + 200
            } else {
                LNS_STALL
            },
            size: LNS_SIZE,
            stop: &stop,
        };
        let (paths, _) = crate::fleet::lns::improve(&fleet, paths, &budget);
        let cost: u64 = (0..n)
            .map(|i| crate::fleet::lns::path_cost(self.spec, fleet.class[i], &paths[i]))
            .sum();
        (cost < routed.cost).then(|| Routed {
            configs: crate::fleet::lns::configs_of(&paths),
            cost,
        })
    }

    /// Every robot routed in turn through space and time to its goal,
    /// keeping clear of those routed before it.
    pub(crate) fn prioritised(&self, goal: &[u16], to_goal: &[Vec<u64>]) -> Option<Routed> {
        self.prioritised_until(goal, to_goal, None)
    }

    /// [`Router::prioritised`], giving up at `until` if given.
    pub(crate) fn prioritised_until(
        &self,
        goal: &[u16],
        to_goal: &[Vec<u64>],
        until: Option<std::time::Instant>,
    ) -> Option<Routed> {
        let starts = &self.starts;
        let n = starts.len();
        // A goal that is another robot's start: that robot has to leave
        // first, so the robots whose start is nobody's goal go first; then
        // the farthest first.
        let goals: FxHashSet<u16> = goal.iter().copied().collect();
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| {
            (
                Reverse(!goals.contains(&starts[i]) && goal[i] == starts[i]),
                Reverse(to_goal[i][starts[i] as usize]),
                i,
            )
        });
        // A robot that finds no way (others parked across it) goes, in the
        // next attempt, before the first robot whose goal lies on its
        // shortest way (or first of all).
        for _ in 0..PRIORITISED_ATTEMPTS {
            match self.prioritised_in(&order, goal, to_goal, until) {
                Ok(routed) => return Some(routed),
                Err(k) => {
                    if k == 0 || self.stopped() || past(until) {
                        return None;
                    }
                    let i = order[k];
                    let on_way = self.shortest_way(i, to_goal);
                    let before = order[..k]
                        .iter()
                        .position(|&j| on_way.contains(&goal[j]))
                        .unwrap_or(0);
                    order.remove(k);
                    order.insert(before, i);
                }
            }
        }
        None
    }

    /// The regions of a shortest way of robot `i` to its goal (down its
    /// distance field, the first neighbour in the class's order).
    pub(crate) fn shortest_way(&self, i: usize, to_goal: &[Vec<u64>]) -> FxHashSet<u16> {
        let class = &self.mission.classes[self.mission.robots[i].class.index()];
        crate::fleet::lns::shortest_way(
            &class.adjacency,
            &self.allowed[i],
            &to_goal[i],
            self.starts[i],
        )
        .into_iter()
        .collect()
    }

    /// Prioritised routing in `order`; `Err(k)` when the `k`-th robot of
    /// the order finds no way.
    pub(crate) fn prioritised_in(
        &self,
        order: &[usize],
        goal: &[u16],
        to_goal: &[Vec<u64>],
        until: Option<std::time::Instant>,
    ) -> Result<Routed, usize> {
        let (mission, spec, starts) = (self.mission, self.spec, &self.starts);
        let n = starts.len();
        let regions = mission.environment.regions.len();
        let class_of = |i: usize| mission.robots[i].class.index();
        let horizon = (regions as u32)
            .saturating_mul(2)
            .saturating_add(4 * n as u32 + 64);
        // The robots still to route sit on their starts at the first two
        // instants; after that the later robot's own route keeps clear.
        let mut reservations = Reservations::default();
        for &i in order {
            reservations.claim_start(starts[i]);
        }
        let mut paths: Vec<Vec<u16>> = vec![Vec::new(); n];
        let mut total = 0u64;
        let stop = || self.stopped() || past(until);
        for (k, &i) in order.iter().enumerate() {
            reservations.release_start(starts[i]);
            let found = route(
                spec,
                class_of(i),
                &self.allowed[i],
                starts[i],
                goal[i],
                &to_goal[i],
                &reservations,
                horizon,
                PRIORITISED_EXPANDED,
                &stop,
            );
            let Some((path, c)) = found else {
                return Err(k);
            };
            reservations.add(&path);
            total += c;
            paths[i] = path;
        }
        // Every conflict was checked by the later robot of each pair
        // against the earlier one's reservations (the earlier one kept off
        // the later one's start for the first two instants).
        Ok(Routed {
            configs: crate::fleet::lns::configs_of(&paths),
            cost: total,
        })
    }

    /// Every robot to its goal at once, step by step ([`crate::fleet::pibt`]).
    pub(crate) fn pibt(&self, goal: &[u16], to_goal: &[Vec<u64>]) -> Option<Routed> {
        let mission = self.mission;
        let n = self.starts.len();
        let regions = mission.environment.regions.len();
        let class_of = |i: usize| mission.robots[i].class.index();
        let problem = crate::fleet::pibt::Problem {
            adjacency: (0..n)
                .map(|i| &mission.classes[class_of(i)].adjacency[..])
                .collect(),
            may_stay: (0..n).map(|i| &self.may_stay[class_of(i)][..]).collect(),
            // One copy per (class, passable regions), shared by its robots
            // (a thousand robots' own copies miss the cache at every step).
            allowed: self
                .metric_of
                .iter()
                .map(|&k| &self.metrics[k].1[..])
                .collect(),
            to_goal: to_goal.iter().map(|f| &f[..]).collect(),
            starts: self.starts.clone(),
            goals: goal.to_vec(),
            positive: crate::fleet::pibt::moves_cost(mission),
        };
        // Configurations of the search, at most about 20 million entries.
        let max_nodes = (100_000_000 / n.max(1)).max(1000);
        let configs = crate::fleet::pibt::solve(&problem, regions, max_nodes, &|| self.stopped())?;
        let cost = self.configs_cost(&configs);
        Some(Routed { configs, cost })
    }

    /// The cost of the moves of `configs` (robot order), each robot's by
    /// its class.
    fn configs_cost(&self, configs: &[Vec<u16>]) -> u64 {
        (0..self.starts.len())
            .map(|i| {
                let path: Vec<u16> = configs.iter().map(|c| c[i]).collect();
                let class = self.mission.robots[i].class.index();
                crate::fleet::lns::path_cost(self.spec, class, &path)
            })
            .sum()
    }
}

/// The distances of each (class, passable regions) of the robots, and each
/// robot's, in order of first use.
#[allow(clippy::type_complexity)]
fn metrics(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    allowed: &[Vec<bool>],
) -> (Vec<(usize, Vec<bool>, Distances)>, Vec<usize>) {
    let mut metrics: Vec<(usize, Vec<bool>, Distances)> = Vec::new();
    let mut index: rustc_hash::FxHashMap<(usize, &[bool]), usize> = Default::default();
    let mut metric_of = Vec::with_capacity(allowed.len());
    for (i, a) in allowed.iter().enumerate() {
        let class = mission.robots[i].class.index();
        let k = *index.entry((class, &a[..])).or_insert_with(|| {
            let d = Distances::with_adjacency(&spec.classes[class].adjacency, a.clone());
            metrics.push((class, a.clone(), d));
            metrics.len() - 1
        });
        metric_of.push(k);
    }
    (metrics, metric_of)
}

/// Counts of several robots over at most this many regions are assigned
/// region by region.
const MAX_SITED: usize = 32;

/// The rows of the assignment for the demands `items` (one per robot each
/// atom needs, an atom's copies together): `(atom, region, stand-ins)`.
/// A count of `k` ≥ 2 robots over `m` ≤ [`MAX_SITED`] regions gives a row
/// per region, the first with `m - k` stand-ins (columns that leave a
/// region empty); other demands a row each, with no region fixed.
fn sited<'a>(items: &[&'a Atom]) -> Vec<(&'a Atom, Option<usize>, usize)> {
    let mut rows = Vec::with_capacity(items.len());
    let mut k = 0;
    while k < items.len() {
        let p = items[k];
        let copies = items[k..]
            .iter()
            .take_while(|&&q| std::ptr::eq(q, p))
            .count();
        let m = p.regions.len();
        if copies >= 2 && m >= copies && m <= MAX_SITED {
            rows.extend(
                p.regions
                    .iter()
                    .enumerate()
                    .map(|(j, &r)| (p, Some(r), if j == 0 { m - copies } else { 0 })),
            );
        } else {
            rows.extend(std::iter::repeat_n((p, None, 0), copies));
        }
        k += copies;
    }
    rows
}

/// The plain atoms `label` demands, one item per robot each needs.
pub(crate) fn demands(atoms: &[Atom], label: ltlteam_automata::Cube) -> Vec<&Atom> {
    let mut items = Vec::new();
    for (p, atom) in atoms.iter().enumerate() {
        if label.pos >> p & 1 == 1 {
            for part in atom.demands() {
                items.extend(std::iter::repeat_n(part, part.at_least));
            }
        }
    }
    items
}
/// Regions robots without a demand may not rest on, but `walkers`.
pub(crate) struct Clear {
    pub(crate) regions: Vec<bool>,
    pub(crate) walkers: Vec<usize>,
}

/// Regions each robot may pass: those its class may occupy and that no
/// edge of the automaton forbids for it.
pub(crate) fn passable(
    mission: &Mission,
    spec: &TeamSpec<'_>,
    ba: &Buchi,
    robot_block: &[usize],
) -> Vec<Vec<bool>> {
    let n = mission.robots.len();
    let regions = mission.environment.regions.len();
    (0..n)
        .map(|i| {
            let b = robot_block[i];
            let class = &mission.classes[mission.robots[i].class.index()];
            (0..regions)
                .map(|r| {
                    class.regions[r]
                        && ba.states.iter().any(|s| {
                            s.edges
                                .iter()
                                .any(|e| e.label.neg & spec.block_atoms[b][r] == 0)
                        })
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_final_letter_is_routed_and_the_cheapest_kept() {
        // On the path a–f with R1 at b and R2 at e: `c` with `a` takes R2
        // four moves to `a`; `c` with `f` takes a move each.
        let m = crate::testing::path(
            &["a", "b", "c", "d", "e", "f"],
            &[],
            &["b", "e"],
            "G F c & (G F a | G F f)",
        );
        crate::testing::with_router(&m, |router, _| {
            assert!(router.labels.len() >= 2, "{:?}", router.labels);
            let alpha = m.objective.suffix_weight;
            let mut found: Vec<Walk> = Vec::new();
            router.park(
                &mut |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(alpha), true).is_ok(),
                &mut |w| found.push(w.clone()),
            );
            let best = found.last().expect("a plan");
            assert_eq!(best.prefix_cost, 2000);
        })
    }
}
