"""Compiled inner loop of the whole vehicle in time (numba): a rigid body on struts and tires.

State per run: q = (z, θ, φ, z_u per wheel) and q̇. Each wheel's strut force is the quarter
car's (:func:`._kernels._force`, its parameter row charged for the wheel's static load), on
z2_i = z_ui − (z + x_i θ + y_i φ). M z̈ = Σ F, Iy θ̈ = Σ x F, Ix φ̈ = Σ y F (one track: 1/Ix = 0),
m_u z̈_ui = kt (w_i − z_ui) − F_i (a unilateral tire: its force never below −(W + m_u g)).
Heun's method, the road linear in time over a step.

Wheel i reads its track's piecewise-linear profile (spacing h = v dt) at the sample index
``k + base_i − frac_i`` at step k: the rear axles read exactly the profile the front read,
(x_1 − x_i)/v earlier. The runs are independent (a profile each), so the numbers do not
depend on the chunking.
"""

from __future__ import annotations

import numpy as np

from . import _kernels

__all__ = ["advance_vehicle"]

STATUS_OK, STATUS_GAS_LIMIT, STATUS_NONFINITE = 0, 1, 2

if _kernels.HAVE_NUMBA:
    from numba import njit, prange

    _force = _kernels._force

    @njit(inline="always")
    def _road(profile, tr, base, frac, j):
        i = j + base
        return (1.0 - frac) * profile[tr, i] + frac * profile[tr, i - 1]

    @njit(inline="always")
    def _accelerations(q, v, w, f, acc, wx, wy, inv_body, inv_mu, kt, p, tv, tf, tlen, floor):
        """Strut forces into f and q̈ into acc; False if a gas spring bottomed out. A tire's
        dynamic force never goes below ``floor`` (N; −inf: a bilateral tire)."""
        n_w = wx.shape[0]
        fz, fx, fy = 0.0, 0.0, 0.0
        for i in range(n_w):
            z2 = q[3 + i] - (q[0] + wx[i] * q[1] + wy[i] * q[2])
            v2 = v[3 + i] - (v[0] + wx[i] * v[1] + wy[i] * v[2])
            fi = _force(z2, v2, p, i, tv, tf, tlen[i])
            if fi == np.inf:
                return False
            f[i] = fi
            fz += fi
            fx += wx[i] * fi
            fy += wy[i] * fi
            acc[3 + i] = (max(kt[i] * (w[i] - q[3 + i]), floor[i]) - fi) * inv_mu[i]
        acc[0] = fz * inv_body[0]
        acc[1] = fx * inv_body[1]
        acc[2] = fy * inv_body[2]
        return True

    @njit(inline="always")
    def _record(a, q, v, w, acc, wx, wy, load_norm, points, stop_c, stop_e, load_floor,
                weighted):  # fmt: skip
        """Add one sample: body accelerations, points (and their Wk-weighted accelerations),
        each wheel's four outputs and events."""
        n_w, n_p = wx.shape[0], points.shape[0]
        n_out = 3 + 2 * n_p + 4 * n_w
        j = 0
        for r in range(3):
            a[j] += acc[r]
            a[n_out + j] += acc[r] * acc[r]
            j += 1
        for r in range(n_p):
            y = acc[0] + points[r, 0] * acc[1] + points[r, 1] * acc[2]
            a[j] += y
            a[n_out + j] += y * y
            j += 1
        for r in range(n_p):
            y = weighted[r]
            a[j] += y
            a[n_out + j] += y * y
            j += 1
        ev = 2 * n_out + 1
        for i in range(n_w):
            z2 = q[3 + i] - (q[0] + wx[i] * q[1] + wy[i] * q[2])
            v2 = v[3 + i] - (v[0] + wx[i] * v[1] + wy[i] * v[2])
            y3 = w[i] - q[3 + i]
            ld = max(load_norm[i] * y3, load_floor[i])  # the load the tire transmits
            for val in (z2, v2, y3, ld):
                a[j] += val
                a[n_out + j] += val * val
                j += 1
            if load_norm[i] * y3 < -1.0:  # the tire off the road (or pulling)
                a[ev + 3 * i] += 1.0
            if z2 > stop_c[i]:
                a[ev + 3 * i + 1] += 1.0
            elif z2 < -stop_e[i]:
                a[ev + 3 * i + 2] += 1.0
        a[2 * n_out] += 1.0

    @njit(parallel=True, cache=True)
    def advance_vehicle(x, n_steps, start, record_from, dt, inv_body, wx, wy, inv_mu, kt,
                        load_norm, p, tv, tf, tlen, profile, track, base, frac, points, acc,
                        status, load_floor, wk_phi, wk_g0, wk_g1, wk_c):  # fmt: skip
        """Advance every run by ``n_steps`` steps of ``dt`` s (see the module docstring).

        x (R, 2 (3 + N) + P (S + 1)) state: q, q̇, then per body point the S states of its
        ISO 2631-1 Wk filter (discretized for an input linear between samples: x' = Φ x +
        Γ0 u_k + Γ1 (u_(k+1) − u_k), ``wk_*``) and its last input;
        profile (R, tracks, samples) per run; acc (R, 2 O + 1 + 3 N):
        sums and sums of squares of the O outputs, the sample count, then per wheel the
        samples with the relative dynamic load below −1, on the compression stop and on the
        extension stop. status (R, 2): code and global step of a failure.
        """
        n_runs, n_w = x.shape[0], wx.shape[0]
        n = 3 + n_w
        stop_c = p[:, _kernels.P_STOP_C]
        stop_e = p[:, _kernels.P_STOP_E]
        floor = load_floor * kt / load_norm  # N: −(W + m_u g) for a unilateral tire
        for r in prange(n_runs):
            if status[r, 0] != STATUS_OK:
                continue
            q, v = x[r, :n].copy(), x[r, n : 2 * n].copy()
            n_p, n_f = points.shape[0], wk_phi.shape[0]
            xw = x[r, 2 * n :].copy().reshape(n_p, n_f + 1)  # filter states, last input
            yw = np.zeros(n_p)
            q2, v2, a1, a2 = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
            w0, w1, f = np.empty(n_w), np.empty(n_w), np.empty(n_w)
            prof = profile[r]
            for i in range(n_w):
                w1[i] = _road(prof, track[i], base[i], frac[i], start)
            for k in range(n_steps):
                gk = start + k
                for i in range(n_w):  # the road at the step's start is the last step's end
                    w0[i] = w1[i]
                    w1[i] = _road(prof, track[i], base[i], frac[i], gk + 1)
                if not _accelerations(q, v, w0, f, a1, wx, wy, inv_body, inv_mu, kt, p, tv,
                                      tf, tlen, floor):  # fmt: skip
                    status[r, 0], status[r, 1] = STATUS_GAS_LIMIT, gk
                    break
                for ip in range(n_p):
                    u = a1[0] + points[ip, 0] * a1[1] + points[ip, 1] * a1[2]
                    if gk > 0:
                        last = xw[ip, n_f]
                        new = wk_phi @ xw[ip, :n_f] + wk_g0 * last + wk_g1 * (u - last)
                        xw[ip, :n_f] = new
                    xw[ip, n_f] = u
                    yw[ip] = wk_c @ xw[ip, :n_f]
                if gk >= record_from:
                    _record(acc[r], q, v, w0, a1, wx, wy, load_norm, points, stop_c, stop_e,
                            load_floor, yw)  # fmt: skip
                for j in range(n):
                    q2[j] = q[j] + dt * v[j]
                    v2[j] = v[j] + dt * a1[j]
                if not _accelerations(q2, v2, w1, f, a2, wx, wy, inv_body, inv_mu, kt, p, tv,
                                      tf, tlen, floor):  # fmt: skip
                    status[r, 0], status[r, 1] = STATUS_GAS_LIMIT, gk
                    break
                finite = True
                for j in range(n):
                    q[j] += 0.5 * dt * (v[j] + v2[j])
                    v[j] += 0.5 * dt * (a1[j] + a2[j])
                    finite = finite and np.isfinite(v[j])
                if not finite:
                    status[r, 0], status[r, 1] = STATUS_NONFINITE, gk
                    break
            x[r, :n] = q
            x[r, n : 2 * n] = v
            x[r, 2 * n :] = xw.ravel()

else:  # pragma: no cover

    def advance_vehicle(*args, **kwargs):
        raise ImportError(
            "time-domain simulation needs numba: pip install 'suspension-tf[simulation]'"
        )
