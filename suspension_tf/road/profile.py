"""Measured longitudinal road profiles: elevation against distance, read from text or CSV files.

A profile is what a profilometer or a survey gives: distances (m, strictly increasing, regular
or irregular spacing) and elevations (m). Between samples the profile is taken as linear,
which is what its IRI, its spectrum and its replay in time all assume.
"""

from __future__ import annotations

import pathlib
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .iri import iri
from .sampling import checked_samples, is_regular, regular_samples
from .spectrum import fit_iso8608, profile_psd

__all__ = ["LENGTH_UNITS", "RoadProfile", "example_profile"]

LENGTH_UNITS = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "km": 1e3, "in": 0.0254, "ft": 0.3048}
"""Units a profile file may be in, with their size in metres."""


@dataclass(frozen=True)
class RoadProfile:
    """A longitudinal road profile: elevation (m) against distance (m).

    Parameters
    ----------
    distance : array_like
        Distances along the road, m, strictly increasing (regular or irregular spacing).
    elevation : array_like
        Profile elevations, m, one per distance.
    name : str, optional
        What the profile is (a file name, a survey), for reports.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.arange(0.0, 100.0, 0.25)
    >>> p = RoadProfile(x, 1e-3 * np.sin(2 * np.pi * x / 10.0))
    >>> p.length, p.spacing, p.is_regular  # m, m
    (99.75, 0.25, True)
    """

    distance: np.ndarray
    elevation: np.ndarray
    name: str = ""

    def __post_init__(self):
        x, y = checked_samples(self.distance, self.elevation)
        x.setflags(write=False)
        y.setflags(write=False)
        object.__setattr__(self, "distance", x)
        object.__setattr__(self, "elevation", y)

    @property
    def length(self) -> float:
        """Distance from the first to the last sample, m."""
        return float(self.distance[-1] - self.distance[0])

    @property
    def spacing(self) -> float:
        """The median sample spacing, m (the spacing, for a regular profile)."""
        return float(np.median(np.diff(self.distance)))

    @property
    def is_regular(self) -> bool:
        """True when every spacing equals the median to a relative 1e-6."""
        return is_regular(self.distance)

    def at(self, distance):
        """Elevation at arbitrary distances (m) by linear interpolation, m (NaN outside)."""
        d = np.asarray(distance, dtype=float)
        return np.interp(d, self.distance, self.elevation, left=np.nan, right=np.nan)

    def regular(self, spacing: float | None = None) -> RoadProfile:
        """The profile resampled on a regular grid (linear interpolation), m.

        ``spacing`` defaults to the median spacing. A regular profile at its own spacing is
        returned unchanged.
        """
        if spacing is None and self.is_regular:
            return self
        x, y = regular_samples(self.distance, self.elevation, spacing)
        return RoadProfile(x, y, self.name)

    # --- derived: IRI, spectrum, class (the functions live in their own modules) --------------
    def iri(self, segment_length: float | None = None):
        """International Roughness Index (ASTM E1926), m/km: :func:`suspension_tf.iri`."""
        return iri(self.distance, self.elevation, segment_length=segment_length)

    def psd(self, segment_length: float | None = None, **kwargs):
        """One-sided spatial displacement PSD Gd(n), m³ (n in cycles/m): see
        :func:`suspension_tf.road.profile_psd`."""
        return profile_psd(self, segment_length=segment_length, **kwargs)

    def fit_iso8608(self, **kwargs):
        """ISO 8608 fit Gd(n0) (n/n0)^-w (m³) and class: see
        :func:`suspension_tf.road.fit_iso8608`."""
        return fit_iso8608(self.psd(kwargs.pop("segment_length", None)), **kwargs)

    # --- files ---------------------------------------------------------------------------------
    @classmethod
    def read(cls, path, delimiter=None, skiprows: int = 0, columns=(0, 1),
             units="m") -> RoadProfile:  # fmt: skip
        """Read a two-column text or CSV profile file (as profilometers and ProVAL export).

        Parameters
        ----------
        path : str or path-like
            The file.
        delimiter : str, optional
            Column separator; None detects commas, semicolons, tabs or whitespace.
        skiprows : int, optional
            Lines to skip at the top (a preamble) before the data or its header line.
        columns : (int, int), optional
            Zero-based columns of the distance and the elevation.
        units : str or (str, str), optional
            Unit of both columns, or of (distance, elevation): one of ``m``, ``mm``, ``cm``,
            ``km``, ``in``, ``ft``. Converted to m.

        Blank lines and lines starting with ``#`` are skipped; so is one header line of names
        just before the data. Any other text is an error that gives its line number.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
        >>> _ = f.write_text("distance,elevation\\n0,1.0\\n0.25,1.5\\n0.5,0.5\\n")
        >>> RoadProfile.read(f, units=("m", "mm")).elevation.tolist()  # m
        [0.001, 0.0015, 0.0005]
        """
        x_unit, y_unit = (units, units) if isinstance(units, str) else tuple(units)
        for u in (x_unit, y_unit):
            if u not in LENGTH_UNITS:
                raise ParameterError(
                    f"units must be among {', '.join(LENGTH_UNITS)}, got {units!r}"
                )
        if isinstance(skiprows, bool) or not isinstance(skiprows, int) or skiprows < 0:
            raise ParameterError(f"skiprows must be a non-negative integer, got {skiprows!r}")
        cols = tuple(columns)
        if len(cols) != 2 or not all(isinstance(c, int) and c >= 0 for c in cols):
            raise ParameterError(f"columns must be two non-negative integers, got {columns!r}")
        path = pathlib.Path(path)
        try:
            lines = path.read_text(encoding="utf-8-sig").splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise ParameterError(f"cannot read the profile file {str(path)!r}: {exc}") from None
        x, y = _parse(lines, delimiter, skiprows, cols, path)
        return cls(x * LENGTH_UNITS[x_unit], y * LENGTH_UNITS[y_unit], name=path.name)

    def write(self, path, header: bool = True) -> None:
        """Write the profile as a two-column CSV file (distance m, elevation m)."""
        with open(path, "w", encoding="utf-8") as fh:
            if header:
                fh.write("distance_m,elevation_m\n")
            for xi, yi in zip(self.distance, self.elevation):
                fh.write(f"{float(xi)!r},{float(yi)!r}\n")


def _split(line, delimiter):
    if delimiter is not None:
        return [f.strip() for f in line.split(delimiter)]
    for d in (",", ";", "\t"):
        if d in line:
            return [f.strip() for f in line.split(d)]
    return line.split()


def _parse(lines, delimiter, skiprows, cols, path):
    """Distances and elevations of the data lines; a header line of names may come first."""
    need = max(cols) + 1
    xs, ys = [], []
    header_allowed = True
    for number, line in enumerate(lines, start=1):
        if number <= skiprows:
            continue
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = _split(text, delimiter)
        try:
            if len(fields) < need:
                raise ValueError
            x, y = float(fields[cols[0]]), float(fields[cols[1]])
        except ValueError:
            if header_allowed and not any(_is_number(f) for f in fields):
                header_allowed = False  # one line of column names
                continue
            raise ParameterError(
                f"{path.name}, line {number}: expected numbers in columns {cols[0]} and "
                f"{cols[1]}, got {text[:60]!r}"
            ) from None
        header_allowed = False
        xs.append(x)
        ys.append(y)
    if not xs:
        raise ParameterError(f"{path.name}: no data lines (two numeric columns) found")
    return np.array(xs), np.array(ys)


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def example_profile() -> RoadProfile:
    """The example profile shipped with the package: synthetic, ISO 8608 class C, 5 km, m.

    Made by ``docs/make_example_profile.py`` (a Gaussian random road with the class C spectrum
    Gd(n0) = 256e-6 m³, w = 2, over 0.011–2.83 cycles/m, 0.25 m spacing); free to
    redistribute. Its file, a two-column CSV (distance m, elevation mm), is
    ``suspension_tf/road/data/synthetic_class_c.csv``.

    Examples
    --------
    >>> p = example_profile()
    >>> p.length, p.spacing  # m
    (4999.75, 0.25)
    """
    import importlib.resources

    ref = importlib.resources.files("suspension_tf.road") / "data" / "synthetic_class_c.csv"
    with importlib.resources.as_file(ref) as path:
        return RoadProfile.read(path, units=("m", "mm"))
