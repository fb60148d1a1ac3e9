//! Every document a command writes is read back by every command that
//! takes it: each bundled example and the large rungs go through plan,
//! verify, render (svg, html, route.json, csv), schedule, verify-schedule
//! and simulate. (The Python package's equivalents are in
//! crates/ltlteam-py/tests/test_roundtrip.py.)

use std::path::PathBuf;

mod support;
use support::{ltlteam, root, text};

/// The missions: every example, and the ladder's large rungs (planned
/// under a short time limit: their first plans are routed ones, with
/// saturated team sizes in their figures).
fn missions() -> Vec<(PathBuf, Vec<&'static str>)> {
    let mut out = Vec::new();
    let mut examples: Vec<PathBuf> = Vec::new();
    let mut stack = vec![root().join("examples")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "yaml")
                && std::fs::read_to_string(&p).unwrap().contains("\ntask:")
            {
                examples.push(p);
            }
        }
    }
    examples.sort();
    for p in examples {
        let large = p.to_str().unwrap().contains("warehouse-large");
        out.push((
            p,
            if large {
                vec!["--time-limit", "2"]
            } else {
                vec![]
            },
        ));
    }
    for rung in [
        "grid32x32-20robots-surveil6-pair.yaml",
        "grid32x32-50robots-surveil6-pair.yaml",
    ] {
        out.push((
            root().join("testdata/ladder").join(rung),
            vec!["--time-limit", "2"],
        ));
    }
    out
}

#[test]
fn every_output_reads_back_in_every_command() {
    let dir = std::env::temp_dir().join(format!("ltlteam-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let all = missions();
    assert!(all.len() >= 12, "{} missions", all.len());
    let mut checked = 0;
    for (i, (mission, options)) in all.iter().enumerate() {
        let m = mission.to_str().unwrap();
        let plan = dir.join(format!("{i}-plan.json"));
        let p = plan.to_str().unwrap();
        let mut args = vec!["plan", m, "--quiet", "-o", p];
        args.extend(options);
        let out = ltlteam(&args);
        assert!(
            matches!(out.status.code(), Some(0) | Some(3)),
            "{m}: plan: {}",
            text(&out.stderr)
        );
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
        if doc.get("suffix").is_none() {
            continue;
        }
        let out = ltlteam(&["verify", m, p]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{m}: verify: {}{}",
            text(&out.stdout),
            text(&out.stderr)
        );
        for ext in ["svg", "html", "json", "csv"] {
            let picture = dir.join(format!("{i}-route.{ext}"));
            let out = ltlteam(&["render", m, p, "-o", picture.to_str().unwrap()]);
            // Waypoints need the regions' positions; a mission without
            // geometry says so.
            if matches!(ext, "json" | "csv") && out.status.code() == Some(2) {
                assert!(
                    text(&out.stderr).contains("has no position"),
                    "{m}: {}",
                    text(&out.stderr)
                );
                continue;
            }
            assert_eq!(
                out.status.code(),
                Some(0),
                "{m}: render .{ext}: {}",
                text(&out.stderr)
            );
            assert!(std::fs::metadata(&picture).unwrap().len() > 0);
        }
        let sched = dir.join(format!("{i}-schedule.json"));
        let s = sched.to_str().unwrap();
        let out = ltlteam(&["schedule", m, p, "-o", s]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{m}: schedule: {}",
            text(&out.stderr)
        );
        let out = ltlteam(&["verify-schedule", m, p, s]);
        // 3: not checkable (a task with X, or a graph of executions past
        // the check's size); never bad input.
        assert!(
            matches!(out.status.code(), Some(0) | Some(3)),
            "{m}: verify-schedule: {}{}",
            text(&out.stdout),
            text(&out.stderr)
        );
        let out = ltlteam(&["simulate", m, p, "--schedule", s, "--runs", "20", "--json"]);
        assert_ne!(
            out.status.code(),
            Some(2),
            "{m}: simulate: {}",
            text(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["runs"], 20, "{m}");
        let picture = dir.join(format!("{i}-scheduled.html"));
        let out = ltlteam(&[
            "render",
            m,
            p,
            "--schedule",
            s,
            "-o",
            picture.to_str().unwrap(),
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{m}: render --schedule: {}",
            text(&out.stderr)
        );
        checked += 1;
    }
    assert!(checked >= 12, "{checked} plans went round");
}
