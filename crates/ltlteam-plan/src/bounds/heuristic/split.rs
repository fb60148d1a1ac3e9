//! The robots' walks through the atoms still demanded, and the split of
//! those atoms among the robots that bounds what they must walk.

use super::*;

impl Heuristic {
    /// With `moved_only`, the walks of robots whose region is unchanged
    /// since the last call (same atoms and entry) are kept.
    pub(super) fn compute_walks(&mut self, atoms: &[usize], back_to_entry: bool, moved_only: bool) {
        let (n, k) = (self.n, atoms.len());
        let full = (1usize << k) - 1;
        // Split the borrows: the DP writes `path` and `walk` and reads the
        // rest.
        let Heuristic {
            blocks,
            block_of,
            path,
            walk,
            cost,
            entry_back,
            config,
            walk_config,
            ..
        } = self;
        let moved_only = moved_only && walk_config.len() == n;
        if !moved_only {
            walk.clear();
            walk.resize((full + 1) * n, INF);
        }
        for i in 0..n {
            if moved_only && walk_config[i] == config[i] {
                continue;
            }
            let apart = &blocks[block_of[i]].apart;
            // path[t * k + l]: from robot i through t, ending at atom l.
            path.clear();
            path.resize((full + 1) * k, INF);
            for (l, &p) in atoms.iter().enumerate() {
                path[(1 << l) * k + l] = cost[i * 64 + p];
            }
            walk[i * (full + 1)] = 0;
            for t in 1..=full {
                let mut best = INF;
                for l in 0..k {
                    let here = path[t * k + l];
                    if here >= INF {
                        continue;
                    }
                    let back = if back_to_entry {
                        entry_back[atoms[l]]
                    } else {
                        0
                    };
                    best = best.min(here.saturating_add(back));
                    let base = atoms[l] * 64;
                    for m in 0..k {
                        if t >> m & 1 == 0 {
                            let v = here.saturating_add(apart[base + atoms[m]]);
                            let slot = &mut path[(t | 1 << m) * k + m];
                            if v < *slot {
                                *slot = v;
                            }
                        }
                    }
                }
                walk[i * (full + 1) + t] = best.min(INF);
            }
        }
        walk_config.clear();
        walk_config.extend_from_slice(config);
    }

    /// The cheapest split of the demand's items among the robots, given
    /// the walks.
    pub(super) fn split(
        &mut self,
        demand: &[u64],
        atoms: &[usize],
        farthest: u64,
        shuttle: Option<(u64, &[ClosedWalks], &[u64])>,
    ) -> (u64, u64) {
        let (n, k) = (self.n, atoms.len());
        let full = (1usize << k) - 1;
        // Items: an atom within a group; a robot meets at most one item of
        // a group, since the group's atoms hold at one time in disjoint
        // regions. Without groups the items are the atoms.
        let mut item_atom = [0usize; MAX_EXHAUSTIVE];
        let mut item_group = [0usize; MAX_EXHAUSTIVE];
        let mut items = 0;
        let grouped = demand.iter().any(|g| g.count_ones() > 1);
        if grouped {
            for (gi, &g) in demand.iter().enumerate() {
                let mut bits = g;
                while bits != 0 {
                    let p = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    if items < self.dp_items {
                        item_atom[items] = atoms.iter().position(|&a| a == p).unwrap_or(0);
                        item_group[items] = gi;
                    }
                    items += 1;
                }
            }
        }
        if !grouped || items > self.dp_items {
            // Each atom once, to any robot.
            items = k;
            for l in 0..k {
                item_atom[l] = l;
                item_group[l] = l;
            }
        }
        let all = (1usize << items) - 1;
        // For every set of items: the atoms it covers, or none if two of
        // its items share a group.
        self.cover.clear();
        self.cover.resize(all + 1, 0);
        for t in 1..=all {
            let low = t.trailing_zeros() as usize;
            let rest = self.cover[t & (t - 1)];
            let clash = (t & (t - 1) != 0 && rest == usize::MAX)
                || (0..items)
                    .any(|j| j != low && t >> j & 1 == 1 && item_group[j] == item_group[low]);
            self.cover[t] = if clash {
                usize::MAX
            } else {
                rest | 1 << item_atom[low]
            };
        }
        // With tours (the cycle's atoms, and for each subset of them each
        // robot's cost of a closed walk through it), one robot is given at
        // least two of the cycle's atoms and walks a closed tour through
        // them: entries from `width` on are those where it has been given.
        let mut tour_atoms = 0usize;
        if let Some((cycle, closed, costs)) = shuttle {
            tour_atoms = (0..k)
                .filter(|&l| cycle >> atoms[l] & 1 == 1)
                .fold(0, |a, l| a | 1 << l);
            self.closed.clear();
            self.closed.resize((full + 1) * n, INF);
            for &(set, start) in closed {
                let costs = &costs[start..start + n];
                let local = (0..k)
                    .filter(|&l| set >> atoms[l] & 1 == 1)
                    .fold(0usize, |a, l| a | 1 << l);
                if local.count_ones() == set.count_ones() {
                    for i in 0..n {
                        self.closed[local * n + i] = costs[i];
                    }
                }
            }
        }
        let layers = if shuttle.is_some() { 2 } else { 1 };
        let width = all + 1;
        self.table.clear();
        self.table.resize(width * layers, INF);
        self.table[0] = 0;
        let Heuristic {
            table,
            next,
            cover,
            walk,
            closed,
            part_walk,
            part_tour,
            ..
        } = self;
        for i in 0..n {
            // Robot i's cost of each part t of the items (infinite when two
            // of its items share a group), and of t with a closed tour
            // through its cycle atoms. Costs at or past INF are all
            // infinite, so parts that cost that much are skipped.
            part_walk.clear();
            part_tour.clear();
            for &atoms_t in cover.iter() {
                if atoms_t == usize::MAX {
                    part_walk.push(INF);
                    part_tour.push(INF);
                    continue;
                }
                let w = walk[i * (full + 1) + atoms_t];
                let on_tour = atoms_t & tour_atoms;
                part_walk.push(w);
                part_tour.push(if on_tour.count_ones() >= 2 {
                    w.max(closed[on_tour * n + i])
                } else {
                    INF
                });
            }
            next.clear();
            next.extend_from_slice(table);
            for m in 1..=all {
                // Give robot i a nonempty part t of m.
                let (mut plain, mut toured) =
                    (next[m], if layers == 2 { next[width + m] } else { INF });
                let mut t = m;
                while t != 0 {
                    let w = part_walk[t];
                    if w < INF {
                        let rest = m ^ t;
                        plain = plain.min(table[rest].saturating_add(w));
                        if layers == 2 {
                            toured = toured
                                .min(table[width + rest].saturating_add(w))
                                .min(table[rest].saturating_add(part_tour[t]));
                        }
                    }
                    t = (t - 1) & m;
                }
                next[m] = plain;
                if layers == 2 {
                    next[width + m] = toured;
                }
            }
            std::mem::swap(table, next);
        }
        let plain = self.table[all].min(INF).max(farthest);
        let toured = if shuttle.is_some() {
            self.table[width + all].min(INF).max(farthest)
        } else {
            INF
        };
        (plain, toured)
    }
}
