//! The Hanoi Omega-Automata format (HOA v1): a writer, and a reader for
//! automata with Büchi (or trivial) acceptance, state- or transition-based,
//! with explicit labels.

use crate::buchi::{Buchi, Edge, State, StateId};
use crate::cube::{Cube, MAX_ATOMS};
use crate::reduce::clean_edges;
use std::fmt;

/// A cube as text: literals joined by `and`, atoms by name or (with
/// `by_index` false) as in the given names.
pub(crate) fn label_text(
    c: Cube,
    atoms: &[String],
    and: &str,
    not: &str,
    truth: &str,
    quote: bool,
) -> String {
    if c.is_true() {
        return truth.to_owned();
    }
    let mut parts = Vec::new();
    for (i, a) in atoms.iter().enumerate() {
        let name = if quote && !ltlteam_ltl::is_plain_atom(a) {
            format!("\"{a}\"")
        } else {
            a.clone()
        };
        if c.pos >> i & 1 == 1 {
            parts.push(name);
        } else if c.neg >> i & 1 == 1 {
            parts.push(format!("{not}{name}"));
        }
    }
    parts.join(and)
}

pub(crate) fn hoa_label(c: Cube, atoms: usize) -> String {
    if c.is_true() {
        return "t".into();
    }
    let mut parts = Vec::new();
    for i in 0..atoms {
        if c.pos >> i & 1 == 1 {
            parts.push(i.to_string());
        } else if c.neg >> i & 1 == 1 {
            parts.push(format!("!{i}"));
        }
    }
    parts.join("&")
}

/// The automaton in HOA v1, state-based Büchi acceptance.
pub fn to_hoa(ba: &Buchi, name: &str) -> String {
    let mut out = String::from("HOA: v1\n");
    out.push_str(&format!("name: \"{}\"\n", escape(name)));
    out.push_str(&format!(
        "States: {}\nStart: {}\n",
        ba.states.len(),
        ba.initial.0
    ));
    out.push_str(&format!("AP: {}", ba.atoms.len()));
    for a in &ba.atoms {
        out.push_str(&format!(" \"{}\"", escape(a)));
    }
    out.push_str("\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n");
    out.push_str("properties: trans-labels explicit-labels state-acc\n--BODY--\n");
    for (i, s) in ba.states.iter().enumerate() {
        out.push_str(&format!(
            "State: {i}{}\n",
            if s.accepting { " {0}" } else { "" }
        ));
        for e in &s.edges {
            out.push_str(&format!(
                "[{}] {}\n",
                hoa_label(e.label, ba.atoms.len()),
                e.target.0
            ));
        }
    }
    out.push_str("--END--\n");
    out
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// An error in a HOA text: where and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HoaError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for HoaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.column, self.message
        )
    }
}

impl std::error::Error for HoaError {}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Header(String),
    Ident(String),
    Str(String),
    Int(u64),
    Alias(String),
    Sym(char),
    Body,
    End,
}

struct Lexer<'a> {
    text: &'a str,
    pos: usize,
}

impl Lexer<'_> {
    fn position(&self, offset: usize) -> (usize, usize) {
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let col = before[before.rfind('\n').map_or(0, |i| i + 1)..]
            .chars()
            .count()
            + 1;
        (line, col)
    }

    fn error(&self, offset: usize, message: impl Into<String>) -> HoaError {
        let (line, column) = self.position(offset);
        HoaError {
            line,
            column,
            message: message.into(),
        }
    }

    fn next(&mut self) -> Result<Option<(Tok, usize)>, HoaError> {
        let bytes = self.text.as_bytes();
        loop {
            while self.pos < bytes.len() && (bytes[self.pos] as char).is_ascii_whitespace() {
                self.pos += 1;
            }
            if self.text[self.pos..].starts_with("/*") {
                match self.text[self.pos + 2..].find("*/") {
                    Some(i) => self.pos += i + 4,
                    None => return Err(self.error(self.pos, "this comment is never closed")),
                }
                continue;
            }
            break;
        }
        let start = self.pos;
        if start >= bytes.len() {
            return Ok(None);
        }
        let rest = &self.text[start..];
        for (kw, tok) in [("--BODY--", Tok::Body), ("--END--", Tok::End)] {
            if rest.starts_with(kw) {
                self.pos += kw.len();
                return Ok(Some((tok, start)));
            }
        }
        let c = rest.chars().next().expect("not at end");
        if c == '"' {
            let mut s = String::new();
            let mut chars = rest.char_indices().skip(1);
            while let Some((i, ch)) = chars.next() {
                match ch {
                    '"' => {
                        self.pos += i + 1;
                        return Ok(Some((Tok::Str(s), start)));
                    }
                    '\\' => {
                        if let Some((_, e)) = chars.next() {
                            s.push(e);
                        }
                    }
                    _ => s.push(ch),
                }
            }
            return Err(self.error(start, "this string is never closed"));
        }
        if c.is_ascii_digit() {
            let len = rest
                .find(|c: char| !c.is_ascii_digit())
                .unwrap_or(rest.len());
            self.pos += len;
            let n = rest[..len]
                .parse()
                .map_err(|_| self.error(start, "this number is too large"))?;
            return Ok(Some((Tok::Int(n), start)));
        }
        let ident_len = |s: &str| {
            s.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '-'))
                .unwrap_or(s.len())
        };
        if c == '@' {
            let len = ident_len(&rest[1..]);
            self.pos += 1 + len;
            return Ok(Some((Tok::Alias(rest[1..1 + len].to_owned()), start)));
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let len = ident_len(rest);
            self.pos += len;
            let word = rest[..len].to_owned();
            if self.text[self.pos..].starts_with(':') {
                self.pos += 1;
                return Ok(Some((Tok::Header(word), start)));
            }
            return Ok(Some((Tok::Ident(word), start)));
        }
        if "[]{}()&|!".contains(c) {
            self.pos += 1;
            return Ok(Some((Tok::Sym(c), start)));
        }
        Err(self.error(
            start,
            format!("unexpected character '{}'", c.escape_debug()),
        ))
    }
}

/// A label expression.
#[derive(Clone, Debug)]
enum Expr {
    Const(bool),
    Ap(usize),
    Not(Box<Expr>),
    // Flat lists, so that long chains do not nest.
    And(Vec<Expr>),
    Or(Vec<Expr>),
}

/// The label as a disjunction of cubes.
fn to_cubes(e: &Expr, negate: bool) -> Result<Vec<Cube>, ()> {
    const MAX_CUBES: usize = 1 << 16;
    match (e, negate) {
        (Expr::Const(b), n) => Ok(if *b != n { vec![Cube::TRUE] } else { vec![] }),
        (Expr::Ap(i), n) => Ok(vec![Cube::literal(*i, !n)]),
        (Expr::Not(x), n) => to_cubes(x, !n),
        (Expr::And(xs), false) | (Expr::Or(xs), true) => {
            let mut out = vec![Cube::TRUE];
            for x in xs {
                let cx = to_cubes(x, negate)?;
                let mut next = Vec::new();
                for a in &out {
                    for b in &cx {
                        if let Some(z) = a.and(*b) {
                            next.push(z);
                        }
                    }
                }
                next.sort_unstable();
                next.dedup();
                if next.len() > MAX_CUBES {
                    return Err(());
                }
                out = next;
                if out.is_empty() {
                    break;
                }
            }
            Ok(out)
        }
        (Expr::Or(xs), false) | (Expr::And(xs), true) => {
            let mut out = Vec::new();
            for x in xs {
                out.extend(to_cubes(x, negate)?);
                if out.len() > MAX_CUBES {
                    return Err(());
                }
            }
            out.sort_unstable();
            out.dedup();
            Ok(out)
        }
    }
}

const MAX_LABEL_DEPTH: usize = 200;

struct Parser<'a> {
    lexer: Lexer<'a>,
    peeked: Option<(Tok, usize)>,
    aliases: Vec<(String, Expr)>,
    ap_count: usize,
}

impl Parser<'_> {
    fn peek(&mut self) -> Result<Option<&(Tok, usize)>, HoaError> {
        if self.peeked.is_none() {
            self.peeked = self.lexer.next()?;
        }
        Ok(self.peeked.as_ref())
    }

    fn bump(&mut self) -> Result<Option<(Tok, usize)>, HoaError> {
        self.peek()?;
        Ok(self.peeked.take())
    }

    fn here(&mut self) -> usize {
        match self.peek() {
            Ok(Some((_, at))) => *at,
            _ => self.lexer.text.len(),
        }
    }

    fn expect_int(&mut self, what: &str) -> Result<u64, HoaError> {
        match self.bump()? {
            Some((Tok::Int(n), _)) => Ok(n),
            Some((_, at)) => Err(self.lexer.error(at, format!("expected {what}"))),
            None => Err(self.lexer.error(
                self.lexer.text.len(),
                format!("expected {what}, found the end"),
            )),
        }
    }

    fn expr(&mut self, depth: usize) -> Result<Expr, HoaError> {
        let mut parts = vec![self.conj(depth)?];
        while matches!(self.peek()?, Some((Tok::Sym('|'), _))) {
            self.bump()?;
            parts.push(self.conj(depth)?);
        }
        Ok(if parts.len() == 1 {
            parts.pop().expect("one part")
        } else {
            Expr::Or(parts)
        })
    }

    fn conj(&mut self, depth: usize) -> Result<Expr, HoaError> {
        let mut parts = vec![self.atom(depth)?];
        while matches!(self.peek()?, Some((Tok::Sym('&'), _))) {
            self.bump()?;
            parts.push(self.atom(depth)?);
        }
        Ok(if parts.len() == 1 {
            parts.pop().expect("one part")
        } else {
            Expr::And(parts)
        })
    }

    fn atom(&mut self, depth: usize) -> Result<Expr, HoaError> {
        let at = self.here();
        if depth > MAX_LABEL_DEPTH {
            return Err(self.lexer.error(at, "this label is nested too deeply"));
        }
        match self.bump()? {
            Some((Tok::Int(n), at)) => {
                let i = n as usize;
                if i >= self.ap_count {
                    return Err(self.lexer.error(
                        at,
                        format!("atom {n} is not declared (AP: has {})", self.ap_count),
                    ));
                }
                Ok(Expr::Ap(i))
            }
            Some((Tok::Ident(w), _)) if w == "t" => Ok(Expr::Const(true)),
            Some((Tok::Ident(w), _)) if w == "f" => Ok(Expr::Const(false)),
            Some((Tok::Alias(a), at)) => self
                .aliases
                .iter()
                .find(|(n, _)| *n == a)
                .map(|(_, e)| e.clone())
                .ok_or_else(|| self.lexer.error(at, format!("alias @{a} is not defined"))),
            Some((Tok::Sym('!'), _)) => Ok(Expr::Not(Box::new(self.atom(depth + 1)?))),
            Some((Tok::Sym('('), _)) => {
                let e = self.expr(depth + 1)?;
                match self.bump()? {
                    Some((Tok::Sym(')'), _)) => Ok(e),
                    _ => Err(self.lexer.error(at, "this '(' is never closed")),
                }
            }
            _ => Err(self.lexer.error(
                at,
                "expected a label: an atom number, t, f, !, ( or an alias",
            )),
        }
    }

    fn acc_sets(&mut self) -> Result<Vec<u64>, HoaError> {
        let mut sets = Vec::new();
        if matches!(self.peek()?, Some((Tok::Sym('{'), _))) {
            self.bump()?;
            loop {
                match self.bump()? {
                    Some((Tok::Int(n), _)) => sets.push(n),
                    Some((Tok::Sym('}'), _)) => break,
                    Some((_, at)) => {
                        return Err(self
                            .lexer
                            .error(at, "expected an acceptance set number or '}'"))
                    }
                    None => {
                        return Err(self.lexer.error(
                            self.lexer.text.len(),
                            "an acceptance set list is never closed",
                        ))
                    }
                }
            }
        }
        Ok(sets)
    }
}

/// Reads one automaton from HOA text. Supported: `Acceptance: 1 Inf(0)` or
/// `0 t`, state- or transition-based marks, explicit labels, aliases, one or
/// more `Start:` lines (several become one fresh initial state).
pub fn parse_hoa(text: &str) -> Result<Buchi, HoaError> {
    let mut p = Parser {
        lexer: Lexer { text, pos: 0 },
        peeked: None,
        aliases: Vec::new(),
        ap_count: 0,
    };
    let mut states: Option<usize> = None;
    let mut starts: Vec<u64> = Vec::new();
    let mut atoms: Vec<String> = Vec::new();
    let mut all_accepting = false;
    let mut saw_version = false;
    let mut saw_ap = false;
    loop {
        let Some((tok, at)) = p.bump()? else {
            return Err(p.lexer.error(text.len(), "the text ends before --BODY--"));
        };
        match tok {
            Tok::Body => break,
            Tok::Header(h) if h == "HOA" => match p.bump()? {
                Some((Tok::Ident(v), _)) if v == "v1" => saw_version = true,
                _ => return Err(p.lexer.error(at, "only HOA v1 is supported")),
            },
            Tok::Header(h) if h == "States" => {
                if states.is_some() {
                    return Err(p.lexer.error(at, "States: is given twice"));
                }
                states = Some(p.expect_int("a number of states")? as usize)
            }
            Tok::Header(h) if h == "Start" => {
                starts.push(p.expect_int("a start state")?);
                if matches!(p.peek()?, Some((Tok::Sym('&'), _))) {
                    let at = p.here();
                    return Err(p.lexer.error(
                        at,
                        "alternating automata (conjunctive starts) are not supported",
                    ));
                }
            }
            Tok::Header(h) if h == "AP" => {
                if saw_ap {
                    return Err(p.lexer.error(at, "AP: is given twice"));
                }
                saw_ap = true;
                let n = p.expect_int("the number of atoms")? as usize;
                if n > MAX_ATOMS {
                    return Err(p
                        .lexer
                        .error(at, format!("{n} atoms; at most {MAX_ATOMS} are supported")));
                }
                for _ in 0..n {
                    match p.bump()? {
                        Some((Tok::Str(s), _)) => atoms.push(s),
                        _ => {
                            return Err(p.lexer.error(
                                at,
                                format!("AP: declares {n} atoms but lists fewer names"),
                            ))
                        }
                    }
                }
                p.ap_count = n;
            }
            Tok::Header(h) if h == "Alias" => {
                let name = match p.bump()? {
                    Some((Tok::Alias(a), _)) => a,
                    _ => return Err(p.lexer.error(at, "expected an alias name like @a")),
                };
                let e = p.expr(0)?;
                p.aliases.push((name, e));
            }
            Tok::Header(h) if h == "Acceptance" => {
                let n = p.expect_int("the number of acceptance sets")?;
                let cond_at = p.here();
                let mut cond = String::new();
                while let Some((t, _)) = p.peek()? {
                    if matches!(t, Tok::Header(_) | Tok::Body) {
                        break;
                    }
                    let (t, _) = p.bump()?.expect("peeked");
                    cond.push_str(&match t {
                        Tok::Ident(w) => w,
                        Tok::Int(i) => i.to_string(),
                        Tok::Sym(c) => c.to_string(),
                        _ => "?".into(),
                    });
                }
                match (n, cond.as_str()) {
                    (1, "Inf(0)") => {}
                    (0, "t") => all_accepting = true,
                    _ => {
                        return Err(p.lexer.error(
                            cond_at,
                            format!("acceptance '{n} {cond}' is not supported; use Büchi (1 Inf(0)), for example with Spot's autfilt -B"),
                        ))
                    }
                }
            }
            Tok::Header(_) => {
                // Other headers (name, tool, properties, acc-name, ...): skip
                // their values.
                while let Some((t, _)) = p.peek()? {
                    if matches!(t, Tok::Header(_) | Tok::Body) {
                        break;
                    }
                    p.bump()?;
                }
            }
            _ => {
                return Err(p
                    .lexer
                    .error(at, "expected a header item such as States: or --BODY--"))
            }
        }
    }
    if !saw_version {
        return Err(p.lexer.error(0, "the text does not start with HOA: v1"));
    }
    let n = match states {
        Some(n) => n,
        None => return Err(p.lexer.error(0, "the header has no States: line")),
    };
    if n > 10_000_000 {
        return Err(p.lexer.error(0, "too many states"));
    }
    if starts.is_empty() {
        return Err(p.lexer.error(0, "the header has no Start: line"));
    }
    // (target, label, transition mark) per state, and state marks.
    let mut edges: Vec<Vec<(usize, Cube, bool)>> = vec![Vec::new(); n];
    let mut state_acc = vec![all_accepting; n];
    let mut current: Option<usize> = None;
    loop {
        let Some((tok, at)) = p.bump()? else {
            return Err(p
                .lexer
                .error(text.len(), "the body is never closed with --END--"));
        };
        match tok {
            Tok::End => break,
            Tok::Header(h) if h == "State" => {
                let s = p.expect_int("a state number")? as usize;
                if s >= n {
                    return Err(p
                        .lexer
                        .error(at, format!("state {s} is out of range (States: {n})")));
                }
                if matches!(p.peek()?, Some((Tok::Str(_), _))) {
                    p.bump()?;
                }
                if !p.acc_sets()?.is_empty() {
                    state_acc[s] = true;
                }
                current = Some(s);
            }
            Tok::Sym('[') => {
                let Some(s) = current else {
                    return Err(p.lexer.error(at, "an edge before any State:"));
                };
                let label = p.expr(0)?;
                match p.bump()? {
                    Some((Tok::Sym(']'), _)) => {}
                    _ => return Err(p.lexer.error(at, "this '[' is never closed")),
                }
                let target = p.expect_int("a target state")? as usize;
                if target >= n {
                    return Err(p
                        .lexer
                        .error(at, format!("target {target} is out of range (States: {n})")));
                }
                let marked = !p.acc_sets()?.is_empty();
                let cubes = to_cubes(&label, false).map_err(|()| {
                    p.lexer.error(
                        at,
                        "this label has too many cubes in disjunctive normal form",
                    )
                })?;
                for c in cubes {
                    edges[s].push((target, c, marked || all_accepting));
                }
            }
            Tok::Int(_) => {
                return Err(p.lexer.error(
                    at,
                    "implicit labels are not supported; write each edge as [label] target",
                ))
            }
            _ => {
                return Err(p
                    .lexer
                    .error(at, "expected State:, an edge [label] target, or --END--"))
            }
        }
    }
    // Transition marks become state marks: state (q, 1) is entered by a
    // marked transition. Without transition marks only (q, 0) is used.
    let transition_based = edges.iter().flatten().any(|e| e.2) && !all_accepting;
    let copies = if transition_based { 2 } else { 1 };
    let id = |q: usize, flag: bool| 1 + q * copies + usize::from(flag && transition_based);
    let mut out: Vec<State> = vec![State::default(); 1 + n * copies];
    for q in 0..n {
        for flag in 0..copies {
            let s = &mut out[id(q, flag == 1)];
            s.accepting = if transition_based {
                flag == 1
            } else {
                state_acc[q]
            };
            s.edges = edges[q]
                .iter()
                .map(|&(t, c, m)| Edge {
                    label: c,
                    target: StateId(id(t, m) as u32),
                })
                .collect();
        }
    }
    // A fresh initial state with the union of the start states' edges.
    let mut init_edges: Vec<Edge> = Vec::new();
    for &s in &starts {
        let s = s as usize;
        if s >= n {
            return Err(p
                .lexer
                .error(0, format!("start state {s} is out of range (States: {n})")));
        }
        init_edges.extend(out[id(s, false)].edges.iter().copied());
    }
    out[0].edges = init_edges;
    for s in &mut out {
        clean_edges(&mut s.edges);
    }
    // One start state of a state-based automaton is the initial state
    // itself: a written automaton reads back with its own states.
    let initial = match starts.as_slice() {
        [s] if !transition_based => {
            out[0].edges.clear();
            StateId(id(*s as usize, false) as u32)
        }
        _ => StateId(0),
    };
    Ok(crate::reduce::trim(Buchi {
        atoms,
        states: out,
        initial,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_what_it_writes() {
        let mut store = ltlteam_ltl::Store::new();
        let f = ltlteam_ltl::parse(&mut store, "G F a & F G !b").unwrap();
        let ba = crate::translate(&store, f).unwrap();
        let back = parse_hoa(&to_hoa(&ba, "GFa & FG!b")).unwrap();
        assert_eq!(back.atoms, ba.atoms);
        for (p, c) in [
            (vec![], vec![1u64]),
            (vec![2], vec![1, 0]),
            (vec![], vec![3]),
        ] {
            assert_eq!(back.accepts_lasso(&p, &c), ba.accepts_lasso(&p, &c));
        }
    }

    #[test]
    fn errors_say_where() {
        let e = parse_hoa("HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0 & 3] 0\n--END--\n").unwrap_err();
        assert_eq!((e.line, e.column), (8, 6));
        assert!(e.message.contains("atom 3"), "{e}");
        let e = parse_hoa(
            "HOA: v1\nStates: 1\nStart: 0\nAcceptance: 2 Inf(0)&Inf(1)\n--BODY--\n--END--\n",
        )
        .unwrap_err();
        assert!(e.message.contains("not supported"), "{e}");
    }
}
