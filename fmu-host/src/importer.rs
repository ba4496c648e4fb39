//! The host's entry: loading a packaged `.fmu` of FMI 2.0 or FMI 3.0 (chosen by its model
//! description's `fmiVersion`) through the C ABI, exactly as a third-party tool would, so the
//! tests exercise the archive, the model description and the exports together rather than
//! the Rust code behind them; and the standard run of one FMU.
//!
//! The parts live beside it, from the bottom up: [`super::description`] (the model
//! description), [`super::log`] (statuses, messages, errors), [`super::library`] (the binary
//! and its two API tables), [`super::instance`] (an instance of either standard) and
//! [`super::run`] (experiment, grid, recorder, table). Their public items are named here too,
//! so `host::importer::X` stays the one path to the host's API.

pub use super::description::{
    DefaultExperiment, Element, Layout, ModelDescription, ScalarVariable, VarType,
};
pub use super::instance::{Instance, Var};
pub use super::library::file_uri;
pub use super::log::{FmiError, LogMessage, Status};
pub use super::run::{
    experiment, grid, number, set_start_values, Latencies, LatencyDistribution, Recorder,
    SimOptions, StartValues, Table,
};

use super::library::{self, Shared};
use anyhow::{ensure, Context, Result};
use std::path::Path;
use std::sync::Arc;

/// A loaded `.fmu`: extracted to a temporary folder, its binary opened.
pub struct Fmu {
    shared: Arc<Shared>,
}

impl Fmu {
    /// Unzips the archive at `path`, reads its model description and opens
    /// `binaries/linux64/<modelIdentifier>.so` (FMI 2.0) or
    /// `binaries/x86_64-linux/<modelIdentifier>.so` (FMI 3.0).
    pub fn load(path: &Path) -> Result<Fmu> {
        let dir = crate::archive::unpack(path)?;
        let md_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path)
            .with_context(|| format!("{} has no modelDescription.xml", path.display()))?;
        let model = ModelDescription::parse(&xml)
            .with_context(|| format!("reading modelDescription.xml of {}", path.display()))?;
        let (rel, so) = library::binary(dir.path(), &model);
        ensure!(so.is_file(), "{} has no {rel}", path.display());
        Ok(Fmu {
            shared: Arc::new(library::open(&so, model, dir)?),
        })
    }

    /// The model description.
    pub fn model(&self) -> &ModelDescription {
        &self.shared.model
    }

    /// The folder the archive was extracted to (deleted when the last instance is gone).
    pub fn dir(&self) -> &Path {
        self.shared.dir.path()
    }

    /// Instantiates a co-simulation instance called `name`, with the FMU's debug logging on
    /// or off. The instance's messages are collected; warnings and errors are also printed
    /// to stderr, and with `logging` every message is.
    pub fn instantiate(&self, name: &str, logging: bool) -> Result<Instance> {
        Instance::new(&self.shared, name, &self.shared.model.token, logging)
    }

    /// [`Fmu::instantiate`] with FMI 3.0's eventModeUsed = `event_mode` (the host then drives
    /// Event Mode: input clocks, the events the FMU reports); FMI 2.0 ignores it.
    pub fn instantiate_with_events(
        &self,
        name: &str,
        logging: bool,
        event_mode: bool,
    ) -> Result<Instance> {
        Instance::new_with_events(
            &self.shared,
            name,
            &self.shared.model.token,
            logging,
            event_mode,
        )
    }

    /// [`Fmu::instantiate`] with a given GUID or instantiation token (to test that a wrong
    /// one is refused).
    pub fn instantiate_with(&self, name: &str, token: &str, logging: bool) -> Result<Instance> {
        Instance::new(&self.shared, name, token, logging)
    }
}

/// Runs the FMU at `fmu_path` the standard way (instantiate, setup, start values, enter and
/// exit initialization, DoStep to the stop time) and records the chosen variables at the
/// start and after every step.
pub fn simulate(fmu_path: &Path, opts: &SimOptions) -> Result<Table> {
    simulate_timed(fmu_path, opts).map(|(table, _)| table)
}

/// [`simulate`], with each DoStep's latency (the C call alone, in call order).
pub fn simulate_timed(fmu_path: &Path, opts: &SimOptions) -> Result<(Table, Latencies)> {
    let fmu = Fmu::load(fmu_path)?;
    let md = fmu.model();
    let (start, stop, h, tol) = experiment(md, opts.start, opts.stop, opts.step, opts.tolerance);
    let steps = grid(start, stop, h)?;
    let names: Vec<String> = if opts.outputs.is_empty() {
        md.outputs().map(|v| v.name.clone()).collect()
    } else {
        opts.outputs.clone()
    };
    let recorder = Recorder::new(md, &names)?;
    let mut inst = fmu.instantiate(&md.model_identifier, opts.logging)?;
    if opts.logging {
        inst.set_debug_logging(true, &[])?;
    }
    inst.setup_experiment(tol, start, Some(stop))?;
    set_start_values(&mut inst, &opts.start_values)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let mut table = Table::new(names);
    table.reserve(steps.len() + 1);
    table.push(start, &recorder.read(&mut inst)?);
    let mut latencies = Latencies {
        samples: Vec::with_capacity(steps.len()),
    };
    for (k, (t, step)) in steps.iter().enumerate() {
        let took = inst
            .do_step_timed(*t, *step)
            .with_context(|| format!("communication step {k} at t = {t}"))?;
        latencies.samples.push(took.as_secs_f64());
        let now = if k + 1 < steps.len() {
            start + (k + 1) as f64 * h
        } else {
            stop
        };
        table.push(now, &recorder.read(&mut inst)?);
    }
    inst.terminate()?;
    Ok((table, latencies))
}
