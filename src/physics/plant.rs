//! The plant integrator behind the `Quadrotor` FMU.

use super::disturbance::{DisturbanceProfile, InertiaVariation};
use super::quadrotor::{
    Airframe, Coefficients, N_STATES, State, as_array, derivative_of, derivative_with,
    derivative_with_cosines, from_array, rk4_accumulate, rk4_stage,
};

/// Upper bound on the number of RK4 sub-steps of one [`Plant::advance`] call (about a
/// second of computation): a longer step is refused by [`Plant::check_step`] instead of
/// running for minutes.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// Relative excess of a step over a multiple of `max_step` that counts as rounding.
pub const SUBSTEP_TOLERANCE: f64 = 1e-9;

/// The quadrotor with its disturbance profile and its time-varying inertia.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    /// Nominal airframe (Table 1); the inertia variation scales it.
    pub airframe: Airframe,
    /// Exogenous disturbances (eq. 37).
    pub disturbance: DisturbanceProfile,
    /// Time-varying inertia and mass (eq. 38).
    pub inertia: InertiaVariation,
    /// Largest RK4 sub-step (s).
    pub max_step: f64,
}

impl Default for Plant {
    /// Table 1, eq. 37 and eq. 38, RK4 sub-steps of at most 0.1 ms, the `Quadrotor` FMU's
    /// default (1 ms changes the closed-loop metrics by less than 1e-15 but leaves less
    /// margin for longer communication steps).
    fn default() -> Self {
        Self {
            airframe: Airframe::default(),
            disturbance: DisturbanceProfile::default(),
            inertia: InertiaVariation::default(),
            max_step: 1e-4,
        }
    }
}

impl Plant {
    /// Number of equal RK4 sub-steps for a step of length `h`: `ceil(h / max_step)`, at
    /// least 1 and at most [`MAX_SUBSTEPS`]. A non-positive or non-finite `max_step` means
    /// one sub-step.
    pub fn substeps(&self, h: f64) -> usize {
        if !(self.max_step > 0.0 && self.max_step.is_finite() && h.is_finite() && h > 0.0) {
            return 1;
        }
        // A step that exceeds a multiple of `max_step` only by rounding (a master's
        // `t_{k+1} - t_k` is 1e-3 give or take an ulp) takes that multiple: otherwise the
        // sub-step count, and with it the cost and the trajectory's last bits, would
        // wobble from step to step.
        let n = (h / self.max_step * (1.0 - SUBSTEP_TOLERANCE)).ceil();
        if n >= MAX_SUBSTEPS as f64 {
            MAX_SUBSTEPS
        } else if n >= 1.0 {
            n as usize
        } else {
            1
        }
    }

    /// Refuse a step of length `h` that needs more than [`MAX_SUBSTEPS`] sub-steps, with a
    /// message saying what to change.
    pub fn check_step(&self, h: f64) -> Result<(), String> {
        let needed = h / self.max_step * (1.0 - SUBSTEP_TOLERANCE);
        if needed.is_finite() && needed <= MAX_SUBSTEPS as f64 {
            return Ok(());
        }
        Err(format!(
            "a step of {h} s needs {needed:.3e} RK4 sub-steps of at most max_step = {} s, more than the {MAX_SUBSTEPS} one step may take; take shorter communication steps or raise max_step",
            self.max_step
        ))
    }

    /// The airframe at time `t` (nominal scaled by the inertia variation).
    pub fn airframe_at(&self, t: f64) -> Airframe {
        self.inertia.airframe_at(&self.airframe, t)
    }

    /// The rate of the mass at `t` (kg/s), see [`InertiaVariation::mass_rate`].
    pub fn mass_rate_at(&self, t: f64) -> f64 {
        self.inertia.mass_rate(&self.airframe, t)
    }

    /// The applied mismatched disturbance at `t`: profile plus the external input `d_ext`.
    pub fn mismatched_at(&self, t: f64, d_ext: &[f64; 4]) -> [f64; 4] {
        let profile = self.disturbance.mismatched(t);
        std::array::from_fn(|i| profile[i] + d_ext[i])
    }

    /// The applied matched disturbance at `t`.
    pub fn matched_at(&self, t: f64) -> [f64; 4] {
        self.disturbance.matched(t)
    }

    /// The state derivative at `t` with the disturbance law of one side of the onset
    /// (`active`: after it), as a Model Exchange integrator needs it: the same right-hand
    /// side as [`Plant::advance`] integrates.
    pub fn derivative_at(
        &self,
        t: f64,
        x: &[f64; N_STATES],
        u: &[f64; 4],
        d_ext: &[f64; 4],
        active: bool,
    ) -> [f64; N_STATES] {
        let (profile, dm) = self.disturbance.both_on_side(t, active);
        let d: [f64; 4] = std::array::from_fn(|i| profile[i] + d_ext[i]);
        derivative_of(&self.airframe_at(t), x, u, &d, &dm)
    }

    /// Advance `x` from `t` over `h` with `u` and the external mismatched disturbance
    /// `d_ext` held constant, by RK4 with `n = ceil(h / max_step)` equal sub-steps.
    ///
    /// The disturbance and the airframe are evaluated at the RK stage times, so the result
    /// does not depend on how an interval is cut into communication steps (beyond RK4's own
    /// truncation error). A sub-step that contains the disturbance onset strictly inside is
    /// split there, so the switch happens exactly at the onset. The caller guarantees `h > 0`
    /// finite; the result is not checked for finiteness (an adapter checks its outputs).
    pub fn advance(&self, x: &State, t: f64, h: f64, u: &[f64; 4], d_ext: &[f64; 4]) -> State {
        let n = self.substeps(h);
        let mut state = *as_array(x);
        let mut t_start = t;
        let mut forcing = ForcingCache::default();
        for j in 1..=n {
            // Sub-step ends are computed from t, not accumulated, so the last one is t + h.
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            if self.disturbance.onset_inside(t_start, t_end) {
                let onset = self.disturbance.onset;
                state = self.one_sided_step(&state, t_start, onset, u, d_ext, &mut forcing);
                state = self.one_sided_step(&state, onset, t_end, u, d_ext, &mut forcing);
            } else {
                state = self.one_sided_step(&state, t_start, t_end, u, d_ext, &mut forcing);
            }
            t_start = t_end;
        }
        from_array(state)
    }

    /// One RK4 step over `[t_start, t_end]`, an interval that does not contain the onset
    /// strictly inside; the disturbance law is the one of that side of the onset.
    ///
    /// The classical RK4 stages written out on plain arrays (the generic
    /// [`rk4_step`](super::quadrotor::rk4_step) with the same operations in the same order
    /// gives the same bits; a test checks it), with the time-dependent terms taken from the
    /// cache by reference.
    #[inline]
    fn one_sided_step(
        &self,
        x: &[f64; N_STATES],
        t_start: f64,
        t_end: f64,
        u: &[f64; 4],
        d_ext: &[f64; 4],
        forcing: &mut ForcingCache,
    ) -> [f64; N_STATES] {
        let cosines = (x[0].cos(), x[2].cos());
        self.one_sided_step_from(x, cosines, t_start, t_end, u, d_ext, forcing)
    }

    /// [`Self::one_sided_step`] given `(cos(x[0]), cos(x[2]))` of the start state, for a
    /// caller that has them already (the vehicle's horizontal rule evaluates them at every
    /// sub-step end): the same values into the same operations, so the same bits.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn one_sided_step_from(
        &self,
        x: &[f64; N_STATES],
        (cos_phi, cos_theta): (f64, f64),
        t_start: f64,
        t_end: f64,
        u: &[f64; 4],
        d_ext: &[f64; 4],
        forcing: &mut ForcingCache,
    ) -> [f64; N_STATES] {
        let active = self.disturbance.is_active(t_start);
        let h = t_end - t_start;
        let t_mid = t_start + 0.5 * h;
        let half = 0.5 * h;
        // The weighted sum k1 + 2 k2 + 2 k3 + k4 is accumulated stage by stage, in the order
        // in which the formula adds its terms (so the same bits): only x, the sum and one
        // stage are live across the calls of cos, not all four slopes.
        let f = forcing.at(self, t_start, active, d_ext);
        let k = derivative_with_cosines(&f.coefficients, x, u, &f.d, &f.dm, cos_phi, cos_theta);
        let mut sum = k;
        let f_mid = forcing.at(self, t_mid, active, d_ext);
        let k = f_mid.derivative(&rk4_stage(x, &k, half), u);
        rk4_accumulate(&mut sum, &k, 2.0);
        let k = f_mid.derivative(&rk4_stage(x, &k, half), u);
        rk4_accumulate(&mut sum, &k, 2.0);
        let k = forcing
            .at(self, t_end, active, d_ext)
            .derivative(&rk4_stage(x, &k, h), u);
        rk4_accumulate(&mut sum, &k, 1.0);
        let sixth = h / 6.0;
        std::array::from_fn(|i| x[i] + sixth * sum[i])
    }
}

/// The time-dependent terms of the right-hand side at one time: the airframe's coefficients
/// (the inertia varies) and the mismatched and matched disturbances.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Forcing {
    pub(crate) coefficients: Coefficients,
    pub(crate) d: [f64; 4],
    pub(crate) dm: [f64; 4],
}

impl Forcing {
    #[inline(always)]
    fn derivative(&self, x: &[f64; N_STATES], u: &[f64; 4]) -> [f64; N_STATES] {
        derivative_with(&self.coefficients, x, u, &self.d, &self.dm)
    }
}

/// The [`Forcing`] at the last time it was evaluated. RK4 needs it at three times per
/// sub-step, the mid-point twice and the end again as the next sub-step's start; the cache
/// computes each time once, in place, with the same result bit for bit.
#[derive(Default)]
pub(crate) struct ForcingCache {
    /// The time's bits and the side of the onset the forcing holds, if any.
    key: Option<(u64, bool)>,
    forcing: Forcing,
}

impl ForcingCache {
    #[inline(always)]
    pub(crate) fn at(&mut self, plant: &Plant, t: f64, active: bool, d_ext: &[f64; 4]) -> &Forcing {
        let key = Some((t.to_bits(), active));
        if self.key != key {
            self.refresh(plant, t, active, d_ext);
            self.key = key;
        }
        &self.forcing
    }

    #[inline(never)]
    fn refresh(&mut self, plant: &Plant, t: f64, active: bool, d_ext: &[f64; 4]) {
        let (profile, dm) = plant.disturbance.both_on_side(t, active);
        let f = &mut self.forcing;
        f.coefficients = plant.airframe_at(t).coefficients();
        for i in 0..4 {
            f.d[i] = profile[i] + d_ext[i];
        }
        f.dm = dm;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::physics::quadrotor::rk4_step;

    /// The integrator as first written: the generic RK4 over `derivative_of`, every term
    /// evaluated afresh at every stage. [`Plant::advance`] must give the same bits.
    fn advance_reference(
        plant: &Plant,
        x: &State,
        t: f64,
        h: f64,
        u: &[f64; 4],
        d_ext: &[f64; 4],
    ) -> State {
        let n = plant.substeps(h);
        let mut state = *as_array(x);
        let mut t_start = t;
        let step = |state: &[f64; N_STATES], a: f64, b: f64| {
            let active = plant.disturbance.is_active(a);
            let rhs = |t: f64, x: &[f64; N_STATES]| -> Result<_, ()> {
                let (profile, dm) = plant.disturbance.both_on_side(t, active);
                let d: [f64; 4] = std::array::from_fn(|i| profile[i] + d_ext[i]);
                Ok(derivative_of(&plant.airframe_at(t), x, u, &d, &dm))
            };
            rk4_step(a, b, state, rhs).unwrap()
        };
        for j in 1..=n {
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            if plant.disturbance.onset_inside(t_start, t_end) {
                let onset = plant.disturbance.onset;
                state = step(&step(&state, t_start, onset), onset, t_end);
            } else {
                state = step(&state, t_start, t_end);
            }
            t_start = t_end;
        }
        from_array(state)
    }

    #[test]
    fn the_written_out_integrator_gives_the_bits_of_the_generic_one() {
        let plant = Plant {
            airframe: Airframe {
                omega_r: 40.0,
                ..Airframe::default()
            },
            disturbance: DisturbanceProfile {
                onset: 0.0105,
                matched_amplitude: [0.3, -0.2, 0.1, 0.05],
                ..DisturbanceProfile::default()
            },
            ..Plant::default()
        };
        let mut a = State::from_column_slice(&[0.2, -0.1, 0.15, 0.3, -0.4, 0.2, 1.0, -0.5]);
        let mut b = a;
        let u = [0.01, -0.02, 0.005, 1.9];
        let d_ext = [0.01, 0.0, -0.02, 0.03];
        let mut t = 0.0;
        // Steps of varying length across the onset, some not a multiple of max_step.
        for k in 0..60 {
            let h = [1e-3, 7.3e-4, 2.5e-3][k % 3];
            a = plant.advance(&a, t, h, &u, &d_ext);
            b = advance_reference(&plant, &b, t, h, &u, &d_ext);
            t += h;
        }
        let bits = |x: &State| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
    }

    pub(crate) fn quiet_plant() -> Plant {
        Plant {
            disturbance: DisturbanceProfile {
                enabled: false,
                ..DisturbanceProfile::default()
            },
            inertia: InertiaVariation {
                enabled: false,
                ..InertiaVariation::default()
            },
            ..Plant::default()
        }
    }

    fn run(plant: &Plant, x0: &State, t0: f64, step: f64, steps: usize, u: &[f64; 4]) -> State {
        let mut x = *x0;
        for k in 0..steps {
            x = plant.advance(&x, t0 + k as f64 * step, step, u, &[0.0; 4]);
        }
        x
    }

    #[test]
    fn free_fall_matches_the_parabola() {
        let plant = quiet_plant();
        let mut x0 = State::zeros();
        x0[6] = 10.0;
        x0[7] = 1.5;
        let x = run(&plant, &x0, 0.0, 0.01, 200, &[0.0; 4]);
        let t = 2.0;
        assert!((x[6] - (10.0 + 1.5 * t - 0.5 * 9.81 * t * t)).abs() < 1e-10);
        assert!((x[7] - (1.5 - 9.81 * t)).abs() < 1e-10);
    }

    #[test]
    fn hover_thrust_holds_the_altitude_exactly() {
        let plant = quiet_plant();
        let mut x0 = State::zeros();
        x0[6] = 2.0;
        let u = [0.0, 0.0, 0.0, plant.airframe.hover_thrust()];
        let x = run(&plant, &x0, 0.0, 1e-3, 5000, &u);
        assert!((x[6] - 2.0).abs() < 1e-12, "z = {}", x[6]);
        assert!(x[7].abs() < 1e-12);
    }

    #[test]
    fn constant_attitude_input_is_a_double_integrator() {
        let plant = quiet_plant();
        let [b1, b2, b3, _] = plant.airframe.input_coefficients();
        let t = 0.5;
        for (channel, b) in [(0usize, b1), (1, b2), (2, b3)] {
            let mut u = [0.0, 0.0, 0.0, plant.airframe.hover_thrust()];
            u[channel] = 1e-3;
            let x = run(&plant, &State::zeros(), 0.0, 1e-3, 500, &u);
            let p = x[2 * channel];
            let want = b * 1e-3 * t * t / 2.0;
            assert!(
                (p - want).abs() < 1e-12 * want.abs().max(1.0),
                "channel {channel}: {p} vs {want}"
            );
            assert!((x[2 * channel + 1] - b * 1e-3 * t).abs() < 1e-12);
        }
    }

    /// A nonlinear case: all channels moving, gyroscopic terms, disturbance and inertia on.
    fn nonlinear_case() -> (Plant, State, [f64; 4]) {
        let plant = Plant {
            airframe: Airframe {
                omega_r: 40.0,
                ..Airframe::default()
            },
            disturbance: DisturbanceProfile {
                onset: 0.0,
                omega: 3.0,
                ..DisturbanceProfile::default()
            },
            inertia: InertiaVariation {
                omega: 5.0,
                ..InertiaVariation::default()
            },
            max_step: 1e-3,
        };
        let x0 = State::from_column_slice(&[0.3, 2.0, -0.2, -3.0, 0.1, 4.0, 1.0, 0.5]);
        (plant, x0, [1e-3, -2e-3, 3e-3, 2.5])
    }

    #[test]
    fn rk4_converges_with_order_four() {
        let (plant, x0, u) = nonlinear_case();
        let horizon = 0.4;
        let solve =
            |max_step: f64| Plant { max_step, ..plant }.advance(&x0, 0.0, horizon, &u, &[0.0; 4]);
        let reference = solve(horizon / 6400.0);
        let err = |max_step: f64| (solve(max_step) - reference).norm();
        let coarse = err(horizon / 40.0);
        let fine = err(horizon / 80.0);
        let ratio = coarse / fine;
        assert!(
            (13.0..19.0).contains(&ratio),
            "error ratio {ratio} ({coarse} / {fine})"
        );
    }

    #[test]
    fn one_step_equals_two_half_steps() {
        let (plant, x0, u) = nonlinear_case();
        let plant = Plant {
            max_step: 5e-4,
            ..plant
        };
        let t0 = 0.123;
        let one = plant.advance(&x0, t0, 1e-3, &u, &[0.1; 4]);
        let half = plant.advance(&x0, t0, 5e-4, &u, &[0.1; 4]);
        let two = plant.advance(&half, t0 + 5e-4, 5e-4, &u, &[0.1; 4]);
        assert!(
            (one - two).amax() < 1e-12,
            "difference {}",
            (one - two).amax()
        );
    }

    #[test]
    fn onset_inside_a_step_is_split_exactly() {
        // The disturbance is a pure kinematic input: with zero rates and no input, phi only
        // integrates d1, so phi(t) = integral of 0.6*sin(0.4 t) from the onset on.
        let plant = Plant {
            inertia: InertiaVariation {
                enabled: false,
                ..InertiaVariation::default()
            },
            max_step: 1.0,
            ..Plant::default()
        };
        let x = plant.advance(&State::zeros(), 5.9996, 1e-3, &[0.0; 4], &[0.0; 4]);
        let exact = 0.6 / 0.4 * ((0.4f64 * 6.0).cos() - (0.4f64 * 6.0006).cos());
        assert!((x[0] - exact).abs() < 1e-15, "{} vs {exact}", x[0]);
        // A step ending exactly at the onset sees no disturbance at all.
        let before = plant.advance(&State::zeros(), 5.999, 1e-3, &[0.0; 4], &[0.0; 4]);
        assert_eq!(before[0], 0.0);
    }

    #[test]
    fn substep_count_is_guarded() {
        let plant = Plant {
            max_step: 1e-3,
            ..Plant::default()
        };
        assert_eq!(plant.substeps(1e-3), 1);
        assert_eq!(plant.substeps(1.5e-3), 2);
        // A master's step t_{k+1} - t_k is 1 ms up to rounding: no extra sub-step for that.
        let k = 4711.0_f64;
        let rounded = (k + 1.0) * 1e-3 - k * 1e-3;
        assert_ne!(rounded, 1e-3);
        assert_eq!(plant.substeps(rounded), 1);
        let fine = Plant {
            max_step: 1e-4,
            ..plant
        };
        assert_eq!(fine.substeps(rounded), 10);
        assert_eq!(plant.substeps(1e-3 * (1.0 + 1e-6)), 2);
        assert_eq!(plant.substeps(1e-9), 1);
        assert_eq!(
            Plant {
                max_step: 0.0,
                ..plant
            }
            .substeps(1.0),
            1
        );
        assert_eq!(
            Plant {
                max_step: f64::NAN,
                ..plant
            }
            .substeps(1.0),
            1
        );
        assert_eq!(
            Plant {
                max_step: 1e-300,
                ..plant
            }
            .substeps(1.0),
            MAX_SUBSTEPS
        );
    }
}
