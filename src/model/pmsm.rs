//! Permanent-magnet synchronous motor in phase variables (the study's Lagrange–Maxwell form,
//! eqs. 9–12, with the pole-pair factor put back).
//!
//! Phase k (offsets 0, 2 pi/3, -2 pi/3) carries flux L i_k + M sum_{j != k} i_j
//! plus psi_f cos(theta_e - phi_k). With a star connection and an isolated neutral the
//! currents sum to zero, so each phase reduces to u_k - u_N = R i_k + (L - M) di_k/dt + e_k,
//! and only two currents are independent.

use super::scalar::Scalar;
use std::f64::consts::FRAC_PI_3;

const SIN_2PI_3: f64 = 0.866_025_403_784_438_6;

/// sin(a - phi_k) and cos(a - phi_k) for the three phase offsets phi_k = 0, 2 pi/3, -2 pi/3,
/// from one sin/cos evaluation.
pub fn phase_sin_cos<T: Scalar>(a: T) -> ([T; 3], [T; 3]) {
    let (s, c) = a.sin_cos();
    let half_c = c * -0.5;
    let half_s = s * -0.5;
    // sin(a -+ 2pi/3) = -s/2 -+ c sqrt3/2, cos(a -+ 2pi/3) = -c/2 +- s sqrt3/2
    (
        [s, half_s - c * SIN_2PI_3, half_s + c * SIN_2PI_3],
        [c, half_c + s * SIN_2PI_3, half_c - s * SIN_2PI_3],
    )
}

/// Phase offsets phi_k [rad].
pub const PHASE_OFFSETS: [f64; 3] = [0.0, 2.0 * FRAC_PI_3, -2.0 * FRAC_PI_3];

/// Back EMF e_k = -p w psi_f sin(theta_e - phi_k) [V] from the rotor speed `omega` [rad/s] and
/// `sin_k` = sin(theta_e - phi_k).
pub fn back_emf<T: Scalar>(p: f64, psi_f: f64, omega: T, sin_k: &[T; 3]) -> [T; 3] {
    let k = omega * (-p * psi_f);
    [k * sin_k[0], k * sin_k[1], k * sin_k[2]]
}

/// Electromagnetic torque, the derivative of the co-energy with respect to the rotor angle,
/// T_e = -p psi_f sum_k i_k sin(theta_e - phi_k) [N m] (= 1.5 p psi_f i_q).
pub fn torque<T: Scalar>(p: f64, psi_f: f64, i: &[T; 3], sin_k: &[T; 3]) -> T {
    (i[0] * sin_k[0] + i[1] * sin_k[1] + i[2] * sin_k[2]) * (-p * psi_f)
}

/// Derivatives of the phase currents [A/s] of a star winding with isolated neutral:
/// di_k/dt = (u_k - u_N - R i_k - e_k) / L_s, with u_N = (sum u_k - sum e_k) / 3 making the
/// currents' sum stay zero.
pub fn current_derivatives<T: Scalar>(
    u: &[T; 3],
    i: &[T; 3],
    e: &[T; 3],
    r: f64,
    l_s: f64,
) -> [T; 3] {
    let u_n = (u[0] + u[1] + u[2] - e[0] - e[1] - e[2]) * (1.0 / 3.0);
    let inv = 1.0 / l_s;
    [
        (u[0] - u_n - i[0] * r - e[0]) * inv,
        (u[1] - u_n - i[1] * r - e[1]) * inv,
        (u[2] - u_n - i[2] * r - e[2]) * inv,
    ]
}

/// Magnetic energy 0.5 (L - M) sum i_k^2 [J] (the magnets' own energy is constant).
pub fn magnetic_energy(l_s: f64, i: &[f64; 3]) -> f64 {
    0.5 * l_s * (i[0] * i[0] + i[1] * i[1] + i[2] * i[2])
}
