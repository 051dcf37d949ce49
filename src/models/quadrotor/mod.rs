//! The `Quadrotor` FMU: the plant of [`crate::physics`] behind the variable table of
//! [`variables`].

pub mod variables;

use crate::fmi::model::{Model, StateReader, StateWriter, StepError};
use crate::fmi::spec::ModelInfo;
use crate::physics::{Airframe, DisturbanceProfile, InertiaVariation, Plant, State};
use variables::vr;

/// State of one `Quadrotor` instance.
#[derive(Clone, Debug)]
pub struct QuadrotorFmu {
    plant: Plant,
    /// Initial state, from the parameters `phi0` ... `dz0`.
    initial: State,
    state: State,
    /// Control inputs U1..U4, held over each communication step.
    u: [f64; 4],
    /// External mismatched disturbance inputs, held over each communication step.
    d_ext: [f64; 4],
    time: f64,
}

/// Equations and interpretation decisions, for `documentation/index.html`.
pub const NOTES_HTML: &str = include_str!("notes.html");

impl QuadrotorFmu {
    /// The plant state `[phi, dphi, theta, dtheta, psi, dpsi, z, dz]`.
    pub fn state(&self) -> &State {
        &self.state
    }
}

/// Largest magnitude a state may reach before a step is called diverged: far beyond any
/// physical flight, well below overflow.
const DIVERGENCE_LIMIT: f64 = 1e12;

const STATE_NAMES: [&str; 8] = ["phi", "dphi", "theta", "dtheta", "psi", "dpsi", "z", "dz"];

impl Model for QuadrotorFmu {
    const INFO: &'static ModelInfo = &variables::INFO;
    const GUID: &'static str = env!("QUADROTOR_GUID");

    fn new() -> Self {
        Self {
            plant: Plant {
                airframe: Airframe::default(),
                disturbance: DisturbanceProfile::default(),
                inertia: InertiaVariation::default(),
                max_step: 1e-4,
            },
            initial: State::zeros(),
            state: State::zeros(),
            u: [0.0; 4],
            d_ext: [0.0; 4],
            time: 0.0,
        }
    }

    fn get_real(&self, r: u32) -> f64 {
        let a = &self.plant.airframe;
        let d = &self.plant.disturbance;
        let i = &self.plant.inertia;
        match r {
            vr::U1..=vr::U4 => self.u[(r - vr::U1) as usize],
            vr::D1_EXT..=vr::D4_EXT => self.d_ext[(r - vr::D1_EXT) as usize],
            vr::PHI..=vr::DZ => self.state[(r - vr::PHI) as usize],
            vr::D1..=vr::D4 => {
                let k = (r - vr::D1) as usize;
                d.mismatched(self.time)[k] + self.d_ext[k]
            }
            vr::DM1..=vr::DM4 => d.matched(self.time)[(r - vr::DM1) as usize],
            vr::M => a.m,
            vr::G => a.g,
            vr::JR => a.jr,
            vr::IXX => a.ixx,
            vr::IYY => a.iyy,
            vr::IZZ => a.izz,
            vr::L => a.l,
            vr::OMEGA_R => a.omega_r,
            vr::PHI0..=vr::DZ0 => self.initial[(r - vr::PHI0) as usize],
            vr::DIST_ONSET => d.onset,
            vr::DIST_OMEGA => d.omega,
            vr::D1_AMP..=vr::D4_AMP => d.mismatched_amplitude[(r - vr::D1_AMP) as usize],
            vr::DM1_AMP..=vr::DM4_AMP => d.matched_amplitude[(r - vr::DM1_AMP) as usize],
            vr::ALPHA1..=vr::ALPHA4 => i.alpha_percent[(r - vr::ALPHA1) as usize],
            vr::INERTIA_OMEGA => i.omega,
            vr::MAX_STEP => self.plant.max_step,
            _ => f64::NAN,
        }
    }

    fn set_real(&mut self, r: u32, value: f64) {
        let a = &mut self.plant.airframe;
        let d = &mut self.plant.disturbance;
        let i = &mut self.plant.inertia;
        match r {
            vr::U1..=vr::U4 => self.u[(r - vr::U1) as usize] = value,
            vr::D1_EXT..=vr::D4_EXT => self.d_ext[(r - vr::D1_EXT) as usize] = value,
            vr::M => a.m = value,
            vr::G => a.g = value,
            vr::JR => a.jr = value,
            vr::IXX => a.ixx = value,
            vr::IYY => a.iyy = value,
            vr::IZZ => a.izz = value,
            vr::L => a.l = value,
            vr::OMEGA_R => a.omega_r = value,
            vr::PHI0..=vr::DZ0 => self.initial[(r - vr::PHI0) as usize] = value,
            vr::DIST_ONSET => d.onset = value,
            vr::DIST_OMEGA => d.omega = value,
            vr::D1_AMP..=vr::D4_AMP => d.mismatched_amplitude[(r - vr::D1_AMP) as usize] = value,
            vr::DM1_AMP..=vr::DM4_AMP => d.matched_amplitude[(r - vr::DM1_AMP) as usize] = value,
            vr::ALPHA1..=vr::ALPHA4 => i.alpha_percent[(r - vr::ALPHA1) as usize] = value,
            vr::INERTIA_OMEGA => i.omega = value,
            vr::MAX_STEP => self.plant.max_step = value,
            _ => {}
        }
    }

    fn get_boolean(&self, r: u32) -> bool {
        match r {
            vr::DIST_ENABLED => self.plant.disturbance.enabled,
            vr::DIST_SMOOTH_START => self.plant.disturbance.smooth_start,
            vr::INERTIA_ENABLED => self.plant.inertia.enabled,
            _ => false,
        }
    }

    fn set_boolean(&mut self, r: u32, value: bool) {
        match r {
            vr::DIST_ENABLED => self.plant.disturbance.enabled = value,
            vr::DIST_SMOOTH_START => self.plant.disturbance.smooth_start = value,
            vr::INERTIA_ENABLED => self.plant.inertia.enabled = value,
            _ => {}
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.state = self.initial;
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), StepError> {
        let next = self
            .plant
            .advance(&self.state, time, step, &self.u, &self.d_ext);
        if let Some(k) = next
            .iter()
            .position(|x| !x.is_finite() || x.abs() > DIVERGENCE_LIMIT)
        {
            return Err(StepError::Discard(format!(
                "the state diverged: {} would be {} at t = {} s (inputs U = {:?})",
                STATE_NAMES[k],
                next[k],
                time + step,
                self.u
            )));
        }
        self.state = next;
        self.time = time + step;
        Ok(())
    }

    fn save(&self, out: &mut StateWriter) {
        let a = &self.plant.airframe;
        let d = &self.plant.disturbance;
        let i = &self.plant.inertia;
        out.f64s(&[a.m, a.g, a.jr, a.ixx, a.iyy, a.izz, a.l, a.omega_r]);
        out.bool(d.enabled);
        out.f64(d.onset);
        out.f64s(&d.mismatched_amplitude);
        out.f64s(&d.matched_amplitude);
        out.f64(d.omega);
        out.bool(d.smooth_start);
        out.bool(i.enabled);
        out.f64s(&i.alpha_percent);
        out.f64(i.omega);
        out.f64(self.plant.max_step);
        out.f64s(self.initial.as_slice());
        out.f64s(self.state.as_slice());
        out.f64s(&self.u);
        out.f64s(&self.d_ext);
        out.f64(self.time);
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), String> {
        let mut airframe = [0.0; 8];
        input.f64s(&mut airframe)?;
        let [m, g, jr, ixx, iyy, izz, l, omega_r] = airframe;
        self.plant.airframe = Airframe {
            m,
            g,
            jr,
            ixx,
            iyy,
            izz,
            l,
            omega_r,
        };
        let d = &mut self.plant.disturbance;
        d.enabled = input.bool()?;
        d.onset = input.f64()?;
        input.f64s(&mut d.mismatched_amplitude)?;
        input.f64s(&mut d.matched_amplitude)?;
        d.omega = input.f64()?;
        d.smooth_start = input.bool()?;
        let i = &mut self.plant.inertia;
        i.enabled = input.bool()?;
        input.f64s(&mut i.alpha_percent)?;
        i.omega = input.f64()?;
        self.plant.max_step = input.f64()?;
        input.f64s(self.initial.as_mut_slice())?;
        input.f64s(self.state.as_mut_slice())?;
        input.f64s(&mut self.u)?;
        input.f64s(&mut self.d_ext)?;
        self.time = input.f64()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::spec::Start;

    #[test]
    fn value_references_are_table_positions() {
        for (index, v) in variables::VARIABLES.iter().enumerate() {
            assert_eq!(v.vr as usize, index, "{}", v.name);
        }
    }

    #[test]
    fn every_variable_reads_back_its_start_value() {
        let mut model = QuadrotorFmu::new();
        for v in variables::VARIABLES {
            match v.start {
                Start::Real(Some(x)) => {
                    model.set_real(v.vr, x);
                    assert_eq!(model.get_real(v.vr), x, "{}", v.name);
                }
                Start::Boolean(Some(b)) => {
                    model.set_boolean(v.vr, !b);
                    assert_eq!(model.get_boolean(v.vr), !b, "{}", v.name);
                    model.set_boolean(v.vr, b);
                    assert_eq!(model.get_boolean(v.vr), b, "{}", v.name);
                }
                _ => {}
            }
        }
    }

    #[test]
    fn table_start_values_are_the_physics_defaults() {
        let mut model = QuadrotorFmu::new();
        for v in variables::VARIABLES {
            match v.start {
                Start::Real(Some(x)) => model.set_real(v.vr, x),
                Start::Boolean(Some(b)) => model.set_boolean(v.vr, b),
                _ => {}
            }
        }
        assert_eq!(model.plant.airframe, Airframe::default());
        assert_eq!(model.plant.disturbance, DisturbanceProfile::default());
        assert_eq!(model.plant.inertia, InertiaVariation::default());
        assert_eq!(model.plant.max_step, Plant::default().max_step);
    }

    #[test]
    fn every_real_variable_is_readable() {
        let model = QuadrotorFmu::new();
        for v in variables::VARIABLES {
            if let Start::Real(_) = v.start {
                assert!(model.get_real(v.vr).is_finite(), "{} is not mapped", v.name);
            }
        }
    }

    #[test]
    fn every_settable_real_is_stored() {
        use crate::fmi::spec::Causality;
        let mut model = QuadrotorFmu::new();
        for v in variables::VARIABLES {
            if matches!(v.start, Start::Real(_))
                && matches!(v.causality, Causality::Input | Causality::Parameter)
            {
                let probe = v.min.unwrap_or(0.0).max(0.5).min(v.max.unwrap_or(f64::MAX));
                model.set_real(v.vr, probe);
                assert_eq!(model.get_real(v.vr), probe, "{} is not stored", v.name);
            }
        }
    }
}
