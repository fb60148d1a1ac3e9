//! Where regions are drawn: their polygon, their point, or a deterministic
//! force-directed layout of the adjacency graph.

use ltlteam_env::Environment;

pub struct Shape {
    pub polygon: Option<Vec<[f64; 2]>>,
    pub centre: [f64; 2],
}

pub use ltlteam_env::polygons::centroid;

pub fn shapes(env: &Environment) -> Vec<Shape> {
    let has_geometry = env
        .regions
        .iter()
        .all(|r| r.polygon.is_some() || r.at.is_some());
    if has_geometry {
        return env
            .regions
            .iter()
            .map(|r| Shape {
                centre: r
                    .at
                    .unwrap_or_else(|| centroid(r.polygon.as_ref().expect("polygon or point"))),
                polygon: r.polygon.clone(),
            })
            .collect();
    }
    force_layout(env)
        .into_iter()
        .map(|c| Shape {
            polygon: None,
            centre: c,
        })
        .collect()
}

/// Fruchterman–Reingold from points on a circle, with a fixed number of
/// rounds: the same mission always gets the same picture.
fn force_layout(env: &Environment) -> Vec<[f64; 2]> {
    let n = env.regions.len();
    let mut pos: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            [t.cos(), t.sin()]
        })
        .collect();
    if n < 3 {
        return pos;
    }
    let k = (4.0 / n as f64).sqrt();
    let mut temperature = 0.2;
    for _ in 0..300 {
        let mut disp = vec![[0.0f64; 2]; n];
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    let d = [pos[i][0] - pos[j][0], pos[i][1] - pos[j][1]];
                    let len = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-6);
                    let f = k * k / len;
                    disp[i][0] += d[0] / len * f;
                    disp[i][1] += d[1] / len * f;
                }
            }
        }
        for &(a, b, _) in &env.edges {
            let (i, j) = (a.index(), b.index());
            let d = [pos[i][0] - pos[j][0], pos[i][1] - pos[j][1]];
            let len = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-6);
            let f = len * len / k;
            disp[i][0] -= d[0] / len * f;
            disp[i][1] -= d[1] / len * f;
            disp[j][0] += d[0] / len * f;
            disp[j][1] += d[1] / len * f;
        }
        for i in 0..n {
            let len = (disp[i][0] * disp[i][0] + disp[i][1] * disp[i][1])
                .sqrt()
                .max(1e-9);
            let step = len.min(temperature);
            pos[i][0] += disp[i][0] / len * step;
            pos[i][1] += disp[i][1] / len * step;
        }
        temperature *= 0.985;
    }
    pos
}

pub fn bounds(shapes: &[Shape]) -> ([f64; 2], [f64; 2]) {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for s in shapes {
        let pts = s.polygon.clone().unwrap_or_else(|| vec![s.centre]);
        for p in pts {
            for d in 0..2 {
                min[d] = min[d].min(p[d]);
                max[d] = max[d].max(p[d]);
            }
        }
    }
    (min, max)
}
