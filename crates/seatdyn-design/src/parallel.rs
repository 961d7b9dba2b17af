//! The one ordered parallel map of the design work: the optimiser's generations, the
//! design-space sweep and the robust problem's cases are pure functions evaluated many
//! times, and their results must not depend on how many cores ran them.
//!
//! Built on rayon's work-stealing pool (rather than hand-written scoped threads): results
//! come back in input order, so a seeded run is bit-for-bit the same on one core or many.
//! `threads == 0` uses rayon's global pool (all cores, or `RAYON_NUM_THREADS`), `1` runs on
//! the calling thread, and any other count gets a pool of its own for the [`Workers`]'
//! lifetime. Should a pool fail to start, the work runs on the calling thread — the same
//! results, only slower.

use rayon::prelude::*;
use std::ops::Range;

/// Where a batch of pure evaluations runs.
pub struct Workers {
    kind: Kind,
}

enum Kind {
    Sequential,
    Global,
    Own(rayon::ThreadPool),
}

impl Workers {
    /// Workers for `threads` threads (0: all available cores).
    pub fn new(threads: usize) -> Self {
        let kind = match threads {
            0 => Kind::Global,
            1 => Kind::Sequential,
            n => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
                Ok(pool) => Kind::Own(pool),
                Err(_) => Kind::Sequential,
            },
        };
        Workers { kind }
    }

    /// How many evaluations run at once.
    pub fn threads(&self) -> usize {
        match &self.kind {
            Kind::Sequential => 1,
            Kind::Global => rayon::current_num_threads(),
            Kind::Own(pool) => pool.current_num_threads(),
        }
    }

    /// `f` of every item, in the items' order.
    ///
    /// ```
    /// use seatdyn_design::parallel::Workers;
    ///
    /// let squares = Workers::new(0).map(&[1.0, 2.0, 3.0], |x: &f64| x * x);
    /// assert_eq!(squares, vec![1.0, 4.0, 9.0]);
    /// ```
    pub fn map<T: Sync, U: Send>(&self, items: &[T], f: impl Fn(&T) -> U + Sync) -> Vec<U> {
        match &self.kind {
            Kind::Sequential => items.iter().map(f).collect(),
            Kind::Global => items.par_iter().map(&f).collect(),
            Kind::Own(pool) => pool.install(|| items.par_iter().map(&f).collect()),
        }
    }

    /// `f` of every index of `range`, in index order.
    pub fn map_range<U: Send>(&self, range: Range<usize>, f: impl Fn(usize) -> U + Sync) -> Vec<U> {
        match &self.kind {
            Kind::Sequential => range.map(f).collect(),
            Kind::Global => range.into_par_iter().map(&f).collect(),
            Kind::Own(pool) => pool.install(|| range.into_par_iter().map(&f).collect()),
        }
    }

    /// Streams `f` of every index of `0..n` to `sink` on the calling thread, in index
    /// order, holding at most a few results per thread at a time (a sweep of millions of
    /// designs streams its blocks to a file without keeping them).
    pub fn for_each_ordered<U: Send>(
        &self,
        n: usize,
        f: impl Fn(usize) -> U + Sync,
        sink: &mut dyn FnMut(U),
    ) {
        let wave = 4 * self.threads().max(1);
        let mut start = 0;
        while start < n {
            let end = (start + wave).min(n);
            for u in self.map_range(start..end, &f) {
                sink(u);
            }
            start = end;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_is_kept_whatever_the_thread_count() {
        let items: Vec<u64> = (0..10_000).collect();
        let expect: Vec<u64> = items.iter().map(|i| i * i + 1).collect();
        for t in [0, 1, 2, 3] {
            assert_eq!(
                Workers::new(t).map(&items, |i| i * i + 1),
                expect,
                "{t} threads"
            );
            assert_eq!(
                Workers::new(t).map_range(0..10_000, |i| (i * i + 1) as u64),
                expect
            );
        }
    }

    #[test]
    fn streaming_delivers_every_index_once_in_order() {
        for t in [1, 2] {
            let mut seen = Vec::new();
            Workers::new(t).for_each_ordered(1001, |i| i, &mut |i| seen.push(i));
            assert_eq!(seen, (0..1001).collect::<Vec<_>>());
        }
        let mut none = 0;
        Workers::new(2).for_each_ordered(0, |i| i, &mut |_| none += 1);
        assert_eq!(none, 0);
    }

    #[test]
    fn an_explicit_thread_count_is_honoured() {
        assert_eq!(Workers::new(1).threads(), 1);
        assert_eq!(Workers::new(3).threads(), 3);
    }
}
