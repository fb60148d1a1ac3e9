//! Prints, for every formula of the shared corpus, our size and LTL2BA's.
use ltlteam_automata::Translator;
use ltlteam_ltl::{parse, Store};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/formulas/oracle_sizes.tsv"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let (mut ours, mut l2, mut l3, mut spot, mut worse) = (0, 0, 0, 0, 0);
    for line in text.lines().skip(1) {
        let c: Vec<&str> = line.split('\t').collect();
        let mut store = Store::new();
        let f = parse(&mut store, c[2]).unwrap();
        let t = std::time::Instant::now();
        let ba = Translator::new().translate(&store, f).unwrap();
        let ms = t.elapsed().as_secs_f64() * 1e3;
        let n = ba.state_count();
        let l2s: Option<usize> = c[3].parse().ok();
        let all = c[3] != "timeout" && c[8] != "timeout" && c[12] != "timeout";
        if all {
            ours += n;
            l2 += l2s.unwrap();
            l3 += c[8].parse::<usize>().unwrap();
            spot += c[12].parse::<usize>().unwrap();
        }
        let flag = match l2s {
            Some(m) if n > m => {
                worse += 1;
                "WORSE"
            }
            _ => "",
        };
        if !flag.is_empty() || ms > 20.0 || std::env::args().any(|a| a == "-v") {
            println!(
                "{}\t{}\t{}\tours={n}\tl2={}\tl3={}\tspot={}\t{ms:.1}ms\t{flag}",
                c[0], c[1], c[2], c[3], c[8], c[12]
            );
        }
    }
    println!("total over all-finished: ours={ours} ltl2ba={l2} ltl3ba={l3} spot={spot}; worse than ltl2ba: {worse}");
}
