"""The master hosting the plant as Model Exchange (CVode, fixed-step RK4), its time events,
and the initial exchange in initialization mode.

The reference is the Co-Simulation plant (RK4 sub-steps of ``max_step`` = 0.1 ms) in the same
closed loop: the default NDOSMC controller on the paper's scenario, shortened to 1.5 s with the
disturbance onset moved to 1 s (a time event for the Model Exchange plant).
"""

from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from ndosmc_sim.master import ClosedLoopMaster
from ndosmc_sim.model_exchange import EVENT_TIME_TOLERANCE

STOP = 1.5
ONSET = 1.0
SCENARIO = {"dist_onset": ONSET}
STATES = ("phi", "dphi", "theta", "dtheta", "psi", "dpsi", "z", "dz")
ANGLES = ("phi", "theta", "psi")
ME = "ModelExchange"


def _max_diff(a, b, names) -> dict[str, float]:
    return {n: float(np.max(np.abs(a[n] - b[n]))) for n in names}


@pytest.fixture(scope="module")
def runs(master: ClosedLoopMaster) -> dict:
    out = {"cs": master.run(stop=STOP, plant_params=SCENARIO, progress=False)}
    out["rk4"] = master.run(
        stop=STOP,
        plant_params=SCENARIO,
        progress=False,
        plant_interface=ME,
        solver="rk4",
        solver_step=1e-4,
    )
    out["cvode"] = master.run(stop=STOP, plant_params=SCENARIO, progress=False, plant_interface=ME)
    return out


def test_default_stays_co_simulation(runs: dict) -> None:
    assert runs["cs"].meta["plant_interface"] == "CoSimulation"
    assert "solver_stats" not in runs["cs"].meta
    assert runs["rk4"].meta["plant_interface"] == ME
    assert runs["rk4"].meta["solver"] == "rk4"
    assert runs["cvode"].meta["solver"] == "cvode"


def test_rk4_at_the_plants_max_step_agrees_with_the_co_simulation_plant(runs: dict) -> None:
    """The same scheme on the same grid: measured bit-identical (0.0) today; 1e-12 allowed."""
    cs, me = runs["cs"], runs["rk4"]
    assert np.array_equal(me.time, cs.time)
    diff = _max_diff(me, cs, (*STATES, "U1", "U2", "U3", "U4", "d_hat1", "d1"))
    assert max(diff.values()) <= 1e-12, diff
    # the run went through the onset: the disturbance is on afterwards, and it mattered
    assert np.all(me["d1"][me.time < ONSET] == 0.0)
    assert np.all(me["d1"][me.time > ONSET] != 0.0)
    stats = me.meta["solver_stats"]
    assert stats["time_events"] == 1
    assert stats["event_times"] == [ONSET]
    assert stats["steps"] == round(STOP / 1e-4)  # ten RK4 steps per communication step
    assert stats["rhs_evaluations"] == 4 * stats["steps"]


def test_cvode_agrees_with_the_co_simulation_plant(runs: dict, master: ClosedLoopMaster) -> None:
    """CVode (relative tolerance 1e-8, restarted at every communication point): measured
    ~1e-7 rad on the angles and ~2e-7 m on z over the 1.5 s."""
    cs, me = runs["cs"], runs["cvode"]
    diff = _max_diff(me, cs, ANGLES)
    assert max(diff.values()) < 1e-6, diff
    assert _max_diff(me, cs, ("z",))["z"] < 2e-6
    stats = me.meta["solver_stats"]
    assert stats["time_events"] == 1
    assert stats["event_times"] == [ONSET]
    assert stats["state_events"] == stats["step_events"] == 0
    # a looser tolerance is measurably worse: the comparison sees the solver's error
    loose = master.run(
        stop=STOP,
        plant_params=SCENARIO,
        progress=False,
        plant_interface=ME,
        relative_tolerance=1e-5,
    )
    assert max(_max_diff(loose, cs, ANGLES).values()) > 3 * max(diff.values())


def test_jacobi_order_with_a_model_exchange_plant(master: ClosedLoopMaster) -> None:
    kw = {"stop": 0.3, "plant_params": SCENARIO, "progress": False, "order": "jacobi"}
    cs = master.run(**kw)
    me = master.run(**kw, plant_interface=ME, solver="rk4", solver_step=1e-4)
    assert max(_max_diff(me, cs, (*STATES, "U1", "U4")).values()) <= 1e-12
    fmpy_calls = master.run(
        **kw, plant_interface=ME, solver="rk4", solver_step=1e-4, fmi_calls="fmpy"
    )
    assert np.array_equal(fmpy_calls.data, me.data)


# -- time events near a point --------------------------------------------------------------

EVENT_STOP = 0.6
N_COMM = round(EVENT_STOP / 1e-3)


def _event_run(master: ClosedLoopMaster, onset: float, solver: str, **kw):
    return master.run(
        stop=EVENT_STOP,
        plant_params={"dist_onset": onset},
        progress=False,
        plant_interface=ME,
        solver=solver,
        solver_step=1e-4 if solver == "rk4" else None,
        **kw,
    )


@pytest.mark.parametrize(
    "onset",
    [0.5 + 1e-12, 0.5 - 1e-12, 0.5003 + 1e-12, 0.5003 - 3e-10],
    ids=["comm point +1e-12", "comm point -1e-12", "grid point +1e-12", "grid point -3e-10"],
)
@pytest.mark.parametrize("solver", ["rk4", "cvode"])
def test_an_event_next_to_a_point_takes_no_tiny_step(
    master: ClosedLoopMaster, onset: float, solver: str
) -> None:
    """OpenModelica-style drift: the FMU's event time is a hair off the master's grid. The
    step ends exactly on the FMU's event time (the FMU sees the time it asked for), the event
    happens once, and no extra step is taken before or after it."""
    res = _event_run(master, onset, solver)
    stats = res.meta["solver_stats"]
    assert stats["time_events"] == 1
    assert stats["event_times"] == [onset]  # exactly the FMU's time
    if solver == "rk4":
        assert stats["steps"] == 10 * N_COMM
        assert stats["min_step"] > 0.99e-4
    else:
        # one CVode call per communication step, plus one at a grid point inside a step
        extra = 0 if abs(onset - 0.5) < 1e-9 else 1
        assert stats["steps"] == N_COMM + extra
        assert stats["min_step"] > 2e-4
    cs = master.run(stop=EVENT_STOP, plant_params={"dist_onset": onset}, progress=False)
    assert cs["d1"][res.time == 0.501][0] == res["d1"][res.time == 0.501][0]


def test_an_event_beyond_the_tolerance_is_a_step_of_its_own(master: ClosedLoopMaster) -> None:
    """2 ns after a communication point is not the point: the step is cut there (so the
    step count above is sensitive to the snapping)."""
    res = _event_run(master, 0.5 + 2 * EVENT_TIME_TOLERANCE, "rk4")
    stats = res.meta["solver_stats"]
    assert stats["steps"] == 10 * N_COMM + 1
    assert stats["min_step"] == pytest.approx(2e-9, rel=1e-3)


def test_a_tolerance_of_1e_12_is_too_tight_for_drifting_sample_times(
    master: ClosedLoopMaster,
) -> None:
    """A sample clock accumulated as ``t += 1e-3`` (a drifting FMU clock) is 1.5e-12 s
    off after the paper's 20 000 samples of 1 ms: with a 1e-12 tolerance an event that far
    off a communication point takes a tiny extra step, with the default 1 ns it does not."""
    t = 0.0
    for _ in range(20_000):
        t += 1e-3
    drift = abs(t - 20.0)
    assert 1e-12 < drift < 1e-11  # the premise
    onset = 0.5 + drift
    tight = _event_run(master, onset, "rk4", event_tolerance=1e-12)
    assert tight.meta["solver_stats"]["steps"] == 10 * N_COMM + 1
    assert tight.meta["solver_stats"]["min_step"] < 1e-11
    default = _event_run(master, onset, "rk4")
    assert default.meta["solver_stats"]["steps"] == 10 * N_COMM


# -- interfaces ------------------------------------------------------------------------------


def _without_co_simulation(src: Path, dest: Path) -> Path:
    """A copy of the plant FMU whose model description declares Model Exchange only."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                start = text.index("<CoSimulation")
                end = text.index("/>", start) + 2
                data = (text[:start] + text[end:]).encode()
            zout.writestr(item, data)
    return dest


def test_a_model_exchange_only_plant_is_hosted_as_model_exchange(
    plant_fmu: Path, controller_fmu: Path, tmp_path: Path
) -> None:
    me_only = _without_co_simulation(plant_fmu, tmp_path / "Quadrotor.fmu")
    with ClosedLoopMaster(me_only, controller_fmu) as m:
        assert m.plant_interfaces() == (ME,)
        res = m.run(stop=0.05, progress=False, solver="rk4", solver_step=1e-4)
        assert res.meta["plant_interface"] == ME
        with pytest.raises(ValueError, match="does not offer CoSimulation"):
            m.run(stop=0.05, plant_interface="CoSimulation")
    with ClosedLoopMaster(plant_fmu, controller_fmu) as m:
        assert m.plant_interfaces() == ("CoSimulation", ME)
        ref = m.run(stop=0.05, progress=False)
    assert max(_max_diff(res, ref, STATES).values()) <= 1e-12


def test_bad_solver_arguments_are_refused(master: ClosedLoopMaster) -> None:
    with pytest.raises(ValueError, match="solver"):
        master.run(stop=0.01, plant_interface=ME, solver="euler")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="plant_interface"):
        master.run(stop=0.01, plant_interface="CS")  # type: ignore[arg-type]


# -- inputs in initialization mode ------------------------------------------------------------


@pytest.fixture(scope="module")
def sampling_plant(tmp_path_factory) -> Path:
    """``tests/python/fmus/SamplingPlant.py`` built as a PythonFMU."""
    src = Path(__file__).with_name("fmus") / "SamplingPlant.py"
    dest = tmp_path_factory.mktemp("sampling")
    subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", src.name, "-d", str(dest)],
        cwd=src.parent,
        check=True,
        capture_output=True,
    )
    return dest / "SamplingPlant.fmu"


@pytest.mark.parametrize("order", ["gauss-seidel", "jacobi"])
def test_a_plant_that_samples_its_command_at_initialization_starts_with_it(
    sampling_plant: Path, controller_fmu: Path, order: str
) -> None:
    """The motor of the test plant starts on the U4 it sees at fmi2ExitInitializationMode:
    the master's exchange in initialization mode gives it the controller's U4(t_0) (set after
    initialization, as the master did before, it would start with the start value 0)."""
    with ClosedLoopMaster(sampling_plant, controller_fmu) as m:
        res = m.run(stop=0.01, progress=False, record=["thrust"], order=order)
        start = m.run(stop=0.01, progress=False, record=["thrust"], initial_inputs="start")
    assert res["U4"][0] > 1.0
    assert res["thrust"][0] == res["U4"][0]
    assert start["thrust"][0] == 0.0  # the FMU's start value of U4: the test can tell


def _calls(master: ClosedLoopMaster, **kw) -> tuple[list[tuple[str, str]], object]:
    log: list[tuple[str, str]] = []
    res = master.run(
        stop=0.01,
        progress=False,
        plant_params={"z0": 0.2, "phi0": 0.1},
        fmi_call_logger=lambda role, msg: log.append((role, msg)),
        **kw,
    )
    return log, res


@pytest.mark.parametrize("interface", ["CoSimulation", ME])
@pytest.mark.parametrize("order", ["gauss-seidel", "jacobi"])
def test_inputs_are_set_in_initialization_mode(
    master: ClosedLoopMaster, interface: str, order: str
) -> None:
    log, res = _calls(master, plant_interface=interface, order=order, fmi_calls="fmpy")
    plant = [msg for role, msg in log if role == "plant"]
    ctrl = [msg for role, msg in log if role == "controller"]

    def index(calls: list[str], prefix: str) -> int:
        return next(i for i, m in enumerate(calls) if m.startswith(prefix))

    enter, leave = index(plant, "fmi2EnterInitializationMode"), index(plant, "fmi2ExitInit")
    u_vrs = [master.plant_info.vr(f"U{i}") for i in range(1, 5)]
    set_u = [
        i
        for i, m in enumerate(plant)
        if m.startswith("fmi2SetReal") and f"vr=[{', '.join(map(str, u_vrs))}]" in m
    ]
    assert set_u, plant[: leave + 2]
    assert enter < set_u[0] < leave, plant[: leave + 2]
    assert repr(float(res["U4"][0])) in plant[set_u[0]]  # the controller's U4(t_0)
    c_enter, c_leave = index(ctrl, "fmi2EnterInitializationMode"), index(ctrl, "fmi2ExitInit")
    set_x = [i for i, m in enumerate(ctrl) if m.startswith("fmi2SetReal")]
    assert c_enter < set_x[0] < c_leave
    assert "0.2" in ctrl[set_x[0]]  # the plant's z(t_0)
    if interface == ME:  # the initial event iteration follows, then continuous time
        rest = plant[leave + 1 :]
        assert rest[0].startswith("fmi2NewDiscreteStates")
        assert any(m.startswith("fmi2EnterContinuousTimeMode") for m in rest)


@pytest.mark.parametrize("interface", ["CoSimulation", ME])
def test_the_plant_outputs_at_t0_reflect_the_inputs_set_in_initialization(
    master: ClosedLoopMaster, interface: str, plant_info
) -> None:
    """der(true_dz) at t_0 is U4(t_0)*cos(phi0)*cos(theta0)/m - g with the controller's U4(t_0),
    not the start value of U4 (hover thrust, der(dz) ~ 0); the raw 2 m set-point (no reference
    shaper) makes the two differ clearly."""
    params = {"dist_enabled": False, "inertia_enabled": False, "phi0": 0.1, "z0": 0.2}
    res = master.run(
        stop=0.01,
        plant_params=params,
        controller_params={"reference_shaper": False},
        record=["der(true_dz)"],
        plant_interface=interface,
        solver="rk4",
        progress=False,
    )
    u4 = res["U4"][0]
    assert abs(u4 - plant_info.start("U4")) > 1.0
    expected = u4 * math.cos(0.1) / plant_info.start("m") - plant_info.start("g")
    assert res["der(true_dz)"][0] == pytest.approx(expected, rel=1e-12)
