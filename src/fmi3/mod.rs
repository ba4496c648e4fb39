//! The FMI 3.0 layer: the 75 exported functions (on the C types of [`fmi_sys::fmi3`]), the
//! FMI 3.0 state machine, the array view of the variables and the model description's
//! declarations. Knows nothing of motors: it reaches the model through [`crate::fmu::Core`]
//! and [`crate::variables`].

pub mod arrays;
pub mod description;
#[cfg(feature = "fmi3")]
pub mod exports;
pub mod instance;
pub mod logger;
