//! Plant dynamics, free of any FFI.
//!
//! - [`quadrotor`]: the state, the airframe parameters and the right-hand side of the
//!   attitude/altitude model (MODEL.md, eq. 6 and 8 corrected);
//! - [`disturbance`]: the exogenous disturbance profile (eq. 37) and the time-varying
//!   inertia (eq. 38);
//! - [`plant`]: the plant integrator used by the `Quadrotor` FMU.

pub mod disturbance;
pub mod plant;
pub mod quadrotor;

pub use disturbance::{DisturbanceProfile, InertiaVariation};
pub use plant::Plant;
pub use quadrotor::{
    Airframe, N_CHANNELS, N_STATES, State, derivative, position_index, rate_index,
};
