//! Region-graph environments: `regions` (names, or mappings with `stay`,
//! `polygon` and `at`) and `edges` (`[a, b]` or `[a, b, cost]`).

use super::fields::{
    boolean, check_name, expect_seq, expect_str, point, positive_fixed, region_ref, Fields,
};
use crate::error::MissionError;
use crate::model::{Environment, Region, RegionId, COST_SCALE};
use crate::yaml::{Node, Value};

/// The regions of `regions_node` and the edges of `edges`.
pub(super) fn parse_graph(
    regions_node: &Node,
    edges: Option<&Node>,
) -> Result<Environment, MissionError> {
    let mut env = Environment::new(Vec::new(), Vec::new(), None);
    let region_items = expect_seq(regions_node, "regions")?;
    if region_items.len() > u16::MAX as usize {
        return Err(MissionError::at(
            regions_node.pos,
            format!(
                "the environment lists {} regions; at most {} are supported",
                region_items.len(),
                u16::MAX
            ),
        ));
    }
    let mut seen: rustc_hash::FxHashSet<String> = Default::default();
    for item in region_items {
        let (name_node, region) = match &item.value {
            Value::Scalar { text, .. } => (
                item,
                Region {
                    name: text.clone(),
                    stay: true,
                    polygon: None,
                    at: None,
                },
            ),
            Value::Map(items) => {
                let f = Fields::of(item, items, &["name", "stay", "polygon", "at"], "a region")?;
                let name_node = f.require("name", "a region needs a name")?;
                let mut r = Region {
                    name: expect_str(name_node, "a region's name")?.to_owned(),
                    stay: true,
                    polygon: None,
                    at: None,
                };
                for (k, v) in f.iter() {
                    match k {
                        "stay" => r.stay = boolean(v, "stay")?,
                        "at" => r.at = Some(point(v, "at")?),
                        "polygon" => {
                            let pts = expect_seq(v, "a polygon")?
                                .iter()
                                .map(|p| point(p, "a polygon vertex"))
                                .collect::<Result<Vec<_>, _>>()?;
                            if pts.len() < 3 {
                                return Err(MissionError::at(
                                    v.pos,
                                    "a polygon needs at least 3 vertices",
                                ));
                            }
                            r.polygon = Some(pts);
                        }
                        _ => {}
                    }
                }
                (name_node, r)
            }
            Value::Seq(_) => {
                return Err(MissionError::at(
                    item.pos,
                    "a region is a name or a mapping with a name",
                ))
            }
        };
        if region.name.is_empty() {
            return Err(MissionError::at(
                name_node.pos,
                "a region name cannot be empty",
            ));
        }
        check_name(name_node.pos, &region.name, "the region")?;
        if !seen.insert(region.name.clone()) {
            return Err(MissionError::at(
                name_node.pos,
                format!("the region '{}' is defined twice", region.name),
            ));
        }
        env.regions.push(region);
    }
    env.reindex();
    if env.regions.is_empty() {
        return Err(MissionError::at(
            regions_node.pos,
            "the environment needs at least one region",
        ));
    }
    if env.regions.len() > u16::MAX as usize {
        return Err(MissionError::at(
            regions_node.pos,
            format!("at most {} regions are supported", u16::MAX),
        ));
    }
    env.adjacency = vec![Vec::new(); env.regions.len()];
    if let Some(edges) = edges {
        for item in expect_seq(edges, "edges")? {
            let (a, b, cost) = edge_item(&env, item, "an edge", &|_, _| Ok(()))?;
            if env.adjacency[a.index()].iter().any(|(r, _)| *r == b) {
                return Err(given_twice(&env, item, a, b, ""));
            }
            env.adjacency[a.index()].push((b, cost));
            env.adjacency[b.index()].push((a, cost));
            env.edges.push((a, b, cost));
        }
    }
    for adj in &mut env.adjacency {
        adj.sort_unstable();
    }
    Ok(env)
}

/// One edge `[a, b]` or `[a, b, cost]`: its ends (each checked by `may`)
/// and its cost in thousandths.
pub(super) fn edge_item(
    env: &Environment,
    item: &Node,
    what: &str,
    may: &dyn Fn(&Node, RegionId) -> Result<(), MissionError>,
) -> Result<(RegionId, RegionId, u64), MissionError> {
    let parts = expect_seq(item, "an edge")?;
    if !(2..=3).contains(&parts.len()) {
        return Err(MissionError::at(
            item.pos,
            "an edge is [region, region] or [region, region, cost]",
        ));
    }
    let a = region_ref(env, &parts[0], what)?;
    may(&parts[0], a)?;
    let b = region_ref(env, &parts[1], what)?;
    may(&parts[1], b)?;
    if a == b {
        return Err(MissionError::at(
            item.pos,
            format!(
                "the edge joins '{}' to itself; staying is allowed unless the region says stay: false",
                env.regions[a.index()].name
            ),
        ));
    }
    let cost = match parts.get(2) {
        Some(c) => positive_fixed(c, "an edge's cost")?,
        None => COST_SCALE,
    };
    Ok((a, b, cost))
}

/// The error for an edge between `a` and `b` listed twice (`whose`: where,
/// such as " in the class 'drone'", or empty).
pub(super) fn given_twice(
    env: &Environment,
    item: &Node,
    a: RegionId,
    b: RegionId,
    whose: &str,
) -> MissionError {
    MissionError::at(
        item.pos,
        format!(
            "the edge between '{}' and '{}' is given twice{whose}",
            env.regions[a.index()].name,
            env.regions[b.index()].name
        ),
    )
}
