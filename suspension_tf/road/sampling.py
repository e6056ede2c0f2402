"""Checks and resampling of profile samples (distance, elevation), shared by the road layer."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["REGULAR_TOLERANCE", "checked_samples", "is_regular", "regular_samples"]

REGULAR_TOLERANCE = 1e-6
"""Relative spread of the spacing below which a profile counts as regular."""


def _vector(name, value):
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be an array of numbers (m)") from None
    if arr.ndim != 1:
        raise ParameterError(f"{name} must be one-dimensional, got shape {arr.shape}")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise ParameterError(
            f"{name} must be finite: {arr[bad[0]]!r} at sample {int(bad[0])} "
            f"({bad.size} non-finite value(s))"
        )
    return arr


def checked_samples(distance, elevation):
    """(distance, elevation) as float arrays, checked: same length, >= 2 samples, finite,
    distances strictly increasing (the first bad sample named)."""
    x = _vector("distance", distance)
    y = _vector("elevation", elevation)
    if x.size != y.size:
        raise ParameterError(
            f"distance and elevation must have the same length, got {x.size} and {y.size}"
        )
    if x.size < 2:
        raise ParameterError(f"a profile needs at least 2 samples, got {x.size}")
    step = np.diff(x)
    if not np.all(step > 0.0):
        i = int(np.flatnonzero(~(step > 0.0))[0])
        what = "duplicate" if step[i] == 0.0 else "decreasing"
        raise ParameterError(
            f"distance must be strictly increasing: {what} distance at sample {i + 1} "
            f"({x[i]!r} m then {x[i + 1]!r} m)"
        )
    return x, y


def is_regular(distance) -> bool:
    """True when every spacing equals the median spacing to a relative 1e-6."""
    step = np.diff(distance)
    med = np.median(step)
    return bool(np.all(np.abs(step - med) <= REGULAR_TOLERANCE * med))


def regular_samples(distance, elevation, spacing=None):
    """The samples linearly interpolated on a regular grid (default: the median spacing), m."""
    if spacing is None and is_regular(distance):
        return distance, elevation
    h = float(np.median(np.diff(distance))) if spacing is None else float(spacing)
    if not (np.isfinite(h) and h > 0.0):
        raise ParameterError(f"spacing must be a positive length in m, got {spacing!r}")
    n = int(np.floor((distance[-1] - distance[0]) / h + 1e-9)) + 1
    x = distance[0] + h * np.arange(n)
    return x, np.interp(x, distance, elevation)
