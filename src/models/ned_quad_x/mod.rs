//! The `NedQuadX` test FMU: a quadrotor as a third-party vendor would ship it, with
//! conventions other than ours, so that flying it tests the controller's conventions
//! (issue 9): NED world and FRD body axes, PX4 quad-X rotor order, PWM inputs linear in motor
//! speed, a 2.7 kg airframe, every output sampled and held every 5 ms, Model Exchange and
//! Co-Simulation. Its physics is written here from the equations, on purpose independently
//! of [`crate::physics`] (which our `Quadrotor` uses): a shared bug would hide itself.
//! docs/TEST_VEHICLE.md documents it; it is not shipped in `dist/`.

pub mod variables;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::fmi::model::{Model, ModelExchange, StateReader, StateWriter, StepError};

/// Number of continuous states: position (3), velocity (3), quaternion (4), body rates (3),
/// motor speeds (4), in the order of the `x_*` declarations.
pub const N_X: usize = 17;
const POS: usize = 0;
const VEL: usize = 3;
const QUAT: usize = 6;
const RATE: usize = 10;
const MOTOR: usize = 13;

/// Number of held outputs: position, velocity, quaternion, gyro, Euler angles, motor speeds.
const N_HELD: usize = 20;
const HELD_MOTOR: usize = 16;

/// Pulse widths of zero and full throttle (the vendor's fixed ESC calibration).
pub const PWM_MIN: f64 = 1000.0;
/// Pulse width of full throttle.
pub const PWM_MAX: f64 = 2000.0;

/// Body position of each rotor as signs of (forward, right), times `arm_length / sqrt 2`:
/// PX4 quad-X, 1 front right, 2 rear left, 3 front left, 4 rear right.
const ROTOR_XY: [(f64, f64); 4] = [(1.0, 1.0), (-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)];
/// Sign of each rotor's reaction torque about the body z (down) axis: a rotor spinning
/// counterclockwise seen from above (1 and 2) is driven counterclockwise by its motor, so the
/// body is pushed clockwise seen from above, which is +z in FRD (yaw right); 3 and 4 spin
/// clockwise.
const ROTOR_SPIN: [f64; 4] = [1.0, 1.0, -1.0, -1.0];

/// Rate (1/s) at which the quaternion's norm is pulled back to 1 in the right-hand side:
/// a Model Exchange master owns the states and never renormalises them, so the drift of
/// its integrator is damped here (the term is zero on the unit sphere).
const NORM_GAIN: f64 = 10.0;

/// A sample instant within this fraction of the time (at least absolute below 1 s) counts as
/// reached: a master's event time or step end may be off by round-off.
const TIME_TOLERANCE: f64 = 1e-9;

/// Largest magnitude of a state before a step is called diverged.
const DIVERGENCE_LIMIT: f64 = 1e12;

/// The vendor's airframe: mass, inertia, geometry, rotors and motors.
#[derive(Clone, Debug, PartialEq)]
pub struct Airframe {
    /// Mass (kg).
    pub mass: f64,
    /// Principal moments of inertia about the FRD axes (kg m^2).
    pub inertia: [f64; 3],
    /// Gravitational acceleration, along NED down (m/s^2).
    pub gravity: f64,
    /// Centre to rotor (m).
    pub arm_length: f64,
    /// Thrust per squared rotor speed (N s^2/rad^2).
    pub k_thrust: f64,
    /// Reaction torque per squared rotor speed (N m s^2/rad^2).
    pub k_torque: f64,
    /// Motor lag time constant (s).
    pub motor_tau: f64,
    /// Motor speed at 1000 us (rad/s).
    pub speed_min: f64,
    /// Motor speed at 2000 us (rad/s).
    pub speed_max: f64,
}

impl Airframe {
    /// The motor speed a pulse width asks for: clamped to 1000..2000 us, linear in between.
    pub fn commanded_speed(&self, pwm: f64) -> f64 {
        let throttle = ((pwm - PWM_MIN) / (PWM_MAX - PWM_MIN)).clamp(0.0, 1.0);
        self.speed_min + throttle * (self.speed_max - self.speed_min)
    }

    /// The pulse width that asks for `speed` (the inverse of [`Airframe::commanded_speed`]
    /// within the speed range).
    pub fn pwm_for_speed(&self, speed: f64) -> f64 {
        PWM_MIN + (PWM_MAX - PWM_MIN) * (speed - self.speed_min) / (self.speed_max - self.speed_min)
    }

    /// The rotor speed at which four rotors carry the weight.
    pub fn hover_speed(&self) -> f64 {
        (self.mass * self.gravity / (4.0 * self.k_thrust)).sqrt()
    }

    /// Net force on the vehicle in NED (N): rotor thrust along body -z plus weight.
    fn force_ned(&self, x: &[f64; N_X]) -> Vector3<f64> {
        let thrust: f64 = x[MOTOR..MOTOR + 4]
            .iter()
            .map(|w| self.k_thrust * w * w)
            .sum();
        attitude(x) * Vector3::new(0.0, 0.0, -thrust)
            + Vector3::new(0.0, 0.0, self.mass * self.gravity)
    }

    /// Moment of the rotors about the centre, in FRD (N m).
    fn moment_frd(&self, x: &[f64; N_X]) -> Vector3<f64> {
        let a = self.arm_length * std::f64::consts::FRAC_1_SQRT_2;
        let mut moment = Vector3::zeros();
        for (i, (&(fx, fy), &spin)) in ROTOR_XY.iter().zip(&ROTOR_SPIN).enumerate() {
            let w2 = x[MOTOR + i] * x[MOTOR + i];
            let arm = Vector3::new(fx * a, fy * a, 0.0);
            moment += arm.cross(&Vector3::new(0.0, 0.0, -self.k_thrust * w2));
            moment.z += spin * self.k_torque * w2;
        }
        moment
    }

    /// Whether the vehicle rests on the ground: at or below `pos_d = 0`, not moving up, and
    /// the net force pushing it down (the ground then carries it; friction and skids hold
    /// it in place and level).
    fn resting(&self, x: &[f64; N_X]) -> bool {
        x[POS + 2] >= 0.0 && x[VEL + 2] >= 0.0 && self.force_ned(x).z >= 0.0
    }

    /// `dx/dt` with the motors driven toward `targets` (rad/s).
    pub fn derivative(&self, x: &[f64; N_X], targets: &[f64; 4]) -> [f64; N_X] {
        let mut dx = [0.0; N_X];
        for i in 0..4 {
            dx[MOTOR + i] = (targets[i] - x[MOTOR + i]) / self.motor_tau;
        }
        if self.resting(x) {
            return dx; // the rigid body does not move
        }
        // Translation, NED: m dv/dt = R f_body + m g e_down.
        let acceleration = self.force_ned(x) / self.mass;
        for k in 0..3 {
            dx[POS + k] = x[VEL + k];
            dx[VEL + k] = acceleration[k];
        }
        // Rotation, FRD: J dw/dt = -w x (J w) + M.
        let w = Vector3::new(x[RATE], x[RATE + 1], x[RATE + 2]);
        let j = Vector3::from(self.inertia); // principal axes: J is diagonal
        let dw = (self.moment_frd(x) - w.cross(&j.component_mul(&w))).component_div(&j);
        dx[RATE..RATE + 3].copy_from_slice(dw.as_slice());
        // Attitude: dq/dt = q (x) (0, w) / 2, plus the pull back to the unit sphere.
        let q = Quaternion::new(x[QUAT], x[QUAT + 1], x[QUAT + 2], x[QUAT + 3]);
        let dq = q * Quaternion::from_imag(w) * 0.5 + q * (NORM_GAIN * (1.0 - q.norm_squared()));
        dx[QUAT..QUAT + 4].copy_from_slice(&[dq.w, dq.i, dq.j, dq.k]);
        dx
    }

    /// The state after the ground acted: below the ground the vehicle is put back on it and
    /// stops falling (no bounce); at rest there it stops moving and turning.
    fn contact(&self, mut x: [f64; N_X]) -> [f64; N_X] {
        if x[POS + 2] >= 0.0 {
            x[POS + 2] = 0.0;
            x[VEL + 2] = x[VEL + 2].min(0.0);
            if self.resting(&x) {
                x[VEL..VEL + 3].fill(0.0);
                x[RATE..RATE + 3].fill(0.0);
            }
        }
        x
    }
}

/// The rotation body FRD to NED of the state's (not necessarily unit) quaternion.
fn attitude(x: &[f64; N_X]) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(
        x[QUAT],
        x[QUAT + 1],
        x[QUAT + 2],
        x[QUAT + 3],
    ))
}

/// The unit quaternion of ZYX Euler angles (yaw about down, then pitch, then roll).
pub fn quaternion_from_euler(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (sr, cr) = (0.5 * roll).sin_cos();
    let (sp, cp) = (0.5 * pitch).sin_cos();
    let (sy, cy) = (0.5 * yaw).sin_cos();
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

/// ZYX Euler angles (roll, pitch, yaw) of a unit quaternion; yaw in (-pi, pi].
pub fn euler_from_quaternion(q: &[f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = *q;
    [
        (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y)),
        (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin(),
        (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z)),
    ]
}

/// State of one `NedQuadX` instance.
#[derive(Clone, Debug)]
pub struct NedQuadXFmu {
    airframe: Airframe,
    sensor_period: f64,
    cs_max_step: f64,
    init_pos: [f64; 3],
    init_euler: [f64; 3],
    /// Pulse widths (us), held over each communication step.
    pwm: [f64; 4],
    /// The continuous state (see [`N_X`]).
    x: [f64; N_X],
    time: f64,
    /// The start time: the sample instants are `start_time + k * sensor_period`.
    start_time: f64,
    /// Index `k` of the next sample instant.
    next_sample: u64,
    /// The outputs of the last sample.
    held: [f64; N_HELD],
}

/// Equations and decisions, for `documentation/index.html`.
pub const NOTES_HTML: &str = include_str!("notes.html");

impl NedQuadXFmu {
    fn targets(&self) -> [f64; 4] {
        self.pwm.map(|p| self.airframe.commanded_speed(p))
    }

    fn held(&self, k: usize) -> f64 {
        self.held[k]
    }

    fn held_motor_speed(&self, k: usize) -> f64 {
        self.held[HELD_MOTOR + k]
    }

    fn derivative(&self, k: usize) -> f64 {
        self.airframe.derivative(&self.x, &self.targets())[k]
    }

    fn sample_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.sensor_period
    }

    /// The index of the first sample instant not yet reached at `time`.
    fn index_after(&self, time: f64) -> u64 {
        let mut k = ((time - self.start_time) / self.sensor_period)
            .floor()
            .max(0.0) as u64;
        while reached(time, self.sample_time(k)) {
            k += 1;
        }
        k
    }

    /// What the sensors report for state `x`: the quaternion renormalised, the Euler angles
    /// from it.
    fn measure(x: &[f64; N_X]) -> [f64; N_HELD] {
        let mut out = [0.0; N_HELD];
        out[..6].copy_from_slice(&x[POS..POS + 6]);
        let q = attitude(x);
        let q = [q.w, q.i, q.j, q.k];
        out[6..10].copy_from_slice(&q);
        out[10..13].copy_from_slice(&x[RATE..RATE + 3]);
        out[13..16].copy_from_slice(&euler_from_quaternion(&q));
        out[HELD_MOTOR..].copy_from_slice(&x[MOTOR..MOTOR + 4]);
        out
    }

    /// `x` advanced by `h` with the inputs held: RK4 in equal sub-steps of at most
    /// `cs_max_step`, the ground and the quaternion's norm applied after each.
    fn integrate(&self, mut x: [f64; N_X], h: f64) -> [f64; N_X] {
        let n = (h / self.cs_max_step - 1e-9).ceil().max(1.0);
        let dt = h / n;
        let targets = self.targets();
        let f = |x: &[f64; N_X]| self.airframe.derivative(x, &targets);
        let along = |x: &[f64; N_X], k: &[f64; N_X], s: f64| -> [f64; N_X] {
            std::array::from_fn(|i| x[i] + s * k[i])
        };
        for _ in 0..n as u64 {
            let k1 = f(&x);
            let k2 = f(&along(&x, &k1, 0.5 * dt));
            let k3 = f(&along(&x, &k2, 0.5 * dt));
            let k4 = f(&along(&x, &k3, dt));
            for i in 0..N_X {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            x = self.airframe.contact(x);
            let norm = x[QUAT..QUAT + 4].iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm > 0.0 {
                x[QUAT..QUAT + 4].iter_mut().for_each(|v| *v /= norm);
            }
        }
        x
    }
}

fn tolerance(time: f64) -> f64 {
    TIME_TOLERANCE * time.abs().max(1.0)
}

fn reached(time: f64, instant: f64) -> bool {
    time >= instant - tolerance(instant)
}

impl Model for NedQuadXFmu {
    fn new() -> Self {
        Self {
            airframe: Airframe {
                mass: 0.0,
                inertia: [0.0; 3],
                gravity: 0.0,
                arm_length: 0.0,
                k_thrust: 0.0,
                k_torque: 0.0,
                motor_tau: 1.0,
                speed_min: 0.0,
                speed_max: 0.0,
            },
            sensor_period: 1.0,
            cs_max_step: 1.0,
            init_pos: [0.0; 3],
            init_euler: [0.0; 3],
            pwm: [PWM_MIN; 4],
            x: [0.0; N_X],
            time: 0.0,
            start_time: 0.0,
            next_sample: 0,
            held: [0.0; N_HELD],
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let a = &self.airframe;
        if a.speed_max <= a.speed_min {
            return Err(format!(
                "motor_speed_max = {} rad/s must exceed motor_speed_min = {} rad/s",
                a.speed_max, a.speed_min
            ));
        }
        let mut x = [0.0; N_X];
        x[POS..POS + 3].copy_from_slice(&self.init_pos);
        let [roll, pitch, yaw] = self.init_euler;
        x[QUAT..QUAT + 4].copy_from_slice(&quaternion_from_euler(roll, pitch, yaw));
        // The motors already turn at the speed the initial pulse widths ask for: a vehicle
        // started in the air at hover PWM hovers, with no spin-up transient.
        x[MOTOR..MOTOR + 4].copy_from_slice(&self.targets());
        self.x = self.airframe.contact(x);
        self.time = start_time;
        self.start_time = start_time;
        self.held = Self::measure(&self.x);
        self.next_sample = 1;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), StepError> {
        let end = time + step;
        // Cut the step at the sample instants inside it; one at the end (within round-off)
        // is the end. Transactional: the new state is committed only when it is valid.
        let (mut x, mut held, mut k, mut t) = (self.x, self.held, self.next_sample, time);
        loop {
            let instant = self.sample_time(k);
            if instant > end + tolerance(end) {
                break;
            }
            let target = if (instant - end).abs() <= tolerance(end) {
                end
            } else {
                instant
            };
            if target > t {
                x = self.integrate(x, target - t);
                t = target;
            }
            held = Self::measure(&x);
            k += 1;
        }
        if end > t {
            x = self.integrate(x, end - t);
        }
        if let Some(i) = x
            .iter()
            .position(|v| !v.is_finite() || v.abs() > DIVERGENCE_LIMIT)
        {
            return Err(StepError::Discard(format!(
                "the state diverged: state {i} would be {} at t = {end} s (pwm = {:?})",
                x[i], self.pwm
            )));
        }
        self.x = x;
        self.held = held;
        self.next_sample = k;
        self.time = end;
        Ok(())
    }

    fn save(&self, out: &mut StateWriter) {
        out.f64s(&self.x);
        out.f64(self.time);
        out.f64(self.start_time);
        out.bytes(&self.next_sample.to_le_bytes());
        out.f64s(&self.held);
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), String> {
        input.f64s(&mut self.x)?;
        self.time = input.f64()?;
        self.start_time = input.f64()?;
        let mut index = [0u8; 8];
        index.copy_from_slice(input.bytes(8)?);
        self.next_sample = u64::from_le_bytes(index);
        input.f64s(&mut self.held)
    }
}

impl ModelExchange for NedQuadXFmu {
    const N_STATES: usize = N_X;

    fn continuous_states(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.x);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(x);
    }

    fn derivatives(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.airframe.derivative(&self.x, &self.targets()));
    }

    fn nominals(&self, out: &mut [f64]) {
        // Positions, velocities, the quaternion and rates of order 1; motors of 100 rad/s.
        out.fill(1.0);
        out[MOTOR..].fill(100.0);
    }

    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    fn next_time_event(&self, time: f64) -> Option<f64> {
        let k = self.next_sample.max(self.index_after(time));
        Some(self.sample_time(k))
    }

    fn event_update(&mut self) -> Result<bool, String> {
        // The ground acts at the events (every sample instant): between them the resting
        // vehicle's right-hand side is zero, so it cannot sink further than one integrator
        // step after a touch-down.
        let before = self.x;
        self.x = self.airframe.contact(self.x);
        if reached(self.time, self.sample_time(self.next_sample)) {
            self.held = Self::measure(&self.x);
            self.next_sample = self.index_after(self.time);
        }
        Ok(self.x != before)
    }
}

#[cfg(test)]
mod tests;
