//! Rotor, ball screw and slider: the drive train's mechanics (the study's eqs. 13–14, with
//! theta'' in place of S'' in eq. 13 and the arm's inertia put into eq. 14).
//!
//! The screw is a torsional spring K_b between the rotor angle theta and the nut's angle
//! 2 pi S / l. The state keeps its twist delta = theta - 2 pi S / l rather than theta itself:
//! delta is a few 1e-4 rad while theta grows to tens of radians, so error control on theta
//! would leave the spring force (the difference of two large angles) almost uncontrolled.

use super::scalar::Scalar;

/// Torque of the screw spring on the rotor, K_b delta [N m] (it resists the twist).
pub fn spring_torque<T: Scalar>(k: f64, twist: T) -> T {
    twist * k
}

/// Axial force of the screw on the nut, (2 pi / l) K_b delta [N], from the screw ratio
/// `ratio` = 2 pi / l [rad/m].
pub fn nut_force<T: Scalar>(ratio: f64, k: f64, twist: T) -> T {
    twist * (ratio * k)
}

/// Rotor angular acceleration [rad/s^2]: (J_m + J_b) theta'' = T_e - R_b theta' - K_b delta.
pub fn rotor_acceleration<T: Scalar>(
    j_total: f64,
    torque_e: T,
    r_b: f64,
    omega: T,
    k: f64,
    twist: T,
) -> T {
    (torque_e - omega * r_b - spring_torque(k, twist)) * (1.0 / j_total)
}

/// Rate of the twist [rad/s]: delta' = theta' - (2 pi / l) S'.
pub fn twist_rate<T: Scalar>(omega: T, ratio: f64, v: T) -> T {
    omega - v * ratio
}

/// Elastic energy of the screw 0.5 K_b delta^2 [J].
pub fn elastic_energy(k: f64, twist: f64) -> f64 {
    0.5 * k * twist * twist
}
