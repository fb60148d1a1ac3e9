//! `ltlteam revise` on the command line: the paper's case study under the
//! four revisions of the issue, bad input, revised plans read back by every
//! command that takes a plan, and a revision of a revision.

mod support;

use serde_json::Value;
use std::path::{Path, PathBuf};
use support::{case_study, ltlteam, root, text, thousand_robots};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ltlteam-revise-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

/// Plans `mission` into `out` (JSON).
fn planned(mission: &str, out: &Path) {
    let o = ltlteam(&["plan", mission, "-q", "-o", &s(out)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
}

fn json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn the_case_study_under_the_four_revisions() {
    let d = dir("case");
    let m = case_study();
    let plan = d.join("plan.json");
    planned(&m, &plan);
    let revise = |extra: &[&str], out: &str| -> (Option<i32>, Value, String) {
        let out = d.join(out);
        let mut args = vec!["revise", &m, plan.to_str().unwrap(), "-q", "-o"];
        let o = s(&out);
        args.push(&o);
        args.extend_from_slice(extra);
        let r = ltlteam(&args);
        (r.status.code(), json(&out), text(&r.stdout))
    };
    // Block q3 at step 0: R2 stands in q3 and must leave; R1 can then
    // never leave q1 and q2 without crossing q4, q7 or q9, which the task
    // forbids: infeasible, and said so.
    let (code, doc, out) = revise(&["--at", "0", "--block", "q3"], "a.json");
    assert_eq!(code, Some(1), "{out}");
    assert_eq!(doc["status"], "infeasible");
    let why = doc["reason"].as_str().unwrap();
    assert!(
        why.contains("(q3 blocked), R1 reaches only q1, q2"),
        "{why}"
    );
    // Block q12 at step 5, where R2 stands, before the team has taken q10
    // and q12 together: the reason is the task's need of q12.
    let (code, doc, _) = revise(&["--at", "5", "--block", "q12"], "a2.json");
    assert_eq!(code, Some(1));
    let why = doc["reason"].as_str().unwrap();
    assert!(
        why.starts_with("the task still needs q12, which is blocked"),
        "{why}"
    );
    // Block q11 at step 7: R2 stands in q10, whose other neighbour q7 the
    // task forbids; it is trapped, and the reason says so.
    let (code, doc, _) = revise(&["--at", "7", "--block", "q11"], "a3.json");
    assert_eq!(code, Some(1));
    let why = doc["reason"].as_str().unwrap();
    assert!(why.contains("R2 reaches only q10"), "{why}");
    // Lose R2 at step 9 (it stands in q12): the meetings in q5 and q8 need
    // two robots, and one is left.
    let (code, doc, _) = revise(&["--at", "9", "--lose", "R2"], "b.json");
    assert_eq!(code, Some(1));
    let why = doc["reason"].as_str().unwrap();
    assert!(
        why.contains("at least 2 robots") && why.contains("R2 lost in q12"),
        "{why}"
    );
    // A new task at step 3: planned from where the team stands, optimal.
    let task = "G F (q2 & q11) & G F q6 & G !(q4 | q7 | q9)";
    let (code, doc, _) = revise(&["--at", "3", "--task", task], "c.json");
    assert_eq!(code, Some(0));
    assert_eq!(doc["optimal"], true);
    assert_eq!(doc["cost"]["objective"], 8);
    assert_eq!(doc["prefix"][0], serde_json::json!(["q5", "q8"]));
    let r = &doc["revision"];
    assert_eq!(r["at"], 3);
    assert_eq!(r["method"], "replan");
    assert_eq!(r["history"].as_array().unwrap().len(), 3);
    assert_eq!(r["changes"][0]["kind"], "task");
    assert_eq!(r["changes"][0]["from"], 3);
    let v = ltlteam(&["verify", &m, &s(&d.join("c.json"))]);
    assert_eq!(v.status.code(), Some(0), "{}", text(&v.stdout));
    // Block q8 at step 5: the task needs q8 forever.
    let (code, doc, _) = revise(&["--at", "5", "--block", "q8"], "d.json");
    assert_eq!(code, Some(1));
    assert!(
        doc["reason"].as_str().unwrap().contains("'q8' never holds"),
        "{doc}"
    );
}

#[test]
fn bad_input_is_exit_2_with_where_and_a_suggestion() {
    let d = dir("bad");
    let m = case_study();
    let plan = d.join("plan.json");
    planned(&m, &plan);
    let p = s(&plan);
    let err = |args: &[&str]| -> String {
        let mut all = vec!["revise", m.as_str(), p.as_str()];
        all.extend_from_slice(args);
        let o = ltlteam(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o.stdout));
        text(&o.stderr)
    };
    assert!(err(&["--at", "2", "--block", "q13"]).contains("--block: no region 'q13'"));
    assert!(err(&["--at", "2", "--block", "q1O"]).contains("did you mean"));
    assert!(err(&["--at", "2", "--lose", "R3"]).contains("--lose: no robot 'R3'"));
    assert!(err(&["--at", "2", "--block-edge", "q1,q12"]).contains("not adjacent"));
    assert!(err(&["--at", "2", "--block-edge", "q1"]).contains("write its two regions as A,B"));
    assert!(err(&["--at", "2", "--at-region", "R1"]).contains("ROBOT=REGION"));
    // q3 is where R1 is at step 2.
    assert!(err(&["--at", "2", "--at-region", "R2=q3"]).contains("would both be in q3"));
    assert!(err(&["--at", "-1"]).contains("--at"));
    let e = err(&["--at", "2", "--task", "G F (q2 & "]);
    assert!(
        e.contains("--task: the task does not parse") && e.contains('^'),
        "{e}"
    );
    let e = err(&["--at", "2", "--task", "G F q22"]);
    assert!(
        e.contains("--task") && e.contains("q22") && e.contains('^'),
        "{e}"
    );
    // A plan that does not hold is refused before anything is planned.
    let mut doc = json(&plan);
    doc["prefix"][1][0] = "q12".into();
    let bad = d.join("bad.json");
    std::fs::write(&bad, doc.to_string()).unwrap();
    let o = ltlteam(&["revise", &m, &s(&bad), "--at", "1", "--block", "q6"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("does not hold"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn revised_plans_are_read_back_by_every_command() {
    let d = dir("read");
    let m = s(&root().join("examples/grid4x4-3robots.yaml"));
    let plan = d.join("plan.json");
    planned(&m, &plan);
    let first = d.join("first.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "4",
        "--lose",
        "R2",
        "--at-region",
        "R1=r5",
        "-q",
        "-o",
        &s(&first),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // A revision of the revision appends to the history and the changes.
    let second = d.join("second.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&first),
        "--at",
        "2",
        "--block-edge",
        "r14,r15",
        "--repair",
        "-q",
        "-o",
        &s(&second),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let doc = json(&second);
    let r = &doc["revision"];
    assert_eq!(r["history"].as_array().unwrap().len(), 6);
    let kinds: Vec<&str> = r["changes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["at_region", "lose", "block_edge"]);
    assert_eq!(r["changes"][2]["from"], 6);
    let sched = d.join("schedule.json");
    let svg = d.join("second.svg");
    for args in [
        vec!["verify", &m, second.to_str().unwrap()],
        vec![
            "render",
            &m,
            second.to_str().unwrap(),
            "-o",
            svg.to_str().unwrap(),
        ],
        vec![
            "schedule",
            &m,
            second.to_str().unwrap(),
            "-o",
            sched.to_str().unwrap(),
        ],
        vec![
            "verify-schedule",
            &m,
            second.to_str().unwrap(),
            sched.to_str().unwrap(),
        ],
        vec!["simulate", &m, second.to_str().unwrap(), "--runs", "5"],
    ] {
        let o = ltlteam(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{args:?}: {} {}",
            text(&o.stdout),
            text(&o.stderr)
        );
        if args[0] == "render" {
            let svg = std::fs::read_to_string(&svg).unwrap();
            assert!(svg.contains(r#"id="history""#) && svg.contains(r#"id="blocked""#));
        }
        if args[0] == "simulate" {
            assert!(
                text(&o.stdout).contains("0 violating the task"),
                "{}",
                text(&o.stdout)
            );
        }
    }
    // A tampered history is caught: the lost robot moves.
    let mut bad = doc.clone();
    let last = bad["prefix"].as_array().map_or(0, |p| p.len());
    let target = if last > 0 { "prefix" } else { "suffix" };
    bad[target][0][1] = "r8".into();
    let path = d.join("tampered.json");
    std::fs::write(&path, bad.to_string()).unwrap();
    let o = ltlteam(&["verify", &m, &s(&path)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
    // A region blocked (by the first revision, from its step) that the
    // plan stands in is caught.
    let mut bad = doc;
    let first_step = bad["revision"]["history"].as_array().map_or(0, |h| h.len())
        - bad["revision"]["at"].as_u64().unwrap() as usize;
    bad["revision"]["changes"][2] =
        serde_json::json!({"kind": "block", "region": bad[target][0][0], "from": first_step});
    std::fs::write(&path, bad.to_string()).unwrap();
    let o = ltlteam(&["verify", &m, &s(&path)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
    assert!(text(&o.stdout).contains("blocked"), "{}", text(&o.stdout));
}

#[test]
fn the_old_plan_rejoined_is_the_repair_and_stands_in_at_a_limit() {
    let d = dir("rejoin");
    let m = s(&root().join("testdata/ladder/grid9x9-3robots-surveil3.yaml"));
    let plan = d.join("plan.json");
    planned(&m, &plan);
    // R2 passes r15 at step 5; the detour keeps clear of the obstacles the
    // task forbids, and the old plan follows.
    let out = d.join("repair.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "2",
        "--block",
        "r15",
        "--repair",
        "-q",
        "-o",
        &s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let doc = json(&out);
    assert_eq!(doc["revision"]["method"], "repair");
    assert!(ltlteam(&["verify", &m, &s(&out)]).status.success());
    // Without --repair but with a state limit too small for the search:
    // the first plans (a limit was asked for) stand in, the rejoined old
    // plan among them, and the answer is the best of them, verified; here
    // one meets the bound, so it is proven.
    let out = d.join("limit.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "2",
        "--block",
        "r15",
        "--max-states",
        "30",
        "-q",
        "-o",
        &s(&out),
    ]);
    let doc = json(&out);
    let (objective, bound) = (
        doc["cost"]["objective"].as_f64().unwrap(),
        doc["lower_bound"].as_f64().unwrap(),
    );
    assert!(objective >= bound);
    match o.status.code() {
        Some(3) => assert_eq!(doc["status"], "limit"),
        Some(0) => assert!(doc["status"] == "found" && objective == bound, "{doc}"),
        other => panic!("exit {other:?}: {}", text(&o.stderr)),
    }
    assert!(ltlteam(&["verify", &m, &s(&out)]).status.success());
}

#[test]
fn a_robot_placed_again_at_the_same_step_is_where_the_last_placement_says() {
    let d = dir("again");
    let m = s(&root().join("examples/grid4x4-3robots.yaml"));
    let plan = d.join("plan.json");
    planned(&m, &plan);
    let first = d.join("first.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "4",
        "--at-region",
        "R1=r5",
        "-q",
        "-o",
        &s(&first),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // Revised again at its own step 0: R1 is found elsewhere once more.
    let second = d.join("second.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&first),
        "--at",
        "0",
        "--at-region",
        "R1=r9",
        "--lose",
        "R1",
        "-q",
        "-o",
        &s(&second),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{} {}",
        text(&o.stdout),
        text(&o.stderr)
    );
    let doc = json(&second);
    let placed: Vec<&Value> = doc["revision"]["changes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["kind"] == "at_region")
        .collect();
    assert_eq!(placed.len(), 1);
    assert_eq!(placed[0]["region"], "r9");
    assert!(ltlteam(&["verify", &m, &s(&second)]).status.success());
}

/// A change given twice, or made already by the revision being revised, is
/// refused; a revision document whose fields do not agree (its method, its
/// step past the history, a change listed twice or dated past the history)
/// is bad input for `verify`.
#[test]
fn changes_are_made_once_and_revision_fields_agree() {
    let d = dir("once");
    let (plan, revised) = (d.join("plan.json"), d.join("revised.json"));
    planned(&case_study(), &plan);
    let (mission, plan_path) = (case_study(), s(&plan));
    for (flag, value) in [("--lose", "R1"), ("--block", "q9")] {
        let args = [
            "revise", &mission, &plan_path, "--at", "4", "-q", flag, value, flag, value,
        ];
        let o = ltlteam(&args);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            text(&o.stderr).contains("is given twice"),
            "{}",
            text(&o.stderr)
        );
    }
    let o = ltlteam(&[
        "revise",
        &case_study(),
        &s(&plan),
        "--at",
        "4",
        "--block",
        "q9",
        "-q",
        "-o",
        &s(&revised),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let o = ltlteam(&[
        "revise",
        &case_study(),
        &s(&revised),
        "--at",
        "1",
        "--block",
        "q9",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("made this change already"),
        "{}",
        text(&o.stderr)
    );
    let good = json(&revised);
    let o = ltlteam(&["verify", &case_study(), &s(&revised)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stdout));
    type Mutation = (&'static str, fn(&mut Value));
    let mutations: [Mutation; 4] = [
        ("revision.method is \"magic\"", |r| {
            r["method"] = "magic".into()
        }),
        ("revision.at is 5", |r| r["at"] = 5.into()),
        ("listed twice", |r| {
            let c = r["changes"][0].clone();
            r["changes"].as_array_mut().unwrap().push(c);
        }),
        ("past the history", |r| r["changes"][0]["from"] = 9.into()),
    ];
    for (said, mutate) in mutations {
        let mut doc = good.clone();
        mutate(&mut doc["revision"]);
        let bad = d.join("bad.json");
        std::fs::write(&bad, doc.to_string()).unwrap();
        let o = ltlteam(&["verify", &case_study(), &s(&bad)]);
        assert_eq!(o.status.code(), Some(2), "{said}");
        assert!(
            text(&o.stderr).contains(said),
            "{said}: {}",
            text(&o.stderr)
        );
    }
}

#[test]
fn a_task_of_visits_past_an_automaton_is_revised_by_tours() {
    // 70 cells visited forever on a 12 x 12 grid: more atoms than an
    // automaton holds. A revision that loses a robot (off the visits, or on
    // one, which it then holds) and blocks a cell is planned by the tours,
    // and `verify` accepts it with its history.
    let d = dir("visits");
    let k = 12;
    let cell = |x: usize, y: usize| format!("c{x}_{y}");
    let mut regions = Vec::new();
    let mut edges = Vec::new();
    for y in 0..k {
        for x in 0..k {
            regions.push(cell(x, y));
            if x + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
            }
            if y + 1 < k {
                edges.push(format!("[{}, {}]", cell(x, y), cell(x, y + 1)));
            }
        }
    }
    let visits: Vec<String> = (0..70)
        .map(|i| format!("G F {}", cell(i % k, 2 + i / k)))
        .collect();
    let robots: String = (0..6)
        .map(|i| format!("  - {{name: R{}, start: {}}}\n", i + 1, cell(2 * i, 0)))
        .collect();
    let mission = d.join("visits.yaml");
    std::fs::write(
        &mission,
        format!(
            "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n{robots}task: \"{}\"\n",
            regions.join(", "),
            edges.join(", "),
            visits.join(" & ")
        ),
    )
    .unwrap();
    let m = s(&mission);
    let plan = d.join("plan.json");
    let o = ltlteam(&["plan", &m, "-q", "-o", &s(&plan)]);
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{}",
        text(&o.stderr)
    );
    let revised = d.join("revised.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "1",
        "--lose",
        "R2",
        "--block",
        "c11_1",
        "-q",
        "-o",
        &s(&revised),
    ]);
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    let doc = json(&revised);
    assert!(doc["suffix"].is_array(), "{doc}");
    assert_eq!(doc["revision"]["history"].as_array().unwrap().len(), 1);
    let v = ltlteam(&["verify", &m, &s(&revised)]);
    assert_eq!(v.status.code(), Some(0), "{}", text(&v.stdout));
    // A robot lost where the task visits forever: it holds that visit for
    // good, the tours plan the rest, and `verify` accepts it.
    let planned_doc = json(&plan);
    let configs: Vec<&Value> = planned_doc["prefix"]
        .as_array()
        .into_iter()
        .flatten()
        .chain(planned_doc["suffix"].as_array().unwrap())
        .collect();
    let visited = |q: &str| visits.iter().any(|v| v == &format!("G F {q}"));
    let (step, robot) = (1..configs.len())
        .find_map(|k| {
            (0..6)
                .find(|&i| visited(configs[k][i].as_str().unwrap()))
                .map(|i| (k, i))
        })
        .expect("a robot on a visited cell");
    let held = d.join("held.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        &step.to_string(),
        "--lose",
        &format!("R{}", robot + 1),
        "-q",
        "-o",
        &s(&held),
    ]);
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    assert!(json(&held)["suffix"].is_array(), "{}", json(&held));
    let v = ltlteam(&["verify", &m, &s(&held)]);
    assert_eq!(v.status.code(), Some(0), "{}", text(&v.stdout));
    // Blocking a cell the task visits forever: no continuation, said so.
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "3",
        "--block",
        "c5_5",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
    let doc: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(
        doc["reason"]
            .as_str()
            .unwrap()
            .contains("'c5_5' never holds"),
        "{doc}"
    );
    assert!(
        doc["reason"]
            .as_str()
            .unwrap()
            .ends_with("with c5_5 blocked"),
        "{doc}"
    );
}

#[test]
fn a_million_steps_of_a_thousand_robots_make_a_small_history_every_command_reads() {
    let d = dir("fleet-history");
    let mission = d.join("fleet.yaml");
    thousand_robots(&mission);
    let m = s(&mission);
    let plan = d.join("plan.json");
    let o = ltlteam(&["plan", &m, "--time-limit", "20", "--json", "-o", &s(&plan)]);
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{}",
        text(&o.stderr)
    );
    let cycle = json(&plan)["suffix"].as_array().unwrap().len();
    // A million steps on, a robot lost; a million more, a cell blocked.
    let first = d.join("first.json");
    let second = d.join("second.json");
    for (from, to, change) in [
        (&plan, &first, ["--lose", "R500"]),
        (&first, &second, ["--block", "c20_35"]),
    ] {
        let o = ltlteam(&[
            "revise",
            &m,
            &s(from),
            "--at",
            "1000000",
            change[0],
            change[1],
            "--time-limit",
            "20",
            "--json",
            "-o",
            &s(to),
        ]);
        assert!(
            matches!(o.status.code(), Some(0 | 3)),
            "{}",
            text(&o.stderr)
        );
        assert!(
            json(to)["suffix"].is_array(),
            "no plan: {}",
            text(&o.stderr)
        );
        // The history takes the space of the plans it ran, not of
        // robots x steps (a configuration of 1,000 names is about 8 kB).
        let size = std::fs::metadata(to).unwrap().len();
        assert!(size < 16_000_000, "{size} bytes");
    }
    let doc = json(&second);
    let history = doc["revision"]["history"].as_array().unwrap();
    let rounds: u64 = history.iter().filter_map(|x| x["times"].as_u64()).sum();
    let listed = history.iter().filter(|x| x.is_array()).count() as u64;
    let blocks: u64 = history
        .iter()
        .filter_map(|x| Some(x["repeat"].as_array()?.len() as u64 * x["times"].as_u64()?))
        .sum();
    assert_eq!(
        listed + blocks,
        2_000_000,
        "the history holds both revisions' steps"
    );
    assert!(rounds >= (1_000_000 / cycle as u64) / 2, "{rounds} rounds");
    let svg = d.join("second.svg");
    for args in [
        vec!["verify", &m, second.to_str().unwrap()],
        vec!["verify", &m, first.to_str().unwrap()],
        vec![
            "render",
            &m,
            second.to_str().unwrap(),
            "-o",
            svg.to_str().unwrap(),
        ],
        vec!["simulate", &m, second.to_str().unwrap(), "--runs", "3"],
    ] {
        let o = ltlteam(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{args:?}: {} {}",
            text(&o.stdout),
            text(&o.stderr)
        );
    }
    // A history that says the lost robot moved inside the repetitions is
    // caught.
    let mut bad = doc.clone();
    let at = bad["revision"]["history"]
        .as_array()
        .unwrap()
        .iter()
        .position(|x| x.is_object() && x["times"].as_u64().unwrap() > 1000)
        .expect("a block of many rounds after the loss");
    let item = &mut bad["revision"]["history"][at];
    let round = item["repeat"].as_array().unwrap().len();
    let i = 499; // R500
    let here = item["repeat"][0][i].clone();
    let other = (1..round)
        .map(|j| item["repeat"][j][i].clone())
        .find(|r| *r != here);
    if other.is_none() {
        // R500 stood still in the block: say it moved to a free cell.
        item["repeat"][round - 1][i] = "c0_39".into();
    } else {
        item["repeat"][0][i] = "c39_0".into();
    }
    let path = d.join("tampered.json");
    std::fs::write(&path, bad.to_string()).unwrap();
    let o = ltlteam(&["verify", &m, &s(&path)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
}

#[test]
fn a_million_steps_on_a_small_plan_are_scheduled_after_their_history() {
    let d = dir("long-schedule");
    let m = s(&root().join("examples/grid4x4-3robots.yaml"));
    let plan = d.join("plan.json");
    planned(&m, &plan);
    let revised = d.join("revised.json");
    let o = ltlteam(&[
        "revise",
        &m,
        &s(&plan),
        "--at",
        "1000000",
        "--block",
        "r7",
        "-q",
        "-o",
        &s(&revised),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(std::fs::metadata(&revised).unwrap().len() < 20_000);
    let sched = d.join("schedule.json");
    for args in [
        vec!["verify", &m, revised.to_str().unwrap()],
        vec![
            "schedule",
            &m,
            revised.to_str().unwrap(),
            "-o",
            sched.to_str().unwrap(),
        ],
        vec![
            "verify-schedule",
            &m,
            revised.to_str().unwrap(),
            sched.to_str().unwrap(),
        ],
        vec!["simulate", &m, revised.to_str().unwrap(), "--runs", "5"],
    ] {
        let o = ltlteam(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{args:?}: {} {}",
            text(&o.stdout),
            text(&o.stderr)
        );
    }
}
