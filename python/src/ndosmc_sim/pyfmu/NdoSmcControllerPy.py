"""PythonFMU slave of the controller: :class:`pymodel.NdoSmcModel` behind FMI 2.0 CS.

Built by :func:`ndosmc_sim.pyfmu.build_python_fmus`; ``pymodel.py`` is bundled next to this
script. Variables: inputs ``phi .. dz``, outputs ``U1..U4``, ``d_hat1..d_hat4`` and
``phi_ref theta_ref psi_ref z_ref`` (the Rust NdoSmcController FMU's names), parameter
``mode``. Direct feedthrough as in the Rust FMU: setting an input marks the outputs stale; the
next output read computes ``U(t)`` from the latest measurement. Start values (parameters,
inputs) and the enumerations are the Rust FMU's, read from ``fmu_metadata.json`` (generated
from its model description when the package is built).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from pymodel import STATE_NAMES, NdoSmcModel
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

METADATA = json.loads(Path(__file__).with_name("fmu_metadata.json").read_text(encoding="utf-8"))


class NdoSmcControllerPy(Fmi2Slave):
    """The NDOSMC controller (three modes, project tuning) in Python."""

    author = "ndosmc-sim"
    description = "NDOSMC controller, NumPy port of the Rust FMU (benchmark baseline)"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        params, inputs = METADATA["controller"], METADATA["controller_inputs"]
        self.mode = int(params["mode"])
        self._meas = np.array([float(inputs[n]) for n in STATE_NAMES])
        self._time = 0.0
        self._model: NdoSmcModel | None = None
        self._dirty = True
        self._out = np.zeros(12)
        self._out[3] = float(params["m"]) * float(params["g"])  # hover thrust before init
        for i, name in enumerate(STATE_NAMES):
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.input,
                    variability=Fmi2Variability.continuous,
                    getter=lambda i=i: float(self._meas[i]),
                    setter=lambda v, i=i: self._set_input(i, v),
                )
            )
        names = [f"U{i}" for i in range(1, 5)] + [f"d_hat{i}" for i in range(1, 5)]
        names += ["phi_ref", "theta_ref", "psi_ref", "z_ref"]
        for j, name in enumerate(names):
            self.register_variable(
                Real(
                    name,
                    causality=Fmi2Causality.output,
                    variability=Fmi2Variability.continuous,
                    getter=lambda j=j: float(self._outputs()[j]),
                )
            )
        self.register_variable(
            Integer("mode", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        )

    def _set_input(self, i: int, value: float) -> None:
        self._meas[i] = value
        self._dirty = True

    def _outputs(self) -> np.ndarray:
        if self._dirty and self._model is not None:
            self._model.set_measurement(self._meas.copy())
            o = self._model.output(self._time)
            self._out = np.concatenate([o.u, o.d_hat, o.reference])
            self._dirty = False
        return self._out

    def setup_experiment(self, start_time: float, stop_time: Any, tolerance: Any) -> None:
        """Start time of the controller."""
        del stop_time, tolerance
        self._time = float(start_time)

    def exit_initialization_mode(self) -> None:
        """Build the controller from the parameters and the inputs set so far."""
        self._model = NdoSmcModel(
            METADATA["controller"], METADATA["enumerations"], {"mode": int(self.mode)}
        )
        self._model.initialize(self._time, self._meas.copy())
        self._dirty = True

    def do_step(self, current_time: float, step_size: float) -> bool:
        """Advance the controller (nominal model) over the step."""
        assert self._model is not None
        self._model.set_measurement(self._meas.copy())
        try:
            # What is applied over the step is what a read now returns, read or not.
            applied = self._model.output(current_time).u
            self._model.advance(current_time, step_size, applied)
        except (ValueError, ArithmeticError) as exc:
            self.log(str(exc))
            return False
        self._time = current_time + step_size
        self._dirty = True
        return True
