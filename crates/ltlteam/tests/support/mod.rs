//! Helpers shared by the command-line tests: run the binary, find the
//! repository, read output.
#![allow(dead_code)] // each test file uses some of them

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs `ltlteam` with these arguments.
pub fn ltlteam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ltlteam"))
        .args(args)
        .output()
        .unwrap()
}

/// The repository's root.
pub fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Output as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The case study's mission file.
pub fn case_study() -> String {
    root()
        .join("examples/kloetzer-belta-2006.yaml")
        .display()
        .to_string()
}

/// A 40 x 40 grid with 1,000 robots (every cell of the first 30 rows but
/// one in eight), R1 and R2 patrolling two cells each.
pub fn thousand_robots(path: &std::path::Path) {
    let k = 40;
    let cell = |x: usize, y: usize| format!("c{x}_{y}");
    let (mut regions, mut edges, mut robots) = (Vec::new(), Vec::new(), String::new());
    for y in 0..k {
        for x in 0..k {
            regions.push(cell(x, y));
            if x + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
            }
            if y + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x, y + 1)));
            }
        }
    }
    let mut n = 0;
    for y in 0..30 {
        for x in 0..k {
            if n < 1000 && (x + y) % 8 != 0 {
                n += 1;
                robots.push_str(&format!("  - {{name: R{n}, start: {}}}\n", cell(x, y)));
            }
        }
    }
    assert_eq!(n, 1000);
    let task = "G F R1@c5_35 & G F R1@c30_38 & G F R2@c0_39 & G F R2@c39_39";
    std::fs::write(
        path,
        format!(
            "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n{robots}task: \"{task}\"\n",
            regions.join(", "),
            edges.join(", ")
        ),
    )
    .unwrap();
}
