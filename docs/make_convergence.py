"""Regenerate docs/convergence.md: how the fixed point fares on random road vehicles.

Run:  python docs/make_convergence.py > docs/convergence.md
Draws 3000 designs (seed 2026) log-uniformly over the ranges below, on ISO 8608 classes A-E
at 3-35 m/s, both road models and both springs, through linearize_batch (whose rows are the
scalar linearize bit for bit), and counts iterations and the errors raised.
"""

from __future__ import annotations

import collections
import warnings

import numpy as np

import suspension_tf as st

N, SEED = 3000, 2026


def designs(rng, n):
    m2 = 10 ** rng.uniform(np.log10(200.0), np.log10(8000.0), n)
    m1 = m2 / rng.uniform(2.0, 15.0, n)
    return {
        "sprung_mass": m2,
        "unsprung_mass": m1,
        "tire_stiffness": m1 * rng.uniform(30.0, 120.0, n) ** 2,
        "piston_area": 10 ** rng.uniform(np.log10(2e-3), np.log10(3e-2), n),
        "gas_volume": 10 ** rng.uniform(np.log10(5e-4), -2.0, n),
        "polytropic_index": rng.uniform(1.05, 1.67, n),
        "hydraulic_damping": 10 ** rng.uniform(3.0, 6.0, n),
        "friction_force": rng.uniform(0.0, 0.05, n) * m2 * st.STANDARD_GRAVITY,
        "road_class": rng.choice(list("ABCDE"), n),
        "speed": rng.uniform(3.0, 35.0, n),
    }


def _share(percent):
    return f"{percent:.0f} %" if percent >= 1.0 else "< 1 %"


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rng = np.random.default_rng(SEED)
    params = designs(rng, N)
    print("# Convergence of the statistical-linearization fixed point\n")
    print(f"Made by `python docs/make_convergence.py` (suspension_tf {st.__version__}): {N} "
          f"random road vehicles (seed {SEED}): m2 200-8000 kg, m1 = m2/(2-15), tire frequency "
          "30-120 rad/s, A 2e-3-3e-2 m², V0 5e-4-1e-2 m³, n 1.05-1.67, R 1e3-1e6 N·s²/m², "
          "Ff up to 5 % of m2 g, ISO 8608 classes A-E at 3-35 m/s (log-uniform where the range "
          "spans decades). Newton's method on (log λ, log k), tolerance 1e-10.\n")  # fmt: skip
    print(
        "| road model | spring | solved | iterations: most (share of designs) | failed, by error |"
    )
    print("|---|---|---|---|---|")
    seen = collections.Counter()
    for model in ("filtered", "white"):
        for spring in ("taylor", "gaussian"):
            res = st.linearize_batch(params, model=model, spring=spring)
            ok = res["converged"]
            its = collections.Counter(res["iterations"][ok].tolist())
            errors = collections.Counter(e.split(":")[0] for e in res["error"][~ok])
            seen.update(errors)
            # shares, not counts: a design whose residual lands next to the tolerance takes one
            # iteration more or less with another CPU's or BLAS's last bits (whole percent: a
            # few of 3000 designs moved the share from 2.7 to 2.8 % between two machines)
            dist = ", ".join(f"{k}: {_share(100 * v / N)}" for k, v in sorted(its.items()))
            fails = ", ".join(f"{k} {v}" for k, v in errors.most_common()) or "none"
            worst = float(np.nanmax(res["residual"]))
            print(
                f"| {model} | {spring} | {ok.sum()} of {N} | {max(its)} ({dist}); worst "
                f"residual {worst:.1e} | {int((~ok).sum())}: {fails} |"
            )
    kinds = ", ".join(f"{k} ({v})" for k, v in seen.most_common())
    print(
        f"\nThe failures are {kinds or 'none'}. "
        + (
            "No design failed to converge (no ConvergenceError)."
            if "ConvergenceError" not in seen
            else f"{seen['ConvergenceError']} did not converge."
        )
        + " Each failure is a row with its exception and message, as `linearize` raises it."
    )


if __name__ == "__main__":
    main()
