"""Build docs/vehicle_test_grid.json: whole vehicles drawn once, never used to choose anything.

Run:  python docs/make_vehicle_test_grid.py        (a few minutes on two cores)
      python docs/make_vehicle_test_grid.py --unilateral --seed 2028 \
          --out docs/vehicle_test_grid_unilateral.json   (the same draw, tires that only push)

The corner closure (``linearize(vehicle, closure="non-gaussian")``, docs/vehicle-closure.md)
was developed on the twelve vehicles of docs/vehicle_validation.json. These vehicles are drawn
after it was written, from a fixed seed, and only measured: passenger cars (half and full cars,
900–1800 kg), light trucks (half cars, 2–4 t) and heavy trucks (full cars, 8–16 t, and
three-axle trucks on one track, 15–25 t), their pitch inertia M r² at a dynamic index
Iy/(M a b) of 0.7–1.3; each axle's strut drawn for its static load as the quarter-car test grid
draws one (docs/make_test_grid.py: a static gas pressure of 3–8 MPa, a gas volume 0.5–3 times
one that puts the corner at 1–1.6 Hz, an orifice 0.5–5 times a base of damping ratio 0.3,
friction up to 3 % of the load, a third with an asymmetric orifice up to Rr/Rc = 4, a quarter
with bump stops at 1.5–4 σ of the deflection); bilateral tires (with --unilateral, tires that
only push: the wheels leave the road); ISO 8608 classes B–E at
10–30 m/s, the two tracks of a full car identical, uncorrelated or Löhe–Zehelein. The nonlinear
vehicle with the exact gas law, 128 runs × 120 s after a 5 s transient, dt = 1 ms (or half the step the simulator allows, the
smaller), seeds fixed.
A draw that the Gaussian linearization cannot take (its gas volume exhausted) is drawn again.
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import platform
import sys
import warnings

import numpy as np

import suspension_tf as st
from suspension_tf.simulation.vehicle import simulate_vehicle, vehicle_time_step_limit

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from make_test_grid import real_strut

RUNS, DURATION, TRANSIENT, DT, SEED, COUNT = 128, 120.0, 5.0, 1e-3, 2027, 32
OUT = pathlib.Path(__file__).with_name("vehicle_test_grid.json")
# (body mass kg, wheelbase m, unsprung mass per wheel kg, tire stiffness per wheel N/m,
#  track width m or None, axles)
KINDS = {
    "passenger car, full car": ((900.0, 1800.0), (2.4, 3.0), (30.0, 60.0), (1.5e5, 3.0e5),
                                (1.4, 1.6), 2),
    "passenger car, half car": ((900.0, 1800.0), (2.4, 3.0), (60.0, 120.0), (3.0e5, 6.0e5),
                                None, 2),
    "light truck, half car": ((2000.0, 4000.0), (2.8, 3.8), (150.0, 300.0), (8.0e5, 1.6e6),
                              None, 2),
    "heavy truck, full car": ((8000.0, 16000.0), (3.5, 5.0), (400.0, 900.0), (7.0e5, 1.5e6),
                              (1.9, 2.1), 2),
    "three-axle truck, one track": ((15000.0, 25000.0), (4.0, 5.5), (800.0, 1800.0),
                                    (1.4e6, 3.0e6), None, 3),
}  # fmt: skip


def _strut(rng, load):
    """A strut for a static load (N), drawn as docs/make_test_grid.py draws one."""
    g = st.STANDARD_GRAVITY
    m2 = load / g
    area = load / rng.uniform(3e6, 8e6)
    body = 2.0 * math.pi * rng.uniform(1.0, 1.6)
    volume = 1.4 * load * area / (m2 * body**2) * rng.uniform(0.5, 3.0)
    omega = math.sqrt(1.4 * g * area / volume)
    d = {"piston_area": area, "gas_volume": volume,
         "hydraulic_damping": 2.5 * m2 * omega * rng.uniform(0.5, 5.0),
         "friction_force": rng.uniform(0.0, 0.03) * load}  # fmt: skip
    return real_strut(rng, d)


def draw(rng, tire_contact="bilateral"):
    """One vehicle's inputs (SI units), from the ranges of the module docstring."""
    kind = str(rng.choice(list(KINDS)))
    (m_lo, m_hi), (l_lo, l_hi), (mu_lo, mu_hi), (kt_lo, kt_hi), width, n_axles = KINDS[kind]
    mass, base = rng.uniform(m_lo, m_hi), rng.uniform(l_lo, l_hi)
    front = rng.uniform(0.4, 0.55) * base  # the CG's distance behind the front axle
    if n_axles == 2:
        positions = [front, front - base]
    else:  # a steer axle and a tandem 1.3 m apart at the rear
        positions = [front, front - base + 0.65, front - base - 0.65]
    index = rng.uniform(0.7, 1.3)
    a, b = positions[0], -positions[-1]
    pitch = index * mass * a * b
    track = None if width is None else rng.uniform(*width)
    per_axle = 1 if track is None else 2
    loads = None
    if n_axles == 3:  # the tandem's split drawn; the steer axle's share balances the moment
        split = rng.uniform(0.45, 0.55)
        xt = split * positions[1] + (1.0 - split) * positions[2]
        share = -xt / (positions[0] - xt)
        loads = [share, (1.0 - share) * split, (1.0 - share) * (1.0 - split)]
    axles = [{"position": x, "unsprung_mass": rng.uniform(mu_lo, mu_hi),
              "tire_stiffness": rng.uniform(kt_lo, kt_hi), "strut": None}
             for x in positions]  # fmt: skip
    d = {"kind": kind, "body_mass": mass, "pitch_inertia": pitch, "dynamic_index": index,
         "tire_contact": tire_contact,
         "track_width": track, "axles": axles, "axle_load_shares": loads,
         "roll_inertia": None if track is None else mass * (rng.uniform(0.3, 0.45) * track) ** 2,
         "road_class": str(rng.choice(["B", "C", "D", "E"], p=[0.15, 0.35, 0.3, 0.2])),
         "speed": rng.uniform(10.0, 30.0),
         "coherence": None if track is None else str(rng.choice(
             ["identical", "uncorrelated", "loehe-zehelein"]))}  # fmt: skip
    vehicle = vehicle_of(d)  # the struts' static loads, before the struts are drawn
    for i, axle in enumerate(axles):
        axle["strut"] = _strut(rng, vehicle.wheels[i * per_axle].static_load)
    return d


def vehicle_of(d, sigmas=None):
    """The drawn vehicle; bump stops at their share of each strut's deflection std
    ``sigmas`` (per axle; default the Gaussian linearization's without stops)."""
    per_axle = 1 if d["track_width"] is None else 2
    placeholder = st.Strut.paper()

    def strut(a, i):
        if a["strut"] is None:
            return placeholder
        fields = {k: v for k, v in a["strut"].items() if k != "clearance_sigmas"}
        if "clearance_sigmas" in a["strut"] and sigmas is not None:
            free = st.Strut(**fields)
            clearance = a["strut"]["clearance_sigmas"] * sigmas[i]
            fields.update(bump_stop_compression=clearance, bump_stop_extension=clearance,
                          bump_stop_stiffness=10.0 * free.linear_stiffness(loads[i]))  # fmt: skip
        return st.Strut(**fields)

    def build(struts):
        width = {} if d["track_width"] is None else {"track_width": d["track_width"]}
        contact = d.get("tire_contact", "bilateral")
        axles = [st.Axle(a["position"], a["unsprung_mass"], a["tire_stiffness"], s,
                         tire_contact=contact, **width)
                 for a, s in zip(d["axles"], struts)]  # fmt: skip
        shares = d["axle_load_shares"]
        total = d["body_mass"] * st.STANDARD_GRAVITY
        return st.Vehicle(d["body_mass"], d["pitch_inertia"], axles,
                          roll_inertia=d["roll_inertia"],
                          axle_loads=None if shares is None else [s * total for s in shares],
                          points={"driver": (d["axles"][0]["position"] + 0.3,
                                             0.0 if d["track_width"] is None
                                             else 0.3 * d["track_width"])})  # fmt: skip

    loads = [w.static_load for w in build([placeholder] * len(d["axles"])).wheels][::per_axle]
    if sigmas is None and any("clearance_sigmas" in (a["strut"] or {}) for a in d["axles"]):
        free = build([strut(a, i) for i, a in enumerate(d["axles"])])
        res = st.linearize(free, road_of(d), spring="gaussian")
        sigmas = [res.rms[f"{w.name}.suspension_deflection"] for w in free.wheels][::per_axle]
    return build([strut(a, i) for i, a in enumerate(d["axles"])])


def drawn(rng, tire_contact="bilateral"):
    """(inputs, vehicle, road) of the next vehicle the Gaussian linearization can take (a
    draw whose gas volume it finds exhausted is drawn again: it has no reference to compare)."""
    while True:
        d = draw(rng, tire_contact)
        try:
            vehicle, road = vehicle_of(d), road_of(d)
            st.linearize(vehicle, road, spring="gaussian")
        except st.SuspensionTFError:
            continue
        return d, vehicle, road


def time_step(vehicle, road):
    """DT, or half the step the simulator allows this vehicle (its wheel hop and damping
    rates at 4 times the Gaussian linearization's strut velocities), the smaller."""
    lin = st.linearize(vehicle, road)
    scale = [4.0 * lin.rms[f"{w.name}.suspension_velocity"] for w in vehicle.wheels]
    return min(DT, 0.5 * vehicle_time_step_limit(vehicle, scale))


def road_of(d):
    extra = {} if d["coherence"] is None else {"coherence": d["coherence"]}
    return st.ISO8608Road(d["road_class"], speed=d["speed"], **extra)


def main(seed=SEED, path=OUT, tire_contact="bilateral"):
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rng = np.random.default_rng(seed)
    out = {"made_by": "python docs/make_vehicle_test_grid.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "dt": DT, "seed": seed, "tire_contact": tire_contact,
           "vehicles": []}  # fmt: skip
    for i in range(COUNT):
        d, vehicle, road = drawn(rng, tire_contact)
        dt = time_step(vehicle, road)
        mc = simulate_vehicle(vehicle, road, duration=DURATION, transient=TRANSIENT, dt=dt,
                              runs=RUNS, seed=seed + i)  # fmt: skip
        out["vehicles"].append({**d, "dt": dt, "rms": mc.rms, "rms_stderr": mc.rms_stderr,
                                "mean": mc.mean, "mean_stderr": mc.mean_stderr,
                                "events": mc.events,
                                "elapsed": mc.elapsed})  # fmt: skip
        print(f"{i:2d} {d['kind']}, class {d['road_class']} at {d['speed']:.0f} m/s: "
              f"{mc.elapsed:.1f} s", flush=True)  # fmt: skip
    path.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=SEED)
    parser.add_argument("--out", type=pathlib.Path, default=OUT)
    parser.add_argument("--unilateral", action="store_true", help="tires that only push")
    args = parser.parse_args()
    main(args.seed, args.out, "unilateral" if args.unilateral else "bilateral")
