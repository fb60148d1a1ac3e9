//! The team model, quotiented by the permutations of interchangeable
//! robots.
//!
//! Robots are interchangeable when they are of one class and the task names
//! neither. The robots split into blocks of interchangeable robots
//! ([`Layout`]); a configuration lists a region per slot, the slots of a
//! block side by side, and is canonical when each block's regions are
//! sorted. So a block holds a set of occupied regions, never an ordered
//! tuple: the paper's quotient is the case of one block, the ordered team
//! the case of blocks of one robot each. A quotient transition costs the
//! cheapest legal assignment of the current regions to the next ones within
//! each block.

use crate::model::atoms::{Atom, Who};
use crate::outcome::Stats;
use ltlteam_env::{Class, ClassId, Environment, Mission};

/// A configuration: the regions of the slots, canonical, packed 16 bits
/// each into one `u128` (at most eight robots).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Config(pub u128);

impl Config {
    /// Packs the regions of the slots (canonical).
    pub fn pack(regions: &[u16]) -> Config {
        let mut key = 0u128;
        for (i, &r) in regions.iter().enumerate() {
            key |= (r as u128 + 1) << (16 * i);
        }
        Config(key)
    }

    /// The regions of the slots.
    pub fn regions(self, n: usize) -> Vec<u16> {
        (0..n)
            .map(|i| ((self.0 >> (16 * i)) & 0xffff) as u16 - 1)
            .collect()
    }
}

/// A set of interchangeable robots: one class, none named by the task.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Block {
    /// Their class.
    pub class: ClassId,
    /// The robots (indices into the mission's robots), ascending.
    pub robots: Vec<usize>,
    /// The first of its slots.
    pub first: usize,
}

impl Block {
    /// Its slots.
    pub fn slots(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.robots.len()
    }
}

/// How the robots split into blocks, and which slots each block takes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    /// The blocks, in the order of their first robot.
    pub blocks: Vec<Block>,
    /// For each slot, its block.
    pub block_of: Vec<usize>,
}

impl Layout {
    /// The layout of the mission's robots when the robots `named` are named
    /// by the task.
    pub fn new(mission: &Mission, named: &[bool]) -> Layout {
        let mut blocks: Vec<Block> = Vec::new();
        for (i, r) in mission.robots.iter().enumerate() {
            let joins = (!named[i])
                .then(|| {
                    blocks
                        .iter()
                        .position(|b| b.class == r.class && !named[b.robots[0]])
                })
                .flatten();
            match joins {
                Some(b) => blocks[b].robots.push(i),
                None => blocks.push(Block {
                    class: r.class,
                    robots: vec![i],
                    first: 0,
                }),
            }
        }
        let mut first = 0;
        let mut block_of = Vec::new();
        for (bi, b) in blocks.iter_mut().enumerate() {
            b.first = first;
            first += b.robots.len();
            block_of.extend(std::iter::repeat_n(bi, b.robots.len()));
        }
        Layout { blocks, block_of }
    }

    /// The number of slots (robots).
    pub fn len(&self) -> usize {
        self.block_of.len()
    }

    /// Whether there are no robots.
    pub fn is_empty(&self) -> bool {
        self.block_of.is_empty()
    }

    /// Whether all robots are interchangeable (the paper's quotient).
    #[inline]
    pub fn is_single(&self) -> bool {
        self.blocks.len() == 1
    }

    /// Sorts each block's regions: the canonical representative.
    #[inline]
    pub fn canonicalize(&self, x: &mut [u16]) {
        if self.is_single() {
            x.sort_unstable();
            return;
        }
        for b in &self.blocks {
            x[b.slots()].sort_unstable();
        }
    }

    /// The canonical configuration of robots at `positions` (robot order).
    pub fn of_robots(&self, positions: &[u16]) -> Vec<u16> {
        let mut x = vec![0u16; self.len()];
        for b in &self.blocks {
            for (k, &r) in b.robots.iter().enumerate() {
                x[b.first + k] = positions[r];
            }
        }
        self.canonicalize(&mut x);
        x
    }

    /// Each robot's slot block.
    pub fn block_of_robot(&self, robots: usize) -> Vec<usize> {
        let mut out = vec![0; robots];
        for (bi, b) in self.blocks.iter().enumerate() {
            for &r in &b.robots {
                out[r] = bi;
            }
        }
        out
    }
}

/// An atom that counts robots: it holds when at least `at_least` robots
/// (of `who`) are in its regions.
#[derive(Clone, Debug)]
pub struct Counting {
    /// Its bit in letters.
    pub bit: u64,
    /// For each block, whether its robots count.
    pub counts: Vec<bool>,
    /// `inside[r]`: whether region `r` is one of its regions.
    pub inside: Vec<bool>,
    /// How many robots it needs.
    pub at_least: usize,
}

/// A compound atom ([`crate::model::relabel`]): it holds when each of its parts
/// (plain atoms) does.
#[derive(Clone, Debug)]
pub struct Compound {
    /// Its bit in letters.
    pub bit: u64,
    /// Per part: the blocks whose robots count (`None`: every block).
    pub blocks: Vec<Option<Vec<usize>>>,
    /// Per part: how many robots it needs.
    pub need: Vec<usize>,
    /// Per part: its regions.
    pub regions: Vec<Vec<usize>>,
    /// `by_region[r]`: the parts region `r` is a region of.
    by_region: Vec<Vec<u32>>,
}

impl Compound {
    fn new(
        atom: &Atom,
        bit: u64,
        layout: &Layout,
        robot_block: &[usize],
        regions: usize,
    ) -> Compound {
        let mut by_region: Vec<Vec<u32>> = vec![Vec::new(); regions];
        let mut blocks = Vec::new();
        for (k, part) in atom.parts.iter().enumerate() {
            for &r in &part.regions {
                by_region[r].push(k as u32);
            }
            blocks.push(match part.who {
                Who::Anyone => None,
                Who::Robot(r) => Some(vec![robot_block[r]]),
                Who::Class(c) => Some(
                    (0..layout.blocks.len())
                        .filter(|&b| layout.blocks[b].class == c)
                        .collect(),
                ),
            });
        }
        Compound {
            bit,
            blocks,
            need: atom.parts.iter().map(|a| a.at_least).collect(),
            regions: atom.parts.iter().map(|a| a.regions.clone()).collect(),
            by_region,
        }
    }

    /// Whether a robot of block `b` counts for part `k`.
    pub fn counts(&self, k: usize, b: usize) -> bool {
        self.blocks[k].as_ref().is_none_or(|bs| bs.contains(&b))
    }

    /// Whether it holds with the robots of blocks `block_of` at `x`.
    fn holds(&self, x: &[u16], block_of: &[usize]) -> bool {
        let mut counts = vec![0usize; self.need.len()];
        for (i, &r) in x.iter().enumerate() {
            for &k in &self.by_region[r as usize] {
                if self.counts(k as usize, block_of[i]) {
                    counts[k as usize] += 1;
                }
            }
        }
        counts.iter().zip(&self.need).all(|(c, n)| c >= n)
    }
}

/// What the team is and what its configurations make true: the layout,
/// each class's motion, and the letter of every configuration.
pub struct TeamSpec<'e> {
    /// The workspace.
    pub env: &'e Environment,
    /// The classes (the mission's).
    pub classes: &'e [Class],
    /// The blocks of interchangeable robots.
    pub layout: Layout,
    /// `block_atoms[b][r]`: the atoms (bits) a robot of block `b` in region
    /// `r` makes true, counting atoms aside.
    pub block_atoms: Vec<Vec<u64>>,
    /// The counting atoms.
    pub counting: Vec<Counting>,
    /// The compound atoms.
    pub compounds: Vec<Compound>,
    /// The bits of the counting and compound atoms (those read on the
    /// whole configuration).
    pub counting_mask: u64,
    /// The hot path's copies, flat: `flat_atoms[slot_base[i] + r]` is
    /// `block_atoms[block of slot i][r]`.
    pub(crate) flat_atoms: Vec<u64>,
    slot_base: Vec<usize>,
    /// Per slot, its class's index; `stay[class * regions + r]`: whether
    /// robots of the class may stay in region r.
    slot_class: Vec<usize>,
    stay: Vec<bool>,
}

impl<'e> TeamSpec<'e> {
    /// The team of `mission` for the automaton atoms `atoms`, with the
    /// robots the task names in blocks of their own.
    pub fn new(mission: &'e Mission, atoms: &[Atom], named: &[bool]) -> TeamSpec<'e> {
        let env = &mission.environment;
        let layout = Layout::new(mission, named);
        let regions = env.regions.len();
        let robot_block = layout.block_of_robot(mission.robots.len());
        let mut block_atoms = vec![vec![0u64; regions]; layout.blocks.len()];
        let mut counting = Vec::new();
        let mut compounds = Vec::new();
        let mut counting_mask = 0;
        for (p, atom) in atoms.iter().enumerate() {
            if atom.is_compound() {
                compounds.push(Compound::new(atom, 1 << p, &layout, &robot_block, regions));
                counting_mask |= 1 << p;
                continue;
            }
            let counts: Vec<bool> = layout
                .blocks
                .iter()
                .enumerate()
                .map(|(bi, b)| match atom.who {
                    Who::Anyone => true,
                    Who::Robot(r) => robot_block[r] == bi,
                    Who::Class(c) => b.class == c,
                })
                .collect();
            if atom.at_least >= 2 {
                let mut inside = vec![false; regions];
                for &r in &atom.regions {
                    inside[r] = true;
                }
                counting.push(Counting {
                    bit: 1 << p,
                    counts,
                    inside,
                    at_least: atom.at_least,
                });
                counting_mask |= 1 << p;
                continue;
            }
            for (bi, &c) in counts.iter().enumerate() {
                if c {
                    for &r in &atom.regions {
                        block_atoms[bi][r] |= 1 << p;
                    }
                }
            }
        }
        let flat_atoms = block_atoms.concat();
        let slot_base = layout.block_of.iter().map(|&b| b * regions).collect();
        let slot_class = layout
            .block_of
            .iter()
            .map(|&b| layout.blocks[b].class.index())
            .collect();
        let stay = mission
            .classes
            .iter()
            .flat_map(|c| (0..regions).map(move |r| c.regions[r] && env.regions[r].stay))
            .collect();
        TeamSpec {
            env,
            classes: &mission.classes,
            layout,
            block_atoms,
            counting,
            compounds,
            counting_mask,
            flat_atoms,
            slot_base,
            slot_class,
            stay,
        }
    }

    /// The number of robots.
    pub fn n(&self) -> usize {
        self.layout.len()
    }

    /// The class of the robot in slot `i`.
    pub fn class_of_slot(&self, i: usize) -> &'e Class {
        let classes: &'e [Class] = self.classes;
        &classes[self.layout.blocks[self.layout.block_of[i]].class.index()]
    }

    /// The atoms (counting atoms aside) that the robot in slot `i` makes
    /// true in region `r`.
    #[inline]
    pub fn atoms_at(&self, i: usize, r: u16) -> u64 {
        self.flat_atoms[self.slot_base[i] + r as usize]
    }

    /// The counting atoms that hold in `x` (regions by slot).
    pub fn counting_letter(&self, x: &[u16]) -> u64 {
        let mut l = 0;
        for c in &self.counting {
            let k = x
                .iter()
                .enumerate()
                .filter(|&(i, &r)| c.counts[self.layout.block_of[i]] && c.inside[r as usize])
                .count();
            if k >= c.at_least {
                l |= c.bit;
            }
        }
        for c in &self.compounds {
            if c.holds(x, &self.layout.block_of) {
                l |= c.bit;
            }
        }
        l
    }

    /// The letter (set of true atoms) of `x` (regions by slot).
    pub fn letter_of(&self, x: &[u16]) -> u64 {
        let mut l = 0;
        for (i, &r) in x.iter().enumerate() {
            l |= self.atoms_at(i, r);
        }
        if self.counting_mask != 0 {
            l |= self.counting_letter(x);
        }
        l
    }

    /// The moves of the robot in slot `i` from `p`: staying (where
    /// allowed), then to each neighbour, with their costs.
    #[inline]
    pub fn options(&self, i: usize, p: u16) -> impl Iterator<Item = (u16, u64)> + 'e {
        let ci = self.slot_class[i];
        let classes: &'e [Class] = self.classes;
        let stay = self.stay[ci * self.env.regions.len() + p as usize].then_some((p, 0));
        stay.into_iter().chain(
            classes[ci].adjacency[p as usize]
                .iter()
                .map(|&(q, c)| (q.0 as u16, c)),
        )
    }

    /// Whether the robot in slot `i` may be in region `r`.
    pub fn may_occupy(&self, i: usize, r: usize) -> bool {
        self.class_of_slot(i).regions[r]
    }

    /// The start (regions by slot, canonical).
    pub fn start(&self, mission: &Mission) -> Vec<u16> {
        let positions: Vec<u16> = mission.robots.iter().map(|r| r.start.0 as u16).collect();
        self.layout.of_robots(&positions)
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
        // Once past 128 bits, saturated for good (dividing a saturated
        // product would give a wrong, smaller count).
        match acc.checked_mul((regions - i) as u128) {
            Some(v) => acc = v / (i as u128 + 1),
            None => return u128::MAX,
        }
    }
    acc
}

/// The canonical configurations of `spec` (each block's regions a set
/// inside what its class may occupy, no region shared), and the ordered
/// team's configurations; saturating. A dynamic program over the regions
/// whose state is how many robots of each block are placed.
pub fn layout_counts(spec: &TeamSpec<'_>) -> (u128, u128) {
    layout_counts_within(spec, &vec![true; spec.env.regions.len()])
}

/// [`layout_counts`] with robots only in the regions where `within` holds.
pub fn layout_counts_within(spec: &TeamSpec<'_>, within: &[bool]) -> (u128, u128) {
    let blocks = &spec.layout.blocks;
    let may = |b: &Block, r: usize| within[r] && spec.classes[b.class.index()].regions[r];
    if spec.layout.is_single() && (0..within.len()).all(|r| may(&blocks[0], r) == within[r]) {
        let (r, n) = (within.iter().filter(|&&x| x).count(), spec.n());
        let r = r.max(n);
        return (quotient_count(r, n), ordered_count(r, n));
    }
    let sizes: Vec<usize> = blocks.iter().map(|b| b.robots.len()).collect();
    let perms = sizes
        .iter()
        .map(|&k| (1..=k as u128).fold(1u128, |a, b| a.saturating_mul(b)))
        .fold(1u128, |a, b| a.saturating_mul(b));
    // Where a block may be depends on its class only: the count is that of
    // the classes' robots placed on disjoint sets of regions, times, for
    // each class, the ways to split its robots' regions among its blocks
    // (a multinomial). The counting runs over classes, not blocks, so
    // named robots (a block each) cost nothing more.
    let mut classes: Vec<ClassId> = blocks.iter().map(|b| b.class).collect();
    classes.sort_unstable();
    classes.dedup();
    let mut split = 1u128;
    let class_sizes: Vec<usize> = classes
        .iter()
        .map(|&c| {
            let mut left = 0;
            for b in blocks.iter().filter(|b| b.class == c) {
                left += b.robots.len();
                split = split.saturating_mul(quotient_count(left, b.robots.len()));
            }
            left
        })
        .collect();
    let states = class_sizes
        .iter()
        .try_fold(1usize, |a, &k| a.checked_mul(k + 1))
        .filter(|&s| s <= 1 << 20);
    let Some(states) = states else {
        // Too many classes to count exactly: the count without the
        // classes' restrictions, an upper bound.
        let r = within.iter().filter(|&&x| x).count().max(spec.n());
        let ordered = ordered_count(r, spec.n());
        let quotient = if ordered == u128::MAX {
            u128::MAX
        } else {
            ordered / perms.max(1)
        };
        return (quotient, ordered);
    };
    let may = |c: ClassId, r: usize| within[r] && spec.classes[c.index()].regions[r];
    // State: how many robots of each class are placed, as mixed-radix
    // digits (the last class the lowest digit).
    let mut radix = vec![1usize; classes.len()];
    for j in (0..classes.len().saturating_sub(1)).rev() {
        radix[j] = radix[j + 1] * (class_sizes[j + 1] + 1);
    }
    let mut ways = vec![0u128; states];
    ways[0] = 1;
    for r in 0..spec.env.regions.len() {
        let open: Vec<usize> = (0..classes.len()).filter(|&j| may(classes[j], r)).collect();
        if open.is_empty() {
            continue;
        }
        let mut next = ways.clone();
        for st in 0..states {
            if ways[st] == 0 {
                continue;
            }
            for &j in &open {
                if (st / radix[j]) % (class_sizes[j] + 1) < class_sizes[j] {
                    let t = st + radix[j];
                    next[t] = next[t].saturating_add(ways[st]);
                }
            }
        }
        ways = next;
    }
    let quotient = ways[states - 1].saturating_mul(split);
    (quotient, quotient.saturating_mul(perms))
}

impl Stats {
    /// The figures of the team `spec` (state counts, interchangeable
    /// robots), the rest empty.
    pub(crate) fn of_team(spec: &TeamSpec<'_>) -> Stats {
        let (quotient_states, team_states) = layout_counts(spec);
        Stats {
            team_states,
            quotient_states,
            interchangeable: spec
                .layout
                .blocks
                .iter()
                .map(|b| b.robots.clone())
                .collect(),
            ..Stats::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counting_by_class_equals_counting_by_block() {
        // Two classes on 5 regions, a named robot in each: enumerate.
        let text = "environment:\n  regions: [a, b, c, d, e]\n  edges: [[a, b], [b, c], [c, d], [d, e]]\nclasses:\n  air: {regions: [a, b, c]}\nrobots:\n  - {name: R1, start: a}\n  - {name: R2, start: b, class: air}\n  - {name: R3, start: d}\n  - {name: R4, start: c, class: air}\ntask: G F R1@e & G F R2@a\n";
        let m = ltlteam_env::parse_mission(text).expect("a mission");
        let named = vec![true, true, false, false];
        let spec = TeamSpec::new(&m, &[], &named);
        let (quotient, ordered) = layout_counts(&spec);
        // By hand: the two air robots on distinct regions of {a, b, c}
        // (R2 named, R4 not: 3 x 2 ordered), the two ground robots on two
        // of the three left (R1 named: 3 x 2).
        assert_eq!(ordered, 36);
        assert_eq!(quotient, 36);
    }

    #[test]
    fn counts_are_exact_while_they_fit_and_saturate_for_good() {
        assert_eq!(quotient_count(10, 3), 120);
        assert_eq!(quotient_count(65536, 8), 8435937701339247225663743728803840);
        assert_eq!(quotient_count(300, 20), 7500433758922134083130376809510);
        assert_eq!(quotient_count(924, 20), u128::MAX);
        assert_eq!(ordered_count(924, 20), u128::MAX);
        assert_eq!(ordered_count(12, 2), 132);
    }
}
