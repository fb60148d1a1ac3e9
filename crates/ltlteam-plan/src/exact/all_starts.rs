//! From how many start configurations can the task be satisfied? The whole
//! product over all quotient configurations is built, and a start counts
//! when one of its initial product states can reach an accepting cycle.

use crate::model::quotient::Team;
use crate::model::team::{Config, TeamSpec};
use ltlteam_automata::scc::{can_reach, tarjan};
use ltlteam_automata::Buchi;
use rustc_hash::FxHashMap;

/// Every canonical configuration: for each block in turn, a set of
/// regions its class may occupy and no earlier block holds.
fn configurations(spec: &TeamSpec<'_>) -> Vec<Config> {
    fn block(
        spec: &TeamSpec<'_>,
        bi: usize,
        k: usize,
        from: usize,
        cur: &mut Vec<u16>,
        used: &mut Vec<bool>,
        out: &mut Vec<Config>,
    ) {
        let blocks = &spec.layout.blocks;
        if bi == blocks.len() {
            out.push(Config::pack(cur));
            return;
        }
        let b = &blocks[bi];
        if k == b.robots.len() {
            block(spec, bi + 1, 0, 0, cur, used, out);
            return;
        }
        let class = &spec.classes[b.class.index()];
        for r in from..spec.env.regions.len() {
            if used[r] || !class.regions[r] {
                continue;
            }
            used[r] = true;
            cur.push(r as u16);
            block(spec, bi, k + 1, r + 1, cur, used, out);
            cur.pop();
            used[r] = false;
        }
    }
    let mut out = Vec::new();
    let mut used = vec![false; spec.env.regions.len()];
    block(spec, 0, 0, 0, &mut Vec::new(), &mut used, &mut out);
    out
}

/// The most product states (configurations times automaton states) that
/// [`count`] builds: the count needs the whole product over every start.
pub use crate::outcome::MAX_COUNTED;

/// (starts that satisfy the task, all starts), as quotient configurations
/// (sets of occupied regions per block of interchangeable robots). Callers
/// keep the product within [`MAX_COUNTED`].
pub fn count(team: &mut Team<'_, '_>, ba: &Buchi) -> (u64, u64) {
    let configs = configurations(team.spec);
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
            for &(c2, _, l) in nexts.iter() {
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
