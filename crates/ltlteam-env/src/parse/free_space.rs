//! `free_space:` environments: a polygon with holes, split into triangles.

use super::fields::{expect_seq, ring, Fields};
use crate::error::MissionError;
use crate::model::Environment;
use crate::polygons::Costs;
use crate::yaml::Node;

/// A free-space polygon with holes, split into triangles.
pub(super) fn parse_free_space(node: &Node, costs: Costs) -> Result<Environment, MissionError> {
    let f = Fields::read(node, &["polygon", "holes"], "free_space")?;
    let get = |key: &str| f.get(key);
    let outer = ring(
        get("polygon").ok_or_else(|| MissionError::at(node.pos, "free_space needs a 'polygon'"))?,
        "the polygon",
    )?;
    let holes = match get("holes") {
        Some(h) => expect_seq(h, "holes")?
            .iter()
            .map(|r| ring(r, "a hole"))
            .collect::<Result<Vec<_>, _>>()?,
        None => Vec::new(),
    };
    if outer.len() + holes.iter().map(Vec::len).sum::<usize>() > 100_000 {
        return Err(MissionError::at(
            node.pos,
            "the free space has more than 100,000 vertices",
        ));
    }
    crate::polygons::triangulate(&outer, &holes, costs).map_err(|e| MissionError::at(node.pos, e))
}

#[cfg(test)]
mod tests {
    use crate::{parse_mission, Mission, MissionError};

    fn mission(free_space: &str) -> Result<Mission, MissionError> {
        parse_mission(&format!(
            "environment:\n  free_space:\n{free_space}robots:\n  - {{name: R1, start: t0}}\ntask: G F t1\n"
        ))
    }

    #[test]
    fn a_hall_with_a_pillar_is_split_into_connected_triangles() {
        let m = mission(
            "    polygon: [[0, 0], [6, 0], [6, 6], [0, 6]]\n    holes:\n      - [[2, 2], [4, 2], [4, 4], [2, 4]]\n",
        )
        .unwrap();
        let e = &m.environment;
        assert!(e.regions.len() >= 8, "{} triangles", e.regions.len());
        assert!(e
            .regions
            .iter()
            .all(|r| r.polygon.as_ref().is_some_and(|p| p.len() == 3)));
        // Every triangle is reached from the first.
        let mut seen = vec![false; e.regions.len()];
        let mut stack = vec![0usize];
        while let Some(r) = stack.pop() {
            if !std::mem::replace(&mut seen[r], true) {
                stack.extend(e.adjacency[r].iter().map(|(n, _)| n.index()));
            }
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn free_space_mistakes_are_named() {
        let e = mission("    holes: []\n").err().unwrap();
        assert_eq!(e.message, "free_space needs a 'polygon'");
        let e = mission("    polygon: [[0, 0], [1, 0]]\n").err().unwrap();
        assert_eq!(e.message, "the polygon needs at least 3 distinct points");
        let e = mission("    polygon: [[0, 0], [1, 0], [1, 1]]\n    hole: []\n")
            .err()
            .unwrap();
        assert_eq!(e.message, "unknown key 'hole' in free_space");
    }
}
