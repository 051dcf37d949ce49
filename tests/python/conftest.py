"""Shared fixtures: FMU paths (missing FMU = test failure, never a skip) and cached runs."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from ndosmc_sim import paths
from ndosmc_sim.fmu import FmuInfo, fmu_info
from ndosmc_sim.master import ClosedLoopMaster, CoSimResult
from ndosmc_sim.metadata import mode_value
from ndosmc_sim.presets import preset


def _require(path: Path, what: str) -> Path:
    if not path.is_file():
        pytest.fail(
            f"{what} {path} is missing: build it first (the Rust FMUs are packaged into "
            f"{paths.dist_dir()}); or point NDOSMC_PLANT_FMU / NDOSMC_CONTROLLER_FMU at one",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="session")
def plant_fmu() -> Path:
    """``dist/Quadrotor.fmu`` (fails the test if it is not built)."""
    return _require(paths.plant_fmu(), "plant FMU")


@pytest.fixture(scope="session")
def controller_fmu() -> Path:
    """``dist/NdoSmcController.fmu`` (fails the test if it is not built)."""
    return _require(paths.controller_fmu(), "controller FMU")


@pytest.fixture(scope="session")
def ned_quad_x_fmu() -> Path:
    """The third-party test plant ``target/test-fmus/NedQuadX.fmu`` (a test model, packaged
    by ``scripts/setup.sh``; fails the test if it is not built)."""
    return _require(paths.ned_quad_x_fmu(), "test plant FMU")


@pytest.fixture(scope="session")
def dist_paths(plant_fmu: Path, controller_fmu: Path) -> dict[str, Path]:
    """Both FMU paths by role."""
    return {"plant": plant_fmu, "controller": controller_fmu}


@pytest.fixture(scope="session")
def plant_info(plant_fmu: Path) -> FmuInfo:
    return fmu_info(plant_fmu)


@pytest.fixture(scope="session")
def controller_info(controller_fmu: Path) -> FmuInfo:
    return fmu_info(controller_fmu)


@pytest.fixture(scope="session")
def master(plant_fmu: Path, controller_fmu: Path) -> Iterator[ClosedLoopMaster]:
    """One closed-loop master (FMUs extracted once) for the whole session."""
    with ClosedLoopMaster(plant_fmu, controller_fmu) as m:
        yield m


RunFn = Callable[..., CoSimResult]


@pytest.fixture(scope="session")
def closed_loop(master: ClosedLoopMaster) -> RunFn:
    """``closed_loop(mode="ndosmc", preset="default", order="gauss-seidel", stop=20.0)``, cached
    (``mode``: a value or item name of the controller FMU's ``Mode``).

    The expensive 20 s run happens once per (mode, preset, order, stop) and session.
    """
    cache: dict[tuple[int, str, str, float], CoSimResult] = {}
    mode_of = master.controller_info

    def run(
        mode: int | str = "ndosmc",
        preset_name: str = "default",
        order: str = "gauss-seidel",
        stop: float = 20.0,
    ) -> CoSimResult:
        key = (mode_value(mode, mode_of.path), preset_name, order, stop)
        if key not in cache:
            cache[key] = master.run(
                step=1e-3,
                stop=stop,
                order=order,  # type: ignore[arg-type]
                controller_params=preset(preset_name, mode),
                progress=False,
            )
        return cache[key]

    return run
