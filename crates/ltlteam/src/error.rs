//! The facade's error: what kind of thing went wrong, a message as the
//! command line prints it, and the underlying error where there is one.

use std::fmt;

/// What kind of error an [`Error`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// A file could not be read (or is too large).
    Io,
    /// A planning setting is out of range or misspelled.
    Settings,
    /// A plan or schedule document does not fit its mission.
    Document,
    /// A plan that does not hold for its mission was given to a command
    /// that takes a plan.
    InvalidPlan,
    /// A schedule could not be made or checked.
    Schedule,
    /// A revision names what the mission or plan does not have, or asks
    /// for what cannot be (`ltlteam revise`).
    Revision,
    /// Controllers could not be made on the regions (no outline, or an
    /// outline they cannot be built on), or a trace did not run.
    Motion,
}

/// An error of the facade: a kind, a message, and its source.
#[derive(Debug)]
pub struct Error {
    kind: ErrorKind,
    message: String,
    source: Option<Box<dyn std::error::Error + Send + Sync + 'static>>,
}

impl Error {
    /// An error of `kind` saying `message`.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Error {
        Error {
            kind,
            message: message.into(),
            source: None,
        }
    }

    /// The same error, caused by `source`.
    pub fn with_source(mut self, source: impl std::error::Error + Send + Sync + 'static) -> Error {
        self.source = Some(Box::new(source));
        self
    }

    /// What kind of error it is.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The message, as the command line prints it after `error: `.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    #[test]
    fn an_error_keeps_its_kind_message_and_source() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "no such file");
        let e = Error::new(ErrorKind::Io, "cannot read m.yaml: no such file").with_source(io);
        assert_eq!(e.kind(), ErrorKind::Io);
        assert_eq!(e.to_string(), "cannot read m.yaml: no such file");
        assert_eq!(
            e.source().map(|s| s.to_string()).as_deref(),
            Some("no such file")
        );
        assert!(Error::new(ErrorKind::Settings, "x").source().is_none());
    }
}
