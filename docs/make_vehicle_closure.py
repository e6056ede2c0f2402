"""Regenerate docs/vehicle-closure.md: the corner closure of whole vehicles against Monte Carlo.

Run:  python docs/make_vehicle_closure.py > docs/vehicle-closure.md      (about a minute)

Three sets, each against its stored Monte Carlo of the nonlinear vehicle (exact gas law): the
twelve vehicles of docs/vehicle_validation.json (docs/make_vehicle_validation.py), on which the
corner closure was developed, and the vehicles of docs/vehicle_test_grid.json and of
docs/vehicle_test_grid_unilateral.json (docs/make_vehicle_test_grid.py, the latter with tires
that only push), drawn after it was written and never used to choose anything. Beside it, the paper's method (the Gaussian linearization of every strut at once,
Taylor spring), which ``linearize(vehicle)`` gives by default.
"""

from __future__ import annotations

import json
import pathlib
import sys
import timeit
import warnings

import suspension_tf as st

DOCS = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS))
from make_vehicle_test_grid import road_of, vehicle_of  # noqa: E402
from make_vehicle_validation import vehicles  # noqa: E402

KINDS = (("body", lambda k: "." not in k and k.endswith("_acceleration")),
         ("points", lambda k: k.endswith(".acceleration")),
         ("points, Wk", lambda k: k.endswith(".weighted_acceleration")),
         ("z2", lambda k: k.endswith(".suspension_deflection")),
         ("ż2", lambda k: k.endswith(".suspension_velocity")),
         ("tire", lambda k: k.endswith(".tire_deflection")))  # fmt: skip
"""The outputs' kinds (the relative dynamic load is the tire deflection scaled: its error)."""


def development():
    data = json.loads((DOCS / "vehicle_validation.json").read_text(encoding="utf-8"))
    for (name, vehicle, road), mc in zip(vehicles(), data["vehicles"]):
        tracks = f", {road.coherence}" if vehicle.two_tracks else ""
        yield f"{name}, {road.road_class} {road.speed:g} m/s{tracks}", vehicle, road, mc


UNILATERAL = "vehicle_test_grid_unilateral.json"


def test_grid(name="vehicle_test_grid.json"):
    data = json.loads((DOCS / name).read_text(encoding="utf-8"))
    for i, d in enumerate(data["vehicles"]):
        tracks = f", {d['coherence']}" if d["coherence"] else ""
        label = f"{i}: {d['kind']}, {d['road_class']} {d['speed']:.0f} m/s{tracks}"
        yield label, vehicle_of(d), road_of(d), d


def _worst(res, mc, test):
    keys = [k for k in mc["rms"] if test(k) and mc["rms"][k] > 1e-9]  # roll: 0 by symmetry
    if not keys:
        return None
    return max((res.rms[k] / mc["rms"][k] - 1.0 for k in keys), key=abs)


def _mean(res, mc, vehicle):
    """(worst relative error, its distance in standard errors, every strut within the bar)."""
    worst, ok = (0.0, 0.0), True
    for w in vehicle.wheels:
        key = f"{w.name}.suspension_deflection"
        m, se = mc["mean"][key], mc["mean_stderr"][key]
        err, z = res.mean_deflection[w.name] / m - 1.0, (res.mean_deflection[w.name] - m) / se
        ok = ok and (abs(err) <= 0.05 or abs(z) <= 3.0)
        if abs(err) > abs(worst[0]):
            worst = (err, z)
    return worst[0], worst[1], ok


def _pct(x):
    return "–" if x is None else f"{100 * x:+.2f}"


def _off_road(res, mc, vehicle):
    """(closure, Monte Carlo) time off the road of the wheel that leaves it most often."""
    names = [w.name for w in vehicle.wheels]
    worst = max(names, key=lambda n: mc["events"][f"{n}.lift_off_fraction"])
    return res.lift_off_probability[worst], mc["events"][f"{worst}.lift_off_fraction"]


def measure(label, vehicle, road, mc):
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    paper = st.linearize(vehicle, road)
    paper_errs = [e for e in (_worst(paper, mc, test) for _, test in KINDS) if e is not None]
    row = {"label": label, "paper_worst": max(map(abs, paper_errs)),
           "paper_mean": _mean(paper, mc, vehicle)[0], "error": None}  # fmt: skip
    unilateral = any(w.tire_contact == "unilateral" for w in vehicle.wheels)
    if unilateral:
        row["mc_off"] = max(mc["events"][f"{w.name}.lift_off_fraction"] for w in vehicle.wheels)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", st.SuspensionTFWarning)
        try:
            ng = st.linearize(vehicle, road, closure="non-gaussian")
        except st.ConvergenceError as err:
            return {**row, "error": f"{type(err).__name__}: {str(err)[:110]}"}
    codes = sorted({str(w.message).split(":")[0] for w in caught})
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    t_ng = min(timeit.repeat(lambda: st.linearize(vehicle, road, closure="non-gaussian"),
                             number=1, repeat=3))  # fmt: skip
    t_g = min(timeit.repeat(lambda: st.linearize(vehicle, road, spring="gaussian"), number=1,
                            repeat=3))  # fmt: skip
    errs = [_worst(ng, mc, test) for _, test in KINDS]
    mean, z, mean_ok = _mean(ng, mc, vehicle)
    worst = max(abs(e) for e in errs if e is not None)
    row.update(errs=errs, mean=mean, z=z, worst=worst, meets=worst <= 0.02 and mean_ok,
               cost=t_ng / t_g, codes=", ".join(f"`{c}`" for c in codes) or "–",
               off=_off_road(ng, mc, vehicle) if unilateral else None)  # fmt: skip
    return row


def table(title, rows, intro):
    print(f"## {title}\n\n{intro}\n")
    off = "off_road" if any("mc_off" in r for r in rows) else None
    print("| vehicle | " + " | ".join(k for k, _ in KINDS) + " | mean % (SE) | meets the bar "
          + ("| off the road (worst wheel): closure / MC " if off else "")
          + "| the paper's method: worst RMS %, mean % | cost × Gaussian | warnings |")  # fmt: skip
    print("|---" * (len(KINDS) + 6 + bool(off)) + "|")
    for r in rows:
        paper = f"{100 * r['paper_worst']:.1f}, {_pct(r['paper_mean'])}"
        if r["error"] is not None:
            blanks = " | " * (len(KINDS) + 1 + bool(off))
            print(f"| {r['label']} | {r['error']}{blanks}{paper} | | |")
            continue
        lift = f" {r['off'][0]:.2g} / {r['off'][1]:.2g} |" if off else ""
        print(f"| {r['label']} | " + " | ".join(_pct(e) for e in r["errs"])
              + f" | {_pct(r['mean'])} ({r['z']:+.1f}) | {'yes' if r['meets'] else 'no'} |"
              f"{lift} {paper} | {r['cost']:.1f} | {r['codes']} |")  # fmt: skip
    n = len(rows)
    solved = [r for r in rows if r["error"] is None]
    ns = len(solved)
    meets = sum(r["meets"] for r in solved)
    worst = sorted(r["worst"] for r in solved)
    within = sum(w <= 0.02 for w in worst)
    means = [r["mean"] for r in solved]
    paper = [r["paper_worst"] for r in rows]
    costs = sorted(r["cost"] for r in solved)
    warned = [r for r in solved if r["codes"] != "–"]
    missed = [r for r in solved if not r["meets"]]
    print(f"\nThe corner closure solves {ns} of {n} vehicles; {meets} of {n} meet the bar "
          f"(every RMS output within 2 % of Monte Carlo and every strut's mean deflection "
          f"within 5 % or 3 standard errors); every RMS within 2 % on {within} of {n}. Its "
          f"worst RMS error {100 * worst[0]:.2f}–{100 * worst[-1]:.2f} % (median "
          f"{100 * worst[ns // 2]:.2f} %), its worst strut mean {_pct(min(means))} to "
          f"{_pct(max(means))} %; the paper's method's worst RMS error {100 * min(paper):.1f}–"
          f"{100 * max(paper):.1f} %, its worst strut mean "
          f"{_pct(min(r['paper_mean'] for r in rows))} to "
          f"{_pct(max(r['paper_mean'] for r in rows))} %. Cost: {costs[0]:.1f}–{costs[-1]:.1f} "
          f"× the Gaussian linearization of the same vehicle (exact gas law, best of 3 each, "
          f"this run; median {costs[ns // 2]:.1f}). The corners' validity warnings (each "
          f"corner's own derived-closure warnings, named by wheel) fire on {len(warned)} of "
          f"the {ns} solved vehicles: on {sum(not r['meets'] for r in warned)} of the "
          f"{len(missed)} that miss the bar.")  # fmt: skip
    if off:
        on = [r for r in rows if r["mc_off"] <= 0.01]
        print(f"On the {len(on)} vehicles whose wheels are on the road at least 99 % of the "
              f"time (Monte Carlo) {sum(r['error'] is None for r in on)} are solved and "
              f"{sum(bool(r.get('meets')) for r in on)} meet the bar; on the {n - len(on)} "
              f"others {sum(r['error'] is None for r in rows if r['mc_off'] > 0.01)} are "
              f"solved and {sum(bool(r.get('meets')) for r in rows if r['mc_off'] > 0.01)} "
              "of them meet it.")  # fmt: skip
    print()


def _corner_alone():
    """The development set's worst strut means with each corner's own mean alone."""
    from suspension_tf.linearization.vehicle_closure import corner_closures

    errs = []
    for _, vehicle, road, mc in development():
        for w, c in zip(vehicle.wheels, corner_closures(vehicle, road)):
            errs.append(c.mean_deflection / mc["mean"][f"{w.name}.suspension_deflection"] - 1.0)
    return (
        f"each corner's own mean alone misses by {_pct(min(errs))} to {_pct(max(errs))} % "
        "on this set"
    )


def main():
    print("# The corner closure of whole vehicles\n")
    print(f"Made by `python docs/make_vehicle_closure.py` (suspension_tf {st.__version__}). "
          "`linearize(vehicle, road, closure=\"non-gaussian\")` takes each strut's force as "
          "the derived closure (docs/derived-closure.md) finds it in the strut's corner: the "
          "quarter car of that strut, wheel and tire under the strut's static load, on the "
          "same road track. The force's regression on every state of the corner (its "
          "deflection and velocity, its tire's deflection, the body's velocity above it and "
          "the road under the wheel) takes the place of k z2 + λ ż2 in the vehicle, the force "
          "the regression leaves is added to the body's accelerations (uncorrelated between "
          "the struts), and each strut's mean deflection is its corner's, moved by what the "
          "vehicle changes in the Gaussian sense (docs/theory.md, section 10). Nothing is "
          "fitted; it is exact where the corners decouple (a half car whose pitch inertia is "
          "M a b: `tests/test_vehicle_closure.py`), an approximation elsewhere, measured here. "
          "A unilateral tire's clip is closed in its corner too. Entries: the worst linearized / Monte Carlo − 1 in "
          "% over the outputs of each kind (body: heave, pitch, roll accelerations; points: "
          "the named body points' vertical acceleration, and Wk-weighted; then every strut's "
          "deflection and velocity and every tire's deflection; the relative dynamic load is "
          "the tire deflection scaled), and the worst strut's mean deflection in % and in "
          "Monte Carlo standard errors. A dash: zero by symmetry.\n")  # fmt: skip
    table("Development set (docs/vehicle_validation.json)", [measure(*d) for d in development()],
          "The twelve vehicles of the vehicle validation (docs/validation.md, section "
          "\"Whole vehicles\"): 128 runs × 120 s each. The corner closure was developed on "
          "them: the residual forces taken uncorrelated between the struts (the simpler of "
          "the two forms tried, the other correlating them as their linear parts are), and "
          f"the mean moved by the vehicle's Gaussian change ({_corner_alone()}).")  # fmt: skip
    data = json.loads((DOCS / "vehicle_test_grid.json").read_text(encoding="utf-8"))
    table("Test set (docs/vehicle_test_grid.json; never used to choose)",
          [measure(*d) for d in test_grid()],
          f"{len(data['vehicles'])} vehicles drawn once from seed {data['seed']} after the "
          f"corner closure was written (docs/make_vehicle_test_grid.py: passenger cars, light "
          f"and heavy trucks, half cars, full cars and three-axle trucks, struts drawn as the "
          f"quarter-car test grid draws them, classes B–E, bilateral tires), "
          f"{data['runs']} runs × {data['duration']:g} s each; only measured.")  # fmt: skip
    data = json.loads((DOCS / UNILATERAL).read_text(encoding="utf-8"))
    table(f"Test set, unilateral tires (docs/{UNILATERAL}; never used to choose)",
          [measure(*d) for d in test_grid(UNILATERAL)],
          f"{len(data['vehicles'])} vehicles drawn the same way from seed {data['seed']}, "
          "their tires unilateral (the wheels leave the road), drawn after the corner closure "
          f"took such tires and only measured; {data['runs']} runs × {data['duration']:g} s "
          "each.")  # fmt: skip


if __name__ == "__main__":
    main()
