//! One 1 ms communication step of the plant: the physics alone, the model behind the FMI
//! trait, and `fmi2DoStep` through the C ABI of the built shared library. The ratio of the
//! last to the first is what the FMI layer costs (target: under 10 %).

#[path = "../../../tests/common/fmi_harness.rs"]
mod harness;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use ndosmc::fmi::model::Model;
use ndosmc::models::QuadrotorFmu;
use ndosmc::models::quadrotor::variables::vr;
use ndosmc::physics::{Airframe, DisturbanceProfile, InertiaVariation, Plant, State};

const H: f64 = 1e-3;

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("quadrotor 1 ms step");

    let plant = Plant {
        airframe: Airframe::default(),
        disturbance: DisturbanceProfile::default(),
        inertia: InertiaVariation::default(),
        max_step: 1e-4,
    };
    let u = [1e-4, -1e-4, 5e-5, 1.77];
    let d_ext = [0.0; 4];
    let mut x = State::zeros();
    let mut t = 0.0;
    group.bench_function("physics Plant::advance", |b| {
        b.iter(|| {
            x = plant.advance(black_box(&x), t, H, &u, &d_ext);
            t += H;
        })
    });

    let mut model = QuadrotorFmu::new();
    for v in QuadrotorFmu::INFO.variables {
        if let ndosmc::fmi::spec::Start::Real(Some(s)) = v.start {
            model.set_real(v.vr, s);
        }
    }
    model.initialize(0.0).expect("initialize");
    let mut t = 0.0;
    group.bench_function("model Model::do_step", |b| {
        b.iter(|| {
            model.do_step(black_box(t), H).expect("step");
            t += H;
        })
    });

    let library = harness::Library::load("quadrotor_fmu", QuadrotorFmu::GUID);
    let fmu = library.instantiate("bench");
    fmu.initialize();
    assert_eq!(
        fmu.set_real(&[vr::U1, vr::U2, vr::U3, vr::U4], &u),
        harness::OK
    );
    let mut t = 0.0;
    group.bench_function("C ABI fmi2DoStep", |b| {
        b.iter(|| {
            assert_eq!(fmu.do_step(black_box(t), H), harness::OK);
            t += H;
        })
    });
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
