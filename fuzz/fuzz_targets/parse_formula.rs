//! Any text, read in either dialect: the parser answers with a formula or an
//! error, never a panic; a formula prints and parses back to itself, and
//! the printed (fully parenthesised) text reads the same in both dialects.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam_ltl::{parse, parse_with, Dialect, Store, Syntax};

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else { return };
    let dialect = if first & 1 == 0 { Dialect::Spot } else { Dialect::Ltl2ba };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let mut store = Store::new();
    match parse_with(&mut store, text, dialect) {
        Ok(f) => {
            for syntax in [Syntax::Spot, Syntax::Unicode] {
                let printed = store.print(f, syntax);
                let g = parse(&mut store, &printed).expect("printed formulas parse");
                assert_eq!(f, g, "{printed}");
                let h = parse_with(&mut store, &printed, Dialect::Ltl2ba)
                    .expect("printed formulas parse as LTL2BA reads them");
                assert_eq!(f, h, "{printed}");
            }
            let _ = store.simplify(f);
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
