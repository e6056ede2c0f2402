"""Statistical linearization: force elements' equivalents, closures, the fixed point, validity.

One engine (:mod:`.evaluation` over :mod:`.fixed_point`) serves the scalar :func:`linearize`
and :func:`linearize_batch`: a scalar call is a batch of one, bit for bit.
:func:`quasi_moment_closure` and :func:`maximum_entropy_closure` are the derived moment
closures of docs/theory.md, section 9; :func:`derived_closure` applies them to the whole state
of the nonlinear quarter car, and its quasi-moment series is what ``closure="non-gaussian"``
runs (docs/derived-closure.md); ``closure="fitted"`` is the semi-empirical closure of
:mod:`.closure`.
"""

from .batch import BatchResult, linearize_batch, sweep
from .moment_closure import MomentClosureResult, maximum_entropy_closure
from .quarter_car import SPRINGS, LinearizationResult, linearize
from .quarter_car_closure import DerivedClosureResult, derived_closure
from .quasi_moment import QuasiMomentResult, quasi_moment_closure
from .validity import DOCUMENTED_ACCURACY, THRESHOLDS, ValidityWarning

__all__ = [
    "DOCUMENTED_ACCURACY",
    "SPRINGS",
    "THRESHOLDS",
    "BatchResult",
    "DerivedClosureResult",
    "LinearizationResult",
    "MomentClosureResult",
    "QuasiMomentResult",
    "ValidityWarning",
    "derived_closure",
    "linearize",
    "linearize_batch",
    "maximum_entropy_closure",
    "quasi_moment_closure",
    "sweep",
]
