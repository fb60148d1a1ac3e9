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

/// Every move between adjacent regions (at most `pairs`) and every wait,
/// for robots of this reach (the regions' walls moved in by it; regions
/// and passages it takes away are skipped).
fn every_controller(m: &Mission, pairs: usize, speed: f64, reach: f64) -> Figures {
    let env = &m.environment;
    let ws = ltlteam_motion::Workspace::new(m, reach).unwrap();
    let mut f = Figures {
        least_margin: f64::INFINITY,
        ..Default::default()
    };
    let n = points();
    let ring = |q: usize| ws.ring(q).unwrap();
    let mut moves: Vec<(usize, Option<usize>)> = Vec::new();
    for (q, adj) in env.adjacency.iter().enumerate() {
        if ws.ring(q).is_none() {
            continue;
        }
        moves.push((q, None));
        for (r, _) in adj {
            let r = r.index();
            if !ws.closed.contains(&(q.min(r), q.max(r))) {
                moves.push((q, Some(r)));
            }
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
    let f = every_controller(&m, usize::MAX, 0.05, 0.0);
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
        let f = every_controller(&mission(path), usize::MAX, 1.0, 0.0);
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
    let f = every_controller(&m, 200, 1.0, 0.0);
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

#[test]
fn a_safety_radius_moves_the_walls_in_and_the_controllers_keep_their_guarantees() {
    let m = mission("examples/kloetzer-belta-2006.yaml");
    let e = &m.environment;
    // A small radius takes nothing away; the controllers hold on the
    // shrunk regions.
    let ws = ltlteam_motion::Workspace::new(&m, 0.01).unwrap();
    assert!(ws.too_small.is_empty() && ws.closed.is_empty(), "{ws:?}");
    let f = every_controller(&m, usize::MAX, 0.05, 0.01);
    assert_eq!(f.controllers, e.regions.len() + 2 * e.edges.len());
    assert!(f.worst_time_ratio <= 1.0 + 1e-9, "{f:?}");
    // A shrunk region lies inside its region, a wall's width away from
    // the walls, and keeps its borders with its neighbours.
    for (q, r) in e.regions.iter().enumerate() {
        let (full, shrunk) = (r.polygon.as_deref().unwrap(), ws.ring(q).unwrap());
        assert!(shrunk.iter().all(|&p| inside(full, p, 1e-9)));
        assert!(
            ltlteam_motion::geometry::signed_area_of(shrunk)
                < ltlteam_motion::geometry::signed_area_of(full).abs() + 1e-12
        );
    }
    // A larger radius closes the short border between q10 and q11, then
    // more; the move across it is refused by name.
    let q = |n: &str| e.regions.iter().position(|r| r.name == n).unwrap();
    let ws = ltlteam_motion::Workspace::new(&m, 0.03).unwrap();
    assert_eq!(
        ws.closed,
        vec![(q("q10").min(q("q11")), q("q10").max(q("q11")))]
    );
    let err =
        ltlteam_motion::controllers(&m, &ws, &[(q("q11"), Some(q("q10")))], 0.05).unwrap_err();
    assert!(err.0.contains("closed"), "{}", err.0);
    // Half the workspace's height: every region on its outline is too
    // small; the ones inside it (no walls) keep their outline.
    let ws = ltlteam_motion::Workspace::new(&m, 0.5).unwrap();
    assert!(
        ws.too_small.len() >= e.regions.len() / 2,
        "{:?}",
        ws.too_small
    );
    for (q, r) in e.regions.iter().enumerate() {
        if let Some(kept) = ws.ring(q) {
            let full =
                ltlteam_motion::geometry::signed_area_of(r.polygon.as_deref().unwrap()).abs();
            let kept = ltlteam_motion::geometry::signed_area_of(kept).abs();
            assert!(
                (kept - full).abs() < 1e-12,
                "{} lost area without walls",
                r.name
            );
        }
    }
}

/// Every move of `m` through a border at least four steps long, followed
/// as a sampled executor would: the velocity at the robot's point held
/// for `step / speed` seconds at a time (Euler steps of length `step`),
/// from random points. The count of runs that enter a region other than
/// the move's two (or leave the map) before they cross, and of runs.
/// (A border shorter than a few steps, such as the case study's 5 mm
/// passages into its obstacles, is missed by steps that size.)
fn sampled_moves(m: &Mission, speed: f64, step: f64) -> (usize, usize) {
    let env = &m.environment;
    let ws = ltlteam_motion::Workspace::new(m, 0.0).unwrap();
    let ring = |q: usize| ws.ring(q).unwrap();
    let (mut wrong, mut runs) = (0, 0);
    let dt = step / speed;
    for (q, adj) in env.adjacency.iter().enumerate() {
        for (r, _) in adj {
            let r = r.index();
            let (a, b) = ltlteam_motion::geometry::shared_segment(ring(q), ring(r), 1e-9).unwrap();
            if ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt() < 4.0 * step {
                continue;
            }
            let c = controller(q, ring(q), Some((r, ring(r))), speed).unwrap();
            for mut x in random_points(ring(q), 60, (q * 1000 + r) as u64) {
                runs += 1;
                for _ in 0..10_000 {
                    let v = c.velocity_or_back(x, speed);
                    x = [x[0] + v[0] * dt, x[1] + v[1] * dt];
                    let in_r = inside(ring(r), x, 1e-9);
                    if in_r && !inside(ring(q), x, 1e-9) {
                        break;
                    }
                    if !in_r && !inside(ring(q), x, 1e-9) {
                        wrong += 1;
                        break;
                    }
                    if in_r {
                        // On the border, under the next region's staying
                        // controller in the executor; here: arrived.
                        break;
                    }
                }
            }
        }
    }
    (wrong, runs)
}

#[test]
fn a_sampled_robot_at_a_corner_stays_in_the_regions_of_its_move() {
    // Steps of 2.5 % of the map's width: before the exit vertices were
    // aimed into the next cell, 15 of these 1,920 runs of the case study
    // slipped into a third region or off the map at a corner.
    let m = mission("examples/kloetzer-belta-2006.yaml");
    let (wrong, runs) = sampled_moves(&m, 0.5, 0.025);
    eprintln!("{wrong} of {runs} sampled runs left the regions of their move");
    assert!(runs > 1000);
    assert_eq!(wrong, 0);
}
