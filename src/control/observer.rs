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
//!
//! ## Sensor noise
//! `d_meas` differentiates the measured position, so white position noise of `sigma` (a
//! sensor's angle or height noise) enters it as `(n_b - n_a)/T`, and the estimate takes about
//! `h*sigma` of it (for `h*T` small), whatever the step. The observer estimates `sigma` per
//! channel from the lag-one product of `d_meas`'s changes, `D_k = d_meas_k - d_meas_(k-1)`:
//! for that noise `E[D_k*D_(k-1)] = -4*sigma^2/T^2` (at a fixed step; [`NoiseTrack`] weighs
//! varying intervals), while a smooth disturbance gives a small
//! positive product and a single jump (the paper's onset) a product of about zero, so neither
//! reads as noise. `sigma^2 = -T^2*D_k*D_(k-1)/4` is averaged over [`NOISE_WINDOW`]; with a
//! noise limit `L` (rad/s; m/s) the gain is `min(h, L/sigma)`, which keeps the estimate's
//! noise at about `L` and leaves a noise-free loop's gain (`sigma = 0`) as it is. With a
//! limit the first estimates are the plain mean of the `d_meas` ([`start_up_blend`]), which
//! at rest is the filter's to round-off.

use crate::physics::quadrotor::as_array;
use crate::physics::{N_CHANNELS, State, position_index, rate_index};

/// The largest `|d_hat|` (rad/s; m/s): far above any physical kinematic disturbance, so it
/// binds only on implausible samples.
pub const ESTIMATE_LIMIT: f64 = 100.0;

/// The time constant of the average of the position-noise estimate (s): 200 products at a
/// 10 ms step, so that the figure scatters by about 15 % (the products of noise scatter by
/// about twice their mean); until that many have come in, the average is their plain mean.
pub const NOISE_WINDOW: f64 = 2.0;

/// Where [`NoiseTrack::known`] stops counting: far beyond the window's products.
pub const NOISE_COUNT_MAX: f64 = 1e9;

/// The running estimate of one channel's position-signal noise (module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NoiseTrack {
    /// The latest `d_meas` (rad/s; m/s).
    pub measured: f64,
    /// Its change from the one before.
    pub change: f64,
    /// How many `d_meas` were taken in (`measured` holds one from 1, `change` from 2, and
    /// `variance` averages `known - 2` products); saturates at [`NOISE_COUNT_MAX`].
    pub known: f64,
    /// The average of `-D_k*D_(k-1)/W` (rad^2; m^2; `W` below); negative for a smooth
    /// signal.
    pub variance: f64,
    /// The interval of `measured` (s; 0 until one was taken in).
    pub interval: f64,
    /// The interval of the `d_meas` before it (s).
    pub interval_before: f64,
}

impl NoiseTrack {
    /// The estimated standard deviation of the position signal's noise (rad; m).
    pub fn sigma(&self) -> f64 {
        self.variance.max(0.0).sqrt()
    }

    /// Takes in the `d_meas` of an interval of `interval` s.
    ///
    /// For white position noise of variance `s^2` and the intervals `T_k` (this one),
    /// `T_(k-1)`, `T_(k-2)` of the three `d_meas` the two changes span,
    /// `E[D_k D_(k-1)] = -s^2 W` with `W = 1/(T_k T_(k-1)) + 2/T_(k-1)^2 + 1/(T_(k-1) T_(k-2))`
    /// (`4/T^2` for a fixed step): each change shares one `d_meas`, whose noise is the
    /// difference of two samples. With the current interval alone in `W` a master whose
    /// communication step varies would bias the estimate.
    fn update(&mut self, measured: f64, interval: f64) {
        if !(measured.is_finite() && interval.is_finite() && interval > 0.0) {
            return;
        }
        if self.known >= 1.0 {
            let change = measured - self.measured;
            if self.known >= 2.0 {
                let (before, oldest) = (self.interval, self.interval_before);
                let weight =
                    1.0 / (interval * before) + 2.0 / (before * before) + 1.0 / (before * oldest);
                let product = -change * self.change / weight;
                // The plain mean of the first products, then the window's average.
                let blend = (-(-interval / NOISE_WINDOW).exp_m1()).max(1.0 / (self.known - 1.0));
                let variance = self.variance + blend * (product - self.variance);
                // An overflow (an implausible sample) leaves the estimate as it was.
                if variance.is_finite() {
                    self.variance = variance;
                }
            }
            self.change = change;
        }
        self.interval_before = self.interval;
        self.interval = interval;
        self.measured = measured;
        self.known = (self.known + 1.0).min(NOISE_COUNT_MAX);
    }
}

/// The observer gain `min(h, limit/sigma)` for the estimated position noise `sigma` (rad; m);
/// `limit = 0` (or no noise) leaves `h`.
pub fn noise_limited_gain(h: f64, limit: f64, sigma: f64) -> f64 {
    if limit > 0.0 && sigma > 0.0 {
        h.min(limit / sigma)
    } else {
        h
    }
}

/// How many of the noise estimate's products the observer waits for before its gain may
/// follow the noise limit ([`start_up_blend`]): their plain mean scatters by about half its
/// value at 16, which moves the limited gain by about a quarter.
pub const NOISE_START_PRODUCTS: f64 = 16.0;

/// The weight of the new `d_meas` in the estimate with a noise limit: the plain mean of the
/// `d_meas` taken in so far until the noise estimate `track` (before this one) has
/// [`NOISE_START_PRODUCTS`] products, then the limited gain's `filter` weight, and never
/// less than the plain mean's.
///
/// Before the noise is known the gain is the full `h`, so the first samples went into the
/// estimate with all of their noise; the limit that follows then holds it (measured with the
/// envelope's 1 cm height noise at 5 ms: `d_hat` of the height 2.4 m/s after 0.1 s, where the
/// disturbance is 0, and the 2x-heavy vehicle fell 1.8 m at the start). The plain mean of
/// `d_meas` telescopes, `(p_n - p_0)/(t_n - t_0)` minus the rates' mean, so its noise falls
/// with the number of samples, not its root; a disturbance present from the start is its
/// mean at once, as a filter started from 0 is not.
pub fn start_up_blend(filter: f64, track: &NoiseTrack) -> f64 {
    if takes_the_mean(filter, track) {
        1.0 / (track.known + 1.0)
    } else {
        filter
    }
}

/// Whether [`start_up_blend`] takes the plain mean after `track`: before
/// [`NOISE_START_PRODUCTS`] products, or while the mean weighs more than `filter`.
fn takes_the_mean(filter: f64, track: &NoiseTrack) -> bool {
    track.known - 2.0 < NOISE_START_PRODUCTS || 1.0 / (track.known + 1.0) > filter
}

/// One consumed sample and the estimate after it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverPoint {
    /// Controller time at which the sample was consumed (s).
    pub time: f64,
    /// The measured plant state.
    pub sample: State,
    /// `d_hat` after this sample.
    pub estimate: [f64; 4],
    /// The position-noise estimate after this sample, per channel.
    pub noise: [NoiseTrack; 4],
}

/// The disturbance observer of the four channels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisturbanceObserver {
    /// Observer gains `h_i` (1/s).
    pub gain: [f64; 4],
    /// The most noise (rad/s; m/s) the estimate may take from the position signal (module
    /// documentation); 0 keeps `gain` whatever the noise.
    pub noise_limit: f64,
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
            noise_limit: 0.0,
            anchor: None,
            latest: ObserverPoint {
                time,
                sample: *sample,
                estimate: [0.0; 4],
                noise: [NoiseTrack::default(); 4],
            },
        }
    }

    /// The same observer with the noise limit `limit` (rad/s; m/s).
    pub fn with_noise_limit(mut self, limit: f64) -> Self {
        self.noise_limit = limit;
        self
    }

    /// The estimated position noise per channel after the latest sample (rad; m).
    pub fn noise_sigma(&self) -> [f64; 4] {
        self.latest.noise.map(|n| n.sigma())
    }

    /// The gains the next update takes, within the noise limit (1/s).
    pub fn effective_gain(&self) -> [f64; 4] {
        self.gains_after(&self.latest)
    }

    fn gains_after(&self, point: &ObserverPoint) -> [f64; 4] {
        std::array::from_fn(|i| {
            noise_limited_gain(self.gain[i], self.noise_limit, point.noise[i].sigma())
        })
    }

    /// Whether channel `i`'s next update still takes the plain mean of the start-up
    /// ([`start_up_blend`]): with a noise limit, until the noise estimate has
    /// [`NOISE_START_PRODUCTS`] products and while that mean weighs a new `d_meas` more than
    /// the limited gain does (over the latest interval).
    pub fn is_starting_up(&self, i: usize) -> bool {
        let interval = self.latest.noise[i].interval;
        self.takes_start_up_mean(&self.latest, interval, i)
    }

    /// Whether the update from `point` over `interval` takes channel `i`'s plain start-up
    /// mean rather than the limited gain's weight ([`start_up_blend`]).
    pub fn takes_start_up_mean(&self, point: &ObserverPoint, interval: f64, i: usize) -> bool {
        if self.noise_limit.is_nan() || self.noise_limit <= 0.0 {
            return false;
        }
        let track = &point.noise[i];
        let gain = noise_limited_gain(self.gain[i], self.noise_limit, track.sigma());
        takes_the_mean(-(-gain * interval).exp_m1(), track)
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
                        ..self.latest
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
        let mut noise = from.noise;
        // The gains from the noise known before this sample: the update stays causal.
        let gain = self.gains_after(from);
        for (i, d_hat) in estimate.iter_mut().enumerate().take(N_CHANNELS) {
            let (p, r) = (position_index(i), rate_index(i));
            let measured = (after[p] - before[p]) / interval - 0.5 * (before[r] + after[r]);
            // 1 - exp(-hT) without cancellation for small hT.
            let filter = -(-gain[i] * interval).exp_m1();
            let blend = if self.noise_limit > 0.0 {
                start_up_blend(filter, &from.noise[i])
            } else {
                filter
            };
            noise[i].update(measured, interval);
            // No vehicle has a kinematic disturbance of this size: the estimate stays
            // within it whatever the samples say (a noise burst, a wrong wiring).
            *d_hat = (*d_hat + blend * (measured - *d_hat)).clamp(-ESTIMATE_LIMIT, ESTIMATE_LIMIT);
        }
        ObserverPoint {
            time,
            sample: *sample,
            estimate,
            noise,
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

    /// The observer fed the samples of [`sample_at`] with no constant disturbance but one
    /// whose integral is `big_d(t)`, with white noise of `sigma` on every position (from the
    /// plant's own noise source) at a step of `step` for `n` steps.
    fn noisy_run(
        step: f64,
        n: usize,
        sigma: f64,
        big_d: impl Fn(f64) -> f64,
    ) -> DisturbanceObserver {
        noisy_run_at(|k| k as f64 * step, n, sigma, big_d)
    }

    /// [`noisy_run`] with the `k`-th sample at `time_of(k)`.
    fn noisy_run_at(
        time_of: impl Fn(usize) -> f64,
        n: usize,
        sigma: f64,
        big_d: impl Fn(f64) -> f64,
    ) -> DisturbanceObserver {
        use crate::physics::sensors::{GaussianNoise, SignalGroup};
        let mut noise = GaussianNoise::new(7, SignalGroup::Angles, sigma);
        let noisy = |t: f64, noise: &mut GaussianNoise| {
            let mut x = sample_at(t, 0.0);
            for i in 0..4 {
                x[position_index(i)] += big_d(t) + noise.sample();
            }
            x
        };
        let mut observer = DisturbanceObserver::new([1000.0; 4], 0.0, &noisy(0.0, &mut noise))
            .with_noise_limit(0.05);
        for k in 1..=n {
            let t = time_of(k);
            observer.consume(t, &noisy(t, &mut noise));
        }
        observer
    }

    #[test]
    fn with_a_noise_limit_the_first_estimates_are_the_plain_mean() {
        // White noise of 1 cm on every position at 5 ms, no disturbance: until the noise
        // estimate has its products the estimate is the plain mean of the `d_meas`, which
        // telescopes to the positions' change over the time since the first sample minus the
        // rates' mean, exactly; with the full gain of those first samples it was the
        // latest `d_meas`, whose noise is sqrt(2) sigma / T = 2.8 m/s.
        use crate::physics::sensors::{GaussianNoise, SignalGroup};
        let (step, sigma) = (5e-3, 1e-2);
        let mut noise = GaussianNoise::new(3, SignalGroup::Position, sigma);
        let mut noisy = |t: f64| {
            let mut x = sample_at(t, 0.0);
            for i in 0..4 {
                x[position_index(i)] += noise.sample();
            }
            x
        };
        let first = noisy(0.0);
        let mut observer =
            DisturbanceObserver::new([1000.0; 4], 0.0, &first).with_noise_limit(0.05);
        let mut unlimited = DisturbanceObserver::new([1000.0; 4], 0.0, &first);
        let products = NOISE_START_PRODUCTS as usize;
        for k in 1..=products + 2 {
            let t = k as f64 * step;
            let x = noisy(t);
            observer.consume(t, &x);
            unlimited.consume(t, &x);
            assert!(observer.is_starting_up(0) && !unlimited.is_starting_up(0));
            for i in 0..4 {
                let p = position_index(i);
                // (The noise-free samples' own d_meas are 0: the trapezoid is exact there.)
                let clean = sample_at(t, 0.0)[p] - sample_at(0.0, 0.0)[p];
                let mean = (x[p] - first[p] - clean) / t;
                let d_hat = observer.estimate()[i];
                assert!((d_hat - mean).abs() < 1e-12, "{k} {i}: {d_hat} vs {mean}");
            }
        }
        // After 18 samples the mean's noise is sqrt(2) sigma / (18 T), 0.16 m/s; the full gain
        // keeps the latest sample's.
        let spread = |o: &DisturbanceObserver| o.estimate().iter().map(|d| d * d).sum::<f64>();
        assert!(spread(&observer) < 0.01 * spread(&unlimited));
        // Then the limited gain, as long as it weighs the new sample more than the mean.
        for k in products + 3..=400 {
            observer.consume(k as f64 * step, &noisy(k as f64 * step));
        }
        let gain = observer.effective_gain()[0];
        assert!(gain < 10.0, "{gain}");
        assert!(!observer.is_starting_up(0));
        // The next update moves the estimate by the limited gain's weight.
        let before = observer.latest;
        let t = 401.0 * step;
        let x = noisy(t);
        observer.consume(t, &x);
        let (p, r) = (position_index(0), rate_index(0));
        let measured = (x[p] - before.sample[p]) / step - 0.5 * (x[r] + before.sample[r]);
        let weight = -(-gain * step).exp_m1();
        let expected = before.estimate[0] + weight * (measured - before.estimate[0]);
        assert!((observer.estimate()[0] - expected).abs() < 1e-12);
    }

    #[test]
    fn position_noise_is_estimated_when_the_step_varies() {
        // Steps alternating 1 and 4 ms (a master with a varying communication step): with
        // the current interval alone in the weight the estimate would be about 2.3x sigma.
        let sigma = 1e-3;
        let time_of = |k: usize| (k / 2) as f64 * 5e-3 + if k % 2 == 1 { 1e-3 } else { 0.0 };
        let observer = noisy_run_at(time_of, 1600, sigma, |t| 0.4 * t);
        for i in 0..4 {
            let estimated = observer.noise_sigma()[i];
            assert!((estimated / sigma - 1.0).abs() < 0.15, "{estimated}");
        }
    }

    #[test]
    fn position_noise_is_estimated_and_limits_the_gain() {
        for (step, sigma) in [(1e-3, 1e-3), (5e-3, 1e-3), (1e-2, 1e-2)] {
            let observer = noisy_run(step, (4.0 / step) as usize, sigma, |t| 0.4 * t);
            for i in 0..4 {
                let estimated = observer.noise_sigma()[i];
                // Over 4 s (two windows) the average of the products is within 15 %.
                assert!(
                    (estimated / sigma - 1.0).abs() < 0.15,
                    "step {step}, sigma {sigma}: {estimated}"
                );
                let gain = observer.effective_gain()[i];
                assert!((gain * estimated - 0.05).abs() < 1e-12, "{gain}");
            }
        }
    }

    #[test]
    fn a_noise_free_disturbance_keeps_the_gain() {
        // Smooth (a sine and a ramp) and sudden (the paper's onset: a jump at a sample, and
        // one within a sampling interval): no noise is read, so the gain stays `h` and the
        // observer is the paper's. (Integrals of the disturbances d(t).)
        let onset = |t0: f64| {
            move |t: f64| {
                if t < t0 {
                    0.0
                } else {
                    0.3 * ((2.0 * t).sin() - (2.0 * t0).sin())
                }
            }
        };
        let sine = |t: f64| 0.5 * (1.0 - (3.0 * t).cos()) / 3.0;
        let ramp = |t: f64| 0.2 * t + 0.4 * t * t;
        let runs = [
            noisy_run(1e-3, 2000, 0.0, sine),
            noisy_run(1e-3, 2000, 0.0, ramp),
            noisy_run(1e-3, 2000, 0.0, onset(0.1)),
            noisy_run(1e-2, 200, 0.0, onset(0.1037)),
        ];
        for observer in runs {
            for i in 0..4 {
                // A tenth of the noise at which the limit would bind at h = 1000.
                let sigma = observer.latest.noise[i].sigma();
                assert!(sigma < 0.1 * 0.05 / 1000.0, "{sigma}");
                assert_eq!(observer.effective_gain()[i], 1000.0);
            }
        }
    }

    #[test]
    fn without_a_limit_noise_does_not_change_the_gain() {
        let mut observer = noisy_run(1e-3, 500, 1e-3, |_| 0.0);
        assert!(observer.noise_sigma()[0] > 5e-4);
        observer.noise_limit = 0.0;
        assert_eq!(observer.effective_gain(), [1000.0; 4]);
    }

    #[test]
    fn a_corrected_sample_recomputes_the_noise_estimate_from_the_anchor() {
        // Past the first products (known >= 3), a corrected sample at the same time must
        // give the noise track (and the gains) of an observer that only saw the correction.
        let mut a = noisy_run(1e-3, 10, 1e-3, |t| 0.1 * t);
        let mut b = a;
        let t = 11e-3;
        let mut wrong = sample_at(t, 0.0);
        wrong[position_index(0)] += 0.37;
        let right = sample_at(t, 0.0);
        a.consume(t, &wrong);
        a.consume(t, &right);
        b.consume(t, &right);
        assert!(a.latest.noise[0].known >= 3.0);
        assert_eq!(a.latest, b.latest);
        assert_eq!(a.effective_gain(), b.effective_gain());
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
