"""_threads: BLAS limited to the calling thread inside the context, restored after it."""

import pytest

from suspension_tf._threads import one_blas_thread

threadpoolctl = pytest.importorskip("threadpoolctl")


def _blas_threads():
    return [p["num_threads"] for p in threadpoolctl.threadpool_info() if p["user_api"] == "blas"]


def test_blas_runs_on_one_thread_inside_and_as_before_after():
    import numpy as np

    np.linalg.det(np.eye(2))  # BLAS loaded, so that threadpoolctl sees it
    with threadpoolctl.threadpool_limits(2, user_api="blas"):  # two even on a one-core machine
        before = _blas_threads()
        assert before and all(n == 2 for n in before), before
        with one_blas_thread():
            assert _blas_threads() == [1] * len(before)
        assert _blas_threads() == before
