//! Any text as a plan document of the case study: every command that takes
//! a plan verifies it first and answers with a result or an error, never a
//! panic; a plan the verifier accepts is scheduled, drawn (SVG, HTML,
//! waypoints) and simulated without a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam::document::PlanDocument;
use std::sync::OnceLock;

fn mission() -> &'static ltlteam::env::Mission {
    static M: OnceLock<ltlteam::env::Mission> = OnceLock::new();
    M.get_or_init(|| {
        ltlteam::env::parse_mission(include_str!("../../examples/kloetzer-belta-2006.yaml")).unwrap()
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let m = mission();
    let Ok(doc) = PlanDocument::from_json(text) else { return };
    if ltlteam::session::require_valid(m, &doc).is_err() {
        return;
    }
    let drawing = doc.to_drawing().expect("a valid plan draws");
    let _ = ltlteam::render::svg(m, &drawing);
    let _ = ltlteam::render::html(m, &drawing);
    let _ = ltlteam::render::waypoints::routes(m, &drawing);
    let scheduled = ltlteam::schedule::execution(m, &doc).expect("a valid plan executes");
    if let Ok(made) = ltlteam::schedule::schedule_for(m, &scheduled) {
        let _ = ltlteam::schedule::simulate_runs(m, &scheduled, Some(&made.schedule), 2, 0, 0.5, 2);
    }
});
