//! `fmu-build`: builds, checks and runs the RP manipulator FMUs.

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use fmu_build::analysis::campbell;
use fmu_build::analysis::crosscheck;
use fmu_build::analysis::modes;
use fmu_build::coupling;
use fmu_build::packaging::dependencies;
use fmu_build::packaging::pipeline::{self, BuildOptions};
use fmu_build::packaging::portable::Linking;
use fmu_build::packaging::symbols;
use fmu_build::ssp;
use fmu_build::study::experiments;
use fmu_build::study::sweep;
use fmu_host::cosim::CosimOptions;
use fmu_host::importer::{self, number, SimOptions, Table};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "fmu-build",
    version,
    about = "Builds, checks and runs the RP manipulator FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Compile the library, check its exports, write modelDescription/*.xml and pack the FMUs
    Build {
        /// Folder for the FMI 2.0 FMUs (RPDrive.fmu ... RPController.fmu); fmi3/ for FMI 3.0
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Pack even if the exports are not exactly the FMI 2.0 API (reported as a warning)
        #[arg(long)]
        skip_symbol_check: bool,
        /// Link with the system's toolchain instead of the portable zig link (also
        /// RP_FMU_NATIVE_LINK=1); the binaries then need this machine's glibc
        #[arg(long)]
        native_link: bool,
    },
    /// Pack RPController (FMI 2.0 and FMI 3.0) from a controller design file (the JSON of
    /// `python -m rpstudy control design`); `build` packs the default, designs/lqg.json
    Controller {
        /// The design file
        design: PathBuf,
        /// Folder for RPController.fmu (FMI 2.0) and fmi3/RPController.fmu
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Link with the system's toolchain instead of the portable zig link
        #[arg(long)]
        native_link: bool,
    },
    /// Simulate one FMU (FMI 2.0 or FMI 3.0, co-simulation) through its C interface
    Run {
        /// The .fmu file
        fmu: PathBuf,
        /// Start time [s] (default: the FMU's DefaultExperiment)
        #[arg(long)]
        start: Option<f64>,
        /// Stop time [s]
        #[arg(long)]
        stop: Option<f64>,
        /// Communication step [s]
        #[arg(long)]
        step: Option<f64>,
        /// Relative tolerance of the FMU's integrator
        #[arg(long)]
        tolerance: Option<f64>,
        /// Start value of a parameter or input, e.g. --set supply.f=40 (repeatable)
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set: Vec<(String, f64)>,
        /// Variable to record (repeatable; default: every output)
        #[arg(long = "output", value_name = "NAME")]
        output: Vec<String>,
        /// Write the results to this CSV file
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Turn on the FMU's debug logging and print every message
        #[arg(long)]
        log: bool,
        /// Time every DoStep (the C call alone) and print the latency distribution: median,
        /// 99th and 99.9th percentile, maximum, max / median and max / step
        #[arg(long)]
        timing: bool,
        /// DoSteps at the start left out of the distribution as warm-up (--timing; their
        /// maximum is printed beside it)
        #[arg(long, value_name = "N", default_value_t = 10, requires = "timing")]
        warmup: usize,
        /// Run the experiment N times and take each DoStep's shortest latency of the N runs
        /// (--timing): what the machine's interruptions add to single runs is left out
        #[arg(long, value_name = "N", default_value_t = 1, requires = "timing",
              value_parser = clap::value_parser!(u32).range(1..))]
        repeat: u32,
    },
    /// Co-simulate RPDrive (or RPAxes, the whole robot's drive) with FlexibleArm (each FMI
    /// 2.0 or FMI 3.0)
    Cosim {
        /// The RPDrive or RPAxes .fmu
        #[arg(long, value_name = "FMU")]
        drive: PathBuf,
        /// The FlexibleArm .fmu
        #[arg(long, value_name = "FMU")]
        arm: PathBuf,
        /// Start time [s] (default: the drive's DefaultExperiment)
        #[arg(long)]
        start: Option<f64>,
        /// Stop time [s]
        #[arg(long)]
        stop: Option<f64>,
        /// Communication step [s]
        #[arg(long)]
        step: Option<f64>,
        /// Relative tolerance of the FMUs' integrators
        #[arg(long)]
        tolerance: Option<f64>,
        /// Start value for the drive, e.g. --set-drive supply.f=40 (repeatable)
        #[arg(long = "set-drive", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_drive: Vec<(String, f64)>,
        /// Start value for the arm, e.g. --set-arm arm.n_modes=2 (repeatable)
        #[arg(long = "set-arm", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_arm: Vec<(String, f64)>,
        /// Write the results to this CSV file
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Turn on the FMUs' debug logging and print every message
        #[arg(long)]
        log: bool,
    },
    /// Co-simulate a plant FMU (RPSystem, RPRobot) with RPController, connected by name: the
    /// controller's inputs from the plant's outputs of their names, its outputs to the
    /// plant's inputs (a fixed-step Jacobi master at the controller's sample time)
    Loop {
        /// The plant .fmu
        #[arg(long, value_name = "FMU")]
        plant: PathBuf,
        /// The RPController .fmu
        #[arg(long, value_name = "FMU")]
        controller: PathBuf,
        /// Start time [s] (default: the controller's DefaultExperiment)
        #[arg(long)]
        start: Option<f64>,
        /// Stop time [s]
        #[arg(long)]
        stop: Option<f64>,
        /// Communication step [s] (default: the controller's sample time)
        #[arg(long)]
        step: Option<f64>,
        /// Relative tolerance of the plant's integrator
        #[arg(long)]
        tolerance: Option<f64>,
        /// Start value for the plant, e.g. --set-plant arm.m_tip=0.05 (repeatable)
        #[arg(long = "set-plant", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_plant: Vec<(String, f64)>,
        /// Start value for the controller, e.g. --set-controller controller.u_max=5
        #[arg(long = "set-controller", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_controller: Vec<(String, f64)>,
        /// A hammer blow on arm.F_tip: FORCE,T0,DURATION [N, s, s]
        #[arg(long, value_name = "F,T0,DT", value_parser = parse_pulse)]
        hammer: Option<(f64, f64, f64)>,
        /// FMI 3.0: drive the controller's input clock in Event Mode
        #[arg(long)]
        clocked: bool,
        /// Write the results to this CSV file
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Turn on the FMUs' debug logging and print every message
        #[arg(long)]
        log: bool,
    },
    /// Build the FMUs and rerun the study's experiments through them (figures 6-10, soft start,
    /// summary table)
    Experiments {
        /// Folder for the CSV files, SVG figures and summary.md
        #[arg(long, value_name = "DIR", default_value = "results")]
        out: PathBuf,
        /// Use the FMUs in this folder instead of building them into <out>/fmus
        #[arg(long, value_name = "DIR")]
        fmus: Option<PathBuf>,
    },
    /// Simulate an FMU over a grid of parameter values and/or Monte Carlo draws, on several
    /// threads; write one CSV (a row per run) and one figure
    Sweep {
        /// The .fmu file
        fmu: PathBuf,
        /// A grid axis (repeatable; the runs are the Cartesian product): NAME (with --from, --to,
        /// --count), NAME=FROM:TO:COUNT or NAME=V1,V2,...
        #[arg(long = "param", value_name = "NAME[=VALUES]")]
        param: Vec<String>,
        /// First value of a bare --param NAME
        #[arg(long)]
        from: Option<f64>,
        /// Last value of a bare --param NAME
        #[arg(long)]
        to: Option<f64>,
        /// Number of values of a bare --param NAME, evenly spaced
        #[arg(long, default_value_t = 11)]
        count: usize,
        /// A Monte Carlo parameter (repeatable): NAME=uniform:LO:HI or NAME=normal:MEAN:SD
        #[arg(long = "vary", value_name = "NAME=DIST", value_parser = parse_vary)]
        vary: Vec<sweep::Vary>,
        /// Number of Monte Carlo draws (each run at every grid point)
        #[arg(long, default_value_t = 100)]
        samples: usize,
        /// Seed of the draws (the same seed gives the same samples)
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads, each with its own instance (default: the number of cores)
        #[arg(long)]
        jobs: Option<usize>,
        /// The points as a table instead of --param/--vary: one row each, a column per
        /// parameter (a result table of a sweep or of rpstudy will do: its result columns are
        /// left out)
        #[arg(long, value_name = "FILE.csv")]
        design: Option<PathBuf>,
        /// Stop time of each run [s]
        #[arg(long, default_value_t = 1.0)]
        stop: f64,
        /// Communication step [s]
        #[arg(long, default_value_t = 1e-4)]
        step: f64,
        /// Other start values, e.g. --set supply.mode=2 (repeatable)
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set: Vec<(String, f64)>,
        /// Output to plot (repeatable; default: the first output)
        #[arg(long = "plot", value_name = "NAME")]
        plot: Vec<String>,
        /// Folder for the CSV and the figure
        #[arg(long, value_name = "DIR", default_value = "results")]
        out: PathBuf,
    },
    /// Print the modes of an FMU's model at its operating point (the synchronous steady state
    /// for a drive on a direct supply, else the equilibrium), or sweep them over a parameter
    Modes {
        /// The .fmu file (names the model)
        fmu: PathBuf,
        /// Parameter value, e.g. --set supply.f=40, or an input held at the operating point, e.g.
        /// --set base.omega=2 (repeatable)
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set: Vec<(String, f64)>,
        /// Sweep this parameter and write modes_<NAME>.csv and .svg instead of printing
        #[arg(long, value_name = "NAME", requires_all = ["from", "to"])]
        sweep: Option<String>,
        /// First value of the sweep
        #[arg(long)]
        from: Option<f64>,
        /// Last value of the sweep
        #[arg(long)]
        to: Option<f64>,
        /// Number of values, evenly spaced
        #[arg(long, default_value_t = 11)]
        count: usize,
        /// Draw only the oscillatory modes in the sweep's figure (the CSV keeps every mode)
        #[arg(long)]
        oscillatory_only: bool,
        /// Folder for the sweep's CSV and figure
        #[arg(long, value_name = "DIR", default_value = "results")]
        out: PathBuf,
    },
    /// Campbell diagram of an FMU's model with a motor: the coupled modes at the synchronous
    /// steady state of each supply frequency, the ripple's order lines k f_e (and cogging's
    /// n_cog f_e / p) and their crossings as a table; writes campbell_modes.csv,
    /// campbell_crossings.csv and campbell.svg
    Campbell {
        /// The .fmu file (names the model: RPDrive or RPSystem)
        fmu: PathBuf,
        /// The speed sweep: supply.f=LO:HI:N [Hz]
        #[arg(long, value_name = "supply.f=LO:HI:N", value_parser = parse_speed_sweep)]
        sweep: (f64, f64, usize),
        /// Orders k of the lines k f_e, comma-separated
        #[arg(long, value_name = "K,K,...", value_delimiter = ',', default_values_t = campbell::DEFAULT_ORDERS)]
        orders: Vec<f64>,
        /// Parameter value, e.g. --set motor.T_cog=0.013 (repeatable)
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set: Vec<(String, f64)>,
        /// Folder for the CSV files and the figure
        #[arg(long, value_name = "DIR", default_value = "results")]
        out: PathBuf,
    },
    /// Write the linear model A, B, C, D of an FMU's model at its operating point, with the
    /// names of states, inputs and outputs (.npz for numpy / python-control, else JSON)
    Linearize {
        /// The .fmu file (names the model)
        fmu: PathBuf,
        /// Parameter value, e.g. --set supply.f=40, or an input held at the operating point
        /// (repeatable)
        #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set: Vec<(String, f64)>,
        /// The file to write (.npz or .json)
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
    /// Check that a shared object exports exactly the 44 FMI 2.0 functions (or, with --fmi3,
    /// the 75 FMI 3.0 functions), needs at most GLIBC_2.17 and no library beyond libc, libm,
    /// libpthread, libdl, libgcc_s and the loader
    Check {
        /// The .so file
        so: PathBuf,
        /// Check against FMI 3.0
        #[arg(long)]
        fmi3: bool,
    },
    /// Write the guide's reference tables (parameters and variables of every model) and the
    /// parameter tables inside its chapters from the variable table
    Docs {
        /// Folder for README.md and <Model>.md
        #[arg(long, value_name = "DIR", default_value = "docs/reference")]
        out: PathBuf,
        /// The guide's folder, whose chapters' generated sections are rewritten
        #[arg(long, value_name = "DIR", default_value = "docs")]
        guide: PathBuf,
    },
    /// Write an SSP 1.0 package of RPDrive (or RPAxes) + FlexibleArm (SystemStructure.ssd and
    /// the FMI 2.0 FMUs)
    Ssp {
        /// Folder holding RPDrive.fmu (or RPAxes.fmu) and FlexibleArm.fmu
        #[arg(long, value_name = "DIR")]
        fmus: PathBuf,
        /// The drive: RPDrive, or RPAxes for the whole robot
        #[arg(long, value_name = "MODEL", default_value = "RPDrive")]
        drive: String,
        /// The .ssp file to write
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
        /// Stop time of the DefaultExperiment [s]
        #[arg(long, default_value_t = 1.0)]
        stop: f64,
        /// Fixed communication step of the OSP annotation [s] (default 1e-4; with
        /// --controller the controller's sample time)
        #[arg(long)]
        step: Option<f64>,
        /// Parameter value of the drive, e.g. --set-drive supply.f=50 (repeatable)
        #[arg(long = "set-drive", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_drive: Vec<(String, f64)>,
        /// Parameter value of the arm, e.g. --set-arm arm.zeta=0.02 (repeatable)
        #[arg(long = "set-arm", value_name = "NAME=VALUE", value_parser = parse_assignment)]
        set_arm: Vec<(String, f64)>,
        /// Package the plant --drive (e.g. RPSystem) with RPController.fmu instead of a drive
        /// with FlexibleArm: connected by name, the step the controller's sample time unless
        /// --step is given; --set-drive binds the plant's parameters, --set-arm the
        /// controller's
        #[arg(long)]
        controller: bool,
    },
    /// Write the FMI cross-check tree fmus/<2.0|3.0>/cs/linux64/rp-fmu/<version>/<Model>/ (the
    /// FMUs' FMI version) with reference results
    Crosscheck {
        /// Folder holding RPDrive.fmu, FlexibleArm.fmu and RPSystem.fmu
        #[arg(long, value_name = "DIR")]
        fmus: PathBuf,
        /// Root of the tree (the fmus/ folder is made inside it)
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Stop time [s]
        #[arg(long, default_value_t = 1.0)]
        stop: f64,
        /// Communication step [s]
        #[arg(long, default_value_t = 1e-4)]
        step: f64,
        /// Relative tolerance of the FMUs' integrator
        #[arg(long, default_value_t = 1e-6)]
        tolerance: f64,
    },
}

/// Parses `name=value` with a numeric value.
/// `supply.f=LO:HI:N`: the Campbell diagram's speed sweep.
fn parse_speed_sweep(s: &str) -> Result<(f64, f64, usize), String> {
    let (name, range) = s
        .split_once('=')
        .ok_or_else(|| format!("expected supply.f=LO:HI:N, got \"{s}\""))?;
    if name.trim() != "supply.f" {
        return Err(format!(
            "the Campbell diagram sweeps the speed, supply.f, not {}",
            name.trim()
        ));
    }
    let parts: Vec<&str> = range.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(format!("expected supply.f=LO:HI:N, got \"{s}\""));
    };
    let num = |v: &str| {
        v.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("\"{}\" is not a finite number", v.trim()))
    };
    let n: usize = n
        .trim()
        .parse()
        .map_err(|_| format!("\"{}\" is not a whole number of values", n.trim()))?;
    Ok((num(lo)?, num(hi)?, n))
}

fn parse_pulse(s: &str) -> Result<(f64, f64, f64), String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{s}: {e}"))?;
    match v[..] {
        [f, t0, dt] if f.is_finite() && t0.is_finite() && dt > 0.0 => Ok((f, t0, dt)),
        _ => Err(format!(
            "{s}: expected FORCE,T0,DURATION with a duration > 0 (e.g. 5,0.1,0.002)"
        )),
    }
}

fn parse_assignment(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("expected NAME=VALUE, got \"{s}\""))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("no variable name in \"{s}\""));
    }
    // A Boolean parameter (slider.stops) takes true/false as well as 1/0.
    let value: f64 = match value.trim() {
        "true" => 1.0,
        "false" => 0.0,
        v => v
            .parse()
            .map_err(|_| format!("\"{v}\" is not a number, true or false"))?,
    };
    if !value.is_finite() {
        return Err(format!("{name}: the value must be finite"));
    }
    Ok((name.to_string(), value))
}

/// Parses a `--vary` spec for clap.
fn parse_vary(s: &str) -> Result<sweep::Vary, String> {
    sweep::parse_vary(s).map_err(|e| format!("{e:#}"))
}

fn summary(table: &Table) {
    let Some(t) = table.time.last() else {
        println!("no results");
        return;
    };
    println!("{} rows, final values at t = {}:", table.len(), number(*t));
    let width = table.names.iter().map(String::len).max().unwrap_or(0);
    for (name, col) in table.names.iter().zip(&table.columns) {
        let last = col.last().copied().unwrap_or(f64::NAN);
        let peak = col.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        println!(
            "  {name:<width$}  {:>24}   (peak |x| {})",
            number(last),
            number(peak)
        );
    }
}

fn save(table: &Table, csv: Option<PathBuf>) -> Result<()> {
    if let Some(path) = csv {
        table.write_csv(&path)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// Runs the command; the exit code is 0 unless `sweep` wrote a table with failed runs.
fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Cmd::Controller {
            design,
            out,
            native_link,
        } => {
            let opts = BuildOptions {
                check_symbols: true,
                linking: if native_link {
                    Linking::Native
                } else {
                    Linking::from_env()
                },
            };
            let fmus = pipeline::controller(&design, &out, &opts)?;
            let d = rp_fmu::variables::controller::design();
            println!(
                "{} ({}): {} states, T_s = {} s, reads {}, drives {}",
                d.name,
                d.description,
                d.n(),
                d.t_s,
                d.inputs
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
                d.outputs
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            for f in fmus {
                println!("wrote {}", f.display());
            }
        }
        Cmd::Build {
            out,
            skip_symbol_check,
            native_link,
        } => {
            let opts = BuildOptions {
                check_symbols: !skip_symbol_check,
                linking: if native_link {
                    Linking::Native
                } else {
                    Linking::from_env()
                },
            };
            let built = pipeline::build_with(&out, &opts)?;
            println!("library: {} ({:?} link)", built.so.display(), built.linking);
            println!("FMI 3.0 library: {}", built.so3.display());
            if let Ok(deps) = &built.dependencies {
                println!("dependencies: {}", deps.summary());
            }
            if let (Ok(report), Ok(report3)) = (&built.symbols, &built.symbols3) {
                println!(
                    "exports: the {} FMI 2.0 functions, the {} FMI 3.0 functions{}",
                    report.exports.functions.len(),
                    report3.exports.functions.len(),
                    if report.exports.toolchain.is_empty() {
                        String::new()
                    } else {
                        format!(
                            " (and from the linker: {})",
                            report.exports.toolchain.join(", ")
                        )
                    }
                );
            }
            for p in built
                .descriptions
                .iter()
                .chain(&built.fmus)
                .chain(&built.fmus3)
            {
                println!("wrote {}", p.display());
            }
        }
        Cmd::Run {
            fmu,
            start,
            stop,
            step,
            tolerance,
            set,
            output,
            csv,
            log,
            timing,
            warmup,
            repeat,
        } => {
            let opts = SimOptions {
                start,
                stop,
                step,
                tolerance,
                start_values: set,
                outputs: output,
                logging: log,
            };
            let simulate = || {
                importer::simulate_timed(&fmu, &opts)
                    .with_context(|| format!("simulating {}", fmu.display()))
            };
            let (table, mut latencies) = simulate()?;
            summary(&table);
            save(&table, csv)?;
            if timing {
                for _ in 1..repeat {
                    latencies.keep_fastest(&simulate()?.1);
                }
                let h = table.time.get(1).map_or(0.0, |t1| t1 - table.time[0]);
                let h = step.unwrap_or(h);
                match latencies.distribution(warmup) {
                    Some(d) if repeat > 1 => {
                        println!("{} (each DoStep's fastest of {repeat} runs)", d.report(h))
                    }
                    Some(d) => println!("{}", d.report(h)),
                    None => println!(
                        "DoStep latency: no DoStep after the {warmup} warm-up steps ({} in all)",
                        latencies.samples.len()
                    ),
                }
            }
        }
        Cmd::Cosim {
            drive,
            arm,
            start,
            stop,
            step,
            tolerance,
            set_drive,
            set_arm,
            csv,
            log,
        } => {
            let opts = CosimOptions {
                start,
                stop,
                step,
                tolerance,
                drive_start_values: set_drive,
                arm_start_values: set_arm,
                logging: log,
            };
            let table = coupling::cosimulate(&drive, &arm, &opts).with_context(|| {
                format!("co-simulating {} with {}", drive.display(), arm.display())
            })?;
            summary(&table);
            save(&table, csv)?;
        }
        Cmd::Loop {
            plant,
            controller,
            start,
            stop,
            step,
            tolerance,
            set_plant,
            set_controller,
            hammer,
            clocked,
            csv,
            log,
        } => {
            let opts = fmu_host::cosim::LoopOptions {
                start,
                stop,
                step,
                tolerance,
                plant_start_values: set_plant,
                controller_start_values: set_controller,
                pulses: hammer
                    .map(|(value, t0, duration)| fmu_host::cosim::Pulse {
                        input: "arm.F_tip".into(),
                        value,
                        t0,
                        duration,
                    })
                    .into_iter()
                    .collect(),
                clocked,
                logging: log,
            };
            let load = |p: &PathBuf| {
                fmu_host::importer::Fmu::load(p).with_context(|| format!("loading {}", p.display()))
            };
            let table = fmu_host::cosim::closed_loop(&load(&plant)?, &load(&controller)?, &opts)
                .with_context(|| {
                    format!(
                        "co-simulating {} with {}",
                        plant.display(),
                        controller.display()
                    )
                })?;
            summary(&table);
            save(&table, csv)?;
        }
        Cmd::Experiments { out, fmus } => {
            let dir = match fmus {
                Some(d) => d,
                None => {
                    let d = out.join("fmus");
                    let built = pipeline::build(&d)?;
                    for p in &built.fmus {
                        println!("built {}", p.display());
                    }
                    d
                }
            };
            let bar = progress_bar();
            let report = experiments::run(&dir, &out, &|done, total, what| {
                bar.set_length(total as u64);
                bar.set_position(done as u64);
                bar.set_message(what.to_string());
            })?;
            bar.finish_and_clear();
            println!("{}", experiments::summary_markdown(&report));
            for p in &report.files {
                println!("wrote {}", p.display());
            }
        }
        Cmd::Sweep {
            fmu,
            param,
            from,
            to,
            count,
            vary,
            samples,
            seed,
            jobs,
            design,
            stop,
            step,
            set,
            plot,
            out,
        } => {
            let range = match (from, to) {
                (Some(f), Some(t)) => Some((f, t, count)),
                _ => None,
            };
            let grid = param
                .iter()
                .map(|p| sweep::parse_axis(p, range))
                .collect::<Result<Vec<_>>>()?;
            let jobs = jobs.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
            });
            let s = sweep::Sweep {
                fmu,
                grid,
                vary,
                samples,
                seed,
                start_values: set,
                stop,
                step,
                plot,
                jobs,
                design,
            };
            let bar = progress_bar();
            let w = sweep::sweep(&s, &out, &|done, total, what| {
                bar.set_length(total as u64);
                bar.set_position(done as u64);
                bar.set_message(what.to_string());
            })?;
            bar.finish_and_clear();
            println!("wrote {}\nwrote {}", w.csv.display(), w.svg.display());
            if w.failed > 0 {
                eprintln!(
                    "{} of {} runs failed (their status and message are in the CSV)",
                    w.failed, w.runs
                );
                return Ok(ExitCode::from(SWEEP_RUNS_FAILED));
            }
        }
        Cmd::Modes {
            fmu,
            set,
            sweep,
            from,
            to,
            count,
            oscillatory_only,
            out,
        } => {
            let kind = modes::model_of(&fmu)?;
            match (sweep, from, to) {
                (Some(name), Some(from), Some(to)) => {
                    let s = modes::ModeSweep {
                        kind,
                        set,
                        name,
                        from,
                        to,
                        count,
                        oscillatory_only,
                    };
                    let (csv, svg) = modes::sweep(&s, &out)?;
                    println!("wrote {}\nwrote {}", csv.display(), svg.display());
                }
                _ => {
                    let (params, inputs) = modes::operating_point(kind, &set)?;
                    let named = modes::linearize_at(kind, &params, &inputs)?;
                    print!("{}", modes::table(&named));
                }
            }
        }
        Cmd::Campbell {
            fmu,
            sweep: (from, to, count),
            orders,
            set,
            out,
        } => {
            let c = campbell::Campbell {
                kind: modes::model_of(&fmu)?,
                set,
                from,
                to,
                count,
                orders,
            };
            let (d, files) = campbell::write(&c, &out)?;
            print!("{}", campbell::table(&d));
            for f in files {
                println!("wrote {}", f.display());
            }
        }
        Cmd::Linearize { fmu, set, out } => {
            let kind = modes::model_of(&fmu)?;
            let (params, inputs) = modes::operating_point(kind, &set)?;
            let named = modes::linearize_at(kind, &params, &inputs)?;
            modes::write(&named, &out)?;
            println!(
                "{}: {} states, {} inputs, {} outputs{}",
                modes::describe(&named),
                named.states.len(),
                named.inputs.len(),
                named.outputs.len(),
                if named.omitted.is_empty() {
                    String::new()
                } else {
                    format!(
                        " (left out, periodic in this frame: {})",
                        named.omitted.join(", ")
                    )
                }
            );
            println!("wrote {}", out.display());
        }
        Cmd::Docs { out, guide } => {
            let reference = fmu_build::packaging::reference::write(&out)?;
            let chapters = fmu_build::packaging::reference::write_chapters(&guide)?;
            for path in reference.iter().chain(&chapters) {
                println!("wrote {}", path.display());
            }
        }
        Cmd::Check { so, fmi3 } => {
            let standard = if fmi3 {
                fmu_host::Standard::Fmi3
            } else {
                fmu_host::Standard::Fmi2
            };
            // Both checks run and report before either fails the command.
            let deps = dependencies::check(&so);
            let exports = symbols::check(&so, standard);
            if let Ok(d) = &deps {
                println!("{}: {}", so.display(), d.summary());
            }
            if let Ok(report) = &exports {
                println!(
                    "{}: exports exactly the {} {} functions",
                    so.display(),
                    report.exports.functions.len(),
                    standard.name()
                );
                if !report.exports.toolchain.is_empty() {
                    println!(
                        "also exported, by the linker: {}",
                        report.exports.toolchain.join(", ")
                    );
                }
            }
            match (deps, exports) {
                (Ok(_), Ok(_)) => {}
                (Err(e), Ok(_)) | (Ok(_), Err(e)) => return Err(e),
                (Err(a), Err(b)) => anyhow::bail!("{a:#}\nerror: {b:#}"),
            }
        }
        Cmd::Ssp {
            fmus,
            drive,
            out,
            stop,
            step,
            set_drive,
            set_arm,
            controller,
        } => {
            if controller {
                let opts = ssp::SspOptions {
                    start: 0.0,
                    stop,
                    step: step.unwrap_or(0.0),
                    drive_values: set_drive,
                    arm_values: set_arm,
                    drive: if drive == "RPDrive" {
                        "RPSystem".into()
                    } else {
                        drive
                    },
                };
                let written = ssp::write_control_ssp(&fmus, &out, &opts)?;
                println!(
                    "{}: {} connections, step {} s",
                    written.path.display(),
                    written.spec.connections.len(),
                    number(written.spec.step)
                );
                println!("wrote {}", written.path.display());
                return Ok(ExitCode::SUCCESS);
            }
            let opts = ssp::SspOptions {
                start: 0.0,
                stop,
                step: step.unwrap_or(1e-4),
                drive_values: set_drive,
                arm_values: set_arm,
                drive,
            };
            let written = ssp::write_ssp(&fmus, &out, &opts)?;
            println!(
                "{}: slider.m_payload = arm.m_residual = {} kg",
                written.path.display(),
                number(written.m_residual)
            );
            for (name, value) in written.payload.iter().skip(1) {
                println!("{}: {name} = {}", written.path.display(), number(*value));
            }
            println!("wrote {}", written.path.display());
        }
        Cmd::Crosscheck {
            fmus,
            out,
            stop,
            step,
            tolerance,
        } => {
            let opts = crosscheck::CrossCheckOptions {
                start: 0.0,
                stop,
                step,
                tolerance,
            };
            for entry in crosscheck::write_tree(&fmus, &out, &opts)? {
                println!(
                    "{}: {} reference rows every {} s",
                    entry.kind.identifier(),
                    entry.rows,
                    number(entry.output_interval)
                );
                for f in &entry.files {
                    println!("wrote {}", f.display());
                }
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Exit code of a sweep that wrote its table but some runs failed: distinct from 1 (an error,
/// nothing written); the count is on stderr and in the CSV's status column (an exit code
/// cannot carry counts above 255).
const SWEEP_RUNS_FAILED: u8 = 2;

/// A progress bar on stderr (hidden when stderr is not a terminal).
fn progress_bar() -> ProgressBar {
    let bar = ProgressBar::new(1);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {elapsed} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            // Help and version go to stdout and are no error; a usage error exits 1 like
            // every other error (clap's own convention would be 2).
            return if e.use_stderr() {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
