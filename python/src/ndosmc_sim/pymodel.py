"""The plant and the NDOSMC controller in plain Python/NumPy: a port of the Rust FMUs.

A stand-alone module (it imports only ``math`` and ``numpy``) so that it can be bundled as
is into the PythonFMU packages of :mod:`ndosmc_sim.pyfmu`; :mod:`ndosmc_sim.bench` uses it
as the "plain Python" baseline of the closed loop. That is its only purpose.

It holds no parameter value: the caller passes every start value and the enumeration items
as the FMUs declare them (:func:`ndosmc_sim.metadata.port_metadata`, or the
``fmu_metadata.json`` generated from the model descriptions when the PythonFMUs are built).
It reads every parameter of both FMUs (:data:`PLANT_PARAMETERS`, :data:`CONTROLLER_PARAMETERS`;
a test checks both lists against the model descriptions) and refuses what it does not
implement: ``use_external_reference = true`` (``NotImplementedError``: the port's raw
reference is the paper's), the plant's real-vehicle parameters and the controller's
measurement and actuator stages (frame, rotor-level actuation, motor time constants) off their
start values (``ValueError``), an enumeration value or item it does not know, a missing or an
unknown parameter (``KeyError``).

Drift tests (tests/python/test_bench.py) compare it with the Rust FMUs driven by the
project's master, to 1e-9 on all 24 signals, on short scenarios exercising each branch: the
three modes, both switching laws, Gauss-Seidel and Jacobi order (the latter with and without
the prediction of stale samples), both output timings, a known measurement delay, the
loop-bandwidth caps (default latency margin and none), the matched-disturbance observer and
the ``d_hat'`` feed-forward (on and off), the reference shaper (on and off, and its limits),
matched disturbances, ``omega_r``, the smooth start and a ``max_step`` other than the default.
In practice the agreement is bit for bit.

It follows ``src/physics`` and ``src/control`` operation for operation (same formulas, same
order of floating-point operations, ``math`` for the transcendental functions, which are the
C library's as in Rust), so that it reproduces the FMUs' trajectory to round-off:

- plant (docs/MODEL.md): RK4 with ``n = ceil(h / max_step * (1 - 1e-9))`` equal sub-steps per
  communication step (a step size computed by the master one ulp above a multiple of
  ``max_step`` takes one sub-step more, as in the FMU), inputs held, disturbance and
  time-varying airframe evaluated at the RK stage times, a sub-step split at the disturbance
  onset;
- controller: the reference shaper (``reference_shaper``: value, rate and acceleration
  within limits, from the initial state, acceleration held over a step; the nominal model
  then tracks the shaped reference, extrapolated to second order within the step), the
  nominal closed loop solved in closed form per channel (``s' = -k s - eta sw(s)``,
  ``e' = -c e + s``, with exact sliding for ``sgn``), the unbiased sampled disturbance
  observer, the matched-disturbance observer (``matched_observer_gain``, from the mean applied
  command over each sample interval) and the filtered ``d_hat'`` feed-forward (both in mode
  ndosmc only, both within half the loop bandwidth), the gain-scheduled actual-system SMC
  (boundary layer with slope floor, or ``sgn``; the surface slope within a third of the loop
  bandwidth of :func:`loop_bandwidth`, the reaching gains within the sampled-loop cap and
  two thirds of that bandwidth; ``latency_margin``; the actuator lag is 0 as in the FMU with
  generalised outputs), the three modes, and the sampling semantics of the FMU (a sample is
  consumed when it differs bitwise from the last one, at a step or, with ``output_timing =
  feedthrough`` and before the first step, on a read; a sample taken in at the latest step is
  predicted forward over its age, plus ``measurement_delay``, with the commands applied over
  those intervals and the matched estimate).

State vectors are NumPy arrays ``[phi, dphi, theta, dtheta, psi, dpsi, z, dz]``; per-channel
quantities are NumPy arrays of length 4 (roll, pitch, yaw, altitude). Scalars that the
equations need one by one (rates, angles) are taken out as Python floats once per evaluation.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "CONTROLLER_ACTUATOR_PARAMETERS",
    "CONTROLLER_PARAMETERS",
    "ENUMERATION_ITEMS",
    "PLANT_PARAMETERS",
    "PLANT_REAL_VEHICLE_PARAMETERS",
    "REFUSED_ITEMS",
    "ControlOutput",
    "NdoSmcModel",
    "PlantModel",
    "paper_reference",
    "simulate",
]

N_STATES = 8
MIN_THRUST_PROJECTION = 1e-6
MAX_SUBSTEPS = 10_000_000
SUBSTEP_TOLERANCE = 1e-9
TIME_TOLERANCE = 1e-9
DIVERGENCE_LIMIT = 1e12
STATE_NAMES = ("phi", "dphi", "theta", "dtheta", "psi", "dpsi", "z", "dz")

#: The Quadrotor FMU's parameters the port reads (all of them; a test checks the list against
#: the model description). Their values are not kept here: the caller passes them, normally
#: every start value of the model description (:func:`ndosmc_sim.metadata.port_metadata`).
PLANT_PARAMETERS: tuple[str, ...] = (
    *("m", "g", "Jr", "Ixx", "Iyy", "Izz", "l", "omega_r"),
    *(f"{n}0" for n in STATE_NAMES),
    *("dist_enabled", "dist_onset", "dist_omega", "dist_smooth_start"),
    *(f"d_amp{i}" for i in range(1, 5)),
    *(f"d_matched_amp{i}" for i in range(1, 5)),
    "inertia_enabled",
    *(f"alpha{i}" for i in range(1, 5)),
    *("inertia_omega", "max_step"),
)

#: The Quadrotor FMU's real-vehicle parameters (horizontal start, rotor-level actuation,
#: frames, sensors, fault). The port covers the paper's configuration only: it accepts these
#: at the values the caller passes as the FMU's start values and refuses any other value
#: (raises ``ValueError``), so the benchmark's baseline never silently computes something else.
PLANT_REAL_VEHICLE_PARAMETERS: tuple[str, ...] = (
    *("x0", "dx0", "y0", "dy0", "rigid_body", "actuation", "layout"),
    *(f"rotor_arm{i}" for i in range(1, 5)),
    *(f"rotor_spin{i}" for i in range(1, 5)),
    *("thrust_factor", "drag_factor", "rotor_speed_min", "rotor_speed_max", "pwm_min"),
    *("pwm_max", "motor_tau_up", "motor_tau_down", "fault_rotor", "fault_fraction"),
    *("fault_time", "frame", "sample_period", "sample_latency", "noise_seed", "noise_angles"),
    *("noise_rates", "noise_position", "noise_velocity", "noise_specific_force"),
)

_SHAPER = ("shaper_frequency", "shaper_rate_max", "shaper_accel_max")
_GAINS = (
    *("c", "k", "eta", "lambda", "h", "boundary", "nominal_boundary", "max_switching_slope"),
    *("rho", "observer_error_bound", "mismatched_bound", "matched_bound", "epsilon"),
)
#: The NdoSmcController FMU's parameters the port reads (all of them).
CONTROLLER_PARAMETERS: tuple[str, ...] = (
    *("mode", "switching", "use_external_reference", "predict_stale_samples", "output_timing"),
    *("measurement_delay", "latency_margin", "matched_observer_gain", "reference_shaper"),
    *("noise_rate_limit", "plant_identification", "estimate_lead"),
    *(f"{g}{i}" for g in _SHAPER for i in range(1, 5)),
    *(f"{g}{i}" for g in _GAINS for i in range(1, 5)),
    *("m", "g", "Jr", "Ixx", "Iyy", "Izz", "l", "omega_r", "sampled_gain_limit"),
)
#: The NdoSmcController FMU's measurement- and actuator-stage parameters: the port covers the
#: paper's z-up measurement and generalised outputs with eq. 6's moments ``l*U`` only, accepts
#: these at the caller's start values and refuses any other value (e.g. ``moment_model =
#: rigid_body``, the exact rigid-body moments of ``control::moments``). (With generalised
#: outputs the FMU's ``actuator_lag`` of the loop-bandwidth rule is 0, which is what the port
#: uses.)
CONTROLLER_ACTUATOR_PARAMETERS: tuple[str, ...] = (
    *("frame", "actuation", "layout", "moment_model"),
    *(f"rotor_arm{i}" for i in range(1, 5)),
    *(f"rotor_spin{i}" for i in range(1, 5)),
    *("thrust_factor", "drag_factor", "rotor_speed_min", "rotor_speed_max", "pwm_min"),
    *("pwm_max", "motor_tau_up", "motor_tau_down", "motor_tau_target", "thrust_floor"),
    *("attitude_input", "rate_input", "velocity_input"),
)

#: Enumeration-typed controller parameters and the item names the port implements; the values
#: of the items are the caller's (the model description's TypeDefinitions).
ENUMERATION_ITEMS: dict[str, tuple[str, ...]] = {
    "mode": ("traditional_smc", "gain_scheduled_smc", "ndosmc"),
    "switching": ("sign", "boundary_layer"),
    "output_timing": ("predicted", "feedthrough"),
}
#: Enumeration items of the FMU the port does not implement (refused with
#: ``NotImplementedError``): the PID baseline is plain Rust (``control::cascade``) only.
REFUSED_ITEMS: dict[str, tuple[str, ...]] = {"mode": ("pid",)}

#: How many applied commands the controller remembers for its prediction (APPLIED_HISTORY).
APPLIED_HISTORY = 64


def _complete(
    names: tuple[str, ...], values: Mapping[str, Any], overrides: Mapping[str, Any] | None
) -> dict[str, Any]:
    """``values`` (every name of ``names``) with ``overrides`` applied; ``KeyError`` for a
    missing or an unknown name."""
    missing = [n for n in names if n not in values]
    if missing:
        raise KeyError(f"parameters missing (pass the FMU's start values): {missing}")
    out = {n: values[n] for n in names}
    extra = [n for n in values if n not in out]
    if extra:
        raise KeyError(f"parameters the port does not cover: {extra}")
    return _merged(out, overrides)


def _merged(defaults: Mapping[str, Any], values: Mapping[str, Any] | None) -> dict[str, Any]:
    out = dict(defaults)
    for name, value in (values or {}).items():
        if name not in out:
            raise KeyError(f"unknown parameter {name!r}")
        out[name] = value
    return out


def _channels(p: Mapping[str, Any], name: str) -> np.ndarray:
    return np.array([float(p[f"{name}{i}"]) for i in range(1, 5)])


def substeps(h: float, max_step: float, limit: int) -> int:
    """``ceil(h / max_step * (1 - 1e-9))`` with the guards of the Rust code (a step that exceeds a
    multiple of ``max_step`` only by rounding takes that multiple, as there)."""
    if not (max_step > 0.0 and math.isfinite(max_step) and math.isfinite(h) and h > 0.0):
        return 1
    n = math.ceil(h / max_step * (1.0 - SUBSTEP_TOLERANCE))
    return limit if n >= limit else max(n, 1)


# -- airframe ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Airframe:
    """Table 1 parameters with the derived drift and input coefficients."""

    m: float
    g: float
    jr: float
    ixx: float
    iyy: float
    izz: float
    l: float  # noqa: E741 (the paper's name)
    omega_r: float

    @classmethod
    def from_params(cls, p: Mapping[str, Any]) -> Airframe:
        """From FMU-style names ``m g Jr Ixx Iyy Izz l omega_r``."""
        return cls(*(float(p[n]) for n in ("m", "g", "Jr", "Ixx", "Iyy", "Izz", "l", "omega_r")))

    def drift_coefficients(self) -> tuple[float, float, float, float, float]:
        """``a1..a5``."""
        return (
            (self.iyy - self.izz) / self.ixx,
            self.jr / self.ixx,
            (self.izz - self.ixx) / self.iyy,
            self.jr / self.iyy,
            (self.ixx - self.iyy) / self.izz,
        )

    def input_coefficients(self) -> tuple[float, float, float, float]:
        """``b1..b4``."""
        return (self.l / self.ixx, self.l / self.iyy, self.l / self.izz, 1.0 / self.m)

    def is_physical(self) -> bool:
        """Finite, positive mass, inertias and arm."""
        values = (self.m, self.g, self.jr, self.ixx, self.iyy, self.izz, self.l, self.omega_r)
        return (
            all(math.isfinite(v) for v in values)
            and min(self.m, self.ixx, self.iyy, self.izz, self.l) > 0.0
        )

    def coefficients(self) -> tuple[float, ...]:
        """``(a1..a5, b1..b4, g, omega_r)`` for the hot loops."""
        return (*self.drift_coefficients(), *self.input_coefficients(), self.g, self.omega_r)


def _drift_gain(coef: tuple[float, ...], x: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """``F(x)`` and ``B(x)`` (unchecked) as length-4 arrays."""
    a1, a2, a3, a4, a5, b1, b2, b3, b4, g, wr = coef
    dphi, dtheta, dpsi = x[1], x[3], x[5]
    drift = np.array(
        [
            a1 * dtheta * dpsi - a2 * dtheta * wr,
            a3 * dphi * dpsi + a4 * dphi * wr,
            a5 * dphi * dtheta,
            -g,
        ]
    )
    gain = np.array([b1, b2, b3, b4 * math.cos(x[0]) * math.cos(x[2])])
    return drift, gain


def _checked_gain(coef: tuple[float, ...], x: list[float]) -> None:
    projection = math.cos(x[0]) * math.cos(x[2])
    if not abs(projection) >= MIN_THRUST_PROJECTION:
        raise ArithmeticError(f"thrust projection singular: cos(phi)*cos(theta) = {projection:e}")


def _rk4(f: Any, t0: float, t1: float, x: np.ndarray) -> np.ndarray:
    """One classical RK4 step of ``x' = f(t, x)`` from ``t0`` to ``t1``."""
    h = t1 - t0
    t_mid = t0 + 0.5 * h
    k1 = f(t0, x)
    k2 = f(t_mid, x + (0.5 * h) * k1)
    k3 = f(t_mid, x + (0.5 * h) * k2)
    k4 = f(t1, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


# -- plant ------------------------------------------------------------------------------------
class PlantModel:
    """The Quadrotor FMU's plant: state, disturbance profile (eq. 37), inertia variation (eq. 38).

    ``params``: every name of :data:`PLANT_PARAMETERS` (the FMU's start values), ``overrides``
    some of them changed.
    """

    def __init__(
        self, params: Mapping[str, Any], overrides: Mapping[str, Any] | None = None
    ) -> None:
        p = _complete(PLANT_PARAMETERS + PLANT_REAL_VEHICLE_PARAMETERS, params, overrides)
        changed = [n for n in PLANT_REAL_VEHICLE_PARAMETERS if p[n] != params[n]]
        if changed:
            raise ValueError(
                f"the NumPy port covers the paper's configuration only, not {changed} changed"
            )
        self.params = p
        self.airframe = Airframe.from_params(p)
        if not self.airframe.is_physical():
            raise ValueError("mass, inertias and arm length must be finite and positive")
        self.dist_enabled = bool(p["dist_enabled"])
        self.onset = float(p["dist_onset"])
        self.omega = float(p["dist_omega"])
        self.smooth = bool(p["dist_smooth_start"])
        self.amp = np.array([float(p[f"d_amp{i}"]) for i in range(1, 5)])
        self.matched_amp = np.array([float(p[f"d_matched_amp{i}"]) for i in range(1, 5)])
        self.has_matched = bool(np.any(self.matched_amp != 0.0))
        self.inertia_enabled = bool(p["inertia_enabled"])
        self.alpha = tuple(float(p[f"alpha{i}"]) for i in range(1, 5))
        self.inertia_omega = float(p["inertia_omega"])
        self.max_step = float(p["max_step"])
        self.state = np.array([float(p[f"{n}0"]) for n in STATE_NAMES])
        self.time = 0.0
        self.d_ext = np.zeros(4)
        self._nominal_coef = self.airframe.coefficients()
        self._coef_time = math.nan
        self._coef_cache = self._nominal_coef

    # time laws
    def is_active(self, t: float) -> bool:
        """Disturbance switched on at ``t``."""
        return self.dist_enabled and t >= self.onset

    def _envelope(self, t: float) -> float:
        origin = self.onset if self.smooth else 0.0
        return math.sin(self.omega * (t - origin))

    def mismatched(self, t: float) -> np.ndarray:
        """Applied mismatched disturbance ``d(t)`` (profile plus ``d_ext``)."""
        if not self.is_active(t):
            return np.zeros(4) + self.d_ext
        return self.amp * self._envelope(t) + self.d_ext

    def matched(self, t: float) -> np.ndarray:
        """Matched disturbance ``D(t)``."""
        if not self.is_active(t):
            return np.zeros(4)
        return self.matched_amp * self._envelope(t)

    def _coefficients_at(self, t: float) -> tuple[float, ...]:
        """Drift/input coefficients of the airframe at ``t`` (cached for the last ``t``: RK4
        asks for the mid-point twice and for a sub-step's end again as the next start)."""
        if not self.inertia_enabled:
            return self._nominal_coef
        if t == self._coef_time:
            return self._coef_cache
        a = self.airframe
        wave = math.sin(self.inertia_omega * t)
        al1, al2, al3, al4 = self.alpha
        ixx = a.ixx * (1.0 + 0.01 * al1 * wave)
        iyy = a.iyy * (1.0 + 0.01 * al2 * wave)
        izz = a.izz * (1.0 + 0.01 * al3 * wave)
        m = a.m * (1.0 + 0.01 * al4 * wave)
        self._coef_time = t
        self._coef_cache = (
            (iyy - izz) / ixx,
            a.jr / ixx,
            (izz - ixx) / iyy,
            a.jr / iyy,
            (ixx - iyy) / izz,
            a.l / ixx,
            a.l / iyy,
            a.l / izz,
            1.0 / m,
            a.g,
            a.omega_r,
        )
        return self._coef_cache

    def _one_sided_step(
        self, x: np.ndarray, t0: float, t1: float, u: np.ndarray, active: bool
    ) -> np.ndarray:
        amp, matched_amp, d_ext = self.amp, self.matched_amp, self.d_ext
        has_matched = self.has_matched
        u1, u2, u3, u4 = u.tolist()

        def rhs(t: float, state: np.ndarray) -> np.ndarray:
            a1, a2, a3, a4, a5, b1, b2, b3, b4, g, wr = self._coefficients_at(t)
            phi, dphi, theta, dtheta, _psi, dpsi, _z, dz = state.tolist()
            if active:
                env = self._envelope(t)
                d1, d2, d3, d4 = (amp * env + d_ext).tolist()
                m1, m2, m3, m4 = (matched_amp * env).tolist() if has_matched else (0.0,) * 4
            else:
                d1, d2, d3, d4 = d_ext.tolist()
                m1 = m2 = m3 = m4 = 0.0
            return np.array(
                [
                    dphi + d1,
                    a1 * dtheta * dpsi - a2 * dtheta * wr + b1 * u1 + m1,
                    dtheta + d2,
                    a3 * dphi * dpsi + a4 * dphi * wr + b2 * u2 + m2,
                    dpsi + d3,
                    a5 * dphi * dtheta + b3 * u3 + m3,
                    dz + d4,
                    -g + b4 * math.cos(phi) * math.cos(theta) * u4 + m4,
                ]
            )

        return _rk4(rhs, t0, t1, x)

    def advance(self, t: float, h: float, u: np.ndarray) -> None:
        """Advance the state from ``t`` over ``h`` with ``u`` held (``fmi2DoStep``).

        Raises ``FloatingPointError`` (the FMU's ``fmi2Discard``) when the state diverges;
        the state then stays at ``t``.
        """
        n = substeps(h, self.max_step, MAX_SUBSTEPS)
        x = self.state
        t_start = t
        onset, enabled = self.onset, self.dist_enabled
        for j in range(1, n + 1):
            t_end = t + h if j == n else t + h * (j / n)
            if enabled and t_start < onset < t_end:
                x = self._one_sided_step(x, t_start, onset, u, self.is_active(t_start))
                x = self._one_sided_step(x, onset, t_end, u, self.is_active(onset))
            else:
                x = self._one_sided_step(x, t_start, t_end, u, self.is_active(t_start))
            t_start = t_end
        bad = np.flatnonzero(~np.isfinite(x) | (np.abs(x) > DIVERGENCE_LIMIT))
        if bad.size:
            k = int(bad[0])
            raise FloatingPointError(
                f"the state diverged: {STATE_NAMES[k]} would be {x[k]} at t = {t + h} s"
            )
        self.state = x
        self.time = t + h


# -- controller -------------------------------------------------------------------------------
def paper_reference(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The paper's reference ``(value, rate, accel)`` at ``t`` (src/control/reference.rs)."""
    sin_t, cos_t = math.sin(t), math.cos(t)
    sin_slow, cos_slow = math.sin(0.15 * t), math.cos(0.15 * t)
    return (
        np.array([0.1 * cos_t, sin_slow, 0.2 * sin_t, 2.0]),
        np.array([-0.1 * sin_t, 0.15 * cos_slow, 0.2 * cos_t, 0.0]),
        np.array([-0.1 * cos_t, -0.0225 * sin_slow, -0.2 * sin_t, 0.0]),
    )


#: A reference model: ``None`` for the paper's reference, else ``(time, value, rate, accel)``, a
#: sample set at ``time`` and extrapolated to second order (``Reference::External``).
RefModel = tuple[float, np.ndarray, np.ndarray, np.ndarray] | None


def _reference_at(model: RefModel, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``Reference::at``: the paper's reference, or the sample extrapolated by ``t - time``."""
    if model is None:
        return paper_reference(t)
    time, value, rate, accel = model
    dt = t - time
    return value + dt * rate + 0.5 * dt * dt * accel, rate + dt * accel, accel


#: smc.rs UNKNOWN_GAIN_MARGIN; ndosmc.rs IDENTIFIED_GAIN_MARGIN, IDENTIFIED_LATENCY_MARGIN and
#: IDENTIFIED_NOISE_SHARE; NOISE_LAG_MAX
UNKNOWN_GAIN_MARGIN = 2.0
IDENTIFIED_GAIN_MARGIN = 1.25
IDENTIFIED_LATENCY_MARGIN = 0.5
IDENTIFIED_NOISE_SHARE = 0.25
NOISE_LAG_MAX = 0.25
#: observer.rs NOISE_START_PRODUCTS
NOISE_START_PRODUCTS = 16.0


def loop_bandwidth(
    step: float, latency_margin: float, actuator_lag: float, gain_margin: float
) -> float:
    """The actual-system loop's largest crossover (rad/s) for a communication step ``step``,
    ``latency_margin`` samples of unknown latency, a first-order actuator lag (s) and a plant
    loop gain up to ``gain_margin`` times the nominal one (src/control/smc.rs: the same cost,
    budget and bisection, so the same bits)."""
    delay = step * (0.5 + max(latency_margin, 0.0))
    tau = max(actuator_lag, 0.0)
    if not (math.isfinite(delay) and math.isfinite(tau)) or (delay <= 0.0 and tau <= 0.0):
        return math.inf
    budget = 0.85
    margin = gain_margin if gain_margin >= 1.0 else 1.0

    def cost(w: float) -> float:
        return margin * w * delay + math.atan(margin * w * tau)

    lo, hi = 0.0, 1.0
    while cost(hi) < budget:
        hi *= 2.0
        if hi > 1e9:
            return math.inf
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if cost(mid) < budget:
            lo = mid
        else:
            hi = mid
    return lo


def _clamp(x: float, lo: float, hi: float) -> float:
    """``f64::clamp`` (``lo <= hi``)."""
    if x < lo:
        return lo
    if x > hi:
        return hi
    return x


def _switch(boundary_layer: bool, sigma: np.ndarray, width: np.ndarray) -> np.ndarray:
    """``sat(sigma/width)`` where the law is the boundary layer and ``width > 0``, else ``sgn``."""
    if not boundary_layer:
        return np.sign(sigma)
    if width.all():  # the usual case: every width > 0 (validated >= 0)
        return np.minimum(np.maximum(sigma / width, -1.0), 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        sat = np.minimum(np.maximum(sigma / width, -1.0), 1.0)
    return np.where(width > 0.0, sat, np.sign(sigma))


@dataclass
class ObserverPoint:
    """A consumed sample and the estimate after it."""

    time: float
    sample: np.ndarray
    estimate: np.ndarray
    #: the position-noise estimate after the sample (observer.rs ``NoiseTrack``)
    noise: NoiseTrack


@dataclass(frozen=True)
class NoiseTrack:
    """``NoiseTrack`` of the four channels: the latest ``d_meas``, its change, how many were
    taken in, the averaged ``-D_k D_(k-1) / W`` (observer.rs: ``W`` weighs the three
    intervals, ``4/T^2`` at a fixed step) and the intervals of the latest two ``d_meas``."""

    measured: tuple[float, ...] = (0.0,) * 4
    change: tuple[float, ...] = (0.0,) * 4
    known: float = 0.0
    variance: tuple[float, ...] = (0.0,) * 4
    interval: float = 0.0
    interval_before: float = 0.0

    def sigma(self) -> list[float]:
        return [math.sqrt(max(v, 0.0)) for v in self.variance]

    def updated(self, measured: np.ndarray, interval: float) -> NoiseTrack:
        m = measured.tolist()
        if not all(math.isfinite(v) for v in m):
            # per channel in Rust: a non-finite d_meas leaves its channel unchanged; the
            # observer's sample check keeps d_meas finite, so the port keeps it simple
            return self
        change = list(self.change)
        variance = list(self.variance)
        if self.known >= 1.0:
            new_change = [m[i] - self.measured[i] for i in range(4)]
            if self.known >= 2.0:
                # the plain mean of the first products, then the window's average
                blend = max(-math.expm1(-interval / NOISE_WINDOW), 1.0 / (self.known - 1.0))
                before, oldest = self.interval, self.interval_before
                weight = 1.0 / (interval * before) + 2.0 / (before * before)
                weight += 1.0 / (before * oldest)
                for i in range(4):
                    product = -new_change[i] * self.change[i] / weight
                    v = variance[i] + blend * (product - variance[i])
                    if math.isfinite(v):  # an overflow leaves the estimate as it was
                        variance[i] = v
            change = new_change
        known = min(self.known + 1.0, NOISE_COUNT_MAX)
        return NoiseTrack(tuple(m), tuple(change), known, tuple(variance), interval, self.interval)


def _noise_limited(h: float, limit: float, sigma: float) -> float:
    """observer.rs ``noise_limited_gain``."""
    if limit > 0.0 and sigma > 0.0:
        return min(h, limit / sigma)
    return h


@dataclass
class ControlOutput:
    """What the controller outputs at one instant (the FMU's outputs)."""

    u: np.ndarray
    d_hat: np.ndarray
    reference: np.ndarray
    nominal: np.ndarray
    s: np.ndarray
    delta: np.ndarray
    gain: np.ndarray
    sample_age: float = 0.0


def _item(enumerations: Mapping[str, Mapping[str, int]], name: str, value: Any) -> str:
    """The item name of enumeration parameter ``name`` with value ``value`` (the values are the
    caller's); ``ValueError`` for a value or an item the port does not implement."""
    items = enumerations[name]
    by_value = {int(v): k for k, v in items.items()}
    item = by_value.get(int(value))
    if item is None:
        raise ValueError(f"{name} = {value!r} is none of {dict(items)}")
    if item not in ENUMERATION_ITEMS[name]:
        raise NotImplementedError(f"{name} = {item} is not covered by the port")
    return item


@dataclass
class _Config:
    mode: str
    boundary_layer: bool
    predict: bool
    c: np.ndarray
    k: np.ndarray
    eta: np.ndarray
    lam: np.ndarray
    h: np.ndarray
    boundary: np.ndarray
    nominal_boundary: np.ndarray
    max_slope: np.ndarray
    rho: np.ndarray
    observer_error: np.ndarray
    mismatched: np.ndarray
    matched: np.ndarray
    epsilon: np.ndarray
    airframe: Airframe
    sampled_gain_limit: float
    feedthrough: bool
    measurement_delay: float
    latency_margin: float
    matched_gain: float
    noise_rate_limit: float
    reference_shaper: bool
    plant_identification: bool
    estimate_lead: bool
    shaper_frequency: tuple[float, ...]
    shaper_rate_max: tuple[float, ...]
    shaper_accel_max: tuple[float, ...]
    #: the actuators' first-order lag of the loop-bandwidth rule: 0 with generalised outputs
    actuator_lag: float = 0.0
    coef: tuple[float, ...] = field(default=())


class NdoSmcModel:
    """The NdoSmcController FMU's controller (src/control/ndosmc.rs) with its sampling semantics.

    Use: :meth:`initialize`, then per communication step :meth:`set_measurement`,
    :meth:`output` at the step's start time, :meth:`advance` over the step.
    """

    def __init__(
        self,
        params: Mapping[str, Any],
        enumerations: Mapping[str, Mapping[str, int]],
        overrides: Mapping[str, Any] | None = None,
    ) -> None:
        p = _complete(CONTROLLER_PARAMETERS + CONTROLLER_ACTUATOR_PARAMETERS, params, overrides)
        changed = [n for n in CONTROLLER_ACTUATOR_PARAMETERS if p[n] != params[n]]
        if changed:
            raise ValueError(f"the NumPy port has no actuator stage, not {changed} changed")
        if p["use_external_reference"]:
            raise NotImplementedError("the port tracks the paper's reference only")
        mode = _item(enumerations, "mode", p["mode"])
        switching = _item(enumerations, "switching", p["switching"])
        cfg = _Config(
            mode=mode,
            boundary_layer=switching == "boundary_layer",
            predict=bool(p["predict_stale_samples"]),
            c=_channels(p, "c"),
            k=_channels(p, "k"),
            eta=_channels(p, "eta"),
            lam=_channels(p, "lambda"),
            h=_channels(p, "h"),
            boundary=_channels(p, "boundary"),
            nominal_boundary=_channels(p, "nominal_boundary"),
            max_slope=_channels(p, "max_switching_slope"),
            rho=_channels(p, "rho"),
            observer_error=_channels(p, "observer_error_bound"),
            mismatched=_channels(p, "mismatched_bound"),
            matched=_channels(p, "matched_bound"),
            epsilon=_channels(p, "epsilon"),
            airframe=Airframe.from_params(p),
            sampled_gain_limit=float(p["sampled_gain_limit"]),
            feedthrough=_item(enumerations, "output_timing", p["output_timing"]) == "feedthrough",
            measurement_delay=float(p["measurement_delay"]),
            latency_margin=float(p["latency_margin"]),
            matched_gain=float(p["matched_observer_gain"]),
            noise_rate_limit=float(p["noise_rate_limit"]),
            reference_shaper=bool(p["reference_shaper"]),
            plant_identification=bool(p["plant_identification"]),
            estimate_lead=bool(p["estimate_lead"]),
            shaper_frequency=tuple(_channels(p, "shaper_frequency").tolist()),
            shaper_rate_max=tuple(_channels(p, "shaper_rate_max").tolist()),
            shaper_accel_max=tuple(_channels(p, "shaper_accel_max").tolist()),
        )
        cfg.coef = cfg.airframe.coefficients()
        self._validate(cfg)
        self.cfg = cfg
        self._schedule(cfg)
        if mode == "ndosmc":
            self._disturbance_term = (cfg.c + cfg.h) * cfg.observer_error
        else:
            self._disturbance_term = cfg.c * cfg.mismatched
        # K/inf = 0 leaves the width at `boundary` (>= 0) where the slope floor is disabled.
        self._safe_slope = np.where(cfg.max_slope > 0.0, cfg.max_slope, np.inf)
        # the nominal model's channels that slide exactly (sgn law only)
        self._uses_sign = [
            not (cfg.boundary_layer and w > 0.0) for w in cfg.nominal_boundary.tolist()
        ]
        self.on_surface = [False] * 4
        self.time = 0.0
        self.advanced = False
        self.nominal = np.zeros(N_STATES)
        self.measurement = np.zeros(N_STATES)
        self.anchor: ObserverPoint | None = None
        self.latest = ObserverPoint(0.0, np.zeros(N_STATES), np.zeros(4), NoiseTrack())
        self.held_u = np.zeros(4)
        self.last_step = 0.0
        #: loop_bandwidth at last_step for the plant as configured and identified (infinite
        #: before the first step)
        self.bandwidth = math.inf
        self.identified_bandwidth = math.inf
        #: (start, end, u) of the applied commands, oldest first
        self.applied: list[tuple[float, float, np.ndarray]] = []
        #: matched-disturbance estimate and filtered d_hat' after the latest sample and after
        #: the one before
        self.matched = np.zeros(4)
        self.matched_before = np.zeros(4)
        self.d_hat_rate = np.zeros(4)
        self.d_hat_rate_before = np.zeros(4)
        #: the matched estimate's filtered rate, d_hat' filtered D_HAT_FAST_RATE_FACTOR times
        #: faster (the lead's limit), each after the latest sample and the one before
        self.matched_rate = np.zeros(4)
        self.matched_rate_before = np.zeros(4)
        self.d_hat_fast_rate = np.zeros(4)
        self.d_hat_fast_rate_before = np.zeros(4)
        self.latency = LatencyIdentifier()
        #: the reference shaper's values and rates per channel
        self.shaper_value = [0.0] * 4
        self.shaper_rate = [0.0] * 4

    @staticmethod
    def _validate(cfg: _Config) -> None:
        for name in ("c", "k"):
            v = getattr(cfg, name)
            if not np.all(np.isfinite(v) & (v > 0.0)):
                raise ValueError(f"invalid controller parameter: {name} (finite, > 0)")
        for name in ("eta", "lam", "h", "boundary", "nominal_boundary", "max_slope"):
            v = getattr(cfg, name)
            if not np.all(np.isfinite(v) & (v >= 0.0)):
                raise ValueError(f"invalid controller parameter: {name}")
        if not (math.isfinite(cfg.sampled_gain_limit) and cfg.sampled_gain_limit >= 0.0):
            raise ValueError("invalid controller parameter: sampled_gain_limit (finite, >= 0)")
        for value, name in (
            (cfg.measurement_delay, "measurement_delay"),
            (cfg.latency_margin, "latency_margin"),
            (cfg.actuator_lag, "actuator_lag"),
            (cfg.matched_gain, "matched_observer_gain"),
            (cfg.noise_rate_limit, "noise_rate_limit"),
        ):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"invalid controller parameter: {name} (finite, >= 0)")
        limits = (*cfg.shaper_frequency, *cfg.shaper_rate_max, *cfg.shaper_accel_max)
        if not all(math.isfinite(v) and v > 0.0 for v in limits):
            raise ValueError(
                "invalid controller parameter: shaper frequency, rate and acceleration limits "
                "(finite, > 0)"
            )
        if not cfg.airframe.is_physical():
            raise ValueError("invalid controller parameter: nominal airframe")
        if not np.all((cfg.rho >= 0.0) & (cfg.rho < 1.0)):
            raise ValueError("invalid controller parameter: parameter_relative (each in [0, 1))")
        other = np.concatenate([cfg.observer_error, cfg.mismatched, cfg.matched, cfg.epsilon])
        if not np.all(np.isfinite(other) & (other >= 0.0)):
            raise ValueError("invalid controller parameter: uncertainty bounds (finite, >= 0)")

    def _schedule(self, cfg: _Config) -> None:
        """Worst cases of the coefficients over the 16 corners of the parameter box."""
        nominal = cfg.airframe
        a_n, b_n = nominal.drift_coefficients(), nominal.input_coefficients()
        da = [0.0] * 5
        beta = [0.0] * 4
        rel = cfg.rho.tolist()
        for corner in range(16):

            def scale(bit: int, r: float, corner: int = corner) -> float:
                return 1.0 - r if corner & (1 << bit) == 0 else 1.0 + r

            a = Airframe(
                m=nominal.m * scale(3, rel[3]),
                g=nominal.g,
                jr=nominal.jr,
                ixx=nominal.ixx * scale(0, rel[0]),
                iyy=nominal.iyy * scale(1, rel[1]),
                izz=nominal.izz * scale(2, rel[2]),
                l=nominal.l,
                omega_r=nominal.omega_r,
            )
            for j, (now, nom) in enumerate(zip(a.drift_coefficients(), a_n, strict=True)):
                da[j] = max(da[j], abs(now - nom))
            for j, (now, nom) in enumerate(zip(a.input_coefficients(), b_n, strict=True)):
                beta[j] = max(beta[j], abs(now / nom - 1.0))
        if max(beta) >= 1.0:
            raise ValueError("parameter_relative: input gain may change sign")
        self._da = tuple(da)
        self._beta = np.array(beta)
        self._one_minus_beta = 1.0 - self._beta

    # -- public ----------------------------------------------------------------------------
    def initialize(self, t0: float, measured: np.ndarray) -> None:
        """Start at ``t0`` from ``measured``: nominal model at the measured state, ``d_hat = 0``."""
        self.time = float(t0)
        self.advanced = False
        self.measurement = np.array(measured, dtype=float)
        self._restart_from(self.measurement)

    def set_measurement(self, measured: np.ndarray) -> None:
        """Store the latest measured plant state (taken in by :meth:`observe`)."""
        self.measurement = measured

    def observe(self) -> None:
        """Take in the latest measurement if it is a new sample."""
        self._consume()

    def output(self, t: float) -> ControlOutput:
        """The output at the controller's current time ``t``; changes nothing."""
        self._check_time(t)
        reads = self.cfg.feedthrough or not self.advanced
        take_in = reads and self.measurement.tobytes() != self.latest.sample.tobytes()
        if not take_in and t == self.time:
            return self._compute()
        view = copy.copy(self)
        view.time = t
        if take_in:
            view.on_surface = list(self.on_surface)
            view.latency = copy.deepcopy(self.latency)  # updated in place by _consume
            view._consume()
        return view._compute()

    def advance(self, t: float, h: float, applied: np.ndarray) -> None:
        """Advance from ``t`` over ``h`` with ``applied`` held: integrate the nominal closed loop
        to ``t + h``."""
        self._check_time(t)
        if not (math.isfinite(h) and h > 0.0):
            raise ValueError(f"invalid step size {h}")
        self.time = t
        self._consume()
        reference = self._reference_over(h)
        self._advance_nominal(self.time, h, reference)
        if reference is not None and self.cfg.reference_shaper:
            self._shaper_advance(reference[3], h)
        self.held_u = np.array(applied, dtype=float)
        if h != self.last_step:
            self.bandwidth, self.identified_bandwidth = self._bandwidths_at(h)
        self.last_step = h
        self.applied.append((self.time, self.time + h, self.held_u))
        if len(self.applied) > APPLIED_HISTORY:
            del self.applied[0]
        self.time += h
        self.advanced = True

    # -- internals -------------------------------------------------------------------------
    def _check_time(self, t: float) -> None:
        if not (math.isfinite(t) and abs(t - self.time) <= TIME_TOLERANCE * (1.0 + abs(self.time))):
            raise ValueError(f"time mismatch: controller is at t = {self.time}, asked for t = {t}")

    def _restart_from(self, measured: np.ndarray) -> None:
        self.nominal = measured.copy()
        self.on_surface = [False] * 4
        self.anchor = None
        self.latest = ObserverPoint(self.time, measured.copy(), np.zeros(4), NoiseTrack())
        self.held_u = np.array([0.0, 0.0, 0.0, self.cfg.airframe.m * self.cfg.airframe.g])
        self.last_step = 0.0
        self.bandwidth = math.inf
        self.identified_bandwidth = math.inf
        self.applied = []
        self.matched = np.zeros(4)
        self.matched_before = np.zeros(4)
        self.d_hat_rate = np.zeros(4)
        self.d_hat_rate_before = np.zeros(4)
        self.matched_rate = np.zeros(4)
        self.matched_rate_before = np.zeros(4)
        self.d_hat_fast_rate = np.zeros(4)
        self.d_hat_fast_rate_before = np.zeros(4)
        self.latency = LatencyIdentifier()
        self.shaper_value = measured[0::2].tolist()
        self.shaper_rate = measured[1::2].tolist()

    def _consume(self) -> None:
        m = self.measurement
        if m.tobytes() == self.latest.sample.tobytes():
            return  # bitwise the same sample: not a new one
        if not np.all(np.isfinite(m)):
            raise ValueError("non-finite value in measurement")
        measured = m.copy()
        if not self.advanced:
            self._restart_from(measured)
            return
        # The matched estimate moves with the observer: forward from the latest sample, or,
        # for a corrected sample at the same time, again from the anchor.
        start: ObserverPoint | None
        if self.time > self.latest.time:
            self.matched_before = self.matched
            self.d_hat_rate_before = self.d_hat_rate
            self.matched_rate_before = self.matched_rate
            self.d_hat_fast_rate_before = self.d_hat_fast_rate
            start = self.latest
        elif self.anchor is not None and self.time > self.anchor.time:
            start = self.anchor
        else:
            start = None
        # the filters' gains as they are before the identifier takes the sample in (the
        # loop's bandwidth depends on whether a latency is named)
        gains = self._observer_filter_gains(start.noise) if start is not None else []
        if start is not None:
            self.matched = self._matched_update(start, self.time, measured, gains)
            self.matched_rate = self._matched_rate_update(start, gains)
        # the latency's evidence grows with new samples only
        if self.time > self.latest.time:
            values = self._latency_values(self.latest, self.time, measured)
            self.latency.update(values, self.time - self.latest.time)
        elif self.anchor is not None and self.time > self.anchor.time:
            # a corrected sample: the next change is measured from it
            self.latency.replace_latest(self._latency_values(self.anchor, self.time, measured))
        if self.time > self.latest.time:
            self.anchor = self.latest
            self.latest = self._update(self.latest, self.time, measured)
        elif self.anchor is not None and self.time > self.anchor.time:
            self.latest = self._update(self.anchor, self.time, measured)
        else:
            self.latest = ObserverPoint(
                self.time, measured, self.latest.estimate, self.latest.noise
            )
        if start is not None:
            interval = self.latest.time - start.time
            mean = [self._takes_start_up_mean(start, interval, i) for i in range(4)]
            self.d_hat_rate = self._d_hat_rate_update(
                start, gains, 1.0, self.d_hat_rate_before, mean
            )
            self.d_hat_fast_rate = self._d_hat_rate_update(
                start, gains, D_HAT_FAST_RATE_FACTOR, self.d_hat_fast_rate_before, mean
            )

    def _identified_weights(self, noise: NoiseTrack) -> list[float]:
        """``NdoSmc::identified_weights``: 0 until a latency other than the longest candidate
        is named (with a latency margin within the candidates), for the altitude, where a
        command did not move and at an identified gain's range edge; else the noise-limited
        observer gain over IDENTIFIED_NOISE_SHARE of the configured one, at most 1."""
        last = LATENCY_CANDIDATES - 1
        samples = self.latency.latency_samples()
        named = (
            self._identifying()
            and samples is not None
            and samples < last
            and self.cfg.latency_margin <= last
        )
        gains = self.latency.measured_input_gains()
        if not named or gains is None:
            return [0.0] * 4
        low, high = INPUT_GAIN_RATIO_RANGE
        limit = self.cfg.noise_rate_limit
        out = [0.0] * 4
        for i, (h, s) in enumerate(zip(self.cfg.h.tolist(), noise.sigma(), strict=True)):
            g = gains[i]
            within = g is not None and math.isfinite(g) and low < g < high
            if i < 3 and within and math.isfinite(h) and h > 0.0:
                share = IDENTIFIED_NOISE_SHARE * h
                out[i] = min(max(_noise_limited(h, limit, s) / share, 0.0), 1.0)
        return out

    def _channel_loops(self, noise: NoiseTrack) -> tuple[list[float], list[float], list[float]]:
        """``NdoSmc::channel_loops``: ``(bandwidth, surface slope, reaching gain)`` per
        channel, the bandwidth within three times the noise-limited slope, roll, pitch and
        yaw moved towards the identified plant's rule by their weights. (Its altitude branch
        for a lengthened motor lead needs rotor-level actuation, which the port refuses:
        ``actuator_lag`` is 0 here.)"""
        limit = self.cfg.noise_rate_limit
        weights = self._identified_weights(noise)

        def blend(start: float, end: float, w: float) -> float:
            return start + (end - start) * w if w > 0.0 and end != start else start

        bandwidth = []
        for i, s in enumerate(noise.sigma()):
            b = (
                self.bandwidth
                if i == 3
                else blend(self.bandwidth, self.identified_bandwidth, weights[i])
            )
            bandwidth.append(min(b, 3.0 * limit / s) if limit > 0.0 and s > 0.0 else b)
        slope = []
        for b, w, s in zip(bandwidth, weights, noise.sigma(), strict=True):
            c = blend(b / 3.0, b / 2.0, w)
            # the slope keeps the noise limit itself where it is above a third of the cap
            slope.append(min(c, limit / s) if w > 0.0 and limit > 0.0 and s > 0.0 else c)
        reaching = [
            blend(2.0 / 3.0 * b, b / 2.0, w) for b, w in zip(bandwidth, weights, strict=True)
        ]
        return bandwidth, slope, reaching

    def _channel_bandwidths(self, noise: NoiseTrack) -> list[float]:
        """``NdoSmc::channel_bandwidths``."""
        return self._channel_loops(noise)[0]

    def _observer_filter_gains(self, noise: NoiseTrack) -> list[float]:
        """The matched observer's (and the d_hat' filter's) gains: within half the channel's
        bandwidth."""
        return [min(self.cfg.matched_gain, 0.5 * b) for b in self._channel_bandwidths(noise)]

    def _mean_over(self, start: float, end: float) -> np.ndarray | None:
        """``AppliedHistory::mean_over``: the time-weighted mean command over ``[start, end]``,
        or ``None`` if the history does not cover it."""
        span = end - start
        if not span > 0.0:
            return None
        tolerance = TIME_TOLERANCE * (1.0 + abs(end))
        applied = self.applied
        if not applied or applied[0][0] > start + tolerance or applied[-1][1] < end - tolerance:
            return None
        # Only the intervals that overlap add (the others are skipped, as there), oldest first.
        first = len(applied)
        while first > 0 and applied[first - 1][1] > start:
            first -= 1
        total = np.zeros(4)
        for begin, finish, u in applied[first:]:
            overlap = min(finish, end) - max(begin, start)
            if overlap > 0.0:
                total = total + overlap * u
        return total / span

    def _matched_update(
        self, start: ObserverPoint, time: float, sample: np.ndarray, gains: list[float]
    ) -> np.ndarray:
        """The matched estimate after the interval from ``start`` to ``sample`` at ``time``: the
        measured mean rate acceleration minus the nominal model's with the mean applied command,
        through the exact step of ``m' = g (residual - m)`` with the filter gains ``gains``."""
        interval = time - start.time
        if not (self.cfg.matched_gain > 0.0 and interval > 0.0):
            return self.matched_before
        delay = self._delay_over(interval)
        u = self._mean_over(start.time - delay, time - delay)
        if u is None:
            return self.matched_before
        mid = (start.sample + sample) * 0.5
        drift, input_gain = _drift_gain(self.cfg.coef, mid.tolist())
        blend = np.array([-math.expm1(-g * interval) for g in gains])
        scale = self._matched_scales(float(u[3]))
        ratio = self._input_gain_ratios()
        residual = (
            (sample[1::2] - start.sample[1::2]) / interval - (drift + input_gain * ratio * u)
        ) / scale
        m = self.matched_before
        return _filtered(m, blend, residual, RESIDUAL_LIMIT)

    def _matched_rate_update(self, start: ObserverPoint, gains: list[float]) -> np.ndarray:
        """The matched estimate's rate after its update from ``start``, filtered with the
        gains ``gains``."""
        interval = self.time - start.time
        if not (self.cfg.matched_gain > 0.0 and interval > 0.0):
            return self.matched_rate_before
        blend = np.array([-math.expm1(-g * interval) for g in gains])
        rate = (self.matched - self.matched_before) / interval
        return _filtered(self.matched_rate_before, blend, rate, RESIDUAL_LIMIT)

    def _d_hat_rate_update(
        self,
        start: ObserverPoint,
        gains: list[float],
        factor: float,
        before: np.ndarray,
        took_mean: list[bool],
    ) -> np.ndarray:
        """The rate of ``d_hat`` after the observer's update from ``start``, filtered with the
        matched observer's ``gains`` times ``factor`` from ``before``; 0 where that update took
        the start-up mean (``took_mean``)."""
        latest = self.latest
        interval = latest.time - start.time
        if factor != 1.0:  # NdoSmc::d_hat_fast_gains
            span = D_HAT_FAST_RATE_SPAN / (self.time - start.time)
            gains = [max(min(g * factor, span), g) for g in gains]
        if not (self.cfg.matched_gain > 0.0 and interval > 0.0):
            return before
        blend = np.array([-math.expm1(-g * interval) for g in gains])
        rate = (latest.estimate - start.estimate) / interval
        filtered = _filtered(before, blend, rate, RESIDUAL_LIMIT)
        # 0 where that update took the start-up mean (its settling is not a rate)
        for i in range(4):
            if took_mean[i]:
                filtered[i] = 0.0
        return filtered

    def _is_starting_up(self, i: int) -> bool:
        """observer.rs ``DisturbanceObserver::is_starting_up``."""
        return self._takes_start_up_mean(self.latest, self.latest.noise.interval, i)

    def _takes_start_up_mean(self, point: ObserverPoint, interval: float, i: int) -> bool:
        """observer.rs ``DisturbanceObserver::takes_start_up_mean``."""
        limit = self.cfg.noise_rate_limit
        if not limit > 0.0:
            return False
        track = point.noise
        gain = _noise_limited(float(self.cfg.h[i]), limit, track.sigma()[i])
        filter_blend = -math.expm1(-gain * interval)
        return track.known - 2.0 < NOISE_START_PRODUCTS or 1.0 / (track.known + 1.0) > filter_blend

    def _latency_values(
        self, start: ObserverPoint, time: float, sample: np.ndarray
    ) -> tuple[list[float], list[list[float]]] | None:
        """``NdoSmc::latency_values``: the measured mean rate acceleration minus the nominal
        drift, and the nominal input gain times the mean command shifted by each candidate
        latency; ``None`` where the history does not reach back."""
        interval = time - start.time
        if math.isnan(interval) or interval <= 0.0:
            return None
        mid = (start.sample + sample) * 0.5
        drift, input_gain = _drift_gain(self.cfg.coef, mid.tolist())
        measured = ((sample[1::2] - start.sample[1::2]) / interval - drift).tolist()
        commanded = []
        for k in range(LATENCY_CANDIDATES):
            delay = self.cfg.measurement_delay + k * interval
            u = self._mean_over(start.time - delay, time - delay)
            if u is None:
                return None
            commanded.append((input_gain * u).tolist())
        return measured, commanded

    def _identifying(self) -> bool:
        return self.cfg.plant_identification and self.cfg.mode == "ndosmc"

    def latency_estimate(self) -> float:
        """``NdoSmc::latency_estimate``: the configured delay plus the identified samples."""
        return self._latency_over(self._sample_interval())

    def _latency_over(self, interval: float) -> float:
        samples = self.latency.latency_samples()
        return self.cfg.measurement_delay + (samples or 0) * max(interval, 0.0)

    def _sample_interval(self) -> float:
        return 0.0 if self.anchor is None else self.latest.time - self.anchor.time

    def input_gain_estimate(self) -> np.ndarray:
        """``NdoSmc::input_gain_estimate``: roll, pitch and yaw's identified input-gain ratios
        within INPUT_GAIN_RATIO_RANGE, 1 before a latency is named and for the altitude."""
        measured = self.latency.input_gain_ratios()
        low, high = INPUT_GAIN_RATIO_RANGE
        out = np.ones(4)
        if measured is not None:
            for i in range(3):
                r = measured[i]
                if math.isfinite(r) and r > 0.0:
                    out[i] = min(max(r, low), high)
        return out

    def _input_gain_ratios(self) -> np.ndarray:
        return self.input_gain_estimate() if self._identifying() else _ONES4

    def _delay_in_use(self) -> float:
        return self._delay_over(self._sample_interval())

    def _delay_over(self, interval: float) -> float:
        """``NdoSmc::delay_over``: the identified samples in intervals of ``interval``."""
        if self._identifying():
            return self._latency_over(interval)
        return self.cfg.measurement_delay

    def _estimate_lead_time(self) -> float:
        if not (self.cfg.estimate_lead and self.cfg.mode == "ndosmc"):
            return 0.0
        delay = self._delay_in_use()
        interval = max(self._sample_interval(), self.last_step)
        age = min(max(self.time - (self.latest.time - delay), 0.0), delay + interval)
        return age + self.last_step

    def _observer_noise_lag(self) -> np.ndarray:
        """``NdoSmc::observer_noise_lag``: ``1/h_eff - 1/h`` for the altitude where the noise
        limit cuts its observer's gain, at most ``NOISE_LAG_MAX``, with ``estimate_lead``
        (zeros otherwise and for roll, pitch and yaw)."""
        lag = np.zeros(4)
        if self._estimate_lead_time() <= 0.0 or self._is_starting_up(3):
            return lag
        h = float(self.cfg.h[3])
        sigma = self.latest.noise.sigma()[3]
        effective = _noise_limited(h, self.cfg.noise_rate_limit, sigma)
        if 0.0 < effective < h:
            lag[3] = min(1.0 / effective - 1.0 / h, NOISE_LAG_MAX)
        return lag

    def _d_hat_lead_rate(self) -> np.ndarray:
        """``NdoSmc::d_hat_lead_rate``: the slope limiter of the filtered and the faster
        filtered ``d_hat'``."""
        slow = self.d_hat_rate if self.cfg.mode == "ndosmc" else _ZEROS4
        fast = self.d_hat_fast_rate
        out = np.zeros(4)
        for i in range(4):
            a, b = float(slow[i]), float(fast[i])
            if a * b > 0.0:
                out[i] = math.copysign(min(abs(a), abs(b)), a)
        return out

    def _altitude_matched_lead(self) -> float | None:
        """``NdoSmc::altitude_matched_lead``: the altitude's matched estimate's rate over the
        filter's lag plus the estimates' lead time (``None`` without a lead)."""
        lead = self._estimate_lead_time()
        if lead <= 0.0:
            return None
        gain = self._observer_filter_gains(self.latest.noise)[3]
        lag = 1.0 / gain if gain != 0.0 else math.inf
        if math.isfinite(lag) and lag > 0.0:
            return (lag + lead) * float(self.matched_rate[3])
        return None

    def _matched_in_law(self, thrust: float, lead: float | None) -> np.ndarray:
        """``NdoSmc::matched_in_law``: the matched estimate at ``thrust`` with the altitude's
        lead."""
        matched = self._matched_at(thrust)
        if lead is not None:
            matched = matched.copy()
            matched[3] += lead
        return matched

    def _bandwidths_at(self, step: float) -> tuple[float, float]:
        """``NdoSmc::bandwidths_at``: the rule for the plant as configured and identified."""
        if step > 0.0:
            margin, lag = self.cfg.latency_margin, self.cfg.actuator_lag
            return (
                loop_bandwidth(step, margin, lag, UNKNOWN_GAIN_MARGIN),
                loop_bandwidth(
                    step, min(margin, IDENTIFIED_LATENCY_MARGIN), lag, IDENTIFIED_GAIN_MARGIN
                ),
            )
        return math.inf, math.inf

    def _reference_over(self, step: float) -> RefModel:
        """The reference the law tracks now: the shaped one when ``reference_shaper`` (its
        acceleration held over a step of ``step``), else the paper's."""
        if not self.cfg.reference_shaper:
            return None
        value, rate, accel = self._shaper_sample(paper_reference(self.time), step)
        return (self.time, np.array(value), np.array(rate), np.array(accel))

    def _shaper_sample(
        self, raw: tuple[np.ndarray, np.ndarray, np.ndarray], step: float
    ) -> tuple[list[float], list[float], list[float]]:
        """``Shaper::sample``: the shaped reference now, towards ``raw``."""
        cfg = self.cfg
        raw_value, raw_rate, raw_accel = (r.tolist() for r in raw)
        value, rate = self.shaper_value, self.shaper_rate
        accel = [0.0] * 4
        for i in range(4):
            w, v_max, a_max = (
                cfg.shaper_frequency[i],
                cfg.shaper_rate_max[i],
                cfg.shaper_accel_max[i],
            )
            e = raw_value[i] - value[i]
            approach = min(min(w * abs(e), math.sqrt(2.0 * a_max * abs(e))), v_max)
            v_des = raw_rate[i] + math.copysign(approach, e)
            a = _clamp(raw_accel[i] + 4.0 * w * (v_des - rate[i]), -a_max, a_max)
            if step > 0.0:
                # the rate at the end of the step within the limit
                bound = max(v_max, abs(raw_rate[i]))
                v_end = _clamp(rate[i] + step * a, -bound, bound)
                a = _clamp((v_end - rate[i]) / step, -a_max, a_max)
            accel[i] = a
        return list(value), list(rate), accel

    def _shaper_advance(self, accel: np.ndarray, step: float) -> None:
        """``Shaper::advance``: over ``step`` with ``accel`` held."""
        a = accel.tolist()
        value, rate = self.shaper_value, self.shaper_rate
        self.shaper_value = [
            value[i] + (step * rate[i] + 0.5 * step * step * a[i]) for i in range(4)
        ]
        self.shaper_rate = [rate[i] + step * a[i] for i in range(4)]

    def _update(self, start: ObserverPoint, time: float, sample: np.ndarray) -> ObserverPoint:
        interval = time - start.time
        before, after = start.sample, sample
        measured = (after[0::2] - before[0::2]) / interval - 0.5 * (before[1::2] + after[1::2])
        # the gains from the noise known before this sample
        limit = self.cfg.noise_rate_limit
        gains = [
            _noise_limited(h, limit, s)
            for h, s in zip(self.cfg.h.tolist(), start.noise.sigma(), strict=True)
        ]
        noise = start.noise.updated(measured, interval)
        blend = np.array([-math.expm1(-g * interval) for g in gains])
        # observer.rs start_up_blend: the plain mean of d_meas until the noise is known
        for i in range(4):
            if self._takes_start_up_mean(start, interval, i):
                blend[i] = 1.0 / (start.noise.known + 1.0)
        estimate = start.estimate + blend * (measured - start.estimate)
        # bounded against implausible samples (observer.rs ESTIMATE_LIMIT)
        estimate = np.clip(estimate, -ESTIMATE_LIMIT, ESTIMATE_LIMIT)
        return ObserverPoint(time, sample, estimate, noise)

    def _tracking(
        self, x: np.ndarray, ref: tuple[np.ndarray, np.ndarray, np.ndarray]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Eq. 13 on the nominal airframe at the nominal state ``x``: ``(u, s, F(x), B(x))``;
        ``s = 0`` on the channels that slide exactly."""
        cfg = self.cfg
        xs = x.tolist()
        _checked_gain(cfg.coef, xs)
        drift, gain = _drift_gain(cfg.coef, xs)
        e = x[0::2] - ref[0]
        e_rate = x[1::2] - ref[1]
        s = cfg.c * e + e_rate
        if any(self.on_surface):
            sliding = [a and b for a, b in zip(self.on_surface, self._uses_sign, strict=True)]
            s = np.where(sliding, 0.0, s)
        accel = (
            -cfg.c * e_rate
            - drift
            + ref[2]
            - cfg.k * s
            - cfg.eta * _switch(cfg.boundary_layer, s, cfg.nominal_boundary)
        )
        return accel / gain, s, drift, gain

    def _advance_nominal(self, t: float, h: float, reference: RefModel) -> None:
        """The nominal closed loop over ``[t, t + h]`` in closed form, channel by channel."""
        cfg = self.cfg
        v0, r0, _ = _reference_at(reference, t)
        v1, r1, _ = _reference_at(reference, t + h)
        x = self.nominal.tolist()
        start_value, start_rate = v0.tolist(), r0.tolist()
        end_value, end_rate = v1.tolist(), r1.tolist()
        c_, k_, eta_ = cfg.c.tolist(), cfg.k.tolist(), cfg.eta.tolist()
        widths = cfg.nominal_boundary.tolist()
        nxt = list(x)
        on_surface = [False] * 4
        for i in range(4):
            p, r = 2 * i, 2 * i + 1
            c = c_[i]
            e = x[p] - start_value[i]
            sign_law = self._uses_sign[i]
            s = 0.0 if (self.on_surface[i] and sign_law) else c * e + x[r] - start_rate[i]
            width = None if sign_law else widths[i]
            e, s, on_surface[i] = _solve_channel(e, s, h, c, k_[i], eta_[i], width)
            nxt[p] = end_value[i] + e
            nxt[r] = end_rate[i] + s - c * e
        out = np.array(nxt)
        if not np.all(np.isfinite(out)):
            raise ValueError("non-finite value in nominal model state")
        self.nominal = out
        self.on_surface = on_surface

    def _state_now(self, d_hat: np.ndarray) -> tuple[np.ndarray, float]:
        latest = self.latest
        taken = latest.time - self._delay_in_use()
        age = max(self.time - taken, 0.0)
        tolerance = TIME_TOLERANCE * (1.0 + abs(self.time))
        fresh = self.time - latest.time <= self.last_step + tolerance
        if not (self.cfg.predict and fresh) or age <= tolerance:
            return latest.sample, age
        applied = self.applied
        first = next((n for n, i in enumerate(applied) if i[1] > taken + tolerance), len(applied))
        covered = (
            first < len(applied)
            and applied[first][0] <= taken + tolerance
            and abs(applied[-1][1] - self.time) <= tolerance
        )
        if not covered:
            return latest.sample, age
        x = latest.sample.copy()
        ratio, altitude_lead = self._input_gain_ratios(), self._altitude_matched_lead()
        start = taken
        for begin, end, u in applied[first:]:
            horizon = end - max(start, begin)
            start = end
            if horizon <= 0.0:
                continue
            drift, gain = _drift_gain(self.cfg.coef, x.tolist())
            accel = drift + gain * ratio * u + self._matched_in_law(float(u[3]), altitude_lead)
            x[0::2] += horizon * (x[1::2] + d_hat) + 0.5 * horizon * horizon * accel
            x[1::2] += horizon * accel
        if not np.all(np.isfinite(x)):
            return latest.sample, age
        return x, age

    def _reaching(self, k: np.ndarray, delta: np.ndarray, gain_cap: np.ndarray) -> np.ndarray:
        """``lambda*delta + K*sw(delta)`` with the slope floor and the sampled-loop gain cap
        (per channel)."""
        cfg = self.cfg
        width = np.maximum(cfg.boundary, k / self._safe_slope)
        lam = cfg.lam
        if cfg.boundary_layer and width.all():  # the usual case: every channel in a layer
            linear = lam + k / width
            capped = (gain_cap > 0.0) & (linear > gain_cap)
            scale = np.where(capped, gain_cap / linear, 1.0)
            switching = k * np.minimum(np.maximum(scale * delta / width, -1.0), 1.0)
            return scale * lam * delta + switching
        in_layer = (width > 0.0) & cfg.boundary_layer
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = np.where(in_layer, k / width, 0.0)
            linear = lam + slope
            scale = np.where((gain_cap > 0.0) & (linear > gain_cap), gain_cap / linear, 1.0)
            sat = np.minimum(np.maximum(scale * delta / width, -1.0), 1.0)
        switching = np.where(in_layer, k * sat, k * np.sign(delta))
        return scale * lam * delta + switching

    def _matched_scales(self, thrust: float) -> np.ndarray:
        """Roll and pitch's matched estimate is held per unit of the collective thrust relative
        to the hover thrust (at least MATCHED_THRUST_SCALE_MIN); yaw's and altitude's are
        additive."""
        # (the FMU caps the thrust at the rotors' largest; generalised outputs have none)
        relative = thrust / (self.cfg.airframe.m * self.cfg.airframe.g)
        attitude = (
            min(max(relative, MATCHED_THRUST_SCALE_MIN), MATCHED_THRUST_SCALE_MAX)
            if math.isfinite(relative)
            else 1.0
        )
        return np.array([attitude, attitude, 1.0, 1.0])

    def _matched_at(self, thrust: float) -> np.ndarray:
        if self.cfg.mode != "ndosmc":
            return _ZEROS4
        return self.matched * self._matched_scales(thrust)

    def _compute(self) -> ControlOutput:
        cfg = self.cfg
        # the step the output is held over is the last one (the same in a fixed-step run)
        ref = _reference_at(self._reference_over(self.last_step), self.time)
        u_n, s, drift_n, gain_n = self._tracking(self.nominal, ref)
        d_hat = self.latest.estimate if cfg.mode == "ndosmc" else np.zeros(4)
        # led over its age, and over the lag the noise adds, by the limited rate (0 without
        # estimate_lead)
        lead = self._estimate_lead_time() + self._observer_noise_lag()
        d_hat = d_hat + lead * self._d_hat_lead_rate()
        x, age = self._state_now(d_hat)
        xs = x.tolist()
        _checked_gain(cfg.coef, xs)
        drift, gain = _drift_gain(cfg.coef, xs)
        if cfg.mode == "traditional_smc":  # the target is the reference itself
            position, rate, accel = ref
        else:
            xn = self.nominal
            position, rate, accel = xn[0::2], xn[1::2], gain_n * u_n + drift_n
        # the attitude channels' matched estimate is taken at the thrust the law commands: a
        # first pass gives it (the altitude channel does not depend on it)
        held = float(self.held_u[3])
        u, delta, k = self._law(x, xs, drift, gain, position, rate, accel, d_hat, held)
        if cfg.mode == "ndosmc":
            band = MATCHED_THRUST_BAND * (cfg.airframe.m * cfg.airframe.g)
            thrust = held + min(max(float(u[3]) - held, -band), band)
            u, delta, k = self._law(x, xs, drift, gain, position, rate, accel, d_hat, thrust)
        if not (np.all(np.isfinite(u)) and np.all(np.isfinite(delta)) and np.all(np.isfinite(k))):
            raise ValueError("non-finite value in control output")
        return ControlOutput(u, d_hat, ref[0], self.nominal, s, delta, k, age)

    def _law(
        self,
        x: np.ndarray,
        xs: list[float],
        drift: np.ndarray,
        gain: np.ndarray,
        position: np.ndarray,
        rate: np.ndarray,
        accel: np.ndarray,
        d_hat: np.ndarray,
        thrust: float,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The actual-system law with the matched estimate at ``thrust``: ``(u, delta, K)``."""
        cfg = self.cfg
        matched = self._matched_in_law(float(thrust), self._altitude_matched_lead())
        d_rate = self.d_hat_rate if cfg.mode == "ndosmc" else _ZEROS4
        # the loop per channel within the noise limit: the surface slope and the reaching gain
        # within their shares of its bandwidth
        if self.last_step > 0.0:
            _, slope, reaching_cap = (np.array(v) for v in self._channel_loops(self.latest.noise))
        else:
            slope = reaching_cap = np.full(4, math.inf)
        c = np.minimum(cfg.c, slope)
        rate_error = x[1::2] + d_hat - rate
        delta = c * (x[0::2] - position) + rate_error
        equivalent = accel - drift - c * rate_error - matched - d_rate
        # gain schedule K(x)
        da1, da2, da3, da4, da5 = self._da
        dphi, dtheta, dpsi = abs(xs[1]), abs(xs[3]), abs(xs[5])
        w = abs(cfg.airframe.omega_r)
        drift_bound = np.array(
            [
                da1 * dtheta * dpsi + da2 * dtheta * w,
                da3 * dphi * dpsi + da4 * dphi * w,
                da5 * dphi * dtheta,
                0.0,
            ]
        )
        uncovered = (
            self._disturbance_term + drift_bound + self._beta * np.abs(equivalent) + cfg.matched
        )
        k = uncovered / self._one_minus_beta + cfg.epsilon
        if self.last_step > 0.0:
            limit = cfg.sampled_gain_limit
            sampled = limit / self.last_step if limit > 0.0 else math.inf
            cap = np.minimum(sampled, reaching_cap)
            gain_cap = np.where(np.isfinite(cap), cap, 0.0)
        else:
            gain_cap = np.zeros(4)
        reaching = self._reaching(k, delta, gain_cap)
        return (equivalent - reaching) / (gain * self._input_gain_ratios()), delta, k


_ZEROS4 = np.zeros(4)
_ONES4 = np.ones(4)
#: ndosmc.rs INPUT_GAIN_RATIO_RANGE, D_HAT_FAST_RATE_FACTOR and D_HAT_FAST_RATE_SPAN
INPUT_GAIN_RATIO_RANGE = (0.25, 4.0)
D_HAT_FAST_RATE_FACTOR = 16.0
D_HAT_FAST_RATE_SPAN = 0.25
#: latency.rs LATENCY_CANDIDATES, LATENCY_WINDOW, LATENCY_EVIDENCE_TIME, LATENCY_DEPTH,
#: LATENCY_GAP
LATENCY_CANDIDATES = 4
LATENCY_WINDOW = 2.0
LATENCY_EVIDENCE_TIME = 1.0
LATENCY_DEPTH = 0.05
LATENCY_GAP = 0.25


class LatencyIdentifier:
    """``control::latency::LatencyIdentifier``: running means of ``da dv_k``, ``dv_k^2`` and
    ``da^2`` per candidate latency and channel, and the candidate they name."""

    def __init__(self) -> None:
        self.measured = [0.0] * 4
        self.commanded = [[0.0] * 4 for _ in range(LATENCY_CANDIDATES)]
        self.measured_power = [0.0] * 4
        self.cross = [[0.0] * 4 for _ in range(LATENCY_CANDIDATES)]
        self.commanded_power = [[0.0] * 4 for _ in range(LATENCY_CANDIDATES)]
        self.seen = 0.0
        self.started = False
        self.named = 0.0

    def update(self, values: tuple[list[float], list[list[float]]] | None, interval: float) -> None:
        usable = values is not None and all(
            math.isfinite(x) for x in (*values[0], *(v for row in values[1] for v in row))
        )
        if values is None or not usable or not (math.isfinite(interval) and interval > 0.0):
            self.started = False
            return
        measured, commanded = values
        if self.started:
            blend = -math.expm1(-interval / LATENCY_WINDOW)
            power = list(self.measured_power)
            cross = [list(row) for row in self.cross]
            cpower = [list(row) for row in self.commanded_power]
            for i in range(4):
                da = measured[i] - self.measured[i]
                power[i] += blend * (da * da - power[i])
                for k in range(LATENCY_CANDIDATES):
                    dv = commanded[k][i] - self.commanded[k][i]
                    cross[k][i] += blend * (da * dv - cross[k][i])
                    cpower[k][i] += blend * (dv * dv - cpower[k][i])
            every = (
                *power,
                *(v for row in cross for v in row),
                *(v for row in cpower for v in row),
            )
            if all(math.isfinite(v) for v in every):
                self.measured_power, self.cross, self.commanded_power = power, cross, cpower
                self.seen = min(self.seen + interval, 1e9)
        self.measured = list(measured)
        self.commanded = [list(row) for row in commanded]
        self.started = True
        if self.seen >= LATENCY_EVIDENCE_TIME:
            scores = self.scores()
            best = 0
            for k in range(1, LATENCY_CANDIDATES):
                if scores[k] >= scores[best]:  # max_by: the last of equal maxima
                    best = k
            lowest = min(scores)
            depth = scores[best] - lowest
            gap = min(scores[best] - scores[k] for k in range(LATENCY_CANDIDATES) if k != best)
            if depth >= LATENCY_DEPTH and gap >= LATENCY_GAP * depth:
                self.named = float(best + 1)

    def replace_latest(self, values: tuple[list[float], list[list[float]]] | None) -> None:
        usable = values is not None and all(
            math.isfinite(x) for x in (*values[0], *(v for row in values[1] for v in row))
        )
        if values is not None and usable and self.started:
            self.measured = list(values[0])
            self.commanded = [list(row) for row in values[1]]
        else:
            self.started = False

    def scores(self) -> list[float]:
        scores = [0.0] * LATENCY_CANDIDATES
        for i in range(4):
            for k in range(LATENCY_CANDIDATES):
                power = self.measured_power[i] * self.commanded_power[k][i]
                if power > 0.0:
                    scores[k] += self.cross[k][i] * self.cross[k][i] / power
        return scores

    def latency_samples(self) -> int | None:
        return int(self.named) - 1 if self.named >= 1.0 else None

    def input_gain_ratios(self) -> list[float] | None:
        gains = self.measured_input_gains()
        return None if gains is None else [1.0 if g is None else g for g in gains]

    def measured_input_gains(self) -> list[float | None] | None:
        """``LatencyIdentifier::measured_input_gains``: None where the command did not move."""
        k = self.latency_samples()
        if k is None:
            return None
        return [
            self.cross[k][i] / self.commanded_power[k][i]
            if self.commanded_power[k][i] > 0.0
            else None
            for i in range(4)
        ]


#: observer.rs ESTIMATE_LIMIT, ndosmc.rs RESIDUAL_LIMIT and MATCHED_THRUST_SCALE_MIN
ESTIMATE_LIMIT = 100.0
#: observer.rs NOISE_WINDOW
NOISE_WINDOW = 2.0
NOISE_COUNT_MAX = 1e9
RESIDUAL_LIMIT = 1e3
MATCHED_THRUST_SCALE_MIN = 0.1
MATCHED_THRUST_SCALE_MAX = 5.0
MATCHED_THRUST_BAND = 0.02


def _filtered(before: np.ndarray, blend: float, target: np.ndarray, limit: float) -> np.ndarray:
    """``before + blend (target - before)`` within ``[-limit, limit]`` per channel, ``before``
    where ``target`` is not finite."""
    if np.all(np.isfinite(target)):
        return np.clip(before + blend * (target - before), -limit, limit)
    return np.array(
        [
            min(max(b + blend * (t - b), -limit), limit) if math.isfinite(t) else b
            for b, t in zip(before.tolist(), target.tolist(), strict=True)
        ]
    )


def _error_after(e0: float, amplitude: float, a: float, offset: float, c: float, t: float) -> float:
    """``e(t)`` of ``e' = -c e + amplitude exp(-a t) + offset`` from ``e0`` (no cancellation)."""
    decay = math.exp(-c * t)
    x = (c - a) * t
    if abs(x) <= 1.0:
        phi1 = 1.0 if x == 0.0 else math.expm1(x) / x
        convolution = t * decay * phi1
    else:
        convolution = (math.exp(-a * t) - decay) / (c - a)
    return e0 * decay + amplitude * convolution + offset * (-math.expm1(-c * t) / c)


def _solve_channel(
    e0: float, s0: float, dt: float, c: float, k: float, eta: float, width: float | None
) -> tuple[float, float, bool]:
    """One nominal channel over ``dt``: ``(e, s, on_surface)`` (src/control/nominal.rs)."""
    e, s, remaining = e0, s0, dt
    if math.isnan(dt) or dt <= 0.0:
        return e, s, width is None and s == 0.0
    q = eta / k
    level = 0.0 if width is None else width
    for _ in range(2):  # a reaching phase, then the layer or the surface
        if abs(s) <= level:
            a = k if width is None else k + eta / width
            e = _error_after(e, s, a, 0.0, c, remaining)
            s *= math.exp(-a * remaining)
            return e, s, width is None and s == 0.0
        sigma = 1.0 if s > 0.0 else -1.0
        denominator = level + q
        ratio = (abs(s) - level) / denominator if denominator != 0.0 else math.inf
        to_level = math.log1p(ratio) / k
        span = remaining if math.isnan(to_level) else min(to_level, remaining)
        e = _error_after(e, s + sigma * q, k, -sigma * q, c, span)
        if to_level >= remaining:
            s = (s + sigma * q) * math.exp(-k * span) - sigma * q
            return e, s, False
        s = sigma * level
        remaining -= span
    return e, s, width is None and s == 0.0


# -- closed loop ------------------------------------------------------------------------------
#: Columns written by :func:`simulate`: plant ``x`` and ``d``, controller ``U``, ``d_hat``, refs.
SIM_COLUMNS: tuple[str, ...] = (
    *STATE_NAMES,
    "d1",
    "d2",
    "d3",
    "d4",
    "U1",
    "U2",
    "U3",
    "U4",
    "d_hat1",
    "d_hat2",
    "d_hat3",
    "d_hat4",
    "phi_ref",
    "theta_ref",
    "psi_ref",
    "z_ref",
)


def simulate(
    times: list[float],
    steps: list[float],
    metadata: Mapping[str, Any],
    plant_params: Mapping[str, Any] | None = None,
    controller_params: Mapping[str, Any] | None = None,
    order: str = "gauss-seidel",
) -> np.ndarray:
    """The closed loop on the communication grid ``times``/``steps``.

    ``metadata``: the FMUs' start values and enumerations
    (:func:`ndosmc_sim.metadata.port_metadata`: keys ``plant``, ``controller``,
    ``plant_inputs``, ``controller_inputs``, ``enumerations``); ``plant_params`` /
    ``controller_params`` override some start values.

    Same sampling as :class:`ndosmc_sim.master.ClosedLoopMaster` with its default initial
    exchange: ``order="gauss-seidel"`` sets the measurement ``x(t_k)`` into the controller and
    reads ``U(t_k)`` before both advance; ``order="jacobi"`` reads both outputs first (the
    controller computes ``U(t_k)`` from the one-step-old sample ``x(t_(k-1))``, which it
    predicts forward when ``predict_stale_samples``), then sets the inputs. Returns an array
    ``(len(times), len(SIM_COLUMNS))``, row ``k`` at ``t_k``.
    """
    if order not in ("gauss-seidel", "jacobi"):
        raise ValueError(f"unknown order {order!r}")
    plant = PlantModel(metadata["plant"], plant_params)
    ctrl = NdoSmcModel(metadata["controller"], metadata["enumerations"], controller_params)
    plant_inputs, ctrl_inputs = metadata["plant_inputs"], metadata["controller_inputs"]
    plant.d_ext = np.array([float(plant_inputs[f"d_ext{i}"]) for i in range(1, 5)])
    t0 = times[0]
    plant.time = t0
    ctrl.initialize(t0, np.array([float(ctrl_inputs[n]) for n in STATE_NAMES]))
    out = np.empty((len(times), len(SIM_COLUMNS)))
    n = len(steps)
    jacobi = order == "jacobi"
    x = plant.state
    ctrl.set_measurement(x)
    o = ctrl.output(t0)  # the initial exchange
    for k in range(n + 1):
        t = times[k]
        if k > 0:
            ctrl.set_measurement(x)
            if not jacobi:
                o = ctrl.output(t)
        row = out[k]
        row[0:8] = x
        row[8:12] = plant.mismatched(plant.time)
        row[12:16] = o.u
        row[16:20] = o.d_hat
        row[20:24] = o.reference
        if k < n:
            plant.advance(t, steps[k], o.u)
            # What the FMU applies over the step: its output at the step, inputs as set.
            ctrl.advance(t, steps[k], ctrl.output(t).u)
            x = plant.state
            if jacobi:
                o = ctrl.output(times[k + 1])  # before the new sample is set
    return out
