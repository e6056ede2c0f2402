"""A measured damper: the force–velocity table a damper dynamometer gives, piecewise linear.

The force between the table's rows is linear in the velocity; beyond its first and last rows it
continues with the slope of the first and last segments (a dynamometer stops at the largest
velocity it can drive; the line through the last two points is the least surprising guess, and
it keeps the equivalent damping finite). Velocity is the deflection velocity ż2 = żu − żs in
m/s (positive in compression), force in N (positive resisting compression).
"""

from __future__ import annotations

import csv
import pathlib
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, SuspensionTFWarning

__all__ = ["DamperTable"]


@dataclass(frozen=True)
class DamperTable:
    """A passive damper's force against its deflection velocity, piecewise linear.

    Parameters
    ----------
    velocity : sequence of float
        Deflection velocities ż2, m/s, strictly increasing (at least two).
    force : sequence of float
        Damper forces at those velocities, N, not decreasing (a passive damper's force does
        not fall as the velocity rises). It should vanish at zero velocity: a static force
        belongs to the spring, and a table that does not is warned about.

    Examples
    --------
    >>> t = DamperTable(velocity=[-1.0, 0.0, 1.0], force=[-3000.0, 0.0, 1000.0])
    >>> float(t.force_at(0.5)), float(t.force_at(-2.0))  # N; extrapolated with the end slope
    (500.0, -6000.0)
    """

    velocity: tuple
    force: tuple

    def __post_init__(self):
        v = _column("velocity", self.velocity, "m/s")
        f = _column("force", self.force, "N")
        if v.size != f.size:
            raise ParameterError(
                f"damper table: {v.size} velocities but {f.size} forces; give one force per "
                "velocity"
            )
        if v.size < 2:
            raise ParameterError(
                f"damper table: needs at least two rows (velocity, force), got {v.size}"
            )
        for i in range(1, v.size):
            if not v[i] > v[i - 1]:
                raise ParameterError(
                    f"damper table row {i + 1}: velocity {float(v[i])!r} m/s does not increase "
                    f"(row {i}: {float(v[i - 1])!r} m/s); the velocities must be strictly "
                    "increasing"
                )
            if f[i] < f[i - 1]:
                raise ParameterError(
                    f"damper table row {i + 1}: force {float(f[i])!r} N at {float(v[i])!r} m/s "
                    f"is less than {float(f[i - 1])!r} N at {float(v[i - 1])!r} m/s: a passive "
                    "damper's force does not decrease as the velocity increases (the convention: "
                    "velocity positive in compression, force positive resisting compression, so "
                    "rebound rows have negative velocity and negative force)"
                )
        if not np.any(np.diff(f) > 0):
            raise ParameterError("damper table: the force is constant; it damps nothing")
        object.__setattr__(self, "velocity", tuple(float(x) for x in v))
        object.__setattr__(self, "force", tuple(float(x) for x in f))
        f0 = float(self.force_at(0.0))
        scale = float(np.max(np.abs(f)))
        if abs(f0) > 1e-6 * scale:
            warnings.warn(
                f"damper table: the force at zero velocity is {f0:.6g} N, not 0; a static "
                "force belongs to the spring (it shifts the mean deflection like a preload)",
                SuspensionTFWarning,
                stacklevel=3,
            )

    @classmethod
    def from_csv(cls, path) -> DamperTable:
        """Read a table from a CSV file: columns velocity (m/s) and force (N).

        A first row that is not numbers is taken as a header; blank lines and lines starting
        with ``#`` are skipped.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> p = pathlib.Path(tempfile.mkdtemp()) / "damper.csv"
        >>> _ = p.write_text("velocity,force\\n-1,-2000\\n0,0\\n1,800\\n")
        >>> DamperTable.from_csv(p).force
        (-2000.0, 0.0, 800.0)
        """
        path = pathlib.Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise ParameterError(f"damper table {path}: cannot be read ({exc.strerror})") from None
        velocity, force = [], []
        rows = [r for r in csv.reader(text.splitlines()) if r and not r[0].lstrip().startswith("#")]
        for number, row in enumerate(rows, start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells:
                continue
            try:
                values = [float(c) for c in cells]
            except ValueError:
                if number == 1 and not velocity:
                    continue  # a header
                raise ParameterError(
                    f"damper table {path} row {number}: {','.join(row)!r} is not two numbers "
                    "(velocity in m/s, force in N)"
                ) from None
            if len(values) != 2:
                raise ParameterError(
                    f"damper table {path} row {number}: {len(values)} columns; the table has "
                    "two, velocity in m/s and force in N"
                )
            velocity.append(values[0])
            force.append(values[1])
        try:
            return cls(velocity=tuple(velocity), force=tuple(force))
        except ParameterError as exc:
            raise ParameterError(f"{path}: {exc}") from None

    @classmethod
    def sampled(cls, function, velocities) -> DamperTable:
        """The table of ``function`` (N, of velocity in m/s) at ``velocities`` (m/s).

        Examples
        --------
        >>> t = DamperTable.sampled(lambda v: 1.7e5 * v * abs(v), [-1.0, 0.0, 1.0])
        >>> t.force
        (-170000.0, 0.0, 170000.0)
        """
        v = np.asarray(velocities, dtype=float)
        return cls(velocity=tuple(v), force=tuple(float(function(x)) for x in v))

    @property
    def slopes(self) -> np.ndarray:
        """Slope of each segment, N·s/m (one fewer than the rows)."""
        v, f = np.asarray(self.velocity), np.asarray(self.force)
        return np.diff(f) / np.diff(v)

    def force_at(self, velocity):
        """Damper force at ``velocity`` (m/s), N: linear between rows, end slopes beyond."""
        v, f = np.asarray(self.velocity), np.asarray(self.force)
        x = np.asarray(velocity, dtype=float)
        s = self.slopes
        out = np.interp(x, v, f)
        out = np.where(x < v[0], f[0] + s[0] * (x - v[0]), out)
        return np.where(x > v[-1], f[-1] + s[-1] * (x - v[-1]), out)


def _column(name, values, unit):
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"damper table: {name} must be numbers in {unit}") from None
    if arr.ndim != 1:
        raise ParameterError(
            f"damper table: {name} must be a one-dimensional list of numbers in {unit}, got "
            f"an array of shape {arr.shape}"
        )
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        i = int(bad[0])
        raise ParameterError(
            f"damper table row {i + 1}: {name} {float(arr[i])!r} {unit} is not finite"
        )
    return arr


def table_segments(table: DamperTable):
    """(knots, intercepts, slopes) of the table's segments on (-inf, v1], ..., [v_{n-2}, inf).

    On segment i the force is ``intercepts[i] + slopes[i] v``; ``knots`` are the n - 2 interior
    boundaries v_1 ... v_{n-2} (the end segments extend to ±inf).
    """
    v, f = np.asarray(table.velocity), np.asarray(table.force)
    s = np.diff(f) / np.diff(v)
    c = f[:-1] - s * v[:-1]
    return v[1:-1], c, s
