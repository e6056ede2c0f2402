"""Compiled inner loop of the time-domain simulation (numba).

One function advances an ensemble of independent runs by a block of time steps. Each run
owns its random stream (xoshiro256** seeded from a numpy ``SeedSequence`` child, normals by
Box–Muller), so a run's numbers depend on its seed alone: not on the thread, the chunk or
the machine it runs on. Statistics are accumulated per run; no history is kept unless a
history buffer is passed.

Model (Eq. 1–6, state x = [zr, zu, zs, żu, żs]):
``m1 z̈u = kt (zr - zu) - F``, ``m2 z̈s = F`` with the strut force
``F = spring(z2) + stops(z2) + c ż2 + R± ż2|ż2| + table(ż2) + Ff sat(ż2/ε)``, z2 = zu - zs,
with R+ = Rc in compression (ż2 > 0) and R- = Rr in rebound, linear bump stops of stiffness kb
beyond the clearances sc and se, and a piecewise-linear damper table (its end segments
continued).
Integrator: Heun (explicit trapezoidal, 2nd order) with the road displacement linear in time
over a step between its exact samples.
"""

from __future__ import annotations

import numpy as np

try:
    import numba
    from numba import njit, prange, uint64
except ImportError:  # pragma: no cover - exercised only without the extra
    numba = None

__all__ = ["HAVE_NUMBA", "advance"]

HAVE_NUMBA = numba is not None

# Layout of the parameter vector p (see simulation._spec): P_QUADRATIC is Rc, P_REBOUND Rr
(P_KIND, P_K1, P_K2, P_LIMIT, P_WEIGHT, P_INDEX, P_VISCOUS, P_QUADRATIC, P_EPS, P_FRICTION,
 P_REBOUND, P_STOP_C, P_STOP_E, P_STOP_K, P_TABLE, P_FORCE_BIN) = range(16)  # fmt: skip
N_P = 16
SPRING_LINEAR, SPRING_TAYLOR, SPRING_GAS = 0.0, 1.0, 2.0
# Layout of q: m1, m2, kt, phi, road step std, dt, load normaliser kt/((m1+m2) g), stroke S,
# tire damping ct, and the floor of the relative dynamic tire load (-inf: a bilateral tire; -1:
# a unilateral one, whose force kt (zr - zu) + (m1 + m2) g never goes below zero)
N_OUT = 5  # body_acceleration, suspension_deflection, suspension_velocity, tire_deflection, load
# Layout of acc: sums (5), sums of squares (5), count, then event counts of the recorded
# samples: up-crossings of +S, down-crossings of -S, samples beyond ±S, samples with the
# relative dynamic load below -1 (the tire force would be negative)
# ... then sums of |ż2|, |ż2|³, ż2⁴, z2³ and z2⁴ (the shape of the distributions), of
# ż2|ż2| and of the friction's sat(ż2/ε) (their asymmetry), and of the damper force
# F_d = c ż2 + R ż2|ż2| + Ff sat(ż2/ε) squared and times ż2
# ... then the samples on the compression stop and on the extension stop, and the largest |F|
# of the dynamic strut force F (beyond the static load)
N_ACC = 2 * N_OUT + 17
A_COUNT, A_UP, A_DOWN, A_BEYOND, A_LIFT = 10, 11, 12, 13, 14
A_ABS_V, A_ABS_V3, A_V4, A_Z3, A_Z4 = 15, 16, 17, 18, 19
A_V_ABS_V, A_SAT, A_FD2, A_FDV = 20, 21, 22, 23
A_STOP_C, A_STOP_E, A_FMAX = 24, 25, 26
N_FORCE_BINS = 2048  # histogram of |F| per run, width p[P_FORCE_BIN] N, the last bin open
# Layout of x: zr, zu, zs, żu, żs and the deflection z2 of the previous step (for crossings)
N_STATE = 6
STATUS_OK, STATUS_GAS_LIMIT, STATUS_NONFINITE = 0, 1, 2

if HAVE_NUMBA:

    @njit(inline="always")
    def _rotl(x, k):
        return (x << uint64(k)) | (x >> uint64(64 - k))

    @njit(inline="always")
    def _next(s):
        # xoshiro256** 1.0 (Blackman & Vigna)
        result = _rotl(s[1] * uint64(5), 7) * uint64(9)
        t = s[1] << uint64(17)
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = _rotl(s[3], 45)
        return result

    @njit(inline="always")
    def _uniform(s):
        # in (0, 1]: never 0, so log() below is finite
        return ((_next(s) >> uint64(11)) + uint64(1)) * (1.0 / 9007199254740992.0)

    @njit(inline="always")
    def _normal(s, spare, i):
        # Box–Muller; spare[i, 0] flags a cached second normal in spare[i, 1]
        if spare[i, 0] != 0.0:
            spare[i, 0] = 0.0
            return spare[i, 1]
        u1 = _uniform(s)
        u2 = _uniform(s)
        rad = np.sqrt(-2.0 * np.log(u1))
        ang = 2.0 * np.pi * u2
        spare[i, 0] = 1.0
        spare[i, 1] = rad * np.sin(ang)
        return rad * np.cos(ang)

    @njit(inline="always")
    def _table(v2, tv, tf, row, n):
        # piecewise linear, the end segments continued (binary search for the segment); the
        # table is the first n entries of row ``row`` of tv and tf
        lo, hi = 0, n - 1
        if v2 <= tv[row, 1]:
            lo = 0
        elif v2 >= tv[row, n - 2]:
            lo = n - 2
        else:
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if tv[row, mid] <= v2:
                    lo = mid
                else:
                    hi = mid
        slope = (tf[row, lo + 1] - tf[row, lo]) / (tv[row, lo + 1] - tv[row, lo])
        return tf[row, lo] + slope * (v2 - tv[row, lo])

    @njit(inline="always")
    def _damper(v2, p, row, tv, tf, n):
        sat = v2 / p[row, P_EPS]
        if sat > 1.0:
            sat = 1.0
        elif sat < -1.0:
            sat = -1.0
        quad = p[row, P_QUADRATIC] if v2 >= 0.0 else p[row, P_REBOUND]
        fd = p[row, P_VISCOUS] * v2 + quad * v2 * abs(v2) + p[row, P_FRICTION] * sat
        if p[row, P_TABLE] > 0.0:
            fd += _table(v2, tv, tf, row, n)
        return fd

    @njit(inline="always")
    def _force(z2, v2, p, row, tv, tf, n):
        # p (struts, N_P) and tv, tf (struts, L): strut ``row`` with its table n long. Rows of
        # 2D arrays, not views: a view per call costs its reference count, shared by threads
        kind = p[row, P_KIND]
        if kind == SPRING_LINEAR:
            fs = p[row, P_K1] * z2
        elif kind == SPRING_TAYLOR:
            fs = p[row, P_K1] * z2 + p[row, P_K2] * z2 * z2
        else:
            r = 1.0 - z2 / p[row, P_LIMIT]
            if r <= 0.0:
                return np.inf
            fs = p[row, P_WEIGHT] * (r ** (-p[row, P_INDEX]) - 1.0)
        if p[row, P_STOP_K] > 0.0:
            if z2 > p[row, P_STOP_C]:
                fs += p[row, P_STOP_K] * (z2 - p[row, P_STOP_C])
            elif z2 < -p[row, P_STOP_E]:
                fs += p[row, P_STOP_K] * (z2 + p[row, P_STOP_E])
        sat = v2 / p[row, P_EPS]
        if sat > 1.0:
            sat = 1.0
        elif sat < -1.0:
            sat = -1.0
        quad = p[row, P_QUADRATIC] if v2 >= 0.0 else p[row, P_REBOUND]
        # summed in the order of the paper's strut, so that its runs keep their last bits
        f = fs + p[row, P_VISCOUS] * v2 + quad * v2 * abs(v2) + p[row, P_FRICTION] * sat
        if p[row, P_TABLE] > 0.0:
            f += _table(v2, tv, tf, row, n)
        return f

    @njit(inline="always")
    def _accumulate(acc, y0, af, z2, v2, y3, load, z2_prev, crossing, stroke, stop_c, stop_e, p,
                    tv, tf, n_table, floor):  # fmt: skip
        """Add one recorded sample to a run's sums (the layout of ``acc`` above)."""
        ld = max(load * y3, floor)  # the load the tire transmits
        acc[0] += y0
        acc[1] += z2
        acc[2] += v2
        acc[3] += y3
        acc[4] += ld
        acc[5] += y0 * y0
        acc[6] += z2 * z2
        acc[7] += v2 * v2
        acc[8] += y3 * y3
        acc[9] += ld * ld
        acc[10] += 1.0
        if crossing:  # a crossing counts when both of its samples are recorded
            if z2_prev < stroke <= z2:
                acc[11] += 1.0
            if z2_prev > -stroke >= z2:
                acc[12] += 1.0
        if z2 > stroke or z2 < -stroke:
            acc[13] += 1.0
        if load * y3 < -1.0:
            acc[14] += 1.0
        av = abs(v2)
        v2sq = v2 * v2
        z2sq = z2 * z2
        acc[15] += av
        acc[16] += av * v2sq
        acc[17] += v2sq * v2sq
        acc[18] += z2sq * z2
        acc[19] += z2sq * z2sq
        sat = v2 / p[0, P_EPS]
        if sat > 1.0:
            sat = 1.0
        elif sat < -1.0:
            sat = -1.0
        fd = _damper(v2, p, 0, tv, tf, n_table)
        acc[20] += v2 * av
        acc[21] += sat
        acc[22] += fd * fd
        acc[23] += fd * v2
        if z2 > stop_c:
            acc[24] += 1.0
        elif z2 < -stop_e:
            acc[25] += 1.0
        if af > acc[26]:
            acc[26] = af

    @njit(inline="always")
    def _bin_force(fhist, af, bin_width):
        """Count |F| in its bin of the histogram (the last bin holds everything beyond)."""
        b = af / bin_width
        if b >= N_FORCE_BINS - 1:
            fhist[N_FORCE_BINS - 1] += 1.0
        else:
            fhist[int(b)] += 1.0

    @njit(inline="always")
    def _history(row, t, y0, z2, v2, y3, load, zr, zu, zs, road_velocity, floor):
        """One row of run 0's time history."""
        row[0] = t
        row[1] = y0
        row[2] = z2
        row[3] = v2
        row[4] = y3
        row[5] = max(load * y3, floor)
        row[6] = zr
        row[7] = zu
        row[8] = zs
        row[9] = road_velocity

    @njit(inline="always")
    def _heun(zr, zr1, zu, zs, vu, vs, f1, m1, m2, kt, ct, dt, p, tv, tf, n_table, tire_floor):
        """One Heun step of the wheel and body: (zu, zs, vu, vs, the force at the predictor).

        A damped tire adds ct (żr - żu), with żr = (zr1 - zr)/dt over the step: the step's
        impulse ct Δzr is then exact for any road, white road velocity included. The tire's
        dynamic force never goes below ``tire_floor`` (N; -inf for a bilateral tire).
        """
        vr = (zr1 - zr) / dt
        a1u = (max(kt * (zr - zu) + ct * (vr - vu), tire_floor) - f1) / m1
        a1s = f1 / m2
        zu2 = zu + dt * vu
        zs2 = zs + dt * vs
        vu2 = vu + dt * a1u
        vs2 = vs + dt * a1s
        f2 = _force(zu2 - zs2, vu2 - vs2, p, 0, tv, tf, n_table)
        if f2 == np.inf:
            return zu, zs, vu, vs, f2
        a2u = (max(kt * (zr1 - zu2) + ct * (vr - vu2), tire_floor) - f2) / m1
        a2s = f2 / m2
        zu += 0.5 * dt * (vu + vu2)
        zs += 0.5 * dt * (vs + vs2)
        vu += 0.5 * dt * (a1u + a2u)
        vs += 0.5 * dt * (a1s + a2s)
        return zu, zs, vu, vs, f2

    @njit(parallel=True, cache=True)
    def advance(x, rng, spare, n_steps, start, record_from, p, q, weights, acc, hist, status,
                tv, tf, fhist, road_input, road_offset):  # fmt: skip
        """Advance every run by ``n_steps`` steps of ``q[5]`` seconds.

        x (R, 5) state; rng (R, 4) uint64 streams; spare (R, 2) Box–Muller cache; ``start`` the
        global index of the first step; samples with global index >= ``record_from`` are
        accumulated in acc (R, N_ACC): sums, sums of squares, count and the event counts (see
        the layout above; a crossing counts when both of its samples are recorded). hist
        (H, 10) gets time, the five outputs, zr, zu, zs and the road velocity of run 0 (H may
        be 0).
        status (R, 2): code and global step of a failure. tv, tf: the damper table's rows
        (used when p[P_TABLE] > 0). fhist (R, N_FORCE_BINS): counts of |F| per bin (untouched
        when p[P_FORCE_BIN] is 0). road_input: a road replayed instead of the random one (its
        sample j at time j dt; empty for a random road), run i reading it from road_offset[i].
        """
        n_runs = x.shape[0]
        m1, m2, kt, phi, road_std, dt, load = q[0], q[1], q[2], q[3], q[4], q[5], q[6]
        stroke, ct, floor = q[7], q[8], q[9]
        tire_floor = floor * kt / load  # N: -(m1 + m2) g for a unilateral tire
        n_sub = weights.shape[0]
        n_hist = hist.shape[0]
        bin_width = p[P_FORCE_BIN]
        stop_c, stop_e = p[P_STOP_C], p[P_STOP_E]
        n_table = tv.shape[0]
        p, tv, tf = p.reshape((1, p.size)), tv.reshape((1, n_table)), tf.reshape((1, n_table))
        replay = road_input.shape[0] > 0
        for i in prange(n_runs):
            if status[i, 0] != STATUS_OK:
                continue
            s = rng[i]
            zr, zu, zs, vu, vs = x[i, 0], x[i, 1], x[i, 2], x[i, 3], x[i, 4]
            z2_prev = x[i, 5]
            for k in range(n_steps):
                if replay:
                    zr1 = road_input[road_offset[i] + start + k + 1]
                else:
                    g = 0.0
                    for j in range(n_sub):  # several fine draws make one coarse step (dt checks)
                        g += weights[j] * _normal(s, spare, i)
                    zr1 = phi * zr + road_std * g
                z2 = zu - zs
                v2 = vu - vs
                f1 = _force(z2, v2, p, 0, tv, tf, n_table)
                if not np.isfinite(f1):
                    status[i, 0] = STATUS_GAS_LIMIT if f1 == np.inf else STATUS_NONFINITE
                    status[i, 1] = start + k
                    break
                gk = start + k
                if gk >= record_from:
                    y0 = f1 / m2
                    y3 = zr - zu
                    af = abs(f1)
                    _accumulate(acc[i], y0, af, z2, v2, y3, load, z2_prev, gk > record_from,
                                stroke, stop_c, stop_e, p, tv, tf, n_table, floor)  # fmt: skip
                    if bin_width > 0.0:
                        _bin_force(fhist[i], af, bin_width)
                    h = gk - record_from
                    if i == 0 and h < n_hist:
                        _history(hist[h], gk * dt, y0, z2, v2, y3, load, zr, zu, zs,
                                 (zr1 - zr) / dt, floor)  # fmt: skip
                z2_prev = z2
                zu, zs, vu, vs, f2 = _heun(zr, zr1, zu, zs, vu, vs, f1, m1, m2, kt, ct, dt, p, tv,
                                           tf, n_table, tire_floor)  # fmt: skip
                if f2 == np.inf:
                    status[i, 0] = STATUS_GAS_LIMIT
                    status[i, 1] = start + k
                    break
                zr = zr1
                if not (np.isfinite(vu) and np.isfinite(vs)):
                    status[i, 0] = STATUS_NONFINITE
                    status[i, 1] = start + k
                    break
            x[i, 0] = zr
            x[i, 1] = zu
            x[i, 2] = zs
            x[i, 3] = vu
            x[i, 4] = vs
            x[i, 5] = z2_prev

    @njit(cache=True)
    def first_normals(rng, spare, count):
        """``count`` normals from each run's stream (initial conditions)."""
        out = np.empty((rng.shape[0], count))
        for i in range(rng.shape[0]):
            for j in range(count):
                out[i, j] = _normal(rng[i], spare, i)
        return out

else:  # pragma: no cover

    def advance(*args, **kwargs):
        raise ImportError(
            "time-domain simulation needs numba: pip install 'suspension-tf[simulation]'"
        )

    first_normals = advance
