"""suspension_tf: statistical linearization of a hydropneumatic quarter car on ISO 8608 roads.

The public names, in the order of the method: parameters → road → linear quarter car →
spectra (with the James integral) → linearization.
"""

from .batch import BatchResult, linearize_batch, sweep
from .closed_forms import car_variances, white_road_damping, white_road_variances
from .errors import (
    ConvergenceError,
    GasVolumeExhaustedError,
    LinearizationError,
    MissingDependencyError,
    NoRealSolutionError,
    ParameterError,
    SuspensionTFError,
    SuspensionTFWarning,
    UnstableSystemError,
)
from .james import james_integral
from .linearization import LinearizationResult, linearize
from .parameters import STANDARD_GRAVITY, HydropneumaticSuspension
from .quarter_car import RESPONSES, DimensionlessParameters, QuarterCar, transfer_polynomials
from .road import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES, ISO8608Road
from .spectra import (
    Covariance,
    ResponseSpectra,
    batch_rms,
    covar,
    output_covariance,
    response_psd,
    rms_james,
    rms_lyapunov,
    rms_quadrature,
    weighted_rms,
)

__version__ = "0.2.0"

__all__ = [
    "REFERENCE_SPATIAL_FREQUENCY",
    "RESPONSES",
    "ROAD_CLASSES",
    "STANDARD_GRAVITY",
    "BatchResult",
    "ConvergenceError",
    "Covariance",
    "DimensionlessParameters",
    "GasVolumeExhaustedError",
    "HydropneumaticSuspension",
    "ISO8608Road",
    "LinearizationError",
    "LinearizationResult",
    "MissingDependencyError",
    "NoRealSolutionError",
    "ParameterError",
    "QuarterCar",
    "ResponseSpectra",
    "SuspensionTFError",
    "SuspensionTFWarning",
    "UnstableSystemError",
    "batch_rms",
    "car_variances",
    "covar",
    "james_integral",
    "linearize",
    "linearize_batch",
    "output_covariance",
    "response_psd",
    "rms_james",
    "rms_lyapunov",
    "rms_quadrature",
    "sweep",
    "transfer_polynomials",
    "weighted_rms",
    "white_road_damping",
    "white_road_variances",
]
