//! Readers of the mission file's nodes shared by every section: mappings
//! with checked keys, lists, names, numbers, points, polygon rings and
//! region references, each failing with the node's position.

use crate::error::{suggest, MissionError};
use crate::model::{Environment, RegionId, COST_SCALE};
use crate::yaml::{Node, Pos, Value};

pub(crate) fn expect_map<'n>(
    node: &'n Node,
    what: &str,
) -> Result<&'n [(Node, Node)], MissionError> {
    match &node.value {
        Value::Map(items) => Ok(items),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be a mapping, found {}", node.kind()),
        )),
    }
}

pub(crate) fn expect_seq<'n>(node: &'n Node, what: &str) -> Result<&'n [Node], MissionError> {
    match &node.value {
        Value::Seq(items) => Ok(items),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be a list, found {}", node.kind()),
        )),
    }
}

pub(crate) fn expect_str<'n>(node: &'n Node, what: &str) -> Result<&'n str, MissionError> {
    node.as_str().ok_or_else(|| {
        MissionError::at(
            node.pos,
            format!("{what} must be a name, found {}", node.kind()),
        )
    })
}

/// Names that the task could not write: a region, group, robot or class
/// name with `@` or `>=` would read as a team atom (`R1@q5`, `q>=2`).
pub(crate) fn check_name(pos: Pos, name: &str, what: &str) -> Result<(), MissionError> {
    if name.contains('@') || name.contains(">=") {
        return Err(MissionError::at(
            pos,
            format!("{what} '{name}' contains '@' or '>=', which the task reads as a team atom (R1@q5, q>=2)"),
        )
        .help(Some(format!(
            "rename it, say to '{}'",
            name.replace('@', "_at_").replace(">=", "_ge_")
        ))));
    }
    Ok(())
}

/// A mapping's entries, its keys checked against the allowed ones (with a
/// suggestion for a near miss) and for duplicates.
pub(crate) struct Fields<'n> {
    /// The mapping's node, for errors about a missing key.
    pub node: &'n Node,
    entries: Vec<(&'n str, &'n Node)>,
}

impl<'n> Fields<'n> {
    /// Reads `node` as a mapping whose keys are among `allowed`.
    pub fn read(node: &'n Node, allowed: &[&str], what: &str) -> Result<Fields<'n>, MissionError> {
        Fields::of(node, expect_map(node, what)?, allowed, what)
    }

    /// The entries `items` of the mapping `node`, keys checked.
    pub fn of(
        node: &'n Node,
        items: &'n [(Node, Node)],
        allowed: &[&str],
        what: &str,
    ) -> Result<Fields<'n>, MissionError> {
        let mut entries: Vec<(&str, &Node)> = Vec::new();
        for (k, v) in items {
            let key = expect_str(k, "a key")?;
            if !allowed.contains(&key) {
                return Err(
                    MissionError::at(k.pos, format!("unknown key '{key}' in {what}")).help(
                        suggest(key, allowed.iter().copied())
                            .or_else(|| Some(format!("the keys are: {}", allowed.join(", ")))),
                    ),
                );
            }
            if entries.iter().any(|(o, _)| *o == key) {
                return Err(MissionError::at(
                    k.pos,
                    format!("'{key}' is given twice in {what}"),
                ));
            }
            entries.push((key, v));
        }
        Ok(Fields { node, entries })
    }

    /// The value of `key`, if given.
    pub fn get(&self, key: &str) -> Option<&'n Node> {
        self.entries
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| *v)
    }

    /// The value of `key`, or `missing` at the mapping's position.
    pub fn require(&self, key: &str, missing: &str) -> Result<&'n Node, MissionError> {
        self.get(key)
            .ok_or_else(|| MissionError::at(self.node.pos, missing.to_owned()))
    }

    /// The entries in file order.
    pub fn iter(&self) -> impl Iterator<Item = (&'n str, &'n Node)> + '_ {
        self.entries.iter().copied()
    }
}

/// The value of `key` in a mapping whose other keys are not checked (a
/// foreign document: GeoJSON, a ROS map's yaml).
pub(crate) fn lookup<'n>(node: &'n Node, key: &str) -> Option<&'n Node> {
    match &node.value {
        Value::Map(items) => items
            .iter()
            .find(|(k, _)| k.as_str() == Some(key))
            .map(|(_, v)| v),
        _ => None,
    }
}

pub(crate) fn number(node: &Node, what: &str) -> Result<f64, MissionError> {
    let text = expect_str(node, what)?;
    let x: f64 = text.trim().parse().map_err(|_| {
        MissionError::at(node.pos, format!("{what} must be a number, found '{text}'"))
    })?;
    if !x.is_finite() {
        return Err(MissionError::at(
            node.pos,
            format!("{what} must be a finite number, found '{text}'"),
        ));
    }
    Ok(x)
}

/// A positive quantity in thousandths.
pub(crate) fn positive_fixed(node: &Node, what: &str) -> Result<u64, MissionError> {
    let x = number(node, what)?;
    if x <= 0.0 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} must be greater than 0, found {x}"),
        ));
    }
    if x > 1e12 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} is too large ({x}); keep it below 10^12"),
        ));
    }
    let scaled = (x * COST_SCALE as f64).round() as u64;
    if scaled == 0 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} {x} is below the resolution of 0.001"),
        ));
    }
    Ok(scaled)
}

pub(crate) fn point(node: &Node, what: &str) -> Result<[f64; 2], MissionError> {
    let items = expect_seq(node, what)?;
    if items.len() != 2 {
        return Err(MissionError::at(node.pos, format!("{what} must be [x, y]")));
    }
    Ok([
        number(&items[0], "a coordinate")?,
        number(&items[1], "a coordinate")?,
    ])
}

pub(crate) fn boolean(node: &Node, what: &str) -> Result<bool, MissionError> {
    match node.as_str() {
        Some("true") => Ok(true),
        Some("false") => Ok(false),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be true or false"),
        )),
    }
}

pub(crate) fn region_ref(
    env: &Environment,
    node: &Node,
    what: &str,
) -> Result<RegionId, MissionError> {
    let name = expect_str(node, what)?;
    env.region(name).ok_or_else(|| {
        MissionError::at(node.pos, format!("unknown region '{name}' in {what}"))
            .help(env.explain_unknown(name))
    })
}

/// A polygon ring of at least 3 distinct [x, y] points (a closing repeat of
/// the first point dropped).
pub(crate) fn ring(node: &Node, what: &str) -> Result<Vec<[f64; 2]>, MissionError> {
    let mut pts = expect_seq(node, what)?
        .iter()
        .map(|p| match &p.value {
            // GeoJSON positions may carry a third coordinate.
            Value::Seq(xs) if xs.len() >= 2 => Ok([
                number(&xs[0], "a coordinate")?,
                number(&xs[1], "a coordinate")?,
            ]),
            _ => Err(MissionError::at(
                p.pos,
                format!("{what} must list [x, y] points"),
            )),
        })
        .collect::<Result<Vec<_>, _>>()?;
    if pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    if pts.len() < 3 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} needs at least 3 distinct points"),
        ));
    }
    Ok(pts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::yaml;

    fn node(text: &str) -> Node {
        yaml::parse(text).expect("valid YAML")
    }

    #[test]
    fn fields_refuse_unknown_keys_with_a_suggestion() {
        let n = node("{name: R1, stat: q0}");
        let e = Fields::read(&n, &["name", "start"], "a robot")
            .err()
            .unwrap();
        assert_eq!(e.message, "unknown key 'stat' in a robot");
        assert_eq!(e.help.as_deref(), Some("did you mean 'start'?"));
        assert_eq!(e.pos.map(|p| (p.line, p.column)), Some((1, 12)));
    }

    #[test]
    fn fields_refuse_a_key_given_twice_and_find_the_others() {
        let n = node("name: a\nname: b\n");
        let e = Fields::read(&n, &["name"], "a region").err().unwrap();
        assert_eq!(e.message, "'name' is given twice in a region");
        assert_eq!(e.pos.map(|p| p.line), Some(2));
        let n = node("{name: a, stay: false}");
        let f = Fields::read(&n, &["name", "stay"], "a region").unwrap();
        assert_eq!(f.get("stay").and_then(Node::as_str), Some("false"));
        assert!(f.get("at").is_none());
        let keys: Vec<&str> = f.iter().map(|(k, _)| k).collect();
        assert_eq!(keys, ["name", "stay"]);
        let e = f
            .require("polygon", "a region needs a polygon")
            .err()
            .unwrap();
        assert_eq!(e.message, "a region needs a polygon");
    }

    #[test]
    fn fixed_point_amounts_are_checked_and_scaled() {
        assert_eq!(positive_fixed(&node("1.5"), "a cost").unwrap(), 1500);
        for (text, message) in [
            ("0", "a cost must be greater than 0, found 0"),
            ("-2", "a cost must be greater than 0, found -2"),
            ("0.0001", "a cost 0.0001 is below the resolution of 0.001"),
            (
                "2e12",
                "a cost is too large (2000000000000); keep it below 10^12",
            ),
            ("abc", "a cost must be a number, found 'abc'"),
            ("inf", "a cost must be a finite number, found 'inf'"),
        ] {
            assert_eq!(
                positive_fixed(&node(text), "a cost").err().unwrap().message,
                message
            );
        }
    }

    #[test]
    fn points_booleans_and_rings() {
        assert_eq!(point(&node("[1, 2.5]"), "at").unwrap(), [1.0, 2.5]);
        assert_eq!(
            point(&node("[1]"), "at").err().unwrap().message,
            "at must be [x, y]"
        );
        assert!(boolean(&node("true"), "stay").unwrap());
        assert_eq!(
            boolean(&node("yes"), "stay").err().unwrap().message,
            "stay must be true or false"
        );
        // A closing repeat of the first point is dropped; a third coordinate ignored.
        let r = ring(&node("[[0,0],[1,0,5],[1,1],[0,0]]"), "a ring").unwrap();
        assert_eq!(r, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]);
        assert_eq!(
            ring(&node("[[0,0],[1,0],[0,0]]"), "a ring")
                .err()
                .unwrap()
                .message,
            "a ring needs at least 3 distinct points"
        );
    }

    #[test]
    fn names_that_read_as_team_atoms_are_refused() {
        let e = check_name(Pos { line: 3, column: 4 }, "R1@q", "the robot").unwrap_err();
        assert!(e.message.contains("reads as a team atom"), "{}", e.message);
        assert_eq!(e.help.as_deref(), Some("rename it, say to 'R1_at_q'"));
        assert!(check_name(Pos { line: 1, column: 1 }, "dock_2", "the region").is_ok());
    }

    #[test]
    fn lookup_reads_foreign_mappings() {
        let n = node("{type: Feature, name: x}");
        assert_eq!(lookup(&n, "name").and_then(Node::as_str), Some("x"));
        assert!(lookup(&n, "other").is_none());
        assert!(lookup(&node("[1, 2]"), "name").is_none());
    }
}
