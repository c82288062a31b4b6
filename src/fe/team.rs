//! The threads of a step's parallel loops.
//!
//! A step of the Uikku sheet has a dozen parallel loops; apart from the element pass each is a
//! few tens of microseconds of work (a pass over 5,000-10,000 nodes). Handed to rayon one by
//! one, such a loop ran no faster on 2 threads than on 1 on the 2-vCPU machine of
//! docs/architecture.md "Threads": a rayon worker that finds no work goes to sleep within tens
//! of microseconds and takes as long again to wake. While `Team::keep` holds (a run's whole
//! stepping loop, `Simulation::on_pool`), every worker of the pool other than the caller polls
//! instead: it takes the tasks of the loop the caller publishes (`Team::map`) as soon as they
//! appear, executes other rayon work in between (the self-contact's rebuilds), and spins when
//! there is none, giving its core back to the OS after a while of no work. Outside `keep`
//! (tests that call `step` directly) `map` runs on the pool through rayon.
//!
//! Results are the same either way and for any thread count: the tasks are fixed pieces of
//! the loop and `map` returns their results in task order.

use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use rayon::prelude::*;

/// A loop published to the team: tasks 0..tasks of `job`, for `generation`.
#[derive(Clone, Copy)]
struct Published {
    job: *const (dyn Fn(usize) + Sync),
    tasks: u32,
    generation: u32,
}

// SAFETY: the pointer is dereferenced only by a thread that has claimed one of its tasks, and
// the caller of `Team::run` keeps the job alive until all claimed tasks are finished.
unsafe impl Send for Published {}

struct Shared {
    /// generation << 32 | the next unclaimed task of the current loop.
    state: AtomicU64,
    published: Mutex<Option<Published>>,
    finished: AtomicUsize,
    panicked: AtomicBool,
    /// Cleared when the `Keep` guard drops: the workers return to the pool.
    polling: AtomicBool,
}

/// The pool of a simulation and, while kept, its polling workers.
#[derive(Clone)]
pub struct Team {
    pool: Arc<rayon::ThreadPool>,
    shared: Option<Arc<Shared>>,
}

/// Ends the polling when dropped.
pub struct Keep(Arc<Shared>);

impl Drop for Keep {
    fn drop(&mut self) {
        self.0.polling.store(false, Ordering::Release);
    }
}

/// Empty polls in a row after which an idle worker yields its core to the OS on every poll.
const IDLE_POLLS: u32 = 1000;

impl Team {
    pub fn new(pool: Arc<rayon::ThreadPool>) -> Team {
        Team { pool, shared: None }
    }

    /// A team of one thread (for tests of the passes that take a team).
    #[cfg(test)]
    pub fn single() -> Team {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap_or_else(|e| panic!("cannot start a thread: {e}"));
        Team::new(Arc::new(pool))
    }

    pub fn pool(&self) -> &Arc<rayon::ThreadPool> {
        &self.pool
    }

    /// Starts the other workers polling; call on a thread of the pool (inside `install`). The
    /// team runs its loops on them until the returned guard drops; `self` must be the team
    /// whose `map` the caller uses meanwhile.
    pub fn keep(&mut self) -> Keep {
        let shared = Arc::new(Shared {
            state: AtomicU64::new(0),
            published: Mutex::new(None),
            finished: AtomicUsize::new(0),
            panicked: AtomicBool::new(false),
            polling: AtomicBool::new(true),
        });
        if self.pool.current_num_threads() > 1 {
            let (worker, caller) = (shared.clone(), rayon::current_thread_index());
            self.pool.spawn_broadcast(move |_| {
                // The caller's own copy returns at once: the caller publishes the loops.
                if rayon::current_thread_index() != caller {
                    poll(&worker);
                }
            });
            self.shared = Some(shared.clone());
        }
        Keep(shared)
    }

    /// Ends the team mode of `keep` (call when its guard drops).
    pub fn release(&mut self) {
        self.shared = None;
    }

    /// f applied to every item, in parallel; the results in item order.
    pub fn map<I: Send, R: Send>(&self, items: Vec<I>, f: impl Fn(I) -> R + Sync) -> Vec<R> {
        let Some(shared) = &self.shared else {
            if self.pool.current_num_threads() == 1 {
                return items.into_iter().map(f).collect();
            }
            return self.pool.install(|| items.into_par_iter().map(&f).collect());
        };
        let cells: Vec<Mutex<Option<I>>> = items.into_iter().map(|i| Mutex::new(Some(i))).collect();
        let results: Vec<Mutex<Option<R>>> = cells.iter().map(|_| Mutex::new(None)).collect();
        let task = |t: usize| {
            let item = cells[t].lock().unwrap_or_else(PoisonError::into_inner).take();
            if let Some(item) = item {
                let r = f(item);
                *results[t].lock().unwrap_or_else(PoisonError::into_inner) = Some(r);
            }
        };
        run(shared, cells.len(), &task);
        results.into_iter().filter_map(|r| r.into_inner().unwrap_or_else(PoisonError::into_inner)).collect()
    }
}

/// Publishes tasks 0..tasks of `job`, takes part in them and returns when all are finished.
fn run(shared: &Shared, tasks: usize, job: &(dyn Fn(usize) + Sync)) {
    if tasks == 0 {
        return;
    }
    let generation = ((shared.state.load(Ordering::Relaxed) >> 32) as u32).wrapping_add(1);
    // SAFETY: only the lifetime is erased. `job` outlives every use of the pointer: a worker
    // calls it only for a task it claimed under this generation, and this function returns
    // only once every task is finished (`finished == tasks`), after which no task of this
    // generation is left to claim.
    let job: *const (dyn Fn(usize) + Sync) = unsafe { std::mem::transmute(job) };
    let published = Published { job, tasks: tasks as u32, generation };
    *shared.published.lock().unwrap_or_else(PoisonError::into_inner) = Some(published);
    shared.finished.store(0, Ordering::Relaxed);
    shared.state.store((generation as u64) << 32, Ordering::Release);
    take_tasks(shared, published);
    while shared.finished.load(Ordering::Acquire) < tasks {
        std::hint::spin_loop();
    }
    if shared.panicked.swap(false, Ordering::AcqRel) {
        panic!("a task of a parallel loop panicked");
    }
}

/// Claims and runs tasks of `p` until none is left.
fn take_tasks(shared: &Shared, p: Published) {
    loop {
        let state = shared.state.load(Ordering::Acquire);
        let next = (state & 0xffff_ffff) as u32;
        if (state >> 32) as u32 != p.generation || next >= p.tasks {
            return;
        }
        if shared.state.compare_exchange_weak(state, state + 1, Ordering::AcqRel, Ordering::Relaxed).is_ok() {
            // SAFETY: task `next` of generation `p.generation` is claimed and not finished, so
            // the publisher is still waiting in `run` and the job is alive.
            let job = unsafe { &*p.job };
            if std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(next as usize))).is_err() {
                shared.panicked.store(true, Ordering::Release);
            }
            shared.finished.fetch_add(1, Ordering::AcqRel);
        }
    }
}

/// A worker's loop while the team is kept.
fn poll(shared: &Shared) {
    let mut seen = (shared.state.load(Ordering::Acquire) >> 32) as u32;
    let mut idle = 0;
    while shared.polling.load(Ordering::Acquire) {
        let generation = (shared.state.load(Ordering::Acquire) >> 32) as u32;
        if generation != seen {
            seen = generation;
            let published = *shared.published.lock().unwrap_or_else(PoisonError::into_inner);
            if let Some(p) = published.filter(|p| p.generation == generation) {
                take_tasks(shared, p);
            }
            idle = 0;
        } else if rayon::yield_now() == Some(rayon::Yield::Executed) {
            idle = 0;
        } else if idle < IDLE_POLLS {
            idle += 1;
            std::hint::spin_loop();
        } else {
            std::thread::yield_now();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn team(threads: usize) -> Team {
        Team::new(Arc::new(rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()))
    }

    /// The results come back in item order, kept or not, for any thread count, over many
    /// loops in a row (each a new generation of the published state).
    #[test]
    fn map_returns_results_in_item_order() {
        for threads in [1, 2, 3] {
            let mut t = team(threads);
            let pool = t.pool().clone();
            let plain: Vec<u64> = t.map((0..50u64).collect(), |i| i * i);
            pool.install(|| {
                let keep = t.keep();
                for round in 0..2000u64 {
                    let r = t.map((0..37u64).collect(), |i| i * i + round);
                    assert_eq!(r, (0..37u64).map(|i| i * i + round).collect::<Vec<_>>());
                }
                // Rayon work meanwhile runs too (the polling workers take it).
                let s: u64 = (0..10_000u64).into_par_iter().sum();
                assert_eq!(s, 49_995_000);
                drop(keep);
                t.release();
            });
            assert_eq!(plain, (0..50u64).map(|i| i * i).collect::<Vec<_>>());
        }
    }

    /// Mutable pieces of one buffer can be handed to the tasks.
    #[test]
    fn map_writes_disjoint_chunks() {
        let mut t = team(2);
        let pool = t.pool().clone();
        let mut data = vec![0usize; 1000];
        pool.install(|| {
            let _keep = t.keep();
            let items: Vec<(usize, &mut [usize])> = data.chunks_mut(64).enumerate().collect();
            t.map(items, |(c, chunk)| chunk.iter_mut().enumerate().for_each(|(i, d)| *d = c * 64 + i));
            t.release();
        });
        assert!(data.iter().enumerate().all(|(i, &d)| d == i));
    }

    #[test]
    #[should_panic(expected = "a task of a parallel loop panicked")]
    fn a_panicking_task_reaches_the_caller() {
        let mut t = team(2);
        let pool = t.pool().clone();
        pool.install(|| {
            let _keep = t.keep();
            t.map((0..8).collect(), |i: i32| assert!(i != 5));
        });
    }
}
