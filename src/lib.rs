//! FMI 2.0 FMUs of the electromechanical model of an RP (rotation–translation) flexible robot
//! manipulator: a PMSM turns a ball screw whose nut carries a slider with a flexible arm on it.
//!
//! Data flows one way: importer → [`fmi2`] exports → instance (state machine) → [`model`] →
//! solver. [`variables`] is the one table of public variables that the FMI layer serves and
//! `fmu-build` writes into `modelDescription.xml`.

pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod model;
pub mod variables;
