//! The animated page in a real browser (Debian's headless Chromium): it
//! renders, is not blank, and its animation advances. Ignored by default
//! because it needs Chromium; `.ci/run` installs it and runs this test.

use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium(args: &[&str], page: &Path) -> std::process::Output {
    let profile = tempdir("profile");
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
