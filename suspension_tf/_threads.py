"""BLAS on one thread, for code whose matrices are small or that shares the cores.

OpenBLAS's worker threads spin for a while after each threaded call. Inside a vehicle's
linearization (tens of states) that spinning slowed it 1.7–1.9× on two cores; right before a
compiled Monte Carlo it took the cores from numba's threads and slowed the kernel 2.3–2.6×
(``benchmarks/bench_vehicle.py`` measures both). Limiting BLAS to one thread (threadpoolctl)
keeps its threads asleep. The derived closure's series on three grid states (a few hundred
unknowns, refactorized as its reference moves) ran 2.5–3× faster so
(``benchmarks/bench_core.py``, its lift-off case).

The controller that finds the BLAS libraries is built once: building it costs about 1.5 ms,
a limit on it a few microseconds, and every BLAS the package uses (numpy's, scipy's) is loaded
by its import, before the first call.
"""

from __future__ import annotations

import contextlib
import functools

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
    controller = _controller()
    if controller is None:  # pragma: no cover - a dependency; without it, only slower
        return contextlib.nullcontext()
    return controller.limit(limits=1, user_api="blas")


@functools.cache
def _controller():
    try:
        from threadpoolctl import ThreadpoolController
    except ImportError:  # pragma: no cover
        return None
    return ThreadpoolController()
