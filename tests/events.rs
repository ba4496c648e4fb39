//! Friction and end stops (issue 28): the model against physics.md's two numbers (breakaway in
//! the 30 Hz start, the first contact with a 20 mm stop and the arm's peak), an independent
//! check of the stuck mode (a held slider does not move, the arm rings as on a clamped base),
//! the power balance in every mode and over a run with losses off, the event iteration and
//! the smooth default left as it was; through the C ABI: model exchange's indicators and
//! event iteration, FMI 3.0's early return at a state event, the FMU state with the mode in it
//! and directional derivatives with the mode frozen.

mod common;

use common::{deserialize, free_state, get_state, serialize, Fmu};
use fmi_sys::fmi2::*;
use rp_fmu::fmi2::exports::*;
use rp_fmu::model::events::indicator;
use rp_fmu::model::friction::{Contact, Mode, Slip};
use rp_fmu::model::solver::Method;
use rp_fmu::model::system::{ix, NX};
use rp_fmu::model::{build, Inputs, Params, Simulation, SupplyMode, Variant};
use rp_fmu::variables::ModelKind;

/// physics.md's estimates for the slider: F_c 15 N, F_s 25 N, v_s 5 mm/s.
fn with_friction(mut p: Params) -> Params {
    p.slider.friction.coulomb = 15.0;
    p.slider.friction.stiction = 25.0;
    p.slider.friction.stribeck = 0.005;
    p
}

/// The stops on, the upper one at `x_max` [m] (physics.md's contact: 1e6 N/m, 200 N s/m).
fn with_stop(mut p: Params, x_max: f64) -> Params {
    p.slider.stops.on = true;
    p.slider.stops.x_max = x_max;
    p
}

fn simulation(variant: Variant, p: Params) -> Simulation {
    build::simulation(variant, p, 0.0, 1e-6).unwrap()
}

/// Runs to `t_end` in steps of `dt`, stopping at every state event to make its switch (as an
/// importer with event mode and early return would); returns the event times and the modes
/// after them.
fn events_until(sim: &mut Simulation, t_end: f64, dt: f64) -> Vec<(f64, Mode)> {
    let mut events = Vec::new();
    while sim.t() < t_end - 1e-12 {
        let next = (sim.t() + dt).min(t_end);
        if let Some(te) = sim.advance(next, true).unwrap() {
            while sim.update_mode().unwrap().changed {}
            events.push((te, *sim.mode()));
        }
    }
    events
}

#[test]
fn the_30_hz_start_breaks_away_at_1_608_ms() {
    // physics.md: F_c 15 N, F_s 25 N, v_s 5 mm/s break away at t = 1.608 ms in the direct start.
    for variant in [Variant::System, Variant::Robot] {
        let mut sim = simulation(variant, with_friction(Params::default()));
        assert_eq!(sim.mode().slider, Slip::Stuck, "{variant:?} starts held");
        let te = sim.advance(0.01, true).unwrap().expect("a breakaway");
        assert!(
            (te - 1.608e-3).abs() < 0.5e-6,
            "{variant:?}: breakaway at {te} s"
        );
        // The slider has not moved, and the force it holds is the static friction.
        assert_eq!(sim.x()[ix::X], 0.0);
        assert_eq!(sim.x()[ix::V], 0.0);
        let f_fr = sim.outputs().f_fr;
        assert!(
            (f_fr + 25.0).abs() < 1e-3,
            "{variant:?}: held with {f_fr} N"
        );
        assert!(sim.update_mode().unwrap().changed);
        assert_eq!(sim.mode().slider, Slip::Forward);
        assert!(!sim.update_mode().unwrap().changed, "the iteration settles");
    }
}

#[test]
fn the_start_into_a_20_mm_stop_touches_at_0_27401_s_and_rings_the_arm_to_2_61_mm() {
    let run = |p: Params| {
        let mut sim = simulation(Variant::System, p);
        let mut peak: f64 = 0.0;
        let mut first = None;
        while sim.t() < 0.6 - 1e-12 {
            let next = sim.t() + 1e-4;
            if let Some(te) = sim.advance(next, true).unwrap() {
                first.get_or_insert(te);
                while sim.update_mode().unwrap().changed {}
            }
            peak = peak.max(sim.outputs().w_tip.abs());
        }
        (first, peak, sim)
    };
    let (first, peak, sim) = run(with_stop(Params::default(), 0.02));
    let te = first.expect("the slider touches the stop");
    assert!((te - 0.27401).abs() < 5e-6, "first contact at {te} s");
    assert!(
        (peak - 2.61e-3).abs() < 0.01e-3,
        "peak tip {} mm",
        peak * 1e3
    );
    assert_eq!(sim.mode().contact, Contact::Max);
    let (none, peak_free, _) = run(Params::default());
    assert!(none.is_none());
    assert!((peak_free - 0.80e-3).abs() < 0.01e-3, "{}", peak_free * 1e3);
}

/// The fixed-step method (real time) steps over no switch either: it locates the breakaway
/// and the first contact inside its substeps, at the adaptive method's times.
#[test]
fn the_fixed_step_locates_the_breakaway_and_the_contact_inside_its_substeps() {
    let fixed = |mut p: Params| {
        p.method = Method::Fixed;
        p.h_fixed = 5e-5;
        p
    };
    // One call of 10 ms (200 substeps), then communication steps of 1 ms (20 substeps each):
    // the events fall inside substeps.
    let mut sim = simulation(Variant::System, fixed(with_friction(Params::default())));
    let te = sim.advance(0.01, true).unwrap().unwrap_or(f64::NAN);
    assert!((te - 1.608e-3).abs() < 0.5e-6, "breakaway at {te} s");
    let mut sim = simulation(Variant::System, fixed(with_stop(Params::default(), 0.02)));
    let first = events_until(&mut sim, 0.3, 1e-3);
    let (te, mode) = first.first().copied().expect("the slider touches the stop");
    assert!((te - 0.27401).abs() < 5e-6, "first contact at {te} s");
    assert_eq!(mode.contact, Contact::Max);
    // With friction too: the same switches as the adaptive method's, at its times.
    let both = |p: Params| {
        let mut sim = simulation(Variant::System, with_stop(with_friction(p), 0.02));
        events_until(&mut sim, 0.3, 1e-3)
    };
    let (adaptive, fixed) = (both(Params::default()), both(fixed(Params::default())));
    assert_eq!(adaptive.len(), fixed.len());
    let mut worst: f64 = 0.0;
    for ((ta, ma), (tf, mf)) in adaptive.iter().zip(&fixed) {
        assert_eq!(ma, mf);
        worst = worst.max((ta - tf).abs());
    }
    println!("{} switches, times within {worst:.1e} s", fixed.len());
    assert!(worst < 1e-6, "{worst} s apart");
}

/// An independent check of the stuck mode: a slider held by friction under a force below F_s
/// does not move at all, and the arm on it rings as on a clamped base, by the closed form
/// q(t) = e^(-zeta w t) (q0 cos w_d t + (qd0 + zeta w q0) / w_d sin w_d t) of each mode.
#[test]
fn a_held_slider_does_not_move_and_its_arm_rings_as_on_a_clamped_base() {
    let mut p = with_friction(Params::default());
    // The motor's winding shorted (external supply, zero voltages): the screw holds still.
    p.supply.mode = SupplyMode::External;
    p.slider.friction.stiction = 200.0;
    p.slider.friction.coulomb = 150.0;
    // A tight tolerance: what is left is the closed form's, not the integrator's.
    let mut sim = build::simulation(Variant::System, p, 0.0, 1e-10).unwrap();
    sim.inputs_mut().force = 12.0;
    // Ring the arm: a velocity in its first mode, a deflection in its second.
    let (q0, qd0) = (2e-5, 5e-3);
    sim.x_mut()[ix::QD] = qd0;
    sim.x_mut()[ix::Q + 1] = q0;
    sim.reset_mode();
    assert_eq!(sim.mode().slider, Slip::Stuck);
    let modal = sim.model.modal().clone();
    let x0 = sim.x()[ix::X];
    let mut worst: f64 = 0.0;
    let mut f_a_max: f64 = 0.0;
    for k in 1..=2000 {
        let t = k as f64 * 2e-4;
        sim.advance_to(t).unwrap();
        assert_eq!(sim.x()[ix::X], x0, "the slider moved at t = {t}");
        assert_eq!(sim.x()[ix::V], 0.0);
        f_a_max = f_a_max.max(sim.outputs().f_fr.abs());
        for (i, (q_start, qd_start)) in [(0.0, qd0), (q0, 0.0), (0.0, 0.0)].into_iter().enumerate()
        {
            let w = modal.omega[i];
            let z = modal.zeta;
            let wd = w * (1.0 - z * z).sqrt();
            let exact = (-z * w * t).exp()
                * (q_start * (wd * t).cos() + (qd_start + z * w * q_start) / wd * (wd * t).sin());
            let scale = if i == 0 { qd0 / w } else { q0 };
            worst = worst.max((sim.x()[ix::Q + i] - exact).abs() / scale.max(1e-9));
        }
    }
    assert_eq!(sim.state_events(), 0, "held throughout");
    assert!(
        worst < 1e-7,
        "modal coordinates off the clamped closed form by {worst:e}"
    );
    // The friction held the external force and the ringing arm's reaction.
    assert!(f_a_max > 12.0 && f_a_max < 200.0, "{f_a_max}");
}

/// E is quadratic in the state (the stop's spring too), so a central difference along dx/dt
/// gives dE/dt exactly: in every mode it is the input power less the losses, friction's work
/// and the stop's damping among them.
#[test]
fn the_power_balance_holds_in_every_mode() {
    for variant in [Variant::System, Variant::Drive, Variant::Robot] {
        let mut p = with_stop(with_friction(Params::default()), 0.01);
        p.rot.friction.coulomb = 0.3;
        p.rot.friction.stiction = 0.5;
        let sim = simulation(variant, p);
        let model = &sim.model;
        let mut x = [0.0; NX];
        for (i, v) in x.iter_mut().enumerate() {
            *v = rp_fmu::model::system::NOMINALS[i] * (0.1 + 0.07 * i as f64).sin();
        }
        x[ix::X] = 0.0103;
        let inputs = Inputs {
            force: 3.0,
            ..Inputs::default()
        };
        for slider in [Slip::Forward, Slip::Backward, Slip::Stuck] {
            for frame in [Slip::Forward, Slip::Stuck] {
                let mode = Mode {
                    slider,
                    contact: Contact::Max,
                    frame,
                };
                let mut x = x;
                if slider == Slip::Stuck {
                    x[ix::V] = 0.0;
                }
                if frame == Slip::Stuck {
                    x[ix::FRAME_W] = 0.0;
                }
                let mut dx = [0.0; NX];
                model.rhs_in_mode(&mode, 0.013, &x, &inputs, &mut dx);
                let eps = 1e-7;
                let (mut xp, mut xm) = (x, x);
                for i in 0..NX {
                    xp[i] += eps * dx[i];
                    xm[i] -= eps * dx[i];
                }
                let de_dt = (model.energy_in_mode(&mode, &xp) - model.energy_in_mode(&mode, &xm))
                    / (2.0 * eps);
                let pw = model.power_in_mode(&mode, 0.013, &x, &inputs);
                let scale = pw.input.abs() + pw.loss.abs();
                assert!(
                    (de_dt - (pw.input - pw.loss)).abs() < 1e-7 * scale,
                    "{variant:?} {mode:?}: dE/dt {de_dt}, in {} loss {}",
                    pw.input,
                    pw.loss
                );
            }
        }
    }
}

/// With the machine's own losses off (R, R_b, R_f, zeta = 0), the supply's work is the stored
/// energy plus friction's work plus the stop's dissipation (its damper, and the spring energy
/// a stop keeps when it lets go), over a start that breaks away, hits the stop and bounces.
#[test]
fn with_losses_off_friction_and_the_stop_close_the_energy_balance() {
    let mut p = with_stop(with_friction(Params::default()), 0.0006);
    (p.motor.r, p.motor.r_b, p.slider.r_f, p.arm.zeta) = (0.0, 0.0, 0.0, 0.0);
    let mut sim = build::simulation(Variant::System, p, 0.0, 1e-9).unwrap();
    let e0 = sim.energy();
    let (mut supplied, mut dissipated, mut kept) = (0.0, 0.0, 0.0);
    let mut prev = sim.power();
    let dt = 1e-5;
    let mut events = 0;
    let mut t = 0.0;
    while t < 0.12 {
        let next = sim.t() + dt;
        let stopped = sim.advance(next, true).unwrap();
        let h = sim.t() - t;
        let pw = sim.power();
        supplied += 0.5 * h * (prev.input + pw.input);
        dissipated += 0.5 * h * (prev.loss + pw.loss);
        if stopped.is_some() {
            events += 1;
            let before = sim.energy();
            while sim.update_mode().unwrap().changed {}
            // A stop that lets go keeps its spring's energy (dissipated in it).
            kept += before - sim.energy();
        }
        prev = sim.power();
        t = sim.t();
    }
    let stored = sim.energy() - e0;
    let residual = stored + dissipated + kept - supplied;
    println!(
        "supplied {supplied:.6} J, stored {stored:.6} J, dissipated {dissipated:.6} J, kept by \
         the stop {kept:.3e} J, {events} events: residual {residual:.3e} J ({:.2e} of supplied)",
        residual / supplied
    );
    assert!(events >= 3, "breakaway, contact, release: {events} events");
    assert!(
        dissipated > 0.05 * supplied,
        "friction and the stop took {dissipated} J"
    );
    assert!(
        residual.abs() < 1e-4 * supplied,
        "stored {stored} + dissipated {dissipated} + kept {kept} - supplied {supplied} = {residual} J"
    );
}

#[test]
fn the_smooth_default_has_no_events_and_indicators_of_one() {
    for variant in [
        Variant::Drive,
        Variant::System,
        Variant::Robot,
        Variant::Axes,
        Variant::Arm,
    ] {
        let mut sim = simulation(variant, Params::default());
        assert!(!sim.model.has_state_events());
        sim.advance_to(0.05).unwrap();
        assert_eq!(sim.state_events(), 0);
        assert_eq!(*sim.mode(), Mode::default());
        assert_eq!(sim.event_indicators(), [1.0; 4]);
        let o = sim.outputs();
        assert_eq!((o.f_fr, o.f_stop, o.stuck, o.t_fr), (0.0, 0.0, 0.0, 0.0));
    }
}

#[test]
fn the_frame_bearing_holds_the_frame_until_motor_1_breaks_it_away() {
    // Motor 1 started direct at 30 Hz against a bearing friction of 0.5 N m static.
    let mut p = Params::default();
    p.rot.supply.mode = SupplyMode::Direct;
    p.rot.friction.stiction = 0.5;
    p.rot.friction.coulomb = 0.3;
    let mut sim = simulation(Variant::Robot, p);
    assert_eq!(sim.mode().frame, Slip::Stuck);
    let events = events_until(&mut sim, 0.05, 1e-3);
    let (te, mode) = events[0];
    assert_eq!(mode.frame, Slip::Forward, "{events:?}");
    assert!(te > 0.0 && te < 0.01, "breakaway at {te}");
    assert!(sim.x()[ix::FRAME_W] > 0.0, "the frame turns");
    let o = sim.outputs();
    assert!(o.t_fr < 0.0 && o.t_fr > -0.5, "sliding friction {}", o.t_fr);
}

/// A reversal: the servo follows x_ref = A (1 - cos 2 pi t), out 20 mm and back; the slider
/// sticks where the command turns (the quadrant glitch) and breaks away again, each switch
/// located in the step that contains it.
#[test]
fn a_servo_reversal_sticks_the_slider_at_the_turn() {
    let mut p = with_friction(Params::default());
    p.supply.mode = SupplyMode::Servo;
    p.servo.profile = rp_fmu::model::MoveProfile::External;
    let mut sim = simulation(Variant::System, p);
    let mut events = Vec::new();
    let h = 1e-3;
    for k in 0..700 {
        let t = k as f64 * h;
        sim.inputs_mut().x_ref = 0.01 * (1.0 - (2.0 * std::f64::consts::PI * t).cos());
        let mut now = t;
        while now < t + h - 1e-12 {
            if let Some(te) = sim.advance(t + h, true).unwrap() {
                while sim.update_mode().unwrap().changed {}
                events.push((te, sim.mode().slider));
            }
            now = sim.t();
        }
    }
    // Held at the start until the servo breaks it away; held again at the turn (t = 0.5 s),
    // then sliding back.
    assert_eq!(events[0].1, Slip::Forward, "{events:?}");
    let turn: Vec<_> = events
        .iter()
        .filter(|(t, _)| (0.4..0.65).contains(t))
        .collect();
    assert!(turn.iter().any(|(_, s)| *s == Slip::Stuck), "{events:?}");
    assert!(turn.iter().any(|(_, s)| *s == Slip::Backward), "{events:?}");
    assert_eq!(sim.mode().slider, Slip::Backward, "{events:?}");
    assert!(sim.x()[ix::X] > 0.005 && sim.x()[ix::X] < 0.02);
}

// -- Through the C ABI ---------------------------------------------------------------------------

fn set_bool(fmu: &Fmu, name: &str, b: bool) -> fmi2Status {
    let vr = fmu.vr(name);
    unsafe { fmi2SetBoolean(fmu.c, &vr, 1, &i32::from(b)) }
}

fn get_bool(fmu: &Fmu, name: &str) -> bool {
    let vr = fmu.vr(name);
    let mut b = -1;
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &vr, 1, &mut b) }, fmi2OK);
    b != fmi2False
}

/// FMI 2.0 model exchange: the indicators cross, the event iteration needs two calls, an axis
/// coming to rest changes the continuous states, and slider.stuck follows the mode.
#[test]
fn model_exchange_locates_the_breakaway_and_iterates_the_event() {
    let me = Fmu::new_me(ModelKind::RpSystem);
    assert_eq!(me.set("slider.F_s", 25.0), fmi2OK);
    assert_eq!(me.set("slider.F_c", 15.0), fmi2OK);
    me.init();
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
    assert!(get_bool(&me, "slider.stuck"));
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    let nx = rp_fmu::variables::state_indices(ModelKind::RpSystem).len();
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let mut z = [0.0; 3];
    unsafe { fmi2GetContinuousStates(me.c, x.as_mut_ptr(), nx) };
    // Explicit Euler with 1 us steps until the friction indicator crosses (a few thousand).
    let h = 1e-6;
    let mut t = 0.0;
    let mut z_prev = 1.0;
    loop {
        unsafe { fmi2GetDerivatives(me.c, dx.as_mut_ptr(), nx) };
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += h * di;
        }
        t += h;
        unsafe {
            fmi2SetTime(me.c, t);
            fmi2SetContinuousStates(me.c, x.as_ptr(), nx);
            assert_eq!(fmi2GetEventIndicators(me.c, z.as_mut_ptr(), 3), fmi2OK);
        }
        assert!(z_prev > 0.0);
        if z[indicator::SLIDER_FRICTION] <= 0.0 {
            break;
        }
        z_prev = z[indicator::SLIDER_FRICTION];
        assert!(t < 3e-3, "no crossing");
    }
    assert!((t - 1.608e-3).abs() < 2e-5, "crossed at {t}");
    assert_eq!(z[indicator::STOP_MAX], 1.0, "the stops are off");
    assert_eq!(unsafe { fmi2EnterEventMode(me.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(info.newDiscreteStatesNeeded, fmi2True, "a mode changed");
    assert_eq!(unsafe { fmi2NewDiscreteStates(me.c, &mut info) }, fmi2OK);
    assert_eq!(info.newDiscreteStatesNeeded, fmi2False, "and stays");
    assert!(!get_bool(&me, "slider.stuck"));
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
    unsafe { fmi2GetEventIndicators(me.c, z.as_mut_ptr(), 3) };
    assert!(
        z[indicator::SLIDER_FRICTION] > 0.0,
        "z != 0 after event mode: {z:?}"
    );
}

/// The mode is part of the FMU state: a run restored to before the breakaway and into the
/// stop repeats bit for bit, also through a serialization; a directional derivative keeps the
/// mode (held: the slider's acceleration does not depend on the force on it).
#[test]
fn the_fmu_state_keeps_the_mode_and_derivatives_freeze_it() {
    let fmu = Fmu::new(ModelKind::RpSystem);
    assert_eq!(fmu.set("slider.F_s", 25.0), fmi2OK);
    assert_eq!(fmu.set("slider.F_c", 15.0), fmi2OK);
    assert_eq!(fmu.set("slider.x_max", 2e-4), fmi2OK);
    assert_eq!(set_bool(&fmu, "slider.stops", true), fmi2OK);
    fmu.init();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert!(get_bool(&fmu, "slider.stuck"));
    // Held: d der(slider.v) / d slider.F_ext = 0 (the friction takes the force).
    let (u, k) = (fmu.vr("der(slider.v)"), fmu.vr("slider.F_ext"));
    let mut d = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &u, 1, &k, 1, &1.0, &mut d) },
        fmi2OK
    );
    assert_eq!(d, 0.0);
    let (fr, mut dfr) = (fmu.vr("slider.F_fr"), f64::NAN);
    unsafe { fmi2GetDirectionalDerivative(fmu.c, &fr, 1, &k, 1, &1.0, &mut dfr) };
    assert_eq!(dfr, -1.0, "the held force follows the external force");
    let saved = get_state(&fmu);
    let bytes = serialize(&fmu, saved);
    let run = |fmu: &Fmu| {
        let mut out = Vec::new();
        for k in 1..40 {
            assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi2OK);
            out.push((
                fmu.get("slider.x").to_bits(),
                fmu.get("slider.F_stop").to_bits(),
            ));
        }
        out
    };
    let first = run(&fmu);
    assert!(!get_bool(&fmu, "slider.stuck"));
    assert!(fmu.get("slider.F_stop") < 0.0, "pressed into the stop");
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, fmi2OK);
    assert!(get_bool(&fmu, "slider.stuck"));
    assert_eq!(run(&fmu), first);
    let fresh = Fmu::new(ModelKind::RpSystem);
    let (st, s) = deserialize(&fresh, &bytes);
    assert_eq!(st, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, s) }, fmi2OK);
    assert_eq!(run(&fresh), first);
    free_state(&fresh, s);
    free_state(&fmu, saved);
}
