//! Sliding-mode building blocks: switching laws, the reaching-law tracking controller of
//! eq. 13, and the state-dependent switching gain `K(x)` of the actual-system law.

use super::ControlError;
use super::modes::SwitchingLaw;
use super::reference::ReferenceSample;
use crate::physics::quadrotor::as_array;
use crate::physics::{Airframe, N_CHANNELS, State, position_index, rate_index};

/// Smallest `|cos(phi)*cos(theta)|` for which the thrust is inverted; below it the
/// altitude channel has (almost) no control authority and the law reports an error.
pub const MIN_THRUST_PROJECTION: f64 = 1e-6;

impl SwitchingLaw {
    /// `sgn(sigma)` or `sat(sigma / width)`.
    pub fn apply(self, sigma: f64, width: f64) -> f64 {
        match self {
            Self::BoundaryLayer if width > 0.0 => saturation(sigma / width),
            _ => sign(sigma),
        }
    }
}

/// `sgn(x)` with `sgn(0) = 0` (so an exact equilibrium is not kicked).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `sat(x) = clamp(x, -1, 1)`.
pub fn saturation(x: f64) -> f64 {
    x.clamp(-1.0, 1.0)
}

/// Gains of the reaching-law tracking controller (eq. 10-13), per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingGains {
    /// Surface slope `c` in `s = c*e + e'`.
    pub c: [f64; 4],
    /// Proportional reaching gain `k` of `s' = -k*s - eta*sgn(s)`.
    pub k: [f64; 4],
    /// Switching reaching gain `eta`.
    pub eta: [f64; 4],
    /// Realisation of `sgn`.
    pub law: SwitchingLaw,
    /// Boundary-layer widths on `s` (used by [`SwitchingLaw::BoundaryLayer`]).
    pub width: [f64; 4],
}

/// Output of [`tracking_control`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingControl {
    /// Control inputs `U1..U4` (N).
    pub u: [f64; 4],
    /// Sliding variables `s_i = c_i*e_i + (r_i - ref_i')`.
    pub s: [f64; 4],
}

/// Eq. 13 for the model `p' = r`, `r' = F(x) + B(x)*u` of `airframe` at state `x`:
/// `u = B(x)^-1 * (-c*(r - ref') - F(x) + ref'' - k*s - eta*sgn(s))`, which gives
/// `s' = -k*s - eta*sgn(s)`. Channels flagged in `sliding` are on `s = 0` by construction
/// (see [`crate::control::nominal`]); there `sgn(s)` takes its equivalent value 0.
pub fn tracking_control(
    airframe: &Airframe,
    x: &State,
    reference: &ReferenceSample,
    gains: &TrackingGains,
    sliding: &[bool; 4],
) -> Result<TrackingControl, ControlError> {
    let drift = airframe.drift(x);
    let input_gain = checked_input_gain(airframe, x)?;
    let x = as_array(x);
    let mut u = [0.0; 4];
    let mut s = [0.0; 4];
    for i in 0..N_CHANNELS {
        let e = x[position_index(i)] - reference.value[i];
        let e_rate = x[rate_index(i)] - reference.rate[i];
        s[i] = if sliding[i] {
            0.0
        } else {
            gains.c[i] * e + e_rate
        };
        let accel = -gains.c[i] * e_rate - drift[i] + reference.accel[i]
            - gains.k[i] * s[i]
            - gains.eta[i] * gains.law.apply(s[i], gains.width[i]);
        u[i] = accel / input_gain[i];
    }
    Ok(TrackingControl { u, s })
}

/// `B(x)` of `airframe`, or an error when the thrust projection is (nearly) singular.
pub fn checked_input_gain(airframe: &Airframe, x: &State) -> Result<[f64; 4], ControlError> {
    let projection = crate::physics::quadrotor::thrust_projection(x);
    if projection.abs() >= MIN_THRUST_PROJECTION {
        Ok(airframe.input_gain(x))
    } else {
        Err(ControlError::ThrustProjectionSingular { projection })
    }
}

/// The robust reaching term `K*sgn(delta) + lambda*delta` of the actual-system law, with
/// `sgn` realised by `law`.
///
/// For the boundary layer the width is `max(width, K / max_slope)`: the slope `K/width`
/// inside the layer never exceeds `max_slope` even when the scheduled gain `K(x)` grows
/// (Slotine's balance condition used as a floor; `max_slope <= 0` disables it).
///
/// The sampled loop is stable only while its linear gain `lambda + K/width` stays below
/// about `1/T` for a communication step `T`. When that gain exceeds `gain_cap > 0`, both
/// `lambda` and the slope are scaled down to `gain_cap` (the layer widens; `K`, the level
/// outside the layer, is kept). `gain_cap <= 0` or infinite disables the cap.
pub fn reaching_term(
    law: SwitchingLaw,
    gain: f64,
    lambda: f64,
    delta: f64,
    width: f64,
    max_slope: f64,
    gain_cap: f64,
) -> f64 {
    let width = if max_slope > 0.0 {
        width.max(gain / max_slope)
    } else {
        width
    };
    let in_layer = law == SwitchingLaw::BoundaryLayer && width > 0.0;
    let slope = if in_layer { gain / width } else { 0.0 };
    let linear_gain = lambda + slope;
    let scale = if gain_cap > 0.0 && linear_gain > gain_cap {
        gain_cap / linear_gain
    } else {
        1.0
    };
    let switching = if in_layer {
        gain * saturation(scale * delta / width)
    } else {
        gain * sign(delta)
    };
    scale * lambda * delta + switching
}

/// Bounds of what the actual-system law cannot cancel, the inputs of the gain scheduling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UncertaintyBounds {
    /// Relative bounds of `Ixx, Iyy, Izz, m` around the controller's nominal values
    /// (fractions, each in `[0, 1)`); eq. 38 with `alpha = (1, 5, 3, 7)` % needs
    /// `(0.01, 0.05, 0.03, 0.07)`.
    pub parameter_relative: [f64; 4],
    /// Bound `d~*` of the observer error `|d - d_hat|` per channel.
    pub observer_error: [f64; 4],
    /// Bound `d*` of the mismatched disturbance (used without the observer).
    pub mismatched: [f64; 4],
    /// Bound `D*` of the matched disturbance.
    pub matched: [f64; 4],
    /// Margin `epsilon` added to `K(x)`.
    pub epsilon: [f64; 4],
}

/// The state-dependent switching gain `K(x)` (gain scheduling).
///
/// Substituting the actual-system law into `delta'` leaves, with `beta = B/B_n - 1`,
///
/// ```text
/// delta' = (c + h)*(d - d_hat) + (F - F_n)(x) + beta*Q + D - (1 + beta)*(K*sgn(delta) + lambda*delta)
/// ```
///
/// where `Q = B_n(x)*u_eq` is the part of the law without the switching and linear terms.
/// Sliding is enforced when `(1 - beta*) K >= |(c+h) d~| + |F - F_n| + beta* |Q| + D*`, so
///
/// ```text
/// K(x) = ((c + h)*d~* + dF*(x) + beta* |Q| + D*) / (1 - beta*) + epsilon
/// ```
///
/// with `dF*(x) = |da1| |dtheta dpsi| + |da2| |dtheta omega_r|` (roll, likewise pitch and
/// yaw, 0 for altitude) and `|da_j|`, `beta*` the worst cases over the parameter box.
/// Without the observer the first term is `c*d*`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainSchedule {
    /// `beta*_i`: worst relative error of the input gain `b_i`.
    pub input_gain_bound: [f64; 4],
    /// Worst `|a_j - a_jn|`, `j = 1..5`.
    pub drift_coefficient_bound: [f64; 5],
    /// The nominal relative rotor speed used in the gyroscopic terms.
    pub omega_r: f64,
    /// The bounds the schedule was built from.
    pub bounds: UncertaintyBounds,
}

impl GainSchedule {
    /// Precomputes the worst cases over the 16 corners of the box
    /// `Ixx, Iyy, Izz, m in nominal*(1 +- parameter_relative)`. The coefficients are ratios
    /// of affine functions of the parameters, so their extremes lie on corners.
    pub fn new(nominal: &Airframe, bounds: &UncertaintyBounds) -> Result<Self, ControlError> {
        if !nominal.is_physical() {
            return Err(ControlError::InvalidConfig("nominal airframe"));
        }
        if !bounds
            .parameter_relative
            .iter()
            .all(|r| (0.0..1.0).contains(r))
        {
            return Err(ControlError::InvalidConfig(
                "parameter_relative (each in [0, 1))",
            ));
        }
        let other = [
            bounds.observer_error,
            bounds.mismatched,
            bounds.matched,
            bounds.epsilon,
        ];
        if !other.iter().flatten().all(|v| v.is_finite() && *v >= 0.0) {
            return Err(ControlError::InvalidConfig(
                "uncertainty bounds (finite, >= 0)",
            ));
        }
        let a_nominal = nominal.drift_coefficients();
        let b_nominal = nominal.input_coefficients();
        let mut drift_coefficient_bound = [0.0; 5];
        let mut input_gain_bound = [0.0; 4];
        let rel = bounds.parameter_relative;
        for corner in 0..16u32 {
            let scale = |bit: u32, r: f64| {
                if corner & (1 << bit) == 0 {
                    1.0 - r
                } else {
                    1.0 + r
                }
            };
            let a = Airframe {
                ixx: nominal.ixx * scale(0, rel[0]),
                iyy: nominal.iyy * scale(1, rel[1]),
                izz: nominal.izz * scale(2, rel[2]),
                m: nominal.m * scale(3, rel[3]),
                ..*nominal
            };
            for (bound, (now, nom)) in drift_coefficient_bound
                .iter_mut()
                .zip(a.drift_coefficients().iter().zip(&a_nominal))
            {
                *bound = f64::max(*bound, (now - nom).abs());
            }
            for (bound, (now, nom)) in input_gain_bound
                .iter_mut()
                .zip(a.input_coefficients().iter().zip(&b_nominal))
            {
                *bound = f64::max(*bound, (now / nom - 1.0).abs());
            }
        }
        if input_gain_bound.iter().any(|b| *b >= 1.0) {
            return Err(ControlError::InvalidConfig(
                "parameter_relative: input gain may change sign",
            ));
        }
        Ok(Self {
            input_gain_bound,
            drift_coefficient_bound,
            omega_r: nominal.omega_r,
            bounds: *bounds,
        })
    }

    /// `dF*_i(x)`: bound of `|F_i(x) - F_ni(x)|` at state `x`.
    pub fn drift_bound(&self, x: &State) -> [f64; 4] {
        let [da1, da2, da3, da4, da5] = self.drift_coefficient_bound;
        let x = as_array(x);
        let (dphi, dtheta, dpsi) = (x[1].abs(), x[3].abs(), x[5].abs());
        let w = self.omega_r.abs();
        [
            da1 * dtheta * dpsi + da2 * dtheta * w,
            da3 * dphi * dpsi + da4 * dphi * w,
            da5 * dphi * dtheta,
            0.0,
        ]
    }

    /// `K(x)` for the equivalent input `Q = B_n(x)*u_eq` at plant state `x`, where
    /// `disturbance_term` is `(c + h)*d~*` with the observer or `c*d*` without it.
    pub fn gain(&self, x: &State, equivalent: &[f64; 4], disturbance_term: &[f64; 4]) -> [f64; 4] {
        let drift = self.drift_bound(x);
        std::array::from_fn(|i| {
            let beta = self.input_gain_bound[i];
            let uncovered = disturbance_term[i]
                + drift[i]
                + beta * equivalent[i].abs()
                + self.bounds.matched[i];
            uncovered / (1.0 - beta) + self.bounds.epsilon[i]
        })
    }
}

/// The plant's loop gain over the nominal model's that [`loop_bandwidth`] leaves margin for
/// when nothing is known of it: a plant inertia (or mass) half the nominal one.
pub const UNKNOWN_GAIN_MARGIN: f64 = 2.0;

/// The largest crossover frequency `w` (rad/s) that the actual-system loop may have with a
/// communication step `step` (s), `latency_margin` samples of measurement delay it does not
/// know of, an actuator lag `actuator_lag` (s, first order), and a plant whose loop gain
/// may be up to `gain_margin` times the nominal model's.
///
/// Each channel is a double integrator under a PD law (`delta = c*e + e'`, reaching gain
/// `lambda`): its crossover is about `c + lambda`, where the PD leads by about 77 degrees
/// when `c = w/3` and `lambda = 2w/3`. The loop delay `D = step*(1/2 + latency_margin)` (the
/// hold, and the latency; the step's own delay is predicted away) and the lag cost
/// `w*D + atan(w*tau)` of phase. The rule keeps that cost at most 0.85 rad at `gain_margin`
/// times the crossover, so that a plant gain that much larger than the nominal one (which
/// moves the crossover there) still leaves some margin: with [`UNKNOWN_GAIN_MARGIN`], a
/// plant inertia half the nominal one leaves about 25 degrees (1 rad was measured to
/// oscillate at a 10 ms step with 2 samples of latency and half the inertia: the motors'
/// saturation and the sampled law cost more phase than the first-order picture). 0 or a
/// non-finite step: no limit.
pub fn loop_bandwidth(step: f64, latency_margin: f64, actuator_lag: f64, gain_margin: f64) -> f64 {
    let delay = step * (0.5 + latency_margin.max(0.0));
    let tau = actuator_lag.max(0.0);
    if !(delay.is_finite() && tau.is_finite()) || (delay <= 0.0 && tau <= 0.0) {
        return f64::INFINITY;
    }
    const BUDGET: f64 = 0.85;
    let margin = gain_margin.max(1.0);
    let cost = |w: f64| margin * w * delay + (margin * w * tau).atan();
    // Without a delay the lag alone costs less than pi/2: the cost is monotonic, so bisect.
    let (mut lo, mut hi) = (0.0, 1.0);
    while cost(hi) < BUDGET {
        hi *= 2.0;
        if hi > 1e9 {
            return f64::INFINITY;
        }
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if cost(mid) < BUDGET {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

/// The actual-system surface's position term and its slope, `(f(e), f'(e))`, for a surface
/// slope `c` (1/s) and a braking acceleration `a` the actuators can give: `c*e` within
/// `|e| <= a/(2c^2)`, beyond it the time-optimal switching curve `sqrt(2a|e|) - a/(2c)`
/// (sign of `e`), which meets the line with the same value and slope (Workman's proximate
/// time-optimal servo). On `delta = 0` the error then returns at the speed from which `a`
/// can still stop it, where the line asks for `c*|e|`, which no braking within `a` can
/// undo in time: a saturated return overshoots, and the error rings at the authority's
/// pace. An infinite or non-positive `a`, or `c` not positive, keeps the line.
pub fn braking_surface(c: f64, a: f64, e: f64) -> (f64, f64) {
    if !(a.is_finite() && a > 0.0 && c > 0.0) || e.abs() <= a / (2.0 * c * c) {
        return (c * e, c);
    }
    let root = (2.0 * a * e.abs()).sqrt();
    (e.signum() * (root - a / (2.0 * c)), a / root)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::spec::FmiEnumeration;
    use crate::physics::InertiaVariation;

    #[test]
    fn the_braking_surface_meets_its_line_and_stops_within_the_authority() {
        let (c, a) = (20.0, 8.0);
        let edge = a / (2.0 * c * c);
        for e in [0.0, 1e-4, -1e-4, edge, -edge] {
            assert_eq!(braking_surface(c, a, e), (c * e, c));
        }
        // Continuous in value and slope at the edge.
        let (f, slope) = braking_surface(c, a, edge * (1.0 + 1e-9));
        assert!((f - c * edge).abs() < 1e-9 && (slope - c).abs() < 1e-6);
        // Beyond it, the speed asked at `e` is the one `a` stops within `|e|` (less the
        // offset that joins the line), and the slope is its derivative.
        for e in [0.05, -0.2, 3.0] {
            let (f, slope) = braking_surface(c, a, e);
            let stopping_speed = (2.0 * a * e.abs()).sqrt();
            assert!((f.abs() - (stopping_speed - a / (2.0 * c))).abs() < 1e-12);
            assert_eq!(f.signum(), e.signum());
            let h = 1e-6;
            let numeric =
                (braking_surface(c, a, e + h).0 - braking_surface(c, a, e - h).0) / (2.0 * h);
            assert!((numeric - slope).abs() < 1e-6 * slope.max(1.0));
            assert!(f.abs() < c * e.abs() && slope < c);
        }
        // Without a finite authority the line.
        for a in [f64::INFINITY, 0.0, -1.0, f64::NAN] {
            assert_eq!(braking_surface(c, a, 0.3), (c * 0.3, c));
        }
    }

    #[test]
    fn loop_bandwidth_solves_the_phase_budget() {
        // Delay alone: margin * w * D = 0.85; lag alone: atan(margin * w * tau) = 0.85.
        for margin in [1.0, 1.25, UNKNOWN_GAIN_MARGIN] {
            let w = loop_bandwidth(1e-3, 2.0, 0.0, margin);
            assert!((w - 0.85 / (margin * 2.5e-3)).abs() < 1e-9 * w, "{w}");
            let w = loop_bandwidth(0.0, 0.0, 0.01, margin);
            assert!(
                (w - 0.85_f64.tan() / (margin * 0.01)).abs() < 1e-9 * w,
                "{w}"
            );
        }
        // Less margin, a higher crossover; a margin below 1 counts as 1.
        assert!(loop_bandwidth(5e-3, 2.0, 0.01, 1.25) > loop_bandwidth(5e-3, 2.0, 0.01, 2.0));
        assert_eq!(
            loop_bandwidth(5e-3, 2.0, 0.01, 0.5),
            loop_bandwidth(5e-3, 2.0, 0.01, 1.0)
        );
        assert_eq!(loop_bandwidth(0.0, 2.0, 0.0, 2.0), f64::INFINITY);
    }

    #[test]
    fn switching_laws() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-3.0), -1.0);
        assert_eq!(SwitchingLaw::Sign.apply(1e-9, 0.1), 1.0);
        assert_eq!(SwitchingLaw::BoundaryLayer.apply(0.05, 0.1), 0.5);
        assert_eq!(SwitchingLaw::BoundaryLayer.apply(-3.0, 0.1), -1.0);
        assert_eq!(SwitchingLaw::BoundaryLayer.apply(0.05, 0.0), 1.0);
        for &law in SwitchingLaw::ALL {
            assert_eq!(SwitchingLaw::from_value(law.value()), Some(law));
        }
        assert_eq!(SwitchingLaw::from_value(7), None);
        // The slope floor widens the layer when the gain is large: slope 100, not 1000.
        let term = reaching_term(
            SwitchingLaw::BoundaryLayer,
            10.0,
            0.0,
            0.01,
            0.01,
            100.0,
            0.0,
        );
        assert!((term - 1.0).abs() < 1e-15);
        assert_eq!(
            reaching_term(
                SwitchingLaw::BoundaryLayer,
                1.0,
                0.0,
                0.01,
                0.01,
                100.0,
                0.0
            ),
            1.0
        );
        // Linear part plus the layer: 50*0.001 + 1*0.001/0.01.
        let term = reaching_term(
            SwitchingLaw::BoundaryLayer,
            1.0,
            50.0,
            0.001,
            0.01,
            0.0,
            0.0,
        );
        assert!((term - 0.15).abs() < 1e-15);
        // The cap scales lambda and the slope together: gain 150 capped to 75.
        let capped = reaching_term(
            SwitchingLaw::BoundaryLayer,
            1.0,
            50.0,
            0.001,
            0.01,
            0.0,
            75.0,
        );
        assert!((capped - 0.075).abs() < 1e-15);
        // Outside the layer the level K is kept.
        assert_eq!(
            reaching_term(SwitchingLaw::Sign, 2.0, 0.0, -5.0, 0.0, 0.0, 1.0),
            -2.0
        );
    }

    #[test]
    fn tracking_control_gives_the_reaching_law() {
        // With the law applied to its own model, s' = -k s - eta sgn(s) exactly.
        let airframe = Airframe {
            omega_r: 5.0,
            ..Airframe::default()
        };
        let gains = TrackingGains {
            c: [20.0, 14.0, 14.0, 14.0],
            k: [3.0; 4],
            eta: [2.0, 1.0, 1.8, 2.0],
            law: SwitchingLaw::Sign,
            width: [0.0; 4],
        };
        let x = State::from_column_slice(&[0.1, 0.2, -0.1, 0.3, 0.05, -0.4, 1.0, 0.5]);
        let reference = ReferenceSample {
            value: [0.0, 0.1, 0.2, 2.0],
            rate: [0.1; 4],
            accel: [0.3; 4],
        };
        let control = tracking_control(&airframe, &x, &reference, &gains, &[false; 4]).unwrap();
        let dx = crate::physics::derivative(&airframe, &x, &control.u, &[0.0; 4], &[0.0; 4]);
        for i in 0..4 {
            let s_rate = gains.c[i] * (dx[position_index(i)] - reference.rate[i])
                + dx[rate_index(i)]
                - reference.accel[i];
            let want = -gains.k[i] * control.s[i] - gains.eta[i] * sign(control.s[i]);
            assert!(
                (s_rate - want).abs() < 1e-9,
                "channel {i}: {s_rate} vs {want}"
            );
        }
        let upside_down = State::from_column_slice(&[
            std::f64::consts::FRAC_PI_2,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ]);
        assert!(matches!(
            tracking_control(&airframe, &upside_down, &reference, &gains, &[false; 4]),
            Err(ControlError::ThrustProjectionSingular { .. })
        ));
    }

    fn bounds() -> UncertaintyBounds {
        UncertaintyBounds {
            parameter_relative: [0.01, 0.05, 0.03, 0.07],
            observer_error: [0.0; 4],
            mismatched: [0.0; 4],
            matched: [0.0; 4],
            epsilon: [0.0; 4],
        }
    }

    #[test]
    fn scheduled_gain_covers_the_actual_mismatch_of_eq_38() {
        let nominal = Airframe {
            omega_r: 30.0,
            ..Airframe::default()
        };
        let schedule = GainSchedule::new(&nominal, &bounds()).unwrap();
        // b4 = 1/m with m within +-7 %: the worst relative error is 0.07/0.93.
        assert!((schedule.input_gain_bound[3] - 0.07 / 0.93).abs() < 1e-12);
        let variation = InertiaVariation::default();
        let mut worst_margin = f64::INFINITY;
        for step in 0..200 {
            let t = step as f64 * 0.0317;
            let actual = variation.airframe_at(&nominal, t);
            let x = State::from_column_slice(&[
                0.2,
                3.0 * t.sin(),
                -0.1,
                -2.0,
                0.3,
                4.0 * t.cos(),
                1.0,
                0.0,
            ]);
            let q = [0.5 * t.cos(), -0.7, 1.2, 9.81 + t];
            let k = schedule.gain(&x, &q, &[0.0; 4]);
            let (f, f_n) = (actual.drift(&x), nominal.drift(&x));
            let (b, b_n) = (actual.input_gain(&x), nominal.input_gain(&x));
            for i in 0..4 {
                let beta = b[i] / b_n[i] - 1.0;
                let uncovered = (f[i] - f_n[i]).abs() + beta.abs() * q[i].abs();
                // Sliding requires (1 + beta) K >= uncovered.
                worst_margin = worst_margin.min((1.0 + beta) * k[i] - uncovered);
            }
        }
        assert!(worst_margin >= -1e-12, "margin {worst_margin}");
    }

    #[test]
    fn scheduled_gain_grows_with_the_state_dependent_terms() {
        let schedule = GainSchedule::new(&Airframe::default(), &bounds()).unwrap();
        let still = State::zeros();
        let spinning = State::from_column_slice(&[0.0, 2.0, 0.0, 3.0, 0.0, 4.0, 0.0, 0.0]);
        let q = [0.1, 0.1, 0.1, 9.81];
        let (k_still, k_spin) = (
            schedule.gain(&still, &q, &[0.0; 4]),
            schedule.gain(&spinning, &q, &[0.0; 4]),
        );
        for i in 0..3 {
            assert!(k_spin[i] > k_still[i], "channel {i}");
        }
        let k_climb = schedule.gain(&still, &[0.1, 0.1, 0.1, 50.0], &[0.0; 4]);
        assert!(k_climb[3] > k_still[3]);
        let k_obs = schedule.gain(&still, &q, &[1.0; 4]);
        for i in 0..4 {
            let want = 1.0 / (1.0 - schedule.input_gain_bound[i]);
            assert!((k_obs[i] - k_still[i] - want).abs() < 1e-12, "channel {i}");
        }
        assert!(
            GainSchedule::new(
                &Airframe::default(),
                &UncertaintyBounds {
                    parameter_relative: [1.0; 4],
                    ..bounds()
                }
            )
            .is_err()
        );
    }
}
