//! The reference trajectories `(phi_d, theta_d, psi_d, z_d)` and their derivatives.

/// A reference value with its first and second time derivatives, per channel
/// (roll, pitch, yaw (rad), altitude (m)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReferenceSample {
    /// Reference positions.
    pub value: [f64; 4],
    /// First derivatives.
    pub rate: [f64; 4],
    /// Second derivatives.
    pub accel: [f64; 4],
}

impl ReferenceSample {
    /// The second-order Taylor extrapolation by `dt`, acceleration held.
    pub fn extrapolated(&self, dt: f64) -> Self {
        Self {
            value: std::array::from_fn(|i| {
                self.value[i] + dt * self.rate[i] + 0.5 * dt * dt * self.accel[i]
            }),
            rate: std::array::from_fn(|i| self.rate[i] + dt * self.accel[i]),
            accel: self.accel,
        }
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.value
            .iter()
            .chain(&self.rate)
            .chain(&self.accel)
            .all(|v| v.is_finite())
    }
}

/// The paper's reference (section 4): `phi_d = 0.1 cos t`, `theta_d = sin(0.15 t)`,
/// `psi_d = 0.2 sin t`, `z_d = 2`, with analytic derivatives.
pub fn paper_reference(t: f64) -> ReferenceSample {
    let (sin_t, cos_t) = t.sin_cos();
    let (sin_slow, cos_slow) = (0.15 * t).sin_cos();
    ReferenceSample {
        value: [0.1 * cos_t, sin_slow, 0.2 * sin_t, 2.0],
        rate: [-0.1 * sin_t, 0.15 * cos_slow, 0.2 * cos_t, 0.0],
        accel: [-0.1 * cos_t, -0.0225 * sin_slow, -0.2 * sin_t, 0.0],
    }
}

/// Where the controller takes its reference from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reference {
    /// [`paper_reference`].
    Paper,
    /// A sample set from outside at `time`; between samples it is extrapolated to second
    /// order ([`ReferenceSample::extrapolated`]), which is exact for a reference that is
    /// quadratic over a step and keeps the nominal model smooth inside a step.
    External {
        /// Controller time at which `sample` was set (s).
        time: f64,
        /// The value set.
        sample: ReferenceSample,
    },
}

impl Reference {
    /// The reference at `t`.
    pub fn at(&self, t: f64) -> ReferenceSample {
        match self {
            Self::Paper => paper_reference(t),
            Self::External { time, sample } => sample.extrapolated(t - time),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_derivatives_match_finite_differences() {
        let h = 1e-5;
        for t in [0.0, 0.7, 3.1, 12.0] {
            let (lo, mid, hi) = (
                paper_reference(t - h),
                paper_reference(t),
                paper_reference(t + h),
            );
            for i in 0..4 {
                let rate = (hi.value[i] - lo.value[i]) / (2.0 * h);
                let accel = (hi.rate[i] - lo.rate[i]) / (2.0 * h);
                assert!((rate - mid.rate[i]).abs() < 1e-8, "rate {i} at {t}");
                assert!((accel - mid.accel[i]).abs() < 1e-8, "accel {i} at {t}");
            }
        }
        assert_eq!(paper_reference(0.0).value, [0.1, 0.0, 0.0, 2.0]);
    }

    #[test]
    fn external_reference_is_extrapolated_to_second_order() {
        let sample = ReferenceSample {
            value: [1.0; 4],
            rate: [2.0; 4],
            accel: [4.0; 4],
        };
        let r = Reference::External { time: 1.0, sample };
        let at = r.at(1.5);
        assert_eq!(at.value, [1.0 + 1.0 + 0.5; 4]);
        assert_eq!(at.rate, [4.0; 4]);
        assert_eq!(r.at(1.0), sample);
    }
}
