//! Random formulas and lasso words for ltlteam's property tests: the
//! formula laws, the rewrites, and automaton acceptance against the
//! semantics.

use ltlteam_ltl::{FormulaId, LassoWord, Store};
use proptest::prelude::*;

/// A formula as a tree, to be built into a [`Store`].
#[derive(Clone, Debug)]
pub enum Tree {
    /// A constant.
    Const(bool),
    /// An atom by index into [`ATOMS`].
    Atom(usize),
    /// A unary operator (0 not, 1 X, 2 F, 3 G) and its operand.
    Unary(u8, Box<Tree>),
    /// A binary operator (0 and, 1 or, 2 implies, 3 equiv, 4 xor, 5 U, 6 R,
    /// 7 W, 8 M) and its operands.
    Binary(u8, Box<Tree>, Box<Tree>),
}

/// The atoms random formulas use.
pub const ATOMS: [&str; 3] = ["a", "b", "c"];

/// Formulas over [`ATOMS`] with every operator, of 1 to 24 operators and
/// atoms, built from a seed (so that sizes spread evenly; proptest shrinks
/// the seed and the size).
pub fn tree() -> impl Strategy<Value = Tree> {
    (any::<u64>(), 1usize..25).prop_map(|(seed, size)| {
        let mut rng = seed | 1;
        random_tree(&mut rng, size)
    })
}

fn next(rng: &mut u64) -> u64 {
    // xorshift64
    *rng ^= *rng << 13;
    *rng ^= *rng >> 7;
    *rng ^= *rng << 17;
    *rng
}

fn random_tree(rng: &mut u64, size: usize) -> Tree {
    if size <= 1 {
        return if next(rng) % 8 == 0 {
            Tree::Const(next(rng) % 2 == 0)
        } else {
            Tree::Atom((next(rng) % ATOMS.len() as u64) as usize)
        };
    }
    if size == 2 || next(rng) % 3 == 0 {
        let op = (next(rng) % 4) as u8;
        return Tree::Unary(op, Box::new(random_tree(rng, size - 1)));
    }
    let op = (next(rng) % 9) as u8;
    let left = 1 + (next(rng) % (size as u64 - 2)) as usize;
    Tree::Binary(
        op,
        Box::new(random_tree(rng, left)),
        Box::new(random_tree(rng, size - 1 - left)),
    )
}

impl Tree {
    /// Builds the formula in `store`.
    pub fn build(&self, store: &mut Store) -> FormulaId {
        match self {
            Tree::Const(b) => store.constant(*b),
            Tree::Atom(i) => store.atom(ATOMS[*i]),
            Tree::Unary(op, a) => {
                let a = a.build(store);
                match op {
                    0 => store.not(a),
                    1 => store.next(a),
                    2 => store.finally(a),
                    _ => store.globally(a),
                }
            }
            Tree::Binary(op, a, b) => {
                let (a, b) = (a.build(store), b.build(store));
                match op {
                    0 => store.and2(a, b),
                    1 => store.or2(a, b),
                    2 => store.implies(a, b),
                    3 => store.equiv(a, b),
                    4 => store.xor(a, b),
                    5 => store.until(a, b),
                    6 => store.release(a, b),
                    7 => store.weak_until(a, b),
                    _ => store.strong_release(a, b),
                }
            }
        }
    }
}

/// A lasso word over [`ATOMS`]: letters as bitsets, prefix of 0 to 3
/// letters, cycle of 1 to 3.
pub fn word_bits() -> impl Strategy<Value = (Vec<u8>, Vec<u8>)> {
    (
        proptest::collection::vec(0u8..8, 0..4),
        proptest::collection::vec(0u8..8, 1..4),
    )
}

/// The word in `store`'s atoms.
pub fn word(store: &mut Store, prefix: &[u8], cycle: &[u8]) -> LassoWord {
    let mut letter = |bits: u8| -> Vec<ltlteam_ltl::AtomId> {
        (0..ATOMS.len())
            .filter(|i| bits >> i & 1 == 1)
            .map(|i| store.atom_id(ATOMS[i]))
            .collect()
    };
    let p = prefix.iter().map(|&b| letter(b)).collect();
    let c = cycle.iter().map(|&b| letter(b)).collect();
    LassoWord::new(p, c)
}
