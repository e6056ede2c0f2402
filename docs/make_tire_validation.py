"""Build docs/tire_validation.json: Monte Carlo of the paper's car with a tire that only pushes.

Run:  python docs/make_tire_validation.py        (about a minute on two cores)

The paper's quarter car on ISO 8608 classes D and E at 10, 20 and 30 m/s, with the paper's
bilateral tire and with a unilateral one (its force never below zero), 128 runs × 120 s of the
nonlinear model (exact gas law, dt = 1 ms) after a 5 s transient, the same seeds for both tires.
docs/make_validation.py compares them with the Gaussian linearization of each tire.
"""

from __future__ import annotations

import json
import pathlib
import platform
import warnings

import suspension_tf as st
from suspension_tf.simulation import simulate

RUNS, DURATION, TRANSIENT, SEED = 128, 120.0, 5.0, 31
OUT = pathlib.Path(__file__).with_name("tire_validation.json")
ROADS = (("D", 10.0), ("D", 20.0), ("D", 30.0), ("E", 10.0), ("E", 20.0), ("E", 30.0))
CONTACTS = ("bilateral", "unilateral")


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    out = {"made_by": "python docs/make_tire_validation.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "dt": 1e-3, "designs": []}  # fmt: skip
    for i, (cls, speed) in enumerate(ROADS):
        road = st.ISO8608Road(cls, speed=speed)
        for contact in CONTACTS:
            car = st.HydropneumaticSuspension.paper(tire_contact=contact)
            mc = simulate(car, road, duration=DURATION, transient=TRANSIENT, runs=RUNS,
                          seed=SEED + i)  # fmt: skip
            out["designs"].append({"road_class": cls, "speed": speed, "tire_contact": contact,
                                   "rms": mc.rms, "rms_stderr": mc.rms_stderr,
                                   "mean": mc.mean, "mean_stderr": mc.mean_stderr,
                                   "lift_off_fraction": mc.events["lift_off_fraction"],
                                   "lift_off_fraction_stderr":
                                       mc.events_stderr["lift_off_fraction"]})  # fmt: skip
            print(f"class {cls} at {speed:g} m/s, {contact}: {mc.elapsed:.1f} s", flush=True)
    OUT.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
