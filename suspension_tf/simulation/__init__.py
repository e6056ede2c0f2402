"""The nonlinear model in time: Monte Carlo of the quarter car (the compiled kernel inside).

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

__all__ = [
    "MonteCarloResult",
    "SimulationError",
    "TimeHistory",
    "TimeStepCheck",
    "check_time_step",
    "max_time_step",
    "simulate",
    "time_history",
]
