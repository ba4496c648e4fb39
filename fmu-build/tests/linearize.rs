//! The linear analysis against the FMUs themselves, through the C ABI: the crate's Jacobian is
//! the one fmi2GetDirectionalDerivative and fmi3GetDirectionalDerivative serve, and the modes are what the FMU's time response
//! rings at (the tip after a direct start; the drive after a small step of slider.F_ext at the
//! steady state), identified from the response by the matrix-pencil method.

mod common;

use fmu_build::analysis::modes;
use fmu_host::importer::{Fmu, Instance};
use nalgebra::{Complex, DMatrix};
use rp_fmu::model::build;
use rp_fmu::model::linear::{self, Mode, Part};
use rp_fmu::model::simulation::{input_value_mut, N_INPUTS};
use rp_fmu::model::system::NX;
use rp_fmu::model::Inputs;
use rp_fmu::variables::{
    self, input_index, state_index, state_indices, Causality, ModelKind, Slot,
};
use std::process::Command;

fn start(fmu: &Fmu, set: &[(&str, f64)], tol: f64) -> Instance {
    let mut inst = fmu.instantiate("linear", false).unwrap();
    inst.setup_experiment(Some(tol), 0.0, None).unwrap();
    for (n, v) in set {
        inst.set_value(n, *v).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn crate_jacobian_is_the_fmus_directional_derivative() {
    // fmi2GetDirectionalDerivative and fmi3GetDirectionalDerivative (whose knowns and unknowns
    // are arrays where the states are: arm.q, der(arm.q), ...), each variable by its name.
    for (prefix, standard) in [("", "FMI 2.0"), ("fmi3/", "FMI 3.0")] {
        for kind in ModelKind::ALL {
            jacobian_matches(prefix, standard, kind);
        }
    }
}

fn jacobian_matches(prefix: &str, standard: &str, kind: ModelKind) {
    let fmu = Fmu::load(&common::fmu(&format!("{prefix}{}", kind.identifier()))).unwrap();
    let set = [("supply.f", 40.0), ("arm.n_modes", 4.0)];
    let set: Vec<_> = set
        .into_iter()
        .filter(|(n, _)| fmu.model().variable(n).is_some())
        .collect();
    let mut inst = start(&fmu, &set, 1e-6);
    let t = 0.0123;
    inst.do_step(0.0, t).unwrap();
    match kind {
        ModelKind::FlexibleArm => {
            inst.set_value("base.a", 2.5).unwrap();
            inst.set_value("base.a_y", 0.3).unwrap();
            inst.set_value("base.omega", 1.5).unwrap();
            inst.set_value("base.alpha", -0.8).unwrap();
        }
        ModelKind::RpDrive => inst.set_value("slider.F_arm", 0.7).unwrap(),
        ModelKind::RpAxes => {
            inst.set_value("slider.F_arm", 0.7).unwrap();
            inst.set_value("rot.M_arm", 0.2).unwrap();
            inst.set_value("payload.I_aa", 0.01).unwrap();
        }
        _ => inst.set_value("slider.F_ext", 0.7).unwrap(),
    }
    // The state and inputs the FMU stands at, read through the C ABI.
    let states: Vec<_> = state_indices(kind)
        .iter()
        .filter_map(|&i| {
            variables::variables(kind)
                .find(|v| state_index(v.slot) == Some(i))
                .map(|v| (i, v.name.as_str()))
        })
        .collect();
    let inputs: Vec<_> = variables::variables(kind)
        .filter(|v| v.causality == Causality::Input)
        .filter_map(|v| input_index(v.slot).map(|i| (i, v.name.as_str())))
        .collect();
    let outputs: Vec<_> = variables::variables(kind)
        .filter(|v| v.causality == Causality::Output && v.ty == variables::Type::Real)
        .collect();
    let derivative = |i: usize| {
        variables::variables(kind)
            .find(|v| v.slot == Slot::Derivative(i))
            .unwrap()
            .name
            .as_str()
    };
    let mut x = [0.0; NX];
    for (i, name) in &states {
        x[*i] = inst.get_real(*name).unwrap();
    }
    let mut u = [0.0; N_INPUTS];
    for (i, name) in &inputs {
        u[*i] = inst.get_real(*name).unwrap();
    }
    let mut inp = Inputs::default();
    for (i, v) in u.iter().enumerate() {
        *input_value_mut(&mut inp, i) = *v;
    }
    let params = modes::params_with(
        kind,
        &set.iter()
            .map(|(n, v)| (n.to_string(), *v))
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let model = build::model(kind.variant(), params).unwrap();
    let slots: Vec<Slot> = outputs.iter().map(|v| v.slot).collect();
    let select = |o: &rp_fmu::model::Outputs<rp_fmu::model::scalar::Dual>| {
        slots
            .iter()
            .map(|s| variables::output_value(o, *s).map(|v| v.d).unwrap_or(0.0))
            .collect()
    };
    let state_ix: Vec<usize> = states.iter().map(|s| s.0).collect();
    let input_ix: Vec<usize> = inputs.iter().map(|s| s.0).collect();
    let [a, b, c, d] = linear::jacobians(&model, t, &x, &inp, &state_ix, &input_ix, &select);
    // The FMU's: one directional derivative per known, unknowns = derivatives + outputs, each
    // a scalar of the host's description (an element of an FMI 3.0 array where it is one).
    let md = fmu.model();
    let unknown_names: Vec<&str> = state_ix
        .iter()
        .map(|i| derivative(*i))
        .chain(outputs.iter().map(|v| v.name.as_str()))
        .collect();
    let known_names: Vec<&str> = states.iter().chain(&inputs).map(|s| s.1).collect();
    let vars =
        |names: &[&str]| -> Vec<_> { names.iter().map(|n| md.require(n).unwrap()).collect() };
    let unknowns = md.layout(&vars(&unknown_names));
    let knowns = md.layout(&vars(&known_names));
    let n = state_ix.len();
    let mut compared = 0;
    for k in 0..known_names.len() {
        let mut seed = vec![0.0; knowns.values];
        seed[knowns.positions[k]] = 1.0;
        let all = inst
            .directional_derivative(&unknowns.vrs, &knowns.vrs, &seed)
            .unwrap();
        let fmi: Vec<f64> = unknowns.positions.iter().map(|p| all[*p]).collect();
        let ours: Vec<f64> = if k < n {
            a.column(k)
                .iter()
                .chain(c.column(k).iter())
                .copied()
                .collect()
        } else {
            b.column(k - n)
                .iter()
                .chain(d.column(k - n).iter())
                .copied()
                .collect()
        };
        for (i, (f, o)) in fmi.iter().zip(&ours).enumerate() {
            assert!(
                (f - o).abs() <= 1e-12 * (1.0 + o.abs()),
                "{standard} {}: d {} / d {}: FMU {f}, crate {o}",
                kind.identifier(),
                unknown_names[i],
                known_names[k]
            );
            compared += usize::from(*o != 0.0);
        }
    }
    assert!(
        compared > n,
        "{standard} {}: too few non-zero entries ({compared})",
        kind.identifier()
    );
    if prefix.is_empty() {
        assert_eq!(unknowns.vrs.len(), unknown_names.len());
    } else if !matches!(kind, ModelKind::RpDrive | ModelKind::RpAxes) {
        // The arm's modal states are arrays: fewer value references than scalars (the two
        // drives have no modes).
        assert!(knowns.vrs.len() < known_names.len());
    }
}

/// Continuous-time poles of the sum of damped exponentials sampled every `dt` in `y`, of model
/// order `m`, by the matrix-pencil method (Hua and Sarkar 1990).
fn matrix_pencil(y: &[f64], dt: f64, m: usize) -> Vec<Complex<f64>> {
    let n = y.len();
    let l = n / 3;
    let hankel = DMatrix::from_fn(n - l, l + 1, |i, j| y[i + j]);
    let svd = hankel.svd(false, true);
    let v = svd.v_t.unwrap().rows(0, m).transpose();
    let v1 = v.rows(0, l).into_owned();
    let v2 = v.rows(1, l).into_owned();
    let pencil = v1.pseudo_inverse(1e-14).unwrap() * v2;
    pencil
        .complex_eigenvalues()
        .iter()
        .map(|z| z.ln() / dt)
        .collect()
}

/// The identified pole nearest to `mode`'s eigenvalue, as (damped frequency [Hz], damping).
fn nearest(poles: &[Complex<f64>], mode: &Mode) -> (f64, f64) {
    let p = poles
        .iter()
        .filter(|p| p.im > 0.0)
        .min_by(|a, b| {
            (*a - mode.eigenvalue)
                .norm()
                .total_cmp(&(*b - mode.eigenvalue).norm())
        })
        .unwrap();
    (p.im / (2.0 * std::f64::consts::PI), -p.re / p.norm())
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn system_modes() -> Vec<Mode> {
    let kind = ModelKind::RpSystem;
    let n = modes::linearize(kind, &modes::params_with(kind, &[]).unwrap()).unwrap();
    linear::modes(&n.linear.a, &n.linear.coords)
}

#[test]
fn tip_rings_at_the_arm_dominated_mode() {
    // The free ringing after a direct start at 30 Hz, once the drive has settled.
    let modes = system_modes();
    let arm1 = modes.iter().find(|m| m.dominant() == Part::Arm).unwrap();
    let fmu = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let mut inst = start(&fmu, &[], 1e-9);
    let dt = 1e-3;
    let mut w = Vec::new();
    for k in 0..1000 {
        inst.do_step(k as f64 * dt, dt).unwrap();
        if k >= 299 {
            w.push(inst.get_real("arm.w_tip").unwrap());
        }
    }
    let poles = matrix_pencil(&w, dt, 6);
    let (f, zeta) = nearest(&poles, arm1);
    println!(
        "tip: {f} Hz, zeta {zeta}; arm-dominated mode {} Hz, zeta {}",
        arm1.frequency, arm1.damping
    );
    assert!(rel(f, arm1.frequency) < 0.01);
    assert!(rel(zeta, arm1.damping) < 0.01);
}

#[test]
fn drive_modes_in_the_response_to_a_force_step() {
    // Two instances in lockstep to the steady state, then a 0.2 N step of slider.F_ext on one:
    // the difference of their speeds is the small-signal step response.
    let modes = system_modes();
    let fmu = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let mut base = start(&fmu, &[], 1e-11);
    let mut step = start(&fmu, &[], 1e-11);
    let dt = 1e-4;
    let settle = 4000;
    let mut y = Vec::new();
    for k in 0..settle + 600 {
        if k == settle {
            step.set_value("slider.F_ext", 0.2).unwrap();
        }
        base.do_step(k as f64 * dt, dt).unwrap();
        step.do_step(k as f64 * dt, dt).unwrap();
        if k >= settle {
            y.push(step.get_real("motor.speed").unwrap() - base.get_real("motor.speed").unwrap());
        }
    }
    let poles = matrix_pencil(&y, dt, 12);
    println!("identified: {poles:.3?}");
    // The two modes of the currents and the rotor (hunting and electrical) and the screw.
    let drive: Vec<&Mode> = modes.iter().filter(|m| m.share(Part::Arm) < 0.5).collect();
    assert_eq!(drive.len(), 3);
    for m in drive {
        let (f, zeta) = nearest(&poles, m);
        println!(
            "{} Hz zeta {} against {f} Hz zeta {zeta}",
            m.frequency, m.damping
        );
        assert!(
            rel(f, m.frequency) < 0.05,
            "{f} Hz against {} Hz",
            m.frequency
        );
        assert!(
            rel(zeta, m.damping) < 0.05,
            "zeta {zeta} against {}",
            m.damping
        );
    }
}

#[test]
fn linearize_and_modes_commands() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let system = common::fmu("RPSystem");
    let system = system.to_str().unwrap();
    let table = run(&["modes", system, "--set", "supply.f=40"]);
    assert!(table.contains("supply.f = 40 Hz"), "{table}");
    assert_eq!(
        table.lines().filter(|l| l.ends_with("  arm")).count(),
        3,
        "{table}"
    );
    let json = dir.path().join("lin.json");
    run(&["linearize", system, "--out", json.to_str().unwrap()]);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(doc["states"].as_array().unwrap().len(), 12);
    assert_eq!(doc["A"].as_array().unwrap().len(), 12);
    assert_eq!(doc["omitted_outputs"][0], "motor.i_a");
    let out = dir.path().join("sweep");
    let written = run(&[
        "modes",
        system,
        "--sweep",
        "supply.f",
        "--from",
        "20",
        "--to",
        "50",
        "--count",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(written.contains("modes_supply_f.svg"));
    let csv = std::fs::read_to_string(out.join("modes_supply_f.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4 * 6);
    // A parameter that is not one, and an FMU without a drive for the synchronous frame.
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["modes", system, "--set", "motor.speed=3"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("motor.speed is not a parameter"));
    let arm = common::fmu("FlexibleArm");
    let table = run(&["modes", arm.to_str().unwrap()]);
    assert!(table.contains("equilibrium"), "{table}");
}
