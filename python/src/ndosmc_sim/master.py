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

Before the first step the master exchanges values once (``initial_inputs="exchange"``), in
initialization mode (after ``fmi2EnterInitializationMode``, before
``fmi2ExitInitializationMode``, so that an FMU that samples its inputs at t = 0 sees them):
measurement ``x(t_0)`` into the controller, ``U(t_0)`` into the plant. ``"start"`` keeps the
FMUs' start values and ``"zero"`` sets every connected input to 0 (the latter, with Jacobi
order and accumulated time, reproduces ``fmpy.ssp.simulate_ssp`` exactly, see ``fmpy_ssp_compat``).

The plant runs as Co-Simulation (default) or Model Exchange (``plant_interface=
"ModelExchange"``, chosen automatically for a plant that offers only that): the master then
integrates it between communication points with the inputs held, by CVode or a fixed-step
RK4 that lands exactly on time events (:mod:`ndosmc_sim.model_exchange`). The controller is
Co-Simulation.

Row ``k`` of the result holds, at ``t_k``: the plant outputs ``x(t_k)`` and the controller
outputs that the plant receives over ``[t_k, t_k + h]``.

Performance: value-reference arrays and ctypes value buffers are built once per run; each step
makes four batched get/set calls and two ``doStep`` calls and one numpy row copy into a
preallocated 2-D array, with no per-step allocation. By default (``fmi_calls="direct"``) the
calls go straight to the FMUs' C functions through ctypes prototypes built once per run with
pre-converted arguments (``byref`` arrays, ``c_size_t`` counts), and the status is checked
inline; ``fmi_calls="fmpy"`` goes through fmpy's ``FMU2Slave.fmi2*`` wrappers instead (which
convert every argument through ``argtypes`` and re-check the status in Python: about twice the
per-call overhead, see ``ndosmc bench``).

:func:`simulate_open_loop` hosts one plant alone, whatever its variable names, with constant
inputs, the same way (Co-Simulation or Model Exchange on the same grid and integrators).

Hooks: ``measurement_transform(t, x)`` replaces the measurement the controller receives (e.g.
sensor noise, see :func:`gaussian_noise`); the result records the true plant outputs.
``on_log(instance, status, category, message)`` receives the FMUs' log messages of a run
(else fmpy prints them).
"""

from __future__ import annotations

import csv
import ctypes
import itertools
import math
import shutil
import sys
import threading
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from fmpy import calloc, extract, free
from fmpy.fmi1 import FMICallException, printLogMessage
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

from ndosmc_sim import paths
from ndosmc_sim.fmu import (
    CONTROL_NAMES,
    MEASUREMENT_NAMES,
    FmuInfo,
    ParamValue,
    apply_values,
    fmu_info,
)
from ndosmc_sim.model_exchange import EVENT_TIME_TOLERANCE, ModelExchangeStepper, Solver

Order = Literal["gauss-seidel", "jacobi"]
InitialInputs = Literal["exchange", "start", "zero"]
FmiCalls = Literal["direct", "fmpy"]
PlantInterface = Literal["CoSimulation", "ModelExchange"]
#: ``fmi_call_logger(instance_name, message)``: fmpy's FMI call log of one instance.
CallLogger = Callable[[str, str], None]
#: ``measurement_transform(t, x) -> x_seen``: ``x`` is a read-only view of the 8 measured values.
MeasurementTransform = Callable[[float, np.ndarray], np.ndarray]
#: ``control_transform = (plant_input_names, f)`` with ``f(t, u) -> values``: the plant
#: receives ``f(t, U1..U4)`` on the named inputs instead of ``U1..U4`` (a mixer in front of a
#: rotor-level plant, for example).
ControlTransform = tuple[Sequence[str], Callable[[float, np.ndarray], np.ndarray]]
#: ``on_log(instance_name, status, category, message)``.
LogHandler = Callable[[str, int, str, str], None]

_FMI2_WARNING = 1
#: Passes of the initial exchange in initialization mode before it stops looking for a
#: fixed point (the loop's measurement does not depend on U: one pass, checked by a second
#: read).
_INIT_ITERATIONS = 10


def gaussian_noise(
    sigma: float | Sequence[float], rng: np.random.Generator | int | None = None
) -> MeasurementTransform:
    """A measurement transform adding independent ``N(0, sigma_i^2)`` noise to each value.

    ``sigma`` is one value for all eight measured states or eight values in measurement order
    (``phi dphi theta dtheta psi dpsi z dz``). ``rng`` is a numpy ``Generator`` or a seed;
    each call draws one vector into a preallocated buffer.
    """
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    sig = np.broadcast_to(np.asarray(sigma, dtype=float), (len(MEASUREMENT_NAMES),)).copy()
    if np.any(sig < 0) or not np.all(np.isfinite(sig)):
        raise ValueError(f"noise sigma must be finite and >= 0, got {sigma!r}")
    out = np.empty(len(MEASUREMENT_NAMES))

    def transform(t: float, x: np.ndarray) -> np.ndarray:
        del t
        gen.standard_normal(out=out)
        np.multiply(out, sig, out=out)
        np.add(out, x, out=out)
        return out

    return transform


class _LogDispatch:
    """One process-wide fmi2 logger behind fmpy's variadic-formatting proxy.

    fmpy's ``addLoggerProxy`` keeps a single (process-global) Python target, so the master
    registers one persistent logger that forwards to the handler of the run in progress on
    the calling thread and otherwise prints like fmpy's default logger.
    """

    _lock = threading.Lock()
    _callbacks: fmi2CallbackFunctions | None = None
    _local = threading.local()

    @classmethod
    def _log(cls, env: int, instance: bytes, status: int, category: bytes, message: bytes) -> None:
        handler = getattr(cls._local, "handler", None)
        if handler is None:
            printLogMessage(env, instance, status, category, message)
            return

        def text(b: bytes | None) -> str:
            return b.decode("utf-8", "replace") if b else ""

        handler(text(instance), int(status), text(category), text(message))

    @classmethod
    def callbacks(cls) -> fmi2CallbackFunctions:
        """The shared callback struct (created and registered with fmpy's proxy once)."""
        with cls._lock:
            if cls._callbacks is None:
                from fmpy.logging import addLoggerProxy

                cb = fmi2CallbackFunctions()
                cb.logger = fmi2CallbackLoggerTYPE(cls._log)
                cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
                cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
                addLoggerProxy(ctypes.byref(cb))
                cls._callbacks = cb
            return cls._callbacks

    @classmethod
    def set_handler(cls, handler: LogHandler | None) -> None:
        """Route this thread's messages to ``handler`` (``None``: print them)."""
        cls._local.handler = handler


class _Calls:
    """The FMI functions of one instance as used in the step loop, called as ``f(*args)``."""

    def __init__(self, slave: FMU2Slave | FMU2Model, mode: FmiCalls) -> None:
        if mode not in ("direct", "fmpy"):
            raise ValueError(f"unknown fmi_calls {mode!r}")
        self.slave = slave
        functions = getattr(slave, "_functions", None) if mode == "direct" else None
        if not isinstance(functions, dict):  # "fmpy", or not fmpy 0.3.x: its wrappers
            self.component: Any = slave.component
            self.get_real: Callable[..., int] = slave.fmi2GetReal
            self.set_real: Callable[..., int] = slave.fmi2SetReal
            # (Model Exchange has no fmi2DoStep: the master integrates, see model_exchange)
            self.do_step: Callable[..., int] = getattr(slave, "fmi2DoStep", _no_do_step)
            self.by_ref: Callable[[Any], Any] = lambda array: array
            self.count: Callable[[int], Any] = int
            return

        def address(name: str) -> int:
            return ctypes.cast(functions[name], ctypes.c_void_p).value or 0

        # Prototypes without argtypes: every argument is passed pre-converted.
        bare = ctypes.CFUNCTYPE(ctypes.c_int)
        self.component = ctypes.c_void_p(slave.component)
        self.get_real = bare(address("fmi2GetReal"))
        self.set_real = bare(address("fmi2SetReal"))
        step_t = ctypes.CFUNCTYPE(
            ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int
        )
        self.do_step = step_t(address("fmi2DoStep")) if "fmi2DoStep" in functions else _no_do_step
        self.by_ref = ctypes.byref
        self.count = ctypes.c_size_t


def _no_do_step(*args: Any) -> int:
    raise TypeError("a Model Exchange instance has no fmi2DoStep")


def _fail(role: str, function: str, status: int, t: float) -> None:
    """Raise fmpy's ``FMICallException`` for the failed call ``function`` of ``role``."""
    raise FMICallException(function=f"{role} {function} at t = {t:.9g} s", status=status)


def _check(status: int, function: str, role: str, t: float) -> None:
    """:func:`_fail` if ``status`` is worse than ``fmi2Warning``."""
    if status > _FMI2_WARNING:
        _fail(role, function, status, t)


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
        return self[name] if name in self else default  # noqa: SIM401 (this is get)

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


def _open_side(
    side: _Side,
    start: float,
    stop: float | None,
    params: Mapping[str, ParamValue],
    capture_log: bool = False,
    interface: PlantInterface = "CoSimulation",
    call_logger: CallLogger | None = None,
) -> FMU2Slave | FMU2Model:
    """Instantiate ``side`` with ``interface``, set up the experiment and the start values,
    enter initialization mode (the caller sets inputs, then exits it)."""
    md = side.info.md
    cls: type[FMU2Slave] | type[FMU2Model]
    if interface == "CoSimulation":
        cls, desc = FMU2Slave, md.coSimulation
    else:
        cls, desc = FMU2Model, md.modelExchange
    logger = None
    if call_logger is not None:
        role = side.role

        def logger(message: str) -> None:
            call_logger(role, message)

    fmu = cls(
        guid=md.guid,
        unzipDirectory=side.unzipdir,
        modelIdentifier=desc.modelIdentifier,
        instanceName=side.role,
        fmiCallLogger=logger,
    )
    fmu.instantiate(callbacks=_LogDispatch.callbacks() if capture_log else None)
    side.slave = fmu
    fmu.setupExperiment(startTime=start, stopTime=stop)
    if params:
        apply_values(fmu, side.info, params)
    fmu.enterInitializationMode()
    return fmu


def _plant_interfaces(info: FmuInfo) -> tuple[PlantInterface, ...]:
    """The FMI interfaces an FMU offers (``CoSimulation`` first)."""
    md = info.md
    out: list[PlantInterface] = []
    if md.coSimulation is not None:
        out.append("CoSimulation")
    if md.modelExchange is not None:
        out.append("ModelExchange")
    return tuple(out)


def _resolve_interface(info: FmuInfo, requested: PlantInterface | None) -> PlantInterface:
    """``requested``, checked against the FMU; ``None``: Co-Simulation if offered, else
    Model Exchange."""
    offered = _plant_interfaces(info)
    if requested is None:
        return offered[0]
    if requested not in ("CoSimulation", "ModelExchange"):
        raise ValueError(f"unknown plant_interface {requested!r}")
    if requested not in offered:
        raise ValueError(
            f"{info.path.name} does not offer {requested} (it offers {', '.join(offered)})"
        )
    return requested


class ClosedLoopMaster:
    """Extracts the two FMUs once; each :meth:`run` instantiates fresh FMU instances.

    Use as a context manager (or call :meth:`close`) to delete the extracted directories.

    By default the plant's outputs ``phi .. dz`` feed the controller's inputs of the same
    names and the controller's ``U1..U4`` (or :meth:`run`'s ``control_outputs``) the plant's
    inputs of the same names. A plant with other names is wired by data, no adapter code:
    ``measurement_wiring`` ``{controller_input: plant_output}`` and ``control_wiring``
    ``{plant_input: controller_output}``.
    """

    def __init__(
        self,
        plant_fmu: str | Path | None = None,
        controller_fmu: str | Path | None = None,
        *,
        measurement_wiring: Mapping[str, str] | None = None,
        control_wiring: Mapping[str, str] | None = None,
    ) -> None:
        self.plant_path = paths.require(Path(plant_fmu or paths.plant_fmu()), "plant FMU")
        self.controller_path = paths.require(
            Path(controller_fmu or paths.controller_fmu()), "controller FMU"
        )
        self.plant_info = fmu_info(self.plant_path)
        self.controller_info = fmu_info(self.controller_path)
        wiring = dict(measurement_wiring or {n: n for n in MEASUREMENT_NAMES})
        self._measured_inputs = list(wiring)
        self._measured_outputs = list(wiring.values())
        self._control_wiring = dict(control_wiring) if control_wiring else None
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

        def need(info: FmuInfo, name: str, causality: str) -> None:
            var = info.variables.get(name)
            if var is None or var.causality != causality or var.type != "Real":
                problems.append(f"{info.path.name}: {name} must be a Real {causality}")

        for c_in, p_out in zip(self._measured_inputs, self._measured_outputs, strict=True):
            need(self.plant_info, p_out, "output")
            need(self.controller_info, c_in, "input")
        pairs = (
            self._control_wiring.items()
            if self._control_wiring
            else ((n, n) for n in CONTROL_NAMES)
        )
        for p_in, c_out in pairs:
            need(self.controller_info, c_out, "output")
            need(self.plant_info, p_in, "input")
        if problems:
            raise ValueError("FMU interface mismatch:\n  " + "\n  ".join(problems))

    def _default_experiment(self, key: str, fallback: float | None = None) -> float:
        """``key`` of the controller's ``DefaultExperiment``, else the plant's, else
        ``fallback`` (an FMU may declare none, e.g. the PythonFMUs)."""
        for info in (self.controller_info, self.plant_info):
            value = info.default_experiment[key]
            if value is not None:
                return value
        if fallback is None:
            raise ValueError(f"neither FMU declares a DefaultExperiment {key}: pass it")
        return fallback

    def default_record(self) -> list[str]:
        """All Real outputs of the plant, then all Real outputs of the controller."""
        return self.plant_info.names("output", "Real") + self.controller_info.names(
            "output", "Real"
        )

    def _resolve_record(
        self, record: Iterable[str] | None, forward: Sequence[str] = CONTROL_NAMES
    ) -> tuple[list[str], list[int], list[str], list[int]]:
        """Split the recorded names into plant and controller Real variables.

        The measurement comes first in the plant list and ``U1..U4`` first in the controller
        list (the loop passes prefixes of the record buffers as FMU inputs). A bare name is
        looked up in the plant's outputs, then the controller's outputs, then any variable of
        the plant, then of the controller; ``plant.NAME`` / ``controller.NAME`` force the side.
        """
        wanted = list(self.default_record() if record is None else record)
        p_names = list(self._measured_outputs)
        c_names = [*forward, *(n for n in CONTROL_NAMES if n not in forward)]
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
    def plant_interfaces(self) -> tuple[PlantInterface, ...]:
        """The FMI interfaces the plant FMU offers (``CoSimulation`` first)."""
        return _plant_interfaces(self.plant_info)

    def resolve_plant_interface(self, requested: PlantInterface | None = None) -> PlantInterface:
        """``requested``, checked against the plant FMU; ``None``: Co-Simulation if the plant
        offers it, else Model Exchange."""
        return _resolve_interface(self.plant_info, requested)

    def _open(
        self,
        side: _Side,
        start: float,
        stop: float | None,
        params: Mapping[str, ParamValue],
        capture_log: bool = False,
        interface: PlantInterface = "CoSimulation",
        call_logger: CallLogger | None = None,
    ) -> FMU2Slave | FMU2Model:
        """Instantiate ``side``, set up the experiment and the start values, enter
        initialization mode (the caller sets inputs, then exits it)."""
        return _open_side(side, start, stop, params, capture_log, interface, call_logger)

    def _instantiate(
        self,
        side: _Side,
        start: float,
        stop: float | None,
        params: Mapping[str, ParamValue],
        capture_log: bool = False,
    ) -> FMU2Slave:
        """A Co-Simulation instance, initialized with no input set (the benchmark's replay)."""
        slave = self._open(side, start, stop, params, capture_log)
        slave.exitInitializationMode()
        return slave  # type: ignore[return-value]

    def run(
        self,
        *,
        step: float | None = None,
        stop: float | None = None,
        start: float | None = None,
        plant_params: Mapping[str, ParamValue] | None = None,
        controller_params: Mapping[str, ParamValue] | None = None,
        record: Sequence[str] | None = None,
        order: Order = "gauss-seidel",
        initial_inputs: InitialInputs = "exchange",
        progress: bool | None = None,
        fmpy_ssp_compat: bool = False,
        measurement_transform: MeasurementTransform | None = None,
        control_transform: ControlTransform | None = None,
        control_outputs: Sequence[str] | None = None,
        on_log: LogHandler | None = None,
        fmi_calls: FmiCalls = "direct",
        plant_interface: PlantInterface | None = None,
        solver: Solver = "cvode",
        solver_step: float | None = None,
        relative_tolerance: float = 1e-8,
        event_tolerance: float = EVENT_TIME_TOLERANCE,
        fmi_call_logger: CallLogger | None = None,
    ) -> CoSimResult:
        """Run the closed loop from ``start`` to ``stop`` with communication step ``step``.

        Parameters
        ----------
        step, stop, start
            default: the controller FMU's ``DefaultExperiment`` (the paper's 20 s at 1 ms).
        plant_params, controller_params
            start values set before initialisation (name -> value; the FMI type is taken from
            the model description, e.g. ``{"mode": 0, "dist_enabled": False}``).
        record
            names of Real variables to record (default: all Real outputs of both FMUs). The
            measurement and ``U1..U4`` are always recorded.
        order
            ``"gauss-seidel"`` or ``"jacobi"`` (see the module docstring).
        initial_inputs
            ``"exchange"`` (default): in initialization mode (after both
            ``fmi2EnterInitializationMode``, before ``fmi2ExitInitializationMode``) the plant's
            initial measurement is set into the controller and the controller's initial
            ``U`` into the plant, repeated until the measurement no longer changes (once
            here: it does not depend on ``U``); ``"start"``: the FMUs' start values;
            ``"zero"``: every connected input set to 0 after initialization.
        progress
            show a tqdm bar; ``None`` shows it for runs of 20 000 steps or more on a terminal.
        fmpy_ssp_compat
            reproduce ``fmpy.ssp.simulate_ssp`` exactly: Jacobi order, zero initial inputs and
            the time accumulated as ``t += step``.
        control_outputs
            the controller outputs the plant receives, on its inputs of the same names
            (default ``U1..U4``): ``rotor_cmd1..4`` wires a controller with an actuator stage
            to a rotor-level plant by name.
        control_transform
            ``(names, f)``: the plant's inputs ``names`` receive ``f(t, u)`` of the
            controller's ``U1..U4`` (a read-only view) instead of ``U1..U4``; ``U1..U4`` are
            still recorded as the controller output them.
        measurement_transform
            ``f(t, x) -> x_seen`` applied to the measurement ``x(t)`` (a read-only view of the
            eight plant outputs) each time it is set into the controller, e.g.
            :func:`gaussian_noise`. The recorded plant outputs stay the true ones. Not applied
            to the zero inputs of ``initial_inputs="zero"``.
        on_log
            receives every log message of both FMUs during the run as
            ``(instance_name, status, category, message)`` (``instance_name`` is ``plant`` or
            ``controller``); by default fmpy prints them.
        fmi_calls
            ``"direct"`` (default): the step loop calls the FMUs' C functions through ctypes
            prototypes with pre-converted arguments; ``"fmpy"``: through fmpy's wrappers.
            Both raise fmpy's ``FMICallException`` for a status worse than ``fmi2Warning``.
        plant_interface
            ``"CoSimulation"`` or ``"ModelExchange"``; ``None`` (default): Co-Simulation if
            the plant FMU offers it, else Model Exchange. The controller is always
            Co-Simulation.
        solver
            Model Exchange plant only: ``"cvode"`` (fmpy's CVode, default) or ``"rk4"`` (fixed
            step), see :mod:`ndosmc_sim.model_exchange`.
        solver_step
            ``"rk4"``: the largest step (default: the communication step); ``"cvode"``: its
            ``maxStep`` (default: none but the communication step).
        relative_tolerance
            ``"cvode"``: its relative tolerance (default 1e-8; the absolute one is it times
            the states' nominal values). CVode restarts at every communication point (the
            held inputs jump), so 1e-6 already costs some 1e-6 rad on the angles over 1.5 s.
        event_tolerance
            time events within this distance (s) of a communication or grid point are taken
            at that point (default 1 ns, see
            :data:`ndosmc_sim.model_exchange.EVENT_TIME_TOLERANCE`).
        fmi_call_logger
            ``f(instance_name, message)`` receives fmpy's log of every FMI call made through
            its wrappers: instantiation, initialization and the initial exchange always, the
            step loop with ``fmi_calls="fmpy"``.
        """
        if step is None:
            step = self._default_experiment("stepSize")
        if stop is None:
            stop = self._default_experiment("stopTime")
        if start is None:
            start = self._default_experiment("startTime", 0.0)
        if fmpy_ssp_compat:
            order, initial_inputs = "jacobi", "zero"
        if order not in ("gauss-seidel", "jacobi"):
            raise ValueError(f"unknown order {order!r}")
        if initial_inputs not in ("exchange", "start", "zero"):
            raise ValueError(f"unknown initial_inputs {initial_inputs!r}")
        if fmi_calls not in ("direct", "fmpy"):
            raise ValueError(f"unknown fmi_calls {fmi_calls!r}")
        interface = self.resolve_plant_interface(plant_interface)
        me = interface == "ModelExchange"
        if me and solver not in ("cvode", "rk4"):
            raise ValueError(f"unknown solver {solver!r} (cvode or rk4)")
        times, steps = _time_grid(start, stop, step, accumulate=fmpy_ssp_compat)
        n_steps = len(times) - 1

        if self._control_wiring:
            forward = list(self._control_wiring.values())
        else:
            forward = list(control_outputs) if control_outputs else list(CONTROL_NAMES)
        p_names, p_vrs, c_names, c_vrs = self._resolve_record(record, forward)
        n_p, n_c = len(p_names), len(c_names)
        n_meas, n_u = len(self._measured_outputs), len(forward)
        c_in_vrs = [self.controller_info.vr(n) for n in self._measured_inputs]
        if self._control_wiring:
            plant_input_names = list(self._control_wiring)
        else:
            plant_input_names = list(control_transform[0]) if control_transform else forward
        p_in_vrs = [self.plant_info.vr(n) for n in plant_input_names]

        vr_t = ctypes.c_uint32
        p_vr_arr = (vr_t * n_p)(*p_vrs)
        c_vr_arr = (vr_t * n_c)(*c_vrs)
        c_in_arr = (vr_t * n_meas)(*c_in_vrs)
        n_pin = len(p_in_vrs)
        p_in_arr = (vr_t * n_pin)(*p_in_vrs)
        p_meas_arr = (vr_t * n_meas)(*p_vrs[:n_meas])
        # One row buffer; the plant part starts with the measurement, the controller part
        # with U1..U4, so these prefixes are passed to setReal without copying.
        row = (ctypes.c_double * (n_p + n_c))()
        p_buf = (ctypes.c_double * n_p).from_buffer(row, 0)
        c_buf = (ctypes.c_double * n_c).from_buffer(row, 8 * n_p)
        meas = (ctypes.c_double * n_meas).from_buffer(row, 0)
        u = (ctypes.c_double * n_u).from_buffer(row, 8 * n_p)
        zeros_meas = (ctypes.c_double * n_meas)()
        zeros_u = (ctypes.c_double * n_pin)()
        row_np = np.ctypeslib.as_array(row)
        # What the plant receives: the controller's U itself, or the transform's values.
        mix = control_transform[1] if control_transform else None
        pin = (ctypes.c_double * n_pin)() if mix is not None else u
        pin_np = np.ctypeslib.as_array(pin)
        u_view = np.ctypeslib.as_array(u).view()
        u_view.flags.writeable = False

        def mixed(t: float) -> None:
            if mix is not None:
                pin_np[:] = mix(t, u_view)

        # The measurement the controller receives: the plant's outputs, or a transformed copy.
        transform = measurement_transform
        seen = (ctypes.c_double * n_meas)() if transform is not None else meas
        seen_np = np.ctypeslib.as_array(seen)
        true_view = np.ctypeslib.as_array(meas).view()
        true_view.flags.writeable = False

        data = np.empty((n_steps + 1, n_p + n_c))
        plant = _Side("plant", self.plant_info, self._plant_dir)
        ctrl = _Side("controller", self.controller_info, self._controller_dir)
        bar = None
        capture = on_log is not None
        if capture:
            _LogDispatch.set_handler(on_log)
        try:
            stop_time = None if fmpy_ssp_compat else stop  # fmpy.ssp sets no stop time
            p = self._open(
                plant, start, stop_time, plant_params or {}, capture, interface, fmi_call_logger
            )
            c = self._open(
                ctrl,
                start,
                stop_time,
                controller_params or {},
                capture,
                call_logger=fmi_call_logger,
            )
            pf, cf = _Calls(p, fmi_calls), _Calls(c, fmi_calls)
            pc, cc = pf.component, cf.component
            p_get, p_set, p_step = pf.get_real, pf.set_real, pf.do_step
            c_get, c_set, c_step = cf.get_real, cf.set_real, cf.do_step
            # Pre-converted arguments: value-reference arrays, buffers and counts.
            ref, cnt = pf.by_ref, pf.count
            p_vr_a, c_vr_a, c_in_a, p_in_a = (
                ref(p_vr_arr),
                ref(c_vr_arr),
                ref(c_in_arr),
                ref(p_in_arr),
            )
            p_buf_a, c_buf_a, seen_a, u_a = ref(p_buf), ref(c_buf), ref(seen), ref(pin)
            n_p_a, n_c_a, n_meas_a, n_u_a = cnt(n_p), cnt(n_c), cnt(n_meas), cnt(n_pin)
            get_p, set_c = "fmi2GetReal", "fmi2SetReal"  # for the error messages

            # Initialization mode: the initial exchange (fmpy's wrappers, so that
            # fmi_call_logger sees it), until the measurement is a fixed point.
            t0 = times[0]
            if initial_inputs == "exchange":
                p.fmi2GetReal(p.component, p_meas_arr, n_meas, meas)
                for _ in range(_INIT_ITERATIONS):
                    x_set = bytes(meas)
                    if transform is not None:
                        seen_np[:] = transform(t0, true_view)
                    c.fmi2SetReal(c.component, c_in_arr, n_meas, seen)
                    c.fmi2GetReal(c.component, c_vr_arr, n_c, c_buf)
                    mixed(t0)
                    p.fmi2SetReal(p.component, p_in_arr, n_pin, pin)
                    p.fmi2GetReal(p.component, p_meas_arr, n_meas, meas)
                    if bytes(meas) == x_set:
                        break
            p.exitInitializationMode()
            c.exitInitializationMode()
            stepper = None
            if me:
                md = self.plant_info.md
                stepper = ModelExchangeStepper(
                    p,  # type: ignore[arg-type]
                    int(md.numberOfContinuousStates),
                    int(md.numberOfEventIndicators or 0),
                    solver=solver,
                    step=solver_step,
                    relative_tolerance=relative_tolerance,
                    event_tolerance=event_tolerance,
                    inputs=pin,
                    fmi_calls=fmi_calls,
                )
                stepper.initial_event_iteration(t0)
                p_step = stepper.do_step

            # the initialized FMUs' values at t_0
            _check(p_get(pc, p_vr_a, n_p_a, p_buf_a), get_p, "plant", t0)
            if initial_inputs == "exchange":
                u_set = bytes(u)
                _check(c_get(cc, c_vr_a, n_c_a, c_buf_a), get_p, "controller", t0)
                if bytes(u) != u_set:  # (not with these FMUs) initialization changed U(t_0)
                    mixed(t0)
                    _check(p_set(pc, p_in_a, n_u_a, u_a), set_c, "plant", t0)
            elif initial_inputs == "zero":
                c.fmi2SetReal(c.component, c_in_arr, n_meas, zeros_meas)
                p.fmi2SetReal(p.component, p_in_arr, n_pin, zeros_u)
                _check(c_get(cc, c_vr_a, n_c_a, c_buf_a), get_p, "controller", t0)
                ctypes.memmove(pin, zeros_u, 8 * n_pin)
            else:
                _check(c_get(cc, c_vr_a, n_c_a, c_buf_a), get_p, "controller", t0)
                # the plant's own start values of U
                _check(p_get(pc, p_in_a, n_u_a, u_a), get_p, "plant", t0)

            if progress is None:
                progress = n_steps >= 20000 and sys.stderr.isatty()
            if progress:
                from tqdm import tqdm

                bar = tqdm(total=n_steps, unit="step", desc=f"closed loop ({order})")
            chunk = max(1, n_steps // 100)
            jacobi = order == "jacobi"
            first = True
            ok = _FMI2_WARNING
            for k in range(n_steps):
                t = times[k]
                h = steps[k]
                if jacobi:
                    if not first:
                        if transform is not None:
                            seen_np[:] = transform(t, true_view)
                        mixed(t)
                        if (st := p_set(pc, p_in_a, n_u_a, u_a)) > ok:
                            _fail("plant", "fmi2SetReal", st, t)
                        if (st := c_set(cc, c_in_a, n_meas_a, seen_a)) > ok:
                            _fail("controller", "fmi2SetReal", st, t)
                    first = False
                    data[k] = row_np
                    if (st := p_step(pc, t, h, 1)) > ok:
                        _fail("plant", "fmi2DoStep", st, t)
                    if (st := c_step(cc, t, h, 1)) > ok:
                        _fail("controller", "fmi2DoStep", st, t)
                    if (st := p_get(pc, p_vr_a, n_p_a, p_buf_a)) > ok:
                        _fail("plant", "fmi2GetReal", st, t + h)
                    if (st := c_get(cc, c_vr_a, n_c_a, c_buf_a)) > ok:
                        _fail("controller", "fmi2GetReal", st, t + h)
                else:
                    if transform is not None:
                        seen_np[:] = transform(t, true_view)
                    if (st := c_set(cc, c_in_a, n_meas_a, seen_a)) > ok:
                        _fail("controller", "fmi2SetReal", st, t)
                    if (st := c_get(cc, c_vr_a, n_c_a, c_buf_a)) > ok:
                        _fail("controller", "fmi2GetReal", st, t)
                    mixed(t)
                    if (st := p_set(pc, p_in_a, n_u_a, u_a)) > ok:
                        _fail("plant", "fmi2SetReal", st, t)
                    data[k] = row_np
                    if (st := p_step(pc, t, h, 1)) > ok:
                        _fail("plant", "fmi2DoStep", st, t)
                    if (st := c_step(cc, t, h, 1)) > ok:
                        _fail("controller", "fmi2DoStep", st, t)
                    if (st := p_get(pc, p_vr_a, n_p_a, p_buf_a)) > ok:
                        _fail("plant", "fmi2GetReal", st, t + h)
                if bar is not None and (k + 1) % chunk == 0:
                    bar.update(chunk)
            # last communication point
            if not jacobi:
                if transform is not None:
                    seen_np[:] = transform(times[n_steps], true_view)
                _check(c_set(cc, c_in_a, n_meas_a, seen_a), set_c, "controller", times[-1])
                _check(c_get(cc, c_vr_a, n_c_a, c_buf_a), get_p, "controller", times[-1])
            data[n_steps] = row_np
            for s in (p, c):
                s.terminate()
            if stepper is not None:
                solver_stats = stepper.stats.as_dict()
                stepper.close()
        finally:
            if capture:
                _LogDispatch.set_handler(None)
            if bar is not None:
                bar.close()
            for side in (plant, ctrl):
                if side.slave is not None:
                    side.slave.freeInstance()
        columns = self._column_names(p_names, c_names)
        meta: dict[str, Any] = {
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
            "plant_interface": interface,
        }
        if me:
            meta.update(
                solver=solver,
                solver_step=solver_step,
                relative_tolerance=relative_tolerance if solver == "cvode" else None,
                event_tolerance=event_tolerance,
                solver_stats=solver_stats,
            )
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


def simulate_open_loop(
    plant_fmu: str | Path,
    inputs: Mapping[str, float],
    *,
    step: float | None = None,
    stop: float | None = None,
    start: float | None = None,
    plant_params: Mapping[str, ParamValue] | None = None,
    record: Sequence[str] | None = None,
    plant_interface: PlantInterface | None = None,
    solver: Solver = "cvode",
    solver_step: float | None = None,
    relative_tolerance: float = 1e-8,
    event_tolerance: float = EVENT_TIME_TOLERANCE,
) -> CoSimResult:
    """One plant FMU alone, its ``inputs`` (name -> value) held constant, hosted as the closed
    loop hosts its plant: Co-Simulation ``fmi2DoStep``, or Model Exchange integrated by the
    master's CVode or event-aligned RK4 (:mod:`ndosmc_sim.model_exchange`), on the same
    communication grid. The inputs are set in initialization mode. Any plant will do, whatever
    its variable names (e.g. the third-party ``NedQuadX`` with ``pwm_1..4``).

    ``record``: Real variables to record (default: every Real output). Row 0 is ``start``;
    ``step``, ``stop``, ``start`` default to the FMU's ``DefaultExperiment``.
    """
    path = paths.require(Path(plant_fmu), "plant FMU")
    info = fmu_info(path)
    interface = _resolve_interface(info, plant_interface)
    experiment = info.default_experiment

    def default(value: float | None, key: str, fallback: float | None = None) -> float:
        if value is not None:
            return value
        found = experiment[key] if experiment[key] is not None else fallback
        if found is None:
            raise ValueError(f"{path.name} declares no DefaultExperiment {key}: pass it")
        return found

    step = default(step, "stepSize")
    stop = default(stop, "stopTime")
    start = default(start, "startTime", 0.0)
    times, steps = _time_grid(start, stop, step, accumulate=False)
    names = list(record) if record is not None else info.names("output", "Real")
    vr_t, dbl = ctypes.c_uint32, ctypes.c_double
    out_vrs = (vr_t * len(names))(*(info.vr(n) for n in names))
    out = (dbl * len(names))()
    in_names = list(inputs)
    in_vrs = (vr_t * len(in_names))(*(info.vr(n) for n in in_names))
    held = (dbl * len(in_names))(*(float(inputs[n]) for n in in_names))
    data = np.empty((len(times), len(names)))
    side = _Side("plant", info, extract(str(path)))
    stepper = None
    try:
        fmu = _open_side(side, start, stop, plant_params or {}, interface=interface)
        fmu.fmi2SetReal(fmu.component, in_vrs, len(in_names), held)
        fmu.exitInitializationMode()
        do_step: Callable[..., int] = getattr(fmu, "fmi2DoStep", _no_do_step)
        if interface == "ModelExchange":
            stepper = ModelExchangeStepper(
                fmu,  # type: ignore[arg-type]
                int(info.md.numberOfContinuousStates),
                int(info.md.numberOfEventIndicators or 0),
                solver=solver,
                step=solver_step,
                relative_tolerance=relative_tolerance,
                event_tolerance=event_tolerance,
                inputs=held,
                fmi_calls="fmpy",
            )
            stepper.initial_event_iteration(times[0])
            do_step = stepper.do_step
        fmu.fmi2GetReal(fmu.component, out_vrs, len(names), out)
        data[0] = out
        for k, (t, h) in enumerate(zip(times[:-1], steps, strict=True)):
            _check(do_step(fmu.component, t, h, 1), "fmi2DoStep", "plant", t)
            fmu.fmi2GetReal(fmu.component, out_vrs, len(names), out)
            data[k + 1] = out
        fmu.terminate()
        meta: dict[str, Any] = {
            "runner": "ndosmc master (open loop)",
            "plant_fmu": str(path),
            "plant_interface": interface,
            "step": step,
            "start": start,
            "stop": stop,
            "inputs": dict(inputs),
            "plant_params": dict(plant_params or {}),
        }
        if stepper is not None:
            meta.update(solver=solver, solver_stats=stepper.stats.as_dict())
    finally:
        if stepper is not None:
            stepper.close()
        if side.slave is not None:
            side.slave.freeInstance()
        shutil.rmtree(side.unzipdir, ignore_errors=True)
    return CoSimResult(np.asarray(times, dtype=float), data, names, meta)
