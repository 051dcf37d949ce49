//! Test rigs for the PID baseline: the closed loop with the rotor-level plant of issue 9's
//! envelope, and the linearised sampled loop of one channel (for stability margins).

use nalgebra::{Complex, DMatrix};

use super::{CascadeConfig, CascadePid};
use crate::control::reference::{ReferenceSample, paper_reference};
use crate::physics::quadrotor::{as_array, from_array};
use crate::physics::rotors::{CommandKind, CommandMap, Motor, Wrench};
use crate::physics::vehicle::{Drive, RotorLevel, VehicleState};
use crate::physics::{
    Airframe, DisturbanceProfile, InertiaVariation, N_STATES, Plant, State, position_index,
    rate_index,
};

/// The rotors' thrust-to-weight ratio of the envelope (nominal airframe).
pub(super) const THRUST_TO_WEIGHT: f64 = 2.5;
/// Motor lag of the envelope: speeding up, slowing down (s).
pub(super) const MOTOR_LAG: (f64, f64) = (0.02, 0.04);

/// One point of the envelope: the communication step (= the plant's sample period), the
/// samples of delay the controller sees (extra sensor latency, plus one for the Jacobi
/// order), and the plant's mass and inertia as multiples of the controller's nominal ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Point {
    pub step: f64,
    pub delay: usize,
    pub mass: f64,
    pub inertia: f64,
}

impl Point {
    pub(super) const NOMINAL: Point = Point {
        step: 1e-3,
        delay: 0,
        mass: 1.0,
        inertia: 1.0,
    };
}

/// The grid of issue 9: steps 1, 2, 5, 10 ms; delay 0..3 samples (latency 0..2, and the
/// Jacobi order's extra step on top of latency 2); mass x0.5, x1, x2; inertia x0.5, x1, x3.
pub(super) fn grid() -> Vec<Point> {
    let mut points = Vec::new();
    for step in [1e-3, 2e-3, 5e-3, 1e-2] {
        for delay in 0..=3 {
            for mass in [0.5, 1.0, 2.0] {
                for inertia in [0.5, 1.0, 3.0] {
                    points.push(Point {
                        step,
                        delay,
                        mass,
                        inertia,
                    });
                }
            }
        }
    }
    points
}

/// What is flown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Flight {
    /// The paper's section 4 from rest on the ground: its reference (z to 2 m, pitch up to
    /// 1 rad), the eq. 37 injection at 6 s, eq. 38 on; 20 s.
    Paper,
    /// Hover at 2 m with the paper's amplitudes `(0.6, 0.5, 1.5, 0.8)` as constant
    /// mismatched disturbances from t = 0; 20 s.
    ConstantDisturbance,
    /// A 2 m altitude step from rest (the envelope's take-off); 15 s.
    AltitudeStep,
    /// A 0.2 rad step on one attitude channel from hover at 2 m; 6 s.
    AttitudeStep(usize),
}

/// Size of [`Flight::AttitudeStep`] (rad).
pub(super) const ATTITUDE_STEP: f64 = 0.2;
/// Size of [`Flight::AltitudeStep`] (m).
pub(super) const ALTITUDE_STEP: f64 = 2.0;
/// The paper's disturbance amplitudes, held constant in [`Flight::ConstantDisturbance`].
pub(super) const CONSTANT_DISTURBANCE: [f64; 4] = [0.6, 0.5, 1.5, 0.8];

impl Flight {
    fn duration(self) -> f64 {
        match self {
            Flight::Paper => 20.0,
            Flight::ConstantDisturbance => 20.0,
            Flight::AltitudeStep => 15.0,
            Flight::AttitudeStep(_) => 6.0,
        }
    }

    fn start(self) -> State {
        let mut x = State::zeros();
        if !matches!(self, Flight::Paper | Flight::AltitudeStep) {
            x[6] = 2.0;
        }
        x
    }

    pub(super) fn reference(self, t: f64) -> ReferenceSample {
        let mut r = ReferenceSample::default();
        match self {
            Flight::Paper => return paper_reference(t),
            Flight::AttitudeStep(channel) => r.value[channel] = ATTITUDE_STEP,
            Flight::ConstantDisturbance | Flight::AltitudeStep => {}
        }
        r.value[3] = 2.0;
        r
    }

    fn plant(self, point: &Point) -> Plant {
        let nominal = Airframe::default();
        let airframe = Airframe {
            m: nominal.m * point.mass,
            ixx: nominal.ixx * point.inertia,
            iyy: nominal.iyy * point.inertia,
            izz: nominal.izz * point.inertia,
            ..nominal
        };
        Plant {
            airframe,
            disturbance: DisturbanceProfile {
                enabled: self == Flight::Paper,
                ..DisturbanceProfile::default()
            },
            inertia: InertiaVariation {
                // Off in the steps: eq. 38's 7 % mass wave alone moves z by about 1 cm, which
                // would hide the step response.
                enabled: self == Flight::Paper,
                ..InertiaVariation::default()
            },
            // One RK4 sub-step per millisecond: the fastest closed-loop mode is about
            // 50 rad/s and the motor lag is solved exactly, so 1 ms is accurate and keeps
            // the grid cheap.
            max_step: 1e-3,
        }
    }
}

/// A flown trajectory at the communication points.
pub(super) struct Trace {
    pub t: Vec<f64>,
    pub x: Vec<[f64; N_STATES]>,
    pub reference: Vec<[f64; 4]>,
}

impl Trace {
    /// `p - ref` of `channel` at every point.
    pub(super) fn error(&self, channel: usize) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.t
            .iter()
            .zip(&self.x)
            .zip(&self.reference)
            .map(move |((t, x), r)| {
                let e = x[position_index(channel)] - r[channel];
                (*t, if channel < 3 { super::wrap_angle(e) } else { e })
            })
    }

    /// Max `|p - ref|` over the last `window` seconds.
    pub(super) fn steady_error(&self, channel: usize, window: f64) -> f64 {
        let end = self.t.last().copied().unwrap_or(0.0);
        self.error(channel)
            .filter(|(t, _)| *t >= end - window - 1e-9)
            .map(|(_, e)| e.abs())
            .fold(0.0, f64::max)
    }

    /// Overshoot past `target` (fraction of the step `step`) and the settling time into
    /// `band` (the first time from which `|p - target| <= band` holds to the end; infinite
    /// if it never does).
    pub(super) fn step_response(
        &self,
        channel: usize,
        target: f64,
        step: f64,
        band: f64,
    ) -> (f64, f64) {
        let p = |x: &[f64; N_STATES]| x[position_index(channel)];
        let peak = self
            .x
            .iter()
            .map(|x| (p(x) - target) * step.signum())
            .fold(0.0, f64::max);
        let last_outside = self
            .t
            .iter()
            .zip(&self.x)
            .filter(|(_, x)| (p(x) - target).abs() > band)
            .map(|(t, _)| *t)
            .next_back();
        let settle = match last_outside {
            None => 0.0,
            Some(t) if t >= *self.t.last().unwrap_or(&0.0) => f64::INFINITY,
            Some(t) => t,
        };
        (peak / step.abs(), settle)
    }
}

/// The rotor model of the envelope for the nominal airframe: `+` layout, Table 1's `b`,
/// `d`, thrust commands, the top speed of thrust-to-weight 2.5, the motor lag.
pub(super) fn envelope_rotors() -> RotorLevel {
    let a = Airframe::default();
    let mut rotors = RotorLevel::default();
    rotors.geometry.arm_length = a.l;
    let b = rotors.coefficients.thrust;
    rotors.command = CommandMap {
        kind: CommandKind::Thrust,
        w_max: (THRUST_TO_WEIGHT * a.hover_thrust() / 4.0 / b).sqrt(),
        thrust_factor: b,
        ..CommandMap::default()
    };
    rotors.motor = Motor {
        tau_up: MOTOR_LAG.0,
        tau_down: MOTOR_LAG.1,
    };
    rotors
}

/// Flies `flight` at `point` with the rotor-level plant: the plant samples its state at
/// every communication point, the controller reads the sample `point.delay` steps old,
/// its command goes through the allocator within the rotor limits (thrust first, then
/// tilt, then yaw), the rotors get the allocated thrusts and the controller the applied
/// inputs. An error names the time at which the flight diverged.
pub(super) fn fly(config: &CascadeConfig, point: &Point, flight: Flight) -> Result<Trace, String> {
    let plant = flight.plant(point);
    let rotors = envelope_rotors();
    let mixer = rotors.mixer()?;
    let command = &rotors.command;
    let b = rotors.coefficients.thrust;
    let (f_min, f_max) = (b * command.w_min.powi(2), b * command.w_max.powi(2));
    let l = config.airframe.l;
    let d_ext = if flight == Flight::ConstantDisturbance {
        CONSTANT_DISTURBANCE
    } else {
        [0.0; 4]
    };
    let mut controller = CascadePid::new(*config).map_err(|e| e.to_string())?;
    let x0 = flight.start();
    controller.reset(&x0).map_err(|e| e.to_string())?;
    let mut s = VehicleState {
        x: *as_array(&x0),
        ..VehicleState::default()
    };
    let steps = (flight.duration() / point.step).round() as usize;
    let mut samples: Vec<State> = Vec::with_capacity(steps + 1);
    let mut trace = Trace {
        t: Vec::with_capacity(steps + 1),
        x: Vec::with_capacity(steps + 1),
        reference: Vec::with_capacity(steps + 1),
    };
    // Debugging: print every step from this time on.
    let trace_from: Option<f64> = std::env::var("TRACE_FROM")
        .ok()
        .and_then(|v| v.parse().ok());
    for k in 0..=steps {
        let t = k as f64 * point.step;
        let reference = flight.reference(t);
        trace.t.push(t);
        trace.x.push(s.x);
        trace.reference.push(reference.value);
        if k == steps {
            break;
        }
        samples.push(from_array(s.x));
        let measured = samples[k.saturating_sub(point.delay)];
        let out = controller
            .output(&measured, &reference)
            .map_err(|e| format!("t = {t}: {e}"))?;
        let wanted = Wrench::from_generalized(&out.u, l);
        let (thrusts, applied) = mixer.allocate_within(&wanted, f_min, f_max);
        let applied = applied.to_generalized(l);
        let targets = rotors.targets(&thrusts);
        if k == 0 {
            // The rotors spin at the first command's speeds (as the plant FMU starts).
            s.w = targets;
        }
        let drive = Drive::Rotors {
            rotors: &rotors,
            mixer: &mixer,
            targets,
        };
        s = plant.advance_vehicle(&s, t, point.step, &drive, &d_ext);
        controller
            .advance(&measured, &reference, &applied, point.step)
            .map_err(|e| format!("t = {t}: {e}"))?;
        if trace_from.is_some_and(|from| t >= from) {
            println!("{t:.3} x {:?} u {:?} applied {:?}", s.x, out.u, applied);
        }
        let bounded = s.x.iter().all(|v| v.is_finite())
            && s.x[0].abs() < 3.0
            && s.x[2].abs() < 3.0
            && s.x[6].abs() < 1e4;
        if !bounded {
            return Err(format!("diverged at t = {:.3} s", t + point.step));
        }
    }
    Ok(trace)
}

/// One channel's sampled loop linearised about hover: the plant `p'' = gain*a_m` with
/// `a_m` the commanded acceleration through the first-order lag `tau` (0: none), held over
/// `step`, measured `delay` samples late, closed by [`CascadePid`] itself (so the model is
/// the implementation, not a transcription of it).
#[derive(Clone, Copy, Debug)]
pub(super) struct LinearLoop {
    pub channel: usize,
    pub step: f64,
    pub delay: usize,
    pub gain: f64,
    pub tau: f64,
}

impl LinearLoop {
    /// `[p, r, a_m]`, the delayed samples `(p, r)` oldest first, then the controller's
    /// outer and inner integrals, previous rate and filtered derivative of the channel.
    pub(super) fn dimension(&self) -> usize {
        3 + 2 * self.delay + 4
    }

    /// The state one step after `v`, reference zero.
    pub(super) fn step_map(&self, config: &CascadeConfig, v: &[f64]) -> Vec<f64> {
        let (ch, n, h) = (self.channel, self.delay, self.step);
        let c = 3 + 2 * n;
        let mut controller = CascadePid {
            config: *config,
            outer_integral: [0.0; 4],
            inner_integral: [0.0; 4],
            previous_rate: [0.0; 4],
            rate_derivative: [0.0; 4],
            previous_step: h,
        };
        controller.outer_integral[ch] = v[c];
        controller.inner_integral[ch] = v[c + 1];
        controller.previous_rate[ch] = v[c + 2];
        controller.rate_derivative[ch] = v[c + 3];
        let (p_seen, r_seen) = if n == 0 { (v[0], v[1]) } else { (v[3], v[4]) };
        let mut x = State::zeros();
        x[position_index(ch)] = p_seen;
        x[rate_index(ch)] = r_seen;
        let reference = ReferenceSample::default();
        let out = controller
            .output(&x, &reference)
            .expect("finite linear state");
        controller
            .advance(&x, &reference, &out.u, h)
            .expect("finite linear state");
        let target = self.gain * out.acceleration[ch];
        let (p, r, a) = (v[0], v[1], v[2]);
        // The exact solution over h of p' = r, r' = a_m, a_m' = (target - a_m)/tau.
        let (p1, r1, a1) = if self.tau > 0.0 {
            let tau = self.tau;
            let decay = (-h / tau).exp();
            let gap = a - target;
            (
                p + r * h + 0.5 * target * h * h + gap * tau * (h - tau * (1.0 - decay)),
                r + target * h + gap * tau * (1.0 - decay),
                target + gap * decay,
            )
        } else {
            (p + r * h + 0.5 * target * h * h, r + target * h, target)
        };
        let mut next = vec![0.0; self.dimension()];
        next[..3].copy_from_slice(&[p1, r1, a1]);
        if n > 0 {
            // Shift the delay line: drop the oldest sample, append this step's.
            next[3..3 + 2 * (n - 1)].copy_from_slice(&v[5..3 + 2 * n]);
            next[3 + 2 * (n - 1)] = p;
            next[4 + 2 * (n - 1)] = r;
        }
        next[c] = controller.outer_integral[ch];
        next[c + 1] = controller.inner_integral[ch];
        next[c + 2] = controller.previous_rate[ch];
        next[c + 3] = controller.rate_derivative[ch];
        next
    }

    /// The closed-loop matrix, column `j` the image of the unit vector `j` (the map is
    /// linear: no limit is reached by unit states, and the law has no offset at zero).
    pub(super) fn matrix(&self, config: &CascadeConfig) -> DMatrix<f64> {
        let n = self.dimension();
        let mut m = DMatrix::zeros(n, n);
        for j in 0..n {
            let mut v = vec![0.0; n];
            // A small state keeps every limit inactive; the map is linear below them.
            v[j] = 1e-6;
            let image = self.step_map(config, &v);
            for (i, value) in image.iter().enumerate() {
                m[(i, j)] = value * 1e6;
            }
        }
        m
    }

    /// The largest eigenvalue magnitude of [`Self::matrix`]: below 1 is stable.
    pub(super) fn spectral_radius(&self, config: &CascadeConfig) -> f64 {
        self.matrix(config)
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max)
    }

    /// The smallest damping ratio `-Re(s)/|s|` of the closed-loop poles, `s = ln(z)/T`
    /// (poles at the origin, the delay line's, are infinitely fast and skipped).
    pub(super) fn min_damping(&self, config: &CascadeConfig) -> f64 {
        self.matrix(config)
            .complex_eigenvalues()
            .iter()
            .filter(|z| z.norm() > 1e-9)
            .map(|z| {
                let s = z.ln() / self.step;
                -s.re / s.norm()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The amplitude ratio `|p/d|` of the sampled loop's steady response to a sinusoidal
    /// mismatched disturbance `p' = r + d` of angular frequency `omega` (rad/s), `d` held
    /// over each step: `|e_p^T (z I - M)^-1 b|` at `z = exp(j omega T)` with `b` the effect
    /// of a unit `d` over one step (`p += T`).
    pub(super) fn disturbance_gain(&self, config: &CascadeConfig, omega: f64) -> f64 {
        let m = self.matrix(config).map(|v| Complex::new(v, 0.0));
        let n = m.nrows();
        let z = Complex::from_polar(1.0, omega * self.step);
        let a = DMatrix::<Complex<f64>>::identity(n, n) * z - m;
        let mut b = DMatrix::<Complex<f64>>::zeros(n, 1);
        b[(0, 0)] = Complex::new(self.step, 0.0);
        a.lu().solve(&b).map_or(f64::INFINITY, |x| x[(0, 0)].norm())
    }

    /// The range of plant gains `[low, high]` around `self.gain` for which the loop stays
    /// stable (bisection on the spectral radius; `self.gain` itself must be stable, else
    /// `None`). The ratios `high/gain_max` and `gain_min/low` over a grid are its gain
    /// margins.
    pub(super) fn stable_gain_range(&self, config: &CascadeConfig) -> Option<(f64, f64)> {
        let stable = |g: f64| LinearLoop { gain: g, ..*self }.spectral_radius(config) < 1.0;
        if !stable(self.gain) {
            return None;
        }
        let edge = |mut inside: f64, mut outside: f64| {
            if stable(outside) {
                return outside;
            }
            for _ in 0..40 {
                let mid = (inside * outside).sqrt();
                if stable(mid) {
                    inside = mid;
                } else {
                    outside = mid;
                }
            }
            inside
        };
        Some((
            edge(self.gain, self.gain * 1e-3),
            edge(self.gain, self.gain * 1e3),
        ))
    }
}
