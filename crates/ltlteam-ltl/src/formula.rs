//! Hash-consed LTL formulas.
//!
//! Every formula lives in a [`Store`] and is named by a [`FormulaId`], a
//! `u32`. Structurally equal formulas get the same ID, so equality is an
//! integer comparison and shared subformulas are stored once. Children are
//! always created before their parents, so a parent's ID is greater than the
//! IDs of its children: walking IDs in increasing order is a bottom-up walk,
//! which lets most algorithms run without recursion.

use rustc_hash::FxHashMap;
use std::fmt;

/// The ID of a formula in a [`Store`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FormulaId(u32);

impl FormulaId {
    /// The ID as an index into per-formula tables.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The ID of an atomic proposition in a [`Store`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct AtomId(u32);

impl AtomId {
    /// The ID as an index into per-atom tables.
    pub fn index(self) -> usize {
        self.0 as usize
    }
    /// The atom with the given index.
    pub fn from_index(index: usize) -> AtomId {
        AtomId(u32::try_from(index).expect("atom index fits in u32"))
    }
}

/// One node of a formula: an operator applied to child formulas.
///
/// `And` and `Or` are n-ary, flattened, sorted by ID and free of duplicates,
/// so `a & b`, `b & a` and `(a & b) & a` are one formula.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// The constant true.
    True,
    /// The constant false.
    False,
    /// An atomic proposition.
    Atom(AtomId),
    /// Negation.
    Not(FormulaId),
    /// Next.
    Next(FormulaId),
    /// Eventually.
    Finally(FormulaId),
    /// Always.
    Globally(FormulaId),
    /// Conjunction of two or more formulas.
    And(Box<[FormulaId]>),
    /// Disjunction of two or more formulas.
    Or(Box<[FormulaId]>),
    /// Implication.
    Implies(FormulaId, FormulaId),
    /// Equivalence.
    Equiv(FormulaId, FormulaId),
    /// Exclusive or.
    Xor(FormulaId, FormulaId),
    /// Strong until.
    Until(FormulaId, FormulaId),
    /// Weak release (`R`, `V`).
    Release(FormulaId, FormulaId),
    /// Weak until.
    WeakUntil(FormulaId, FormulaId),
    /// Strong release.
    StrongRelease(FormulaId, FormulaId),
}

impl Node {
    /// The operand of a unary node, or the operands of `And` and `Or`.
    fn unary_or_nary(&self) -> &[FormulaId] {
        match self {
            Node::Not(a) | Node::Next(a) | Node::Finally(a) | Node::Globally(a) => {
                std::slice::from_ref(a)
            }
            Node::And(xs) | Node::Or(xs) => xs,
            _ => &[],
        }
    }

    /// The two operands of a binary node.
    pub fn binary(&self) -> Option<(FormulaId, FormulaId)> {
        match *self {
            Node::Implies(a, b)
            | Node::Equiv(a, b)
            | Node::Xor(a, b)
            | Node::Until(a, b)
            | Node::Release(a, b)
            | Node::WeakUntil(a, b)
            | Node::StrongRelease(a, b) => Some((a, b)),
            _ => None,
        }
    }

    /// Calls `f` on every child.
    pub fn for_each_child(&self, mut f: impl FnMut(FormulaId)) {
        if let Some((a, b)) = self.binary() {
            f(a);
            f(b);
        } else {
            for &c in self.unary_or_nary() {
                f(c);
            }
        }
    }
}

/// An arena of hash-consed formulas and interned atom names.
#[derive(Clone, Default)]
pub struct Store {
    nodes: Vec<Node>,
    depths: Vec<u32>,
    index: FxHashMap<Node, FormulaId>,
    atom_names: Vec<String>,
    atom_index: FxHashMap<String, AtomId>,
}

impl fmt::Debug for Store {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Store")
            .field("formulas", &self.nodes.len())
            .field("atoms", &self.atom_names.len())
            .finish()
    }
}

impl Store {
    /// An empty store.
    pub fn new() -> Store {
        Store::default()
    }

    /// The node of a formula.
    pub fn node(&self, f: FormulaId) -> &Node {
        &self.nodes[f.index()]
    }

    /// The number of formulas in the store.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the store holds no formula.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The height of a formula's syntax tree (an atom has height 1).
    pub fn depth(&self, f: FormulaId) -> u32 {
        self.depths[f.index()]
    }

    /// The atom named `name`, interned on first use.
    pub fn atom_id(&mut self, name: &str) -> AtomId {
        if let Some(&a) = self.atom_index.get(name) {
            return a;
        }
        let a = AtomId::from_index(self.atom_names.len());
        self.atom_names.push(name.to_owned());
        self.atom_index.insert(name.to_owned(), a);
        a
    }

    /// The atom named `name`, if it was ever interned.
    pub fn find_atom(&self, name: &str) -> Option<AtomId> {
        self.atom_index.get(name).copied()
    }

    /// The name of an atom.
    pub fn atom_name(&self, a: AtomId) -> &str {
        &self.atom_names[a.index()]
    }

    /// The number of interned atoms.
    pub fn atom_count(&self) -> usize {
        self.atom_names.len()
    }

    /// The names of every interned atom, in the order they were first seen
    /// (for a store that only parsed a formula: every atom of its text, also
    /// those that simplification removed).
    pub fn atom_names(&self) -> impl Iterator<Item = &str> {
        self.atom_names.iter().map(String::as_str)
    }

    fn intern(&mut self, node: Node) -> FormulaId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let mut depth = 0;
        node.for_each_child(|c| depth = depth.max(self.depths[c.index()]));
        let id = FormulaId(u32::try_from(self.nodes.len()).expect("fewer than 2^32 formulas"));
        self.nodes.push(node.clone());
        self.depths.push(depth + 1);
        self.index.insert(node, id);
        id
    }

    /// The constant true.
    pub fn tt(&mut self) -> FormulaId {
        self.intern(Node::True)
    }

    /// The constant false.
    pub fn ff(&mut self) -> FormulaId {
        self.intern(Node::False)
    }

    /// The constant `value`.
    pub fn constant(&mut self, value: bool) -> FormulaId {
        if value {
            self.tt()
        } else {
            self.ff()
        }
    }

    /// The atomic proposition `name`.
    pub fn atom(&mut self, name: &str) -> FormulaId {
        let a = self.atom_id(name);
        self.intern(Node::Atom(a))
    }

    /// The formula of an already interned atom.
    pub fn atom_formula(&mut self, a: AtomId) -> FormulaId {
        self.intern(Node::Atom(a))
    }

    /// Negation; folds constants and double negation.
    pub fn not(&mut self, f: FormulaId) -> FormulaId {
        match *self.node(f) {
            Node::True => self.ff(),
            Node::False => self.tt(),
            Node::Not(g) => g,
            _ => self.intern(Node::Not(f)),
        }
    }

    /// Next.
    pub fn next(&mut self, f: FormulaId) -> FormulaId {
        self.intern(Node::Next(f))
    }

    /// Eventually.
    pub fn finally(&mut self, f: FormulaId) -> FormulaId {
        self.intern(Node::Finally(f))
    }

    /// Always.
    pub fn globally(&mut self, f: FormulaId) -> FormulaId {
        self.intern(Node::Globally(f))
    }

    fn nary(&mut self, conj: bool, parts: Vec<FormulaId>) -> FormulaId {
        let mut flat = Vec::with_capacity(parts.len());
        for p in parts {
            match self.node(p) {
                Node::True if conj => {}
                Node::False if !conj => {}
                Node::False if conj => return self.ff(),
                Node::True if !conj => return self.tt(),
                Node::And(xs) if conj => flat.extend_from_slice(xs),
                Node::Or(xs) if !conj => flat.extend_from_slice(xs),
                _ => flat.push(p),
            }
        }
        flat.sort_unstable();
        flat.dedup();
        // x together with !x.
        for &p in &flat {
            if let Node::Not(g) = *self.node(p) {
                if flat.binary_search(&g).is_ok() {
                    return self.constant(!conj);
                }
            }
        }
        match flat.len() {
            0 => self.constant(conj),
            1 => flat[0],
            _ if conj => self.intern(Node::And(flat.into_boxed_slice())),
            _ => self.intern(Node::Or(flat.into_boxed_slice())),
        }
    }

    /// Conjunction of any number of formulas (true when empty).
    pub fn and(&mut self, parts: Vec<FormulaId>) -> FormulaId {
        self.nary(true, parts)
    }

    /// Disjunction of any number of formulas (false when empty).
    pub fn or(&mut self, parts: Vec<FormulaId>) -> FormulaId {
        self.nary(false, parts)
    }

    /// Conjunction of two formulas.
    pub fn and2(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.and(vec![a, b])
    }

    /// Disjunction of two formulas.
    pub fn or2(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.or(vec![a, b])
    }

    /// Implication.
    pub fn implies(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::Implies(a, b))
    }

    /// Equivalence.
    pub fn equiv(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::Equiv(a, b))
    }

    /// Exclusive or.
    pub fn xor(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::Xor(a, b))
    }

    /// Strong until.
    pub fn until(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::Until(a, b))
    }

    /// Weak release.
    pub fn release(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::Release(a, b))
    }

    /// Weak until.
    pub fn weak_until(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::WeakUntil(a, b))
    }

    /// Strong release.
    pub fn strong_release(&mut self, a: FormulaId, b: FormulaId) -> FormulaId {
        self.intern(Node::StrongRelease(a, b))
    }

    /// Rebuilds `node` with new children through the smart constructors.
    pub fn rebuild(&mut self, node: &Node, kids: &[FormulaId]) -> FormulaId {
        match node {
            Node::True => self.tt(),
            Node::False => self.ff(),
            Node::Atom(a) => self.atom_formula(*a),
            Node::Not(_) => self.not(kids[0]),
            Node::Next(_) => self.next(kids[0]),
            Node::Finally(_) => self.finally(kids[0]),
            Node::Globally(_) => self.globally(kids[0]),
            Node::And(_) => self.and(kids.to_vec()),
            Node::Or(_) => self.or(kids.to_vec()),
            Node::Implies(..) => self.implies(kids[0], kids[1]),
            Node::Equiv(..) => self.equiv(kids[0], kids[1]),
            Node::Xor(..) => self.xor(kids[0], kids[1]),
            Node::Until(..) => self.until(kids[0], kids[1]),
            Node::Release(..) => self.release(kids[0], kids[1]),
            Node::WeakUntil(..) => self.weak_until(kids[0], kids[1]),
            Node::StrongRelease(..) => self.strong_release(kids[0], kids[1]),
        }
    }

    /// All subformulas of `root` (itself included), in increasing ID order,
    /// so children come before parents.
    pub fn subformulas(&self, root: FormulaId) -> Vec<FormulaId> {
        let mut seen = vec![false; root.index() + 1];
        let mut stack = vec![root];
        let mut out = Vec::new();
        while let Some(f) = stack.pop() {
            if seen[f.index()] {
                continue;
            }
            seen[f.index()] = true;
            out.push(f);
            self.node(f).for_each_child(|c| stack.push(c));
        }
        out.sort_unstable();
        out
    }

    /// The atoms that occur in `root`, in increasing ID order.
    pub fn atoms_of(&self, root: FormulaId) -> Vec<AtomId> {
        let mut atoms: Vec<AtomId> = self
            .subformulas(root)
            .into_iter()
            .filter_map(|f| match self.node(f) {
                Node::Atom(a) => Some(*a),
                _ => None,
            })
            .collect();
        atoms.sort_unstable();
        atoms
    }

    /// The number of nodes in the syntax DAG of `root`.
    pub fn size(&self, root: FormulaId) -> usize {
        self.subformulas(root).len()
    }

    /// Rewrites `root` bottom-up: `f` gets each node with its children already
    /// rewritten and returns the new formula. Runs without recursion.
    pub fn map_bottom_up(
        &mut self,
        root: FormulaId,
        mut f: impl FnMut(&mut Store, &Node, &[FormulaId]) -> FormulaId,
    ) -> FormulaId {
        let subs = self.subformulas(root);
        let mut out: FxHashMap<FormulaId, FormulaId> = FxHashMap::default();
        let mut kids = Vec::new();
        for s in subs {
            let node = self.node(s).clone();
            kids.clear();
            node.for_each_child(|c| kids.push(out[&c]));
            let r = f(self, &node, &kids);
            out.insert(s, r);
        }
        out[&root]
    }
}
