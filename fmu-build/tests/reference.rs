//! The guide's generated reference tables (`docs/reference/`) are what `fmu-build docs` writes
//! from the variable table now, and every parameter and variable they and the FMUs describe
//! has what a user needs: a description, a unit (or `1`, dimensionless) on every Real, a source
//! on every parameter.

mod common;

use fmu_build::packaging::reference;
use rp_fmu::variables::{self, Causality, ModelKind, Type, UNITS};

#[test]
fn committed_reference_tables_are_current() {
    let dir = common::workspace().join("docs/reference");
    for (name, text) in reference::pages() {
        let path = dir.join(&name);
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run `cargo run --release -p fmu-build -- docs --out docs/reference` \
                 and commit docs/reference/",
                path.display()
            )
        });
        assert!(
            committed == text,
            "{} differs from the variable table: run `cargo run --release -p fmu-build -- docs \
             --out docs/reference` and commit docs/reference/",
            path.display()
        );
    }
    // No stale page of a model that is gone.
    let expected: Vec<String> = reference::pages().into_iter().map(|(n, _)| n).collect();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        assert!(
            expected.contains(&name),
            "docs/reference/{name} is no generated page"
        );
    }
}

#[test]
fn the_chapters_parameter_tables_are_current() {
    let guide = common::workspace().join("docs");
    let mut sections = 0;
    for entry in std::fs::read_dir(&guide).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|x| x != "md") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        sections += text.matches(reference::BEGIN).count();
        assert!(
            reference::splice(&text) == text,
            "{}: a parameter table differs from the variable table: run `cargo run --release \
             -p fmu-build -- docs` and commit docs/",
            path.display()
        );
    }
    assert!(
        sections >= 2,
        "the model and servo chapters have generated tables"
    );
}

#[test]
fn a_generated_section_lists_exactly_its_parameters() {
    let text = format!(
        "a\n{}motor. -->\nstale\n{}\nb\n",
        reference::BEGIN,
        reference::END
    );
    let spliced = reference::splice(&text);
    assert!(!spliced.contains("stale"));
    assert!(spliced.contains("| `motor.R` |") && spliced.contains("| `motor.p` |"));
    assert!(!spliced.contains("`arm.E`"));
    assert!(spliced.starts_with("a\n") && spliced.ends_with(&format!("{}\nb\n", reference::END)));
    assert_eq!(
        reference::splice(&spliced),
        spliced,
        "splicing is idempotent"
    );
}

#[test]
fn every_model_has_a_page_listing_each_of_its_variables() {
    for kind in ModelKind::ALL {
        let page = reference::page(kind);
        for v in variables::variables(kind) {
            assert!(
                page.contains(&format!("| `{}` |", v.name)),
                "{kind:?}: {} missing from its page",
                v.name
            );
        }
    }
}

#[test]
fn every_variable_has_a_description_and_every_real_a_unit() {
    for v in variables::table() {
        assert!(
            !v.description.trim().is_empty(),
            "{} has no description",
            v.name
        );
        if v.ty == Type::Real {
            let unit = v.unit.unwrap_or_else(|| {
                panic!(
                    "{} is a Real without a unit (declare `1` if it is dimensionless)",
                    v.name
                )
            });
            assert!(
                UNITS.iter().any(|u| u.name == unit),
                "{}: unit {unit}",
                v.name
            );
        } else {
            assert!(v.unit.is_none(), "{}: an {:?} with a unit", v.name, v.ty);
        }
    }
    let one = UNITS.iter().find(|u| u.name == "1").expect("the unit 1");
    assert_eq!(one.exponents, Some([0; 5]), "1 is dimensionless");
}

#[test]
fn every_parameter_has_a_source() {
    for kind in ModelKind::ALL {
        for v in variables::variables(kind).filter(|v| v.causality == Causality::Parameter) {
            let source = variables::parameter_source(v.slot);
            assert!(
                source.is_some_and(|s| !s.is_empty()),
                "{kind:?}: parameter {} has no source (variables::parameter_source)",
                v.name
            );
        }
    }
}
