"""Variances of arrays of quarter cars whose tire is damped, by Lyapunov equations.

The closed forms of :mod:`.closed_forms` are for the paper's undamped tire. With a tire damping
ct the road velocity drives the wheel directly (``m1 z̈u = kt z1 + ct ż1 - F``), and each
design's variances come from the Lyapunov equation of its road filter and car
(:meth:`~suspension_tf.QuarterCar.velocity_matrices`), one design at a time: a row never
depends on its batch. The relative dynamic load is the tire's elastic part ``kt z1``.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import UnstableSystemError
from .spectra import _state_covariance
from .weighting import weighting_matrices

__all__ = ["damped_tire_variances"]


def _matrices(m1, m2, kt, ct, k, lam, intensity, cutoff):
    """(A, B, C) from unit white noise to (body acceleration, z2, ż2, z1): road filter + car."""
    a_car = np.array([[0.0, 0.0, -1.0, 0.0],
                      [0.0, 0.0, 1.0, -1.0],
                      [kt / m1, -k / m1, -(lam + ct) / m1, lam / m1],
                      [0.0, k / m2, lam / m2, -lam / m2]])  # fmt: skip
    b_car = np.array([1.0, 0.0, ct / m1, 0.0])
    c_car = np.array([[0.0, k / m2, lam / m2, -lam / m2],
                      [0.0, 1.0, 0.0, 0.0],
                      [0.0, 0.0, 1.0, -1.0],
                      [1.0, 0.0, 0.0, 0.0]])  # fmt: skip
    b = math.sqrt(intensity)
    if cutoff == 0.0:  # white road velocity: b w drives the car directly
        return a_car, (b * b_car)[:, None], c_car
    # filtered: ż_r = -a z_r + b w, road velocity -a z_r + b w
    a = np.zeros((5, 5))
    a[0, 0] = -cutoff
    a[1:, 0] = -cutoff * b_car
    a[1:, 1:] = a_car
    big_b = np.concatenate([[b], b * b_car])[:, None]
    c = np.hstack([np.zeros((4, 1)), c_car])
    return a, big_b, c


def damped_tire_variances(m1, m2, kt, ct, k, lam, intensity, cutoff, gravity, weighted=False):
    """Variances of the responses of damped-tire cars, arrays over designs.

    Parameters
    ----------
    m1, m2, kt, ct, k, lam : array_like
        Masses (kg), tire stiffness (N/m) and damping (N·s/m), suspension stiffness (N/m)
        and damping (N·s/m).
    intensity, cutoff : array_like
        Road-velocity intensity W (m²/s) and filter pole a (rad/s, 0: white road velocity).
    gravity : array_like
        g, m/s² (the relative dynamic load's normaliser).
    weighted : bool, optional
        Also the ISO 2631-1 Wk-weighted body acceleration's variance.

    Returns
    -------
    dict of ndarray
        ``body_acceleration`` ((m/s²)²), ``suspension_deflection`` (m²),
        ``suspension_velocity`` ((m/s)²), ``tire_deflection`` (m²),
        ``relative_dynamic_load`` (1) and, if asked, ``weighted_body_acceleration``.

    Examples
    --------
    >>> import suspension_tf as st
    >>> road = st.ISO8608Road("C")
    >>> v = damped_tire_variances([650.0], [3250.0], [7.8e5], [2e3], [2.7e5], [3e4],
    ...                           [road.velocity_intensity], [road.cutoff_angular_frequency],
    ...                           [9.81])
    >>> round(float(v["body_acceleration"][0]) ** 0.5, 4)  # m/s²
    1.2098
    """
    arrays = np.broadcast_arrays(
        *(np.asarray(x, dtype=float) for x in (m1, m2, kt, ct, k, lam, intensity, cutoff, gravity))
    )
    n = arrays[0].size
    flat = [x.ravel() for x in arrays]
    names = ("body_acceleration", "suspension_deflection", "suspension_velocity",
             "tire_deflection")  # fmt: skip
    out = {name: np.full(n, np.nan) for name in names}
    if weighted:
        out["weighted_body_acceleration"] = np.full(n, np.nan)
        aw, bw, cw, dw = weighting_matrices("k")
    for i in range(n):
        m1i, m2i, kti, cti, ki, li, wi, ai, _ = (x[i] for x in flat)
        a, b, c = _matrices(m1i, m2i, kti, cti, ki, li, wi, ai)
        try:
            p = _state_covariance(a, b, np.eye(1))
        except (UnstableSystemError, np.linalg.LinAlgError):  # NaN, as in the closed forms
            continue
        var = np.einsum("ij,jk,ik->i", c, p, c)
        for j, name in enumerate(names):
            out[name][i] = var[j]
        if weighted:
            nx, nw = a.shape[0], aw.shape[0]
            big_a = np.block([[a, np.zeros((nx, nw))], [bw @ c[:1], aw]])
            big_b = np.vstack([b, np.zeros((nw, 1))])
            big_c = np.hstack([dw @ c[:1], cw])
            try:
                pw = _state_covariance(big_a, big_b, np.eye(1))
            except (UnstableSystemError, np.linalg.LinAlgError):
                continue
            out["weighted_body_acceleration"][i] = float((big_c @ pw @ big_c.T)[0, 0])
    load = flat[2] / ((flat[0] + flat[1]) * flat[8])
    out["relative_dynamic_load"] = load * load * out["tire_deflection"]
    return {name: v.reshape(arrays[0].shape) for name, v in out.items()}
