//! What the command line and the Python package share, so that both say
//! the same things: missions read from files or text with errors that point
//! into the text, and plan documents verified against their mission. The
//! planning settings have a module of their own, [`crate::settings`].

use crate::document::PlanDocument;
use crate::message;
use crate::{Error, ErrorKind};
use ltlteam_env::{parse_mission_with, Mission};
use ltlteam_plan::{verify, PlanError};
use std::fmt;
use std::path::{Path, PathBuf};

/// Bad input: what is wrong and, when known, where (file, line, column),
/// with the message rendered as the command line prints it (the offending
/// line and a caret).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError(Box<InputErrorInner>);

#[derive(Clone, Debug, PartialEq, Eq)]
struct InputErrorInner {
    file: Option<String>,
    line: Option<usize>,
    column: Option<usize>,
    message: String,
    help: Option<String>,
    rendered: String,
}

impl InputError {
    /// An error without a place.
    pub fn plain(file: Option<&str>, message: impl Into<String>) -> InputError {
        let message = message.into();
        let rendered = match file {
            Some(f) => format!("error: {f}: {message}"),
            None => format!("error: {message}"),
        };
        InputError(Box::new(InputErrorInner {
            file: file.map(str::to_owned),
            line: None,
            column: None,
            message,
            help: None,
            rendered,
        }))
    }

    /// An error at a line and column of `text`, the contents of `file`.
    pub fn at(
        file: &str,
        text: &str,
        line: usize,
        column: usize,
        message: impl Into<String>,
        help: Option<String>,
    ) -> InputError {
        let message = message.into();
        let rendered = message::at(file, text, line, column, &message, help.as_deref());
        InputError(Box::new(InputErrorInner {
            file: Some(file.to_owned()),
            line: Some(line),
            column: Some(column),
            message,
            help,
            rendered,
        }))
    }

    /// The file (or the label standing for it), when there is one.
    pub fn file(&self) -> Option<&str> {
        self.0.file.as_deref()
    }

    /// The 1-based line, when known.
    pub fn line(&self) -> Option<usize> {
        self.0.line
    }

    /// The 1-based column, when known.
    pub fn column(&self) -> Option<usize> {
        self.0.column
    }

    /// What is wrong, in one sentence.
    pub fn message(&self) -> &str {
        &self.0.message
    }

    /// A hint, such as the name probably meant.
    pub fn help(&self) -> Option<&str> {
        self.0.help.as_deref()
    }

    /// The message as the command line prints it: `error: FILE:LINE:COLUMN:
    /// MESSAGE`, the line with a caret, and the help.
    pub fn rendered(&self) -> &str {
        &self.0.rendered
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.rendered)
    }
}

impl std::error::Error for InputError {}

/// The largest input file read (missions, plans, schedules, maps,
/// automata, formula files): 256 MiB. A larger file, or an endless one such
/// as `/dev/zero`, is refused after reading this much.
pub const MAX_INPUT_BYTES: u64 = 256 << 20;

/// Reads at most [`MAX_INPUT_BYTES`] of a file (`-` is standard input), or
/// says that it is larger.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let file = path.display().to_string();
    let mut bytes = Vec::new();
    let result = if path.as_os_str() == "-" {
        std::io::stdin()
            .lock()
            .take(MAX_INPUT_BYTES + 1)
            .read_to_end(&mut bytes)
    } else {
        std::fs::File::open(path).and_then(|f| f.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes))
    };
    result.map_err(|e| {
        Error::new(ErrorKind::Io, format!("cannot read {file}: {e}")).with_source(e)
    })?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(Error::new(
            ErrorKind::Io,
            format!(
                "{file} is larger than {} MiB, the largest input read",
                MAX_INPUT_BYTES >> 20
            ),
        ));
    }
    Ok(bytes)
}

/// Reads a UTF-8 text file (`-` is standard input), at most
/// [`MAX_INPUT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, InputError> {
    let file = path.display().to_string();
    let bytes = read_bytes(path).map_err(|e| InputError::plain(None, e.message()))?;
    String::from_utf8(bytes).map_err(|e| {
        InputError::plain(
            None,
            format!(
                "{file} is not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// A mission with the text it was read from, for messages that point into
/// it.
#[derive(Clone, Debug)]
pub struct LoadedMission {
    /// The mission.
    pub mission: Mission,
    /// Its text.
    pub text: String,
    /// The file it came from, or a label such as `<dict>`.
    pub file: String,
    /// The folder that the files it names (maps) are read from.
    pub dir: PathBuf,
}

/// Reads and checks a mission file.
pub fn load_mission(path: &Path) -> Result<LoadedMission, InputError> {
    let text = read_text(path)?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    mission_from_text(text, &path.display().to_string(), &dir)
}

/// Reads and checks a mission given as text (YAML or JSON); the files it
/// names are read from `dir`, and messages name `file`.
pub fn mission_from_text(
    text: String,
    file: &str,
    dir: &Path,
) -> Result<LoadedMission, InputError> {
    let load = |name: &str| -> Result<Vec<u8>, String> {
        read_bytes(&dir.join(name)).map_err(|e| e.to_string())
    };
    let mission = parse_mission_with(&text, &load).map_err(|e| match e.pos {
        Some(p) => InputError::at(file, &text, p.line, p.column, e.message, e.help),
        None => InputError::plain(Some(file), e.to_string()),
    })?;
    Ok(LoadedMission {
        mission,
        text,
        file: file.to_owned(),
        dir: dir.to_path_buf(),
    })
}

impl LoadedMission {
    /// Where in the file a byte offset of the task text is.
    fn task_place(&self, offset: usize) -> (usize, usize) {
        let m = &self.mission;
        let before = &m.task[..offset.min(m.task.len())];
        if before.contains('\n') {
            return (m.task_pos.line, m.task_pos.column);
        }
        (
            m.task_pos.line,
            m.task_pos.column + usize::from(m.task_quoted) + before.chars().count(),
        )
    }

    /// Why planning could not start, pointing into the mission's task where
    /// that helps.
    pub fn plan_error(&self, e: &PlanError) -> InputError {
        match e {
            PlanError::Task(pe) => {
                let (l, c) = self.task_place(pe.offset());
                InputError::at(
                    &self.file,
                    &self.text,
                    l,
                    c,
                    format!("the task does not parse: {}", pe.message()),
                    None,
                )
            }
            PlanError::UnknownAtom {
                message,
                offset: Some(o),
                suggestion,
                ..
            } => {
                let (l, c) = self.task_place(*o);
                InputError::at(
                    &self.file,
                    &self.text,
                    l,
                    c,
                    message.clone(),
                    suggestion.clone(),
                )
            }
            PlanError::Translate(e) => {
                let (l, c) = self.task_place(0);
                InputError::at(
                    &self.file,
                    &self.text,
                    l,
                    c,
                    format!("the task cannot be translated: {e}"),
                    None,
                )
            }
            other => InputError::plain(Some(&self.file), other.to_string()),
        }
    }
}

/// What the verifier says of a plan document.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The plan holds; its replayed costs.
    Holds(verify::Verified),
    /// The plan does not hold, and why.
    Fails(String),
}

/// Verifies a plan document against its mission, with the suffix weight the
/// plan was made with (it may come from an override rather than the
/// mission). `Err` is a document that does not fit the mission (bad
/// input); [`Verdict::Fails`] a plan that does not hold.
pub fn verify_document(mission: &Mission, doc: &PlanDocument) -> Result<Verdict, Error> {
    let mut mission = mission.clone();
    if let Some(c) = &doc.cost {
        match u64::try_from(c.suffix_weight.0) {
            Ok(w) if w > 0 => mission.objective.suffix_weight = w,
            _ => {
                return Err(Error::new(
                    ErrorKind::Document,
                    "cost.suffix_weight must be a number above 0",
                ))
            }
        }
    }
    if let Some(classes) = &doc.classes {
        let want: Vec<&str> = (0..mission.robots.len())
            .map(|i| mission.class_of(i).name.as_str())
            .collect();
        if classes.iter().map(String::as_str).ne(want.iter().copied()) {
            return Ok(Verdict::Fails(format!(
                "the plan's classes {classes:?} are not the mission's {want:?}"
            )));
        }
    }
    let check = doc
        .to_check()
        .map_err(|e| Error::new(ErrorKind::Document, e))?;
    Ok(match verify::verify(&mission, &check) {
        Ok(v) => Verdict::Holds(v),
        Err(e) => Verdict::Fails(e.0),
    })
}

/// [`verify_document`], and under `lasso: accepting` the paper's cut: the
/// cycle starts where a run of the automaton is accepting, and one
/// traversal brings that run back to its state
/// ([`ltlteam_plan::check::verify::verify_cut`]). The automaton is
/// `automaton` (the one the plan was made with) or else the task's own
/// translation; `elsewhere` says, as the caller spells it, how a plan made
/// on another automaton is checked (`verify --automaton FILE`), and goes
/// into the reason when the task's own automaton refuses the cut. `Err`
/// is a document that does not fit the mission, or a task without an
/// automaton under the cut.
pub fn verify_with_cut(
    mission: &Mission,
    doc: &PlanDocument,
    automaton: Option<ltlteam_automata::Buchi>,
    elsewhere: &str,
) -> Result<Verdict, Error> {
    let held = verify_document(mission, doc)?;
    if mission.objective.lasso != ltlteam_env::LassoMode::Accepting
        || !matches!(held, Verdict::Holds(_))
    {
        return Ok(held);
    }
    let given = automaton.is_some();
    let check = doc
        .to_check()
        .map_err(|e| Error::new(ErrorKind::Document, e))?;
    let model = ltlteam_plan::task_model(mission, automaton).map_err(|e| {
        Error::new(
            ErrorKind::Document,
            format!("the cut of `lasso: accepting` is checked on the task's automaton, which could not be had: {e}"),
        )
    })?;
    Ok(
        match ltlteam_plan::check::verify::verify_cut(mission, &check, &model.automaton) {
            Ok(()) => held,
            Err(e) if given => Verdict::Fails(e.0),
            Err(e) => Verdict::Fails(format!(
                "{} (on the task's own automaton; a plan made on another is checked with {elsewhere})",
                e.0
            )),
        },
    )
}

/// Verifies a plan document before a command uses it (`render`, `schedule`,
/// `verify-schedule`, `simulate` and their Python equivalents): a plan that
/// does not hold is refused with the verifier's reason, as bad input.
pub fn require_valid(mission: &Mission, doc: &PlanDocument) -> Result<verify::Verified, Error> {
    match verify_document(mission, doc)? {
        Verdict::Holds(v) => Ok(v),
        Verdict::Fails(why) => Err(Error::new(
            ErrorKind::InvalidPlan,
            format!(
                "the plan does not hold for this mission: {why} (ltlteam verify checks a plan)"
            ),
        )),
    }
}
