//! Analytic checks of the `NedQuadX` plant: hover, the sign of each moment in NED/FRD, free
//! fall, the ground, the sample and hold, Model Exchange against Co-Simulation, the unit
//! quaternion, and the FMU plumbing (storage, state save, transactional steps).

use super::*;
use crate::fmi::model::{Value, Variables, read, with_start_values, write};

const PERIOD: f64 = 0.005;

fn set(model: &mut NedQuadXFmu, name: &str, value: f64) {
    let variable = NedQuadXFmu::INFO.by_name(name).unwrap_or_else(|| panic!("no {name}"));
    write(model, variable, Value::Real(value));
}

fn get(model: &NedQuadXFmu, name: &str) -> f64 {
    match read(model, NedQuadXFmu::INFO.by_name(name).unwrap()) {
        Value::Real(x) => x,
        other => panic!("{name} is {other:?}"),
    }
}

/// A model at its start values with `params` set, initialized at t = 0.
fn model_with(params: &[(&str, f64)]) -> NedQuadXFmu {
    let mut model = with_start_values::<NedQuadXFmu>();
    for &(name, value) in params {
        set(&mut model, name, value);
    }
    model.initialize(0.0).unwrap();
    model
}

fn set_pwm(model: &mut NedQuadXFmu, pwm: [f64; 4]) {
    for (i, p) in pwm.into_iter().enumerate() {
        set(model, &format!("pwm_{}", i + 1), p);
    }
}

/// Co-Simulation steps of `h` from the model's time to `stop`.
fn run_cs(model: &mut NedQuadXFmu, stop: f64, h: f64) {
    let n = ((stop - model.time) / h).round() as usize;
    let t0 = model.time;
    for k in 0..n {
        let t = t0 + k as f64 * h;
        model.do_step(t, (t0 + (k + 1) as f64 * h) - t).unwrap();
    }
}

fn hover_pwm(model: &NedQuadXFmu) -> f64 {
    model.airframe.pwm_for_speed(model.airframe.hover_speed())
}

/// Pulse widths that spin the CCW rotors faster and the CW ones slower at unchanged total
/// thrust: a pure yaw moment.
fn yaw_pwm(model: &NedQuadXFmu, factor: f64) -> ([f64; 4], f64, f64) {
    let a = &model.airframe;
    let w_h = a.hover_speed();
    let w_ccw = factor * w_h;
    let w_cw = (2.0 * w_h * w_h - w_ccw * w_ccw).sqrt();
    let (p_ccw, p_cw) = (a.pwm_for_speed(w_ccw), a.pwm_for_speed(w_cw));
    ([p_ccw, p_ccw, p_cw, p_cw], w_ccw, w_cw)
}

/// What a Model Exchange master does: RK4 on the model's derivatives with steps of at most
/// `dt`, ending exactly on each time event, where it calls the event update. The states are
/// never renormalised.
fn run_me(model: &mut NedQuadXFmu, stop: f64, dt: f64) {
    let mut x = [0.0; N_X];
    while model.time < stop - 1e-12 {
        let event = model.next_time_event(model.time).unwrap();
        let target = event.min(stop);
        let n = ((target - model.time) / dt - 1e-9).ceil().max(1.0);
        let h = (target - model.time) / n;
        let t0 = model.time;
        for j in 0..n as usize {
            model.continuous_states(&mut x);
            let x0 = x;
            let mut stage = |x: &[f64; N_X], t: f64| {
                model.set_time(t);
                model.set_continuous_states(x);
                let mut dx = [0.0; N_X];
                model.derivatives(&mut dx);
                dx
            };
            let t = t0 + j as f64 * h;
            let along = |k: &[f64; N_X], s: f64| -> [f64; N_X] {
                std::array::from_fn(|i| x0[i] + s * k[i])
            };
            let k1 = stage(&x0, t);
            let k2 = stage(&along(&k1, 0.5 * h), t + 0.5 * h);
            let k3 = stage(&along(&k2, 0.5 * h), t + 0.5 * h);
            let k4 = stage(&along(&k3, h), t + h);
            let next: [f64; N_X] =
                std::array::from_fn(|i| x0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            model.set_continuous_states(&next);
        }
        model.set_time(target);
        if (target - event).abs() < 1e-12 {
            model.event_update().unwrap();
        }
    }
}

#[test]
fn the_default_coefficients_are_the_documented_airframe() {
    let model = with_start_values::<NedQuadXFmu>();
    let a = &model.airframe;
    assert_eq!((a.mass, a.inertia, a.arm_length), (2.7, [0.03, 0.03, 0.05], 0.25));
    assert_eq!((a.motor_tau, a.speed_min, a.speed_max), (0.03, 0.0, 1000.0));
    assert_eq!(model.sensor_period, PERIOD);
    // Thrust to weight at full PWM about 2.5; hover at 632 rad/s, 1632 us.
    let thrust_to_weight = 4.0 * a.k_thrust * a.speed_max.powi(2) / (a.mass * a.gravity);
    assert!((thrust_to_weight - 2.5).abs() < 1e-3, "{thrust_to_weight}");
    assert!((a.hover_speed() - 632.43).abs() < 0.01, "{}", a.hover_speed());
    assert!((hover_pwm(&model) - 1632.43).abs() < 0.01);
    // Clamped to 1000..2000 us, linear in between.
    assert_eq!(a.commanded_speed(0.0), 0.0);
    assert_eq!(a.commanded_speed(1500.0), 500.0);
    assert_eq!(a.commanded_speed(2500.0), 1000.0);
}

#[test]
fn hover_pwm_holds_altitude() {
    let mut model = model_with(&[("init_pos_d", -1.0)]);
    let pwm = hover_pwm(&model);
    set_pwm(&mut model, [pwm; 4]);
    model.initialize(0.0).unwrap();
    run_cs(&mut model, 2.0, 1e-3);
    assert!((get(&model, "pos_d") + 1.0).abs() < 1e-9, "{}", get(&model, "pos_d"));
    assert!(get(&model, "vel_d").abs() < 1e-9);
    for (name, expected) in [("q_w", 1.0), ("q_x", 0.0), ("q_y", 0.0), ("q_z", 0.0)] {
        assert!((get(&model, name) - expected).abs() < 1e-12, "{name}");
    }
    for i in 1..=4 {
        let w = get(&model, &format!("motor_speed_{i}"));
        assert!((w - model.airframe.hover_speed()).abs() < 1e-9);
    }
}

#[test]
fn differential_spin_yaws_right_in_ned() {
    let mut model = model_with(&[("init_pos_d", -5.0)]);
    let (pwm, w_ccw, w_cw) = yaw_pwm(&model, 1.05);
    set_pwm(&mut model, pwm);
    model.initialize(0.0).unwrap();
    // CCW rotors (1, 2) faster: the body turns clockwise seen from above, yaw right (+r).
    let a = &model.airframe;
    let r_dot = 2.0 * a.k_torque * (w_ccw * w_ccw - w_cw * w_cw) / a.inertia[2];
    assert!(r_dot > 0.0);
    assert!((get(&model, "der(x_rate_r)") - r_dot).abs() < 1e-12 * r_dot);
    for name in ["der(x_rate_p)", "der(x_rate_q)", "der(x_vel_d)"] {
        assert!(get(&model, name).abs() < 1e-9, "{name} = {}", get(&model, name));
    }
    run_cs(&mut model, 0.5, 1e-3);
    // The motors sit at their targets: r' is constant, yaw = r' t^2 / 2.
    assert!((get(&model, "gyro_z") - r_dot * 0.5).abs() < 1e-9);
    assert!((get(&model, "yaw") - r_dot * 0.125).abs() < 1e-9, "{}", get(&model, "yaw"));
    assert!(get(&model, "roll").abs() < 1e-12 && get(&model, "pitch").abs() < 1e-12);
    assert!((get(&model, "pos_d") + 5.0).abs() < 1e-9);
}

#[test]
fn roll_and_pitch_moments_have_the_frd_signs() {
    let mut model = model_with(&[("init_pos_d", -5.0)]);
    let a = model.airframe.clone();
    let (w_fast, w_slow) = (1.05 * a.hover_speed(), a.hover_speed());
    let (fast, slow) = (a.pwm_for_speed(w_fast), a.pwm_for_speed(w_slow));
    // Each pair's moment: two rotors' thrust difference at arm_length / sqrt 2.
    let moment = 2.0 * a.arm_length * std::f64::consts::FRAC_1_SQRT_2 * a.k_thrust
        * (w_fast * w_fast - w_slow * w_slow);
    // The left rotors (2 rear left, 3 front left) faster: right side down, +p.
    set_pwm(&mut model, [slow, fast, fast, slow]);
    model.initialize(0.0).unwrap(); // the motors start at their targets
    let dp = get(&model, "der(x_rate_p)");
    assert!((dp - moment / a.inertia[0]).abs() < 1e-9 * dp, "{dp}");
    assert!(get(&model, "der(x_rate_q)").abs() < 1e-9);
    // The front rotors (1 front right, 3 front left) faster: nose up, +q.
    set_pwm(&mut model, [fast, slow, fast, slow]);
    model.initialize(0.0).unwrap();
    let dq = get(&model, "der(x_rate_q)");
    assert!((dq - moment / a.inertia[1]).abs() < 1e-9 * dq, "{dq}");
    assert!(get(&model, "der(x_rate_p)").abs() < 1e-9);
}

#[test]
fn free_fall_at_zero_rotor_speed_is_g_down() {
    let mut model = model_with(&[("init_pos_d", -50.0), ("init_yaw", 0.7), ("init_roll", 0.2)]);
    let g = model.airframe.gravity;
    assert_eq!(get(&model, "der(x_vel_d)"), g);
    run_cs(&mut model, 1.0, 1e-3);
    assert!((get(&model, "vel_d") - g).abs() < 1e-12);
    assert!((get(&model, "pos_d") - (-50.0 + 0.5 * g)).abs() < 1e-9);
    assert!(get(&model, "vel_n").abs() < 1e-15 && get(&model, "vel_e").abs() < 1e-15);
}

#[test]
fn a_landed_vehicle_sits_on_the_ground_and_takes_off() {
    let mut model = model_with(&[]);
    assert_eq!(get(&model, "pos_d"), 0.0);
    run_cs(&mut model, 0.5, 1e-3);
    assert_eq!((get(&model, "pos_d"), get(&model, "vel_d")), (0.0, 0.0));
    // Just below the weight: still resting.
    let below = model.airframe.pwm_for_speed(0.99 * model.airframe.hover_speed());
    set_pwm(&mut model, [below; 4]);
    run_cs(&mut model, 1.0, 1e-3);
    assert_eq!((get(&model, "pos_d"), get(&model, "vel_d")), (0.0, 0.0));
    // Full throttle: up (negative down).
    set_pwm(&mut model, [PWM_MAX; 4]);
    run_cs(&mut model, 1.5, 1e-3);
    assert!(get(&model, "pos_d") < -0.5 && get(&model, "vel_d") < -1.0);
}

#[test]
fn a_falling_vehicle_stops_on_the_ground_in_both_interfaces() {
    for model_exchange in [false, true] {
        let mut model = model_with(&[("init_pos_d", -1.0), ("init_pitch", 0.1)]);
        if model_exchange {
            run_me(&mut model, 1.0, 1e-3);
        } else {
            run_cs(&mut model, 1.0, 1e-3);
        }
        // It lands after sqrt(2/g) = 0.45 s; the outputs never show it below the ground.
        assert_eq!(get(&model, "pos_d"), 0.0, "ME: {model_exchange}");
        assert_eq!(get(&model, "vel_d"), 0.0);
        assert_eq!(get(&model, "x_pos_d"), 0.0);
        assert!((get(&model, "pitch") - 0.1).abs() < 1e-12);
    }
}

/// A tumbling flight: unequal rotors from a tilted, turning start.
fn tumbling() -> NedQuadXFmu {
    let mut model = model_with(&[
        ("init_pos_d", -100.0),
        ("init_roll", 0.3),
        ("init_pitch", -0.2),
        ("init_yaw", 2.5),
    ]);
    model.x[RATE..RATE + 3].copy_from_slice(&[0.5, -1.0, 2.0]);
    set_pwm(&mut model, [1700.0, 1550.0, 1640.0, 1610.0]);
    model
}

#[test]
fn the_outputs_change_only_at_multiples_of_the_sensor_period() {
    let mut model = tumbling();
    let mut before = model.held;
    let mut t = 0.0;
    // Steps of 0.7 ms (not a divisor of 5 ms), then 3 ms ones.
    for h in std::iter::repeat_n(7e-4, 100).chain(std::iter::repeat_n(3e-3, 20)) {
        model.do_step(t, h).unwrap();
        let end = t + h;
        let k_before = (t / PERIOD + 1e-9).floor();
        let k_after = (end / PERIOD + 1e-9).floor();
        if model.held != before {
            assert!(k_after > k_before, "the outputs changed in ({t}, {end}]");
        } else {
            assert_eq!(k_after, k_before, "no sample in ({t}, {end}]");
        }
        before = model.held;
        t = end;
    }
    // The held values are the state at the last sample instant: a run that ends there.
    let last = (t / PERIOD + 1e-9).floor() * PERIOD;
    let mut reference = tumbling();
    run_cs(&mut reference, last, PERIOD);
    for k in 0..N_HELD {
        // (the two runs cut their RK4 sub-steps differently)
        let error = (model.held[k] - reference.held[k]).abs();
        assert!(error < 1e-9 * reference.held[k].abs().max(1.0), "output {k}: {error}");
    }
    // Model Exchange: the sample instants are the time events, k * 5 ms.
    let mut me = tumbling();
    let mut instants = Vec::new();
    for _ in 0..4 {
        let event = me.next_time_event(me.time).unwrap();
        instants.push(event);
        me.set_time(event);
        let held = me.held;
        me.x[POS] += 1.0;
        me.event_update().unwrap();
        assert_ne!(me.held, held);
    }
    assert_eq!(instants, [0.005, 0.01, 0.015, 0.02]);
}

#[test]
fn model_exchange_derivatives_agree_with_the_co_simulation_step() {
    let mut cs = tumbling();
    set(&mut cs, "cs_max_step", 1e-4);
    // The motors away from their targets, so that the lag acts too.
    cs.x[MOTOR..MOTOR + 4].copy_from_slice(&[500.0, 700.0, 650.0, 600.0]);
    let mut me = cs.clone();
    // One piece of 4 ms (no sample inside): 40 RK4 steps each.
    cs.do_step(0.0, 0.004).unwrap();
    run_me(&mut me, 0.004, 1e-4);
    let worst = (0..N_X).map(|i| (cs.x[i] - me.x[i]).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "{worst}");
    // A longer flight through the sample events.
    cs.do_step(0.004, 0.001).unwrap();
    run_cs(&mut cs, 0.3, 1e-3);
    run_me(&mut me, 0.3, 1e-4);
    let worst = (0..N_X).map(|i| (cs.x[i] - me.x[i]).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "{worst}");
    let worst_held = (0..N_HELD).map(|i| (cs.held[i] - me.held[i]).abs()).fold(0.0, f64::max);
    assert!(worst_held < 1e-9, "{worst_held}");
}

#[test]
fn the_quaternion_stays_unit() {
    let norm = |q: &[f64]| q.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut cs = tumbling();
    run_cs(&mut cs, 3.0, 1e-3);
    assert!((norm(&cs.x[QUAT..QUAT + 4]) - 1.0).abs() < 1e-14);
    // A Model Exchange master never renormalises: the right-hand side keeps the norm.
    let mut me = tumbling();
    run_me(&mut me, 3.0, 1e-3);
    let drift = (norm(&me.x[QUAT..QUAT + 4]) - 1.0).abs();
    assert!(drift < 1e-9, "{drift}");
    for model in [&cs, &me] {
        let q: Vec<f64> = ["q_w", "q_x", "q_y", "q_z"].iter().map(|n| get(model, n)).collect();
        assert!((norm(&q) - 1.0).abs() < 1e-15);
    }
}

#[test]
fn euler_angles_are_zyx_in_ned() {
    for (roll, pitch, yaw) in [(0.3, -0.2, 2.5), (-1.0, 0.7, -3.0), (0.0, 0.0, 3.1)] {
        let model = model_with(&[("init_roll", roll), ("init_pitch", pitch), ("init_yaw", yaw)]);
        assert!((get(&model, "roll") - roll).abs() < 1e-12);
        assert!((get(&model, "pitch") - pitch).abs() < 1e-12);
        assert!((get(&model, "yaw") - yaw).abs() < 1e-12);
        // The same rotation as yaw about z, then pitch about y, then roll about x.
        let expected = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
        assert!(attitude(&model.x).angle_to(&expected) < 1e-12);
    }
    // Yaw 90 degrees: the body's forward axis points east.
    let model = model_with(&[("init_yaw", std::f64::consts::FRAC_PI_2)]);
    let forward = attitude(&model.x) * Vector3::x();
    assert!((forward - Vector3::y()).norm() < 1e-15);
}

#[test]
fn a_diverging_step_is_discarded_and_leaves_the_state() {
    let mut model = model_with(&[("init_pos_d", -1.0), ("motor_speed_max", 1e11)]);
    set_pwm(&mut model, [PWM_MAX; 4]);
    model.initialize(0.0).unwrap();
    let (x, held) = (model.x, model.held);
    assert!(matches!(model.do_step(0.0, 1e-3), Err(StepError::Discard(_))));
    assert_eq!((model.x, model.held, model.time), (x, held, 0.0));
}

#[test]
fn a_saved_state_continues_bit_identically() {
    let mut a = tumbling();
    run_cs(&mut a, 0.0123, 1e-3 * 1.23);
    let mut out = StateWriter::new();
    a.save(&mut out);
    let bytes = out.into_bytes();
    let mut b = tumbling();
    let mut input = StateReader::new(&bytes);
    b.load(&mut input).unwrap();
    assert!(input.is_empty());
    run_cs(&mut a, 0.1, 1e-3);
    run_cs(&mut b, 0.1, 1e-3);
    assert_eq!(a.x.map(f64::to_bits), b.x.map(f64::to_bits));
    assert_eq!(a.held.map(f64::to_bits), b.held.map(f64::to_bits));
}

#[test]
fn every_settable_variable_is_stored_where_it_is_read() {
    let settable: Vec<_> = NedQuadXFmu::INFO
        .variables
        .iter()
        .filter(|v| v.is_settable())
        .collect();
    let mut model = NedQuadXFmu::new();
    for (i, v) in settable.iter().enumerate() {
        let x = (-0.001 * (i + 1) as f64).clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
        write(&mut model, v, Value::Real(x));
    }
    for (i, v) in settable.iter().enumerate() {
        let x = (-0.001 * (i + 1) as f64).clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
        assert_eq!(read(&model, v), Value::Real(x), "{} is not stored", v.name());
    }
}

#[test]
fn the_model_exchange_states_are_the_declared_ones() {
    let states: Vec<String> = NedQuadXFmu::INFO.states().iter().map(|v| v.name().to_string()).collect();
    assert_eq!(states.len(), N_X);
    let mut model = tumbling();
    let mut x = [0.0; N_X];
    model.continuous_states(&mut x);
    let mut dx = [0.0; N_X];
    model.derivatives(&mut dx);
    for (i, name) in states.iter().enumerate() {
        assert_eq!(get(&model, name), x[i], "{name}");
        assert_eq!(get(&model, &format!("der({name})")), dx[i], "{name}");
    }
    model.set_continuous_states(&[0.5; N_X]);
    assert_eq!(get(&model, "x_motor_4"), 0.5);
}

#[test]
fn only_the_motor_speeds_depend_on_the_inputs_at_initialization() {
    // The motors start at the speed of the initial pulse widths; every other output is a
    // state. Perturb each input in initialization mode: an output that moves must declare it.
    let info = NedQuadXFmu::INFO;
    let base = model_with(&[("init_pos_d", -1.0)]);
    for input in info.variables.iter().filter(|v| v.causality == crate::fmi::spec::Causality::Input) {
        let mut moved = base.clone();
        write(&mut moved, input, Value::Real(1500.0));
        moved.initialize(0.0).unwrap();
        for output in info.variables.iter().filter(|v| v.causality == crate::fmi::spec::Causality::Output) {
            if read(&base, output) != read(&moved, output) {
                assert!(
                    info.input_dependencies(output).contains(&input.vr),
                    "{} moves {} but is not declared",
                    input.name(),
                    output.name()
                );
            }
        }
    }
}

#[test]
fn torque_free_rates_follow_eulers_equations() {
    // Equal rotors at hover: no moment. With p and r, Iyy q' = (Izz - Ixx) r p.
    let mut model = model_with(&[("init_pos_d", -100.0)]);
    let pwm = hover_pwm(&model);
    set_pwm(&mut model, [pwm; 4]);
    model.initialize(0.0).unwrap();
    let (p, q, r) = (1.5, 0.2, -2.0);
    model.x[RATE..RATE + 3].copy_from_slice(&[p, q, r]);
    let [ixx, iyy, izz] = model.airframe.inertia;
    let expected = [(iyy - izz) * q * r / ixx, (izz - ixx) * r * p / iyy, (ixx - iyy) * p * q / izz];
    for (k, name) in ["der(x_rate_p)", "der(x_rate_q)", "der(x_rate_r)"].iter().enumerate() {
        assert!((get(&model, name) - expected[k]).abs() < 1e-15, "{name}");
    }
    // Over a tumble, the kinetic energy and the angular momentum's magnitude are conserved.
    let invariants = |m: &NedQuadXFmu| {
        let w = &m.x[RATE..RATE + 3];
        let energy: f64 = (0..3).map(|i| m.airframe.inertia[i] * w[i] * w[i]).sum();
        let momentum: f64 = (0..3).map(|i| (m.airframe.inertia[i] * w[i]).powi(2)).sum();
        (energy, momentum)
    };
    let before = invariants(&model);
    run_cs(&mut model, 2.0, 1e-3);
    let after = invariants(&model);
    assert!((after.0 - before.0).abs() < 1e-12 * before.0);
    assert!((after.1 - before.1).abs() < 1e-12 * before.1);
    assert!((model.x[RATE + 1] - q).abs() > 0.1, "it tumbled");
}
