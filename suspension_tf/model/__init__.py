"""What is analysed: the strut, its force laws and the quarter car that carries it.

Nothing here knows about roads, spectra or linearization: these are the parameters and the
pointwise force laws (gas spring, orifice, damper table, Coulomb friction, bump stops) that the
layers above take as their input.
"""

from .damper_table import DamperTable
from .strut import STRUT_FIELD_UNITS, Strut, StrutArrays
from .suspension import PAPER_GAS_PRESSURE, STANDARD_GRAVITY, HydropneumaticSuspension
from .vehicle import Axle, Vehicle

__all__ = [
    "PAPER_GAS_PRESSURE",
    "STANDARD_GRAVITY",
    "STRUT_FIELD_UNITS",
    "Axle",
    "DamperTable",
    "HydropneumaticSuspension",
    "Strut",
    "StrutArrays",
    "Vehicle",
]
