//! The arm on a turning base and the slider and frame that carry it (physics.md, "The
//! rotation axis"): the equations of physics.md's T and V that RPRobot, RPAxes and the lone arm
//! share, and the integrator's state order of the robot.
//!
//! - the arm: q'' + C q' + [K + w^2 (G - I) - a_y H] q = -Gamma a_x + Lambda alpha, with the base
//!   accelerations in the frame a_x = r'' - w^2 r and a_y = r alpha + 2 r' w ([`ArmTerms`]);
//! - the arm's reaction on its root (force along x and along y, moment about the vertical
//!   through the root) is affine in (a_x, a_y, alpha):
//!   [F_x, F_y, M] = W - (A_res + A_q) [a_x, a_y, alpha], where W and the symmetric A_q depend on
//!   q, q' and w only ([`Wrench`]) and A_res is constant ([`Share`]: the residual mass
//!   m_a - Gamma.Gamma along x, the whole m_a along y, the residual first moment
//!   m_a L / 2 - Gamma.Lambda and second moment m_a L^2 / 3 - Lambda.Lambda);
//! - the slider, m_s a_x = F_r + F_x, and the frame, J0 alpha + m_s r a_y = Q_phi + M + r F_y
//!   (virtual work of the root reaction: the root moves by dr along x and by r dphi along y),
//!   give with the reaction a symmetric 2 x 2 system in (r'', alpha) ([`accelerations`]).
//!
//! That 2 x 2 system is the Schur complement of the (phi, r, q) mass matrix with q'' eliminated,
//! so the same function serves RPRobot (W and A_q from its own modal states) and RPAxes (W and
//! A_q from FlexibleArm's outputs, A_res from parameters): the split has no algebraic loop (the
//! drive's accelerations depend directly on the arm's outputs, which depend on the arm's states
//! and on the frame rate w, a state of the drive) and the equations of the whole. The energy
//! test (tests/robot.rs: losses and supplies off, magnetic + T + V constant) proves the terms.

// Index loops over several arrays at once read like the equations.
#![allow(clippy::needless_range_loop)]

use super::params::{Params, SupplyMode, MAX_MODES};
use super::scalar::Scalar;
use super::state::{ix, NX};

/// The arm's reaction on its root that does not multiply a base acceleration, and the
/// state-dependent inertia A_q that does (what FlexibleArm outputs for RPAxes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench<T> {
    /// Force along x, the bending direction [N] (`arm.F_base`):
    /// Gamma.(C q' + K q) + w^2 Gamma.G q - 2 w q.H q'.
    pub f_x: T,
    /// Force along y, the arm's axis [N] (`arm.F_axial`):
    /// w^2 m_a L / 2 + q'.H q' + (H q).g - 2 w Gamma.q' - w^2 q.H q / 2.
    pub f_y: T,
    /// Moment about the vertical through the root [N m] (`arm.M_base`):
    /// Lambda.g - 2 w q.(I - G) q'.
    pub m: T,
    /// A_q: [xy, yy, x-alpha, y-alpha, alpha-alpha] = [Gamma.H q [kg], -|H q|^2 [kg],
    /// q.H q / 2 [kg m], Gamma.q - Lambda.H q [kg m], q.(I - G) q [kg m^2]].
    pub inertia: [T; 5],
}

/// The constant part A_res of the arm's inertia as the drive carries it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Share {
    /// Mass moving with the root along x beyond the modes, m_a - Gamma.Gamma [kg].
    pub m_x: f64,
    /// Mass moving with the root along y, m_a [kg].
    pub m_y: f64,
    /// First moment about the root along y beyond the modes, m_a L / 2 - Gamma.Lambda [kg m].
    pub s: f64,
    /// Second moment about the root beyond the modes, m_a L^2 / 3 - Lambda.Lambda [kg m^2].
    pub j: f64,
}

/// The arm's modal data a turning base needs (a view of [`super::arm::Modal`]).
pub struct ArmData<'a> {
    pub n: usize,
    pub omega: &'a [f64; MAX_MODES],
    pub zeta: f64,
    pub gamma: &'a [f64; MAX_MODES],
    pub lambda: &'a [f64; MAX_MODES],
    pub g: &'a [[f64; MAX_MODES]; MAX_MODES],
    pub h: &'a [[f64; MAX_MODES]; MAX_MODES],
    /// m_a L / 2 + M_t L [kg m] (the arm with its tip mass).
    pub first_moment: f64,
    /// phi_i(L) [1/sqrt(kg)], P_ij = int phi_i' phi_j' [1/(kg m)] and the length L [m]: where a
    /// tip force acts (at (w_tip, L - q.P q / 2) from the root, in the frame).
    pub phi_tip: &'a [f64; MAX_MODES],
    pub p: &'a [[f64; MAX_MODES]; MAX_MODES],
    pub length: f64,
}

/// What the arm's equation and reaction need at one instant.
#[derive(Clone, Copy, Debug)]
pub struct ArmTerms<T> {
    /// H q [sqrt(kg)].
    pub hq: [T; MAX_MODES],
    /// The modal accelerations without base acceleration, g = -C q' - K q - w^2 (G - I) q.
    pub g: [T; MAX_MODES],
    /// The reaction on the root.
    pub wrench: Wrench<T>,
}

impl<T: Scalar> ArmTerms<T> {
    /// The terms at modal coordinates `q`, velocities `qd`, frame rate `w` [rad/s] and the force
    /// `f_tip` [N] at the tip along the bending direction x.
    ///
    /// The tip force's virtual work F_tip (dr + phi(L).dq) - F_tip y_tip dphi (y_tip =
    /// L - q.P q / 2 the tip's distance along the arm) adds phi_i(L) F_tip to each modal
    /// equation, which enters the reaction wherever g does, and F_tip along x and -y_tip F_tip
    /// about the vertical to the root's reaction: the force acting on the frame through the
    /// arm. A zero force (derivative included) leaves every term as it was, to the bit.
    #[inline(always)]
    pub fn new(
        a: &ArmData,
        q: &[T; MAX_MODES],
        qd: &[T; MAX_MODES],
        w: T,
        f_tip: T,
    ) -> ArmTerms<T> {
        let zero = T::cst(0.0);
        let n = a.n;
        let mut hq = [zero; MAX_MODES];
        let mut hqd = [zero; MAX_MODES];
        let mut gq = [zero; MAX_MODES];
        for i in 0..n {
            for j in 0..n {
                hq[i] += q[j] * a.h[i][j];
                hqd[i] += qd[j] * a.h[i][j];
                gq[i] += q[j] * a.g[i][j];
            }
        }
        let w2 = w * w;
        let mut g = [zero; MAX_MODES];
        let mut s = [zero; 15];
        let [gamma_g, lambda_g, hq_g, q_hqd, qd_hqd, q_gqd, q_qd, gamma_q, gamma_qd, q_hq, hq_hq, gamma_hq, lambda_hq, q_q, q_gq] =
            &mut s;
        let tip = !f_tip.is_zero();
        for i in 0..n {
            let wi = a.omega[i];
            g[i] = qd[i] * (-2.0 * a.zeta * wi) - q[i] * wi * wi - w2 * (gq[i] - q[i]);
            if tip {
                g[i] += f_tip * a.phi_tip[i];
            }
            *gamma_g += g[i] * a.gamma[i];
            *lambda_g += g[i] * a.lambda[i];
            *hq_g += hq[i] * g[i];
            *q_hqd += hq[i] * qd[i];
            *qd_hqd += hqd[i] * qd[i];
            *q_gqd += gq[i] * qd[i];
            *q_qd += q[i] * qd[i];
            *gamma_q += q[i] * a.gamma[i];
            *gamma_qd += qd[i] * a.gamma[i];
            *q_hq += hq[i] * q[i];
            *hq_hq += hq[i] * hq[i];
            *gamma_hq += hq[i] * a.gamma[i];
            *lambda_hq += hq[i] * a.lambda[i];
            *q_q += q[i] * q[i];
            *q_gq += gq[i] * q[i];
        }
        let [gamma_g, lambda_g, hq_g, q_hqd, qd_hqd, q_gqd, q_qd, gamma_q, gamma_qd, q_hq, hq_hq, gamma_hq, lambda_hq, q_q, q_gq] =
            s;
        let mut wrench = Wrench {
            f_x: w2 * gamma_q - gamma_g - w * q_hqd * 2.0,
            f_y: w2 * a.first_moment + qd_hqd + hq_g - w * gamma_qd * 2.0 - w2 * q_hq * 0.5,
            m: lambda_g - w * (q_qd - q_gqd) * 2.0,
            inertia: [
                gamma_hq,
                -hq_hq,
                q_hq * 0.5,
                gamma_q - lambda_hq,
                q_q - q_gq,
            ],
        };
        if tip {
            wrench.f_x += f_tip;
            wrench.m += -(f_tip * tip_distance(a, q));
        }
        ArmTerms { hq, g, wrench }
    }

    /// q'' under the base accelerations `a_x`, `a_y` [m/s^2] and `alpha` [rad/s^2]:
    /// g + Lambda alpha + a_y H q - Gamma a_x.
    #[inline(always)]
    pub fn modal_accelerations(&self, a: &ArmData, a_x: T, a_y: T, alpha: T) -> [T; MAX_MODES] {
        let mut qdd = [T::cst(0.0); MAX_MODES];
        for i in 0..a.n {
            qdd[i] = self.g[i] + alpha * a.lambda[i] + a_y * self.hq[i] - a_x * a.gamma[i];
        }
        qdd
    }
}

/// The tip's distance from the root along the arm, L - q.P q / 2 [m] (its axial shortening).
#[inline(always)]
pub fn tip_distance<T: Scalar>(a: &ArmData, q: &[T; MAX_MODES]) -> T {
    let mut s = T::cst(0.0);
    for i in 0..a.n {
        for j in 0..a.n {
            s += q[i] * q[j] * a.p[i][j];
        }
    }
    T::cst(a.length) - s * 0.5
}

/// The tip's acceleration along the bending direction x of the frame [m/s^2], what an
/// accelerometer there measures: the x component of its acceleration in the ground frame,
/// a_x + phi(L).q'' - w^2 w_tip - alpha y_tip + 2 w q.P q' (the point at (r + w_tip, y_tip) in a
/// frame turning at w; y_tip = L - q.P q / 2). On a base that does not turn, a_x + phi(L).q''.
#[inline(always)]
pub fn tip_acceleration<T: Scalar>(
    a: &ArmData,
    q: &[T; MAX_MODES],
    qd: &[T; MAX_MODES],
    qdd: &[T; MAX_MODES],
    a_x: T,
    w: T,
    alpha: T,
) -> T {
    let mut acc = a_x;
    for i in 0..a.n {
        acc += qdd[i] * a.phi_tip[i];
    }
    if w.is_zero() && alpha.is_zero() {
        return acc;
    }
    let mut w_tip = T::cst(0.0);
    let mut q_pqd = T::cst(0.0);
    for i in 0..a.n {
        w_tip += q[i] * a.phi_tip[i];
        for j in 0..a.n {
            q_pqd += q[i] * qd[j] * a.p[i][j];
        }
    }
    acc - w * w * w_tip - alpha * tip_distance(a, q) + w * q_pqd * 2.0
}

/// The drive's side of the slider and frame equations at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Base<T> {
    /// Slider radius r = r0 + S [m] and speed r' [m/s].
    pub r: T,
    pub rd: T,
    /// Frame rate w [rad/s].
    pub w: T,
    /// Force on the slider along the screw: screw, friction and external force [N].
    pub f_r: T,
    /// Torque on the frame: motor 1 through the reducer, viscous losses [N m].
    pub q_phi: T,
}

/// Which axes move freely (the others are kinematic: the ideal supply holds their speed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Free {
    pub translation: bool,
    pub rotation: bool,
}

/// The symmetric 2 x 2 system of the slider and the frame, M [r'', alpha] = [rhs1, rhs2].
#[derive(Clone, Copy)]
struct System2<T> {
    mx: f64,
    m12: T,
    m22: T,
    rhs1: T,
    rhs2: T,
}

#[inline(always)]
fn system2<T: Scalar>(
    m_s: f64,
    j0: f64,
    share: &Share,
    wrench: &Wrench<T>,
    b: &Base<T>,
) -> System2<T> {
    let [i_xy, i_yy, i_xa, i_ya, i_aa] = wrench.inertia;
    let mx = m_s + share.m_x;
    let my = i_yy + T::cst(m_s + share.m_y);
    let m12 = b.r * i_xy + i_xa - T::cst(share.s);
    let m22 = b.r * b.r * my + b.r * i_ya * 2.0 + i_aa + T::cst(j0 + share.j);
    let w2 = b.w * b.w;
    let coriolis = b.rd * b.w * 2.0;
    let rhs1 = b.f_r + wrench.f_x + w2 * b.r * mx - coriolis * i_xy;
    let rhs2 =
        b.q_phi + wrench.m + b.r * wrench.f_y + m12 * w2 * b.r - (b.r * my + i_ya) * coriolis;
    System2 {
        mx,
        m12,
        m22,
        rhs1,
        rhs2,
    }
}

/// (r'', alpha) [m/s^2, rad/s^2] from the symmetric 2 x 2 system of the slider and the frame,
/// with the slider mass `m_s` [kg], the frame's own inertia `j0` = J_f + n_g^2 J_m1 [kg m^2],
/// the arm's constant share and its reaction `wrench`. An axis that is not free (kinematic, or
/// held by friction) has zero acceleration; the other then solves its own row.
#[inline(always)]
pub fn accelerations<T: Scalar>(
    m_s: f64,
    j0: f64,
    share: &Share,
    wrench: &Wrench<T>,
    b: &Base<T>,
    free: Free,
) -> (T, T) {
    solve(&system2(m_s, j0, share, wrench, b), free)
}

#[inline(always)]
fn solve<T: Scalar>(s: &System2<T>, free: Free) -> (T, T) {
    let zero = T::cst(0.0);
    let System2 {
        mx,
        m12,
        m22,
        rhs1,
        rhs2,
    } = *s;
    match (free.translation, free.rotation) {
        (true, true) => {
            let inv = T::cst(1.0) / (m22 * mx - m12 * m12);
            (
                (rhs1 * m22 - m12 * rhs2) * inv,
                (rhs2 * mx - m12 * rhs1) * inv,
            )
        }
        (true, false) => (rhs1 * (1.0 / mx), zero),
        (false, true) => (zero, rhs2 / m22),
        (false, false) => (zero, zero),
    }
}

/// [`accelerations`] and the generalized forces the rest of the system puts on the axes that
/// are not free [N, N m]: what the friction of a held axis must hold (F_a, T_a of physics.md),
/// the residual of its row at the accelerations found; zero for a free axis.
#[inline(always)]
pub fn accelerations_and_held<T: Scalar>(
    m_s: f64,
    j0: f64,
    share: &Share,
    wrench: &Wrench<T>,
    b: &Base<T>,
    free: Free,
) -> ((T, T), (T, T)) {
    let s = system2(m_s, j0, share, wrench, b);
    let (rdd, alpha) = solve(&s, free);
    let zero = T::cst(0.0);
    let f_a = if free.translation {
        zero
    } else {
        s.rhs1 - s.m12 * alpha
    };
    let t_a = if free.rotation {
        zero
    } else {
        s.rhs2 - s.m12 * rdd
    };
    ((rdd, alpha), (f_a, t_a))
}

/// The velocity jumps [m/s, rad/s] of (r', w) when the kinematic axes step by `dv` (their
/// part of it) and the free ones follow (the ideal start): no impulsive force acts on a free
/// coordinate, so S_FF dv_F = -S_FK dv_K with the 2 x 2 matrix of [`accelerations`] at radius
/// `r` and the arm's state-dependent inertia `inertia`. The modes then jump by
/// dq' = (Lambda + r H q) dw - Gamma dr'.
pub fn velocity_steps(
    m_s: f64,
    j0: f64,
    share: &Share,
    inertia: &[f64; 5],
    r: f64,
    free: Free,
    dv: (f64, f64),
) -> (f64, f64) {
    let [i_xy, i_yy, i_xa, i_ya, i_aa] = *inertia;
    let m11 = m_s + share.m_x;
    let m12 = r * i_xy + i_xa - share.s;
    let m22 = r * r * (i_yy + m_s + share.m_y) + 2.0 * r * i_ya + i_aa + j0 + share.j;
    match (free.translation, free.rotation) {
        (false, false) | (true, true) => dv,
        (true, false) => (-m12 * dv.1 / m11, dv.1),
        (false, true) => (dv.0, -m12 * dv.0 / m22),
    }
}

/// The integrator's state order for RPRobot and RPAxes: the states in use first, contiguous,
/// whichever axes have servos and however many modes the arm keeps (the translational models
/// keep their own fixed order, [`super::system`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Packed index of each public index.
    pub at: [usize; NX],
    /// Public index of each packed index.
    pub public: [usize; NX],
    /// The number of states in use (packed 0..active).
    pub active: usize,
}

impl Layout {
    /// The layout of the states `used` (public indices, in the order they are packed).
    pub fn new(used: &[usize]) -> Layout {
        let mut public = [0; NX];
        let mut taken = [false; NX];
        for (k, &i) in used.iter().enumerate() {
            public[k] = i;
            taken[i] = true;
        }
        let mut k = used.len();
        for (i, t) in taken.iter().enumerate() {
            if !t {
                public[k] = i;
                k += 1;
            }
        }
        let mut at = [0; NX];
        for (k, &i) in public.iter().enumerate() {
            at[i] = k;
        }
        Layout {
            at,
            public,
            active: used.len(),
        }
    }

    /// `x` (public order) in this order.
    pub fn pack(&self, x: &[f64; NX]) -> [f64; NX] {
        let mut p = [0.0; NX];
        for (i, v) in x.iter().enumerate() {
            p[self.at[i]] = *v;
        }
        p
    }
}

/// The identity map: the public order.
pub const PUBLIC: [usize; NX] = {
    let mut p = [0; NX];
    let mut i = 0;
    while i < NX {
        p[i] = i;
        i += 1;
    }
    p
};

/// The states of the rotation axis in the public order.
pub const ROTATION_STATES: [usize; 7] = [
    ix::ROT_I_A,
    ix::ROT_I_B,
    ix::PHI,
    ix::FRAME_W,
    ix::ROT_Z_D,
    ix::ROT_Z_Q,
    ix::ROT_Z_W,
];

/// The public indices of the states the robot (`arm`: RPRobot, else RPAxes) integrates with
/// `params`, in the integrator's order: each axis's servo integrators only in supply mode
/// servo.
pub fn used_states(params: &Params, arm: bool) -> Vec<usize> {
    let mut used = Vec::with_capacity(NX);
    if params.supply.mode == SupplyMode::Servo {
        used.extend([ix::Z_D, ix::Z_Q, ix::Z_W]);
    }
    used.extend([ix::I_A, ix::I_B, ix::TWIST, ix::OMEGA, ix::X, ix::V]);
    used.extend([ix::ROT_I_A, ix::ROT_I_B, ix::PHI, ix::FRAME_W]);
    if params.rot.supply.mode == SupplyMode::Servo {
        used.extend([ix::ROT_Z_D, ix::ROT_Z_Q, ix::ROT_Z_W]);
    }
    if arm {
        let n = params.arm.n_modes.clamp(1, MAX_MODES);
        for i in 0..n {
            used.extend([ix::Q + i, ix::QD + i]);
        }
    }
    used
}
