//! No heap allocation in the hot path: a counting global allocator, and the FMU's exported
//! functions called in this process (so that their allocations go through it). After
//! instantiate and initialization, many fmi2DoStep and fmi2GetReal calls must allocate
//! nothing; so must the model-exchange loop an importer runs (fmi2SetTime,
//! fmi2SetContinuousStates, fmi2GetDerivatives, fmi2GetReal).
//!
//! Only the allocations of the thread that measures are counted: the test harness runs other
//! tests on other threads meanwhile.

mod common;

use common::Fmu;
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::variables::ModelKind;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

fn note() {
    // try_with: no panic while a thread's locals are being torn down.
    let _ = COUNTING.try_with(|on| {
        if on.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

// SAFETY: forwards to the system allocator unchanged; the thread-local cells are
// const-initialised plain data, so touching them allocates nothing.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Heap allocations this thread makes while running `f`.
fn allocations(f: impl FnOnce()) -> u64 {
    COUNT.with(|c| c.set(0));
    COUNTING.with(|on| on.set(true));
    f();
    COUNTING.with(|on| on.set(false));
    COUNT.with(|c| c.get())
}

#[test]
fn the_counter_counts() {
    let n = allocations(|| {
        let v = std::hint::black_box(vec![1u8; 100]);
        drop(v);
    });
    assert_eq!(n, 1);
}

/// Every output's value reference of `kind`.
fn outputs(fmu: &Fmu) -> Vec<u32> {
    rp_fmu::variables::variables(fmu.kind)
        .filter(|v| v.causality == rp_fmu::variables::Causality::Output)
        .filter(|v| v.ty == rp_fmu::variables::Type::Real)
        .map(|v| v.vr)
        .collect()
}

fn cs_loop_allocations(kind: ModelKind, h: f64, steps: usize) -> u64 {
    let fmu = Fmu::new(kind);
    if kind != ModelKind::FlexibleArm {
        assert_eq!(fmu.set("supply.f", 50.0), fmi2OK);
    }
    fmu.init();
    let vrs = outputs(&fmu);
    let mut values = vec![0.0; vrs.len()];
    let n = allocations(|| {
        for k in 0..steps {
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
            // SAFETY: vrs and values hold vrs.len() elements.
            let s = unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
            assert_eq!(s, fmi2OK);
        }
    });
    assert!(values.iter().all(|v| v.is_finite()));
    n
}

#[test]
fn do_step_and_get_real_allocate_nothing() {
    for kind in ModelKind::ALL {
        for (h, steps) in [(1e-4, 5000), (1e-3, 500)] {
            let n = cs_loop_allocations(kind, h, steps);
            assert_eq!(
                n, 0,
                "{kind:?}: {n} heap allocations in {steps} fmi2DoStep + fmi2GetReal calls of step {h}"
            );
        }
    }
}

#[test]
fn the_model_exchange_loop_allocates_nothing() {
    for kind in ModelKind::ALL {
        let fmu = Fmu::new_me(kind);
        fmu.init();
        let vrs = outputs(&fmu);
        let mut values = vec![0.0; vrs.len()];
        let nx = match kind {
            ModelKind::RpDrive => 9,
            ModelKind::FlexibleArm => 12,
            ModelKind::RpSystem => 21,
            ModelKind::RpRobot => 28,
            ModelKind::RpAxes => 16,
            // Not in ModelKind::ALL: the controller has no model exchange.
            ModelKind::RpController => 0,
        };
        let mut x = vec![0.0; nx];
        let mut dx = vec![0.0; nx];
        // SAFETY: the FMI calling sequence with arrays of the declared sizes.
        unsafe {
            let mut info = std::mem::zeroed::<fmi2EventInfo>();
            assert_eq!(fmi2NewDiscreteStates(fmu.c, &mut info), fmi2OK);
            assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
            assert_eq!(fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), nx), fmi2OK);
        }
        // Explicit Euler at 1e-6 s: the loop an ODE solver around the FMU runs.
        let h = 1e-6;
        let n = allocations(|| {
            for k in 1..=2000 {
                // SAFETY: as above.
                unsafe {
                    assert_eq!(fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), nx), fmi2OK);
                    for (x, d) in x.iter_mut().zip(&dx) {
                        *x += h * d;
                    }
                    assert_eq!(fmi2SetTime(fmu.c, k as f64 * h), fmi2OK);
                    assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), nx), fmi2OK);
                    let s = fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
                    assert_eq!(s, fmi2OK);
                }
            }
        });
        assert_eq!(
            n, 0,
            "{kind:?}: {n} heap allocations in 2000 model-exchange steps"
        );
    }
}

#[path = "fmi3/harness.rs"]
mod harness;

#[test]
fn fmi3_do_step_and_get_float64_allocate_nothing_after_initialization() {
    use fmi_sys::fmi3::fmi3OK;
    use rp_fmu::fmi3::exports::{fmi3DoStep, fmi3GetFloat64};
    for kind in ModelKind::ALL {
        // Logging off: an importer that logs pays for the messages it asked for.
        let fmu = harness::Fmu3::cs_with(kind, harness::CsOptions::default());
        fmu.init();
        // Every output, arrays whole.
        let vrs: Vec<u32> = rp_fmu::fmi3::arrays::variables3(kind)
            .iter()
            .filter(|v| v.first().causality == rp_fmu::variables::Causality::Output)
            .filter(|v| v.first().ty == rp_fmu::variables::Type::Real)
            .map(|v| v.vr)
            .collect();
        let n: usize = rp_fmu::fmi3::arrays::variables3(kind)
            .iter()
            .filter(|v| vrs.contains(&v.vr))
            .map(|v| v.elements.len())
            .sum();
        let mut values = vec![0.0; n];
        let (mut e, mut t, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        let count = allocations(|| {
            for k in 0..2000 {
                let st = unsafe {
                    fmi3DoStep(
                        fmu.c,
                        k as f64 * 1e-4,
                        1e-4,
                        1,
                        &mut e,
                        &mut t,
                        &mut early,
                        &mut last,
                    )
                };
                assert_eq!(st, fmi3OK);
                let st = unsafe {
                    fmi3GetFloat64(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n)
                };
                assert_eq!(st, fmi3OK);
            }
        });
        assert_eq!(count, 0, "{kind:?}: fmi3DoStep + fmi3GetFloat64 allocated");
    }
}
