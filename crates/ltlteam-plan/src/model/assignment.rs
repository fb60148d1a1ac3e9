//! The minimum-cost assignment of rows to distinct columns, by the
//! Hungarian method with potentials: robots to demands (the routed first
//! plans) and robots to the slots of a configuration (the lifting).

/// The cost of a pair that may not be assigned: larger than any sum of
/// real costs, small enough that sums of a few do not overflow.
pub(crate) const INF: u64 = u64::MAX / 4;

/// The minimum-cost assignment of rows to distinct columns (rows ≤
/// columns), by the Hungarian method with potentials; `None` when some row
/// has no finite column left.
pub(crate) fn assignment(cost: &[Vec<u64>]) -> Option<Vec<usize>> {
    let rows = cost.len();
    if rows == 0 {
        return Some(Vec::new());
    }
    let cols = cost[0].len();
    if cols < rows {
        return None;
    }
    // 1-based arrays, column 0 a sentinel; costs as i128 so potentials fit.
    let big = INF as i128;
    let mut u = vec![0i128; rows + 1];
    let mut v = vec![0i128; cols + 1];
    let mut owner = vec![0usize; cols + 1];
    let mut way = vec![0usize; cols + 1];
    // Each row at its cheapest column when nobody took that first (row
    // reduction: u the row minima, v zero; dual feasible, and tight on the
    // pairs taken, which keeps the method exact for rows < columns too);
    // only the rows left over search for augmenting paths. On robots and
    // goals most rows are settled here.
    let mut settled = vec![false; rows + 1];
    for i in 1..=rows {
        let row = &cost[i - 1];
        let mut best = 0;
        for j in 1..=cols {
            if best == 0 || row[j - 1] < row[best - 1] {
                best = j;
            }
        }
        u[i] = (row[best - 1] as i128).min(big);
        if owner[best] == 0 && row[best - 1] < INF {
            owner[best] = i;
            settled[i] = true;
        }
    }
    for i in 1..=rows {
        if settled[i] {
            continue;
        }
        owner[0] = i;
        let mut j0 = 0;
        let mut minv = vec![i128::MAX; cols + 1];
        let mut used = vec![false; cols + 1];
        loop {
            used[j0] = true;
            let i0 = owner[j0];
            let mut delta = i128::MAX;
            let mut j1 = 0;
            for j in 1..=cols {
                if used[j] {
                    continue;
                }
                let c = (cost[i0 - 1][j - 1] as i128).min(big) - u[i0] - v[j];
                if c < minv[j] {
                    minv[j] = c;
                    way[j] = j0;
                }
                if minv[j] < delta {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for j in 0..=cols {
                if used[j] {
                    u[owner[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if owner[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            owner[j0] = owner[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![usize::MAX; rows];
    for j in 1..=cols {
        if owner[j] != 0 {
            out[owner[j] - 1] = j - 1;
        }
    }
    if out
        .iter()
        .enumerate()
        .any(|(i, &j)| j == usize::MAX || cost[i][j] >= INF)
    {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignment_equals_brute_force() {
        // Seeded matrices of up to 5 rows and 7 columns, some pairs
        // forbidden: the Hungarian total is the least over all injections.
        let mut state = 0x5eed_u64;
        let mut next = |m: u64| {
            state = crate::model::draws::mix(state);
            state % m
        };
        fn best(cost: &[Vec<u64>], i: usize, used: &mut Vec<bool>) -> u64 {
            if i == cost.len() {
                return 0;
            }
            let mut out = INF;
            for j in 0..cost[i].len() {
                if !used[j] && cost[i][j] < INF {
                    used[j] = true;
                    out = out.min(cost[i][j].saturating_add(best(cost, i + 1, used)));
                    used[j] = false;
                }
            }
            out
        }
        for _ in 0..2000 {
            let rows = 1 + next(5) as usize;
            let cols = rows + next(3) as usize;
            let cost: Vec<Vec<u64>> = (0..rows)
                .map(|_| {
                    (0..cols)
                        .map(|_| if next(6) == 0 { INF } else { next(20) })
                        .collect()
                })
                .collect();
            let want = best(&cost, 0, &mut vec![false; cols]);
            match assignment(&cost) {
                Some(a) => {
                    let total: u64 = a.iter().enumerate().map(|(i, &j)| cost[i][j]).sum();
                    assert_eq!(total, want, "{cost:?}");
                    let mut seen = a.clone();
                    seen.sort_unstable();
                    seen.dedup();
                    assert_eq!(seen.len(), rows);
                }
                None => assert!(want >= INF, "{cost:?}"),
            }
        }
    }

    #[test]
    fn assignment_is_the_cheapest() {
        let cost = vec![vec![4, 1, 3], vec![2, 0, 5], vec![3, 2, 2]];
        let a = assignment(&cost).unwrap();
        let total: u64 = a.iter().enumerate().map(|(i, &j)| cost[i][j]).sum();
        assert_eq!(total, 5);
        assert!(assignment(&[vec![INF, INF]]).is_none());
        let wide = vec![vec![5, 9, 1, 7]];
        assert_eq!(assignment(&wide), Some(vec![2]));
    }
}
