//! Sizes against Spot's `ltl2tgba -B` on the shared corpus (the 420
//! formulas every oracle finishes) and on random1000.tsv: totals, how many
//! formulas are larger and smaller, the slowest formula, and (with `-v`)
//! every formula that differs. `--no-containment` turns off the
//! containment checks; `--tgba` counts the transition-based generalized
//! automata instead (Spot's figures stay those of `ltl2tgba -B`).
use ltlteam_automata::Translator;
use ltlteam_ltl::{parse, Store};

fn read(name: &str) -> String {
    let path = format!(
        "{}/../../testdata/formulas/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap()
}

fn main() {
    let verbose = std::env::args().any(|a| a == "-v");
    let containment = !std::env::args().any(|a| a == "--no-containment");
    let tgba = std::env::args().any(|a| a == "--tgba");
    let oracle = read("oracle_sizes.tsv");
    let random = read("random1000.tsv");
    let corpus: Vec<(String, usize)> = oracle
        .lines()
        .skip(1)
        .filter_map(|line| {
            let c: Vec<&str> = line.split('\t').collect();
            (c[3] != "timeout" && c[8] != "timeout" && c[12] != "timeout")
                .then(|| (c[2].to_owned(), c[12].parse().unwrap()))
        })
        .collect();
    let random: Vec<(String, usize)> = random
        .lines()
        .skip(1)
        .map(|line| {
            let (f, n) = line.split_once('\t').unwrap();
            (f.to_owned(), n.parse().unwrap())
        })
        .collect();
    let translator = Translator::new().containment_checks(containment);
    for (name, set) in [("corpus", corpus), ("random1000", random)] {
        let (mut ours, mut spot, mut larger, mut smaller) = (0, 0, 0, 0);
        let mut slowest = (0.0f64, String::new());
        let clock = std::time::Instant::now();
        for (text, s) in &set {
            let mut store = Store::new();
            let f = parse(&mut store, text).unwrap();
            let t = std::time::Instant::now();
            let n = if tgba {
                translator.translate_tgba(&store, f).unwrap().state_count()
            } else {
                translator.translate(&store, f).unwrap().state_count()
            };
            let ms = t.elapsed().as_secs_f64() * 1e3;
            if ms > slowest.0 {
                slowest = (ms, text.clone());
            }
            ours += n;
            spot += s;
            if n > *s {
                larger += 1;
            } else if n < *s {
                smaller += 1;
            }
            if verbose && n != *s {
                println!("{name}\t{n}\t{s}\t{text}");
            }
        }
        println!(
            "{name}: {} formulas, ours {ours}, Spot {spot}; larger {larger}, smaller {smaller}; {:.0} ms in all, slowest {:.1} ms: {}",
            set.len(),
            clock.elapsed().as_secs_f64() * 1e3,
            slowest.0,
            slowest.1
        );
    }
}
