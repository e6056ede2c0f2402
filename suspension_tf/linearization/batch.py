"""Statistical linearization of many designs at once: :func:`linearize_batch` and :func:`sweep`.

Parameters are given as arrays that broadcast together (numpy's rules); each element of the
broadcast shape is one design, one row of the result. The fixed point is the engine of
:func:`~suspension_tf.linearize` (:mod:`suspension_tf.fixed_point`) run on arrays, so every row
equals the scalar call. A design whose linearization fails does not stop the batch: its row
has NaN results and the exception class and message in ``error``.
"""

from __future__ import annotations

import concurrent.futures
import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import MissingDependencyError, ParameterError
from ..linear.metrics import METRIC_UNITS, RMS_NAMES, quantity_lines
from ..model.damper_table import DamperTable
from ..model.strut import orifice_coefficient
from ..model.suspension import TIRE_CONTACTS, HydropneumaticSuspension
from ..progress import _Silent as _SilentBar
from ..progress import progress_bar
from ..road.iso8608 import _CONVENTIONS, _MODELS, ROAD_CLASSES
from .closure import check_closure, check_closure_order, default_spring
from .evaluation import STOP_COLUMNS, STRUT_COLUMNS, STRUT_FIELDS, SUSPENSION_FIELDS, evaluate
from .quarter_car import _check_options
from .quarter_car_closure import derived_rows

__all__ = [
    "BATCH_COLUMNS",
    "STOP_RESULT_COLUMNS",
    "STRUT_RESULT_COLUMNS",
    "BatchResult",
    "linearize_batch",
    "sweep",
]

ROAD_FIELDS = ("road_class", "roughness", "speed")
INPUT_UNITS = {
    "sprung_mass": "kg",
    "unsprung_mass": "kg",
    "tire_stiffness": "N/m",
    "piston_area": "m^2",
    "gas_volume": "m^3",
    "polytropic_index": "1",
    "hydraulic_damping": "N*s^2/m^2",
    "friction_force": "N",
    "gravity": "m/s^2",
    "tire_damping": "N*s/m",
    "road_class": "",
    "roughness": "m^3",
    "speed": "m/s",
    "stroke": "m",
    "compression_damping": "N*s^2/m^2",
    "rebound_damping": "N*s^2/m^2",
    "bump_stop_compression": "m",
    "bump_stop_extension": "m",
    "bump_stop_stiffness": "N/m",
}
RESULT_COLUMNS = (
    "equivalent_damping",
    "equivalent_stiffness",
    "mean_deflection",
    "damping_ratio",
    "frequency_ratio",
    "mass_ratio",
    "hydraulic_equivalent_damping",
    "friction_equivalent_damping",
    "residual",
    *RMS_NAMES,
    "lift_off_probability",
)
STROKE_COLUMNS = ("bump_stop_rate", "stroke_exceedance_probability")
_SAME_AS_RMS = ("deflection_std", "velocity_std")  # = suspension_deflection and _velocity
BATCH_COLUMNS = (*RESULT_COLUMNS, "warnings", "iterations", "converged", "error")
STRUT_RESULT_COLUMNS = STRUT_COLUMNS
"""Extra columns of a real strut: ``damper_mean_force`` (N) and ``asymmetry_mean_shift`` (m)."""
STOP_RESULT_COLUMNS = STOP_COLUMNS
"""Extra columns with bump stops: the time fractions on the stops and their mean force (N)."""
"""Result columns of :func:`linearize_batch` (beside the inputs; the stroke columns only with a
stroke)."""

UNITS = {
    **INPUT_UNITS,
    **METRIC_UNITS,
    "equivalent_damping": "N*s/m",
    "hydraulic_equivalent_damping": "N*s/m",
    "friction_equivalent_damping": "N*s/m",
    "equivalent_stiffness": "N/m",
    "mean_deflection": "m",
    "damping_ratio": "1",
    "frequency_ratio": "1",
    "mass_ratio": "1",
    "residual": "1",
    "iterations": "1",
    "converged": "",
    "error": "",
    "warnings": "",
    "orifice_area": "m^2",
    "oil_density": "kg/m^3",
    "flow_coefficient": "1",
    "cutoff": "cycles/m",
    "bump_stop_clearance": "m",
    "damper_mean_force": "N",
    "asymmetry_mean_shift": "m",
    "bump_stop_contact_fraction": "1",
    "compression_stop_fraction": "1",
    "extension_stop_fraction": "1",
    "bump_stop_mean_force": "N",
    "lift_off_fraction": "1",
    "equivalent_tire_stiffness": "N/m",
    "tire_mean_deflection": "m",
    "order_change": "1",
    "order_mean_change": "m",
    "closure_order": "1",
}
"""SI unit of every column ("1": dimensionless; "": not a quantity)."""

_POSITIVE = {
    "sprung_mass",
    "unsprung_mass",
    "tire_stiffness",
    "piston_area",
    "gas_volume",
    "gravity",
    "roughness",
    "speed",
    "stroke",
}
_NONNEGATIVE = {"hydraulic_damping", "friction_force", "compression_damping", "rebound_damping",
                "tire_damping",
                "bump_stop_stiffness"}  # fmt: skip
_CLEARANCES = {"bump_stop_compression", "bump_stop_extension"}


@dataclass
class BatchResult:
    """One row per design: columns by name, in SI units (see :data:`UNITS`).

    ``res["equivalent_damping"]`` is an array over the rows; ``res.shape`` is the broadcast
    shape of the inputs (``res.grid(name)`` reshapes a column to it); ``res.to_pandas()``
    gives a DataFrame. Failed designs have NaN results, ``converged`` False and, in ``error``,
    ``"ClassName: message"`` (empty elsewhere). ``warnings`` holds the codes of the validity
    checks a solved design fails (:mod:`suspension_tf.validity`), separated by ";".

    Attributes
    ----------
    columns : dict of ndarray
    shape : tuple
    options : dict
        The batch-wide options (spring, model, convention, cutoff).
    """

    columns: dict
    shape: tuple
    options: dict = field(default_factory=dict)

    def __getitem__(self, name):
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(
                f"no column {name!r}; the columns are {', '.join(self.columns)}"
            ) from None

    def __len__(self):
        return len(next(iter(self.columns.values())))

    def __iter__(self):
        return iter(self.columns)

    def keys(self):
        return self.columns.keys()

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: the size, the settings, how many designs failed or are warned,
        and the range of each RMS response over the solved ones (``repr`` keeps every
        column; ``to_pandas()`` gives the table)."""
        n, failed = len(self), int(np.count_nonzero(self.failed))
        warned = int(np.count_nonzero(np.asarray(self.columns["warnings"], dtype=str) != ""))
        ok = ~self.failed
        ranges = {name: f"{np.min(self[name][ok]):10.4g} … {np.max(self[name][ok]):.4g}"
                  + ("" if UNITS[name] == "1" else f" {UNITS[name]}")
                  for name in RMS_NAMES if name in self.columns and ok.any()}  # fmt: skip
        settings = self.settings()
        lines = [f"BatchResult ({n} designs, shape {self.shape}, {len(self.columns)} columns; "
                 f"{settings['closure']} closure, {settings['spring']} spring, "
                 f"{settings['tire_contact']} tire)",
                 f"{failed} without a linearization (the error column), {warned} with validity "
                 "warnings (the warnings column)"]  # fmt: skip
        if ranges:
            lines += ["RMS over the solved designs", *quantity_lines(ranges, {}).splitlines()]
        p.text("\n".join(lines))

    @property
    def failed(self) -> np.ndarray:
        """Boolean mask of the designs whose linearization failed."""
        return ~self.columns["converged"]

    def grid(self, name):
        """Column ``name`` reshaped to the inputs' broadcast shape."""
        return np.asarray(self[name]).reshape(self.shape)

    def row(self, i: int) -> dict:
        """Row ``i`` as a dict of plain Python values."""
        return {k: _plain(v[i]) for k, v in self.columns.items()}

    def to_records(self) -> list:
        """All rows as a list of dicts (what ``suspension-tf sweep --json`` prints)."""
        return [self.row(i) for i in range(len(self))]

    def to_pandas(self):
        """A pandas DataFrame with one row per design (needs pandas)."""
        try:
            import pandas as pd
        except ImportError:  # pragma: no cover - pandas is in the test extra
            raise MissingDependencyError(
                "BatchResult.to_pandas needs pandas: pip install 'suspension-tf[tables]'"
            ) from None
        return pd.DataFrame(self.columns)

    def settings(self) -> dict:
        """The run's settings (closure and, for the non-Gaussian one, its series' order asked
        for, None: the default; spring, tire, road model, cutoff, convention, damper table),
        so that a table read a year later says how it was made."""
        table = self.options.get("damper_table")
        from .. import __version__

        closure = self.options.get("closure", "gaussian")
        order = {"closure_order": self.options.get("closure_order")}
        return {
            "suspension_tf": __version__,
            "closure": closure,
            **(order if closure == "non-gaussian" else {}),
            "spring": self.options.get("spring"),
            "tire_contact": self.options.get("tire_contact", "bilateral"),
            "road_model": self.options.get("model", "filtered"),
            "cutoff": self.options.get("cutoff"),
            "convention": self.options.get("convention", "iso"),
            "damper_table": None if table is None else [
                [float(v), float(f)] for v, f in zip(table.velocity, table.force)],
            "psd": "ISO 8608 one-sided spatial Gd(n), m^3 at n0 = 0.1 cycles/m"
            if self.options.get("convention", "iso") == "iso" else "the paper's 2x ISO level",
        }  # fmt: skip

    def units(self) -> dict:
        """The SI unit of every column ("1": dimensionless; "": not a quantity)."""
        return {name: UNITS.get(name, "") for name in self.columns}

    def to_csv(self, path=None) -> str:
        """The table as CSV, with a header block of ``#`` lines giving the settings and every
        column's unit; written to ``path`` if given. Needs no pandas.

        Examples
        --------
        >>> text = linearize_batch({"hydraulic_damping": [1e5, 2e5]}).to_csv()
        >>> text.splitlines()[0]
        '# suspension_tf batch linearization: one row per design, SI units'
        """
        import csv
        import io

        buf = io.StringIO()
        buf.write("# suspension_tf batch linearization: one row per design, SI units\n")
        for key, value in self.settings().items():
            buf.write(f"# setting {key}: {value}\n")
        buf.write("# units: " + ", ".join(f"{k} [{u or '-'}]" for k, u in self.units().items())
                  + "\n")  # fmt: skip
        w = csv.writer(buf, lineterminator="\n")
        names = list(self.columns)
        w.writerow(names)
        cols = [self.columns[n] for n in names]
        for i in range(len(self)):
            w.writerow([_csv_cell(c[i]) for c in cols])
        text = buf.getvalue()
        if path is not None:
            with open(path, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        return text

    def to_json(self) -> dict:
        """``{"settings": ..., "units": ..., "rows": [...]}`` (NaN as None): the sweep's JSON."""
        rows = [{k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                 for k, v in row.items()} for row in self.to_records()]  # fmt: skip
        return {"settings": self.settings(), "units": self.units(), "rows": rows}

    @classmethod
    def concatenate(cls, parts, shape=None):
        """Rows of several results, in order."""
        parts = list(parts)
        cols = {k: np.concatenate([p.columns[k] for p in parts]) for k in parts[0].columns}
        n = len(next(iter(cols.values())))
        return cls(cols, (n,) if shape is None else shape, dict(parts[0].options))


def _plain(v):
    if isinstance(v, np.generic):
        return v.item()
    return v


def _csv_cell(v):
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "" if not math.isfinite(v) else repr(float(v))
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return str(v)


# --- input handling ----------------------------------------------------------------------------
def _columns_of(params):
    if params is None:
        return {}
    if hasattr(params, "columns") and hasattr(params, "to_numpy"):  # a pandas DataFrame
        return {str(c): params[c].to_numpy() for c in params.columns}
    if not hasattr(params, "keys"):
        raise ParameterError(
            f"params must be a mapping of parameter names to values, got {type(params).__name__}"
        )
    return dict(params)


def _numeric(name, value):
    arr = np.asarray(value)
    if arr.dtype == bool or arr.dtype.kind not in "iuf":
        raise ParameterError(
            f"{name} must be numeric (a number or an array of numbers), got {_describe(value, arr)}"
        )
    return arr.astype(float)


def _describe(value, arr):
    if arr.ndim == 0:
        return repr(value)
    return f"an array of dtype {arr.dtype}"


def _first_bad(name, arr, ok, rule):
    ok = np.asarray(ok)
    if ok.all():
        return
    if arr.ndim == 0:
        raise ParameterError(f"{name} must be {rule}, got {float(arr)!r}")
    bad = np.argwhere(~ok)
    shown = [tuple(int(i) for i in b) if arr.ndim > 1 else int(b[0]) for b in bad[:5]]
    more = f" (and {len(bad) - 5} more)" if len(bad) > 5 else ""
    raise ParameterError(
        f"{name} must be {rule}; {len(bad)} value(s) are not, first at index {shown[0]}: "
        f"{float(arr[tuple(bad[0])])!r}; offending indices {shown}{more}"
    )


def _validate_array(name, arr):
    finite = np.isfinite(arr)
    if name in _POSITIVE:
        _first_bad(name, arr, finite & (arr > 0), f"finite and > 0 {INPUT_UNITS[name]}")
    elif name in _NONNEGATIVE:
        _first_bad(name, arr, finite & (arr >= 0), f"finite and >= 0 {INPUT_UNITS[name]}")
    elif name in _CLEARANCES:  # inf: no stop on that side
        _first_bad(name, arr, ~np.isnan(arr) & (arr >= 0), "finite and >= 0 m, or inf (no stop)")
    elif name == "polytropic_index":
        _first_bad(name, arr, finite & (arr > 1), "finite and > 1 (1 is isothermal)")


def prepare(params, *, defaults=None, stroke=None, table=None, whole=True):
    """Validate and broadcast batch inputs: (dict of flat arrays, shape, road classes or None).

    Raises :class:`ParameterError` (unknown names, non-numeric values, values out of range
    with their indices, shapes that do not broadcast) before any work is done.
    """
    given = _columns_of(params)
    valid = (*SUSPENSION_FIELDS, *STRUT_FIELDS, *ROAD_FIELDS)
    unknown = [k for k in given if k not in valid]
    if unknown:
        raise ParameterError(
            f"unknown parameter name(s) {', '.join(map(repr, unknown))}; the valid names are "
            f"{', '.join(valid)}"
        )
    if "road_class" in given and "roughness" in given:
        raise ParameterError("give road_class or roughness, not both")
    base = HydropneumaticSuspension.paper() if defaults is None else defaults
    arrays, shapes = {}, {}
    for name in SUSPENSION_FIELDS:
        if name in given:
            arrays[name] = _numeric(name, given[name])
            shapes[name] = arrays[name].shape
        else:
            arrays[name] = np.asarray(float(getattr(base, name)))
    classes = _road_columns(given, arrays, shapes)
    if stroke is not None:
        arrays["stroke"] = _numeric("stroke", stroke)
        shapes["stroke"] = arrays["stroke"].shape
    strut = any(name in given for name in STRUT_FIELDS) or (
        defaults is not None and not defaults.is_paper_strut
    )
    if strut:
        _strut_arrays(arrays, given, shapes, base)
    for name, arr in arrays.items():
        _validate_array(name, arr)
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        listed = ", ".join(f"{k} {v}" for k, v in shapes.items())
        raise ParameterError(f"the parameter arrays do not broadcast together: {listed}") from None
    flat = {k: np.broadcast_to(v, shape).ravel() for k, v in arrays.items()}
    if strut and whole:  # (a sweep checks its columns one at a time: not the pairs)
        _check_stops(flat, shape)
    if classes is not None:
        classes = np.broadcast_to(classes, shape).ravel()
    return flat, shape, classes


def _road_columns(given, arrays, shapes):
    """Roughness and speed arrays (from road classes or Gd(n0)); the classes or None."""
    classes = None
    if "road_class" in given:
        raw = np.asarray(given["road_class"])
        if raw.dtype.kind not in "UO":
            raise ParameterError(
                f"road_class must be strings 'A' ... 'H', got an array of dtype {raw.dtype}"
            )
        upper = np.char.upper(np.char.strip(raw.astype(str)))
        known = np.isin(upper, list(ROAD_CLASSES))
        if not known.all():
            bad = np.argwhere(~known)
            raise ParameterError(
                f"road_class must be one of {', '.join(ROAD_CLASSES)}; first bad value "
                f"{str(raw[tuple(bad[0])])!r} at index {tuple(int(i) for i in bad[0])}"
            )
        classes = upper
        arrays["roughness"] = np.vectorize(ROAD_CLASSES.__getitem__, otypes=[float])(upper)
        shapes["road_class"] = upper.shape
    elif "roughness" in given:
        arrays["roughness"] = _numeric("roughness", given["roughness"])
        shapes["roughness"] = arrays["roughness"].shape
    else:
        arrays["roughness"] = np.asarray(ROAD_CLASSES["C"])
    if "speed" in given:
        arrays["speed"] = _numeric("speed", given["speed"])
        shapes["speed"] = arrays["speed"].shape
    else:
        arrays["speed"] = np.asarray(20.0)
    return classes


def _check_batch_options(spring, model, convention, cutoff, tol, max_iter, nodes):
    if model not in _MODELS:
        raise ParameterError(f"model must be one of {_MODELS}, got {model!r}")
    if convention not in _CONVENTIONS:
        raise ParameterError(f"convention must be one of {_CONVENTIONS}, got {convention!r}")
    if isinstance(cutoff, bool) or not (
        isinstance(cutoff, (int, float)) and math.isfinite(cutoff) and cutoff > 0
    ):
        raise ParameterError(f"cutoff must be finite and > 0 cycles/m, got {cutoff!r}")
    _check_options(spring, tol, max_iter, nodes)


def linearize_batch(
    params=None,
    *,
    spring: str | None = None,
    model: str = "filtered",
    convention: str = "iso",
    cutoff: float = 0.011,
    executor: concurrent.futures.Executor | None = None,
    progress=None,
    stroke=None,
    chunk_size: int = 50_000,
    tol: float = 1e-10,
    max_iter: int = 50,
    quadrature_nodes: int = 20,
    closure: str = "gaussian",
    damper_table: DamperTable | None = None,
    tire_contact: str = "bilateral",
    closure_order: int | None = None,
) -> BatchResult:
    """Statistical linearization of many designs, one row each.

    Parameters
    ----------
    params : mapping or pandas.DataFrame
        Names → scalars or array-likes that broadcast together: the fields of
        :class:`~suspension_tf.HydropneumaticSuspension` (``sprung_mass`` kg,
        ``unsprung_mass`` kg, ``tire_stiffness`` N/m, ``piston_area`` m², ``gas_volume`` m³,
        ``polytropic_index``, ``hydraulic_damping`` N·s²/m², ``friction_force`` N,
        ``gravity`` m/s²) and of :class:`~suspension_tf.ISO8608Road` (``road_class`` 'A'…'H'
        or ``roughness`` Gd(n0) m³, ``speed`` m/s). What is not given takes the paper's
        defaults (Table 2; class C at 20 m/s). A real strut adds ``compression_damping`` and
        ``rebound_damping`` (N·s²/m², default ``hydraulic_damping``), ``bump_stop_compression``
        and ``bump_stop_extension`` (m, inf: no stop) and ``bump_stop_stiffness`` (N/m); with
        them the result has :data:`STRUT_RESULT_COLUMNS` (and, with stops,
        :data:`STOP_RESULT_COLUMNS`).
    spring : {"taylor", "gaussian"}, optional
        As for :func:`~suspension_tf.linearize` (default by ``closure``).
    model : {"filtered", "white"}, optional
    convention : {"iso", "paper"}, optional
    cutoff : float, optional
        n00 of the filtered road, cycles/m.
    executor : concurrent.futures.Executor, optional
        Runs the chunks (threads, processes, a Dask cluster's executor); default: here.
    progress : bool, optional
        A tqdm progress bar over the chunks (default: on a terminal, for over 10 chunks).
    stroke : float or array_like, optional
        Available stroke from static in both directions, m: adds ``bump_stop_rate`` (1/km)
        and ``stroke_exceedance_probability``.
    chunk_size : int, optional
        Designs per chunk (bounds the memory).
    tol, max_iter, quadrature_nodes, closure, closure_order
        As for :func:`~suspension_tf.linearize`; with ``closure="non-gaussian"`` the result
        adds ``order_change``, ``order_mean_change`` and ``closure_order`` (the series' order
        of each row).
    damper_table : DamperTable, optional
        A tabulated damper added to every design's orifice.
    tire_contact : {"bilateral", "unilateral"}, optional
        Every design's tire, as for :class:`~suspension_tf.HydropneumaticSuspension`; with
        ``"unilateral"`` the result adds ``lift_off_fraction``, ``equivalent_tire_stiffness``
        (N/m) and ``tire_mean_deflection`` (m).

    Returns
    -------
    BatchResult
        Columns: the inputs, then :data:`BATCH_COLUMNS`.

    Examples
    --------
    >>> res = linearize_batch({"hydraulic_damping": [1e5, 1.7e5, 3e5], "road_class": "C"})
    >>> res.shape, [round(float(x), 3) for x in res["damping_ratio"]]
    ((3,), [0.362, 0.515, 0.751])
    """
    check_closure(closure)
    closure_order = check_closure_order(closure_order, closure)
    spring = default_spring(spring, closure)
    _check_batch_options(spring, model, convention, cutoff, tol, max_iter, quadrature_nodes)
    chunk_size = _check_chunk(chunk_size)
    if damper_table is not None and not isinstance(damper_table, DamperTable):
        raise ParameterError(
            f"damper_table must be a DamperTable, got {type(damper_table).__name__}"
        )
    flat, shape, classes = prepare(params, stroke=stroke, table=damper_table)
    n = int(np.prod(shape, dtype=np.int64))
    _tire_contact(flat, n, tire_contact)
    opts = dict(spring=spring, model=model, convention=convention, cutoff=float(cutoff),
                closure=closure, damper_table=damper_table, tire_contact=tire_contact,
                closure_order=closure_order)  # fmt: skip
    bounds = [(i, min(i + chunk_size, n)) for i in range(0, n, chunk_size)] or [(0, 0)]
    args = (spring, model, convention, float(cutoff), tol, max_iter, quadrature_nodes)

    def chunk(lo, hi):
        sub = {k: v[lo:hi] for k, v in flat.items()}
        cols, _, errors = evaluate(sub, None if classes is None else classes[lo:hi], *args,
                                   closure=closure, table=damper_table)  # fmt: skip
        if closure == "non-gaussian":  # the derived closure, row by row from the Gaussian one
            derived_rows(sub, cols, errors, model, convention, float(cutoff), damper_table,
                         closure_order, spring)  # fmt: skip
        for name in _SAME_AS_RMS:
            del cols[name]
        return cols

    cols = _map_chunks(chunk, bounds, executor, progress, unit="design")
    return BatchResult(cols, tuple(shape), opts)


def _tire_contact(flat, n, tire_contact):
    """Mark every design's tire unilateral (``flat["unilateral"]``), or check the name."""
    if tire_contact not in TIRE_CONTACTS:
        raise ParameterError(
            f"tire_contact must be one of {', '.join(TIRE_CONTACTS)}, got {tire_contact!r}"
        )
    if tire_contact == "unilateral":
        if np.any(flat["tire_damping"] > 0.0):
            raise ParameterError("tire_contact='unilateral' needs tire_damping = 0 (an undamped "
                                 "unilateral tire)")  # fmt: skip
        flat["unilateral"] = np.ones(n, dtype=bool)


def _check_chunk(chunk_size):
    if (
        isinstance(chunk_size, bool)
        or not isinstance(chunk_size, (int, np.integer))
        or (chunk_size < 1)
    ):
        raise ParameterError(f"chunk_size must be an int >= 1, got {chunk_size!r}")
    return int(chunk_size)


def _map_chunks(fn, bounds, executor, progress, unit):
    """Run ``fn(lo, hi)`` over the chunks and assemble their columns into one dict of arrays.

    Each chunk's columns are copied into preallocated arrays as the chunk arrives and then
    dropped, so the peak memory is the result plus one chunk (not the result twice, as a
    concatenation of all the parts would need).
    """
    total = bounds[-1][1] - bounds[0][0]
    bar = progress_bar(total=total, enabled=progress, unit=unit)
    start = bounds[0][0]
    cols = {}

    def put(lo, hi, part):
        if not cols:
            for k, v in part.items():
                dtype = np.asarray(v).dtype
                # fixed-width strings would truncate a later chunk's longer ones
                cols[k] = np.empty(total, dtype=object if dtype.kind in "US" else dtype)
        for k, v in part.items():
            cols[k][lo - start : hi - start] = v
        bar.update(hi - lo)

    try:
        if executor is None:
            pieces = _Pieces(bar)
            for lo, hi in bounds:
                pieces.run(lo, hi, fn, put)
        else:
            futures = {executor.submit(fn, lo, hi): (lo, hi) for lo, hi in bounds}
            for fut in concurrent.futures.as_completed(futures):
                lo, hi = futures.pop(fut)
                put(lo, hi, fut.result())
        return cols
    finally:
        bar.close()


class _Pieces:
    """Splits a chunk into pieces of about half a second when progress is shown, so that the
    bar moves at least once a second; the rows do not depend on the pieces (one engine)."""

    def __init__(self, bar):
        self.active = not isinstance(bar, _SilentBar)
        self.size = 256

    def run(self, lo, hi, fn, put):
        """``put(a, b, fn(a, b))`` over the pieces of [lo, hi)."""
        if not self.active:
            put(lo, hi, fn(lo, hi))
            return
        a = lo
        while a < hi:
            b = min(hi, a + self.size)
            t = time.perf_counter()
            put(a, b, fn(a, b))
            took = time.perf_counter() - t
            self.size = int(min(max(16, self.size * 0.5 / max(took, 1e-3)), 1_000_000))
            a = b


GRID_EXTRAS = ("orifice_area", "oil_density", "flow_coefficient", "cutoff", "stroke",
               "bump_stop_clearance")  # fmt: skip
"""Names a :func:`sweep` grid may vary beside the parameters of :func:`linearize_batch`: the
orifice geometry of Eq. 5 (m², kg/m³, 1; they set ``hydraulic_damping``), the road filter's
n00 (cycles/m), the stroke (m) and ``bump_stop_clearance`` (m, both stops at once)."""


def sweep(grid: dict, *, chunk_size: int = 50_000, executor=None, progress=None, **options):
    """The Cartesian product of ``grid``'s value lists, through :func:`linearize_batch`.

    Memory stays bounded: the product is generated chunk by chunk, never whole, so a sweep of
    10^7 designs holds only its result columns. Rows come in ``itertools.product`` order (the
    last parameter varies fastest); ``result.shape`` is the grid's shape.

    Parameters
    ----------
    grid : dict
        Parameter name → list of values (a scalar counts as a list of one): the parameters of
        :func:`linearize_batch`, and those of :data:`GRID_EXTRAS`.
    chunk_size : int, optional
        Designs per chunk.
    executor, progress
        As for :func:`linearize_batch`; the progress bar covers the whole sweep.
    **options
        ``spring``, ``model``, ``convention``, ``cutoff``, ``stroke``, ``tol``, ``max_iter``,
        ``quadrature_nodes``, ``closure`` (a value here applies to every row; in ``grid`` it
        varies), ``damper_table``, ``tire_contact`` and ``closure_order`` (one for the whole
        sweep).

    Returns
    -------
    BatchResult

    Examples
    --------
    >>> res = sweep({"hydraulic_damping": [1e5, 2e5], "speed": [10.0, 20.0, 30.0]})
    >>> res.shape, len(res)
    ((2, 3), 6)
    """
    names, columns = _grid_columns(grid)
    shape = tuple(col.size for col in columns)
    n = int(np.prod(shape, dtype=np.int64))
    chunk_size = _check_chunk(chunk_size)
    stroke, options = _sweep_options(grid, dict(options))
    bounds = [(i, min(i + chunk_size, n)) for i in range(0, n, chunk_size)]

    def chunk(lo, hi):
        idx = np.unravel_index(np.arange(lo, hi), shape)
        params = {name: col[i] for name, col, i in zip(names, columns, idx)}
        return _sweep_chunk(params, stroke, options)

    cols = _map_chunks(chunk, bounds, executor, progress, unit="design")
    opts = {
        "spring": options["spring"],
        "model": options.get("model", "filtered"),
        "convention": options.get("convention", "iso"),
        "cutoff": float(options.get("cutoff", 0.011)),
        "closure": options.get("closure", "gaussian"),
        "damper_table": options.get("damper_table"),
        "tire_contact": options.get("tire_contact", "bilateral"),
        "closure_order": options.get("closure_order"),
    }
    return BatchResult(cols, shape, opts)


def _grid_columns(grid):
    """The grid's names and value arrays, each list checked on its own before any work."""
    if not hasattr(grid, "items"):
        raise ParameterError(f"grid must be a dict of value lists, got {type(grid).__name__}")
    if not grid:
        raise ParameterError("grid must name at least one parameter with a list of values")
    names = list(grid)
    columns = []
    for name, v in grid.items():
        col = np.atleast_1d(np.asarray(v))
        if col.ndim != 1 or col.size == 0:
            raise ParameterError(f"grid[{name!r}] must be a non-empty list of values, got {v!r}")
        # each value list is checked on its own, before any work is done
        if name in GRID_EXTRAS:
            _check_extra(name, col)
        else:
            prepare({name: col}, whole=False)
        columns.append(col)
    if "hydraulic_damping" in grid and "orifice_area" in grid:
        raise ParameterError("give hydraulic_damping or orifice_area, not both")
    if "bump_stop_clearance" in grid and (
        "bump_stop_compression" in grid or "bump_stop_extension" in grid
    ):
        raise ParameterError(
            "give bump_stop_clearance (both stops) or bump_stop_compression / "
            "bump_stop_extension, not both"
        )
    for name in ("oil_density", "flow_coefficient"):
        if name in grid and "orifice_area" not in grid:
            raise ParameterError(f"{name} needs orifice_area (it sets hydraulic_damping by Eq. 5)")
    return names, columns


def _sweep_options(grid, options):
    """The sweep's options, checked: (stroke, the options for linearize_batch)."""
    stroke = options.pop("stroke", None)
    extra = set(options) - {"spring", "model", "convention", "cutoff", "tol", "max_iter",
                            "quadrature_nodes", "closure", "damper_table",
                            "tire_contact", "closure_order"}  # fmt: skip
    if extra:
        raise ParameterError(f"unknown sweep option(s): {', '.join(sorted(extra))}")
    for name in ("stroke", "cutoff"):
        if name in grid and (stroke if name == "stroke" else options.get(name)) is not None:
            raise ParameterError(f"{name} is in the grid and given as an option: give it once")
    check_closure(options.get("closure", "gaussian"))
    check_closure_order(options.get("closure_order"), options.get("closure", "gaussian"))
    options["spring"] = default_spring(options.get("spring"), options.get("closure", "gaussian"))
    _check_batch_options(
        options["spring"], options.get("model", "filtered"),
        options.get("convention", "iso"), options.get("cutoff", 0.011),
        options.get("tol", 1e-10), options.get("max_iter", 50),
        options.get("quadrature_nodes", 20),
    )  # fmt: skip
    if stroke is not None:
        prepare({}, stroke=stroke)
    return stroke, options


def _strut_arrays(arrays, given, shapes, base):
    """The :data:`STRUT_FIELDS` arrays: given, or the defaults (R both ways, no stops)."""
    from .evaluation import strut_flat

    defaults = strut_flat(base)
    for name in STRUT_FIELDS:
        if name in given:
            arrays[name] = _numeric(name, given[name])
            shapes[name] = arrays[name].shape
        elif name in ("compression_damping", "rebound_damping") and base.is_paper_strut:
            arrays[name] = arrays["hydraulic_damping"]  # the symmetric orifice, per design
        else:
            arrays[name] = np.asarray(float(defaults[name]))


def _check_stops(flat, shape):
    kb = flat["bump_stop_stiffness"]
    has = np.isfinite(flat["bump_stop_compression"]) | np.isfinite(flat["bump_stop_extension"])
    for mask, text in ((has & (kb == 0), "bump_stop_stiffness must be > 0 N/m where a "
                        "bump-stop clearance is given"),
                       (~has & (kb > 0), "bump_stop_stiffness > 0 needs a finite "
                        "bump_stop_compression or bump_stop_extension")):  # fmt: skip
        if mask.any():
            where = np.unravel_index(int(np.flatnonzero(mask)[0]), shape)
            raise ParameterError(f"{text}; first at index {tuple(int(i) for i in where)}")


def _check_extra(name, col):
    arr = _numeric(name, col)
    if name == "bump_stop_clearance":
        _first_bad(name, arr, np.isfinite(arr) & (arr >= 0), "finite and >= 0 m")
    elif name == "flow_coefficient":
        _first_bad(name, arr, np.isfinite(arr) & (arr > 0) & (arr <= 1), "in (0, 1]")
    else:
        unit = {"orifice_area": "m^2", "oil_density": "kg/m^3", "cutoff": "cycles/m",
                "stroke": "m"}[name]  # fmt: skip
        _first_bad(name, arr, np.isfinite(arr) & (arr > 0), f"finite and > 0 {unit}")


def _sweep_chunk(params, stroke, options):
    """One chunk of a sweep: derive R from an orifice, split by cutoff, linearize."""
    extras = {}
    if "bump_stop_clearance" in params:
        c = params.pop("bump_stop_clearance").astype(float)
        params["bump_stop_compression"] = params["bump_stop_extension"] = c
        extras["bump_stop_clearance"] = c
    if "orifice_area" in params:
        ac = params.pop("orifice_area").astype(float)
        rho = params.pop("oil_density", np.full(ac.shape, 880.0)).astype(float)
        cd = params.pop("flow_coefficient", np.full(ac.shape, 0.65)).astype(float)
        area = params.get("piston_area", HydropneumaticSuspension.paper().piston_area)
        params["hydraulic_damping"] = orifice_coefficient(np.asarray(area), ac, rho, cd)
        extras.update(orifice_area=ac, oil_density=rho, flow_coefficient=cd)
    if "stroke" in params:
        stroke = params.pop("stroke").astype(float)
    cutoffs = params.pop("cutoff", None)
    if cutoffs is None:
        res = linearize_batch(params, stroke=stroke, progress=False, **options).columns
        n = len(res["equivalent_damping"])
    else:
        cutoffs = cutoffs.astype(float)
        n = cutoffs.size
        res = None
        for value in np.unique(cutoffs):
            rows = np.flatnonzero(cutoffs == value)
            sub = {k: v[rows] for k, v in params.items()}
            st = stroke[rows] if isinstance(stroke, np.ndarray) else stroke
            part = linearize_batch(
                sub, stroke=st, cutoff=float(value), progress=False, **options
            ).columns
            if res is None:
                res = {k: np.empty(n, dtype=v.dtype) for k, v in part.items()}
            for k, v in part.items():
                res[k][rows] = v
        extras["cutoff"] = cutoffs
    for k, v in extras.items():
        res[k] = np.broadcast_to(v, (n,)).copy()
    return res
