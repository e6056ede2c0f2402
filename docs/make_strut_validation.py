"""Build docs/strut_validation.json: Monte Carlo of real struts, the reference for the real-strut validation.

Run:  python docs/make_strut_validation.py        (about two minutes on two cores)

The paper's vehicle on ISO 8608 classes C and D at 20 m/s, with
* an asymmetric orifice, Rr/Rc = 1, 2, 3, 4 at the same mean coefficient (Rc + Rr)/2 = R;
* linear bump stops of stiffness kb = 10 k1 at clearances 1.5, 2, 3 and 4 σz in both
  directions, σz the deflection std of the Gaussian linearization without stops.
The nonlinear model with the exact gas law, 256 runs × 300 s after a 5 s transient
(dt = 1 ms), seeds fixed; the time-step error is checked by halving dt on the design with the
stiffest stops. docs/make_validation.py turns the numbers into the tables of validation.md.
"""

from __future__ import annotations

import json
import pathlib
import platform
import warnings

import suspension_tf as st
from suspension_tf.simulation import check_time_step, simulate

RUNS, DURATION, TRANSIENT, SEED = 256, 300.0, 5.0, 9
OUT = pathlib.Path(__file__).with_name("strut_validation.json")
RATIOS = (1.0, 2.0, 3.0, 4.0)
CLEARANCES = (1.5, 2.0, 3.0, 4.0)


def designs():
    paper = st.HydropneumaticSuspension.paper()
    r = paper.hydraulic_damping
    kb = 10.0 * paper.linear_stiffness
    out = []
    for road_class in ("C", "D"):
        road = st.ISO8608Road(road_class, speed=20.0)
        for ratio in RATIOS:
            rc = 2.0 * r / (1.0 + ratio)
            out.append({"kind": "asymmetric", "road_class": road_class, "ratio": ratio,
                        "compression_damping": rc, "rebound_damping": ratio * rc})  # fmt: skip
        sz = st.linearize(paper, road).deflection_std
        for c in CLEARANCES:
            out.append({"kind": "stops", "road_class": road_class, "clearance_sigmas": c,
                        "bump_stop_compression": c * sz, "bump_stop_extension": c * sz,
                        "bump_stop_stiffness": kb})  # fmt: skip
    return out


def suspension_of(d):
    keys = ("compression_damping", "rebound_damping", "bump_stop_compression",
            "bump_stop_extension", "bump_stop_stiffness")  # fmt: skip
    return st.HydropneumaticSuspension.paper(**{k: d[k] for k in keys if k in d})


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    out = {"made_by": "python docs/make_strut_validation.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "dt": 1e-3, "designs": []}  # fmt: skip
    for i, d in enumerate(designs()):
        s, road = suspension_of(d), st.ISO8608Road(d["road_class"], speed=20.0)
        mc = simulate(s, road, duration=DURATION, transient=TRANSIENT, runs=RUNS,
                      seed=SEED * 100 + i)  # fmt: skip
        out["designs"].append({**d, "rms": mc.rms, "rms_stderr": mc.rms_stderr,
                               "mean_deflection": mc.mean_deflection,
                               "mean_deflection_stderr": mc.mean_stderr["suspension_deflection"],
                               "events": mc.events, "events_stderr": mc.events_stderr})  # fmt: skip
        print(
            i,
            d["kind"],
            d.get("ratio", d.get("clearance_sigmas")),
            d["road_class"],
            {k: round(v, 5) for k, v in mc.events.items()},
        )
    stiff = next(d for d in designs() if d["kind"] == "stops")
    s = suspension_of(stiff)
    chk = check_time_step(s, st.ISO8608Road(stiff["road_class"], speed=20.0), dt=1e-3,
                          duration=60.0, runs=16, seed=1)  # fmt: skip
    out["dt_check"] = {
        "design": stiff,
        "relative_difference": chk.relative_difference,
        "stderr": chk.stderr,
    }
    OUT.write_text(json.dumps(out, indent=1, default=float) + "\n", encoding="utf-8")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
