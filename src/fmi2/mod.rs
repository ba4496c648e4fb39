//! The FMI 2.0 layer: the exported functions (on the C types of [`fmi_sys::fmi2`]), the
//! instance state machine and the model description's declarations. Knows nothing of motors:
//! it reaches the model through [`crate::variables`] and [`crate::model::Simulation`].

pub mod description;
#[cfg(feature = "fmi2")]
pub mod exports;
pub mod instance;
pub mod logger;
