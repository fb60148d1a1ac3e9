//! Motion with guarantees on ltlteam's partitions: for each move of a plan
//! (region `q` to an adjacent `q'`) a feedback controller that drives a
//! robot from anywhere in `q` into `q'` through their shared border in
//! bounded time, through no other border; for each wait, one that keeps
//! it in `q` and converges to a point inside. The premise of Kloetzer and
//! Belta's method, from Belta, Isler and Pappas's discrete abstractions
//! (affine fields on triangles, Habets and van Schuppen) and multi-affine
//! fields on rectangles (Belta and Habets).
//!
//! [`region::controller`] builds one, [`check::check`] checks it from its
//! vertices alone, [`integrate`] follows trajectories under it, and
//! [`trace`] runs a whole team through a plan.

pub mod cell;
pub mod check;
pub mod geometry;
pub mod integrate;
pub mod region;
pub mod trace;

pub use cell::{Cell, Interpolation};
pub use region::{controller, Controller, MotionError};

use ltlteam_env::Mission;

/// The moves and waits a plan makes: `(q, Some(q'))` for a move from `q`
/// to `q'`, `(q, None)` for a wait in `q`, each once, in the order first
/// made (prefix, then the cycle with its closing step).
pub fn uses(prefix: &[Vec<usize>], suffix: &[Vec<usize>]) -> Vec<(usize, Option<usize>)> {
    let all: Vec<&Vec<usize>> = prefix.iter().chain(suffix).collect();
    let mut out: Vec<(usize, Option<usize>)> = Vec::new();
    let mut add = |x: (usize, Option<usize>)| {
        if !out.contains(&x) {
            out.push(x);
        }
    };
    for k in 0..all.len() {
        let next = if k + 1 < all.len() {
            all[k + 1]
        } else {
            all[prefix.len()]
        };
        for (&a, &b) in all[k].iter().zip(next) {
            add((a, (a != b).then_some(b)));
        }
    }
    out
}

/// The regions as a robot's controlled point may use them: each region's
/// outline, moved in by the robot's reach (its safety radius, plus a
/// unicycle's offset) along its walls (the edges it shares with no other
/// region; the borders between regions stay where they are). A region
/// left with no area is too small; a passage whose border is cut away is
/// closed.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// The reach the regions were moved in by.
    pub reach: f64,
    /// Per region, the outline the controlled point may use (`None`: too
    /// small for the reach).
    pub rings: Vec<Option<Vec<geometry::P>>>,
    /// Regions too small for the reach.
    pub too_small: Vec<usize>,
    /// Passages (pairs of adjacent regions) the reach closes.
    pub closed: Vec<(usize, usize)>,
}

impl Workspace {
    /// The workspace of `mission` for a robot of this reach (0: the
    /// regions as they are).
    pub fn new(mission: &Mission, reach: f64) -> Result<Workspace, MotionError> {
        let env = &mission.environment;
        let mut rings = Vec::with_capacity(env.regions.len());
        for (q, r) in env.regions.iter().enumerate() {
            let ring = r.polygon.as_deref().ok_or_else(|| {
                MotionError(format!(
                    "region {} has no polygon: controllers need regions with outlines (a polygon partition, a grid map or free space)",
                    r.name
                ))
            })?;
            let eps = region::size(ring) * 1e-7;
            let ring = geometry::ccw(ring, eps);
            if reach <= 0.0 {
                rings.push(Some(ring));
                continue;
            }
            if !geometry::convex(&ring, eps) {
                return Err(MotionError(format!(
                    "region {} is not convex: a safety radius is applied to convex regions only",
                    r.name
                )));
            }
            let mut shrunk = ring.clone();
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                let len = geometry::segment_distance(a, b, b);
                let shared: f64 = env.adjacency[q]
                    .iter()
                    .filter_map(|(n, _)| env.regions[n.index()].polygon.as_deref())
                    .map(|other| {
                        geometry::overlap(a, b, &geometry::ccw(other, eps), eps.max(1e-12))
                    })
                    .sum();
                if shared < len - eps {
                    shrunk = geometry::clip(&shrunk, a, geometry::outward(a, b), reach);
                }
            }
            let area = geometry::signed_area2(&shrunk).abs() / 2.0;
            rings.push((shrunk.len() >= 3 && area > eps * eps).then_some(shrunk));
        }
        let too_small = (0..rings.len()).filter(|&q| rings[q].is_none()).collect();
        let mut closed = Vec::new();
        for &(a, b, _) in &env.edges {
            let (a, b) = (a.index(), b.index());
            let open = match (&rings[a], &rings[b]) {
                (Some(x), Some(y)) => {
                    let eps = region::size(x) * 1e-7;
                    geometry::shared_segment(x, y, eps).is_some()
                }
                _ => false,
            };
            if !open {
                closed.push((a.min(b), a.max(b)));
            }
        }
        closed.sort_unstable();
        closed.dedup();
        Ok(Workspace {
            reach,
            rings,
            too_small,
            closed,
        })
    }

    /// Region `q`'s outline for the controlled point.
    pub fn ring(&self, q: usize) -> Option<&[geometry::P]> {
        self.rings[q].as_deref()
    }
}

/// The controllers of `uses` in the workspace, or the first move or wait
/// it has none for (a region too small, a passage closed, an outline they
/// cannot be built on).
pub fn controllers(
    mission: &Mission,
    workspace: &Workspace,
    uses: &[(usize, Option<usize>)],
    speed: f64,
) -> Result<Vec<Controller>, MotionError> {
    let env = &mission.environment;
    let name = |q: usize| env.regions[q].name.as_str();
    let ring = |q: usize| {
        workspace.ring(q).ok_or_else(|| {
            MotionError(format!(
                "region {} is too small for a robot reaching {} from its controlled point",
                name(q),
                workspace.reach
            ))
        })
    };
    let mut out = Vec::with_capacity(uses.len());
    for &(q, exit) in uses {
        if let Some(r) = exit {
            if workspace.closed.contains(&(q.min(r), q.max(r))) {
                return Err(MotionError(format!(
                    "the move from {} to {}: their border is closed for a robot reaching {}",
                    name(q),
                    name(r),
                    workspace.reach
                )));
            }
        }
        let next = match exit {
            Some(r) => Some((r, ring(r)?)),
            None => None,
        };
        let c = controller(q, ring(q)?, next, speed).map_err(|e| {
            let what = match exit {
                Some(r) => format!("the move from {} to {}", name(q), name(r)),
                None => format!("staying in {}", name(q)),
            };
            MotionError(format!("{what}: {}", e.0))
        })?;
        out.push(c);
    }
    Ok(out)
}
