//! Shortest-path distances between regions, for the search's lower bounds.
//!
//! Edges are undirected, so a distance field from a set of regions is also
//! the field to it. Regions that no edge of the automaton tolerates can
//! never be occupied (every product state's letter was read by some edge),
//! so no path passes through them; a field still gives them a value, the
//! cost of leaving them, so that a bound never overestimates.

use ltlteam_env::RegionId;
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Unreachable.
pub const UNREACHABLE: u32 = u32::MAX;

/// Starts of [`Distances::field_from`] from this value on mean "never"
/// (the bounds' infinity is `u64::MAX / 4`).
pub const START_NEVER: u64 = u64::MAX / 4;

/// Distances in thousandths, saturated below [`UNREACHABLE`] so a sum of
/// two stays a lower bound.
pub struct Distances {
    /// Shared between the distances of one class's moves.
    adjacency: std::rc::Rc<Vec<Vec<(u32, u32)>>>,
    /// The same moves' targets in one list, region after region
    /// (`targets[offsets[r]..offsets[r + 1]]`), for the breadth-first
    /// fields.
    flat: std::rc::Rc<(Vec<u32>, Vec<u32>)>,
    /// Regions a robot may occupy.
    allowed: Vec<bool>,
    /// Fields from single regions, computed on demand.
    rows: FxHashMap<u32, Box<[u32]>>,
    /// Rows are dropped (all at once, so results do not depend on an order
    /// of eviction) when they pass this many entries.
    max_row_entries: usize,
    /// The cost of every move, when all cost the same (grid maps): fields
    /// from equal starts are then breadth-first searches.
    uniform: Option<u32>,
}

fn saturate(c: u64) -> u32 {
    c.min(UNREACHABLE as u64 - 1) as u32
}

impl Distances {
    /// Distances over `env`, through the regions where `allowed` holds.
    #[cfg(test)]
    pub fn new(env: &ltlteam_env::Environment, allowed: Vec<bool>) -> Distances {
        Distances::with_adjacency(&env.adjacency, allowed)
    }

    /// Distances over `adjacency` (a class's moves), through the regions
    /// where `allowed` holds.
    pub fn with_adjacency(adjacency: &[Vec<(RegionId, u64)>], allowed: Vec<bool>) -> Distances {
        let adjacency: Vec<Vec<(u32, u32)>> = adjacency
            .iter()
            .map(|a| a.iter().map(|&(r, c)| (r.0, saturate(c))).collect())
            .collect();
        let mut costs = adjacency.iter().flatten().map(|&(_, c)| c);
        let uniform = costs
            .next()
            .filter(|&c| c > 0 && c < UNREACHABLE - 1)
            .filter(|&c| costs.all(|d| d == c));
        let mut offsets = Vec::with_capacity(adjacency.len() + 1);
        let mut targets = Vec::new();
        offsets.push(0u32);
        for a in &adjacency {
            targets.extend(a.iter().map(|&(w, _)| w));
            offsets.push(targets.len() as u32);
        }
        Distances {
            adjacency: std::rc::Rc::new(adjacency),
            flat: std::rc::Rc::new((offsets, targets)),
            allowed,
            rows: FxHashMap::default(),
            max_row_entries: 1 << 25,
            uniform,
        }
    }

    /// Distances over the same moves through other allowed regions (the
    /// moves shared, not copied).
    pub fn with_allowed(&self, allowed: Vec<bool>) -> Distances {
        Distances {
            adjacency: self.adjacency.clone(),
            flat: self.flat.clone(),
            allowed,
            rows: FxHashMap::default(),
            max_row_entries: self.max_row_entries,
            uniform: self.uniform,
        }
    }

    /// Whether a robot may ever occupy region `r`.
    pub fn allowed(&self, r: usize) -> bool {
        self.allowed[r]
    }

    /// The distance from every region to the nearest of `sources`, moving
    /// only through allowed regions.
    pub fn field(&self, sources: &[usize]) -> Box<[u32]> {
        if let Some(c) = self.uniform {
            return self.breadth_first_from(sources, c);
        }
        let mut start = vec![START_NEVER; self.adjacency.len()];
        for &s in sources {
            if self.allowed[s] {
                start[s] = 0;
            }
        }
        self.field_from(&start)
    }

    /// `min over u of d(r, u) + start[u]` for every region `r`: the cost of
    /// reaching some region and paying what it asks there. A start of
    /// [`START_NEVER`] or more is no start at all; a finite start too large
    /// for the field saturates (a lower bound still).
    pub fn field_from(&self, start: &[u64]) -> Box<[u32]> {
        let mut dist: Box<[u32]> = start
            .iter()
            .map(|&c| {
                if c >= START_NEVER {
                    UNREACHABLE
                } else {
                    saturate(c)
                }
            })
            .collect();
        if let Some(c) = self.uniform {
            let mut finite = dist.iter().filter(|&&d| d != UNREACHABLE);
            if let Some(&first) = finite.next() {
                if finite.all(|&d| d == first) {
                    return self.breadth_first(dist, c);
                }
            }
        }
        let mut heap: BinaryHeap<Reverse<(u32, u32)>> = dist
            .iter()
            .enumerate()
            .filter(|&(_, &d)| d != UNREACHABLE)
            .map(|(v, &d)| Reverse((d, v as u32)))
            .collect();
        while let Some(Reverse((d, v))) = heap.pop() {
            // A region no robot may occupy ends a path backwards: it can
            // only be where a path starts.
            if d > dist[v as usize] || !self.allowed[v as usize] {
                continue;
            }
            for &(w, c) in &self.adjacency[v as usize] {
                let nd = saturate(d as u64 + c as u64);
                if nd < dist[w as usize] {
                    dist[w as usize] = nd;
                    heap.push(Reverse((nd, w)));
                }
            }
        }
        dist
    }

    /// [`Distances::field_from`] when every move costs `c` and every start
    /// is the same: regions in the order they are reached, each `c` more
    /// than the one it is reached from.
    fn breadth_first(&self, mut dist: Box<[u32]>, c: u32) -> Box<[u32]> {
        let mut queue: std::collections::VecDeque<u32> = (0..dist.len() as u32)
            .filter(|&v| dist[v as usize] != UNREACHABLE)
            .collect();
        while let Some(v) = queue.pop_front() {
            if !self.allowed[v as usize] {
                continue;
            }
            let nd = saturate(dist[v as usize] as u64 + c as u64);
            for &(w, _) in &self.adjacency[v as usize] {
                if nd < dist[w as usize] {
                    dist[w as usize] = nd;
                    queue.push_back(w);
                }
            }
        }
        dist
    }

    /// [`Distances::field`] when every move costs `c`: a breadth-first
    /// search from the allowed sources, as [`Distances::breadth_first`]
    /// makes it, without the passes over every region that a general
    /// start needs.
    fn breadth_first_from(&self, sources: &[usize], c: u32) -> Box<[u32]> {
        let (offsets, targets) = &*self.flat;
        let mut dist = vec![UNREACHABLE; self.allowed.len()].into_boxed_slice();
        // Every region enters the queue once at most (its first distance is
        // its least).
        let mut queue: Vec<u32> = Vec::with_capacity(self.allowed.len());
        for &s in sources {
            if self.allowed[s] && dist[s] != 0 {
                dist[s] = 0;
                queue.push(s as u32);
            }
        }
        let mut head = 0;
        while let Some(&v) = queue.get(head) {
            head += 1;
            let v = v as usize;
            if !self.allowed[v] {
                continue;
            }
            let nd = saturate(dist[v] as u64 + c as u64);
            for &w in &targets[offsets[v] as usize..offsets[v + 1] as usize] {
                if nd < dist[w as usize] {
                    dist[w as usize] = nd;
                    queue.push(w);
                }
            }
        }
        dist
    }

    /// The number of moves from every region to the nearest of `sources`,
    /// through allowed regions.
    pub fn hop_field(&self, sources: &[usize]) -> Box<[u32]> {
        let n = self.adjacency.len();
        let mut hops = vec![UNREACHABLE; n].into_boxed_slice();
        let mut queue = std::collections::VecDeque::new();
        for &s in sources {
            if self.allowed[s] && hops[s] != 0 {
                hops[s] = 0;
                queue.push_back(s as u32);
            }
        }
        while let Some(v) = queue.pop_front() {
            if !self.allowed[v as usize] {
                continue;
            }
            for &(w, _) in &self.adjacency[v as usize] {
                if hops[w as usize] == UNREACHABLE {
                    hops[w as usize] = hops[v as usize] + 1;
                    queue.push_back(w);
                }
            }
        }
        hops
    }

    /// The distance field of one region, cached.
    pub fn row(&mut self, r: usize) -> &[u32] {
        if !self.rows.contains_key(&(r as u32)) {
            if (self.rows.len() + 1) * self.adjacency.len() > self.max_row_entries {
                self.rows.clear();
            }
            let f = self.field(&[r]);
            self.rows.insert(r as u32, f);
        }
        &self.rows[&(r as u32)]
    }
}

/// Robot `i`'s cheapest costs (thousandths) from `from` to every region,
/// by its class's moves and their costs; [`crate::model::assignment::INF`] where
/// it cannot get.
pub(crate) fn class_costs(
    mission: &ltlteam_env::Mission,
    i: usize,
    from: ltlteam_env::RegionId,
) -> Vec<u64> {
    use std::cmp::Reverse;
    let class = mission.class_of(i);
    let inf = crate::model::assignment::INF;
    let mut dist = vec![inf; mission.environment.regions.len()];
    dist[from.index()] = 0;
    // Every move the same cost (grid maps): breadth first.
    let mut costs = class.adjacency.iter().flatten().map(|&(_, c)| c);
    if let Some(c) = costs.next().filter(|&c| c > 0 && costs.all(|d| d == c)) {
        let mut queue = std::collections::VecDeque::from([from.index()]);
        while let Some(r) = queue.pop_front() {
            let nd = dist[r].saturating_add(c);
            for &(q, _) in &class.adjacency[r] {
                if nd < dist[q.index()] {
                    dist[q.index()] = nd;
                    queue.push_back(q.index());
                }
            }
        }
        return dist;
    }
    let mut heap = std::collections::BinaryHeap::new();
    heap.push(Reverse((0u64, from.index())));
    while let Some(Reverse((d, r))) = heap.pop() {
        if d != dist[r] {
            continue;
        }
        for &(q, c) in &class.adjacency[r] {
            let nd = d.saturating_add(c);
            if nd < dist[q.index()] {
                dist[q.index()] = nd;
                heap.push(Reverse((nd, q.index())));
            }
        }
    }
    dist
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize) -> ltlteam_env::Environment {
        let text = format!(
            "environment:\n  regions: [{}]\n  edges:\n{}robots:\n  - {{name: a, start: r0}}\ntask: \"F r0\"\n",
            (0..n).map(|i| format!("r{i}")).collect::<Vec<_>>().join(", "),
            (1..n)
                .map(|i| format!("    - [r{}, r{i}]\n", i - 1))
                .collect::<String>()
        );
        ltlteam_env::parse_mission(&text).unwrap().environment
    }

    #[test]
    fn fields_avoid_forbidden_regions_but_leave_them() {
        let env = line(5);
        let mut allowed = vec![true; 5];
        allowed[2] = false;
        let d = Distances::new(&env, allowed);
        let f = d.field(&[0]);
        assert_eq!(&f[..], &[0, 1000, 2000, UNREACHABLE, UNREACHABLE]);
        let f = d.field(&[4]);
        assert_eq!(&f[..], &[UNREACHABLE, UNREACHABLE, 2000, 1000, 0]);
        let h = d.hop_field(&[4]);
        assert_eq!(&h[..], &[UNREACHABLE, UNREACHABLE, 2, 1, 0]);
    }

    #[test]
    fn rows_are_cached_and_dropped_together() {
        let env = line(4);
        let mut d = Distances::new(&env, vec![true; 4]);
        d.max_row_entries = 8;
        assert_eq!(d.row(0), &[0, 1000, 2000, 3000]);
        assert_eq!(d.row(3), &[3000, 2000, 1000, 0]);
        assert_eq!(d.rows.len(), 2);
        assert_eq!(d.row(1), &[1000, 0, 1000, 2000]);
        assert_eq!(d.rows.len(), 1);
    }

    /// On a uniform-cost graph (a grid with walls and forbidden cells),
    /// the breadth-first fields equal Dijkstra's, for single sources and
    /// for several sources with the same start.
    #[test]
    fn breadth_first_fields_equal_dijkstra() {
        let (w, h) = (9usize, 7usize);
        let mut draws = crate::model::draws::Draws(0x2026_1217);
        let mut next = |m: usize| draws.below(m);
        let mut adjacency: Vec<Vec<(RegionId, u64)>> = vec![Vec::new(); w * h];
        for y in 0..h {
            for x in 0..w {
                let v = y * w + x;
                for (dx, dy) in [(1, 0), (0, 1)] {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx < w && ny < h && next(5) > 0 {
                        let u = ny * w + nx;
                        adjacency[v].push((RegionId(u as u32), 1000));
                        adjacency[u].push((RegionId(v as u32), 1000));
                    }
                }
            }
        }
        let allowed: Vec<bool> = (0..w * h).map(|_| next(6) > 0).collect();
        let fast = Distances::with_adjacency(&adjacency, allowed.clone());
        assert_eq!(fast.uniform, Some(1000));
        let mut slow = Distances::with_adjacency(&adjacency, allowed);
        slow.uniform = None;
        for round in 0..20 {
            let sources: Vec<usize> = (0..1 + round % 3).map(|_| next(w * h)).collect();
            assert_eq!(fast.field(&sources), slow.field(&sources), "{sources:?}");
            // The queue over the starts of every region gives the same.
            let mut start = vec![START_NEVER; w * h];
            for &s in &sources {
                if fast.allowed(s) {
                    start[s] = 0;
                }
            }
            assert_eq!(fast.field_from(&start), fast.field(&sources), "{sources:?}");
        }
        // Unequal starts take Dijkstra's way either way.
        let start: Vec<u64> = (0..w * h).map(|v| (v % 4) as u64 * 700).collect();
        assert_eq!(fast.field_from(&start), slow.field_from(&start));
    }
}
