//! The 75 exported FMI 3.0 functions of `fmi3Functions.h`. Each is thin: check the pointer,
//! then the state, then the arguments; call safe Rust in [`Instance`]; map the result to an
//! `fmi3Status`, all behind one panic barrier, because a Rust panic unwinding into C is
//! undefined behaviour. Scheduled Execution, clocks and EvaluateDiscreteStates are not
//! declared: they answer fmi3Error with a message (and the instance moves to Terminated).

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::arrays::by_vr3;
use super::description::token;
use super::instance::{
    CallResult, Fail, Function, Instance, IntermediateUpdate, State, StepEnd, Type3,
};
use super::logger::{Category, Logger};
use crate::fmu::core::wrong_type;
use crate::fmu::ffi::{
    c_str, c_strings, copy_serialized, free_at, given, out, restore_from, save_into, slice,
    slice_mut,
};
use fmi_sys::fmi3::*;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Runs `body` on the instance behind `c` after the pointer and state checks, behind the panic
/// barrier, and turns its result into a status (logging every non-OK one, if logging is on).
fn call(
    c: fmi3Instance,
    name: &str,
    f: Function,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi3Status {
    if c.is_null() {
        // No instance, so no logger to tell.
        return fmi3Error;
    }
    // SAFETY: a non-null fmi3Instance is, by the FMI contract, a pointer that an
    // fmi3Instantiate* returned and fmi3FreeInstance has not yet freed; the importer does not
    // call into one instance from two threads at once, and no other reference to it lives
    // during the call (the DoStep loop drops its borrow before every callback).
    let inst = unsafe { &mut *(c as *mut Instance) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        inst.debug(Category::Calls, || name.to_string());
        inst.check_state(f)?;
        body(inst)
    }));
    match result {
        Ok(Ok(())) => fmi3OK,
        Ok(Err(fail)) => inst.fail(name, &fail),
        Err(_) => inst.fail(
            name,
            &Fail::error("internal error (a panic was caught); reset or free the instance"),
        ),
    }
}

fn flag(b: bool) -> fmi3Boolean {
    if b {
        fmi3True
    } else {
        fmi3False
    }
}

// ---------------------------------------------------------------------------------------------
// Common functions

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*; `categories` holds `n` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    call(c, "fmi3SetDebugLogging", Function::Settable, |inst| {
        // SAFETY: FMI contract for the array argument.
        let names = unsafe { c_strings(categories, n) }?;
        inst.set_debug_logging(logging_on != fmi3False, &names)
    })
}

/// What fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation share.
struct Request<'a> {
    function: &'a str,
    name: fmi3String,
    token: fmi3String,
    resources: fmi3String,
    logging_on: bool,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    model_exchange: bool,
    event_mode_used: bool,
    early_return_allowed: bool,
    n_required: usize,
    intermediate: fmi3IntermediateUpdateCallback,
}

/// Creates the instance, or logs why not (if logging is on) and returns NULL.
///
/// # Safety
/// The string arguments are NULL or NUL-terminated.
unsafe fn instantiate(r: Request) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::new(r.log_message, r.env, r.logging_on);
        let error = |msg: &str| {
            logger.log(
                fmi3Error,
                Category::Error,
                &format!("{}: {msg}", r.function),
            );
            ptr::null_mut()
        };
        // SAFETY: NULL or C strings per the caller.
        let (name, tok) = unsafe { (c_str(r.name), c_str(r.token)) };
        if name.is_none_or(|n| n.trim().is_empty()) {
            return error("the instance name is NULL, empty or not UTF-8");
        }
        let Some(tok) = tok else {
            return error("the instantiation token is NULL or not UTF-8");
        };
        // SAFETY: NULL or a C string per the caller.
        let resources = unsafe { c_str(r.resources) }.filter(|p| !p.is_empty());
        let kind = match crate::fmu::controller::model_for_token(
            tok,
            resources.map(std::path::Path::new),
            token,
        ) {
            Ok(kind) => kind,
            Err(e) => return error(&format!("instantiation token {e}")),
        };
        if kind.is_controller() && r.model_exchange {
            return error("RPController is co-simulation only: it declares no ModelExchange");
        }
        if let Some(served) = crate::fmu::library::served_model().filter(|m| *m != kind) {
            return error(&format!(
                "token {tok} belongs to {}, but this binary is {}.so, whose token is {}",
                kind.identifier(),
                served.identifier(),
                token(served)
            ));
        }
        if r.n_required > 0 {
            return error(
                "requiredIntermediateVariables given, but no variable is declared with \
                 intermediateUpdate=\"true\"",
            );
        }
        let intermediate = IntermediateUpdate {
            callback: r.intermediate,
            env: r.env,
        };
        let (me, ev, er) = (r.model_exchange, r.event_mode_used, r.early_return_allowed);
        let fresh = Logger::new(r.log_message, r.env, r.logging_on);
        match Instance::new(kind, me, ev, er, intermediate, fresh) {
            Ok(inst) => Box::into_raw(Box::new(inst)) as fmi3Instance,
            Err(e) => error(&e),
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

/// # Safety
/// FMI 3.0 contract: string arguments are NULL or NUL-terminated. The plant models need no
/// resources; RPController reads its design from `resourcePath`.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is instantiate's.
    unsafe {
        instantiate(Request {
            function: "fmi3InstantiateModelExchange",
            name: instance_name,
            token: instantiation_token,
            resources: resource_path,
            logging_on: logging_on != fmi3False,
            env,
            log_message,
            model_exchange: true,
            event_mode_used: false,
            early_return_allowed: false,
            n_required: 0,
            intermediate: None,
        })
    }
}

/// # Safety
/// FMI 3.0 contract: string arguments are NULL or NUL-terminated. The plant models need no
/// resources; RPController reads its design from `resourcePath`.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is instantiate's.
    unsafe {
        instantiate(Request {
            function: "fmi3InstantiateCoSimulation",
            name: instance_name,
            token: instantiation_token,
            resources: resource_path,
            logging_on: logging_on != fmi3False,
            env,
            log_message,
            model_exchange: false,
            event_mode_used: event_mode_used != fmi3False,
            early_return_allowed: early_return_allowed != fmi3False,
            n_required: n_required_intermediate_variables,
            intermediate: intermediate_update,
        })
    }
}

/// Scheduled Execution is not declared: always NULL, with a message if logging is on.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3PreemptionCallback,
    _unlock_preemption: fmi3PreemptionCallback,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        Logger::new(log_message, env, logging_on != fmi3False).log(
            fmi3Error,
            Category::Error,
            "fmi3InstantiateScheduledExecution: the models declare no Scheduled Execution interface",
        )
    });
    ptr::null_mut()
}

/// # Safety
/// FMI 3.0 contract: `c` is NULL or from fmi3Instantiate* and not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in instantiate and is freed only here, once.
    let inst = unsafe { Box::from_raw(c as *mut Instance) };
    inst.debug(Category::Calls, || "fmi3FreeInstance".to_string());
    // Dropping plain data cannot panic; the barrier is for certainty at the boundary.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    call(
        c,
        "fmi3EnterInitializationMode",
        Function::EnterInitializationMode,
        |inst| {
            let tol = (tolerance_defined != fmi3False).then_some(tolerance);
            let stop = (stop_time_defined != fmi3False).then_some(stop_time);
            inst.enter_initialization_mode(tol, start_time, stop)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3ExitInitializationMode",
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3EnterEventMode",
        Function::EnterEventMode,
        Instance::enter_event_mode,
    )
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    call(c, "fmi3Terminate", Function::Terminate, Instance::terminate)
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    call(c, "fmi3Reset", Function::Settable, Instance::reset)
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values: Float64 (reals), Int32 (integers), Int64 (enumerations), Boolean

macro_rules! served_type {
    ($get:ident, $set:ident, $t:ty, $ty3:expr) => {
        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` elements, `values` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            call(c, stringify!($get), Function::GetValues, |inst| {
                // SAFETY: FMI contract for the array arguments.
                let (vrs, out) = unsafe {
                    (
                        slice(vr, nvr, "valueReferences")?,
                        slice_mut(values, n_values, "values")?,
                    )
                };
                // Integer variables hold whole numbers inside the i32 range (checked when set).
                inst.get(vrs, $ty3, stringify!($get), n_values, |k, v| {
                    out[k] = v as $t
                })
            })
        }

        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` elements, `values` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            call(c, stringify!($set), Function::SetValues, |inst| {
                // SAFETY: FMI contract for the array arguments.
                let (vrs, vals) = unsafe {
                    (
                        slice(vr, nvr, "valueReferences")?,
                        slice(values, n_values, "values")?,
                    )
                };
                inst.set(vrs, $ty3, stringify!($set), n_values, |k| vals[k] as f64)
            })
        }
    };
}

served_type!(fmi3GetFloat64, fmi3SetFloat64, fmi3Float64, Type3::Float64);
served_type!(fmi3GetInt32, fmi3SetInt32, fmi3Int32, Type3::Int32);
served_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, Type3::Int64);
served_type!(fmi3GetBoolean, fmi3SetBoolean, fmi3Boolean, Type3::Boolean);

/// The models have no variables of this type: every value reference is wrong.
fn no_variables_of_type(inst: &Instance, vrs: &[u32], function: &str) -> CallResult {
    let Some(&vr) = vrs.first() else {
        return Ok(());
    };
    match by_vr3(inst.kind(), vr) {
        Some(v) => Err(wrong_type(v.first(), function)),
        None => Err(Fail::error(format!(
            "unknown value reference {vr}; {} has no variables of this type",
            inst.kind().identifier()
        ))),
    }
}

macro_rules! unserved_type {
    ($get:ident, $set:ident, $t:ty, $tc:ty) => {
        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` elements, `values` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            call(c, stringify!($get), Function::GetValues, |inst| {
                // SAFETY: FMI contract for the array arguments.
                let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
                // SAFETY: as above.
                unsafe { slice_mut(values, n_values, "values")? };
                no_variables_of_type(inst, vrs, stringify!($get))
            })
        }

        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` elements, `values` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $tc,
            n_values: usize,
        ) -> fmi3Status {
            call(c, stringify!($set), Function::SetValues, |inst| {
                // SAFETY: FMI contract for the array arguments.
                let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
                // SAFETY: as above.
                unsafe { slice(values, n_values, "values")? };
                no_variables_of_type(inst, vrs, stringify!($set))
            })
        }
    };
}

unserved_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, fmi3Float32);
unserved_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, fmi3Int8);
unserved_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, fmi3UInt8);
unserved_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, fmi3Int16);
unserved_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, fmi3UInt16);
unserved_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, fmi3UInt32);
unserved_type!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, fmi3UInt64);
unserved_type!(fmi3GetString, fmi3SetString, fmi3String, fmi3String);

/// # Safety
/// FMI 3.0 contract: `vr` holds `nvr` elements, `value_sizes` and `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    call(c, "fmi3GetBinary", Function::GetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        // SAFETY: as above.
        unsafe {
            (
                slice_mut(value_sizes, n_values, "valueSizes")?,
                slice_mut(values, n_values, "values")?,
            )
        };
        no_variables_of_type(inst, vrs, "fmi3GetBinary")
    })
}

/// # Safety
/// FMI 3.0 contract: `vr` holds `nvr` elements, `value_sizes` and `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    call(c, "fmi3SetBinary", Function::SetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        // SAFETY: as above.
        unsafe {
            (
                slice(value_sizes, n_values, "valueSizes")?,
                slice(values, n_values, "values")?,
            )
        };
        no_variables_of_type(inst, vrs, "fmi3SetBinary")
    })
}

fn undeclared(what: &str) -> CallResult {
    Err(Fail::error(format!(
        "the models declare no {what}; this function must not be called"
    )))
}

/// RPController's input clock cannot be read; the plant models declare no clocks.
///
/// # Safety
/// FMI 3.0 contract: `vr` holds `nvr` references.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    call(c, "fmi3GetClock", Function::Clocks, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        // SAFETY: as above.
        unsafe { slice_mut(values, nvr, "values")? };
        inst.get_clock(vrs)
    })
}

/// RPController's sampling clock: active takes a sample at the next fmi3UpdateDiscreteStates.
///
/// # Safety
/// FMI 3.0 contract: `vr` and `values` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    call(c, "fmi3SetClock", Function::Clocks, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, vals) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice(values, nvr, "values")?,
            )
        };
        let active: Vec<bool> = vals.iter().map(|v| *v != 0).collect();
        inst.set_clock(vrs, &active)
    })
}

// ---------------------------------------------------------------------------------------------
// Variable dependencies

/// # Safety
/// FMI 3.0 contract: `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetNumberOfVariableDependencies",
        Function::Dependencies,
        |inst| {
            // SAFETY: FMI contract for the out-pointer.
            let n = unsafe { out(n, "nDependencies") }?;
            *n = inst.dependencies(vr)?.len();
            Ok(())
        },
    )
}

/// # Safety
/// FMI 3.0 contract: the four arrays hold `n` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetVariableDependencies",
        Function::Dependencies,
        |inst| {
            let deps = inst.dependencies(dependent)?;
            if deps.len() != n {
                return Err(Fail::error(format!(
                "nDependencies is {n}; vr {dependent} has {} (ask fmi3GetNumberOfVariableDependencies)",
                deps.len()
            )));
            }
            // SAFETY: FMI contract for the array arguments.
            let (ed, ind, ei, kinds) = unsafe {
                (
                    slice_mut(element_indices_of_dependent, n, "elementIndicesOfDependent")?,
                    slice_mut(independents, n, "independents")?,
                    slice_mut(
                        element_indices_of_independents,
                        n,
                        "elementIndicesOfIndependents",
                    )?,
                    slice_mut(dependency_kinds, n, "dependencyKinds")?,
                )
            };
            for (k, (e, vr, ie, kind)) in deps.into_iter().enumerate() {
                (ed[k], ind[k], ei[k], kinds[k]) = (e, vr, ie, kind);
            }
            Ok(())
        },
    )
}

// ---------------------------------------------------------------------------------------------
// FMU state

/// # Safety
/// FMI 3.0 contract: `state` points to a writable fmi3FMUState.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call(c, "fmi3GetFMUState", Function::Settable, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { save_into(state, |id| inst.get_fmu_state(id)) }
    })
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // Allowed in Terminated, also after an error (§2.3.1): the state table says so.
    call(c, "fmi3SetFMUState", Function::Settable, |inst| {
        inst.set_fmu_state(given(state)?)
    })
}

/// # Safety
/// FMI 3.0 contract: `state` points to a writable fmi3FMUState.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call(c, "fmi3FreeFMUState", Function::Settable, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { free_at(state, |id| inst.free_fmu_state(id)) }
    })
}

/// # Safety
/// FMI 3.0 contract: `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    call(
        c,
        "fmi3SerializedFMUStateSize",
        Function::Settable,
        |inst| {
            let bytes = inst.serialize_fmu_state(given(state)?)?;
            // SAFETY: FMI contract for the out-pointer.
            *unsafe { out(size, "size") }? = bytes.len();
            Ok(())
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `bytes` holds `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    call(c, "fmi3SerializeFMUState", Function::Settable, |inst| {
        let data = inst.serialize_fmu_state(given(state)?)?;
        // SAFETY: FMI contract for the buffer.
        unsafe { copy_serialized(&data, bytes, size, "fmi3SerializedFMUStateSize") }
    })
}

/// # Safety
/// FMI 3.0 contract: `bytes` holds `size` readable bytes; `state` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    call(c, "fmi3DeserializeFMUState", Function::Settable, |inst| {
        // SAFETY: FMI contract for the buffer and the out-pointer.
        unsafe {
            restore_from(bytes, size, state, |d, id| {
                inst.deserialize_fmu_state(d, id)
            })
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Partial derivatives

/// The arguments of fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative as slices.
///
/// # Safety
/// Each array holds the number of elements given with it.
// The C signature's arguments, in its order.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
unsafe fn derivative_args<'a>(
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> CallResult<(&'a [u32], &'a [u32], &'a [f64], &'a mut [f64])> {
    // SAFETY: the caller's contract.
    unsafe {
        Ok((
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
            slice(seed, n_seed, "seed")?,
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?,
        ))
    }
}

/// # Safety
/// FMI 3.0 contract: each array holds the number of elements given with it.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetDirectionalDerivative",
        Function::Derivatives,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (u, k, s, out) = unsafe {
                derivative_args(
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }?;
            inst.directional_derivative(u, k, s, out)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: each array holds the number of elements given with it.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetAdjointDerivative",
        Function::Derivatives,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (u, k, s, out) = unsafe {
                derivative_args(
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }?;
            inst.adjoint_derivative(u, k, s, out)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Configuration, clocks, discrete states

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3EnterConfigurationMode",
        Function::EnterConfigurationMode,
        |_| undeclared("structural parameters"),
    )
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3ExitConfigurationMode",
        Function::ExitConfigurationMode,
        |_| Ok(()),
    )
}

/// The sampling clock's interval: controller.T_s, unchanged.
///
/// # Safety
/// FMI 3.0 contract: `vr`, `intervals` and `qualifiers` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    call(c, "fmi3GetIntervalDecimal", Function::Intervals, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, iv, q) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice_mut(intervals, nvr, "intervals")?,
                slice_mut(qualifiers, nvr, "qualifiers")?,
            )
        };
        let t_s = inst.interval_decimal(vrs)?;
        iv.fill(t_s);
        q.fill(fmi3IntervalUnchanged);
        Ok(())
    })
}

/// The sampling clock's shift: 0.
///
/// # Safety
/// FMI 3.0 contract: `vr` and `shifts` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    call(c, "fmi3GetShiftDecimal", Function::Intervals, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, sh) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice_mut(shifts, nvr, "shifts")?,
            )
        };
        inst.shift_decimal(vrs)?;
        sh.fill(0.0);
        Ok(())
    })
}

macro_rules! interval_refused {
    ($name:ident, $($arg:ident: $t:ty),*) => {
        /// Refused: the sampling clock's interval is a constant decimal (the plant models
        /// declare no clocks).
        ///
        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` references.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            $($arg: $t),*
        ) -> fmi3Status {
            $(let _ = $arg;)*
            call(c, stringify!($name), Function::Intervals, |inst| {
                // SAFETY: FMI contract for the array argument.
                let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
                inst.interval_refused(vrs, stringify!($name))
            })
        }
    };
}

interval_refused!(fmi3GetIntervalFraction, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
interval_refused!(fmi3GetShiftFraction, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
interval_refused!(fmi3SetIntervalDecimal, intervals: *const fmi3Float64);
interval_refused!(fmi3SetIntervalFraction, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
interval_refused!(fmi3SetShiftDecimal, shifts: *const fmi3Float64);
interval_refused!(fmi3SetShiftFraction, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3EvaluateDiscreteStates",
        Function::Undeclared,
        |_| undeclared("providesEvaluateDiscreteStates"),
    )
}

/// # Safety
/// FMI 3.0 contract: the out-pointers are writable (NULL ones are skipped, as the
/// Reference FMUs do).
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    call(
        c,
        "fmi3UpdateDiscreteStates",
        Function::UpdateDiscreteStates,
        |inst| {
            // SAFETY: FMI contract for the out-pointers.
            let outs = unsafe {
                (
                    out(discrete_states_need_update, "discreteStatesNeedUpdate")?,
                    out(terminate_simulation, "terminateSimulation")?,
                    out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
                    out(values_changed, "valuesOfContinuousStatesChanged")?,
                    out(next_event_time_defined, "nextEventTimeDefined")?,
                    out(next_event_time, "nextEventTime")?,
                )
            };
            let d = inst.update_discrete_states()?;
            *outs.0 = flag(d.needs_update && d.terminate.is_none());
            *outs.1 = flag(d.terminate.is_some());
            *outs.2 = fmi3False;
            *outs.3 = flag(d.states_changed);
            *outs.4 = flag(d.next_time_event.is_some());
            *outs.5 = d.next_time_event.unwrap_or(0.0);
            Ok(())
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Model exchange

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3EnterContinuousTimeMode",
        Function::EnterContinuousTimeMode,
        Instance::leave_event_mode,
    )
}

/// # Safety
/// FMI 3.0 contract: the out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    _no_set_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    call(
        c,
        "fmi3CompletedIntegratorStep",
        Function::CompletedIntegratorStep,
        |_| {
            // SAFETY: FMI contract for the out-pointers.
            let (e, t) = unsafe {
                (
                    out(enter_event_mode, "enterEventMode")?,
                    out(terminate_simulation, "terminateSimulation")?,
                )
            };
            // No step events: the state events have their indicators.
            (*e, *t) = (fmi3False, fmi3False);
            Ok(())
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    call(c, "fmi3SetTime", Function::SetTime, |inst| {
        inst.core().set_time(time)
    })
}

/// # Safety
/// FMI 3.0 contract: `x` holds `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3SetContinuousStates",
        Function::SetContinuousStates,
        // SAFETY: FMI contract for the array argument.
        |inst| {
            inst.core()
                .set_continuous_states(unsafe { slice(x, nx, "continuousStates") }?)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `dx` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: fmi3Instance,
    dx: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetContinuousStateDerivatives",
        Function::GetStateValues,
        // SAFETY: FMI contract for the array argument.
        |inst| {
            inst.core()
                .derivatives(unsafe { slice_mut(dx, nx, "derivatives") }?)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `z` holds `nz` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: fmi3Instance,
    z: *mut fmi3Float64,
    nz: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetEventIndicators",
        Function::GetStateValues,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            let z = unsafe { slice_mut(z, nz, "eventIndicators") }?;
            inst.core().event_indicators(z)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `x` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetContinuousStates",
        Function::GetStateValues,
        // SAFETY: FMI contract for the array argument.
        |inst| {
            inst.core()
                .continuous_states(unsafe { slice_mut(x, nx, "continuousStates") }?)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `nominals` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetNominalsOfContinuousStates",
        Function::GetStateValues,
        // SAFETY: FMI contract for the array argument.
        |inst| {
            inst.core()
                .nominals(unsafe { slice_mut(nominals, nx, "nominals") }?)
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetNumberOfEventIndicators",
        Function::GetNumbers,
        |inst| {
            // SAFETY: FMI contract for the out-pointer.
            *unsafe { out(n, "nEventIndicators") }? = inst.core().event_indicator_count();
            Ok(())
        },
    )
}

/// # Safety
/// FMI 3.0 contract: `n` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetNumberOfContinuousStates",
        Function::GetNumbers,
        |inst| {
            // SAFETY: FMI contract for the out-pointer.
            *unsafe { out(n, "nContinuousStates") }? = inst.core().nx();
            Ok(())
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// # Safety
/// FMI 3.0 contract: `c` from fmi3Instantiate*.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    call(
        c,
        "fmi3EnterStepMode",
        Function::EnterStepMode,
        Instance::leave_event_mode,
    )
}

/// # Safety
/// FMI 3.0 contract: `vr` and `orders` hold `nvr` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    call(
        c,
        "fmi3GetOutputDerivatives",
        Function::OutputDerivatives,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (v, o, x) = unsafe {
                (
                    slice(vr, nvr, "valueReferences")?,
                    slice(orders, nvr, "orders")?,
                    slice_mut(values, n_values, "values")?,
                )
            };
            inst.output_derivatives(v, o, n_values, x)
        },
    )
}

/// The four out-arguments of fmi3DoStep.
struct StepOuts {
    event: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early: *mut fmi3Boolean,
    last: *mut fmi3Float64,
}

impl StepOuts {
    /// Writes `end`.
    ///
    /// # Safety
    /// The pointers are NULL or writable.
    unsafe fn write(&self, end: &StepEnd) -> CallResult {
        // SAFETY: the caller's contract.
        unsafe {
            *out(self.event, "eventHandlingNeeded")? = flag(end.event_handling_needed);
            *out(self.terminate, "terminateSimulation")? = flag(end.terminate_simulation);
            *out(self.early, "earlyReturn")? = flag(end.early_return);
            *out(self.last, "lastSuccessfulTime")? = end.last_successful_time;
        }
        Ok(())
    }
}

/// # Safety
/// FMI 3.0 contract: the out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let outs = StepOuts {
        event: event_handling_needed,
        terminate: terminate_simulation,
        early: early_return,
        last: last_successful_time,
    };
    let mut callback = None;
    let status = call(c, "fmi3DoStep", Function::DoStep, |inst| {
        // SAFETY: checks every out-pointer before the step changes anything.
        unsafe { outs.write(&StepEnd::default()) }?;
        if inst.has_intermediate_update() {
            callback = Some(inst.begin_step(t, h)?);
            return Ok(());
        }
        let r = inst.do_step(t, h);
        let end = r
            .as_ref()
            .copied()
            .unwrap_or_else(|_| inst.step_end(false, false));
        // SAFETY: checked above.
        unsafe { outs.write(&end) }?;
        r.map(|_| ())
    });
    match callback {
        // SAFETY: the caller's contract, as for this function.
        Some((event, t_end)) if status == fmi3OK => unsafe {
            step_with_updates(c, event, t_end, &outs)
        },
        _ => status,
    }
}

/// fmi3DoStep with the importer's intermediate-update callback after every internal step.
/// The instance is borrowed only between callbacks, never across one: the importer may call
/// back into it.
///
/// # Safety
/// `c` is a live instance in Step Mode; `outs` are writable.
unsafe fn step_with_updates(
    c: fmi3Instance,
    event: Option<f64>,
    t_end: f64,
    outs: &StepOuts,
) -> fmi3Status {
    let mut target = event.unwrap_or(t_end);
    loop {
        let mut now = 0.0;
        let mut early_allowed = false;
        let mut update = None;
        let mut stopped = None;
        let status = call(c, "fmi3DoStep", Function::DoStep, |inst| {
            stopped = inst.advance(target, true)?;
            now = inst.core().time();
            early_allowed = inst.early_return_allowed();
            update = Some(inst.intermediate);
            inst.set_state(State::IntermediateUpdateMode);
            Ok(())
        });
        let Some(IntermediateUpdate {
            callback: Some(cb),
            env,
        }) = update.filter(|_| status == fmi3OK)
        else {
            return status;
        };
        let (mut requested, mut requested_time) = (fmi3False, now);
        // SAFETY: the importer's callback with its own environment; the out-arguments live on
        // this stack frame. No borrow of the instance is alive.
        unsafe {
            cb(
                env,
                now,
                fmi3False,
                fmi3False,
                fmi3True,
                flag(early_allowed),
                &mut requested,
                &mut requested_time,
            )
        };
        let mut finished = None;
        // Refused unless still in Intermediate Update Mode: a failed call of the importer's
        // from inside the callback has terminated the instance.
        let status = call(c, "fmi3DoStep", Function::IntermediateReturn, |inst| {
            inst.set_state(State::StepMode);
            let early_requested = requested != fmi3False && early_allowed;
            if stopped.is_none()
                && early_requested
                && requested_time > now
                && requested_time < target
            {
                // The importer asked to stop ahead of the current time: compute up to it.
                stopped = inst.advance(requested_time, false)?;
            }
            let at_target = inst.core().time() >= target;
            if let Some(ts) = stopped {
                // A state event left to Event Mode (early return is allowed, or the importer
                // drives Event Mode without it and the step never stops).
                finished = Some(inst.step_end(true, ts < t_end));
            } else if early_requested || (at_target && target < t_end && early_allowed) {
                finished = Some(inst.step_end(at_target && event.is_some(), true));
            } else if at_target && target < t_end {
                // The ramp end without early return: go on to t + h, report the event then.
                target = t_end;
            } else if at_target {
                finished = Some(inst.step_end(event.is_some() || inst.switched_in_step(), false));
            }
            if let Some(end) = &finished {
                // SAFETY: the caller's contract.
                unsafe { outs.write(end) }?;
            }
            Ok(())
        });
        if status != fmi3OK || finished.is_some() {
            return status;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Scheduled execution

/// Scheduled Execution is not declared.
///
/// # Safety
/// FMI 3.0 contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    c: fmi3Instance,
    _clock_reference: fmi3ValueReference,
    _activation_time: fmi3Float64,
) -> fmi3Status {
    call(
        c,
        "fmi3ActivateModelPartition",
        Function::Undeclared,
        |_| undeclared("Scheduled Execution interface"),
    )
}
