//! What an RPController instance holds whatever the standard: its parameters (the matrices and
//! the output limit, from the design), the sampler ([`crate::model::controller::Sampler`]) and
//! the experiment, with the safe Rust behind the value and step calls. The standard's layer
//! keeps its state machine apart, as for the plant models' [`super::core::Core`].
//!
//! Co-simulation only: the model-exchange calls are refused (the layers do not instantiate it
//! for model exchange). The outputs depend on the state only, so every partial derivative of
//! an output along an input is 0, exactly; input derivatives are not used (canInterpolateInputs
//! false) and output derivatives not declared (maxOutputDerivativeOrder 0).

use super::{CallResult, Fail, Phase, DEFAULT_START};
use crate::model::codec::{Dec, Enc};
use crate::model::controller::{Design, Gains, Sampler};
use crate::variables::{self, controller, Causality, ModelKind, Slot, Variability, Variable};

/// An RPController instance's evolving part.
#[derive(Clone, Debug)]
pub struct ControllerCore {
    /// The parameters as set.
    gains: Gains,
    sampler: Sampler,
    /// Parameters or the experiment changed since `sampler` was built.
    stale: bool,
    start_time: f64,
    stop_time: Option<f64>,
    /// The importer drives the samples (FMI 3.0 clock in Event Mode): steps only move time.
    clocked: bool,
    /// The clock was set active in the current Event Mode.
    clock_active: bool,
}

fn design() -> &'static Design {
    controller::design()
}

impl ControllerCore {
    /// A new instance with the design's parameters and the default experiment.
    pub fn new() -> ControllerCore {
        let gains = Gains::of(design());
        ControllerCore {
            sampler: Sampler::new(design(), gains.clone(), DEFAULT_START),
            gains,
            stale: false,
            start_time: DEFAULT_START,
            stop_time: None,
            clocked: false,
            clock_active: false,
        }
    }

    /// The model.
    pub fn kind(&self) -> ModelKind {
        ModelKind::RpController
    }

    /// The sampler (for tests and debugging).
    pub fn sampler(&self) -> &Sampler {
        &self.sampler
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.sampler.t()
    }

    /// The experiment's start time [s].
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Rebuilds the sampler from the parameters if they or the experiment changed.
    pub fn rebuild_if_stale(&mut self) -> CallResult {
        if self.stale {
            let y = self.sampler.y().to_vec();
            self.sampler = Sampler::new(design(), self.gains.clone(), self.start_time);
            self.sampler.y_mut().copy_from_slice(&y);
            self.stale = false;
        }
        Ok(())
    }

    /// The experiment: start and stop time [s] (a tolerance is checked and not used: the
    /// controller is exact arithmetic).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        super::check_experiment(tolerance, start, stop)?;
        self.start_time = start;
        self.stop_time = stop;
        self.stale = true;
        Ok(())
    }

    /// The end of initialization.
    pub fn finish_initialization(&mut self) -> CallResult {
        self.rebuild_if_stale()
    }

    /// Whether the importer drives the samples (FMI 3.0: eventModeUsed).
    pub fn set_clocked(&mut self, clocked: bool) {
        self.clocked = clocked;
    }

    /// The value of `var`.
    fn value(&self, var: &Variable) -> f64 {
        let s = &self.sampler;
        let g = &self.gains;
        match var.slot {
            Slot::Time => s.t(),
            Slot::ControllerTs => design().t_s,
            Slot::ControllerUMax => g.u_max,
            Slot::ControllerA(k) => g.a[k],
            Slot::ControllerB(k) => g.b[k],
            Slot::ControllerC(k) => g.c[k],
            Slot::ControllerInput(i) => s.y()[i],
            Slot::ControllerOutput(j) => s.u()[j],
            Slot::ControllerState(i) => s.x()[i],
            _ => f64::NAN,
        }
    }

    /// Reads the variables `vars` yields, handing the `k`-th value to `write`.
    pub fn get(
        &mut self,
        vars: impl Iterator<Item = CallResult<&'static Variable>>,
        mut write: impl FnMut(usize, f64),
    ) -> CallResult {
        self.rebuild_if_stale()?;
        for (k, var) in vars.enumerate() {
            write(k, self.value(var?));
        }
        Ok(())
    }

    fn settable(var: &Variable, phase: Phase) -> CallResult {
        let ok = match (var.causality, var.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, _) => phase == Phase::Configuring,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match (var.causality, var.variability) {
            (Causality::Parameter, _) => {
                "a fixed parameter, settable only before the end of initialization"
            }
            (_, Variability::Constant) => "a constant (the design's sample time)",
            (Causality::Output, _) => "an output and cannot be set",
            (Causality::Local, _) => "the controller's state and cannot be set",
            _ => "not settable",
        };
        Err(Fail::error(format!(
            "{} (vr {}) is {why}",
            var.name, var.vr
        )))
    }

    /// Writes the values `items` yields: all of them or, on any error, none.
    pub fn set(
        &mut self,
        items: impl Iterator<Item = CallResult<(&'static Variable, f64)>>,
        phase: Phase,
    ) -> CallResult {
        let mut gains = self.gains.clone();
        let mut y = self.sampler.y().to_vec();
        for item in items {
            let (var, v) = item?;
            Self::settable(var, phase)?;
            if !v.is_finite() {
                return Err(Fail::error(format!(
                    "{} (vr {}) = {v} rejected: value {v} is not finite",
                    var.name, var.vr
                )));
            }
            match var.slot {
                Slot::ControllerInput(i) => y[i] = v,
                Slot::ControllerUMax if v > 0.0 => gains.u_max = v,
                Slot::ControllerUMax => {
                    return Err(Fail::error(format!(
                        "{} (vr {}) = {v} rejected: the limit must be > 0",
                        var.name, var.vr
                    )))
                }
                Slot::ControllerA(k) => gains.a[k] = v,
                Slot::ControllerB(k) => gains.b[k] = v,
                Slot::ControllerC(k) => gains.c[k] = v,
                _ => {
                    return Err(Fail::error(format!(
                        "{} (vr {}) cannot be set",
                        var.name, var.vr
                    )))
                }
            }
        }
        if gains != self.gains {
            self.gains = gains;
            self.stale = true;
        }
        self.sampler.y_mut().copy_from_slice(&y);
        Ok(())
    }

    /// Checks a communication step from `t` over `h` and returns its end.
    pub fn check_step(&mut self, t: f64, h: f64) -> CallResult<f64> {
        let t_end = super::check_step(t, h, self.sampler.t(), self.stop_time)?;
        // A step of more than 10^8 samples is refused rather than computed for minutes.
        if h / design().t_s > 1e8 {
            return Err(Fail::discard(format!(
                "a step of {h} s is more than 10^8 samples of {} s",
                design().t_s
            )));
        }
        Ok(t_end)
    }

    /// Advances to `t_end`: the samples on the internal grid, or (clocked) only the time.
    pub fn advance(&mut self, t_end: f64) -> CallResult {
        if self.clocked {
            self.sampler.hold_to(t_end);
        } else {
            self.sampler.advance_to(t_end);
        }
        Ok(())
    }

    /// fmi3SetClock on the sampling clock: active or not, for the next UpdateDiscreteStates.
    pub fn set_clock(&mut self, active: bool) {
        self.clock_active = active;
    }

    /// fmi3UpdateDiscreteStates: one sample if the clock was set active (then inactive again).
    pub fn update_discrete_states(&mut self) {
        if std::mem::take(&mut self.clock_active) {
            self.sampler.tick();
        }
    }

    /// The partial derivatives of `unknowns` (outputs) along `knowns` (inputs): 0, the outputs
    /// depend on the state only.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[&'static Variable],
        knowns: &[&'static Variable],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(Fail::error(format!(
                "the seed holds a non-finite value {v}"
            )));
        }
        for k in knowns {
            if k.causality != Causality::Input {
                return Err(Fail::error(format!(
                    "known {} (vr {}) is not an input (the controller has no continuous states)",
                    k.name, k.vr
                )));
            }
        }
        for (o, u) in out.iter_mut().zip(unknowns) {
            if u.causality != Causality::Output {
                return Err(Fail::error(format!(
                    "unknown {} (vr {}) is not an output",
                    u.name, u.vr
                )));
            }
            *o = 0.0;
        }
        Ok(())
    }

    /// Writes everything into the FMU-state payload.
    pub fn encode(&self, e: &mut Enc) {
        let g = &self.gains;
        e.f64(g.u_max);
        for v in [&g.a, &g.b, &g.c] {
            for x in v {
                e.f64(*x);
            }
        }
        self.sampler.encode(e);
        e.u8(u8::from(self.stale));
        e.f64(self.start_time);
        e.u8(u8::from(self.stop_time.is_some()));
        e.f64(self.stop_time.unwrap_or(0.0));
        e.u8(u8::from(self.clocked));
        e.u8(u8::from(self.clock_active));
    }

    /// Reads what [`ControllerCore::encode`] wrote, checking every value.
    pub fn decode(d: &mut Dec) -> Result<ControllerCore, String> {
        let mut gains = Gains::of(design());
        gains.u_max = d.f64()?;
        for v in [&mut gains.a, &mut gains.b, &mut gains.c] {
            for x in v.iter_mut() {
                *x = d.f64()?;
            }
        }
        let sampler = Sampler::decode(design(), d)?;
        let flag = |v: u8| match v {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(format!("bad flag {v}")),
        };
        let stale = flag(d.u8()?)?;
        let start_time = d.f64()?;
        let has_stop = flag(d.u8()?)?;
        let stop = d.f64()?;
        let clocked = flag(d.u8()?)?;
        let clock_active = flag(d.u8()?)?;
        let finite = gains
            .a
            .iter()
            .chain(&gains.b)
            .chain(&gains.c)
            .chain(&[gains.u_max, start_time, stop])
            .all(|v| v.is_finite());
        if !finite || gains.u_max <= 0.0 {
            return Err("controller parameters out of range in the saved state".into());
        }
        if !has_stop && stop.to_bits() != 0 {
            return Err(format!("a stop time {stop} without the stop-time flag"));
        }
        Ok(ControllerCore {
            gains,
            sampler,
            stale,
            start_time,
            stop_time: has_stop.then_some(stop),
            clocked,
            clock_active,
        })
    }
}

impl Default for ControllerCore {
    fn default() -> Self {
        ControllerCore::new()
    }
}

/// The variable of RPController with value reference `vr`.
pub fn lookup(vr: u32) -> CallResult<&'static Variable> {
    variables::by_vr(ModelKind::RpController, vr).ok_or_else(|| {
        Fail::error(format!(
            "unknown value reference {vr} (no variable of RPController has it)"
        ))
    })
}

/// The file in RPController's `resources/` folder that holds its design.
pub const DESIGN_RESOURCE: &str = "controller.json";

/// The model whose GUID or instantiation token (`token_of`) is `token`: a plant model's, or
/// RPController's, whose design is loaded first from `resources`/[`DESIGN_RESOURCE`] when the
/// folder has it (the packed FMU does; a library without resources runs the built-in default).
/// Errors name the known models, or why the design could not be loaded.
pub fn model_for_token(
    token: &str,
    resources: Option<&std::path::Path>,
    token_of: fn(ModelKind) -> String,
) -> Result<ModelKind, String> {
    if let Some(k) = ModelKind::ALL.into_iter().find(|k| token_of(*k) == token) {
        return Ok(k);
    }
    if let Some(file) = resources
        .map(|d| d.join(DESIGN_RESOURCE))
        .filter(|f| f.is_file())
    {
        let text = std::fs::read_to_string(&file)
            .map_err(|e| format!("reading {}: {e}", file.display()))?;
        controller::install_text(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    }
    if token_of(ModelKind::RpController) == token {
        return Ok(ModelKind::RpController);
    }
    let known: Vec<String> = ModelKind::PACKAGED
        .iter()
        .map(|k| format!("{} {}", k.identifier(), token_of(*k)))
        .collect();
    Err(format!(
        "{token} is not one of this library's models ({})",
        known.join(", ")
    ))
}
