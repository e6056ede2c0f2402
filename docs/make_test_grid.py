"""Build docs/test_grid.json: a test grid drawn once, never used to choose anything.

Run:  python docs/make_test_grid.py        (a few minutes on two cores)
      python docs/make_test_grid.py --seed 7001 --out docs/test_grid_7001.json
                                         (a replicate: the same draw from another seed)

The validation grid of docs/validation_grid.json was also the development set on which the
fitted closure's structure was chosen. This grid is drawn once from a fixed seed, far wider
than the paper's truck, and only measured: passenger-car corners (m2 300–600 kg, m1 30–60 kg),
light trucks (m2 800–1500 kg) and heavy trucks (m2 2000–6000 kg); gas volumes from 0.5 to 3
times one that puts the body at 1–1.6 Hz, orifice coefficients from 0.5 to 5 times a base that
gives a damping ratio of about 0.3 (the paper's strut is 2.3 times its base); Coulomb friction
up to 3 % of the static load; a third with an asymmetric orifice (Rr/Rc up to 4), a quarter
with bump stops at 1.5–4 σ of the deflection; ISO 8608 classes B–E at 10–30 m/s; every tire
unilateral (it leaves the road). The nonlinear model with the exact gas law, 64 runs × 120 s
after a 5 s transient, seeds fixed. docs/make_validation.py compares each closure with it.
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import platform
import warnings

import numpy as np

import suspension_tf as st
from suspension_tf.simulation import SimulationError, check_time_step, max_time_step, simulate

RUNS, DURATION, TRANSIENT, SEED, COUNT = 64, 120.0, 5.0, 2026, 48
OUT = pathlib.Path(__file__).with_name("test_grid.json")
KINDS = {"passenger car": (300.0, 600.0, 30.0, 60.0, 1.5e5, 3.0e5),
         "light truck": (800.0, 1500.0, 80.0, 150.0, 4.0e5, 8.0e5),
         "heavy truck": (2000.0, 6000.0, 400.0, 900.0, 7.0e5, 1.5e6)}  # fmt: skip


def draw(rng):
    """One design's inputs (SI units), from the ranges of the module docstring."""
    kind = str(rng.choice(list(KINDS)))
    m2_lo, m2_hi, m1_lo, m1_hi, kt_lo, kt_hi = KINDS[kind]
    m2, m1 = rng.uniform(m2_lo, m2_hi), rng.uniform(m1_lo, m1_hi)
    g = st.STANDARD_GRAVITY
    pressure = rng.uniform(3e6, 8e6)  # static gas pressure, Pa
    area = m2 * g / pressure
    body = 2.0 * math.pi * rng.uniform(1.0, 1.6)  # the gas spring's body frequency, rad/s
    base_volume = 1.4 * m2 * g * area / (m2 * body**2)  # k1 = n W A / V0
    volume = base_volume * rng.uniform(0.5, 3.0)
    omega = math.sqrt(1.4 * g * area / volume)  # the body frequency at that volume, rad/s
    # the orifice's base: Gaussian damping λ ≈ 1.6 R σv = 2 · 0.3 · m2 ω at σv = 0.15 m/s
    # (the paper's R is 2.3 times its base); then 0.5 to 5 times that
    d = {"kind": kind, "sprung_mass": m2, "unsprung_mass": m1,
         "tire_stiffness": rng.uniform(kt_lo, kt_hi), "piston_area": area,
         "gas_volume": volume,
         "hydraulic_damping": 2.5 * m2 * omega * rng.uniform(0.5, 5.0),
         "friction_force": rng.uniform(0.0, 0.03) * m2 * g,
         "road_class": str(rng.choice(["B", "C", "D", "E"], p=[0.15, 0.35, 0.3, 0.2])),
         "speed": rng.uniform(10.0, 30.0)}  # fmt: skip
    return real_strut(rng, d)


def real_strut(rng, d):
    """``d`` (a strut's inputs) made a real strut: a third of the draws an asymmetric orifice
    (Rr/Rc 1–4, the mean coefficient kept), a quarter bump stops at 1.5–4 σ of the deflection."""
    extra = rng.uniform()
    if extra < 1.0 / 3.0:
        ratio = rng.uniform(1.0, 4.0)
        rc = 2.0 * d["hydraulic_damping"] / (1.0 + ratio)
        d.update(compression_damping=rc, rebound_damping=ratio * rc)
    elif extra < 1.0 / 3.0 + 0.25:
        d["clearance_sigmas"] = rng.uniform(1.5, 4.0)
    return d


def suspension_of(d, sigma=None):
    """The design's suspension (unilateral tire); stops need the stop-free deflection std."""
    keys = ("sprung_mass", "unsprung_mass", "tire_stiffness", "piston_area", "gas_volume",
            "hydraulic_damping", "friction_force", "compression_damping", "rebound_damping")  # fmt: skip
    fields = {k: d[k] for k in keys if k in d}
    if "clearance_sigmas" in d:
        free = st.HydropneumaticSuspension(**fields, tire_contact="unilateral")
        sz = st.linearize(free, road_of(d)).deflection_std if sigma is None else sigma
        fields.update(bump_stop_compression=d["clearance_sigmas"] * sz,
                      bump_stop_extension=d["clearance_sigmas"] * sz,
                      bump_stop_stiffness=10.0 * free.linear_stiffness)  # fmt: skip
    return st.HydropneumaticSuspension(**fields, tire_contact="unilateral")


def road_of(d):
    return st.ISO8608Road(d["road_class"], speed=d["speed"])


def record(d, s, road, seed, runs, duration, transient):
    """The design's stored record: its inputs, the time step and the Monte Carlo statistics."""
    dt = min(1e-3, 0.5 * max_time_step(s, road))
    mc = simulate(s, road, duration=duration, transient=transient, runs=runs, dt=dt, seed=seed)
    return {**d, "dt": dt, "rms": mc.rms, "rms_stderr": mc.rms_stderr,
            "mean_deflection": mc.mean_deflection,
            "mean_deflection_stderr": mc.mean_stderr["suspension_deflection"],
            "lift_off_fraction": mc.events["lift_off_fraction"]}  # fmt: skip


def main(seed=SEED, path=OUT):
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rng = np.random.default_rng(seed)
    out = {"made_by": "python docs/make_test_grid.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "seed": seed, "designs": []}  # fmt: skip
    while len(out["designs"]) < COUNT:
        d = draw(rng)
        i = len(out["designs"])
        try:
            rec = record(d, suspension_of(d), road_of(d), seed + i, RUNS, DURATION, TRANSIENT)
        except (st.LinearizationError, SimulationError, st.ParameterError) as exc:
            out.setdefault("refused", []).append({**d, "why": f"{type(exc).__name__}: {exc}"})
            continue
        out["designs"].append(rec)
        print(
            f"{i:2d} {d['kind']:13s} class {d['road_class']} {d['speed']:4.1f} m/s, "
            f"off the road {100 * rec['lift_off_fraction']:.2f} %",
            flush=True,
        )
    # the integrator: dt against dt/2 on the three designs with the largest dt / limit
    checks = []
    for d in sorted(out["designs"], key=lambda d: -d["dt"] / max_time_step(suspension_of(d),
                                                                         road_of(d)))[:3]:  # fmt: skip
        chk = check_time_step(suspension_of(d), road_of(d), dt=d["dt"], duration=60.0, runs=16,
                              seed=1)  # fmt: skip
        checks.append({"design": out["designs"].index(d) + 1,
                       "relative_difference": chk.relative_difference})  # fmt: skip
    out["dt_checks"] = checks
    if seed != SEED:
        out["made_by"] = f"python docs/make_test_grid.py --seed {seed} --out {path}"
    pathlib.Path(path).write_text(json.dumps(out, indent=1, default=float) + "\n", encoding="utf-8")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=SEED, help=f"the draw's seed (default {SEED})")
    parser.add_argument("--out", default=str(OUT), help="the JSON file written")
    args = parser.parse_args()
    main(args.seed, args.out)
