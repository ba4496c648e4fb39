//! The panic barrier in the binary as packaged: a library built with the portable link (zig's
//! linker and its bundled unwinder, not the system's libgcc_s) and the test-only `panic-probe`
//! feature, whose fmi2Terminate panics, is loaded through the C ABI. The panic must come back
//! as fmi2Error with a message, and the instance must stay usable after fmi2Reset. A panic that
//! escaped would abort this process: this binary holds only this test, so the abort fails it.

use fmu_build::packaging::pipeline::{self, CompileOptions};
use fmu_build::packaging::portable::Linking;
use fmu_build::packaging::{dependencies, package};
use fmu_host::importer::{FmiError, Fmu, Status};
use fmu_host::Standard;
use rp_fmu::variables::ModelKind;

#[test]
fn a_panic_inside_an_export_of_the_portable_build_returns_fmi2error() {
    let so = pipeline::compile(&CompileOptions {
        linking: Linking::Portable,
        standard: Standard::Fmi2,
        features: vec!["panic-probe".into()],
    })
    .unwrap_or_else(|e| panic!("{e:#}"));
    let deps = dependencies::check(&so).unwrap_or_else(|e| panic!("{e:#}"));
    assert!(
        !deps.needed.iter().any(|n| n == "libgcc_s.so.1"),
        "the portable link unwinds without libgcc_s: {}",
        deps.summary()
    );
    let dir = tempfile::tempdir().unwrap();
    let fmu = package::package(ModelKind::RpSystem, &so, dir.path()).unwrap();
    let fmu = Fmu::load(&fmu).unwrap();
    let mut inst = fmu.instantiate("probe", false).unwrap();
    let init = |inst: &mut fmu_host::importer::Instance| {
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.do_step(0.0, 1e-3).unwrap();
    };
    init(&mut inst);

    let err = inst
        .terminate()
        .expect_err("the probe panics in fmi2Terminate");
    let e = err
        .chain()
        .find_map(|c| c.downcast_ref::<FmiError>())
        .unwrap_or_else(|| panic!("not an FMI error: {err:#}"));
    assert_eq!(e.status, Some(Status::Error), "{err:#}");
    assert!(
        e.messages
            .iter()
            .any(|m| m.text.contains("a panic was caught")),
        "the caught panic is logged: {err:#}"
    );

    // The process lives and the instance recovers as after any fmi2Error.
    inst.reset().unwrap();
    init(&mut inst);
    let w = inst.get_real("arm.w_tip").unwrap();
    assert!(w.is_finite(), "{w}");
}
