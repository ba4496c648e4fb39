//! The whole robot's right-hand side, outputs, energy and power (RPRobot and RPAxes): motor 1
//! turns the frame about the vertical axis through a rigid reducer (motor angle n_g phi); motor
//! 2 on the frame drives the screw; the slider sits at radius r = r0 + S; the arm stands on the
//! slider along the frame's y axis and bends along x. Both motors run through the same motor,
//! supply and servo functions as the translational models' ([`super::pmsm`], [`super::supply`],
//! [`super::servo`]); the mechanics are [`super::turning`]'s.

// Index loops over several arrays at once read like the equations.
#![allow(clippy::needless_range_loop)]

use super::friction::{self, Mode, Slip};
use super::motion::Command;
use super::params::{Motor, ServoControl, Supply, MAX_MODES};
use super::scalar::Scalar;
use super::servo::{self, Gains, Measured, Reference};
use super::system::{ix, Inputs, Model, Outputs, Power, Ripple, State, Variant, NX};
use super::turning::{
    accelerations_and_held, tip_acceleration, tip_distance, velocity_steps, ArmTerms, Base, Free,
    Wrench, PUBLIC,
};
use super::{pmsm, screw, supply};

/// One motor's position command, servo and supply, as the robot's two axes use them.
struct Drive<'a> {
    motor: &'a Motor,
    l_s: f64,
    supply: &'a Supply,
    phase_offset: f64,
    gains: &'a Gains,
    command: &'a Command,
    servo: bool,
    /// Rotor angle per unit of the commanded position (2 pi / lead [rad/m], n_g [-]).
    ratio: f64,
    /// The motor's and inverter's torque-ripple sources (motor 1's are always off).
    ripple: &'a Ripple,
    /// The phase voltages a sampled drive holds [V] (None: the continuous servo or no servo).
    held: Option<[f64; 3]>,
}

/// A motor's state at one instant.
struct Shaft<T> {
    /// Phase currents [A].
    i: [T; 3],
    /// Rotor angle [rad] and speed [rad/s].
    theta: T,
    speed: T,
    /// Servo integrators z_d, z_q [V], z_w [A].
    z: [T; 3],
}

/// What a motor's equations give: current derivatives [A/s], electromagnetic torque [N m],
/// the servo integrators' derivatives and the voltages [V].
struct Electrical<T> {
    di: [T; 3],
    torque: T,
    dz: [T; 3],
    u: [T; 3],
    u_dq: (T, T),
}

impl Drive<'_> {
    /// The position command [rad or m] and its rate at `t` (the input `x_ref` without
    /// feed-forward for the external profile).
    fn command_at<T: Scalar>(&self, t: f64, x_ref: T) -> (T, T) {
        match self.command.at(t) {
            Some((x, v)) => (T::cst(x), T::cst(v)),
            None => (x_ref, T::cst(0.0)),
        }
    }

    /// The motor's electrical equations with its supply or its servo (`refs`: position,
    /// speed, q-current commands and the q current added to the speed loop's output; `u_ext`:
    /// the external voltages).
    #[inline(always)]
    fn electrical<T: Scalar>(
        &self,
        t: f64,
        s: &Shaft<T>,
        u_ext: &[T; 3],
        refs: [T; 4],
    ) -> Electrical<T> {
        let m = self.motor;
        let pp = f64::from(m.p);
        let (sin_k, cos_k) = pmsm::phase_sin_cos(s.theta * pp);
        let slope = self.ripple.flux_slope(sin_k, &cos_k);
        let e = pmsm::back_emf(pp, m.psi_f, s.speed, &slope);
        let (u, dz, u_dq) = if let Some(h) = self.held {
            let u = self.ripple.inverter_voltages(h.map(T::cst), &s.i);
            (u, [T::cst(0.0); 3], servo::park(&u, &sin_k, &cos_k))
        } else if self.servo {
            let (x_cmd, v_cmd) = self.command_at(t, refs[0]);
            let measured = Measured {
                i: self.ripple.measured_currents(s.i),
                sin_k,
                cos_k,
                omega: s.speed,
                theta: s.theta,
                z: s.z,
            };
            let r = Reference {
                theta: x_cmd * self.ratio,
                omega_ff: v_cmd * self.ratio,
                omega: refs[1],
                i_q: refs[2],
                i_q_ff: refs[3],
            };
            let act = servo::control(self.gains, &measured, &r);
            if self.ripple.has_dead_time() {
                let u = self.ripple.inverter_voltages(act.u, &s.i);
                (u, act.dz, servo::park(&u, &sin_k, &cos_k))
            } else {
                (act.u, act.dz, (act.u_d, act.u_q))
            }
        } else {
            let u = supply::voltages(self.supply, m.psi_f, t, self.phase_offset, u_ext);
            let zero = T::cst(0.0);
            (u, [zero; 3], servo::park(&u, &sin_k, &cos_k))
        };
        Electrical {
            di: pmsm::current_derivatives(&u, &s.i, &e, m.r, self.l_s),
            torque: self
                .ripple
                .magnetic_torque(pmsm::torque(pp, m.psi_f, &s.i, &slope), s.theta),
            dz,
            u,
            u_dq,
        }
    }
}

/// Everything the robot's right-hand side computes at one instant, for the outputs.
struct Evaluation<T> {
    /// Slider and frame accelerations [m/s^2, rad/s^2].
    rdd: T,
    alpha: T,
    /// Base accelerations in the frame [m/s^2].
    a_x: T,
    a_y: T,
    wrench: Wrench<T>,
    motor2: Option<Electrical<T>>,
    motor1: Option<Electrical<T>>,
    /// The modal accelerations q'' (Robot; else 0).
    qdd: [T; MAX_MODES],
    /// The slider's friction and stop forces [N], the frame's friction torque [N m] (sliding;
    /// 0 while held), and what the friction of a held axis holds, F_a [N] and T_a [N m].
    f_fr: T,
    f_stop: T,
    t_fr: T,
    f_held: T,
    t_held: T,
}

impl Model {
    fn translational_drive(&self) -> Drive<'_> {
        let p = &self.params;
        Drive {
            motor: &p.motor,
            l_s: self.l_s,
            supply: &p.supply,
            phase_offset: self.phase_offset,
            gains: &self.gains,
            command: &self.command,
            servo: self.servo(),
            ratio: self.ratio,
            ripple: &self.ripple,
            held: self.sampling.map(|_| self.digital.applied),
        }
    }

    fn rotation_drive(&self) -> Drive<'_> {
        let r = &self.params.rot;
        Drive {
            motor: &r.motor,
            l_s: self.rot_l_s,
            supply: &r.supply,
            phase_offset: self.rot_phase_offset,
            gains: &self.rot_gains,
            command: &self.rot_command,
            servo: self.rot_servo(),
            ratio: r.gear_ratio,
            ripple: &self.rot_ripple,
            held: self.rot_sampling.map(|_| self.rot_digital.applied),
        }
    }

    /// Motor 2's state (rotor angle twist + ratio S, relative to the frame).
    #[inline(always)]
    fn shaft2<T: Scalar>(&self, x: &[T; NX], at: &[usize; NX]) -> Shaft<T> {
        let (i_a, i_b) = (x[at[ix::I_A]], x[at[ix::I_B]]);
        Shaft {
            i: [i_a, i_b, -i_a - i_b],
            theta: x[at[ix::TWIST]] + x[at[ix::X]] * self.ratio,
            speed: x[at[ix::OMEGA]],
            z: [ix::Z_D, ix::Z_Q, ix::Z_W].map(|k| x[at[k]]),
        }
    }

    /// Motor 1's state (rotor angle n_g phi).
    #[inline(always)]
    fn shaft1<T: Scalar>(&self, x: &[T; NX], at: &[usize; NX]) -> Shaft<T> {
        let n_g = self.params.rot.gear_ratio;
        let (i_a, i_b) = (x[at[ix::ROT_I_A]], x[at[ix::ROT_I_B]]);
        Shaft {
            i: [i_a, i_b, -i_a - i_b],
            theta: x[at[ix::PHI]] * n_g,
            speed: x[at[ix::FRAME_W]] * n_g,
            z: [ix::ROT_Z_D, ix::ROT_Z_Q, ix::ROT_Z_W].map(|k| x[at[k]]),
        }
    }

    /// The robot's equations at (`t`, `x`) in the order `at` (public index to position),
    /// writing the derivatives into `dx` if given.
    #[inline(always)]
    fn robot_eval<T: Scalar>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        at: &[usize; NX],
        mode: &Mode,
        dx: Option<&mut [T; NX]>,
    ) -> Evaluation<T> {
        let p = &self.params;
        let zero = T::cst(0.0);
        // The outputs evaluate without derivatives: they go to a scratch array.
        let mut scratch;
        let dx = match dx {
            Some(d) => d,
            None => {
                scratch = [zero; NX];
                &mut scratch
            }
        };
        let mut set = |i: usize, v: T| dx[at[i]] = v;
        let v = x[at[ix::V]];
        set(ix::X, v);
        // Motor 2, the screw and the forces on the slider along it.
        let mut f_r = zero;
        let (mut f_fr, mut f_stop, mut t_fr) = (zero, zero, zero);
        let sw = self.switches;
        let mut motor2 = None;
        if self.free.translation {
            let s = self.shaft2(x, at);
            let refs = [
                inputs.x_ref,
                inputs.speed_ref,
                inputs.i_q_ref,
                inputs.i_q_ff,
            ];
            let el = self
                .translational_drive()
                .electrical(t, &s, &inputs.u, refs);
            let twist = x[at[ix::TWIST]];
            set(ix::I_A, el.di[0]);
            set(ix::I_B, el.di[1]);
            set(
                ix::OMEGA,
                // Subtracting a zero load leaves every bit as it was.
                screw::rotor_acceleration(
                    self.j_total,
                    el.torque - inputs.t_load,
                    p.motor.r_b,
                    s.speed,
                    p.screw.k,
                    twist,
                ),
            );
            set(ix::TWIST, screw::twist_rate(s.speed, self.ratio, v));
            f_r = screw::nut_force(self.ratio, p.screw.k, twist) - v * p.slider.r_f;
            if self.variant == Variant::Robot {
                f_r += inputs.force;
            }
            if sw.stops {
                let (st, x_s) = (&p.slider.stops, x[at[ix::X]]);
                f_stop = friction::stop_force(st, mode.contact, x_s, v);
                f_r += f_stop;
            }
            if sw.slider_friction && mode.slider != Slip::Stuck {
                f_fr = friction::sliding_force(&p.slider.friction, mode.slider, v);
                f_r += f_fr;
            }
            motor2 = Some(el);
        } else {
            for k in [ix::I_A, ix::I_B, ix::TWIST, ix::OMEGA] {
                set(k, zero);
            }
        }
        let dz2 = motor2.as_ref().filter(|_| self.servo()).map(|e| e.dz);
        for (k, i) in [ix::Z_D, ix::Z_Q, ix::Z_W].into_iter().enumerate() {
            set(i, dz2.map_or(zero, |d| d[k]));
        }
        // Motor 1 and the torque on the frame.
        let rot = &p.rot;
        let w = x[at[ix::FRAME_W]];
        set(ix::PHI, w);
        let mut q_phi = zero;
        let mut motor1 = None;
        if self.free.rotation {
            let s = self.shaft1(x, at);
            let refs = [
                inputs.rot_x_ref,
                inputs.rot_speed_ref,
                inputs.rot_i_q_ref,
                inputs.rot_i_q_ff,
            ];
            let el = self.rotation_drive().electrical(t, &s, &inputs.rot_u, refs);
            set(ix::ROT_I_A, el.di[0]);
            set(ix::ROT_I_B, el.di[1]);
            let n_g = rot.gear_ratio;
            q_phi = el.torque * n_g - w * (rot.motor.r_b * n_g * n_g + rot.r_phi);
            if sw.frame_friction && mode.frame != Slip::Stuck {
                t_fr = friction::sliding_force(&rot.friction, mode.frame, w);
                q_phi += t_fr;
            }
            motor1 = Some(el);
        } else {
            set(ix::ROT_I_A, zero);
            set(ix::ROT_I_B, zero);
        }
        let dz1 = motor1.as_ref().filter(|_| self.rot_servo()).map(|e| e.dz);
        for (k, i) in [ix::ROT_Z_D, ix::ROT_Z_Q, ix::ROT_Z_W]
            .into_iter()
            .enumerate()
        {
            set(i, dz1.map_or(zero, |d| d[k]));
        }
        // The arm's reaction, the 2 x 2 system and the arm's accelerations.
        let r = x[at[ix::X]] + T::cst(p.slider.r0);
        let data = self.arm_data();
        let mut q = [zero; MAX_MODES];
        let mut qd = [zero; MAX_MODES];
        let terms = (self.variant == Variant::Robot).then(|| {
            for i in 0..self.modal.n {
                q[i] = x[at[ix::Q + i]];
                qd[i] = x[at[ix::QD + i]];
            }
            ArmTerms::new(&data, &q, &qd, w, inputs.f_tip)
        });
        let wrench = match &terms {
            Some(a) => a.wrench,
            None => Wrench {
                f_x: inputs.force,
                f_y: inputs.arm_f_y,
                m: inputs.arm_m,
                inertia: inputs.arm_inertia,
            },
        };
        let base = Base {
            r,
            rd: v,
            w,
            f_r,
            q_phi,
        };
        // An axis held by its friction does not accelerate, like a kinematic one.
        let free = Free {
            translation: self.free.translation
                && !(sw.slider_friction && mode.slider == Slip::Stuck),
            rotation: self.free.rotation && !(sw.frame_friction && mode.frame == Slip::Stuck),
        };
        let ((rdd, alpha), (f_held, t_held)) =
            accelerations_and_held(p.slider.m, self.j0, &self.share, &wrench, &base, free);
        set(ix::V, rdd);
        set(ix::FRAME_W, alpha);
        let a_x = rdd - w * w * r;
        let a_y = r * alpha + v * w * 2.0;
        let mut qdd = [zero; MAX_MODES];
        if let Some(a) = &terms {
            qdd = a.modal_accelerations(&data, a_x, a_y, alpha);
            for i in 0..self.modal.n {
                set(ix::Q + i, qd[i]);
                set(ix::QD + i, qdd[i]);
            }
        }
        Evaluation {
            rdd,
            alpha,
            a_x,
            a_y,
            wrench,
            motor2,
            motor1,
            qdd,
            f_fr,
            f_stop,
            t_fr,
            f_held,
            t_held,
        }
    }

    /// The right-hand side of Robot and Axes in the order `at`.
    #[inline(always)]
    pub(super) fn robot_rhs<T: Scalar>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
        dx: &mut [T; NX],
        at: &[usize; NX],
    ) {
        self.robot_eval(t, x, inputs, at, mode, Some(dx));
    }

    /// The forces the friction of the held axes holds at (`t`, `x`) in `mode` (public order):
    /// F_a on the slider [N], T_a on the frame [N m]; 0 for an axis that is not held.
    #[inline(always)]
    pub(super) fn robot_held_forces<T: Scalar>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
    ) -> (T, T) {
        let e = self.robot_eval(t, x, inputs, &PUBLIC, mode, None);
        (e.f_held, e.t_held)
    }

    /// The outputs of Robot and Axes (the rotor-frame ones only if `rotor_frame`).
    pub(super) fn robot_outputs<T: Scalar + Default>(
        &self,
        t: f64,
        x: &[T; NX],
        inputs: &Inputs<T>,
        mode: &Mode,
        rotor_frame: bool,
    ) -> Outputs<T> {
        let p = &self.params;
        let mut o = Outputs::<T>::default();
        let e = self.robot_eval(t, x, inputs, &PUBLIC, mode, None);
        let sw = self.switches;
        let one = |held: bool| T::cst(if held { 1.0 } else { 0.0 });
        if sw.slider_friction {
            let held = mode.slider == Slip::Stuck;
            o.f_fr = if held { -e.f_held } else { e.f_fr };
            o.stuck = one(held);
        }
        o.f_stop = e.f_stop;
        if sw.frame_friction {
            let held = mode.frame == Slip::Stuck;
            o.t_fr = if held { -e.t_held } else { e.t_fr };
            o.frame_stuck = one(held);
        }
        let s2 = self.shaft2(x, &PUBLIC);
        o.speed = s2.speed;
        o.theta = s2.theta;
        o.x = x[ix::X];
        o.v = x[ix::V];
        o.a = e.rdd;
        if self.free.translation {
            o.i = s2.i;
        }
        let drive2 = self.translational_drive();
        if self.servo() && self.gains.control == ServoControl::Position {
            o.x_cmd = drive2.command_at(t, inputs.x_ref).0;
            o.error = o.x_cmd - o.x;
        }
        if let Some(el) = &e.motor2 {
            let (sin_k, cos_k) = pmsm::phase_sin_cos(s2.theta * f64::from(p.motor.p));
            o.torque = el.torque;
            (o.i_d, o.i_q) = servo::park(&o.i, &sin_k, &cos_k);
            (o.u_d, o.u_q) = el.u_dq;
            o.u = el.u;
        }
        let s1 = self.shaft1(x, &PUBLIC);
        o.rot.speed = s1.speed;
        o.rot.theta = s1.theta;
        if self.free.rotation {
            o.rot.i = s1.i;
        }
        if self.rot_servo() && self.rot_gains.control == ServoControl::Position {
            o.rot.x_cmd = self.rotation_drive().command_at(t, inputs.rot_x_ref).0;
            o.rot.error = o.rot.x_cmd - x[ix::PHI];
        }
        if let Some(el) = &e.motor1 {
            let (sin_k, cos_k) = pmsm::phase_sin_cos(s1.theta * f64::from(p.rot.motor.p));
            o.rot.torque = el.torque;
            (o.rot.i_d, o.rot.i_q) = servo::park(&o.rot.i, &sin_k, &cos_k);
            (o.rot.u_d, o.rot.u_q) = el.u_dq;
            o.rot.u = el.u;
        }
        o.phi = x[ix::PHI];
        o.omega_f = x[ix::FRAME_W];
        o.alpha_f = e.alpha;
        o.a_x = e.a_x;
        o.a_y = e.a_y;
        if self.variant == Variant::Robot {
            let m = &self.modal;
            let mut w_tip = T::cst(0.0);
            let mut shortening = T::cst(0.0);
            for i in 0..m.n {
                o.w_mode[i] = x[ix::Q + i] * m.phi_tip[i];
                w_tip += o.w_mode[i];
                for j in 0..m.n {
                    shortening += x[ix::Q + i] * x[ix::Q + j] * m.p[i][j];
                }
            }
            o.w_tip = w_tip;
            o.strain = self.kinematic_output(super::system::Kinematic::Strain, t, x, inputs);
            let (q, qd) = self.modal_state::<T, super::system::Public>(x);
            let (w, data) = (x[ix::FRAME_W], self.arm_data());
            o.a_tip = tip_acceleration(&data, &q, &qd, &e.qdd, e.a_x, w, e.alpha);
            o.f_base = e.wrench.f_x;
            o.f_axial = e.wrench.f_y;
            o.m_base = e.wrench.m;
            o.inertia = e.wrench.inertia;
            // The tip in the frame at (r + w_tip, L - q.P q / 2), turned by phi.
            let (sin, cos) = x[ix::PHI].sin_cos();
            let tx = x[ix::X] + T::cst(p.slider.r0) + w_tip;
            let ty = T::cst(m.length) - shortening * 0.5;
            o.tip_x = cos * tx - sin * ty;
            o.tip_y = sin * tx + cos * ty;
        }
        if !rotor_frame {
            // The kinematic set leaves out what the translational models compute in the rotor
            // frame, as theirs does (Model::kinematic_outputs).
            (o.a, o.torque, o.a_tip) = (T::default(), T::default(), T::default());
            (o.i_d, o.i_q, o.u_d, o.u_q) = (T::default(), T::default(), T::default(), T::default());
            o.u = [T::default(); 3];
        }
        o
    }

    /// Stored energy of Robot [J]: both motors' magnetic energy, physics.md's T and V. For
    /// Axes the drive's own part (the slider as a point mass, the screw, the motors).
    pub(super) fn robot_energy(&self, x: &State) -> f64 {
        let p = &self.params;
        let s2 = self.shaft2(x, &PUBLIC);
        let s1 = self.shaft1(x, &PUBLIC);
        let mut e =
            pmsm::magnetic_energy(self.l_s, &s2.i) + pmsm::magnetic_energy(self.rot_l_s, &s1.i);
        e += 0.5 * self.j_total * s2.speed * s2.speed;
        e += self.ripple.cogging_energy(s2.theta) + self.rot_ripple.cogging_energy(s1.theta);
        e += screw::elastic_energy(p.screw.k, x[ix::TWIST]);
        let (w, r, rd) = (x[ix::FRAME_W], x[ix::X] + p.slider.r0, x[ix::V]);
        e += 0.5 * self.j0 * w * w;
        let m_s = p.slider.m;
        if self.variant == Variant::Axes {
            return e + 0.5 * m_s * (rd * rd + w * w * r * r);
        }
        let m = &self.modal;
        let (mut gamma_q, mut gamma_qd, mut lambda_qd, mut qd_qd, mut q_q, mut q_gq) =
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let (mut q_hq, mut q_hqd, mut strain) = (0.0, 0.0, 0.0);
        for i in 0..m.n {
            let (q, qd) = (x[ix::Q + i], x[ix::QD + i]);
            gamma_q += m.gamma[i] * q;
            gamma_qd += m.gamma[i] * qd;
            lambda_qd += m.lambda[i] * qd;
            qd_qd += qd * qd;
            q_q += q * q;
            strain += m.omega[i] * m.omega[i] * q * q;
            for j in 0..m.n {
                let qj = x[ix::Q + j];
                q_gq += q * m.g[i][j] * qj;
                q_hq += q * m.h[i][j] * qj;
                q_hqd += q * m.h[i][j] * x[ix::QD + j];
            }
        }
        // The arm with its tip mass: physics.md's m_a, m_a L / 2 and I_a over the measure
        // rho A dy + M_t delta(y - L) (Gamma, Lambda, G, H carry the tip mass too).
        let mass = m_s + m.total_mass();
        let i_a = m.second_moment();
        let t = 0.5 * mass * (rd * rd + w * w * r * r) + 0.5 * i_a * w * w
            - m.first_moment() * w * rd
            + rd * gamma_qd
            - w * lambda_qd
            + w * w * r * gamma_q
            + 0.5 * qd_qd
            + 0.5 * w * w * (q_q - q_gq)
            + 0.5 * w * rd * q_hq
            - w * r * q_hqd;
        e + t + 0.5 * strain
    }

    /// Input and dissipated power of Robot and Axes at (`t`, `x`) [W]: both motors'
    /// electrical power and the external force's, the resistive, viscous and modal losses
    /// (Axes: without the arm's, whose reaction does work this does not count).
    pub(super) fn robot_power(&self, t: f64, x: &State, inputs: &Inputs, mode: &Mode) -> Power {
        let p = &self.params;
        let e = self.robot_eval(t, x, inputs, &PUBLIC, mode, None);
        let mut input = 0.0;
        let mut loss = 0.0;
        let (w, rd) = (x[ix::FRAME_W], x[ix::V]);
        if let Some(el) = &e.motor2 {
            let s = self.shaft2(x, &PUBLIC);
            input += (0..3).map(|k| el.u[k] * s.i[k]).sum::<f64>();
            input -= inputs.t_load * s.speed;
            loss += p.motor.r * s.i.iter().map(|i| i * i).sum::<f64>();
            loss += p.motor.r_b * s.speed * s.speed + p.slider.r_f * rd * rd;
            if self.variant == Variant::Robot {
                input += inputs.force * rd;
            }
        }
        if self.variant == Variant::Robot && inputs.f_tip != 0.0 {
            // The tip force's power from its virtual work: F_tip (r' + phi(L).q') - y_tip F_tip w.
            let m = &self.modal;
            let (q, qd) = self.modal_state::<f64, super::system::Public>(x);
            let tip_v: f64 = (0..m.n).map(|i| m.phi_tip[i] * qd[i]).sum();
            let y_tip = tip_distance(&self.arm_data(), &q);
            input += inputs.f_tip * (rd + tip_v) - inputs.f_tip * y_tip * w;
        }
        if let Some(el) = &e.motor1 {
            let s = self.shaft1(x, &PUBLIC);
            input += (0..3).map(|k| el.u[k] * s.i[k]).sum::<f64>();
            loss += p.rot.motor.r * s.i.iter().map(|i| i * i).sum::<f64>();
            loss += p.rot.motor.r_b * s.speed * s.speed + p.rot.r_phi * w * w;
        }
        if self.variant == Variant::Robot {
            let m = &self.modal;
            for i in 0..m.n {
                loss += 2.0 * m.zeta * m.omega[i] * x[ix::QD + i].powi(2);
            }
        }
        Power { input, loss }
    }

    /// Steps the kinematic axes to the speeds `v` [m/s] (translation) and `w` [rad/s]
    /// (rotation) where given: the free axis and the modes take the velocity jumps the
    /// impulse gives them ([`velocity_steps`]; for Axes with the arm's inertia left out, its
    /// reaction being an input).
    pub(super) fn step_axes(&self, x: &mut State, v: Option<f64>, w: Option<f64>) {
        let dv = (
            v.map_or(0.0, |v| v - x[ix::V]),
            w.map_or(0.0, |w| w - x[ix::FRAME_W]),
        );
        let free = Free {
            translation: self.free.translation && v.is_none(),
            rotation: self.free.rotation && w.is_none(),
        };
        let r = x[ix::X] + self.params.slider.r0;
        let (q, qd) = self.modal_state::<f64, super::system::Public>(x);
        let terms = (self.variant == Variant::Robot)
            .then(|| ArmTerms::new(&self.arm_data(), &q, &qd, x[ix::FRAME_W], 0.0));
        let inertia = terms.as_ref().map_or([0.0; 5], |a| a.wrench.inertia);
        let (drd, dw) = velocity_steps(
            self.params.slider.m,
            self.j0,
            &self.share,
            &inertia,
            r,
            free,
            dv,
        );
        x[ix::V] += drd;
        x[ix::FRAME_W] += dw;
        if v.is_some() {
            x[ix::OMEGA] = self.ratio * x[ix::V];
            x[ix::TWIST] = 0.0;
        }
        if let Some(a) = &terms {
            let m = &self.modal;
            for i in 0..m.n {
                x[ix::QD + i] += (m.lambda[i] + r * a.hq[i]) * dw - m.gamma[i] * drd;
            }
        }
    }
}
