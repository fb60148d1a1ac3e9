//! Any text: the HOA reader answers with an automaton or an error, never a
//! panic; an automaton it reads writes and reads back.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam_automata::hoa::{parse_hoa, to_hoa};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(ba) = parse_hoa(text) {
        let again = parse_hoa(&to_hoa(&ba, "fuzz")).expect("written HOA reads back");
        assert_eq!(again.atoms, ba.atoms);
        let _ = ba.is_empty();
    }
});
