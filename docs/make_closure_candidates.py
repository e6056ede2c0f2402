"""Regenerate docs/closure-candidates.md: the non-Gaussian closures tried and what each achieved.

Run:  python docs/make_closure_candidates.py > docs/closure-candidates.md   (about a minute)

Every candidate is evaluated on the designs of docs/validation_grid.json with the tire on the
road, against the Monte Carlo values stored there. The candidates that predict the shape of
the deflection velocity's distribution are compared on E|ż2|³/σ³ (c3), which sets the
equivalent damping λ2 = c3 R σ; those that predict the responses, on the five RMS values.
"""

from __future__ import annotations

import json
import math
import pathlib
import warnings

import numpy as np
import scipy.integrate
import scipy.linalg

import suspension_tf as st
import suspension_tf.linearization.closure as closure_module
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linear.spectra import _state_covariance, augmented_matrices
from suspension_tf.linearization.residual import hermite_coefficients

GRID = pathlib.Path(__file__).with_name("validation_grid.json")
GAUSS_C3 = 2 * math.sqrt(2 / math.pi)
NMAX = 15


def designs():
    grid = json.loads(GRID.read_text(encoding="utf-8"))
    out = []
    for r in grid["designs"]:
        if r["status"] != "ok" or r["lift_off_fraction"] > 1e-3:
            continue
        inp = r["inputs"]
        susp = st.HydropneumaticSuspension.paper(
            **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
        )
        out.append((r, susp, st.ISO8608Road(inp["road_class"], speed=inp["speed"])))
    return out


def linear_parts(res):
    """A, P, C_v, B_F of the equivalent linear system (road-augmented, velocity input)."""
    car, road = res.car, res.road
    a, b, c = augmented_matrices(car, road)
    p = _state_covariance(a, b, np.eye(1))
    nf = a.shape[0] - 4
    cv = np.zeros(a.shape[0])
    cv[nf + 2], cv[nf + 3] = 1.0, -1.0
    bf = np.zeros(a.shape[0])
    bf[nf + 2], bf[nf + 3] = -1.0 / car.unsprung_mass, 1.0 / car.sprung_mass
    return a, p, c, cv, bf


def ucna_c3(c, r, ff, tau, d):
    """c3 of the unified coloured-noise density of dż2/dt = -c F_d(ż2) + OU(τ, D)."""
    s = (3 * d / (c * r)) ** (1 / 3)
    al = 2 * c * tau * r * s
    a3, a1 = (c / d) * r * s**3 / 3, (c / d) * ff * s
    a4, a2 = (c / d) * c * tau * r**2 * s**4 / 2, (c / d) * c * tau * r * ff * s**2

    def f(y, k):
        return y**k * (1 + al * y) * math.exp(-a3 * y**3 - a1 * y - a4 * y**4 - a2 * y * y)

    m = [scipy.integrate.quad(f, 0, np.inf, args=(k,), limit=300)[0] for k in (0, 2, 3)]
    return m[2] / m[0] / (m[1] / m[0]) ** 1.5


def volterra_c3_kurt(res):
    """First-order Wiener-Hermite correction of c3 and of the kurtosis."""
    a, p, _, cv, bf = linear_parts(res)
    w, v = np.linalg.eig(a)
    vi = np.linalg.inv(v)
    sig2 = float(cv @ p @ cv)
    hr = (cv @ v) * (vi @ bf)
    rr = (cv @ v) * (vi @ p @ cv) / sig2
    t = np.linspace(0, 40 / np.min(np.abs(w.real)), 20001)
    e = np.exp(np.outer(t, w))
    h, rho = (e @ hr).real, (e @ rr).real
    s = res.suspension
    sig = math.sqrt(sig2)
    c3 = GAUSS_C3
    kurt = 3.0
    for n in range(3, NMAX + 1, 2):
        an, bn = hermite_coefficients(n)
        en = s.hydraulic_damping * sig2 * an + s.friction_force * bn
        jn = scipy.integrate.simpson(h * rho**n, x=t)
        c3 += math.factorial(n) * 3 * sig2 * an * en * jn / sig**3
        if n == 3:
            kurt += 24 * sig**3 * en * jn / sig**4
    return c3, kurt


def residual_noise(res):
    """The RMS values with the Gaussian residual as an independent force (all responses)."""
    a, p, c, cv, bf = linear_parts(res)
    s, car = res.suspension, res.car
    sig2 = float(cv @ p @ cv)
    w, v = np.linalg.eig(a)
    vi = np.linalg.inv(v)
    rr = (cv @ v) * (vi @ p @ cv) / sig2
    nt = 2**14
    dt = 30 / np.min(np.abs(w.real)) / nt
    t = np.arange(nt) * dt
    rho = (np.exp(np.outer(t, w)) @ rr).real
    re = 0.0
    for n in range(3, NMAX + 1, 2):
        an, bn = hermite_coefficients(n)
        re = (
            re
            + math.factorial(n)
            * (s.hydraulic_damping * sig2 * an + s.friction_force * bn) ** 2
            * rho**n
        )
    om = np.fft.rfftfreq(2 * nt, d=dt) * 2 * np.pi
    se = 2 * np.fft.rfft(np.concatenate([re, np.zeros(nt)])).real * dt - re[0] * dt
    hs = np.array([c @ np.linalg.solve(1j * o * np.eye(a.shape[0]) - a, bf) for o in om])
    hs[:, 0] += 1 / car.sprung_mass  # the body's acceleration takes the force directly
    add = np.trapezoid(np.abs(hs) ** 2 * se[:, None], om, axis=0) / np.pi
    base = np.diag(c @ p @ c.T)
    return {n: math.sqrt(base[i] + add[i]) for i, n in enumerate(RESPONSES)}


def velocity_frequency(res):
    a, p, _, cv, _ = linear_parts(res)
    cvd = cv @ a
    return math.sqrt(cv @ p @ cv), math.sqrt(cvd @ p @ cvd)


def variant(susp, road, spring, oracle=None, velocity_only=False):
    """``closure="fitted"`` with some shape factors replaced (a study, not the API).

    ``oracle``: the Monte Carlo moments of the design, put in place of every fitted factor;
    ``velocity_only``: the deflection taken Gaussian (skewness 0, kurtosis 3), as the
    closure first was.
    """
    fitted = closure_module.shape_factors

    def replaced(feats):
        out, outside = fitted(feats)
        if oracle is not None:
            for name, key in closure_module.TARGETS.items():
                out[name] = np.full_like(out[name], oracle[key])
        if velocity_only:
            out["asym_deflection"] = np.zeros_like(out["asym_deflection"])
            out["deflection_kurtosis"] = np.full_like(out["deflection_kurtosis"], 3.0)
        return out, outside

    closure_module.shape_factors = replaced
    try:
        return st.linearize(susp, road, spring=spring, closure="fitted")
    finally:
        closure_module.shape_factors = fitted


VARIANTS = {
    "velocity_taylor": "fitted velocity shape only, Taylor spring (the closure's first version)",
    "shape_taylor": "fitted velocity and deflection shape, Taylor spring",
    "shipped": "**shipped**: fitted velocity and deflection shape, full gas law",
    "oracle": "the shipped structure with the Monte Carlo's own shape factors (its limit)",
}


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rows = designs()
    c3_err = {name: [] for name in ("gaussian", "ucna_tail", "ucna_moments", "volterra")}
    kurt_err = []
    names = ("gaussian", "residual_noise", *VARIANTS)
    rms_err = {name: {n: [] for n in (*RESPONSES, "mean")} for name in names}
    tire_bias = {"with": [], "without": []}
    for r, susp, road in rows:
        res = st.linearize(susp, road)
        mc3 = r["moments"]["velocity_abs_cube"]
        c = 1 / susp.unsprung_mass + 1 / susp.sprung_mass
        lam = res.equivalent_damping
        sv, svd = velocity_frequency(res)
        # UCNA, τ from the white tail of the free acceleration (kt/m1)² W and its variance
        a_m, p_m, _, _, _ = linear_parts(res)
        nf = a_m.shape[0] - 4
        cxi = np.zeros(a_m.shape[0])
        cxi[nf], cxi[nf + 1] = (
            susp.tire_stiffness / susp.unsprung_mass,
            -c * res.equivalent_stiffness,
        )
        sxi2 = float(cxi @ p_m @ cxi)
        tau = 2 * sxi2 * susp.unsprung_mass**2 / (susp.tire_stiffness**2 * road.velocity_intensity)
        c3_tail = ucna_c3(c, susp.hydraulic_damping, susp.friction_force, tau, sxi2 * tau)
        # UCNA, (τ, D) matched to the linear system's σ and σ of dż2/dt
        wv = svd / sv
        tau_m = c * lam / wv**2
        d_m = c * lam * (1 + c * lam * tau_m) * sv**2
        c3_mom = ucna_c3(c, susp.hydraulic_damping, susp.friction_force, tau_m, d_m)
        c3_v, kurt_v = volterra_c3_kurt(res)
        for name, val in (("gaussian", GAUSS_C3), ("ucna_tail", c3_tail), ("ucna_moments", c3_mom),
                          ("volterra", c3_v)):  # fmt: skip
            c3_err[name].append(100 * (val / mc3 - 1))
        kurt_err.append(100 * (kurt_v / r["moments"]["velocity_kurtosis"] - 1))
        rn = residual_noise(res)
        preds = {
            "gaussian": res,
            "velocity_taylor": variant(susp, road, "taylor", velocity_only=True),
            "shape_taylor": variant(susp, road, "taylor"),
            "shipped": st.linearize(susp, road, closure="fitted"),
            "oracle": variant(susp, road, "gaussian", oracle=r["moments"]),
        }
        for name, pred in preds.items():
            for n in RESPONSES:
                rms_err[name][n].append(100 * (pred.rms[n] / r["rms"][n] - 1))
            rms_err[name]["mean"].append(100 * (pred.mean_deflection / r["mean_deflection"] - 1))
        for n in RESPONSES:
            rms_err["residual_noise"][n].append(100 * (rn[n] / r["rms"][n] - 1))
        # the tire without the residual's response: how much of it the closure needs
        shipped, tire = preds["shipped"], "tire_deflection"
        base = shipped.car.rms(shipped.road)[tire]
        tire_bias["with"].append(100 * (shipped.rms[tire] / r["rms"][tire] - 1))
        tire_bias["without"].append(100 * (base / r["rms"][tire] - 1))

    print("# Closures tried for the non-Gaussian linearization\n")
    print(f"Made by `python docs/make_closure_candidates.py` (suspension_tf {st.__version__}) on "
          f"the {len(rows)} designs of the validation grid with the tire on the road "
          "(`docs/validation.md`). The Gaussian closure's only error is the shape of the "
          "deflection velocity's distribution: on a white road the power balance "
          "E[F_d ż2] = kt W/2 is exact, so a closure with the right c3 = E|ż2|³/σ³ has the "
          "right σ. The first table compares the candidates that predict that shape.\n")  # fmt: skip
    print("| candidate | c3 error: min | max | rms |")
    print("|---|---|---|---|")
    labels = {
        "gaussian": "Gaussian (the paper): c3 = sqrt(8/π)",
        "ucna_tail": "unified coloured-noise density, forcing matched to its white tail",
        "ucna_moments": "unified coloured-noise density, forcing matched to σ and σ of dż2/dt",
        "volterra": "first-order Wiener–Hermite (Volterra) correction",
    }
    for name, errs in c3_err.items():
        e = np.array(errs)
        print(f"| {labels[name]} | {e.min():+.1f} % | {e.max():+.1f} % | "
              f"{math.sqrt(np.mean(e**2)):.1f} % |")  # fmt: skip
    k = np.array(kurt_err)
    print(f"\nThe first-order correction overshoots the kurtosis too: its error is {k.min():+.0f} "
          f"to {k.max():+.0f} %. Two closures of the stationary moment equation of ż2⁴ have no "
          "solution at all: with the tire deflection's conditional mean linear in ż2 it demands "
          "E|ż2|⁵ E[ż2²] = E|ż2|³ E[ż2⁴], which the log-convexity of absolute moments forbids "
          "for any non-degenerate distribution; with a Gaussian copula it demands a shape that "
          "only the uniform limit approaches.\n")  # fmt: skip
    print("The second table compares the candidates that predict the responses: worst "
          "|error| in %.\n")  # fmt: skip
    print("| candidate | " + " | ".join(n.replace("_", " ") for n in RESPONSES)
          + " | mean deflection |")  # fmt: skip
    print("|---|" + "---|" * (len(RESPONSES) + 1))
    labels = {
        "gaussian": "Gaussian (the paper)",
        "residual_noise": "Gaussian + its residual as an independent force on every response",
        **VARIANTS,
    }
    for name, errs in rms_err.items():
        mean = f"{max(abs(x) for x in errs['mean']):.1f}" if errs["mean"] else "-"
        print(f"| {labels[name]} | "
              + " | ".join(f"{max(abs(x) for x in errs[n]):.2f}" for n in RESPONSES)
              + f" | {mean} |")  # fmt: skip
    print("\nThe residual as an independent force re-injects power that the real residual, a "
          "function of the velocity itself, does not: it fixes the deflection but overshoots "
          "the acceleration and the tire load. The shipped closure keeps the derived structure "
          "(least-squares coefficients for the actual distribution, the exact identity for the "
          "acceleration) and fits only the shape, on a separate training grid.\n")  # fmt: skip
    w, wo = np.array(tire_bias["with"]), np.array(tire_bias["without"])
    print("The deflection's shape matters through the spring: its skewness lowers the "
          "least-squares stiffness by k2 E[(z-m)³]/σ², and its kurtosis, through the gas law's "
          "cubic and higher terms, moves the mean; the two-term Taylor series carries only the "
          "first, which is why the shipped closure takes the full gas law by default. The "
          f"tire's mean error is {w.mean():+.2f} % (range {w.min():+.2f} to {w.max():+.2f} %) with "
          f"the residual's response and {wo.mean():+.2f} % without it: the residual is needed.\n")  # fmt: skip
    fit = {n: max(abs(x) for x in rms_err["shipped"][n]) for n in (*RESPONSES, "mean")}
    orc = {n: max(abs(x) for x in rms_err["oracle"][n]) for n in (*RESPONSES, "mean")}
    gap = [n for n in RESPONSES if fit[n] > 2.0 >= orc[n]]
    print("The oracle row is the structure's own limit: the Monte Carlo's shape factors put "
          "every RMS within " + f"{max(orc[n] for n in RESPONSES):.2f} % and the mean within "
          f"{orc['mean']:.1f} %. "
          + (("Where the shipped closure misses 2 % (" + ", ".join(n.replace("_", " ")
              for n in gap) + ") and the oracle does not, the fit of the shape factors is "
              "what is missing, not the structure.") if gap else ""))  # fmt: skip


if __name__ == "__main__":
    main()
