//! The model variants — Drive, Arm, System, and the whole robot's Robot and Axes — as one
//! right-hand side over a fixed-size state vector (the rotation axis is in [`super::robot`]).
//!
//! The slider and the arm are coupled through the arm's inertia. Eliminating q'' gives
//! (m_s + m_a - sum Gamma_i^2) S'' = F_drive + sum_i Gamma_i (2 zeta w_i q_i' + w_i^2 q_i),
//! which splits without an algebraic loop: the Drive carries the residual arm mass
//! m_a - sum Gamma_i^2 as a payload and takes F_base = sum_i Gamma_i (2 zeta w_i q_i' + w_i^2 q_i)
//! — a function of the arm's states only — as an input; the Arm takes S'' as an input.

use super::arm::Modal;
use super::friction::{self, Mode, Slip, Switches};
use super::motion::{Command, ShaperMode};
use super::params::{
    Motor, ParamError, Params, Servo, ServoControl, Supply, SupplyMode, MAX_MODES,
};
use super::scalar::Scalar;
use super::servo::{self, Action, Digital, Gains, Measured, Reference, Sampling};
pub use super::state::{ix, State, NOMINALS, NX};
use super::turning::{self, Free, Share};
use super::{pmsm, screw, supply};

/// Where a state sits in a state vector: the public order ([`ix`]) or the packed order the
/// integrator works in.
pub(crate) trait Layout {
    /// Index of the state whose public index is `i`.
    fn at(i: usize) -> usize;
    /// Index of q_i.
    #[inline(always)]
    fn q(i: usize) -> usize {
        Self::at(ix::Q + i)
    }
    /// Index of q_i'.
    #[inline(always)]
    fn qd(i: usize) -> usize {
        Self::at(ix::QD + i)
    }
}

/// The public state order ([`ix`]).
pub(crate) struct Public;

impl Layout for Public {
    #[inline(always)]
    fn at(i: usize) -> usize {
        i
    }
}

/// The integrator's order: the servo integrators, the drive states, then (q_i, q_i') pairs,
/// so that the states in use are contiguous for every variant, supply mode and number of
/// modes ([`Model::packed_active`]): System 3..9+2n (servo 0..9+2n), Drive 3..9 (servo 0..9),
/// Arm 9..9+2n. Outside the servo mode the integrator sees exactly the states it saw before
/// the servo existed.
pub(crate) struct Packed;

impl Layout for Packed {
    #[inline(always)]
    fn at(i: usize) -> usize {
        packed_index(i)
    }
}

/// Index in the packed order ([`Packed`]) of the state whose public index is `i`. The rotation
/// axis's states come last, where none of these variants integrates (Robot and Axes have a
/// layout of their own, [`super::turning::Layout`]).
const fn packed_index(i: usize) -> usize {
    if i < ix::Z_D {
        i + 3
    } else if i < ix::Q {
        i - ix::Z_D
    } else if i < ix::QD {
        ix::Q + 2 * (i - ix::Q)
    } else if i < ix::ROT_I_A {
        ix::Q + 2 * (i - ix::QD) + 1
    } else {
        i
    }
}

/// Public index of each packed position: `PUBLIC_INDEX[Packed::at(i)] == i`.
pub(crate) const PUBLIC_INDEX: [usize; NX] = {
    let mut p = [0; NX];
    let mut i = 0;
    while i < NX {
        p[packed_index(i)] = i;
        i += 1;
    }
    p
};

/// `x` (public order) in the packed order.
pub(crate) fn pack(x: &State) -> State {
    let mut p = [0.0; NX];
    for (i, v) in x.iter().enumerate() {
        p[Packed::at(i)] = *v;
    }
    p
}

/// Which part of the machine a model holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variant {
    /// Motor, screw and slider; the arm's force is an input, its residual mass a payload.
    Drive,
    /// The arm alone, driven by the base acceleration.
    Arm,
    /// Everything, coupled.
    System,
    /// The whole robot: both axes, the frame, the slider at radius r0 + S, the arm.
    Robot,
    /// Both axes, the frame, the screw and the slider; the arm's reaction is an input, its
    /// rigid-body share a payload.
    Axes,
}

/// Inputs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs<T = f64> {
    /// Phase voltages in the external supply mode [V].
    pub u: [T; 3],
    /// External force on the slider [N] (Drive: the arm's force F_arm).
    pub force: T,
    /// Base acceleration [m/s^2] (Arm only).
    pub base_a: T,
    /// Servo position command [m] (profile external).
    pub x_ref: T,
    /// Servo speed command, rotor [rad/s] (speed control).
    pub speed_ref: T,
    /// Servo q-current command [A] (current control).
    pub i_q_ref: T,
    /// Load torque on the rotor [N m]; it opposes positive rotation (Drive and System).
    pub t_load: T,
    /// Motor 1's phase voltages in the external supply mode [V] (Robot and Axes).
    pub rot_u: [T; 3],
    /// Motor 1's servo commands: frame angle [rad], rotor speed [rad/s], q current [A].
    pub rot_x_ref: T,
    pub rot_speed_ref: T,
    pub rot_i_q_ref: T,
    /// The base's acceleration along the arm's axis [m/s^2], the frame's rate [rad/s] and its
    /// angular acceleration [rad/s^2] (Arm only; `base_a` is along the bending direction).
    pub base_a_y: T,
    pub base_omega: T,
    pub base_alpha: T,
    /// The arm's reaction (Axes only): force along its axis [N], moment about the vertical
    /// through the root [N m] and the state-dependent inertia [kg, kg, kg m, kg m, kg m^2]
    /// (see [`super::turning::Wrench`]; the force along the screw is `force`).
    pub arm_f_y: T,
    pub arm_m: T,
    pub arm_inertia: [T; 5],
    /// Force at the arm's tip along the bending direction [N] (FlexibleArm, RPSystem, RPRobot:
    /// a hammer test, a collision).
    pub f_tip: T,
    /// Servo q-current added to the speed loop's output [A] (an outer damping controller's
    /// command), motor 2's and motor 1's.
    pub i_q_ff: T,
    pub rot_i_q_ff: T,
}

/// Everything that is observed from the outside at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs<T = f64> {
    /// Rotor speed [rad/s].
    pub speed: T,
    /// Rotor angle [rad].
    pub theta: T,
    /// Phase currents [A].
    pub i: [T; 3],
    /// Electromagnetic torque [N m].
    pub torque: T,
    /// Slider position [m].
    pub x: T,
    /// Slider speed [m/s].
    pub v: T,
    /// Slider acceleration [m/s^2] (Arm: the base acceleration input).
    pub a: T,
    /// Tip deflection relative to the base [m].
    pub w_tip: T,
    /// Tip deflection contributed by each mode [m].
    pub w_mode: [T; MAX_MODES],
    /// Force the arm's modes put on the base [N] (beyond the residual rigid mass).
    pub f_base: T,
    /// Currents in the rotor frame (amplitude-invariant Park transform) [A].
    pub i_d: T,
    pub i_q: T,
    /// Phase voltages in the rotor frame [V].
    pub u_d: T,
    pub u_q: T,
    /// Phase voltages applied to the winding [V]: the servo inverter's (its dead-time error
    /// included), the supply's or the external ones; 0 in the ideal mode.
    pub u: [T; 3],
    /// Servo position command after shaping [m] (0 outside position control).
    pub x_cmd: T,
    /// Servo following error, command minus slider position [m] (0 outside position control).
    pub error: T,
    /// Motor 1 (Robot and Axes), with the members of motor 2's above; its servo's command and
    /// error are frame angles [rad].
    pub rot: MotorOutputs<T>,
    /// Frame angle [rad], rate [rad/s] and angular acceleration [rad/s^2].
    pub phi: T,
    pub omega_f: T,
    pub alpha_f: T,
    /// The slider's acceleration in the frame: along the screw, r'' - w^2 r, and across it,
    /// r alpha + 2 r' w [m/s^2] (the arm's base accelerations a_x, a_y).
    pub a_x: T,
    pub a_y: T,
    /// The arm's reaction on its root beyond its rigid share (Arm and Robot): force along its
    /// axis [N], moment about the vertical through the root [N m], the state-dependent
    /// inertia (see [`super::turning::Wrench`]).
    pub f_axial: T,
    pub m_base: T,
    pub inertia: [T; 5],
    /// The tip's position in the ground frame [m] (Robot).
    pub tip_x: T,
    pub tip_y: T,
    /// Surface strain at the clamp, (h / 2) sum_i phi_i''(0) q_i [-] (a strain gauge).
    pub strain: T,
    /// The tip's acceleration along the bending direction [m/s^2] (an accelerometer; see
    /// [`super::turning::tip_acceleration`]).
    pub a_tip: T,
    /// The friction force on the slider [N]: the sliding law's, or while the slider is stuck
    /// the force that holds it (0 without friction).
    pub f_fr: T,
    /// The end stops' force on the slider [N] (0 out of contact).
    pub f_stop: T,
    /// 1 while friction holds the slider, else 0.
    pub stuck: T,
    /// The frame bearing's friction torque [N m] and 1 while it holds the frame (Robot, Axes).
    pub t_fr: T,
    pub frame_stuck: T,
}

/// A motor's outputs (motor 1's in [`Outputs::rot`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorOutputs<T = f64> {
    /// Rotor speed [rad/s] and angle [rad].
    pub speed: T,
    pub theta: T,
    /// Phase currents [A].
    pub i: [T; 3],
    /// Electromagnetic torque [N m].
    pub torque: T,
    /// Currents and voltages in the rotor frame [A, V].
    pub i_d: T,
    pub i_q: T,
    pub u_d: T,
    pub u_q: T,
    /// Phase voltages applied to the winding [V] (see [`Outputs::u`]).
    pub u: [T; 3],
    /// The servo's position command after shaping and its following error (position control;
    /// else 0).
    pub x_cmd: T,
    pub error: T,
}

/// The outputs that need no trigonometry, each a function of a few states (and of the servo's
/// command): what a co-simulation step reads ([`Model::kinematic_output`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kinematic {
    /// Rotor speed [rad/s] ([`Outputs::speed`]).
    Speed,
    /// Rotor angle [rad].
    Theta,
    /// Phase current 0, 1, 2 (a, b, c) [A].
    Current(usize),
    /// Slider position [m].
    SliderX,
    /// Slider speed [m/s].
    SliderV,
    /// Tip deflection relative to the base [m].
    TipDeflection,
    /// The tip deflection of mode i (0-based) [m].
    ModeDeflection(usize),
    /// The arm's modes' force on the base [N].
    BaseForce,
    /// The servo's position command after shaping [m].
    ServoCommand,
    /// The servo's following error [m].
    ServoError,
    /// The surface strain at the clamp [-].
    Strain,
}

/// Power flows at one instant [W].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Power {
    /// Electrical power into the stator (the inverter's applied voltages) plus the external
    /// force's and the load torque's power.
    pub input: f64,
    /// Resistive, viscous and modal damping losses.
    pub loss: f64,
}

/// A model variant with its parameters and derived constants.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Which part of the machine this is.
    pub variant: Variant,
    pub(super) params: Params,
    pub(super) modal: Modal,
    /// Added to the supply phase so that it stays continuous when `supply.f` is retuned [rad].
    pub(super) phase_offset: f64,
    pub(super) l_s: f64,
    pub(super) j_total: f64,
    pub(super) ratio: f64,
    /// Mass that S'' multiplies after q'' is eliminated [kg].
    m_eff: f64,
    /// 1 / m_eff, divided once [1/kg].
    inv_m_eff: f64,
    /// Slider mass plus the whole arm [kg] (kinetic energy).
    m_rigid: f64,
    /// Servo gains and limits.
    pub(super) gains: Gains,
    /// The servo's built-in position command.
    pub(super) command: Command,
    /// The rotation axis (Robot and Axes): motor 1's servo gains, command and supply phase
    /// offset [rad], its synchronous inductance [H], the frame's own inertia J0 [kg m^2].
    pub(super) rot_gains: Gains,
    pub(super) rot_command: Command,
    pub(super) rot_phase_offset: f64,
    pub(super) rot_l_s: f64,
    pub(super) j0: f64,
    /// The arm's rigid share the 2 x 2 system of Robot and Axes carries.
    pub(super) share: Share,
    /// Which axes move freely (not held at a speed by the ideal supply).
    pub(super) free: Free,
    /// The integrator's order of Robot and Axes (None: the fixed order [`Packed`]).
    pub(super) layout: Option<turning::Layout>,
    /// The torque-ripple sources on.
    pub(super) ripple: Ripple,
    /// Motor 1's torque-ripple sources (always off: its ripple fields are not variables).
    pub(super) rot_ripple: Ripple,
    /// The sampled drives (`servo.f_sample` > 0 in supply mode servo; None: continuous) and
    /// their discrete states: motor 2's (the translational models' motor) and motor 1's.
    pub(super) sampling: Option<Sampling>,
    pub(super) rot_sampling: Option<Sampling>,
    pub(super) digital: Digital,
    pub(super) rot_digital: Digital,
    /// The friction laws and stops that act (none: the smooth model, computed as before it
    /// had any).
    pub(super) switches: Switches,
}

/// The torque-ripple sources a model runs with, fixed when it is built: each one off (the
/// ideal machine's arithmetic exactly, no added operation) unless its parameter is set. One per
/// motor: the translational models' motor and both of the robot's go through these functions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Ripple {
    /// Flux harmonics motor.psi_5, motor.psi_7.
    flux: bool,
    /// Cogging motor.T_cog.
    cogging: bool,
    /// Amplitude of the dead-time error U_dc t_dead f_sw [V]; 0 off (always outside the servo
    /// mode: only the servo makes its voltages through the model's inverter).
    dead_time: f64,
    /// Current-sensor errors (servo only).
    sensors: bool,
    /// The motor's and the servo's ripple parameters (see [`Motor`], [`Servo`]).
    psi_5: f64,
    psi_7: f64,
    t_cog: f64,
    n_cog: u32,
    i_band: f64,
    i_offset_a: f64,
    i_offset_b: f64,
    i_gain_b: f64,
}

impl Ripple {
    /// The translational motor's (motor 2's) ripple.
    fn new(p: &Params) -> Ripple {
        Ripple::of(&p.supply, &p.motor, &p.servo)
    }

    /// The ripple of one motor with its supply and servo.
    fn of(supply: &Supply, m: &Motor, s: &Servo) -> Ripple {
        let servo = supply.mode == SupplyMode::Servo;
        Ripple {
            flux: m.psi_5 != 0.0 || m.psi_7 != 0.0,
            cogging: m.t_cog != 0.0,
            dead_time: if servo {
                s.u_dc * s.t_dead * s.f_sw
            } else {
                0.0
            },
            sensors: servo && (s.i_offset_a != 0.0 || s.i_offset_b != 0.0 || s.i_gain_b != 0.0),
            psi_5: m.psi_5,
            psi_7: m.psi_7,
            t_cog: m.t_cog,
            n_cog: m.n_cog,
            i_band: s.i_band,
            i_offset_a: s.i_offset_a,
            i_offset_b: s.i_offset_b,
            i_gain_b: s.i_gain_b,
        }
    }

    /// Whether the inverter has a dead-time error.
    pub(super) fn has_dead_time(&self) -> bool {
        self.dead_time > 0.0
    }

    /// The phase currents the servo measures for the true currents `i` [A].
    #[inline(always)]
    pub(super) fn measured_currents<T: Scalar>(&self, i: [T; 3]) -> [T; 3] {
        if self.sensors {
            servo::measured_currents(self.i_offset_a, self.i_offset_b, self.i_gain_b, &i)
        } else {
            i
        }
    }

    /// The voltages the inverter applies for the servo's command `u` [V] with the phase
    /// currents `i`: the command less the dead-time error when there is one.
    #[inline(always)]
    pub(super) fn inverter_voltages<T: Scalar>(&self, u: [T; 3], i: &[T; 3]) -> [T; 3] {
        if self.dead_time > 0.0 {
            let err = servo::dead_time_error(self.dead_time, self.i_band, i);
            [0, 1, 2].map(|k| u[k] + err[k])
        } else {
            u
        }
    }

    /// -d psi_k / d theta_e / psi_f of each phase at the electrical angle whose sin, cos per
    /// phase are `sin_k`, `cos_k`: `sin_k` itself for the sine machine, with the flux
    /// harmonics when they are on ([`pmsm::harmonic_slope`]).
    #[inline(always)]
    pub(super) fn flux_slope<T: Scalar>(&self, sin_k: [T; 3], cos_k: &[T; 3]) -> [T; 3] {
        if self.flux {
            pmsm::harmonic_slope(self.psi_5, self.psi_7, sin_k[0], cos_k[0], &sin_k)
        } else {
            sin_k
        }
    }

    /// The magnetic torque on the rotor [N m]: the electromagnetic torque `t_e` plus the
    /// cogging torque at the rotor angle `theta` when there is one.
    #[inline(always)]
    pub(super) fn magnetic_torque<T: Scalar>(&self, t_e: T, theta: T) -> T {
        if self.cogging {
            t_e + pmsm::cogging_torque(self.t_cog, self.n_cog, theta)
        } else {
            t_e
        }
    }

    /// The cogging (reluctance) energy at the rotor angle `theta` [J]; 0 without cogging.
    pub(super) fn cogging_energy(&self, theta: f64) -> f64 {
        if self.cogging {
            pmsm::cogging_energy(self.t_cog, self.n_cog, theta)
        } else {
            0.0
        }
    }
}

impl Model {
    /// A model of `variant` with parameters `params`, checked, the servo's shaper tuned to
    /// `mode`. Which mode that is the builder decides ([`super::build::model`] tunes it as
    /// `servo.shaper_tuning` says, linearizing a first model for the closed-loop tuning).
    pub fn new(variant: Variant, params: Params, mode: ShaperMode) -> Result<Model, ParamError> {
        Self::with_modes(variant, params, [mode, mode])
    }

    /// A model as [`Model::new`] with the translational servo's shaper tuned to `modes[0]` and
    /// the rotation servo's to `modes[1]` (Robot and Axes).
    pub fn with_modes(
        variant: Variant,
        params: Params,
        modes: [ShaperMode; 2],
    ) -> Result<Model, ParamError> {
        params.validate()?;
        let modal = Modal::new(&params.arm);
        let share = match variant {
            Variant::Axes => Share {
                m_x: params.slider.m_payload,
                m_y: params.payload.m,
                s: params.payload.s,
                j: params.payload.j,
            },
            _ => Share {
                m_x: modal.residual_mass(),
                m_y: modal.total_mass(),
                s: modal.residual_first_moment(),
                j: modal.residual_second_moment(),
            },
        };
        let (m_eff, m_rigid) = match variant {
            Variant::Drive => {
                let m = params.slider.m + params.slider.m_payload;
                (m, m)
            }
            Variant::System => (
                params.slider.m + modal.residual_mass(),
                params.slider.m + modal.total_mass(),
            ),
            Variant::Arm => (0.0, 0.0),
            // The whole arm as rigid for the servo's tuning rule, as in System (RPAxes carries
            // its mass as payload.m, so both tune alike).
            Variant::Robot | Variant::Axes => {
                (params.slider.m + share.m_x, params.slider.m + share.m_y)
            }
        };
        let x0 = params.motor.theta0 / params.screw_ratio();
        let rot = &params.rot;
        let phi0 = rot.motor.theta0 / rot.gear_ratio;
        let j0 = params.frame_inertia();
        // Motor 1's speed loop sees its rotor and the frame with the slider and the arm's
        // rigid share at the start radius, through the reducer.
        let r_start = params.slider.r0 + x0;
        let j_frame = j0 + (params.slider.m + share.m_y) * r_start * r_start + share.j;
        let rot_gains = Gains::for_motor(
            &rot.servo,
            &rot.motor,
            j_frame / (rot.gear_ratio * rot.gear_ratio),
        );
        let rotating = matches!(variant, Variant::Robot | Variant::Axes);
        let free = Free {
            translation: params.supply.mode != SupplyMode::Ideal,
            rotation: rot.supply.mode != SupplyMode::Ideal,
        };
        let layout = rotating.then(|| {
            turning::Layout::new(&turning::used_states(&params, variant == Variant::Robot))
        });
        let slider_free = variant != Variant::Arm && free.translation;
        let switches = Switches {
            slider_friction: slider_free && params.slider.friction.is_on(),
            stops: slider_free && params.slider.stops.on,
            frame_friction: rotating && free.rotation && rot.friction.is_on(),
        };
        Ok(Model {
            gains: Gains::new(&params, m_rigid),
            command: Command::new(&params.servo, modes[0], x0),
            rot_gains,
            rot_command: Command::new(&rot.servo, modes[1], phi0),
            rot_phase_offset: 0.0,
            rot_l_s: rot.motor.l - rot.motor.m,
            j0,
            share,
            free,
            layout,
            variant,
            l_s: params.l_s(),
            j_total: params.j_total(),
            ratio: params.screw_ratio(),
            m_eff,
            inv_m_eff: 1.0 / m_eff,
            m_rigid,
            phase_offset: 0.0,
            modal,
            ripple: Ripple::new(&params),
            rot_ripple: Ripple::of(&rot.supply, &rot.motor, &rot.servo),
            sampling: (variant != Variant::Arm && params.supply.mode == SupplyMode::Servo)
                .then(|| Sampling::of(&params.servo))
                .flatten(),
            rot_sampling: (rotating && rot.supply.mode == SupplyMode::Servo)
                .then(|| Sampling::of(&rot.servo))
                .flatten(),
            digital: Digital::default(),
            rot_digital: Digital::default(),
            switches,
            params,
        })
    }

    /// The same model with every torque-ripple source off ([`Params::without_ripple`]) and the
    /// continuous servo in place of a sampled one (its loops as the continuous PIs they map):
    /// the ideal machine the linear analysis linearizes.
    pub fn without_ripple(&self) -> Model {
        let mut m = self.clone();
        m.sampling = None;
        m.rot_sampling = None;
        m.params = self.params.without_ripple();
        m.ripple = Ripple::new(&m.params);
        let r = &m.params.rot;
        m.rot_ripple = Ripple::of(&r.supply, &r.motor, &r.servo);
        m
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The arm's modal data.
    pub fn modal(&self) -> &Modal {
        &self.modal
    }

    pub(super) fn has_drive(&self) -> bool {
        self.variant != Variant::Arm
    }

    pub(super) fn has_arm(&self) -> bool {
        matches!(
            self.variant,
            Variant::Arm | Variant::System | Variant::Robot
        )
    }

    /// Whether the model has the rotation axis (Robot and Axes).
    pub fn has_rotation(&self) -> bool {
        matches!(self.variant, Variant::Robot | Variant::Axes)
    }

    pub(super) fn ideal(&self) -> bool {
        self.has_drive() && self.params.supply.mode == SupplyMode::Ideal
    }

    pub(super) fn servo(&self) -> bool {
        self.has_drive() && self.params.supply.mode == SupplyMode::Servo
    }

    pub(super) fn rot_ideal(&self) -> bool {
        self.has_rotation() && self.params.rot.supply.mode == SupplyMode::Ideal
    }

    pub(super) fn rot_servo(&self) -> bool {
        self.has_rotation() && self.params.rot.supply.mode == SupplyMode::Servo
    }

    /// Motor 1's servo gains and limits (Robot and Axes).
    pub fn rot_servo_gains(&self) -> &Gains {
        &self.rot_gains
    }

    /// Motor 1's servo command (Robot and Axes).
    pub fn rot_command(&self) -> &Command {
        &self.rot_command
    }

    /// The arm's rigid share the drive carries (Robot and Axes).
    pub fn share(&self) -> &Share {
        &self.share
    }

    /// The servo's gains and limits.
    pub fn servo_gains(&self) -> &Gains {
        &self.gains
    }

    /// The servo's built-in command.
    pub fn command(&self) -> &Command {
        &self.command
    }

    /// The first time after `t` [s] where the equations change in time without warning in the
    /// state: the end of the V/f ramp, the phase boundaries of the servo's shaped move (time
    /// events for model exchange; co-simulation steps land on them instead of stepping across).
    pub fn next_time_event(&self, t: f64) -> Option<f64> {
        if !self.has_drive() {
            return None;
        }
        let earliest = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        let samples = earliest(
            self.sampling.map(|s| s.instant(self.digital.k)),
            self.rot_sampling.map(|s| s.instant(self.rot_digital.k)),
        );
        earliest(self.next_command_event(t), samples)
    }

    /// The next time event after `t` [s] of the supplies and the servos' commands (the model's
    /// time events but the sampled drives' samples).
    pub(crate) fn next_command_event(&self, t: f64) -> Option<f64> {
        let events = |s: &super::params::Supply, gains: &Gains, command: &Command| match s.mode {
            SupplyMode::Ramp => (t < s.t_ramp * (1.0 - 1e-12)).then_some(s.t_ramp),
            SupplyMode::Servo if gains.control == ServoControl::Position => {
                command.next_event_after(t)
            }
            _ => None,
        };
        let translation = events(&self.params.supply, &self.gains, &self.command);
        if !self.has_rotation() {
            return translation;
        }
        let rotation = events(&self.params.rot.supply, &self.rot_gains, &self.rot_command);
        match (translation, rotation) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The first time event after `t` [s] ([`Model::next_time_event`]) with the samples at or
    /// after `horizon` [s] left out (a co-simulation call runs those at its next start).
    pub(crate) fn next_event_before(&self, t: f64, horizon: f64) -> Option<f64> {
        if !self.sampled() {
            return self.next_time_event(t);
        }
        let samples = self.next_sample().filter(|s| *s < horizon);
        match (self.next_command_event(t), samples) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Whether a drive is sampled (`servo.f_sample` > 0 on a motor in supply mode servo).
    pub fn sampled(&self) -> bool {
        self.sampling.is_some() || self.rot_sampling.is_some()
    }

    /// The next sample of the sampled drives not yet run [s] (None: no drive is sampled).
    pub fn next_sample(&self) -> Option<f64> {
        let a = self.sampling.map(|s| s.instant(self.digital.k));
        let b = self.rot_sampling.map(|s| s.instant(self.rot_digital.k));
        match (a, b) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The sampled drives' discrete states: motor 2's, motor 1's.
    pub fn digital(&self) -> [Digital; 2] {
        [self.digital, self.rot_digital]
    }

    /// Restores the sampled drives' discrete states.
    pub fn set_digital(&mut self, d: [Digital; 2]) {
        [self.digital, self.rot_digital] = d;
    }

    /// Runs the samples of the sampled drives that are due at `t` [s] and not yet run, with the
    /// state `x` and `inputs` at `t` (the last one due, once, if several are: a time that jumped
    /// over samples); returns whether one ran. Each reads the measured currents, the encoder's
    /// angle and speed and the references at `t` ([`servo::sample`]).
    pub fn run_samples(&mut self, t: f64, x: &State, inputs: &Inputs) -> bool {
        let mut ran = false;
        if let Some(s) = self.sampling {
            if let Some(k) = s.last_due(t).filter(|k| *k >= self.digital.k) {
                self.digital.k = k;
                let i = self
                    .ripple
                    .measured_currents(Self::currents::<f64, Public>(x));
                let m = servo::Sample {
                    i,
                    theta: self.rotor_angle::<f64, Public>(x),
                    omega: x[ix::OMEGA],
                };
                let (x_cmd, v_cmd) = self.position_command(t, inputs);
                let r = Reference {
                    theta: x_cmd * self.ratio,
                    omega_ff: v_cmd * self.ratio,
                    omega: inputs.speed_ref,
                    i_q: inputs.i_q_ref,
                    i_q_ff: inputs.i_q_ff,
                };
                servo::sample(&self.gains, &s, &mut self.digital, &m, &r);
                ran = true;
            }
        }
        if let Some(s) = self.rot_sampling {
            if let Some(k) = s.last_due(t).filter(|k| *k >= self.rot_digital.k) {
                self.rot_digital.k = k;
                let n_g = self.params.rot.gear_ratio;
                let (i_a, i_b) = (x[ix::ROT_I_A], x[ix::ROT_I_B]);
                let i = self.rot_ripple.measured_currents([i_a, i_b, -i_a - i_b]);
                let m = servo::Sample {
                    i,
                    theta: x[ix::PHI] * n_g,
                    omega: x[ix::FRAME_W] * n_g,
                };
                let (x_cmd, v_cmd) = match self.rot_command.at(t) {
                    Some(c) => c,
                    None => (inputs.rot_x_ref, 0.0),
                };
                let r = Reference {
                    theta: x_cmd * n_g,
                    omega_ff: v_cmd * n_g,
                    omega: inputs.rot_speed_ref,
                    i_q: inputs.rot_i_q_ref,
                    i_q_ff: inputs.rot_i_q_ff,
                };
                servo::sample(&self.rot_gains, &s, &mut self.rot_digital, &m, &r);
                ran = true;
            }
        }
        ran
    }

    /// The state at t = 0: at rest with the screw relaxed at theta0, or, for the ideal start,
    /// the base already at speed with the modes given the matching velocity step.
    pub fn initial_state(&self) -> State {
        let mut x = [0.0; NX];
        if self.has_drive() {
            x[ix::X] = self.params.motor.theta0 / self.ratio;
        }
        if self.has_rotation() {
            let rot = &self.params.rot;
            x[ix::PHI] = rot.motor.theta0 / rot.gear_ratio;
            let v = self.ideal().then(|| self.params.synchronous_base_speed());
            let w = self
                .rot_ideal()
                .then(|| self.params.synchronous_frame_speed());
            self.step_axes(&mut x, v, w);
            return x;
        }
        if self.ideal() {
            self.step_base_speed(&mut x, self.params.synchronous_base_speed());
        }
        if self.variant == Variant::Arm {
            self.step_base_speed(&mut x, self.params.arm.v0);
        }
        x
    }

    /// Changes the base speed to `v` [m/s] instantly: an impulse of base acceleration, which
    /// leaves q unchanged and gives q_i' the jump -Gamma_i (v - v_old).
    fn step_base_speed(&self, x: &mut State, v: f64) {
        let dv = if self.has_drive() { v - x[ix::V] } else { v };
        if self.has_drive() {
            x[ix::V] = v;
            x[ix::OMEGA] = self.ratio * v;
            x[ix::TWIST] = 0.0;
        }
        if self.has_arm() {
            for i in 0..self.modal.n {
                x[ix::QD + i] -= self.modal.gamma[i] * dv;
            }
        }
    }

    /// Retunes the supply frequency to `f` [Hz] at time `t`, keeping the supply phase
    /// continuous; in the ideal mode the base speed steps to the new synchronous speed.
    pub fn set_supply_frequency(&mut self, t: f64, x: &mut State, f: f64) {
        let old = supply::phase(&self.params.supply, t) + self.phase_offset;
        self.params.supply.f = f;
        self.phase_offset = old - supply::phase(&self.params.supply, t);
        if self.ideal() {
            if self.has_rotation() {
                self.step_axes(x, Some(self.params.synchronous_base_speed()), None);
            } else {
                self.step_base_speed(x, self.params.synchronous_base_speed());
            }
        }
    }

    /// Retunes motor 1's supply frequency to `f` [Hz] at time `t` (Robot and Axes), as
    /// [`Model::set_supply_frequency`] does motor 2's.
    pub fn set_rot_supply_frequency(&mut self, t: f64, x: &mut State, f: f64) {
        let old = supply::phase(&self.params.rot.supply, t) + self.rot_phase_offset;
        self.params.rot.supply.f = f;
        self.rot_phase_offset = old - supply::phase(&self.params.rot.supply, t);
        if self.rot_ideal() {
            self.step_axes(x, None, Some(self.params.synchronous_frame_speed()));
        }
    }

    /// Motor 1's supply phase offset [rad] (part of the saved state).
    pub fn rot_phase_offset(&self) -> f64 {
        self.rot_phase_offset
    }

    /// Restores a saved phase offset of motor 1's supply [rad].
    pub fn set_rot_phase_offset(&mut self, offset: f64) {
        self.rot_phase_offset = offset;
    }

    /// Retunes motor 1's amplitude rule k_u [-].
    pub fn set_rot_supply_amplitude_rule(&mut self, k_u: f64) {
        self.params.rot.supply.k_u = k_u;
    }

    /// Offset added to the supply phase after retuning [rad] (part of the saved state).
    pub fn phase_offset(&self) -> f64 {
        self.phase_offset
    }

    /// Restores a saved supply phase offset [rad].
    pub fn set_phase_offset(&mut self, offset: f64) {
        self.phase_offset = offset;
    }

    /// Retunes the amplitude rule k_u [-].
    pub fn set_supply_amplitude_rule(&mut self, k_u: f64) {
        self.params.supply.k_u = k_u;
    }

    /// The states the integrator works on, in the packed order ([`Packed`]).
    pub(crate) fn packed_active(&self) -> std::ops::Range<usize> {
        if let Some(l) = &self.layout {
            return 0..l.active;
        }
        let modes = ix::Q..ix::Q + 2 * self.modal.n;
        let first = if self.servo() { 0 } else { 3 };
        match self.variant {
            Variant::Drive => first..ix::Q,
            Variant::Arm => modes,
            Variant::System => first..modes.end,
            Variant::Robot | Variant::Axes => unreachable!("Robot and Axes have a layout"),
        }
    }

    /// `x` (public order) in the integrator's order.
    pub(crate) fn pack(&self, x: &State) -> State {
        match &self.layout {
            Some(l) => l.pack(x),
            None => pack(x),
        }
    }

    /// The public index of each of the integrator's positions.
    pub(crate) fn public_index(&self) -> &[usize; NX] {
        match &self.layout {
            Some(l) => &l.public,
            None => &PUBLIC_INDEX,
        }
    }

    /// Sum of Gamma_i (2 zeta w_i q_i' + w_i^2 q_i): the modes' force on the base [N].
    fn modal_force<T: Scalar, L: Layout>(&self, x: &[T; NX]) -> T {
        let m = &self.modal;
        let mut f = T::cst(0.0);
        for i in 0..m.n {
            let w = m.omega[i];
            f += x[L::qd(i)] * (m.gamma[i] * 2.0 * m.zeta * w) + x[L::q(i)] * (m.gamma[i] * w * w);
        }
        f
    }

    #[inline(always)]
    fn currents<T: Scalar, L: Layout>(x: &[T; NX]) -> [T; 3] {
        let (i_a, i_b) = (x[L::at(ix::I_A)], x[L::at(ix::I_B)]);
        [i_a, i_b, -i_a - i_b]
    }

    #[inline(always)]
    fn rotor_angle<T: Scalar, L: Layout>(&self, x: &[T; NX]) -> T {
        x[L::at(ix::TWIST)] + x[L::at(ix::X)] * self.ratio
    }

    /// The servo's position command [m] and its speed [m/s] at `t`: the built-in shaped move,
    /// or the input `servo.x_ref` without feed-forward (its rate is not known).
    #[inline(always)]
    fn position_command<T: Scalar>(&self, t: f64, inputs: &Inputs<T>) -> (T, T) {
        match self.command.at(t) {
            Some((x, v)) => (T::cst(x), T::cst(v)),
            None => (inputs.x_ref, T::cst(0.0)),
        }
    }

    /// The servo controller's action at (`t`, `x`) with `inputs`; `sin_k`, `cos_k` of the
    /// electrical angle, `i` the phase currents.
    #[inline(always)]
    fn servo_action<T: Scalar, L: Layout>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        i: [T; 3],
        sin_k: [T; 3],
        cos_k: [T; 3],
    ) -> Action<T> {
        let (x_cmd, v_cmd) = self.position_command(t, inputs);
        let i = self.ripple.measured_currents(i);
        let m = Measured {
            i,
            sin_k,
            cos_k,
            omega: x[L::at(ix::OMEGA)],
            theta: self.rotor_angle::<T, L>(x),
            z: [ix::Z_D, ix::Z_Q, ix::Z_W].map(|k| x[L::at(k)]),
        };
        let r = Reference {
            theta: x_cmd * self.ratio,
            omega_ff: v_cmd * self.ratio,
            omega: inputs.speed_ref,
            i_q: inputs.i_q_ref,
            i_q_ff: inputs.i_q_ff,
        };
        servo::control(&self.gains, &m, &r)
    }

    /// The voltages the inverter applies for the servo's command `u` [V] with the phase
    /// currents `i` ([`Ripple::inverter_voltages`]).
    #[inline(always)]
    fn inverter_voltages<T: Scalar>(&self, u: [T; 3], i: &[T; 3]) -> [T; 3] {
        self.ripple.inverter_voltages(u, i)
    }

    /// The flux slope of each phase ([`Ripple::flux_slope`]).
    #[inline(always)]
    fn flux_slope<T: Scalar>(&self, sin_k: [T; 3], cos_k: &[T; 3]) -> [T; 3] {
        self.ripple.flux_slope(sin_k, cos_k)
    }

    /// The magnetic torque on the rotor [N m] ([`Ripple::magnetic_torque`]).
    #[inline(always)]
    fn magnetic_torque<T: Scalar>(&self, t_e: T, theta: T) -> T {
        self.ripple.magnetic_torque(t_e, theta)
    }

    /// The servo controller's action at (`t`, `x`) with `inputs` (None outside the servo mode).
    pub fn servo_action_at(&self, t: f64, x: &State, inputs: &Inputs) -> Option<Action<f64>> {
        self.servo().then(|| {
            let pp = f64::from(self.params.motor.p);
            let (sin_k, cos_k) = pmsm::phase_sin_cos(self.rotor_angle::<f64, Public>(x) * pp);
            let i = Self::currents::<f64, Public>(x);
            self.servo_action::<f64, Public>(t, x, inputs, i, sin_k, cos_k)
        })
    }

    /// Phase voltages [V] at (`t`, `x`): the supply's, or the servo inverter's.
    fn phase_voltages(&self, t: f64, x: &State, inputs: &Inputs) -> [f64; 3] {
        if self.sampling.is_some() {
            return self.inverter_voltages(self.digital.applied, &Self::currents::<f64, Public>(x));
        }
        match self.servo_action_at(t, x, inputs) {
            Some(a) => self.inverter_voltages(a.u, &Self::currents::<f64, Public>(x)),
            None => {
                let p = &self.params;
                supply::voltages(&p.supply, p.motor.psi_f, t, self.phase_offset, &inputs.u)
            }
        }
    }

    /// The right-hand side: `dx` = dx/dt at (`t`, `x`) with `inputs`, in the mode of friction
    /// and stops the state implies ([`Model::implied_mode`]).
    pub fn rhs(&self, t: f64, x: &State, inputs: &Inputs, dx: &mut State) {
        self.rhs_t(t, x, inputs, dx)
    }

    /// The right-hand side in any [`Scalar`] (with [`super::scalar::Dual`]: its directional
    /// derivative), in the mode the state's values imply.
    pub fn rhs_t<T: Scalar>(&self, t: f64, x: &[T; NX], inputs: &Inputs<T>, dx: &mut [T; NX]) {
        let mode = self.implied_mode_t(t, x, inputs);
        self.rhs_in_mode(&mode, t, x, inputs, dx)
    }

    /// The right-hand side with the friction and stops in `mode` (held fixed, as between
    /// events: the equations are smooth in the state).
    pub fn rhs_in_mode<T: Scalar>(
        &self,
        mode: &Mode,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        dx: &mut [T; NX],
    ) {
        if self.layout.is_some() {
            return self.robot_rhs(t, x, inputs, mode, dx, &turning::PUBLIC);
        }
        self.rhs_in::<T, Public>(t, x, inputs, mode, dx)
    }

    /// The right-hand side on states in the packed order ([`Packed`]): what the integrator
    /// calls. Writes the derivatives of the states in [`Model::packed_active`] only.
    pub(crate) fn rhs_packed(
        &self,
        t: f64,
        x: &State,
        inputs: &Inputs,
        mode: &Mode,
        dx: &mut State,
    ) {
        match &self.layout {
            None => self.rhs_in::<f64, Packed>(t, x, inputs, mode, dx),
            Some(l) => self.robot_rhs(t, x, inputs, mode, dx, &l.at),
        }
    }

    /// The right-hand side in layout `L`.
    #[inline(always)]
    fn rhs_in<T: Scalar, L: Layout>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
        dx: &mut [T; NX],
    ) {
        let a = if self.has_drive() {
            self.drive_rhs::<T, L>(t, x, inputs, mode, dx)
        } else {
            inputs.base_a
        };
        if self.variant == Variant::Arm && Self::turning(inputs) {
            self.turning_arm_rhs::<T, L>(x, inputs, dx);
        } else if self.has_arm() {
            self.arm_rhs::<T, L>(x, a, inputs.f_tip, dx);
        }
    }

    /// Whether the lone arm's base turns or accelerates along the arm (any of base.a_y,
    /// base.omega, base.alpha not exactly zero, derivatives included): else its equations are
    /// the translational ones, computed as before to the bit.
    #[inline(always)]
    pub(super) fn turning<T: Scalar>(inputs: &Inputs<T>) -> bool {
        !(inputs.base_a_y.is_zero() && inputs.base_omega.is_zero() && inputs.base_alpha.is_zero())
    }

    /// The lone arm on a turning base: q'' = g + Lambda alpha + a_y H q - Gamma a_x
    /// ([`turning::ArmTerms`]).
    #[inline(always)]
    fn turning_arm_rhs<T: Scalar, L: Layout>(
        &self,
        x: &[T; NX],
        inputs: &Inputs<T>,
        dx: &mut [T; NX],
    ) {
        let (q, qd) = self.modal_state::<T, L>(x);
        let data = self.arm_data();
        let terms = turning::ArmTerms::new(&data, &q, &qd, inputs.base_omega, inputs.f_tip);
        let qdd =
            terms.modal_accelerations(&data, inputs.base_a, inputs.base_a_y, inputs.base_alpha);
        for i in 0..self.modal.n {
            dx[L::q(i)] = qd[i];
            dx[L::qd(i)] = qdd[i];
        }
    }

    /// The modal coordinates and velocities in layout `L`.
    #[inline(always)]
    pub(super) fn modal_state<T: Scalar, L: Layout>(
        &self,
        x: &[T; NX],
    ) -> ([T; MAX_MODES], [T; MAX_MODES]) {
        let mut q = [T::cst(0.0); MAX_MODES];
        let mut qd = [T::cst(0.0); MAX_MODES];
        for i in 0..self.modal.n {
            q[i] = x[L::q(i)];
            qd[i] = x[L::qd(i)];
        }
        (q, qd)
    }

    /// The arm's data for a turning base.
    pub(super) fn arm_data(&self) -> turning::ArmData<'_> {
        let m = &self.modal;
        turning::ArmData {
            n: m.n,
            omega: &m.omega,
            zeta: m.zeta,
            gamma: &m.gamma,
            lambda: &m.lambda,
            g: &m.g,
            h: &m.h,
            first_moment: m.first_moment(),
            phi_tip: &m.phi_tip,
            p: &m.p,
            length: m.length,
        }
    }

    /// Slider acceleration from the screw, the viscous friction, the external force, (System)
    /// the modes' force `modal` (see [`Model::modal_force`]) and the friction and stops in
    /// `mode`; not for the ideal start. Zero while friction holds the slider.
    #[inline(always)]
    fn slider_acceleration<T: Scalar, L: Layout>(
        &self,
        x: &[T; NX],
        inputs: &Inputs<T>,
        modal: Option<T>,
        mode: &Mode,
    ) -> T {
        let force = self.slider_force::<T, L>(x, inputs, modal, mode);
        let sw = &self.switches;
        if !sw.slider_friction {
            return force * self.inv_m_eff;
        }
        if mode.slider == Slip::Stuck {
            return T::cst(0.0);
        }
        let f = &self.params.slider.friction;
        (force + friction::sliding_force(f, mode.slider, x[L::at(ix::V)])) * self.inv_m_eff
    }

    /// The force on the slider from everything but its friction (guide and nut) [N]: the
    /// screw, the viscous loss, the external force, (System) the modes' force `modal` and the
    /// stops in `mode`. While the slider is stuck this is F_a, the force its friction holds.
    #[inline(always)]
    fn slider_force<T: Scalar, L: Layout>(
        &self,
        x: &[T; NX],
        inputs: &Inputs<T>,
        modal: Option<T>,
        mode: &Mode,
    ) -> T {
        let p = &self.params;
        let mut force = screw::nut_force(self.ratio, p.screw.k, x[L::at(ix::TWIST)])
            - x[L::at(ix::V)] * p.slider.r_f
            + inputs.force;
        if let Some(f) = modal {
            force += f;
        }
        if self.switches.stops {
            force += friction::stop_force(
                &p.slider.stops,
                mode.contact,
                x[L::at(ix::X)],
                x[L::at(ix::V)],
            );
        }
        force
    }

    /// The force the rest of the machine puts on the slider beside its friction (see
    /// [`Model::slider_force`]), in the public order (the translational models).
    #[inline(always)]
    pub(super) fn translational_held_force<T: Scalar>(
        &self,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
    ) -> T {
        let modal = self.arm_force::<T, Public>(x, inputs);
        self.slider_force::<T, Public>(x, inputs, modal, mode)
    }

    /// The arm's force on the base where there is an arm (System), else None: the modes'
    /// force and a tip force's share ([`Model::tip_force_share`]).
    #[inline(always)]
    fn arm_force<T: Scalar, L: Layout>(&self, x: &[T; NX], inputs: &Inputs<T>) -> Option<T> {
        self.has_arm()
            .then(|| self.tip_force_share(self.modal_force::<T, L>(x), inputs.f_tip))
    }

    /// `modal` plus what a force `f_tip` at the tip puts on the base of an arm that does not
    /// turn, F_tip (1 - sum Gamma_i phi_i(L)): the force itself less what its modal forces
    /// phi_i(L) F_tip take into the modes (elimination of q'' from the slider's equation
    /// (m_s + m_a + M_t) S'' + Gamma.q'' = F + F_tip). No force leaves `modal` as it is.
    #[inline(always)]
    fn tip_force_share<T: Scalar>(&self, modal: T, f_tip: T) -> T {
        if f_tip.is_zero() {
            modal
        } else {
            modal + f_tip * (1.0 - self.modal.tip_participation())
        }
    }

    /// Drive states' derivatives; returns the slider acceleration.
    #[inline(always)]
    fn drive_rhs<T: Scalar, L: Layout>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
        dx: &mut [T; NX],
    ) -> T {
        let p = &self.params;
        let zero = T::cst(0.0);
        let v = x[L::at(ix::V)];
        dx[L::at(ix::X)] = v;
        if !self.servo() {
            for k in [ix::Z_D, ix::Z_Q, ix::Z_W] {
                dx[L::at(k)] = zero;
            }
        }
        if self.ideal() {
            for k in [ix::I_A, ix::I_B, ix::TWIST, ix::OMEGA, ix::V] {
                dx[L::at(k)] = zero;
            }
            return zero;
        }
        let omega = x[L::at(ix::OMEGA)];
        let twist = x[L::at(ix::TWIST)];
        let i = Self::currents::<T, L>(x);
        let pp = f64::from(p.motor.p);
        let theta = self.rotor_angle::<T, L>(x);
        let (sin_k, cos_k) = pmsm::phase_sin_cos(theta * pp);
        let slope = self.flux_slope(sin_k, &cos_k);
        let e = pmsm::back_emf(pp, p.motor.psi_f, omega, &slope);
        let u = if self.sampling.is_some() {
            for k in [ix::Z_D, ix::Z_Q, ix::Z_W] {
                dx[L::at(k)] = zero;
            }
            self.inverter_voltages(self.digital.applied.map(T::cst), &i)
        } else if self.servo() {
            let act = self.servo_action::<T, L>(t, x, inputs, i, sin_k, cos_k);
            dx[L::at(ix::Z_D)] = act.dz[0];
            dx[L::at(ix::Z_Q)] = act.dz[1];
            dx[L::at(ix::Z_W)] = act.dz[2];
            self.inverter_voltages(act.u, &i)
        } else {
            supply::voltages(&p.supply, p.motor.psi_f, t, self.phase_offset, &inputs.u)
        };
        let di = pmsm::current_derivatives(&u, &i, &e, p.motor.r, self.l_s);
        let t_e = self.magnetic_torque(pmsm::torque(pp, p.motor.psi_f, &i, &slope), theta);
        // Subtracting a zero load leaves every bit as it was (x - 0 = x, -0 included).
        let t_m = t_e - inputs.t_load;
        dx[L::at(ix::I_A)] = di[0];
        dx[L::at(ix::I_B)] = di[1];
        dx[L::at(ix::OMEGA)] =
            screw::rotor_acceleration(self.j_total, t_m, p.motor.r_b, omega, p.screw.k, twist);
        dx[L::at(ix::TWIST)] = screw::twist_rate(omega, self.ratio, v);
        let a =
            self.slider_acceleration::<T, L>(x, inputs, self.arm_force::<T, L>(x, inputs), mode);
        dx[L::at(ix::V)] = a;
        a
    }

    /// Modal derivatives under base acceleration `a` and tip force `f_tip`:
    /// q'' = -2 zeta w q' - w^2 q - Gamma a + phi(L) F_tip.
    #[inline(always)]
    fn arm_rhs<T: Scalar, L: Layout>(&self, x: &[T; NX], a: T, f_tip: T, dx: &mut [T; NX]) {
        let m = &self.modal;
        let tip = !f_tip.is_zero();
        for i in 0..m.n {
            let w = m.omega[i];
            let qd = x[L::qd(i)];
            dx[L::q(i)] = qd;
            dx[L::qd(i)] = qd * (-2.0 * m.zeta * w) - x[L::q(i)] * (w * w) - a * m.gamma[i];
            if tip {
                dx[L::qd(i)] += f_tip * m.phi_tip[i];
            }
        }
    }

    /// The tip's acceleration [m/s^2] of an arm whose base does not turn, under the base
    /// acceleration `a`: a + phi(L).q'' with q'' from the arm's equation ([`Model::arm_rhs`]).
    fn tip_acceleration_translational<T: Scalar>(&self, x: &[T; NX], a: T, f_tip: T) -> T {
        let mut dx = [T::cst(0.0); NX];
        self.arm_rhs::<T, Public>(x, a, f_tip, &mut dx);
        let (q, qd) = self.modal_state::<T, Public>(x);
        let qdd: [T; MAX_MODES] = std::array::from_fn(|i| dx[ix::QD + i]);
        let zero = T::cst(0.0);
        turning::tip_acceleration(&self.arm_data(), &q, &qd, &qdd, a, zero, zero)
    }

    /// Outputs at (`t`, `x`) with `inputs`, in the mode the state implies.
    pub fn outputs(&self, t: f64, x: &State, inputs: &Inputs) -> Outputs {
        self.outputs_t(t, x, inputs)
    }

    /// Outputs in any [`Scalar`], in the mode the state's values imply.
    pub fn outputs_t<T: Scalar + Default>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
    ) -> Outputs<T> {
        let mode = self.implied_mode_t(t, x, inputs);
        self.outputs_in(t, x, inputs, &mode, true)
    }

    /// Outputs in any [`Scalar`] with the friction and stops in `mode`.
    pub fn outputs_in_mode<T: Scalar + Default>(
        &self,
        mode: &Mode,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
    ) -> Outputs<T> {
        self.outputs_in(t, x, inputs, mode, true)
    }

    /// The outputs that need no trigonometry: all but `a`, `torque`, `i_d`, `i_q`, `u_d`,
    /// `u_q` and `u` (the slider acceleration and what is computed in the rotor frame or with
    /// the supply's phase), which are left 0. (GetReal computes such outputs one by one,
    /// [`Model::kinematic_output`].)
    pub fn kinematic_outputs(&self, t: f64, x: &State, inputs: &Inputs) -> Outputs {
        let mode = self.implied_mode(t, x, inputs);
        self.kinematic_outputs_in_mode(&mode, t, x, inputs)
    }

    /// [`Model::kinematic_outputs`] with the friction and stops in `mode`.
    pub fn kinematic_outputs_in_mode(
        &self,
        mode: &Mode,
        t: f64,
        x: &State,
        inputs: &Inputs,
    ) -> Outputs {
        self.outputs_in(t, x, inputs, mode, false)
    }

    /// The outputs, those of the rotor frame only if `rotor_frame`.
    fn outputs_in<T: Scalar + Default>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
        rotor_frame: bool,
    ) -> Outputs<T> {
        if self.has_rotation() {
            return self.robot_outputs(t, x, inputs, mode, rotor_frame);
        }
        // The slider acceleration is the right-hand side's expression without the supply and
        // the current derivatives (it depends on neither, nor on the time), and one sin_cos
        // serves torque and Park.
        let mut o = Outputs::<T>::default();
        let value = |k| self.kinematic_output(k, t, x, inputs);
        o.speed = value(Kinematic::Speed);
        o.theta = value(Kinematic::Theta);
        o.x = value(Kinematic::SliderX);
        o.v = value(Kinematic::SliderV);
        o.i = [0, 1, 2].map(|k| value(Kinematic::Current(k)));
        o.x_cmd = value(Kinematic::ServoCommand);
        o.error = value(Kinematic::ServoError);
        for i in 0..self.modal.n {
            o.w_mode[i] = value(Kinematic::ModeDeflection(i));
        }
        o.w_tip = value(Kinematic::TipDeflection);
        o.f_base = value(Kinematic::BaseForce);
        o.strain = value(Kinematic::Strain);
        if self.variant == Variant::Arm {
            let (q, qd) = self.modal_state::<T, Public>(x);
            let data = self.arm_data();
            let terms = turning::ArmTerms::new(&data, &q, &qd, inputs.base_omega, inputs.f_tip);
            let w = terms.wrench;
            (o.f_axial, o.m_base, o.inertia) = (w.f_y, w.m, w.inertia);
            if rotor_frame {
                o.a_tip = if Self::turning(inputs) {
                    let qdd = terms.modal_accelerations(
                        &data,
                        inputs.base_a,
                        inputs.base_a_y,
                        inputs.base_alpha,
                    );
                    turning::tip_acceleration(
                        &data,
                        &q,
                        &qd,
                        &qdd,
                        inputs.base_a,
                        inputs.base_omega,
                        inputs.base_alpha,
                    )
                } else {
                    self.tip_acceleration_translational(x, inputs.base_a, inputs.f_tip)
                };
            }
        }
        if self.variant == Variant::System && rotor_frame {
            // The ideal start moves the base at a constant speed: no base acceleration.
            let a = if self.ideal() {
                T::cst(0.0)
            } else {
                let f = self.arm_force::<T, Public>(x, inputs);
                self.slider_acceleration::<T, Public>(x, inputs, f, mode)
            };
            o.a_tip = self.tip_acceleration_translational(x, a, inputs.f_tip);
        }
        if self.switches.any() {
            self.slider_switch_outputs(&mut o, x, inputs, mode);
        }
        if !self.has_drive() {
            o.a = inputs.base_a;
        } else if !self.ideal() && rotor_frame {
            let modal = self.arm_force::<T, Public>(x, inputs);
            o.a = self.slider_acceleration::<T, Public>(x, inputs, modal, mode);
            let pp = f64::from(self.params.motor.p);
            let (sin_k, cos_k) = pmsm::phase_sin_cos(o.theta * pp);
            let slope = self.flux_slope(sin_k, &cos_k);
            let t_e = pmsm::torque(pp, self.params.motor.psi_f, &o.i, &slope);
            o.torque = self.magnetic_torque(t_e, o.theta);
            let (u, (u_d, u_q)) = if self.sampling.is_some() {
                let u = self.inverter_voltages(self.digital.applied.map(T::cst), &o.i);
                (u, servo::park(&u, &sin_k, &cos_k))
            } else if self.servo() {
                let act = self.servo_action::<T, Public>(t, x, inputs, o.i, sin_k, cos_k);
                if self.ripple.has_dead_time() {
                    let u = self.inverter_voltages(act.u, &o.i);
                    (u, servo::park(&u, &sin_k, &cos_k))
                } else {
                    (act.u, (act.u_d, act.u_q))
                }
            } else {
                let p = &self.params;
                let u = supply::voltages(&p.supply, p.motor.psi_f, t, self.phase_offset, &inputs.u);
                (u, servo::park(&u, &sin_k, &cos_k))
            };
            (o.i_d, o.i_q) = servo::park(&o.i, &sin_k, &cos_k);
            (o.u_d, o.u_q) = (u_d, u_q);
            o.u = u;
        }
        o
    }

    /// The output `k` at (`t`, `x`) with `inputs`: the field of [`Model::outputs`] it names,
    /// bit for bit, computed alone (a co-simulation read of two outputs computes those two, not
    /// the whole set). 0 where the model has no such quantity.
    #[inline(always)]
    pub fn kinematic_output<T: Scalar>(
        &self,
        k: Kinematic,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
    ) -> T {
        let drive = self.has_drive();
        let currents = drive && !self.ideal();
        let commanded = self.servo() && self.gains.control == ServoControl::Position;
        let arm = self.has_arm();
        let m = &self.modal;
        match k {
            Kinematic::Speed if drive => x[ix::OMEGA],
            Kinematic::Theta if drive => self.rotor_angle::<T, Public>(x),
            Kinematic::SliderX if drive => x[ix::X],
            Kinematic::SliderV if drive => x[ix::V],
            Kinematic::Current(k) if currents && k < 3 => Self::currents::<T, Public>(x)[k],
            Kinematic::ServoCommand if commanded => self.position_command(t, inputs).0,
            Kinematic::ServoError if commanded => self.position_command(t, inputs).0 - x[ix::X],
            Kinematic::ModeDeflection(i) if arm && i < m.n => x[ix::Q + i] * m.phi_tip[i],
            Kinematic::TipDeflection if arm => {
                let mut w = T::cst(0.0);
                for i in 0..m.n {
                    w += x[ix::Q + i] * m.phi_tip[i];
                }
                w
            }
            Kinematic::BaseForce if arm => self.base_force(x, inputs),
            Kinematic::Strain if arm => {
                let mut c = T::cst(0.0);
                for i in 0..m.n {
                    c += x[ix::Q + i] * m.curvature_root[i];
                }
                c * (0.5 * self.params.arm.thickness)
            }
            _ => T::cst(0.0),
        }
    }

    /// The arm's force on its root along the bending direction beyond its rigid share [N]: on a
    /// base that does not turn, sum Gamma_i (2 zeta w_i q_i' + w_i^2 q_i) as before to the bit,
    /// else with the rotation's terms ([`turning::Wrench::f_x`]).
    #[inline(always)]
    fn base_force<T: Scalar>(&self, x: &[T; NX], inputs: &Inputs<T>) -> T {
        let w = match self.variant {
            Variant::Arm if !inputs.base_omega.is_zero() => inputs.base_omega,
            Variant::Robot => x[ix::FRAME_W],
            _ => return self.tip_force_share(self.modal_force::<T, Public>(x), inputs.f_tip),
        };
        let (q, qd) = self.modal_state::<T, Public>(x);
        turning::ArmTerms::new(&self.arm_data(), &q, &qd, w, inputs.f_tip)
            .wrench
            .f_x
    }

    /// Stored energy [J]: magnetic + kinetic + elastic (screw, arm and a stop in contact in
    /// the mode the state implies) + the cogging (reluctance) energy.
    pub fn energy(&self, x: &State) -> f64 {
        let mode = self.implied_mode(0.0, x, &Inputs::default());
        self.energy_in_mode(&mode, x)
    }

    /// [`Model::energy`] with the stops' contact in `mode`.
    pub fn energy_in_mode(&self, mode: &Mode, x: &State) -> f64 {
        self.stop_energy(mode, x) + self.smooth_energy(x)
    }

    /// The stored energy without the stops'.
    fn smooth_energy(&self, x: &State) -> f64 {
        if self.has_rotation() {
            return self.robot_energy(x);
        }
        let p = &self.params;
        let mut e = 0.0;
        let v = if self.has_drive() { x[ix::V] } else { 0.0 };
        if self.has_drive() {
            e += pmsm::magnetic_energy(self.l_s, &Self::currents::<f64, Public>(x));
            e += 0.5 * self.j_total * x[ix::OMEGA].powi(2);
            e += screw::elastic_energy(p.screw.k, x[ix::TWIST]);
            e += 0.5 * self.m_rigid * v * v;
            if self.ripple.cogging {
                let theta = self.rotor_angle::<f64, Public>(x);
                e += pmsm::cogging_energy(p.motor.t_cog, p.motor.n_cog, theta);
            }
        }
        if self.has_arm() {
            // Arm kinetic energy 0.5 integral rho A (S' + w')^2 dx in modal form, the
            // 0.5 m_a S'^2 part being in m_rigid; modal strain energy 0.5 w^2 q^2.
            let m = &self.modal;
            for i in 0..m.n {
                let (q, qd, w) = (x[ix::Q + i], x[ix::QD + i], m.omega[i]);
                e += v * m.gamma[i] * qd + 0.5 * qd * qd + 0.5 * w * w * q * q;
            }
        }
        e
    }

    /// Input and dissipated power at (`t`, `x`) [W] (Drive and System; the Arm's base motion
    /// does work that this does not count), in the mode the state implies.
    pub fn power(&self, t: f64, x: &State, inputs: &Inputs) -> Power {
        let mode = self.implied_mode(t, x, inputs);
        self.power_in_mode(&mode, t, x, inputs)
    }

    /// [`Model::power`] with the friction and stops in `mode`: their losses (the friction's
    /// work, the stop's damping) count as dissipated.
    pub fn power_in_mode(&self, mode: &Mode, t: f64, x: &State, inputs: &Inputs) -> Power {
        let mut p = self.smooth_power(t, x, inputs, mode);
        p.loss += self.switch_loss(mode, x);
        p
    }

    /// The power without the losses of friction and stops.
    fn smooth_power(&self, t: f64, x: &State, inputs: &Inputs, mode: &Mode) -> Power {
        if self.has_rotation() {
            return self.robot_power(t, x, inputs, mode);
        }
        let p = &self.params;
        let mut input = 0.0;
        let mut loss = 0.0;
        if self.has_drive() && !self.ideal() {
            let i = Self::currents::<f64, Public>(x);
            let u = self.phase_voltages(t, x, inputs);
            // sum i_k = 0, so the neutral point's potential does no work.
            input += u[0] * i[0] + u[1] * i[1] + u[2] * i[2] + inputs.force * x[ix::V];
            if self.has_arm() {
                // The tip force works on the tip's speed S' + phi(L).q'.
                let m = &self.modal;
                let tip_v = (0..m.n).map(|i| m.phi_tip[i] * x[ix::QD + i]).sum::<f64>();
                input += inputs.f_tip * (x[ix::V] + tip_v);
            }
            input -= inputs.t_load * x[ix::OMEGA];
            loss += p.motor.r * (i[0] * i[0] + i[1] * i[1] + i[2] * i[2]);
            loss += p.motor.r_b * x[ix::OMEGA].powi(2) + p.slider.r_f * x[ix::V].powi(2);
        }
        if self.has_arm() {
            let m = &self.modal;
            for i in 0..m.n {
                loss += 2.0 * m.zeta * m.omega[i] * x[ix::QD + i].powi(2);
            }
        }
        Power { input, loss }
    }
}
