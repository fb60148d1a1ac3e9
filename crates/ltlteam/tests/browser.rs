//! The animated page in a real browser (Debian's headless Chromium): it
//! renders, is not blank, and its animation advances. Ignored by default
//! because it needs Chromium; `.ci/run` installs it and runs this test.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium(args: &[&str], page: &Path) -> std::process::Output {
    // A profile of its own: browsers of tests running side by side do not
    // share one.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let profile = tempdir(&format!("profile-{call}"));
    Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("chromium runs (apt-get install chromium)")
}

fn tempdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ltlteam-browser-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
#[ignore = "needs Debian's chromium; .ci/run installs it and runs this test"]
fn the_animation_renders_and_advances() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let mission = root.join("examples/kloetzer-belta-2006.yaml");
    let dir = tempdir("work");
    let plan = dir.join("plan.json");
    let page = dir.join("plan.html");
    let bin = env!("CARGO_BIN_EXE_ltlteam");
    let run = |args: &[&str]| {
        assert!(
            Command::new(bin).args(args).status().unwrap().success(),
            "{args:?}"
        )
    };
    run(&[
        "plan",
        mission.to_str().unwrap(),
        "-o",
        plan.to_str().unwrap(),
    ]);
    run(&[
        "render",
        mission.to_str().unwrap(),
        plan.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
    ]);
    // The page's script records the step it shows; after 2.3 s of virtual
    // time at 0.7 s a step it has moved on three times.
    let dom = String::from_utf8_lossy(
        &chromium(&["--virtual-time-budget=2300", "--dump-dom"], &page).stdout,
    )
    .into_owned();
    assert!(
        dom.contains("data-step=\"3\""),
        "the animation did not advance: {}",
        &dom[..dom.len().min(300)]
    );
    assert!(
        dom.contains("id=\"marker-1\""),
        "the robot markers are missing"
    );
    let early = dir.join("early.png");
    let late = dir.join("late.png");
    for (shot, budget) in [(&early, "100"), (&late, "2300")] {
        let arg = format!("--screenshot={}", shot.display());
        chromium(
            &[
                "--window-size=900,760",
                &format!("--virtual-time-budget={budget}"),
                &arg,
            ],
            &page,
        );
    }
    let (a, b) = (
        std::fs::read(&early).unwrap(),
        std::fs::read(&late).unwrap(),
    );
    // A blank 900x760 page compresses to a few kilobytes; this one has the
    // map, the paths and the controls.
    assert!(
        a.len() > 20_000 && b.len() > 20_000,
        "screenshots of {} and {} bytes look blank",
        a.len(),
        b.len()
    );
    assert_ne!(
        a, b,
        "the picture did not change while the animation played"
    );
}

#[test]
#[ignore = "needs Debian's chromium; .ci/run installs it and runs this test"]
fn pictures_of_2_50_and_1000_robots_stay_readable_and_the_page_finds_a_robot() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let dir = tempdir("sizes");
    let fleet = dir.join("fleet.yaml");
    support::thousand_robots(&fleet);
    let bin = env!("CARGO_BIN_EXE_ltlteam");
    let run = |args: &[&str]| {
        let o = Command::new(bin).args(args).output().unwrap();
        assert!(matches!(o.status.code(), Some(0 | 3)), "{args:?}");
    };
    for (mission, robots, search) in [
        (root.join("examples/kloetzer-belta-2006.yaml"), 2, "R2"),
        (
            root.join("testdata/ladder/grid32x32-50robots-surveil6-pair.yaml"),
            50,
            "R17",
        ),
        (fleet, 1000, "R500"),
    ] {
        let m = mission.to_str().unwrap();
        let plan = dir.join(format!("plan-{robots}.json"));
        let (svg, page) = (
            dir.join(format!("plan-{robots}.svg")),
            dir.join(format!("plan-{robots}.html")),
        );
        run(&[
            "plan",
            m,
            "--time-limit",
            "5",
            "-q",
            "-o",
            plan.to_str().unwrap(),
        ]);
        run(&[
            "render",
            m,
            plan.to_str().unwrap(),
            "-o",
            svg.to_str().unwrap(),
        ]);
        run(&[
            "render",
            m,
            plan.to_str().unwrap(),
            "-o",
            page.to_str().unwrap(),
        ]);
        // The picture's structure: a path group per robot; a large team's
        // few robots highlighted over grey ones, and its traffic.
        let picture = std::fs::read_to_string(&svg).unwrap();
        assert_eq!(picture.matches("<g id=\"robot-").count(), robots);
        let lit = picture.matches("class=\"robot highlighted\"").count();
        if robots > 12 {
            assert!((1..=6).contains(&lit), "{robots} robots: {lit} highlighted");
            assert!(picture.contains("<g id=\"density\">"));
        } else {
            assert_eq!(lit, 0);
        }
        // The page, told to find a robot and zoom: it animates, finds the
        // robot, dims the others, zooms.
        let address = PathBuf::from(format!("{}#robot={search}&zoom=2", page.display()));
        let dom = String::from_utf8_lossy(
            &chromium(&["--virtual-time-budget=2300", "--dump-dom"], &address).stdout,
        )
        .into_owned();
        assert!(
            dom.contains("data-step=\"3\""),
            "{robots} robots: no animation"
        );
        assert!(
            dom.contains(&format!("data-robot=\"{search}\"")),
            "{robots} robots: not found"
        );
        assert!(
            dom.contains("data-zoom=\"2.00\""),
            "{robots} robots: not zoomed"
        );
        assert!(
            dom.contains("class=\"searching\""),
            "{robots} robots: others not dimmed"
        );
        assert!(dom.contains(&format!("id=\"robot-{search}\" class=\"robot found")));
        assert_eq!(dom.matches("id=\"marker-").count(), robots);
        let shot = dir.join(format!("plan-{robots}.png"));
        chromium(
            &[
                "--window-size=900,900",
                "--virtual-time-budget=1500",
                &format!("--screenshot={}", shot.display()),
            ],
            &address,
        );
        let size = std::fs::metadata(&shot).map(|m| m.len()).unwrap_or(0);
        assert!(
            size > 20_000,
            "{robots} robots: a screenshot of {size} bytes looks blank"
        );
    }
}

#[test]
#[ignore = "needs Debian's chromium; .ci/run installs it and runs this test"]
fn the_page_of_a_trace_moves_the_team_in_time() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let mission = root.join("examples/kloetzer-belta-2006.yaml");
    let m = mission.to_str().unwrap();
    let dir = tempdir("trace");
    let (plan, trace, page) = (
        dir.join("plan.json"),
        dir.join("trace.json"),
        dir.join("trace.html"),
    );
    let bin = env!("CARGO_BIN_EXE_ltlteam");
    let run = |args: &[&str]| {
        assert!(
            Command::new(bin).args(args).status().unwrap().success(),
            "{args:?}"
        )
    };
    run(&["plan", m, "-q", "-o", plan.to_str().unwrap()]);
    let p = plan.to_str().unwrap();
    run(&[
        "trace",
        m,
        p,
        "--speed",
        "0.05",
        "-q",
        "-o",
        trace.to_str().unwrap(),
    ]);
    run(&[
        "render",
        m,
        p,
        "--trace",
        trace.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
    ]);
    // 40 ms a frame: after 2 s of virtual time, about 50 frames on, and
    // the page says the time it shows.
    let dom = String::from_utf8_lossy(
        &chromium(&["--virtual-time-budget=2000", "--dump-dom"], &page).stdout,
    )
    .into_owned();
    let step: usize = dom
        .split("data-step=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .and_then(|s| s.parse().ok())
        .expect("the page shows a frame");
    assert!((30..=60).contains(&step), "frame {step} after 2 s");
    assert!(dom.contains("data-time=\""), "no time shown");
    assert!(dom.contains(" s of "), "the label gives the time");
}
