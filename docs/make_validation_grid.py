"""Build docs/validation_grid.json: Monte Carlo reference values on a grid of designs.

Run:  python docs/make_validation_grid.py        (about 3 minutes on two cores)

32 designs from a scrambled Latin hypercube (seed 2026) over the ranges of the closure's
accuracy goal: ISO 8608 classes B to E, speed 10-30 m/s, orifice R from half to twice the paper's, Coulomb friction
0-1000 N, gas volume 0.6-1.5 times the paper's, sprung and unsprung mass each ±30 %; and the
paper's own vehicle first. For each: the nonlinear model with the exact gas law, 128 runs x
300 s after a 5 s transient (512 runs where a standard error would exceed 0.19 %: every RMS
standard error at most 0.2 %), the integrator error
(the same road paths at dt and dt/2), the shape of the distributions, and the fraction of time
with the tire off the road. The linearizations are not stored: docs/make_validation.py
computes them from these inputs and compares.
"""

from __future__ import annotations

import json
import pathlib
import platform
import time
import warnings

from scipy.stats import qmc

import suspension_tf as st
from suspension_tf.simulation import check_time_step, max_time_step, simulate

RUNS, DURATION, TRANSIENT, SEED = 128, 300.0, 5.0, 2026
OUT = pathlib.Path(__file__).with_name("validation_grid.json")


def designs():
    paper = st.HydropneumaticSuspension.paper()
    sample = qmc.LatinHypercube(d=7, seed=SEED).random(32)
    rows = [dict(road_class="C", speed=20.0, hydraulic_damping=paper.hydraulic_damping,
                 friction_force=0.0, gas_volume=paper.gas_volume,
                 sprung_mass=paper.sprung_mass, unsprung_mass=paper.unsprung_mass)]  # fmt: skip
    for u in sample:
        rows.append(dict(
            road_class="BCDE"[min(int(u[0] * 4), 3)],
            speed=10.0 + 20.0 * u[1],
            hydraulic_damping=paper.hydraulic_damping * 2.0 ** (2 * u[2] - 1),
            friction_force=1000.0 * u[3],
            gas_volume=paper.gas_volume * (0.6 + 0.9 * u[4]),
            sprung_mass=paper.sprung_mass * (0.7 + 0.6 * u[5]),
            unsprung_mass=paper.unsprung_mass * (0.7 + 0.6 * u[6]),
        ))  # fmt: skip
    return rows


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    out = {
        "made_by": "python docs/make_validation_grid.py",
        "suspension_tf": st.__version__,
        "python": platform.python_version(),
        "runs": RUNS,
        "duration": DURATION,
        "transient": TRANSIENT,
        "seed": SEED,
        "designs": [],
    }
    t0 = time.perf_counter()
    for i, d in enumerate(designs()):
        susp = st.HydropneumaticSuspension.paper(
            **{k: v for k, v in d.items() if k not in ("road_class", "speed")}
        )
        road = st.ISO8608Road(d["road_class"], speed=d["speed"])
        dt = min(1e-3, 0.5 * max_time_step(susp, road))
        row = {"inputs": d, "dt": dt}
        try:
            mc = simulate(susp, road, duration=DURATION, transient=TRANSIENT, runs=RUNS,
                          seed=SEED + i, dt=dt)  # fmt: skip
        except st.GasVolumeExhaustedError as exc:
            row["status"] = f"gas volume exhausted: {exc}"
            out["designs"].append(row)
            continue
        worst = max(mc.rms_stderr[k] / mc.rms[k] for k in mc.rms)
        if worst > 0.0019:  # four times the runs halve the standard errors
            mc = simulate(susp, road, duration=DURATION, transient=TRANSIENT, runs=4 * RUNS,
                          seed=SEED + i, dt=dt)  # fmt: skip
        check = check_time_step(susp, road, dt=dt, duration=60.0, runs=8, seed=SEED + i)
        row.update(
            status="ok",
            runs=mc.runs,
            rms=mc.rms,
            rms_stderr=mc.rms_stderr,
            mean_deflection=mc.mean_deflection,
            mean_deflection_stderr=mc.mean_stderr["suspension_deflection"],
            moments={k: float(v) for k, v in mc.moments.items()},
            lift_off_fraction=mc.events["lift_off_probability"],
            dt_check={k: float(v) for k, v in check.relative_difference.items()},
            dt_check_stderr={k: float(v) for k, v in check.stderr.items()},
        )
        out["designs"].append(row)
        worst_se = max(mc.rms_stderr[k] / mc.rms[k] for k in mc.rms)
        print(f"{i:2d} {d['road_class']} v={d['speed']:5.1f} R={d['hydraulic_damping']:8.0f} "
              f"Ff={d['friction_force']:6.1f} V0={d['gas_volume']:.5f}: worst SE "
              f"{100 * worst_se:.3f} %, dt check "
              f"{100 * max(abs(v) for v in check.relative_difference.values()):.3f} %, "
              f"kurtosis {mc.moments['velocity_kurtosis']:.3f}, "
              f"{time.perf_counter() - t0:.0f} s")  # fmt: skip
    OUT.write_text(json.dumps(out, indent=1, default=float) + "\n", encoding="utf-8")
    print(f"wrote {OUT} ({len(out['designs'])} designs)")


if __name__ == "__main__":
    main()
