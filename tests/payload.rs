//! The payload, the sensors and the tip force (physics.md, "Payload, sensors and a tip force"):
//! the tip-mass modes against the frequency equation and physics.md's check numbers, their
//! normalisation and integrals against direct quadrature, the static tip force against beam
//! theory, energy conservation and the power balance of RPSystem and RPRobot with a tip mass
//! and a tip force (the test that Gamma, Lambda, G and H carry the tip mass consistently), the
//! accelerometer against the tip's own motion, and the servo's added q current.

use rp_fmu::model::arm::{tip_mass_root, Modal};
use rp_fmu::model::build;
use rp_fmu::model::params::MAX_MODES;
use rp_fmu::model::scalar::Dual;
use rp_fmu::model::simulation::{input_value, input_value_mut, N_INPUTS};
use rp_fmu::model::solver::{dop853::Dop853, Tolerance};
use rp_fmu::model::system::{ix, NOMINALS, NX};
use rp_fmu::model::{Inputs, Model, Outputs, Params, ServoControl, State, SupplyMode, Variant};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn with_tip(m_tip: f64) -> Params {
    let mut p = Params::default();
    p.arm.m_tip = m_tip;
    p
}

/// The frequency equation 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x).
fn frequency_equation(x: f64, mu: f64) -> f64 {
    1.0 + x.cos() * x.cosh() + mu * x * (x.cos() * x.sinh() - x.sin() * x.cosh())
}

#[test]
fn tip_mass_modes_match_the_frequency_equation_and_physics_md() {
    // physics.md: M_t = 0, 20, 50, 100 g give 18.599, 14.848, 11.925, 9.444 Hz, beta L =
    // 1.8751, 1.67534, 1.50142, 1.33617.
    let cases = [
        (0.0, 18.599, 1.8751),
        (0.020, 14.848, 1.67534),
        (0.050, 11.925, 1.50142),
        (0.100, 9.444, 1.33617),
    ];
    for (m_tip, f, bl) in cases {
        let m = Modal::new(&with_tip(m_tip).arm);
        assert!(
            rel(m.frequency_hz(0), f) < 1e-3,
            "{m_tip} kg: f1 = {} Hz, physics.md {f}",
            m.frequency_hz(0)
        );
        assert!(
            rel(m.beta_l[0], bl) < 1e-4,
            "{m_tip} kg: beta L {}",
            m.beta_l[0]
        );
        let mu = m_tip / m.mass;
        for i in 0..m.n {
            let x = m.beta_l[i];
            assert!(
                frequency_equation(x, mu).abs() < 1e-12 * x.cosh() * (1.0 + mu * x),
                "root {i} of mu = {mu}: {x}"
            );
        }
        // The payload lowers every mode, the first most.
        if m_tip > 0.0 {
            let empty = Modal::new(&Params::default().arm);
            for i in 0..m.n {
                assert!(m.omega[i] < empty.omega[i]);
            }
        }
    }
    assert!((tip_mass_root(1, 1.0) - 1.24792).abs() < 1e-5);
    // Without a tip mass, the clamped-free roots; a heavy tip drives root 1 towards 0 and the
    // others towards the pinned-mass roots tan x = tanh x (3.9266, 7.0686).
    assert_eq!(
        tip_mass_root(2, 0.0),
        rp_fmu::model::arm::clamped_free_root(2)
    );
    assert!((tip_mass_root(2, 1e6) - 3.926_602).abs() < 1e-5);
    assert!((tip_mass_root(3, 1e6) - 7.068_583).abs() < 1e-5);
}

/// Simpson's rule of `f` over [0, l] with `n` (even) intervals.
fn simpson(l: f64, n: usize, f: impl Fn(f64) -> f64) -> f64 {
    let h = l / n as f64;
    let mut s = 0.0;
    for k in 0..=n {
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        s += w * f(k as f64 * h);
    }
    s * h / 3.0
}

#[test]
fn tip_mass_shapes_are_orthonormal_with_the_tip_and_carry_it_in_every_integral() {
    let mut arm = with_tip(0.05).arm;
    arm.n_modes = MAX_MODES;
    let m = Modal::new(&arm);
    let (l, mt, ra) = (m.length, m.m_tip, m.rho_a);
    let n = 4000;
    for i in 0..MAX_MODES {
        for j in 0..MAX_MODES {
            let s = simpson(l, n, |x| ra * m.shape(i, x) * m.shape(j, x))
                + mt * m.phi_tip[i] * m.phi_tip[j];
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!((s - expect).abs() < 1e-6, "<phi{i}, phi{j}> = {s}");
            // G_ij = int (rho A (L^2 - y^2)/2 + M_t L) phi_i' phi_j', H_ij = int (rho A (L - y)
            // + M_t) phi_i' phi_j': the mass beyond each point with the tip's.
            let g = simpson(l, n, |y| {
                (ra * (l * l - y * y) / 2.0 + mt * l) * m.slope(i, y) * m.slope(j, y)
            });
            let h = simpson(l, n, |y| {
                (ra * (l - y) + mt) * m.slope(i, y) * m.slope(j, y)
            });
            let scale = m.g[i][i].abs().max(m.g[j][j].abs());
            assert!(
                (g - m.g[i][j]).abs() < 1e-6 * scale,
                "G{i}{j} {g} vs {}",
                m.g[i][j]
            );
            let scale = m.h[i][i].abs().max(m.h[j][j].abs());
            assert!(
                (h - m.h[i][j]).abs() < 1e-6 * scale,
                "H{i}{j} {h} vs {}",
                m.h[i][j]
            );
        }
        let gamma = simpson(l, n, |x| ra * m.shape(i, x)) + mt * m.phi_tip[i];
        let lambda = simpson(l, n, |y| ra * y * m.shape(i, y)) + mt * l * m.phi_tip[i];
        assert!((gamma - m.gamma[i]).abs() < 1e-7, "Gamma{i}");
        assert!((lambda - m.lambda[i]).abs() < 1e-7, "Lambda{i}");
        // The curvature at the clamp: the second difference of the shape there.
        let d = 1e-4;
        let curv = (m.shape(i, 2.0 * d) - 2.0 * m.shape(i, d) + m.shape(i, 0.0)) / (d * d);
        assert!(
            rel(curv, m.curvature_root[i]) < 1e-2 * (i + 1) as f64,
            "phi{i}''(0) {curv} vs {}",
            m.curvature_root[i]
        );
    }
    // The rigid arm's moments about the root with the tip mass, and what the modes leave out.
    let s1 = simpson(l, n, |y| ra * y) + mt * l;
    let s2 = simpson(l, n, |y| ra * y * y) + mt * l * l;
    assert!(rel(m.first_moment(), s1) < 1e-12 && rel(m.second_moment(), s2) < 1e-12);
    let gl: f64 = (0..MAX_MODES).map(|i| m.gamma[i] * m.lambda[i]).sum();
    let ll: f64 = (0..MAX_MODES).map(|i| m.lambda[i] * m.lambda[i]).sum();
    assert!(rel(m.residual_first_moment(), s1 - gl) < 1e-9);
    assert!(rel(m.residual_second_moment(), s2 - ll) < 1e-9);
    // The modes expand the rigid motion of the arm with its tip mass: sum Gamma_i^2 tends to
    // m_a + M_t (six modes leave 6.8 % of the empty beam out, and 7.0 % of the beam's mass
    // with the 50 g tip: the tip mass itself sits in the first modes), sum Gamma_i phi_i(L) to 1 (0.989).
    assert!(
        m.residual_mass() > 0.0 && m.residual_mass() < 0.075 * m.mass,
        "residual {} kg",
        m.residual_mass()
    );
    assert!(
        (m.tip_participation() - 1.0).abs() < 2e-2,
        "{}",
        m.tip_participation()
    );
}

#[test]
fn a_static_tip_force_bends_the_arm_as_beam_theory_says() {
    // The lone arm on a fixed base under a constant tip force F, let ring out: tip deflection
    // F L^3 / (3 EI), root strain F L h / (2 EI) (the root moment F L), the base force F (the
    // arm passes it on whole).
    let mut p = with_tip(0.02);
    p.arm.n_modes = MAX_MODES;
    p.arm.zeta = 0.3;
    let mut sim = build::simulation(Variant::Arm, p.clone(), 0.0, 1e-10).unwrap();
    let f = 0.5;
    sim.inputs_mut().f_tip = f;
    sim.advance_to(2.0).unwrap();
    let o = sim.outputs();
    let m = sim.model.modal();
    let w_beam = f * m.length.powi(3) / (3.0 * m.ei);
    let strain = f * m.length * p.arm.thickness / (2.0 * m.ei);
    assert!(rel(o.w_tip, w_beam) < 2e-4, "w_tip {} vs {w_beam}", o.w_tip);
    // The strain's modal series alternates with terms 4 / (beta_i L)^2 of the whole: six modes
    // are within the seventh's 1 %.
    assert!(
        rel(o.strain, strain) < 1e-2,
        "strain {} vs {strain}",
        o.strain
    );
    assert!(rel(o.f_base, f) < 1e-9, "F_base {}", o.f_base);
    assert!(o.a_tip.abs() < 1e-9, "at rest: a_tip {}", o.a_tip);
    // The root moment: -F L about the vertical (the force along x at y = L).
    assert!(rel(o.m_base, -f * m.length) < 1e-3, "M_base {}", o.m_base);
}

fn lossless_system(m_tip: f64) -> Params {
    let mut p = with_tip(m_tip);
    p.motor.r = 0.0;
    p.motor.r_b = 0.0;
    p.slider.r_f = 0.0;
    p.arm.zeta = 0.0;
    p.supply.k_u = 0.0;
    p.arm.n_modes = 4;
    p
}

fn lossless_robot(m_tip: f64) -> Params {
    let mut p = lossless_system(m_tip);
    p.rot.motor.r = 0.0;
    p.rot.motor.r_b = 0.0;
    p.rot.r_phi = 0.0;
    p.supply.mode = SupplyMode::External;
    p.rot.supply.mode = SupplyMode::External;
    p
}

fn excited(model: &Model) -> State {
    let mut x = model.initial_state();
    x[ix::I_A] = 2.0;
    x[ix::I_B] = -0.5;
    x[ix::TWIST] = 1e-3;
    x[ix::OMEGA] = 40.0;
    x[ix::X] = 0.05;
    x[ix::V] = 0.08;
    x[ix::Q] = 2e-3;
    x[ix::QD] = -0.05;
    x[ix::QD + 1] = 5e-3;
    x[ix::Q + 2] = -2e-4;
    if model.has_rotation() {
        x[ix::ROT_I_A] = -1.2;
        x[ix::ROT_I_B] = 0.7;
        x[ix::PHI] = 0.3;
        x[ix::FRAME_W] = 4.0;
    }
    x
}

fn energy_rate(model: &Model, t: f64, x: &State, inputs: &Inputs) -> f64 {
    let mut dx = [0.0; NX];
    model.rhs(t, x, inputs, &mut dx);
    let eps = 1e-6;
    let (mut xp, mut xm) = (*x, *x);
    for i in 0..NX {
        xp[i] += eps * dx[i];
        xm[i] -= eps * dx[i];
    }
    (model.energy(&xp) - model.energy(&xm)) / (2.0 * eps)
}

#[test]
fn energy_is_conserved_with_a_tip_mass() {
    // RPSystem and RPRobot (frame spinning at 4 rad/s, the slider moving out): with the losses
    // and supplies off, magnetic + kinetic + elastic energy stays constant along a trajectory.
    // This checks that the equations are those of the kinetic energy physics.md writes, with
    // the tip mass in m, m_a L / 2, I_a, Gamma, Lambda, G and H; that each of those integrals is
    // the one over the measure rho A dy + M_t delta(y - L) the test above checks by quadrature.
    for (variant, p) in [
        (Variant::System, lossless_system(0.08)),
        (Variant::Robot, lossless_robot(0.08)),
    ] {
        let model = build::model(variant, p).unwrap();
        let x0 = excited(&model);
        let inputs = Inputs::default();
        let e0 = model.energy(&x0);
        assert!(
            energy_rate(&model, 0.0, &x0, &inputs).abs() < 1e-7 * e0,
            "{variant:?}"
        );
        let mut solver = Dop853::<NX>::new();
        let tol = Tolerance::from_nominals(1e-12, &NOMINALS);
        let (mut t, mut x, mut worst) = (0.0, x0, 0.0f64);
        for k in 1..=40 {
            solver
                .advance(
                    |t, x, dx| model.rhs(t, x, &inputs, dx),
                    &mut t,
                    &mut x,
                    k as f64 * 0.01,
                    &tol,
                )
                .unwrap();
            worst = worst.max(rel(model.energy(&x), e0));
        }
        assert!(worst < 1e-9, "{variant:?}: relative energy drift {worst:e}");
    }
}

#[test]
fn a_tip_force_does_the_work_it_should() {
    // dE/dt = input - losses with a tip force on, the payload on and the losses and servo on.
    for variant in [Variant::System, Variant::Robot] {
        let mut p = with_tip(0.05);
        p.supply.mode = SupplyMode::Servo;
        p.rot.supply.mode = SupplyMode::Servo;
        let model = build::model(variant, p).unwrap();
        let mut x = excited(&model);
        x[ix::Z_W] = 0.3;
        let inputs = Inputs {
            force: 2.0,
            f_tip: 1.7,
            i_q_ff: 0.8,
            rot_i_q_ff: -0.4,
            x_ref: 0.02,
            ..Inputs::default()
        };
        for t in [0.0, 0.013] {
            let de_dt = energy_rate(&model, t, &x, &inputs);
            let pw = model.power(t, &x, &inputs);
            let scale = pw.input.abs() + pw.loss.abs();
            assert!(
                (de_dt - (pw.input - pw.loss)).abs() < 1e-7 * scale,
                "{variant:?} t = {t}: dE/dt {de_dt}, in {} loss {}",
                pw.input,
                pw.loss
            );
        }
    }
}

/// The velocity of the tip along the flow at `x`: d/dt of (`pos`) exactly, by one dual-number
/// evaluation of the outputs along dx/dt.
fn tip_velocity(
    model: &Model,
    inputs: &Inputs,
    x: &State,
    pos: impl Fn(&Outputs<Dual>) -> [Dual; 2],
) -> [f64; 2] {
    let mut dx = [0.0; NX];
    model.rhs(0.0, x, inputs, &mut dx);
    let xd: [Dual; NX] = std::array::from_fn(|i| Dual::new(x[i], dx[i]));
    let mut ud = Inputs::<Dual>::default();
    for i in 0..N_INPUTS {
        *input_value_mut(&mut ud, i) = Dual::new(input_value(inputs, i), 0.0);
    }
    let o = model.outputs_t(0.0, &xd, &ud);
    pos(&o).map(|p| p.d)
}

/// The tip's acceleration along the flow: the central difference of its exact velocity along
/// dx/dt at the fixed state `x` (no integration error; the velocity is smooth in the state).
fn tip_acceleration_of(
    model: &Model,
    inputs: &Inputs,
    x: &State,
    pos: impl Fn(&Outputs<Dual>) -> [Dual; 2] + Copy,
) -> [f64; 2] {
    let mut dx = [0.0; NX];
    model.rhs(0.0, x, inputs, &mut dx);
    let eps = 1e-7;
    let shifted = |s: f64| -> State { std::array::from_fn(|i| x[i] + s * eps * dx[i]) };
    let vp = tip_velocity(model, inputs, &shifted(1.0), pos);
    let vm = tip_velocity(model, inputs, &shifted(-1.0), pos);
    [0, 1].map(|k| (vp[k] - vm[k]) / (2.0 * eps))
}

#[test]
fn the_accelerometer_reads_the_tips_acceleration() {
    // RPRobot: the tip's position in the ground frame (tip.x, tip.y) differentiated twice
    // along the motion, projected on the frame's x axis, is arm.a_tip, with the frame turning,
    // the slider moving out, motor 2 supplied and a tip force on.
    let mut p = with_tip(0.03);
    p.supply.mode = SupplyMode::External;
    p.rot.supply.mode = SupplyMode::External;
    let model = build::model(Variant::Robot, p).unwrap();
    let x = excited(&model);
    let inputs = Inputs {
        f_tip: 0.4,
        u: [2.0, -1.0, -1.0],
        ..Inputs::default()
    };
    let o = model.outputs(0.0, &x, &inputs);
    let a = tip_acceleration_of(&model, &inputs, &x, |o| [o.tip_x, o.tip_y]);
    let along_x = a[0] * o.phi.cos() + a[1] * o.phi.sin();
    assert!(o.a_tip.abs() > 10.0, "a test that moves: a_tip {}", o.a_tip);
    assert!(
        rel(along_x, o.a_tip) < 1e-6,
        "differentiated {along_x} vs a_tip {}",
        o.a_tip
    );
    // RPSystem: slider.a + phi(L).q'', the acceleration of slider.x + arm.w_tip.
    let mut p = with_tip(0.03);
    p.supply.mode = SupplyMode::External;
    let model = build::model(Variant::System, p).unwrap();
    let x = excited(&model);
    let o = model.outputs(0.0, &x, &inputs);
    let a = tip_acceleration_of(&model, &inputs, &x, |o| [o.x + o.w_tip, o.x]);
    assert!(rel(a[0], o.a_tip) < 1e-6, "{} vs {}", a[0], o.a_tip);
    assert!(rel(a[1], o.a) < 1e-6, "slider {} vs {}", a[1], o.a);
}

#[test]
fn the_split_drive_and_arm_carry_the_payload_and_the_tip_force() {
    // RPDrive with FlexibleArm's residual mass as its payload, coupled by the arm's base force
    // and the slider's acceleration, is RPSystem, with a tip mass and a tip force too.
    let mut p = with_tip(0.06);
    p.supply.f = 40.0;
    let arm_model = build::model(Variant::Arm, p.clone()).unwrap();
    let mut pd = p.clone();
    pd.slider.m_payload = arm_model.modal().residual_mass();
    let drive = build::model(Variant::Drive, pd).unwrap();
    let system = build::model(Variant::System, p).unwrap();
    let x = excited(&system);
    let f_tip = 0.9;
    let mut dx_sys = [0.0; NX];
    let si = Inputs {
        f_tip,
        ..Inputs::default()
    };
    system.rhs(0.01, &x, &si, &mut dx_sys);
    let arm_out = arm_model.outputs(0.01, &x, &si);
    let di = Inputs {
        force: arm_out.f_base,
        ..Inputs::default()
    };
    let mut dx_drive = [0.0; NX];
    drive.rhs(0.01, &x, &di, &mut dx_drive);
    let ai = Inputs {
        base_a: dx_drive[ix::V],
        f_tip,
        ..Inputs::default()
    };
    let mut dx_arm = [0.0; NX];
    arm_model.rhs(0.01, &x, &ai, &mut dx_arm);
    assert!(rel(dx_drive[ix::V], dx_sys[ix::V]) < 1e-12);
    for i in 0..3 {
        assert!(
            rel(dx_arm[ix::QD + i], dx_sys[ix::QD + i]) < 1e-12,
            "mode {i}"
        );
    }
    let so = system.outputs(0.01, &x, &si);
    let ao = arm_model.outputs(0.01, &x, &ai);
    assert!(rel(ao.a_tip, so.a_tip) < 1e-12);
    assert_eq!(ao.strain, so.strain);
}

#[test]
fn the_added_q_current_goes_beside_the_speed_loop_within_the_limit() {
    // Current control: the q current settles at i_q_ref + i_q_ff. Position control holding:
    // the added current's derivative of the rotor acceleration is the torque constant's. A
    // huge added current is held to the current limit.
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p.servo.control = ServoControl::Current;
    let mut sim = build::simulation(Variant::System, p.clone(), 0.0, 1e-8).unwrap();
    sim.inputs_mut().i_q_ref = 0.5;
    sim.inputs_mut().i_q_ff = 0.7;
    sim.advance_to(0.01).unwrap();
    let o = sim.outputs();
    assert!((o.i_q - 1.2).abs() < 1e-3, "i_q {}", o.i_q);
    sim.inputs_mut().i_q_ff = 1e3;
    sim.advance_to(0.02).unwrap();
    let o = sim.outputs();
    assert!(
        (o.i_q - p.servo.i_max).abs() < 1e-2 * p.servo.i_max,
        "i_q {} at the limit {}",
        o.i_q,
        p.servo.i_max
    );
    // Holding position: the added current enters u_q through the q-current PI at once.
    p.servo.control = ServoControl::Position;
    let sim = build::simulation(Variant::System, p, 0.0, 1e-8).unwrap();
    let (o, _) = sim.directional(&[0.0; NX], &{
        let mut s = [0.0; rp_fmu::model::simulation::N_INPUTS];
        s[26] = 1.0;
        s
    });
    let kp_c = sim.model.servo_gains().kp_c;
    assert!(
        rel(o.u_q.d, kp_c) < 1e-12,
        "du_q/di_q_ff {} vs K_p {kp_c}",
        o.u_q.d
    );
}
