//! The team model, quotiented by robot permutations: a state is the set of
//! occupied regions, never an ordered tuple. A quotient transition costs the
//! cheapest legal assignment of the current regions to the next ones.

use crate::moves::Moves;
use ltlteam_automata::{Cube, Edge, State, StateId};
use ltlteam_env::Environment;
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
        // Every move, through the guard-driven enumeration with a single
        // edge that reads anything.
        let anything = State {
            accepting: false,
            edges: vec![Edge {
                label: Cube::TRUE,
                target: StateId(0),
            }],
        };
        let mut steps = Vec::new();
        Moves::new(self.env, &self.region_atoms).successors(
            &c.regions(self.n),
            &anything,
            &mut steps,
        );
        let out = std::rc::Rc::new(steps.iter().map(|s| (s.config, s.cost)).collect::<Vec<_>>());
        self.successor_cache.insert(c, out.clone());
        out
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
