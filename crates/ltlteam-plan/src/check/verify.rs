//! The verifier. It shares no code with the search: it replays a plan
//! against the environment and each robot's class, evaluates the task on
//! the plan's lasso word with the formula evaluator (every atom read from
//! its name and evaluated on the robots' identities), and recomputes the
//! costs from the edges.

use ltlteam_env::{Mission, Runs, COST_SCALE};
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
    /// For a revised plan, what the team did before it and what changed.
    pub revision: Option<RevisionToCheck>,
}

/// What came before a revised plan: the configurations the team went
/// through (the first the robots' start; the plan's first configuration
/// follows the last), and the changes, each from the step it was made at.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RevisionToCheck {
    /// Configurations 0 … H−1 of the team's run, regions by name, as runs
    /// (a cycle run many times over is one run).
    pub history: Runs<Vec<String>>,
    /// The changes, in the order they were made.
    pub changes: Vec<ChangeToCheck>,
}

/// A change to the mission, from configuration `at` of the team's run on
/// (counted from the start of the history).
#[derive(Clone, Debug, PartialEq)]
pub struct ChangeToCheck {
    /// The configuration it holds from.
    pub at: usize,
    /// What changed.
    pub kind: ChangeKind,
}

/// What a change of a revision says, by name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ChangeKind {
    /// Nobody may be in the region after configuration `at`.
    Block(String),
    /// Nobody may move between the two regions from `at` on.
    BlockEdge(String, String),
    /// The robot stays where it is at `at`, for good.
    Lose(String),
    /// The robot is in the region at `at`, wherever it was before.
    AtRegion(String, String),
    /// From `at` on the run satisfies this task (the earlier one no
    /// longer counts).
    Task(String),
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

/// `x / 10^digits` written exactly, without trailing zeros.
fn decimal(x: u128, digits: u32) -> String {
    let scale = 10u128.pow(digits);
    let (whole, frac) = (x / scale, x % scale);
    if frac == 0 {
        return whole.to_string();
    }
    let frac = format!("{frac:0width$}", width = digits as usize);
    format!("{whole}.{}", frac.trim_end_matches('0'))
}

fn too_dear() -> String {
    "the plan's costs pass 2^64 thousandths, more than exact arithmetic holds here; scale the mission's costs down".into()
}

/// What a revision's changes say, resolved against the mission: from
/// which configuration each holds.
struct Rules {
    /// `blocked[r]`: nobody is in `r` after this configuration.
    blocked: Vec<Option<usize>>,
    /// Passages closed from this configuration on.
    closed: Vec<(usize, usize, usize)>,
    /// `lost[i]`: robot `i` stays put from this configuration on.
    lost: Vec<Option<usize>>,
    /// Robots placed by hand: (configuration, robot, region).
    placed: Vec<(usize, usize, usize)>,
    /// The task's text and the configuration it counts from.
    task: Option<(usize, String)>,
}

fn rules(mission: &Mission, rev: &RevisionToCheck) -> Result<Rules, VerifyError> {
    let env = &mission.environment;
    let region = |name: &str| {
        env.regions
            .iter()
            .position(|x| x.name == name)
            .ok_or_else(|| VerifyError(format!("a change names an unknown region '{name}'")))
    };
    let robot = |name: &str| {
        mission
            .robots
            .iter()
            .position(|x| x.name == name)
            .ok_or_else(|| VerifyError(format!("a change names an unknown robot '{name}'")))
    };
    let h = rev.history.len();
    let mut r = Rules {
        blocked: vec![None; env.regions.len()],
        closed: Vec::new(),
        lost: vec![None; mission.robots.len()],
        placed: Vec::new(),
        task: None,
    };
    let earliest =
        |slot: &mut Option<usize>, at: usize| *slot = Some(slot.map_or(at, |s| s.min(at)));
    for c in &rev.changes {
        if c.at > h {
            return fail(format!(
                "a change is dated configuration {}, after the history's {h} configurations",
                c.at
            ));
        }
        match &c.kind {
            ChangeKind::Block(q) => earliest(&mut r.blocked[region(q)?], c.at),
            ChangeKind::BlockEdge(a, b) => {
                let (x, y) = (region(a)?, region(b)?);
                r.closed.push((x.min(y), x.max(y), c.at));
            }
            ChangeKind::Lose(who) => earliest(&mut r.lost[robot(who)?], c.at),
            ChangeKind::AtRegion(who, q) => {
                // The last placement of a robot at a configuration counts.
                let i = robot(who)?;
                r.placed.retain(|&(at, j, _)| (at, j) != (c.at, i));
                r.placed.push((c.at, i, region(q)?));
            }
            ChangeKind::Task(t) => {
                if r.task.as_ref().is_none_or(|(at, _)| *at <= c.at) {
                    r.task = Some((c.at, t.clone()));
                }
            }
        }
    }
    Ok(r)
}

/// Checks a plan against a mission: for a revised plan, the history and
/// the plan together, each step under the changes made by then, the task
/// (or the last task given) on the word from where it counts.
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
    let none = RevisionToCheck::default();
    let rev = plan.revision.as_ref().unwrap_or(&none);
    let h = rev.history.len();
    let rules = rules(mission, rev)?;
    // Configurations are numbered from the plan's first; the history's
    // have names of their own.
    let label = |g: usize| {
        if g < h {
            format!("history configuration {g}")
        } else {
            format!("configuration {}", g - h)
        }
    };
    let step_label = |g: usize| {
        if g < h {
            format!("history step {g}")
        } else {
            format!("step {}", g - h)
        }
    };
    // Resolve names: each configuration of a run once, named by where it
    // first stands.
    let run = Timeline::new(mission, &names, rev, plan, &label)?;
    let placed = |g: usize, i: usize| rules.placed.iter().find(|&&(at, j, _)| at == g && j == i);
    for &(at, i, r) in &rules.placed {
        if run.at(at)[i] != r {
            return fail(format!(
                "{}: robot {} is in {}, not in {} where a change placed it",
                label(at),
                names[i],
                env.regions[run.at(at)[i]].name,
                env.regions[r].name
            ));
        }
    }
    let starts: Vec<usize> = mission.robots.iter().map(|r| r.start.index()).collect();
    if (0..starts.len()).any(|i| run.at(0)[i] != starts[i] && placed(0, i).is_none()) {
        return fail(if h == 0 {
            "the first configuration is not the robots' start".into()
        } else {
            "the history's first configuration is not the robots' start".into()
        });
    }
    let p = h + plan.prefix.len();
    check_places(mission, &names, &rules, &run, p, &label)?;
    // Replay every step, the wrap from the last suffix configuration back to
    // the first included; a step of the history repeated many times over
    // is replayed where the changes' dates could make a difference.
    let replay = Replay {
        mission,
        names: &names,
        rules: &rules,
        costs: Costs::new(mission),
        label: &label,
        step_label: &step_label,
    };
    let len = run.len();
    for g in run.history_steps(&rules) {
        replay.step(g, run.at(g), run.at(g + 1), false)?;
    }
    let mut prefix_cost = 0u64;
    let mut suffix_total = 0u64;
    for g in h..len {
        let wrap = g + 1 == len;
        let next = if wrap { p } else { g + 1 };
        let c = replay.step(g, run.at(g), run.at(next), wrap)?;
        let sum = if g < p {
            &mut prefix_cost
        } else {
            &mut suffix_total
        };
        *sum = sum.checked_add(c).ok_or_else(|| VerifyError(too_dear()))?;
    }
    if suffix_total % plan.suffix_cycles != 0 {
        return fail(format!(
            "the suffix cost {suffix_total} does not split into {} equal traversals",
            plan.suffix_cycles
        ));
    }
    let suffix_cost = suffix_total / plan.suffix_cycles;
    // The task, on the word of occupied regions from where it counts.
    check_task(mission, &rules, &run, p, &label)?;
    let objective = prefix_cost as u128 * COST_SCALE as u128
        + mission.objective.suffix_weight as u128 * suffix_cost as u128;
    if let Some((cp, cs, co)) = plan.claimed {
        if (cp, cs, co) != (prefix_cost, suffix_cost, objective) {
            return fail(format!(
                "the stated costs (prefix {}, suffix {}, objective {}) differ from the replayed ones (prefix {}, suffix {}, objective {})",
                decimal(cp as u128, 3),
                decimal(cs as u128, 3),
                decimal(co, 6),
                decimal(prefix_cost as u128, 3),
                decimal(suffix_cost as u128, 3),
                decimal(objective, 6)
            ));
        }
    }
    Ok(Verified {
        prefix_cost,
        suffix_cost,
        objective,
    })
}

/// Checks the paper's cut (`lasso: accepting`) on the automaton `ba` the
/// plan was made for: some run of `ba` on the plan's word is in an
/// accepting state at the cycle's first configuration, and one traversal
/// of the cycle can bring it back to that state. A run's state at a
/// configuration is the one reached by reading that configuration's letter
/// (the product's convention: the start's letter is read from the initial
/// state). Letters are evaluated here, on the robots' identities; the
/// automaton's atoms are names as the task writes them, or conjunctions
/// `(a ∧ b)` of such names. The rest of the plan is [`verify`]'s to check.
pub fn verify_cut(
    mission: &Mission,
    plan: &PlanToCheck,
    ba: &ltlteam_automata::Buchi,
) -> Result<(), VerifyError> {
    let env = &mission.environment;
    let index = |name: &str| {
        env.regions
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| {
                VerifyError(format!(
                    "the plan names a region '{name}' the mission has not"
                ))
            })
    };
    let configs = |cs: &[Vec<String>]| -> Result<Vec<Vec<usize>>, VerifyError> {
        cs.iter()
            .map(|c| c.iter().map(|r| index(r)).collect())
            .collect()
    };
    let prefix = configs(&plan.prefix)?;
    let suffix = configs(&plan.suffix)?;
    if suffix.is_empty() || plan.suffix_cycles == 0 || suffix.len() as u64 % plan.suffix_cycles != 0
    {
        return fail("the suffix does not split into its traversals".into());
    }
    let traversal = suffix.len() / plan.suffix_cycles as usize;
    if ba.atoms.len() > 64 {
        return fail(format!(
            "the automaton has {} atoms, more than 64",
            ba.atoms.len()
        ));
    }
    // Each atom of the automaton as the verifier's own tests: all of them
    // for a conjunction.
    let mut tests: Vec<Vec<AtomTest>> = Vec::new();
    for name in &ba.atoms {
        let parts: Vec<&str> = match name.strip_prefix('(').and_then(|x| x.strip_suffix(')')) {
            Some(inner) if inner.contains(" ∧ ") => inner.split(" ∧ ").collect(),
            _ => vec![name.as_str()],
        };
        let part_tests = parts
            .iter()
            .map(|p| {
                atom_test(mission, p).ok_or_else(|| {
                    VerifyError(format!("the automaton's atom '{p}' means nothing here"))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        tests.push(part_tests);
    }
    let mut occupancy = vec![0u32; env.regions.len()];
    let mut letter = |ids: &[usize]| -> u64 {
        for &r in ids {
            occupancy[r] += 1;
        }
        let l = tests
            .iter()
            .enumerate()
            .filter(|(_, t)| t.iter().all(|t| t.holds(ids, &occupancy)))
            .fold(0u64, |l, (k, _)| l | 1 << k);
        for &r in ids {
            occupancy[r] = 0;
        }
        l
    };
    let states = ba.states.len();
    let step = |from: &[bool], l: u64| -> Vec<bool> {
        let mut to = vec![false; states];
        for (q, _) in from.iter().enumerate().filter(|(_, &on)| on) {
            for e in &ba.states[q].edges {
                if l & e.label.pos == e.label.pos && l & e.label.neg == 0 {
                    to[e.target.index()] = true;
                }
            }
        }
        to
    };
    // The states a run can be in at the cycle's first configuration.
    let mut at = vec![false; states];
    at[ba.initial.index()] = true;
    for c in prefix.iter().chain(std::iter::once(&suffix[0])) {
        at = step(&at, letter(c));
    }
    // One traversal's letters after its first, then the next traversal's
    // first (the same letter: the cycle returns to its first configuration
    // up to interchangeable robots, whose letters are the same).
    let round: Vec<u64> = suffix[1..traversal]
        .iter()
        .chain(std::iter::once(&suffix[traversal % suffix.len()]))
        .map(|c| letter(c))
        .collect();
    let closes = |q: usize| {
        let mut set = vec![false; states];
        set[q] = true;
        for &l in &round {
            set = step(&set, l);
        }
        set[q]
    };
    if (0..states).any(|q| at[q] && ba.states[q].accepting && closes(q)) {
        return Ok(());
    }
    fail(if (0..states).any(|q| at[q] && ba.states[q].accepting) {
        "the plan breaks the cut of `lasso: accepting`: no run of the automaton that is accepting at the cycle's first configuration comes back to its state after one traversal".into()
    } else {
        "the plan breaks the cut of `lasso: accepting`: no run of the automaton is in an accepting state at the cycle's first configuration".into()
    })
}

/// Every robot in a region of its class, none in a region blocked by then
/// (a configuration of the cycle, from `cycle_from`, comes again after
/// every change). A configuration repeated is checked at its last
/// position, the latest against a block; a failure is named at the first
/// position it fails at.
fn check_places(
    mission: &Mission,
    names: &[&str],
    rules: &Rules,
    run: &Timeline,
    cycle_from: usize,
    label: &dyn Fn(usize) -> String,
) -> Result<(), VerifyError> {
    let env = &mission.environment;
    let class_of: Vec<&ltlteam_env::Class> = mission
        .robots
        .iter()
        .map(|r| &mission.classes[r.class.index()])
        .collect();
    for (block, &start) in run.order.runs().iter().zip(run.order.starts()) {
        let n = block.items.len();
        for (j, &c) in block.items.iter().enumerate() {
            let first = start + j;
            let last = first + (block.times - 1) * n;
            for (i, &r) in run.configs[c].iter().enumerate() {
                if !class_of[i].regions[r] {
                    return fail(format!(
                        "{}: robot {} is in {}, where robots of the class '{}' may not be",
                        label(first),
                        names[i],
                        env.regions[r].name,
                        class_of[i].name
                    ));
                }
                // A configuration of the cycle comes again later, after any
                // change.
                let again = first >= cycle_from;
                if let Some(at) = rules.blocked[r].filter(|&at| last > at || again) {
                    let g = if again || first > at {
                        first
                    } else {
                        first + ((at - first) / n + 1) * n
                    };
                    return fail(format!(
                        "{}: robot {} is in {}, blocked from {} on",
                        label(g),
                        names[i],
                        env.regions[r].name,
                        label(at)
                    ));
                }
            }
        }
    }
    Ok(())
}

/// What each move costs: each border's cost by its two regions (the first
/// listing counts), the workspace's and each class's own, times the
/// robot's class factor.
struct Costs<'a> {
    mission: &'a Mission,
    env_borders: rustc_hash::FxHashMap<(usize, usize), u64>,
    class_borders: Vec<rustc_hash::FxHashMap<(usize, usize), u64>>,
}

impl<'a> Costs<'a> {
    fn new(mission: &'a Mission) -> Costs<'a> {
        let borders = |edges: &[(ltlteam_env::RegionId, ltlteam_env::RegionId, u64)]| {
            let mut m: rustc_hash::FxHashMap<(usize, usize), u64> =
                rustc_hash::FxHashMap::default();
            for &(p, q, c) in edges {
                let (p, q) = (p.index(), q.index());
                m.entry((p.min(q), p.max(q))).or_insert(c);
            }
            m
        };
        Costs {
            mission,
            env_borders: borders(&mission.environment.edges),
            class_borders: mission.classes.iter().map(|c| borders(&c.edges)).collect(),
        }
    }

    /// Robot `i`'s move from `x` to `y`, if they are adjacent.
    fn edge(&self, i: usize, x: usize, y: usize) -> Option<u64> {
        let mission = self.mission;
        let class = &mission.classes[mission.robots[i].class.index()];
        let key = (x.min(y), x.max(y));
        let raw = self.class_borders[mission.robots[i].class.index()]
            .get(&key)
            .or_else(|| self.env_borders.get(&key))
            .copied()?;
        // The class's factor, both in thousandths, rounded halves up; a
        // move too dear for 64 bits counts as the largest cost, which no
        // sum below passes unnoticed.
        Some(
            u64::try_from((raw as u128 * class.cost_factor as u128 + 500) / 1000)
                .unwrap_or(u64::MAX),
        )
    }
}

/// The replay of a plan's steps.
struct Replay<'a> {
    mission: &'a Mission,
    names: &'a [&'a str],
    rules: &'a Rules,
    costs: Costs<'a>,
    label: &'a dyn Fn(usize) -> String,
    step_label: &'a dyn Fn(usize) -> String,
}

impl Replay<'_> {
    /// The step from configuration `g`, `a`, to the next, `b` (`wrap`:
    /// the cycle's closing step, back to its first): its cost, or what
    /// breaks a rule.
    fn step(&self, g: usize, a: &[usize], b: &[usize], wrap: bool) -> Result<u64, VerifyError> {
        let (env, names, rules) = (&self.mission.environment, self.names, self.rules);
        let (label, placed) = (self.label, |g: usize, i: usize| {
            rules.placed.iter().find(|&&(at, j, _)| at == g && j == i)
        });
        let next = g + 1;
        let k = (self.step_label)(g);
        let mut total = 0;
        // Who was where before the step.
        let before: rustc_hash::FxHashMap<usize, usize> =
            a.iter().enumerate().map(|(i, &r)| (r, i)).collect();
        for i in 0..a.len() {
            let (x, y) = (a[i], b[i]);
            if !wrap && placed(next, i).is_some() {
                // Put there by hand: how it got there is not the plan's.
                continue;
            }
            if let Some(at) = rules.lost[i].filter(|&at| g >= at) {
                if x != y {
                    return fail(format!(
                        "{k}: robot {} moves from {} to {}, but it is lost from {} on",
                        names[i],
                        env.regions[x].name,
                        env.regions[y].name,
                        label(at)
                    ));
                }
                continue;
            }
            if x == y {
                if !env.regions[x].stay {
                    return fail(format!(
                        "{k}: robot {} stays in {}, which does not allow staying",
                        names[i], env.regions[x].name
                    ));
                }
                continue;
            }
            match self.costs.edge(i, x, y) {
                Some(c) => {
                    total = match u64::checked_add(total, c) {
                        Some(t) => t,
                        None => return fail(too_dear()),
                    }
                }
                None => {
                    return fail(format!(
                        "{k}: robot {} moves from {} to {}, which are not adjacent",
                        names[i], env.regions[x].name, env.regions[y].name
                    ))
                }
            }
            if let Some(&(_, _, at)) = rules
                .closed
                .iter()
                .find(|&&(p, q, at)| (p, q) == (x.min(y), x.max(y)) && g >= at)
            {
                return fail(format!(
                    "{k}: robot {} moves from {} to {}, a passage closed from {} on",
                    names[i],
                    env.regions[x].name,
                    env.regions[y].name,
                    label(at)
                ));
            }
            if x != y {
                if let Some(&j) = before.get(&y) {
                    if j != i && b[j] == x {
                        return fail(format!(
                            "{k}: robots {} and {} swap regions",
                            names[i], names[j]
                        ));
                    }
                }
            }
        }
        Ok(total)
    }
}

/// A configuration by region index, checked: one region for each robot,
/// every region known, no region held twice.
fn resolve(
    mission: &Mission,
    names: &[&str],
    c: &[String],
    k: &str,
) -> Result<Vec<usize>, VerifyError> {
    let env = &mission.environment;
    if c.len() != names.len() {
        return fail(format!(
            "{k} lists {} regions for {} robots",
            c.len(),
            names.len()
        ));
    }
    let mut ids = Vec::with_capacity(c.len());
    for r in c {
        match env.region(r) {
            Some(i) => ids.push(i.index()),
            None => return fail(format!("{k} names an unknown region '{r}'")),
        }
    }
    let mut holder: rustc_hash::FxHashMap<usize, usize> = Default::default();
    for (j, &r) in ids.iter().enumerate() {
        if let Some(i) = holder.insert(r, j) {
            return fail(format!(
                "{k}: robots {} and {} are both in {}",
                names[i], names[j], env.regions[r].name
            ));
        }
    }
    Ok(ids)
}

/// The whole run checked: the history's runs, then the plan's prefix and
/// cycle; each configuration written is resolved once.
struct Timeline {
    /// The configurations as written, by region index.
    configs: Vec<Vec<usize>>,
    /// The run's positions as indices into `configs`: the history's runs,
    /// the prefix once, the cycle once.
    order: Runs<usize>,
    /// The history's length.
    h: usize,
}

impl Timeline {
    fn new(
        mission: &Mission,
        names: &[&str],
        rev: &RevisionToCheck,
        plan: &PlanToCheck,
        label: &dyn Fn(usize) -> String,
    ) -> Result<Timeline, VerifyError> {
        let h = rev.history.len();
        let mut t = Timeline {
            configs: Vec::new(),
            order: Runs::new(),
            h,
        };
        let too_long = |_| VerifyError("the run is longer than positions can count".into());
        let add = |t: &mut Timeline, cs: &[Vec<String>], start: usize, times: usize| {
            let first = t.configs.len();
            for (j, c) in cs.iter().enumerate() {
                t.configs
                    .push(resolve(mission, names, c, &label(start + j))?);
            }
            t.order
                .push_run((first..t.configs.len()).collect(), times)
                .map_err(too_long)
        };
        for (r, &start) in rev.history.runs().iter().zip(rev.history.starts()) {
            add(&mut t, &r.items, start, r.times)?;
        }
        add(&mut t, &plan.prefix, h, 1)?;
        add(&mut t, &plan.suffix, h + plan.prefix.len(), 1)?;
        Ok(t)
    }

    fn len(&self) -> usize {
        self.order.len()
    }

    /// The configuration at position `g`.
    fn at(&self, g: usize) -> &[usize] {
        &self.configs[*self.order.get(g).expect("a position of the run")]
    }

    /// The steps of the history to replay, in order: every step of a
    /// block read a few times; of a block repeated more, its first two
    /// and last two repetitions and those around each change's date (the
    /// rules of a step change only at the dates, so every stretch of
    /// repetitions between two is replayed at its ends).
    fn history_steps(&self, rules: &Rules) -> Vec<usize> {
        let mut dates: Vec<usize> = rules.blocked.iter().flatten().copied().collect();
        dates.extend(rules.lost.iter().flatten());
        dates.extend(rules.closed.iter().map(|c| c.2));
        dates.extend(rules.placed.iter().map(|p| p.0));
        dates.extend(rules.task.iter().map(|t| t.0));
        let mut out = Vec::new();
        for (block, &start) in self.order.runs().iter().zip(self.order.starts()) {
            if start >= self.h {
                break;
            }
            let (n, t) = (block.items.len(), block.times);
            let mut reps: Vec<usize> = if t <= 4 {
                (0..t).collect()
            } else {
                vec![0, 1, t - 2, t - 1]
            };
            if t > 4 {
                for &d in &dates {
                    for near in [d.saturating_sub(1), d, d + 1] {
                        if near >= start && near < start + n * t {
                            let r = (near - start) / n;
                            reps.extend([r.saturating_sub(1), r, (r + 1).min(t - 1)]);
                        }
                    }
                }
            }
            reps.sort_unstable();
            reps.dedup();
            out.extend(
                reps.iter()
                    .flat_map(|r| (0..n).map(move |j| start + r * n + j)),
            );
        }
        out
    }
}

/// The task in force (the mission's, or one given by a change from the
/// configuration it names on), evaluated on the word of the configurations
/// `configs` from where it counts, the cycle from `p`.
fn check_task(
    mission: &Mission,
    rules: &Rules,
    run: &Timeline,
    p: usize,
    label: &dyn Fn(usize) -> String,
) -> Result<(), VerifyError> {
    let mut store = Store::new();
    let (from, f) = match &rules.task {
        None => (
            0,
            mission
                .parse_task(&mut store)
                .map_err(|e| VerifyError(format!("the task does not parse: {e}")))?,
        ),
        Some((at, text)) => (
            *at,
            mission.parse_formula(&mut store, text).map_err(|e| {
                VerifyError(format!(
                    "the task given at {} does not parse: {e}",
                    label(*at)
                ))
            })?,
        ),
    };
    let mut holds: Vec<(ltlteam_ltl::AtomId, AtomTest)> = Vec::new();
    for a in store.atoms_of(f) {
        let name = store.atom_name(a).to_owned();
        let test = atom_test(mission, &name)
            .ok_or_else(|| VerifyError(format!("the task's atom '{name}' means nothing here")))?;
        holds.push((a, test));
    }
    // Robots per region, for the configuration being read.
    let mut occupancy = vec![0u32; mission.environment.regions.len()];
    let mut letter = |ids: &[usize]| {
        for &r in ids {
            occupancy[r] += 1;
        }
        let l = holds
            .iter()
            .filter(|(_, t)| t.holds(ids, &occupancy))
            .map(|(a, _)| *a)
            .collect::<Vec<_>>();
        for &r in ids {
            occupancy[r] = 0;
        }
        l
    };
    // Each configuration's letter once; a block of the history repeated
    // many times is read as often as matters to the task.
    let letters: Vec<ltlteam_ltl::Letter> = run.configs.iter().map(|c| letter(c)).collect();
    let most = store.repeats_that_matter(f);
    let head = run.order.slice(from, p);
    let read = head.capped(most);
    let prefix_letters: Vec<_> = read.iter().map(|&c| letters[c].clone()).collect();
    let cycle_letters: Vec<_> = run
        .order
        .slice(p, run.len())
        .iter()
        .map(|&c| letters[c].clone())
        .collect();
    let word = LassoWord::new(prefix_letters, cycle_letters);
    if let Some(mut v) = store.explain(f, &word) {
        // The position the word's stands for, counted from `from`.
        v.position = if v.position < read.len() {
            head.uncapped(most, v.position)
        } else {
            p - from + (v.position - read.len())
        };
        let run = Run {
            run,
            from,
            p,
            label,
        };
        return fail(explain(mission, &store, f, &v, run));
    }
    Ok(())
}

/// The run a task was evaluated on: its configurations, where the task
/// counts from, where the cycle starts, and how configurations are named.
#[derive(Clone, Copy)]
struct Run<'a> {
    run: &'a Timeline,
    from: usize,
    p: usize,
    label: &'a dyn Fn(usize) -> String,
}

/// The verifier's account of a task violation: where, which subformula,
/// and the conjunct of the task it belongs to.
fn explain(
    mission: &Mission,
    store: &Store,
    f: ltlteam_ltl::FormulaId,
    v: &ltlteam_ltl::Violation,
    run: Run<'_>,
) -> String {
    let Run {
        run,
        from,
        p,
        label,
    } = run;
    let env = &mission.environment;
    let show = |g| format!("`{}`", store.to_spot(g));
    let at = |k: usize| {
        let k = from + k;
        let who: Vec<String> = run
            .at(k)
            .iter()
            .zip(&mission.robots)
            .map(|(&r, robot)| format!("{} in {}", robot.name, env.regions[r].name))
            .collect();
        format!("{} ({})", label(k), who.join(", "))
    };
    // The conjunct of the task that fails (the task itself when it is no
    // conjunction).
    let part = match (store.node(f), v.within.get(1)) {
        (ltlteam_ltl::Node::And(_), Some(&g)) => g,
        (ltlteam_ltl::Node::And(_), None) => v.formula,
        _ => f,
    };
    let of_task = if part == f {
        "the task".to_owned()
    } else {
        format!("the task's part {}", show(part))
    };
    let k = v.position;
    let what = match (store.node(v.formula), v.holds) {
        (ltlteam_ltl::Node::Finally(a), false) if from + k >= p => format!(
            "the cycle ({} to {}) never satisfies {}, which {of_task} needs",
            label(p).replacen("configuration", "configurations", 1),
            label(run.len() - 1).replace("configuration ", ""),
            show(*a)
        ),
        (ltlteam_ltl::Node::Finally(a), false) => format!(
            "from {} on, {} never holds, which {of_task} needs",
            at(k),
            show(*a)
        ),
        (_, true) => format!(
            "at {}, {} holds, which {of_task} forbids",
            at(k),
            show(v.formula)
        ),
        (_, false) => format!(
            "at {}, {} does not hold, which {of_task} needs",
            at(k),
            show(v.formula)
        ),
    };
    format!("the plan breaks the task: {what}")
}

/// Whether an atom holds, given the robots' regions (robot order).
/// An atom as a test on a configuration: at least `at_least` of the
/// robots that count stand in its regions.
struct AtomTest {
    /// The robots that count (by index), or `None` for every robot.
    members: Option<Vec<usize>>,
    /// The atom's regions, as a list and as a mask.
    places: Vec<usize>,
    inside: Vec<bool>,
    at_least: usize,
}

impl AtomTest {
    /// Whether it holds where the robots are (`regions`, robot order), with
    /// `occupancy[r]` the number of robots in region `r`.
    fn holds(&self, regions: &[usize], occupancy: &[u32]) -> bool {
        match &self.members {
            None => {
                let mut here = 0usize;
                for &r in &self.places {
                    here += occupancy[r] as usize;
                    if here >= self.at_least {
                        return true;
                    }
                }
                false
            }
            Some(m) => m.iter().filter(|&&i| self.inside[regions[i]]).count() >= self.at_least,
        }
    }
}

/// The atom `name` as a test on the robots' regions (robot order): `q`,
/// `R@q`, `C@q`, `q>=n`, `C@q>=n`, with `q` a region or a group. `None`
/// when it names nothing of the mission.
fn atom_test(mission: &Mission, name: &str) -> Option<AtomTest> {
    let env = &mission.environment;
    let (head, at_least) = match name.split_once(">=") {
        Some((h, n)) => (h, n.parse::<usize>().ok().filter(|&n| n > 0)?),
        None => (name, 1),
    };
    let (who, place) = match head.split_once('@') {
        Some((w, p)) => (Some(w), p),
        None => (None, head),
    };
    let mut inside = vec![false; env.regions.len()];
    if let Some(i) = env.regions.iter().position(|r| r.name == place) {
        inside[i] = true;
    } else {
        let g = env.groups.iter().find(|g| g.name == place)?;
        for r in &g.regions {
            inside[r.index()] = true;
        }
    }
    // Which robots count, by identity.
    let members: Option<Vec<usize>> = match who {
        None => None,
        Some(w) => {
            let robots = mission.robots.iter().enumerate();
            if mission.robots.iter().any(|r| r.name == w) {
                if at_least != 1 {
                    return None;
                }
                Some(
                    robots
                        .filter(|(_, r)| r.name == w)
                        .map(|(i, _)| i)
                        .collect(),
                )
            } else {
                let c = mission.classes.iter().position(|c| c.name == w)?;
                Some(
                    robots
                        .filter(|(_, r)| r.class.index() == c)
                        .map(|(i, _)| i)
                        .collect(),
                )
            }
        }
    };
    let places = (0..inside.len()).filter(|&r| inside[r]).collect();
    Some(AtomTest {
        members,
        places,
        inside,
        at_least,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Robots R1 at a and R2 at f on the path a–f; the task visits c and d
    /// again and again.
    fn mission() -> Mission {
        crate::testing::six("G F c & G F d")
    }

    fn plan(prefix: &[[&str; 2]], suffix: &[[&str; 2]]) -> PlanToCheck {
        let names = |cs: &[[&str; 2]]| -> Vec<Vec<String>> {
            cs.iter()
                .map(|c| c.iter().map(|r| r.to_string()).collect())
                .collect()
        };
        PlanToCheck {
            robots: vec!["R1".into(), "R2".into()],
            prefix: names(prefix),
            suffix: names(suffix),
            suffix_cycles: 1,
            claimed: None,
            revision: None,
        }
    }

    fn refused(p: &PlanToCheck) -> String {
        verify(&mission(), p).expect_err("refused").0
    }

    #[test]
    fn a_plan_that_holds_is_replayed_with_its_costs() {
        let mut p = plan(&[["a", "f"], ["b", "e"]], &[["c", "d"]]);
        let v = verify(&mission(), &p).expect("valid");
        // Two moves each to c and d; the cycle stays.
        assert_eq!((v.prefix_cost, v.suffix_cost), (4000, 0));
        assert_eq!(v.objective, 4_000_000);
        p.claimed = Some((4000, 0, 4_000_000));
        assert!(verify(&mission(), &p).is_ok());
        p.claimed = Some((3000, 0, 3_000_000));
        assert!(verify(&mission(), &p)
            .unwrap_err()
            .0
            .contains("differ from the replayed"));
    }

    #[test]
    fn each_rule_broken_is_named() {
        // The start.
        let e = refused(&plan(&[["b", "f"]], &[["c", "d"]]));
        assert!(e.contains("not the robots' start"), "{e}");
        // A move between regions that are not adjacent.
        let e = refused(&plan(&[["a", "f"]], &[["c", "d"]]));
        assert!(e.contains("not adjacent"), "{e}");
        // Two robots in one region.
        let e = refused(&plan(
            &[["a", "f"], ["b", "e"], ["c", "d"], ["c", "c"]],
            &[["c", "d"]],
        ));
        assert!(e.contains("both in c"), "{e}");
        // A swap across a border.
        let e = refused(&plan(
            &[["a", "f"], ["b", "e"], ["c", "d"], ["d", "c"]],
            &[["d", "c"]],
        ));
        assert!(e.contains("swap"), "{e}");
        // An unknown region, and the wrong number of robots.
        let e = refused(&plan(&[["a", "g"]], &[["c", "d"]]));
        assert!(e.contains("unknown region 'g'"), "{e}");
        let mut p = plan(&[["a", "f"]], &[["b", "e"]]);
        p.prefix[0].pop();
        assert!(refused(&p).contains("lists 1 regions for 2 robots"));
        // The task: d is never visited again once the cycle starts.
        let e = refused(&plan(&[["a", "f"], ["b", "e"]], &[["c", "e"]]));
        assert!(e.contains("G F d") || e.contains("d"), "{e}");
    }

    /// The plan after a history of `reps` rounds of the cycle (c e) (b d)
    /// from the start, the history written as runs or configuration by
    /// configuration, and a task given by a change at `task_at`.
    fn after_history(reps: usize, runs: bool, task: Option<(usize, &str)>) -> PlanToCheck {
        let c = |x: &str, y: &str| vec![x.to_string(), y.to_string()];
        let start = vec![c("a", "f"), c("b", "e")];
        let cycle = vec![c("c", "e"), c("b", "d")];
        let mut history = ltlteam_env::Runs::of(start.clone());
        if runs {
            history.push_run(cycle.clone(), reps).unwrap();
        } else {
            for _ in 0..reps {
                for x in &cycle {
                    history.push(x.clone()).unwrap();
                }
            }
        }
        let mut p = plan(&[], &[["c", "e"], ["b", "d"]]);
        p.revision = Some(RevisionToCheck {
            history,
            changes: task
                .map(|(at, t)| ChangeToCheck {
                    at,
                    kind: ChangeKind::Task(t.into()),
                })
                .into_iter()
                .collect(),
        });
        p
    }

    #[test]
    fn a_history_as_runs_is_checked_as_if_written_out() {
        // Tasks that hold and fail at the start, inside the repetitions
        // and after them, from the start and from inside a repetition.
        let tasks = [
            "G F c & G F d",
            "G !c",
            "G (c -> X b)",
            "G (c -> X !b)",
            "F G (c | b)",
            "G F a",
            "X X X X c",
            "(c | b | a) U d",
            "!d U (d & X X X a)",
            "G (d -> X X d)",
        ];
        for reps in [1, 2, 5, 40] {
            for from in [0, 1, 2, 3, 7, 2 + 2 * reps] {
                for t in tasks {
                    let compact = verify(&mission(), &after_history(reps, true, Some((from, t))));
                    let written = verify(&mission(), &after_history(reps, false, Some((from, t))));
                    assert_eq!(compact, written, "{t} from {from} after {reps} rounds");
                }
            }
        }
        assert!(verify(&mission(), &after_history(40, true, None)).is_ok());
    }

    #[test]
    fn a_change_inside_a_repeated_block_is_held_from_its_configuration() {
        // Blocking c from configuration 31 (inside the rounds): R1 is in c
        // again at 32, named there in both forms.
        for reps in [20, 1000] {
            let refused: Vec<String> = [true, false]
                .map(|runs| {
                    let mut p = after_history(reps, runs, None);
                    p.revision.as_mut().unwrap().changes = vec![ChangeToCheck {
                        at: 31,
                        kind: ChangeKind::Block("c".into()),
                    }];
                    verify(&mission(), &p).unwrap_err().0
                })
                .into();
            assert_eq!(refused[0], refused[1]);
            assert!(
                refused[0].starts_with("history configuration 32: robot R1 is in c, blocked"),
                "{}",
                refused[0]
            );
        }
        // A robot lost at 31 moves at 31 in the history.
        let mut p = after_history(1000, true, None);
        p.revision.as_mut().unwrap().changes = vec![ChangeToCheck {
            at: 31,
            kind: ChangeKind::Lose("R2".into()),
        }];
        let e = verify(&mission(), &p).unwrap_err().0;
        assert!(e.starts_with("history step 31: robot R2 moves"), "{e}");
    }

    #[test]
    fn a_million_rounds_are_checked_in_the_space_of_one() {
        let p = after_history(1_000_000, true, Some((1_000_001, "G !a")));
        assert_eq!(p.revision.as_ref().unwrap().history.len(), 2_000_002);
        assert!(verify(&mission(), &p).is_ok());
        let p = after_history(1_000_000, true, Some((5, "G !(b & X c & X X b & X X X c)")));
        let e = verify(&mission(), &p).unwrap_err().0;
        assert!(e.contains("history configuration 5"), "{e}");
    }

    /// `G F c` as a hand-made automaton: state 0 (initial) reads `!c` to
    /// itself and `c` to 1; state 1 (accepting) reads `c` to itself and
    /// `!c` to 0.
    fn visits_c() -> ltlteam_automata::Buchi {
        use ltlteam_automata::{Buchi, Cube, Edge, State, StateId};
        let on = |target: u32, c: bool| Edge {
            label: if c {
                Cube { pos: 1, neg: 0 }
            } else {
                Cube { pos: 0, neg: 1 }
            },
            target: StateId(target),
        };
        Buchi {
            atoms: vec!["c".into()],
            states: vec![
                State {
                    accepting: false,
                    edges: vec![on(0, false), on(1, true)],
                },
                State {
                    accepting: true,
                    edges: vec![on(0, false), on(1, true)],
                },
            ],
            initial: StateId(0),
        }
    }

    #[test]
    fn the_cut_starts_the_cycle_where_the_run_accepts() {
        let m = crate::testing::six("G F c");
        let ba = visits_c();
        // R1 walks a -> b -> c and back to b, forever: the cycle (c, b)
        // starts where the run has just read c (accepting) and comes back.
        let kept = plan(&[["a", "f"], ["b", "f"]], &[["c", "f"], ["b", "f"]]);
        assert_eq!(verify_cut(&m, &kept, &ba), Ok(()));
        // The same moves with the cycle cut at b: the word satisfies the
        // task, but the run is not accepting where the cycle starts.
        let cut_at_b = plan(&[["a", "f"]], &[["b", "f"], ["c", "f"]]);
        assert!(verify(&m, &cut_at_b).is_ok());
        let e = verify_cut(&m, &cut_at_b, &ba).unwrap_err();
        assert!(
            e.0.contains("no run of the automaton is in an accepting state"),
            "{}",
            e.0
        );
        // An atom the automaton names that the mission has not.
        let mut other = visits_c();
        other.atoms = vec!["nowhere".into()];
        let e = verify_cut(&m, &kept, &other).unwrap_err();
        assert!(e.0.contains("'nowhere' means nothing here"), "{}", e.0);
    }
}
