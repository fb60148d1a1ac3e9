//! The command line: exit codes, outputs and error messages.

use std::path::PathBuf;
use std::process::{Command, Output};

fn ltlteam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ltlteam"))
        .args(args)
        .output()
        .unwrap()
}

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn case_study() -> String {
    root()
        .join("examples/kloetzer-belta-2006.yaml")
        .display()
        .to_string()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A mission file made from the case study with one substitution.
fn mutated(name: &str, from: &str, to: &str) -> PathBuf {
    let original = std::fs::read_to_string(case_study()).unwrap();
    assert!(original.contains(from), "{from}");
    let dir = std::env::temp_dir().join(format!("ltlteam-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, original.replacen(from, to, 1)).unwrap();
    path
}

#[test]
fn plan_prints_a_table_and_json() {
    let out = ltlteam(&["plan", &case_study()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(table.contains("objective 18"), "{table}");
    assert!(table.contains("quotient states 66"), "{table}");
    let out = ltlteam(&["plan", &case_study(), "--json", "--all-starts"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["schema"], "ltlteam/plan/v1");
    assert_eq!(v["status"], "found");
    assert_eq!(v["cost"]["objective"], 18);
    assert_eq!(v["stats"]["team_states"], 132);
    assert_eq!(v["satisfying_starts"]["quotient"], 36);
    assert_eq!(v["satisfying_starts"]["robots"], 72);
}

#[test]
fn verify_checks_the_cut_of_lasso_accepting_on_the_automaton_of_the_plan() {
    let dir = std::env::temp_dir().join(format!("ltlteam-cut-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hoa = root().join("testdata/case-study/ltl2ba-automaton.hoa");
    let hoa = hoa.to_str().unwrap();
    let with_ltl2ba = dir.join("ltl2ba.json");
    let ours = dir.join("ours.json");
    let (a, b) = (with_ltl2ba.to_str().unwrap(), ours.to_str().unwrap());
    let cs = case_study();
    for args in [
        vec![
            "plan",
            &cs,
            "--automaton",
            hoa,
            "--lasso",
            "accepting",
            "-o",
            a,
        ],
        vec!["plan", &cs, "--lasso", "accepting", "-o", b],
    ] {
        let out = ltlteam(&args);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    }
    let verify = |extra: &[&str], plan: &str| {
        let mut args = vec!["verify"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&[&cs, plan]);
        ltlteam(&args)
    };
    // Each plan keeps the cut of the automaton it was made on.
    for (extra, plan) in [
        (vec!["--lasso", "accepting", "--automaton", hoa], a),
        (vec!["--lasso", "accepting"], b),
    ] {
        let out = verify(&extra, plan);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    }
    // The ltl2ba plan's cycle does not start where a run of our automaton
    // accepts: refused, with the way to check it on its own automaton.
    let out = verify(&["--lasso", "accepting"], a);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    let said = text(&out.stdout);
    assert!(
        said.contains("breaks the cut of `lasso: accepting`"),
        "{said}"
    );
    assert!(said.contains("verify --automaton FILE"), "{said}");
    // The same moves with the cycle cut one step later: the word is the
    // same, so the task holds, but the cycle no longer starts where the
    // run accepts.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&with_ltl2ba).unwrap()).unwrap();
    let suffix = v["suffix"].as_array().unwrap().clone();
    assert_eq!(suffix.len(), 2, "{v}");
    v["prefix"].as_array_mut().unwrap().push(suffix[0].clone());
    v["suffix"] = serde_json::json!([suffix[1], suffix[0]]);
    v["cost"]["prefix"] = 19.into();
    v["cost"]["objective"] = 21.into();
    v["optimal"] = false.into();
    let later = dir.join("later.json");
    std::fs::write(&later, v.to_string()).unwrap();
    let later = later.to_str().unwrap();
    let out = verify(&[], later);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    let out = verify(&["--lasso", "accepting", "--automaton", hoa], later);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    let said = text(&out.stdout);
    assert!(
        said.contains("no run of the automaton is in an accepting state"),
        "{said}"
    );
    // An automaton is read only for the cut.
    let out = verify(&["--automaton", hoa], a);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("--lasso accepting"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn written_plans_verify_and_tampered_ones_do_not() {
    let dir = std::env::temp_dir().join(format!("ltlteam-verify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.json");
    let hoa = root().join("testdata/case-study/ltl2ba-automaton.hoa");
    let out = ltlteam(&[
        "plan",
        &case_study(),
        "--automaton",
        hoa.to_str().unwrap(),
        "--lasso",
        "accepting",
        "-o",
        plan.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    assert_eq!(v["prefix"].as_array().unwrap().len(), 9);
    assert_eq!(v["cost"]["prefix"], 18);
    assert_eq!(v["cost"]["suffix"], 2);
    let ok = ltlteam(&["verify", &case_study(), plan.to_str().unwrap()]);
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stdout));
    // A plan made with another suffix weight is checked with that weight.
    let weighted = dir.join("weighted.json");
    let out = ltlteam(&[
        "plan",
        &case_study(),
        "--suffix-weight",
        "2.5",
        "-o",
        weighted.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let ok = ltlteam(&["verify", &case_study(), weighted.to_str().unwrap()]);
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stdout));
    assert!(
        text(&ok.stdout).contains("objective 22"),
        "{}",
        text(&ok.stdout)
    );
    // Teleport a robot.
    let mut bad = v.clone();
    bad["prefix"][1][0] = "q12".into();
    std::fs::write(&plan, bad.to_string()).unwrap();
    let out = ltlteam(&["verify", &case_study(), plan.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stdout).contains("not adjacent"),
        "{}",
        text(&out.stdout)
    );
    // The same verdict as JSON, and the valid one with its costs.
    let out = ltlteam(&["verify", "--json", &case_study(), plan.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(j["schema"], "ltlteam/verification/v1");
    assert_eq!(j["valid"], false);
    assert!(
        j["message"].as_str().unwrap().contains("not adjacent"),
        "{j}"
    );
    assert!(j["cost"].is_null());
    let out = ltlteam(&[
        "verify",
        "--json",
        &case_study(),
        weighted.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (j["valid"].clone(), j["cost"]["objective"].clone()),
        (true.into(), 22.into())
    );
    // Lie about the cost.
    let mut bad = v;
    bad["cost"]["prefix"] = 17.into();
    std::fs::write(&plan, bad.to_string()).unwrap();
    let out = ltlteam(&["verify", &case_study(), plan.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn infeasible_is_an_outcome_with_a_reason() {
    let path = mutated(
        "three.yaml",
        "task: \"F(q10",
        "task: \"F(q1 & q2 & q3) & F(q10",
    );
    let out = ltlteam(&["plan", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "infeasible");
    assert!(v["reason"].as_str().unwrap().contains("at least 3 robots"));
}

#[test]
fn bad_missions_point_at_the_problem() {
    let cases = [
        (
            "start.yaml",
            "start: q3",
            "start: q13",
            "45:23",
            "unknown region 'q13'",
        ),
        (
            "atom.yaml",
            "q6 & q8))",
            "q6 & q88))",
            "46:43",
            "did you mean 'q8'?",
        ),
        (
            "cost.yaml",
            "- [q2, q3]",
            "- [q2, q3, 0]",
            "24:16",
            "greater than 0",
        ),
        (
            "nan.yaml",
            "- [q2, q3]",
            "- [q2, q3, abc]",
            "24:16",
            "must be a number",
        ),
        ("self.yaml", "- [q2, q3]", "- [q2, q2]", "24:7", "to itself"),
        (
            "dup.yaml",
            "{name: q2,",
            "{name: q1,",
            "8:14",
            "defined twice",
        ),
        (
            "twice.yaml",
            "start: q3",
            "start: q1",
            "45:23",
            "both start in 'q1'",
        ),
        (
            "key.yaml",
            "robots:",
            "robot:",
            "43:1",
            "did you mean 'robots'?",
        ),
        (
            "syntax.yaml",
            "task: \"F(q10 &",
            "task: \"F(q10 & &",
            "46:16",
            "does not parse",
        ),
    ];
    for (name, from, to, at, needle) in cases {
        let path = mutated(name, from, to);
        let out = ltlteam(&["plan", path.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(&format!("{name}:{at}:")), "{name}: {err}");
        assert!(err.contains(needle), "{name}: {err}");
        assert!(err.contains('^'), "{name}: {err}");
    }
}

#[test]
fn hostile_files_get_clean_errors() {
    let dir = std::env::temp_dir().join(format!("ltlteam-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let files: [(&str, Vec<u8>); 5] = [
        ("empty.yaml", b"".to_vec()),
        ("binary.yaml", vec![0xff, 0xfe, 0x00, 0x41]),
        ("deep.yaml", "[".repeat(100_000).into_bytes()),
        ("aliases.yaml", b"a: &x [1]\nb: *x\n".to_vec()),
        ("list.yaml", b"[1, 2, 3]\n".to_vec()),
    ];
    for (name, bytes) in files {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let out = ltlteam(&["plan", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", text(&out.stderr));
        assert!(
            text(&out.stderr).starts_with("error: "),
            "{name}: {}",
            text(&out.stderr)
        );
    }
}

#[test]
fn syntax_ltl2ba_reads_boolean_operators_left_to_right() {
    let hoa = |args: &[&str]| text(&ltlteam(args).stdout);
    let lt = hoa(&["translate", "-f", "a -> b -> c", "--syntax", "ltl2ba"]);
    assert_eq!(lt, hoa(&["translate", "-f", "(a -> b) -> c"]));
    assert_ne!(lt, hoa(&["translate", "-f", "a -> b -> c"]));
    // Spot: q1 | (q4 & G !q1), true at the start. LTL2BA: (q1 | q4) & G !q1,
    // false at the start, where a robot is in q1.
    let task = r#"task: "q1 || q4 && G !q1""#;
    let spot = mutated("spot.yaml", "task: \"F(q10", &format!("{task}\n#"));
    let out = ltlteam(&["plan", spot.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let lt = mutated(
        "ltl2ba.yaml",
        "task: \"F(q10",
        &format!("syntax: ltl2ba\n{task}\n#"),
    );
    let out = ltlteam(&["plan", lt.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    let bad = mutated(
        "bad-syntax.yaml",
        "task: \"F(q10",
        "syntax: spin\ntask: \"F(q10",
    );
    let out = ltlteam(&["plan", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("syntax must be 'spot' or 'ltl2ba'"), "{err}");
    assert!(err.contains(":46:9"), "{err}");
}

#[test]
fn translate_reports_bad_lines_and_goes_on() {
    let dir = std::env::temp_dir().join(format!("ltlteam-translate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("f.ltl");
    std::fs::write(&path, "G F a\na U U b\n\nF b\n").unwrap();
    let out = ltlteam(&["translate", "-F", path.to_str().unwrap(), "--stats"]);
    assert_eq!(out.status.code(), Some(2));
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines[0], "formula\tstates\ttransitions\tms");
    assert_eq!(lines.len(), 3, "{stdout}");
    assert!(lines[1].starts_with("G F a\t"));
    assert!(lines[2].starts_with("F b\t"));
    assert!(
        text(&out.stderr).contains("f.ltl:2:"),
        "{}",
        text(&out.stderr)
    );
    let out = ltlteam(&["translate", "-f", "G F a", "--spin"]);
    assert!(text(&out.stdout).starts_with("never {"));
    let out = ltlteam(&["translate", "-f", "G F a", "--dot"]);
    assert!(text(&out.stdout).starts_with("digraph"));
    let out = ltlteam(&["translate", "-f", "G F a"]);
    assert!(text(&out.stdout).starts_with("HOA: v1"));
    let out = ltlteam(&["translate", "-f", "G F a & G F b", "--tgba"]);
    let hoa = text(&out.stdout);
    assert!(hoa.contains("Acceptance: 2 Inf(0)&Inf(1)"), "{hoa}");
    assert!(
        hoa.contains("trans-acc") && hoa.contains("States: 1\n"),
        "{hoa}"
    );
    let out = ltlteam(&["translate", "-f", "G F a", "--tgba", "--dot"]);
    assert_eq!(out.status.code(), Some(2));
    // A tautology the syntactic rules miss, found by the containment checks
    // (on by default).
    let f = "G(p0 -> F p1) & ((X p0 U p1) | !X(p0 U (p0 & p1)))";
    let states = |out: &std::process::Output| -> String {
        let t = text(&out.stdout);
        let row = t.lines().nth(1).unwrap_or_default().to_owned();
        row.split('\t').nth(1).unwrap_or_default().to_owned()
    };
    let out = ltlteam(&["translate", "-f", f, "--stats"]);
    assert_eq!(states(&out), "2", "{}", text(&out.stdout));
    let out = ltlteam(&["translate", "-f", f, "--no-containment", "--stats"]);
    assert_eq!(states(&out), "4", "{}", text(&out.stdout));
}

#[test]
fn grid_maps_plan_and_render() {
    let m = root().join("examples/warehouse/mission.yaml");
    let dir = std::env::temp_dir().join(format!("ltlteam-grid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.json");
    let out = ltlteam(&["plan", m.to_str().unwrap(), "-o", plan.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("quotient states 2850"),
        "{}",
        text(&out.stdout)
    );
    let ok = ltlteam(&["verify", m.to_str().unwrap(), plan.to_str().unwrap()]);
    assert_eq!(ok.status.code(), Some(0));
    let svg = dir.join("plan.svg");
    let out = ltlteam(&[
        "render",
        m.to_str().unwrap(),
        plan.to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .matches("<polygon")
            .count()
            == 76,
        "one square per free cell"
    );
    // A missing map and a start on a blocked cell are clean errors.
    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "environment:\n  grid: {map: nowhere.map}\nrobots: [{name: r, start: c0_0}]\ntask: \"F c0_0\"\n").unwrap();
    let out = ltlteam(&["plan", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("cannot read"),
        "{}",
        text(&out.stderr)
    );
    std::fs::copy(
        root().join("examples/warehouse/warehouse.map"),
        dir.join("warehouse.map"),
    )
    .unwrap();
    std::fs::write(&bad, "environment:\n  grid: {map: warehouse.map}\nrobots: [{name: r, start: c2_1}]\ntask: \"F c0_0\"\n").unwrap();
    let out = ltlteam(&["plan", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("unknown region 'c2_1'"),
        "{}",
        text(&out.stderr)
    );
    assert!(
        text(&out.stderr).contains("blocked cell of the map"),
        "{}",
        text(&out.stderr)
    );
    // Cells can be named in the mission.
    std::fs::write(
        &bad,
        "environment:\n  grid: {map: warehouse.map, names: {dock: c0_0, gate: c11_7}}\nrobots: [{name: r, start: dock}]\ntask: \"G F gate & G F dock\"\n",
    )
    .unwrap();
    let out = ltlteam(&["plan", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("gate"), "{}", text(&out.stdout));
}

#[test]
fn ros_maps_plan_in_blocks() {
    let m = root().join("examples/ros/mission.yaml");
    let out = ltlteam(&["plan", m.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // 20 x 20 blocks of 10 x 10 cells; those touching a wall or the unknown
    // patch are left out, 266 remain.
    assert_eq!(v["stats"]["quotient_states"], 266 * 265 / 2);
    // A yaml whose image does not match says so.
    let dir = std::env::temp_dir().join(format!("ltlteam-ros-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("m.yaml"), "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n").unwrap();
    std::fs::write(dir.join("m.pgm"), b"P5\n4 4\n255\n\x00\x00").unwrap();
    let mission = dir.join("mission.yaml");
    std::fs::write(
        &mission,
        "environment:\n  grid: {ros: m.yaml}\nrobots: [{name: r, start: c0_0}]\ntask: \"F c0_0\"\n",
    )
    .unwrap();
    let out = ltlteam(&["plan", mission.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("needs 16"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn polygon_workspaces_plan() {
    for (mission, quotient) in [
        ("examples/floorplan/mission.yaml", 10),
        ("examples/floorplan/free-space.yaml", 12),
    ] {
        let m = root().join(mission);
        let out = ltlteam(&["plan", m.to_str().unwrap(), "--json"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{mission}: {}",
            text(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["stats"]["quotient_states"], quotient, "{mission}");
    }
    // Overlapping polygons are refused.
    let dir = std::env::temp_dir().join(format!("ltlteam-geo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let square = |x: f64| {
        format!("{{\"type\":\"Feature\",\"properties\":{{\"name\":\"s{x}\"}},\"geometry\":{{\"type\":\"Polygon\",\"coordinates\":[[[{x},0],[{},0],[{},1],[{x},1],[{x},0]]]}}}}", x + 1.0, x + 1.0)
    };
    std::fs::write(
        dir.join("o.geojson"),
        format!(
            "{{\"type\":\"FeatureCollection\",\"features\":[{},{}]}}",
            square(0.0),
            square(0.5)
        ),
    )
    .unwrap();
    let mission = dir.join("m.yaml");
    std::fs::write(
        &mission,
        "environment:\n  geojson: o.geojson\nrobots: [{name: r, start: s0}]\ntask: \"F s0\"\n",
    )
    .unwrap();
    let out = ltlteam(&["plan", mission.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("overlap"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::io::Read;
    let file = root().join("testdata/formulas/dac.ltl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_ltlteam"))
        .args(["translate", "-F", &file.display().to_string()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 8];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The reading end is dropped here: later writes meet a closed pipe.
    let out = child.wait_with_output().unwrap();
    assert_eq!(&first, b"HOA: v1\n");
    assert!(out.status.success(), "{:?}", out.status);
    assert!(
        !text(&out.stderr).contains("panicked"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn search_and_suboptimal_flags() {
    let cs = case_study();
    let exact = ltlteam(&["plan", &cs, "--json", "--quiet"]);
    let dijkstra = ltlteam(&["plan", &cs, "--json", "--quiet", "--search", "dijkstra"]);
    let loose = ltlteam(&["plan", &cs, "--json", "--quiet", "--suboptimal", "1.5"]);
    let value = |o: &Output| -> serde_json::Value { serde_json::from_slice(&o.stdout).unwrap() };
    let (e, d, l) = (value(&exact), value(&dijkstra), value(&loose));
    assert_eq!(e["cost"]["objective"], d["cost"]["objective"]);
    assert_eq!(e["stats"]["search"], "astar");
    assert_eq!(d["stats"]["search"], "dijkstra");
    assert_eq!(e["optimal"], true);
    assert_eq!(e["lower_bound"], e["cost"]["objective"]);
    let (lo, lb) = (
        l["cost"]["objective"].as_f64().unwrap(),
        l["lower_bound"].as_f64().unwrap(),
    );
    assert_eq!(l["optimal"], lo == lb);
    assert!(lb <= e["cost"]["objective"].as_f64().unwrap() && lo <= 1.5 * lb + 1e-9);
    let table = text(&ltlteam(&["plan", &cs, "--suboptimal", "1.5"]).stdout);
    assert!(table.contains("proven within a factor 1.5"), "{table}");
    for (flag, value, message) in [
        ("--search", "bfs", "--search takes 'astar' or 'dijkstra'"),
        (
            "--suboptimal",
            "0.5",
            "--suboptimal takes a factor of at least 1",
        ),
    ] {
        let o = ltlteam(&["plan", &cs, flag, value]);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains(message), "{}", text(&o.stderr));
    }
}

#[test]
fn counting_starts_on_a_large_team_is_refused_before_planning() {
    let m = root().join("testdata/ladder/grid16x16-4robots-surveil2.yaml");
    let o = ltlteam(&["plan", &m.display().to_string(), "--all-starts", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(
        text(&o.stderr).contains("counting satisfying starts would build a product of"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn schedules_are_written_checked_and_refused_when_bad() {
    let dir = std::env::temp_dir().join(format!("ltlteam-schedule-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.json");
    let sched = dir.join("schedule.json");
    let (p, s) = (plan.to_str().unwrap(), sched.to_str().unwrap());
    assert_eq!(
        ltlteam(&["plan", &case_study(), "-o", p, "--quiet"])
            .status
            .code(),
        Some(0)
    );
    let out = ltlteam(&["schedule", &case_study(), p, "-o", s]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let out = ltlteam(&["verify-schedule", &case_study(), p, s]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    assert!(text(&out.stdout).starts_with("correct"));
    let good: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sched).unwrap()).unwrap();
    let write = |name: &str, v: &serde_json::Value| {
        let path = dir.join(name);
        std::fs::write(&path, serde_json::to_string_pretty(v).unwrap()).unwrap();
        path.to_str().unwrap().to_owned()
    };
    // No synchronisation: the robots collide, and the execution is shown.
    let mut none = good.clone();
    none["before"] = serde_json::json!([]);
    let out = ltlteam(&[
        "verify-schedule",
        &case_study(),
        p,
        &write("none.json", &none),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let msg = text(&out.stdout);
    assert!(
        msg.contains("incorrect (collision)") && msg.contains("=> {"),
        "{msg}"
    );
    // Waiting on each other: a deadlock, with the cycle.
    let mut dead = good.clone();
    let first = good["before"][0].clone();
    dead["before"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({"first": first["then"], "then": first["first"]}));
    let out = ltlteam(&[
        "verify-schedule",
        &case_study(),
        p,
        &write("dead.json", &dead),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stdout).contains("deadlock"),
        "{}",
        text(&out.stdout)
    );
    // Bad files.
    let mut schema = good.clone();
    schema["schema"] = "ltlteam/schedule/v0".into();
    let mut robot = good.clone();
    robot["before"][0]["first"][0] = "R3".into();
    let mut step = good.clone();
    step["before"][0]["first"] = serde_json::json!(["R2", 3]);
    let mut key = good.clone();
    key["befor"] = serde_json::json!([]);
    for (name, v, needle) in [
        ("schema.json", schema, "not 'ltlteam/schedule/v1'"),
        ("robot.json", robot, "unknown robot 'R3'"),
        ("step.json", step, "R2 does not move at step 3"),
        ("key.json", key, "unknown field `befor`"),
    ] {
        let out = ltlteam(&["verify-schedule", &case_study(), p, &write(name, &v)]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        assert!(
            text(&out.stderr).contains(needle),
            "{name}: {}",
            text(&out.stderr)
        );
    }
    std::fs::write(dir.join("broken.json"), "{\"schema\": ").unwrap();
    let out = ltlteam(&[
        "verify-schedule",
        &case_study(),
        p,
        dir.join("broken.json").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains('^'), "{}", text(&out.stderr));
    // Waypoints with the schedule's orderings.
    let route = dir.join("route.json");
    let out = ltlteam(&[
        "render",
        &case_study(),
        p,
        "--schedule",
        s,
        "-o",
        route.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let w: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&route).unwrap()).unwrap();
    let waits: usize = w["robots"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| {
            r["prefix"]
                .as_array()
                .unwrap()
                .iter()
                .chain(r["suffix"].as_array().unwrap())
        })
        .map(|wp| {
            wp.get("wait_for")
                .and_then(|x| x.as_array())
                .map_or(0, Vec::len)
        })
        .sum();
    assert_eq!(waits, good["before"].as_array().unwrap().len());
    let page = dir.join("async.html");
    let out = ltlteam(&[
        "render",
        &case_study(),
        p,
        "--schedule",
        s,
        "-o",
        page.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(std::fs::read_to_string(&page).unwrap().contains("<svg"));
    // Simulation: the schedule keeps every run safe; without it, not.
    let out = ltlteam(&[
        "simulate",
        &case_study(),
        p,
        "--schedule",
        s,
        "--runs",
        "200",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (
            v["runs"].as_u64(),
            v["collisions"].as_u64(),
            v["violations"].as_u64()
        ),
        (Some(200), Some(0), Some(0))
    );
    let out = ltlteam(&["simulate", &case_study(), p, "--runs", "200"]);
    assert_eq!(out.status.code(), Some(1));
    let out = ltlteam(&["simulate", &case_study(), p, "--delay", "normal:1"]);
    assert_eq!(out.status.code(), Some(2));
    // A task with X: lockstep, and not checkable.
    let x = mutated("next.yaml", "task: \"F(q10", "task: \"F(q1 & X q2) | F(q10");
    let xp = dir.join("xplan.json");
    assert_eq!(
        ltlteam(&[
            "plan",
            x.to_str().unwrap(),
            "-o",
            xp.to_str().unwrap(),
            "--quiet"
        ])
        .status
        .code(),
        Some(0)
    );
    let out = ltlteam(&[
        "schedule",
        x.to_str().unwrap(),
        xp.to_str().unwrap(),
        "-o",
        s,
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        text(&out.stderr).contains("uses X"),
        "{}",
        text(&out.stderr)
    );
    let out = ltlteam(&[
        "verify-schedule",
        x.to_str().unwrap(),
        xp.to_str().unwrap(),
        s,
    ]);
    assert_eq!(out.status.code(), Some(3));
}

/// The mixed-team example with one substitution.
fn mixed_mutated(name: &str, from: &str, to: &str) -> PathBuf {
    let original =
        std::fs::read_to_string(root().join("examples/mixed-team/mission.yaml")).unwrap();
    assert!(original.contains(from), "{from}");
    let dir = std::env::temp_dir().join(format!("ltlteam-cli-mixed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, original.replacen(from, to, 1)).unwrap();
    path
}

fn line_of(path: &PathBuf, needle: &str) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn bad_mixed_missions_point_at_the_problem() {
    // (file, from, to, a text on the line pointed at, message, help)
    let cases = [
        (
            "class.yaml",
            "class: drone}",
            "class: dron}",
            "class: dron}",
            "unknown class 'dron'",
            "did you mean 'drone'?",
        ),
        (
            "start.yaml",
            "start: c1_0, class: ground",
            "start: c3_0, class: ground",
            "start: c3_0",
            "where robots of the class 'ground' may not be",
            "",
        ),
        (
            "edge.yaml",
            "    cost_factor: 0.5",
            "    cost_factor: 0.5\n    edges: [[c0_0, c9_9]]",
            "edges: [[c0_0, c9_9]]",
            "unknown region 'c9_9'",
            "",
        ),
        (
            "edge-region.yaml",
            "    regions: [floor]",
            "    regions: [floor]\n    edges: [[c2_0, c3_0]]",
            "edges: [[c2_0, c3_0]]",
            "where its robots may not be",
            "add 'c3_0' to the regions",
        ),
        (
            "factor.yaml",
            "cost_factor: 0.5",
            "cost_factor: 0",
            "cost_factor: 0",
            "greater than 0",
            "",
        ),
        (
            "clash.yaml",
            "{name: g2,",
            "{name: drone,",
            "{name: drone,",
            "has the name of a class",
            "",
        ),
        (
            "clash-region.yaml",
            "  drone:\n",
            "  c0_0:\n",
            "  c0_0:",
            "has the name of a region",
            "",
        ),
        (
            "robot-atom.yaml",
            "G F g1@dock",
            "G F g3@dock",
            "task:",
            "'g3' in the atom 'g3@dock' is neither a robot nor a class",
            "did you mean 'g1'?",
        ),
        (
            "place-atom.yaml",
            "G F drone@roof",
            "G F drone@rooff",
            "task:",
            "'rooff' in the atom 'drone@rooff' is neither a region nor a group",
            "did you mean 'roof'?",
        ),
        (
            "zero.yaml",
            "G F bays>=2",
            "G F bays>=0",
            "task:",
            "counts at least 0 robots",
            "",
        ),
        (
            "robot-count.yaml",
            "G F bays>=2",
            "G F g1@bays>=2",
            "task:",
            "counts a single robot",
            "",
        ),
    ];
    for (name, from, to, on_line, needle, help) in cases {
        let path = mixed_mutated(name, from, to);
        let out = ltlteam(&["plan", path.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        let line = line_of(&path, on_line);
        assert!(
            err.contains(&format!("{name}:{line}:")),
            "{name} (line {line}): {err}"
        );
        assert!(err.contains(needle), "{name}: {err}");
        assert!(err.contains(help), "{name}: {err}");
        assert!(err.contains('^'), "{name}: {err}");
    }
}

#[test]
fn atoms_that_never_hold_are_named_in_the_reason() {
    for (name, to, needle) in [
        (
            "never-class.yaml",
            "G F ground@c3_2",
            "'ground@c3_2' never holds: no robot of the class 'ground' may enter it",
        ),
        (
            "never-count.yaml",
            "G F bays>=3",
            "'bays>=3' never holds: it needs 3 robots there, and at most 2 can be",
        ),
    ] {
        let path = mixed_mutated(name, "G F drone@roof", to);
        let out = ltlteam(&["plan", path.to_str().unwrap()]);
        let stdout = text(&out.stdout);
        assert_eq!(out.status.code(), Some(1), "{name}: {stdout}");
        assert!(stdout.contains(needle), "{name}: {stdout}");
    }
}

#[test]
fn mixed_team_plans_verify_and_render() {
    let mission = root().join("examples/mixed-team/mission.yaml");
    let mission = mission.to_str().unwrap();
    let out = ltlteam(&["plan", mission, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        doc["classes"],
        serde_json::json!(["ground", "ground", "drone"])
    );
    assert_eq!(
        doc["stats"]["interchangeable"],
        serde_json::json!([["g1"], ["g2"], ["d1"]])
    );
    let dir = std::env::temp_dir().join(format!("ltlteam-cli-mixed-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.json");
    std::fs::write(&plan, &out.stdout).unwrap();
    let verified = ltlteam(&["verify", mission, plan.to_str().unwrap()]);
    assert_eq!(
        verified.status.code(),
        Some(0),
        "{}",
        text(&verified.stdout)
    );
    // Another class list than the mission's is refused.
    let tampered = text(&out.stdout).replacen("\"drone\"", "\"ground\"", 1);
    let bad = dir.join("bad.json");
    std::fs::write(&bad, tampered).unwrap();
    let refused = ltlteam(&["verify", mission, bad.to_str().unwrap()]);
    assert_eq!(refused.status.code(), Some(1), "{}", text(&refused.stdout));
    for ext in ["svg", "html", "json"] {
        let picture = dir.join(format!("plan.{ext}"));
        let r = ltlteam(&[
            "render",
            mission,
            plan.to_str().unwrap(),
            "-o",
            picture.to_str().unwrap(),
        ]);
        assert_eq!(r.status.code(), Some(0), "{ext}: {}", text(&r.stderr));
        let body = std::fs::read_to_string(&picture).unwrap();
        match ext {
            "json" => assert!(body.contains("\"class\": \"drone\""), "{body}"),
            _ => assert!(
                body.contains("d1 (drone)") && body.contains("g1 (ground)"),
                "{ext}"
            ),
        }
    }
}

#[test]
fn every_command_lists_its_exit_codes() {
    for command in [
        "translate",
        "plan",
        "verify",
        "revise",
        "render",
        "schedule",
        "verify-schedule",
        "simulate",
    ] {
        let out = ltlteam(&[command, "--help"]);
        assert!(out.status.success(), "{command} --help");
        let help = text(&out.stdout);
        let codes = help
            .lines()
            .find(|l| l.starts_with("Exit codes: 0 "))
            .unwrap_or_else(|| panic!("{command} --help has no exit codes:\n{help}"));
        assert!(codes.contains("2 bad input"), "{command}: {codes}");
    }
}

#[test]
fn revise_takes_no_automaton() {
    let help = text(&ltlteam(&["revise", "--help"]).stdout);
    assert!(
        help.contains("--block") && !help.contains("--automaton"),
        "{help}"
    );
    let out = ltlteam(&[
        "revise",
        "m.yaml",
        "p.json",
        "--at",
        "1",
        "--automaton",
        "a.hoa",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unexpected argument '--automaton'"));
}

#[test]
fn output_files_are_written_and_said_so() {
    // `-o` writes the document; the command says what it wrote (as `plan
    // -o` still prints its table; `-q` silences both).
    let dir = std::env::temp_dir().join(format!("ltlteam-said-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.json");
    let out = ltlteam(&["plan", &case_study(), "-o", plan.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stdout).contains("objective 18"));
    let schedule = dir.join("schedule.json");
    let out = ltlteam(&[
        "schedule",
        &case_study(),
        plan.to_str().unwrap(),
        "-o",
        schedule.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let said = text(&out.stdout);
    assert!(
        said.starts_with("wrote ") && said.contains("a minimal schedule"),
        "{said}"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&schedule).unwrap()).unwrap();
    assert_eq!(doc["schema"], "ltlteam/schedule/v1");
    let svg = dir.join("plan.svg");
    let out = ltlteam(&[
        "render",
        &case_study(),
        plan.to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        text(&out.stdout).contains("a picture of the plan"),
        "{}",
        text(&out.stdout)
    );
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

#[test]
fn every_command_takes_quiet_and_then_says_nothing_about_the_file_it_writes() {
    let d = std::env::temp_dir().join(format!("ltlteam-quiet-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let m = case_study();
    let f = |name: &str| d.join(name).display().to_string();
    let plan = f("plan.json");
    let runs: Vec<Vec<String>> = vec![
        vec!["plan".into(), m.clone(), "-o".into(), plan.clone()],
        vec![
            "render".into(),
            m.clone(),
            plan.clone(),
            "-o".into(),
            f("plan.svg"),
        ],
        vec![
            "schedule".into(),
            m.clone(),
            plan.clone(),
            "-o".into(),
            f("schedule.json"),
        ],
        vec![
            "revise".into(),
            m.clone(),
            plan.clone(),
            "--at".into(),
            "2".into(),
            "-o".into(),
            f("revised.json"),
        ],
        vec![
            "controllers".into(),
            m.clone(),
            plan.clone(),
            "--speed".into(),
            "0.05".into(),
            "-o".into(),
            f("controllers.json"),
        ],
        vec![
            "trace".into(),
            m.clone(),
            plan.clone(),
            "--speed".into(),
            "0.05".into(),
            "-o".into(),
            f("trace.csv"),
        ],
    ];
    for args in &runs {
        // Before the command's name or after it.
        for at in [0, args.len()] {
            let mut a: Vec<&str> = args.iter().map(String::as_str).collect();
            a.insert(at, "-q");
            let o = ltlteam(&a);
            assert_eq!(o.status.code(), Some(0), "{a:?}: {}", text(&o.stderr));
            assert!(o.stdout.is_empty(), "{a:?} said: {}", text(&o.stdout));
            assert!(std::path::Path::new(args.last().unwrap()).exists());
        }
        // Without it, a word on the file.
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        assert!(!ltlteam(&a).stdout.is_empty(), "{a:?}");
    }
    // Answers on stdout still print.
    for a in [
        vec!["verify", m.as_str(), plan.as_str(), "-q"],
        vec!["translate", "-q", "-f", "G F a"],
    ] {
        let o = ltlteam(&a);
        assert_eq!(o.status.code(), Some(0));
        assert!(!o.stdout.is_empty(), "{a:?}");
    }
}
