//! The planning settings: one table ([`SETTINGS`]) that names each
//! setting with its type, default and help, from which the `ltlteam plan`
//! flags are made and through which the Python package passes its keyword
//! arguments ([`Settings::set`]); the Python signatures and the stub are
//! checked against it by tests. [`Settings::apply`] checks the values with
//! one set of messages, spelled as the caller spells the options.
//!
//! A new setting is a row of [`SETTINGS`], a field of [`Settings`] with its
//! arm in [`Settings::set`], and its use in [`Settings::apply`].

use crate::{Error, ErrorKind};
use ltlteam_automata::Buchi;
use ltlteam_env::{LassoMode, Mission, COST_SCALE};
use ltlteam_plan::{limits::Limits, Engine, Options};

/// What a setting's value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A number (`f64`).
    Number,
    /// A count (`usize`).
    Count,
    /// One of these words.
    Choice(&'static [&'static str]),
    /// A size: bytes, or text such as `8G` or `512M`.
    Size,
    /// An automaton: a HOA file on the command line, an `Automaton` in
    /// Python.
    Automaton,
}

/// One planning setting.
#[derive(Clone, Copy, Debug)]
pub struct Setting {
    /// Its name as Python spells it (`suffix_weight`); the flag is the same
    /// with dashes (`--suffix-weight`).
    pub name: &'static str,
    /// Its type.
    pub kind: Kind,
    /// The flag's value name in `--help`.
    pub value_name: &'static str,
    /// The default, when the setting has one of its own (otherwise the
    /// mission's value, or none).
    pub default: Option<&'static str>,
    /// One line for `--help` and the docstrings.
    pub help: &'static str,
    /// What it takes, for a message about a value of the wrong type ("a
    /// number of seconds").
    pub what: &'static str,
}

impl Setting {
    /// The command-line flag, without its dashes: `suffix-weight`.
    pub fn flag(&self) -> String {
        self.name.replace('_', "-")
    }
}

/// Every planning setting, in the order of `--help` and of the Python
/// signatures.
pub const SETTINGS: &[Setting] = &[
    Setting {
        name: "automaton",
        kind: Kind::Automaton,
        value_name: "FILE.hoa",
        default: None,
        help: "Plan with this automaton (HOA) instead of translating the task",
        what: "an ltlteam.Automaton",
    },
    Setting {
        name: "suffix_weight",
        kind: Kind::Number,
        value_name: "ALPHA",
        default: None,
        help: "alpha in: prefix cost + alpha × suffix cost (overrides the mission)",
        what: "a number",
    },
    Setting {
        name: "lasso",
        kind: Kind::Choice(&["free", "accepting"]),
        value_name: "MODE",
        default: None,
        help: "Where the cycle may be entered: free or accepting (overrides the mission)",
        what: "'free' or 'accepting'",
    },
    Setting {
        name: "max_states",
        kind: Kind::Count,
        value_name: "N",
        default: None,
        help: "Stop with status \"limit\" beyond this many product states",
        what: "an int",
    },
    Setting {
        name: "time_limit",
        kind: Kind::Number,
        value_name: "SECONDS",
        default: None,
        help: "Stop with status \"limit\" after this many seconds",
        what: "a number of seconds",
    },
    Setting {
        name: "memory_limit",
        kind: Kind::Size,
        value_name: "SIZE",
        default: None,
        help: "Stop with status \"limit\" when the run's memory (the process's resident memory above what it held at the start) passes this size (for example 8G or 512M)",
        what: "a number of bytes or a size such as '8G'",
    },
    Setting {
        name: "suboptimal",
        kind: Kind::Number,
        value_name: "W",
        default: None,
        help: "Accept a plan proven within this factor of the optimum (at least 1; 1 is exact), found faster",
        what: "a number of at least 1",
    },
    Setting {
        name: "search",
        kind: Kind::Choice(&["astar", "dijkstra"]),
        value_name: "ENGINE",
        default: Some("astar"),
        help: "The search: astar (guided by lower bounds) or dijkstra (the whole product, the reference)",
        what: "'astar' or 'dijkstra'",
    },
];

/// The setting called `name` (as Python spells it).
pub fn setting(name: &str) -> Option<&'static Setting> {
    SETTINGS.iter().find(|s| s.name == name)
}

/// A setting's value as a caller gives it, before it is checked.
#[derive(Clone, Debug)]
pub enum Value {
    /// For [`Kind::Number`].
    Number(f64),
    /// For [`Kind::Count`].
    Count(usize),
    /// For [`Kind::Choice`] and [`Kind::Size`].
    Text(String),
    /// For [`Kind::Automaton`].
    Automaton(Buchi),
}

/// The settings of a planning run, as given (not yet checked).
#[derive(Clone, Debug, Default)]
pub struct Settings {
    /// Overrides the mission's suffix weight.
    pub suffix_weight: Option<f64>,
    /// Overrides the mission's lasso mode: `free` or `accepting`.
    pub lasso: Option<String>,
    /// Plan with this automaton instead of translating the task.
    pub automaton: Option<Buchi>,
    /// Stop beyond this many product states.
    pub max_states: Option<usize>,
    /// Stop after this many seconds.
    pub time_limit: Option<f64>,
    /// Stop when the search's memory passes this size (`8G`, `512M`, bytes).
    pub memory_limit: Option<String>,
    /// Accept a plan proven within this factor of the optimum.
    pub suboptimal: Option<f64>,
    /// `astar` (the default) or `dijkstra`.
    pub search: Option<String>,
}

/// A value that does not fit its setting's kind.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WrongKind {
    /// The setting.
    pub name: &'static str,
    /// What it takes, for the caller's message ("a number").
    pub expected: &'static str,
}

impl Settings {
    /// Sets the setting `s` (a row of [`SETTINGS`]) to `value`.
    pub fn set(&mut self, s: &Setting, value: Value) -> Result<(), WrongKind> {
        let wrong = WrongKind {
            name: s.name,
            expected: s.what,
        };
        match (s.name, value) {
            ("suffix_weight", Value::Number(x)) => self.suffix_weight = Some(x),
            ("time_limit", Value::Number(x)) => self.time_limit = Some(x),
            ("suboptimal", Value::Number(x)) => self.suboptimal = Some(x),
            ("max_states", Value::Count(n)) => self.max_states = Some(n),
            ("lasso", Value::Text(t)) => self.lasso = Some(t),
            ("search", Value::Text(t)) => self.search = Some(t),
            ("memory_limit", Value::Text(t)) => self.memory_limit = Some(t),
            ("automaton", Value::Automaton(b)) => self.automaton = Some(b),
            _ => return Err(wrong),
        }
        Ok(())
    }
}

/// Who asks: option names are spelled as the caller spells them in
/// messages (`--suffix-weight` on the command line, `suffix_weight` in
/// Python).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Caller {
    /// The `ltlteam` command.
    Cli,
    /// The Python package.
    Python,
}

impl Caller {
    fn option(self, name: &str) -> String {
        match self {
            Caller::Cli => format!("--{name}"),
            Caller::Python => name.replace('-', "_"),
        }
    }
}

/// Parses sizes such as `8G`, `512M`, `100K` or a number of bytes.
pub fn parse_size(text: &str) -> Option<u64> {
    let t = text.trim();
    let (digits, unit) = match t.char_indices().find(|(_, c)| c.is_ascii_alphabetic()) {
        Some((i, _)) => (&t[..i], t[i..].to_ascii_uppercase()),
        None => (t, String::new()),
    };
    let x: f64 = digits.trim().parse().ok()?;
    let scale: f64 = match unit.trim_end_matches("IB").trim_end_matches('B') {
        "" => 1.0,
        "K" => 1024.0,
        "M" => 1024.0 * 1024.0,
        "G" => 1024.0 * 1024.0 * 1024.0,
        "T" => 1024.0f64.powi(4),
        _ => return None,
    };
    (x.is_finite() && x > 0.0).then_some((x * scale) as u64)
}

impl Settings {
    /// Checks the settings, applies the objective overrides to `mission`
    /// and gives the planner's options. The limits start counting now.
    pub fn apply(&self, mission: &mut Mission, caller: Caller) -> Result<Options, Error> {
        self.check(mission, caller)
            .map_err(|m| Error::new(ErrorKind::Settings, m))
    }

    fn check(&self, mission: &mut Mission, caller: Caller) -> Result<Options, String> {
        let opt = |name: &str| caller.option(name);
        if let Some(w) = self.suffix_weight {
            if !(w.is_finite() && w > 0.0 && w <= 1e9) || (w * COST_SCALE as f64).round() < 1.0 {
                return Err(format!(
                    "{} must be a number above 0 (at least 0.001), found {w}",
                    opt("suffix-weight")
                ));
            }
            mission.objective.suffix_weight = (w * COST_SCALE as f64).round() as u64;
        }
        if let Some(l) = &self.lasso {
            mission.objective.lasso = match l.as_str() {
                "free" => LassoMode::Free,
                "accepting" => LassoMode::Accepting,
                _ => {
                    return Err(format!(
                        "{} takes 'free' or 'accepting', found '{l}'",
                        opt("lasso")
                    ))
                }
            };
        }
        let mut limits = Limits {
            max_states: self.max_states,
            ..Default::default()
        };
        if let Some(t) = self.time_limit {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!(
                    "{} takes a number of seconds above 0, found {t}",
                    opt("time-limit")
                ));
            }
            limits.deadline =
                Some(std::time::Instant::now() + std::time::Duration::from_secs_f64(t.min(1e9)));
        }
        if let Some(m) = &self.memory_limit {
            match parse_size(m) {
                Some(b) => limits = limits.with_memory(b),
                None => {
                    return Err(format!(
                        "{} takes a size such as 8G or 512M, found '{m}'",
                        opt("memory-limit")
                    ))
                }
            }
        }
        let limits = limits.with_machine_memory();
        let engine = match self.search.as_deref().unwrap_or("astar") {
            "astar" => Engine::AStar,
            "dijkstra" => Engine::Dijkstra,
            other => {
                return Err(format!(
                    "{} takes 'astar' or 'dijkstra', found '{other}'",
                    opt("search")
                ))
            }
        };
        let suboptimal = match self.suboptimal {
            None => None,
            Some(w) if w.is_finite() && (1.0..=1e6).contains(&w) => {
                let w = (w * 1000.0).round() as u64;
                (w > 1000).then_some(w)
            }
            Some(w) => {
                return Err(format!(
                    "{} takes a factor of at least 1 (such as 1.5), found {w}",
                    opt("suboptimal")
                ))
            }
        };
        if suboptimal.is_some() && engine == Engine::Dijkstra {
            return Err(format!(
                "{} needs {}",
                opt("suboptimal"),
                match caller {
                    Caller::Cli => "--search astar",
                    Caller::Python => "search=\"astar\"",
                }
            ));
        }
        Ok(Options {
            automaton: self.automaton.clone(),
            limits,
            engine,
            suboptimal,
        })
    }
}
