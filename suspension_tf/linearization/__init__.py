"""Statistical linearization: force elements' equivalents, closures, the fixed point, validity.

One engine (:mod:`.evaluation` over :mod:`.fixed_point`) serves the scalar :func:`linearize`
and :func:`linearize_batch`: a scalar call is a batch of one, bit for bit.
"""

from .batch import BatchResult, linearize_batch, sweep
from .quarter_car import SPRINGS, LinearizationResult, linearize
from .validity import DOCUMENTED_ACCURACY, THRESHOLDS, ValidityWarning

__all__ = [
    "DOCUMENTED_ACCURACY",
    "SPRINGS",
    "THRESHOLDS",
    "BatchResult",
    "LinearizationResult",
    "ValidityWarning",
    "linearize",
    "linearize_batch",
    "sweep",
]
