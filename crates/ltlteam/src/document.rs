//! The documents ltlteam writes and reads back: plans (schema
//! `ltlteam/plan/v1`, `docs/plan-format.md`) and waypoints (schema
//! `ltlteam/waypoints/v1`, `docs/waypoints.md`), as typed serde structs.
//!
//! The command line, `verify`, `render` and the Python package all go
//! through these types, so a plan means the same thing everywhere. Amounts
//! are fixed-point integers ([`Thousandths`], [`Millionths`]) written as
//! JSON numbers: an integer when whole, else the nearest double.

use ltlteam_env::{Mission, RegionId, Runs};
use ltlteam_plan::{verify::PlanToCheck, Outcome, Plan, Stats};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// The schema name of plan documents.
pub const PLAN_SCHEMA: &str = "ltlteam/plan/v1";
/// The schema name of waypoint documents.
pub const WAYPOINTS_SCHEMA: &str = "ltlteam/waypoints/v1";
/// The schema name of schedule documents.
pub const SCHEDULE_SCHEMA: &str = "ltlteam/schedule/v1";

/// What a planning run ended with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// A verified plan.
    Found,
    /// No plan exists.
    Infeasible,
    /// A limit stopped the search.
    Limit,
}

impl Status {
    /// The name written in documents.
    pub fn name(self) -> &'static str {
        match self {
            Status::Found => "found",
            Status::Infeasible => "infeasible",
            Status::Limit => "limit",
        }
    }
}

/// Writes `x / scale` as a JSON number: exact as an integer when whole.
fn write_fixed<S: Serializer>(x: u128, scale: u128, s: S) -> Result<S::Ok, S::Error> {
    if x % scale == 0 {
        match u64::try_from(x / scale) {
            Ok(v) => s.serialize_u64(v),
            Err(_) => s.serialize_f64(x as f64 / scale as f64),
        }
    } else {
        s.serialize_f64(x as f64 / scale as f64)
    }
}

/// Reads a JSON number as `x * scale`: exact for integers, rounded to the
/// nearest unit for fractions.
fn read_fixed<'de, D: Deserializer<'de>>(d: D, scale: u128, what: &str) -> Result<u128, D::Error> {
    struct Amount<'a> {
        scale: u128,
        what: &'a str,
    }
    impl<'de> serde::de::Visitor<'de> for Amount<'_> {
        type Value = u128;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "{} (a number of at least 0)", self.what)
        }
        fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<u128, E> {
            Ok((v as u128).saturating_mul(self.scale))
        }
        fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<u128, E> {
            if v < 0 {
                return Err(E::custom(format!(
                    "{} must be a number of at least 0, found {v}",
                    self.what
                )));
            }
            self.visit_u64(v as u64)
        }
        fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<u128, E> {
            let scaled = (x * self.scale as f64).round();
            // Amounts past 128 bits are written saturated (as the nearest
            // double of 2^128 - 1, which is 2^128); they read back saturated.
            if scaled.is_finite() && scaled >= u128::MAX as f64 {
                return Ok(u128::MAX);
            }
            if !(0.0..3.5e38).contains(&scaled) {
                return Err(E::custom(format!(
                    "{} must be a number of at least 0, found {x}",
                    self.what
                )));
            }
            Ok(scaled as u128)
        }
    }
    d.deserialize_any(Amount { scale, what })
}

/// A fixed-point amount type: `$scale` units make 1, written as a JSON
/// number (see [`write_fixed`]), read back rounded.
macro_rules! fixed_point {
    ($(#[$doc:meta])* $name:ident, $scale:expr, $what:expr) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub struct $name(pub u128);

        impl Serialize for $name {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                write_fixed(self.0, $scale, s)
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                read_fixed(d, $scale, $what).map($name)
            }
        }
    };
}

fixed_point!(
    /// An amount in thousandths (costs and weights), written as a decimal.
    Thousandths,
    1000,
    "a cost"
);
fixed_point!(
    /// An amount in millionths (objectives and bounds), written as a decimal.
    Millionths,
    1_000_000,
    "an objective"
);
fixed_point!(
    /// A count that may pass 64 bits (the ordered team's size): exact while
    /// it fits, else the nearest double.
    Count,
    1,
    "a count"
);

impl fmt::Display for Thousandths {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::message::thousandths(self.0))
    }
}

impl fmt::Display for Millionths {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::message::millionths(self.0))
    }
}

/// The costs of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cost {
    /// The prefix's cost.
    pub prefix: Thousandths,
    /// One traversal of the cycle's cost.
    pub suffix: Thousandths,
    /// The weight of the suffix in the objective.
    pub suffix_weight: Thousandths,
    /// prefix + suffix_weight × suffix.
    pub objective: Millionths,
}

/// The figures of a planning run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatsDocument {
    /// The ordered team's size, N!/(N−n)!.
    pub team_states: Count,
    /// The quotient's size, C(N, n).
    pub quotient_states: Count,
    /// The task automaton's states.
    pub automaton_states: usize,
    /// Product states stored.
    pub product_states: usize,
    /// Product states expanded.
    pub expanded: usize,
    /// Partial nodes of the A* search.
    pub partial_nodes: usize,
    /// Estimated bytes of the search's memory.
    pub bytes: u64,
    /// Bytes one stored product state takes (0 when no search ran): it
    /// grows with the team.
    #[serde(default)]
    pub bytes_per_state: u64,
    /// The search that gave the result: `astar` or `dijkstra`.
    pub search: String,
    /// The states the A* search had stored when it gave way to the explicit
    /// one, if it did.
    pub handed_over_at: Option<usize>,
    /// The sets of interchangeable robots (names), for missions with
    /// classes or tasks that name robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interchangeable: Option<Vec<Vec<String>>>,
    /// Wall time in milliseconds.
    pub time_ms: f64,
    /// Anytime candidates dropped because they failed verification
    /// (written only when some were).
    #[serde(default, skip_serializing_if = "no_drops")]
    pub dropped_candidates: usize,
}

fn no_drops(n: &usize) -> bool {
    *n == 0
}

impl StatsDocument {
    /// The figures of `stats` for `mission`.
    pub fn new(s: &Stats, mission: &Mission) -> StatsDocument {
        let split = mission.declares_classes || s.interchangeable.len() > 1;
        StatsDocument {
            team_states: Count(s.team_states),
            quotient_states: Count(s.quotient_states),
            automaton_states: s.automaton_states,
            product_states: s.product_states,
            expanded: s.expanded,
            partial_nodes: s.partial_nodes,
            bytes: s.bytes,
            bytes_per_state: s.bytes_per_state,
            search: s.engine.name().to_owned(),
            handed_over_at: s.handed_over_at,
            interchangeable: split.then(|| {
                s.interchangeable
                    .iter()
                    .map(|b| b.iter().map(|&r| mission.robots[r].name.clone()).collect())
                    .collect()
            }),
            time_ms: (s.time_ms * 1000.0).round() / 1000.0,
            dropped_candidates: s.dropped_candidates,
        }
    }
}

/// From how many starts the task can be satisfied (`--all-starts`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SatisfyingStarts {
    /// Sets of occupied regions.
    pub quotient: u64,
    /// Robot-specific configurations.
    pub robots: Count,
}

/// A plan document, schema `ltlteam/plan/v1`.
///
/// Fields absent from a status are `None` and not written: only `found`
/// (and `limit` with a plan so far) has `prefix`, `suffix`,
/// `suffix_cycles` and `cost`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanDocument {
    /// Always [`PLAN_SCHEMA`].
    pub schema: String,
    /// How the run ended.
    pub status: Status,
    /// The robots, in the mission's order.
    pub robots: Vec<String>,
    /// Each robot's class, in the same order, for missions with classes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub classes: Option<Vec<String>>,
    /// Why the run ended without a plan, or which limit stopped it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Configurations before the cycle (region names in robot order).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prefix: Option<Vec<Vec<String>>>,
    /// The configurations repeated forever.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suffix: Option<Vec<Vec<String>>>,
    /// How many traversals of the cycle of occupied sets the suffix holds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suffix_cycles: Option<u64>,
    /// The plan's costs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cost: Option<Cost>,
    /// A proven lower bound on the optimal objective.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower_bound: Option<Millionths>,
    /// Whether the plan is proven optimal (status `found`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal: Option<bool>,
    /// The plan's objective minus the lower bound (status `limit`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap: Option<Millionths>,
    /// Each better verified plan as an anytime run found it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub improvements: Vec<ImprovementDocument>,
    /// The run's figures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stats: Option<StatsDocument>,
    /// From how many starts the task can be satisfied, when counted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub satisfying_starts: Option<SatisfyingStarts>,
    /// For a revised plan (`ltlteam revise`): what the team did before it
    /// and what changed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revision: Option<RevisionDocument>,
}

/// What came before a revised plan (docs/plan-format.md, "Revised plans").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RevisionDocument {
    /// The plan file revised, if it was a file.
    pub of: Option<String>,
    /// The configuration of the revised plan's run the team had reached.
    pub at: usize,
    /// The configurations the team went through before this plan (region
    /// names in robot order), from the robots' start: each item one
    /// configuration, or a block of them repeated
    /// (`{"repeat": [...], "times": k}`), so that a long run of a cycle
    /// takes the cycle's space.
    pub history: Vec<HistoryItem>,
    /// Every change so far, in the order made.
    pub changes: Vec<ChangeDocument>,
    /// How the plan was found: `repair` or `replan`.
    pub method: String,
    /// Milliseconds the revision took.
    pub time_ms: f64,
}

/// A change of a revision; `from` is the configuration of the whole run
/// (an index into the history, or its length: the plan's first
/// configuration) it holds from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ChangeDocument {
    /// Nobody may enter or stay in the region any more.
    Block {
        /// The region.
        region: String,
        /// From which configuration.
        from: usize,
    },
    /// The passage is closed both ways.
    BlockEdge {
        /// Its two regions.
        between: [String; 2],
        /// From which configuration.
        from: usize,
    },
    /// The robot stopped for good where it was.
    Lose {
        /// The robot.
        robot: String,
        /// From which configuration.
        from: usize,
    },
    /// The robot was found in the region.
    AtRegion {
        /// The robot.
        robot: String,
        /// Its region.
        region: String,
        /// At which configuration.
        from: usize,
    },
    /// A new task; the run before `from` does not count for it.
    Task {
        /// The formula.
        task: String,
        /// From which configuration.
        from: usize,
    },
}

impl RevisionDocument {
    /// Checks what a revision's fields say of each other: the method, the
    /// step within the history, each change dated within the history, and
    /// no change listed twice.
    pub fn check_fields(&self) -> Result<(), String> {
        if !matches!(self.method.as_str(), "replan" | "repair") {
            return Err(format!(
                "revision.method is \"{}\"; it is \"replan\" or \"repair\"",
                self.method
            ));
        }
        let h = history_runs(&self.history)?.len();
        if self.at > h {
            return Err(format!(
                "revision.at is {}, but the history holds only {h} configurations (a revision at step k adds k)",
                self.at
            ));
        }
        for (j, c) in self.changes.iter().enumerate() {
            let from = c.from();
            if from > h {
                return Err(format!(
                    "revision.changes[{j}] holds from configuration {from}, past the history's {h}"
                ));
            }
            // This revision's own changes date from its step: none between
            // the earlier revisions' and it.
            if from > h - self.at && from != h {
                return Err(format!(
                    "revision.changes[{j}] holds from configuration {from}: this revision's changes hold from {h}, earlier ones up to {}",
                    h - self.at
                ));
            }
            if self.changes[..j].iter().any(|d| d.same_as(c)) {
                return Err(format!("revision.changes[{j}] is listed twice"));
            }
        }
        Ok(())
    }
}

impl ChangeDocument {
    /// The configuration it holds from.
    pub fn from(&self) -> usize {
        match self {
            ChangeDocument::Block { from, .. }
            | ChangeDocument::BlockEdge { from, .. }
            | ChangeDocument::Lose { from, .. }
            | ChangeDocument::AtRegion { from, .. }
            | ChangeDocument::Task { from, .. } => *from,
        }
    }

    /// Whether it makes the same change as `other` (a passage either way;
    /// a region blocked, a robot lost once only, whenever).
    fn same_as(&self, other: &ChangeDocument) -> bool {
        use ChangeDocument::*;
        match (self, other) {
            (Block { region: a, .. }, Block { region: b, .. }) => a == b,
            (BlockEdge { between: a, .. }, BlockEdge { between: b, .. }) => {
                a == b || (a[0] == b[1] && a[1] == b[0])
            }
            (Lose { robot: a, .. }, Lose { robot: b, .. }) => a == b,
            (x, y) => x == y,
        }
    }

    /// The change in the verifier's terms.
    pub fn to_check(&self) -> ltlteam_plan::verify::ChangeToCheck {
        use ltlteam_plan::verify::{ChangeKind, ChangeToCheck};
        let (at, kind) = match self {
            ChangeDocument::Block { region, from } => (*from, ChangeKind::Block(region.clone())),
            ChangeDocument::BlockEdge { between, from } => (
                *from,
                ChangeKind::BlockEdge(between[0].clone(), between[1].clone()),
            ),
            ChangeDocument::Lose { robot, from } => (*from, ChangeKind::Lose(robot.clone())),
            ChangeDocument::AtRegion {
                robot,
                region,
                from,
            } => (*from, ChangeKind::AtRegion(robot.clone(), region.clone())),
            ChangeDocument::Task { task, from } => (*from, ChangeKind::Task(task.clone())),
        };
        ChangeToCheck { at, kind }
    }
}

/// A better plan found during a run: when, its objective, the bound then.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImprovementDocument {
    /// Milliseconds from the start of the run.
    pub time_ms: f64,
    /// The plan's objective.
    pub objective: Millionths,
    /// The proven lower bound on the optimum then.
    pub lower_bound: Millionths,
    /// The planner that found it: `routed`, `shuttled`, `toured`,
    /// `guided`, `weighted` or `exact`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub by: Option<String>,
}

/// Configurations, each a list of region names in robot order.
pub type Configurations = Vec<Vec<String>>;

/// An item of a revision's history: one configuration, or a block of
/// configurations run `times` over.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum HistoryItem {
    /// One configuration.
    Configuration(Vec<String>),
    /// A block repeated.
    Repeat {
        /// The block (at least one configuration).
        repeat: Configurations,
        /// How many times it ran (at least 1).
        times: usize,
    },
}

impl<'de> Deserialize<'de> for HistoryItem {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Item;
        impl<'de> serde::de::Visitor<'de> for Item {
            type Value = HistoryItem;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(
                    "a configuration (a list of region names) or a block repeated ({\"repeat\": [configurations], \"times\": n})",
                )
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                seq: A,
            ) -> Result<HistoryItem, A::Error> {
                let c =
                    Vec::<String>::deserialize(serde::de::value::SeqAccessDeserializer::new(seq))?;
                Ok(HistoryItem::Configuration(c))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<HistoryItem, A::Error> {
                #[derive(Deserialize)]
                #[serde(deny_unknown_fields)]
                struct Repeat {
                    repeat: Configurations,
                    times: usize,
                }
                let r = Repeat::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
                Ok(HistoryItem::Repeat {
                    repeat: r.repeat,
                    times: r.times,
                })
            }
        }
        d.deserialize_any(Item)
    }
}

/// The longest history written configuration by configuration; a longer
/// one writes each block repeated as one item.
pub const HISTORY_WRITTEN_OUT: usize = 1000;

/// A history as its document items: configuration by configuration up to
/// [`HISTORY_WRITTEN_OUT`] configurations, else a block repeated as one
/// item.
pub fn history_items(history: &Runs<Vec<String>>) -> Vec<HistoryItem> {
    if history.len() <= HISTORY_WRITTEN_OUT {
        return history
            .iter()
            .cloned()
            .map(HistoryItem::Configuration)
            .collect();
    }
    let mut out = Vec::new();
    for r in history.runs() {
        if r.times == 1 {
            out.extend(r.items.iter().cloned().map(HistoryItem::Configuration));
        } else {
            out.push(HistoryItem::Repeat {
                repeat: r.items.clone(),
                times: r.times,
            });
        }
    }
    out
}

/// A history's document items as runs, or what is wrong with an item.
pub fn history_runs(items: &[HistoryItem]) -> Result<Runs<Vec<String>>, String> {
    let mut out = Runs::new();
    let long =
        |k: usize| format!("revision.history[{k}] makes the history longer than positions count");
    for (k, item) in items.iter().enumerate() {
        match item {
            HistoryItem::Configuration(c) => out.push(c.clone()).map_err(|_| long(k))?,
            HistoryItem::Repeat { repeat, times } => {
                if repeat.is_empty() || *times == 0 {
                    return Err(format!(
                        "revision.history[{k}] repeats {} configurations {times} times; a block holds at least one, repeated at least once",
                        repeat.len()
                    ));
                }
                out.push_run(repeat.clone(), *times).map_err(|_| long(k))?
            }
        }
    }
    Ok(out)
}

/// The region names of configurations.
pub fn region_names(mission: &Mission, cs: &[Vec<RegionId>]) -> Vec<Vec<String>> {
    cs.iter()
        .map(|c| {
            c.iter()
                .map(|r| mission.environment.regions[r.index()].name.clone())
                .collect()
        })
        .collect()
}

impl PlanDocument {
    /// The document of a planning run's outcome; `starts` are the counts of
    /// satisfying starts (quotient, robots) when they were asked for.
    pub fn new(
        mission: &Mission,
        outcome: &Outcome,
        stats: &Stats,
        starts: Option<(u64, u128)>,
    ) -> PlanDocument {
        let mut doc = PlanDocument {
            schema: PLAN_SCHEMA.to_owned(),
            status: Status::Found,
            robots: mission.robots.iter().map(|r| r.name.clone()).collect(),
            classes: mission.declares_classes.then(|| {
                (0..mission.robots.len())
                    .map(|i| mission.class_of(i).name.clone())
                    .collect()
            }),
            reason: None,
            prefix: None,
            suffix: None,
            suffix_cycles: None,
            cost: None,
            lower_bound: None,
            optimal: None,
            gap: None,
            improvements: stats
                .improvements
                .iter()
                .map(|i| ImprovementDocument {
                    time_ms: (i.time_ms * 1000.0).round() / 1000.0,
                    objective: Millionths(i.objective),
                    lower_bound: Millionths(i.lower_bound),
                    by: Some(i.by.name().to_owned()),
                })
                .collect(),
            stats: Some(StatsDocument::new(stats, mission)),
            satisfying_starts: starts.map(|(q, r)| SatisfyingStarts {
                quotient: q,
                robots: Count(r),
            }),
            revision: None,
        };
        let weight = mission.objective.suffix_weight;
        match outcome {
            Outcome::Found(p) => {
                doc.set_plan(mission, p, weight);
                let lb = stats.lower_bound.unwrap_or(p.objective);
                doc.lower_bound = Some(Millionths(lb));
                doc.optimal = Some(lb == p.objective);
            }
            Outcome::Infeasible(reason) => {
                doc.status = Status::Infeasible;
                doc.reason = Some(reason.clone());
            }
            Outcome::Limit {
                reason,
                plan,
                lower_bound,
            } => {
                doc.status = Status::Limit;
                doc.reason = Some(reason.clone());
                if let Some(p) = plan {
                    doc.set_plan(mission, p, weight);
                }
                if let Some(lb) = lower_bound {
                    doc.lower_bound = Some(Millionths(*lb));
                    if let Some(p) = plan {
                        doc.gap = Some(Millionths(p.objective.saturating_sub(*lb)));
                    }
                }
            }
        }
        doc
    }

    fn set_plan(&mut self, mission: &Mission, p: &Plan, weight: u64) {
        self.prefix = Some(region_names(mission, &p.prefix));
        self.suffix = Some(region_names(mission, &p.suffix));
        self.suffix_cycles = Some(p.suffix_cycles as u64);
        self.cost = Some(Cost {
            prefix: Thousandths(p.prefix_cost as u128),
            suffix: Thousandths(p.suffix_cost as u128),
            suffix_weight: Thousandths(weight as u128),
            objective: Millionths(p.objective),
        });
    }

    /// The document as indented JSON, with a final newline.
    pub fn to_json_pretty(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("plan documents serialize");
        s.push('\n');
        s
    }

    /// Reads a plan document from JSON text; errors carry a line and column.
    pub fn from_json(text: &str) -> Result<PlanDocument, DocumentError> {
        serde_json::from_str(text).map_err(|e| DocumentError::from_json(e, "a plan document"))
    }

    /// The plan to hand to the verifier: refused unless the status is
    /// `found` and the plan's lists are there.
    pub fn to_check(&self) -> Result<PlanToCheck, String> {
        self.check_fields()?;
        // A limit that carries its best plan so far has a plan to check.
        let carries_plan = self.status == Status::Limit && self.suffix.is_some();
        if self.status != Status::Found && !carries_plan {
            return Err(format!(
                "the plan's status is \"{}\", not \"found\": there is nothing to verify",
                self.status.name()
            ));
        }
        let (prefix, suffix) = self.lists()?;
        Ok(PlanToCheck {
            robots: self.robots.clone(),
            prefix,
            suffix,
            suffix_cycles: self.suffix_cycles.unwrap_or(1),
            claimed: match &self.cost {
                Some(c) => Some((
                    u64::try_from(c.prefix.0).map_err(|_| "cost.prefix is too large")?,
                    u64::try_from(c.suffix.0).map_err(|_| "cost.suffix is too large")?,
                    c.objective.0,
                )),
                None => None,
            },
            revision: self
                .revision
                .as_ref()
                .map(|r| -> Result<_, String> {
                    Ok(ltlteam_plan::verify::RevisionToCheck {
                        history: history_runs(&r.history)?,
                        changes: r.changes.iter().map(ChangeDocument::to_check).collect(),
                    })
                })
                .transpose()?,
        })
    }

    /// Checks what the fields say of each other: the schema, a plan's
    /// lists and costs where the status has a plan, the bound at most the
    /// objective, `optimal` only when the bound meets it, the gap as their
    /// difference.
    pub fn check_fields(&self) -> Result<(), String> {
        if self.schema != PLAN_SCHEMA {
            return Err(format!(
                "the schema is \"{}\"; this version of ltlteam reads \"{PLAN_SCHEMA}\"",
                self.schema
            ));
        }
        let has_plan = self.prefix.is_some() || self.suffix.is_some() || self.cost.is_some();
        match self.status {
            Status::Found => {
                for (field, present) in [
                    ("prefix", self.prefix.is_some()),
                    ("suffix", self.suffix.is_some()),
                    ("cost", self.cost.is_some()),
                ] {
                    if !present {
                        return Err(format!("a plan with status \"found\" needs '{field}'"));
                    }
                }
            }
            Status::Infeasible if has_plan => {
                return Err(
                    "a plan with status \"infeasible\" has no prefix, suffix or cost".into(),
                )
            }
            Status::Limit if has_plan => {
                for (field, present) in [
                    ("prefix", self.prefix.is_some()),
                    ("suffix", self.suffix.is_some()),
                    ("cost", self.cost.is_some()),
                ] {
                    if !present {
                        return Err(format!(
                            "a plan with status \"limit\" that carries a plan needs '{field}'"
                        ));
                    }
                }
            }
            _ => {}
        }
        if self.optimal.is_some() && self.status != Status::Found {
            return Err("'optimal' belongs to plans with status \"found\"".into());
        }
        if let Some(c) = &self.cost {
            if c.suffix_weight.0 == 0 {
                return Err("cost.suffix_weight must be a number above 0".into());
            }
            if let Some(lb) = self.lower_bound {
                if lb > c.objective {
                    return Err(format!(
                        "the lower bound {lb} is above the plan's objective {}",
                        c.objective
                    ));
                }
                if self.optimal == Some(true) && lb != c.objective {
                    return Err(format!(
                        "'optimal' is true but the lower bound {lb} is below the objective {}",
                        c.objective
                    ));
                }
                if let Some(gap) = self.gap {
                    if gap.0 != c.objective.0 - lb.0 {
                        return Err(format!(
                            "the gap {gap} is not the objective {} minus the lower bound {lb}",
                            c.objective
                        ));
                    }
                }
            } else if self.optimal == Some(true) {
                return Err("'optimal' is true but the plan has no lower bound".into());
            }
        }
        if self.gap.is_some() && (self.cost.is_none() || self.lower_bound.is_none()) {
            return Err("'gap' needs both 'cost' and 'lower_bound'".into());
        }
        if let Some(r) = &self.revision {
            r.check_fields()?;
        }
        Ok(())
    }

    /// What `render` draws of the plan for `mission`: the robots and
    /// their configurations, what a revision closed, and the regions the
    /// task forbids.
    pub fn to_drawing(&self, mission: &Mission) -> Result<ltlteam_render::Drawing, String> {
        self.check_fields()?;
        let (prefix, suffix) = self.lists()?;
        if suffix.is_empty() {
            return Err("the plan has an empty suffix: nothing to draw".into());
        }
        let env = &mission.environment;
        let mut drawing = ltlteam_render::Drawing {
            robots: self.robots.clone(),
            prefix,
            suffix,
            forbidden: ltlteam_plan::forbidden_regions(mission)
                .into_iter()
                .map(|r| env.regions[r].name.clone())
                .collect(),
            ..Default::default()
        };
        if let Some(r) = &self.revision {
            // The history's configurations, each block once: a walk
            // through where the team went.
            drawing.history = history_runs(&r.history)
                .map(|h| h.distinct().cloned().collect())
                .unwrap_or_default();
            for c in &r.changes {
                match c {
                    ChangeDocument::Block { region, .. } => drawing.blocked.push(region.clone()),
                    ChangeDocument::BlockEdge { between, .. } => {
                        drawing.closed.push(between.clone())
                    }
                    _ => {}
                }
            }
        }
        Ok(drawing)
    }

    fn lists(&self) -> Result<(Configurations, Configurations), String> {
        let prefix = self.prefix.clone().ok_or("the plan has no 'prefix' list")?;
        let suffix = self.suffix.clone().ok_or("the plan has no 'suffix' list")?;
        Ok((prefix, suffix))
    }
}

/// A document that could not be read: what, and where in the text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DocumentError {
    /// What is wrong.
    pub message: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

impl DocumentError {
    pub(crate) fn from_json(e: serde_json::Error, what: &str) -> DocumentError {
        let mut message = e.to_string();
        // serde_json appends " at line L column C"; the location is kept apart.
        if let Some(i) = message.rfind(" at line ") {
            message.truncate(i);
        }
        let message = match e.classify() {
            serde_json::error::Category::Data => format!("not {what}: {message}"),
            _ => format!("not valid JSON: {message}"),
        };
        DocumentError {
            message,
            line: e.line().max(1),
            column: e.column().max(1),
        }
    }
}

impl fmt::Display for DocumentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

impl std::error::Error for DocumentError {}

/// One waypoint: a region and its position in map coordinates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    /// The region.
    pub region: String,
    /// Its x coordinate.
    pub x: f64,
    /// Its y coordinate.
    pub y: f64,
    /// With a schedule: before heading here, wait until each of these
    /// robots has reached the waypoint named (see docs/waypoints.md).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub wait_for: Vec<WaitFor>,
    /// With a schedule: head here together with these robots, each to the
    /// waypoint named, as one move.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub join: Vec<WaitFor>,
}

/// A robot's waypoint that another waits for, or moves with.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct WaitFor {
    /// The robot.
    pub robot: String,
    /// Its waypoint, numbered over the prefix then the suffix (the suffix's
    /// first waypoint is number `prefix.len()`).
    pub waypoint: usize,
    /// For two suffix waypoints: the occurrence of the awaited waypoint is
    /// `lag` suffix rounds earlier than this one's.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub lag: u32,
}

fn is_zero(x: &u32) -> bool {
    *x == 0
}

/// One robot's waypoints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotRoute {
    /// The robot.
    pub name: String,
    /// Its class, for missions with classes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub class: Option<String>,
    /// Its waypoints before the cycle.
    pub prefix: Vec<Waypoint>,
    /// Its waypoints repeated forever.
    pub suffix: Vec<Waypoint>,
}

/// A waypoints document, schema `ltlteam/waypoints/v1`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WaypointsDocument {
    /// Always [`WAYPOINTS_SCHEMA`].
    pub schema: String,
    /// One route per robot, in the plan's order.
    pub robots: Vec<RobotRoute>,
}

impl WaypointsDocument {
    /// The waypoints of a drawing's robots along `routes`.
    pub fn new(
        drawing: &ltlteam_render::Drawing,
        routes: &[ltlteam_render::waypoints::Route],
    ) -> WaypointsDocument {
        let points = |ps: &[(String, f64, f64)]| -> Vec<Waypoint> {
            ps.iter()
                .map(|(r, x, y)| Waypoint {
                    region: r.clone(),
                    x: *x,
                    y: *y,
                    wait_for: Vec::new(),
                    join: Vec::new(),
                })
                .collect()
        };
        WaypointsDocument {
            schema: WAYPOINTS_SCHEMA.to_owned(),
            robots: drawing
                .robots
                .iter()
                .zip(routes)
                .map(|(name, (prefix, suffix))| RobotRoute {
                    name: name.clone(),
                    class: None,
                    prefix: points(prefix),
                    suffix: points(suffix),
                })
                .collect(),
        }
    }

    /// Names each robot's class, for missions with classes.
    pub fn set_classes(&mut self, mission: &Mission) {
        if !mission.declares_classes {
            return;
        }
        for route in &mut self.robots {
            route.class = mission
                .robots
                .iter()
                .find(|r| r.name == route.name)
                .map(|r| mission.classes[r.class.index()].name.clone());
        }
    }

    /// Adds a schedule's orderings and joined moves to the waypoints: the
    /// move of a robot at plan step t heads to its waypoint t + 1 (the
    /// suffix's first one after the last step).
    pub fn add_schedule(&mut self, e: &ltlteam_exec::Execution, schedule: &ltlteam_exec::Schedule) {
        let steps = e.prefix_steps + e.cycle_steps;
        let target = |step: u32| {
            let t = step as usize + 1;
            if t == steps {
                e.prefix_steps
            } else {
                t
            }
        };
        let names: Vec<String> = self.robots.iter().map(|r| r.name.clone()).collect();
        fn at(routes: &mut [RobotRoute], robot: u32, waypoint: usize) -> Option<&mut Waypoint> {
            let route = routes.get_mut(robot as usize)?;
            let p = route.prefix.len();
            if waypoint < p {
                route.prefix.get_mut(waypoint)
            } else {
                route.suffix.get_mut(waypoint - p)
            }
        }
        for b in &schedule.before {
            let item = WaitFor {
                robot: names[b.first.robot as usize].clone(),
                waypoint: target(b.first.step),
                lag: b.lag,
            };
            if let Some(w) = at(&mut self.robots, b.then.robot, target(b.then.step)) {
                w.wait_for.push(item);
            }
        }
        for set in &schedule.together {
            for m in set {
                let others: Vec<WaitFor> = set
                    .iter()
                    .filter(|o| o.robot != m.robot)
                    .map(|o| WaitFor {
                        robot: names[o.robot as usize].clone(),
                        waypoint: target(o.step),
                        lag: 0,
                    })
                    .collect();
                if let Some(w) = at(&mut self.robots, m.robot, target(m.step)) {
                    w.join.extend(others);
                }
            }
        }
    }

    /// The document as indented JSON, with a final newline.
    pub fn to_json_pretty(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("waypoint documents serialize");
        s.push('\n');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amounts_are_integers_when_whole() {
        let c = Cost {
            prefix: Thousandths(18_000),
            suffix: Thousandths(2_500),
            suffix_weight: Thousandths(1_000),
            objective: Millionths(20_500_000),
        };
        let text = serde_json::to_string(&c).unwrap();
        assert_eq!(
            text,
            r#"{"prefix":18,"suffix":2.5,"suffix_weight":1,"objective":20.5}"#
        );
        let back: Cost = serde_json::from_str(&text).unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn negative_amounts_are_refused_with_a_place() {
        let e = PlanDocument::from_json(
            "{\"schema\": \"ltlteam/plan/v1\", \"status\": \"found\", \"robots\": [],\n \"cost\": {\"prefix\": -1, \"suffix\": 0, \"suffix_weight\": 1, \"objective\": 0}}",
        )
        .unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("at least 0"), "{e}");
        let e = PlanDocument::from_json("{\"status\": \"lost\"}").unwrap_err();
        assert!(e.message.contains("unknown variant"), "{e}");
        let e = PlanDocument::from_json("{").unwrap_err();
        assert!(e.message.starts_with("not valid JSON"), "{e}");
    }

    #[test]
    fn only_found_plans_are_checked() {
        let doc = PlanDocument {
            schema: PLAN_SCHEMA.into(),
            status: Status::Infeasible,
            robots: vec!["a".into()],
            classes: None,
            reason: Some("no".into()),
            prefix: None,
            suffix: None,
            suffix_cycles: None,
            cost: None,
            lower_bound: None,
            optimal: None,
            gap: None,
            improvements: Vec::new(),
            stats: None,
            satisfying_starts: None,
            revision: None,
        };
        assert!(doc.to_check().unwrap_err().contains("infeasible"));
        let text = serde_json::to_string(&doc).unwrap();
        assert_eq!(
            text,
            r#"{"schema":"ltlteam/plan/v1","status":"infeasible","robots":["a"],"reason":"no"}"#
        );
    }
}

/// A robot's move at a plan step, written `["R1", 3]`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MoveRef(pub String, pub usize);

/// `first` happens before `then` (see docs/execution.md).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeforeRef {
    /// The move that comes first.
    pub first: MoveRef,
    /// The move that waits for it.
    pub then: MoveRef,
    /// For two cycle moves: the m-th occurrence of `first` precedes the
    /// (m + lag)-th of `then`.
    #[serde(default)]
    pub lag: u32,
}

/// A schedule document, schema `ltlteam/schedule/v1`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleDocument {
    /// Always [`SCHEDULE_SCHEMA`].
    pub schema: String,
    /// The plan's robots, in its order.
    pub robots: Vec<String>,
    /// The number of prefix configurations.
    pub prefix_steps: usize,
    /// The number of suffix configurations.
    pub cycle_steps: usize,
    /// `paths[i]`: robot i's region at plan steps 0 ..= prefix_steps +
    /// cycle_steps.
    pub paths: Vec<Vec<String>>,
    /// Orderings.
    #[serde(default)]
    pub before: Vec<BeforeRef>,
    /// Moves of distinct robots executed as one event.
    #[serde(default)]
    pub together: Vec<Vec<MoveRef>>,
}

impl ScheduleDocument {
    /// The document as JSON, one line per path, ordering and joined set,
    /// with a final newline.
    pub fn to_json_pretty(&self) -> String {
        let one = |v: &dyn oneline::Json| v.line();
        let list = |items: Vec<String>| -> String {
            if items.is_empty() {
                "[]".into()
            } else {
                format!("[\n    {}\n  ]", items.join(",\n    "))
            }
        };
        format!(
            "{{\n  \"schema\": {},\n  \"robots\": {},\n  \"prefix_steps\": {},\n  \"cycle_steps\": {},\n  \"paths\": {},\n  \"before\": {},\n  \"together\": {}\n}}\n",
            one(&self.schema),
            one(&self.robots),
            self.prefix_steps,
            self.cycle_steps,
            list(self.paths.iter().map(|p| one(p)).collect()),
            list(self.before.iter().map(|b| one(b)).collect()),
            list(self.together.iter().map(|t| one(t)).collect()),
        )
    }

    /// Reads a schedule document from JSON text; errors carry a line and
    /// column.
    pub fn from_json(text: &str) -> Result<ScheduleDocument, DocumentError> {
        serde_json::from_str(text).map_err(|e| DocumentError::from_json(e, "a schedule document"))
    }
}

/// One-line JSON of any serializable value, with a space after each comma
/// and colon.
mod oneline {
    use std::io::{self, Write};

    /// A value written as one line of JSON.
    pub trait Json {
        /// The value as one line of JSON.
        fn line(&self) -> String;
    }

    /// serde_json's compact formatter, with spaces after separators.
    struct Spaced;

    impl serde_json::ser::Formatter for Spaced {
        fn begin_array_value<W: ?Sized + Write>(
            &mut self,
            w: &mut W,
            first: bool,
        ) -> io::Result<()> {
            if first {
                Ok(())
            } else {
                w.write_all(b", ")
            }
        }

        fn begin_object_key<W: ?Sized + Write>(
            &mut self,
            w: &mut W,
            first: bool,
        ) -> io::Result<()> {
            if first {
                Ok(())
            } else {
                w.write_all(b", ")
            }
        }

        fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
            w.write_all(b": ")
        }
    }

    impl<T: serde::Serialize> Json for T {
        fn line(&self) -> String {
            let mut out = Vec::new();
            let mut ser = serde_json::Serializer::with_formatter(&mut out, Spaced);
            self.serialize(&mut ser).expect("document parts serialize");
            String::from_utf8(out).expect("JSON is UTF-8")
        }
    }
}
