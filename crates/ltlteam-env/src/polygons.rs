//! Polygon workspaces: a partition given as GeoJSON, or a free-space polygon
//! with holes split into triangles. Adjacency is a shared boundary longer
//! than a tolerance.

use crate::model::{Environment, Region, RegionId, COST_SCALE};
use geo::{Area, BooleanOps, Coord, LineString, Polygon, TriangulateEarcut};

/// How moves between polygons cost.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Costs {
    /// Every move costs 1.
    Unit,
    /// A move costs the distance between the two regions' centroids.
    Distance,
}

fn to_geo(ring: &[[f64; 2]]) -> Polygon<f64> {
    Polygon::new(
        LineString::from(ring.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>()),
        vec![],
    )
}

/// The total length along which two rings share their boundary: the
/// overlap of every pair of collinear edges.
pub fn shared_length(a: &[[f64; 2]], b: &[[f64; 2]], eps: f64) -> f64 {
    let edges = |r: &[[f64; 2]]| -> Vec<([f64; 2], [f64; 2])> {
        (0..r.len()).map(|i| (r[i], r[(i + 1) % r.len()])).collect()
    };
    let mut total = 0.0;
    for (p, q) in edges(a) {
        let d = [q[0] - p[0], q[1] - p[1]];
        let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
        if len < eps {
            continue;
        }
        let u = [d[0] / len, d[1] / len];
        for (r, s) in edges(b) {
            // Both ends of r-s within eps of the line through p-q.
            let dist = |x: [f64; 2]| ((x[0] - p[0]) * u[1] - (x[1] - p[1]) * u[0]).abs();
            if dist(r) > eps || dist(s) > eps {
                continue;
            }
            let t = |x: [f64; 2]| (x[0] - p[0]) * u[0] + (x[1] - p[1]) * u[1];
            let (t0, t1) = (t(r).min(t(s)), t(r).max(t(s)));
            let overlap = t1.min(len) - t0.max(0.0);
            if overlap > 0.0 {
                total += overlap;
            }
        }
    }
    total
}

/// Whether `point` lies in the polygon `ring` (even-odd rule; a point on
/// the border, within a billionth of the edge's length, counts as
/// inside): where a robot at a pose is, for the executors.
pub fn contains(ring: &[[f64; 2]], point: [f64; 2]) -> bool {
    let [x, y] = point;
    let n = ring.len();
    let mut hit = false;
    for i in 0..n {
        let ([x1, y1], [x2, y2]) = (ring[i], ring[(i + 1) % n]);
        if on_segment(point, ring[i], ring[(i + 1) % n]) {
            return true;
        }
        if (y1 > y) != (y2 > y) {
            let cross = x1 + (y - y1) * (x2 - x1) / (y2 - y1);
            if cross > x {
                hit = !hit;
            }
        }
    }
    hit
}

/// Whether `p` lies on the segment from `a` to `b`, within a billionth of
/// its length (at least a billionth).
fn on_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    let eps = 1e-9;
    let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    if cross.abs() > eps * (b[0] - a[0]).hypot(b[1] - a[1]).max(1.0) {
        return false;
    }
    a[0].min(b[0]) - eps <= p[0]
        && p[0] <= a[0].max(b[0]) + eps
        && a[1].min(b[1]) - eps <= p[1]
        && p[1] <= a[1].max(b[1]) + eps
}

/// The centroid of a simple polygon (the vertex mean if it has no area).
pub fn centroid(ring: &[[f64; 2]]) -> [f64; 2] {
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..ring.len() {
        let (p, q) = (ring[i], ring[(i + 1) % ring.len()]);
        let cross = p[0] * q[1] - q[0] * p[1];
        a += cross;
        cx += (p[0] + q[0]) * cross;
        cy += (p[1] + q[1]) * cross;
    }
    if a.abs() < 1e-12 {
        let n = ring.len() as f64;
        return [
            ring.iter().map(|p| p[0]).sum::<f64>() / n,
            ring.iter().map(|p| p[1]).sum::<f64>() / n,
        ];
    }
    [cx / (3.0 * a), cy / (3.0 * a)]
}

/// The environment of named polygons: adjacency where boundaries share more
/// than `tolerance`; an error names two polygons that overlap by more than
/// `tolerance` squared.
pub fn partition(
    named: Vec<(String, Vec<[f64; 2]>)>,
    tolerance: f64,
    costs: Costs,
) -> Result<Environment, String> {
    let n = named.len();
    let geos: Vec<Polygon<f64>> = named.iter().map(|(_, r)| to_geo(r)).collect();
    let bbox = |r: &[[f64; 2]]| {
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in r {
            b = [
                b[0].min(p[0]),
                b[1].min(p[1]),
                b[2].max(p[0]),
                b[3].max(p[1]),
            ];
        }
        b
    };
    let boxes: Vec<[f64; 4]> = named.iter().map(|(_, r)| bbox(r)).collect();
    let eps = tolerance.max(1e-9) * 1e-3;
    let mut edges = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (boxes[i], boxes[j]);
            if a[0] > b[2] + tolerance
                || b[0] > a[2] + tolerance
                || a[1] > b[3] + tolerance
                || b[1] > a[3] + tolerance
            {
                continue;
            }
            let overlap = geos[i].intersection(&geos[j]).unsigned_area();
            if overlap > tolerance * tolerance {
                return Err(format!(
                    "the regions '{}' and '{}' overlap (area {overlap:.4})",
                    named[i].0, named[j].0
                ));
            }
            if shared_length(&named[i].1, &named[j].1, eps) > tolerance {
                let cost = match costs {
                    Costs::Unit => COST_SCALE,
                    Costs::Distance => {
                        let (p, q) = (centroid(&named[i].1), centroid(&named[j].1));
                        let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
                        ((d * COST_SCALE as f64).round() as u64).max(1)
                    }
                };
                edges.push((RegionId(i as u32), RegionId(j as u32), cost));
            }
        }
    }
    let regions: Vec<Region> = named
        .into_iter()
        .map(|(name, ring)| Region {
            name,
            stay: true,
            at: Some(centroid(&ring)),
            polygon: Some(ring),
        })
        .collect();
    Ok(Environment::new(regions, edges, None))
}

/// A free-space polygon with holes, split into triangles named `t0`, `t1`,
/// ... (ear clipping, in its deterministic order); triangles are adjacent
/// when they share an edge.
pub fn triangulate(
    outer: &[[f64; 2]],
    holes: &[Vec<[f64; 2]>],
    costs: Costs,
) -> Result<Environment, String> {
    let ring =
        |r: &[[f64; 2]]| LineString::from(r.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>());
    let poly = Polygon::new(ring(outer), holes.iter().map(|h| ring(h)).collect());
    if poly.unsigned_area() <= 0.0 {
        return Err("the free-space polygon has no area".into());
    }
    let triangles = poly.earcut_triangles();
    if triangles.is_empty() {
        return Err("the free-space polygon could not be split into triangles".into());
    }
    let named: Vec<(String, Vec<[f64; 2]>)> = triangles
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let c = |c: Coord<f64>| [c.x, c.y];
            (format!("t{i}"), vec![c(t.v1()), c(t.v2()), c(t.v3())])
        })
        .collect();
    // Triangles of one triangulation share edges exactly; a tiny tolerance
    // keeps corner contacts out.
    let size = triangles
        .iter()
        .map(|t| t.unsigned_area())
        .fold(0.0, f64::max)
        .sqrt();
    partition(named, size * 1e-6, costs)
}

#[cfg(test)]
mod tests {
    #[test]
    fn points_inside_on_the_border_and_outside() {
        // A non-convex L: the notch at the top right is outside.
        let ring = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        assert!(contains(&ring, [0.5, 0.5]));
        assert!(contains(&ring, [0.5, 1.5]));
        assert!(!contains(&ring, [1.5, 1.5]));
        assert!(!contains(&ring, [3.0, 0.5]));
        // The border and the corners count as inside, within a billionth.
        assert!(contains(&ring, [2.0, 0.5]));
        assert!(contains(&ring, [1.0, 1.5]));
        assert!(contains(&ring, [0.0, 0.0]));
        assert!(contains(&ring, [2.0 + 5e-10, 0.5]));
        assert!(!contains(&ring, [2.0 + 1e-6, 0.5]));
        // A ray through a vertex counts one crossing, not two.
        assert!(contains(&ring, [0.5, 1.0]));
        assert!(!contains(&ring, [-0.5, 1.0]));
    }

    use super::*;

    #[test]
    fn squares_touching_along_a_side_or_a_corner() {
        let sq = |x: f64, y: f64| vec![[x, y], [x + 1.0, y], [x + 1.0, y + 1.0], [x, y + 1.0]];
        let env = partition(
            vec![
                ("a".into(), sq(0.0, 0.0)),
                ("b".into(), sq(1.0, 0.0)),
                ("c".into(), sq(1.0, 1.0)),
            ],
            0.01,
            Costs::Distance,
        )
        .unwrap();
        // a-b share a side, b-c share a side, a-c only a corner.
        assert_eq!(env.edges.len(), 2);
        assert_eq!(env.edges[0].2, 1000);
        let err = partition(
            vec![("a".into(), sq(0.0, 0.0)), ("b".into(), sq(0.5, 0.0))],
            0.01,
            Costs::Unit,
        )
        .unwrap_err();
        assert!(err.contains("overlap"), "{err}");
    }

    #[test]
    fn a_room_with_a_pillar_becomes_connected_triangles() {
        let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
        let pillar = vec![[1.5, 1.5], [2.5, 1.5], [2.5, 2.5], [1.5, 2.5]];
        let env = triangulate(&outer, &[pillar], Costs::Unit).unwrap();
        assert_eq!(env.regions.len(), 8);
        // Every triangle has a neighbour, and the dual graph is connected.
        let mut seen = vec![false; env.regions.len()];
        let mut stack = vec![0];
        seen[0] = true;
        while let Some(v) = stack.pop() {
            for &(w, _) in &env.adjacency[v] {
                if !seen[w.index()] {
                    seen[w.index()] = true;
                    stack.push(w.index());
                }
            }
        }
        assert!(seen.iter().all(|&s| s));
    }
}
