//! Successors of a product state, generated against the automaton's guards.
//!
//! Robots are assigned targets one at a time. A target whose atoms meet an
//! edge's negative literals rules that edge out; an edge whose positive
//! literals the robots still to be assigned cannot complete is ruled out
//! too; a partial assignment with no edge left is dropped. What survives is
//! the quotient successor set (the cheapest legal assignment per set of
//! occupied regions) restricted to the configurations some edge reads.

use crate::model::team::{Config, TeamSpec};
use ltlteam_automata::State;

/// One successor configuration: canonical regions, the cost of the cheapest
/// legal joint move and its letter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Step {
    /// The occupied regions after the move.
    pub config: Config,
    /// The cost of the cheapest legal assignment, in thousandths.
    pub cost: u64,
    /// The atoms true after the move.
    pub letter: u64,
}

/// Reusable scratch space for generating successors.
pub struct Moves<'s> {
    spec: &'s TeamSpec<'s>,
    /// Per robot, the atoms it can make true in one step.
    reach: Vec<u64>,
    /// `reach_after[i]`: atoms robots i.. can make true.
    reach_after: Vec<u64>,
    targets: Vec<u16>,
    pos: Vec<u64>,
    neg: Vec<u64>,
    /// The edges' labels, for the exact check when counting atoms are in
    /// play.
    labels: Vec<ltlteam_automata::Cube>,
}

impl<'s> Moves<'s> {
    /// Scratch for moves of the team `spec`.
    pub fn new(spec: &'s TeamSpec<'s>) -> Moves<'s> {
        Moves {
            spec,
            reach: Vec::new(),
            reach_after: Vec::new(),
            targets: Vec::new(),
            pos: Vec::new(),
            neg: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// The team.
    pub fn spec(&self) -> &'s TeamSpec<'s> {
        self.spec
    }

    fn options(&self, i: usize, p: u16) -> impl Iterator<Item = (u16, u64)> + 's {
        self.spec.options(i, p)
    }

    /// Prepares for moves from `from` (canonical regions) in automaton state
    /// `state`: what each edge demands and what the robots can reach.
    pub fn prepare(&mut self, from: &[u16], state: &State) {
        let n = from.len();
        self.pos.clear();
        self.neg.clear();
        self.labels.clear();
        // Counting atoms are known only once every robot has moved: they
        // prune nothing before.
        let counted = !self.spec.counting_mask;
        for e in &state.edges {
            self.pos.push(e.label.pos & counted);
            self.neg.push(e.label.neg & counted);
            self.labels.push(e.label);
        }
        self.reach.clear();
        for (i, &p) in from.iter().enumerate() {
            let r = self
                .options(i, p)
                .fold(0u64, |a, (q, _)| a | self.spec.atoms_at(i, q));
            self.reach.push(r);
        }
        self.reach_after.clear();
        self.reach_after.resize(n + 1, 0);
        for i in (0..n).rev() {
            self.reach_after[i] = self.reach_after[i + 1] | self.reach[i];
        }
    }

    /// The edges of the prepared state still possible before any robot is
    /// assigned; beyond 64 edges, edges are not pruned one by one.
    pub fn all_edges(&self) -> u64 {
        match self.pos.len() {
            0 => 0,
            e if e >= 64 => u64::MAX,
            e => (1u64 << e) - 1,
        }
    }

    /// Whether the prepared state has more edges than one mask holds.
    pub fn wide(&self) -> bool {
        self.pos.len() > 64
    }

    /// The moves of the robot in slot `i` at `p`: staying (where allowed),
    /// then to each neighbour, with their costs.
    pub fn moves_from(&self, i: usize, p: u16) -> impl Iterator<Item = (u16, u64)> + 's {
        self.options(i, p)
    }

    /// Robot `i` (of `from`) moving to `q`, after robots `0..i` moved to
    /// `targets[..i]` with `letter` true and `alive` edges possible: the
    /// new letter and edges, or `None` when the robots collide or swap, or
    /// no edge stays possible. At the last robot, the edges left are
    /// exactly those that read the letter (unless [`Moves::wide`]).
    pub fn admit(
        &self,
        from: &[u16],
        targets: &[u16],
        i: usize,
        q: u16,
        letter: u64,
        alive: u64,
    ) -> Option<(u64, u64)> {
        let p = from[i];
        if (0..i).any(|j| targets[j] == q || (targets[j] == p && from[j] == q)) {
            return None;
        }
        let atoms = self.spec.atoms_at(i, q);
        let mut letter2 = letter | atoms;
        let last = i + 1 == from.len();
        if last && self.spec.counting_mask != 0 {
            // On the stack for the teams the explicit search holds; larger
            // teams (the A* search's wide states) take the heap.
            if i < crate::MAX_TEAM {
                let mut x = [0u16; crate::MAX_TEAM];
                x[..i].copy_from_slice(&targets[..i]);
                x[i] = q;
                letter2 |= self.spec.counting_letter(&x[..=i]);
            } else {
                let mut x = targets[..i].to_vec();
                x.push(q);
                letter2 |= self.spec.counting_letter(&x);
            }
        }
        if self.wide() {
            return Some((letter2, alive));
        }
        let mut alive2 = alive;
        let mut bits = alive;
        while bits != 0 {
            let e = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let missing = self.pos[e] & !letter2;
            if self.neg[e] & atoms != 0 || missing & !self.reach_after[i + 1] != 0 {
                alive2 &= !(1 << e);
            }
        }
        if last && self.spec.counting_mask != 0 {
            let mut bits = alive2;
            while bits != 0 {
                let e = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                if !self.labels[e].matches(letter2) {
                    alive2 &= !(1 << e);
                }
            }
        }
        (alive2 != 0).then_some((letter2, alive2))
    }

    /// The successors of configuration `from` (canonical regions) that some
    /// edge of `state` reads, sorted by configuration, into `out`.
    pub fn successors(&mut self, from: &[u16], state: &State, out: &mut Vec<Step>) {
        out.clear();
        if state.edges.is_empty() {
            return;
        }
        self.prepare(from, state);
        self.targets.clear();
        self.targets.resize(from.len(), 0);
        let alive = self.all_edges();
        self.assign(from, 0, 0, 0, alive, out);
        out.sort_unstable();
        out.dedup_by_key(|s| s.config);
    }

    fn assign(
        &mut self,
        from: &[u16],
        i: usize,
        cost: u64,
        letter: u64,
        alive: u64,
        out: &mut Vec<Step>,
    ) {
        if i == from.len() {
            let mut sorted = [0u16; crate::MAX_TEAM];
            let sorted = &mut sorted[..from.len()];
            sorted.copy_from_slice(&self.targets);
            self.spec.layout.canonicalize(sorted);
            out.push(Step {
                config: Config::pack(sorted),
                cost,
                letter,
            });
            return;
        }
        let options: Vec<(u16, u64)> = self.options(i, from[i]).collect();
        for (q, c) in options {
            if let Some((letter2, alive2)) = self.admit(from, &self.targets, i, q, letter, alive) {
                self.targets[i] = q;
                self.assign(from, i + 1, cost + c, letter2, alive2, out);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::quotient::Team;
    use ltlteam_automata::Translator;
    use ltlteam_ltl::Store;

    #[test]
    fn guard_driven_successors_are_the_quotient_successors_some_edge_reads() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/grid4x4-3robots.yaml"
        ))
        .unwrap();
        let m = ltlteam_env::parse_mission(&text).unwrap();
        let mut store = Store::new();
        let f = ltlteam_ltl::parse(&mut store, &m.task).unwrap();
        let ba = Translator::new().translate(&store, f).unwrap();
        let model = crate::task_model(&m, Some(ba.clone())).unwrap();
        let spec = model.team(&m);
        let mut team = Team::new(&spec);
        let mut moves = Moves::new(&spec);
        let regions = m.environment.regions.len() as u16;
        let mut checked = 0;
        for a in 0..regions {
            for b in a + 1..regions {
                for c in b + 1..regions {
                    let from = [a, b, c];
                    let all = team.successors(Config::pack(&from));
                    for s in &ba.states {
                        let mut steps = Vec::new();
                        moves.successors(&from, s, &mut steps);
                        let got: Vec<(Config, u64)> =
                            steps.iter().map(|st| (st.config, st.cost)).collect();
                        let want: Vec<(Config, u64)> = all
                            .iter()
                            .copied()
                            .filter(|&(c2, _, l)| {
                                assert_eq!(l, team.letter(c2));
                                s.edges.iter().any(|e| e.label.matches(l))
                            })
                            .map(|(c2, cost, _)| (c2, cost))
                            .collect();
                        assert_eq!(got, want, "from {from:?}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 1000);
    }
}
