//! The nonlinear disturbance observer (eq. 24-25), discretised without bias.
//!
//! In continuous time the observer `d_hat = q + h*p`, `q' = -h*(r + d_hat)` gives
//! `d_hat' = h*(d - d_hat)`. Integrating `q'` with the measured rate `r` held over a
//! sampling step is biased once `h*T` is not small, because `p` and `r` are only known at
//! the samples. Between consecutive samples `a`, `b` (interval `T`) the mean disturbance is
//! measured instead,
//!
//! ```text
//! d_meas = (p_b - p_a)/T - (r_a + r_b)/2
//! ```
//!
//! (with the input held over the step `r` is piecewise linear, so the trapezoid is nearly
//! exact), and the estimate takes the exact step of `d_hat' = h*(d_meas - d_hat)`:
//!
//! ```text
//! d_hat_b = d_hat_a + (1 - exp(-h*T))*(d_meas - d_hat_a)
//! ```

use crate::physics::quadrotor::as_array;
use crate::physics::{N_CHANNELS, State, position_index, rate_index};

/// The largest `|d_hat|` (rad/s; m/s): far above any physical kinematic disturbance, so it
/// binds only on implausible samples.
pub const ESTIMATE_LIMIT: f64 = 100.0;

/// One consumed sample and the estimate after it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverPoint {
    /// Controller time at which the sample was consumed (s).
    pub time: f64,
    /// The measured plant state.
    pub sample: State,
    /// `d_hat` after this sample.
    pub estimate: [f64; 4],
}

/// The disturbance observer of the four channels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisturbanceObserver {
    /// Observer gains `h_i` (1/s).
    pub gain: [f64; 4],
    /// The point before the latest update, kept so that a corrected sample at the same
    /// time replaces the latest update instead of adding a zero-length interval.
    pub anchor: Option<ObserverPoint>,
    /// The latest consumed sample.
    pub latest: ObserverPoint,
}

impl DisturbanceObserver {
    /// An observer that starts from `sample` at `time` with `d_hat = 0`.
    pub fn new(gain: [f64; 4], time: f64, sample: &State) -> Self {
        Self {
            gain,
            anchor: None,
            latest: ObserverPoint {
                time,
                sample: *sample,
                estimate: [0.0; 4],
            },
        }
    }

    /// The current estimate `d_hat`.
    pub fn estimate(&self) -> [f64; 4] {
        self.latest.estimate
    }

    /// Whether `sample` differs bitwise from the latest consumed sample.
    pub fn is_new(&self, sample: &State) -> bool {
        as_array(&self.latest.sample)
            .iter()
            .zip(as_array(sample))
            .any(|(a, b)| a.to_bits() != b.to_bits())
    }

    /// Consumes `sample` taken at `time`.
    ///
    /// A later time updates the estimate over the interval since the latest sample. The
    /// same time (or an earlier one) means the latest sample is being corrected: the
    /// update is recomputed from the anchor, or, without one, the sample is replaced.
    pub fn consume(&mut self, time: f64, sample: &State) {
        if time > self.latest.time {
            self.anchor = Some(self.latest);
            self.latest = self.update(&self.latest, time, sample);
        } else {
            match self.anchor {
                Some(anchor) if time > anchor.time => {
                    self.latest = self.update(&anchor, time, sample)
                }
                _ => {
                    self.latest = ObserverPoint {
                        time,
                        sample: *sample,
                        estimate: self.latest.estimate,
                    }
                }
            }
        }
    }

    /// The exact step of `d_hat' = h*(d_meas - d_hat)` from `from` to a new sample.
    fn update(&self, from: &ObserverPoint, time: f64, sample: &State) -> ObserverPoint {
        let interval = time - from.time;
        let (before, after) = (as_array(&from.sample), as_array(sample));
        let mut estimate = from.estimate;
        for (i, d_hat) in estimate.iter_mut().enumerate().take(N_CHANNELS) {
            let (p, r) = (position_index(i), rate_index(i));
            let measured = (after[p] - before[p]) / interval - 0.5 * (before[r] + after[r]);
            // 1 - exp(-hT) without cancellation for small hT.
            let blend = -(-self.gain[i] * interval).exp_m1();
            // No vehicle has a kinematic disturbance of this size: the estimate stays
            // within it whatever the samples say (a noise burst, a wrong wiring).
            *d_hat = (*d_hat + blend * (measured - *d_hat)).clamp(-ESTIMATE_LIMIT, ESTIMATE_LIMIT);
        }
        ObserverPoint {
            time,
            sample: *sample,
            estimate,
        }
    }
}

#[cfg(test)]
// Channel loops index several per-channel arrays at once.
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    /// Samples of a channel with constant disturbance `d` and constant rate acceleration.
    fn sample_at(t: f64, d: f64) -> State {
        let mut x = State::zeros();
        for i in 0..4 {
            let accel = 0.3 * (i as f64 + 1.0);
            x[rate_index(i)] = 0.2 + accel * t;
            x[position_index(i)] = 0.2 * t + 0.5 * accel * t * t + d * t;
        }
        x
    }

    #[test]
    fn constant_disturbance_converges_at_rate_h() {
        let h = [30.0, 100.0, 500.0, 1000.0];
        let d = 0.7;
        let step = 1e-3;
        let mut observer = DisturbanceObserver::new(h, 0.0, &sample_at(0.0, d));
        for k in 1..=50 {
            let t = k as f64 * step;
            observer.consume(t, &sample_at(t, d));
            for i in 0..4 {
                let want = d * (1.0 - (-h[i] * t).exp());
                let got = observer.estimate()[i];
                assert!(
                    (got - want).abs() < 1e-9,
                    "channel {i} at {t}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn estimate_does_not_depend_on_the_sampling_step() {
        let d = -0.4;
        let h = [50.0; 4];
        let run = |step: f64, n: usize| {
            let mut observer = DisturbanceObserver::new(h, 0.0, &sample_at(0.0, d));
            for k in 1..=n {
                let t = k as f64 * step;
                observer.consume(t, &sample_at(t, d));
            }
            observer.estimate()
        };
        let coarse = run(0.02, 5);
        let fine = run(0.001, 100);
        for i in 0..4 {
            assert!((coarse[i] - fine[i]).abs() < 1e-9);
        }
    }

    #[test]
    fn repeated_and_corrected_samples() {
        let mut observer = DisturbanceObserver::new([100.0; 4], 0.0, &sample_at(0.0, 0.0));
        assert!(!observer.is_new(&sample_at(0.0, 0.0)));
        assert!(observer.is_new(&sample_at(0.001, 0.0)));
        observer.consume(0.001, &sample_at(0.001, 1.0));
        // A corrected sample at the same time replaces the update.
        observer.consume(0.001, &sample_at(0.001, 0.5));
        let mut fresh = DisturbanceObserver::new([100.0; 4], 0.0, &sample_at(0.0, 0.0));
        fresh.consume(0.001, &sample_at(0.001, 0.5));
        assert_eq!(observer.latest, fresh.latest);
        // A corrected initial sample just replaces it.
        let mut initial = DisturbanceObserver::new([100.0; 4], 0.0, &sample_at(0.0, 0.0));
        initial.consume(0.0, &sample_at(0.5, 0.0));
        assert_eq!(initial.latest.sample, sample_at(0.5, 0.0));
        assert_eq!(initial.estimate(), [0.0; 4]);
    }
}
