//! The explicit quotient team model: configurations as packed states, and
//! their successors (made by the guard-driven move enumeration of
//! [`crate::model::moves`]) cached, for the searches that store whole states
//! (Dijkstra, the satisfying starts, the explanations of infeasibility).

use crate::model::moves::Moves;
use crate::model::team::{Config, TeamSpec};
use ltlteam_automata::{Cube, Edge, State, StateId};
use rustc_hash::FxHashMap;

/// Quotient successors: (configuration, cost of the cheapest legal
/// assignment, letter), shared from the cache.
pub type Successors = std::rc::Rc<Vec<(Config, u64, u64)>>;

/// The quotient team model with cached successors.
pub struct Team<'s, 'e> {
    /// What the team is.
    pub spec: &'s TeamSpec<'e>,
    /// Number of robots.
    pub n: usize,
    successor_cache: FxHashMap<Config, Successors>,
}

impl<'s, 'e> Team<'s, 'e> {
    /// The team of `spec`.
    pub fn new(spec: &'s TeamSpec<'e>) -> Team<'s, 'e> {
        Team {
            spec,
            n: spec.n(),
            successor_cache: FxHashMap::default(),
        }
    }

    /// The letter (set of true atoms) of a configuration.
    #[inline]
    pub fn letter(&self, c: Config) -> u64 {
        let spec = self.spec;
        let mut l = 0;
        let mut key = c.0;
        if spec.layout.is_single() {
            while key != 0 {
                l |= spec.flat_atoms[(key & 0xffff) as usize - 1];
                key >>= 16;
            }
        } else {
            let mut i = 0;
            while key != 0 {
                l |= spec.atoms_at(i, (key & 0xffff) as u16 - 1);
                key >>= 16;
                i += 1;
            }
        }
        if spec.counting_mask != 0 {
            l |= spec.counting_letter(&c.regions(self.n));
        }
        l
    }

    /// The quotient successors of `c` with the cost of the cheapest legal
    /// assignment and their letter, sorted by configuration.
    pub fn successors(&mut self, c: Config) -> Successors {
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
        Moves::new(self.spec).successors(&c.regions(self.n), &anything, &mut steps);
        let out = std::rc::Rc::new(
            steps
                .iter()
                .map(|s| (s.config, s.cost, s.letter))
                .collect::<Vec<_>>(),
        );
        self.successor_cache.insert(c, out.clone());
        out
    }
}
