"""Checks and settings the quarter car's and the vehicle's Monte Carlo share."""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError, SuspensionTFError, check_nonnegative, check_positive

__all__ = ["DEFAULT_MAX_STEPS", "SIM_SPRINGS", "SimulationError"]

SIM_SPRINGS = ("exact", "taylor")
_MIN_EPS = 1e-4  # m/s: the friction's smallest smoothing velocity


class SimulationError(SuspensionTFError, ArithmeticError):
    """A time-domain run failed (non-finite state)."""


def _check_int(name, value, low):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ParameterError(f"{name} must be an int >= {low}, got {value!r}")
    return int(value)


DEFAULT_MAX_STEPS = 2e11
MAX_HISTORY_SAMPLES = 2e7
_STEP_RATE = 3e7  # trajectory-steps/s on two cores (benchmarks/bench_simulation.py)


def _check_step_count(runs, duration, transient, dt, max_steps):
    """Refuse a run whose step count is absurd before allocating or starting anything."""
    if isinstance(max_steps, bool) or not (isinstance(max_steps, (int, float)) and max_steps > 0):
        raise ParameterError(f"max_steps must be a number > 0, got {max_steps!r}")
    steps = runs * (duration + transient) / dt
    if steps > max_steps:
        hours = steps / _STEP_RATE / 3600.0
        raise ParameterError(
            f"{runs} runs x ({duration:g} s + {transient:g} s transient) / dt {dt:g} s is "
            f"{steps:.3g} trajectory-steps, above max_steps = {max_steps:.3g} (about "
            f"{hours:.3g} h at {_STEP_RATE:.0e} steps/s); shorten the run or raise max_steps"
        )


def _validate(duration, dt, transient, runs):
    duration = check_positive("duration", duration, "s")
    dt = check_positive("dt", dt, "s")
    transient = check_nonnegative("transient", transient, "s")
    if duration < 2 * dt:
        raise ParameterError(f"duration {duration} s must span at least 2 steps of dt = {dt} s")
    return duration, dt, transient, _check_int("runs", runs, 2)


def step_rate(runs, duration, transient, dt, elapsed):
    """Trajectory-steps per second of wall time (transient included) of a Monte Carlo."""
    steps = runs * round((duration + transient) / dt)
    return steps / elapsed if elapsed > 0 else math.inf
