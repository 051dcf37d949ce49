"""The closed loop under a second native master, ECOS (ecospy): connected by name, run over
the disturbance injection, it agrees with the project's fmpy master in the same (Jacobi) order.
"""

from __future__ import annotations

import math
from pathlib import Path

from ecospy import EcosSimulation, EcosSimulationStructure

from ndosmc_sim.fmu import CONTROL_NAMES, MEASUREMENT_NAMES
from ndosmc_sim.master import simulate_closed_loop

STOP = 8.0
STEP = 1e-3


def test_ecos_runs_the_closed_loop_like_the_fmpy_master(
    plant_fmu: Path, controller_fmu: Path
) -> None:
    structure = EcosSimulationStructure()
    structure.add_model("plant", str(plant_fmu))
    structure.add_model("controller", str(controller_fmu))
    for name in MEASUREMENT_NAMES:
        structure.make_real_connection(f"plant::{name}", f"controller::{name}")
    for name in CONTROL_NAMES:
        structure.make_real_connection(f"controller::{name}", f"plant::{name}")
    with EcosSimulation(structure=structure, step_size=STEP) as sim:
        sim.init()
        # step(n), not step_until: ECOS accumulates time in floats and would stop one step short.
        sim.step(round(STOP / STEP))
        ecos = {name: sim.get_real(f"plant::{name}") for name in MEASUREMENT_NAMES}
        ecos_time = sim.get_time()
        sim.terminate()
    assert math.isclose(ecos_time, STOP, abs_tol=1e-9)

    ours = simulate_closed_loop(
        plant_fmu=plant_fmu, controller_fmu=controller_fmu, stop=STOP, order="jacobi"
    )
    for name in MEASUREMENT_NAMES:
        # Only the rounding of the two masters' clocks differs.
        assert abs(ours[name][-1] - ecos[name]) < 1e-8, name
    # And the loop under ECOS tracks the reference two seconds after the injection.
    assert abs(ecos["psi"] - 0.2 * math.sin(STOP)) < 1e-3
    assert abs(ecos["z"] - 2.0) < 1e-3
