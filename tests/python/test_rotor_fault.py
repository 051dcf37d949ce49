"""Issue 9's rotor fault: rotor 1 loses 10 % of its thrust at 6 s while the vehicle hovers at
2 m (rotor-level plant, thrust-to-weight 2.5, motor lag 20/40 ms, 1 ms step; the plant's
varying mass of eq. 38 on). With the matched-disturbance observer (the default) the attitude
returns to its reference; without it, a steady pitch error remains."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ndosmc_sim.envelope import _parameters
from ndosmc_sim.master import ClosedLoopMaster
from ndosmc_sim.real_vehicle import ROTOR_COMMANDS

CHANNELS = ("phi", "theta", "psi")


def _fault_flight(
    plant_fmu: Path, controller_fmu: Path, controller: dict[str, float]
) -> dict[str, float]:
    point = {
        "mode": "ndosmc",
        "scenario": "takeoff",
        "order": "gauss-seidel",
        "step": 1e-3,
        "latency": 0,
        "mass_factor": 1.0,
        "inertia_factor": 1.0,
        "plant_fmu": str(plant_fmu),
        "controller_fmu": str(controller_fmu),
    }
    plant, ctrl, _ = _parameters(point)
    plant.update({"fault_rotor": 1, "fault_fraction": 0.1, "fault_time": 6.0})
    ctrl.update(controller)
    record = [*(f"true_{c}" for c in CHANNELS), *(f"{c}_ref" for c in CHANNELS)]
    with ClosedLoopMaster(plant_fmu, controller_fmu) as master:
        run = master.run(
            step=1e-3,
            stop=12.0,
            plant_params=plant,
            controller_params=ctrl,
            control_outputs=list(ROTOR_COMMANDS),
            record=record,
            progress=False,
        )
    steady = run.time >= 9.0
    return {c: float(np.max(np.abs(run[f"true_{c}"] - run[f"{c}_ref"])[steady])) for c in CHANNELS}


def test_a_rotor_losing_a_tenth_of_its_thrust_leaves_no_steady_attitude_error(
    plant_fmu: Path, controller_fmu: Path
) -> None:
    with_observer = _fault_flight(plant_fmu, controller_fmu, {})
    for channel, error in with_observer.items():
        assert error <= 1e-4, (channel, error)
    without = _fault_flight(plant_fmu, controller_fmu, {"matched_observer_gain": 0.0})
    assert without["theta"] > 100 * 1e-4  # the fault really acts
