"""Response spectra and RMS values of a linear quarter car on an ISO 8608 road.

Three independent routes to each variance:

``lyapunov``
    the stationary covariance of the road-filter-augmented state-space system, from
    ``A P + P Aᵀ + B W Bᵀ = 0`` (what MATLAB's ``covar`` does; python-control has none);
``james``
    the James/Åström integral of the rational spectrum built from the paper's transfer
    functions (Eq. 25–26) and the road filter's polynomials;
``quadrature``
    adaptive quadrature of the one-sided PSD ``|H(j2πf)|² G_road(f)`` over f in [0, ∞).

All PSDs here are **one-sided, per Hz, temporal** unless a name says otherwise.
"""

from __future__ import annotations

import itertools
import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.integrate
import scipy.linalg

from ..errors import ParameterError, UnstableSystemError
from ..model.suspension import STANDARD_GRAVITY
from .closed_forms import car_variances_unchecked
from .james import james_integral
from .metrics import weighted_acceleration_variance
from .transfer import RESPONSES, transfer_polynomials
from .weighting import frequency_weighting, weighting_matrices

__all__ = [
    "Covariance",
    "ResponseSpectra",
    "batch_rms",
    "covar",
    "output_covariance",
    "response_psd",
    "rms",
    "rms_james",
    "rms_lyapunov",
    "rms_quadrature",
    "weighted_rms",
]

METHODS = ("lyapunov", "james", "quadrature")


@dataclass(frozen=True)
class Covariance:
    """Stationary covariances of a system driven by white noise.

    Attributes
    ----------
    output : ndarray
        Output covariance ``C P Cᵀ`` (``inf`` where the output has white feedthrough).
    state : ndarray
        State covariance P.
    """

    output: np.ndarray
    state: np.ndarray


def _state_covariance(a, b, intensity):
    """Solve ``A P + P Aᵀ + B W Bᵀ = 0`` for P (A must be Hurwitz)."""
    a = np.asarray(a, dtype=float)
    if a.size == 0:
        return np.zeros((0, 0))
    eig = np.linalg.eigvals(a)
    if np.any(eig.real >= 0.0):
        raise UnstableSystemError(
            f"system is not asymptotically stable (eigenvalue with real part "
            f"{eig.real.max():.3g} >= 0): no stationary covariance"
        )
    # λi + λj near 0 (a mode almost undamped against the fastest one) makes the Lyapunov
    # equation singular in double precision; scipy would perturb it and warn. Say so instead.
    scale = np.max(np.abs(eig))
    closest = np.min(np.abs(eig[:, None] + eig[None, :]))
    if not closest > 1e-12 * scale:
        slow = eig[np.argmin(np.abs(eig.real))]
        raise UnstableSystemError(
            f"the Lyapunov equation is singular in double precision: a mode at "
            f"{abs(slow) / (2 * np.pi):.4g} Hz has damping ratio {-slow.real / abs(slow):.3g} "
            f"against poles up to {scale:.3g} rad/s; use the closed forms (method='james', "
            f"batch_rms or car_variances)"
        )
    q = b @ intensity @ b.T
    q = 0.5 * (q + q.T)  # symmetrize: the solver is picky about round-off asymmetry
    # balance first: the states of a car and its weighting filter differ by decades, and a
    # lightly damped car then loses digits (1e-8 relative, found by hypothesis); the scaling
    # is by powers of two, so the transformation itself is exact
    _, (t, _) = scipy.linalg.matrix_balance(a, permute=False, separate=True)
    a_bal = a * (t[None, :] / t[:, None])  # T⁻¹ A T
    q_bal = q / (t[:, None] * t[None, :])  # T⁻¹ Q T⁻ᵀ
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            p = scipy.linalg.solve_continuous_lyapunov(a_bal, -q_bal)
            p = p * (t[:, None] * t[None, :])  # P = T P' Tᵀ
        except (RuntimeWarning, scipy.linalg.LinAlgError, ValueError) as exc:
            raise UnstableSystemError(
                f"the Lyapunov equation cannot be solved accurately ({exc}); use the closed "
                f"forms (method='james', batch_rms or car_variances)"
            ) from None
    p = 0.5 * (p + p.T)
    if not (np.all(np.isfinite(p)) and np.all(np.diag(p) >= 0.0)):
        raise UnstableSystemError(
            "the Lyapunov solution lost its precision (a negative or non-finite variance): the "
            "system's time scales are too far apart; use the closed forms (method='james', "
            "batch_rms or car_variances)"
        )
    return p


def covar(sys, intensity) -> Covariance:
    """Stationary output and state covariance of ``sys`` driven by white noise (MATLAB ``covar``).

    Parameters
    ----------
    sys : control.StateSpace
        Continuous-time, asymptotically stable system.
    intensity : float or array_like
        Intensity W of the white-noise inputs, ``E[w(t) w(t+τ)ᵀ] = W δ(τ)``, in the input's
        units squared times seconds. A scalar is applied to every input.

    Returns
    -------
    Covariance
        ``output = C P Cᵀ`` and ``state = P``; an output with feedthrough ``D W Dᵀ != 0`` has
        infinite variance and gets ``inf``, as in MATLAB.

    Examples
    --------
    >>> import control
    >>> cov = covar(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]]), 1.0)
    >>> float(cov.output[0, 0])  # W / (2 a)
    0.25
    """
    if not sys.isctime():
        raise ParameterError("covar needs a continuous-time system (sys.dt must be 0)")
    a, b, c, d = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    w = np.atleast_2d(np.asarray(intensity, dtype=float))
    if w.shape == (1, 1):
        w = w[0, 0] * np.eye(b.shape[1])
    if w.shape != (b.shape[1], b.shape[1]):
        raise ParameterError(
            f"intensity must be a scalar or a {b.shape[1]}x{b.shape[1]} matrix, got shape {w.shape}"
        )
    p = _state_covariance(a, b, w)
    y = c @ p @ c.T
    ddw = d @ w @ d.T
    y = np.where(np.abs(ddw) > 0.0, np.inf, y)
    return Covariance(output=y, state=p)


def augmented_matrices(car, road):
    """(A, B, C) from unit-intensity white noise to the five responses: road filter + car.

    The road filter's velocity output drives the velocity-input realisation of the car
    (:meth:`QuarterCar.velocity_matrices`).
    """
    ac, bc, cc = car.velocity_matrices()
    af, bf, cf, df = road.velocity_filter_matrices()
    nf = af.shape[0]
    a = np.zeros((nf + 4, nf + 4))
    a[:nf, :nf] = af
    a[nf:, :nf] = bc @ cf
    a[nf:, nf:] = ac
    b = np.vstack([bf, bc @ df])
    c = np.hstack([np.zeros((cc.shape[0], nf)), cc])
    return a, b, c


def output_covariance(car, road) -> np.ndarray:
    """5×5 covariance of the responses (order of :data:`RESPONSES`), SI units squared."""
    a, b, c = augmented_matrices(car, road)
    p = _state_covariance(a, b, np.eye(1))
    return c @ p @ c.T


def rms_lyapunov(car, road) -> dict[str, float]:
    """RMS of each response from the Lyapunov equation of the augmented system.

    Examples
    --------
    >>> from suspension_tf import ISO8608Road, QuarterCar
    >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    >>> r = rms_lyapunov(car, ISO8608Road("C", model="white"))
    >>> round(r["suspension_velocity"], 4)  # m/s
    0.2248
    """
    y = output_covariance(car, road)
    return {name: math.sqrt(y[i, i]) for i, name in enumerate(RESPONSES)}


def _response_rational(car, road, name):
    """Numerator and denominator (descending) from unit-intensity noise to ``name``."""
    polys = transfer_polynomials(car.dimensionless, car.gravity)
    num, den = polys[name], polys["denominator"]
    gain = math.sqrt(road.velocity_intensity)
    if road.model == "white":
        # H(s)/s times sqrt(W): every response numerator vanishes at s = 0.
        if num[-1] != 0.0:
            raise UnstableSystemError(f"{name} has infinite variance on a white-velocity road")
        return gain * num[:-1], den
    a = road.cutoff_angular_frequency
    return gain * num, np.polymul(den, [1.0, a])


def rms_james(car, road) -> dict[str, float]:
    """RMS of each response by the James/Åström integral of Eq. 25–26 times the road filter."""
    _no_tire_damping(car, "method='james' (Eq. 25-26)")
    out = {}
    for name in RESPONSES:
        num, den = _response_rational(car, road, name)
        out[name] = math.sqrt(james_integral(num, den))
    return out


@dataclass(frozen=True)
class ResponseSpectra:
    """Response PSDs on a frequency grid.

    Attributes
    ----------
    frequency : ndarray
        Temporal frequency f, Hz.
    road : ndarray
        One-sided road displacement PSD G(f), m²/Hz.
    responses : dict of ndarray
        One-sided PSD per Hz of each response: (m/s²)²/Hz, m²/Hz, (m/s)²/Hz, m²/Hz, 1/Hz.
    convention : str
        The PSD convention, spelled out.
    """

    frequency: np.ndarray
    road: np.ndarray
    responses: dict = field(default_factory=dict)
    convention: str = "one-sided, per Hz, temporal"

    def __getitem__(self, name):
        return self.responses[name]


def _frequency_response(a, b, c, omega):
    """C (jωI - A)^-1 B at each ω (rad/s): array of shape (n_outputs, len(omega))."""
    n = a.shape[0]
    m = 1j * omega[:, None, None] * np.eye(n)[None] - a[None]
    x = np.linalg.solve(m, np.broadcast_to(b, (omega.size, n, 1)))
    return (c[None] @ x)[:, :, 0].T


def response_psd(car, road, frequencies) -> ResponseSpectra:
    """One-sided response PSDs per Hz (Eq. 30): ``G_y(f) = |H_v(j2πf)|² G_v(f)``.

    ``H_v`` is the transfer function from road velocity and ``G_v(f) = (2πf)² G(f)`` the
    road velocity PSD, so the white model's ``1/f²`` causes no 0/0 at f = 0.

    Parameters
    ----------
    car : QuarterCar
    road : ISO8608Road
    frequencies : array_like
        Temporal frequencies f >= 0, Hz.

    Returns
    -------
    ResponseSpectra

    Examples
    --------
    >>> from suspension_tf import ISO8608Road, QuarterCar
    >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    >>> spec = response_psd(car, ISO8608Road("C"), [0.5, 1.0, 2.0])
    >>> spec["body_acceleration"].shape
    (3,)
    """
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if np.any(~np.isfinite(f)) or np.any(f < 0):
        raise ParameterError("frequencies must be finite and >= 0 Hz")
    a, b, c = car.velocity_matrices()
    h = _frequency_response(a, b, c, 2.0 * math.pi * f)
    gv = road.velocity_psd(f)
    psd = np.abs(h) ** 2 * gv[None, :]
    with np.errstate(divide="ignore"):
        g_road = road.temporal_psd(f)
    conv = "one-sided, per Hz, temporal" + (
        " (paper convention: 2x ISO)" if road.convention == "paper" else ""
    )
    return ResponseSpectra(
        frequency=f,
        road=g_road,
        responses={name: psd[i] for i, name in enumerate(RESPONSES)},
        convention=conv,
    )


def rms_quadrature(car, road, rtol: float = 1e-12) -> dict[str, float]:
    """RMS of each response by adaptive quadrature of its one-sided PSD over [0, ∞) Hz.

    The half line is split at the modal frequencies and at the modes' half-power points, so
    that QUADPACK resolves lightly damped peaks; the last piece runs to infinity.
    """
    a, b, c = car.velocity_matrices()
    poles = np.linalg.eigvals(a)
    marks = set()
    for p in poles:
        wn, sig = abs(p), abs(p.real)
        for w in (abs(p.imag), wn, abs(p.imag) - sig, abs(p.imag) + sig, wn + 5 * sig):
            if w > 0:
                marks.add(w / (2 * math.pi))
    if road.model == "filtered":
        marks.add(road.cutoff_angular_frequency / (2 * math.pi))
    edges = [0.0, *sorted(marks)]
    eye = np.eye(a.shape[0])

    def integrand(f, i):
        w = 2.0 * math.pi * f
        h = c[i] @ np.linalg.solve(1j * w * eye - a, b[:, 0])
        return (h.real**2 + h.imag**2) * road.velocity_psd(f)

    out = {}
    for i, name in enumerate(RESPONSES):
        total = 0.0
        for lo, hi in itertools.pairwise(edges):
            total += scipy.integrate.quad(
                integrand, lo, hi, args=(i,), epsabs=0.0, epsrel=rtol, limit=200
            )[0]
        total += scipy.integrate.quad(
            integrand, edges[-1], np.inf, args=(i,), epsabs=0.0, epsrel=rtol, limit=200
        )[0]
        out[name] = math.sqrt(total)
    return out


def rms(car, road, method: str = "lyapunov", weighted: bool = False) -> dict[str, float]:
    """RMS of the five responses by ``method`` in {"lyapunov", "james", "quadrature"}.

    With ``weighted=True`` the dict also has ``weighted_body_acceleration`` (m/s², ISO 2631-1
    Wk), by the same route (``"james"`` uses the causal-spectrum solve of
    :func:`~suspension_tf.weighting.weighted_variance`).
    """
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    with np.errstate(all="ignore"):
        if method == "lyapunov":
            out = rms_lyapunov(car, road)
        elif method == "james":
            out = rms_james(car, road)
        else:
            out = rms_quadrature(car, road)
        if weighted:
            wmethod = "closed_form" if method == "james" else method
            out["weighted_body_acceleration"] = weighted_rms(car, road, method=wmethod)
    bad = [name for name, value in out.items() if not math.isfinite(value)]
    if bad:
        raise UnstableSystemError(
            f"the RMS of {', '.join(bad)} is not finite in double precision by method "
            f"{method!r} (car: m2 = {car.sprung_mass:.4g} kg, m1 = {car.unsprung_mass:.4g} kg, "
            f"kt = {car.tire_stiffness:.4g} N/m, g = {car.gravity:.4g} m/s^2; road: "
            f"{road.describe()}): the inputs are too far outside physical ranges"
        )
    return out


WEIGHTED_METHODS = ("lyapunov", "quadrature", "closed_form")


def weighted_rms(car, road, method: str = "lyapunov", weighting: str = "k") -> float:
    """ISO 2631-1 frequency-weighted RMS of the body acceleration, m/s².

    Parameters
    ----------
    car : QuarterCar
    road : ISO8608Road
    method : {"lyapunov", "quadrature", "closed_form"}, optional
        ``"lyapunov"``: the weighting as a cascade of second-order sections
        (:func:`~suspension_tf.weighting.weighting_filter`) in series with the road-driven
        car, and the Lyapunov equation of the whole. ``"quadrature"``: adaptive quadrature of
        ``|W(j2πf)|² G_acc(f)`` over [0, ∞) Hz. ``"closed_form"``: the causal-spectrum solve
        of :func:`~suspension_tf.weighting.weighted_variance` (what the batched engine uses).
    weighting : {"k", "d"}, optional
        Wk (vertical, the default) or Wd.

    Examples
    --------
    >>> from suspension_tf import ISO8608Road, QuarterCar
    >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    >>> road = ISO8608Road("C")
    >>> a = weighted_rms(car, road)
    >>> round(a / weighted_rms(car, road, method="closed_form"), 8)
    1.0
    """
    if method == "closed_form":
        _no_tire_damping(car, "method='closed_form'")
        if weighting not in ("k", "Wk", "wk"):
            raise ParameterError("method='closed_form' is implemented for Wk only")
        var = weighted_acceleration_variance(
            car.unsprung_mass, car.sprung_mass, car.tire_stiffness, car.stiffness,
            car.damping, road.velocity_intensity, road.cutoff_angular_frequency,
            filtered=road.model == "filtered",
        )  # fmt: skip
        return math.sqrt(float(var[0]))
    a, b, c = augmented_matrices(car, road)
    c_acc = c[RESPONSES.index("body_acceleration") : RESPONSES.index("body_acceleration") + 1]
    if method == "lyapunov":
        aw, bw, cw, dw = weighting_matrices(weighting)
        n, nw = a.shape[0], aw.shape[0]
        big_a = np.block([[a, np.zeros((n, nw))], [bw @ c_acc, aw]])
        big_b = np.vstack([b, np.zeros((nw, 1))])
        big_c = np.hstack([dw @ c_acc, cw])
        p = _state_covariance(big_a, big_b, np.eye(1))
        return math.sqrt(float((big_c @ p @ big_c.T)[0, 0]))
    if method != "quadrature":
        raise ParameterError(f"method must be one of {WEIGHTED_METHODS}, got {method!r}")
    poles = np.linalg.eigvals(a)
    marks = {0.4, 2.37, 3.35, 12.5, 100.0}
    for p_ in poles:
        for w in (abs(p_.imag), abs(p_)):
            if w > 0:
                marks.add(w / (2 * math.pi))
    edges = [0.0, *sorted(marks)]
    eye = np.eye(a.shape[0])

    def integrand(f):
        s = 2j * math.pi * f
        h = c_acc[0] @ np.linalg.solve(s * eye - a, b[:, 0])
        wk = frequency_weighting(f, weighting)
        return 2.0 * (abs(h) ** 2) * abs(wk) ** 2  # one-sided per Hz, unit intensity: 2|H|²

    total = sum(
        scipy.integrate.quad(integrand, lo, hi, epsabs=0.0, epsrel=1e-12, limit=400)[0]
        for lo, hi in itertools.pairwise(edges)
    )
    total += scipy.integrate.quad(integrand, edges[-1], np.inf, epsabs=0.0, epsrel=1e-12,
                                  limit=400)[0]  # fmt: skip
    return math.sqrt(total)


def batch_rms(
    road,
    *,
    sprung_mass=None,
    unsprung_mass=None,
    tire_stiffness=None,
    stiffness=None,
    damping=None,
    damping_ratio=None,
    frequency_ratio=None,
    mass_ratio=None,
    tire_frequency=None,
    gravity=None,
    weighted: bool = False,
) -> dict:
    """RMS of the five responses of arrays of linear cars on ``road``, in closed form.

    Give the cars either physically, (``sprung_mass`` kg, ``unsprung_mass`` kg,
    ``tire_stiffness`` N/m, ``stiffness`` N/m, ``damping`` N·s/m), or by the paper's
    characteristic parameters (``damping_ratio`` ξe, ``frequency_ratio`` γ, ``mass_ratio`` μ,
    ``tire_frequency`` ωt in rad/s), which fix every response. Arrays broadcast.

    Parameters
    ----------
    road : ISO8608Road
    gravity : array_like, optional
        g, m/s² (for the relative dynamic load); standard gravity by default.
    weighted : bool, optional
        Also the ISO 2631-1 Wk-weighted body acceleration (costs a 5×5 solve per car).

    Returns
    -------
    dict of ndarray
        The responses of :data:`~suspension_tf.quarter_car.RESPONSES` (m/s², m, m/s, m, 1),
        of the broadcast shape; equal to :meth:`QuarterCar.rms` to about 1e-14.

    Examples
    --------
    >>> from suspension_tf import ISO8608Road
    >>> r = batch_rms(ISO8608Road("C"), damping_ratio=[0.2, 0.3], frequency_ratio=0.2,
    ...               mass_ratio=5.0, tire_frequency=60.0)
    >>> r["body_acceleration"].shape
    (2,)
    """
    m1, m2, kt, k, lam = _batch_cars(sprung_mass, unsprung_mass, tire_stiffness, stiffness,
                                     damping, damping_ratio, frequency_ratio, mass_ratio,
                                     tire_frequency)  # fmt: skip
    g = STANDARD_GRAVITY if gravity is None else _positive_array("gravity", gravity)
    try:
        m1, m2, kt, k, lam, g = np.broadcast_arrays(m1, m2, kt, k, lam, g)
    except ValueError:
        raise ParameterError("the car parameter arrays do not broadcast together") from None
    w, a = road.velocity_intensity, road.cutoff_angular_frequency
    with np.errstate(all="ignore"):
        var = car_variances_unchecked(m1, m2, kt, k, lam, w, a, g)  # the arrays are checked
        out = {n: np.sqrt(v) for n, v in var.items()}
    for name, v in out.items():
        _refuse_nonfinite(v, (m1, m2, kt, k, lam), f"the {name} RMS is not finite",
                          "parameters too far outside physical ranges")  # fmt: skip
    if weighted:
        out["weighted_body_acceleration"] = _batch_weighted(road, m1, m2, kt, k, lam)
    return out


def _batch_cars(sprung_mass, unsprung_mass, tire_stiffness, stiffness, damping, damping_ratio,
                frequency_ratio, mass_ratio, tire_frequency):  # fmt: skip
    """(m1, m2, kt, k, λ) from the physical or the characteristic parameters (one or the other)."""
    physical = (sprung_mass, unsprung_mass, tire_stiffness, stiffness, damping)
    dimless = (damping_ratio, frequency_ratio, mass_ratio, tire_frequency)
    names_p = ("sprung_mass", "unsprung_mass", "tire_stiffness", "stiffness", "damping")
    names_d = ("damping_ratio", "frequency_ratio", "mass_ratio", "tire_frequency")
    if all(v is not None for v in physical) and all(v is None for v in dimless):
        m2, m1, kt, k, lam = (_positive_array(n, v) for n, v in zip(names_p, physical))
        return m1, m2, kt, k, lam
    if all(v is not None for v in dimless) and all(v is None for v in physical):
        xi, gam, mu, wt = (_positive_array(n, v) for n, v in zip(names_d, dimless))
        m1 = np.ones(())
        m2 = mu * m1
        kt = m1 * wt**2
        w0 = gam * wt
        k = m2 * w0**2
        lam = 2.0 * xi * m2 * w0
        return m1, m2, kt, k, lam
    raise ParameterError(
        "give either all of sprung_mass, unsprung_mass, tire_stiffness, stiffness, damping "
        "or all of damping_ratio, frequency_ratio, mass_ratio, tire_frequency"
    )


def _batch_weighted(road, m1, m2, kt, k, lam):
    """The Wk-weighted body acceleration RMS of broadcast arrays of cars, m/s²."""
    w, a = road.velocity_intensity, road.cutoff_angular_frequency
    flat = [x.ravel() for x in (m1, m2, kt, k, lam)]
    with np.errstate(all="ignore"):
        var = weighted_acceleration_variance(*flat, w, a, filtered=road.model == "filtered")
    _refuse_nonfinite(
        var.reshape(m1.shape),
        (m1, m2, kt, k, lam),
        "the Wk-weighted acceleration is not computable",
        "its frequencies lie decades away from the weighting's 0.4-100 Hz",
    )
    return np.sqrt(var).reshape(m1.shape)


def _refuse_nonfinite(values, cars, what, why):
    """An UnstableSystemError naming the first car (m1, m2, kt, k, λ) whose value is not finite."""
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        m1, m2, kt, k, lam = cars
        i = np.unravel_index(bad[0], m1.shape)
        raise UnstableSystemError(
            f"{what} in double precision for {bad.size} car(s), first at index "
            f"{tuple(int(j) for j in i)} (m2 = {m2[i]:.4g} kg, m1 = {m1[i]:.4g} kg, kt = "
            f"{kt[i]:.4g} N/m, k = {k[i]:.4g} N/m, lambda = {lam[i]:.4g} N*s/m): {why}"
        )


def _no_tire_damping(car, what):
    if getattr(car, "tire_damping", 0.0):
        raise ParameterError(
            f"{what} has no tire damping (tire_damping = {car.tire_damping:g} N*s/m): use "
            "method='lyapunov' or 'quadrature'"
        )


def _positive_array(name, value):
    arr = np.asarray(value)
    if arr.dtype == bool or arr.dtype.kind not in "iuf":
        raise ParameterError(f"{name} must be numeric, got {value!r}")
    if arr.size == 0:
        raise ParameterError(f"{name} must hold at least one value, got an empty array")
    arr = arr.astype(float)
    bad = ~(np.isfinite(arr) & (arr > 0))
    if bad.any():
        first = np.argwhere(bad)[0] if arr.ndim else ()
        raise ParameterError(
            f"{name} must be finite and > 0; first bad value {arr[tuple(first)]!r} at index "
            f"{tuple(int(i) for i in first)}"
        )
    return arr
