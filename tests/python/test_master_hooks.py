"""The master's hooks: measurement transform (sensor noise), FMU log capture, call paths."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from ndosmc_sim.master import ClosedLoopMaster, gaussian_noise


def test_direct_and_fmpy_call_paths_give_the_same_run(master: ClosedLoopMaster) -> None:
    a = master.run(stop=0.3, progress=False)
    b = master.run(stop=0.3, progress=False, fmi_calls="fmpy")
    assert np.array_equal(a.data, b.data)
    j = master.run(stop=0.3, progress=False, order="jacobi")
    jf = master.run(stop=0.3, progress=False, order="jacobi", fmi_calls="fmpy")
    assert np.array_equal(j.data, jf.data)
    with pytest.raises(ValueError, match="fmi_calls"):
        master.run(stop=0.1, fmi_calls="nope")  # type: ignore[arg-type]


def test_measurement_transform_sees_the_true_state_and_feeds_the_controller(
    master: ClosedLoopMaster,
) -> None:
    seen: list[tuple[float, np.ndarray]] = []

    def spy(t: float, x: np.ndarray) -> np.ndarray:
        assert not x.flags.writeable
        seen.append((t, x.copy()))
        return x

    clean = master.run(stop=0.1, progress=False)
    same = master.run(stop=0.1, progress=False, measurement_transform=spy)
    assert np.array_equal(clean.data, same.data)  # identity transform: the same run
    # once at the initial exchange, once per step, once at the last point
    assert len(seen) == len(clean) + 1
    assert np.array_equal(seen[-1][1], clean.data[-1, :8])
    noisy = master.run(stop=0.1, progress=False, measurement_transform=gaussian_noise(1e-4, 3))
    again = master.run(stop=0.1, progress=False, measurement_transform=gaussian_noise(1e-4, 3))
    assert np.array_equal(noisy.data, again.data)  # seeded
    assert not np.array_equal(noisy["U1"], clean["U1"])  # the controller saw the noise
    assert noisy["phi"][0] == clean["phi"][0]  # the record keeps the true plant state
    with pytest.raises(ValueError, match="sigma"):
        gaussian_noise(-1.0)


def test_fmu_messages_reach_on_log(master: ClosedLoopMaster) -> None:
    messages: list[tuple[str, int, str, str]] = []
    with pytest.raises(FMICallException):
        master.run(stop=0.1, plant_params={"m": -1.0}, on_log=lambda *m: messages.append(m))
    assert any(
        inst == "plant" and status == 3 and "m = -1" in text for inst, status, _, text in messages
    )
    # a normal run afterwards logs nothing and prints nothing
    messages.clear()
    master.run(stop=0.1, progress=False, on_log=lambda *m: messages.append(m))
    assert messages == []
