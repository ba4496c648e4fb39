//! The FMI 3.0 FMUs: committed descriptions current, declarations consistent, archives laid
//! out as FMI 3.0 §2.5 says, binaries exporting exactly the 75 fmi3 functions. The packaged
//! FMUs are read from `RP_FMU_DIR/fmi3` (default `<workspace>/target/fmus/fmi3`); a missing
//! one fails, never skips.

mod common;

use fmu_build::packaging::package;
use fmu_build::packaging::symbols;
use fmu_build::packaging::xml::FIXED_DATE;
use fmu_build::packaging::xml3::{model_description, state_derivatives};
use fmu_host::Standard;
use rp_fmu::fmi2::description::guid;
use rp_fmu::fmi3::arrays::variables3;
use rp_fmu::fmi3::description::token;
use rp_fmu::variables::{self, Causality, ModelKind};
use std::fs::File;
use std::io::Read;

#[test]
fn committed_fmi3_descriptions_are_current() {
    for kind in ModelKind::ALL {
        let path = common::workspace()
            .join("modelDescription/fmi3")
            .join(format!("{}.xml", kind.identifier()));
        let committed = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; {}", path.display(), common::BUILD_HINT));
        assert!(
            committed == model_description(kind, FIXED_DATE),
            "{} is out of date with the variable table: {} (without SOURCE_DATE_EPOCH) and \
             commit modelDescription/fmi3/",
            path.display(),
            common::BUILD_HINT
        );
    }
}

#[test]
fn value_references_are_unique_and_time_is_the_one_independent() {
    for kind in ModelKind::ALL {
        let vars = variables3(kind);
        let mut vrs: Vec<u32> = vars.iter().map(|v| v.vr).collect();
        vrs.sort_unstable();
        vrs.dedup();
        assert_eq!(
            vrs.len(),
            vars.len(),
            "{kind:?}: duplicate value references"
        );
        let independent: Vec<&str> = vars
            .iter()
            .filter(|v| v.first().causality == Causality::Independent)
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(independent, ["time"], "{kind:?}");
        // Every row of the table is served exactly once, as a scalar or an array element.
        let rows: usize = vars.iter().map(|v| v.elements.len()).sum();
        assert_eq!(rows, variables::variables(kind).count(), "{kind:?}");
    }
}

#[test]
fn arm_w_mode_is_one_array_and_the_states_keep_their_order() {
    for kind in [ModelKind::FlexibleArm, ModelKind::RpSystem] {
        let w = variables3(kind)
            .iter()
            .find(|v| v.name == "arm.w_mode")
            .expect("arm.w_mode");
        assert!(w.array);
        assert_eq!(w.elements.len(), rp_fmu::model::params::MAX_MODES);
        let md = model_description(kind, FIXED_DATE);
        assert!(md.contains("name=\"arm.w_mode\""));
        assert!(!md.contains("arm.w_mode[1]"));
    }
    for kind in ModelKind::ALL {
        // The ContinuousStateDerivative elements, in order, are the state vector.
        let order: Vec<usize> = state_derivatives(kind)
            .iter()
            .flat_map(|(d, _)| d.elements.iter())
            .map(|e| match e.slot {
                variables::Slot::Derivative(i) => i,
                s => panic!("{kind:?}: {s:?} is not a derivative"),
            })
            .collect();
        assert_eq!(order, variables::state_indices(kind).to_vec());
    }
}

#[test]
fn tokens_differ_per_model_and_from_the_fmi2_guids() {
    let mut all: Vec<String> = ModelKind::ALL.iter().map(|k| token(*k)).collect();
    all.extend(ModelKind::ALL.iter().map(|k| guid(*k)));
    let n = all.len();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), n);
}

fn entries(kind: ModelKind) -> Vec<(String, Vec<u8>)> {
    let path = common::fmu(&format!("fmi3/{}", kind.identifier()));
    let mut zip = zip::ZipArchive::new(File::open(&path).unwrap()).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().unwrap().into_owned(), data)
        })
        .collect()
}

#[test]
fn fmi3_archives_hold_description_binary_and_documentation() {
    for kind in ModelKind::ALL {
        let id = kind.identifier();
        let e = entries(kind);
        let names: Vec<&str> = e.iter().map(|x| x.0.as_str()).collect();
        assert_eq!(
            &names[..3],
            [
                "modelDescription.xml".to_string(),
                format!("binaries/x86_64-linux/{id}.so"),
                "documentation/index.html".to_string()
            ]
        );
        let md = String::from_utf8(e[0].1.clone()).unwrap();
        let date = md
            .split("generationDateAndTime=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .expect("a generation date");
        let expected = package::files(kind, fmu_host::Standard::Fmi3, date).unwrap();
        let mut expected_names: Vec<String> = expected.iter().map(|f| f.0.clone()).collect();
        expected_names.insert(1, format!("binaries/x86_64-linux/{id}.so"));
        assert_eq!(names, expected_names, "{id}: archive entries");
        for (name, bytes) in &expected {
            let packed = &e.iter().find(|x| &x.0 == name).unwrap().1;
            assert!(
                packed == bytes,
                "{id}: {name} is stale: {}",
                common::BUILD_HINT
            );
        }
        for file in [
            "terminalsAndIcons/terminalsAndIcons.xml",
            "terminalsAndIcons/icon.png",
            "terminalsAndIcons/icon.svg",
            "extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml",
        ] {
            assert!(names.contains(&file), "{id}: no {file}");
        }
        assert!(md.contains("fmiVersion=\"3.0\""));
        assert!(md.contains(&format!("instantiationToken=\"{}\"", token(kind))));
    }
}

#[test]
fn fmi3_binaries_export_exactly_the_75_functions_and_fmi2_ones_none_of_them() {
    for kind in ModelKind::ALL {
        let e = entries(kind);
        let report = symbols::report(&e[1].1, Standard::Fmi3).unwrap();
        assert!(
            report.is_ok(),
            "{kind:?}: missing {:?}, extra {:?}, foreign {:?}",
            report.missing,
            report.extra,
            report.exports.foreign
        );
        assert_eq!(report.exports.functions.len(), 75);
        // Checked as FMI 2.0, the FMI 3.0 binary fails: it has none of the 44.
        let as2 = symbols::report(&e[1].1, Standard::Fmi2).unwrap();
        assert_eq!(as2.missing.len(), 44);
        assert!(!as2.exports.foreign.is_empty());
    }
}
