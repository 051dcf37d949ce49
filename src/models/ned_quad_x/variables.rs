//! Every variable of the `NedQuadX` test FMU, declared once next to the field that stores it
//! (`build.rs` compiles this file too). The names are the vendor's own (NED world, FRD body,
//! PX4 rotor order), deliberately not those of our `Quadrotor`: the FMU tests that the
//! controller adapts to another plant by parameters and connections only.

/// Standard gravity (the vendor's value; our `Quadrotor` uses 9.81).
const STANDARD_GRAVITY: f64 = 9.80665;
const POSITIVE: f64 = 1e-9;
const INF: f64 = f64::INFINITY;
/// The rotors, in PX4 quad-X order.
const ROTORS: &[&str] = &[
    "rotor 1, front right, CCW",
    "rotor 2, rear left, CCW",
    "rotor 3, front left, CW",
    "rotor 4, rear right, CW",
];
/// Bound of a pulse width the FMU accepts at all; within it, widths are clamped to
/// 1000..2000 us (a master that sends 0 for "off" is not refused).
const PWM_LIMIT: f64 = 1e5;

crate::fmu_variables! {
    model: crate::models::ned_quad_x::NedQuadXFmu,
    identifier: "NedQuadX",
    description: "A 2.7 kg quad-X in NED/FRD with PX4 rotor order and PWM inputs: a third-party test plant (not shipped)",
    default_experiment: (0.0, 10.0, 1e-3),
    model_exchange: true,
    variables: {
        /// ESC pulse width, clamped to 1000..2000 us and mapped linearly to motor speed
        /// motor_speed_min..motor_speed_max
        pwm_[4]: input Real unit("us") start(1000.0) range(-PWM_LIMIT, PWM_LIMIT) each(ROTORS)
            => { pwm };
        /// Position north (sampled and held)
        pos_n: output Real unit("m") => { fn held(0) };
        /// Position east (sampled and held)
        pos_e: output Real unit("m") => { fn held(1) };
        /// Position down; 0 is the ground (sampled and held)
        pos_d: output Real unit("m") => { fn held(2) };
        /// Velocity north (sampled and held)
        vel_n: output Real unit("m/s") => { fn held(3) };
        /// Velocity east (sampled and held)
        vel_e: output Real unit("m/s") => { fn held(4) };
        /// Velocity down (sampled and held)
        vel_d: output Real unit("m/s") => { fn held(5) };
        /// Attitude quaternion body FRD to NED, Hamilton, scalar part (sampled and held, unit)
        q_w: output Real unit("1") => { fn held(6) };
        /// Attitude quaternion, x part
        q_x: output Real unit("1") => { fn held(7) };
        /// Attitude quaternion, y part
        q_y: output Real unit("1") => { fn held(8) };
        /// Attitude quaternion, z part
        q_z: output Real unit("1") => { fn held(9) };
        /// Body rate about the forward axis, p (sampled and held)
        gyro_x: output Real unit("rad/s") => { fn held(10) };
        /// Body rate about the right axis, q (sampled and held)
        gyro_y: output Real unit("rad/s") => { fn held(11) };
        /// Body rate about the down axis, r (sampled and held)
        gyro_z: output Real unit("rad/s") => { fn held(12) };
        /// Roll, ZYX Euler angles of the quaternion (sampled and held)
        roll: output Real unit("rad") => { fn held(13) };
        /// Pitch, ZYX Euler angles, nose up positive (sampled and held)
        pitch: output Real unit("rad") => { fn held(14) };
        /// Yaw from north, clockwise seen from above, in (-pi, pi] (sampled and held)
        yaw: output Real unit("rad") => { fn held(15) };
        /// Motor speed (sampled and held; at initialization the speed the pulse width asks
        /// for, hence the declared dependency)
        motor_speed_[4]: output Real unit("rad/s") each(ROTORS) deps(each pwm_)
            => { fn held_motor_speed };
        /// State: position north
        x_pos_n: local Real unit("m") => { x[0] };
        /// State: position east
        x_pos_e: local Real unit("m") => { x[1] };
        /// State: position down
        x_pos_d: local Real unit("m") => { x[2] };
        /// State: velocity north
        x_vel_n: local Real unit("m/s") => { x[3] };
        /// State: velocity east
        x_vel_e: local Real unit("m/s") => { x[4] };
        /// State: velocity down
        x_vel_d: local Real unit("m/s") => { x[5] };
        /// State: attitude quaternion, scalar part (not renormalised)
        x_q_w: local Real unit("1") => { x[6] };
        /// State: attitude quaternion, x part
        x_q_x: local Real unit("1") => { x[7] };
        /// State: attitude quaternion, y part
        x_q_y: local Real unit("1") => { x[8] };
        /// State: attitude quaternion, z part
        x_q_z: local Real unit("1") => { x[9] };
        /// State: body rate p
        x_rate_p: local Real unit("rad/s") => { x[10] };
        /// State: body rate q
        x_rate_q: local Real unit("rad/s") => { x[11] };
        /// State: body rate r
        x_rate_r: local Real unit("rad/s") => { x[12] };
        /// State: motor speed 1
        x_motor_1: local Real unit("rad/s") => { x[13] };
        /// State: motor speed 2
        x_motor_2: local Real unit("rad/s") => { x[14] };
        /// State: motor speed 3
        x_motor_3: local Real unit("rad/s") => { x[15] };
        /// State: motor speed 4
        x_motor_4: local Real unit("rad/s") => { x[16] };
        /// Derivative of x_pos_n
        der_x_pos_n: local Real named("der(x_pos_n)") unit("m/s") derivative_of(x_pos_n)
            => { fn derivative(0) };
        /// Derivative of x_pos_e
        der_x_pos_e: local Real named("der(x_pos_e)") unit("m/s") derivative_of(x_pos_e)
            => { fn derivative(1) };
        /// Derivative of x_pos_d
        der_x_pos_d: local Real named("der(x_pos_d)") unit("m/s") derivative_of(x_pos_d)
            => { fn derivative(2) };
        /// Derivative of x_vel_n
        der_x_vel_n: local Real named("der(x_vel_n)") unit("m/s2") derivative_of(x_vel_n)
            => { fn derivative(3) };
        /// Derivative of x_vel_e
        der_x_vel_e: local Real named("der(x_vel_e)") unit("m/s2") derivative_of(x_vel_e)
            => { fn derivative(4) };
        /// Derivative of x_vel_d
        der_x_vel_d: local Real named("der(x_vel_d)") unit("m/s2") derivative_of(x_vel_d)
            => { fn derivative(5) };
        /// Derivative of x_q_w
        der_x_q_w: local Real named("der(x_q_w)") unit("1/s") derivative_of(x_q_w)
            => { fn derivative(6) };
        /// Derivative of x_q_x
        der_x_q_x: local Real named("der(x_q_x)") unit("1/s") derivative_of(x_q_x)
            => { fn derivative(7) };
        /// Derivative of x_q_y
        der_x_q_y: local Real named("der(x_q_y)") unit("1/s") derivative_of(x_q_y)
            => { fn derivative(8) };
        /// Derivative of x_q_z
        der_x_q_z: local Real named("der(x_q_z)") unit("1/s") derivative_of(x_q_z)
            => { fn derivative(9) };
        /// Derivative of x_rate_p
        der_x_rate_p: local Real named("der(x_rate_p)") unit("rad/s2") derivative_of(x_rate_p)
            => { fn derivative(10) };
        /// Derivative of x_rate_q
        der_x_rate_q: local Real named("der(x_rate_q)") unit("rad/s2") derivative_of(x_rate_q)
            => { fn derivative(11) };
        /// Derivative of x_rate_r
        der_x_rate_r: local Real named("der(x_rate_r)") unit("rad/s2") derivative_of(x_rate_r)
            => { fn derivative(12) };
        /// Derivative of x_motor_1
        der_x_motor_1: local Real named("der(x_motor_1)") unit("rad/s2") derivative_of(x_motor_1)
            => { fn derivative(13) };
        /// Derivative of x_motor_2
        der_x_motor_2: local Real named("der(x_motor_2)") unit("rad/s2") derivative_of(x_motor_2)
            => { fn derivative(14) };
        /// Derivative of x_motor_3
        der_x_motor_3: local Real named("der(x_motor_3)") unit("rad/s2") derivative_of(x_motor_3)
            => { fn derivative(15) };
        /// Derivative of x_motor_4
        der_x_motor_4: local Real named("der(x_motor_4)") unit("rad/s2") derivative_of(x_motor_4)
            => { fn derivative(16) };
        /// Vehicle mass
        mass: parameter Real unit("kg") start(2.7) range(POSITIVE, INF) => { airframe.mass };
        /// Moment of inertia about the body x (forward) axis
        inertia_xx: parameter Real unit("kg.m2") start(0.03) range(POSITIVE, INF)
            => { airframe.inertia[0] };
        /// Moment of inertia about the body y (right) axis
        inertia_yy: parameter Real unit("kg.m2") start(0.03) range(POSITIVE, INF)
            => { airframe.inertia[1] };
        /// Moment of inertia about the body z (down) axis
        inertia_zz: parameter Real unit("kg.m2") start(0.05) range(POSITIVE, INF)
            => { airframe.inertia[2] };
        /// Gravitational acceleration (down)
        gravity: parameter Real unit("m/s2") start(STANDARD_GRAVITY) range(0.0, INF)
            => { airframe.gravity };
        /// Distance from the centre to each rotor; the arms are at +-45 degrees from forward
        arm_length: parameter Real unit("m") start(0.25) range(POSITIVE, INF)
            => { airframe.arm_length };
        /// Rotor thrust coefficient k_f: thrust = k_f * speed^2
        k_thrust: parameter Real unit("N.s2/rad2") start(1.655e-5) range(0.0, INF)
            => { airframe.k_thrust };
        /// Rotor reaction torque coefficient k_m: torque = k_m * speed^2 about the body z axis,
        /// positive (yaw right) for a rotor spinning counterclockwise seen from above
        k_torque: parameter Real unit("N.m.s2/rad2") start(2.65e-7) range(0.0, INF)
            => { airframe.k_torque };
        /// Motor time constant of the first-order lag toward the commanded speed
        motor_tau: parameter Real unit("s") start(0.03) range(1e-4, 10.0) => { airframe.motor_tau };
        /// Motor speed at 1000 us (0: the motor stops)
        motor_speed_min: parameter Real unit("rad/s") start(0.0) range(0.0, INF)
            => { airframe.speed_min };
        /// Motor speed at 2000 us
        motor_speed_max: parameter Real unit("rad/s") start(1000.0) range(0.0, INF)
            => { airframe.speed_max };
        /// Sample-and-hold period of every output, from the start time
        sensor_period: parameter Real unit("s") start(0.005) range(1e-4, 10.0) => { sensor_period };
        /// Largest RK4 step of the Co-Simulation interface
        cs_max_step: parameter Real unit("s") start(5e-4) range(1e-6, 1.0) => { cs_max_step };
        /// Initial position north
        init_pos_n: parameter Real unit("m") start(0.0) => { init_pos[0] };
        /// Initial position east
        init_pos_e: parameter Real unit("m") start(0.0) => { init_pos[1] };
        /// Initial position down (0: landed on the ground; negative: in the air)
        init_pos_d: parameter Real unit("m") start(0.0) range(-INF, 0.0) => { init_pos[2] };
        /// Initial roll (ZYX)
        init_roll: parameter Real unit("rad") start(0.0) range(-3.2, 3.2) => { init_euler[0] };
        /// Initial pitch (ZYX)
        init_pitch: parameter Real unit("rad") start(0.0) range(-1.58, 1.58) => { init_euler[1] };
        /// Initial yaw from north (ZYX)
        init_yaw: parameter Real unit("rad") start(0.0) range(-7.0, 7.0) => { init_euler[2] };
    }
}
