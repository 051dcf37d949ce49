//! The plant as a vehicle: the paper's attitude and altitude (eq. 6) together with the
//! horizontal translation of eq. 1 and, optionally, rotor-level actuation (commands read
//! as thrust, speed, throttle or PWM, a first-order motor lag, a rotor fault).
//!
//! The eight states of eq. 6 are integrated with exactly the operations of
//! [`Plant::advance`] (a test checks the bits), so adding the horizontal states and the
//! rotor model leaves the paper's configuration unchanged. The horizontal translation,
//! world frame z up:
//!
//! ```text
//! x'' = (cos(phi) sin(theta) cos(psi) + sin(phi) sin(psi)) * U4 / m(t)
//! y'' = (cos(phi) sin(theta) sin(psi) - sin(phi) cos(psi)) * U4 / m(t)
//! ```
//!
//! With generalised inputs (the default) `x, y` do not feed back into eq. 6, so they are not
//! in its RK4: over each sub-step they take the two-point Hermite rule of their acceleration,
//! from its value and its time derivative at eq. 6's RK4 nodes (exact for a cubic
//! acceleration; fourth order like RK4, tested against a fine RK4 of all twelve states). A
//! sub-step's end is the next one's start, so the attitude's sines and cosines are needed at
//! one state per sub-step, not at four stages; they follow from the start's by the
//! angle-addition formulas, except `cos(phi)`, `cos(theta)`, which eq. 6's next first stage
//! takes from libm anyway. With rotor-level actuation the horizontal rows stay in eq. 6's
//! RK4 stages (there `U4` follows the motor lag within a step, so the rule would need its
//! rate too).
//!
//! Rotor level: within a communication step the commands, and so the target speeds, are
//! held; the lag `w' = (w_target - w)/tau` then has the exact solution
//! [`Motor::advance`], which the integrator evaluates at each RK4 stage time (no motor
//! states in the RK4 vector, no stiffness for short time constants). The rotor thrusts
//! `b*w^2` (times the fault factor) give the wrench through the [`Mixer`], the wrench the
//! paper's generalised inputs (`U = [Mx/l, My/l, Mz/l, T]`), and the rotor speeds the
//! gyroscopic `omega_r = sum s_i w_i`.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use super::fault::RotorFault;
use super::options::{Actuation, ArmLayout};
use super::plant::{ForcingCache, Plant};
use super::quadrotor::{N_STATES, derivative_with_cosines, rk4_accumulate, rk4_stage};
use super::rigid_body::{
    angular_acceleration, body_rates_from_euler_rates, euler_from_quaternion,
    euler_rates_from_body_rates, quaternion_derivative, quaternion_from_euler,
};
use super::rotors::{
    CommandKind, CommandMap, Layout, Mixer, Motor, RotorCoefficients, RotorGeometry, Spin,
};

/// Number of horizontal states: `[x, dx, y, dy]`.
pub const N_HORIZONTAL: usize = 4;

/// The parameters of rotor-level actuation.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RotorLevel {
    /// Layout, arm length, rotor order and spin directions.
    pub geometry: RotorGeometry,
    /// Thrust and drag factors `b`, `d`.
    pub coefficients: RotorCoefficients,
    /// How a command is read, and the speed and PWM limits.
    pub command: CommandMap,
    /// First-order motor lag.
    pub motor: Motor,
    /// A rotor losing part of its thrust.
    pub fault: RotorFault,
}

impl RotorLevel {
    /// Set the geometry and the command kind from the FMU parameters (the same names on the
    /// plant and the controller): `actuation`, `layout`, the arm of each rotor (1..4), the
    /// spin of each rotor (1 counterclockwise, -1 clockwise) and the arm length `l`; the
    /// mixer for rotor-level actuation, `None` for generalised inputs.
    pub fn configure(
        &mut self,
        actuation: Actuation,
        layout: ArmLayout,
        rotor_arm: &[i32; 4],
        rotor_spin: &[i32; 4],
        arm_length: f64,
    ) -> Result<Option<Mixer>, String> {
        let spin = |s: i32| match s {
            1 => Ok(Spin::Ccw),
            -1 => Ok(Spin::Cw),
            other => Err(format!(
                "rotor_spin must be 1 (counterclockwise) or -1 (clockwise), not {other}"
            )),
        };
        let g = &mut self.geometry;
        g.layout = match layout {
            ArmLayout::Plus => Layout::Plus,
            ArmLayout::X => Layout::X,
        };
        g.arm_length = arm_length;
        g.order = rotor_arm.map(|a| a.clamp(1, 4) as usize);
        g.spin = [
            spin(rotor_spin[0])?,
            spin(rotor_spin[1])?,
            spin(rotor_spin[2])?,
            spin(rotor_spin[3])?,
        ];
        self.command.thrust_factor = self.coefficients.thrust;
        self.command.kind = match actuation {
            Actuation::Generalized | Actuation::Thrust => CommandKind::Thrust,
            Actuation::RotorSpeed => CommandKind::RotorSpeed,
            Actuation::Throttle => CommandKind::Throttle,
            Actuation::PwmLinearInSpeed => CommandKind::PwmLinearInSpeed,
            Actuation::PwmLinearInThrust => CommandKind::PwmLinearInThrust,
        };
        match actuation {
            Actuation::Generalized => Ok(None),
            _ => self.mixer().map(Some),
        }
    }

    /// The mixer of the geometry and coefficients, refused when they are not valid.
    pub fn mixer(&self) -> Result<Mixer, String> {
        self.command.validate()?;
        self.motor.validate()?;
        self.fault.validate()?;
        Mixer::new(self.geometry, self.coefficients)
    }

    /// The target speeds (rad/s) of the commands (clamped to the limits).
    pub fn targets(&self, commands: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| self.command.target_speed(commands[i]))
    }

    /// The rotor speeds `dt` after `w0` with `targets` held (exact motor lag).
    pub fn speeds_after(&self, w0: &[f64; 4], targets: &[f64; 4], dt: f64) -> [f64; 4] {
        std::array::from_fn(|i| self.motor.advance(w0[i], targets[i], dt))
    }

    /// The generalised inputs `U` (N) and the gyroscopic `omega_r` (rad/s) of rotor speeds
    /// `w` at time `t` with arm length `l`, on one side of the fault start (`faulty`).
    pub fn inputs(&self, mixer: &Mixer, w: &[f64; 4], faulty: bool, l: f64) -> ([f64; 4], f64) {
        let mut thrusts = mixer.thrusts_of_speeds(w);
        if faulty {
            let k = self.fault.rotor;
            if (1..=4).contains(&k) {
                thrusts[k - 1] *= 1.0 - self.fault.fraction;
            }
        }
        let u = mixer.wrench_from_thrusts(&thrusts).to_generalized(l);
        (u, self.geometry.omega_r(w))
    }
}

/// What drives the vehicle over one communication step.
#[derive(Clone, Copy, Debug)]
pub enum Drive<'a> {
    /// The paper's generalised inputs `U1..U4` (N), held.
    Generalized([f64; 4]),
    /// Rotor commands, through the rotor model.
    Rotors {
        /// The rotor model.
        rotors: &'a RotorLevel,
        /// Its mixer.
        mixer: &'a Mixer,
        /// Target speeds of the held commands (rad/s).
        targets: [f64; 4],
    },
}

/// The vehicle's state: eq. 6's eight, the horizontal four, the rotor speeds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VehicleState {
    /// `[phi, dphi, theta, dtheta, psi, dpsi, z, dz]`.
    pub x: [f64; N_STATES],
    /// `[x, dx, y, dy]` (m, m/s), world frame z up.
    pub horizontal: [f64; N_HORIZONTAL],
    /// Rotor speeds (rad/s); unused with generalised inputs.
    pub w: [f64; 4],
    /// Newton-Euler attitude: the unit quaternion (scalar first, body to world) and the
    /// body rates `p, q, r` (rad/s); unused by eq. 6.
    pub attitude: [f64; 7],
}

/// Number of states of the Newton-Euler rigid body: position, velocity, quaternion, body
/// rates.
const N_RIGID: usize = 13;

/// `angle` moved by a multiple of 2 pi to within pi of `reference` (yaw stays continuous).
fn unwrap_near(angle: f64, reference: f64) -> f64 {
    let turn = std::f64::consts::TAU;
    angle + turn * ((reference - angle) / turn).round()
}

impl VehicleState {
    /// The Newton-Euler attitude of eq. 6's angles and angle rates: the quaternion of the
    /// ZYX Euler angles and the body rates `W(phi, theta) * (phi', theta', psi')`.
    pub fn attitude_from_euler(x: &[f64; N_STATES]) -> [f64; 7] {
        let q = quaternion_from_euler(x[0], x[2], x[4]);
        let w = body_rates_from_euler_rates(x[0], x[2], &Vector3::new(x[1], x[3], x[5]));
        [q.w, q.i, q.j, q.k, w[0], w[1], w[2]]
    }
}

/// The inputs and `omega_r` in force at one stage time.
#[derive(Clone, Copy)]
struct StageInputs {
    u: [f64; 4],
    omega_r: Option<f64>,
}

/// The [`StageInputs`] of the last stage time: RK4 needs them at three times per sub-step
/// (the mid-point twice, the end again as the next start), and with rotor-level actuation
/// each costs four exponentials of the motor lag.
#[derive(Default)]
struct InputCache {
    last: Option<(u64, bool, StageInputs)>,
}

impl InputCache {
    #[inline]
    fn at(&mut self, tau: f64, faulty: bool, compute: impl FnOnce() -> StageInputs) -> StageInputs {
        match self.last {
            Some((bits, side, inputs)) if bits == tau.to_bits() && side == faulty => inputs,
            _ => {
                let inputs = compute();
                self.last = Some((tau.to_bits(), faulty, inputs));
                inputs
            }
        }
    }
}

/// An angle with its sine and cosine.
#[derive(Clone, Copy, Debug)]
struct Phase {
    angle: f64,
    sin: f64,
    cos: f64,
}

/// Largest increment over a sub-step that [`Phase::advanced_by_series`] may take (100
/// rad/s at the default 0.1 ms); a larger one takes libm.
const MAX_SERIES_INCREMENT: f64 = 1e-2;

impl Phase {
    /// From libm.
    #[inline(always)]
    fn of(angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        Self { angle, sin, cos }
    }

    /// At `angle`, from these values at a nearby angle: the angle-addition formulas with the
    /// increment's sine and cosine by their Taylor series (to `d^7` and `d^6`, truncation
    /// below 1e-17 for `|d| <= 1e-2`): about 20 flops instead of a `sincos` call of ~100
    /// instructions. Not libm's bits (a few ulps off after ten sub-steps, tested), so only
    /// for the horizontal rule, which needs no particular bits. The caller checks the
    /// increment with [`Self::within_series`].
    #[inline(always)]
    fn advanced_by_series(&self, angle: f64) -> Self {
        let d = angle - self.angle;
        let d2 = d * d;
        let sin_d =
            d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
        let cos_d = 1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0)));
        Self {
            angle,
            sin: self.sin * cos_d + self.cos * sin_d,
            cos: self.cos * cos_d - self.sin * sin_d,
        }
    }

    /// Whether `angle` is close enough for [`Self::advanced_by_series`] (a NaN is not).
    #[inline(always)]
    fn within_series(&self, angle: f64) -> bool {
        (angle - self.angle).abs() <= MAX_SERIES_INCREMENT
    }
}

/// The phases the horizontal rule needs at one state and time: `phi, theta, psi` and the
/// inertia variation's `omega*t` (the mass rate goes with its cosine).
#[derive(Clone, Copy, Debug)]
struct EndPhases {
    phi: Phase,
    theta: Phase,
    psi: Phase,
    wave: Phase,
}

impl EndPhases {
    /// From libm, at state `x` and wave phase `wave`.
    #[inline(always)]
    fn of(x: &[f64; N_STATES], wave: f64) -> Self {
        Self {
            phi: Phase::of(x[0]),
            theta: Phase::of(x[2]),
            psi: Phase::of(x[4]),
            wave: Phase::of(wave),
        }
    }

    /// At `x` and `wave`, from these values at the sub-step's start by
    /// [`Phase::advanced_by_series`] (all from libm if one increment is too large for it),
    /// except `cos(phi)` and `cos(theta)`: eq. 6's first RK4 stage of the next sub-step takes
    /// them, so they are libm's (the same bits as its own `cos` would give).
    #[inline(always)]
    fn advanced_to(&self, x: &[f64; N_STATES], wave: f64) -> Self {
        let near = self.phi.within_series(x[0])
            && self.theta.within_series(x[2])
            && self.psi.within_series(x[4])
            && self.wave.within_series(wave);
        if !near {
            return Self::of(x, wave);
        }
        let mut phi = self.phi.advanced_by_series(x[0]);
        let mut theta = self.theta.advanced_by_series(x[2]);
        phi.cos = x[0].cos();
        theta.cos = x[2].cos();
        Self {
            phi,
            theta,
            psi: self.psi.advanced_by_series(x[4]),
            wave: self.wave.advanced_by_series(wave),
        }
    }
}

/// The horizontal acceleration `a = n(phi, theta, psi) * U4/m(t)` and its time derivative
/// at one end of a sub-interval, on one side of the disturbance onset.
#[derive(Clone, Copy)]
struct HorizontalEnd {
    /// The time's bits and the side of the onset the values hold for: the end of one
    /// sub-interval is the start of the next only when both agree.
    key: (u64, bool),
    /// The phases there.
    phases: EndPhases,
    /// `(x'', y'')` (m/s2).
    accel: [f64; 2],
    /// `(x''', y''')` (m/s3).
    rate: [f64; 2],
}

impl HorizontalEnd {
    /// The values at time `t` of eq. 6's state `x` with thrust `u4`, on the side `active`.
    ///
    /// `a = n * s` with `n = (c_phi s_theta c_psi + s_phi s_psi, c_phi s_theta s_psi - s_phi
    /// c_psi)` and `s = U4 * b4(t)`; `a' = n' s + n s'`, where `n'` follows from the angle
    /// derivatives (eq. 6's kinematic rows: rate state plus the mismatched disturbance) and
    /// `s' = U4 * db4/dt = -U4 * m' * b4^2` (the inertia variation also varies the mass).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn at(
        plant: &Plant,
        x: &[f64; N_STATES],
        phases: EndPhases,
        t: f64,
        active: bool,
        u4: f64,
        d_ext: &[f64; 4],
        forcing: &mut ForcingCache,
    ) -> Self {
        let (sin_phi, cos_phi) = (phases.phi.sin, phases.phi.cos);
        let (sin_theta, cos_theta) = (phases.theta.sin, phases.theta.cos);
        let (sin_psi, cos_psi) = (phases.psi.sin, phases.psi.cos);
        let f = forcing.at(plant, t, active, d_ext);
        let b4 = f.coefficients.b[3];
        let (rate_phi, rate_theta, rate_psi) = (x[1] + f.d[0], x[3] + f.d[1], x[5] + f.d[2]);
        let specific_thrust = u4 * b4;
        let mass_rate = plant.inertia.mass_rate_amplitude(&plant.airframe) * phases.wave.cos;
        let specific_thrust_rate = -u4 * mass_rate * b4 * b4;
        let nx = cos_phi * sin_theta * cos_psi + sin_phi * sin_psi;
        let ny = cos_phi * sin_theta * sin_psi - sin_phi * cos_psi;
        let dnx = (-sin_phi * sin_theta * cos_psi + cos_phi * sin_psi) * rate_phi
            + cos_phi * cos_theta * cos_psi * rate_theta
            - ny * rate_psi;
        let dny = (-sin_phi * sin_theta * sin_psi - cos_phi * cos_psi) * rate_phi
            + cos_phi * cos_theta * sin_psi * rate_theta
            + nx * rate_psi;
        Self {
            key: (t.to_bits(), active),
            phases,
            accel: [nx * specific_thrust, ny * specific_thrust],
            rate: [
                dnx * specific_thrust + nx * specific_thrust_rate,
                dny * specific_thrust + ny * specific_thrust_rate,
            ],
        }
    }
}

/// Position and velocity after `h` from `p`, `v` under an acceleration known with its rate
/// at both ends (`a0, r0` at the start, `a1, r1` at the end): the two-point Hermite
/// (Euler-Maclaurin) quadrature of `v' = a`, `p' = v`, exact for a cubic `a(t)`:
///
/// ```text
/// v1 = v + h (a0 + a1)/2 + h^2 (r0 - r1)/12
/// p1 = p + h v + h^2 (7 a0 + 3 a1)/20 + h^3 (r0/20 - r1/30)
/// ```
#[inline(always)]
fn hermite_translation(p: f64, v: f64, h: f64, a0: f64, r0: f64, a1: f64, r1: f64) -> (f64, f64) {
    let v1 = v + h * (0.5 * (a0 + a1) + h * ((r0 - r1) * (1.0 / 12.0)));
    let p1 = p + h * (v + h * (0.35 * a0 + 0.15 * a1 + h * (0.05 * r0 - r1 * (1.0 / 30.0))));
    (p1, v1)
}

impl Plant {
    /// Advance the vehicle from `t` over `h` (> 0, finite) with `drive` and `d_ext` held:
    /// the RK4 sub-steps of [`Plant::advance`], each sub-step split at the disturbance
    /// onset and at the fault start.
    ///
    /// With generalised inputs eq. 6's eight states are integrated by [`Plant::advance`]'s
    /// own step (the same bits) and the horizontal translation, which does not feed back
    /// into them, by the Hermite quadrature of its acceleration over each sub-interval:
    /// the attitude's trigonometry at one state per sub-step instead of four RK4 stages
    /// (see the module documentation). With rotor-level actuation the horizontal rows stay
    /// in eq. 6's RK4 stages.
    pub fn advance_vehicle(
        &self,
        s: &VehicleState,
        t: f64,
        h: f64,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
    ) -> VehicleState {
        match drive {
            Drive::Generalized(u) => self.advance_generalized(s, t, h, u, d_ext),
            Drive::Rotors { .. } => self.advance_coupled(s, t, h, drive, d_ext),
        }
    }

    /// [`Plant::advance_vehicle`] with generalised inputs: the sub-steps and the onset split
    /// of [`Plant::advance`], eq. 6 by its RK4 step, `x, y` by [`hermite_translation`].
    fn advance_generalized(
        &self,
        s: &VehicleState,
        t: f64,
        h: f64,
        u: &[f64; 4],
        d_ext: &[f64; 4],
    ) -> VehicleState {
        let n = self.substeps(h);
        let mut x = s.x;
        let mut horizontal = s.horizontal;
        let mut forcing = ForcingCache::default();
        let mut carried = HorizontalEnd::at(
            self,
            &x,
            EndPhases::of(&x, self.inertia.omega * t),
            t,
            self.disturbance.is_active(t),
            u[3],
            d_ext,
            &mut forcing,
        );
        let mut piece = |x: &mut [f64; N_STATES],
                         horizontal: &mut [f64; N_HORIZONTAL],
                         forcing: &mut ForcingCache,
                         a: f64,
                         b: f64| {
            let active = self.disturbance.is_active(a);
            // The previous piece's end is this one's start unless the onset lies between
            // (same time, the other side's disturbance): then the start is evaluated anew.
            let start = if carried.key == (a.to_bits(), active) {
                carried
            } else {
                // The same state and time: only the disturbance differs.
                HorizontalEnd::at(self, x, carried.phases, a, active, u[3], d_ext, forcing)
            };
            let cosines = (start.phases.phi.cos, start.phases.theta.cos);
            *x = self.one_sided_step_from(x, cosines, a, b, u, d_ext, forcing);
            let phases = start.phases.advanced_to(x, self.inertia.omega * b);
            let end = HorizontalEnd::at(self, x, phases, b, active, u[3], d_ext, forcing);
            let step = b - a;
            for axis in 0..2 {
                let (p, v) = hermite_translation(
                    horizontal[2 * axis],
                    horizontal[2 * axis + 1],
                    step,
                    start.accel[axis],
                    start.rate[axis],
                    end.accel[axis],
                    end.rate[axis],
                );
                horizontal[2 * axis] = p;
                horizontal[2 * axis + 1] = v;
            }
            carried = end;
        };
        let mut t_start = t;
        for j in 1..=n {
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            if self.disturbance.onset_inside(t_start, t_end) {
                let onset = self.disturbance.onset;
                piece(&mut x, &mut horizontal, &mut forcing, t_start, onset);
                piece(&mut x, &mut horizontal, &mut forcing, onset, t_end);
            } else {
                piece(&mut x, &mut horizontal, &mut forcing, t_start, t_end);
            }
            t_start = t_end;
        }
        VehicleState {
            x,
            horizontal,
            w: s.w,
            attitude: s.attitude,
        }
    }

    /// [`Plant::advance_vehicle`] with every state in one RK4 (rotor-level actuation; with
    /// generalised inputs the reference the Hermite rule is tested against).
    fn advance_coupled(
        &self,
        s: &VehicleState,
        t: f64,
        h: f64,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
    ) -> VehicleState {
        let n = self.substeps(h);
        let mut x = s.x;
        let mut horizontal = s.horizontal;
        let mut t_start = t;
        let mut forcing = ForcingCache::default();
        let mut inputs = InputCache::default();
        let fault_start = match drive {
            Drive::Rotors { rotors, .. } if rotors.fault.rotor != 0 => Some(rotors.fault.start),
            _ => None,
        };
        for j in 1..=n {
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            // The switching instants strictly inside this sub-step, in order.
            let mut cuts = [t_end; 2];
            let mut count = 0;
            for instant in [
                self.disturbance
                    .onset_inside(t_start, t_end)
                    .then_some(self.disturbance.onset),
                fault_start.filter(|&f| t_start < f && f < t_end),
            ]
            .into_iter()
            .flatten()
            {
                cuts[count] = instant;
                count += 1;
            }
            if count == 2 && cuts[1] < cuts[0] {
                cuts.swap(0, 1);
            }
            let mut a = t_start;
            for &b in cuts[..count].iter().chain(std::iter::once(&t_end)) {
                if b > a {
                    (x, horizontal) = self.vehicle_step(
                        &x,
                        &horizontal,
                        s,
                        t,
                        a,
                        b,
                        drive,
                        d_ext,
                        &mut forcing,
                        &mut inputs,
                    );
                }
                a = b;
            }
            t_start = t_end;
        }
        let w = match drive {
            Drive::Generalized(_) => s.w,
            Drive::Rotors {
                rotors, targets, ..
            } => rotors.speeds_after(&s.w, targets, h),
        };
        VehicleState {
            x,
            horizontal,
            w,
            attitude: s.attitude,
        }
    }

    /// The inputs at stage time `tau` of a step that started at `t0` with rotor speeds
    /// `w0`, on the side of the fault start given by `faulty`.
    // Always inlined: the RK4s call it at every stage, and whether LLVM inlines it otherwise
    // moves with unrelated code in this module (measured per rotor-level step: 40,548 when
    // it was not inlined, 39,610 inlined).
    #[inline(always)]
    fn stage_inputs(
        &self,
        drive: &Drive<'_>,
        w0: &[f64; 4],
        t0: f64,
        tau: f64,
        faulty: bool,
    ) -> StageInputs {
        match drive {
            Drive::Generalized(u) => StageInputs {
                u: *u,
                omega_r: None,
            },
            Drive::Rotors {
                rotors,
                mixer,
                targets,
            } => {
                let w = rotors.speeds_after(w0, targets, tau - t0);
                let (u, omega_r) = rotors.inputs(mixer, &w, faulty, self.airframe.l);
                StageInputs {
                    u,
                    omega_r: Some(omega_r),
                }
            }
        }
    }

    /// One RK4 step over `[a, b]` (no switching instant strictly inside) of eq. 6 and the
    /// horizontal translation together; eq. 6's rows with the operations of
    /// [`Plant::advance`].
    #[allow(clippy::too_many_arguments)]
    fn vehicle_step(
        &self,
        x: &[f64; N_STATES],
        horizontal: &[f64; N_HORIZONTAL],
        start: &VehicleState,
        t0: f64,
        a: f64,
        b: f64,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
        forcing: &mut ForcingCache,
        input_cache: &mut InputCache,
    ) -> ([f64; N_STATES], [f64; N_HORIZONTAL]) {
        let active = self.disturbance.is_active(a);
        let faulty = match drive {
            Drive::Rotors { rotors, .. } => rotors.fault.is_active(a),
            Drive::Generalized(_) => false,
        };
        let h = b - a;
        let t_mid = a + 0.5 * h;
        let half = 0.5 * h;
        let mut rhs = |forcing: &mut ForcingCache,
                       tau: f64,
                       x: &[f64; N_STATES],
                       horizontal: &[f64; N_HORIZONTAL]| {
            let inputs = match drive {
                Drive::Generalized(u) => StageInputs {
                    u: *u,
                    omega_r: None,
                },
                Drive::Rotors { .. } => input_cache.at(tau, faulty, || {
                    self.stage_inputs(drive, &start.w, t0, tau, faulty)
                }),
            };
            let f = forcing.at(self, tau, active, d_ext);
            let mut c = f.coefficients;
            if let Some(omega_r) = inputs.omega_r {
                c.omega_r = omega_r;
            }
            let (cos_phi, cos_theta) = (x[0].cos(), x[2].cos());
            let dx = derivative_with_cosines(&c, x, &inputs.u, &f.d, &f.dm, cos_phi, cos_theta);
            let (sin_phi, sin_theta) = (x[0].sin(), x[2].sin());
            let (sin_psi, cos_psi) = (x[4].sin(), x[4].cos());
            let specific_thrust = inputs.u[3] * c.b[3];
            let ax = (cos_phi * sin_theta * cos_psi + sin_phi * sin_psi) * specific_thrust;
            let ay = (cos_phi * sin_theta * sin_psi - sin_phi * cos_psi) * specific_thrust;
            (dx, [horizontal[1], ax, horizontal[3], ay])
        };
        let (k, kh) = rhs(forcing, a, x, horizontal);
        let (mut sum, mut sum_h) = (k, kh);
        let (k, kh) = rhs(
            forcing,
            t_mid,
            &rk4_stage(x, &k, half),
            &rk4_stage(horizontal, &kh, half),
        );
        rk4_accumulate(&mut sum, &k, 2.0);
        rk4_accumulate(&mut sum_h, &kh, 2.0);
        let (k, kh) = rhs(
            forcing,
            t_mid,
            &rk4_stage(x, &k, half),
            &rk4_stage(horizontal, &kh, half),
        );
        rk4_accumulate(&mut sum, &k, 2.0);
        rk4_accumulate(&mut sum_h, &kh, 2.0);
        let (k, kh) = rhs(
            forcing,
            b,
            &rk4_stage(x, &k, h),
            &rk4_stage(horizontal, &kh, h),
        );
        rk4_accumulate(&mut sum, &k, 1.0);
        rk4_accumulate(&mut sum_h, &kh, 1.0);
        let sixth = h / 6.0;
        (
            std::array::from_fn(|i| x[i] + sixth * sum[i]),
            std::array::from_fn(|i| horizontal[i] + sixth * sum_h[i]),
        )
    }

    /// Advance the vehicle with the Newton-Euler rigid body instead of eq. 6's attitude
    /// rows: `J w' = -w x J w + M - Jr w x (0, 0, omega_r)` with `J = diag(Ixx, Iyy, Izz)(t)`,
    /// a unit quaternion (renormalised after each sub-step), and eq. 1's translation from
    /// its rotation matrix. The paper's disturbances act where their Euler-angle rows map
    /// them: the mismatched `d1..d3` as an extra angular velocity `W(phi, theta) d` in the
    /// quaternion kinematics, the matched `D1..D3` as `W(phi, theta) D` in the body
    /// acceleration, `d4` and `D4` on the altitude as in eq. 6. The Euler angles and rates of
    /// the result follow from the quaternion and the body rates (yaw unwrapped).
    pub fn advance_newton_euler(
        &self,
        s: &VehicleState,
        t: f64,
        h: f64,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
    ) -> VehicleState {
        let n = self.substeps(h);
        let mut y: [f64; N_RIGID] = [
            s.horizontal[0],
            s.horizontal[2],
            s.x[6],
            s.horizontal[1],
            s.horizontal[3],
            s.x[7],
            s.attitude[0],
            s.attitude[1],
            s.attitude[2],
            s.attitude[3],
            s.attitude[4],
            s.attitude[5],
            s.attitude[6],
        ];
        let fault_start = match drive {
            Drive::Rotors { rotors, .. } if rotors.fault.rotor != 0 => Some(rotors.fault.start),
            _ => None,
        };
        let mut t_start = t;
        for j in 1..=n {
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            let mut cuts: Vec<f64> = [
                self.disturbance
                    .onset_inside(t_start, t_end)
                    .then_some(self.disturbance.onset),
                fault_start.filter(|&f| t_start < f && f < t_end),
            ]
            .into_iter()
            .flatten()
            .collect();
            cuts.sort_by(f64::total_cmp);
            cuts.push(t_end);
            let mut a = t_start;
            for b in cuts {
                if b > a {
                    y = self.rigid_body_step(&y, s, t, a, b, drive, d_ext);
                }
                a = b;
            }
            t_start = t_end;
        }
        let q = UnitQuaternion::from_quaternion(Quaternion::new(y[6], y[7], y[8], y[9]));
        let [phi, theta, psi] = euler_from_quaternion(&q);
        let psi = unwrap_near(psi, s.x[4]);
        let rates = euler_rates_from_body_rates(phi, theta, &Vector3::new(y[10], y[11], y[12]));
        let w = match drive {
            Drive::Generalized(_) => s.w,
            Drive::Rotors {
                rotors, targets, ..
            } => rotors.speeds_after(&s.w, targets, h),
        };
        VehicleState {
            x: [phi, rates[0], theta, rates[1], psi, rates[2], y[2], y[5]],
            horizontal: [y[0], y[3], y[1], y[4]],
            w,
            attitude: [q.w, q.i, q.j, q.k, y[10], y[11], y[12]],
        }
    }

    /// One RK4 step of the rigid body over `[a, b]` (no switching instant inside).
    #[allow(clippy::too_many_arguments)]
    fn rigid_body_step(
        &self,
        y: &[f64; N_RIGID],
        start: &VehicleState,
        t0: f64,
        a: f64,
        b: f64,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
    ) -> [f64; N_RIGID] {
        let active = self.disturbance.is_active(a);
        let faulty = match drive {
            Drive::Rotors { rotors, .. } => rotors.fault.is_active(a),
            Drive::Generalized(_) => false,
        };
        let rhs = |tau: f64, y: &[f64; N_RIGID]| -> Result<[f64; N_RIGID], ()> {
            let inputs = self.stage_inputs(drive, &start.w, t0, tau, faulty);
            let airframe = self.airframe_at(tau);
            let omega_r = inputs.omega_r.unwrap_or(airframe.omega_r);
            let (profile, dm) = self.disturbance.both_on_side(tau, active);
            let d: [f64; 4] = std::array::from_fn(|i| profile[i] + d_ext[i]);
            let q = Quaternion::new(y[6], y[7], y[8], y[9]);
            let unit = UnitQuaternion::from_quaternion(q);
            let [phi, theta, _] = euler_from_quaternion(&unit);
            let omega = Vector3::new(y[10], y[11], y[12]);
            let w_map = |v: Vector3<f64>| body_rates_from_euler_rates(phi, theta, &v);
            let kinematic = omega + w_map(Vector3::new(d[0], d[1], d[2]));
            let dq = quaternion_derivative(&q, &kinematic);
            let j = Matrix3::from_diagonal(&Vector3::new(airframe.ixx, airframe.iyy, airframe.izz));
            let l = airframe.l;
            let moment = Vector3::new(l * inputs.u[0], l * inputs.u[1], l * inputs.u[2]);
            let domega = angular_acceleration(&j, &omega, &moment, airframe.jr, omega_r)
                .ok_or(())?
                + w_map(Vector3::new(dm[0], dm[1], dm[2]));
            let r = unit.to_rotation_matrix().into_inner();
            let accel = r.column(2) * (inputs.u[3] / airframe.m)
                - Vector3::new(0.0, 0.0, airframe.g - dm[3]);
            Ok([
                y[3],
                y[4],
                y[5] + d[3],
                accel[0],
                accel[1],
                accel[2],
                dq.w,
                dq.i,
                dq.j,
                dq.k,
                domega[0],
                domega[1],
                domega[2],
            ])
        };
        let mut next = super::rigid_body::rk4_step(a, b, y, rhs).unwrap_or([f64::NAN; N_RIGID]);
        let norm = next[6..10].iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm > 0.0 && norm.is_finite() {
            for v in &mut next[6..10] {
                *v /= norm;
            }
        }
        next
    }

    /// The derivative of the whole vehicle state at `t` for a Model Exchange integrator:
    /// eq. 6's eight, the horizontal four and the rotor speeds (`dw/dt` of the lag toward
    /// `targets`; zero with generalised inputs or an ideal motor, whose speed is its target).
    #[allow(clippy::too_many_arguments)]
    pub fn vehicle_derivative(
        &self,
        t: f64,
        s: &VehicleState,
        drive: &Drive<'_>,
        d_ext: &[f64; 4],
        active: bool,
        faulty: bool,
    ) -> ([f64; N_STATES], [f64; N_HORIZONTAL], [f64; 4]) {
        let (u, omega_r, dw) = match drive {
            Drive::Generalized(u) => (*u, None, [0.0; 4]),
            Drive::Rotors {
                rotors,
                mixer,
                targets,
            } => {
                let ideal = rotors.motor.tau_up == 0.0 && rotors.motor.tau_down == 0.0;
                let w = if ideal { *targets } else { s.w };
                let (u, omega_r) = rotors.inputs(mixer, &w, faulty, self.airframe.l);
                let dw = if ideal {
                    [0.0; 4]
                } else {
                    std::array::from_fn(|i| rotors.motor.derivative(s.w[i], targets[i]))
                };
                (u, Some(omega_r), dw)
            }
        };
        let (profile, dm) = self.disturbance.both_on_side(t, active);
        let d: [f64; 4] = std::array::from_fn(|i| profile[i] + d_ext[i]);
        let mut c = self.airframe_at(t).coefficients();
        if let Some(omega_r) = omega_r {
            c.omega_r = omega_r;
        }
        let x = &s.x;
        let (cos_phi, cos_theta) = (x[0].cos(), x[2].cos());
        let dx = derivative_with_cosines(&c, x, &u, &d, &dm, cos_phi, cos_theta);
        let (sin_phi, sin_theta) = (x[0].sin(), x[2].sin());
        let (sin_psi, cos_psi) = (x[4].sin(), x[4].cos());
        let specific_thrust = u[3] * c.b[3];
        let ax = (cos_phi * sin_theta * cos_psi + sin_phi * sin_psi) * specific_thrust;
        let ay = (cos_phi * sin_theta * sin_psi - sin_phi * cos_psi) * specific_thrust;
        (dx, [s.horizontal[1], ax, s.horizontal[3], ay], dw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::quadrotor::{State, as_array};
    use crate::physics::rotors::{CommandKind, Layout};
    use crate::physics::{Airframe, DisturbanceProfile};

    fn quiet() -> Plant {
        crate::physics::plant::tests::quiet_plant()
    }

    /// eq. 6's states of [`Plant::advance_vehicle`] against [`Plant::advance`], bit for bit,
    /// over steps of varying length from `t0`, some not a multiple of `max_step`.
    fn assert_paper_bits(plant: &Plant, x0: [f64; N_STATES], u: [f64; 4], t0: f64, steps: usize) {
        let mut a = State::from_column_slice(&x0);
        let mut s = VehicleState {
            x: x0,
            horizontal: [0.5, 1.0, -0.3, -0.6],
            ..VehicleState::default()
        };
        let d_ext = [0.01, 0.0, -0.02, 0.03];
        let mut t = t0;
        for k in 0..steps {
            let h = [1e-3, 7.3e-4, 2.5e-3][k % 3];
            a = plant.advance(&a, t, h, &u, &d_ext);
            s = plant.advance_vehicle(&s, t, h, &Drive::Generalized(u), &d_ext);
            t += h;
        }
        let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(as_array(&a)), bits(&s.x));
    }

    #[test]
    fn the_paper_states_keep_the_bits_of_the_paper_integrator() {
        let plant = Plant {
            disturbance: DisturbanceProfile {
                onset: 0.0105,
                ..DisturbanceProfile::default()
            },
            ..Plant::default()
        };
        let x0 = [0.2, -0.1, 0.15, 0.3, -0.4, 0.2, 1.0, -0.5];
        assert_paper_bits(&plant, x0, [0.01, -0.02, 0.005, 1.9], 0.0, 40);
        // The paper's plant through its onset at 6 s, tilted and turning, with the
        // gyroscopic term: 60 steps from 5.98 s (the onset falls inside a sub-step).
        let (plant, s, u, _, _) = turning_flight();
        assert_paper_bits(&plant, s.x, u, 5.98, 60);
    }

    #[test]
    fn the_paper_states_keep_their_bits_over_the_papers_twenty_seconds() {
        // The default plant and examples/plant_steps.rs's workload: 20 000 steps of 1 ms
        // from rest with hover thrust held, through the onset (the mass varies, so the
        // plant tilts, turns and falls). Every step's eight states, bit for bit.
        let plant = Plant::default();
        let u = [0.0, 0.0, 0.0, plant.airframe.hover_thrust()];
        let drive = Drive::Generalized(u);
        let mut a = State::zeros();
        let mut s = VehicleState::default();
        for k in 0..20_000 {
            let t = k as f64 * 1e-3;
            a = plant.advance(&a, t, 1e-3, &u, &[0.0; 4]);
            s = plant.advance_vehicle(&s, t, 1e-3, &drive, &[0.0; 4]);
            let same = (0..N_STATES).all(|i| a[i].to_bits() == s.x[i].to_bits());
            assert!(same, "step {k}: {:?} vs {:?}", as_array(&a), s.x);
        }
        assert!(s.x[0].abs() > 0.1 && s.horizontal[0].abs() > 1.0, "{s:?}");
    }

    #[test]
    fn the_hermite_rule_is_exact_for_a_cubic_acceleration() {
        // a(t) = c0 + c1 s + c2 s^2 + c3 s^3 with s = t - t0: v and p in closed form.
        let c = [0.7, -2.3, 4.1, -9.5];
        let (p0, v0) = (1.25, -0.4);
        let accel = |s: f64| c[0] + s * (c[1] + s * (c[2] + s * c[3]));
        let rate = |s: f64| c[1] + s * (2.0 * c[2] + s * 3.0 * c[3]);
        let velocity =
            |s: f64| v0 + s * (c[0] + s * (c[1] / 2.0 + s * (c[2] / 3.0 + s * c[3] / 4.0)));
        let position = |s: f64| {
            p0 + s
                * (v0 + s * (c[0] / 2.0 + s * (c[1] / 6.0 + s * (c[2] / 12.0 + s * c[3] / 20.0))))
        };
        for h in [1e-4, 0.01, 0.3, 1.0] {
            let (p1, v1) = hermite_translation(p0, v0, h, accel(0.0), rate(0.0), accel(h), rate(h));
            assert!(
                (v1 - velocity(h)).abs() < 1e-15 * 8.0,
                "h {h}: v {v1} vs {}",
                velocity(h)
            );
            assert!(
                (p1 - position(h)).abs() < 1e-15 * 8.0,
                "h {h}: p {p1} vs {}",
                position(h)
            );
        }
        // A quartic is not integrated exactly: the rule is of order four, not higher.
        let (p1, v1) = hermite_translation(0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 4.0);
        assert!((v1 - 0.2).abs() > 1e-3 && (p1 - 1.0 / 30.0).abs() > 1e-4);
    }

    #[test]
    fn the_phases_by_series_follow_libm_over_a_sub_steps_chain() {
        // Ten sub-steps of one call, increments up to the limit: the series values stay
        // within a few ulps of libm's, cos(phi) and cos(theta) are libm's bits.
        let mut x = [0.0; N_STATES];
        let (start, rates) = ([0.3, -1.2, 2.9, 5.8], [9.8e-3, -7e-3, 9.5e-3, 1e-4]);
        // Clear of the limit (an increment of 0.31 - 0.3 already rounds above 1e-2).
        assert!(
            rates
                .iter()
                .all(|r: &f64| r.abs() < 0.99 * MAX_SERIES_INCREMENT)
        );
        for i in 0..3 {
            x[2 * i] = start[i];
        }
        let mut wave = start[3];
        let mut phases = EndPhases::of(&x, wave);
        let each = |p: &EndPhases| [p.phi, p.theta, p.psi, p.wave];
        for _ in 0..10 {
            for i in 0..3 {
                x[2 * i] += rates[i];
            }
            wave += rates[3];
            phases = phases.advanced_to(&x, wave);
            let exact = EndPhases::of(&x, wave);
            for (i, (p, e)) in each(&phases).iter().zip(each(&exact)).enumerate() {
                assert!((p.sin - e.sin).abs() < 2e-15, "sin {i}: {p:?} vs {e:?}");
                assert!((p.cos - e.cos).abs() < 2e-15, "cos {i}: {p:?} vs {e:?}");
            }
            assert_eq!(phases.phi.cos.to_bits(), x[0].cos().to_bits());
            assert_eq!(phases.theta.cos.to_bits(), x[2].cos().to_bits());
        }
        // One larger increment takes libm for all.
        x[4] += 2.0 * MAX_SERIES_INCREMENT;
        let far = phases.advanced_to(&x, wave);
        let exact = EndPhases::of(&x, wave);
        let bits = |p: &EndPhases| each(p).map(|q| (q.sin.to_bits(), q.cos.to_bits()));
        assert_eq!(bits(&far), bits(&exact));
    }

    /// A tilted, turning flight of the paper's plant (disturbance onset at 6 s, varying
    /// inertia and mass, gyroscopic term), started at `t0 = 5.75 s`: steps of 0.73 ms, so
    /// that the onset falls strictly inside a sub-step.
    fn turning_flight() -> (Plant, VehicleState, [f64; 4], f64, f64) {
        let plant = Plant {
            airframe: Airframe {
                omega_r: 40.0,
                ..Airframe::default()
            },
            ..Plant::default()
        };
        let s = VehicleState {
            x: [0.3, 0.5, -0.2, 0.8, 0.5, 2.0, 1.0, 0.0],
            horizontal: [0.5, 1.0, -0.3, -0.6],
            ..VehicleState::default()
        };
        (plant, s, [2e-3, -1e-3, 3e-3, 2.0], 5.75, 7.3e-4)
    }

    fn run_flight(
        plant: &Plant,
        s: &VehicleState,
        u: &[f64; 4],
        t0: f64,
        step: f64,
        steps: usize,
        advance: impl Fn(&Plant, &VehicleState, f64, f64, &Drive<'_>, &[f64; 4]) -> VehicleState,
    ) -> Vec<VehicleState> {
        let d_ext = [0.01, -0.02, 0.03, 0.0];
        let mut out = vec![*s];
        for k in 0..steps {
            let last = *out.last().unwrap();
            out.push(advance(
                plant,
                &last,
                t0 + k as f64 * step,
                step,
                &Drive::Generalized(*u),
                &d_ext,
            ));
        }
        out
    }

    /// The horizontal states of `a` minus those of `b`, largest magnitude.
    fn horizontal_error(a: &VehicleState, b: &VehicleState) -> f64 {
        (0..N_HORIZONTAL)
            .map(|i| (a.horizontal[i] - b.horizontal[i]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_horizontal_states_match_a_fine_coupled_rk4_through_the_onset() {
        // Reference: every state in one RK4 (the integration before the Hermite rule) at
        // 1 us, 100 times finer than the default. Extrapolating the coarse-step errors of
        // the next test by h^4, both schemes' truncation errors at the default 0.1 ms are
        // about 1e-16 here, so what remains is rounding: about eps * |v| = 4e-16 per sub-step
        // on the reference's 3.65e5 sub-steps, a random walk of about 3e-13 (6e-14 measured).
        // A mistake in the rule's rate terms would show as an h^2 error of about 1e-9.
        let (plant, s, u, t0, step) = turning_flight();
        let fine = Plant {
            max_step: 1e-6,
            ..plant
        };
        let hermite = run_flight(&plant, &s, &u, t0, step, 500, Plant::advance_vehicle);
        let reference = run_flight(&fine, &s, &u, t0, step, 500, Plant::advance_coupled);
        let worst = hermite
            .iter()
            .zip(&reference)
            .map(|(a, b)| horizontal_error(a, b))
            .fold(0.0, f64::max);
        assert!(worst < 1e-12, "largest difference {worst:e}");
        // The flight does tilt and turn: the horizontal speed and the yaw change by O(1).
        let (first, last) = (&hermite[0], &hermite[500]);
        assert!((last.horizontal[1] - first.horizontal[1]).abs() > 0.5);
        assert!((last.x[4] - first.x[4]).abs() > 0.5);
    }

    #[test]
    fn the_horizontal_states_converge_with_order_four() {
        // One call over 0.4 s through the onset, sub-steps of horizon/40 and horizon/80
        // against horizon/12800: the rule and eq. 6's RK4 nodes are both of order four.
        let (plant, s, u, t0, _) = turning_flight();
        let horizon = 0.4;
        let drive = Drive::Generalized(u);
        let d_ext = [0.01, -0.02, 0.03, 0.0];
        let reference = Plant {
            max_step: horizon / 12800.0,
            ..plant
        }
        .advance_coupled(&s, t0, horizon, &drive, &d_ext);
        let err = |n: f64| {
            let coarse = Plant {
                max_step: horizon / n,
                ..plant
            };
            horizontal_error(
                &coarse.advance_vehicle(&s, t0, horizon, &drive, &d_ext),
                &reference,
            )
        };
        let (coarse, fine) = (err(40.0), err(80.0));
        let ratio = coarse / fine;
        assert!(
            (13.0..19.0).contains(&ratio),
            "error ratio {ratio} ({coarse:e} / {fine:e})"
        );
    }

    #[test]
    fn a_constant_tilt_accelerates_horizontally_as_eq_1_says() {
        // theta held (no moments, no rates), thrust balancing gravity vertically:
        // x'' = sin(theta) * U4/m with cos(theta)*U4/m = g.
        let plant = quiet();
        let theta: f64 = 0.1;
        let thrust = plant.airframe.m * plant.airframe.g / theta.cos();
        let mut s = VehicleState::default();
        s.x[2] = theta;
        let drive = Drive::Generalized([0.0, 0.0, 0.0, thrust]);
        let mut t = 0.0;
        for _ in 0..1000 {
            s = plant.advance_vehicle(&s, t, 1e-3, &drive, &[0.0; 4]);
            t += 1e-3;
        }
        let ax = theta.sin() * thrust / plant.airframe.m;
        assert!((s.horizontal[0] - 0.5 * ax * t * t).abs() < 1e-9 * ax);
        assert!((s.horizontal[1] - ax * t).abs() < 1e-9 * ax);
        assert!(
            s.horizontal[2].abs() < 1e-12,
            "no y motion without roll or yaw"
        );
        assert!((s.x[6]).abs() < 1e-9, "altitude held");
    }

    /// The drive of rotor model `r` towards `targets`.
    fn rotor_drive<'a>(r: &'a RotorLevel, mixer: &'a Mixer, targets: [f64; 4]) -> Drive<'a> {
        Drive::Rotors {
            rotors: r,
            mixer,
            targets,
        }
    }

    /// `steps` steps of 1 ms from `t0` with `drive` held and no external disturbance.
    fn fly(
        plant: &Plant,
        drive: &Drive<'_>,
        mut s: VehicleState,
        t0: f64,
        steps: usize,
    ) -> VehicleState {
        for k in 0..steps {
            s = plant.advance_vehicle(&s, t0 + k as f64 * 1e-3, 1e-3, drive, &[0.0; 4]);
        }
        s
    }

    fn rotors(kind: CommandKind, tau: f64) -> RotorLevel {
        RotorLevel {
            command: CommandMap {
                kind,
                ..CommandMap::default()
            },
            motor: Motor {
                tau_up: tau,
                tau_down: 2.0 * tau,
            },
            ..RotorLevel::default()
        }
    }

    #[test]
    fn newton_euler_agrees_with_eq_6_for_a_single_axis_rotation() {
        // One axis at a time (no products of rates, no gyroscopic term), small inputs: the
        // body rate equals the Euler-angle rate and both models give the same roll.
        let plant = quiet();
        let x0 = [0.0, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let mut a = VehicleState {
            x: x0,
            attitude: VehicleState::attitude_from_euler(&x0),
            ..VehicleState::default()
        };
        let mut b = a;
        let drive = Drive::Generalized([1e-3, 0.0, 0.0, plant.airframe.m * plant.airframe.g]);
        for k in 0..500 {
            let t = k as f64 * 1e-3;
            a = plant.advance_vehicle(&a, t, 1e-3, &drive, &[0.0; 4]);
            b = plant.advance_newton_euler(&b, t, 1e-3, &drive, &[0.0; 4]);
        }
        for i in 0..N_STATES {
            assert!(
                (a.x[i] - b.x[i]).abs() < 1e-9,
                "state {i}: {} vs {}",
                a.x[i],
                b.x[i]
            );
        }
    }

    #[test]
    fn newton_euler_passes_through_ninety_degrees_of_pitch() {
        // A pitch rate of 2 rad/s for 1 s: through theta = pi/2, where eq. 6's Euler angles
        // are singular; the quaternion is not, and the body rate stays 2 rad/s.
        let plant = quiet();
        let x0 = [0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0];
        let mut s = VehicleState {
            x: x0,
            attitude: VehicleState::attitude_from_euler(&x0),
            ..VehicleState::default()
        };
        let drive = Drive::Generalized([0.0, 0.0, 0.0, 0.0]);
        for k in 0..1000 {
            s = plant.advance_newton_euler(&s, k as f64 * 1e-3, 1e-3, &drive, &[0.0; 4]);
        }
        let [q0, q1, q2, q3] = [s.attitude[0], s.attitude[1], s.attitude[2], s.attitude[3]];
        // A rotation by 2 rad about y: q = (cos 1, 0, sin 1, 0).
        assert!((q0 - 1f64.cos()).abs() < 1e-9 && q1.abs() < 1e-12);
        assert!((q2 - 1f64.sin()).abs() < 1e-9 && q3.abs() < 1e-12);
        assert!((s.attitude[5] - 2.0).abs() < 1e-12);
    }

    #[test]
    fn hover_thrust_per_rotor_holds_the_vehicle() {
        let plant = quiet();
        let r = rotors(CommandKind::Thrust, 0.0);
        let mixer = r.mixer().unwrap();
        let per_rotor = plant.airframe.m * plant.airframe.g / 4.0;
        let targets = r.targets(&[per_rotor; 4]);
        let drive = rotor_drive(&r, &mixer, targets);
        let mut s = VehicleState {
            w: targets,
            ..VehicleState::default()
        };
        s = fly(&plant, &drive, s, 0.0, 1000);
        assert!(s.x.iter().all(|v| v.abs() < 1e-9), "{:?}", s.x);
    }

    #[test]
    fn the_motor_lag_follows_its_exponential() {
        let plant = quiet();
        let tau = 0.02;
        let r = rotors(CommandKind::RotorSpeed, tau);
        let mixer = r.mixer().unwrap();
        let targets = [200.0; 4];
        let drive = rotor_drive(&r, &mixer, targets);
        let mut s = VehicleState {
            w: [100.0; 4],
            ..VehicleState::default()
        };
        let mut t = 0.0;
        for _ in 0..30 {
            s = plant.advance_vehicle(&s, t, 1e-3, &drive, &[0.0; 4]);
            t += 1e-3;
        }
        let expected = 200.0 - 100.0 * (-t / tau).exp();
        assert!((s.w[0] - expected).abs() < 1e-9, "{} vs {expected}", s.w[0]);
    }

    #[test]
    fn a_pure_yaw_moment_from_drag_turns_the_vehicle_about_z_only() {
        // Speeding up the CW pair and slowing the CCW pair at constant total thrust gives
        // a yaw moment; roll and pitch stay at zero, and so does the altitude.
        let plant = quiet();
        let r = rotors(CommandKind::RotorSpeed, 0.0);
        let mixer = r.mixer().unwrap();
        let hover = (plant.airframe.m * plant.airframe.g / 4.0 / r.coefficients.thrust).sqrt();
        let dw = 5.0;
        let (fast, slow) = (
            (hover * hover + 2.0 * hover * dw).sqrt(),
            (hover * hover - 2.0 * hover * dw).sqrt(),
        );
        // Rotors 1 and 3 are CCW, 2 and 4 CW (the default geometry).
        let targets = r.targets(&[slow, fast, slow, fast]);
        let drive = rotor_drive(&r, &mixer, targets);
        let mut s = VehicleState::default();
        s = fly(&plant, &drive, s, 0.0, 200);
        assert!(s.x[4] > 1e-3, "yaw {}", s.x[4]);
        for i in [0, 1, 2, 3] {
            assert!(s.x[i].abs() < 1e-12, "state {i} = {}", s.x[i]);
        }
        assert!(s.x[6].abs() < 1e-9, "altitude {}", s.x[6]);
    }

    #[test]
    fn a_rotor_fault_rolls_and_drops_the_vehicle_from_its_start() {
        let plant = quiet();
        let mut r = rotors(CommandKind::Thrust, 0.0);
        r.geometry.layout = Layout::Plus;
        r.fault = RotorFault {
            rotor: 2,
            fraction: 0.1,
            start: 0.05,
        };
        let mixer = r.mixer().unwrap();
        let per_rotor = plant.airframe.m * plant.airframe.g / 4.0;
        let targets = r.targets(&[per_rotor; 4]);
        let drive = rotor_drive(&r, &mixer, targets);
        let mut s = VehicleState {
            w: targets,
            ..VehicleState::default()
        };
        let mut t = 0.0;
        while t < 0.05 - 1e-12 {
            s = plant.advance_vehicle(&s, t, 1e-3, &drive, &[0.0; 4]);
            t += 1e-3;
        }
        assert!(s.x.iter().all(|v| v.abs() < 1e-12));
        for _ in 0..50 {
            s = plant.advance_vehicle(&s, t, 1e-3, &drive, &[0.0; 4]);
            t += 1e-3;
        }
        // Rotor 2 sits on the left arm (+y): losing its thrust rolls to the left (negative
        // roll about +x) and the vehicle sinks.
        assert!(s.x[0] < -1e-3, "roll {}", s.x[0]);
        assert!(s.x[6] < 0.0);
    }
}
