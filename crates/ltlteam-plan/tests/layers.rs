//! The tidy test of the layers: every crate's modules import one way only.
//!
//! It reads the source of every crate of the workspace, finds each file's
//! references to its own crate (`use crate::…` lines, `crate::a::b` paths
//! in code, `super::…`), and fails
//!
//! - on an import from a layer above the file's own, by the order that
//!   ARCHITECTURE.md states in its `layers` block (naming both files and
//!   the two layers);
//! - on any circle of imports between files, in every crate, listed or
//!   not (naming the files of the circle);
//! - on a top-level module of a listed crate that the order does not
//!   place (a new folder must say where it stands).
//!
//! Comments, the unit tests' `mod tests` and the crate root (which only
//! declares and re-exports) are not read.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The workspace's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// One crate's source: (path from the workspace root, text), every `.rs`
/// file under `src/`.
fn sources(krate: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut stack = vec![krate.join("src")];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(&p).expect("a readable source file");
                let rel = p
                    .strip_prefix(krate)
                    .expect("under the crate")
                    .to_string_lossy()
                    .replace('\\', "/");
                out.push((rel, text));
            }
        }
    }
    out.sort();
    out
}

/// The module path of a file (`src/fleet/router.rs` → `fleet::router`,
/// `src/check/mod.rs` → `check`); `None` for the crate root and binaries'
/// roots.
fn module_of(path: &str) -> Option<String> {
    let p = path.strip_prefix("src/")?.strip_suffix(".rs")?;
    if p == "lib" || p == "main" || p.starts_with("bin/") {
        return None;
    }
    let p = p.strip_suffix("/mod").unwrap_or(p);
    Some(p.replace('/', "::"))
}

/// The code of a file without comments and without its unit tests (each
/// `#[cfg(test)] mod … { … }` block).
fn code(text: &str) -> String {
    let mut text: String = text
        .lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mut from = 0;
    while let Some(k) = text[from..].find("#[cfg(test)]") {
        let at = from + k;
        let rest = text[at + "#[cfg(test)]".len()..].trim_start();
        let is_mod = rest.starts_with("mod ") || rest.starts_with("pub(crate) mod ");
        let open = text[at..].find('{').map(|i| at + i);
        let semi = text[at..].find(';').map(|i| at + i);
        match (is_mod, open) {
            (true, Some(o)) if semi.is_none_or(|s| s > o) => {
                let end = matching_brace(&text, o).map_or(text.len(), |e| e + 1);
                text.replace_range(at..end, "");
                from = at;
            }
            _ => from = at + 1,
        }
    }
    text
}

/// The module paths a file refers to (each as written, from the crate's
/// root): `crate::a::b::C`, the members of `crate::{a, b::c}`, and
/// `super::x` from `module`.
fn references(module: &str, code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    let word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let path_at = |mut i: usize| -> (Vec<String>, usize) {
        let mut parts = Vec::new();
        loop {
            let start = i;
            while i < bytes.len() && word(bytes[i]) {
                i += 1;
            }
            if i == start {
                break;
            }
            parts.push(code[start..i].to_owned());
            if code[i..].starts_with("::") && bytes.get(i + 2).is_some_and(|&c| word(c)) {
                i += 2;
            } else {
                break;
            }
        }
        (parts, i)
    };
    for (prefix, base) in [("crate::", Vec::new()), ("super::", parent(module))] {
        let mut from = 0;
        while let Some(k) = code[from..].find(prefix) {
            let at = from + k;
            from = at + prefix.len();
            if at > 0 && (word(bytes[at - 1]) || bytes[at - 1] == b':') {
                continue;
            }
            if code[from..].starts_with('{') {
                // A group: its members, each a path of its own.
                let end = matching_brace(code, from).unwrap_or(code.len());
                for member in split_group(&code[from + 1..end]) {
                    let (parts, _) = path_at_str(&member);
                    if !parts.is_empty() {
                        out.push([base.clone(), parts].concat());
                    }
                }
                continue;
            }
            let (parts, _) = path_at(from);
            if !parts.is_empty() {
                out.push([base.clone(), parts].concat());
            }
        }
    }
    out
}

fn parent(module: &str) -> Vec<String> {
    let mut parts: Vec<String> = module.split("::").map(str::to_owned).collect();
    parts.pop();
    parts
}

fn matching_brace(code: &str, open: usize) -> Option<usize> {
    let mut depth = 0;
    for (i, c) in code[open..].char_indices() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(open + i);
                }
            }
            _ => {}
        }
    }
    None
}

/// The members of a group `a, b::{c, d}, e::F`, nested groups flattened
/// to their prefix (`b`).
fn split_group(group: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0;
    let mut cur = String::new();
    for c in group.chars() {
        match c {
            '{' => {
                depth += 1;
            }
            '}' => depth -= 1,
            ',' if depth == 0 => out.push(std::mem::take(&mut cur)),
            _ if depth == 0 => cur.push(c),
            _ => {}
        }
    }
    out.push(cur);
    out.into_iter()
        .map(|m| m.trim().trim_end_matches("::").to_owned())
        .filter(|m| !m.is_empty() && m != "self")
        .collect()
}

fn path_at_str(s: &str) -> (Vec<String>, usize) {
    let parts: Vec<String> = s
        .split("::")
        .map(|p| p.split_whitespace().next().unwrap_or("").to_owned())
        .take_while(|p| !p.is_empty() && p.chars().all(|c| c.is_alphanumeric() || c == '_'))
        .collect();
    let n = parts.len();
    (parts, n)
}

/// A crate's layers as ARCHITECTURE.md states them: for each top-level
/// module, its layer's index (0 the lowest).
type Layers = BTreeMap<String, usize>;

/// The `layers` block of ARCHITECTURE.md: one line a crate,
/// `crate-name: a, b < c < d, e`, lowest first.
fn stated_layers(architecture: &str) -> BTreeMap<String, Layers> {
    let start = architecture
        .find("```layers\n")
        .expect("ARCHITECTURE.md has a ```layers block");
    let body = &architecture[start + "```layers\n".len()..];
    let body = &body[..body.find("```").expect("the layers block ends")];
    let mut out = BTreeMap::new();
    for line in body.lines().filter(|l| !l.trim().is_empty()) {
        let (krate, order) = line.split_once(':').expect("`crate: layers`");
        let mut layers = Layers::new();
        for (i, layer) in order.split('<').enumerate() {
            for m in layer.split(',') {
                layers.insert(m.trim().to_owned(), i);
            }
        }
        out.insert(krate.trim().to_owned(), layers);
    }
    out
}

/// What the check finds wrong in one crate, each a sentence.
fn violations(krate: &str, files: &[(String, String)], layers: Option<&Layers>) -> Vec<String> {
    let modules: BTreeMap<String, &str> = files
        .iter()
        .filter_map(|(p, _)| module_of(p).map(|m| (m, p.as_str())))
        .collect();
    let mut wrong = Vec::new();
    if let Some(layers) = layers {
        let tops: BTreeSet<&str> = modules
            .keys()
            .map(|m| m.split("::").next().unwrap_or(m))
            .collect();
        for top in tops {
            if top != "testing" && !layers.contains_key(top) {
                wrong.push(format!(
                    "{krate}: the module `{top}` has no layer: add it to the layers block of ARCHITECTURE.md"
                ));
            }
        }
    }
    // The graph of files.
    let mut edges: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for (path, text) in files {
        let Some(module) = module_of(path) else {
            continue;
        };
        if module == "testing" || module.starts_with("testing::") {
            continue;
        }
        let code = code(text);
        for r in references(&module, &code) {
            // The longest module the path names.
            let target = (1..=r.len())
                .rev()
                .map(|k| r[..k].join("::"))
                .find(|m| modules.contains_key(m));
            let Some(target) = target else {
                continue;
            };
            if target == module {
                continue;
            }
            let to = modules[&target];
            edges.entry(path.as_str()).or_default().insert(to);
            if let Some(layers) = layers {
                let top = |m: &str| m.split("::").next().unwrap_or(m).to_owned();
                let (a, b) = (top(&module), top(&target));
                if let (Some(&la), Some(&lb)) = (layers.get(&a), layers.get(&b)) {
                    if lb > la {
                        wrong.push(format!(
                            "{krate}: {path} (layer `{a}`) imports crate::{target} from {to} (layer `{b}`, above it): imports go down the layers of ARCHITECTURE.md"
                        ));
                    }
                }
            }
        }
    }
    for circle in circles(&edges) {
        wrong.push(format!(
            "{krate}: an import circle among {}",
            circle.join(", ")
        ));
    }
    wrong
}

/// The strongly connected components of more than one file, each as its
/// files in order.
fn circles<'a>(edges: &BTreeMap<&'a str, BTreeSet<&'a str>>) -> Vec<Vec<&'a str>> {
    let nodes: BTreeSet<&str> = edges
        .iter()
        .flat_map(|(a, bs)| std::iter::once(*a).chain(bs.iter().copied()))
        .collect();
    let reach = |from: &'a str| -> BTreeSet<&'a str> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from];
        while let Some(v) = stack.pop() {
            for &w in edges.get(v).into_iter().flatten() {
                if seen.insert(w) {
                    stack.push(w);
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&str, BTreeSet<&str>> = nodes.iter().map(|&v| (v, reach(v))).collect();
    let mut done = BTreeSet::new();
    let mut out = Vec::new();
    for &v in &nodes {
        if done.contains(v) || !reached[v].contains(v) {
            continue;
        }
        let mut comp: Vec<&str> = nodes
            .iter()
            .copied()
            .filter(|&w| reached[v].contains(w) && reached[w].contains(v))
            .collect();
        comp.sort();
        done.extend(comp.iter().copied());
        out.push(comp);
    }
    out
}

/// Every crate of the workspace.
fn crates() -> Vec<(String, PathBuf)> {
    let dir = root().join("crates");
    let mut out: Vec<(String, PathBuf)> = std::fs::read_dir(&dir)
        .expect("the crates folder")
        .flatten()
        .filter(|e| e.path().join("src").is_dir())
        .map(|e| (e.file_name().to_string_lossy().into_owned(), e.path()))
        .collect();
    out.sort();
    out
}

#[test]
fn imports_go_down_the_stated_layers_and_close_no_circle() {
    let architecture =
        std::fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let layers = stated_layers(&architecture);
    let all = crates();
    for name in layers.keys() {
        assert!(
            all.iter().any(|(c, _)| c == name),
            "ARCHITECTURE.md states layers for `{name}`, which is no crate of the workspace"
        );
    }
    let mut wrong = Vec::new();
    let mut read = 0;
    for (name, dir) in &all {
        let files = sources(dir);
        read += files.len();
        wrong.extend(violations(name, &files, layers.get(name)));
    }
    assert!(read > 100, "only {read} source files read");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The planted cases: an upward import, a circle within one layer, an
/// import by a group and by `super::`, and a module the order does not
/// place are each found, naming the files.
#[test]
fn the_check_finds_a_planted_upward_import_and_circle() {
    let layers = stated_layers("```layers\nx: base < model < top\n```\n");
    let x = &layers["x"];
    let file = |p: &str, t: &str| (p.to_owned(), t.to_owned());
    let clean = [
        file("src/lib.rs", "pub mod base; pub mod model; pub mod top;"),
        file("src/base.rs", "pub struct B;"),
        file("src/model/mod.rs", "pub mod a; pub mod b;"),
        file("src/model/a.rs", "use crate::base::B;\n// crate::top::T in a comment\n"),
        file("src/model/b.rs", "use super::a;\n"),
        file(
            "src/top.rs",
            "use crate::{base::B, model::{a, b}};\n#[cfg(test)]\nmod tests {\n    use crate::top;\n}\n",
        ),
    ];
    assert_eq!(violations("x", &clean, Some(x)), Vec::<String>::new());
    // An upward import after a unit test module, written as a path in code.
    let mut after_tests = clean.to_vec();
    after_tests[3] = file(
        "src/model/a.rs",
        "#[cfg(test)]\nmod tests {\n    use crate::top;\n}\nuse crate::top::T;\n",
    );
    let found = violations("x", &after_tests, Some(x));
    assert!(
        found.len() == 1 && found[0].contains("src/top.rs"),
        "{found:?}"
    );
    // An upward import, written as a path in code.
    let mut upward = clean.to_vec();
    upward[3] = file("src/model/a.rs", "fn f() { crate::top::run(); }\n");
    let found = violations("x", &upward, Some(x));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("src/model/a.rs") && found[0].contains("src/top.rs"),
        "{}",
        found[0]
    );
    assert!(found[0].contains("`model`") && found[0].contains("`top`"));
    // A circle inside one layer, by `super::` one way and a group the other.
    let mut circle = clean.to_vec();
    circle[3] = file("src/model/a.rs", "use crate::{base, model::b::C};\n");
    let found = violations("x", &circle, Some(x));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("circle among src/model/a.rs, src/model/b.rs"),
        "{}",
        found[0]
    );
    // A module with no layer.
    let mut unplaced = clean.to_vec();
    unplaced.push(file("src/extra.rs", ""));
    let found = violations("x", &unplaced, Some(x));
    assert!(
        found.len() == 1 && found[0].contains("`extra`"),
        "{found:?}"
    );
}
