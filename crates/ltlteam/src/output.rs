//! Standard output that tolerates a closed pipe: `ltlteam plan m.yaml | head`
//! stops quietly instead of failing.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

/// `-q`/`--quiet`, given to any command.
static QUIET: AtomicBool = AtomicBool::new(false);

/// Sets `--quiet` for the run.
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Whether `--quiet` was given: no progress on stderr, and no word on
/// stdout about a file written with `-o` (the file is the answer).
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// Writes to standard output; exits quietly if the reader has gone, and
/// with status 2 on any other write error.
pub fn write_out(text: &str) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(2);
    }
}

/// `print!` through [`write_out`].
macro_rules! out {
    ($($t:tt)*) => { $crate::output::write_out(&format!($($t)*)) };
}

/// `println!` through [`write_out`].
macro_rules! outln {
    () => { $crate::output::write_out("\n") };
    ($($t:tt)*) => { $crate::output::write_out(&format!("{}\n", format!($($t)*))) };
}

/// `println!` of what a command says about its work (a file written, a
/// summary beside it), silenced by `--quiet`.
macro_rules! sayln {
    ($($t:tt)*) => { if !$crate::output::quiet() { outln!($($t)*) } };
}
