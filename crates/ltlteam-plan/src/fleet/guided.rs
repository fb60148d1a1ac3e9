//! First plans for any task at any team size, guided by the task's
//! automaton.
//!
//! An accepting lasso of the automaton is a sequence of steps, each from a
//! state to the next over one edge: the team moves while every
//! configuration on the way makes a self-loop of the state true (for
//! `!c U d`, no robot in `c`; a state without a self-loop allows one move
//! only, as `X` asks), and the step is taken at the configuration that
//! makes the edge's label true. Each step is a multi-robot motion problem
//! solved by the router ([`crate::fleet::router`]): the label's demands get
//! robots by a minimum-cost assignment, the others stay or step aside, the
//! team is routed by prioritised planning or LaCAM, and robots that arrive
//! early in a region the way forbids wait outside until the last move. The
//! lasso's prefix ends at a configuration that makes both the edge into
//! the cycle's first state and the cycle's last edge true, so that the
//! cycle can return to it exactly; the cycle's last step routes the team
//! back to it.
//!
//! The lassos are tried in order of an estimate (edges, then demanded
//! atoms); each walk goes to the verifier, and each verified one cheaper
//! than the one before goes out. This is a heuristic: it finds plans or
//! gives up, never proves one optimal; its plans' bounds are the caller's.

use crate::fleet::router::{demands, Router, PIBT_FIRST};
use crate::model::atoms::robots_letter;
use crate::outcome::Walk;
use ltlteam_automata::{Buchi, Cube};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// At most this many lassos are tried, and at most [`AFTER_FIRST`] after
/// the first that gives a plan.
const MAX_LASSOS: usize = 12;
const AFTER_FIRST: usize = 3;

/// One step of a lasso: from the state `from` over an edge labelled
/// `label` to `to`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Step {
    pub from: usize,
    pub label: Cube,
    pub to: usize,
}

/// An accepting lasso of the automaton: the steps from the state the
/// start's letter leads to (`start`), then the cycle through an accepting
/// state back to where it began.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Lasso {
    pub start: usize,
    pub prefix: Vec<Step>,
    pub cycle: Vec<Step>,
}

/// The weight of an edge in the lasso's estimate: one per step, one per
/// demanded atom. (`looped`: whether the edge's state has a self-loop.)
fn weight(_looped: bool, label: Cube) -> u32 {
    1 + label.pos.count_ones()
}

/// The weight that prefers demands one at a time: one per step, the
/// square of the demanded atoms (`a & b` 5, `a` then `b` 4), so that one
/// robot may serve them in turn; and four more per atom demanded out of a
/// state without a self-loop, where the team has one move to make it
/// true (a robot that must leave `a` at once reaches a far `b` through a
/// state that waits for it).
fn apart(looped: bool, label: Cube) -> u32 {
    let k = label.pos.count_ones();
    1 + k * k + if looped { 0 } else { 4 * k }
}

/// Whether state `s` has a self-loop.
fn looped(ba: &Buchi, s: usize) -> bool {
    ba.states[s].edges.iter().any(|e| e.target.index() == s)
}

/// Whether some configuration may make `label` true, as far as a named
/// robot's demands tell: the regions each named robot must be in (every
/// positive atom of its own) meet, off those where it would make a
/// negative atom true. A label that asks one robot to stand in two places
/// (the edge of an automaton that meets two patrols of one robot at once)
/// is never walked.
pub(crate) fn possible(
    mission: &ltlteam_env::Mission,
    atoms: &[crate::model::atoms::Atom],
    label: Cube,
) -> bool {
    use crate::model::atoms::Who;
    let regions = mission.environment.regions.len();
    let mut places: Vec<(usize, Vec<bool>)> = Vec::new();
    for part in demands(atoms, label) {
        let Who::Robot(i) = part.who else { continue };
        if !places.iter().any(|(j, _)| *j == i) {
            places.push((i, mission.class_of(i).regions.clone()));
        }
        let (_, here) = places.iter_mut().find(|(j, _)| *j == i).expect("added");
        let mut inside = vec![false; regions];
        for &r in &part.regions {
            inside[r] = true;
        }
        for (r, h) in here.iter_mut().enumerate() {
            *h &= inside[r];
        }
    }
    for (p, atom) in atoms.iter().enumerate() {
        if label.neg >> p & 1 == 0 || atom.is_compound() || atom.at_least != 1 {
            continue;
        }
        for (i, here) in places.iter_mut() {
            if atom.counts(mission, *i) {
                for &r in &atom.regions {
                    here[r] = false;
                }
            }
        }
    }
    places.iter().all(|(_, here)| here.iter().any(|&h| h))
}

/// Cheapest ways (by [`weight`]) over edges between distinct states from
/// `sources`, over the edges whose labels are `possible`: the distance and
/// the step that reaches each state.
fn ways(
    ba: &Buchi,
    sources: &[usize],
    possible: &dyn Fn(Cube) -> bool,
    weight: fn(bool, Cube) -> u32,
) -> (Vec<u32>, Vec<Option<Step>>) {
    let n = ba.states.len();
    let mut dist = vec![u32::MAX; n];
    let mut via: Vec<Option<Step>> = vec![None; n];
    let mut heap = BinaryHeap::new();
    for &s in sources {
        dist[s] = 0;
        heap.push(Reverse((0u32, s)));
    }
    while let Some(Reverse((d, s))) = heap.pop() {
        if d > dist[s] {
            continue;
        }
        for e in &ba.states[s].edges {
            let t = e.target.index();
            let dt = d + weight(looped(ba, s), e.label);
            if t != s && dt < dist[t] && possible(e.label) {
                dist[t] = dt;
                via[t] = Some(Step {
                    from: s,
                    label: e.label,
                    to: t,
                });
                heap.push(Reverse((dt, t)));
            }
        }
    }
    (dist, via)
}

/// The steps that reach `to` in `via`.
fn steps_to(via: &[Option<Step>], mut to: usize, sources: &[usize]) -> Vec<Step> {
    let mut out = Vec::new();
    while !sources.contains(&to) {
        let Some(step) = via[to] else { break };
        out.push(step);
        to = step.from;
    }
    out.reverse();
    out
}

/// The lassos to try from the state(s) `starts` the start's letter leads
/// to, cheapest estimate first: for each accepting state reached, the
/// cheapest way there, then each of its self-loops as a cycle of one step
/// and its cheapest cycle through other states. A lasso whose prefix is
/// empty is also tried with the cycle as its prefix (the start need not
/// make the cycle's last label true). Only edges whose labels are
/// `possible` are taken.
pub(crate) fn lassos(ba: &Buchi, starts: &[usize], possible: &dyn Fn(Cube) -> bool) -> Vec<Lasso> {
    // Cheapest by `weight`, and by `apart`, in turn.
    let (one, two) = (
        lassos_by(ba, starts, possible, weight),
        lassos_by(ba, starts, possible, apart),
    );
    let mut seen = rustc_hash::FxHashSet::default();
    let mut out = Vec::new();
    for k in 0..one.len().max(two.len()) {
        for l in [one.get(k), two.get(k)].into_iter().flatten() {
            if seen.insert(l.clone()) {
                out.push(l.clone());
            }
        }
    }
    out.truncate(MAX_LASSOS);
    out
}

/// [`lassos`] by one weight of the edges.
fn lassos_by(
    ba: &Buchi,
    starts: &[usize],
    possible: &dyn Fn(Cube) -> bool,
    weight: fn(bool, Cube) -> u32,
) -> Vec<Lasso> {
    let mut out: Vec<(u32, Lasso)> = Vec::new();
    let add = |w: u32, lasso: Lasso, out: &mut Vec<(u32, Lasso)>| {
        if lasso.prefix.is_empty() {
            let cycle_w: u32 = lasso
                .cycle
                .iter()
                .map(|s| weight(looped(ba, s.from), s.label))
                .sum();
            let twice = Lasso {
                prefix: lasso.cycle.clone(),
                ..lasso.clone()
            };
            out.push((w + cycle_w, twice));
        }
        out.push((w, lasso));
    };
    for &start in starts {
        let (dist, via) = ways(ba, &[start], possible, weight);
        for (a, state) in ba.states.iter().enumerate() {
            if !state.accepting || dist[a] == u32::MAX {
                continue;
            }
            let prefix = steps_to(&via, a, &[start]);
            for e in state.edges.iter().filter(|e| possible(e.label)) {
                if e.target.index() == a {
                    let cycle = vec![Step {
                        from: a,
                        label: e.label,
                        to: a,
                    }];
                    let lasso = Lasso {
                        start,
                        prefix: prefix.clone(),
                        cycle,
                    };
                    add(dist[a] + weight(true, e.label), lasso, &mut out);
                }
            }
            // Cycles through other states: the cheapest from each edge out
            // (a cheap one may pass states without a self-loop, where the
            // team has one move only, and fail where a dearer one holds).
            for e in state.edges.iter().filter(|e| possible(e.label)) {
                let t = e.target.index();
                if t == a {
                    continue;
                }
                let (back, back_via) = ways(ba, &[t], possible, weight);
                if back[a] == u32::MAX {
                    continue;
                }
                let w = weight(looped(ba, a), e.label) + back[a];
                let mut cycle = vec![Step {
                    from: a,
                    label: e.label,
                    to: t,
                }];
                cycle.extend(steps_to(&back_via, a, &[t]));
                let lasso = Lasso {
                    start,
                    prefix: prefix.clone(),
                    cycle,
                };
                add(dist[a] + w, lasso, &mut out);
            }
        }
    }
    out.sort_by(|(a, x), (b, y)| {
        (a, x.prefix.len() + x.cycle.len(), x.start).cmp(&(
            b,
            y.prefix.len() + y.cycle.len(),
            y.start,
        ))
    });
    let mut seen = rustc_hash::FxHashSet::default();
    out.into_iter()
        .map(|(_, l)| l)
        .filter(|l| seen.insert(l.clone()))
        .take(MAX_LASSOS)
        .collect()
}

/// Plans guided by the automaton `ba`, from the router's start: each lasso
/// walked in turn, each walk that `accept` (the verifier) passes and that
/// is cheaper than the one before given to `found`. Stops with the
/// router's limits.
pub(crate) fn guided(
    router: &Router<'_, '_>,
    ba: &Buchi,
    accept: &mut dyn FnMut(&Walk) -> bool,
    found: &mut dyn FnMut(&Walk),
) {
    let guide = Guide::new(router, ba);
    let starts = guide.start_states();
    let alpha = router.mission.objective.suffix_weight as u128;
    let mut best: Option<u128> = None;
    let mut after = 0;
    let possible = |label: Cube| possible(router.mission, router.atoms, label);
    for lasso in lassos(ba, &starts, &possible) {
        if router.stopped() || after > AFTER_FIRST {
            break;
        }
        after += usize::from(best.is_some());
        // With robots next to what a step of one move demands, then
        // parking robots ahead on what the next state's self-loop
        // demands, then neither.
        let walked = guide
            .walk(&lasso, false, true)
            .or_else(|| guide.walk(&lasso, true, false))
            .or_else(|| {
                guide
                    .one_move_after(&lasso)
                    .then(|| guide.walk(&lasso, false, false))
                    .flatten()
            });
        let objective = |w: &Walk| w.prefix_cost as u128 * 1000 + alpha * w.cycle_cost as u128;
        let mut offer = |walk: Option<Walk>, best: &mut Option<u128>| {
            let Some(mut walk) = walk else { return };
            if best.is_none_or(|b| objective(&walk) < b) && accept(&walk) {
                walk.at = std::time::Instant::now();
                *best = Some(objective(&walk));
                found(&walk);
            }
        };
        offer(walked, &mut best);
        // Then two variants, each given out when cheaper: the prefix
        // parking robots on all the cycle's demands at once (one
        // assignment for them all), and the cycle walked once as the
        // prefix (folded into the cycle where it ends as the cycle does):
        // one robot may serve the demands in turn, where the prefix's own
        // label asks for robots on all of them.
        for variant in [joint(&lasso, &possible), rounds(&lasso)] {
            if router.stopped() {
                break;
            }
            let walk = variant.and_then(|l| {
                guide
                    .walk(&l, false, true)
                    .or_else(|| guide.walk(&l, false, false))
            });
            offer(walk, &mut best);
        }
    }
}

/// The lasso with its cycle walked once as its prefix too; `None` when its
/// prefix is that already or empty (the lassos have that variant).
fn rounds(lasso: &Lasso) -> Option<Lasso> {
    (!lasso.prefix.is_empty() && lasso.prefix != lasso.cycle).then(|| Lasso {
        prefix: lasso.cycle.clone(),
        ..lasso.clone()
    })
}

/// The lasso with its prefix's last step asking also for every atom its
/// cycle's steps demand, when some configuration may make them all true;
/// `None` without a prefix, or when that asks for nothing more.
fn joint(lasso: &Lasso, possible: &dyn Fn(Cube) -> bool) -> Option<Lasso> {
    let last = lasso.prefix.last()?;
    let pos = lasso.cycle.iter().fold(0, |a, s| a | s.label.pos);
    let label = last.label.and(Cube { pos, neg: 0 })?;
    if label == last.label || !possible(label) {
        return None;
    }
    let mut out = lasso.clone();
    out.prefix.last_mut()?.label = label;
    Some(out)
}

/// The atoms of the task followed by, for each, the atom "a robot of its
/// own within one move of its regions" (its regions and their neighbours,
/// at [`Near::around`]) and "... on a neighbour, off its regions" (at
/// [`Near::beside`]): what a step before a step of one move asks for, so
/// that the one move can make the next label true. Empty past 64 bits.
struct Near {
    atoms: Vec<crate::model::atoms::Atom>,
    /// The task's atom count: the first bit of the atoms "around".
    around: usize,
}

impl Near {
    /// The first bit of the atoms "beside".
    fn beside(&self) -> usize {
        2 * self.around
    }
}

fn near_atoms(mission: &ltlteam_env::Mission, atoms: &[crate::model::atoms::Atom]) -> Near {
    let n = atoms.len();
    if 3 * n > 64 || atoms.iter().any(|a| a.is_compound()) {
        return Near {
            atoms: Vec::new(),
            around: n,
        };
    }
    let regions = mission.environment.regions.len();
    let mut out = atoms.to_vec();
    let spread = |a: &crate::model::atoms::Atom, own: bool| {
        let mut inside = vec![false; regions];
        for &r in &a.regions {
            inside[r] = true;
        }
        let mut near = inside.clone();
        for class in &mission.classes {
            for &r in &a.regions {
                for &(t, _) in &class.adjacency[r] {
                    near[t.index()] = true;
                }
            }
        }
        let regions: Vec<usize> = (0..regions)
            .filter(|&r| near[r] && (own || !inside[r]))
            .collect();
        crate::model::atoms::Atom {
            regions,
            ..a.clone()
        }
    };
    out.extend(atoms.iter().map(|a| spread(a, true)));
    out.extend(atoms.iter().map(|a| spread(a, false)));
    Near {
        atoms: out,
        around: n,
    }
}

/// The last configuration of `trail` and the one before it, looked for in
/// `earlier` (what came before `trail`) when `trail` has only one.
fn tail<'a>(
    trail: &'a [Vec<u16>],
    earlier: &'a [Vec<u16>],
) -> Option<(&'a [u16], Option<&'a [u16]>)> {
    let (last, rest) = trail.split_last()?;
    let before = rest.last().or_else(|| earlier.iter().rev().nth(1));
    Some((last, before.map(Vec::as_slice)))
}

/// The automaton and the router that walk its lassos.
struct Guide<'r, 'c, 's> {
    router: &'r Router<'c, 's>,
    ba: &'r Buchi,
    near: Near,
}

impl<'r, 'c, 's> Guide<'r, 'c, 's> {
    fn new(router: &'r Router<'c, 's>, ba: &'r Buchi) -> Self {
        let near = near_atoms(router.mission, router.atoms);
        Guide { router, ba, near }
    }

    /// The states the start's letter leads to.
    fn start_states(&self) -> Vec<usize> {
        self.ba
            .targets(self.ba.initial, self.letter(&self.router.starts))
            .into_iter()
            .map(|s| s as usize)
            .collect()
    }

    /// The letter of a configuration.
    fn letter(&self, config: &[u16]) -> u64 {
        let regions: Vec<u32> = config.iter().map(|&r| r as u32).collect();
        robots_letter(self.router.mission, self.router.atoms, &regions)
    }

    /// The labels of the self-loops of state `s`.
    fn loops(&self, s: usize) -> Vec<Cube> {
        self.ba.states[s]
            .edges
            .iter()
            .filter(|e| e.target.index() == s)
            .map(|e| e.label)
            .collect()
    }

    /// The self-loop the team holds while it moves in state `s`, among
    /// those whose demands the letter `held` meets (their robots stay
    /// put; `u64::MAX`: any): one that demands nothing and forbids least,
    /// else the one of fewest literals; `None` when there is none (one
    /// move only).
    fn transit(&self, s: usize, held: u64) -> Option<Cube> {
        self.loops(s)
            .into_iter()
            .filter(|c| held & c.pos == c.pos)
            .min_by_key(|c| (c.pos != 0, c.literals(), c.pos, c.neg))
    }

    /// [`Guide::transit`] for a move from the configuration `x`.
    fn transit_at(&self, s: usize, x: &[u16]) -> Option<Cube> {
        self.transit(s, self.letter(x))
    }

    /// Whether the configurations `ys` after one in state `from` take the
    /// step to `target`: every one but the last makes a self-loop of
    /// `from` true, the last makes `target` true.
    fn fits(&self, ys: &[Vec<u16>], from: usize, target: Cube) -> bool {
        let Some((last, way)) = ys.split_last() else {
            return false;
        };
        let loops = self.loops(from);
        target.matches(self.letter(last))
            && way.iter().all(|y| {
                let l = self.letter(y);
                loops.iter().any(|c| c.matches(l))
            })
    }

    /// The target `label` of a step to state `to`, with the atoms that
    /// the self-loop held in `to` demands (robots already there stay
    /// while the team moves on), where they agree.
    fn ahead(&self, label: Cube, to: usize) -> Cube {
        let held = Cube {
            pos: self.transit(to, u64::MAX).map_or(0, |t| t.pos),
            neg: 0,
        };
        label.and(held).unwrap_or(label)
    }

    /// The passable regions of each robot for a move from `x` holding the
    /// self-loop `transit`: where the self-loop lets it (and, when `open`
    /// says so, the regions `open` gives it), its own place, and for the
    /// robots that hold the self-loop's demands (standing on them in `x`),
    /// their place only, which the others keep off.
    fn passable(
        &self,
        x: &[u16],
        transit: Option<Cube>,
        open: &dyn Fn(usize, usize) -> bool,
    ) -> Option<Vec<Vec<bool>>> {
        let router = self.router;
        let mission = router.mission;
        let n = x.len();
        let mut pinned = vec![false; n];
        if let Some(t) = transit.filter(|t| t.pos != 0) {
            let held = Cube { pos: t.pos, neg: 0 };
            for p in demands(router.atoms, held) {
                // One robot of the atom's on one of its regions, not
                // pinned already (an item per robot the atom needs).
                let i = (0..n).find(|&i| {
                    !pinned[i] && p.counts(mission, i) && p.regions.contains(&(x[i] as usize))
                })?;
                pinned[i] = true;
            }
        }
        let mut kept = vec![false; router.allowed.first().map_or(0, Vec::len)];
        for i in (0..n).filter(|&i| pinned[i]) {
            kept[x[i] as usize] = true;
        }
        Some(
            (0..n)
                .map(|i| {
                    (0..kept.len())
                        .map(|r| {
                            if pinned[i] {
                                return r == x[i] as usize;
                            }
                            !kept[r]
                                && (router.allowed[i][r]
                                    && (!self.forbids(transit, i, r) || open(i, r))
                                    || r == x[i] as usize)
                        })
                        .collect()
                })
                .collect(),
        )
    }

    /// Whether region `r` is one that robot `i` may not pass in the
    /// self-loop `transit` (its presence makes a negated atom true).
    fn forbids(&self, transit: Option<Cube>, i: usize, r: usize) -> bool {
        let router = self.router;
        transit.is_some_and(|t| router.spec.block_atoms[router.robot_block[i]][r] & t.neg != 0)
    }

    /// Whether some step of the lasso is followed by a step of one move
    /// (a state whose self-loops all demand atoms, or none).
    fn one_move_after(&self, lasso: &Lasso) -> bool {
        !self.near.atoms.is_empty()
            && lasso
                .prefix
                .iter()
                .chain(&lasso.cycle)
                .any(|s| self.transit(s.from, 0).is_none())
    }

    /// What a step to `target` also asks for when the next step, from
    /// state `next_from` to `next_label`, is of one move: for each atom
    /// the next label demands and `target` does not, a robot of its own
    /// within one move of it (beside it when `target` negates it). Bits
    /// of [`Near`]'s atoms; empty when the next state has a self-loop
    /// that demands nothing.
    fn lookahead(&self, target: Cube, next_from: usize, next_label: Cube) -> Cube {
        let none = Cube { pos: 0, neg: 0 };
        if self.near.atoms.is_empty() || self.transit(next_from, 0).is_some() {
            return none;
        }
        let n = self.near.around;
        let mut pos = 0u64;
        let mut bits = next_label.pos & !target.pos;
        while bits != 0 {
            let p = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            pos |= if target.neg >> p & 1 == 1 {
                1u64 << (self.near.beside() + p)
            } else {
                1u64 << (n + p)
            };
        }
        Cube { pos, neg: 0 }
    }

    /// The lasso as a walk of the team, or `None` when a step finds no way.
    /// `ahead`: robots park ahead on the next state's self-loop's demands;
    /// `near`: before a step of one move, robots stand next to what it
    /// demands ([`Guide::lookahead`]).
    fn walk(&self, lasso: &Lasso, ahead: bool, near: bool) -> Option<Walk> {
        let look = |target: Cube, next: Option<(usize, Cube)>| match next {
            Some((from, label)) if near => self.lookahead(target, from, label),
            _ => Cube { pos: 0, neg: 0 },
        };
        let ahead = |label: Cube, to: usize| {
            if ahead {
                self.ahead(label, to)
            } else {
                label
            }
        };
        let router = self.router;
        let close = lasso.cycle.last()?;
        let mut configs = vec![router.starts.clone()];
        // The target of prefix step k (the last one also makes the cycle's
        // last label true).
        let prefix_target = |k: usize| -> Option<Cube> {
            let step = lasso.prefix[k];
            if k + 1 == lasso.prefix.len() {
                step.label.and(close.label)
            } else {
                Some(step.label)
            }
        };
        for (k, step) in lasso.prefix.iter().enumerate() {
            let target = ahead(prefix_target(k)?, step.to);
            let next = if k + 1 < lasso.prefix.len() {
                Some((lasso.prefix[k + 1].from, prefix_target(k + 1)?))
            } else {
                lasso.cycle.first().map(|s| (s.from, s.label))
            };
            let ys = self.step(tail(&configs, &[])?, step.from, target, look(target, next))?;
            configs.extend(ys);
        }
        let anchor = configs.last()?.clone();
        if lasso.prefix.is_empty() && !close.label.matches(self.letter(&anchor)) {
            return None;
        }
        let mut cycle = vec![anchor.clone()];
        let (_, rest) = lasso.cycle.split_last()?;
        for (j, step) in rest.iter().enumerate() {
            let target = ahead(step.label, step.to);
            // (The last step routes back to the anchor: no look ahead.)
            let next = rest.get(j + 1).map(|s| (s.from, s.label));
            let ys = self.step(
                tail(&cycle, &configs)?,
                step.from,
                target,
                look(target, next),
            )?;
            cycle.extend(ys);
        }
        let back = if cycle.last() == Some(&anchor) {
            vec![anchor.clone()]
        } else {
            self.route(cycle.last()?, close.from, &anchor)?
        };
        if !self.fits(&back, close.from, close.label) {
            return None;
        }
        cycle.extend(back);
        cycle.pop();
        // The same word in its cheapest shape: a prefix that ends as the
        // cycle does gives up its last configurations (`X` steps often
        // reach the anchor one move after the cycle's last).
        // (Not with `lasso: accepting`: the cycle must start where the run
        // is in the accepting state, as the lasso's does.)
        let mut prefix = configs;
        prefix.pop();
        if router.mission.objective.lasso == ltlteam_env::LassoMode::Free {
            crate::exact::teamrun::normalize(&mut prefix, &mut cycle);
        }
        prefix.push(cycle[0].clone());
        let configs = prefix;
        let anchor = cycle[0].clone();
        let n = anchor.len();
        let spec = router.spec;
        let class = |i: usize| router.mission.robots[i].class.index();
        let column = |cs: &[Vec<u16>], i: usize| -> Vec<u16> { cs.iter().map(|c| c[i]).collect() };
        let mut prefix_cost = 0u64;
        let mut cycle_cost = 0u64;
        let mut round = cycle.clone();
        round.push(anchor.clone());
        for i in 0..n {
            prefix_cost += crate::fleet::lns::path_cost(spec, class(i), &column(&configs, i));
            cycle_cost += crate::fleet::lns::path_cost(spec, class(i), &column(&round, i));
        }
        Some(Walk {
            configs,
            cycle,
            prefix_cost,
            cycle_cost,
            at: std::time::Instant::now(),
        })
    }

    /// The configurations after `x` (in state `from`) up to one that makes
    /// `target` true, every one before it holding a self-loop of `from`;
    /// the team parked on `extra`'s demands too when it can be (bits of
    /// [`Near`]'s atoms), else without them.
    /// `at`: the configuration the step starts from, and the one before it
    /// if any (robots stepping aside step back there when as near).
    fn step(
        &self,
        at: (&[u16], Option<&[u16]>),
        from: usize,
        target: Cube,
        extra: Cube,
    ) -> Option<Vec<Vec<u16>>> {
        if extra.pos != 0 {
            let asked = Cube {
                pos: target.pos | extra.pos,
                neg: target.neg,
            };
            if let Some(ys) = self.step_to(at, from, target, asked) {
                return Some(ys);
            }
        }
        self.step_to(at, from, target, target)
    }

    /// [`Guide::step`] with the team parked on `parked_on` (`target` and the
    /// atoms of [`Near`] beyond it).
    fn step_to(
        &self,
        (x, before): (&[u16], Option<&[u16]>),
        from: usize,
        target: Cube,
        parked_on: Cube,
    ) -> Option<Vec<Vec<u16>>> {
        let router = self.router;
        let mission = router.mission;
        let n = x.len();
        let transit = self.transit_at(from, x);
        // The team is parked on the target's demands; robots may pass
        // where the self-loop forbids when the target asks for a robot of
        // theirs there (they enter it last).
        let mut asked = vec![Vec::new(); n];
        for p in demands(router.atoms, target) {
            for (i, a) in asked.iter_mut().enumerate() {
                if p.counts(mission, i) {
                    a.extend(p.regions.iter().copied());
                }
            }
        }
        let allowed = self.passable(x, transit, &|i, r| asked[i].contains(&r))?;
        let parked = router
            .at(x.to_vec(), allowed)
            .came_from(before.map(<[u16]>::to_vec).unwrap_or_default());
        let parked = if parked_on == target {
            parked
        } else {
            parked.with_atoms(&self.near.atoms)
        };
        let (routed, goal, _) = parked.park_on(parked_on, &[], None, &mut |_| {})?;
        if parked.stopped() {
            return None;
        }
        // (A state without a self-loop fits one move only.)
        let ys = self.late(routed.configs, &goal, transit);
        if self.fits(&ys, from, target) {
            return Some(ys);
        }
        // Each robot kept to the way, but for its own goal.
        let ys = self.route(x, from, &goal)?;
        self.fits(&ys, from, target).then_some(ys)
    }

    /// The configurations after `x` (in state `from`) up to `goal`, each
    /// robot passing only where the self-loop of `from` lets it, but for
    /// its own goal, which it enters last.
    fn route(&self, x: &[u16], from: usize, goal: &[u16]) -> Option<Vec<Vec<u16>>> {
        let router = self.router;
        let n = x.len();
        let transit = self.transit_at(from, x);
        let allowed = self.passable(x, transit, &|i, r| r == goal[i] as usize)?;
        let sub = router.at(x.to_vec(), allowed);
        let to_goal: Vec<Vec<u64>> = (0..n).map(|i| sub.field(i, &[goal[i] as usize])).collect();
        if (0..n).any(|i| to_goal[i][x[i] as usize] == crate::model::assignment::INF) {
            return None;
        }
        let routed = if n >= PIBT_FIRST {
            sub.pibt(goal, &to_goal)
                .or_else(|| sub.prioritised(goal, &to_goal))
        } else {
            sub.prioritised(goal, &to_goal)
                .or_else(|| sub.pibt(goal, &to_goal))
        }?;
        let ys = self.late(routed.configs, goal, transit);
        (transit.is_some() || ys.len() == 1).then_some(ys)
    }

    /// The configurations of a route (`configs`, from the one before the
    /// step) after its first, with each robot whose goal the self-loop
    /// `transit` forbids it entering that goal at the last instant only
    /// (waiting where it was before), when no other robot needs that
    /// place meanwhile; a route of no move is the team staying once.
    fn late(&self, configs: Vec<Vec<u16>>, goal: &[u16], transit: Option<Cube>) -> Vec<Vec<u16>> {
        if configs.len() <= 1 {
            return configs;
        }
        let n = goal.len();
        let last = configs.len() - 1;
        let mut paths: Vec<Vec<u16>> = (0..n)
            .map(|i| configs.iter().map(|c| c[i]).collect())
            .collect();
        for i in 0..n {
            let g = goal[i];
            if !self.forbids(transit, i, g as usize) {
                continue;
            }
            // The instant it enters its goal for good.
            let enter = (0..=last)
                .rev()
                .take_while(|&t| paths[i][t] == g)
                .last()
                .unwrap_or(last);
            if enter == 0 || enter == last {
                continue;
            }
            let wait = paths[i][enter - 1];
            let free = (enter..last).all(|t| (0..n).all(|j| j == i || paths[j][t] != wait))
                && (0..n).all(|j| j == i || !(paths[j][last] == wait && paths[j][last - 1] == g));
            if free {
                for t in enter..last {
                    paths[i][t] = wait;
                }
            }
        }
        (1..=last)
            .map(|t| paths.iter().map(|p| p[t]).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::task::task_model;

    /// Every lasso is a chain from its start, and its cycle closes
    /// through an accepting state.
    fn well_formed(ba: &Buchi, l: &Lasso) {
        let mut at = l.start;
        for s in l.prefix.iter().chain(&l.cycle) {
            assert_eq!(s.from, at);
            assert!(ba.states[s.from]
                .edges
                .iter()
                .any(|e| e.label == s.label && e.target.index() == s.to));
            at = s.to;
        }
        let entry = l.cycle[0].from;
        assert_eq!(at, entry, "the cycle closes");
        assert!(l.cycle.iter().any(|s| ba.states[s.from].accepting));
    }

    #[test]
    fn a_label_that_puts_one_robot_in_two_places_is_not_possible() {
        let m = crate::testing::grid((5, 3), &[(2, 1), (0, 2)], true, "G F R1@c0_0", "1");
        let atoms: Vec<_> = ["R1@c0_0", "R1@c4_0", "c0_0", "R2@c4_0"]
            .iter()
            .map(|a| crate::model::atoms::resolve(&m, a).expect("an atom"))
            .collect();
        let cube = |pos: u64, neg: u64| Cube { pos, neg };
        let possible = |c: Cube| possible(&m, &atoms, c);
        assert!(possible(cube(0b0001, 0)));
        assert!(!possible(cube(0b0011, 0)), "R1 at two corners at once");
        assert!(possible(cube(0b0101, 0)), "R1 at c0_0 makes c0_0 true");
        assert!(
            !possible(cube(0b0001, 0b0100)),
            "R1 at c0_0 with nobody there"
        );
        assert!(possible(cube(0b1001, 0)), "two robots at two corners");
        // The automaton of two patrols of one robot has an edge meeting
        // both at once; the lassos walked never take it.
        let two = crate::testing::grid((5, 3), &[(2, 1)], true, "G F R1@c0_0 & G F R1@c4_0", "1");
        let model = task_model(&two, None).expect("a model");
        let ba = &model.automaton;
        let both = |c: Cube| c.pos.count_ones() == 2;
        let never = |c: Cube| crate::fleet::guided::possible(&two, &model.atoms, c);
        let spec = model.team(&two);
        let router = Router::new(&two, &spec, ba, &model.atoms, &Default::default());
        let starts = Guide::new(&router, ba).start_states();
        let steps = |l: &Lasso| {
            l.prefix
                .iter()
                .chain(&l.cycle)
                .map(|s| s.label)
                .collect::<Vec<_>>()
        };
        assert!(lassos(ba, &starts, &|_| true)
            .iter()
            .any(|l| steps(l).into_iter().any(both)));
        let walked = lassos(ba, &starts, &never);
        assert!(!walked.is_empty());
        assert!(walked.iter().all(|l| !steps(l).into_iter().any(both)));
    }

    #[test]
    fn a_next_step_is_walked_as_one_move_and_the_plan_verifies() {
        // A robot leaves `c` right after entering it, and `a` and `e` are
        // visited again and again: a state without a self-loop.
        let m = crate::testing::five("G (c -> X !c) & G F c & G F e");
        let model = task_model(&m, None).expect("a model");
        let ba = &model.automaton;
        let spec = model.team(&m);
        let router = Router::new(&m, &spec, ba, &model.atoms, &Default::default());
        let guide = Guide::new(&router, ba);
        let starts = guide.start_states();
        let all = lassos(ba, &starts, &|_| true);
        assert!(!all.is_empty());
        for l in &all {
            well_formed(ba, l);
        }
        assert!(
            all.iter().any(|l| l
                .cycle
                .iter()
                .any(|s| guide.transit(s.from, u64::MAX).is_none())),
            "some lasso passes a state without a self-loop"
        );
        let alpha = m.objective.suffix_weight;
        let mut found = Vec::new();
        let mut accept =
            |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(alpha), true).is_ok();
        guided(&router, ba, &mut accept, &mut |w| found.push(w.clone()));
        let w = found.last().expect("a verified walk");
        // In the cycle, whoever enters `c` is elsewhere at the next
        // configuration.
        let c = m.environment.region("c").expect("c").index() as u16;
        let round: Vec<&Vec<u16>> = w.cycle.iter().chain(&w.cycle[..1]).collect();
        for pair in round.windows(2) {
            for i in 0..pair[0].len() {
                assert!(
                    !(pair[0][i] == c && pair[1][i] == c),
                    "robot {i} stays in c"
                );
            }
        }
    }

    #[test]
    fn before_a_step_of_one_move_a_robot_stands_next_to_what_it_demands() {
        // When `a` holds, `b` (or the far `c`) must hold at the next step,
        // and never both `a` and `b`: a robot beside `b` as the other
        // enters `a` lets the cycle swing between them, with nobody sent
        // to `c`.
        let task = "G F c2_1 & G F c5_1 & G !(c2_1 & c5_1) & G (c2_1 -> X (c5_1 | c7_2))";
        let m = crate::testing::grid((8, 3), &[(0, 0), (7, 0), (0, 2)], false, task, "1");
        let model = task_model(&m, None).expect("a model");
        let ba = &model.automaton;
        let spec = model.team(&m);
        let router = Router::new(&m, &spec, ba, &model.atoms, &Default::default());
        let guide = Guide::new(&router, ba);
        let starts = guide.start_states();
        let alpha = m.objective.suffix_weight;
        let verified = |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(alpha), true).is_ok();
        let cost = |w: &Walk| w.prefix_cost * 1000 + alpha * w.cycle_cost;
        // Without looking ahead, the cheapest verified walk.
        let before = lassos(ba, &starts, &|_| true)
            .iter()
            .flat_map(|l| [guide.walk(l, false, false), guide.walk(l, true, false)])
            .flatten()
            .filter(|w| verified(w))
            .map(|w| cost(&w))
            .min()
            .expect("a walk without looking ahead");
        let mut found = Vec::new();
        guided(&router, ba, &mut |w: &Walk| verified(w), &mut |w| {
            found.push(w.clone())
        });
        let w = found.last().expect("a verified walk");
        assert!(cost(w) < before, "{} against {before}", cost(w));
        let c = m.environment.region("c7_2").expect("c7_2").index() as u16;
        assert!(w.cycle.iter().all(|x| !x.contains(&c)), "nobody holds c");
        // Two robots swing, a move each way: four moves a round.
        assert_eq!(w.cycle.len(), 2);
        assert_eq!(w.cycle_cost, 4000);
    }

    #[test]
    fn one_robot_that_must_leave_a_at_once_serves_a_and_b_in_turn() {
        // R1 between a and b, R2 five moves from b: R1 swinging m–a–m–b
        // from where it stands (four moves a round) beats R2 walking to b
        // while R1 swings in and out of a (six and two): the lasso through
        // the state that waits for b after leaving a, not the one that
        // asks for b one move after a.
        let m = crate::testing::path(
            &["a", "m", "b", "p1", "p2", "p3", "p4", "s"],
            &[],
            &["m", "s"],
            "G (a -> X !a) & G F a & G F b",
        );
        let model = task_model(&m, None).expect("a model");
        let ba = &model.automaton;
        let spec = model.team(&m);
        let router = Router::new(&m, &spec, ba, &model.atoms, &Default::default());
        let alpha = m.objective.suffix_weight;
        let verified = |w: &Walk| crate::check::verify_plan(&m, None, &w.plan(alpha), true).is_ok();
        let mut found = Vec::new();
        guided(&router, ba, &mut |w: &Walk| verified(w), &mut |w| {
            found.push(w.clone())
        });
        let w = found.last().expect("a verified walk");
        assert_eq!((w.prefix_cost, w.cycle_cost), (0, 4000));
    }

    #[test]
    fn a_robot_enters_a_region_the_way_forbids_at_the_last_move() {
        // `!d U (d & ...)`-like steps: robot 0 walks a -> d while the way
        // forbids d; it reaches d at the second move but the route lasts
        // three, so it waits in c.
        let m = crate::testing::path(&["a", "b", "c", "d", "e"], &[], &["b", "e"], "F d");
        crate::testing::with_router(&m, |router, model| {
            let guide = Guide::new(router, &model.automaton);
            let d = m.environment.region("d").expect("d").index() as u16;
            let bit = model
                .atoms
                .iter()
                .position(|a| a.regions == [d as usize])
                .expect("the atom d");
            let transit = Some(Cube::literal(bit, false));
            let r = |n: &str| m.environment.region(n).expect("a region").index() as u16;
            let configs = vec![
                vec![r("b"), r("e")],
                vec![r("c"), r("e")],
                vec![r("d"), r("e")],
                vec![r("d"), r("e")],
            ];
            let ys = guide.late(configs, &[r("d"), r("e")], transit);
            assert_eq!(
                ys,
                vec![
                    vec![r("c"), r("e")],
                    vec![r("c"), r("e")],
                    vec![r("d"), r("e")]
                ]
            );
        })
    }
}
