//! The lane groups of an ensemble spread over threads: how many threads a
//! call is worth, and the threads themselves (started without
//! `std::thread::scope`, see [`fly_on_threads`]).

use super::kernel::{Clock, Shared, run_chunk};
use super::lane_group::{KernelLanes, LaneGroup};
use crate::numerics::isa::InstructionSet;
use crate::numerics::rk4::substeps;

/// The least work, in lane steps (one RK4 step of `h` of one lane, with its
/// controller samples), worth a thread of its own: below it, starting and
/// joining a second thread costs more than the work it takes over. The
/// value (48 steps of a group of eight) keeps on one thread every call that
/// was measured to lose on two (`examples/ensemble_fmu_rate` at 0.01 s
/// communication steps; the figures are in docs/performance.md).
const MIN_LANE_STEPS_PER_THREAD: usize = 384;

/// RK4 steps of at most `h_s` in `span_s` (s), counted as the integrator
/// counts them ([`substeps`]: a span that is a multiple of `h_s` up to
/// rounding, such as 0.04 - 0.03 s in 1 ms steps, is not one step more).
pub(super) fn steps_in(span_s: f64, h_s: f64) -> usize {
    usize::try_from(substeps(span_s, h_s).0).unwrap_or(usize::MAX)
}

/// How many of `threads` a call of `steps` steps of `lanes` lanes (the
/// groups' lanes, padding included) uses: the threads get at least
/// [`MIN_LANE_STEPS_PER_THREAD`] of the work each on average (the last
/// chunk of groups may be smaller), and one thread is always used. The
/// result does not depend on it: each lane is the scalar run, bit for bit,
/// however the groups are shared out.
pub(super) fn threads_worth_starting(lanes: usize, steps: usize, threads: usize) -> usize {
    let work = lanes.saturating_mul(steps);
    threads.min(work / MIN_LANE_STEPS_PER_THREAD).max(1)
}

/// Flies `groups` in chunks of `per_thread`: the first on this thread, each
/// other on a thread of its own (or, if the system refuses a thread, on this
/// one afterwards); returns the clock at the end, which every chunk shares.
///
/// Why not `std::thread::scope`: it registers a thread-exit destructor of
/// the standard library on the *calling* thread (the master's) through a
/// pthread key, which does not keep this library loaded. A master that
/// frees the FMU (unloading the library) and later ends that thread, as
/// FMPy's `freeInstance` does in a Dask worker, then crashes at the thread's
/// exit. Threads started by [`std::thread::Builder::spawn_unchecked`] and
/// joined here leave no such destructor (tested through FMPy in a
/// subprocess: `tests/python/test_uq_study.py`).
#[allow(unsafe_code)] // starting threads that borrow: every one is joined before the borrows end
pub(super) fn fly_on_threads<T: KernelLanes>(
    isa: InstructionSet,
    groups: &mut [LaneGroup<T>],
    per_thread: usize,
    shared: &Shared,
    start: Clock,
    t_end_s: f64,
) -> Clock {
    let mut chunks = groups.chunks_mut(per_thread.max(1));
    let Some(first) = chunks.next() else { return start };
    // Each started thread takes its chunk out of its slot; a slot still full
    // after the joins is a chunk whose thread could not be started.
    let mut slots: Vec<Option<&mut [LaneGroup<T>]>> = chunks.map(Some).collect();
    // Declared after `slots`, so dropped (joining every thread) before it,
    // on the normal path and when a panic unwinds through here alike.
    let mut running = JoinOnDrop(Vec::with_capacity(slots.len()));
    for slot in &mut slots {
        let job = move || slot.take().map(|chunk| run_chunk(isa, chunk, shared, start, t_end_s));
        // SAFETY: the thread borrows `slot`, `shared` and through the slot a
        // chunk of `groups`, all of which outlive this function; `running`
        // joins the thread before the function returns or unwinds, and
        // `slots` is not read again until every thread is joined.
        if let Ok(handle) = unsafe { std::thread::Builder::new().spawn_unchecked(job) } {
            running.0.push(handle);
        }
    }
    let clock = run_chunk(isa, first, shared, start, t_end_s);
    // One at a time out of `running`: if a thread panicked, the others are
    // still in it and joined by its drop while the panic goes on.
    while let Some(handle) = running.0.pop() {
        if let Err(panic) = handle.join() {
            std::panic::resume_unwind(panic);
        }
    }
    for chunk in slots.into_iter().flatten() {
        run_chunk(isa, chunk, shared, start, t_end_s);
    }
    clock
}

/// Joins every thread it holds when dropped.
struct JoinOnDrop<T>(Vec<std::thread::JoinHandle<T>>);

impl<T> Drop for JoinOnDrop<T> {
    fn drop(&mut self) {
        for handle in self.0.drain(..) {
            let _finished_or_panicked = handle.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{MIN_LANE_STEPS_PER_THREAD, steps_in, threads_worth_starting};

    #[test]
    fn a_call_spanning_ten_grid_steps_counts_ten_whatever_the_rounding() {
        // The grid instants k ms of a 150 s mission at 0.01 s calls: the raw
        // quotient is 10.000000000000002 for almost half of them.
        for k in 0..15_000 {
            let (from, to) = (f64::from(k) * 1e-3, f64::from(k + 10) * 1e-3);
            assert_eq!(steps_in(to - from, 1e-3), 10, "from {from} s");
        }
        assert_eq!(steps_in(0.0105, 1e-3), 11);
        assert_eq!(steps_in(f64::MAX, 1e-3), usize::MAX);
    }

    #[test]
    fn a_call_too_short_for_two_threads_stays_on_one() {
        // 0.01 s of 1 ms steps for 32 vehicles: 32 lanes x 10 steps.
        assert_eq!(threads_worth_starting(32, 10, 2), 1);
        assert_eq!(threads_worth_starting(0, 0, 4), 1);
        assert_eq!(threads_worth_starting(100, 0, 4), 1);
    }

    #[test]
    fn a_long_call_uses_every_thread_and_saturates() {
        assert_eq!(threads_worth_starting(80, 10, 2), 2);
        assert_eq!(threads_worth_starting(24, 300, 5), 5);
        assert_eq!(threads_worth_starting(usize::MAX, usize::MAX, 7), 7);
    }

    #[test]
    fn the_threads_started_get_the_least_work_on_average_and_no_more_are_left_idle() {
        for lanes in (0..96).step_by(4) {
            for steps in 0..240 {
                for threads in 1..9 {
                    let used = threads_worth_starting(lanes, steps, threads);
                    let work = lanes * steps;
                    assert!((1..=threads).contains(&used));
                    if used > 1 {
                        assert!(work / used >= MIN_LANE_STEPS_PER_THREAD);
                    }
                    if used < threads {
                        assert!(work < (used + 1) * MIN_LANE_STEPS_PER_THREAD);
                    }
                }
            }
        }
    }
}
