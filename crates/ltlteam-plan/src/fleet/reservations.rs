//! Space-time reservations of routed paths, and the cheapest path in space
//! and time around them (safe intervals).

use crate::model::assignment::INF;
use crate::model::team::TeamSpec;
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Space-time reservations of the robots routed so far; a robot's path
/// may be taken out again (the large-neighbourhood search does).
#[derive(Default)]
pub(crate) struct Reservations {
    /// Per region, the times it is taken, sorted (twice when claimed
    /// twice).
    times: FxHashMap<u16, Vec<u32>>,
    /// (from, to, time of arrival): a robot crossed that border then.
    crossing: FxHashMap<(u16, u16, u32), u32>,
    /// Regions taken for good from a time on (a parked robot).
    parked: FxHashMap<u16, u32>,
}

impl Reservations {
    #[cfg(test)]
    fn free(&self, r: u16, t: u32) -> bool {
        self.times
            .get(&r)
            .is_none_or(|ts| ts.binary_search(&t).is_err())
            && self.parked.get(&r).is_none_or(|&from| t < from)
    }

    fn crossed(&self, from: u16, to: u16, t: u32) -> bool {
        self.crossing.contains_key(&(from, to, t))
    }

    /// The free stretches of time of region `r`, in order: `(from, to)`
    /// inclusive, the last one open (`to` is `u32::MAX`) unless a robot
    /// parks there.
    fn intervals(&self, r: u16, out: &mut Vec<(u32, u32)>) {
        out.clear();
        let end = self.parked.get(&r).copied().unwrap_or(u32::MAX);
        let mut from = 0u32;
        if let Some(ts) = self.times.get(&r) {
            for &t in ts {
                if t >= end {
                    break;
                }
                if t > from {
                    out.push((from, t - 1));
                }
                from = from.max(t + 1);
            }
        }
        if from < end {
            out.push((from, if end == u32::MAX { u32::MAX } else { end - 1 }));
        }
    }

    fn claim(&mut self, r: u16, t: u32) {
        let ts = self.times.entry(r).or_default();
        let k = ts.partition_point(|&x| x <= t);
        ts.insert(k, t);
    }

    fn release(&mut self, r: u16, t: u32) {
        if let Some(ts) = self.times.get_mut(&r) {
            if let Ok(k) = ts.binary_search(&t) {
                ts.remove(k);
            }
        }
    }

    /// Robot start `r` held for the first two instants (a robot not yet
    /// routed sits there).
    pub(crate) fn claim_start(&mut self, r: u16) {
        self.claim(r, 0);
        self.claim(r, 1);
    }

    /// Takes back [`Reservations::claim_start`].
    pub(crate) fn release_start(&mut self, r: u16) {
        self.release(r, 0);
        self.release(r, 1);
    }

    /// A path that ends parked at its last region.
    pub(crate) fn add(&mut self, path: &[u16]) {
        let last = path.len() as u32 - 1;
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.claim(r, t);
            if t > 0 && path[t as usize - 1] != r {
                *self
                    .crossing
                    .entry((path[t as usize - 1], r, t))
                    .or_insert(0) += 1;
            }
        }
        self.parked.insert(path[last as usize], last);
    }

    /// Takes out a path given to [`Reservations::add`].
    pub(crate) fn remove(&mut self, path: &[u16]) {
        for (t, &r) in path.iter().enumerate() {
            let t = t as u32;
            self.release(r, t);
            if t > 0 && path[t as usize - 1] != r {
                let key = (path[t as usize - 1], r, t);
                if let Some(c) = self.crossing.get_mut(&key) {
                    *c -= 1;
                    if *c == 0 {
                        self.crossing.remove(&key);
                    }
                }
            }
        }
        self.parked.remove(&path[path.len() - 1]);
    }
}

/// The cheapest path in space and time for the robot of class `class` from
/// `start` to `goal`, waiting allowed where the region allows it, avoiding
/// the reservations, and arriving when nobody will pass the goal later;
/// among the cheapest, the earliest to arrive. `None` past `horizon`
/// instants, `max_expanded` nodes, or when `stop` says so.
///
/// Safe-interval path planning (Phillips and Likhachev, "SIPP: Safe
/// Interval Path Planning for Dynamic Environments", ICRA 2011): a node is
/// a region and one of its stretches of free time, reached at some
/// instant; waiting is free, so a node keeps every label (cost, arrival)
/// that no other beats in both.
#[allow(clippy::too_many_arguments)]
pub(crate) fn route(
    spec: &TeamSpec<'_>,
    class: usize,
    allowed: &[bool],
    start: u16,
    goal: u16,
    to_goal: &[u64],
    taken: &Reservations,
    horizon: u32,
    max_expanded: usize,
    stop: &dyn Fn() -> bool,
) -> Option<(Vec<u16>, u64)> {
    let env = spec.env;
    let c = &spec.classes[class];
    let mut intervals: FxHashMap<u16, Vec<(u32, u32)>> = FxHashMap::default();
    let mut scratch = Vec::new();
    let mut interval_of = |r: u16, intervals: &mut FxHashMap<u16, Vec<(u32, u32)>>| {
        if let std::collections::hash_map::Entry::Vacant(e) = intervals.entry(r) {
            taken.intervals(r, &mut scratch);
            e.insert(scratch.clone());
        }
    };
    interval_of(start, &mut intervals);
    let first = intervals[&start].first().copied();
    if first.is_none_or(|(a, _)| a > 0) {
        return None;
    }
    // Labels: (region, interval, arrival, cost, parent label).
    struct Label {
        region: u16,
        interval: u32,
        at: u32,
        cost: u64,
        parent: u32,
    }
    let mut labels: Vec<Label> = vec![Label {
        region: start,
        interval: 0,
        at: 0,
        cost: 0,
        parent: u32::MAX,
    }];
    // Per (region, interval): the labels kept, as (cost, arrival).
    let mut kept: FxHashMap<(u16, u32), Vec<(u64, u32)>> = FxHashMap::default();
    kept.insert((start, 0), vec![(0, 0)]);
    // Ordered by (f, h, arrival, label): along equal bounds, progress first.
    type Entry = (u64, u64, u32, u32);
    let mut heap: BinaryHeap<Reverse<Entry>> = BinaryHeap::new();
    let h0 = to_goal[start as usize];
    if h0 >= INF {
        return None;
    }
    heap.push(Reverse((h0, h0, 0, 0)));
    let mut expanded = 0usize;
    while let Some(Reverse((_, _, _, id))) = heap.pop() {
        let (r, k, t, g) = {
            let l = &labels[id as usize];
            (l.region, l.interval, l.at, l.cost)
        };
        // Beaten since it was pushed?
        if kept[&(r, k)]
            .iter()
            .any(|&(c2, t2)| (c2, t2) != (g, t) && c2 <= g && t2 <= t)
        {
            continue;
        }
        let (_, end) = intervals[&r][k as usize];
        if r == goal && end == u32::MAX {
            // Parked for good: unfold the waits.
            let mut stops = Vec::new();
            let mut at = id;
            while at != u32::MAX {
                let l = &labels[at as usize];
                stops.push((l.region, l.at));
                at = l.parent;
            }
            stops.reverse();
            let mut path = Vec::with_capacity(t as usize + 1);
            for w in stops.windows(2) {
                let ((r0, t0), (_, t1)) = (w[0], w[1]);
                path.extend(std::iter::repeat_n(r0, (t1 - t0) as usize));
            }
            path.push(r);
            return Some((path, g));
        }
        expanded += 1;
        if expanded % 1024 == 0 && stop() {
            return None;
        }
        if expanded > max_expanded {
            return None;
        }
        let may_wait = c.may_stay(env, ltlteam_env::RegionId(r as u32));
        let last_leave = if may_wait { end } else { t };
        for &(q, cost) in &c.adjacency[r as usize] {
            let q = q.0 as u16;
            if !allowed[q as usize] || to_goal[q as usize] >= INF {
                continue;
            }
            interval_of(q, &mut intervals);
            let qs = &intervals[&q];
            let lo = qs.partition_point(|&(_, b)| b < t + 1);
            for (qk, &(a, b)) in qs.iter().enumerate().skip(lo) {
                if a > last_leave.saturating_add(1) {
                    break;
                }
                let mut t2 = a.max(t + 1);
                // Not across a border another robot crosses the other way.
                while t2 <= b && t2 <= last_leave.saturating_add(1) && taken.crossed(q, r, t2) {
                    t2 += 1;
                }
                if t2 > b || t2 > last_leave.saturating_add(1) || t2 > horizon {
                    continue;
                }
                let g2 = g + cost;
                let list = kept.entry((q, qk as u32)).or_default();
                if list.iter().any(|&(c2, ta)| c2 <= g2 && ta <= t2) {
                    continue;
                }
                list.retain(|&(c2, ta)| !(g2 <= c2 && t2 <= ta));
                list.push((g2, t2));
                labels.push(Label {
                    region: q,
                    interval: qk as u32,
                    at: t2,
                    cost: g2,
                    parent: id,
                });
                let h = to_goal[q as usize];
                heap.push(Reverse((g2 + h, h, t2, labels.len() as u32 - 1)));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The free stretches agree with the instant-by-instant test, after
    /// paths and start claims come and go.
    #[test]
    fn intervals_agree_with_free() {
        let mut taken = Reservations::default();
        let a: Vec<u16> = vec![0, 1, 1, 2, 3];
        let b: Vec<u16> = vec![5, 2, 1, 0];
        taken.add(&a);
        taken.add(&b);
        taken.claim_start(4);
        taken.remove(&a);
        taken.add(&a);
        taken.release_start(4);
        taken.claim_start(2);
        let mut out = Vec::new();
        for r in 0..6u16 {
            taken.intervals(r, &mut out);
            for t in 0..12u32 {
                let inside = out.iter().any(|&(x, y)| x <= t && t <= y);
                assert_eq!(inside, taken.free(r, t), "region {r} at {t}: {out:?}");
            }
            // Open to the end unless a robot parks there.
            assert_eq!(
                out.last().is_some_and(|&(_, y)| y == u32::MAX),
                r != 3 && r != 0
            );
        }
        assert!(taken.crossed(0, 1, 1) && taken.crossed(1, 0, 3) && !taken.crossed(1, 0, 1));
    }
}
