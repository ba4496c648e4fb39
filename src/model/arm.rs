//! The flexible arm: a clamped-free Euler–Bernoulli beam on the moving base, in modal
//! coordinates with mass-normalised shapes.
//!
//! Each retained mode obeys q_i'' + 2 zeta w_i q_i' + w_i^2 q_i = -Gamma_i S'' (S'' the base
//! acceleration); the tip deflection relative to the base is sum_i phi_i(L) q_i.
//!
//! On a turning base (physics.md, "The rotation axis") the arm also needs the first moments
//! Lambda_i = int rho A y phi_i dy and the foreshortening matrices
//! G_ij = int rho A (L^2 - y^2)/2 phi_i' phi_j' dy and H_ij = int rho A (L - y) phi_i' phi_j' dy
//! (centrifugal stiffening), and P_ij = int phi_i' phi_j' dy for the tip's axial shortening.
//! They are computed once per parameter set by Gauss-Legendre quadrature on sub-intervals,
//! accurate to rounding (the integrands are smooth; [`Modal::new`] uses 8 x 20 nodes, and
//! doubling them changes no entry by more than a few ulps, tests/physics.rs).
//!
//! A payload M_t at the tip (`arm.m_tip`, physics.md "Payload, sensors and a tip force") changes
//! the shear condition at the free end to EI phi'''(L) = -w^2 M_t phi(L): the roots of
//! 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) = 0 with mu = M_t / (rho A L), the same
//! shape function (phi''(L) = 0 fixes sigma as before), and every integral over the arm taken
//! against the measure rho A dy + M_t delta(y - L): the mass normalisation
//! int rho A phi_i phi_j + M_t phi_i(L) phi_j(L) = delta_ij, Gamma_i and Lambda_i with the tip's
//! M_t phi_i(L) and M_t L phi_i(L), and the foreshortening integrals with the tip's share of the
//! mass beyond each point: G_ij += M_t L P_ij, H_ij += M_t P_ij (the tip mass moves with the
//! tip's axial shortening). Without a tip mass every number is computed as before, bit for bit.

use super::params::{Arm, MAX_MODES};
use std::cell::RefCell;
use std::f64::consts::PI;

/// Modal data of the arm, computed from geometry and material.
#[derive(Clone, Debug, PartialEq)]
pub struct Modal {
    /// Retained modes.
    pub n: usize,
    /// Beam length [m].
    pub length: f64,
    /// Bending stiffness E I [N m^2].
    pub ei: f64,
    /// Mass per length rho A [kg/m].
    pub rho_a: f64,
    /// Arm mass rho A L [kg] (the beam alone; [`Modal::total_mass`] adds the tip mass).
    pub mass: f64,
    /// Point mass at the tip, the payload M_t [kg].
    pub m_tip: f64,
    /// Modal damping ratio [-].
    pub zeta: f64,
    /// Roots beta_i L of the frequency equation (cos x cosh x = -1 without a tip mass) [-]; 0
    /// beyond `n`.
    pub beta_l: [f64; MAX_MODES],
    /// Natural angular frequencies w_i [rad/s]; 0 beyond `n`.
    pub omega: [f64; MAX_MODES],
    /// Modal participation Gamma_i = integral rho A phi_i dx [sqrt(kg)]; 0 beyond `n`.
    pub gamma: [f64; MAX_MODES],
    /// Tip value of the mass-normalised shape phi_i(L) [1/sqrt(kg)]; 0 beyond `n`.
    pub phi_tip: [f64; MAX_MODES],
    /// Curvature of the mass-normalised shape at the clamp phi_i''(0) [1/(sqrt(kg) m^2)]; 0
    /// beyond `n`. The surface strain at the root is (h / 2) sum_i phi_i''(0) q_i.
    pub curvature_root: [f64; MAX_MODES],
    /// First moment about the root Lambda_i = integral rho A y phi_i dy [sqrt(kg) m]; 0 beyond `n`.
    pub lambda: [f64; MAX_MODES],
    /// Centrifugal stiffening G_ij = integral rho A (L^2 - y^2)/2 phi_i' phi_j' dy [-].
    pub g: [[f64; MAX_MODES]; MAX_MODES],
    /// Axial-acceleration stiffening H_ij = integral rho A (L - y) phi_i' phi_j' dy [1/m].
    pub h: [[f64; MAX_MODES]; MAX_MODES],
    /// P_ij = integral phi_i' phi_j' dy [1/(kg m)]: the tip's axial shortening is -q.P q / 2.
    pub p: [[f64; MAX_MODES]; MAX_MODES],
    /// sigma_i of the shape cosh - cos - sigma (sinh - sin) [-].
    sigma: [f64; MAX_MODES],
    /// 1 - sigma_i, computed without cancellation [-].
    one_minus_sigma: [f64; MAX_MODES],
    /// The normalisation: the unnormalised shape divided by this is phi_i [sqrt(kg)];
    /// sqrt(rho A L) without a tip mass.
    norm: [f64; MAX_MODES],
}

/// Sub-intervals and Gauss-Legendre order of the quadrature of Lambda, G, H and P.
const QUAD_PIECES: usize = 8;
const QUAD_ORDER: usize = 20;

/// What [`Modal::integrate`] computes: Lambda, G, H and P.
type Quadrature = (
    [f64; MAX_MODES],
    [[f64; MAX_MODES]; MAX_MODES],
    [[f64; MAX_MODES]; MAX_MODES],
    [[f64; MAX_MODES]; MAX_MODES],
);

thread_local! {
    /// The last beam [`Modal::new`] integrated on this thread, and the result. Instantiation,
    /// reset and every deserialized FMU state build the modal model again, nearly always of the
    /// same beam, and the quadrature was most of that cost (85 % of the C-ABI workload that
    /// tests/valgrind.sh runs, by perf). The key holds every input of the quadrature bit for bit
    /// (the mode count, L, rho A and the mass; the roots and sigma follow from the mode number),
    /// so a hit returns exactly what the quadrature would. The key holds the tip mass and the
    /// roots too (with a tip mass the shapes depend on both).
    static LAST_QUADRATURE: RefCell<Option<([u64; 5 + MAX_MODES], Quadrature)>> =
        const { RefCell::new(None) };
}

/// Gauss-Legendre nodes on [-1, 1] and their weights, `order` (>= 1) of each: Newton's method
/// on the Legendre polynomial from the asymptotic guesses, to rounding.
pub fn gauss_legendre(order: usize) -> (Vec<f64>, Vec<f64>) {
    let n = order.max(1);
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for k in 0..n {
        let mut x = (PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // P_n(x) and P_n'(x) by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, x);
            for m in 2..=n {
                let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        nodes[k] = x;
        weights[k] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    (nodes, weights)
}

/// The i-th root (i = 1, 2, ...) of cos x cosh x = -1, i.e. of cos x + 1/cosh x = 0.
///
/// Exactly one root lies in ((i-1) pi, i pi); bisection finds it to the last bit, so the
/// result does not depend on a starting guess.
pub fn clamped_free_root(i: usize) -> f64 {
    let g = |x: f64| x.cos() + 1.0 / x.cosh();
    let (mut lo, mut hi) = ((i as f64 - 1.0) * PI, i as f64 * PI);
    let g_lo = g(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (g(mid) > 0.0) == (g_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The i-th root (i = 1, 2, ...) of the clamped-free beam's frequency equation with a tip mass
/// ratio `mu` = M_t / (rho A L) >= 0: 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) = 0,
/// divided by cosh x. Without a tip mass it is [`clamped_free_root`] exactly.
///
/// The divided function is positive at x = 0 and has the sign (-1)^k at x = k pi (k >= 1), so a
/// root lies in ((i-1) pi, i pi) for every mu; bisection finds it to the last bit.
pub fn tip_mass_root(i: usize, mu: f64) -> f64 {
    if mu == 0.0 {
        return clamped_free_root(i);
    }
    let g = |x: f64| 1.0 / x.cosh() + x.cos() + mu * x * (x.cos() * x.tanh() - x.sin());
    let (mut lo, mut hi) = ((i as f64 - 1.0) * PI, i as f64 * PI);
    let g_lo = g(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (g(mid) > 0.0) == (g_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

impl Modal {
    /// Modal analysis of the beam `arm` with `arm.n_modes` modes (clamped to 1..=MAX_MODES) and
    /// the tip mass `arm.m_tip`.
    pub fn new(arm: &Arm) -> Modal {
        let n = arm.n_modes.clamp(1, MAX_MODES);
        let area = arm.width * arm.thickness;
        let ei = arm.e * arm.width * arm.thickness.powi(3) / 12.0;
        let rho_a = arm.rho * area;
        let mass = rho_a * arm.length;
        let m_tip = arm.m_tip;
        let mu = m_tip / mass;
        let mut m = Modal {
            n,
            length: arm.length,
            ei,
            rho_a,
            mass,
            m_tip,
            zeta: arm.zeta,
            beta_l: [0.0; MAX_MODES],
            omega: [0.0; MAX_MODES],
            gamma: [0.0; MAX_MODES],
            phi_tip: [0.0; MAX_MODES],
            curvature_root: [0.0; MAX_MODES],
            lambda: [0.0; MAX_MODES],
            g: [[0.0; MAX_MODES]; MAX_MODES],
            h: [[0.0; MAX_MODES]; MAX_MODES],
            p: [[0.0; MAX_MODES]; MAX_MODES],
            sigma: [0.0; MAX_MODES],
            one_minus_sigma: [0.0; MAX_MODES],
            norm: [mass.sqrt(); MAX_MODES],
        };
        for i in 0..n {
            let bl = tip_mass_root(i + 1, mu);
            let beta = bl / arm.length;
            // sigma = (cosh + cos)/(sinh + sin); its value is within 1e-7 of 1 from the third mode on.
            let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
            m.beta_l[i] = bl;
            m.sigma[i] = sigma;
            // sinh - cosh = -e^-x, so 1 - sigma has no cancellation in this form.
            m.one_minus_sigma[i] = (bl.sin() - bl.cos() - (-bl).exp()) / (bl.sinh() + bl.sin());
            m.omega[i] = beta * beta * (ei / rho_a).sqrt();
            if m_tip == 0.0 {
                // integral_0^L (cosh - cos - sigma (sinh - sin)) dx = 2 sigma / beta (uses
                // cos cosh = -1); the unnormalised shape has integral of its square equal to L,
                // so phi = shape / sqrt(m_a).
                m.gamma[i] = rho_a * 2.0 * sigma / beta / mass.sqrt();
            } else {
                m.normalise_with_tip(i);
            }
            m.phi_tip[i] = m.shape(i, arm.length);
            // The unnormalised shape's curvature at the clamp is beta^2 (1 + 1 - sigma 0).
            m.curvature_root[i] = 2.0 * beta * beta / m.norm[i];
        }
        m.integrate_once();
        if !arm.stiffening {
            // The kinetic energy without the axial foreshortening (physics.md's warning).
            m.g = [[0.0; MAX_MODES]; MAX_MODES];
            m.h = [[0.0; MAX_MODES]; MAX_MODES];
        }
        m
    }

    /// [`Modal::integrate`] with the default rule, or its result for the same beam from the
    /// thread's last call.
    fn integrate_once(&mut self) {
        let mut key = [0; 5 + MAX_MODES];
        key[..5].copy_from_slice(&[
            self.n as u64,
            self.length.to_bits(),
            self.rho_a.to_bits(),
            self.mass.to_bits(),
            self.m_tip.to_bits(),
        ]);
        for (k, b) in key[5..].iter_mut().zip(&self.beta_l) {
            *k = b.to_bits();
        }
        let hit = LAST_QUADRATURE.with(|last| match &*last.borrow() {
            Some((k, q)) if *k == key => Some(*q),
            _ => None,
        });
        if let Some((lambda, g, h, p)) = hit {
            (self.lambda, self.g, self.h, self.p) = (lambda, g, h, p);
            return;
        }
        self.integrate(QUAD_PIECES, QUAD_ORDER);
        let q = (self.lambda, self.g, self.h, self.p);
        LAST_QUADRATURE.with(|last| *last.borrow_mut() = Some((key, q)));
    }

    /// Lambda, G, H and P by Gauss-Legendre quadrature of order `order` on `pieces` equal
    /// sub-intervals of the arm.
    pub fn integrate(&mut self, pieces: usize, order: usize) {
        let (nodes, weights) = gauss_legendre(order);
        let (n, len, rho_a) = (self.n, self.length, self.rho_a);
        self.lambda = [0.0; MAX_MODES];
        self.g = [[0.0; MAX_MODES]; MAX_MODES];
        self.h = [[0.0; MAX_MODES]; MAX_MODES];
        self.p = [[0.0; MAX_MODES]; MAX_MODES];
        let half = 0.5 * len / pieces as f64;
        for k in 0..pieces {
            let mid = (2 * k + 1) as f64 * half;
            for (z, w) in nodes.iter().zip(&weights) {
                let y = mid + half * z;
                let wy = w * half;
                let mut phi = [0.0; MAX_MODES];
                let mut slope = [0.0; MAX_MODES];
                for i in 0..n {
                    phi[i] = self.shape(i, y);
                    slope[i] = self.slope(i, y);
                }
                let (cg, ch) = (rho_a * 0.5 * (len * len - y * y), rho_a * (len - y));
                for i in 0..n {
                    self.lambda[i] += wy * rho_a * y * phi[i];
                    for j in 0..=i {
                        let ss = wy * slope[i] * slope[j];
                        self.g[i][j] += cg * ss;
                        self.h[i][j] += ch * ss;
                        self.p[i][j] += ss;
                    }
                }
            }
        }
        if self.m_tip != 0.0 {
            // The tip mass: at y = L in Lambda, and beyond every point of the arm in G and H.
            let mt = self.m_tip;
            for i in 0..n {
                self.lambda[i] += mt * len * self.phi_tip[i];
                for j in 0..=i {
                    self.g[i][j] += mt * len * self.p[i][j];
                    self.h[i][j] += mt * self.p[i][j];
                }
            }
        }
        // Symmetric to the bit: the strict upper triangle mirrors the lower.
        for i in 0..n {
            for j in i + 1..n {
                self.g[i][j] = self.g[j][i];
                self.h[i][j] = self.h[j][i];
                self.p[i][j] = self.p[j][i];
            }
        }
    }

    /// The normalisation and participation of mode `i` with the tip mass: the square root of
    /// rho A times the integral of the unnormalised shape's square plus M_t times its square at
    /// the tip, and Gamma_i = (rho A int shape + M_t shape(L)) / norm, by the quadrature rule of
    /// [`Modal::integrate`] (smooth integrands: accurate to rounding).
    fn normalise_with_tip(&mut self, i: usize) {
        let (nodes, weights) = gauss_legendre(QUAD_ORDER);
        let half = 0.5 * self.length / QUAD_PIECES as f64;
        let (mut s2, mut s1) = (0.0, 0.0);
        for k in 0..QUAD_PIECES {
            let mid = (2 * k + 1) as f64 * half;
            for (z, w) in nodes.iter().zip(&weights) {
                let u = self.unnormalised_shape(i, mid + half * z);
                s2 += w * half * u * u;
                s1 += w * half * u;
            }
        }
        let tip = self.unnormalised_shape(i, self.length);
        let norm = (self.rho_a * s2 + self.m_tip * tip * tip).sqrt();
        self.norm[i] = norm;
        self.gamma[i] = (self.rho_a * s1 + self.m_tip * tip) / norm;
    }

    /// The shape cosh - cos - sigma (sinh - sin) of mode `i` (0-based) at `x`, unnormalised.
    fn unnormalised_shape(&self, i: usize, x: f64) -> f64 {
        let y = self.beta_l[i] * x / self.length;
        let s = self.sigma[i];
        // cosh y - s sinh y = ((1 - s) e^y + (1 + s) e^-y) / 2 avoids cancelling two large terms.
        let hyper = 0.5 * (self.one_minus_sigma[i] * y.exp() + (1.0 + s) * (-y).exp());
        hyper - y.cos() + s * y.sin()
    }

    /// Mass-normalised shape of mode `i` (0-based) at `x` from the clamp [1/sqrt(kg)].
    pub fn shape(&self, i: usize, x: f64) -> f64 {
        self.unnormalised_shape(i, x) / self.norm[i]
    }

    /// Slope phi_i'(x) of the mass-normalised shape of mode `i` (0-based) [1/(sqrt(kg) m)].
    pub fn slope(&self, i: usize, x: f64) -> f64 {
        let beta = self.beta_l[i] / self.length;
        let y = beta * x;
        let s = self.sigma[i];
        // sinh y - s cosh y = ((1 - s) e^y - (1 + s) e^-y) / 2, without cancellation.
        let hyper = 0.5 * (self.one_minus_sigma[i] * y.exp() - (1.0 + s) * (-y).exp());
        beta * (hyper + y.sin() + s * y.cos()) / self.norm[i]
    }

    /// Natural frequency of mode `i` (0-based) [Hz].
    pub fn frequency_hz(&self, i: usize) -> f64 {
        self.omega[i] / (2.0 * PI)
    }

    /// Sum of Gamma_i^2 over the retained modes: the arm mass they represent [kg].
    pub fn modal_mass(&self) -> f64 {
        self.gamma[..self.n].iter().map(|g| g * g).sum()
    }

    /// The arm with its tip mass, m_a + M_t [kg].
    pub fn total_mass(&self) -> f64 {
        self.mass + self.m_tip
    }

    /// First moment about the root of the arm with its tip mass, m_a L / 2 + M_t L [kg m].
    pub fn first_moment(&self) -> f64 {
        0.5 * self.mass * self.length + self.m_tip * self.length
    }

    /// Second moment about the root of the arm with its tip mass, m_a L^2 / 3 + M_t L^2
    /// [kg m^2].
    pub fn second_moment(&self) -> f64 {
        self.mass * self.length * self.length / 3.0 + self.m_tip * self.length * self.length
    }

    /// Mass the retained modes leave out, m_a + M_t - sum Gamma_i^2 [kg]: it moves rigidly with
    /// the base.
    pub fn residual_mass(&self) -> f64 {
        self.total_mass() - self.modal_mass()
    }

    /// First moment about the root that the retained modes leave out,
    /// m_a L / 2 + M_t L - Gamma.Lambda [kg m]: it turns rigidly with the base.
    pub fn residual_first_moment(&self) -> f64 {
        let gl: f64 = (0..self.n).map(|i| self.gamma[i] * self.lambda[i]).sum();
        self.first_moment() - gl
    }

    /// Second moment about the root that the retained modes leave out,
    /// m_a L^2 / 3 + M_t L^2 - Lambda.Lambda [kg m^2].
    pub fn residual_second_moment(&self) -> f64 {
        let ll: f64 = (0..self.n).map(|i| self.lambda[i] * self.lambda[i]).sum();
        self.second_moment() - ll
    }

    /// sum_i Gamma_i phi_i(L) [-]: the share of a tip force the retained modes take; the rest,
    /// 1 - sum Gamma_i phi_i(L), reaches the base as through a rigid arm (it tends to 0 as modes
    /// are added: the modes expand the rigid displacement, 1 = sum Gamma_i phi_i).
    pub fn tip_participation(&self) -> f64 {
        (0..self.n).map(|i| self.gamma[i] * self.phi_tip[i]).sum()
    }

    /// Quasi-static tip deflection per unit base acceleration, -sum Gamma_i phi_i(L) / w_i^2
    /// [m per m/s^2] (negative: the tip lags behind).
    pub fn static_tip_per_accel(&self) -> f64 {
        -(0..self.n)
            .map(|i| self.gamma[i] * self.phi_tip[i] / (self.omega[i] * self.omega[i]))
            .sum::<f64>()
    }
}
