//! The loaded binary of an FMU: the FMI functions the host calls, resolved by their C names
//! with the types of the standard's headers ([`fmi_sys::fmi2`], [`fmi_sys::fmi3`]), as one of
//! two tables chosen by the model description's version.

use super::description::ModelDescription;
use super::log::text;
use crate::standard::Standard;
use anyhow::{ensure, Context, Result};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use libloading::Library;
use std::ffi::CString;
use std::path::Path;

macro_rules! api {
    ($name:ident, $standard:literal, $($field:ident : $ty:ty = $sym:literal),* $(,)?) => {
        #[doc = concat!("The ", $standard, " functions the host calls.")]
        pub struct $name {
            $(#[doc = concat!("`", $sym, "`.")] pub $field: $ty,)*
        }

        impl $name {
            /// # Safety
            #[doc = concat!("`lib` must be an ", $standard, " binary, so that each symbol has the declared type.")]
            unsafe fn load(lib: &Library) -> Result<$name> {
                Ok($name {
                    $($field: {
                        // SAFETY: the standard's headers give the symbol this signature; the
                        // pointer is used only while `lib` is loaded (Shared keeps it).
                        let sym = unsafe { lib.get::<$ty>($sym) }
                            .with_context(|| format!("the binary does not export {}", $sym))?;
                        *sym
                    },)*
                })
            }
        }
    };
}

api! {
    Api2, "FMI 2.0",
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2ComponentTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ComponentTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2ComponentTYPE = "fmi2Terminate",
    reset: fmi2ComponentTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
}

api! {
    Api3, "FMI 3.0",
    get_version: fmi3GetVersionTYPE = "fmi3GetVersion",
    set_debug_logging: fmi3SetDebugLoggingTYPE = "fmi3SetDebugLogging",
    instantiate_co_simulation: fmi3InstantiateCoSimulationTYPE = "fmi3InstantiateCoSimulation",
    free_instance: fmi3FreeInstanceTYPE = "fmi3FreeInstance",
    enter_initialization_mode: fmi3EnterInitializationModeTYPE = "fmi3EnterInitializationMode",
    exit_initialization_mode: fmi3InstanceTYPE = "fmi3ExitInitializationMode",
    terminate: fmi3InstanceTYPE = "fmi3Terminate",
    reset: fmi3InstanceTYPE = "fmi3Reset",
    get_float64: fmi3GetFloat64TYPE = "fmi3GetFloat64",
    get_int32: fmi3GetInt32TYPE = "fmi3GetInt32",
    get_int64: fmi3GetInt64TYPE = "fmi3GetInt64",
    get_boolean: fmi3GetBooleanTYPE = "fmi3GetBoolean",
    set_float64: fmi3SetFloat64TYPE = "fmi3SetFloat64",
    set_int32: fmi3SetInt32TYPE = "fmi3SetInt32",
    set_int64: fmi3SetInt64TYPE = "fmi3SetInt64",
    set_boolean: fmi3SetBooleanTYPE = "fmi3SetBoolean",
    do_step: fmi3DoStepTYPE = "fmi3DoStep",
    get_directional_derivative: fmi3GetDirectionalDerivativeTYPE = "fmi3GetDirectionalDerivative",
    enter_event_mode: fmi3EnterEventModeTYPE = "fmi3EnterEventMode",
    enter_step_mode: fmi3EnterStepModeTYPE = "fmi3EnterStepMode",
    update_discrete_states: fmi3UpdateDiscreteStatesTYPE = "fmi3UpdateDiscreteStates",
    set_clock: fmi3SetClockTYPE = "fmi3SetClock",
}

/// The functions of one loaded binary, by its standard.
pub enum Api {
    /// An FMI 2.0 binary.
    Fmi2(Api2),
    /// An FMI 3.0 binary.
    Fmi3(Api3),
}

/// What the instances of one FMU share. Field order is drop order: the library is unloaded
/// before the extracted files are deleted.
pub struct Shared {
    /// The binary's functions.
    pub api: Api,
    _lib: Library,
    /// The model description.
    pub model: ModelDescription,
    /// What the instantiation is given for the `resources/` folder: FMI 2.0's
    /// `fmuResourceLocation` URI; FMI 3.0's `resourcePath`, an absolute path with a trailing
    /// separator, or None (NULL) if the archive has no `resources/` folder.
    pub resources: Option<CString>,
    /// The folder the archive was extracted to.
    pub dir: tempfile::TempDir,
}

/// The binary of an extracted FMU, for the platform of its standard.
pub fn binary(dir: &Path, model: &ModelDescription) -> (String, std::path::PathBuf) {
    let platform = model.standard.platform();
    let rel = format!("binaries/{platform}/{}.so", model.model_identifier);
    let path = dir.join(&rel);
    (rel, path)
}

/// A `file://` URI of an absolute path, percent-escaping everything but unreserved characters
/// and `/`.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// Opens the binary `so` of the FMU extracted to `dir` and described by `model`, resolves its
/// standard's functions and checks the version it reports.
pub fn open(so: &Path, model: ModelDescription, dir: tempfile::TempDir) -> Result<Shared> {
    // SAFETY: loading runs the library's initialisers; this is an FMU binary, which is what an
    // importer trusts by design.
    let lib = unsafe { Library::new(so) }.with_context(|| format!("loading {}", so.display()))?;
    let resources_dir = dir.path().join("resources");
    let (api, resources) = match model.standard {
        Standard::Fmi2 => {
            // SAFETY: the symbols are resolved with the types of the FMI 2.0 headers.
            let api = unsafe { Api2::load(&lib) }
                .with_context(|| format!("resolving the FMI functions of {}", so.display()))?;
            // SAFETY: both return a static NUL-terminated string (FMI 2.0 §2.1.4).
            let (version, platform) =
                unsafe { (text((api.get_version)()), text((api.get_types_platform)())) };
            ensure!(
                version == "2.0",
                "fmi2GetVersion returned \"{version}\", not \"2.0\""
            );
            ensure!(
                platform == "default",
                "fmi2GetTypesPlatform returned \"{platform}\", not \"default\""
            );
            let uri = CString::new(file_uri(&resources_dir))
                .context("the temporary folder's path contains NUL")?;
            (Api::Fmi2(api), Some(uri))
        }
        Standard::Fmi3 => {
            // SAFETY: the symbols are resolved with the types of the FMI 3.0 headers.
            let api = unsafe { Api3::load(&lib) }
                .with_context(|| format!("resolving the FMI functions of {}", so.display()))?;
            // SAFETY: returns a static NUL-terminated string (FMI 3.0 §2.2.5).
            let version = unsafe { text((api.get_version)()) };
            ensure!(
                version.starts_with("3."),
                "fmi3GetVersion returned \"{version}\", not \"3.0\""
            );
            let path = if resources_dir.is_dir() {
                let mut p = resources_dir.to_string_lossy().into_owned();
                p.push(std::path::MAIN_SEPARATOR);
                Some(CString::new(p).context("the temporary folder's path contains NUL")?)
            } else {
                None
            };
            (Api::Fmi3(api), path)
        }
    };
    Ok(Shared {
        api,
        _lib: lib,
        model,
        resources,
        dir,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris_escape() {
        assert_eq!(
            file_uri(Path::new("/tmp/a b/ü")),
            "file:///tmp/a%20b/%C3%BC"
        );
    }
}
