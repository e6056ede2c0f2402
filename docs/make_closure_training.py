"""Build docs/closure_training.json: the Monte Carlo data the non-Gaussian closure is fitted to.

Run:  python docs/make_closure_training.py        (about 20 minutes on two cores)

96 designs from a scrambled Latin hypercube (seed 7, not the validation grid's) over ranges a
little wider than the validation grid's: ISO 8608 roughness from the upper edge of class A to
the middle of class E (log-uniform), speed 8-35 m/s, orifice R 0.4-2.5 times the paper's,
Coulomb friction 0-1500 N, gas volume 0.5-1.7 times, sprung and unsprung mass each ±35 %. For each:
the nonlinear model (exact gas law), 1024 runs x 200 s (the asymmetries are small: they need them), and the shape statistics of the
deflection velocity and of the damper force (MonteCarloResult.moments). The fit itself is
docs/make_closure_fit.py; docs/validation.md tests the fitted closure on the other grid.
"""

from __future__ import annotations

import json
import pathlib
import platform
import warnings

from scipy.stats import qmc

import suspension_tf as st
from suspension_tf.simulation import max_time_step, simulate

RUNS, DURATION, TRANSIENT, SEED = 1024, 200.0, 5.0, 7
OUT = pathlib.Path(__file__).with_name("closure_training.json")


def designs():
    paper = st.HydropneumaticSuspension.paper()
    rows = []
    for u in qmc.LatinHypercube(d=7, seed=SEED).random(96):
        rows.append(dict(
            roughness=32e-6 * 128.0 ** u[0],  # A's upper edge to E's mean, log-uniform
            speed=8.0 + 27.0 * u[1],
            hydraulic_damping=paper.hydraulic_damping * 0.4 * (2.5 / 0.4) ** u[2],
            friction_force=1500.0 * u[3],
            gas_volume=paper.gas_volume * (0.5 + 1.2 * u[4]),
            sprung_mass=paper.sprung_mass * (0.65 + 0.7 * u[5]),
            unsprung_mass=paper.unsprung_mass * (0.65 + 0.7 * u[6]),
        ))  # fmt: skip
    return rows


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    out = {"made_by": "python docs/make_closure_training.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "seed": SEED, "designs": []}  # fmt: skip
    for i, d in enumerate(designs()):
        susp = st.HydropneumaticSuspension.paper(
            **{k: v for k, v in d.items() if k not in ("roughness", "speed")}
        )
        road = st.ISO8608Road(roughness=d["roughness"], speed=d["speed"])
        dt = min(1e-3, 0.5 * max_time_step(susp, road))
        try:
            mc = simulate(susp, road, duration=DURATION, transient=TRANSIENT, runs=RUNS,
                          seed=SEED * 1000 + i, dt=dt)  # fmt: skip
        except st.GasVolumeExhaustedError:
            out["designs"].append({"inputs": d, "status": "gas volume exhausted"})
            continue
        out["designs"].append({
            "inputs": d, "status": "ok", "dt": dt, "rms": mc.rms,
            "mean_deflection": mc.mean_deflection,
            "moments": {k: float(v) for k, v in mc.moments.items()},
            "lift_off_fraction": mc.events["lift_off_probability"],
        })  # fmt: skip
        print(i, {k: round(float(v), 4) for k, v in mc.moments.items() if "velocity" in k})
    OUT.write_text(json.dumps(out, indent=1, default=float) + "\n", encoding="utf-8")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
