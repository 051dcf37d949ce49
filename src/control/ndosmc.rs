//! The complete controller: nominal model + nominal SMC, disturbance observer and the
//! gain-scheduled actual-system SMC (MODEL.md "Controller"), with the sampling semantics of
//! a co-simulation slave.
//!
//! # Sampling semantics
//!
//! The controller sees the plant only at communication points; the master holds its output
//! over each step. [`NdoSmc::set_measurement`] only stores a sample. The sample is
//! *consumed* by [`NdoSmc::observe`] (which [`NdoSmc::advance`] calls first), and only if it
//! differs bitwise from the last consumed sample, so a master re-setting the same values
//! does not make a new sample. A consumed sample is stamped with the controller time at
//! consumption.
//!
//! [`NdoSmc::control`] computes the law at the current time from the latest consumed
//! sample and changes nothing: reading an output any number of times, or not at all, gives
//! the same loop. What is applied over a step is told to [`NdoSmc::advance`], which keeps a
//! short history of it. A sample older than the current time (by the last step, plus the
//! known `measurement_delay`) is predicted forward over its age with that history: each
//! channel is a double integrator over an interval, driven by the nominal drift, the command
//! applied over the interval and, in the kinematic row, `d_hat`. The prediction uses only
//! commands that were applied (bounded by the actuator stage) and never a residual fed back
//! from the law, so it cannot close a loop of its own; a sample the history does not cover,
//! or one that no new sample followed for more than a step, is used as it is.
//!
//! With [`OutputTiming::Predicted`] (the default) the FMU takes in the measurement only in
//! `fmi2DoStep`, so its output at `t_k+1` comes from the sample of `t_k` predicted over the
//! step: the same in every master order. With [`OutputTiming::Feedthrough`] the output
//! reads the latest measurement directly (see [`NdoSmc::output`]).

use super::ControlError;
use super::cascade::{CascadeConfig, CascadePid};
use super::latency::{IntervalValues, LATENCY_CANDIDATES, LatencyIdentifier};
use super::modes::{Mode, OutputTiming, SwitchingLaw};
use super::nominal::NominalModel;
use super::observer::{
    DisturbanceObserver, NOISE_COUNT_MAX, NoiseTrack, ObserverPoint, noise_limited_gain,
};
use super::reference::{Reference, ReferenceSample};
use super::serial::{Reader, Writer};
use super::shaper::{Shaper, ShaperLimits};
use super::smc::{
    GainSchedule, TrackingGains, UNKNOWN_GAIN_MARGIN, UncertaintyBounds, braking_surface,
    checked_input_gain, loop_bandwidth, reaching_term,
};
use crate::fmi::spec::FmiEnumeration;
use crate::physics::quadrotor::{as_array, from_array};
use crate::physics::{Airframe, N_CHANNELS, State, position_index, rate_index};

/// What [`NdoSmc::actual_system_law`] computes.
struct LawOutput {
    u: [f64; 4],
    delta: [f64; 4],
    gain: [f64; 4],
}

/// What the actual-system law drives the plant towards.
#[derive(Clone, Copy)]
enum Target<'a> {
    /// The nominal model, with its control `u_n`.
    Nominal(&'a [f64; 4]),
    /// The reference itself (traditional SMC).
    Reference(&'a ReferenceSample),
}

/// The largest matched estimate and `d_hat'` (rad/s2; m/s2): a hundred g, so they bind only
/// on implausible samples (noise bursts, a wrong wiring), and the law stays bounded.
pub const RESIDUAL_LIMIT: f64 = 1e3;

/// The smallest collective thrust, relative to the nominal hover thrust, by which the
/// attitude channels' matched estimate is scaled (see [`NdoSmc::matched_at`]): below it the
/// estimate is held as an additive disturbance rather than divided by a vanishing thrust.
pub const MATCHED_THRUST_SCALE_MIN: f64 = 0.1;

/// The largest collective thrust, relative to the nominal hover thrust, by which the
/// attitude's matched estimate is scaled: no rotorcraft has a thrust-to-weight ratio above
/// it, and with generalised outputs (no rotor limit) an implausible command must not scale
/// the cancellation without bound (it did: U of 1e6 N on open-loop noise).
pub const MATCHED_THRUST_SCALE_MAX: f64 = 5.0;

/// How far (relative to the hover thrust) the thrust the attitude's matched estimate is
/// taken at may run ahead of the thrust applied over the last step.
pub const MATCHED_THRUST_BAND: f64 = 0.02;

/// The altitude channel's index in the per-channel arrays.
const ALTITUDE: usize = 3;

/// The range the identified input-gain ratios are used within ([`NdoSmc::input_gain_estimate`]):
/// a quarter to four times the nominal airframe's (the envelope spans a third to twice).
pub const INPUT_GAIN_RATIO_RANGE: (f64, f64) = (0.25, 4.0);

/// How many times faster than `d_hat'` its limiting rate is filtered
/// ([`NdoSmc::d_hat_lead_rate`]); 4 kept the ideal point's yaw recovery at 0.090 s (bar 0.1),
/// 16 brings it back to 0.037 s.
pub const D_HAT_FAST_RATE_FACTOR: f64 = 16.0;

/// The limiting rate's filter gain times the sample interval, at most (unless the slow
/// filter's own gain is higher): the filter averages at least 4 samples of sensor noise. As
/// fast as 16x at 10 ms the noisy yaw's RMS rose from 3.0e-3 to 3.5e-3 (seed 1); within 0.4
/// 3.2e-3 (3.5e-3 over three seeds); within 0.25 3.0e-3, with the ideal point's yaw recovery
/// at 0.079 s.
pub const D_HAT_FAST_RATE_SPAN: f64 = 0.25;

/// The longest lag (s) of the altitude's `d_hat` that sensor noise may add and the law
/// leads ([`NdoSmc::observer_noise_lag`]): the envelope's height noise needs 0.2 s. A tiny
/// `noise_rate_limit` leaves the observer almost still, and leading it by `1/h_eff` would
/// extrapolate its noise over seconds; over a quarter second a wave as fast as 1 rad/s is
/// led within 3 % of its amplitude.
pub const NOISE_LAG_MAX: f64 = 0.25;

/// The share of the rotors' total thrust the tilt governor lets the vehicle hover with at
/// its tilt ([`NdoSmc::tilt_cosine_min`]): a fifth is left for control. With a tenth the
/// 2x-heavy vehicle (thrust to weight 1.25) flew the paper's pitch at 27 degrees, and after
/// the onset its rotors sat at the top for 1.6 s while it sank 0.37 m (5 ms, 1 sample of
/// latency); with a fifth it flies level and sinks 0.06 m. A vehicle with a thrust to weight
/// of 2.5 (the envelope's nominal one) still flies the paper's 1 rad of pitch.
pub const TILT_THRUST_SHARE: f64 = 0.8;

/// The time constant (s) over which the tilt governor's mass decays from a peak of the
/// mass estimate ([`NdoSmc::governor_mass_after`]): longer than the paper's mass wave
/// (period 6.3 s), so the governed tilt stays put over it.
pub const GOVERNOR_MASS_HOLD: f64 = 10.0;

/// The share of the rotors' thrust a climb may be planned with (the reference shaper's climb
/// limit and the heaviest vehicle it plans for, `NdoSmc::climb_mass`), and the altitude's
/// upward braking authority ([`NdoSmc::braking_authority`]): the allocation keeps roll and
/// pitch whole by moving the collective thrust, so the climb needs no more in reserve than
/// the height's own feedback.
pub const CLIMB_THRUST_SHARE: f64 = 0.95;

/// The share of the thrust margin ([`CLIMB_THRUST_SHARE`] of the thrust less the weight) the
/// shaped climb's acceleration takes; the rest is the height's feedback's.
pub const CLIMB_MARGIN_SHARE: f64 = 0.9;

/// How far (m) the vehicle may fall behind the nominal model before the height's shaped
/// reference slows to [`REFERENCE_RATE_FLOOR`] of its rate limit (linearly from no lag on;
/// `NdoSmc::altitude_follow_factor`); well above the tracking lag of a vehicle that keeps up
/// (a few centimetres at a 10 ms step with two samples of latency).
pub const REFERENCE_LAG_BAND: f64 = 0.25;

/// The least share of its rate limit the height's reference keeps while the vehicle is
/// behind, so that it never stops dead.
pub const REFERENCE_RATE_FLOOR: f64 = 0.05;

/// The loop-gain margin of the bandwidth rule ([`loop_bandwidth`]) for roll, pitch and yaw
/// once the plant identification has named the latency and the law divides by the
/// identified input gains: what is left is the gains' error (within -3.5..+2.6 % without
/// sensor noise over the envelope) and the motors' saturation.
pub const IDENTIFIED_GAIN_MARGIN: f64 = 1.25;

/// The samples of latency the bandwidth rule allows for beyond the named one, once named
/// (at most the configured `latency_margin`): the prediction covers the named latency, and
/// half a sample is left for a latency that is not a whole number of samples.
pub const IDENTIFIED_LATENCY_MARGIN: f64 = 0.5;

/// The share of its configured gain that sensor noise may leave the observer with while a
/// channel's loop is still the identified plant's in full; with less it moves back towards
/// the default rule in proportion ([`NdoSmc::identified_weights`]). Measured on the noisy
/// sub-grid (5 and 10 ms, both master orders, mass 0.5-1, seed 1; the envelope's noise leaves
/// the attitude's observer 0.05 of its gain): the 10 ms yaw RMS 2.66e-3 / 1.95e-3 / 1.47e-3 rad
/// with a share of 1 / 0.25 / 0.125, the steps at a rotor limit 0.24 / 0.34 / 1.03 % at 5 ms.
pub const IDENTIFIED_NOISE_SHARE: f64 = 0.25;

/// Relative tolerance when a requested time is matched with the controller's time.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The share of the rotors' acceleration authority the actual-system surface plans its
/// braking with ([`NdoSmc::braking_authority`], [`super::smc::braking_surface`]): the rest is
/// left for the other channels and the error of the estimate it is computed from. (It
/// overlaps the nominal model's own demand, which in a planned climb takes
/// [`CLIMB_MARGIN_SHARE`] of the upward margin: a return braked within the curve then
/// saturates for a moment, which the applied command fed back keeps free of windup.)
pub const BRAKING_SHARE: f64 = 0.7;

/// The least braking acceleration of the height the surface plans with, as a share of `g`:
/// a vehicle whose estimate leaves no margin still returns, slowly.
pub const BRAKING_FLOOR: f64 = 0.05;

/// The least braking acceleration of roll, pitch and yaw the surface plans with (rad/s2).
pub const BRAKING_FLOOR_ANGULAR: f64 = 1.0;

/// What the rotors can give, for the braking authority of the actual-system surface: the
/// FMU's actuator stage sets it with rotor-level actuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorAuthority {
    /// Least and largest thrust of one rotor (N).
    pub rotor_thrust: [f64; 2],
    /// The least collective thrust in flight as a share of the estimated weight (the
    /// actuator stage's `thrust_floor`).
    pub thrust_floor: f64,
    /// Per body axis (roll, pitch, yaw), the largest moment (N.m) per newton of thrust that
    /// every rotor may move from a shared thrust: the mixer's geometry.
    pub moment_per_margin: [f64; 3],
}

/// Format version written first by [`NdoSmc::save`].
const SERIAL_VERSION: f64 = 9.0;

/// Number of `f64`s the PID baseline's state takes in [`NdoSmc::save`].
const PID_SERIALIZED_LEN: usize = 64;

/// Number of `f64`s [`NdoSmc::save`] appends (fixed for a format version).
pub const SERIALIZED_LEN: usize = 697 + PID_SERIALIZED_LEN;

/// Every parameter of the controller; per-channel arrays are ordered roll, pitch, yaw,
/// altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerConfig {
    /// Control law in use.
    pub mode: Mode,
    /// Realisation of `sgn` in both the nominal and the actual-system law.
    pub switching: SwitchingLaw,
    /// Surface slopes `c` (nominal surface `s` and actual surface `delta`) (1/s).
    pub c: [f64; 4],
    /// Nominal proportional reaching gains `k` (eq. 13) (1/s).
    pub k: [f64; 4],
    /// Nominal switching reaching gains `eta` (eq. 13).
    pub eta: [f64; 4],
    /// Linear gains on `delta` (the paper's `eta_i*delta_i` in eq. 21) (1/s).
    pub lambda: [f64; 4],
    /// Observer gains `h` (1/s).
    pub h: [f64; 4],
    /// Boundary-layer widths on `delta`.
    pub boundary: [f64; 4],
    /// Boundary-layer widths on the nominal `s`.
    pub nominal_boundary: [f64; 4],
    /// Largest slope `K/width` of the boundary layer on `delta`; the layer widens beyond
    /// `boundary` when `K(x)` would exceed it (0 disables). (1/s)
    pub max_switching_slope: [f64; 4],
    /// Largest `(lambda + K/width)*T` for a communication step `T`: above it both gains
    /// are scaled down so that the sampled loop stays stable at any step (0 disables).
    pub sampled_gain_limit: f64,
    /// Inputs of the gain scheduling `K(x)`.
    pub bounds: UncertaintyBounds,
    /// The controller's nominal airframe.
    pub airframe: Airframe,
    /// Predict a sample older than the current time forward by its age (see the module
    /// documentation); `false` uses stale samples as they are.
    pub predict_stale_samples: bool,
    /// Track the external reference set by [`NdoSmc::set_external_reference`] instead of
    /// the paper's.
    pub use_external_reference: bool,
    /// When the output takes in the measurement (see the module documentation).
    pub output_timing: OutputTiming,
    /// The measurement's known age when it is set (the plant's sensor latency), over which
    /// the sample is predicted too (s); 0 when unknown. Never needed for stability.
    pub measurement_delay: f64,
    /// Samples of measurement latency the actual-system gains are limited for without
    /// knowing of them ([`loop_bandwidth`]).
    pub latency_margin: f64,
    /// First-order lag of the actuators (s), e.g. the motors' time constant; the
    /// actual-system gains are limited for it ([`loop_bandwidth`]). 0: none.
    pub actuator_lag: f64,
    /// Gain of the matched-disturbance observer (1/s) in [`Mode::Ndosmc`]: the rate
    /// acceleration the nominal model misses with the applied command (mass and inertia
    /// mismatch, a weak rotor), low-pass filtered and cancelled in the law; in roll, pitch
    /// and yaw per unit of the collective thrust ([`NdoSmc::matched_at`]). Limited to half
    /// the loop's bandwidth; 0 disables it (the paper's law).
    pub matched_gain: f64,
    /// Shape the reference ([`super::shaper`]) from the vehicle's initial state, so that
    /// the nominal model asks only for what the limits allow; `false` is the paper's law.
    pub reference_shaper: bool,
    /// The shaper's speed and limits.
    pub shaper: ShaperLimits,
    /// The largest collective thrust the actuators give (N), for the tilt limit of the
    /// shaped reference; infinite: no limit (the FMU sets it from the rotors).
    pub thrust_max: f64,
    /// The most sensor noise (rad/s; m/s) the disturbance estimate and the surface's
    /// position term may carry: per channel the observer gain is limited to
    /// `noise_rate_limit/sigma` and the loop's bandwidth to three times that, `sigma` being
    /// the position noise the observer estimates ([`super::observer`]). A noise-free loop
    /// keeps its gains; 0 disables the limit (the paper's law).
    pub noise_rate_limit: f64,
    /// `actuator_lag` is a motor lead's target, whose collective part the actuator stage
    /// lengthens with the height's noise ([`NdoSmc::collective_lag_factor`]): the altitude's
    /// bandwidth rule then allows for the lengthened lag. (The FMU sets it.)
    pub collective_lead: bool,
    /// In [`Mode::Ndosmc`], use what the response to the applied commands tells of the
    /// plant ([`super::latency`]): the identified latency beyond `measurement_delay` in the
    /// prediction and the matched residual, and the identified input gains of roll, pitch
    /// and yaw (relative to the nominal airframe's: another inertia) in the law, the
    /// prediction and the matched residual. Once the latency is named, roll, pitch and yaw
    /// run at the identified plant's bandwidth where the sensor noise allows
    /// ([`NdoSmc::channel_loops`]). Nothing is used before the evidence is clear.
    pub plant_identification: bool,
    /// In [`Mode::Ndosmc`], lead the estimates the law cancels by how old they are: `d_hat`
    /// by its filtered rate over the sample's age plus a step, the altitude's matched
    /// estimate by its filtered rate over its filter's lag plus that age (docs/CONTROLLER.md,
    /// "Plant identification and estimate lead").
    pub estimate_lead: bool,
    /// What the rotors can give (the FMU sets it with rotor-level actuation): the
    /// actual-system surface then brakes a large error within that authority
    /// ([`NdoSmc::braking_authority`]); `None`, the paper's linear surface.
    pub rotor_authority: Option<RotorAuthority>,
}

impl Default for ControllerConfig {
    /// The project's tuning for a 1 ms communication step (docs/CONTROLLER.md).
    fn default() -> Self {
        Self {
            mode: Mode::Ndosmc,
            switching: SwitchingLaw::BoundaryLayer,
            c: [50.0; 4],
            k: [5.0; 4],
            eta: [2.0, 1.0, 1.8, 2.0],
            lambda: [600.0; 4],
            h: [1000.0; 4],
            boundary: [0.05; 4],
            nominal_boundary: [0.05; 4],
            max_switching_slope: [200.0; 4],
            sampled_gain_limit: 1.0,
            bounds: UncertaintyBounds {
                parameter_relative: [0.01, 0.05, 0.03, 0.07],
                observer_error: [1e-3; 4],
                mismatched: [0.6, 0.5, 1.5, 0.8],
                matched: [0.0; 4],
                epsilon: [0.1; 4],
            },
            airframe: Airframe::default(),
            predict_stale_samples: true,
            use_external_reference: false,
            output_timing: OutputTiming::Predicted,
            measurement_delay: 0.0,
            latency_margin: 2.0,
            actuator_lag: 0.0,
            matched_gain: 20.0,
            reference_shaper: true,
            shaper: ShaperLimits {
                frequency: [4.0, 4.0, 4.0, 2.75],
                rate_max: [3.0, 3.0, 3.0, 2.0],
                accel_max: [30.0, 30.0, 30.0, 5.0],
            },
            thrust_max: f64::INFINITY,
            noise_rate_limit: 0.05,
            collective_lead: false,
            plant_identification: true,
            estimate_lead: true,
            rotor_authority: None,
        }
    }
}

impl ControllerConfig {
    /// The paper's gains (section 4): `c = (20, 14, 14, 14)`, `eta = (2, 1, 1.8, 2)` (also
    /// used as the linear gain on `delta`, as in eq. 21), `h = 30`, `sgn` switching. The
    /// paper gives no `k`; `k = 5` is chosen (docs/CONTROLLER.md).
    pub fn paper() -> Self {
        let eta = [2.0, 1.0, 1.8, 2.0];
        Self {
            switching: SwitchingLaw::Sign,
            c: [20.0, 14.0, 14.0, 14.0],
            k: [5.0; 4],
            eta,
            lambda: eta,
            h: [30.0; 4],
            boundary: [0.0; 4],
            nominal_boundary: [0.0; 4],
            max_switching_slope: [0.0; 4],
            bounds: UncertaintyBounds {
                observer_error: [0.05; 4],
                ..Self::default().bounds
            },
            // The paper's loop is continuous: the closest sampled one reads the measurement
            // of the same instant.
            output_timing: OutputTiming::Feedthrough,
            matched_gain: 0.0,
            reference_shaper: false,
            // The paper's loop has no latency to allow for: its gains stay as they are
            // (the bandwidth rule then binds only at steps of tens of milliseconds).
            latency_margin: 0.0,
            noise_rate_limit: 0.0,
            plant_identification: false,
            estimate_lead: false,
            ..Self::default()
        }
    }

    /// The gains of the nominal SMC (eq. 13).
    pub fn tracking_gains(&self) -> TrackingGains {
        TrackingGains {
            c: self.c,
            k: self.k,
            eta: self.eta,
            law: self.switching,
            width: self.nominal_boundary,
        }
    }

    /// Checks that every gain is finite and non-negative, `c` and `k` positive, the airframe
    /// physical and the bounds valid.
    pub fn validate(&self) -> Result<(), ControlError> {
        let non_negative = |v: &[f64; 4]| v.iter().all(|x| x.is_finite() && *x >= 0.0);
        let positive = |v: &[f64; 4]| v.iter().all(|x| x.is_finite() && *x > 0.0);
        if !positive(&self.c) {
            return Err(ControlError::InvalidConfig("c (finite, > 0)"));
        }
        if !positive(&self.k) {
            return Err(ControlError::InvalidConfig("k (finite, > 0)"));
        }
        let named = [
            (&self.eta, "eta"),
            (&self.lambda, "lambda"),
            (&self.h, "h"),
            (&self.boundary, "boundary"),
            (&self.nominal_boundary, "nominal_boundary"),
            (&self.max_switching_slope, "max_switching_slope"),
        ];
        if let Some((_, name)) = named.iter().find(|(v, _)| !non_negative(v)) {
            return Err(ControlError::InvalidConfig(name));
        }
        if !(self.sampled_gain_limit.is_finite() && self.sampled_gain_limit >= 0.0) {
            return Err(ControlError::InvalidConfig(
                "sampled_gain_limit (finite, >= 0)",
            ));
        }
        for (value, name) in [
            (self.measurement_delay, "measurement_delay (finite, >= 0)"),
            (self.latency_margin, "latency_margin (finite, >= 0)"),
            (self.actuator_lag, "actuator_lag (finite, >= 0)"),
            (self.matched_gain, "matched_gain (finite, >= 0)"),
            (self.noise_rate_limit, "noise_rate_limit (finite, >= 0)"),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ControlError::InvalidConfig(name));
            }
        }
        if self.thrust_max.is_nan() || self.thrust_max <= 0.0 {
            return Err(ControlError::InvalidConfig("thrust_max (> 0)"));
        }
        if !self.shaper.is_valid() {
            return Err(ControlError::InvalidConfig(
                "shaper frequency, rate and acceleration limits (finite, > 0)",
            ));
        }
        if let Some(rotors) = &self.rotor_authority {
            let [f_min, f_max] = rotors.rotor_thrust;
            if !(f_min.is_finite() && f_max.is_finite() && f_min >= 0.0 && f_min < f_max) {
                return Err(ControlError::InvalidConfig(
                    "rotor thrust range (finite, 0 <= least < largest)",
                ));
            }
            let floor = rotors.thrust_floor;
            if !(floor.is_finite() && (0.0..1.0).contains(&floor)) {
                return Err(ControlError::InvalidConfig("thrust floor (in [0, 1))"));
            }
            if !rotors.moment_per_margin.iter().all(|m| *m > 0.0) {
                return Err(ControlError::InvalidConfig(
                    "moment per thrust margin (> 0)",
                ));
            }
        }
        GainSchedule::new(&self.airframe, &self.bounds).map(|_| ())
    }
}

/// What the controller outputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutput {
    /// Control inputs `U1..U4` (N).
    pub u: [f64; 4],
    /// Disturbance estimate in use (0 in the modes without observer).
    pub d_hat: [f64; 4],
    /// Reference in use.
    pub reference: ReferenceSample,
    /// Nominal state `x_n`.
    pub nominal: State,
    /// Nominal sliding variables `s`.
    pub s: [f64; 4],
    /// Actual-system sliding variables `delta` (for the traditional SMC: its surface
    /// `c*(p - ref) + (r - ref')` on the measured plant).
    pub delta: [f64; 4],
    /// Scheduled switching gains `K(x)`.
    pub gain: [f64; 4],
    /// Age of the sample the output was computed from (s).
    pub sample_age: f64,
    /// The plant state the law was computed from: the latest sample, predicted to the
    /// output's time when it is older (eq. 6's state, z up). The actuator stage's exact
    /// moment map takes the attitude and rates from it.
    pub plant: State,
}

/// How many applied commands [`NdoSmc`] remembers for its prediction: with the largest
/// declared `measurement_delay` (0.1 s) a 2 ms step is still covered; a sample older than
/// the history is used as it is.
pub const APPLIED_HISTORY: usize = 64;

/// A command applied over `[start, end]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AppliedInterval {
    /// Start of the interval (s).
    pub start: f64,
    /// End of the interval (s).
    pub end: f64,
    /// The generalised command `U1..U4` held over it.
    pub u: [f64; 4],
}

/// The last [`APPLIED_HISTORY`] applied commands, oldest first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AppliedHistory {
    intervals: [AppliedInterval; APPLIED_HISTORY],
    len: usize,
}

impl Default for AppliedHistory {
    fn default() -> Self {
        Self {
            intervals: [AppliedInterval::default(); APPLIED_HISTORY],
            len: 0,
        }
    }
}

impl AppliedHistory {
    /// Appends `interval`, forgetting the oldest one when full.
    pub fn push(&mut self, interval: AppliedInterval) {
        if self.len == APPLIED_HISTORY {
            self.intervals.copy_within(1.., 0);
            self.len -= 1;
        }
        self.intervals[self.len] = interval;
        self.len += 1;
    }

    /// The remembered intervals, oldest first.
    pub fn intervals(&self) -> &[AppliedInterval] {
        &self.intervals[..self.len]
    }

    /// The time-weighted mean command over `[from, to]`, if the history covers it.
    pub fn mean_over(&self, from: f64, to: f64) -> Option<[f64; 4]> {
        let span = to - from;
        if span.is_nan() || span <= 0.0 {
            return None;
        }
        let tolerance = TIME_TOLERANCE * (1.0 + to.abs());
        let intervals = self.intervals();
        let first = intervals.first()?;
        let last = intervals.last()?;
        if first.start > from + tolerance || last.end < to - tolerance {
            return None;
        }
        let mut sum = [0.0; 4];
        for interval in intervals {
            let overlap = interval.end.min(to) - interval.start.max(from);
            if overlap > 0.0 {
                for (s, u) in sum.iter_mut().zip(&interval.u) {
                    *s += overlap * u;
                }
            }
        }
        Some(sum.map(|s| s / span))
    }
}

/// The actual-system loop per channel ([`NdoSmc::channel_loops`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelLoops {
    /// The crossover (rad/s) the gains are limited to.
    pub bandwidth: [f64; 4],
    /// The largest surface slope `c` (1/s): a third of the crossover with the default
    /// rule, half of it for an identified plant (the error after a jump of the disturbance
    /// decays at `c`; the PD leads less, which the identified rule's margin pays for).
    pub surface_slope: [f64; 4],
    /// The largest reaching gain (1/s): the rest of the crossover.
    pub reaching_gain: [f64; 4],
}

/// The NDOSMC controller as a co-simulation slave (see the module documentation).
///
/// It is `Clone` (an FMU saves and restores its state by cloning) and serializes to a flat
/// `f64` buffer with [`Self::save`] / [`Self::load`].
#[derive(Clone, Debug, PartialEq)]
pub struct NdoSmc {
    config: ControllerConfig,
    schedule: GainSchedule,
    time: f64,
    advanced: bool,
    nominal: NominalModel,
    observer: DisturbanceObserver,
    measurement: State,
    external_reference: Reference,
    held_u: [f64; 4],
    last_step: f64,
    /// [`loop_bandwidth`] at `last_step` (infinite before the first step).
    bandwidth: f64,
    /// [`loop_bandwidth`] at `last_step` for an identified plant
    /// ([`IDENTIFIED_GAIN_MARGIN`], [`IDENTIFIED_LATENCY_MARGIN`]; infinite before the first
    /// step).
    identified_bandwidth: f64,
    /// The mass the tilt governor plans for ([`Self::governor_mass`]; kg).
    governor_mass: f64,
    /// What the mass estimate may still miss, which the climb is planned with
    /// ([`Self::climb_mass`]; kg).
    climb_mass_doubt: f64,
    applied: AppliedHistory,
    /// The matched-disturbance estimate after the latest sample, and after the one before
    /// (the observer's anchor), per channel (rad/s2; m/s2); for roll, pitch and yaw per unit
    /// of the collective thrust relative to the nominal hover thrust (see
    /// [`Self::matched_at`]).
    matched: [f64; 4],
    matched_before: [f64; 4],
    /// The shaped reference's state (used when `reference_shaper`).
    shaper: Shaper,
    /// The PID baseline's state (used in [`Mode::Pid`]).
    pid: CascadePid,
    /// The rate of change of `d_hat`, filtered like the matched estimate, after the latest
    /// sample and after the one before: the law's feed-forward of `d_hat'`.
    d_hat_rate: [f64; 4],
    d_hat_rate_before: [f64; 4],
    /// The evidence on the measurement's latency and the input gains ([`super::latency`]).
    latency: LatencyIdentifier,
    /// The rate of change of the matched estimate, filtered like it, after the latest
    /// sample and after the one before: its lead in the law (`estimate_lead`).
    matched_rate: [f64; 4],
    matched_rate_before: [f64; 4],
    /// `d_hat'` filtered [`D_HAT_FAST_RATE_FACTOR`] times faster, after the latest sample and
    /// the one before: the limit of the lead's rate ([`Self::d_hat_lead_rate`]).
    d_hat_fast_rate: [f64; 4],
    d_hat_fast_rate_before: [f64; 4],
}

impl NdoSmc {
    /// A controller at `t = 0` with the measured state and the nominal model at zero;
    /// call [`Self::initialize`] before use.
    pub fn new(config: ControllerConfig) -> Result<Self, ControlError> {
        config.validate()?;
        let schedule = GainSchedule::new(&config.airframe, &config.bounds)?;
        let zero = State::zeros();
        Ok(Self {
            config,
            schedule,
            time: 0.0,
            advanced: false,
            nominal: NominalModel::new(config.airframe, zero),
            observer: DisturbanceObserver::new(config.h, 0.0, &zero)
                .with_noise_limit(config.noise_rate_limit),
            measurement: zero,
            external_reference: Reference::External {
                time: 0.0,
                sample: ReferenceSample::default(),
            },
            held_u: [0.0; 4],
            last_step: 0.0,
            bandwidth: f64::INFINITY,
            identified_bandwidth: f64::INFINITY,
            governor_mass: config.airframe.m,
            climb_mass_doubt: 0.0,
            applied: AppliedHistory::default(),
            matched: [0.0; 4],
            matched_before: [0.0; 4],
            shaper: Shaper::default(),
            pid: CascadePid::new(pid_config(&config))?,
            d_hat_rate: [0.0; 4],
            d_hat_rate_before: [0.0; 4],
            latency: LatencyIdentifier::default(),
            matched_rate: [0.0; 4],
            matched_rate_before: [0.0; 4],
            d_hat_fast_rate: [0.0; 4],
            d_hat_fast_rate_before: [0.0; 4],
        })
    }

    /// Starts at `t0` from `measured`: the nominal model starts at the measured state and
    /// `d_hat = 0`. Until the first [`Self::advance`], a new sample re-initializes the same
    /// way (a master may set the true initial state only after initialization).
    pub fn initialize(&mut self, t0: f64, measured: &State) -> Result<(), ControlError> {
        if !t0.is_finite() {
            return Err(ControlError::NonFinite("start time"));
        }
        if !measured.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("measurement"));
        }
        self.time = t0;
        self.advanced = false;
        self.measurement = *measured;
        self.restart_from(measured);
        if let Reference::External { time, .. } = &mut self.external_reference {
            *time = t0;
        }
        Ok(())
    }

    fn restart_from(&mut self, measured: &State) {
        self.nominal = NominalModel::new(self.config.airframe, *measured);
        self.observer = DisturbanceObserver::new(self.config.h, self.time, measured)
            .with_noise_limit(self.config.noise_rate_limit);
        self.held_u = [0.0, 0.0, 0.0, self.config.airframe.hover_thrust()];
        self.last_step = 0.0;
        self.bandwidth = f64::INFINITY;
        self.identified_bandwidth = f64::INFINITY;
        self.governor_mass = self.config.airframe.m;
        // (Without a matched estimate nothing converges: the climb trusts the nominal mass.)
        self.climb_mass_doubt = if self.config.matched_gain > 0.0 {
            self.heaviest_flyable_mass() - self.config.airframe.m
        } else {
            0.0
        };
        self.applied = AppliedHistory::default();
        self.matched = [0.0; 4];
        self.matched_before = [0.0; 4];
        self.d_hat_rate = [0.0; 4];
        self.d_hat_rate_before = [0.0; 4];
        self.latency = LatencyIdentifier::default();
        self.matched_rate = [0.0; 4];
        self.matched_rate_before = [0.0; 4];
        self.d_hat_fast_rate = [0.0; 4];
        self.d_hat_fast_rate_before = [0.0; 4];
        // (The state is finite: checked before every restart.)
        let _ = self.pid.reset(measured);
        let x = as_array(measured);
        self.shaper = Shaper::at(
            std::array::from_fn(|i| x[position_index(i)]),
            std::array::from_fn(|i| x[rate_index(i)]),
        );
    }

    /// Stores the latest measured plant state (consumed by [`Self::observe`]).
    pub fn set_measurement(&mut self, measured: &State) {
        self.measurement = *measured;
    }

    /// Sets the external reference at the current time; between calls it is extrapolated
    /// to second order. Like a measurement, a bitwise-identical value is not a new sample
    /// and keeps its original time.
    pub fn set_external_reference(&mut self, sample: &ReferenceSample) {
        let unchanged = matches!(self.external_reference, Reference::External { sample: old, .. }
            if bitwise_equal(&[old.value, old.rate, old.accel], &[sample.value, sample.rate, sample.accel]));
        if !unchanged {
            self.external_reference = Reference::External {
                time: self.time,
                sample: *sample,
            };
        }
    }

    /// Takes in the latest measurement if it is a new sample: the observer's update (or,
    /// before the first step, a restart from it).
    pub fn observe(&mut self) -> Result<(), ControlError> {
        if !self.observer.is_new(&self.measurement) {
            return Ok(());
        }
        if !self.measurement.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("measurement"));
        }
        let measured = self.measurement;
        if !self.advanced {
            self.restart_from(&measured);
            return Ok(());
        }
        // The matched estimate moves with the observer: forward from the latest sample,
        // or, for a corrected sample at the same time, again from the anchor.
        let from = if self.time > self.observer.latest.time {
            self.matched_before = self.matched;
            self.d_hat_rate_before = self.d_hat_rate;
            self.matched_rate_before = self.matched_rate;
            self.d_hat_fast_rate_before = self.d_hat_fast_rate;
            Some(self.observer.latest)
        } else {
            self.observer.anchor.filter(|a| self.time > a.time)
        };
        let gains = from.as_ref().map(|from| self.filter_gains(&from.noise));
        if let (Some(from), Some(gains)) = (&from, &gains) {
            self.matched = self.matched_update(from, self.time, &measured, gains);
            self.matched_rate = self.matched_rate_update(from.time, gains);
        }
        // The latency's evidence grows with new samples only (a corrected one would count
        // its interval twice).
        if self.time > self.observer.latest.time {
            let latest = self.observer.latest;
            let values = self.latency_values(&latest, self.time, &measured);
            self.latency.update(values, self.time - latest.time);
        } else if let Some(anchor) = self.observer.anchor.filter(|a| self.time > a.time) {
            // A corrected sample: the next change is measured from it, not from the one it
            // replaces (the evidence already taken in stays).
            let values = self.latency_values(&anchor, self.time, &measured);
            self.latency.replace_latest(values);
        }
        self.observer.consume(self.time, &measured);
        if let (Some(from), Some(gains)) = (&from, &gains) {
            let interval = self.observer.latest.time - from.time;
            let mean =
                std::array::from_fn(|i| self.observer.takes_start_up_mean(from, interval, i));
            self.d_hat_rate = self.d_hat_rate_update(from, gains, &self.d_hat_rate_before, &mean);
            let fast = self.d_hat_fast_gains(from.time, gains);
            self.d_hat_fast_rate =
                self.d_hat_rate_update(from, &fast, &self.d_hat_fast_rate_before, &mean);
        }
        Ok(())
    }

    /// The filtered rate of the matched estimate after its update over the interval from
    /// `from_time` to now, filtered with the estimate's own gains.
    fn matched_rate_update(&self, from_time: f64, gain: &[f64; 4]) -> [f64; 4] {
        let interval = self.time - from_time;
        if !(self.config.matched_gain > 0.0 && interval > 0.0) {
            return self.matched_rate_before;
        }
        let rate = std::array::from_fn(|i| (self.matched[i] - self.matched_before[i]) / interval);
        filter_step(&self.matched_rate_before, &rate, gain, interval)
    }

    /// The filtered rate of `d_hat` after the observer's latest update from `from`; 0 for a
    /// channel where that update took the start-up mean (`took_mean`,
    /// [`DisturbanceObserver::takes_start_up_mean`]): the mean's settling is not the
    /// disturbance's rate (with 1 cm of height noise at 1 ms the mean of the first 8 samples
    /// read 3.8 m/s, and the feed-forward of its rate held the 2x-heavy vehicle's thrust at
    /// its floor for 0.15 s).
    fn d_hat_rate_update(
        &self,
        from: &ObserverPoint,
        gain: &[f64; 4],
        before: &[f64; 4],
        took_mean: &[bool; 4],
    ) -> [f64; 4] {
        let latest = &self.observer.latest;
        let interval = latest.time - from.time;
        if !(self.config.matched_gain > 0.0 && interval > 0.0) {
            return *before;
        }
        let rate = std::array::from_fn(|i| (latest.estimate[i] - from.estimate[i]) / interval);
        let mut filtered = filter_step(before, &rate, gain, interval);
        for (r, &mean) in filtered.iter_mut().zip(took_mean) {
            if mean {
                *r = 0.0;
            }
        }
        filtered
    }

    /// The matched estimate after the interval from `from` to the new `sample` at `time`:
    /// the measured mean rate acceleration minus the nominal model's with the mean command
    /// applied over the interval (shifted by the known measurement delay), filtered with
    /// the exact step of `m' = g*(residual - m)`. Unchanged where the history does not cover
    /// the interval or the residual is not finite.
    fn matched_update(
        &self,
        from: &ObserverPoint,
        time: f64,
        sample: &State,
        gain: &[f64; 4],
    ) -> [f64; 4] {
        let interval = time - from.time;
        // The identified latency in this interval's length (the one the identifier's
        // candidates are shifted by), not the previous one's: they differ when the step does.
        let delay = self.delay_over(interval);
        let (Some(u), true) = (
            self.applied.mean_over(from.time - delay, time - delay),
            self.config.matched_gain > 0.0 && interval > 0.0,
        ) else {
            return self.matched_before;
        };
        let mid = (from.sample + sample) * 0.5;
        let airframe = &self.config.airframe;
        let (drift, input_gain) = (airframe.drift(&mid), airframe.input_gain(&mid));
        let (before, after) = (as_array(&from.sample), as_array(sample));
        let scale = self.matched_scales(u[3]);
        let ratio = self.input_gain_ratios();
        let residual = std::array::from_fn(|i| {
            let r = rate_index(i);
            let applied = drift[i] + input_gain[i] * ratio[i] * u[i];
            ((after[r] - before[r]) / interval - applied) / scale[i]
        });
        filter_step(&self.matched_before, &residual, gain, interval)
    }

    /// The latency identifier's values of the interval from `from` to the new `sample` at
    /// `time` ([`super::latency`]): the measured mean rate acceleration minus the nominal
    /// drift, and the nominal input gain times the mean command over the interval shifted by
    /// each candidate latency (the configured `measurement_delay` plus 0, 1, .. intervals).
    /// `None` where the command history does not reach back far enough.
    fn latency_values(
        &self,
        from: &ObserverPoint,
        time: f64,
        sample: &State,
    ) -> Option<IntervalValues> {
        let interval = time - from.time;
        if interval.is_nan() || interval <= 0.0 {
            return None;
        }
        let mid = (from.sample + sample) * 0.5;
        let airframe = &self.config.airframe;
        let (drift, input_gain) = (airframe.drift(&mid), airframe.input_gain(&mid));
        let (before, after) = (as_array(&from.sample), as_array(sample));
        let measured = std::array::from_fn(|i| {
            let r = rate_index(i);
            (after[r] - before[r]) / interval - drift[i]
        });
        let mut commanded = [[0.0; 4]; LATENCY_CANDIDATES];
        for (k, candidate) in commanded.iter_mut().enumerate() {
            let delay = self.config.measurement_delay + k as f64 * interval;
            let u = self.applied.mean_over(from.time - delay, time - delay)?;
            *candidate = std::array::from_fn(|i| input_gain[i] * u[i]);
        }
        Some((measured, commanded))
    }

    /// The measurement's latency (s) as the response to the applied commands tells it: the
    /// configured `measurement_delay` plus the identified number of sample intervals
    /// ([`super::latency`]); the configured delay until the evidence is clear.
    pub fn latency_estimate(&self) -> f64 {
        self.latency_over(self.sample_interval())
    }

    /// The configured delay plus the identified samples (0 until named) of `interval` each.
    fn latency_over(&self, interval: f64) -> f64 {
        let samples = self.latency.latency_samples().unwrap_or(0);
        self.config.measurement_delay + samples as f64 * interval.max(0.0)
    }

    /// The latest sample interval (the observer's anchor to its latest sample; 0 before).
    fn sample_interval(&self) -> f64 {
        let latest = self.observer.latest.time;
        self.observer.anchor.map_or(0.0, |a| latest - a.time)
    }

    /// The input gains of roll, pitch and yaw relative to the nominal airframe's as the
    /// response to the applied commands tells them (the regression at the identified
    /// latency, [`super::latency`]), within [`INPUT_GAIN_RATIO_RANGE`]; 1 until the latency is
    /// identified, and for the altitude, whose identified gain the height's noise blurs
    /// (the matched estimate covers the mass).
    pub fn input_gain_estimate(&self) -> [f64; 4] {
        let measured = self.latency.input_gain_ratios();
        let (low, high) = INPUT_GAIN_RATIO_RANGE;
        std::array::from_fn(|i| match measured {
            Some(r) if i < 3 && r[i].is_finite() && r[i] > 0.0 => r[i].clamp(low, high),
            _ => 1.0,
        })
    }

    /// [`Self::input_gain_estimate`] where the law uses it (`plant_identification` in
    /// [`Mode::Ndosmc`]), else 1.
    fn input_gain_ratios(&self) -> [f64; 4] {
        if self.identifying() {
            self.input_gain_estimate()
        } else {
            [1.0; 4]
        }
    }

    /// The latency the prediction and the matched residual allow for: the identified one
    /// ([`Self::latency_estimate`]) with `plant_identification` in [`Mode::Ndosmc`], else
    /// the configured `measurement_delay`.
    fn delay_in_use(&self) -> f64 {
        self.delay_over(self.sample_interval())
    }

    /// [`Self::delay_in_use`] with the identified samples counted in intervals of `interval`.
    fn delay_over(&self, interval: f64) -> f64 {
        if self.identifying() {
            self.latency_over(interval)
        } else {
            self.config.measurement_delay
        }
    }

    fn identifying(&self) -> bool {
        self.config.plant_identification && self.config.mode == Mode::Ndosmc
    }

    /// How far ahead (s) the estimates are led with `estimate_lead`: the latest sample's age
    /// (with the latency in use, at most that latency plus a sample interval) plus the step
    /// the output is held over; 0 without.
    fn estimate_lead_time(&self) -> f64 {
        if !(self.config.estimate_lead && self.config.mode == Mode::Ndosmc) {
            return 0.0;
        }
        let delay = self.delay_in_use();
        // At most one sample interval old beyond the latency: a sample that no new one
        // followed (a dropout, a master feeding the same values) must not be led ever further
        // with a frozen rate.
        let interval = self.sample_interval().max(self.last_step);
        let age = (self.time - (self.observer.latest.time - delay)).clamp(0.0, delay + interval);
        age + self.last_step
    }

    /// The lag (s) sensor noise adds to the altitude's `d_hat`, which the law leads it by with
    /// `estimate_lead` (0 for the other channels and without noise): the observer tracks a
    /// ramp of the disturbance `1/h` behind, and the noise limit cuts `h` to `h_eff`
    /// ([`DisturbanceObserver::effective_gain`]), so the estimate is led by `1/h_eff - 1/h`
    /// more, at most [`NOISE_LAG_MAX`]. Under the envelope's 1 cm height noise `h_eff` is
    /// 5 1/s: the estimate of the paper's wave lagged by 0.05 m/s and the height sat 3.6 cm
    /// above its set-point at 10 ms (RMS 4.0e-2 m, bar 3e-2). Roll, pitch and yaw are not
    /// led: their lag (20 ms under the envelope's noise) left errors within the bars, and
    /// leading it doubled the noise of their estimates (rotors at a limit in 1.45 % of the
    /// steps at 5 ms, half mass, 3x inertia; 0.89 % with the altitude alone, bar 1 %).
    fn observer_noise_lag(&self) -> [f64; 4] {
        let mut lag = [0.0; 4];
        // Not while the observer takes its start-up mean: its rate is then the mean's
        // settling, not the disturbance's (led over 0.2 s it put the 2x-heavy vehicle's
        // height estimate 1.1 m/s off after 0.1 s at 1 ms, seed 3, and the vehicle fell 2 m).
        if self.estimate_lead_time() <= 0.0 || self.observer.is_starting_up(ALTITUDE) {
            return lag;
        }
        let (h, h_eff) = (
            self.config.h[ALTITUDE],
            self.observer.effective_gain()[ALTITUDE],
        );
        if h_eff > 0.0 && h_eff < h {
            lag[ALTITUDE] = (1.0 / h_eff - 1.0 / h).min(NOISE_LAG_MAX);
        }
        lag
    }

    /// The gains of the faster `d_hat'` filter over the interval from `from_time` to now:
    /// [`D_HAT_FAST_RATE_FACTOR`] times the matched observer's `gains`, at most
    /// [`D_HAT_FAST_RATE_SPAN`] over the interval (so that it still averages a few samples of
    /// sensor noise at a long step), and never below `gains`.
    fn d_hat_fast_gains(&self, from_time: f64, gains: &[f64; 4]) -> [f64; 4] {
        let interval = self.time - from_time;
        gains.map(|g| {
            (g * D_HAT_FAST_RATE_FACTOR)
                .min(D_HAT_FAST_RATE_SPAN / interval)
                .max(g)
        })
    }

    /// The rate `d_hat` is led by: of the filtered `d_hat'` and the same filtered
    /// [`D_HAT_FAST_RATE_FACTOR`] times faster, the smaller in magnitude where they agree in
    /// sign, else 0 (a slope limiter). After a jump of the disturbance the estimate settles
    /// while the filtered rate still decays: led by that rate, the estimate overshot the jump
    /// and the ideal point's yaw recovery went from 0.038 to 0.108 s. The faster rate has
    /// decayed by then; on a slow wave both agree, and under sensor noise the faster one is
    /// still smooth (the latest interval's own change was not: it halved the lead at 10 ms).
    fn d_hat_lead_rate(&self) -> [f64; 4] {
        let (slow, fast) = (self.d_hat_rate(), self.d_hat_fast_rate);
        std::array::from_fn(|i| {
            if slow[i] * fast[i] > 0.0 {
                slow[i].signum() * slow[i].abs().min(fast[i].abs())
            } else {
                0.0
            }
        })
    }

    /// The lead the law adds to the altitude's matched estimate: its filtered rate over the
    /// filter's lag `1/g` (with the loop's `bandwidth` per channel, [`Self::channel_loops`])
    /// plus [`Self::estimate_lead_time`] (the mass's 1 rad/s wave is what it lags behind; led
    /// in roll, pitch and yaw too, it destabilised the loop: docs/CONTROLLER.md); `None`
    /// without a lead. The same for every thrust and predicted interval: computed once per
    /// output.
    fn altitude_matched_lead(&self, bandwidth: &[f64; 4]) -> Option<f64> {
        let lead = self.estimate_lead_time();
        if lead <= 0.0 {
            return None;
        }
        let lag = 1.0 / self.filter_gains_within(bandwidth)[ALTITUDE];
        (lag.is_finite() && lag > 0.0).then(|| (lag + lead) * self.matched_rate[ALTITUDE])
    }

    /// The matched estimate the law cancels at the collective thrust `thrust`
    /// ([`Self::matched_at`]) with the altitude's `lead` ([`Self::altitude_matched_lead`]).
    fn matched_in_law(&self, thrust: f64, lead: Option<f64>) -> [f64; 4] {
        let mut matched = self.matched_at(thrust);
        if let Some(lead) = lead {
            matched[ALTITUDE] += lead;
        }
        matched
    }

    /// The factors by which the stored matched estimate is scaled at the collective thrust
    /// `thrust` (N, at most the actuators' largest): for roll and pitch `thrust` relative to
    /// the nominal hover thrust (at least [`MATCHED_THRUST_SCALE_MIN`]), for yaw and the
    /// altitude 1.
    fn matched_scales(&self, thrust: f64) -> [f64; 4] {
        // No more than the actuators give: a law asking for more (a vehicle too heavy for
        // its rotors) must not scale the cancellation up with what is not applied.
        let relative = thrust.min(self.config.thrust_max) / self.config.airframe.hover_thrust();
        let attitude = if relative.is_finite() {
            relative.clamp(MATCHED_THRUST_SCALE_MIN, MATCHED_THRUST_SCALE_MAX)
        } else {
            1.0
        };
        // Roll and pitch: a weak rotor's or an offset's moment is a fraction of the thrust.
        // Yaw stays additive: the rotors' drag torque does not follow the collective thrust
        // that way, and scaled it drifted the 2x-heavy vehicle, saturated in thrust, by
        // radians (measured).
        [attitude, attitude, 1.0, 1.0]
    }

    /// The matched-disturbance estimate at the collective thrust `thrust` (N) (0 outside
    /// [`Mode::Ndosmc`]).
    ///
    /// What the attitude channels' residual mostly is on a rotorcraft scales with the
    /// collective thrust: a weak or faulty rotor loses a fraction of its thrust (and drag),
    /// a centre-of-mass offset or a rotor's thrust-coefficient error gives a moment that is
    /// a fraction of the thrust. The observer holds it per unit of thrust, so that the
    /// cancellation follows the thrust at once: as an additive estimate it would lag every
    /// change of the thrust (e.g. the weight of a vehicle whose mass varies, or a climb)
    /// by the filter's `1/g` and leave an attitude error that no linear gain within the
    /// loop's bandwidth removes. At the hover thrust both readings are the same.
    pub fn matched_at(&self, thrust: f64) -> [f64; 4] {
        match self.config.mode {
            Mode::Ndosmc => {
                let scale = self.matched_scales(thrust);
                std::array::from_fn(|i| self.matched[i] * scale[i])
            }
            Mode::TraditionalSmc | Mode::GainScheduledSmc | Mode::Pid => [0.0; 4],
        }
    }

    /// The matched-disturbance estimate at the collective thrust applied over the last step
    /// ([`Self::matched_at`]).
    pub fn matched_estimate(&self) -> [f64; 4] {
        self.matched_at(self.held_u[3])
    }

    /// The filtered `d_hat'` in use (0 outside [`Mode::Ndosmc`]).
    pub fn d_hat_rate(&self) -> [f64; 4] {
        match self.config.mode {
            Mode::Ndosmc => self.d_hat_rate,
            Mode::TraditionalSmc | Mode::GainScheduledSmc | Mode::Pid => [0.0; 4],
        }
    }

    /// The law at the controller's current time from the latest consumed sample. Changes
    /// nothing.
    pub fn control(&self) -> Result<ControlOutput, ControlError> {
        self.compute_output()
    }

    /// Whether [`Self::output`] takes in the measurement as last set: with
    /// [`OutputTiming::Feedthrough`], and before the first step in either timing.
    pub fn output_reads_measurement(&self) -> bool {
        self.config.output_timing == OutputTiming::Feedthrough || !self.advanced
    }

    /// The output for `t` (the current time): from the measurement as last set when
    /// [`Self::output_reads_measurement`] (taken in on a copy), else from the sample taken
    /// in at the last step. Changes nothing.
    pub fn output(&self, t: f64) -> Result<ControlOutput, ControlError> {
        self.check_time(t)?;
        let take_in = self.output_reads_measurement() && self.observer.is_new(&self.measurement);
        // The law is evaluated at the master's time, as the step will be (the two may
        // differ by rounding within the tolerance).
        if take_in || t.to_bits() != self.time.to_bits() {
            self.clone().into_output(t)
        } else {
            self.compute_output()
        }
    }

    /// [`Self::output`] on a controller that is a copy anyway (a view the caller made to
    /// hand it inputs): the measurement is taken in on `self` itself, not on a second copy.
    pub fn into_output(mut self, t: f64) -> Result<ControlOutput, ControlError> {
        self.check_time(t)?;
        self.time = t;
        if self.output_reads_measurement() {
            self.observe()?;
        }
        self.compute_output()
    }

    /// Advances from `t` (the current time) over `h` with `applied` held over the step
    /// (what the actuator stage gave, within the rotors' limits): takes in a new sample
    /// (before the first step it restarts from it), records the command for the
    /// prediction and the next step, and integrates the nominal closed loop to `t + h`. On
    /// error the state is unchanged except for a consumed sample.
    pub fn advance(&mut self, t: f64, h: f64, applied: [f64; 4]) -> Result<(), ControlError> {
        self.check_time(t)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStep(h));
        }
        if !applied.iter().all(|u| u.is_finite()) {
            return Err(ControlError::NonFinite("applied command"));
        }
        let time = self.time;
        self.time = t;
        // The PID's integrators move with the sample and reference the applied output was
        // computed from: the one taken in before this step with predicted timing.
        let pid_inputs = |c: &Self| -> (State, ReferenceSample) {
            // (No matched lead: the PID's estimates are not led.)
            let (x, _) = c.plant_state_now(&[0.0; 4], None);
            (x, c.reference_over(c.last_step).at(c.time))
        };
        let mut pid_sample = (self.config.mode == Mode::Pid && !self.output_reads_measurement())
            .then(|| pid_inputs(self));
        if let Err(e) = self.observe() {
            self.time = time;
            return Err(e);
        }
        if self.config.mode == Mode::Pid && pid_sample.is_none() {
            pid_sample = Some(pid_inputs(self));
        }
        if let Some((x, reference)) = &pid_sample {
            self.pid.advance(x, reference, &applied, h)?;
        }
        let reference = self.reference_over(h);
        let gains = self.config.tracking_gains();
        self.nominal.advance(self.time, h, &reference, &gains)?;
        if let Reference::External { sample, .. } = &reference {
            if self.config.reference_shaper {
                self.shaper.advance(sample, h);
            }
        }
        self.held_u = applied;
        self.governor_mass = self.governor_mass_after(h);
        self.climb_mass_doubt = self.climb_mass_doubt_after(h);
        if h.to_bits() != self.last_step.to_bits() {
            (self.bandwidth, self.identified_bandwidth) = self.bandwidths_at(h);
        }
        self.last_step = h;
        self.applied.push(AppliedInterval {
            start: self.time,
            end: self.time + h,
            u: applied,
        });
        self.time += h;
        self.advanced = true;
        Ok(())
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The controller's current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The nominal state `x_n`.
    pub fn nominal_state(&self) -> &State {
        &self.nominal.state
    }

    /// The observer (its estimate is used only in [`Mode::Ndosmc`]).
    pub fn observer(&self) -> &DisturbanceObserver {
        &self.observer
    }

    /// The input held over the last completed step (`[0, 0, 0, m*g]` before any step).
    pub fn held_input(&self) -> [f64; 4] {
        self.held_u
    }

    /// The last step's size (s; 0 before the first step).
    pub fn last_step(&self) -> f64 {
        self.last_step
    }

    /// The largest crossover of the actual-system loop at the last step
    /// ([`loop_bandwidth`]); infinite before the first step.
    pub fn bandwidth(&self) -> f64 {
        self.bandwidth
    }

    /// The loop's bandwidth per channel with the position noise `noise`
    /// ([`Self::channel_loops`]).
    pub fn channel_bandwidths(&self, noise: &[NoiseTrack; 4]) -> [f64; 4] {
        self.channel_loops(noise).bandwidth
    }

    /// The loop per channel with the position noise `noise`. The bandwidth is within what
    /// the actuators leave ([`Self::bandwidth`]; for the altitude, with a motor lead and
    /// sensor noise, that of the lag lengthened by [`Self::collective_lag_factor`]) and three
    /// times `noise_rate_limit/sigma`, so that the surface's position term (slope at most a
    /// third of it) carries no more noise than the limit. For roll, pitch and yaw it moves
    /// towards the identified plant's rule, and the surface slope from a third towards half
    /// of it (the reaching gain from two thirds), by [`Self::identified_weights`].
    pub fn channel_loops(&self, noise: &[NoiseTrack; 4]) -> ChannelLoops {
        let limit = self.config.noise_rate_limit;
        let factor = self.collective_lag_factor_with(noise);
        let lengthened = self.config.collective_lead && self.config.actuator_lag > 0.0;
        let altitude = if factor > 1.0 && lengthened && self.last_step > 0.0 {
            let lag = self.config.actuator_lag * factor;
            let margin = self.config.latency_margin;
            loop_bandwidth(self.last_step, margin, lag, UNKNOWN_GAIN_MARGIN).min(self.bandwidth)
        } else {
            self.bandwidth
        };
        let weights = self.identified_weights(noise);
        // (`to != from` also keeps two infinite bandwidths from blending into NaN.)
        let blend = |from: f64, to: f64, w: f64| {
            if w > 0.0 && to != from {
                from + (to - from) * w
            } else {
                from
            }
        };
        let bandwidth = std::array::from_fn(|i| {
            let bandwidth = if i == ALTITUDE {
                altitude
            } else {
                blend(self.bandwidth, self.identified_bandwidth, weights[i])
            };
            let sigma = noise[i].sigma();
            if limit > 0.0 && sigma > 0.0 {
                bandwidth.min(3.0 * limit / sigma)
            } else {
                bandwidth
            }
        });
        ChannelLoops {
            bandwidth,
            surface_slope: std::array::from_fn(|i| {
                let w = bandwidth[i];
                let slope = blend(w / 3.0, w / 2.0, weights[i]);
                // At half the crossover the slope could pass the noise limit (a third of the
                // bandwidth's cap): it keeps that limit itself.
                let sigma = noise[i].sigma();
                if weights[i] > 0.0 && limit > 0.0 && sigma > 0.0 {
                    slope.min(limit / sigma)
                } else {
                    slope
                }
            }),
            reaching_gain: std::array::from_fn(|i| {
                let w = bandwidth[i];
                blend(2.0 / 3.0 * w, w / 2.0, weights[i])
            }),
        }
    }

    /// How far (0 to 1) each channel's loop moves to the identified plant's: 0 until the
    /// plant identification (in use) has named the latency, when it named the longest one it
    /// tries (a longer one would read the same), with a `latency_margin` beyond the latencies
    /// it tries, where the channel's command has not moved (its gain is unknown), for the
    /// altitude (its gain is the mass, which only the matched
    /// estimate covers: a faster height loop destabilised the half-mass vehicle at 5 and
    /// 10 ms) and where an identified gain sits at the edge of [`INPUT_GAIN_RATIO_RANGE`];
    /// otherwise the noise-limited observer gain over [`IDENTIFIED_NOISE_SHARE`] of the
    /// configured one, at most 1. A faster loop passes more sensor noise to the rotors
    /// (measured, with the envelope's noise and the identified rule in full: 7.6 % of the
    /// steps saturated at 5 ms, twice the activity), so where the noise limits the observer
    /// the loop moves back towards the default rule.
    pub fn identified_weights(&self, noise: &[NoiseTrack; 4]) -> [f64; 4] {
        let last = LATENCY_CANDIDATES - 1;
        // The last candidate cannot be told from a longer latency than those tried.
        let named = self.identifying()
            && matches!(self.latency.latency_samples(), Some(k) if k < last)
            && self.config.latency_margin <= last as f64;
        let gains = match self.latency.measured_input_gains() {
            Some(gains) if named => gains,
            _ => return [0.0; 4],
        };
        let (low, high) = INPUT_GAIN_RATIO_RANGE;
        let limit = self.config.noise_rate_limit;
        std::array::from_fn(|i| {
            let h = self.config.h[i];
            let within = matches!(gains[i], Some(g) if g.is_finite() && g > low && g < high);
            if i == ALTITUDE || !within || !(h.is_finite() && h > 0.0) {
                0.0
            } else {
                let share = IDENTIFIED_NOISE_SHARE * h;
                (noise_limited_gain(h, limit, noise[i].sigma()) / share).clamp(0.0, 1.0)
            }
        })
    }

    /// By how much the actuator stage lengthens the collective thrust's response with sensor
    /// noise (1 without): the fourth root of how much the noise slows the altitude's
    /// observer. The FMU's motor lead aims the collective part of the rotor speeds at
    /// `motor_tau_target` times it, and the altitude's loop-bandwidth rule allows for
    /// `actuator_lag` times it. (Measured: with the lead lengthened and the rule not told,
    /// the 10 ms, 2-samples-latency, half-inertia points oscillated under noise.)
    pub fn collective_lag_factor(&self) -> f64 {
        self.collective_lag_factor_with(&self.observer.latest.noise)
    }

    fn collective_lag_factor_with(&self, noise: &[NoiseTrack; 4]) -> f64 {
        let h = self.config.h[ALTITUDE];
        let effective =
            noise_limited_gain(h, self.config.noise_rate_limit, noise[ALTITUDE].sigma());
        if effective > 0.0 && h > effective {
            (h / effective).sqrt().sqrt()
        } else {
            1.0
        }
    }

    /// The matched observer's and the `d_hat'` filter's gains per channel: within half the
    /// channel's bandwidth.
    fn filter_gains(&self, noise: &[NoiseTrack; 4]) -> [f64; 4] {
        self.filter_gains_within(&self.channel_bandwidths(noise))
    }

    /// [`Self::filter_gains`] for the loop's `bandwidth` per channel.
    fn filter_gains_within(&self, bandwidth: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| self.config.matched_gain.min(0.5 * bandwidth[i]))
    }

    /// The bandwidth rule's crossover at `step` for the plant as configured and for an
    /// identified one (infinite for no step).
    fn bandwidths_at(&self, step: f64) -> (f64, f64) {
        if step > 0.0 {
            let (margin, lag) = (self.config.latency_margin, self.config.actuator_lag);
            (
                loop_bandwidth(step, margin, lag, UNKNOWN_GAIN_MARGIN),
                loop_bandwidth(
                    step,
                    margin.min(IDENTIFIED_LATENCY_MARGIN),
                    lag,
                    IDENTIFIED_GAIN_MARGIN,
                ),
            )
        } else {
            (f64::INFINITY, f64::INFINITY)
        }
    }

    /// The applied commands remembered for the prediction.
    pub fn applied_history(&self) -> &AppliedHistory {
        &self.applied
    }

    /// Whether `t` is the controller's time (within [`TIME_TOLERANCE`]).
    fn check_time(&self, t: f64) -> Result<(), ControlError> {
        if t.is_finite() && (t - self.time).abs() <= TIME_TOLERANCE * (1.0 + self.time.abs()) {
            Ok(())
        } else {
            Err(ControlError::TimeMismatch {
                controller: self.time,
                requested: t,
            })
        }
    }

    /// The reference the law tracks now, the shaped one when `reference_shaper` (its
    /// acceleration held over a step of `step`).
    fn reference_over(&self, step: f64) -> Reference {
        let raw = if self.config.use_external_reference {
            self.external_reference
        } else {
            Reference::Paper
        };
        if self.config.reference_shaper {
            let target = self.within_tilt_limit(raw.at(self.time));
            let mut limits = self.config.shaper;
            let mut rise = limits.accel_max;
            if self.config.thrust_max.is_finite() {
                // Climb with CLIMB_MARGIN_SHARE of the acceleration margin the rotors leave at
                // level hover with CLIMB_THRUST_SHARE of their thrust, for the mass the climb
                // is planned for; a climb is stopped by gravity, within the shaper's own limit
                // (`Shaper::sample_with_rise_limit`).
                let a = &self.config.airframe;
                let margin = CLIMB_THRUST_SHARE * self.config.thrust_max / self.climb_mass() - a.g;
                rise[ALTITUDE] = rise[ALTITUDE].min((CLIMB_MARGIN_SHARE * margin).max(0.1));
                // The height's reference waits for a vehicle that falls behind it.
                // (Its rate limit in both directions; the climb's acceleration only in a climb:
                // in a descent `rise` is what brakes, and a reference that cannot brake
                // cannot wait.)
                let follow = self.altitude_follow_factor();
                limits.rate_max[ALTITUDE] *= follow.max(REFERENCE_RATE_FLOOR);
                if self.shaper.rate[ALTITUDE] > 0.0 {
                    rise[ALTITUDE] *= follow;
                }
            }
            Reference::External {
                time: self.time,
                sample: self
                    .shaper
                    .sample_with_rise_limit(&target, &limits, &rise, step),
            }
        } else {
            raw
        }
    }

    /// Per channel, the acceleration of the rate state (upwards, downwards) the
    /// actual-system surface may plan its braking with: [`BRAKING_SHARE`] of what the rotors
    /// give, at least [`BRAKING_FLOOR_ANGULAR`] (roll, pitch, yaw) or [`BRAKING_FLOOR`] g
    /// (altitude); infinite without [`ControllerConfig::rotor_authority`]. `gain` is the law's
    /// input gain at the measured state, `ratio` the identified input-gain ratios.
    ///
    /// Roll, pitch and yaw: the moment every rotor's margin from the hover thrust of the
    /// estimated mass allows, through the identified gain (an inertia 3x the nominal one
    /// has a third of the authority). Altitude: up, [`CLIMB_THRUST_SHARE`] of the thrust over
    /// the estimated mass less `g`; down, `g` less the thrust floor's share.
    pub fn braking_authority(&self, gain: &[f64; 4], ratio: &[f64; 4]) -> [[f64; 2]; 4] {
        let Some(rotors) = self.config.rotor_authority else {
            return [[f64::INFINITY; 2]; 4];
        };
        let a = &self.config.airframe;
        let share = |accel: f64, least: f64| (BRAKING_SHARE * accel).max(least);
        let mass = self.mass_estimate();
        let [f_min, f_max] = rotors.rotor_thrust;
        // The projection of the thrust on the vertical (gain = cos(phi) cos(theta)/m_n).
        let tilt = (gain[ALTITUDE] * a.m).clamp(0.25, 1.0);
        let hover = (mass * a.g / tilt / 4.0).clamp(f_min, f_max);
        let margin = (hover - f_min).min(f_max - hover).max(0.0);
        let mut authority = [[0.0; 2]; 4];
        for (i, item) in authority.iter_mut().enumerate().take(ALTITUDE) {
            let accel = gain[i] * ratio[i] * margin * rotors.moment_per_margin[i] / a.l;
            let accel = share(accel, BRAKING_FLOOR_ANGULAR);
            *item = [accel, accel];
        }
        let least = BRAKING_FLOOR * a.g;
        let up = CLIMB_THRUST_SHARE * self.config.thrust_max * tilt / mass - a.g;
        let down = a.g - rotors.thrust_floor * self.weight_estimate() * tilt / mass;
        authority[ALTITUDE] = [share(up, least), share(down, least)];
        authority
    }

    /// The smallest `cos(phi) cos(theta)` at which the rotors can still hold the vehicle
    /// up with [`TILT_THRUST_SHARE`] of their thrust: `m g/(0.8 T_max)`. The mass is the
    /// governor's ([`Self::governor_mass_after`]): the nominal one corrected by the altitude
    /// channel's matched estimate (at hover its residual is `g (1 - m/m_n)`), held at its
    /// recent peak. 0 without a thrust limit; at least 1 when even hover is out of reach.
    pub fn tilt_cosine_min(&self) -> f64 {
        let thrust_max = self.config.thrust_max;
        if !thrust_max.is_finite() {
            return 0.0;
        }
        // (With feedthrough timing the estimate can be a sample newer than the held mass.)
        let mass = self.governor_mass.max(self.mass_estimate());
        mass * self.config.airframe.g / (TILT_THRUST_SHARE * thrust_max)
    }

    /// The mass the tilt governor plans for after a step of `h`: the heaviest the vehicle's
    /// mass estimate ([`Self::mass_estimate`]) has recently been, a peak that decays towards
    /// the estimate over [`GOVERNOR_MASS_HOLD`]. Planned with the estimate itself, the
    /// governed roll and pitch followed its wave (the paper's 7 % mass variation at 1 rad/s
    /// moves the 2x-heavy vehicle's allowed tilt between 0 and 0.4 rad), and the steady error
    /// of that vehicle doubled.
    fn governor_mass_after(&self, h: f64) -> f64 {
        let estimate = self.mass_estimate();
        let held = estimate + (self.governor_mass - estimate) * (-h / GOVERNOR_MASS_HOLD).exp();
        if held.is_finite() {
            held.max(estimate)
        } else {
            estimate
        }
    }

    /// The heaviest vehicle the rotors could climb with: [`CLIMB_THRUST_SHARE`] of their
    /// thrust over `g` (the nominal mass without a thrust limit).
    fn heaviest_flyable_mass(&self) -> f64 {
        let a = &self.config.airframe;
        let heaviest = CLIMB_THRUST_SHARE * self.config.thrust_max / a.g;
        if heaviest.is_finite() {
            heaviest.max(a.m)
        } else {
            a.m
        }
    }

    /// How far (1 to 0) the height's shaped reference may move on: 1 while the vehicle keeps
    /// up with the nominal model, falling to 0 as it falls [`REFERENCE_LAG_BAND`] behind it
    /// in the direction the reference moves (below it in a climb). The law cannot make a
    /// vehicle at its thrust limit catch up, so a reference that moves on regardless only
    /// leaves it further behind, at that limit.
    fn altitude_follow_factor(&self) -> f64 {
        let p = position_index(ALTITUDE);
        let rate = self.shaper.rate[ALTITUDE];
        if rate == 0.0 {
            // (At rest the reference has not gone anywhere to wait in.)
            return 1.0;
        }
        let behind = (self.nominal.state[p] - self.measurement[p]) * rate.signum();
        if behind.is_finite() {
            (1.0 - behind.max(0.0) / REFERENCE_LAG_BAND).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The mass the climb is planned for: the mass estimate plus what it may still miss
    /// ([`Self::climb_mass_doubt_after`]).
    fn climb_mass(&self) -> f64 {
        self.mass_estimate() + self.climb_mass_doubt
    }

    /// What the mass estimate may still miss after a step of `h`: at the start the heaviest
    /// vehicle the rotors could climb with less the nominal mass the estimate starts from,
    /// decaying at the altitude's matched-filter gain, at which the estimate's own error
    /// does. Planned with the estimate itself, a 2x-heavy vehicle at 10 ms (a filter gain of
    /// 5 1/s) was asked to climb at the nominal vehicle's rate for its first half second,
    /// fell 0.33 m behind and overshot its 2 m set-point by 3.3 cm catching up; planned for a
    /// mass relaxing towards the estimate (rather than the estimate plus a doubt), the plan
    /// fell below the true mass while the estimate was still rising, and under noise the
    /// shaped climb ran 0.6 m ahead of the vehicle.
    fn climb_mass_doubt_after(&self, h: f64) -> f64 {
        if self.climb_mass_doubt == 0.0 {
            // (Nothing in doubt, as without a thrust limit: no loop to evaluate for the gain.)
            return 0.0;
        }
        let gain = self.filter_gains(&self.observer.latest.noise)[ALTITUDE];
        if gain.is_nan() || gain <= 0.0 {
            // (No matched estimate: nothing converges, nothing to plan for.)
            return 0.0;
        }
        let doubt = self.climb_mass_doubt * (-gain * h).exp();
        if doubt.is_finite() {
            doubt.max(0.0)
        } else {
            0.0
        }
    }

    /// The vehicle's mass as the altitude channel's matched estimate tells it: at hover
    /// the residual is `g (1 - m/m_n)`; at least half the nominal mass. (The estimate runs
    /// in every mode; only NDOSMC's law cancels it, but every mode's shaper uses the mass.)
    pub fn mass_estimate(&self) -> f64 {
        let a = &self.config.airframe;
        a.m * (1.0 - self.matched[3] / a.g).max(0.5)
    }

    /// The vehicle's weight (N) as the altitude channel's matched estimate tells it,
    /// `m_n (g - residual)`, not bounded below as [`Self::mass_estimate`] is (0 at the
    /// least): what a floor on the collective thrust may be a fraction of without keeping a
    /// vehicle lighter than the estimate's bound from descending.
    pub fn weight_estimate(&self) -> f64 {
        let a = &self.config.airframe;
        (a.m * (a.g - self.matched[3])).max(0.0)
    }

    /// The reference with roll and pitch scaled down together until
    /// `cos(phi) cos(theta) >= `[`Self::tilt_cosine_min`] (altitude before attitude: a
    /// vehicle that cannot hold both keeps its height).
    fn within_tilt_limit(&self, mut target: ReferenceSample) -> ReferenceSample {
        let needed = self.tilt_cosine_min().min(1.0);
        let (phi, theta) = (target.value[0], target.value[1]);
        let tilt = |k: f64| (k * phi).cos() * (k * theta).cos();
        if needed <= 0.0 || tilt(1.0) >= needed {
            return target;
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if tilt(mid) >= needed {
                lo = mid
            } else {
                hi = mid
            }
        }
        for i in 0..2 {
            target.value[i] *= lo;
            target.rate[i] = 0.0;
            target.accel[i] = 0.0;
        }
        target
    }

    fn estimate_in_use(&self) -> [f64; 4] {
        match self.config.mode {
            Mode::Ndosmc => self.observer.estimate(),
            Mode::TraditionalSmc | Mode::GainScheduledSmc | Mode::Pid => [0.0; 4],
        }
    }

    /// The latest sample, predicted forward to the current time when it is older (see the
    /// module documentation), and its age.
    ///
    /// Only the sample taken in at the latest step (or at this time) is predicted: a
    /// sample that no new one followed (a master feeding the same values again and again,
    /// e.g. an open-loop input table) is used as it is, since extrapolating it with the
    /// control that reacts to the extrapolation would close a loop through the prediction
    /// alone.
    fn plant_state_now(&self, d_hat: &[f64; 4], altitude_lead: Option<f64>) -> (State, f64) {
        let latest = &self.observer.latest;
        let taken = latest.time - self.delay_in_use();
        let age = (self.time - taken).max(0.0);
        let tolerance = TIME_TOLERANCE * (1.0 + self.time.abs());
        let fresh = self.time - latest.time <= self.last_step + tolerance;
        if !(self.config.predict_stale_samples && fresh) || age <= tolerance {
            return (latest.sample, age);
        }
        // The intervals that cover [taken, now], oldest first; a gap means the history
        // does not know what was applied.
        let intervals = self.applied.intervals();
        let first = intervals.partition_point(|i| i.end <= taken + tolerance);
        let covered = intervals
            .get(first)
            .is_some_and(|i| i.start <= taken + tolerance)
            && intervals
                .last()
                .is_some_and(|i| (i.end - self.time).abs() <= tolerance);
        if !covered {
            return (latest.sample, age);
        }
        let airframe = &self.config.airframe;
        let ratio = self.input_gain_ratios();
        let mut x = *as_array(&latest.sample);
        let mut from = taken;
        for interval in &intervals[first..] {
            let horizon = interval.end - from.max(interval.start);
            from = interval.end;
            if horizon <= 0.0 {
                continue;
            }
            // Nominal dynamics with the applied input: exact for a double integrator,
            // which is what each channel is over one interval.
            let state = from_array(x);
            let (drift, gain) = (airframe.drift(&state), airframe.input_gain(&state));
            let matched = self.matched_in_law(interval.u[3], altitude_lead);
            for i in 0..N_CHANNELS {
                let (p, r) = (position_index(i), rate_index(i));
                let accel = drift[i] + gain[i] * ratio[i] * interval.u[i] + matched[i];
                x[p] += horizon * (x[r] + d_hat[i]) + 0.5 * horizon * horizon * accel;
                x[r] += horizon * accel;
            }
        }
        if !x.iter().all(|v| v.is_finite()) {
            return (latest.sample, age);
        }
        (from_array(x), age)
    }

    fn compute_output(&self) -> Result<ControlOutput, ControlError> {
        let config = &self.config;
        // The step the output is held over is the last one (the same in a fixed-step run).
        let reference_model = self.reference_over(self.last_step);
        let reference = reference_model.at(self.time);
        if !reference.is_finite() {
            return Err(ControlError::NonFinite("reference"));
        }
        let gains = config.tracking_gains();
        let nominal = self.nominal.control(self.time, &reference_model, &gains)?;
        let d_hat = self.estimate_in_use();
        let lead = self.estimate_lead_time();
        let d_rate = self.d_hat_lead_rate();
        // The estimate is the mean over the last sample interval: led by its rate over its
        // age, the kinematic cancellation is where the disturbance is now.
        let noise_lag = self.observer_noise_lag();
        let d_hat: [f64; 4] = std::array::from_fn(|i| d_hat[i] + (lead + noise_lag[i]) * d_rate[i]);
        if config.mode == Mode::Pid {
            // (Nothing is led in the PID baseline: `estimate_lead` is NDOSMC's.)
            let (x, sample_age) = self.plant_state_now(&d_hat, None);
            let command = self.pid.output(&x, &reference)?;
            return Ok(ControlOutput {
                u: command.u,
                d_hat,
                reference,
                nominal: self.nominal.state,
                s: nominal.s,
                delta: command.error,
                gain: [0.0; 4],
                sample_age,
                plant: x,
            });
        }
        // The loop's bandwidth per channel, within the sensor noise's limit (once per output:
        // the matched lead, the prediction and both passes of the law use it).
        let channel = self.channel_loops(&self.observer.latest.noise);
        let altitude_lead = self.altitude_matched_lead(&channel.bandwidth);
        let (x, sample_age) = self.plant_state_now(&d_hat, altitude_lead);
        let target = match config.mode {
            // The traditional SMC tracks the reference itself: its "nominal trajectory" is
            // the reference and its desired acceleration is ref''.
            Mode::TraditionalSmc => Target::Reference(&reference),
            Mode::GainScheduledSmc | Mode::Ndosmc | Mode::Pid => Target::Nominal(&nominal.u),
        };
        // The attitude channels' matched estimate scales with the collective thrust the law
        // commands now (see `matched_at`), so that the cancellation of a weak rotor goes
        // through the actuators together with the thrust it follows; the altitude channel's
        // does not depend on it, so a first pass gives that thrust.
        let held = self.held_u[3];
        // The gains' limits are unknown before the first step, when plant and nominal model
        // still coincide.
        let loops = if self.last_step > 0.0 {
            channel
        } else {
            ChannelLoops {
                bandwidth: [f64::INFINITY; 4],
                surface_slope: [f64::INFINITY; 4],
                reaching_gain: [f64::INFINITY; 4],
            }
        };
        let law_with =
            |thrust| self.actual_system_law(&x, target, &d_hat, thrust, &loops, altitude_lead);
        let mut law = law_with(held)?;
        if config.mode == Mode::Ndosmc {
            // Within 2 % of the hover thrust of what was applied: the slow changes of the
            // thrust (a varying mass, a climb) are followed at once, a sudden one (the
            // disturbance's onset at a 10 ms step) does not drive the attitude's
            // cancellation ahead of the rotors (unbounded, the roll peak of the 10 ms,
            // latency 2, half-mass-and-inertia point was 0.78 rad; with the band 0.34).
            let band = MATCHED_THRUST_BAND * config.airframe.hover_thrust();
            let thrust = held + (law.u[3] - held).clamp(-band, band);
            law = law_with(thrust)?;
        }
        let LawOutput { u, delta, gain } = law;
        if !u
            .iter()
            .chain(&delta)
            .chain(&gain)
            .chain(&nominal.s)
            .all(|v| v.is_finite())
        {
            return Err(ControlError::NonFinite("control output"));
        }
        Ok(ControlOutput {
            u,
            d_hat,
            reference,
            nominal: self.nominal.state,
            s: nominal.s,
            delta,
            gain,
            sample_age,
            plant: x,
        })
    }

    /// Eq. 21 as corrected in MODEL.md, with the gain-scheduled `K(x)` and the configured
    /// switching law.
    ///
    /// Against [`Target::Nominal`] this is the actual-system SMC that makes the plant follow
    /// the nominal model. Against [`Target::Reference`] it is the traditional SMC of eq. 13
    /// applied to the measured plant, with the robust reaching law `lambda*s + K(x)*sgn(s)`
    /// in place of `k*s + eta*sgn(s)` so that it keeps sliding under the disturbance and
    /// shows Remark 3's steady error `d/c`, not a reaching-law artefact.
    ///
    /// `thrust` (N) is the collective thrust the matched estimate is taken at
    /// ([`Self::matched_at`]); `loops` the loop's bandwidth, surface slope and reaching gain
    /// per channel ([`Self::channel_loops`]); `altitude_lead` the altitude's matched lead
    /// ([`Self::altitude_matched_lead`]).
    fn actual_system_law(
        &self,
        x: &State,
        target: Target<'_>,
        d_hat: &[f64; 4],
        thrust: f64,
        loops: &ChannelLoops,
        altitude_lead: Option<f64>,
    ) -> Result<LawOutput, ControlError> {
        let config = &self.config;
        let airframe = &config.airframe;
        let (drift, gain) = (airframe.drift(x), checked_input_gain(airframe, x)?);
        let ratio = self.input_gain_ratios();
        let x = as_array(x);
        // Target position, rate and acceleration per channel.
        let (position, rate, accel): ([f64; 4], [f64; 4], [f64; 4]) = match target {
            Target::Nominal(nominal_u) => {
                let (drift_n, gain_n) = (
                    airframe.drift(&self.nominal.state),
                    checked_input_gain(airframe, &self.nominal.state)?,
                );
                let x_n = as_array(&self.nominal.state);
                (
                    std::array::from_fn(|i| x_n[position_index(i)]),
                    std::array::from_fn(|i| x_n[rate_index(i)]),
                    std::array::from_fn(|i| gain_n[i] * nominal_u[i] + drift_n[i]),
                )
            }
            Target::Reference(reference) => (reference.value, reference.rate, reference.accel),
        };
        let mut delta = [0.0; 4];
        let mut equivalent = [0.0; 4];
        let (matched, d_rate) = (
            self.matched_in_law(thrust, altitude_lead),
            self.d_hat_rate(),
        );
        // The traditional SMC keeps the paper's line (Remark 3's steady error `d/c`, the
        // baseline): its error is the steady one, not a transient to brake.
        let authority = match target {
            Target::Nominal(_) => self.braking_authority(&gain, &ratio),
            Target::Reference(_) => [[f64::INFINITY; 2]; 4],
        };
        for i in 0..N_CHANNELS {
            let (p, r) = (position_index(i), rate_index(i));
            // The surface slope within its share of the crossover.
            let c = config.c[i].min(loops.surface_slope[i]);
            let rate_error = x[r] + d_hat[i] - rate[i];
            let error = x[p] - position[i];
            // Returning from above (error > 0) is braked by the upward authority.
            let braking = if error > 0.0 {
                authority[i][0]
            } else {
                authority[i][1]
            };
            let (surface, slope) = braking_surface(c, braking, error);
            delta[i] = surface + rate_error;
            // d_hat' feeds forward the acceleration a changing kinematic disturbance asks
            // for (without it delta settles at d'/lambda).
            equivalent[i] = accel[i] - drift[i] - slope * rate_error - matched[i] - d_rate[i];
        }
        let disturbance_term: [f64; 4] = std::array::from_fn(|i| match config.mode {
            Mode::Ndosmc => (config.c[i] + config.h[i]) * config.bounds.observer_error[i],
            Mode::TraditionalSmc | Mode::GainScheduledSmc | Mode::Pid => {
                config.c[i] * config.bounds.mismatched[i]
            }
        });
        let k = self
            .schedule
            .gain(&from_array(*x), &equivalent, &disturbance_term);
        // Unknown before the first step, when plant and nominal model still coincide.
        let gain_cap = |i: usize| {
            if self.last_step > 0.0 {
                let sampled = if config.sampled_gain_limit > 0.0 {
                    config.sampled_gain_limit / self.last_step
                } else {
                    f64::INFINITY
                };
                let cap = sampled.min(loops.reaching_gain[i]);
                if cap.is_finite() { cap } else { 0.0 }
            } else {
                0.0
            }
        };
        let u = std::array::from_fn(|i| {
            let reaching = reaching_term(
                config.switching,
                k[i],
                config.lambda[i],
                delta[i],
                config.boundary[i],
                config.max_switching_slope[i],
                gain_cap(i),
            );
            (equivalent[i] - reaching) / (gain[i] * ratio[i])
        });
        Ok(LawOutput { u, delta, gain: k })
    }

    /// Appends the complete controller (configuration and state) to `out` as `f64`s;
    /// [`Self::load`] reads it back bit for bit.
    pub fn save(&self, out: &mut Vec<f64>) {
        let mut w = Writer(out);
        w.value(SERIAL_VERSION);
        write_config(&mut w, &self.config);
        w.value(self.time);
        w.flag(self.advanced);
        w.state(&self.nominal.state);
        for sliding in self.nominal.on_surface {
            w.flag(sliding);
        }
        w.flag(self.observer.anchor.is_some());
        let anchor = self.observer.anchor.unwrap_or(self.observer.latest);
        for point in [&anchor, &self.observer.latest] {
            w.value(point.time);
            w.state(&point.sample);
            w.values(&point.estimate);
            for noise in &point.noise {
                w.values(&[
                    noise.measured,
                    noise.change,
                    noise.known,
                    noise.variance,
                    noise.interval,
                    noise.interval_before,
                ]);
            }
        }
        w.state(&self.measurement);
        let (reference_time, reference) = match self.external_reference {
            Reference::External { time, sample } => (time, sample),
            Reference::Paper => (self.time, ReferenceSample::default()),
        };
        w.value(reference_time);
        for part in [
            &reference.value,
            &reference.rate,
            &reference.accel,
            &self.held_u,
        ] {
            w.values(part);
        }
        w.value(self.last_step);
        // The whole history (unused entries as zeros), so the length is fixed.
        w.value(self.applied.len as f64);
        for interval in &self.applied.intervals {
            w.value(interval.start);
            w.value(interval.end);
            w.values(&interval.u);
        }
        w.values(&self.matched);
        w.values(&self.matched_before);
        w.values(&self.d_hat_rate);
        w.values(&self.d_hat_rate_before);
        w.values(&self.matched_rate);
        w.values(&self.matched_rate_before);
        w.values(&self.d_hat_fast_rate);
        w.values(&self.d_hat_fast_rate_before);
        w.values(&self.shaper.value);
        w.values(&self.shaper.rate);
        w.value(self.governor_mass);
        w.value(self.climb_mass_doubt);
        let latency = &self.latency;
        w.values(&latency.measured);
        w.values(&latency.measured_power);
        let parts = [&latency.commanded, &latency.cross, &latency.commanded_power];
        for candidate in parts.into_iter().flatten() {
            w.values(candidate);
        }
        w.values(&[latency.seen, latency.named]);
        w.flag(latency.started);
        let mut pid = Vec::new();
        self.pid.save(&mut pid);
        for v in pid {
            w.value(v);
        }
    }

    /// Rebuilds a controller from the whole of `data` as written by [`Self::save`].
    pub fn load(data: &[f64]) -> Result<Self, ControlError> {
        let mut r = Reader::new(data);
        if r.value()? != SERIAL_VERSION {
            return Err(ControlError::CorruptState("unknown version"));
        }
        let config = read_config(&mut r)?;
        let mut controller = Self::new(config)?;
        controller.time = r.value()?;
        controller.advanced = r.flag()?;
        controller.nominal.state = r.state()?;
        for sliding in &mut controller.nominal.on_surface {
            *sliding = r.flag()?;
        }
        let has_anchor = r.flag()?;
        let mut points = [controller.observer.latest; 2];
        for point in &mut points {
            let (time, sample, estimate) = (r.value()?, r.state()?, r.array()?);
            let mut noise = [NoiseTrack::default(); 4];
            for track in &mut noise {
                let [measured, change, known, variance, interval, interval_before] = r.array()?;
                let finite = [measured, change, variance].iter().all(|v| v.is_finite());
                let intervals = [interval, interval_before]
                    .iter()
                    .all(|v| v.is_finite() && *v >= 0.0);
                if !finite
                    || !intervals
                    || !(0.0..=NOISE_COUNT_MAX).contains(&known)
                    || known.fract() != 0.0
                {
                    return Err(ControlError::CorruptState("noise track"));
                }
                *track = NoiseTrack {
                    measured,
                    change,
                    known,
                    variance,
                    interval,
                    interval_before,
                };
            }
            *point = ObserverPoint {
                time,
                sample,
                estimate,
                noise,
            };
        }
        controller.observer.anchor = has_anchor.then_some(points[0]);
        controller.observer.latest = points[1];
        controller.measurement = r.state()?;
        let time = r.value()?;
        let sample = ReferenceSample {
            value: r.array()?,
            rate: r.array()?,
            accel: r.array()?,
        };
        controller.external_reference = Reference::External { time, sample };
        controller.held_u = r.array()?;
        controller.last_step = r.value()?;
        (controller.bandwidth, controller.identified_bandwidth) =
            controller.bandwidths_at(controller.last_step);
        let len = usize::try_from(r.index()?)
            .ok()
            .filter(|&n| n <= APPLIED_HISTORY)
            .ok_or(ControlError::CorruptState("applied history length"))?;
        controller.applied.len = len;
        for interval in &mut controller.applied.intervals {
            *interval = AppliedInterval {
                start: r.value()?,
                end: r.value()?,
                u: r.array()?,
            };
        }
        controller.matched = r.array()?;
        controller.matched_before = r.array()?;
        controller.d_hat_rate = r.array()?;
        controller.d_hat_rate_before = r.array()?;
        controller.matched_rate = r.array()?;
        controller.matched_rate_before = r.array()?;
        controller.d_hat_fast_rate = r.array()?;
        controller.d_hat_fast_rate_before = r.array()?;
        controller.shaper = Shaper {
            value: r.array()?,
            rate: r.array()?,
        };
        controller.governor_mass = r.value()?;
        if !(controller.governor_mass.is_finite() && controller.governor_mass > 0.0) {
            return Err(ControlError::CorruptState("governor mass"));
        }
        controller.climb_mass_doubt = r.value()?;
        if !(controller.climb_mass_doubt.is_finite() && controller.climb_mass_doubt >= 0.0) {
            return Err(ControlError::CorruptState("climb mass doubt"));
        }
        let mut latency = LatencyIdentifier {
            measured: r.array()?,
            measured_power: r.array()?,
            ..Default::default()
        };
        let parts = [
            &mut latency.commanded,
            &mut latency.cross,
            &mut latency.commanded_power,
        ];
        for candidate in parts.into_iter().flatten() {
            *candidate = r.array()?;
        }
        [latency.seen, latency.named] = r.array()?;
        latency.started = r.flag()?;
        if !latency.is_valid() {
            return Err(ControlError::CorruptState("latency evidence"));
        }
        controller.latency = latency;
        let mut pid = vec![0.0; PID_SERIALIZED_LEN];
        for v in &mut pid {
            *v = r.value()?;
        }
        controller.pid = CascadePid::load(&pid)?;
        if r.remaining() != 0 {
            return Err(ControlError::CorruptState("trailing data"));
        }
        Ok(controller)
    }
}

/// The PID baseline's tuning (docs/CONTROLLER.md, "PID baseline") on the controller's
/// nominal airframe, its thrust range scaled to that airframe's weight and within the
/// actuators' largest thrust.
fn pid_config(config: &ControllerConfig) -> CascadeConfig {
    let defaults = CascadeConfig::default();
    let scale = config.airframe.hover_thrust() / defaults.airframe.hover_thrust();
    CascadeConfig {
        airframe: config.airframe,
        thrust_min: defaults.thrust_min * scale,
        thrust_max: (defaults.thrust_max * scale).min(config.thrust_max),
        ..defaults
    }
}

fn bitwise_equal(a: &[[f64; 4]], b: &[[f64; 4]]) -> bool {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

fn write_config(w: &mut Writer<'_>, c: &ControllerConfig) {
    w.value(f64::from(c.mode.value()));
    w.value(f64::from(c.switching.value()));
    let b = &c.bounds;
    for part in [
        &c.c,
        &c.k,
        &c.eta,
        &c.lambda,
        &c.h,
        &c.boundary,
        &c.nominal_boundary,
        &c.max_switching_slope,
        &b.parameter_relative,
        &b.observer_error,
        &b.mismatched,
        &b.matched,
        &b.epsilon,
    ] {
        w.values(part);
    }
    w.value(c.sampled_gain_limit);
    let a = &c.airframe;
    w.values(&[a.m, a.g, a.jr, a.ixx, a.iyy, a.izz, a.l, a.omega_r]);
    w.flag(c.predict_stale_samples);
    w.flag(c.use_external_reference);
    w.value(f64::from(c.output_timing.value()));
    w.value(c.measurement_delay);
    w.value(c.latency_margin);
    w.value(c.actuator_lag);
    w.value(c.matched_gain);
    w.flag(c.reference_shaper);
    w.values(&c.shaper.frequency);
    w.values(&c.shaper.rate_max);
    w.values(&c.shaper.accel_max);
    w.value(c.thrust_max);
    w.value(c.noise_rate_limit);
    w.flag(c.collective_lead);
    w.flag(c.plant_identification);
    w.flag(c.estimate_lead);
    w.flag(c.rotor_authority.is_some());
    let authority = c.rotor_authority.unwrap_or(RotorAuthority {
        rotor_thrust: [0.0; 2],
        thrust_floor: 0.0,
        moment_per_margin: [0.0; 3],
    });
    w.values(&authority.rotor_thrust);
    w.value(authority.thrust_floor);
    w.values(&authority.moment_per_margin);
}

fn read_config(r: &mut Reader<'_>) -> Result<ControllerConfig, ControlError> {
    let mode = Mode::from_value(r.index()?).ok_or(ControlError::CorruptState("mode"))?;
    let switching =
        SwitchingLaw::from_value(r.index()?).ok_or(ControlError::CorruptState("switching"))?;
    let (c, k, eta, lambda, h) = (r.array()?, r.array()?, r.array()?, r.array()?, r.array()?);
    let (boundary, nominal_boundary, max_switching_slope) = (r.array()?, r.array()?, r.array()?);
    let bounds = UncertaintyBounds {
        parameter_relative: r.array()?,
        observer_error: r.array()?,
        mismatched: r.array()?,
        matched: r.array()?,
        epsilon: r.array()?,
    };
    let sampled_gain_limit = r.value()?;
    let [m, g, jr, ixx, iyy, izz, l, omega_r] = r.array()?;
    Ok(ControllerConfig {
        mode,
        switching,
        c,
        k,
        eta,
        lambda,
        h,
        boundary,
        nominal_boundary,
        max_switching_slope,
        sampled_gain_limit,
        bounds,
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
        predict_stale_samples: r.flag()?,
        use_external_reference: r.flag()?,
        output_timing: OutputTiming::from_value(r.index()?)
            .ok_or(ControlError::CorruptState("output timing"))?,
        measurement_delay: r.value()?,
        latency_margin: r.value()?,
        actuator_lag: r.value()?,
        matched_gain: r.value()?,
        reference_shaper: r.flag()?,
        shaper: ShaperLimits {
            frequency: r.array()?,
            rate_max: r.array()?,
            accel_max: r.array()?,
        },
        thrust_max: r.value()?,
        noise_rate_limit: r.value()?,
        collective_lead: r.flag()?,
        plant_identification: r.flag()?,
        estimate_lead: r.flag()?,
        rotor_authority: {
            let present = r.flag()?;
            let authority = RotorAuthority {
                rotor_thrust: r.array()?,
                thrust_floor: r.value()?,
                moment_per_margin: r.array()?,
            };
            present.then_some(authority)
        },
    })
}

/// One exact step over `interval` of the first-order filters `y' = gain (target - y)` per
/// channel from `before`, within [`RESIDUAL_LIMIT`]; `before` where `target` is not finite.
fn filter_step(before: &[f64; 4], target: &[f64; 4], gain: &[f64; 4], interval: f64) -> [f64; 4] {
    std::array::from_fn(|i| {
        let blend = -(-gain[i] * interval).exp_m1();
        let y = before[i];
        if target[i].is_finite() {
            (y + blend * (target[i] - y)).clamp(-RESIDUAL_LIMIT, RESIDUAL_LIMIT)
        } else {
            y
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Plant;

    fn hover_state() -> State {
        let mut x = State::zeros();
        x[6] = 2.0;
        x
    }

    /// Rotors of 0 to 1 N each (4 N in all) with the default thrust floor.
    const TEST_ROTORS: RotorAuthority = RotorAuthority {
        rotor_thrust: [0.0, 1.0],
        thrust_floor: 0.5,
        moment_per_margin: [0.2, 0.2, 0.05],
    };

    /// A controller of `config` started at rest at the origin.
    fn started_with(config: ControllerConfig) -> NdoSmc {
        let mut c = NdoSmc::new(config).unwrap();
        c.initialize(0.0, &State::zeros()).unwrap();
        c
    }

    /// A controller started at rest whose rotors give `thrust_max` (N) in all.
    fn with_thrust_limit(thrust_max: f64) -> NdoSmc {
        started_with(ControllerConfig {
            thrust_max,
            ..ControllerConfig::default()
        })
    }

    fn started() -> NdoSmc {
        started_with(ControllerConfig::default())
    }

    /// Runs `steps` Gauss-Seidel steps against the default plant.
    fn run(c: &mut NdoSmc, plant: &Plant, x: &mut State, steps: usize, step: f64) {
        for _ in 0..steps {
            let t = c.time();
            c.set_measurement(x);
            let u = c.output(t).unwrap().u;
            *x = plant.advance(x, t, step, &u, &[0.0; 4]);
            c.advance(t, step, u).unwrap();
        }
    }

    fn with_timing(output_timing: OutputTiming) -> NdoSmc {
        started_with(ControllerConfig {
            output_timing,
            ..ControllerConfig::default()
        })
    }

    /// Runs `steps` Gauss-Seidel steps against the default plant measured `latency` steps
    /// late (`past` holds the states since).
    fn run_late(c: &mut NdoSmc, x: &mut State, past: &mut Vec<State>, steps: usize, step: f64) {
        let (plant, latency) = (Plant::default(), 2);
        for _ in 0..steps {
            let t = c.time();
            past.push(*x);
            let late = past[past.len().saturating_sub(latency + 1)];
            c.set_measurement(&late);
            let u = c.output(t).unwrap().u;
            *x = plant.advance(x, t, step, &u, &[0.0; 4]);
            c.advance(t, step, u).unwrap();
        }
    }

    #[test]
    fn the_identified_loop_waits_for_a_named_latency() {
        // The paper's flight at 5 ms against eq. 6 (the nominal airframe) measured two
        // samples late: before the identifier has a second of evidence the loop is the
        // default rule's, once it has named the latency roll, pitch and yaw run at the
        // identified rule's bandwidth with the surface slope at half of it; the altitude
        // keeps the default.
        let step = 5e-3;
        let mut c = started();
        let (mut x, mut past) = (State::zeros(), Vec::new());
        run_late(&mut c, &mut x, &mut past, 100, step);
        let noise = c.observer().latest.noise;
        assert_eq!(c.identified_weights(&noise), [0.0; 4]);
        let loops = c.channel_loops(&noise);
        let default = loop_bandwidth(step, 2.0, 0.0, UNKNOWN_GAIN_MARGIN);
        assert_eq!(loops.bandwidth, [default; 4]);
        assert_eq!(loops.surface_slope, [default / 3.0; 4]);
        assert_eq!(loops.reaching_gain, [2.0 / 3.0 * default; 4]);
        run_late(&mut c, &mut x, &mut past, 300, step);
        assert!((c.latency_estimate() - 2.0 * step).abs() < 1e-9);
        let noise = c.observer().latest.noise;
        assert_eq!(c.identified_weights(&noise), [1.0, 1.0, 1.0, 0.0]);
        let loops = c.channel_loops(&noise);
        let identified = loop_bandwidth(step, 0.5, 0.0, IDENTIFIED_GAIN_MARGIN);
        assert!(identified > 2.0 * default, "{identified} vs {default}");
        for i in 0..3 {
            assert_eq!(loops.bandwidth[i], identified);
            assert_eq!(loops.surface_slope[i], identified / 2.0);
            assert_eq!(loops.reaching_gain[i], identified / 2.0);
        }
        assert_eq!(loops.bandwidth[ALTITUDE], default);
        // Sensor noise that limits the observer takes the loop back towards the default: in
        // full down to a quarter of the observer's gain, then in proportion.
        let mut noisy = noise;
        for (share, expected) in [(0.5, 1.0), (0.125, 0.5), (0.025, 0.1)] {
            for (i, track) in noisy[..3].iter_mut().enumerate() {
                let sigma = c.config().noise_rate_limit / (share * c.config().h[i]);
                track.variance = sigma * sigma;
            }
            let weights = c.identified_weights(&noisy);
            assert!(
                weights[..3].iter().all(|&w| (w - expected).abs() < 1e-9),
                "{share}: {weights:?}"
            );
            let moved = c.channel_loops(&noisy).bandwidth[0];
            let between = default + expected * (identified - default);
            assert!(
                (moved - between).abs() < 1e-9 * identified,
                "{moved} vs {between}"
            );
        }
        // Without the identification the loop never moves; nor with a latency margin beyond
        // the latencies the identifier tries.
        let unmoved = [
            ControllerConfig {
                plant_identification: false,
                ..ControllerConfig::default()
            },
            ControllerConfig {
                latency_margin: 4.0,
                ..ControllerConfig::default()
            },
        ];
        for config in unmoved {
            let margin = config.latency_margin;
            let mut off = NdoSmc::new(config).unwrap();
            off.initialize(0.0, &State::zeros()).unwrap();
            let (mut y, mut past) = (State::zeros(), Vec::new());
            run_late(&mut off, &mut y, &mut past, 400, step);
            let noise = off.observer().latest.noise;
            assert_eq!(off.identified_weights(&noise), [0.0; 4]);
            let default = loop_bandwidth(step, margin, 0.0, UNKNOWN_GAIN_MARGIN);
            let loops = off.channel_loops(&noise);
            assert_eq!(loops.bandwidth, [default; 4]);
            assert_eq!(loops.surface_slope, [default / 3.0; 4]);
        }
    }

    #[test]
    fn the_height_estimate_is_led_over_the_lag_the_noise_adds() {
        // A climb whose kinematic disturbance ramps, `z' = dz + a t` with `dz = 0`, measured
        // every 10 ms with height noise alternating by 1 cm (read as 1 cm of white noise,
        // the envelope's, whose lag is within NOISE_LAG_MAX): the noise limit cuts the
        // observer's gain to `h_eff`, so its estimate trails the ramp by `a/h_eff`; the law's
        // estimate is led by that lag (and the sample's age) and trails by none of it.
        let (step, ramp, sigma) = (1e-2, 0.1, 5e-3);
        let mut c = started();
        let mut led_error = Vec::new();
        let mut raw_error = Vec::new();
        for k in 0..1000 {
            let t = c.time();
            let mut x = State::zeros();
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            x[6] = 0.5 * ramp * t * t + sign * sigma;
            c.set_measurement(&x);
            let out = c.output(t).unwrap();
            if k >= 900 {
                led_error.push(out.d_hat[ALTITUDE] - ramp * t);
                raw_error.push(c.observer().estimate()[ALTITUDE] - ramp * t);
            }
            c.advance(t, step, out.u).unwrap();
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let h_eff = c.observer().effective_gain()[ALTITUDE];
        assert!(h_eff < 0.01 * c.config().h[ALTITUDE], "{h_eff}");
        let lag = ramp / h_eff;
        let (raw, led) = (mean(&raw_error), mean(&led_error));
        assert!((raw + lag).abs() < 0.25 * lag, "raw {raw} vs {lag}");
        assert!(led.abs() < 0.1 * lag, "led {led} vs {lag}");
        // Roll, pitch and yaw are not led over a lag; with the lead off nothing is.
        assert_eq!(c.observer_noise_lag()[..3], [0.0; 3]);
        let lag_now = c.observer_noise_lag()[ALTITUDE];
        assert!(lag_now > 0.0 && lag_now <= NOISE_LAG_MAX, "{lag_now}");
        let mut off = NdoSmc::new(ControllerConfig {
            estimate_lead: false,
            ..ControllerConfig::default()
        })
        .unwrap();
        off.initialize(0.0, &State::zeros()).unwrap();
        off.observer = c.observer;
        assert_eq!(off.observer_noise_lag(), [0.0; 4]);
    }

    #[test]
    fn the_tilt_governor_plans_for_the_recent_peak_of_the_mass() {
        // With a thrust limit the smallest tilt cosine is the governor's mass over
        // TILT_THRUST_SHARE of the thrust; that mass jumps to a heavier estimate at once and
        // decays from it at GOVERNOR_MASS_HOLD, never below the estimate.
        let mut c = with_thrust_limit(4.0);
        let (m, g) = (c.config().airframe.m, c.config().airframe.g);
        assert_eq!(c.governor_mass, m);
        // A residual of -g at hover reads twice the nominal mass.
        c.matched[ALTITUDE] = -g;
        assert!((c.mass_estimate() - 2.0 * m).abs() < 1e-15);
        // A step takes the heavier estimate in at once.
        let t = c.time();
        c.advance(t, 1e-3, [0.0, 0.0, 0.0, 1.0]).unwrap();
        assert_eq!(c.governor_mass, c.mass_estimate());
        let expected = 2.0 * m * g / (TILT_THRUST_SHARE * 4.0);
        assert!((c.tilt_cosine_min() - expected).abs() < 1e-15);
        // The estimate back at the nominal mass: after one hold time the governor's mass is
        // e^-1 of the way from it to the peak.
        c.matched[ALTITUDE] = 0.0;
        let held = c.governor_mass_after(GOVERNOR_MASS_HOLD);
        let decayed = m + m * (-1.0_f64).exp();
        assert!((held - decayed).abs() < 1e-12, "{held} vs {decayed}");
        // A heavier estimate than the held mass takes over.
        c.matched[ALTITUDE] = -3.0 * g;
        assert_eq!(c.governor_mass_after(1e-3), c.mass_estimate());
    }

    #[test]
    fn the_climb_is_planned_for_what_the_mass_estimate_may_still_miss() {
        // With a thrust limit the climb is planned for the estimate plus a doubt that starts
        // at the heaviest flyable mass (CLIMB_THRUST_SHARE of the thrust over g) less the
        // nominal one and decays at the altitude's matched-filter gain.
        let mut c = with_thrust_limit(4.0);
        let (m, g) = (c.config().airframe.m, c.config().airframe.g);
        let heaviest = CLIMB_THRUST_SHARE * 4.0 / g;
        assert!((c.climb_mass() - heaviest).abs() < 1e-15);
        let gain = c.filter_gains(&c.observer.latest.noise)[ALTITUDE];
        assert_eq!(gain, c.config().matched_gain);
        let h = 0.05;
        let expected = (heaviest - m) * (-gain * h).exp();
        assert!((c.climb_mass_doubt_after(h) - expected).abs() < 1e-15);
        // The doubt is added to whatever the estimate reads.
        c.matched[ALTITUDE] = -g;
        assert!((c.climb_mass() - (2.0 * m + heaviest - m)).abs() < 1e-15);
        // Without a thrust limit, or without a matched estimate, nothing is in doubt.
        let mut free = NdoSmc::new(ControllerConfig::default()).unwrap();
        free.initialize(0.0, &State::zeros()).unwrap();
        assert_eq!(free.climb_mass(), m);
        let mut blind = NdoSmc::new(ControllerConfig {
            thrust_max: 4.0,
            matched_gain: 0.0,
            ..ControllerConfig::default()
        })
        .unwrap();
        blind.initialize(0.0, &State::zeros()).unwrap();
        assert_eq!(blind.climb_mass_doubt_after(h), 0.0);
    }

    #[test]
    fn the_law_brakes_a_large_error_within_the_authority_of_its_direction() {
        // The actual-system surface's position term is the braking curve with the upward
        // authority for an error above the nominal model, the downward one below it, and the
        // paper's line without rotors or for the traditional SMC.
        let authority = TEST_ROTORS;
        let rotors = ControllerConfig {
            thrust_max: 4.0,
            rotor_authority: Some(authority),
            ..ControllerConfig::default()
        };
        let loops = ChannelLoops {
            bandwidth: [60.0; 4],
            surface_slope: [20.0; 4],
            reaching_gain: [40.0; 4],
        };
        let p = position_index(ALTITUDE);
        for (config, braked) in [(rotors, true), (ControllerConfig::default(), false)] {
            let mut c = NdoSmc::new(config).unwrap();
            c.initialize(0.0, &State::zeros()).unwrap();
            let u_n = [0.0, 0.0, 0.0, c.config().airframe.hover_thrust()];
            let gain = checked_input_gain(&c.config().airframe, &State::zeros()).unwrap();
            let authority = c.braking_authority(&gain, &c.input_gain_ratios());
            for (error, side) in [(0.2, 0), (-0.2, 1)] {
                let mut x = State::zeros();
                x[p] = error;
                let law = c
                    .actual_system_law(&x, Target::Nominal(&u_n), &[0.0; 4], 1.0, &loops, None)
                    .unwrap();
                let expected = if braked {
                    braking_surface(20.0, authority[ALTITUDE][side], error).0
                } else {
                    20.0 * error
                };
                assert!(
                    (law.delta[ALTITUDE] - expected).abs() < 1e-12,
                    "{error}: {}",
                    law.delta[ALTITUDE]
                );
                if braked {
                    assert!(law.delta[ALTITUDE].abs() < 20.0 * 0.2);
                }
                let reference = ReferenceSample {
                    value: [0.0; 4],
                    rate: [0.0; 4],
                    accel: [0.0; 4],
                };
                let traditional = c
                    .actual_system_law(
                        &x,
                        Target::Reference(&reference),
                        &[0.0; 4],
                        1.0,
                        &loops,
                        None,
                    )
                    .unwrap();
                assert!((traditional.delta[ALTITUDE] - 20.0 * error).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn the_shaped_climb_takes_its_share_of_the_margin_and_waits_for_the_vehicle() {
        // The shaped climb's acceleration: CLIMB_MARGIN_SHARE of the margin CLIMB_THRUST_SHARE
        // of the thrust leaves for the planned mass (the floor 0.1 m/s2 while the doubt
        // leaves none), scaled by the follow factor in a climb.
        let mut c = with_thrust_limit(2.5);
        let accel = |c: &NdoSmc| match c.reference_over(1e-3) {
            Reference::External { sample, .. } => sample.accel[ALTITUDE],
            Reference::Paper => panic!("the shaper is on"),
        };
        let (m, g) = (c.config().airframe.m, c.config().airframe.g);
        let planned = |mass: f64| CLIMB_MARGIN_SHARE * (CLIMB_THRUST_SHARE * 2.5 / mass - g);
        // At the start the doubt is the heaviest flyable mass: no margin, the floor.
        assert!((c.climb_mass() - CLIMB_THRUST_SHARE * 2.5 / g).abs() < 1e-15);
        assert!((accel(&c) - 0.1).abs() < 1e-12, "{}", accel(&c));
        // The doubt gone: the margin of the nominal mass (3.04 m/s2, below the 5 m/s2 limit).
        c.climb_mass_doubt = 0.0;
        assert!(
            (accel(&c) - planned(m)).abs() < 1e-12,
            "{} vs {}",
            accel(&c),
            planned(m)
        );
        // Climbing with the vehicle half the band behind the nominal model: half of it.
        let p = position_index(ALTITUDE);
        c.shaper.rate[ALTITUDE] = 0.1;
        c.measurement[p] = c.nominal.state[p] - 0.5 * REFERENCE_LAG_BAND;
        assert!((accel(&c) - 0.5 * planned(m)).abs() < 1e-9, "{}", accel(&c));
    }

    #[test]
    fn the_height_reference_waits_for_a_vehicle_that_falls_behind() {
        let mut c = started();
        let p = position_index(ALTITUDE);
        c.shaper.rate[ALTITUDE] = 1.0;
        c.nominal.state[p] = 1.0;
        // Level with the nominal model, or ahead of it: the reference moves on.
        for z in [1.0, 1.3] {
            c.measurement[p] = z;
            assert_eq!(c.altitude_follow_factor(), 1.0);
        }
        // Behind in a climb: linear down to 0 at the band.
        c.measurement[p] = 1.0 - 0.5 * REFERENCE_LAG_BAND;
        assert!((c.altitude_follow_factor() - 0.5).abs() < 1e-12);
        c.measurement[p] = 1.0 - 2.0 * REFERENCE_LAG_BAND;
        assert_eq!(c.altitude_follow_factor(), 0.0);
        // In a descent, behind is above.
        c.shaper.rate[ALTITUDE] = -1.0;
        assert_eq!(c.altitude_follow_factor(), 1.0);
        c.measurement[p] = 1.0 + 0.5 * REFERENCE_LAG_BAND;
        assert!((c.altitude_follow_factor() - 0.5).abs() < 1e-12);
        // At rest there is nothing to wait for.
        c.shaper.rate[ALTITUDE] = 0.0;
        assert_eq!(c.altitude_follow_factor(), 1.0);
    }

    #[test]
    fn a_descending_reference_that_waits_can_still_brake() {
        // Waiting scales the rate limit both ways, the climb's acceleration only in a climb:
        // in a descent that acceleration is what brakes. With the vehicle a band above the
        // nominal model the descending reference slows to its rate floor.
        let mut c = with_thrust_limit(4.0);
        c.climb_mass_doubt = 0.0;
        let p = position_index(ALTITUDE);
        c.shaper.value[ALTITUDE] = 3.0;
        c.shaper.rate[ALTITUDE] = -1.0;
        c.nominal.state[p] = 3.0;
        c.measurement[p] = 3.0 + 2.0 * REFERENCE_LAG_BAND;
        let Reference::External { sample, .. } = c.reference_over(1e-3) else {
            panic!("the shaper is on");
        };
        assert!(sample.accel[ALTITUDE] > 0.0, "{}", sample.accel[ALTITUDE]);
    }

    #[test]
    fn the_braking_authority_is_the_rotors_margin_through_the_identified_gain() {
        let authority = TEST_ROTORS;
        let c = NdoSmc::new(ControllerConfig {
            thrust_max: 4.0,
            rotor_authority: Some(authority),
            ..ControllerConfig::default()
        })
        .unwrap();
        let a = c.config().airframe;
        let level = checked_input_gain(&a, &State::zeros()).unwrap();
        let ratio = [1.0, 0.5, 1.0 / 3.0, 1.0];
        let got = c.braking_authority(&level, &ratio);
        // Hover thrust per rotor m g/4; margin to the nearer limit.
        let hover = a.m * a.g / 4.0;
        let margin = hover.min(1.0 - hover);
        let inertia = [a.ixx, a.iyy, a.izz];
        for i in 0..3 {
            let expected = (BRAKING_SHARE * margin * authority.moment_per_margin[i] / inertia[i]
                * ratio[i])
                .max(BRAKING_FLOOR_ANGULAR);
            for accel in got[i] {
                assert!(
                    (accel - expected).abs() < 1e-9 * expected,
                    "{i}: {accel} vs {expected}"
                );
            }
        }
        let up = BRAKING_SHARE * (CLIMB_THRUST_SHARE * 4.0 / a.m - a.g);
        let down = BRAKING_SHARE * (1.0 - 0.5) * a.g;
        assert!((got[ALTITUDE][0] - up).abs() < 1e-9 * up);
        assert!((got[ALTITUDE][1] - down).abs() < 1e-9 * down);
        // Without rotors: unlimited, the paper's line.
        let free = started();
        assert_eq!(
            free.braking_authority(&level, &ratio),
            [[f64::INFINITY; 2]; 4]
        );
    }

    #[test]
    fn repeated_values_are_not_a_new_sample() {
        let plant = Plant::default();
        let mut c = started();
        let mut x = State::zeros();
        run(&mut c, &plant, &mut x, 10, 1e-3);
        c.set_measurement(&x);
        c.observe().unwrap();
        let observer = *c.observer();
        c.set_measurement(&x);
        c.observe().unwrap();
        assert_eq!(observer, *c.observer());
        // One step later the same values are still the old sample.
        let t = c.time();
        let u = c.output(t).unwrap().u;
        c.advance(t, 1e-3, u).unwrap();
        c.set_measurement(&x);
        c.advance(t + 1e-3, 1e-3, u).unwrap();
        assert_eq!(c.observer().latest.time, t);
    }

    #[test]
    fn reading_the_output_changes_nothing() {
        // The same controller read every step, every fourth step or never runs the same
        // loop: the output is a function of the state and the inputs.
        for timing in OutputTiming::ALL {
            let plant = Plant::default();
            let mut loops = Vec::new();
            for read_every in [1, 4, usize::MAX] {
                let mut c = with_timing(*timing);
                let mut x = State::zeros();
                for k in 0..200 {
                    let t = c.time();
                    c.set_measurement(&x);
                    let before = c.clone();
                    if k % read_every == 0 {
                        let first = c.output(t).unwrap();
                        assert_eq!(c.output(t).unwrap(), first);
                        assert_eq!(c, before);
                    }
                    let u = c.output(t).unwrap().u;
                    x = plant.advance(&x, t, 1e-3, &u, &[0.0; 4]);
                    c.advance(t, 1e-3, u).unwrap();
                }
                loops.push(x);
            }
            assert_eq!(loops[0], loops[1], "{timing:?}");
            assert_eq!(loops[0], loops[2], "{timing:?}");
        }
    }

    #[test]
    fn predicted_outputs_do_not_depend_on_the_inputs_set_since_the_step() {
        let plant = Plant::default();
        let mut c = started();
        let mut x = State::zeros();
        run(&mut c, &plant, &mut x, 20, 1e-3);
        let t = c.time();
        let before = c.output(t).unwrap();
        let mut other = x;
        other[0] += 0.1;
        c.set_measurement(&other);
        assert_eq!(c.output(t).unwrap(), before);
        // With feedthrough the same change shows at once.
        let mut f = with_timing(OutputTiming::Feedthrough);
        let mut y = State::zeros();
        run(&mut f, &plant, &mut y, 20, 1e-3);
        let t = f.time();
        f.set_measurement(&y);
        let fresh = f.output(t).unwrap();
        y[0] += 0.1;
        f.set_measurement(&y);
        assert_ne!(f.output(t).unwrap().u, fresh.u);
    }

    #[test]
    fn a_sample_one_step_old_is_predicted_with_the_applied_command() {
        // On a plant that is exactly the nominal model (no disturbance, no inertia
        // variation), the one-step prediction with the applied command is the plant's
        // double integrator: the predicted state equals the true one to the integrator's
        // error.
        let plant = crate::physics::plant::tests::quiet_plant();
        let mut c = started();
        let mut x = hover_state();
        c.set_measurement(&x);
        run(&mut c, &plant, &mut x, 50, 1e-3);
        let t = c.time();
        let held = c.held_input();
        let out = c.output(t).unwrap();
        assert!((out.sample_age - 1e-3).abs() < 1e-12);
        let bandwidth = c.channel_bandwidths(&c.observer().latest.noise);
        let predicted = c
            .plant_state_now(&[0.0; 4], c.altitude_matched_lead(&bandwidth))
            .0;
        let truth = x;
        for k in 0..8 {
            assert!(
                (predicted[k] - truth[k]).abs() < 1e-6,
                "state {k}: {predicted} vs {truth}"
            );
            // The output reports the state the law used: the prediction, not the sample.
            assert!(
                (out.plant[k] - truth[k]).abs() < 1e-6,
                "state {k}: {} vs {truth}",
                out.plant
            );
        }
        assert_ne!(out.plant, c.observer().latest.sample);
        assert_eq!(c.applied_history().intervals().last().unwrap().u, held);
    }

    #[test]
    fn a_measurement_held_for_many_steps_is_not_extrapolated() {
        // An open-loop input table feeds the same values at every step; the control must
        // stay bounded in every mode (a prediction of the old sample through the control
        // reacting to it would close a loop of its own).
        for mode in [Mode::TraditionalSmc, Mode::GainScheduledSmc, Mode::Ndosmc] {
            let mut c = NdoSmc::new(ControllerConfig {
                mode,
                ..ControllerConfig::default()
            })
            .unwrap();
            let held = from_array([0.05, 0.0, -0.02, 0.1, 0.1, 0.0, 1.9, 0.0]);
            // As fmpy's simulate_fmu with an input table: initialized at the start values,
            // then at every step the same inputs are set, the step taken, the outputs read.
            c.initialize(0.0, &State::zeros()).unwrap();
            let mut first = None;
            let mut u = c.output(0.0).unwrap().u;
            for k in 0..10_000 {
                let t = k as f64 * 1e-3;
                c.set_measurement(&held);
                c.advance(t, 1e-3, u).unwrap();
                let out = c.output(t + 1e-3).unwrap();
                u = out.u;
                assert!(
                    out.u.iter().all(|u| u.is_finite()),
                    "{mode:?} at {t}: {:?}",
                    out.u
                );
                if k == 2 {
                    first = Some(out.sample_age);
                }
            }
            assert!(first.is_some_and(|age| age > 1e-3), "the held sample ages");
        }
    }

    #[test]
    fn a_new_sample_before_the_first_step_reinitializes() {
        let mut c = started();
        c.set_measurement(&hover_state());
        let out = c.output(0.0).unwrap();
        assert_eq!(out.nominal, hover_state());
        assert_eq!(out.d_hat, [0.0; 4]);
        assert_eq!(out.delta, [0.0; 4]);
    }

    #[test]
    fn save_and_load_round_trip() {
        let plant = Plant::default();
        let with_rotors = ControllerConfig {
            thrust_max: 4.0,
            rotor_authority: Some(TEST_ROTORS),
            ..ControllerConfig::default()
        };
        for config in [
            ControllerConfig::default(),
            ControllerConfig::paper(),
            with_rotors,
        ] {
            let mut c = NdoSmc::new(config).unwrap();
            c.initialize(0.0, &State::zeros()).unwrap();
            let mut x = State::zeros();
            run(&mut c, &plant, &mut x, 25, 1e-3);
            // (With rotors the climb's doubt is still decaying: a state worth restoring.)
            assert_eq!(c.climb_mass_doubt > 0.0, config.thrust_max.is_finite());
            c.set_external_reference(&ReferenceSample {
                value: [0.1; 4],
                rate: [0.2; 4],
                accel: [0.3; 4],
            });
            let t = c.time();
            let _ = c.output(t).unwrap();
            let mut buffer = Vec::new();
            c.save(&mut buffer);
            assert_eq!(buffer.len(), SERIALIZED_LEN);
            let mut restored = NdoSmc::load(&buffer).unwrap();
            assert_eq!(restored, c);
            let mut clone = c.clone();
            for other in [&mut restored, &mut clone] {
                assert_eq!(other.output(t).unwrap(), c.output(t).unwrap());
                let u = other.output(t).unwrap().u;
                other.advance(t, 1e-3, u).unwrap();
            }
            assert_eq!(restored, clone);
            assert!(NdoSmc::load(&buffer[..buffer.len() - 1]).is_err());
            let mut longer = buffer.clone();
            longer.push(0.0);
            assert!(NdoSmc::load(&longer).is_err());
            buffer[0] = 99.0;
            assert!(NdoSmc::load(&buffer).is_err());
        }
    }

    #[test]
    fn bad_inputs_are_errors_not_panics() {
        let mut c = with_timing(OutputTiming::Feedthrough);
        assert!(matches!(
            c.output(0.5),
            Err(ControlError::TimeMismatch { .. })
        ));
        assert!(matches!(
            c.output(f64::NAN),
            Err(ControlError::TimeMismatch { .. })
        ));
        let hover = [0.0, 0.0, 0.0, c.config().airframe.hover_thrust()];
        assert!(matches!(
            c.advance(0.0, 0.0, hover),
            Err(ControlError::InvalidStep(_))
        ));
        assert!(matches!(
            c.advance(0.0, f64::INFINITY, hover),
            Err(ControlError::InvalidStep(_))
        ));
        assert!(matches!(
            c.advance(0.0, 1e-3, [f64::NAN; 4]),
            Err(ControlError::NonFinite("applied command"))
        ));
        c.advance(0.0, 1e-3, hover).unwrap();
        let mut nan = State::zeros();
        nan[3] = f64::NAN;
        c.set_measurement(&nan);
        assert!(matches!(
            c.output(1e-3),
            Err(ControlError::NonFinite("measurement"))
        ));
        assert!(matches!(
            c.advance(1e-3, 1e-3, hover),
            Err(ControlError::NonFinite("measurement"))
        ));
        let mut flipped = State::zeros();
        flipped[0] = std::f64::consts::FRAC_PI_2;
        c.set_measurement(&flipped);
        assert!(matches!(
            c.output(1e-3),
            Err(ControlError::ThrustProjectionSingular { .. })
        ));
        assert!(c.initialize(0.0, &nan).is_err());
        let bad = ControllerConfig {
            c: [0.0; 4],
            ..ControllerConfig::default()
        };
        assert!(matches!(
            NdoSmc::new(bad),
            Err(ControlError::InvalidConfig(_))
        ));
        let bad = ControllerConfig {
            h: [f64::NAN; 4],
            ..ControllerConfig::default()
        };
        assert!(NdoSmc::new(bad).is_err());
    }

    #[test]
    fn huge_finite_inputs_never_panic() {
        let values = [0.0, 1e-300, -1.0, 3.0, 1e6, -1e150, 1e300, f64::MAX];
        for (n, v) in values.iter().enumerate() {
            for mode in [Mode::TraditionalSmc, Mode::GainScheduledSmc, Mode::Ndosmc] {
                let mut c = NdoSmc::new(ControllerConfig {
                    mode,
                    ..ControllerConfig::default()
                })
                .unwrap();
                c.initialize(0.0, &State::zeros()).unwrap();
                let hover = [0.0, 0.0, 0.0, c.config().airframe.hover_thrust()];
                let _ = c.advance(0.0, 1e-3, hover);
                let x = State::from_fn(|i, _| if (i + n) % 3 == 0 { *v } else { -0.5 * v });
                c.set_measurement(&x);
                let _ = c.advance(c.time(), 1e-3, hover);
                if let Ok(out) = c.output(c.time()) {
                    assert!(out.u.iter().all(|u| u.is_finite()));
                }
            }
        }
    }

    #[test]
    fn modes_and_indices() {
        for &mode in Mode::ALL {
            assert_eq!(Mode::from_value(mode.value()), Some(mode));
        }
        assert_eq!(Mode::from_value(Mode::ALL.len() as i32), None);
        assert!(ControllerConfig::default().validate().is_ok());
        assert!(ControllerConfig::paper().validate().is_ok());
    }

    #[test]
    fn a_weak_rotor_is_cancelled_as_its_thrust_changes() {
        // A rotor that gives 10 % less thrust takes a quarter of that from the collective
        // as a pitch moment, so the moment follows the thrust, which follows the vehicle's
        // varying mass (eq. 38: 7 % at 1 rad/s). An additive estimate lags it by 1/g and
        // leaves a pitch error of about 3e-5 rad; one per unit of thrust cancels it.
        let config = ControllerConfig {
            use_external_reference: true,
            ..ControllerConfig::default()
        };
        let mut c = NdoSmc::new(config).unwrap();
        c.initialize(0.0, &hover_state()).unwrap();
        c.set_external_reference(&ReferenceSample {
            value: [0.0, 0.0, 0.0, 2.0],
            ..ReferenceSample::default()
        });
        let plant = Plant {
            disturbance: crate::physics::DisturbanceProfile {
                enabled: false,
                ..Default::default()
            },
            ..Plant::default()
        };
        let (step, mut x, mut worst) = (1e-3, hover_state(), 0.0_f64);
        for k in 0..6000 {
            let t = c.time();
            c.set_measurement(&x);
            let u = c.output(t).unwrap().u;
            let weak = [u[0], u[1] - 0.025 * u[3], u[2], u[3]];
            x = plant.advance(&x, t, step, &weak, &[0.0; 4]);
            c.advance(t, step, u).unwrap();
            if k >= 3000 {
                worst = worst.max(x[position_index(1)].abs());
            }
        }
        assert!(worst < 1e-8, "pitch error {worst:e} rad");
    }

    #[test]
    fn external_reference_is_tracked() {
        let config = ControllerConfig {
            use_external_reference: true,
            ..ControllerConfig::default()
        };
        let mut c = NdoSmc::new(config).unwrap();
        c.initialize(0.0, &hover_state()).unwrap();
        let target = ReferenceSample {
            value: [0.05, -0.05, 0.1, 2.5],
            ..ReferenceSample::default()
        };
        c.set_external_reference(&target);
        let plant = Plant {
            disturbance: crate::physics::DisturbanceProfile {
                enabled: false,
                ..Default::default()
            },
            ..Plant::default()
        };
        let mut x = hover_state();
        run(&mut c, &plant, &mut x, 4000, 1e-3);
        for i in 0..4 {
            assert!(
                (x[position_index(i)] - target.value[i]).abs() < 1e-4,
                "channel {i}: {}",
                x[position_index(i)]
            );
        }
        // The reference in use is the shaped one, which has reached the set-point.
        let in_use = c.output(c.time()).unwrap().reference;
        for i in 0..4 {
            assert!(
                (in_use.value[i] - target.value[i]).abs() < 1e-4,
                "{in_use:?}"
            );
        }
    }
}
