//! Revising a plan document while the team runs (`ltlteam revise`,
//! Python's `Plan.revise`): the request as the caller spells it, checked
//! against the mission and the plan, then handed to
//! [`ltlteam_plan::revise`]; the answer is a plan document with its
//! `revision` object.

use crate::document::{ChangeDocument, PlanDocument, RevisionDocument, Status};
use crate::error::{Error, ErrorKind};
use crate::session::require_valid;
use ltlteam_env::{suggest, Mission, RegionId};
use ltlteam_plan::revise::{self, Change, Dated, Future, Method, Revision};
use ltlteam_plan::{limits, Options, PlanError};

/// The most configurations a revision's history holds (a step past it is
/// refused). The history is written as runs (a cycle run many times over
/// takes the cycle's space), so the limit is one of counting, not of
/// memory: a trillion steps.
pub const MAX_HISTORY: usize = 1_000_000_000_000;

/// How the caller spells options, for messages: `--block` on the command
/// line, `block=` in Python.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spelling {
    /// The command line.
    Cli,
    /// Python keywords.
    Python,
}

impl Spelling {
    fn name(self, option: &str) -> String {
        match self {
            Spelling::Cli => format!("--{}", option.replace('_', "-")),
            Spelling::Python if option == "block_edge" => "block_edges=".to_owned(),
            Spelling::Python => format!("{option}="),
        }
    }
}

/// A revision as asked for.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The configuration of the plan's run the team has reached.
    pub at: usize,
    /// Regions to block.
    pub block: Vec<String>,
    /// Passages to close.
    pub block_edges: Vec<(String, String)>,
    /// Robots lost.
    pub lose: Vec<String>,
    /// Robots found elsewhere: (robot, region).
    pub at_region: Vec<(String, String)>,
    /// A new task.
    pub task: Option<String>,
    /// Speed first: keep or rejoin the old plan.
    pub repair: bool,
    /// The plan file revised, for the document.
    pub of: Option<String>,
}

fn bad(message: String) -> Error {
    Error::new(ErrorKind::Revision, message)
}

fn region(mission: &Mission, option: &str, name: &str) -> Result<RegionId, Error> {
    let env = &mission.environment;
    env.region(name).ok_or_else(|| {
        let mut m = format!("{option}: no region '{name}' in the mission");
        if let Some(why) = env.explain_unknown(name) {
            m.push_str(&format!("; {why}"));
        }
        bad(m)
    })
}

fn robot(mission: &Mission, option: &str, name: &str) -> Result<usize, Error> {
    mission
        .robots
        .iter()
        .position(|r| r.name == name)
        .ok_or_else(|| {
            let mut m = format!("{option}: no robot '{name}' in the mission");
            match suggest(name, mission.robots.iter().map(|r| r.name.as_str())) {
                Some(s) => m.push_str(&format!("; {s}")),
                None => {
                    let names: Vec<&str> = mission.robots.iter().map(|r| r.name.as_str()).collect();
                    m.push_str(&format!(" (its robots: {})", names.join(", ")));
                }
            }
            bad(m)
        })
}

/// Whether `b` can be reached from `a` by a robot of robot `i`'s class.
fn reachable(mission: &Mission, i: usize, a: RegionId, b: RegionId) -> bool {
    let class = mission.class_of(i);
    let mut seen = vec![false; mission.environment.regions.len()];
    let mut stack = vec![a];
    seen[a.index()] = true;
    while let Some(r) = stack.pop() {
        if r == b {
            return true;
        }
        for &(q, _) in &class.adjacency[r.index()] {
            if !seen[q.index()] {
                seen[q.index()] = true;
                stack.push(q);
            }
        }
    }
    false
}

/// Reads `A,B` (the command line's spelling of a passage).
pub fn parse_edge(text: &str) -> Result<(String, String), String> {
    match text.split_once(',') {
        Some((a, b)) if !a.trim().is_empty() && !b.trim().is_empty() && !b.contains(',') => {
            Ok((a.trim().to_owned(), b.trim().to_owned()))
        }
        _ => Err(format!(
            "'{text}' is not a passage: write its two regions as A,B (for example q1,q2)"
        )),
    }
}

/// Reads `ROBOT=REGION`.
pub fn parse_placement(text: &str) -> Result<(String, String), String> {
    match text.split_once('=') {
        Some((a, b)) if !a.trim().is_empty() && !b.trim().is_empty() => {
            Ok((a.trim().to_owned(), b.trim().to_owned()))
        }
        _ => Err(format!(
            "'{text}' is not a placement: write ROBOT=REGION (for example R1=q3)"
        )),
    }
}

/// The plan's run unrolled: configuration `k` (prefix, then the cycle
/// repeated).
fn unrolled(prefix: &[Vec<RegionId>], cycle: &[Vec<RegionId>], k: usize) -> Vec<RegionId> {
    if k < prefix.len() {
        prefix[k].clone()
    } else {
        cycle[(k - prefix.len()) % cycle.len()].clone()
    }
}

fn ids(mission: &Mission, cs: &[Vec<String>]) -> Result<Vec<Vec<RegionId>>, Error> {
    cs.iter().map(|c| ids_of(mission, c)).collect()
}

fn ids_of(mission: &Mission, c: &[String]) -> Result<Vec<RegionId>, Error> {
    c.iter()
        .map(|r| {
            mission.environment.region(r).ok_or_else(|| {
                Error::new(
                    ErrorKind::Document,
                    format!("the plan names an unknown region '{r}'"),
                )
            })
        })
        .collect()
}

/// The revision a request asks for of a plan document, checked: the
/// history, the team's configuration, every change dated, and the old
/// plan's future (for `repair`).
pub fn prepare<'m>(
    mission: &'m Mission,
    doc: &PlanDocument,
    req: &Request,
    spelling: Spelling,
) -> Result<(Revision<'m>, Future), Error> {
    require_valid(mission, doc)?;
    let prefix = ids(mission, doc.prefix.as_deref().unwrap_or_default())?;
    let cycle = ids(mission, doc.suffix.as_deref().unwrap_or_default())?;
    let old = doc.revision.as_ref();
    let mut history = match old {
        Some(r) => crate::document::history_runs(&r.history)
            .map_err(|m| Error::new(ErrorKind::Document, m))?
            .try_map(|c| ids_of(mission, c))?,
        None => ltlteam_env::Runs::new(),
    };
    if history.len().saturating_add(req.at) > MAX_HISTORY {
        return Err(bad(format!(
            "{}: step {} would make a history of more than {MAX_HISTORY} configurations",
            spelling.name("at"),
            req.at
        )));
    }
    history
        .append(ltlteam_env::Runs::of_lasso(&prefix, &cycle, req.at))
        .map_err(|_| {
            bad(format!(
                "{}: step {} is too far",
                spelling.name("at"),
                req.at
            ))
        })?;
    let planned = unrolled(&prefix, &cycle, req.at);
    let h = history.len();
    let mut changes: Vec<Dated> = Vec::new();
    if let Some(r) = old {
        for c in &r.changes {
            let c = c.to_check();
            let change = match &c.kind {
                ltlteam_plan::verify::ChangeKind::Block(q) => {
                    Change::Block(region(mission, "revision", q)?)
                }
                ltlteam_plan::verify::ChangeKind::BlockEdge(a, b) => Change::BlockEdge(
                    region(mission, "revision", a)?,
                    region(mission, "revision", b)?,
                ),
                ltlteam_plan::verify::ChangeKind::Lose(x) => {
                    Change::Lose(robot(mission, "revision", x)?)
                }
                ltlteam_plan::verify::ChangeKind::AtRegion(x, q) => Change::AtRegion(
                    robot(mission, "revision", x)?,
                    region(mission, "revision", q)?,
                ),
                ltlteam_plan::verify::ChangeKind::Task(t) => Change::Task(t.clone()),
            };
            changes.push(Dated { at: c.at, change });
        }
    }
    let lost_before: Vec<usize> = changes
        .iter()
        .filter_map(|d| match d.change {
            Change::Lose(r) => Some(r),
            _ => None,
        })
        .collect();
    let mut current = planned.clone();
    let opt = |o: &str| spelling.name(o);
    for (who, q) in &req.at_region {
        let o = opt("at_region");
        let i = robot(mission, &o, who)?;
        let r = region(mission, &o, q)?;
        if lost_before.contains(&i) {
            return Err(bad(format!(
                "{o}: {who} was lost earlier and stays where it is"
            )));
        }
        let class = mission.class_of(i);
        if !class.regions[r.index()] {
            return Err(bad(format!(
                "{o}: {who} cannot be in {q}: robots of the class '{}' may not be there",
                class.name
            )));
        }
        if !reachable(mission, i, planned[i], r) {
            return Err(bad(format!(
                "{o}: {q} cannot be reached from {}, where the plan has {who}",
                mission.environment.regions[planned[i].index()].name
            )));
        }
        current[i] = r;
        // A placement made at this configuration before (a revision at
        // step 0 of a revised plan) is superseded.
        changes.retain(|d| !(d.at == h && matches!(d.change, Change::AtRegion(j, _) if j == i)));
        changes.push(Dated {
            at: h,
            change: Change::AtRegion(i, r),
        });
    }
    for i in 0..current.len() {
        for j in i + 1..current.len() {
            if current[i] == current[j] {
                return Err(bad(format!(
                    "{}: {} and {} would both be in {}",
                    opt("at_region"),
                    mission.robots[i].name,
                    mission.robots[j].name,
                    mission.environment.regions[current[i].index()].name
                )));
            }
        }
    }
    for q in &req.block {
        let r = region(mission, &opt("block"), q)?;
        changes.push(Dated {
            at: h,
            change: Change::Block(r),
        });
    }
    for (a, b) in &req.block_edges {
        let o = opt("block_edge");
        let (x, y) = (region(mission, &o, a)?, region(mission, &o, b)?);
        let joins = |&(p, q, _): &(RegionId, RegionId, u64)| (p, q) == (x, y) || (p, q) == (y, x);
        let edge = mission.environment.edges.iter().any(joins)
            || mission.classes.iter().any(|c| c.edges.iter().any(joins));
        if !edge {
            return Err(bad(format!(
                "{o}: {a} and {b} are not adjacent: there is no passage between them to close"
            )));
        }
        changes.push(Dated {
            at: h,
            change: Change::BlockEdge(x, y),
        });
    }
    for who in &req.lose {
        let i = robot(mission, &opt("lose"), who)?;
        changes.push(Dated {
            at: h,
            change: Change::Lose(i),
        });
    }
    if let Some(t) = &req.task {
        let mut store = ltlteam_ltl::Store::new();
        if let Err(e) = mission.parse_formula(&mut store, t) {
            return Err(bad(format!(
                "{}: the task does not parse: {} (column {})\n{}",
                opt("task"),
                e.message(),
                e.column(),
                e.caret_lines()
            )));
        }
        changes.push(Dated {
            at: h,
            change: Change::Task(t.clone()),
        });
    }
    // The same change twice, or one in force already since an earlier
    // revision, is a slip: said, not counted twice.
    let first_new = changes
        .iter()
        .position(|d| d.at == h)
        .unwrap_or(changes.len());
    for j in first_new..changes.len() {
        // Blocks and losses stay in force; a placement or a task may come
        // again in a later revision, not twice in one.
        let same = |d: &Dated| {
            let lasting = matches!(
                d.change,
                Change::Block(_) | Change::BlockEdge(..) | Change::Lose(_)
            );
            (lasting || d.at == h)
                && match (&d.change, &changes[j].change) {
                    (Change::BlockEdge(a, b), Change::BlockEdge(c, e)) => {
                        (a, b) == (c, e) || (a, b) == (e, c)
                    }
                    (x, y) => x == y,
                }
        };
        if let Some(i) = changes[..j].iter().position(same) {
            let env = &mission.environment;
            let what = match &changes[j].change {
                Change::Block(r) => format!("{} {}", opt("block"), env.regions[r.index()].name),
                Change::BlockEdge(a, b) => format!(
                    "{} {},{}",
                    opt("block_edge"),
                    env.regions[a.index()].name,
                    env.regions[b.index()].name
                ),
                Change::Lose(r) => format!("{} {}", opt("lose"), mission.robots[*r].name),
                Change::AtRegion(r, q) => format!(
                    "{} {}={}",
                    opt("at_region"),
                    mission.robots[*r].name,
                    env.regions[q.index()].name
                ),
                Change::Task(t) => format!("{} {t:?}", opt("task")),
            };
            return Err(bad(if i < first_new {
                format!(
                    "{what}: the plan's revision made this change already (from configuration {})",
                    changes[i].at
                )
            } else {
                format!("{what} is given twice")
            }));
        }
    }
    // The old plan's future from the team's step, for a repair.
    let future = if req.at < prefix.len() {
        Future {
            prefix: prefix[req.at..].to_vec(),
            cycle: cycle.clone(),
            suffix_cycles: doc.suffix_cycles.unwrap_or(1) as usize,
        }
    } else {
        let j = (req.at - prefix.len()) % cycle.len();
        Future {
            prefix: Vec::new(),
            cycle: cycle[j..].iter().chain(&cycle[..j]).cloned().collect(),
            suffix_cycles: doc.suffix_cycles.unwrap_or(1) as usize,
        }
    };
    Ok((
        Revision {
            mission,
            history,
            current,
            changes,
        },
        future,
    ))
}

/// A planning error of a revision as the caller reads it: the new task's
/// atoms are pointed at under the task.
pub fn plan_error(e: &PlanError, req: &Request, spelling: Spelling) -> Error {
    match (e, &req.task) {
        (
            PlanError::UnknownAtom {
                message,
                offset,
                suggestion,
                ..
            },
            Some(t),
        ) => {
            let caret = offset.map_or(String::new(), |o| {
                format!(
                    "\n  {t}\n  {}^",
                    " ".repeat(t[..o.min(t.len())].chars().count())
                )
            });
            let help = suggestion
                .as_ref()
                .map_or(String::new(), |s| format!("\n  = help: {s}"));
            bad(format!("{}: {message}{caret}{help}", spelling.name("task")))
        }
        (PlanError::Task(pe), Some(t)) => bad(format!(
            "{}: the task does not parse: {} (in '{t}')",
            spelling.name("task"),
            pe.message()
        )),
        (other, _) => Error::new(ErrorKind::Revision, other.to_string()),
    }
}

/// What a revision gave: the outcome, its figures, and the plan document
/// with its `revision` object.
#[derive(Clone, Debug)]
pub struct Revised {
    /// The outcome (plans of the whole team).
    pub outcome: ltlteam_plan::Outcome,
    /// The figures.
    pub stats: ltlteam_plan::Stats,
    /// The document.
    pub document: PlanDocument,
}

/// Revises a plan document; when planning failed, the error's source is
/// the planner's error (a plan that did not verify is a bug).
pub fn revise(
    mission: &Mission,
    doc: &PlanDocument,
    req: &Request,
    options: Options,
    spelling: Spelling,
    progress: &mut dyn FnMut(limits::Progress),
) -> Result<Revised, Error> {
    let clock = std::time::Instant::now();
    let (rev, future) = prepare(mission, doc, req, spelling)?;
    let result = revise::revise(&rev, options, Some(&future), req.repair, progress);
    let (outcome, stats, method) = match result {
        Ok(r) => r,
        Err(e) => return Err(plan_error(&e, req, spelling).with_source(e)),
    };
    let mut out = PlanDocument::new(mission, &outcome, &stats, None);
    if method == Method::Repair {
        if let (Some(c), Some(lb)) = (&out.cost, out.lower_bound) {
            if out.status == Status::Found && lb.0 < c.objective.0 {
                out.gap = Some(crate::document::Millionths(c.objective.0 - lb.0));
            }
        }
    }
    out.revision = Some(RevisionDocument {
        of: req.of.clone(),
        at: req.at,
        history: crate::document::history_items(&rev.history.map(|c| {
            c.iter()
                .map(|r| mission.environment.regions[r.index()].name.clone())
                .collect()
        })),
        changes: rev
            .changes_to_check()
            .into_iter()
            .map(|c| {
                use ltlteam_plan::verify::ChangeKind as K;
                let from = c.at;
                match c.kind {
                    K::Block(region) => ChangeDocument::Block { region, from },
                    K::BlockEdge(a, b) => ChangeDocument::BlockEdge {
                        between: [a, b],
                        from,
                    },
                    K::Lose(robot) => ChangeDocument::Lose { robot, from },
                    K::AtRegion(robot, region) => ChangeDocument::AtRegion {
                        robot,
                        region,
                        from,
                    },
                    K::Task(task) => ChangeDocument::Task { task, from },
                }
            })
            .collect(),
        method: method.name().to_owned(),
        time_ms: (clock.elapsed().as_secs_f64() * 1e6).round() / 1e3,
    });
    Ok(Revised {
        outcome,
        stats,
        document: out,
    })
}
