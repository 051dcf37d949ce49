"""Controller parameter presets and mode values of the NdoSmcController FMU."""

from __future__ import annotations

import json
from enum import IntEnum
from pathlib import Path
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

#: Section 4 of the paper: c = (20, 14, 14, 14), eta = (2, 1, 1.8, 2) (also the linear gain on
#: delta, as in eq. 21), h = 30, pure sign, no boundary layer. The values are those of the Rust
#: ``ControllerConfig::paper()``, written to ``paper_preset.json`` by
#: ``cargo run --bin fmu-pack -- --presets python/src/ndosmc_sim`` (a Rust test checks the
#: file is current); only the parameters that differ from the FMU's defaults are listed.
PAPER: MappingProxyType[str, ParamValue] = MappingProxyType(
    json.loads((Path(__file__).with_name("paper_preset.json")).read_text(encoding="utf-8"))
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
