//! Which FMI standard an FMU is written to, and what follows from it for an importer: the
//! functions its binary exports and the platform folder its binary sits in.

/// FMI 2.0 or FMI 3.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Standard {
    /// FMI 2.0: the 44 `fmi2*` functions, a GUID.
    Fmi2,
    /// FMI 3.0: the 75 `fmi3*` functions, an instantiation token.
    Fmi3,
}

/// The platform folder of an FMI 2.0 binary for x86-64 Linux (FMI 2.0 §2.3).
pub const PLATFORM2: &str = "linux64";

/// The platform folder of an FMI 3.0 binary for x86-64 Linux (FMI 3.0 §2.5.1.4).
pub const PLATFORM3: &str = "x86_64-linux";

impl Standard {
    /// The symbol prefix, `fmi2` or `fmi3`.
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }

    /// The functions a binary of this standard exports, whatever its interface types.
    pub fn functions(self) -> Vec<&'static str> {
        match self {
            Standard::Fmi2 => fmi_sys::fmi2::COMMON
                .iter()
                .chain(&fmi_sys::fmi2::CO_SIMULATION)
                .chain(&fmi_sys::fmi2::MODEL_EXCHANGE)
                .copied()
                .collect(),
            Standard::Fmi3 => fmi_sys::fmi3::FUNCTIONS.to_vec(),
        }
    }

    /// "FMI 2.0" or "FMI 3.0".
    pub fn name(self) -> &'static str {
        match self {
            Standard::Fmi2 => "FMI 2.0",
            Standard::Fmi3 => "FMI 3.0",
        }
    }

    /// The archive's platform folder for x86-64 Linux binaries.
    pub fn platform(self) -> &'static str {
        match self {
            Standard::Fmi2 => PLATFORM2,
            Standard::Fmi3 => PLATFORM3,
        }
    }
}
