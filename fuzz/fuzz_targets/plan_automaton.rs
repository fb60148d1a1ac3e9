//! Any text as the automaton of the case study's task (`plan --automaton`):
//! a HOA reading error, a mismatch with the task, or a plan that verifies;
//! never a panic, never an unverified plan.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

fn mission() -> &'static ltlteam::env::Mission {
    static M: OnceLock<ltlteam::env::Mission> = OnceLock::new();
    M.get_or_init(|| {
        ltlteam::env::parse_mission(include_str!("../../examples/kloetzer-belta-2006.yaml")).unwrap()
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(ba) = ltlteam::automata::hoa::parse_hoa(text) else { return };
    if ba.state_count() > 64 {
        return;
    }
    let mut options = ltlteam::plan::Options::default();
    options.automaton = Some(ba);
    options.limits.max_states = Some(50_000);
    if let Err(ltlteam::plan::PlanError::Unverified(e)) = ltlteam::plan::plan(mission(), options) {
        panic!("a plan failed verification: {e}");
    }
});
