//! Closed-loop simulation of plant and controller in plain Rust, with the same sampling
//! scheme as a co-simulation master: a fixed communication step, the controller output
//! held over each step, and the two coupling orders met in practice.

use crate::control::{ControlError, ControllerConfig, NdoSmc};
use crate::physics::{N_CHANNELS, Plant, State, position_index};

/// In which order the master exchanges values at a communication point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CouplingOrder {
    /// Set the new measurement `y(t_k)`, then read `U(t_k)` (OMSimulator, a plain loop).
    GaussSeidel,
    /// Read `U(t_k)` before setting `y(t_k)`, so the controller sees each sample one step
    /// late (libcosim, ECOS, `fmpy.ssp.simulate_ssp`).
    Jacobi,
}

/// One closed-loop run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// The plant with its disturbance and inertia variation.
    pub plant: Plant,
    /// The controller.
    pub controller: ControllerConfig,
    /// Initial plant state.
    pub x0: State,
    /// Start time (s).
    pub t0: f64,
    /// Length of the run (s).
    pub duration: f64,
    /// Communication step (s).
    pub step: f64,
    /// Coupling order of the master.
    pub order: CouplingOrder,
}

impl Default for Scenario {
    /// The paper's section 4: zero initial state, its reference, the disturbance jump at
    /// 6 s, the inertia variation, 20 s; default controller, 1 ms step, Gauss-Seidel.
    fn default() -> Self {
        Self {
            plant: Plant::default(),
            controller: ControllerConfig::default(),
            x0: State::zeros(),
            t0: 0.0,
            duration: 20.0,
            step: 1e-3,
            order: CouplingOrder::GaussSeidel,
        }
    }
}

/// The signals at one communication point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Time (s).
    pub t: f64,
    /// Plant state.
    pub state: State,
    /// Reference positions in use.
    pub reference: [f64; 4],
    /// Input applied over `[t, t + step]` (at the last point: the output, not applied).
    pub u: [f64; 4],
    /// Mismatched disturbance applied by the plant at `t`.
    pub d: [f64; 4],
    /// Disturbance estimate in use.
    pub d_hat: [f64; 4],
}

impl Record {
    /// Tracking error `p - ref` per channel.
    pub fn error(&self) -> [f64; 4] {
        std::array::from_fn(|i| self.state[position_index(i)] - self.reference[i])
    }
}

/// Runs `scenario` and returns one record per communication point, `t0` to the end.
pub fn simulate(scenario: &Scenario) -> Result<Vec<Record>, ControlError> {
    if !(scenario.step.is_finite() && scenario.step > 0.0) {
        return Err(ControlError::InvalidStep(scenario.step));
    }
    let steps = (scenario.duration / scenario.step).round();
    if !(0.0..1e9).contains(&steps) {
        return Err(ControlError::InvalidStep(scenario.duration));
    }
    let steps = steps as usize;
    let plant = &scenario.plant;
    let mut controller = NdoSmc::new(scenario.controller)?;
    controller.initialize(scenario.t0, &scenario.x0)?;
    let mut x = scenario.x0;
    let mut records = Vec::with_capacity(steps + 1);
    let no_external = [0.0; 4];
    for k in 0..=steps {
        let t = scenario.t0 + k as f64 * scenario.step;
        let output = match scenario.order {
            CouplingOrder::GaussSeidel => {
                controller.set_measurement(&x);
                controller.output(t)?
            }
            CouplingOrder::Jacobi => {
                let output = controller.output(t)?;
                controller.set_measurement(&x);
                output
            }
        };
        records.push(Record {
            t,
            state: x,
            reference: output.reference.value,
            u: output.u,
            d: plant.mismatched_at(t, &no_external),
            d_hat: output.d_hat,
        });
        if k == steps {
            break;
        }
        x = plant.advance(&x, t, scenario.step, &output.u, &no_external);
        if !x.iter().all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite("plant state"));
        }
        controller.advance(t, scenario.step, output.u)?;
    }
    Ok(records)
}

/// Threshold of the recovery time (rad or m).
pub const RECOVERY_THRESHOLD: f64 = 1e-3;

/// Performance of one channel (MODEL.md "Metric definitions").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelMetrics {
    /// Max `|error|` over the last `steady_window` seconds.
    pub steady_state_error: f64,
    /// Last time at or after the onset with `|error| > 1e-3`, minus the onset (0 if none).
    pub recovery_time: f64,
    /// Peak `|error|` at or after the onset (MODEL.md's "overshoot").
    pub peak_after_onset: f64,
    /// Integral of `|error|` from the onset on.
    pub iae: f64,
    /// RMS error from the onset on.
    pub rms_error: f64,
    /// Total variation of the input per second over the steady window (chattering; the
    /// window excludes the transients of the start and of the injection).
    pub chattering: f64,
    /// RMS of `d - d_hat` from the onset on.
    pub rms_observer_error: f64,
}

/// The metrics of each channel of `records` for an injection at `onset` and a steady
/// window of `steady_window` seconds at the end.
pub fn metrics(records: &[Record], onset: f64, steady_window: f64) -> [ChannelMetrics; 4] {
    let mut out = [ChannelMetrics::default(); 4];
    let (Some(first), Some(last)) = (records.first(), records.last()) else {
        return out;
    };
    let step = if records.len() > 1 {
        (last.t - first.t) / (records.len() - 1) as f64
    } else {
        0.0
    };
    // Half a step of slack so that a point computed as t0 + k*step counts as "at" a time.
    let steady_from = last.t - steady_window - 0.5 * step;
    let after = |r: &&Record| r.t >= onset - 0.5 * step;
    for (i, m) in out.iter_mut().enumerate().take(N_CHANNELS) {
        let mut count = 0usize;
        let mut sum_sq = 0.0;
        let mut sum_obs_sq = 0.0;
        for r in records.iter().filter(after) {
            let e = r.error()[i].abs();
            m.peak_after_onset = m.peak_after_onset.max(e);
            if e > RECOVERY_THRESHOLD {
                m.recovery_time = (r.t - onset).max(0.0);
            }
            m.iae += e * step;
            sum_sq += e * e;
            sum_obs_sq += (r.d[i] - r.d_hat[i]).powi(2);
            count += 1;
        }
        if count > 0 {
            m.rms_error = (sum_sq / count as f64).sqrt();
            m.rms_observer_error = (sum_obs_sq / count as f64).sqrt();
        }
        let steady: Vec<&Record> = records.iter().filter(|r| r.t >= steady_from).collect();
        m.steady_state_error = steady
            .iter()
            .map(|r| r.error()[i].abs())
            .fold(0.0, f64::max);
        let variation: f64 = steady
            .windows(2)
            .map(|w| (w[1].u[i] - w[0].u[i]).abs())
            .sum();
        if let (Some(a), Some(b)) = (steady.first(), steady.last()) {
            if b.t > a.t {
                m.chattering = variation / (b.t - a.t);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Mode;

    fn run(controller: ControllerConfig, order: CouplingOrder) -> [ChannelMetrics; 4] {
        let scenario = Scenario {
            controller,
            order,
            ..Scenario::default()
        };
        let records = simulate(&scenario).unwrap();
        metrics(&records, scenario.plant.disturbance.onset, 5.0)
    }

    const CHANNELS: [&str; 4] = ["phi", "theta", "psi", "z"];

    /// THE BAR: default tuning, paper scenario, both coupling orders, every channel.
    fn assert_bar(order: CouplingOrder) {
        let m = run(ControllerConfig::default(), order);
        for (name, c) in CHANNELS.iter().zip(m) {
            assert!(
                c.steady_state_error <= 1e-4,
                "{order:?} {name}: steady error {:e}",
                c.steady_state_error
            );
            assert!(
                c.recovery_time <= 0.1,
                "{order:?} {name}: recovery {} s",
                c.recovery_time
            );
            assert!(
                c.peak_after_onset <= 0.01,
                "{order:?} {name}: peak {:e}",
                c.peak_after_onset
            );
            assert!(c.chattering.is_finite());
        }
    }

    #[test]
    fn default_tuning_meets_the_bar_gauss_seidel() {
        assert_bar(CouplingOrder::GaussSeidel);
    }

    #[test]
    fn default_tuning_meets_the_bar_jacobi() {
        assert_bar(CouplingOrder::Jacobi);
    }

    /// Remark 3: without the observer the plant misses the reference by about d/c, which
    /// proves that the disturbance acts and that the observer is what removes it.
    #[test]
    fn without_observer_the_steady_error_is_about_d_over_c() {
        let scenario = Scenario::default();
        let amplitude = scenario.plant.disturbance.mismatched_amplitude;
        for mode in [Mode::TraditionalSmc, Mode::GainScheduledSmc] {
            // Remark 3 assumes the surface is reached and held: the strong reaching of an
            // ideal loop (no latency to allow for), not the default's latency margin.
            let config = ControllerConfig {
                mode,
                latency_margin: 0.0,
                ..ControllerConfig::default()
            };
            let records = simulate(&Scenario {
                controller: config,
                ..scenario
            })
            .unwrap();
            let m = metrics(&records, 6.0, 5.0);
            // The largest |d| over the steady window, from the recorded samples.
            for i in 0..4 {
                let d_max = records
                    .iter()
                    .filter(|r| r.t >= 15.0)
                    .map(|r| r.d[i].abs())
                    .fold(0.0, f64::max);
                assert!(d_max > 0.9 * amplitude[i]);
                let ratio = m[i].steady_state_error / (d_max / config.c[i]);
                assert!(
                    (0.8..1.25).contains(&ratio),
                    "{mode:?} {}: error / (d/c) = {ratio}",
                    CHANNELS[i]
                );
            }
        }
    }

    /// The paper's preset runs in both orders; its numbers are reported, not asserted.
    #[test]
    fn paper_preset_runs() {
        for order in [CouplingOrder::GaussSeidel, CouplingOrder::Jacobi] {
            let m = run(ControllerConfig::paper(), order);
            for c in m {
                assert!(c.steady_state_error.is_finite() && c.steady_state_error < 0.1);
            }
        }
    }

    /// Without disturbance or parameter variation the plant follows the nominal model, so
    /// the two coupling orders agree closely (the prediction compensates the late sample).
    #[test]
    fn coupling_orders_agree_without_disturbance() {
        let mut scenario = Scenario {
            duration: 3.0,
            ..Scenario::default()
        };
        scenario.plant.disturbance.enabled = false;
        scenario.plant.inertia.enabled = false;
        let gauss_seidel = simulate(&scenario).unwrap();
        let jacobi = simulate(&Scenario {
            order: CouplingOrder::Jacobi,
            ..scenario
        })
        .unwrap();
        let worst = gauss_seidel
            .iter()
            .zip(&jacobi)
            .map(|(a, b)| {
                (0..4)
                    .map(|i| (a.error()[i] - b.error()[i]).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        assert!(worst < 1e-7, "largest position difference {worst:e}");
    }

    #[test]
    fn invalid_steps_are_errors() {
        assert!(
            simulate(&Scenario {
                step: 0.0,
                ..Scenario::default()
            })
            .is_err()
        );
        assert!(
            simulate(&Scenario {
                step: f64::NAN,
                ..Scenario::default()
            })
            .is_err()
        );
        assert!(
            simulate(&Scenario {
                duration: f64::INFINITY,
                ..Scenario::default()
            })
            .is_err()
        );
        assert_eq!(metrics(&[], 6.0, 5.0), [ChannelMetrics::default(); 4]);
    }

    fn worst(m: &[ChannelMetrics; 4]) -> (f64, f64, f64) {
        m.iter().fold((0.0, 0.0, 0.0), |acc, c| {
            (
                f64::max(acc.0, c.steady_state_error),
                f64::max(acc.1, c.recovery_time),
                f64::max(acc.2, c.peak_after_onset),
            )
        })
    }

    #[test]
    #[ignore = "tuning sweep"]
    fn sweep() {
        let var = |name: &str| {
            std::env::var(name).ok().map(|v| {
                v.split(',')
                    .map(|x| x.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
        };
        let cs = var("CS").unwrap_or(vec![30.0]);
        let hs = var("HS").unwrap_or(vec![1000.0]);
        let ls = var("LS").unwrap_or(vec![600.0]);
        let steps = var("STEPS").unwrap_or(vec![1e-3]);
        for &c in &cs {
            for &h in &hs {
                for &l in &ls {
                    for &step in &steps {
                        let mut config = ControllerConfig {
                            c: [c; 4],
                            h: [h; 4],
                            lambda: [l; 4],
                            ..ControllerConfig::default()
                        };
                        config.predict_stale_samples =
                            std::env::var("PRED").map_or(true, |v| v != "0");
                        if let Ok(v) = std::env::var("GAINLIMIT") {
                            config.sampled_gain_limit = v.parse().unwrap();
                        }
                        let mut line = format!("c {c:5} h {h:6} l {l:5} T {step:.0e}:");
                        for order in [CouplingOrder::GaussSeidel, CouplingOrder::Jacobi] {
                            let scenario = Scenario {
                                controller: config,
                                order,
                                step,
                                ..Scenario::default()
                            };
                            match simulate(&scenario) {
                                Ok(records) => {
                                    let (sse, rec, peak) = worst(&metrics(&records, 6.0, 5.0));
                                    line +=
                                        &format!("  sse {sse:.2e} rec {rec:.3} peak {peak:.2e}");
                                }
                                Err(e) => line += &format!("  {e}"),
                            }
                        }
                        println!("{line}");
                    }
                }
            }
        }
    }

    #[test]
    #[ignore = "prints the metrics table of docs/CONTROLLER.md; run with --ignored --nocapture"]
    fn print_metrics_table() {
        let default = ControllerConfig::default();
        let cases = [
            ("default (NDOSMC)", default, 1e-3),
            ("paper preset (NDOSMC)", ControllerConfig::paper(), 1e-3),
            (
                "default, mode gain-scheduled SMC",
                ControllerConfig {
                    mode: Mode::GainScheduledSmc,
                    ..default
                },
                1e-3,
            ),
            (
                "default, mode traditional SMC",
                ControllerConfig {
                    mode: Mode::TraditionalSmc,
                    ..default
                },
                1e-3,
            ),
            (
                "default, no stale-sample prediction",
                ControllerConfig {
                    predict_stale_samples: false,
                    ..default
                },
                1e-3,
            ),
            ("default, 10 ms step", default, 1e-2),
        ];
        println!("Per metric: phi / theta / psi / z (rad, rad, rad, m).");
        println!();
        println!(
            "| case | order | steady error | recovery (s) | peak after 6 s | RMS error after 6 s | TV(U)/s, last 5 s | RMS d - d_hat |"
        );
        println!("|---|---|---|---|---|---|---|---|");
        let join =
            |values: [f64; 4], digits: usize| values.map(|v| format!("{v:.digits$e}")).join(" / ");
        let mut peaks = Vec::new();
        for (name, config, step) in cases {
            for order in [CouplingOrder::GaussSeidel, CouplingOrder::Jacobi] {
                let scenario = Scenario {
                    controller: config,
                    order,
                    step,
                    ..Scenario::default()
                };
                let records = match simulate(&scenario) {
                    Ok(records) => records,
                    Err(e) => {
                        println!("| {name} | {order:?} | {e} | | | | | |");
                        continue;
                    }
                };
                let m = metrics(&records, 6.0, 5.0);
                let pick = |f: fn(&ChannelMetrics) -> f64| -> [f64; 4] {
                    std::array::from_fn(|i| f(&m[i]))
                };
                let recovery = pick(|c| c.recovery_time)
                    .map(|v| format!("{v:.3}"))
                    .join(" / ");
                println!(
                    "| {name} | {order:?} | {} | {recovery} | {} | {} | {} | {} |",
                    join(pick(|c| c.steady_state_error), 1),
                    join(pick(|c| c.peak_after_onset), 1),
                    join(pick(|c| c.rms_error), 1),
                    join(pick(|c| c.chattering), 1),
                    join(pick(|c| c.rms_observer_error), 1),
                );
                let peak_u = |from: f64| -> [f64; 4] {
                    std::array::from_fn(|i| {
                        records
                            .iter()
                            .filter(|r| r.t >= from)
                            .map(|r| r.u[i].abs())
                            .fold(0.0, f64::max)
                    })
                };
                peaks.push(format!(
                    "| {name} | {order:?} | {} | {} |",
                    join(peak_u(0.0), 2),
                    join(peak_u(6.0), 2)
                ));
            }
        }
        println!();
        println!("| case | order | max abs U, whole run (N) | max abs U after 6 s (N) |");
        println!("|---|---|---|---|");
        for line in peaks {
            println!("{line}");
        }
    }
}
