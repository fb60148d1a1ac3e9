//! A Spin never-claim writer, in the layout of ltl2ba's output.

use crate::buchi::Buchi;
use crate::hoa::label_text;

/// The automaton as a never claim. States are named like ltl2ba's:
/// `T0_init` (or `accept_init`), `T0_S<n>` and `accept_S<n>`.
pub fn to_never_claim(ba: &Buchi, comment: &str) -> String {
    let name = |i: usize| {
        let acc = ba.states[i].accepting;
        match (i == ba.initial.index(), acc) {
            (true, false) => "T0_init".to_owned(),
            (true, true) => "accept_init".to_owned(),
            (false, false) => format!("T0_S{i}"),
            (false, true) => format!("accept_S{i}"),
        }
    };
    let mut out = format!("never {{ /* {} */\n", comment.replace("*/", "* /"));
    let mut order: Vec<usize> = vec![ba.initial.index()];
    order.extend((0..ba.states.len()).filter(|&i| i != ba.initial.index()));
    for i in order {
        out.push_str(&format!("{}:\n", name(i)));
        let edges = &ba.states[i].edges;
        if edges.is_empty() {
            out.push_str("\tfalse;\n");
            continue;
        }
        out.push_str("\tif\n");
        for e in edges {
            let label = label_text(e.label, &ba.atoms, " && ", "!", "1", false);
            out.push_str(&format!(
                "\t:: ({label}) -> goto {}\n",
                name(e.target.index())
            ));
        }
        out.push_str("\tfi;\n");
    }
    out.push_str("}\n");
    out
}
