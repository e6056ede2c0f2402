"""The equivalent linear system and its statistics.

The quarter car of Eq. 24 as a state-space system and transfer functions, its covariance
(Lyapunov), response PSDs, the James integral, closed-form variances, the ISO 2631-1 comfort
weighting and the risk metrics (lift-off, Rice rates, stroke) of a Gaussian response.
"""

from .closed_forms import (
    car_variances,
    deflection_variances,
    velocity_rate_variance,
    white_road_damping,
    white_road_variances,
)
from .james import james_integral
from .metrics import (
    METRIC_UNITS,
    RMS_NAMES,
    lift_off_probability,
    response_rms,
    stroke_metrics,
    weighted_acceleration_variance,
)
from .quarter_car import QuarterCar
from .spectra import (
    Covariance,
    ResponseSpectra,
    batch_rms,
    covar,
    output_covariance,
    response_psd,
    rms,
    rms_james,
    rms_lyapunov,
    rms_quadrature,
    weighted_rms,
)
from .transfer import (
    DISPLACEMENT_OUTPUTS,
    RESPONSE_UNITS,
    RESPONSES,
    DimensionlessParameters,
    transfer_polynomials,
)
from .weighting import (
    COMFORT_REACTIONS,
    WEIGHTINGS,
    WeightingParameters,
    comfort_reaction,
    frequency_weighting,
    weighted_variance,
    weighting_filter,
    weighting_sections,
)

__all__ = [
    "COMFORT_REACTIONS",
    "DISPLACEMENT_OUTPUTS",
    "METRIC_UNITS",
    "RESPONSES",
    "RESPONSE_UNITS",
    "RMS_NAMES",
    "WEIGHTINGS",
    "Covariance",
    "DimensionlessParameters",
    "QuarterCar",
    "ResponseSpectra",
    "WeightingParameters",
    "batch_rms",
    "car_variances",
    "comfort_reaction",
    "covar",
    "deflection_variances",
    "frequency_weighting",
    "james_integral",
    "lift_off_probability",
    "output_covariance",
    "response_psd",
    "response_rms",
    "rms",
    "rms_james",
    "rms_lyapunov",
    "rms_quadrature",
    "stroke_metrics",
    "transfer_polynomials",
    "velocity_rate_variance",
    "weighted_acceleration_variance",
    "weighted_rms",
    "weighted_variance",
    "weighting_filter",
    "weighting_sections",
    "white_road_damping",
    "white_road_variances",
]
