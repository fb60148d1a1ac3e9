//! The execution model: each robot's path through the plan's steps, and its
//! moves.

/// A plan as the robots execute it: every robot's region at each plan step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Execution {
    /// The number of prefix configurations (steps `0 .. prefix_steps` are
    /// taken once).
    pub prefix_steps: usize,
    /// The number of suffix configurations (steps `prefix_steps ..
    /// prefix_steps + cycle_steps` repeat forever).
    pub cycle_steps: usize,
    /// `paths[r][t]`: robot r's region at plan step t, for t in `0 ..=
    /// prefix_steps + cycle_steps`; the last equals the one at
    /// `prefix_steps`.
    pub paths: Vec<Vec<u32>>,
    /// Each robot's prefix moves: the steps t < `prefix_steps` where it
    /// changes region (from `paths[r][t]` to `paths[r][t + 1]`), in order.
    pub prefix_moves: Vec<Vec<u32>>,
    /// Each robot's cycle moves, likewise, for the steps of the cycle.
    pub cycle_moves: Vec<Vec<u32>>,
}

impl Execution {
    /// The execution of a plan given as configurations (one region per
    /// robot, in robot order): the prefix, then the suffix repeated.
    pub fn new(prefix: &[Vec<u32>], suffix: &[Vec<u32>]) -> Result<Execution, String> {
        let first = suffix.first().ok_or("the plan has an empty suffix")?;
        let n = first.len();
        if prefix.iter().chain(suffix).any(|c| c.len() != n) {
            return Err("the plan's configurations do not all have one region per robot".into());
        }
        let (p, c) = (prefix.len(), suffix.len());
        let paths: Vec<Vec<u32>> = (0..n)
            .map(|r| {
                prefix
                    .iter()
                    .chain(suffix)
                    .chain(std::iter::once(first))
                    .map(|conf| conf[r])
                    .collect()
            })
            .collect();
        let moves = |r: usize, steps: std::ops::Range<usize>| -> Vec<u32> {
            steps
                .filter(|&t| paths[r][t] != paths[r][t + 1])
                .map(|t| t as u32)
                .collect()
        };
        Ok(Execution {
            prefix_steps: p,
            cycle_steps: c,
            prefix_moves: (0..n).map(|r| moves(r, 0..p)).collect(),
            cycle_moves: (0..n).map(|r| moves(r, p..p + c)).collect(),
            paths,
        })
    }

    /// The number of robots.
    pub fn robots(&self) -> usize {
        self.paths.len()
    }

    /// Whether robot r moves at plan step t.
    pub fn is_move(&self, r: usize, t: usize) -> bool {
        r < self.paths.len()
            && t < self.prefix_steps + self.cycle_steps
            && self.paths[r][t] != self.paths[r][t + 1]
    }

    /// Whether plan step t repeats with the cycle.
    pub fn is_cycle_step(&self, t: usize) -> bool {
        t >= self.prefix_steps
    }
}
