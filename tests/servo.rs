//! The servo drive (supply mode `servo`): moves reach their target, the current and voltage
//! limits hold with anti-windup, each loop's measured bandwidth matches its setting, energy
//! still balances; the command's profiles and shapers against their closed forms; through the
//! C ABI, the move's time events in model exchange, a co-simulated move, and exact directional
//! derivatives.

mod common;

use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::model::build;
use rp_fmu::model::motion::{Move, Shaper};
use rp_fmu::model::scalar::Dual;
use rp_fmu::model::servo::{self, Action, Measured, Reference};
use rp_fmu::model::system::NX;
use rp_fmu::model::{
    Inputs, Model, MoveProfile, Outputs, Params, ServoControl, ShaperKind, Simulation, SupplyMode,
    Variant,
};
use rp_fmu::variables::{self, ModelKind, Slot};
use std::f64::consts::PI;

fn servo_params() -> Params {
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p
}

/// Samples of a run.
#[derive(Default)]
struct Run {
    t: Vec<f64>,
    x: Vec<f64>,
    error: Vec<f64>,
    w_tip: Vec<f64>,
    i_q_peak: f64,
    u_peak: f64,
}

fn run(variant: Variant, p: Params, t_end: f64, dt: f64) -> Run {
    let mut sim = build::simulation(variant, p, 0.0, 1e-7).unwrap();
    let mut r = Run::default();
    let n = (t_end / dt).round() as usize;
    for k in 1..=n {
        sim.advance_to(k as f64 * dt).unwrap();
        let o = sim.outputs();
        r.t.push(sim.t());
        r.x.push(o.x);
        r.error.push(o.error);
        r.w_tip.push(o.w_tip);
        r.i_q_peak = r.i_q_peak.max(o.i_d.hypot(o.i_q));
        r.u_peak = r.u_peak.max(o.u_d.hypot(o.u_q));
    }
    r
}

fn move_end(p: &Params) -> f64 {
    build::model(Variant::System, p.clone())
        .unwrap()
        .command()
        .end()
        .unwrap()
}

fn peak_after(r: &Run, y: &[f64], t0: f64) -> f64 {
    r.t.iter()
        .zip(y)
        .filter(|(t, _)| **t >= t0)
        .fold(0.0, |m, (_, v)| m.max(v.abs()))
}

#[test]
fn moves_reach_the_target_and_shaping_cuts_the_residual_vibration() {
    let mut residual = Vec::new();
    for (profile, shaper) in [
        (MoveProfile::Trapezoid, ShaperKind::None),
        (MoveProfile::SCurve, ShaperKind::None),
        (MoveProfile::Trapezoid, ShaperKind::Zv),
        (MoveProfile::Trapezoid, ShaperKind::Zvd),
    ] {
        let mut p = servo_params();
        p.servo.profile = profile;
        p.servo.shaper = shaper;
        let end = move_end(&p);
        let r = run(Variant::System, p.clone(), end + 1.0, 1e-3);
        let last = r.x.len() - 1;
        assert!(
            r.error[last].abs() < 10e-6 && (r.x[last] - p.servo.distance).abs() < 10e-6,
            "{profile:?} {shaper:?}: error {} m, position {} m",
            r.error[last],
            r.x[last]
        );
        // No overshoot worth the name: the command is followed.
        let over = r.x.iter().fold(0.0f64, |m, x| m.max(x - p.servo.distance));
        assert!(over < 0.1e-3, "{profile:?} {shaper:?}: overshoot {over} m");
        residual.push(peak_after(&r, &r.w_tip, end));
    }
    let trapezoid = residual[0];
    assert!(
        trapezoid > 1e-4,
        "the trapezoid leaves the arm ringing: {trapezoid} m"
    );
    for (name, r) in ["S-curve", "ZV", "ZVD"].iter().zip(&residual[1..]) {
        assert!(
            *r < 0.25 * trapezoid,
            "{name}: residual {r} m, trapezoid {trapezoid} m"
        );
    }
}

#[test]
fn current_limit_holds_and_the_speed_integrator_does_not_wind_up() {
    let mut p = servo_params();
    // 2 m/s^2 needs about 0.33 A of i_q; allow 0.2 A.
    p.servo.i_max = 0.2;
    let end = move_end(&p);
    let r = run(Variant::System, p.clone(), end + 1.0, 1e-4);
    assert!(
        r.i_q_peak <= 0.2 * 1.02,
        "current {} A over the 0.2 A limit",
        r.i_q_peak
    );
    assert!(
        r.i_q_peak >= 0.19,
        "the limit was reached: {} A",
        r.i_q_peak
    );
    // The slider comes in late and overshoots a little on catching up.
    let over = r.x.iter().fold(0.0f64, |m, x| m.max(x - p.servo.distance));
    assert!(over < 5e-3, "overshoot {over} m");
    let last = r.x.len() - 1;
    assert!(
        r.error[last].abs() < 10e-6,
        "final error {} m",
        r.error[last]
    );
}

#[test]
fn voltage_limit_holds_and_the_current_integrators_do_not_wind_up() {
    let mut p = servo_params();
    // u_max = 40 / sqrt 3 = 23 V is below the 30 V of back EMF at 0.2 m/s: the speed is
    // voltage-limited to about 0.15 m/s.
    p.servo.u_dc = 40.0;
    let u_max = 40.0 / 3f64.sqrt();
    let end = move_end(&p);
    let r = run(Variant::System, p.clone(), end + 1.0, 1e-4);
    assert!(
        r.u_peak <= u_max * (1.0 + 1e-12),
        "voltage {} V over {u_max} V",
        r.u_peak
    );
    assert!(
        r.u_peak >= u_max * 0.999,
        "the limit was reached: {} V",
        r.u_peak
    );
    let over = r.x.iter().fold(0.0f64, |m, x| m.max(x - p.servo.distance));
    assert!(over < 5e-3, "overshoot {over} m");
    let last = r.x.len() - 1;
    assert!(
        r.error[last].abs() < 10e-6,
        "final error {} m",
        r.error[last]
    );
}

/// z' of the controller at a fixed operating point with integrators `z`.
fn integrator_rates(model: &Model, z: [f64; 3], i_q: f64, omega: f64) -> ([f64; 3], Action<f64>) {
    let g = model.servo_gains();
    // At electrical angle 0 with i_d = 0: i_k = -i_q sin(-phi_k).
    let sin_k = [0.0, -(2.0 * PI / 3.0).sin(), (2.0 * PI / 3.0).sin()];
    let m = Measured {
        i: sin_k.map(|s| -i_q * s),
        sin_k,
        cos_k: [1.0, -0.5, -0.5],
        omega,
        theta: 0.0,
        z,
    };
    let r = Reference {
        theta: 0.5,
        omega_ff: 0.0,
        omega: 0.0,
        i_q: 0.0,
        i_q_ff: 0.0,
    };
    let a = servo::control(g, &m, &r);
    (a.dz, a)
}

#[test]
fn back_calculation_holds_the_integrators_while_a_limit_acts() {
    // A standing position error of 0.5 rad asks for far more than i_max, and a rotor at
    // 150 rad/s for more voltage than U_dc gives: with the limits acting for a long time, each
    // integrator settles where its back-calculation balances its error (K_i e = w (free -
    // limited)), so the demand stays within (K_i / w) e of the limit instead of growing as
    // K_i e t.
    let mut p = servo_params();
    p.servo.u_dc = 40.0;
    let model = build::model(Variant::Drive, p).unwrap();
    let g = model.servo_gains().clone();
    let (omega, i_q) = (150.0, 0.05);
    let mut z = [0.0; 3];
    let dt = 1e-6;
    for _ in 0..200_000 {
        let (dz, _) = integrator_rates(&model, z, i_q, omega);
        for k in 0..3 {
            z[k] += dt * dz[k];
        }
    }
    let (dz, a) = integrator_rates(&model, z, i_q, omega);
    assert!(
        dz.iter()
            .zip(&z)
            .all(|(d, z)| d.abs() * 0.01 < 1e-6 * z.abs().max(1.0)),
        "settled: {dz:?}"
    );
    let e_w = g.kp_x * 0.5 - omega;
    assert!(
        a.i_q_free.abs() > g.i_max
            && a.i_q_free.abs() - g.i_max <= (g.ki_w / g.w_s * e_w).abs() * 1.001,
        "{} A",
        a.i_q_free
    );
    assert!(
        // The current error is -i_max - i_q; K_i / w_c = R.
        a.u_free > g.u_max && a.u_free - g.u_max <= g.ki_c / g.w_c * (g.i_max + i_q) * 1.001,
        "{} V",
        a.u_free
    );
    assert!((a.u_d.hypot(a.u_q) - g.u_max).abs() < 1e-9);
}

/// Closed-loop response T(j 2 pi f) (re, im): `read` against a sine of amplitude `amp` on
/// input `input` (5 x_ref, 6 speed_ref, 7 i_q_ref), after `settle` [s], from the response's
/// Fourier coefficients at `f` over five periods (RPDrive: the loop without the arm).
fn response_at(
    p: &Params,
    input: usize,
    amp: f64,
    read: fn(&Outputs) -> f64,
    f: f64,
    settle: f64,
) -> (f64, f64) {
    let mut sim = build::simulation(Variant::Drive, p.clone(), 0.0, 1e-8).unwrap();
    let w = 2.0 * PI * f;
    let per = 40;
    let dt = 1.0 / (f * per as f64);
    let skip = (settle / dt).ceil() as usize;
    let n = 5 * per;
    let (mut a, mut b) = (0.0, 0.0);
    let set = |sim: &mut Simulation, t: f64| {
        let (s, c) = (w * t).sin_cos();
        let v = [amp * s, amp * w * c, -amp * w * w * s, -amp * w * w * w * c];
        match input {
            5 => sim.inputs_mut().x_ref = v[0],
            6 => sim.inputs_mut().speed_ref = v[0],
            _ => sim.inputs_mut().i_q_ref = v[0],
        }
        for (order, d) in v.iter().enumerate().skip(1) {
            sim.set_input_derivative(input, order, *d);
        }
    };
    set(&mut sim, 0.0);
    for k in 1..=skip + n {
        let t = k as f64 * dt;
        sim.advance_to(t).unwrap();
        set(&mut sim, t);
        if k > skip {
            let y = read(&sim.outputs());
            a += y * (w * t).sin();
            b += y * (w * t).cos();
        }
    }
    // y = A sin(w t + phi) gives a = n A cos(phi) / 2, b = n A sin(phi) / 2.
    let k = 2.0 / (n as f64 * amp);
    (a * k, b * k)
}

/// The loop's measured bandwidth [Hz], its gain crossover: where the open loop
/// L = T / (1 - T), known from the measured closed loop T of a unity-feedback loop, has
/// |L| = 1 (the frequency the tuning rules set); and the closed loop's -3 dB frequency [Hz].
fn bandwidth(
    p: &Params,
    input: usize,
    amp: f64,
    read: fn(&Outputs) -> f64,
    f_set: f64,
) -> (f64, f64) {
    let settle = |f: f64| (8.0 / f).max(12.0 / (2.0 * PI * p.servo.f_speed / 10.0));
    let open = |f: f64| {
        let (re, im) = response_at(p, input, amp, read, f, settle(f));
        re.hypot(im) / (1.0 - re).hypot(im)
    };
    let closed = |f: f64| {
        let (re, im) = response_at(p, input, amp, read, f, settle(f));
        re.hypot(im) * 2f64.sqrt()
    };
    (bisect(open, f_set), bisect(closed, f_set))
}

/// Where a decreasing `g` crosses 1, by bisection in log frequency around `f_set`.
fn bisect(g: impl Fn(f64) -> f64, f_set: f64) -> f64 {
    let (mut lo, mut hi) = (f_set / 3.0, f_set * 3.0);
    assert!(
        g(lo) > 1.0 && g(hi) < 1.0,
        "no crossing within a factor 3 of {f_set} Hz"
    );
    for _ in 0..12 {
        let mid = (lo * hi).sqrt();
        if g(mid) > 1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo * hi).sqrt()
}

#[test]
fn each_loop_bandwidth_is_within_20_percent_of_its_setting() {
    let base = servo_params();
    let mut current = base.clone();
    current.servo.control = ServoControl::Current;
    let f_c = bandwidth(&current, 7, 0.1, |o| o.i_q, base.servo.f_current);
    let mut speed = base.clone();
    speed.servo.control = ServoControl::Speed;
    let f_s = bandwidth(&speed, 6, 1.0, |o| o.speed, base.servo.f_speed);
    let mut position = base.clone();
    position.servo.profile = MoveProfile::External;
    // The bare cascade: with speed feed-forward the command passes straight through.
    position.servo.k_ff = 0.0;
    let f_p = bandwidth(
        &position,
        5,
        1e-4,
        |o| o.theta * 0.010 / (2.0 * PI),
        base.servo.f_position,
    );
    println!(
        "measured crossover (-3 dB): current {:.1} ({:.1}) Hz, set {}; speed {:.1} ({:.1}) Hz, \
         set {}; position {:.2} ({:.2}) Hz, set {}",
        f_c.0,
        f_c.1,
        base.servo.f_current,
        f_s.0,
        f_s.1,
        base.servo.f_speed,
        f_p.0,
        f_p.1,
        base.servo.f_position
    );
    let (f_c, f_s, f_p) = (f_c.0, f_s.0, f_p.0);
    for (name, got, want) in [
        ("current", f_c, base.servo.f_current),
        ("speed", f_s, base.servo.f_speed),
        ("position", f_p, base.servo.f_position),
    ] {
        assert!(
            (got / want - 1.0).abs() < 0.2,
            "{name} loop: {got} Hz against {want} Hz"
        );
    }
}

#[test]
fn power_balance_holds_exactly_in_the_servo_equations() {
    // E is quadratic in the state, so a central difference along dx/dt gives dE/dt exactly;
    // the controller's integrators store no energy.
    for variant in [Variant::System, Variant::Drive] {
        let model = build::model(variant, servo_params()).unwrap();
        let mut x = model.initial_state();
        let excited = [
            (0, 2.0),
            (1, -0.5),
            (2, 1e-3),
            (3, 40.0),
            (5, 0.05),
            (6, 3.0),
            (7, -8.0),
            (8, 0.4),
        ];
        for (i, v) in excited {
            x[i] = v;
        }
        x[rp_fmu::model::system::ix::Q] = 1e-4;
        let inputs = Inputs {
            force: 3.0,
            ..Inputs::default()
        };
        for t in [0.0, 0.05, 0.3, 0.59] {
            let mut dx = [0.0; NX];
            model.rhs(t, &x, &inputs, &mut dx);
            let eps = 1e-6;
            let (mut xp, mut xm) = (x, x);
            for i in 0..NX {
                xp[i] += eps * dx[i];
                xm[i] -= eps * dx[i];
            }
            let de_dt = (model.energy(&xp) - model.energy(&xm)) / (2.0 * eps);
            let pw = model.power(t, &x, &inputs);
            let scale = pw.input.abs() + pw.loss.abs();
            assert!(
                scale > 1.0,
                "{variant:?}: the inverter does work: {scale} W"
            );
            assert!(
                (de_dt - (pw.input - pw.loss)).abs() < 1e-8 * scale,
                "{variant:?} t={t}: dE/dt {de_dt}, in {} loss {}",
                pw.input,
                pw.loss
            );
        }
    }
}

#[test]
fn energy_balance_over_a_move_within_tolerance() {
    let p = servo_params();
    let model = build::model(Variant::System, p.clone()).unwrap();
    let mut sim = build::simulation(Variant::System, p, 0.0, 1e-9).unwrap();
    let inputs = Inputs::default();
    let dt = 1e-5;
    let (mut net, mut supplied) = (0.0, 0.0);
    let mut prev = model.power(0.0, sim.x(), &inputs);
    for k in 1..=40000 {
        sim.advance_to(k as f64 * dt).unwrap();
        let pw = model.power(sim.t(), sim.x(), &inputs);
        net += 0.5 * dt * ((prev.input - prev.loss) + (pw.input - pw.loss));
        supplied += 0.5 * dt * (prev.input.abs() + pw.input.abs());
        prev = pw;
    }
    let stored = model.energy(sim.x());
    assert!(supplied > 0.01, "the inverter did work: {supplied} J");
    assert!(
        (stored - net).abs() < 1e-4 * supplied,
        "stored {stored} J, net input {net} J, |supplied| {supplied} J"
    );
}

#[test]
fn out_of_range_servo_parameters_are_refused_with_their_name() {
    let cases = [
        (Slot::ServoFSpeed, -10.0, "servo.f_speed"),
        (Slot::ServoFCurrent, 0.0, "servo.f_current"),
        (Slot::ServoVMax, 0.0, "servo.v_max"),
        (Slot::ServoAMax, -1.0, "servo.a_max"),
        (Slot::ServoJMax, 0.0, "servo.j_max"),
        (Slot::ServoKff, 1.5, "servo.k_ff"),
        (Slot::InverterUdc, 0.0, "inverter.U_dc"),
        (Slot::ServoIMax, -2.0, "servo.i_max"),
        (Slot::ServoTStart, -0.1, "servo.t_start"),
        (Slot::ServoShaperF, -5.0, "servo.shaper_f"),
        (Slot::ServoShaper, 4.0, "servo.shaper"),
        (Slot::ServoProfile, 0.0, "servo.profile"),
        (Slot::ServoControl, 2.5, "servo.control"),
        (Slot::SupplyMode, 6.0, "supply.mode"),
    ];
    for (slot, v, name) in cases {
        let mut p = Params::default();
        let err = variables::set_parameter(ModelKind::RpSystem, &mut p, slot, v).unwrap_err();
        assert!(err.contains(name), "{name} = {v}: {err}");
        assert_eq!(
            p,
            Params::default(),
            "{name}: a refused value changes nothing"
        );
    }
    let mut p = Params::default();
    variables::set_parameter(ModelKind::RpSystem, &mut p, Slot::SupplyMode, 5.0).unwrap();
    assert_eq!(p.supply.mode, SupplyMode::Servo);
}

/// Position, speed, acceleration and jerk of a move sampled every `dt` (by differences).
fn sampled(m: &Move, dt: f64) -> (f64, f64, f64, f64) {
    let n = (m.duration() / dt).ceil() as usize + 2;
    let x: Vec<f64> = (0..=n).map(|k| m.at(k as f64 * dt).0).collect();
    let (mut v, mut a, mut j) = (0.0f64, 0.0f64, 0.0f64);
    for k in 3..x.len() {
        v = v.max(((x[k] - x[k - 1]) / dt).abs());
        a = a.max(((x[k] - 2.0 * x[k - 1] + x[k - 2]) / (dt * dt)).abs());
        j = j.max(((x[k] - 3.0 * x[k - 1] + 3.0 * x[k - 2] - x[k - 3]) / (dt * dt * dt)).abs());
    }
    (x[n], v, a, j)
}

#[test]
fn profiles_match_their_closed_forms_and_limits() {
    // 100 mm at 0.2 m/s, 2 m/s^2: T = D/v + v/a = 0.6 s; with 40 m/s^3, T = D/v + v/a + a/j.
    let t = Move::trapezoid(0.1, 0.2, 2.0);
    assert!((t.duration() - 0.6).abs() < 1e-15);
    let s = Move::s_curve(0.1, 0.2, 2.0, 40.0);
    assert!((s.duration() - 0.65).abs() < 1e-15);
    for (m, j_lim) in [(&t, f64::INFINITY), (&s, 40.0)] {
        let (end, v, a, j) = sampled(m, 1e-4);
        assert_eq!(end, 0.1);
        assert!(v <= 0.2 * (1.0 + 1e-9) && v > 0.199, "speed {v}");
        assert!(a <= 2.0 * 1.001 && a > 1.99, "acceleration {a}");
        if j_lim.is_finite() {
            assert!(j <= j_lim * 1.001 && j > 39.0, "jerk {j}");
        }
        let (x, v) = m.at(m.duration() / 2.0);
        assert!(
            (x - 0.05).abs() < 1e-15 && (v - 0.2).abs() < 1e-15,
            "midpoint {x} {v}"
        );
    }
    // Short moves lower the speed (and for the S-curve the acceleration) to fit the distance.
    let tri = Move::trapezoid(0.01, 0.2, 2.0);
    assert!((tri.duration() - 2.0 * (0.01f64 / 2.0).sqrt()).abs() < 1e-15);
    for m in [
        Move::s_curve(0.01, 0.2, 2.0, 40.0),
        Move::s_curve(0.001, 0.2, 2.0, 40.0),
    ] {
        let (end, v, a, j) = sampled(&m, 1e-5);
        assert_eq!(end, m.at(1e9).0);
        assert!(
            v <= 0.2 && a <= 2.0 * 1.001 && j <= 40.0 * 1.001,
            "{v} {a} {j}"
        );
    }
    let back = Move::s_curve(-0.05, 0.2, 2.0, 40.0);
    assert_eq!(back.at(10.0).0, -0.05);
}

/// Residual vibration of a shaper's impulse train on a mode (f [Hz], zeta), relative to one
/// unit impulse (the "percentage vibration" of input-shaping texts).
fn residual(s: &Shaper, f: f64, zeta: f64) -> f64 {
    let w = 2.0 * PI * f;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let t_n = s.delay[s.n - 1];
    let (mut c, mut sn) = (0.0, 0.0);
    for k in 0..s.n {
        let e = (zeta * w * (s.delay[k] - t_n)).exp();
        c += s.weight[k] * e * (wd * s.delay[k]).cos();
        sn += s.weight[k] * e * (wd * s.delay[k]).sin();
    }
    c.hypot(sn)
}

#[test]
fn shapers_cancel_the_tuned_mode_and_zvd_is_robust() {
    let (f, zeta) = (18.6, 0.01);
    let zv = Shaper::new(ShaperKind::Zv, f, zeta);
    let zvd = Shaper::new(ShaperKind::Zvd, f, zeta);
    for s in [&zv, &zvd] {
        assert!((s.weight[..s.n].iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(residual(s, f, zeta) < 1e-12);
    }
    // Half the damped period between impulses.
    let t2 = 0.5 / (f * (1.0 - zeta * zeta).sqrt());
    assert!((zv.delay[1] - t2).abs() < 1e-15 && (zvd.delay[2] - 2.0 * t2).abs() < 1e-15);
    for off in [0.8, 1.2] {
        let (a, b) = (residual(&zv, f * off, zeta), residual(&zvd, f * off, zeta));
        // ZVD leaves under 10 % where ZV leaves 30 % (physics.md's "about +-20 % for 5 %" is
        // optimistic: 5 % is reached at about +-15 %).
        assert!(b < 0.1 && b < a / 3.0, "at {off} f: ZV {a}, ZVD {b}");
    }
}

#[test]
fn the_moves_phase_boundaries_are_the_time_events() {
    let mut p = servo_params();
    p.servo.t_start = 0.1;
    let model = build::model(Variant::System, p.clone()).unwrap();
    let mut events = vec![];
    let mut t = 0.0;
    while let Some(e) = model.next_time_event(t) {
        events.push(e);
        t = e;
    }
    assert_eq!(events, vec![0.1, 0.1 + 0.1, 0.1 + 0.5, 0.1 + 0.6]);
    p.servo.shaper = ShaperKind::Zv;
    let model = build::model(Variant::System, p).unwrap();
    let t2 = model.command().shaper.delay[1];
    let mut t = 0.0;
    let mut n = 0;
    while let Some(e) = model.next_time_event(t) {
        assert!(e > t);
        t = e;
        n += 1;
    }
    assert_eq!(n, 8, "two copies of four boundaries");
    assert!((t - (0.7 + t2)).abs() < 1e-12, "last event {t}");
    // The servo's shaper is tuned to the arm's first clamped-free mode.
    assert!((model.command().shaper_frequency - model.modal().frequency_hz(0)).abs() < 1e-12);
}

#[test]
fn model_exchange_announces_the_moves_phase_boundaries_as_time_events() {
    let fmu = common::Fmu::new_me(ModelKind::RpSystem);
    assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
    assert_eq!(fmu.set_int("servo.shaper", 2), fmi2OK);
    assert_eq!(fmu.set("servo.t_start", 0.05), fmi2OK);
    fmu.init();
    let t2 = 0.5 / (fmu.get("servo.f_shaper") * (1.0f64 - 0.01 * 0.01).sqrt());
    let mut want: Vec<f64> = [0.0, 0.1, 0.5, 0.6]
        .iter()
        .flat_map(|b| [0.05 + b, 0.05 + t2 + b])
        .collect();
    want.sort_by(f64::total_cmp);
    let mut got = Vec::new();
    let mut info = fmi2EventInfo::default();
    loop {
        // SAFETY: a live ME instance in event mode (after initialization or fmi2EnterEventMode).
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        if info.nextEventTimeDefined == fmi2False {
            break;
        }
        got.push(info.nextEventTime);
        // SAFETY: the ME calling sequence: continuous time, jump to the event, event mode.
        unsafe {
            assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), fmi2OK);
            assert_eq!(fmi2SetTime(fmu.c, info.nextEventTime), fmi2OK);
            assert_eq!(fmi2EnterEventMode(fmu.c), fmi2OK);
        }
    }
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() < 1e-12, "{got:?} against {want:?}");
    }
}

#[test]
fn a_move_through_the_c_abi_reaches_the_target_and_restores_bit_for_bit() {
    let fmu = common::Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
    assert_eq!(fmu.set_int("servo.profile", 3), fmi2OK);
    fmu.init();
    let h = 1e-3;
    for k in 0..300 {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
    }
    let s = common::get_state(&fmu);
    let run = |fmu: &common::Fmu| {
        for k in 300..1200 {
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
        }
        [
            "slider.x",
            "servo.error",
            "arm.w_tip",
            "motor.i_q",
            "servo.z_w",
        ]
        .map(|n| fmu.get(n))
    };
    let first = run(&fmu);
    // SAFETY: a state this instance handed out and has not freed.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
    let again = run(&fmu);
    assert_eq!(first.map(f64::to_bits), again.map(f64::to_bits));
    assert!(
        (first[0] - 0.1).abs() < 10e-6 && first[1].abs() < 10e-6,
        "{first:?}"
    );
    common::free_state(&fmu, s);
}

#[test]
fn directional_derivatives_are_exact_in_the_servo_mode() {
    // Against central differences of the right-hand side, with the voltage limit acting and
    // not, in each control mode (the limits are exact min/max on duals: away from their kinks
    // the derivative is the one of the branch taken).
    for (u_dc, control) in [
        (300.0, ServoControl::Position),
        (20.0, ServoControl::Position),
        (300.0, ServoControl::Speed),
        (20.0, ServoControl::Current),
    ] {
        let mut p = servo_params();
        p.servo.u_dc = u_dc;
        p.servo.control = control;
        p.servo.profile = MoveProfile::External;
        let mut sim = build::simulation(Variant::System, p, 0.2, 1e-6).unwrap();
        let excited = [0.4, -0.3, 2e-4, 30.0, 0.02, 0.04, 4.0, -3.0, 0.1];
        sim.x_mut()[..9].copy_from_slice(&excited);
        sim.inputs_mut().x_ref = 0.021;
        sim.inputs_mut().speed_ref = 25.0;
        sim.inputs_mut().i_q_ref = 0.3;
        for i in 0..NX {
            let mut seed = [0.0; NX];
            seed[i] = 1.0;
            let (_, dx) = sim.directional(&seed, &[0.0; rp_fmu::model::simulation::N_INPUTS]);
            let eps = 1e-7 * rp_fmu::model::system::NOMINALS[i];
            let (mut xp, mut xm) = (*sim.x(), *sim.x());
            xp[i] += eps;
            xm[i] -= eps;
            let (mut fp, mut fm) = ([0.0; NX], [0.0; NX]);
            sim.model.rhs(sim.t(), &xp, sim.inputs(), &mut fp);
            sim.model.rhs(sim.t(), &xm, sim.inputs(), &mut fm);
            for k in 0..NX {
                let fd = (fp[k] - fm[k]) / (2.0 * eps);
                let exact: Dual = dx[k];
                let scale = exact.d.abs().max(fd.abs()).max(1e-6);
                assert!(
                    (exact.d - fd).abs() < 1e-5 * scale,
                    "{control:?} U_dc {u_dc}: d der[{k}] / dx[{i}]: exact {}, central {fd}",
                    exact.d
                );
            }
        }
    }
}

#[test]
fn gains_follow_the_textbook_rules_of_physics_md() {
    // physics.md, "Servo drive and input shaping": K_p = L_s w_c, K_i = R w_c; K_p = J w_s / K_t
    // with K_t = 1.5 p psi_f, K_i = K_p w_s / 10 (within its w_s / 4 to w_s / 10); K_p = w_p;
    // the inverter's reach U_dc / sqrt 3. RPSystem: J = J_m + J_b + (m_s + m_arm) (lead / 2 pi)^2.
    let p = servo_params();
    let model = build::model(Variant::System, p.clone()).unwrap();
    let g = model.servo_gains();
    let k_t = 1.5 * 4.0 * 0.0589;
    let lead = 0.010 / (2.0 * PI);
    let j = 0.67e-4 + 1.56e-5 + (1.5 + model.modal().mass) * lead * lead;
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12 * b.abs();
    assert!(close(p.torque_constant(), k_t));
    assert!(close(g.kp_c, 5e-3 * 2.0 * PI * 1000.0), "{}", g.kp_c);
    assert!(close(g.ki_c, 1.2 * 2.0 * PI * 1000.0));
    assert!(close(g.kp_w, j * 2.0 * PI * 100.0 / k_t), "{}", g.kp_w);
    assert!(close(g.ki_w, g.kp_w * 2.0 * PI * 100.0 / 10.0));
    assert!(close(g.kp_x, 2.0 * PI * 10.0));
    assert!(close(g.u_max, 300.0 / 3f64.sqrt()));
    // The numbers the README quotes.
    assert!((g.kp_c - 31.42).abs() < 0.01 && (g.ki_c - 7540.0).abs() < 1.0);
    assert!((g.kp_w - 0.1543).abs() < 1e-4 && (g.ki_w - 9.69).abs() < 0.01);
    // Each loop at least 4 x slower than the one inside it, as the rules want.
    assert!(
        p.servo.f_current >= 4.0 * p.servo.f_speed && p.servo.f_speed >= 4.0 * p.servo.f_position
    );
}

/// [`response_at`] through RPDrive's co-simulation interface: the command set at each
/// communication point with its first three time derivatives (canInterpolateInputs), the
/// response read with fmi2GetReal.
fn fmu_response_at(
    control: i32,
    command: &str,
    response: Reader,
    amp: f64,
    f: f64,
    settle: f64,
) -> (f64, f64) {
    let fmu = common::Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("supply.mode", 5), fmi2OK);
    assert_eq!(fmu.set_int("servo.control", control), fmi2OK);
    if control == 1 {
        assert_eq!(fmu.set_int("servo.profile", 1), fmi2OK);
        assert_eq!(fmu.set("servo.k_ff", 0.0), fmi2OK);
    }
    fmu.init_tol(1e-8);
    let vr = fmu.vr(command);
    let w = 2.0 * PI * f;
    let per = 40;
    let dt = 1.0 / (f * per as f64);
    let skip = (settle / dt).ceil() as usize;
    let n = 5 * per;
    let set = |t: f64| {
        let (s, c) = (w * t).sin_cos();
        let d = [amp * w * c, -amp * w * w * s, -amp * w * w * w * c];
        assert_eq!(fmu.set(command, amp * s), fmi2OK);
        for (k, v) in d.iter().enumerate() {
            let order = k as i32 + 1;
            // SAFETY: one value reference, order and value, as the FMI contract wants.
            assert_eq!(
                unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &order, v) },
                fmi2OK
            );
        }
    };
    set(0.0);
    let (mut a, mut b) = (0.0, 0.0);
    for k in 1..=skip + n {
        assert_eq!(fmu.step((k - 1) as f64 * dt, dt), fmi2OK);
        let t = k as f64 * dt;
        set(t);
        if k > skip {
            let y = response(&fmu);
            a += y * (w * t).sin();
            b += y * (w * t).cos();
        }
    }
    let k = 2.0 / (n as f64 * amp);
    (a * k, b * k)
}

/// Reads a loop's response from an instance.
type Reader = fn(&common::Fmu) -> f64;

#[test]
fn each_loop_bandwidth_measured_through_the_fmu_is_within_20_percent() {
    let p = servo_params();
    let settle = |f: f64| (8.0 / f).max(12.0 / (2.0 * PI * p.servo.f_speed / 10.0));
    let cases: [(&str, i32, &str, Reader, f64, f64); 3] = [
        (
            "current",
            3,
            "servo.i_q_ref",
            |m| m.get("motor.i_q"),
            0.1,
            p.servo.f_current,
        ),
        (
            "speed",
            2,
            "servo.speed_ref",
            |m| m.get("motor.speed"),
            1.0,
            p.servo.f_speed,
        ),
        (
            "position",
            1,
            "servo.x_ref",
            |m| m.get("motor.theta") * 0.010 / (2.0 * PI),
            1e-4,
            p.servo.f_position,
        ),
    ];
    for (name, control, command, response, amp, f_set) in cases {
        let crossover = bisect(
            |f| {
                let (re, im) = fmu_response_at(control, command, response, amp, f, settle(f));
                re.hypot(im) / (1.0 - re).hypot(im)
            },
            f_set,
        );
        println!("{name} loop through the FMU: crossover {crossover:.2} Hz, set {f_set} Hz");
        assert!(
            (crossover / f_set - 1.0).abs() < 0.2,
            "{name}: {crossover} Hz"
        );
    }
}
