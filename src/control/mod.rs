//! Control laws, free of any FFI.
//!
//! - [`mod@reference`]: the paper's reference trajectories and the external-reference option;
//! - [`modes`]: the control law and switching law choices (FMI enumerations);
//! - [`smc`]: switching laws, the reaching-law SMC of eq. 13 and the gain scheduling `K(x)`;
//! - [`nominal`]: the nominal model in closed loop with the nominal SMC;
//! - [`observer`]: the disturbance observer of eq. 24-25, discretised without bias;
//! - [`latency`]: the measurement's latency identified from the response to the commands;
//! - [`moments`]: the body moments of a rigid body that realise the law's Euler-angle
//!   accelerations exactly, and their inverse (the actuator stage's `moment_model`);
//! - [`ndosmc`]: the complete controller [`NdoSmc`] with its [`ControllerConfig`];
//! - [`cascade`]: the PID baseline [`CascadePid`], a PX4-style cascade (angle or altitude
//!   over rate) with feed-forward and anti-windup through the applied command.
//!
//! `docs/CONTROLLER.md` explains every design decision.

pub mod cascade;
pub mod latency;
pub mod measurement;
pub mod modes;
pub mod moments;
pub mod ndosmc;
pub mod nominal;
pub mod observer;
pub mod reference;
mod serial;
pub mod shaper;
pub mod smc;

pub use cascade::{CASCADE_SERIALIZED_LEN, CascadeCommand, CascadeConfig, CascadePid};
pub use modes::{Mode, SwitchingLaw};
pub use ndosmc::{ControlOutput, ControllerConfig, NdoSmc, RotorAuthority, SERIALIZED_LEN};
pub use nominal::NominalModel;
pub use observer::DisturbanceObserver;
pub use reference::{Reference, ReferenceSample, paper_reference};
pub use smc::{GainSchedule, TrackingGains, UncertaintyBounds};

use std::fmt;

/// Why the controller could not produce a result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlError {
    /// A configuration value is out of range; names the parameter.
    InvalidConfig(&'static str),
    /// `|cos(phi)*cos(theta)|` is below [`smc::MIN_THRUST_PROJECTION`]: the thrust cannot be
    /// inverted.
    ThrustProjectionSingular {
        /// The offending `cos(phi)*cos(theta)`.
        projection: f64,
    },
    /// The pitch is within `acos(`[`measurement::MIN_COS_PITCH`]`)` of 90 degrees, where the
    /// ZYX Euler-angle kinematics are singular (gimbal lock): the exact body moments of
    /// [`moments::RigidBodyMoments`] do not exist there.
    GimbalLock {
        /// The offending pitch (rad).
        theta: f64,
    },
    /// An input or a result is NaN or infinite; names which.
    NonFinite(&'static str),
    /// The requested time is not the controller's current time.
    TimeMismatch {
        /// The controller's current time (s).
        controller: f64,
        /// The time asked for (s).
        requested: f64,
    },
    /// A step size that is not positive and finite.
    InvalidStep(f64),
    /// A serialized state that cannot be read back; names what is wrong.
    CorruptState(&'static str),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidConfig(what) => write!(f, "invalid controller parameter: {what}"),
            Self::ThrustProjectionSingular { projection } => {
                write!(
                    f,
                    "thrust projection singular: cos(phi)*cos(theta) = {projection:e}"
                )
            }
            Self::GimbalLock { theta } => write!(
                f,
                "pitch {theta} rad is within {:.2} degrees of 90 (gimbal lock of the ZYX Euler \
                 angles): the rigid-body moment map (moment_model = rigid_body) is singular there",
                (90.0 - measurement::MIN_COS_PITCH.acos().to_degrees()).abs()
            ),
            Self::NonFinite(what) => write!(f, "non-finite value in {what}"),
            Self::TimeMismatch {
                controller,
                requested,
            } => {
                write!(
                    f,
                    "time mismatch: controller is at t = {controller}, asked for t = {requested}"
                )
            }
            Self::InvalidStep(h) => write!(f, "invalid step size {h}"),
            Self::CorruptState(what) => write!(f, "corrupt serialized controller state: {what}"),
        }
    }
}

impl std::error::Error for ControlError {}
