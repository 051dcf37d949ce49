//! The PID baseline of issue 9: a PX4-style cascade per channel, an outer loop on the
//! position-like state (roll, pitch, yaw angle; altitude) over an inner PID on its rate
//! (`dphi, dtheta, dpsi`; `dz`), with reference feed-forward and anti-windup through the
//! command that was actually applied. Plain Rust math, no FMI types.
//!
//! # What it needs and what it returns
//!
//! Per step the caller passes
//! - the **measured eq.-6 state** `[phi, dphi, theta, dtheta, psi, dpsi, z, dz]`, z up (the
//!   same convention as [`super::NdoSmc`]; convert NED measurements first);
//! - the **reference** of each channel as a [`ReferenceSample`]: value, rate and
//!   acceleration (rad, rad/s, rad/s2; m, m/s, m/s2);
//! - after reading the command, the **applied** inputs (what the actuator stage, e.g.
//!   [`crate::physics::Mixer::allocate_within`], could give) and the step `T`.
//!
//! It returns the paper's generalised inputs `U1..U4` ([`CascadeCommand::u`]): `U1..U3`
//! (N) such that the body moment is `l*U`, `U4` the collective thrust (N). This is the
//! plant's and [`super::NdoSmc`]'s input convention, so the same actuator stage serves both
//! (`Wrench::from_generalized(&u, l)`).
//!
//! # The law, channel `i` at sample `k`
//!
//! ```text
//! e      = ref - p                       (wrapped to (-pi, pi] for the three angles)
//! r_sp   = clamp(P_o*e + I_o + ref', +-max_rate)                  outer PI + feed-forward
//! e_r    = r_sp - r
//! y      = y_prev + beta*((r - r_prev)/T_prev - y_prev)            filtered derivative of
//!          beta = 1 - exp(-2 pi f_c T_prev)                       the *measured* rate
//! a      = P_i*e_r + I_i - D_i*y + ref''                          inner PID + feed-forward
//! U_1..3 = J*a / l                                                (J nominal Ixx, Iyy, Izz)
//! U_4    = clamp(m*(g + a_z) / max(cos(phi) cos(theta), 0.25), thrust_min, thrust_max)
//! ```
//!
//! The gains act on accelerations (rad/s2, m/s2), normalised by the nominal inertia and mass
//! as PX4's are by the airframe: the same numbers suit any airframe with similar actuator
//! dynamics. The reference acceleration times the inertia (mass) is the feed-forward that
//! makes a reference trajectory need no error to be followed.
//!
//! The outer integral `I_o` is not part of PX4's angle loop (a P loop there). It is here,
//! with the PX4 structure as the special case `outer_i = 0`
//! ([`CascadeConfig::proportional_outer_loops`]), because the paper's mismatched
//! disturbance enters the *kinematic* rows (`phi' = dphi + d1`) and eq. 6's measured rate is
//! the rate state `dphi`, not `phi'`. Then a P outer loop holds a steady error of exactly
//! `d/P_o` (the rate loop must hold `dphi = -d`, which only an angle error can ask for); an
//! integral on the angle error removes it. Without it the baseline would lose by
//! construction, not by tuning.
//!
//! # Discrete time and anti-windup
//!
//! [`CascadePid::output`] is a pure function of the state, the measurement and the
//! reference (`&self`): reading the command twice gives the same value and changes nothing.
//! [`CascadePid::advance`] commits the sample: it evaluates the same law, then moves the
//! integrators by forward Euler over the step that follows (`I += k_I*e*T`, so the command at
//! `k` uses the integral up to `k - 1`, as PX4 does) and stores the rate and its filtered
//! derivative for the next difference.
//!
//! Anti-windup is PX4's conditional integration, driven by the applied command: an
//! integrator does not move in a direction that would push a saturated channel further
//! into its limit. A channel is saturated when the applied input differs from what the law
//! asked for (the law's own thrust clamp included). The inner integrator then freezes if
//! its error has the sign of the missing input; the outer integrator freezes if the rate
//! set-point is clamped at `max_rate` in the direction of its error, or if its inner
//! channel is saturated in that direction. Both are also clamped to their limits.
//!
//! # Tuning
//!
//! The defaults ([`CascadeConfig::default`]) are one set of gains for the paper's airframe
//! that keeps the whole envelope of issue 9 stable with margin: steps `T` = 1, 2, 5, 10 ms;
//! `n` = 0..3 samples of delay (extra sensor latency 0..2, plus one for the Jacobi order);
//! plant mass x0.5..x2 and inertia x0.5..x3 of the nominal values; rotors with
//! thrust-to-weight 2.5 and motor lag 20 ms up / 40 ms down. How they were found
//! (docs/CONTROLLER.md, "PID baseline", has the measured figures):
//!
//! 1. **The envelope as linear sampled loops.** Per channel the normalised plant is
//!    `p'' = g*a_m`, `a_m` the commanded acceleration through the motor lag
//!    `tau_m` (20 or 40 ms), held over `T`, measured `n` samples late. The plant gain is
//!    `g = J_nominal/J` in `[1/3, 2]` (attitude) or `m_nominal/m` in `[1/2, 2]` (altitude,
//!    about hover). The test rig closes this loop with [`CascadePid`] itself.
//! 2. **Constraints**, at every `(T, n, tau_m)`: stable for every `g` from the grid's
//!    smallest divided by 1.5 to its largest times 1.5 (a gain margin of 3.5 dB on both
//!    sides of a gain range of 6:1), and every pole damped by at least 0.15 at the grid's
//!    gains.
//! 3. **Objective**: the smallest worst-case error per unit of the paper's 0.4 rad/s
//!    mismatched disturbance. Below the inner bandwidth the error is
//!    `e/d = -1/(s + P_o + I_o/s)`, nearly independent of the plant, so the steady error is
//!    set by the outer gains and they go as high as the slowest corner allows.
//! 4. **Search**: coordinate search in log space from 100 random starts, then rounded. The
//!    inner integral is held (1 attitude, 2 altitude): the objective does not value it, but
//!    the altitude's velocity integral must supply up to `g` when the mass is twice the
//!    nominal one, and a large one costs phase where the loop is slowest.
//!
//! What came out, read as the classic rules:
//! - `D_i/P_i = 29 ms` (attitude), `33 ms` (altitude): the PD zero sits between the motor
//!   poles (25 and 50 rad/s). The derivative is acceleration feedback: the inner bandwidth
//!   is about `g*P_i/(1 + g*D_i)` (attitude 3.3, 8.3, 13.4 rad/s at `g` = 1/3, 1, 2), so it
//!   varies 4:1 where the plant gain varies 6:1.
//! - The upper margin binds at `T = 10 ms`, `n = 3`, `tau_m = 20 ms` and `g = 3`: a
//!   bandwidth of about 17 rad/s against 35 ms of delay (34 degrees of phase).
//! - The lower margin and the damping bind at `T = 10 ms`, `n = 3`, `tau_m = 40 ms`,
//!   `g = 1/3` (inertia x3): there the outer loop (`P_o = 5`) is faster than the inner one,
//!   and steps ring. That is the price of the outer gains the steady error asks for.
//! - Outer zero `I_o/P_o = 1 rad/s` (attitude), 0.64 rad/s (altitude), 2.5 and 1.6 times the
//!   disturbance frequency: the error under the paper's disturbance is
//!   `A/|P_o + j(w - I_o/w)|` = `A/13.1` (attitude) and `A/12.9` (altitude), which is what
//!   the closed loop measures.
//! - Derivative filter 35 Hz (attitude), 30 Hz (altitude): the search's optimum is flat
//!   there; at 10 ms the filter hardly acts (the sampled difference already smooths).
//! - Limits: rate set-points 3.5 rad/s (roll, pitch), 2 rad/s (yaw), 2 m/s (climb), so large
//!   steps slew instead of winding up the outer integrals; thrust within `[0.1, 2.25]*m*g`,
//!   which leaves a tenth of the envelope's rotor range for the tilt moments when the
//!   allocator serves thrust first. Set `thrust_max` from the actuator stage's limits.

use super::ControlError;
use super::reference::ReferenceSample;
use super::serial::{Reader, Writer};
use crate::physics::quadrotor::as_array;
use crate::physics::{Airframe, N_CHANNELS, State, position_index, rate_index};

/// Format version written first by [`CascadePid::save`].
const SERIAL_VERSION: f64 = 1.0;

/// Number of `f64`s [`CascadePid::save`] appends (fixed for a format version): the version,
/// the configuration (`9*4 + 2 + 8`) and the state (`4*4 + 1`).
pub const CASCADE_SERIALIZED_LEN: usize = 64;

/// The smallest `cos(phi)*cos(theta)` the tilt compensation divides by: beyond about 75
/// degrees of tilt the thrust would grow without bound (and change sign upside down), so it
/// stops growing there; the thrust limit applies after it.
pub const MIN_TILT_COMPENSATION: f64 = 0.25;

/// Relative difference between the law's input and the applied one above which a channel
/// counts as saturated (the allocator's round trip through rotor thrusts changes the last
/// bits of an input it did not limit).
const SATURATION_TOLERANCE: f64 = 1e-9;

/// The gains and limits of [`CascadePid`]; per-channel arrays are ordered roll, pitch, yaw,
/// altitude. Outer loop: angle or altitude to rate; inner loop: rate to acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CascadeConfig {
    /// Outer proportional gains: rate set-point per error (1/s).
    pub outer_p: [f64; 4],
    /// Outer integral gains (1/s2); 0 gives PX4's P outer loop.
    pub outer_i: [f64; 4],
    /// Largest rate set-point magnitude: roll, pitch, yaw rate (rad/s), climb and descent
    /// rate (m/s).
    pub max_rate: [f64; 4],
    /// Largest outer integral magnitude (rad/s, m/s).
    pub outer_integral_limit: [f64; 4],
    /// Inner proportional gains: acceleration per rate error (1/s).
    pub inner_p: [f64; 4],
    /// Inner integral gains (1/s2).
    pub inner_i: [f64; 4],
    /// Inner derivative gains on the measured rate (dimensionless: acceleration per
    /// acceleration); 0 disables.
    pub inner_d: [f64; 4],
    /// Cut-off of the first-order low pass on the measured rate's derivative (Hz).
    pub derivative_cutoff: [f64; 4],
    /// Largest inner integral magnitude (rad/s2, m/s2).
    pub inner_integral_limit: [f64; 4],
    /// Smallest collective thrust the law asks for (N).
    pub thrust_min: f64,
    /// Largest collective thrust the law asks for (N).
    pub thrust_max: f64,
    /// The controller's nominal airframe: `m`, `g`, `Ixx, Iyy, Izz` and `l` are used.
    pub airframe: Airframe,
}

impl Default for CascadeConfig {
    /// The robust tuning for the paper's airframe over issue 9's envelope (module
    /// documentation, "Tuning"; measured figures in docs/CONTROLLER.md).
    fn default() -> Self {
        let airframe = Airframe::default();
        let weight = airframe.hover_thrust();
        Self {
            outer_p: [5.0, 5.0, 5.0, 7.0],
            outer_i: [5.0, 5.0, 5.0, 4.5],
            max_rate: [3.5, 3.5, 2.0, 2.0],
            outer_integral_limit: [3.0, 3.0, 3.0, 2.5],
            inner_p: [11.0, 11.0, 11.0, 10.5],
            inner_i: [1.0, 1.0, 1.0, 2.0],
            inner_d: [0.32, 0.32, 0.32, 0.35],
            derivative_cutoff: [35.0, 35.0, 35.0, 30.0],
            inner_integral_limit: [50.0, 50.0, 50.0, 15.0],
            thrust_min: 0.1 * weight,
            thrust_max: 2.25 * weight,
            airframe,
        }
    }
}

impl CascadeConfig {
    /// The defaults with the outer integrals off: PX4's structure (P on angle and altitude).
    /// Its steady error under a constant mismatched disturbance `d` is `d/outer_p`.
    pub fn proportional_outer_loops() -> Self {
        Self {
            outer_i: [0.0; 4],
            ..Self::default()
        }
    }

    /// Checks that every value is finite, the proportional gains, rate limits, cut-offs and
    /// integral limits positive, the other gains non-negative, `0 <= thrust_min <
    /// thrust_max` and the airframe physical.
    pub fn validate(&self) -> Result<(), ControlError> {
        let positive = |v: &[f64; 4]| v.iter().all(|x| x.is_finite() && *x > 0.0);
        let non_negative = |v: &[f64; 4]| v.iter().all(|x| x.is_finite() && *x >= 0.0);
        let checks = [
            (positive(&self.outer_p), "outer_p (finite, > 0)"),
            (non_negative(&self.outer_i), "outer_i (finite, >= 0)"),
            (positive(&self.max_rate), "max_rate (finite, > 0)"),
            (
                positive(&self.outer_integral_limit),
                "outer_integral_limit (finite, > 0)",
            ),
            (positive(&self.inner_p), "inner_p (finite, > 0)"),
            (non_negative(&self.inner_i), "inner_i (finite, >= 0)"),
            (non_negative(&self.inner_d), "inner_d (finite, >= 0)"),
            (
                positive(&self.derivative_cutoff),
                "derivative_cutoff (finite, > 0)",
            ),
            (
                positive(&self.inner_integral_limit),
                "inner_integral_limit (finite, > 0)",
            ),
            (
                self.thrust_min.is_finite() && self.thrust_min >= 0.0,
                "thrust_min (finite, >= 0)",
            ),
            (
                self.thrust_max.is_finite() && self.thrust_max > self.thrust_min,
                "thrust_max (finite, > thrust_min)",
            ),
            (
                self.airframe.is_physical(),
                "airframe (finite; m, Ixx, Iyy, Izz, l > 0)",
            ),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            Some((_, name)) => Err(ControlError::InvalidConfig(name)),
            None => Ok(()),
        }
    }

    /// The nominal input per unit of commanded acceleration of the three attitude channels:
    /// `J/l` (N per rad/s2).
    fn input_per_acceleration(&self) -> [f64; 3] {
        let a = &self.airframe;
        [a.ixx / a.l, a.iyy / a.l, a.izz / a.l]
    }
}

/// What [`CascadePid::output`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CascadeCommand {
    /// `U1..U3` (N; the body moment is `l*U`) and the collective thrust `U4` (N).
    pub u: [f64; 4],
    /// Rate set-points after the limit: `dphi, dtheta, dpsi` (rad/s), `dz` (m/s).
    pub rate_setpoint: [f64; 4],
    /// Commanded accelerations (rad/s2, m/s2), feed-forward included.
    pub acceleration: [f64; 4],
    /// Outer-loop errors `ref - p` (angles wrapped) (rad, m).
    pub error: [f64; 4],
}

/// The law evaluated at one sample, with what [`CascadePid::advance`] needs to commit it.
struct Evaluation {
    command: CascadeCommand,
    /// The rate set-point before its limit.
    raw_rate_setpoint: [f64; 4],
    /// The inputs before the law's thrust clamp.
    raw_u: [f64; 4],
    /// The filtered derivative of the measured rate at this sample.
    rate_derivative: [f64; 4],
    /// The measured rates.
    rate: [f64; 4],
}

/// The cascaded PID controller (see the module documentation).
///
/// It is `Clone` and serializes to a flat `f64` buffer with [`Self::save`] /
/// [`Self::load`], as [`super::NdoSmc`] does.
#[derive(Clone, Debug, PartialEq)]
pub struct CascadePid {
    config: CascadeConfig,
    /// Outer integrals (rad/s, m/s).
    outer_integral: [f64; 4],
    /// Inner integrals (rad/s2, m/s2).
    inner_integral: [f64; 4],
    /// The measured rates of the last committed sample.
    previous_rate: [f64; 4],
    /// The filtered rate derivative of the last committed sample.
    rate_derivative: [f64; 4],
    /// The step that followed the last committed sample (s); 0 before the first step, when
    /// there is no difference to take.
    previous_step: f64,
}

impl CascadePid {
    /// A controller with `config` (validated), at rest: integrals and derivative zero. Call
    /// [`Self::reset`] with the first measurement before use.
    pub fn new(config: CascadeConfig) -> Result<Self, ControlError> {
        config.validate()?;
        Ok(Self {
            config,
            outer_integral: [0.0; 4],
            inner_integral: [0.0; 4],
            previous_rate: [0.0; 4],
            rate_derivative: [0.0; 4],
            previous_step: 0.0,
        })
    }

    /// Starts from `measured`: integrals and derivative filter at zero, and no previous
    /// sample to difference (the first derivative is zero, not a jump from rest).
    pub fn reset(&mut self, measured: &State) -> Result<(), ControlError> {
        if !measured.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("measurement"));
        }
        let x = as_array(measured);
        self.outer_integral = [0.0; 4];
        self.inner_integral = [0.0; 4];
        self.previous_rate = std::array::from_fn(|i| x[rate_index(i)]);
        self.rate_derivative = [0.0; 4];
        self.previous_step = 0.0;
        Ok(())
    }

    /// The command for `measured` and `reference` at the current sample. Free of side
    /// effects: it reads the state only.
    pub fn output(
        &self,
        measured: &State,
        reference: &ReferenceSample,
    ) -> Result<CascadeCommand, ControlError> {
        self.evaluate(measured, reference).map(|e| e.command)
    }

    /// Commits the sample and steps over `step` (s): evaluates the law for `measured` and
    /// `reference` (the values [`Self::output`] was given), then updates the integrators
    /// with `applied`, the inputs `U1..U4` actually applied over the step (the command
    /// itself when nothing limited it). On error the state is unchanged.
    pub fn advance(
        &mut self,
        measured: &State,
        reference: &ReferenceSample,
        applied: &[f64; 4],
        step: f64,
    ) -> Result<(), ControlError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(ControlError::InvalidStep(step));
        }
        if !applied.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("applied input"));
        }
        let eval = self.evaluate(measured, reference)?;
        let c = &self.config;
        let command = &eval.command;
        let scale = self.config.airframe.hover_thrust();
        for (i, &given) in applied.iter().enumerate().take(N_CHANNELS) {
            // Positive: the law asked for more than was applied (saturated high).
            let missing = eval.raw_u[i] - given;
            let tolerance = SATURATION_TOLERANCE * (eval.raw_u[i].abs() + given.abs() + scale);
            let saturation = if missing > tolerance {
                1.0
            } else if missing < -tolerance {
                -1.0
            } else {
                0.0
            };
            // Every term of the cascade raises the input with its error (J/l and
            // m/cos > 0), so an error of the sign of the saturation asks for more of what
            // is missing.
            let inner_error = command.rate_setpoint[i] - eval.rate[i];
            if saturation * inner_error <= 0.0 {
                let limit = c.inner_integral_limit[i];
                self.inner_integral[i] = (self.inner_integral[i]
                    + c.inner_i[i] * inner_error * step)
                    .clamp(-limit, limit);
            }
            let outer_error = command.error[i];
            let clamped = eval.raw_rate_setpoint[i] - command.rate_setpoint[i];
            if saturation * outer_error <= 0.0 && clamped * outer_error <= 0.0 {
                let limit = c.outer_integral_limit[i];
                self.outer_integral[i] = (self.outer_integral[i]
                    + c.outer_i[i] * outer_error * step)
                    .clamp(-limit, limit);
            }
        }
        self.previous_rate = eval.rate;
        self.rate_derivative = eval.rate_derivative;
        self.previous_step = step;
        Ok(())
    }

    /// The configuration.
    pub fn config(&self) -> &CascadeConfig {
        &self.config
    }

    /// The outer integrals (rad/s, m/s).
    pub fn outer_integral(&self) -> [f64; 4] {
        self.outer_integral
    }

    /// The inner integrals (rad/s2, m/s2).
    pub fn inner_integral(&self) -> [f64; 4] {
        self.inner_integral
    }

    fn evaluate(
        &self,
        measured: &State,
        reference: &ReferenceSample,
    ) -> Result<Evaluation, ControlError> {
        if !measured.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("measurement"));
        }
        if !reference.is_finite() {
            return Err(ControlError::NonFinite("reference"));
        }
        let c = &self.config;
        let x = as_array(measured);
        let rate: [f64; 4] = std::array::from_fn(|i| x[rate_index(i)]);
        let error: [f64; 4] = std::array::from_fn(|i| {
            let e = reference.value[i] - x[position_index(i)];
            if i < 3 { wrap_angle(e) } else { e }
        });
        let raw_rate_setpoint: [f64; 4] = std::array::from_fn(|i| {
            c.outer_p[i] * error[i] + self.outer_integral[i] + reference.rate[i]
        });
        let rate_setpoint: [f64; 4] =
            std::array::from_fn(|i| raw_rate_setpoint[i].clamp(-c.max_rate[i], c.max_rate[i]));
        let rate_derivative: [f64; 4] = std::array::from_fn(|i| {
            if self.previous_step > 0.0 {
                let h = self.previous_step;
                let raw = (rate[i] - self.previous_rate[i]) / h;
                // The exact step response of the first-order low pass over h.
                let beta = -(-std::f64::consts::TAU * c.derivative_cutoff[i] * h).exp_m1();
                self.rate_derivative[i] + beta * (raw - self.rate_derivative[i])
            } else {
                self.rate_derivative[i]
            }
        });
        let acceleration: [f64; 4] = std::array::from_fn(|i| {
            c.inner_p[i] * (rate_setpoint[i] - rate[i]) + self.inner_integral[i]
                - c.inner_d[i] * rate_derivative[i]
                + reference.accel[i]
        });
        let per_acceleration = c.input_per_acceleration();
        let a = &c.airframe;
        let projection = (x[0].cos() * x[2].cos()).max(MIN_TILT_COMPENSATION);
        let raw_u = [
            per_acceleration[0] * acceleration[0],
            per_acceleration[1] * acceleration[1],
            per_acceleration[2] * acceleration[2],
            a.m * (a.g + acceleration[3]) / projection,
        ];
        let mut u = raw_u;
        u[3] = raw_u[3].clamp(c.thrust_min, c.thrust_max);
        if !(u.iter().chain(&raw_u).all(|v| v.is_finite())
            && rate_derivative.iter().all(|v| v.is_finite()))
        {
            return Err(ControlError::NonFinite("control output"));
        }
        Ok(Evaluation {
            command: CascadeCommand {
                u,
                rate_setpoint,
                acceleration,
                error,
            },
            raw_rate_setpoint,
            raw_u,
            rate_derivative,
            rate,
        })
    }

    /// Appends the controller (configuration and state) to `out` as
    /// [`CASCADE_SERIALIZED_LEN`] `f64`s; [`Self::load`] reads it back bit for bit.
    pub fn save(&self, out: &mut Vec<f64>) {
        let mut w = Writer(out);
        w.value(SERIAL_VERSION);
        let c = &self.config;
        for part in [
            &c.outer_p,
            &c.outer_i,
            &c.max_rate,
            &c.outer_integral_limit,
            &c.inner_p,
            &c.inner_i,
            &c.inner_d,
            &c.derivative_cutoff,
            &c.inner_integral_limit,
        ] {
            w.values(part);
        }
        w.value(c.thrust_min);
        w.value(c.thrust_max);
        let a = &c.airframe;
        w.values(&[a.m, a.g, a.jr, a.ixx, a.iyy, a.izz, a.l, a.omega_r]);
        for part in [
            &self.outer_integral,
            &self.inner_integral,
            &self.previous_rate,
            &self.rate_derivative,
        ] {
            w.values(part);
        }
        w.value(self.previous_step);
    }

    /// Rebuilds a controller from the whole of `data` as written by [`Self::save`]; a wrong
    /// version or length, an invalid configuration or a non-finite state is refused.
    pub fn load(data: &[f64]) -> Result<Self, ControlError> {
        if data.len() != CASCADE_SERIALIZED_LEN {
            return Err(ControlError::CorruptState("length"));
        }
        let mut r = Reader::new(data);
        if r.value()? != SERIAL_VERSION {
            return Err(ControlError::CorruptState("unknown version"));
        }
        let (outer_p, outer_i, max_rate) = (r.array()?, r.array()?, r.array()?);
        let (outer_integral_limit, inner_p, inner_i) = (r.array()?, r.array()?, r.array()?);
        let (inner_d, derivative_cutoff, inner_integral_limit) =
            (r.array()?, r.array()?, r.array()?);
        let (thrust_min, thrust_max) = (r.value()?, r.value()?);
        let [m, g, jr, ixx, iyy, izz, l, omega_r] = r.array()?;
        let config = CascadeConfig {
            outer_p,
            outer_i,
            max_rate,
            outer_integral_limit,
            inner_p,
            inner_i,
            inner_d,
            derivative_cutoff,
            inner_integral_limit,
            thrust_min,
            thrust_max,
            airframe: Airframe {
                m,
                g,
                jr,
                ixx,
                iyy,
                izz,
                l,
                omega_r,
            },
        };
        let mut controller =
            Self::new(config).map_err(|_| ControlError::CorruptState("configuration"))?;
        controller.outer_integral = r.array()?;
        controller.inner_integral = r.array()?;
        controller.previous_rate = r.array()?;
        controller.rate_derivative = r.array()?;
        controller.previous_step = r.value()?;
        let state_ok = controller
            .outer_integral
            .iter()
            .chain(&controller.inner_integral)
            .chain(&controller.previous_rate)
            .chain(&controller.rate_derivative)
            .all(|v| v.is_finite())
            && controller.previous_step.is_finite()
            && controller.previous_step >= 0.0;
        if !state_ok {
            return Err(ControlError::CorruptState("non-finite state"));
        }
        Ok(controller)
    }
}

/// `angle` wrapped to `(-pi, pi]`.
pub fn wrap_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // k = ceil((angle - pi)/2pi) is the number of turns that puts angle - 2 pi k in
    // (-pi, pi]; pi itself stays pi and -pi becomes pi.
    let wrapped = angle - TAU * ((angle - PI) / TAU).ceil();
    // Rounding of the product can land a hair outside the interval.
    if wrapped <= -PI {
        wrapped + TAU
    } else if wrapped > PI {
        wrapped - TAU
    } else {
        wrapped
    }
}

#[cfg(test)]
mod envelope_tests;
#[cfg(test)]
mod rig;
#[cfg(test)]
mod tests;
