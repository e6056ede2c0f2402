"""What excites the car: ISO 8608 road spectra, their shaping filters and realisations in time;
measured profiles, their IRI (ASTM E1926), spectrum and ISO 8608 class.

Every PSD here states its convention; ISO 8608's one-sided spatial PSD Gd(n) (m³, n in
cycles/m) is the default.
"""

from .iri import GOLDEN_CAR, IRIResult, iri, spectral_iri
from .iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES, ISO8608Road
from .measured import MeasuredRoad
from .profile import RoadProfile, example_profile
from .realisation import RoadTimeHistory, road_profile, road_step_parameters, sinusoid_profile
from .spectrum import (
    ISO8608_BAND,
    ISO8608Fit,
    ProfileSpectrum,
    fit_iso8608,
    profile_psd,
    road_class_of,
)
from .synthesis import synthetic_profile

__all__ = [
    "GOLDEN_CAR",
    "ISO8608_BAND",
    "REFERENCE_SPATIAL_FREQUENCY",
    "ROAD_CLASSES",
    "IRIResult",
    "ISO8608Fit",
    "ISO8608Road",
    "MeasuredRoad",
    "ProfileSpectrum",
    "RoadProfile",
    "RoadTimeHistory",
    "example_profile",
    "fit_iso8608",
    "iri",
    "profile_psd",
    "road_class_of",
    "road_profile",
    "road_step_parameters",
    "sinusoid_profile",
    "spectral_iri",
    "synthetic_profile",
]
