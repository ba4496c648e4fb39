//! The variable table: consistent, complete, and what the instance serves.

mod common;

use common::Fmu;
use fmi_sys::fmi2::fmi2OK;
use rp_fmu::model::build;
use rp_fmu::model::Params;
use rp_fmu::variables::{self, Causality, ModelKind, Type, Variability, UNITS};
use std::collections::HashSet;

#[test]
fn value_references_and_names_are_unique_and_units_defined() {
    let mut vrs = HashSet::new();
    for v in variables::table() {
        assert!(vrs.insert(v.vr), "duplicate vr {}", v.vr);
        if let Some(u) = v.unit {
            assert!(
                UNITS.iter().any(|d| d.name == u),
                "{}: unit {u} undefined",
                v.name
            );
        }
        if let (Some(u), Some(d)) = (v.unit, v.display_unit) {
            let unit = UNITS.iter().find(|x| x.name == u).unwrap();
            assert!(
                unit.display.iter().any(|x| x.0 == d),
                "{}: display unit {d} not under {u}",
                v.name
            );
        }
        assert!(!v.description.is_empty(), "{} has no description", v.name);
        assert!(v.ty == Type::Real || v.unit.is_none());
    }
    for kind in ModelKind::ALL {
        let mut names = HashSet::new();
        for v in variables::variables(kind) {
            assert!(
                names.insert(v.name.clone()),
                "{kind:?}: duplicate {}",
                v.name
            );
            assert_eq!(variables::by_vr(kind, v.vr).map(|x| x.vr), Some(v.vr));
        }
        assert!(names.contains("time"));
    }
}

#[test]
fn the_public_interface_is_complete() {
    let has = |k: ModelKind, n: &str| variables::variables(k).any(|v| v.name == n);
    for n in [
        "supply.mode",
        "supply.f",
        "supply.t_ramp",
        "supply.k_U",
        "motor.p",
        "motor.R",
        "motor.L",
        "motor.M",
        "motor.psi_f",
        "motor.J",
        "motor.R_b",
        "motor.theta0",
        "screw.lead",
        "screw.J",
        "screw.K",
        "slider.m",
        "slider.R_f",
        "supply.u_a",
        "supply.u_b",
        "supply.u_c",
        "motor.speed",
        "motor.theta",
        "motor.i_a",
        "motor.i_b",
        "motor.i_c",
        "motor.torque",
        "slider.x",
        "slider.v",
        "slider.a",
    ] {
        assert!(
            has(ModelKind::RpDrive, n) && has(ModelKind::RpSystem, n),
            "{n}"
        );
    }
    assert!(has(ModelKind::RpDrive, "slider.m_payload") && has(ModelKind::RpDrive, "slider.F_arm"));
    for n in [
        "arm.length",
        "arm.width",
        "arm.thickness",
        "arm.rho",
        "arm.E",
        "arm.zeta",
        "arm.n_modes",
        "arm.f[1]",
        "arm.f[6]",
        "arm.m_residual",
        "arm.w_tip",
        "arm.w_mode[1]",
        "arm.w_mode[3]",
        "arm.F_base",
    ] {
        assert!(
            has(ModelKind::FlexibleArm, n) && has(ModelKind::RpSystem, n),
            "{n}"
        );
    }
    assert!(has(ModelKind::FlexibleArm, "base.a") && !has(ModelKind::RpDrive, "arm.w_tip"));
    let tunable: Vec<_> = variables::table()
        .iter()
        .filter(|v| v.variability == Variability::Tunable)
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(
        tunable,
        ["supply.f", "supply.k_U", "rot.supply.f", "rot.supply.k_U"]
    );
}

#[test]
fn start_values_are_the_model_defaults_and_the_instance_serves_them() {
    let sim =
        build::simulation(rp_fmu::model::Variant::System, Params::default(), 0.0, 1e-6).unwrap();
    for kind in ModelKind::ALL {
        let fmu = Fmu::new(kind);
        unsafe { rp_fmu::fmi2::exports::fmi2EnterInitializationMode(fmu.c) };
        for v in variables::variables(kind).filter(|v| v.causality == Causality::Parameter) {
            let start = v.start().unwrap();
            let served = if v.ty == Type::Real {
                fmu.get(&v.name)
            } else if v.ty == Type::Boolean {
                let mut b = 0;
                assert_eq!(
                    unsafe { rp_fmu::fmi2::exports::fmi2GetBoolean(fmu.c, &v.vr, 1, &mut b) },
                    fmi2OK
                );
                f64::from(b)
            } else {
                let mut i = 0;
                assert_eq!(
                    unsafe { rp_fmu::fmi2::exports::fmi2GetInteger(fmu.c, &v.vr, 1, &mut i) },
                    fmi2OK
                );
                f64::from(i)
            };
            assert_eq!(served, start, "{kind:?} {}", v.name);
            assert_eq!(
                variables::parameter_value(sim.model.params(), v.slot),
                Some(start)
            );
        }
        for v in
            variables::variables(kind).filter(|v| v.causality == Causality::CalculatedParameter)
        {
            assert!(fmu.get(&v.name).is_finite());
        }
    }
}

/// A GetReal of kinematic outputs skips the rotor frame's sin_cos: what it computes must be
/// the full evaluation's value, bit for bit, and what it leaves out must not be served from it.
#[test]
fn kinematic_outputs_are_the_full_outputs_less_the_rotor_frame() {
    use rp_fmu::model::SupplyMode;
    for kind in ModelKind::ALL {
        for mode in [SupplyMode::Direct, SupplyMode::Ideal, SupplyMode::Servo] {
            let mut p = Params::default();
            p.supply.mode = mode;
            let Ok(mut sim) = build::simulation(kind.variant(), p, 0.0, 1e-6) else {
                continue;
            };
            sim.inputs_mut().force = 3.0;
            sim.inputs_mut().x_ref = 0.02;
            sim.advance_to(0.013).unwrap();
            let (full, kin) = (sim.outputs(), sim.kinematic_outputs());
            let mut expected = full;
            (expected.a, expected.torque) = (0.0, 0.0);
            (expected.i_d, expected.i_q, expected.u_d, expected.u_q) = (0.0, 0.0, 0.0, 0.0);
            // The tip's acceleration needs the slider's (or the arm's equation with it).
            expected.a_tip = 0.0;
            expected.u = [0.0; 3];
            assert_eq!(kin, expected, "{kind:?} {mode:?}");
            // Served through the table, in any order of reads within one batch.
            let mut ev = variables::Evaluated::default();
            let mut ev2 = variables::Evaluated::default();
            let vars: Vec<_> = variables::variables(kind)
                .filter(|v| v.causality == Causality::Output)
                .collect();
            for v in vars.iter().chain(vars.iter().rev()) {
                let a = variables::get(&sim, &mut ev, v.slot);
                let b = variables::get(&sim, &mut ev2, v.slot);
                let mut fresh = variables::Evaluated::default();
                let c = variables::get(&sim, &mut fresh, v.slot);
                assert!(
                    a.to_bits() == c.to_bits() && b.to_bits() == c.to_bits(),
                    "{}",
                    v.name
                );
                // Each kinematic output is computed alone (Model::kinematic_output): the full
                // evaluation's field, bit for bit.
                let field = variables::output_value(&full, v.slot).expect("an output");
                assert_eq!(c.to_bits(), field.to_bits(), "{kind:?} {mode:?} {}", v.name);
            }
        }
    }
}
