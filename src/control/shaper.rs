//! The reference shaper: a step set-point (or any reference) turned into a trajectory with a
//! value, a rate and an acceleration that the vehicle can follow.
//!
//! Per channel the shaped reference `y` chases the raw reference `r` with a rate set-point
//! that does not overshoot:
//!
//! ```text
//! v_des = r' + sgn(e) * min(w*|e|, sqrt(2*a_max*|e|), v_max)      e = r - y
//! a     = clamp(r'' + 4w*(v_des - y'), -a_max, a_max)
//! ```
//!
//! Unsaturated, `e'' + 4w e' + 4w^2 e = 0`: critically damped at `2w`, so a step settles
//! without overshoot and a smooth reference is tracked exactly once reached (`a = r''`).
//! The square-root branch brakes in time for the acceleration limit, the rate limit keeps
//! the climb rate. The acceleration is held over each step (the nominal model's reference
//! is quadratic over a step), and chosen so that the rate stays within `v_max`.

use crate::physics::N_CHANNELS;

use super::reference::ReferenceSample;

/// Limits and speed of the shaper, per channel (roll, pitch, yaw, altitude).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaperLimits {
    /// `w` (rad/s): the shaped reference settles critically damped at `2w`.
    pub frequency: [f64; 4],
    /// Largest rate (rad/s; m/s).
    pub rate_max: [f64; 4],
    /// Largest acceleration (rad/s2; m/s2).
    pub accel_max: [f64; 4],
}

impl ShaperLimits {
    /// Whether every limit is finite and positive.
    pub fn is_valid(&self) -> bool {
        self.frequency
            .iter()
            .chain(&self.rate_max)
            .chain(&self.accel_max)
            .all(|v| v.is_finite() && *v > 0.0)
    }
}

/// The shaped reference's value and rate per channel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Shaper {
    /// Shaped values.
    pub value: [f64; 4],
    /// Shaped rates.
    pub rate: [f64; 4],
}

impl Shaper {
    /// A shaper at rest at the given values and rates (the vehicle's state at the start).
    pub fn at(value: [f64; 4], rate: [f64; 4]) -> Self {
        Self { value, rate }
    }

    /// The shaped reference now, towards `raw`, with the acceleration held over the next
    /// `step` s (`step = 0`: no step known yet, the rate limit is not looked ahead).
    pub fn sample(
        &self,
        raw: &ReferenceSample,
        limits: &ShaperLimits,
        step: f64,
    ) -> ReferenceSample {
        self.sample_with_rise_limit(raw, limits, &limits.accel_max, step)
    }

    /// [`Self::sample`] with the positive acceleration of each channel limited to
    /// `rise_max` (at most `limits.accel_max`, which stays the limit of the negative one).
    ///
    /// Why: a vehicle's climb is limited by its rotors' thrust margin, which may be small
    /// (a heavy vehicle) and is only known as an estimate that changes in flight, while it
    /// stops a climb with gravity. Braking a climb with the climb's limit made the shaped
    /// height overshoot by metres once the estimate had lowered the limit after the rate had
    /// built up (measured: a 2x-heavy vehicle under sensor noise, the shaped 2 m set-point
    /// swinging between -2.6 and 5.2 m). The square-root branch brakes with the limit on the
    /// braking side.
    pub fn sample_with_rise_limit(
        &self,
        raw: &ReferenceSample,
        limits: &ShaperLimits,
        rise_max: &[f64; 4],
        step: f64,
    ) -> ReferenceSample {
        let mut accel = [0.0; 4];
        #[allow(clippy::needless_range_loop)] // five per-channel arrays at once
        for i in 0..N_CHANNELS {
            let (w, v_max, fall) = (limits.frequency[i], limits.rate_max[i], limits.accel_max[i]);
            let rise = rise_max[i].min(fall);
            let e = raw.value[i] - self.value[i];
            // Approaching from below (e > 0) brakes with a negative acceleration.
            let brake = if e > 0.0 { fall } else { rise };
            let approach = (w * e.abs()).min((2.0 * brake * e.abs()).sqrt()).min(v_max);
            let v_des = raw.rate[i] + approach.copysign(e);
            let mut a = (raw.accel[i] + 4.0 * w * (v_des - self.rate[i])).clamp(-fall, rise);
            if step > 0.0 {
                // The rate at the end of the step within the limit.
                let v_end = (self.rate[i] + step * a)
                    .clamp(-v_max.max(raw.rate[i].abs()), v_max.max(raw.rate[i].abs()));
                a = ((v_end - self.rate[i]) / step).clamp(-fall, rise);
            }
            accel[i] = a;
        }
        ReferenceSample {
            value: self.value,
            rate: self.rate,
            accel,
        }
    }

    /// Moves the shaper over `step` s with the acceleration of `sample` held.
    pub fn advance(&mut self, sample: &ReferenceSample, step: f64) {
        for i in 0..N_CHANNELS {
            self.value[i] += step * self.rate[i] + 0.5 * step * step * sample.accel[i];
            self.rate[i] += step * sample.accel[i];
        }
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // per-channel arrays compared side by side
mod tests {
    use super::*;

    const LIMITS: ShaperLimits = ShaperLimits {
        frequency: [2.0; 4],
        rate_max: [2.0; 4],
        accel_max: [5.0; 4],
    };

    fn fly(
        raw: impl Fn(f64) -> ReferenceSample,
        seconds: f64,
        h: f64,
    ) -> Vec<(f64, ReferenceSample)> {
        let mut shaper = Shaper::at([0.0; 4], [0.0; 4]);
        let mut out = Vec::new();
        let n = (seconds / h).round() as usize;
        for k in 0..n {
            let t = k as f64 * h;
            let s = shaper.sample(&raw(t), &LIMITS, h);
            out.push((t, s));
            shaper.advance(&s, h);
        }
        out
    }

    #[test]
    fn a_step_settles_without_overshoot_within_the_limits() {
        let step = |_t: f64| ReferenceSample {
            value: [0.2, -0.3, 1.0, 2.0],
            ..ReferenceSample::default()
        };
        for h in [1e-3, 1e-2] {
            let path = fly(step, 6.0, h);
            let target = step(0.0).value;
            for (_, s) in &path {
                for i in 0..4 {
                    assert!(s.rate[i].abs() <= LIMITS.rate_max[i] + 1e-12);
                    assert!(s.accel[i].abs() <= LIMITS.accel_max[i] + 1e-12);
                    // No overshoot: the value never passes the target.
                    assert!(
                        s.value[i] * target[i].signum() <= target[i].abs() + 1e-12,
                        "{i}: {}",
                        s.value[i]
                    );
                }
            }
            let last = path.last().unwrap().1;
            for i in 0..4 {
                assert!(
                    (last.value[i] - target[i]).abs() < 1e-3 * target[i].abs(),
                    "{i}: {}",
                    last.value[i]
                );
            }
        }
    }

    #[test]
    fn a_smooth_reference_is_tracked_exactly_once_reached() {
        let wave = |t: f64| ReferenceSample {
            value: [0.1 * t.cos(); 4],
            rate: [-0.1 * t.sin(); 4],
            accel: [-0.1 * t.cos(); 4],
        };
        let path = fly(wave, 10.0, 1e-3);
        let (t, last) = path.last().unwrap();
        let r = wave(*t);
        for i in 0..4 {
            // Holding the acceleration over a 1 ms step lags by about h*jerk/(4w).
            assert!(
                (last.value[i] - r.value[i]).abs() < 1e-6,
                "{}",
                last.value[i] - r.value[i]
            );
            assert!((last.rate[i] - r.rate[i]).abs() < 2e-5);
        }
    }

    #[test]
    fn a_climb_limited_by_a_falling_rise_limit_brakes_without_overshoot() {
        // The rise limit (a thrust margin's estimate) drops from 5 to 0.1 m/s2 once the
        // climb rate has built up: braking is a negative acceleration, within the shaper's
        // own limit, so the height still stops at the set-point.
        let step = |_t: f64| ReferenceSample {
            value: [0.0, 0.0, 0.0, 2.0],
            ..ReferenceSample::default()
        };
        let h = 1e-3;
        let mut shaper = Shaper::at([0.0; 4], [0.0; 4]);
        let mut highest = f64::NEG_INFINITY;
        for k in 0..20_000 {
            let rise = if k < 700 { 5.0 } else { 0.1 };
            let s = shaper.sample_with_rise_limit(&step(0.0), &LIMITS, &[5.0, 5.0, 5.0, rise], h);
            assert!(s.accel[3] <= rise + 1e-12 && s.accel[3] >= -LIMITS.accel_max[3] - 1e-12);
            shaper.advance(&s, h);
            highest = highest.max(shaper.value[3]);
        }
        assert!(highest <= 2.0 + 1e-9, "{highest}");
        assert!((shaper.value[3] - 2.0).abs() < 1e-3, "{}", shaper.value[3]);
        // The same with a symmetric limit of 0.1 from then on overshoots by metres.
        let mut symmetric = Shaper::at([0.0; 4], [0.0; 4]);
        let mut highest = f64::NEG_INFINITY;
        for k in 0..20_000 {
            let a = if k < 700 { 5.0 } else { 0.1 };
            let limits = ShaperLimits {
                accel_max: [5.0, 5.0, 5.0, a],
                ..LIMITS
            };
            let s = symmetric.sample(&step(0.0), &limits, h);
            symmetric.advance(&s, h);
            highest = highest.max(symmetric.value[3]);
        }
        assert!(highest > 3.0, "{highest}");
    }

    #[test]
    fn the_values_follow_the_held_acceleration_exactly() {
        let mut shaper = Shaper::at([0.0; 4], [1.0; 4]);
        let s = ReferenceSample {
            value: shaper.value,
            rate: shaper.rate,
            accel: [2.0; 4],
        };
        shaper.advance(&s, 0.5);
        assert_eq!(shaper.value, [0.5 + 0.25; 4]);
        assert_eq!(shaper.rate, [2.0; 4]);
    }
}
