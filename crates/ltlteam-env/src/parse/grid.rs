//! `grid:` environments: a MovingAI map or a ROS map_server map, made
//! regions by the grid backend, with names for cells.

use super::fields::{check_name, expect_map, expect_str, lookup, region_ref, Fields};
use crate::error::MissionError;
use crate::grid::{Grid, GridOptions, RosThresholds};
use crate::model::Environment;
use crate::yaml::{self, Node, Value};

/// A ROS map_server map: its yaml (image, resolution, origin, thresholds,
/// negate) and the PGM image it names, relative to the yaml.
fn parse_ros(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Grid, MissionError> {
    let name = expect_str(node, "the ROS map")?;
    let at = |msg: String| MissionError::at(node.pos, format!("in the ROS map '{name}': {msg}"));
    let bytes = load(name).map_err(|e| MissionError::at(node.pos, e))?;
    let text = String::from_utf8(bytes).map_err(|_| at("the yaml is not UTF-8 text".into()))?;
    let doc = yaml::parse(&text).map_err(|e| {
        at(format!(
            "line {}, column {}: {}",
            e.pos.line, e.pos.column, e.message
        ))
    })?;
    if !matches!(doc.value, Value::Map(_)) {
        return Err(at("the yaml must be a mapping".into()));
    }
    let get = |key: &str| lookup(&doc, key);
    let num = |key: &str| -> Result<f64, MissionError> {
        let v = get(key).ok_or_else(|| at(format!("'{key}' is missing")))?;
        v.as_str()
            .and_then(|t| t.trim().parse::<f64>().ok())
            .filter(|x| x.is_finite())
            .ok_or_else(|| at(format!("'{key}' must be a number")))
    };
    let image = get("image")
        .and_then(Node::as_str)
        .ok_or_else(|| at("'image' is missing".into()))?;
    let resolution = num("resolution")?;
    if resolution <= 0.0 {
        return Err(at("'resolution' must be greater than 0".into()));
    }
    let origin = match get("origin").map(|o| &o.value) {
        Some(Value::Seq(xs)) if xs.len() >= 2 => {
            let c = |n: &Node| {
                n.as_str()
                    .and_then(|t| t.trim().parse::<f64>().ok())
                    .filter(|x| x.is_finite())
            };
            match (c(&xs[0]), c(&xs[1])) {
                (Some(x), Some(y)) => [x, y],
                _ => return Err(at("'origin' must be [x, y, yaw] numbers".into())),
            }
        }
        _ => return Err(at("'origin' must be [x, y, yaw]".into())),
    };
    let negate = match get("negate").and_then(Node::as_str) {
        None | Some("0") | Some("false") => false,
        Some("1") | Some("true") => true,
        Some(other) => return Err(at(format!("'negate' must be 0 or 1, found '{other}'"))),
    };
    let t = RosThresholds {
        occupied: num("occupied_thresh")?,
        free: num("free_thresh")?,
        negate,
    };
    if !(0.0..=1.0).contains(&t.free) || !(0.0..=1.0).contains(&t.occupied) || t.free > t.occupied {
        return Err(at(
            "the thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1".into(),
        ));
    }
    // The image is relative to the yaml.
    let image_path = if image.starts_with('/') {
        image.to_owned()
    } else {
        match name.rfind('/') {
            Some(i) => format!("{}/{image}", &name[..i]),
            None => image.to_owned(),
        }
    };
    let pixels = load(&image_path).map_err(&at)?;
    crate::grid::ros_grid(&pixels, resolution, origin, t)
        .map_err(|e| at(format!("the image '{image}': {e}")))
}

pub(super) fn parse_grid(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Environment, MissionError> {
    let f = Fields::read(
        node,
        &["map", "ros", "block", "connectivity", "names"],
        "the grid",
    )?;
    let get = |key: &str| f.get(key);
    let (map_node, grid) = match (get("map"), get("ros")) {
        (Some(m), None) => {
            let name = expect_str(m, "the map")?;
            let bytes = load(name).map_err(|e| MissionError::at(m.pos, e))?;
            let text = String::from_utf8(bytes)
                .map_err(|_| MissionError::at(m.pos, format!("the map '{name}' is not text")))?;
            let grid = crate::grid::parse_movingai(&text).map_err(|e| {
                MissionError::at(
                    m.pos,
                    format!(
                        "in the map '{name}', line {}, column {}: {}",
                        e.line, e.column, e.message
                    ),
                )
            })?;
            (m, grid)
        }
        (None, Some(r)) => (r, parse_ros(r, load)?),
        (Some(_), Some(r)) => {
            return Err(MissionError::at(
                r.pos,
                "give either 'map' (MovingAI) or 'ros' (map_server yaml), not both",
            ))
        }
        (None, None) => {
            return Err(MissionError::at(
                node.pos,
                "the grid needs a 'map' (MovingAI .map) or a 'ros' (map_server .yaml) file",
            ))
        }
    };
    let name = expect_str(map_node, "the map")?;
    let block = match get("block") {
        Some(b) => match b.as_str().and_then(|t| t.parse::<usize>().ok()) {
            Some(k) if (1..=1024).contains(&k) => k,
            _ => {
                return Err(MissionError::at(
                    b.pos,
                    "block must be a whole number of cells from 1 to 1024",
                ))
            }
        },
        None => 1,
    };
    let connectivity = match get("connectivity") {
        Some(c) => match c.as_str() {
            Some("4") => 4,
            Some("8") => 8,
            _ => return Err(MissionError::at(c.pos, "connectivity must be 4 or 8")),
        },
        None => 4,
    };
    let mut env = crate::grid::environment(
        &grid,
        GridOptions {
            block,
            connectivity,
        },
    );
    // Names for cells: `names: {dock: c0_0}` renames a cell's region.
    if let Some(names) = get("names") {
        for (k, v) in expect_map(names, "names")? {
            let new = expect_str(k, "a name")?;
            check_name(k.pos, new, "the name")?;
            let id = region_ref(&env, v, &format!("the name '{new}'"))?;
            if env.region(new).is_some() {
                return Err(MissionError::at(
                    k.pos,
                    format!("'{new}' is already the name of a region"),
                ));
            }
            env.regions[id.index()].name = new.to_owned();
            env.reindex();
        }
    }
    if env.regions.is_empty() {
        return Err(MissionError::at(
            map_node.pos,
            format!("the map '{name}' has no free cell (or no block whose cells are all free)"),
        ));
    }
    if env.regions.len() > u16::MAX as usize {
        return Err(MissionError::at(
            map_node.pos,
            format!(
                "the map gives {} regions; at most {} are supported (use a larger block)",
                env.regions.len(),
                u16::MAX
            ),
        ));
    }
    Ok(env)
}

#[cfg(test)]
mod tests {
    use crate::{parse_mission_with, Mission, MissionError};

    const MAP: &str = "type octile\nheight 2\nwidth 3\nmap\n..@\n...\n";

    fn mission(grid: &str, task: &str) -> Result<Mission, MissionError> {
        let text = format!(
            "environment:\n  grid: {{{grid}}}\nrobots:\n  - {{name: R1, start: c0_0}}\ntask: {task}\n"
        );
        parse_mission_with(&text, &|name: &str| {
            match name {
            "m.map" => Ok(MAP.as_bytes().to_vec()),
            "maps/r.yaml" => Ok(b"image: r.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\nnegate: 0\n".to_vec()),
            "maps/r.pgm" => Ok(b"P2\n2 1\n255\n255 0\n".to_vec()),
            other => Err(format!("cannot read '{other}'")),
        }
        })
    }

    #[test]
    fn movingai_maps_give_cells_with_names() {
        let m = mission("map: m.map, names: {dock: c2_1}", "G F dock").unwrap();
        let e = &m.environment;
        assert_eq!(e.regions.len(), 5);
        assert!(e.region("dock").is_some());
        assert!(e.region("c2_1").is_none());
        let m = mission("map: m.map, connectivity: 8", "G F c1_1").unwrap();
        assert!(m.environment.edges.len() > 5);
    }

    #[test]
    fn ros_maps_are_read_relative_to_their_yaml() {
        let m = mission("ros: maps/r.yaml", "G F c0_0").unwrap();
        assert_eq!(m.environment.regions.len(), 1);
    }

    #[test]
    fn grid_mistakes_are_named() {
        let e = mission("map: m.map, connectivity: 6", "G F c0_0")
            .err()
            .unwrap();
        assert_eq!(e.message, "connectivity must be 4 or 8");
        let e = mission("map: m.map, block: 0", "G F c0_0").err().unwrap();
        assert_eq!(
            e.message,
            "block must be a whole number of cells from 1 to 1024"
        );
        let e = mission("block: 2", "G F c0_0").err().unwrap();
        assert!(
            e.message.starts_with("the grid needs a 'map'"),
            "{}",
            e.message
        );
        let e = mission("map: m.map, ros: maps/r.yaml", "G F c0_0")
            .err()
            .unwrap();
        assert!(e.message.starts_with("give either 'map'"), "{}", e.message);
        let e = mission("map: none.map", "G F c0_0").err().unwrap();
        assert_eq!(e.message, "cannot read 'none.map'");
        let e = mission("map: m.map, names: {dock: c2_0}", "G F dock")
            .err()
            .unwrap();
        assert_eq!(e.message, "unknown region 'c2_0' in the name 'dock'");
        assert!(e.help.unwrap().contains("blocked cell"));
    }
}
