//! Transition labels: conjunctions of literals over at most 64 atoms, as a
//! pair of bitsets. Conjunction, consistency and implication are a few
//! machine instructions each.

/// A conjunction of literals: the atoms in `pos` hold, those in `neg` do not.
/// The empty cube is `true`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Cube {
    /// Atoms that must hold.
    pub pos: u64,
    /// Atoms that must not hold.
    pub neg: u64,
}

/// The most atoms one automaton may have.
pub const MAX_ATOMS: usize = 64;

impl Cube {
    /// The cube `true`.
    pub const TRUE: Cube = Cube { pos: 0, neg: 0 };

    /// The literal `atom` (or its negation when `positive` is false).
    pub fn literal(atom: usize, positive: bool) -> Cube {
        let bit = 1u64 << atom;
        if positive {
            Cube { pos: bit, neg: 0 }
        } else {
            Cube { pos: 0, neg: bit }
        }
    }

    /// The conjunction of two cubes, or `None` when it is unsatisfiable.
    pub fn and(self, other: Cube) -> Option<Cube> {
        let c = Cube {
            pos: self.pos | other.pos,
            neg: self.neg | other.neg,
        };
        (c.pos & c.neg == 0).then_some(c)
    }

    /// Whether every letter of `self` is a letter of `other`.
    pub fn implies(self, other: Cube) -> bool {
        other.pos & !self.pos == 0 && other.neg & !self.neg == 0
    }

    /// Whether the letter (the set of atoms that hold, as a bitset) satisfies
    /// the cube.
    pub fn matches(self, letter: u64) -> bool {
        letter & self.pos == self.pos && letter & self.neg == 0
    }

    /// Whether the cube is `true`.
    pub fn is_true(self) -> bool {
        self.pos == 0 && self.neg == 0
    }

    /// The number of literals.
    pub fn literals(self) -> u32 {
        (self.pos | self.neg).count_ones()
    }

    /// If the two cubes differ in the sign of exactly one atom and agree
    /// elsewhere, their disjunction as one cube.
    pub fn merge(self, other: Cube) -> Option<Cube> {
        let vars = self.pos | self.neg;
        if vars != other.pos | other.neg {
            return None;
        }
        let diff = self.pos ^ other.pos;
        if diff.count_ones() == 1 {
            Some(Cube {
                pos: self.pos & !diff,
                neg: self.neg & !diff,
            })
        } else {
            None
        }
    }
}

/// Whether the union of `cubes` contains every letter of `target`.
///
/// Exact: splits `target` on an atom that some cube constrains and `target`
/// leaves free, until one cube implies each part.
pub fn covered(target: Cube, cubes: &[Cube]) -> bool {
    // One buffer for the whole recursion: each level moves the cubes that
    // meet its part to the front of its slice.
    let mut relevant: Vec<Cube> = cubes
        .iter()
        .copied()
        .filter(|c| target.and(*c).is_some())
        .collect();
    covered_in(target, &mut relevant)
}

/// `cubes` are the cubes that meet `target`, in any order (reordered).
fn covered_in(target: Cube, cubes: &mut [Cube]) -> bool {
    if cubes.iter().any(|c| target.implies(*c)) {
        return true;
    }
    let free = !(target.pos | target.neg);
    let split = cubes
        .iter()
        .map(|c| (c.pos | c.neg) & free)
        .find(|m| *m != 0);
    let Some(mask) = split else {
        return false;
    };
    let atom = mask.trailing_zeros() as usize;
    [true, false].into_iter().all(|positive| {
        let t = target
            .and(Cube::literal(atom, positive))
            .expect("atom was free");
        let mut meeting = 0;
        for i in 0..cubes.len() {
            if t.and(cubes[i]).is_some() {
                cubes.swap(i, meeting);
                meeting += 1;
            }
        }
        meeting > 0 && covered_in(t, &mut cubes[..meeting])
    })
}

/// The letters of an automaton: every assignment of the atoms its labels
/// mention, as full letters over its atoms.
pub(crate) struct Letters {
    /// Each letter over the automaton's atoms, by letter index.
    pub full: Vec<u64>,
    /// Bit `i` of a letter index is atom `atoms[i]`.
    atoms: Vec<usize>,
}

impl Letters {
    /// The letters of a Büchi automaton, if its labels mention at most
    /// `max_atoms` atoms.
    pub fn of(ba: &crate::Buchi, max_atoms: u32) -> Option<Letters> {
        let used = ba
            .states
            .iter()
            .flat_map(|s| s.edges.iter())
            .fold(0u64, |m, e| m | e.label.pos | e.label.neg);
        Letters::over(used, max_atoms)
    }

    /// Every assignment of the atoms in `used`, if there are at most
    /// `max_atoms` of them.
    pub fn over(used: u64, max_atoms: u32) -> Option<Letters> {
        if used.count_ones() > max_atoms {
            return None;
        }
        let atoms: Vec<usize> = (0..64).filter(|i| used >> i & 1 == 1).collect();
        let full = (0..1u64 << atoms.len())
            .map(|l| {
                atoms
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| l >> i & 1 == 1)
                    .fold(0u64, |m, (_, &a)| m | 1 << a)
            })
            .collect();
        Some(Letters { full, atoms })
    }

    /// Cubes whose union is exactly the letters `chosen` marks, by
    /// splitting on the highest atom until a half is all in or all out.
    pub fn cover(&self, chosen: &[bool], out: &mut Vec<Cube>) {
        fn split(chosen: &[bool], var: usize, atoms: &[usize], cube: Cube, out: &mut Vec<Cube>) {
            if chosen.iter().all(|&c| c) {
                out.push(cube);
                return;
            }
            if !chosen.iter().any(|&c| c) {
                return;
            }
            let half = chosen.len() / 2;
            let atom = atoms[var - 1];
            let (low, high) = chosen.split_at(half);
            let lit = |positive| {
                cube.and(Cube::literal(atom, positive))
                    .expect("atom was free")
            };
            split(low, var - 1, atoms, lit(false), out);
            split(high, var - 1, atoms, lit(true), out);
        }
        split(chosen, self.atoms.len(), &self.atoms, Cube::TRUE, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn implication_and_cover() {
        let a = Cube::literal(0, true);
        let na = Cube::literal(0, false);
        let b = Cube::literal(1, true);
        let ab = a.and(b).unwrap();
        assert!(ab.implies(a));
        assert!(!a.implies(ab));
        assert!(a.and(na).is_none());
        assert!(covered(Cube::TRUE, &[a, na]));
        assert!(!covered(Cube::TRUE, &[a, b]));
        assert!(covered(b, &[ab, na]));
        assert_eq!(a.merge(na), Some(Cube::TRUE));
        assert!(ab.matches(0b11) && !ab.matches(0b01));
    }
}
