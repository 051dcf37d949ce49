"""The 2x-heavy vehicle of the envelope (thrust to weight 1.25 on the rotor-level plant with
20/40 ms motors), deterministic, defaults only: the tilt governor keeps a fifth of the rotors'
thrust for control and plans for the recent peak of the mass estimate; the climb is planned
for what the mass estimate may still miss, and the height's reference waits for the vehicle."""

from __future__ import annotations

from pathlib import Path

import pytest

from ndosmc_sim.envelope import CHANNELS, TABLE2, TAKEOFF_WITHIN, point_at, run_point


def _fly_heavy(dist_paths: dict[str, Path], **point: object) -> dict[str, object]:
    """One flight of the 2x-heavy vehicle, checked to complete within the rotors' limits."""
    row = run_point(
        point_at(dist_paths["plant"], dist_paths["controller"], mass_factor=2.0, **point)
    )
    assert row["status"] == "ok", row["error"]
    assert row["commands_within_limits"]
    return row


def test_the_two_times_heavy_vehicle_meets_the_peak_and_steady_bars(
    dist_paths: dict[str, Path],
) -> None:
    # 5 ms, one sample of latency: with a tenth of the thrust kept for control the vehicle flew
    # the paper's pitch at 27 degrees, its rotors sat at the top for 1.6 s after the onset and
    # the height's error peaked at 0.37 m; the governor that followed the mass estimate's wave
    # doubled the steady error.
    row = _fly_heavy(dist_paths, step=5e-3, latency=1)
    steady, _, peak = TABLE2
    for c in CHANNELS:
        assert row[f"{c}_overshoot"] <= peak, c
        assert row[f"{c}_steady_state_error"] <= steady, c


@pytest.mark.parametrize("step", [1e-3, 5e-3])
def test_the_two_times_heavy_vehicle_takes_off_within_the_bar(
    dist_paths: dict[str, Path], step: float
) -> None:
    # The 2 m step set-point, two samples of latency. With the climb limited to half the
    # margin of 0.9 of the thrust the vehicle took 4.15 s (1 ms) and 3.71 s (5 ms) to come
    # within 1 cm. (At 10 ms it takes 3.5 s: not a bar this controller meets, see
    # docs/CONTROLLER.md, "Braking within the rotors' authority, the planned climb, the
    # waiting reference".)
    row = _fly_heavy(dist_paths, scenario="takeoff", step=step, latency=2)
    _, within, overshoot = TAKEOFF_WITHIN
    assert row["takeoff_time_within_1cm"] <= within
    assert row["takeoff_overshoot"] <= overshoot
