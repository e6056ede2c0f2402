"""The nonlinear model in time: Monte Carlo of the quarter car and of whole vehicles (compiled
kernels inside).

Needs the ``[simulation]`` extra (numba) to run; importing it does not.
"""

from .monte_carlo import (
    MonteCarloResult,
    SimulationError,
    TimeHistory,
    TimeStepCheck,
    check_time_step,
    max_time_step,
    simulate,
    time_history,
)
from .vehicle import VehicleMonteCarloResult, simulate_vehicle

__all__ = [
    "MonteCarloResult",
    "SimulationError",
    "TimeHistory",
    "TimeStepCheck",
    "VehicleMonteCarloResult",
    "check_time_step",
    "max_time_step",
    "simulate",
    "simulate_vehicle",
    "time_history",
]
