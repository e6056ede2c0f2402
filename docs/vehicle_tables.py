"""The "Whole vehicles" section of docs/validation.md (printed by docs/make_validation.py).

Reads docs/vehicle_validation.json (docs/make_vehicle_validation.py: the Monte Carlo of twelve
vehicles) and linearizes the same vehicles here; then the Padé delay's error against the
exact one on two vehicles over speed.
"""

from __future__ import annotations

import json
import math
import pathlib
import warnings

import suspension_tf as st

DATA = pathlib.Path(__file__).with_name("vehicle_validation.json")
KINDS = {
    "body": ("heave_acceleration", "pitch_acceleration", "roll_acceleration"),
    "points": (".acceleration",),
    "points, Wk": (".weighted_acceleration",),
    "susp. defl.": (".suspension_deflection",),
    "susp. vel.": (".suspension_velocity",),
    "tire defl.": (".tire_deflection",),
}
SPEEDS = (2.5, 5.0, 10.0, 20.0, 30.0)
LEVELS = (1e-3, 1e-4)


def _kind(key):
    for kind, ends in KINDS.items():
        if key in ends or any(key.endswith(e) for e in ends if e.startswith(".")):
            return kind
    return None  # the relative dynamic load: the tire deflection scaled


def _road(v):
    coherence = v["coherence"]
    return st.ISO8608Road(v["road_class"], speed=v["speed"],
                          coherence=tuple(coherence) if isinstance(coherence, list)
                          else coherence)  # fmt: skip


def _coherence_label(vehicle, road):
    if not vehicle.two_tracks:
        return "one track"
    c = road.track_coherence
    return c.kind if c.kind != "parametric" else f"Löhe–Zehelein {road.road_class}"


def _rows(vehicles, data):
    out = []
    for (name, vehicle, _), v in zip(vehicles, data["vehicles"]):
        road = _road(v)
        lin = st.linearize(vehicle, road)
        errors = {}
        for key, mc in v["rms"].items():
            se = v["rms_stderr"][key]
            if mc <= 1e-10 * v["rms"]["heave_acceleration"]:
                continue  # zero by symmetry (roll on identical tracks): rounding in both
            errors[key] = (100.0 * (lin.rms[key] / mc - 1.0), 100.0 * se / mc,
                           (lin.rms[key] - mc) / se if se > 0 else math.inf)  # fmt: skip
        means = {}
        for wheel, m in lin.mean_deflection.items():
            key = f"{wheel}.suspension_deflection"
            means[wheel] = (1e3 * v["mean"][key], 1e3 * v["mean_stderr"][key], 1e3 * m)
        out.append((name, vehicle, road, lin, errors, means, v))
    return out


def _worst(errors, kind):
    picked = [(abs(e), e, z) for key, (e, _, z) in errors.items() if _kind(key) == kind]
    return max(picked) if picked else None


def _pade_table():
    from make_vehicle_validation import _truck

    car = st.Vehicle(1300.0, 2000.0, [
        st.Axle(1.1, 38.0, 2.0e5, st.Strut.paper(piston_area=9.6e-4, gas_volume=4.0e-4,
                hydraulic_damping=6.0e3, friction_force=40.0)),
        st.Axle(-1.5, 35.0, 2.0e5, st.Strut.paper(piston_area=9.6e-4, gas_volume=4.5e-4,
                hydraulic_damping=5.5e3, friction_force=40.0))])  # fmt: skip
    cases = (("truck, wheelbase 4.0 m", _truck()), ("car, wheelbase 2.6 m", car))
    print("\n### The Padé delay against the exact one\n")
    print("`linearize(vehicle, road, method=\"pade\", pade_order=N)` replaces each wheelbase "
          "delay by its [N/N] Padé approximant (a cascade of all-pass sections) in one Lyapunov "
          "equation. The smallest N whose largest RMS error against the exact delay "
          "(`pade_error`, every output at the Padé fixed point) is below 0.1 % and 0.01 %, "
          "class C; τ = wheelbase / speed:\n")  # fmt: skip
    print("| vehicle | speed (m/s) | τ (s) | N for 0.1 % | N for 0.01 % | error at N = 4 |")
    print("|---|---|---|---|---|---|")
    for name, vehicle in cases:
        base = vehicle.axles[0].position - vehicle.axles[-1].position
        for speed in SPEEDS:
            road = st.ISO8608Road("C", speed=speed)
            errors = {}
            for n in range(1, 41):
                errors[n] = st.linearize(vehicle, road, method="pade", pade_order=n).pade_error
                if errors[n] < LEVELS[-1] and n >= 4:
                    break
            need = [min((n for n, e in errors.items() if e < lev), default=None) for lev in LEVELS]
            cells = ["> 40" if n is None else str(n) for n in need]
            print(f"| {name} | {speed:g} | {base / speed:.3g} | {cells[0]} | {cells[1]} | "
                  f"{100 * errors[4]:.2g} % |")  # fmt: skip
    print("\nThe order needed grows as the delay grows against the car's time scales (low "
          "speed, long wheelbase): the low-order Padé filters of half-car papers (N = 1–4) "
          "are off by percents at town speeds.")  # fmt: skip


def vehicles():
    """Print the section."""
    from make_vehicle_validation import vehicles as grid

    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    from make_vehicle_validation import nearly_linear_full_car

    data = json.loads(DATA.read_text(encoding="utf-8"))
    rows = _rows(grid(), {"vehicles": data["vehicles"][: len(grid())]})
    check = _rows([nearly_linear_full_car()], {"vehicles": data["vehicles"][len(grid()) :]})[0]
    check_worst = max(abs(e) for e, _, _ in check[4].values())
    check_z = max(abs(z) for _, _, z in check[4].values())
    print("\n## Whole vehicles\n")
    print(f"Made from `docs/vehicle_validation.json` (`python docs/make_vehicle_validation.py`, "
          f"suspension_tf {data['suspension_tf']}): {len(rows)} vehicles — half cars, full cars "
          "on identical, uncorrelated and Löhe–Zehelein-correlated tracks, three-axle trucks on "
          f"one and two tracks — {data['runs']} runs × {data['duration']:g} s each of the "
          "nonlinear vehicle (exact gas law, every axle reading the same road profile, left "
          "and right drawn with the coherence), against the Gaussian linearization of every "
          "strut at once (Taylor spring, the delay exact). Entries: the worst linearized / "
          "Monte Carlo − 1 in % over the outputs of each kind (body: heave, pitch, roll "
          "accelerations; points: the named body points' vertical acceleration, and Wk-weighted "
          "(ISO 2631-1; in time, the filter on the sampled acceleration); then every "
          "wheel's strut and tire), with its distance from the Monte Carlo in standard errors "
          "(z). The relative dynamic load is the tire deflection scaled (the same error).\n")  # fmt: skip
    print(
        "| # | vehicle | road | tracks | "
        + " | ".join(KINDS)
        + " | mean defl., worst (mm: MC ± SE / lin.) |"
    )
    print("|---|---|---|---|" + "---|" * (len(KINDS) + 1))
    worst_kind = {k: 0.0 for k in KINDS}
    for i, (name, vehicle, road, _, errors, means, _) in enumerate(rows, start=1):
        cells = []
        for kind in KINDS:
            w = _worst(errors, kind)
            cells.append("–" if w is None else f"{w[1]:+.2f} (z {w[2]:+.1f})")
            if w is not None:
                worst_kind[kind] = max(worst_kind[kind], w[0])
        wheel = max(means, key=lambda k: abs(means[k][2] - means[k][0]))
        mc, se, lin = means[wheel]
        print(f"| {i} | {name} | {road.road_class}, {road.speed:g} m/s | "
              f"{_coherence_label(vehicle, road)} | " + " | ".join(cells)
              + f" | {wheel}: {mc:.3f} ± {se:.3f} / {lin:.3f} |")  # fmt: skip
    signed = {k: [e for r in rows for key, (e, _, _) in r[4].items() if _kind(key) == k]
              for k in KINDS}  # fmt: skip
    ranges = ", ".join(f"{k} {min(v):+.1f} to {max(v):+.1f} %" for k, v in signed.items())
    print("\nWorst over the grid: " + ", ".join(f"{k} {v:.2f} %" for k, v in worst_kind.items())
          + f". Every output over the grid: {ranges}. The pattern is the quarter car's under "
          "the Gaussian closure (the sections above): the struts' deflection and velocity "
          "low, the body and the tire within a few percent, the mean deflection (jacking) "
          "understated. The Monte Carlo is many standard errors from the linearization, so "
          "these are the closure's errors, not noise; the vehicle's own machinery is checked "
          "apart from them: a decoupled half car equals two quarter cars (to 1e-10 linearized, "
          "within 3 standard errors simulated) and a nearly linear full car (50 L of gas, a "
          f"linear damper) is within {check_worst:.2f} % (at most {check_z:.1f} standard errors) "
          f"of its linearization on Löhe–Zehelein tracks, class D at 15 m/s, every output, in "
          f"the same runs (`tests/test_vehicle.py`, `tests/test_vehicle_simulation.py` assert "
          "both). A dash: zero by symmetry (roll on identical tracks).")  # fmt: skip
    print("\n<details><summary>Every output of every vehicle</summary>\n\n")
    print("| # | output | Monte Carlo RMS | SE (%) | linearized − MC (%) | z |")
    print("|---|---|---|---|---|---|")
    for i, (_, _, _, _, errors, _, v) in enumerate(rows, start=1):
        for key, (e, se, z) in errors.items():
            print(f"| {i} | {key} | {v['rms'][key]:.4g} | {se:.2f} | {e:+.2f} | {z:+.1f} |")
    print("\n</details>")
    _pade_table()


TIRES = pathlib.Path(__file__).with_name("tire_validation.json")


def tires():
    """Print the section on the unilateral tire (docs/tire_validation.json)."""
    from suspension_tf.linear.quarter_car import RESPONSES

    data = json.loads(TIRES.read_text(encoding="utf-8"))
    short = {"body_acceleration": "body acc.", "suspension_deflection": "susp. defl.",
             "suspension_velocity": "susp. vel.", "tire_deflection": "tire defl.",
             "relative_dynamic_load": "dyn. load"}  # fmt: skip
    print("\n## A tire that only pushes\n")
    print(f"Made from `docs/tire_validation.json` (`python docs/make_tire_validation.py`, "
          f"suspension_tf {data['suspension_tf']}): the paper's car on classes D and E, "
          f"{data['runs']} runs × {data['duration']:g} s of the nonlinear model for each tire "
          "on the same roads. *bilateral*: the paper's tire, which pulls the wheel down when "
          "the road falls away; *unilateral*: `tire_contact=\"unilateral\"`, whose force never "
          "goes below zero (the wheel leaves the road). Entries: linearized / Monte Carlo − 1 "
          "in % of each tire's own Monte Carlo; with the unilateral tire the tire deflection is "
          "the geometric w − z1 and the dynamic load the force the tire transmits. Last "
          "columns: the time off the road (Monte Carlo, and the Gaussian prediction), and "
          "the tire's effect, unilateral / bilateral − 1 of the body acceleration and the "
          "dynamic load, Monte Carlo / linearized.\n")  # fmt: skip
    print("| road | tire | " + " | ".join(short.values())
          + " | off the road (MC / lin.) | tire effect: body, load (MC / lin.) |")  # fmt: skip
    print("|---|---|" + "---|" * (len(RESPONSES) + 2))
    by = {(d["road_class"], d["speed"], d["tire_contact"]): d for d in data["designs"]}
    worst = {"bilateral": 0.0, "unilateral": 0.0}
    off_error = 0.0  # the unilateral tire's time off the road, where above 1 %
    for d in data["designs"]:
        road = st.ISO8608Road(d["road_class"], speed=d["speed"])
        car = st.HydropneumaticSuspension.paper(tire_contact=d["tire_contact"])
        lin = st.linearize(car, road)
        cells = []
        for name in RESPONSES:
            e = 100.0 * (lin.rms[name] / d["rms"][name] - 1.0)
            worst[d["tire_contact"]] = max(worst[d["tire_contact"]], abs(e))
            cells.append(f"{e:+.2f}")
        pred = lin.lift_off_probability
        if d["tire_contact"] == "unilateral" and d["lift_off_fraction"] > 0.01:
            off_error = max(off_error, abs(pred / d["lift_off_fraction"] - 1.0))
        effect = ""
        if d["tire_contact"] == "unilateral":
            bi = by[(d["road_class"], d["speed"], "bilateral")]
            lin_bi = st.linearize(st.HydropneumaticSuspension.paper(), road)
            effect = ", ".join(f"{100 * (d['rms'][k] / bi['rms'][k] - 1):+.1f} / "
                               f"{100 * (lin.rms[k] / lin_bi.rms[k] - 1):+.1f} %"
                               for k in ("body_acceleration", "relative_dynamic_load"))  # fmt: skip
        print(f"| {d['road_class']}, {d['speed']:g} m/s | {d['tire_contact']} | "
              + " | ".join(cells)
              + f" | {100 * d['lift_off_fraction']:.3g} % / {100 * pred:.3g} % | {effect} |")  # fmt: skip
    print(f"\nWorst |error| over these roads: {worst['bilateral']:.1f} % with the paper's tire, "
          f"{worst['unilateral']:.1f} % with the unilateral one (the Gaussian closure of the "
          "strut and of the tire together: the deflection and, where the wheel is off the "
          "road for tens of percent of the time, the tire's own outputs). The tire's Gaussian "
          "equivalent (its stiffness kt Φ(α), `suspension_tf/linearization/tire.py`) "
          "predicts the direction and most of the size of the tire's effect on the body and "
          f"the load, and the time off the road within {100 * off_error:.0f} % of its value "
          "where the wheel is off for more than 1 % of the time.")  # fmt: skip


TEST_GRID = pathlib.Path(__file__).with_name("test_grid.json")


def _test_prediction(d, closure):
    """(RMS dict, mean deflection) of a closure on a test design, or the reason it has none."""
    from make_test_grid import road_of, suspension_of

    try:
        res = st.linearize(suspension_of(d), road_of(d), closure=closure)
    except (st.LinearizationError, st.ParameterError) as exc:
        return f"{type(exc).__name__}"
    return res.rms, res.mean_deflection


def test_grid():
    """Print the section on docs/test_grid.json: both closures on designs never used."""
    from suspension_tf.linear.quarter_car import RESPONSES

    data = json.loads(TEST_GRID.read_text(encoding="utf-8"))
    rows = data["designs"]
    print("\n## The test grid: designs never used to choose anything\n")
    print(f"Made from `docs/test_grid.json` (`python docs/make_test_grid.py`, suspension_tf "
          f"{data['suspension_tf']}, seed {data['seed']}): {len(rows)} designs drawn once — "
          "passenger-car corners, light and heavy trucks; gas volumes 0.5–3× and orifice "
          "coefficients 0.5–5× a base matched to the corner, friction up to 3 % of the load, "
          "a third with an asymmetric orifice (Rr/Rc ≤ 4), a quarter with bump stops at "
          "1.5–4 σz; classes B–E at 10–30 m/s; every tire unilateral — "
          f"{data['runs']} runs × {data['duration']:g} s each. The development grid above "
          "chose the fitted closure's structure; this one only measures. Entries: "
          "linearized / Monte Carlo − 1 in %; a star marks an error beyond both 2 % (RMS; "
          "5 % for the mean deflection) and 3 standard errors, the issue's bar.\n")  # fmt: skip
    closures = ("gaussian", "fitted")
    head = " | ".join(SHORT_TEST.values())
    print(f"| # | design | road | off the road | closure | {head} | mean defl. |")
    print("|---|---|---|---|---|" + "---|" * (len(RESPONSES) + 1))
    passed = {c: 0 for c in closures}
    applies = {c: 0 for c in closures}
    worst = {c: {n: 0.0 for n in (*RESPONSES, "mean")} for c in closures}
    for i, d in enumerate(rows, start=1):
        strut = ("Rr/Rc {:.1f}".format(d["rebound_damping"] / d["compression_damping"])
                 if "rebound_damping" in d else
                 f"stops at {d['clearance_sigmas']:.1f} σz" if "clearance_sigmas" in d
                 else "symmetric orifice")  # fmt: skip
        label = f"{d['kind']}, m2 {d['sprung_mass']:.0f} kg, {strut}"
        for closure in closures:
            got = _test_prediction(d, closure)
            if isinstance(got, str):
                print(f"| {i} | {label} | {d['road_class']}, {d['speed']:.0f} m/s | "
                      f"{100 * d['lift_off_fraction']:.2g} % | {closure} | refuses: {got} |")  # fmt: skip
                continue
            rms, mean = got
            applies[closure] += 1
            cells, ok = [], True
            for n in RESPONSES:
                e = rms[n] / d["rms"][n] - 1.0
                bad = abs(e) > 0.02 and abs(rms[n] - d["rms"][n]) > 3.0 * d["rms_stderr"][n]
                ok &= not bad
                worst[closure][n] = max(worst[closure][n], abs(e))
                cells.append(f"{100 * e:+.1f}{'*' if bad else ''}")
            mc_mean, se = d["mean_deflection"], d["mean_deflection_stderr"]
            e = mean / mc_mean - 1.0 if mc_mean else math.inf
            bad = abs(e) > 0.05 and abs(mean - mc_mean) > 3.0 * se
            ok &= not bad
            worst[closure]["mean"] = max(worst[closure]["mean"], abs(e))
            passed[closure] += ok
            cells.append(f"{100 * e:+.0f}{'*' if bad else ''}")
            print(f"| {i} | {label} | {d['road_class']}, {d['speed']:.0f} m/s | "
                  f"{100 * d['lift_off_fraction']:.2g} % | {closure} | " + " | ".join(cells) + " |")  # fmt: skip
    print()
    for closure in closures:
        w = worst[closure]
        print(f"- *{closure}*: applies to {applies[closure]} of {len(rows)} designs; "
              f"{passed[closure]} of them meet the bar on every output. Worst |error|: "
              + ", ".join(f"{SHORT_TEST.get(n, 'mean defl.')} {100 * v:.1f} %"
                          for n, v in w.items()) + ".")  # fmt: skip
    worst_dt = max(abs(v) for c in data["dt_checks"] for v in c["relative_difference"].values())
    print("\nThe fitted closure refuses real struts (it was fitted to the paper's strut). "
          "Neither closure meets the bar across this grid; a closure derived from the moment "
          "equations, not fitted, is the work it is kept for. Integrator: on the three designs "
          "whose time step is nearest its limit, halving dt changes no RMS by more than "
          f"{100 * worst_dt:.2f} %.")  # fmt: skip


SHORT_TEST = {
    "body_acceleration": "body acc.",
    "suspension_deflection": "susp. defl.",
    "suspension_velocity": "susp. vel.",
    "tire_deflection": "tire defl.",
    "relative_dynamic_load": "dyn. load",
}
