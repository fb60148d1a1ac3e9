//! Repair, speed first: keep the old plan's future where it still holds,
//! or rejoin it by a detour (after P_MAS_TG's local revision, Guo and
//! Dimarogonas: reuse the old run and splice in the cheapest detour back
//! to it). The detour to a configuration of the old future is planned one
//! robot at a time in space and time (prioritized planning: each robot's
//! cheapest path avoiding the regions and passages the robots before it
//! hold at each step, then waiting at its goal); every candidate, the old
//! future behind the detour, is checked by the revision's verifier, and
//! the cheapest that holds is the repair.

use ltlteam_env::{Mission, RegionId};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A team path: configurations from the first to the last (robot order);
/// the verifier gives its cost.
pub(crate) struct Detour {
    pub configs: Vec<Vec<RegionId>>,
}

/// Robot `i`'s cheapest costs to `goal` from every region (its class's
/// moves are symmetric), `None` where it cannot get there.
fn distances_to(mission: &Mission, robot: usize, goal: RegionId) -> Vec<Option<u64>> {
    crate::model::distances::class_costs(mission, robot, goal)
        .into_iter()
        .map(|d| (d < crate::model::assignment::INF).then_some(d))
        .collect()
}

/// The fewest moves robot `i` needs from `a` to `b`, `None` when it cannot
/// get there.
fn hops(mission: &Mission, i: usize, a: RegionId, b: RegionId) -> Option<usize> {
    let class = mission.class_of(i);
    let mut seen = vec![usize::MAX; mission.environment.regions.len()];
    let mut queue = std::collections::VecDeque::from([a]);
    seen[a.index()] = 0;
    while let Some(r) = queue.pop_front() {
        if r == b {
            return Some(seen[r.index()]);
        }
        for &(q, _) in &class.adjacency[r.index()] {
            if seen[q.index()] == usize::MAX {
                seen[q.index()] = seen[r.index()] + 1;
                queue.push_back(q);
            }
        }
    }
    None
}

/// Lower bounds on detours from `from`: each robot's cheapest costs from
/// its region, computed once for every target.
pub(crate) struct DetourBounds {
    from_robot: Vec<Vec<u64>>,
}

impl DetourBounds {
    /// The costs of every robot from its region of `from`.
    pub(crate) fn new(mission: &Mission, from: &[RegionId]) -> DetourBounds {
        DetourBounds {
            from_robot: (0..from.len())
                .map(|i| crate::model::distances::class_costs(mission, i, from[i]))
                .collect(),
        }
    }

    /// A lower bound on any detour to `to`: the sum of each robot's own
    /// cheapest cost, `None` when some robot cannot get there.
    pub(crate) fn to(&self, to: &[RegionId]) -> Option<u64> {
        let mut total = 0u64;
        for (d, r) in self.from_robot.iter().zip(to) {
            let x = d[r.index()];
            if x >= crate::model::assignment::INF {
                return None;
            }
            total = total.saturating_add(x);
        }
        Some(total)
    }
}

/// A collision-free team path from `from` to `to`, robots planned in
/// order, each at most `horizon` steps, entering only regions `open` (the
/// task tolerates someone there); `None` when the order finds none.
pub(crate) fn detour(
    mission: &Mission,
    from: &[RegionId],
    to: &[RegionId],
    open: &[bool],
    horizon: usize,
    stop: &dyn Fn() -> bool,
) -> Option<Detour> {
    let n = from.len();
    let regions = mission.environment.regions.len();
    // Time enough for twice the longest robot's own way and a wait for
    // each other robot, within the cap given.
    let mut longest = 0;
    for i in 0..n {
        longest = longest.max(hops(mission, i, from[i], to[i])?);
    }
    let horizon = horizon.min(2 * longest + n + 8);
    // held[t][r]: region r is held at step t by a robot planned before.
    let mut held: Vec<Vec<bool>> = vec![vec![false; regions]; horizon + 1];
    // Moves made at step t (from, to), against swaps.
    let mut moves: Vec<Vec<(u32, u32)>> = vec![Vec::new(); horizon + 1];
    // From which step a robot rests at its goal, for good.
    let mut rests: Vec<(u32, usize)> = Vec::new();
    let mut paths: Vec<Vec<RegionId>> = Vec::new();
    for i in 0..n {
        // The limits hold between robots.
        if stop() {
            return None;
        }
        let class = mission.class_of(i);
        let env = &mission.environment;
        let h = distances_to(mission, i, to[i]);
        h[from[i].index()]?;
        let goal = to[i].0;
        // A robot resting at its goal from step a on: nobody after it may
        // pass there after a.
        let free_from = |t: usize, r: u32| rests.iter().all(|&(g, a)| g != r || t < a);
        let may_rest = |a: usize| {
            (a..=horizon).all(|t| !held[t][goal as usize])
                && (class.may_stay(env, to[i]) || a == horizon)
        };
        // Space-time Dijkstra on (region, step), cost then step.
        let idx = |r: u32, t: usize| t * regions + r as usize;
        let mut best: Vec<u64> = vec![u64::MAX; regions * (horizon + 1)];
        let mut back: Vec<u32> = vec![u32::MAX; regions * (horizon + 1)];
        let mut heap = BinaryHeap::new();
        let s = from[i].0;
        if held[0][s as usize] {
            return None;
        }
        best[idx(s, 0)] = 0;
        heap.push(Reverse((h[s as usize].unwrap_or(0), 0u64, 0usize, s)));
        let mut found = None;
        while let Some(Reverse((_, c, t, r))) = heap.pop() {
            if best[idx(r, t)] != c {
                continue;
            }
            if r == goal && may_rest(t) {
                found = Some((t, c));
                break;
            }
            if t == horizon {
                continue;
            }
            let stay = class
                .may_stay(env, RegionId(r))
                .then_some((RegionId(r), 0u64));
            for (q, mc) in stay
                .into_iter()
                .chain(class.adjacency[r as usize].iter().copied())
            {
                let nt = t + 1;
                if (q.0 != r && !open[q.index()]) || held[nt][q.index()] || !free_from(nt, q.0) {
                    continue;
                }
                if q.0 != r && moves[t].contains(&(q.0, r)) {
                    continue;
                }
                let nc = c.saturating_add(mc);
                let k = idx(q.0, nt);
                if nc < best[k] {
                    best[k] = nc;
                    back[k] = r;
                    let f = nc.saturating_add(h[q.index()].unwrap_or(u64::MAX / 4));
                    heap.push(Reverse((f, nc, nt, q.0)));
                }
            }
        }
        let (arrive, _) = found?;
        let mut path = vec![goal; arrive + 1];
        let mut r = goal;
        for t in (1..=arrive).rev() {
            let p = back[idx(r, t)];
            path[t - 1] = p;
            r = p;
        }
        for t in 0..=horizon {
            let at = path.get(t).copied().unwrap_or(goal);
            held[t][at as usize] = true;
            if t < horizon {
                let next = path.get(t + 1).copied().unwrap_or(goal);
                if next != at {
                    moves[t].push((at, next));
                }
            }
        }
        rests.push((goal, arrive));
        paths.push(path.into_iter().map(RegionId).collect());
    }
    let len = paths.iter().map(Vec::len).max().unwrap_or(1);
    // Everyone waits at its goal until the last arrives; a goal that does
    // not allow staying must be reached last.
    for (i, p) in paths.iter().enumerate() {
        if p.len() < len && !mission.class_of(i).may_stay(&mission.environment, to[i]) {
            return None;
        }
    }
    let configs = (0..len)
        .map(|t| {
            paths
                .iter()
                .map(|p| p.get(t).copied().unwrap_or(*p.last().expect("a path")))
                .collect()
        })
        .collect();
    Some(Detour { configs })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn corridor() -> Mission {
        let text = "environment:\n  regions: [a, b, c, d]\n  edges: [[a, b], [b, c], [c, d]]\nrobots:\n  - {name: R1, start: a}\n  - {name: R2, start: d}\ntask: G F a\n";
        ltlteam_env::parse_mission(text).expect("a mission")
    }

    #[test]
    fn two_robots_pass_each_other_only_where_there_is_room() {
        let m = corridor();
        let r = |n: &str| m.environment.region(n).expect("a region");
        // In a corridor they cannot swap ends.
        assert!(detour(
            &m,
            &[r("a"), r("d")],
            &[r("d"), r("a")],
            &[true; 4],
            12,
            &|| false
        )
        .is_none());
        // One steps aside for the other.
        let d = detour(
            &m,
            &[r("a"), r("d")],
            &[r("b"), r("c")],
            &[true; 4],
            12,
            &|| false,
        )
        .expect("a detour");
        assert_eq!(d.configs.len(), 2);
        assert_eq!(d.configs.last().expect("a last"), &vec![r("b"), r("c")]);
        assert_eq!(
            DetourBounds::new(&m, &[r("a"), r("d")]).to(&[r("b"), r("c")]),
            Some(2000)
        );
    }
}
