//! No code: this crate only pins the features of shared dependencies (see
//! its Cargo.toml), so that the binary and the tests build them once.
