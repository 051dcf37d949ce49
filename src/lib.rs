//! Nonlinear disturbance observer based sliding mode control (NDOSMC) of a quadrotor,
//! packaged as two FMI 2.0 Co-Simulation FMUs.
//!
//! The crate is split by role:
//! - [`physics`]: the quadrotor's attitude and altitude dynamics, plain Rust;
//! - [`control`]: nominal-model SMC, the disturbance observer and the gain-scheduled SMC,
//!   plain Rust;
//! - [`fmi`]: one generic FMI 2.0 Co-Simulation layer (state machine, argument checks,
//!   logging, panic guard, FMU state) serving every model;
//! - [`models`]: the two FMU models, each a table of variables plus the glue between that
//!   table and the physics or control code.

#![warn(missing_docs)]

pub mod control;
pub mod fmi;
pub mod models;
pub mod physics;
pub mod sim;
