"""The bench machinery on a very short horizon (no timing assertions), and the NumPy port.

(c) the plain Python/NumPy closed loop and (d) its PythonFMU packages must reproduce the Rust
FMUs driven by the fmpy master (a); in practice they agree bit for bit. The port's drift tests
cover every branch it claims (both master orders with and without the prediction of stale
samples, both output timings, the three modes, both switching laws, the loop-bandwidth caps,
the matched-disturbance observer and d_hat' feed-forward, the reference shaper, matched
disturbances, ``omega_r``, the smooth start, another ``max_step``), each to 1e-9 on all 24
signals.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim import bench, metadata, pymodel
from ndosmc_sim.fmu import FmuInfo
from ndosmc_sim.master import ClosedLoopMaster, _time_grid
from ndosmc_sim.presets import preset

STOP = 0.2


@pytest.fixture(scope="module")
def report(plant_fmu: Path, controller_fmu: Path) -> bench.BenchReport:
    return bench.run_bench(
        stop=STOP,
        repeat=1,
        n_instances=5,
        variants=("a", "a0", "b", "b_bare", "c", "d"),
        plant_fmu=plant_fmu,
        controller_fmu=controller_fmu,
    )


def test_every_variant_ran_and_the_ports_agree_with_the_rust_fmus(
    report: bench.BenchReport,
) -> None:
    for key in ("a", "a0", "b", "b_bare", "c", "d"):
        assert len(report.wall[key]) == 1
        assert report.wall[key][0] > 0
    assert report.agreement["a0_vs_a"] == 0.0  # the two call paths are the same loop
    assert report.agreement["c_vs_a"] < 1e-9
    assert report.agreement["d_vs_a"] < 1e-9
    # libcosim is a Jacobi master; with the default output_timing = predicted the controller
    # takes in the measurement only in its step, so the loop is the same in every order
    assert report.agreement["b_vs_a_jacobi"] < 1e-12


def test_profile_memory_and_state_figures(report: bench.BenchReport) -> None:
    b = report.breakdown
    assert b is not None
    assert b["steps"] == round(STOP / 1e-3)
    assert b["model_ns"] > 0
    assert b["in_fmi_calls_ns"] >= b["call_overhead_ns"]
    assert {p["fmi_calls"] for p in report.profiles} == {"fmpy", "direct"}
    for role in ("plant", "controller"):
        mem = report.memory[role]
        assert mem["instances"] == 5
        # (5 instances are too few for a stable figure: malloc reuses cached chunks)
        assert mem["native_heap_bytes"] is None or mem["native_heap_bytes"] >= 0
        st = report.state_size[role]
        assert st["serialized_bytes"] == st["fmi2SerializedFMUstateSize"] > 0


def test_report_files(report: bench.BenchReport, tmp_path: Path) -> None:
    md, js = bench.write_report(report, tmp_path)
    text = md.read_text(encoding="utf-8")
    for needle in ("(a) Rust FMUs", "(c)/(a)", "(d)/(a)", "(c)/(b)", "Where the time goes"):
        assert needle in text
    assert "nproc" in text
    assert js.stat().st_size > 0


#: The port's drift tests: each scenario exercises one branch, on top of a perturbed start
#: (initial attitude, disturbance onset at 0.1 s, a stronger inertia variation).
BASE_PLANT = {"phi0": 0.03, "psi0": -0.05, "dist_onset": 0.1, "alpha2": 9.0}
MATCHED = {f"d_matched_amp{i}": a for i, a in enumerate((0.3, -0.2, 0.5, 0.4), start=1)}
MATCHED_BOUND = {f"matched_bound{i}": abs(a) for i, a in enumerate(MATCHED.values(), start=1)}
PORT_CASES: dict[str, tuple[dict[str, Any], dict[str, Any], str]] = {
    # name: (plant start values, controller start values, master order); the max_step case
    # runs at a 10 ms step (3 sub-steps of 3.3 ms instead of 100 of 0.1 ms) with the raw
    # reference and no latency margin (PORT_BASELINE): at 1 ms, or with the default's gentler
    # loop, RK4 is so accurate that max_step changes the trajectory by less than the tolerance.
    "default NDOSMC": ({}, {}, "gauss-seidel"),
    "paper gains, sgn": ({}, preset("paper", "ndosmc"), "gauss-seidel"),
    "traditional SMC": ({}, {"mode": "traditional_smc"}, "gauss-seidel"),
    "gain-scheduled SMC, sgn": (
        {},
        {"mode": "gain_scheduled_smc", "switching": "sign"},
        "gauss-seidel",
    ),
    "no prediction": ({}, {"predict_stale_samples": False}, "gauss-seidel"),
    "known measurement delay": ({}, {"measurement_delay": 3e-4}, "gauss-seidel"),
    "feedthrough": ({}, {"output_timing": "feedthrough"}, "gauss-seidel"),
    "feedthrough, Jacobi, stale samples predicted": (
        {},
        {"output_timing": "feedthrough"},
        "jacobi",
    ),
    "feedthrough, Jacobi, no prediction": (
        {},
        {"output_timing": "feedthrough", "predict_stale_samples": False},
        "jacobi",
    ),
    "feedthrough, Jacobi, traditional SMC, sgn": (
        {},
        {"output_timing": "feedthrough", "mode": "traditional_smc", "switching": "sign"},
        "jacobi",
    ),
    "matched disturbances": (MATCHED, MATCHED_BOUND, "gauss-seidel"),
    "omega_r": ({"omega_r": 400.0}, {"omega_r": 400.0}, "gauss-seidel"),
    "smooth start": ({"dist_smooth_start": True}, {}, "gauss-seidel"),
    "max_step": (
        {"max_step": 4e-3},
        {"reference_shaper": False, "latency_margin": 0.0},
        "gauss-seidel",
    ),
    # The loop-bandwidth rule: at 1 ms the reaching-gain cap (2/3 of the bandwidth), at 10 ms
    # also the surface slope (a third of it; the max_step case has the default margin there).
    "latency margin 0": ({}, {"latency_margin": 0.0}, "gauss-seidel"),
    "latency margin 0.5, 10 ms step": ({}, {"latency_margin": 0.5}, "gauss-seidel"),
    # The matched-disturbance observer and the d_hat' feed-forward (on by default): off, on a
    # matched disturbance, and a gain above half the bandwidth (capped there).
    "matched observer off": ({}, {"matched_observer_gain": 0.0}, "gauss-seidel"),
    "matched observer, matched disturbances, Jacobi": (
        MATCHED,
        MATCHED_BOUND | {"output_timing": "feedthrough"},
        "jacobi",
    ),
    "matched observer gain capped by the bandwidth": (
        {},
        {"matched_observer_gain": 500.0},
        "gauss-seidel",
    ),
    # The noise limit of the observer gains, the loop's bandwidth and the filters: without
    # sensor noise the port's plant gives no position noise to speak of, so a tiny limit makes
    # the round-off-level estimate bind (and a Jacobi run, whose stale samples the observer
    # differentiates in steps, gives it more to see).
    "noise limit binding": ({}, {"noise_rate_limit": 1e-9}, "gauss-seidel"),
    # A wave on the height's kinematic disturbance at 3000 rad/s alternates its samples at
    # 1 ms, which the observer reads as height noise: the altitude's estimate is led by the
    # lag the limit adds (NOISE_LAG_MAX binds with the tighter limit from 0.4 s on: 591 of
    # the 600 outputs of that case's 0.6 s are led over the cap).
    "noise limit binding on the height, led": (
        {"dist_omega": 3000.0},
        {"noise_rate_limit": 1e-2},
        "gauss-seidel",
    ),
    "noise limit binding on the height, lead capped": (
        {"dist_omega": 3000.0},
        {"noise_rate_limit": 1e-3},
        "gauss-seidel",
    ),
    "noise limit binding, Jacobi": (
        MATCHED,
        MATCHED_BOUND | {"noise_rate_limit": 1e-9},
        "jacobi",
    ),
    # The reference shaper (on by default): off, and other limits on every channel.
    "reference shaper off": ({}, {"reference_shaper": False}, "gauss-seidel"),
    "reference shaper limits": (
        {},
        {
            "shaper_frequency1": 9.0,
            "shaper_rate_max2": 0.05,
            "shaper_accel_max3": 2.0,
            "shaper_frequency4": 6.0,
            "shaper_rate_max4": 0.5,
        },
        "gauss-seidel",
    ),
    "reference shaper, traditional SMC, 10 ms step": (
        {},
        {"mode": "traditional_smc", "latency_margin": 0.0},
        "gauss-seidel",
    ),
}
#: Cases whose branch is checked against the FMUs with these controller start values (and
#: the base plant) instead of the defaults: the case's other settings are only its setting.
PORT_BASELINE: dict[str, dict[str, Any]] = {
    "max_step": {"reference_shaper": False, "latency_margin": 0.0},
}
PORT_STOP = 0.3
#: Cases that run longer than PORT_STOP: the capped lead binds only once the observer's
#: start-up mean has given way to the limited gain (from 0.4 s there).
PORT_STOP_OF = {"noise limit binding on the height, lead capped": 0.6}
PORT_STEP = {
    "max_step": 1e-2,
    "latency margin 0.5, 10 ms step": 1e-2,
    "reference shaper, traditional SMC, 10 ms step": 1e-2,
}
#: Drift allowed between the port and the FMUs; a case's branch must move the FMUs' trajectory
#: by more than ten times this (so a port that ignored the branch would fail).
PORT_TOLERANCE = 1e-9


def _enum_values(metadata: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """Item names of the enumeration parameters replaced by the FMU's values."""
    enums = metadata["enumerations"]
    return {k: enums[k][v] if isinstance(v, str) and k in enums else v for k, v in params.items()}


@pytest.fixture(scope="module")
def port_metadata(plant_fmu: Path, controller_fmu: Path) -> dict[str, Any]:
    return metadata.port_metadata(plant_fmu, controller_fmu)


@pytest.fixture(scope="module")
def fmu_base(master: ClosedLoopMaster) -> dict[str, Any]:
    """The FMUs on the base scenario, per order and step (to check that a case changes
    something)."""
    return {
        (order, step): master.run(
            step=step,
            stop=PORT_STOP,
            record=list(pymodel.SIM_COLUMNS),
            plant_params=BASE_PLANT,
            order=order,  # type: ignore[arg-type]
            progress=False,
        )
        for order in ("gauss-seidel", "jacobi")
        for step in {1e-3, *PORT_STEP.values()}
    }


@pytest.mark.parametrize("name", list(PORT_CASES))
def test_numpy_port_reproduces_the_fmus(
    master: ClosedLoopMaster, port_metadata: dict[str, Any], fmu_base: dict[str, Any], name: str
) -> None:
    plant_extra, controller, order = PORT_CASES[name]
    plant = BASE_PLANT | plant_extra
    controller = _enum_values(port_metadata, controller)
    step = PORT_STEP.get(name, 1e-3)
    stop = PORT_STOP_OF.get(name, PORT_STOP)
    times, steps = _time_grid(0.0, stop, step, accumulate=False)
    ported = pymodel.simulate(times, steps, port_metadata, plant, controller, order=order)
    fmus = master.run(
        step=step,
        stop=stop,
        record=list(pymodel.SIM_COLUMNS),
        plant_params=plant,
        controller_params=controller,
        order=order,  # type: ignore[arg-type]
        progress=False,
    )
    drift = {c: float(np.max(np.abs(ported[:, i] - fmus[c]))) for i, c in enumerate(fmus.columns)}
    assert list(fmus.columns) == list(pymodel.SIM_COLUMNS)
    bad = {c: d for c, d in drift.items() if d >= PORT_TOLERANCE}
    assert not bad, (name, bad)
    if plant_extra or controller:  # the case's branch changes the trajectory
        if name in PORT_BASELINE:
            base = master.run(
                step=step,
                stop=PORT_STOP,
                record=list(pymodel.SIM_COLUMNS),
                plant_params=BASE_PLANT,
                controller_params=_enum_values(port_metadata, PORT_BASELINE[name]),
                order=order,  # type: ignore[arg-type]
                progress=False,
            )
        else:
            base = fmu_base[(order, step)]
        n = min(len(base[fmus.columns[0]]), len(fmus[fmus.columns[0]]))
        moved = max(float(np.max(np.abs(fmus[c][:n] - base[c][:n]))) for c in fmus.columns)
        assert moved > 10 * PORT_TOLERANCE, (name, moved)


def test_numpy_port_refuses_what_it_does_not_cover(port_metadata: dict[str, Any]) -> None:
    plant, ctrl, enums = (
        port_metadata["plant"],
        port_metadata["controller"],
        port_metadata["enumerations"],
    )
    with pytest.raises(NotImplementedError, match="reference"):
        pymodel.NdoSmcModel(ctrl, enums, {"use_external_reference": True})
    with pytest.raises(ValueError, match="actuator stage"):
        pymodel.NdoSmcModel(ctrl, enums, {"motor_tau_up": 0.02})
    # The exact rigid-body moments are the FMU's only (rigid_body is item 1, small_angle 0).
    with pytest.raises(ValueError, match="moment_model"):
        pymodel.NdoSmcModel(ctrl, enums, {"moment_model": 1})
    with pytest.raises(ValueError, match="shaper"):
        pymodel.NdoSmcModel(ctrl, enums, {"shaper_accel_max2": 0.0})
    with pytest.raises(ValueError, match="latency_margin"):
        pymodel.NdoSmcModel(ctrl, enums, {"latency_margin": -1.0})
    with pytest.raises(ValueError, match="mode"):
        pymodel.NdoSmcModel(ctrl, enums, {"mode": max(enums["mode"].values()) + 1})
    with pytest.raises(KeyError, match="missing"):
        pymodel.PlantModel({k: v for k, v in plant.items() if k != "max_step"})
    with pytest.raises(KeyError, match="does not cover"):
        pymodel.PlantModel({**plant, "new_feature": 1.0})
    with pytest.raises(KeyError, match="unknown parameter"):
        pymodel.PlantModel(plant, {"m_typo": 1.0})
    with pytest.raises(ValueError, match="order"):
        pymodel.simulate([0.0, 1e-3], [1e-3], port_metadata, order="async")


def test_numpy_port_covers_exactly_the_fmus_parameters(
    plant_info: FmuInfo, controller_info: FmuInfo
) -> None:
    # a parameter added to an FMU must be ported (or refused) before this passes again
    covered = {*pymodel.PLANT_PARAMETERS, *pymodel.PLANT_REAL_VEHICLE_PARAMETERS}
    assert covered == set(plant_info.names("parameter"))
    covered = {*pymodel.CONTROLLER_PARAMETERS, *pymodel.CONTROLLER_ACTUATOR_PARAMETERS}
    assert covered == set(controller_info.names("parameter"))
    for name, items in pymodel.ENUMERATION_ITEMS.items():
        refused = pymodel.REFUSED_ITEMS.get(name, ())
        assert tuple(metadata.enumeration_of(controller_info, name)) == items + refused, name


def test_ecos_native_master(plant_fmu: Path, controller_fmu: Path) -> None:
    # scripts/python-env.sh installs ecospy (extra 'ecos'); its absence is a failure.
    assert bench.ecos_available(), "ecospy is not installed: run scripts/python-env.sh"
    run = bench.run_ecos(plant_fmu, controller_fmu, STOP, 1e-3)
    assert run.loop_s > 0
    assert math.isfinite(run.setup_s)


@pytest.mark.parametrize("timing", ["predicted", "feedthrough"])
def test_numpy_port_identifies_the_plant_as_the_fmu_does(
    master: ClosedLoopMaster, port_metadata: dict[str, Any], timing: str
) -> None:
    # The identifier names a latency after a second of evidence, past the drift cases'
    # horizon: here twice the nominal inertia at 5 ms, long enough for the input gains of
    # roll, pitch and yaw to be identified (about 1/2) and used in the law. With feedthrough
    # the output takes the sample in on a read, in a view that must leave the identifier as
    # it was.
    starts = port_metadata["plant"]
    plant = BASE_PLANT | {n: 2.0 * float(starts[n]) for n in ("Ixx", "Iyy", "Izz")}
    step, stop = 5e-3, 1.6
    times, steps = _time_grid(0.0, stop, step, accumulate=False)
    runs = {}
    for identify in (True, False):
        controller = _enum_values(
            port_metadata, {"plant_identification": identify, "output_timing": timing}
        )
        runs[identify] = master.run(
            step=step,
            stop=stop,
            record=list(pymodel.SIM_COLUMNS),
            plant_params=plant,
            controller_params=controller,
            progress=False,
        )
        ported = pymodel.simulate(times, steps, port_metadata, plant, controller)
        fmus = runs[identify]
        drift = {
            c: float(np.max(np.abs(ported[:, i] - fmus[c]))) for i, c in enumerate(fmus.columns)
        }
        bad = {c: d for c, d in drift.items() if d >= PORT_TOLERANCE}
        assert not bad, (identify, bad)
    moved = max(float(np.max(np.abs(runs[True][c] - runs[False][c]))) for c in runs[True].columns)
    assert moved > 1e3 * PORT_TOLERANCE, moved
