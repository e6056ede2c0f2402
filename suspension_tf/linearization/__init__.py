"""Statistical linearization: force elements' equivalents, closures, the fixed point, validity.

One engine (:mod:`.evaluation` over :mod:`.fixed_point`) serves the scalar :func:`linearize`
and :func:`linearize_batch`: a scalar call is a batch of one, bit for bit.
:func:`maximum_entropy_closure` is the derived moment closure of docs/theory.md, section 9,
for small systems (not yet what the car's ``closure="non-gaussian"`` runs).
"""

from .batch import BatchResult, linearize_batch, sweep
from .moment_closure import MomentClosureResult, maximum_entropy_closure
from .quarter_car import SPRINGS, LinearizationResult, linearize
from .validity import DOCUMENTED_ACCURACY, THRESHOLDS, ValidityWarning

__all__ = [
    "DOCUMENTED_ACCURACY",
    "SPRINGS",
    "THRESHOLDS",
    "BatchResult",
    "LinearizationResult",
    "MomentClosureResult",
    "ValidityWarning",
    "linearize",
    "linearize_batch",
    "maximum_entropy_closure",
    "sweep",
]
