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
    let mut pos: Vec<P> = Vec::with_capacity(n);
    for &q in &configs[0] {
        pos.push(home(get(q, None)?).expect("a staying controller has a target"));
    }
    let mut region: Vec<usize> = configs[0].clone();
    let mut cell: Vec<Option<usize>> = vec![None; n];
    let mut out = Trace {
        t: vec![0.0],
        positions: pos.iter().map(|&p| vec![p]).collect(),
        regions: region.iter().map(|&q| vec![q]).collect(),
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
    let mut heading = vec![0.0f64; n];
    let mut now = 0.0;
    let record = |out: &mut Trace, now: f64, pos: &[P], region: &[usize], heading: &[f64]| {
        out.t.push(now);
        for i in 0..pos.len() {
            out.positions[i].push(pos[i]);
            out.regions[i].push(region[i]);
        }
        if !out.headings.is_empty() {
            for (h, &x) in out.headings.iter_mut().zip(heading) {
                h.push(x);
            }
        }
        for i in 0..pos.len() {
            for j in i + 1..pos.len() {
                out.min_distance = out.min_distance.min(norm(sub(pos[i], pos[j])));
            }
        }
    };
    for i in 0..n {
        for j in i + 1..n {
            out.min_distance = out.min_distance.min(norm(sub(pos[i], pos[j])));
        }
    }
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
                let q = region[i];
                let exit = (!arrived[i]).then_some(to[i]);
                let c = get(q, exit)?;
                let k_cell = match cell[i].filter(|_| true) {
                    Some(c0) if c0 < c.cells.len() && c.cells[c0].holds(pos[i], 1e-9) => c0,
                    _ => match c.cell_at(pos[i]) {
                        Some(x) => x,
                        None => {
                            return Err(MotionError(format!(
                                "robot {i} at {:?} is outside region {q}",
                                pos[i]
                            )))
                        }
                    },
                };
                let (y, at, _) = c.advance(k_cell, pos[i], dt);
                match (exit, at) {
                    (_, Now::In(j)) => {
                        pos[i] = y;
                        cell[i] = Some(j);
                        if exit.is_some() {
                            moving += 1;
                        }
                    }
                    (Some(next), Now::Out) => {
                        let taken = (0..n).any(|j| j != i && region[j] == next);
                        if taken && !released {
                            // Hold: the staying field of the region.
                            let s = get(q, None)?;
                            let sc = s.cell_at(pos[i]).unwrap_or(0);
                            let (z, _, _) = s.advance(sc, pos[i], dt);
                            pos[i] = z;
                            cell[i] = None;
                            holding += 1;
                            continue;
                        }
                        if !inside(&rings(next), y, 1e-6 * (1.0 + norm(y))) {
                            out.wrong_facets += 1;
                        }
                        pos[i] = y;
                        region[i] = next;
                        cell[i] = None;
                        arrived[i] = true;
                    }
                    (None, Now::Out) => {
                        return Err(MotionError(format!(
                            "robot {i} left region {q} under its staying controller"
                        )))
                    }
                }
            }
            if holding > 0 && moving == 0 && !released {
                released = true;
                out.rotations += 1;
            }
            // Unicycles: each heading turns with the step its offset point
            // made.
            if let Some(u) = unicycle {
                for i in 0..n {
                    let last = *out.positions[i].last().expect("a sample");
                    let v = crate::geometry::scale(sub(pos[i], last), 1.0 / dt);
                    let before = heading[i];
                    heading[i] = turn(before, v, dt, u.offset);
                    // ω = u · (−sin θ, cos θ) / offset at the step's start.
                    let w = (-before.sin() * v[0] + before.cos() * v[1]) / u.offset;
                    out.max_turn_rate = out.max_turn_rate.max(w.abs());
                }
            }
            now += dt;
            record(&mut out, now, &pos, &region, &heading);
        }
        out.steps.push(now - started);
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
