//! `HexaAirshipEnsemble` through its FMI 3.0 C entry points allocates
//! nothing in steady state: after the first steps, a hundred
//! `fmi3DoStep`s, each followed by a read of every output array
//! (`fmi3GetFloat64`, `fmi3GetBoolean`), make no heap allocation. Counted
//! by this binary's global allocator on the thread that drives the FMU (not
//! the test harness's own), for ensembles that stay on the caller's thread
//! at 0.01 s steps (one lane group, and three with a partial last one): an
//! ensemble large enough to start threads allocates in starting them (the
//! model crate's `threads.rs`).

use hexa_airship::fmi::EnsembleFmu;
use hexa_airship::fmi::core::Model;
use hexa_airship::fmi::fmi3::Fmi3Description;
use hexa_airship::fmi::fmi3::entry::{
    fmi3DoStep, fmi3EnterConfigurationMode, fmi3EnterInitializationMode, fmi3ExitConfigurationMode,
    fmi3ExitInitializationMode, fmi3FreeInstance, fmi3GetBoolean, fmi3GetFloat64, fmi3InstantiateCoSimulation,
    fmi3SetFloat64, fmi3SetUInt64,
};
use hexa_airship::fmi::fmi3::types::{Fmi3InstanceHandle, Fmi3Status};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting the allocations (and reallocations)
/// made through it on a thread that asked for it.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// True on the thread whose allocations are counted (no destructor, no allocation).
    static COUNTED_HERE: Cell<bool> = const { Cell::new(false) };
}

fn count_one() {
    if COUNTED_HERE.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

// SAFETY: every call is forwarded to `System` with its arguments unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

fn ok(status: Fmi3Status, call: &str) {
    assert!(matches!(status, Fmi3Status::Ok), "{call}: {status:?}");
}

/// Allocations made by `steps` steps of 0.01 s from `t0_s`, each followed
/// by a read of every output (the instance `c`, `n` vehicles): by
/// `fmi3DoStep`, `fmi3GetFloat64` and `fmi3GetBoolean`.
///
/// # Safety
/// `c` is a live instance of the ensemble in step mode at `t0_s`.
#[allow(unsafe_code)]
unsafe fn allocations_of_steps(
    c: Fmi3InstanceHandle,
    (reals, booleans): (&[u32], &[u32]),
    n: usize,
    t0_s: f64,
    steps: usize,
) -> [usize; 3] {
    let mut values = vec![0.0; 14 * n];
    let mut flags = vec![true; 2 * n];
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let mut made = [0; 3];
    let mut count = |call: usize, status: Fmi3Status, before: usize| {
        made[call] += ALLOCATIONS.load(Ordering::SeqCst) - before;
        ok(status, ["fmi3DoStep", "fmi3GetFloat64", "fmi3GetBoolean"][call]);
    };
    for k in 0..steps {
        let t = t0_s + k as f64 * 0.01;
        // SAFETY: a live instance and writable outputs, by the caller's contract.
        unsafe {
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            let status = fmi3DoStep(c, t, 0.01, true, &mut event, &mut terminate, &mut early, &mut last);
            count(0, status, before);
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            let status = fmi3GetFloat64(c, reals.as_ptr(), reals.len(), values.as_mut_ptr(), values.len());
            count(1, status, before);
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            let status = fmi3GetBoolean(c, booleans.as_ptr(), booleans.len(), flags.as_mut_ptr(), flags.len());
            count(2, status, before);
        }
    }
    assert!(
        values.iter().all(|x| x.is_finite()) && flags.iter().all(|f| !f),
        "{values:?}"
    );
    made
}

/// Flies `n` vehicles through the C entry points: the allocations of the
/// first 5 steps and of the 100 after them, per function.
#[allow(unsafe_code)]
fn allocations_per_phase(n: usize) -> ([usize; 3], [usize; 3]) {
    COUNTED_HERE.with(|here| here.set(true));
    let table = EnsembleFmu::build_table().expect("table");
    let vr = |name: &str| table.value_reference(name).expect("a variable of the ensemble");
    let token = CString::new(Fmi3Description::of::<EnsembleFmu>(&table).expect("description").token).expect("token");
    let name = CString::new("allocations").expect("name");
    let reals: Vec<u32> = ["r", "v", "phi", "theta", "psi", "F_cmd", "T_cmd", "F_b"]
        .iter()
        .map(|name| vr(name))
        .collect();
    let booleans = [vr("diverged"), vr("thrust_saturated")];
    // Ambients at which every vehicle hovers well inside its force bounds
    // (no warning from initialization or the steps).
    let t: Vec<f64> = (0..n).map(|i| 273.15 + 30.0 * (i as f64 + 0.5) / n as f64).collect();
    let p: Vec<f64> = (0..n)
        .map(|i| 104_000.0 - 8_000.0 * (i as f64 + 0.5) / n as f64)
        .collect();
    // SAFETY: valid strings and arrays, no callbacks; the instance is used by this thread only and freed.
    unsafe {
        let c: Fmi3InstanceHandle = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null(), "instantiated");
        ok(fmi3EnterConfigurationMode(c), "enter configuration");
        ok(fmi3SetUInt64(c, &vr("N"), 1, &(n as u64), 1), "N");
        ok(fmi3ExitConfigurationMode(c), "exit configuration");
        ok(fmi3SetFloat64(c, &vr("T_amb"), 1, t.as_ptr(), n), "T_amb");
        ok(fmi3SetFloat64(c, &vr("p_amb"), 1, p.as_ptr(), n), "p_amb");
        ok(fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 10.0), "init");
        ok(fmi3ExitInitializationMode(c), "exit init");
        let first = allocations_of_steps(c, (&reals, &booleans), n, 0.0, 5);
        let steady = allocations_of_steps(c, (&reals, &booleans), n, 0.05, 100);
        fmi3FreeInstance(c);
        (first, steady)
    }
}

#[test]
fn a_hundred_steps_and_reads_after_the_first_allocate_nothing() {
    for n in [8, 20] {
        let (first, steady) = allocations_per_phase(n);
        assert_eq!(
            steady, [0; 3],
            "N = {n}: allocations in 100 steps by fmi3DoStep, fmi3GetFloat64, fmi3GetBoolean (the first 5 made {first:?})"
        );
    }
}
