//! Translates one formula and prints the automaton (a debugging aid).
use ltlteam_automata::Translator;
use ltlteam_ltl::{parse, Store};

fn main() {
    let text = std::env::args().nth(1).expect("a formula");
    let reduce = !std::env::args().any(|a| a == "--no-reduce");
    let mut store = Store::new();
    let f = parse(&mut store, &text).unwrap();
    let s = store.simplify(f);
    eprintln!("simplified: {}", store.to_spot(s));
    let ba = Translator::new()
        .reduce_automaton(reduce)
        .translate(&mut store, f)
        .unwrap();
    eprintln!("{} states, {} edges", ba.state_count(), ba.edge_count());
    for (i, st) in ba.states.iter().enumerate() {
        eprintln!(
            "{i}{}: {:?}",
            if st.accepting { " acc" } else { "" },
            st.edges
                .iter()
                .map(|e| (e.label.pos, e.label.neg, e.target.0))
                .collect::<Vec<_>>()
        );
    }
}
