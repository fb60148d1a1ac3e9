//! Lifting a run of the quotient back to one run per robot: at each step
//! the cheapest legal assignment, and among those the one that moves the
//! fewest robots (the paper's section VI). When one traversal of the cycle
//! leaves the robots permuted, the cycle is repeated until every robot is
//! back where it was. Robots are assigned only within their block of
//! interchangeable robots.

use crate::model::team::TeamSpec;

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
    // Blocks of more than 8 robots: a minimum-cost matching per block
    // instead of the exhaustive search, whose branching grows with the
    // block; the exhaustive search still decides when the matching swaps
    // two robots.
    let large = spec.layout.blocks.iter().any(|b| b.robots.len() > 8);
    let matched = if large {
        by_matching(spec, &canonical, to)
    } else {
        None
    };
    let by_slot = match matched {
        Some(m) => m,
        None => {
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
            best?.1
        }
    };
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

/// Per block, the cheapest assignment of the robots at `from` (canonical)
/// to the slots of `to`, fewest movers among the cheapest (the cost is
/// weighted so that a move counts less than any difference in cost);
/// `None` when some robot has no legal target or two robots would swap.
fn by_matching(spec: &TeamSpec<'_>, from: &[u16], to: &[u16]) -> Option<Vec<u16>> {
    let mut by_slot = vec![0u16; from.len()];
    for block in &spec.layout.blocks {
        let slots = block.slots();
        let movers = slots.len() as u64 + 1;
        let cost: Vec<Vec<u64>> = slots
            .clone()
            .map(|i| {
                slots
                    .clone()
                    .map(|j| {
                        let (p, q) = (from[i], to[j]);
                        spec.class_of_slot(i)
                            .move_cost(
                                spec.env,
                                ltlteam_env::RegionId(p as u32),
                                ltlteam_env::RegionId(q as u32),
                            )
                            .map_or(crate::model::assignment::INF, |c| {
                                c * movers + u64::from(p != q)
                            })
                    })
                    .collect()
            })
            .collect();
        let chosen = crate::model::assignment::assignment(&cost)?;
        for (r, &j) in chosen.iter().enumerate() {
            if cost[r][j] >= crate::model::assignment::INF {
                return None;
            }
            by_slot[slots.start + r] = to[slots.start + j];
        }
    }
    let n = from.len();
    for i in 0..n {
        for k in 0..i {
            let swapped = by_slot[k] == from[i] && from[k] == by_slot[i] && from[i] != by_slot[i];
            if swapped {
                return None;
            }
        }
    }
    Some(by_slot)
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
    let mut cycles = 0usize;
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
        // The cycles needed are the order of a fixed permutation of each
        // block: at most 15 for 8 robots, but up to Landau's function of
        // the block's size beyond. Give up only when the suffix would be
        // huge.
        if cycles
            .saturating_mul(cycle.len())
            .saturating_mul(start.len())
            > 1 << 26
        {
            return None;
        }
    }
    Some(RobotRun {
        prefix: out_prefix,
        suffix,
        suffix_cycles: cycles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cost and movers of an assignment of robots at `from` to `to`.
    fn figures(spec: &TeamSpec<'_>, from: &[u16], to: &[u16]) -> (u64, usize) {
        from.iter().zip(to).fold((0, 0), |(c, m), (&p, &q)| {
            let cost = spec
                .class_of_slot(0)
                .move_cost(
                    spec.env,
                    ltlteam_env::RegionId(p as u32),
                    ltlteam_env::RegionId(q as u32),
                )
                .expect("a legal move");
            (c + cost, m + usize::from(p != q))
        })
    }

    #[test]
    fn matching_for_large_blocks_is_as_cheap_as_the_exhaustive_search() {
        // 10 robots on a 5 x 5 grid; random legal joint steps.
        let k = 5;
        let cell = |c: usize| format!("c{}", c);
        let mut edges = String::new();
        for c in 0..k * k {
            if c % k + 1 < k {
                edges.push_str(&format!("    - [{}, {}]\n", cell(c), cell(c + 1)));
            }
            if c + k < k * k {
                edges.push_str(&format!("    - [{}, {}]\n", cell(c), cell(c + k)));
            }
        }
        let regions: Vec<String> = (0..k * k).map(cell).collect();
        let robots: String = (0..10)
            .map(|i| format!("  - {{name: R{i}, start: {}}}\n", cell(i * 2)))
            .collect();
        let text = format!(
            "environment:\n  regions: [{}]\n  edges:\n{edges}robots:\n{robots}task: \"G F c24\"\n",
            regions.join(", ")
        );
        let m = ltlteam_env::parse_mission(&text).unwrap();
        let model = crate::task_model(&m, None).unwrap();
        let spec = model.team(&m);
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as usize
        };
        let neighbours = |p: usize| -> Vec<usize> {
            let mut v = vec![p];
            if p % k > 0 {
                v.push(p - 1)
            }
            if p % k + 1 < k {
                v.push(p + 1)
            }
            if p >= k {
                v.push(p - k)
            }
            if p + k < k * k {
                v.push(p + k)
            }
            v
        };
        let mut pos: Vec<u16> = (0..10).map(|i| (i * 2) as u16).collect();
        let mut compared = 0;
        for _ in 0..400 {
            // A random joint step without sharing or swaps.
            let mut to = pos.clone();
            for i in 0..pos.len() {
                let options = neighbours(pos[i] as usize);
                let q = options[next() % options.len()] as u16;
                let clash = (0..pos.len())
                    .any(|j| j != i && (to[j] == q || (j < i && to[j] == pos[i] && pos[j] == q)));
                if !clash && !(i + 1..pos.len()).any(|j| pos[j] == q) {
                    to[i] = q;
                }
            }
            let canonical_to = spec.layout.of_robots(&to);
            let canonical_from = spec.layout.of_robots(&pos);
            if let Some(m) = by_matching(&spec, &canonical_from, &canonical_to) {
                let mut best = None;
                let mut cur = vec![0u16; pos.len()];
                let mut used = vec![false; pos.len()];
                search(
                    &spec,
                    &canonical_from,
                    &canonical_to,
                    0,
                    (0, 0),
                    &mut cur,
                    &mut used,
                    &mut best,
                );
                let (want, _) = best.expect("the step is legal");
                assert_eq!(figures(&spec, &canonical_from, &m), want);
                compared += 1;
            }
            pos = assign(&spec, &pos, &canonical_to).expect("a legal step lifts");
        }
        assert!(compared > 300, "{compared}");
    }
}
