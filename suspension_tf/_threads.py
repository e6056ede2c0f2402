"""BLAS on one thread, for code whose matrices are small or that shares the cores.

OpenBLAS's worker threads spin for a while after each threaded call. Inside a vehicle's
linearization (tens of states) that spinning slowed it 1.7–1.9× on two cores; right before a
compiled Monte Carlo it took the cores from numba's threads and slowed the kernel 2.3–2.6×
(``benchmarks/bench_vehicle.py`` measures both). Limiting BLAS to one thread (threadpoolctl)
keeps its threads asleep.
"""

from __future__ import annotations

import contextlib

__all__ = ["one_blas_thread"]


def one_blas_thread():
    """A context in which BLAS runs on the calling thread only.

    Examples
    --------
    >>> import numpy as np
    >>> with one_blas_thread():
    ...     float(np.linalg.det(np.eye(3)))
    1.0
    """
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - a dependency; without it, only slower
        return contextlib.nullcontext()
    return threadpool_limits(1, user_api="blas")
