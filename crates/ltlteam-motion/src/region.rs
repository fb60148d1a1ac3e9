//! A region's controller: its polygon split into cells (itself when it is
//! an axis-aligned rectangle or a triangle whose exit is a whole side, a
//! split from the exit towards its farthest corners when it is convex, ear
//! clipping otherwise), the
//! cells chained towards the exit (each leaves through the facet it
//! shares with the next, the last through the border with the next
//! region), or towards a home cell that keeps a robot inside.

use crate::cell::Cell;
use crate::geometry::{add, ccw, convex, norm, scale, segment_distance, shared_segment, sub, P};

/// The controller of a region for one move (or for staying).
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// The region (index in the mission).
    pub region: usize,
    /// The region it drives to, or `None` for staying.
    pub exit: Option<usize>,
    /// The cells, tiling the region.
    pub cells: Vec<Cell>,
    /// For each cell, the cell it leaves into (`None`: the next region,
    /// or, for staying, the home cell, which keeps the robot).
    pub next: Vec<Option<usize>>,
    /// The worst time from anywhere in the region to the next region
    /// (the longest chain's sum); `None` for staying.
    pub time_bound: Option<f64>,
}

/// Why no controller could be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MotionError(pub String);

impl std::fmt::Display for MotionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for MotionError {}

/// The tolerance for points on one line or one place, relative to a
/// region's size.
const REL_EPS: f64 = 1e-7;

/// The size of a ring (its bounding box's diagonal).
pub(crate) fn size(ring: &[P]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in ring {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    norm(sub(hi, lo))
}

/// The controller that drives a robot anywhere in `ring` (region
/// `region`) into the region `exit` whose outline is `next` (through
/// their shared border), or that keeps it inside (`None`), at most `speed`
/// fast.
pub fn controller(
    region: usize,
    ring: &[P],
    exit: Option<(usize, &[P])>,
    speed: f64,
) -> Result<Controller, MotionError> {
    let eps = size(ring) * REL_EPS;
    let mut ring = ccw(ring, eps);
    if ring.len() < 3 {
        return Err(MotionError(
            "the region's outline has fewer than 3 corners".into(),
        ));
    }
    // The exit: the shared border, made an edge of the ring.
    let mut exit_edge = None;
    if let Some((_, next)) = exit {
        let next = ccw(next, eps);
        let (a, b) = shared_segment(&ring, &next, eps.max(size(&next) * REL_EPS))
            .ok_or_else(|| MotionError("the region shares no border with the next".into()))?;
        exit_edge = Some(insert_edge(&mut ring, a, b, eps)?);
    }
    let (cells_geo, exit_cell) = split(&ring, exit_edge, eps)?;
    // Chain: breadth first from the exit cell (or the home cell) over
    // shared facets.
    let home = match exit_cell {
        Some((c, _)) => c,
        None => largest(&cells_geo),
    };
    let n = cells_geo.len();
    let mut next: Vec<Option<usize>> = vec![None; n];
    let mut facet: Vec<Option<usize>> = vec![None; n];
    let mut seen = vec![false; n];
    seen[home] = true;
    facet[home] = exit_cell.map(|(_, f)| f);
    let mut queue = std::collections::VecDeque::from([home]);
    while let Some(c) = queue.pop_front() {
        for d in 0..n {
            if seen[d] {
                continue;
            }
            if let Some(f) = shared_facet(&cells_geo[d], &cells_geo[c], eps) {
                seen[d] = true;
                next[d] = Some(c);
                facet[d] = Some(f);
                queue.push_back(d);
            }
        }
    }
    if seen.iter().any(|s| !s) {
        return Err(MotionError("the region's cells do not connect".into()));
    }
    let beyond_region = exit.map(|(_, next)| ccw(next, eps));
    let cells: Vec<Cell> = cells_geo
        .iter()
        .zip(&facet)
        .zip(&next)
        .map(|((g, &f), &to)| {
            let mut cell = match g.len() {
                4 => Cell::rectangle([g[0], g[1], g[2], g[3]], f, speed),
                _ => Cell::triangle([g[0], g[1], g[2]], f, speed),
            };
            let beyond = match to {
                Some(d) => Some(&cells_geo[d][..]),
                None => beyond_region.as_deref(),
            };
            if let (Some(_), Some(beyond)) = (f, beyond) {
                cell.aim_into(beyond, speed);
            }
            cell
        })
        .collect();
    // The longest chain to the exit.
    let time_bound = exit.map(|_| {
        (0..n)
            .map(|mut c| {
                let mut t = 0.0;
                loop {
                    t += cells[c].time_bound.unwrap_or(0.0);
                    match next[c] {
                        Some(d) => c = d,
                        None => break t,
                    }
                }
            })
            .fold(0.0, f64::max)
    });
    Ok(Controller {
        region,
        exit: exit.map(|(q, _)| q),
        cells,
        next,
        time_bound,
    })
}

/// Makes the segment `a`–`b` (on the ring's border) an edge of the ring,
/// splitting the edge it lies on; its index (vertices `i, i+1`).
fn insert_edge(ring: &mut Vec<P>, a: P, b: P, eps: f64) -> Result<usize, MotionError> {
    let n = ring.len();
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        if segment_distance(a, p, q) > eps || segment_distance(b, p, q) > eps {
            continue;
        }
        // Order a, b along p → q.
        let along = |x: P| crate::geometry::dot(sub(x, p), sub(q, p));
        let (a, b) = if along(a) <= along(b) { (a, b) } else { (b, a) };
        let mut inserted = Vec::new();
        if norm(sub(a, p)) > eps {
            inserted.push(a);
        }
        if norm(sub(b, q)) > eps {
            inserted.push(b);
        }
        let start = if norm(sub(a, p)) > eps { i + 1 } else { i };
        for (k, x) in inserted.into_iter().enumerate() {
            ring.insert(i + 1 + k, x);
        }
        return Ok(start % ring.len());
    }
    Err(MotionError(
        "the shared border lies on no edge of the region".into(),
    ))
}

/// The cells' corners (counter-clockwise) and the exit cell with its exit
/// facet.
type Split = (Vec<Vec<P>>, Option<(usize, usize)>);

fn split(ring: &[P], exit_edge: Option<usize>, eps: f64) -> Result<Split, MotionError> {
    let n = ring.len();
    if n == 4 && axis_rectangle(ring, eps) {
        // Corners from the lower left, counter-clockwise.
        let start = (0..4)
            .min_by(|&i, &j| {
                let (p, q) = (ring[i], ring[j]);
                (p[0] + p[1]).total_cmp(&(q[0] + q[1]))
            })
            .expect("four corners");
        let cell: Vec<P> = (0..4).map(|k| ring[(start + k) % 4]).collect();
        let facet = exit_edge.map(|e| (e + 4 - start) % 4);
        return Ok((vec![cell], facet.map(|f| (0, f))));
    }
    if n == 3 {
        return Ok((vec![ring.to_vec()], exit_edge.map(|e| (0, e))));
    }
    if convex(ring, eps) {
        // From the exit edge (q0 q1), the triangle to the corner farthest
        // from it, then the same on each side of that triangle: no cell
        // without area, though corners lie on one line (as where a shared
        // border was split off an edge).
        let e = exit_edge.unwrap_or(0);
        let chain: Vec<P> = (1..=n).map(|k| ring[(e + k) % n]).collect();
        let mut cells = Vec::with_capacity(n - 2);
        carve(&chain, eps, &mut cells);
        // The first cell (q0 q1 apex) has the exit as its facet 0.
        return Ok((cells, exit_edge.map(|_| (0, 0))));
    }
    // Ear clipping.
    use geo::TriangulateEarcut;
    let poly = geo::Polygon::new(
        geo::LineString::from(ring.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>()),
        vec![],
    );
    let mut cells = Vec::new();
    for t in poly.earcut_triangles() {
        let v = |c: geo::Coord<f64>| [c.x, c.y];
        let mut tri = vec![v(t.v1()), v(t.v2()), v(t.v3())];
        if crate::geometry::signed_area2(&tri) < 0.0 {
            tri.reverse();
        }
        if crate::geometry::signed_area2(&tri).abs() > eps * eps {
            cells.push(tri);
        }
    }
    let exit = match exit_edge {
        None => None,
        Some(e) => {
            let (a, b) = (ring[e], ring[(e + 1) % n]);
            let found = cells.iter().enumerate().find_map(|(c, t)| {
                (0..3)
                    .find(|&k| same(t[k], a, eps) && same(t[(k + 1) % 3], b, eps))
                    .map(|k| (c, k))
            });
            Some(found.ok_or_else(|| {
                MotionError("no cell of the region's triangulation has the exit as a side".into())
            })?)
        }
    };
    Ok((cells, exit))
}

/// Triangles of the convex polygon closed by `chain` and the edge from its
/// last point to its first (the base): the base with the farthest corner,
/// then each side.
fn carve(chain: &[P], eps: f64, out: &mut Vec<Vec<P>>) {
    if chain.len() < 3 {
        return;
    }
    let (a, b) = (chain[chain.len() - 1], chain[0]);
    let (m, far) = (1..chain.len() - 1)
        .map(|i| (i, crate::geometry::line_distance(chain[i], a, b)))
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .expect("a corner between");
    if far <= eps {
        return;
    }
    out.push(vec![a, b, chain[m]]);
    carve(&chain[..=m], eps, out);
    carve(&chain[m..], eps, out);
}

fn same(a: P, b: P, eps: f64) -> bool {
    norm(sub(a, b)) <= eps
}

fn axis_rectangle(r: &[P], eps: f64) -> bool {
    (0..4).all(|i| {
        let (p, q) = (r[i], r[(i + 1) % 4]);
        (p[0] - q[0]).abs() <= eps || (p[1] - q[1]).abs() <= eps
    })
}

/// The facet of `a` (counter-clockwise index) that `b` has too (reversed).
fn shared_facet(a: &[P], b: &[P], eps: f64) -> Option<usize> {
    (0..a.len()).find(|&i| {
        let (p, q) = (a[i], a[(i + 1) % a.len()]);
        (0..b.len()).any(|j| same(b[j], q, eps) && same(b[(j + 1) % b.len()], p, eps))
    })
}

fn largest(cells: &[Vec<P>]) -> usize {
    let area = |c: &Vec<P>| crate::geometry::signed_area2(c);
    (0..cells.len())
        .max_by(|&i, &j| area(&cells[i]).total_cmp(&area(&cells[j])))
        .expect("a cell")
}

/// The point of the region a staying controller converges to.
pub fn home(c: &Controller) -> Option<P> {
    c.cells.iter().find_map(|x| x.target)
}

/// The middle of a segment.
pub fn middle(a: P, b: P) -> P {
    scale(add(a, b), 0.5)
}
