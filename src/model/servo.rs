//! The servo amplifier: field-oriented control of the PMSM (PI current loops on i_d and i_q in
//! the rotor frame with decoupling and back-EMF feed-forward), a PI speed loop over them and a
//! proportional position loop on the motor angle (semi-closed loop: the slider position is
//! taken as theta lead / 2 pi), with the inverter's voltage limit and the current limit, both
//! with anti-windup by back-calculation.
//!
//! Continuous time with an averaged inverter (the PWM ripple averaged out) by default: the
//! loops as their tuning rules intend them. With `servo.f_sample` > 0 the same loops run as a
//! digital drive runs them ([`sample`]): at the instants k / f_sample, the command applied
//! `servo.delay` samples later and held in between (the computation and PWM delay of about
//! 1.5 periods that limits a real current loop), the outer loops every n-th sample, the angle
//! from an encoder of finite resolution.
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

/// The sampled drive's settings (`servo.f_sample` > 0), from the parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Sample rate [Hz] and period [s].
    pub f: f64,
    pub period: f64,
    /// Computation delay [samples].
    pub delay: usize,
    /// The speed and position loops run every n-th sample.
    pub speed_divider: u64,
    pub position_divider: u64,
    /// Encoder resolution [bits per revolution]; 0 ideal.
    pub encoder_bits: u32,
}

impl Sampling {
    /// The sampling of servo `s`, None for the continuous servo (`f_sample` = 0).
    pub fn of(s: &Servo) -> Option<Sampling> {
        (s.f_sample > 0.0).then(|| Sampling {
            f: s.f_sample,
            period: 1.0 / s.f_sample,
            delay: s.delay as usize,
            speed_divider: u64::from(s.speed_divider),
            position_divider: u64::from(s.position_divider),
            encoder_bits: s.encoder_bits,
        })
    }

    /// The instant of sample `k` [s]: k / f, computed from k, never accumulated.
    pub fn instant(&self, k: u64) -> f64 {
        k as f64 / self.f
    }

    /// The index of the last sample due at `t` [s] (an instant within 1e-9 periods counts as
    /// reached: communication points carry rounding), or None before sample 0.
    pub fn last_due(&self, t: f64) -> Option<u64> {
        let n = (t * self.f + 1e-9).floor();
        (n >= 0.0).then_some(n as u64)
    }

    /// The angle the encoder reports for `theta` [rad]: rounded down to 2 pi / 2^bits.
    pub fn encoder(&self, theta: f64) -> f64 {
        if self.encoder_bits == 0 {
            return theta;
        }
        let step = 2.0 * PI / (self.encoder_bits as f64).exp2();
        (theta / step).floor() * step
    }
}

/// The sampled drive's discrete state: what it remembers from one sample to the next.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Digital {
    /// Index of the next sample to run (its instant k / f_sample).
    pub k: u64,
    /// Integrators z_d, z_q [V] and z_w [A].
    pub z: [f64; 3],
    /// The speed loop's q-current reference [A] and the position loop's speed reference
    /// [rad/s], held between their runs.
    pub i_q_ref: f64,
    pub omega_ref: f64,
    /// The encoder angle at the last speed-loop run [rad] (the speed from an encoder).
    pub theta_prev: f64,
    /// The speed the encoder gave at the last speed-loop run [rad/s].
    pub omega: f64,
    /// Commands computed and not yet applied [V], oldest first (`delay` of them in use).
    pub pending: [[f64; 3]; MAX_DELAY],
    /// The phase voltages the inverter holds [V].
    pub applied: [f64; 3],
}

/// Room in the delay line ([`super::params::MAX_SAMPLE_DELAY`]).
pub const MAX_DELAY: usize = super::params::MAX_SAMPLE_DELAY as usize;

impl Digital {
    /// Every value but `k` as f64s (the FMU state).
    pub fn values(&self) -> [f64; 22] {
        let mut v = [0.0; 22];
        v[..3].copy_from_slice(&self.z);
        v[3] = self.i_q_ref;
        v[4] = self.omega_ref;
        v[5] = self.theta_prev;
        for (j, p) in self.pending.iter().enumerate() {
            v[6 + 3 * j..9 + 3 * j].copy_from_slice(p);
        }
        v[18..21].copy_from_slice(&self.applied);
        v[21] = self.omega;
        v
    }

    /// The state [`Digital::values`] gave, with the sample index `k`.
    pub fn from_values(v: &[f64; 22], k: u64) -> Digital {
        let mut d = Digital {
            k,
            z: [v[0], v[1], v[2]],
            i_q_ref: v[3],
            omega_ref: v[4],
            theta_prev: v[5],
            omega: v[21],
            ..Digital::default()
        };
        for (j, p) in d.pending.iter_mut().enumerate() {
            p.copy_from_slice(&v[6 + 3 * j..9 + 3 * j]);
        }
        d.applied.copy_from_slice(&v[18..21]);
        d
    }
}

/// What the drive reads at a sample: the measured phase currents [A], the true rotor angle
/// [rad] and speed [rad/s] (the encoder model applies [`Sampling::encoder`]).
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub i: [f64; 3],
    pub theta: f64,
    pub omega: f64,
}

/// One run of the sampled drive at sample `d.k`: the loops due at it, the new command into the
/// delay line, the held voltage advanced; `d.k` moves to the next sample.
///
/// The discrete equivalents: each PI is the continuous one with its integral by backward
/// Euler, z_k = z_(k-1) + T K_i e_k (u_k = K_p e_k + z_k: the present error enters at once, no
/// added delay), and the anti-windup back-calculation as the same Euler step of the continuous
/// law, z_k += T w (u_sat - u_free). The gains are the continuous tuning rules' (mapped, not
/// retuned): the current PI's zero z = K_p / (K_p + T K_i) = 1 / (1 + T R / L_s) matches the
/// sampled winding's pole exp(-T R / L_s) to within (T R / L_s)^2 / 2, 5e-4 at 8 kHz. The speed
/// loop's period is `speed_divider` T. The voltage vector goes back to phase voltages at the
/// angle the rotor reaches in the middle of the period the command will be held in, theta_e +
/// w_e (delay + 1/2) T (the drives' usual delay compensation), so that the held voltage stays
/// in the rotor frame on average while the rotor turns.
pub fn sample(g: &Gains, s: &Sampling, d: &mut Digital, m: &Sample, r: &Reference<f64>) {
    let k = d.k;
    let t = s.period;
    let theta = s.encoder(m.theta);
    let speed_due = k.is_multiple_of(s.speed_divider);
    let position_due = k.is_multiple_of(s.position_divider);
    let t_speed = t * s.speed_divider as f64;
    // The speed: the ideal sensor's, or the encoder angle's change over the speed period (0 at
    // the first sample, which has no earlier angle).
    let omega = if s.encoder_bits == 0 {
        m.omega
    } else if speed_due {
        let w = if k == 0 {
            0.0
        } else {
            (theta - d.theta_prev) / t_speed
        };
        d.theta_prev = theta;
        d.omega = w;
        w
    } else {
        // Between speed-loop runs the decoupling uses the last speed measured.
        d.omega
    };
    match g.control {
        ServoControl::Current => d.i_q_ref = with_feed(r.i_q, r.i_q_ff).clamp(-g.i_max, g.i_max),
        ServoControl::Speed | ServoControl::Position => {
            if g.control == ServoControl::Speed {
                d.omega_ref = r.omega;
            } else if position_due {
                d.omega_ref = (r.theta - theta) * g.kp_x + r.omega_ff * g.k_ff;
            }
            if speed_due {
                let e = d.omega_ref - omega;
                let z = d.z[2] + t_speed * g.ki_w * e;
                // The added current joins the speed loop's output within the limit, as in the
                // continuous servo.
                let free = with_feed(e * g.kp_w + z, r.i_q_ff);
                let limited = free.clamp(-g.i_max, g.i_max);
                d.z[2] = z + t_speed * g.w_s * (limited - free);
                d.i_q_ref = limited;
            }
        }
    }
    let theta_e = theta * g.p;
    let (sin_k, cos_k) = super::pmsm::phase_sin_cos(theta_e);
    let (i_d, i_q) = park(&m.i, &sin_k, &cos_k);
    let w_e = omega * g.p;
    let (e_d, e_q) = (-i_d, d.i_q_ref - i_q);
    let z_d = d.z[0] + t * g.ki_c * e_d;
    let z_q = d.z[1] + t * g.ki_c * e_q;
    let free_d = e_d * g.kp_c + z_d - w_e * i_q * g.l_s;
    let free_q = e_q * g.kp_c + z_q + w_e * (i_d * g.l_s + g.psi_f);
    let norm2 = free_d * free_d + free_q * free_q;
    let (u_d, u_q) = if norm2 > g.u_max * g.u_max {
        let scale = g.u_max / norm2.sqrt();
        (free_d * scale, free_q * scale)
    } else {
        (free_d, free_q)
    };
    d.z[0] = z_d + t * g.w_c * (u_d - free_d);
    d.z[1] = z_q + t * g.w_c * (u_q - free_q);
    let lead = w_e * (s.delay as f64 + 0.5) * t;
    let (sin_a, cos_a) = super::pmsm::phase_sin_cos(theta_e + lead);
    let command = inverse_park(u_d, u_q, &sin_a, &cos_a);
    if s.delay == 0 {
        d.applied = command;
    } else {
        d.applied = d.pending[0];
        d.pending.copy_within(1..s.delay, 0);
        d.pending[s.delay - 1] = command;
    }
    d.k = k + 1;
}
