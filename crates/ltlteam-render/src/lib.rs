//! Pictures of plans, and waypoints for robots: one module a writer
//! ([`svg()`] in `svg.rs`, [`html()`] in `html.rs`, [`waypoints`]), over
//! the shared layout (`layout.rs`) and page geometry (`canvas.rs`).
//!
//! [`svg()`] draws the workspace (region polygons, or
//! points, or a deterministic graph layout when the mission has no
//! geometry), groups in colour, and each robot's path with step numbers,
//! the prefix solid and the suffix dashed. The output is a string; the
//! caller writes it.

mod canvas;
mod html;
mod layout;
mod svg;
pub mod waypoints;

pub use html::html;
pub use svg::svg;

use ltlteam_env::Mission;

/// A plan to draw: regions by name, one list per configuration in robot
/// order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Drawing {
    /// Robot names.
    pub robots: Vec<String>,
    /// Configurations before the cycle.
    pub prefix: Vec<Vec<String>>,
    /// The cycle.
    pub suffix: Vec<Vec<String>>,
    /// For a revised plan, the configurations the team went through
    /// before it (drawn grey).
    pub history: Vec<Vec<String>>,
    /// Regions blocked by a revision (crossed out).
    pub blocked: Vec<String>,
    /// Passages closed by a revision (crossed out).
    pub closed: Vec<[String; 2]>,
    /// Regions the task forbids everyone (hatched).
    pub forbidden: Vec<String>,
}

/// The Okabe–Ito palette, safe for colour-blind readers.
pub(crate) const PALETTE: [&str; 8] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000",
];

/// Robot `r`'s colour: by class when the mission has classes, else its own.
pub(crate) fn robot_colour(mission: &Mission, drawing: &Drawing, r: usize) -> &'static str {
    if mission.declares_classes {
        let class = mission
            .robots
            .iter()
            .find(|x| x.name == drawing.robots[r])
            .map_or(0, |x| x.class.index());
        PALETTE[class % PALETTE.len()]
    } else {
        PALETTE[r % PALETTE.len()]
    }
}

/// Robot `r`'s legend entry: its name, and its class when there are some.
pub(crate) fn robot_label(mission: &Mission, drawing: &Drawing, r: usize) -> String {
    let name = &drawing.robots[r];
    match mission.robots.iter().find(|x| &x.name == name) {
        Some(x) if mission.declares_classes => {
            format!("{name} ({})", mission.classes[x.class.index()].name)
        }
        _ => name.clone(),
    }
}

pub(crate) const WIDTH: f64 = 800.0;
pub(crate) const MARGIN: f64 = 40.0;

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
