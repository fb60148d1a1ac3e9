//! Long sequences written as runs: blocks of items, each repeated a number
//! of times. A team's history is one: the prefix of the plan it ran, then
//! the cycle many times over, then part of it; it takes the space of the
//! plan, not of robots × steps.

/// A block of items, `times` over.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Run<T> {
    /// The block (never empty).
    pub items: Vec<T>,
    /// How many times it repeats (at least 1).
    pub times: usize,
}

impl<T> Run<T> {
    /// The positions it covers.
    pub fn len(&self) -> usize {
        self.items.len() * self.times
    }

    /// Whether it covers no position (never, for a run of [`Runs`]).
    pub fn is_empty(&self) -> bool {
        self.items.is_empty() || self.times == 0
    }
}

/// A sequence as runs, with the position each run starts at.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Runs<T> {
    runs: Vec<Run<T>>,
    starts: Vec<usize>,
    len: usize,
}

impl<T> Default for Runs<T> {
    fn default() -> Self {
        Runs {
            runs: Vec::new(),
            starts: Vec::new(),
            len: 0,
        }
    }
}

/// A sequence too long for a machine word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooLong;

impl<T> Runs<T> {
    /// The empty sequence.
    pub fn new() -> Self {
        Self::default()
    }

    /// The items once each, in order.
    pub fn of(items: Vec<T>) -> Self {
        let mut r = Self::new();
        r.push_run(items, 1).expect("a vector's length fits");
        r
    }

    /// Appends `items` repeated `times` times (nothing when either is
    /// empty).
    pub fn push_run(&mut self, items: Vec<T>, times: usize) -> Result<(), TooLong> {
        if items.is_empty() || times == 0 {
            return Ok(());
        }
        let len = items
            .len()
            .checked_mul(times)
            .and_then(|n| n.checked_add(self.len))
            .ok_or(TooLong)?;
        self.starts.push(self.len);
        self.runs.push(Run { items, times });
        self.len = len;
        Ok(())
    }

    /// Appends one item.
    pub fn push(&mut self, item: T) -> Result<(), TooLong> {
        match self.runs.last_mut() {
            Some(last) if last.times == 1 => {
                self.len = self.len.checked_add(1).ok_or(TooLong)?;
                last.items.push(item);
                Ok(())
            }
            _ => self.push_run(vec![item], 1),
        }
    }

    /// Appends another sequence.
    pub fn append(&mut self, other: Runs<T>) -> Result<(), TooLong> {
        for r in other.runs {
            self.push_run(r.items, r.times)?;
        }
        Ok(())
    }

    /// The number of positions.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it holds no position.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The runs, in order.
    pub fn runs(&self) -> &[Run<T>] {
        &self.runs
    }

    /// The position each run starts at.
    pub fn starts(&self) -> &[usize] {
        &self.starts
    }

    /// Where position `k` lies: its run, the repetition, the item.
    pub fn locate(&self, k: usize) -> Option<(usize, usize, usize)> {
        if k >= self.len {
            return None;
        }
        let i = self.starts.partition_point(|&s| s <= k) - 1;
        let n = self.runs[i].items.len();
        let off = k - self.starts[i];
        Some((i, off / n, off % n))
    }

    /// The item at position `k`.
    pub fn get(&self, k: usize) -> Option<&T> {
        self.locate(k).map(|(i, _, j)| &self.runs[i].items[j])
    }

    /// The last item.
    pub fn last(&self) -> Option<&T> {
        self.runs.last().and_then(|r| r.items.last())
    }

    /// Every item of every run once, in order: a walk through the
    /// sequence's items that skips its repetitions.
    pub fn distinct(&self) -> impl Iterator<Item = &T> {
        self.runs.iter().flat_map(|r| &r.items)
    }

    /// Every position's item, in order (as long as [`Runs::len`]).
    pub fn iter(&self) -> impl Iterator<Item = &T> {
        self.runs
            .iter()
            .flat_map(|r| (0..r.times).flat_map(move |_| &r.items))
    }

    /// The same runs, each item mapped.
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> Runs<U> {
        Runs {
            runs: self
                .runs
                .iter()
                .map(|r| Run {
                    items: r.items.iter().map(&mut f).collect(),
                    times: r.times,
                })
                .collect(),
            starts: self.starts.clone(),
            len: self.len,
        }
    }

    /// The same runs, each item mapped, or the first error.
    pub fn try_map<U, E>(&self, mut f: impl FnMut(&T) -> Result<U, E>) -> Result<Runs<U>, E> {
        let mut runs = Vec::with_capacity(self.runs.len());
        for r in &self.runs {
            runs.push(Run {
                items: r.items.iter().map(&mut f).collect::<Result<_, _>>()?,
                times: r.times,
            });
        }
        Ok(Runs {
            runs,
            starts: self.starts.clone(),
            len: self.len,
        })
    }
}

impl<T> FromIterator<T> for Runs<T> {
    /// The items once each.
    fn from_iter<I: IntoIterator<Item = T>>(items: I) -> Self {
        Runs::of(items.into_iter().collect())
    }
}

impl<T: Clone> Runs<T> {
    /// Positions `from .. to` (clamped to the sequence), as runs.
    pub fn slice(&self, from: usize, to: usize) -> Runs<T> {
        let to = to.min(self.len);
        let mut out = Runs::new();
        let mut k = from;
        while k < to {
            let (i, rep, j) = self.locate(k).expect("k is within the sequence");
            let r = &self.runs[i];
            let n = r.items.len();
            let end_of_run = self.starts[i] + r.len();
            if j > 0 || end_of_run > to && to - k < n {
                // Part of one repetition: up to its end or `to`.
                let stop = (n - j).min(to - k);
                out.push_run(r.items[j..j + stop].to_vec(), 1)
                    .expect("shorter than self");
                k += stop;
            } else {
                // Whole repetitions from `rep` on, as many as fit.
                let whole = ((to.min(end_of_run) - k) / n).min(r.times - rep);
                out.push_run(r.items.clone(), whole)
                    .expect("shorter than self");
                k += whole * n;
            }
        }
        out
    }

    /// The same runs, each repeated at most `2 × most` times: a run
    /// repeated more keeps its first `most` and its last `most`
    /// repetitions (`most` at least 1).
    pub fn capped(&self, most: usize) -> Runs<T> {
        let most = most.max(1);
        let mut out = Runs::new();
        for r in &self.runs {
            out.push_run(r.items.clone(), r.times.min(2 * most))
                .expect("shorter than self");
        }
        out
    }

    /// The position of `self` that position `k` of `self.capped(most)`
    /// stands for: the first `most` repetitions of a run stand for
    /// themselves, the last `most` for the last of the run.
    pub fn uncapped(&self, most: usize, k: usize) -> usize {
        let most = most.max(1);
        let mut at = 0usize;
        for (r, &start) in self.runs.iter().zip(&self.starts) {
            let kept = r.times.min(2 * most);
            let n = r.items.len();
            if k < at + kept * n {
                let (rep, j) = ((k - at) / n, (k - at) % n);
                let rep = if rep < most {
                    rep
                } else {
                    r.times - kept + rep
                };
                return start + rep * n + j;
            }
            at += kept * n;
        }
        self.len + (k - at)
    }
}

impl<T: Clone + PartialEq> Runs<T> {
    /// The first `steps` positions of the lasso `prefix · cycle^ω`, as at
    /// most three runs (the prefix or part of it, the whole cycles, part
    /// of the cycle).
    pub fn of_lasso(prefix: &[T], cycle: &[T], steps: usize) -> Runs<T> {
        let mut out = Runs::new();
        let p = steps.min(prefix.len());
        out.push_run(prefix[..p].to_vec(), 1).expect("short");
        let rest = steps - p;
        if !cycle.is_empty() {
            out.push_run(cycle.to_vec(), rest / cycle.len())
                .expect("no longer than steps");
            out.push_run(cycle[..rest % cycle.len()].to_vec(), 1)
                .expect("short");
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Runs<u32> {
        // 1 2 | (3 4) × 3 | 5
        let mut r = Runs::of(vec![1, 2]);
        r.push_run(vec![3, 4], 3).unwrap();
        r.push(5).unwrap();
        r
    }

    #[test]
    fn positions_are_found_in_their_runs() {
        let r = sample();
        let all: Vec<u32> = r.iter().copied().collect();
        assert_eq!(all, vec![1, 2, 3, 4, 3, 4, 3, 4, 5]);
        assert_eq!(r.len(), 9);
        for (k, x) in all.iter().enumerate() {
            assert_eq!(r.get(k), Some(x));
        }
        assert_eq!(r.get(9), None);
        assert_eq!(r.locate(5), Some((1, 1, 1)));
        assert_eq!(
            r.distinct().copied().collect::<Vec<_>>(),
            vec![1, 2, 3, 4, 5]
        );
        assert_eq!(r.last(), Some(&5));
    }

    #[test]
    fn every_slice_is_the_slice_of_the_positions() {
        let r = sample();
        let all: Vec<u32> = r.iter().copied().collect();
        for a in 0..=all.len() {
            for b in a..=all.len() + 1 {
                let s = r.slice(a, b);
                let got: Vec<u32> = s.iter().copied().collect();
                assert_eq!(got, all[a..b.min(all.len())], "slice {a}..{b}");
                assert_eq!(s.len(), got.len());
            }
        }
    }

    #[test]
    fn capped_positions_stand_for_the_first_and_the_last_repetitions() {
        let mut r = Runs::of(vec![7]);
        r.push_run(vec![1, 2, 3], 10).unwrap();
        r.push(9).unwrap();
        let c = r.capped(1);
        assert_eq!(
            c.iter().copied().collect::<Vec<_>>(),
            vec![7, 1, 2, 3, 1, 2, 3, 9]
        );
        let full: Vec<u32> = r.iter().copied().collect();
        for most in [1, 2, 4, 5, 6] {
            for (k, x) in r.capped(most).iter().enumerate() {
                let u = r.uncapped(most, k);
                assert_eq!(full[u], *x, "position {k} stands for {u}");
            }
        }
        // The first repetition for itself, the second for the last.
        assert_eq!(r.uncapped(1, 1), 1);
        assert_eq!(r.uncapped(1, 4), 1 + 9 * 3);
        assert_eq!(r.uncapped(1, 7), 31);
        // Two of each end: the second stands for itself.
        assert_eq!(r.uncapped(2, 4), 4);
        assert_eq!(r.uncapped(2, 7), 1 + 8 * 3);
    }

    #[test]
    fn a_lasso_is_three_runs_at_most() {
        let r = Runs::of_lasso(&[1, 2], &[3, 4, 5], 1_000_000_000_001);
        assert_eq!(r.len(), 1_000_000_000_001);
        assert!(r.runs().len() <= 3);
        // Position 2 + 3k is the cycle's first item.
        assert_eq!(r.get(2 + 3 * 12345), Some(&3));
        assert_eq!(r.last(), Some(&5));
        assert_eq!(r.get(r.len() - 1), Some(&5));
        let short = Runs::of_lasso(&[1, 2], &[3, 4, 5], 6);
        assert_eq!(
            short.iter().copied().collect::<Vec<_>>(),
            vec![1, 2, 3, 4, 5, 3]
        );
        assert_eq!(Runs::of_lasso(&[1, 2], &[3], 1).len(), 1);
    }

    #[test]
    fn a_sequence_past_a_machine_word_is_refused() {
        let mut r = Runs::of(vec![1u8]);
        assert_eq!(r.push_run(vec![1, 2], usize::MAX / 2 + 1), Err(TooLong));
        assert_eq!(r.len(), 1);
    }
}
