import math

import pytest

from suspension_tf.errors import (
    ConvergenceError,
    LinearizationError,
    NoRealSolutionError,
    ParameterError,
    check_nonnegative,
    check_positive,
)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf, -math.inf, "abc", None])
def test_check_positive_rejects_with_name_and_value(bad):
    with pytest.raises(ParameterError, match=r"speed must be .*got"):
        check_positive("speed", bad, "m/s")


def test_check_positive_accepts_and_converts():
    assert check_positive("x", 3) == 3.0
    assert check_nonnegative("x", 0) == 0.0
    with pytest.raises(ParameterError, match=">= 0"):
        check_nonnegative("friction_force", -1.0, "N")


def test_error_hierarchy():
    assert issubclass(ParameterError, ValueError)
    assert issubclass(NoRealSolutionError, LinearizationError)
    err = ConvergenceError("no", history=((1.0, 2.0, 0.1),))
    assert err.history[0][2] == 0.1
