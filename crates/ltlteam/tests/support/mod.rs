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
