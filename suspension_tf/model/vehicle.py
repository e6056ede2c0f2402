"""Whole vehicles on one road track: a rigid body on axles, a strut and a tire at each wheel.

The body: mass M, pitch inertia Iy about the centre of gravity (CG); heave z (m, up) and pitch θ
(rad, positive when the front goes up). A body point at x (m, forward of the CG) moves
z + x θ. Axle i at x_i carries one wheel (one track: the half car, the bicycle model) with
unsprung mass m_u, a linear tire kt (w_i − z_u) and a :class:`~.strut.Strut` whose deflection is
z2 = z_u − (z + x_i θ) (compression positive), charged for its static load W_i.

Static loads: two axles share M g by the lever rule (front M g b/(a+b), rear M g a/(a+b)); with
more axles the vehicle is statically indeterminate and the loads are given (they must sum to
M g and have no moment about the CG).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

from ..errors import ParameterError, check_positive
from .strut import Strut
from .suspension import STANDARD_GRAVITY

__all__ = ["Axle", "Vehicle"]


@dataclass(frozen=True)
class Axle:
    """An axle at ``position`` (m, forward of the CG) with one wheel on one track.

    Parameters
    ----------
    position : float
        x of the axle, m (positive forward of the CG).
    unsprung_mass : float
        Wheel mass m_u, kg.
    tire_stiffness : float
        Tire stiffness kt, N/m.
    strut : Strut
        The strut between body and wheel.
    track_width : float, optional
        Two wheels at ±B/2 (not implemented yet: one track only).
    """

    position: float
    unsprung_mass: float
    tire_stiffness: float
    strut: Strut
    track_width: float | None = None

    def __post_init__(self):
        x = float(self.position)
        if not math.isfinite(x):
            raise ParameterError(f"position must be a finite distance in m, got {self.position!r}")
        object.__setattr__(self, "position", x)
        for name, unit in (("unsprung_mass", "kg"), ("tire_stiffness", "N/m")):
            object.__setattr__(self, name, check_positive(name, getattr(self, name), unit))
        if not isinstance(self.strut, Strut):
            raise ParameterError(f"strut must be a Strut, got {type(self.strut).__name__}")
        if self.track_width is not None:
            raise ParameterError(
                "track_width: two tracks (left and right wheels) are not implemented yet; give "
                "one wheel per axle (track_width=None)"
            )


def _points(points):
    """{name: x} from {name: x or (x, y)}; one track: y must be 0."""
    out = {}
    for name, where in (points or {}).items():
        xy = (where, 0.0) if isinstance(where, (int, float)) else tuple(where)
        if len(xy) != 2 or not all(isinstance(c, (int, float)) and math.isfinite(c) for c in xy):
            raise ParameterError(f"points[{name!r}] must be x or (x, y) in m, got {where!r}")
        if xy[1] != 0.0:
            raise ParameterError(
                f"points[{name!r}]: y = {xy[1]!r} m, but a vehicle on one track has no roll; "
                "give y = 0 (two tracks are not implemented yet)"
            )
        out[str(name)] = float(xy[0])
    return out


@dataclass(frozen=True)
class Vehicle:
    """A rigid body on axles (one track), each wheel with its strut and tire.

    Parameters
    ----------
    body_mass : float
        Sprung mass M, kg.
    pitch_inertia : float
        Iy about the CG, kg·m².
    axles : sequence of Axle
        From the front; at least two, at distinct positions.
    axle_loads : sequence of float, optional
        Static load of each axle's strut, N (needed with three or more axles).
    points : dict, optional
        Named body points whose vertical acceleration is an output, ``{"driver": (2.5, 0.0)}``
        (x, y in m from the CG; one track: y = 0), or x alone.
    gravity : float, optional
        g, m/s².

    Examples
    --------
    >>> strut = Strut.paper()
    >>> truck = Vehicle(6500.0, 2.0e4, [Axle(1.8, 650.0, 7.8e5, strut),
    ...                                  Axle(-2.2, 650.0, 7.8e5, strut)])
    >>> [round(w) for w in truck.static_loads]  # N, by the lever rule
    [35059, 28684]
    """

    body_mass: float
    pitch_inertia: float
    axles: tuple
    axle_loads: tuple | None = None
    points: dict | None = None
    gravity: float = STANDARD_GRAVITY
    static_loads: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "body_mass", check_positive("body_mass", self.body_mass, "kg"))
        inertia = check_positive("pitch_inertia", self.pitch_inertia, "kg·m²")
        object.__setattr__(self, "pitch_inertia", inertia)
        object.__setattr__(self, "gravity", check_positive("gravity", self.gravity, "m/s²"))
        axles = tuple(self.axles)
        if len(axles) < 2 or not all(isinstance(a, Axle) for a in axles):
            raise ParameterError("axles must be two or more Axle objects, from the front")
        xs = [a.position for a in axles]
        if any(b >= a for a, b in itertools.pairwise(xs)):
            raise ParameterError(
                f"axles must be given from the front (positions decreasing), got {xs}"
            )
        object.__setattr__(self, "axles", axles)
        object.__setattr__(self, "static_loads", self._loads(xs))
        object.__setattr__(self, "points", _points(self.points))

    def _loads(self, xs):
        weight = self.body_mass * self.gravity
        if self.axle_loads is None:
            if len(xs) != 2:
                raise ParameterError(
                    "with three or more axles the static loads are indeterminate: give "
                    "axle_loads (N), summing to M g with no moment about the CG"
                )
            a, b = xs[0], -xs[1]
            if not (a > 0.0 and b > 0.0):
                raise ParameterError(
                    f"the CG must lie between the axles (front at x > 0, rear at x < 0), got "
                    f"positions {xs} m"
                )
            return (weight * b / (a + b), weight * a / (a + b))
        loads = tuple(float(w) for w in self.axle_loads)
        if len(loads) != len(xs) or not all(math.isfinite(w) and w > 0.0 for w in loads):
            raise ParameterError(
                f"axle_loads must be {len(xs)} positive loads in N, got {self.axle_loads!r}"
            )
        total, moment = sum(loads), sum(w * x for w, x in zip(loads, xs))
        if abs(total - weight) > 1e-6 * weight or abs(moment) > 1e-6 * weight * max(map(abs, xs)):
            raise ParameterError(
                f"axle_loads must sum to M g = {weight:.6g} N (they sum to {total:.6g} N) and "
                f"have no moment about the CG (they have {moment:.6g} N*m)"
            )
        return loads

    @property
    def wheel_names(self) -> tuple:
        """``front``, ``rear`` for two axles; ``axle1`` … ``axleN`` from the front for more."""
        if len(self.axles) == 2:
            return ("front", "rear")
        return tuple(f"axle{i + 1}" for i in range(len(self.axles)))
