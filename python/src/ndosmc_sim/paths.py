"""Locations of the repository and of the built FMUs.

The FMU paths can be overridden with ``NDOSMC_PLANT_FMU`` / ``NDOSMC_CONTROLLER_FMU``. The
test models (not shipped, e.g. the third-party plant ``NedQuadX``) are packaged by
``scripts/setup.sh`` into ``target/test-fmus`` (``NDOSMC_TEST_FMU_DIR`` overrides it).
The repository root is, in order of preference: the ``NDOSMC_ROOT`` environment variable;
the checkout this package was installed from (editable install: ``<root>/python/src/ndosmc_sim``);
the first parent of the current directory that looks like the project (``docs/INTERFACE.md``).
"""

from __future__ import annotations

import os
from pathlib import Path

PLANT_FMU_NAME = "Quadrotor.fmu"
CONTROLLER_FMU_NAME = "NdoSmcController.fmu"
SSP_NAME = "QuadrotorNDOSMC.ssp"
#: The third-party test plant (NED, PX4 quad-X, PWM inputs; docs/TEST_VEHICLE.md).
NED_QUAD_X_FMU_NAME = "NedQuadX.fmu"


def _looks_like_root(path: Path) -> bool:
    return (path / "docs" / "INTERFACE.md").is_file() or (
        (path / "Cargo.toml").is_file() and (path / "python").is_dir()
    )


def repo_root() -> Path:
    """Return the repository root directory."""
    env = os.environ.get("NDOSMC_ROOT")
    if env:
        return Path(env).resolve()
    here = Path(__file__).resolve()
    # <root>/python/src/ndosmc_sim/paths.py
    if len(here.parents) > 3 and _looks_like_root(here.parents[3]):
        return here.parents[3]
    cwd = Path.cwd().resolve()
    for candidate in (cwd, *cwd.parents):
        if _looks_like_root(candidate):
            return candidate
    return cwd


def dist_dir() -> Path:
    """Directory holding the built artefacts (``<root>/dist``)."""
    return repo_root() / "dist"


def plant_fmu() -> Path:
    """Path of the plant FMU: ``$NDOSMC_PLANT_FMU`` or ``dist/Quadrotor.fmu``."""
    env = os.environ.get("NDOSMC_PLANT_FMU")
    return Path(env).resolve() if env else dist_dir() / PLANT_FMU_NAME


def controller_fmu() -> Path:
    """Path of the controller FMU: ``$NDOSMC_CONTROLLER_FMU`` or ``dist/NdoSmcController.fmu``."""
    env = os.environ.get("NDOSMC_CONTROLLER_FMU")
    return Path(env).resolve() if env else dist_dir() / CONTROLLER_FMU_NAME


def test_fmu_dir() -> Path:
    """Directory of the packaged test models: ``$NDOSMC_TEST_FMU_DIR`` or
    ``<root>/target/test-fmus`` (``fmu-pack --test-models``, run by ``scripts/setup.sh``)."""
    env = os.environ.get("NDOSMC_TEST_FMU_DIR")
    return Path(env).resolve() if env else repo_root() / "target" / "test-fmus"


def ned_quad_x_fmu() -> Path:
    """Path of the third-party test plant ``NedQuadX.fmu`` (a test model, not in ``dist/``)."""
    return test_fmu_dir() / NED_QUAD_X_FMU_NAME


def ssp_file() -> Path:
    """Path of the SSP package ``dist/QuadrotorNDOSMC.ssp``."""
    return dist_dir() / SSP_NAME


def require(path: Path, what: str = "FMU") -> Path:
    """Return ``path`` if it exists, else raise ``FileNotFoundError`` saying how to build it."""
    if not path.is_file():
        raise FileNotFoundError(
            f"{what} {path} does not exist: build it first (the Rust FMUs are packaged into "
            f"{dist_dir()} by the project's build, see the repository README)"
        )
    return path
