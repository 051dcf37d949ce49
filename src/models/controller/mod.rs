//! The `NdoSmcController` FMU: the controller of [`crate::control`] behind the variable
//! table of [`variables`].

pub mod variables;

use crate::control::{
    ControlOutput, ControllerConfig, Mode, NdoSmc, ReferenceSample, SwitchingLaw, paper_reference,
};
use crate::fmi::model::{Model, StateReader, StateWriter, StepError};
use crate::fmi::spec::{Causality, ModelInfo, Start};
use crate::physics::State;
use variables::vr;

/// Design decisions of the controller, for `documentation/index.html`.
pub const NOTES_HTML: &str = include_str!("notes.html");

/// A parameter value of a preset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PresetValue {
    /// A Real parameter.
    Real(f64),
    /// An Integer parameter.
    Integer(i32),
    /// A Boolean parameter.
    Boolean(bool),
}

/// State of one `NdoSmcController` instance.
#[derive(Clone, Debug)]
pub struct ControllerFmu {
    /// Parameters as set; copied into the controller at initialization.
    config: ControllerConfig,
    /// The measured plant state, as last set.
    measured: State,
    /// The external reference, as last set.
    external_reference: ReferenceSample,
    /// The controller, from initialization on.
    controller: Option<NdoSmc>,
    /// The outputs for the current time.
    output: ControlOutput,
}

fn empty_output(config: &ControllerConfig) -> ControlOutput {
    ControlOutput {
        u: [0.0, 0.0, 0.0, config.airframe.hover_thrust()],
        d_hat: [0.0; 4],
        reference: paper_reference(0.0),
        nominal: State::zeros(),
        s: [0.0; 4],
        delta: [0.0; 4],
        gain: [0.0; 4],
        sample_age: 0.0,
    }
}

impl ControllerFmu {
    /// The controller's parameters as currently set.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The FMU's parameter values that `config` gives and the table's start values do not,
    /// as `name = value` pairs in table order: a preset such as the paper's gains
    /// ([`ControllerConfig::paper`]) in the terms a master sets.
    pub fn preset_values(config: &ControllerConfig) -> Vec<(&'static str, PresetValue)> {
        let defaults = Self::new();
        let preset = Self {
            config: *config,
            ..Self::new()
        };
        variables::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .filter_map(|v| {
                let (old, new) = match v.start {
                    Start::Real(_) => (
                        PresetValue::Real(defaults.get_real(v.vr)),
                        PresetValue::Real(preset.get_real(v.vr)),
                    ),
                    Start::Integer(_) => (
                        PresetValue::Integer(defaults.get_integer(v.vr)),
                        PresetValue::Integer(preset.get_integer(v.vr)),
                    ),
                    Start::Boolean(_) => (
                        PresetValue::Boolean(defaults.get_boolean(v.vr)),
                        PresetValue::Boolean(preset.get_boolean(v.vr)),
                    ),
                };
                (old != new).then_some((v.name, new))
            })
            .collect()
    }

    /// [`Self::preset_values`] as a JSON object.
    pub fn preset_json(config: &ControllerConfig) -> String {
        let entries: Vec<String> = Self::preset_values(config)
            .iter()
            .map(|(name, value)| {
                let text = match value {
                    PresetValue::Real(x) => format!("{x:?}"),
                    PresetValue::Integer(i) => i.to_string(),
                    PresetValue::Boolean(b) => b.to_string(),
                };
                format!("  \"{name}\": {text}")
            })
            .collect();
        format!("{{\n{}\n}}\n", entries.join(",\n"))
    }

    fn controller_mut(&mut self) -> Result<&mut NdoSmc, String> {
        let controller = self
            .controller
            .as_mut()
            .ok_or_else(|| "the controller is not initialized".to_string())?;
        controller.set_measurement(&self.measured);
        if self.config.use_external_reference {
            controller.set_external_reference(&self.external_reference);
        }
        Ok(controller)
    }

    fn per_channel(&mut self, r: u32, first: u32) -> Option<&mut f64> {
        let k = r.checked_sub(first)? as usize;
        let c = &mut self.config;
        let b = &mut c.bounds;
        let array = match first {
            vr::C1 => &mut c.c,
            vr::K_GAIN1 => &mut c.k,
            vr::ETA1 => &mut c.eta,
            vr::LAMBDA1 => &mut c.lambda,
            vr::H1 => &mut c.h,
            vr::BOUNDARY1 => &mut c.boundary,
            vr::NOMINAL_BOUNDARY1 => &mut c.nominal_boundary,
            vr::MAX_SWITCHING_SLOPE1 => &mut c.max_switching_slope,
            vr::RHO1 => &mut b.parameter_relative,
            vr::OBSERVER_ERROR_BOUND1 => &mut b.observer_error,
            vr::MISMATCHED_BOUND1 => &mut b.mismatched,
            vr::MATCHED_BOUND1 => &mut b.matched,
            vr::EPSILON1 => &mut b.epsilon,
            _ => return None,
        };
        array.get_mut(k)
    }

    /// The parameter arrays of four channels each, by the value reference of channel 1.
    const GAIN_ARRAYS: [u32; 13] = [
        vr::C1,
        vr::K_GAIN1,
        vr::ETA1,
        vr::LAMBDA1,
        vr::H1,
        vr::BOUNDARY1,
        vr::NOMINAL_BOUNDARY1,
        vr::MAX_SWITCHING_SLOPE1,
        vr::RHO1,
        vr::OBSERVER_ERROR_BOUND1,
        vr::MISMATCHED_BOUND1,
        vr::MATCHED_BOUND1,
        vr::EPSILON1,
    ];

    fn gain_slot(&mut self, r: u32) -> Option<&mut f64> {
        let first = Self::GAIN_ARRAYS
            .iter()
            .copied()
            .find(|&first| (first..first + 4).contains(&r))?;
        self.per_channel(r, first)
    }

    fn airframe_slot(&mut self, r: u32) -> Option<&mut f64> {
        let a = &mut self.config.airframe;
        Some(match r {
            vr::M => &mut a.m,
            vr::G => &mut a.g,
            vr::JR => &mut a.jr,
            vr::IXX => &mut a.ixx,
            vr::IYY => &mut a.iyy,
            vr::IZZ => &mut a.izz,
            vr::L => &mut a.l,
            vr::OMEGA_R => &mut a.omega_r,
            vr::SAMPLED_GAIN_LIMIT => &mut self.config.sampled_gain_limit,
            _ => return None,
        })
    }

    fn input_slot(&mut self, r: u32) -> Option<&mut f64> {
        match r {
            vr::PHI..=vr::DZ => self.measured.get_mut((r - vr::PHI) as usize),
            vr::PHI_REF_EXT..=vr::Z_REF_EXT_DD => {
                let k = (r - vr::PHI_REF_EXT) as usize;
                let (channel, order) = (k / 3, k % 3);
                let reference = &mut self.external_reference;
                let array = match order {
                    0 => &mut reference.value,
                    1 => &mut reference.rate,
                    _ => &mut reference.accel,
                };
                array.get_mut(channel)
            }
            _ => None,
        }
    }

    /// The storage of a Real input or parameter.
    fn slot(&mut self, r: u32) -> Option<&mut f64> {
        if (vr::PHI..=vr::Z_REF_EXT_DD).contains(&r) {
            self.input_slot(r)
        } else if (vr::C1..=vr::EPSILON4).contains(&r) {
            self.gain_slot(r)
        } else {
            self.airframe_slot(r)
        }
    }

    fn output_value(&self, r: u32) -> Option<f64> {
        let o = &self.output;
        let at = |array: &[f64; 4], first: u32| array.get((r - first) as usize).copied();
        match r {
            vr::U1..=vr::U4 => at(&o.u, vr::U1),
            vr::D_HAT1..=vr::D_HAT4 => at(&o.d_hat, vr::D_HAT1),
            vr::PHI_REF..=vr::Z_REF => at(&o.reference.value, vr::PHI_REF),
            vr::PHI_N..=vr::DZ_N => o.nominal.get((r - vr::PHI_N) as usize).copied(),
            vr::S1..=vr::S4 => at(&o.s, vr::S1),
            vr::DELTA1..=vr::DELTA4 => at(&o.delta, vr::DELTA1),
            vr::K1..=vr::K4 => at(&o.gain, vr::K1),
            _ => None,
        }
    }
}

impl Model for ControllerFmu {
    const INFO: &'static ModelInfo = &variables::INFO;
    const GUID: &'static str = env!("NDOSMCCONTROLLER_GUID");

    fn new() -> Self {
        let config = ControllerConfig::default();
        Self {
            output: empty_output(&config),
            config,
            measured: State::zeros(),
            external_reference: ReferenceSample::default(),
            controller: None,
        }
    }

    fn get_real(&self, r: u32) -> f64 {
        if let Some(value) = self.output_value(r) {
            return value;
        }
        // The slot look-ups are written once, for `&mut`; a read of an input or parameter
        // goes through a copy of them (rare: the outputs above are the hot path).
        let mut probe = Self {
            config: self.config,
            measured: self.measured,
            external_reference: self.external_reference,
            controller: None,
            output: self.output,
        };
        probe.slot(r).copied().unwrap_or(f64::NAN)
    }

    fn set_real(&mut self, r: u32, value: f64) {
        if let Some(slot) = self.slot(r) {
            *slot = value;
        }
    }

    fn get_integer(&self, r: u32) -> i32 {
        match r {
            vr::MODE => self.config.mode.index(),
            vr::SWITCHING => self.config.switching.index(),
            _ => 0,
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) {
        // The table's ranges guarantee a valid index.
        match r {
            vr::MODE => self.config.mode = Mode::from_index(value).unwrap_or(self.config.mode),
            vr::SWITCHING => {
                self.config.switching =
                    SwitchingLaw::from_index(value).unwrap_or(self.config.switching)
            }
            _ => {}
        }
    }

    fn get_boolean(&self, r: u32) -> bool {
        match r {
            vr::USE_EXTERNAL_REFERENCE => self.config.use_external_reference,
            vr::PREDICT_STALE_SAMPLES => self.config.predict_stale_samples,
            _ => false,
        }
    }

    fn set_boolean(&mut self, r: u32, value: bool) {
        match r {
            vr::USE_EXTERNAL_REFERENCE => self.config.use_external_reference = value,
            vr::PREDICT_STALE_SAMPLES => self.config.predict_stale_samples = value,
            _ => {}
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let mut controller = NdoSmc::new(self.config).map_err(|e| e.to_string())?;
        controller
            .initialize(start_time, &self.measured)
            .map_err(|e| e.to_string())?;
        self.controller = Some(controller);
        self.update_outputs(start_time)
    }

    fn update_outputs(&mut self, time: f64) -> Result<(), String> {
        let output = self
            .controller_mut()?
            .output(time)
            .map_err(|e| format!("cannot compute the control at t = {time} s: {e}"))?;
        self.output = output;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), StepError> {
        let controller = self.controller_mut().map_err(StepError::Error)?;
        controller
            .advance(time, step)
            .map_err(|e| StepError::Discard(format!("the controller cannot advance: {e}")))
    }

    fn save(&self, out: &mut StateWriter) {
        // The parameters as set, through the table (so that even a configuration the
        // controller would refuse round-trips), then the running controller if any, then the
        // inputs and outputs as last seen.
        for v in variables::VARIABLES {
            if v.causality != Causality::Parameter {
                continue;
            }
            match v.start {
                Start::Real(_) => out.f64(self.get_real(v.vr)),
                Start::Integer(_) => out.i32(self.get_integer(v.vr)),
                Start::Boolean(_) => out.bool(self.get_boolean(v.vr)),
            }
        }
        let mut running = Vec::new();
        if let Some(controller) = &self.controller {
            controller.save(&mut running);
        }
        out.bool(self.controller.is_some());
        out.i32(running.len() as i32);
        out.f64s(&running);
        out.f64s(self.measured.as_slice());
        for part in [
            &self.external_reference.value,
            &self.external_reference.rate,
            &self.external_reference.accel,
        ] {
            out.f64s(part);
        }
        let o = &self.output;
        for part in [&o.u, &o.d_hat, &o.s, &o.delta, &o.gain] {
            out.f64s(part);
        }
        for part in [&o.reference.value, &o.reference.rate, &o.reference.accel] {
            out.f64s(part);
        }
        out.f64s(o.nominal.as_slice());
        out.f64(o.sample_age);
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), String> {
        for v in variables::VARIABLES {
            if v.causality != Causality::Parameter {
                continue;
            }
            match v.start {
                Start::Real(_) => self.set_real(v.vr, input.f64()?),
                Start::Integer(_) => self.set_integer(v.vr, input.i32()?),
                Start::Boolean(_) => self.set_boolean(v.vr, input.bool()?),
            }
        }
        let initialized = input.bool()?;
        let n = usize::try_from(input.i32()?).map_err(|_| "bad block length".to_string())?;
        // The length comes from outside: never allocate more than the bytes that are there.
        if n > input.remaining() / 8 {
            return Err("serialized FMU state is truncated".to_string());
        }
        let mut running = vec![0.0; n];
        input.f64s(&mut running)?;
        self.controller = if initialized {
            Some(NdoSmc::load(&running).map_err(|e| e.to_string())?)
        } else {
            None
        };
        input.f64s(self.measured.as_mut_slice())?;
        let r = &mut self.external_reference;
        input.f64s(&mut r.value)?;
        input.f64s(&mut r.rate)?;
        input.f64s(&mut r.accel)?;
        let o = &mut self.output;
        input.f64s(&mut o.u)?;
        input.f64s(&mut o.d_hat)?;
        input.f64s(&mut o.s)?;
        input.f64s(&mut o.delta)?;
        input.f64s(&mut o.gain)?;
        input.f64s(&mut o.reference.value)?;
        input.f64s(&mut o.reference.rate)?;
        input.f64s(&mut o.reference.accel)?;
        input.f64s(o.nominal.as_mut_slice())?;
        o.sample_age = input.f64()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_start_values() -> ControllerFmu {
        let mut model = ControllerFmu::new();
        for v in variables::VARIABLES {
            match v.start {
                Start::Real(Some(x)) => model.set_real(v.vr, x),
                Start::Integer(Some(x)) => model.set_integer(v.vr, x),
                Start::Boolean(Some(x)) => model.set_boolean(v.vr, x),
                _ => {}
            }
        }
        model
    }

    #[test]
    fn value_references_are_table_positions() {
        for (index, v) in variables::VARIABLES.iter().enumerate() {
            assert_eq!(v.vr as usize, index, "{}", v.name);
        }
    }

    #[test]
    fn table_start_values_are_the_default_tuning() {
        assert_eq!(with_start_values().config, ControllerConfig::default());
    }

    #[test]
    fn every_settable_variable_is_stored_and_read_back() {
        let mut model = ControllerFmu::new();
        for v in variables::VARIABLES {
            if !matches!(v.causality, Causality::Input | Causality::Parameter) {
                continue;
            }
            match v.start {
                Start::Real(_) => {
                    let probe = 0.5f64.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
                    model.set_real(v.vr, probe);
                    assert_eq!(model.get_real(v.vr), probe, "{} is not stored", v.name);
                }
                Start::Integer(_) => {
                    model.set_integer(v.vr, 0);
                    assert_eq!(model.get_integer(v.vr), 0, "{}", v.name);
                }
                Start::Boolean(_) => {
                    model.set_boolean(v.vr, true);
                    assert!(model.get_boolean(v.vr), "{}", v.name);
                }
            }
        }
    }

    #[test]
    fn the_paper_preset_sets_the_papers_gains() {
        let values = ControllerFmu::preset_values(&ControllerConfig::paper());
        let get = |name: &str| values.iter().find(|(n, _)| *n == name).map(|(_, v)| *v);
        assert_eq!(get("c1"), Some(PresetValue::Real(20.0)));
        assert_eq!(get("c2"), Some(PresetValue::Real(14.0)));
        assert_eq!(get("h3"), Some(PresetValue::Real(30.0)));
        assert_eq!(get("lambda3"), Some(PresetValue::Real(1.8)));
        assert_eq!(get("switching"), Some(PresetValue::Integer(0)));
        // eta is the paper's and the default's: not repeated.
        assert_eq!(get("eta1"), None);
        assert!(ControllerFmu::preset_values(&ControllerConfig::default()).is_empty());
    }

    #[test]
    fn every_value_in_a_parameters_range_is_accepted_by_the_controller() {
        for v in variables::VARIABLES {
            if v.causality != Causality::Parameter || !matches!(v.start, Start::Real(_)) {
                continue;
            }
            for bound in [v.min, v.max].into_iter().flatten() {
                let mut model = with_start_values();
                model.set_real(v.vr, bound);
                assert!(
                    NdoSmc::new(model.config).is_ok(),
                    "{} = {bound} is in the table's range but refused by the controller",
                    v.name
                );
            }
        }
    }

    #[test]
    fn an_oversized_block_length_is_refused_without_allocating() {
        let mut out = StateWriter::new();
        ControllerFmu::new().save(&mut out);
        let mut bytes = out.into_bytes();
        // The i32 block length follows the parameters and the `initialized` flag.
        let params: usize = variables::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .map(|v| match v.start {
                Start::Real(_) => 8,
                Start::Integer(_) => 4,
                Start::Boolean(_) => 1,
            })
            .sum();
        bytes[params + 1..params + 5].copy_from_slice(&i32::MAX.to_le_bytes());
        let mut model = ControllerFmu::new();
        let result = model.load(&mut StateReader::new(&bytes));
        assert_eq!(result, Err("serialized FMU state is truncated".to_string()));
    }

    #[test]
    fn a_refused_configuration_still_round_trips() {
        let mut model = with_start_values();
        model.set_real(vr::K_GAIN1, 0.0);
        let mut out = StateWriter::new();
        model.save(&mut out);
        let bytes = out.into_bytes();
        let mut copy = ControllerFmu::new();
        copy.load(&mut StateReader::new(&bytes)).unwrap();
        assert_eq!(copy.config, model.config);
    }

    #[test]
    fn every_output_is_mapped() {
        let model = ControllerFmu::new();
        for v in variables::VARIABLES {
            if v.causality == Causality::Output {
                assert!(
                    model.output_value(v.vr).is_some(),
                    "{} is not mapped",
                    v.name
                );
            }
        }
    }
}
