//! The exported FMI 3.0 functions of features this FMU does not have:
//! variable dependencies, directional and adjoint derivatives, output
//! derivatives, scheduled execution and clocks. Each is refused with the
//! reason (the attribute of the model description that says so).

use super::state_table::Call;
use super::types::*;
use super::version::Fmi3;
use crate::fmi::export::serve::refuse;

/// A function with a state mask that this FMU declares it does not provide.
///
/// # Safety
/// See [`super::entry`].
unsafe fn not_provided(instance: Fmi3InstanceHandle, call: Call, why: &str) -> Fmi3Status {
    // SAFETY: the exported caller forwards its contract.
    unsafe { crate::fmi::export::serve::not_provided::<Fmi3>(instance, call, why) }
}

/// `fmi3GetNumberOfVariableDependencies`: not provided (the dependencies
/// are in the model description; `providesPerElementDependencies = false`).
///
/// # Safety
/// See [`super::entry`]; `n_dependencies` is not written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: Fmi3InstanceHandle,
    _value_reference: Fmi3ValueReference,
    _n_dependencies: *mut usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            instance,
            Call::GetNumberOfVariableDependencies,
            "providesPerElementDependencies = false",
        )
    }
}

/// `fmi3GetVariableDependencies`: not provided.
///
/// # Safety
/// See [`super::entry`]; the arrays are not written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: Fmi3InstanceHandle,
    _dependent: Fmi3ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut Fmi3ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut Fmi3DependencyKind,
    _n_dependencies: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            instance,
            Call::GetVariableDependencies,
            "providesPerElementDependencies = false",
        )
    }
}

/// `fmi3GetDirectionalDerivative`: not provided.
///
/// # Safety
/// See [`super::entry`]; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: Fmi3InstanceHandle,
    _unknowns: *const Fmi3ValueReference,
    _n_unknowns: usize,
    _knowns: *const Fmi3ValueReference,
    _n_knowns: usize,
    _seed: *const f64,
    _n_seed: usize,
    _sensitivity: *mut f64,
    _n_sensitivity: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            instance,
            Call::GetDirectionalDerivative,
            "providesDirectionalDerivatives = false",
        )
    }
}

/// `fmi3GetAdjointDerivative`: not provided.
///
/// # Safety
/// See [`super::entry`]; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: Fmi3InstanceHandle,
    _unknowns: *const Fmi3ValueReference,
    _n_unknowns: usize,
    _knowns: *const Fmi3ValueReference,
    _n_knowns: usize,
    _seed: *const f64,
    _n_seed: usize,
    _sensitivity: *mut f64,
    _n_sensitivity: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            instance,
            Call::GetAdjointDerivative,
            "providesAdjointDerivatives = false",
        )
    }
}

/// `fmi3GetOutputDerivatives`: not provided.
///
/// # Safety
/// See [`super::entry`]; the arrays are not read or written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: Fmi3InstanceHandle,
    _value_references: *const Fmi3ValueReference,
    _nvr: usize,
    _orders: *const i32,
    _values: *mut f64,
    _n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { not_provided(instance, Call::GetOutputDerivatives, "maxOutputDerivativeOrder = 0") }
}

/// `fmi3EvaluateDiscreteStates`: not provided (`providesEvaluateDiscreteStates = false`).
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: Fmi3InstanceHandle) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        refuse::<Fmi3>(
            instance,
            "fmi3EvaluateDiscreteStates",
            "providesEvaluateDiscreteStates = false",
        )
    }
}

/// `fmi3ActivateModelPartition`: scheduled execution is not provided.
///
/// # Safety
/// See [`super::entry`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: Fmi3InstanceHandle,
    _clock_reference: Fmi3ValueReference,
    _activation_time: f64,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        refuse::<Fmi3>(
            instance,
            "fmi3ActivateModelPartition",
            "no <ScheduledExecution> interface",
        )
    }
}

/// Clock functions: this FMU declares no Clock variable, so every call is refused.
macro_rules! no_clocks {
    ($name:ident ( $($arg:ident : $ty:ty),* )) => {
        #[doc = concat!("`", stringify!($name), "`: this FMU has no clocks.")]
        ///
        /// # Safety
        /// See [`super::entry`]; the arrays are not read or written.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: Fmi3InstanceHandle, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded contract.
            unsafe {
                refuse::<Fmi3>(instance, stringify!($name), "this FMU declares no Clock variables")
            }
        }
    };
}

no_clocks!(fmi3GetClock(_vrs: *const Fmi3ValueReference, _nvr: usize, _values: *mut Fmi3Clock));
no_clocks!(fmi3SetClock(_vrs: *const Fmi3ValueReference, _nvr: usize, _values: *const Fmi3Clock));
no_clocks!(fmi3GetIntervalDecimal(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _intervals: *mut f64,
    _qualifiers: *mut Fmi3IntervalQualifier
));
no_clocks!(fmi3GetIntervalFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *mut u64,
    _resolutions: *mut u64,
    _qualifiers: *mut Fmi3IntervalQualifier
));
no_clocks!(fmi3GetShiftDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _shifts: *mut f64));
no_clocks!(fmi3GetShiftFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *mut u64,
    _resolutions: *mut u64
));
no_clocks!(fmi3SetIntervalDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _intervals: *const f64));
no_clocks!(fmi3SetIntervalFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *const u64,
    _resolutions: *const u64
));
no_clocks!(fmi3SetShiftDecimal(_vrs: *const Fmi3ValueReference, _nvr: usize, _shifts: *const f64));
no_clocks!(fmi3SetShiftFraction(
    _vrs: *const Fmi3ValueReference,
    _nvr: usize,
    _counters: *const u64,
    _resolutions: *const u64
));
