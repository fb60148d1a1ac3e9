//! Printers: Spot syntax, Spin/LTL2BA syntax and Unicode.
//!
//! Every binary or n-ary subformula that stands under another operator is
//! parenthesised, so the output never depends on precedence and parsing it
//! gives the same formula back (for Spin syntax, an equivalent one: Spin has
//! no `W`, `M` or `xor`, which are rewritten).

use crate::formula::{FormulaId, Node, Store};

/// The syntax a formula is printed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// Spot: `! X F G & | -> <-> xor U R W M`.
    Spot,
    /// Spin and LTL2BA: `! X <> [] && || -> <-> U V`.
    Spin,
    /// The symbols of the literature: `¬ ○ ◇ □ ∧ ∨ → ↔ ⊕ U R W M`.
    Unicode,
}

struct Symbols {
    not: &'static str,
    next: &'static str,
    finally: &'static str,
    globally: &'static str,
    and: &'static str,
    or: &'static str,
    implies: &'static str,
    equiv: &'static str,
    xor: &'static str,
    release: &'static str,
}

fn symbols(syntax: Syntax) -> Symbols {
    match syntax {
        Syntax::Spot => Symbols {
            not: "!",
            next: "X",
            finally: "F",
            globally: "G",
            and: " & ",
            or: " | ",
            implies: " -> ",
            equiv: " <-> ",
            xor: " xor ",
            release: " R ",
        },
        Syntax::Spin => Symbols {
            not: "!",
            next: "X ",
            finally: "<>",
            globally: "[]",
            and: " && ",
            or: " || ",
            implies: " -> ",
            equiv: " <-> ",
            xor: " xor ",
            release: " V ",
        },
        Syntax::Unicode => Symbols {
            not: "¬",
            next: "○",
            finally: "◇",
            globally: "□",
            and: " ∧ ",
            or: " ∨ ",
            implies: " → ",
            equiv: " ↔ ",
            xor: " ⊕ ",
            release: " R ",
        },
    }
}

/// Whether `name` can be printed bare (not quoted) as an atom.
pub fn is_plain_atom(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !matches!(name, "true" | "false" | "xor")
}

fn write_atom(out: &mut String, name: &str) {
    if is_plain_atom(name) {
        out.push_str(name);
    } else {
        out.push('"');
        for c in name.chars() {
            if c == '"' || c == '\\' {
                out.push('\\');
            }
            out.push(c);
        }
        out.push('"');
    }
}

impl Store {
    /// Prints `f` in the given syntax.
    pub fn print(&self, f: FormulaId, syntax: Syntax) -> String {
        let mut out = String::new();
        self.print_into(&mut out, f, syntax, &symbols(syntax), false);
        out
    }

    /// Prints `f` in Spot syntax.
    pub fn to_spot(&self, f: FormulaId) -> String {
        self.print(f, Syntax::Spot)
    }

    fn print_into(
        &self,
        out: &mut String,
        f: FormulaId,
        syntax: Syntax,
        s: &Symbols,
        nested: bool,
    ) {
        let node = self.node(f);
        let compound = matches!(node, Node::And(_) | Node::Or(_)) || node.binary().is_some();
        let paren = nested && compound;
        if paren {
            out.push('(');
        }
        match node {
            Node::True => out.push_str("true"),
            Node::False => out.push_str("false"),
            Node::Atom(a) => write_atom(out, self.atom_name(*a)),
            Node::Not(a) | Node::Next(a) | Node::Finally(a) | Node::Globally(a) => {
                out.push_str(match node {
                    Node::Not(_) => s.not,
                    Node::Next(_) => s.next,
                    Node::Finally(_) => s.finally,
                    _ => s.globally,
                });
                // `Xa` would lex as `X` `a` anyway, but `X Fa` reads better
                // than `XFa` only in Spin's own style; keep Spot's compact form.
                self.print_into(out, *a, syntax, s, true);
            }
            Node::And(xs) | Node::Or(xs) => {
                let sep = if matches!(node, Node::And(_)) {
                    s.and
                } else {
                    s.or
                };
                for (i, &x) in xs.iter().enumerate() {
                    if i > 0 {
                        out.push_str(sep);
                    }
                    self.print_into(out, x, syntax, s, true);
                }
            }
            _ => {
                let (a, b) = node.binary().expect("binary node");
                let op = match node {
                    Node::Implies(..) => s.implies,
                    Node::Equiv(..) => s.equiv,
                    Node::Until(..) => " U ",
                    Node::Release(..) => s.release,
                    Node::Xor(..) if syntax != Syntax::Spin => s.xor,
                    Node::WeakUntil(..) if syntax != Syntax::Spin => " W ",
                    Node::StrongRelease(..) if syntax != Syntax::Spin => " M ",
                    Node::Xor(..) => {
                        // !(a <-> b)
                        out.push_str("!(");
                        self.print_into(out, a, syntax, s, true);
                        out.push_str(s.equiv);
                        self.print_into(out, b, syntax, s, true);
                        out.push(')');
                        if paren {
                            out.push(')');
                        }
                        return;
                    }
                    Node::WeakUntil(..) => {
                        // (a U b) || [](a)
                        out.push('(');
                        self.print_into(out, a, syntax, s, true);
                        out.push_str(" U ");
                        self.print_into(out, b, syntax, s, true);
                        out.push(')');
                        out.push_str(s.or);
                        out.push_str(s.globally);
                        self.print_into(out, a, syntax, s, true);
                        if paren {
                            out.push(')');
                        }
                        return;
                    }
                    _ => {
                        // a M b == b U (a && b)
                        self.print_into(out, b, syntax, s, true);
                        out.push_str(" U (");
                        self.print_into(out, a, syntax, s, true);
                        out.push_str(s.and);
                        self.print_into(out, b, syntax, s, true);
                        out.push(')');
                        if paren {
                            out.push(')');
                        }
                        return;
                    }
                };
                self.print_into(out, a, syntax, s, true);
                out.push_str(op);
                self.print_into(out, b, syntax, s, true);
            }
        }
        if paren {
            out.push(')');
        }
    }
}

impl Store {
    /// A copy of `f` in a fresh store, built in an order that depends only on
    /// the formula's structure, not on the history of this store. Algorithms
    /// whose result depends on IDs (such as the order of the operands of
    /// `&`) run on this copy, so that the same formula always gives the same
    /// result.
    pub fn canonical_copy(&self, f: FormulaId) -> (Store, FormulaId) {
        let mut text: rustc_hash::FxHashMap<FormulaId, String> = Default::default();
        let s = symbols(Syntax::Spot);
        for g in self.subformulas(f) {
            let node = self.node(g);
            let wrap = |t: &String, k: FormulaId| -> String {
                let n = self.node(k);
                if matches!(n, Node::And(_) | Node::Or(_)) || n.binary().is_some() {
                    format!("({t})")
                } else {
                    t.clone()
                }
            };
            let t = match node {
                Node::True => "true".to_owned(),
                Node::False => "false".to_owned(),
                Node::Atom(a) => {
                    let mut out = String::new();
                    write_atom(&mut out, self.atom_name(*a));
                    out
                }
                Node::Not(a) | Node::Next(a) | Node::Finally(a) | Node::Globally(a) => {
                    let op = match node {
                        Node::Not(_) => s.not,
                        Node::Next(_) => s.next,
                        Node::Finally(_) => s.finally,
                        _ => s.globally,
                    };
                    format!("{op}{}", wrap(&text[a], *a))
                }
                Node::And(xs) | Node::Or(xs) => {
                    let mut parts: Vec<String> = xs.iter().map(|x| wrap(&text[x], *x)).collect();
                    parts.sort();
                    parts.join(if matches!(node, Node::And(_)) {
                        s.and
                    } else {
                        s.or
                    })
                }
                _ => {
                    let (a, b) = node.binary().expect("binary");
                    let op = match node {
                        Node::Implies(..) => s.implies,
                        Node::Equiv(..) => s.equiv,
                        Node::Xor(..) => s.xor,
                        Node::Until(..) => " U ",
                        Node::Release(..) => s.release,
                        Node::WeakUntil(..) => " W ",
                        _ => " M ",
                    };
                    format!("{}{op}{}", wrap(&text[&a], a), wrap(&text[&b], b))
                }
            };
            text.insert(g, t);
        }
        let mut fresh = Store::new();
        let g = crate::parse(&mut fresh, &text[&f]).expect("printed formulas parse back");
        (fresh, g)
    }
}
