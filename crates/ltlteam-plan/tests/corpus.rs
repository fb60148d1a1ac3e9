//! The mission corpus: every plan verifies, and the optimum of every search
//! (A*, the explicit Dijkstra) equals that of a brute-force search over the
//! ordered team, without the quotient; bounded-suboptimal plans stay within
//! their factor.

mod support;

use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, Options, Outcome};
use support::check_both_searches;

#[test]
fn every_plan_verifies_and_matches_brute_force() {
    let ms = support::missions("missions");
    assert!(ms.len() >= 100, "the corpus has {} missions", ms.len());
    let (mut found, mut infeasible) = (0, 0);
    for (name, text) in ms {
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (expected, _) = check_both_searches(&name, &m);
        match expected {
            Some(_) => found += 1,
            None => infeasible += 1,
        }
        let options = Options {
            suboptimal: Some(1500),
            ..Options::default()
        };
        let (outcome, stats) = plan(&m, options).unwrap_or_else(|e| panic!("{name}: {e}"));
        match (&outcome, expected) {
            (Outcome::Found(p), Some((obj, _))) => {
                let lb = stats.lower_bound.unwrap();
                assert!(
                    lb <= obj && obj <= p.objective && 2 * p.objective <= 3 * obj,
                    "{name}: suboptimal {} with bound {lb}, optimum {obj}",
                    p.objective
                );
            }
            (Outcome::Infeasible(_), None) => {}
            (o, e) => panic!("{name}: suboptimal says {o:?}, brute force {e:?}"),
        }
    }
    assert!(
        found >= 80 && infeasible >= 5,
        "found {found}, infeasible {infeasible}"
    );
}
