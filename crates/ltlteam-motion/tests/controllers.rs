//! The controllers of every move and every wait on the case study's
//! polygons, a triangulated hall, a floor plan of rooms and a MovingAI
//! grid: each passes the vertex check, and trajectories from random
//! points (`LTLTEAM_MOTION_POINTS` per controller, 300 by default) leave
//! through the right border within the time bound, or stay and converge.

use ltlteam_env::Mission;
use ltlteam_motion::geometry::{inside, P};
use ltlteam_motion::integrate::leave;
use ltlteam_motion::{check::check, controller};
use std::path::Path;

fn mission(path: &str) -> Mission {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let file = root.join(path);
    let dir = file.parent().unwrap().to_path_buf();
    let text = std::fs::read_to_string(&file).unwrap();
    ltlteam_env::parse_mission_with(&text, &|name: &str| {
        std::fs::read(dir.join(name)).map_err(|e| e.to_string())
    })
    .unwrap()
}

fn points() -> usize {
    std::env::var("LTLTEAM_MOTION_POINTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

/// Seeded points of the region (rejection sampling in its box).
fn random_points(ring: &[P], n: usize, seed: u64) -> Vec<P> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in ring {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407)
        | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = Vec::new();
    while out.len() < n {
        let x = [
            lo[0] + (hi[0] - lo[0]) * next(),
            lo[1] + (hi[1] - lo[1]) * next(),
        ];
        if ltlteam_env::polygons::contains(ring, x) {
            out.push(x);
        }
    }
    out
}

#[derive(Default, Debug)]
struct Figures {
    controllers: usize,
    trajectories: usize,
    worst_time_ratio: f64,
    least_margin: f64,
}

/// Every move between adjacent regions (at most `pairs`) and every wait.
fn every_controller(m: &Mission, pairs: usize, speed: f64) -> Figures {
    let env = &m.environment;
    let mut f = Figures {
        least_margin: f64::INFINITY,
        ..Default::default()
    };
    let n = points();
    let ring = |q: usize| env.regions[q].polygon.as_deref().unwrap();
    let mut moves: Vec<(usize, Option<usize>)> = Vec::new();
    for (q, adj) in env.adjacency.iter().enumerate() {
        moves.push((q, None));
        for (r, _) in adj {
            moves.push((q, Some(r.index())));
        }
    }
    moves.truncate(pairs);
    for (k, &(q, exit)) in moves.iter().enumerate() {
        let next = exit.map(|r| (r, ring(r)));
        let c = controller(q, ring(q), next, speed).unwrap_or_else(|e| {
            panic!(
                "{} to {:?}: {e}",
                env.regions[q].name,
                exit.map(|r| &env.regions[r].name)
            )
        });
        let ok = check(&c, ring(q), next.map(|(_, r)| r), speed)
            .unwrap_or_else(|e| panic!("{}: {:?}", env.regions[q].name, e));
        f.least_margin = f.least_margin.min(ok.margin);
        f.controllers += 1;
        for x in random_points(ring(q), n, k as u64) {
            f.trajectories += 1;
            match exit {
                Some(r) => {
                    let t = c.time_bound.unwrap();
                    let dt = t / 400.0;
                    let out = leave(&c, x, dt, t + 2.0 * dt).unwrap_or_else(|| {
                        panic!(
                            "from {x:?} in {} the robot is still inside after {t}",
                            env.regions[q].name
                        )
                    });
                    // Left into the next region, not another.
                    assert!(
                        inside(ring(r), out.point, 1e-6 * (speed * t)),
                        "from {x:?} in {} the robot left at {:?}, outside {}",
                        env.regions[q].name,
                        out.point,
                        env.regions[r].name
                    );
                    f.worst_time_ratio = f.worst_time_ratio.max(out.time / t);
                }
                None => {
                    // Stays inside, and comes near its target.
                    let target = ltlteam_motion::region::home(&c).unwrap();
                    let (lo, hi) = ring(q).iter().fold(
                        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
                        |(lo, hi), p| {
                            (
                                [lo[0].min(p[0]), lo[1].min(p[1])],
                                [hi[0].max(p[0]), hi[1].max(p[1])],
                            )
                        },
                    );
                    let scale = ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2)).sqrt();
                    let (mut y, mut k) = (x, c.cell_at(x).unwrap());
                    let dt = 0.01 * scale / speed;
                    for _ in 0..4000 {
                        let (z, now, _) = c.advance(k, y, dt);
                        y = z;
                        assert!(
                            matches!(now, ltlteam_motion::integrate::Now::In(_)),
                            "staying in {} from {x:?}, the robot left at {y:?}",
                            env.regions[q].name
                        );
                        if let ltlteam_motion::integrate::Now::In(j) = now {
                            k = j;
                        }
                    }
                    let close = ltlteam_motion::geometry::segment_distance(y, target, target);
                    assert!(
                        close <= 0.01 * scale,
                        "{close} from the target of {}",
                        env.regions[q].name
                    );
                }
            }
        }
    }
    eprintln!("{} controllers, {} trajectories: worst exit time over bound {:.4}, least vertex margin {:.4}", f.controllers, f.trajectories, f.worst_time_ratio, f.least_margin);
    f
}

#[test]
fn the_case_study_s_moves_leave_through_the_border_they_cross() {
    let m = mission("examples/kloetzer-belta-2006.yaml");
    let f = every_controller(&m, usize::MAX, 0.05);
    let e = &m.environment;
    assert_eq!(f.controllers, e.regions.len() + 2 * e.edges.len());
    assert!(f.worst_time_ratio <= 1.0 + 1e-9, "{f:?}");
    assert!(f.least_margin > 0.0);
}

#[test]
fn a_triangulated_hall_and_a_floor_plan_of_rooms() {
    for path in [
        "examples/floorplan/free-space.yaml",
        "examples/floorplan/mission.yaml",
    ] {
        let f = every_controller(&mission(path), usize::MAX, 1.0);
        assert!(
            f.controllers > 0 && f.worst_time_ratio <= 1.0 + 1e-9,
            "{path}: {f:?}"
        );
    }
}

#[test]
fn grid_cells_are_rectangles_with_bilinear_fields() {
    let text = "environment:\n  grid:\n    map: examples/movingai/random-64-64-10.map\nrobots:\n  - {name: R1, start: c36_9}\ntask: \"G F c36_9\"\n";
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let m = ltlteam_env::parse_mission_with(text, &|name: &str| {
        std::fs::read(root.join(name)).map_err(|e| e.to_string())
    })
    .unwrap();
    let f = every_controller(&m, 200, 1.0);
    assert_eq!(f.controllers, 200);
    assert!(f.worst_time_ratio <= 1.0 + 1e-9, "{f:?}");
    let c = controller(
        0,
        m.environment.regions[0].polygon.as_deref().unwrap(),
        None,
        1.0,
    )
    .unwrap();
    assert_eq!(c.cells.len(), 1);
    assert_eq!(
        c.cells[0].interpolation,
        ltlteam_motion::Interpolation::Bilinear
    );
}
