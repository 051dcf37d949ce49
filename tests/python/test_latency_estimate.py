"""The controller's plant identification on the envelope's rotor-level plant: the plant's own
sample and hold with 0-2 samples of extra latency and another inertia, which the controller
is not told (defaults only). The identifier correlates the measured accelerations' changes
with the applied commands' changes shifted by each candidate latency, and regresses them at
the named one for the input gains (docs/CONTROLLER.md, "Plant identification and estimate
lead")."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ndosmc_sim.envelope import fly, point_at
from ndosmc_sim.master import CoSimResult
from ndosmc_sim.metrics import recovery_time

CHANNELS = ("phi", "theta", "psi", "z")
GAINS = [f"input_gain_estimate{i}" for i in (1, 2, 3)]


def _fly(
    dist: dict[str, Path],
    step: float,
    latency: int,
    inertia: float,
    *,
    mass: float = 1.0,
    seed: int | None = None,
    stop: float = 8.0,
    extra: dict[str, Any] | None = None,
    record: list[str],
) -> CoSimResult:
    """The paper's scenario at an envelope point (Gauss-Seidel)."""
    point = point_at(
        dist["plant"],
        dist["controller"],
        step=step,
        latency=latency,
        mass_factor=mass,
        inertia_factor=inertia,
        stop=stop,
        seed=seed,
        controller_extra=extra,
    )
    return fly(point, record)


@pytest.mark.parametrize(
    ("step", "latency", "inertia", "seed"),
    [(5e-3, 2, 1.0, None), (2e-3, 1, 3.0, None), (1e-2, 0, 3.0, None), (5e-3, 1, 1.0, 1)],
)
def test_the_plants_latency_is_identified(
    dist_paths: dict[str, Path], step: float, latency: int, inertia: float, seed: int | None
) -> None:
    # 3x the nominal inertia scales the plant's response: the correlation does not mind
    # (a comparison of residuals named wrong latencies there).
    res = _fly(dist_paths, step, latency, inertia, seed=seed, record=["latency_estimate"])
    t, estimate = res.time, res["latency_estimate"]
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
    record = [*(f"true_{c}" for c in CHANNELS), *(f"{c}_ref" for c in CHANNELS), *GAINS]
    extra = {"plant_identification": identify}
    res = _fly(dist_paths, 5e-3, 2, 3.0, stop=20.0, extra=extra, record=record)
    last = res.time >= res.time[-1] - 5.0
    steady = max(float(np.max(np.abs(res[f"true_{c}"] - res[f"{c}_ref"])[last])) for c in CHANNELS)
    # The estimate is a reading either way: the nominal inertia over the plant's, 1/3 (the
    # paper's inertia varies by a few per cent, eq. 38).
    later = res.time >= 6.5
    for g in GAINS:
        assert np.all(np.abs(res[g][later] - 1.0 / 3.0) < 0.05 / 3.0), g
    if identify:
        assert steady <= 1e-3, steady
    else:
        assert steady > 1e-3, steady


@pytest.mark.parametrize(("step", "latency", "mass"), [(1e-3, 0, 1.0), (5e-3, 2, 0.5)])
def test_the_identified_loop_recovers_the_attitude_within_table_2(
    dist_paths: dict[str, Path], step: float, latency: int, mass: float
) -> None:
    # Once the latency is named, roll, pitch and yaw run at the identified plant's bandwidth
    # with the surface slope at half of it: after the paper's onset at 6 s each is back
    # within 1e-3 in Table 2's 0.3 s, at the nominal 1 ms point and at 5 ms with 2 samples of
    # latency and half the mass. With the identification off (the default rule, and neither
    # the identified latency nor gains) the same flights take more than twice as long.
    record = [
        *(f"true_{c}" for c in CHANNELS),
        *(f"{c}_ref" for c in CHANNELS),
        "latency_estimate",
    ]
    worst = {}
    for identify in (True, False):
        extra = {"plant_identification": identify}
        res = _fly(dist_paths, step, latency, 1.0, mass=mass, extra=extra, record=record)
        if identify:
            # the loop moved: the latency was named before the onset
            named = res["latency_estimate"][res.time >= 6.0]
            assert np.all(np.abs(named - latency * step) < 1e-9)
        recovery = []
        for c in CHANNELS[:3]:
            e = res[f"true_{c}"] - res[f"{c}_ref"]
            time, recovered = recovery_time(res.time, e, 6.0, 1e-3)
            assert recovered, (identify, c)
            recovery.append(time)
        worst[identify] = max(recovery)
    assert worst[True] <= 0.3, worst
    assert worst[False] > 2.0 * worst[True], worst
