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
