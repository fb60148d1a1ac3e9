//! What the task's atoms mean: a region or a group (`q`: some robot is
//! there), a robot's place (`R@q`), a class's place (`C@q`), and counts
//! (`q>=n`, `C@q>=n`: at least n distinct robots there).
//!
//! A task with more atoms than an automaton holds has its conjunctions of
//! atoms taken as single atoms ([`crate::model::relabel`]): such a compound atom
//! is named `(a ∧ b ∧ …)` after its parts and holds when all of them do.

use ltlteam_env::{suggest, ClassId, Mission};

/// Whose presence an atom asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Who {
    /// Any robot.
    Anyone,
    /// This robot (an index into the mission's robots).
    Robot(usize),
    /// Any robot of this class.
    Class(ClassId),
}

/// The meaning of an atom: at least `at_least` distinct robots of `who`
/// are in `regions`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Atom {
    /// Whose presence counts.
    pub who: Who,
    /// The regions (sorted).
    pub regions: Vec<usize>,
    /// How many robots, at least 1.
    pub at_least: usize,
    /// For a compound atom, its parts (each a plain atom), all of which
    /// must hold; then `who` is anyone, `regions` the parts' regions and
    /// `at_least` 1. Empty for a plain atom.
    pub parts: Vec<Atom>,
}

/// The name of the compound atom of the plain atoms `names`.
pub fn compound_name(names: &[&str]) -> String {
    format!("({})", names.join(" ∧ "))
}

/// The parts of a compound atom's name, if it is one.
pub fn compound_parts(name: &str) -> Option<Vec<&str>> {
    let inner = name.strip_prefix('(')?.strip_suffix(')')?;
    inner.contains(" ∧ ").then(|| inner.split(" ∧ ").collect())
}

/// Why an atom means nothing in this mission: a sentence and a hint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AtomError {
    /// What is wrong.
    pub message: String,
    /// A suggestion, if one helps.
    pub suggestion: Option<String>,
}

fn places(mission: &Mission, name: &str) -> Option<Vec<usize>> {
    let env = &mission.environment;
    if let Some(r) = env.region(name) {
        return Some(vec![r.index()]);
    }
    env.groups
        .iter()
        .find(|g| g.name == name)
        .map(|g| g.regions.iter().map(|r| r.index()).collect())
}

fn place_names(mission: &Mission) -> impl Iterator<Item = &str> {
    let env = &mission.environment;
    env.regions
        .iter()
        .map(|r| r.name.as_str())
        .chain(env.groups.iter().map(|g| g.name.as_str()))
}

/// Reads an atom's name.
pub fn resolve(mission: &Mission, name: &str) -> Result<Atom, AtomError> {
    if let Some(names) = compound_parts(name).filter(|_| places(mission, name).is_none()) {
        let parts = names
            .iter()
            .map(|n| resolve_plain(mission, n))
            .collect::<Result<Vec<Atom>, AtomError>>()?;
        let mut regions: Vec<usize> = parts
            .iter()
            .flat_map(|a| a.regions.iter().copied())
            .collect();
        regions.sort_unstable();
        regions.dedup();
        return Ok(Atom {
            who: Who::Anyone,
            regions,
            at_least: 1,
            parts,
        });
    }
    resolve_plain(mission, name)
}

fn resolve_plain(mission: &Mission, name: &str) -> Result<Atom, AtomError> {
    let err = |message: String, suggestion: Option<String>| AtomError {
        message,
        suggestion,
    };
    let (head, at_least) = match name.split_once(">=") {
        None => (name, 1),
        Some((head, digits)) => {
            let n: usize = match digits.parse() {
                Ok(n) if digits.bytes().all(|b| b.is_ascii_digit()) => n,
                _ => {
                    return Err(err(
                        format!("'{name}': the count after '>=' must be a whole number"),
                        None,
                    ))
                }
            };
            if n == 0 {
                return Err(err(
                    format!("'{name}' counts at least 0 robots, which always holds"),
                    Some(format!(
                        "write 'true', or a count of 1 or more: '{head}>=1'"
                    )),
                ));
            }
            (head, n)
        }
    };
    let (who, place) = match head.split_once('@') {
        None => (Who::Anyone, head),
        Some((who_name, place)) => {
            let who = if let Some(i) = mission.robots.iter().position(|r| r.name == who_name) {
                if name.contains(">=") {
                    return Err(err(
                        format!(
                            "'{name}' counts a single robot: '{who_name}' is a robot, and a robot is in one place"
                        ),
                        Some(format!("write '{who_name}@{place}'")),
                    ));
                }
                Who::Robot(i)
            } else if let Some(c) = mission.classes.iter().position(|c| c.name == who_name) {
                Who::Class(ClassId(c as u32))
            } else {
                let names = mission
                    .robots
                    .iter()
                    .map(|r| r.name.as_str())
                    .chain(mission.classes.iter().map(|c| c.name.as_str()));
                return Err(err(
                    format!("'{who_name}' in the atom '{name}' is neither a robot nor a class"),
                    suggest(who_name, names),
                ));
            };
            (who, place)
        }
    };
    let Some(regions) = places(mission, place) else {
        let message = if place.len() == name.len() {
            format!("'{name}' in the task is neither a region nor a group")
        } else {
            format!("'{place}' in the atom '{name}' is neither a region nor a group")
        };
        let hint = mission
            .environment
            .explain_unknown(place)
            .or_else(|| suggest(place, place_names(mission)));
        return Err(err(message, hint));
    };
    let mut regions = regions;
    regions.sort_unstable();
    regions.dedup();
    Ok(Atom {
        who,
        regions,
        at_least,
        parts: Vec::new(),
    })
}

/// Whether the atom can ever hold in this mission, and if not why (a
/// phrase naming it).
pub fn never_holds(mission: &Mission, name: &str, atom: &Atom) -> Option<String> {
    if let Some(names) = compound_parts(name) {
        return names
            .iter()
            .zip(&atom.parts)
            .find_map(|(n, a)| never_holds(mission, n, a));
    }
    let eligible: Vec<usize> = (0..mission.robots.len())
        .filter(|&i| atom.counts(mission, i))
        .collect();
    if eligible.is_empty() {
        if let Who::Class(c) = atom.who {
            return Some(format!(
                "'{name}' never holds: the team has no robot of the class '{}'",
                mission.classes[c.index()].name
            ));
        }
    }
    let enterable: Vec<usize> = atom
        .regions
        .iter()
        .copied()
        .filter(|&r| eligible.iter().any(|&i| mission.class_of(i).regions[r]))
        .collect();
    if enterable.is_empty() {
        let whom = match atom.who {
            Who::Anyone => "no robot".to_owned(),
            Who::Robot(r) => format!("the robot '{}'", mission.robots[r].name),
            Who::Class(c) => format!(
                "no robot of the class '{}'",
                mission.classes[c.index()].name
            ),
        };
        return Some(format!("'{name}' never holds: {whom} may enter it"));
    }
    let capacity = enterable.len().min(eligible.len());
    if atom.at_least > capacity {
        return Some(format!(
            "'{name}' never holds: it needs {} robots there, and at most {capacity} can be",
            atom.at_least
        ));
    }
    None
}

impl Atom {
    /// Whether robot `i` (an index into the mission's robots) is one whose
    /// presence this atom counts.
    pub fn counts(&self, mission: &Mission, i: usize) -> bool {
        match self.who {
            Who::Anyone => true,
            Who::Robot(r) => r == i,
            Who::Class(c) => mission.robots[i].class == c,
        }
    }

    /// The plain atoms whose robots this one asks for: its parts, or
    /// itself.
    pub fn demands(&self) -> &[Atom] {
        if self.parts.is_empty() {
            std::slice::from_ref(self)
        } else {
            &self.parts
        }
    }

    /// Whether it is a compound atom.
    pub fn is_compound(&self) -> bool {
        !self.parts.is_empty()
    }

    /// Whether the atom holds with the robots at `regions` (robot order).
    pub fn holds(&self, mission: &Mission, regions: &[u32]) -> bool {
        if !self.parts.is_empty() {
            return self.parts.iter().all(|a| a.holds(mission, regions));
        }
        let count = regions
            .iter()
            .enumerate()
            .filter(|&(i, &r)| {
                self.counts(mission, i) && self.regions.binary_search(&(r as usize)).is_ok()
            })
            .count();
        count >= self.at_least
    }
}

/// The letter (bit `i` for `atoms[i]`) of the robots at `regions` (robot
/// order).
pub fn robots_letter(mission: &Mission, atoms: &[Atom], regions: &[u32]) -> u64 {
    atoms
        .iter()
        .enumerate()
        .filter(|(_, a)| a.holds(mission, regions))
        .fold(0, |l, (i, _)| l | 1 << i)
}
