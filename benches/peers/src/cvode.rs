//! CVODE (SUNDIALS 6.4.1, Debian's libsundials-dev) through a small hand-written FFI: the
//! functions and constants of cvode.h, nvector_serial.h, sunmatrix_dense.h,
//! sunlinsol_dense.h and sunnonlinsol_fixedpoint.h that the two set-ups below call.
//!
//! - Adams-Moulton (orders 1-12) with fixed-point iteration: CVODE's set-up for non-stiff
//!   problems (no Jacobian, no linear solves).
//! - BDF (orders 1-5) with Newton iteration and a dense direct solver, the Jacobian by
//!   CVODE's difference quotients: the set-up FMPy and fmusim use for model exchange.
//!
//! Both with atol_i = rtol nominal_i (as the FMU and fmusim set them) and the output the way
//! CVODE gives it: `CVode(tout, CV_NORMAL)` per communication point, which steps past tout
//! and interpolates there (CVodeGetDky).

use crate::problem::{Problem, NA};
use crate::Counts;
use std::ffi::{c_int, c_long, c_void};

type Realtype = f64;
/// sunindextype: int64_t in this build (SUNDIALS_INT64_T in sundials_config.h).
type Index = i64;
type NVector = *mut c_void;
type SunContext = *mut c_void;
type SunMatrix = *mut c_void;
type SunLinearSolver = *mut c_void;
type SunNonlinearSolver = *mut c_void;
type RhsFn = unsafe extern "C" fn(Realtype, NVector, NVector, *mut c_void) -> c_int;

const CV_ADAMS: c_int = 1;
const CV_BDF: c_int = 2;
const CV_NORMAL: c_int = 1;
const CV_SUCCESS: c_int = 0;

#[link(name = "sundials_cvode")]
#[link(name = "sundials_nvecserial")]
#[link(name = "sundials_sunmatrixdense")]
#[link(name = "sundials_sunlinsoldense")]
#[link(name = "sundials_sunnonlinsolfixedpoint")]
extern "C" {
    fn SUNContext_Create(comm: *mut c_void, ctx: *mut SunContext) -> c_int;
    fn SUNContext_Free(ctx: *mut SunContext) -> c_int;
    fn N_VNew_Serial(length: Index, ctx: SunContext) -> NVector;
    fn N_VDestroy(v: NVector);
    fn N_VGetArrayPointer(v: NVector) -> *mut Realtype;
    fn CVodeCreate(lmm: c_int, ctx: SunContext) -> *mut c_void;
    fn CVodeInit(mem: *mut c_void, f: RhsFn, t0: Realtype, y0: NVector) -> c_int;
    fn CVodeSVtolerances(mem: *mut c_void, reltol: Realtype, abstol: NVector) -> c_int;
    fn CVodeSetUserData(mem: *mut c_void, data: *mut c_void) -> c_int;
    fn CVodeSetMaxNumSteps(mem: *mut c_void, mxsteps: c_long) -> c_int;
    fn CVodeSetLinearSolver(mem: *mut c_void, ls: SunLinearSolver, a: SunMatrix) -> c_int;
    fn CVodeSetNonlinearSolver(mem: *mut c_void, nls: SunNonlinearSolver) -> c_int;
    fn CVode(
        mem: *mut c_void,
        tout: Realtype,
        yout: NVector,
        tret: *mut Realtype,
        itask: c_int,
    ) -> c_int;
    fn CVodeGetNumSteps(mem: *mut c_void, n: *mut c_long) -> c_int;
    fn CVodeGetNumRhsEvals(mem: *mut c_void, n: *mut c_long) -> c_int;
    fn CVodeGetNumLinRhsEvals(mem: *mut c_void, n: *mut c_long) -> c_int;
    fn CVodeGetNumErrTestFails(mem: *mut c_void, n: *mut c_long) -> c_int;
    fn CVodeGetNumJacEvals(mem: *mut c_void, n: *mut c_long) -> c_int;
    fn CVodeFree(mem: *mut *mut c_void);
    fn SUNDenseMatrix(m: Index, n: Index, ctx: SunContext) -> SunMatrix;
    fn SUNMatDestroy(a: SunMatrix);
    fn SUNLinSol_Dense(y: NVector, a: SunMatrix, ctx: SunContext) -> SunLinearSolver;
    fn SUNLinSolFree(ls: SunLinearSolver) -> c_int;
    fn SUNNonlinSol_FixedPoint(y: NVector, m: c_int, ctx: SunContext) -> SunNonlinearSolver;
    fn SUNNonlinSolFree(nls: SunNonlinearSolver) -> c_int;
}

/// Which linear multistep method.
#[derive(Clone, Copy, Debug)]
pub enum Method {
    Adams,
    Bdf,
}

/// CVODE's right-hand side: the model's, through the [`Problem`] in `data`.
unsafe extern "C" fn rhs(t: Realtype, y: NVector, dy: NVector, data: *mut c_void) -> c_int {
    // SAFETY: `data` is the &Problem `run` registered, alive for the whole integration; y and
    // dy are serial vectors of NA elements that CVODE owns during the call.
    let (p, y, dy) = unsafe {
        (
            &*(data as *const Problem),
            std::slice::from_raw_parts(N_VGetArrayPointer(y), NA),
            std::slice::from_raw_parts_mut(N_VGetArrayPointer(dy), NA),
        )
    };
    p.rhs(t, y, dy);
    0
}

fn check(flag: c_int, what: &str) {
    assert!(flag >= CV_SUCCESS, "{what} returned {flag}");
}

fn nonnull<T>(p: *mut T, what: &str) -> *mut T {
    assert!(!p.is_null(), "{what} returned NULL");
    p
}

/// The run at relative tolerance `tol` with output every `h`, (speed, tip) into `out`.
pub fn run(p: &Problem, method: Method, tol: f64, h: f64, out: &mut Vec<[f64; 2]>) -> Counts {
    out.clear();
    let n = crate::n_steps(h);
    let mut c = Counts::default();
    // SAFETY: the SUNDIALS calling sequence: every object is created from the one context,
    // used while alive and freed once, after the CVODE memory that refers to it; the vectors
    // hold NA elements, the arrays written through N_VGetArrayPointer too.
    unsafe {
        let mut ctx: SunContext = std::ptr::null_mut();
        check(
            SUNContext_Create(std::ptr::null_mut(), &mut ctx),
            "SUNContext_Create",
        );
        let y = nonnull(N_VNew_Serial(NA as Index, ctx), "N_VNew_Serial");
        let atol = nonnull(N_VNew_Serial(NA as Index, ctx), "N_VNew_Serial");
        let ys = std::slice::from_raw_parts_mut(N_VGetArrayPointer(y), NA);
        ys.copy_from_slice(&p.y0());
        let a = std::slice::from_raw_parts_mut(N_VGetArrayPointer(atol), NA);
        for (a, n) in a.iter_mut().zip(p.nominals()) {
            *a = tol * n;
        }
        let lmm = match method {
            Method::Adams => CV_ADAMS,
            Method::Bdf => CV_BDF,
        };
        let mut mem = nonnull(CVodeCreate(lmm, ctx), "CVodeCreate");
        check(CVodeInit(mem, rhs, 0.0, y), "CVodeInit");
        check(CVodeSVtolerances(mem, tol, atol), "CVodeSVtolerances");
        check(
            CVodeSetUserData(mem, p as *const Problem as *mut c_void),
            "CVodeSetUserData",
        );
        check(CVodeSetMaxNumSteps(mem, 1_000_000), "CVodeSetMaxNumSteps");
        let (mut mat, mut ls, mut nls) = (
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        );
        match method {
            Method::Adams => {
                nls = nonnull(
                    SUNNonlinSol_FixedPoint(y, 0, ctx),
                    "SUNNonlinSol_FixedPoint",
                );
                check(CVodeSetNonlinearSolver(mem, nls), "CVodeSetNonlinearSolver");
            }
            Method::Bdf => {
                mat = nonnull(
                    SUNDenseMatrix(NA as Index, NA as Index, ctx),
                    "SUNDenseMatrix",
                );
                ls = nonnull(SUNLinSol_Dense(y, mat, ctx), "SUNLinSol_Dense");
                check(CVodeSetLinearSolver(mem, ls, mat), "CVodeSetLinearSolver");
            }
        }
        out.push(p.outputs(0.0, ys));
        let mut t = 0.0;
        for k in 1..=n {
            let tout = (k as f64 * h).min(crate::STOP);
            check(CVode(mem, tout, y, &mut t, CV_NORMAL), "CVode");
            let ys = std::slice::from_raw_parts(N_VGetArrayPointer(y), NA);
            out.push(p.outputs(tout, ys));
        }
        let get = |f: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int, what| {
            let mut v: c_long = 0;
            check(f(mem, &mut v), what);
            v as u64
        };
        c.steps = get(CVodeGetNumSteps, "CVodeGetNumSteps");
        c.rejected = get(CVodeGetNumErrTestFails, "CVodeGetNumErrTestFails");
        if let Method::Bdf = method {
            c.jacobians = get(CVodeGetNumJacEvals, "CVodeGetNumJacEvals");
            c.rhs_for_jacobian = get(CVodeGetNumLinRhsEvals, "CVodeGetNumLinRhsEvals");
        }
        let nfe = get(CVodeGetNumRhsEvals, "CVodeGetNumRhsEvals");
        debug_assert_eq!(nfe + c.rhs_for_jacobian, p.rhs.get());
        CVodeFree(&mut mem);
        if !nls.is_null() {
            SUNNonlinSolFree(nls);
        }
        if !ls.is_null() {
            SUNLinSolFree(ls);
        }
        if !mat.is_null() {
            SUNMatDestroy(mat);
        }
        N_VDestroy(atol);
        N_VDestroy(y);
        SUNContext_Free(&mut ctx);
    }
    c
}
