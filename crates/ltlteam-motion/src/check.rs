//! The check of a controller, from its cells' corners and velocities
//! alone (what a controllers document holds): the cells tile the region,
//! every velocity is within the speed bound, points strictly inside every
//! facet at its vertex but the exit, and has a positive component along
//! the exit's outward normal; each cell's exit is a facet of the next
//! cell, the last's lies on the border with the next region; the time
//! bound is the longest chain's sum of `h / δ`.

use crate::cell::Cell;
use crate::geometry::{dot, line_distance, norm, outward, segment_distance, P};
use crate::region::{size, Controller};

/// What a check found wrong, with the cell and vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct Broken(pub String);

/// The figures of a controller that holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checked {
    /// The least margin of a vertex condition (inside a facet, or along
    /// the exit normal), over the speed.
    pub margin: f64,
    /// The time bound recomputed.
    pub time_bound: Option<f64>,
}

/// Checks `c` on the region `ring` and the next region `next`, for
/// velocities at most `speed`.
pub fn check(
    c: &Controller,
    ring: &[P],
    next: Option<&[P]>,
    speed: f64,
) -> Result<Checked, Broken> {
    let eps = size(ring) * 1e-6;
    let fail = |m: String| Err(Broken(m));
    let area = crate::geometry::signed_area2(&crate::geometry::ccw(ring, 0.0)).abs() / 2.0;
    let covered: f64 = c.cells.iter().map(Cell::area).sum();
    if (covered - area).abs() > area * 1e-6 {
        return fail(format!("the cells cover {covered}, the region {area}"));
    }
    let mut margin = f64::INFINITY;
    for (k, cell) in c.cells.iter().enumerate() {
        if cell.area() <= 0.0 {
            return fail(format!("cell {k} is not counter-clockwise"));
        }
        for v in &cell.vertices {
            if !crate::geometry::inside(ring, *v, eps) {
                return fail(format!("cell {k} has a corner {v:?} outside the region"));
            }
        }
        let m = cell.vertices.len();
        for (i, (&v, &u)) in cell.vertices.iter().zip(&cell.velocities).enumerate() {
            if norm(u) > speed * (1.0 + 1e-9) {
                return fail(format!(
                    "cell {k}, vertex {i}: speed {} over {speed}",
                    norm(u)
                ));
            }
            // The two facets at the vertex.
            for f in [(i + m - 1) % m, i] {
                let (a, b) = (cell.vertices[f], cell.vertices[(f + 1) % m]);
                let n = outward(a, b);
                let is_exit = cell.exit_facet == Some([f, (f + 1) % m]);
                if !is_exit {
                    let inward = -dot(n, u) / speed;
                    if inward <= 0.0 {
                        return fail(format!(
                            "cell {k}, vertex {i} ({v:?}): the velocity {u:?} does not point inside facet {f}"
                        ));
                    }
                    margin = margin.min(inward);
                }
            }
        }
        match cell.exit_facet {
            Some([i, j]) => {
                let (a, b) = (cell.vertices[i], cell.vertices[j]);
                let n = outward(a, b);
                for (v, &u) in cell.velocities.iter().enumerate() {
                    let out = dot(n, u) / speed;
                    if out <= 0.0 {
                        return fail(format!(
                            "cell {k}, vertex {v}: no component out of the exit facet"
                        ));
                    }
                    margin = margin.min(out);
                }
                // Where it leaves to.
                match c.next[k] {
                    Some(d) => {
                        let other = &c.cells[d].vertices;
                        let on = |p: P| {
                            (0..other.len()).any(|f| {
                                segment_distance(p, other[f], other[(f + 1) % other.len()]) <= eps
                            })
                        };
                        if !on(a) || !on(b) {
                            return fail(format!(
                                "cell {k} leaves into cell {d} through no shared facet"
                            ));
                        }
                    }
                    None => {
                        let Some(next) = next else {
                            return fail(format!("cell {k} leaves a region that should keep it"));
                        };
                        let on = |p: P| {
                            (0..next.len()).any(|f| {
                                segment_distance(p, next[f], next[(f + 1) % next.len()]) <= eps
                            })
                        };
                        if !on(a) || !on(b) {
                            return fail(format!(
                                "cell {k} leaves through a facet that is not the border with the next region"
                            ));
                        }
                    }
                }
            }
            None => {
                if c.exit.is_some() {
                    return fail(format!("cell {k} has no exit"));
                }
                let t = cell
                    .target
                    .ok_or_else(|| Broken(format!("cell {k}: no target")))?;
                if !cell.holds(t, -1e-9) {
                    return fail(format!("cell {k}: its target is not inside it"));
                }
            }
        }
    }
    // Every chain ends (in the next region, or the home cell).
    for start in 0..c.cells.len() {
        let (mut k, mut steps) = (start, 0);
        while let Some(d) = c.next[k] {
            k = d;
            steps += 1;
            if steps > c.cells.len() {
                return fail(format!(
                    "the chain from cell {start} comes round in a circle"
                ));
            }
        }
    }
    // The time bound: the longest chain's sum of h / δ, recomputed.
    let time_bound = c.exit.map(|_| {
        let own: Vec<f64> = c
            .cells
            .iter()
            .map(|cell| {
                let [i, j] = cell.exit_facet.expect("checked above");
                let (a, b) = (cell.vertices[i], cell.vertices[j]);
                let n = outward(a, b);
                let delta = cell
                    .velocities
                    .iter()
                    .map(|&u| dot(n, u))
                    .fold(f64::INFINITY, f64::min);
                let h = cell
                    .vertices
                    .iter()
                    .map(|&v| line_distance(v, a, b))
                    .fold(0.0, f64::max);
                h / delta
            })
            .collect();
        (0..c.cells.len())
            .map(|mut k| {
                let mut t = 0.0;
                loop {
                    t += own[k];
                    match c.next[k] {
                        Some(d) => k = d,
                        None => break t,
                    }
                }
            })
            .fold(0.0, f64::max)
    });
    if let (Some(stated), Some(t)) = (c.time_bound, time_bound) {
        if (stated - t).abs() > t * 1e-9 {
            return fail(format!("the time bound {stated} is not the chain's {t}"));
        }
    }
    Ok(Checked { margin, time_bound })
}
