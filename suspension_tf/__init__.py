"""suspension_tf: statistical linearization of a hydropneumatic quarter car on ISO 8608 roads."""

from .errors import (
    ConvergenceError,
    GasVolumeExhaustedError,
    LinearizationError,
    NoRealSolutionError,
    ParameterError,
    SuspensionTFError,
    UnstableSystemError,
)
from .james import james_integral
from .parameters import HydropneumaticSuspension
from .quarter_car import RESPONSES, DimensionlessParameters, QuarterCar
from .road import ROAD_CLASSES, ISO8608Road
from .spectra import Covariance, ResponseSpectra, covar, response_psd

__version__ = "0.1.0"
