//! The lane kernel: a chunk of lane groups flown from one clock to an end
//! time, segment by segment with RK4 under the held commands and a
//! controller sample where due: `ClosedLoop::integrate_to` for a group of
//! vehicles at once. One entry of the instruction-set dispatch
//! ([`crate::numerics::isa`]), generic over the lane type the groups are
//! stored in (the one laid out for the instruction set: see
//! [`super::Ensemble::set_instruction_set`]), which it flies in place.

use super::lane_group::{KernelLanes, LaneGroup};
use crate::control::{Controller, MeasurementOf, Reference, SampleGrid, Timeline};
use crate::frames::attitude_rows;
use crate::numerics::is_close;
use crate::numerics::isa::{InstructionSet, Kernel, Supported};
use crate::physics::HeldInput;
use crate::physics::plant::{HeldDerivative, advance_with};

/// What every vehicle shares and what does not change while advancing.
#[derive(Debug, Clone)]
pub(super) struct Shared {
    pub(super) controller: Controller,
    pub(super) timeline: Timeline,
    pub(super) h_s: f64,
    pub(super) start_time_s: f64,
}

/// The shared clock: time, sample grid, the reference of the held sample.
#[derive(Debug, Clone, Copy)]
pub(super) struct Clock {
    pub(super) time_s: f64,
    pub(super) grid: SampleGrid,
    pub(super) reference: Reference,
}

/// Advances `groups` from `start` to `t_end_s` in the copy of the kernel
/// compiled for the instruction set their lane type is laid out for
/// ([`KernelLanes::dispatch`]: one copy per lane type, not one per lane type
/// and instruction set); returns the clock at the end.
#[allow(unsafe_code)] // the dispatch of the lane type, given its groups
pub(super) fn run_chunk<T: KernelLanes>(
    isa: InstructionSet,
    groups: &mut [LaneGroup<T>],
    shared: &Shared,
    start: Clock,
    t_end_s: f64,
) -> Clock {
    if groups.is_empty() {
        return start;
    }
    let chunk = Chunk {
        groups,
        shared,
        start,
        t_end_s,
    };
    // SAFETY: `groups` holds a group of `T`, and a `LaneGroup` is made only
    // by `LaneGroup::of` with `T::Proof` (or cloned from one).
    unsafe { T::dispatch(isa, chunk) }
}

/// The kernel of [`run_chunk`].
struct Chunk<'a, T> {
    groups: &'a mut [LaneGroup<T>],
    shared: &'a Shared,
    start: Clock,
    t_end_s: f64,
}

impl<T: KernelLanes> Kernel for Chunk<'_, T> {
    type Output = Clock;
    /// Each group from `start` to `t_end_s`, in place; all of them end on
    /// the same clock. The lane type was chosen for the instruction set
    /// when the groups were laid out, so nothing here depends on `isa`.
    #[inline(always)]
    fn run(self, _isa: Supported) -> Clock {
        let Chunk {
            groups,
            shared,
            start,
            t_end_s,
        } = self;
        let mut clock = start;
        for group in groups {
            clock = start;
            integrate_group(group, shared, &mut clock, t_end_s);
        }
        clock
    }
}

/// `ClosedLoop::integrate_to` for a lane group: segments between samples,
/// each advanced with RK4 under the held commands, then the sample if due.
#[inline(always)]
fn integrate_group<T: KernelLanes>(group: &mut LaneGroup<T>, shared: &Shared, clock: &mut Clock, t_end_s: f64) {
    let no_disturbance = [T::splat(0.0); 3];
    while clock.time_s < t_end_s {
        let next = clock.grid.next_sample_time_s();
        let segment_end = if next < t_end_s && !is_close(next, t_end_s) {
            next
        } else {
            t_end_s
        };
        let held = HeldInput::new(
            &group.coefficients,
            &group.held.rotor_speed_cmd_rad_s,
            &no_disturbance,
            &no_disturbance,
        );
        let derivative = HeldDerivative {
            coefficients: &group.coefficients,
            input: &held,
        };
        let new_state = advance_with(&group.state, segment_end - clock.time_s, shared.h_s, &derivative);
        group.accept(&new_state, clock.time_s);
        clock.time_s = segment_end;
        sample_if_due(group, shared, clock);
    }
}

/// `ClosedLoop::sample_if_due` for a lane group.
#[inline(always)]
pub(super) fn sample_if_due<T: KernelLanes>(group: &mut LaneGroup<T>, shared: &Shared, clock: &mut Clock) {
    if clock.grid.is_due(clock.time_s) {
        let t_k = clock.grid.next_sample_time_s();
        let reference = shared.timeline.reference(t_k - shared.start_time_s);
        let x = &group.state;
        let y = MeasurementOf {
            position_m: [x[0], x[1], x[2]],
            velocity_m_s: [x[3], x[4], x[5]],
            attitude_rows: attitude_rows(&[x[6], x[7], x[8], x[9]]),
            body_rate_rad_s: [x[10], x[11], x[12]],
        };
        let output = shared
            .controller
            .evaluate_with(&reference, &y, &group.previous_cmd_rad_s);
        group.commit(&output);
        clock.grid.commit();
        clock.reference = reference;
    }
}
