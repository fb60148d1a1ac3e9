//! Trust: no wrong answers, no crashes, our own outputs read back. Each
//! test here first reproduced a defect (it failed on the version before the
//! fix).

use std::path::{Path, PathBuf};
use std::process::Command;

mod support;
use support::{case_study, ltlteam, text};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ltlteam-trust-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, body: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p.display().to_string()
}

fn plan_json(mission: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["plan", mission, "--json"];
    args.extend_from_slice(extra);
    let out = ltlteam(&args);
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}{}", text(&out.stdout), text(&out.stderr)))
}

/// Every command that takes a plan refuses one that `verify` rejects, with
/// the verifier's reason (exit 2), instead of scheduling, drawing or
/// simulating it.
#[test]
fn commands_that_take_a_plan_verify_it_first() {
    let dir = scratch("verify-first");
    let mission = &case_study();
    let good = plan_json(mission, &[]);
    let mut tampered: Vec<(&str, serde_json::Value)> = Vec::new();
    // A dropped step: the cycle no longer closes through adjacent regions.
    let mut v = good.clone();
    v["suffix"].as_array_mut().unwrap().pop();
    tampered.push(("dropped-step", v));
    // A wrong start.
    let mut v = good.clone();
    v["prefix"][0][0] = "q2".into();
    tampered.push(("wrong-start", v));
    // A jump between regions that are not adjacent.
    let mut v = good.clone();
    let n = v["prefix"].as_array().unwrap().len();
    v["prefix"][n - 1][0] = "q10".into();
    tampered.push(("jump", v));
    for (name, v) in &tampered {
        let plan = write(&dir, &format!("{name}.json"), &v.to_string());
        let out = ltlteam(&["verify", mission, &plan]);
        assert_eq!(out.status.code(), Some(1), "{name}: verify");
        let sched = dir.join(format!("{name}-schedule.json"));
        for args in [
            vec!["schedule", mission, &plan, "-o", sched.to_str().unwrap()],
            vec!["simulate", mission, &plan, "--runs", "3"],
            vec!["render", mission, &plan, "-o", "x.svg"],
            vec!["render", mission, &plan, "-o", "route.json"],
        ] {
            let out = ltlteam(&args);
            assert_eq!(
                out.status.code(),
                Some(2),
                "{name}: {args:?}: {}",
                text(&out.stdout)
            );
            let err = text(&out.stderr);
            assert!(
                err.contains("does not hold for this mission"),
                "{name}: {args:?}: {err}"
            );
            assert!(!err.contains("Err(") && !err.contains("Some("), "{err}");
        }
        assert!(!sched.exists(), "{name}: a schedule was written");
    }
    // verify-schedule: a valid schedule of the good plan, paired with a
    // tampered plan, is refused for the plan.
    let good_plan = write(&dir, "good.json", &good.to_string());
    let sched = dir.join("good-schedule.json");
    let out = ltlteam(&[
        "schedule",
        mission,
        &good_plan,
        "-o",
        sched.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let bad_plan = dir.join("dropped-step.json");
    let out = ltlteam(&[
        "verify-schedule",
        mission,
        bad_plan.to_str().unwrap(),
        sched.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("does not hold"));
}

/// The fields of a plan document are checked exactly: the schema, a plan's
/// cost, the bound against the objective and `optimal`.
#[test]
fn plan_documents_are_checked_field_by_field() {
    let dir = scratch("fields");
    let mission = &case_study();
    let good = plan_json(mission, &[]);
    let objective = good["cost"]["objective"].as_f64().unwrap();
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "schema",
            Box::new(|v| v["schema"] = "ltlteam/plan/v2".into()),
            "schema",
        ),
        (
            "bound",
            Box::new(move |v| v["lower_bound"] = (objective + 5.0).into()),
            "above the plan's objective",
        ),
        (
            "optimal",
            Box::new(move |v| v["lower_bound"] = (objective - 1.0).into()),
            "'optimal' is true",
        ),
        (
            "no-cost",
            Box::new(|v| {
                v.as_object_mut().unwrap().remove("cost");
            }),
            "needs 'cost'",
        ),
        (
            "unknown-field",
            Box::new(|v| v["costs"] = 3.into()),
            "unknown field",
        ),
    ];
    for (name, edit, says) in cases {
        let mut v = good.clone();
        edit(&mut v);
        let plan = write(&dir, &format!("{name}.json"), &v.to_string());
        let out = ltlteam(&["verify", mission, &plan]);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", text(&out.stdout));
        assert!(
            text(&out.stderr).contains(says),
            "{name}: {}",
            text(&out.stderr)
        );
    }
}

/// A saturated count (the ordered team of a large fleet passes 128 bits)
/// reads back.
#[test]
fn saturated_counts_read_back() {
    let dir = scratch("saturated");
    let mission = &case_study();
    let mut v = plan_json(mission, &[]);
    v["stats"]["team_states"] = serde_json::json!(3.402823669209385e38);
    let plan = write(&dir, "p.json", &v.to_string());
    for args in [
        vec!["verify", mission, &plan],
        vec!["render", mission, &plan, "-o", "/dev/null.svg"],
    ] {
        let out = ltlteam(&args);
        assert!(
            !text(&out.stderr).contains("a count must be"),
            "{args:?}: {}",
            text(&out.stderr)
        );
    }
    let out = ltlteam(&["verify", mission, &plan]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
}

/// In a mission's task, a word that is a declared name is that name, even
/// where Spot's reading would see operators.
#[test]
fn declared_names_are_atoms_in_the_task() {
    let dir = scratch("names");
    let cases = [
        // regions F1, G1: `G F G1` must visit G1, not read `G 1`.
        (
            "environment:\n  regions: [F1, G1, h]\n  edges: [[F1, G1], [G1, h]]\nrobots:\n  - {name: A, start: h}\ntask: \"G F G1 & G F h\"\n",
            2.0,
        ),
        // Gate is a region, not `G ate`.
        (
            "environment:\n  regions: [Gate, ate, hall]\n  edges: [[Gate, hall], [hall, ate]]\nrobots:\n  - {name: A, start: ate}\ntask: \"F Gate\"\n",
            2.0,
        ),
        // networkx-style integer nodes: 1 and 0 are regions, not constants.
        (
            "environment:\n  regions: [\"0\", \"1\", \"2\"]\n  edges: [[\"0\", \"1\"], [\"1\", \"2\"]]\nrobots:\n  - {name: A, start: \"2\"}\ntask: \"G F 1 & G F 0\"\n",
            3.0,
        ),
        // X2 and U as regions.
        (
            "environment:\n  regions: [X2, U, w]\n  edges: [[w, X2], [X2, U]]\nrobots:\n  - {name: A, start: w}\ntask: \"F U & F X2\"\n",
            2.0,
        ),
    ];
    for (i, (mission, objective)) in cases.iter().enumerate() {
        let path = write(&dir, &format!("m{i}.yaml"), mission);
        let v = plan_json(&path, &[]);
        assert_eq!(v["status"], "found", "{mission}: {v}");
        assert_eq!(
            v["cost"]["objective"].as_f64(),
            Some(*objective),
            "{mission}: {v}"
        );
        let plan = write(&dir, &format!("p{i}.json"), &v.to_string());
        let out = ltlteam(&["verify", &path, &plan]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    }
    // Without a mission, Spot's reading stays: `G1` is `G 1`.
    let out = ltlteam(&["translate", "-f", "G1", "--stats"]);
    assert_eq!(out.status.code(), Some(0));
    // Names the task could not write are refused with a suggestion.
    let bad = write(
        &dir,
        "at.yaml",
        "environment:\n  regions: [a@b, c]\n  edges: [[a@b, c]]\nrobots:\n  - {name: A, start: c}\ntask: \"F c\"\n",
    );
    let out = ltlteam(&["plan", &bad]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("'a@b'") && err.contains("a_at_b"), "{err}");
}

/// Endless or huge inputs are refused after a bounded read.
#[test]
fn endless_inputs_are_refused() {
    let out = ltlteam(&["plan", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("larger than"),
        "{}",
        text(&out.stderr)
    );
}

/// Loading is linear in the number of regions.
#[test]
fn many_regions_load_quickly() {
    let dir = scratch("many");
    let n = 60_000;
    let mut body = String::from("environment:\n  regions: [");
    for i in 0..n {
        if i > 0 {
            body.push_str(", ");
        }
        body.push_str(&format!("r{i}"));
    }
    body.push_str("]\n  edges:\n");
    for i in 1..n {
        body.push_str(&format!("    - [r{}, r{i}]\n", i - 1));
    }
    body.push_str("robots:\n  - {name: A, start: r0}\ntask: \"F r5\"\n");
    let path = write(&dir, "line.yaml", &body);
    let start = std::time::Instant::now();
    let out = ltlteam(&["plan", &path, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // A generous budget (the quadratic scan took over 7 s); this guards
    // against the scan coming back, not a speed target.
    assert!(start.elapsed().as_secs() < 60);
    // More than the supported regions: refused at once.
    let mut body = String::from("environment:\n  regions: [");
    for i in 0..70_000 {
        if i > 0 {
            body.push_str(", ");
        }
        body.push_str(&format!("r{i}"));
    }
    body.push_str("]\nrobots:\n  - {name: A, start: r0}\ntask: \"F r5\"\n");
    let path = write(&dir, "over.yaml", &body);
    let out = ltlteam(&["plan", &path]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("at most 65535"),
        "{}",
        text(&out.stderr)
    );
}

/// Costs past 32 bits of thousandths: the default search used to answer
/// "infeasible" (its tour fields took large costs for unreachable); it
/// must give the explicit search's plan. Costs past 64 bits hand over to
/// the explicit search; moves dearer than supported are refused.
#[test]
fn large_costs_give_the_exact_plan() {
    let dir = scratch("costs");
    let line = |cost: &str| {
        format!(
            "environment:\n  regions: [a, b, c, d]\n  edges: [[a, b, {cost}], [b, c, 1], [c, d, 1]]\nrobots:\n  - {{name: A, start: a}}\ntask: \"G F a & G F c\"\n"
        )
    };
    for (i, cost) in ["5000000", "900000000", "1000000000000"].iter().enumerate() {
        let m = write(&dir, &format!("line{i}.yaml"), &line(cost));
        let astar = plan_json(&m, &[]);
        let dijkstra = plan_json(&m, &["--search", "dijkstra"]);
        assert_eq!(astar["status"], "found", "{cost}: {astar}");
        assert_eq!(astar["cost"], dijkstra["cost"], "{cost}");
        let c: f64 = cost.parse().unwrap();
        assert_eq!(
            astar["cost"]["objective"].as_f64(),
            Some(2.0 * c + 2.0),
            "{cost}"
        );
        let plan = write(&dir, &format!("p{i}.json"), &astar.to_string());
        let out = ltlteam(&["verify", &m, &plan]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    }
    let heavy = write(
        &dir,
        "heavy.yaml",
        "environment:\n  regions: [a, b]\n  edges: [[a, b, 1000000000000]]\nclasses:\n  heavy: {cost_factor: 1000000000000}\nrobots:\n  - {name: A, start: a, class: heavy}\ntask: \"F b\"\n",
    );
    let out = ltlteam(&["plan", &heavy]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("10^12"), "{}", text(&out.stderr));
}

/// `--max-states N` stops at N stored states (plus one expansion), not at
/// the next periodic check.
#[test]
fn max_states_holds_on_small_missions() {
    let mission = &case_study();
    for n in [1usize, 10, 100] {
        let v = plan_json(mission, &["--max-states", &n.to_string()]);
        assert_eq!(v["status"], "limit", "{n}: {v}");
        let stored = v["stats"]["product_states"].as_u64().unwrap() as usize;
        assert!(stored <= n + 64, "{n}: stored {stored}");
    }
}

/// A bounded-suboptimal or timed run whose search states more than its path
/// costs (a node reached again more cheaply) gives the verified plan with
/// its replayed costs, instead of an internal error (exit 70).
#[test]
fn weighted_runs_state_the_replayed_costs() {
    let dir = scratch("weighted");
    let m = write(
        &dir,
        "m.yaml",
        "environment:\n  regions: [q0, q1, q2, q3]\n  edges:\n    - [q0, q1, 5]\n    - [q0, q2, 3]\n    - [q1, q2, 1]\n    - [q2, q3, 5]\nrobots:\n  - {name: R1, start: q1}\n  - {name: R2, start: q2}\n  - {name: R3, start: q3}\ntask: \"F(q2 & q3 & G F(q2 & F q0))\"\nobjective: {suffix_weight: 0.5}\n",
    );
    let exact = plan_json(&m, &[]);
    for opts in [
        &["--suboptimal", "3"][..],
        &["--time-limit", "5"],
        &["--suboptimal", "1.5"],
    ] {
        let v = plan_json(&m, opts);
        assert_eq!(v["status"], "found", "{opts:?}: {v}");
        let plan = write(&dir, "p.json", &v.to_string());
        let out = ltlteam(&["verify", &m, &plan]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{opts:?}: {}",
            text(&out.stdout)
        );
        let o = v["cost"]["objective"].as_f64().unwrap();
        let best = exact["cost"]["objective"].as_f64().unwrap();
        assert!(o >= best, "{opts:?}: {o} below the optimum {best}");
    }
}

/// An automaton given with `--automaton` that accepts words the task
/// rejects is bad input (exit 2) with such a word, not an internal error.
#[test]
fn automata_that_are_not_the_tasks_are_refused() {
    let dir = scratch("automaton");
    let mission = &case_study();
    let other = ltlteam(&["translate", "-f", "F q5"]);
    let hoa = dir.join("other.hoa");
    std::fs::write(&hoa, &other.stdout).unwrap();
    let out = ltlteam(&["plan", mission, "--automaton", hoa.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("does not match the task") && err.contains("{q5}"),
        "{err}"
    );
    // The task's own automaton plans as the translator's does.
    let own = ltlteam(&[
        "translate",
        "-f",
        "F(q10 & q12 & G F(q5 & q8 & F(q6 & q8))) & G !(q4 | q7 | q9)",
    ]);
    std::fs::write(&hoa, &own.stdout).unwrap();
    let v = plan_json(mission, &["--automaton", hoa.to_str().unwrap()]);
    assert_eq!(v["status"], "found");
    // The objective does not depend on the automaton (docs/plan-format.md).
    assert_eq!(v["cost"]["objective"], 18);
}

/// Limits hold while the task is translated: a task whose translation
/// takes long (a chain of xor over `G F`) stops at the time limit with
/// status `limit`, the reason saying it was translating.
#[test]
fn time_limits_hold_during_translation() {
    let dir = scratch("translate-limit");
    let task: Vec<String> = (1..=12).map(|i| format!("G F q{i}")).collect();
    let original = std::fs::read_to_string(case_study()).unwrap();
    let body: String = original
        .lines()
        .map(|l| {
            if l.starts_with("task:") {
                format!("task: \"{}\"", task.join(" xor "))
            } else {
                l.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let m = write(&dir, "xor.yaml", &body);
    let out = ltlteam(&["plan", &m, "--time-limit", "1", "--json"]);
    assert_eq!(out.status.code(), Some(3), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "limit");
    assert!(
        v["reason"]
            .as_str()
            .unwrap()
            .contains("while the task was being translated"),
        "{v}"
    );
}

/// Messages say what and where: a plan that breaks the task names the
/// configuration, the robots' regions and the subformula; an infeasible
/// start names the forbidden group it stands in; a formula file's error is
/// FILE:LINE:COLUMN; the verifier's costs are decimals.
#[test]
fn messages_say_what_and_where() {
    let dir = scratch("messages");
    let mission = &case_study();
    let good = plan_json(mission, &[]);
    // R1 steps into q9, which the task forbids, at configuration 1.
    let mut v = good.clone();
    v["prefix"][1][0] = "q9".into();
    let plan = write(&dir, "q4.json", &v.to_string());
    let out = ltlteam(&["verify", mission, &plan]);
    assert_eq!(out.status.code(), Some(1));
    let said = text(&out.stdout);
    assert!(
        said.contains("breaks the task") && said.contains("configuration 1 (R1 in q9"),
        "{said}"
    );
    assert!(
        said.contains("`q9` holds") && said.contains("forbids"),
        "{said}"
    );
    // Stated costs that differ are written as decimals.
    let mut v = good.clone();
    v["cost"]["prefix"] = 18.into();
    v["cost"]["objective"] = 20.into();
    v["lower_bound"] = 20.into();
    let plan = write(&dir, "costs.json", &v.to_string());
    let out = ltlteam(&["verify", mission, &plan]);
    let said = text(&out.stdout);
    assert!(
        said.contains("objective 20)") && said.contains("objective 18)"),
        "{said}"
    );
    // An infeasible start.
    let m = write(
        &dir,
        "hazard.yaml",
        "environment:\n  regions: [a, b, c]\n  edges: [[a, b], [b, c]]\n  groups: {hazard: [a, c]}\nrobots:\n  - {name: A, start: a}\ntask: \"G !hazard & G F b\"\n",
    );
    let out = ltlteam(&["plan", &m]);
    assert_eq!(out.status.code(), Some(1));
    let said = text(&out.stdout);
    assert!(said.contains("'hazard' (A starts in a)"), "{said}");
    // A formula file.
    let f = write(&dir, "f.ltl", "G F a\nF (a &\n");
    let out = ltlteam(&["translate", "-F", &f]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("f.ltl:2:7: expected a formula"), "{err}");
    assert!(!err.contains("(line 1"), "{err}");
}

/// `simulate` charges a run with a task violation only when what it
/// observed proves it: the case study's minimal schedule, which
/// `verify-schedule` proves correct, gets none (the observation window
/// used to give about 2 in 10,000 runs), and exchanges are counted.
#[test]
fn simulate_reports_only_what_it_can_prove() {
    let dir = scratch("simulate");
    let mission = &case_study();
    let plan = write(&dir, "p.json", &plan_json(mission, &[]).to_string());
    let sched = dir.join("s.json");
    let out = ltlteam(&["schedule", mission, &plan, "-o", sched.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let out = ltlteam(&["verify-schedule", mission, &plan, sched.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    let out = ltlteam(&[
        "simulate",
        mission,
        &plan,
        "--schedule",
        sched.to_str().unwrap(),
        "--runs",
        "100000",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stdout));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["violations"], 0, "{v}");
    assert_eq!(v["exchanges"], 0, "{v}");
    assert_eq!(v["collisions"], 0, "{v}");
    // Without the schedule robots never wait: the runs break the plan.
    let out = ltlteam(&["simulate", mission, &plan, "--runs", "200", "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bad = v["collisions"].as_u64().unwrap() + v["exchanges"].as_u64().unwrap();
    assert!(bad > 0, "{v}");
}

/// `render --schedule` on an output that cannot show it says so instead of
/// ignoring the schedule; `translate -F -` reads standard input.
#[test]
fn options_that_do_nothing_are_refused_or_work() {
    let dir = scratch("options");
    let mission = &case_study();
    let plan = write(&dir, "p.json", &plan_json(mission, &[]).to_string());
    let sched = dir.join("s.json");
    let out = ltlteam(&["schedule", mission, &plan, "-o", sched.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    for ext in ["svg", "csv"] {
        let target = dir.join(format!("x.{ext}"));
        let out = ltlteam(&[
            "render",
            mission,
            &plan,
            "--schedule",
            sched.to_str().unwrap(),
            "-o",
            target.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{ext}");
        assert!(
            text(&out.stderr).contains("--schedule applies to"),
            "{}",
            text(&out.stderr)
        );
    }
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_ltlteam"))
        .args(["translate", "-F", "-", "--stats"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"G F a\nF b\n")
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        text(&out.stdout).lines().count(),
        3,
        "{}",
        text(&out.stdout)
    );
}

/// The memory limit counts the process's resident memory above its start:
/// a limit below what any run needs stops at once with status `limit`
/// (it used to let small missions finish, exit 0).
#[test]
fn a_tiny_memory_limit_stops_at_once() {
    let mission = case_study();
    let v = plan_json(&mission, &["--memory-limit", "1K"]);
    assert_eq!(v["status"], "limit", "{v}");
    assert!(
        v["reason"].as_str().unwrap().contains("--memory-limit"),
        "{v}"
    );
    let v = plan_json(&mission, &["--memory-limit", "1K", "--search", "dijkstra"]);
    assert_eq!(v["status"], "limit", "{v}");
}

/// Large conjunctions: surveillance of many regions translates (the
/// counter construction when the direct one grows too large), F G of many
/// folds into one, and what needs exponentially many states is refused
/// with the task's place and an accurate reason.
#[test]
fn large_conjunctions_translate_or_say_why_where() {
    for (task, states) in [
        (
            (1..=64)
                .map(|i| format!("G F r{i}"))
                .collect::<Vec<_>>()
                .join(" & "),
            65,
        ),
        (
            (1..=64)
                .map(|i| format!("F G r{i}"))
                .collect::<Vec<_>>()
                .join(" & "),
            2,
        ),
        (
            (1..=20)
                .map(|i| format!("G F r{i}"))
                .collect::<Vec<_>>()
                .join(" & ")
                + " & G !r40",
            21,
        ),
    ] {
        let out = ltlteam(&["translate", "-f", &task, "--stats"]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let line = text(&out.stdout).lines().nth(1).unwrap().to_owned();
        let got: usize = line.split('\t').nth(1).unwrap().parse().unwrap();
        assert_eq!(got, states, "{line}");
    }
    let dir = scratch("large-conj");
    let task: Vec<String> = (1..=16).map(|i| format!("F r{i}")).collect();
    let mut body = String::from("environment:\n  regions: [");
    body.push_str(
        &(1..=16)
            .map(|i| format!("r{i}"))
            .collect::<Vec<_>>()
            .join(", "),
    );
    body.push_str("]\n  edges:\n");
    for i in 1..16 {
        body.push_str(&format!("    - [r{i}, r{}]\n", i + 1));
    }
    body.push_str(&format!(
        "robots:\n  - {{name: A, start: r1}}\ntask: \"{}\"\n",
        task.join(" & ")
    ));
    let m = write(&dir, "f16.yaml", &body);
    // Its automaton is too large, and the translator says why.
    let out = ltlteam(&["translate", "-f", &task.join(" & ")]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("conjunctions of many F"), "{err}");
    // The planner reads the conjunction instead: one robot walks the line,
    // 15 moves, which the tours' bound proves optimal.
    let out = ltlteam(&["plan", &m, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["status"], "found");
    assert_eq!(doc["cost"]["objective"], 15);
    // 200 atoms, beyond any automaton's letters: planned all the same.
    let task: Vec<String> = (1..=200).map(|i| format!("G F r{i}")).collect();
    let mut body = String::from("environment:\n  regions: [");
    body.push_str(
        &(1..=200)
            .map(|i| format!("r{i}"))
            .collect::<Vec<_>>()
            .join(", "),
    );
    body.push_str("]\n  edges:\n");
    for i in 1..200 {
        body.push_str(&format!("    - [r{i}, r{}]\n", i + 1));
    }
    body.push_str(&format!(
        "robots:\n  - {{name: A, start: r1}}\n  - {{name: B, start: r200}}\ntask: \"{} & G !r100\"\n",
        task[..99].join(" & ") + " & " + &task[100..].join(" & ")
    ));
    let m = write(&dir, "gf200.yaml", &body);
    let out = ltlteam(&["plan", &m, "--json"]);
    assert_eq!(out.status.code(), Some(3), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["status"], "limit");
    assert!(
        doc["reason"]
            .as_str()
            .unwrap()
            .contains("200 distinct atoms"),
        "{doc}"
    );
    let (objective, bound) = (
        doc["cost"]["objective"].as_f64().unwrap(),
        doc["lower_bound"].as_f64().unwrap(),
    );
    // Each robot walks its side of r100 and back (2 × 98 and 2 × 99
    // moves); each side's span bounds it below.
    assert!(
        bound >= 197.0 && bound <= objective && objective <= 394.0,
        "{doc}"
    );
}
