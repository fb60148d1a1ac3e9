//! Any text: the mission reader answers with a mission or an error, never a
//! panic; small valid missions (classes, named robots and counting atoms
//! included) are planned, and their plans verify.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ltlteam_env::parse_mission;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(m) = parse_mission(text) {
        if m.environment.regions.len() <= 12 && m.robots.len() <= 3 && m.task.len() <= 64 {
            let mut options = ltlteam_plan::Options::default();
            options.limits.max_states = Some(100_000);
            if let Err(ltlteam_plan::PlanError::Unverified(e)) = ltlteam_plan::plan(&m, options) {
                panic!("a plan failed verification: {e}");
            }
        }
    }
});
