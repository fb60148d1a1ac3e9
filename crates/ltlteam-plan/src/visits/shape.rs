//! The shape of a task read off its conjunction, once: what it asks to
//! visit forever (`G F a`), reach once (`F a`), hold for good (`F G a`),
//! never enter (`G !a`), take at one instant again and again (meetings,
//! `G F (a & b)`), reach in order (`F (a & F b)`) and answer
//! (`G (x -> F y)`). The strategy reads it to choose the route.

use crate::model::atoms::{self, Atom};
use ltlteam_env::Mission;
use ltlteam_ltl::{FormulaId, Node, Store};

/// What a task of visits asks: atoms to make true again and again, atoms
/// to make true once, and atoms that must never hold.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Visits {
    /// Distinct atoms in the task.
    pub atoms: usize,
    /// Distinct atoms once goals held together are taken as one
    /// ([`crate::model::relabel`]: what an automaton would be built over).
    pub relabelled_atoms: usize,
    /// `G F a`.
    pub forever: Vec<Atom>,
    /// `F a`.
    pub once: Vec<Atom>,
    /// `F G a`, each needing a robot of its own for good.
    pub held: Vec<Atom>,
    /// The names of the atoms of `forever`, `once` and `held`, as the task
    /// writes them (a disjunction's parts joined by `|`).
    pub names: [Vec<String>; 3],
    /// `G !a`.
    pub never: Vec<Atom>,
    /// `G F (a & b & …)`: regions to be taken at one instant, again and
    /// again (planned in rounds, `meetings.rs`).
    pub meetings: Vec<Vec<Atom>>,
    /// The names of the meetings as the task writes them.
    pub meeting_names: Vec<String>,
    /// `G (x -> F y)`: the `y`s (a plan that visits them again and again
    /// holds these, whatever `x`), and their names.
    pub responses: Vec<Atom>,
    /// The names of the responses' `y`s.
    pub response_names: Vec<String>,
    /// The responses' triggers `x`, each when it is a place (an atom or a
    /// disjunction of atoms about the same robots): a plan that never
    /// makes them true holds the responses too.
    pub triggers: Vec<Option<Atom>>,
    /// `F (a & F (b & F c))`: places to reach once, in order (planned in
    /// rounds, `meetings.rs`).
    pub chains: Vec<Vec<Atom>>,
    /// The names of the chains ("a, then b").
    pub chain_names: Vec<String>,
}

/// The task of `mission` as visits, when it is a conjunction of `G F a`,
/// `F a` and `G !a` (also `G (!a & !b)`, `G !(a | b)` and `F G F a`),
/// each `a` an atom or a disjunction of atoms about the same robots, none
/// a count; `None` for any other task.
///
/// With `lasso: accepting` the objective is the automaton's cut, which
/// tours know nothing of: `None` then too.
pub fn shape(mission: &Mission) -> Option<Visits> {
    if mission.objective.lasso != ltlteam_env::LassoMode::Free {
        return None;
    }
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).ok()?;
    let merged = crate::model::task::merge_holds(&mut store, f);
    let relabelled = crate::model::relabel::relabel(&mut store, merged);
    let mut v = Visits {
        atoms: crate::model::relabel::atom_count(&store, f),
        relabelled_atoms: crate::model::relabel::atom_count(&store, relabelled),
        ..Visits::default()
    };
    part(mission, &store, f, &mut v)?;
    let any = !v.forever.is_empty() || !v.once.is_empty() || !v.held.is_empty();
    let more = !v.meetings.is_empty() || !v.responses.is_empty() || !v.chains.is_empty();
    (any || more).then_some(v)
}

fn part(mission: &Mission, store: &Store, f: FormulaId, v: &mut Visits) -> Option<()> {
    match store.node(f) {
        Node::True => Some(()),
        Node::And(parts) => parts.iter().try_for_each(|&p| part(mission, store, p, v)),
        Node::Globally(g) => always(mission, store, *g, v),
        Node::Finally(g) => match store.node(*g) {
            Node::Globally(h) => match store.node(*h) {
                Node::Finally(x) => v.again(mission, store, *x),
                // Goals held together: each part a robot's for good.
                Node::And(parts) => parts.iter().try_for_each(|&x| {
                    let Node::Atom(a) = store.node(x) else {
                        return None;
                    };
                    let name = store.atom_name(*a);
                    v.visit((plain(mission, name)?, name.to_owned()), Kind::Held)
                }),
                Node::Atom(a) => {
                    let name = store.atom_name(*a);
                    v.visit((plain(mission, name)?, name.to_owned()), Kind::Held)
                }
                _ => None,
            },
            _ => {
                let (mut atoms, mut names) = chain(mission, store, *g)?;
                if atoms.len() == 1 {
                    v.visit((atoms.remove(0), names.remove(0)), Kind::Once)
                } else {
                    v.chains.push(atoms);
                    v.chain_names.push(names.join(", then "));
                    Some(())
                }
            }
        },
        _ => None,
    }
}

fn always(mission: &Mission, store: &Store, g: FormulaId, v: &mut Visits) -> Option<()> {
    match store.node(g) {
        Node::True => Some(()),
        Node::And(parts) => parts.iter().try_for_each(|&p| always(mission, store, p, v)),
        Node::Globally(h) => always(mission, store, *h, v),
        Node::Finally(h) => v.again(mission, store, *h),
        // A response: `x -> F y`, or as `!x | F y`.
        Node::Implies(x, y) => v.response(mission, store, *x, *y),
        Node::Or(parts) if parts.len() == 2 && matches!(store.node(parts[0]), Node::Not(_)) => {
            let Node::Not(x) = store.node(parts[0]) else {
                return None;
            };
            v.response(mission, store, *x, parts[1])
        }
        Node::Not(h) => {
            let parts: Vec<FormulaId> = match store.node(*h) {
                Node::Or(parts) => parts.to_vec(),
                _ => vec![*h],
            };
            for p in parts {
                let Node::Atom(a) = store.node(p) else {
                    return None;
                };
                let atom = plain(mission, store.atom_name(*a))?;
                v.never.push(atom);
            }
            Some(())
        }
        _ => None,
    }
}

/// The operand of an `F`: a place, or `p & F q` with `p` a place and `q`
/// such an operand again (a chain of places to reach in order); the
/// places and their names.
fn chain(mission: &Mission, store: &Store, f: FormulaId) -> Option<(Vec<Atom>, Vec<String>)> {
    let Node::And(parts) = store.node(f) else {
        let (atom, name) = place(mission, store, f)?;
        return Some((vec![atom], vec![name]));
    };
    let [a, b] = parts[..] else {
        return None;
    };
    let (here, rest) = match (store.node(a), store.node(b)) {
        (_, Node::Finally(r)) => (a, *r),
        (Node::Finally(r), _) => (b, *r),
        _ => return None,
    };
    let (atom, name) = place(mission, store, here)?;
    let (mut atoms, mut names) = chain(mission, store, rest)?;
    atoms.insert(0, atom);
    names.insert(0, name);
    Some((atoms, names))
}

/// A plain atom of one robot's presence (no count, no compound).
fn plain(mission: &Mission, name: &str) -> Option<Atom> {
    let atom = atoms::resolve(mission, name).ok()?;
    (atom.at_least == 1 && !atom.is_compound()).then_some(atom)
}

impl Visits {
    /// A response `G (x -> F y)`: the trigger `x` and the `F y`.
    fn response(
        &mut self,
        mission: &Mission,
        store: &Store,
        x: FormulaId,
        f: FormulaId,
    ) -> Option<()> {
        let Node::Finally(y) = store.node(f) else {
            return None;
        };
        let (atom, name) = place(mission, store, *y)?;
        self.responses.push(atom);
        self.response_names.push(name);
        self.triggers.push(place(mission, store, x).map(|(a, _)| a));
        Some(())
    }

    /// `G F x`: a visit, or a meeting when `x` is a conjunction of atoms.
    fn again(&mut self, mission: &Mission, store: &Store, x: FormulaId) -> Option<()> {
        let Node::And(parts) = store.node(x) else {
            return self.visit(place(mission, store, x)?, Kind::Forever);
        };
        let mut atoms = Vec::new();
        let mut names = Vec::new();
        for &p in parts.iter() {
            let Node::Atom(a) = store.node(p) else {
                return None;
            };
            let name = store.atom_name(*a);
            atoms.push(plain(mission, name)?);
            names.push(name.to_owned());
        }
        self.meetings.push(atoms);
        self.meeting_names.push(names.join(" & "));
        Some(())
    }

    fn visit(&mut self, (atom, name): (Atom, String), kind: Kind) -> Option<()> {
        let list = match kind {
            Kind::Forever => &mut self.forever,
            Kind::Once => &mut self.once,
            Kind::Held => &mut self.held,
        };
        list.push(atom);
        self.names[kind as usize].push(name);
        Some(())
    }
}

/// An atom, or a disjunction of atoms about the same robots (one atom over
/// all their regions), with its name.
fn place(mission: &Mission, store: &Store, f: FormulaId) -> Option<(Atom, String)> {
    let parts: Vec<FormulaId> = match store.node(f) {
        Node::Or(parts) => parts.to_vec(),
        _ => vec![f],
    };
    let mut out: Option<Atom> = None;
    let mut names = Vec::new();
    for p in parts {
        let Node::Atom(a) = store.node(p) else {
            return None;
        };
        names.push(store.atom_name(*a).to_owned());
        let atom = plain(mission, store.atom_name(*a))?;
        match &mut out {
            None => out = Some(atom),
            Some(o) if o.who == atom.who => {
                o.regions.extend(atom.regions);
                o.regions.sort_unstable();
                o.regions.dedup();
            }
            Some(_) => return None,
        }
    }
    Some((out?, names.join(" | ")))
}

/// How an item is visited.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// Again and again (`G F`).
    Forever = 0,
    /// Once (`F`).
    Once = 1,
    /// For good from some instant on (`F G`), by a robot of its own.
    Held = 2,
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::six as mission;

    #[test]
    fn shapes_of_visits() {
        let m = mission("G F c & F (d | e) & G !b & G (!a & !f)");
        let v = shape(&m).expect("visits");
        assert_eq!(v.forever.len(), 1);
        assert_eq!(v.once.len(), 1);
        assert_eq!(v.once[0].regions.len(), 2);
        assert_eq!(v.never.len(), 3);
        let held = shape(&mission("G F c & F G (d & R1@e)")).expect("visits");
        assert_eq!((held.forever.len(), held.held.len()), (1, 2));
        assert!(shape(&mission("G F c & F G d>=2")).is_none());
        assert!(shape(&mission("G F c & F G (d | e)")).is_none());
        assert!(shape(&mission("G F c & G (b -> F d)")).is_some());
        let met = shape(&mission("G F (c & d) & G F (d & R1@e)")).expect("meetings");
        assert_eq!(met.meetings.len(), 2);
        assert_eq!(met.meeting_names, ["c & d", "d & R1@e"]);
        assert!(shape(&mission("G F (c & (d | e))")).is_none());
        let answers = shape(&mission("G (c -> F d) & G (b -> F (e | f)) & G F a")).unwrap();
        assert_eq!(answers.response_names, ["d", "e | f"]);
        assert!(shape(&mission("G (c -> X d)")).is_none());
        let steps = shape(&mission("F (c & F (d & F e)) & F (a | b)")).unwrap();
        assert_eq!(steps.chain_names, ["c, then d, then e"]);
        assert_eq!(steps.once.len(), 1);
        assert!(shape(&mission("F (c & d)")).is_none());
        assert!(shape(&mission("G !b")).is_none());
        assert!(shape(&mission("G F (R1@c | d)")).is_none());
    }
}
