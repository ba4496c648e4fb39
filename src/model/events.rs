//! The model's state events: its event indicators, the mode of friction and stops that a state
//! implies, and one round of the event iteration ([`super::friction`] has the law and the
//! switching rule; this applies them to the slider and the frame of each model). The smooth
//! model (no friction, no stops) has indicators that never cross and a mode that never changes.

use super::friction::{self, Mode, Slip, Switches};
use super::scalar::{Dual, Scalar};
use super::system::{ix, Inputs, Model, Outputs, Variant, NX};

/// The most event indicators a model has: the slider's friction, its stops at x_max and at
/// x_min, the frame bearing's friction.
pub const MAX_INDICATORS: usize = 4;

/// The index of each event indicator in [`Model::event_indicators`].
pub mod indicator {
    /// The slider's friction (sliding: its speed; stuck: the margin to breakaway).
    pub const SLIDER_FRICTION: usize = 0;
    /// The stop at x_max (free: the distance to contact; in contact: the push).
    pub const STOP_MAX: usize = 1;
    /// The stop at x_min.
    pub const STOP_MIN: usize = 2;
    /// The frame bearing's friction (RPRobot, RPAxes).
    pub const FRAME_FRICTION: usize = 3;
}

/// The number of event indicators a model of `variant` declares: every switch it can have,
/// whether its parameters switch it on or not (an indicator of a switch that is off stays 1).
pub fn indicator_count(variant: Variant) -> usize {
    match variant {
        Variant::Arm => 0,
        Variant::Drive | Variant::System => 3,
        Variant::Robot | Variant::Axes => MAX_INDICATORS,
    }
}

/// What one round of the event iteration did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Round {
    /// Some mode changed: another round must confirm the new ones.
    pub changed: bool,
    /// A continuous state was re-initialized (an axis coming to rest is set to speed 0).
    pub reinit: bool,
}

impl Model {
    /// The friction laws and stops that act.
    pub fn switches(&self) -> Switches {
        self.switches
    }

    /// Whether the model has state events (friction or stops on a free axis).
    pub fn has_state_events(&self) -> bool {
        self.switches.any()
    }

    /// The number of event indicators the model declares ([`indicator_count`]).
    pub fn indicator_count(&self) -> usize {
        indicator_count(self.variant)
    }

    /// The forces the friction of the held axes holds in `mode` (public order): F_a on the
    /// slider [N], T_a on the frame [N m] (0 for an axis that is not held): everything that
    /// acts on the axis but its own friction.
    pub fn held_forces<T: Scalar>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
    ) -> (T, T) {
        if self.has_rotation() {
            return self.robot_held_forces(t, x, inputs, mode);
        }
        let f = if mode.slider == Slip::Stuck {
            self.translational_held_force(x, inputs, mode)
        } else {
            T::cst(0.0)
        };
        (f, T::cst(0.0))
    }

    /// The held forces ([`Model::held_forces`]) and their rates [N/s, N m/s] along the
    /// trajectory in `mode` (forward-mode differentiation along the state derivative).
    fn held_forces_and_rates(
        &self,
        t: f64,
        x: &[f64; NX],
        inputs: &Inputs,
        mode: &Mode,
    ) -> ((f64, f64), (f64, f64)) {
        let mut dx = [0.0; NX];
        self.rhs_in_mode(mode, t, x, inputs, &mut dx);
        let xd: [Dual; NX] = std::array::from_fn(|i| Dual::new(x[i], dx[i]));
        let u = constant_inputs(inputs);
        let (f, m) = self.held_forces(t, &xd, &u, mode);
        ((f.v, m.v), (f.d, m.d))
    }

    /// The event indicators at (`t`, `x`) in `mode`, in the order of [`indicator`]; the first
    /// [`Model::indicator_count`] are the model's. Each is positive while its axis stays in
    /// its mode and crosses zero where the mode ends; one whose switch is off stays 1.
    pub fn event_indicators(
        &self,
        t: f64,
        x: &[f64; NX],
        inputs: &Inputs,
        mode: &Mode,
    ) -> [f64; MAX_INDICATORS] {
        let mut z = [1.0; MAX_INDICATORS];
        let sw = self.switches;
        if !sw.any() {
            return z;
        }
        let p = &self.params;
        let stuck = (sw.slider_friction && mode.slider == Slip::Stuck)
            || (sw.frame_friction && mode.frame == Slip::Stuck);
        let (f_a, t_a) = if stuck {
            self.held_forces(t, x, inputs, mode)
        } else {
            (0.0, 0.0)
        };
        if sw.slider_friction {
            z[indicator::SLIDER_FRICTION] =
                friction::friction_indicator(&p.slider.friction, mode.slider, x[ix::V], f_a);
        }
        if sw.stops {
            let s = &p.slider.stops;
            z[indicator::STOP_MAX] =
                friction::stop_indicator(s, mode.contact, true, x[ix::X], x[ix::V]);
            z[indicator::STOP_MIN] =
                friction::stop_indicator(s, mode.contact, false, x[ix::X], x[ix::V]);
        }
        if sw.frame_friction {
            z[indicator::FRAME_FRICTION] =
                friction::friction_indicator(&p.rot.friction, mode.frame, x[ix::FRAME_W], t_a);
        }
        z
    }

    /// The least event indicator at (`t`, `x` in the integrator's packed order): what the
    /// co-simulation integrator watches for a crossing.
    pub(crate) fn least_indicator_packed(
        &self,
        t: f64,
        packed: &[f64; NX],
        inputs: &Inputs,
        mode: &Mode,
    ) -> f64 {
        let mut x = [0.0; NX];
        for (k, &i) in self.public_index().iter().enumerate() {
            x[i] = packed[k];
        }
        self.event_indicators(t, &x, inputs, mode)[..self.indicator_count()]
            .iter()
            .fold(f64::INFINITY, |m, z| m.min(*z))
    }

    /// Whether an indicator of `mode` has crossed at (`t`, `x`): a switch is due now.
    pub fn switch_due(&self, t: f64, x: &[f64; NX], inputs: &Inputs, mode: &Mode) -> bool {
        self.switches.any()
            && self
                .event_indicators(t, x, inputs, mode)
                .iter()
                .any(|z| *z <= 0.0)
    }

    /// The mode the state implies (how a run starts, and what the mode-less functions
    /// [`Model::rhs`], [`Model::outputs`] assume): sliding in the direction of a non-zero
    /// speed; at rest, held if the rest of the machine pushes with less than the static
    /// friction ([`friction::at_rest`]); a stop in contact where it pushes.
    pub fn implied_mode(&self, t: f64, x: &[f64; NX], inputs: &Inputs) -> Mode {
        let mut mode = Mode::default();
        let sw = self.switches;
        if !sw.any() {
            return mode;
        }
        let p = &self.params;
        if sw.stops {
            mode.contact = friction::implied_contact(&p.slider.stops, x[ix::X], x[ix::V]);
        }
        // Held first where at rest, then released where the held force says so: the same
        // decision as an axis coming to rest.
        let at_rest = |v: f64| v == 0.0;
        if sw.slider_friction {
            mode.slider = if at_rest(x[ix::V]) {
                Slip::Stuck
            } else {
                Slip::along(x[ix::V])
            };
        }
        if sw.frame_friction {
            mode.frame = if at_rest(x[ix::FRAME_W]) {
                Slip::Stuck
            } else {
                Slip::along(x[ix::FRAME_W])
            };
        }
        if mode.slider == Slip::Stuck || mode.frame == Slip::Stuck {
            let ((f_a, t_a), (df, dt)) = self.held_forces_and_rates(t, x, inputs, &mode);
            if mode.slider == Slip::Stuck {
                mode.slider = friction::at_rest(&p.slider.friction, f_a, df);
            }
            if mode.frame == Slip::Stuck {
                mode.frame = friction::at_rest(&p.rot.friction, t_a, dt);
            }
        }
        mode
    }

    /// [`Model::implied_mode`] of the values of a state in any [`Scalar`].
    pub(super) fn implied_mode_t<T: Scalar>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
    ) -> Mode {
        if !self.switches.any() {
            return Mode::default();
        }
        let xv: [f64; NX] = std::array::from_fn(|i| x[i].value());
        self.implied_mode(t, &xv, &input_values(inputs))
    }

    /// One round of the event iteration at (`t`, `x`): every axis whose indicator has crossed
    /// takes its next mode. The stops first (their force is part of what friction holds), then
    /// each friction: an axis sliding into v = 0 is set to rest (v = 0 exactly) and held or
    /// sent the other way ([`friction::at_rest`]); a held axis whose margin is used up slides
    /// off in the direction of F_a. Rounds repeat until one changes nothing.
    pub fn update_mode(
        &self,
        t: f64,
        x: &mut [f64; NX],
        inputs: &Inputs,
        mode: &mut Mode,
    ) -> Round {
        let mut round = Round::default();
        let sw = self.switches;
        if !sw.any() {
            return round;
        }
        let p = &self.params;
        if sw.stops {
            let c = friction::next_contact(&p.slider.stops, mode.contact, x[ix::X], x[ix::V]);
            round.changed |= c != mode.contact;
            mode.contact = c;
        }
        let z = self.event_indicators(t, x, inputs, mode);
        let slider = sw.slider_friction && z[indicator::SLIDER_FRICTION] <= 0.0;
        let frame = sw.frame_friction && z[indicator::FRAME_FRICTION] <= 0.0;
        if !(slider || frame) {
            return round;
        }
        // A held axis that has used up its margin slides off in the direction of its F_a.
        let (f_a, t_a) = self.held_forces(t, x, inputs, mode);
        let mut next = *mode;
        if slider && mode.slider == Slip::Stuck {
            next.slider = Slip::along(f_a);
        }
        if frame && mode.frame == Slip::Stuck {
            next.frame = Slip::along(t_a);
        }
        // A sliding axis that reached v = 0 comes to rest; held or not, the force decides.
        let mut resting = *mode;
        let mut rest = |v: &mut f64, slip: &mut Slip| {
            if *v != 0.0 {
                *v = 0.0;
                round.reinit = true;
            }
            *slip = Slip::Stuck;
        };
        if slider && mode.slider != Slip::Stuck {
            rest(&mut x[ix::V], &mut resting.slider);
        }
        if frame && mode.frame != Slip::Stuck {
            rest(&mut x[ix::FRAME_W], &mut resting.frame);
        }
        if resting != *mode {
            let ((f_a, t_a), (df, dt)) = self.held_forces_and_rates(t, x, inputs, &resting);
            if resting.slider != mode.slider {
                next.slider = friction::at_rest(&p.slider.friction, f_a, df);
            }
            if resting.frame != mode.frame {
                next.frame = friction::at_rest(&p.rot.friction, t_a, dt);
            }
        }
        round.changed |= next != *mode;
        // An axis set to rest that slides on at once has changed its branch or its speed.
        round.changed |= round.reinit;
        *mode = next;
        round
    }

    /// The slider's friction, stop and held outputs of the translational models in `mode`.
    pub(super) fn slider_switch_outputs<T: Scalar + Default>(
        &self,
        o: &mut Outputs<T>,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
    ) {
        let p = &self.params;
        let sw = self.switches;
        if sw.stops {
            o.f_stop = friction::stop_force(&p.slider.stops, mode.contact, x[ix::X], x[ix::V]);
        }
        if sw.slider_friction {
            if mode.slider == Slip::Stuck {
                o.f_fr = -self.translational_held_force(x, inputs, mode);
                o.stuck = T::cst(1.0);
            } else {
                o.f_fr = friction::sliding_force(&p.slider.friction, mode.slider, x[ix::V]);
            }
        }
    }

    /// The stops' elastic energy in `mode` [J].
    pub(super) fn stop_energy(&self, mode: &Mode, x: &[f64; NX]) -> f64 {
        if !self.switches.stops {
            return 0.0;
        }
        let s = &self.params.slider.stops;
        friction::stop_loss_and_energy(s, mode.contact, x[ix::X], x[ix::V]).1
    }

    /// The power friction and the stops' damping take out in `mode` [W].
    pub(super) fn switch_loss(&self, mode: &Mode, x: &[f64; NX]) -> f64 {
        let sw = self.switches;
        let p = &self.params;
        let mut loss = 0.0;
        if sw.slider_friction && mode.slider != Slip::Stuck {
            let v = x[ix::V];
            let f = friction::sliding_force(&p.slider.friction, mode.slider, v);
            loss += friction::friction_loss(f, v);
        }
        if sw.stops {
            let s = &p.slider.stops;
            loss += friction::stop_loss_and_energy(s, mode.contact, x[ix::X], x[ix::V]).0;
        }
        if sw.frame_friction && mode.frame != Slip::Stuck {
            let w = x[ix::FRAME_W];
            let f = friction::sliding_force(&p.rot.friction, mode.frame, w);
            loss += friction::friction_loss(f, w);
        }
        loss
    }
}

/// The values of inputs in any [`Scalar`].
fn input_values<T: Scalar>(i: &Inputs<T>) -> Inputs {
    let v = |x: T| x.value();
    Inputs {
        u: i.u.map(v),
        force: v(i.force),
        base_a: v(i.base_a),
        x_ref: v(i.x_ref),
        speed_ref: v(i.speed_ref),
        i_q_ref: v(i.i_q_ref),
        t_load: v(i.t_load),
        rot_u: i.rot_u.map(v),
        rot_x_ref: v(i.rot_x_ref),
        rot_speed_ref: v(i.rot_speed_ref),
        rot_i_q_ref: v(i.rot_i_q_ref),
        base_a_y: v(i.base_a_y),
        base_omega: v(i.base_omega),
        base_alpha: v(i.base_alpha),
        arm_f_y: v(i.arm_f_y),
        arm_m: v(i.arm_m),
        arm_inertia: i.arm_inertia.map(v),
        f_tip: v(i.f_tip),
        i_q_ff: v(i.i_q_ff),
        rot_i_q_ff: v(i.rot_i_q_ff),
    }
}

/// Inputs held constant (zero derivative) as dual numbers.
fn constant_inputs(i: &Inputs) -> Inputs<Dual> {
    let c = Dual::cst;
    Inputs {
        u: i.u.map(c),
        force: c(i.force),
        base_a: c(i.base_a),
        x_ref: c(i.x_ref),
        speed_ref: c(i.speed_ref),
        i_q_ref: c(i.i_q_ref),
        t_load: c(i.t_load),
        rot_u: i.rot_u.map(c),
        rot_x_ref: c(i.rot_x_ref),
        rot_speed_ref: c(i.rot_speed_ref),
        rot_i_q_ref: c(i.rot_i_q_ref),
        base_a_y: c(i.base_a_y),
        base_omega: c(i.base_omega),
        base_alpha: c(i.base_alpha),
        arm_f_y: c(i.arm_f_y),
        arm_m: c(i.arm_m),
        arm_inertia: i.arm_inertia.map(c),
        f_tip: c(i.f_tip),
        i_q_ff: c(i.i_q_ff),
        rot_i_q_ff: c(i.rot_i_q_ff),
    }
}
