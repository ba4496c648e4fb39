//! The servo amplifier: field-oriented control of the PMSM (PI current loops on i_d and i_q in
//! the rotor frame with decoupling and back-EMF feed-forward), a PI speed loop over them and a
//! proportional position loop on the motor angle (semi-closed loop: the slider position is
//! taken as theta lead / 2 pi), with the inverter's voltage limit and the current limit, both
//! with anti-windup by back-calculation.
//!
//! Continuous time with an averaged inverter (the PWM ripple averaged out): a sampled
//! controller at a drive's 8 to 16 kHz would cost 8 000 to 16 000 events a second in model
//! exchange and a step-size cap in co-simulation, for the one effect it adds, the computation
//! and PWM delay of about 1.5 sampling periods (90 us at 16 kHz, some 30 degrees of phase at
//! a 1 kHz current crossover). The model therefore shows the loops as their tuning rules
//! intend them; a delay-limited real current loop is slower, and its speed loop's phase
//! margin at 100 Hz loses about 3 degrees.
//!
//! Gains by the textbook rules (physics.md, "Servo drive and input shaping"), from the loop
//! bandwidths w = 2 pi f:
//! - current: K_p = L_s w_c, K_i = R w_c (the PI zero cancels the winding's pole R / L_s, so
//!   i / i* = w_c / (s + w_c));
//! - speed: K_p = J w_s / K_t, K_i = K_p w_s / 10, with K_t = 1.5 p psi_f and J the inertia seen
//!   by the motor, J_m + J_b + m (lead / 2 pi)^2 (m the slider with what it carries);
//! - position: K_p = w_p [1/s] on the rotor angle, plus speed feed-forward k_ff.
//!
//! Anti-windup: each integrator is driven back by (saturated - unsaturated) output times the
//! loop's bandwidth (tracking time constant 1 / w).
//!
//! Integrator states: z_d, z_q [V] (the current PIs' integral terms) and z_w [A] (the speed
//! PI's).

use super::params::{Motor, Params, Servo, ServoControl};
use super::scalar::Scalar;
use std::f64::consts::PI;

/// Gains and limits, computed once from the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Gains {
    /// Current-loop bandwidth w_c [rad/s].
    pub w_c: f64,
    /// Current PI: K_p [V/A] and K_i [V/(A s)].
    pub kp_c: f64,
    pub ki_c: f64,
    /// Speed-loop bandwidth w_s [rad/s].
    pub w_s: f64,
    /// Speed PI: K_p [A s/rad] and K_i [A/rad].
    pub kp_w: f64,
    pub ki_w: f64,
    /// Position gain [1/s].
    pub kp_x: f64,
    /// Speed feed-forward gain [-].
    pub k_ff: f64,
    /// Phase-voltage amplitude limit U_dc / sqrt(3) [V].
    pub u_max: f64,
    /// Current limit [A].
    pub i_max: f64,
    /// Synchronous inductance [H], magnet flux [Wb], pole pairs [-]: the decoupling terms.
    pub l_s: f64,
    pub psi_f: f64,
    pub p: f64,
    /// Outermost loop.
    pub control: ServoControl,
}

impl Gains {
    /// Gains for `params` with `mass` [kg] moving with the slider (what the screw carries).
    pub fn new(params: &Params, mass: f64) -> Gains {
        let l = params.screw.lead / (2.0 * PI);
        let j = params.j_total() + mass * l * l;
        Gains::for_motor(&params.servo, &params.motor, j)
    }

    /// Gains of the servo `s` driving `motor` with the inertia `j` [kg m^2] seen at its shaft
    /// (rotor included).
    pub fn for_motor(s: &Servo, motor: &Motor, j: f64) -> Gains {
        let w_c = 2.0 * PI * s.f_current;
        let w_s = 2.0 * PI * s.f_speed;
        let l_s = motor.l - motor.m;
        let k_t = 1.5 * f64::from(motor.p) * motor.psi_f;
        let kp_w = j * w_s / k_t;
        Gains {
            w_c,
            kp_c: l_s * w_c,
            ki_c: motor.r * w_c,
            w_s,
            kp_w,
            ki_w: kp_w * w_s / 10.0,
            kp_x: 2.0 * PI * s.f_position,
            k_ff: s.k_ff,
            u_max: s.u_dc / 3f64.sqrt(),
            i_max: s.i_max,
            l_s,
            psi_f: motor.psi_f,
            p: f64::from(motor.p),
            control: s.control,
        }
    }
}

/// What the controller measures and is commanded, at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Measured<T> {
    /// Phase currents [A].
    pub i: [T; 3],
    /// sin and cos of (p theta - phi_k), the electrical angle per phase.
    pub sin_k: [T; 3],
    pub cos_k: [T; 3],
    /// Rotor speed [rad/s] and angle [rad].
    pub omega: T,
    pub theta: T,
    /// Integrator states z_d, z_q [V], z_w [A].
    pub z: [T; 3],
}

/// References: rotor angle [rad] and speed feed-forward [rad/s] (position control), speed
/// [rad/s] (speed control), q current [A] (current control), and a q current added to the
/// speed loop's output (to the q-current command in current control) [A], an outer
/// controller's share of the torque.
#[derive(Clone, Copy, Debug)]
pub struct Reference<T> {
    pub theta: T,
    pub omega_ff: T,
    pub omega: T,
    pub i_q: T,
    pub i_q_ff: T,
}

/// `demand` plus the added q current `ff` [A]; none leaves the demand as it was, to the bit.
#[inline(always)]
fn with_feed<T: Scalar>(demand: T, ff: T) -> T {
    if ff.is_zero() {
        demand
    } else {
        demand + ff
    }
}

/// The controller's output at one instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct Action<T> {
    /// Phase voltages [V] (star point at the winding's neutral).
    pub u: [T; 3],
    /// Voltages in the rotor frame [V], after the limit.
    pub u_d: T,
    pub u_q: T,
    /// Currents in the rotor frame [A].
    pub i_d: T,
    pub i_q: T,
    /// Derivatives of z_d, z_q [V/s] and z_w [A/s].
    pub dz: [T; 3],
    /// The demands before the limits: voltage amplitude [V] and q current [A]. Anti-windup
    /// keeps them near the limits while they act.
    pub u_free: T,
    pub i_q_free: T,
}

/// Park transform (amplitude-invariant): (d, q) of phase quantities `y`.
pub fn park<T: Scalar>(y: &[T; 3], sin_k: &[T; 3], cos_k: &[T; 3]) -> (T, T) {
    let d = (y[0] * cos_k[0] + y[1] * cos_k[1] + y[2] * cos_k[2]) * (2.0 / 3.0);
    let q = (y[0] * sin_k[0] + y[1] * sin_k[1] + y[2] * sin_k[2]) * (-2.0 / 3.0);
    (d, q)
}

/// Inverse Park transform: phase quantities of (d, q).
pub fn inverse_park<T: Scalar>(d: T, q: T, sin_k: &[T; 3], cos_k: &[T; 3]) -> [T; 3] {
    [0, 1, 2].map(|k| d * cos_k[k] - q * sin_k[k])
}

/// `v` limited to [-limit, limit] (exact on duals: the derivative of the branch taken).
fn clamp<T: Scalar>(v: T, limit: f64) -> T {
    if v.value() > limit {
        T::cst(limit)
    } else if v.value() < -limit {
        T::cst(-limit)
    } else {
        v
    }
}

/// The control law.
pub fn control<T: Scalar>(g: &Gains, m: &Measured<T>, r: &Reference<T>) -> Action<T> {
    let zero = T::cst(0.0);
    let (i_d, i_q) = park(&m.i, &m.sin_k, &m.cos_k);
    // Speed loop (with the position loop outside it) gives i_q*.
    let (i_q_ref, i_q_free, dz_w) = match g.control {
        ServoControl::Current => {
            let demand = with_feed(r.i_q, r.i_q_ff);
            (clamp(demand, g.i_max), demand, zero)
        }
        ServoControl::Speed | ServoControl::Position => {
            let omega_ref = if g.control == ServoControl::Position {
                (r.theta - m.theta) * g.kp_x + r.omega_ff * g.k_ff
            } else {
                r.omega
            };
            let e = omega_ref - m.omega;
            // The current limit holds the sum, and anti-windup acts on it: an added current
            // that saturates the drive winds the speed integrator back like its own demand.
            let free = with_feed(e * g.kp_w + m.z[2], r.i_q_ff);
            let limited = clamp(free, g.i_max);
            (limited, free, e * g.ki_w + (limited - free) * g.w_s)
        }
    };
    // Current loops with decoupling: u_d = R i_d + L_s i_d' - w_e L_s i_q,
    // u_q = R i_q + L_s i_q' + w_e (L_s i_d + psi_f).
    let w_e = m.omega * g.p;
    let (e_d, e_q) = (-i_d, i_q_ref - i_q);
    let free_d = e_d * g.kp_c + m.z[0] - w_e * i_q * g.l_s;
    let free_q = e_q * g.kp_c + m.z[1] + w_e * (i_d * g.l_s + T::cst(g.psi_f));
    // Space-vector limit: the voltage vector scaled back onto the circle |u| = U_dc / sqrt 3.
    let norm2 = free_d * free_d + free_q * free_q;
    let u_free = norm2.sqrt();
    let (u_d, u_q) = if norm2.value() > g.u_max * g.u_max {
        let scale = T::cst(g.u_max) / u_free;
        (free_d * scale, free_q * scale)
    } else {
        (free_d, free_q)
    };
    Action {
        u: inverse_park(u_d, u_q, &m.sin_k, &m.cos_k),
        u_d,
        u_q,
        i_d,
        i_q,
        dz: [
            e_d * g.ki_c + (u_d - free_d) * g.w_c,
            e_q * g.ki_c + (u_q - free_q) * g.w_c,
            dz_w,
        ],
        u_free,
        i_q_free,
    }
}

/// The sign of `x` made smooth over |x| < 1: x (3 - x^2) / 2 there (C1: value and slope meet
/// the constant +-1 at the band's edges), exact +-1 outside.
fn smooth_sign<T: Scalar>(x: T) -> T {
    let v = x.value();
    if v >= 1.0 {
        T::cst(1.0)
    } else if v <= -1.0 {
        T::cst(-1.0)
    } else {
        x * (T::cst(3.0) - x * x) * 0.5
    }
}

/// The inverter's dead-time voltage error, averaged over a PWM period, referred to the star
/// point [V]: each leg is short by `amplitude` = U_dc t_dead f_sw times the sign of its
/// current, the sign smoothed over the current band `band` [A] ([`smooth_sign`]); the mean of
/// the three legs (a common-mode voltage the isolated neutral takes up) is subtracted.
pub fn dead_time_error<T: Scalar>(amplitude: f64, band: f64, i: &[T; 3]) -> [T; 3] {
    let inv = 1.0 / band;
    let leg = i.map(|ik| smooth_sign(ik * inv) * -amplitude);
    let mean = (leg[0] + leg[1] + leg[2]) * (1.0 / 3.0);
    leg.map(|v| v - mean)
}

/// The currents the servo's two sensors report, phase c computed from them: i_a + offset_a,
/// (1 + gain_b) i_b + offset_b, and minus their sum [A].
pub fn measured_currents<T: Scalar>(
    offset_a: f64,
    offset_b: f64,
    gain_b: f64,
    i: &[T; 3],
) -> [T; 3] {
    let a = i[0] + T::cst(offset_a);
    let b = i[1] * (1.0 + gain_b) + T::cst(offset_b);
    [a, b, -a - b]
}
