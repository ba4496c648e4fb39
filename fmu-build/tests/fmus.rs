//! The built FMUs, read from `RP_FMU_DIR` (default `<workspace>/target/fmus`): archive layout,
//! exports, and runs through the C ABI. A missing FMU fails these tests; it never skips them.

mod common;

use fmu_build::coupling::cosimulate;
use fmu_build::packaging::xml::model_description;
use fmu_build::packaging::{dependencies, package, symbols};
use fmu_host::cosim::CosimOptions;
use fmu_host::importer::{simulate, Fmu, SimOptions, Status, Table};
use rp_fmu::variables::ModelKind;
use std::f64::consts::PI;
use std::fs::File;
use std::io::Read;

fn entries(kind: ModelKind) -> Vec<(String, zip::CompressionMethod, Vec<u8>)> {
    let path = common::fmu(kind.identifier());
    let mut zip = zip::ZipArchive::new(File::open(&path).unwrap()).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().unwrap().into_owned(), f.compression(), data)
        })
        .collect()
}

#[test]
fn archives_hold_exactly_description_binary_documentation_and_related_files() {
    let mut binaries = Vec::new();
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let e = entries(kind);
        let names: Vec<&str> = e.iter().map(|x| x.0.as_str()).collect();
        // The packaged description is the current one (its date aside).
        let md = String::from_utf8(e[0].2.clone()).unwrap();
        let date = md
            .split("generationDateAndTime=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .expect("a generation date");
        let expected = package::files(kind, fmu_host::Standard::Fmi2, date).unwrap();
        let mut expected_names: Vec<String> = expected.iter().map(|f| f.0.clone()).collect();
        expected_names.insert(1, format!("binaries/linux64/{id}.so"));
        assert_eq!(names, expected_names, "{id}: archive entries");
        assert_eq!(
            &names[..3],
            [
                "modelDescription.xml".to_string(),
                format!("binaries/linux64/{id}.so"),
                "documentation/index.html".to_string()
            ]
        );
        assert!(names.contains(&"extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml"));
        assert!(
            !names.iter().any(|n| n.starts_with("terminalsAndIcons/")),
            "{id}: terminals are FMI 3.0's"
        );
        for (name, method, _) in &e {
            assert_eq!(*method, zip::CompressionMethod::Deflated, "{id}: {name}");
        }
        assert!(
            md == model_description(kind, date),
            "{id}: the packaged modelDescription.xml is stale: {}",
            common::BUILD_HINT
        );
        // Everything else byte for byte as the build writes it now.
        for (name, bytes) in expected.iter().skip(1) {
            let packed = &e.iter().find(|x| &x.0 == name).unwrap().2;
            assert!(
                packed == bytes,
                "{id}: {name} is stale: {}",
                common::BUILD_HINT
            );
        }
        binaries.push(e[1].2.clone());
    }
    assert!(
        binaries.windows(2).all(|w| w[0] == w[1]),
        "the three FMUs carry the same library"
    );
}

#[test]
fn binaries_export_exactly_the_fmi2_api() {
    for kind in ModelKind::ALL {
        let e = entries(kind);
        let report = symbols::report(&e[1].2, fmu_host::Standard::Fmi2).unwrap();
        assert!(
            report.is_ok(),
            "{}: missing {:?}, extra {:?}, foreign {:?}",
            kind.identifier(),
            report.missing,
            report.extra,
            report.exports.foreign
        );
        assert_eq!(report.exports.functions.len(), 44);
    }
}

/// Issue 14: the packed binaries load on every Linux from glibc 2.17 (manylinux2014) on.
#[test]
fn binaries_need_at_most_glibc_2_17_and_only_system_libraries() {
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let deps = dependencies::read(&entries(kind)[1].2).unwrap();
        let max = deps.max_glibc().expect("a glibc version need");
        assert!(max <= dependencies::GLIBC_FLOOR, "{id}: {}", deps.summary());
        assert!(
            deps.above_floor().is_empty(),
            "{id}: {:?}",
            deps.above_floor()
        );
        assert!(
            deps.needed.iter().any(|n| n == "libc.so.6"),
            "{id}: {deps:?}"
        );
        assert!(
            deps.foreign_libraries().is_empty(),
            "{id}: {:?}",
            deps.foreign_libraries()
        );
    }
}

fn sim(id: &str, stop: f64, set: &[(&str, f64)]) -> Table {
    let opts = SimOptions {
        stop: Some(stop),
        step: Some(1e-4),
        start_values: set.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        ..SimOptions::default()
    };
    simulate(&common::fmu(id), &opts).unwrap_or_else(|e| panic!("{id}: {e:#}"))
}

fn all_finite(t: &Table) {
    for (n, c) in t.names.iter().zip(&t.columns) {
        assert!(
            c.iter().all(|x| x.is_finite()),
            "{n} has a non-finite value"
        );
    }
}

fn value_at(t: &Table, name: &str, time: f64) -> f64 {
    let i = t.time.iter().position(|x| *x >= time - 1e-12).unwrap();
    t.column(name).unwrap()[i]
}

#[test]
fn rpsystem_speeds_up_over_the_first_200_ms() {
    let t = sim("RPSystem", 0.2, &[]);
    assert_eq!(t.len(), 2001, "the start and 2000 steps");
    assert_eq!(t.time[0], 0.0);
    assert_eq!(t.time[2000], 0.2);
    all_finite(&t);
    let speed = |time| value_at(&t, "motor.speed", time);
    assert!(speed(0.0).abs() < 1e-12, "starts at rest");
    assert!(
        0.0 < speed(0.005) && speed(0.005) < speed(0.02),
        "speed rising"
    );
    let sync = 2.0 * PI * 30.0 / 4.0;
    assert!(
        (speed(0.2) - sync).abs() < 0.01 * sync,
        "near synchronous speed after 0.2 s: {}",
        speed(0.2)
    );
    assert!(t.last("slider.x").unwrap() > 0.0, "the slider moved");
}

#[test]
fn rpsystem_direct_start_at_30_hz_settles_at_450_rpm() {
    let t = sim("RPSystem", 1.0, &[("supply.f", 30.0)]);
    all_finite(&t);
    let speed = t.last("motor.speed").unwrap();
    let rpm = speed * 60.0 / (2.0 * PI);
    assert!((rpm - 450.0).abs() < 0.5, "final speed {rpm} rpm");
    let v = t.last("slider.v").unwrap();
    assert!(
        (v - 0.075).abs() < 0.075 * 0.005,
        "final slider speed {v} m/s"
    );
    let tip = t.peak_abs("arm.w_tip").unwrap();
    assert!(
        (tip - 0.80e-3).abs() < 0.05 * 0.80e-3,
        "peak tip deflection {tip} m"
    );
}

#[test]
fn rpdrive_alone_and_flexible_arm_alone_run() {
    let d = sim("RPDrive", 0.1, &[("slider.F_arm", 0.0)]);
    all_finite(&d);
    assert!(
        d.last("motor.speed").unwrap() > 10.0,
        "the free drive runs up"
    );
    assert!(d.column("arm.w_tip").is_none(), "the drive has no arm");

    // A constant base acceleration bends the arm statically, once the modes have rung down.
    let a = sim("FlexibleArm", 0.1, &[("base.a", 1.0)]);
    all_finite(&a);
    let w = a.last("arm.w_tip").unwrap();
    assert!(w != 0.0, "the arm bends");
    assert!(a.column("motor.speed").is_none(), "the arm has no motor");
    let f = a.last("arm.F_base").unwrap();
    assert!(f.abs() > 0.0 && f.is_finite());
}

#[test]
fn the_ideal_supply_mode_is_set_as_an_enumeration() {
    let t = sim(
        "RPSystem",
        0.01,
        &[("supply.mode", 3.0), ("supply.f", 40.0)],
    );
    let sync = 2.0 * PI * 40.0 / 4.0;
    let s = t.last("motor.speed").unwrap();
    assert!(
        (s - sync).abs() < 1e-6 * sync,
        "ideal mode runs at {s}, not {sync}"
    );
}

/// Cosim of RPDrive + FlexibleArm against RPSystem over 1 s at a 0.1 ms step.
#[test]
fn cosim_matches_the_coupled_model() {
    for f in [30.0, 40.0, 50.0] {
        let system = sim("RPSystem", 1.0, &[("supply.f", f)]);
        let opts = CosimOptions {
            stop: Some(1.0),
            step: Some(1e-4),
            drive_start_values: vec![("supply.f".into(), f)],
            ..CosimOptions::default()
        };
        let co = cosimulate(&common::fmu("RPDrive"), &common::fmu("FlexibleArm"), &opts)
            .unwrap_or_else(|e| panic!("cosim at {f} Hz: {e:#}"));
        all_finite(&co);
        assert_eq!(co.len(), system.len());
        assert_eq!(co.time.last(), Some(&1.0));
        for n in [
            "motor.speed",
            "slider.v",
            "slider.a",
            "arm.w_tip",
            "arm.F_base",
        ] {
            assert!(co.column(n).is_some(), "cosim has no column {n}");
        }
        let (p_sys, p_co) = (
            system.peak_abs("arm.w_tip").unwrap(),
            co.peak_abs("arm.w_tip").unwrap(),
        );
        assert!(
            (p_co - p_sys).abs() <= 0.01 * p_sys,
            "{f} Hz: peak tip deflection {p_co} (cosim) vs {p_sys} (RPSystem)"
        );
        let (v_sys, v_co) = (
            system.last("slider.v").unwrap(),
            co.last("slider.v").unwrap(),
        );
        assert!(
            (v_co - v_sys).abs() <= 0.005 * v_sys.abs(),
            "{f} Hz: final slider speed {v_co} (cosim) vs {v_sys} (RPSystem)"
        );
        let lead = 0.01;
        assert!(
            (v_sys - f / 4.0 * lead).abs() < 0.005 * f / 4.0 * lead,
            "{f} Hz: RPSystem's slider speed {v_sys}"
        );
    }
}

#[test]
fn a_wrong_guid_is_refused_with_a_message() {
    let fmu = Fmu::load(&common::fmu("RPDrive")).unwrap();
    let err = fmu
        .instantiate_with("x", "{00000000-0000-0000-0000-000000000000}", false)
        .err()
        .expect("refused");
    let e = common::fmi_error(&err);
    assert_eq!(e.status, None, "NULL instance");
    assert!(!e.messages.is_empty(), "the refusal is logged: {err:#}");
    // Each FMU's binary serves only the GUID of its own model description, although the three
    // carry the same library.
    let system = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let err = fmu
        .instantiate_with("x", &system.model().token, false)
        .err()
        .expect("another model's GUID is refused");
    let e = common::fmi_error(&err);
    assert!(
        e.messages
            .iter()
            .any(|m| m.text.contains("but this binary is RPDrive.so")),
        "{err:#}"
    );
    assert!(system.instantiate("ok", false).is_ok());
}

#[test]
fn calls_out_of_sequence_are_errors_with_a_message() {
    let fmu = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let mut inst = fmu.instantiate("seq", false).unwrap();
    let err = inst.do_step(0.0, 1e-4).unwrap_err();
    let e = common::fmi_error(&err);
    assert_eq!(e.status, Some(Status::Error), "{err:#}");
    assert!(
        e.messages
            .iter()
            .any(|m| m.text.contains("illegal call sequence")),
        "logged: {err:#}"
    );
    assert!(
        e.call.starts_with("fmi2DoStep"),
        "the error names the call: {}",
        e.call
    );
    // After an error FMI 2.0 allows fmi2Reset, back to the instantiated state.
    inst.reset().unwrap();
    // An unknown value reference is an error too (§2.1.2).
    let err = inst.set_reals(&[999_999], &[1.0]).unwrap_err();
    assert_eq!(
        common::fmi_error(&err).status,
        Some(Status::Error),
        "{err:#}"
    );
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 1e-4).unwrap();
}

#[test]
fn reset_gives_the_same_run_again() {
    let fmu = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let mut inst = fmu.instantiate("reset", false).unwrap();
    let run = |inst: &mut fmu_host::importer::Instance| {
        inst.setup_experiment(Some(1e-6), 0.0, Some(0.01)).unwrap();
        inst.set_real("supply.f", 50.0).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        for k in 0..100 {
            inst.do_step(k as f64 * 1e-4, 1e-4).unwrap();
        }
        let v = (
            inst.get_real("motor.speed").unwrap(),
            inst.get_real("arm.w_tip").unwrap(),
        );
        inst.terminate().unwrap();
        v
    };
    let first = run(&mut inst);
    inst.reset().unwrap();
    let second = run(&mut inst);
    assert_eq!(first, second);
    assert!(first.0 > 0.0);
}

#[test]
fn two_instances_do_not_share_state() {
    let fmu = Fmu::load(&common::fmu("RPSystem")).unwrap();
    let mut a = fmu.instantiate("a", false).unwrap();
    let mut b = fmu.instantiate("b", false).unwrap();
    for (inst, f) in [(&mut a, 30.0), (&mut b, 50.0)] {
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.set_real("supply.f", f).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
    }
    for k in 0..200 {
        a.do_step(k as f64 * 1e-4, 1e-4).unwrap();
        b.do_step(k as f64 * 1e-4, 1e-4).unwrap();
    }
    assert_eq!(a.get_real("supply.f").unwrap(), 30.0);
    assert_eq!(b.get_real("supply.f").unwrap(), 50.0);
    assert!(b.get_real("motor.speed").unwrap() != a.get_real("motor.speed").unwrap());
}

#[test]
fn debug_logging_reaches_the_logger_formatted() {
    let fmu = Fmu::load(&common::fmu("RPDrive")).unwrap();
    let mut inst = fmu.instantiate("log", true).unwrap();
    inst.set_debug_logging(true, &[]).unwrap();
    inst.setup_experiment(None, 0.0, Some(0.001)).unwrap();
    inst.set_real("supply.f", 42.5).unwrap();
    let msgs = inst.messages();
    assert!(!msgs.is_empty(), "logging on, but nothing logged");
    assert!(
        msgs.iter().all(|m| m.instance == "log"),
        "the instance name is passed: {msgs:?}"
    );
    // The shim formats printf arguments; a leftover conversion would show it did not.
    assert!(
        msgs.iter()
            .all(|m| !m.text.contains("%s") && !m.text.contains("%g")),
        "unformatted message: {msgs:?}"
    );
}

#[test]
fn a_missing_variable_is_named_in_the_error() {
    let opts = SimOptions {
        stop: Some(0.001),
        start_values: vec![("supply.frequency".into(), 30.0)],
        ..SimOptions::default()
    };
    let err = simulate(&common::fmu("RPSystem"), &opts).unwrap_err();
    let text = format!("{err:#}");
    assert!(
        text.contains("supply.frequency") && text.contains("supply.f"),
        "{text}"
    );

    let opts = SimOptions {
        stop: Some(0.001),
        start_values: vec![("motor.speed".into(), 30.0)],
        ..SimOptions::default()
    };
    let err = simulate(&common::fmu("RPSystem"), &opts).unwrap_err();
    assert!(format!("{err:#}").contains("output"), "{err:#}");
}
