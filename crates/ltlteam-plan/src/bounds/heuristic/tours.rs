//! The cycle's bounds where one robot may serve several atoms: a closed
//! tour through some of them, alone or taking turns with others (fields
//! `min_u d(x,u) + tour(u,S)/k`, computed once per set), and the spanning
//! bound of a set of atoms.

use super::*;

impl Heuristic {
    /// A lasso that demands `demand`, with the atoms `cycle` on its cycle.
    ///
    /// Assign each atom of the cycle to a robot that visits it during the
    /// cycle. If this can be done with distinct robots, the cycle's atoms
    /// form one more group. If not, some robot visits a set S of at least
    /// two of them in one traversal; then either its own walk closes, and
    /// it walks at least `min over u of d(x, u) + tour(u, S)`, or it is one
    /// of k >= 2 robots that take turns in its role, each of which walks a
    /// closed tour through S over k traversals, so the k robots pay at least
    /// `min over u of d(x, u) + tour(u, S) / k` each.
    pub(super) fn lasso_bound(&mut self, demand: &[u64], cycle: u64) -> u64 {
        let plain = self.phi(demand, false);
        let size = cycle.count_ones() as usize;
        if !(2..=MAX_TOUR_ATOMS).contains(&size) || plain >= INF || self.tours_off {
            return plain;
        }
        let distinct = if size <= self.n {
            let mut d = demand.to_vec();
            d.push(cycle);
            let d = crate::model::requirements::normalized(d);
            self.phi(&d, false)
        } else {
            INF
        };
        if distinct <= plain {
            return plain;
        }
        let fields = self.tour_fields(cycle);
        // Each robot's closed walk through each subset, alone.
        let mut closed = Vec::with_capacity(fields[0].len());
        let mut costs = std::mem::take(&mut self.alone_costs);
        costs.clear();
        for (si, (set, _)) in fields[0].iter().enumerate() {
            closed.push((*set, costs.len()));
            for i in 0..self.n {
                let by_k = &fields[self.block_of[i]][si].1;
                costs.push(widen(by_k[0][self.config[i] as usize]));
            }
        }
        let turns = self.turns_bound(demand, cycle, &fields);
        if distinct.min(turns) <= plain {
            self.alone_costs = costs;
            return plain;
        }
        let alone = self
            .phi_layers(demand, false, Some((cycle, &closed, &costs)))
            .1;
        self.alone_costs = costs;
        distinct.min(alone).min(turns).max(plain)
    }

    /// The case where k >= 2 robots take turns in roles that together visit
    /// a set S of the cycle's atoms: each of them pays `min_u d(x, u) +
    /// tour(u, S) / k`, and the other robots walk to the cycle's atoms
    /// outside S. Uses the walks of the last [`Heuristic::phi`] on
    /// `demand`.
    pub(super) fn turns_bound(&mut self, demand: &[u64], cycle: u64, fields: &TourFields) -> u64 {
        let set = atoms_of(demand);
        let atoms: Vec<usize> = (0..64).filter(|&p| set >> p & 1 == 1).collect();
        let (n, k_atoms) = (self.n, atoms.len());
        if k_atoms > MAX_DP_ATOMS || n < 2 {
            return if n < 2 { INF } else { 0 };
        }
        if n > MAX_TURN_ROBOTS {
            return 0;
        }
        let local = |mask: u64| -> usize {
            (0..k_atoms)
                .filter(|&l| mask >> atoms[l] & 1 == 1)
                .fold(0, |a, l| a | 1 << l)
        };
        let full = (1usize << k_atoms) - 1;
        let cycle_local = local(cycle);
        let mut best = INF;
        // dp[c * (full + 1) + m]: c robots taking turns, atoms m walked to.
        let mut dp = vec![INF; (n + 1) * (full + 1)];
        let mut next = dp.clone();
        for (si, (s, _)) in fields[0].iter().enumerate() {
            let rest = cycle_local & !local(*s);
            for k in 2..=n {
                // Stopped: no bound from here (0 holds).
                if self
                    .limits
                    .as_ref()
                    .is_some_and(|l| l.reached(0, 0).is_some())
                {
                    return 0;
                }
                dp.iter_mut().for_each(|v| *v = INF);
                dp[0] = 0;
                for i in 0..n {
                    next.copy_from_slice(&dp);
                    let by_k = &fields[self.block_of[i]][si].1;
                    let turn = widen(by_k[k - 1][self.config[i] as usize]);
                    for c in 0..=k {
                        let mut m = rest;
                        // Every submask m of rest, then every part t of
                        // rest outside m for robot i to walk to.
                        loop {
                            let here = dp[c * (full + 1) + m];
                            if here < INF {
                                if c < k {
                                    let slot = &mut next[(c + 1) * (full + 1) + m];
                                    *slot = (*slot).min(here.saturating_add(turn));
                                }
                                let free = rest & !m;
                                let mut t = free;
                                while t != 0 {
                                    let w = self.walk[i * (full + 1) + t];
                                    let slot = &mut next[c * (full + 1) + (m | t)];
                                    *slot = (*slot).min(here.saturating_add(w));
                                    t = (t - 1) & free;
                                }
                            }
                            if m == 0 {
                                break;
                            }
                            m = (m - 1) & rest;
                        }
                    }
                    std::mem::swap(&mut dp, &mut next);
                }
                best = best.min(dp[k * (full + 1) + rest]);
            }
        }
        best
    }

    /// For every subset S of the atoms `cycle` with at least two atoms:
    /// `min over u of d(x, u) + tour(u, S) / k` for k = 1..=n, as fields
    /// over the regions.
    pub(super) fn tour_fields(&mut self, cycle: u64) -> TourFields {
        if let Some(f) = self.tours.get(&cycle) {
            return f.clone();
        }
        let atoms: Vec<usize> = (0..64).filter(|&p| cycle >> p & 1 == 1).collect();
        let m = atoms.len();
        let mut out = Vec::new();
        for metric in &self.blocks {
            let mut list = Vec::new();
            for sub in 1usize..1 << m {
                if sub.count_ones() < 2 {
                    continue;
                }
                let members: Vec<usize> = (0..m)
                    .filter(|&j| sub >> j & 1 == 1)
                    .map(|j| atoms[j])
                    .collect();
                let set = members.iter().fold(0u64, |a, &p| a | 1 << p);
                // tour(u, S): from u through every atom of S and back, the
                // atoms at least their regions' distance apart.
                let tours: Vec<u64> = (0..self.region_count)
                    .map(|u| {
                        if !metric.distances.allowed(u) {
                            return INF;
                        }
                        let mut best = INF;
                        permutations(&members, &mut |order| {
                            let to =
                                |p: usize| metric.fields[p].as_ref().map_or(INF, |f| widen(f[u]));
                            let mut c = to(order[0]);
                            for w in order.windows(2) {
                                c = c.saturating_add(metric.apart[w[0] * 64 + w[1]]);
                            }
                            c = c.saturating_add(to(order[order.len() - 1]));
                            best = best.min(c);
                        });
                        best
                    })
                    .collect();
                // Robots taking turns only in teams small enough for
                // their bound; a larger one needs the tour alone.
                let turns = if self.n > MAX_TURN_ROBOTS { 1 } else { self.n };
                let by_k = (1..=turns as u64)
                    .map(|k| {
                        let start: Vec<u64> = tours
                            .iter()
                            .map(|&t| if t >= INF { INF } else { t / k })
                            .collect();
                        metric.distances.field_from(&start)
                    })
                    .collect();
                list.push((set, by_k));
            }
            out.push(list);
        }
        let out = Rc::new(out);
        self.tours.insert(cycle, out.clone());
        out
    }

    /// For demand sets too large to split exactly: the robots' walks
    /// together connect every atom to a robot, so they cost at least a
    /// minimum spanning tree over the atoms and one root, the root joined
    /// to each atom at the distance of its nearest robot and atoms joined
    /// at the least distance apart for any block (Prim's algorithm).
    pub(super) fn spanning_bound(&self, atoms: &[usize]) -> u64 {
        let k = atoms.len();
        let mut best: Vec<u64> = atoms
            .iter()
            .map(|&p| {
                (0..self.n)
                    .map(|i| self.cost[i * 64 + p])
                    .min()
                    .unwrap_or(INF)
            })
            .collect();
        let mut done = vec![false; k];
        let mut total = 0u64;
        for _ in 0..k {
            let Some(next) = (0..k).filter(|&a| !done[a]).min_by_key(|&a| best[a]) else {
                break;
            };
            if best[next] >= INF {
                return INF;
            }
            done[next] = true;
            total = total.saturating_add(best[next]);
            for a in 0..k {
                if !done[a] {
                    let apart = self
                        .blocks
                        .iter()
                        .map(|b| b.apart[atoms[next] * 64 + atoms[a]])
                        .min()
                        .unwrap_or(INF);
                    best[a] = best[a].min(apart);
                }
            }
        }
        total.min(INF)
    }
}
