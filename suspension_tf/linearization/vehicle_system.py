"""The equivalent linear vehicle's matrices, its road inputs and its outputs as rows.

q = (z, θ[, φ], z_u per wheel); strut i: z2_i = J_i q, J_i = (−1, −x_i[, −y_i], e_i), force
k_i z2_i + λ_i ż2_i; tire kt_i (w_i − z_ui); M q̈ + C q̇ + K q = Kt w. Wheel i reads its track
τ_i = (x_1 − x_i)/v after the front axle.

With a ``regression`` (the corner closure, :mod:`.vehicle_closure`) strut i's force is instead
a regression on every state of its corner, c_i · (z2_i, ż2_i, zt_i, ż_s,i, w_i): its deflection
and velocity, its tire's deflection w_i − z_ui, the body's velocity above it
ż_s,i = P_i q̇ (P_i = (1, x_i[, y_i])) and the road under the wheel, w_i. The last two reach the
body directly from the road input, so the body's accelerations have a feedthrough of w (the
rows of B on the body coordinates), which the outputs and the Wk filters carry.
"""

from __future__ import annotations

import numpy as np

from ..linear.weighting import weighting_matrices


def _matrices(vehicle, lam, k, tire=None, regression=None, clip=None):
    """(A, input columns B_i, strut rows J, inverse mass matrix) of the equivalent vehicle.

    q = (z, θ[, φ], z_u per wheel); strut i: z2_i = J_i q, J_i = (−1, −x_i[, −y_i], e_i).
    ``tire``: each wheel's (equivalent) tire stiffness, N/m (default: the wheels' kt).
    ``regression``: (wheels, 5) strut force regressions on (z2, ż2, zt, ż_s, w) of each corner
    (N/m, N·s/m, N/m, N·s/m, N/m), in place of ``lam`` and ``k``; ``clip``: with it, (wheels,
    5) regressions of each unilateral tire's clip (the force that keeps it from pulling) on the
    same states, a force on the wheel alone.
    """
    wheels = vehicle.wheels
    tires = tire
    body = [vehicle.body_mass, vehicle.pitch_inertia]
    if vehicle.two_tracks:
        body.append(vehicle.roll_inertia)
    n_b, n_w = len(body), len(wheels)
    n_q = n_b + n_w
    mass = np.array(body + [w.unsprung_mass for w in wheels])
    jac = np.zeros((n_w, n_q))
    inputs = np.zeros((n_q, n_w))
    tire = np.zeros(n_q)
    for i, wheel in enumerate(wheels):
        jac[i, :n_b] = (-1.0, -wheel.x, -wheel.y)[:n_b]
        jac[i, n_b + i] = 1.0
        kt = wheel.tire_stiffness if tires is None else tires[i]
        tire[n_b + i] = kt
        inputs[n_b + i, i] = kt
    if regression is None:
        stiff = jac.T @ (np.asarray(k)[:, None] * jac) + np.diag(tire)
        damp = jac.T @ (np.asarray(lam)[:, None] * jac)
    else:
        # F_i = c_i · (J_i q, J_i q̇, w_i − z_ui, P_i q̇, w_i) acts as −J_iᵀ F_i on q
        c = np.asarray(regression, dtype=float)
        wheel_rows = np.eye(n_q)[n_b:]
        body_rows = np.hstack([np.array([(1.0, w.x, w.y)[:n_b] for w in wheels]),
                               np.zeros((n_w, n_w))])  # fmt: skip
        on_q = c[:, :1] * jac - c[:, 2:3] * wheel_rows
        on_v = c[:, 1:2] * jac + c[:, 3:4] * body_rows
        stiff = jac.T @ on_q + np.diag(tire)
        damp = jac.T @ on_v
        inputs = inputs - jac.T * (c[:, 2] + c[:, 4])[None, :]
        if clip is not None:  # + e_i (clip_i): the tire's clip pushes the wheel alone
            t = np.asarray(clip, dtype=float)
            stiff = stiff - wheel_rows.T @ (t[:, :1] * jac - t[:, 2:3] * wheel_rows)
            damp = damp - wheel_rows.T @ (t[:, 1:2] * jac + t[:, 3:4] * body_rows)
            inputs = inputs + wheel_rows.T * (t[:, 2] + t[:, 4])[None, :]
    inv = 1.0 / mass
    a = np.block(
        [[np.zeros((n_q, n_q)), np.eye(n_q)], [-inv[:, None] * stiff, -inv[:, None] * damp]]
    )
    b = np.vstack([np.zeros((n_q, n_w)), inv[:, None] * inputs])
    return a, b, jac, np.diag(inv)


def _with_weighting(a, b, rows):
    """The car's state extended by an ISO 2631-1 Wk filter for each acceleration row over
    u = (w, x) (the filter is linear and time-invariant, so each partial response gets its own
    copy; a row's road part, the corner closure's feedthrough, drives its filter directly)."""
    if not rows:
        return a, b
    aw, bw, _, _ = weighting_matrices("k")
    n, nw, n_w = a.shape[0], aw.shape[0], b.shape[1]
    big_a = np.zeros((n + nw * len(rows), n + nw * len(rows)))
    big_a[:n, :n] = a
    big_b = np.vstack([b, np.zeros((nw * len(rows), n_w))])
    for r, row in enumerate(rows):
        s = slice(n + r * nw, n + (r + 1) * nw)
        big_a[s, :n] = bw @ row[None, n_w:]
        big_a[s, s] = aw
        big_b[s] = bw @ row[None, :n_w]
    return big_a, big_b


def _delays(vehicle, road):
    x0 = vehicle.axles[0].position
    return [(x0 - w.x) / road.speed for w in vehicle.wheels]


def _tracks(vehicle, road):
    """(sources, tracks): the wheels each independent road source feeds, and for a partial
    coherence (left wheels, right wheels, B) whose cross-spectrum is added by quadrature."""
    wheels = vehicle.wheels
    everyone = [list(range(len(wheels)))]
    if not vehicle.two_tracks:
        return everyone, None
    kind = road.track_coherence.kind
    if kind == "identical":
        return everyone, None
    left = [i for i, w in enumerate(wheels) if w.side == "left"]
    right = [i for i, w in enumerate(wheels) if w.side == "right"]
    if kind == "uncorrelated":
        return [left, right], None
    # the road's two tracks lie the mean track width apart; every left wheel reads the left
    # one (axles of different track widths: their wheels read the same two lines)
    width = sum(a.track_width for a in vehicle.axles) / len(vehicle.axles)
    return [left, right], (left, right, width)


def _outputs(vehicle, a, jac, points, b=None):
    """(name, row over u = (w, x), Wk-weighted?) for the struts, and with ``points`` every
    output of the result."""
    n_w, n_q = jac.shape
    zeros_q, zeros_w = np.zeros(n_q), np.zeros(n_w)
    b = np.zeros((2 * n_q, n_w)) if b is None else b
    out = []
    for i, wheel in enumerate(vehicle.wheels):
        out.append((f"{wheel.name}.suspension_deflection", np.r_[zeros_w, jac[i], zeros_q], False))
        out.append((f"{wheel.name}.suspension_velocity", np.r_[zeros_w, zeros_q, jac[i]], False))
    if not points:
        return out
    n_b = n_q - n_w
    for i, wheel in enumerate(vehicle.wheels):
        tire = np.zeros(n_w + 2 * n_q)
        tire[i], tire[n_w + n_b + i] = 1.0, -1.0
        out.append((f"{wheel.name}.tire_deflection", tire, False))
    # body rows of q̈ = A[n_q:] x + B[n_q:] w (B's body rows: the corner closure's feedthrough)
    acc = np.hstack([b[n_q : n_q + n_b], a[n_q : n_q + n_b]])
    names = ["heave_acceleration", "pitch_acceleration", "roll_acceleration"][:n_b]
    out += [(name, acc[r], False) for r, name in enumerate(names)]
    for name, (x, y) in vehicle.points.items():
        row = acc[0] + x * acc[1] + (y * acc[2] if n_b == 3 else 0.0)
        out.append((f"{name}.acceleration", row, False))
        out.append((f"{name}.weighted_acceleration", row, True))
    return out
