//! Trajectories under a region's controller: the field of the cell the
//! robot is in (the one nearest the exit along the chain where cells
//! meet), integrated with the classical Runge–Kutta step.

use crate::geometry::{add, nearest_on, norm, scale, sub, P};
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

    /// The velocity for a robot that may have slipped out of the region
    /// (a command held too long, a wheel that slid): the field of its
    /// cell inside; outside, the nearest cell's field at the nearest point
    /// of that cell, turned half back towards it, at most `speed` fast.
    /// It returns the robot to the region in finite time.
    pub fn velocity_or_back(&self, x: P, speed: f64) -> P {
        if let Some(k) = self.cell_at(x) {
            return self.cells[k].velocity(x);
        }
        let nearest = |c: &crate::cell::Cell| {
            let n = c.vertices.len();
            (0..n)
                .map(|i| nearest_on(x, c.vertices[i], c.vertices[(i + 1) % n]))
                .min_by(|a, b| norm(sub(*a, x)).total_cmp(&norm(sub(*b, x))))
                .expect("a cell has vertices")
        };
        let Some((k, y)) = self
            .cells
            .iter()
            .enumerate()
            .map(|(k, c)| (k, nearest(c)))
            .min_by(|a, b| norm(sub(a.1, x)).total_cmp(&norm(sub(b.1, x))))
        else {
            return [0.0, 0.0];
        };
        let back = sub(y, x);
        let d = norm(back);
        let field = self.cells[k].velocity(y);
        let v = if d > 0.0 {
            add(scale(field, 0.5), scale(back, 0.5 * speed / d))
        } else {
            field
        };
        let n = norm(v);
        if n > speed {
            scale(v, speed / n)
        } else {
            v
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
