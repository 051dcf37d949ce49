"""The controller under the envelope's sensor noise (issue 9's noisy pass, a subset for CI):
the rotor-level plant with thrust-to-weight 2.5 and 20/40 ms motors, sigma = 1e-3 rad
(angles), 3e-3 rad/s (rates), 1e-2 m (z), 3e-2 m/s (dz), the paper's scenario over 20 s,
defaults only. The whole pass (every grid point, three seeds) is `ndosmc envelope --noise`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim.envelope import CHANNEL_SIGMA, CHANNELS, _parameters, run_point
from ndosmc_sim.master import ClosedLoopMaster


def _point(mode: str, step: float, seed: int | None, dist: dict[str, Path]) -> dict[str, Any]:
    return {
        "mode": mode,
        "scenario": "paper",
        "order": "gauss-seidel",
        "step": step,
        "latency": 0,
        "mass_factor": 1.0,
        "inertia_factor": 1.0,
        "stop": 20.0,
        "plant_fmu": str(dist["plant"]),
        "controller_fmu": str(dist["controller"]),
        "controller_extra": {},
        "seed": seed,
    }


@pytest.mark.parametrize("step", [1e-3, 5e-3, 1e-2])
def test_noisy_flight_meets_the_noise_bars(dist_paths: dict[str, Path], step: float) -> None:
    ndosmc = run_point(_point("ndosmc", step, 1, dist_paths))
    pid = run_point(_point("pid", step, 1, dist_paths))
    assert ndosmc["status"] == "ok", ndosmc["error"]
    assert pid["status"] == "ok", pid["error"]
    # Rotors at a limit in under 1 % of the steps after the first second (before the noise
    # limit: 88-100 %).
    assert ndosmc["saturated_fraction_after_1s"] < 0.01
    # RMS error of the last 5 s within 3 sigma of each channel's position noise.
    for c in CHANNELS:
        assert ndosmc[f"{c}_rms_last_5s"] <= 3.0 * CHANNEL_SIGMA[c], c
    # Actuator activity at most twice the PID baseline's.
    assert ndosmc["command_activity"] <= 2.0 * pid["command_activity"]


def test_the_two_times_heavy_vehicle_keeps_its_height_under_noise(
    dist_paths: dict[str, Path],
) -> None:
    # Thrust to weight 1.25: the vehicle climbs to 2 m at the top of its thrust and holds it
    # under noise (seed 3, 1 ms: before the shaper braked a climb with its own limit, the
    # shaped set-point swung between -2.6 and 5.2 m and the height error of the last 5 s
    # reached 1.8 m).
    point = {**_point("ndosmc", 1e-3, 3, dist_paths), "mass_factor": 2.0}
    row = run_point(point)
    assert row["status"] == "ok", row["error"]
    assert row["z_steady_state_error"] < 0.1
    assert row["z_rms_last_5s"] <= 3.0 * CHANNEL_SIGMA["z"]
    assert row["commands_within_limits"]


def test_without_noise_the_noise_limit_changes_nothing(dist_paths: dict[str, Path]) -> None:
    # The deterministic paper flight (1 ms, the rotor-level plant, through the onset at 6 s)
    # with the limit on (default) and off: the estimate reads no noise, so nothing moves
    # beyond round-off (with a limit the first 18 estimates are the plain mean of d_meas,
    # which at rest is the filter's to the last bits: measured 8.9e-16 N in one sample).
    point = _point("ndosmc", 1e-3, None, dist_paths)
    plant, controller, _ = _parameters(point)
    runs = []
    for limit in (0.05, 0.0):
        with ClosedLoopMaster(dist_paths["plant"], dist_paths["controller"]) as master:
            runs.append(
                master.run(
                    step=1e-3,
                    stop=8.0,
                    plant_params=plant,
                    controller_params={**controller, "noise_rate_limit": limit},
                    progress=False,
                )
            )
    with_limit, without = runs
    for column in with_limit.columns:
        assert np.max(np.abs(with_limit[column] - without[column])) <= 1e-12, column
