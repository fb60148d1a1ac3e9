//! Plane geometry for the controllers: vectors, facet normals, the border
//! two polygons share, points in triangles.

/// A point or a vector of the plane.
pub type P = [f64; 2];

pub(crate) fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}

pub(crate) fn add(a: P, b: P) -> P {
    [a[0] + b[0], a[1] + b[1]]
}

pub(crate) fn scale(a: P, k: f64) -> P {
    [a[0] * k, a[1] * k]
}

pub(crate) fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

pub(crate) fn cross(a: P, b: P) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

pub(crate) fn norm(a: P) -> f64 {
    dot(a, a).sqrt()
}

pub(crate) fn unit(a: P) -> P {
    let n = norm(a);
    if n == 0.0 {
        a
    } else {
        scale(a, 1.0 / n)
    }
}

/// The signed area of a ring (positive counter-clockwise).
pub fn signed_area_of(ring: &[P]) -> f64 {
    signed_area2(ring) / 2.0
}

/// Twice the signed area of a ring (positive counter-clockwise).
pub(crate) fn signed_area2(ring: &[P]) -> f64 {
    (0..ring.len())
        .map(|i| cross(ring[i], ring[(i + 1) % ring.len()]))
        .sum()
}

/// The ring counter-clockwise, without a closing repeat of its first
/// point and without repeated consecutive points.
pub(crate) fn ccw(ring: &[P], eps: f64) -> Vec<P> {
    let mut out: Vec<P> = Vec::with_capacity(ring.len());
    for &p in ring {
        if out.last().is_none_or(|&q| norm(sub(p, q)) > eps) {
            out.push(p);
        }
    }
    while out.len() > 1 && norm(sub(out[0], out[out.len() - 1])) <= eps {
        out.pop();
    }
    if signed_area2(&out) < 0.0 {
        out.reverse();
    }
    out
}

/// The outward unit normal of the edge `a → b` of a counter-clockwise
/// ring.
pub fn outward(a: P, b: P) -> P {
    let d = sub(b, a);
    unit([d[1], -d[0]])
}

/// The distance from `p` to the line through `a` and `b`.
pub(crate) fn line_distance(p: P, a: P, b: P) -> f64 {
    cross(sub(b, a), sub(p, a)).abs() / norm(sub(b, a))
}

/// Whether a counter-clockwise ring is convex (collinear points allowed).
pub(crate) fn convex(ring: &[P], eps: f64) -> bool {
    let n = ring.len();
    (0..n).all(|i| {
        let (a, b, c) = (ring[i], ring[(i + 1) % n], ring[(i + 2) % n]);
        cross(sub(b, a), sub(c, b)) >= -eps * norm(sub(b, a)).max(norm(sub(c, b)))
    })
}

/// The longest segment on the borders of both rings (edges that lie on
/// one line and overlap), if it is longer than `eps`.
pub fn shared_segment(a: &[P], b: &[P], eps: f64) -> Option<(P, P)> {
    let mut best: Option<(f64, P, P)> = None;
    for i in 0..a.len() {
        let (p, q) = (a[i], a[(i + 1) % a.len()]);
        let len = norm(sub(q, p));
        if len <= eps {
            continue;
        }
        let d = scale(sub(q, p), 1.0 / len);
        for j in 0..b.len() {
            let (r, s) = (b[j], b[(j + 1) % b.len()]);
            if line_distance(r, p, q) > eps || line_distance(s, p, q) > eps {
                continue;
            }
            // Positions along p → q.
            let (tr, ts) = (dot(sub(r, p), d), dot(sub(s, p), d));
            let lo = tr.min(ts).max(0.0);
            let hi = tr.max(ts).min(len);
            if hi - lo > eps && best.is_none_or(|(l, _, _)| hi - lo > l) {
                best = Some((hi - lo, add(p, scale(d, lo)), add(p, scale(d, hi))));
            }
        }
    }
    best.map(|(_, x, y)| (x, y))
}

/// The barycentric coordinates of `x` in the triangle `t`.
pub(crate) fn barycentric(t: &[P; 3], x: P) -> [f64; 3] {
    let det = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    let l1 = cross(sub(x, t[0]), sub(t[2], t[0])) / det;
    let l2 = cross(sub(t[1], t[0]), sub(x, t[0])) / det;
    [1.0 - l1 - l2, l1, l2]
}

/// Whether `x` lies in the polygon `ring` or within `eps` of its border.
pub fn inside(ring: &[P], x: P, eps: f64) -> bool {
    if ltlteam_env::polygons::contains(ring, x) {
        return true;
    }
    (0..ring.len()).any(|i| segment_distance(x, ring[i], ring[(i + 1) % ring.len()]) <= eps)
}

/// The point of the segment `a`–`b` nearest `x`.
pub(crate) fn nearest_on(x: P, a: P, b: P) -> P {
    let d = sub(b, a);
    let l2 = dot(d, d);
    let t = if l2 == 0.0 {
        0.0
    } else {
        (dot(sub(x, a), d) / l2).clamp(0.0, 1.0)
    };
    add(a, scale(d, t))
}

/// The distance from `x` to the segment `a`–`b`.
pub fn segment_distance(x: P, a: P, b: P) -> f64 {
    norm(sub(x, nearest_on(x, a, b)))
}

/// How much of the segment `a`–`b` lies on the border of `ring`.
pub(crate) fn overlap(a: P, b: P, ring: &[P], eps: f64) -> f64 {
    let len = norm(sub(b, a));
    if len <= eps {
        return 0.0;
    }
    let d = scale(sub(b, a), 1.0 / len);
    let mut parts: Vec<(f64, f64)> = Vec::new();
    for j in 0..ring.len() {
        let (r, s) = (ring[j], ring[(j + 1) % ring.len()]);
        if line_distance(r, a, b) > eps || line_distance(s, a, b) > eps {
            continue;
        }
        let (tr, ts) = (dot(sub(r, a), d), dot(sub(s, a), d));
        let (lo, hi) = (tr.min(ts).max(0.0), tr.max(ts).min(len));
        if hi > lo {
            parts.push((lo, hi));
        }
    }
    parts.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (mut covered, mut end) = (0.0, 0.0f64);
    for (lo, hi) in parts {
        let lo = lo.max(end);
        if hi > lo {
            covered += hi - lo;
            end = hi;
        }
    }
    covered
}

/// The convex counter-clockwise ring cut by the half-plane on the inner
/// side of the line through `a` (outward normal `n`) moved in by `by`
/// (Sutherland–Hodgman).
pub(crate) fn clip(ring: &[P], a: P, n: P, by: f64) -> Vec<P> {
    let side = |p: P| dot(sub(p, a), n) + by; // <= 0 inside
    let mut out = Vec::new();
    for i in 0..ring.len() {
        let (p, q) = (ring[i], ring[(i + 1) % ring.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp <= 0.0 {
            out.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            out.push(add(p, scale(sub(q, p), t)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shared_segment_is_the_overlap_of_collinear_edges() {
        let a = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
        let b = [[2.0, 0.5], [3.0, 0.5], [3.0, 2.0], [2.0, 2.0]];
        let (p, q) = shared_segment(&a, &b, 1e-9).unwrap();
        let mut ys = [p[1], q[1]];
        ys.sort_by(f64::total_cmp);
        assert_eq!((p[0], q[0]), (2.0, 2.0));
        assert_eq!(ys, [0.5, 1.0]);
        // A corner touch is no border.
        let c = [[2.0, 1.0], [3.0, 1.0], [3.0, 2.0]];
        assert!(shared_segment(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]], &c, 1e-9).is_none());
    }

    #[test]
    fn a_ring_clipped_by_a_moved_half_plane_loses_that_strip() {
        let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        // The right side moved in by 0.5.
        let c = clip(&sq, [2.0, 0.0], [1.0, 0.0], 0.5);
        assert!((signed_area2(&c) / 2.0 - 3.0).abs() < 1e-12, "{c:?}");
        assert!(clip(&sq, [2.0, 0.0], [1.0, 0.0], 3.0).is_empty());
        // Half of the bottom edge lies on another ring's border.
        let other = [[1.0, 0.0], [3.0, 0.0], [3.0, -1.0], [1.0, -1.0]];
        assert!((overlap([0.0, 0.0], [2.0, 0.0], &other, 1e-9) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn rings_are_made_counter_clockwise_and_convexity_is_read() {
        let r = ccw(
            &[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
            1e-12,
        );
        assert_eq!(r.len(), 4);
        assert!(signed_area2(&r) > 0.0);
        assert!(convex(&r, 1e-12));
        let l = ccw(
            &[
                [0.0, 0.0],
                [2.0, 0.0],
                [2.0, 1.0],
                [1.0, 1.0],
                [1.0, 2.0],
                [0.0, 2.0],
            ],
            1e-12,
        );
        assert!(!convex(&l, 1e-12));
    }
}
