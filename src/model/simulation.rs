//! A model in time: state, time, inputs (with optional time derivatives) and the integrator
//! that advances them.

use super::codec::{Dec, Enc};
use super::events::{Round, MAX_INDICATORS};
use super::friction::Mode;
use super::motion::ShaperMode;
use super::params::Params;
use super::scalar::Dual;
use super::servo::Digital;
use super::solver::dop853::Dop853;
use super::solver::dopri5::Dopri5;
use super::solver::rk4::Rk4;
use super::solver::{first_non_finite, locate_crossing, Method, SolverError, Stats, Tolerance};
use super::system::{Inputs, Kinematic, Model, Outputs, State, Variant, NOMINALS, NX};

/// Number of scalar inputs: u_a, u_b, u_c, force, base acceleration, servo position, speed
/// and q-current commands, load torque; motor 1's three voltages and three servo commands; the
/// lone arm's base acceleration along its axis, frame rate and angular acceleration; RPAxes's
/// arm reaction (force along the arm, moment, five inertia coefficients); the tip force and the
/// q currents added to motor 2's and motor 1's speed loops.
pub const N_INPUTS: usize = 28;

/// Highest input derivative order used to extrapolate inputs over a step.
pub const MAX_INPUT_ORDER: usize = 3;

/// The bound on state events that ends a Zeno sequence: more than [`ZENO_EVENTS`] mode
/// changes within [`ZENO_WINDOW`] of simulated time stop the run with
/// [`SolverError::Zeno`] (a rate of 1e8 switches per second, four orders of magnitude beyond
/// the fastest contact or stick-slip this machine has).
pub const ZENO_EVENTS: u64 = 100;
/// See [`ZENO_EVENTS`] [s].
pub const ZENO_WINDOW: f64 = 1e-6;

/// Input `i` (in the order of [`N_INPUTS`]) of `inputs`, to write.
pub fn input_value_mut<T>(inputs: &mut Inputs<T>, i: usize) -> &mut T {
    input_mut(inputs, i)
}

/// Input `i` (in the order of [`N_INPUTS`]) of `inputs`.
pub fn input_value<T: Copy>(inputs: &Inputs<T>, i: usize) -> T {
    input(inputs, i)
}

fn input_mut<T>(inputs: &mut Inputs<T>, i: usize) -> &mut T {
    match i {
        0..=2 => &mut inputs.u[i],
        3 => &mut inputs.force,
        4 => &mut inputs.base_a,
        5 => &mut inputs.x_ref,
        6 => &mut inputs.speed_ref,
        7 => &mut inputs.i_q_ref,
        8 => &mut inputs.t_load,
        9..=11 => &mut inputs.rot_u[i - 9],
        12 => &mut inputs.rot_x_ref,
        13 => &mut inputs.rot_speed_ref,
        14 => &mut inputs.rot_i_q_ref,
        15 => &mut inputs.base_a_y,
        16 => &mut inputs.base_omega,
        17 => &mut inputs.base_alpha,
        18 => &mut inputs.arm_f_y,
        19 => &mut inputs.arm_m,
        20..=24 => &mut inputs.arm_inertia[i - 20],
        25 => &mut inputs.f_tip,
        26 => &mut inputs.i_q_ff,
        _ => &mut inputs.rot_i_q_ff,
    }
}

fn input<T: Copy>(inputs: &Inputs<T>, i: usize) -> T {
    let mut copy = *inputs;
    *input_mut(&mut copy, i)
}

/// The integrator a simulation runs: plain data, one of the three methods.
// An instance holds one; boxing would put an indirection on every step for a few kB saved.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
enum Integrator {
    Dopri5(Dopri5<NX>),
    Dop853(Dop853<NX>),
    /// The fixed-step method (`solver.method = fixed`).
    Fixed(Rk4<NX>),
}

/// `$body` with `$s` bound to the integrator inside `$integrator`, whichever method it is.
macro_rules! with {
    ($integrator:expr, $s:ident => $body:expr) => {
        match $integrator {
            Integrator::Dopri5($s) => $body,
            Integrator::Dop853($s) => $body,
            Integrator::Fixed($s) => $body,
        }
    };
}

/// `$body` with `$s` bound to an adaptive integrator (DOPRI5 or DOP853), `$fixed` with `$r`
/// bound to the fixed-step one.
macro_rules! adaptive_or_fixed {
    ($integrator:expr, $s:ident => $body:expr, $r:ident => $fixed:expr) => {
        match $integrator {
            Integrator::Dopri5($s) => $body,
            Integrator::Dop853($s) => $body,
            Integrator::Fixed($r) => $fixed,
        }
    };
}

impl Integrator {
    /// The integrator `params.method` names (with `params.h_fixed` for the fixed method).
    fn new(params: &Params, active: std::ops::Range<usize>) -> Integrator {
        match params.method {
            Method::Dopri5 => {
                let mut s = Dopri5::new();
                s.set_active(active);
                Integrator::Dopri5(s)
            }
            Method::Dop853 => {
                let mut s = Dop853::new();
                s.set_active(active);
                Integrator::Dop853(s)
            }
            Method::Fixed => {
                let mut s = Rk4::new(params.h_fixed);
                s.set_active(active);
                Integrator::Fixed(s)
            }
        }
    }

    fn time(&self) -> f64 {
        with!(self, s => s.time())
    }

    /// Steps from its own time until it has passed or reached `t_end`, stopping on the next
    /// breakpoint `next_event` names (the first time event after a time) and, if `land`,
    /// landing on `t_end` itself;
    /// prepares the dense output when it went past `t_end`. With `crossing` (the least event
    /// indicator of the mode, in the packed order) it stops at the first state event: a step
    /// whose end has an indicator at or below zero, having started above, has the crossing
    /// located on its dense output to the step's tolerance and is cut back there. A crossing
    /// beyond `t_end` cuts the step back to `t_end` instead: the integrator never stands past
    /// an event it has not handled. `steps` counts the tries against the step budget.
    ///
    /// The fixed-step method lands on `t_end` in the substeps [`Rk4::advance`] prescribes
    /// (landing on the time events inside), or stops at a state event located inside one of
    /// them ([`Rk4::advance_watching`]); its span ends on `sample` (the next sample of a
    /// sampled drive inside the call), a time event.
    #[allow(clippy::too_many_arguments)]
    fn cover<F, Z, E>(
        &mut self,
        f: &mut F,
        mut crossing: Option<&mut Z>,
        next_event: &E,
        sample: Option<f64>,
        t_end: f64,
        land: bool,
        tol: &Tolerance<NX>,
        steps: &mut u64,
    ) -> Result<Covered, SolverError>
    where
        F: FnMut(f64, &State, &mut State),
        Z: FnMut(f64, &State) -> f64,
        E: Fn(f64) -> Option<f64>,
    {
        adaptive_or_fixed!(self, s => {
            let mut z_start = match crossing.as_mut() {
                Some(z) => z(s.time(), s.state()),
                None => 0.0,
            };
            while s.time() < t_end {
                let breakpoint = next_event(s.time());
                let mut limit = if land { t_end } else { f64::INFINITY };
                if let Some(b) = breakpoint {
                    limit = limit.min(b);
                }
                // While spanning, t_end is where the state will be read: a step passing it
                // just barely lands there instead (cheaper than DOP853's dense output).
                let point = if land { f64::INFINITY } else { t_end };
                s.step(f, limit, point, tol, steps)?;
                if let Some(z) = crossing.as_mut() {
                    let z_end = z(s.time(), s.state());
                    if z_start > 0.0 && z_end <= 0.0 {
                        s.dense_output(f);
                        let (a, b) = (s.step_start(), s.time());
                        let tol_t = (tol.rtol * (b - a)).max(4.0 * f64::EPSILON * b.abs());
                        let mut x = *s.state();
                        let mut at = |t: f64, x: &mut State| {
                            s.interpolate(t, x);
                            z(t, x)
                        };
                        let te = locate_crossing(|t| at(t, &mut x), a, z_start, b, z_end, tol_t);
                        if te <= t_end {
                            s.truncate(te);
                            return Ok(Covered::StateEvent(te));
                        }
                        s.truncate(t_end);
                        return Ok(Covered::End);
                    }
                    z_start = z_end;
                }
                if Some(s.time()) == breakpoint {
                    return Ok(Covered::TimeEvent);
                }
            }
            if s.time() > t_end {
                s.dense_output(f);
            }
            Ok(Covered::End)
        }, r => {
            // The fixed method splits its substeps at the time events inside; a sample (which
            // updates the discrete state) ends the span instead.
            let end = sample.filter(|ts| *ts < t_end).unwrap_or(t_end);
            let located = r.advance_watching(f, end, next_event, crossing, tol.rtol)?;
            Ok(match located {
                Some(te) => Covered::StateEvent(te),
                None if end < t_end => Covered::TimeEvent,
                None => Covered::End,
            })
        })
    }

    /// Moves to (`t`, `x`) (packed order), keeping the step-size memory.
    fn restart(&mut self, t: f64, x: &State) {
        with!(self, s => s.restart(t, x))
    }

    /// Writes the integrator's state at `t` into `x` (public order): its own if it stands
    /// there, else from the last step's dense output. Only the active states are written: the
    /// others are held at the values `x` had at the last restart, so they are in `x` already,
    /// and the 1e-5 s loop saves the copy and reordering of the whole vector each call.
    fn write_state_at(&self, t: f64, x: &mut State, public: &[usize; NX]) {
        adaptive_or_fixed!(self, s => {
            if s.time() == t {
                let state = s.state();
                for i in s.active() {
                    x[public[i]] = state[i];
                }
            } else {
                s.interpolate_each(t, |i, v| x[public[i]] = v);
            }
        }, r => {
            // The fixed-step method stands where it was asked to go (or at its last good
            // substep, which is where the simulation then stands).
            let state = r.state();
            for i in r.active() {
                x[public[i]] = state[i];
            }
        })
    }
}

/// Where [`Integrator::cover`] stopped.
enum Covered {
    /// At or past its end.
    End,
    /// On a breakpoint of the model before its end, a time event.
    TimeEvent,
    /// At a state event located at this time [s], the integrator cut back there.
    StateEvent(f64),
}

/// The count that ends a Zeno sequence ([`ZENO_EVENTS`]): mode changes since `start` [s].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Zeno {
    start: f64,
    count: u64,
}

/// A running model. Plain data: cloning it saves everything needed to continue bit-identically.
///
/// Co-simulation steps ([`Simulation::advance_to`]) span communication points: the integrator
/// keeps its own time and state, usually ahead of `t`, and values at a communication point come
/// from its dense output. Any write of what the right-hand side depends on (the state, the
/// time, the inputs, a tunable parameter, input derivatives) goes through a method here that
/// marks it, whatever the value, and the next step restarts from (`t`, `x`), so that the
/// change takes effect exactly at `t`: a flag, not a comparison on every call.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The model with its parameters.
    pub model: Model,
    /// The state at `t`.
    x: State,
    /// Time [s].
    t: f64,
    /// Inputs at `t`.
    inputs: Inputs,
    /// Time derivatives of the inputs at `t`, orders 1..=MAX_INPUT_ORDER: over a step the
    /// inputs follow their Taylor polynomial.
    input_derivatives: [[f64; MAX_INPUT_ORDER]; N_INPUTS],
    /// Some input derivative is not zero (kept with `input_derivatives`, so that each call
    /// asks one flag instead of comparing all of them).
    derivatives_set: bool,
    /// Tolerances in the packed state order the integrator works in.
    tol: Tolerance<NX>,
    integrator: Integrator,
    /// Nothing was written since the last `advance_to` succeeded: the integrator's time,
    /// state and first stage continue the same trajectory and the next call resumes from them.
    ahead: bool,
    /// The last `advance_to` restarted: a change in two calls in a row says the importer
    /// changes something every step, so the next restart lands exactly on its end.
    restarted: bool,
    /// The discrete state: the branches of the friction laws and the stops' contact, fixed
    /// between events.
    mode: Mode,
    /// Mode changes so far, and the window that bounds them.
    state_events: u64,
    zeno: Zeno,
}

impl Simulation {
    /// A simulation of `model` starting at `t0` [s] from the model's initial state, with
    /// relative tolerance `rtol` (absolute tolerances rtol times the states' nominals) and the
    /// integrator `params.method` ([`super::build::simulation`] builds the model too).
    pub fn new(model: Model, t0: f64, rtol: f64) -> Self {
        let x = model.initial_state();
        let integrator = Integrator::new(model.params(), model.packed_active());
        let tol = Tolerance::from_nominals(rtol, &model.pack(&NOMINALS));
        let mode = model.implied_mode(t0, &x, &Inputs::default());
        Simulation {
            mode,
            state_events: 0,
            zeno: Zeno::default(),
            model,
            x,
            t: t0,
            inputs: Inputs::default(),
            input_derivatives: [[0.0; MAX_INPUT_ORDER]; N_INPUTS],
            derivatives_set: false,
            tol,
            integrator,
            ahead: false,
            // The first call lands on its end: a cold start's first step, bounded by the
            // communication step, costs fewer evaluations than the starting-step guess
            // (measured: 25727 against 26123 rhs at 1e-4 s).
            restarted: true,
        }
    }

    /// Relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.tol.rtol
    }

    /// The state at [`Simulation::t`] (public order).
    pub fn x(&self) -> &State {
        &self.x
    }

    /// Time [s].
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Inputs at [`Simulation::t`].
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The state, to write: the next [`Simulation::advance_to`] restarts from it.
    pub fn x_mut(&mut self) -> &mut State {
        self.ahead = false;
        &mut self.x
    }

    /// Sets the time [s]: the next [`Simulation::advance_to`] restarts there.
    pub fn set_t(&mut self, t: f64) {
        self.ahead = false;
        self.t = t;
    }

    /// The inputs, to write: the next [`Simulation::advance_to`] restarts with them.
    pub fn inputs_mut(&mut self) -> &mut Inputs {
        self.ahead = false;
        &mut self.inputs
    }

    /// Sets the `order`-th time derivative (1..=MAX_INPUT_ORDER) of input `i` at the current time.
    pub fn set_input_derivative(&mut self, i: usize, order: usize, value: f64) {
        self.ahead = false;
        self.input_derivatives[i][order - 1] = value;
        self.derivatives_set = any_nonzero(&self.input_derivatives);
    }

    /// The `order`-th time derivative of input `i`.
    pub fn input_derivative(&self, i: usize, order: usize) -> f64 {
        self.input_derivatives[i][order - 1]
    }

    fn has_input_derivatives(&self) -> bool {
        self.derivatives_set
    }

    /// Whether the next [`Simulation::advance_to`] continues the integrator's trajectory
    /// (nothing changed since the last one) rather than restarting at (`t`, `x`).
    pub fn continues(&self) -> bool {
        self.ahead && !self.has_input_derivatives()
    }

    /// Makes the next [`Simulation::advance_to`] restart from (`t`, `x`), as if something had
    /// been written (it lands exactly on its end when the call before restarted too).
    pub fn restart(&mut self) {
        self.ahead = false;
    }

    /// The integrator's own time [s]: `t` or ahead of it.
    pub fn integrator_time(&self) -> f64 {
        self.integrator.time()
    }

    /// Brings the simulation to `t_end` [s] (see [`Simulation::advance`]), handling every
    /// event on the way.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SolverError> {
        self.advance(t_end, false).map(|_| ())
    }

    /// Brings the simulation to `t_end` [s], or, if `stop_at_event`, to the first state event
    /// before it, whose time it returns: the crossing located, the switch not yet made (the
    /// importer's event mode makes it, [`Simulation::update_mode`]). On error the simulation
    /// holds the integrator's last accepted step.
    ///
    /// When nothing changed since the last call ([`Simulation::continues`]), the integrator
    /// goes on with its natural step size from where it stands, possibly past `t_end`, and
    /// x(t_end) comes from its dense output. Otherwise it restarts from (`t`, `x`); if the
    /// previous call restarted too (the importer changes something every step), it lands
    /// exactly on `t_end`, so that such an importer gets exactly its steps integrated, and
    /// else it takes natural steps from `t` (the first call, a change once in a while). Steps
    /// stop on every breakpoint of the model (the end of the V/f ramp) and never span one.
    /// With input derivatives the inputs follow their Taylor polynomial from `t`, so every
    /// call restarts and lands.
    ///
    /// With the fixed-step method (`solver.method = fixed`) every call lands on `t_end` in
    /// the equal substeps [`Rk4::advance`] prescribes, whatever changed: no step spans a
    /// communication point, so what a call costs depends on its length alone (and on the
    /// time events inside it).
    ///
    /// Events: at a time event or a located state event the discrete state is updated and
    /// the integrator restarts there ([`Simulation::event_at`]); no step spans either. The
    /// sampled drives' samples (`servo.f_sample` > 0) are time events: each runs at its
    /// instant inside the call; one on the call's end (within 1e-9 sample periods) runs at the
    /// start of the next call, with the inputs the importer sets at that communication point,
    /// so the outputs there show the voltage held up to it and an input step there acts
    /// `servo.delay` samples later. A
    /// crossing already due at `t` (an input or a state set across a switch) is handled
    /// before the first step. The fixed-step method locates state events too, inside its
    /// substeps ([`Integrator::cover`]).
    ///
    /// The integrator works on the states in use only, in the packed order (see
    /// [`super::system`]); `x` keeps the public order.
    pub fn advance(&mut self, t_end: f64, stop_at_event: bool) -> Result<Option<f64>, SolverError> {
        let t0 = self.t;
        let derivatives = self.has_input_derivatives();
        if t_end <= t0 {
            return match first_non_finite(&self.x) {
                Some(index) => Err(SolverError::NonFinite { t: t0, index }),
                None => Ok(None),
            };
        }
        // A sample due at t (on the last call's end, within 1e-9 periods) runs now, with the
        // inputs set at this communication point.
        self.run_samples();
        let horizon = self.sample_horizon(t_end);
        let events = self.model.has_state_events();
        if events && self.model.switch_due(t0, &self.x, &self.inputs, &self.mode) {
            if stop_at_event {
                return Ok(Some(t0));
            }
            let inputs = self.inputs;
            self.settle(t0, &inputs)?;
            self.ahead = false;
        }
        let resume = self.continues();
        if !resume {
            self.integrator.restart(t0, &self.model.pack(&self.x));
        }
        // A sampled drive lands on every communication point: a step past it would cross the
        // next sample, which belongs to a later call.
        let land = derivatives || (!resume && self.restarted) || self.model.sampled();
        let (base, d) = (self.inputs, self.input_derivatives);
        let inputs_at = |t: f64| {
            if derivatives {
                extrapolate_values(&base, &d, t - t0)
            } else {
                base
            }
        };
        let mut steps = 0;
        let mut stopped = None;
        let result = loop {
            let model = &self.model;
            let mode = self.mode;
            let next_event = |t| model.next_event_before(t, horizon);
            let sample = model.next_sample().filter(|ts| *ts < horizon);
            let covered = if derivatives {
                let mut f =
                    |t, x: &State, dx: &mut State| model.rhs_packed(t, x, &inputs_at(t), &mode, dx);
                let mut z = |t, x: &State| model.least_indicator_packed(t, x, &inputs_at(t), &mode);
                let crossing = events.then_some(&mut z);
                self.integrator.cover(
                    &mut f,
                    crossing,
                    &next_event,
                    sample,
                    t_end,
                    land,
                    &self.tol,
                    &mut steps,
                )
            } else {
                let inputs = &self.inputs;
                let mut f =
                    |t, x: &State, dx: &mut State| model.rhs_packed(t, x, inputs, &mode, dx);
                let mut z = |t, x: &State| model.least_indicator_packed(t, x, inputs, &mode);
                let crossing = events.then_some(&mut z);
                self.integrator.cover(
                    &mut f,
                    crossing,
                    &next_event,
                    sample,
                    t_end,
                    land,
                    &self.tol,
                    &mut steps,
                )
            };
            match covered {
                Err(e) => break Err(e),
                Ok(Covered::End) => break Ok(()),
                Ok(Covered::TimeEvent) => {
                    let t = self.integrator.time();
                    if let Err(e) = self.event_at(t, &inputs_at(t)) {
                        break Err(e);
                    }
                }
                Ok(Covered::StateEvent(te)) => {
                    if stop_at_event {
                        stopped = Some(te);
                        break Ok(());
                    }
                    if let Err(e) = self.event_at(te, &inputs_at(te)) {
                        break Err(e);
                    }
                }
            }
        };
        self.ahead = false;
        self.restarted = !resume;
        let public = self.model.public_index();
        match (&result, stopped) {
            (Ok(()), None) => {
                self.integrator.write_state_at(t_end, &mut self.x, public);
                self.t = t_end;
            }
            _ => {
                self.t = self.integrator.time();
                self.integrator.write_state_at(self.t, &mut self.x, public);
            }
        }
        if derivatives {
            // Re-base the input polynomials at the time reached.
            (self.inputs, self.input_derivatives) =
                extrapolate(&self.inputs, &self.input_derivatives, self.t - t0);
            self.derivatives_set = any_nonzero(&self.input_derivatives);
        } else {
            self.ahead = result.is_ok();
        }
        result.map(|()| stopped)
    }

    /// An event at the integrator's time `t` [s] (a time event of the model or a located
    /// crossing) with the inputs there: the simulation moves to it, the discrete state is
    /// brought up to date (the event iteration, [`Simulation::settle`]) and the integrator
    /// restarts from (`t`, `x`), the right-hand side evaluated afresh after the event. Every
    /// discrete state a model has goes through here, time events' too.
    fn event_at(&mut self, t: f64, inputs: &Inputs) -> Result<(), SolverError> {
        let public = self.model.public_index();
        self.integrator.write_state_at(t, &mut self.x, public);
        self.t = t;
        self.model.run_samples(t, &self.x, inputs);
        if self.model.switch_due(t, &self.x, inputs, &self.mode) {
            self.settle(t, inputs)?;
        }
        self.integrator.restart(t, &self.model.pack(&self.x));
        Ok(())
    }

    /// Runs the samples of the sampled drives due at the current time (see
    /// [`Model::run_samples`]); a sample that ran changes the right-hand side, so the next step
    /// restarts. Returns whether one ran.
    pub fn run_samples(&mut self) -> bool {
        let ran = self.model.run_samples(self.t, &self.x, &self.inputs);
        if ran {
            self.ahead = false;
        }
        ran
    }

    /// The time before which a call ending at `t_end` [s] runs the samples it meets: a sample
    /// within 1e-9 periods of `t_end` (a communication point's rounding) runs at the start of
    /// the next call instead, with the inputs set there, and leaves no sliver of a step.
    fn sample_horizon(&self, t_end: f64) -> f64 {
        let period = [self.model.sampling, self.model.rot_sampling]
            .iter()
            .flatten()
            .map(|s| s.period)
            .fold(f64::INFINITY, f64::min);
        if period.is_finite() {
            t_end - 1e-9 * period
        } else {
            f64::INFINITY
        }
    }

    /// The event iteration at `t` [s]: rounds of [`Model::update_mode`] until one changes
    /// nothing, each change counted against the Zeno bound.
    fn settle(&mut self, t: f64, inputs: &Inputs) -> Result<(), SolverError> {
        loop {
            let round = self
                .model
                .update_mode(t, &mut self.x, inputs, &mut self.mode);
            if !round.changed {
                return Ok(());
            }
            self.count_event(t)?;
        }
    }

    /// Counts a mode change at `t` [s]; more than [`ZENO_EVENTS`] within [`ZENO_WINDOW`] are
    /// a Zeno sequence, which ends the run.
    fn count_event(&mut self, t: f64) -> Result<(), SolverError> {
        self.state_events += 1;
        if !(t - self.zeno.start <= ZENO_WINDOW && t >= self.zeno.start) {
            self.zeno = Zeno { start: t, count: 0 };
        }
        self.zeno.count += 1;
        if self.zeno.count > ZENO_EVENTS {
            return Err(SolverError::Zeno {
                t,
                events: self.zeno.count,
            });
        }
        Ok(())
    }

    /// The discrete state: the friction branches and the stops' contact.
    pub fn mode(&self) -> &Mode {
        &self.mode
    }

    /// The number of mode changes so far (state events; an event whose iteration changed two
    /// modes counts twice).
    pub fn state_events(&self) -> u64 {
        self.state_events
    }

    /// The event indicators at the current time ([`Model::event_indicators`]).
    pub fn event_indicators(&self) -> [f64; MAX_INDICATORS] {
        self.model
            .event_indicators(self.t, &self.x, &self.inputs, &self.mode)
    }

    /// One round of the event iteration at the current time (model exchange and event mode:
    /// the importer calls again while a round changes something); a change restarts the next
    /// step. A Zeno sequence is an error.
    pub fn update_mode(&mut self) -> Result<Round, SolverError> {
        let round = self
            .model
            .update_mode(self.t, &mut self.x, &self.inputs, &mut self.mode);
        if round.changed || round.reinit {
            self.ahead = false;
        }
        if round.changed {
            self.count_event(self.t)?;
        }
        Ok(round)
    }

    /// Sets the mode (the next step restarts): for probing the equations in a given mode. The
    /// parts of a law or stop the model does not have stay at their default.
    pub fn set_mode(&mut self, mode: Mode) {
        let sw = self.model.switches();
        let default = Mode::default();
        self.ahead = false;
        self.mode = Mode {
            slider: if sw.slider_friction {
                mode.slider
            } else {
                default.slider
            },
            contact: if sw.stops {
                mode.contact
            } else {
                default.contact
            },
            frame: if sw.frame_friction {
                mode.frame
            } else {
                default.frame
            },
        };
    }

    /// Sets the mode to the one the current state implies ([`Model::implied_mode`]): at the
    /// end of initialization, with the inputs as set.
    pub fn reset_mode(&mut self) {
        let mode = self.model.implied_mode(self.t, &self.x, &self.inputs);
        if mode != self.mode {
            self.ahead = false;
            self.mode = mode;
        }
    }

    /// Advances by one internal step of the integrator's own size, or to `t_end` if that is
    /// nearer, or to a state event before that if `stop_at_event` (whose time it returns, as
    /// [`Simulation::advance`]). Before the first step, when no step size is known yet, it
    /// advances by a sixteenth of the way (the integrator may take a few steps there). For
    /// importers that watch every internal step (FMI 3.0 intermediate update).
    pub fn advance_one_step(
        &mut self,
        t_end: f64,
        stop_at_event: bool,
    ) -> Result<Option<f64>, SolverError> {
        let h = with!(&self.integrator, s => s.next_step_size());
        let h = if h > 0.0 { h } else { (t_end - self.t) / 16.0 };
        // The same 1 % stretch as the integrator's, so no sliver is left before t_end.
        let target = if self.t + 1.01 * h < t_end {
            self.t + h
        } else {
            t_end
        };
        self.advance(target, stop_at_event)
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        self.model
            .outputs_in_mode(&self.mode, self.t, &self.x, &self.inputs)
    }

    /// Outputs at the current time without the slider acceleration and the rotor-frame ones
    /// (see [`Model::kinematic_outputs`]).
    pub fn kinematic_outputs(&self) -> Outputs {
        self.model
            .kinematic_outputs_in_mode(&self.mode, self.t, &self.x, &self.inputs)
    }

    /// The output `k` at the current time (see [`Model::kinematic_output`]).
    pub fn kinematic_output(&self, k: Kinematic) -> f64 {
        self.model
            .kinematic_output(k, self.t, &self.x, &self.inputs)
    }

    /// State derivatives at the current time.
    pub fn derivatives(&self) -> State {
        let mut dx = [0.0; NX];
        self.model
            .rhs_in_mode(&self.mode, self.t, &self.x, &self.inputs, &mut dx);
        dx
    }

    /// Stored energy at the current time [J] ([`Model::energy_in_mode`]).
    pub fn energy(&self) -> f64 {
        self.model.energy_in_mode(&self.mode, &self.x)
    }

    /// Input and dissipated power at the current time [W] ([`Model::power_in_mode`]).
    pub fn power(&self) -> super::system::Power {
        self.model
            .power_in_mode(&self.mode, self.t, &self.x, &self.inputs)
    }

    /// Directional derivative at the current point: outputs and state derivatives with their
    /// derivative along the state direction `seed_x` and input direction `seed_u`
    /// (forward-mode differentiation: exact, one evaluation).
    pub fn directional(
        &self,
        seed_x: &State,
        seed_u: &[f64; N_INPUTS],
    ) -> (Outputs<Dual>, [Dual; NX]) {
        let mut x = [Dual::default(); NX];
        for i in 0..NX {
            x[i] = Dual::new(self.x[i], seed_x[i]);
        }
        let mut u = Inputs::<Dual>::default();
        for (i, s) in seed_u.iter().enumerate() {
            *input_mut(&mut u, i) = Dual::new(input(&self.inputs, i), *s);
        }
        // The mode stays as it is: the derivatives of the equations between events.
        let mut dx = [Dual::default(); NX];
        self.model.rhs_in_mode(&self.mode, self.t, &x, &u, &mut dx);
        (self.model.outputs_in_mode(&self.mode, self.t, &x, &u), dx)
    }

    /// First time derivatives of the outputs at the current time: dy/dt = dy/dx f + dy/du du/dt.
    pub fn output_derivatives(&self) -> Outputs<Dual> {
        let du: [f64; N_INPUTS] = std::array::from_fn(|i| self.input_derivatives[i][0]);
        self.directional(&self.derivatives(), &du).0
    }

    /// Retunes the supply frequency [Hz] at the current time (see [`Model::set_supply_frequency`]).
    pub fn set_supply_frequency(&mut self, f: f64) {
        self.ahead = false;
        self.model.set_supply_frequency(self.t, &mut self.x, f);
        // A speed step in the ideal mode is a discontinuity: start the step size afresh.
        with!(&mut self.integrator, s => s.reset_step_size());
    }

    /// Sets the supply amplitude rule k_U [-] (see [`Model::set_supply_amplitude_rule`]); the
    /// next step restarts.
    pub fn set_supply_amplitude_rule(&mut self, k_u: f64) {
        self.ahead = false;
        self.model.set_supply_amplitude_rule(k_u);
    }

    /// Retunes motor 1's supply frequency [Hz] at the current time (see
    /// [`Model::set_rot_supply_frequency`]).
    pub fn set_rot_supply_frequency(&mut self, f: f64) {
        self.ahead = false;
        self.model.set_rot_supply_frequency(self.t, &mut self.x, f);
        with!(&mut self.integrator, s => s.reset_step_size());
    }

    /// Sets motor 1's amplitude rule k_U [-]; the next step restarts.
    pub fn set_rot_supply_amplitude_rule(&mut self, k_u: f64) {
        self.ahead = false;
        self.model.set_rot_supply_amplitude_rule(k_u);
    }

    /// Integrator counters.
    pub fn stats(&self) -> Stats {
        with!(&self.integrator, s => s.stats())
    }

    /// Sets the most internal steps one `advance_to` may take.
    pub fn set_step_budget(&mut self, steps: u64) {
        with!(&mut self.integrator, s => s.set_step_budget(steps));
    }

    /// Appends the whole simulation to `e` (see [`Simulation::decode`]).
    pub fn encode(&self, e: &mut Enc) {
        self.model.params().encode(e);
        let command = self.model.command();
        e.f64s(&[command.shaper_frequency, command.shaper_zeta]);
        let rot = self.model.rot_command();
        e.f64s(&[rot.shaper_frequency, rot.shaper_zeta]);
        e.f64(self.model.phase_offset());
        e.f64(self.model.rot_phase_offset());
        for d in self.model.digital() {
            e.u64(d.k);
            e.f64s(&d.values());
        }
        e.f64s(&self.x);
        e.f64(self.t);
        for i in 0..N_INPUTS {
            e.f64(input(&self.inputs, i));
            e.f64s(&self.input_derivatives[i]);
        }
        e.f64(self.tol.rtol);
        with!(&self.integrator, s => s.save(e));
        e.u8(u8::from(self.continues()));
        e.u8(u8::from(self.restarted));
        self.mode.encode(e);
        e.u64(self.state_events);
        e.f64(self.zeno.start);
        e.u64(self.zeno.count);
    }

    /// Reads a simulation of `variant` that [`Simulation::encode`] wrote, checking every value.
    pub fn decode(variant: Variant, d: &mut Dec) -> Result<Simulation, String> {
        let params = Params::decode(d)?;
        let mut modes = [ShaperMode {
            f_n: 0.0,
            zeta: 0.0,
        }; 2];
        for mode in modes.iter_mut() {
            let [f_n, zeta] = d.f64s()?;
            if !(f_n.is_finite() && f_n > 0.0 && (0.0..1.0).contains(&zeta)) {
                return Err(format!(
                    "shaper mode out of range in the saved state: {f_n} Hz, damping ratio {zeta}"
                ));
            }
            *mode = ShaperMode { f_n, zeta };
        }
        let phase_offset = d.f64()?;
        let rot_phase_offset = d.f64()?;
        let mut digital = [Digital::default(); 2];
        for dig in digital.iter_mut() {
            let k = d.u64()?;
            let values: [f64; 22] = d.f64s()?;
            if !values.iter().all(|v| v.is_finite()) {
                return Err("non-finite sampled-drive state in the saved state".to_string());
            }
            *dig = Digital::from_values(&values, k);
        }
        let x: State = d.f64s()?;
        let t = d.f64()?;
        let mut inputs = Inputs::default();
        let mut input_derivatives = [[0.0; MAX_INPUT_ORDER]; N_INPUTS];
        for (i, deriv) in input_derivatives.iter_mut().enumerate() {
            *input_mut(&mut inputs, i) = d.f64()?;
            *deriv = d.f64s()?;
        }
        let rtol = d.f64()?;
        let finite = x
            .iter()
            .chain(input_derivatives.iter().flatten())
            .chain(&[t, phase_offset, rot_phase_offset])
            .all(|v| v.is_finite())
            && (0..N_INPUTS).all(|i| input(&inputs, i).is_finite());
        if !finite {
            return Err("non-finite value in the saved state".to_string());
        }
        if !(rtol.is_finite() && rtol > 0.0 && rtol < 1.0) {
            return Err("integrator settings out of range in the saved state".to_string());
        }
        // The saved tuning is the one the model ran with: restoring it builds the same command
        // without linearizing again.
        let model = Model::with_modes(variant, params, modes).map_err(|e| e.to_string())?;
        let mut sim = Simulation::new(model, t, rtol);
        sim.model.set_phase_offset(phase_offset);
        sim.model.set_rot_phase_offset(rot_phase_offset);
        sim.model.set_digital(digital);
        sim.x = x;
        sim.inputs = inputs;
        sim.input_derivatives = input_derivatives;
        sim.derivatives_set = any_nonzero(&input_derivatives);
        with!(&mut sim.integrator, s => s.load(d))?;
        let continues = match d.u8()? {
            0 => false,
            1 => true,
            v => return Err(format!("bad continuation flag {v}")),
        };
        if continues {
            // What encode writes: never a continuation with input derivatives set (the next
            // step restarts then), so such a state is not one this library saved.
            if sim.derivatives_set {
                return Err(
                    "the saved integrator continues although input derivatives are set".into(),
                );
            }
            // The integrator must stand at t or ahead of it with the dense output covering t.
            let ahead = sim.integrator.time();
            let covered = adaptive_or_fixed!(&sim.integrator, s => s.covers(t), r => r.time() == t);
            if !(ahead == t || (ahead > t && covered)) {
                return Err("the saved integrator does not continue from the saved time".into());
            }
            sim.ahead = true;
        }
        sim.restarted = match d.u8()? {
            0 => false,
            1 => true,
            v => return Err(format!("bad restart flag {v}")),
        };
        let mode = Mode::decode(d)?;
        // A mode the model cannot be in (a branch of a law that is off) is not a saved one.
        let sw = sim.model.switches();
        let off = |on: bool, is_default: bool| !on && !is_default;
        if off(sw.slider_friction, mode.slider == Mode::default().slider)
            || off(sw.stops, mode.contact == Mode::default().contact)
            || off(sw.frame_friction, mode.frame == Mode::default().frame)
        {
            return Err(format!(
                "the saved mode {mode:?} has a branch of a friction law or stop that is off"
            ));
        }
        sim.mode = mode;
        sim.state_events = d.u64()?;
        let start = d.f64()?;
        let count = d.u64()?;
        if !start.is_finite() || count > ZENO_EVENTS {
            return Err("event count out of range in the saved state".to_string());
        }
        sim.zeno = Zeno { start, count };
        Ok(sim)
    }
}

fn any_nonzero(d: &[[f64; MAX_INPUT_ORDER]; N_INPUTS]) -> bool {
    d.iter().flatten().any(|v| *v != 0.0)
}

/// The inputs `dt` later, by the Taylor polynomial of each input: what [`extrapolate`] gives
/// for the values, bit for bit, computing the polynomial only for the inputs whose derivatives
/// are set (for the others it is the value plus zeros; adding 0.0 keeps its one effect, turning
/// a -0.0 into 0.0). The right-hand side calls it at every stage.
fn extrapolate_values(base: &Inputs, d: &[[f64; MAX_INPUT_ORDER]; N_INPUTS], dt: f64) -> Inputs {
    let mut out = *base;
    for (i, di) in d.iter().enumerate() {
        let v = input_mut(&mut out, i);
        if di.iter().all(|c| *c == 0.0) {
            *v += 0.0;
            continue;
        }
        let mut s = 0.0 + *v;
        let mut term = 1.0;
        for (n, cj) in di.iter().enumerate() {
            term *= dt / (n + 1) as f64;
            s += cj * term;
        }
        *v = s;
    }
    out
}

/// Inputs and their derivatives `dt` later, by the Taylor polynomial of each input.
fn extrapolate(
    base: &Inputs,
    d: &[[f64; MAX_INPUT_ORDER]; N_INPUTS],
    dt: f64,
) -> (Inputs, [[f64; MAX_INPUT_ORDER]; N_INPUTS]) {
    let mut out = *base;
    let mut nd = [[0.0; MAX_INPUT_ORDER]; N_INPUTS];
    for i in 0..N_INPUTS {
        // c[0] = value, c[k] = k-th derivative; the k-th derivative of the polynomial at dt is
        // sum_{j >= k} c[j] dt^(j-k) / (j-k)!.
        let mut c = [0.0; MAX_INPUT_ORDER + 1];
        c[0] = input(base, i);
        c[1..].copy_from_slice(&d[i]);
        let mut shifted = [0.0; MAX_INPUT_ORDER + 1];
        for (k, s) in shifted.iter_mut().enumerate() {
            let mut term = 1.0;
            for (n, cj) in c[k..].iter().enumerate() {
                if n > 0 {
                    term *= dt / n as f64;
                }
                *s += cj * term;
            }
        }
        *input_mut(&mut out, i) = shifted[0];
        nd[i].copy_from_slice(&shifted[1..]);
    }
    (out, nd)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A simulation of the default RPSystem, built here rather than by `build` (which imports
    /// this module); the shaper's mode does not matter, no shaper runs.
    fn simulation() -> Simulation {
        let mode = ShaperMode {
            f_n: 18.6,
            zeta: 0.01,
        };
        let model = Model::new(Variant::System, Params::default(), mode);
        Simulation::new(model.unwrap(), 0.0, 1e-6)
    }

    #[test]
    fn more_than_the_bound_of_switches_within_a_microsecond_is_a_zeno_sequence() {
        let mut sim = simulation();
        // Switches that accumulate toward t = 1e-3 s: gaps halving each time.
        let mut t = 1e-3 - 1e-6;
        let mut gap = 5e-7;
        for _ in 0..ZENO_EVENTS {
            sim.count_event(t).unwrap();
            t += gap;
            gap *= 0.5;
        }
        let e = sim.count_event(t).unwrap_err();
        assert!(matches!(e, SolverError::Zeno { events: 101, .. }), "{e:?}");
        assert!(e.to_string().contains("Zeno"));
        // Switches spread out are no Zeno sequence: the window starts again.
        let mut sim = simulation();
        for k in 0..10 * ZENO_EVENTS {
            sim.count_event(k as f64 * 2e-8).unwrap();
        }
        assert_eq!(sim.state_events(), 10 * ZENO_EVENTS);
    }
}
