//! The exogenous disturbance profile (eq. 37) and the time-varying inertia (eq. 38).

use super::quadrotor::Airframe;

/// The disturbance profile of eq. 37: `A_i * sin(omega * t)` from the onset on, zero
/// before.
///
/// The paper calls the injection at 6 s *sudden*, so by default the running sine is
/// switched on at the onset (a jump of `A*sin(omega*onset)`); with `smooth_start` the law is
/// `A*sin(omega*(t - onset))`, which starts from zero. The law is active for `t >= onset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisturbanceProfile {
    /// Whether the profile is applied at all.
    pub enabled: bool,
    /// Injection time (s).
    pub onset: f64,
    /// Amplitudes of the mismatched disturbances `d1..d4` (kinematic rows) (rad/s, m/s).
    pub mismatched_amplitude: [f64; 4],
    /// Amplitudes of the matched disturbances `D1..D4` (rate rows) (rad/s2, m/s2).
    pub matched_amplitude: [f64; 4],
    /// Angular frequency of the sine (rad/s).
    pub omega: f64,
    /// `false`: jump to the running sine at the onset; `true`: sine restarted at the onset.
    pub smooth_start: bool,
}

impl Default for DisturbanceProfile {
    /// Eq. 37 with the paper's sudden injection at 6 s; no matched disturbance.
    fn default() -> Self {
        Self {
            enabled: true,
            onset: 6.0,
            mismatched_amplitude: [0.6, 0.5, 1.5, 0.8],
            matched_amplitude: [0.0; 4],
            omega: 0.4,
            smooth_start: false,
        }
    }
}

impl DisturbanceProfile {
    /// Whether the law is active at time `t` (`t >= onset`).
    pub fn is_active(&self, t: f64) -> bool {
        self.enabled && t >= self.onset
    }

    /// Whether the onset lies strictly inside `(t_start, t_end)`, so that an integration
    /// step over that interval must be split there.
    pub fn onset_inside(&self, t_start: f64, t_end: f64) -> bool {
        self.enabled && t_start < self.onset && self.onset < t_end
    }

    /// The mismatched disturbances `d1..d4` at `t`.
    pub fn mismatched(&self, t: f64) -> [f64; 4] {
        self.mismatched_on_side(t, self.is_active(t))
    }

    /// The matched disturbances `D1..D4` at `t`.
    pub fn matched(&self, t: f64) -> [f64; 4] {
        self.matched_on_side(t, self.is_active(t))
    }

    /// The mismatched disturbances at `t` on the chosen side of the onset: the active law
    /// if `active`, zero otherwise. An integrator uses this to evaluate the one-sided limit
    /// at the end point of a step that ends exactly at the onset.
    pub fn mismatched_on_side(&self, t: f64, active: bool) -> [f64; 4] {
        self.scaled(&self.mismatched_amplitude, t, active)
    }

    /// The matched disturbances at `t` on the chosen side of the onset (see
    /// [`Self::mismatched_on_side`]).
    pub fn matched_on_side(&self, t: f64, active: bool) -> [f64; 4] {
        self.scaled(&self.matched_amplitude, t, active)
    }

    /// Both the mismatched and the matched disturbances at `t` on the chosen side of the
    /// onset, with the sine evaluated once (the integrator's hot path).
    pub fn both_on_side(&self, t: f64, active: bool) -> ([f64; 4], [f64; 4]) {
        match self.envelope(t, active) {
            None => ([0.0; 4], [0.0; 4]),
            Some(envelope) => (
                self.mismatched_amplitude.map(|a| a * envelope),
                self.matched_amplitude.map(|a| a * envelope),
            ),
        }
    }

    /// The time law `sin(omega*(t - origin))`, or `None` where the disturbance is off.
    fn envelope(&self, t: f64, active: bool) -> Option<f64> {
        if !(self.enabled && active) {
            return None;
        }
        let phase_origin = if self.smooth_start { self.onset } else { 0.0 };
        Some((self.omega * (t - phase_origin)).sin())
    }

    fn scaled(&self, amplitude: &[f64; 4], t: f64, active: bool) -> [f64; 4] {
        match self.envelope(t, active) {
            None => [0.0; 4],
            Some(envelope) => amplitude.map(|a| a * envelope),
        }
    }
}

/// The time-varying inertia of eq. 38, read as percent of the nominal values:
/// `Ixx(t) = Ixx*(1 + 0.01*alpha1*sin(omega*t))`, likewise `Iyy` (alpha2), `Izz` (alpha3)
/// and the mass `m` (alpha4). Only the plant varies; the controller knows nominal values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertiaVariation {
    /// Whether the variation is applied.
    pub enabled: bool,
    /// Amplitudes in percent of `Ixx, Iyy, Izz, m`.
    pub alpha_percent: [f64; 4],
    /// Angular frequency (rad/s).
    pub omega: f64,
}

impl Default for InertiaVariation {
    /// Eq. 38: `alpha = (1, 5, 3, 7)` percent, `omega = 1 rad/s`, enabled.
    fn default() -> Self {
        Self {
            enabled: true,
            alpha_percent: [1.0, 5.0, 3.0, 7.0],
            omega: 1.0,
        }
    }
}

impl InertiaVariation {
    /// The airframe at time `t`: `nominal` with `Ixx, Iyy, Izz, m` scaled by
    /// `1 + 0.01*alpha_i*sin(omega*t)`; `nominal` itself when disabled.
    pub fn airframe_at(&self, nominal: &Airframe, t: f64) -> Airframe {
        if !self.enabled {
            return *nominal;
        }
        let wave = (self.omega * t).sin();
        let [sxx, syy, szz, sm] = self.alpha_percent.map(|alpha| 1.0 + 0.01 * alpha * wave);
        Airframe {
            ixx: nominal.ixx * sxx,
            iyy: nominal.iyy * syy,
            izz: nominal.izz * szz,
            m: nominal.m * sm,
            ..*nominal
        }
    }

    /// The rate of the mass of [`Self::airframe_at`], `dm/dt = m * 0.01*alpha4 * omega *
    /// cos(omega*t)` (kg/s); 0 when disabled. Analytic, so that an integrator that uses the
    /// derivative of `1/m` (the horizontal rows' Hermite rule) keeps its order.
    pub fn mass_rate(&self, nominal: &Airframe, t: f64) -> f64 {
        self.mass_rate_amplitude(nominal) * (self.omega * t).cos()
    }

    /// The amplitude of [`Self::mass_rate`], `m * 0.01*alpha4 * omega` (kg/s), for an
    /// integrator that has `cos(omega*t)` already; 0 when disabled.
    pub fn mass_rate_amplitude(&self, nominal: &Airframe) -> f64 {
        if !self.enabled {
            return 0.0;
        }
        nominal.m * (0.01 * self.alpha_percent[3]) * self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-14 * b.abs().max(1.0)
    }

    #[test]
    fn jump_mode_is_zero_before_and_the_running_sine_from_the_onset_on() {
        let p = DisturbanceProfile::default();
        assert_eq!(p.mismatched(0.0), [0.0; 4]);
        assert_eq!(p.mismatched(5.999_999), [0.0; 4]);
        let at_onset = p.mismatched(6.0);
        let amplitude = [0.6, 0.5, 1.5, 0.8];
        for (got, a) in at_onset.iter().zip(amplitude) {
            assert!(close(*got, a * (0.4f64 * 6.0).sin()));
        }
        let later = p.mismatched(10.0);
        for (got, a) in later.iter().zip(amplitude) {
            assert!(close(*got, a * 4.0f64.sin()));
        }
        assert_eq!(p.matched(10.0), [0.0; 4]);
    }

    #[test]
    fn smooth_mode_restarts_the_sine_at_the_onset() {
        let p = DisturbanceProfile {
            smooth_start: true,
            ..DisturbanceProfile::default()
        };
        assert_eq!(p.mismatched(5.0), [0.0; 4]);
        assert_eq!(p.mismatched(6.0), [0.0; 4]);
        let d = p.mismatched(8.5);
        assert!(close(d[2], 1.5 * (0.4f64 * 2.5).sin()));
    }

    #[test]
    fn matched_amplitudes_share_the_time_law() {
        let p = DisturbanceProfile {
            matched_amplitude: [1.0, 2.0, 3.0, 4.0],
            ..DisturbanceProfile::default()
        };
        assert_eq!(p.matched(1.0), [0.0; 4]);
        assert!(close(p.matched(7.0)[3], 4.0 * 2.8f64.sin()));
    }

    #[test]
    fn one_sided_values_and_onset_detection() {
        let p = DisturbanceProfile::default();
        assert_eq!(p.mismatched_on_side(6.0, false), [0.0; 4]);
        assert!(close(
            p.mismatched_on_side(6.0, true)[0],
            0.6 * 2.4f64.sin()
        ));
        assert!(p.onset_inside(5.9995, 6.0005));
        assert!(!p.onset_inside(5.999, 6.0));
        assert!(!p.onset_inside(6.0, 6.001));
        let off = DisturbanceProfile {
            enabled: false,
            ..p
        };
        assert_eq!(off.mismatched(10.0), [0.0; 4]);
        assert!(!off.onset_inside(5.0, 7.0));
    }

    #[test]
    fn inertia_variation_is_percent_of_nominal() {
        let nominal = Airframe::default();
        let v = InertiaVariation::default();
        let t = 1.3;
        let a = v.airframe_at(&nominal, t);
        let s = 1.3f64.sin();
        assert!(close(a.ixx, 2.5e-4 * (1.0 + 0.01 * s)));
        assert!(close(a.iyy, 2.32e-4 * (1.0 + 0.05 * s)));
        assert!(close(a.izz, 3.73e-4 * (1.0 + 0.03 * s)));
        assert!(close(a.m, 0.18 * (1.0 + 0.07 * s)));
        assert_eq!(
            (a.g, a.jr, a.l, a.omega_r),
            (nominal.g, nominal.jr, nominal.l, nominal.omega_r)
        );
        assert_eq!(v.airframe_at(&nominal, 0.0), nominal);
        let off = InertiaVariation {
            enabled: false,
            ..v
        };
        assert_eq!(off.airframe_at(&nominal, t), nominal);
    }

    #[test]
    fn the_mass_rate_is_the_derivative_of_the_mass() {
        let nominal = Airframe::default();
        let v = InertiaVariation {
            omega: 1.7,
            ..InertiaVariation::default()
        };
        let mass = |t: f64| v.airframe_at(&nominal, t).m;
        for t in [0.0, 0.9, 2.4, 6.0] {
            // A central difference, exact to O(e^2) = 1e-12 relative, rounding 1e-11.
            let e = 1e-6;
            let numeric = (mass(t + e) - mass(t - e)) / (2.0 * e);
            let rate = v.mass_rate(&nominal, t);
            assert!(
                (rate - numeric).abs() < 1e-9 * nominal.m,
                "{rate} vs {numeric}"
            );
        }
        let off = InertiaVariation {
            enabled: false,
            ..v
        };
        assert_eq!(off.mass_rate(&nominal, 1.0), 0.0);
    }
}
