//! First plans for meetings: tasks that ask for several regions taken at
//! one instant, again and again (`G F (a & b)`: two robots meet, a convoy
//! waits at three gates), beside visits (`G F a`, a meeting of one
//! region), things to reach once (`F a`) and regions never entered
//! (`G !a`); read off the task's conjunction like [`crate::visits::tours`], which
//! hands such tasks here.
//!
//! The team moves in rounds, one a meeting. In a round the robots on a
//! region of the meeting stay there, the robots nearest the other regions
//! (a minimum-cost assignment) walk to them, and the rest wait where they
//! are; the round ends when the last has arrived, and at that instant the
//! meeting holds. The walks of a round are those of
//! [`crate::visits::timed_walks`]: one robot at a time in space and time, or, in a
//! crowd, all at once. Waiting costs nothing (the objective counts moves),
//! so rounds cost no more than the robots' walks between their meetings.
//!
//! The cycle plays the meetings' rounds in one order (each next the one
//! cheapest to reach, played without walking from where the last leaves
//! the robots), then a round takes everyone back to where the cycle began:
//! where that played order leaves the robots. The prefix makes the
//! once-visits (rounds of one region) and walks there.
//!
//! The bound: every region of a meeting is visited again and again in any
//! team run of the task, so the tours' bound for those visits holds
//! ([`crate::visits::tours`]). The plan goes to the verifier like every other.

use crate::limits::Limits;
use crate::model::atoms::Atom;
use crate::model::distances::UNREACHABLE;
use crate::outcome::Walk;
use crate::visits::shape::Visits;
use crate::visits::space::{allowed_of, forbidden_start, Metrics, Nearest, Toured};
use crate::visits::timed_walks::{walk_team, walk_team_at_once, Leg};
use ltlteam_env::Mission;

/// `names` followed by the name of each group of `groups` once a part.
fn with_parts(names: &[String], groups: &[Vec<Atom>], group_names: &[String]) -> Vec<String> {
    let parts = groups
        .iter()
        .zip(group_names)
        .flat_map(|(g, name)| std::iter::repeat_n(name.clone(), g.len()));
    names.iter().cloned().chain(parts).collect()
}

/// Fields kept for the walks at most (then dropped all at once).
const KEPT_FIELDS: usize = 2048;

/// Who goes where in a round: (robot, region) pairs.
type Moves = Vec<(usize, usize)>;

/// A region to take in a round and the robots whose presence counts.
#[derive(Clone, Debug)]
struct Spot {
    at: usize,
    eligible: Vec<bool>,
}

/// Where the robots are, and the walks so far.
struct Walked {
    configs: Vec<Vec<u16>>,
    cost: u64,
}

impl Walked {
    fn at(&self) -> Vec<usize> {
        let last = self.configs.last().expect("a configuration");
        last.iter().map(|&r| r as usize).collect()
    }

    /// Appends a round's configurations (its first is the last so far).
    fn extend(&mut self, (configs, cost): (Vec<Vec<u16>>, u64)) {
        self.configs.extend(configs.into_iter().skip(1));
        self.cost += cost;
    }
}

/// A plan for the meetings (and visits) `v` of `mission`; `None` when a
/// round finds no walk or a limit stops it.
pub(crate) fn plan(mission: &Mission, v: &Visits, limits: &Limits) -> Option<Toured> {
    let env = &mission.environment;
    let n = mission.robots.len();
    if env.regions.len() > u16::MAX as usize || n == 0 {
        return None;
    }
    let allowed = allowed_of(mission, &v.never);
    if let Some(never) = forbidden_start(mission, &allowed) {
        return Some(never);
    }
    // The bound, and whether every region can be reached at all: the
    // visits of every meeting's regions.
    let relaxed = relaxation(v);
    let bound = match crate::visits::tours::plan(mission, &relaxed, limits) {
        Some(Toured::Never(reason)) => return Some(Toured::Never(reason)),
        Some(Toured::Plan(_, bound)) => bound,
        None => 0,
    };
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    // Goals held for good: each by a robot of its own (a minimum-cost
    // assignment from the starts), which walks there first and never
    // leaves; the others keep off the held regions, and the rounds are
    // theirs.
    let mut allowed = allowed;
    let hold = holders(mission, v, &starts, &mut allowed)?;
    let allowed = allowed;
    let metrics = Metrics::new(mission, &allowed);
    let mut near = Nearest::new(mission, &allowed, &metrics, &starts);
    let (rounds, once) = match spots(mission, v, &mut near, &hold)? {
        Ok(spots) => spots,
        Err(never) => return Some(never),
    };
    // Each spot's distance field, per metric.
    let field = |m: usize, at: usize| metrics.list[m].field(&[at]);
    let fields = |spots: &[Spot]| -> Vec<Vec<Box<[u32]>>> {
        spots
            .iter()
            .map(|s| (0..metrics.list.len()).map(|m| field(m, s.at)).collect())
            .collect()
    };
    let round_fields: Vec<Vec<Vec<Box<[u32]>>>> = rounds.iter().map(|r| fields(r)).collect();
    let once_fields: Vec<Vec<Vec<Box<[u32]>>>> = once.iter().map(|r| fields(r)).collect();
    if limits.reached(0, 0).is_some() {
        return None;
    }
    let mut at = starts.clone();
    for (i, h) in hold.iter().enumerate() {
        if let Some(h) = *h {
            at[i] = h;
        }
    }
    let once_order = once_order(v, &once, &once_fields, &metrics.of, &mut at)?;
    let order = round_order(&rounds, &round_fields, &metrics.of, &mut at, limits)?;
    let home = at;
    // The order improved on the cycle itself, from the homes and back.
    let back: Vec<Box<[u32]>> = (0..n)
        .map(|i| metrics.list[metrics.of[i]].field(&[home[i]]))
        .collect();
    let cycle = Cycle {
        home: &home,
        rounds: &rounds,
        fields: &round_fields,
        back: &back,
        metric_of: &metrics.of,
    };
    let order = cycle.improved(order, limits);
    // The walks: the prefix through the once-visits to the homes, the
    // cycle through the rounds and back home.
    let walker = Walker {
        mission,
        allowed: &allowed,
        metrics: &metrics,
        hold: &hold,
        known: Default::default(),
        limits,
    };
    let walk = |from: &[usize], ends: &[usize], first: &[usize]| walker.walk(from, ends, first);
    let play =
        |walked: &mut Walked, spots: &[Spot], f: &[Vec<Box<[u32]>>]| walker.play(walked, spots, f);
    let to_u16 = |c: &[usize]| c.iter().map(|&r| r as u16).collect::<Vec<u16>>();
    let mut prefix = Walked {
        configs: vec![to_u16(&starts)],
        cost: 0,
    };
    let holding: Vec<usize> = (0..n)
        .filter(|&i| hold[i].is_some_and(|h| h != starts[i]))
        .collect();
    if !holding.is_empty() {
        let mut ends = starts.clone();
        for &i in &holding {
            ends[i] = hold[i].expect("a holder");
        }
        prefix.extend(walk(&starts, &ends, &holding)?);
    }
    for &k in &once_order {
        play(&mut prefix, &once[k], &once_fields[k])?;
    }
    let from = prefix.at();
    if from != home {
        let movers: Vec<usize> = (0..n).filter(|&i| from[i] != home[i]).collect();
        prefix.extend(walk(&from, &home, &movers)?);
    }
    let mut cycle = Walked {
        configs: vec![to_u16(&home)],
        cost: 0,
    };
    for &r in &order {
        if limits.reached(0, 0).is_some() {
            return None;
        }
        play(&mut cycle, &rounds[r], &round_fields[r])?;
    }
    let from = cycle.at();
    if from != home {
        let movers: Vec<usize> = (0..n).filter(|&i| from[i] != home[i]).collect();
        cycle.extend(walk(&from, &home, &movers)?);
    }
    let mut round = cycle.configs;
    if round.len() > 1 {
        round.pop();
    }
    Some(Toured::Plan(
        Walk {
            configs: prefix.configs,
            cycle: round,
            prefix_cost: prefix.cost,
            cycle_cost: cycle.cost,
            at: std::time::Instant::now(),
        },
        bound,
    ))
}

/// The team's walks between rounds: the walks' fields by (metric, end),
/// kept across the rounds (most robots wait where they were).
struct Walker<'a> {
    mission: &'a Mission,
    allowed: &'a [Vec<bool>],
    metrics: &'a Metrics,
    hold: &'a [Option<usize>],
    known: std::cell::RefCell<crate::visits::timed_walks::Fields>,
    limits: &'a Limits,
}

impl Walker<'_> {
    /// The team from `from` to `ends`, the robots `first` first (after the
    /// holders, who are pinned): configurations and cost.
    fn walk(
        &self,
        from: &[usize],
        ends: &[usize],
        first: &[usize],
    ) -> Option<(Vec<Vec<u16>>, u64)> {
        let (mission, allowed, metrics, hold, limits) = (
            self.mission,
            self.allowed,
            self.metrics,
            self.hold,
            self.limits,
        );
        let n = mission.robots.len();
        let dists: Vec<&crate::model::distances::Distances> = metrics.list.iter().collect();
        {
            let mut known = self.known.borrow_mut();
            if known.len() > KEPT_FIELDS {
                known.clear();
            }
            for i in 0..n {
                let key = (metrics.of[i], ends[i]);
                known
                    .entry(key)
                    .or_insert_with(|| metrics.list[key.0].field(&[key.1]));
            }
        }
        let known = self.known.borrow();
        let legs: Vec<Leg> = ends
            .iter()
            .map(|&end| Leg {
                waypoints: Vec::new(),
                end,
            })
            .collect();
        // Holders first and pinned (they never step aside), then the
        // robots that move, then the others.
        let mut order: Vec<usize> = (0..n).filter(|&i| hold[i].is_some()).collect();
        let pinned = order.len();
        order.extend(first.iter().copied().filter(|&i| hold[i].is_none()));
        let rest: Vec<usize> = (0..n).filter(|i| !order.contains(i)).collect();
        order.extend(rest);
        walk_team(
            mission,
            allowed,
            &dists,
            &metrics.of,
            from,
            &legs,
            order,
            pinned,
            Some(&known),
            limits,
        )
        .or_else(|| {
            walk_team_at_once(
                mission,
                allowed,
                &dists,
                &metrics.of,
                from,
                ends,
                Some(&known),
                limits,
            )
        })
    }

    /// One round: `spots` assigned from where the team is, walked there.
    fn play(&self, walked: &mut Walked, spots: &[Spot], f: &[Vec<Box<[u32]>>]) -> Option<()> {
        let from = walked.at();
        let (moves, _) = assigned(&from, spots, f, &self.metrics.of)?;
        let mut ends = from.clone();
        let mut movers = Vec::new();
        for &(i, s) in &moves {
            ends[i] = s;
            if from[i] != s {
                movers.push(i);
            }
        }
        if movers.is_empty() {
            return Some(());
        }
        walked.extend(self.walk(&from, &ends, &movers)?);
        Some(())
    }
}

/// The rounds' spots and the once-rounds' spots.
type Spots = (Vec<Vec<Spot>>, Vec<Vec<Spot>>);

/// The rounds' spots (each meeting's regions, distinct, each the one of
/// its atom nearest the robots it counts; then each visit's) and the
/// once-rounds' (once-visits, then each chain's places in its order),
/// holders eligible for their own region only. `None` when an atom has no
/// region a robot may reach; an error when a meeting needs more robots
/// than the team has.
fn spots(
    mission: &Mission,
    v: &Visits,
    near: &mut Nearest<'_>,
    hold: &[Option<usize>],
) -> Option<Result<Spots, Toured>> {
    let n = mission.robots.len();
    let counted = |atom: &Atom| -> Vec<bool> { (0..n).map(|i| atom.counts(mission, i)).collect() };
    // Each meeting's regions, distinct, each the one of its atom nearest
    // the robots it counts.
    let mut rounds: Vec<Vec<Spot>> = Vec::new();
    for (k, meeting) in v.meetings.iter().enumerate() {
        let mut spots: Vec<Spot> = Vec::new();
        for atom in meeting {
            let taken: Vec<usize> = spots.iter().map(|s| s.at).collect();
            let at = near.region(atom, &|r| taken.contains(&r))?;
            spots.push(Spot {
                at,
                eligible: counted(atom),
            });
        }
        if spots.len() > n {
            return Some(Err(Toured::Never(format!(
                "'{}' asks for {} regions taken at once, and the team has {n} robots",
                v.meeting_names[k],
                spots.len()
            ))));
        }
        rounds.push(spots);
    }
    let single = |atom: &Atom, near: &mut Nearest<'_>| -> Option<Vec<Spot>> {
        Some(vec![Spot {
            at: near.region(atom, &|_| false)?,
            eligible: counted(atom),
        }])
    };
    for atom in &v.forever {
        rounds.push(single(atom, near)?);
    }
    // Once-visits, then each chain's places in its order: rounds played
    // one after the other, so each place of a chain is reached after the
    // one before.
    let mut once: Vec<Vec<Spot>> = v
        .once
        .iter()
        .chain(v.chains.iter().flatten())
        .map(|a| single(a, near))
        .collect::<Option<_>>()?;
    // Holders take no spot but their own.
    for spot in rounds.iter_mut().flatten().chain(once.iter_mut().flatten()) {
        for (i, h) in hold.iter().enumerate() {
            if h.is_some_and(|h| h != spot.at) {
                spot.eligible[i] = false;
            }
        }
    }
    Some(Ok((rounds, once)))
}

/// The task with each meeting's regions as visits of their own and each
/// sequence's places as once-visits: what every plan of the rounds also
/// visits, whose tours' bound holds for the task.
fn relaxation(v: &Visits) -> Visits {
    Visits {
        forever: v
            .forever
            .iter()
            .chain(v.meetings.iter().flatten())
            .cloned()
            .collect(),
        meetings: Vec::new(),
        meeting_names: Vec::new(),
        once: v
            .once
            .iter()
            .chain(v.chains.iter().flatten())
            .cloned()
            .collect(),
        chains: Vec::new(),
        chain_names: Vec::new(),
        names: [
            with_parts(&v.names[0], &v.meetings, &v.meeting_names),
            with_parts(&v.names[1], &v.chains, &v.chain_names),
            v.names[2].clone(),
        ],
        ..v.clone()
    }
}

/// For each robot, the region it holds for good (`F G`), if any: each held
/// goal gets a robot of its own by a minimum-cost assignment from the
/// starts, and the other robots' `allowed` regions lose the held ones.
/// `None` when a goal has no region or robot, or a robot starts on another's
/// goal.
fn holders(
    mission: &Mission,
    v: &Visits,
    starts: &[usize],
    allowed: &mut [Vec<bool>],
) -> Option<Vec<Option<usize>>> {
    let n = mission.robots.len();
    let mut hold: Vec<Option<usize>> = vec![None; n];
    if v.held.is_empty() {
        return Some(hold);
    }
    let m0 = Metrics::new(mission, allowed);
    let mut near0 = Nearest::new(mission, allowed, &m0, starts);
    let mut spots: Vec<Spot> = Vec::new();
    for atom in &v.held {
        let taken: Vec<usize> = spots.iter().map(|s| s.at).collect();
        let at = near0.region(atom, &|r| taken.contains(&r))?;
        spots.push(Spot {
            at,
            eligible: (0..n).map(|i| atom.counts(mission, i)).collect(),
        });
    }
    let f: Vec<Vec<Box<[u32]>>> = spots
        .iter()
        .map(|s| m0.list.iter().map(|d| d.field(&[s.at])).collect())
        .collect();
    for (i, r) in assigned(starts, &spots, &f, &m0.of)?.0 {
        hold[i] = Some(r);
    }
    drop(near0);
    let held: Vec<usize> = hold.iter().flatten().copied().collect();
    for (i, row) in allowed.iter_mut().enumerate() {
        for &h in &held {
            if hold[i] != Some(h) {
                row[h] = false;
            }
        }
    }
    if (0..n).any(|i| !allowed[i][starts[i]]) {
        return None;
    }
    Some(hold)
}

/// The once-visits' order: each next the cheapest to reach of the singles
/// left and the chains' next places, played without walking from `at`
/// (left where they leave the robots).
fn once_order(
    v: &Visits,
    once: &[Vec<Spot>],
    once_fields: &[Vec<Vec<Box<[u32]>>>],
    metric_of: &[usize],
    at: &mut [usize],
) -> Option<Vec<usize>> {
    let mut heads: Vec<std::ops::Range<usize>> = (0..v.once.len()).map(|k| k..k + 1).collect();
    let mut first = v.once.len();
    for c in &v.chains {
        heads.push(first..first + c.len());
        first += c.len();
    }
    let mut once_order: Vec<usize> = Vec::with_capacity(once.len());
    while heads.iter().any(|h| !h.is_empty()) {
        let mut best: Option<(u64, usize, Moves)> = None;
        for (k, h) in heads.iter().enumerate().filter(|(_, h)| !h.is_empty()) {
            let Some((moves, cost)) =
                assigned(at, &once[h.start], &once_fields[h.start], metric_of)
            else {
                continue;
            };
            if best.as_ref().is_none_or(|b| cost < b.0) {
                best = Some((cost, k, moves));
            }
        }
        let (_, k, moves) = best?;
        for (i, s) in moves {
            at[i] = s;
        }
        once_order.push(heads[k].start);
        heads[k].start += 1;
    }
    Some(once_order)
}

/// The order of the rounds, each next the cheapest to play, without walking
/// from `at` (left where they leave the robots: their homes).
fn round_order(
    rounds: &[Vec<Spot>],
    round_fields: &[Vec<Vec<Box<[u32]>>>],
    metric_of: &[usize],
    at: &mut [usize],
    limits: &Limits,
) -> Option<Vec<usize>> {
    let mut order: Vec<usize> = Vec::with_capacity(rounds.len());
    let mut left: Vec<usize> = (0..rounds.len()).collect();
    while !left.is_empty() {
        let mut best: Option<(u64, usize, Moves)> = None;
        for (k, &r) in left.iter().enumerate() {
            let Some((moves, cost)) = assigned(at, &rounds[r], &round_fields[r], metric_of) else {
                continue;
            };
            if best.as_ref().is_none_or(|b| cost < b.0) {
                best = Some((cost, k, moves));
            }
            if cost == 0 {
                break;
            }
        }
        let (_, k, moves) = best?;
        for (i, s) in moves {
            at[i] = s;
        }
        order.push(left.remove(k));
        if order.len() % 16 == 0 && limits.reached(0, 0).is_some() {
            return None;
        }
    }
    Some(order)
}

/// Rounds times robots the order's local search may evaluate, at most
/// (an estimate costs about as much as its rounds times the team).
const ORDER_BUDGET: usize = 4_000_000;

/// Orders of a stretch this long at most are tried by the local search.
const ORDER_WINDOW: usize = 8;

/// The cycle's rounds, for the local search on their order.
struct Cycle<'a> {
    home: &'a [usize],
    rounds: &'a [Vec<Spot>],
    fields: &'a [Vec<Vec<Box<[u32]>>>],
    /// Per robot, the field from its home.
    back: &'a [Box<[u32]>],
    metric_of: &'a [usize],
}

impl Cycle<'_> {
    /// The cycle's cost in distances for the rounds in `order`: each
    /// round's assignment from where the last left the robots, then every
    /// robot home. `None` when a round has no assignment.
    fn estimate(&self, order: &[usize]) -> Option<u64> {
        let mut at = self.home.to_vec();
        let mut total = 0u64;
        for &r in order {
            let (moves, cost) = assigned(&at, &self.rounds[r], &self.fields[r], self.metric_of)?;
            total += cost;
            for (i, s) in moves {
                at[i] = s;
            }
        }
        for (i, &a) in at.iter().enumerate() {
            let d = self.back[i][a];
            if d == UNREACHABLE {
                return None;
            }
            total += d as u64;
        }
        Some(total)
    }

    /// `order` after moves of one round to a place a few rounds away and
    /// reversals of short stretches, each kept while it lowers the
    /// estimate (Or-opt and 2-opt on the rounds), within
    /// [`ORDER_BUDGET`].
    fn improved(&self, mut order: Vec<usize>, limits: &Limits) -> Vec<usize> {
        let q = order.len();
        let Some(mut best) = self.estimate(&order) else {
            return order;
        };
        let mut evaluations = 0usize;
        let budget = ORDER_BUDGET / (q * self.home.len()).max(1);
        let mut improved = true;
        while improved {
            improved = false;
            for i in 0..q {
                for j in i + 1..q.min(i + ORDER_WINDOW + 1) {
                    if evaluations >= budget || limits.reached(0, 0).is_some() {
                        return order;
                    }
                    let mut moved = order.clone();
                    let r = moved.remove(i);
                    moved.insert(j, r);
                    let mut reversed = order.clone();
                    reversed[i..=j].reverse();
                    evaluations += 2;
                    for candidate in [moved, reversed] {
                        if let Some(c) = self.estimate(&candidate) {
                            if c < best {
                                best = c;
                                order = candidate;
                                improved = true;
                            }
                        }
                    }
                }
            }
        }
        order
    }
}

/// Who takes which spot from the regions `at`: a robot standing on a spot
/// it counts for stays there, the other spots go to the other robots by a
/// minimum-cost assignment of their distances. The pairs (robot, region)
/// and their cost; `None` when some spot has no robot left that can get
/// there.
fn assigned(
    at: &[usize],
    spots: &[Spot],
    fields: &[Vec<Box<[u32]>>],
    metric_of: &[usize],
) -> Option<(Moves, u64)> {
    let n = at.len();
    let mut pairs: Moves = Vec::new();
    let mut busy = vec![false; n];
    let mut open: Vec<usize> = Vec::new();
    for (k, s) in spots.iter().enumerate() {
        match (0..n).find(|&i| !busy[i] && at[i] == s.at && s.eligible[i]) {
            Some(i) => {
                busy[i] = true;
                pairs.push((i, s.at));
            }
            None => open.push(k),
        }
    }
    if open.is_empty() {
        return Some((pairs, 0));
    }
    let free: Vec<usize> = (0..n).filter(|&i| !busy[i]).collect();
    let cost: Vec<Vec<u64>> = open
        .iter()
        .map(|&k| {
            free.iter()
                .map(|&i| {
                    let d = fields[k][metric_of[i]][at[i]];
                    if !spots[k].eligible[i] || d == UNREACHABLE {
                        crate::model::assignment::INF
                    } else {
                        d as u64
                    }
                })
                .collect()
        })
        .collect();
    let chosen = crate::model::assignment::assignment(&cost)?;
    let mut total = 0u64;
    for (row, &k) in open.iter().enumerate() {
        let c = cost[row][chosen[row]];
        if c >= crate::model::assignment::INF {
            return None;
        }
        total += c;
        let i = free[chosen[row]];
        pairs.push((i, spots[k].at));
        busy[i] = true;
    }
    // A robot that takes no spot but stands on one it does not count for
    // would share the region with the robot coming there: not this way.
    if (0..n).any(|j| !busy[j] && pairs.iter().any(|&(_, s)| at[j] == s)) {
        return None;
    }
    Some((pairs, total))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(k: usize, starts: &[(usize, usize)], task: &str) -> Mission {
        crate::testing::grid((k, k), starts, true, task, "1")
    }

    /// Two meetings far apart and a region never entered: the rounds'
    /// plan passes the verifier, and its bound is at most its objective.
    #[test]
    fn rounds_make_every_meeting_and_pass_the_verifier() {
        let task = "G F (c0_4 & c1_4) & G F (c4_0 & c4_1) & G F c2_2 & G !c2_3 & F c0_0";
        let m = grid(5, &[(0, 1), (1, 0), (3, 3)], task);
        let v = crate::visits::shape::shape(&m).expect("a task of meetings");
        assert_eq!(v.meetings.len(), 2);
        let Some(Toured::Plan(s, bound)) = plan(&m, &v, &Limits::default()) else {
            panic!("no plan");
        };
        let p = s.plan(m.objective.suffix_weight);
        let check = crate::check::to_check(&m, &p);
        crate::check::verify::verify(&m, &check).expect("verified");
        assert!(bound <= p.objective, "{bound} > {}", p.objective);
        assert!(bound > 0);
    }

    /// A meeting of more regions than robots never holds.
    #[test]
    fn a_meeting_larger_than_the_team_is_infeasible() {
        let m = grid(4, &[(0, 0), (1, 0)], "G F (c0_3 & c1_3 & c2_3)");
        let v = crate::visits::shape::shape(&m).unwrap();
        match plan(&m, &v, &Limits::default()) {
            Some(Toured::Never(reason)) => assert!(reason.contains("3 regions"), "{reason}"),
            _ => panic!("expected infeasible"),
        }
    }
}
