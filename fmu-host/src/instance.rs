//! A co-simulation instance of a loaded FMU, for either standard: one type over the two APIs
//! (each call matches on [`Api`]), with FMI 3.0's differences kept inside it:
//!
//! - the experiment, which FMI 2.0 passes in fmi2SetupExperiment, FMI 3.0 passes in
//!   fmi3EnterInitializationMode: [`Instance::setup_experiment`] keeps it until then;
//! - value references of arrays read and write all their values (serialized, nValues the sum
//!   of their lengths); a variable named by an element's FMI 2.0 name (`arm.w_mode[2]`) is read
//!   from its array;
//! - Integer is Int32 and Enumeration Int64;
//! - fmi3DoStep's out-arguments are kept for [`Instance::last_successful_time`] and
//!   [`Instance::terminated`];
//! - with logging off the FMU is still asked for its `logStatus*` categories, so that a failed
//!   call says why, as an FMI 2.0 FMU does with logging off (FMI 3.0's `loggingOn = false`
//!   forbids every message).
//!
//! The host instantiates with earlyReturnAllowed false and no intermediate update, and with
//! eventModeUsed false (Step Mode only, like FMPy's default) unless asked for Event Mode
//! ([`Instance::new_with_events`]): then it enters Event Mode itself to set input clocks
//! ([`Instance::clock_tick`]).

use super::description::{Element, ModelDescription, VarType};
use super::library::{Api, Api2, Api3, Shared};
use super::log::{fmu_host_logger, log_message3, FmiError, LogMessage, LogSink, Status};
use crate::standard::Standard;
use anyhow::{anyhow, bail, ensure, Context, Result};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use std::ffi::{c_int, c_void, CString};
use std::fmt;
use std::sync::Arc;
use std::time::{Duration, Instant};

extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    fn free(obj: *mut c_void);
}

/// A variable by name or value reference.
#[derive(Clone, Copy, Debug)]
pub enum Var<'a> {
    /// By name, looked up in the model description (and type-checked).
    Name(&'a str),
    /// By value reference, passed on as it is.
    Vr(u32),
}

impl<'a> From<&'a str> for Var<'a> {
    fn from(s: &'a str) -> Self {
        Var::Name(s)
    }
}

impl<'a> From<&'a String> for Var<'a> {
    fn from(s: &'a String) -> Self {
        Var::Name(s)
    }
}

impl From<u32> for Var<'_> {
    fn from(vr: u32) -> Self {
        Var::Vr(vr)
    }
}

/// The experiment FMI 3.0 passes in fmi3EnterInitializationMode.
#[derive(Clone, Copy, Debug, Default)]
struct Experiment {
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
}

/// What a [`Var`] names; see [`Instance::resolve`].
struct Target {
    vr: u32,
    element: Option<Element>,
    ty: Option<VarType>,
}

/// A getter of values of type `T`, by its C name: FMI 2.0's (instance, vrs, nvr, values) or
/// FMI 3.0's (..., values, nValues).
enum Getter<T> {
    Fmi2(
        &'static str,
        unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut T) -> fmi2Status,
    ),
    Fmi3(&'static str, fmi3GetTYPE<T>),
}

/// A setter of values of type `T`, as [`Getter`].
enum Setter<T> {
    Fmi2(
        &'static str,
        unsafe extern "C" fn(fmi2Component, *const u32, usize, *const T) -> fmi2Status,
    ),
    Fmi3(&'static str, fmi3SetTYPE<T>),
}

/// The out-arguments of the last fmi3DoStep.
#[derive(Clone, Copy, Debug, Default)]
struct StepEnd {
    terminate: bool,
    last_successful_time: f64,
}

/// A co-simulation instance; dropping it calls fmi2FreeInstance or fmi3FreeInstance.
pub struct Instance {
    shared: Arc<Shared>,
    /// The fmi2Component or fmi3Instance.
    ptr: *mut c_void,
    name: String,
    // Freed in Drop after the FMU's FreeInstance, which may still log.
    sink: Box<LogSink>,
    _callbacks: Option<Box<fmi2CallbackFunctions>>,
    experiment: Experiment,
    last_step: StepEnd,
    /// FMI 3.0: instantiated with eventModeUsed (ExitInitializationMode leads to Event Mode).
    event_mode: bool,
    /// FMI 3.0 with event mode: the instance is in Event Mode now.
    in_event_mode: bool,
}

/// `Option<f64>` as FMI passes it: (defined, value).
fn defined(x: Option<f64>) -> (bool, f64) {
    (x.is_some(), x.unwrap_or(0.0))
}

impl Instance {
    /// Instantiates the FMU of `shared` for co-simulation as `name`, with `token` (the GUID
    /// or instantiation token) and the FMU's debug logging on or off.
    pub(super) fn new(
        shared: &Arc<Shared>,
        name: &str,
        token: &str,
        logging: bool,
    ) -> Result<Instance> {
        Self::new_with_events(shared, name, token, logging, false)
    }

    /// [`Instance::new`], for FMI 3.0 with eventModeUsed = `event_mode` (ignored for FMI 2.0,
    /// which has no Event Mode in co-simulation).
    pub(super) fn new_with_events(
        shared: &Arc<Shared>,
        name: &str,
        token: &str,
        logging: bool,
        event_mode: bool,
    ) -> Result<Instance> {
        let event_mode = event_mode && shared.model.standard == Standard::Fmi3;
        let sink = Box::new(LogSink::new(name, logging));
        let env = &*sink as *const LogSink as *mut c_void;
        let c_name = CString::new(name).context("the instance name contains NUL")?;
        let c_token = CString::new(token).context("the GUID contains NUL")?;
        let resources = shared
            .resources
            .as_ref()
            .map_or(std::ptr::null(), |r| r.as_ptr());
        let standard = shared.model.standard;
        let mut callbacks = None;
        let mut status_categories = Vec::new();
        let ptr = match &shared.api {
            Api::Fmi2(api) => {
                let cb = Box::new(fmi2CallbackFunctions {
                    logger: Some(fmu_host_logger),
                    allocateMemory: Some(calloc),
                    freeMemory: Some(free),
                    stepFinished: None,
                    componentEnvironment: env,
                });
                // SAFETY: every pointer is valid for the call; the callbacks and the sink are
                // boxed and outlive the instance (Drop frees them after fmi2FreeInstance).
                let comp = unsafe {
                    (api.instantiate)(
                        c_name.as_ptr(),
                        fmi2CoSimulation,
                        c_token.as_ptr(),
                        resources,
                        &*cb,
                        fmi2False,
                        if logging { fmi2True } else { fmi2False },
                    )
                };
                callbacks = Some(cb);
                comp
            }
            Api::Fmi3(api) => {
                if !logging {
                    status_categories = shared
                        .model
                        .log_categories
                        .iter()
                        .filter(|c| c.starts_with("logStatus"))
                        .cloned()
                        .collect();
                }
                let logging_on = logging || !status_categories.is_empty();
                // SAFETY: every pointer is valid for the call or NULL where FMI 3.0 allows it
                // (resourcePath, requiredIntermediateVariables with n = 0); the sink is boxed
                // and outlives the instance (Drop frees it after fmi3FreeInstance).
                unsafe {
                    (api.instantiate_co_simulation)(
                        c_name.as_ptr(),
                        c_token.as_ptr(),
                        resources,
                        fmi3False,
                        if logging_on { fmi3True } else { fmi3False },
                        if event_mode { fmi3True } else { fmi3False },
                        fmi3False,
                        std::ptr::null(),
                        0,
                        env,
                        Some(log_message3),
                        None,
                    )
                }
            }
        };
        if ptr.is_null() {
            let call = match standard {
                Standard::Fmi2 => {
                    format!("fmi2Instantiate(\"{name}\", fmi2CoSimulation, \"{token}\")")
                }
                Standard::Fmi3 => format!("fmi3InstantiateCoSimulation(\"{name}\", \"{token}\")"),
            };
            return Err(FmiError {
                standard,
                call,
                status: None,
                messages: sink.since(0),
            }
            .into());
        }
        let mut inst = Instance {
            shared: Arc::clone(shared),
            ptr,
            name: name.to_string(),
            sink,
            _callbacks: callbacks,
            experiment: Experiment::default(),
            last_step: StepEnd::default(),
            event_mode,
            in_event_mode: false,
        };
        if !status_categories.is_empty() {
            let names: Vec<&str> = status_categories.iter().map(String::as_str).collect();
            inst.set_debug_logging(true, &names)
                .context("asking for the FMU's status messages only")?;
        }
        Ok(inst)
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model description of its FMU.
    pub fn model(&self) -> &ModelDescription {
        &self.shared.model
    }

    /// The standard of its FMU.
    pub fn standard(&self) -> Standard {
        self.shared.model.standard
    }

    /// Every message logged so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.sink.since(0)
    }

    /// Runs one FMI call and turns a status other than OK into an [`FmiError`] with what was
    /// logged meanwhile.
    fn call(&self, what: impl FnOnce() -> String, f: impl FnOnce() -> c_int) -> Result<()> {
        let mark = self.sink.len();
        let status = Status::from_c(f(), self.standard());
        if status == Status::Ok {
            return Ok(());
        }
        Err(FmiError {
            standard: self.standard(),
            call: what(),
            status: Some(status),
            messages: self.sink.since(mark),
        }
        .into())
    }

    /// What `var` names: its value reference, its place in an FMI 3.0 array, and its type
    /// (from the description; None for a value reference it does not know). A name must be
    /// of one of the types `want`.
    fn resolve(&self, var: Var<'_>, want: &[VarType], call: &str) -> Result<Target> {
        match var {
            Var::Vr(vr) => Ok(Target {
                vr,
                element: None,
                ty: self
                    .model()
                    .variables
                    .iter()
                    .find(|v| v.vr == vr)
                    .map(|v| v.ty),
            }),
            Var::Name(name) => {
                let v = self.model().require(name)?;
                ensure!(
                    want.contains(&v.ty),
                    "{call}: {name} is of type {:?}, not {:?}",
                    v.ty,
                    want[0]
                );
                Ok(Target {
                    vr: v.vr,
                    element: v.element,
                    ty: Some(v.ty),
                })
            }
        }
    }

    /// [`Instance::resolve`] for a set: an element of an FMI 3.0 array is refused (the host
    /// sets whole arrays, by value reference).
    fn resolve_settable(&self, var: Var<'_>, want: &[VarType], call: &str) -> Result<Target> {
        let t = self.resolve(var, want, call)?;
        ensure!(
            t.element.is_none(),
            "{call}: {var:?} is an element of an FMI 3.0 array: set the whole array by its \
             value reference {}",
            t.vr
        );
        Ok(t)
    }

    /// Whether `t` is read and written as FMI 3.0's Int64 (an enumeration).
    fn is_int64(&self, t: &Target) -> bool {
        self.standard() == Standard::Fmi3 && t.ty == Some(VarType::Enumeration)
    }

    /// The number of values a call on `vrs` serializes.
    fn n_values(&self, vrs: &[u32]) -> usize {
        match self.standard() {
            Standard::Fmi2 => vrs.len(),
            Standard::Fmi3 => vrs.iter().map(|vr| self.model().values_of(*vr)).sum(),
        }
    }

    fn api2(&self) -> Option<&Api2> {
        match &self.shared.api {
            Api::Fmi2(a) => Some(a),
            Api::Fmi3(_) => None,
        }
    }

    fn api3(&self) -> Option<&Api3> {
        match &self.shared.api {
            Api::Fmi3(a) => Some(a),
            Api::Fmi2(_) => None,
        }
    }

    /// fmi2SetDebugLogging or fmi3SetDebugLogging; no categories means all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<()> {
        let c: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).context("a category contains NUL"))
            .collect::<Result<_>>()?;
        let ptrs: Vec<*const std::ffi::c_char> = c.iter().map(|s| s.as_ptr()).collect();
        let p = self.standard().prefix();
        let what = || format!("{p}SetDebugLogging({on}, {categories:?})");
        match &self.shared.api {
            // SAFETY: ptr is live; ptrs holds ptrs.len() valid strings for the call.
            Api::Fmi2(a) => self.call(what, || unsafe {
                (a.set_debug_logging)(self.ptr, on.into(), ptrs.len(), ptrs.as_ptr())
            }),
            // SAFETY: as above.
            Api::Fmi3(a) => self.call(what, || unsafe {
                (a.set_debug_logging)(self.ptr, on.into(), ptrs.len(), ptrs.as_ptr())
            }),
        }
    }

    /// The experiment: fmi2SetupExperiment; for FMI 3.0, kept for
    /// [`Instance::enter_initialization_mode`], which passes it.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        let Some(a) = self.api2() else {
            self.experiment = Experiment {
                tolerance,
                start,
                stop,
            };
            return Ok(());
        };
        let f = a.setup_experiment;
        let (tol_defined, tol) = defined(tolerance);
        let (stop_defined, stop_value) = defined(stop);
        // SAFETY: ptr is live; the arguments are plain values.
        self.call(
            || {
                format!(
                    "fmi2SetupExperiment(tolerance {tolerance:?}, start {start}, stop {stop:?})"
                )
            },
            || unsafe {
                f(
                    self.ptr,
                    tol_defined.into(),
                    tol,
                    start,
                    stop_defined.into(),
                    stop_value,
                )
            },
        )
    }

    /// fmi2EnterInitializationMode, or fmi3EnterInitializationMode with the experiment.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        match &self.shared.api {
            Api::Fmi2(a) => self.simple("fmi2EnterInitializationMode", a.enter_initialization_mode),
            Api::Fmi3(a) => {
                let Experiment {
                    tolerance,
                    start,
                    stop,
                } = self.experiment;
                let (tol_defined, tol) = defined(tolerance);
                let (stop_defined, stop_value) = defined(stop);
                // SAFETY: ptr is live; the arguments are plain values.
                self.call(
                    || {
                        format!(
                            "fmi3EnterInitializationMode(tolerance {tolerance:?}, start {start}, \
                             stop {stop:?})"
                        )
                    },
                    || unsafe {
                        (a.enter_initialization_mode)(
                            self.ptr,
                            tol_defined.into(),
                            tol,
                            start,
                            stop_defined.into(),
                            stop_value,
                        )
                    },
                )
            }
        }
    }

    /// A call with the instance alone (the FMI 2.0 and FMI 3.0 functions have one C type).
    fn simple(&self, name: &str, f: fmi3InstanceTYPE) -> Result<()> {
        // SAFETY: ptr is live and of f's standard.
        self.call(|| name.to_string(), || unsafe { f(self.ptr) })
    }

    /// fmi2ExitInitializationMode or fmi3ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        match &self.shared.api {
            Api::Fmi2(a) => self.simple("fmi2ExitInitializationMode", a.exit_initialization_mode),
            Api::Fmi3(a) => {
                self.simple("fmi3ExitInitializationMode", a.exit_initialization_mode)?;
                // With eventModeUsed the FMU is in Event Mode now (FMI 3.0 §4.2).
                self.in_event_mode = self.event_mode;
                if self.event_mode {
                    self.update_discrete_states()?;
                }
                Ok(())
            }
        }
    }

    /// FMI 3.0 with Event Mode: fmi3UpdateDiscreteStates until no further update is needed.
    fn update_discrete_states(&mut self) -> Result<()> {
        let Some(a) = self.api3() else {
            bail!("FMI 2.0 co-simulation has no Event Mode");
        };
        let f = a.update_discrete_states;
        for _ in 0..100 {
            let (mut again, mut terminate, mut nominals, mut values, mut defined) =
                (fmi3False, fmi3False, fmi3False, fmi3False, fmi3False);
            let mut next = 0.0;
            // SAFETY: ptr is live; the six out-pointers are valid slots for the call.
            self.call(
                || "fmi3UpdateDiscreteStates".to_string(),
                || unsafe {
                    f(
                        self.ptr,
                        &mut again,
                        &mut terminate,
                        &mut nominals,
                        &mut values,
                        &mut defined,
                        &mut next,
                    )
                },
            )?;
            ensure!(
                terminate == fmi3False,
                "fmi3UpdateDiscreteStates asked to terminate the simulation"
            );
            if again == fmi3False {
                return Ok(());
            }
        }
        bail!("fmi3UpdateDiscreteStates still asks for an update after 100 iterations")
    }

    /// FMI 3.0 with Event Mode: enters Event Mode if the instance is in Step Mode.
    fn ensure_event_mode(&mut self) -> Result<()> {
        ensure!(
            self.event_mode,
            "{} was not instantiated with eventModeUsed: no Event Mode",
            self.name
        );
        if !self.in_event_mode {
            let f = self.api3().map(|a| a.enter_event_mode);
            if let Some(f) = f {
                self.simple("fmi3EnterEventMode", f)?;
            }
            self.in_event_mode = true;
        }
        Ok(())
    }

    /// FMI 3.0 with Event Mode: one tick of the input clock `clock` (a value reference): Event
    /// Mode, fmi3SetClock active, the fmi3UpdateDiscreteStates loop; the instance stays in
    /// Event Mode (its outputs reflect the tick) until the next [`Instance::do_step`].
    pub fn clock_tick(&mut self, clock: u32) -> Result<()> {
        self.ensure_event_mode()?;
        let f = self
            .api3()
            .map(|a| a.set_clock)
            .ok_or_else(|| anyhow!("FMI 2.0 has no clocks"))?;
        let (vr, active) = ([clock], [fmi3True]);
        // SAFETY: ptr is live; vr and active hold one element each for the call.
        self.call(
            || format!("fmi3SetClock([{clock}], [true])"),
            || unsafe { f(self.ptr, vr.as_ptr(), 1, active.as_ptr()) },
        )?;
        self.update_discrete_states()
    }

    /// Whether the instance was made with eventModeUsed (FMI 3.0).
    pub fn uses_event_mode(&self) -> bool {
        self.event_mode
    }

    /// fmi2Terminate or fmi3Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        match &self.shared.api {
            Api::Fmi2(a) => self.simple("fmi2Terminate", a.terminate),
            Api::Fmi3(a) => self.simple("fmi3Terminate", a.terminate),
        }
    }

    /// fmi2Reset or fmi3Reset.
    pub fn reset(&mut self) -> Result<()> {
        match &self.shared.api {
            Api::Fmi2(a) => self.simple("fmi2Reset", a.reset),
            Api::Fmi3(a) => self.simple("fmi3Reset", a.reset),
        }
    }

    /// fmi2DoStep or fmi3DoStep from `t` over `h`; earlier states may be discarded. An FMI 3.0
    /// FMU that asks to terminate the simulation, or returns early (which the host does not
    /// allow), fails the step.
    ///
    /// With Event Mode (FMI 3.0, [`Instance::new_with_events`]) the step leaves Event Mode
    /// first, and an event the step reports is handled at once (Event Mode and the
    /// fmi3UpdateDiscreteStates loop).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.do_step_timed(t, h).map(|_| ())
    }

    /// [`Instance::do_step`], returning how long the C call took: the clock read right
    /// before and right after it, so the host's own work (status, messages, the event
    /// handling after it) is not in it.
    pub fn do_step_timed(&mut self, t: f64, h: f64) -> Result<Duration> {
        let mut took = Duration::ZERO;
        let mut timed = |call: &mut dyn FnMut() -> c_int| {
            let start = Instant::now();
            let status = call();
            took = start.elapsed();
            status
        };
        let event = match &self.shared.api {
            Api::Fmi2(a) => {
                let f = a.do_step;
                // SAFETY: ptr is live; the arguments are plain values.
                self.call(
                    || format!("fmi2DoStep(t = {t}, h = {h})"),
                    || timed(&mut || unsafe { f(self.ptr, t, h, fmi2True) }),
                )?;
                false
            }
            Api::Fmi3(a) => {
                let f = a.do_step;
                if self.in_event_mode {
                    let enter = a.enter_step_mode;
                    self.simple("fmi3EnterStepMode", enter)?;
                    self.in_event_mode = false;
                }
                let (mut event, mut terminate, mut early) = (fmi3False, fmi3False, fmi3False);
                let mut last = t;
                // SAFETY: ptr is live; the four out-pointers are valid slots for the call.
                let r = self.call(
                    || format!("fmi3DoStep(t = {t}, h = {h})"),
                    || {
                        timed(&mut || unsafe {
                            f(
                                self.ptr,
                                t,
                                h,
                                fmi3True,
                                &mut event,
                                &mut terminate,
                                &mut early,
                                &mut last,
                            )
                        })
                    },
                );
                self.last_step = StepEnd {
                    terminate: terminate != fmi3False,
                    last_successful_time: last,
                };
                r?;
                ensure!(
                    terminate == fmi3False,
                    "fmi3DoStep(t = {t}, h = {h}) asked to terminate the simulation at t = {last}"
                );
                ensure!(
                    early == fmi3False,
                    "fmi3DoStep(t = {t}, h = {h}) returned early at t = {last}, which the host \
                     did not allow"
                );
                event != fmi3False
            }
        };
        if event && self.event_mode {
            self.ensure_event_mode()?;
            self.update_discrete_states()?;
        }
        Ok(took)
    }

    /// Reads `n` serialized values of `vrs` with `getter`.
    fn get_values<T: Copy + Default>(
        &self,
        getter: Getter<T>,
        vrs: &[u32],
        n: usize,
    ) -> Result<Vec<T>> {
        let mut out = vec![T::default(); n];
        match getter {
            Getter::Fmi2(name, f) => {
                ensure!(n == vrs.len(), "{name}: one value per value reference");
                // SAFETY: ptr is live; vrs and out both hold vrs.len() elements.
                self.call(
                    || format!("{name}({vrs:?})"),
                    || unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
                )?;
            }
            Getter::Fmi3(name, f) => {
                // SAFETY: ptr is live; vrs holds vrs.len() references, out n values.
                self.call(
                    || format!("{name}({vrs:?})"),
                    || unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) },
                )?;
            }
        }
        Ok(out)
    }

    /// Writes `values` (serialized) of `vrs` with `setter`.
    fn set_values<T: fmt::Debug>(
        &self,
        setter: Setter<T>,
        vrs: &[u32],
        values: &[T],
    ) -> Result<()> {
        let n = self.n_values(vrs);
        ensure!(
            n == values.len(),
            "{} values for {vrs:?}, which take {n}",
            values.len()
        );
        match setter {
            // SAFETY: ptr is live; vrs and values both hold vrs.len() elements.
            Setter::Fmi2(name, f) => self.call(
                || format!("{name}({vrs:?}, {values:?})"),
                || unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            ),
            // SAFETY: ptr is live; vrs holds vrs.len() references, values n values.
            Setter::Fmi3(name, f) => self.call(
                || format!("{name}({vrs:?}, {values:?})"),
                || unsafe { f(self.ptr, vrs.as_ptr(), vrs.len(), values.as_ptr(), n) },
            ),
        }
    }

    /// fmi2GetReal or fmi3GetFloat64 of `vrs`, serialized `n` values.
    fn reals(&mut self, vrs: &[u32], n: usize) -> Result<Vec<f64>> {
        let getter = match &self.shared.api {
            Api::Fmi2(a) => Getter::Fmi2("fmi2GetReal", a.get_real),
            Api::Fmi3(a) => Getter::Fmi3("fmi3GetFloat64", a.get_float64),
        };
        self.get_values(getter, vrs, n)
    }

    /// fmi2GetInteger or fmi3GetInt32 of `vrs`, serialized `n` values.
    fn integers(&mut self, vrs: &[u32], n: usize) -> Result<Vec<i32>> {
        let getter = match &self.shared.api {
            Api::Fmi2(a) => Getter::Fmi2("fmi2GetInteger", a.get_integer),
            Api::Fmi3(a) => Getter::Fmi3("fmi3GetInt32", a.get_int32),
        };
        self.get_values(getter, vrs, n)
    }

    /// fmi2GetBoolean or fmi3GetBoolean of `vrs`, serialized `n` values, as 0 and 1.
    fn booleans(&mut self, vrs: &[u32], n: usize) -> Result<Vec<f64>> {
        Ok(match &self.shared.api {
            Api::Fmi2(a) => self
                .get_values(Getter::Fmi2("fmi2GetBoolean", a.get_boolean), vrs, n)?
                .into_iter()
                .map(|b| f64::from(u8::from(b != 0)))
                .collect(),
            Api::Fmi3(a) => self
                .get_values(Getter::Fmi3("fmi3GetBoolean", a.get_boolean), vrs, n)?
                .into_iter()
                .map(|b| f64::from(u8::from(b != 0)))
                .collect(),
        })
    }

    /// fmi3GetInt64 of `vrs`, serialized `n` values (FMI 3.0 only: its enumerations).
    fn int64s(&mut self, vrs: &[u32], n: usize) -> Result<Vec<i64>> {
        let f = self
            .api3()
            .ok_or_else(|| anyhow!("FMI 2.0 has no Int64 variables"))?
            .get_int64;
        self.get_values(Getter::Fmi3("fmi3GetInt64", f), vrs, n)
    }
    /// fmi2GetReal or fmi3GetFloat64 of several value references: their values serialized
    /// (an FMI 3.0 array's all of them).
    pub fn get_reals(&mut self, vrs: &[u32]) -> Result<Vec<f64>> {
        let n = self.n_values(vrs);
        self.reals(vrs, n)
    }

    /// fmi2GetInteger or fmi3GetInt32 of several value references, serialized.
    pub fn get_integers(&mut self, vrs: &[u32]) -> Result<Vec<i32>> {
        let n = self.n_values(vrs);
        self.integers(vrs, n)
    }

    /// fmi3GetInt64 of several value references, serialized (FMI 3.0's enumerations).
    pub fn get_int64s(&mut self, vrs: &[u32]) -> Result<Vec<i64>> {
        let n = self.n_values(vrs);
        self.int64s(vrs, n)
    }

    /// Reads `n` serialized values of `vrs` of `ty` as f64: one call of the type's getter
    /// (Integer and, in FMI 2.0, Enumeration by GetInteger; FMI 3.0's Enumeration by GetInt64;
    /// Boolean as 0 and 1).
    pub(super) fn read_as_f64(&mut self, ty: VarType, vrs: &[u32], n: usize) -> Result<Vec<f64>> {
        Ok(match (ty, self.standard()) {
            (VarType::Real, _) => self.reals(vrs, n)?,
            (VarType::Enumeration, Standard::Fmi3) => {
                self.int64s(vrs, n)?.into_iter().map(|v| v as f64).collect()
            }
            (VarType::Integer | VarType::Enumeration, _) => {
                self.integers(vrs, n)?.into_iter().map(f64::from).collect()
            }
            (VarType::Boolean, _) => self.booleans(vrs, n)?,
            (other, _) => bail!("cannot read {other:?} values as numbers"),
        })
    }

    /// fmi2GetDirectionalDerivative or fmi3GetDirectionalDerivative: the derivatives of
    /// `unknowns` along the direction `seed` of `knowns`, both serialized (`seed` has a value
    /// per value of the knowns; the result one per value of the unknowns).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>> {
        ensure!(
            self.n_values(knowns) == seed.len(),
            "directional_derivative: lengths differ"
        );
        let mut out = vec![0.0; self.n_values(unknowns)];
        match &self.shared.api {
            Api::Fmi2(a) => {
                let f = a.get_directional_derivative;
                // SAFETY: ptr is live; unknowns and out hold unknowns.len() elements, knowns
                // and seed knowns.len().
                self.call(
                    || format!("fmi2GetDirectionalDerivative({unknowns:?}, {knowns:?})"),
                    || unsafe {
                        f(
                            self.ptr,
                            unknowns.as_ptr(),
                            unknowns.len(),
                            knowns.as_ptr(),
                            knowns.len(),
                            seed.as_ptr(),
                            out.as_mut_ptr(),
                        )
                    },
                )?;
            }
            Api::Fmi3(a) => {
                let f = a.get_directional_derivative;
                // SAFETY: ptr is live; each array holds the count passed with it.
                self.call(
                    || format!("fmi3GetDirectionalDerivative({unknowns:?}, {knowns:?})"),
                    || unsafe {
                        f(
                            self.ptr,
                            unknowns.as_ptr(),
                            unknowns.len(),
                            knowns.as_ptr(),
                            knowns.len(),
                            seed.as_ptr(),
                            seed.len(),
                            out.as_mut_ptr(),
                            out.len(),
                        )
                    },
                )?;
            }
        }
        Ok(out)
    }

    /// fmi2SetReal or fmi3SetFloat64 of several value references, values serialized.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let setter = match &self.shared.api {
            Api::Fmi2(a) => Setter::Fmi2("fmi2SetReal", a.set_real),
            Api::Fmi3(a) => Setter::Fmi3("fmi3SetFloat64", a.set_float64),
        };
        self.set_values(setter, vrs, values)
    }

    /// fmi2SetInteger or fmi3SetInt32 of several value references, values serialized.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let setter = match &self.shared.api {
            Api::Fmi2(a) => Setter::Fmi2("fmi2SetInteger", a.set_integer),
            Api::Fmi3(a) => Setter::Fmi3("fmi3SetInt32", a.set_int32),
        };
        self.set_values(setter, vrs, values)
    }

    /// fmi3SetInt64 of several value references, values serialized (FMI 3.0's enumerations).
    pub fn set_int64s(&mut self, vrs: &[u32], values: &[i64]) -> Result<()> {
        let f = self
            .api3()
            .ok_or_else(|| anyhow!("FMI 2.0 has no Int64 variables"))?
            .set_int64;
        self.set_values(Setter::Fmi3("fmi3SetInt64", f), vrs, values)
    }

    /// The value of the scalar at `t` among the values of its value reference.
    fn pick<T: Copy>(values: &[T], t: &Target) -> T {
        values[t.element.map_or(0, |e| e.index)]
    }

    /// The number of values to read for the scalar at `t`: its array's length for an
    /// element, else 1 (a bare value reference of an array is refused: read it whole with
    /// the plural getter).
    fn scalar_values(&self, var: Var<'_>, t: &Target) -> Result<usize> {
        match t.element {
            Some(e) => Ok(e.len),
            None => {
                let n = self.n_values(&[t.vr]);
                ensure!(
                    n == 1,
                    "{var:?} is an FMI 3.0 array of {n} values: read it with the plural getter"
                );
                Ok(1)
            }
        }
    }

    /// Reads a Real variable (an element of an FMI 3.0 array from its array).
    pub fn get_real<'a>(&mut self, var: impl Into<Var<'a>>) -> Result<f64> {
        let var = var.into();
        let t = self.resolve(var, &[VarType::Real], "get_real")?;
        let n = self.scalar_values(var, &t)?;
        let values = self
            .reals(&[t.vr], n)
            .with_context(|| format!("reading {var:?}"))?;
        Ok(Self::pick(&values, &t))
    }

    /// Writes a Real variable.
    pub fn set_real<'a>(&mut self, var: impl Into<Var<'a>>, value: f64) -> Result<()> {
        let var = var.into();
        let t = self.resolve_settable(var, &[VarType::Real], "set_real")?;
        self.set_reals(&[t.vr], &[value])
            .with_context(|| format!("setting {var:?} = {value}"))
    }

    /// Reads an Integer or Enumeration variable.
    pub fn get_integer<'a>(&mut self, var: impl Into<Var<'a>>) -> Result<i32> {
        let var = var.into();
        let t = self.resolve(
            var,
            &[VarType::Integer, VarType::Enumeration],
            "get_integer",
        )?;
        let n = self.scalar_values(var, &t)?;
        if self.is_int64(&t) {
            let values = self
                .int64s(&[t.vr], n)
                .with_context(|| format!("reading {var:?}"))?;
            let v = Self::pick(&values, &t);
            return i32::try_from(v).with_context(|| format!("{var:?} = {v} is beyond i32"));
        }
        let values = self
            .integers(&[t.vr], n)
            .with_context(|| format!("reading {var:?}"))?;
        Ok(Self::pick(&values, &t))
    }

    /// Writes an Integer or Enumeration variable.
    pub fn set_integer<'a>(&mut self, var: impl Into<Var<'a>>, value: i32) -> Result<()> {
        let var = var.into();
        let t = self.resolve_settable(
            var,
            &[VarType::Integer, VarType::Enumeration],
            "set_integer",
        )?;
        if self.is_int64(&t) {
            return self
                .set_int64s(&[t.vr], &[i64::from(value)])
                .with_context(|| format!("setting {var:?} = {value}"));
        }
        self.set_integers(&[t.vr], &[value])
            .with_context(|| format!("setting {var:?} = {value}"))
    }

    /// Reads a Boolean variable.
    pub fn get_boolean<'a>(&mut self, var: impl Into<Var<'a>>) -> Result<bool> {
        let var = var.into();
        let t = self.resolve(var, &[VarType::Boolean], "get_boolean")?;
        let n = self.scalar_values(var, &t)?;
        Ok(match &self.shared.api {
            Api::Fmi2(a) => {
                let v =
                    self.get_values(Getter::Fmi2("fmi2GetBoolean", a.get_boolean), &[t.vr], 1)?;
                v[0] != fmi2False
            }
            Api::Fmi3(a) => {
                let v =
                    self.get_values(Getter::Fmi3("fmi3GetBoolean", a.get_boolean), &[t.vr], n)?;
                Self::pick(&v, &t) != fmi3False
            }
        })
    }

    /// Writes a Boolean variable.
    pub fn set_boolean<'a>(&mut self, var: impl Into<Var<'a>>, value: bool) -> Result<()> {
        let var = var.into();
        let vr = self
            .resolve_settable(var, &[VarType::Boolean], "set_boolean")?
            .vr;
        match &self.shared.api {
            Api::Fmi2(a) => self.set_values(
                Setter::Fmi2("fmi2SetBoolean", a.set_boolean),
                &[vr],
                &[fmi2Boolean::from(value)],
            ),
            Api::Fmi3(a) => self.set_values(
                Setter::Fmi3("fmi3SetBoolean", a.set_boolean),
                &[vr],
                &[fmi3Boolean::from(value)],
            ),
        }
    }

    /// Sets a variable from an f64 by its declared type (Integer and Enumeration need a whole
    /// number, Boolean 0 or 1).
    pub fn set_value(&mut self, name: &str, value: f64) -> Result<()> {
        let v = self.model().require(name)?.clone();
        match v.ty {
            VarType::Real => self.set_real(name, value),
            VarType::Integer | VarType::Enumeration => {
                ensure!(
                    value.fract() == 0.0 && value.abs() <= f64::from(i32::MAX),
                    "{name} is an {:?} variable: {value} is not a whole number",
                    v.ty
                );
                self.set_integer(name, value as i32)
            }
            VarType::Boolean => {
                ensure!(
                    value == 0.0 || value == 1.0,
                    "{name} is Boolean: give 0 or 1, not {value}"
                );
                self.set_boolean(name, value == 1.0)
            }
            other => bail!("{name} is a {other:?} variable"),
        }
    }

    /// fmi2GetStatus(fmi2DoStepStatus) (FMI 2.0 only: FMI 3.0 has no asynchronous DoStep).
    pub fn do_step_status(&mut self) -> Result<Status> {
        let f = self
            .api2()
            .ok_or_else(|| anyhow!("FMI 3.0 has no asynchronous DoStep and no fmi2GetStatus"))?
            .get_status;
        let mut out: fmi2Status = fmi2OK;
        // SAFETY: ptr is live; out is a valid slot.
        self.call(
            || "fmi2GetStatus(fmi2DoStepStatus)".into(),
            || unsafe { f(self.ptr, fmi2DoStepStatus, &mut out) },
        )?;
        Ok(Status::from_c(out, Standard::Fmi2))
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime), or the lastSuccessfulTime of the last
    /// fmi3DoStep.
    pub fn last_successful_time(&mut self) -> Result<f64> {
        let Some(a) = self.api2() else {
            return Ok(self.last_step.last_successful_time);
        };
        let f = a.get_real_status;
        let mut out = 0.0;
        // SAFETY: ptr is live; out is a valid slot.
        self.call(
            || "fmi2GetRealStatus(fmi2LastSuccessfulTime)".into(),
            || unsafe { f(self.ptr, fmi2LastSuccessfulTime, &mut out) },
        )?;
        Ok(out)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated), or the terminateSimulation of the last
    /// fmi3DoStep.
    pub fn terminated(&mut self) -> Result<bool> {
        let Some(a) = self.api2() else {
            return Ok(self.last_step.terminate);
        };
        let f = a.get_boolean_status;
        let mut out: fmi2Boolean = fmi2False;
        // SAFETY: ptr is live; out is a valid slot.
        self.call(
            || "fmi2GetBooleanStatus(fmi2Terminated)".into(),
            || unsafe { f(self.ptr, fmi2Terminated, &mut out) },
        )?;
        Ok(out != fmi2False)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: ptr came from this standard's instantiation and is freed exactly once; the
        // sink and callbacks it may still use are dropped only after this call.
        unsafe {
            match &self.shared.api {
                Api::Fmi2(a) => (a.free_instance)(self.ptr),
                Api::Fmi3(a) => (a.free_instance)(self.ptr),
            }
        }
    }
}
