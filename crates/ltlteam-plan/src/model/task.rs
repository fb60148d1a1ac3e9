//! The task prepared for the search: the automaton (translated, or given and
//! checked against the task) and what each of its atoms means for the team.

use crate::model::atoms;
use crate::model::team::TeamSpec;
use crate::outcome::PlanError;
use ltlteam_automata::{Buchi, Translator};
use ltlteam_env::{LassoMode, Mission};
use ltlteam_ltl::Store;

/// The task's automaton and what each of its atoms means.
pub struct TaskModel {
    /// The automaton.
    pub automaton: Buchi,
    /// `atom_regions[i]`: the regions atom `i` is about.
    pub atom_regions: Vec<Vec<usize>>,
    /// `atoms[i]`: the meaning of atom `i`.
    pub atoms: Vec<atoms::Atom>,
    /// For each robot, whether the task (or the automaton) names it.
    pub named: Vec<bool>,
    /// Whether the cheapest lasso of the product with this automaton is
    /// the objective (docs/plan-format.md): the automaton of
    /// [`crate::model::marks`], one of a single state, or any with `lasso:
    /// accepting` (the paper's cut, defined on the product).
    pub exact: bool,
}

impl TaskModel {
    /// The team the task is planned on: robots the task names in blocks of
    /// their own.
    pub fn team<'m>(&self, mission: &'m Mission) -> TeamSpec<'m> {
        TeamSpec::new(mission, &self.atoms, &self.named)
    }
}

fn find_offset(task: &str, name: &str) -> Option<usize> {
    let bytes = task.as_bytes();
    let mut from = 0;
    while let Some(i) = task[from..].find(name) {
        let at = from + i;
        let before = at.checked_sub(1).map(|j| bytes[j] as char);
        let after = bytes.get(at + name.len()).map(|&b| b as char);
        let word = |c: Option<char>| c.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
        if !word(before) && !word(after) {
            return Some(at);
        }
        from = at + name.len();
    }
    None
}

/// Parses the task, checks its atoms and builds (or takes) its automaton.
pub fn task_model(mission: &Mission, automaton: Option<Buchi>) -> Result<TaskModel, PlanError> {
    task_model_of(mission, automaton, false)
}

/// Checks that `given` accepts only words of the task `f`: its product
/// with the automaton of the task's negation must be empty; otherwise the
/// error names a word of that product.
fn check_automaton(
    store: &mut Store,
    f: ltlteam_ltl::FormulaId,
    given: &Buchi,
) -> Result<(), PlanError> {
    let not_f = store.not(f);
    let negation = Translator::new()
        .translate(store, not_f)
        .map_err(PlanError::Translate)?;
    let mut atoms = given.atoms.clone();
    for a in &negation.atoms {
        if !atoms.contains(a) {
            atoms.push(a.clone());
        }
    }
    let (Some(g), Some(n)) = (given.with_atoms(&atoms), negation.with_atoms(&atoms)) else {
        return Err(PlanError::AutomatonMismatch {
            word: format!(
                "words over {} atoms, more than can be compared",
                atoms.len()
            ),
        });
    };
    let Some((prefix, cycle)) = ltlteam_automata::intersection_witness(&g, &n) else {
        return Ok(());
    };
    let letter = |bits: &u64| {
        let names: Vec<&str> = (0..atoms.len())
            .filter(|&i| bits >> i & 1 == 1)
            .map(|i| atoms[i].as_str())
            .collect();
        format!("{{{}}}", names.join(", "))
    };
    let word = |ls: &[u64]| ls.iter().map(letter).collect::<Vec<_>>().join(" ");
    Err(PlanError::AutomatonMismatch {
        word: if prefix.is_empty() {
            format!("the word ({})^ω", word(&cycle))
        } else {
            format!("the word {} ({})^ω", word(&prefix), word(&cycle))
        },
    })
}

/// The automaton of the task's negation (the words that violate it), with
/// the same atom checks as [`task_model`], and whether the task uses `X`
/// (so that it may tell apart words that differ only by repeated letters).
pub fn negated_task_model(mission: &Mission) -> Result<(TaskModel, bool), PlanError> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).map_err(PlanError::Task)?;
    let uses_next = store
        .subformulas(f)
        .into_iter()
        .any(|g| matches!(store.node(g), ltlteam_ltl::Node::Next(_)));
    Ok((task_model_of(mission, None, true)?, uses_next))
}

/// The task with its parts `F G a`, `F G b`, … merged into one
/// `F G (a & b & …)`, the same words: goals held together (per robot, as
/// users write them) translate to two states instead of one state a
/// subset of goals reached.
pub(crate) fn merge_holds(store: &mut Store, f: ltlteam_ltl::FormulaId) -> ltlteam_ltl::FormulaId {
    use ltlteam_ltl::Node;
    let Node::And(parts) = store.node(f).clone() else {
        return f;
    };
    let mut held = Vec::new();
    let mut rest = Vec::new();
    for &p in parts.iter() {
        match store.node(p) {
            Node::Finally(g) => match store.node(*g) {
                Node::Globally(x) => held.push(*x),
                _ => rest.push(p),
            },
            _ => rest.push(p),
        }
    }
    if held.len() < 2 {
        return f;
    }
    let all = store.and(held);
    let fg = store.globally(all);
    let fg = store.finally(fg);
    rest.push(fg);
    store.and(rest)
}

fn task_model_of(
    mission: &Mission,
    automaton: Option<Buchi>,
    negate: bool,
) -> Result<TaskModel, PlanError> {
    let mut store = Store::new();
    let f = mission.parse_task(&mut store).map_err(PlanError::Task)?;
    let f = merge_holds(&mut store, f);
    let mut named = vec![false; mission.robots.len()];
    let mut resolve = |name: &str, offset: Option<usize>| -> Result<atoms::Atom, PlanError> {
        let atom = atoms::resolve(mission, name).map_err(|e| PlanError::UnknownAtom {
            name: name.to_owned(),
            message: e.message,
            offset,
            suggestion: e.suggestion,
        })?;
        for part in atom.demands() {
            if let atoms::Who::Robot(r) = part.who {
                named[r] = true;
            }
        }
        Ok(atom)
    };
    // Every atom the task's text holds, also those the parser's
    // simplifications removed (`G (R1@q | !R1@q)` still names R1).
    for name in store.atom_names() {
        resolve(name, find_offset(&mission.task, name))?;
    }
    // More atoms than letters hold: conjunctions of atoms become single
    // atoms (not for a given automaton, which is over the task's own).
    let f = if automaton.is_none()
        && crate::model::relabel::atom_count(&store, f) > ltlteam_automata::MAX_ATOMS
    {
        crate::model::relabel::relabel(&mut store, f)
    } else {
        f
    };
    let mut exact = false;
    let automaton = match automaton {
        Some(b) => {
            check_automaton(&mut store, f, &b)?;
            b
        }
        None => {
            let g = if negate { store.not(f) } else { f };
            let translator = Translator::new();
            let any_order = (!negate
                && mission.objective.lasso == LassoMode::Free
                && crate::model::marks::surveillance_shape(&store, g))
            .then(|| translator.translate_tgba(&store, g).ok())
            .flatten()
            .and_then(|t| crate::model::marks::any_order(&t));
            match any_order {
                Some(b) => {
                    exact = true;
                    b
                }
                None => translator
                    .translate(&store, g)
                    .map_err(PlanError::Translate)?,
            }
        }
    };
    // One state, or the paper's cut (`lasso: accepting`), whose objective
    // is the product's by definition.
    exact |= automaton.states.len() == 1 || mission.objective.lasso == LassoMode::Accepting;
    let mut meanings = Vec::new();
    for a in &automaton.atoms {
        meanings.push(resolve(a, None)?);
    }
    let atom_regions = meanings.iter().map(|a| a.regions.clone()).collect();
    Ok(TaskModel {
        automaton,
        atom_regions,
        atoms: meanings,
        named,
        exact,
    })
}
