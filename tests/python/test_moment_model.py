"""The actuator stage's exact rigid-body moments (``moment_model = rigid_body``) against eq.
6's ``l*U`` (``small_angle``), flown through the project's fmpy master on rigid-body plants
at the paper's pitch of up to 1 rad: our Quadrotor with its Newton-Euler body at rotor level
(the envelope's rotors) and the third-party ``NedQuadX``. Figures in docs/CONTROLLER.md.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim import metadata
from ndosmc_sim.envelope import CHANNELS, point_at, run_point
from ndosmc_sim.master import CoSimResult
from ndosmc_sim.ned_quad_x import (
    PWM_INPUTS,
    PWM_MAX,
    PWM_MIN,
    STAGE_CONTROLLER_PARAMETERS,
    fly_in_master,
)

MODELS = ("small_angle", "rigid_body")


def _envelope_point(
    plant_fmu: Path,
    controller_fmu: Path,
    model: str,
    step: float,
    latency: int,
    inertia: float,
    identify: bool = True,
) -> dict[str, Any]:
    """One envelope flight (the paper's scenario: its reference, eq. 37 from 6 s, eq. 38) on
    the Newton-Euler Quadrotor at rotor level, with the moment model ``model`` (and the
    controller's plant identification on or off)."""
    plant_info = metadata.plant_info(plant_fmu)
    ctrl_info = metadata.controller_info(controller_fmu)
    row = run_point(
        point_at(
            plant_fmu,
            controller_fmu,
            step=step,
            latency=latency,
            inertia_factor=inertia,
            controller_extra={
                "moment_model": metadata.enumeration_of(ctrl_info, "moment_model")[model],
                "plant_identification": identify,
            },
            plant_extra={
                "rigid_body": metadata.enumeration_of(plant_info, "rigid_body")["newton_euler"]
            },
        )
    )
    assert row["status"] == "ok", (model, row["error"])
    return row


def _steady(row: dict[str, Any]) -> dict[str, float]:
    return {c: float(row[f"{c}_steady_state_error"]) for c in CHANNELS}


def test_on_the_newton_euler_plant_the_exact_moments_keep_the_rotors_off_their_limits(
    plant_fmu: Path, controller_fmu: Path
) -> None:
    # 5 ms step and sample, 2 samples of latency, half the nominal inertia. The moment map
    # alone (plant identification off): l*U's coupling error at 1 rad of pitch drives the loop
    # into the rotor limits and the vehicle off its reference (measured: 41 % of the steps at
    # a limit, steady error 0.6 rad); the exact map flies it (0.1 %, 2.3e-3).
    rows = {
        m: _envelope_point(plant_fmu, controller_fmu, m, 5e-3, 2, 0.5, identify=False)
        for m in MODELS
    }
    small, exact = rows["small_angle"], rows["rigid_body"]
    print({m: (r["saturated_fraction"], _steady(r)) for m, r in rows.items()})
    assert small["saturated_fraction"] > 0.1
    assert exact["saturated_fraction"] < 0.01
    for c, error in _steady(exact).items():
        assert error <= _steady(small)[c], c
    assert max(_steady(exact).values()) < 5e-3
    assert exact["commands_within_limits"]
    # With the defaults the identified input gains absorb l*U's error too: both maps fly it
    # within Table 2's steady bar (measured 0.08 % at a limit, 7.2e-4 and 6.3e-4).
    for m in MODELS:
        row = _envelope_point(plant_fmu, controller_fmu, m, 5e-3, 2, 0.5)
        assert row["saturated_fraction"] < 0.01, m
        assert max(_steady(row).values()) < 1e-3, m


def test_at_the_nominal_point_both_moment_models_fly_and_the_exact_one_tracks_closer(
    plant_fmu: Path, controller_fmu: Path
) -> None:
    # 1 ms, no latency, nominal airframe: both fly; the rotors touch a limit after the
    # disturbance's onset for 24-25 steps either way (measured 0.13 % of the steps after the
    # first second; before the thrust floor the onset drove them all to zero: 0.58 % with l*U,
    # 0.40 % exact) and the attitude's steady error of the last 5 s is smaller with the exact
    # moments.
    rows = {m: _envelope_point(plant_fmu, controller_fmu, m, 1e-3, 0, 1.0) for m in MODELS}
    small, exact = rows["small_angle"], rows["rigid_body"]
    print({m: (r["saturated_fraction_after_1s"], _steady(r)) for m, r in rows.items()})
    for row in (small, exact):
        assert row["saturated_fraction_after_1s"] < 5e-3
    for c in ("phi", "theta", "psi"):
        assert _steady(exact)[c] < 0.9 * _steady(small)[c], c
    assert _steady(exact)["z"] <= _steady(small)["z"] * (1 + 1e-3)


def _fly_ned_quad_x(ned_quad_x_fmu: Path, controller_fmu: Path, model: str) -> CoSimResult:
    """NedQuadX (ME) along the paper's reference (z up 2 m, pitch sin 0.15t up to 1 rad) with
    the controller's own stages, the plant's 5 ms sample period as the step."""
    return fly_in_master(
        ned_quad_x_fmu,
        controller_fmu,
        stop=20.0,
        controller_params={**STAGE_CONTROLLER_PARAMETERS, "moment_model": model},
        record=["pos_d", "roll", "pitch", "yaw", *PWM_INPUTS, *(f"{c}_ref" for c in CHANNELS)],
    )


def test_ned_quad_x_tracks_the_papers_pitch_closer_with_the_exact_moments(
    ned_quad_x_fmu: Path, controller_fmu: Path
) -> None:
    # Its rotors have margin at 1 rad (thrust to weight 2.5, 0.03 kg m^2): neither map
    # saturates them; the exact one tracks the attitude 3-20x closer (RMS after 1 s).
    assert STAGE_CONTROLLER_PARAMETERS["moment_model"] == "rigid_body"
    runs = {m: _fly_ned_quad_x(ned_quad_x_fmu, controller_fmu, m) for m in MODELS}
    rms: dict[str, dict[str, float]] = {}
    saturated: dict[str, float] = {}
    for model, run in runs.items():
        assert np.max(np.abs(run["pitch"])) == pytest.approx(1.0, abs=0.01)
        pwm = np.column_stack([run[n] for n in PWM_INPUTS])
        assert np.all((pwm >= PWM_MIN) & (pwm <= PWM_MAX))
        saturated[model] = float(np.mean(np.any((pwm <= PWM_MIN) | (pwm >= PWM_MAX), axis=1)))
        # NED/FRD measurements against the z-up references in use.
        errors = {
            "phi": run["roll"] - run["phi_ref"],
            "theta": -run["pitch"] - run["theta_ref"],
            "psi": -run["yaw"] - run["psi_ref"],
            "z": -run["pos_d"] - run["z_ref"],
        }
        after = run.time >= 1.0
        rms[model] = {c: float(np.sqrt(np.mean(e[after] ** 2))) for c, e in errors.items()}
    print(saturated, rms)
    assert saturated["rigid_body"] <= saturated["small_angle"]
    for c in ("phi", "theta", "psi"):
        assert rms["rigid_body"][c] < rms["small_angle"][c] / 3, c
    assert rms["rigid_body"]["z"] <= rms["small_angle"]["z"] * (1 + 1e-3)
