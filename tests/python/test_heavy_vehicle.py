"""The 2x-heavy vehicle of the envelope (thrust to weight 1.25 on the rotor-level plant with
20/40 ms motors), deterministic, defaults only: the tilt governor keeps a fifth of the rotors'
thrust for control and plans for the recent peak of the mass estimate."""

from __future__ import annotations

from pathlib import Path

from ndosmc_sim.envelope import CHANNELS, TABLE2, point_at, run_point


def test_the_two_times_heavy_vehicle_meets_the_peak_and_steady_bars(
    dist_paths: dict[str, Path],
) -> None:
    # 5 ms, one sample of latency: with a tenth of the thrust kept for control the vehicle flew
    # the paper's pitch at 27 degrees, its rotors sat at the top for 1.6 s after the onset and
    # the height's error peaked at 0.37 m; the governor that followed the mass estimate's wave
    # doubled the steady error.
    point = point_at(
        dist_paths["plant"],
        dist_paths["controller"],
        step=5e-3,
        latency=1,
        mass_factor=2.0,
    )
    row = run_point(point)
    assert row["status"] == "ok", row["error"]
    assert row["commands_within_limits"]
    steady, _, peak = TABLE2
    for c in CHANNELS:
        assert row[f"{c}_overshoot"] <= peak, c
        assert row[f"{c}_steady_state_error"] <= steady, c
