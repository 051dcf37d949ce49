//! The variable table of the `NdoSmcController` FMU: the single source of its model
//! description and of its get/set code. Value references are the rows' positions (checked
//! by a test). The start values are the project's tuning, `ControllerConfig::default()`
//! (a test checks that the two agree); `build.rs` compiles this file, so it holds literals.

use crate::fmi::spec::{ModelInfo, Variable};

/// Value references of the `NdoSmcController` FMU.
#[allow(missing_docs)]
pub mod vr {
    pub const PHI: u32 = 0;
    pub const DPHI: u32 = 1;
    pub const THETA: u32 = 2;
    pub const DTHETA: u32 = 3;
    pub const PSI: u32 = 4;
    pub const DPSI: u32 = 5;
    pub const Z: u32 = 6;
    pub const DZ: u32 = 7;
    pub const PHI_REF_EXT: u32 = 8;
    pub const PHI_REF_EXT_D: u32 = 9;
    pub const PHI_REF_EXT_DD: u32 = 10;
    pub const THETA_REF_EXT: u32 = 11;
    pub const THETA_REF_EXT_D: u32 = 12;
    pub const THETA_REF_EXT_DD: u32 = 13;
    pub const PSI_REF_EXT: u32 = 14;
    pub const PSI_REF_EXT_D: u32 = 15;
    pub const PSI_REF_EXT_DD: u32 = 16;
    pub const Z_REF_EXT: u32 = 17;
    pub const Z_REF_EXT_D: u32 = 18;
    pub const Z_REF_EXT_DD: u32 = 19;
    pub const U1: u32 = 20;
    pub const U2: u32 = 21;
    pub const U3: u32 = 22;
    pub const U4: u32 = 23;
    pub const D_HAT1: u32 = 24;
    pub const D_HAT2: u32 = 25;
    pub const D_HAT3: u32 = 26;
    pub const D_HAT4: u32 = 27;
    pub const PHI_REF: u32 = 28;
    pub const THETA_REF: u32 = 29;
    pub const PSI_REF: u32 = 30;
    pub const Z_REF: u32 = 31;
    pub const PHI_N: u32 = 32;
    pub const DPHI_N: u32 = 33;
    pub const THETA_N: u32 = 34;
    pub const DTHETA_N: u32 = 35;
    pub const PSI_N: u32 = 36;
    pub const DPSI_N: u32 = 37;
    pub const Z_N: u32 = 38;
    pub const DZ_N: u32 = 39;
    pub const S1: u32 = 40;
    pub const S2: u32 = 41;
    pub const S3: u32 = 42;
    pub const S4: u32 = 43;
    pub const DELTA1: u32 = 44;
    pub const DELTA2: u32 = 45;
    pub const DELTA3: u32 = 46;
    pub const DELTA4: u32 = 47;
    pub const K1: u32 = 48;
    pub const K2: u32 = 49;
    pub const K3: u32 = 50;
    pub const K4: u32 = 51;
    pub const MODE: u32 = 52;
    pub const SWITCHING: u32 = 53;
    pub const USE_EXTERNAL_REFERENCE: u32 = 54;
    pub const PREDICT_STALE_SAMPLES: u32 = 55;
    pub const C1: u32 = 56;
    pub const C2: u32 = 57;
    pub const C3: u32 = 58;
    pub const C4: u32 = 59;
    pub const K_GAIN1: u32 = 60;
    pub const K_GAIN2: u32 = 61;
    pub const K_GAIN3: u32 = 62;
    pub const K_GAIN4: u32 = 63;
    pub const ETA1: u32 = 64;
    pub const ETA2: u32 = 65;
    pub const ETA3: u32 = 66;
    pub const ETA4: u32 = 67;
    pub const LAMBDA1: u32 = 68;
    pub const LAMBDA2: u32 = 69;
    pub const LAMBDA3: u32 = 70;
    pub const LAMBDA4: u32 = 71;
    pub const H1: u32 = 72;
    pub const H2: u32 = 73;
    pub const H3: u32 = 74;
    pub const H4: u32 = 75;
    pub const BOUNDARY1: u32 = 76;
    pub const BOUNDARY2: u32 = 77;
    pub const BOUNDARY3: u32 = 78;
    pub const BOUNDARY4: u32 = 79;
    pub const NOMINAL_BOUNDARY1: u32 = 80;
    pub const NOMINAL_BOUNDARY2: u32 = 81;
    pub const NOMINAL_BOUNDARY3: u32 = 82;
    pub const NOMINAL_BOUNDARY4: u32 = 83;
    pub const MAX_SWITCHING_SLOPE1: u32 = 84;
    pub const MAX_SWITCHING_SLOPE2: u32 = 85;
    pub const MAX_SWITCHING_SLOPE3: u32 = 86;
    pub const MAX_SWITCHING_SLOPE4: u32 = 87;
    pub const RHO1: u32 = 88;
    pub const RHO2: u32 = 89;
    pub const RHO3: u32 = 90;
    pub const RHO4: u32 = 91;
    pub const OBSERVER_ERROR_BOUND1: u32 = 92;
    pub const OBSERVER_ERROR_BOUND2: u32 = 93;
    pub const OBSERVER_ERROR_BOUND3: u32 = 94;
    pub const OBSERVER_ERROR_BOUND4: u32 = 95;
    pub const MISMATCHED_BOUND1: u32 = 96;
    pub const MISMATCHED_BOUND2: u32 = 97;
    pub const MISMATCHED_BOUND3: u32 = 98;
    pub const MISMATCHED_BOUND4: u32 = 99;
    pub const MATCHED_BOUND1: u32 = 100;
    pub const MATCHED_BOUND2: u32 = 101;
    pub const MATCHED_BOUND3: u32 = 102;
    pub const MATCHED_BOUND4: u32 = 103;
    pub const EPSILON1: u32 = 104;
    pub const EPSILON2: u32 = 105;
    pub const EPSILON3: u32 = 106;
    pub const EPSILON4: u32 = 107;
    pub const M: u32 = 108;
    pub const G: u32 = 109;
    pub const JR: u32 = 110;
    pub const IXX: u32 = 111;
    pub const IYY: u32 = 112;
    pub const IZZ: u32 = 113;
    pub const L: u32 = 114;
    pub const OMEGA_R: u32 = 115;
    pub const SAMPLED_GAIN_LIMIT: u32 = 116;
}

const POSITIVE: f64 = 1e-12;
/// Above a relative uncertainty of 1/2 the input gain of the worst-case airframe may change
/// sign and no gain schedule exists (`GainSchedule::new` refuses it).
const RHO_MAX: f64 = 0.49;
const INF: f64 = f64::INFINITY;

/// The measured-state inputs.
const MEASURED: &[u32] = &[
    vr::PHI,
    vr::DPHI,
    vr::THETA,
    vr::DTHETA,
    vr::PSI,
    vr::DPSI,
    vr::Z,
    vr::DZ,
];
/// The measured state and the external reference: until the first step, a new measurement
/// restarts the nominal model from it, so the nominal outputs depend on both.
const MEASURED_AND_REFERENCE: &[u32] = &[
    vr::PHI,
    vr::DPHI,
    vr::THETA,
    vr::DTHETA,
    vr::PSI,
    vr::DPSI,
    vr::Z,
    vr::DZ,
    vr::PHI_REF_EXT,
    vr::PHI_REF_EXT_D,
    vr::PHI_REF_EXT_DD,
    vr::THETA_REF_EXT,
    vr::THETA_REF_EXT_D,
    vr::THETA_REF_EXT_DD,
    vr::PSI_REF_EXT,
    vr::PSI_REF_EXT_D,
    vr::PSI_REF_EXT_DD,
    vr::Z_REF_EXT,
    vr::Z_REF_EXT_D,
    vr::Z_REF_EXT_DD,
];
/// The external reference inputs.
const REFERENCE_INPUTS: &[u32] = &[
    vr::PHI_REF_EXT,
    vr::PHI_REF_EXT_D,
    vr::PHI_REF_EXT_DD,
    vr::THETA_REF_EXT,
    vr::THETA_REF_EXT_D,
    vr::THETA_REF_EXT_DD,
    vr::PSI_REF_EXT,
    vr::PSI_REF_EXT_D,
    vr::PSI_REF_EXT_DD,
    vr::Z_REF_EXT,
    vr::Z_REF_EXT_D,
    vr::Z_REF_EXT_DD,
];

/// Every variable of the `NdoSmcController` FMU.
pub const VARIABLES: &[Variable] = &[
    Variable::real_input(vr::PHI, "phi", "rad", 0.0, "Measured roll angle (connect to the plant output phi)"),
    Variable::real_input(vr::DPHI, "dphi", "rad/s", 0.0, "Measured roll rate state (connect to the plant output dphi)"),
    Variable::real_input(vr::THETA, "theta", "rad", 0.0, "Measured pitch angle (connect to the plant output theta)"),
    Variable::real_input(vr::DTHETA, "dtheta", "rad/s", 0.0, "Measured pitch rate state (connect to the plant output dtheta)"),
    Variable::real_input(vr::PSI, "psi", "rad", 0.0, "Measured yaw angle (connect to the plant output psi)"),
    Variable::real_input(vr::DPSI, "dpsi", "rad/s", 0.0, "Measured yaw rate state (connect to the plant output dpsi)"),
    Variable::real_input(vr::Z, "z", "m", 0.0, "Measured altitude (connect to the plant output z)"),
    Variable::real_input(vr::DZ, "dz", "m/s", 0.0, "Measured vertical velocity state (connect to the plant output dz)"),
    Variable::real_input(vr::PHI_REF_EXT, "phi_ref_ext", "rad", 0.0, "External roll reference (used when use_external_reference = true)"),
    Variable::real_input(vr::PHI_REF_EXT_D, "phi_ref_ext_d", "rad/s", 0.0, "First derivative of the external roll reference"),
    Variable::real_input(vr::PHI_REF_EXT_DD, "phi_ref_ext_dd", "rad/s2", 0.0, "Second derivative of the external roll reference"),
    Variable::real_input(vr::THETA_REF_EXT, "theta_ref_ext", "rad", 0.0, "External pitch reference (used when use_external_reference = true)"),
    Variable::real_input(vr::THETA_REF_EXT_D, "theta_ref_ext_d", "rad/s", 0.0, "First derivative of the external pitch reference"),
    Variable::real_input(vr::THETA_REF_EXT_DD, "theta_ref_ext_dd", "rad/s2", 0.0, "Second derivative of the external pitch reference"),
    Variable::real_input(vr::PSI_REF_EXT, "psi_ref_ext", "rad", 0.0, "External yaw reference (used when use_external_reference = true)"),
    Variable::real_input(vr::PSI_REF_EXT_D, "psi_ref_ext_d", "rad/s", 0.0, "First derivative of the external yaw reference"),
    Variable::real_input(vr::PSI_REF_EXT_DD, "psi_ref_ext_dd", "rad/s2", 0.0, "Second derivative of the external yaw reference"),
    Variable::real_input(vr::Z_REF_EXT, "z_ref_ext", "m", 0.0, "External altitude reference (used when use_external_reference = true)"),
    Variable::real_input(vr::Z_REF_EXT_D, "z_ref_ext_d", "m/s", 0.0, "First derivative of the external altitude reference"),
    Variable::real_input(vr::Z_REF_EXT_DD, "z_ref_ext_dd", "m/s2", 0.0, "Second derivative of the external altitude reference"),
    Variable::real_output(vr::U1, "U1", "N", "Roll control input (moment l*U1)").depends_on_all_inputs(),
    Variable::real_output(vr::U2, "U2", "N", "Pitch control input (moment l*U2)").depends_on_all_inputs(),
    Variable::real_output(vr::U3, "U3", "N", "Yaw control input (moment l*U3)").depends_on_all_inputs(),
    Variable::real_output(vr::U4, "U4", "N", "Total thrust").depends_on_all_inputs(),
    Variable::real_output(vr::D_HAT1, "d_hat1", "rad/s", "Observer estimate of the mismatched roll disturbance d1").depends_on(MEASURED),
    Variable::real_output(vr::D_HAT2, "d_hat2", "rad/s", "Observer estimate of the mismatched pitch disturbance d2").depends_on(MEASURED),
    Variable::real_output(vr::D_HAT3, "d_hat3", "rad/s", "Observer estimate of the mismatched yaw disturbance d3").depends_on(MEASURED),
    Variable::real_output(vr::D_HAT4, "d_hat4", "m/s", "Observer estimate of the mismatched altitude disturbance d4").depends_on(MEASURED),
    Variable::real_output(vr::PHI_REF, "phi_ref", "rad", "Roll reference in use").depends_on(REFERENCE_INPUTS),
    Variable::real_output(vr::THETA_REF, "theta_ref", "rad", "Pitch reference in use").depends_on(REFERENCE_INPUTS),
    Variable::real_output(vr::PSI_REF, "psi_ref", "rad", "Yaw reference in use").depends_on(REFERENCE_INPUTS),
    Variable::real_output(vr::Z_REF, "z_ref", "m", "Altitude reference in use").depends_on(REFERENCE_INPUTS),
    Variable::real_output(vr::PHI_N, "phi_n", "rad", "Nominal model: roll angle").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::DPHI_N, "dphi_n", "rad/s", "Nominal model: roll rate state").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::THETA_N, "theta_n", "rad", "Nominal model: pitch angle").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::DTHETA_N, "dtheta_n", "rad/s", "Nominal model: pitch rate state").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::PSI_N, "psi_n", "rad", "Nominal model: yaw angle").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::DPSI_N, "dpsi_n", "rad/s", "Nominal model: yaw rate state").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::Z_N, "z_n", "m", "Nominal model: altitude").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::DZ_N, "dz_n", "m/s", "Nominal model: vertical velocity state").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::S1, "s1", "rad/s", "Nominal sliding variable s = c*e + e' of the roll channel").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::S2, "s2", "rad/s", "Nominal sliding variable s = c*e + e' of the pitch channel").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::S3, "s3", "rad/s", "Nominal sliding variable s = c*e + e' of the yaw channel").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::S4, "s4", "m/s", "Nominal sliding variable s = c*e + e' of the altitude channel").depends_on(MEASURED_AND_REFERENCE),
    Variable::real_output(vr::DELTA1, "delta1", "rad/s", "Actual-system sliding variable delta of the roll channel (traditional SMC: its surface on the plant)").depends_on_all_inputs(),
    Variable::real_output(vr::DELTA2, "delta2", "rad/s", "Actual-system sliding variable delta of the pitch channel (traditional SMC: its surface on the plant)").depends_on_all_inputs(),
    Variable::real_output(vr::DELTA3, "delta3", "rad/s", "Actual-system sliding variable delta of the yaw channel (traditional SMC: its surface on the plant)").depends_on_all_inputs(),
    Variable::real_output(vr::DELTA4, "delta4", "m/s", "Actual-system sliding variable delta of the altitude channel (traditional SMC: its surface on the plant)").depends_on_all_inputs(),
    Variable::real_output(vr::K1, "K1", "rad/s2", "Scheduled switching gain K(x) of the roll channel").depends_on_all_inputs(),
    Variable::real_output(vr::K2, "K2", "rad/s2", "Scheduled switching gain K(x) of the pitch channel").depends_on_all_inputs(),
    Variable::real_output(vr::K3, "K3", "rad/s2", "Scheduled switching gain K(x) of the yaw channel").depends_on_all_inputs(),
    Variable::real_output(vr::K4, "K4", "m/s2", "Scheduled switching gain K(x) of the altitude channel").depends_on_all_inputs(),
    Variable::integer_parameter(vr::MODE, "mode", 2, "Control law: 0 traditional SMC on the plant, 1 gain-scheduled SMC without observer, 2 NDOSMC").range(0.0, 2.0),
    Variable::integer_parameter(vr::SWITCHING, "switching", 1, "Realisation of sgn: 0 sign function, 1 boundary layer sat(x/width)").range(0.0, 1.0),
    Variable::boolean_parameter(vr::USE_EXTERNAL_REFERENCE, "use_external_reference", false, "Track the reference inputs *_ref_ext instead of the paper's reference"),
    Variable::boolean_parameter(vr::PREDICT_STALE_SAMPLES, "predict_stale_samples", true, "When the measurement is older than the controller time (Jacobi masters), predict it forward by its age"),
    Variable::real_parameter(vr::C1, "c1", "1/s", 50.0, "Surface slope c of s = c*e + e' and delta = c*zeta + zeta' (roll)").range(POSITIVE, INF),
    Variable::real_parameter(vr::C2, "c2", "1/s", 50.0, "Surface slope c of s = c*e + e' and delta = c*zeta + zeta' (pitch)").range(POSITIVE, INF),
    Variable::real_parameter(vr::C3, "c3", "1/s", 50.0, "Surface slope c of s = c*e + e' and delta = c*zeta + zeta' (yaw)").range(POSITIVE, INF),
    Variable::real_parameter(vr::C4, "c4", "1/s", 50.0, "Surface slope c of s = c*e + e' and delta = c*zeta + zeta' (altitude)").range(POSITIVE, INF),
    Variable::real_parameter(vr::K_GAIN1, "k1", "1/s", 5.0, "Proportional reaching gain k of the nominal SMC, eq. 13 (roll)").range(POSITIVE, INF),
    Variable::real_parameter(vr::K_GAIN2, "k2", "1/s", 5.0, "Proportional reaching gain k of the nominal SMC, eq. 13 (pitch)").range(POSITIVE, INF),
    Variable::real_parameter(vr::K_GAIN3, "k3", "1/s", 5.0, "Proportional reaching gain k of the nominal SMC, eq. 13 (yaw)").range(POSITIVE, INF),
    Variable::real_parameter(vr::K_GAIN4, "k4", "1/s", 5.0, "Proportional reaching gain k of the nominal SMC, eq. 13 (altitude)").range(POSITIVE, INF),
    Variable::real_parameter(vr::ETA1, "eta1", "rad/s2", 2.0, "Switching gain eta of the nominal SMC, eq. 13 (roll)").range(0.0, INF),
    Variable::real_parameter(vr::ETA2, "eta2", "rad/s2", 1.0, "Switching gain eta of the nominal SMC, eq. 13 (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::ETA3, "eta3", "rad/s2", 1.8, "Switching gain eta of the nominal SMC, eq. 13 (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::ETA4, "eta4", "m/s2", 2.0, "Switching gain eta of the nominal SMC, eq. 13 (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::LAMBDA1, "lambda1", "1/s", 600.0, "Linear gain on delta of the actual-system SMC (the paper's eta*delta in eq. 21) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::LAMBDA2, "lambda2", "1/s", 600.0, "Linear gain on delta of the actual-system SMC (the paper's eta*delta in eq. 21) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::LAMBDA3, "lambda3", "1/s", 600.0, "Linear gain on delta of the actual-system SMC (the paper's eta*delta in eq. 21) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::LAMBDA4, "lambda4", "1/s", 600.0, "Linear gain on delta of the actual-system SMC (the paper's eta*delta in eq. 21) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::H1, "h1", "1/s", 1000.0, "Observer gain h, eq. 24-25 (roll)").range(0.0, INF),
    Variable::real_parameter(vr::H2, "h2", "1/s", 1000.0, "Observer gain h, eq. 24-25 (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::H3, "h3", "1/s", 1000.0, "Observer gain h, eq. 24-25 (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::H4, "h4", "1/s", 1000.0, "Observer gain h, eq. 24-25 (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::BOUNDARY1, "boundary1", "rad/s", 0.05, "Boundary-layer width on delta (switching = 1) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::BOUNDARY2, "boundary2", "rad/s", 0.05, "Boundary-layer width on delta (switching = 1) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::BOUNDARY3, "boundary3", "rad/s", 0.05, "Boundary-layer width on delta (switching = 1) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::BOUNDARY4, "boundary4", "m/s", 0.05, "Boundary-layer width on delta (switching = 1) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::NOMINAL_BOUNDARY1, "nominal_boundary1", "rad/s", 0.05, "Boundary-layer width on the nominal s (switching = 1) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::NOMINAL_BOUNDARY2, "nominal_boundary2", "rad/s", 0.05, "Boundary-layer width on the nominal s (switching = 1) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::NOMINAL_BOUNDARY3, "nominal_boundary3", "rad/s", 0.05, "Boundary-layer width on the nominal s (switching = 1) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::NOMINAL_BOUNDARY4, "nominal_boundary4", "m/s", 0.05, "Boundary-layer width on the nominal s (switching = 1) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::MAX_SWITCHING_SLOPE1, "max_switching_slope1", "1/s", 200.0, "Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::MAX_SWITCHING_SLOPE2, "max_switching_slope2", "1/s", 200.0, "Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::MAX_SWITCHING_SLOPE3, "max_switching_slope3", "1/s", 200.0, "Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::MAX_SWITCHING_SLOPE4, "max_switching_slope4", "1/s", 200.0, "Largest slope K/width of the boundary layer on delta; the layer widens beyond boundary when K(x) would exceed it (0: no limit) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::RHO1, "rho1", "1", 0.01, "Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (roll)").range(0.0, RHO_MAX),
    Variable::real_parameter(vr::RHO2, "rho2", "1", 0.05, "Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (pitch)").range(0.0, RHO_MAX),
    Variable::real_parameter(vr::RHO3, "rho3", "1", 0.03, "Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (yaw)").range(0.0, RHO_MAX),
    Variable::real_parameter(vr::RHO4, "rho4", "1", 0.07, "Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for the gain scheduling (altitude)").range(0.0, RHO_MAX),
    Variable::real_parameter(vr::OBSERVER_ERROR_BOUND1, "observer_error_bound1", "rad/s", 0.001, "Bound of the observer error |d - d_hat| for the gain scheduling (roll)").range(0.0, INF),
    Variable::real_parameter(vr::OBSERVER_ERROR_BOUND2, "observer_error_bound2", "rad/s", 0.001, "Bound of the observer error |d - d_hat| for the gain scheduling (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::OBSERVER_ERROR_BOUND3, "observer_error_bound3", "rad/s", 0.001, "Bound of the observer error |d - d_hat| for the gain scheduling (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::OBSERVER_ERROR_BOUND4, "observer_error_bound4", "m/s", 0.001, "Bound of the observer error |d - d_hat| for the gain scheduling (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::MISMATCHED_BOUND1, "mismatched_bound1", "rad/s", 0.6, "Bound d* of the mismatched disturbance (gain scheduling without observer) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::MISMATCHED_BOUND2, "mismatched_bound2", "rad/s", 0.5, "Bound d* of the mismatched disturbance (gain scheduling without observer) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::MISMATCHED_BOUND3, "mismatched_bound3", "rad/s", 1.5, "Bound d* of the mismatched disturbance (gain scheduling without observer) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::MISMATCHED_BOUND4, "mismatched_bound4", "m/s", 0.8, "Bound d* of the mismatched disturbance (gain scheduling without observer) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::MATCHED_BOUND1, "matched_bound1", "rad/s2", 0.0, "Bound D* of the matched disturbance for the gain scheduling (roll)").range(0.0, INF),
    Variable::real_parameter(vr::MATCHED_BOUND2, "matched_bound2", "rad/s2", 0.0, "Bound D* of the matched disturbance for the gain scheduling (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::MATCHED_BOUND3, "matched_bound3", "rad/s2", 0.0, "Bound D* of the matched disturbance for the gain scheduling (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::MATCHED_BOUND4, "matched_bound4", "m/s2", 0.0, "Bound D* of the matched disturbance for the gain scheduling (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::EPSILON1, "epsilon1", "rad/s2", 0.1, "Margin epsilon added to the scheduled gain K(x) (roll)").range(0.0, INF),
    Variable::real_parameter(vr::EPSILON2, "epsilon2", "rad/s2", 0.1, "Margin epsilon added to the scheduled gain K(x) (pitch)").range(0.0, INF),
    Variable::real_parameter(vr::EPSILON3, "epsilon3", "rad/s2", 0.1, "Margin epsilon added to the scheduled gain K(x) (yaw)").range(0.0, INF),
    Variable::real_parameter(vr::EPSILON4, "epsilon4", "m/s2", 0.1, "Margin epsilon added to the scheduled gain K(x) (altitude)").range(0.0, INF),
    Variable::real_parameter(vr::M, "m", "kg", 0.18, "Nominal mass of the controller's model").range(POSITIVE, INF),
    Variable::real_parameter(vr::G, "g", "m/s2", 9.81, "Gravitational acceleration of the controller's model").range(-INF, INF),
    Variable::real_parameter(vr::JR, "Jr", "kg.m2", 6.5e-7, "Nominal rotor inertia of the controller's model").range(0.0, INF),
    Variable::real_parameter(vr::IXX, "Ixx", "kg.m2", 2.5e-4, "Nominal moment of inertia about x of the controller's model").range(POSITIVE, INF),
    Variable::real_parameter(vr::IYY, "Iyy", "kg.m2", 2.32e-4, "Nominal moment of inertia about y of the controller's model").range(POSITIVE, INF),
    Variable::real_parameter(vr::IZZ, "Izz", "kg.m2", 3.73e-4, "Nominal moment of inertia about z of the controller's model").range(POSITIVE, INF),
    Variable::real_parameter(vr::L, "l", "m", 0.225, "Nominal arm length of the controller's model").range(POSITIVE, INF),
    Variable::real_parameter(vr::OMEGA_R, "omega_r", "rad/s", 0.0, "Relative rotor speed assumed by the nominal model of the controller's model").range(-INF, INF),
    Variable::real_parameter(vr::SAMPLED_GAIN_LIMIT, "sampled_gain_limit", "1", 1.0, "Largest (lambda + K/width)*T for a communication step T; above it both gains are scaled down so that the sampled loop stays stable (0: no limit)").range(0.0, INF),
];

/// The `NdoSmcController` FMU's description.
pub const INFO: ModelInfo = ModelInfo {
    identifier: "NdoSmcController",
    description: "Nonlinear disturbance observer based sliding mode controller of a quadrotor's attitude and altitude: nominal-model SMC, gain-scheduled SMC tracking the nominal model, and the disturbance observer (Maqsood and Qu)",
    variables: VARIABLES,
    default_experiment: (0.0, 20.0, 1e-3),
};
