"""The documented real-vehicle example: the controller as it is today flies the plant FMU in a
real vehicle's configuration, rotor-level thrust commands, NED/FRD axes, a 5 ms sample and
hold of every measurement and sensor noise, through a small adapter written here: a mixer
from the controller's ``U1..U4`` to the four rotor commands (clamped to the rotors' thrust
range), and the map of the NED measurement back to the paper's z-up axes. (The next issue
puts both inside the controller FMU; this module then loses its adapter.)

It runs the paper's scenario once ideal (generalised inputs, z up, continuous sensors) and
once as the real vehicle, and writes the tracking figures, the rotor commands and a small
metrics table into the output folder, next to the paper's figures.
"""

from __future__ import annotations

import dataclasses
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy.fmi1 import FMICallException

from ndosmc_sim import metadata
from ndosmc_sim.master import ClosedLoopMaster, CoSimResult
from ndosmc_sim.metrics import run_metrics
from ndosmc_sim.presets import preset

#: The real-vehicle configuration of the plant FMU (its parameter names and item names).
REAL_VEHICLE: dict[str, Any] = {
    "actuation": "thrust",
    "frame": "ned",
    "sample_period": 5e-3,
    "noise_angles": 1e-3,
    "noise_rates": 3e-3,
    "noise_position": 1e-2,
    "noise_velocity": 3e-2,
}

#: The measurement the controller reads, in the plant's output order.
MEASURED = ("phi", "dphi", "theta", "dtheta", "psi", "dpsi", "z", "dz")
#: NED/FRD to the paper's z-up axes: the 180 degree rotation about x flips pitch, yaw and z.
NED_TO_Z_UP = np.array([1.0, 1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0])


@dataclass(frozen=True)
class PlusMixer:
    """The inverse of the plant's ``+`` mixer (rotor i on arm i: front, left, back, right;
    spins counterclockwise, clockwise, ... as the plant's default ``rotor_spin``):
    ``U1 = f2 - f4``, ``U2 = f3 - f1``, ``U3 = -(d/b)/l * (f1 - f2 + f3 - f4)``, ``U4 = sum f``,
    solved for the four thrusts and clamped to ``[0, b*w_max^2]``."""

    arm_length: float
    thrust_factor: float
    drag_factor: float
    max_thrust: float

    @classmethod
    def of_plant(cls, plant_fmu: str | Path | None = None) -> PlusMixer:
        """The mixer of the plant FMU's declared geometry and rotor coefficients."""
        p = metadata.parameter_starts(metadata.plant_info(plant_fmu))
        b = float(p["thrust_factor"])
        return cls(
            arm_length=float(p["l"]),
            thrust_factor=b,
            drag_factor=float(p["drag_factor"]),
            max_thrust=b * float(p["rotor_speed_max"]) ** 2,
        )

    def thrusts(self, u: np.ndarray) -> np.ndarray:
        """Rotor thrusts (N) for generalised inputs ``U1..U4`` (N), clamped."""
        k = self.drag_factor / self.thrust_factor
        s, a, b = u[3], u[0], u[1]
        c = -u[2] * self.arm_length / k
        f1 = ((s + c) / 2 - b) / 2
        f3 = ((s + c) / 2 + b) / 2
        f2 = ((s - c) / 2 + a) / 2
        f4 = ((s - c) / 2 - a) / 2
        return np.clip(np.array([f1, f2, f3, f4]), 0.0, self.max_thrust)


class _TrueSignals:
    """A result whose channels ``phi, theta, psi, z`` are the plant's true (z-up, unsampled,
    noise-free) state: the metrics judge the flight, not the sensors."""

    def __init__(self, result: CoSimResult) -> None:
        self._result = result
        self.time = result.time
        self.meta = result.meta

    def __getitem__(self, name: str) -> np.ndarray:
        if name in ("phi", "theta", "psi", "z"):
            return self._result[f"true_{name}"]
        return self._result[name]

    def __contains__(self, name: object) -> bool:
        return name in self._result


@dataclass
class RealVehicleReport:
    """What the example wrote and measured."""

    files: list[Path]
    metrics: dict[str, dict[str, Any]]
    saturated: dict[str, float]
    completed: dict[str, bool]
    ended_early: dict[str, str]


#: The controller's rotor commands, wired by name to the plant's (its actuator stage).
ROTOR_COMMANDS = tuple(f"rotor_cmd{i}" for i in range(1, 5))


def _run(
    master: ClosedLoopMaster,
    stop: float,
    step: float,
    plant_params: Mapping[str, Any],
    controller_params: Mapping[str, Any],
    mixer: PlusMixer | str | None,
) -> tuple[CoSimResult | None, str | None]:
    """One flight; if it ends early (the controller refuses an implausible measurement, the
    plant diverges), the error and the flight up to just before it. ``mixer``: the example's
    adapter, ``"controller"`` for the controller's own actuator and measurement stages (no
    adapter: NED measurements and rotor commands wired by name), or None (ideal)."""
    kwargs: dict[str, Any] = {}
    if isinstance(mixer, PlusMixer):
        kwargs["measurement_transform"] = lambda _t, x: x * NED_TO_Z_UP
    if isinstance(mixer, PlusMixer):
        kwargs["control_transform"] = (list(ROTOR_COMMANDS), lambda _t, u: mixer.thrusts(u))
    elif mixer == "controller":
        kwargs["control_outputs"] = list(ROTOR_COMMANDS)
    record = [
        *MEASURED,
        *(f"true_{n}" for n in ("phi", "theta", "psi", "z")),
        *(f"rotor_speed{i}" for i in range(1, 5)),
        *(f"U{i}" for i in range(1, 5)),
    ]

    def fly(until: float) -> CoSimResult:
        return master.run(
            step=step,
            stop=until,
            plant_params=dict(plant_params),
            controller_params=dict(controller_params),
            record=record,
            progress=False,
            on_log=lambda *_: None,
            **kwargs,
        )

    try:
        return fly(stop), None
    except FMICallException as error:
        message = str(error)
        # The master names the time of the failed call: fly again up to a step before it.
        found = re.search(r"at t = ([0-9.eE+-]+) s", message)
        if found is None:
            return None, message
        until = max(step, float(found.group(1)) - step)
        until = step * np.floor(until / step + 1e-9)
        return fly(until), message


def run_real_vehicle(
    out_dir: str | Path = "out",
    *,
    stop: float = 20.0,
    step: float = 1e-3,
    plant_fmu: str | Path | None = None,
    controller_fmu: str | Path | None = None,
) -> RealVehicleReport:
    """Fly the paper's scenario with the ideal plant and as the real vehicle (the controller's
    default tuning and the paper's gains); write the figure and ``real_vehicle.json`` to
    ``out_dir/real_vehicle``."""
    out = Path(out_dir) / "real_vehicle"
    out.mkdir(parents=True, exist_ok=True)
    info = metadata.plant_info(plant_fmu)
    real = {
        name: metadata.enumeration_of(info, name)[value] if isinstance(value, str) else value
        for name, value in REAL_VEHICLE.items()
    }
    mixer = PlusMixer.of_plant(plant_fmu)
    flights = {
        "ideal plant, default tuning": ({}, {}, None),
        "real vehicle, default tuning": (real, {}, mixer),
        "real vehicle, paper's gains": (real, dict(preset("paper")), mixer),
        "real vehicle, default tuning, the controller's own stages": (
            real,
            {
                "actuation": metadata.enumeration_of(info, "actuation")["thrust"],
                "frame": metadata.enumeration_of(info, "frame")["ned"],
            },
            "controller",
        ),
        "real vehicle, paper's gains, the controller's own stages": (
            real,
            {
                **preset("paper"),
                "actuation": metadata.enumeration_of(info, "actuation")["thrust"],
                "frame": metadata.enumeration_of(info, "frame")["ned"],
            },
            "controller",
        ),
    }
    results: dict[str, CoSimResult | None] = {}
    errors: dict[str, str | None] = {}
    with ClosedLoopMaster(plant_fmu, controller_fmu) as master:
        for label, (plant_params, controller_params, mix) in flights.items():
            results[label], errors[label] = _run(
                master, stop, step, plant_params, controller_params, mix
            )
    metrics: dict[str, dict[str, Any]] = {}
    saturated: dict[str, float] = {}
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    for index, (label, res) in enumerate(results.items()):
        if res is None:
            continue
        color = f"C{index}"
        for ax, name in zip(axes[:4], ("phi", "theta", "psi", "z"), strict=True):
            ax.plot(res.time, res[f"true_{name}"], label=label, lw=0.8, color=color)
            ax.set_ylabel(f"true {name}")
        if errors[label] is None:
            metrics[label] = {
                n: dataclasses.asdict(m) for n, m in run_metrics(_TrueSignals(res)).items()
            }
        if isinstance(flights[label][2], PlusMixer) or flights[label][2] == "controller":
            u = np.column_stack([res[f"U{i}"] for i in range(1, 5)])
            thrusts = np.array([mixer.thrusts(row) for row in u])
            at_limit = (thrusts <= 1e-9) | (thrusts >= mixer.max_thrust - 1e-9)
            saturated[label] = float(np.mean(np.any(at_limit, axis=1)))
            axes[4].plot(
                res.time, res["rotor_speed1"], lw=0.6, color=color, label=f"{label}: rotor 1"
            )
    axes[4].set_ylabel("rotor speed (rad/s)")
    axes[0].legend(loc="upper right", fontsize=7)
    axes[4].legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Thrust commands, NED axes, 5 ms sample and hold, sensor noise")
    fig.tight_layout()
    files = [out / "real_vehicle_tracking.png", out / "real_vehicle.json"]
    fig.savefig(files[0], dpi=110)
    plt.close(fig)
    report = {
        "configuration": REAL_VEHICLE,
        "completed": {label: errors[label] is None for label in flights},
        "ended_early": {label: e for label, e in errors.items() if e is not None},
        "flown_until_s": {
            label: float(res.time[-1]) for label, res in results.items() if res is not None
        },
        "steps_with_a_rotor_at_its_limit": saturated,
        "metrics": metrics,
    }
    files[1].write_text(json.dumps(report, indent=2, default=float), encoding="utf-8")
    return RealVehicleReport(
        files=files,
        metrics=metrics,
        saturated=saturated,
        completed=report["completed"],
        ended_early=report["ended_early"],
    )
