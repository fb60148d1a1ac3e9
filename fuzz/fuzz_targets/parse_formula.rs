//! Any text: the parser answers with a formula or an error, never a panic;
//! a formula prints and parses back to itself.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam_ltl::{parse, Store, Syntax};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut store = Store::new();
    if let Ok(f) = parse(&mut store, text) {
        for syntax in [Syntax::Spot, Syntax::Unicode] {
            let printed = store.print(f, syntax);
            let g = parse(&mut store, &printed).expect("printed formulas parse");
            assert_eq!(f, g, "{printed}");
        }
        let _ = store.simplify(f);
    } else if let Err(e) = parse(&mut store, text) {
        let _ = e.to_string();
    }
});
