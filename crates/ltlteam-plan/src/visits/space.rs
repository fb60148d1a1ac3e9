//! What the tours and the rounds share: where each robot may be, the
//! metrics per class and allowed regions, the region of an atom nearest
//! the robots it counts, and the outcome of a walk of visits.

use crate::model::atoms::{Atom, Who};
use crate::model::distances::{Distances, UNREACHABLE};
use crate::outcome::Walk;
use ltlteam_env::Mission;
use rustc_hash::FxHashMap;

/// What the tours give.
pub enum Toured {
    /// A plan: the team's prefix to its resting configuration, the cycle,
    /// their costs; and the lower bound (millionths) for every team run.
    Plan(Walk, u128),
    /// No plan exists: a robot starts where the task forbids it, or an
    /// atom to visit holds nowhere a robot it counts can get to without
    /// entering a forbidden region. The reason is a sentence.
    Never(String),
}

/// Where each robot may be: its class's regions, none that a `G !a` of
/// `never` makes true for it.
pub(crate) fn allowed_of(mission: &Mission, never: &[Atom]) -> Vec<Vec<bool>> {
    let n = mission.robots.len();
    let regions = mission.environment.regions.len();
    let mut never_any = vec![false; regions];
    let mut never_class = vec![vec![false; regions]; mission.classes.len()];
    let mut never_robot = vec![Vec::new(); n];
    for a in never {
        for &r in &a.regions {
            match a.who {
                Who::Anyone => never_any[r] = true,
                Who::Class(c) => never_class[c.index()][r] = true,
                Who::Robot(i) => never_robot[i].push(r),
            }
        }
    }
    (0..n)
        .map(|i| {
            let c = mission.robots[i].class.index();
            let mut row: Vec<bool> = (0..regions)
                .map(|r| mission.classes[c].regions[r] && !never_any[r] && !never_class[c][r])
                .collect();
            for &r in &never_robot[i] {
                row[r] = false;
            }
            row
        })
        .collect()
}

/// The outcome for a robot that starts where the task forbids it, if one
/// does.
pub(crate) fn forbidden_start(mission: &Mission, allowed: &[Vec<bool>]) -> Option<Toured> {
    let env = &mission.environment;
    let i = (0..mission.robots.len()).find(|&i| !allowed[i][mission.robots[i].start.index()])?;
    let at = mission.robots[i].start.index();
    Some(Toured::Never(format!(
        "the robot '{}' starts in {}, where the task forbids it (G !…)",
        mission.robots[i].name, env.regions[at].name
    )))
}

/// The sentence for a visit that never holds.
pub(crate) fn never(name: &str) -> Toured {
    Toured::Never(format!(
        "'{name}' never holds: no robot it counts can get there without entering a region the task forbids"
    ))
}

/// One metric per class and allowed regions.
pub(crate) struct Metrics {
    pub(crate) list: Vec<Distances>,
    /// Each metric's first robot.
    pub(crate) first: Vec<usize>,
    /// Each robot's metric.
    pub(crate) of: Vec<usize>,
}

impl Metrics {
    pub(crate) fn new(mission: &Mission, allowed: &[Vec<bool>]) -> Metrics {
        let mut m = Metrics {
            list: Vec::new(),
            first: Vec::new(),
            of: Vec::with_capacity(allowed.len()),
        };
        for (i, row) in allowed.iter().enumerate() {
            let c = mission.robots[i].class.index();
            let same = |j: usize| mission.robots[j].class.index() == c && allowed[j] == *row;
            let k = match m.first.iter().position(|&j| same(j)) {
                Some(k) => k,
                None => {
                    let adjacency = &mission.classes[c].adjacency;
                    m.list
                        .push(Distances::with_adjacency(adjacency, row.clone()));
                    m.first.push(i);
                    m.list.len() - 1
                }
            };
            m.of.push(k);
        }
        m
    }
}

/// The region of an atom nearest the starts of the robots it counts.
pub(crate) struct Nearest<'a> {
    mission: &'a Mission,
    allowed: &'a [Vec<bool>],
    metrics: &'a Metrics,
    starts: &'a [usize],
    /// Per metric, the field from its robots' starts.
    near: Vec<Option<Box<[u32]>>>,
    /// Per robot, the field from its start.
    own: FxHashMap<usize, Box<[u32]>>,
}

impl<'a> Nearest<'a> {
    pub(crate) fn new(
        mission: &'a Mission,
        allowed: &'a [Vec<bool>],
        metrics: &'a Metrics,
        starts: &'a [usize],
    ) -> Nearest<'a> {
        Nearest {
            mission,
            allowed,
            metrics,
            starts,
            near: vec![None; metrics.list.len()],
            own: FxHashMap::default(),
        }
    }

    /// The nearest region of `atom` not `skip`ped that a robot it counts
    /// may be in and reach.
    pub(crate) fn region(&mut self, atom: &Atom, skip: &dyn Fn(usize) -> bool) -> Option<usize> {
        let n = self.starts.len();
        let counted: Vec<usize> = (0..n).filter(|&i| atom.counts(self.mission, i)).collect();
        let mut best: Option<(u32, usize)> = None;
        for &r in &atom.regions {
            if skip(r) {
                continue;
            }
            for &i in &counted {
                if !self.allowed[i][r] {
                    continue;
                }
                let m = self.metrics.of[i];
                let d = match atom.who {
                    Who::Robot(_) => {
                        let (metrics, starts) = (self.metrics, self.starts);
                        self.own
                            .entry(i)
                            .or_insert_with(|| metrics.list[m].field(&[starts[i]]))[r]
                    }
                    _ => {
                        let (metrics, starts) = (self.metrics, self.starts);
                        let field = self.near[m].get_or_insert_with(|| {
                            let own: Vec<usize> = (0..n)
                                .filter(|&j| metrics.of[j] == m)
                                .map(|j| starts[j])
                                .collect();
                            metrics.list[m].field(&own)
                        });
                        field[r]
                    }
                };
                if d != UNREACHABLE && best.is_none_or(|b| (d, r) < b) {
                    best = Some((d, r));
                }
            }
        }
        best.map(|(_, r)| r)
    }
}
