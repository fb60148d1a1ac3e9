//! The SVG picture of the case study: every region, every robot's path, and
//! the same bytes on every run.

use ltlteam_env::parse_mission;
use ltlteam_render::{svg, Drawing};

fn names(v: &[&[&str]]) -> Vec<Vec<String>> {
    v.iter()
        .map(|c| c.iter().map(|s| s.to_string()).collect())
        .collect()
}

fn case_study() -> ltlteam_env::Mission {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/kloetzer-belta-2006.yaml"
    );
    parse_mission(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn case_study_picture() {
    let m = case_study();
    let d = Drawing {
        robots: vec!["R1".into(), "R2".into()],
        prefix: names(&[&["q1", "q3"], &["q2", "q5"], &["q3", "q6"], &["q5", "q8"]]),
        suffix: names(&[&["q6", "q8"], &["q5", "q8"]]),
        ..Default::default()
    };
    let a = svg(&m, &d).unwrap();
    assert_eq!(a.matches("<polygon").count(), 12);
    assert_eq!(
        a.matches("<polyline").count(),
        4,
        "a prefix and a suffix per robot"
    );
    assert_eq!(a.matches("stroke-dasharray").count(), 2);
    assert!(a.contains(">q12</text>"));
    assert_eq!(a, svg(&m, &d).unwrap());
    let bad = Drawing {
        suffix: names(&[&["q6", "q99"]]),
        ..d
    };
    assert!(svg(&m, &bad).unwrap_err().contains("q99"));
}

#[test]
fn graphs_without_geometry_get_a_layout() {
    let m = parse_mission("environment:\n  regions: [a, b, c, d]\n  edges: [[a, b], [b, c], [c, d]]\nrobots:\n  - {name: r, start: a}\ntask: \"F d\"\n").unwrap();
    let d = Drawing {
        robots: vec!["r".into()],
        prefix: names(&[&["a"], &["b"], &["c"]]),
        suffix: names(&[&["d"]]),
        ..Default::default()
    };
    let s = svg(&m, &d).unwrap();
    assert_eq!(
        s.matches("<circle cx").count() - 4,
        4,
        "four regions and four step markers"
    );
    assert_eq!(s.matches("<line").count(), 3);
    assert!(!s.contains("NaN"));
}

#[test]
fn the_page_is_self_contained_and_has_its_controls() {
    let m = case_study();
    let d = Drawing {
        robots: vec!["R1".into(), "R2".into()],
        prefix: names(&[&["q1", "q3"], &["q2", "q5"]]),
        suffix: names(&[&["q5", "q8"], &["q6", "q8"]]),
        ..Default::default()
    };
    let page = ltlteam_render::html(&m, &d).unwrap();
    for needle in [
        "id=\"play\"",
        "id=\"step\"",
        "type=\"range\"",
        "max=\"3\"",
        "const prefix = 2;",
        "<svg",
    ] {
        assert!(page.contains(needle), "{needle}");
    }
    // No resource is fetched: the only URL is the SVG namespace.
    let urls: Vec<&str> = page
        .match_indices("http")
        .map(|(i, _)| &page[i..i + 26])
        .collect();
    assert!(
        urls.iter()
            .all(|u| u.starts_with("http://www.w3.org/2000/svg")),
        "{urls:?}"
    );
    assert!(!page.contains("<script src") && !page.contains("<link"));
    // One frame per configuration, one point per robot.
    let frames = page
        .split("const frames = ")
        .nth(1)
        .unwrap()
        .split(";\n")
        .next()
        .unwrap();
    assert_eq!(frames.matches("]],[[").count() + 1, 4, "{frames}");
    assert_eq!(
        frames.matches("],[").count(),
        3 + 4,
        "two points a frame: {frames}"
    );
}

/// The paper's plan over the case study, against a checked-in picture. To
/// accept a deliberate change of the drawing, run the test with
/// `LTLTEAM_BLESS=1` and review the new file.
#[test]
fn golden_picture_of_the_papers_plan() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let m = case_study();
    let d = Drawing {
        robots: vec!["R1".into(), "R2".into()],
        prefix: names(&[
            &["q1", "q3"],
            &["q2", "q5"],
            &["q3", "q6"],
            &["q5", "q8"],
            &["q6", "q12"],
            &["q8", "q11"],
            &["q12", "q10"],
            &["q8", "q11"],
            &["q6", "q12"],
        ]),
        suffix: names(&[&["q5", "q8"], &["q6", "q8"]]),
        ..Default::default()
    };
    let picture = svg(&m, &d).unwrap();
    let path = format!("{root}/testdata/render/case-study-paper-plan.svg");
    if std::env::var_os("LTLTEAM_BLESS").is_some() {
        std::fs::write(&path, &picture).unwrap();
    }
    let golden = std::fs::read_to_string(&path)
        .expect("the golden picture exists (LTLTEAM_BLESS=1 writes it)");
    assert!(
        golden == picture,
        "the picture changed; review it and bless it with LTLTEAM_BLESS=1"
    );
}

#[test]
fn forbidden_regions_are_hatched_and_named_in_the_legend() {
    let m = case_study();
    let d = Drawing {
        robots: vec!["R1".into(), "R2".into()],
        prefix: names(&[&["q1", "q3"]]),
        suffix: names(&[&["q5", "q8"], &["q6", "q8"]]),
        forbidden: vec!["q4".into(), "q7".into(), "q9".into()],
        ..Default::default()
    };
    let s = svg(&m, &d).unwrap();
    // Three regions and the legend's swatch.
    assert_eq!(s.matches("fill=\"url(#forbidden)\"").count(), 4);
    assert!(s.contains("forbidden by the task"));
    let unknown = Drawing {
        forbidden: vec!["q99".into()],
        ..d
    };
    assert!(svg(&m, &unknown).unwrap_err().contains("q99"));
}

#[test]
fn a_large_team_is_drawn_thin_without_step_numbers() {
    // 30 robots on a 6 x 6 grid, each one step to the right and back.
    let k = 6;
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
    let n = 30;
    let robots: String = (0..n)
        .map(|i| format!("  - {{name: R{i}, start: {}}}\n", cell(i % 5, i / 5)))
        .collect();
    let m = parse_mission(&format!(
        "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n{robots}task: \"G F c5_0\"\n",
        regions.join(", "),
        edges.join(", ")
    ))
    .unwrap();
    let at = |dx: usize| -> Vec<String> { (0..n).map(|i| cell(i % 5 + dx, i / 5)).collect() };
    let d = Drawing {
        robots: (0..n).map(|i| format!("R{i}")).collect(),
        prefix: vec![at(0)],
        suffix: vec![at(1), at(0)],
        ..Default::default()
    };
    let s = svg(&m, &d).unwrap();
    assert!(s.contains("30 robots (grey)"), "one legend line");
    assert!(!s.contains(">R29</text>"), "no legend entry per robot");
    // No step numbers; the others thin and grey.
    assert!(!s.contains("font-size=\"9\""), "no step numbers");
    assert!(s.contains("stroke=\"#8c8c8c\" stroke-width=\"1\""));
    // Three robots drawn in colour (the task names none: those that move
    // the most), on top, and in the legend.
    assert_eq!(s.matches("class=\"robot highlighted\"").count(), 3);
    let last = s.rfind("<g id=\"robot-").unwrap();
    assert!(
        s[last..].starts_with("<g id=\"robot-R2\" class=\"robot highlighted\""),
        "{}",
        &s[last..last + 60]
    );
    // The traffic: the moves into each region over the prefix, the cycle
    // and back to its start (right, left, right again).
    let density = &s[s.find("<g id=\"density\">").unwrap()..];
    let density = &density[..density.find("</g>").unwrap()];
    assert_eq!(density.matches("entered 1 time<").count(), 6, "column 0");
    assert_eq!(
        density.matches("entered 3 times").count(),
        24,
        "columns 1-4"
    );
    assert_eq!(density.matches("entered 2 times").count(), 6, "column 5");
}

#[test]
fn a_large_team_s_highlighted_robots_are_those_the_task_names() {
    let k = 5;
    let cell = |x: usize, y: usize| format!("c{x}_{y}");
    let regions: Vec<String> = (0..k * k).map(|i| cell(i % k, i / k)).collect();
    let mut edges = Vec::new();
    for y in 0..k {
        for x in 0..k - 1 {
            edges.push(format!("[{}, {}]", cell(x, y), cell(x + 1, y)));
        }
    }
    let n = 15;
    let robots: String = (0..n)
        .map(|i| format!("  - {{name: R{i}, start: {}}}\n", cell(i % 3, i / 3)))
        .collect();
    let m = parse_mission(&format!(
        "environment:\n  regions: [{}]\n  edges: [{}]\nrobots:\n{robots}task: \"G F R11@c4_0 & G F R14@c4_2\"\n",
        regions.join(", "),
        edges.join(", ")
    ))
    .unwrap();
    let at: Vec<String> = (0..n).map(|i| cell(i % 3, i / 3)).collect();
    let d = Drawing {
        robots: (0..n).map(|i| format!("R{i}")).collect(),
        prefix: vec![],
        suffix: vec![at],
        ..Default::default()
    };
    let s = svg(&m, &d).unwrap();
    let lit: Vec<&str> = s
        .match_indices("class=\"robot highlighted\"")
        .map(|(i, _)| {
            let head = &s[..i];
            let from = head.rfind("<g id=\"robot-").unwrap() + "<g id=\"robot-".len();
            &head[from..head.len() - 2]
        })
        .collect();
    assert_eq!(lit, ["R11", "R14"]);
}
