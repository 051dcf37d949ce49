"""The controller FMU alone: validation and an open-loop run with a held measurement."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from ndosmc_sim.fmu import CONTROL_NAMES, MEASUREMENT_NAMES, FmuInfo
from ndosmc_sim.metadata import enumeration, mode_value
from ndosmc_sim.validate import check_fmutool, validate_fmpy


def test_interface_matches_contract(controller_info: FmuInfo) -> None:
    v = controller_info.variables
    for n in MEASUREMENT_NAMES:
        assert (v[n].causality, v[n].type) == ("input", "Real"), n
    outputs = [*CONTROL_NAMES, "d_hat1", "d_hat2", "d_hat3", "d_hat4"]
    outputs += ["phi_ref", "theta_ref", "psi_ref", "z_ref"]
    for n in outputs:
        assert (v[n].causality, v[n].type) == ("output", "Real"), n
    assert v["mode"].type == "Enumeration"
    assert v["mode"].declaredType.name == "Mode"
    assert v["switching"].declaredType.name == "SwitchingLaw"
    # NDOSMC by default
    assert controller_info.start("mode") == enumeration(controller_info, "Mode")["ndosmc"]
    for n in ("c1", "eta1", "h1", "k1", "switching"):
        assert v[n].causality == "parameter", n


def test_outputs_declare_direct_feedthrough(controller_info: FmuInfo) -> None:
    """U1..U4 depend on the measured state (MODEL.md: declared in ModelStructure)."""
    md = controller_info.md
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    for unknown in md.outputs:
        if unknown.variable.name in CONTROL_NAMES:
            deps = unknown.dependencies
            assert deps is None or {d.name for d in deps} & inputs, unknown.variable.name


def test_validate_fmu_reports_no_problem(controller_fmu: Path) -> None:
    report = validate_fmpy(controller_fmu)
    assert report.ok, report.summary()


def test_fmutool_check_passes(controller_fmu: Path) -> None:
    report = check_fmutool(controller_fmu)
    assert report.ok, report.summary()


@pytest.mark.parametrize("mode", ["traditional_smc", "gain_scheduled_smc", "ndosmc"])
def test_held_measurement_gives_finite_outputs(controller_fmu: Path, mode: str) -> None:
    held = {"phi": 0.05, "dphi": 0.0, "theta": -0.02, "dtheta": 0.1, "psi": 0.1, "dpsi": 0.0}
    held |= {"z": 1.9, "dz": 0.0}
    ext = [f"{ch}_ref_ext{sfx}" for ch in ("phi", "theta", "psi", "z") for sfx in ("", "_d", "_dd")]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in (*MEASUREMENT_NAMES, *ext)]
    table = np.zeros(2, dtype=dtype)
    table["time"] = [0.0, 10.0]
    for n, x in held.items():
        table[n] = x
    outputs = [*CONTROL_NAMES, "d_hat1", "d_hat2", "d_hat3", "d_hat4", "psi_ref", "z_ref"]
    res = simulate_fmu(
        str(controller_fmu),
        stop_time=10.0,
        step_size=1e-3,
        output_interval=1e-3,
        input=table,
        output=outputs,
        # the raw reference (the paper's) in use, not the shaped one
        start_values={"mode": mode_value(mode, controller_fmu), "reference_shaper": False},
        fmi_type="CoSimulation",
    )
    for n in outputs:
        assert np.all(np.isfinite(res[n])), n
    np.testing.assert_allclose(res["psi_ref"], 0.2 * np.sin(res["time"]), atol=1e-12)
    np.testing.assert_allclose(res["z_ref"], 2.0, atol=0)
