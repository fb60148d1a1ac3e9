//! The `environment:` section: which kind it is (a region graph, a grid
//! map, GeoJSON polygons or a free-space polygon, each read by its own
//! module), and the groups every kind may add.

use super::fields::{check_name, expect_map, expect_seq, expect_str, number, region_ref, Fields};
use super::free_space::parse_free_space;
use super::geojson::parse_geojson;
use super::graph::parse_graph;
use super::grid::parse_grid;
use crate::error::MissionError;
use crate::model::{Environment, Group};
use crate::polygons::Costs;
use crate::yaml::Node;

pub(super) fn parse_environment(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Environment, MissionError> {
    let f = Fields::read(
        node,
        &[
            "regions",
            "edges",
            "groups",
            "grid",
            "geojson",
            "free_space",
            "tolerance",
            "costs",
        ],
        "the environment",
    )?;
    let get = |key: &str| f.get(key);
    let sources: Vec<(&str, &Node)> = ["regions", "grid", "geojson", "free_space"]
        .iter()
        .filter_map(|&k| get(k).map(|v| (k, v)))
        .collect();
    if sources.len() > 1 {
        return Err(MissionError::at(
            sources[1].1.pos,
            format!(
                "the environment has both '{}' and '{}'; give one",
                sources[0].0, sources[1].0
            ),
        ));
    }
    let polygon_source = get("geojson").or(get("free_space"));
    if polygon_source.is_none() {
        for key in ["tolerance", "costs"] {
            if let Some(v) = get(key) {
                return Err(MissionError::at(
                    v.pos,
                    format!("'{key}' applies to geojson and free_space environments"),
                ));
            }
        }
    }
    if let Some(src) = polygon_source {
        let tolerance = match get("tolerance") {
            Some(t) => {
                let x = number(t, "tolerance")?;
                if x < 0.0 {
                    return Err(MissionError::at(t.pos, "tolerance must not be negative"));
                }
                x
            }
            None => 1e-6,
        };
        let costs = match get("costs").map(|c| (c, c.as_str())) {
            None => Costs::Unit,
            Some((_, Some("unit"))) => Costs::Unit,
            Some((_, Some("distance"))) => Costs::Distance,
            Some((c, _)) => {
                return Err(MissionError::at(
                    c.pos,
                    "costs must be 'unit' or 'distance'",
                ))
            }
        };
        if get("edges").is_some() {
            return Err(MissionError::at(
                src.pos,
                "adjacency comes from the polygons; remove 'edges'",
            ));
        }
        let mut env = if get("geojson").is_some() {
            parse_geojson(src, load, tolerance, costs)?
        } else {
            parse_free_space(src, costs)?
        };
        if let Some(groups) = get("groups") {
            parse_groups(&mut env, groups)?;
        }
        return Ok(env);
    }
    if let Some(grid) = get("grid") {
        if let Some(other) = get("edges") {
            return Err(MissionError::at(
                other.pos,
                "an environment with a grid takes its regions and edges from the map",
            ));
        }
        let mut env = parse_grid(grid, load)?;
        if let Some(groups) = get("groups") {
            parse_groups(&mut env, groups)?;
        }
        return Ok(env);
    }
    let regions = get("regions")
        .ok_or_else(|| MissionError::at(node.pos, "the environment has no 'regions'"))?;
    let mut env = parse_graph(regions, get("edges"))?;
    if let Some(groups) = get("groups") {
        parse_groups(&mut env, groups)?;
    }
    Ok(env)
}

fn parse_groups(env: &mut Environment, groups: &Node) -> Result<(), MissionError> {
    for (k, v) in expect_map(groups, "groups")? {
        let name = expect_str(k, "a group name")?.to_owned();
        check_name(k.pos, &name, "the group")?;
        if env.region(&name).is_some() {
            return Err(MissionError::at(
                k.pos,
                format!("the group '{name}' has the name of a region"),
            ));
        }
        if env.groups.iter().any(|g| g.name == name) {
            return Err(MissionError::at(
                k.pos,
                format!("the group '{name}' is defined twice"),
            ));
        }
        let mut regions = Vec::new();
        for r in expect_seq(v, "a group")? {
            let id = region_ref(env, r, &format!("the group '{name}'"))?;
            if !regions.contains(&id) {
                regions.push(id);
            }
        }
        regions.sort_unstable();
        env.groups.push(Group { name, regions });
    }

    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::{parse_mission, Environment, MissionError};

    const ROBOT: &str = "robots:\n  - {name: R1, start: a}\ntask: G F a\n";

    fn env(section: &str) -> Result<Environment, MissionError> {
        parse_mission(&format!("environment:\n{section}{ROBOT}")).map(|m| m.environment)
    }

    fn message(section: &str) -> String {
        env(section).expect_err("an error").message
    }

    #[test]
    fn a_graph_with_costs_groups_and_region_details() {
        let e = env(
            "  regions:\n    - a\n    - {name: b, stay: false, at: [1, 2]}\n    - c\n  edges: [[a, b, 2], [b, c]]\n  groups: {ends: [c, a, c]}\n",
        )
        .unwrap();
        let (a, b, c) = (
            e.region("a").unwrap(),
            e.region("b").unwrap(),
            e.region("c").unwrap(),
        );
        assert_eq!(e.move_cost(a, b), Some(2000));
        assert_eq!(e.move_cost(c, b), Some(1000));
        assert_eq!(e.move_cost(a, c), None);
        assert!(!e.regions[b.index()].stay);
        assert_eq!(e.regions[b.index()].at, Some([1.0, 2.0]));
        assert_eq!(e.groups.len(), 1);
        assert_eq!(e.groups[0].regions, vec![a, c]);
    }

    #[test]
    fn graph_mistakes_are_named() {
        assert_eq!(
            message("  regions: [a, b]\n  edges: [[a, b], [b, a]]\n"),
            "the edge between 'b' and 'a' is given twice"
        );
        assert!(message("  regions: [a, a]\n").contains("'a' is defined twice"));
        assert!(message("  regions: [a]\n  edges: [[a, a]]\n")
            .starts_with("the edge joins 'a' to itself"));
        assert_eq!(
            message("  regions: [a, b]\n  edges: [[a, b, 1, 2]]\n"),
            "an edge is [region, region] or [region, region, cost]"
        );
        assert_eq!(
            message("  regions: []\n"),
            "the environment needs at least one region"
        );
        assert_eq!(message("  edges: []\n"), "the environment has no 'regions'");
        assert_eq!(
            message("  regions: [a]\n  groups: {a: [a]}\n"),
            "the group 'a' has the name of a region"
        );
        assert_eq!(
            message("  regions: [a]\n  tolerance: 1\n"),
            "'tolerance' applies to geojson and free_space environments"
        );
        assert_eq!(
            message("  regions: [a]\n  grid: {map: m.map}\n"),
            "the environment has both 'regions' and 'grid'; give one"
        );
        let e = env("  regions: [a, b]\n  edges: [[a, d]]\n").err().unwrap();
        assert_eq!(e.message, "unknown region 'd' in an edge");
        assert_eq!(e.pos.map(|p| p.line), Some(3));
    }
}
