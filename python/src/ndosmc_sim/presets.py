"""Controller parameter presets and mode values of the NdoSmcController FMU."""

from __future__ import annotations

from enum import IntEnum
from types import MappingProxyType

from ndosmc_sim.fmu import ParamValue


class Mode(IntEnum):
    """Values of the controller's ``mode`` parameter."""

    TRADITIONAL_SMC = 0
    """SMC applied directly to the plant (Remark 3 baseline; steady error ~ d*/c)."""
    GAIN_SCHEDULED_SMC = 1
    """Gain-scheduled SMC tracking the nominal model, without the observer (d_hat = 0)."""
    NDOSMC = 2
    """Gain-scheduled SMC with the nonlinear disturbance observer (the paper's method)."""


MODE_LABELS: dict[Mode, str] = {
    Mode.TRADITIONAL_SMC: "traditional SMC",
    Mode.GAIN_SCHEDULED_SMC: "gain-scheduled SMC (no observer)",
    Mode.NDOSMC: "NDOSMC",
}

#: Section 4 of the paper: c = (20, 14, 14, 14), eta = (2, 1, 1.8, 2), h = 30, pure sign.
PAPER: MappingProxyType[str, ParamValue] = MappingProxyType(
    {
        "c1": 20.0,
        "c2": 14.0,
        "c3": 14.0,
        "c4": 14.0,
        "eta1": 2.0,
        "eta2": 1.0,
        "eta3": 1.8,
        "eta4": 2.0,
        "h1": 30.0,
        "h2": 30.0,
        "h3": 30.0,
        "h4": 30.0,
        "switching": 0,
    }
)

#: The FMU's own defaults are the project's tuning.
DEFAULT: MappingProxyType[str, ParamValue] = MappingProxyType({})

PRESETS: dict[str, MappingProxyType[str, ParamValue]] = {"paper": PAPER, "default": DEFAULT}


def preset(name: str, mode: Mode | int | None = None) -> dict[str, ParamValue]:
    """Controller start values of preset ``name``, optionally with ``mode`` set."""
    try:
        values = dict(PRESETS[name])
    except KeyError:
        raise KeyError(f"unknown preset {name!r}; known: {', '.join(PRESETS)}") from None
    if mode is not None:
        values["mode"] = int(Mode(mode))
    return values
