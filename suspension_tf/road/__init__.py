"""What excites the car: ISO 8608 road spectra, their shaping filters and realisations in time.

Every PSD here states its convention; ISO 8608's one-sided spatial PSD Gd(n) (m³, n in
cycles/m) is the default.
"""

from .iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES, ISO8608Road
from .realisation import RoadProfile, road_profile, road_step_parameters, sinusoid_profile

__all__ = [
    "REFERENCE_SPATIAL_FREQUENCY",
    "ROAD_CLASSES",
    "ISO8608Road",
    "RoadProfile",
    "road_profile",
    "road_step_parameters",
    "sinusoid_profile",
]
