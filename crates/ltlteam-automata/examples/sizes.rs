//! Sizes over the shared corpus. `--golden` prints the golden table
//! (testdata/golden_sizes.tsv); otherwise it prints the formulas where we
//! are larger than LTL2BA and the totals against the oracles (`-v`: all).
use ltlteam_automata::Translator;
use ltlteam_ltl::{parse, Store};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/formulas/oracle_sizes.tsv"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let golden = std::env::args().any(|a| a == "--golden");
    let verbose = std::env::args().any(|a| a == "-v");
    if golden {
        println!("set\tid\tstates\ttransitions");
    }
    let (mut ours, mut l2, mut l3, mut spot, mut worse) = (0, 0, 0, 0, 0);
    for line in text.lines().skip(1) {
        let c: Vec<&str> = line.split('\t').collect();
        let mut store = Store::new();
        let f = parse(&mut store, c[2]).unwrap();
        let t = std::time::Instant::now();
        let ba = Translator::new().translate(&store, f).unwrap();
        let ms = t.elapsed().as_secs_f64() * 1e3;
        let n = ba.state_count();
        if golden {
            println!("{}\t{}\t{}\t{}", c[0], c[1], n, ba.edge_count());
            continue;
        }
        let l2s: Option<usize> = c[3].parse().ok();
        if c[3] != "timeout" && c[8] != "timeout" && c[12] != "timeout" {
            ours += n;
            l2 += l2s.unwrap();
            l3 += c[8].parse::<usize>().unwrap();
            spot += c[12].parse::<usize>().unwrap();
        }
        let flag = match l2s {
            Some(m) if n > m => {
                worse += 1;
                "LARGER"
            }
            _ => "",
        };
        if !flag.is_empty() || verbose {
            println!(
                "{}\t{}\t{}\tours={n}\tltl2ba={}\tltl3ba={}\tspot={}\t{ms:.1}ms\t{flag}",
                c[0], c[1], c[2], c[3], c[8], c[12]
            );
        }
    }
    if !golden {
        println!("total over the 420 formulas all oracles finish: ours={ours} ltl2ba={l2} ltl3ba={l3} spot={spot}; larger than ltl2ba: {worse}");
    }
}
