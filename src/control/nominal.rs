//! The nominal model (eq. 7) in closed loop with the nominal SMC (eq. 13).
//!
//! The controller integrates its own copy of the plant with nominal parameters and no
//! disturbance. The nominal control is evaluated inside the integrator at every RK stage,
//! so the nominal model is the continuous-time closed loop, independent of the
//! communication step (up to RK4's truncation error).

use super::ControlError;
use super::reference::Reference;
use super::smc::{TrackingControl, TrackingGains, tracking_control};
use crate::physics::quadrotor::{as_array, derivative_of, from_array, rk4_step};
use crate::physics::{Airframe, N_STATES, State};

/// Upper bound on the RK4 sub-steps of one [`NominalModel::advance`] call.
pub const MAX_NOMINAL_SUBSTEPS: usize = 1_000_000;

/// The nominal model state with its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NominalModel {
    /// Nominal airframe (the controller's knowledge of the plant).
    pub airframe: Airframe,
    /// Nominal state `x_n`.
    pub state: State,
}

impl NominalModel {
    /// The nominal control `u_n` and sliding variables `s` at time `t`.
    pub fn control(
        &self,
        t: f64,
        reference: &Reference,
        gains: &TrackingGains,
    ) -> Result<TrackingControl, ControlError> {
        tracking_control(&self.airframe, &self.state, &reference.at(t), gains)
    }

    /// Integrates the nominal closed loop from `t` over `h` with `ceil(h / max_step)` RK4
    /// sub-steps. On error the state is left unchanged.
    pub fn advance(
        &mut self,
        t: f64,
        h: f64,
        max_step: f64,
        reference: &Reference,
        gains: &TrackingGains,
    ) -> Result<(), ControlError> {
        let n = substeps(h, max_step);
        let rhs = |time: f64, x: &[f64; N_STATES]| -> Result<[f64; N_STATES], ControlError> {
            let u =
                tracking_control(&self.airframe, &from_array(*x), &reference.at(time), gains)?.u;
            Ok(derivative_of(&self.airframe, x, &u, &[0.0; 4], &[0.0; 4]))
        };
        let mut x = *as_array(&self.state);
        let mut t_start = t;
        for j in 1..=n {
            let t_end = if j == n {
                t + h
            } else {
                t + h * (j as f64 / n as f64)
            };
            x = rk4_step(t_start, t_end, &x, &rhs)?;
            t_start = t_end;
        }
        if !x.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("nominal model state"));
        }
        self.state = from_array(x);
        Ok(())
    }
}

/// `ceil(h / max_step)`, at least 1 and at most [`MAX_NOMINAL_SUBSTEPS`].
fn substeps(h: f64, max_step: f64) -> usize {
    if !(max_step > 0.0 && max_step.is_finite() && h.is_finite() && h > 0.0) {
        return 1;
    }
    let n = (h / max_step).ceil();
    if n >= MAX_NOMINAL_SUBSTEPS as f64 {
        MAX_NOMINAL_SUBSTEPS
    } else if n >= 1.0 {
        n as usize
    } else {
        1
    }
}

#[cfg(test)]
// Channel loops index several per-channel arrays at once.
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::control::smc::SwitchingLaw;
    use crate::physics::{position_index, rate_index};

    fn gains(law: SwitchingLaw) -> TrackingGains {
        TrackingGains {
            c: [20.0, 14.0, 14.0, 14.0],
            k: [4.0; 4],
            eta: [2.0, 1.0, 1.8, 2.0],
            law,
            width: [0.01; 4],
        }
    }

    /// Reaching phase: s obeys s' = -k s - eta sgn(s); its exact solution for s0 > 0 is
    /// s(t) = (s0 + eta/k) exp(-k t) - eta/k until it reaches zero.
    #[test]
    fn nominal_sliding_variable_follows_the_reaching_law() {
        let g = gains(SwitchingLaw::Sign);
        let mut x0 = State::zeros();
        x0[0] = 0.3; // roll error 0.3 rad against a zero reference
        x0[6] = 2.0; // altitude on the reference
        let reference = Reference::External {
            time: 0.0,
            sample: Default::default(),
        };
        let mut ref_sample = reference.at(0.0);
        ref_sample.value[3] = 2.0;
        let reference = Reference::External {
            time: 0.0,
            sample: ref_sample,
        };
        let mut model = NominalModel {
            airframe: Airframe::default(),
            state: x0,
        };
        let s0 = g.c[0] * 0.3;
        let (k, eta) = (g.k[0], g.eta[0]);
        let step = 1e-3;
        for n in 1..=100 {
            model
                .advance((n - 1) as f64 * step, step, 1e-4, &reference, &g)
                .unwrap();
            let t = n as f64 * step;
            let s = model.control(t, &reference, &g).unwrap().s[0];
            let want = (s0 + eta / k) * (-k * t).exp() - eta / k;
            assert!((s - want).abs() < 1e-9, "t = {t}: s = {s}, want {want}");
        }
    }

    /// Sliding phase: starting on s = 0, e(t) = e0 exp(-c t) (eq. 17).
    #[test]
    fn error_decays_exponentially_on_the_surface() {
        for law in [SwitchingLaw::Sign, SwitchingLaw::BoundaryLayer] {
            let g = gains(law);
            let e0 = [0.1, -0.05, 0.2, -0.5];
            let mut x0 = State::zeros();
            for i in 0..4 {
                x0[position_index(i)] = e0[i];
                x0[rate_index(i)] = -g.c[i] * e0[i];
            }
            x0[6] += 2.0;
            let sample = crate::control::reference::ReferenceSample {
                value: [0.0, 0.0, 0.0, 2.0],
                ..Default::default()
            };
            let reference = Reference::External { time: 0.0, sample };
            let mut model = NominalModel {
                airframe: Airframe::default(),
                state: x0,
            };
            let step = 1e-3;
            for n in 1..=200 {
                model
                    .advance((n - 1) as f64 * step, step, 1e-3, &reference, &g)
                    .unwrap();
                let t = n as f64 * step;
                for i in 0..4 {
                    let e = model.state[position_index(i)] - sample.value[i];
                    let want = e0[i] * (-g.c[i] * t).exp();
                    // The boundary layer keeps s = 0 exactly; sgn with a finite sub-step
                    // chatters in a band |s| <~ eta*dt, i.e. |e - e_exact| <~ eta*dt/c.
                    let tolerance = match law {
                        SwitchingLaw::BoundaryLayer => 1e-9,
                        SwitchingLaw::Sign => g.eta[i] * step / g.c[i],
                    };
                    assert!(
                        (e - want).abs() < tolerance,
                        "{law:?} channel {i} t {t}: {e} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn substep_count_is_guarded() {
        assert_eq!(substeps(1e-3, 1e-3), 1);
        assert_eq!(substeps(1e-3, 3e-4), 4);
        assert_eq!(substeps(1e-3, 0.0), 1);
        assert_eq!(substeps(1.0, 1e-300), MAX_NOMINAL_SUBSTEPS);
    }
}
