//! One 1 ms communication step of the controller, as a master drives it: set the measured
//! state, read U, advance. Directly on `NdoSmc` in Rust, and through the C ABI of the built
//! shared library (`fmi2SetReal`, `fmi2GetReal`, `fmi2DoStep`).

#[path = "../../../tests/common/fmi_harness.rs"]
mod harness;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use ndosmc::control::{ControllerConfig, NdoSmc, paper_reference};
use ndosmc::fmi::model::Variables;
use ndosmc::models::ControllerFmu;
use ndosmc::models::controller::variables::vr;
use ndosmc::physics::State;

const H: f64 = 1e-3;
const MEASURED: [u32; 8] = [
    vr::phi,
    vr::dphi,
    vr::theta,
    vr::dtheta,
    vr::psi,
    vr::dpsi,
    vr::z,
    vr::dz,
];
const CONTROL: [u32; 4] = [vr::U, vr::U + 1, vr::U + 2, vr::U + 3];

/// A measurement near the reference at `t`, different at every step.
fn measurement(t: f64) -> [f64; 8] {
    let r = paper_reference(t - 1e-3);
    [
        r.value[0], r.rate[0], r.value[1], r.rate[1], r.value[2], r.rate[2], 2.0, 0.0,
    ]
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("controller 1 ms step");

    let mut controller = NdoSmc::new(ControllerConfig::default()).expect("config");
    controller
        .initialize(0.0, &State::zeros())
        .expect("initialize");
    let mut t = 0.0;
    group.bench_function("control NdoSmc", |b| {
        b.iter(|| {
            controller.set_measurement(&State::from(measurement(t)));
            let u = black_box(controller.output(t).expect("output")).u;
            controller.advance(t, H, u).expect("advance");
            t += H;
        })
    });

    let library = harness::Library::load("ndosmc_controller_fmu", ControllerFmu::GUID);
    let fmu = library.instantiate("bench");
    fmu.initialize();
    let mut t = 0.0;
    let mut u = [0.0; 4];
    group.bench_function("C ABI set + get + fmi2DoStep", |b| {
        b.iter(|| {
            let x = measurement(t);
            assert_eq!(fmu.set_real(&MEASURED, &x), harness::OK);
            let values = fmu.get_real(&CONTROL);
            u.copy_from_slice(&values);
            assert_eq!(fmu.do_step(black_box(t), H), harness::OK);
            t += H;
        })
    });
    black_box(u);
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
