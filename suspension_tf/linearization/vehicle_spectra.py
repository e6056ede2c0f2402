"""The equivalent linear vehicle as a python-control system, and its output spectra.

The system's inputs are the road elevations under the wheels (one per wheel, m): a state-space
model cannot hold the wheelbase delay, so the road's tracks relate them — wheel i reads its
track τ_i = (x_1 − x_i)/v after the front — and :func:`output_psd` applies the delays and the
left/right coherence exactly in the frequency domain.
"""

from __future__ import annotations

import math

import control
import numpy as np

from ..errors import ParameterError
from ..linear.weighting import weighting_matrices
from .vehicle_system import _delays, _matrices, _outputs

__all__ = ["equivalent_system", "output_psd"]


def _rows(vehicle, lam, k, tire=None, regression=None, clip=None):
    a, b, jac, _ = _matrices(vehicle, lam, k, tire, regression, clip)
    outs = _outputs(vehicle, a, jac, points=True, b=b)
    g = vehicle.gravity
    for w in vehicle.wheels:
        tire = next(row for name, row, _ in outs if name == f"{w.name}.tire_deflection")
        scale = w.tire_stiffness / (w.static_load + w.unsprung_mass * g)
        outs.append((f"{w.name}.relative_dynamic_load", scale * tire, False))
    return a, b, outs


def equivalent_system(vehicle, lam, k, tire=None, regression=None,
                      clip=None) -> control.StateSpace:  # fmt: skip
    """The equivalent linear vehicle: inputs ``road_<wheel>`` (m), the unweighted outputs of
    the result's ``rms`` with their dots as underscores (python-control's signal names
    allow no dots): ``front_suspension_deflection``, ``driver_acceleration``, …
    ``regression``, ``clip``: the corner closure's strut and tire forces
    (:func:`.vehicle_system._matrices`)."""
    a, b, outs = _rows(vehicle, lam, k, tire, regression, clip)
    outs = [(name, row) for name, row, weighted in outs if not weighted]
    n_w = b.shape[1]
    c = np.array([row[n_w:] for _, row in outs])
    d = np.array([row[:n_w] for _, row in outs])
    n_q = a.shape[0] // 2
    coords = ["heave", "pitch", "roll"][: n_q - n_w] + [f"{w.name}_wheel" for w in vehicle.wheels]
    return control.ss(a, b, c, d, inputs=[f"road_{w.name}" for w in vehicle.wheels],
                      outputs=[name.replace(".", "_") for name, _ in outs],
                      states=coords + [f"{q}_velocity" for q in coords],
                      name="equivalent_vehicle")  # fmt: skip


def output_psd(vehicle, road, lam, k, tire, output, frequency, regression=None, clip=None):
    """One-sided temporal PSD per Hz of ``output`` at ``frequency`` (Hz), delays and coherence
    exact: ``2π Σ_ij Y_i Y_j* e^{−jω(τ_i − τ_j)} S_ij(ω)``, S_ij = G(ω) on one track and
    coh(ω/v) G(ω) across, G the road's one-sided PSD per rad/s (the equivalent linear
    vehicle's: with the corner closure, without its residual forces)."""
    a, b, outs = _rows(vehicle, lam, k, tire, regression, clip)
    names = [name for name, _, _ in outs]
    if output not in names:
        raise ParameterError(f"output must be one of {', '.join(names)}, got {output!r}")
    _, row, weighted = outs[names.index(output)]
    f = np.asarray(frequency, dtype=float)
    omega = 2.0 * math.pi * f.ravel()
    s = 1j * omega
    n, n_w = a.shape[0], b.shape[1]
    h = np.linalg.solve(s[:, None, None] * np.eye(n) - a, np.broadcast_to(b, (s.size, n, n_w)))
    y = row[:n_w] + np.einsum("k,fki->fi", row[n_w:], h)
    if weighted:
        aw, bw, cw, dw = weighting_matrices("k")
        hw = np.linalg.solve(s[:, None, None] * np.eye(aw.shape[0]) - aw,
                             np.broadcast_to(bw, (s.size, *bw.shape)))  # fmt: skip
        y *= ((cw @ hw)[:, 0, 0] + dw[0, 0])[:, None]
    y *= np.exp(-s[:, None] * np.asarray(_delays(vehicle, road)))
    sides = [w.side for w in vehicle.wheels]
    coh = road.track_coherence
    width = (sum(ax.track_width for ax in vehicle.axles) / len(vehicle.axles)
             if vehicle.two_tracks else 1.0)  # fmt: skip
    cross = coh(omega / road.speed, width)
    total = np.zeros(omega.size)
    for i in range(n_w):
        for j in range(n_w):
            factor = 1.0 if sides[i] == sides[j] else cross
            total += factor * (y[:, i] * y[:, j].conj()).real
    psd = 2.0 * math.pi * road.temporal_psd_angular(omega) * total
    return psd.reshape(f.shape)
