//! The controllers of a plan and the team's continuous trace under them,
//! as documents (docs/motion.md): `ltlteam controllers` and
//! `ltlteam trace`. Every controller is checked at its vertices
//! ([`ltlteam_motion::check::check`]) before it is written.

use crate::document::PlanDocument;
use crate::error::{Error, ErrorKind};
use ltlteam_env::Mission;
use ltlteam_motion::{Controller, Interpolation};
use serde::Serialize;
use std::collections::HashMap;

/// The schema of controllers documents.
pub const CONTROLLERS_SCHEMA: &str = "ltlteam/controllers/v1";
/// The schema of trace documents.
pub const TRACE_SCHEMA: &str = "ltlteam/trace/v1";

/// A controllers document.
#[derive(Clone, Debug, Serialize)]
pub struct ControllersDocument {
    /// [`CONTROLLERS_SCHEMA`].
    pub schema: String,
    /// The speed bound of every velocity.
    pub speed: f64,
    /// How far the robot reaches from its controlled point (its safety
    /// radius): the regions' walls were moved in by it.
    pub reach: f64,
    /// Regions too small for that reach.
    pub too_small: Vec<String>,
    /// Passages that reach closes.
    pub closed: Vec<[String; 2]>,
    /// One per move and wait of the plan.
    pub controllers: Vec<ControllerDocument>,
}

/// One region's controller for a move or a wait.
#[derive(Clone, Debug, Serialize)]
pub struct ControllerDocument {
    /// The region.
    pub region: String,
    /// The region it drives to; `null` for staying.
    pub exit: Option<String>,
    /// The worst time from anywhere in the region to the next; `null` for
    /// staying.
    pub time_bound: Option<f64>,
    /// Cells tiling the region.
    pub cells: Vec<CellDocument>,
}

/// A cell and its vertex velocities.
#[derive(Clone, Debug, Serialize)]
pub struct CellDocument {
    /// Counter-clockwise.
    pub vertices: Vec<[f64; 2]>,
    /// One per vertex.
    pub velocities: Vec<[f64; 2]>,
    /// `barycentric` (a triangle) or `bilinear` (an axis-aligned
    /// rectangle, corners from the lower left).
    pub interpolation: &'static str,
    /// The facet it leaves through (vertex indices), `null` for the cell
    /// that keeps a staying robot.
    pub exit_facet: Option<[usize; 2]>,
    /// The cell it leaves into (index in `cells`), `null` for the next
    /// region (or for the cell that keeps a staying robot).
    pub next: Option<usize>,
    /// The worst time to its exit facet.
    pub time_bound: Option<f64>,
    /// Where a staying robot converges to.
    pub target: Option<[f64; 2]>,
}

fn bad(m: impl Into<String>) -> Error {
    Error::new(ErrorKind::Document, m)
}

/// Configurations by region index.
type Configs = Vec<Vec<usize>>;

/// The plan's configurations by region index: prefix, then the cycle.
fn lists(mission: &Mission, doc: &PlanDocument) -> Result<(Configs, Configs), Error> {
    let ids = |cs: &[Vec<String>]| -> Result<Vec<Vec<usize>>, Error> {
        cs.iter()
            .map(|c| {
                c.iter()
                    .map(|r| {
                        mission
                            .environment
                            .region(r)
                            .map(|x| x.index())
                            .ok_or_else(|| bad(format!("the plan names an unknown region '{r}'")))
                    })
                    .collect()
            })
            .collect()
    };
    let prefix = ids(doc.prefix.as_deref().unwrap_or_default())?;
    let suffix = ids(doc.suffix.as_deref().unwrap_or_default())?;
    if suffix.is_empty() {
        return Err(bad("the plan has no cycle"));
    }
    Ok((prefix, suffix))
}

/// A plan's controllers and the workspace they were made in.
#[derive(Clone, Debug)]
pub struct Made {
    /// One per move and wait of the plan.
    pub controllers: Vec<Controller>,
    /// The regions as the robots' controlled points may use them.
    pub workspace: ltlteam_motion::Workspace,
}

/// The controllers of every move and wait of a plan (which the caller
/// has verified), for robots that reach `reach` from their controlled
/// point (0 for points), each checked at its vertices.
pub fn plan_controllers(
    mission: &Mission,
    doc: &PlanDocument,
    speed: f64,
    reach: f64,
) -> Result<Made, Error> {
    if !(speed.is_finite() && speed > 0.0) {
        return Err(Error::new(
            ErrorKind::Settings,
            format!("the speed is {speed}; it is a number above 0"),
        ));
    }
    if !(reach.is_finite() && reach >= 0.0) {
        return Err(Error::new(
            ErrorKind::Settings,
            format!("the radius is {reach}; it is a distance of 0 or more"),
        ));
    }
    let (prefix, suffix) = lists(mission, doc)?;
    let mut uses = ltlteam_motion::uses(&prefix, &suffix);
    // A robot that moves on arrives somewhere it may wait: every region
    // of the run gets its staying controller.
    for c in prefix.iter().chain(&suffix) {
        for &q in c {
            if !uses.contains(&(q, None)) {
                uses.push((q, None));
            }
        }
    }
    let motion = |e: ltlteam_motion::MotionError| Error::new(ErrorKind::Motion, e.0);
    let workspace = ltlteam_motion::Workspace::new(mission, reach).map_err(motion)?;
    let made = ltlteam_motion::controllers(mission, &workspace, &uses, speed).map_err(motion)?;
    let env = &mission.environment;
    for c in &made {
        let ring = workspace.ring(c.region).expect("made");
        let next = c.exit.map(|r| workspace.ring(r).expect("made"));
        ltlteam_motion::check::check(c, ring, next, speed).map_err(|b| {
            Error::new(
                ErrorKind::Motion,
                format!(
                    "the controller of {} fails its check: {}",
                    env.regions[c.region].name, b.0
                ),
            )
        })?;
    }
    Ok(Made {
        controllers: made,
        workspace,
    })
}

/// The controllers as a document.
pub fn controllers_document(mission: &Mission, made: &Made, speed: f64) -> ControllersDocument {
    let name = |q: usize| mission.environment.regions[q].name.clone();
    let ws = &made.workspace;
    ControllersDocument {
        schema: CONTROLLERS_SCHEMA.to_owned(),
        speed,
        reach: ws.reach,
        too_small: ws.too_small.iter().map(|&q| name(q)).collect(),
        closed: ws.closed.iter().map(|&(a, b)| [name(a), name(b)]).collect(),
        controllers: made
            .controllers
            .iter()
            .map(|c| ControllerDocument {
                region: name(c.region),
                exit: c.exit.map(name),
                time_bound: c.time_bound,
                cells: c
                    .cells
                    .iter()
                    .zip(&c.next)
                    .map(|(cell, next)| CellDocument {
                        vertices: cell.vertices.clone(),
                        velocities: cell.velocities.clone(),
                        interpolation: match cell.interpolation {
                            Interpolation::Barycentric => "barycentric",
                            Interpolation::Bilinear => "bilinear",
                        },
                        exit_facet: cell.exit_facet,
                        next: *next,
                        time_bound: cell.time_bound,
                        target: cell.target,
                    })
                    .collect(),
            })
            .collect(),
    }
}

/// A trace document.
#[derive(Clone, Debug, Serialize)]
pub struct TraceDocument {
    /// [`TRACE_SCHEMA`].
    pub schema: String,
    /// The robots, in the plan's order.
    pub robots: Vec<String>,
    /// Sample times.
    pub t: Vec<f64>,
    /// Per robot, its position at each time.
    pub positions: serde_json::Map<String, serde_json::Value>,
    /// Per robot, its region at each time.
    pub regions: serde_json::Map<String, serde_json::Value>,
    /// For unicycles: per robot, its heading (radians) at each time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub headings: Option<serde_json::Map<String, serde_json::Value>>,
    /// For unicycles: per robot, its axle's position at each time (the
    /// controlled point is `offset` ahead of it, along the heading).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bodies: Option<serde_json::Map<String, serde_json::Value>>,
    /// What the trace checks.
    pub checks: TraceChecks,
}

/// The checks of a trace.
#[derive(Clone, Debug, Serialize)]
pub struct TraceChecks {
    /// Every robot's regions, in order, are its plan's (prefix, one
    /// round of the cycle, back to the cycle's start).
    pub regions_follow_the_plan: bool,
    /// Moves that entered another region than the plan's.
    pub wrong_facets: usize,
    /// The smallest distance between two robots.
    pub min_distance: f64,
    /// Each step's duration (the lockstep run).
    pub step_durations: Vec<f64>,
    /// Each robot's time at the end of its last move (a scheduled run).
    pub finish_times: Vec<f64>,
    /// The whole run's duration.
    pub makespan: f64,
    /// Whether the run followed a schedule (else the lockstep run).
    pub scheduled: bool,
    /// Rotations that went on together.
    pub rotations: usize,
    /// For unicycles: the offset, the largest turning rate met and its
    /// bound (`speed / offset`), the smallest distance between axles.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unicycle: Option<UnicycleChecks>,
}

/// A unicycle team's checks.
#[derive(Clone, Debug, Serialize)]
pub struct UnicycleChecks {
    /// The controlled point's distance ahead of the axle.
    pub offset: f64,
    /// The largest turning rate met (radians per second).
    pub max_turn_rate: f64,
    /// Its bound, `speed / offset`.
    pub turn_rate_bound: f64,
    /// The smallest distance between two axles.
    pub min_body_distance: f64,
}

/// The team's trace through the plan (prefix, one round of the cycle,
/// back to its start) under `made`, sampled every `dt` (by default a
/// fiftieth of the quickest move's bound).
pub fn trace(
    mission: &Mission,
    doc: &PlanDocument,
    made: &Made,
    dt: Option<f64>,
    unicycle: Option<f64>,
    schedule: Option<(&ltlteam_exec::Execution, &ltlteam_exec::Schedule)>,
) -> Result<(ltlteam_motion::trace::Trace, TraceDocument), Error> {
    if let Some(l) = unicycle.filter(|l| !(l.is_finite() && *l > 0.0)) {
        return Err(Error::new(
            ErrorKind::Settings,
            format!("the unicycle's offset is {l}; it is a distance above 0"),
        ));
    }
    let (prefix, suffix) = lists(mission, doc)?;
    let run: Vec<Vec<usize>> = prefix
        .iter()
        .chain(&suffix)
        .chain(std::iter::once(&suffix[0]))
        .cloned()
        .collect();
    let ws = &made.workspace;
    let made = &made.controllers;
    let by: HashMap<(usize, Option<usize>), Controller> = made
        .iter()
        .map(|c| ((c.region, c.exit), c.clone()))
        .collect();
    let quickest = made
        .iter()
        .filter_map(|c| c.time_bound)
        .fold(f64::INFINITY, f64::min);
    let slowest = made.iter().filter_map(|c| c.time_bound).fold(0.0, f64::max);
    let dt = match dt {
        Some(d) if d.is_finite() && d > 0.0 => d,
        Some(d) => {
            return Err(Error::new(
                ErrorKind::Settings,
                format!("the time step is {d}; it is a number above 0"),
            ))
        }
        None if quickest.is_finite() => quickest / 50.0,
        None => 0.1,
    };
    let env = &mission.environment;
    let rings = |q: usize| ws.ring(q).map(<[_]>::to_vec).unwrap_or_default();
    // A step takes at most its slowest move, waits for free regions
    // included: robots in a row each wait for the one ahead.
    let limit = (slowest + dt) * (mission.robots.len() as f64 + 2.0) * 2.0;
    let body = unicycle.map(|offset| ltlteam_motion::trace::Unicycle { offset });
    let t = match schedule {
        None => ltlteam_motion::trace::trace(&run, &by, &rings, dt, limit, body),
        Some((e, sched)) => {
            let scheduled = one_round(e, sched);
            let whole = limit * run.len() as f64;
            ltlteam_motion::trace::trace_scheduled(
                &run[0], &scheduled, &by, &rings, dt, whole, body,
            )
        }
    }
    .map_err(|e| Error::new(ErrorKind::Motion, e.0))?;
    let robots: Vec<String> = mission.robots.iter().map(|r| r.name.clone()).collect();
    let follows = (0..robots.len()).all(|i| {
        let mut seen: Vec<usize> = t.regions[i].clone();
        seen.dedup();
        let mut planned: Vec<usize> = run.iter().map(|c| c[i]).collect();
        planned.dedup();
        seen == planned
    });
    let round = |x: f64| (x * 1e6).round() / 1e6;
    let mut positions = serde_json::Map::new();
    let mut regions = serde_json::Map::new();
    for (i, r) in robots.iter().enumerate() {
        positions.insert(
            r.clone(),
            serde_json::json!(t.positions[i]
                .iter()
                .map(|p| [round(p[0]), round(p[1])])
                .collect::<Vec<_>>()),
        );
        regions.insert(
            r.clone(),
            serde_json::json!(t.regions[i]
                .iter()
                .map(|&q| env.regions[q].name.as_str())
                .collect::<Vec<_>>()),
        );
    }
    // Unicycles: headings, axles, and their checks.
    let (mut headings, mut bodies, mut checks) = (None, None, None);
    if let Some(offset) = unicycle {
        let speed = made
            .iter()
            .flat_map(|c| &c.cells)
            .flat_map(|c| &c.velocities)
            .map(|u| (u[0] * u[0] + u[1] * u[1]).sqrt())
            .fold(0.0, f64::max);
        let axle = |i: usize, k: usize| {
            let (p, th) = (t.positions[i][k], t.headings[i][k]);
            [p[0] - offset * th.cos(), p[1] - offset * th.sin()]
        };
        let mut least = f64::INFINITY;
        for k in 0..t.t.len() {
            for i in 0..robots.len() {
                for j in i + 1..robots.len() {
                    let (a, b) = (axle(i, k), axle(j, k));
                    least = least.min(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt());
                }
            }
        }
        let (mut h, mut b) = (serde_json::Map::new(), serde_json::Map::new());
        for (i, r) in robots.iter().enumerate() {
            h.insert(
                r.clone(),
                serde_json::json!(t.headings[i].iter().map(|&x| round(x)).collect::<Vec<_>>()),
            );
            b.insert(
                r.clone(),
                serde_json::json!((0..t.t.len())
                    .map(|k| {
                        let a = axle(i, k);
                        [round(a[0]), round(a[1])]
                    })
                    .collect::<Vec<_>>()),
            );
        }
        headings = Some(h);
        bodies = Some(b);
        checks = Some(UnicycleChecks {
            offset,
            max_turn_rate: t.max_turn_rate,
            turn_rate_bound: speed / offset,
            min_body_distance: least,
        });
    }
    let document = TraceDocument {
        schema: TRACE_SCHEMA.to_owned(),
        robots,
        t: t.t.iter().map(|&x| round(x)).collect(),
        positions,
        regions,
        headings,
        bodies,
        checks: TraceChecks {
            regions_follow_the_plan: follows,
            wrong_facets: t.wrong_facets,
            min_distance: t.min_distance,
            step_durations: if schedule.is_none() {
                t.steps.iter().map(|&x| round(x)).collect()
            } else {
                Vec::new()
            },
            finish_times: if schedule.is_some() {
                t.steps.iter().map(|&x| round(x)).collect()
            } else {
                Vec::new()
            },
            makespan: round(*t.t.last().unwrap_or(&0.0)),
            scheduled: schedule.is_some(),
            rotations: t.rotations,
            unicycle: checks,
        },
    };
    Ok((t, document))
}

/// One round of a scheduled execution: each robot's prefix moves and its
/// cycle's moves once, the orderings that bind them (an ordering of two
/// cycle moves with a lag binds later rounds only) and the joined moves.
fn one_round(
    e: &ltlteam_exec::Execution,
    s: &ltlteam_exec::Schedule,
) -> ltlteam_motion::trace::Scheduled {
    use ltlteam_motion::trace::{Event, Scheduled};
    let mut out = Scheduled::default();
    let mut id: HashMap<(usize, usize), usize> = HashMap::new();
    for r in 0..e.robots() {
        let mut mine = Vec::new();
        for &t in e.prefix_moves[r].iter().chain(&e.cycle_moves[r]) {
            let t = t as usize;
            id.insert((r, t), out.events.len());
            mine.push(out.events.len());
            out.events.push(Event {
                robot: r,
                from: e.paths[r][t] as usize,
                to: e.paths[r][t + 1] as usize,
            });
        }
        out.order.push(mine);
    }
    let key = |m: &ltlteam_exec::Move| (m.robot as usize, m.step as usize);
    for b in &s.before {
        let both_cycle =
            e.is_cycle_step(b.first.step as usize) && e.is_cycle_step(b.then.step as usize);
        if both_cycle && b.lag > 0 {
            continue;
        }
        if let (Some(&a), Some(&c)) = (id.get(&key(&b.first)), id.get(&key(&b.then))) {
            out.before.push((a, c));
        }
    }
    for set in &s.together {
        out.together.push(
            set.iter()
                .filter_map(|m| id.get(&key(m)).copied())
                .collect(),
        );
    }
    out
}

/// A trace document as read back: the times and, per robot, its
/// positions at those times.
pub type ReadTrace = (Vec<f64>, Vec<Vec<[f64; 2]>>);

/// The times and the robots' positions in a trace document (`ltlteam
/// trace -o trace.json`), for the plan's robots, or what is wrong with it.
pub fn read_trace(text: &str, robots: &[String]) -> Result<ReadTrace, String> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| format!("the trace is not JSON: {e}"))?;
    if v["schema"] != TRACE_SCHEMA {
        return Err(format!(
            "the trace's schema is {}; a trace of `ltlteam trace` has \"{TRACE_SCHEMA}\"",
            v["schema"]
        ));
    }
    let named: Vec<&str> = v["robots"]
        .as_array()
        .map(|a| a.iter().filter_map(|r| r.as_str()).collect())
        .unwrap_or_default();
    if named != robots.iter().map(String::as_str).collect::<Vec<_>>() {
        return Err(format!(
            "the trace's robots {named:?} are not the plan's {robots:?}"
        ));
    }
    let times: Vec<f64> = v["t"]
        .as_array()
        .ok_or("the trace has no times `t`")?
        .iter()
        .enumerate()
        .map(|(k, t)| match t.as_f64() {
            Some(t) if t.is_finite() => Ok(t),
            _ => Err(format!("t[{k}] is not a time")),
        })
        .collect::<Result<_, _>>()?;
    if times.windows(2).any(|w| w[1] < w[0]) {
        return Err("the trace's times `t` go back".into());
    }
    let positions: Vec<Vec<[f64; 2]>> = robots
        .iter()
        .map(|r| {
            let points = v["positions"][r]
                .as_array()
                .ok_or_else(|| format!("the trace has no positions for {r}"))?;
            points
                .iter()
                .enumerate()
                .map(|(k, p)| match (p[0].as_f64(), p[1].as_f64()) {
                    (Some(x), Some(y)) if x.is_finite() && y.is_finite() => Ok([x, y]),
                    _ => Err(format!("positions.{r}[{k}] is not a point [x, y]")),
                })
                .collect()
        })
        .collect::<Result<_, String>>()?;
    if let Some(r) = positions.iter().position(|p| p.len() != times.len()) {
        return Err(format!(
            "positions.{} has {} points for {} times",
            robots[r],
            positions[r].len(),
            times.len()
        ));
    }
    Ok((times, positions))
}

/// The trace as CSV: `t,robot,x,y,region`, one row per robot and time.
pub fn trace_csv(doc: &TraceDocument) -> String {
    let mut out = String::from("t,robot,x,y,region\n");
    for (k, t) in doc.t.iter().enumerate() {
        for r in &doc.robots {
            let p = &doc.positions[r][k];
            let q = &doc.regions[r][k];
            out.push_str(&format!(
                "{t},{r},{},{},{}\n",
                p[0],
                p[1],
                q.as_str().unwrap_or_default()
            ));
        }
    }
    out
}
