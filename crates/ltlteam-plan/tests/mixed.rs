//! The heterogeneous corpus (testdata/mixed): classes with restricted
//! regions, extra edges and cost factors, named robots, class and counting
//! atoms. Every plan verifies, and the optimum of both searches equals the
//! brute force over the ordered team, which evaluates atoms on the robots'
//! identities and closes a cycle when the configuration repeats up to a
//! permutation of interchangeable robots; infeasible missions agree.

mod support;

use ltlteam_env::parse_mission;
use support::check_both_searches;

#[test]
fn every_mixed_plan_verifies_and_matches_brute_force() {
    let ms = support::missions("mixed");
    assert!(ms.len() >= 150, "the corpus has {} missions", ms.len());
    let (mut found, mut infeasible, mut named, mut counting) = (0, 0, 0, 0);
    for (name, text) in ms {
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (expected, stats) = check_both_searches(&name, &m);
        if expected.is_none() {
            infeasible += 1;
            continue;
        }
        found += 1;
        if stats.interchangeable.iter().any(|b| b.len() == 1) && m.robots.len() > 1 {
            named += 1;
        }
        if m.task.contains(">=") {
            counting += 1;
        }
    }
    eprintln!("found {found}, infeasible {infeasible}, with singleton blocks {named}, counting {counting}");
    assert!(
        found >= 100 && infeasible >= 10 && named >= 20 && counting >= 10,
        "found {found}, infeasible {infeasible}, with singleton blocks {named}, counting {counting}"
    );
}
