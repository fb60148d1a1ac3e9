//! The team model, quotiented by robot permutations: a state is the set of
//! occupied regions, never an ordered tuple. A quotient transition costs the
//! cheapest legal assignment of the current regions to the next ones.

use ltlteam_env::{Environment, RegionId};
use rustc_hash::FxHashMap;

/// A configuration: the occupied regions, sorted, packed 16 bits each into
/// one `u128` (at most eight robots).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Config(pub u128);

impl Config {
    /// Packs sorted region indices.
    pub fn pack(regions: &[u16]) -> Config {
        debug_assert!(regions.windows(2).all(|w| w[0] < w[1]));
        let mut key = 0u128;
        for (i, &r) in regions.iter().enumerate() {
            key |= (r as u128 + 1) << (16 * i);
        }
        Config(key)
    }

    /// The occupied regions, sorted.
    pub fn regions(self, n: usize) -> Vec<u16> {
        (0..n)
            .map(|i| ((self.0 >> (16 * i)) & 0xffff) as u16 - 1)
            .collect()
    }
}

/// The quotient team model over an environment.
pub struct Team<'e> {
    env: &'e Environment,
    /// Number of robots.
    pub n: usize,
    /// For each region, the atoms (bits) it makes true.
    region_atoms: Vec<u64>,
    successor_cache: FxHashMap<Config, std::rc::Rc<Vec<(Config, u64)>>>,
}

impl<'e> Team<'e> {
    /// A team of `n` robots; `region_atoms[r]` is the bitset of automaton
    /// atoms that region `r` makes true.
    pub fn new(env: &'e Environment, n: usize, region_atoms: Vec<u64>) -> Team<'e> {
        Team {
            env,
            n,
            region_atoms,
            successor_cache: FxHashMap::default(),
        }
    }

    /// The letter (set of true atoms) of a configuration.
    pub fn letter(&self, c: Config) -> u64 {
        let mut l = 0;
        let mut key = c.0;
        while key != 0 {
            let r = (key & 0xffff) as usize - 1;
            l |= self.region_atoms[r];
            key >>= 16;
        }
        l
    }

    /// The quotient successors of `c` with the cost of the cheapest legal
    /// assignment, sorted by configuration.
    pub fn successors(&mut self, c: Config) -> std::rc::Rc<Vec<(Config, u64)>> {
        if let Some(s) = self.successor_cache.get(&c) {
            return s.clone();
        }
        let from = c.regions(self.n);
        let mut all: Vec<(Config, u64)> = Vec::new();
        let mut targets = vec![0u16; self.n];
        self.assign(&from, 0, 0, &mut targets, &mut |t, cost| {
            let mut sorted = [0u16; crate::MAX_TEAM];
            let sorted = &mut sorted[..t.len()];
            sorted.copy_from_slice(t);
            sorted.sort_unstable();
            all.push((Config::pack(sorted), cost));
        });
        // The cheapest assignment for every target set.
        all.sort_unstable();
        all.dedup_by_key(|e| e.0);
        let out = all;
        let out = std::rc::Rc::new(out);
        self.successor_cache.insert(c, out.clone());
        out
    }

    /// Enumerates every legal joint move: each robot stays (if allowed) or
    /// moves to a neighbour, targets are distinct, and no two robots swap.
    fn assign(
        &self,
        from: &[u16],
        i: usize,
        cost: u64,
        targets: &mut [u16],
        emit: &mut impl FnMut(&[u16], u64),
    ) {
        if i == from.len() {
            emit(targets, cost);
            return;
        }
        let p = from[i];
        let region = &self.env.regions[p as usize];
        let stay = region.stay.then_some((RegionId(p as u32), 0));
        let moves = stay
            .into_iter()
            .chain(self.env.adjacency[p as usize].iter().copied());
        for (q, c) in moves {
            let q = q.0 as u16;
            let clash = (0..i).any(|k| targets[k] == q || (targets[k] == p && from[k] == q));
            if clash {
                continue;
            }
            targets[i] = q;
            self.assign(from, i + 1, cost + c, targets, emit);
        }
    }
}

/// n! / (n - k)!, saturating.
pub fn ordered_count(regions: usize, robots: usize) -> u128 {
    (0..robots).fold(1u128, |acc, i| acc.saturating_mul((regions - i) as u128))
}

/// The binomial coefficient C(regions, robots), saturating.
pub fn quotient_count(regions: usize, robots: usize) -> u128 {
    let mut acc = 1u128;
    for i in 0..robots {
        acc = acc.saturating_mul((regions - i) as u128) / (i as u128 + 1);
    }
    acc
}
