"""Regenerate docs/validation.md: the linearizations against Monte Carlo on the validation grid.

Run:  python docs/make_validation.py > docs/validation.md
Reads docs/validation_grid.json (made by docs/make_validation_grid.py: the Monte Carlo
reference values and their standard errors) and computes the predictions of both closures
here, so that a change of the linearization shows in the table at once.
"""

from __future__ import annotations

import json
import pathlib
import warnings

import suspension_tf as st
from suspension_tf.quarter_car import RESPONSES
from suspension_tf.validity import DOCUMENTED_ACCURACY

GRID = pathlib.Path(__file__).with_name("validation_grid.json")
SHORT = {
    "body_acceleration": "body acc.",
    "suspension_deflection": "susp. defl.",
    "suspension_velocity": "susp. vel.",
    "tire_deflection": "tire defl.",
    "relative_dynamic_load": "dyn. load",
}
LIFT = 1e-3  # the tire-lift-off threshold of suspension_tf.validity
CLOSURES = (("gaussian", "taylor"), ("gaussian", "gaussian"), ("non-gaussian", "gaussian"),
            ("non-gaussian", "taylor"))  # fmt: skip
SHIPPED = {"gaussian": ("gaussian", "taylor"), "non-gaussian": ("non-gaussian", "gaussian")}
"""Each closure with its default spring (suspension_tf.closure.default_spring)."""


def label(key):
    closure, spring = key
    default = SHIPPED[closure] == key
    if default:
        return closure
    return f"{closure} ({'gas law' if spring == 'gaussian' else 'Taylor spring'})"


def design(row):
    inp = row["inputs"]
    susp = st.HydropneumaticSuspension.paper(
        **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
    )
    return susp, st.ISO8608Road(inp["road_class"], speed=inp["speed"])


def predictions(row):
    susp, road = design(row)
    out = {}
    for closure, spring in CLOSURES:
        try:
            res = st.linearize(susp, road, spring=spring, closure=closure)
        except st.LinearizationError as exc:
            out[(closure, spring)] = type(exc).__name__
            continue
        out[(closure, spring)] = res
    return out


def comparison(summary, se):
    """(cases closer, list of cases farther by over 2 SE, cases) of the shipped closures."""
    ng, g = summary[SHIPPED["non-gaussian"]], summary[SHIPPED["gaussian"]]
    better, worse, total = 0, [], 0
    for n in RESPONSES:
        gauss = dict(g[n])
        for i, e in ng[n]:
            if i not in gauss:
                continue
            total += 1
            better += abs(e) < abs(gauss[i])
            if abs(e) > abs(gauss[i]) + 2 * se[i][n]:
                worse.append(f"design {i} {SHORT[n]} ({gauss[i]:+.2f} → {e:+.2f} %)")
    return better, worse, total


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    grid = json.loads(GRID.read_text(encoding="utf-8"))
    rows = [r for r in grid["designs"] if r["status"] == "ok"]
    preds = [predictions(r) for r in rows]
    valid = [r["lift_off_fraction"] <= LIFT for r in rows]

    print("# Statistical linearization against Monte Carlo\n")
    print(
        f"Made by `python docs/make_validation.py` (suspension_tf {st.__version__}) from "
        f"`docs/validation_grid.json`, which `python docs/make_validation_grid.py` made "
        f"(suspension_tf {grid['suspension_tf']}, Python {grid['python']}).\n"
    )
    worst_se = max(r["rms_stderr"][n] / r["rms"][n] for r in rows for n in RESPONSES)
    dt_worst = max(abs(v) for r in rows for v in r["dt_check"].values())
    n_lift = len(rows) - sum(valid)
    print(
        f"**The grid.** {len(grid['designs'])} designs: the paper's vehicle (design 0) and 32 "
        "from a Latin hypercube over ISO 8608 classes B to E, speed 10-30 m/s, orifice R from "
        "half to twice the paper's, Coulomb friction 0-1000 N, gas volume 0.6-1.5 times the "
        "paper's, sprung and unsprung mass each ±30 %. Monte Carlo of the nonlinear model with "
        f"the exact gas law: {grid['runs']} runs (512 where needed) × {grid['duration']:g} s "
        f"after a {grid['transient']:g} s transient; the largest standard error of any RMS is "
        f"{100 * worst_se:.3f} %. Integrator: the same road paths at dt and dt/2 differ by at "
        f"most {100 * dt_worst:.3f} % in any RMS. {n_lift} designs lift the tire off the road "
        f"more than {100 * LIFT:g} % of the time in the simulation (the linear tire of the "
        "model then pulls the wheel down; marked *lift* below): they are outside the model and "
        "out of the accuracy figures, as the goal of issue 8 sets.\n"
    )
    print(
        "**The closures.** *gaussian*: the paper's method (Taylor spring; with the full gas law "
        'as a check). *non-gaussian*: `closure="non-gaussian"` with its default spring, the '
        "full gas law (`suspension_tf.closure`: coefficients for the actual distributions of "
        "the deflection velocity and the deflection, fitted to a separate training grid, "
        "`docs/make_closure_fit.py`); with the Taylor spring as a check. Entries: linearized / "
        "Monte Carlo − 1 in %, and the Monte Carlo standard error of each response in the "
        "header row of the design.\n"
    )

    summary = {(c, s): {n: [] for n in (*RESPONSES, "mean")} for c, s in CLOSURES}
    se = {}
    print("| # | design | response: | " + " | ".join(SHORT.values()) + " | mean defl. |")
    print("|---|---|---|" + "---|" * (len(RESPONSES) + 1))
    for i, (r, p, ok) in enumerate(zip(rows, preds, valid)):
        inp = r["inputs"]
        text = (f"{inp['road_class']}, {inp['speed']:.0f} m/s, R {inp['hydraulic_damping']:.3g}, "
                 f"Ff {inp['friction_force']:.0f} N, V0 {1e3 * inp['gas_volume']:.2f} L"
                 + ("" if ok else " *lift*"))  # fmt: skip
        ses = " | ".join(f"±{100 * r['rms_stderr'][n] / r['rms'][n]:.2f}" for n in RESPONSES)
        mse = 100 * r["mean_deflection_stderr"] / abs(r["mean_deflection"])
        print(f"| {i} | {text} | Monte Carlo SE | {ses} | ±{mse:.2f} |")
        for key in CLOSURES:
            res = p[key]
            name = label(key)
            if isinstance(res, str):
                print(f"| | | {name} | {res} |" + " |" * len(RESPONSES))
                continue
            errs = [100 * (res.rms[n] / r["rms"][n] - 1) for n in RESPONSES]
            merr = 100 * (res.mean_deflection / r["mean_deflection"] - 1)
            if ok:
                for n, e in zip(RESPONSES, errs):
                    summary[key][n].append((i, e))
                summary[key]["mean"].append((i, merr))
                se[i] = {n: 100 * r["rms_stderr"][n] / r["rms"][n] for n in RESPONSES}
            print(f"| | | {name} | " + " | ".join(f"{e:+.2f}" for e in errs) + f" | {merr:+.1f} |")

    print(f"\n## Worst errors on the {sum(valid)} designs with the tire on the road\n")
    print("| closure | " + " | ".join(SHORT.values()) + " | mean defl. |")
    print("|---|" + "---|" * (len(RESPONSES) + 1))
    worst = {}
    for key in CLOSURES:
        w = {n: max(abs(e) for _, e in v) for n, v in summary[key].items() if v}
        worst[key] = w
        name = label(key)
        print(f"| {name} | " + " | ".join(f"{w[n]:.2f} %" for n in RESPONSES)
              + f" | {w['mean']:.1f} % |")  # fmt: skip
    ng = worst[SHIPPED["non-gaussian"]]
    met_rms = all(ng[n] <= 2.0 for n in RESPONSES)
    met_mean = ng["mean"] <= 5.0
    failing = [SHORT[n] for n in RESPONSES if ng[n] > 2.0]
    print()
    if met_rms and met_mean:
        print("**The goal of issue 8 is met on this grid**: every RMS of the non-Gaussian closure "
              "within 2 % of the Monte Carlo and the mean deflection within 5 %.")  # fmt: skip
    else:
        print("**The goal of issue 8 (every RMS within 2 %, the mean deflection within 5 %) is "
              "not met everywhere**: the non-Gaussian closure exceeds it for "
              + ", ".join(failing + ([] if met_mean else ["the mean deflection"]))
              + ".")  # fmt: skip
        misses = [(i, n, e) for n in RESPONSES for i, e in summary[SHIPPED["non-gaussian"]][n]
                  if abs(e) > 2.0]  # fmt: skip
        misses += [(i, "mean", e) for i, e in summary[SHIPPED["non-gaussian"]]["mean"]
                   if abs(e) > 5.0]  # fmt: skip
        designs = sorted({i for i, _, _ in misses})
        print(f"It is met on {sum(valid) - len(designs)} of the {sum(valid)} designs; the misses: "
              + "; ".join(f"design {i} {SHORT.get(n, 'mean defl.')} {e:+.2f} % (standard error "
                          f"{se[i][n] if n in se[i] else float('nan'):.2f} %)"
                          for i, n, e in misses) + ".")  # fmt: skip
    better, worse, total = comparison(summary, se)
    print(f"\nAgainst the paper's closure, on the {sum(valid)} designs with the tire on the road "
          f"and the five RMS responses: the non-Gaussian closure is closer to the Monte Carlo "
          f"in {better} of {total} cases, and farther by more than two standard errors in "
          f"{len(worse)}" + (": " + ", ".join(worse) if worse else "") + ".")  # fmt: skip
    g = worst[("gaussian", "taylor")]
    kurt = [(r["moments"]["velocity_kurtosis"], r["inputs"]["friction_force"])
            for r, ok in zip(rows, valid) if ok]  # fmt: skip
    flat = [k for k, _ in kurt if k < 3.0]
    peaked = [(k, f) for k, f in kurt if k >= 3.0]
    tail = ""
    if peaked:
        tail = (f"; the other {len(peaked)}, kurtosis up to {max(k for k, _ in peaked):.2f}, have "
                f"Coulomb friction of {min(f for _, f in peaked):.0f} N or more, which piles the "
                "velocity up near zero")  # fmt: skip
    print(
        f"\nThe Gaussian method's deflection and velocity errors (up to "
        f"{g['suspension_deflection']:.1f} % and {g['suspension_velocity']:.1f} %) come from its "
        "assumption of a Gaussian deflection velocity. The simulated velocity is flatter than "
        f"Gaussian on {len(flat)} of the {len(kurt)} designs (kurtosis {min(flat):.2f} to "
        f"{max(flat):.2f}){tail}. Where it is flatter, E|ż2|³ is smaller than the Gaussian "
        "value that sets λ2, and the linear system is overdamped. The full gas law moves the "
        "Gaussian closure's predictions by little: the spring is not the cause of that error.\n"
    )
    print("The accuracy the code claims (`suspension_tf.validity.DOCUMENTED_ACCURACY`, used by "
          "`simulate`'s `prediction-disagrees` warning) against these worst errors:\n")  # fmt: skip
    print("| closure | " + " | ".join(SHORT.values()) + " |")
    print("|---|" + "---|" * len(RESPONSES))
    for closure, key in SHIPPED.items():
        acc = DOCUMENTED_ACCURACY[closure]
        w = worst[key]
        cells = [f"±{100 * acc[n]:g} % ({'holds' if w[n] <= 100 * acc[n] else 'VIOLATED'})"
                 for n in RESPONSES]  # fmt: skip
        print(f"| {closure} | " + " | ".join(cells) + " |")
    print("\nThe closures tried on the way to the shipped one, and what each achieved: "
          "[closure-candidates.md](closure-candidates.md).")  # fmt: skip


if __name__ == "__main__":
    main()
