//! The team's continuous execution of a plan under the controllers: step
//! after step of the plan's lockstep run, each moving robot drives out of
//! its region through the border with the next one, and enters it only
//! when it is free (holding meanwhile under its region's staying
//! controller); robots that wait stay under theirs. A step ends when every
//! moving robot has entered its next region. When every robot still to
//! move is holding (a rotation, each waiting for the next one's region),
//! they all go on together.

use crate::geometry::{inside, norm, sub, P};
use crate::integrate::Now;
use crate::region::{home, Controller, MotionError};
use std::collections::HashMap;

/// Robots that are unicycles (`ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω`), driven
/// by feedback linearisation at the point `offset` ahead of the wheels'
/// axle: `v = u · (cos θ, sin θ)`, `ω = u · (−sin θ, cos θ) / offset`
/// makes that point move with the controllers' velocity `u` exactly, so it
/// keeps their guarantees; the body stays within `offset` of it, and turns
/// at most `speed / offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unicycle {
    /// The distance from the axle to the controlled point.
    pub offset: f64,
}

/// The unicycle's pose after moving its offset point with the constant
/// velocity `u` for `dt`: the heading relaxes towards `u`'s direction,
/// `tan(ψ/2)` shrinking as `exp(−|u| t / offset)` (ψ the angle from `u`'s
/// direction to the heading), exactly.
pub fn turn(theta: f64, u: P, dt: f64, offset: f64) -> f64 {
    let speed = norm(u);
    if speed == 0.0 {
        return theta;
    }
    let phi = u[1].atan2(u[0]);
    let mut psi = theta - phi;
    // Into (−π, π].
    psi =
        (psi + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    if (psi.abs() - std::f64::consts::PI).abs() < 1e-12 {
        // Heading exactly backwards: an unstable rest; any turn starts it.
        psi -= 1e-9;
    }
    let half = (psi / 2.0).tan() * (-speed * dt / offset).exp();
    phi + 2.0 * half.atan()
}

/// A team's trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// Sample times.
    pub t: Vec<f64>,
    /// Per robot, its position at each sample.
    pub positions: Vec<Vec<P>>,
    /// Per robot, its region at each sample.
    pub regions: Vec<Vec<usize>>,
    /// Each step's duration.
    pub steps: Vec<f64>,
    /// Moves that entered another region than the plan's.
    pub wrong_facets: usize,
    /// The smallest distance between two robots over the samples.
    pub min_distance: f64,
    /// How many times a rotation went on together.
    pub rotations: usize,
    /// For unicycles: per robot, its heading at each sample.
    pub headings: Vec<Vec<f64>>,
    /// For unicycles: the largest turning rate met.
    pub max_turn_rate: f64,
}

/// What a robot did in a tick.
enum Tick {
    /// Drove on towards its next region.
    Moving,
    /// Reached the border of a region still held, and held back.
    Holding,
    /// Entered its next region.
    Arrived,
    /// Stayed under its region's staying field.
    Staying,
}

/// The team's state, borrowed for one robot's tick.
struct Robot<'a> {
    pos: &'a mut Vec<P>,
    region: &'a mut Vec<usize>,
    cell: &'a mut Vec<Option<usize>>,
}

type Lookup<'a> = dyn Fn(usize, Option<usize>) -> Result<&'a Controller, MotionError> + 'a;

impl Robot<'_> {
    /// Robot `i` for `dt`: towards `exit` under the move's controller
    /// (entering only a free region unless `released`), or under its
    /// region's staying controller.
    #[allow(clippy::too_many_arguments)]
    fn tick<'c>(
        self,
        i: usize,
        exit: Option<usize>,
        released: bool,
        get: &Lookup<'c>,
        rings: &dyn Fn(usize) -> Vec<P>,
        dt: f64,
        out: &mut Trace,
    ) -> Result<Tick, MotionError> {
        let n = self.pos.len();
        let q = self.region[i];
        let c = get(q, exit)?;
        let k_cell = match self.cell[i] {
            Some(c0) if c0 < c.cells.len() && c.cells[c0].holds(self.pos[i], 1e-9) => c0,
            _ => c.cell_at(self.pos[i]).ok_or_else(|| {
                MotionError(format!(
                    "robot {i} at {:?} is outside region {q}",
                    self.pos[i]
                ))
            })?,
        };
        let (y, at, _) = c.advance(k_cell, self.pos[i], dt);
        match (exit, at) {
            (_, Now::In(j)) => {
                self.pos[i] = y;
                self.cell[i] = Some(j);
                Ok(if exit.is_some() {
                    Tick::Moving
                } else {
                    Tick::Staying
                })
            }
            (Some(next), Now::Out) => {
                let taken = (0..n).any(|j| j != i && self.region[j] == next);
                if taken && !released {
                    // Hold: the staying field of the region.
                    let s = get(q, None)?;
                    let sc = s.cell_at(self.pos[i]).unwrap_or(0);
                    let (z, _, _) = s.advance(sc, self.pos[i], dt);
                    self.pos[i] = z;
                    self.cell[i] = None;
                    return Ok(Tick::Holding);
                }
                if !inside(&rings(next), y, 1e-6 * (1.0 + norm(y))) {
                    out.wrong_facets += 1;
                }
                self.pos[i] = y;
                self.region[i] = next;
                self.cell[i] = None;
                Ok(Tick::Arrived)
            }
            (None, Now::Out) => Err(MotionError(format!(
                "robot {i} left region {q} under its staying controller"
            ))),
        }
    }
}

/// The team at its start: each robot at its region's staying target, and
/// the trace's first sample.
fn start(
    starts: &[usize],
    get: &Lookup<'_>,
    unicycle: Option<Unicycle>,
) -> Result<(Vec<P>, Trace), MotionError> {
    let n = starts.len();
    let mut pos: Vec<P> = Vec::with_capacity(n);
    for &q in starts {
        pos.push(home(get(q, None)?).expect("a staying controller has a target"));
    }
    let mut out = Trace {
        t: vec![0.0],
        positions: pos.iter().map(|&p| vec![p]).collect(),
        regions: starts.iter().map(|&q| vec![q]).collect(),
        steps: Vec::new(),
        wrong_facets: 0,
        min_distance: f64::INFINITY,
        rotations: 0,
        headings: if unicycle.is_some() {
            vec![vec![0.0]; n]
        } else {
            Vec::new()
        },
        max_turn_rate: 0.0,
    };
    closest(&mut out, &pos);
    Ok((pos, out))
}

/// The smallest distance between two robots, with this sample's.
fn closest(out: &mut Trace, pos: &[P]) {
    for i in 0..pos.len() {
        for j in i + 1..pos.len() {
            out.min_distance = out.min_distance.min(norm(sub(pos[i], pos[j])));
        }
    }
}

/// The sample after a tick of `dt` ending at `now`: unicycles' headings
/// turned with the step each offset point made, then every robot's
/// position, region and heading recorded.
fn sample(
    out: &mut Trace,
    now: f64,
    dt: f64,
    pos: &[P],
    region: &[usize],
    heading: &mut [f64],
    unicycle: Option<Unicycle>,
) {
    if let Some(u) = unicycle {
        for i in 0..pos.len() {
            let last = *out.positions[i].last().expect("a sample");
            let v = crate::geometry::scale(sub(pos[i], last), 1.0 / dt);
            let before = heading[i];
            heading[i] = turn(before, v, dt, u.offset);
            // ω = u · (−sin θ, cos θ) / offset at the step's start.
            let w = (-before.sin() * v[0] + before.cos() * v[1]) / u.offset;
            out.max_turn_rate = out.max_turn_rate.max(w.abs());
        }
    }
    out.t.push(now);
    for i in 0..pos.len() {
        out.positions[i].push(pos[i]);
        out.regions[i].push(region[i]);
    }
    if !out.headings.is_empty() {
        for (h, &x) in out.headings.iter_mut().zip(heading.iter()) {
            h.push(x);
        }
    }
    closest(out, pos);
}

/// Traces the run `configs` (region per robot; consecutive
/// configurations one step apart) under `controllers` (one per move and
/// wait the run makes, keyed by region and next region), from each
/// robot's region's staying target, with integration steps of `dt` and at
/// most `max_step_time` per step.
pub fn trace(
    configs: &[Vec<usize>],
    controllers: &HashMap<(usize, Option<usize>), Controller>,
    rings: &dyn Fn(usize) -> Vec<P>,
    dt: f64,
    max_step_time: f64,
    unicycle: Option<Unicycle>,
) -> Result<Trace, MotionError> {
    let n = configs.first().map_or(0, Vec::len);
    let get = |q: usize, e: Option<usize>| {
        controllers
            .get(&(q, e))
            .ok_or_else(|| MotionError(format!("no controller for region {q} to {e:?}")))
    };
    let (mut pos, mut out) = start(&configs[0], &get, unicycle)?;
    let mut region: Vec<usize> = configs[0].clone();
    let mut cell: Vec<Option<usize>> = vec![None; n];
    let mut heading = vec![0.0f64; n];
    let mut now = 0.0;
    for k in 0..configs.len().saturating_sub(1) {
        let (from, to) = (&configs[k], &configs[k + 1]);
        let started = now;
        let mut arrived: Vec<bool> = (0..n).map(|i| from[i] == to[i]).collect();
        let mut released = false;
        while arrived.iter().any(|a| !a) {
            if now - started > max_step_time {
                return Err(MotionError(format!(
                    "step {k} took longer than {max_step_time} (robots still moving: {:?})",
                    (0..n).filter(|&i| !arrived[i]).collect::<Vec<_>>()
                )));
            }
            let mut holding = 0;
            let mut moving = 0;
            for i in 0..n {
                let exit = (!arrived[i]).then_some(to[i]);
                let robot = Robot {
                    pos: &mut pos,
                    region: &mut region,
                    cell: &mut cell,
                };
                match robot.tick(i, exit, released, &get, rings, dt, &mut out)? {
                    Tick::Moving => moving += 1,
                    Tick::Holding => holding += 1,
                    Tick::Arrived => arrived[i] = true,
                    Tick::Staying => {}
                }
            }
            if holding > 0 && moving == 0 && !released {
                released = true;
                out.rotations += 1;
            }
            now += dt;
            sample(&mut out, now, dt, &pos, &region, &mut heading, unicycle);
        }
        out.steps.push(now - started);
    }
    Ok(out)
}

/// A move of one robot in a scheduled run: from region `from` to `to`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Event {
    /// The robot.
    pub robot: usize,
    /// Its region before.
    pub from: usize,
    /// Its region after.
    pub to: usize,
}

/// A scheduled run: each robot's moves in order (indices into `events`),
/// orderings (`(a, b)`: move `b` starts only once move `a` has entered
/// its region) and moves made together (they start at once, when each of
/// them may).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Scheduled {
    /// The moves.
    pub events: Vec<Event>,
    /// Per robot, its moves in order.
    pub order: Vec<Vec<usize>>,
    /// The orderings.
    pub before: Vec<(usize, usize)>,
    /// The moves made together.
    pub together: Vec<Vec<usize>>,
}

/// Traces a scheduled run: every robot goes through its moves in order,
/// each starting once its orderings allow (and its together-moves may
/// start too), entering only free regions; robots between moves stay.
/// `starts` are the robots' first regions; `Trace::steps` holds, per
/// robot, the time its last move ended.
#[allow(clippy::too_many_arguments)]
pub fn trace_scheduled(
    starts: &[usize],
    run: &Scheduled,
    controllers: &HashMap<(usize, Option<usize>), Controller>,
    rings: &dyn Fn(usize) -> Vec<P>,
    dt: f64,
    max_time: f64,
    unicycle: Option<Unicycle>,
) -> Result<Trace, MotionError> {
    let n = starts.len();
    let get = |q: usize, e: Option<usize>| {
        controllers
            .get(&(q, e))
            .ok_or_else(|| MotionError(format!("no controller for region {q} to {e:?}")))
    };
    let (mut pos, mut out) = start(starts, &get, unicycle)?;
    out.steps = vec![0.0; n];
    let mut region = starts.to_vec();
    let mut cell: Vec<Option<usize>> = vec![None; n];
    let mut heading = vec![0.0f64; n];
    let (mut next, mut moving) = (vec![0usize; n], vec![false; n]);
    let mut done = vec![false; run.events.len()];
    let mut group: Vec<Option<usize>> = vec![None; run.events.len()];
    for (g, set) in run.together.iter().enumerate() {
        for &e in set {
            group[e] = Some(g);
        }
    }
    let mut now = 0.0;
    // Set when every moving robot held back in the last tick (a
    // rotation): they go on together.
    let mut release = false;
    let finished = |next: &[usize], moving: &[bool]| {
        (0..n).all(|r| next[r] >= run.order[r].len() && !moving[r])
    };
    while !finished(&next, &moving) {
        if now > max_time {
            return Err(MotionError(format!(
                "the run took longer than {max_time} s"
            )));
        }
        // Moves that may start: the robot's next, its orderings met.
        let ready = |e: usize, done: &[bool]| run.before.iter().all(|&(a, b)| b != e || done[a]);
        let head = |r: usize, next: &[usize]| run.order[r].get(next[r]).copied();
        let mut start = Vec::new();
        for r in 0..n {
            if moving[r] {
                continue;
            }
            let Some(e) = head(r, &next) else { continue };
            if !ready(e, &done) {
                continue;
            }
            let together_ok = group[e].is_none_or(|g| {
                run.together[g].iter().all(|&f| {
                    let s = run.events[f].robot;
                    (head(s, &next) == Some(f) && !moving[s] && ready(f, &done))
                        || moving[s] && head(s, &next) == Some(f)
                })
            });
            if together_ok {
                start.push(r);
            }
        }
        for r in start {
            moving[r] = true;
        }
        let mut holding = 0;
        let mut driving = 0;
        let mut arrivals = 0;
        for i in 0..n {
            let exit = if moving[i] {
                head(i, &next).map(|e| run.events[e].to)
            } else {
                None
            };
            let robot = Robot {
                pos: &mut pos,
                region: &mut region,
                cell: &mut cell,
            };
            match robot.tick(i, exit, release, &get, rings, dt, &mut out)? {
                Tick::Moving => driving += 1,
                Tick::Holding => holding += 1,
                Tick::Arrived => {
                    arrivals += 1;
                    let e = head(i, &next).expect("a move under way");
                    done[e] = true;
                    moving[i] = false;
                    next[i] += 1;
                    out.steps[i] = now + dt;
                }
                Tick::Staying => {}
            }
        }
        release = holding > 0 && driving == 0;
        if release {
            out.rotations += 1;
        }
        if driving == 0
            && holding == 0
            && arrivals == 0
            && !finished(&next, &moving)
            && !moving.iter().any(|&m| m)
        {
            return Err(MotionError(
                "the schedule lets no robot move on: its orderings wait on each other".into(),
            ));
        }
        now += dt;
        sample(&mut out, now, dt, &pos, &region, &mut heading, unicycle);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_heading_turns_as_the_unicycle_s_equation_says() {
        // θ' = |u| / offset · sin(φ − θ), integrated finely.
        let (u, offset, dt): (P, f64, f64) = ([0.3, -0.4], 0.2, 0.7);
        for theta0 in [0.0, 1.0, 2.5, -2.9, 3.1] {
            let phi = u[1].atan2(u[0]);
            let (mut th, steps) = (theta0, 200_000);
            let h = dt / steps as f64;
            for _ in 0..steps {
                th += h * norm(u) / offset * (phi - th).sin();
            }
            let got = turn(theta0, u, dt, offset);
            let d = (got - th).sin().abs();
            assert!(d < 1e-4, "from {theta0}: {got} against {th}");
        }
        assert_eq!(turn(0.3, [0.0, 0.0], 1.0, 0.1), 0.3);
    }
}
