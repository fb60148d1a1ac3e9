//! First plans for visits, read off the task's conjunction instead of its
//! automaton: robots walk closed tours through what the task asks to visit
//! forever (`G F a`), pass what it asks to reach once (`F a`) on their way
//! there, and never enter what it forbids (`G !a`).
//!
//! A task over hundreds of atoms (surveillance of hundreds of regions) has
//! no automaton whose letters hold its atoms, and a task with many `F` or
//! `G F` parts makes the product's search slow to its first plan; both are
//! conjunctions that say all there is to know without an automaton.
//!
//! Each part's atom becomes an item: one region where it holds (the one
//! nearest the robots it counts) and those robots. Items are handed out
//! to robots, each robot's once-items ordered into a path from its start
//! and its forever-items into a closed tour, by the local search of
//! vehicle routing: nearest-neighbour construction, 2-opt within a tour
//! (Croes, "A Method for Solving Traveling-Salesman Problems", Operations
//! Research 1958) and relocation of single items between robots, each move
//! kept when it lowers the objective (prefix + suffix weight × cycle).
//!
//! The team then moves one robot at a time, the others resting (a robot in
//! the walker's way steps aside, [`crate::fleet::shuttle::walk_through`]): in the
//! prefix each robot in turn walks from its start through its path to its
//! home on its tour; in the cycle each in turn walks its tour from home
//! and back. The objective counts moves, not time, so walking in turn costs
//! nothing, and nobody ever shares a region or swaps. The plan then goes
//! to the verifier like every other.
//!
//! The lower bound ([`crate::visits::vrp::bound`]) holds for every team run: the robots' walks
//! through the prefix and one round of the cycle hold a spanning tree of
//! the starts and items, and the cycle alone a spanning forest of the
//! forever-items with at most one tree a robot.

use crate::limits::Limits;
use crate::model::distances::{Distances, UNREACHABLE};
use crate::visits::shape::{Kind, Visits};
use crate::visits::space::{allowed_of, forbidden_start, never, Metrics, Nearest, Toured};
use crate::visits::tour_walks::{walk_all, Space, Walks, KEPT_FIELD_ENTRIES};
use crate::visits::vrp::{bound, search, Item, Problem, BROKEN};
use ltlteam_env::Mission;
use rustc_hash::FxHashMap;

/// A plan for the visits `v` of `mission`. `None` when a walk finds no
/// way or a limit stops it.
pub fn plan(mission: &Mission, v: &Visits, limits: &Limits) -> Option<Toured> {
    let env = &mission.environment;
    let n = mission.robots.len();
    let regions = env.regions.len();
    if regions > u16::MAX as usize || n == 0 {
        return None;
    }
    let allowed = allowed_of(mission, &v.never);
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    if let Some(never) = forbidden_start(mission, &allowed) {
        return Some(never);
    }
    let m0 = Metrics::new(mission, &allowed);
    let mut near0 = Nearest::new(mission, &allowed, &m0, &starts);
    let mut items = match items_of(mission, v, &mut near0)? {
        Ok(items) => items,
        Err(never) => return Some(never),
    };
    let holders = items.iter().filter(|x| x.kind == Kind::Held).count();
    // The regions held are taken for good: the others keep off them (the
    // holders walk to their own).
    let held_regions: Vec<usize> = items
        .iter()
        .filter(|x| x.kind == Kind::Held)
        .map(|x| x.at)
        .collect();
    let restricted = without(&allowed, &held_regions);
    let m2 = if holders == 0 {
        None
    } else {
        Some(Metrics::new(mission, &restricted))
    };
    let metrics = m2.as_ref().unwrap_or(&m0);
    if limits.reached(0, 0).is_some() {
        return None;
    }
    // Distances between items, and from the starts (a held region, off
    // the metric, is a source of its own).
    let k = items.len();
    let mut between = vec![Vec::new(); metrics.list.len()];
    // The items' fields, kept for the walks (where the map is not too
    // large for them, and without goals held: then the walks' metrics are
    // these).
    let keep = holders == 0 && k * regions * metrics.list.len() <= KEPT_FIELD_ENTRIES;
    let mut kept: crate::visits::timed_walks::Fields = FxHashMap::default();
    let mut from_start = vec![vec![UNREACHABLE; k]; n];
    for (m, dist) in metrics.list.iter().enumerate() {
        let mut table = vec![UNREACHABLE; k * k];
        for (a, item) in items.iter().enumerate() {
            let field = if item.kind == Kind::Held {
                let mut plus = restricted[metrics.first[m]].clone();
                plus[item.at] = true;
                dist.with_allowed(plus).field(&[item.at])
            } else {
                dist.field(&[item.at])
            };
            for (b, other) in items.iter().enumerate() {
                table[a * k + b] = field[other.at];
            }
            if keep {
                kept.insert((m, item.at), field.clone());
            }
            if holders == 0 {
                for i in (0..n).filter(|&i| metrics.of[i] == m) {
                    from_start[i][a] = field[starts[i]];
                }
            }
            if a % 64 == 0 && limits.reached(0, 0).is_some() {
                return None;
            }
        }
        between[m] = table;
    }
    // With goals held, the prefix may pass where they are held later: its
    // distances from the starts are the unrestricted ones.
    if holders > 0 {
        unrestricted_from_starts(&m0, &items, &starts, &mut from_start, limits)?;
    }
    // Robots that cannot reach an item are not eligible for it.
    for (a, item) in items.iter_mut().enumerate() {
        item.eligible.retain(|&i| from_start[i][a] != UNREACHABLE);
        if item.eligible.is_empty() {
            return None;
        }
    }
    let problem = Problem {
        items,
        between,
        from_start,
        metric_of: metrics.of.clone(),
        alpha: mission.objective.suffix_weight,
    };
    // With goals held, only the cycle's forest holds on these distances
    // (the prefix may pass where goals are held later), beside the
    // assignment bound of the held goals.
    let bound = if holders == 0 {
        bound(&problem, n, true)
    } else {
        bound(&problem, (n - holders).max(1), false)
            .max(crate::bounds::hold_bound::hold_bound(mission).unwrap_or(0))
    };
    let shares = search(&problem, n, limits)?;
    // A share with a leg no walk joins has no walk.
    if (0..n).any(|i| problem.cost(i, &shares[i]) >= BROKEN as u128) {
        return None;
    }
    // The walks: holders over the regions the others keep off, and their
    // own.
    let mut walk_allowed = restricted;
    let mut own: Vec<Distances> = Vec::new();
    let mut walk_metric = metrics.of.clone();
    for (a, item) in problem
        .items
        .iter()
        .enumerate()
        .filter(|(_, x)| x.kind == Kind::Held)
    {
        let Some(i) = shares.iter().position(|s| s.held == Some(a)) else {
            continue;
        };
        walk_allowed[i][item.at] = true;
        own.push(metrics.list[metrics.of[i]].with_allowed(walk_allowed[i].clone()));
        walk_metric[i] = metrics.list.len() + own.len() - 1;
    }
    let dists: Vec<&Distances> = metrics.list.iter().chain(&own).collect();
    let prefix_dists: Vec<&Distances> = m0.list.iter().collect();
    let walks = Walks {
        mission,
        prefix: Space {
            allowed: &allowed,
            distances: &prefix_dists,
            metric_of: &m0.of,
        },
        cycle: Space {
            allowed: &walk_allowed,
            distances: &dists,
            metric_of: &walk_metric,
        },
        starts: &starts,
        known: keep.then_some(&kept),
        limits,
    };
    let routed = walk_all(&walks, &problem, shares)?;
    Some(Toured::Plan(routed, bound))
}

/// Each robot's distances to the items from its start on the metrics
/// `m0` (into `from_start`); `None` when a limit stops it.
fn unrestricted_from_starts(
    m0: &Metrics,
    items: &[Item],
    starts: &[usize],
    from_start: &mut [Vec<u32>],
    limits: &Limits,
) -> Option<()> {
    for (m, dist) in m0.list.iter().enumerate() {
        for (a, item) in items.iter().enumerate() {
            let field = dist.field(&[item.at]);
            for i in (0..starts.len()).filter(|&i| m0.of[i] == m) {
                from_start[i][a] = field[starts[i]];
            }
        }
        if limits.reached(0, 0).is_some() {
            return None;
        }
    }
    Some(())
}

/// Each robot's `allowed` regions without the regions `taken`.
fn without(allowed: &[Vec<bool>], taken: &[usize]) -> Vec<Vec<bool>> {
    allowed
        .iter()
        .map(|row| {
            let mut row = row.clone();
            for &h in taken {
                row[h] = false;
            }
            row
        })
        .collect()
}

/// The items of the visits `v`: held goals first, each at a region of its
/// own, then each visit's region nearest the robots it counts (one item
/// for visits of the same region by the same robots; none for a visit a
/// held goal makes). `None` for held goals that share their regions (not
/// for tours); an error for a visit that can never be made.
fn items_of(
    mission: &Mission,
    v: &Visits,
    near0: &mut Nearest<'_>,
) -> Option<Result<Vec<Item>, Toured>> {
    let n = mission.robots.len();
    // Held items first, each at a region of its own.
    let mut items: Vec<Item> = Vec::new();
    for (k, atom) in v.held.iter().enumerate() {
        let taken: Vec<usize> = items.iter().map(|x| x.at).collect();
        match near0.region(atom, &|r| taken.contains(&r)) {
            Some(at) => items.push(Item {
                at,
                kind: Kind::Held,
                eligible: (0..n).filter(|&i| atom.counts(mission, i)).collect(),
            }),
            // Held goals that share their regions: not for tours.
            None if atom.regions.iter().any(|r| taken.contains(r)) => return None,
            None => return Some(Err(never(&v.names[Kind::Held as usize][k]))),
        }
    }
    let atoms = v
        .forever
        .iter()
        .enumerate()
        .map(|(k, a)| (a, Kind::Forever, k))
        .chain(v.once.iter().enumerate().map(|(k, a)| (a, Kind::Once, k)));
    for (atom, kind, k) in atoms {
        let counted: Vec<usize> = (0..n).filter(|&i| atom.counts(mission, i)).collect();
        // A visit where a goal is held by robots it counts is made.
        let made = items.iter().any(|x| {
            x.kind == Kind::Held
                && atom.regions.binary_search(&x.at).is_ok()
                && x.eligible.iter().all(|i| counted.binary_search(i).is_ok())
        });
        if made {
            continue;
        }
        let Some(at) = near0.region(atom, &|_| false) else {
            return Some(Err(never(&v.names[kind as usize][k])));
        };
        let same = items
            .iter_mut()
            .find(|x| x.kind != Kind::Held && x.at == at && x.eligible == counted);
        match same {
            Some(x) => {
                if kind == Kind::Forever {
                    x.kind = Kind::Forever;
                }
            }
            None => items.push(Item {
                at,
                kind,
                eligible: counted,
            }),
        }
    }
    Some(Ok(items))
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::six as mission;

    #[test]
    fn a_tour_serves_every_visit_and_passes_the_verifier() {
        let m = mission("G F b & G F c & G F d & G F e");
        let v = crate::visits::shape::shape(&m).expect("visits");
        let Some(Toured::Plan(routed, bound)) = plan(&m, &v, &Limits::default()) else {
            panic!("no plan");
        };
        let check = crate::check::verify::PlanToCheck {
            robots: vec!["R1".into(), "R2".into()],
            prefix: names(&m, &routed.configs[..routed.configs.len() - 1]),
            suffix: names(&m, &routed.cycle),
            suffix_cycles: 1,
            claimed: None,
            revision: None,
        };
        let verified = crate::check::verify::verify(&m, &check).expect("verified");
        let objective = verified.prefix_cost as u128 * 1000 + 1000 * verified.suffix_cost as u128;
        assert!(bound <= objective, "{bound} > {objective}");
        assert!(bound > 0);
    }

    fn names(m: &Mission, cs: &[Vec<u16>]) -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|&r| m.environment.regions[r as usize].name.clone())
                    .collect()
            })
            .collect()
    }
}
