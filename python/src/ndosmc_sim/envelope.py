"""The real-vehicle envelope (``ndosmc envelope``): the paper's scenario and a 2 m take-off,
flown by each control mode over a grid of master orders, communication steps, sensor latency
and plant mass and inertia against the controller's nominal values, with the rotor-level plant
(thrust-to-weight 2.5, motor lag 20 ms up and 40 ms down) and the plant's sample and hold equal
to the step. The controller runs with its actuator stage (the plant's limits), wired by name.

A run is a Dask task (as the sweeps), a failed run a table row with its reason. The table has
one line per grid point and mode; the summary the worst case per mode over the grid (judged on
the plant's true state, not on the sensors).
"""

from __future__ import annotations

import csv
import dataclasses
import itertools
import json
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ndosmc_sim import metadata

#: The grid of the issue: master order, communication step (= plant sample period), extra
#: latency in samples, plant mass and inertia as multiples of the controller's nominal ones.
ORDERS = ("gauss-seidel", "jacobi")
STEPS = (1e-3, 2e-3, 5e-3, 1e-2)
LATENCIES = (0, 1, 2)
MASS_FACTORS = (0.5, 1.0, 2.0)
INERTIA_FACTORS = (0.5, 1.0, 3.0)
SCENARIOS = ("paper", "takeoff")
THRUST_TO_WEIGHT = 2.5
MOTOR_LAG = (0.02, 0.04)
CHANNELS = ("phi", "theta", "psi", "z")
TAKEOFF_HEIGHT = 2.0
#: The second pass's sensor noise (the plant's sigma per signal group) and seeds.
NOISE = {
    "noise_angles": 1e-3,
    "noise_rates": 3e-3,
    "noise_position": 1e-2,
    "noise_velocity": 3e-2,
}
NOISE_SEEDS = (1, 2, 3)
#: The sigma of each channel's position signal, for the noisy pass's RMS bar (3 sigma).
CHANNEL_SIGMA = {"phi": 1e-3, "theta": 1e-3, "psi": 1e-3, "z": 1e-2}


@dataclass(frozen=True)
class EnvelopeConfig:
    """What the envelope runs."""

    modes: tuple[str, ...] = ("ndosmc", "traditional_smc", "pid")
    orders: tuple[str, ...] = ORDERS
    steps: tuple[float, ...] = STEPS
    latencies: tuple[int, ...] = LATENCIES
    mass_factors: tuple[float, ...] = MASS_FACTORS
    inertia_factors: tuple[float, ...] = INERTIA_FACTORS
    scenarios: tuple[str, ...] = SCENARIOS
    stop: float = 20.0
    #: noise seeds of the second pass (empty: the deterministic envelope)
    noise_seeds: tuple[int, ...] = ()
    plant_fmu: str | None = None
    controller_fmu: str | None = None
    #: controller parameters set at every point (on top of the grid's)
    extra: Mapping[str, Any] = field(default_factory=dict)
    #: plant parameters set at every point (on top of the grid's), e.g. the Newton-Euler body
    plant_extra: Mapping[str, Any] = field(default_factory=dict)


def _points(config: EnvelopeConfig) -> list[dict[str, Any]]:
    grid = itertools.product(
        config.modes,
        config.scenarios,
        config.orders,
        config.steps,
        config.latencies,
        config.mass_factors,
        config.inertia_factors,
        config.noise_seeds or (None,),
    )
    return [
        {
            "mode": mode,
            "scenario": scenario,
            "order": order,
            "step": step,
            "latency": latency,
            "mass_factor": mass,
            "inertia_factor": inertia,
            "stop": config.stop,
            "plant_fmu": config.plant_fmu,
            "controller_fmu": config.controller_fmu,
            "controller_extra": dict(config.extra),
            "plant_extra": dict(config.plant_extra),
            "seed": seed,
        }
        for mode, scenario, order, step, latency, mass, inertia, seed in grid
    ]


def _parameters(point: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any], float]:
    """The plant's and the controller's start values of a grid point, and the rotors' largest
    thrust (N)."""
    plant_info = metadata.plant_info(point["plant_fmu"])
    ctrl_info = metadata.controller_info(point["controller_fmu"])
    p = metadata.parameter_starts(plant_info)
    thrust = metadata.enumeration_of(plant_info, "actuation")["thrust"]
    # The rotors' top speed for the thrust-to-weight ratio of the nominal airframe.
    w_max = math.sqrt(THRUST_TO_WEIGHT * float(p["m"]) * float(p["g"]) / 4 / p["thrust_factor"])
    plant = {
        "actuation": thrust,
        "rotor_speed_max": w_max,
        "motor_tau_up": MOTOR_LAG[0],
        "motor_tau_down": MOTOR_LAG[1],
        "sample_period": float(point["step"]),
        "sample_latency": int(point["latency"]),
        "m": float(p["m"]) * point["mass_factor"],
        **{n: float(p[n]) * point["inertia_factor"] for n in ("Ixx", "Iyy", "Izz")},
    }
    mode = metadata.enumeration_of(ctrl_info, "mode")[point["mode"]]
    controller: dict[str, Any] = {
        "mode": mode,
        "actuation": metadata.enumeration_of(ctrl_info, "actuation")["thrust"],
        "rotor_speed_max": w_max,
        # The rotors' data sheet, as the plant's: the same names on both FMUs.
        "motor_tau_up": MOTOR_LAG[0],
        "motor_tau_down": MOTOR_LAG[1],
    }
    if point["scenario"] == "takeoff":
        # A 2 m step set-point from the ground, attitude held level, no disturbance.
        plant.update({"dist_enabled": False})
        controller.update({"use_external_reference": True, "z_ref_ext": TAKEOFF_HEIGHT})
    if point.get("seed") is not None:
        plant.update({**NOISE, "noise_seed": int(point["seed"])})
    # Parameters the whole grid shares (e.g. a candidate tuning, another rigid-body model).
    controller.update(point.get("controller_extra") or {})
    plant.update(point.get("plant_extra") or {})
    return plant, controller, float(p["thrust_factor"]) * w_max * w_max


def point_at(
    plant_fmu: str | Path,
    controller_fmu: str | Path,
    *,
    mode: str = "ndosmc",
    scenario: str = "paper",
    order: str = "gauss-seidel",
    step: float = 1e-3,
    latency: int = 0,
    mass_factor: float = 1.0,
    inertia_factor: float = 1.0,
    stop: float = 20.0,
    seed: int | None = None,
    controller_extra: Mapping[str, Any] | None = None,
    plant_extra: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """One grid point as :func:`run_point` and :func:`fly` take it (the grid's keys)."""
    return {
        "mode": mode,
        "scenario": scenario,
        "order": order,
        "step": step,
        "latency": latency,
        "mass_factor": mass_factor,
        "inertia_factor": inertia_factor,
        "stop": stop,
        "plant_fmu": str(plant_fmu),
        "controller_fmu": str(controller_fmu),
        "controller_extra": dict(controller_extra or {}),
        "plant_extra": dict(plant_extra or {}),
        "seed": seed,
    }


def fly(point: Mapping[str, Any], record: Sequence[str]) -> Any:
    """The flight of one grid point through the project's master, recording ``record``: a
    :class:`ndosmc_sim.master.CoSimResult` (raises what the master raises)."""
    from ndosmc_sim.master import ClosedLoopMaster
    from ndosmc_sim.real_vehicle import ROTOR_COMMANDS

    plant, controller, _ = _parameters(point)
    with ClosedLoopMaster(point["plant_fmu"], point["controller_fmu"]) as master:
        return master.run(
            step=float(point["step"]),
            stop=float(point["stop"]),
            order=point["order"],
            plant_params=plant,
            controller_params=controller,
            control_outputs=list(ROTOR_COMMANDS),
            record=list(record),
            progress=False,
            on_log=lambda *_: None,
        )


def run_point(point: Mapping[str, Any]) -> dict[str, Any]:
    """One flight of the envelope (a Dask task): a table row, never raises."""
    from fmpy.fmi1 import FMICallException

    from ndosmc_sim.metrics import run_metrics
    from ndosmc_sim.real_vehicle import ROTOR_COMMANDS, _TrueSignals

    row: dict[str, Any] = {
        k: point[k]
        for k in ("mode", "scenario", "order", "step", "latency", "mass_factor", "inertia_factor")
    }
    if point.get("seed") is not None:
        row["seed"] = point["seed"]
    t0 = time.perf_counter()
    _, _, f_max = _parameters(point)
    record = [
        *(f"true_{c}" for c in CHANNELS),
        *(f"{c}_ref" for c in CHANNELS),
        *ROTOR_COMMANDS,
    ]
    try:
        res = fly(point, record)
        if point["scenario"] == "takeoff":
            z = res["true_z"]
            row["takeoff_final_error"] = float(abs(z[-1] - TAKEOFF_HEIGHT))
            row["takeoff_overshoot"] = float(max(0.0, z.max() - TAKEOFF_HEIGHT))
            within = abs(z - TAKEOFF_HEIGHT) <= 0.01
            # The first time from which z stays within 1 cm of the set-point.
            outside = np.flatnonzero(~within)
            first = 0 if outside.size == 0 else int(outside[-1]) + 1
            row["takeoff_time_within_1cm"] = float(res.time[first]) if first < len(z) else math.inf
        else:
            metrics = run_metrics(_TrueSignals(res))
            for ch, m in metrics.items():
                row[f"{ch}_steady_state_error"] = m.steady_state_error
                row[f"{ch}_recovery_time"] = m.recovery_time
                row[f"{ch}_overshoot"] = m.overshoot
        cmds = np.column_stack([res[n] for n in ROTOR_COMMANDS])
        at_limit = np.any((cmds <= 1e-9) | (cmds >= f_max * (1 - 1e-9)), axis=1)
        row["saturated_fraction"] = float(np.mean(at_limit))
        after_first_second = res.time >= res.time[0] + 1.0
        row["saturated_fraction_after_1s"] = float(np.mean(at_limit[after_first_second]))
        # Actuator activity: total variation of the rotor commands per second.
        span = float(res.time[-1] - res.time[0])
        row["command_activity"] = float(np.sum(np.abs(np.diff(cmds, axis=0))) / span)
        last = res.time >= res.time[-1] - 5.0
        for c in CHANNELS:
            error = (res[f"true_{c}"] - res[f"{c}_ref"])[last]
            row[f"{c}_rms_last_5s"] = float(np.sqrt(np.mean(error**2)))
        row["commands_within_limits"] = bool(
            np.all(cmds >= -1e-12) and np.all(cmds <= f_max * (1 + 1e-9))
        )
        row["status"] = "ok"
        row["error"] = ""
    except FMICallException as exc:
        row["status"] = "failed"
        row["error"] = str(exc)
    row["wall_s"] = time.perf_counter() - t0
    return row


@dataclass
class EnvelopeResult:
    """The table and the run's wall time."""

    config: EnvelopeConfig
    rows: list[dict[str, Any]]
    wall_s: float
    workers: int


def run_envelope(
    config: EnvelopeConfig, *, n_workers: int | None = None, scheduler: str | None = None
) -> EnvelopeResult:
    """Every grid point of ``config`` on Dask (an embedded LocalCluster by default)."""
    from dask.distributed import as_completed

    from ndosmc_sim.sweep import _make_client

    points = _points(config)
    client, close, _ = _make_client(scheduler, n_workers)
    try:
        workers = len(client.scheduler_info().get("workers", {}))
        t0 = time.perf_counter()
        futures = client.map(run_point, points, pure=False)
        rows = [f.result() for f in as_completed(futures)]
        wall = time.perf_counter() - t0
    finally:
        close()
    key = ("mode", "scenario", "order", "step", "latency", "mass_factor", "inertia_factor")
    rows.sort(key=lambda r: tuple(str(r[k]) for k in key))
    return EnvelopeResult(config, rows, wall, workers)


def worst_case(rows: Sequence[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per mode: how many points flew, and the worst of each figure over those that did."""
    out: dict[str, dict[str, Any]] = {}
    for mode in sorted({r["mode"] for r in rows}):
        mine = [r for r in rows if r["mode"] == mode]
        ok = [r for r in mine if r["status"] == "ok"]
        worst: dict[str, Any] = {"points": len(mine), "completed": len(ok)}
        for name in {k for r in ok for k in r if k.endswith(("_error", "_time", "_fraction"))}:
            values = [float(r[name]) for r in ok if name in r]
            worst[name] = max(values) if values else None
        out[mode] = worst
    return out


#: Issue 9's bars per scenario: (steady-state, recovery, peak) for steps up to 5 ms, steady
#: state at 10 ms; take-off within 1 cm by 3 s with no overshoot above 5 cm. A point is
#: stable when it completed with every steady error below STABLE_LIMIT (rad or m).
TABLE2 = (1e-3, 0.3, 0.1)
STEADY_AT_10MS = 5e-3
TAKEOFF_WITHIN = (0.01, 3.0, 0.05)
STABLE_LIMIT = 0.5


def _figure(row: Mapping[str, Any], name: str) -> float:
    try:
        return float(row[name])
    except (KeyError, TypeError, ValueError):
        return math.nan


def _steady(row: Mapping[str, Any]) -> float:
    return max(_figure(row, f"{c}_steady_state_error") for c in CHANNELS)


def point_verdicts(row: Mapping[str, Any]) -> dict[str, bool]:
    """Which of issue 9's deterministic bars one row meets (NaN figures fail)."""
    ok = row["status"] == "ok"
    v: dict[str, bool] = {}
    if row["scenario"] == "paper":
        steady = _steady(row)
        v["stable"] = ok and steady < STABLE_LIMIT
        if float(row["step"]) <= 5e-3:
            v["table2"] = ok and all(
                _figure(row, f"{c}_steady_state_error") <= TABLE2[0]
                and _figure(row, f"{c}_recovery_time") <= TABLE2[1]
                and _figure(row, f"{c}_overshoot") <= TABLE2[2]
                for c in CHANNELS
            )
        else:
            v["table2"] = ok and steady <= STEADY_AT_10MS
    else:
        final = _figure(row, "takeoff_final_error")
        v["stable"] = ok and final < STABLE_LIMIT
        v["takeoff"] = (
            ok
            and _figure(row, "takeoff_time_within_1cm") <= TAKEOFF_WITHIN[1]
            and _figure(row, "takeoff_overshoot") <= TAKEOFF_WITHIN[2]
        )
    v["within_limits"] = ok and bool(row.get("commands_within_limits", False))
    if row.get("seed") not in (None, ""):
        # The noisy pass's bars: stable, RMS of the last 5 s within 3 sigma per channel,
        # rotors saturated in under 1 % of the steps after the first second.
        noisy = {f"noisy_{k}": met for k, met in v.items() if k in ("stable", "within_limits")}
        noisy["noisy_rms_3_sigma"] = ok and all(
            _figure(row, f"{c}_rms_last_5s") <= 3.0 * CHANNEL_SIGMA[c] for c in CHANNELS
        )
        noisy["noisy_saturation_below_1pct"] = ok and (
            _figure(row, "saturated_fraction_after_1s") < 0.01
        )
        return noisy
    return v


def activity_ratios(rows: Sequence[Mapping[str, Any]], mode: str) -> list[float]:
    """Per noisy point flown by ``mode`` and by the PID baseline: ``mode``'s actuator
    activity over the PID's (issue 9's bar: at most 2)."""
    key = ("scenario", "order", "step", "latency", "mass_factor", "inertia_factor", "seed")
    pid = {tuple(str(r.get(k)) for k in key): r for r in rows if r["mode"] == "pid"}
    out = []
    for r in rows:
        if r["mode"] != mode or r.get("seed") in (None, ""):
            continue
        other = pid.get(tuple(str(r.get(k)) for k in key))
        if other is not None:
            out.append(_figure(r, "command_activity") / _figure(other, "command_activity"))
    return out


def criteria(rows: Sequence[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per mode and bar: points met, points judged, and the points that miss it."""
    out: dict[str, dict[str, Any]] = {}
    for mode in sorted({r["mode"] for r in rows}):
        bars: dict[str, Any] = {}
        for r in (r for r in rows if r["mode"] == mode):
            for bar, met in point_verdicts(r).items():
                b = bars.setdefault(bar, {"met": 0, "points": 0, "missed": []})
                b["points"] += 1
                b["met"] += int(met)
                if not met:
                    b["missed"].append(
                        {
                            k: r[k]
                            for k in (
                                "scenario",
                                "order",
                                "step",
                                "latency",
                                "mass_factor",
                                "inertia_factor",
                            )
                        }
                    )
        steady = [
            _steady(r)
            for r in rows
            if r["mode"] == mode and r["scenario"] == "paper" and r.get("seed") in (None, "")
        ]
        bars["worst_paper_steady_state"] = max(steady) if steady else None
        ratios = activity_ratios(rows, mode)
        if ratios and mode != "pid":
            bars["worst_activity_over_pid"] = max(ratios)
        out[mode] = bars
    return out


def _missed_summary(missed: Sequence[Mapping[str, Any]]) -> str:
    """The missed points grouped by step, latency, mass and inertia (orders merged)."""
    groups: dict[tuple[Any, ...], set[str]] = {}
    for m in missed:
        key = (m["scenario"], m["step"], m["latency"], m["mass_factor"], m["inertia_factor"])
        groups.setdefault(key, set()).add(str(m["order"]))
    parts = [
        f"{sc} {float(st) * 1e3:g} ms lat {la} m x{ma} I x{ia} ({'/'.join(sorted(o))})"
        for (sc, st, la, ma, ia), o in sorted(groups.items(), key=lambda kv: str(kv[0]))
    ]
    return "; ".join(parts) if parts else "none"


def write_outputs(result: EnvelopeResult, out_dir: str | Path) -> list[Path]:
    """``envelope.csv`` (one line per point and mode), ``envelope.md`` and ``summary.json``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    columns = sorted({k for r in result.rows for k in r}, key=lambda k: (k not in _KEY, k))
    table = out / "envelope.csv"
    with table.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(result.rows)
    summary = {
        "config": {
            k: v
            for k, v in dataclasses.asdict(result.config).items()
            if k not in ("extra", "plant_extra")
        },
        "wall_s": result.wall_s,
        "workers": result.workers,
        "worst_case": worst_case(result.rows),
        "criteria": criteria(result.rows),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str), "utf-8")
    lines = [
        "# Real-vehicle envelope",
        "",
        f"{len(result.rows)} flights on {result.workers} Dask workers in {result.wall_s:.1f} s.",
        "",
        "| mode | points | completed | worst figures (over the completed points) |",
        "| --- | --- | --- | --- |",
    ]
    for mode, w in summary["worst_case"].items():
        figures = ", ".join(
            f"{k} {v:.3g}"
            for k, v in sorted(w.items())
            if k not in ("points", "completed") and v is not None
        )
        lines.append(f"| {mode} | {w['points']} | {w['completed']} | {figures} |")
    lines += [
        "",
        "## Issue 9's bars (deterministic envelope)",
        "",
        "| mode | bar | met | missed at |",
        "| --- | --- | --- | --- |",
    ]
    for mode, bars in summary["criteria"].items():
        for bar, b in bars.items():
            if not isinstance(b, dict):
                continue
            lines.append(
                f"| {mode} | {bar} | {b['met']} / {b['points']} | {_missed_summary(b['missed'])} |"
            )
    worst = {
        m: b["worst_paper_steady_state"]
        for m, b in summary["criteria"].items()
        if b["worst_paper_steady_state"] is not None
    }
    for m, b in summary["criteria"].items():
        if "worst_activity_over_pid" in b:
            lines.append(
                f"\nWorst actuator activity of {m} over the PID baseline's (noisy pass): "
                f"{b['worst_activity_over_pid']:.3g}"
            )
    lines += [
        "",
        "Worst steady-state error of the paper scenario per mode: "
        + ", ".join(f"{m} {v:.3g}" for m, v in worst.items() if v is not None),
    ]
    failed = [r for r in result.rows if r["status"] != "ok"]
    if failed:
        lines += ["", "Points that did not complete:", ""]
        lines += [
            f"- {r['mode']}, {r['scenario']}, {r['order']}, step {r['step']}, "
            f"latency {r['latency']}, mass x{r['mass_factor']}, "
            f"inertia x{r['inertia_factor']}: {r['error']}"
            for r in failed
        ]
    md = out / "envelope.md"
    md.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [table, md, out / "summary.json"]


_KEY = ("mode", "scenario", "order", "step", "latency", "mass_factor", "inertia_factor", "status")
