//! The mission model: the workspace (regions, adjacency, groups), the
//! robots, their classes, the task and the objective, as the planner takes
//! them. Reading them from a file is [`crate::parse`]'s work.

use crate::error::suggest;
use crate::yaml::Pos;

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
        self.parse_formula(store, &self.task)
    }

    /// Parses a formula over this mission's names (a task given later, as
    /// a plan revision's) as [`Mission::parse_task`] reads the task.
    pub fn parse_formula(
        &self,
        store: &mut ltlteam_ltl::Store,
        text: &str,
    ) -> Result<ltlteam_ltl::FormulaId, ltlteam_ltl::ParseError> {
        ltlteam_ltl::parse_declared(store, text, self.syntax, &|w| self.declares(w))
            .map_err(|e| self.unknown_name(text, e))
    }

    /// A parse error at a word that begins with an upper-case letter and
    /// names nothing, when a name of the mission is near it: said as an
    /// unknown name with the near one, not as a matter of spelling.
    fn unknown_name(&self, text: &str, e: ltlteam_ltl::ParseError) -> ltlteam_ltl::ParseError {
        let word: String = text
            .get(e.offset()..)
            .unwrap_or("")
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !word.starts_with(|c: char| c.is_ascii_uppercase()) || self.declares(&word) {
            return e;
        }
        let names = self
            .environment
            .regions
            .iter()
            .map(|r| r.name.as_str())
            .chain(self.environment.groups.iter().map(|g| g.name.as_str()))
            .chain(self.robots.iter().map(|r| r.name.as_str()))
            .chain(self.classes.iter().map(|c| c.name.as_str()));
        match suggest(&word, names) {
            Some(near) => e.with_message(format!(
                "unknown name '{word}': no region, group, robot or class of the mission is so called; {near}"
            )),
            None => e,
        }
    }

    /// The class of robot `i`.
    pub fn class_of(&self, i: usize) -> &Class {
        &self.classes[self.robots[i].class.index()]
    }
}

#[cfg(test)]
mod tests {
    use crate::parse_mission;

    fn parsed(task: &str) -> Result<(), String> {
        let text = format!(
            "environment:\n  regions: [A, B, c]\n  edges: [[A, B], [B, c]]\nrobots:\n  - {{name: R1, start: A}}\ntask: \"{task}\"\n"
        );
        let m = parse_mission(&text).expect("a mission");
        let mut store = ltlteam_ltl::Store::new();
        m.parse_task(&mut store)
            .map(|_| ())
            .map_err(|e| e.message().to_owned())
    }

    #[test]
    fn an_upper_case_typo_is_an_unknown_name_with_the_near_one() {
        assert_eq!(parsed("G F B & G F c"), Ok(()));
        let e = parsed("G F Bb").unwrap_err();
        assert!(
            e.starts_with("unknown name 'Bb'") && e.contains("did you mean 'B'?"),
            "{e}"
        );
        // Far from every name: the spelling rule, with the quotes to use.
        let e = parsed("G F Zebra").unwrap_err();
        assert!(e.contains("atoms begin with a lowercase letter"), "{e}");
    }
}
