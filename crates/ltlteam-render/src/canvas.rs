//! Where things are drawn: the workspace's shapes scaled onto the page,
//! shared by the SVG picture and the animated page.

use crate::{layout, MARGIN, WIDTH};
use ltlteam_env::Mission;

/// Where things are drawn.
pub(crate) struct Canvas {
    pub(crate) shapes: Vec<layout::Shape>,
    pub(crate) min: [f64; 2],
    pub(crate) max: [f64; 2],
    pub(crate) scale: f64,
    pub(crate) height: f64,
}

impl Canvas {
    pub(crate) fn new(mission: &Mission) -> Canvas {
        let shapes = layout::shapes(&mission.environment);
        let (min, max) = layout::bounds(&shapes);
        let span = (max[0] - min[0]).max(max[1] - min[1]).max(1e-9);
        let scale = (WIDTH - 2.0 * MARGIN) / span;
        let height = (max[1] - min[1]) * scale + 2.0 * MARGIN + 40.0;
        Canvas {
            shapes,
            min,
            max,
            scale,
            height,
        }
    }

    /// Map coordinates (y up) to SVG pixels (y down).
    pub(crate) fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            MARGIN + (p[0] - self.min[0]) * self.scale,
            MARGIN + (self.max[1] - p[1]) * self.scale,
        )
    }

    pub(crate) fn index(&self, mission: &Mission, name: &str) -> Result<usize, String> {
        mission
            .environment
            .regions
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| format!("the plan names an unknown region '{name}'"))
    }
}
