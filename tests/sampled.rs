//! The sampled servo (`servo.f_sample` > 0): the applied phase voltage held between samples
//! and stepping only at them, the computation delay of a current step, co-simulation landing
//! on samples whatever the communication step, save and restore of the discrete states, the
//! parameters' limits, and motor 1's drive on the robot through the same functions.

use rp_fmu::model::codec::{Dec, Enc};
use rp_fmu::model::{build, Params, ServoControl, Simulation, SupplyMode, Variant};
use rp_fmu::variables::{self, ModelKind};

fn sampled(f: f64) -> Params {
    let mut p = Params::default();
    p.supply.mode = SupplyMode::Servo;
    p.servo.f_sample = f;
    p
}

/// (t, inverter voltage a, q current) at every communication point of `h` up to `stop`.
fn run(variant: Variant, p: &Params, h: f64, stop: f64) -> Vec<(f64, f64, f64)> {
    let mut sim = build::simulation(variant, p.clone(), 0.0, 1e-6).unwrap();
    let n = (stop / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 1..=n {
        sim.advance_to(k as f64 * h).unwrap();
        let o = sim.outputs();
        out.push((sim.t(), o.u[0], o.i_q));
    }
    out
}

#[test]
fn the_applied_voltage_holds_between_samples_and_steps_only_at_them() {
    let f = 8000.0;
    // A communication step that is no divisor of the sample period (125 us / 30 us).
    let h = 3e-5;
    let out = run(Variant::System, &sampled(f), h, 0.06);
    let mut steps = 0;
    for w in out.windows(2) {
        let ((t0, u0, _), (t1, u1, _)) = (w[0], w[1]);
        // The last sample run before each point (a point on a sample, within 1e-9 periods,
        // shows the voltage held up to it: the sample runs at the next step's start).
        let k0 = (t0 * f - 1e-9).ceil();
        let k1 = (t1 * f - 1e-9).ceil();
        if k0 == k1 {
            assert_eq!(u0, u1, "voltage changed between samples at t = {t1}");
        } else if u0 != u1 {
            steps += 1;
        }
    }
    assert!(steps > 300, "the held voltage stepped only {steps} times");
}

#[test]
fn a_current_step_acts_delay_samples_later() {
    let f = 8000.0;
    let period = 1.0 / f;
    for delay in [1u32, 2] {
        let mut p = sampled(f);
        p.servo.control = ServoControl::Current;
        p.servo.delay = delay;
        let mut sim = build::simulation(Variant::Drive, p, 0.0, 1e-8).unwrap();
        let k_step = 10;
        sim.advance_to(k_step as f64 * period).unwrap();
        assert_eq!(sim.outputs().u, [0.0; 3]);
        // The step at the sample instant k_step: that sample reads it.
        sim.inputs_mut().i_q_ref = 2.0;
        // Points a quarter period apart: nothing moves before sample k_step + delay.
        let mut first = None;
        for j in 1..=4 * (delay as usize + 3) {
            let t = (k_step as f64 + j as f64 / 4.0) * period;
            sim.advance_to(t).unwrap();
            let o = sim.outputs();
            // (Phase b: at the rotor angle 0 a q voltage leaves u_a at 0.)
            if first.is_none() && (o.u[1] != 0.0 || o.i_q != 0.0) {
                first = Some(j);
            }
        }
        // The first point with a voltage or a current is the one just after the sample
        // k_step + delay (j = 4 delay; on the instant itself the output shows the voltage held
        // up to it).
        assert_eq!(first, Some(4 * delay as usize + 1), "delay {delay}");
        assert!(sim.outputs().i_q > 0.1, "the current did not respond");
    }
}

#[test]
fn co_simulation_lands_on_every_sample_whatever_the_step() {
    // The same run with steps of 1e-4 s (0.8 periods) and 7e-5 s ends in the same state to
    // within the integrator's tolerance: the samples run at their instants, not at the steps.
    let p = sampled(8000.0);
    let a = run(Variant::System, &p, 1e-4, 0.028);
    let b = run(Variant::System, &p, 7e-5, 0.028);
    let (ia, ib) = (a.last().unwrap().2, b.last().unwrap().2);
    let peak = a.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    assert!(
        (ia - ib).abs() < 1e-3 * peak,
        "{ia} against {ib} (peak {peak})"
    );
}

#[test]
fn save_and_restore_continue_bit_for_bit() {
    let mut p = sampled(4000.0);
    p.servo.delay = 2;
    p.servo.speed_divider = 2;
    p.servo.position_divider = 4;
    p.servo.encoder_bits = 17;
    let mut a = build::simulation(Variant::System, p, 0.0, 1e-6).unwrap();
    a.advance_to(0.01234).unwrap();
    let mut e = Enc(Vec::new());
    a.encode(&mut e);
    let mut b = Simulation::decode(Variant::System, &mut Dec::new(&e.0)).unwrap();
    for sim in [&mut a, &mut b] {
        sim.advance_to(0.03).unwrap();
    }
    assert_eq!(a.x(), b.x());
    assert_eq!(a.model.digital(), b.model.digital());
    assert_eq!(a.outputs().u, b.outputs().u);
}

#[test]
fn the_limits_are_refused_with_their_name() {
    let kind = ModelKind::RpRobot;
    for (name, bad) in [
        ("servo.f_sample", -1.0),
        ("servo.delay", 5.0),
        ("servo.delay", -1.0),
        ("servo.speed_divider", 0.0),
        ("servo.position_divider", 0.0),
        ("encoder.bits", 33.0),
        ("rot.servo.f_sample", -8000.0),
        ("rot.servo.delay", 9.0),
        ("rot.encoder.bits", -1.0),
    ] {
        let var = variables::variables(kind)
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{name} missing"));
        let mut p = Params::default();
        let err = variables::set_parameter(kind, &mut p, var.slot, bad).unwrap_err();
        assert!(err.contains(name), "{name} = {bad}: {err}");
        assert_eq!(p, Params::default());
    }
}

#[test]
fn motor_1_samples_through_the_same_drive() {
    let mut p = Params::default();
    p.rot.supply.mode = SupplyMode::Servo;
    p.rot.servo.f_sample = 8000.0;
    p.rot.servo.t_start = 0.0;
    let mut sim = build::simulation(Variant::Robot, p, 0.0, 1e-6).unwrap();
    let mut last = (0.0, 0.0);
    let mut steps = 0;
    for j in 1..=400 {
        let t = j as f64 * 3e-5;
        sim.advance_to(t).unwrap();
        let u = sim.outputs().rot.u[0];
        let k = (t * 8000.0 - 1e-9).ceil();
        if k == last.0 {
            assert_eq!(
                u, last.1,
                "motor 1's voltage changed between samples at {t}"
            );
        } else if u != last.1 {
            steps += 1;
        }
        last = (k, u);
    }
    assert!(steps > 50, "{steps}");
    assert!(sim.outputs().rot.speed.abs() > 0.0);
}

#[test]
fn the_fixed_method_runs_every_sample_too() {
    // solver.method = fixed splits its substeps at the samples: the held voltage steps at
    // each, and the run follows the adaptive one.
    let f = 8000.0;
    let mut p = sampled(f);
    p.method = rp_fmu::model::solver::Method::Fixed;
    let fixed = run(Variant::System, &p, 3e-5, 0.03);
    let adaptive = run(Variant::System, &sampled(f), 3e-5, 0.03);
    let mut steps = 0;
    for w in fixed.windows(2) {
        let ((t0, u0, _), (t1, u1, _)) = (w[0], w[1]);
        if (t0 * f - 1e-9).ceil() == (t1 * f - 1e-9).ceil() {
            assert_eq!(u0, u1, "voltage changed between samples at t = {t1}");
        } else if u0 != u1 {
            steps += 1;
        }
    }
    assert!(steps > 150, "{steps}");
    let peak = adaptive.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    let dev = fixed
        .iter()
        .zip(&adaptive)
        .map(|(a, b)| (a.2 - b.2).abs())
        .fold(0.0, f64::max);
    assert!(
        dev < 1e-3 * peak,
        "fixed against adaptive: {dev} (peak {peak})"
    );
}
