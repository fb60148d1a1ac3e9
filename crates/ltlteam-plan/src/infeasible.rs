//! Reasons for infeasibility, from the cheapest check to the dearest: the
//! task has no model at all; it needs more robots at one time than the
//! team has; it needs regions no robot can reach; it can be satisfied, but
//! not from this start.

use crate::team::Team;
use ltlteam_automata::{Buchi, Cube};
use ltlteam_env::Mission;

/// Whether some set of exactly `n` regions, drawn from `allowed`, makes the
/// cube true. `atom_regions[i]` lists the regions that make atom `i` true.
fn cube_realizable(c: Cube, n: usize, atom_regions: &[Vec<usize>], allowed: &[bool]) -> bool {
    let mut ok = allowed.to_vec();
    for (i, regions) in atom_regions.iter().enumerate() {
        if c.neg >> i & 1 == 1 {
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
fn restricted(ba: &Buchi, n: usize, atom_regions: &[Vec<usize>], allowed: &[bool]) -> Buchi {
    let mut b = ba.clone();
    for s in &mut b.states {
        s.edges
            .retain(|e| cube_realizable(e.label, n, atom_regions, allowed));
    }
    b
}

/// A sentence saying why no plan exists. `satisfying` is how many quotient
/// starts could satisfy the task, computed only if the cheaper checks pass.
pub fn explain(
    mission: &Mission,
    ba: &Buchi,
    atom_regions: &[Vec<usize>],
    team: &mut Team<'_>,
) -> String {
    let env = &mission.environment;
    let n = mission.robots.len();
    let regions = env.regions.len();
    if ba.is_empty() {
        return "the task is unsatisfiable: no sequence of configurations satisfies it".into();
    }
    let everywhere = vec![true; regions];
    if restricted(ba, n, atom_regions, &everywhere).is_empty() {
        let needed =
            (n + 1..=regions).find(|&k| !restricted(ba, k, atom_regions, &everywhere).is_empty());
        return match needed {
            Some(k) => {
                format!("the task needs at least {k} robots at one time and the team has {n}")
            }
            None => format!("no set of {n} occupied regions can satisfy the task"),
        };
    }
    // Regions some robot can reach, ignoring the other robots.
    let mut reach = vec![false; regions];
    let mut stack: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    for &s in &stack {
        reach[s] = true;
    }
    while let Some(v) = stack.pop() {
        for &(w, _) in &env.adjacency[v] {
            if !reach[w.index()] {
                reach[w.index()] = true;
                stack.push(w.index());
            }
        }
    }
    if restricted(ba, n, atom_regions, &reach).is_empty() {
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
    let product = crate::team::quotient_count(regions, n).saturating_mul(ba.states.len() as u128);
    if product > crate::all_starts::MAX_COUNTED {
        return format!(
            "no motion of the team from this start satisfies the task: the search ran out of states to try (the team has {} configurations, too many to count from how many of them the task could be satisfied)",
            crate::team::quotient_count(regions, n)
        );
    }
    let (good, total) = crate::all_starts::count(team, ba, regions, n);
    if good > 0 {
        return format!(
            "the task can be satisfied, but not from this start: it can be from {good} of the {total} configurations of the team (as sets of occupied regions)"
        );
    }
    "no motion of the team satisfies the task: the rules that robots never share a region nor swap across a border, or regions where staying is not allowed, rule it out".into()
}
