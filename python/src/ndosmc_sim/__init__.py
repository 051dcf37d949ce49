"""ndosmc_sim: Python side of the NDOSMC quadrotor project.

Validation harness, closed-loop co-simulation master on fmpy, metrics, figures, the paper
reproduction (Maqsood & Qu, "Nonlinear Disturbance Observer Based Sliding Mode Control of
Quadrotor Helicopter") and the SSP packaging of the two FMUs ``dist/Quadrotor.fmu`` and
``dist/NdoSmcController.fmu``.
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__"]
