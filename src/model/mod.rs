//! The physics of the RP manipulator: the translational axis, the rotation axis and the arm.
//! Knows nothing of FMI.

pub mod arm;
pub mod build;
pub mod codec;
pub mod controller;
pub mod events;
pub mod friction;
pub mod linear;
pub mod motion;
pub mod params;
pub mod pmsm;
pub mod robot;
pub mod scalar;
pub mod screw;
pub mod servo;
pub mod simulation;
pub mod solver;
pub mod state;
pub mod supply;
pub mod system;
pub mod tuning;
pub mod turning;

pub use params::{
    MoveProfile, ParamError, Params, ServoControl, ShaperKind, ShaperTuning, SupplyMode,
};
pub use simulation::Simulation;
pub use system::{Inputs, Model, Outputs, State, Variant, NX};
