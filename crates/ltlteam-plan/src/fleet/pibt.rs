//! Priority inheritance with backtracking (Okumura, Machida, Défago and
//! Tamura, "Priority Inheritance with Backtracking for Iterative
//! Multi-agent Path Finding", Artificial Intelligence 310, 2022): every
//! robot to its goal at once, one synchronous step at a time.
//!
//! In each step the robots decide in order of priority. A robot takes the
//! free neighbour (or its own region) nearest its goal; when a robot that
//! has not decided stands there, that robot inherits the priority and must
//! move away first, and if it cannot, the next candidate is tried. No two
//! robots end a step in one region and no two swap, as the plan rules ask.
//! A robot's priority grows by one each step it is away from its goal and
//! falls back when it arrives, so the robots that waited longest go first.
//!
//! A PIBT step costs about the robots times the neighbours. PIBT alone can
//! go round in circles (two robots whose goals lie in one dead end), so
//! [`solve`] runs it inside LaCAM's search over configurations, which does
//! not. Neither is optimal: the plans go to the verifier and the search,
//! like every routed plan.

/// What PIBT reads of the team: per robot its moves, where it may be, and
/// its distance field to its goal.
pub(crate) struct Problem<'a> {
    /// Per robot, the regions it may move to from each region, with costs.
    pub adjacency: Vec<&'a [Vec<(ltlteam_env::RegionId, u64)>]>,
    /// Per robot, whether it may stay in each region.
    pub may_stay: Vec<&'a [bool]>,
    /// Per robot, the regions it may pass.
    pub allowed: Vec<&'a [bool]>,
    /// Per robot, the cost from each region to its goal (`u64::MAX` where
    /// unreachable).
    pub to_goal: Vec<&'a [u64]>,
    /// Per robot, its start and its goal.
    pub starts: Vec<u16>,
    pub goals: Vec<u16>,
    /// Whether every move costs more than nothing (so a robot's goal is
    /// the only region at distance 0 from it).
    pub positive: bool,
}

/// Per class of `mission`, whether its robots may stay in each region.
pub(crate) fn may_stay_by_class(mission: &ltlteam_env::Mission) -> Vec<Vec<bool>> {
    let env = &mission.environment;
    mission
        .classes
        .iter()
        .map(|c| {
            (0..env.regions.len())
                .map(|r| c.may_stay(env, ltlteam_env::RegionId(r as u32)))
                .collect()
        })
        .collect()
}

/// Whether every move of every class of `mission` costs more than nothing
/// ([`Problem::positive`]).
pub(crate) fn moves_cost(mission: &ltlteam_env::Mission) -> bool {
    mission
        .classes
        .iter()
        .all(|c| c.adjacency.iter().flatten().all(|&(_, cost)| cost > 0))
}

const NONE: u32 = u32::MAX;

struct Step<'p, 'a> {
    p: &'p Problem<'a>,
    now: &'p [u16],
    next: Vec<u16>,
    decided: Vec<bool>,
    /// Region -> robot there now / robot that will be there.
    occupied_now: Vec<u32>,
    occupied_next: Vec<u32>,
    /// Reused candidate lists, one per recursion depth.
    scratch: Vec<Vec<(u64, u32, u64, u16)>>,
    /// Breaks ties between equally good moves, differently in each step.
    salt: u64,
}

impl Step<'_, '_> {
    fn pibt(&mut self, i: usize, depth: usize) -> bool {
        let here = self.now[i];
        // A robot on its goal, not pushed, stays: staying is its nearest
        // move (every other region is farther, the moves costing more
        // than nothing) and no swap is wanted. The same choice as the
        // candidates below would make, without reading its field.
        if self.p.positive
            && here == self.p.goals[i]
            && self.occupied_next[here as usize] == NONE
            && self.p.may_stay[i][here as usize]
        {
            self.occupied_next[here as usize] = i as u32;
            self.next[i] = here;
            self.decided[i] = true;
            return true;
        }
        if self.scratch.len() <= depth {
            self.scratch.push(Vec::new());
        }
        let mut cands = std::mem::take(&mut self.scratch[depth]);
        cands.clear();
        let field = self.p.to_goal[i];
        if self.p.may_stay[i][here as usize] {
            cands.push((field[here as usize], 1, self.tie(i, here), here));
        }
        for &(q, _) in &self.p.adjacency[i][here as usize] {
            let q = q.0 as u16;
            if self.p.allowed[i][q as usize] && field[q as usize] != u64::MAX {
                // Among equally near regions, an empty one first.
                let busy = (self.occupied_now[q as usize] != NONE) as u32;
                cands.push((field[q as usize], busy, self.tie(i, q), q));
            }
        }
        cands.sort_unstable();
        // Head on in a corridor: back off and pull the other along, to
        // the next branch where the two can pass.
        let swap = match cands.first() {
            Some(&(_, _, _, v0)) => self.swap_partner(i, v0),
            None => NONE,
        };
        if swap != NONE {
            cands.reverse();
        }
        let mut ok = false;
        for (k, &(_, _, _, v)) in cands.iter().enumerate() {
            if self.occupied_next[v as usize] != NONE {
                continue;
            }
            // No swap with a robot that has decided already (the one that
            // pushed this one, among others).
            let j = self.occupied_now[v as usize];
            if j != NONE
                && j as usize != i
                && self.decided[j as usize]
                && self.next[j as usize] == here
            {
                continue;
            }
            self.occupied_next[v as usize] = i as u32;
            self.next[i] = v;
            self.decided[i] = true;
            if j != NONE
                && v != here
                && !self.decided[j as usize]
                && !self.pibt(j as usize, depth + 1)
            {
                continue;
            }
            if swap != NONE
                && k == 0
                && !self.decided[swap as usize]
                && self.occupied_next[here as usize] == NONE
            {
                self.occupied_next[here as usize] = swap;
                self.next[swap as usize] = here;
                self.decided[swap as usize] = true;
            }
            ok = true;
            break;
        }
        self.scratch[depth] = cands;
        if !ok {
            // Stays: whoever reserved this region last gives it up.
            self.occupied_next[here as usize] = i as u32;
            self.next[i] = here;
            self.decided[i] = true;
        }
        ok
    }

    /// A pseudo-random key for robot `i` moving to `v` in this step
    /// (splitmix64 of the three): among equally near regions the choice
    /// varies from step to step, which keeps robots from going round in
    /// the same circles, and stays the same on every run.
    fn tie(&self, i: usize, v: u16) -> u64 {
        crate::model::draws::mix(
            self.salt
                .wrapping_add((i as u64) << 20 | v as u64)
                .wrapping_mul(0x9e37_79b9_7f4a_7c15),
        )
    }

    /// The passable neighbours of `v` for robot `i`.
    fn neighbours(&self, i: usize, v: u16) -> impl Iterator<Item = u16> + '_ {
        let allowed = self.p.allowed[i];
        self.p.adjacency[i][v as usize]
            .iter()
            .map(|&(q, _)| q.0 as u16)
            .filter(move |&q| allowed[q as usize])
    }

    /// The neighbours of `v` other than `from` that a robot could step
    /// aside into (a dead end whose robot is home does not count): how
    /// many, and one of them.
    fn ways_on(&self, i: usize, v: u16, from: u16) -> (usize, u16) {
        let (mut n, mut other) = (0, u16::MAX);
        for u in self.neighbours(i, v) {
            let a = self.occupied_now[u as usize];
            let home_dead_end =
                self.neighbours(i, u).count() == 1 && a != NONE && self.p.goals[a as usize] == u;
            if u != from && !home_dead_end {
                n += 1;
                other = u;
            }
        }
        (n, other)
    }

    /// The robot to pull along when robot `i`, whose best move is to
    /// `v0`, meets another head on in a corridor, if a branch where they
    /// can pass lies behind `i`.
    fn swap_partner(&self, i: usize, v0: u16) -> u32 {
        let here = self.now[i];
        let j = self.occupied_now[v0 as usize];
        if j != NONE
            && j as usize != i
            && !self.decided[j as usize]
            && self.swap_required(i, i, j as usize, here, v0)
            && self.swap_possible(i, v0, here)
        {
            return j;
        }
        // Clearing the way: a neighbour that would meet `i` head on once
        // `i` stands on `v0`.
        if v0 != here {
            for u in self.neighbours(i, here) {
                let k = self.occupied_now[u as usize];
                if k != NONE
                    && u != v0
                    && self.swap_required(i, k as usize, i, here, v0)
                    && self.swap_possible(i, v0, here)
                {
                    return k;
                }
            }
        }
        NONE
    }

    /// Whether `pusher` (at `at_pusher`) and `puller` (at `at_puller`, the
    /// way `pusher` wants to go) must pass each other and the corridor
    /// ahead of `pusher` gives no room to; graph of robot `i`.
    fn swap_required(
        &self,
        i: usize,
        pusher: usize,
        puller: usize,
        at_pusher: u16,
        at_puller: u16,
    ) -> bool {
        let d = |a: usize, v: u16| self.p.to_goal[a][v as usize];
        let (mut vp, mut vl) = (at_pusher, at_puller);
        let mut steps = 0;
        while d(pusher, vl) < d(pusher, vp) && steps < self.now.len() + 64 {
            let (n, other) = self.ways_on(i, vl, vp);
            if n >= 2 {
                return false;
            }
            if n == 0 {
                break;
            }
            vp = vl;
            vl = other;
            steps += 1;
        }
        d(puller, vp) < d(puller, vl) && (d(pusher, vp) == 0 || d(pusher, vl) < d(pusher, vp))
    }

    /// Whether, pulling back from `at_pusher` away from `at_puller`, a
    /// branch is reached where two robots can pass.
    fn swap_possible(&self, i: usize, at_pusher: u16, at_puller: u16) -> bool {
        let (mut vp, mut vl) = (at_pusher, at_puller);
        let mut steps = 0;
        while vl != at_pusher && steps < self.p.to_goal[i].len() {
            let (n, other) = self.ways_on(i, vl, vp);
            if n >= 2 {
                return true;
            }
            if n == 0 {
                return false;
            }
            vp = vl;
            vl = other;
            steps += 1;
        }
        false
    }
}

/// The step generator's buffers, kept between steps.
struct Buffers {
    occupied_now: Vec<u32>,
    occupied_next: Vec<u32>,
    scratch: Vec<Vec<(u64, u32, u64, u16)>>,
}

/// One PIBT step from `now`: the robots of `fixed` go where it says (in
/// that order; `None` when those moves clash), then the others decide in
/// `order`.
fn step(
    p: &Problem<'_>,
    now: &[u16],
    fixed: &[(u32, u16)],
    order: &[u32],
    salt: u64,
    buf: &mut Buffers,
) -> Option<Vec<u16>> {
    let n = now.len();
    for (i, &r) in now.iter().enumerate() {
        buf.occupied_now[r as usize] = i as u32;
    }
    let mut s = Step {
        p,
        now,
        next: now.to_vec(),
        decided: vec![false; n],
        occupied_now: std::mem::take(&mut buf.occupied_now),
        occupied_next: std::mem::take(&mut buf.occupied_next),
        scratch: std::mem::take(&mut buf.scratch),
        salt,
    };
    let mut ok = true;
    for &(i, v) in fixed {
        let i = i as usize;
        let k = s.occupied_now[v as usize];
        let swap =
            k != NONE && k as usize != i && s.decided[k as usize] && s.next[k as usize] == now[i];
        if s.occupied_next[v as usize] != NONE || swap {
            ok = false;
            break;
        }
        s.occupied_next[v as usize] = i as u32;
        s.next[i] = v;
        s.decided[i] = true;
    }
    if ok {
        for &i in order {
            if !s.decided[i as usize] && !s.pibt(i as usize, 0) {
                // A robot of the top level could not move nor stay: this
                // constraint gives no configuration.
                ok = false;
                break;
            }
        }
    }
    let Step {
        next,
        occupied_now: mut on,
        occupied_next: mut onx,
        scratch,
        decided,
        ..
    } = s;
    for &r in now {
        on[r as usize] = NONE;
    }
    for (i, &r) in next.iter().enumerate() {
        if decided[i] {
            onx[r as usize] = NONE;
        }
    }
    buf.occupied_now = on;
    buf.occupied_next = onx;
    buf.scratch = scratch;
    ok.then_some(next)
}

/// A constraint of LaCAM's low level: robot `who` goes to `to`, after
/// those of its parent.
struct Constraint {
    parent: u32,
    who: u32,
    to: u16,
    depth: u32,
}

/// A configuration of LaCAM's high level.
struct Node {
    config: Vec<u16>,
    parent: u32,
    /// Robots in order of priority, highest first.
    order: Vec<u32>,
    priority: Vec<f32>,
    /// The low-level constraints still to try (indices into the arena).
    tree: std::collections::VecDeque<u32>,
}

/// The configurations (robot order) from the starts to the goals, or
/// `None` when it gives up (after `max_nodes` configurations) or `stop`
/// says so. Every robot ends on its goal; the first configuration is the
/// start.
///
/// LaCAM (Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent
/// Pathfinding", AAAI 2023): a depth-first search over configurations
/// whose successors PIBT generates; where PIBT's step leads back to a
/// configuration seen before, constraints on the next move of one robot,
/// then two, ... (a lazily built tree) make it generate others, so the
/// search is complete on a finite graph given enough nodes.
pub(crate) fn solve(
    p: &Problem<'_>,
    regions: usize,
    max_nodes: usize,
    stop: &dyn Fn() -> bool,
) -> Option<Vec<Vec<u16>>> {
    let n = p.starts.len();
    let mut buf = Buffers {
        occupied_now: vec![NONE; regions],
        occupied_next: vec![NONE; regions],
        scratch: Vec::new(),
    };
    let base: Vec<f32> = (0..n).map(|i| i as f32 / n.max(1) as f32).collect();
    let ordered = |priority: &[f32]| -> Vec<u32> {
        let mut order: Vec<u32> = (0..n as u32).collect();
        order.sort_by(|&a, &b| {
            priority[b as usize]
                .total_cmp(&priority[a as usize])
                .then(a.cmp(&b))
        });
        order
    };
    let mut constraints = vec![Constraint {
        parent: NONE,
        who: NONE,
        to: 0,
        depth: 0,
    }];
    let mut nodes: Vec<Node> = Vec::new();
    let mut seen: rustc_hash::FxHashMap<Vec<u16>, u32> = rustc_hash::FxHashMap::default();
    let mut priority = base.clone();
    for i in 0..n {
        if p.starts[i] != p.goals[i] {
            priority[i] += 1.0;
        }
    }
    nodes.push(Node {
        config: p.starts.clone(),
        parent: NONE,
        order: ordered(&priority),
        priority,
        tree: [0].into(),
    });
    seen.insert(p.starts.clone(), 0);
    let mut open: Vec<u32> = vec![0];
    let mut fixed: Vec<(u32, u16)> = Vec::new();
    let mut cands: Vec<(u64, u16)> = Vec::new();
    let mut iterations = 0usize;
    while let Some(&top) = open.last() {
        iterations += 1;
        if iterations % 64 == 0 && stop() {
            return None;
        }
        let node = &mut nodes[top as usize];
        if node.config == p.goals {
            let mut path = Vec::new();
            let mut at = top;
            while at != NONE {
                path.push(nodes[at as usize].config.clone());
                at = nodes[at as usize].parent;
            }
            path.reverse();
            return Some(path);
        }
        let Some(c) = node.tree.pop_front() else {
            open.pop();
            continue;
        };
        // The low level: the next robot's possible moves as children.
        let depth = constraints[c as usize].depth;
        if (depth as usize) < n {
            let i = node.order[depth as usize] as usize;
            let here = node.config[i];
            cands.clear();
            if p.may_stay[i][here as usize] {
                cands.push((p.to_goal[i][here as usize], here));
            }
            for &(q, _) in &p.adjacency[i][here as usize] {
                let q = q.0 as u16;
                if p.allowed[i][q as usize] && p.to_goal[i][q as usize] != u64::MAX {
                    cands.push((p.to_goal[i][q as usize], q));
                }
            }
            cands.sort_unstable();
            for &(_, q) in &cands {
                constraints.push(Constraint {
                    parent: c,
                    who: i as u32,
                    to: q,
                    depth: depth + 1,
                });
                node.tree.push_back(constraints.len() as u32 - 1);
            }
        }
        fixed.clear();
        let mut at = c;
        while constraints[at as usize].who != NONE {
            let k = &constraints[at as usize];
            fixed.push((k.who, k.to));
            at = k.parent;
        }
        fixed.reverse();
        let node = &nodes[top as usize];
        let salt = (top as u64) << 32 | c as u64;
        let Some(next) = step(p, &node.config, &fixed, &node.order, salt, &mut buf) else {
            continue;
        };
        if let Some(&old) = seen.get(&next) {
            open.push(old);
            continue;
        }
        if nodes.len() >= max_nodes {
            return None;
        }
        let mut priority = node.priority.clone();
        for i in 0..n {
            if next[i] == p.goals[i] {
                priority[i] = base[i];
            } else {
                priority[i] += 1.0;
            }
        }
        let id = nodes.len() as u32;
        seen.insert(next.clone(), id);
        nodes.push(Node {
            config: next,
            parent: top,
            order: ordered(&priority),
            priority,
            tree: [0].into(),
        });
        open.push(id);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_env::RegionId;

    /// A path a - b - c - d with a pocket e off b: two robots swap ends.
    #[test]
    fn two_robots_pass_each_other_through_a_pocket() {
        // a=0 b=1 c=2 d=3 e=4
        let edges = [(0, 1), (1, 2), (2, 3), (1, 4)];
        let mut adj: Vec<Vec<(RegionId, u64)>> = vec![Vec::new(); 5];
        for &(x, y) in &edges {
            adj[x].push((RegionId(y as u32), 1));
            adj[y].push((RegionId(x as u32), 1));
        }
        let dist = |g: usize| -> Vec<u64> {
            let mut d = vec![u64::MAX; 5];
            d[g] = 0;
            for _ in 0..5 {
                for &(x, y) in &edges {
                    for (a, b) in [(x, y), (y, x)] {
                        if d[a] != u64::MAX && d[a] + 1 < d[b] {
                            d[b] = d[a] + 1;
                        }
                    }
                }
            }
            d
        };
        let (d0, d3) = (dist(3), dist(0));
        let stay = vec![true; 5];
        let allowed = vec![true; 5];
        let p = Problem {
            adjacency: vec![&adj, &adj],
            may_stay: vec![&stay, &stay],
            allowed: vec![&allowed, &allowed],
            to_goal: vec![&d0, &d3],
            starts: vec![0, 3],
            goals: vec![3, 0],
            positive: true,
        };
        let configs = solve(&p, 5, 100, &|| false).expect("solved");
        assert_eq!(configs[0], vec![0, 3]);
        assert_eq!(configs.last().unwrap(), &vec![3, 0]);
        for w in configs.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            assert_ne!(b[0], b[1], "two robots in one region");
            assert!(!(a[0] == b[1] && a[1] == b[0] && a[0] != a[1]), "a swap");
            for i in 0..2 {
                assert!(
                    a[i] == b[i] || adj[a[i] as usize].iter().any(|&(q, _)| q.0 as u16 == b[i])
                );
            }
        }
    }

    /// The shortcut for robots resting on their goals makes the choices
    /// the candidates would: on seeded grids with walls and crowds, the
    /// same configurations with and without it.
    #[test]
    fn resting_on_the_goal_takes_the_same_steps() {
        let side = 8usize;
        let mut solved = 0;
        for seed in 0..40u64 {
            let r = |k: u64| crate::model::draws::mix(seed * 1000 + k);
            let open: Vec<bool> = (0..side * side).map(|c| r(c as u64) % 5 != 0).collect();
            let mut adj: Vec<Vec<(RegionId, u64)>> = vec![Vec::new(); side * side];
            for c in 0..side * side {
                let (x, y) = (c % side, c / side);
                for (dx, dy) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if (0..side as i64).contains(&nx) && (0..side as i64).contains(&ny) {
                        let d = ny as usize * side + nx as usize;
                        if open[c] && open[d] {
                            adj[c].push((RegionId(d as u32), 1));
                        }
                    }
                }
            }
            let field = |g: usize| -> Vec<u64> {
                let mut d = vec![u64::MAX; side * side];
                let mut queue = std::collections::VecDeque::from([g]);
                d[g] = 0;
                while let Some(v) = queue.pop_front() {
                    for &(q, _) in &adj[v] {
                        if d[q.index()] == u64::MAX {
                            d[q.index()] = d[v] + 1;
                            queue.push_back(q.index());
                        }
                    }
                }
                d
            };
            // Robots and goals on the component of the first open cell.
            let Some(root) = (0..side * side).find(|&c| open[c]) else {
                continue;
            };
            let reach = field(root);
            let cells: Vec<usize> = (0..side * side).filter(|&c| reach[c] != u64::MAX).collect();
            let n = (cells.len() / 3).min(12);
            if n < 2 {
                continue;
            }
            let pick = |salt: u64| -> Vec<u16> {
                let mut c = cells.clone();
                for k in (1..c.len()).rev() {
                    c.swap(k, r(salt + k as u64) as usize % (k + 1));
                }
                c[..n].iter().map(|&x| x as u16).collect()
            };
            let (starts, goals) = (pick(500), pick(700));
            let fields: Vec<Vec<u64>> = goals.iter().map(|&g| field(g as usize)).collect();
            let stay = vec![true; side * side];
            let allowed = vec![true; side * side];
            let problem = |positive| Problem {
                adjacency: vec![&adj[..]; n],
                may_stay: vec![&stay[..]; n],
                allowed: vec![&allowed[..]; n],
                to_goal: fields.iter().map(|f| &f[..]).collect(),
                starts: starts.clone(),
                goals: goals.clone(),
                positive,
            };
            let with = solve(&problem(true), side * side, 5000, &|| false);
            let without = solve(&problem(false), side * side, 5000, &|| false);
            assert_eq!(with, without, "seed {seed}");
            solved += with.is_some() as usize;
        }
        assert!(solved >= 20, "only {solved} of the grids were solved");
    }

    /// Without the pocket the two robots cannot pass: it gives up.
    #[test]
    fn gives_up_on_a_corridor() {
        let adj: Vec<Vec<(RegionId, u64)>> = vec![vec![(RegionId(1), 1)], vec![(RegionId(0), 1)]];
        let stay = vec![true; 2];
        let allowed = vec![true; 2];
        let d0 = vec![1, 0];
        let d1 = vec![0, 1];
        let p = Problem {
            adjacency: vec![&adj, &adj],
            may_stay: vec![&stay, &stay],
            allowed: vec![&allowed, &allowed],
            to_goal: vec![&d0, &d1],
            starts: vec![0, 1],
            goals: vec![1, 0],
            positive: true,
        };
        assert!(solve(&p, 2, 50, &|| false).is_none());
    }
}
