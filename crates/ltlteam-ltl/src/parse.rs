//! The formula parser: Spot syntax, LTL2BA/Spin syntax and Unicode symbols.
//!
//! The parser is an operator-precedence (shunting-yard) machine with explicit
//! stacks, so no input can overflow the call stack: a million nested
//! parentheses cost a million stack entries on the heap, not a million
//! frames. Formulas deeper than [`MAX_DEPTH`] are refused with a clean error,
//! because the algorithms downstream are allowed to recurse on depth.

use crate::formula::{FormulaId, Store};
use std::fmt;

/// The deepest syntax tree the parser accepts.
pub const MAX_DEPTH: u32 = 1000;

/// A parse error: what went wrong and where, with the offending line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    message: String,
    offset: usize,
    line: usize,
    column: usize,
    snippet: String,
    caret: usize,
}

impl ParseError {
    fn new(input: &str, offset: usize, message: String) -> ParseError {
        let offset = offset.min(input.len());
        let line_start = input[..offset].rfind('\n').map_or(0, |i| i + 1);
        let line_end = input[offset..]
            .find('\n')
            .map_or(input.len(), |i| offset + i);
        let line = input[..line_start].matches('\n').count() + 1;
        let column = input[line_start..offset].chars().count() + 1;
        // Show at most 30 characters either side of the error.
        let before: Vec<char> = input[line_start..offset].chars().collect();
        let after: Vec<char> = input[offset..line_end].chars().collect();
        let skip = before.len().saturating_sub(30);
        let mut snippet = String::new();
        let mut caret = before.len() - skip;
        if skip > 0 {
            snippet.push_str("...");
            caret += 3;
        }
        snippet.extend(&before[skip..]);
        snippet.extend(after.iter().take(30));
        if after.len() > 30 {
            snippet.push_str("...");
        }
        let snippet = snippet.replace('\t', " ");
        ParseError {
            message,
            offset,
            line,
            column,
            snippet,
            caret,
        }
    }

    /// The sentence that says what is wrong.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The same error (place, caret) saying `message` instead: for a
    /// caller that knows more of what the input meant.
    pub fn with_message(mut self, message: String) -> ParseError {
        self.message = message;
        self
    }

    /// The byte offset of the error in the input.
    pub fn offset(&self) -> usize {
        self.offset
    }

    /// The 1-based line of the error.
    pub fn line(&self) -> usize {
        self.line
    }

    /// The 1-based column (in characters) of the error.
    pub fn column(&self) -> usize {
        self.column
    }

    /// The offending line (clipped) and a caret line under the error.
    pub fn caret_lines(&self) -> String {
        format!("  {}\n  {}^", self.snippet, " ".repeat(self.caret))
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} (line {}, column {})\n{}",
            self.message,
            self.line,
            self.column,
            self.caret_lines()
        )
    }
}

impl std::error::Error for ParseError {}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Prefix {
    Not,
    Next,
    Finally,
    Globally,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Binary {
    Equiv,
    Implies,
    Xor,
    Or,
    And,
    Until,
    Release,
    WeakUntil,
    StrongRelease,
}

/// Which tool's reading of unparenthesised formulas to follow.
///
/// The two agree on every fully parenthesised formula; they differ on how
/// tightly the binary operators bind (see `docs/formulas.md`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Dialect {
    /// Spot's reading, the default: `->` and `<->` on one loosest,
    /// right-associative level, then `|`, then `xor`, then `&`, then
    /// `U R W M` (right-associative), then the unary operators.
    #[default]
    Spot,
    /// LTL2BA's (and Spin's) reading: all Boolean binary operators on one
    /// left-associative level, then `U R W M` on one tighter left-associative
    /// level, then the unary operators.
    Ltl2ba,
}

impl Dialect {
    /// The dialect's name as written in options and mission files.
    pub fn name(self) -> &'static str {
        match self {
            Dialect::Spot => "spot",
            Dialect::Ltl2ba => "ltl2ba",
        }
    }

    /// The dialect of a name written in options and mission files.
    pub fn from_name(name: &str) -> Option<Dialect> {
        match name {
            "spot" => Some(Dialect::Spot),
            "ltl2ba" => Some(Dialect::Ltl2ba),
            _ => None,
        }
    }
}

impl Binary {
    /// How tightly the operator binds (higher is tighter) and whether it
    /// associates to the right.
    fn level(self, dialect: Dialect) -> (u8, bool) {
        let temporal = matches!(
            self,
            Binary::Until | Binary::Release | Binary::WeakUntil | Binary::StrongRelease
        );
        match dialect {
            Dialect::Spot => match self {
                Binary::Equiv | Binary::Implies => (1, true),
                Binary::Or => (2, false),
                Binary::Xor => (3, false),
                Binary::And => (4, false),
                _ => (5, true),
            },
            Dialect::Ltl2ba => (if temporal { 2 } else { 1 }, false),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
enum Token {
    Atom(String),
    Const(bool),
    Prefix(Prefix),
    Binary(Binary),
    Open,
    Close,
    End,
}

struct Lexer<'a> {
    input: &'a str,
    pos: usize,
    /// Names declared by the caller (a mission's regions, groups, robots
    /// and classes): a whole word that is one of them is an atom, even
    /// where it would otherwise read as operators (`G1`, `Gate`, `1`).
    names: Option<&'a dyn Fn(&str) -> bool>,
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_lowercase() || c == '_'
}

fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The length of the atom about a team at the start of `text`, if there is
/// one: `R@q` (a robot or class name, which may start with any letter, `@`,
/// a place), optionally followed by `>=` and digits, or `q>=n` (a place,
/// `>=`, digits). Such an atom is one token with no spaces inside.
fn team_atom(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let name_end = |from: usize| {
        from + bytes[from..]
            .iter()
            .take_while(|&&b| b.is_ascii_alphanumeric() || b == b'_')
            .count()
    };
    let count_end = |from: usize| {
        if bytes[from..].starts_with(b">=") {
            let digits = bytes[from + 2..]
                .iter()
                .take_while(|b| b.is_ascii_digit())
                .count();
            (digits > 0).then_some(from + 2 + digits)
        } else {
            None
        }
    };
    let first = *bytes.first()?;
    if !(first.is_ascii_alphabetic() || first == b'_') {
        return None;
    }
    let end = name_end(0);
    if bytes.get(end) == Some(&b'@') {
        let place_end = name_end(end + 1);
        if place_end == end + 1 {
            return None;
        }
        return Some(count_end(place_end).unwrap_or(place_end));
    }
    if first.is_ascii_lowercase() || first == b'_' {
        return count_end(end);
    }
    None
}

impl<'a> Lexer<'a> {
    fn peek_char(&self) -> Option<char> {
        self.input[self.pos..].chars().next()
    }

    fn rest(&self) -> &'a str {
        &self.input[self.pos..]
    }

    fn error(&self, offset: usize, message: String) -> ParseError {
        ParseError::new(self.input, offset, message)
    }

    /// The next token and its byte offset.
    fn next_token(&mut self) -> Result<(Token, usize), ParseError> {
        while let Some(c) = self.peek_char() {
            if c.is_whitespace() {
                self.pos += c.len_utf8();
            } else {
                break;
            }
        }
        let start = self.pos;
        let Some(c) = self.peek_char() else {
            return Ok((Token::End, start));
        };
        let symbols: [(&str, Token); 27] = [
            ("<->", Token::Binary(Binary::Equiv)),
            ("<=>", Token::Binary(Binary::Equiv)),
            ("<>", Token::Prefix(Prefix::Finally)),
            ("[]", Token::Prefix(Prefix::Globally)),
            ("->", Token::Binary(Binary::Implies)),
            ("=>", Token::Binary(Binary::Implies)),
            ("&&", Token::Binary(Binary::And)),
            ("||", Token::Binary(Binary::Or)),
            ("/\\", Token::Binary(Binary::And)),
            ("\\/", Token::Binary(Binary::Or)),
            ("&", Token::Binary(Binary::And)),
            ("|", Token::Binary(Binary::Or)),
            ("^", Token::Binary(Binary::Xor)),
            ("!", Token::Prefix(Prefix::Not)),
            ("~", Token::Prefix(Prefix::Not)),
            ("(", Token::Open),
            (")", Token::Close),
            ("¬", Token::Prefix(Prefix::Not)),
            ("○", Token::Prefix(Prefix::Next)),
            ("◇", Token::Prefix(Prefix::Finally)),
            ("□", Token::Prefix(Prefix::Globally)),
            ("∧", Token::Binary(Binary::And)),
            ("∨", Token::Binary(Binary::Or)),
            ("→", Token::Binary(Binary::Implies)),
            ("↔", Token::Binary(Binary::Equiv)),
            ("⊕", Token::Binary(Binary::Xor)),
            ("⊤", Token::Const(true)),
        ];
        for (text, token) in symbols {
            if self.rest().starts_with(text) {
                self.pos += text.len();
                return Ok((token, start));
            }
        }
        if self.rest().starts_with('⊥') {
            self.pos += '⊥'.len_utf8();
            return Ok((Token::Const(false), start));
        }
        if let Some(declared) = self.names {
            let len = self
                .rest()
                .find(|c: char| !is_ident_char(c))
                .unwrap_or(self.rest().len());
            let word = &self.rest()[..len];
            let next = self.rest().as_bytes()[len..].first().copied();
            // A declared word stands for itself unless it starts a team
            // atom (`R1@q5`, `q>=2`), which the next rule reads whole.
            if len > 0
                && declared(word)
                && next != Some(b'@')
                && !self.rest()[len..].starts_with(">=")
            {
                self.pos += len;
                return Ok((Token::Atom(word.to_owned()), start));
            }
            if len > 0 && next == Some(b'@') {
                if let Some(tlen) = team_atom(self.rest()) {
                    let atom = &self.rest()[..tlen];
                    self.pos += tlen;
                    return Ok((Token::Atom(atom.to_owned()), start));
                }
            }
        }
        if let Some(len) = team_atom(self.rest()) {
            let word = &self.rest()[..len];
            self.pos += len;
            return Ok((Token::Atom(word.to_owned()), start));
        }
        if c.is_ascii_uppercase() {
            let token = match c {
                'X' => Token::Prefix(Prefix::Next),
                'F' => Token::Prefix(Prefix::Finally),
                'G' => Token::Prefix(Prefix::Globally),
                'U' => Token::Binary(Binary::Until),
                'R' | 'V' => Token::Binary(Binary::Release),
                'W' => Token::Binary(Binary::WeakUntil),
                'M' => Token::Binary(Binary::StrongRelease),
                _ => {
                    return Err(self.error(
                        start,
                        format!(
                            "unexpected '{c}': atoms begin with a lowercase letter or '_'; \
                             write other names in double quotes, as in \"{}\"",
                            self.rest()
                                .chars()
                                .take_while(|&c| is_ident_char(c))
                                .take(20)
                                .collect::<String>()
                        ),
                    ))
                }
            };
            self.pos += 1;
            return Ok((token, start));
        }
        if is_ident_start(c) {
            let len = self
                .rest()
                .find(|c: char| !is_ident_char(c))
                .unwrap_or(self.rest().len());
            let word = &self.rest()[..len];
            self.pos += len;
            let token = match word {
                "true" => Token::Const(true),
                "false" => Token::Const(false),
                "xor" => Token::Binary(Binary::Xor),
                _ => Token::Atom(word.to_owned()),
            };
            return Ok((token, start));
        }
        if c.is_ascii_digit() {
            let len = self
                .rest()
                .find(|c: char| !is_ident_char(c))
                .unwrap_or(self.rest().len());
            let word = &self.rest()[..len];
            self.pos += len;
            return match word {
                "1" => Ok((Token::Const(true), start)),
                "0" => Ok((Token::Const(false), start)),
                _ => Err(self.error(
                    start,
                    format!(
                        "unexpected '{word}': the only numbers are 0 and 1 (false and true); \
                         quote an atom that starts with a digit, as in \"{word}\""
                    ),
                )),
            };
        }
        if c == '"' {
            let mut name = String::new();
            let mut chars = self.rest().char_indices().skip(1);
            while let Some((i, ch)) = chars.next() {
                match ch {
                    '"' => {
                        self.pos += i + 1;
                        if name.is_empty() {
                            return Err(self.error(start, "an atom name cannot be empty".into()));
                        }
                        return Ok((Token::Atom(name), start));
                    }
                    '\\' => match chars.next() {
                        Some((_, e @ ('"' | '\\'))) => name.push(e),
                        _ => {
                            return Err(self.error(
                                start + i,
                                "in a quoted atom, '\\' may only precede '\"' or '\\'".into(),
                            ))
                        }
                    },
                    '\n' => break,
                    _ => name.push(ch),
                }
            }
            return Err(self.error(start, "this quoted atom is never closed".into()));
        }
        let hint = if matches!(c, '>' | '@' | '=') {
            "; atoms about the team are one token without spaces, as in R1@q5, \
             drone@roof, docks>=2 or ground@bays>=2"
        } else {
            ""
        };
        Err(self.error(
            start,
            format!("unexpected character '{}'{hint}", c.escape_debug()),
        ))
    }
}

enum Item {
    Formula(FormulaId),
    // A run of one n-ary operator, kept open so that long chains stay linear.
    Nary {
        conj: bool,
        parts: Vec<FormulaId>,
        at: usize,
    },
}

enum Op {
    Prefix(Prefix, usize),
    Binary(Binary, usize),
    Open(usize),
}

struct Machine<'s, 'i> {
    store: &'s mut Store,
    input: &'i str,
    out: Vec<Item>,
}

impl Machine<'_, '_> {
    fn check_depth(&self, f: FormulaId, at: usize) -> Result<FormulaId, ParseError> {
        // Levels of operators: an atom is depth 1 and no level.
        if self.store.depth(f) > MAX_DEPTH + 1 {
            return Err(ParseError::new(
                self.input,
                at,
                format!("the formula nests operators more than {MAX_DEPTH} levels deep here"),
            ));
        }
        Ok(f)
    }

    fn finish(&mut self, item: Item) -> Result<FormulaId, ParseError> {
        match item {
            Item::Formula(f) => Ok(f),
            Item::Nary { conj, parts, at } => {
                let f = if conj {
                    self.store.and(parts)
                } else {
                    self.store.or(parts)
                };
                self.check_depth(f, at)
            }
        }
    }

    fn pop(&mut self) -> Result<FormulaId, ParseError> {
        let item = self.out.pop().expect("operand stack holds the operands");
        self.finish(item)
    }

    fn apply(&mut self, op: Op) -> Result<(), ParseError> {
        match op {
            Op::Prefix(p, at) => {
                let a = self.pop()?;
                let f = match p {
                    Prefix::Not => self.store.not(a),
                    Prefix::Next => self.store.next(a),
                    Prefix::Finally => self.store.finally(a),
                    Prefix::Globally => self.store.globally(a),
                };
                let f = self.check_depth(f, at)?;
                self.out.push(Item::Formula(f));
            }
            Op::Binary(b @ (Binary::And | Binary::Or), at) => {
                let conj = b == Binary::And;
                let rhs = self.pop()?;
                match self.out.last_mut() {
                    Some(Item::Nary { conj: c, parts, .. }) if *c == conj => parts.push(rhs),
                    _ => {
                        let lhs = self.pop()?;
                        self.out.push(Item::Nary {
                            conj,
                            parts: vec![lhs, rhs],
                            at,
                        });
                    }
                }
            }
            Op::Binary(b, at) => {
                let rhs = self.pop()?;
                let lhs = self.pop()?;
                let s = &mut *self.store;
                let f = match b {
                    Binary::Equiv => s.equiv(lhs, rhs),
                    Binary::Implies => s.implies(lhs, rhs),
                    Binary::Xor => s.xor(lhs, rhs),
                    Binary::Until => s.until(lhs, rhs),
                    Binary::Release => s.release(lhs, rhs),
                    Binary::WeakUntil => s.weak_until(lhs, rhs),
                    Binary::StrongRelease => s.strong_release(lhs, rhs),
                    Binary::And | Binary::Or => unreachable!("handled above"),
                };
                let f = self.check_depth(f, at)?;
                self.out.push(Item::Formula(f));
            }
            Op::Open(_) => unreachable!("parentheses are never applied"),
        }
        Ok(())
    }
}

fn describe(token: &Token) -> String {
    match token {
        Token::Atom(a) => format!("the atom '{a}'"),
        Token::Const(b) => format!("'{b}'"),
        Token::Prefix(_) => "a unary operator".into(),
        Token::Binary(_) => "a binary operator".into(),
        Token::Open => "'('".into(),
        Token::Close => "')'".into(),
        Token::End => "the end of the formula".into(),
    }
}

/// Parses `input` into a formula of `store`, reading it as Spot does.
pub fn parse(store: &mut Store, input: &str) -> Result<FormulaId, ParseError> {
    parse_with(store, input, Dialect::Spot)
}

/// Parses `input` into a formula of `store`, reading unparenthesised
/// operators as `dialect` does.
pub fn parse_with(
    store: &mut Store,
    input: &str,
    dialect: Dialect,
) -> Result<FormulaId, ParseError> {
    parse_impl(store, input, dialect, None)
}

/// Parses `input` as [`parse_with`] does, except that a whole word for which
/// `declared` holds is an atom: in a mission, a region, group, robot or
/// class named `G1`, `Gate`, `X2`, `U` or `1` is that name, never operators.
/// Team atoms (`R1@q5`, `q>=2`) read as usual.
pub fn parse_declared(
    store: &mut Store,
    input: &str,
    dialect: Dialect,
    declared: &dyn Fn(&str) -> bool,
) -> Result<FormulaId, ParseError> {
    parse_impl(store, input, dialect, Some(declared))
}

fn parse_impl(
    store: &mut Store,
    input: &str,
    dialect: Dialect,
    names: Option<&dyn Fn(&str) -> bool>,
) -> Result<FormulaId, ParseError> {
    let mut lexer = Lexer {
        input,
        pos: 0,
        names,
    };
    let mut machine = Machine {
        store,
        input,
        out: Vec::new(),
    };
    let mut ops: Vec<Op> = Vec::new();
    let mut want_operand = true;
    loop {
        let (token, at) = lexer.next_token()?;
        if want_operand {
            match token {
                Token::Atom(name) => {
                    let f = machine.store.atom(&name);
                    machine.out.push(Item::Formula(f));
                    want_operand = false;
                }
                Token::Const(b) => {
                    let f = machine.store.constant(b);
                    machine.out.push(Item::Formula(f));
                    want_operand = false;
                }
                Token::Prefix(p) => ops.push(Op::Prefix(p, at)),
                Token::Open => ops.push(Op::Open(at)),
                Token::End if machine.out.is_empty() && ops.is_empty() => {
                    return Err(ParseError::new(input, at, "the formula is empty".into()));
                }
                other => {
                    return Err(ParseError::new(
                        input,
                        at,
                        format!(
                            "expected a formula (an atom, true, false, a unary operator or '('), found {}",
                            describe(&other)
                        ),
                    ))
                }
            }
            continue;
        }
        match token {
            Token::Binary(b) => {
                while let Some(top) = ops.last() {
                    let reduce = match *top {
                        Op::Prefix(..) => true,
                        Op::Binary(t, _) => {
                            let (top, _) = t.level(dialect);
                            let (new, right) = b.level(dialect);
                            top > new || (top == new && !right)
                        }
                        Op::Open(_) => false,
                    };
                    if !reduce {
                        break;
                    }
                    let op = ops.pop().expect("checked non-empty");
                    machine.apply(op)?;
                }
                ops.push(Op::Binary(b, at));
                want_operand = true;
            }
            Token::Close => loop {
                match ops.pop() {
                    Some(Op::Open(_)) => break,
                    Some(op) => machine.apply(op)?,
                    None => {
                        return Err(ParseError::new(
                            input,
                            at,
                            "this ')' has no matching '('".into(),
                        ))
                    }
                }
            },
            Token::End => {
                while let Some(op) = ops.pop() {
                    if let Op::Open(open) = op {
                        return Err(ParseError::new(
                            input,
                            open,
                            "this '(' is never closed".into(),
                        ));
                    }
                    machine.apply(op)?;
                }
                let f = machine.pop()?;
                debug_assert!(machine.out.is_empty());
                return Ok(f);
            }
            other => {
                return Err(ParseError::new(
                    input,
                    at,
                    format!(
                        "expected a binary operator, ')' or the end of the formula, found {}",
                        describe(&other)
                    ),
                ))
            }
        }
    }
}
