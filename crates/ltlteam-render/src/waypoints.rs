//! Waypoints for robots: per robot, the position of each region of its plan
//! in map coordinates (a region's `at` point, else its polygon's centroid).

use crate::Drawing;
use ltlteam_env::Mission;
use std::fmt::Write;

/// One robot's waypoints: (region, x, y) for the prefix and the suffix.
pub type Route = (Vec<(String, f64, f64)>, Vec<(String, f64, f64)>);

/// The waypoints of every robot, in robot order.
pub fn routes(mission: &Mission, drawing: &Drawing) -> Result<Vec<Route>, String> {
    let env = &mission.environment;
    let position = |name: &str| -> Result<(String, f64, f64), String> {
        let r = env
            .regions
            .iter()
            .find(|r| r.name == name)
            .ok_or_else(|| format!("the plan names an unknown region '{name}'"))?;
        let p = match (&r.at, &r.polygon) {
            (Some(p), _) => *p,
            (None, Some(poly)) => crate::layout::centroid(poly),
            (None, None) => {
                return Err(format!(
                    "the region '{name}' has no position: give it 'at' or 'polygon' in the mission"
                ))
            }
        };
        Ok((name.to_owned(), p[0], p[1]))
    };
    let part = |configs: &[Vec<String>], r: usize| -> Result<Vec<(String, f64, f64)>, String> {
        configs
            .iter()
            .map(|c| position(c.get(r).ok_or("a configuration lists too few regions")?))
            .collect()
    };
    (0..drawing.robots.len())
        .map(|r| Ok((part(&drawing.prefix, r)?, part(&drawing.suffix, r)?)))
        .collect()
}

/// The waypoints as CSV: `robot,part,step,region,x,y`.
pub fn to_csv(drawing: &Drawing, routes: &[Route]) -> String {
    let mut out = String::from("robot,part,step,region,x,y\n");
    let field = |s: &str| {
        if s.contains([',', '"', '\n']) {
            format!("\"{}\"", s.replace('"', "\"\""))
        } else {
            s.to_owned()
        }
    };
    for (name, (prefix, suffix)) in drawing.robots.iter().zip(routes) {
        for (part, points) in [("prefix", prefix), ("suffix", suffix)] {
            for (k, (region, x, y)) in points.iter().enumerate() {
                let _ = writeln!(out, "{},{part},{k},{},{x},{y}", field(name), field(region));
            }
        }
    }
    out
}
