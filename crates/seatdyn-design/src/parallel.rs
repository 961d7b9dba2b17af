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
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// Results per thread [`Workers::for_each_ordered`] lets wait for its sink.
const IN_FLIGHT: usize = 4;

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
    /// order (a sweep of millions of designs streams its blocks to a file without keeping
    /// them). Every pool thread takes the next index as it finishes one, so a slow item
    /// holds up no other, and at most `IN_FLIGHT` results per thread wait for `sink`.
    pub fn for_each_ordered<U: Send>(
        &self,
        n: usize,
        f: impl Fn(usize) -> U + Sync,
        sink: &mut dyn FnMut(U),
    ) {
        if matches!(self.kind, Kind::Sequential) || n < 2 {
            (0..n).for_each(|i| sink(f(i)));
            return;
        }
        let next = AtomicUsize::new(0);
        let (tx, rx) = mpsc::sync_channel::<(usize, U)>(IN_FLIGHT * self.threads());
        std::thread::scope(|s| {
            s.spawn(|| {
                let work = || loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n || tx.send((i, f(i))).is_err() {
                        break;
                    }
                };
                match &self.kind {
                    Kind::Own(pool) => {
                        pool.broadcast(|_| work());
                    }
                    _ => {
                        rayon::broadcast(|_| work());
                    }
                }
                drop(tx);
            });
            let mut pending = BTreeMap::new();
            let mut want = 0;
            for (i, u) in rx {
                pending.insert(i, u);
                while let Some(u) = pending.remove(&want) {
                    sink(u);
                    want += 1;
                }
            }
        });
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
