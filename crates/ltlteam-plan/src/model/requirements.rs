//! What the automaton still demands: for a state, the atoms that must be
//! made true at some later step on the way to acceptance, in groups that
//! must hold at one time.
//!
//! A path of the automaton demands the positive literals of its edges; an
//! edge's literals form one group (met by distinct robots) when their
//! regions are disjoint. Of all paths of a given shape only the minimal
//! demands matter (an antichain, see [`easier`]), and these depend on the
//! automaton alone, so they are computed once; the search then bounds the
//! cost of meeting a demand from a configuration ([`crate::bounds::heuristic`]).
//!
//! Three shapes are needed:
//! - a lasso from `q`: a path `q ->* c` and then a cycle `c ->+ c` that
//!   visits an accepting state ([`Requirements::lasso`]);
//! - the rest of a cycle that has not yet been accepting: `q ->+ c` through
//!   an accepting state ([`Requirements::cycle_open`]);
//! - the rest of a cycle that has: `q ->* c` ([`Requirements::cycle_closing`]).
//!
//! When the automaton is too large for this, every shape demands nothing,
//! which bounds nothing but stays sound.

use ltlteam_automata::Buchi;

/// A demand: groups of atoms (bitsets), each group to be true at one time.
/// When a group has several atoms, their regions are disjoint, so distinct
/// robots meet them. Normalized: sorted, no group inside another (such a
/// group is met wherever the larger one is).
pub type Demand = Vec<u64>;

/// Minimal demands under [`easier`], in a fixed order.
pub type Antichain = Vec<Demand>;

/// Whether meeting `b` always meets `a`: every group of `a` lies in some
/// group of `b`.
pub fn easier(a: &[u64], b: &[u64]) -> bool {
    a.iter().all(|&g| b.iter().any(|&h| g & !h == 0))
}

/// The demand of meeting both.
fn join(a: &[u64], b: &[u64]) -> Demand {
    let mut all: Vec<u64> = a.iter().chain(b).copied().filter(|&g| g != 0).collect();
    all.sort_unstable();
    all.dedup();
    let keep: Vec<u64> = all
        .iter()
        .copied()
        .filter(|&g| !all.iter().any(|&h| h != g && g & !h == 0))
        .collect();
    keep
}

/// A demand made of these groups, normalized.
pub fn normalized(groups: Vec<u64>) -> Demand {
    join(&groups, &[])
}

/// The demands of all atoms, merged into one group each (what a demand
/// asks for when its group structure is not used).
pub fn atoms_of(d: &[u64]) -> u64 {
    d.iter().fold(0, |a, &g| a | g)
}

/// Adds `d` unless an easier demand is there; drops harder ones. Returns
/// whether it was added.
fn insert(chain: &mut Antichain, d: Demand) -> bool {
    if chain.iter().any(|x| easier(x, &d)) {
        return false;
    }
    chain.retain(|x| !easier(&d, x));
    let at = chain.partition_point(|x| *x < d);
    chain.insert(at, d);
    true
}

/// Work allowed before the computation gives up (antichain insertions).
const BUDGET: usize = 2_000_000;

/// The demands of the edges: the positive literals as one group when their
/// regions are pairwise disjoint, else one group per literal.
fn edge_demands(ba: &Buchi, disjoint: &dyn Fn(u64) -> bool) -> Vec<Vec<Demand>> {
    ba.states
        .iter()
        .map(|s| {
            s.edges
                .iter()
                .map(|e| {
                    let pos = e.label.pos;
                    if pos.count_ones() <= 1 || disjoint(pos) {
                        join(&[pos], &[])
                    } else {
                        let singles: Vec<u64> = (0..64)
                            .filter(|&p| pos >> p & 1 == 1)
                            .map(|p| 1 << p)
                            .collect();
                        join(&singles, &[])
                    }
                })
                .collect()
        })
        .collect()
}

/// What a step from one edge to the next demands beside the edges' own
/// groups: for each pair of an atom of the first edge and one of the next
/// that no robot can make true one after the other (`apart`), a group of
/// the two (distinct robots). Indexed by the edges' global numbers.
struct Steps {
    /// Global number of state `q`'s first edge.
    first: Vec<usize>,
    /// `pairs[e1][k]`: what going on from edge `e1` by the `k`-th edge of
    /// its target demands.
    pairs: Vec<Vec<Demand>>,
}

impl Steps {
    /// `None` when no step demands anything.
    fn new(ba: &Buchi, apart: &dyn Fn(usize, usize) -> bool) -> Option<Steps> {
        let mut first = Vec::with_capacity(ba.states.len());
        let mut count = 0;
        for s in &ba.states {
            first.push(count);
            count += s.edges.len();
        }
        let atoms = |pos: u64| (0..64).filter(move |&p| pos >> p & 1 == 1);
        // Each pair of demanded atoms asked once.
        let demanded = ba
            .states
            .iter()
            .flat_map(|s| s.edges.iter().map(|e| e.label.pos))
            .fold(0u64, |a, b| a | b);
        let mut far = vec![false; 64 * 64];
        for p in atoms(demanded) {
            for q in atoms(demanded) {
                far[p * 64 + q] = p != q && apart(p, q);
            }
        }
        let mut pairs = Vec::with_capacity(count);
        let mut any = false;
        for s in &ba.states {
            for e in &s.edges {
                let next = &ba.states[e.target.index()].edges;
                let row: Vec<Demand> = next
                    .iter()
                    .map(|e2| {
                        let mut groups = Vec::new();
                        for p in atoms(e.label.pos) {
                            for q in atoms(e2.label.pos) {
                                if far[p * 64 + q] {
                                    groups.push(1u64 << p | 1 << q);
                                }
                            }
                        }
                        any |= !groups.is_empty();
                        join(&groups, &[])
                    })
                    .collect();
                pairs.push(row);
            }
        }
        any.then_some(Steps { first, pairs })
    }
}

/// Paths from one source: for every (state, seen accepting), the minimal
/// demands of paths that reach it. With `steps`, a path also demands what
/// each step from one of its edges to the next does ([`Steps`]), the first
/// from the edge `last` (global number) that entered the source, if given.
fn reach(
    ba: &Buchi,
    edges: &[Vec<Demand>],
    source: usize,
    seen0: bool,
    steps: Option<(&Steps, Option<usize>)>,
    budget: &mut usize,
) -> Option<Vec<Antichain>> {
    let n = ba.states.len();
    let no_steps = Steps {
        first: Vec::new(),
        pairs: Vec::new(),
    };
    let (steps, last0, with_steps) = match steps {
        Some((s, l)) => (s, l, true),
        None => (&no_steps, None, false),
    };
    // Keyed by (where the path is, seen accepting): where is the source,
    // or the edge that entered the state when the steps are kept (what the
    // next step demands depends on it), or the state.
    let places = if with_steps { steps.pairs.len() } else { n };
    let at_source = places;
    let key = |place: usize, seen: bool| 2 * place + usize::from(seen);
    let mut keyed: Vec<Antichain> = vec![Vec::new(); 2 * (places + 1)];
    // (state, the edge that entered it, place, seen, demand)
    let mut work = vec![(source, last0, at_source, seen0, Vec::new())];
    keyed[key(at_source, seen0)].push(Vec::new());
    while let Some((q, last, place, seen, m)) = work.pop() {
        // A demand dropped since it was queued is dominated: skip it.
        if !keyed[key(place, seen)].contains(&m) {
            continue;
        }
        for (k, (e, d)) in ba.states[q].edges.iter().zip(&edges[q]).enumerate() {
            let t = e.target.index();
            let s = seen || ba.states[t].accepting;
            let mut m2 = join(&m, d);
            let id = if with_steps { steps.first[q] + k } else { 0 };
            if let (true, Some(l)) = (with_steps, last) {
                m2 = join(&m2, &steps.pairs[l][k]);
            }
            *budget = budget.checked_sub(1 + m2.len())?;
            let to = if with_steps { id } else { t };
            if insert(&mut keyed[key(to, s)], m2.clone()) {
                work.push((t, with_steps.then_some(id), to, s, m2));
            }
        }
    }
    // Back to (state, seen).
    let mut sets: Vec<Antichain> = vec![Vec::new(); 2 * n];
    let mut into = |q: usize, place: usize| {
        for seen in [false, true] {
            for m in &keyed[key(place, seen)] {
                insert(&mut sets[2 * q + usize::from(seen)], m.clone());
            }
        }
    };
    into(source, at_source);
    if with_steps {
        for (q, st) in ba.states.iter().enumerate() {
            for (k, e) in st.edges.iter().enumerate() {
                into(e.target.index(), steps.first[q] + k);
            }
        }
    } else {
        for t in 0..n {
            into(t, t);
        }
    }
    Some(sets)
}

fn minimal<'a>(sets: impl IntoIterator<Item = &'a Demand>) -> Antichain {
    let mut chain = Vec::new();
    for m in sets {
        insert(&mut chain, m.clone());
    }
    chain
}

/// Adds a lasso's demand (all of it, and the atoms of its cycle) unless one
/// easier with the same cycle atoms is there; drops harder ones.
fn insert_lasso(chain: &mut Vec<(Demand, u64)>, d: Demand, cycle: u64) {
    if chain.iter().any(|(x, c)| *c == cycle && easier(x, &d)) {
        return;
    }
    chain.retain(|(x, c)| !(*c == cycle && easier(&d, x)));
    let item = (d, cycle);
    let at = chain.partition_point(|x| *x < item);
    chain.insert(at, item);
}

/// What an automaton too large for the tables demands: nothing.
static NO_DEMAND: [Demand; 1] = [Vec::new()];
static NO_LASSO_DEMAND: [(Demand, u64); 1] = [(Vec::new(), 0)];

/// The demands of an automaton.
pub struct Requirements {
    states: usize,
    lasso: Vec<Vec<(Demand, u64)>>,
    cycle_open: Vec<Antichain>,
    cycle_closing: Vec<Antichain>,
    /// Whether the demands were computed (rather than all taken as empty).
    pub exact: bool,
}

impl Requirements {
    /// The demands of `ba`; `disjoint(atoms)` says whether the regions of
    /// these atoms are pairwise disjoint.
    pub fn new(ba: &Buchi, disjoint: &dyn Fn(u64) -> bool) -> Requirements {
        Self::with_steps(ba, disjoint, &|_, _| false)
    }

    /// [`Requirements::new`], where `apart(p, q)` says that no robot in a
    /// region of atom `p` at one instant can be in one of atom `q` at the
    /// next: a path whose edge demands `p` and whose next edge demands `q`
    /// demands distinct robots for them (for `F (a & X b)` with `a` and
    /// `b` two moves apart, one robot cannot make both true). Where the
    /// steps make the tables too large, they are left out.
    pub fn with_steps(
        ba: &Buchi,
        disjoint: &dyn Fn(u64) -> bool,
        apart: &dyn Fn(usize, usize) -> bool,
    ) -> Requirements {
        let n = ba.states.len();
        let steps = if n <= 256 {
            Steps::new(ba, apart)
        } else {
            None
        };
        // Too large: every shape demands nothing, with no table at all (a
        // table per pair of states would grow with the square).
        let computed = match &steps {
            Some(st) => Self::compute(ba, disjoint, Some(st)),
            None => None,
        };
        computed
            .or_else(|| Self::compute(ba, disjoint, None))
            .unwrap_or(Requirements {
                states: n,
                lasso: Vec::new(),
                cycle_open: Vec::new(),
                cycle_closing: Vec::new(),
                exact: false,
            })
    }

    fn compute(
        ba: &Buchi,
        disjoint: &dyn Fn(u64) -> bool,
        steps: Option<&Steps>,
    ) -> Option<Requirements> {
        let n = ba.states.len();
        if n > 256 {
            return None;
        }
        let edges = edge_demands(ba, disjoint);
        let mut budget = BUDGET;
        // plain[q][c]: paths q ->* c (zero edges allowed).
        let mut plain = Vec::with_capacity(n);
        // from_seen[d][c]: paths d ->* c visiting an accepting state,
        // counting d itself.
        let mut from_seen = Vec::with_capacity(n);
        for q in 0..n {
            let r = reach(
                ba,
                &edges,
                q,
                ba.states[q].accepting,
                steps.map(|s| (s, None)),
                &mut budget,
            )?;
            let closing: Vec<Antichain> = (0..n)
                .map(|c| minimal(r[2 * c].iter().chain(&r[2 * c + 1])))
                .collect();
            let seen: Vec<Antichain> = (0..n).map(|c| r[2 * c + 1].clone()).collect();
            plain.push(closing);
            from_seen.push(seen);
        }
        // cycle_open[q][c]: an edge q -> d, then d ->* c seen accepting
        // (with the steps, from d entered by that edge).
        let mut cycle_open = vec![Vec::new(); n * n];
        for q in 0..n {
            for (k, (e, ed)) in ba.states[q].edges.iter().zip(&edges[q]).enumerate() {
                let d = e.target.index();
                let entered = match steps {
                    Some(st) => Some(reach(
                        ba,
                        &edges,
                        d,
                        ba.states[d].accepting,
                        Some((st, Some(st.first[q] + k))),
                        &mut budget,
                    )?),
                    None => None,
                };
                for c in 0..n {
                    let after: &[Demand] = match &entered {
                        Some(r) => &r[2 * c + 1],
                        None => &from_seen[d][c],
                    };
                    for m in after {
                        budget = budget.checked_sub(1 + m.len())?;
                        insert(&mut cycle_open[q * n + c], join(m, ed));
                    }
                }
            }
        }
        let mut lasso = vec![Vec::new(); n];
        for q in 0..n {
            for c in 0..n {
                for s in &plain[q][c] {
                    for l in &cycle_open[c * n + c] {
                        budget = budget.checked_sub(1 + s.len() + l.len())?;
                        insert_lasso(&mut lasso[q], join(s, l), atoms_of(l));
                    }
                }
            }
        }
        let cycle_closing = plain.into_iter().flatten().collect();
        Some(Requirements {
            states: n,
            lasso,
            cycle_open,
            cycle_closing,
            exact: true,
        })
    }

    /// Demands of a lasso from `q`, each with the atoms its cycle demands;
    /// empty when no lasso is accepting.
    pub fn lasso(&self, q: u32) -> &[(Demand, u64)] {
        if !self.exact {
            return &NO_LASSO_DEMAND;
        }
        &self.lasso[q as usize]
    }

    /// Demands of a path `q ->+ c` through an accepting state.
    pub fn cycle_open(&self, q: u32, c: u32) -> &[Demand] {
        if !self.exact {
            return &NO_DEMAND;
        }
        &self.cycle_open[q as usize * self.states + c as usize]
    }

    /// Demands of a path `q ->* c`.
    pub fn cycle_closing(&self, q: u32, c: u32) -> &[Demand] {
        if !self.exact {
            return &NO_DEMAND;
        }
        &self.cycle_closing[q as usize * self.states + c as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_automata::Translator;
    use ltlteam_ltl::Store;

    fn automaton(text: &str) -> Buchi {
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, text).unwrap();
        Translator::new().translate(&store, f).unwrap()
    }

    fn bit(ba: &Buchi, atom: &str) -> u64 {
        1 << ba.atoms.iter().position(|a| a == atom).unwrap()
    }

    fn all_disjoint(_: u64) -> bool {
        true
    }

    #[test]
    fn antichains_keep_only_minimal_demands() {
        let mut c = Vec::new();
        assert!(insert(&mut c, vec![0b110]));
        assert!(insert(&mut c, vec![0b001, 0b010]));
        assert!(!insert(&mut c, vec![0b111]));
        // Two groups that one group contains are easier than it.
        assert!(insert(&mut c, vec![0b010]));
        assert_eq!(c, vec![vec![0b010]]);
        assert!(easier(&[0b01, 0b10], &[0b11]));
        assert!(!easier(&[0b11], &[0b01, 0b10]));
        assert_eq!(join(&[0b01], &[0b11, 0b100]), vec![0b11, 0b100]);
    }

    #[test]
    fn simultaneous_goals_stay_together() {
        let ba = automaton("G F (a & b) & G F c");
        let r = Requirements::new(&ba, &all_disjoint);
        let ab = bit(&ba, "a") | bit(&ba, "b");
        let mut want = vec![ab, bit(&ba, "c")];
        want.sort();
        assert_eq!(
            r.lasso(ba.initial.0),
            &[(want, atoms_of(&[ab, bit(&ba, "c")]))]
        );
        // Regions that overlap ask for no distinct robots.
        let r = Requirements::new(&ba, &|_| false);
        let mut want = vec![bit(&ba, "a"), bit(&ba, "b"), bit(&ba, "c")];
        want.sort();
        let cycle = atoms_of(&want);
        assert_eq!(r.lasso(ba.initial.0), &[(want, cycle)]);
    }

    #[test]
    fn atoms_demanded_one_step_apart_ask_for_two_robots_when_no_move_joins_them() {
        let ba = automaton("F (a & X b) & G F c");
        let (a, b, c) = (bit(&ba, "a"), bit(&ba, "b"), bit(&ba, "c"));
        let lassos = |r: &Requirements| -> Vec<Demand> {
            r.lasso(ba.initial.0)
                .iter()
                .map(|(d, _)| d.clone())
                .collect()
        };
        // `a` and `b` next to each other: one robot may step from one to
        // the other.
        let near = Requirements::with_steps(&ba, &all_disjoint, &|_, _| false);
        assert!(
            lassos(&near).iter().all(|d| !d.contains(&(a | b))),
            "{:?}",
            lassos(&near)
        );
        // Apart: every lasso through `a` then `b` asks for distinct robots.
        let ia = a.trailing_zeros() as usize;
        let ib = b.trailing_zeros() as usize;
        let apart = |p: usize, q: usize| (p, q) == (ia, ib) || (p, q) == (ib, ia);
        let far = Requirements::with_steps(&ba, &all_disjoint, &apart);
        assert!(far.exact);
        let demands = lassos(&far);
        assert!(!demands.is_empty());
        for d in &demands {
            assert!(d.contains(&(a | b)), "{d:?}");
            assert!(atoms_of(d) & c != 0, "{d:?}");
        }
    }

    #[test]
    fn surveillance_demands_every_region_in_a_lasso() {
        let ba = automaton("G F a & G F b & G F c");
        let r = Requirements::new(&ba, &all_disjoint);
        assert!(r.exact);
        let mut all = vec![bit(&ba, "a"), bit(&ba, "b"), bit(&ba, "c")];
        all.sort();
        let cycle = atoms_of(&all);
        assert_eq!(r.lasso(ba.initial.0), &[(all, cycle)]);
    }

    #[test]
    fn a_sequence_demands_its_goals() {
        let ba = automaton("F (a & F (b & F c))");
        let r = Requirements::new(&ba, &all_disjoint);
        let mut all = vec![bit(&ba, "a"), bit(&ba, "b"), bit(&ba, "c")];
        all.sort();
        // Nothing is demanded again once the sequence is done.
        assert_eq!(r.lasso(ba.initial.0), &[(all, 0)]);
    }

    #[test]
    fn an_unsatisfiable_task_has_no_lasso() {
        let ba = automaton("G a & F !a");
        let r = Requirements::new(&ba, &all_disjoint);
        assert!(ba.states.is_empty() || r.lasso(ba.initial.0).is_empty());
    }

    #[test]
    fn disjunctions_give_alternatives() {
        let ba = automaton("F a | F b");
        let r = Requirements::new(&ba, &all_disjoint);
        let mut expected = [(vec![bit(&ba, "a")], 0), (vec![bit(&ba, "b")], 0)];
        expected.sort();
        assert_eq!(r.lasso(ba.initial.0), &expected[..]);
    }
}
