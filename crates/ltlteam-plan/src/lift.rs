//! Lifting a run of the quotient back to one run per robot: at each step
//! the cheapest legal assignment, and among those the one that moves the
//! fewest robots (the paper's section VI). When one traversal of the cycle
//! leaves the robots permuted, the cycle is repeated until every robot is
//! back where it was.

use ltlteam_env::Environment;

/// The assignment of robots (at `from`, in robot order) to the regions of
/// `to`: the cheapest legal one, then the one moving fewest robots, then
/// the first in a fixed order. `None` when there is none.
///
/// The choice depends on the occupied regions only, never on which robot
/// is where: so one traversal of a cycle permutes the robots by a fixed
/// permutation, and repeating the cycle brings every robot back.
pub fn assign(env: &Environment, from: &[u16], to: &[u16]) -> Option<Vec<u16>> {
    let mut sorted = from.to_vec();
    sorted.sort_unstable();
    let mut best: Option<((u64, usize), Vec<u16>)> = None;
    let mut cur = vec![0u16; from.len()];
    let mut used = vec![false; to.len()];
    search(env, &sorted, to, 0, (0, 0), &mut cur, &mut used, &mut best);
    let (_, by_region) = best?;
    Some(
        from.iter()
            .map(|p| by_region[sorted.binary_search(p).expect("from is in sorted")])
            .collect(),
    )
}

#[allow(clippy::too_many_arguments)]
fn search(
    env: &Environment,
    from: &[u16],
    to: &[u16],
    i: usize,
    cost: (u64, usize),
    cur: &mut Vec<u16>,
    used: &mut Vec<bool>,
    best: &mut Option<((u64, usize), Vec<u16>)>,
) {
    if best.as_ref().is_some_and(|(b, _)| cost >= *b) {
        return;
    }
    if i == from.len() {
        *best = Some((cost, cur.clone()));
        return;
    }
    let p = from[i];
    for (j, &q) in to.iter().enumerate() {
        if used[j] {
            continue;
        }
        let Some(c) = env.move_cost(
            ltlteam_env::RegionId(p as u32),
            ltlteam_env::RegionId(q as u32),
        ) else {
            continue;
        };
        if (0..i).any(|k| cur[k] == p && from[k] == q) {
            continue;
        }
        used[j] = true;
        cur[i] = q;
        search(
            env,
            from,
            to,
            i + 1,
            (cost.0 + c, cost.1 + usize::from(p != q)),
            cur,
            used,
            best,
        );
        used[j] = false;
    }
}

/// A run of the team per robot: `prefix` and `suffix` configurations, each
/// listing the region of every robot in robot order.
pub struct RobotRun {
    /// Configurations before the cycle.
    pub prefix: Vec<Vec<u16>>,
    /// The cycle, repeated `suffix_cycles` times so that robots return.
    pub suffix: Vec<Vec<u16>>,
    /// How many traversals of the quotient cycle the suffix holds.
    pub suffix_cycles: usize,
}

/// Lifts quotient configurations (sorted region sets) to robot
/// configurations, starting with the robots at `start`.
pub fn lift(
    env: &Environment,
    start: &[u16],
    prefix: &[Vec<u16>],
    cycle: &[Vec<u16>],
) -> Option<RobotRun> {
    let mut pos = start.to_vec();
    let mut out_prefix = Vec::new();
    let seq: Vec<&Vec<u16>> = prefix.iter().chain(cycle.iter()).collect();
    // The first configuration is the start itself.
    for (k, set) in seq.iter().enumerate() {
        if k > 0 {
            pos = assign(env, &pos, set)?;
        } else {
            let mut sorted = pos.clone();
            sorted.sort_unstable();
            if &sorted != *set {
                return None;
            }
        }
        if k < prefix.len() {
            out_prefix.push(pos.clone());
        } else {
            break;
        }
    }
    let entry = pos.clone();
    let mut suffix = Vec::new();
    let mut cycles = 0;
    loop {
        cycles += 1;
        for (k, set) in cycle.iter().enumerate() {
            if k > 0 {
                pos = assign(env, &pos, set)?;
            }
            suffix.push(pos.clone());
        }
        // Close the cycle: back to the entry's set.
        pos = assign(env, &pos, &cycle[0])?;
        if pos == entry {
            break;
        }
        if cycles > 40320 {
            return None;
        }
    }
    Some(RobotRun {
        prefix: out_prefix,
        suffix,
        suffix_cycles: cycles,
    })
}
