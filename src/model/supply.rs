//! Stator supply: the phase voltages u_k = U cos(phase - phi_k) of each supply mode.

use super::params::{Supply, SupplyMode};
use super::pmsm::phase_sin_cos;
use super::scalar::Scalar;
use std::f64::consts::PI;

/// Electrical frequency [Hz] of the supply at time `t` [s].
pub fn frequency(s: &Supply, t: f64) -> f64 {
    match s.mode {
        SupplyMode::Ramp if t < s.t_ramp => s.f * (t / s.t_ramp).max(0.0),
        _ => s.f,
    }
}

/// Supply phase [rad] at `t` [s] before any offset: the integral of 2 pi f over time.
pub fn phase(s: &Supply, t: f64) -> f64 {
    match s.mode {
        SupplyMode::Ramp if t < s.t_ramp => PI * s.f * t.max(0.0).powi(2) / s.t_ramp,
        SupplyMode::Ramp => 2.0 * PI * s.f * (t - 0.5 * s.t_ramp),
        _ => 2.0 * PI * s.f * t,
    }
}

/// Phase voltages [V] at `t` [s]: the V/f rule U = k_u psi_f 2 pi f(t) for the direct and ramp
/// modes, `external` in the external mode, zero in the ideal mode (the motor is bypassed) and
/// in the servo mode, whose voltages the controller sets (`servo::control`).
/// `phase_offset` [rad] keeps the phase continuous after `f` was retuned.
pub fn voltages<T: Scalar>(
    s: &Supply,
    psi_f: f64,
    t: f64,
    phase_offset: f64,
    external: &[T; 3],
) -> [T; 3] {
    match s.mode {
        SupplyMode::External => *external,
        SupplyMode::Ideal | SupplyMode::Servo => [T::cst(0.0); 3],
        SupplyMode::Direct | SupplyMode::Ramp => {
            let amplitude = s.k_u * psi_f * 2.0 * PI * frequency(s, t);
            let (_, cos_k) = phase_sin_cos(phase(s, t) + phase_offset);
            cos_k.map(|c| T::cst(amplitude * c))
        }
    }
}
