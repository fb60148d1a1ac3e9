//! The bound for goals held together (`hold_bound`) never exceeds the
//! team-run optimum of the brute-force reference, on seeded small missions
//! of every form it reads: anonymous goals, the per-robot form, a count
//! over a group, and those beside other parts of a task; and the patrol
//! bound of one robot sent round its own regions (`G F R1@a & G F R1@b`),
//! and the visit bound of robots sent round (`G F q & G F (R2@p & r)`).

mod support;

use support::Rng;

use ltlteam_automata::Translator;
use ltlteam_env::parse_mission;
use ltlteam_plan::bounds::hold_bound::hold_bound;

#[test]
fn the_hold_bound_is_a_lower_bound() {
    let mut rng = Rng(0x401d_b0d5);
    let (mut checked, mut tight, mut patrols, mut visits, mut tight_visits) = (0, 0, 0, 0, 0);
    for case in 0..480 {
        let g = support::small_graph(&mut rng);
        let regions = &g.regions;
        let q = |i: usize| format!("q{}", regions[i]);
        let task = match case % 10 {
            7 => format!("G F {} & G F {}", q(0), q(1)),
            8 => format!("G F ({} & {}) & G F R1@{}", q(0), q(1), q(2)),
            9 => format!(
                "G F R1@{} & G F grp & G F (R2@{} & {}) & G !{}",
                q(0),
                q(1),
                q(2),
                q(4)
            ),
            5 => format!("G F R1@{} & G F R1@{}", q(0), q(1)),
            6 => format!(
                "G F R1@{} & G F R2@{} & G F R1@{} & G F {}",
                q(0),
                q(1),
                q(2),
                q(3)
            ),
            0 => format!("F G ({} & {})", q(0), q(1)),
            1 => format!("F G R1@{} & F G R2@{}", q(0), q(1)),
            2 => "F G grp>=2".to_owned(),
            3 => format!("F G {} & G F {}", q(0), q(2)),
            _ => format!("F G ({} & {}) & G !{}", q(0), q(1), q(3)),
        };
        let text = g.mission(g.robots, &[("grp", vec![q(0), q(1), q(2)])], &task, "1");
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        let Some(bound) = hold_bound(&m) else {
            continue;
        };
        let mut store = ltlteam_ltl::Store::new();
        let f = m.parse_task(&mut store).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        if let Some(optimum) = support::team_run_optimum(&m, &ba) {
            assert!(
                bound <= optimum,
                "case {case}: bound {bound} above the optimum {optimum}\n{text}"
            );
            checked += 1;
            tight += usize::from(bound == optimum);
            patrols += usize::from((5..7).contains(&(case % 10)));
            visits += usize::from(case % 10 >= 7);
            tight_visits += usize::from(case % 10 >= 7 && bound == optimum);
        }
    }
    if std::env::var_os("LTLTEAM_REPORT").is_some() {
        eprintln!(
            "hold bound: {checked} missions checked, {tight} tight, {patrols} patrols, {visits} visits ({tight_visits} tight)"
        );
    }
    assert!(patrols >= 60, "{patrols} patrols checked");
    assert!(visits >= 60, "{visits} visits checked");
    assert!(
        tight_visits * 2 >= visits,
        "{tight_visits} of {visits} visits tight"
    );
    assert!(checked >= 150, "{checked} checked");
    assert!(tight * 2 >= checked, "{tight} of {checked} tight");
}

/// The bound of the robots in a named robot's way (`bounds::crowd`) never
/// exceeds the brute-force team-run optimum: seeded small graphs crowded
/// with three or four robots, named patrols and reaches beside other
/// parts, suffix weights ¼, 1 and 2.
#[test]
fn the_crowd_bound_is_a_lower_bound() {
    let mut rng = Rng(0xc40d_5eed);
    let (mut checked, mut raised, mut tight) = (0, 0, 0);
    for case in 0..240 {
        let g = support::small_graph(&mut rng);
        let regions = &g.regions;
        let robots = 3 + rng.below(2);
        let q = |i: usize| format!("q{}", regions[i]);
        let task = match case % 6 {
            0 => format!("G F R1@{}", q(0)),
            1 => format!("G F R1@{} & G F R2@{}", q(0), q(1)),
            2 => format!("F R1@{} & G F {}", q(0), q(1)),
            3 => format!("G F R1@{} & G !{}", q(0), q(2)),
            4 => format!("(!{} U R2@{}) & G F R1@{}", q(2), q(0), q(1)),
            _ => format!("G F (R1@{} | R2@{}) & F R3@{}", q(0), q(1), q(2)),
        };
        let alpha = ["0.25", "1", "2"][case % 3];
        let text = g.mission(robots, &[], &task, alpha);
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        let Some(bound) = ltlteam_plan::bounds::crowd::crowd_lower_bound(&m) else {
            continue;
        };
        let mut store = ltlteam_ltl::Store::new();
        let f = m.parse_task(&mut store).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let Some(optimum) = support::team_run_optimum(&m, &ba) else {
            continue;
        };
        assert!(
            bound <= optimum,
            "case {case}: bound {bound} above the optimum {optimum}\n{text}"
        );
        let start = ltlteam_plan::start_lower_bound(&m, None)
            .unwrap()
            .unwrap_or(0);
        checked += 1;
        tight += usize::from(bound == optimum);
        raised += usize::from(bound == start && bound > 0);
    }
    if std::env::var_os("LTLTEAM_REPORT").is_some() {
        eprintln!(
            "crowd bound: {checked} missions checked, {tight} tight, the start bound's in {raised}"
        );
    }
    assert!(checked >= 100, "{checked} checked");
    assert!(
        raised >= 20,
        "the start bound is the crowd bound in {raised} only"
    );
}
