//! The `NdoSmcController` FMU: the controller of [`crate::control`] behind the variable
//! table of [`variables`].

pub mod variables;

use variables::FORCE_LIMIT;

use nalgebra::Vector3;

use crate::control::measurement::{MeasurementKinds, SensorInputs, eq6_state};
use crate::control::modes::MomentModel;
use crate::control::moments::RigidBodyMoments;
use crate::control::{
    ControlOutput, ControllerConfig, NdoSmc, ReferenceSample, RotorAuthority, paper_reference,
};
use crate::fmi::model::{
    Model, StateReader, StateWriter, StepError, Value, Variables, read, with_start_values,
};
use crate::fmi::spec::Causality;
use crate::physics::State;
use crate::physics::quadrotor::{as_array, from_array};
use crate::physics::options::{Actuation, ArmLayout, Frame};
use crate::physics::rotors::{Mixer, Wrench};
use crate::physics::vehicle::RotorLevel;

/// Design decisions of the controller, for `documentation/index.html`.
pub const NOTES_HTML: &str = include_str!("notes.html");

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
    /// The actuator stage's parameters (the plant's names): what the outputs rotor_cmd are,
    /// the geometry, the rotor coefficients and limits.
    actuation: Actuation,
    layout: ArmLayout,
    rotor_arm: [i32; 4],
    rotor_spin: [i32; 4],
    rotors: RotorLevel,
    /// Built at initialization for rotor-level actuation.
    mixer: Option<Mixer>,
    /// The applied command: rotor commands, collective thrust, body moments.
    actuated: Actuated,
    /// The axes of the measured inputs and the external reference.
    frame: Frame,
    /// Which inputs give the attitude, the angular velocity and the vertical velocity.
    measurement_kinds: MeasurementKinds,
    /// The quaternion, body-rate and body-velocity inputs, as last set.
    sensors: SensorInputs,
    /// The rotor speeds the motor model expects (rad/s), for rotor-level actuation: what
    /// the rotors give lags what they are told when the motors have a time constant.
    rotor_speed_estimate: [f64; 4],
    /// The time constant the actuator stage makes the motors respond with (s), by
    /// commanding ahead of the motor model.
    motor_tau_target: f64,
    /// How the actuator stage turns the law's roll, pitch and yaw inputs into body moments.
    moment_model: MomentModel,
    /// The least collective thrust of the actuator stage, as a fraction of the vehicle's
    /// weight (the controller's estimate).
    thrust_floor: f64,
}

/// The measurement in the paper's z-up axes: NED/FRD is the 180 degree rotation about x, so
/// pitch, yaw, the altitude and their rates change sign.
fn measurement_in_z_up(frame: Frame, measured: &State) -> State {
    let mut x = *measured;
    if frame == Frame::Ned {
        for k in [2, 3, 4, 5, 6, 7] {
            x[k] = -x[k];
        }
    }
    x
}

/// The external reference in the paper's z-up axes (see [`measurement_in_z_up`]).
fn reference_in_z_up(frame: Frame, reference: &ReferenceSample) -> ReferenceSample {
    let mut r = *reference;
    if frame == Frame::Ned {
        for channel in [1, 2, 3] {
            r.value[channel] = -r.value[channel];
            r.rate[channel] = -r.rate[channel];
            r.accel[channel] = -r.accel[channel];
        }
    }
    r
}

/// What the actuator stage applies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuated {
    /// Rotor commands in the unit `actuation` says (0 with generalised outputs).
    pub rotor_cmd: [f64; 4],
    /// Collective thrust (N).
    pub thrust: f64,
    /// Body moments (N.m): `l*U1..l*U3` with `moment_model = small_angle`, the rigid body's
    /// exact moments with `rigid_body`.
    pub moment: [f64; 3],
    /// The generalised command the law, the observer and the prediction are told was
    /// applied: eq. 6's `U` that gives the Euler-angle accelerations the applied wrench
    /// gives (the applied `U` itself with `small_angle`).
    pub law_input: [f64; 4],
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
        plant: State::zeros(),
    }
}

impl ControllerFmu {
    /// The controller's parameters as currently set.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The FMU's parameter values that `config` gives and the declarations' start values
    /// do not, as `name = value` pairs in declaration order: a preset such as the paper's
    /// gains ([`ControllerConfig::paper`]) in the terms a master sets.
    pub fn preset_values(config: &ControllerConfig) -> Vec<(String, Value)> {
        let defaults = with_start_values::<Self>();
        let preset = Self {
            config: *config,
            ..with_start_values::<Self>()
        };
        Self::INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .filter_map(|v| {
                let (old, new) = (read(&defaults, v), read(&preset, v));
                (old != new).then(|| (v.name().to_string(), new))
            })
            .collect()
    }

    /// [`Self::preset_values`] as a JSON object.
    pub fn preset_json(config: &ControllerConfig) -> String {
        let entries: Vec<String> = Self::preset_values(config)
            .iter()
            .map(|(name, value)| format!("  \"{name}\": {value}"))
            .collect();
        format!("{{\n{}\n}}\n", entries.join(",\n"))
    }

    /// Eq. 6's state in z up from the measured inputs as last set (the measurement stage).
    fn measurement(&self) -> Result<State, String> {
        let x = eq6_state(
            &self.measurement_kinds,
            as_array(&self.measured),
            &self.sensors,
        )
        .map_err(|e| format!("implausible measurement: {e}"))?;
        Ok(measurement_in_z_up(self.frame, &from_array(x)))
    }

    /// Hands the inputs as last set (measurement, external reference) to `controller`.
    fn push_inputs(&self, controller: &mut NdoSmc) -> Result<(), String> {
        controller.set_measurement(&self.measurement()?);
        if self.config.use_external_reference {
            controller.set_external_reference(&reference_in_z_up(
                self.frame,
                &self.external_reference,
            ));
        }
        Ok(())
    }

    /// The output at `time` and what the actuator stage applies of it, from the state and
    /// the inputs as they are. Changes nothing: a read and a step see the same command.
    fn law_at(&self, time: f64) -> Result<(ControlOutput, Actuated), String> {
        let controller = self
            .controller
            .as_ref()
            .ok_or_else(|| "the controller is not initialized".to_string())?;
        let output = if controller.output_reads_measurement() {
            // One copy, handed the inputs and taking the measurement in itself.
            let mut view = controller.clone();
            self.push_inputs(&mut view)?;
            view.into_output(time)
        } else {
            controller.output(time)
        }
        .map_err(|e| format!("cannot compute the control at t = {time} s: {e}"))?;
        self.actuate(output)
            .map_err(|e| format!("cannot actuate the control at t = {time} s: {e}"))
    }

    /// The exact moment map at the state the law used for `output` (and its estimate of the
    /// kinematic disturbance), with `moment_model = rigid_body`; `None` with `small_angle`
    /// (eq. 6's `l*U`).
    fn moment_map(&self, output: &ControlOutput) -> Result<Option<RigidBodyMoments>, String> {
        let d = &output.d_hat;
        match self.moment_model {
            MomentModel::SmallAngle => Ok(None),
            MomentModel::RigidBody => {
                RigidBodyMoments::new(&self.config.airframe, &output.plant, &[d[0], d[1], d[2]])
                    .map(Some)
                    .map_err(|e| e.to_string())
            }
        }
    }

    /// The generalised command the law is told was applied when the wrench `applied` acts
    /// (see [`Actuated::law_input`]), within the plant's input range.
    fn law_input(map: Option<&RigidBodyMoments>, applied: &Wrench, l: f64) -> Result<[f64; 4], String> {
        let Some(map) = map else {
            return Ok(applied.to_generalized(l));
        };
        let [u1, u2, u3] = map.generalized(&Vector3::new(applied.mx, applied.my, applied.mz));
        let u = [u1, u2, u3, applied.thrust];
        if u.iter().all(|v| v.is_finite()) {
            Ok(u.map(|v| v.clamp(-FORCE_LIMIT, FORCE_LIMIT)))
        } else {
            Err("the applied moments give no finite generalised command".to_string())
        }
    }

    /// The actuator stage: the body moments of the law's `U` (eq. 6's `l*U`, or the exact
    /// rigid-body map at the state the law used), then within the rotors' limits, thrust and
    /// tilt before yaw; `U1..U4` of the output become the applied command in generalised
    /// units (moments over `l`), and [`Actuated::law_input`] what the law, the observer and
    /// the next step use.
    fn actuate(&self, mut output: ControlOutput) -> Result<(ControlOutput, Actuated), String> {
        let l = self.config.airframe.l;
        let map = self.moment_map(&output)?;
        let wanted = match &map {
            None => Wrench::from_generalized(&output.u, l),
            Some(map) => {
                let m = map.moments(&[output.u[0], output.u[1], output.u[2]]);
                Wrench {
                    thrust: output.u[3],
                    mx: m.x,
                    my: m.y,
                    mz: m.z,
                }
            }
        };
        let actuated = match &self.mixer {
            None => {
                // Within the plant's input range: an output outside it would be refused
                // there (or be a claim the FMU cannot stand behind).
                output.u = match &map {
                    None => output.u,
                    Some(_) => wanted.to_generalized(l),
                };
                output.u = output.u.map(|u| u.clamp(-FORCE_LIMIT, FORCE_LIMIT));
                let moment = [l * output.u[0], l * output.u[1], l * output.u[2]];
                let law_input = match &map {
                    None => output.u,
                    Some(_) => Self::law_input(
                        map.as_ref(),
                        &Wrench::from_generalized(&output.u, l),
                        l,
                    )?,
                };
                Actuated {
                    rotor_cmd: [0.0; 4],
                    thrust: output.u[3],
                    moment,
                    law_input,
                }
            }
            Some(mixer) => {
                let c = &self.rotors.command;
                let (f_min, f_max) = self.rotor_thrust_range();
                let wanted = Wrench {
                    thrust: wanted.thrust.max(self.collective_thrust_floor()),
                    ..wanted
                };
                let (thrusts, applied) = mixer.allocate_within(&wanted, f_min, f_max);
                output.u = applied.to_generalized(l);
                let w = self.rotor_speed_estimate;
                let speeds = self.lead_speeds(&thrusts, &w);
                Actuated {
                    rotor_cmd: speeds.map(|w| c.command_for_speed(w)),
                    thrust: applied.thrust,
                    moment: [applied.mx, applied.my, applied.mz],
                    law_input: match &map {
                        None => output.u,
                        Some(_) => Self::law_input(map.as_ref(), &applied, l)?,
                    },
                }
            }
        };
        Ok((output, actuated))
    }
}

impl ControllerFmu {
    /// The mixer of the actuator stage, for rotor-level actuation.
    fn actuator_stage(&mut self) -> Result<Option<Mixer>, String> {
        self.rotors.configure(
            self.actuation,
            self.layout,
            &self.rotor_arm,
            &self.rotor_spin,
            self.config.airframe.l,
        )
    }

    /// The applied command of the current time.
    pub fn actuated(&self) -> &Actuated {
        &self.actuated
    }

    /// The least and largest thrust (N) of one rotor: `b w^2` at the command's speed range.
    fn rotor_thrust_range(&self) -> (f64, f64) {
        let (c, b) = (&self.rotors.command, self.rotors.coefficients.thrust);
        (b * c.w_min * c.w_min, b * c.w_max * c.w_max)
    }

    /// The motors' slower time constant, and the one the lead makes of it.
    fn effective_motor_lag(&self) -> f64 {
        let motor = &self.rotors.motor;
        let lag = motor.tau_up.max(motor.tau_down);
        if self.motor_tau_target > 0.0 { lag.min(self.motor_tau_target) } else { lag }
    }

    /// The least collective thrust (N) the actuator stage gives in flight: `thrust_floor`
    /// times the weight the controller estimates (PX4's `MPC_THR_MIN` in spirit).
    ///
    /// Why: at zero collective thrust no rotor can slow down further, so roll, pitch and yaw
    /// have no authority at all, and the allocation's priority cannot help, since the
    /// motor lead then commands every rotor to zero alike. The paper's onset makes the
    /// altitude channel ask for that (its kinematic disturbance jumps by 0.54 m/s upwards):
    /// measured at 1 ms, nominal airframe, without a floor all four rotors were at zero for
    /// 70 ms and the yaw error grew at the onset's 1 rad/s to a peak of 0.097 rad (0.124 at
    /// inertia x3, where roll was starved too). A floor relative to the weight leaves every
    /// vehicle the same descent authority, `(1 - thrust_floor) g`.
    fn collective_thrust_floor(&self) -> f64 {
        match &self.controller {
            Some(controller) if self.thrust_floor > 0.0 => {
                self.thrust_floor * controller.weight_estimate()
            }
            _ => 0.0,
        }
    }

    /// The output `latency_estimate` (s): the controller's identified latency, the
    /// configured `measurement_delay` before initialization.
    fn latency_estimate(&self) -> f64 {
        self.controller
            .as_ref()
            .map_or(self.config.measurement_delay, NdoSmc::latency_estimate)
    }

    /// The output `input_gain_estimate` of `axis`: the controller's identified input-gain
    /// ratio, 1 before initialization.
    fn input_gain_estimate(&self, axis: usize) -> f64 {
        self.controller
            .as_ref()
            .map_or(1.0, |c| c.input_gain_estimate()[axis])
    }

    /// Whether the motor lead acts: a target faster than the motors' slower time constant.
    fn lead_is_active(&self) -> bool {
        let motor = &self.rotors.motor;
        self.motor_tau_target > 0.0 && motor.tau_up.max(motor.tau_down) > self.motor_tau_target
    }

    /// The rotor speeds to command for the mean thrusts `thrusts` over the next step, from
    /// the estimated speeds `w`: ahead of the motor model so that the rotors respond with
    /// `motor_tau_target` instead of their own time constant (within the speed limits).
    ///
    /// With sensor noise the collective part of the speed change (what all four rotors
    /// share, which the altitude channel commands) aims at a longer target, lengthened with
    /// the fourth root of how much the noise slows the altitude's observer
    /// (`NdoSmc::collective_lag_factor`, which the loop-bandwidth rule allows for): the lead
    /// amplifies the command's noise by the motor's lag over the target, and the height's
    /// noise (1 cm against the attitude's 1 mrad) is what reaches the rotors' limits. The
    /// differential part, the attitude's, keeps the full lead. (Measured, one seed, 1 ms,
    /// nominal airframe: the full lead on everything left 8.2 % of the steps with a rotor at a
    /// limit, the lead lengthened on everything alike cost the attitude's bandwidth: yaw
    /// RMS 3.0e-3 rad against 1.1e-3.)
    fn lead_speeds(&self, thrusts: &[f64; 4], w: &[f64; 4]) -> [f64; 4] {
        let c = &self.rotors.command;
        let wanted = thrusts.map(|f| (f.max(0.0) / self.rotors.coefficients.thrust).sqrt());
        let motor = &self.rotors.motor;
        let controller = self.controller.as_ref();
        let step = controller.map_or(0.0, |c| c.last_step());
        let target = self.motor_tau_target;
        if step <= 0.0 || !self.lead_is_active() {
            return wanted;
        }
        let blend = -(-step / target).exp_m1();
        let factor = controller.map_or(1.0, |c| c.collective_lag_factor());
        let next: [f64; 4] = if factor > 1.0 {
            let collective_blend = -(-step / (target * factor)).exp_m1();
            let mean = (0..4).map(|i| wanted[i] - w[i]).sum::<f64>() / 4.0;
            std::array::from_fn(|i| {
                w[i] + blend * (wanted[i] - w[i] - mean) + collective_blend * mean
            })
        } else {
            std::array::from_fn(|i| w[i] + (wanted[i] - w[i]) * blend)
        };
        // (Where the motor is faster than a lengthened collective target, spinning up, the
        // command is below the wanted speed: a lag, as the bandwidth rule assumes.)
        std::array::from_fn(|i| motor.target_reaching(w[i], next[i], step).clamp(c.w_min, c.w_max))
    }

    /// The rotor speeds the current command asks for (rad/s; zeros without rotors).
    fn commanded_speeds(&self) -> [f64; 4] {
        match self.mixer {
            Some(_) => self
                .actuated
                .rotor_cmd
                .map(|cmd| self.rotors.command.target_speed(cmd)),
            None => [0.0; 4],
        }
    }

    /// What the rotors give over a step of `step` s from the estimated speeds when told
    /// `actuated` (the actuator stage's result for `output`): the mean generalised input
    /// the law is told was applied over the step (Simpson's rule on the thrusts of the
    /// motor model's exact speeds, through the moment map at the state the law used) and
    /// the speeds at its end. Without rotors, or with ideal motors, that is
    /// [`Actuated::law_input`] itself.
    fn rotor_response(
        &self,
        output: &ControlOutput,
        actuated: &Actuated,
        step: f64,
    ) -> Result<([f64; 4], [f64; 4]), String> {
        let motor = &self.rotors.motor;
        let Some(mixer) = &self.mixer else {
            return Ok((actuated.law_input, self.rotor_speed_estimate));
        };
        let targets = actuated
            .rotor_cmd
            .map(|cmd| self.rotors.command.target_speed(cmd));
        if motor.tau_up <= 0.0 && motor.tau_down <= 0.0 {
            return Ok((actuated.law_input, targets));
        }
        let w0 = self.rotor_speed_estimate;
        let mid = self.rotors.speeds_after(&w0, &targets, 0.5 * step);
        let end = self.rotors.speeds_after(&w0, &targets, step);
        let (f0, fm, f1) = (
            mixer.thrusts_of_speeds(&w0),
            mixer.thrusts_of_speeds(&mid),
            mixer.thrusts_of_speeds(&end),
        );
        let mean: [f64; 4] = std::array::from_fn(|i| (f0[i] + 4.0 * fm[i] + f1[i]) / 6.0);
        let map = self.moment_map(output)?;
        let applied = Self::law_input(
            map.as_ref(),
            &mixer.wrench_from_thrusts(&mean),
            self.config.airframe.l,
        )?;
        Ok((applied, end))
    }
}

impl Model for ControllerFmu {
    fn new() -> Self {
        let config = ControllerConfig::default();
        Self {
            output: empty_output(&config),
            config,
            measured: State::zeros(),
            external_reference: ReferenceSample::default(),
            controller: None,
            actuation: Actuation::Generalized,
            layout: ArmLayout::Plus,
            rotor_arm: [1, 2, 3, 4],
            rotor_spin: [1, -1, 1, -1],
            rotors: RotorLevel::default(),
            mixer: None,
            actuated: Actuated::default(),
            frame: Frame::ZUp,
            measurement_kinds: MeasurementKinds::default(),
            sensors: SensorInputs::default(),
            rotor_speed_estimate: [0.0; 4],
            motor_tau_target: 0.0,
            moment_model: MomentModel::SmallAngle,
            thrust_floor: 0.0,
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.mixer = self.actuator_stage()?;
        self.rotors.motor.validate()?;
        let config = ControllerConfig {
            actuator_lag: if self.mixer.is_some() {
                self.effective_motor_lag()
            } else {
                0.0
            },
            collective_lead: self.mixer.is_some() && self.lead_is_active(),
            thrust_max: if self.mixer.is_some() {
                4.0 * self.rotor_thrust_range().1
            } else {
                f64::INFINITY
            },
            rotor_authority: self.mixer.as_ref().map(|mixer| {
                let (f_min, f_max) = self.rotor_thrust_range();
                RotorAuthority {
                    rotor_thrust: [f_min, f_max],
                    thrust_floor: self.thrust_floor,
                    moment_per_margin: mixer.moment_per_thrust_margin(),
                }
            }),
            ..self.config
        };
        let mut controller = NdoSmc::new(config).map_err(|e| e.to_string())?;
        controller
            .initialize(start_time, &self.measurement()?)
            .map_err(|e| e.to_string())?;
        self.push_inputs(&mut controller)?;
        self.controller = Some(controller);
        self.update_outputs(start_time)?;
        // The rotors start at the speeds of the first command (no lag before the start).
        self.rotor_speed_estimate = self.commanded_speeds();
        Ok(())
    }

    fn update_outputs(&mut self, time: f64) -> Result<(), String> {
        (self.output, self.actuated) = self.law_at(time)?;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), StepError> {
        // What is commanded over the step is what a read now returns, read or not.
        let (output, actuated) = self.law_at(time).map_err(StepError::Error)?;
        let (applied, speeds) = self
            .rotor_response(&output, &actuated, step)
            .map_err(StepError::Error)?;
        let mut controller = self
            .controller
            .take()
            .ok_or_else(|| StepError::Error("the controller is not initialized".to_string()))?;
        if let Err(e) = self.push_inputs(&mut controller) {
            self.controller = Some(controller);
            return Err(StepError::Error(e));
        }
        let result = controller.advance(time, step, applied);
        self.controller = Some(controller);
        result.map_err(|e| StepError::Discard(format!("the controller cannot advance: {e}")))?;
        self.rotor_speed_estimate = speeds;
        Ok(())
    }

    fn save(&self, out: &mut StateWriter) {
        // The parameters and inputs are the layer's (through the declarations); here the
        // running controller, if any, and the outputs as last computed.
        let mut running = Vec::new();
        if let Some(controller) = &self.controller {
            controller.save(&mut running);
        }
        out.bool(self.controller.is_some());
        out.i32(running.len() as i32);
        out.f64s(&running);
        let o = &self.output;
        for part in [&o.u, &o.d_hat, &o.s, &o.delta, &o.gain] {
            out.f64s(part);
        }
        for part in [&o.reference.value, &o.reference.rate, &o.reference.accel] {
            out.f64s(part);
        }
        out.f64s(o.nominal.as_slice());
        out.f64(o.sample_age);
        out.f64s(o.plant.as_slice());
        let a = &self.actuated;
        out.f64s(&a.rotor_cmd);
        out.f64(a.thrust);
        out.f64s(&a.moment);
        out.f64s(&a.law_input);
        out.f64s(&self.rotor_speed_estimate);
    }

    fn load(&mut self, input: &mut StateReader<'_>) -> Result<(), String> {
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
        input.f64s(o.plant.as_mut_slice())?;
        let a = &mut self.actuated;
        input.f64s(&mut a.rotor_cmd)?;
        a.thrust = input.f64()?;
        input.f64s(&mut a.moment)?;
        input.f64s(&mut a.law_input)?;
        input.f64s(&mut self.rotor_speed_estimate)?;
        // (motor_tau_target and moment_model are parameters, restored by the layer.)
        // The mixer follows from the restored parameters.
        self.mixer = if self.controller.is_some() {
            self.actuator_stage()?
        } else {
            None
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Mode, SwitchingLaw};
    use crate::fmi::model::write;

    #[test]
    fn the_declared_input_gain_range_is_the_controllers() {
        assert_eq!(
            variables::INPUT_GAIN_ESTIMATE_RANGE,
            crate::control::ndosmc::INPUT_GAIN_RATIO_RANGE
        );
    }

    #[test]
    fn declaration_start_values_are_the_default_tuning() {
        assert_eq!(
            with_start_values::<ControllerFmu>().config,
            ControllerConfig::default()
        );
    }

    #[test]
    fn every_settable_variable_is_stored_where_it_is_read() {
        // A distinct probe per variable, so that two declarations sharing one field show.
        let start = with_start_values::<ControllerFmu>();
        let settable: Vec<_> = ControllerFmu::INFO
            .variables
            .iter()
            .filter(|v| v.is_settable())
            .collect();
        let values: Vec<Value> = settable
            .iter()
            .enumerate()
            .map(|(i, v)| match read(&start, v) {
                Value::Real(_) => {
                    let x = 0.001 * (i + 1) as f64;
                    Value::Real(x.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX)))
                }
                Value::Integer(x) => Value::Integer(if x == 0 { 1 } else { 0 }),
                Value::Boolean(b) => Value::Boolean(!b),
            })
            .collect();
        let mut model = ControllerFmu::new();
        for (v, &value) in settable.iter().zip(&values) {
            write(&mut model, v, value);
        }
        for (v, &value) in settable.iter().zip(&values) {
            assert_eq!(read(&model, v), value, "{} is not stored", v.name());
        }
    }

    #[test]
    fn every_mode_and_switching_law_is_an_enumeration_item() {
        let mut model = with_start_values::<ControllerFmu>();
        let mode = ControllerFmu::INFO.by_name("mode").unwrap();
        for &m in Mode::ALL {
            write(&mut model, mode, Value::Integer(m as i32));
            assert_eq!(model.config.mode, m);
        }
        let switching = ControllerFmu::INFO.by_name("switching").unwrap();
        for &law in SwitchingLaw::ALL {
            write(&mut model, switching, Value::Integer(law as i32));
            assert_eq!(model.config.switching, law);
        }
    }

    #[test]
    fn the_paper_preset_sets_the_papers_gains() {
        let values = ControllerFmu::preset_values(&ControllerConfig::paper());
        let get = |name: &str| values.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        assert_eq!(get("c1"), Some(Value::Real(20.0)));
        assert_eq!(get("c2"), Some(Value::Real(14.0)));
        assert_eq!(get("h3"), Some(Value::Real(30.0)));
        assert_eq!(get("lambda3"), Some(Value::Real(1.8)));
        assert_eq!(get("switching"), Some(Value::Integer(SwitchingLaw::Sign as i32)));
        // eta is the paper's and the default's: not repeated.
        assert_eq!(get("eta1"), None);
        assert!(ControllerFmu::preset_values(&ControllerConfig::default()).is_empty());
    }

    #[test]
    fn every_value_in_a_parameters_range_is_accepted_by_the_controller() {
        for v in ControllerFmu::INFO.variables {
            if v.causality != Causality::Parameter {
                continue;
            }
            for bound in [v.min, v.max].into_iter().flatten() {
                if !matches!(read(&ControllerFmu::new(), v), Value::Real(_)) {
                    continue;
                }
                let mut model = with_start_values::<ControllerFmu>();
                write(&mut model, v, Value::Real(bound));
                assert!(
                    NdoSmc::new(model.config).is_ok(),
                    "{} = {bound} is in the declared range but refused by the controller",
                    v.name()
                );
            }
        }
    }

    #[test]
    fn the_actuator_stage_keeps_the_rotors_within_their_limits_and_applies_what_it_outputs() {
        // Measurements far from the reference ask for more than the rotors give: the rotor
        // commands stay within their range, and U1..U4 are the wrench of those commands,
        // which is also the input the controller holds over the step.
        for (actuation, moments) in [(1, MomentModel::SmallAngle), (4, MomentModel::SmallAngle), (1, MomentModel::RigidBody)] {
            let mut model = with_start_values::<ControllerFmu>();
            set(&mut model, "actuation", Value::Integer(actuation));
            set(&mut model, "moment_model", Value::Integer(moments as i32));
            model.initialize(0.0).unwrap();
            let mixer = model.mixer.unwrap();
            let c = model.rotors.command;
            let b = model.rotors.coefficients.thrust;
            let l = model.config.airframe.l;
            for k in 0..40 {
                let t = k as f64 * 1e-3;
                let x = (k as f64 * 0.7).sin();
                model.measured = State::from_column_slice(&[
                    0.5 * x, 2.0 * x, -0.4 * x, 1.0, 0.3, -x, 3.0 * x, 1.5,
                ]);
                model.update_outputs(t).unwrap();
                let commands = model.actuated.rotor_cmd;
                let thrusts = commands.map(|cmd| {
                    let w = c.target_speed(cmd);
                    b * w * w
                });
                for f in thrusts {
                    assert!((b * c.w_min * c.w_min - 1e-9..=b * c.w_max * c.w_max + 1e-9).contains(&f));
                }
                let wrench = mixer.wrench_from_thrusts(&thrusts).to_generalized(l);
                for i in 0..4 {
                    assert!((wrench[i] - model.output.u[i]).abs() < 1e-9, "{wrench:?} vs {:?}", model.output.u);
                }
                let law_input = model.actuated.law_input;
                if moments == MomentModel::SmallAngle {
                    assert_eq!(law_input, model.output.u);
                }
                assert!(law_input.iter().all(|u| u.is_finite()));
                model.do_step(t, 1e-3).unwrap();
                let held = model.controller.as_ref().unwrap().held_input();
                assert_eq!(held, law_input);
            }
        }
    }

    #[test]
    fn the_thrust_floor_keeps_yaw_authority_while_the_altitude_asks_for_no_thrust() {
        // The law asks for no collective thrust and a yaw moment beyond the rotors' reach
        // (the paper's onset: the altitude's kinematic disturbance jumps upwards while the
        // heading's does too). Without the floor every rotor sits at zero and no yaw moment
        // is left; with it the collective is the floor's fraction of the estimated weight
        // (at hover: the nominal weight) and the yaw moment has the sign asked for.
        for floor in [0.0, 0.5] {
            let mut model = with_start_values::<ControllerFmu>();
            set(&mut model, "actuation", Value::Integer(1));
            set(&mut model, "thrust_floor", Value::Real(floor));
            model.measured = State::from_column_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0]);
            model.initialize(0.0).unwrap();
            let weight = model.config.airframe.hover_thrust();
            let mut asked = model.output;
            asked.u = [0.0, 0.0, -0.5, -3.0];
            let (_, actuated) = model.actuate(asked).unwrap();
            let (thrust, yaw) = (actuated.thrust, actuated.moment[2]);
            if floor == 0.0 {
                assert!(thrust.abs() <= 1e-12 && yaw.abs() <= 1e-12, "{thrust} {yaw}");
            } else {
                // (The saturated yaw may move the collective by its share.)
                let least = floor * weight;
                let most = least * (1.0 + crate::physics::rotors::YAW_THRUST_SHARE);
                assert!((least - 1e-9..=most + 1e-9).contains(&thrust), "{thrust}");
                assert!(yaw < -1e-3, "{yaw}");
            }
        }
    }

    fn set(model: &mut ControllerFmu, name: &str, value: Value) {
        write(model, ControllerFmu::INFO.by_name(name).unwrap(), value)
    }

    /// A measurement at the paper's 1 rad pitch, turning, and moving with `k`.
    fn pitched(k: usize) -> State {
        let x = (k as f64 * 0.7).sin();
        State::from_column_slice(&[0.3 * x, 0.8, 1.0 + 0.05 * x, -0.6, 0.4, 1.2 * x, 2.0, 0.1])
    }

    #[test]
    fn the_rigid_body_moments_realise_the_laws_accelerations_and_the_law_sees_their_inverse() {
        // With moment_model = rigid_body the applied moments are the exact map's at the
        // state the law used, and the law is told the generalised command eq. 6 needs for
        // what the applied moments give (the map's inverse, recomputed here).
        for actuation in [0, 1] {
            let mut model = with_start_values::<ControllerFmu>();
            set(&mut model, "actuation", Value::Integer(actuation));
            set(&mut model, "moment_model", Value::Integer(MomentModel::RigidBody as i32));
            model.measured = pitched(0);
            model.initialize(0.0).unwrap();
            let airframe = model.config.airframe;
            let l = airframe.l;
            let mut differs_from_small_angle = false;
            for k in 0..40 {
                let t = k as f64 * 1e-3;
                model.measured = pitched(k);
                model.update_outputs(t).unwrap();
                let (output, actuated) = (model.output, model.actuated);
                let d = output.d_hat;
                let map =
                    RigidBodyMoments::new(&airframe, &output.plant, &[d[0], d[1], d[2]]).unwrap();
                let moment = Vector3::from(actuated.moment);
                for i in 0..3 {
                    assert!((l * output.u[i] - moment[i]).abs() <= 1e-12 * moment.norm());
                }
                let expected = map.generalized(&moment);
                model.do_step(t, 1e-3).unwrap();
                let held = model.controller.as_ref().unwrap().held_input();
                for i in 0..3 {
                    assert!(
                        (held[i] - expected[i]).abs() <= 1e-9 * expected[i].abs().max(1e-6),
                        "{held:?} vs {expected:?}"
                    );
                }
                assert_eq!(held[3], output.u[3]);
                if actuation == 0 {
                    // Without limits the law got what it asked for: the moments are the
                    // map's of the law's U.
                    let again = map.moments(&[held[0], held[1], held[2]]);
                    assert!((again - moment).norm() <= 1e-9 * moment.norm());
                }
                let small = Vector3::new(held[0], held[1], held[2]) * l;
                differs_from_small_angle |= (small - moment).norm() > 0.1 * moment.norm();
            }
            assert!(differs_from_small_angle, "actuation {actuation}");
        }
    }

    #[test]
    fn the_rigid_body_moments_are_refused_at_gimbal_lock_with_a_message() {
        let mut model = with_start_values::<ControllerFmu>();
        set(&mut model, "moment_model", Value::Integer(MomentModel::RigidBody as i32));
        model.measured = State::from_column_slice(&[
            0.0,
            0.0,
            std::f64::consts::FRAC_PI_2 - 1e-5,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
        ]);
        let mut small = model.clone();
        let error = model.initialize(0.0).unwrap_err();
        assert!(error.contains("gimbal lock") && error.contains("moment_model = rigid_body"), "{error}");
        set(&mut small, "moment_model", Value::Integer(MomentModel::SmallAngle as i32));
        small.initialize(0.0).unwrap();
    }

    #[test]
    fn a_saved_rigid_body_actuator_stage_continues_bit_for_bit() {
        let mut model = with_start_values::<ControllerFmu>();
        set(&mut model, "actuation", Value::Integer(1));
        set(&mut model, "moment_model", Value::Integer(MomentModel::RigidBody as i32));
        set(&mut model, "motor_tau_up", Value::Real(0.02));
        set(&mut model, "motor_tau_down", Value::Real(0.04));
        model.measured = pitched(0);
        model.initialize(0.0).unwrap();
        let steps = |m: &mut ControllerFmu, from: usize, to: usize| {
            for k in from..to {
                m.measured = pitched(k);
                m.do_step(k as f64 * 1e-3, 1e-3).unwrap();
                m.update_outputs((k + 1) as f64 * 1e-3).unwrap();
            }
        };
        steps(&mut model, 0, 10);
        let mut out = StateWriter::new();
        model.save(&mut out);
        let bytes = out.into_bytes();
        let mut restored = model.clone();
        steps(&mut restored, 10, 15);
        restored.load(&mut StateReader::new(&bytes)).unwrap();
        steps(&mut model, 10, 30);
        steps(&mut restored, 10, 30);
        assert_eq!(restored.output, model.output);
        assert_eq!(restored.actuated, model.actuated);
        assert_eq!(restored.controller, model.controller);
    }

    #[test]
    fn an_oversized_block_length_is_refused_without_allocating() {
        let mut out = StateWriter::new();
        ControllerFmu::new().save(&mut out);
        let mut bytes = out.into_bytes();
        // The i32 block length follows the `initialized` flag.
        bytes[1..5].copy_from_slice(&i32::MAX.to_le_bytes());
        let mut model = ControllerFmu::new();
        let result = model.load(&mut StateReader::new(&bytes));
        assert_eq!(result, Err("serialized FMU state is truncated".to_string()));
    }
}
