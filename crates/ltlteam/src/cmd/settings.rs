//! The `ltlteam plan` flags of the planning settings, made from the one
//! table [`ltlteam::settings::SETTINGS`].

use ltlteam::settings::{Kind, Settings, Value, SETTINGS};
use std::path::{Path, PathBuf};

/// Reads the automaton of `--automaton FILE` (HOA); a message that points
/// into the file when it cannot.
pub fn read_automaton(path: &Path) -> Result<ltlteam::automata::Buchi, String> {
    let text = ltlteam::session::read_text(path).map_err(|e| e.to_string())?;
    ltlteam::automata::hoa::parse_hoa(&text).map_err(|e| {
        ltlteam::message::at(
            &path.display().to_string(),
            &text,
            e.line,
            e.column,
            &e.message,
            None,
        )
    })
}

/// The planning settings as flags; the automaton is a file to read.
#[derive(Clone, Debug, Default)]
pub struct SettingArgs {
    /// Every setting but the automaton.
    pub settings: Settings,
    /// `--automaton FILE.hoa`, not yet read.
    pub automaton: Option<PathBuf>,
}

fn arg(s: &'static ltlteam::settings::Setting) -> clap::Arg {
    // clap keeps the flag's name for the process's life.
    let long: &'static str = Box::leak(s.flag().into_boxed_str());
    let a = clap::Arg::new(s.name)
        .long(long)
        .value_name(s.value_name)
        .help(s.help)
        .action(clap::ArgAction::Set);
    let a = match s.kind {
        Kind::Number => a.value_parser(clap::value_parser!(f64)),
        Kind::Count => a.value_parser(clap::value_parser!(usize)),
        // Words are checked by `Settings::apply`, with its messages.
        Kind::Choice(_) | Kind::Size => a.value_parser(clap::value_parser!(String)),
        Kind::Automaton => a.value_parser(clap::value_parser!(PathBuf)),
    };
    match s.default {
        Some(d) => a.default_value(d),
        None => a,
    }
}

impl clap::Args for SettingArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        SETTINGS.iter().fold(cmd, |cmd, s| cmd.arg(arg(s)))
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for SettingArgs {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let mut out = SettingArgs::default();
        out.update_from_arg_matches(m)?;
        Ok(out)
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        self.automaton = read(m, &mut self.settings, true);
        Ok(())
    }
}

/// The settings the flags of `m` give, into `settings`; the automaton's
/// file when `with_automaton` (the command has the flag).
fn read(m: &clap::ArgMatches, settings: &mut Settings, with_automaton: bool) -> Option<PathBuf> {
    let mut automaton = None;
    for s in SETTINGS {
        let value = match s.kind {
            Kind::Number => m.get_one::<f64>(s.name).map(|&x| Value::Number(x)),
            Kind::Count => m.get_one::<usize>(s.name).map(|&n| Value::Count(n)),
            Kind::Choice(_) | Kind::Size => {
                m.get_one::<String>(s.name).map(|t| Value::Text(t.clone()))
            }
            Kind::Automaton => {
                if with_automaton {
                    automaton = m.get_one::<PathBuf>(s.name).cloned();
                }
                None
            }
        };
        if let Some(v) = value {
            settings
                .set(s, v)
                .expect("the parser gives each setting its kind");
        }
    }
    automaton
}

/// The planning settings of `ltlteam revise`: all but the automaton (a
/// revision translates the plan's task, or the new one).
#[derive(Clone, Debug, Default)]
pub struct RevisionSettingArgs {
    /// Every setting but the automaton.
    pub settings: Settings,
}

impl clap::Args for RevisionSettingArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        SETTINGS
            .iter()
            .filter(|s| !matches!(s.kind, Kind::Automaton))
            .fold(cmd, |cmd, s| cmd.arg(arg(s)))
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for RevisionSettingArgs {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let mut out = RevisionSettingArgs::default();
        out.update_from_arg_matches(m)?;
        Ok(out)
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        read(m, &mut self.settings, false);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{Args, CommandFactory, FromArgMatches};

    #[derive(clap::Parser)]
    struct Probe {
        #[command(flatten)]
        s: SettingArgs,
    }

    #[test]
    fn every_setting_is_a_flag_with_its_help_and_default() {
        let cmd = SettingArgs::augment_args(clap::Command::new("probe"));
        for s in SETTINGS {
            let a = cmd
                .get_arguments()
                .find(|a| a.get_id() == s.name)
                .unwrap_or_else(|| panic!("no flag for {}", s.name));
            assert_eq!(a.get_long(), Some(s.flag().as_str()));
            assert_eq!(
                a.get_help().map(|h| h.to_string()),
                Some(s.help.to_string())
            );
            let default: Vec<String> = a
                .get_default_values()
                .iter()
                .map(|d| d.to_string_lossy().into_owned())
                .collect();
            assert_eq!(
                default,
                s.default.iter().map(|d| d.to_string()).collect::<Vec<_>>()
            );
        }
        assert_eq!(cmd.get_arguments().count(), SETTINGS.len());
    }

    #[test]
    fn flags_fill_the_settings() {
        let m = Probe::command()
            .try_get_matches_from([
                "probe",
                "--suffix-weight",
                "0.5",
                "--max-states",
                "7",
                "--lasso",
                "accepting",
                "--memory-limit",
                "8G",
                "--automaton",
                "a.hoa",
            ])
            .unwrap();
        let p = Probe::from_arg_matches(&m).unwrap();
        assert_eq!(p.s.settings.suffix_weight, Some(0.5));
        assert_eq!(p.s.settings.max_states, Some(7));
        assert_eq!(p.s.settings.lasso.as_deref(), Some("accepting"));
        assert_eq!(p.s.settings.memory_limit.as_deref(), Some("8G"));
        assert_eq!(p.s.settings.search.as_deref(), Some("astar"));
        assert_eq!(p.s.settings.time_limit, None);
        assert_eq!(p.s.automaton, Some(PathBuf::from("a.hoa")));
    }
}
