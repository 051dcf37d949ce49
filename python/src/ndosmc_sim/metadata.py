"""What the FMUs declare, read from their model descriptions: start values, enumerations, units.

The Python side keeps no copy of a number the FMUs declare. Parameter start values, the items
of the controller's ``Mode`` and ``SwitchingLaw`` enumerations, units and ranges are read here
from the packaged FMUs' ``modelDescription.xml`` (fmpy), by default ``dist/Quadrotor.fmu`` and
``dist/NdoSmcController.fmu`` (``NDOSMC_PLANT_FMU`` / ``NDOSMC_CONTROLLER_FMU`` override them).
A missing FMU raises ``FileNotFoundError`` saying how to build it.

:func:`port_metadata` collects what the stand-alone NumPy port (:mod:`ndosmc_sim.pymodel`)
needs in one JSON-serialisable mapping: the caller passes it to the port, and
:func:`ndosmc_sim.pyfmu.build_python_fmus` writes it as ``fmu_metadata.json`` into the PythonFMU
packages at build time.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from enum import IntEnum
from functools import lru_cache
from pathlib import Path
from typing import Any

from ndosmc_sim import paths
from ndosmc_sim.fmu import FmuInfo, ParamValue, coerce, fmu_info

#: Enumeration-typed controller parameters and their TypeDefinitions.
CONTROLLER_ENUMERATIONS: dict[str, str] = {
    "mode": "Mode",
    "switching": "SwitchingLaw",
    "output_timing": "OutputTiming",
}

#: Display labels of the ``Mode`` items, keyed by the item names the FMU declares (the values
#: come from the FMU; an item without a label here is shown by its name).
MODE_LABELS_BY_NAME: dict[str, str] = {
    "traditional_smc": "traditional SMC",
    "gain_scheduled_smc": "gain-scheduled SMC (no observer)",
    "ndosmc": "NDOSMC",
    "pid": "PID baseline (PX4-style cascade)",
}


class UnknownModeError(ValueError):
    """A controller mode the controller FMU does not declare."""


def plant_info(fmu: str | Path | None = None) -> FmuInfo:
    """The plant FMU's model description (``dist/Quadrotor.fmu`` by default)."""
    return fmu_info(paths.require(Path(fmu or paths.plant_fmu()), "plant FMU"))


def controller_info(fmu: str | Path | None = None) -> FmuInfo:
    """The controller FMU's model description (``dist/NdoSmcController.fmu`` by default)."""
    return fmu_info(paths.require(Path(fmu or paths.controller_fmu()), "controller FMU"))


def parameter_starts(info: FmuInfo) -> dict[str, ParamValue]:
    """Start value of every parameter of ``info``, typed (file order)."""
    return {name: info.start(name) for name in info.names("parameter")}


def input_starts(info: FmuInfo) -> dict[str, ParamValue]:
    """Start value of every input of ``info``, typed (file order)."""
    return {name: info.start(name) for name in info.names("input")}


def enumeration(info: FmuInfo, type_name: str) -> dict[str, int]:
    """Items (name -> value, file order) of the Enumeration TypeDefinition ``type_name``."""
    for simple in info.md.typeDefinitions:
        if simple.name == type_name:
            if simple.type != "Enumeration":
                raise TypeError(f"{info.path.name}: {type_name} is a {simple.type}")
            return {item.name: int(item.value) for item in simple.items}
    known = [t.name for t in info.md.typeDefinitions]
    raise KeyError(f"{info.path.name} declares no type {type_name!r}; it declares {known}")


def enumeration_of(info: FmuInfo, variable: str) -> dict[str, int]:
    """Items of the enumeration that variable ``variable`` is declared with."""
    var = info.variable(variable)
    if var.type != "Enumeration" or var.declaredType is None:
        raise TypeError(f"{info.path.name}: {variable} is not an Enumeration")
    return enumeration(info, var.declaredType.name)


def _member(name: str) -> str:
    return name.upper()


@lru_cache(maxsize=8)
def _mode_enum(path: str, mtime: float) -> type[IntEnum]:
    del mtime  # only part of the cache key
    items = enumeration_of(fmu_info(path), "mode")
    mode = IntEnum("Mode", {_member(n): v for n, v in items.items()})  # type: ignore[misc]
    mode.__doc__ = (
        f"Values of the controller's ``mode`` parameter, built from the Mode TypeDefinition "
        f"of {Path(path).name}."
    )
    mode.__module__ = "ndosmc_sim.presets"
    return mode


def mode_enum(fmu: str | Path | None = None) -> type[IntEnum]:
    """``Mode``: an ``IntEnum`` built from the controller FMU's ``Mode`` items (upper-cased
    names, e.g. ``Mode.NDOSMC``), cached per FMU file."""
    info = controller_info(fmu)
    return _mode_enum(str(info.path), info.path.stat().st_mtime)


def mode_value(mode: int | str, fmu: str | Path | None = None) -> int:
    """The value of ``mode``: an item value (``2``) or item name (``"ndosmc"``, ``"NDOSMC"``)
    of the controller's ``Mode``; ``ValueError`` listing the items otherwise."""
    enum = mode_enum(fmu)
    if isinstance(mode, str):
        text = mode.strip()
        if text.lstrip("-").isdigit():
            mode = int(text)
        elif _member(text) in enum.__members__:
            return int(enum[_member(text)])
    if isinstance(mode, int) and not isinstance(mode, bool):
        try:
            return int(enum(mode))
        except ValueError:
            pass
    known = ", ".join(f"{m.value} ({m.name.lower()})" for m in enum)
    raise UnknownModeError(f"unknown controller mode {mode!r}; the FMU declares {known}")


def mode_label(mode: int, fmu: str | Path | None = None) -> str:
    """Display label of mode value ``mode``."""
    name = mode_enum(fmu)(mode).name.lower()
    return MODE_LABELS_BY_NAME.get(name, name)


def unit(info: FmuInfo, name: str) -> str | None:
    """Unit of variable ``name`` (its own, else its declared type's)."""
    var = info.variable(name)
    if var.unit:
        return str(var.unit)
    declared = var.declaredType
    return str(declared.unit) if declared is not None and declared.unit else None


def check_range(info: FmuInfo, name: str, value: ParamValue) -> ParamValue:
    """``value`` coerced to the type of ``name``; ``ValueError`` if it lies outside the declared
    ``min``/``max`` (what the FMU refuses at ``fmi2Set*``)."""
    var = info.variable(name)
    typed = coerce(var, value)
    if var.type == "Enumeration":
        items = enumeration_of(info, name)
        if typed not in items.values():
            raise ValueError(f"{name} = {typed!r} is not an item of {items}")
    if var.type in ("Real", "Integer") and isinstance(typed, (int, float)):
        lo = float(var.min) if var.min is not None else -math.inf
        hi = float(var.max) if var.max is not None else math.inf
        if not lo <= typed <= hi:
            raise ValueError(f"{name} = {typed!r} outside the declared range [{lo}, {hi}]")
    return typed


def port_metadata(
    plant_fmu: str | Path | None = None, controller_fmu: str | Path | None = None
) -> dict[str, Any]:
    """What the NumPy port needs from the model descriptions, JSON-serialisable:

    ``plant`` / ``controller``: every parameter's start value; ``plant_inputs`` /
    ``controller_inputs``: every input's start value; ``enumerations``: per enumeration-typed
    controller parameter, its items (name -> value); ``sources``: the FMUs' GUIDs.
    """
    plant, ctrl = plant_info(plant_fmu), controller_info(controller_fmu)
    return {
        "plant": parameter_starts(plant),
        "controller": parameter_starts(ctrl),
        "plant_inputs": input_starts(plant),
        "controller_inputs": input_starts(ctrl),
        "enumerations": {name: enumeration_of(ctrl, name) for name in CONTROLLER_ENUMERATIONS},
        "sources": {
            "plant": {"file": plant.path.name, "guid": plant.md.guid},
            "controller": {"file": ctrl.path.name, "guid": ctrl.md.guid},
        },
    }


def port_params(
    info: FmuInfo, overrides: Mapping[str, ParamValue] | None = None
) -> dict[str, ParamValue]:
    """Every parameter of ``info`` at its start value, with ``overrides`` applied (names
    checked, values coerced and range-checked as the FMU would)."""
    out = parameter_starts(info)
    for name, value in (overrides or {}).items():
        if name not in out:
            info.variable(name)  # KeyError with close matches for a typo
            raise KeyError(f"{name!r} is not a parameter of {info.path.name}")
        out[name] = check_range(info, name, value)
    return out


def start_value_drift(
    values: Mapping[str, Any], info: FmuInfo, *, rel: float = 0.0
) -> dict[str, tuple[Any, Any]]:
    """Names of ``values`` whose value differs from ``info``'s start value: name ->
    ``(python value, declared start)``; a name the FMU does not declare maps to
    ``(value, None)``. For the drift tests."""
    out: dict[str, tuple[Any, Any]] = {}
    declared = info.variables
    for name, value in values.items():
        if name not in declared:
            out[name] = (value, None)
            continue
        start = info.start(name)
        if isinstance(start, float) and isinstance(value, (int, float)):
            same = value == start or abs(value - start) <= rel * abs(start)
        else:
            same = type(value) is type(start) and value == start
        if not same:
            out[name] = (value, start)
    return out
