"""Vehicle descriptions in TOML: the body, its axles (each with its strut) and body points.

::

    [body]
    mass = 6500.0            # kg
    pitch_inertia = 2.0e4    # kg m^2 about the CG
    # roll_inertia = 4.0e3   # kg m^2 about the CG, needed with two tracks
    # axle_loads = [...]     # N, needed with three or more axles

    [points]
    driver = [2.5, 0.0]      # m: x forward of the CG, y to the left (one track: 0)

    [[axle]]
    position = 1.8           # m forward of the CG
    unsprung_mass = 650.0    # kg
    tire_stiffness = 7.8e5   # N/m
    # track_width = 2.0      # m: two wheels at y = +-1.0 (every axle or none)
    # tire_contact = "unilateral"   # tires that only push (default "bilateral")
    [axle.strut]             # the fields of suspension_tf.Strut, SI units
    piston_area = 0.0123
    gas_volume = 0.002
    hydraulic_damping = 1.7e5

Every error names the key (``axle[2].strut.gas_volume``), its value and what it must be.
"""

from __future__ import annotations

import pathlib

from ..errors import ParameterError
from .strut import STRUT_FIELD_UNITS, Strut
from .vehicle import Axle, Vehicle

__all__ = ["read_vehicle"]

_BODY = {"mass", "pitch_inertia", "roll_inertia", "axle_loads", "gravity"}
_AXLE = {"position", "unsprung_mass", "tire_stiffness", "strut", "track_width", "tire_contact"}


def _load(path):
    try:
        import tomllib
    except ModuleNotFoundError:  # pragma: no cover - Python 3.10
        try:
            import tomli as tomllib
        except ModuleNotFoundError:
            raise ParameterError("reading TOML needs Python 3.11 or the tomli package") from None
    path = pathlib.Path(path)
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except OSError as exc:
        raise ParameterError(f"cannot read the vehicle file {str(path)!r}: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{path.name}: not valid TOML: {exc}") from None


def _table(data, key, allowed, where):
    if not isinstance(data, dict):
        raise ParameterError(f"{where}: must be a table of keys, got {data!r}")
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise ParameterError(
            f"{where}.{unknown[0]}: unknown key (the keys of [{key}] are "
            f"{', '.join(sorted(allowed))})"
        )
    return data


def _build(where, fn, **kwargs):
    try:
        return fn(**kwargs)
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None
    except TypeError as exc:  # a missing required key
        raise ParameterError(f"{where}: {exc}") from None


def read_vehicle(path) -> Vehicle:
    """A :class:`Vehicle` from a TOML file (the format of the module docstring).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "v.toml"
    >>> _ = f.write_text('''
    ... [body]
    ... mass = 6500.0
    ... pitch_inertia = 2.0e4
    ... [[axle]]
    ... position = 1.8
    ... unsprung_mass = 650.0
    ... tire_stiffness = 7.8e5
    ... strut = {piston_area = 0.0123, gas_volume = 0.002}
    ... [[axle]]
    ... position = -2.2
    ... unsprung_mass = 650.0
    ... tire_stiffness = 7.8e5
    ... strut = {piston_area = 0.0123, gas_volume = 0.002}
    ... ''')
    >>> read_vehicle(f).wheel_names
    ('front', 'rear')
    """
    data = _load(path)
    _table(data, "file", {"body", "axle", "points"}, pathlib.Path(path).name)
    if "body" not in data:
        raise ParameterError("body: missing: give [body] with mass (kg) and pitch_inertia (kg m^2)")
    body = _table(data["body"], "body", _BODY, "body")
    for key in ("mass", "pitch_inertia"):
        if key not in body:
            raise ParameterError(f"body.{key}: missing ({'kg' if key == 'mass' else 'kg m^2'})")
    raw_axles = data.get("axle", [])
    if not isinstance(raw_axles, list) or len(raw_axles) < 2:
        raise ParameterError("axle: give two or more [[axle]] tables, from the front")
    axles = []
    for i, raw in enumerate(raw_axles, start=1):
        where = f"axle[{i}]"
        a = _table(raw, "axle", _AXLE, where)
        strut_raw = _table(a.get("strut", {}), "axle.strut",
                           set(STRUT_FIELD_UNITS), f"{where}.strut")  # fmt: skip
        strut = _build(f"{where}.strut", Strut, **strut_raw)
        fields = {k: v for k, v in a.items() if k != "strut"}
        axles.append(_build(where, Axle, strut=strut, **fields))
    points = data.get("points", {})
    loads = body.get("axle_loads")
    extra = {key: body[key] for key in ("gravity", "roll_inertia") if key in body}
    return _build("body", Vehicle, body_mass=body["mass"], pitch_inertia=body["pitch_inertia"],
                  axles=axles, axle_loads=None if loads is None else tuple(loads),
                  points=points, **extra)  # fmt: skip
