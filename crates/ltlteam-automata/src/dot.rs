//! A Graphviz DOT writer.

use crate::buchi::Buchi;
use crate::hoa::label_text;

/// The automaton in DOT: accepting states are double circles, the initial
/// state has an arrow from nowhere.
pub fn to_dot(ba: &Buchi) -> String {
    let mut out = String::from(
        "digraph buchi {\n  rankdir=LR;\n  node [shape=circle];\n  init [shape=point];\n",
    );
    for (i, s) in ba.states.iter().enumerate() {
        let shape = if s.accepting {
            "doublecircle"
        } else {
            "circle"
        };
        out.push_str(&format!("  {i} [shape={shape}];\n"));
    }
    out.push_str(&format!("  init -> {};\n", ba.initial.0));
    for (i, s) in ba.states.iter().enumerate() {
        for e in &s.edges {
            let label = label_text(e.label, &ba.atoms, " & ", "!", "true", true)
                .replace('\\', "\\\\")
                .replace('"', "\\\"");
            out.push_str(&format!("  {i} -> {} [label=\"{label}\"];\n", e.target.0));
        }
    }
    out.push_str("}\n");
    out
}
