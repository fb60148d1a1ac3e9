//! Missions: the workspace (regions, adjacency, groups), the robots and the
//! task, read from a YAML or JSON mission file (format version 1, see
//! docs/mission-format.md).

use crate::yaml::{self, Node, Pos, Value};
use std::fmt;

/// Costs are fixed-point integers in thousandths, so sums and ties are exact.
pub const COST_SCALE: u64 = 1000;

/// The dearest move supported, in thousandths (10^12): an edge's cost
/// times its class's cost factor. Plans sum such moves in 64 bits (the
/// explicit search in 128); a search whose sums would pass that says so.
pub const MAX_MOVE_COST: u64 = 1_000_000_000_000_000;

/// The ID of a region.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RegionId(pub u32);

impl RegionId {
    /// The ID as an index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A region of the workspace.
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    /// Its name, which is also the task atom for it.
    pub name: String,
    /// Whether a robot may stay in it for a step.
    pub stay: bool,
    /// Its outline, if given.
    pub polygon: Option<Vec<[f64; 2]>>,
    /// A representative point, if given.
    pub at: Option<[f64; 2]>,
}

/// A named set of regions: true when some robot is in one of them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    /// The atom name.
    pub name: String,
    /// The regions.
    pub regions: Vec<RegionId>,
}

/// The workspace: regions and the cost of moving between adjacent ones.
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    /// The regions, in file order.
    pub regions: Vec<Region>,
    /// Undirected edges with their cost in thousandths.
    pub edges: Vec<(RegionId, RegionId, u64)>,
    /// Named groups of regions.
    pub groups: Vec<Group>,
    /// For every region, its neighbours and the cost of the move, sorted.
    pub adjacency: Vec<Vec<(RegionId, u64)>>,
    /// For a grid map, its size in blocks (columns, rows), to explain names
    /// of blocked cells.
    pub grid_blocks: Option<(usize, usize)>,
    /// The regions by name, kept by [`Environment::reindex`].
    by_name: rustc_hash::FxHashMap<String, RegionId>,
}

impl Environment {
    /// Why `name` is not a region, when something better than "unknown" can
    /// be said: a blocked or outside cell of a grid map, or a near miss.
    pub fn explain_unknown(&self, name: &str) -> Option<String> {
        if let Some((w, h)) = self.grid_blocks {
            let cell = name.strip_prefix('c').and_then(|rest| {
                let (x, y) = rest.split_once('_')?;
                Some((x.parse::<usize>().ok()?, y.parse::<usize>().ok()?))
            });
            if let Some((x, y)) = cell {
                return Some(if x < w && y < h {
                    format!(
                        "'{name}' is a blocked cell of the map (or a block with a blocked cell)"
                    )
                } else {
                    format!(
                        "'{name}' is outside the map, which has {w} x {h} cells (c0_0 to c{}_{})",
                        w - 1,
                        h - 1
                    )
                });
            }
        }
        suggest(name, self.regions.iter().map(|r| r.name.as_str()))
    }

    /// A workspace of these regions and edges (adjacency is derived), with
    /// no groups.
    pub fn new(
        regions: Vec<Region>,
        edges: Vec<(RegionId, RegionId, u64)>,
        grid_blocks: Option<(usize, usize)>,
    ) -> Environment {
        let mut adjacency = vec![Vec::new(); regions.len()];
        for &(a, b, c) in &edges {
            adjacency[a.index()].push((b, c));
            adjacency[b.index()].push((a, c));
        }
        for adj in &mut adjacency {
            adj.sort_unstable();
        }
        let mut env = Environment {
            regions,
            edges,
            groups: Vec::new(),
            adjacency,
            grid_blocks,
            by_name: Default::default(),
        };
        env.reindex();
        env
    }

    /// Rebuilds the index of regions by name; call it after renaming or
    /// adding regions.
    pub fn reindex(&mut self) {
        self.by_name.clear();
        for (i, r) in self.regions.iter().enumerate() {
            self.by_name
                .entry(r.name.clone())
                .or_insert(RegionId(i as u32));
        }
    }

    /// The region named `name`.
    pub fn region(&self, name: &str) -> Option<RegionId> {
        match self.by_name.get(name) {
            Some(&id) if self.regions.get(id.index()).is_some_and(|r| r.name == name) => {
                return Some(id)
            }
            _ if self.by_name.len() == self.regions.len() => return None,
            _ => {}
        }
        // The index is stale (regions were changed without reindexing).
        self.regions
            .iter()
            .position(|r| r.name == name)
            .map(|i| RegionId(i as u32))
    }

    /// The cost of moving from `a` to `b` (0 for staying where allowed), or
    /// `None` when the move is not allowed.
    pub fn move_cost(&self, a: RegionId, b: RegionId) -> Option<u64> {
        if a == b {
            return self.regions[a.index()].stay.then_some(0);
        }
        self.adjacency[a.index()]
            .iter()
            .find(|(r, _)| *r == b)
            .map(|&(_, c)| c)
    }
}

/// A robot: a name, a start region and a class.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Robot {
    /// Its name.
    pub name: String,
    /// Where it starts.
    pub start: RegionId,
    /// Its class (index into [`Mission::classes`]).
    pub class: ClassId,
}

/// The ID of a class of robots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ClassId(pub u32);

impl ClassId {
    /// The ID as an index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The name of the class of robots that name none.
pub const DEFAULT_CLASS: &str = "default";

/// A class of robots and how its robots move: the regions they may occupy,
/// the extra edges only they may use, and the factor on their moves' costs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Class {
    /// Its name.
    pub name: String,
    /// `regions[r]`: whether its robots may occupy region `r`.
    pub regions: Vec<bool>,
    /// Extra undirected edges (with their cost in thousandths, before the
    /// factor) that only this class may use; one that repeats an
    /// environment edge gives this class its own cost there.
    pub edges: Vec<(RegionId, RegionId, u64)>,
    /// The factor on its moves' costs, in thousandths.
    pub cost_factor: u64,
    /// For every region, the neighbours its robots may move to and the
    /// cost of the move (factor applied), sorted; empty for regions they
    /// may not occupy.
    pub adjacency: Vec<Vec<(RegionId, u64)>>,
}

/// A cost times a factor, both in thousandths, rounded to the nearest
/// thousandth (halves up).
pub fn scaled_cost(cost: u64, factor: u64) -> u64 {
    ((cost as u128 * factor as u128 + 500) / 1000).min(u64::MAX as u128) as u64
}

impl Class {
    /// The unrestricted class over `env`: its robots move as the
    /// environment says.
    pub fn unrestricted(env: &Environment, name: &str) -> Class {
        let mut c = Class {
            name: name.to_owned(),
            regions: vec![true; env.regions.len()],
            edges: Vec::new(),
            cost_factor: COST_SCALE,
            adjacency: Vec::new(),
        };
        c.build_adjacency(env);
        c
    }

    /// Recomputes [`Class::adjacency`] from the environment, the regions,
    /// the extra edges and the factor.
    pub fn build_adjacency(&mut self, env: &Environment) {
        let n = env.regions.len();
        let mut adj: Vec<Vec<(RegionId, u64)>> = vec![Vec::new(); n];
        for &(a, b, c) in &env.edges {
            if self
                .edges
                .iter()
                .any(|&(x, y, _)| (x, y) == (a, b) || (x, y) == (b, a))
            {
                continue;
            }
            adj[a.index()].push((b, c));
            adj[b.index()].push((a, c));
        }
        for &(a, b, c) in &self.edges {
            adj[a.index()].push((b, c));
            adj[b.index()].push((a, c));
        }
        for (r, list) in adj.iter_mut().enumerate() {
            if !self.regions[r] {
                list.clear();
                continue;
            }
            list.retain(|(q, _)| self.regions[q.index()]);
            for e in list.iter_mut() {
                e.1 = scaled_cost(e.1, self.cost_factor);
            }
            list.sort_unstable();
        }
        self.adjacency = adj;
    }

    /// Whether its robots may stay in `r` for a step.
    pub fn may_stay(&self, env: &Environment, r: RegionId) -> bool {
        self.regions[r.index()] && env.regions[r.index()].stay
    }

    /// The cost of its robot moving from `a` to `b` (0 for staying where
    /// allowed), or `None` when the move is not allowed.
    pub fn move_cost(&self, env: &Environment, a: RegionId, b: RegionId) -> Option<u64> {
        if a == b {
            return self.may_stay(env, a).then_some(0);
        }
        self.adjacency[a.index()]
            .iter()
            .find(|(r, _)| *r == b)
            .map(|&(_, c)| c)
    }

    /// Whether its robots move exactly as the environment says.
    pub fn is_unrestricted(&self) -> bool {
        self.regions.iter().all(|&x| x) && self.edges.is_empty() && self.cost_factor == COST_SCALE
    }
}

/// Where the cycle of a plan may be entered.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LassoMode {
    /// Anywhere on the cycle (default).
    #[default]
    Free,
    /// Only at an accepting product state, as in the paper.
    Accepting,
}

/// What the planner minimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Objective {
    /// `alpha` in prefix cost + alpha × suffix cost, in thousandths.
    pub suffix_weight: u64,
    /// Where the cycle may be entered.
    pub lasso: LassoMode,
}

impl Default for Objective {
    fn default() -> Self {
        Objective {
            suffix_weight: COST_SCALE,
            lasso: LassoMode::Free,
        }
    }
}

/// A mission: workspace, robots, task and objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Mission {
    /// The workspace.
    pub environment: Environment,
    /// The robots, in output order.
    pub robots: Vec<Robot>,
    /// The task as written.
    pub task: String,
    /// Where the task's text starts in the file, for messages about it.
    pub task_pos: Pos,
    /// Whether the task was a quoted scalar (its text starts one column
    /// after `task_pos`).
    pub task_quoted: bool,
    /// How the task's unparenthesised operators read (`syntax:`; Spot's
    /// reading unless the mission says `ltl2ba`).
    pub syntax: ltlteam_ltl::Dialect,
    /// What to minimise.
    pub objective: Objective,
    /// The classes of robots; the first is [`DEFAULT_CLASS`].
    pub classes: Vec<Class>,
    /// Whether the mission speaks of classes (a `classes:` key or a robot's
    /// `class`): then plans list each robot's class.
    pub declares_classes: bool,
}

impl Mission {
    /// Whether `word` is a name the mission declares: a region, group,
    /// robot or class. In the task such a word is that name.
    pub fn declares(&self, word: &str) -> bool {
        self.environment.region(word).is_some()
            || self.environment.groups.iter().any(|g| g.name == word)
            || self.robots.iter().any(|r| r.name == word)
            || self.classes.iter().any(|c| c.name == word)
    }

    /// Parses the task into `store`: in the mission's syntax, with every
    /// declared name read as that name (`G1`, `Gate` or `1` when a region
    /// is so named).
    pub fn parse_task(
        &self,
        store: &mut ltlteam_ltl::Store,
    ) -> Result<ltlteam_ltl::FormulaId, ltlteam_ltl::ParseError> {
        ltlteam_ltl::parse_declared(store, &self.task, self.syntax, &|w| self.declares(w))
    }

    /// The class of robot `i`.
    pub fn class_of(&self, i: usize) -> &Class {
        &self.classes[self.robots[i].class.index()]
    }
}

/// A problem with a mission file: where, what, and maybe a suggestion.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MissionError {
    /// Where, when known.
    pub pos: Option<Pos>,
    /// What is wrong.
    pub message: String,
    /// A hint, such as the name the user probably meant.
    pub help: Option<String>,
}

impl MissionError {
    /// An error at a position.
    pub fn at(pos: Pos, message: impl Into<String>) -> MissionError {
        MissionError {
            pos: Some(pos),
            message: message.into(),
            help: None,
        }
    }

    fn help(mut self, help: Option<String>) -> MissionError {
        self.help = help;
        self
    }
}

impl fmt::Display for MissionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = self.pos {
            write!(f, "{}:{}: ", p.line, p.column)?;
        }
        write!(f, "{}", self.message)?;
        if let Some(h) = &self.help {
            write!(f, "\n  help: {h}")?;
        }
        Ok(())
    }
}

impl std::error::Error for MissionError {}

/// Edit distance, for "did you mean" suggestions.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for j in 0..b.len() {
            let cur = row[j + 1];
            row[j + 1] = if ca == b[j] {
                prev
            } else {
                1 + prev.min(row[j]).min(row[j + 1])
            };
            prev = cur;
        }
    }
    row[b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a typo.
pub fn suggest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    candidates
        .map(|c| (distance(name, c), c))
        .filter(|(d, _)| *d <= limit)
        .min()
        .map(|(_, c)| format!("did you mean '{c}'?"))
}

fn expect_map<'n>(node: &'n Node, what: &str) -> Result<&'n [(Node, Node)], MissionError> {
    match &node.value {
        Value::Map(items) => Ok(items),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be a mapping, found {}", node.kind()),
        )),
    }
}

fn expect_seq<'n>(node: &'n Node, what: &str) -> Result<&'n [Node], MissionError> {
    match &node.value {
        Value::Seq(items) => Ok(items),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be a list, found {}", node.kind()),
        )),
    }
}

fn expect_str<'n>(node: &'n Node, what: &str) -> Result<&'n str, MissionError> {
    node.as_str().ok_or_else(|| {
        MissionError::at(
            node.pos,
            format!("{what} must be a name, found {}", node.kind()),
        )
    })
}

/// Names that the task could not write: a region, group, robot or class
/// name with `@` or `>=` would read as a team atom (`R1@q5`, `q>=2`).
fn check_name(pos: Pos, name: &str, what: &str) -> Result<(), MissionError> {
    if name.contains('@') || name.contains(">=") {
        return Err(MissionError::at(
            pos,
            format!("{what} '{name}' contains '@' or '>=', which the task reads as a team atom (R1@q5, q>=2)"),
        )
        .help(Some(format!(
            "rename it, say to '{}'",
            name.replace('@', "_at_").replace(">=", "_ge_")
        ))));
    }
    Ok(())
}

/// The keys of a mapping, checked against the allowed ones (with a
/// suggestion for a near miss) and for duplicates.
fn fields<'n>(
    items: &'n [(Node, Node)],
    allowed: &[&str],
    what: &str,
) -> Result<Vec<(&'n str, &'n Node)>, MissionError> {
    let mut out: Vec<(&str, &Node)> = Vec::new();
    for (k, v) in items {
        let key = expect_str(k, "a key")?;
        if !allowed.contains(&key) {
            return Err(
                MissionError::at(k.pos, format!("unknown key '{key}' in {what}")).help(
                    suggest(key, allowed.iter().copied())
                        .or_else(|| Some(format!("the keys are: {}", allowed.join(", ")))),
                ),
            );
        }
        if out.iter().any(|(o, _)| *o == key) {
            return Err(MissionError::at(
                k.pos,
                format!("'{key}' is given twice in {what}"),
            ));
        }
        out.push((key, v));
    }
    Ok(out)
}

fn number(node: &Node, what: &str) -> Result<f64, MissionError> {
    let text = expect_str(node, what)?;
    let x: f64 = text.trim().parse().map_err(|_| {
        MissionError::at(node.pos, format!("{what} must be a number, found '{text}'"))
    })?;
    if !x.is_finite() {
        return Err(MissionError::at(
            node.pos,
            format!("{what} must be a finite number, found '{text}'"),
        ));
    }
    Ok(x)
}

/// A positive quantity in thousandths.
fn positive_fixed(node: &Node, what: &str) -> Result<u64, MissionError> {
    let x = number(node, what)?;
    if x <= 0.0 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} must be greater than 0, found {x}"),
        ));
    }
    if x > 1e12 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} is too large ({x}); keep it below 10^12"),
        ));
    }
    let scaled = (x * COST_SCALE as f64).round() as u64;
    if scaled == 0 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} {x} is below the resolution of 0.001"),
        ));
    }
    Ok(scaled)
}

fn point(node: &Node, what: &str) -> Result<[f64; 2], MissionError> {
    let items = expect_seq(node, what)?;
    if items.len() != 2 {
        return Err(MissionError::at(node.pos, format!("{what} must be [x, y]")));
    }
    Ok([
        number(&items[0], "a coordinate")?,
        number(&items[1], "a coordinate")?,
    ])
}

fn boolean(node: &Node, what: &str) -> Result<bool, MissionError> {
    match node.as_str() {
        Some("true") => Ok(true),
        Some("false") => Ok(false),
        _ => Err(MissionError::at(
            node.pos,
            format!("{what} must be true or false"),
        )),
    }
}

fn region_ref(env: &Environment, node: &Node, what: &str) -> Result<RegionId, MissionError> {
    let name = expect_str(node, what)?;
    env.region(name).ok_or_else(|| {
        MissionError::at(node.pos, format!("unknown region '{name}' in {what}"))
            .help(env.explain_unknown(name))
    })
}

/// Reads a mission from the text of a YAML or JSON file that refers to no
/// other file.
pub fn parse_mission(text: &str) -> Result<Mission, MissionError> {
    parse_mission_with(text, &|name: &str| {
        Err(format!("cannot read '{name}': no files can be read here"))
    })
}

/// Reads a mission; `load` returns the text of a file the mission refers
/// to (such as a grid map), by the name written in the mission.
pub fn parse_mission_with(
    text: &str,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Mission, MissionError> {
    if text.trim().is_empty() {
        return Err(MissionError::at(
            Pos { line: 1, column: 1 },
            "the mission file is empty",
        ));
    }
    let root = yaml::parse(text)
        .map_err(|e| MissionError::at(e.pos, format!("not valid YAML or JSON: {}", e.message)))?;
    let top = fields(
        expect_map(&root, "a mission")?,
        &[
            "format",
            "environment",
            "robots",
            "task",
            "syntax",
            "objective",
            "classes",
        ],
        "the mission",
    )?;
    let get = |key: &str| top.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    if let Some(v) = get("format") {
        if v.as_str() != Some("1") {
            return Err(MissionError::at(
                v.pos,
                "this version of ltlteam reads mission format 1",
            ));
        }
    }
    let missing = |key: &str| MissionError::at(root.pos, format!("the mission has no '{key}'"));
    let env_node = get("environment").ok_or_else(|| missing("environment"))?;
    let environment = parse_environment(env_node, load)?;
    let classes_node = get("classes");
    let classes = match classes_node {
        Some(node) => parse_classes(&environment, node)?,
        None => vec![Class::unrestricted(&environment, DEFAULT_CLASS)],
    };
    let mut declares_classes = classes_node.is_some();
    let robots_node = get("robots").ok_or_else(|| missing("robots"))?;
    let mut robots: Vec<Robot> = Vec::new();
    let mut start_nodes: Vec<&Node> = Vec::new();
    for item in expect_seq(robots_node, "robots")? {
        let f = fields(
            expect_map(item, "a robot")?,
            &["name", "start", "class"],
            "a robot",
        )?;
        let name_node = f
            .iter()
            .find(|(k, _)| *k == "name")
            .map(|(_, v)| *v)
            .ok_or_else(|| MissionError::at(item.pos, "a robot needs a name"))?;
        let start_node = f
            .iter()
            .find(|(k, _)| *k == "start")
            .map(|(_, v)| *v)
            .ok_or_else(|| MissionError::at(item.pos, "a robot needs a start region"))?;
        let name = expect_str(name_node, "a robot's name")?.to_owned();
        check_name(name_node.pos, &name, "the robot")?;
        if robots.iter().any(|r| r.name == name) {
            return Err(MissionError::at(
                name_node.pos,
                format!("two robots are named '{name}'"),
            ));
        }
        let start = region_ref(&environment, start_node, "a robot's start")?;
        let class = match f.iter().find(|(k, _)| *k == "class").map(|(_, v)| *v) {
            None => ClassId(0),
            Some(node) => {
                declares_classes = true;
                let cname = expect_str(node, "a robot's class")?;
                let at = classes
                    .iter()
                    .position(|c| c.name == cname)
                    .ok_or_else(|| {
                        MissionError::at(
                            node.pos,
                            format!("unknown class '{cname}' for the robot '{name}'"),
                        )
                        .help(
                            suggest(cname, classes.iter().map(|c| c.name.as_str())).or_else(|| {
                                Some(if classes_node.is_none() {
                                    "define it under 'classes:'".into()
                                } else {
                                    format!(
                                        "the classes are: {}",
                                        classes
                                            .iter()
                                            .map(|c| c.name.as_str())
                                            .collect::<Vec<_>>()
                                            .join(", ")
                                    )
                                })
                            }),
                        )
                    })?;
                ClassId(at as u32)
            }
        };
        let c = &classes[class.index()];
        if !c.regions[start.index()] {
            return Err(MissionError::at(
                start_node.pos,
                format!(
                    "the robot '{name}' starts in '{}', where robots of the class '{}' may not be",
                    environment.regions[start.index()].name,
                    c.name
                ),
            ));
        }
        if environment.region(&name).is_some()
            || environment.groups.iter().any(|g| g.name == name)
            || classes.iter().any(|c| c.name == name)
        {
            let what = if environment.region(&name).is_some() {
                "a region"
            } else if classes.iter().any(|c| c.name == name) {
                "a class"
            } else {
                "a group"
            };
            return Err(MissionError::at(
                name_node.pos,
                format!("the robot '{name}' has the name of {what}; robots, classes, regions and groups need distinct names"),
            ));
        }
        if let Some(other) = robots.iter().find(|r| r.start == start) {
            return Err(MissionError::at(
                start_node.pos,
                format!(
                    "robots '{}' and '{name}' both start in '{}'; no two robots may share a region",
                    other.name,
                    environment.regions[start.index()].name
                ),
            ));
        }
        robots.push(Robot { name, start, class });
        start_nodes.push(start_node);
    }
    if robots.is_empty() {
        return Err(MissionError::at(
            robots_node.pos,
            "the mission needs at least one robot",
        ));
    }
    if robots.len() > environment.regions.len() {
        return Err(MissionError::at(
            robots_node.pos,
            format!(
                "{} robots cannot fit in {} regions",
                robots.len(),
                environment.regions.len()
            ),
        ));
    }
    let task_node = get("task").ok_or_else(|| missing("task"))?;
    let task = expect_str(task_node, "the task")?.to_owned();
    let task_quoted = matches!(task_node.value, Value::Scalar { quoted: true, .. });
    // An unquoted null (`task: null`, `task: ~`, JSON's null) or nothing
    // is no formula; quote it to mean an atom so named.
    if !task_quoted && matches!(task.trim(), "" | "null" | "Null" | "NULL" | "~") {
        return Err(MissionError::at(
            task_node.pos,
            "the task is empty (null); give a formula, such as \"G F a\"",
        ));
    }
    let syntax = match get("syntax") {
        None => ltlteam_ltl::Dialect::Spot,
        Some(v) => v
            .as_str()
            .and_then(ltlteam_ltl::Dialect::from_name)
            .ok_or_else(|| {
                MissionError::at(v.pos, "syntax must be 'spot' or 'ltl2ba'").help(Some(
                    "'ltl2ba' reads && || -> <-> on one left-associative level, as LTL2BA does"
                        .into(),
                ))
            })?,
    };
    let mut objective = Objective::default();
    if let Some(node) = get("objective") {
        for (k, v) in fields(
            expect_map(node, "the objective")?,
            &["suffix_weight", "lasso"],
            "the objective",
        )? {
            match k {
                "suffix_weight" => objective.suffix_weight = positive_fixed(v, "suffix_weight")?,
                _ => {
                    objective.lasso = match v.as_str() {
                        Some("free") => LassoMode::Free,
                        Some("accepting") => LassoMode::Accepting,
                        _ => {
                            return Err(MissionError::at(
                                v.pos,
                                "lasso must be 'free' or 'accepting'",
                            ))
                        }
                    }
                }
            }
        }
    }
    Ok(Mission {
        environment,
        robots,
        task,
        task_pos: task_node.pos,
        task_quoted,
        syntax,
        objective,
        classes,
        declares_classes,
    })
}

/// The `classes:` mapping: each class's regions, extra edges and cost
/// factor. The class [`DEFAULT_CLASS`] comes first, defined or not.
fn parse_classes(env: &Environment, node: &Node) -> Result<Vec<Class>, MissionError> {
    let mut out = vec![Class::unrestricted(env, DEFAULT_CLASS)];
    let mut default_defined = false;
    for (k, v) in expect_map(node, "classes")? {
        let name = expect_str(k, "a class name")?.to_owned();
        check_name(k.pos, &name, "the class")?;
        let clash = if env.region(&name).is_some() {
            Some("a region")
        } else if env.groups.iter().any(|g| g.name == name) {
            Some("a group")
        } else {
            None
        };
        if let Some(what) = clash {
            return Err(MissionError::at(
                k.pos,
                format!("the class '{name}' has the name of {what}; robots, classes, regions and groups need distinct names"),
            ));
        }
        if name == DEFAULT_CLASS {
            if default_defined {
                return Err(MissionError::at(
                    k.pos,
                    format!("the class '{name}' is defined twice"),
                ));
            }
            default_defined = true;
        } else if out.iter().any(|c| c.name == name) {
            return Err(MissionError::at(
                k.pos,
                format!("the class '{name}' is defined twice"),
            ));
        }
        let what = format!("the class '{name}'");
        let f = fields(
            expect_map(v, &what)?,
            &["regions", "edges", "cost_factor"],
            &what,
        )?;
        let mut class = Class::unrestricted(env, &name);
        for (key, value) in f {
            match key {
                "regions" => {
                    let mut allowed = vec![false; env.regions.len()];
                    for item in expect_seq(value, "a class's regions")? {
                        let r = expect_str(item, "a class's region")?;
                        if let Some(id) = env.region(r) {
                            allowed[id.index()] = true;
                        } else if let Some(g) = env.groups.iter().find(|g| g.name == r) {
                            for id in &g.regions {
                                allowed[id.index()] = true;
                            }
                        } else {
                            return Err(MissionError::at(
                                item.pos,
                                format!("unknown region or group '{r}' in the regions of {what}"),
                            )
                            .help(
                                suggest(
                                    r,
                                    env.regions
                                        .iter()
                                        .map(|x| x.name.as_str())
                                        .chain(env.groups.iter().map(|g| g.name.as_str())),
                                )
                                .or_else(|| env.explain_unknown(r)),
                            ));
                        }
                    }
                    class.regions = allowed;
                }
                "cost_factor" => {
                    class.cost_factor = positive_fixed(value, "a cost_factor")?;
                }
                _ => {}
            }
        }
        // Edges after regions, so that they can be checked against them.
        if let Some((_, value)) = fields(
            expect_map(v, &what)?,
            &["regions", "edges", "cost_factor"],
            &what,
        )?
        .into_iter()
        .find(|(key, _)| *key == "edges")
        {
            for item in expect_seq(value, "a class's edges")? {
                let allowed = &class.regions;
                let may = |part: &Node, id: RegionId| {
                    if allowed[id.index()] {
                        return Ok(());
                    }
                    let name = &env.regions[id.index()].name;
                    Err(MissionError::at(
                        part.pos,
                        format!("the edge of {what} reaches '{name}', where its robots may not be"),
                    )
                    .help(Some(format!("add '{name}' to the regions of {what}"))))
                };
                let (a, b, cost) = edge_item(env, item, &format!("an edge of {what}"), &may)?;
                if class
                    .edges
                    .iter()
                    .any(|&(x, y, _)| (x, y) == (a, b) || (x, y) == (b, a))
                {
                    return Err(MissionError::at(
                        item.pos,
                        format!(
                            "the edge between '{}' and '{}' is given twice in {what}",
                            env.regions[a.index()].name,
                            env.regions[b.index()].name
                        ),
                    ));
                }
                class.edges.push((a, b, cost));
            }
        }
        class.build_adjacency(env);
        let dearest = class
            .adjacency
            .iter()
            .flatten()
            .map(|&(_, c)| c)
            .max()
            .unwrap_or(0);
        if dearest > MAX_MOVE_COST {
            return Err(MissionError::at(
                k.pos,
                format!(
                    "a move of {what} (an edge's cost times the cost_factor) costs more than 10^12, the most supported"
                ),
            ));
        }
        if name == DEFAULT_CLASS {
            out[0] = class;
        } else {
            out.push(class);
        }
    }
    Ok(out)
}

fn ring(node: &Node, what: &str) -> Result<Vec<[f64; 2]>, MissionError> {
    let mut pts = expect_seq(node, what)?
        .iter()
        .map(|p| match &p.value {
            // GeoJSON positions may carry a third coordinate.
            Value::Seq(xs) if xs.len() >= 2 => Ok([
                number(&xs[0], "a coordinate")?,
                number(&xs[1], "a coordinate")?,
            ]),
            _ => Err(MissionError::at(
                p.pos,
                format!("{what} must list [x, y] points"),
            )),
        })
        .collect::<Result<Vec<_>, _>>()?;
    if pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    if pts.len() < 3 {
        return Err(MissionError::at(
            node.pos,
            format!("{what} needs at least 3 distinct points"),
        ));
    }
    Ok(pts)
}

/// A GeoJSON FeatureCollection of polygons, each with a `name` property.
fn parse_geojson(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
    tolerance: f64,
    costs: crate::polygons::Costs,
) -> Result<Environment, MissionError> {
    let file = expect_str(node, "the GeoJSON file")?;
    let at = |p: Pos, msg: String| {
        MissionError::at(
            node.pos,
            format!("in '{file}' at line {}, column {}: {msg}", p.line, p.column),
        )
    };
    let bytes = load(file).map_err(|e| MissionError::at(node.pos, e))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| MissionError::at(node.pos, format!("'{file}' is not UTF-8 text")))?;
    let doc = yaml::parse(&text).map_err(|e| at(e.pos, e.message))?;
    let field = |n: &Node, key: &str| -> Option<Node> {
        match &n.value {
            Value::Map(items) => items
                .iter()
                .find(|(k, _)| k.as_str() == Some(key))
                .map(|(_, v)| v.clone()),
            _ => None,
        }
    };
    if field(&doc, "type").as_ref().and_then(Node::as_str) != Some("FeatureCollection") {
        return Err(at(doc.pos, "expected a FeatureCollection".into()));
    }
    let features = field(&doc, "features")
        .ok_or_else(|| at(doc.pos, "the collection has no 'features'".into()))?;
    let mut named: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    let mut seen: rustc_hash::FxHashSet<String> = Default::default();
    for f in expect_seq(&features, "features").map_err(|e| at(features.pos, e.message))? {
        let props = field(f, "properties")
            .ok_or_else(|| at(f.pos, "a feature has no 'properties'".into()))?;
        let name = field(&props, "name")
            .and_then(|n| n.as_str().map(str::to_owned))
            .ok_or_else(|| at(props.pos, "a feature has no 'name' property".into()))?;
        if !seen.insert(name.clone()) {
            return Err(at(f.pos, format!("two features are named '{name}'")));
        }
        check_name(props.pos, &name, "the region").map_err(|e| at(props.pos, e.message))?;
        let geometry = field(f, "geometry")
            .ok_or_else(|| at(f.pos, format!("the feature '{name}' has no geometry")))?;
        if field(&geometry, "type").as_ref().and_then(Node::as_str) != Some("Polygon") {
            return Err(at(
                geometry.pos,
                format!("the feature '{name}' is not a Polygon"),
            ));
        }
        let coords = field(&geometry, "coordinates").ok_or_else(|| {
            at(
                geometry.pos,
                format!("the polygon '{name}' has no coordinates"),
            )
        })?;
        let rings = expect_seq(&coords, "coordinates").map_err(|e| at(coords.pos, e.message))?;
        let outer = rings
            .first()
            .ok_or_else(|| at(coords.pos, format!("the polygon '{name}' has no ring")))?;
        named.push((
            name,
            ring(outer, "a polygon ring").map_err(|e| at(e.pos.unwrap_or(outer.pos), e.message))?,
        ));
    }
    if named.is_empty() {
        return Err(at(features.pos, "the collection has no polygon".into()));
    }
    if named.len() > u16::MAX as usize {
        return Err(at(
            features.pos,
            format!("at most {} regions are supported", u16::MAX),
        ));
    }
    crate::polygons::partition(named, tolerance, costs)
        .map_err(|e| MissionError::at(node.pos, format!("in '{file}': {e}")))
}

/// A free-space polygon with holes, split into triangles.
fn parse_free_space(
    node: &Node,
    costs: crate::polygons::Costs,
) -> Result<Environment, MissionError> {
    let f = fields(
        expect_map(node, "free_space")?,
        &["polygon", "holes"],
        "free_space",
    )?;
    let get = |key: &str| f.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    let outer = ring(
        get("polygon").ok_or_else(|| MissionError::at(node.pos, "free_space needs a 'polygon'"))?,
        "the polygon",
    )?;
    let holes = match get("holes") {
        Some(h) => expect_seq(h, "holes")?
            .iter()
            .map(|r| ring(r, "a hole"))
            .collect::<Result<Vec<_>, _>>()?,
        None => Vec::new(),
    };
    if outer.len() + holes.iter().map(Vec::len).sum::<usize>() > 100_000 {
        return Err(MissionError::at(
            node.pos,
            "the free space has more than 100,000 vertices",
        ));
    }
    crate::polygons::triangulate(&outer, &holes, costs).map_err(|e| MissionError::at(node.pos, e))
}

/// A ROS map_server map: its yaml (image, resolution, origin, thresholds,
/// negate) and the PGM image it names, relative to the yaml.
fn parse_ros(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<crate::grid::Grid, MissionError> {
    let name = expect_str(node, "the ROS map")?;
    let at = |msg: String| MissionError::at(node.pos, format!("in the ROS map '{name}': {msg}"));
    let bytes = load(name).map_err(|e| MissionError::at(node.pos, e))?;
    let text = String::from_utf8(bytes).map_err(|_| at("the yaml is not UTF-8 text".into()))?;
    let doc = yaml::parse(&text).map_err(|e| {
        at(format!(
            "line {}, column {}: {}",
            e.pos.line, e.pos.column, e.message
        ))
    })?;
    let items = match &doc.value {
        Value::Map(items) => items,
        _ => return Err(at("the yaml must be a mapping".into())),
    };
    let get = |key: &str| {
        items
            .iter()
            .find(|(k, _)| k.as_str() == Some(key))
            .map(|(_, v)| v)
    };
    let num = |key: &str| -> Result<f64, MissionError> {
        let v = get(key).ok_or_else(|| at(format!("'{key}' is missing")))?;
        v.as_str()
            .and_then(|t| t.trim().parse::<f64>().ok())
            .filter(|x| x.is_finite())
            .ok_or_else(|| at(format!("'{key}' must be a number")))
    };
    let image = get("image")
        .and_then(Node::as_str)
        .ok_or_else(|| at("'image' is missing".into()))?;
    let resolution = num("resolution")?;
    if resolution <= 0.0 {
        return Err(at("'resolution' must be greater than 0".into()));
    }
    let origin = match get("origin").map(|o| &o.value) {
        Some(Value::Seq(xs)) if xs.len() >= 2 => {
            let c = |n: &Node| {
                n.as_str()
                    .and_then(|t| t.trim().parse::<f64>().ok())
                    .filter(|x| x.is_finite())
            };
            match (c(&xs[0]), c(&xs[1])) {
                (Some(x), Some(y)) => [x, y],
                _ => return Err(at("'origin' must be [x, y, yaw] numbers".into())),
            }
        }
        _ => return Err(at("'origin' must be [x, y, yaw]".into())),
    };
    let negate = match get("negate").and_then(Node::as_str) {
        None | Some("0") | Some("false") => false,
        Some("1") | Some("true") => true,
        Some(other) => return Err(at(format!("'negate' must be 0 or 1, found '{other}'"))),
    };
    let t = crate::grid::RosThresholds {
        occupied: num("occupied_thresh")?,
        free: num("free_thresh")?,
        negate,
    };
    if !(0.0..=1.0).contains(&t.free) || !(0.0..=1.0).contains(&t.occupied) || t.free > t.occupied {
        return Err(at(
            "the thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1".into(),
        ));
    }
    // The image is relative to the yaml.
    let image_path = if image.starts_with('/') {
        image.to_owned()
    } else {
        match name.rfind('/') {
            Some(i) => format!("{}/{image}", &name[..i]),
            None => image.to_owned(),
        }
    };
    let pixels = load(&image_path).map_err(&at)?;
    crate::grid::ros_grid(&pixels, resolution, origin, t)
        .map_err(|e| at(format!("the image '{image}': {e}")))
}

fn parse_grid(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Environment, MissionError> {
    let f = fields(
        expect_map(node, "the grid")?,
        &["map", "ros", "block", "connectivity", "names"],
        "the grid",
    )?;
    let get = |key: &str| f.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    let (map_node, grid) = match (get("map"), get("ros")) {
        (Some(m), None) => {
            let name = expect_str(m, "the map")?;
            let bytes = load(name).map_err(|e| MissionError::at(m.pos, e))?;
            let text = String::from_utf8(bytes)
                .map_err(|_| MissionError::at(m.pos, format!("the map '{name}' is not text")))?;
            let grid = crate::grid::parse_movingai(&text).map_err(|e| {
                MissionError::at(
                    m.pos,
                    format!(
                        "in the map '{name}', line {}, column {}: {}",
                        e.line, e.column, e.message
                    ),
                )
            })?;
            (m, grid)
        }
        (None, Some(r)) => (r, parse_ros(r, load)?),
        (Some(_), Some(r)) => {
            return Err(MissionError::at(
                r.pos,
                "give either 'map' (MovingAI) or 'ros' (map_server yaml), not both",
            ))
        }
        (None, None) => {
            return Err(MissionError::at(
                node.pos,
                "the grid needs a 'map' (MovingAI .map) or a 'ros' (map_server .yaml) file",
            ))
        }
    };
    let name = expect_str(map_node, "the map")?;
    let block = match get("block") {
        Some(b) => match b.as_str().and_then(|t| t.parse::<usize>().ok()) {
            Some(k) if (1..=1024).contains(&k) => k,
            _ => {
                return Err(MissionError::at(
                    b.pos,
                    "block must be a whole number of cells from 1 to 1024",
                ))
            }
        },
        None => 1,
    };
    let connectivity = match get("connectivity") {
        Some(c) => match c.as_str() {
            Some("4") => 4,
            Some("8") => 8,
            _ => return Err(MissionError::at(c.pos, "connectivity must be 4 or 8")),
        },
        None => 4,
    };
    let mut env = crate::grid::environment(
        &grid,
        crate::grid::GridOptions {
            block,
            connectivity,
        },
    );
    // Names for cells: `names: {dock: c0_0}` renames a cell's region.
    if let Some(names) = get("names") {
        for (k, v) in expect_map(names, "names")? {
            let new = expect_str(k, "a name")?;
            check_name(k.pos, new, "the name")?;
            let id = region_ref(&env, v, &format!("the name '{new}'"))?;
            if env.region(new).is_some() {
                return Err(MissionError::at(
                    k.pos,
                    format!("'{new}' is already the name of a region"),
                ));
            }
            env.regions[id.index()].name = new.to_owned();
            env.reindex();
        }
    }
    if env.regions.is_empty() {
        return Err(MissionError::at(
            map_node.pos,
            format!("the map '{name}' has no free cell (or no block whose cells are all free)"),
        ));
    }
    if env.regions.len() > u16::MAX as usize {
        return Err(MissionError::at(
            map_node.pos,
            format!(
                "the map gives {} regions; at most {} are supported (use a larger block)",
                env.regions.len(),
                u16::MAX
            ),
        ));
    }
    Ok(env)
}

fn parse_environment(
    node: &Node,
    load: &dyn Fn(&str) -> Result<Vec<u8>, String>,
) -> Result<Environment, MissionError> {
    let f = fields(
        expect_map(node, "the environment")?,
        &[
            "regions",
            "edges",
            "groups",
            "grid",
            "geojson",
            "free_space",
            "tolerance",
            "costs",
        ],
        "the environment",
    )?;
    let get = |key: &str| f.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    let sources: Vec<(&str, &Node)> = ["regions", "grid", "geojson", "free_space"]
        .iter()
        .filter_map(|&k| get(k).map(|v| (k, v)))
        .collect();
    if sources.len() > 1 {
        return Err(MissionError::at(
            sources[1].1.pos,
            format!(
                "the environment has both '{}' and '{}'; give one",
                sources[0].0, sources[1].0
            ),
        ));
    }
    let polygon_source = get("geojson").or(get("free_space"));
    if polygon_source.is_none() {
        for key in ["tolerance", "costs"] {
            if let Some(v) = get(key) {
                return Err(MissionError::at(
                    v.pos,
                    format!("'{key}' applies to geojson and free_space environments"),
                ));
            }
        }
    }
    if let Some(src) = polygon_source {
        let tolerance = match get("tolerance") {
            Some(t) => {
                let x = number(t, "tolerance")?;
                if x < 0.0 {
                    return Err(MissionError::at(t.pos, "tolerance must not be negative"));
                }
                x
            }
            None => 1e-6,
        };
        let costs = match get("costs").map(|c| (c, c.as_str())) {
            None => crate::polygons::Costs::Unit,
            Some((_, Some("unit"))) => crate::polygons::Costs::Unit,
            Some((_, Some("distance"))) => crate::polygons::Costs::Distance,
            Some((c, _)) => {
                return Err(MissionError::at(
                    c.pos,
                    "costs must be 'unit' or 'distance'",
                ))
            }
        };
        if get("edges").is_some() {
            return Err(MissionError::at(
                src.pos,
                "adjacency comes from the polygons; remove 'edges'",
            ));
        }
        let mut env = if get("geojson").is_some() {
            parse_geojson(src, load, tolerance, costs)?
        } else {
            parse_free_space(src, costs)?
        };
        if let Some(groups) = get("groups") {
            parse_groups(&mut env, groups)?;
        }
        return Ok(env);
    }
    if let Some(grid) = get("grid") {
        if let Some(other) = get("edges") {
            return Err(MissionError::at(
                other.pos,
                "an environment with a grid takes its regions and edges from the map",
            ));
        }
        let mut env = parse_grid(grid, load)?;
        if let Some(groups) = get("groups") {
            parse_groups(&mut env, groups)?;
        }
        return Ok(env);
    }
    let regions_node = get("regions")
        .ok_or_else(|| MissionError::at(node.pos, "the environment has no 'regions'"))?;
    let mut env = Environment::new(Vec::new(), Vec::new(), None);
    let region_items = expect_seq(regions_node, "regions")?;
    if region_items.len() > u16::MAX as usize {
        return Err(MissionError::at(
            regions_node.pos,
            format!(
                "the environment lists {} regions; at most {} are supported",
                region_items.len(),
                u16::MAX
            ),
        ));
    }
    let mut seen: rustc_hash::FxHashSet<String> = Default::default();
    for item in region_items {
        let (name_node, region) = match &item.value {
            Value::Scalar { text, .. } => (
                item,
                Region {
                    name: text.clone(),
                    stay: true,
                    polygon: None,
                    at: None,
                },
            ),
            Value::Map(items) => {
                let f = fields(items, &["name", "stay", "polygon", "at"], "a region")?;
                let name_node = f
                    .iter()
                    .find(|(k, _)| *k == "name")
                    .map(|(_, v)| *v)
                    .ok_or_else(|| MissionError::at(item.pos, "a region needs a name"))?;
                let mut r = Region {
                    name: expect_str(name_node, "a region's name")?.to_owned(),
                    stay: true,
                    polygon: None,
                    at: None,
                };
                for (k, v) in f {
                    match k {
                        "stay" => r.stay = boolean(v, "stay")?,
                        "at" => r.at = Some(point(v, "at")?),
                        "polygon" => {
                            let pts = expect_seq(v, "a polygon")?
                                .iter()
                                .map(|p| point(p, "a polygon vertex"))
                                .collect::<Result<Vec<_>, _>>()?;
                            if pts.len() < 3 {
                                return Err(MissionError::at(
                                    v.pos,
                                    "a polygon needs at least 3 vertices",
                                ));
                            }
                            r.polygon = Some(pts);
                        }
                        _ => {}
                    }
                }
                (name_node, r)
            }
            Value::Seq(_) => {
                return Err(MissionError::at(
                    item.pos,
                    "a region is a name or a mapping with a name",
                ))
            }
        };
        if region.name.is_empty() {
            return Err(MissionError::at(
                name_node.pos,
                "a region name cannot be empty",
            ));
        }
        check_name(name_node.pos, &region.name, "the region")?;
        if !seen.insert(region.name.clone()) {
            return Err(MissionError::at(
                name_node.pos,
                format!("the region '{}' is defined twice", region.name),
            ));
        }
        env.regions.push(region);
    }
    env.reindex();
    if env.regions.is_empty() {
        return Err(MissionError::at(
            regions_node.pos,
            "the environment needs at least one region",
        ));
    }
    if env.regions.len() > u16::MAX as usize {
        return Err(MissionError::at(
            regions_node.pos,
            format!("at most {} regions are supported", u16::MAX),
        ));
    }
    env.adjacency = vec![Vec::new(); env.regions.len()];
    if let Some(edges) = get("edges") {
        for item in expect_seq(edges, "edges")? {
            let (a, b, cost) = edge_item(&env, item, "an edge", &|_, _| Ok(()))?;
            if env.adjacency[a.index()].iter().any(|(r, _)| *r == b) {
                return Err(MissionError::at(
                    item.pos,
                    format!(
                        "the edge between '{}' and '{}' is given twice",
                        env.regions[a.index()].name,
                        env.regions[b.index()].name
                    ),
                ));
            }
            env.adjacency[a.index()].push((b, cost));
            env.adjacency[b.index()].push((a, cost));
            env.edges.push((a, b, cost));
        }
    }
    for adj in &mut env.adjacency {
        adj.sort_unstable();
    }
    if let Some(groups) = get("groups") {
        parse_groups(&mut env, groups)?;
    }
    Ok(env)
}

/// One edge `[a, b]` or `[a, b, cost]`: its ends (each checked by `may`)
/// and its cost in thousandths.
fn edge_item(
    env: &Environment,
    item: &Node,
    what: &str,
    may: &dyn Fn(&Node, RegionId) -> Result<(), MissionError>,
) -> Result<(RegionId, RegionId, u64), MissionError> {
    let parts = expect_seq(item, "an edge")?;
    if !(2..=3).contains(&parts.len()) {
        return Err(MissionError::at(
            item.pos,
            "an edge is [region, region] or [region, region, cost]",
        ));
    }
    let a = region_ref(env, &parts[0], what)?;
    may(&parts[0], a)?;
    let b = region_ref(env, &parts[1], what)?;
    may(&parts[1], b)?;
    if a == b {
        return Err(MissionError::at(
            item.pos,
            format!(
                "the edge joins '{}' to itself; staying is allowed unless the region says stay: false",
                env.regions[a.index()].name
            ),
        ));
    }
    let cost = match parts.get(2) {
        Some(c) => positive_fixed(c, "an edge's cost")?,
        None => COST_SCALE,
    };
    Ok((a, b, cost))
}

fn parse_groups(env: &mut Environment, groups: &Node) -> Result<(), MissionError> {
    for (k, v) in expect_map(groups, "groups")? {
        let name = expect_str(k, "a group name")?.to_owned();
        check_name(k.pos, &name, "the group")?;
        if env.region(&name).is_some() {
            return Err(MissionError::at(
                k.pos,
                format!("the group '{name}' has the name of a region"),
            ));
        }
        if env.groups.iter().any(|g| g.name == name) {
            return Err(MissionError::at(
                k.pos,
                format!("the group '{name}' is defined twice"),
            ));
        }
        let mut regions = Vec::new();
        for r in expect_seq(v, "a group")? {
            let id = region_ref(env, r, &format!("the group '{name}'"))?;
            if !regions.contains(&id) {
                regions.push(id);
            }
        }
        regions.sort_unstable();
        env.groups.push(Group { name, regions });
    }

    Ok(())
}
