"""Exceptions raised by suspension_tf.

Every error names the cause and the numbers that led to it, so that a message on its own
(for example one line on stderr from the command line) is enough to act on.
"""

from __future__ import annotations

import math

__all__ = [
    "ConvergenceError",
    "DesignError",
    "GasVolumeExhaustedError",
    "InfeasibleDesignError",
    "LinearizationError",
    "MissingDependencyError",
    "NoRealSolutionError",
    "ParameterError",
    "SuspensionTFError",
    "SuspensionTFWarning",
    "UnreachableTargetError",
    "UnstableSystemError",
    "check_positive",
]


class SuspensionTFError(Exception):
    """Base class of every error raised on purpose by suspension_tf."""


class SuspensionTFWarning(UserWarning):
    """A result was computed but lies where the method should not be trusted (see
    :mod:`suspension_tf.validity`); the message starts with the check's code."""


class ParameterError(SuspensionTFError, ValueError):
    """A parameter is outside its valid range (non-positive, NaN, infinite, unknown name...)."""


class MissingDependencyError(SuspensionTFError, ImportError):
    """An optional dependency (an extra of the package) is not installed."""


class UnstableSystemError(SuspensionTFError, ValueError):
    """A linear system is not asymptotically stable, so it has no stationary response."""


class LinearizationError(SuspensionTFError, ArithmeticError):
    """The statistical linearization has no solution or did not find one."""


class NoRealSolutionError(LinearizationError):
    """The equivalent-linearization equations have no real solution.

    With the two-term Taylor spring this happens when the deflection variance exceeds
    ``k1**2 / (4 k2**2)``: the equivalent stiffness ``sqrt(k1**2 - 4 k2**2 sigma**2)`` of
    Eq. 22 becomes imaginary.
    """


class GasVolumeExhaustedError(LinearizationError):
    """The suspension deflection reaches the gas-volume limit ``A z2 >= V0``."""


class ConvergenceError(LinearizationError):
    """The fixed-point iteration did not converge; ``history`` holds its iterates."""

    def __init__(self, message: str, history: tuple = ()):
        super().__init__(message)
        self.history = history


class DesignError(SuspensionTFError, ValueError):
    """A design task (matching, optimisation) has no answer."""


class UnreachableTargetError(DesignError):
    """No hardware reaches the target (ξe, γ); the message names the limit that stops it."""


class InfeasibleDesignError(DesignError):
    """No design within the bounds satisfies the constraints; the message names them."""


def _as_number(name, value) -> float:
    """A real number as a float; booleans, strings and other objects are refused."""
    import numbers

    if isinstance(value, (bool, str, bytes)) or not isinstance(value, numbers.Real):
        if not (hasattr(value, "dtype") and getattr(value, "shape", None) == ()
                and value.dtype.kind in "iuf"):  # fmt: skip
            raise ParameterError(f"{name} must be a number, got {value!r}")
    return float(value)


def check_positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and > 0, else raise :class:`ParameterError`.

    Parameters
    ----------
    name : str
        Parameter name used in the message.
    value : float
        Value to check.
    unit : str, optional
        SI unit shown in the message.

    Returns
    -------
    float
        The value.

    Examples
    --------
    >>> check_positive("speed", 20.0, "m/s")
    20.0
    """
    x = _as_number(name, value)
    if not math.isfinite(x) or x <= 0.0:
        suffix = f" {unit}" if unit else ""
        raise ParameterError(f"{name} must be finite and > 0{suffix}, got {value!r}")
    return x


def check_nonnegative(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and >= 0, else raise :class:`ParameterError`."""
    x = _as_number(name, value)
    if not math.isfinite(x) or x < 0.0:
        suffix = f" {unit}" if unit else ""
        raise ParameterError(f"{name} must be finite and >= 0{suffix}, got {value!r}")
    return x
