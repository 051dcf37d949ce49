"""The bench machinery on a very short horizon (no timing assertions), and the NumPy port.

(c) the plain Python/NumPy closed loop and (d) its PythonFMU packages must reproduce the Rust
FMUs driven by the fmpy master (a); in practice they agree bit for bit.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim import bench, pymodel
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
    # libcosim is a Jacobi master: same model, the controller one sample late
    assert 0 < report.agreement["b_vs_a_jacobi"] < 0.05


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


@pytest.mark.parametrize(
    ("name", "controller"),
    [
        ("default NDOSMC", {}),
        ("paper gains, sgn", preset("paper", 2)),
        ("traditional SMC", {"mode": 0}),
        ("gain-scheduled SMC, sgn", {"mode": 1, "switching": 0}),
    ],
)
def test_numpy_port_reproduces_the_fmus(
    master: ClosedLoopMaster, name: str, controller: dict[str, Any]
) -> None:
    plant = {"phi0": 0.03, "psi0": -0.05, "dist_onset": 0.1, "alpha2": 9.0}
    times, steps = _time_grid(0.0, 0.3, 1e-3, accumulate=False)
    ported = pymodel.simulate(times, steps, plant, controller)
    fmus = master.run(
        stop=0.3,
        record=list(pymodel.SIM_COLUMNS),
        plant_params=plant,
        controller_params=controller,
        progress=False,
    )
    worst = max(
        float(np.max(np.abs(ported[:, i] - fmus[c]))) for i, c in enumerate(pymodel.SIM_COLUMNS)
    )
    psi = float(np.max(np.abs(ported[:, 4] - fmus["psi"])))
    assert psi < 1e-9, name
    assert worst < 1e-6, name


def test_ecos_native_master(plant_fmu: Path, controller_fmu: Path) -> None:
    # scripts/python-env.sh installs ecospy (extra 'ecos'); its absence is a failure.
    assert bench.ecos_available(), "ecospy is not installed: run scripts/python-env.sh"
    run = bench.run_ecos(plant_fmu, controller_fmu, STOP, 1e-3)
    assert run.loop_s > 0
    assert math.isfinite(run.setup_s)
