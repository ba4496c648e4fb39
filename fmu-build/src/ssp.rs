//! An SSP 1.0 package (System Structure and Parameterization) of RPDrive + FlexibleArm, or of
//! RPAxes + FlexibleArm (the whole robot split, [`SspOptions::drive`]), or of a plant and
//! RPController in its loop ([`write_control_ssp`]: connected by name, the step the
//! controller's sample time).
//!
//! The package is a zip archive with `SystemStructure.ssd` at its root and the two FMUs under
//! `resources/`. The SSD names the two components `drive` and `arm`, declares the connectors the
//! coupling needs, connects them the way [`crate::host::cosim`] couples the FMUs (the slider's
//! acceleration drives the arm's base, the arm's base force loads the slider; for RPAxes also
//! the frame's rate and angular acceleration, the base's acceleration along the arm, the arm's
//! force along it, its moment and its state-dependent inertia) and binds one inline parameter
//! set, [`PARAMETER_SET`], to each component. The drive's payload in that set is the arm's
//! rigid share as the arm FMU computes it (read through the C ABI, not typed in).
//!
//! What the two masters of the tests read from it (see their loaders): libcosim takes the
//! components, the connections, the first parameter set of each component and the step size
//! of the `com.opensimulationplatform` annotation of `DefaultExperiment`; ecos takes the
//! components, the connections and the parameter sets by name (applied when the simulation is
//! initialized with that name) and needs the step size from its caller. Both match element
//! names with their `ssd:`/`ssc:`/`ssv:` prefixes literally, so the writer uses exactly those.

use crate::coupling::{self, ARM_RESIDUAL_MASS, DRIVE_PAYLOAD};
use anyhow::{bail, ensure, Context, Result};
use fmu_host::cosim::Coupling;
use fmu_host::importer::{self, Fmu, ModelDescription, StartValues, VarType};
use fmu_host::Standard;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Namespace of `ssc:` (SystemStructureCommon).
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// Namespace of `ssd:` (SystemStructureDescription).
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// Namespace of `ssv:` (SystemStructureParameterValues).
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of the Open Simulation Platform's annotations (libcosim's step size).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// The annotation type libcosim reads.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

/// Name of the SSD file inside the package.
pub const SSD_ENTRY: &str = "SystemStructure.ssd";
/// Name of the inline parameter set of every component.
pub const PARAMETER_SET: &str = "initialValues";
/// Component name of RPDrive.
pub const DRIVE: &str = "drive";
/// Component name of FlexibleArm.
pub const ARM: &str = "arm";
/// The FMU files the package holds by default, as (component, model identifier).
pub const COMPONENTS: [(&str, &str); 2] = [(DRIVE, "RPDrive"), (ARM, "FlexibleArm")];

/// Outputs declared as connectors besides the coupled ones, so that a master's tooling shows
/// them (connections need only the coupled ones).
const DRIVE_OUTPUTS: [&str; 5] = [
    "motor.speed",
    "slider.x",
    "slider.v",
    "rot.phi",
    "rot.motor.speed",
];
const ARM_OUTPUTS: [&str; 1] = ["arm.w_tip"];

/// Options of [`write_ssp`].
#[derive(Clone, Debug)]
pub struct SspOptions {
    /// `DefaultExperiment` start time [s].
    pub start: f64,
    /// `DefaultExperiment` stop time [s].
    pub stop: f64,
    /// Fixed communication step [s] of the OSP annotation.
    pub step: f64,
    /// Parameter values of the drive (besides the payload, which comes from the arm).
    pub drive_values: StartValues,
    /// Parameter values of the arm.
    pub arm_values: StartValues,
    /// The drive's model: RPDrive (default) or RPAxes.
    pub drive: String,
}

impl Default for SspOptions {
    fn default() -> Self {
        SspOptions {
            start: 0.0,
            stop: 1.0,
            step: 1e-4,
            drive_values: Vec::new(),
            arm_values: Vec::new(),
            drive: "RPDrive".into(),
        }
    }
}

/// One parameter binding: name, type and value.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Variable name in the component's FMU.
    pub name: String,
    /// `Real`, `Integer` or `Boolean`.
    pub ty: VarType,
    /// The value (whole for Integer, 1 or 0 for Boolean).
    pub value: f64,
}

/// A component of the system.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// `resources/<Identifier>.fmu`.
    pub source: String,
    /// Connectors: (name, kind, type).
    pub connectors: Vec<(String, &'static str, VarType)>,
    /// The inline parameter set [`PARAMETER_SET`] (may be empty).
    pub parameters: Vec<Parameter>,
}

/// Everything the SSD states.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemSpec {
    /// The components.
    pub components: Vec<Component>,
    /// Connections: (start element, start connector, end element, end connector).
    pub connections: Vec<(String, String, String, String)>,
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Step [s].
    pub step: f64,
    /// What the SSD says of itself: the description, the system's name and its description
    /// (None: the drive and arm's, as [`write_ssd`] states them).
    pub title: Option<(String, String, String)>,
}

/// A parameter of `md` with `value`, checked: it must be a parameter (not a calculated one) of
/// type Real, Integer (the project's modes are Integer in FMI 2.0) or Boolean (1 for true, 0
/// for false: `slider.stops`). Enumerations, which a
/// foreign FMU may declare, are refused: libcosim and ecos drop FMI 2.0 Enumeration variables
/// from the FMU's interface, so a binding to one would be lost.
fn parameter(md: &ModelDescription, name: &str, value: f64) -> Result<Parameter> {
    let v = md.require(name)?;
    ensure!(
        v.causality == "parameter",
        "{} {name}: only parameters can be bound, it is a {} variable",
        md.model_identifier,
        v.causality
    );
    ensure!(value.is_finite(), "{name}: the value must be finite");
    match v.ty {
        VarType::Real => {}
        VarType::Integer => ensure!(
            value.fract() == 0.0 && value.abs() <= f64::from(i32::MAX),
            "{name} is an Integer: {value} is not a whole number"
        ),
        VarType::Boolean => ensure!(
            value == 0.0 || value == 1.0,
            "{name} is a Boolean: {value} is neither 1 (true) nor 0 (false)"
        ),
        VarType::Enumeration => bail!(
            "{name} is an Enumeration: libcosim and ecos ignore Enumeration variables, so \
             an SSP binding of it would be dropped"
        ),
        other => bail!("{name} is a {other:?} variable"),
    }
    Ok(Parameter {
        name: name.to_string(),
        ty: v.ty,
        value,
    })
}

/// Replaces or appends `p` in `list` (the last value given for a name wins).
fn put(list: &mut Vec<Parameter>, p: Parameter) {
    match list.iter_mut().find(|q| q.name == p.name) {
        Some(q) => *q = p,
        None => list.push(p),
    }
}

/// The arm's residual mass: the FMU is instantiated with `arm_values` set and asked for
/// `arm.m_residual` in initialization mode, where a calculated parameter is known.
pub fn residual_mass(arm: &Fmu, arm_values: &[(String, f64)]) -> Result<f64> {
    let payload = payload_values(arm, &coupling::translational(), arm_values)?;
    Ok(payload[0].1)
}

/// The drive's payload parameters of `coupling` with the values the arm FMU computes for them
/// (its calculated parameters, asked for in initialization mode with `arm_values` set).
pub fn payload_values(
    arm: &Fmu,
    coupling: &Coupling,
    arm_values: &[(String, f64)],
) -> Result<Vec<(String, f64)>> {
    let mut inst = arm.instantiate("ssp_residual_mass", false)?;
    inst.setup_experiment(None, 0.0, None)?;
    importer::set_start_values(&mut inst, arm_values)?;
    inst.enter_initialization_mode()?;
    let mut out = Vec::new();
    for (from, to) in coupling.parameters {
        let v = inst.get_real(*from)?;
        ensure!(v.is_finite(), "{from} = {v} is not finite");
        out.push((to.to_string(), v));
    }
    inst.exit_initialization_mode()?;
    inst.terminate()?;
    let m = out[0].1;
    ensure!(m >= 0.0, "{ARM_RESIDUAL_MASS} = {m} is no mass");
    Ok(out)
}

/// The system of the two FMUs described by `drive` and `arm` (the arm's residual mass is
/// `m_residual`), with the parameter values of `opts`.
pub fn system_spec(
    drive: &ModelDescription,
    arm: &ModelDescription,
    m_residual: f64,
    opts: &SspOptions,
) -> Result<SystemSpec> {
    system_spec_with(
        drive,
        arm,
        &coupling::translational(),
        &[(DRIVE_PAYLOAD.to_string(), m_residual)],
        opts,
    )
}

/// The system of the two FMUs coupled as `coupling` says, the drive's payload parameters
/// bound to `payload` (name, value).
pub fn system_spec_with(
    drive: &ModelDescription,
    arm: &ModelDescription,
    coupling: &Coupling,
    payload: &[(String, f64)],
    opts: &SspOptions,
) -> Result<SystemSpec> {
    ensure!(
        opts.step > 0.0 && opts.stop > opts.start,
        "need step > 0 and stop > start (got step {}, start {}, stop {})",
        opts.step,
        opts.start,
        opts.stop
    );
    for md in [drive, arm] {
        // SSP 1.0 (2019) names FMI 1.0 and 2.0 components; its masters here load those.
        ensure!(
            md.standard == Standard::Fmi2,
            "{} is an FMI {} FMU: an SSP 1.0 package holds FMI 2.0 FMUs",
            md.model_identifier,
            md.fmi_version
        );
    }
    let to_arm: Vec<(&str, &str)> = coupling
        .to_arm_first
        .iter()
        .chain(coupling.to_arm)
        .copied()
        .collect();
    for (d, a) in to_arm.iter().copied().chain(
        coupling
            .to_drive
            .iter()
            .chain(coupling.parameters)
            .map(|(a, d)| (*d, *a)),
    ) {
        drive
            .require(d)
            .and_then(|_| arm.require(a))
            .context("these FMUs cannot be coupled as drive and arm")?;
    }
    // The drive's set: its supply frequency as declared (so the set states it), the user's
    // values, and the payload, which always follows the arm.
    let mut drive_params = Vec::new();
    if let Some(f) = drive.variable("supply.f").and_then(|v| v.start.as_deref()) {
        let f: f64 = f
            .trim()
            .parse()
            .with_context(|| format!("supply.f start=\"{f}\""))?;
        put(&mut drive_params, parameter(drive, "supply.f", f)?);
    }
    for (name, value) in &opts.drive_values {
        if let Some((from, _)) = coupling.parameters.iter().find(|(_, to)| to == name) {
            bail!("{name} is the arm's {from}; set the arm's parameters instead");
        }
        put(&mut drive_params, parameter(drive, name, *value)?);
    }
    for (name, value) in payload {
        put(&mut drive_params, parameter(drive, name, *value)?);
    }
    let mut arm_params = Vec::new();
    for (name, value) in &opts.arm_values {
        put(&mut arm_params, parameter(arm, name, *value)?);
    }

    let connectors = |md: &ModelDescription,
                      coupled: &[(&str, &'static str)],
                      outputs: &[&str],
                      params: &[Parameter]|
     -> Result<Vec<(String, &'static str, VarType)>> {
        let mut c = Vec::new();
        let mut add = |name: &str, kind: &'static str| -> Result<()> {
            if c.iter().any(|(n, _, _): &(String, _, _)| n == name) {
                return Ok(());
            }
            let v = md.require(name)?;
            c.push((name.to_string(), kind, v.ty));
            Ok(())
        };
        for (name, kind) in coupled {
            add(name, kind)?;
        }
        for name in outputs {
            if md.variable(name).is_some() {
                add(name, "output")?;
            }
        }
        for p in params {
            add(&p.name, "parameter")?;
        }
        Ok(c)
    };
    let mut drive_coupled: Vec<(&str, &'static str)> = Vec::new();
    let mut arm_coupled: Vec<(&str, &'static str)> = Vec::new();
    for (d, a) in &to_arm {
        drive_coupled.push((d, "output"));
        arm_coupled.push((a, "input"));
    }
    for (a, d) in coupling.to_drive {
        drive_coupled.push((d, "input"));
        arm_coupled.push((a, "output"));
    }
    for (a, _) in coupling.parameters {
        arm_coupled.push((a, "calculatedParameter"));
    }
    let drive_c = connectors(drive, &drive_coupled, &DRIVE_OUTPUTS, &drive_params)?;
    let arm_c = connectors(arm, &arm_coupled, &ARM_OUTPUTS, &arm_params)?;
    let source = |id: &str| format!("resources/{id}.fmu");
    Ok(SystemSpec {
        components: vec![
            Component {
                name: DRIVE.into(),
                source: source(&drive.model_identifier),
                connectors: drive_c,
                parameters: drive_params,
            },
            Component {
                name: ARM.into(),
                source: source(&arm.model_identifier),
                connectors: arm_c,
                parameters: arm_params,
            },
        ],
        connections: to_arm
            .iter()
            .map(|(d, a)| (DRIVE.into(), d.to_string(), ARM.into(), a.to_string()))
            .chain(
                coupling
                    .to_drive
                    .iter()
                    .map(|(a, d)| (ARM.into(), a.to_string(), DRIVE.into(), d.to_string())),
            )
            .collect(),
        start: opts.start,
        stop: opts.stop,
        step: opts.step,
        title: None,
    })
}

/// Component name of the plant in a closed-loop package.
pub const PLANT: &str = "plant";
/// Component name of RPController.
pub const CONTROLLER: &str = "controller";

/// The system of a plant (`plant`) and RPController (`controller`, whose inputs and outputs
/// carry the names of the plant's variables): every controller input connected from the plant
/// output of its name, every controller output to the plant input of its name, the plant's
/// values of `opts` (`drive_values`) and the controller's (`arm_values`) bound as parameter
/// sets, the step the controller's sample time unless `opts.step` says otherwise.
pub fn control_spec(
    plant: &ModelDescription,
    controller: &ModelDescription,
    opts: &SspOptions,
) -> Result<SystemSpec> {
    for md in [plant, controller] {
        ensure!(
            md.standard == Standard::Fmi2,
            "{} is an FMI {} FMU: an SSP 1.0 package holds FMI 2.0 FMUs",
            md.model_identifier,
            md.fmi_version
        );
    }
    let reads: Vec<String> = controller
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| v.name.clone())
        .collect();
    let drives: Vec<String> = controller.outputs().map(|v| v.name.clone()).collect();
    ensure!(
        !reads.is_empty() && !drives.is_empty(),
        "{} has no inputs or no outputs to connect",
        controller.model_identifier
    );
    for name in &reads {
        let v = plant
            .require(name)
            .context("the controller reads what the plant lacks")?;
        ensure!(
            v.causality == "output",
            "{name} is no output of {}",
            plant.model_identifier
        );
    }
    for name in &drives {
        let v = plant
            .require(name)
            .context("the controller drives what the plant lacks")?;
        ensure!(
            v.causality == "input",
            "{name} is no input of {}",
            plant.model_identifier
        );
    }
    let mut plant_params = Vec::new();
    for (name, value) in &opts.drive_values {
        put(&mut plant_params, parameter(plant, name, *value)?);
    }
    let mut ctrl_params = Vec::new();
    for (name, value) in &opts.arm_values {
        put(&mut ctrl_params, parameter(controller, name, *value)?);
    }
    let mut plant_c: Vec<(String, &'static str, VarType)> = Vec::new();
    let mut ctrl_c: Vec<(String, &'static str, VarType)> = Vec::new();
    for name in &reads {
        plant_c.push((name.clone(), "output", VarType::Real));
        ctrl_c.push((name.clone(), "input", VarType::Real));
    }
    for name in &drives {
        plant_c.push((name.clone(), "input", VarType::Real));
        ctrl_c.push((name.clone(), "output", VarType::Real));
    }
    for name in ["slider.x", "arm.w_tip", "motor.i_q"] {
        if plant
            .variable(name)
            .is_some_and(|v| v.causality == "output")
            && !plant_c.iter().any(|(n, _, _)| n == name)
        {
            plant_c.push((name.into(), "output", VarType::Real));
        }
    }
    for (list, params) in [(&mut plant_c, &plant_params), (&mut ctrl_c, &ctrl_params)] {
        for p in params {
            if !list.iter().any(|(n, _, _)| *n == p.name) {
                list.push((p.name.clone(), "parameter", p.ty));
            }
        }
    }
    let step = if opts.step > 0.0 {
        opts.step
    } else {
        controller
            .default_experiment
            .step
            .context("the controller states no stepSize")?
    };
    ensure!(opts.stop > opts.start, "need stop > start");
    let source = |id: &str| format!("resources/{id}.fmu");
    Ok(SystemSpec {
        components: vec![
            Component {
                name: PLANT.into(),
                source: source(&plant.model_identifier),
                connectors: plant_c,
                parameters: plant_params,
            },
            Component {
                name: CONTROLLER.into(),
                source: source(&controller.model_identifier),
                connectors: ctrl_c,
                parameters: ctrl_params,
            },
        ],
        connections: reads
            .iter()
            .map(|n| (PLANT.into(), n.clone(), CONTROLLER.into(), n.clone()))
            .chain(
                drives
                    .iter()
                    .map(|n| (CONTROLLER.into(), n.clone(), PLANT.into(), n.clone())),
            )
            .collect(),
        start: opts.start,
        stop: opts.stop,
        step,
        title: Some((
            format!(
                "The RP arm's vibration control: {} in the loop with {}",
                controller.model_identifier, plant.model_identifier
            ),
            "ClosedLoop".into(),
            format!(
                "{} drive the controller; its {} drive the plant (connected by name)",
                reads.join(", "),
                drives.join(", ")
            ),
        )),
    })
}

/// Writes the SSP package `out` of the plant `opts.drive` (RPSystem by default in the CLI) and
/// RPController, both from `fmu_dir` ([`control_spec`]).
pub fn write_control_ssp(fmu_dir: &Path, out: &Path, opts: &SspOptions) -> Result<SspOutput> {
    let paths: Vec<PathBuf> = [opts.drive.as_str(), "RPController"]
        .iter()
        .map(|id| fmu_dir.join(format!("{id}.fmu")))
        .collect();
    for p in &paths {
        ensure!(p.is_file(), "{} is missing", p.display());
    }
    let plant = Fmu::load(&paths[0]).context("loading the plant FMU")?;
    let controller = Fmu::load(&paths[1]).context("loading the controller FMU")?;
    let spec = control_spec(plant.model(), controller.model(), opts)?;
    write_package(out, &spec, &paths)?;
    Ok(SspOutput {
        path: out.to_path_buf(),
        spec,
        m_residual: 0.0,
        payload: Vec::new(),
    })
}

/// The archive: the SSD of `spec` and the FMUs at `paths` (in the components' order).
fn write_package(out: &Path, spec: &SystemSpec, paths: &[PathBuf]) -> Result<()> {
    let ssd = system_structure(spec);
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let write = || -> Result<()> {
        let mut zip = ZipWriter::new(BufWriter::new(File::create(out)?));
        let base = SimpleFileOptions::default()
            .last_modified_time(DateTime::default())
            .unix_permissions(0o644);
        zip.start_file(
            SSD_ENTRY,
            base.compression_method(CompressionMethod::Deflated),
        )?;
        zip.write_all(ssd.as_bytes())?;
        for (c, p) in spec.components.iter().zip(paths) {
            let bytes = std::fs::read(p).with_context(|| format!("reading {}", p.display()))?;
            // An FMU is compressed already: store it.
            zip.start_file(
                c.source.as_str(),
                base.compression_method(CompressionMethod::Stored),
            )?;
            zip.write_all(&bytes)?;
        }
        zip.finish()?.flush()?;
        Ok(())
    };
    write().with_context(|| format!("writing {}", out.display()))
}

fn type_element(ty: VarType, prefix: &str) -> String {
    let t = match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration => "Enumeration",
        // Only FMI 3.0 has other types, and system_spec refuses FMI 3.0 FMUs.
        VarType::Other(t) => t,
    };
    format!("{prefix}:{t}")
}

/// A double as the shortest text that reads back to the same value.
fn real(x: f64) -> String {
    format!("{x}")
}

struct Doc {
    w: Writer<Vec<u8>>,
}

impl Doc {
    fn tag<'a>(name: &'a str, attrs: &'a [(&'a str, String)]) -> BytesStart<'a> {
        BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
    }

    fn start(&mut self, name: &str, attrs: &[(&str, String)]) -> std::io::Result<()> {
        self.w.write_event(Event::Start(Self::tag(name, attrs)))
    }

    fn empty(&mut self, name: &str, attrs: &[(&str, String)]) -> std::io::Result<()> {
        self.w.write_event(Event::Empty(Self::tag(name, attrs)))
    }

    fn end(&mut self, name: &str) -> std::io::Result<()> {
        self.w.write_event(Event::End(BytesEnd::new(name)))
    }
}

/// The text of `SystemStructure.ssd` for `spec`.
pub fn system_structure(spec: &SystemSpec) -> String {
    let mut doc = Doc {
        w: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    write_ssd(&mut doc, spec).expect("writing XML into memory cannot fail");
    let mut text = String::from_utf8(doc.w.into_inner()).expect("the writer writes UTF-8");
    text.push('\n');
    text
}

fn write_ssd(doc: &mut Doc, spec: &SystemSpec) -> std::io::Result<()> {
    let robot = spec
        .components
        .first()
        .is_some_and(|c| c.source.ends_with("RPAxes.fmu"));
    let (description, system, coupling) = if let Some((d, s, c)) = &spec.title {
        (d.as_str(), s.as_str(), c.as_str())
    } else if robot {
        (
            "The whole RP robot: RPAxes (both motors, the turning frame, the screw, the slider) coupled with FlexibleArm",
            "AxesAndArm",
            "rot.omega, slider.a_x, slider.a_y and rot.alpha drive the arm's base; the arm's reaction (arm.F_base, arm.F_axial, arm.M_base, arm.I_*) loads the slider and the frame; the drive carries the arm's rigid share",
        )
    } else {
        (
            "RP flexible manipulator: RPDrive (PMSM, ball screw, slider) coupled with FlexibleArm",
            "DriveAndArm",
            "slider.a drives the arm's base, arm.F_base loads the slider; the drive carries the arm's residual mass",
        )
    };
    doc.w
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    doc.start(
        "ssd:SystemStructureDescription",
        &[
            ("xmlns:ssc", NS_SSC.into()),
            ("xmlns:ssd", NS_SSD.into()),
            ("xmlns:ssv", NS_SSV.into()),
            ("xmlns:osp", NS_OSP.into()),
            ("version", "1.0".into()),
            ("name", "RPManipulator".into()),
            ("description", description.into()),
            (
                "generationTool",
                rp_fmu::fmi2::description::GENERATION_TOOL.into(),
            ),
        ],
    )?;
    doc.start(
        "ssd:System",
        &[("name", system.into()), ("description", coupling.into())],
    )?;
    doc.start("ssd:Elements", &[])?;
    for c in &spec.components {
        doc.start(
            "ssd:Component",
            &[
                ("name", c.name.clone()),
                ("type", "application/x-fmu-sharedlibrary".into()),
                ("source", c.source.clone()),
                ("implementation", "CoSimulation".into()),
            ],
        )?;
        doc.start("ssd:Connectors", &[])?;
        for (name, kind, ty) in &c.connectors {
            doc.start(
                "ssd:Connector",
                &[("name", name.clone()), ("kind", (*kind).into())],
            )?;
            doc.empty(&type_element(*ty, "ssc"), &[])?;
            doc.end("ssd:Connector")?;
        }
        doc.end("ssd:Connectors")?;
        if !c.parameters.is_empty() {
            doc.start("ssd:ParameterBindings", &[])?;
            doc.start(
                "ssd:ParameterBinding",
                &[("type", "application/x-ssp-parameter-set".into())],
            )?;
            doc.start("ssd:ParameterValues", &[])?;
            doc.start(
                "ssv:ParameterSet",
                &[("version", "1.0".into()), ("name", PARAMETER_SET.into())],
            )?;
            doc.start("ssv:Parameters", &[])?;
            for p in &c.parameters {
                doc.start("ssv:Parameter", &[("name", p.name.clone())])?;
                let value = match p.ty {
                    VarType::Integer => format!("{}", p.value as i64),
                    VarType::Boolean => (p.value != 0.0).to_string(),
                    _ => real(p.value),
                };
                doc.empty(&type_element(p.ty, "ssv"), &[("value", value)])?;
                doc.end("ssv:Parameter")?;
            }
            doc.end("ssv:Parameters")?;
            doc.end("ssv:ParameterSet")?;
            doc.end("ssd:ParameterValues")?;
            doc.end("ssd:ParameterBinding")?;
            doc.end("ssd:ParameterBindings")?;
        }
        doc.end("ssd:Component")?;
    }
    doc.end("ssd:Elements")?;
    doc.start("ssd:Connections", &[])?;
    for (se, sc, ee, ec) in &spec.connections {
        doc.empty(
            "ssd:Connection",
            &[
                ("startElement", se.clone()),
                ("startConnector", sc.clone()),
                ("endElement", ee.clone()),
                ("endConnector", ec.clone()),
            ],
        )?;
    }
    doc.end("ssd:Connections")?;
    doc.end("ssd:System")?;
    doc.start(
        "ssd:DefaultExperiment",
        &[
            ("startTime", real(spec.start)),
            ("stopTime", real(spec.stop)),
        ],
    )?;
    doc.start("ssd:Annotations", &[])?;
    doc.start("ssc:Annotation", &[("type", OSP_ANNOTATION.into())])?;
    doc.start("osp:Algorithm", &[])?;
    doc.empty(
        "osp:FixedStepAlgorithm",
        &[("baseStepSize", real(spec.step))],
    )?;
    doc.end("osp:Algorithm")?;
    doc.end("ssc:Annotation")?;
    doc.end("ssd:Annotations")?;
    doc.end("ssd:DefaultExperiment")?;
    doc.end("ssd:SystemStructureDescription")?;
    Ok(())
}

/// What [`write_ssp`] wrote.
#[derive(Clone, Debug)]
pub struct SspOutput {
    /// The package.
    pub path: PathBuf,
    /// What its SSD states.
    pub spec: SystemSpec,
    /// The arm's residual mass bound to the drive's payload [kg].
    pub m_residual: f64,
    /// Every payload parameter bound (RPAxes: mass, first and second moments too).
    pub payload: Vec<(String, f64)>,
}

/// Writes the SSP package `out` from the drive's FMU (`RPDrive.fmu`, or `RPAxes.fmu` as
/// `opts.drive` says) and `FlexibleArm.fmu` in `fmu_dir`.
pub fn write_ssp(fmu_dir: &Path, out: &Path, opts: &SspOptions) -> Result<SspOutput> {
    let coupling = coupling::for_drive(&opts.drive)?;
    let paths: Vec<PathBuf> = [opts.drive.as_str(), COMPONENTS[1].1]
        .iter()
        .map(|id| fmu_dir.join(format!("{id}.fmu")))
        .collect();
    for p in &paths {
        ensure!(p.is_file(), "{} is missing", p.display());
    }
    let drive = Fmu::load(&paths[0]).context("loading the drive FMU")?;
    let arm = Fmu::load(&paths[1]).context("loading the arm FMU")?;
    ensure!(
        drive.model().model_identifier == opts.drive,
        "{} holds {}, not {}",
        paths[0].display(),
        drive.model().model_identifier,
        opts.drive
    );
    let payload = payload_values(&arm, &coupling, &opts.arm_values)
        .context("reading the arm's rigid share")?;
    let m_residual = payload[0].1;
    let spec = system_spec_with(drive.model(), arm.model(), &coupling, &payload, opts)?;
    write_package(out, &spec, &paths)?;
    Ok(SspOutput {
        path: out.to_path_buf(),
        spec,
        m_residual,
        payload,
    })
}
