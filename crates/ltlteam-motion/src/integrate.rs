//! Trajectories under a region's controller: the field of the cell the
//! robot is in (the one nearest the exit along the chain where cells
//! meet), integrated with the classical Runge–Kutta step.

use crate::geometry::{add, scale, P};
use crate::region::Controller;

impl Controller {
    /// The cell `x` is in: of the cells that hold it, the one fewest
    /// steps from the end of the chain.
    pub fn cell_at(&self, x: P) -> Option<usize> {
        let depth = |mut k: usize| {
            let mut d = 0;
            while let Some(n) = self.next[k] {
                k = n;
                d += 1;
            }
            d
        };
        (0..self.cells.len())
            .filter(|&k| self.cells[k].holds(x, 1e-9))
            .min_by_key(|&k| depth(k))
    }

    /// The velocity at `x`: its cell's field (zero outside every cell).
    pub fn velocity(&self, x: P) -> P {
        match self.cell_at(x) {
            Some(k) => self.cells[k].velocity(x),
            None => [0.0, 0.0],
        }
    }

    /// One Runge–Kutta step of `dt` from `x` in the field of cell `k`
    /// (its affine or bilinear formula, also past its facets).
    pub fn step_in(&self, k: usize, x: P, dt: f64) -> P {
        let c = &self.cells[k];
        let k1 = c.velocity(x);
        let k2 = c.velocity(add(x, scale(k1, dt / 2.0)));
        let k3 = c.velocity(add(x, scale(k2, dt / 2.0)));
        let k4 = c.velocity(add(x, scale(k3, dt)));
        let sum = add(add(k1, scale(k2, 2.0)), add(scale(k3, 2.0), k4));
        add(x, scale(sum, dt / 6.0))
    }

    /// At most `dt` of motion from `x` in cell `k`: a step that would
    /// cross the cell's border stops just past it (found by bisection),
    /// so the field in force is always the cell's own; the point, where
    /// it is ([`Now`]) and the time used.
    pub fn advance(&self, k: usize, x: P, dt: f64) -> (P, Now, f64) {
        let y = self.step_in(k, x, dt);
        if self.cells[k].holds(y, 1e-12) {
            return (y, Now::In(k), dt);
        }
        let (mut lo, mut hi) = (0.0, dt);
        for _ in 0..48 {
            let mid = (lo + hi) / 2.0;
            if self.cells[k].holds(self.step_in(k, x, mid), 1e-12) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let y = self.step_in(k, x, hi);
        let depth = |mut c: usize| {
            let mut d = 0;
            while let Some(n) = self.next[c] {
                c = n;
                d += 1;
            }
            d
        };
        let entered = (0..self.cells.len())
            .filter(|&c| c != k && self.cells[c].holds(y, 1e-9))
            .min_by_key(|&c| depth(c));
        match entered {
            Some(c) => (y, Now::In(c), hi),
            None => (y, Now::Out, hi),
        }
    }
}

/// Where a robot is after a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Now {
    /// In this cell.
    In(usize),
    /// Past the region's border.
    Out,
}

/// Where and when a trajectory left a region.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exit {
    /// The first point past the region's border.
    pub point: P,
    /// The time it took.
    pub time: f64,
}

/// Follows `c` from `x` with steps of at most `dt` until the robot
/// leaves the region, at most `until` long; `None` if it is still inside
/// then (or `x` is in no cell).
pub fn leave(c: &Controller, x: P, dt: f64, until: f64) -> Option<Exit> {
    let mut k = c.cell_at(x)?;
    let (mut x, mut t) = (x, 0.0);
    // Each cell is crossed once along the chain: steps are bounded.
    let most = (until / dt).ceil() as usize + 64 * c.cells.len();
    for _ in 0..most {
        if t > until {
            return None;
        }
        let (y, now, used) = c.advance(k, x, dt);
        t += used;
        x = y;
        match now {
            Now::In(j) => k = j,
            Now::Out => return Some(Exit { point: y, time: t }),
        }
    }
    None
}
