//! From how many start configurations can the task be satisfied? The whole
//! product over all quotient configurations is built, and a start counts
//! when one of its initial product states can reach an accepting cycle.

use crate::team::{Config, Team};
use ltlteam_automata::scc::{can_reach, tarjan};
use ltlteam_automata::Buchi;
use rustc_hash::FxHashMap;

fn combinations(regions: usize, n: usize) -> Vec<Config> {
    let mut out = Vec::new();
    let mut cur: Vec<u16> = (0..n as u16).collect();
    if n > regions {
        return out;
    }
    loop {
        out.push(Config::pack(&cur));
        // The rightmost position that can still grow.
        let mut i = n;
        while i > 0 && cur[i - 1] as usize == regions - n + i - 1 {
            i -= 1;
        }
        if i == 0 {
            return out;
        }
        cur[i - 1] += 1;
        for j in i..n {
            cur[j] = cur[j - 1] + 1;
        }
    }
}

/// The most product states (configurations times automaton states) that
/// [`count`] builds: the count needs the whole product over every start.
pub const MAX_COUNTED: u128 = 4_000_000;

/// (starts that satisfy the task, all starts), as sets of occupied regions.
/// Callers keep the product within [`MAX_COUNTED`].
pub fn count(team: &mut Team<'_>, ba: &Buchi, regions: usize, n: usize) -> (u64, u64) {
    let configs = combinations(regions, n);
    let states = ba.states.len() as u32;
    let mut index: FxHashMap<Config, u32> = FxHashMap::default();
    for (i, &c) in configs.iter().enumerate() {
        index.insert(c, i as u32);
    }
    let id = |c: u32, b: u32| c * states + b;
    let mut succ: Vec<Vec<u32>> = vec![Vec::new(); configs.len() * states as usize];
    let mut accepting = vec![false; succ.len()];
    for (ci, &c) in configs.iter().enumerate() {
        let nexts = team.successors(c);
        for b in 0..states {
            accepting[id(ci as u32, b) as usize] = ba.states[b as usize].accepting;
            let out = &mut succ[id(ci as u32, b) as usize];
            for &(c2, _) in nexts.iter() {
                let l = team.letter(c2);
                for e in &ba.states[b as usize].edges {
                    if e.label.matches(l) {
                        out.push(id(index[&c2], e.target.0));
                    }
                }
            }
        }
    }
    let all: Vec<u32> = (0..succ.len() as u32).collect();
    let sccs = tarjan(&succ, &all);
    let targets: Vec<bool> = (0..succ.len())
        .map(|v| accepting[v] && sccs.cyclic[sccs.component[v] as usize])
        .collect();
    let good = can_reach(&succ, &targets);
    let init = &ba.states[ba.initial.index()];
    let mut satisfied = 0;
    for (ci, &c) in configs.iter().enumerate() {
        let l = team.letter(c);
        if init
            .edges
            .iter()
            .any(|e| e.label.matches(l) && good[id(ci as u32, e.target.0) as usize])
        {
            satisfied += 1;
        }
    }
    (satisfied, configs.len() as u64)
}
