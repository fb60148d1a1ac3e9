//! Reasons for infeasibility, from the cheapest check to the dearest: the
//! task has no model at all; it needs atoms that never hold in this team;
//! it needs more robots at one time than the team has; it needs regions no
//! robot can reach; it can be satisfied, but not from this start.

use crate::model::atoms::Who;
use crate::model::quotient::Team;
use crate::TaskModel;
use ltlteam_automata::{Buchi, Cube};
use ltlteam_env::Mission;

/// Whether some set of exactly `n` regions, drawn from `allowed`, could
/// make the cube true: a relaxation, so `false` is a proof. `atom_regions[i]`
/// lists the regions atom `i` is about; only atoms of places (`places`)
/// rule regions out when negated, since `R@q` false leaves q to others.
fn cube_realizable(
    c: Cube,
    n: usize,
    atom_regions: &[Vec<usize>],
    places: u64,
    allowed: &[bool],
) -> bool {
    let mut ok = allowed.to_vec();
    for (i, regions) in atom_regions.iter().enumerate() {
        if (c.neg & places) >> i & 1 == 1 {
            for &r in regions {
                ok[r] = false;
            }
        }
    }
    if ok.iter().filter(|&&x| x).count() < n {
        return false;
    }
    let needs: Vec<Vec<usize>> = (0..atom_regions.len())
        .filter(|&i| c.pos >> i & 1 == 1)
        .map(|i| atom_regions[i].iter().copied().filter(|&r| ok[r]).collect())
        .collect();
    hitting_set_within(&needs, &mut Vec::new(), n)
}

/// Whether some set of at most `budget` regions meets every set in `needs`.
fn hitting_set_within(needs: &[Vec<usize>], chosen: &mut Vec<usize>, budget: usize) -> bool {
    let Some(open) = needs.iter().find(|s| !s.iter().any(|r| chosen.contains(r))) else {
        return true;
    };
    if chosen.len() == budget {
        return false;
    }
    for &r in open {
        chosen.push(r);
        let ok = hitting_set_within(needs, chosen, budget);
        chosen.pop();
        if ok {
            return true;
        }
    }
    false
}

/// The automaton without the edges that no set of `n` regions from
/// `allowed` can take.
fn restricted(
    ba: &Buchi,
    n: usize,
    atom_regions: &[Vec<usize>],
    places: u64,
    allowed: &[bool],
) -> Buchi {
    let mut b = ba.clone();
    for s in &mut b.states {
        s.edges
            .retain(|e| cube_realizable(e.label, n, atom_regions, places, allowed));
    }
    b
}

/// When the task needs atoms that never hold (without the edges that need
/// them the automaton is empty): a sentence naming them.
pub(crate) fn never_holding(mission: &Mission, model: &TaskModel) -> Option<String> {
    let ba = &model.automaton;
    // Atoms that never hold: without the edges that need them, is the
    // automaton empty?
    let mut never = 0u64;
    let mut why = Vec::new();
    for (i, atom) in model.atoms.iter().enumerate() {
        if let Some(reason) = crate::model::atoms::never_holds(mission, &ba.atoms[i], atom) {
            never |= 1 << i;
            why.push((i, reason));
        }
    }
    if never != 0 {
        let mut b = ba.clone();
        for s in &mut b.states {
            s.edges.retain(|e| e.label.pos & never == 0);
        }
        if b.is_empty() {
            let used: Vec<String> = why
                .into_iter()
                .filter(|(i, _)| {
                    ba.states
                        .iter()
                        .flat_map(|s| &s.edges)
                        .any(|e| e.label.pos >> i & 1 == 1)
                })
                .map(|(_, r)| r)
                .collect();
            return Some(format!(
                "the task needs atoms that never hold: {}",
                used.join("; ")
            ));
        }
    }
    None
}

/// A sentence saying why no plan exists. `satisfying` is how many quotient
/// starts could satisfy the task, computed only if the cheaper checks pass.
pub fn explain(mission: &Mission, model: &TaskModel, team: &mut Team<'_, '_>) -> String {
    let ba = &model.automaton;
    let atom_regions = &model.atom_regions;
    let env = &mission.environment;
    let n = mission.robots.len();
    let regions = env.regions.len();
    if ba.is_empty() {
        return "the task is unsatisfiable: no sequence of configurations satisfies it".into();
    }
    if let Some(reason) = never_holding(mission, model) {
        return reason;
    }
    let places = model
        .atoms
        .iter()
        .enumerate()
        .filter(|(_, a)| a.who == Who::Anyone && a.at_least == 1)
        .fold(0u64, |m, (i, _)| m | 1 << i);
    let everywhere = vec![true; regions];
    if restricted(ba, n, atom_regions, places, &everywhere).is_empty() {
        let needed = (n + 1..=regions)
            .find(|&k| !restricted(ba, k, atom_regions, places, &everywhere).is_empty());
        return match needed {
            Some(k) => {
                format!("the task needs at least {k} robots at one time and the team has {n}")
            }
            None => format!("no set of {n} occupied regions can satisfy the task"),
        };
    }
    // Regions some robot can reach, ignoring the other robots.
    let mut reach = vec![false; regions];
    for (i, robot) in mission.robots.iter().enumerate() {
        let class = mission.class_of(i);
        let mut seen = vec![false; regions];
        let mut stack = vec![robot.start.index()];
        seen[robot.start.index()] = true;
        while let Some(v) = stack.pop() {
            reach[v] = true;
            for &(w, _) in &class.adjacency[v] {
                if !seen[w.index()] {
                    seen[w.index()] = true;
                    stack.push(w.index());
                }
            }
        }
    }
    if restricted(ba, n, atom_regions, places, &reach).is_empty() {
        let mut names: Vec<&str> = Vec::new();
        for (i, rs) in atom_regions.iter().enumerate() {
            let used = ba
                .states
                .iter()
                .flat_map(|s| &s.edges)
                .any(|e| e.label.pos >> i & 1 == 1);
            if used && rs.iter().all(|&r| !reach[r]) {
                names.push(&ba.atoms[i]);
            }
        }
        return if names.is_empty() {
            "the task needs regions that no robot can reach from its start".into()
        } else {
            format!(
                "the task needs {} that no robot can reach from its start",
                names.join(", ")
            )
        };
    }
    // The start itself breaks the task: no edge of the initial state
    // reads its letter. Name the atoms that hold there and that every edge
    // forbids, with the robots that make them hold.
    let start = team.spec.start(mission);
    let letter = team.spec.letter_of(&start);
    let blocking = ba
        .state(ba.initial)
        .edges
        .iter()
        .fold(letter, |m, e| m & e.label.neg);
    if ba.targets(ba.initial, letter).is_empty() && blocking != 0 {
        let mut parts = Vec::new();
        for i in (0..ba.atoms.len()).filter(|&i| blocking >> i & 1 == 1) {
            let who: Vec<String> = mission
                .robots
                .iter()
                .filter(|r| atom_regions[i].contains(&r.start.index()))
                .map(|r| format!("{} starts in {}", r.name, env.regions[r.start.index()].name))
                .collect();
            parts.push(if who.is_empty() {
                format!("'{}'", ba.atoms[i])
            } else {
                format!("'{}' ({})", ba.atoms[i], who.join(", "))
            });
        }
        return format!(
            "the start already breaks the task: {} holds at the start, where the task forbids it",
            parts.join(" and ")
        );
    }
    let (quotient, _) = crate::model::team::layout_counts(team.spec);
    let product = quotient.saturating_mul(ba.states.len() as u128);
    if n > crate::MAX_TEAM {
        // Counting starts walks the explicit product, which holds at most
        // MAX_TEAM robots.
        return "no motion of the team from this start satisfies the task: the search tried every state it could reach".into();
    }
    if product > crate::exact::all_starts::MAX_COUNTED {
        return format!(
            "no motion of the team from this start satisfies the task: the search ran out of states to try (the team has {quotient} configurations, too many to count from how many of them the task could be satisfied)"
        );
    }
    let (good, total) = crate::exact::all_starts::count(team, ba);
    if good > 0 {
        return format!(
            "the task can be satisfied, but not from this start: it can be from {good} of the {total} configurations of the team (as sets of occupied regions)"
        );
    }
    "no motion of the team satisfies the task: the rules that robots never share a region nor swap across a border, or regions where staying is not allowed, rule it out".into()
}
