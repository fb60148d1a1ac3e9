//! A Büchi automaton on which the product's optimum is the team-run
//! optimum, for tasks whose generalized automaton has one state (such as
//! surveillance, `G F a & G F b & G !c`).
//!
//! The usual degeneralization counts the acceptance marks in a fixed order,
//! so a cycle that meets them in another order is charged for several
//! passes, and which order depends on the atoms' names. Here a state is the
//! set of marks collected since the last accepting visit (in any order),
//! and on every letter the automaton may also start collecting afresh with
//! that letter's marks. The language is the same (every accepting visit
//! still needs every mark since the previous restart), and every team
//! cycle whose letters carry all the marks closes in one pass from the
//! state holding its first letter's marks, which any prefix can reach: so
//! the cheapest product lasso is the cheapest team lasso, whatever the
//! names.
//!
//! Applies when every letter has an edge with the most marks (no letter
//! chooses between incomparable marks), so that one pass of a cycle can
//! collect whatever several passes could.

use ltlteam_automata::{Buchi, Edge, State, StateId, Tgba};
use ltlteam_ltl::{FormulaId, Node, Store};

/// Whether `f` has the shape whose generalized automaton has one state: a
/// conjunction of `G F p` and `G p`, `p` without temporal operators, with at
/// least one `G F p`. A cheap test before the generalized automaton is
/// built.
pub fn surveillance_shape(store: &Store, f: FormulaId) -> bool {
    let conjuncts: Vec<FormulaId> = match store.node(f) {
        Node::And(items) => items.to_vec(),
        _ => vec![f],
    };
    let propositional = |g: FormulaId| -> bool {
        let mut stack = vec![g];
        while let Some(h) = stack.pop() {
            match store.node(h) {
                Node::True | Node::False | Node::Atom(_) => {}
                Node::Not(x) => stack.push(*x),
                Node::And(xs) | Node::Or(xs) => stack.extend(xs.iter().copied()),
                Node::Implies(a, b) | Node::Equiv(a, b) | Node::Xor(a, b) => {
                    stack.push(*a);
                    stack.push(*b);
                }
                _ => return false,
            }
        }
        true
    };
    let mut recurrent = 0;
    for c in conjuncts {
        let Node::Globally(x) = store.node(c) else {
            return false;
        };
        match store.node(*x) {
            Node::Finally(p) if propositional(*p) => recurrent += 1,
            _ if propositional(*x) => {}
            _ => return false,
        }
    }
    recurrent > 0
}

/// The most acceptance marks the construction takes (2^6 states).
pub const MAX_MARKS: u32 = 6;

/// The automaton of the one-state generalized automaton `tgba`, or `None`
/// when the construction does not apply.
pub fn any_order(tgba: &Tgba) -> Option<Buchi> {
    if tgba.states.len() != 1 || tgba.initial != [0] || tgba.sets == 0 || tgba.sets > MAX_MARKS {
        return None;
    }
    let edges = &tgba.states[0];
    if edges.iter().any(|e| e.target != 0) {
        return None;
    }
    // Each letter has an edge with the most marks when any two edges that
    // share letters with incomparable marks have a third over all their
    // shared letters with both marks (then the edge of a letter with the
    // most marks holds all the others').
    for (i, a) in edges.iter().enumerate() {
        for b in &edges[i + 1..] {
            let comparable = a.marks & b.marks == a.marks || a.marks & b.marks == b.marks;
            let Some(shared) = a.label.and(b.label) else {
                continue;
            };
            let both = a.marks | b.marks;
            let covered = edges.iter().any(|c| {
                c.marks & both == both
                    && c.label.pos & shared.pos == c.label.pos
                    && c.label.neg & shared.neg == c.label.neg
            });
            if !comparable && !covered {
                return None;
            }
        }
    }
    let full = (1u64 << tgba.sets) - 1;
    let states = (0..=full)
        .map(|set| {
            // The accepting state (all marks) collects afresh.
            let base = if set == full { 0 } else { set };
            let mut out: Vec<Edge> = Vec::new();
            for e in edges {
                for target in [base | e.marks, e.marks] {
                    let edge = Edge {
                        label: e.label,
                        target: StateId(target as u32),
                    };
                    if !out.contains(&edge) {
                        out.push(edge);
                    }
                }
            }
            out.sort();
            State {
                accepting: set == full,
                edges: out,
            }
        })
        .collect();
    Some(Buchi {
        atoms: tgba.atoms.clone(),
        states,
        initial: StateId(0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use ltlteam_automata::Translator;
    use ltlteam_ltl::{parse, Store};

    fn tgba(task: &str) -> Tgba {
        let mut store = Store::new();
        let f = parse(&mut store, task).unwrap();
        Translator::new().translate_tgba(&store, f).unwrap()
    }

    #[test]
    fn surveillance_gets_one_state_a_set_of_marks() {
        let t = tgba("G F a & G F b & G F c & G !d");
        let ba = any_order(&t).expect("one state, comparable marks");
        assert_eq!(ba.states.len(), 8);
        assert_eq!(ba.states.iter().filter(|s| s.accepting).count(), 1);
        // The same language on lassos: the cycle must see a, b and c, never d.
        let letter = |names: &[&str]| {
            names.iter().fold(0u64, |l, n| {
                l | 1 << ba.atoms.iter().position(|a| a == n).unwrap()
            })
        };
        let (a, b, c, d) = (
            letter(&["a"]),
            letter(&["b"]),
            letter(&["c"]),
            letter(&["d"]),
        );
        let none = 0;
        for (cycle, accepted) in [
            (vec![a, b, c], true),
            (vec![c, none, b, a], true),
            (vec![a | b | c], true),
            (vec![a, b], false),
            (vec![a, b, c | d], false),
        ] {
            assert_eq!(ba.accepts_lasso(&[], &cycle), accepted, "{cycle:?}");
            assert_eq!(t.accepts_lasso(&[], &cycle), accepted, "{cycle:?}");
        }
    }

    #[test]
    fn the_shape_is_recognised() {
        let shape = |task: &str| {
            let mut store = Store::new();
            let f = parse(&mut store, task).unwrap();
            surveillance_shape(&store, f)
        };
        assert!(shape("G F a & G F (b | c) & G !(d & e)"));
        assert!(shape("G F a"));
        assert!(!shape("G !a"));
        assert!(!shape("F a & G F b"));
        assert!(!shape("G F a & G (b -> F c)"));
    }

    #[test]
    fn tasks_with_more_states_or_no_marks_keep_the_usual_construction() {
        let t = tgba("F a & G F b");
        assert!(t.states.len() > 1);
        assert!(any_order(&t).is_none());
        assert_eq!(tgba("G !a").sets, 0);
        assert!(any_order(&tgba("G !a")).is_none());
    }
}
