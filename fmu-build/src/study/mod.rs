//! The study's experiments run through the packaged FMUs: the start-up transients, the
//! servo moves and their shapers, the whole robot's axes, friction and end stops, the digital
//! drive, with their figures and summary table; and parameter sweeps of any FMU on every core.

pub mod control;
pub mod drive;
pub mod experiments;
pub mod friction_study;
pub mod output;
pub mod ripple;
pub mod robot;
pub mod servo_study;
pub mod signal;
pub mod sweep;
