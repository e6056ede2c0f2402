"""Whole vehicles: a rigid body on axles, a strut and a tire at each wheel, on one or two tracks.

The body: mass M, pitch inertia Iy and (two tracks) roll inertia Ix about the centre of gravity
(CG); heave z (m, up), pitch θ (rad, positive when the front goes up), roll φ (rad, positive when
the left side goes up). A body point at (x, y) — x forward of the CG, y to the left, m — moves
z + x θ + y φ. Axle i at x_i carries one wheel at y = 0 (one track: the half car, the bicycle
model) or, with a track width B_i, two wheels at y = ±B_i/2. Each wheel has the axle's unsprung
mass m_u, a linear tire kt (w − z_u) and the axle's :class:`~.strut.Strut`, whose deflection is
z2 = z_u − (z + x θ + y φ) (compression positive), charged for the wheel's static load W.

Static loads: two axles share M g by the lever rule (front M g b/(a+b), rear M g a/(a+b)); with
more axles the vehicle is statically indeterminate and the axle loads are given (they must sum to
M g and have no moment about the CG). Two wheels of an axle share its load equally.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

from ..errors import ParameterError, check_positive
from .strut import Strut
from .suspension import STANDARD_GRAVITY, TIRE_CONTACTS

__all__ = ["Axle", "Vehicle", "Wheel"]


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
        B, m: two wheels at y = ±B/2 (left and right tracks), each with this axle's unsprung
        mass, tire stiffness and strut. Without it, one wheel at y = 0.
    tire_contact : {"bilateral", "unilateral"}, optional
        ``"unilateral"``: the tires only push (their force kt (w − z_u) + W + m_u g never
        below zero), so the wheels leave the road; ``"bilateral"`` (default), the paper's.
    """

    position: float
    unsprung_mass: float
    tire_stiffness: float
    strut: Strut
    track_width: float | None = None
    tire_contact: str = "bilateral"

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
            object.__setattr__(
                self, "track_width", check_positive("track_width", self.track_width, "m")
            )
        if self.tire_contact not in TIRE_CONTACTS:
            raise ParameterError(
                f"tire_contact must be one of {', '.join(TIRE_CONTACTS)}, got {self.tire_contact!r}"
            )


@dataclass(frozen=True)
class Wheel:
    """One wheel of a :class:`Vehicle`: where it is, what it carries and what it is made of.

    ``side`` is ``"left"`` (y > 0), ``"right"`` or ``None`` (one track); ``axle`` the index of
    its axle from the front; ``static_load`` W, N (the strut is charged for it; the tire
    carries W + m_u g).
    """

    name: str
    axle: int
    x: float
    y: float
    side: str | None
    static_load: float
    unsprung_mass: float
    tire_stiffness: float
    strut: Strut
    tire_contact: str = "bilateral"


def _points(points, two_tracks):
    """{name: (x, y)} from {name: x or (x, y)}; one track: y must be 0."""
    out = {}
    for name, where in (points or {}).items():
        xy = (where, 0.0) if isinstance(where, (int, float)) else tuple(where)
        if len(xy) != 2 or not all(isinstance(c, (int, float)) and math.isfinite(c) for c in xy):
            raise ParameterError(f"points[{name!r}] must be x or (x, y) in m, got {where!r}")
        if xy[1] != 0.0 and not two_tracks:
            raise ParameterError(
                f"points[{name!r}]: y = {xy[1]!r} m, but a vehicle on one track has no roll; "
                "give y = 0, or give the axles a track_width"
            )
        out[str(name)] = (float(xy[0]), float(xy[1]))
    return out


def _two_axles(a, b, strut, mu, kt, rear_strut, rear_mu, rear_kt, widths, tire_contact):
    front_w, rear_w = widths or (None, None)
    return [
        Axle(a, mu, kt, strut, track_width=front_w, tire_contact=tire_contact),
        Axle(-b, mu if rear_mu is None else rear_mu, kt if rear_kt is None else rear_kt,
             strut if rear_strut is None else rear_strut, track_width=rear_w,
             tire_contact=tire_contact),
    ]  # fmt: skip


@dataclass(frozen=True)
class Vehicle:
    """A rigid body on axles, each wheel with its strut and tire, on one or two tracks.

    Parameters
    ----------
    body_mass : float
        Sprung mass M, kg.
    pitch_inertia : float
        Iy about the CG, kg·m².
    axles : sequence of Axle
        From the front; at least two, at distinct positions; all with a track width (two
        tracks) or none (one track).
    roll_inertia : float, optional
        Ix about the CG, kg·m²; needed with two tracks.
    axle_loads : sequence of float, optional
        Static load of each axle, N (needed with three or more axles); two wheels share it.
    points : dict, optional
        Named body points whose vertical acceleration is an output, ``{"driver": (2.5, 0.6)}``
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
    >>> car = Vehicle(1200.0, 1800.0, [Axle(1.2, 40.0, 2e5, strut, track_width=1.5),
    ...                                Axle(-1.4, 40.0, 2e5, strut, track_width=1.5)],
    ...               roll_inertia=450.0)
    >>> car.wheel_names
    ('front_left', 'front_right', 'rear_left', 'rear_right')
    """

    body_mass: float
    pitch_inertia: float
    axles: tuple
    roll_inertia: float | None = None
    axle_loads: tuple | None = None
    points: dict | None = None
    gravity: float = STANDARD_GRAVITY
    static_loads: tuple = field(init=False, repr=False, compare=False)
    wheels: tuple = field(init=False, repr=False, compare=False)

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
        widths = [a.track_width for a in axles]
        if any(w is None for w in widths) and any(w is not None for w in widths):
            raise ParameterError(
                f"track_width: give every axle a track width (two tracks) or none (one "
                f"track), got {widths}"
            )
        two = widths[0] is not None
        if two:
            if self.roll_inertia is None:
                raise ParameterError("roll_inertia: needed with two tracks (kg·m² about the CG)")
            ix = check_positive("roll_inertia", self.roll_inertia, "kg·m²")
            object.__setattr__(self, "roll_inertia", ix)
        elif self.roll_inertia is not None:
            raise ParameterError(
                f"roll_inertia = {self.roll_inertia!r}: a vehicle on one track has no roll; "
                "give the axles a track_width or leave roll_inertia out"
            )
        object.__setattr__(self, "axles", axles)
        object.__setattr__(self, "static_loads", self._loads(xs))
        object.__setattr__(self, "points", _points(self.points, two))
        object.__setattr__(self, "wheels", self._wheels())

    @classmethod
    def half_car(cls, body_mass, pitch_inertia, a, b, strut, unsprung_mass, tire_stiffness, *,
                 rear_strut=None, rear_unsprung_mass=None, rear_tire_stiffness=None,
                 points=None, tire_contact="bilateral",
                 gravity=STANDARD_GRAVITY) -> Vehicle:  # fmt: skip
        """Two axles on one track: the front ``a`` m ahead of the CG, the rear ``b`` m behind.

        The rear takes the front's strut, unsprung mass (kg) and tire stiffness (N/m) unless
        given its own.

        Examples
        --------
        >>> truck = Vehicle.half_car(6500.0, 2.2e4, 1.8, 2.2, Strut.paper(), 650.0, 7.8e5)
        >>> [a.position for a in truck.axles]
        [1.8, -2.2]
        """
        return cls(body_mass, pitch_inertia,
                   _two_axles(a, b, strut, unsprung_mass, tire_stiffness, rear_strut,
                              rear_unsprung_mass, rear_tire_stiffness, None, tire_contact),
                   points=points, gravity=gravity)  # fmt: skip

    @classmethod
    def full_car(cls, body_mass, pitch_inertia, roll_inertia, a, b, track_width, strut,
                 unsprung_mass, tire_stiffness, *, rear_strut=None, rear_unsprung_mass=None,
                 rear_tire_stiffness=None, rear_track_width=None, points=None,
                 tire_contact="bilateral", gravity=STANDARD_GRAVITY) -> Vehicle:  # fmt: skip
        """Two axles on two tracks (four corners): as :meth:`half_car`, with the roll inertia
        (kg·m²) and the track width (m; the rear's own if given).

        Examples
        --------
        >>> car = Vehicle.full_car(1300.0, 2000.0, 480.0, 1.1, 1.5, 1.5, Strut.paper(), 38.0,
        ...                        2.0e5)
        >>> car.wheel_names[:2]
        ('front_left', 'front_right')
        """
        return cls(body_mass, pitch_inertia,
                   _two_axles(a, b, strut, unsprung_mass, tire_stiffness, rear_strut,
                              rear_unsprung_mass, rear_tire_stiffness,
                              (track_width, rear_track_width or track_width), tire_contact),
                   roll_inertia=roll_inertia, points=points, gravity=gravity)  # fmt: skip

    @property
    def two_tracks(self) -> bool:
        """True when the axles carry left and right wheels (the body rolls)."""
        return self.axles[0].track_width is not None

    def _wheels(self):
        n = len(self.axles)
        stems = ("front", "rear") if n == 2 else tuple(f"axle{i + 1}" for i in range(n))
        out = []
        for i, (axle, stem, load) in enumerate(zip(self.axles, stems, self.static_loads)):
            common = (axle.unsprung_mass, axle.tire_stiffness, axle.strut, axle.tire_contact)
            if axle.track_width is None:
                out.append(Wheel(stem, i, axle.position, 0.0, None, load, *common))
                continue
            half = 0.5 * axle.track_width
            for side, y in (("left", half), ("right", -half)):
                out.append(Wheel(f"{stem}_{side}", i, axle.position, y, side, 0.5 * load, *common))
        return tuple(out)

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
        """``front``, ``rear`` for two axles; ``axle1`` … ``axleN`` from the front for more; with
        two tracks each with ``_left`` and ``_right`` (``front_left``, …)."""
        return tuple(w.name for w in self.wheels)
