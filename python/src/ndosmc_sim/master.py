"""Closed-loop co-simulation master for the plant and controller FMUs, on fmpy's FMU2Slave.

Wiring (by name): plant outputs ``phi dphi theta dtheta psi dpsi z dz`` -> controller inputs of
the same names; controller outputs ``U1..U4`` -> plant inputs ``U1..U4``.

Orders of a communication step ``t_k -> t_k + h``:

``gauss-seidel`` (default)
    set the measurement ``x(t_k)`` into the controller, read ``U(t_k)`` (the controller has
    direct feedthrough), set it into the plant, ``doStep`` both, read ``x(t_k + h)``.
``jacobi``
    read both FMUs' outputs first (the controller's ``U`` still reflects the previous
    measurement ``x(t_{k-1})``), then set all inputs and ``doStep`` both. This is what libcosim,
    ECOS and ``fmpy.ssp.simulate_ssp`` do: the controller sees each sample one step late.

Before the first step the master exchanges values once (``initial_inputs="exchange"``):
measurement ``x(t_0)`` into the controller, ``U(t_0)`` into the plant. ``"start"`` keeps the
FMUs' start values and ``"zero"`` sets every connected input to 0 (the latter, with Jacobi
order and accumulated time, reproduces ``fmpy.ssp.simulate_ssp`` exactly, see ``fmpy_ssp_compat``).

Row ``k`` of the result holds, at ``t_k``: the plant outputs ``x(t_k)`` and the controller
outputs that the plant receives over ``[t_k, t_k + h]``.

Performance: value-reference arrays and ctypes value buffers are built once per run; each step
makes four batched get/set calls and two ``doStep`` calls straight into the FMUs' C functions
(fmpy's status-checking wrappers) and one numpy row copy into a preallocated 2-D array.
"""

from __future__ import annotations

import csv
import ctypes
import itertools
import math
import shutil
import sys
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from fmpy import extract
from fmpy.fmi2 import FMU2Slave

from ndosmc_sim import paths
from ndosmc_sim.fmu import (
    CONTROL_NAMES,
    MEASUREMENT_NAMES,
    FmuInfo,
    ParamValue,
    apply_values,
    fmu_info,
)

Order = Literal["gauss-seidel", "jacobi"]
InitialInputs = Literal["exchange", "start", "zero"]


@dataclass
class CoSimResult:
    """Time series of a co-simulation: ``time`` and named columns of a 2-D float array."""

    time: np.ndarray
    data: np.ndarray
    columns: list[str]
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.data.ndim != 2 or self.data.shape != (len(self.time), len(self.columns)):
            raise ValueError(
                f"data shape {self.data.shape} does not match {len(self.time)} samples x "
                f"{len(self.columns)} columns"
            )
        self._index = {name: i for i, name in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; columns: {', '.join(self.columns)}") from None

    def __contains__(self, name: object) -> bool:
        return name == "time" or name in self._index

    def __len__(self) -> int:
        return len(self.time)

    def get(self, name: str, default: np.ndarray | None = None) -> np.ndarray | None:
        """Column ``name`` or ``default``."""
        return self.get(name, default)

    def window(self, t0: float, t1: float) -> CoSimResult:
        """The samples with ``t0 <= time <= t1``."""
        mask = (self.time >= t0) & (self.time <= t1)
        return CoSimResult(self.time[mask], self.data[mask], list(self.columns), dict(self.meta))

    def to_structured(self) -> np.ndarray:
        """A numpy structured array with fields ``time`` and the columns."""
        dtype = np.dtype([("time", np.float64)] + [(c, np.float64) for c in self.columns])
        out = np.empty(len(self.time), dtype=dtype)
        out["time"] = self.time
        for i, c in enumerate(self.columns):
            out[c] = self.data[:, i]
        return out

    def to_csv(self, path: str | Path) -> Path:
        """Write ``time`` and all columns as CSV (full double precision)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        table = np.column_stack([self.time, self.data])
        with path.open("w", newline="") as fh:
            csv.writer(fh).writerow(["time", *self.columns])
            np.savetxt(fh, table, delimiter=",", fmt="%.17g")
        return path

    @classmethod
    def from_csv(cls, path: str | Path) -> CoSimResult:
        """Read a CSV written by :meth:`to_csv`."""
        path = Path(path)
        with path.open() as fh:
            header = next(csv.reader(fh))
        table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        return cls(table[:, 0].copy(), table[:, 1:].copy(), header[1:])

    @classmethod
    def from_structured(cls, array: np.ndarray, meta: dict[str, Any] | None = None) -> CoSimResult:
        """Build from a structured array with a ``time`` field (e.g. fmpy's results)."""
        names = [n for n in array.dtype.names if n != "time"]
        data = np.column_stack([np.asarray(array[n], dtype=float) for n in names])
        return cls(np.asarray(array["time"], dtype=float).copy(), data, names, meta or {})


@dataclass
class _Side:
    """One FMU of the loop during a run."""

    role: str
    info: FmuInfo
    unzipdir: str
    slave: FMU2Slave | None = None


def _time_grid(
    start: float, stop: float, step: float, accumulate: bool
) -> tuple[list[float], list[float]]:
    """Communication points ``t_0 .. t_n`` and the step sizes passed to ``doStep``.

    ``accumulate=False``: ``t_k = start + k*step`` with every step size exactly ``step``,
    except a shortened last step if ``stop - start`` is not a multiple of ``step`` (within
    1e-9 relative). When ``start`` and ``step`` are whole numbers of nanoseconds the points
    are computed as libcosim's integer-nanosecond clock does, ``(start_ns + k*step_ns)/1e9``
    (the correctly rounded decimal times: ``9*0.001`` is not ``0.009``, ``9e6/1e9`` is), and
    the step sizes as ``t_{k+1} - t_k`` (libcosim's ``to_double_duration``).
    ``accumulate=True``: fmpy.ssp's ``while time < stop: doStep(time, step); time += step``.
    """
    if step <= 0 or stop <= start:
        raise ValueError(f"need step > 0 and stop > start, got step={step}, [{start}, {stop}]")
    if accumulate:
        times = [start]
        t = start
        while t < stop:
            t += step
            times.append(t)
        return times, [step] * (len(times) - 1)
    span = (stop - start) / step
    n = max(1, math.ceil(span - 1e-9))
    step_ns, start_ns = round(step * 1e9), round(start * 1e9)
    if (
        step_ns > 0
        and abs(step_ns - step * 1e9) <= 1e-6 * step_ns
        and abs(start_ns - start * 1e9) <= 1e-3
    ):
        times = [(start_ns + k * step_ns) / 1e9 for k in range(n + 1)]
        if abs(span - n) > 1e-9 * max(1.0, span):  # partial last step
            times[-1] = stop
        # libcosim's to_double_duration: t_{k+1} - t_k in double, so that t_k + h_k = t_{k+1}
        return times, [b - a for a, b in itertools.pairwise(times)]
    times = [start + k * step for k in range(n + 1)]
    steps = [step] * n
    if abs(span - n) > 1e-9 * max(1.0, span):  # partial last step
        times[-1] = stop
        steps[-1] = stop - times[-2]
    return times, steps


class ClosedLoopMaster:
    """Extracts the two FMUs once; each :meth:`run` instantiates fresh FMU instances.

    Use as a context manager (or call :meth:`close`) to delete the extracted directories.
    """

    def __init__(
        self,
        plant_fmu: str | Path | None = None,
        controller_fmu: str | Path | None = None,
    ) -> None:
        self.plant_path = paths.require(Path(plant_fmu or paths.plant_fmu()), "plant FMU")
        self.controller_path = paths.require(
            Path(controller_fmu or paths.controller_fmu()), "controller FMU"
        )
        self.plant_info = fmu_info(self.plant_path)
        self.controller_info = fmu_info(self.controller_path)
        self._check_interface()
        self._plant_dir = extract(str(self.plant_path))
        self._controller_dir = extract(str(self.controller_path))

    # -- lifecycle ------------------------------------------------------------------------
    def close(self) -> None:
        """Delete the extracted FMU directories."""
        for d in (self._plant_dir, self._controller_dir):
            shutil.rmtree(d, ignore_errors=True)

    def __enter__(self) -> ClosedLoopMaster:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- interface ------------------------------------------------------------------------
    def _check_interface(self) -> None:
        problems = []
        for name in MEASUREMENT_NAMES:
            for info, causality in ((self.plant_info, "output"), (self.controller_info, "input")):
                var = info.variables.get(name)
                if var is None or var.causality != causality or var.type != "Real":
                    problems.append(f"{info.path.name}: {name} must be a Real {causality}")
        for name in CONTROL_NAMES:
            for info, causality in ((self.controller_info, "output"), (self.plant_info, "input")):
                var = info.variables.get(name)
                if var is None or var.causality != causality or var.type != "Real":
                    problems.append(f"{info.path.name}: {name} must be a Real {causality}")
        if problems:
            raise ValueError("FMU interface mismatch:\n  " + "\n  ".join(problems))

    def default_record(self) -> list[str]:
        """All Real outputs of the plant, then all Real outputs of the controller."""
        return self.plant_info.names("output", "Real") + self.controller_info.names(
            "output", "Real"
        )

    def _resolve_record(
        self, record: Iterable[str] | None
    ) -> tuple[list[str], list[int], list[str], list[int]]:
        """Split the recorded names into plant and controller Real variables.

        The measurement comes first in the plant list and ``U1..U4`` first in the controller
        list (the loop passes prefixes of the record buffers as FMU inputs). A bare name is
        looked up in the plant's outputs, then the controller's outputs, then any variable of
        the plant, then of the controller; ``plant.NAME`` / ``controller.NAME`` force the side.
        """
        wanted = list(self.default_record() if record is None else record)
        p_names, c_names = list(MEASUREMENT_NAMES), list(CONTROL_NAMES)
        p_vars, c_vars = self.plant_info.variables, self.controller_info.variables
        for raw in wanted:
            side, _, name = raw.rpartition(".")
            if side == "plant" or (
                not side
                and (
                    (name in p_vars and p_vars[name].causality == "output")
                    or (name in p_vars and name not in c_vars)
                )
            ):
                target, info = p_names, self.plant_info
            elif side == "controller" or (not side and name in c_vars):
                target, info = c_names, self.controller_info
            else:
                raise KeyError(f"{raw!r} is a variable of neither FMU")
            var = info.variable(name)
            if var.type != "Real":
                raise ValueError(f"only Real variables can be recorded, {raw!r} is {var.type}")
            if name not in target:
                target.append(name)
        p_vrs = [self.plant_info.vr(n) for n in p_names]
        c_vrs = [self.controller_info.vr(n) for n in c_names]
        return p_names, p_vrs, c_names, c_vrs

    # -- running --------------------------------------------------------------------------
    def _instantiate(
        self, side: _Side, start: float, stop: float | None, params: Mapping[str, ParamValue]
    ) -> FMU2Slave:
        md = side.info.md
        slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=side.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=side.role,
        )
        slave.instantiate()
        side.slave = slave
        slave.setupExperiment(startTime=start, stopTime=stop)
        if params:
            apply_values(slave, side.info, params)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        return slave

    def run(
        self,
        *,
        step: float = 1e-3,
        stop: float = 20.0,
        start: float = 0.0,
        plant_params: Mapping[str, ParamValue] | None = None,
        controller_params: Mapping[str, ParamValue] | None = None,
        record: Sequence[str] | None = None,
        order: Order = "gauss-seidel",
        initial_inputs: InitialInputs = "exchange",
        progress: bool | None = None,
        fmpy_ssp_compat: bool = False,
    ) -> CoSimResult:
        """Run the closed loop from ``start`` to ``stop`` with communication step ``step``.

        Parameters
        ----------
        plant_params, controller_params
            start values set before initialisation (name -> value; the FMI type is taken from
            the model description, e.g. ``{"mode": 0, "dist_enabled": False}``).
        record
            names of Real variables to record (default: all Real outputs of both FMUs). The
            measurement and ``U1..U4`` are always recorded.
        order
            ``"gauss-seidel"`` or ``"jacobi"`` (see the module docstring).
        initial_inputs
            ``"exchange"`` (default), ``"start"`` or ``"zero"``.
        progress
            show a tqdm bar; ``None`` shows it for runs of 20 000 steps or more on a terminal.
        fmpy_ssp_compat
            reproduce ``fmpy.ssp.simulate_ssp`` exactly: Jacobi order, zero initial inputs and
            the time accumulated as ``t += step``.
        """
        if fmpy_ssp_compat:
            order, initial_inputs = "jacobi", "zero"
        if order not in ("gauss-seidel", "jacobi"):
            raise ValueError(f"unknown order {order!r}")
        if initial_inputs not in ("exchange", "start", "zero"):
            raise ValueError(f"unknown initial_inputs {initial_inputs!r}")
        times, steps = _time_grid(start, stop, step, accumulate=fmpy_ssp_compat)
        n_steps = len(times) - 1

        p_names, p_vrs, c_names, c_vrs = self._resolve_record(record)
        n_p, n_c = len(p_names), len(c_names)
        n_meas, n_u = len(MEASUREMENT_NAMES), len(CONTROL_NAMES)
        c_in_vrs = [self.controller_info.vr(n) for n in MEASUREMENT_NAMES]
        p_in_vrs = [self.plant_info.vr(n) for n in CONTROL_NAMES]

        vr_t = ctypes.c_uint32
        p_vr_arr = (vr_t * n_p)(*p_vrs)
        c_vr_arr = (vr_t * n_c)(*c_vrs)
        c_in_arr = (vr_t * n_meas)(*c_in_vrs)
        p_in_arr = (vr_t * n_u)(*p_in_vrs)
        # One row buffer; the plant part starts with the measurement, the controller part
        # with U1..U4, so these prefixes are passed to setReal without copying.
        row = (ctypes.c_double * (n_p + n_c))()
        p_buf = (ctypes.c_double * n_p).from_buffer(row, 0)
        c_buf = (ctypes.c_double * n_c).from_buffer(row, 8 * n_p)
        meas = (ctypes.c_double * n_meas).from_buffer(row, 0)
        u = (ctypes.c_double * n_u).from_buffer(row, 8 * n_p)
        zeros_meas = (ctypes.c_double * n_meas)()
        zeros_u = (ctypes.c_double * n_u)()
        row_np = np.ctypeslib.as_array(row)

        data = np.empty((n_steps + 1, n_p + n_c))
        plant = _Side("plant", self.plant_info, self._plant_dir)
        ctrl = _Side("controller", self.controller_info, self._controller_dir)
        bar = None
        try:
            stop_time = None if fmpy_ssp_compat else stop  # fmpy.ssp sets no stop time
            p = self._instantiate(plant, start, stop_time, plant_params or {})
            c = self._instantiate(ctrl, start, stop_time, controller_params or {})
            pc, cc = p.component, c.component
            p_get, p_set, p_step = p.fmi2GetReal, p.fmi2SetReal, p.fmi2DoStep
            c_get, c_set, c_step = c.fmi2GetReal, c.fmi2SetReal, c.fmi2DoStep

            # initial exchange
            p_get(pc, p_vr_arr, n_p, p_buf)
            if initial_inputs == "exchange":
                c_set(cc, c_in_arr, n_meas, meas)
                c_get(cc, c_vr_arr, n_c, c_buf)
                p_set(pc, p_in_arr, n_u, u)
            elif initial_inputs == "zero":
                c_set(cc, c_in_arr, n_meas, zeros_meas)
                p_set(pc, p_in_arr, n_u, zeros_u)
                c_get(cc, c_vr_arr, n_c, c_buf)
                ctypes.memmove(u, zeros_u, 8 * n_u)
            else:
                c_get(cc, c_vr_arr, n_c, c_buf)
                p_get(pc, p_in_arr, n_u, u)  # the plant's own start values of U

            if progress is None:
                progress = n_steps >= 20000 and sys.stderr.isatty()
            if progress:
                from tqdm import tqdm

                bar = tqdm(total=n_steps, unit="step", desc=f"closed loop ({order})")
            chunk = max(1, n_steps // 100)
            jacobi = order == "jacobi"
            first = True
            for k in range(n_steps):
                t = times[k]
                h = steps[k]
                if jacobi:
                    if not first:
                        p_set(pc, p_in_arr, n_u, u)
                        c_set(cc, c_in_arr, n_meas, meas)
                    first = False
                    data[k] = row_np
                    p_step(pc, t, h, 1)
                    c_step(cc, t, h, 1)
                    p_get(pc, p_vr_arr, n_p, p_buf)
                    c_get(cc, c_vr_arr, n_c, c_buf)
                else:
                    c_set(cc, c_in_arr, n_meas, meas)
                    c_get(cc, c_vr_arr, n_c, c_buf)
                    p_set(pc, p_in_arr, n_u, u)
                    data[k] = row_np
                    p_step(pc, t, h, 1)
                    c_step(cc, t, h, 1)
                    p_get(pc, p_vr_arr, n_p, p_buf)
                if bar is not None and (k + 1) % chunk == 0:
                    bar.update(chunk)
            # last communication point
            if not jacobi:
                c_set(cc, c_in_arr, n_meas, meas)
                c_get(cc, c_vr_arr, n_c, c_buf)
            data[n_steps] = row_np
            for s in (p, c):
                s.terminate()
        finally:
            if bar is not None:
                bar.close()
            for side in (plant, ctrl):
                if side.slave is not None:
                    side.slave.freeInstance()
        columns = self._column_names(p_names, c_names)
        meta = {
            "step": step,
            "start": start,
            "stop": stop,
            "order": order,
            "initial_inputs": initial_inputs,
            "fmpy_ssp_compat": fmpy_ssp_compat,
            "plant_params": dict(plant_params or {}),
            "controller_params": dict(controller_params or {}),
            "plant_fmu": str(self.plant_path),
            "controller_fmu": str(self.controller_path),
        }
        return CoSimResult(np.asarray(times, dtype=float), data, columns, meta)

    @staticmethod
    def _column_names(p_names: list[str], c_names: list[str]) -> list[str]:
        """Bare names, except ``plant.X``/``controller.X`` when both sides record ``X``."""
        clash = set(p_names) & set(c_names)
        return [f"plant.{n}" if n in clash else n for n in p_names] + [
            f"controller.{n}" if n in clash else n for n in c_names
        ]


def simulate_closed_loop(
    plant_fmu: str | Path | None = None,
    controller_fmu: str | Path | None = None,
    **kwargs: Any,
) -> CoSimResult:
    """One-shot :meth:`ClosedLoopMaster.run` (extracts and cleans up the FMUs)."""
    with ClosedLoopMaster(plant_fmu, controller_fmu) as master:
        return master.run(**kwargs)
