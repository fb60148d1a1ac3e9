//! Lower bounds on what a lasso still costs, for the A* search.
//!
//! Relaxation: robots move independently along shortest paths (no
//! collisions, no swaps, staying always allowed). Then:
//! - meeting a demand set `S` of atoms from configuration `x` costs at least
//!   the cheapest split of `S` among the robots, each robot walking the
//!   shortest path from where it is through the atoms it is given, atoms
//!   being at least the distance between their regions apart
//!   ([`Heuristic::phi`]);
//! - ending a cycle at configuration `v` costs at least the cheapest perfect
//!   matching of `x` to `v` under shortest-path distances;
//! - an atom met on the way back to `v` costs its robot `d(x_r, p)` plus the
//!   distance from `p` to the nearest region of `v`.
//!
//! Which demand sets are possible comes from [`Requirements`]. All bounds are
//! admissible; the search reopens states, so optimality does not depend on
//! their being consistent.

mod split;
pub(crate) mod stages;
mod tours;

use crate::model::distances::{Distances, UNREACHABLE};
use crate::model::requirements::{atoms_of, Demand, Requirements};
use crate::model::team::TeamSpec;
use ltlteam_automata::Buchi;
use rustc_hash::FxHashMap;
use std::rc::Rc;

/// No bound: the state cannot reach an accepting lasso.
const INF: u64 = u64::MAX / 4;

/// Prefix bounds remembered at most (then the memo starts afresh): about
/// 80 MB.
const MEMO_CAPACITY: usize = 1 << 21;

/// Demand sets up to this many atoms are split among the robots exactly;
/// larger ones fall back to the farthest single atom.
const MAX_DP_ATOMS: usize = 6;

/// Cycles with up to this many atoms get bounds for robots that walk
/// closed tours through several of them.
const MAX_TOUR_ATOMS: usize = 4;
/// The most robots for the bound of robots taking turns
/// (`Heuristic::turns_bound`), whose work grows with the cube of the team:
/// a larger team gets the plain bound there (a weaker bound, never a
/// wrong one).
const MAX_TURN_ROBOTS: usize = 96;

/// Per subset of a cycle's atoms, the fields of closed tours through it,
/// for 1..=n robots taking turns; one list per block of interchangeable
/// robots, all with the same subsets in the same order.
type TourFields = Rc<Vec<Vec<(u64, Vec<Box<[u32]>>)>>>;

/// How far the robots of one block (one class, and the atoms they can make
/// true) are from things.
struct BlockMetric {
    distances: Distances,
    /// `fields[p]`: distance from every region to where a robot of the
    /// block makes atom `p` true, for atoms some edge demands.
    fields: Vec<Option<Box<[u32]>>>,
    /// `hops[p]`: the same in moves.
    hops: Vec<Option<Box<[u32]>>>,
    /// `apart[p * 64 + q]`: the distance between those regions of atoms
    /// `p` and `q`.
    apart: Vec<u64>,
    /// The atoms with a field (and a hop field).
    present: Vec<usize>,
    /// The atoms that hold in one region only, for the block's robots.
    single: u64,
}

/// A subset of a cycle's atoms and each robot's cost of walking a closed
/// tour through it alone.
/// (`costs[start + i]` is robot i's cost, in a shared list of costs).
type ClosedWalks = (u64, usize);

/// Calls `f` with every ordering of `items` (at most a handful).
fn permutations(items: &[usize], f: &mut dyn FnMut(&[usize])) {
    fn go(v: &mut Vec<usize>, k: usize, f: &mut dyn FnMut(&[usize])) {
        if k == v.len() {
            f(v);
            return;
        }
        for i in k..v.len() {
            v.swap(k, i);
            go(v, k + 1, f);
            v.swap(k, i);
        }
    }
    go(&mut items.to_vec(), 0, f);
}

/// Groups are kept apart up to this many atoms in all; beyond, a demand is
/// split as plain atoms.
const MAX_DP_ITEMS: usize = 7;

/// With [`Heuristic::set_exhaustive`], demand sets up to this many atoms
/// (and items) are split exactly: for a bound computed once.
const MAX_EXHAUSTIVE: usize = 12;

/// The staged bound is taken at every configuration for teams of at most
/// this many robots,
const MAX_STAGED_ROBOTS: usize = 8;
/// and demands of at most this many atoms.
const MAX_STAGED_ITEMS: usize = 8;

/// The pairs of demands (before the cycle, in it) of one automaton state.
type StagedPairs = Rc<Vec<(Demand, Demand)>>;

/// The current configuration, as the staged bound reads it.
struct Here<'h>(&'h Heuristic);

impl stages::Places for Here<'_> {
    fn robots(&self) -> usize {
        self.0.n
    }
    fn from(&self, i: usize, p: usize) -> u64 {
        let c = self.0.cost[i * 64 + p];
        if c >= stages::FAR {
            stages::FAR
        } else {
            c
        }
    }
    fn apart(&self, i: usize, p: usize, q: usize) -> u64 {
        let d = self.0.blocks[self.0.block_of[i]].apart[p * 64 + q];
        d.min(stages::FAR)
    }
    fn single(&self, i: usize, p: usize) -> bool {
        self.0.blocks[self.0.block_of[i]].single >> p & 1 == 1
    }
}

/// Lower bounds over one mission and automaton.
pub struct Heuristic {
    n: usize,
    /// Demand sets up to this many atoms are split exactly.
    dp_atoms: usize,
    /// Groups are kept apart up to this many atoms in all.
    dp_items: usize,
    /// For each slot, its block.
    block_of: Vec<usize>,
    blocks: Vec<BlockMetric>,
    /// Weight of prefix and cycle moves in the objective (thousandths).
    prefix_weight: u64,
    cycle_weight: u64,
    /// `hop[i * 64 + p]` for the current configuration.
    hop: Vec<u32>,
    requirements: Rc<Requirements>,
    /// `cost[i * 64 + p]` for the current configuration.
    cost: Vec<u64>,
    config: Vec<u16>,
    /// Per atom, the distance to the nearest region of the current entry.
    entry_back: Vec<u64>,
    entry: Vec<u16>,
    /// Scratch for the DPs.
    table: Vec<u64>,
    next: Vec<u64>,
    walk: Vec<u64>,
    path: Vec<u64>,
    cover: Vec<usize>,
    /// Scratch of the split: one robot's cost per part, plain and toured.
    part_walk: Vec<u64>,
    part_tour: Vec<u64>,
    /// The dearest single move (thousandths).
    max_move: u64,
    config_version: u64,
    entry_version: u64,
    walk_key: Option<(u64, u64, u64, bool)>,
    /// The configuration the walks were computed for: after a move of one
    /// robot, only its walks are recomputed.
    walk_config: Vec<u16>,
    region_count: usize,
    /// Fields of [`Heuristic::tour_fields`], by the cycle's atoms.
    tours: std::collections::HashMap<u64, TourFields>,
    closed: Vec<u64>,
    /// Scratch: robots' closed walks through subsets of a cycle's atoms.
    alone_costs: Vec<u64>,
    /// Prefix bounds computed, by packed canonical configuration and
    /// automaton state: the bound depends on these alone, and the partial
    /// steps of different states often meet in one configuration.
    prefix_memo: FxHashMap<u128, Option<(u64, u32)>>,
    /// The run's limits, when the bounds stop with them (a bound cut
    /// short is 0, which holds).
    limits: Option<crate::limits::Limits>,
    /// Bits per region in a memo key; `None` when a key does not fit.
    memo_bits: Option<u32>,
    memo_scratch: Vec<u16>,
    /// Skip the bounds for cycles that a robot walks alone (too many
    /// regions to keep their fields).
    tours_off: bool,
    /// From the last matching: the largest distance of a robot to the
    /// entry's nearest region.
    farthest_back: u64,
    /// For small teams without counts: per automaton state, the pairs of
    /// demands of the staged bound ([`crate::bounds::staged`]), made when
    /// first asked for.
    staged: Option<Vec<Option<StagedPairs>>>,
}

fn widen(d: u32) -> u64 {
    if d == UNREACHABLE {
        INF
    } else {
        d as u64
    }
}

fn edge_negs(ba: &Buchi) -> Vec<u64> {
    let mut negs: Vec<u64> = ba
        .states
        .iter()
        .flat_map(|s| s.edges.iter().map(|e| e.label.neg))
        .collect();
    negs.sort_unstable();
    negs.dedup();
    negs
}

/// The regions a robot of block `b` may ever occupy: those its class may
/// occupy and some edge tolerates.
fn block_allowed(spec: &TeamSpec<'_>, negs: &[u64], b: usize) -> Vec<bool> {
    let class = &spec.classes[spec.layout.blocks[b].class.index()];
    spec.block_atoms[b]
        .iter()
        .enumerate()
        .map(|(r, &a)| class.regions[r] && negs.iter().any(|&n| n & a == 0))
        .collect()
}

/// The regions some robot may ever occupy.
pub fn allowed_regions(ba: &Buchi, spec: &TeamSpec<'_>) -> Vec<bool> {
    let negs = edge_negs(ba);
    let mut out = vec![false; spec.env.regions.len()];
    for b in 0..spec.layout.blocks.len() {
        for (r, ok) in block_allowed(spec, &negs, b).into_iter().enumerate() {
            out[r] |= ok;
        }
    }
    out
}

/// Where a robot of block `b` makes atom `p` true (for a counting atom:
/// where it counts).
fn atom_sites(spec: &TeamSpec<'_>, b: usize, p: usize, atom_regions: &[Vec<usize>]) -> Vec<usize> {
    if let Some(c) = spec.compounds.iter().find(|c| c.bit == 1 << p) {
        // Some robot is in one of the regions of a part it counts for.
        let mut sites: Vec<usize> = (0..c.need.len())
            .filter(|&k| c.counts(k, b))
            .flat_map(|k| c.regions[k].iter().copied())
            .collect();
        sites.sort_unstable();
        sites.dedup();
        return sites;
    }
    if let Some(c) = spec.counting.iter().find(|c| c.bit == 1 << p) {
        return if c.counts[b] {
            atom_regions[p].clone()
        } else {
            Vec::new()
        };
    }
    atom_regions[p]
        .iter()
        .copied()
        .filter(|&r| spec.block_atoms[b][r] >> p & 1 == 1)
        .collect()
}

/// Whether no robot in a region where it makes atom `p` true can be, one
/// move later, in one where it makes `q` true: for every block that can
/// make both true, each of its regions for `p` is two moves or more from
/// those for `q`. Counts and compound atoms never are.
fn step_apart(
    spec: &TeamSpec<'_>,
    blocks: &[BlockMetric],
    atom_regions: &[Vec<usize>],
    p: usize,
    q: usize,
) -> bool {
    let counted = spec
        .compounds
        .iter()
        .map(|c| c.bit)
        .chain(spec.counting.iter().map(|c| c.bit))
        .fold(0u64, |a, b| a | b);
    if (counted >> p | counted >> q) & 1 == 1 {
        return false;
    }
    blocks.iter().enumerate().all(|(b, metric)| {
        let Some(Some(to_q)) = metric.hops.get(q) else {
            return true;
        };
        atom_sites(spec, b, p, atom_regions)
            .iter()
            .all(|&r| to_q[r] >= 2)
    })
}

/// The heuristic prepared for one configuration before the cycle: the only
/// way to ask for prefix bounds, so that they are never asked for another
/// configuration than the one they were prepared for.
pub struct AtConfig<'h> {
    h: &'h mut Heuristic,
}

impl AtConfig<'_> {
    /// Lower bounds on the rest of a lasso from this configuration in
    /// automaton state `b`, before the cycle: on its objective (millionths)
    /// and on its synchronous steps. `None` when there is no accepting
    /// lasso.
    pub fn prefix(&mut self, b: u32) -> Option<(u64, u32)> {
        self.h.prefix(b)
    }
}

/// The heuristic prepared for one configuration inside a cycle and that
/// cycle's entry: the only way to ask for cycle bounds.
pub struct InCycle<'h> {
    h: &'h mut Heuristic,
}

impl InCycle<'_> {
    /// A lower bound (millionths) on the rest of the cycle from this
    /// configuration in automaton state `b` back to the entry, in state
    /// `entry_state`; `accepted` says whether the cycle has already passed
    /// an accepting state.
    pub fn cycle(&mut self, b: u32, entry_state: u32, accepted: bool) -> Option<(u64, u32)> {
        self.h.cycle(b, entry_state, accepted)
    }

    /// For team runs ([`crate::exact::teamrun`]), at a cycle's entry in
    /// automaton state `b`: a lower bound (millionths) on one traversal of
    /// the team cycle. The prefix is over, so the whole rest of an
    /// accepting run from `b`, an automaton lasso, reads letters of the
    /// team cycle only: its demands are met during one traversal, each by
    /// a robot that then returns to the entry. `None` when no automaton
    /// lasso can be met.
    pub fn team_cycle(&mut self, b: u32) -> Option<u64> {
        let requirements = self.h.requirements.clone();
        let mut best = INF;
        for (demand, _) in requirements.lasso(b) {
            best = best.min(self.h.phi(demand, true));
            if best == 0 {
                break;
            }
        }
        (best < INF).then(|| best * self.h.cycle_weight)
    }

    /// For team runs: a lower bound (millionths) on the rest of a cycle
    /// back to the entry, whatever it must still read: every robot returns
    /// to a slot of its own block (the cheapest matching). `None` when some
    /// robot cannot.
    pub fn team_back(&mut self) -> Option<u64> {
        let m = self.h.matching();
        (m < INF).then(|| m * self.h.cycle_weight)
    }
}

impl Heuristic {
    /// Bounds for the team `spec`; `alpha` is the suffix weight in
    /// thousandths.
    pub fn new(
        spec: &TeamSpec<'_>,
        ba: &Buchi,
        atom_regions: &[Vec<usize>],
        alpha: u64,
    ) -> Heuristic {
        let env = spec.env;
        let n = spec.n();
        let demanded = ba
            .states
            .iter()
            .flat_map(|s| s.edges.iter().map(|e| e.label.pos))
            .fold(0u64, |a, b| a | b);
        let negs = edge_negs(ba);
        // One copy of each class's moves, shared by its blocks.
        let mut moves: Vec<Option<Distances>> = (0..spec.classes.len()).map(|_| None).collect();
        let blocks: Vec<BlockMetric> = (0..spec.layout.blocks.len())
            .map(|b| {
                let c = spec.layout.blocks[b].class.index();
                let class = &spec.classes[c];
                let allowed = block_allowed(spec, &negs, b);
                let distances = match &moves[c] {
                    Some(d) => d.with_allowed(allowed),
                    None => {
                        let d = Distances::with_adjacency(&class.adjacency, allowed);
                        moves[c] = Some(d.with_allowed(Vec::new()));
                        d
                    }
                };
                let sites: Vec<Vec<usize>> = (0..atom_regions.len())
                    .map(|p| atom_sites(spec, b, p, atom_regions))
                    .collect();
                let useful = |p: usize| demanded >> p & 1 == 1 && !sites[p].is_empty();
                let fields: Vec<Option<Box<[u32]>>> = (0..atom_regions.len())
                    .map(|p| useful(p).then(|| distances.field(&sites[p])))
                    .collect();
                let hops = (0..atom_regions.len())
                    .map(|p| useful(p).then(|| distances.hop_field(&sites[p])))
                    .collect();
                let mut apart = vec![INF; 64 * 64];
                for (p, fp) in fields.iter().enumerate() {
                    for (q, fq) in fields.iter().enumerate() {
                        if let (Some(_), Some(fq)) = (fp, fq) {
                            apart[p * 64 + q] =
                                sites[p].iter().map(|&r| widen(fq[r])).min().unwrap_or(INF);
                        }
                    }
                }
                let present = (0..fields.len()).filter(|&p| fields[p].is_some()).collect();
                let single = (0..sites.len().min(64))
                    .filter(|&p| sites[p].len() == 1)
                    .fold(0u64, |m, p| m | 1 << p);
                BlockMetric {
                    distances,
                    fields,
                    hops,
                    apart,
                    present,
                    single,
                }
            })
            .collect();
        let max_move = spec
            .classes
            .iter()
            .flat_map(|c| c.adjacency.iter().flatten().map(|&(_, c)| c))
            .max()
            .unwrap_or(0);
        let requirements = Requirements::with_steps(
            ba,
            &|atoms: u64| {
                let mut seen = std::collections::HashSet::new();
                (0..64)
                    .filter(|&p| atoms >> p & 1 == 1)
                    .flat_map(|p| &atom_regions[p])
                    .all(|&r| seen.insert(r))
            },
            &|p, q| step_apart(spec, &blocks, atom_regions, p, q),
        );
        let mut h = Heuristic {
            n,
            dp_atoms: MAX_DP_ATOMS,
            dp_items: MAX_DP_ITEMS,
            block_of: spec.layout.block_of.clone(),
            blocks,
            prefix_weight: alpha.min(1000),
            cycle_weight: alpha,
            hop: vec![UNREACHABLE; n * 64],
            requirements: Rc::new(requirements),
            cost: vec![INF; n * 64],
            config: Vec::new(),
            entry_back: vec![0; 64],
            entry: Vec::new(),
            table: Vec::new(),
            next: Vec::new(),
            walk: Vec::new(),
            path: Vec::new(),
            cover: Vec::new(),
            part_walk: Vec::new(),
            part_tour: Vec::new(),
            max_move,
            farthest_back: 0,
            config_version: 0,
            entry_version: 0,
            walk_key: None,
            walk_config: Vec::new(),
            region_count: env.regions.len(),
            tours: std::collections::HashMap::new(),
            closed: Vec::new(),
            alone_costs: Vec::new(),
            prefix_memo: FxHashMap::default(),
            limits: None,
            memo_bits: {
                let bits = usize::BITS - env.regions.len().max(1).leading_zeros();
                (n as u32 * bits + 32 <= 128).then_some(bits)
            },
            memo_scratch: Vec::new(),
            // Closed tours are bounded for teams that fit one state word
            // (and, with `set_exhaustive`, for a bound computed once).
            tours_off: env.regions.len() > 1 << 20 || n > crate::MAX_TEAM,
            staged: None,
        };
        h.staged = (n <= MAX_STAGED_ROBOTS
            && spec.compounds.is_empty()
            && spec.counting.is_empty()
            && h.requirements.exact)
            .then(|| vec![None; ba.states.len()]);
        h
    }

    /// Splits demand sets of up to 12 atoms exactly (the default is 6): a
    /// stronger bound, for one that is computed once (thousands of times
    /// dearer per call for the largest sets).
    /// Stops the prefix bounds with `limits`: once one is reached, a
    /// bound not yet computed is 0 (it holds, and says nothing).
    pub fn set_limits(&mut self, limits: crate::limits::Limits) {
        self.limits = Some(limits);
    }

    pub fn set_exhaustive(&mut self) {
        self.dp_atoms = MAX_EXHAUSTIVE;
        self.dp_items = MAX_EXHAUSTIVE;
        self.tours_off = self.region_count > 1 << 20;
        self.prefix_memo.clear();
    }

    /// The bounds for the configuration `x` (canonical slots) before the
    /// cycle.
    pub fn at(&mut self, x: &[u16]) -> AtConfig<'_> {
        self.set_config(x);
        AtConfig { h: self }
    }

    /// The bounds for the configuration `x` inside a cycle entered at the
    /// configuration `entry`.
    pub fn in_cycle(&mut self, x: &[u16], entry: &[u16]) -> InCycle<'_> {
        self.set_entry(entry);
        self.set_config(x);
        InCycle { h: self }
    }

    /// Sets the configuration the next bounds are for.
    fn set_config(&mut self, x: &[u16]) {
        if self.config == x {
            return;
        }
        self.config.clear();
        self.config.extend_from_slice(x);
        self.config_version += 1;
        // Slots keep their block, so entries of atoms a block cannot make
        // true stay infinite.
        // Slots of a block are side by side: per block, per atom, per slot.
        let mut first = 0;
        while first < x.len() {
            let b = self.block_of[first];
            let mut end = first + 1;
            while end < x.len() && self.block_of[end] == b {
                end += 1;
            }
            let metric = &self.blocks[b];
            for &p in &metric.present {
                if let (Some(f), Some(h)) = (&metric.fields[p], &metric.hops[p]) {
                    for i in first..end {
                        let r = x[i] as usize;
                        self.cost[i * 64 + p] = widen(f[r]);
                        self.hop[i * 64 + p] = h[r];
                    }
                }
            }
            first = end;
        }
    }

    /// Sets the cycle entry the next cycle bounds are for.
    fn set_entry(&mut self, v: &[u16]) {
        if self.entry == v {
            return;
        }
        self.entry.clear();
        self.entry.extend_from_slice(v);
        self.entry_version += 1;
        // The robot that meets atom p goes back to a region of its own
        // block in the entry.
        self.entry_back.iter_mut().for_each(|x| *x = 0);
        let atoms = self.blocks[0].fields.len();
        for p in 0..atoms {
            let mut best: Option<u64> = None;
            for (j, &r) in v.iter().enumerate() {
                if let Some(f) = &self.blocks[self.block_of[j]].fields[p] {
                    let d = widen(f[r as usize]);
                    best = Some(best.map_or(d, |b| b.min(d)));
                }
            }
            if let Some(b) = best {
                self.entry_back[p] = b;
            }
        }
    }

    /// Lower bounds on the rest of a lasso from the current configuration
    /// in automaton state `b`, before the cycle: on its objective
    /// (millionths) and on its synchronous steps. `None` when there is no
    /// accepting lasso.
    fn prefix(&mut self, b: u32) -> Option<(u64, u32)> {
        let key = self.memo_key(b);
        if let Some(&v) = key.and_then(|k| self.prefix_memo.get(&k)) {
            return v;
        }
        let v = self.prefix_uncached(b);
        if let Some(k) = key {
            if self.prefix_memo.len() >= MEMO_CAPACITY {
                self.prefix_memo.clear();
            }
            self.prefix_memo.insert(k, v);
        }
        v
    }

    /// Bytes the memo of prefix bounds holds.
    pub fn memo_bytes(&self) -> u64 {
        (self.prefix_memo.capacity() * (std::mem::size_of::<(u128, Option<(u64, u32)>)>() + 1))
            as u64
    }

    /// The memo key of the current configuration in automaton state `b`:
    /// the configuration sorted within each block (the bounds do not tell
    /// robots of one block apart), packed with `b`.
    fn memo_key(&mut self, b: u32) -> Option<u128> {
        let bits = self.memo_bits?;
        let x = &mut self.memo_scratch;
        x.clear();
        x.extend_from_slice(&self.config);
        let mut first = 0;
        while first < x.len() {
            let mut end = first + 1;
            while end < x.len() && self.block_of[end] == self.block_of[first] {
                end += 1;
            }
            x[first..end].sort_unstable();
            first = end;
        }
        Some(x.iter().fold(b as u128, |k, &r| k << bits | r as u128))
    }

    fn prefix_uncached(&mut self, b: u32) -> Option<(u64, u32)> {
        let requirements = self.requirements.clone();
        let lassos = requirements.lasso(b);
        let mut best = INF;
        let mut steps = u32::MAX;
        for (demand, cycle) in lassos {
            if self
                .limits
                .as_ref()
                .is_some_and(|l| l.reached(0, 0).is_some())
            {
                return Some((0, 0));
            }
            best = best.min(self.lasso_bound(demand, *cycle));
            steps = steps.min(self.demand_steps(std::slice::from_ref(demand)));
            if best == 0 {
                break;
            }
        }
        if best >= INF {
            return None;
        }
        let staged = self.staged_bound(b).unwrap_or(0);
        Some(((best * self.prefix_weight).max(staged), steps))
    }

    /// The staged bound ([`crate::bounds::staged`]) from the current
    /// configuration in automaton state `b`, for small teams without
    /// counts: what the automaton demands before its cycle is met before
    /// what the cycle demands (the plain bound lets a robot take them in
    /// any order).
    fn staged_bound(&mut self, b: u32) -> Option<u64> {
        let cache = self.staged.as_mut()?;
        let pairs = match &cache[b as usize] {
            Some(p) => p.clone(),
            None => {
                // Where some lasso's cycle demands nothing, the stages
                // have no order to keep: the plain bound is as strong,
                // and cheaper.
                let mut p = stages::pairs(&self.requirements, cache.len(), b);
                if p.iter().any(|(_, l)| l.is_empty()) {
                    p.clear();
                }
                let p = Rc::new(p);
                cache[b as usize] = Some(p.clone());
                p
            }
        };
        let v = stages::least(&Here(self), &pairs, self.cycle_weight, MAX_STAGED_ITEMS)?;
        (v < stages::FAR).then_some(v)
    }

    /// Steps: the atom farthest from its nearest robot, in moves, for the
    /// most lenient demand set.
    fn demand_steps(&self, sets: &[Demand]) -> u32 {
        let mut steps = u32::MAX;
        for set in sets {
            let mut far = 0u32;
            let mut bits = atoms_of(set);
            while bits != 0 {
                let p = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let near = (0..self.n).map(|i| self.hop[i * 64 + p]).min().unwrap_or(0);
                far = far.max(near);
            }
            steps = steps.min(far);
        }
        if steps == UNREACHABLE {
            0
        } else {
            steps
        }
    }

    /// A lower bound (millionths) on the rest of a cycle from the current
    /// configuration in automaton state `b` back to the entry, in state
    /// `entry_state`; `accepted` says whether the cycle has already passed
    /// an accepting state.
    fn cycle(&mut self, b: u32, entry_state: u32, accepted: bool) -> Option<(u64, u32)> {
        let requirements = self.requirements.clone();
        let sets = if accepted {
            requirements.cycle_closing(b, entry_state)
        } else {
            requirements.cycle_open(b, entry_state)
        };
        let demands = self.min_phi(sets, true);
        if demands >= INF {
            return None;
        }
        let matching = self.matching();
        if matching >= INF {
            return None;
        }
        // Steps: every robot must get back to some region of the entry,
        // at most the dearest move's cost per step.
        let back = if self.max_move == 0 {
            0
        } else {
            self.farthest_back
                .div_ceil(self.max_move)
                .min(u32::MAX as u64) as u32
        };
        let steps = back.max(self.demand_steps(sets));
        Some((demands.max(matching) * self.cycle_weight, steps))
    }

    fn min_phi(&mut self, sets: &[Demand], back_to_entry: bool) -> u64 {
        let mut best = INF;
        for s in sets {
            best = best.min(self.phi(s, back_to_entry));
            if best == 0 {
                break;
            }
        }
        best
    }

    /// The cheapest way for the robots to meet every atom of `set`: the
    /// atoms are split among the robots, and each robot walks at least the
    /// shortest path from where it is through the atoms it is given (and,
    /// for a cycle, on to the nearest region of the entry), with atoms
    /// `d(p, q)` apart at least.
    fn phi(&mut self, demand: &[u64], back_to_entry: bool) -> u64 {
        self.phi_layers(demand, back_to_entry, None).0
    }

    /// [`Heuristic::phi`], and with `shuttle` also the bound where one
    /// robot walks a closed tour through at least two of the cycle's atoms.
    fn phi_layers(
        &mut self,
        demand: &[u64],
        back_to_entry: bool,
        shuttle: Option<(u64, &[ClosedWalks], &[u64])>,
    ) -> (u64, u64) {
        let set = atoms_of(demand);
        let mut atoms = [0usize; 64];
        let mut k = 0;
        let mut bits = set;
        while bits != 0 {
            atoms[k] = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            k += 1;
        }
        let atoms = &atoms[..k];
        let n = self.n;
        if k == 0 {
            return (0, INF);
        }
        let back = |p: usize, h: &Heuristic| if back_to_entry { h.entry_back[p] } else { 0 };
        // An atom no robot can reach: nothing meets the set.
        let mut farthest = 0;
        for &p in atoms {
            let near = (0..n).map(|i| self.cost[i * 64 + p]).min().unwrap_or(INF);
            let near = near.saturating_add(back(p, self));
            if near >= INF {
                return (INF, INF);
            }
            farthest = farthest.max(near);
        }
        if k > self.dp_atoms {
            let tree = self.spanning_bound(atoms).max(farthest);
            return (tree, tree);
        }
        // walk[t]: robot i's shortest walk through the atoms of t; kept
        // while the configuration, the entry and the atoms stay the same.
        let key = (self.config_version, self.entry_version, set, back_to_entry);
        match self.walk_key {
            Some(k) if k == key => {}
            // Same entry and atoms: only the robots that moved.
            Some(k) if (k.1, k.2, k.3) == (key.1, key.2, key.3) => {
                self.walk_key = Some(key);
                self.compute_walks(atoms, back_to_entry, true);
            }
            _ => {
                self.walk_key = Some(key);
                self.compute_walks(atoms, back_to_entry, false);
            }
        }
        self.split(demand, atoms, farthest, shuttle)
    }

    /// For large teams, a relaxation of the matching: each robot to its
    /// nearest region of its own block in the entry.
    fn nearest_back(&mut self) -> u64 {
        let n = self.n;
        let mut near = vec![INF; n];
        for j in 0..n {
            let bj = self.block_of[j];
            let row = self.blocks[bj].distances.row(self.entry[j] as usize);
            for i in 0..n {
                if self.block_of[i] == bj {
                    near[i] = near[i].min(widen(row[self.config[i] as usize]));
                }
            }
        }
        self.farthest_back = near.iter().copied().max().unwrap_or(0);
        near.iter().fold(0u64, |a, &b| a.saturating_add(b)).min(INF)
    }

    /// The cheapest perfect matching of the current configuration to the
    /// entry under shortest-path distances.
    fn matching(&mut self) -> u64 {
        let n = self.n;
        if n > crate::MAX_TEAM {
            return self.nearest_back();
        }
        let mut d = [[INF; crate::MAX_TEAM]; crate::MAX_TEAM];
        for j in 0..n {
            let bj = self.block_of[j];
            let row = self.blocks[bj].distances.row(self.entry[j] as usize);
            for i in 0..n {
                // A robot returns to a slot of its own block.
                if self.block_of[i] == bj {
                    d[i][j] = widen(row[self.config[i] as usize]);
                }
            }
        }
        self.farthest_back = (0..n)
            .map(|i| (0..n).map(|j| d[i][j]).min().unwrap_or(0))
            .max()
            .unwrap_or(0);
        let full = (1usize << n) - 1;
        self.table.clear();
        self.table.resize(full + 1, INF);
        self.table[0] = 0;
        for m in 0..full {
            let f = self.table[m];
            if f >= INF {
                continue;
            }
            let i = m.count_ones() as usize;
            for j in 0..n {
                if m >> j & 1 == 0 {
                    let v = f.saturating_add(d[i][j]);
                    if v < self.table[m | 1 << j] {
                        self.table[m | 1 << j] = v;
                    }
                }
            }
        }
        self.table[full].min(INF)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_automata::Translator;
    use ltlteam_ltl::Store;

    /// A 1 x 7 corridor r0 .. r6 and the automaton of `task`.
    fn setup(task: &str, robots: usize, alpha: u64) -> (Heuristic, Buchi) {
        let text = format!(
            "environment:\n  regions: [{}]\n  edges:\n{}robots:\n{}task: \"{task}\"\n",
            (0..7)
                .map(|i| format!("r{i}"))
                .collect::<Vec<_>>()
                .join(", "),
            (1..7)
                .map(|i| format!("    - [r{}, r{i}]\n", i - 1))
                .collect::<String>(),
            (0..robots)
                .map(|i| format!("  - {{name: a{i}, start: r{i}}}\n"))
                .collect::<String>()
        );
        let m = ltlteam_env::parse_mission(&text).unwrap();
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, task).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let model = crate::task_model(&m, Some(ba.clone())).unwrap();
        let spec = model.team(&m);
        let h = Heuristic::new(&spec, &ba, &model.atom_regions, alpha);
        (h, ba)
    }

    #[test]
    fn two_goals_for_two_robots_add_up() {
        // Robots at r0 and r1; r3 and r6 must be visited forever. Parking
        // one on each costs 3 + 5; the robot at r1 passing r3 on its way to
        // r6 (5) would have to come back, 2 + 6 at least.
        let (mut h, ba) = setup("G F r3 & G F r6", 2, 1000);
        h.set_config(&[0, 1]);
        assert_eq!(h.prefix(ba.initial.0).map(|b| b.0), Some(8 * 1000 * 1000));
        // Robots at r2 and r5 each have one near: 1 + 1.
        h.set_config(&[2, 5]);
        assert_eq!(h.prefix(ba.initial.0), Some((2 * 1000 * 1000, 1)));
        // Alone, the robot at r0 reaches r3 and then walks r3, r6, r3.
        let (mut h, ba) = setup("G F r3 & G F r6", 1, 1000);
        h.set_config(&[0]);
        assert_eq!(h.prefix(ba.initial.0).map(|b| b.0), Some(9 * 1000 * 1000));
    }

    #[test]
    fn what_the_prefix_demands_is_met_before_the_cycle() {
        // One robot at r4: r1 once, then r6 forever. In any order it walks
        // r4, r6, r1 (7); r1 first, then r6: 3 + 5.
        let (mut h, ba) = setup("F (r1 & G F r6)", 1, 1000);
        h.set_config(&[4]);
        assert_eq!(h.prefix(ba.initial.0).map(|b| b.0), Some(8 * 1000 * 1000));
        h.staged = None;
        h.prefix_memo.clear();
        assert_eq!(h.prefix(ba.initial.0).map(|b| b.0), Some(7 * 1000 * 1000));
    }

    #[test]
    fn a_light_suffix_weighs_the_prefix_bound_down() {
        let (mut h, ba) = setup("F r5", 1, 250);
        h.set_config(&[1]);
        assert_eq!(h.prefix(ba.initial.0).map(|b| b.0), Some(4 * 1000 * 250));
    }

    #[test]
    fn a_cycle_must_return_to_its_entry() {
        // One robot at r2, entry r0: back costs at least 2, and a visit to
        // r4 on the way costs 2 + 4.
        let (mut h, ba) = setup("G F r4", 1, 1000);
        h.set_config(&[2]);
        h.set_entry(&[0]);
        let q = ba.initial.0;
        assert_eq!(h.cycle(q, q, true), Some((2 * 1000 * 1000, 2)));
        let open = ba
            .states
            .iter()
            .position(|s| !s.accepting)
            .map(|q| q as u32);
        if let Some(q) = open {
            assert_eq!(h.cycle(q, q, false).map(|b| b.0), Some(6 * 1000 * 1000));
        }
    }

    #[test]
    fn forbidden_regions_block_the_way() {
        let (mut h, ba) = setup("F r6 & G !r3", 1, 1000);
        h.set_config(&[0]);
        assert_eq!(h.prefix(ba.initial.0), None);
    }
}
