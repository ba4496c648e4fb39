//! `fmu-build ssp`: the SSP package of RPDrive + FlexibleArm, read from the built FMUs in
//! `RP_FMU_DIR` (default `<workspace>/target/fmus`). A missing FMU fails these tests.

mod common;

use fmu_build::ssp::{self, SspOptions, PARAMETER_SET};
use fmu_host::importer::Fmu;
use std::io::Read;
use std::process::Command;

fn read_ssd(path: &std::path::Path) -> (Vec<String>, String) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let names: Vec<String> = (0..zip.len())
        .map(|i| zip.by_index(i).unwrap().name().unwrap().into_owned())
        .collect();
    let mut ssd = String::new();
    zip.by_name(ssp::SSD_ENTRY)
        .unwrap()
        .read_to_string(&mut ssd)
        .unwrap();
    (names, ssd)
}

fn fmus() -> std::path::PathBuf {
    common::fmu("RPDrive");
    common::fmu("FlexibleArm");
    common::fmu_dir()
}

#[test]
fn package_holds_the_ssd_and_both_fmus() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sub").join("rp.ssp");
    let written = ssp::write_ssp(&fmus(), &out, &SspOptions::default()).unwrap();
    let (names, ssd) = read_ssd(&out);
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(
        sorted,
        [
            "SystemStructure.ssd",
            "resources/FlexibleArm.fmu",
            "resources/RPDrive.fmu"
        ]
    );
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    for id in ["RPDrive", "FlexibleArm"] {
        let mut bytes = Vec::new();
        zip.by_name(&format!("resources/{id}.fmu"))
            .unwrap()
            .read_to_end(&mut bytes)
            .unwrap();
        assert_eq!(bytes, std::fs::read(common::fmu(id)).unwrap(), "{id}");
    }
    assert!(ssd.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    for needle in [
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"",
        "version=\"1.0\"",
        "<ssd:Component name=\"drive\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/RPDrive.fmu\"",
        "<ssd:Component name=\"arm\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/FlexibleArm.fmu\"",
        "<ssd:Connection startElement=\"drive\" startConnector=\"slider.a\" endElement=\"arm\" endConnector=\"base.a\"/>",
        "<ssd:Connection startElement=\"arm\" startConnector=\"arm.F_base\" endElement=\"drive\" endConnector=\"slider.F_arm\"/>",
        "<ssv:ParameterSet version=\"1.0\" name=\"initialValues\">",
        "<osp:FixedStepAlgorithm baseStepSize=\"0.0001\"/>",
        "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"1\">",
    ] {
        assert!(ssd.contains(needle), "the SSD lacks {needle}:\n{ssd}");
    }
    // The payload is the arm's residual mass as the arm FMU computes it.
    let arm = Fmu::load(&common::fmu("FlexibleArm")).unwrap();
    let m = ssp::residual_mass(&arm, &[]).unwrap();
    assert_eq!(written.m_residual, m);
    assert!((m - 0.0190).abs() < 5e-4, "arm.m_residual = {m}");
    assert!(ssd.contains(&format!(
        "<ssv:Parameter name=\"slider.m_payload\">\n                    <ssv:Real value=\"{m}\"/>"
    )));
    assert_eq!(PARAMETER_SET, "initialValues");
}

#[test]
fn bindings_follow_the_options_and_are_checked() {
    let drive = Fmu::load(&common::fmu("RPDrive")).unwrap();
    let arm = Fmu::load(&common::fmu("FlexibleArm")).unwrap();
    let opts = SspOptions {
        drive_values: vec![
            ("supply.f".into(), 50.0),
            ("motor.p".into(), 4.0),
            ("supply.mode".into(), 5.0),
        ],
        arm_values: vec![("arm.zeta".into(), 0.02)],
        ..SspOptions::default()
    };
    let spec = ssp::system_spec(drive.model(), arm.model(), 0.019, &opts).unwrap();
    let values = |i: usize| -> Vec<(String, f64)> {
        spec.components[i]
            .parameters
            .iter()
            .map(|p| (p.name.clone(), p.value))
            .collect()
    };
    assert_eq!(
        values(0),
        [
            ("supply.f".to_string(), 50.0),
            ("motor.p".to_string(), 4.0),
            ("supply.mode".to_string(), 5.0),
            ("slider.m_payload".to_string(), 0.019)
        ]
    );
    assert_eq!(values(1), [("arm.zeta".to_string(), 0.02)]);
    let ssd = ssp::system_structure(&spec);
    assert!(ssd.contains("<ssv:Integer value=\"4\"/>"), "{ssd}");
    // The supply mode is an Integer in FMI 2.0: bound as one, with an Integer connector.
    assert!(ssd.contains("<ssv:Integer value=\"5\"/>"), "{ssd}");
    assert!(ssd.contains("<ssd:Connector name=\"supply.mode\" kind=\"parameter\">"));
    assert_eq!(ssd.matches("<ssc:Integer/>").count(), 2, "{ssd}");
    assert!(ssd.contains("<ssd:Connector name=\"arm.zeta\" kind=\"parameter\">"));

    for (name, value, message) in [
        ("motor.speed", 1.0, "only parameters"),
        ("motor.p", 4.5, "whole number"),
        ("no.such", 1.0, "no variable"),
        ("slider.m_payload", 1.0, "arm.m_residual"),
    ] {
        let opts = SspOptions {
            drive_values: vec![(name.into(), value)],
            ..SspOptions::default()
        };
        let err = ssp::system_spec(drive.model(), arm.model(), 0.019, &opts)
            .unwrap_err()
            .to_string();
        assert!(err.contains(message), "{name}={value}: {err}");
    }

    // A foreign FMU's Enumeration is refused: the masters would drop its binding.
    let xml = fmu_build::packaging::xml::model_description(
        rp_fmu::variables::ModelKind::RpDrive,
        fmu_build::packaging::xml::FIXED_DATE,
    );
    let integer = "<Integer min=\"1\" max=\"5\" start=\"1\"/>";
    assert_eq!(xml.matches(integer).count(), 1, "supply.mode as written");
    let foreign = fmu_host::importer::ModelDescription::parse(&xml.replace(
        integer,
        "<Enumeration declaredType=\"SupplyMode\" start=\"1\"/>",
    ))
    .unwrap();
    let opts = SspOptions {
        drive_values: vec![("supply.mode".into(), 2.0)],
        ..SspOptions::default()
    };
    let err = ssp::system_spec(&foreign, arm.model(), 0.019, &opts)
        .unwrap_err()
        .to_string();
    assert!(err.contains("Enumeration"), "{err}");
}

#[test]
fn the_command_writes_the_package() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rp.ssp");
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["ssp", "--fmus"])
        .arg(fmus())
        .arg("--out")
        .arg(&out)
        .args(["--set-drive", "supply.f=40"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, ssd) = read_ssd(&out);
    assert!(ssd.contains("<ssv:Real value=\"40\"/>"), "{ssd}");

    let help = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["ssp", "--help"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(help.status.success() && text.contains("--set-drive") && text.contains("--fmus"));

    let bad = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(["ssp", "--fmus", "/nonexistent", "--out"])
        .arg(dir.path().join("x.ssp"))
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("/nonexistent/RPDrive.fmu"));
}
