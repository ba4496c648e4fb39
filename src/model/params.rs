//! Parameter sets with units, defaults and sources.
//!
//! Sources: "paper" is the source study (Zhang, Wen, Ye, Shen, Ye, "Electromechanical Coupling
//! Characteristics Analysis and Research of Rotation-Parallel Flexible Robot Manipulator");
//! "estimate" marks an engineering estimate where the paper is silent (see
//! `../shared/reference/physics.md` for the ranges). The README's parameter table repeats this.

use super::codec::{Dec, Enc};
use super::solver::Method;
use std::fmt;

/// The most bending modes the arm may retain (the range of `arm.n_modes`; the state vector has
/// room for this many).
pub const MAX_MODES: usize = 6;

/// The largest flux harmonic `motor.psi_5`, `motor.psi_7` may be, relative to psi_f [-]: 30 %
/// is far beyond a real magnet's shape (a few percent).
pub const MAX_FLUX_HARMONIC: f64 = 0.3;
/// The largest cogging torque amplitude [N m]: the paper's motor's rated torque.
pub const MAX_COGGING: f64 = 1.3;
/// The most cogging periods per revolution.
pub const MAX_COGGING_ORDER: u32 = 1000;
/// The largest share of the PWM period the dead time may take [-].
pub const MAX_DEAD_TIME_SHARE: f64 = 0.1;
/// The largest gain error of the phase-b current sensor [-].
pub const MAX_GAIN_ERROR: f64 = 0.5;
/// The largest tip mass `arm.m_tip` [kg]: ten times the slider's 1.5 kg, far beyond what a
/// 4 mm epoxy arm carries.
pub const MAX_TIP_MASS: f64 = 15.0;
/// Most samples of computation delay a sampled servo takes (`servo.delay`).
pub const MAX_SAMPLE_DELAY: u32 = 4;
/// Highest sample rate of a sampled servo [Hz] (`servo.f_sample`): 1 MHz, far above any drive's.
pub const MAX_SAMPLE_RATE: f64 = 1e6;
/// Most samples between two runs of an outer loop (`servo.speed_divider`, `servo.position_divider`).
pub const MAX_DIVIDER: u32 = 1000;
/// Most encoder bits per revolution (`encoder.bits`).
pub const MAX_ENCODER_BITS: u32 = 32;
/// The fixed method's default substep [s] (`solver.h_fixed`).
pub const DEFAULT_H_FIXED: f64 = 5e-5;

/// How the stator is supplied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SupplyMode {
    /// Direct-on-line: three-phase sine at `f`, switched on at t = 0 (the study's start-up case).
    Direct = 1,
    /// V/f soft start: frequency and amplitude ramp linearly from 0 to `f` over `t_ramp`.
    Ramp = 2,
    /// Ideal start: motor bypassed, the base moves at the constant speed f·l/p from t = 0.
    Ideal = 3,
    /// Phase voltages are inputs.
    External = 4,
    /// Servo drive: field-oriented current control under speed and position loops
    /// ([`super::servo`]), the command from [`Servo`].
    Servo = 5,
}

impl SupplyMode {
    /// The mode with FMI enumeration value `v`, if any.
    pub fn from_i32(v: i32) -> Option<Self> {
        match v {
            1 => Some(Self::Direct),
            2 => Some(Self::Ramp),
            3 => Some(Self::Ideal),
            4 => Some(Self::External),
            5 => Some(Self::Servo),
            _ => None,
        }
    }
}

/// Supply parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Supply {
    /// Supply mode.
    pub mode: SupplyMode,
    /// Supply (electrical) frequency [Hz]; paper: 30 / 40 / 50 Hz.
    pub f: f64,
    /// Ramp time of the V/f soft start [s]; estimate.
    pub t_ramp: f64,
    /// Amplitude rule U = k_u · psi_f · 2 pi f [-]: 1.2 puts U 20 % above the back EMF at
    /// synchronous speed (estimate; the paper gives no voltage).
    pub k_u: f64,
}

/// Permanent-magnet synchronous motor parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Motor {
    /// Pole pairs [-]; paper (30/40/50 Hz give 450/600/750 r/min).
    pub p: u32,
    /// Stator phase resistance [ohm]; estimate.
    pub r: f64,
    /// Self inductance of a phase [H]; estimate (paper's L_k, eq. 4).
    pub l: f64,
    /// Mutual inductance between phases [H], negative; estimate (paper's H_n).
    pub m: f64,
    /// Permanent-magnet flux linkage, peak per phase [Wb]; from K_t = 0.50 N m/A rms.
    pub psi_f: f64,
    /// Rotor inertia [kg m^2]; paper, table 2-2.
    pub j: f64,
    /// Rotor viscous loss [N m s/rad]; estimate.
    pub r_b: f64,
    /// Initial mechanical rotor angle [rad].
    pub theta0: f64,
    /// 5th harmonic of the magnet flux relative to psi_f [-]: psi_k = psi_f [cos x_k +
    /// h5 cos 5 x_k + h7 cos 7 x_k], x_k = p theta - phi_k; 0 is the sine machine. Estimate:
    /// a few percent for surface magnets.
    pub psi_5: f64,
    /// 7th harmonic of the magnet flux relative to psi_f [-] (see `psi_5`).
    pub psi_7: f64,
    /// Cogging torque amplitude [N m]: torque T_cog sin(n_cog theta) from the reluctance
    /// energy (T_cog / n_cog) cos(n_cog theta); 0 is no cogging. Estimate: about 1 % of the
    /// rated 1.3 N m.
    pub t_cog: f64,
    /// Cogging periods per mechanical revolution [1/rev], lcm(slots, 2 p): 24 for 12 slots and
    /// 8 poles (estimate: the paper's slot count is not published).
    pub n_cog: u32,
}

/// Ball screw parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Screw {
    /// Lead [m/rev]; paper, table 2-3.
    pub lead: f64,
    /// Screw inertia [kg m^2]; pi rho L D^4 / 32 for 15 mm x 0.4 m steel.
    pub j: f64,
    /// Equivalent torsional stiffness between rotor angle and nut [N m/rad]; estimate.
    pub k: f64,
}

/// Slider (moving base) parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Slider {
    /// Nut + slider mass [kg]; estimate.
    pub m: f64,
    /// Viscous friction [N s/m]; estimate.
    pub r_f: f64,
    /// Rigid mass carried besides the slider [kg] (Drive and Axes: the arm mass its modes leave
    /// out).
    pub m_payload: f64,
    /// Radius of the slider at S = 0, from the frame's axis [m] (Robot and Axes); estimate.
    pub r0: f64,
    /// Coulomb and Stribeck friction of the guide and the nut [N, m/s], beside `r_f`.
    pub friction: Friction,
    /// The end stops of the travel.
    pub stops: Stops,
}

/// Coulomb and Stribeck friction of an axis (physics.md, "Friction and end stops"), in force
/// [N] and speed [m/s] for the slider, in torque [N m] and rate [rad/s] for the frame: sliding
/// at speed v it opposes the motion with F_c + (F_s - F_c) exp(-(v / v_s)^2); at rest it holds
/// the axis while the rest of the system pushes with at most F_s. F_s = 0 (and so F_c = 0) is
/// no friction: the smooth model exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct Friction {
    /// Coulomb (sliding) friction F_c, 0 <= F_c <= F_s.
    pub coulomb: f64,
    /// Static (breakaway) friction F_s.
    pub stiction: f64,
    /// Stribeck velocity v_s > 0: the friction falls from F_s toward F_c over about v_s.
    pub stribeck: f64,
}

impl Friction {
    /// Whether the axis has friction beyond its viscous loss.
    pub fn is_on(&self) -> bool {
        self.stiction > 0.0
    }
}

/// One-sided end stops of the slider's travel: at x_max the stop pushes back with
/// max(0, k d + d_stop d'), d = S - x_max, and mirrored at x_min; it never pulls.
#[derive(Clone, Debug, PartialEq)]
pub struct Stops {
    /// Whether the travel has stops at all (false: unlimited travel, the smooth model).
    pub on: bool,
    /// Lower and upper end of the travel [m].
    pub x_min: f64,
    pub x_max: f64,
    /// Contact stiffness [N/m] and damping [N s/m].
    pub k: f64,
    pub d: f64,
}

/// Flexible arm (clamped-free Euler–Bernoulli beam) parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    /// Length [m]; paper, table 2-1.
    pub length: f64,
    /// Width [m]; paper, table 2-1.
    pub width: f64,
    /// Thickness, in the bending direction [m]; paper, table 2-1.
    pub thickness: f64,
    /// Density [kg/m^3]; paper, table 2-1.
    pub rho: f64,
    /// Young's modulus [Pa]; paper, table 2-1.
    pub e: f64,
    /// Modal damping ratio, every mode [-]; estimate for epoxy-glass.
    pub zeta: f64,
    /// Number of retained modes [-], 1 to [`MAX_MODES`].
    pub n_modes: usize,
    /// Base velocity step at t = 0 [m/s] (Arm only: the ideal start of a base that is not
    /// modelled): the modes start with q_i' = -Gamma_i v0.
    pub v0: f64,
    /// Whether the kinetic energy keeps the arm's axial foreshortening (the G and H terms that
    /// give centrifugal stiffening). Always on in the FMUs; off only to show, in a test, the
    /// model physics.md warns of, which goes unstable at high spin.
    pub stiffening: bool,
    /// Point mass at the tip, the payload the robot carries [kg]; 0 is the empty arm (a
    /// choice: the study's arm carries nothing).
    pub m_tip: f64,
}

/// Which loop the servo closes outermost (an amplifier's control mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ServoControl {
    /// Position loop over the speed loop over the current loops; the command is `servo.profile`.
    Position = 1,
    /// Speed loop over the current loops; the command is the input `servo.speed_ref`.
    Speed = 2,
    /// Current loops only; the command is the input `servo.i_q_ref`.
    Current = 3,
}

/// Where the position command comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MoveProfile {
    /// The input `servo.x_ref`.
    External = 1,
    /// Trapezoidal speed: limited speed and acceleration.
    Trapezoid = 2,
    /// Jerk-limited (S-curve): limited speed, acceleration and jerk.
    SCurve = 3,
}

/// Input shaper applied to a built-in move.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShaperKind {
    /// The profile unshaped.
    None = 1,
    /// Zero vibration: two impulses half a damped period apart.
    Zv = 2,
    /// Zero vibration and derivative: three impulses over one damped period.
    Zvd = 3,
}

/// Which mode the input shaper is tuned to when `servo.shaper_f` is 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShaperTuning {
    /// The arm's first clamped-free mode: frequency arm.f[1], damping arm.zeta.
    Clamped = 1,
    /// The arm-dominated mode of the servo and the system linearized at standstill before the
    /// move (the closed loop: servo gains, slider mass, screw as set), its natural frequency
    /// and damping ratio.
    ClosedLoop = 2,
}

macro_rules! from_i32 {
    ($t:ty, $($v:literal => $e:expr),+) => {
        impl $t {
            /// The item with FMI enumeration value `v`, if any.
            pub fn from_i32(v: i32) -> Option<Self> {
                match v {
                    $($v => Some($e),)+
                    _ => None,
                }
            }
        }
    };
}
from_i32!(ServoControl, 1 => Self::Position, 2 => Self::Speed, 3 => Self::Current);
from_i32!(MoveProfile, 1 => Self::External, 2 => Self::Trapezoid, 3 => Self::SCurve);
from_i32!(ShaperKind, 1 => Self::None, 2 => Self::Zv, 3 => Self::Zvd);
from_i32!(ShaperTuning, 1 => Self::Clamped, 2 => Self::ClosedLoop);

/// Servo amplifier and command parameters (supply mode `servo`).
#[derive(Clone, Debug, PartialEq)]
pub struct Servo {
    /// DC-bus voltage of the inverter [V]; 300 V, a 200 V class drive (rectified 230 V ac
    /// under load); the phase-voltage amplitude reaches U_dc / sqrt(3) with space vectors.
    pub u_dc: f64,
    /// Current limit, peak phase current [A]; estimate: about 3 x the rated 2.7 A rms of a
    /// 400 W servo motor with K_t = 0.50 N m/A rms.
    pub i_max: f64,
    /// Current-loop bandwidth [Hz]; estimate (servo amplifiers: 1 to 3 kHz).
    pub f_current: f64,
    /// Speed-loop bandwidth [Hz]; estimate (100 to 400 Hz, at least 4 x below the current loop).
    pub f_speed: f64,
    /// Position-loop bandwidth [Hz] (proportional gain K_p = 2 pi f [1/s]); estimate
    /// (position gains of 30 to 100 1/s are usual on ball-screw axes).
    pub f_position: f64,
    /// Speed feed-forward gain [-], 0 to 1: the share of the command's speed added to the
    /// speed reference (1 makes the following error small; 0 is the bare cascade).
    pub k_ff: f64,
    /// Outermost closed loop.
    pub control: ServoControl,
    /// Source of the position command.
    pub profile: MoveProfile,
    /// Move distance [m] (built-in profiles; negative moves backwards).
    pub distance: f64,
    /// Speed limit of the move [m/s].
    pub v_max: f64,
    /// Acceleration limit of the move [m/s^2].
    pub a_max: f64,
    /// Jerk limit of the S-curve [m/s^3].
    pub j_max: f64,
    /// Start time of the move [s].
    pub t_start: f64,
    /// Input shaper on the built-in move.
    pub shaper: ShaperKind,
    /// Shaper frequency [Hz]; 0 tunes it to the mode `shaper_tuning` names.
    pub shaper_f: f64,
    /// The mode the shaper is tuned to when `shaper_f` is 0.
    pub shaper_tuning: ShaperTuning,
    /// Inverter dead time [s]; 0 is an ideal inverter. Averaged over a PWM period, each leg
    /// is short by U_dc t_dead f_sw sign(i_k) (mode servo: the only supply this model makes
    /// through its inverter). Estimate: 2 us for a drive of this size.
    pub t_dead: f64,
    /// Inverter switching (PWM) frequency [Hz]; estimate 10 kHz.
    pub f_sw: f64,
    /// Current band [A] over which the dead time's voltage error goes from -1 to +1 times its
    /// full value (a smooth sign, C1): at a small current the switch node does not finish its
    /// commutation within the dead time, so the error falls with the current. Estimate: 2
    /// C_oss U_dc / t_dead with C_oss ~ 150 pF gives 0.05 A.
    pub i_band: f64,
    /// Offset of the phase-a current sensor [A] (the servo measures i_a + offset); 0 is exact.
    pub i_offset_a: f64,
    /// Offset of the phase-b current sensor [A].
    pub i_offset_b: f64,
    /// Gain error of the phase-b current sensor against phase a [-]: it measures
    /// (1 + i_gain_b) i_b (phase c is computed from the two).
    pub i_gain_b: f64,
    /// Sample rate of the digital drive [Hz]; 0 is the continuous (analog) servo. Sampled, the
    /// loops run at k / f_sample and the inverter holds each voltage command for a period.
    pub f_sample: f64,
    /// Computation delay of the sampled drive [samples]: the command computed at sample k is
    /// applied from sample k + delay on (0 to [`MAX_SAMPLE_DELAY`]).
    pub delay: u32,
    /// The speed loop runs every `speed_divider`-th sample (sampled only).
    pub speed_divider: u32,
    /// The position loop runs every `position_divider`-th sample (sampled only).
    pub position_divider: u32,
    /// Encoder resolution [bits per revolution]; 0 is an ideal sensor of angle and speed
    /// (sampled only: the continuous servo reads the ideal ones).
    pub encoder_bits: u32,
}

/// The rotation axis (physics.md, "The rotation axis"): motor 1, the same type as motor 2,
/// turns the frame through a rigid reducer (motor angle n_g phi), with its own supply and servo
/// (moves in radians of the frame).
#[derive(Clone, Debug, PartialEq)]
pub struct Rotation {
    /// Motor 1's supply.
    pub supply: Supply,
    /// Motor 1 (theta0 is its rotor angle: the frame starts at theta0 / n_g).
    pub motor: Motor,
    /// Motor 1's servo; distances [rad], speeds [rad/s], accelerations [rad/s^2] and jerks
    /// [rad/s^3] of the frame.
    pub servo: Servo,
    /// Reducer ratio n_g, motor turns per frame turn [-]; estimate.
    pub gear_ratio: f64,
    /// Frame, screw assembly and motor 2 about the vertical axis, without slider and arm
    /// [kg m^2]; estimate.
    pub frame_j: f64,
    /// Frame bearing viscous loss [N m s/rad]; estimate.
    pub r_phi: f64,
    /// The frame bearing's Coulomb and Stribeck friction [N m, rad/s], beside `r_phi`.
    pub friction: Friction,
}

/// The arm's rigid-body share that RPAxes carries (FlexibleArm's calculated parameters give it;
/// `slider.m_payload` is the share along the screw).
#[derive(Clone, Debug, PartialEq)]
pub struct Payload {
    /// Mass moving with the root along the arm's axis [kg] (FlexibleArm's arm.m).
    pub m: f64,
    /// First moment about the root, less the modes' share, m_a L / 2 - Gamma.Lambda [kg m]
    /// (FlexibleArm's arm.s_residual).
    pub s: f64,
    /// Second moment about the root, less the modes' share, m_a L^2 / 3 - Lambda.Lambda
    /// [kg m^2] (FlexibleArm's arm.J_residual).
    pub j: f64,
}

/// Every parameter of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub supply: Supply,
    pub motor: Motor,
    pub screw: Screw,
    pub slider: Slider,
    pub arm: Arm,
    pub servo: Servo,
    /// The rotation axis (RPRobot and RPAxes).
    pub rot: Rotation,
    /// The arm's share RPAxes carries.
    pub payload: Payload,
    /// Integrator of the co-simulation steps (`solver.method`); a choice, not physics.
    pub method: Method,
    /// The fixed method's substep [s] (`solver.h_fixed`; the adaptive methods ignore it).
    pub h_fixed: f64,
}

impl Default for Params {
    fn default() -> Self {
        let supply = Supply {
            mode: SupplyMode::Direct,
            f: 30.0,
            t_ramp: 0.05,
            k_u: 1.2,
        };
        let motor = Motor {
            p: 4,
            r: 1.2,
            l: 3.5e-3,
            m: -1.5e-3,
            psi_f: 0.0589,
            j: 0.67e-4,
            r_b: 1e-4,
            theta0: 0.0,
            psi_5: 0.0,
            psi_7: 0.0,
            t_cog: 0.0,
            n_cog: 24,
        };
        let servo = Servo {
            u_dc: 300.0,
            i_max: 10.0,
            f_current: 1000.0,
            f_speed: 100.0,
            f_position: 10.0,
            k_ff: 1.0,
            control: ServoControl::Position,
            profile: MoveProfile::Trapezoid,
            distance: 0.1,
            v_max: 0.2,
            a_max: 2.0,
            j_max: 40.0,
            t_start: 0.0,
            shaper: ShaperKind::None,
            shaper_f: 0.0,
            shaper_tuning: ShaperTuning::Clamped,
            t_dead: 0.0,
            f_sw: 10e3,
            i_band: 0.05,
            i_offset_a: 0.0,
            i_offset_b: 0.0,
            i_gain_b: 0.0,
            f_sample: 0.0,
            delay: 1,
            speed_divider: 1,
            position_divider: 1,
            encoder_bits: 0,
        };
        // Motor 1 is motor 2's type (physics.md); by default its winding is shorted (supply
        // external with the voltage inputs at 0: the frame turns freely, braked only by the
        // back-EMF currents), and its servo's move is a quarter turn of the frame (estimates:
        // 3 rad/s at the frame is 1430 r/min at motor 1). Motor 1 goes through the same pmsm
        // and servo functions as motor 2, so it has the torque-ripple fields too, but they stay
        // at their ideal defaults (0): they are not exposed as rot.* variables (docs/robot.md).
        let rot = Rotation {
            supply: Supply {
                mode: SupplyMode::External,
                ..supply.clone()
            },
            motor: motor.clone(),
            servo: Servo {
                distance: std::f64::consts::FRAC_PI_2,
                v_max: 3.0,
                a_max: 15.0,
                j_max: 300.0,
                ..servo.clone()
            },
            gear_ratio: 50.0,
            frame_j: 0.05,
            r_phi: 0.01,
            // Off by default; the Stribeck rate is an estimate (a hundredth of the frame's
            // 1 rad/s at 9 r/min).
            friction: Friction {
                coulomb: 0.0,
                stiction: 0.0,
                stribeck: 0.01,
            },
        };
        Params {
            supply,
            motor,
            screw: Screw {
                lead: 0.010,
                j: 1.56e-5,
                k: 80.0,
            },
            slider: Slider {
                m: 1.5,
                r_f: 20.0,
                m_payload: 0.0,
                r0: 0.20,
                // Off by default (physics.md's estimates for a preloaded guide and ball nut:
                // F_c 15 N, F_s 25 N); the Stribeck velocity is physics.md's 5 mm/s.
                friction: Friction {
                    coulomb: 0.0,
                    stiction: 0.0,
                    stribeck: 0.005,
                },
                // Off by default. The travel is an estimate: the 0.4 m screw less the nut and
                // the end bearings, centred on x = 0; the contact physics.md's estimates.
                stops: Stops {
                    on: false,
                    x_min: -0.15,
                    x_max: 0.15,
                    k: 1e6,
                    d: 200.0,
                },
            },
            arm: Arm {
                length: 0.350,
                width: 0.050,
                thickness: 0.004,
                rho: 2030.0,
                e: 25.24e9,
                zeta: 0.01,
                n_modes: 3,
                v0: 0.0,
                stiffening: true,
                m_tip: 0.0,
            },
            servo,
            rot,
            payload: Payload {
                m: 0.0,
                s: 0.0,
                j: 0.0,
            },
            method: Method::Dop853,
            h_fixed: DEFAULT_H_FIXED,
        }
    }
}

/// A parameter set the model cannot run with; names the parameter and says why.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's public name, e.g. `motor.R`.
    pub name: &'static str,
    /// What is wrong with it.
    pub why: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "parameter {}: {}", self.name, self.why)
    }
}

impl std::error::Error for ParamError {}

fn check(ok: bool, name: &'static str, why: impl FnOnce() -> String) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError { name, why: why() })
    }
}

fn positive(v: f64, name: &'static str) -> Result<(), ParamError> {
    check(v.is_finite() && v > 0.0, name, || {
        format!("must be finite and > 0, got {v}")
    })
}

fn non_negative(v: f64, name: &'static str) -> Result<(), ParamError> {
    check(v.is_finite() && v >= 0.0, name, || {
        format!("must be finite and >= 0, got {v}")
    })
}

impl Params {
    /// Writes every parameter (see [`Params::decode`]).
    pub fn encode(&self, e: &mut Enc) {
        let p = self;
        p.supply.encode(e);
        p.motor.encode(e);
        e.f64s(&[p.screw.lead, p.screw.j, p.screw.k]);
        e.f64s(&[p.slider.m, p.slider.r_f, p.slider.m_payload]);
        let a = &p.arm;
        e.f64s(&[a.length, a.width, a.thickness, a.rho, a.e, a.zeta]);
        e.u64(a.n_modes as u64);
        e.f64(a.v0);
        p.servo.encode(e);
        e.u8(p.method as u8);
        e.f64(p.h_fixed);
        e.f64(p.slider.r0);
        e.u8(u8::from(a.stiffening));
        let r = &p.rot;
        r.supply.encode(e);
        r.motor.encode(e);
        r.servo.encode(e);
        e.f64s(&[r.gear_ratio, r.frame_j, r.r_phi]);
        e.f64s(&[p.payload.m, p.payload.s, p.payload.j]);
        let (f, st) = (&p.slider.friction, &p.slider.stops);
        e.f64s(&[f.coulomb, f.stiction, f.stribeck]);
        e.u8(u8::from(st.on));
        e.f64s(&[st.x_min, st.x_max, st.k, st.d]);
        let f = &r.friction;
        e.f64s(&[f.coulomb, f.stiction, f.stribeck]);
        e.f64(a.m_tip);
    }

    /// Reads what [`Params::encode`] wrote and validates it.
    pub fn decode(d: &mut Dec) -> Result<Params, String> {
        let supply = Supply::decode(d)?;
        let motor = Motor::decode(d)?;
        let [lead, screw_j, k] = d.f64s()?;
        let [slider_m, r_f, m_payload] = d.f64s()?;
        let [length, width, thickness, rho, e, zeta] = d.f64s()?;
        let n_modes = usize::try_from(d.u64()?).map_err(|_| "bad mode count")?;
        let v0 = d.f64()?;
        let servo = Servo::decode(d)?;
        let method = d.u8()?;
        let method = Method::from_i32(i32::from(method))
            .ok_or_else(|| format!("bad solver method {method}"))?;
        let h_fixed = d.f64()?;
        let r0 = d.f64()?;
        let stiffening = match d.u8()? {
            0 => false,
            1 => true,
            v => return Err(format!("bad stiffening flag {v}")),
        };
        let rot_supply = Supply::decode(d)?;
        let rot_motor = Motor::decode(d)?;
        let rot_servo = Servo::decode(d)?;
        let [gear_ratio, frame_j, r_phi] = d.f64s()?;
        let [payload_m, payload_s, payload_j] = d.f64s()?;
        let friction = |d: &mut Dec| -> Result<Friction, String> {
            let [coulomb, stiction, stribeck] = d.f64s()?;
            Ok(Friction {
                coulomb,
                stiction,
                stribeck,
            })
        };
        let slider_friction = friction(d)?;
        let on = match d.u8()? {
            0 => false,
            1 => true,
            v => return Err(format!("bad end-stop flag {v}")),
        };
        let [x_min, x_max, k_stop, d_stop] = d.f64s()?;
        let frame_friction = friction(d)?;
        let m_tip = d.f64()?;
        let p = Params {
            supply,
            motor,
            screw: Screw {
                lead,
                j: screw_j,
                k,
            },
            slider: Slider {
                m: slider_m,
                r_f,
                m_payload,
                r0,
                friction: slider_friction,
                stops: Stops {
                    on,
                    x_min,
                    x_max,
                    k: k_stop,
                    d: d_stop,
                },
            },
            arm: Arm {
                length,
                width,
                thickness,
                rho,
                e,
                zeta,
                n_modes,
                v0,
                stiffening,
                m_tip,
            },
            servo,
            rot: Rotation {
                supply: rot_supply,
                motor: rot_motor,
                servo: rot_servo,
                gear_ratio,
                frame_j,
                r_phi,
                friction: frame_friction,
            },
            payload: Payload {
                m: payload_m,
                s: payload_s,
                j: payload_j,
            },
            method,
            h_fixed,
        };
        p.validate().map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// Checks every parameter and the relations between them.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.supply.validate(&TRANSLATION)?;
        self.motor.validate(&TRANSLATION)?;
        positive(self.screw.lead, "screw.lead")?;
        non_negative(self.screw.j, "screw.J")?;
        positive(self.screw.k, "screw.K")?;
        positive(self.slider.m, "slider.m")?;
        non_negative(self.slider.r_f, "slider.R_f")?;
        non_negative(self.slider.m_payload, "slider.m_payload")?;
        let a = &self.arm;
        positive(a.length, "arm.length")?;
        positive(a.width, "arm.width")?;
        positive(a.thickness, "arm.thickness")?;
        positive(a.rho, "arm.rho")?;
        positive(a.e, "arm.E")?;
        check(
            a.zeta.is_finite() && (0.0..1.0).contains(&a.zeta),
            "arm.zeta",
            || format!("must be in [0, 1), got {}", a.zeta),
        )?;
        check((1..=MAX_MODES).contains(&a.n_modes), "arm.n_modes", || {
            format!("must be 1 to {}, got {}", MAX_MODES, a.n_modes)
        })?;
        check(a.v0.is_finite(), "base.v0", || {
            format!("must be finite, got {}", a.v0)
        })?;
        check(
            a.m_tip.is_finite() && (0.0..=MAX_TIP_MASS).contains(&a.m_tip),
            "arm.m_tip",
            || format!("must be in [0, {MAX_TIP_MASS}] kg, got {}", a.m_tip),
        )?;
        self.servo.validate(&TRANSLATION)?;
        self.slider.friction.validate(&SLIDER_FRICTION)?;
        self.slider.stops.validate()?;
        check(
            self.h_fixed.is_finite() && self.h_fixed > 0.0 && (1.0 / self.h_fixed).is_finite(),
            "solver.h_fixed",
            || format!("must be finite and > 0, got {}", self.h_fixed),
        )?;
        self.validate_derived()?;
        self.validate_rotation()
    }

    /// The rotation axis and the payload: used by RPRobot and RPAxes only, but always valid, so
    /// that any parameter set can build any model.
    fn validate_rotation(&self) -> Result<(), ParamError> {
        let r = &self.rot;
        r.supply.validate(&ROTATION)?;
        r.motor.validate(&ROTATION)?;
        r.servo.validate(&ROTATION)?;
        positive(r.gear_ratio, "rot.gear.ratio")?;
        positive(r.frame_j, "rot.frame.J")?;
        non_negative(r.r_phi, "rot.frame.R_phi")?;
        r.friction.validate(&FRAME_FRICTION)?;
        check(self.slider.r0.is_finite(), "slider.r0", || {
            format!("must be finite, got {}", self.slider.r0)
        })?;
        non_negative(self.payload.m, "payload.m")?;
        check(self.payload.s.is_finite(), "payload.s", || {
            format!("must be finite, got {}", self.payload.s)
        })?;
        non_negative(self.payload.j, "payload.J")?;
        let usable = |v: f64| v.is_finite() && v > 0.0;
        let l_s = r.motor.l - r.motor.m;
        check(usable(1.0 / l_s), "rot.motor.L", || {
            format!("L - M = {l_s} H is too small")
        })?;
        let j0 = self.frame_inertia();
        check(usable(j0) && usable(1.0 / j0), "rot.frame.J", || {
            format!("J_f + n_g^2 J_m = {j0} kg m^2 is unusable")
        })?;
        if r.supply.mode == SupplyMode::Servo {
            let k_t = 1.5 * f64::from(r.motor.p) * r.motor.psi_f;
            check(usable(k_t) && usable(1.0 / k_t), "rot.motor.psi_f", || {
                format!("the servo needs a torque constant 1.5 p psi_f > 0, got {k_t} N m/A")
            })?;
        }
        Ok(())
    }

    /// The quantities the equations divide by or integrate with must be finite and positive
    /// too: a denormal lead or length passes "> 0" and still makes a stiffness or a natural
    /// frequency infinite.
    fn validate_derived(&self) -> Result<(), ParamError> {
        let usable = |v: f64| v.is_finite() && v > 0.0;
        let ratio = self.screw_ratio();
        let drive_train = ratio * ratio * self.screw.k / self.slider.m;
        check(usable(ratio) && usable(drive_train), "screw.lead", || {
            format!(
                "{} m makes the screw ratio 2 pi / lead = {ratio} rad/m unusable",
                self.screw.lead
            )
        })?;
        check(usable(1.0 / self.l_s()), "motor.L", || {
            format!("L - M = {} H is too small", self.l_s())
        })?;
        check(usable(1.0 / self.j_total()), "motor.J", || {
            format!("J_m + J_b = {} kg m^2 is too small", self.j_total())
        })?;
        if self.supply.mode == SupplyMode::Servo {
            let k_t = self.torque_constant();
            check(usable(k_t) && usable(1.0 / k_t), "motor.psi_f", || {
                format!("the servo needs a torque constant 1.5 p psi_f > 0, got {k_t} N m/A")
            })?;
        }
        let a = &self.arm;
        let ei = a.e * a.width * a.thickness.powi(3) / 12.0;
        let rho_a = a.rho * a.width * a.thickness;
        check(usable(ei), "arm.thickness", || {
            format!("bending stiffness E I = {ei} N m^2 is unusable")
        })?;
        check(
            usable(rho_a) && usable(rho_a * a.length),
            "arm.width",
            || format!("mass per length rho A = {rho_a} kg/m is unusable"),
        )?;
        // Highest retained natural frequency, (beta_n / L)^2 sqrt(EI / rho A).
        let beta_l = (a.n_modes as f64 - 0.5) * std::f64::consts::PI;
        let omega = (beta_l / a.length).powi(2) * (ei / rho_a).sqrt();
        check(usable(omega), "arm.length", || {
            format!("{} m gives a natural frequency of {omega} rad/s", a.length)
        })
    }

    /// Synchronous (cyclic) inductance L_s = L - M of the star winding [H].
    pub fn l_s(&self) -> f64 {
        self.motor.l - self.motor.m
    }

    /// Rotor plus screw inertia [kg m^2].
    pub fn j_total(&self) -> f64 {
        self.motor.j + self.screw.j
    }

    /// Screw ratio 2 pi / lead [rad/m]: rotor angle per metre of travel.
    pub fn screw_ratio(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.screw.lead
    }

    /// Torque constant K_t = 1.5 p psi_f [N m/A] per ampere of i_q (amplitude-invariant Park
    /// transform: i_q is the peak phase current).
    pub fn torque_constant(&self) -> f64 {
        1.5 * f64::from(self.motor.p) * self.motor.psi_f
    }

    /// Synchronous base speed f · lead / p [m/s].
    pub fn synchronous_base_speed(&self) -> f64 {
        self.supply.f * self.screw.lead / f64::from(self.motor.p)
    }

    /// Whether any torque-ripple source is on (flux harmonics, cogging; in supply mode servo
    /// the dead time and the current sensors' errors too), on either motor.
    pub fn has_ripple(&self) -> bool {
        let on = |m: &Motor, s: &Servo| {
            m.psi_5 != 0.0
                || m.psi_7 != 0.0
                || m.t_cog != 0.0
                || s.t_dead != 0.0
                || s.i_offset_a != 0.0
                || s.i_offset_b != 0.0
                || s.i_gain_b != 0.0
        };
        on(&self.motor, &self.servo) || on(&self.rot.motor, &self.rot.servo)
    }

    /// The same parameters with every torque-ripple source off on both motors: the ideal
    /// machine whose operating point and modes the linear analysis finds (the ripple is a
    /// periodic excitation of it, not part of the operating point).
    pub fn without_ripple(&self) -> Params {
        let mut p = self.clone();
        for (m, s) in [
            (&mut p.motor, &mut p.servo),
            (&mut p.rot.motor, &mut p.rot.servo),
        ] {
            m.psi_5 = 0.0;
            m.psi_7 = 0.0;
            m.t_cog = 0.0;
            s.t_dead = 0.0;
            s.i_offset_a = 0.0;
            s.i_offset_b = 0.0;
            s.i_gain_b = 0.0;
        }
        p
    }
}

impl Params {
    /// The frame's own inertia about its axis with motor 1's rotor through the reducer,
    /// J0 = J_f + n_g^2 J_m1 [kg m^2].
    pub fn frame_inertia(&self) -> f64 {
        let r = &self.rot;
        r.frame_j + r.gear_ratio * r.gear_ratio * r.motor.j
    }

    /// The frame's synchronous speed 2 pi f / (p n_g) of motor 1's supply [rad/s].
    pub fn synchronous_frame_speed(&self) -> f64 {
        let r = &self.rot;
        2.0 * std::f64::consts::PI * r.supply.f / (f64::from(r.motor.p) * r.gear_ratio)
    }
}

/// The public names of one axis's supply, motor and servo parameters, for the messages.
pub struct AxisNames {
    f: &'static str,
    t_ramp: &'static str,
    k_u: &'static str,
    p: &'static str,
    r: &'static str,
    l: &'static str,
    m: &'static str,
    psi_f: &'static str,
    j: &'static str,
    r_b: &'static str,
    theta0: &'static str,
    psi_5: &'static str,
    psi_7: &'static str,
    t_cog: &'static str,
    n_cog: &'static str,
    u_dc: &'static str,
    i_max: &'static str,
    f_current: &'static str,
    f_speed: &'static str,
    f_position: &'static str,
    k_ff: &'static str,
    distance: &'static str,
    v_max: &'static str,
    a_max: &'static str,
    j_max: &'static str,
    t_start: &'static str,
    shaper_f: &'static str,
    t_dead: &'static str,
    f_sw: &'static str,
    i_band: &'static str,
    i_offset_a: &'static str,
    i_offset_b: &'static str,
    i_gain_b: &'static str,
    f_sample: &'static str,
    delay: &'static str,
    speed_divider: &'static str,
    position_divider: &'static str,
    encoder_bits: &'static str,
}

/// The translational axis (motor 2).
pub const TRANSLATION: AxisNames = AxisNames {
    f: "supply.f",
    t_ramp: "supply.t_ramp",
    k_u: "supply.k_U",
    p: "motor.p",
    r: "motor.R",
    l: "motor.L",
    m: "motor.M",
    psi_f: "motor.psi_f",
    j: "motor.J",
    r_b: "motor.R_b",
    theta0: "motor.theta0",
    psi_5: "motor.psi_5",
    psi_7: "motor.psi_7",
    t_cog: "motor.T_cog",
    n_cog: "motor.n_cog",
    u_dc: "inverter.U_dc",
    i_max: "servo.i_max",
    f_current: "servo.f_current",
    f_speed: "servo.f_speed",
    f_position: "servo.f_position",
    k_ff: "servo.k_ff",
    distance: "servo.distance",
    v_max: "servo.v_max",
    a_max: "servo.a_max",
    j_max: "servo.j_max",
    t_start: "servo.t_start",
    shaper_f: "servo.shaper_f",
    t_dead: "inverter.t_dead",
    f_sw: "inverter.f_sw",
    i_band: "inverter.i_band",
    i_offset_a: "servo.i_offset_a",
    i_offset_b: "servo.i_offset_b",
    i_gain_b: "servo.i_gain_b",
    f_sample: "servo.f_sample",
    delay: "servo.delay",
    speed_divider: "servo.speed_divider",
    position_divider: "servo.position_divider",
    encoder_bits: "encoder.bits",
};

/// The rotation axis (motor 1).
pub const ROTATION: AxisNames = AxisNames {
    f: "rot.supply.f",
    t_ramp: "rot.supply.t_ramp",
    k_u: "rot.supply.k_U",
    p: "rot.motor.p",
    r: "rot.motor.R",
    l: "rot.motor.L",
    m: "rot.motor.M",
    psi_f: "rot.motor.psi_f",
    j: "rot.motor.J",
    r_b: "rot.motor.R_b",
    theta0: "rot.motor.theta0",
    // Motor 1's ripple fields are not variables (they stay at their ideal defaults); these
    // names only appear if a restored FMU state carries a bad value.
    psi_5: "rot.motor.psi_5",
    psi_7: "rot.motor.psi_7",
    t_cog: "rot.motor.T_cog",
    n_cog: "rot.motor.n_cog",
    u_dc: "rot.inverter.U_dc",
    i_max: "rot.servo.i_max",
    f_current: "rot.servo.f_current",
    f_speed: "rot.servo.f_speed",
    f_position: "rot.servo.f_position",
    k_ff: "rot.servo.k_ff",
    distance: "rot.servo.distance",
    v_max: "rot.servo.v_max",
    a_max: "rot.servo.a_max",
    j_max: "rot.servo.j_max",
    t_start: "rot.servo.t_start",
    shaper_f: "rot.servo.shaper_f",
    t_dead: "rot.inverter.t_dead",
    f_sw: "rot.inverter.f_sw",
    i_band: "rot.inverter.i_band",
    i_offset_a: "rot.servo.i_offset_a",
    i_offset_b: "rot.servo.i_offset_b",
    i_gain_b: "rot.servo.i_gain_b",
    f_sample: "rot.servo.f_sample",
    delay: "rot.servo.delay",
    speed_divider: "rot.servo.speed_divider",
    position_divider: "rot.servo.position_divider",
    encoder_bits: "rot.encoder.bits",
};

/// The public names of one axis's friction parameters and their unit, for the messages.
pub struct FrictionNames {
    coulomb: &'static str,
    stiction: &'static str,
    stribeck: &'static str,
    unit: &'static str,
}

/// The slider's friction.
pub const SLIDER_FRICTION: FrictionNames = FrictionNames {
    coulomb: "slider.F_c",
    stiction: "slider.F_s",
    stribeck: "slider.v_s",
    unit: "N",
};

/// The frame bearing's friction.
pub const FRAME_FRICTION: FrictionNames = FrictionNames {
    coulomb: "rot.frame.T_c",
    stiction: "rot.frame.T_s",
    stribeck: "rot.frame.omega_s",
    unit: "N m",
};

/// The largest static friction [N or N m]: far beyond what any guide or bearing of this
/// machine holds (its motor pushes the slider with about 800 N at the rated torque), and small
/// enough that every force the friction law computes stays far from overflow.
pub const MAX_FRICTION: f64 = 1e5;

impl Friction {
    fn validate(&self, n: &FrictionNames) -> Result<(), ParamError> {
        check(
            self.stiction.is_finite() && (0.0..=MAX_FRICTION).contains(&self.stiction),
            n.stiction,
            || {
                format!(
                    "must be in [0, {MAX_FRICTION}] {}, got {}",
                    n.unit, self.stiction
                )
            },
        )?;
        non_negative(self.coulomb, n.coulomb)?;
        check(self.coulomb <= self.stiction, n.coulomb, || {
            format!(
                "must be at most {} = {} {} (sliding friction cannot exceed the static one), got {}",
                n.stiction, self.stiction, n.unit, self.coulomb
            )
        })?;
        positive(self.stribeck, n.stribeck)
    }
}

/// The largest contact stiffness of a stop [N/m] and damping [N s/m]: stiffer than a steel
/// block, and bounded so that the contact's natural frequency stays within what the integrator
/// resolves in a handful of steps.
pub const MAX_STOP_STIFFNESS: f64 = 1e10;
/// See [`MAX_STOP_STIFFNESS`].
pub const MAX_STOP_DAMPING: f64 = 1e6;

impl Stops {
    fn validate(&self) -> Result<(), ParamError> {
        for (v, name) in [(self.x_min, "slider.x_min"), (self.x_max, "slider.x_max")] {
            check(v.is_finite() && v.abs() <= 1e3, name, || {
                format!("must be finite and within 1000 m, got {v}")
            })?;
        }
        check(
            self.k.is_finite() && self.k > 0.0 && self.k <= MAX_STOP_STIFFNESS,
            "slider.k_stop",
            || format!("must be in (0, {MAX_STOP_STIFFNESS}] N/m, got {}", self.k),
        )?;
        check(
            self.d.is_finite() && (0.0..=MAX_STOP_DAMPING).contains(&self.d),
            "slider.d_stop",
            || format!("must be in [0, {MAX_STOP_DAMPING}] N s/m, got {}", self.d),
        )?;
        // The travel's ends are related only while the stops are on: they may be set in any
        // order before slider.stops switches them on.
        if self.on {
            check(self.x_min < self.x_max, "slider.x_min", || {
                format!(
                    "must be below slider.x_max = {} m while slider.stops is on, got {}",
                    self.x_max, self.x_min
                )
            })?;
        }
        Ok(())
    }
}

impl Supply {
    fn encode(&self, e: &mut Enc) {
        e.u8(self.mode as u8);
        e.f64s(&[self.f, self.t_ramp, self.k_u]);
    }

    fn decode(d: &mut Dec) -> Result<Supply, String> {
        let mode = d.u8()?;
        let mode = SupplyMode::from_i32(i32::from(mode))
            .ok_or_else(|| format!("bad supply mode {mode}"))?;
        let [f, t_ramp, k_u] = d.f64s()?;
        Ok(Supply {
            mode,
            f,
            t_ramp,
            k_u,
        })
    }

    fn validate(&self, n: &AxisNames) -> Result<(), ParamError> {
        non_negative(self.f, n.f)?;
        positive(self.t_ramp, n.t_ramp)?;
        non_negative(self.k_u, n.k_u)
    }
}

impl Motor {
    fn encode(&self, e: &mut Enc) {
        e.u64(u64::from(self.p));
        let m = self;
        e.f64s(&[m.r, m.l, m.m, m.psi_f, m.j, m.r_b, m.theta0]);
        e.f64s(&[m.psi_5, m.psi_7, m.t_cog]);
        e.u64(u64::from(m.n_cog));
    }

    fn decode(d: &mut Dec) -> Result<Motor, String> {
        let p = u32::try_from(d.u64()?).map_err(|_| "bad pole-pair count")?;
        let [r, l, m, psi_f, j, r_b, theta0] = d.f64s()?;
        let [psi_5, psi_7, t_cog] = d.f64s()?;
        let n_cog = u32::try_from(d.u64()?).map_err(|_| "bad cogging order")?;
        Ok(Motor {
            p,
            r,
            l,
            m,
            psi_f,
            j,
            r_b,
            theta0,
            psi_5,
            psi_7,
            t_cog,
            n_cog,
        })
    }

    fn validate(&self, n: &AxisNames) -> Result<(), ParamError> {
        let m = self;
        check((1..=64).contains(&m.p), n.p, || {
            format!("must be 1 to 64 pole pairs, got {}", m.p)
        })?;
        non_negative(m.r, n.r)?;
        positive(m.l, n.l)?;
        check(m.m.is_finite(), n.m, || {
            format!("must be finite, got {}", m.m)
        })?;
        check(m.l - m.m > 0.0, n.m, || {
            format!(
                "the synchronous inductance L - M must be > 0, got L = {} H, M = {} H",
                m.l, m.m
            )
        })?;
        non_negative(m.psi_f, n.psi_f)?;
        positive(m.j, n.j)?;
        non_negative(m.r_b, n.r_b)?;
        check(m.theta0.is_finite(), n.theta0, || {
            format!("must be finite, got {}", m.theta0)
        })?;
        for (h, name) in [(m.psi_5, n.psi_5), (m.psi_7, n.psi_7)] {
            check(h.is_finite() && h.abs() <= MAX_FLUX_HARMONIC, name, || {
                format!(
                    "must be in [-{MAX_FLUX_HARMONIC}, {MAX_FLUX_HARMONIC}] (a harmonic relative to psi_f), got {h}"
                )
            })?;
        }
        check(
            m.t_cog.is_finite() && (0.0..=MAX_COGGING).contains(&m.t_cog),
            n.t_cog,
            || {
                format!(
                    "must be in [0, {MAX_COGGING}] N m (at most the rated torque; its phase is fixed: no torque at theta = 0), got {}",
                    m.t_cog
                )
            },
        )?;
        check((1..=MAX_COGGING_ORDER).contains(&m.n_cog), n.n_cog, || {
            format!(
                "must be 1 to {MAX_COGGING_ORDER} periods per revolution, got {}",
                m.n_cog
            )
        })
    }
}

impl Servo {
    fn encode(&self, e: &mut Enc) {
        let s = self;
        e.f64s(&[
            s.u_dc,
            s.i_max,
            s.f_current,
            s.f_speed,
            s.f_position,
            s.k_ff,
        ]);
        e.u8(s.control as u8);
        e.u8(s.profile as u8);
        e.f64s(&[s.distance, s.v_max, s.a_max, s.j_max, s.t_start]);
        e.u8(s.shaper as u8);
        e.f64(s.shaper_f);
        e.u8(s.shaper_tuning as u8);
        e.f64s(&[
            s.t_dead,
            s.f_sw,
            s.i_band,
            s.i_offset_a,
            s.i_offset_b,
            s.i_gain_b,
        ]);
        e.f64(s.f_sample);
        for n in [s.delay, s.speed_divider, s.position_divider, s.encoder_bits] {
            e.u64(u64::from(n));
        }
    }

    fn decode(d: &mut Dec) -> Result<Servo, String> {
        let [u_dc, i_max, f_current, f_speed, f_position, k_ff] = d.f64s()?;
        let control = d.u8()?;
        let control = ServoControl::from_i32(i32::from(control))
            .ok_or_else(|| format!("bad servo control {control}"))?;
        let profile = d.u8()?;
        let profile = MoveProfile::from_i32(i32::from(profile))
            .ok_or_else(|| format!("bad servo profile {profile}"))?;
        let [distance, v_max, a_max, j_max, t_start] = d.f64s()?;
        let shaper = d.u8()?;
        let shaper = ShaperKind::from_i32(i32::from(shaper))
            .ok_or_else(|| format!("bad shaper {shaper}"))?;
        let shaper_f = d.f64()?;
        let tuning = d.u8()?;
        let shaper_tuning = ShaperTuning::from_i32(i32::from(tuning))
            .ok_or_else(|| format!("bad shaper tuning {tuning}"))?;
        let [t_dead, f_sw, i_band, i_offset_a, i_offset_b, i_gain_b] = d.f64s()?;
        let f_sample = d.f64()?;
        let mut int = || -> Result<u32, String> {
            u32::try_from(d.u64()?).map_err(|_| "sampled servo setting out of range".to_string())
        };
        let (delay, speed_divider, position_divider, encoder_bits) =
            (int()?, int()?, int()?, int()?);
        Ok(Servo {
            u_dc,
            i_max,
            f_current,
            f_speed,
            f_position,
            k_ff,
            control,
            profile,
            distance,
            v_max,
            a_max,
            j_max,
            t_start,
            shaper,
            shaper_f,
            shaper_tuning,
            t_dead,
            f_sw,
            i_band,
            i_offset_a,
            i_offset_b,
            i_gain_b,
            f_sample,
            delay,
            speed_divider,
            position_divider,
            encoder_bits,
        })
    }

    fn validate(&self, n: &AxisNames) -> Result<(), ParamError> {
        let v = self;
        positive(v.u_dc, n.u_dc)?;
        positive(v.i_max, n.i_max)?;
        positive(v.f_current, n.f_current)?;
        positive(v.f_speed, n.f_speed)?;
        positive(v.f_position, n.f_position)?;
        check(
            v.k_ff.is_finite() && (0.0..=1.0).contains(&v.k_ff),
            n.k_ff,
            || format!("must be in [0, 1], got {}", v.k_ff),
        )?;
        check(v.distance.is_finite(), n.distance, || {
            format!("must be finite, got {}", v.distance)
        })?;
        positive(v.v_max, n.v_max)?;
        positive(v.a_max, n.a_max)?;
        positive(v.j_max, n.j_max)?;
        non_negative(v.t_start, n.t_start)?;
        non_negative(v.shaper_f, n.shaper_f)?;
        non_negative(v.t_dead, n.t_dead)?;
        positive(v.f_sw, n.f_sw)?;
        check(v.t_dead * v.f_sw <= MAX_DEAD_TIME_SHARE, n.t_dead, || {
            format!(
                "must be at most {MAX_DEAD_TIME_SHARE} of the PWM period 1 / f_sw = {} s, got {} s",
                1.0 / v.f_sw,
                v.t_dead
            )
        })?;
        positive(v.i_band, n.i_band)?;
        for (off, name) in [(v.i_offset_a, n.i_offset_a), (v.i_offset_b, n.i_offset_b)] {
            check(off.is_finite() && off.abs() <= v.i_max, name, || {
                format!(
                    "must be finite and at most the current limit {} = {} A in magnitude, got {off}",
                    n.i_max, v.i_max
                )
            })?;
        }
        check(
            v.i_gain_b.is_finite() && v.i_gain_b.abs() <= MAX_GAIN_ERROR,
            n.i_gain_b,
            || {
                format!(
                    "must be in [-{MAX_GAIN_ERROR}, {MAX_GAIN_ERROR}], got {}",
                    v.i_gain_b
                )
            },
        )?;
        check(
            v.f_sample.is_finite() && (0.0..=MAX_SAMPLE_RATE).contains(&v.f_sample),
            n.f_sample,
            || {
                format!(
                    "must be 0 (continuous) or a sample rate up to {MAX_SAMPLE_RATE} Hz, got {}",
                    v.f_sample
                )
            },
        )?;
        check(v.delay <= MAX_SAMPLE_DELAY, n.delay, || {
            format!("must be 0 to {MAX_SAMPLE_DELAY} samples, got {}", v.delay)
        })?;
        for (div, name) in [
            (v.speed_divider, n.speed_divider),
            (v.position_divider, n.position_divider),
        ] {
            check((1..=MAX_DIVIDER).contains(&div), name, || {
                format!("must be 1 to {MAX_DIVIDER}, got {div}")
            })?;
        }
        check(v.encoder_bits <= MAX_ENCODER_BITS, n.encoder_bits, || {
            format!(
                "must be 0 (ideal) to {MAX_ENCODER_BITS} bits per revolution, got {}",
                v.encoder_bits
            )
        })
    }
}
