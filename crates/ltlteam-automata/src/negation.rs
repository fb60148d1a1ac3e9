//! The automaton of a formula's negation, translated at most once per
//! translation and shared by the checks that need it (the initial
//! self-loop, the deterministic automaton of an obligation).

use crate::buchi::Buchi;
use crate::Translator;
use ltlteam_ltl::{FormulaId, Store};

/// A lazily translated negation.
#[derive(Default)]
pub struct Negation {
    automaton: Option<Option<Buchi>>,
}

impl Negation {
    /// The automaton of `!f` (unreduced: only its language matters), or
    /// `None` when it cannot be translated.
    fn get(&mut self, store: &mut Store, f: FormulaId) -> Option<&Buchi> {
        self.automaton
            .get_or_insert_with(|| {
                let not_f = store.nnf_negated(f);
                Translator::new()
                    .reduce_automaton(false)
                    .containment_checks(false)
                    .translate(store, not_f)
                    .ok()
            })
            .as_ref()
    }

    /// `ba` and the negation's automaton, both over the union of their
    /// atoms (`ba`'s first, in its order).
    pub fn on_common_atoms(
        &mut self,
        store: &mut Store,
        f: FormulaId,
        ba: &Buchi,
    ) -> Option<(Buchi, Buchi)> {
        let negated = self.get(store, f)?;
        let mut atoms = ba.atoms.clone();
        for a in &negated.atoms {
            if !atoms.contains(a) {
                atoms.push(a.clone());
            }
        }
        Some((ba.with_atoms(&atoms)?, negated.with_atoms(&atoms)?))
    }
}
