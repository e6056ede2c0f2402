"""Build docs/liftoff_grid.json: a development grid of designs whose wheel leaves the road.

Run:  python docs/make_liftoff_grid.py        (a few minutes on two cores)

The test grid (docs/test_grid.json) is never used to choose anything; the development grid
(docs/validation_grid.json) has the paper's bilateral tire only, and the paper's truck with the
unilateral tire (docs/tire_validation.json) is one vehicle. This grid is for developing the
closures where the tire leaves the road: designs drawn like the test grid's
(``make_test_grid.draw``: passenger cars, light and heavy trucks, real struts), from another
seed, on classes D and E only, and kept only where the paper's Gaussian linearization with
the unilateral tire puts the wheel off the road more than 0.1 % of the time. The nonlinear
model with the exact gas law, 128 runs × 240 s after a 5 s transient, seeds fixed.
"""

from __future__ import annotations

import json
import pathlib
import platform
import warnings

import numpy as np
from make_test_grid import draw, record, road_of, suspension_of

import suspension_tf as st
from suspension_tf.simulation import SimulationError

RUNS, DURATION, TRANSIENT, SEED, COUNT = 128, 240.0, 5.0, 4242, 32
LIFT_OFF = 1e-3
OUT = pathlib.Path(__file__).with_name("liftoff_grid.json")


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rng = np.random.default_rng(SEED)
    out = {"made_by": "python docs/make_liftoff_grid.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "seed": SEED, "designs": []}  # fmt: skip
    while len(out["designs"]) < COUNT:
        d = draw(rng)
        d["road_class"] = str(rng.choice(["D", "E"]))
        i = len(out["designs"])
        try:
            s, road = suspension_of(d), road_of(d)
            lin = st.linearize(s, road)
            if (lin.lift_off_fraction or 0.0) < LIFT_OFF:
                continue
            rec = record(d, s, road, SEED + i, RUNS, DURATION, TRANSIENT)
        except (st.LinearizationError, SimulationError, st.ParameterError) as exc:
            out.setdefault("refused", []).append({**d, "why": f"{type(exc).__name__}: {exc}"})
            continue
        out["designs"].append(rec)
        print(f"{i:2d} {d['kind']:13s} class {d['road_class']} {d['speed']:4.1f} m/s, off the "
              f"road {100 * rec['lift_off_fraction']:.2f} %", flush=True)  # fmt: skip
    OUT.write_text(json.dumps(out, indent=1, default=float) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
