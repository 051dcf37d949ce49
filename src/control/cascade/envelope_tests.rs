//! The PID baseline over issue 9's envelope: linear stability margins of every grid point,
//! the closed loop with the rotor-level plant on a subset (and on the whole grid, ignored),
//! and the tuning tools behind the defaults.

use super::rig::{
    ALTITUDE_STEP, ATTITUDE_STEP, Flight, LinearLoop, MOTOR_LAG, Point, Trace, fly, grid,
};
use super::*;

/// The defaults with overrides from the environment variable `CASCADE`, e.g.
/// `CASCADE="inner_p=12,12,12,8;outer_i=3,3,3,1"` (tuning sweeps).
fn config_from_env() -> CascadeConfig {
    let mut c = CascadeConfig::default();
    let Ok(spec) = std::env::var("CASCADE") else {
        return c;
    };
    for item in spec.split(';').filter(|s| !s.trim().is_empty()) {
        let (key, values) = item.split_once('=').expect("key=values");
        let v: Vec<f64> = values
            .split(',')
            .map(|x| x.trim().parse().unwrap())
            .collect();
        let four = || -> [f64; 4] { std::array::from_fn(|i| v[i.min(v.len() - 1)]) };
        match key.trim() {
            "outer_p" => c.outer_p = four(),
            "outer_i" => c.outer_i = four(),
            "max_rate" => c.max_rate = four(),
            "inner_p" => c.inner_p = four(),
            "inner_i" => c.inner_i = four(),
            "inner_d" => c.inner_d = four(),
            "cutoff" => c.derivative_cutoff = four(),
            "thrust_max" => c.thrust_max = v[0] * c.airframe.hover_thrust(),
            other => panic!("unknown key {other}"),
        }
    }
    c
}

/// The plant gain range of the envelope for a channel: `J_nominal/J` (inertia x0.5..x3)
/// for attitude, `m_nominal/m` (mass x0.5..x2) for altitude.
fn gain_range(channel: usize) -> (f64, f64) {
    if channel < 3 {
        (1.0 / 3.0, 2.0)
    } else {
        (0.5, 2.0)
    }
}

/// Per channel (roll, pitch, yaw, altitude): the smallest upper and lower gain margin over
/// steps, delays and motor constants, and where each occurs.
fn linear_margins(config: &CascadeConfig) -> Vec<(usize, f64, String, f64, String)> {
    let mut rows = Vec::new();
    for channel in 0..4 {
        let (g_low, g_high) = gain_range(channel);
        let mut worst_up = (f64::INFINITY, String::new());
        let mut worst_down = (f64::INFINITY, String::new());
        for step in [1e-3, 2e-3, 5e-3, 1e-2] {
            for delay in 0..=3 {
                for tau in [MOTOR_LAG.0, MOTOR_LAG.1] {
                    let at = format!("T = {} ms, delay {delay}, tau {} ms", step * 1e3, tau * 1e3);
                    let base = LinearLoop {
                        channel,
                        step,
                        delay,
                        gain: 1.0,
                        tau,
                    };
                    let (low, high) = base
                        .stable_gain_range(config)
                        .unwrap_or((f64::INFINITY, 0.0));
                    let up = high / g_high;
                    let down = g_low / low;
                    if up < worst_up.0 {
                        worst_up = (up, at.clone());
                    }
                    if down < worst_down.0 {
                        worst_down = (down, at);
                    }
                }
            }
        }
        rows.push((channel, worst_up.0, worst_up.1, worst_down.0, worst_down.1));
    }
    rows
}

#[test]
fn every_grid_point_is_stable_with_gain_margin_and_damping() {
    // The design constraints of the defaults, on the linearised sampled loop of every
    // step, delay and motor constant of the envelope: stable for every plant gain of the
    // grid multiplied or divided by a further 1.5 (3.5 dB of gain margin beyond the
    // grid's 6:1 inertia and 4:1 mass ranges), and every pole damped by at least 0.15 at
    // the grid's gains. Roll, pitch and yaw share their normalised gains, so roll stands
    // for the three.
    let config = CascadeConfig::default();
    for channel in [0, 3] {
        let score = linear_score(&config, channel, DESIGN_DAMPING);
        assert!(score.is_ok(), "channel {channel}: {score:?}");
    }
    // The figure the search minimised: the error amplitude per unit amplitude of the
    // paper's 0.4 rad/s disturbance, worst over the grid.
    assert!(linear_score(&config, 0, 0.0).unwrap() < 0.08);
    assert!(linear_score(&config, 3, 0.0).unwrap() < 0.08);
}

#[test]
#[ignore = "tuning tool: prints the linear margins of the CASCADE overrides"]
fn print_linear_margins() {
    let config = config_from_env();
    println!("{config:?}");
    for (channel, up, up_at, down, down_at) in linear_margins(&config) {
        println!("channel {channel}: upper {up:.2} ({up_at}), lower {down:.2} ({down_at})");
        let (low, high) = gain_range(channel);
        let mut zeta = (f64::INFINITY, String::new());
        for step in [1e-3, 2e-3, 5e-3, 1e-2] {
            for delay in 0..=3 {
                for tau in [MOTOR_LAG.0, MOTOR_LAG.1] {
                    for gain in [low, 1.0, high] {
                        let l = LinearLoop {
                            channel,
                            step,
                            delay,
                            gain,
                            tau,
                        };
                        let z = l.min_damping(&config);
                        if z < zeta.0 {
                            zeta = (z, format!("{l:?}"));
                        }
                    }
                }
            }
        }
        println!(
            "  least damping {:.3} at {}; score {:?}",
            zeta.0,
            zeta.1,
            linear_score(&config, channel, design_damping())
        );
    }
}

/// The least damping ratio the design allows at a grid point (0.15), or `DAMPING` from the
/// environment (tuning sweeps).
fn design_damping() -> f64 {
    std::env::var("DAMPING").map_or(DESIGN_DAMPING, |v| v.parse().unwrap())
}

/// The damping floor of the default tuning.
const DESIGN_DAMPING: f64 = 0.15;

/// The paper's disturbance frequency (rad/s).
const DISTURBANCE_OMEGA: f64 = 0.4;

/// The worst predicted amplitude of the error under the paper's sinusoidal disturbance
/// (amplitude 1) over steps, delays and motor constants and the grid's plant gains, or
/// where a loop is unstable for a plant gain of the grid times or over 1.5, or has a pole
/// damped less than `damping` at a plant gain of the grid.
fn linear_score(config: &CascadeConfig, channel: usize, damping: f64) -> Result<f64, String> {
    let (low, high) = gain_range(channel);
    let mut worst: f64 = 0.0;
    for step in [1e-3, 2e-3, 5e-3, 1e-2] {
        for delay in 0..=3 {
            for tau in [MOTOR_LAG.0, MOTOR_LAG.1] {
                let at = |gain: f64| LinearLoop {
                    channel,
                    step,
                    delay,
                    gain,
                    tau,
                };
                for gain in [low / 1.5, low, 1.0, high, high * 1.5] {
                    let radius = at(gain).spectral_radius(config);
                    if radius >= 1.0 {
                        return Err(format!(
                            "T = {step}, delay {delay}, tau {tau}, gain {gain:.3}: radius {radius}"
                        ));
                    }
                }
                for gain in [low, 1.0, high] {
                    let zeta = at(gain).min_damping(config);
                    if zeta < damping {
                        return Err(format!(
                            "T = {step}, delay {delay}, tau {tau}, gain {gain:.3}: damping {zeta}"
                        ));
                    }
                    worst = worst.max(at(gain).disturbance_gain(config, DISTURBANCE_OMEGA));
                }
            }
        }
    }
    Ok(worst)
}

/// Coordinate search in log space from `config` over the gains of `channel`'s group (the
/// three attitude channels share theirs): the feasible tuning with the smallest
/// [`linear_score`] found, and its score.
fn coordinate_search(mut config: CascadeConfig, channel: usize) -> Option<(CascadeConfig, f64)> {
    type Field = fn(&mut CascadeConfig) -> &mut [f64; 4];
    let all: [(&str, Field); 6] = [
        ("outer_p", |c| &mut c.outer_p),
        ("outer_i", |c| &mut c.outer_i),
        ("inner_p", |c| &mut c.inner_p),
        ("inner_i", |c| &mut c.inner_i),
        ("inner_d", |c| &mut c.inner_d),
        ("cutoff", |c| &mut c.derivative_cutoff),
    ];
    // FIX=inner_i,cutoff holds those gains at their start values.
    let fixed = std::env::var("FIX").unwrap_or_default();
    let fields: Vec<Field> = all
        .iter()
        .filter(|(name, _)| !fixed.split(',').any(|f| f == *name))
        .map(|(_, f)| *f)
        .collect();
    let channels: &[usize] = if channel < 3 { &[0, 1, 2] } else { &[3] };
    let mut best = linear_score(&config, channel, design_damping()).ok()?;
    let mut factor = 1.3;
    while factor > 1.01 {
        let mut improved = false;
        for &f in &fields {
            for direction in [factor, 1.0 / factor] {
                let mut trial = config;
                let v = f(&mut trial)[channel] * direction;
                for &ch in channels {
                    f(&mut trial)[ch] = v;
                }
                if let Ok(score) = linear_score(&trial, channel, design_damping()) {
                    if score < best * (1.0 - 1e-4) {
                        best = score;
                        config = trial;
                        improved = true;
                    }
                }
            }
        }
        if !improved {
            factor = factor.sqrt();
        }
    }
    Some((config, best))
}

#[test]
#[ignore = "tuning tool: multi-start coordinate search of channel CHANNEL (0 attitude, 3 altitude), STARTS random starts, DAMPING"]
fn search_gains() {
    let channel: usize = std::env::var("CHANNEL").map_or(0, |v| v.parse().unwrap());
    let starts: usize = std::env::var("STARTS").map_or(0, |v| v.parse().unwrap());
    let base = config_from_env();
    let mut candidates = vec![base];
    // A fixed linear congruential sequence: reproducible starts without a dependency.
    let mut seed: u64 = 12345;
    let mut uniform = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..starts {
        let mut c = base;
        let mut draw = |lo: f64, hi: f64| lo * (hi / lo).powf(uniform());
        let v = [
            draw(1.0, 8.0),
            draw(0.2, 6.0),
            draw(3.0, 15.0),
            draw(0.1, 8.0),
            draw(0.05, 0.5),
            draw(10.0, 80.0),
        ];
        let channels: &[usize] = if channel < 3 { &[0, 1, 2] } else { &[3] };
        let fixed = std::env::var("FIX").unwrap_or_default();
        let free = |name: &str| !fixed.split(',').any(|f| f == name);
        for &ch in channels {
            c.outer_p[ch] = v[0];
            c.outer_i[ch] = v[1];
            c.inner_p[ch] = v[2];
            if free("inner_i") {
                c.inner_i[ch] = v[3];
            }
            c.inner_d[ch] = v[4];
            if free("cutoff") {
                c.derivative_cutoff[ch] = v[5];
            }
        }
        candidates.push(c);
    }
    let mut best: Option<(CascadeConfig, f64)> = None;
    for start in candidates {
        if let Some((c, score)) = coordinate_search(start, channel) {
            if best.as_ref().is_none_or(|(_, b)| score < *b) {
                println!(
                    "outer_p {:.3} outer_i {:.3} inner_p {:.3} inner_i {:.3} inner_d {:.4} cutoff {:.2}: worst |e/d| {score:.4}",
                    c.outer_p[channel],
                    c.outer_i[channel],
                    c.inner_p[channel],
                    c.inner_i[channel],
                    c.inner_d[channel],
                    c.derivative_cutoff[channel]
                );
                best = Some((c, score));
            }
        }
    }
    assert!(best.is_some(), "no feasible start");
}

/// What one grid point measured: per channel roll, pitch, yaw, altitude.
#[derive(Clone, Debug, Default)]
struct PointResult {
    /// Why a flight failed, if one did.
    failure: Option<String>,
    /// Max |error| over the last 5 s of the paper's scenario.
    paper_steady: [f64; 4],
    /// Max |error| over the last 5 s of 20 s under the constant disturbances.
    constant_steady: [f64; 4],
    /// Overshoot (fraction of the step) of the attitude steps and the altitude step.
    overshoot: [f64; 4],
    /// Settling time into 2 % of the step (s).
    settling: [f64; 4],
    /// Settling time of the altitude step into 1 cm (s).
    altitude_settling_1cm: f64,
}

fn measure(config: &CascadeConfig, point: &Point) -> PointResult {
    let mut r = PointResult::default();
    let mut run = |flight: Flight| -> Option<Trace> {
        match fly(config, point, flight) {
            Ok(trace) => Some(trace),
            Err(e) => {
                r.failure.get_or_insert(format!("{flight:?}: {e}"));
                None
            }
        }
    };
    let paper = run(Flight::Paper);
    let constant = run(Flight::ConstantDisturbance);
    let altitude = run(Flight::AltitudeStep);
    let attitude: Vec<Option<Trace>> = (0..3).map(|ch| run(Flight::AttitudeStep(ch))).collect();
    if let Some(t) = paper {
        r.paper_steady = std::array::from_fn(|ch| t.steady_error(ch, 5.0));
    }
    if let Some(t) = constant {
        r.constant_steady = std::array::from_fn(|ch| t.steady_error(ch, 5.0));
    }
    if let Some(t) = altitude {
        let (over, settle) = t.step_response(3, ALTITUDE_STEP, ALTITUDE_STEP, 0.02 * ALTITUDE_STEP);
        r.overshoot[3] = over;
        r.settling[3] = settle;
        r.altitude_settling_1cm = t.step_response(3, ALTITUDE_STEP, ALTITUDE_STEP, 0.01).1;
    }
    for (ch, t) in attitude.iter().enumerate() {
        if let Some(t) = t {
            let (over, settle) =
                t.step_response(ch, ATTITUDE_STEP, ATTITUDE_STEP, 0.02 * ATTITUDE_STEP);
            r.overshoot[ch] = over;
            r.settling[ch] = settle;
        }
    }
    r
}

fn describe(p: &Point) -> String {
    format!(
        "{} ms, delay {}, m x{}, J x{}",
        p.step * 1e3,
        p.delay,
        p.mass,
        p.inertia
    )
}

fn print_report(results: &[(Point, PointResult)]) {
    let failures: Vec<_> = results
        .iter()
        .filter(|(_, r)| r.failure.is_some())
        .collect();
    println!(
        "{} points, {} with a failed flight",
        results.len(),
        failures.len()
    );
    for (p, r) in &failures {
        println!("  {}: {}", describe(p), r.failure.as_deref().unwrap_or(""));
    }
    let flown: Vec<(Point, PointResult)> = results
        .iter()
        .filter(|(_, r)| r.failure.is_none())
        .cloned()
        .collect();
    // The paper's altitude at mass x2 is out of reach of any controller (the rotors give
    // 1.25 times that weight, the pitch of up to 1 rad needs 1.85): reported apart.
    let feasible = |p: &Point| p.mass <= 1.0;
    type Metric = Box<dyn Fn(&Point, &PointResult) -> [f64; 4]>;
    let rows: [(&str, Metric); 5] = [
        (
            "paper steady error (rad, m; z without mass x2)",
            Box::new(move |p, r| {
                let mut v = r.paper_steady;
                if !feasible(p) {
                    v[3] = f64::NEG_INFINITY;
                }
                v
            }),
        ),
        (
            "constant-disturbance steady error",
            Box::new(|_, r| r.constant_steady),
        ),
        (
            "step overshoot (fraction of the step)",
            Box::new(|_, r| r.overshoot),
        ),
        ("step settling into 2 % (s)", Box::new(|_, r| r.settling)),
        (
            "altitude settling into 1 cm (s) | paper z, mass x2 (m)",
            Box::new(move |p, r| {
                let heavy = if feasible(p) {
                    f64::NEG_INFINITY
                } else {
                    r.paper_steady[3]
                };
                [
                    r.altitude_settling_1cm,
                    heavy,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ]
            }),
        ),
    ];
    println!("| metric | roll | pitch | yaw | altitude |");
    println!("|---|---|---|---|---|");
    for (name, f) in &rows {
        let worst: [(f64, Point); 4] = std::array::from_fn(|ch| {
            flown.iter().map(|(p, r)| (f(p, r)[ch], *p)).fold(
                (f64::NEG_INFINITY, Point::NOMINAL),
                |a, b| {
                    if b.0 > a.0 { b } else { a }
                },
            )
        });
        let cells: Vec<String> = worst
            .iter()
            .map(|(v, p)| {
                if v.is_finite() || *v == f64::INFINITY {
                    format!("{v:.2e} ({})", describe(p))
                } else {
                    "-".into()
                }
            })
            .collect();
        println!("| worst {name} | {} |", cells.join(" | "));
        if let Some((p, r)) = flown.iter().find(|(p, _)| *p == Point::NOMINAL) {
            let cells: Vec<String> = f(p, r)
                .iter()
                .map(|x| {
                    if x.is_finite() {
                        format!("{x:.2e}")
                    } else {
                        "-".into()
                    }
                })
                .collect();
            println!("| nominal {name} | {} |", cells.join(" | "));
        }
    }
}

#[test]
#[ignore = "the whole envelope (144 points, 6 flights each): about 20 s in release"]
fn full_envelope() {
    let config = config_from_env();
    let results: Vec<(Point, PointResult)> =
        grid().iter().map(|p| (*p, measure(&config, p))).collect();
    print_report(&results);
    if std::env::var("VERBOSE").is_ok() {
        for (p, r) in &results {
            println!("{}: {r:?}", describe(p));
        }
    }
    assert!(results.iter().all(|(_, r)| r.failure.is_none()));
}

#[test]
#[ignore = "debugging tool: prints one flight (POINT=step,delay,mass,inertia FLIGHT=paper|constant|altitude|roll|pitch|yaw EVERY=seconds)"]
fn print_flight() {
    let config = config_from_env();
    let v: Vec<f64> = std::env::var("POINT")
        .unwrap_or("0.001,0,1,1".into())
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let point = Point {
        step: v[0],
        delay: v[1] as usize,
        mass: v[2],
        inertia: v[3],
    };
    let flight = match std::env::var("FLIGHT").as_deref().unwrap_or("paper") {
        "paper" => Flight::Paper,
        "constant" => Flight::ConstantDisturbance,
        "altitude" => Flight::AltitudeStep,
        "roll" => Flight::AttitudeStep(0),
        "pitch" => Flight::AttitudeStep(1),
        _ => Flight::AttitudeStep(2),
    };
    let every: f64 = std::env::var("EVERY").map_or(0.5, |v| v.parse().unwrap());
    match fly(&config, &point, flight) {
        Ok(trace) => {
            let mut next = 0.0;
            for (t, x) in trace.t.iter().zip(&trace.x) {
                if *t >= next - 1e-9 {
                    println!("{t:7.3} {:?}", x.map(|v| (v * 1e4).round() / 1e4));
                    next += every;
                }
            }
        }
        Err(e) => println!("{e}"),
    }
}

#[test]
fn a_subset_of_the_envelope_flies_well_with_the_rotor_level_plant() {
    // The corners that bound the envelope: nominal; the fastest plant with the longest
    // delay (the upper gain margin); the slowest plant with the longest delay (the lower
    // margin and the least damping); the heaviest vehicle; a light and sluggish one.
    let config = CascadeConfig::default();
    let points = [
        Point::NOMINAL,
        Point {
            step: 1e-2,
            delay: 3,
            mass: 0.5,
            inertia: 0.5,
        },
        Point {
            step: 1e-2,
            delay: 3,
            mass: 1.0,
            inertia: 3.0,
        },
        Point {
            step: 5e-3,
            delay: 2,
            mass: 2.0,
            inertia: 1.0,
        },
        Point {
            step: 2e-3,
            delay: 1,
            mass: 0.5,
            inertia: 3.0,
        },
    ];
    for point in &points {
        let r = measure(&config, point);
        let at = describe(point);
        if point.mass > 1.0 {
            // The paper's pitch of up to 1 rad needs more thrust than the rotors give a
            // vehicle twice as heavy: only its attitude is judged.
            assert!(
                r.failure.is_none() || r.failure.as_deref().is_some_and(|f| f.starts_with("Paper")),
                "{at}: {:?}",
                r.failure
            );
        } else {
            assert!(r.failure.is_none(), "{at}: {:?}", r.failure);
            assert!(r.paper_steady[3] < 0.08, "{at}: {:?}", r.paper_steady);
        }
        let paper_bound = [0.05, 0.04, 0.12];
        for (ch, bound) in paper_bound.iter().enumerate() {
            assert!(r.paper_steady[ch] < *bound, "{at}: {:?}", r.paper_steady);
            assert!(
                r.constant_steady[ch] < 1e-3,
                "{at}: {:?}",
                r.constant_steady
            );
            assert!(r.overshoot[ch] < 0.75, "{at}: {:?}", r.overshoot);
        }
        assert!(r.constant_steady[3] < 5e-3, "{at}: {:?}", r.constant_steady);
        assert!(r.overshoot[3] < 0.15, "{at}: {:?}", r.overshoot);
        assert!(
            r.settling.iter().all(|t| t.is_finite()),
            "{at}: {:?}",
            r.settling
        );
    }
}
