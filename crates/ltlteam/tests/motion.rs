//! `ltlteam controllers` and `ltlteam trace`: the documents of the case
//! study's plan, checked here from the JSON alone (the vertex conditions
//! in a few lines, as a user would), the trace's checks, and bad input.

#![allow(clippy::needless_range_loop)] // vertex and robot indices read best as indices

mod support;

use serde_json::Value;
use std::path::PathBuf;
use support::{case_study, ltlteam, root, text};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ltlteam-motion-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &std::path::Path) -> String {
    p.display().to_string()
}

/// Plans `mission` into `plan.json` in `d`.
fn planned(d: &std::path::Path, mission: &str) -> PathBuf {
    let plan = d.join("plan.json");
    let o = ltlteam(&["plan", mission, "-q", "-o", &s(&plan)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    plan
}

fn pt(v: &Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

/// The conditions at the vertices, from the document alone: speed within
/// the bound, every velocity strictly inside each facet at its vertex but
/// the exit, and out of the exit facet at every vertex. Returns the
/// cells checked.
fn vertex_conditions(doc: &Value) -> usize {
    let speed = doc["speed"].as_f64().unwrap();
    let mut cells = 0;
    for c in doc["controllers"].as_array().unwrap() {
        for cell in c["cells"].as_array().unwrap() {
            cells += 1;
            let v: Vec<[f64; 2]> = cell["vertices"]
                .as_array()
                .unwrap()
                .iter()
                .map(pt)
                .collect();
            let u: Vec<[f64; 2]> = cell["velocities"]
                .as_array()
                .unwrap()
                .iter()
                .map(pt)
                .collect();
            let m = v.len();
            let exit = cell["exit_facet"]
                .as_array()
                .map(|f| f[0].as_u64().unwrap() as usize);
            let normal = |f: usize| {
                let (a, b) = (v[f], v[(f + 1) % m]);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                [dy, -dx] // outward for a counter-clockwise ring
            };
            let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
            for i in 0..m {
                assert!(dot(u[i], u[i]).sqrt() <= speed * (1.0 + 1e-9));
                for f in [(i + m - 1) % m, i] {
                    if Some(f) != exit {
                        assert!(dot(normal(f), u[i]) < 0.0, "{c}: vertex {i}, facet {f}");
                    }
                }
                if let Some(f) = exit {
                    assert!(dot(normal(f), u[i]) > 0.0, "{c}: vertex {i} does not leave");
                }
            }
        }
    }
    cells
}

#[test]
fn the_case_study_s_controllers_hold_at_their_vertices_and_its_trace_follows_the_plan() {
    let d = dir("case");
    let m = case_study();
    let plan = d.join("plan.json");
    let o = ltlteam(&["plan", &m, "-q", "-o", &s(&plan)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = d.join("controllers.json");
    let o = ltlteam(&[
        "controllers",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "-o",
        &s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("each checked at its vertices"));
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(doc["schema"], "ltlteam/controllers/v1");
    assert!(vertex_conditions(&doc) > 0);
    // A move for every step of the plan that changes a robot's region,
    // with a finite time bound; a wait without.
    let pd: Value = serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    let run: Vec<&Value> = pd["prefix"]
        .as_array()
        .unwrap()
        .iter()
        .chain(pd["suffix"].as_array().unwrap())
        .collect();
    for w in run.windows(2) {
        for i in 0..2 {
            let (a, b) = (&w[0][i], &w[1][i]);
            let found = doc["controllers"].as_array().unwrap().iter().find(|c| {
                c["region"] == *a
                    && (if a == b {
                        c["exit"].is_null()
                    } else {
                        c["exit"] == *b
                    })
            });
            let c = found.unwrap_or_else(|| panic!("no controller for {a} to {b}"));
            assert_eq!(c["time_bound"].is_number(), a != b);
        }
    }
    // The trace, as JSON and CSV.
    let trace = d.join("trace.json");
    let o = ltlteam(&["trace", &m, &s(&plan), "--speed", "0.05", "-o", &s(&trace)]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    let t: Value = serde_json::from_str(&std::fs::read_to_string(&trace).unwrap()).unwrap();
    assert_eq!(t["schema"], "ltlteam/trace/v1");
    assert_eq!(t["checks"]["regions_follow_the_plan"], true);
    assert_eq!(t["checks"]["wrong_facets"], 0);
    assert!(t["checks"]["min_distance"].as_f64().unwrap() > 0.0);
    let times = t["t"].as_array().unwrap().len();
    for r in t["robots"].as_array().unwrap() {
        let r = r.as_str().unwrap();
        assert_eq!(t["positions"][r].as_array().unwrap().len(), times);
        // Each robot's regions, without repeats, are its plan's.
        let mut seen: Vec<&Value> = t["regions"][r].as_array().unwrap().iter().collect();
        seen.dedup();
        let i = pd["robots"]
            .as_array()
            .unwrap()
            .iter()
            .position(|x| x == r)
            .unwrap();
        let mut planned: Vec<&Value> = run.iter().map(|c| &c[i]).collect();
        planned.push(&pd["suffix"][0][i]);
        planned.dedup();
        assert_eq!(seen, planned, "{r}");
    }
    let csv = d.join("trace.csv");
    let o = ltlteam(&["trace", &m, &s(&plan), "--speed", "0.05", "-o", &s(&csv)]);
    assert_eq!(o.status.code(), Some(0));
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert!(rows.starts_with("t,robot,x,y,region\n"));
    assert_eq!(rows.lines().count(), 1 + 2 * times);
}

#[test]
fn regions_without_outlines_and_bad_speeds_are_bad_input() {
    let d = dir("bad");
    let m = root().join("examples/grid4x4-3robots.yaml");
    let plan = d.join("plan.json");
    let o = ltlteam(&["plan", &s(&m), "-q", "-o", &s(&plan)]);
    assert_eq!(o.status.code(), Some(0));
    let o = ltlteam(&["controllers", &s(&m), &s(&plan)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("has no polygon"),
        "{}",
        text(&o.stderr)
    );
    let m = case_study();
    let plan = d.join("case.json");
    let o = ltlteam(&["plan", &m, "-q", "-o", &s(&plan)]);
    assert_eq!(o.status.code(), Some(0));
    let o = ltlteam(&["controllers", &m, &s(&plan), "--speed", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("the speed is 0"),
        "{}",
        text(&o.stderr)
    );
    let o = ltlteam(&["trace", &m, &s(&plan), "--dt", "-1"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn unicycles_keep_their_axles_behind_the_controlled_point_and_turn_within_the_bound() {
    let d = dir("unicycle");
    let m = case_study();
    let plan = planned(&d, &m);
    let trace = d.join("trace.json");
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--unicycle",
        "0.02",
        "-o",
        &s(&trace),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("unicycles: turning at most"));
    let t: Value = serde_json::from_str(&std::fs::read_to_string(&trace).unwrap()).unwrap();
    let u = &t["checks"]["unicycle"];
    assert!(u["max_turn_rate"].as_f64().unwrap() <= u["turn_rate_bound"].as_f64().unwrap() + 1e-9);
    assert!((u["turn_rate_bound"].as_f64().unwrap() - 0.05 / 0.02).abs() < 1e-6);
    for r in ["R1", "R2"] {
        let (p, b, h) = (&t["positions"][r], &t["bodies"][r], &t["headings"][r]);
        let n = t["t"].as_array().unwrap().len();
        assert_eq!(
            (
                p.as_array().unwrap().len(),
                b.as_array().unwrap().len(),
                h.as_array().unwrap().len()
            ),
            (n, n, n)
        );
        for k in 0..n {
            let (x, y) = (pt(&p[k]), pt(&b[k]));
            let dist = ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2)).sqrt();
            assert!(
                (dist - 0.02).abs() < 1e-5,
                "{r} at {k}: the axle is {dist} behind"
            );
        }
    }
    let o = ltlteam(&["trace", &m, &s(&plan), "--unicycle", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("offset is 0"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn a_trace_can_follow_the_plan_s_schedule() {
    let d = dir("scheduled");
    let m = case_study();
    let plan = planned(&d, &m);
    let schedule = d.join("schedule.json");
    assert_eq!(
        ltlteam(&["schedule", &m, &s(&plan), "-q", "-o", &s(&schedule)])
            .status
            .code(),
        Some(0)
    );
    let (lockstep, scheduled) = (d.join("lockstep.json"), d.join("scheduled.json"));
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "-o",
        &s(&lockstep),
    ]);
    assert_eq!(o.status.code(), Some(0));
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--schedule",
        &s(&schedule),
        "-o",
        &s(&scheduled),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("by the schedule"),
        "{}",
        text(&o.stdout)
    );
    let read = |p: &std::path::Path| -> Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let (a, b) = (read(&lockstep), read(&scheduled));
    assert_eq!(b["checks"]["scheduled"], true);
    assert_eq!(b["checks"]["regions_follow_the_plan"], true);
    assert_eq!(b["checks"]["wrong_facets"], 0);
    assert_eq!(b["checks"]["finish_times"].as_array().unwrap().len(), 2);
    // Waiting only where the schedule says is never slower than lockstep.
    let span = |v: &Value| v["checks"]["makespan"].as_f64().unwrap();
    assert!(
        span(&b) <= span(&a) + 1e-9,
        "{} against {}",
        span(&b),
        span(&a)
    );
    // A schedule of another plan is refused.
    let other = d.join("other.json");
    std::fs::write(&other, r#"{"schema": "ltlteam/schedule/v1", "robots": ["R1"], "prefix_steps": 0, "cycle_steps": 1, "paths": [["q1", "q1"]], "before": [], "together": []}"#).unwrap();
    let o = ltlteam(&["trace", &m, &s(&plan), "--schedule", &s(&other)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stdout));
}

#[test]
fn a_safety_radius_names_the_regions_and_passages_it_takes_away() {
    let d = dir("radius");
    let m = case_study();
    let plan = planned(&d, &m);
    let out = d.join("controllers.json");
    let o = ltlteam(&[
        "controllers",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--radius",
        "0.01",
        "-o",
        &s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(doc["reach"], 0.01);
    assert_eq!(doc["closed"].as_array().unwrap().len(), 0);
    assert!(vertex_conditions(&doc) > 0);
    // The plan crosses q10–q11, whose border a radius of 0.03 closes.
    let o = ltlteam(&[
        "controllers",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--radius",
        "0.03",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("the move from q11 to q10: their border is closed"),
        "{e}"
    );
    assert!(e.contains("passages closed: q10–q11"), "{e}");
    // A unicycle's reach is its radius plus its offset.
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--unicycle",
        "0.01",
        "--radius",
        "0.01",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "--unicycle",
        "0.02",
        "--radius",
        "0.01",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("reach of 0.03"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn render_draws_the_traces_under_the_plan_s_paths() {
    let d = dir("render");
    let m = case_study();
    let plan = planned(&d, &m);
    let trace = d.join("trace.json");
    let o = ltlteam(&[
        "trace",
        &m,
        &s(&plan),
        "--speed",
        "0.05",
        "-q",
        "-o",
        &s(&trace),
    ]);
    assert_eq!(o.status.code(), Some(0));
    // `render --trace` to a file, its exit code and what it wrote.
    let drawn = |out: &std::path::Path| {
        let o = ltlteam(&[
            "render",
            &m,
            &s(&plan),
            "--trace",
            &s(&trace),
            "-o",
            &s(out),
        ]);
        (
            o.status.code(),
            text(&o.stderr),
            std::fs::read_to_string(out).unwrap_or_default(),
        )
    };
    let svg = d.join("plan.svg");
    let (code, err, picture) = drawn(&svg);
    assert_eq!(code, Some(0), "{err}");
    let traces = &picture[picture.find("<g id=\"traces\"").expect("a traces group")..];
    let traces = &traces[..traces.find("</g>").unwrap()];
    assert_eq!(traces.matches("<polyline").count(), 2);
    assert!(picture.contains("thin: the traces under the controllers"));
    // The page: the team moves along the traces, frame by frame in time.
    let (code, err, html) = drawn(&d.join("plan.html"));
    assert_eq!(code, Some(0), "{err}");
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&trace).unwrap()).unwrap();
    let n = doc["t"].as_array().unwrap().len();
    let line = |name: &str| -> Value {
        let at = html.find(&format!("const {name} = ")).unwrap() + name.len() + 9;
        let end = at + html[at..].find(";\n").unwrap();
        serde_json::from_str(&html[at..end]).unwrap()
    };
    let (times, frames) = (line("times"), line("frames"));
    let times = times.as_array().expect("times along the trace");
    assert_eq!(times.len(), n.min(1500));
    assert_eq!(frames.as_array().unwrap().len(), times.len());
    assert_eq!(times[0].as_f64(), doc["t"][0].as_f64());
    let last = doc["t"][n - 1].as_f64().unwrap();
    assert!((times[times.len() - 1].as_f64().unwrap() - last).abs() < 1e-3);
    // The markers move: R1's first and last frames are the trace's ends,
    // apart.
    let r1 = |k: usize| pt(&frames[k][0]);
    let (a, b) = (r1(0), r1(times.len() - 1));
    assert!(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt() > 1.0);
    assert!(html.contains("<g id=\"traces\""));
    // A plan given as a trace, and a trace for another output, are refused.
    let o = ltlteam(&[
        "render",
        &m,
        &s(&plan),
        "--trace",
        &s(&plan),
        "-o",
        &s(&svg),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("schema"), "{}", text(&o.stderr));
    assert_eq!(drawn(&d.join("p.png")).0, Some(2));
}
