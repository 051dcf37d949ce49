//! Every variable of the `NdoSmcController` FMU, declared once next to the field that
//! stores it: the single source of its value references, its get/set code, its saved FMU
//! state and its model description (`build.rs` compiles this file too). The start values
//! are the project's tuning, `ControllerConfig::default()` (a test checks that the two
//! agree).

use crate::control::modes::{
    AttitudeInput, Mode, MomentModel, OutputTiming, RateInput, SwitchingLaw, VelocityInput,
};
use crate::physics::options::{Actuation, ArmLayout, Frame};

const POSITIVE: f64 = 1e-12;
/// Above a relative uncertainty of 1/2 the input gain of the worst-case airframe may change
/// sign and no gain schedule exists (`GainSchedule::new` refuses it).
const RHO_MAX: f64 = 0.49;
const INF: f64 = f64::INFINITY;
/// The range of `input_gain_estimate`: `control::ndosmc::INPUT_GAIN_RATIO_RANGE` (which
/// `build.rs` cannot reach; a test checks that the two agree).
pub(crate) const INPUT_GAIN_ESTIMATE_RANGE: (f64, f64) = (0.25, 4.0);
/// Physical bounds of the measurements: roll and pitch within a half turn (the paper's
/// Euler-angle model is singular beyond), an unwrapped yaw of some hundred turns, rates and
/// positions far beyond any flight but not absurd.
const HALF_TURN: f64 = std::f64::consts::PI;
const YAW_LIMIT: f64 = 1e3;
const RATE_LIMIT: f64 = 1e3;
const QUATERNION_LIMIT: f64 = 2.0;
/// The largest generalised input (N) the law outputs: the plant's input range.
pub const FORCE_LIMIT: f64 = 1e6;
const POSITION_LIMIT: f64 = 1e4;
const REFERENCE_RATE_LIMIT: f64 = 1e4;

/// The channels, in the order of every per-channel array.
const CHANNELS: &[&str] = &["roll", "pitch", "yaw", "altitude"];
/// The rotors, by index.
const ROTORS: &[&str] = &["rotor 1", "rotor 2", "rotor 3", "rotor 4"];
/// Body axes.
const AXES: &[&str] = &["x", "y", "z"];

crate::fmu_variables! {
    model: crate::models::controller::ControllerFmu,
    identifier: "NdoSmcController",
    description: "Nonlinear disturbance observer based sliding mode controller of a quadrotor's attitude and altitude: nominal-model SMC, gain-scheduled SMC tracking the nominal model, and the disturbance observer (Maqsood and Qu)",
    default_experiment: (0.0, 20.0, 1e-3),
    variables: {
        /// Measured roll angle (connect to the plant output phi)
        phi: input Real unit("rad") start(0.0) range(-HALF_TURN, HALF_TURN) => { measured[0] };
        /// Measured roll rate state (connect to the plant output dphi)
        dphi: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT) => { measured[1] };
        /// Measured pitch angle (connect to the plant output theta)
        theta: input Real unit("rad") start(0.0) range(-HALF_TURN, HALF_TURN) => { measured[2] };
        /// Measured pitch rate state (connect to the plant output dtheta)
        dtheta: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT) => { measured[3] };
        /// Measured yaw angle (connect to the plant output psi)
        psi: input Real unit("rad") start(0.0) range(-YAW_LIMIT, YAW_LIMIT) => { measured[4] };
        /// Measured yaw rate state (connect to the plant output dpsi)
        dpsi: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT) => { measured[5] };
        /// Measured altitude (connect to the plant output z)
        z: input Real unit("m") start(0.0) range(-POSITION_LIMIT, POSITION_LIMIT) => { measured[6] };
        /// Measured vertical velocity state (connect to the plant output dz)
        dz: input Real unit("m/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT) => { measured[7] };
        /// Attitude quaternion, scalar part (attitude_input = quaternion; body frame in the
        /// world frame of `frame`)
        quat_w: input Real unit("1") start(1.0) range(-QUATERNION_LIMIT, QUATERNION_LIMIT)
            => { sensors.quaternion[0] };
        /// Attitude quaternion, x part (attitude_input = quaternion)
        quat_x: input Real unit("1") start(0.0) range(-QUATERNION_LIMIT, QUATERNION_LIMIT)
            => { sensors.quaternion[1] };
        /// Attitude quaternion, y part (attitude_input = quaternion)
        quat_y: input Real unit("1") start(0.0) range(-QUATERNION_LIMIT, QUATERNION_LIMIT)
            => { sensors.quaternion[2] };
        /// Attitude quaternion, z part (attitude_input = quaternion)
        quat_z: input Real unit("1") start(0.0) range(-QUATERNION_LIMIT, QUATERNION_LIMIT)
            => { sensors.quaternion[3] };
        /// Body rate about body x (a gyro; rate_input = body_rates)
        body_rate_x: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_rate[0] };
        /// Body rate about body y (rate_input = body_rates)
        body_rate_y: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_rate[1] };
        /// Body rate about body z (rate_input = body_rates)
        body_rate_z: input Real unit("rad/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_rate[2] };
        /// Velocity along body x (velocity_input = body)
        body_velocity_x: input Real unit("m/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_velocity[0] };
        /// Velocity along body y (velocity_input = body)
        body_velocity_y: input Real unit("m/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_velocity[1] };
        /// Velocity along body z (velocity_input = body)
        body_velocity_z: input Real unit("m/s") start(0.0) range(-RATE_LIMIT, RATE_LIMIT)
            => { sensors.body_velocity[2] };
        /// External roll reference (used when use_external_reference = true)
        phi_ref_ext: input Real unit("rad") start(0.0) range(-HALF_TURN, HALF_TURN)
            => { external_reference.value[0] };
        /// First derivative of the external roll reference
        phi_ref_ext_d: input Real unit("rad/s") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.rate[0] };
        /// Second derivative of the external roll reference
        phi_ref_ext_dd: input Real unit("rad/s2") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.accel[0] };
        /// External pitch reference (used when use_external_reference = true)
        theta_ref_ext: input Real unit("rad") start(0.0) range(-HALF_TURN, HALF_TURN)
            => { external_reference.value[1] };
        /// First derivative of the external pitch reference
        theta_ref_ext_d: input Real unit("rad/s") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.rate[1] };
        /// Second derivative of the external pitch reference
        theta_ref_ext_dd: input Real unit("rad/s2") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.accel[1] };
        /// External yaw reference (used when use_external_reference = true)
        psi_ref_ext: input Real unit("rad") start(0.0) range(-YAW_LIMIT, YAW_LIMIT)
            => { external_reference.value[2] };
        /// First derivative of the external yaw reference
        psi_ref_ext_d: input Real unit("rad/s") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.rate[2] };
        /// Second derivative of the external yaw reference
        psi_ref_ext_dd: input Real unit("rad/s2") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.accel[2] };
        /// External altitude reference (used when use_external_reference = true)
        z_ref_ext: input Real unit("m") start(0.0) range(-POSITION_LIMIT, POSITION_LIMIT)
            => { external_reference.value[3] };
        /// First derivative of the external altitude reference
        z_ref_ext_d: input Real unit("m/s") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.rate[3] };
        /// Second derivative of the external altitude reference
        z_ref_ext_dd: input Real unit("m/s2") start(0.0)
            range(-REFERENCE_RATE_LIMIT, REFERENCE_RATE_LIMIT) => { external_reference.accel[3] };
        /// Control input: U1..U3 roll, pitch and yaw (moments l*U: the applied body moments
        /// over l), U4 total thrust
        U[4]: output Real unit("N") range(-FORCE_LIMIT, FORCE_LIMIT)
            each(&["roll", "pitch", "yaw", "total thrust"]) deps(all_inputs) => { output.u };
        /// Observer estimate of the mismatched disturbance d (with estimate_lead led over its
        /// age: the value the law uses)
        d_hat[4]: output Real units("rad/s", "rad/s", "rad/s", "m/s") each(CHANNELS)
            deps(phi, dphi, theta, dtheta, psi, dpsi, z, dz) => { output.d_hat };
        /// Roll reference in use
        phi_ref: output Real unit("rad") deps(
            phi_ref_ext, phi_ref_ext_d, phi_ref_ext_dd, theta_ref_ext, theta_ref_ext_d,
            theta_ref_ext_dd, psi_ref_ext, psi_ref_ext_d, psi_ref_ext_dd, z_ref_ext,
            z_ref_ext_d, z_ref_ext_dd) => { output.reference.value[0] };
        /// Pitch reference in use
        theta_ref: output Real unit("rad") deps(
            phi_ref_ext, phi_ref_ext_d, phi_ref_ext_dd, theta_ref_ext, theta_ref_ext_d,
            theta_ref_ext_dd, psi_ref_ext, psi_ref_ext_d, psi_ref_ext_dd, z_ref_ext,
            z_ref_ext_d, z_ref_ext_dd) => { output.reference.value[1] };
        /// Yaw reference in use
        psi_ref: output Real unit("rad") deps(
            phi_ref_ext, phi_ref_ext_d, phi_ref_ext_dd, theta_ref_ext, theta_ref_ext_d,
            theta_ref_ext_dd, psi_ref_ext, psi_ref_ext_d, psi_ref_ext_dd, z_ref_ext,
            z_ref_ext_d, z_ref_ext_dd) => { output.reference.value[2] };
        /// Altitude reference in use
        z_ref: output Real unit("m") deps(
            phi_ref_ext, phi_ref_ext_d, phi_ref_ext_dd, theta_ref_ext, theta_ref_ext_d,
            theta_ref_ext_dd, psi_ref_ext, psi_ref_ext_d, psi_ref_ext_dd, z_ref_ext,
            z_ref_ext_d, z_ref_ext_dd) => { output.reference.value[3] };
        /// Nominal model: roll angle
        phi_n: output Real unit("rad") deps(all_inputs) => { output.nominal[0] };
        /// Nominal model: roll rate state
        dphi_n: output Real unit("rad/s") deps(all_inputs) => { output.nominal[1] };
        /// Nominal model: pitch angle
        theta_n: output Real unit("rad") deps(all_inputs) => { output.nominal[2] };
        /// Nominal model: pitch rate state
        dtheta_n: output Real unit("rad/s") deps(all_inputs) => { output.nominal[3] };
        /// Nominal model: yaw angle
        psi_n: output Real unit("rad") deps(all_inputs) => { output.nominal[4] };
        /// Nominal model: yaw rate state
        dpsi_n: output Real unit("rad/s") deps(all_inputs) => { output.nominal[5] };
        /// Nominal model: altitude
        z_n: output Real unit("m") deps(all_inputs) => { output.nominal[6] };
        /// Nominal model: vertical velocity state
        dz_n: output Real unit("m/s") deps(all_inputs) => { output.nominal[7] };
        /// Nominal sliding variable s = c*e + e'
        s[4]: output Real units("rad/s", "rad/s", "rad/s", "m/s") each(CHANNELS)
            deps(all_inputs) => { output.s };
        /// Actual-system sliding variable delta (traditional SMC: its surface on the plant)
        delta[4]: output Real units("rad/s", "rad/s", "rad/s", "m/s") each(CHANNELS)
            deps(all_inputs) => { output.delta };
        /// Scheduled switching gain K(x) of the actual-system SMC
        switching_gain[4]: output Real units("rad/s2", "rad/s2", "rad/s2", "m/s2") each(CHANNELS)
            deps(all_inputs) => { output.gain };
        /// Rotor commands of the applied control, in the unit actuation says (thrust N, speed
        /// rad/s, throttle 1 or PWM us), within the rotors' limits; 0 with generalised outputs
        rotor_cmd[4]: output Real each(ROTORS) deps(all_inputs) => { actuated.rotor_cmd };
        /// Collective thrust applied
        thrust: output Real unit("N") deps(all_inputs) => { actuated.thrust };
        /// The measurement's latency as the response to the applied commands tells it:
        /// measurement_delay plus the number of sample intervals (0-3) by which the delayed
        /// commands' changes best correlate with the measured accelerations' changes;
        /// measurement_delay until the evidence is clear (predicted over with
        /// plant_identification)
        latency_estimate: output Real unit("s") range(0.0, INF) deps(all_inputs)
            => { fn latency_estimate };
        /// Input gain of the plant relative to the nominal airframe's (the nominal inertia
        /// over the plant's), as the response to the applied commands at latency_estimate
        /// tells it, within 0.25-4; 1 until the latency is identified (used in the law with
        /// plant_identification)
        input_gain_estimate[3]: output Real unit("1")
            range(INPUT_GAIN_ESTIMATE_RANGE.0, INPUT_GAIN_ESTIMATE_RANGE.1) each(AXES) deps(all_inputs)
            => { fn input_gain_estimate };
        /// Body moments applied: l*U1..l*U3 with moment_model = small_angle, the rigid body's
        /// exact moments with rigid_body
        moment[3]: output Real unit("N.m") each(AXES) deps(all_inputs) => { actuated.moment };
        /// Control law
        mode: parameter Enumeration(Mode) start(Mode::Ndosmc) => { config.mode };
        /// Realisation of sgn
        switching: parameter Enumeration(SwitchingLaw) start(SwitchingLaw::BoundaryLayer)
            => { config.switching };
        /// Which inputs give the attitude: the Euler angles phi, theta, psi or the quaternion
        /// quat_w..quat_z
        attitude_input: parameter Enumeration(AttitudeInput) start(AttitudeInput::Euler)
            => { measurement_kinds.attitude };
        /// Which inputs give the angular velocity: the Euler-angle rates dphi, dtheta, dpsi
        /// or the body rates body_rate_x..z (turned into Euler-angle rates exactly)
        rate_input: parameter Enumeration(RateInput) start(RateInput::EulerRates)
            => { measurement_kinds.rate };
        /// Which inputs give the vertical velocity: dz (world) or body_velocity_x..z
        velocity_input: parameter Enumeration(VelocityInput) start(VelocityInput::Vertical)
            => { measurement_kinds.velocity };
        /// Track the reference inputs *_ref_ext instead of the paper's reference
        use_external_reference: parameter Boolean start(false) => { config.use_external_reference };
        /// Shape the reference from the vehicle's initial state within the shaper's rate and
        /// acceleration limits (step set-points settle without overshoot); false: the paper's
        /// law, which tracks the raw reference
        reference_shaper: parameter Boolean start(true) => { config.reference_shaper };
        /// Shaper speed w: the shaped reference settles critically damped at 2w
        shaper_frequency[4]: parameter Real unit("rad/s") starts(4.0, 4.0, 4.0, 2.75)
            range(POSITIVE, INF) each(CHANNELS) => { config.shaper.frequency };
        /// Largest rate of the shaped reference
        shaper_rate_max[4]: parameter Real units("rad/s", "rad/s", "rad/s", "m/s")
            starts(3.0, 3.0, 3.0, 2.0) range(POSITIVE, INF) each(CHANNELS)
            => { config.shaper.rate_max };
        /// Largest acceleration of the shaped reference
        shaper_accel_max[4]: parameter Real units("rad/s2", "rad/s2", "rad/s2", "m/s2")
            starts(30.0, 30.0, 30.0, 5.0) range(POSITIVE, INF) each(CHANNELS)
            => { config.shaper.accel_max };
        /// When the measurement is older than the controller time (Jacobi masters), predict it
        /// forward by its age
        predict_stale_samples: parameter Boolean start(true) => { config.predict_stale_samples };
        /// Use what the response to the applied commands shows of the plant
        /// (latency_estimate, input_gain_estimate): the latency in the prediction and the
        /// matched observer, the roll, pitch and yaw input gains in the law too, and once the
        /// latency is named a faster roll, pitch and yaw loop where the sensor noise allows
        /// (NDOSMC; docs/CONTROLLER.md, "Plant identification and estimate lead")
        plant_identification: parameter Boolean start(true) => { config.plant_identification };
        /// Lead d_hat and the altitude's matched estimate by their filtered rates over how
        /// old they are (NDOSMC)
        estimate_lead: parameter Boolean start(true) => { config.estimate_lead };
        /// When the output takes in the measured inputs: predicted (computed in the step that
        /// leads to the communication point from the sample set before it, predicted over
        /// the step with the applied command; the same in every master order) or
        /// feedthrough (from the inputs set at the same point; for Gauss-Seidel masters)
        output_timing: parameter Enumeration(OutputTiming) start(OutputTiming::Predicted)
            => { config.output_timing };
        /// Known age of the measured inputs when they are set (the plant's sensor latency),
        /// over which they are predicted too; 0 if unknown (never needed for stability)
        measurement_delay: parameter Real unit("s") start(0.0) range(0.0, 0.1)
            => { config.measurement_delay };
        /// Samples of measurement latency the actual-system gains are limited for without
        /// knowing of them (the loop-bandwidth rule, docs/CONTROLLER.md); 0 if the plant has
        /// none
        latency_margin: parameter Real unit("1") start(2.0) range(0.0, 100.0)
            => { config.latency_margin };
        /// Gain of the matched-disturbance observer (mode ndosmc): the rate acceleration the
        /// nominal model misses with the applied command (mass and inertia mismatch, a weak
        /// rotor), filtered and cancelled in the law; limited to half the loop bandwidth
        /// (0: off, the paper's law)
        matched_observer_gain: parameter Real unit("1/s") start(20.0) range(0.0, INF)
            => { config.matched_gain };
        /// The most sensor noise the disturbance estimate and the surface's position term may
        /// carry, per channel: the observer gain is limited to it over the position noise the
        /// observer estimates, the loop's bandwidth to three times that, and the motor lead
        /// of the collective thrust is lengthened with the height's noise (0: off, the paper's
        /// law)
        noise_rate_limit: parameter Real unit("rad/s") start(0.05) range(0.0, INF)
            => { config.noise_rate_limit };
        /// Surface slope c of s = c*e + e' and delta = c*zeta + zeta'
        c[4]: parameter Real unit("1/s") start(50.0) range(POSITIVE, INF) each(CHANNELS)
            => { config.c };
        /// Proportional reaching gain k of the nominal SMC, eq. 13
        k[4]: parameter Real unit("1/s") start(5.0) range(POSITIVE, INF) each(CHANNELS)
            => { config.k };
        /// Switching gain eta of the nominal SMC, eq. 13
        eta[4]: parameter Real units("rad/s2", "rad/s2", "rad/s2", "m/s2") starts(2.0, 1.0, 1.8, 2.0)
            range(0.0, INF) each(CHANNELS) => { config.eta };
        /// Linear gain on delta of the actual-system SMC (the paper's eta*delta in eq. 21)
        lambda[4]: parameter Real unit("1/s") start(600.0) range(0.0, INF) each(CHANNELS)
            => { config.lambda };
        /// Observer gain h, eq. 24-25
        h[4]: parameter Real unit("1/s") start(1000.0) range(0.0, INF) each(CHANNELS)
            => { config.h };
        /// Boundary-layer width on delta (switching = boundary_layer)
        boundary[4]: parameter Real units("rad/s", "rad/s", "rad/s", "m/s") start(0.05)
            range(0.0, INF) each(CHANNELS) => { config.boundary };
        /// Boundary-layer width on the nominal s (switching = boundary_layer)
        nominal_boundary[4]: parameter Real units("rad/s", "rad/s", "rad/s", "m/s") start(0.05)
            range(0.0, INF) each(CHANNELS) => { config.nominal_boundary };
        /// Largest slope K/width of the boundary layer on delta; the layer widens beyond
        /// boundary when K(x) would exceed it (0: no limit)
        max_switching_slope[4]: parameter Real unit("1/s") start(200.0) range(0.0, INF)
            each(CHANNELS) => { config.max_switching_slope };
        /// Relative uncertainty bound of the inertia (Ixx, Iyy, Izz) or mass (altitude) for
        /// the gain scheduling
        rho[4]: parameter Real unit("1") starts(0.01, 0.05, 0.03, 0.07) range(0.0, RHO_MAX)
            each(CHANNELS) => { config.bounds.parameter_relative };
        /// Bound of the observer error |d - d_hat| for the gain scheduling
        observer_error_bound[4]: parameter Real units("rad/s", "rad/s", "rad/s", "m/s")
            start(0.001) range(0.0, INF) each(CHANNELS) => { config.bounds.observer_error };
        /// Bound d* of the mismatched disturbance (gain scheduling without observer)
        mismatched_bound[4]: parameter Real units("rad/s", "rad/s", "rad/s", "m/s")
            starts(0.6, 0.5, 1.5, 0.8) range(0.0, INF) each(CHANNELS) => { config.bounds.mismatched };
        /// Bound D* of the matched disturbance for the gain scheduling
        matched_bound[4]: parameter Real units("rad/s2", "rad/s2", "rad/s2", "m/s2") start(0.0)
            range(0.0, INF) each(CHANNELS) => { config.bounds.matched };
        /// Margin epsilon added to the scheduled gain K(x)
        epsilon[4]: parameter Real units("rad/s2", "rad/s2", "rad/s2", "m/s2") start(0.1)
            range(0.0, INF) each(CHANNELS) => { config.bounds.epsilon };
        /// Nominal mass of the controller's model
        m: parameter Real unit("kg") start(0.18) range(POSITIVE, INF) => { config.airframe.m };
        /// Gravitational acceleration of the controller's model
        g: parameter Real unit("m/s2") start(9.81) => { config.airframe.g };
        /// Nominal rotor inertia of the controller's model
        Jr: parameter Real unit("kg.m2") start(6.5e-7) range(0.0, INF) => { config.airframe.jr };
        /// Nominal moment of inertia about x of the controller's model
        Ixx: parameter Real unit("kg.m2") start(2.5e-4) range(POSITIVE, INF) => { config.airframe.ixx };
        /// Nominal moment of inertia about y of the controller's model
        Iyy: parameter Real unit("kg.m2") start(2.32e-4) range(POSITIVE, INF) => { config.airframe.iyy };
        /// Nominal moment of inertia about z of the controller's model
        Izz: parameter Real unit("kg.m2") start(3.73e-4) range(POSITIVE, INF) => { config.airframe.izz };
        /// Nominal arm length of the controller's model
        l: parameter Real unit("m") start(0.225) range(POSITIVE, INF) => { config.airframe.l };
        /// Relative rotor speed assumed by the nominal model of the controller's model
        omega_r: parameter Real unit("rad/s") start(0.0) => { config.airframe.omega_r };
        /// Axes of the measured inputs and of the external reference: the paper's z up, or
        /// NED/FRD (pitch, yaw, z and their rates change sign); the control outputs are in the
        /// plant's input convention either way, the internal signals (references in use,
        /// nominal model) in z up
        frame: parameter Enumeration(Frame) start(Frame::ZUp) => { frame };
        /// What the outputs drive: the paper's generalised U1..U4 only, or rotor commands of
        /// one kind too (U1..U4 are then the applied, saturated control)
        actuation: parameter Enumeration(Actuation) start(Actuation::Generalized) => { actuation };
        /// How the actuator stage turns the law's U1..U3 into body moments: small_angle, eq. 6's
        /// l*U (exact for the paper's model); rigid_body, the moments that give a rigid body
        /// the Euler-angle accelerations eq. 6 predicts for U, from the exact ZYX kinematics at
        /// the state the law used (refused within 0.06 degrees of 90 degrees pitch); the
        /// applied moments are mapped back to the U the observer and the prediction see
        moment_model: parameter Enumeration(MomentModel) start(MomentModel::SmallAngle)
            => { moment_model };
        /// Arm layout of the actuator stage (the plant's)
        layout: parameter Enumeration(ArmLayout) start(ArmLayout::Plus) => { layout };
        /// Arm (1..4, see layout) that each rotor sits on
        rotor_arm[4]: parameter Integer starts(1, 2, 3, 4) range(1.0, 4.0) each(ROTORS)
            => { rotor_arm };
        /// Spin direction of each rotor seen from above: 1 counterclockwise, -1 clockwise
        rotor_spin[4]: parameter Integer starts(1, -1, 1, -1) range(-1.0, 1.0) each(ROTORS)
            => { rotor_spin };
        /// Rotor thrust factor b (thrust = b*w^2), Table 1
        thrust_factor: parameter Real unit("N.s2/rad2") start(3.13e-5) range(POSITIVE, INF)
            => { rotors.coefficients.thrust };
        /// Rotor drag factor d (yaw torque = d*w^2), Table 1
        drag_factor: parameter Real unit("N.m.s2/rad2") start(7.5e-7) range(POSITIVE, INF)
            => { rotors.coefficients.drag };
        /// Lowest rotor speed (zero throttle)
        rotor_speed_min: parameter Real unit("rad/s") start(0.0) range(0.0, INF)
            => { rotors.command.w_min };
        /// Highest rotor speed (full throttle)
        rotor_speed_max: parameter Real unit("rad/s") start(300.0) range(POSITIVE, INF)
            => { rotors.command.w_max };
        /// PWM pulse width of zero throttle
        pwm_min: parameter Real unit("us") start(1000.0) range(0.0, INF) => { rotors.command.pwm_min };
        /// PWM pulse width of full throttle
        pwm_max: parameter Real unit("us") start(2000.0) range(0.0, INF) => { rotors.command.pwm_max };
        /// Motor time constant while speeding up, as the plant's (0: ideal motor); the law
        /// estimates the rotor speeds with it and limits its gains for it
        motor_tau_up: parameter Real unit("s") start(0.0) range(0.0, 10.0) => { rotors.motor.tau_up };
        /// Motor time constant while slowing down, as the plant's (0: ideal motor)
        motor_tau_down: parameter Real unit("s") start(0.0) range(0.0, 10.0)
            => { rotors.motor.tau_down };
        /// Time constant the actuator stage makes the motors respond with, commanding ahead
        /// of the motor model within the speed limits (0 or at least the motors' own: no lead)
        motor_tau_target: parameter Real unit("s") start(0.01) range(0.0, 10.0)
            => { motor_tau_target };
        /// Least collective thrust in flight with rotor-level actuation, as a fraction of the
        /// vehicle's weight (the controller's estimate): keeps roll, pitch and yaw authority
        /// when the altitude channel asks for no thrust (0: none)
        thrust_floor: parameter Real unit("1") start(0.5) range(0.0, 0.9) => { thrust_floor };
        /// Largest (lambda + K/width)*T for a communication step T; above it both gains are
        /// scaled down so that the sampled loop stays stable (0: no limit)
        sampled_gain_limit: parameter Real unit("1") start(1.0) range(0.0, INF)
            => { config.sampled_gain_limit };
    }
}
