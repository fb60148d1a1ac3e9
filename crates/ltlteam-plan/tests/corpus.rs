//! The mission corpus: every plan verifies, and the optimum of every search
//! (A*, the explicit Dijkstra) equals that of a brute-force search over the
//! ordered team, without the quotient; bounded-suboptimal plans stay within
//! their factor.

mod support;

use ltlteam_automata::Translator;
use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, start_lower_bound, Engine, Options, Outcome};
use support::brute_force;

#[test]
fn every_plan_verifies_and_matches_brute_force() {
    let ms = support::missions("missions");
    assert!(ms.len() >= 100, "the corpus has {} missions", ms.len());
    let (mut found, mut infeasible) = (0, 0);
    for (name, text) in ms {
        let m = parse_mission(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut store = ltlteam_ltl::Store::new();
        let f = ltlteam_ltl::parse(&mut store, &m.task).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let expected = brute_force(&m, &ba);
        let bound = start_lower_bound(&m, None).unwrap();
        if let Some((obj, _)) = expected {
            assert!(
                bound.is_some_and(|b| b <= obj),
                "{name}: the bound at the start, {bound:?}, is above the optimum {obj}"
            );
        }
        for engine in [Engine::AStar, Engine::Dijkstra] {
            // plan() verifies every plan before it returns it.
            let options = Options {
                engine,
                ..Options::default()
            };
            let (outcome, stats) = plan(&m, options).unwrap_or_else(|e| panic!("{name}: {e}"));
            match (&outcome, expected) {
                (Outcome::Found(p), Some((obj, steps))) => {
                    let our_steps = (p.prefix.len() + p.suffix.len() / p.suffix_cycles) as u64;
                    assert_eq!(
                        (p.objective, our_steps),
                        (obj, steps),
                        "{name}: {engine:?} vs brute force"
                    );
                    assert_eq!(stats.lower_bound, Some(obj), "{name}: {engine:?}");
                    if engine == Engine::AStar {
                        found += 1;
                    }
                }
                (Outcome::Infeasible(_), None) => {
                    if engine == Engine::AStar {
                        infeasible += 1;
                    }
                }
                (o, e) => panic!("{name}: {engine:?} says {o:?}, brute force {e:?} ({stats:?})"),
            }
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
