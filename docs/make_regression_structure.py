"""Regenerate docs/regression-structure.md: which equivalent force reproduces the covariance?

Run by hand (Monte Carlo, about a minute):
    python docs/make_regression_structure.py > docs/regression-structure.md
For each design, four 600 s runs (seeds 0-3, after 5 s of transient, dt = 1 ms) give the
state x = (zr, zu, zs, żu, żs) (żs by central differences of zs) and the strut force
F = m2 z̈s. From them: the regression of F on every state, C = P⁻¹ E[x̃ F̃], and on q = (z2, ż2)
alone, C_q = Hᵀ (H P Hᵀ)⁻¹ H E[x̃ F̃]. Each gives an equivalent linear car ẋ = (A0 + b Cᵀ) x + g ξ
(the road filter of the ISO 8608 road) whose Lyapunov covariance is compared with the Monte
Carlo's own; the body acceleration adds the residual force's variance Var(F) − Cᵀ P C. With the
regression on every state the linear car reproduces P exactly up to the simulation's own
discretization (its rows measure that floor); the q-only rows measure what restricting the
structure to k z2 + λ ż2 costs, with the force's true moments.
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg

import suspension_tf as st
from suspension_tf.simulation.monte_carlo import time_history

CASES = [
    ("paper truck, class C at 20 m/s", st.HydropneumaticSuspension.paper(),
     st.ISO8608Road("C", speed=20.0)),
    ("paper truck, Ff = 500 N, class D at 20 m/s",
     st.HydropneumaticSuspension.paper(friction_force=500.0), st.ISO8608Road("D", speed=20.0)),
    ("light car (400/40 kg), class C at 25 m/s",
     st.HydropneumaticSuspension.paper(sprung_mass=400.0, unsprung_mass=40.0, tire_stiffness=1.8e5,
                                       piston_area=2.0e-3, gas_volume=3e-4,
                                       hydraulic_damping=1.5e4, friction_force=40.0),
     st.ISO8608Road("C", speed=25.0)),
    ("paper truck, V0 = 6 L, class D at 15 m/s", st.HydropneumaticSuspension.paper(gas_volume=0.006),
     st.ISO8608Road("D", speed=15.0)),
]  # fmt: skip
TIRE = np.array([1.0, -1.0, 0.0, 0.0, 0.0])  # zr − zu
H = np.array([[0.0, 1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, -1.0]])  # q = (z2, ż2)


def samples(s, road, duration=600.0, runs=4):
    xs, fs = [], []
    for seed in range(runs):
        h = time_history(s, road, duration=duration, transient=5.0, seed=seed)
        dt = h.time[1] - h.time[0]
        zs = h.sprung_displacement
        vs = np.gradient(zs, dt)
        x = np.column_stack([h.road_displacement, h.unsprung_displacement, zs,
                             vs + h.suspension_velocity, vs])  # fmt: skip
        xs.append(x[2:-2])
        fs.append(s.sprung_mass * h.body_acceleration[2:-2])
    return np.vstack(xs), np.concatenate(fs)


def responses(s, road, c, p, force_var):
    m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
    a0 = np.zeros((5, 5))
    a0[0, 0] = -road.cutoff_angular_frequency
    a0[1, 3] = a0[2, 4] = 1.0
    a0[3, 0], a0[3, 1] = kt / m1, -kt / m1
    b = np.array([0.0, 0.0, 0.0, -1.0 / m1, 1.0 / m2])
    g = np.array([np.sqrt(road.velocity_intensity), 0.0, 0.0, 0.0, 0.0])
    pl = scipy.linalg.solve_continuous_lyapunov(a0 + np.outer(b, c), -np.outer(g, g))
    acc = (c @ pl @ c + force_var - c @ p @ c) / m2**2
    return np.sqrt([H[0] @ pl @ H[0], H[1] @ pl @ H[1], TIRE @ pl @ TIRE, acc])


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    print("# Which equivalent force reproduces the covariance\n")
    print(f"Made by `python docs/make_regression_structure.py` (suspension_tf {st.__version__}; "
          "Monte Carlo, run by hand). Errors of the equivalent linear car's RMS against the Monte "
          "Carlo's own, for the regression of the strut force on every state and on "
          "(z2, ż2) alone, both with the Monte Carlo's moments; and Gaussian statistical "
          "linearization (gas law) for scale.\n")  # fmt: skip
    print("| design | force regressed on | suspension deflection | suspension velocity "
          "| tire deflection | body acceleration |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    shapes = []
    for name, s, road in CASES:
        x, f = samples(s, road)
        q = x @ H.T
        u = (q - q.mean(0)) / q.std(0)
        shapes.append((name, *np.mean(u**3, axis=0), *np.mean(u**4, axis=0)))
        xc, fc = x - x.mean(0), f - f.mean()
        p = xc.T @ xc / len(f)
        cross = xc.T @ fc / len(f)
        mc = np.sqrt(
            [H[0] @ p @ H[0], H[1] @ p @ H[1], TIRE @ p @ TIRE, np.var(f) / s.sprung_mass**2]
        )
        c_all = np.linalg.solve(p, cross)
        c_q = H.T @ np.linalg.solve(H @ p @ H.T, H @ cross)
        lin = st.linearize(s, road, spring="gaussian").rms
        gauss = np.array([lin["suspension_deflection"], lin["suspension_velocity"],
                          lin["tire_deflection"], lin["body_acceleration"]])  # fmt: skip
        rows = (("every state", responses(s, road, c_all, p, np.var(f))),
                ("(z2, ż2) only", responses(s, road, c_q, p, np.var(f))),
                ("Gaussian linearization", gauss))  # fmt: skip
        for j, (label, vals) in enumerate(rows):
            cells = " | ".join(f"{100.0 * (v / m - 1.0):+.2f} %" for v, m in zip(vals, mc))
            print(f"| {name if j == 0 else ''} | {label} | {cells} |")
    print("\nThe shape of the strut's deflection and velocity in the same runs (a Gaussian: "
          "skewness 0, kurtosis 3):\n")  # fmt: skip
    print("| design | z2 skewness | ż2 skewness | z2 kurtosis | ż2 kurtosis |")
    print("|---|---|---|---|---|")
    for name, sz, sv, kz, kv in shapes:
        print(f"| {name} | {sz:+.2f} | {sv:+.2f} | {kz:.2f} | {kv:.2f} |")


if __name__ == "__main__":
    main()
