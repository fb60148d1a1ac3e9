//! The heterogeneous corpus (testdata/mixed): classes with restricted
//! regions, extra edges and cost factors, named robots, class and counting
//! atoms. Every plan verifies, and the optimum of both searches equals the
//! brute force over the ordered team, which evaluates atoms on the robots'
//! identities and closes a cycle when the configuration repeats up to a
//! permutation of interchangeable robots; infeasible missions agree.

mod support;

use ltlteam_automata::Translator;
use ltlteam_env::parse_mission;
use ltlteam_plan::{plan, start_lower_bound, Engine, Options, Outcome};
use support::brute_force;

#[test]
fn every_mixed_plan_verifies_and_matches_brute_force() {
    let ms = support::missions("mixed");
    assert!(ms.len() >= 150, "the corpus has {} missions", ms.len());
    let (mut found, mut infeasible, mut named, mut counting) = (0, 0, 0, 0);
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
                        if stats.interchangeable.iter().any(|b| b.len() == 1) && m.robots.len() > 1
                        {
                            named += 1;
                        }
                        if m.task.contains(">=") {
                            counting += 1;
                        }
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
    }
    eprintln!("found {found}, infeasible {infeasible}, with singleton blocks {named}, counting {counting}");
    assert!(
        found >= 100 && infeasible >= 10 && named >= 20 && counting >= 10,
        "found {found}, infeasible {infeasible}, with singleton blocks {named}, counting {counting}"
    );
}
