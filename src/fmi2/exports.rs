//! The 44 exported FMI 2.0 functions. Each is thin: check the pointer, then the state, then
//! the arguments; call safe Rust in [`Instance`]; map the result to an `fmi2Status` — all
//! behind one panic barrier, because a Rust panic unwinding into C is undefined behaviour.

// The C constants keep their FMI spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::description;
use super::instance::{status_not_available, CallResult, Fail, Function, Instance};
use super::logger::{log_raw, Category, Logger};
use crate::fmu::ffi::{
    c_str, c_strings, copy_serialized, free_at, given, out, restore_from, save_into, slice,
    slice_mut,
};
use crate::variables::Type;
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Runs `body` on the instance behind `c` after the pointer and state checks, behind the panic
/// barrier, and turns its result into a status (logging every non-OK one).
fn call(
    c: fmi2Component,
    name: &str,
    f: Function,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        // No instance, so no logger to tell.
        return fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is, by the FMI contract, a pointer that fmi2Instantiate
    // returned and fmi2FreeInstance has not yet freed; the importer does not call into one
    // instance from two threads at once, so this is the only reference during the call.
    let inst = unsafe { &mut *(c as *mut Instance) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        inst.debug(Category::Calls, || name.to_string());
        inst.check_state(f)?;
        body(inst)
    }));
    match result {
        Ok(Ok(())) if inst.take_warning() => fmi2Warning,
        Ok(Ok(())) => fmi2OK,
        Ok(Err(fail)) => inst.fail(name, &fail),
        Err(_) => inst.fail(
            name,
            &Fail::error("internal error (a panic was caught); reset or free the instance"),
        ),
    }
}

// ---------------------------------------------------------------------------------------------
// Common functions

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate; `categories` holds `n` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call(
        c,
        "fmi2SetDebugLogging",
        Function::SetDebugLogging,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            let names = unsafe { c_strings(categories, n) }?;
            inst.set_debug_logging(logging_on != fmi2False, &names)
        },
    )
}

/// The model whose GUID is `guid`.
/// Decodes a resource location URI to a path. Accepts `file:///abs`, `file:/abs` and
/// `file://localhost/abs`, with percent-escapes.
pub fn resource_path(uri: &str) -> Result<String, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| {
            uri.strip_prefix("file:/")
                .filter(|r| !r.starts_with('/'))
                .map(|r| format!("/{r}"))
        })
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI with an absolute path"))?;
    let bytes = rest.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = rest
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            let b = hex.ok_or_else(|| format!("bad percent-escape at byte {i} of \"{uri}\""))?;
            decoded.push(b);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(decoded).map_err(|_| format!("\"{uri}\" does not decode to UTF-8"))
}

/// # Safety
/// FMI 2.0 contract: string arguments are NULL or NUL-terminated; `functions` is NULL or
/// points to an `fmi2CallbackFunctions`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        // SAFETY: NULL or a valid struct per the caller; copied because the importer's memory
        // is only valid during this call.
        let Some(cb) = (unsafe { functions.as_ref() }).copied() else {
            return ptr::null_mut();
        };
        // SAFETY: NULL or C strings per the caller.
        let (name, guid_str, resources) =
            unsafe { (c_str(instance_name), c_str(guid), c_str(resource_location)) };
        let name_c = CString::new(name.unwrap_or("")).unwrap_or_default();
        let error = |msg: &str| {
            log_raw(
                cb.logger,
                cb.componentEnvironment,
                &name_c,
                fmi2Error,
                c"logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            ptr::null_mut()
        };
        if cb.logger.is_none() {
            return ptr::null_mut();
        }
        if name.is_none_or(|n| n.is_empty()) {
            return error("the instance name is NULL, empty or not UTF-8");
        }
        let Some(guid_str) = guid_str else {
            return error("the GUID is NULL or not UTF-8");
        };
        // RPController's design comes from its resources: a location that does not parse
        // leaves the plant models as they are (a warning below) and the controller on its
        // built-in design.
        let resource_dir = resources
            .filter(|r| !r.is_empty())
            .and_then(|r| resource_path(r).ok());
        let kind = match crate::fmu::controller::model_for_token(
            guid_str,
            resource_dir.as_deref().map(std::path::Path::new),
            description::guid,
        ) {
            Ok(kind) => kind,
            Err(e) => return error(&format!("GUID {e}")),
        };
        if let Some(served) = crate::fmu::library::served_model().filter(|m| *m != kind) {
            return error(&format!(
                "GUID {guid_str} belongs to {}, but this binary is {}.so, whose GUID is {}",
                kind.identifier(),
                served.identifier(),
                description::guid(served)
            ));
        }
        let model_exchange = match fmu_type {
            fmi2CoSimulation => false,
            fmi2ModelExchange if kind.is_controller() => {
                return error("RPController is co-simulation only: it declares no ModelExchange")
            }
            fmi2ModelExchange => true,
            other => {
                return error(&format!(
                    "fmuType {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                ))
            }
        };
        let logger = Logger::new(
            cb.logger,
            cb.componentEnvironment,
            name_c.clone(),
            logging_on != fmi2False,
        );
        let mut inst = match Instance::new(kind, model_exchange, logger) {
            Ok(i) => i,
            Err(e) => return error(&e),
        };
        // The plant models need no resources: a location that does not parse is worth a
        // warning, not a refusal.
        if resources.is_none() && !resource_location.is_null() {
            inst.warn(
                "fmi2Instantiate",
                "resource location ignored: it is not UTF-8",
            );
        }
        match resources.filter(|r| !r.is_empty()).map(resource_path) {
            Some(Err(e)) => inst.warn(
                "fmi2Instantiate",
                &format!("resource location ignored: {e}"),
            ),
            Some(Ok(path)) => inst.debug(Category::Calls, || {
                format!("fmi2Instantiate: resources at {path}")
            }),
            None => {}
        }
        inst.take_warning();
        Box::into_raw(Box::new(inst)) as fmi2Component
    });
    result.unwrap_or(ptr::null_mut())
}

/// # Safety
/// FMI 2.0 contract: `c` is NULL or from fmi2Instantiate and not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed only here, once.
    let inst = unsafe { Box::from_raw(c as *mut Instance) };
    inst.debug(Category::Calls, || "fmi2FreeInstance".to_string());
    // Dropping plain data cannot panic; the barrier is for certainty at the boundary.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetupExperiment",
        Function::SetupExperiment,
        |inst| {
            let tol = (tolerance_defined != fmi2False).then_some(tolerance);
            let stop = (stop_time_defined != fmi2False).then_some(stop_time);
            inst.setup_experiment(tol, start_time, stop)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2EnterInitializationMode",
        Function::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2ExitInitializationMode",
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", Function::Terminate, |inst| {
        if cfg!(feature = "panic-probe") {
            panic!("panic-probe: fmi2Terminate panics on purpose (test-only feature)");
        }
        inst.terminate()
    })
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", Function::Reset, Instance::reset)
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetReal", Function::GetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get(vrs, Type::Real, |k, v| values[k] = v)
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2GetInteger", Function::GetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        // Integer variables hold whole numbers well inside the i32 range (checked when set).
        inst.get(vrs, Type::Integer, |k, v| values[k] = v as fmi2Integer)
    })
}

/// String: the models have no such variables, so any value reference is wrong.
fn no_variables_of_type(inst: &mut Instance, vrs: &[fmi2ValueReference], ty: &str) -> CallResult {
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(Fail::error(format!(
            "value reference {vr}: {} has no {ty} variables",
            inst.kind().identifier()
        ))),
    }
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2GetBoolean", Function::GetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get(vrs, Type::Boolean, |k, v| {
            values[k] = if v != 0.0 { fmi2True } else { fmi2False }
        })
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call(c, "fmi2GetString", Function::GetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let vrs = unsafe { slice(vr, nvr, "vr")? };
        // SAFETY: as above.
        unsafe { slice_mut(value, nvr, "value")? };
        no_variables_of_type(inst, vrs, "String")
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetReal", Function::SetValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set(vrs, Type::Real, |k| values[k])
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2SetInteger", Function::SetDiscreteValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set(vrs, Type::Integer, |k| f64::from(values[k]))
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2SetBoolean", Function::SetDiscreteValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let (vrs, values) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        // C's truth: any non-zero fmi2Boolean is true.
        inst.set(vrs, Type::Boolean, |k| {
            f64::from(u8::from(values[k] != fmi2False))
        })
    })
}

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call(c, "fmi2SetString", Function::SetDiscreteValues, |inst| {
        // SAFETY: FMI contract for the array arguments.
        let vrs = unsafe { slice(vr, nvr, "vr")? };
        // SAFETY: as above.
        unsafe { slice(value, nvr, "value")? };
        no_variables_of_type(inst, vrs, "String")
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state and directional derivatives

// An fmi2FMUstate is only an identity here: the instance keeps the states it hands out and
// looks a pointer up among them, so a stale or foreign pointer is refused, never dereferenced.

/// # Safety
/// FMI 2.0 contract: `state` points to a writable fmi2FMUstate.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2GetFMUstate", Function::FmuState, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { save_into(state, |id| inst.get_fmu_state(id)) }
    })
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2SetFMUstate", Function::FmuState, |inst| {
        inst.set_fmu_state(given(state)?)
    })
}

/// # Safety
/// FMI 2.0 contract: `state` points to a writable fmi2FMUstate.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2FreeFMUstate", Function::FmuState, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { free_at(state, |id| inst.free_fmu_state(id)) }
    })
}

/// # Safety
/// FMI 2.0 contract: `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    call(
        c,
        "fmi2SerializedFMUstateSize",
        Function::FmuState,
        |inst| {
            let bytes = inst.serialize_fmu_state(given(state)?)?;
            // SAFETY: FMI contract for the out-pointer.
            *unsafe { out(size, "size") }? = bytes.len();
            Ok(())
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `bytes` holds `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call(c, "fmi2SerializeFMUstate", Function::FmuState, |inst| {
        let data = inst.serialize_fmu_state(given(state)?)?;
        // SAFETY: FMI contract for the buffer.
        unsafe { copy_serialized(&data, bytes, size, "fmi2SerializedFMUstateSize") }
    })
}

/// # Safety
/// FMI 2.0 contract: `bytes` holds `size` readable bytes; `state` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2DeSerializeFMUstate", Function::FmuState, |inst| {
        // SAFETY: FMI contract for the buffer and the out-pointer.
        unsafe {
            restore_from(bytes, size, state, |d, id| {
                inst.deserialize_fmu_state(d, id)
            })
        }
    })
}

/// # Safety
/// FMI 2.0 contract: the arrays hold `n_unknown` and `n_known` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2GetDirectionalDerivative",
        Function::DirectionalDerivative,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (u, k, seed, res) = unsafe {
                (
                    slice(unknown, n_unknown, "vUnknown_ref")?,
                    slice(known, n_known, "vKnown_ref")?,
                    slice(dv_known, n_known, "dvKnown")?,
                    slice_mut(dv_unknown, n_unknown, "dvUnknown")?,
                )
            };
            inst.directional_derivative(u, k, seed, res)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// # Safety
/// FMI 2.0 contract: the arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetRealInputDerivatives",
        Function::InputDerivatives,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (v, o, x) = unsafe {
                (
                    slice(vr, nvr, "vr")?,
                    slice(order, nvr, "order")?,
                    slice(value, nvr, "value")?,
                )
            };
            inst.set_input_derivatives(v, o, x)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: the arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2GetRealOutputDerivatives",
        Function::OutputDerivatives,
        |inst| {
            // SAFETY: FMI contract for the array arguments.
            let (v, o, x) = unsafe {
                (
                    slice(vr, nvr, "vr")?,
                    slice(order, nvr, "order")?,
                    slice_mut(value, nvr, "value")?,
                )
            };
            inst.output_derivatives(v, o, x)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2DoStep", Function::DoStep, |inst| inst.do_step(t, h))
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Allowed in no state this FMU enters: DoStep never returns fmi2Pending.
    call(c, "fmi2CancelStep", Function::CancelStep, |_| Ok(()))
}

/// # Safety
/// FMI 2.0 contract: `value` points to a writable fmi2Status.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    call(c, "fmi2GetStatus", Function::GetStatus, |_| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { out(value, "value") }?;
        Err(status_not_available(kind, "fmi2GetStatus"))
    })
}

/// # Safety
/// FMI 2.0 contract: `value` points to a writable fmi2Real.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetRealStatus", Function::GetStatus, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        let v = unsafe { out(value, "value") }?;
        *v = inst.real_status(kind)?;
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract: `value` points to a writable fmi2Integer.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2GetIntegerStatus", Function::GetStatus, |_| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { out(value, "value") }?;
        Err(status_not_available(kind, "fmi2GetIntegerStatus"))
    })
}

/// # Safety
/// FMI 2.0 contract: `value` points to a writable fmi2Boolean.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2GetBooleanStatus", Function::GetStatus, |inst| {
        // SAFETY: FMI contract for the out-pointer.
        let v = unsafe { out(value, "value") }?;
        *v = if inst.boolean_status(kind)? {
            fmi2True
        } else {
            fmi2False
        };
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract: `value` points to a writable fmi2String.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    call(c, "fmi2GetStringStatus", Function::GetStatus, |_| {
        // SAFETY: FMI contract for the out-pointer.
        unsafe { out(value, "value") }?;
        Err(status_not_available(kind, "fmi2GetStringStatus"))
    })
}

// ---------------------------------------------------------------------------------------------
// Model exchange

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2EnterEventMode",
        Function::EnterEventMode,
        Instance::enter_event_mode,
    )
}

/// # Safety
/// FMI 2.0 contract: `info` points to a writable fmi2EventInfo.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    call(
        c,
        "fmi2NewDiscreteStates",
        Function::NewDiscreteStates,
        |inst| {
            // SAFETY: FMI contract for the out-pointer.
            let slot = unsafe { out(info, "fmi2eventInfo") }?;
            *slot = inst.new_discrete_states()?;
            Ok(())
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2EnterContinuousTimeMode",
        Function::EnterContinuousTimeMode,
        Instance::enter_continuous_time_mode,
    )
}

/// # Safety
/// FMI 2.0 contract: the out-pointers are writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        "fmi2CompletedIntegratorStep",
        Function::CompletedIntegratorStep,
        |_| {
            // SAFETY: FMI contract for the out-pointers.
            let (e, t) = unsafe {
                (
                    out(enter_event_mode, "enterEventMode")?,
                    out(terminate, "terminateSimulation")?,
                )
            };
            // No step events: the state events have their indicators.
            *e = fmi2False;
            *t = fmi2False;
            Ok(())
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call(c, "fmi2SetTime", Function::SetTime, |inst| {
        inst.core().set_time(time)
    })
}

/// # Safety
/// FMI 2.0 contract: `x` holds `nx` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(
        c,
        "fmi2SetContinuousStates",
        Function::SetContinuousStates,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            inst.core()
                .set_continuous_states(unsafe { slice(x, nx, "x") }?)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `dx` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(c, "fmi2GetDerivatives", Function::GetStateValues, |inst| {
        // SAFETY: FMI contract for the array argument.
        inst.core()
            .derivatives(unsafe { slice_mut(dx, nx, "derivatives") }?)
    })
}

/// # Safety
/// FMI 2.0 contract: `z` holds `nz` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    z: *mut fmi2Real,
    nz: usize,
) -> fmi2Status {
    call(
        c,
        "fmi2GetEventIndicators",
        Function::GetStateValues,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            let z = unsafe { slice_mut(z, nz, "eventIndicators") }?;
            inst.core().event_indicators(z)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `x` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(
        c,
        "fmi2GetContinuousStates",
        Function::GetStateValues,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            inst.core()
                .continuous_states(unsafe { slice_mut(x, nx, "x") }?)
        },
    )
}

/// # Safety
/// FMI 2.0 contract: `x_nominal` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(
        c,
        "fmi2GetNominalsOfContinuousStates",
        Function::GetNominals,
        |inst| {
            // SAFETY: FMI contract for the array argument.
            inst.core()
                .nominals(unsafe { slice_mut(x_nominal, nx, "x_nominal") }?)
        },
    )
}
