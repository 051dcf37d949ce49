//! The generic FMI 2.0 Co-Simulation layer shared by every FMU of the project.
//!
//! - [`spec`]: plain data describing a model (variables, units, log categories); `build.rs`
//!   compiles it too, to write `modelDescription.xml` from the same tables;
//! - [`model`]: the trait a model implements;
//! - [`instance`]: the state machine and all argument checks, in safe Rust;
//! - [`exports`]: the `extern "C"` boundary and the [`export_fmi2!`](crate::export_fmi2) macro;
//! - [`logging`]: the master's logger and the log categories;
//! - [`uri`]: the resource location URI;
//! - [`docs`]: the HTML documentation page of an FMU.

pub mod docs;
pub mod exports;
pub mod instance;
pub mod logging;
pub mod model;
pub mod spec;
pub mod uri;

/// The FMI 2.0 C types, from the standard's headers.
pub use fmi_sys::fmi2 as sys;

#[cfg(test)]
mod tests;
