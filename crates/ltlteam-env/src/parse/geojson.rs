//! `geojson:` environments: a FeatureCollection of named polygons, made a
//! partition by the polygon backend.

use super::fields::{check_name, expect_seq, expect_str, lookup, ring};
use crate::error::MissionError;
use crate::model::Environment;
use crate::polygons::Costs;
use crate::yaml::{self, Node, Pos};

/// A GeoJSON FeatureCollection of polygons, each with a `name` property.
pub(super) fn parse_geojson(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
    tolerance: f64,
    costs: Costs,
) -> Result<Environment, MissionError> {
    let file = expect_str(node, "the GeoJSON file")?;
    let at = |p: Pos, msg: String| {
        MissionError::at(
            node.pos,
            format!("in '{file}' at line {}, column {}: {msg}", p.line, p.column),
        )
    };
    let bytes = load(file).map_err(|e| MissionError::at(node.pos, e))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| MissionError::at(node.pos, format!("'{file}' is not UTF-8 text")))?;
    let doc = yaml::parse(&text).map_err(|e| at(e.pos, e.message))?;
    let field = lookup;
    if field(&doc, "type").and_then(Node::as_str) != Some("FeatureCollection") {
        return Err(at(doc.pos, "expected a FeatureCollection".into()));
    }
    let features = field(&doc, "features")
        .ok_or_else(|| at(doc.pos, "the collection has no 'features'".into()))?;
    let mut named: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    let mut seen: rustc_hash::FxHashSet<String> = Default::default();
    for f in expect_seq(features, "features").map_err(|e| at(features.pos, e.message))? {
        let props = field(f, "properties")
            .ok_or_else(|| at(f.pos, "a feature has no 'properties'".into()))?;
        let name = field(props, "name")
            .and_then(|n| n.as_str().map(str::to_owned))
            .ok_or_else(|| at(props.pos, "a feature has no 'name' property".into()))?;
        if !seen.insert(name.clone()) {
            return Err(at(f.pos, format!("two features are named '{name}'")));
        }
        check_name(props.pos, &name, "the region").map_err(|e| at(props.pos, e.message))?;
        let geometry = field(f, "geometry")
            .ok_or_else(|| at(f.pos, format!("the feature '{name}' has no geometry")))?;
        if field(geometry, "type").and_then(Node::as_str) != Some("Polygon") {
            return Err(at(
                geometry.pos,
                format!("the feature '{name}' is not a Polygon"),
            ));
        }
        let coords = field(geometry, "coordinates").ok_or_else(|| {
            at(
                geometry.pos,
                format!("the polygon '{name}' has no coordinates"),
            )
        })?;
        let rings = expect_seq(coords, "coordinates").map_err(|e| at(coords.pos, e.message))?;
        let outer = rings
            .first()
            .ok_or_else(|| at(coords.pos, format!("the polygon '{name}' has no ring")))?;
        named.push((
            name,
            ring(outer, "a polygon ring").map_err(|e| at(e.pos.unwrap_or(outer.pos), e.message))?,
        ));
    }
    if named.is_empty() {
        return Err(at(features.pos, "the collection has no polygon".into()));
    }
    if named.len() > u16::MAX as usize {
        return Err(at(
            features.pos,
            format!("at most {} regions are supported", u16::MAX),
        ));
    }
    crate::polygons::partition(named, tolerance, costs)
        .map_err(|e| MissionError::at(node.pos, format!("in '{file}': {e}")))
}

#[cfg(test)]
mod tests {
    use crate::{parse_mission_with, Mission, MissionError};

    fn feature(name: &str, x: u32) -> String {
        format!(
            "{{\"type\": \"Feature\", \"properties\": {{\"name\": \"{name}\"}}, \"geometry\": {{\"type\": \"Polygon\", \"coordinates\": [[[{x}, 0], [{}, 0], [{}, 1], [{x}, 1], [{x}, 0]]]}}}}",
            x + 1,
            x + 1
        )
    }

    fn mission(collection: String) -> Result<Mission, MissionError> {
        let text = "environment:\n  geojson: rooms.geojson\nrobots:\n  - {name: R1, start: a}\ntask: G F b\n";
        parse_mission_with(text, &move |_| Ok(collection.clone().into_bytes()))
    }

    #[test]
    fn touching_polygons_are_adjacent() {
        let m = mission(format!(
            "{{\"type\": \"FeatureCollection\", \"features\": [{}, {}, {}]}}",
            feature("a", 0),
            feature("b", 1),
            feature("c", 5)
        ))
        .unwrap();
        let e = &m.environment;
        let (a, b, c) = (
            e.region("a").unwrap(),
            e.region("b").unwrap(),
            e.region("c").unwrap(),
        );
        assert!(e.move_cost(a, b).is_some());
        assert!(e.move_cost(a, c).is_none());
        assert!(e.regions[a.index()].polygon.is_some());
    }

    #[test]
    fn geojson_mistakes_say_where_in_the_file() {
        let e = mission("{\"type\": \"Feature\"}".into()).err().unwrap();
        assert_eq!(
            e.message,
            "in 'rooms.geojson' at line 1, column 1: expected a FeatureCollection"
        );
        let e = mission(format!(
            "{{\"type\": \"FeatureCollection\",\n \"features\": [{}, {}]}}",
            feature("a", 0),
            feature("a", 1)
        ))
        .err()
        .unwrap();
        assert!(
            e.message.contains("two features are named 'a'"),
            "{}",
            e.message
        );
        assert!(e.message.contains("line 2"), "{}", e.message);
        let e = mission("{\"type\": \"FeatureCollection\", \"features\": []}".into())
            .err()
            .unwrap();
        assert!(
            e.message.ends_with("the collection has no polygon"),
            "{}",
            e.message
        );
    }
}
