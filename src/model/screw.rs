//! Rotor, ball screw and slider: the drive train's mechanics (the study's eqs. 13–14, with
//! theta'' in place of S'' in eq. 13 and the arm's inertia put into eq. 14).
//!
//! The screw is a torsional spring K_b between the rotor angle theta and the nut's angle
//! 2 pi S / l. The state keeps its twist delta = theta - 2 pi S / l rather than theta itself:
//! delta is a few 1e-4 rad while theta grows to tens of radians, so error control on theta
//! would leave the spring force (the difference of two large angles) almost uncontrolled.

/// Torque of the screw spring on the rotor, K_b delta [N m] (it resists the twist).
pub fn spring_torque(k: f64, twist: f64) -> f64 {
    k * twist
}

/// Axial force of the screw on the nut, (2 pi / l) K_b delta [N], from the screw ratio
/// `ratio` = 2 pi / l [rad/m].
pub fn nut_force(ratio: f64, k: f64, twist: f64) -> f64 {
    ratio * k * twist
}

/// Rotor angular acceleration [rad/s^2]: (J_m + J_b) theta'' = T_e - R_b theta' - K_b delta.
pub fn rotor_acceleration(
    j_total: f64,
    torque_e: f64,
    r_b: f64,
    omega: f64,
    k: f64,
    twist: f64,
) -> f64 {
    (torque_e - r_b * omega - spring_torque(k, twist)) / j_total
}

/// Rate of the twist [rad/s]: delta' = theta' - (2 pi / l) S'.
pub fn twist_rate(omega: f64, ratio: f64, v: f64) -> f64 {
    omega - ratio * v
}

/// Elastic energy of the screw 0.5 K_b delta^2 [J].
pub fn elastic_energy(k: f64, twist: f64) -> f64 {
    0.5 * k * twist * twist
}
