//! Any text as a schedule of the case study's plan: the schedule reader
//! answers with a schedule or an error, never a panic; a schedule it
//! accepts is checked without a panic, and one the check finds correct
//! simulates without a collision.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam::document::{PlanDocument, ScheduleDocument};
use std::sync::OnceLock;

struct Case {
    mission: ltlteam::env::Mission,
    scheduled: ltlteam::schedule::Scheduled,
}

fn case() -> &'static Case {
    static CASE: OnceLock<Case> = OnceLock::new();
    CASE.get_or_init(|| {
        let text = include_str!("../../examples/kloetzer-belta-2006.yaml");
        let mission = ltlteam::env::parse_mission(text).unwrap();
        let (outcome, stats) = ltlteam::plan::plan(&mission, Default::default()).unwrap();
        let doc = PlanDocument::new(&mission, &outcome, &stats, None);
        let scheduled = ltlteam::schedule::execution(&mission, &doc).unwrap();
        Case { mission, scheduled }
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let c = case();
    let Ok(doc) = ScheduleDocument::from_json(text) else { return };
    let Ok(schedule) = c.scheduled.schedule(&doc) else { return };
    if let Ok(ltlteam::schedule::Checked::Verdict(ltlteam::exec::Verdict::Correct { .. })) =
        ltlteam::schedule::check_schedule(&c.mission, &c.scheduled, &schedule)
    {
        let s = ltlteam::schedule::simulate_runs(&c.mission, &c.scheduled, Some(&schedule), 3, 0, 0.5, 2)
            .unwrap();
        assert_eq!((s.collisions, s.violations, s.stuck), (0, 0, 0));
    }
});
