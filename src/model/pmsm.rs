//! Permanent-magnet synchronous motor in phase variables (the study's Lagrange–Maxwell form,
//! eqs. 9–12, with the pole-pair factor put back).
//!
//! Phase k (offsets 0, 2 pi/3, -2 pi/3) carries flux L i_k + M sum_{j != k} i_j
//! plus psi_f cos(theta_e - phi_k). With a star connection and an isolated neutral the
//! currents sum to zero, so each phase reduces to u_k - u_N = R i_k + (L - M) di_k/dt + e_k,
//! and only two currents are independent.

use std::f64::consts::FRAC_PI_3;

const SIN_2PI_3: f64 = 0.866_025_403_784_438_6;

/// sin(a - phi_k) and cos(a - phi_k) for the three phase offsets phi_k = 0, 2 pi/3, -2 pi/3,
/// from one sin/cos evaluation.
pub fn phase_sin_cos(a: f64) -> ([f64; 3], [f64; 3]) {
    let (s, c) = a.sin_cos();
    let half_c = -0.5 * c;
    let half_s = -0.5 * s;
    // sin(a -+ 2pi/3) = -s/2 -+ c sqrt3/2, cos(a -+ 2pi/3) = -c/2 +- s sqrt3/2
    (
        [s, half_s - SIN_2PI_3 * c, half_s + SIN_2PI_3 * c],
        [c, half_c + SIN_2PI_3 * s, half_c - SIN_2PI_3 * s],
    )
}

/// Phase offsets phi_k [rad].
pub const PHASE_OFFSETS: [f64; 3] = [0.0, 2.0 * FRAC_PI_3, -2.0 * FRAC_PI_3];

/// Back EMF e_k = -p w psi_f sin(theta_e - phi_k) [V] from the rotor speed `omega` [rad/s] and
/// `sin_k` = sin(theta_e - phi_k).
pub fn back_emf(p: f64, psi_f: f64, omega: f64, sin_k: &[f64; 3]) -> [f64; 3] {
    let k = -p * omega * psi_f;
    [k * sin_k[0], k * sin_k[1], k * sin_k[2]]
}

/// Electromagnetic torque, the derivative of the co-energy with respect to the rotor angle,
/// T_e = -p psi_f sum_k i_k sin(theta_e - phi_k) [N m] (= 1.5 p psi_f i_q).
pub fn torque(p: f64, psi_f: f64, i: &[f64; 3], sin_k: &[f64; 3]) -> f64 {
    -p * psi_f * (i[0] * sin_k[0] + i[1] * sin_k[1] + i[2] * sin_k[2])
}

/// Derivatives of the phase currents [A/s] of a star winding with isolated neutral:
/// di_k/dt = (u_k - u_N - R i_k - e_k) / L_s, with u_N = (sum u_k - sum e_k) / 3 making the
/// currents' sum stay zero.
pub fn current_derivatives(u: &[f64; 3], i: &[f64; 3], e: &[f64; 3], r: f64, l_s: f64) -> [f64; 3] {
    let u_n = (u[0] + u[1] + u[2] - e[0] - e[1] - e[2]) / 3.0;
    let inv = 1.0 / l_s;
    [
        (u[0] - u_n - r * i[0] - e[0]) * inv,
        (u[1] - u_n - r * i[1] - e[1]) * inv,
        (u[2] - u_n - r * i[2] - e[2]) * inv,
    ]
}

/// Magnetic energy 0.5 (L - M) sum i_k^2 [J] (the magnets' own energy is constant).
pub fn magnetic_energy(l_s: f64, i: &[f64; 3]) -> f64 {
    0.5 * l_s * (i[0] * i[0] + i[1] * i[1] + i[2] * i[2])
}
