//! The verifier. It shares no code with the search: it replays a plan
//! against the environment, evaluates the task on the plan's lasso word with
//! the formula evaluator, and recomputes the costs from the edges.

use ltlteam_env::{Mission, COST_SCALE};
use ltlteam_ltl::{LassoWord, Store};
use std::fmt;

/// A plan to check: regions by name, robot order as in the mission.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanToCheck {
    /// Robot names, in order.
    pub robots: Vec<String>,
    /// Configurations before the cycle.
    pub prefix: Vec<Vec<String>>,
    /// The cycle.
    pub suffix: Vec<Vec<String>>,
    /// Traversals of the quotient cycle in the suffix.
    pub suffix_cycles: u64,
    /// Claimed costs, in thousandths: prefix, suffix, objective (in
    /// millionths), if the plan states them.
    pub claimed: Option<(u64, u64, u128)>,
}

/// What the verifier computed for a valid plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Verified {
    /// Prefix cost in thousandths.
    pub prefix_cost: u64,
    /// Suffix cost (per traversal of the quotient cycle) in thousandths.
    pub suffix_cost: u64,
    /// prefix + alpha × suffix, in millionths.
    pub objective: u128,
}

/// Why a plan is not valid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VerifyError(pub String);

impl fmt::Display for VerifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for VerifyError {}

fn fail<T>(msg: String) -> Result<T, VerifyError> {
    Err(VerifyError(msg))
}

/// Checks a plan against a mission.
pub fn verify(mission: &Mission, plan: &PlanToCheck) -> Result<Verified, VerifyError> {
    let env = &mission.environment;
    let names: Vec<&str> = mission.robots.iter().map(|r| r.name.as_str()).collect();
    if plan.robots.iter().map(String::as_str).collect::<Vec<_>>() != names {
        return fail(format!(
            "the plan's robots {:?} are not the mission's {:?}",
            plan.robots, names
        ));
    }
    if plan.suffix.is_empty() {
        return fail("the suffix is empty".into());
    }
    if plan.suffix_cycles == 0 {
        return fail("suffix_cycles must be at least 1".into());
    }
    // Resolve names.
    let mut configs: Vec<Vec<usize>> = Vec::new();
    for (k, c) in plan.prefix.iter().chain(&plan.suffix).enumerate() {
        if c.len() != names.len() {
            return fail(format!(
                "configuration {} lists {} regions for {} robots",
                k + 1,
                c.len(),
                names.len()
            ));
        }
        let mut ids = Vec::new();
        for r in c {
            match env.regions.iter().position(|x| &x.name == r) {
                Some(i) => ids.push(i),
                None => {
                    return fail(format!(
                        "configuration {} names an unknown region '{r}'",
                        k + 1
                    ))
                }
            }
        }
        for i in 0..ids.len() {
            for j in i + 1..ids.len() {
                if ids[i] == ids[j] {
                    return fail(format!(
                        "configuration {}: robots {} and {} are both in {}",
                        k + 1,
                        names[i],
                        names[j],
                        env.regions[ids[i]].name
                    ));
                }
            }
        }
        configs.push(ids);
    }
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    if configs[0] != starts {
        return fail("the first configuration is not the robots' start".into());
    }
    // Replay every step, the wrap from the last suffix configuration back to
    // the first included.
    let step_cost = |k: usize, a: &[usize], b: &[usize]| -> Result<u64, VerifyError> {
        let mut total = 0;
        for i in 0..a.len() {
            let (x, y) = (a[i], b[i]);
            if x == y {
                if !env.regions[x].stay {
                    return fail(format!(
                        "step {k}: robot {} stays in {}, which does not allow staying",
                        names[i], env.regions[x].name
                    ));
                }
                continue;
            }
            let edge = env.edges.iter().find(|&&(p, q, _)| {
                (p.index() == x && q.index() == y) || (p.index() == y && q.index() == x)
            });
            match edge {
                Some(&(_, _, c)) => total += c,
                None => {
                    return fail(format!(
                        "step {k}: robot {} moves from {} to {}, which are not adjacent",
                        names[i], env.regions[x].name, env.regions[y].name
                    ))
                }
            }
            for j in 0..a.len() {
                if j != i && a[j] == y && b[j] == x {
                    return fail(format!(
                        "step {k}: robots {} and {} swap regions",
                        names[i], names[j]
                    ));
                }
            }
        }
        Ok(total)
    };
    let p = plan.prefix.len();
    let mut prefix_cost = 0u64;
    let mut suffix_total = 0u64;
    let len = configs.len();
    for k in 0..len {
        let next = if k + 1 == len { p } else { k + 1 };
        let c = step_cost(k + 1, &configs[k], &configs[next])?;
        if k < p {
            prefix_cost += c;
        } else {
            suffix_total += c;
        }
    }
    if suffix_total % plan.suffix_cycles != 0 {
        return fail(format!(
            "the suffix cost {suffix_total} does not split into {} equal traversals",
            plan.suffix_cycles
        ));
    }
    let suffix_cost = suffix_total / plan.suffix_cycles;
    // The task, on the word of occupied regions.
    let mut store = Store::new();
    let f = ltlteam_ltl::parse_with(&mut store, &mission.task, mission.syntax)
        .map_err(|e| VerifyError(format!("the task does not parse: {e}")))?;
    let letter = |ids: &Vec<usize>, store: &mut Store| {
        let mut atoms = Vec::new();
        for &i in ids {
            atoms.push(store.atom_id(&env.regions[i].name));
            for g in &env.groups {
                if g.regions.iter().any(|r| r.index() == i) {
                    atoms.push(store.atom_id(&g.name));
                }
            }
        }
        atoms
    };
    let prefix_letters: Vec<_> = configs[..p].iter().map(|c| letter(c, &mut store)).collect();
    let cycle_letters: Vec<_> = configs[p..].iter().map(|c| letter(c, &mut store)).collect();
    let word = LassoWord::new(prefix_letters, cycle_letters);
    if !store.evaluate(f, &word) {
        return fail("the plan does not satisfy the task".into());
    }
    let objective = prefix_cost as u128 * COST_SCALE as u128
        + mission.objective.suffix_weight as u128 * suffix_cost as u128;
    if let Some((cp, cs, co)) = plan.claimed {
        if (cp, cs, co) != (prefix_cost, suffix_cost, objective) {
            return fail(format!(
                "the stated costs (prefix {cp}, suffix {cs}, objective {co}) differ from the replayed ones (prefix {prefix_cost}, suffix {suffix_cost}, objective {objective}), in thousandths"
            ));
        }
    }
    Ok(Verified {
        prefix_cost,
        suffix_cost,
        objective,
    })
}
