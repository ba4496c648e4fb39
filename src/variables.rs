//! The public variables of the five models: the one table that the FMI layer serves and
//! `fmu-build` writes into each `modelDescription.xml`.
//!
//! This is the only module that knows both the model's quantities and their public names; the
//! FMI layer reaches the model through [`get`], [`set_parameter`], [`set_input`] and
//! [`retune`] with a [`Slot`], never through the model's fields.

use crate::model::build;
use crate::model::events::indicator_count;
use crate::model::friction::{Contact, Mode, Slip};
use crate::model::params::{
    Motor, Servo, Supply, MAX_COGGING_ORDER, MAX_DIVIDER, MAX_ENCODER_BITS, MAX_FRICTION,
    MAX_MODES, MAX_SAMPLE_DELAY, MAX_SAMPLE_RATE, MAX_STOP_DAMPING, MAX_STOP_STIFFNESS,
};
use crate::model::simulation::{input_value, input_value_mut};
use crate::model::solver::Method;
use crate::model::system::{ix, Kinematic, MotorOutputs, NX};
use crate::model::tuning;
use crate::model::{
    Inputs, MoveProfile, Outputs, Params, ServoControl, ShaperKind, ShaperTuning, Simulation,
    SupplyMode, Variant,
};
use std::sync::OnceLock;

pub mod controller;

/// The FMUs: the five models of the machine (the plant) and the vibration controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelKind {
    /// Motor, screw and slider; the arm's force is an input.
    RpDrive,
    /// The flexible arm alone, driven by the base acceleration.
    FlexibleArm,
    /// The whole coupled system.
    RpSystem,
    /// The whole robot: both axes, the frame, the slider and the arm.
    RpRobot,
    /// Both axes, the frame, the screw and the slider; the arm's reaction is an input.
    RpAxes,
    /// The vibration controller: a discrete state-space system from the plant's sensors to
    /// the servo's added current (co-simulation only; its variables come from its design,
    /// [`controller`]).
    RpController,
}

impl ModelKind {
    /// The five models of the machine, in a fixed order: what every plant test, table and
    /// state selector runs over (RPController, no plant, is in [`ModelKind::PACKAGED`]).
    pub const ALL: [ModelKind; 5] = [
        ModelKind::RpDrive,
        ModelKind::FlexibleArm,
        ModelKind::RpSystem,
        ModelKind::RpRobot,
        ModelKind::RpAxes,
    ];

    /// Every FMU the build packs: the five plant models and the controller.
    pub const PACKAGED: [ModelKind; 6] = [
        ModelKind::RpDrive,
        ModelKind::FlexibleArm,
        ModelKind::RpSystem,
        ModelKind::RpRobot,
        ModelKind::RpAxes,
        ModelKind::RpController,
    ];

    /// Whether this is the controller (no plant: co-simulation only, no continuous states).
    pub fn is_controller(self) -> bool {
        self == ModelKind::RpController
    }

    /// FMI modelIdentifier (also the binary's file name).
    pub fn identifier(self) -> &'static str {
        match self {
            ModelKind::RpDrive => "RPDrive",
            ModelKind::FlexibleArm => "FlexibleArm",
            ModelKind::RpSystem => "RPSystem",
            ModelKind::RpRobot => "RPRobot",
            ModelKind::RpAxes => "RPAxes",
            ModelKind::RpController => "RPController",
        }
    }

    /// One-line description.
    pub fn description(self) -> &'static str {
        match self {
            ModelKind::RpDrive => {
                "RP manipulator drive: PMSM in phase variables, ball screw and slider; the arm's force is an input"
            }
            ModelKind::FlexibleArm => {
                "Flexible cantilever arm (clamped-free Euler-Bernoulli beam, modal) driven by its base acceleration, on a base that may turn"
            }
            ModelKind::RpSystem => {
                "RP flexible manipulator: PMSM, ball screw, slider and flexible arm, coupled both ways"
            }
            ModelKind::RpRobot => {
                "The whole RP robot: motor 1 turning the frame, motor 2 driving the screw, the slider and the flexible arm, coupled both ways"
            }
            ModelKind::RpAxes => {
                "RP robot drive: both motors, the turning frame, the screw and the slider; the arm's reaction is an input, its rigid share a payload"
            }
            ModelKind::RpController => {
                "Vibration controller of the RP arm: a discrete state-space system sampled every T_s, from the plant's sensors to the servo's added q current"
            }
        }
    }

    /// The plant model variant behind it (None for the controller, which is no plant).
    pub fn plant(self) -> Option<Variant> {
        Some(match self {
            ModelKind::RpDrive => Variant::Drive,
            ModelKind::FlexibleArm => Variant::Arm,
            ModelKind::RpSystem => Variant::System,
            ModelKind::RpRobot => Variant::Robot,
            ModelKind::RpAxes => Variant::Axes,
            ModelKind::RpController => return None,
        })
    }

    /// The model variant behind a plant model (the five of [`ModelKind::ALL`]).
    ///
    /// # Panics
    /// For RPController, which no caller of a plant's model asks for (its instances run
    /// [`crate::model::controller`]; see [`ModelKind::plant`]).
    pub fn variant(self) -> Variant {
        self.plant()
            .unwrap_or_else(|| panic!("{} is no plant model", self.identifier()))
    }

    /// The model with this identifier.
    pub fn from_identifier(id: &str) -> Option<ModelKind> {
        Self::PACKAGED.into_iter().find(|k| k.identifier() == id)
    }

    fn bit(self) -> u8 {
        match self {
            ModelKind::RpDrive => DRIVE,
            ModelKind::FlexibleArm => ARM,
            ModelKind::RpSystem => SYSTEM,
            ModelKind::RpRobot => ROBOT,
            ModelKind::RpAxes => AXES,
            ModelKind::RpController => CONTROLLER,
        }
    }
}

const DRIVE: u8 = 1;
const ARM: u8 = 2;
const SYSTEM: u8 = 4;
const ROBOT: u8 = 8;
const AXES: u8 = 16;
/// RPController's rows (its own table, [`controller`]).
const CONTROLLER: u8 = 32;
const EVERY: u8 = DRIVE | ARM | SYSTEM | ROBOT | AXES;
const MOTOR: u8 = DRIVE | SYSTEM | ROBOT | AXES;
const BEAM: u8 = ARM | SYSTEM | ROBOT;
/// The models with the rotation axis.
const ROT: u8 = ROBOT | AXES;
/// The models whose arm may turn.
const TURNING: u8 = ARM | ROBOT;

/// Causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Independent,
    /// A model-exchange state or state derivative that is neither input nor output.
    Local,
}

/// Variability of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Never changes (RPController's sample time).
    Constant,
    /// Set before initialization only.
    Fixed,
    /// May also change at communication points.
    Tunable,
    /// Changes only at events: RPController's outputs and state at its samples, the
    /// friction's held state.
    Discrete,
    Continuous,
}

/// Value type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    /// Served as 0 (false) or 1 (true).
    Boolean,
    /// An enumeration of the named type in [`ENUMERATIONS`].
    Enumeration(&'static str),
}

/// An enumeration type: its name and items (name, value, description).
pub struct Enumeration {
    pub name: &'static str,
    pub items: &'static [(&'static str, i32, &'static str)],
}

/// The enumeration types the variables use.
pub const ENUMERATIONS: &[Enumeration] = &[
    Enumeration {
        name: "SupplyMode",
        items: &[
            (
                "direct",
                1,
                "three-phase sine at supply.f switched on at t = 0",
            ),
            (
                "ramp",
                2,
                "V/f soft start: frequency and amplitude ramp up over supply.t_ramp",
            ),
            (
                "ideal",
                3,
                "motor bypassed: the base moves at f lead / p from t = 0",
            ),
            (
                "external",
                4,
                "phase voltages from the inputs supply.u_a, u_b, u_c",
            ),
            (
                "servo",
                5,
                "servo drive: field-oriented current control under speed and position loops",
            ),
        ],
    },
    Enumeration {
        name: "ServoControl",
        items: &[
            (
                "position",
                1,
                "position loop over speed and current loops; command servo.profile",
            ),
            (
                "speed",
                2,
                "speed loop over the current loops; command servo.speed_ref",
            ),
            ("current", 3, "current loops only; command servo.i_q_ref"),
        ],
    },
    Enumeration {
        name: "MoveProfile",
        items: &[
            ("external", 1, "the input servo.x_ref"),
            (
                "trapezoid",
                2,
                "trapezoidal speed: limited speed and acceleration",
            ),
            (
                "scurve",
                3,
                "jerk-limited S-curve: limited speed, acceleration and jerk",
            ),
        ],
    },
    Enumeration {
        name: "Shaper",
        items: &[
            ("none", 1, "the move unshaped"),
            (
                "ZV",
                2,
                "zero vibration: two impulses half a damped period apart",
            ),
            (
                "ZVD",
                3,
                "zero vibration and derivative: three impulses over one damped period",
            ),
        ],
    },
    Enumeration {
        name: "ShaperTuning",
        items: &[
            (
                "clamped",
                1,
                "the arm's first clamped-free mode, damping arm.zeta",
            ),
            (
                "closed_loop",
                2,
                "the arm-dominated mode of the servo and system linearized at standstill",
            ),
        ],
    },
    Enumeration {
        name: "SolverMethod",
        items: &[
            ("dopri5", 1, "Dormand-Prince 5(4), 4th-order dense output"),
            ("dop853", 2, "Dormand-Prince 8(5,3), 7th-order dense output"),
            (
                "fixed",
                3,
                "classical Runge-Kutta 4 with the fixed substep solver.h_fixed: the same cost every communication step (real time)",
            ),
        ],
    },
];

/// A unit: name, SI base-unit exponents (kg, m, s, A, rad) and display units
/// (name, factor, offset: display = factor * value + offset). `exponents` is None for a unit
/// that integer SI exponents cannot state (the modal coordinates' sqrt(kg) m); the unit `1`
/// (all exponents 0) declares a variable dimensionless.
pub struct Unit {
    pub name: &'static str,
    pub exponents: Option<[i32; 5]>,
    pub display: &'static [(&'static str, f64, f64)],
}

/// Every unit the variables use.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "1",
        exponents: Some([0, 0, 0, 0, 0]),
        display: &[],
    },
    Unit {
        name: "sqrt(kg).m",
        exponents: None,
        display: &[],
    },
    Unit {
        name: "sqrt(kg).m/s",
        exponents: None,
        display: &[],
    },
    Unit {
        name: "sqrt(kg).m/s2",
        exponents: None,
        display: &[],
    },
    Unit {
        name: "A/s",
        exponents: Some([0, 0, -1, 1, 0]),
        display: &[],
    },
    Unit {
        name: "rad/s2",
        exponents: Some([0, 0, -2, 0, 1]),
        display: &[],
    },
    Unit {
        name: "s",
        exponents: Some([0, 0, 1, 0, 0]),
        display: &[],
    },
    Unit {
        name: "Hz",
        exponents: Some([0, 0, -1, 0, 0]),
        display: &[],
    },
    Unit {
        name: "rad",
        exponents: Some([0, 0, 0, 0, 1]),
        display: &[("deg", 57.295_779_513_082_32, 0.0)],
    },
    Unit {
        name: "rad/s",
        exponents: Some([0, 0, -1, 0, 1]),
        display: &[("rpm", 9.549_296_585_513_72, 0.0)],
    },
    Unit {
        name: "m",
        exponents: Some([0, 1, 0, 0, 0]),
        display: &[("mm", 1000.0, 0.0)],
    },
    Unit {
        name: "m/s",
        exponents: Some([0, 1, -1, 0, 0]),
        display: &[("mm/s", 1000.0, 0.0)],
    },
    Unit {
        name: "m/s2",
        exponents: Some([0, 1, -2, 0, 0]),
        display: &[],
    },
    Unit {
        name: "V/s",
        exponents: Some([1, 2, -4, -1, 0]),
        display: &[],
    },
    Unit {
        name: "m/s3",
        exponents: Some([0, 1, -3, 0, 0]),
        display: &[],
    },
    Unit {
        name: "rad/s3",
        exponents: Some([0, 0, -3, 0, 1]),
        display: &[],
    },
    Unit {
        name: "kg.m",
        exponents: Some([1, 1, 0, 0, 0]),
        display: &[],
    },
    Unit {
        name: "1/s",
        exponents: Some([0, 0, -1, 0, 0]),
        display: &[],
    },
    Unit {
        name: "Ohm/s",
        exponents: Some([1, 2, -4, -2, 0]),
        display: &[],
    },
    Unit {
        name: "A.s/rad",
        exponents: Some([0, 0, 1, 1, -1]),
        display: &[],
    },
    Unit {
        name: "A/rad",
        exponents: Some([0, 0, 0, 1, -1]),
        display: &[],
    },
    Unit {
        name: "kg",
        exponents: Some([1, 0, 0, 0, 0]),
        display: &[],
    },
    Unit {
        name: "kg/m3",
        exponents: Some([1, -3, 0, 0, 0]),
        display: &[],
    },
    Unit {
        name: "kg.m2",
        exponents: Some([1, 2, 0, 0, 0]),
        display: &[],
    },
    Unit {
        name: "N",
        exponents: Some([1, 1, -2, 0, 0]),
        display: &[],
    },
    Unit {
        name: "N/m",
        exponents: Some([1, 0, -2, 0, 0]),
        display: &[],
    },
    Unit {
        name: "N.s/m",
        exponents: Some([1, 0, -1, 0, 0]),
        display: &[],
    },
    Unit {
        name: "N.m",
        exponents: Some([1, 2, -2, 0, 0]),
        display: &[],
    },
    Unit {
        name: "N.m/rad",
        exponents: Some([1, 2, -2, 0, -1]),
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        exponents: Some([1, 2, -1, 0, -1]),
        display: &[],
    },
    Unit {
        name: "Pa",
        exponents: Some([1, -1, -2, 0, 0]),
        display: &[("MPa", 1e-6, 0.0)],
    },
    Unit {
        name: "V",
        exponents: Some([1, 2, -3, -1, 0]),
        display: &[],
    },
    Unit {
        name: "A",
        exponents: Some([0, 0, 0, 1, 0]),
        display: &[],
    },
    Unit {
        name: "Ohm",
        exponents: Some([1, 2, -3, -2, 0]),
        display: &[],
    },
    Unit {
        name: "H",
        exponents: Some([1, 2, -2, -2, 0]),
        display: &[("mH", 1000.0, 0.0)],
    },
    Unit {
        name: "Wb",
        exponents: Some([1, 2, -2, -1, 0]),
        display: &[],
    },
];

/// What a variable reads or writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Time,
    SupplyMode,
    SupplyF,
    SupplyTRamp,
    SupplyKU,
    MotorP,
    MotorR,
    MotorL,
    MotorM,
    MotorPsiF,
    MotorJ,
    MotorRB,
    MotorTheta0,
    MotorPsi5,
    MotorPsi7,
    MotorTCog,
    MotorNCog,
    ScrewLead,
    ScrewJ,
    ScrewK,
    SliderM,
    SliderRF,
    SliderPayload,
    ArmLength,
    ArmWidth,
    ArmThickness,
    ArmRho,
    ArmE,
    ArmZeta,
    ArmNModes,
    BaseV0,
    InverterUdc,
    ServoIMax,
    ServoFCurrent,
    ServoFSpeed,
    ServoFPosition,
    ServoKff,
    ServoControl,
    ServoProfile,
    ServoDistance,
    ServoVMax,
    ServoAMax,
    ServoJMax,
    ServoTStart,
    ServoShaper,
    ServoShaperF,
    ServoShaperTuning,
    InverterTDead,
    InverterFSw,
    InverterIBand,
    ServoIOffsetA,
    ServoIOffsetB,
    ServoIGainB,
    /// The sampled drive: sample rate, computation delay, the outer loops' dividers, the
    /// encoder's resolution.
    ServoFSample,
    ServoDelay,
    ServoSpeedDivider,
    ServoPositionDivider,
    EncoderBits,
    /// A gain the servo computed: 0 K_p and 1 K_i of the current loops, 2 K_p and 3 K_i of the
    /// speed loop, 4 K_p of the position loop, 5 the shaper's natural frequency, 6 its damping ratio.
    ServoGain(usize),
    SolverMethod,
    /// The fixed method's substep.
    SolverHFixed,
    ArmMass,
    ArmResidualMass,
    ArmFrequency(usize),
    VoltageA,
    VoltageB,
    VoltageC,
    /// The external force on the slider (RPDrive: from the arm).
    Force,
    BaseAccel,
    XRef,
    SpeedRef,
    IqRef,
    /// The load torque on the rotor.
    LoadTorque,
    Speed,
    Theta,
    CurrentA,
    CurrentB,
    CurrentC,
    Torque,
    SliderX,
    SliderV,
    SliderA,
    TipDeflection,
    ModeDeflection(usize),
    BaseForce,
    CurrentD,
    CurrentQ,
    VoltageD,
    VoltageQ,
    ServoCommand,
    ServoError,
    /// The phase voltage k (0, 1, 2: a, b, c) the supply or the servo's inverter applies.
    InverterU(usize),
    /// State vector component (an index of [`crate::model::State`]) that has no other variable.
    State(usize),
    /// Time derivative of state vector component i.
    Derivative(usize),
    /// The rotation axis's (motor 1's) counterpart of a supply, motor, inverter or servo slot:
    /// its parameter, input or output.
    Rot(&'static Slot),
    /// Reducer ratio n_g, frame inertia J_f, frame bearing loss R_phi, slider radius r0.
    GearRatio,
    FrameJ,
    FrameRPhi,
    SliderR0,
    /// The arm's rigid share that RPAxes carries: payload.m, payload.s, payload.J.
    PayloadM,
    PayloadS,
    PayloadJ,
    /// The arm's first and second moments that its modes leave out (calculated).
    ArmResidualFirstMoment,
    ArmResidualSecondMoment,
    /// The lone arm's base: acceleration along the arm, frame rate and angular acceleration.
    BaseAccelY,
    BaseOmega,
    BaseAlpha,
    /// RPAxes's inputs of the arm's reaction: force along the arm, moment, inertia k.
    ArmForceYIn,
    ArmMomentIn,
    ArmInertiaIn(usize),
    /// The frame's angle, rate and angular acceleration.
    FramePhi,
    FrameOmega,
    FrameAlpha,
    /// The slider's acceleration in the frame, along and across the screw.
    SliderAx,
    SliderAy,
    /// The arm's reaction on its root beyond its rigid share: force along the arm, moment,
    /// state-dependent inertia k.
    AxialForce,
    BaseMoment,
    ArmInertia(usize),
    /// The tip's position in the ground frame.
    TipX,
    TipY,
    /// The point mass at the arm's tip (payload).
    ArmTipMass,
    /// The force at the arm's tip along the bending direction.
    TipForce,
    /// The q current added to the servo's speed-loop output (motor 1's under [`Slot::Rot`]).
    IqFf,
    /// The surface strain at the arm's clamp.
    Strain,
    /// The tip's acceleration along the bending direction.
    TipAccel,
    /// RPController ([`controller`]): the sample time, the output limit, element k (row-major)
    /// of A, B, C, input i, output j, state i.
    ControllerTs,
    ControllerUMax,
    ControllerA(usize),
    ControllerB(usize),
    ControllerC(usize),
    ControllerInput(usize),
    ControllerOutput(usize),
    ControllerState(usize),
    /// The slider's friction (guide and nut): Coulomb F_c, static F_s, Stribeck v_s.
    SliderFC,
    SliderFS,
    SliderVS,
    /// The end stops: on or off, the travel's ends, contact stiffness and damping.
    SliderStops,
    SliderXMin,
    SliderXMax,
    SliderKStop,
    SliderDStop,
    /// The frame bearing's friction: Coulomb T_c, static T_s, Stribeck omega_s.
    FrameTC,
    FrameTS,
    FrameOmegaS,
    /// The slider's friction force, the stops' force, whether friction holds the slider.
    FrictionForce,
    StopForce,
    SliderStuck,
    /// The frame bearing's friction torque and whether it holds the frame.
    FrameFrictionTorque,
    FrameStuck,
    /// Event indicator k (see [`crate::model::events::indicator`]).
    EventIndicator(usize),
}

/// One public variable.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Value reference.
    pub vr: u32,
    /// Structured name.
    pub name: String,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    /// Unit, a name in [`UNITS`], if the variable has one.
    pub unit: Option<&'static str>,
    /// Display unit, if not the unit itself.
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The quantity it reads and writes.
    pub slot: Slot,
    models: u8,
}

impl Variable {
    /// Whether model `kind` has this variable.
    pub fn in_model(&self, kind: ModelKind) -> bool {
        self.models & kind.bit() != 0
    }

    /// Start value (parameters, inputs and constants), from the default parameter set (the
    /// controller's from its design).
    pub fn start(&self) -> Option<f64> {
        if self.models == CONTROLLER {
            return match self.causality {
                Causality::Input => Some(0.0),
                _ => controller::start(self.slot),
            };
        }
        match self.causality {
            Causality::Parameter => parameter_value(&Params::default(), self.slot),
            Causality::Input => Some(0.0),
            _ => None,
        }
    }

    /// Inputs an output depends on directly (as slots); empty for outputs that depend on the
    /// state only. The slider acceleration is F / m_eff, and a held slider's friction is the
    /// force F the rest puts on it; the servo's position command is the
    /// input servo.x_ref with the external profile; the rotor-frame voltages are the Park
    /// transform of the external voltages, or the servo's output, which every command reaches.
    pub fn output_dependencies(&self) -> &'static [Slot] {
        // Through the 2 x 2 system of the slider and the frame (RPRobot: the external force;
        // RPAxes: the arm's reaction too).
        const BASE: &[Slot] = &[
            Slot::Force,
            Slot::ArmForceYIn,
            Slot::ArmMomentIn,
            Slot::ArmInertiaIn(0),
            Slot::ArmInertiaIn(1),
            Slot::ArmInertiaIn(2),
            Slot::ArmInertiaIn(3),
            Slot::ArmInertiaIn(4),
            Slot::TipForce,
        ];
        match self.slot {
            // A held axis's friction is the force the rest puts on it, the inputs' among them.
            Slot::SliderA
            | Slot::FrameAlpha
            | Slot::SliderAx
            | Slot::SliderAy
            | Slot::FrictionForce => BASE,
            // The frame's held torque is its row's residual at the slider's acceleration,
            // which the frame's own rotary inertia does not enter (the tip force's moment
            // does).
            Slot::FrameFrictionTorque => &[
                Slot::Force,
                Slot::ArmForceYIn,
                Slot::ArmMomentIn,
                Slot::ArmInertiaIn(0),
                Slot::ArmInertiaIn(1),
                Slot::ArmInertiaIn(2),
                Slot::ArmInertiaIn(3),
                Slot::TipForce,
            ],
            Slot::ServoCommand | Slot::ServoError => &[Slot::XRef],
            Slot::VoltageD | Slot::VoltageQ => &[
                Slot::VoltageA,
                Slot::VoltageB,
                Slot::VoltageC,
                Slot::XRef,
                Slot::SpeedRef,
                Slot::IqRef,
                Slot::IqFf,
            ],
            Slot::InverterU(0) => &[
                Slot::VoltageA,
                Slot::XRef,
                Slot::SpeedRef,
                Slot::IqRef,
                Slot::IqFf,
            ],
            Slot::InverterU(1) => &[
                Slot::VoltageB,
                Slot::XRef,
                Slot::SpeedRef,
                Slot::IqRef,
                Slot::IqFf,
            ],
            Slot::InverterU(_) => &[
                Slot::VoltageC,
                Slot::XRef,
                Slot::SpeedRef,
                Slot::IqRef,
                Slot::IqFf,
            ],
            Slot::Rot(Slot::InverterU(0)) => &[
                Slot::Rot(&Slot::VoltageA),
                Slot::Rot(&Slot::XRef),
                Slot::Rot(&Slot::SpeedRef),
                Slot::Rot(&Slot::IqRef),
                Slot::Rot(&Slot::IqFf),
            ],
            Slot::Rot(Slot::InverterU(1)) => &[
                Slot::Rot(&Slot::VoltageB),
                Slot::Rot(&Slot::XRef),
                Slot::Rot(&Slot::SpeedRef),
                Slot::Rot(&Slot::IqRef),
                Slot::Rot(&Slot::IqFf),
            ],
            Slot::Rot(Slot::InverterU(_)) => &[
                Slot::Rot(&Slot::VoltageC),
                Slot::Rot(&Slot::XRef),
                Slot::Rot(&Slot::SpeedRef),
                Slot::Rot(&Slot::IqRef),
                Slot::Rot(&Slot::IqFf),
            ],
            Slot::Rot(Slot::ServoCommand | Slot::ServoError) => &[Slot::Rot(&Slot::XRef)],
            Slot::Rot(Slot::VoltageD | Slot::VoltageQ) => &[
                Slot::Rot(&Slot::VoltageA),
                Slot::Rot(&Slot::VoltageB),
                Slot::Rot(&Slot::VoltageC),
                Slot::Rot(&Slot::XRef),
                Slot::Rot(&Slot::SpeedRef),
                Slot::Rot(&Slot::IqRef),
                Slot::Rot(&Slot::IqFf),
            ],
            // The lone arm's reaction: the frame rate enters with the arm's state; a tip force
            // reaches the root through the arm.
            Slot::BaseForce | Slot::AxialForce | Slot::BaseMoment => {
                &[Slot::BaseOmega, Slot::TipForce]
            }
            // The accelerometer: the base's acceleration (an input of the lone arm, else
            // through the slider's equation) and the tip force's share of q''.
            Slot::TipAccel => &[
                Slot::Force,
                Slot::BaseAccel,
                Slot::BaseAccelY,
                Slot::BaseOmega,
                Slot::BaseAlpha,
                Slot::TipForce,
            ],
            _ => &[],
        }
    }

    /// Whether this unknown of a model of `kind` depends on `input` linearly with a
    /// coefficient fixed at initialization (FMI dependenciesKind "fixed"; else "dependent"):
    /// the voltages, forces and accelerations enter the state derivatives so (1 / L_s,
    /// 1 / m_eff, Gamma_i, Lambda_i), and the external position command is the command; the
    /// servo's commands pass through its limits and the Park transform, whose coefficients
    /// depend on the state. In RPRobot and RPAxes the forces pass through the 2 x 2 system of
    /// the slider and the frame, whose matrix depends on the state; on the lone arm a_y
    /// multiplies H q and the frame rate enters squared.
    pub fn fixed_dependency(&self, kind: ModelKind, input: Slot) -> bool {
        let rotating = matches!(kind, ModelKind::RpRobot | ModelKind::RpAxes);
        match (self.slot, input) {
            (Slot::VoltageD | Slot::VoltageQ, _) => false,
            (Slot::Rot(Slot::VoltageD | Slot::VoltageQ), _) => false,
            (Slot::ServoCommand | Slot::ServoError, Slot::XRef) => true,
            (Slot::Rot(Slot::ServoCommand | Slot::ServoError), Slot::Rot(Slot::XRef)) => true,
            (_, Slot::XRef | Slot::SpeedRef | Slot::IqRef | Slot::IqFf) => false,
            (_, Slot::Rot(Slot::XRef | Slot::SpeedRef | Slot::IqRef | Slot::IqFf)) => false,
            // The tip force's moment arm along the arm and the axial force's H q depend on q.
            (Slot::AxialForce | Slot::BaseMoment, Slot::TipForce) => false,
            (_, Slot::TipForce) if rotating => false,
            (_, Slot::Force | Slot::ArmForceYIn | Slot::ArmMomentIn | Slot::ArmInertiaIn(_))
                if rotating =>
            {
                false
            }
            (_, Slot::BaseAccelY | Slot::BaseOmega) => false,
            _ => true,
        }
    }
}

struct Spec {
    vr: u32,
    name: &'static str,
    ty: Type,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    display: Option<&'static str>,
    range: (Option<f64>, Option<f64>),
    models: u8,
    slot: Slot,
    description: &'static str,
}

const NONE: (Option<f64>, Option<f64>) = (None, None);
const POS: (Option<f64>, Option<f64>) = (Some(0.0), None);

#[allow(clippy::too_many_arguments)]
const fn real(
    vr: u32,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    display: Option<&'static str>,
    range: (Option<f64>, Option<f64>),
    models: u8,
    slot: Slot,
    description: &'static str,
) -> Spec {
    Spec {
        vr,
        name,
        ty: Type::Real,
        causality,
        variability,
        unit,
        display,
        range,
        models,
        slot,
        description,
    }
}

const fn param(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    range: (Option<f64>, Option<f64>),
    models: u8,
    slot: Slot,
    description: &'static str,
) -> Spec {
    real(
        vr,
        name,
        Causality::Parameter,
        Variability::Fixed,
        Some(unit),
        None,
        range,
        models,
        slot,
        description,
    )
}

const fn input(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    models: u8,
    slot: Slot,
    description: &'static str,
) -> Spec {
    real(
        vr,
        name,
        Causality::Input,
        Variability::Continuous,
        Some(unit),
        None,
        NONE,
        models,
        slot,
        description,
    )
}

const fn output(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    display: Option<&'static str>,
    models: u8,
    slot: Slot,
    description: &'static str,
) -> Spec {
    real(
        vr,
        name,
        Causality::Output,
        Variability::Continuous,
        Some(unit),
        display,
        NONE,
        models,
        slot,
        description,
    )
}

use Causality as C;
use Variability as V;

const SPECS: &[Spec] = &[
    real(0, "time", C::Independent, V::Continuous, Some("s"), None, NONE, EVERY, Slot::Time, "Simulation time"),
    Spec {
        vr: 1, name: "supply.mode", ty: Type::Enumeration("SupplyMode"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(5.0)), models: MOTOR, slot: Slot::SupplyMode,
        description: "Supply mode: direct = 1, ramp = 2, ideal = 3, external = 4, servo = 5",
    },
    real(2, "supply.f", C::Parameter, V::Tunable, Some("Hz"), None, POS, MOTOR, Slot::SupplyF,
        "Supply frequency; synchronous speed is 60 f / p r/min (tunable: the phase stays continuous)"),
    param(3, "supply.t_ramp", "s", POS, MOTOR, Slot::SupplyTRamp, "Ramp time of the V/f soft start (mode ramp)"),
    real(4, "supply.k_U", C::Parameter, V::Tunable, Some("1"), None, POS, MOTOR, Slot::SupplyKU,
        "Amplitude rule: phase voltage amplitude U = k_U psi_f 2 pi f (1.2: 20 % above the back EMF)"),
    Spec {
        vr: 10, name: "motor.p", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(64.0)), models: MOTOR, slot: Slot::MotorP,
        description: "Pole pairs",
    },
    param(11, "motor.R", "Ohm", POS, MOTOR, Slot::MotorR, "Stator phase resistance (estimate)"),
    param(12, "motor.L", "H", POS, MOTOR, Slot::MotorL, "Self inductance of a phase (estimate; L - M is the synchronous inductance)"),
    param(13, "motor.M", "H", NONE, MOTOR, Slot::MotorM, "Mutual inductance between phases, negative (estimate)"),
    param(14, "motor.psi_f", "Wb", POS, MOTOR, Slot::MotorPsiF, "Permanent-magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)"),
    param(15, "motor.J", "kg.m2", POS, MOTOR, Slot::MotorJ, "Rotor inertia (paper, table 2-2)"),
    param(16, "motor.R_b", "N.m.s/rad", POS, MOTOR, Slot::MotorRB, "Rotor viscous loss (estimate)"),
    real(17, "motor.theta0", C::Parameter, V::Fixed, Some("rad"), Some("deg"), NONE, MOTOR, Slot::MotorTheta0,
        "Initial rotor angle; the slider starts at theta0 lead / (2 pi) with the screw relaxed"),
    param(20, "screw.lead", "m", POS, MOTOR, Slot::ScrewLead, "Ball screw lead, travel per revolution (paper, table 2-3)"),
    param(21, "screw.J", "kg.m2", POS, MOTOR, Slot::ScrewJ, "Screw inertia (15 mm x 0.4 m steel)"),
    param(22, "screw.K", "N.m/rad", POS, MOTOR, Slot::ScrewK, "Equivalent torsional stiffness between rotor angle and nut (estimate)"),
    param(30, "slider.m", "kg", POS, MOTOR, Slot::SliderM, "Nut and slider mass (estimate)"),
    param(31, "slider.R_f", "N.s/m", POS, MOTOR, Slot::SliderRF, "Slider viscous friction (estimate)"),
    param(32, "slider.m_payload", "kg", POS, DRIVE | AXES, Slot::SliderPayload,
        "Rigid mass carried besides the slider; set it to FlexibleArm's arm.m_residual when the two are coupled"),
    param(40, "arm.length", "m", POS, BEAM, Slot::ArmLength, "Arm length (paper, table 2-1)"),
    param(41, "arm.width", "m", POS, BEAM, Slot::ArmWidth, "Arm width (paper, table 2-1)"),
    param(42, "arm.thickness", "m", POS, BEAM, Slot::ArmThickness, "Arm thickness in the bending direction (paper, table 2-1)"),
    param(43, "arm.rho", "kg/m3", POS, BEAM, Slot::ArmRho, "Arm density, epoxy board (paper, table 2-1)"),
    param(44, "arm.E", "Pa", POS, BEAM, Slot::ArmE, "Arm Young's modulus (paper, table 2-1)"),
    param(45, "arm.zeta", "1", (Some(0.0), Some(1.0)), BEAM, Slot::ArmZeta, "Modal damping ratio of every mode (estimate)"),
    Spec {
        vr: 46, name: "arm.n_modes", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(MAX_MODES as f64)), models: BEAM, slot: Slot::ArmNModes,
        description: "Number of retained bending modes",
    },
    param(47, "base.v0", "m/s", NONE, ARM, Slot::BaseV0,
        "Base velocity step at t = 0 (ideal start of a base that is not modelled): the modes start with q_i' = -Gamma_i v0"),
    param(70, "inverter.U_dc", "V", POS, MOTOR, Slot::InverterUdc,
        "Inverter DC-bus voltage (200 V class drive); the phase-voltage amplitude reaches U_dc / sqrt(3) (mode servo)"),
    param(71, "servo.i_max", "A", POS, MOTOR, Slot::ServoIMax, "Current limit, peak phase current (estimate: 3 x rated)"),
    param(72, "servo.f_current", "Hz", POS, MOTOR, Slot::ServoFCurrent,
        "Current-loop bandwidth: K_p = L_s w, K_i = R w (estimate)"),
    param(73, "servo.f_speed", "Hz", POS, MOTOR, Slot::ServoFSpeed,
        "Speed-loop bandwidth: K_p = J w / K_t, K_i = K_p w / 10, J including the screw-reflected mass (estimate)"),
    param(74, "servo.f_position", "Hz", POS, MOTOR, Slot::ServoFPosition,
        "Position-loop bandwidth: K_p = w on the motor angle, semi-closed loop (estimate)"),
    param(75, "servo.k_ff", "1", (Some(0.0), Some(1.0)), MOTOR, Slot::ServoKff,
        "Speed feed-forward gain: share of the command's speed added to the speed reference"),
    Spec {
        vr: 76, name: "servo.control", ty: Type::Enumeration("ServoControl"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: MOTOR, slot: Slot::ServoControl,
        description: "Outermost closed loop: position = 1, speed = 2, current = 3",
    },
    Spec {
        vr: 77, name: "servo.profile", ty: Type::Enumeration("MoveProfile"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: MOTOR, slot: Slot::ServoProfile,
        description: "Position command: external = 1 (servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)",
    },
    real(78, "servo.distance", C::Parameter, V::Fixed, Some("m"), Some("mm"), NONE, MOTOR, Slot::ServoDistance,
        "Move distance from the initial position (built-in profiles)"),
    param(79, "servo.v_max", "m/s", POS, MOTOR, Slot::ServoVMax, "Speed limit of the move"),
    param(80, "servo.a_max", "m/s2", POS, MOTOR, Slot::ServoAMax, "Acceleration limit of the move"),
    param(81, "servo.j_max", "m/s3", POS, MOTOR, Slot::ServoJMax, "Jerk limit of the S-curve move"),
    param(82, "servo.t_start", "s", POS, MOTOR, Slot::ServoTStart, "Start time of the move"),
    Spec {
        vr: 83, name: "servo.shaper", ty: Type::Enumeration("Shaper"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: MOTOR, slot: Slot::ServoShaper,
        description: "Input shaper on the built-in move: none = 1, ZV = 2, ZVD = 3",
    },
    param(84, "servo.shaper_f", "Hz", POS, MOTOR, Slot::ServoShaperF,
        "Shaper frequency with damping arm.zeta; 0 tunes the shaper to the mode servo.shaper_tuning names (RPDrive: arm.f[1] of the default arm)"),
    Spec {
        vr: 85, name: "servo.shaper_tuning", ty: Type::Enumeration("ShaperTuning"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(2.0)), models: SYSTEM | ROBOT, slot: Slot::ServoShaperTuning,
        description: "Mode the shaper is tuned to when servo.shaper_f = 0: clamped = 1 (arm.f[1], arm.zeta), closed_loop = 2 (the arm-dominated mode of the closed loop linearized at standstill, as fmu-build modes reports it)",
    },
    param(120, "motor.psi_5", "1", (Some(-0.3), Some(0.3)), MOTOR, Slot::MotorPsi5,
        "5th harmonic of the magnet flux relative to psi_f: psi_k = psi_f (cos x_k + psi_5 cos 5 x_k + psi_7 cos 7 x_k), EMF and torque from the same co-energy; 0: sine flux (estimate: a few percent)"),
    param(121, "motor.psi_7", "1", (Some(-0.3), Some(0.3)), MOTOR, Slot::MotorPsi7,
        "7th harmonic of the magnet flux relative to psi_f (see motor.psi_5); with sinusoidal q currents the torque ripples at 6 f_e by 1.5 p psi_f I |5 psi_5 - 7 psi_7|"),
    param(122, "motor.T_cog", "N.m", (Some(0.0), Some(1.3)), MOTOR, Slot::MotorTCog,
        "Cogging torque amplitude: T_cog sin(n_cog theta) from the reluctance energy (T_cog / n_cog) cos(n_cog theta); 0: none (estimate: about 1 % of the rated 1.3 N.m)"),
    Spec {
        vr: 123, name: "motor.n_cog", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(1000.0)), models: MOTOR, slot: Slot::MotorNCog,
        description: "Cogging periods per mechanical revolution, lcm(slots, 2 p): 24 for 12 slots and 8 poles (estimate: the paper's slot count is not published)",
    },
    param(124, "inverter.t_dead", "s", POS, MOTOR, Slot::InverterTDead,
        "Inverter dead time, averaged over a PWM period: each leg short by U_dc t_dead f_sw sign(i_k) (mode servo, the only supply made by the inverter); 0: ideal inverter (estimate: 2 us)"),
    param(125, "inverter.f_sw", "Hz", POS, MOTOR, Slot::InverterFSw,
        "Inverter switching (PWM) frequency, for the dead time's averaged error (estimate: 10 kHz)"),
    param(126, "inverter.i_band", "A", POS, MOTOR, Slot::InverterIBand,
        "Current band of the dead time's sign: the error goes smoothly from -1 to +1 times its full value over |i| < i_band, where the switch node does not finish commutating within the dead time (estimate: 2 C_oss U_dc / t_dead = 0.05 A)"),
    param(127, "servo.i_offset_a", "A", NONE, MOTOR, Slot::ServoIOffsetA,
        "Offset of the phase-a current sensor: the servo measures i_a + i_offset_a (a torque ripple at f_e); 0: exact"),
    param(128, "servo.i_offset_b", "A", NONE, MOTOR, Slot::ServoIOffsetB,
        "Offset of the phase-b current sensor; phase c is computed from a and b"),
    param(129, "servo.i_gain_b", "1", (Some(-0.5), Some(0.5)), MOTOR, Slot::ServoIGainB,
        "Gain error of the phase-b current sensor against phase a: it measures (1 + i_gain_b) i_b (a torque ripple at 2 f_e); 0: exact"),
    param(657, "servo.f_sample", "Hz", (Some(0.0), Some(MAX_SAMPLE_RATE)), MOTOR, Slot::ServoFSample,
        "Sample rate of the digital drive: the current, speed and position loops run at the instants k / f_sample (time events in model exchange), the inverter holds each voltage command for a period (zero-order hold); 0: the continuous servo"),
    Spec {
        vr: 658, name: "servo.delay", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(0.0), Some(MAX_SAMPLE_DELAY as f64)), models: MOTOR, slot: Slot::ServoDelay,
        description: "Computation delay of the sampled drive in samples: the voltage computed at sample k is applied from sample k + delay on (servo.f_sample > 0 only)",
    },
    Spec {
        vr: 659, name: "servo.speed_divider", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(MAX_DIVIDER as f64)), models: MOTOR, slot: Slot::ServoSpeedDivider,
        description: "The sampled drive's speed loop runs every n-th sample, its q-current reference held between (servo.f_sample > 0 only)",
    },
    Spec {
        vr: 660, name: "servo.position_divider", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(MAX_DIVIDER as f64)), models: MOTOR, slot: Slot::ServoPositionDivider,
        description: "The sampled drive's position loop runs every n-th sample, its speed reference held between (servo.f_sample > 0 only)",
    },
    Spec {
        vr: 661, name: "encoder.bits", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(0.0), Some(MAX_ENCODER_BITS as f64)), models: MOTOR, slot: Slot::EncoderBits,
        description: "Encoder resolution in bits per revolution: the sampled drive reads the rotor angle rounded down to 2 pi / 2^bits and the speed as the change of that angle over the speed loop's period; 0: ideal angle and speed (servo.f_sample > 0 only)",
    },
    real(90, "servo.Kp_i", C::CalculatedParameter, V::Fixed, Some("Ohm"), None, NONE, MOTOR, Slot::ServoGain(0),
        "Current-loop proportional gain L_s 2 pi f_current"),
    real(91, "servo.Ki_i", C::CalculatedParameter, V::Fixed, Some("Ohm/s"), None, NONE, MOTOR, Slot::ServoGain(1),
        "Current-loop integral gain R 2 pi f_current"),
    real(92, "servo.Kp_w", C::CalculatedParameter, V::Fixed, Some("A.s/rad"), None, NONE, MOTOR, Slot::ServoGain(2),
        "Speed-loop proportional gain J 2 pi f_speed / K_t"),
    real(93, "servo.Ki_w", C::CalculatedParameter, V::Fixed, Some("A/rad"), None, NONE, MOTOR, Slot::ServoGain(3),
        "Speed-loop integral gain Kp_w 2 pi f_speed / 10"),
    real(94, "servo.Kp_x", C::CalculatedParameter, V::Fixed, Some("1/s"), None, NONE, MOTOR, Slot::ServoGain(4),
        "Position-loop gain 2 pi f_position (rotor angle error to speed reference)"),
    real(95, "servo.f_shaper", C::CalculatedParameter, V::Fixed, Some("Hz"), None, NONE, MOTOR, Slot::ServoGain(5),
        "Natural frequency the shaper is tuned to"),
    real(96, "servo.zeta_shaper", C::CalculatedParameter, V::Fixed, Some("1"), None, NONE, MOTOR, Slot::ServoGain(6),
        "Damping ratio the shaper is tuned to"),
    Spec {
        vr: 50, name: "solver.method", ty: Type::Enumeration("SolverMethod"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: EVERY, slot: Slot::SolverMethod,
        description: "Co-simulation integrator: dopri5 = 1, dop853 = 2 (adaptive: their steps span communication points while the importer changes nothing), fixed = 3 (classical Runge-Kutta 4 with the substep solver.h_fixed, the same cost every communication step: for real time); model exchange: the importer integrates",
    },
    param(650, "solver.h_fixed", "s", POS, EVERY, Slot::SolverHFixed,
        "Substep of solver.method = fixed: a communication step H takes ceil(H / h_fixed) equal substeps (H within a relative 1e-9 of a whole number of substeps takes that number), one more for each time event of the model inside a substep; the default models are stable up to 4e-4 s (docs/realtime.md); unused by the adaptive methods and in model exchange"),
    real(60, "arm.m", C::CalculatedParameter, V::Fixed, Some("kg"), None, NONE, BEAM, Slot::ArmMass, "Arm mass rho A L"),
    real(61, "arm.m_residual", C::CalculatedParameter, V::Fixed, Some("kg"), None, NONE, BEAM, Slot::ArmResidualMass,
        "Arm mass the retained modes leave out, m - sum Gamma_i^2: it moves rigidly with the base"),
    input(100, "supply.u_a", "V", MOTOR, Slot::VoltageA, "Phase a voltage (mode external)"),
    input(101, "supply.u_b", "V", MOTOR, Slot::VoltageB, "Phase b voltage (mode external)"),
    input(102, "supply.u_c", "V", MOTOR, Slot::VoltageC, "Phase c voltage (mode external)"),
    input(103, "slider.F_arm", "N", DRIVE | AXES, Slot::Force, "Force of the arm on the slider (connect FlexibleArm's arm.F_base)"),
    input(104, "slider.F_ext", "N", SYSTEM | ROBOT, Slot::Force, "External force on the slider in the direction of travel"),
    input(105, "base.a", "m/s2", ARM, Slot::BaseAccel, "Base acceleration (connect RPDrive's slider.a)"),
    input(106, "servo.x_ref", "m", MOTOR, Slot::XRef, "Servo position command (mode servo, profile external)"),
    input(107, "servo.speed_ref", "rad/s", MOTOR, Slot::SpeedRef, "Servo rotor speed command (mode servo, control speed)"),
    input(108, "servo.i_q_ref", "A", MOTOR, Slot::IqRef, "Servo q-current command (mode servo, control current)"),
    input(119, "motor.T_load", "N.m", MOTOR, Slot::LoadTorque, "Load torque on the rotor, opposing positive rotation"),
    output(200, "motor.speed", "rad/s", Some("rpm"), MOTOR, Slot::Speed, "Rotor speed"),
    output(201, "motor.theta", "rad", Some("deg"), MOTOR, Slot::Theta, "Rotor angle"),
    output(202, "motor.i_a", "A", None, MOTOR, Slot::CurrentA, "Phase a current"),
    output(203, "motor.i_b", "A", None, MOTOR, Slot::CurrentB, "Phase b current"),
    output(204, "motor.i_c", "A", None, MOTOR, Slot::CurrentC, "Phase c current"),
    output(205, "motor.torque", "N.m", None, MOTOR, Slot::Torque, "Magnetic torque on the rotor: electromagnetic, plus cogging when motor.T_cog > 0"),
    output(206, "motor.i_d", "A", None, MOTOR, Slot::CurrentD, "Direct-axis current (amplitude-invariant Park transform)"),
    output(207, "motor.i_q", "A", None, MOTOR, Slot::CurrentQ, "Quadrature-axis current; torque = 1.5 p psi_f i_q"),
    output(208, "motor.u_d", "V", None, MOTOR, Slot::VoltageD, "Direct-axis phase voltage"),
    output(209, "motor.u_q", "V", None, MOTOR, Slot::VoltageQ, "Quadrature-axis phase voltage"),
    output(210, "slider.x", "m", Some("mm"), MOTOR, Slot::SliderX, "Slider position"),
    output(211, "slider.v", "m/s", Some("mm/s"), MOTOR, Slot::SliderV, "Slider speed"),
    output(212, "slider.a", "m/s2", None, MOTOR, Slot::SliderA, "Slider acceleration (depends directly on the slider force input)"),
    output(213, "servo.x_cmd", "m", Some("mm"), MOTOR, Slot::ServoCommand,
        "Servo position command after shaping (mode servo, position control; else 0)"),
    output(214, "servo.error", "m", Some("mm"), MOTOR, Slot::ServoError,
        "Servo following error servo.x_cmd - slider.x (mode servo, position control; else 0)"),
    output(651, "inverter.u_a", "V", None, MOTOR, Slot::InverterU(0),
        "Phase a voltage applied to the winding: the servo inverter's output with the dead time's averaged error (mode servo), the V/f supply's (direct, ramp), supply.u_a (external); 0 in mode ideal"),
    output(652, "inverter.u_b", "V", None, MOTOR, Slot::InverterU(1), "Phase b voltage applied to the winding (see inverter.u_a)"),
    output(653, "inverter.u_c", "V", None, MOTOR, Slot::InverterU(2), "Phase c voltage applied to the winding (see inverter.u_a)"),
    output(220, "arm.w_tip", "m", Some("mm"), BEAM, Slot::TipDeflection, "Tip deflection relative to the base"),
    output(230, "arm.F_base", "N", None, BEAM, Slot::BaseForce,
        "Force of the arm's modes on the base (connect to RPDrive's slider.F_arm); depends on the arm's state only (and on base.omega)"),
    // The rotation axis (RPRobot and RPAxes): motor 1, of motor 2's type (physics.md), its
    // supply and servo, the reducer and the frame.
    Spec {
        vr: 400, name: "rot.supply.mode", ty: Type::Enumeration("SupplyMode"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(5.0)), models: ROT, slot: Slot::Rot(&Slot::SupplyMode),
        description: "Motor 1's supply: direct = 1, ramp = 2, ideal = 3 (the frame turns at 2 pi f / (p n_g) from t = 0), external = 4 (the default: inputs rot.supply.u_a, u_b, u_c, 0 a shorted winding), servo = 5",
    },
    real(401, "rot.supply.f", C::Parameter, V::Tunable, Some("Hz"), None, POS, ROT, Slot::Rot(&Slot::SupplyF),
        "Motor 1's supply frequency; the frame's synchronous speed is 60 f / (p n_g) r/min (tunable: the phase stays continuous)"),
    param(402, "rot.supply.t_ramp", "s", POS, ROT, Slot::Rot(&Slot::SupplyTRamp), "Ramp time of motor 1's V/f soft start (mode ramp)"),
    real(403, "rot.supply.k_U", C::Parameter, V::Tunable, Some("1"), None, POS, ROT, Slot::Rot(&Slot::SupplyKU),
        "Motor 1's amplitude rule: U = k_U psi_f 2 pi f"),
    Spec {
        vr: 410, name: "rot.motor.p", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(64.0)), models: ROT, slot: Slot::Rot(&Slot::MotorP),
        description: "Motor 1's pole pairs (the same motor as motor 2, paper)",
    },
    param(411, "rot.motor.R", "Ohm", POS, ROT, Slot::Rot(&Slot::MotorR), "Motor 1's stator phase resistance (estimate)"),
    param(412, "rot.motor.L", "H", POS, ROT, Slot::Rot(&Slot::MotorL), "Motor 1's self inductance of a phase (estimate)"),
    param(413, "rot.motor.M", "H", NONE, ROT, Slot::Rot(&Slot::MotorM), "Motor 1's mutual inductance between phases, negative (estimate)"),
    param(414, "rot.motor.psi_f", "Wb", POS, ROT, Slot::Rot(&Slot::MotorPsiF), "Motor 1's magnet flux linkage, peak per phase (from K_t = 0.50 N.m/A rms)"),
    param(415, "rot.motor.J", "kg.m2", POS, ROT, Slot::Rot(&Slot::MotorJ), "Motor 1's rotor inertia (paper, table 2-2); the frame sees n_g^2 J"),
    param(416, "rot.motor.R_b", "N.m.s/rad", POS, ROT, Slot::Rot(&Slot::MotorRB), "Motor 1's rotor viscous loss (estimate)"),
    real(417, "rot.motor.theta0", C::Parameter, V::Fixed, Some("rad"), Some("deg"), NONE, ROT, Slot::Rot(&Slot::MotorTheta0),
        "Motor 1's initial rotor angle; the frame starts at theta0 / n_g"),
    param(420, "rot.gear.ratio", "1", POS, ROT, Slot::GearRatio, "Reducer ratio n_g, motor 1 turns per frame turn, rigid (estimate)"),
    param(421, "rot.frame.J", "kg.m2", POS, ROT, Slot::FrameJ,
        "Inertia of the frame, the screw assembly and motor 2 about the vertical axis, without slider and arm (estimate)"),
    param(422, "rot.frame.R_phi", "N.m.s/rad", POS, ROT, Slot::FrameRPhi, "Frame bearing viscous loss (estimate)"),
    real(423, "slider.r0", C::Parameter, V::Fixed, Some("m"), Some("mm"), NONE, ROT, Slot::SliderR0,
        "Radius of the slider from the frame's axis at slider.x = 0; the arm's root is at r = r0 + slider.x (estimate)"),
    param(430, "rot.inverter.U_dc", "V", POS, ROT, Slot::Rot(&Slot::InverterUdc),
        "Motor 1's inverter DC-bus voltage (mode servo)"),
    param(662, "rot.servo.f_sample", "Hz", (Some(0.0), Some(MAX_SAMPLE_RATE)), ROT, Slot::Rot(&Slot::ServoFSample),
        "Sample rate of motor 1's digital drive (see servo.f_sample); 0: the continuous servo"),
    Spec {
        vr: 663, name: "rot.servo.delay", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(0.0), Some(MAX_SAMPLE_DELAY as f64)), models: ROT, slot: Slot::Rot(&Slot::ServoDelay),
        description: "Computation delay of motor 1's sampled drive in samples (see servo.delay)",
    },
    Spec {
        vr: 664, name: "rot.servo.speed_divider", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(MAX_DIVIDER as f64)), models: ROT, slot: Slot::Rot(&Slot::ServoSpeedDivider),
        description: "Motor 1's sampled speed loop runs every n-th sample (see servo.speed_divider)",
    },
    Spec {
        vr: 665, name: "rot.servo.position_divider", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(MAX_DIVIDER as f64)), models: ROT, slot: Slot::Rot(&Slot::ServoPositionDivider),
        description: "Motor 1's sampled position loop runs every n-th sample (see servo.position_divider)",
    },
    Spec {
        vr: 666, name: "rot.encoder.bits", ty: Type::Integer, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(0.0), Some(MAX_ENCODER_BITS as f64)), models: ROT, slot: Slot::Rot(&Slot::EncoderBits),
        description: "Motor 1's encoder resolution in bits per revolution of motor 1 (see encoder.bits); 0: ideal",
    },
    param(431, "rot.servo.i_max", "A", POS, ROT, Slot::Rot(&Slot::ServoIMax), "Motor 1's current limit, peak phase current (estimate: 3 x rated)"),
    param(432, "rot.servo.f_current", "Hz", POS, ROT, Slot::Rot(&Slot::ServoFCurrent), "Motor 1's current-loop bandwidth (estimate)"),
    param(433, "rot.servo.f_speed", "Hz", POS, ROT, Slot::Rot(&Slot::ServoFSpeed),
        "Motor 1's speed-loop bandwidth: K_p = J w / K_t with J the rotor and, through the reducer, the frame, the slider and the arm's rigid share at the start radius (estimate)"),
    param(434, "rot.servo.f_position", "Hz", POS, ROT, Slot::Rot(&Slot::ServoFPosition),
        "Motor 1's position-loop bandwidth: K_p = w on the motor angle n_g phi (estimate)"),
    param(435, "rot.servo.k_ff", "1", (Some(0.0), Some(1.0)), ROT, Slot::Rot(&Slot::ServoKff), "Motor 1's speed feed-forward gain"),
    Spec {
        vr: 436, name: "rot.servo.control", ty: Type::Enumeration("ServoControl"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: ROT, slot: Slot::Rot(&Slot::ServoControl),
        description: "Motor 1's outermost closed loop: position = 1, speed = 2, current = 3",
    },
    Spec {
        vr: 437, name: "rot.servo.profile", ty: Type::Enumeration("MoveProfile"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: ROT, slot: Slot::Rot(&Slot::ServoProfile),
        description: "Frame angle command: external = 1 (rot.servo.x_ref), trapezoid = 2, scurve = 3 (S-curve)",
    },
    real(438, "rot.servo.distance", C::Parameter, V::Fixed, Some("rad"), Some("deg"), NONE, ROT, Slot::Rot(&Slot::ServoDistance),
        "Frame move from the initial angle (built-in profiles; estimate: a quarter turn)"),
    param(439, "rot.servo.v_max", "rad/s", POS, ROT, Slot::Rot(&Slot::ServoVMax), "Frame speed limit of the move (estimate)"),
    param(440, "rot.servo.a_max", "rad/s2", POS, ROT, Slot::Rot(&Slot::ServoAMax), "Frame acceleration limit of the move (estimate)"),
    param(441, "rot.servo.j_max", "rad/s3", POS, ROT, Slot::Rot(&Slot::ServoJMax), "Frame jerk limit of the S-curve move (estimate)"),
    param(442, "rot.servo.t_start", "s", POS, ROT, Slot::Rot(&Slot::ServoTStart), "Start time of the frame's move"),
    Spec {
        vr: 443, name: "rot.servo.shaper", ty: Type::Enumeration("Shaper"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(3.0)), models: ROT, slot: Slot::Rot(&Slot::ServoShaper),
        description: "Input shaper on the frame's move: none = 1, ZV = 2, ZVD = 3",
    },
    param(444, "rot.servo.shaper_f", "Hz", POS, ROT, Slot::Rot(&Slot::ServoShaperF),
        "Frame shaper frequency with damping arm.zeta; 0 tunes it to the mode rot.servo.shaper_tuning names (RPAxes: arm.f[1] of the default arm)"),
    Spec {
        vr: 445, name: "rot.servo.shaper_tuning", ty: Type::Enumeration("ShaperTuning"), causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: (Some(1.0), Some(2.0)), models: ROBOT, slot: Slot::Rot(&Slot::ServoShaperTuning),
        description: "Mode the frame's shaper is tuned to when rot.servo.shaper_f = 0: clamped = 1 (arm.f[1], arm.zeta), closed_loop = 2 (the arm-dominated mode of the robot with both servos linearized at standstill)",
    },
    real(450, "rot.servo.Kp_i", C::CalculatedParameter, V::Fixed, Some("Ohm"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(0)),
        "Motor 1's current-loop proportional gain"),
    real(451, "rot.servo.Ki_i", C::CalculatedParameter, V::Fixed, Some("Ohm/s"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(1)),
        "Motor 1's current-loop integral gain"),
    real(452, "rot.servo.Kp_w", C::CalculatedParameter, V::Fixed, Some("A.s/rad"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(2)),
        "Motor 1's speed-loop proportional gain"),
    real(453, "rot.servo.Ki_w", C::CalculatedParameter, V::Fixed, Some("A/rad"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(3)),
        "Motor 1's speed-loop integral gain"),
    real(454, "rot.servo.Kp_x", C::CalculatedParameter, V::Fixed, Some("1/s"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(4)),
        "Motor 1's position-loop gain (rotor angle error to speed reference)"),
    real(455, "rot.servo.f_shaper", C::CalculatedParameter, V::Fixed, Some("Hz"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(5)),
        "Natural frequency the frame's shaper is tuned to"),
    real(456, "rot.servo.zeta_shaper", C::CalculatedParameter, V::Fixed, Some("1"), None, NONE, ROT, Slot::Rot(&Slot::ServoGain(6)),
        "Damping ratio the frame's shaper is tuned to"),
    param(460, "payload.m", "kg", POS, AXES, Slot::PayloadM,
        "Mass carried along the arm's axis: set it to FlexibleArm's arm.m when the two are coupled"),
    real(461, "payload.s", C::Parameter, V::Fixed, Some("kg.m"), None, NONE, AXES, Slot::PayloadS,
        "First moment about the root of the arm's rigid share: set it to FlexibleArm's arm.s_residual"),
    param(462, "payload.J", "kg.m2", POS, AXES, Slot::PayloadJ,
        "Second moment about the root of the arm's rigid share: set it to FlexibleArm's arm.J_residual"),
    real(465, "arm.s_residual", C::CalculatedParameter, V::Fixed, Some("kg.m"), None, NONE, TURNING, Slot::ArmResidualFirstMoment,
        "First moment about the root the retained modes leave out, m L / 2 - Gamma.Lambda: it turns rigidly with the base"),
    real(466, "arm.J_residual", C::CalculatedParameter, V::Fixed, Some("kg.m2"), None, NONE, TURNING, Slot::ArmResidualSecondMoment,
        "Second moment about the root the retained modes leave out, m L^2 / 3 - Lambda.Lambda"),
    input(470, "rot.supply.u_a", "V", ROT, Slot::Rot(&Slot::VoltageA), "Motor 1's phase a voltage (mode external)"),
    input(471, "rot.supply.u_b", "V", ROT, Slot::Rot(&Slot::VoltageB), "Motor 1's phase b voltage (mode external)"),
    input(472, "rot.supply.u_c", "V", ROT, Slot::Rot(&Slot::VoltageC), "Motor 1's phase c voltage (mode external)"),
    input(473, "rot.servo.x_ref", "rad", ROT, Slot::Rot(&Slot::XRef), "Frame angle command (mode servo, profile external)"),
    input(474, "rot.servo.speed_ref", "rad/s", ROT, Slot::Rot(&Slot::SpeedRef), "Motor 1's rotor speed command (mode servo, control speed)"),
    input(475, "rot.servo.i_q_ref", "A", ROT, Slot::Rot(&Slot::IqRef), "Motor 1's q-current command (mode servo, control current)"),
    input(476, "base.a_y", "m/s2", ARM, Slot::BaseAccelY,
        "Base acceleration along the arm's axis, in the turning frame (connect RPAxes's slider.a_y; 0: a base that does not turn)"),
    input(477, "base.omega", "rad/s", ARM, Slot::BaseOmega, "Rotation rate of the base's frame about the vertical (connect RPAxes's rot.omega)"),
    input(478, "base.alpha", "rad/s2", ARM, Slot::BaseAlpha, "Angular acceleration of the base's frame (connect RPAxes's rot.alpha)"),
    input(479, "slider.F_arm_y", "N", AXES, Slot::ArmForceYIn, "Force of the arm on the slider along the arm's axis (connect FlexibleArm's arm.F_axial)"),
    input(480, "rot.M_arm", "N.m", AXES, Slot::ArmMomentIn, "Moment of the arm about the vertical through its root (connect FlexibleArm's arm.M_base)"),
    input(481, "payload.I_xy", "kg", AXES, Slot::ArmInertiaIn(0), "State-dependent inertia of the arm coupling a_x and a_y (connect FlexibleArm's arm.I_xy)"),
    input(482, "payload.I_yy", "kg", AXES, Slot::ArmInertiaIn(1), "State-dependent inertia of the arm along its axis (connect FlexibleArm's arm.I_yy)"),
    input(483, "payload.I_xa", "kg.m", AXES, Slot::ArmInertiaIn(2), "State-dependent inertia coupling a_x and alpha (connect FlexibleArm's arm.I_xa)"),
    input(484, "payload.I_ya", "kg.m", AXES, Slot::ArmInertiaIn(3), "State-dependent inertia coupling a_y and alpha (connect FlexibleArm's arm.I_ya)"),
    input(485, "payload.I_aa", "kg.m2", AXES, Slot::ArmInertiaIn(4), "State-dependent rotary inertia of the arm (connect FlexibleArm's arm.I_aa)"),
    output(500, "rot.phi", "rad", Some("deg"), ROT, Slot::FramePhi, "Frame angle"),
    output(501, "rot.omega", "rad/s", Some("rpm"), ROT, Slot::FrameOmega, "Frame rotation rate (connect to FlexibleArm's base.omega)"),
    output(502, "rot.alpha", "rad/s2", None, ROT, Slot::FrameAlpha,
        "Frame angular acceleration (connect to FlexibleArm's base.alpha; depends directly on the arm's reaction inputs)"),
    output(503, "rot.motor.speed", "rad/s", Some("rpm"), ROT, Slot::Rot(&Slot::Speed), "Motor 1's rotor speed n_g rot.omega"),
    output(504, "rot.motor.theta", "rad", Some("deg"), ROT, Slot::Rot(&Slot::Theta), "Motor 1's rotor angle n_g rot.phi"),
    output(505, "rot.motor.i_a", "A", None, ROT, Slot::Rot(&Slot::CurrentA), "Motor 1's phase a current"),
    output(506, "rot.motor.i_b", "A", None, ROT, Slot::Rot(&Slot::CurrentB), "Motor 1's phase b current"),
    output(507, "rot.motor.i_c", "A", None, ROT, Slot::Rot(&Slot::CurrentC), "Motor 1's phase c current"),
    output(508, "rot.motor.torque", "N.m", None, ROT, Slot::Rot(&Slot::Torque), "Motor 1's electromagnetic torque (the frame gets n_g times it)"),
    output(509, "rot.motor.i_d", "A", None, ROT, Slot::Rot(&Slot::CurrentD), "Motor 1's direct-axis current"),
    output(510, "rot.motor.i_q", "A", None, ROT, Slot::Rot(&Slot::CurrentQ), "Motor 1's quadrature-axis current"),
    output(511, "rot.motor.u_d", "V", None, ROT, Slot::Rot(&Slot::VoltageD), "Motor 1's direct-axis phase voltage"),
    output(512, "rot.motor.u_q", "V", None, ROT, Slot::Rot(&Slot::VoltageQ), "Motor 1's quadrature-axis phase voltage"),
    output(513, "rot.servo.x_cmd", "rad", Some("deg"), ROT, Slot::Rot(&Slot::ServoCommand),
        "Frame angle command after shaping (rot.supply.mode servo, position control; else 0)"),
    output(514, "rot.servo.error", "rad", Some("deg"), ROT, Slot::Rot(&Slot::ServoError),
        "Frame following error rot.servo.x_cmd - rot.phi (rot.supply.mode servo, position control; else 0)"),
    output(515, "slider.a_x", "m/s2", None, ROT, Slot::SliderAx,
        "Slider acceleration along the screw in the turning frame, slider.a - omega^2 r (connect to FlexibleArm's base.a)"),
    output(516, "slider.a_y", "m/s2", None, ROT, Slot::SliderAy,
        "Slider acceleration across the screw, along the arm, r alpha + 2 slider.v omega (connect to FlexibleArm's base.a_y)"),
    output(517, "arm.F_axial", "N", None, TURNING, Slot::AxialForce,
        "Force of the arm on its root along the arm beyond its rigid share (connect to RPAxes's slider.F_arm_y); depends on the arm's state and base.omega"),
    output(518, "arm.M_base", "N.m", None, TURNING, Slot::BaseMoment,
        "Moment of the arm on its root about the vertical beyond its rigid share (connect to RPAxes's rot.M_arm; the frame gets M_base + r F_axial); depends on the arm's state and base.omega"),
    output(519, "arm.I_xy", "kg", None, TURNING, Slot::ArmInertia(0), "State-dependent inertia Gamma.H q coupling a_x and a_y (connect to RPAxes's payload.I_xy)"),
    output(520, "arm.I_yy", "kg", None, TURNING, Slot::ArmInertia(1), "State-dependent inertia -|H q|^2 along the arm (connect to RPAxes's payload.I_yy)"),
    output(521, "arm.I_xa", "kg.m", None, TURNING, Slot::ArmInertia(2), "State-dependent inertia q.H q / 2 coupling a_x and alpha (connect to RPAxes's payload.I_xa)"),
    output(522, "arm.I_ya", "kg.m", None, TURNING, Slot::ArmInertia(3), "State-dependent inertia Gamma.q - Lambda.H q coupling a_y and alpha (connect to RPAxes's payload.I_ya)"),
    output(523, "arm.I_aa", "kg.m2", None, TURNING, Slot::ArmInertia(4), "State-dependent rotary inertia q.(I - G) q (connect to RPAxes's payload.I_aa)"),
    output(524, "tip.x", "m", Some("mm"), ROBOT, Slot::TipX, "End effector (arm tip) position in the ground frame, x"),
    output(654, "rot.inverter.u_a", "V", None, ROT, Slot::Rot(&Slot::InverterU(0)),
        "Motor 1's phase a voltage applied to its winding: its servo inverter's (rot.supply.mode servo), its V/f supply's (direct, ramp), rot.supply.u_a (external); 0 in mode ideal"),
    output(655, "rot.inverter.u_b", "V", None, ROT, Slot::Rot(&Slot::InverterU(1)), "Motor 1's phase b voltage applied to its winding (see rot.inverter.u_a)"),
    output(656, "rot.inverter.u_c", "V", None, ROT, Slot::Rot(&Slot::InverterU(2)), "Motor 1's phase c voltage applied to its winding (see rot.inverter.u_a)"),
    output(525, "tip.y", "m", Some("mm"), ROBOT, Slot::TipY, "End effector (arm tip) position in the ground frame, y"),
    // Vibration control (issue 30): the payload, the sensors a real arm carries, a tip force
    // and the servo's added q current (physics.md, "Payload, sensors and a tip force").
    param(700, "arm.m_tip", "kg", (Some(0.0), Some(15.0)), BEAM, Slot::ArmTipMass,
        "Point mass at the arm's tip, the payload: the modes solve the tip-mass frequency equation, mass-normalised with it; 0: the empty arm"),
    input(701, "arm.F_tip", "N", BEAM, Slot::TipForce,
        "Force at the arm's tip along the bending direction (a hammer test, a collision): phi_i(L) F_tip on each mode, the rest reaches the base through the arm"),
    input(702, "servo.i_q_ff", "A", SYSTEM | ROBOT, Slot::IqFf,
        "q current added to the servo's speed-loop output (to servo.i_q_ref in current control), within the current limit: an outer damping controller's command (mode servo)"),
    input(703, "rot.servo.i_q_ff", "A", ROBOT, Slot::Rot(&Slot::IqFf),
        "q current added to motor 1's speed-loop output (rot.supply.mode servo)"),
    output(710, "arm.strain_root", "1", None, BEAM, Slot::Strain,
        "Surface strain at the clamp, (h / 2) sum phi_i''(0) q_i (a strain gauge at the root)"),
    output(711, "arm.a_tip", "m/s2", None, BEAM, Slot::TipAccel,
        "Tip acceleration along the bending direction, slider.a + sum phi_i(L) q_i'' on a base that does not turn (an accelerometer at the tip; depends directly on the tip force and the base's acceleration)"),
    // Friction and end stops (physics.md, "Friction and end stops"): every default the smooth
    // model. F_s comes before F_c and the stops' switch after their ends, so that setting
    // them in order of value reference meets the relations checked at each set.
    param(600, "slider.F_s", "N", (Some(0.0), Some(MAX_FRICTION)), MOTOR, Slot::SliderFS,
        "Static (breakaway) friction of the guide and the nut: at rest the slider stays held while the rest of the machine pushes with at most F_s (0: no friction)"),
    param(601, "slider.F_c", "N", POS, MOTOR, Slot::SliderFC,
        "Coulomb (sliding) friction of the guide and the nut, at most slider.F_s; sliding at v the friction is F_c + (F_s - F_c) exp(-(v / v_s)^2) against the motion"),
    real(602, "slider.v_s", C::Parameter, V::Fixed, Some("m/s"), Some("mm/s"), POS, MOTOR, Slot::SliderVS,
        "Stribeck velocity: the friction falls from F_s toward F_c over about v_s"),
    real(603, "slider.x_min", C::Parameter, V::Fixed, Some("m"), Some("mm"), NONE, MOTOR, Slot::SliderXMin,
        "Lower end of the travel: the stop there pushes the slider forward while slider.x < x_min (with slider.stops on)"),
    real(604, "slider.x_max", C::Parameter, V::Fixed, Some("m"), Some("mm"), NONE, MOTOR, Slot::SliderXMax,
        "Upper end of the travel: the stop there pushes back while slider.x > x_max (with slider.stops on), never pulls"),
    param(605, "slider.k_stop", "N/m", (Some(0.0), Some(MAX_STOP_STIFFNESS)), MOTOR, Slot::SliderKStop, "Contact stiffness of the end stops"),
    param(606, "slider.d_stop", "N.s/m", (Some(0.0), Some(MAX_STOP_DAMPING)), MOTOR, Slot::SliderDStop,
        "Contact damping of the end stops: a stop pushes with max(0, k_stop d + d_stop d'), d the penetration"),
    Spec {
        vr: 607, name: "slider.stops", ty: Type::Boolean, causality: C::Parameter, variability: V::Fixed,
        unit: None, display: None, range: NONE, models: MOTOR, slot: Slot::SliderStops,
        description: "End stops at slider.x_min and slider.x_max (false: unlimited travel, the smooth model)",
    },
    param(610, "rot.frame.T_s", "N.m", (Some(0.0), Some(MAX_FRICTION)), ROT, Slot::FrameTS,
        "Static friction of the frame bearing: at rest the frame stays held while the rest of the machine turns it with at most T_s (0: no friction)"),
    param(611, "rot.frame.T_c", "N.m", POS, ROT, Slot::FrameTC,
        "Coulomb friction of the frame bearing, at most rot.frame.T_s; turning at omega it is T_c + (T_s - T_c) exp(-(omega / omega_s)^2) against the motion"),
    param(612, "rot.frame.omega_s", "rad/s", POS, ROT, Slot::FrameOmegaS,
        "Stribeck rate of the frame bearing: the friction falls from T_s toward T_c over about omega_s"),
    output(620, "slider.F_fr", "N", None, MOTOR, Slot::FrictionForce,
        "Friction force on the slider (guide and nut, beside slider.R_f): the sliding law's, or while slider.stuck the force that holds it"),
    output(621, "slider.F_stop", "N", None, MOTOR, Slot::StopForce,
        "Force of the end stops on the slider (negative at x_max, positive at x_min, 0 out of contact)"),
    Spec {
        vr: 622, name: "slider.stuck", ty: Type::Boolean, causality: C::Output, variability: V::Discrete,
        unit: None, display: None, range: NONE, models: MOTOR, slot: Slot::SliderStuck,
        description: "Whether friction holds the slider (it changes at events only)",
    },
    output(623, "rot.frame.T_fr", "N.m", None, ROT, Slot::FrameFrictionTorque,
        "Friction torque of the frame bearing (beside rot.frame.R_phi): the sliding law's, or while rot.frame.stuck the torque that holds it"),
    Spec {
        vr: 624, name: "rot.frame.stuck", ty: Type::Boolean, causality: C::Output, variability: V::Discrete,
        unit: None, display: None, range: NONE, models: ROT, slot: Slot::FrameStuck,
        description: "Whether friction holds the frame (it changes at events only)",
    },
];

fn build_table() -> Vec<Variable> {
    let mut v: Vec<Variable> = SPECS.iter().map(from_spec).collect();
    // Arrays, one element per possible mode; elements beyond arm.n_modes read 0.
    for i in 0..MAX_MODES {
        v.push(Variable {
            vr: 62 + i as u32,
            name: format!("arm.f[{}]", i + 1),
            ty: Type::Real,
            causality: C::CalculatedParameter,
            variability: V::Fixed,
            unit: Some("Hz"),
            display_unit: None,
            description: format!(
                "Natural frequency of bending mode {} (0 if not retained)",
                i + 1
            ),
            min: None,
            max: None,
            slot: Slot::ArmFrequency(i),
            models: BEAM,
        });
        v.push(Variable {
            vr: 221 + i as u32,
            name: format!("arm.w_mode[{}]", i + 1),
            ty: Type::Real,
            causality: C::Output,
            variability: V::Continuous,
            unit: Some("m"),
            display_unit: Some("mm"),
            description: format!(
                "Tip deflection contributed by mode {} (0 if not retained)",
                i + 1
            ),
            min: None,
            max: None,
            slot: Slot::ModeDeflection(i),
            models: BEAM,
        });
    }
    add_states(&mut v);
    v.sort_by_key(|x| x.vr);
    v
}

/// The continuous states for model exchange: locals for the twist and the modal coordinates
/// (the other states are outputs already), and one `der(...)` per state, vr 300 + index.
fn add_states(v: &mut Vec<Variable>) {
    let local = |vr: u32,
                 name: String,
                 unit: Option<&'static str>,
                 models: u8,
                 slot: Slot,
                 description: String| Variable {
        vr,
        name,
        ty: Type::Real,
        causality: C::Local,
        variability: V::Continuous,
        unit,
        display_unit: None,
        description,
        min: None,
        max: None,
        slot,
        models,
    };
    v.push(local(
        240,
        "screw.twist".into(),
        Some("rad"),
        MOTOR,
        Slot::State(ix::TWIST),
        "Screw twist theta - 2 pi x / lead (continuous state)".into(),
    ));
    for (k, (name, unit, what)) in [
        ("servo.z_d", "V", "d-current PI"),
        ("servo.z_q", "V", "q-current PI"),
        ("servo.z_w", "A", "speed PI"),
    ]
    .into_iter()
    .enumerate()
    {
        v.push(local(
            241 + k as u32,
            name.into(),
            Some(unit),
            MOTOR,
            Slot::State(ix::Z_D + k),
            format!("Integral term of the {what} (continuous state; 0 outside mode servo)"),
        ));
    }
    for i in 0..MAX_MODES {
        v.push(local(
            250 + i as u32,
            format!("arm.q[{}]", i + 1),
            Some("sqrt(kg).m"),
            BEAM,
            Slot::State(ix::Q + i),
            format!("Modal coordinate of mode {} (continuous state)", i + 1),
        ));
        v.push(local(
            260 + i as u32,
            format!("arm.qd[{}]", i + 1),
            Some("sqrt(kg).m/s"),
            BEAM,
            Slot::State(ix::QD + i),
            format!("Modal velocity of mode {} (continuous state)", i + 1),
        ));
    }
    // The event indicators (model exchange: numberOfEventIndicators; FMI 3.0 declares each
    // by its variable).
    for (k, (name, models, what)) in [
        ("slider.z_friction", MOTOR, "the slider's friction: sliding, its speed over slider.v_s (+1e-12); stuck, 1 - |F_a| / F_s"),
        ("slider.z_stop_max", MOTOR, "the stop at slider.x_max: the contact force over the force of 1 mm, negative while free (+1e-12)"),
        ("slider.z_stop_min", MOTOR, "the stop at slider.x_min, as slider.z_stop_max"),
        ("rot.frame.z_friction", ROT, "the frame bearing's friction, as slider.z_friction"),
    ]
    .into_iter()
    .enumerate()
    {
        v.push(local(
            630 + k as u32,
            name.into(),
            Some("1"),
            models,
            Slot::EventIndicator(k),
            format!("Event indicator of {what}; positive while the mode holds, 1 while the switch is off"),
        ));
    }
    let der_units: [(&str, Option<&'static str>); 9] = [
        ("motor.i_a", Some("A/s")),
        ("motor.i_b", Some("A/s")),
        ("screw.twist", Some("rad/s")),
        ("motor.speed", Some("rad/s2")),
        ("slider.x", Some("m/s")),
        ("slider.v", Some("m/s2")),
        ("servo.z_d", Some("V/s")),
        ("servo.z_q", Some("V/s")),
        ("servo.z_w", Some("A/s")),
    ];
    for (i, (name, unit)) in der_units.iter().enumerate() {
        v.push(local(
            derivative_vr(i),
            format!("der({name})"),
            *unit,
            MOTOR,
            Slot::Derivative(i),
            format!("Time derivative of {name}"),
        ));
    }
    for (k, (name, unit, what)) in [
        ("rot.servo.z_d", "V", "d-current PI"),
        ("rot.servo.z_q", "V", "q-current PI"),
        ("rot.servo.z_w", "A", "speed PI"),
    ]
    .into_iter()
    .enumerate()
    {
        v.push(local(
            530 + k as u32,
            name.into(),
            Some(unit),
            ROT,
            Slot::State(ix::ROT_Z_D + k),
            format!("Integral term of motor 1's {what} (continuous state; 0 outside rot.supply.mode servo)"),
        ));
    }
    let rot_units: [(&str, Option<&'static str>); 7] = [
        ("rot.motor.i_a", Some("A/s")),
        ("rot.motor.i_b", Some("A/s")),
        ("rot.phi", Some("rad/s")),
        ("rot.omega", Some("rad/s2")),
        ("rot.servo.z_d", Some("V/s")),
        ("rot.servo.z_q", Some("V/s")),
        ("rot.servo.z_w", Some("A/s")),
    ];
    for (k, (name, unit)) in rot_units.iter().enumerate() {
        v.push(local(
            derivative_vr(ix::ROT_I_A + k),
            format!("der({name})"),
            *unit,
            ROT,
            Slot::Derivative(ix::ROT_I_A + k),
            format!("Time derivative of {name}"),
        ));
    }
    for i in 0..MAX_MODES {
        v.push(local(
            derivative_vr(ix::Q + i),
            format!("der(arm.q[{}])", i + 1),
            Some("sqrt(kg).m/s"),
            BEAM,
            Slot::Derivative(ix::Q + i),
            format!("Time derivative of arm.q[{}]", i + 1),
        ));
        v.push(local(
            derivative_vr(ix::QD + i),
            format!("der(arm.qd[{}])", i + 1),
            Some("sqrt(kg).m/s2"),
            BEAM,
            Slot::Derivative(ix::QD + i),
            format!("Time derivative of arm.qd[{}]", i + 1),
        ));
    }
}

/// The number of event indicators of `kind`: its variables `slider.z_friction`,
/// `slider.z_stop_max`, `slider.z_stop_min` and (RPRobot, RPAxes) `rot.frame.z_friction`, in
/// value-reference order, the order of fmi2GetEventIndicators (none for RPController).
pub fn event_indicator_count(kind: ModelKind) -> usize {
    kind.plant().map_or(0, indicator_count)
}

/// Value reference of der(state i): 300 + i, so that the derivatives' order by value reference
/// is the state order.
fn derivative_vr(i: usize) -> u32 {
    300 + i as u32
}

/// The state vector component a variable holds, if it is a continuous state.
pub fn state_index(slot: Slot) -> Option<usize> {
    match slot {
        Slot::CurrentA => Some(ix::I_A),
        Slot::CurrentB => Some(ix::I_B),
        Slot::Speed => Some(ix::OMEGA),
        Slot::SliderX => Some(ix::X),
        Slot::SliderV => Some(ix::V),
        Slot::State(i) => Some(i),
        Slot::Rot(Slot::CurrentA) => Some(ix::ROT_I_A),
        Slot::Rot(Slot::CurrentB) => Some(ix::ROT_I_B),
        Slot::FramePhi => Some(ix::PHI),
        Slot::FrameOmega => Some(ix::FRAME_W),
        _ => None,
    }
}

/// Index of an input slot in the simulation's input vector (u_a, u_b, u_c, force, base_a).
pub fn input_index(slot: Slot) -> Option<usize> {
    match slot {
        Slot::VoltageA => Some(0),
        Slot::VoltageB => Some(1),
        Slot::VoltageC => Some(2),
        Slot::Force => Some(3),
        Slot::BaseAccel => Some(4),
        Slot::XRef => Some(5),
        Slot::SpeedRef => Some(6),
        Slot::IqRef => Some(7),
        Slot::LoadTorque => Some(8),
        Slot::Rot(Slot::VoltageA) => Some(9),
        Slot::Rot(Slot::VoltageB) => Some(10),
        Slot::Rot(Slot::VoltageC) => Some(11),
        Slot::Rot(Slot::XRef) => Some(12),
        Slot::Rot(Slot::SpeedRef) => Some(13),
        Slot::Rot(Slot::IqRef) => Some(14),
        Slot::BaseAccelY => Some(15),
        Slot::BaseOmega => Some(16),
        Slot::BaseAlpha => Some(17),
        Slot::ArmForceYIn => Some(18),
        Slot::ArmMomentIn => Some(19),
        Slot::ArmInertiaIn(k) if k < 5 => Some(20 + k),
        Slot::TipForce => Some(25),
        Slot::IqFf => Some(26),
        Slot::Rot(Slot::IqFf) => Some(27),
        _ => None,
    }
}

/// The continuous states of `kind`, as indices of the state vector, in model-exchange order
/// (the state vector's order: the translational drive, the arm's modes, the rotation axis);
/// none for the controller.
pub fn state_indices(kind: ModelKind) -> &'static [usize] {
    if kind.is_controller() {
        return &[];
    }
    static STATES: OnceLock<[Vec<usize>; 5]> = OnceLock::new();
    let all = STATES.get_or_init(|| {
        ModelKind::ALL.map(|k| {
            let (a, b) = match k {
                ModelKind::RpDrive => (0..ix::Q, 0..0),
                ModelKind::FlexibleArm => (ix::Q..ix::ROT_I_A, 0..0),
                ModelKind::RpSystem => (0..ix::ROT_I_A, 0..0),
                ModelKind::RpRobot => (0..NX, 0..0),
                ModelKind::RpAxes => (0..ix::Q, ix::ROT_I_A..NX),
                ModelKind::RpController => (0..0, 0..0),
            };
            a.chain(b).collect()
        })
    });
    &all[kind_index(kind)]
}

/// The position of `kind` in [`ModelKind::ALL`].
fn kind_index(kind: ModelKind) -> usize {
    ModelKind::ALL.iter().position(|k| *k == kind).unwrap_or(0)
}

fn from_spec(s: &Spec) -> Variable {
    Variable {
        vr: s.vr,
        name: s.name.to_string(),
        ty: s.ty,
        causality: s.causality,
        variability: s.variability,
        unit: s.unit.filter(|u| !u.is_empty()),
        display_unit: s.display,
        description: s.description.to_string(),
        min: s.range.0,
        max: s.range.1,
        slot: s.slot,
        models: s.models,
    }
}

/// Every variable of every model, ordered by value reference.
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(build_table)
}

/// The variables of `kind`, in modelDescription order (ordered by value reference).
pub fn variables(kind: ModelKind) -> impl Iterator<Item = &'static Variable> {
    let rows = if kind.is_controller() {
        controller::table()
    } else {
        table()
    };
    rows.iter().filter(move |v| v.in_model(kind))
}

/// Value of a parameter slot in `p` (None for slots that are not parameters).
pub fn parameter_value(p: &Params, slot: Slot) -> Option<f64> {
    if let Slot::Rot(inner) = slot {
        return axis_value(&p.rot.supply, &p.rot.motor, &p.rot.servo, *inner);
    }
    if let Some(v) = axis_value(&p.supply, &p.motor, &p.servo, slot) {
        return Some(v);
    }
    Some(match slot {
        Slot::GearRatio => p.rot.gear_ratio,
        Slot::FrameJ => p.rot.frame_j,
        Slot::FrameRPhi => p.rot.r_phi,
        Slot::SliderR0 => p.slider.r0,
        Slot::PayloadM => p.payload.m,
        Slot::PayloadS => p.payload.s,
        Slot::PayloadJ => p.payload.j,
        Slot::ScrewLead => p.screw.lead,
        Slot::ScrewJ => p.screw.j,
        Slot::ScrewK => p.screw.k,
        Slot::SliderM => p.slider.m,
        Slot::SliderRF => p.slider.r_f,
        Slot::SliderPayload => p.slider.m_payload,
        Slot::ArmLength => p.arm.length,
        Slot::ArmWidth => p.arm.width,
        Slot::ArmThickness => p.arm.thickness,
        Slot::ArmRho => p.arm.rho,
        Slot::ArmE => p.arm.e,
        Slot::ArmZeta => p.arm.zeta,
        Slot::ArmNModes => p.arm.n_modes as f64,
        Slot::BaseV0 => p.arm.v0,
        Slot::ArmTipMass => p.arm.m_tip,
        Slot::SolverMethod => p.method as i32 as f64,
        Slot::SliderFC => p.slider.friction.coulomb,
        Slot::SliderFS => p.slider.friction.stiction,
        Slot::SliderVS => p.slider.friction.stribeck,
        Slot::SliderStops => f64::from(u8::from(p.slider.stops.on)),
        Slot::SliderXMin => p.slider.stops.x_min,
        Slot::SliderXMax => p.slider.stops.x_max,
        Slot::SliderKStop => p.slider.stops.k,
        Slot::SliderDStop => p.slider.stops.d,
        Slot::FrameTC => p.rot.friction.coulomb,
        Slot::FrameTS => p.rot.friction.stiction,
        Slot::FrameOmegaS => p.rot.friction.stribeck,
        Slot::SolverHFixed => p.h_fixed,
        _ => return None,
    })
}

/// Value of a supply, motor, inverter or servo parameter slot of one axis.
fn axis_value(s: &Supply, m: &Motor, v: &Servo, slot: Slot) -> Option<f64> {
    Some(match slot {
        Slot::SupplyMode => s.mode as i32 as f64,
        Slot::SupplyF => s.f,
        Slot::SupplyTRamp => s.t_ramp,
        Slot::SupplyKU => s.k_u,
        Slot::MotorP => f64::from(m.p),
        Slot::MotorR => m.r,
        Slot::MotorL => m.l,
        Slot::MotorM => m.m,
        Slot::MotorPsiF => m.psi_f,
        Slot::MotorJ => m.j,
        Slot::MotorRB => m.r_b,
        Slot::MotorTheta0 => m.theta0,
        Slot::MotorPsi5 => m.psi_5,
        Slot::MotorPsi7 => m.psi_7,
        Slot::MotorTCog => m.t_cog,
        Slot::MotorNCog => f64::from(m.n_cog),
        Slot::InverterUdc => v.u_dc,
        Slot::ServoIMax => v.i_max,
        Slot::ServoFCurrent => v.f_current,
        Slot::ServoFSpeed => v.f_speed,
        Slot::ServoFPosition => v.f_position,
        Slot::ServoKff => v.k_ff,
        Slot::ServoControl => v.control as i32 as f64,
        Slot::ServoProfile => v.profile as i32 as f64,
        Slot::ServoDistance => v.distance,
        Slot::ServoVMax => v.v_max,
        Slot::ServoAMax => v.a_max,
        Slot::ServoJMax => v.j_max,
        Slot::ServoTStart => v.t_start,
        Slot::ServoShaper => v.shaper as i32 as f64,
        Slot::ServoShaperF => v.shaper_f,
        Slot::ServoShaperTuning => v.shaper_tuning as i32 as f64,
        Slot::InverterTDead => v.t_dead,
        Slot::InverterFSw => v.f_sw,
        Slot::InverterIBand => v.i_band,
        Slot::ServoIOffsetA => v.i_offset_a,
        Slot::ServoIOffsetB => v.i_offset_b,
        Slot::ServoIGainB => v.i_gain_b,
        Slot::ServoFSample => v.f_sample,
        Slot::ServoDelay => f64::from(v.delay),
        Slot::ServoSpeedDivider => f64::from(v.speed_divider),
        Slot::ServoPositionDivider => f64::from(v.position_divider),
        Slot::EncoderBits => f64::from(v.encoder_bits),
        _ => return None,
    })
}

/// The output quantity of `slot` in `out`, if `slot` names one.
pub fn output_value<T: Copy>(out: &Outputs<T>, slot: Slot) -> Option<T> {
    Some(match slot {
        Slot::Rot(inner) => motor_output(&out.rot, *inner)?,
        Slot::FramePhi => out.phi,
        Slot::FrameOmega => out.omega_f,
        Slot::FrameAlpha => out.alpha_f,
        Slot::SliderAx => out.a_x,
        Slot::SliderAy => out.a_y,
        Slot::AxialForce => out.f_axial,
        Slot::BaseMoment => out.m_base,
        Slot::ArmInertia(k) => *out.inertia.get(k)?,
        Slot::TipX => out.tip_x,
        Slot::TipY => out.tip_y,
        Slot::Strain => out.strain,
        Slot::TipAccel => out.a_tip,
        Slot::Speed => out.speed,
        Slot::Theta => out.theta,
        Slot::CurrentA => out.i[0],
        Slot::CurrentB => out.i[1],
        Slot::CurrentC => out.i[2],
        Slot::Torque => out.torque,
        Slot::SliderX => out.x,
        Slot::SliderV => out.v,
        Slot::SliderA => out.a,
        Slot::TipDeflection => out.w_tip,
        Slot::ModeDeflection(i) => *out.w_mode.get(i)?,
        Slot::BaseForce => out.f_base,
        Slot::CurrentD => out.i_d,
        Slot::CurrentQ => out.i_q,
        Slot::VoltageD => out.u_d,
        Slot::VoltageQ => out.u_q,
        Slot::ServoCommand => out.x_cmd,
        Slot::ServoError => out.error,
        Slot::FrictionForce => out.f_fr,
        Slot::StopForce => out.f_stop,
        Slot::SliderStuck => out.stuck,
        Slot::FrameFrictionTorque => out.t_fr,
        Slot::FrameStuck => out.frame_stuck,
        Slot::InverterU(k) => *out.u.get(k)?,
        _ => return None,
    })
}

/// Motor 1's output of `slot` (a motor or servo output slot).
fn motor_output<T: Copy>(m: &MotorOutputs<T>, slot: Slot) -> Option<T> {
    Some(match slot {
        Slot::Speed => m.speed,
        Slot::Theta => m.theta,
        Slot::CurrentA => m.i[0],
        Slot::CurrentB => m.i[1],
        Slot::CurrentC => m.i[2],
        Slot::Torque => m.torque,
        Slot::CurrentD => m.i_d,
        Slot::CurrentQ => m.i_q,
        Slot::VoltageD => m.u_d,
        Slot::VoltageQ => m.u_q,
        Slot::ServoCommand => m.x_cmd,
        Slot::ServoError => m.error,
        Slot::InverterU(k) => *m.u.get(k)?,
        _ => return None,
    })
}

/// The full outputs and the state derivatives, each computed at most once for a batch of reads
/// (the kinematic outputs are computed one by one, see [`get`]).
#[derive(Default)]
pub struct Evaluated {
    outputs: Option<Outputs>,
    derivatives: Option<crate::model::State>,
}

/// The kinematic output `slot` names, if it names one (see [`Kinematic`]).
fn kinematic(slot: Slot) -> Option<Kinematic> {
    Some(match slot {
        Slot::Speed => Kinematic::Speed,
        Slot::Theta => Kinematic::Theta,
        Slot::CurrentA => Kinematic::Current(0),
        Slot::CurrentB => Kinematic::Current(1),
        Slot::CurrentC => Kinematic::Current(2),
        Slot::SliderX => Kinematic::SliderX,
        Slot::SliderV => Kinematic::SliderV,
        Slot::TipDeflection => Kinematic::TipDeflection,
        Slot::ModeDeflection(i) => Kinematic::ModeDeflection(i),
        Slot::BaseForce => Kinematic::BaseForce,
        Slot::ServoCommand => Kinematic::ServoCommand,
        Slot::ServoError => Kinematic::ServoError,
        Slot::Strain => Kinematic::Strain,
        _ => return None,
    })
}

/// Current value of `slot` in `sim`; `ev` caches what a batch of reads shares.
pub fn get(sim: &Simulation, ev: &mut Evaluated, slot: Slot) -> f64 {
    if let Some(v) = parameter_value(sim.model.params(), slot) {
        return v;
    }
    if let Slot::Derivative(i) = slot {
        return ev.derivatives.get_or_insert_with(|| sim.derivatives())[i];
    }
    let modal = sim.model.modal();
    if let Some(i) = input_index(slot) {
        return input_value(sim.inputs(), i);
    }
    match slot {
        Slot::Time => return sim.t(),
        Slot::ArmMass => return modal.mass,
        Slot::ArmResidualMass => return modal.residual_mass(),
        Slot::ArmResidualFirstMoment => return modal.residual_first_moment(),
        Slot::ArmResidualSecondMoment => return modal.residual_second_moment(),
        Slot::ArmFrequency(i) if i < modal.n => return modal.frequency_hz(i),
        Slot::ArmFrequency(_) => return 0.0,
        Slot::ServoGain(k) => return servo_gain(sim, k, false),
        Slot::Rot(Slot::ServoGain(k)) => return servo_gain(sim, *k, true),
        Slot::State(i) => return sim.x()[i],
        Slot::EventIndicator(k) => return sim.event_indicators()[k],
        _ => {}
    }
    // What a co-simulation step reads (speeds, positions, currents, deflections, the base
    // force): each value alone.
    if let Some(k) = kinematic(slot) {
        return sim.kinematic_output(k);
    }
    // The rotor-frame outputs and the slider acceleration: the full set, once per batch.
    // Parameters were answered above, so anything else is not a value here.
    let o = ev.outputs.get_or_insert_with(|| sim.outputs());
    output_value(o, slot).unwrap_or(f64::NAN)
}

/// The servo's computed gain `k` (see [`Slot::ServoGain`]), motor 1's if `rotation`.
fn servo_gain(sim: &Simulation, k: usize, rotation: bool) -> f64 {
    let (g, command) = if rotation {
        (sim.model.rot_servo_gains(), sim.model.rot_command())
    } else {
        (sim.model.servo_gains(), sim.model.command())
    };
    match k {
        0 => g.kp_c,
        1 => g.ki_c,
        2 => g.kp_w,
        3 => g.ki_w,
        4 => g.kp_x,
        5 => command.shaper_frequency,
        _ => command.shaper_zeta,
    }
}

fn integral(v: f64, what: &str) -> Result<i64, String> {
    if v.fract() == 0.0 && v.abs() < 1e9 {
        Ok(v as i64)
    } else {
        Err(format!("{what} must be a whole number, got {v}"))
    }
}

/// Writes parameter `slot` = `v` into `p` for a model of `kind`, checking the single value
/// (relations between parameters are checked when the model is built; the closed-loop shaper
/// tuning, which relates most of them, is checked here on the model `kind`).
pub fn set_parameter(
    kind: ModelKind,
    params: &mut Params,
    slot: Slot,
    v: f64,
) -> Result<(), String> {
    if !v.is_finite() {
        return Err(format!("value {v} is not finite"));
    }
    // Work on a copy so that a rejected value leaves the parameter set as it was (and valid).
    let mut p = params.clone();
    let handled = match slot {
        Slot::Rot(inner) => {
            let r = &mut p.rot;
            set_axis(&mut r.supply, &mut r.motor, &mut r.servo, *inner, v, "rot.")?
        }
        _ => set_axis(&mut p.supply, &mut p.motor, &mut p.servo, slot, v, "")?,
    };
    if !handled {
        match slot {
            Slot::ScrewLead => p.screw.lead = v,
            Slot::ScrewJ => p.screw.j = v,
            Slot::ScrewK => p.screw.k = v,
            Slot::SliderM => p.slider.m = v,
            Slot::SliderRF => p.slider.r_f = v,
            Slot::SliderPayload => p.slider.m_payload = v,
            Slot::SliderR0 => p.slider.r0 = v,
            Slot::GearRatio => p.rot.gear_ratio = v,
            Slot::FrameJ => p.rot.frame_j = v,
            Slot::FrameRPhi => p.rot.r_phi = v,
            Slot::PayloadM => p.payload.m = v,
            Slot::PayloadS => p.payload.s = v,
            Slot::PayloadJ => p.payload.j = v,
            Slot::ArmLength => p.arm.length = v,
            Slot::ArmWidth => p.arm.width = v,
            Slot::ArmThickness => p.arm.thickness = v,
            Slot::ArmRho => p.arm.rho = v,
            Slot::ArmE => p.arm.e = v,
            Slot::ArmZeta => p.arm.zeta = v,
            Slot::ArmNModes => {
                let n = integral(v, "arm.n_modes")?;
                if !(1..=MAX_MODES as i64).contains(&n) {
                    return Err(format!("arm.n_modes must be 1 to {MAX_MODES}, got {n}"));
                }
                p.arm.n_modes = n as usize
            }
            Slot::BaseV0 => p.arm.v0 = v,
            Slot::ArmTipMass => p.arm.m_tip = v,
            Slot::SliderFC => p.slider.friction.coulomb = v,
            Slot::SliderFS => p.slider.friction.stiction = v,
            Slot::SliderVS => p.slider.friction.stribeck = v,
            Slot::SliderStops => {
                p.slider.stops.on = match v {
                    0.0 => false,
                    1.0 => true,
                    _ => return Err(format!("slider.stops must be false or true, got {v}")),
                }
            }
            Slot::SliderXMin => p.slider.stops.x_min = v,
            Slot::SliderXMax => p.slider.stops.x_max = v,
            Slot::SliderKStop => p.slider.stops.k = v,
            Slot::SliderDStop => p.slider.stops.d = v,
            Slot::FrameTC => p.rot.friction.coulomb = v,
            Slot::FrameTS => p.rot.friction.stiction = v,
            Slot::FrameOmegaS => p.rot.friction.stribeck = v,
            Slot::SolverMethod => {
                p.method =
                    Method::from_i32(integral(v, "solver.method")? as i32).ok_or_else(|| {
                        format!(
                            "solver.method must be 1 (dopri5), 2 (dop853) or 3 (fixed), got {v}"
                        )
                    })?
            }
            Slot::SolverHFixed => p.h_fixed = v,
            _ => return Err("not a parameter".to_string()),
        }
    }
    p.validate().map_err(|e| e.to_string())?;
    // The closed-loop tuning relates the servo, the drive train and the arm: checked (one
    // linearization) at the set that makes the relation, so that building the model with
    // these parameters cannot fail later. RPSystem and RPRobot have servo.shaper_tuning,
    // RPRobot rot.servo.shaper_tuning.
    let closed = |s: &Servo| s.shaper_tuning == ShaperTuning::ClosedLoop;
    if closed(&p.servo) || closed(&p.rot.servo) {
        let variant = match kind {
            ModelKind::RpRobot => Variant::Robot,
            _ => Variant::System,
        };
        tuning::shaper_modes(variant, &p).map_err(|e| e.to_string())?;
    }
    *params = p;
    Ok(())
}

/// Writes one axis's supply, motor, inverter or servo parameter `slot` = `v` (names in the
/// messages with `prefix`); false if `slot` is none of them.
fn set_axis(
    s: &mut Supply,
    m: &mut Motor,
    o: &mut Servo,
    slot: Slot,
    v: f64,
    prefix: &str,
) -> Result<bool, String> {
    let enumeration =
        |name: &str| -> Result<i32, String> { Ok(integral(v, &format!("{prefix}{name}"))? as i32) };
    match slot {
        Slot::SupplyMode => {
            s.mode = SupplyMode::from_i32(enumeration("supply.mode")?).ok_or_else(|| {
                format!(
                    "{prefix}supply.mode must be 1 (direct), 2 (ramp), 3 (ideal), 4 (external) or 5 (servo), got {v}"
                )
            })?
        }
        Slot::SupplyF => s.f = v,
        Slot::SupplyTRamp => s.t_ramp = v,
        Slot::SupplyKU => s.k_u = v,
        Slot::MotorP => {
            let n = integral(v, &format!("{prefix}motor.p"))?;
            if !(1..=64).contains(&n) {
                return Err(format!("{prefix}motor.p must be 1 to 64, got {n}"));
            }
            m.p = n as u32
        }
        Slot::MotorR => m.r = v,
        Slot::MotorL => m.l = v,
        Slot::MotorM => m.m = v,
        Slot::MotorPsiF => m.psi_f = v,
        Slot::MotorJ => m.j = v,
        Slot::MotorRB => m.r_b = v,
        Slot::MotorTheta0 => m.theta0 = v,
        Slot::MotorPsi5 => m.psi_5 = v,
        Slot::MotorPsi7 => m.psi_7 = v,
        Slot::MotorTCog => m.t_cog = v,
        Slot::MotorNCog => {
            let n = integral(v, &format!("{prefix}motor.n_cog"))?;
            if !(1..=i64::from(MAX_COGGING_ORDER)).contains(&n) {
                return Err(format!(
                    "{prefix}motor.n_cog must be 1 to {MAX_COGGING_ORDER}, got {n}"
                ));
            }
            m.n_cog = n as u32
        }
        Slot::InverterUdc => o.u_dc = v,
        Slot::ServoIMax => o.i_max = v,
        Slot::ServoFCurrent => o.f_current = v,
        Slot::ServoFSpeed => o.f_speed = v,
        Slot::ServoFPosition => o.f_position = v,
        Slot::ServoKff => o.k_ff = v,
        Slot::ServoControl => {
            o.control = ServoControl::from_i32(enumeration("servo.control")?).ok_or_else(|| {
                format!(
                    "{prefix}servo.control must be 1 (position), 2 (speed) or 3 (current), got {v}"
                )
            })?
        }
        Slot::ServoProfile => {
            o.profile = MoveProfile::from_i32(enumeration("servo.profile")?).ok_or_else(|| {
                format!(
                    "{prefix}servo.profile must be 1 (external), 2 (trapezoid) or 3 (scurve), got {v}"
                )
            })?
        }
        Slot::ServoDistance => o.distance = v,
        Slot::ServoVMax => o.v_max = v,
        Slot::ServoAMax => o.a_max = v,
        Slot::ServoJMax => o.j_max = v,
        Slot::ServoTStart => o.t_start = v,
        Slot::ServoShaper => {
            o.shaper = ShaperKind::from_i32(enumeration("servo.shaper")?).ok_or_else(|| {
                format!("{prefix}servo.shaper must be 1 (none), 2 (ZV) or 3 (ZVD), got {v}")
            })?
        }
        Slot::ServoShaperF => o.shaper_f = v,
        Slot::InverterTDead => o.t_dead = v,
        Slot::InverterFSw => o.f_sw = v,
        Slot::InverterIBand => o.i_band = v,
        Slot::ServoIOffsetA => o.i_offset_a = v,
        Slot::ServoIOffsetB => o.i_offset_b = v,
        Slot::ServoIGainB => o.i_gain_b = v,
        Slot::ServoFSample => o.f_sample = v,
        Slot::ServoDelay | Slot::ServoSpeedDivider | Slot::ServoPositionDivider | Slot::EncoderBits => {
            let (name, lo, hi, field) = match slot {
                Slot::ServoDelay => ("servo.delay", 0, MAX_SAMPLE_DELAY, &mut o.delay),
                Slot::ServoSpeedDivider => ("servo.speed_divider", 1, MAX_DIVIDER, &mut o.speed_divider),
                Slot::ServoPositionDivider => {
                    ("servo.position_divider", 1, MAX_DIVIDER, &mut o.position_divider)
                }
                _ => ("encoder.bits", 0, MAX_ENCODER_BITS, &mut o.encoder_bits),
            };
            let n = integral(v, &format!("{prefix}{name}"))?;
            if !(i64::from(lo)..=i64::from(hi)).contains(&n) {
                return Err(format!("{prefix}{name} must be {lo} to {hi}, got {n}"));
            }
            *field = n as u32
        }
        Slot::ServoShaperTuning => {
            o.shaper_tuning = ShaperTuning::from_i32(enumeration("servo.shaper_tuning")?)
                .ok_or_else(|| {
                    format!(
                        "{prefix}servo.shaper_tuning must be 1 (clamped) or 2 (closed_loop), got {v}"
                    )
                })?
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// Writes input `slot` = `v` into `inp`.
pub fn set_input(inp: &mut Inputs, slot: Slot, v: f64) -> Result<(), String> {
    if !v.is_finite() {
        return Err(format!("value {v} is not finite"));
    }
    let i = input_index(slot).ok_or("not an input")?;
    *input_value_mut(inp, i) = v;
    Ok(())
}

/// Applies to a running simulation every tunable parameter whose value in `params` differs
/// from the simulation's.
pub fn retune(sim: &mut Simulation, params: &Params) {
    if params.supply.f != sim.model.params().supply.f {
        sim.set_supply_frequency(params.supply.f);
    }
    if params.supply.k_u != sim.model.params().supply.k_u {
        sim.set_supply_amplitude_rule(params.supply.k_u);
    }
    let rot = &params.rot.supply;
    if rot.f != sim.model.params().rot.supply.f {
        sim.set_rot_supply_frequency(rot.f);
    }
    if rot.k_u != sim.model.params().rot.supply.k_u {
        sim.set_rot_supply_amplitude_rule(rot.k_u);
    }
}

/// The variable of `kind` with value reference `vr`, if any.
pub fn by_vr(kind: ModelKind, vr: u32) -> Option<&'static Variable> {
    if kind.is_controller() {
        return controller::by_vr(vr);
    }
    static LOOKUP: OnceLock<[Vec<Option<&'static Variable>>; 5]> = OnceLock::new();
    let tables = LOOKUP.get_or_init(|| {
        ModelKind::ALL.map(|k| {
            let max = table().iter().map(|v| v.vr).max().unwrap_or(0) as usize;
            let mut t = vec![None; max + 1];
            for v in variables(k) {
                t[v.vr as usize] = Some(v);
            }
            t
        })
    });
    let i = ModelKind::ALL.iter().position(|k| *k == kind)?;
    tables[i].get(vr as usize).copied().flatten()
}

/// The knowns (inputs and continuous states, by value reference) that an output or state
/// derivative of `kind` depends on directly, for ModelStructure's `dependencies`.
///
/// Found by probing the exact Jacobian (forward-mode differentiation) at a generic point where
/// every state and input is non-zero, with the external supply and every mode retained, so the
/// pattern is the union over all parameter settings and cannot drift from the equations.
///
/// The controller's outputs depend on its state only (it is strictly proper): none.
pub fn dependencies(kind: ModelKind, unknown: u32) -> &'static [u32] {
    if kind.is_controller() {
        return &[];
    }
    static DEPS: OnceLock<[Dependencies; 5]> = OnceLock::new();
    let all = DEPS.get_or_init(|| ModelKind::ALL.map(probe_dependencies));
    let i = ModelKind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    all[i]
        .iter()
        .find(|(u, _)| *u == unknown)
        .map(|(_, d)| d.as_slice())
        .unwrap_or(&[])
}

/// The knowns of `kind`: its inputs and its state variables, ordered by value reference.
pub fn knowns(kind: ModelKind) -> Vec<&'static Variable> {
    variables(kind)
        .filter(|v| {
            v.causality == Causality::Input
                || (state_index(v.slot).is_some()
                    && state_indices(kind).contains(&state_index(v.slot).unwrap_or(NX)))
        })
        .collect()
}

/// Per unknown (by value reference), the knowns it depends on.
type Dependencies = Vec<(u32, Vec<u32>)>;

fn probe_dependencies(kind: ModelKind) -> Dependencies {
    // The union over the supply modes whose equations differ in structure: external voltages,
    // and the servo closing each of its loops outermost, with the limits out of reach (every
    // path through the current limit live) and with the voltage limit acting (which couples
    // the d and q axes); an external position command, the one that depends on an input.
    // Both axes alike (RPRobot and RPAxes): the rotation's supply and servo as the
    // translation's.
    let mut external = Params::default();
    external.supply.mode = SupplyMode::External;
    external.rot.supply.mode = SupplyMode::External;
    let mut configs = vec![external];
    for control in [
        ServoControl::Position,
        ServoControl::Speed,
        ServoControl::Current,
    ] {
        for u_dc in [1e9, 1.0] {
            let mut p = Params::default();
            for (supply, servo) in [
                (&mut p.supply, &mut p.servo),
                (&mut p.rot.supply, &mut p.rot.servo),
            ] {
                supply.mode = SupplyMode::Servo;
                servo.control = control;
                servo.profile = MoveProfile::External;
                servo.i_max = 1e9;
                servo.u_dc = u_dc;
            }
            configs.push(p);
        }
    }
    // Friction and stops on, in each combination of held and sliding axes, a stop in contact:
    // a held axis's friction output is the force the rest puts on it, inputs included.
    let mut configs: Vec<(Params, Option<Mode>)> = configs.into_iter().map(|p| (p, None)).collect();
    let mut switched = Params::default();
    switched.supply.mode = SupplyMode::External;
    switched.rot.supply.mode = SupplyMode::External;
    for f in [&mut switched.slider.friction, &mut switched.rot.friction] {
        (f.coulomb, f.stiction) = (15.0, 25.0);
    }
    switched.slider.stops.on = true;
    for (slider, frame) in [
        (Slip::Forward, Slip::Forward),
        (Slip::Stuck, Slip::Forward),
        (Slip::Forward, Slip::Stuck),
        (Slip::Stuck, Slip::Stuck),
    ] {
        let mode = Mode {
            slider,
            contact: Contact::Max,
            frame,
        };
        configs.push((switched.clone(), Some(mode)));
    }
    let mut deps: Dependencies = Vec::new();
    for (p, mode) in configs {
        for (u, d) in probe_dependencies_with(kind, p, mode) {
            match deps.iter_mut().find(|(v, _)| *v == u) {
                Some((_, all)) => {
                    for k in d {
                        if !all.contains(&k) {
                            all.push(k);
                        }
                    }
                }
                None => deps.push((u, d)),
            }
        }
    }
    for (_, d) in deps.iter_mut() {
        d.sort_unstable();
    }
    deps
}

fn probe_dependencies_with(kind: ModelKind, mut p: Params, mode: Option<Mode>) -> Dependencies {
    p.arm.n_modes = MAX_MODES;
    let Ok(mut sim) = build::simulation(kind.variant(), p, 0.0123, 1e-6) else {
        return Vec::new();
    };
    if let Some(m) = mode {
        sim.set_mode(m);
    }
    for (i, x) in sim.x_mut().iter_mut().enumerate() {
        *x = crate::model::system::NOMINALS[i] * (0.37 + 0.11 * i as f64);
    }
    *sim.inputs_mut() = Inputs {
        u: [3.1, -1.7, 2.3],
        force: 0.9,
        base_a: 1.3,
        x_ref: 0.07,
        speed_ref: 41.0,
        i_q_ref: 0.8,
        t_load: 0.21,
        rot_u: [2.9, -1.3, 1.1],
        rot_x_ref: 0.21,
        rot_speed_ref: 37.0,
        rot_i_q_ref: 0.6,
        base_a_y: 0.7,
        base_omega: 1.9,
        base_alpha: 2.1,
        arm_f_y: 0.4,
        arm_m: 0.15,
        arm_inertia: [0.013, -0.011, 0.017, 0.019, 0.023],
        f_tip: 0.6,
        i_q_ff: 0.3,
        rot_i_q_ff: 0.2,
    };
    let unknowns: Vec<&Variable> = variables(kind)
        .filter(|v| v.causality == Causality::Output || matches!(v.slot, Slot::Derivative(_)))
        .collect();
    let mut deps: Vec<(u32, Vec<u32>)> = unknowns.iter().map(|u| (u.vr, Vec::new())).collect();
    for known in knowns(kind) {
        let mut seed_x = [0.0; NX];
        let mut seed_u = [0.0; crate::model::simulation::N_INPUTS];
        match (input_index(known.slot), state_index(known.slot)) {
            (Some(i), _) if known.causality == Causality::Input => seed_u[i] = 1.0,
            (_, Some(i)) => seed_x[i] = 1.0,
            _ => continue,
        }
        let (out, dx) = sim.directional(&seed_x, &seed_u);
        for (u, (_, d)) in unknowns.iter().zip(deps.iter_mut()) {
            let deriv = match u.slot {
                Slot::Derivative(i) => dx[i].d,
                s => output_value(&out, s).map(|v| v.d).unwrap_or(0.0),
            };
            if deriv != 0.0 {
                d.push(known.vr);
            }
        }
    }
    deps
}

/// Where the default of parameter `slot` comes from: the source paper's table, a formula, or
/// "estimate" (see physics.md, "Symbols and default values"); None for slots that are not
/// parameters. The generated parameter tables and each FMU's documentation show it.
pub fn parameter_source(slot: Slot) -> Option<&'static str> {
    Some(match slot {
        Slot::SupplyMode => "choice: the study's direct start",
        Slot::SupplyF => "paper: the 30 Hz start (40 and 50 Hz in the paper's other runs)",
        Slot::SupplyTRamp => "choice",
        Slot::SupplyKU => "estimate: 20 % above the back EMF (the paper gives no voltage)",
        Slot::MotorP => "paper: 30/40/50 Hz give 450/600/750 r/min",
        Slot::MotorR => "estimate: comparable 400 W servo motors, 0.9 to 1.6 Ohm",
        Slot::MotorL | Slot::MotorM => "estimate: L - M = L_s = 5 mH (paper eq. 4 form)",
        Slot::MotorPsiF => "from K_t = 0.50 N.m/A rms: psi_f = K_t / (1.5 p sqrt 2)",
        Slot::MotorJ => "paper, table 2-2",
        Slot::MotorRB => "estimate",
        Slot::MotorTheta0 => "convention of the reference numbers",
        Slot::ScrewLead => "paper, table 2-3",
        Slot::ScrewJ => "pi rho L D^4 / 32 of a 15 mm x 0.4 m steel screw (paper, table 2-3)",
        Slot::ScrewK => "estimate (60 to 95 N.m/rad)",
        Slot::SliderM => "estimate (1 to 3 kg)",
        Slot::SliderRF => "estimate (5 to 50 N.s/m)",
        Slot::SliderPayload => "set to FlexibleArm's arm.m_residual when coupled",
        Slot::ArmLength | Slot::ArmWidth | Slot::ArmThickness | Slot::ArmRho | Slot::ArmE => {
            "paper, table 2-1"
        }
        Slot::ArmZeta => "estimate for epoxy-glass (0.005 to 0.02)",
        Slot::ArmNModes => "choice (1 to 6)",
        Slot::BaseV0 => "choice: 0, the arm at rest",
        Slot::ArmTipMass => "choice: 0, the empty arm (physics.md checks 20, 50 and 100 g)",
        Slot::InverterUdc => "200 V class drive",
        Slot::ServoIMax => "estimate: about 3 x the rated 2.7 A rms",
        Slot::ServoFCurrent => "estimate (1 to 3 kHz)",
        Slot::ServoFSpeed => "estimate (100 to 400 Hz, at least 4 x below the current loop)",
        Slot::ServoFPosition => "estimate (K_p 30 to 100 1/s on ball screws)",
        Slot::ServoKff => "choice (0 to 1)",
        Slot::ServoControl | Slot::ServoProfile | Slot::ServoShaper => "choice",
        Slot::ServoDistance | Slot::ServoVMax | Slot::ServoAMax | Slot::ServoTStart => {
            "choice: a 100 mm move"
        }
        Slot::ServoJMax => "choice: 50 ms to reach a_max",
        Slot::ServoShaperF => "choice: 0, the tuning's frequency",
        Slot::ServoShaperTuning => "choice",
        Slot::SolverMethod => "choice: fewer rhs evaluations and more accurate at tolerance 1e-6",
        Slot::SolverHFixed => {
            "choice: the adaptive method's accuracy at its default tolerance (3e-6 of peak), 8 to 13 x below the stability limit (docs/realtime.md)"
        }
        Slot::MotorPsi5 | Slot::MotorPsi7 => {
            "choice: 0, the ideal sine flux (a few percent is a realistic estimate)"
        }
        Slot::MotorTCog => {
            "choice: 0, no cogging (about 1 % of the rated torque is a realistic estimate)"
        }
        Slot::MotorNCog => {
            "estimate: lcm(12 slots, 8 poles); the paper's slot count is not published"
        }
        Slot::InverterTDead => "choice: 0, the ideal inverter (2 us is a realistic estimate)",
        Slot::InverterFSw => "estimate: 10 kHz, a usual servo PWM frequency",
        Slot::InverterIBand => "estimate: 2 C_oss U_dc / t_dead of a 400 W drive's switches",
        Slot::ServoIOffsetA | Slot::ServoIOffsetB | Slot::ServoIGainB => "choice: 0, exact sensors",
        Slot::ServoFSample => "choice: 0, the continuous servo (drives sample at 8 to 16 kHz)",
        Slot::ServoDelay => "estimate: one sample, a drive that computes in the period it samples",
        Slot::ServoSpeedDivider | Slot::ServoPositionDivider => "choice: 1, every sample",
        Slot::EncoderBits => "choice: 0, an ideal sensor (17 to 23 bits are usual on servo motors)",
        Slot::Rot(inner) => return rotation_source(*inner),
        Slot::GearRatio => "physics.md, the rotation axis: n_g = 50 (estimate)",
        Slot::FrameJ => "physics.md, the rotation axis: J_f = 0.05 kg m^2 (estimate)",
        Slot::FrameRPhi => "physics.md, the rotation axis: R_phi = 0.01 N m s/rad (estimate)",
        Slot::SliderR0 => "physics.md, the rotation axis: r0 = 0.20 m (estimate)",
        Slot::PayloadM => "set to FlexibleArm's arm.m when coupled",
        Slot::PayloadS => "set to FlexibleArm's arm.s_residual when coupled",
        Slot::PayloadJ => "set to FlexibleArm's arm.J_residual when coupled",
        Slot::ControllerUMax => "design: the drive's current limit servo.i_max",
        Slot::ControllerA(_) | Slot::ControllerB(_) | Slot::ControllerC(_) => {
            "design: rpstudy control design on fmu-build linearize's model (designs/lqg.json)"
        }
        Slot::SliderFS => {
            "choice: 0, no friction (physics.md estimates 25 N for a preloaded guide and ball nut)"
        }
        Slot::SliderFC => "choice: 0, no friction (physics.md estimates 15 N)",
        Slot::SliderVS => "physics.md: 5 mm/s (estimate)",
        Slot::SliderStops => "choice: false, unlimited travel",
        Slot::SliderXMin | Slot::SliderXMax => {
            "estimate: the 0.4 m screw less the nut and its bearings, centred on x = 0"
        }
        Slot::SliderKStop => "physics.md: 1e6 N/m (estimate)",
        Slot::SliderDStop => "physics.md: 200 N s/m (estimate)",
        Slot::FrameTS | Slot::FrameTC => "choice: 0, no friction",
        Slot::FrameOmegaS => "estimate: a hundredth of the frame's 1 rad/s at 9 r/min",
        _ => return None,
    })
}

/// The source of motor 1's parameter `slot` (a supply, motor, inverter or servo slot): motor 1
/// is motor 2's type (physics.md), so its values are motor 2's but for the supply mode and the
/// servo's move, which are motor 1's own choices.
fn rotation_source(slot: Slot) -> Option<&'static str> {
    Some(match slot {
        Slot::SupplyMode => {
            "choice: external with zero voltages, the shorted winding (the frame off)"
        }
        Slot::ServoDistance | Slot::ServoVMax | Slot::ServoAMax | Slot::ServoJMax => {
            "choice: a quarter turn of the frame at 3 rad/s (1430 r/min at motor 1)"
        }
        s if parameter_source(s).is_some() => {
            "physics.md, the rotation axis: motor 1 = motor 2 (its supply, inverter and servo too)"
        }
        _ => return None,
    })
}
