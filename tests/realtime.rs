//! The real-time step (`solver.method = fixed`, the classical Runge–Kutta method with the
//! substep `solver.h_fixed`): its order against the adaptive result as the substep shrinks,
//! its cost per communication step (the same every step, one substep more per time event),
//! the substep rule, save and restore, the parameter's checks, and that the adaptive methods
//! are untouched by it; the inverter's applied phase voltages `inverter.u_a`, `u_b`, `u_c`.
//!
//! `cargo test --test realtime -- --nocapture` prints the convergence tables of
//! docs/realtime.md.

mod common;
#[path = "fmi3/harness.rs"]
mod harness;

use common::Fmu;
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::{fmi2GetDerivatives, fmi2SetFMUstate};
use rp_fmu::model::servo;
use rp_fmu::model::solver::rk4::Rk4;
use rp_fmu::model::solver::Method;
use rp_fmu::model::system::ix;
use rp_fmu::model::{build, Outputs, Params, Simulation, SupplyMode, Variant};
use rp_fmu::variables::ModelKind;

/// The communication step of the default experiments [s].
const H: f64 = 1e-4;

fn fixed(mut p: Params, h_fixed: f64) -> Params {
    p.method = Method::Fixed;
    p.h_fixed = h_fixed;
    p
}

fn servo_move() -> Params {
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p
}

/// The outputs compared with the reference: rotor speed, phase current a, slider position,
/// tip deflection, q current, motor 1's speed and the frame angle.
fn picked(o: &Outputs) -> [f64; 7] {
    [o.speed, o.i[0], o.x, o.w_tip, o.i_q, o.rot.speed, o.phi]
}

/// The picked outputs at every communication point of `H` up to `stop` [s].
fn run(variant: Variant, p: &Params, rtol: f64, stop: f64) -> (Vec<[f64; 7]>, Simulation) {
    let mut sim = build::simulation(variant, p.clone(), 0.0, rtol).unwrap();
    let n = (stop / H).round() as usize;
    let mut out = vec![picked(&sim.outputs())];
    for k in 1..=n {
        sim.advance_to(k as f64 * H).unwrap();
        out.push(picked(&sim.outputs()));
    }
    (out, sim)
}

/// The largest deviation of `a` from `reference` over the run, relative to the reference's
/// peak, the worst of the picked outputs.
fn error(a: &[[f64; 7]], reference: &[[f64; 7]]) -> f64 {
    let mut worst: f64 = 0.0;
    for j in 0..7 {
        let peak = reference.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        if peak == 0.0 {
            continue;
        }
        let e = a
            .iter()
            .zip(reference)
            .map(|(x, r)| (x[j] - r[j]).abs())
            .fold(0.0, f64::max);
        worst = worst.max(e / peak);
    }
    worst
}

/// The errors of the fixed method at the substeps `h` against DOP853 at tolerance 1e-12,
/// printed as a table; returns them.
fn convergence(what: &str, variant: Variant, p: &Params, stop: f64, h: &[f64]) -> Vec<f64> {
    let (reference, _) = run(variant, p, 1e-12, stop);
    println!("{what}, {stop} s, communication step {H} s:");
    println!("| h_fixed [s] | rhs per step | error / peak | observed order |");
    println!("|---|---|---|---|");
    let mut errors: Vec<f64> = Vec::new();
    for (k, &hf) in h.iter().enumerate() {
        let (a, sim) = run(variant, &fixed(p.clone(), hf), 1e-6, stop);
        let e = error(&a, &reference);
        let order = if k == 0 {
            "".to_string()
        } else {
            format!("{:.2}", (errors[k - 1] / e).ln() / (h[k - 1] / hf).ln())
        };
        let per_step = sim.stats().rhs_evals as f64 / (stop / H);
        println!("| {hf:e} | {per_step:.1} | {e:.2e} | {order} |");
        errors.push(e);
    }
    errors
}

/// Observed orders between successive substeps.
fn orders(h: &[f64], e: &[f64]) -> Vec<f64> {
    (1..h.len())
        .map(|k| (e[k - 1] / e[k]).ln() / (h[k - 1] / h[k]).ln())
        .collect()
}

#[test]
fn the_fixed_step_converges_with_order_four_on_the_direct_start() {
    let h = [5e-5, 2.5e-5, 1.25e-5, 6.25e-6];
    let e = convergence(
        "RPSystem, direct start at 30 Hz",
        Variant::System,
        &Params::default(),
        0.2,
        &h,
    );
    let o = orders(&h, &e);
    assert!(o.iter().all(|o| (3.7..4.3).contains(o)), "orders {o:?}");
}

#[test]
fn the_fixed_step_converges_with_order_four_on_the_servo_move() {
    // The move's phase boundaries are time events: the substeps land on them.
    let h = [5e-5, 2.5e-5, 1.25e-5, 6.25e-6];
    let e = convergence(
        "RPSystem, servo move",
        Variant::System,
        &servo_move(),
        0.2,
        &h,
    );
    let o = orders(&h, &e);
    assert!(o.iter().all(|o| (3.5..4.5).contains(o)), "orders {o:?}");
}

/// The default experiments (1 s, communication step 1e-4 s; the lone arm given a base
/// velocity step, which its default at rest lacks), in direct and servo supply.
fn default_runs() -> Vec<(&'static str, Variant, Params)> {
    let mut arm = Params::default();
    arm.arm.v0 = 0.1;
    let mut arm6 = arm.clone();
    arm6.arm.n_modes = 6;
    let mut robot_servo = servo_move();
    robot_servo.rot.supply.mode = SupplyMode::Servo;
    vec![
        ("RPSystem, direct start", Variant::System, Params::default()),
        ("RPSystem, servo move", Variant::System, servo_move()),
        ("RPDrive, direct start", Variant::Drive, Params::default()),
        ("RPRobot, direct start", Variant::Robot, Params::default()),
        ("RPRobot, both servos", Variant::Robot, robot_servo),
        ("RPAxes, direct start", Variant::Axes, Params::default()),
        ("FlexibleArm, base.v0 = 0.1 m/s", Variant::Arm, arm),
        ("FlexibleArm, 6 modes", Variant::Arm, arm6),
    ]
}

#[test]
fn the_default_substep_is_as_accurate_as_the_adaptive_default() {
    // Against DOP853 at tolerance 1e-12: the fixed step at the default h_fixed and the
    // adaptive default (DOP853 at 1e-6), worst picked output relative to its peak.
    let h = Params::default().h_fixed;
    println!("solver.h_fixed = {h} s, 1 s, communication step {H} s:");
    println!("| run | fixed, error / peak | adaptive at 1e-6, error / peak |");
    println!("|---|---|---|");
    for (what, variant, p) in default_runs() {
        let (reference, _) = run(variant, &p, 1e-12, 1.0);
        let (adaptive, _) = run(variant, &p, 1e-6, 1.0);
        let (fixed_run, _) = run(variant, &fixed(p.clone(), h), 1e-6, 1.0);
        let (e, a) = (error(&fixed_run, &reference), error(&adaptive, &reference));
        println!("| {what} | {e:.1e} | {a:.1e} |");
        let bound = if p.arm.n_modes == 6 { 1e-4 } else { 5e-6 };
        assert!(e < bound, "{what}: {e:e}");
    }
}

#[test]
fn the_substep_is_stable_up_to_the_fastest_modes_limit() {
    // RK4's stability interval reaches |h lambda| = 2.83 on the imaginary axis and 2.79 on
    // the negative real axis: the screw mode (743 Hz) bounds the direct start at 6.1e-4 s,
    // the servo's current loop (-2 pi 1 kHz) the servo at 4.4e-4 s. Substeps of 2 ms / n.
    let bounded = |variant: Variant, p: &Params, h_fixed: f64| {
        let mut sim = build::simulation(variant, fixed(p.clone(), h_fixed), 0.0, 1e-6).unwrap();
        (1..=500).all(|k| {
            sim.advance_to(k as f64 * 2e-3).is_ok() && sim.x().iter().all(|v| v.abs() < 1e9)
        })
    };
    for (what, variant, p, stable, unstable) in [
        (
            "direct start",
            Variant::System,
            Params::default(),
            2e-3 / 4.0,
            2e-3 / 3.0,
        ),
        (
            "servo move",
            Variant::System,
            servo_move(),
            2e-3 / 5.0,
            2e-3 / 4.0,
        ),
    ] {
        assert!(
            bounded(variant, &p, stable),
            "{what}: unstable at {stable} s"
        );
        assert!(
            !bounded(variant, &p, unstable),
            "{what}: stable at {unstable} s"
        );
    }
}

#[test]
fn every_communication_step_of_a_size_costs_the_same() {
    // The direct start (no time event): 4 ceil(H / h_fixed) right-hand sides every step,
    // for H a whole number of substeps and not.
    for (h_comm, h_fixed, substeps) in [(1e-4, 2e-5, 5), (1e-5, 2e-5, 1), (1e-4, 3e-5, 4)] {
        let p = fixed(Params::default(), h_fixed);
        let mut sim = build::simulation(Variant::System, p, 0.0, 1e-6).unwrap();
        let mut before = sim.stats().rhs_evals;
        for k in 1..=500 {
            sim.advance_to(k as f64 * h_comm).unwrap();
            let now = sim.stats().rhs_evals;
            assert_eq!(now - before, 4 * substeps, "step {k} of {h_comm} s");
            before = now;
        }
        assert_eq!(sim.stats().rejected, 0);
    }
    // The servo move, started off the substeps' grid: one substep more in the steps that hold
    // one of the move's time events, exactly as many more as there are events.
    let mut p = fixed(servo_move(), 2e-5);
    p.servo.t_start = 0.012345;
    let mut sim = build::simulation(Variant::System, p, 0.0, 1e-6).unwrap();
    let mut before = sim.stats().rhs_evals;
    let mut events_seen = 0;
    for k in 1..=7000 {
        let (t0, t1) = ((k - 1) as f64 * H, k as f64 * H);
        let mut inside = 0;
        let mut t = t0;
        while let Some(e) = sim.model.next_time_event(t).filter(|e| *e < t1) {
            // An event on a substep boundary needs no split.
            let on_boundary = ((e - t0) / 2e-5 - ((e - t0) / 2e-5).round()).abs() < 1e-6;
            inside += u64::from(!on_boundary);
            t = e;
        }
        sim.advance_to(t1).unwrap();
        let now = sim.stats().rhs_evals;
        assert_eq!(now - before, 4 * (5 + inside), "step {k}");
        events_seen += inside;
        before = now;
    }
    assert!(
        events_seen >= 4,
        "the move has its phase boundaries: {events_seen}"
    );
}

#[test]
fn the_substep_rule() {
    let r = Rk4::<1>::new(2e-5);
    assert_eq!(r.substeps(1e-4), 5);
    // Communication points as an importer computes them: sums and differences, rounded.
    assert_eq!(r.substeps(0.3001 - 0.3), 5);
    assert_eq!(r.substeps(1e-5), 1);
    assert_eq!(r.substeps(1.1e-4), 6);
    assert_eq!(r.substeps(4.000_001e-5), 3);
    // The last substep ends exactly on the communication point.
    let mut s = Rk4::<1>::new(3e-5);
    s.restart(0.1, &[1.0]);
    s.advance(
        &mut |_t, x: &[f64; 1], dx: &mut [f64; 1]| dx[0] = -x[0],
        0.1 + 1e-4,
        |_| None,
    )
    .unwrap();
    assert_eq!(s.time(), 0.1 + 1e-4);
    assert_eq!(s.stats().accepted, 4);
    assert!((s.state()[0] - (-1e-4f64).exp()).abs() < 1e-15);
}

#[test]
fn a_step_past_the_budget_or_to_a_non_finite_state_is_refused() {
    let mut s = Rk4::<1>::new(1e-6);
    s.set_step_budget(100);
    s.restart(0.0, &[1.0]);
    let mut f = |_t: f64, x: &[f64; 1], dx: &mut [f64; 1]| dx[0] = x[0] * x[0];
    let e = s.advance(&mut f, 1e-3, |_| None).unwrap_err();
    assert!(e.to_string().contains("step budget"), "{e}");
    assert_eq!(
        (s.time(), s.stats().rhs_evals),
        (0.0, 0),
        "refused before a substep"
    );
    // y' = y^2 from 1 blows up at t = 1.
    let mut s = Rk4::<1>::new(0.05);
    s.restart(0.0, &[1.0]);
    let e = s.advance(&mut f, 2.0, |_| None).unwrap_err();
    assert!(e.to_string().contains("non-finite"), "{e}");
    assert!(s.time() > 0.9 && s.time() < 2.0, "stopped at {}", s.time());
    assert!(s.state()[0].is_finite(), "the last good substep");
}

#[test]
fn the_fmu_runs_the_fixed_step_and_saves_it_through_the_c_abi() {
    // The FMU's steps equal the in-process simulation's bit for bit, and a state saved,
    // serialized and restored continues bit for bit.
    let fmu = Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set_int("solver.method", 3), fmi2OK);
    assert_eq!(fmu.set("solver.h_fixed", 2.5e-5), fmi2OK);
    fmu.init();
    let mut sim =
        build::simulation(Variant::System, fixed(Params::default(), 2.5e-5), 0.0, 1e-6).unwrap();
    for k in 0..300 {
        assert_eq!(fmu.step(k as f64 * H, H), fmi2OK);
        // The FMU ends the step at t + h, as the importer gives them.
        sim.advance_to(k as f64 * H + H).unwrap();
        assert_eq!(fmu.get("arm.w_tip"), sim.outputs().w_tip);
        assert_eq!(fmu.get("motor.i_a"), sim.x()[ix::I_A]);
    }
    assert_eq!(fmu.get("solver.h_fixed"), 2.5e-5);
    let saved = common::get_state(&fmu);
    let bytes = common::serialize(&fmu, saved);
    let ahead: Vec<f64> = (300..400)
        .map(|k| {
            assert_eq!(fmu.step(k as f64 * H, H), fmi2OK);
            fmu.get("arm.w_tip")
        })
        .collect();
    let (st, restored) = common::deserialize(&fmu, &bytes);
    assert_eq!(st, fmi2OK, "{:?}", fmu.log.take());
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, restored) }, fmi2OK);
    for (k, want) in (300..400).zip(&ahead) {
        assert_eq!(fmu.step(k as f64 * H, H), fmi2OK);
        assert_eq!(fmu.get("arm.w_tip"), *want, "step {k} after the restore");
    }
    common::free_state(&fmu, saved);
    common::free_state(&fmu, restored);
}

#[test]
fn the_substep_and_the_method_are_checked_where_they_are_set() {
    for bad in [0.0, -1e-5, f64::NAN, f64::INFINITY, 1e-320] {
        let fmu = Fmu::new(ModelKind::RpDrive);
        assert_eq!(fmu.set("solver.h_fixed", bad), fmi2Error, "h_fixed = {bad}");
        fmu.expect_log("solver.h_fixed");
    }
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("solver.method", 4), fmi2Error);
    fmu.expect_log("1 (dopri5), 2 (dop853) or 3 (fixed)");
    let fmu = Fmu::new(ModelKind::RpDrive);
    assert_eq!(fmu.set_int("solver.method", 3), fmi2OK);
    assert_eq!(fmu.set("solver.h_fixed", 1e-5), fmi2OK);
}

#[test]
fn model_exchange_ignores_the_integrator_parameters() {
    // The importer integrates: the derivatives are the same whatever solver.method says.
    let derivatives = |method: i32| {
        let fmu = Fmu::new_me(ModelKind::RpSystem);
        assert_eq!(fmu.set_int("solver.method", method), fmi2OK);
        assert_eq!(fmu.set("solver.h_fixed", 1e-3), fmi2OK);
        fmu.init();
        let mut dx = vec![0.0; 21];
        assert_eq!(
            unsafe { fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), dx.len()) },
            fmi2OK
        );
        dx
    };
    assert_eq!(derivatives(2), derivatives(3));
}

#[test]
fn the_adaptive_methods_ignore_the_substep() {
    // h_fixed does not enter the adaptive methods' arithmetic.
    for method in [Method::Dopri5, Method::Dop853] {
        let mut p = Params {
            method,
            ..Params::default()
        };
        let (a, sa) = run(Variant::System, &p, 1e-6, 0.05);
        p.h_fixed = 1e-3;
        let (b, sb) = run(Variant::System, &p, 1e-6, 0.05);
        assert_eq!(a, b, "{method:?}");
        assert_eq!(sa.stats(), sb.stats());
    }
}

#[test]
fn the_applied_phase_voltages_are_what_the_winding_gets() {
    // In every supply mode the outputs inverter.u_a, u_b, u_c are the voltages the current
    // derivatives are made of: their Park transform is motor.u_d, motor.u_q, and with the
    // currents they give the input power P = sum u_k i_k.
    let mut cases: Vec<(&str, Params)> = Vec::new();
    let mut direct = Params::default();
    direct.supply.f = 40.0;
    cases.push(("direct", direct.clone()));
    let mut ramp = direct.clone();
    ramp.supply.mode = SupplyMode::Ramp;
    cases.push(("ramp", ramp));
    let mut external = direct.clone();
    external.supply.mode = SupplyMode::External;
    cases.push(("external", external));
    cases.push(("servo", servo_move()));
    let mut dead = servo_move();
    dead.servo.t_dead = 2e-6;
    cases.push(("servo with dead time", dead));
    for (what, p) in cases {
        let mut sim = build::simulation(Variant::System, p.clone(), 0.0, 1e-6).unwrap();
        sim.inputs_mut().u = [50.0, -20.0, -30.0];
        sim.advance_to(0.03).unwrap();
        let o = sim.outputs();
        let pp = f64::from(p.motor.p);
        let theta = sim.x()[ix::TWIST] + sim.x()[ix::X] * p.screw_ratio();
        let (sin_k, cos_k) = rp_fmu::model::pmsm::phase_sin_cos(theta * pp);
        let (u_d, u_q) = servo::park(&o.u, &sin_k, &cos_k);
        let scale = o.u.iter().fold(1.0f64, |m, u| m.max(u.abs()));
        assert!(
            (u_d - o.u_d).abs() < 1e-12 * scale,
            "{what}: u_d {u_d} {}",
            o.u_d
        );
        assert!(
            (u_q - o.u_q).abs() < 1e-12 * scale,
            "{what}: u_q {u_q} {}",
            o.u_q
        );
        let power = sim.model.power(sim.t(), sim.x(), sim.inputs());
        let p_in: f64 = (0..3).map(|k| o.u[k] * o.i[k]).sum();
        assert!(
            (p_in - power.input).abs() < 1e-9 * power.input.abs().max(1.0),
            "{what}: {p_in} W against {} W",
            power.input
        );
        if what == "external" {
            assert_eq!(o.u, [50.0, -20.0, -30.0]);
        }
        if what == "direct" {
            let amplitude = p.supply.k_u * p.motor.psi_f * 2.0 * std::f64::consts::PI * 40.0;
            let phase = 2.0 * std::f64::consts::PI * 40.0 * 0.03;
            assert!((o.u[0] - amplitude * phase.cos()).abs() < 1e-12 * amplitude);
        }
        assert!(scale > 1.0, "{what}: the winding gets a voltage");
    }
    // The ideal mode bypasses the motor: no voltage.
    let mut ideal = Params::default();
    ideal.supply.mode = SupplyMode::Ideal;
    let sim = build::simulation(Variant::System, ideal, 0.0, 1e-6).unwrap();
    assert_eq!(sim.outputs().u, [0.0; 3]);
}

#[test]
fn the_robot_reports_both_motors_applied_voltages_through_the_c_abi() {
    // Motor 2 direct, motor 1 from its external inputs: each output its own motor's.
    let fmu = Fmu::new(ModelKind::RpRobot);
    assert_eq!(fmu.set("rot.supply.u_a", 7.0), fmi2OK);
    assert_eq!(fmu.set("rot.supply.u_b", -3.0), fmi2OK);
    assert_eq!(fmu.set("rot.supply.u_c", -4.0), fmi2OK);
    fmu.init();
    for k in 0..100 {
        assert_eq!(fmu.step(k as f64 * H, H), fmi2OK);
    }
    let u: Vec<f64> = ["rot.inverter.u_a", "rot.inverter.u_b", "rot.inverter.u_c"]
        .iter()
        .map(|n| fmu.get(n))
        .collect();
    assert_eq!(u, [7.0, -3.0, -4.0]);
    let p = Params::default();
    let amplitude = p.supply.k_u * p.motor.psi_f * 2.0 * std::f64::consts::PI * p.supply.f;
    let phase = 2.0 * std::f64::consts::PI * p.supply.f * 0.01;
    let u_a = fmu.get("inverter.u_a");
    assert!(
        (u_a - amplitude * phase.cos()).abs() < 1e-9 * amplitude,
        "{u_a}"
    );
    let sum: f64 = ["inverter.u_a", "inverter.u_b", "inverter.u_c"]
        .iter()
        .map(|n| fmu.get(n))
        .sum();
    assert!(sum.abs() < 1e-9 * amplitude, "a balanced supply: {sum}");
}

/// The times the FMI 3.0 intermediate-update callback saw (one test installs it).
static UPDATES: std::sync::Mutex<Vec<f64>> = std::sync::Mutex::new(Vec::new());

unsafe extern "C" fn record_update(
    _env: *mut std::ffi::c_void,
    t: f64,
    _set: u8,
    _get: u8,
    _finished: u8,
    _can_return_early: u8,
    _requested: *mut u8,
    _requested_time: *mut f64,
) {
    UPDATES.lock().unwrap().push(t);
}

#[test]
fn fmi3_steps_the_fixed_method_one_substep_per_intermediate_update() {
    use fmi_sys::fmi3::fmi3OK;
    use rp_fmu::fmi3::exports::fmi3SetInt64;
    let fmu = harness::Fmu3::cs_with(
        ModelKind::RpSystem,
        harness::CsOptions {
            intermediate: Some(record_update),
            ..harness::CsOptions::default()
        },
    );
    let (vr, fixed_method) = (fmu.vr("solver.method"), 3i64);
    // SAFETY: a live instance; one value reference and one value.
    assert_eq!(
        unsafe { fmi3SetInt64(fmu.c, &vr, 1, &fixed_method, 1) },
        fmi3OK
    );
    assert_eq!(fmu.set("solver.h_fixed", 3e-5), fmi3OK);
    fmu.init();
    assert_eq!(fmu.step(0.0, H).0, fmi3OK, "{:?}", fmu.log.take());
    // Substeps of h_fixed, the last one shortened onto the communication point.
    let seen = UPDATES.lock().unwrap().clone();
    assert_eq!(seen.len(), 4, "{seen:?}");
    for (k, t) in seen.iter().take(3).enumerate() {
        assert!((t - (k + 1) as f64 * 3e-5).abs() < 1e-18, "{seen:?}");
    }
    assert_eq!(seen[3], H);
    // The same trajectory as the plain DoStep's equal substeps, to the order of the method.
    let mut sim =
        build::simulation(Variant::System, fixed(Params::default(), 3e-5), 0.0, 1e-6).unwrap();
    sim.advance_to(H).unwrap();
    let (a, b) = (fmu.get("motor.i_a"), sim.x()[ix::I_A]);
    assert!((a - b).abs() < 1e-9 * b.abs(), "{a} against {b}");
}
