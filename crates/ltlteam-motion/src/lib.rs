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

/// The controllers of `uses` in `mission`, or the first region that has
/// none (no outline, or an outline they cannot be built on).
pub fn controllers(
    mission: &Mission,
    uses: &[(usize, Option<usize>)],
    speed: f64,
) -> Result<Vec<Controller>, MotionError> {
    let env = &mission.environment;
    let ring = |q: usize| {
        env.regions[q].polygon.as_deref().ok_or_else(|| {
            MotionError(format!(
                "region {} has no polygon: controllers need regions with outlines (a polygon partition, a grid map or free space)",
                env.regions[q].name
            ))
        })
    };
    let mut out = Vec::with_capacity(uses.len());
    for &(q, exit) in uses {
        let next = match exit {
            Some(r) => Some((r, ring(r)?)),
            None => None,
        };
        let c = controller(q, ring(q)?, next, speed).map_err(|e| {
            let what = match exit {
                Some(r) => format!(
                    "the move from {} to {}",
                    env.regions[q].name, env.regions[r].name
                ),
                None => format!("staying in {}", env.regions[q].name),
            };
            MotionError(format!("{what}: {}", e.0))
        })?;
        out.push(c);
    }
    Ok(out)
}
