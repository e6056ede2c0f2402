"""Build docs/vehicle_validation.json: Monte Carlo of whole vehicles, the reference for the vehicle validation.

Run:  python docs/make_vehicle_validation.py        (a few minutes on two cores)

Twelve vehicles — half cars, full cars on identical, uncorrelated and Löhe–Zehelein-correlated
tracks, three-axle trucks on one and on two tracks — each on an ISO 8608 road, 128 runs × 120 s
of the nonlinear model (exact gas law, dt = 1 ms) after a 5 s transient, seeds fixed.
docs/make_validation.py compares them with the linearization (its section "Whole vehicles").
"""

from __future__ import annotations

import json
import pathlib
import platform
import warnings

import suspension_tf as st
from suspension_tf.model.vehicle_file import read_vehicle
from suspension_tf.simulation.vehicle import simulate_vehicle

RUNS, DURATION, TRANSIENT, SEED = 128, 120.0, 5.0, 21
OUT = pathlib.Path(__file__).with_name("vehicle_validation.json")
EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def _truck(track_width=None, pitch_inertia=2.2e4, rear=None, points=None):
    strut = st.Strut.paper()
    kw = {} if track_width is None else {"track_width": track_width}
    return st.Vehicle(6500.0, pitch_inertia,
                      [st.Axle(1.8, 650.0, 7.8e5, strut, **kw),
                       st.Axle(-2.2, 650.0, 7.8e5, rear or st.Strut.paper(gas_volume=0.0025,
                               hydraulic_damping=1.5e5, friction_force=300.0), **kw)],
                      roll_inertia=None if track_width is None else 4.0e3,
                      points=points or {"driver": (2.6, 0.0 if track_width is None else 0.6)})  # fmt: skip


def _light_half_car():
    front = st.Strut.paper(piston_area=9.6e-4, gas_volume=4.0e-4, hydraulic_damping=6.0e3,
                           friction_force=40.0)  # fmt: skip
    rear = st.Strut.paper(piston_area=9.6e-4, gas_volume=4.5e-4, hydraulic_damping=5.5e3,
                          friction_force=40.0)  # fmt: skip
    return st.Vehicle(650.0, 1000.0, [st.Axle(1.1, 76.0, 4.0e5, front),
                                      st.Axle(-1.5, 70.0, 4.0e5, rear)],
                      points={"driver": (0.3, 0.0)})  # fmt: skip


def _hauler_on_two_tracks():
    base = read_vehicle(EXAMPLES / "hauler_3axle.toml")
    axles = [st.Axle(a.position, 0.5 * a.unsprung_mass, 0.5 * a.tire_stiffness,
                     st.Strut.paper(piston_area=a.strut.piston_area,
                                    gas_volume=0.5 * a.strut.gas_volume,
                                    hydraulic_damping=0.5 * a.strut.hydraulic_damping),
                     track_width=2.1) for a in base.axles]  # fmt: skip
    return st.Vehicle(base.body_mass, base.pitch_inertia, axles, roll_inertia=9.0e3,
                      axle_loads=base.axle_loads, points={"driver": (3.4, 0.7)})  # fmt: skip


def nearly_linear_full_car():
    """50 L of gas (spring nonlinearity ~1e-3) and a linear damper table: its linearization
    is exact to ~1e-5, so it checks the simulation's road, delay and coherence."""

    def strut(c):
        table = st.DamperTable(velocity=[-2.0, 0.0, 2.0], force=[-2.0 * c, 0.0, 2.0 * c])
        return st.Strut(piston_area=0.0123, gas_volume=0.05, hydraulic_damping=0.0,
                        damper_table=table)  # fmt: skip

    car = st.Vehicle(6500.0, 1.2e4, [st.Axle(1.8, 650.0, 7.8e5, strut(1.2e4), track_width=2.0),
                                     st.Axle(-2.2, 600.0, 7.0e5, strut(1.0e4), track_width=2.0)],
                     roll_inertia=3.5e3, points={"cab": (2.6, 0.7)})  # fmt: skip
    return "nearly linear full car", car, st.ISO8608Road("D", speed=15.0)


def vehicles():
    """(name, vehicle, road) of the grid."""
    car = read_vehicle(EXAMPLES / "car_4corner.toml")
    hauler = read_vehicle(EXAMPLES / "hauler_3axle.toml")
    road = st.ISO8608Road
    return [
        ("truck, half car", _truck(), road("C", speed=20.0)),
        ("truck, half car", _truck(), road("D", speed=15.0)),
        ("truck, half car, Iy = 1.2e4 kg m^2", _truck(pitch_inertia=1.2e4), road("C", speed=8.0)),
        ("light car, half car", _light_half_car(), road("C", speed=25.0)),
        ("four-corner car", car, road("C", speed=20.0)),
        ("four-corner car", car, road("D", speed=15.0)),
        ("four-corner car", car, road("C", speed=20.0, coherence="uncorrelated")),
        ("four-corner car", car, road("B", speed=30.0, coherence="identical")),
        ("truck, full car", _truck(track_width=2.0), road("D", speed=15.0)),
        ("three-axle hauler, one track", hauler, road("C", speed=15.0)),
        ("three-axle hauler, one track", hauler, road("D", speed=10.0)),
        ("three-axle hauler, two tracks", _hauler_on_two_tracks(), road("C", speed=15.0)),
    ]


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    out = {"made_by": "python docs/make_vehicle_validation.py", "suspension_tf": st.__version__,
           "python": platform.python_version(), "runs": RUNS, "duration": DURATION,
           "transient": TRANSIENT, "dt": 1e-3, "vehicles": []}  # fmt: skip
    for i, (name, vehicle, road) in enumerate([*vehicles(), nearly_linear_full_car()]):
        mc = simulate_vehicle(vehicle, road, duration=DURATION, transient=TRANSIENT, runs=RUNS,
                              seed=SEED + i)  # fmt: skip
        out["vehicles"].append({"name": name, "road_class": road.road_class,
                                "speed": road.speed, "coherence": road.coherence,
                                "rms": mc.rms, "rms_stderr": mc.rms_stderr, "mean": mc.mean,
                                "mean_stderr": mc.mean_stderr, "events": mc.events,
                                "elapsed": mc.elapsed})  # fmt: skip
        print(f"{i + 1:2d} {name}, class {road.road_class} at {road.speed:g} m/s: "
              f"{mc.elapsed:.1f} s", flush=True)  # fmt: skip
    OUT.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
