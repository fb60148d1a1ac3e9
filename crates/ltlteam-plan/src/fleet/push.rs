//! Robots pushed to their goals through a crowd, one move at a time.
//!
//! Prioritised routing parks every robot without a demand back where it
//! started: in a crowd, a robot on its way to a goal waits for, or winds
//! round, robots that step aside and back. Here the robots with a goal go
//! in turn along a cheapest way (a move into an occupied region counts
//! twice), and a region ahead that is taken is cleared by a chain: the
//! robot there steps towards the nearest empty region, the robot there
//! before it steps after it, and so on, each into a region just left, the
//! last into the empty one (as in "push and rotate", de Wilde, ter Mors &
//! Witteveen, JAIR 2014, without the rotations). A chain of `k` robots
//! costs `k` moves, and nobody steps back. Robots at their goals stay put.
//!
//! The moves come one at a time, each into an empty region; they are then
//! packed into steps, a move joining the last step when it touches none of
//! that step's regions (so it commutes with the step's other moves): no two
//! robots share a region, none swap, none follows another. It is a
//! heuristic: the caller keeps it when it is cheaper than
//! prioritised routing and the verifier accepts it.

use ltlteam_env::RegionId;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// What pushing reads of the team.
pub(crate) struct Problem<'a> {
    /// Per robot, its class's moves: `(to, cost)` from each region.
    pub adjacency: Vec<&'a [Vec<(RegionId, u64)>]>,
    /// Per robot, whether it may be in each region (and wait there).
    pub wait: &'a dyn Fn(usize, usize) -> bool,
    /// Per robot, whether it may end the route in each region.
    pub rest: &'a dyn Fn(usize, usize) -> bool,
    /// The robots' starts.
    pub starts: Vec<u16>,
    /// The robots' goals (a robot not in `order` has none: it ends where
    /// the pushes leave it).
    pub goals: Vec<u16>,
    /// Robots that never move (at their goals from the start).
    pub fixed: Vec<bool>,
    /// What a chain that ends on the pusher's way ahead costs more, in
    /// moves of its last robot (that region will need clearing again).
    pub ahead: u64,
}

/// A pusher gives up after this many moves per region of the workspace.
const MOVES_PER_REGION: usize = 4;

/// The plan is given up past this many entries (moves times robots).
const MAX_ENTRIES: usize = 20_000_000;

const NONE: u32 = u32::MAX;

/// Scratch space of the searches, reused.
struct Scratch {
    dist: Vec<u64>,
    prev: Vec<u32>,
    heap: BinaryHeap<Reverse<(u64, u32)>>,
    touched: Vec<u32>,
    holes: Vec<u32>,
}

/// A region with no empty region behind robots that may move counts as
/// this far from one.
fn regions_cap(regions: usize) -> u32 {
    regions.min(u32::MAX as usize / 2) as u32
}

impl Scratch {
    fn new(regions: usize) -> Scratch {
        Scratch {
            dist: vec![u64::MAX; regions],
            prev: vec![NONE; regions],
            heap: BinaryHeap::new(),
            touched: Vec::new(),
            holes: Vec::new(),
        }
    }

    fn reset(&mut self) {
        for &r in &self.touched {
            self.dist[r as usize] = u64::MAX;
            self.prev[r as usize] = NONE;
        }
        self.touched.clear();
        self.heap.clear();
    }

    fn reach(&mut self, r: u32, d: u64, from: u32) -> bool {
        if d >= self.dist[r as usize] {
            return false;
        }
        if self.dist[r as usize] == u64::MAX {
            self.touched.push(r);
        }
        self.dist[r as usize] = d;
        self.prev[r as usize] = from;
        self.heap.push(Reverse((d, r)));
        true
    }

    /// The regions from the search's source to `to`, source first.
    fn way(&self, to: u32) -> Vec<u16> {
        let mut way = vec![to as u16];
        let mut at = to;
        while self.prev[at as usize] != NONE {
            at = self.prev[at as usize];
            way.push(at as u16);
        }
        way.reverse();
        way
    }
}

/// The robots of `order` pushed to their goals in turn: every
/// configuration from the start, one move apart; `None` when a robot finds
/// no way (robots at their goals across it), passes its share of moves, or
/// `stop` says so.
pub(crate) fn solve(
    p: &Problem<'_>,
    order: &[usize],
    regions: usize,
    stop: &dyn Fn() -> bool,
) -> Option<Vec<Vec<u16>>> {
    let n = p.starts.len();
    let mut at = p.starts.clone();
    let mut who: Vec<u32> = vec![NONE; regions];
    for (i, &r) in at.iter().enumerate() {
        who[r as usize] = i as u32;
    }
    let mut fixed = p.fixed.clone();
    let mut moved: Vec<(u32, u16)> = Vec::new();
    let mut scratch = Scratch::new(regions);
    let budget = MOVES_PER_REGION * regions + 16;
    for &i in order {
        let goal = p.goals[i];
        let mut moves = 0;
        let mut way: Vec<u16> = Vec::new();
        while at[i] != goal {
            if stop() || moves > budget || moved.len().saturating_mul(n) > MAX_ENTRIES {
                return None;
            }
            // The way ahead, again when the region ahead is no longer
            // open to it.
            if way.len() < 2
                || way[0] != at[i]
                || who[way[1] as usize] != NONE && fixed[who[way[1] as usize] as usize]
            {
                way = cheapest_way(p, i, &at, &who, &fixed, goal, &mut scratch)?;
            }
            let next = way[1];
            if who[next as usize] != NONE {
                let chain = clear(p, i, next, &at, &who, &fixed, &way, &mut scratch)?;
                // The last robot of the chain steps into the empty region
                // first, then each one after it.
                for w in chain.windows(2).rev() {
                    let j = who[w[0] as usize] as usize;
                    step(&mut at, &mut who, j, w[1], &mut moved);
                    moves += 1;
                }
                if chain[1..].iter().any(|r| way[2..].contains(r)) {
                    // A robot now stands on the way ahead: find it again
                    // after this move.
                    way.clear();
                }
            }
            step(&mut at, &mut who, i, next, &mut moved);
            moves += 1;
            if !way.is_empty() {
                way.remove(0);
            }
        }
        fixed[i] = true;
    }
    Some(packed(&p.starts, &moved, regions))
}

fn step(at: &mut [u16], who: &mut [u32], i: usize, to: u16, moved: &mut Vec<(u32, u16)>) {
    debug_assert_eq!(who[to as usize], NONE);
    who[at[i] as usize] = NONE;
    who[to as usize] = i as u32;
    at[i] = to;
    moved.push((i as u32, to));
}

/// The configurations of the moves `moved` from `starts`, each move in the
/// last step when neither of its regions is one of that step's, else in a
/// step of its own.
fn packed(starts: &[u16], moved: &[(u32, u16)], regions: usize) -> Vec<Vec<u16>> {
    let mut configs = vec![starts.to_vec()];
    let mut touched: Vec<usize> = vec![0; regions];
    let mut steps = 0;
    for &(i, to) in moved {
        let last = configs.last().expect("the start");
        let from = last[i as usize];
        if steps == 0 || touched[from as usize] == steps || touched[to as usize] == steps {
            configs.push(last.clone());
            steps += 1;
        }
        touched[from as usize] = steps;
        touched[to as usize] = steps;
        configs.last_mut().expect("a step")[i as usize] = to;
    }
    configs
}

/// Robot `i`'s cheapest way from where it is to `goal`, around robots that
/// stay put, a move into a region another robot holds counting once more
/// per region between it and the nearest empty one (the chain that clears
/// it, about).
fn cheapest_way(
    p: &Problem<'_>,
    i: usize,
    at: &[u16],
    who: &[u32],
    fixed: &[bool],
    goal: u16,
    s: &mut Scratch,
) -> Option<Vec<u16>> {
    // Moves from each region to the nearest empty one, through regions of
    // robots that may move (by `i`'s moves).
    let holes = &mut s.holes;
    holes.clear();
    holes.resize(who.len(), u32::MAX);
    let mut queue = std::collections::VecDeque::new();
    for (r, &w) in who.iter().enumerate() {
        if w == NONE && (p.wait)(i, r) {
            holes[r] = 0;
            queue.push_back(r);
        }
    }
    while let Some(u) = queue.pop_front() {
        for &(q, _) in &p.adjacency[i][u] {
            let r = q.index();
            let held = who[r];
            if holes[r] == u32::MAX && held != NONE && !fixed[held as usize] {
                holes[r] = holes[u] + 1;
                queue.push_back(r);
            }
        }
    }
    s.reset();
    s.reach(at[i] as u32, 0, NONE);
    while let Some(Reverse((d, u))) = s.heap.pop() {
        if d > s.dist[u as usize] {
            continue;
        }
        if u == goal as u32 {
            return Some(s.way(u));
        }
        for &(q, c) in &p.adjacency[i][u as usize] {
            let r = q.index();
            let held = who[r];
            if held != NONE && fixed[held as usize] || !(p.wait)(i, r) {
                continue;
            }
            let extra = if held != NONE && held as usize != i {
                c.saturating_mul(u64::from(s.holes[r].min(regions_cap(who.len()))))
            } else {
                0
            };
            s.reach(r as u32, d + c + extra, u);
        }
    }
    None
}

/// A chain that empties region `v` for robot `i`: `v` first, then the
/// regions its robots step into in turn, the last one empty. The cheapest
/// such chain, counting twice each move and [`Problem::ahead`] moves more
/// for an end on `i`'s way ahead.
#[allow(clippy::too_many_arguments)]
fn clear(
    p: &Problem<'_>,
    i: usize,
    v: u16,
    at: &[u16],
    who: &[u32],
    fixed: &[bool],
    way: &[u16],
    s: &mut Scratch,
) -> Option<Vec<u16>> {
    s.reset();
    // Moves counted twice, and `ahead` more where the chain ends on the
    // way ahead.
    s.reach(v as u32, 0, NONE);
    while let Some(Reverse((d, u))) = s.heap.pop() {
        if d > s.dist[u as usize] {
            continue;
        }
        let o = who[u as usize];
        if o == NONE {
            return Some(s.way(u));
        }
        let o = o as usize;
        for &(q, c) in &p.adjacency[o][u as usize] {
            let r = q.index();
            let held = who[r];
            if r == at[i] as usize
                || held != NONE && (fixed[held as usize] || held as usize == i)
                || !(p.rest)(o, r)
            {
                continue;
            }
            let ahead = u64::from(held == NONE && way.contains(&(r as u16))) * p.ahead * c;
            s.reach(r as u32, d + 2 * c + 2 * ahead, u);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `w` × `h` grid's moves, each costing 1,000.
    fn grid(w: usize, h: usize) -> Vec<Vec<(RegionId, u64)>> {
        (0..w * h)
            .map(|r| {
                let (x, y) = (r % w, r / w);
                let mut out = Vec::new();
                if x > 0 {
                    out.push((RegionId((r - 1) as u32), 1000));
                }
                if x + 1 < w {
                    out.push((RegionId((r + 1) as u32), 1000));
                }
                if y > 0 {
                    out.push((RegionId((r - w) as u32), 1000));
                }
                if y + 1 < h {
                    out.push((RegionId((r + w) as u32), 1000));
                }
                out
            })
            .collect()
    }

    fn moves(configs: &[Vec<u16>]) -> usize {
        configs
            .windows(2)
            .map(|w| w[0].iter().zip(&w[1]).filter(|(a, b)| a != b).count())
            .sum()
    }

    /// Every robot that moves in a step moves to a neighbouring region
    /// that was empty before the step, and no two end in one region.
    fn lawful(adj: &[Vec<(RegionId, u64)>], configs: &[Vec<u16>]) -> bool {
        configs.windows(2).all(|w| {
            let distinct = {
                let mut c = w[1].clone();
                c.sort_unstable();
                c.windows(2).all(|x| x[0] != x[1])
            };
            distinct
                && (0..w[0].len()).filter(|&i| w[0][i] != w[1][i]).all(|i| {
                    !w[0].contains(&w[1][i])
                        && adj[w[0][i] as usize]
                            .iter()
                            .any(|&(q, _)| q.0 as u16 == w[1][i])
                })
        })
    }

    #[test]
    fn moves_that_touch_other_regions_share_a_step() {
        // Two robots on separate rows each move twice: two steps; a robot
        // stepping into the region another just left waits a step.
        let moved = [(0, 1), (1, 5), (0, 2), (1, 6)];
        let configs = packed(&[0, 4], &moved, 8);
        assert_eq!(configs, vec![vec![0, 4], vec![1, 5], vec![2, 6]]);
        let chain = [(1, 2), (0, 1)];
        let configs = packed(&[0, 1], &chain, 3);
        assert_eq!(configs, vec![vec![0, 1], vec![0, 2], vec![1, 2]]);
    }

    #[test]
    fn a_robot_through_a_full_row_pushes_each_robot_ahead_one_step_aside() {
        // A row 0-4 with a pocket above each of 1, 2 and 3 (regions 5, 6,
        // 7): robot 0 goes from 0 to 4 through robots 1-3. Each of them
        // steps up into its pocket once: 4 + 3 moves, where stepping aside
        // and back would take 4 + 6.
        let mut adj = grid(5, 1);
        adj.extend((0..3).map(|_| Vec::new()));
        for (pocket, below) in [(5usize, 1usize), (6, 2), (7, 3)] {
            adj[pocket].push((RegionId(below as u32), 1000));
            adj[below].push((RegionId(pocket as u32), 1000));
        }
        let yes = |_: usize, _: usize| true;
        let p = Problem {
            adjacency: vec![&adj[..]; 4],
            wait: &yes,
            rest: &yes,
            starts: vec![0, 1, 2, 3],
            goals: vec![4, 1, 2, 3],
            fixed: vec![false; 4],
            ahead: 1,
        };
        let configs = solve(&p, &[0], 8, &|| false).expect("a plan");
        assert_eq!(configs.last().unwrap(), &vec![4, 5, 6, 7]);
        assert_eq!(moves(&configs), 7);
        assert!(lawful(&adj, &configs));
    }

    #[test]
    fn robots_at_their_goals_are_gone_round_and_a_walled_goal_fails() {
        // A 3 × 3 grid, robot 1 fixed in the middle: robot 0 goes round it
        // from one corner to the opposite one (4 moves).
        let adj = grid(3, 3);
        let yes = |_: usize, _: usize| true;
        let mut p = Problem {
            adjacency: vec![&adj[..]; 2],
            wait: &yes,
            rest: &yes,
            starts: vec![0, 4],
            goals: vec![8, 4],
            fixed: vec![false, true],
            ahead: 1,
        };
        let configs = solve(&p, &[0], 9, &|| false).expect("a plan");
        assert_eq!(moves(&configs), 4);
        assert_eq!(configs.last().unwrap(), &vec![8, 4]);
        // On a path of 3, robot 1 fixed in the middle walls off the end.
        let line = grid(3, 1);
        p.adjacency = vec![&line[..]; 2];
        p.starts = vec![0, 1];
        p.goals = vec![2, 1];
        assert_eq!(solve(&p, &[0], 3, &|| false), None);
    }

    #[test]
    fn a_chain_steps_only_where_its_robots_may_rest() {
        // A 3 × 2 grid (0 1 2 below, 3 4 5 above): robot 0 goes from 0 to
        // 2, robot 1 at 1 is in its way. Free to rest anywhere, robot 1
        // steps up to 4 (3 moves in all); not allowed to rest at 4, it is
        // pushed on to 2 and then up to 5 (4 moves), never entering 4.
        let adj = grid(3, 2);
        let yes = |_: usize, _: usize| true;
        let mut p = Problem {
            adjacency: vec![&adj[..]; 2],
            wait: &yes,
            rest: &yes,
            starts: vec![0, 1],
            goals: vec![2, 1],
            fixed: vec![false; 2],
            ahead: 1,
        };
        let free = solve(&p, &[0], 6, &|| false).expect("a plan");
        assert_eq!(
            (moves(&free), free.last().unwrap().clone()),
            (3, vec![2, 4])
        );
        let rest = |i: usize, r: usize| !(i == 1 && r == 4);
        p.rest = &rest;
        let kept = solve(&p, &[0], 6, &|| false).expect("a plan");
        assert!(lawful(&adj, &kept));
        assert_eq!(
            (moves(&kept), kept.last().unwrap().clone()),
            (4, vec![2, 5])
        );
        assert!(kept.iter().all(|c| c[1] != 4));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

        /// On a 6 × 5 grid with robots on random cells, some with goals:
        /// a pushed plan moves robots lawfully, each into a region empty
        /// before the step, and leaves every pusher at its goal and every
        /// fixed robot where it was.
        #[test]
        fn pushes_are_lawful_and_end_at_the_goals(
            cells in proptest::sample::subsequence((0u16..30).collect::<Vec<_>>(), 4..24),
            goals in proptest::collection::vec(0u16..30, 3),
            fixed_first in proptest::bool::ANY,
        ) {
            let adj = grid(6, 5);
            let yes = |_: usize, _: usize| true;
            let n = cells.len();
            // The first three robots get distinct goals; with
            // `fixed_first`, robot 3 is fixed at its start (off those
            // goals).
            let mut wanted = goals.clone();
            wanted.sort_unstable();
            wanted.dedup();
            let mut goal = cells.clone();
            let mut order = Vec::new();
            for (i, &g) in wanted.iter().enumerate() {
                goal[i] = g;
                order.push(i);
            }
            let mut fixed = vec![false; n];
            if fixed_first && n > wanted.len() && !wanted.contains(&cells[wanted.len()]) {
                fixed[wanted.len()] = true;
            }
            let p = Problem {
                adjacency: vec![&adj[..]; n],
                wait: &yes,
                rest: &yes,
                starts: cells.clone(),
                goals: goal.clone(),
                fixed: fixed.clone(),
                ahead: 2,
            };
            if let Some(configs) = solve(&p, &order, 30, &|| false) {
                proptest::prop_assert!(lawful(&adj, &configs));
                let last = configs.last().unwrap();
                for &i in &order {
                    proptest::prop_assert_eq!(last[i], goal[i]);
                }
                for i in (0..n).filter(|&i| fixed[i]) {
                    proptest::prop_assert!(configs.iter().all(|c| c[i] == cells[i]));
                }
            } else {
                // Without a fixed robot, every goal of an open grid with a
                // free cell is reachable by pushing.
                proptest::prop_assert!(fixed.iter().any(|&f| f) || wanted.len() > 1);
            }
        }
    }
}
