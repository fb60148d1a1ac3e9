//! One cell's velocity field: an affine field on a triangle (the
//! barycentric interpolation of its vertex velocities) or a bilinear one
//! on an axis-aligned rectangle (the interpolation of its corner
//! velocities), built to leave through one facet or to keep the cell.
//!
//! A field interpolated from vertex values satisfies on a whole facet what
//! its values satisfy at the facet's vertices (on a facet the field is the
//! interpolation of the facet's two vertices alone), so the conditions are
//! set and checked at the vertices (Habets and van Schuppen for
//! simplices; Belta and Habets for multi-affine fields on rectangles):
//! every velocity points strictly inside each facet but the exit through
//! the vertex, and has a positive component along the exit facet's
//! outward normal. That component, at least `δ` everywhere, brings every
//! trajectory to the exit facet within `h / δ`, `h` the cell's extent
//! across the facet.

use crate::geometry::{add, barycentric, dot, line_distance, norm, outward, scale, sub, unit, P};

/// How a cell's field is made from its vertex velocities.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// A triangle: the affine field with these vertex values.
    Barycentric,
    /// An axis-aligned rectangle, corners counter-clockwise from the
    /// lower left: the bilinear field with these corner values.
    Bilinear,
}

impl Interpolation {
    /// The name in documents.
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Barycentric => "barycentric",
            Interpolation::Bilinear => "bilinear",
        }
    }
}

/// A cell of a region and its field.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// Counter-clockwise.
    pub vertices: Vec<P>,
    /// One per vertex.
    pub velocities: Vec<P>,
    /// How the field is interpolated.
    pub interpolation: Interpolation,
    /// The facet it leaves through (vertex indices `i, i+1`), or `None`
    /// for a field that keeps the cell and converges to `target`.
    pub exit_facet: Option<[usize; 2]>,
    /// The point a cell without exit converges to.
    pub target: Option<P>,
    /// The worst time to the exit facet from anywhere in the cell.
    pub time_bound: Option<f64>,
}

/// The least angle of the next cell at an exit vertex that
/// [`Cell::aim_into`] aims into.
const MIN_AIM_DEGREES: f64 = 10.0;

/// How much a velocity at an exit vertex leans off the exit normal,
/// towards the cell's inside (a tangent of this size to 1).
const LEAN: f64 = 0.25;

impl Cell {
    /// A triangle (counter-clockwise) whose field leaves through the facet
    /// `exit` (`Some(i)`: vertices `i, i+1`) or keeps it (`None`), at
    /// most `speed` fast.
    pub fn triangle(t: [P; 3], exit: Option<usize>, speed: f64) -> Cell {
        let vertices = t.to_vec();
        let Some(i) = exit else {
            return Self::staying(vertices, Interpolation::Barycentric, speed);
        };
        let (a, b, k) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
        let m = scale(add(a, b), 0.5);
        // The opposite vertex heads for the facet's middle; the facet's
        // own vertices lean away from the opposite vertex along their
        // other facet and towards the middle, so that they point into
        // that facet's inside and out of the exit.
        let to_m = unit(sub(m, k));
        let mut velocities = vec![[0.0; 2]; 3];
        velocities[(i + 2) % 3] = scale(to_m, speed);
        velocities[i] = scale(unit(add(unit(sub(a, k)), to_m)), speed);
        velocities[(i + 1) % 3] = scale(unit(add(unit(sub(b, k)), to_m)), speed);
        let mut c = Cell {
            vertices,
            velocities,
            interpolation: Interpolation::Barycentric,
            exit_facet: Some([i, (i + 1) % 3]),
            target: None,
            time_bound: None,
        };
        c.time_bound = Some(c.exit_time());
        c
    }

    /// Aims the exit facet's two vertex velocities into `beyond` (the
    /// next cell of the chain, or the next region), not merely out of the
    /// facet: each turns from the facet towards the outside by half the
    /// smaller of `beyond`'s angle at the vertex and what this cell's
    /// other facet there allows, so that it points strictly into
    /// `beyond` and strictly inside that other facet. A robot that drifts
    /// a little (commands held between samples) at a corner then stays in
    /// the cells and regions of its move. A vertex where `beyond`'s
    /// angle cannot be found keeps its velocity; the exit time is made
    /// again.
    pub fn aim_into(&mut self, beyond: &[P], speed: f64) {
        let Some([i, j]) = self.exit_facet else {
            return;
        };
        if self.interpolation != Interpolation::Barycentric {
            return;
        }
        let n = outward(self.vertices[i], self.vertices[j]);
        let len = self.vertices.len();
        let extent = self
            .vertices
            .iter()
            .map(|&v| norm(sub(v, self.vertices[i])))
            .fold(0.0, f64::max);
        for (at, towards, other) in [(i, j, (i + len - 1) % len), (j, i, (j + 1) % len)] {
            let a = self.vertices[at];
            let t = unit(sub(self.vertices[towards], a));
            // This cell's angle at the vertex, between the facet and its
            // other side.
            let o = unit(sub(self.vertices[other], a));
            let inner = dot(t, o).clamp(-1.0, 1.0).acos().to_degrees();
            // `beyond`'s angle at the vertex, from the facet outwards,
            // probed a degree at a time close to the vertex.
            let rho = extent * 1e-4;
            let mut wide = 0.0;
            for deg in 1..180 {
                let phi = f64::from(deg).to_radians();
                let probe = add(a, scale(add(scale(t, phi.cos()), scale(n, phi.sin())), rho));
                if !crate::geometry::inside(beyond, probe, 0.0) {
                    break;
                }
                wide = f64::from(deg);
            }
            // A sliver beyond (a few degrees) would have the robot hug
            // its walls: the velocity stays as it was.
            if wide < MIN_AIM_DEGREES {
                continue;
            }
            let phi = wide.min(180.0 - inner) / 2.0;
            if phi <= 0.0 {
                continue;
            }
            let phi = phi.to_radians();
            self.velocities[at] = scale(add(scale(t, phi.cos()), scale(n, phi.sin())), speed);
        }
        self.time_bound = Some(self.exit_time());
    }

    /// An axis-aligned rectangle (corners counter-clockwise from the lower
    /// left) whose field leaves through side `exit` (corners `i, i+1`) or
    /// keeps it.
    pub fn rectangle(r: [P; 4], exit: Option<usize>, speed: f64) -> Cell {
        let vertices = r.to_vec();
        let Some(i) = exit else {
            return Self::staying(vertices, Interpolation::Bilinear, speed);
        };
        let n = outward(r[i], r[(i + 1) % 4]);
        let t = [-n[1], n[0]];
        let centre = scale(add(r[0], r[2]), 0.5);
        let velocities = r
            .iter()
            .map(|&v| {
                // Out through the exit, leaning towards the middle line
                // across it: strictly inside the two sides.
                let side = -dot(sub(v, centre), t).signum();
                scale(unit(add(n, scale(t, LEAN * side))), speed)
            })
            .collect();
        let mut c = Cell {
            vertices,
            velocities,
            interpolation: Interpolation::Bilinear,
            exit_facet: Some([i, (i + 1) % 4]),
            target: None,
            time_bound: None,
        };
        c.time_bound = Some(c.exit_time());
        c
    }

    /// The field `λ (c − x)` towards the centroid `c` of the cell's
    /// vertices: affine, so both interpolations reproduce it; it points
    /// inside every facet and converges to `c`.
    fn staying(vertices: Vec<P>, interpolation: Interpolation, speed: f64) -> Cell {
        let k = vertices.len() as f64;
        let c = vertices
            .iter()
            .fold([0.0, 0.0], |s, &v| add(s, scale(v, 1.0 / k)));
        let far = vertices
            .iter()
            .map(|&v| norm(sub(c, v)))
            .fold(0.0, f64::max);
        let lambda = speed / far;
        Cell {
            velocities: vertices.iter().map(|&v| scale(sub(c, v), lambda)).collect(),
            vertices,
            interpolation,
            exit_facet: None,
            target: Some(c),
            time_bound: None,
        }
    }

    /// `h / δ`: the cell's extent across the exit facet over the least
    /// component of a vertex velocity along its outward normal.
    fn exit_time(&self) -> f64 {
        let [i, j] = self.exit_facet.expect("an exit");
        let (a, b) = (self.vertices[i], self.vertices[j]);
        let n = outward(a, b);
        let delta = self
            .velocities
            .iter()
            .map(|&u| dot(u, n))
            .fold(f64::INFINITY, f64::min);
        let h = self
            .vertices
            .iter()
            .map(|&v| line_distance(v, a, b))
            .fold(0.0, f64::max);
        h / delta
    }

    /// The velocity at `x` (in or near the cell).
    pub fn velocity(&self, x: P) -> P {
        let w = self.weights(x);
        self.velocities
            .iter()
            .zip(w)
            .fold([0.0, 0.0], |s, (&u, w)| add(s, scale(u, w)))
    }

    /// The interpolation weights of the vertices at `x`.
    pub fn weights(&self, x: P) -> Vec<f64> {
        match self.interpolation {
            Interpolation::Barycentric => {
                let t = [self.vertices[0], self.vertices[1], self.vertices[2]];
                barycentric(&t, x).to_vec()
            }
            Interpolation::Bilinear => {
                let (lo, hi) = (self.vertices[0], self.vertices[2]);
                let a = (x[0] - lo[0]) / (hi[0] - lo[0]);
                let b = (x[1] - lo[1]) / (hi[1] - lo[1]);
                vec![(1.0 - a) * (1.0 - b), a * (1.0 - b), a * b, (1.0 - a) * b]
            }
        }
    }

    /// Whether `x` lies in the cell, up to `eps` in its weights.
    pub fn holds(&self, x: P, eps: f64) -> bool {
        match self.interpolation {
            Interpolation::Barycentric => self.weights(x).iter().all(|&w| w >= -eps),
            Interpolation::Bilinear => {
                let (lo, hi) = (self.vertices[0], self.vertices[2]);
                let (a, b) = (
                    (x[0] - lo[0]) / (hi[0] - lo[0]),
                    (x[1] - lo[1]) / (hi[1] - lo[1]),
                );
                (-eps..=1.0 + eps).contains(&a) && (-eps..=1.0 + eps).contains(&b)
            }
        }
    }

    /// Its area.
    pub fn area(&self) -> f64 {
        crate::geometry::signed_area2(&self.vertices) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_field_is_the_interpolation_of_its_vertices() {
        let c = Cell::triangle([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], Some(1), 2.0);
        for (v, u) in c.vertices.iter().zip(&c.velocities) {
            let got = c.velocity(*v);
            assert!(norm(sub(got, *u)) < 1e-12);
            assert!(norm(*u) <= 2.0 + 1e-12);
        }
        // Exit through the hypotenuse (1,0)-(0,1): every velocity has a
        // positive component along (1,1).
        assert!(c.velocities.iter().all(|u| u[0] + u[1] > 0.0));
        assert!(c.time_bound.unwrap() > 0.0);
    }

    #[test]
    fn a_staying_field_vanishes_at_its_target() {
        let c = Cell::rectangle([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None, 1.0);
        let t = c.target.unwrap();
        assert_eq!(t, [1.0, 0.5]);
        assert!(norm(c.velocity(t)) < 1e-12);
        // Bilinear interpolation of an affine field is that field.
        let x = [0.3, 0.9];
        let u = c.velocity(x);
        let k = c.velocities[0][0] / (t[0] - 0.0);
        assert!(norm(sub(u, scale(sub(t, x), k))) < 1e-12);
    }
}
