//! The FMU models: a table of variables per model and the glue to the plain-Rust code.

pub mod controller;
pub mod quadrotor;

pub use controller::ControllerFmu;
pub use quadrotor::QuadrotorFmu;

/// The generated `modelDescription.xml` of the `Quadrotor` FMU (written by `build.rs`).
pub const QUADROTOR_MODEL_DESCRIPTION: &str =
    include_str!(concat!(env!("OUT_DIR"), "/Quadrotor.xml"));

/// The generated `modelDescription.xml` of the `NdoSmcController` FMU (written by `build.rs`).
pub const CONTROLLER_MODEL_DESCRIPTION: &str =
    include_str!(concat!(env!("OUT_DIR"), "/NdoSmcController.xml"));
