//! The tours walked: the team moves through each robot's share, all at once
//! in space and time ([`crate::visits::timed_walks`]), or one robot at a
//! time as the fallback ([`crate::fleet::shuttle::walk_through`]).

use crate::fleet::shuttle::walk_through;
use crate::limits::Limits;
use crate::model::distances::Distances;
use crate::outcome::Walk;
use crate::visits::vrp::{Problem, Share};
use ltlteam_env::Mission;

/// Where robots may walk: per robot its regions, and its distances.
pub(crate) struct Space<'a> {
    pub(crate) allowed: &'a [Vec<bool>],
    pub(crate) distances: &'a [&'a Distances],
    pub(crate) metric_of: &'a [usize],
}
/// What the team's walks are made over: the prefix's space, and the
/// cycle's (off the regions held for good, but each holder's own).
pub(crate) struct Walks<'a> {
    pub(crate) mission: &'a Mission,
    pub(crate) prefix: Space<'a>,
    pub(crate) cycle: Space<'a>,
    pub(crate) starts: &'a [usize],
    /// The items' fields by (metric, region), when the spaces' metrics
    /// are the items'.
    pub(crate) known: Option<&'a crate::visits::timed_walks::Fields>,
    pub(crate) limits: &'a Limits,
}
/// The team's moves for the shares: in the prefix each robot walks its
/// path to its home, in the cycle its tour.
pub(crate) fn walk_all(w: &Walks<'_>, p: &Problem, mut shares: Vec<Share>) -> Option<Walk> {
    let (mission, allowed, starts) = (w.mission, w.prefix.allowed, w.starts);
    let n = starts.len();
    // Homes: the tour rotated to the item nearest the path's end.
    for (i, share) in shares.iter_mut().enumerate() {
        let (_, entry) = p.prefix(i, share);
        share.tour.rotate_left(entry);
    }
    let region = |a: usize| p.items[a].at;
    let mut home: Vec<usize> = (0..n)
        .map(|i| {
            let s = &shares[i];
            match (s.held.or(s.tour.first().copied()), s.path.last()) {
                (Some(a), _) => region(a),
                (None, Some(&a)) => region(a),
                (None, None) => starts[i],
            }
        })
        .collect();
    // Two homes in one region: the later robot rests elsewhere on its
    // tour.
    for i in 0..n {
        if (0..i).all(|j| home[j] != home[i]) {
            continue;
        }
        let tour = &mut shares[i].tour;
        let free = (1..tour.len()).find(|&k| (0..i).all(|j| home[j] != region(tour[k])));
        let k = free?;
        tour.rotate_left(k);
        home[i] = region(tour[0]);
    }
    let alpha = p.alpha as u128;
    let objective = |s: &Walk| s.prefix_cost as u128 * 1000 + alpha * s.cycle_cost as u128;
    let together = walk_together(w, p, &shares, &home);
    // Small teams: also one robot at a time, the cheaper kept (not with
    // goals held: a holder may not step aside).
    let holding = shares.iter().any(|s| s.held.is_some());
    let alone = match &together {
        _ if holding => None,
        Some(_) if n > ALONE_TOO => None,
        _ => walk_alone(mission, p, allowed, starts, &shares, &home),
    };
    match (together, alone) {
        (Some(t), Some(a)) => Some(if objective(&a) < objective(&t) { a } else { t }),
        (t, a) => t.or(a),
    }
}
/// The items' fields are kept for the walks up to this many entries.
pub(crate) const KEPT_FIELD_ENTRIES: usize = 32 << 20;
/// Teams of at most this many robots are also walked one robot at a time.
pub(crate) const ALONE_TOO: usize = 64;
/// The walks all at once ([`crate::visits::timed_walks`]): the prefix from the
/// starts through the paths to the homes, the cycle's round through the
/// tours from the homes and back.
pub(crate) fn walk_together(
    w: &Walks<'_>,
    p: &Problem,
    shares: &[Share],
    home: &[usize],
) -> Option<Walk> {
    use crate::visits::timed_walks::{walk_team, Leg};
    let (mission, starts, limits) = (w.mission, w.starts, w.limits);
    let team_within = |space: &Space<'_>,
                       from: &[usize],
                       legs: &[Leg],
                       order: Vec<usize>,
                       pinned,
                       limits: &Limits| {
        walk_team(
            mission,
            space.allowed,
            space.distances,
            space.metric_of,
            from,
            legs,
            order,
            pinned,
            w.known,
            limits,
        )
    };
    let team = |space: &Space<'_>, from: &[usize], legs: &[Leg], order: Vec<usize>, pinned| {
        team_within(space, from, legs, order, pinned, limits)
    };
    let n = starts.len();
    let region = |a: usize| p.items[a].at;
    let legs: Vec<Leg> = (0..n)
        .map(|i| Leg {
            waypoints: shares[i].path.iter().map(|&a| region(a)).collect(),
            end: home[i],
        })
        .collect();
    // Robots whose start is another's home leave first; then the longest
    // walks.
    let homes: rustc_hash::FxHashSet<usize> = home.iter().copied().collect();
    let far = |i: usize| {
        let s = &shares[i];
        s.held
            .or(s.tour.first().copied())
            .or(s.path.last().copied())
            .map_or(0, |a| p.s(i, a))
    };
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| {
        let blocks = homes.contains(&starts[i]) && home[i] != starts[i];
        (
            !blocks,
            std::cmp::Reverse((legs[i].waypoints.len(), far(i))),
            i,
        )
    });
    // In a crowd no order may give walks for all: without once-visits on
    // the way, every robot goes home at once instead, after the walks one
    // by one had a fifth of the time left (under a time limit).
    let straight = legs.iter().all(|l| l.waypoints.is_empty());
    let capped = match limits.deadline {
        Some(d) if straight => {
            let now = std::time::Instant::now();
            Limits {
                deadline: Some(now + d.saturating_duration_since(now) / 5),
                ..limits.clone()
            }
        }
        _ => limits.clone(),
    };
    let (configs, prefix_cost) =
        team_within(&w.prefix, starts, &legs, order, 0, &capped).or_else(|| {
            if !straight {
                return None;
            }
            let space = &w.prefix;
            crate::visits::timed_walks::walk_team_at_once(
                mission,
                space.allowed,
                space.distances,
                space.metric_of,
                starts,
                home,
                w.known,
                limits,
            )
        })?;
    let legs: Vec<Leg> = (0..n)
        .map(|i| Leg {
            waypoints: shares[i].tour.iter().skip(1).map(|&a| region(a)).collect(),
            end: home[i],
        })
        .collect();
    // Holders first (they stay: the others keep clear of them), then the
    // longest tours.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| {
        (
            shares[i].held.is_none(),
            std::cmp::Reverse(legs[i].waypoints.len()),
            i,
        )
    });
    let holders = shares.iter().filter(|s| s.held.is_some()).count();
    let (mut round, cycle_cost) = team(&w.cycle, home, &legs, order, holders)?;
    if round.len() > 1 {
        round.pop();
    }
    Some(Walk {
        configs,
        cycle: round,
        prefix_cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}
/// The walks one robot at a time, the others resting.
pub(crate) fn walk_alone(
    mission: &Mission,
    p: &Problem,
    allowed: &[Vec<bool>],
    starts: &[usize],
    shares: &[Share],
    home: &[usize],
) -> Option<Walk> {
    let n = starts.len();
    let region = |a: usize| p.items[a].at;
    let mut now: Vec<u16> = starts.iter().map(|&r| r as u16).collect();
    let mut configs: Vec<Vec<u16>> = Vec::new();
    let mut prefix_cost = 0u64;
    let mut waiting: Vec<usize> = (0..n)
        .filter(|&i| !shares[i].path.is_empty() || home[i] != starts[i])
        .collect();
    while !waiting.is_empty() {
        let mut moved = false;
        let mut k = 0;
        while k < waiting.len() {
            let i = waiting[k];
            if now
                .iter()
                .enumerate()
                .any(|(j, &r)| j != i && r as usize == home[i])
            {
                k += 1;
                continue;
            }
            let targets: Vec<[usize; 1]> = shares[i].path.iter().map(|&a| [region(a)]).collect();
            let targets: Vec<&[usize]> = targets.iter().map(|t| &t[..]).collect();
            let walked = walk_through(mission, allowed, &now, i, &targets, home[i], true)
                .or_else(|| walk_through(mission, allowed, &now, i, &targets, home[i], false));
            match walked {
                Some((cost, steps)) => {
                    prefix_cost += cost;
                    configs.extend(steps);
                    now[i] = home[i] as u16;
                    waiting.remove(k);
                    moved = true;
                }
                None if targets.is_empty() && now[i] as usize == home[i] => {
                    waiting.remove(k);
                    moved = true;
                }
                None => k += 1,
            }
        }
        if !moved && !waiting.is_empty() {
            return None;
        }
    }
    configs.push(now.clone());
    let mut cycle: Vec<Vec<u16>> = Vec::new();
    let mut cycle_cost = 0u64;
    for i in 0..n {
        let tour = &shares[i].tour;
        if tour.len() < 2 {
            continue;
        }
        let targets: Vec<[usize; 1]> = tour[1..].iter().map(|&a| [region(a)]).collect();
        let targets: Vec<&[usize]> = targets.iter().map(|t| &t[..]).collect();
        let (cost, steps) = walk_through(mission, allowed, &now, i, &targets, home[i], true)
            .or_else(|| walk_through(mission, allowed, &now, i, &targets, home[i], false))?;
        cycle_cost += cost;
        cycle.extend(steps);
    }
    if cycle.is_empty() {
        cycle.push(now);
    }
    Some(Walk {
        configs,
        cycle,
        prefix_cost,
        cycle_cost,
        at: std::time::Instant::now(),
    })
}
