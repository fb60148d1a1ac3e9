//! `ltlteam translate`.

use ltlteam_automata::{dot, hoa, spin, Buchi, Tgba, Translator};
use ltlteam_ltl::{parse_with, Dialect, Store};
use std::io::Write;
use std::time::Instant;

/// Arguments of `ltlteam translate`.
#[derive(clap::Args)]
pub struct Args {
    /// A formula to translate (may be repeated).
    #[arg(short = 'f', long = "formula", value_name = "FORMULA")]
    formulas: Vec<String>,
    /// A file with one formula per line (blank lines are skipped).
    #[arg(short = 'F', long = "file", value_name = "FILE")]
    files: Vec<std::path::PathBuf>,
    /// Write Spin never claims instead of HOA.
    #[arg(long, conflicts_with_all = ["dot", "tgba"])]
    spin: bool,
    /// Write transition-based generalized Büchi automata (HOA with
    /// `Acceptance: n Inf(0)&…`) instead of state-based Büchi automata
    /// (with --stats: their sizes).
    #[arg(long, conflicts_with = "dot")]
    tgba: bool,
    /// Skip the language-containment checks of the simplifier (at most 10
    /// per formula; a little faster, sometimes larger automata).
    #[arg(long)]
    no_containment: bool,
    /// Write Graphviz DOT instead of HOA.
    #[arg(long)]
    dot: bool,
    /// Print a TSV table (formula, states, transitions, ms) instead of automata.
    #[arg(long)]
    stats: bool,
    /// How to read operators written without parentheses: `spot` (the
    /// default) or `ltl2ba` (all Boolean operators on one left-associative
    /// level, as LTL2BA and Spin read them).
    #[arg(long, value_enum, default_value_t = SyntaxArg::Spot)]
    syntax: SyntaxArg,
}

/// The `--syntax` values: Spot's precedence, LTL2BA's. (No help per value:
/// `--syntax`'s own says it, and `--help` keeps the short layout of the
/// other commands.)
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum SyntaxArg {
    Spot,
    Ltl2ba,
}

impl From<SyntaxArg> for Dialect {
    fn from(s: SyntaxArg) -> Dialect {
        match s {
            SyntaxArg::Spot => Dialect::Spot,
            SyntaxArg::Ltl2ba => Dialect::Ltl2ba,
        }
    }
}

/// What was translated.
enum Automaton {
    Buchi(Buchi),
    Tgba(Tgba),
}

struct Input {
    text: String,
    /// Where it came from, for messages: `FILE:LINE` or `-f`.
    place: String,
    /// Whether `place` names a line of a file.
    file_line: bool,
}

/// Runs the command; the exit code is 0, or 2 when an input was bad.
pub fn run(args: Args) -> u8 {
    let mut inputs = Vec::new();
    let mut failed = false;
    for f in &args.formulas {
        inputs.push(Input {
            text: f.clone(),
            place: "-f".into(),
            file_line: false,
        });
    }
    for path in &args.files {
        let bytes = match ltlteam::session::read_bytes(path) {
            Ok(b) => b,
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
                continue;
            }
        };
        let Ok(text) = String::from_utf8(bytes) else {
            eprintln!("error: {} is not UTF-8 text", path.display());
            failed = true;
            continue;
        };
        for (i, line) in text.lines().enumerate() {
            if !line.trim().is_empty() {
                inputs.push(Input {
                    text: line.to_owned(),
                    place: format!("{}:{}", path.display(), i + 1),
                    file_line: true,
                });
            }
        }
    }
    if inputs.is_empty() && !failed {
        eprintln!("error: give a formula with -f FORMULA or a file with -F FILE");
        return 2;
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.stats {
        let _ = writeln!(out, "formula\tstates\ttransitions\tms");
    }
    let translator = Translator::new().containment_checks(!args.no_containment);
    for input in inputs {
        let mut store = Store::new();
        let start = Instant::now();
        let f = match parse_with(&mut store, &input.text, args.syntax.into()) {
            Ok(f) => f,
            Err(e) => {
                let _ = out.flush();
                // A file's line is one formula: FILE:LINE:COLUMN. For -f,
                // the formula's own line and column.
                if input.file_line {
                    eprintln!(
                        "error: {}:{}: {}\n{}",
                        input.place,
                        e.column(),
                        e.message(),
                        e.caret_lines()
                    );
                } else {
                    eprintln!("error: {}: {}", input.place, e);
                }
                failed = true;
                continue;
            }
        };
        let text = store.to_spot(f);
        let (states, edges, automaton) = if args.tgba {
            match translator.translate_tgba(&store, f) {
                Ok(a) => (a.state_count(), a.edge_count(), Automaton::Tgba(a)),
                Err(e) => {
                    let _ = out.flush();
                    eprintln!("error: {}: {e}", input.place);
                    failed = true;
                    continue;
                }
            }
        } else {
            match translator.translate(&store, f) {
                Ok(ba) => (ba.state_count(), ba.edge_count(), Automaton::Buchi(ba)),
                Err(e) => {
                    let _ = out.flush();
                    eprintln!("error: {}: {e}", input.place);
                    failed = true;
                    continue;
                }
            }
        };
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let written = if args.stats {
            writeln!(out, "{}\t{states}\t{edges}\t{ms:.3}", input.text.trim())
        } else {
            match &automaton {
                Automaton::Tgba(a) => write!(out, "{}", a.to_hoa(&text)),
                Automaton::Buchi(ba) if args.spin => write!(
                    out,
                    "{}",
                    spin::to_never_claim(ba, &store.print(f, ltlteam_ltl::Syntax::Spin))
                ),
                Automaton::Buchi(ba) if args.dot => write!(out, "{}", dot::to_dot(ba)),
                Automaton::Buchi(ba) => write!(out, "{}", hoa::to_hoa(ba, &text)),
            }
        };
        if written.is_err() {
            // The reader went away (a closed pipe): stop quietly.
            return if failed { 2 } else { 0 };
        }
    }
    let _ = out.flush();
    if failed {
        2
    } else {
        0
    }
}
