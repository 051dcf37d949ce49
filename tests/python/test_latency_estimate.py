"""The controller's `latency_estimate` output on the envelope's rotor-level plant: the
plant's own sample and hold with 0-2 samples of extra latency, which the controller is not
told (defaults only). The identifier correlates the measured accelerations' changes with the
applied commands' changes shifted by each candidate latency (docs/CONTROLLER.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim.envelope import _parameters
from ndosmc_sim.master import ClosedLoopMaster
from ndosmc_sim.real_vehicle import ROTOR_COMMANDS


def _estimates(
    dist: dict[str, Path], step: float, latency: int, inertia: float, seed: int | None
) -> tuple[np.ndarray, np.ndarray]:
    point: dict[str, Any] = {
        "mode": "ndosmc",
        "scenario": "paper",
        "order": "gauss-seidel",
        "step": step,
        "latency": latency,
        "mass_factor": 1.0,
        "inertia_factor": inertia,
        "stop": 20.0,
        "plant_fmu": str(dist["plant"]),
        "controller_fmu": str(dist["controller"]),
        "controller_extra": {},
        "seed": seed,
    }
    plant, controller, _ = _parameters(point)
    with ClosedLoopMaster(dist["plant"], dist["controller"]) as master:
        res = master.run(
            step=step,
            stop=8.0,
            order="gauss-seidel",
            plant_params=plant,
            controller_params=controller,
            control_outputs=list(ROTOR_COMMANDS),
            record=["latency_estimate"],
            progress=False,
            on_log=lambda *_: None,
        )
    return res.time, res["latency_estimate"]


@pytest.mark.parametrize(
    ("step", "latency", "inertia", "seed"),
    [(5e-3, 2, 1.0, None), (2e-3, 1, 3.0, None), (1e-2, 0, 3.0, None), (5e-3, 1, 1.0, 1)],
)
def test_the_plants_latency_is_identified(
    dist_paths: dict[str, Path], step: float, latency: int, inertia: float, seed: int | None
) -> None:
    # 3x the nominal inertia scales the plant's response: the correlation does not mind
    # (a comparison of residuals named wrong latencies there).
    t, estimate = _estimates(dist_paths, step, latency, inertia, seed)
    truth = latency * step
    # Never a wrong latency: the configured delay (0) until the evidence is clear, then the
    # plant's, and that from the onset of the disturbance at 6 s at the latest.
    assert np.all((np.abs(estimate - truth) < 1e-9) | (np.abs(estimate) < 1e-12))
    assert np.all(np.abs(estimate[t >= 6.5] - truth) < 1e-9)


@pytest.mark.parametrize("identify", [True, False])
def test_the_identified_plant_meets_the_steady_bar_at_5_ms(
    dist_paths: dict[str, Path], identify: bool
) -> None:
    # 5 ms, 2 samples of latency, 3x the nominal inertia: the envelope's hardest 5 ms corner
    # for the attitude. With the latency and the input gains identified (the defaults) every
    # channel meets Table 2's steady bar; told not to use them, the same controller misses it.
    step = 5e-3
    point: dict[str, Any] = {
        "mode": "ndosmc",
        "scenario": "paper",
        "order": "gauss-seidel",
        "step": step,
        "latency": 2,
        "mass_factor": 1.0,
        "inertia_factor": 3.0,
        "stop": 20.0,
        "plant_fmu": str(dist_paths["plant"]),
        "controller_fmu": str(dist_paths["controller"]),
        "controller_extra": {"plant_identification": identify},
        "seed": None,
    }
    plant, controller, _ = _parameters(point)
    channels = ("phi", "theta", "psi", "z")
    gains = [f"input_gain_estimate{i}" for i in (1, 2, 3)]
    with ClosedLoopMaster(dist_paths["plant"], dist_paths["controller"]) as master:
        res = master.run(
            step=step,
            stop=20.0,
            order="gauss-seidel",
            plant_params=plant,
            controller_params=controller,
            control_outputs=list(ROTOR_COMMANDS),
            record=[*(f"true_{c}" for c in channels), *(f"{c}_ref" for c in channels), *gains],
            progress=False,
            on_log=lambda *_: None,
        )
    last = res.time >= res.time[-1] - 5.0
    steady = max(float(np.max(np.abs(res[f"true_{c}"] - res[f"{c}_ref"])[last])) for c in channels)
    # The estimate is a reading either way: the nominal inertia over the plant's, 1/3 (the
    # paper's inertia varies by a few per cent, eq. 38).
    later = res.time >= 6.5
    for g in gains:
        assert np.all(np.abs(res[g][later] - 1.0 / 3.0) < 0.05 / 3.0), g
    if identify:
        assert steady <= 1e-3, steady
    else:
        assert steady > 1e-3, steady
