//! The variable table of the `Quadrotor` FMU: the single source of its model description
//! and of its get/set code. Value references are the rows' positions (checked by a test).

use crate::fmi::spec::{ModelInfo, Variable};

/// Value references of the `Quadrotor` FMU.
#[allow(missing_docs)]
pub mod vr {
    pub const U1: u32 = 0;
    pub const U2: u32 = 1;
    pub const U3: u32 = 2;
    pub const U4: u32 = 3;
    pub const D1_EXT: u32 = 4;
    pub const D2_EXT: u32 = 5;
    pub const D3_EXT: u32 = 6;
    pub const D4_EXT: u32 = 7;
    pub const PHI: u32 = 8;
    pub const DPHI: u32 = 9;
    pub const THETA: u32 = 10;
    pub const DTHETA: u32 = 11;
    pub const PSI: u32 = 12;
    pub const DPSI: u32 = 13;
    pub const Z: u32 = 14;
    pub const DZ: u32 = 15;
    pub const D1: u32 = 16;
    pub const D2: u32 = 17;
    pub const D3: u32 = 18;
    pub const D4: u32 = 19;
    pub const DM1: u32 = 20;
    pub const DM2: u32 = 21;
    pub const DM3: u32 = 22;
    pub const DM4: u32 = 23;
    pub const M: u32 = 24;
    pub const G: u32 = 25;
    pub const JR: u32 = 26;
    pub const IXX: u32 = 27;
    pub const IYY: u32 = 28;
    pub const IZZ: u32 = 29;
    pub const L: u32 = 30;
    pub const OMEGA_R: u32 = 31;
    pub const PHI0: u32 = 32;
    pub const DPHI0: u32 = 33;
    pub const THETA0: u32 = 34;
    pub const DTHETA0: u32 = 35;
    pub const PSI0: u32 = 36;
    pub const DPSI0: u32 = 37;
    pub const Z0: u32 = 38;
    pub const DZ0: u32 = 39;
    pub const DIST_ENABLED: u32 = 40;
    pub const DIST_ONSET: u32 = 41;
    pub const DIST_OMEGA: u32 = 42;
    pub const DIST_SMOOTH_START: u32 = 43;
    pub const D1_AMP: u32 = 44;
    pub const D2_AMP: u32 = 45;
    pub const D3_AMP: u32 = 46;
    pub const D4_AMP: u32 = 47;
    pub const DM1_AMP: u32 = 48;
    pub const DM2_AMP: u32 = 49;
    pub const DM3_AMP: u32 = 50;
    pub const DM4_AMP: u32 = 51;
    pub const INERTIA_ENABLED: u32 = 52;
    pub const ALPHA1: u32 = 53;
    pub const ALPHA2: u32 = 54;
    pub const ALPHA3: u32 = 55;
    pub const ALPHA4: u32 = 56;
    pub const INERTIA_OMEGA: u32 = 57;
    pub const MAX_STEP: u32 = 58;
}

/// Table 1 of the paper: mass and gravity, whose product is the hover thrust.
const MASS: f64 = 0.18;
const GRAVITY: f64 = 9.81;
const POSITIVE: f64 = 1e-12;
const INF: f64 = f64::INFINITY;

/// Percent variations stay above -100 % so that inertias and mass stay positive.
const ALPHA_MIN: f64 = -99.0;
const ALPHA_MAX: f64 = 99.0;

/// Every variable of the `Quadrotor` FMU.
pub const VARIABLES: &[Variable] = &[
    Variable::real_input(vr::U1, "U1", "N", 0.0, "Roll control input; the roll moment is l*U1"),
    Variable::real_input(vr::U2, "U2", "N", 0.0, "Pitch control input; the pitch moment is l*U2"),
    Variable::real_input(vr::U3, "U3", "N", 0.0, "Yaw control input; the yaw moment is l*U3"),
    Variable::real_input(vr::U4, "U4", "N", MASS * GRAVITY, "Total thrust; starts at the hover thrust m*g of the default parameters"),
    Variable::real_input(vr::D1_EXT, "d1_ext", "rad/s", 0.0, "External mismatched disturbance on the roll kinematics, added to the built-in profile"),
    Variable::real_input(vr::D2_EXT, "d2_ext", "rad/s", 0.0, "External mismatched disturbance on the pitch kinematics, added to the built-in profile"),
    Variable::real_input(vr::D3_EXT, "d3_ext", "rad/s", 0.0, "External mismatched disturbance on the yaw kinematics, added to the built-in profile"),
    Variable::real_input(vr::D4_EXT, "d4_ext", "m/s", 0.0, "External mismatched disturbance on the altitude kinematics, added to the built-in profile"),
    Variable::real_output(vr::PHI, "phi", "rad", "Roll angle"),
    Variable::real_output(vr::DPHI, "dphi", "rad/s", "Roll rate state (phi' = dphi + d1)"),
    Variable::real_output(vr::THETA, "theta", "rad", "Pitch angle"),
    Variable::real_output(vr::DTHETA, "dtheta", "rad/s", "Pitch rate state (theta' = dtheta + d2)"),
    Variable::real_output(vr::PSI, "psi", "rad", "Yaw angle"),
    Variable::real_output(vr::DPSI, "dpsi", "rad/s", "Yaw rate state (psi' = dpsi + d3)"),
    Variable::real_output(vr::Z, "z", "m", "Altitude"),
    Variable::real_output(vr::DZ, "dz", "m/s", "Vertical velocity state (z' = dz + d4)"),
    Variable::real_output(vr::D1, "d1", "rad/s", "Mismatched disturbance applied to the roll kinematics (profile plus d1_ext)").depends_on(&[vr::D1_EXT]),
    Variable::real_output(vr::D2, "d2", "rad/s", "Mismatched disturbance applied to the pitch kinematics (profile plus d2_ext)").depends_on(&[vr::D2_EXT]),
    Variable::real_output(vr::D3, "d3", "rad/s", "Mismatched disturbance applied to the yaw kinematics (profile plus d3_ext)").depends_on(&[vr::D3_EXT]),
    Variable::real_output(vr::D4, "d4", "m/s", "Mismatched disturbance applied to the altitude kinematics (profile plus d4_ext)").depends_on(&[vr::D4_EXT]),
    Variable::real_output(vr::DM1, "D1", "rad/s2", "Matched disturbance applied to the roll dynamics"),
    Variable::real_output(vr::DM2, "D2", "rad/s2", "Matched disturbance applied to the pitch dynamics"),
    Variable::real_output(vr::DM3, "D3", "rad/s2", "Matched disturbance applied to the yaw dynamics"),
    Variable::real_output(vr::DM4, "D4", "m/s2", "Matched disturbance applied to the altitude dynamics"),
    Variable::real_parameter(vr::M, "m", "kg", MASS, "Mass (nominal value; see alpha4 for its variation)").range(POSITIVE, INF),
    Variable::real_parameter(vr::G, "g", "m/s2", GRAVITY, "Gravitational acceleration"),
    Variable::real_parameter(vr::JR, "Jr", "kg.m2", 6.5e-7, "Rotor inertia (gyroscopic terms)").range(0.0, INF),
    Variable::real_parameter(vr::IXX, "Ixx", "kg.m2", 2.5e-4, "Moment of inertia about the x axis (nominal value; see alpha1)").range(POSITIVE, INF),
    Variable::real_parameter(vr::IYY, "Iyy", "kg.m2", 2.32e-4, "Moment of inertia about the y axis (nominal value; see alpha2)").range(POSITIVE, INF),
    Variable::real_parameter(vr::IZZ, "Izz", "kg.m2", 3.73e-4, "Moment of inertia about the z axis (nominal value; see alpha3)").range(POSITIVE, INF),
    Variable::real_parameter(vr::L, "l", "m", 0.225, "Arm length").range(POSITIVE, INF),
    Variable::real_parameter(vr::OMEGA_R, "omega_r", "rad/s", 0.0, "Relative rotor speed w1 - w2 + w3 - w4 of the gyroscopic terms (0: balanced rotors)").tunable(),
    Variable::real_parameter(vr::PHI0, "phi0", "rad", 0.0, "Initial roll angle"),
    Variable::real_parameter(vr::DPHI0, "dphi0", "rad/s", 0.0, "Initial roll rate"),
    Variable::real_parameter(vr::THETA0, "theta0", "rad", 0.0, "Initial pitch angle"),
    Variable::real_parameter(vr::DTHETA0, "dtheta0", "rad/s", 0.0, "Initial pitch rate"),
    Variable::real_parameter(vr::PSI0, "psi0", "rad", 0.0, "Initial yaw angle"),
    Variable::real_parameter(vr::DPSI0, "dpsi0", "rad/s", 0.0, "Initial yaw rate"),
    Variable::real_parameter(vr::Z0, "z0", "m", 0.0, "Initial altitude"),
    Variable::real_parameter(vr::DZ0, "dz0", "m/s", 0.0, "Initial vertical velocity"),
    Variable::boolean_parameter(vr::DIST_ENABLED, "dist_enabled", true, "Apply the built-in disturbance profile of eq. 37"),
    Variable::real_parameter(vr::DIST_ONSET, "dist_onset", "s", 6.0, "Time at which the disturbance starts"),
    Variable::real_parameter(vr::DIST_OMEGA, "dist_omega", "rad/s", 0.4, "Angular frequency of the disturbance sine"),
    Variable::boolean_parameter(vr::DIST_SMOOTH_START, "dist_smooth_start", false, "false: A*sin(omega*t) switched on at the onset (a jump, the paper's sudden injection); true: A*sin(omega*(t - onset))"),
    Variable::real_parameter(vr::D1_AMP, "d1_amp", "rad/s", 0.6, "Amplitude of the mismatched roll disturbance"),
    Variable::real_parameter(vr::D2_AMP, "d2_amp", "rad/s", 0.5, "Amplitude of the mismatched pitch disturbance"),
    Variable::real_parameter(vr::D3_AMP, "d3_amp", "rad/s", 1.5, "Amplitude of the mismatched yaw disturbance"),
    Variable::real_parameter(vr::D4_AMP, "d4_amp", "m/s", 0.8, "Amplitude of the mismatched altitude disturbance"),
    Variable::real_parameter(vr::DM1_AMP, "D1_amp", "rad/s2", 0.0, "Amplitude of the matched roll disturbance (same time law)"),
    Variable::real_parameter(vr::DM2_AMP, "D2_amp", "rad/s2", 0.0, "Amplitude of the matched pitch disturbance (same time law)"),
    Variable::real_parameter(vr::DM3_AMP, "D3_amp", "rad/s2", 0.0, "Amplitude of the matched yaw disturbance (same time law)"),
    Variable::real_parameter(vr::DM4_AMP, "D4_amp", "m/s2", 0.0, "Amplitude of the matched altitude disturbance (same time law)"),
    Variable::boolean_parameter(vr::INERTIA_ENABLED, "inertia_enabled", true, "Vary inertias and mass in time as eq. 38 (read as percent of the nominal values)"),
    Variable::real_parameter(vr::ALPHA1, "alpha1", "%", 1.0, "Ixx(t) = Ixx*(1 + alpha1/100*sin(inertia_omega*t))").range(ALPHA_MIN, ALPHA_MAX),
    Variable::real_parameter(vr::ALPHA2, "alpha2", "%", 5.0, "Iyy(t) = Iyy*(1 + alpha2/100*sin(inertia_omega*t))").range(ALPHA_MIN, ALPHA_MAX),
    Variable::real_parameter(vr::ALPHA3, "alpha3", "%", 3.0, "Izz(t) = Izz*(1 + alpha3/100*sin(inertia_omega*t))").range(ALPHA_MIN, ALPHA_MAX),
    Variable::real_parameter(vr::ALPHA4, "alpha4", "%", 7.0, "m(t) = m*(1 + alpha4/100*sin(inertia_omega*t))").range(ALPHA_MIN, ALPHA_MAX),
    Variable::real_parameter(vr::INERTIA_OMEGA, "inertia_omega", "rad/s", 1.0, "Angular frequency of the inertia variation"),
    Variable::real_parameter(vr::MAX_STEP, "max_step", "s", 1e-4, "Largest internal RK4 step; each communication step is cut into equal sub-steps no longer than this").range(1e-7, 1.0),
];

/// The `Quadrotor` FMU's description.
pub const INFO: ModelInfo = ModelInfo {
    identifier: "Quadrotor",
    description: "Quadrotor attitude and altitude dynamics with mismatched and matched disturbances and time-varying inertia (Maqsood and Qu, NDOSMC)",
    variables: VARIABLES,
    default_experiment: (0.0, 20.0, 1e-3),
};
