"""suspension_tf: statistical linearization of a hydropneumatic suspension on ISO 8608 roads.

The public names, in the order of the method and of the layers (``docs/architecture.md``):
model → road → linear system → linearization → (``simulation``, ``design``) → front ends.
"""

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
from .linear.closed_forms import car_variances, white_road_damping, white_road_variances
from .linear.james import james_integral
from .linear.quarter_car import QuarterCar
from .linear.spectra import (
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
from .linear.transfer import RESPONSES, DimensionlessParameters, transfer_polynomials
from .linearization.batch import BatchResult, linearize_batch, sweep
from .linearization.quarter_car import LinearizationResult, linearize
from .model.damper_table import DamperTable
from .model.strut import Strut
from .model.suspension import STANDARD_GRAVITY, HydropneumaticSuspension
from .model.vehicle import Axle, Vehicle
from .road.iri import iri
from .road.iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES, ISO8608Road
from .road.measured import MeasuredRoad
from .road.profile import RoadProfile

__version__ = "0.2.0"

__all__ = [
    "REFERENCE_SPATIAL_FREQUENCY",
    "RESPONSES",
    "ROAD_CLASSES",
    "STANDARD_GRAVITY",
    "Axle",
    "BatchResult",
    "ConvergenceError",
    "Covariance",
    "DamperTable",
    "DimensionlessParameters",
    "GasVolumeExhaustedError",
    "HydropneumaticSuspension",
    "ISO8608Road",
    "LinearizationError",
    "LinearizationResult",
    "MeasuredRoad",
    "MissingDependencyError",
    "NoRealSolutionError",
    "ParameterError",
    "QuarterCar",
    "ResponseSpectra",
    "RoadProfile",
    "Strut",
    "SuspensionTFError",
    "SuspensionTFWarning",
    "UnstableSystemError",
    "Vehicle",
    "batch_rms",
    "car_variances",
    "covar",
    "iri",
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
