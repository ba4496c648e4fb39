//! The whole robot (physics.md, "The rotation axis") against conservation laws, the
//! translational model it contains, the published spinning-beam numbers and its own split.

mod common;

use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::model::arm::Modal;
use rp_fmu::model::build;
use rp_fmu::model::params::MAX_MODES;
use rp_fmu::model::solver::{dop853::Dop853, Tolerance};
use rp_fmu::model::system::{ix, NOMINALS, NX};
use rp_fmu::model::{Inputs, Model, Params, State, SupplyMode, Variant};
use rp_fmu::variables::ModelKind;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Losses off, both windings shorted by zero external voltages: nothing supplies or
/// dissipates energy.
fn lossless() -> Params {
    let mut p = Params::default();
    for m in [&mut p.motor, &mut p.rot.motor] {
        m.r = 0.0;
        m.r_b = 0.0;
    }
    p.slider.r_f = 0.0;
    p.rot.r_phi = 0.0;
    p.arm.zeta = 0.0;
    p.supply.mode = SupplyMode::External;
    p.rot.supply.mode = SupplyMode::External;
    p.arm.n_modes = 4;
    p
}

/// A state with every coordinate moving: currents in both motors, the frame turning fast,
/// the slider moving outwards, the arm bent and vibrating.
fn excited(model: &Model) -> State {
    let mut x = model.initial_state();
    x[ix::I_A] = 2.0;
    x[ix::I_B] = -0.5;
    x[ix::TWIST] = 1e-3;
    x[ix::OMEGA] = 40.0;
    x[ix::X] = 0.05;
    x[ix::V] = 0.08;
    x[ix::ROT_I_A] = -1.2;
    x[ix::ROT_I_B] = 0.7;
    x[ix::PHI] = 0.3;
    x[ix::FRAME_W] = 4.0;
    x[ix::Q] = 2e-3;
    x[ix::QD] = -0.05;
    x[ix::QD + 1] = 5e-3;
    x[ix::Q + 2] = -2e-4;
    x[ix::Q + 3] = 1e-5;
    x
}

/// dE/dt along the right-hand side by a central difference of E (a polynomial in the state).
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

/// Modal::new keeps the last beam's quadrature per thread: what it returns for a beam is what
/// the quadrature gives for it, bit for bit, whichever beam came before.
#[test]
fn the_kept_quadrature_is_the_quadrature_of_the_same_beam() {
    use rp_fmu::model::params::Arm;
    let a = Arm {
        n_modes: MAX_MODES,
        ..Params::default().arm
    };
    let b = Arm {
        length: a.length * 1.25,
        ..a.clone()
    };
    let c = Arm {
        n_modes: 3,
        ..a.clone()
    };
    for (first, then) in [(&a, &b), (&b, &a), (&a, &c), (&c, &a), (&a, &a)] {
        let _ = Modal::new(first);
        let kept = Modal::new(then);
        let mut fresh = kept.clone();
        fresh.integrate(8, 20);
        if !then.stiffening {
            fresh.g = kept.g;
            fresh.h = kept.h;
        }
        assert_eq!(kept, fresh);
        assert!(kept.g[0][0] != 0.0 && kept.lambda[0] != 0.0);
    }
}

#[test]
fn the_arm_integrals_are_converged_and_symmetric() {
    let arm = Params::default().arm;
    let mut fine = Modal::new(&rp_fmu::model::params::Arm {
        n_modes: MAX_MODES,
        ..arm.clone()
    });
    let coarse = fine.clone();
    fine.integrate(16, 30);
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-13 * scale;
    for i in 0..MAX_MODES {
        assert!(close(
            coarse.lambda[i],
            fine.lambda[i],
            coarse.lambda[0].abs()
        ));
        for j in 0..MAX_MODES {
            for (c, f) in [
                (&coarse.g, &fine.g),
                (&coarse.h, &fine.h),
                (&coarse.p, &fine.p),
            ] {
                let scale = c[i][i].abs().max(c[j][j].abs());
                assert!(
                    close(c[i][j], f[i][j], scale),
                    "({i}, {j}): {} {}",
                    c[i][j],
                    f[i][j]
                );
                assert_eq!(c[i][j], c[j][i], "symmetric");
            }
        }
    }
    // The quadrature of Gamma_i = integral rho A phi_i against its closed form 2 sigma / beta.
    let m = &coarse;
    let (nodes, weights) = rp_fmu::model::arm::gauss_legendre(20);
    for i in 0..MAX_MODES {
        let half = 0.5 * m.length / 8.0;
        let mut g = 0.0;
        for k in 0..8 {
            let mid = (2 * k + 1) as f64 * half;
            for (z, w) in nodes.iter().zip(&weights) {
                g += w * half * m.rho_a * m.shape(i, mid + half * z);
            }
        }
        assert!(
            rel(g, m.gamma[i]) < 1e-13,
            "mode {}: {g} against {}",
            i + 1,
            m.gamma[i]
        );
    }
    // Mode 1 of a clamped-free beam: the Southwell coefficient of the spinning beam, lambda^2
    // grows by G_11 gamma^2 to first order, 1.1933 for a unit-mass-normalised mode.
    let g11 = m.g[0][0];
    assert!((g11 - 1.1933).abs() < 5e-4, "G_11 = {g11}");
    // The residual moments are positive and below the rigid arm's.
    assert!(m.residual_first_moment() > 0.0 && m.residual_first_moment() < m.mass * m.length / 2.0);
    assert!(m.residual_second_moment() > 0.0);
}

/// dE/dt = input power - losses at `x` with `inputs`, at three times.
fn assert_power_balance(model: &Model, x: &State, inputs: &Inputs, what: &str) {
    for t in [0.0, 0.013, 0.2] {
        let de_dt = energy_rate(model, t, x, inputs);
        let pw = model.power(t, x, inputs);
        let scale = pw.input.abs() + pw.loss.abs();
        assert!(
            (de_dt - (pw.input - pw.loss)).abs() < 1e-7 * scale,
            "{what} t = {t}: dE/dt {de_dt}, in {} loss {}",
            pw.input,
            pw.loss
        );
    }
}

#[test]
fn energy_is_conserved_without_losses_or_supply() {
    for stiffening in [true, false] {
        let mut p = lossless();
        p.arm.stiffening = stiffening;
        let model = build::model(Variant::Robot, p).unwrap();
        let x0 = excited(&model);
        let inputs = Inputs::default();
        // At the state: dE/dt = 0 to the difference's rounding.
        let e0 = model.energy(&x0);
        assert!(energy_rate(&model, 0.0, &x0, &inputs).abs() < 1e-7 * e0);
        // Along a trajectory, to the integrator's tolerance.
        let mut solver = Dop853::<NX>::new();
        let tol = Tolerance::from_nominals(1e-12, &NOMINALS);
        let (mut t, mut x, mut worst) = (0.0, x0, 0.0f64);
        for k in 1..=50 {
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
        assert!(x[ix::PHI] > 1.5, "the frame turned: phi = {}", x[ix::PHI]);
        assert!(
            worst < 1e-9,
            "stiffening {stiffening}: relative energy drift {worst:e}"
        );
    }
}

#[test]
fn power_balance_holds_in_the_equations() {
    // Losses on, both motors supplied (direct, servo and external in turn), an external
    // force on the slider: dE/dt = input - losses at any state.
    for (trans, rot) in [
        (SupplyMode::Direct, SupplyMode::Direct),
        (SupplyMode::Servo, SupplyMode::Servo),
        (SupplyMode::External, SupplyMode::Ramp),
    ] {
        let mut p = Params::default();
        p.supply.mode = trans;
        p.rot.supply.mode = rot;
        p.supply.f = 50.0;
        p.rot.supply.f = 40.0;
        let model = build::model(Variant::Robot, p).unwrap();
        let mut x = excited(&model);
        x[ix::Z_W] = 0.3;
        x[ix::ROT_Z_Q] = 2.0;
        let inputs = Inputs {
            u: [3.0, -1.0, 2.0],
            force: 3.0,
            x_ref: 0.02,
            rot_x_ref: 0.4,
            ..Inputs::default()
        };
        assert_power_balance(&model, &x, &inputs, &format!("{trans:?}/{rot:?}"));
    }
}

/// Motor 2 of RPRobot runs through the translational models' ripple code: with the flux
/// harmonics, the cogging, the load torque motor.T_load and (servo) the dead time and the
/// current sensors' errors on, the power balance still closes (the cogging energy is in E),
/// the ripple changes the motor's torque, and the load decelerates the rotor by T_load / J.
#[test]
fn motor_two_carries_the_torque_ripple_and_the_load_torque() {
    for trans in [SupplyMode::Direct, SupplyMode::Servo] {
        let mut p = Params::default();
        p.supply.mode = trans;
        p.rot.supply.mode = SupplyMode::Direct;
        p.supply.f = 50.0;
        p.rot.supply.f = 40.0;
        p.motor.psi_5 = 0.03;
        p.motor.psi_7 = 0.01;
        p.motor.t_cog = 0.013;
        p.servo.t_dead = 2e-6;
        p.servo.i_offset_a = 0.05;
        p.servo.i_gain_b = 0.02;
        assert!(p.has_ripple());
        let model = build::model(Variant::Robot, p.clone()).unwrap();
        let ideal = build::model(Variant::Robot, p.without_ripple()).unwrap();
        let mut x = excited(&model);
        x[ix::Z_W] = 0.3;
        let loaded = Inputs {
            x_ref: 0.02,
            t_load: 0.2,
            ..Inputs::default()
        };
        assert_power_balance(&model, &x, &loaded, &format!("{trans:?} with ripple"));
        let torque = |m: &Model| m.outputs(0.013, &x, &loaded).torque;
        assert!(
            (torque(&model) - torque(&ideal)).abs() > 1e-4,
            "{trans:?}: the ripple changes motor 2's torque ({} against {})",
            torque(&model),
            torque(&ideal)
        );
        let unloaded = Inputs {
            t_load: 0.0,
            ..loaded
        };
        let (mut d1, mut d0) = ([0.0; NX], [0.0; NX]);
        model.rhs(0.013, &x, &loaded, &mut d1);
        model.rhs(0.013, &x, &unloaded, &mut d0);
        let j = p.motor.j + p.screw.j;
        assert!(
            rel(d0[ix::OMEGA] - d1[ix::OMEGA], 0.2 / j) < 1e-9,
            "{trans:?}: the load torque decelerates the rotor by T_load / J"
        );
    }
}

#[test]
fn a_locked_frame_gives_the_translational_system() {
    // The rotation axis held at zero speed (supply ideal at 0 Hz): RPRobot's equations are
    // RPSystem's, computed another way; equal to rounding over a direct start and a servo move.
    for mode in [SupplyMode::Direct, SupplyMode::Servo] {
        let mut p = Params::default();
        p.supply.mode = mode;
        p.rot.supply.mode = SupplyMode::Ideal;
        p.rot.supply.f = 0.0;
        let mut robot = build::simulation(Variant::Robot, p.clone(), 0.0, 1e-8).unwrap();
        let mut system = build::simulation(Variant::System, p, 0.0, 1e-8).unwrap();
        let mut worst = [0.0f64; 3];
        let mut peak = 0.0f64;
        for k in 1..=3000 {
            let t = k as f64 * 1e-4;
            robot.advance_to(t).unwrap();
            system.advance_to(t).unwrap();
            let (a, b) = (robot.outputs(), system.outputs());
            peak = peak.max(b.w_tip.abs());
            for (w, (x, y)) in
                worst
                    .iter_mut()
                    .zip([(a.x, b.x), (a.w_tip, b.w_tip), (a.speed, b.speed)])
            {
                *w = w.max((x - y).abs());
            }
            assert_eq!(a.phi, 0.0);
            assert_eq!(a.omega_f, 0.0);
        }
        assert!(
            worst[0] < 1e-9,
            "{mode:?}: slider differs by {} m",
            worst[0]
        );
        assert!(
            worst[1] < 1e-6 * peak,
            "{mode:?}: tip differs by {} m of {peak}",
            worst[1]
        );
        assert!(
            worst[2] < 1e-6,
            "{mode:?}: speed differs by {} rad/s",
            worst[2]
        );
    }
}

#[test]
fn motor_one_pulls_the_frame_into_step() {
    // physics.md: a direct-on-line start of motor 1 alone gives 450 / 600 / 750 r/min at the
    // motor, 9 / 12 / 15 r/min at the frame.
    for (f, n_frame) in [(30.0, 9.0), (40.0, 12.0), (50.0, 15.0)] {
        let mut p = Params::default();
        p.supply.mode = SupplyMode::External;
        p.rot.supply.mode = SupplyMode::Direct;
        p.rot.supply.f = f;
        let mut sim = build::simulation(Variant::Robot, p, 0.0, 1e-6).unwrap();
        let mut mean = 0.0;
        let n = 200;
        sim.advance_to(0.8).unwrap();
        for k in 1..=n {
            sim.advance_to(0.8 + k as f64 * 1e-3).unwrap();
            mean += sim.outputs().omega_f / n as f64;
        }
        let rpm = mean * 60.0 / (2.0 * std::f64::consts::PI);
        assert!(rel(rpm, n_frame) < 0.01, "{f} Hz: frame at {rpm} r/min");
        assert!(
            rel(
                sim.outputs().rot.speed * 60.0 / (2.0 * std::f64::consts::PI),
                50.0 * n_frame
            ) < 0.03
        );
    }
}

/// The spinning-beam data of Kane, Ryan and Banerjee (1987): 10 m, A = 4e-4 m^2,
/// I = 2e-7 m^4, E = 70 GPa, rho = 3000 kg/m^3, as width x thickness (bending in the
/// thickness).
pub fn kane_beam(n_modes: usize) -> Params {
    let mut p = Params::default();
    let h = (12.0 * 2e-7 / 4e-4f64).sqrt();
    p.arm.length = 10.0;
    p.arm.thickness = h;
    p.arm.width = 4e-4 / h;
    p.arm.e = 7e10;
    p.arm.rho = 3000.0;
    p.arm.zeta = 0.0;
    p.arm.n_modes = n_modes;
    p
}

/// The KRB spin-up: w(t) = (W / T) (t - T / (2 pi) sin(2 pi t / T)) up to T = 15 s, W = 6 rad/s.
pub fn spin_up(t: f64) -> (f64, f64) {
    let (w_s, t_s) = (6.0, 15.0);
    if t >= t_s {
        return (w_s, 0.0);
    }
    let a = 2.0 * std::f64::consts::PI / t_s;
    (
        w_s / t_s * (t - (a * t).sin() / a),
        w_s / t_s * (1.0 - (a * t).cos()),
    )
}

/// Peak |tip deflection| of the lone arm spun up by its inputs base.omega and base.alpha
/// (root on the axis: no translation), over 0..t_end, integrated with the model's integrator.
fn spin_up_peak(p: Params, t_end: f64) -> (f64, f64) {
    let mut sim = build::simulation(Variant::Arm, p, 0.0, 1e-8).unwrap();
    let (mut peak, mut last) = (0.0f64, 0.0);
    let h = 0.01;
    for k in 1..=(t_end / h) as usize {
        let t0 = (k - 1) as f64 * h;
        let (w, a) = spin_up(t0);
        let inputs = sim.inputs_mut();
        inputs.base_omega = w;
        inputs.base_alpha = a;
        if sim.advance_to(k as f64 * h).is_err() {
            return (f64::INFINITY, f64::INFINITY);
        }
        last = sim.outputs().w_tip;
        peak = peak.max(last.abs());
        if !peak.is_finite() || peak > 100.0 {
            return (f64::INFINITY, f64::INFINITY);
        }
    }
    (peak, last)
}

#[test]
fn kane_spin_up_stays_bounded_only_with_stiffening() {
    // The quasi-static tip deflection of the beam at rest under the largest angular
    // acceleration of the spin-up, 0.8 rad/s^2 at t = 7.5 s (a load rho A alpha y):
    // 11 rho A alpha L^5 / (120 E I) = 0.629 m. The spinning beam stays below it (the
    // stiffening acts from the first second on) and close to it (the spin-up is slow against the
    // beam's first period, 1.7 s).
    let p = kane_beam(4);
    let (rho_a, ei) = (p.arm.rho * p.arm.width * p.arm.thickness, 7e10 * 2e-7);
    let quasi_static = 11.0 * rho_a * 0.8 * 10f64.powi(5) / (120.0 * ei);
    assert!(rel(quasi_static, 0.6286) < 1e-3);
    let (peak, last) = spin_up_peak(p, 40.0);
    assert!(
        peak < quasi_static && peak > 0.85 * quasi_static,
        "with stiffening the tip peaks at {peak} m against {quasi_static} m"
    );
    assert!(
        last.abs() < 0.01,
        "and rings within 1 cm at 6 rad/s: {last}"
    );
    // The same with one mode or six: the first mode carries it.
    for n in [1, 6] {
        let (peak_n, _) = spin_up_peak(kane_beam(n), 20.0);
        assert!(
            rel(peak_n, peak) < 0.01,
            "{n} modes: {peak_n} against {peak}"
        );
    }
    // Without the foreshortening terms the in-plane stiffness K - w^2 I turns negative above
    // w_1 = 3.8 rad/s: the deflection grows without bound.
    let mut soft = kane_beam(4);
    soft.arm.stiffening = false;
    let (peak_soft, _) = spin_up_peak(soft, 40.0);
    assert!(peak_soft > 100.0, "without stiffening: {peak_soft} m");
}

/// The model-exchange event loop from initialization on: the next event times announced.
fn announced_events(fmu: &common::Fmu) -> Vec<f64> {
    let mut got = Vec::new();
    let mut info = fmi2EventInfo::default();
    loop {
        // SAFETY: a live ME instance in event mode (after initialization or fmi2EnterEventMode).
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        if info.nextEventTimeDefined == fmi2False {
            return got;
        }
        got.push(info.nextEventTime);
        // SAFETY: the ME calling sequence: continuous time, jump to the event, event mode.
        unsafe {
            assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
            assert_eq!(fmi2SetTime(fmu.c, info.nextEventTime), fmi2OK);
            assert_eq!(fmi2EnterEventMode(fmu.c), fmi2OK);
        }
    }
}

#[test]
fn model_exchange_announces_both_axes_time_events() {
    // Both servos' trapezoids: the slider's 100 mm at 0.2 m/s, 2 m/s^2 (phases at 0.1, 0.5,
    // 0.6 s), the frame's pi/2 at 3 rad/s, 15 rad/s^2 (0.2, 0.2 + (pi/2 - 0.6) / 3, then
    // 0.2 s more); merged in time order. Then motor 1's V/f ramp ends at rot.supply.t_ramp.
    let fmu = common::Fmu::new_me(ModelKind::RpRobot);
    assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
    assert_eq!(fmu.set_int("rot.supply.mode", 5), fmi2OK);
    fmu.init();
    let cruise = (std::f64::consts::FRAC_PI_2 - 0.6) / 3.0;
    let mut want = vec![0.1, 0.5, 0.6, 0.2, 0.2 + cruise, 0.4 + cruise];
    want.sort_by(f64::total_cmp);
    let got = announced_events(&fmu);
    assert_eq!(got.len(), want.len(), "{got:?} against {want:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() < 1e-12, "{got:?} against {want:?}");
    }
    let fmu = common::Fmu::new_me(ModelKind::RpAxes);
    assert_eq!(fmu.set_int("rot.supply.mode", 2), fmi2OK);
    assert_eq!(fmu.set("rot.supply.t_ramp", 0.03), fmi2OK);
    fmu.init();
    assert_eq!(announced_events(&fmu), vec![0.03]);
}

#[test]
fn model_exchange_by_explicit_integration_matches_co_simulation() {
    // RK4 over RPRobot's ME interface at 1e-5 s against the CS FMU's error-controlled run:
    // both motors started, the frame turning, the arm ringing.
    let me = common::Fmu::new_me(ModelKind::RpRobot);
    assert_eq!(me.set_int("rot.supply.mode", 1), fmi2OK);
    me.init();
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    let nx = 28;
    let mut x = vec![0.0; nx];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(me.c, x.as_mut_ptr(), nx) },
        fmi2OK
    );
    let f = |t: f64, x: &[f64]| -> Vec<f64> {
        unsafe {
            fmi2SetTime(me.c, t);
            fmi2SetContinuousStates(me.c, x.as_ptr(), nx);
        }
        let mut dx = vec![0.0; nx];
        assert_eq!(
            unsafe { fmi2GetDerivatives(me.c, dx.as_mut_ptr(), nx) },
            fmi2OK
        );
        dx
    };
    let h = 1e-5;
    let mut t = 0.0;
    for _ in 0..20000 {
        let k1 = f(t, &x);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * h * b).collect();
        let k2 = f(t + 0.5 * h, &x2);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(a, b)| a + 0.5 * h * b).collect();
        let k3 = f(t + 0.5 * h, &x3);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(a, b)| a + h * b).collect();
        let k4 = f(t + h, &x4);
        for i in 0..nx {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += h;
        let (mut enter, mut term) = (1, 1);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(me.c, 1, &mut enter, &mut term) },
            fmi2OK
        );
    }
    unsafe { fmi2SetContinuousStates(me.c, x.as_ptr(), nx) };
    let cs = common::Fmu::new(ModelKind::RpRobot);
    assert_eq!(cs.set_int("rot.supply.mode", 1), fmi2OK);
    cs.init_tol(1e-10);
    for k in 0..200 {
        assert_eq!(cs.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    for name in [
        "motor.speed",
        "rot.motor.speed",
        "rot.omega",
        "slider.v",
        "arm.w_tip",
        "tip.y",
    ] {
        let (a, b) = (me.get(name), cs.get(name));
        assert!(
            (a - b).abs() < 1e-5 * b.abs().max(1e-3),
            "{name}: ME {a}, CS {b}"
        );
    }
    assert!(me.get("rot.omega") > 0.5, "the frame turns");
}
