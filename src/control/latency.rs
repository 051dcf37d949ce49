//! Identifying the measurement's latency from the response to the applied commands.
//!
//! Over each sample interval the controller knows the measured mean rate acceleration minus
//! the nominal model's drift, `a`, and, for every candidate latency, the acceleration the
//! nominal input gain gives the mean command applied over the interval shifted by that
//! latency, `v_k`. The plant's `a` is its input gain times the command it actually felt plus
//! a slow disturbance and sensor noise, so from one interval to the next the change of `a`
//! follows the change of the truly delayed command, whatever the input gain (a vehicle
//! heavier or with more inertia than the nominal one scales it), while the slow disturbance
//! barely changes. [`LatencyIdentifier`] keeps per candidate and channel running means over
//! [`LATENCY_WINDOW`] of `da dv_k`, `dv_k^2` and `da^2` (`d`: the change from the interval
//! before) and scores each candidate by the squared correlation of `da` with `dv_k`, summed
//! over the channels: the true latency's is the highest. The correlation is blind to the
//! input gain, which a comparison of residuals (`a - v_k`) is not: with 3x the nominal
//! inertia the residual of the true latency still moves with the command, and the residuals
//! named wrong latencies (measured on the envelope: 14 of 216 flights, all at 3x inertia).
//! Sensor noise lowers every candidate's correlation alike; a latency is named only once the
//! scores spread by at least [`LATENCY_DEPTH`] and the best leads by [`LATENCY_GAP`] of that.

/// How many latencies are tried: 0, 1, ... `LATENCY_CANDIDATES - 1` sample intervals beyond
/// the configured `measurement_delay` (up to 3 samples: the loop-bandwidth rule's margin
/// of 2 and one more, so that the true one is not at the edge).
pub const LATENCY_CANDIDATES: usize = 4;

/// The time constant of the running means (s).
pub const LATENCY_WINDOW: f64 = 2.0;

/// How long (s) the identifier must have seen before it names a latency.
pub const LATENCY_EVIDENCE_TIME: f64 = 1.0;

/// The least spread of the scores (squared correlations summed over the channels) that
/// names a latency: below it the commands' changes are lost in the sensor noise.
pub const LATENCY_DEPTH: f64 = 0.05;

/// How far behind the named candidate the next best must be, relative to the spread.
pub const LATENCY_GAP: f64 = 0.25;

/// One interval's values: the measured acceleration `a` per channel and the commanded one
/// `v_k` per candidate and channel.
pub type IntervalValues = ([f64; 4], [[f64; 4]; LATENCY_CANDIDATES]);

/// `values` if every one is finite.
fn finite(values: Option<IntervalValues>) -> Option<IntervalValues> {
    values.filter(|(a, v)| a.iter().chain(v.iter().flatten()).all(|x| x.is_finite()))
}

/// The running evidence per candidate latency (module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LatencyIdentifier {
    /// The latest `a` per channel and `v_k` per candidate and channel; 0 before the first.
    pub measured: [f64; 4],
    /// See [`Self::measured`].
    pub commanded: [[f64; 4]; LATENCY_CANDIDATES],
    /// Running mean of `da^2` per channel.
    pub measured_power: [f64; 4],
    /// Running means of `da dv_k` per candidate and channel.
    pub cross: [[f64; 4]; LATENCY_CANDIDATES],
    /// Running means of `dv_k^2` per candidate and channel.
    pub commanded_power: [[f64; 4]; LATENCY_CANDIDATES],
    /// How long (s) changes have been averaged (saturates at a large value).
    pub seen: f64,
    /// Whether the latest values are one interval's (the next gives a change).
    pub started: bool,
    /// The named candidate plus one (0: none named yet).
    pub named: f64,
}

impl LatencyIdentifier {
    /// Takes in one interval of `interval` s: the measured acceleration `measured` (`a`)
    /// and, per candidate, the commanded one `commanded[k]` (`v_k`), per channel; `None`
    /// where some candidate could not be computed (the command history does not reach back).
    /// Such an interval, or one with a non-finite value, restarts the differencing and is
    /// skipped.
    pub fn update(&mut self, values: Option<IntervalValues>, interval: f64) {
        let usable = finite(values);
        let (Some((measured, commanded)), true) = (usable, interval.is_finite() && interval > 0.0)
        else {
            self.started = false;
            return;
        };
        if self.started {
            let blend = -(-interval / LATENCY_WINDOW).exp_m1();
            let mut next = (self.measured_power, self.cross, self.commanded_power);
            for i in 0..4 {
                let da = measured[i] - self.measured[i];
                next.0[i] += blend * (da * da - next.0[i]);
                for (k, (now, before)) in commanded.iter().zip(&self.commanded).enumerate() {
                    let dv = now[i] - before[i];
                    next.1[k][i] += blend * (da * dv - next.1[k][i]);
                    next.2[k][i] += blend * (dv * dv - next.2[k][i]);
                }
            }
            // An overflow (an implausible sample) leaves the evidence as it was.
            let mut evidence = next
                .0
                .iter()
                .chain(next.1.iter().flatten())
                .chain(next.2.iter().flatten());
            if evidence.all(|v| v.is_finite()) {
                (self.measured_power, self.cross, self.commanded_power) = next;
                self.seen = (self.seen + interval).min(1e9);
            }
        }
        self.measured = measured;
        self.commanded = commanded;
        self.started = true;
        if self.seen >= LATENCY_EVIDENCE_TIME {
            let scores = self.scores();
            let best = (0..LATENCY_CANDIDATES)
                .max_by(|&a, &b| scores[a].total_cmp(&scores[b]))
                .unwrap_or(0);
            let lowest = scores.iter().fold(f64::INFINITY, |m, s| m.min(*s));
            let depth = scores[best] - lowest;
            let gap = (0..LATENCY_CANDIDATES)
                .filter(|&k| k != best)
                .map(|k| scores[best] - scores[k])
                .fold(f64::INFINITY, f64::min);
            if depth >= LATENCY_DEPTH && gap >= LATENCY_GAP * depth {
                self.named = (best + 1) as f64;
            }
        }
    }

    /// Replaces the latest interval's values by those of a corrected sample over the same
    /// interval, without adding to the evidence (unusable values restart the differencing).
    pub fn replace_latest(&mut self, values: Option<IntervalValues>) {
        match finite(values) {
            Some((measured, commanded)) if self.started => {
                self.measured = measured;
                self.commanded = commanded;
            }
            _ => self.started = false,
        }
    }

    /// Each candidate's score: the squared correlation of `da` with `dv_k`, summed over the
    /// channels whose accelerations and commands moved.
    pub fn scores(&self) -> [f64; LATENCY_CANDIDATES] {
        let mut scores = [0.0; LATENCY_CANDIDATES];
        for i in 0..4 {
            for (k, score) in scores.iter_mut().enumerate() {
                let power = self.measured_power[i] * self.commanded_power[k][i];
                if power > 0.0 {
                    *score += self.cross[k][i] * self.cross[k][i] / power;
                }
            }
        }
        scores
    }

    /// The named latency in sample intervals beyond the configured delay, once the evidence
    /// is clear.
    pub fn latency_samples(&self) -> Option<usize> {
        (self.named >= 1.0).then(|| self.named as usize - 1)
    }

    /// Per channel, the plant's input gain relative to the nominal one as the identified
    /// latency's regression of `da` on `dv_k` gives it (`None` before a latency is named; 1
    /// where the command did not move). The slow disturbance is differenced away; the
    /// commands are known exactly, so sensor noise in `da` does not bias it.
    pub fn input_gain_ratios(&self) -> Option<[f64; 4]> {
        self.measured_input_gains()
            .map(|gains| gains.map(|gain| gain.unwrap_or(1.0)))
    }

    /// [`Self::input_gain_ratios`] where the command moved (`None` per channel where it did
    /// not: the gain is then unknown, not 1).
    pub fn measured_input_gains(&self) -> Option<[Option<f64>; 4]> {
        let k = self.latency_samples()?;
        Some(std::array::from_fn(|i| {
            let power = self.commanded_power[k][i];
            (power > 0.0).then(|| self.cross[k][i] / power)
        }))
    }

    /// Whether loaded values are plausible: finite, non-negative powers, a candidate index
    /// in range.
    pub fn is_valid(&self) -> bool {
        let finite = self
            .measured
            .iter()
            .chain(self.commanded.iter().flatten())
            .chain(self.cross.iter().flatten())
            .all(|v| v.is_finite());
        let powers = self
            .measured_power
            .iter()
            .chain(self.commanded_power.iter().flatten())
            .all(|v| v.is_finite() && *v >= 0.0);
        finite
            && powers
            && self.seen.is_finite()
            && self.seen >= 0.0
            && self.named.fract() == 0.0
            && (0.0..=LATENCY_CANDIDATES as f64).contains(&self.named)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One interval's values of a loop whose true latency is `truth` samples and whose input
    /// gain is `gain` times the nominal one: every candidate sees the same slow disturbance
    /// and noise.
    fn feed(truth: usize, gain: f64, noise: f64, steps: usize) -> LatencyIdentifier {
        let mut id = LatencyIdentifier::default();
        let command = |k: i64| ((k as f64) * 0.37).sin() + 0.5 * ((k as f64) * 1.3).cos();
        let mut seed = 1u64;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let nominal = [2.0, 1.0, 0.5, 0.0];
        for n in 0..steps {
            let slow = 0.3 * (n as f64 * 1e-3).sin();
            let shifted = |l: usize| command(n as i64 - l as i64);
            let measured = std::array::from_fn(|i| {
                slow + gain * nominal[i] * shifted(truth) + noise * uniform()
            });
            let commanded =
                std::array::from_fn(|k| std::array::from_fn(|i| nominal[i] * shifted(k)));
            id.update(Some((measured, commanded)), 1e-3);
        }
        id
    }

    #[test]
    fn the_true_latency_is_named_whatever_the_input_gain() {
        for truth in 0..LATENCY_CANDIDATES {
            for (gain, noise) in [(1.0, 0.0), (1.0, 0.5), (1.0 / 3.0, 0.0), (2.0, 0.5)] {
                let id = feed(truth, gain, noise, 3000);
                assert_eq!(
                    id.latency_samples(),
                    Some(truth),
                    "{truth} {gain} {noise}: {:?}",
                    id.scores()
                );
            }
        }
    }

    #[test]
    fn a_corrected_sample_replaces_the_latest_values_without_adding_evidence() {
        let mut id = feed(1, 1.0, 0.0, 2000);
        let before = id;
        let corrected = ([0.5; 4], [[0.25; 4]; LATENCY_CANDIDATES]);
        id.replace_latest(Some(corrected));
        assert_eq!((id.measured, id.commanded), corrected);
        assert_eq!(
            (id.cross, id.seen, id.started),
            (before.cross, before.seen, true)
        );
        id.replace_latest(Some(([f64::NAN; 4], [[0.0; 4]; LATENCY_CANDIDATES])));
        assert!(!id.started);
        assert_eq!(id.cross, before.cross);
    }

    #[test]
    fn the_input_gain_is_the_regression_at_the_named_latency() {
        // The plant's gain relative to the nominal one (the slow disturbance's change leaks in
        // at 1e-6); sensor noise in `a` scatters it without biasing it (the commands are
        // known exactly).
        for (gain, noise, tolerance) in [(1.0 / 3.0, 0.0, 1e-5), (2.0, 0.0, 1e-5), (0.5, 0.5, 0.05)]
        {
            let id = feed(2, gain, noise, 3000);
            let ratios = id.input_gain_ratios().unwrap();
            for ratio in &ratios[..3] {
                assert!(
                    (ratio / gain - 1.0).abs() < tolerance,
                    "{gain} {noise}: {ratios:?}"
                );
            }
            // The last channel's command never moves: nothing to regress on.
            assert_eq!(ratios[3], 1.0);
        }
        assert_eq!(LatencyIdentifier::default().input_gain_ratios(), None);
    }

    #[test]
    fn nothing_is_named_without_evidence_or_before_a_second() {
        // Commands that never move tell the candidates apart by nothing.
        let mut id = LatencyIdentifier::default();
        for _ in 0..3000 {
            id.update(Some(([0.1; 4], [[0.1; 4]; LATENCY_CANDIDATES])), 1e-3);
        }
        assert_eq!(id.latency_samples(), None);
        assert_eq!(feed(2, 1.0, 0.0, 900).latency_samples(), None);
        // Noise far above the commands' changes names nothing either.
        assert_eq!(feed(2, 1.0, 1e3, 3000).latency_samples(), None);
    }

    #[test]
    fn a_gap_restarts_the_differencing_and_bad_values_are_skipped() {
        let mut id = feed(1, 1.0, 0.0, 2000);
        let before = id;
        id.update(None, 1e-3);
        assert!(!id.started);
        assert_eq!(id.cross, before.cross);
        id.update(Some(([f64::NAN; 4], [[0.0; 4]; LATENCY_CANDIDATES])), 1e-3);
        assert_eq!(
            (id.cross, id.measured_power),
            (before.cross, before.measured_power)
        );
        assert!(id.is_valid());
        assert_eq!(id.latency_samples(), Some(1));
    }
}
