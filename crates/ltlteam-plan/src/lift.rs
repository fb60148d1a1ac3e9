//! Lifting a run of the quotient back to one run per robot: at each step
//! the cheapest legal assignment, and among those the one that moves the
//! fewest robots (the paper's section VI). When one traversal of the cycle
//! leaves the robots permuted, the cycle is repeated until every robot is
//! back where it was. Robots are assigned only within their block of
//! interchangeable robots.

use crate::team::TeamSpec;

/// The assignment of robots (at `from`, in robot order) to the regions of
/// `to` (a canonical configuration, regions by slot): the cheapest legal
/// one, then the one moving fewest robots, then the first in a fixed
/// order. `None` when there is none.
///
/// The choice depends on the canonical configuration only, never on which
/// robot of a block is where: so one traversal of a cycle permutes the
/// robots of each block by a fixed permutation, and repeating the cycle
/// brings every robot back.
pub fn assign(spec: &TeamSpec<'_>, from: &[u16], to: &[u16]) -> Option<Vec<u16>> {
    let canonical = spec.layout.of_robots(from);
    let mut best: Option<((u64, usize), Vec<u16>)> = None;
    let mut cur = vec![0u16; from.len()];
    let mut used = vec![false; to.len()];
    search(
        spec,
        &canonical,
        to,
        0,
        (0, 0),
        &mut cur,
        &mut used,
        &mut best,
    );
    let (_, by_slot) = best?;
    // Robot r is in the slot of its block that holds its region.
    let robot_block = spec.layout.block_of_robot(from.len());
    Some(
        from.iter()
            .enumerate()
            .map(|(r, p)| {
                let slots = spec.layout.blocks[robot_block[r]].slots();
                let k = canonical[slots.clone()]
                    .binary_search(p)
                    .expect("a robot's region is in its block");
                by_slot[slots.start + k]
            })
            .collect(),
    )
}

#[allow(clippy::too_many_arguments)]
fn search(
    spec: &TeamSpec<'_>,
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
    let block = &spec.layout.blocks[spec.layout.block_of[i]];
    for j in block.slots() {
        let q = to[j];
        if used[j] {
            continue;
        }
        let Some(c) = spec.class_of_slot(i).move_cost(
            spec.env,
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
            spec,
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

/// Lifts quotient configurations (canonical) to robot configurations,
/// starting with the robots at `start`.
pub fn lift(
    spec: &TeamSpec<'_>,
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
            pos = assign(spec, &pos, set)?;
        } else if &spec.layout.of_robots(&pos) != *set {
            return None;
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
                pos = assign(spec, &pos, set)?;
            }
            suffix.push(pos.clone());
        }
        // Close the cycle: back to the entry's set.
        pos = assign(spec, &pos, &cycle[0])?;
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
