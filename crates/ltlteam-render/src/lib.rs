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
#[derive(Clone, Debug, Default, PartialEq)]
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
    /// Continuous traces under the controllers (`ltlteam trace`), one
    /// polyline per robot in map coordinates, robot order; empty for none.
    pub traces: Vec<Vec<[f64; 2]>>,
    /// The traces' times, one per position (the HTML view animates the
    /// team along them); empty for none.
    pub trace_times: Vec<f64>,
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

/// Teams of more robots are drawn thin and grey, a few highlighted, with
/// one legend line.
pub(crate) const LARGE_TEAM: usize = 12;

/// The colours a large team's highlighted robots get, in order (the
/// palette without the traffic's orange).
const HIGHLIGHT: [&str; 6] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#56B4E9", "#000000",
];

/// Robot `r`'s colour in a picture: its own (or its class's) in a small
/// team; in a large one, a highlighted robot's own and grey for the rest.
pub(crate) fn picture_colour(
    mission: &Mission,
    drawing: &Drawing,
    highlighted: &[usize],
    r: usize,
) -> &'static str {
    if drawing.robots.len() <= LARGE_TEAM {
        return robot_colour(mission, drawing, r);
    }
    match highlighted.iter().position(|&h| h == r) {
        Some(j) => HIGHLIGHT[j % HIGHLIGHT.len()],
        None => "#8c8c8c",
    }
}

/// The robots a large team's picture draws in colour: those the task names
/// (`R@q`), at most six, else the three that move the most (ties by
/// order).
pub(crate) fn highlighted(mission: &Mission, drawing: &Drawing) -> Vec<usize> {
    if drawing.robots.len() <= LARGE_TEAM {
        return Vec::new();
    }
    let configs: Vec<&Vec<String>> = drawing.prefix.iter().chain(&drawing.suffix).collect();
    let task = mission.task.as_str();
    let named = |name: &str| {
        task.match_indices(&format!("{name}@")).any(|(at, _)| {
            task[..at]
                .chars()
                .next_back()
                .is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
        })
    };
    let mut out: Vec<usize> = (0..drawing.robots.len())
        .filter(|&r| named(&drawing.robots[r]))
        .take(6)
        .collect();
    if out.is_empty() {
        let moves = |r: usize| {
            configs
                .windows(2)
                .filter(|w| w[0].get(r) != w[1].get(r))
                .count()
        };
        let mut by: Vec<usize> = (0..drawing.robots.len()).collect();
        by.sort_by_key(|&r| std::cmp::Reverse(moves(r)));
        out = by.into_iter().take(3).collect();
    }
    out
}
