//! A discrete-event simulation of a plan's execution: each move takes its
//! cost (in seconds per thousand) times a random factor, robots wait only
//! where the schedule says (with no schedule, they never wait), joined
//! moves start together and finish together.

use crate::model::Execution;
use crate::schedule::{Move, Schedule};
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, LogNormal};
use rustc_hash::FxHashMap;

/// What one simulated run saw.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The configuration at the start, then after each event.
    pub configs: Vec<Vec<u32>>,
    /// The index in `configs` from which every robot has finished its
    /// prefix and its first cycle (the window that stands for the cycle).
    pub window: usize,
    /// Whether two robots were ever in one region.
    pub collision: bool,
    /// Whether two robots ever swapped across a border: one moved from `a`
    /// to `b` while the other was moving from `b` to `a`.
    pub exchange: bool,
    /// Whether the run stopped with moves left and none able to start.
    pub stuck: bool,
    /// When the last robot finished its prefix.
    pub prefix_makespan: f64,
    /// The mean time of one cycle, after the first (0 when nothing moves in
    /// the cycle).
    pub cycle_time: f64,
}

/// Simulates one run over the prefix and `cycles` cycles; `cost(a, b)` is
/// the cost of a move in thousandths; delays are log-normal with median 1
/// and shape `sigma`.
pub fn simulate(
    e: &Execution,
    schedule: Option<&Schedule>,
    cost: &dyn Fn(u32, u32) -> u64,
    sigma: f64,
    cycles: usize,
    seed: u64,
) -> Run {
    let n = e.robots();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let delay = LogNormal::new(0.0, sigma.max(0.0)).expect("a finite shape");
    let total = |r: usize| e.prefix_moves[r].len() + (cycles + 1) * e.cycle_moves[r].len();
    let nth = |r: usize, j: usize| -> (u32, usize) {
        let (pre, cyc) = (&e.prefix_moves[r], &e.cycle_moves[r]);
        if j < pre.len() {
            (pre[j], 0)
        } else {
            let k = j - pre.len();
            (cyc[k % cyc.len()], k / cyc.len())
        }
    };
    let empty = Schedule::default();
    let s = schedule.unwrap_or(&empty);
    let mut joined: FxHashMap<Move, usize> = FxHashMap::default();
    for (i, set) in s.together.iter().enumerate() {
        for &m in set {
            joined.insert(m, i);
        }
    }
    let every = |set: usize| {
        s.together[set]
            .iter()
            .all(|m| e.is_cycle_step(m.step as usize))
    };
    let mut done: FxHashMap<Move, usize> = FxHashMap::default();
    let mut j = vec![0usize; n];
    let mut region: Vec<u32> = (0..n).map(|r| e.paths[r][0]).collect();
    let mut busy = vec![false; n];
    // In flight: (finish time, robots and their moves).
    let mut flight: Vec<(f64, Vec<(usize, Move)>)> = Vec::new();
    let mut now = 0.0f64;
    let mut run = Run {
        configs: vec![region.clone()],
        window: 0,
        collision: false,
        exchange: false,
        stuck: false,
        prefix_makespan: 0.0,
        cycle_time: 0.0,
    };
    let mut prefix_done_at = vec![None; n];
    let mut first_cycle_done = vec![false; n];
    let mut first_cycle_at = vec![0.0f64; n];
    for r in 0..n {
        if e.prefix_moves[r].is_empty() {
            prefix_done_at[r] = Some(0.0);
        }
        if e.prefix_moves[r].is_empty() && e.cycle_moves[r].is_empty() {
            first_cycle_done[r] = true;
        }
    }
    let mut window_set = false;
    loop {
        // Start every move that may start now.
        let mut started = true;
        while started {
            started = false;
            for r in 0..n {
                if busy[r] || j[r] >= total(r) {
                    continue;
                }
                let (step, occ) = nth(r, j[r]);
                let m = Move {
                    robot: r as u32,
                    step,
                };
                let members: Vec<(usize, Move)> = match joined.get(&m) {
                    Some(&set) if every(set) || occ == 0 => s.together[set]
                        .iter()
                        .map(|&x| (x.robot as usize, x))
                        .collect(),
                    _ => vec![(r, m)],
                };
                let ready = members.iter().all(|&(rr, x)| {
                    !busy[rr] && j[rr] < total(rr) && {
                        let (st, o) = nth(rr, j[rr]);
                        st == x.step && (members.len() == 1 || o == occ || !every(joined[&x])) && {
                            s.before.iter().filter(|b| b.then == x).all(|b| {
                                let have = done.get(&b.first).copied().unwrap_or(0);
                                let both = e.is_cycle_step(b.first.step as usize)
                                    && e.is_cycle_step(b.then.step as usize);
                                if both {
                                    o < b.lag as usize || have > o - b.lag as usize
                                } else {
                                    o > 0 || have > 0
                                }
                            })
                        }
                    }
                });
                if !ready {
                    continue;
                }
                let mut finish = now;
                // Moves under way, and those of this start: two of them in
                // opposite directions across one border are an exchange.
                let ends = |rr: usize, x: &Move| {
                    (
                        e.paths[rr][x.step as usize],
                        e.paths[rr][x.step as usize + 1],
                    )
                };
                for (i, &(rr, x)) in members.iter().enumerate() {
                    let (a, b) = ends(rr, &x);
                    let opposite = |&(q, y): &(usize, Move)| q != rr && ends(q, &y) == (b, a);
                    if flight.iter().flat_map(|(_, m)| m).any(opposite)
                        || members[..i].iter().any(opposite)
                    {
                        run.exchange = true;
                    }
                }
                for &(rr, x) in &members {
                    let (a, b) = (
                        e.paths[rr][x.step as usize],
                        e.paths[rr][x.step as usize + 1],
                    );
                    let d = cost(a, b) as f64 / 1000.0 * delay.sample(&mut rng);
                    finish = finish.max(now + d);
                    busy[rr] = true;
                }
                flight.push((finish, members));
                started = true;
            }
        }
        if flight.is_empty() {
            run.stuck = (0..n).any(|r| j[r] < total(r));
            break;
        }
        // The next event to finish (the first on ties).
        let k = (0..flight.len())
            .min_by(|&a, &b| flight[a].0.total_cmp(&flight[b].0))
            .expect("something is in flight");
        let (t, members) = flight.remove(k);
        now = t;
        for &(r, x) in &members {
            region[r] = e.paths[r][x.step as usize + 1];
            busy[r] = false;
            j[r] += 1;
            *done.entry(x).or_insert(0) += 1;
            if prefix_done_at[r].is_none() && j[r] >= e.prefix_moves[r].len() {
                prefix_done_at[r] = Some(now);
            }
            if !first_cycle_done[r] && j[r] >= e.prefix_moves[r].len() + e.cycle_moves[r].len() {
                first_cycle_done[r] = true;
                first_cycle_at[r] = now;
            }
        }
        let mut sorted = region.clone();
        sorted.sort_unstable();
        if sorted.windows(2).any(|w| w[0] == w[1]) {
            run.collision = true;
        }
        run.configs.push(region.clone());
        if !window_set && first_cycle_done.iter().all(|&d| d) {
            run.window = run.configs.len() - 1;
            window_set = true;
        }
    }
    run.prefix_makespan = prefix_done_at
        .iter()
        .map(|t| t.unwrap_or(now))
        .fold(0.0, f64::max);
    let moving: Vec<usize> = (0..n).filter(|&r| !e.cycle_moves[r].is_empty()).collect();
    if cycles > 0 && !moving.is_empty() {
        let start = moving
            .iter()
            .map(|&r| first_cycle_at[r])
            .fold(0.0, f64::max);
        run.cycle_time = (now - start).max(0.0) / cycles as f64;
    }
    if !window_set {
        run.window = run.configs.len().saturating_sub(1);
    }
    run
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two robots that swap across one border, one move each at the same
    /// time: an exchange.
    #[test]
    fn opposite_moves_at_once_are_an_exchange() {
        let e = Execution::new(&[vec![0, 1]], &[vec![1, 0], vec![1, 0]]).unwrap();
        let unit = |_: u32, _: u32| 1000;
        let run = simulate(&e, None, &unit, 0.0, 1, 0);
        assert!(run.exchange);
        // Moves one after another along a line are none.
        let e = Execution::new(&[vec![0, 2], vec![1, 2]], &[vec![1, 3]]).unwrap();
        let run = simulate(&e, None, &unit, 0.0, 1, 0);
        assert!(!run.exchange);
    }

    /// The same seed gives the same run.
    #[test]
    fn runs_are_deterministic_by_seed() {
        let e = Execution::new(&[vec![0, 2]], &[vec![1, 3], vec![0, 2]]).unwrap();
        let unit = |_: u32, _: u32| 1000;
        let a = simulate(&e, None, &unit, 0.5, 3, 7);
        let b = simulate(&e, None, &unit, 0.5, 3, 7);
        assert_eq!(a, b);
    }
}
