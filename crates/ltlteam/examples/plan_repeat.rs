//! Plans a mission N times, for instruction counts (`valgrind --tool=callgrind`)
//! that compare the library with its bindings: the difference between two
//! values of N, divided by their difference, is the cost of one call.
//!
//! usage: cargo run --release -p ltlteam --example plan_repeat -- MISSION N
use ltlteam::plan::{plan, Options};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (path, n) = match args.as_slice() {
        [_, path, n] => (path, n.parse::<usize>().expect("N is a count")),
        _ => {
            eprintln!("usage: plan_repeat MISSION N");
            std::process::exit(2);
        }
    };
    let loaded = ltlteam::session::load_mission(std::path::Path::new(path))
        .unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..n {
        let (outcome, _) = plan(&loaded.mission, Options::default()).expect("plans");
        std::hint::black_box(outcome);
    }
}
