"""Regenerate docs/derived-closure.md: the quarter car's derived closure against Monte Carlo.

Run:  python docs/make_derived_closure.py > docs/derived-closure.md     (the quasi-moment
      series, the default: about a minute)
      python docs/make_derived_closure.py --method maximum-entropy \
          > docs/derived-closure-maximum-entropy.md                      (about 40 minutes)

:func:`suspension_tf.linearization.derived_closure` (its defaults for the method) on every design of
the stored Monte Carlo sets: the development grid (docs/validation_grid.json, the paper's
bilateral tire), the paper's truck with either tire on classes D–E (docs/tire_validation.json),
the lift-off development grid (docs/liftoff_grid.json: unilateral tires that leave the road)
and the test grid (docs/test_grid.json, every tire unilateral, drawn once and never used to
choose anything). Each row gives the closure's error against Monte Carlo, and the worst RMS
error of the paper's Gaussian linearization beside it; the cost is the closure's time over the
Gaussian linearization's on the same design, in the same run.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import pathlib
import sys
import time
import warnings

import numpy as np

import suspension_tf as st
from suspension_tf.linearization import derived_closure, quarter_car_closure
from suspension_tf.linearization.quarter_car_closure import (
    DEFAULT_ORDER,
    GRID_LED_ORDER,
    TIRE_DEGREE,
    derived_columns,
    not_settled,
)
from suspension_tf.linearization.validity import THRESHOLDS
from suspension_tf.simulation.monte_carlo import time_history

DOCS = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS))
from make_strut_validation import suspension_of as strut_of  # noqa: E402
from make_test_grid import road_of, suspension_of  # noqa: E402

RMS = ("body_acceleration", "suspension_deflection", "suspension_velocity", "tire_deflection",
       "relative_dynamic_load")  # fmt: skip
PAPER = st.HydropneumaticSuspension.paper()
METHOD = "quasi-moment"  # set by --method
SHORT = ("acc", "z2", "ż2", "tire", "load")


def _load(name):
    return json.loads((DOCS / name).read_text(encoding="utf-8"))


def development():
    for i, d in enumerate(_load("validation_grid.json")["designs"]):
        if d.get("status", "ok") != "ok":
            continue
        inp = d["inputs"]
        s = st.HydropneumaticSuspension.paper(
            **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
        )
        road = st.ISO8608Road(inp["road_class"], speed=inp["speed"])
        yield f"{i}: {inp['road_class']} {inp['speed']:g} m/s", s, road, d


def paper_truck():
    for d in _load("tire_validation.json")["designs"]:
        s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact=d["tire_contact"])
        road = st.ISO8608Road(d["road_class"], speed=d["speed"])
        mean = {"mean_deflection": d["mean"]["suspension_deflection"],
                "mean_deflection_stderr": d["mean_stderr"]["suspension_deflection"]}  # fmt: skip
        label = f"{d['road_class']} {d['speed']:g} m/s {d['tire_contact']}"
        yield label, s, road, {**d, **mean}


def _drawn_grid(name):
    """(label, suspension, road, Monte Carlo record) of each design of a drawn grid file."""
    for i, d in enumerate(_load(name)["designs"]):
        label = f"{i}: {d['kind']}, {d['road_class']} {d['speed']:.0f} m/s"
        yield label, suspension_of(d), road_of(d), d


def liftoff_grid():
    return _drawn_grid("liftoff_grid.json")


def real_struts():
    """The paper's truck at 20 m/s with an asymmetric orifice or bump stops
    (docs/strut_validation.json, made by docs/make_strut_validation.py; bilateral tire)."""
    for d in _load("strut_validation.json")["designs"]:
        if d["kind"] == "asymmetric":
            label = f"Rr/Rc {d['ratio']:g}, {d['road_class']}"
        else:
            label = f"stops at {d['clearance_sigmas']:g} σz, {d['road_class']}"
        yield label, strut_of(d), st.ISO8608Road(d["road_class"], speed=20.0), d


def test_grid():
    return _drawn_grid("test_grid.json")


REPLICATES = tuple(f"test_grid_{seed}.json" for seed in range(7001, 7011))
"""The test grid's draw from ten other seeds (``docs/make_test_grid.py --seed``): 7001 and
7002 drawn before the grid-led series and the coarser reference rules, 7003-7010 after the
last change to the closure's results; all only measured, never used to choose."""


def replicates():
    """The test grid's draw repeated from other seeds: like the test grid, never used to choose
    anything. Their spread against the test grid's counts is what a new draw of designs can be
    expected to give."""
    heading("Replicate test grids (the same draw, other seeds)", "replicates")
    print("`docs/make_test_grid.py --seed N` draws and simulates designs exactly as the test "
          "grid was (seed 2026), from another seed. Seeds 7001 and 7002 were drawn before the "
          "grid-led series and the coarser reference rules, seeds 7003-7010 after the last "
          "change to the closure's results; all are only measured. Each table is read like the "
          "test grid's.\n")  # fmt: skip
    counts = []
    for name in REPLICATES:
        data = _load(name)
        rows = [measure(*d) for d in _drawn_grid(name)]
        table(f"Replicate, seed {data['seed']} (docs/{name})", rows)
        counts.append((f"seed {data['seed']}", rows))
    print("### The test grid and its replicates side by side\n")
    print("| grid | designs | solved | meet the bar | on the road ≥ 99 %: meet / designs | "
          "off the road > 1 %: solved / meet / designs |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    together = [r for _, rows in counts for r in rows]
    for label, rows in [("seed 2026 (the test grid)", [measure(*d) for d in test_grid()]),
                        *counts, (f"the {len(counts)} replicates together", together)]:  # fmt: skip
        off = [r for r in rows if r["lift_mc"] > 0.01]
        on = [r for r in rows if r["lift_mc"] <= 0.01]
        print(f"| {label} | {len(rows)} | {sum('error' not in r for r in rows)} | "
              f"{sum(r.get('meets', False) for r in rows)} | "
              f"{sum(r.get('meets', False) for r in on)} / {len(on)} | "
              f"{sum('error' not in r for r in off)} / {sum(r.get('meets', False) for r in off)}"
              f" / {len(off)} |")  # fmt: skip
    print()


def _timed(fn):
    t0 = time.perf_counter()
    try:
        return fn(), time.perf_counter() - t0
    except st.SuspensionTFError as err:
        return err, time.perf_counter() - t0


def measure(label, s, road, mc):
    """One row's numbers: the closure's errors (or its error message), the Gaussian's worst."""
    gauss, t_gauss = _timed(lambda: st.linearize(s, road))
    res, t_closure = _timed(lambda: derived_closure(s, road, method=METHOD))
    row = {
        "label": label,
        "lift_mc": mc.get("lift_off_fraction", 0.0),
        "unilateral": s.tire_contact == "unilateral",
        "ratio": t_closure / t_gauss if not isinstance(gauss, Exception) else np.nan,
    }
    if not isinstance(gauss, Exception):
        row["gauss_worst"] = max(abs(gauss.rms[n] / mc["rms"][n] - 1.0) for n in RMS)
    if isinstance(res, Exception):
        row["error"] = f"{type(res).__name__}: {str(res).split(' - ')[0][:90]}"
        return row
    row["errors"] = [res.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
    row["mean"] = res.mean_deflection / mc["mean_deflection"] - 1.0
    row["mean_se"] = (res.mean_deflection - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
    row["family"], row["lift"] = res.family, res.lift_off_fraction
    row["change"] = res.largest_order_change
    row["flag"] = res.order_change is not None and not_settled(
        res.largest_order_change, res.mean_change, res.rms["suspension_deflection"])  # fmt: skip
    row["meets"] = max(abs(e) for e in row["errors"]) < 0.02 and (
        abs(row["mean"]) < 0.05 or abs(row["mean_se"]) < 3.0
    )
    if METHOD == "quasi-moment":  # what closure="non-gaussian" warns of (not timed)
        try:
            lin = st.linearize(s, road, closure="non-gaussian")
        except st.SuspensionTFError as err:  # the product refuses what the closure returned
            return {k: v for k, v in row.items() if k in ("label", "lift_mc", "unilateral",
                                                          "ratio", "gauss_worst")} | {
                "error": f"{type(err).__name__}: {str(err).split(' - ')[0][:90]}"}  # fmt: skip
        row["warned"] = [w.code for w in lin.warnings]
    return row


def _pct(x):
    return f"{100.0 * x:+.2f}"


def heading(title, section=None):
    """A section's heading, with the name that messages and docs cite it by (and that this
    script takes to make it alone); a part of a section has none."""
    print(f"## {title}" + ("" if section is None else f" (section `{section}`)") + "\n")


def table(title, rows, section=None):
    heading(title, section)
    print("| design | family | " + " | ".join(f"{s} %" for s in SHORT) + " | mean % (SE) | "
          "off road: closure / MC | order change % | Gaussian's worst RMS % | "
          "cost × Gaussian |")  # fmt: skip
    print("|---" * 12 + "|")
    for r in rows:
        gauss = f"{100 * r['gauss_worst']:.1f}" if "gauss_worst" in r else "–"
        cost = f"{r['ratio']:.0f}" if np.isfinite(r["ratio"]) else "–"
        if "error" in r:
            print(f"| {r['label']} | {r['error']} |" + " |" * 7 + f" {gauss} | {cost} |")
            continue
        errs = " | ".join(_pct(e) for e in r["errors"])
        change = "–" if r["change"] is None else f"{100 * r['change']:.2f}" + " !" * r["flag"]
        print(f"| {r['label']} | {r['family']} | {errs} | {_pct(r['mean'])} ({r['mean_se']:+.1f}) "
              f"| {r['lift']:.2g} / {r['lift_mc']:.2g} | {change} | {gauss} | {cost} |")  # fmt: skip
    solved = [r for r in rows if "error" not in r]
    meets = sum(r["meets"] for r in solved)
    ratios = [r["ratio"] for r in rows if np.isfinite(r["ratio"])]
    print(f"\n{len(solved)} of {len(rows)} designs solved; {meets} of {len(rows)} meet the bar (every "
          "RMS within 2 %, the mean within 5 % or 3 standard errors); median cost "
          f"{np.median(ratios):.0f} × the Gaussian linearization.\n")  # fmt: skip
    if solved:
        worst = [max(abs(e) for e in r["errors"]) for r in solved]
        changes = [r["change"] for r in solved if r["change"] is not None]
        span = (f"; the order change {100 * min(changes):.2f}–{100 * max(changes):.2f} %"
                if changes else "")  # fmt: skip
        print(f"Over the solved designs: the worst RMS error {100 * min(worst):.2f}–"
              f"{100 * max(worst):.2f} %{span}.\n")  # fmt: skip
    if any(r["change"] is not None for r in solved):
        miss = [r for r in solved if not r["meets"]]
        met = [r for r in solved if r["meets"]]
        print(f"The `derived-order-change` warning (marked !: an RMS value moved more than 2 % "
              "from the series' order below (6, or 4 where 6 has no solution; 12 for the "
              "grid-led series) to its last, or "
              "the mean more than 2 % of the "
              f"deflection's RMS) flags {sum(r['flag'] for r in miss)} of the {len(miss)} "
              f"solved designs that miss the bar, and {sum(r['flag'] for r in met)} of the "
              f"{len(met)} that meet it.\n")  # fmt: skip
    if any("warned" in r for r in solved):
        _warned_summary([r for r in solved if not r["meets"]], [r for r in solved if r["meets"]])
    off = [r for r in rows if r["unilateral"] and r["lift_mc"] > 0.01]
    if off:
        good = sum(r.get("meets", False) for r in off)
        on = [r for r in rows if r not in off]
        print(f"Unilateral tires off the road more than 1 % of the time (Monte Carlo): "
              f"{len(off)} designs, "
              f"{sum('error' not in r for r in off)} solved, {good} meet the bar. The others "
              f"(on the road at least 99 % of the time, or a bilateral tire): {len(on)} designs, "
              f"{sum('error' not in r for r in on)} solved, "
              f"{sum(r.get('meets', False) for r in on)} meet the bar.\n")  # fmt: skip
    lifting = [r for r in rows if r["unilateral"] and r["lift_mc"] > 0.001]
    if lifting:
        got = [r for r in lifting if "error" not in r]
        close = sum(abs(r["lift"] / r["lift_mc"] - 1.0) < 0.2 for r in got)
        print(f"Off the road more than 0.1 % of the time (Monte Carlo): {len(lifting)} designs, "
              f"{len(got)} solved, {sum(r['meets'] for r in got)} meet the bar; the closure's "
              f"time off the road within 20 % of Monte Carlo's on {close} of the {len(got)} "
              "solved.\n")  # fmt: skip


def _warned_summary(miss, met):
    """How many misses and meets any validity warning of closure="non-gaussian" flags."""
    codes = {}
    for r in miss:
        for c in set(r["warned"]):
            codes[c] = codes.get(c, 0) + 1
    listed = ", ".join(f"`{c}` {n}" for c, n in sorted(codes.items(), key=lambda x: (-x[1], x[0])))
    print(f"Any validity warning of `linearize(..., closure=\"non-gaussian\")` fires on "
          f"{sum(bool(r['warned']) for r in miss)} of the {len(miss)} solved designs that miss "
          f"the bar{f' ({listed})' if listed else ''}, and on "
          f"{sum(bool(r['warned']) for r in met)} of the {len(met)} that meet it.\n")  # fmt: skip


def quadrature():
    """The paper's truck with its quadrature varied: bilateral (two grid states) and
    unilateral on class E (the tire deflection on the grid too)."""
    heading("The quadrature varied (the paper's truck)", "quadrature")
    print("Errors against Monte Carlo (the tables above). " + QUADRATURE_NOTE[METHOD] + "\n")
    print("| road | quadrature | family | " + " | ".join(f"{s} %" for s in SHORT) + " | off road: "
          "closure / MC |")  # fmt: skip
    print("|---" * 9 + "|")
    mc = {(d["road_class"], d["speed"], d["tire_contact"]): d
          for d in _load("tire_validation.json")["designs"]}  # fmt: skip
    cases = [(c, v, "bilateral", QUADRATURES[METHOD]) for c, v in (("D", 10.0), ("D", 20.0))]
    cases += [(c, v, "unilateral", UNILATERAL_QUADRATURES.get(METHOD, ()))
              for c, v in (("E", 10.0), ("E", 20.0))]  # fmt: skip
    for road_class, speed, contact, variants in cases:
        road = st.ISO8608Road(road_class, speed=speed)
        s = dataclasses.replace(PAPER, tire_contact=contact)
        ref = mc[(road_class, speed, contact)]
        for label, kw in variants:
            # the series' own order (not led), unless the variant sets one
            fixed = {"order": 8, **kw} if METHOD == "quasi-moment" else kw

            def solve(fixed=fixed, road=road, s=s):
                return derived_closure(s, road, method=METHOD, **fixed)

            res, _ = _timed(solve)
            where = f"{road_class} {speed:g} m/s {contact}"
            if isinstance(res, Exception):
                msg = f"{type(res).__name__}: {str(res)[:80]}"
                print(f"| {where} | {label} | {msg} |" + " |" * 6)
                continue
            errs = " | ".join(_pct(res.rms[n] / ref["rms"][n] - 1.0) for n in RMS)
            lift = f"{res.lift_off_fraction:.2g} / {ref.get('lift_off_fraction', 0.0):.2g}"
            print(f"| {where} | {label} | {res.family} | {errs} | {lift} |")
    print()


DEGREES = (("tire 2", {"tire_degree": 2}), ("tire 4 (default)", {}),
           ("tire 6", {"tire_degree": 6}), ("every Hermite state 4", "all"))  # fmt: skip


@contextlib.contextmanager
def _every_hermite_state(degree):
    """The series with every Hermite state (not only the tire deflection) to ``degree``: the
    truncation ``derived_closure`` does not offer, for this comparison only."""
    series = quarter_car_closure.quasi_moment_closure

    def wider(*args, **kw):
        return series(*args, **dict(kw, hermite_degree=min(degree, kw["order"]),
                                    lead_degree=None))  # fmt: skip

    quarter_car_closure.quasi_moment_closure = wider
    try:
        yield
    finally:
        quarter_car_closure.quasi_moment_closure = series


@contextlib.contextmanager
def _uniform_rule():
    """The series with the grid's uniform trapezoid rule in every state (no split at the
    strut's kinks): the rule before the split, for this comparison only."""
    breaks = quarter_car_closure._breaks
    quarter_car_closure._breaks = lambda strut, k: None
    try:
        yield
    finally:
        quarter_car_closure._breaks = breaks


@contextlib.contextmanager
def _saturated_friction(eps):
    """The strut's friction as the Monte Carlo's sat(ż2/ε), the grid split at ±ε and 0."""
    from suspension_tf.model.strut import Strut

    damper, breaks = Strut.damper_force, quarter_car_closure._breaks

    def saturated(self, velocity):
        v = np.asarray(velocity, dtype=float)
        f = np.where(v > 0, self.compression_coefficient, self.rebound_coefficient) * v * abs(v)
        return f + self.friction_force * np.clip(v / eps, -1.0, 1.0)

    def split(strut, k):
        return [breaks(strut, k)[0], [-eps, 0.0, eps]] + [[]] * (k - 2)

    Strut.damper_force, quarter_car_closure._breaks = saturated, split
    try:
        yield
    finally:
        Strut.damper_force, quarter_car_closure._breaks = damper, breaks


def _grid_lift_off(s, res):
    """The time off the road as the grid's rule integrates the indicator (first order across
    its oblique jump): what ``lift_off_fraction`` was before the closed form."""
    level = -(s.unsprung_mass + s.sprung_mass) * s.gravity / s.tire_stiffness
    return float(res.moments.expect_grid(lambda x: (x[:, 2] < level).astype(float)))


def breaks():
    """The grid's rule at the strut's kinks, and the time off the road in closed form."""
    heading("The grid's rule at the strut's kinks", "breaks")
    print(
        "A bump stop's contact is a kink of the force in z2 and the damper's change of law "
        "at ż2 = 0 (friction's jump, the orifice's branches) one in ż2. The uniform "
        "trapezoid rule is second order across a kink that falls between its nodes; split "
        "there into Gauss–Legendre panels (`suspension_tf.linearization.grid_rule`) the "
        "rule is high order again. The real struts with stops, each entry the body "
        "acceleration's and the mean deflection's errors against Monte Carlo (%):\n"
    )
    counts = (41, 81, 161)
    head = " | ".join(f"{rule} {n}" for rule in ("uniform", "split") for n in counts)
    print(f"| design | MC mean, mm | {head} |")
    print("|---|---|" + "---|" * (2 * len(counts)))
    spread = {"uniform": [], "split": []}
    for label, s, road, mc in real_struts():
        if "stops" not in label or mc["clearance_sigmas"] > 3:
            continue
        cells = []
        for rule in ("uniform", "split"):
            means = []
            for n in counts:
                with _uniform_rule() if rule == "uniform" else contextlib.nullcontext():
                    res = derived_closure(s, road, order=8, nodes=n)
                acc = res.rms["body_acceleration"] / mc["rms"]["body_acceleration"] - 1.0
                means.append(res.mean_deflection / mc["mean_deflection"] - 1.0)
                cells.append(f"{_pct(acc)} / {_pct(means[-1])}")
            spread[rule].append(100.0 * (max(means) - min(means)))
        print(f"| {label} | {1e3 * mc['mean_deflection']:.3f} | " + " | ".join(cells) + " |")
    print(
        f"\nThe mean deflection's spread over 41–161 nodes: uniform rule "
        f"{min(spread['uniform']):.2f}–{max(spread['uniform']):.2f} % of Monte Carlo's, split "
        f"{min(spread['split']):.2f}–{max(spread['split']):.2f} %.\n"
    )
    print(
        "The damper's law changes at ż2 = 0 too. The orifice's branches meet there with "
        "a continuous slope, but friction jumps, and on the uniform rule (a node on ż2 = 0, "
        "weighted with the jump's midpoint 0) its error is second order. Where friction "
        "dominates the damper (the development grid's class B designs with Ff > 500 N), the "
        "split rule moves the body acceleration up, and the uniform rule's moves towards it "
        "with more nodes: its lower value at 41 nodes was that quadrature error, which "
        "happened to sit closer to Monte Carlo. The reference is converged there: its "
        "friction is the saturation sat(ż2/ε) with ε = 2 Ff dt (1/m1 + 1/m2) "
        "(`suspension_tf.simulation.monte_carlo`), 4-10 % of σ_ż2 on these designs, and "
        "halving dt (and ε with it) changes its body acceleration by the column "
        "'MC dt check' (rms(dt) / rms(dt/2) − 1, docs/validation_grid.json). The series "
        "closed with that saturation instead of sign(ż2) (the last column, for this "
        "comparison only) moves much more: its smooth density crosses the band, while the "
        "car in Monte Carlo sticks, ż2 held at 0 with the friction force anywhere below Ff "
        "(the column 'stuck': the share of one 200 s run's samples inside the band, against "
        "a Gaussian's 2ε / (√(2π) σ_ż2)). "
        "A stuck strut is mass on ż2 = 0 that a smooth series cannot hold, and without it "
        "the friction's share of E[F²] is over-counted: the series' own error. Body "
        "acceleration's error against Monte Carlo (%):\n"
    )
    print(
        "| design | Ff, N | friction share | ε / σ_ż2 | stuck: MC / Gaussian | MC dt check | "
        "uniform 41 | uniform 161 | split 41 | split 41, sat(ż2/ε) |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    above, below, tails, stuck_max = [], [], [], 0.0
    limit = THRESHOLDS["derived-friction-stick"]
    for label, s, road, mc in development():
        inp = mc["inputs"]
        try:
            cols = derived_columns(s, road)
        except st.SuspensionTFError:
            continue
        share = cols["derived_friction_share"]
        acc = cols["body_acceleration"] / mc["rms"]["body_acceleration"] - 1.0
        if "derived-gas-tail" in cols["derived_warnings"]:  # the tail's error, not friction's
            tails.append(acc)
        else:
            (above if share > limit else below).append(acc)
        if inp["road_class"] != "B" or inp["friction_force"] <= 500.0:
            continue
        eps = max(1e-4, 2.0 * inp["friction_force"] * mc["dt"]
                  * (1.0 / inp["unsprung_mass"] + 1.0 / inp["sprung_mass"]))  # fmt: skip
        cells = []
        for rule, n in (("uniform", 41), ("uniform", 161), ("split", 41), ("sat", 41)):
            context = {"uniform": _uniform_rule, "split": contextlib.nullcontext,
                       "sat": lambda e=eps: _saturated_friction(e)}[rule]  # fmt: skip
            with context():
                res = derived_closure(s, road, order=8, nodes=n)
            cells.append(_pct(res.rms["body_acceleration"] / mc["rms"]["body_acceleration"] - 1))
        ratio = eps / mc["rms"]["suspension_velocity"]
        check = _pct(mc["dt_check"]["body_acceleration"])
        v = time_history(s, road, duration=200.0, dt=mc["dt"]).suspension_velocity
        stuck_max = max(stuck_max, float(np.mean(np.abs(v) < eps)))
        stuck = f"{np.mean(np.abs(v) < eps):.3f} / {2 * eps / math.sqrt(2 * math.pi) / v.std():.3f}"
        print(f"| {label} | {inp['friction_force']:.0f} | {share:.3f} | {ratio:.3f} | {stuck} | "
              f"{check} | " + " | ".join(cells) + " |")  # fmt: skip
    print(
        f"\nThe friction share is √(2/π) Ff/σ_ż2 over the closure's equivalent damping "
        f"(`derived-friction-stick` beyond {limit:g}). Over the solved development designs "
        f"beyond {limit:g} ({len(above)}), the body acceleration's error is "
        f"{_pct(min(above))} to {_pct(max(above))} %; below it ({len(below)}), "
        f"{_pct(min(below))} to {_pct(max(below))} %"
        + (
            f" (beside {len(tails)} whose acceleration the series' tail toward the gas limit "
            f"carries, `derived-gas-tail`: {', '.join(_pct(a) for a in tails)} %)"
            if tails
            else ""
        )
        + f". The most stuck: {100 * stuck_max:.0f} % of the time."
    )
    print()
    print(
        "With three grid states the tire's clip is a kink (and the time off the road a "
        "jump) along zt, which is oblique to the grid's coordinates; the clip's terms in the "
        "moment equations, the time off the road and the transmitted load are therefore "
        "integrated along zt alone, by Stein's identity (`ridges` of quasi_moment_closure, "
        "`QuasiMomentResult.expect_linear`). The time off the road of the same solution, as "
        "the grid's rule integrates its indicator and in closed form:\n"
    )
    print("| design | Monte Carlo | grid 41 | grid 55 | closed form 41 | closed form 55 |")
    print("|---|---|---|---|---|---|")
    paper = [d for d in paper_truck() if d[0] == "D 30 m/s unilateral"]
    lifts = [d for i, d in enumerate(liftoff_grid()) if i in (5, 6, 27)]
    for label, s, road, mc in paper + lifts:
        grid, exact = [], []
        for n in (41, 55):
            res = derived_closure(s, road, order=8, nodes=n)
            grid.append(_grid_lift_off(s, res))
            exact.append(res.lift_off_fraction)
        cells = " | ".join(f"{v:.5f}" for v in grid + exact)
        print(f"| {label} | {mc['lift_off_fraction']:.5f} | {cells} |")
    print()


def _degree_errors(s, road, mc, options):
    if options == "all":
        with _every_hermite_state(4):
            res = derived_closure(s, road, order=8)
    else:
        res = derived_closure(s, road, order=8, **options)
    errs = [res.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
    return errs, res.mean_deflection / mc["mean_deflection"] - 1.0


def degree():
    """The series' degree in the Hermite states (the tire deflection, the body's velocity and
    the road, with two grid states) varied on the real struts and the paper's bilateral truck."""
    heading("The series' degree in the tire deflection (two grid states)", "degree")
    print("With the tire deflection off the grid, the series carries it to degree 4 (at most 2 "
          "of that in the body's velocity and the road, up to total degree 6) and the body's "
          "velocity and the road to degree 2 (`TIRE_DEGREE`). Each entry: the tire "
          "deflection's error, the worst of the five RMS errors, the mean deflection's error "
          "(%), against Monte Carlo. 'every Hermite state 4' raises the other two as well "
          "(all three to degree 4 together, any total degree: more terms).\n")  # fmt: skip
    print("| design | " + " | ".join(name for name, _ in DEGREES) + " |")
    print("|---" * (len(DEGREES) + 1) + "|")
    rows = [d for d in real_struts()] + [d for d in paper_truck()
                                         if d[1].tire_contact == "bilateral"]  # fmt: skip
    spread, low, default, contact = {True: [], False: []}, [], [], []
    for label, s, road, mc in rows:
        cells, errs = [], []
        for _, options in DEGREES:
            try:
                e, mean = _degree_errors(s, road, mc, options)
            except st.SuspensionTFError as err:
                cells.append(type(err).__name__)
                errs.append(None)
                continue
            errs.append((e, mean))
            cells.append(f"{_pct(e[3])} / {_pct(max(e, key=abs))} / {_pct(mean)}")
        print(f"| {label} | " + " | ".join(cells) + " |")
        near = mc.get("clearance_sigmas", np.inf) <= 2.0  # stops the strut often reaches
        if all(x is not None for x in errs[1:]):
            spread[near].append(max(abs(a - b) for a, b in zip(errs[1][0], errs[3][0])))
        if errs[0] is not None and not near:
            low.append(errs[0][0][3])
        if errs[1] is not None and not near:
            default.append(errs[1][0][3])
        if near:
            contact.append(mc["events"]["bump_stop_contact_fraction"])
    far, near = spread[False], spread[True]
    print(f"\nWithout the stops at 1.5 and 2 σz ({len(far)} designs), the tire deflection's "
          f"RMS error at degree 2 ranges {100 * min(low):+.2f} to {100 * max(low):+.2f} %, at "
          f"degree 4 {100 * min(default):+.2f} to {100 * max(default):+.2f} %, and "
          f"the default and 'every Hermite state 4' differ by at most {100 * max(far):.2f} % "
          f"in any RMS value (median {100 * np.median(far):.2f} %): the series has converged "
          f"in these degrees. With the stops at 1.5 and 2 σz ({len(near)} designs, on the "
          f"stops {100 * min(contact):.0f}-{100 * max(contact):.0f} % of the time in Monte "
          f"Carlo) they differ by up to {100 * max(near):.2f} %: there it has not.\n")  # fmt: skip


def unsolved():
    """Order 6 against the paper's Gaussian linearization on the development designs where
    the default order 8 has no solution and order 6 has one (its error message says so)."""
    heading("Where order 8 has no solution (the development sets)", "unsolved")
    print("The development designs (the paper's truck, the lift-off grid) on which "
          "`derived_closure` raises at its default order 8 while order 6 solves (the error "
          "says so): order 6's errors against Monte Carlo, and the paper's Gaussian "
          "linearization's beside them, in %. The column `car`: whether `linearize` takes "
          "order 6 (`closure_order=6`, `--closure-order 6`), which needs a physical "
          "equivalent car (the strut force's regression on z2 and ż2 and the tire's stiffness "
          "> 0, the car stable, its variances positive); the error says which, having tried "
          "it.\n")  # fmt: skip
    print("| design | off road, MC | car | order 6: " + " | ".join(SHORT) + " | mean | "
          "Gaussian: " + " | ".join(SHORT) + " | mean |")  # fmt: skip
    print("|---" * (2 * len(SHORT) + 5) + "|")
    worst6, worstg, cars = [], [], 0
    for label, s, road, mc in [*paper_truck(), *liftoff_grid()]:
        try:
            derived_closure(s, road)
            continue
        except st.ConvergenceError as err:
            if "order 6 has a solution" not in str(err):
                continue
        except st.SuspensionTFError:
            continue
        r6, g = derived_closure(s, road, order=6), st.linearize(s, road)
        e6 = [r6.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
        eg = [g.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
        m6 = r6.mean_deflection / mc["mean_deflection"] - 1.0
        mg = g.mean_deflection / mc["mean_deflection"] - 1.0
        worst6.append(max(map(abs, e6)))
        worstg.append(max(map(abs, eg)))
        try:
            st.linearize(s, road, closure="non-gaussian", closure_order=6)
            car = "yes"
        except st.ConvergenceError:
            car = "no"
        cars += car == "yes"
        print(f"| {label} | {mc.get('lift_off_fraction', 0.0):.3f} | {car} | "
              + " | ".join(_pct(e) for e in e6) + f" | {_pct(m6)} | "
              + " | ".join(_pct(e) for e in eg) + f" | {_pct(mg)} |")  # fmt: skip
    if worst6:
        print(f"\nWorst RMS error per design: order 6 {100 * min(worst6):.1f}–"
              f"{100 * max(worst6):.1f} %, the Gaussian linearization "
              f"{100 * min(worstg):.1f}–{100 * max(worstg):.1f} %; every RMS within 2 % on "
              f"{sum(w < 0.02 for w in worst6)} of the {len(worst6)} at order 6; a physical "
              f"equivalent car at order 6 on {cars} of the {len(worst6)}.\n")  # fmt: skip


def orders():
    """The series' order varied on lift-off development design 5 (a passenger car on class D
    at 22 m/s, off the road 8 % of the time), and the shape of its Monte Carlo velocity."""
    label, s, road, mc = list(liftoff_grid())[ORDERS_DESIGN]
    heading(f"The order varied where the wheel leaves the road (lift-off design {label})", "orders")
    print("Monte Carlo mean deflection "
          f"{1e3 * mc['mean_deflection']:+.3f} ± {1e3 * mc['mean_deflection_stderr']:.3f} mm, "
          f"off the road {mc['lift_off_fraction']:.3g} of the time.\n")  # fmt: skip
    print("| order | " + " | ".join(f"{n} %" for n in SHORT) + " | mean, mm | off road |")
    print("|---" * 8 + "|")
    for order in (4, 6, 8, 10, 12):
        res, _ = _timed(lambda order=order: derived_closure(s, road, order=order))
        if isinstance(res, Exception):
            print(f"| {order} | {type(res).__name__}: {str(res)[:80]} |" + " |" * 6)
            continue
        errs = " | ".join(_pct(res.rms[n] / mc["rms"][n] - 1.0) for n in RMS)
        print(f"| {order} | {errs} | {1e3 * res.mean_deflection:+.3f} | "
              f"{res.lift_off_fraction:.3g} |")  # fmt: skip
    from suspension_tf.simulation import time_history

    runs = [time_history(s, road, duration=200.0, dt=mc["dt"], run=r, seed=ORDERS_SEED)
            for r in range(4)]  # fmt: skip
    x = np.concatenate([np.column_stack([h.suspension_deflection, h.suspension_velocity,
                                         h.tire_deflection]) for h in runs])  # fmt: skip
    v = x[:, 1]
    z = (v - v.mean()) / v.std()
    print(f"\nIts suspension velocity in Monte Carlo (4 runs × 200 s, seed {ORDERS_SEED}): "
          f"skewness {np.mean(z**3):+.3f}, kurtosis {np.mean(z**4):.2f} (a Gaussian's 3; "
          "a sine's 1.5).\n")  # fmt: skip
    flight_diagnostic(s, x)
    mixture_diagnostic(s, road, x)


def _order_row(s, road, mc, order):
    """(worst |RMS error|, mean error, meets the bar, largest order change, |mean change| over
    the deflection's RMS) of ``derived_closure`` at ``order``; None where it raises."""
    res, _ = _timed(lambda: derived_closure(s, road, order=order))
    if isinstance(res, Exception):
        return None
    worst = max(abs(res.rms[n] / mc["rms"][n] - 1.0) for n in RMS)
    mean = res.mean_deflection / mc["mean_deflection"] - 1.0
    se = (res.mean_deflection - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
    meets = worst < 0.02 and (abs(mean) < 0.05 or abs(se) < 3.0)
    mean_change = abs(res.mean_change) / res.rms["suspension_deflection"]
    return worst, mean, meets, max(res.largest_order_change, mean_change)


def order_ten():
    """Orders 8 and 10 side by side on the development sets (not the test grid), and the
    rule that takes order 10 where it solves and moved less from its order below than 8 did."""
    heading("Order 10 beside order 8 (the development sets)", "order10")
    print("`derived_closure(..., order=10)` (continued from orders 4, 6 and 8) against the "
          "default order 8, on every development design; the test grid is left out, as it is "
          "from every choice. 'Settling rule': order 10 where it solves and its largest change "
          "from its order below (any RMS value, or the mean over the deflection's RMS) is "
          "smaller than order 8's; order 8 otherwise. Medians over the designs that both "
          "orders solve.\n")  # fmt: skip
    print("| set | designs | solved: 8 / 10 | meet the bar: 8 / 10 / settling rule | "
          "median worst RMS %: 8 / 10 | median abs mean %: 8 / 10 |")  # fmt: skip
    print("|---" * 6 + "|")
    sets = (("development grid", development), ("paper's truck", paper_truck),
            ("real struts", real_struts), ("lift-off grid", liftoff_grid))  # fmt: skip
    summary, medians = {}, {}
    for name, designs in sets:
        rows = [(_order_row(s, road, mc, 8), _order_row(s, road, mc, 10))
                for _, s, road, mc in designs()]  # fmt: skip
        both = [(a, b) for a, b in rows if a and b]
        rule = [b if (a and b and b[3] < a[3]) else a for a, b in rows]
        count = [sum(1 for r in col if r) for col in zip(*rows)]
        meet = [sum(1 for r in col if r and r[2]) for col in (*zip(*rows), rule)]
        med = [100 * np.median([r[i][k] if k == 0 else abs(r[i][k]) for r in both])
               for k in (0, 1) for i in (0, 1)]  # fmt: skip
        summary[name], medians[name] = meet, med
        print(f"| {name} | {len(rows)} | {count[0]} / {count[1]} | {meet[0]} / {meet[1]} / "
              f"{meet[2]} | {med[0]:.2f} / {med[1]:.2f} | {med[2]:.2f} / {med[3]:.2f} |")  # fmt: skip
    gains = [n for n, (m8, _, mrule) in summary.items() if mrule > m8]
    closer = [n for n, (r8, r10, a8, a10) in medians.items() if r10 < r8]
    mean_worse = [n for n, (r8, r10, a8, a10) in medians.items() if a10 > a8]
    print(f"\nOrder 10's median worst RMS error is smaller on {len(closer)} of the {len(sets)} "
          f"sets; its median mean error is larger on {len(mean_worse)} "
          f"({', '.join(mean_worse) or 'none'}). The settling rule meets the bar on more "
          f"designs than order 8 on {len(gains)} set(s) ({', '.join(gains) or 'none'}). Solved "
          "here counts what `derived_closure` returns; the tables above count what "
          "`linearize(..., closure=\"non-gaussian\")` accepts.\n")  # fmt: skip


def terminal_velocity(s, z2):
    """The extension velocity v < 0 (m/s) at which the strut's force vanishes at each
    deflection z2 (m): where its gas spring is balanced by the orifice (and friction), the
    velocity a wheel in free flight is held at (``HydropneumaticSuspension.terminal_velocity``)."""
    return s.terminal_velocity(z2)


def flight_diagnostic(s, x):
    """The velocity of the Monte Carlo samples of (z2, ż2, zt) in flight and in contact,
    against the terminal velocity the strut's force balance predicts."""
    m1, m2 = s.unsprung_mass, s.sprung_mass
    flight = s.tire_stiffness * x[:, 2] < -(m1 + m2) * s.gravity
    v, vt = x[:, 1], terminal_velocity(s, x[flight, 0])
    h = 1e-4 * np.abs(vt)
    slope = (s.strut.force(x[flight, 0], vt + h, m2 * s.gravity)
             - s.strut.force(x[flight, 0], vt - h, m2 * s.gravity)) / (2 * h)  # fmt: skip
    tau = (m1 * m2 / (m1 + m2)) / slope
    near = np.mean(np.abs(v[flight] / vt - 1.0) < FLIGHT_BAND)
    print("Why: in flight the tire carries nothing, both masses fall freely and the strut's "
          "force vanishes, its gas spring balanced by the orifice: the strut extends at the "
          "terminal velocity v_t where its force is zero at the current deflection, reached in "
          "m1 m2 / (m1 + m2) / (∂F/∂ż2) (the orifice's time constant). The Monte Carlo samples "
          "above, split by contact:\n")  # fmt: skip
    print("| samples | share | ż2 at 1 %, m/s | median | 99 % |")
    print("|---|---|---|---|---|")
    for name, pick in (("in flight", flight), ("in contact", ~flight)):
        q = np.percentile(v[pick], [1, 50, 99])
        print(f"| {name} | {np.mean(pick):.3f} | {q[0]:+.3f} | {q[1]:+.3f} | {q[2]:+.3f} |")
    print(f"\nThe terminal velocity at the flight samples' deflections: median {np.median(vt):+.3f}"
          f" m/s, reached in {1e3 * np.median(tau):.1f} ms (median); "
          f"{100 * near:.0f} % of the flight samples lie within {100 * FLIGHT_BAND:.0f} % of it. "
          "The density therefore has a ridge along ż2 = v_t(z2) that holds the flight's share of "
          "the mass, beside the contact's smooth hump: a Hermite series about one Gaussian "
          "smears it, and the mean force of the orifice with it.\n")  # fmt: skip


def flights():
    """Every lift-off development design: how much of its flight sits on the terminal-velocity
    ridge, from a short Monte Carlo of its own (FLIGHT_RUNS × FLIGHT_DURATION s, seed 0)."""
    heading("The flight on every lift-off development design", "flights")
    print(f"Monte Carlo of each design ({FLIGHT_RUNS} runs × {FLIGHT_DURATION:g} s, seed 0, its "
          "stored time step): the share of the time off the road; the share of those samples "
          f"whose ż2 lies within {100 * FLIGHT_BAND:.0f} % of the terminal velocity v_t(z2) (where "
          "the strut's whole force vanishes: the lift-off design 5 section above); the median "
          "v_t, the orifice's time constant m1 m2 / (m1 + m2) / (∂F/∂ż2) at it and the mean "
          "length of a flight; the velocity's RMS; the damper's mean force (orifice and "
          "friction: the strut's force beyond its spring's), split into its shares in contact "
          "and in flight; the bar on the mean deflection (5 % of Monte Carlo's or 3 of its "
          "standard errors, the larger) as a force: times the spring's mean stiffness "
          "E[∂F/∂z2] over the samples (gas and stops), the error in the damper's mean force "
          "that moves the mean deflection by the bar, to first order; and the closure's error "
          "in the mean deflection (the lift-off table).\n")  # fmt: skip
    print("| design | off road | on the ridge | median v_t, m/s | time constant, ms | mean flight, "
          "ms | ż2 RMS, m/s | damper's mean force, N: in contact / in flight / whole | "
          "the mean's bar, N | closure's mean % |")  # fmt: skip
    print("|---" * 10 + "|")
    rows = [_flight_row(*d) for d in liftoff_grid()]
    on = [r["ratio"] for r in rows if r["share"] >= FLIGHT_RIDGE]
    off = [r["ratio"] for r in rows if r["share"] < FLIGHT_RIDGE]
    print(f"\nOn {len(on)} of the {len(rows)} designs at least {100 * FLIGHT_RIDGE:.0f} % of the "
          "flight samples lie on the ridge. Their time constant is at most "
          f"{max(on):.2f} of a mean flight; on the {len(off)} others it is "
          f"{min(off):.2f} to {max(off):.2f} of one: there a flight often ends before the strut "
          "gets to v_t. (The mean flight is the Monte Carlo's at its stored step; it shortens "
          "with the step, while the time off the road and the share on the ridge hardly move: "
          "docs/flight-projection.md, its paragraph on flight lengths.) A flight is short (the road's "
          "white-noise velocity makes the tire "
          "deflection cross the lift-off level in bursts), but the strut's extension is capped "
          "at v_t in contact too: the velocity's lowest percentile is close to it (the design 5 "
          "table above). The damper's mean force, which with the gas spring's curvature sets "
          "the mean deflection, has a share in flight that pulls (on the ridge the orifice "
          "holds the whole gas force) and a share in contact that, on most designs, pushes: "
          "where the two nearly cancel, the whole is a small difference of two large numbers.",
          end=" ")  # fmt: skip
    groups = (("more", [r for r in rows if abs(r["contact"] / r["whole"]) > CANCEL]),
              ("less", [r for r in rows if abs(r["contact"] / r["whole"]) <= CANCEL]))  # fmt: skip
    for name, group in groups:
        errs = [100 * r["error"] for r in group if r["error"] is not None]
        print(f"Where the share in contact is {name} than {CANCEL:g} times the whole "
              f"({len(group)} designs, {len(errs)} solved), the closure's mean deflection misses "
              f"by {min(errs):+.0f} to {max(errs):+.0f} %.", end=" ")  # fmt: skip
    print("The mean's error follows the cancellation: the series' error in the two shares, "
          "amplified by it.", end=" ")  # fmt: skip
    ratio = [100 * r["bar"] / abs(r["contact"]) for r in rows if r["contact"] != 0.0]
    near = [r for r in rows if abs(r["contact"] / r["whole"]) > CANCEL]
    tight = [100 * r["bar"] / abs(r["contact"]) for r in near]
    print(f"The bar on the mean asks the damper's mean force to within "
          f"{min(r['bar'] for r in rows):.1f}–{max(r['bar'] for r in rows):.0f} N, "
          f"{min(ratio):.2f}–{max(ratio):.1f} % of its share in contact; on the {len(near)} "
          f"designs where the shares nearly cancel, {min(tight):.2f}–{max(tight):.1f} % (median "
          f"{np.median(tight):.2f} %): a closure meets the mean there only if it gets the "
          "damper's force in contact and in flight each to about a per cent.", end=" ")  # fmt: skip
    big = [r["first_order"] for r in rows if r["error"] is not None and abs(r["error"]) > 0.2]
    close = [b for b in big if abs(b - 1.0) <= 0.3]
    print(f"That holds where the deflection's spread is right: E[F_spring] = −E[damper] in any "
          f"stationary density, so a closure's error ΔD in the damper's mean force is exactly "
          f"its error in the spring's mean force, which the mean's miss times the spring's mean "
          f"stiffness accounts for to first order, and the spread's miss times the spring's "
          f"curvature for the rest. Where the closure's mean misses by more than 20 % "
          f"({len(big)} designs), ΔD is {min(big):.2f}–{max(big):.2f} times the first term "
          f"(median {np.median(big):.2f}; within 30 % of it on {len(close)}).\n")  # fmt: skip


def orifice():
    """The lift-off development designs whose worst miss is the deflection's RMS while the
    wheel is on the road 98 % of the time: the same design with the bilateral tire, by a
    Monte Carlo of its own for either tire (ORIFICE_RUNS × ORIFICE_DURATION s, seed 2)."""
    from suspension_tf.simulation import time_history

    heading("The deflection's misses near the road: the tire is not the cause", "orifice")
    print("Order 8 (the series before the grid-led continuation, which meets the bar on these "
          "designs: section `led`).\n")  # fmt: skip
    chosen = []
    for label, s, road, mc in liftoff_grid():
        res, _ = _timed(lambda s=s, road=road: derived_closure(s, road, order=8))
        if isinstance(res, Exception) or mc["lift_off_fraction"] >= ORIFICE_LIFT:
            continue
        errs = {n: abs(res.rms[n] / mc["rms"][n] - 1.0) for n in RMS}
        if max(errs.values()) > 0.02 and max(errs, key=errs.get) == "suspension_deflection":
            chosen.append((label, s, road, mc))
    print(f"The lift-off development designs off the road less than {100 * ORIFICE_LIFT:g} % of "
          "the time whose closure misses the bar by the deflection's RMS, each with its own "
          "unilateral tire and with the paper's bilateral one, against a Monte Carlo of that "
          f"tire ({ORIFICE_RUNS} runs × {ORIFICE_DURATION:g} s, seed {ORIFICE_SEED}, the stored "
          "time step; ± the standard error over the runs). Errors in %.\n")  # fmt: skip
    print("| design | tire | MC z2 RMS, mm | MC ż2 kurtosis | closure: z2 | ż2 | mean | "
          "order change | Gaussian linearization: z2 |")  # fmt: skip
    print("|---" * 9 + "|")
    pairs = []
    for label, s0, road, mc in chosen:
        row = {}
        for contact in ("unilateral", "bilateral"):
            s = dataclasses.replace(s0, tire_contact=contact)
            runs = [time_history(s, road, duration=ORIFICE_DURATION, dt=mc["dt"], run=r,
                                 seed=ORIFICE_SEED) for r in range(ORIFICE_RUNS)]  # fmt: skip
            z = np.concatenate([h.suspension_deflection for h in runs])
            v = np.concatenate([h.suspension_velocity for h in runs])
            se = np.std([h.suspension_deflection.std() for h in runs]) / math.sqrt(len(runs))
            kurt = np.mean(((v - v.mean()) / v.std()) ** 4)
            res = derived_closure(s, road, order=8)
            gauss = st.linearize(s, road).rms["suspension_deflection"]
            row[contact] = res.rms["suspension_deflection"] / z.std() - 1.0
            row.setdefault("kurtosis", []).append(kurt)
            row.setdefault("gauss", []).append(100 * (gauss / z.std() - 1.0))
            print(f"| {label} | {contact} | {1e3 * z.std():.2f} ± {1e3 * se:.2f} | {kurt:.2f} | "
                  f"{_pct(row[contact])} | {_pct(res.rms['suspension_velocity'] / v.std() - 1)} "
                  f"| {_pct(res.mean_deflection / z.mean() - 1)} | "
                  f"{100 * res.largest_order_change:.2f} | {_pct(gauss / z.std() - 1)} |")  # fmt: skip
        pairs.append(row)
    moved = [100 * (r["bilateral"] - r["unilateral"]) for r in pairs]
    kurts = [k for r in pairs for k in r["kurtosis"]]
    gausses = [g for r in pairs for g in r["gauss"]]
    print(f"\nWith the bilateral tire the deflection's error moves by {min(moved):+.2f} to "
          f"{max(moved):+.2f} points on these {len(pairs)} designs: the tire's lift-off is not "
          "what the series misses there. The velocity's density is flat (kurtosis "
          f"{min(kurts):.2f}–{max(kurts):.2f} in Monte Carlo, a Gaussian's 3), the paper's "
          f"Gaussian linearization misses the deflection by {min(gausses):.0f} to "
          f"{max(gausses):.0f} %, and the series "
          "has not settled in its order (the order change beside it; `derived-order-change` "
          "warns): a strongly nonlinear strut, not the tire.\n")  # fmt: skip


OWN_RUNS = 64
OWN_DURATION = 200.0
OWN_SEED = 5
TAYLOR_DESIGNS = (("the paper's truck, B 20 m/s", {}, "B"), ("the paper's truck, C 20 m/s", {}, "C"),
                  ("the paper's truck, D 20 m/s", {}, "D"),
                  ("the paper's truck, E 20 m/s", {}, "E"),
                  ("V0 1.2 L, D 20 m/s", {"gas_volume": 1.2e-3}, "D"),
                  ("R 3.4e5 N·s²/m², D 20 m/s", {"hydraulic_damping": 3.4e5}, "D"),
                  ("Ff 500 N, C 20 m/s", {"friction_force": 500.0}, "C"))  # fmt: skip
DAMPED_DESIGNS = (("ct 1000 N·s/m, D 20 m/s", {"tire_damping": 1000.0}, "D"),
                  ("ct 3000 N·s/m, C 20 m/s", {"tire_damping": 3000.0}, "C"),
                  ("ct 3000 N·s/m, D 20 m/s", {"tire_damping": 3000.0}, "D"),
                  ("ct 3000 N·s/m, E 20 m/s", {"tire_damping": 3000.0}, "E"),
                  ("ct 8000 N·s/m, D 20 m/s", {"tire_damping": 8000.0}, "D"),
                  ("ct 3000 N·s/m, Ff 500 N, C 20 m/s",
                   {"tire_damping": 3000.0, "friction_force": 500.0}, "C"))  # fmt: skip


def _tabled_orifice(coefficient=1.7e5, top=1.5, rows=31):
    """The quadratic orifice R ż2|ż2| sampled on ``rows`` velocities over ±``top`` m/s."""
    v = np.linspace(-top, top, rows)
    return st.DamperTable(velocity=tuple(v), force=tuple(coefficient * v * np.abs(v)))


def _digressive(slope=6e4, knee=0.08, after=0.25, rebound=3.0):
    """A digressive damper (``slope`` N·s/m up to ``knee`` m/s, ``after`` of it beyond), its
    rebound side ``rebound`` times its compression side."""
    v = np.array([-1.5, -knee, 0.0, knee, 1.5])
    f = np.where(np.abs(v) <= knee, slope * v,
                 np.sign(v) * slope * (knee + after * (np.abs(v) - knee)))  # fmt: skip
    f = np.where(v < 0, rebound * f, f)
    return st.DamperTable(velocity=tuple(v), force=tuple(f))


DIGRESSIVE = (
    (2e4, 0.08, 0.5, 1.0),
    (3e4, 0.1, 0.3, 2.0),
    (2e4, 0.08, 0.25, 3.0),
    (6e4, 0.08, 0.25, 3.0),
)
"""(slope N·s/m, knee m/s, the slope's share beyond the knee, rebound/compression) of the
digressive tables measured."""
TABLE_DESIGNS = tuple(
    [(f"the orifice tabled (31 rows), {c} 20 m/s",
      {"hydraulic_damping": 0.0, "damper_table": _tabled_orifice()}, c) for c in "CE"]
    + [(f"digressive {p[0] / 1e3:g} kN·s/m to {p[1]:g} m/s, then ×{p[2]:g}, rebound ×{p[3]:g}, "
        f"{c} 20 m/s", {"hydraulic_damping": 0.0, "damper_table": _digressive(*p)}, c)
       for p in DIGRESSIVE for c in "CD"]
)  # fmt: skip


def _against_own_monte_carlo(designs, closure, paper, other, other_title, simulated="exact"):
    """Rows of the closure (``closure(s, road)``) against a Monte Carlo of the same car made
    here (OWN_RUNS × OWN_DURATION s, seed OWN_SEED, ``simulate(..., spring=simulated)``),
    beside ``paper(s, road)`` and ``other(s, road)`` against the same Monte Carlo; printed,
    with the numbers for the summary."""
    from suspension_tf.simulation import simulate

    print("| design | MC z2 RMS, mm | MC mean, mm | family | acc % | z2 % | ż2 % | tire % | "
          f"load % | mean % (SE) | paper's method: worst RMS %, mean % | {other_title}: "
          "worst RMS %, mean % |")  # fmt: skip
    print("|---" * 12 + "|")
    out = {"worst": [], "means": [], "paper_worst": [], "paper_means": [], "other_se": [],
           "meets": 0, "rows": []}  # fmt: skip
    for label, changes, cls in designs:
        s = st.HydropneumaticSuspension.paper(**changes)
        road = st.ISO8608Road(cls, speed=20.0)
        mc = simulate(s, road, spring=simulated, duration=OWN_DURATION, runs=OWN_RUNS,
                      seed=OWN_SEED)  # fmt: skip
        se = mc.mean_stderr["suspension_deflection"]

        def errors(res, mc=mc, se=se):
            errs = {n: res.rms[n] / mc.rms[n] - 1.0 for n in RMS}
            mean = res.mean_deflection
            return errs, mean / mc.mean_deflection - 1.0, (mean - mc.mean_deflection) / se

        def short(res):
            if isinstance(res, Exception):
                return f"{type(res).__name__}"
            errs, me, _ = errors(res)
            return f"{100 * max(map(abs, errs.values())):.2f}, {_pct(me)}"

        res, _ = _timed(lambda s=s, road=road: closure(s, road))
        ref, _ = _timed(lambda s=s, road=road: paper(s, road))
        alt, _ = _timed(lambda s=s, road=road: other(s, road))
        head = (f"| {label} | {1e3 * mc.rms['suspension_deflection']:.3f} | "
                f"{1e3 * mc.mean_deflection:+.3f} ± {1e3 * se:.3f} |")  # fmt: skip
        if isinstance(res, Exception):
            print(f"{head} {type(res).__name__}: {str(res)[:90]} | | | | | | | {short(ref)} | "
                  f"{short(alt)} |")  # fmt: skip
            out["rows"].append((label, None, False))
            continue
        errs, me, mse = errors(res)
        out["worst"].append(max(map(abs, errs.values())))
        out["means"].append(me)
        meets = out["worst"][-1] <= 0.02 and (abs(me) <= 0.05 or abs(mse) <= 3.0)
        out["meets"] += meets
        out["rows"].append((label, out["worst"][-1], meets))
        if not isinstance(ref, Exception):
            r_errs, r_me, _ = errors(ref)
            out["paper_worst"].append(max(map(abs, r_errs.values())))
            out["paper_means"].append(r_me)
        if not isinstance(alt, Exception):
            out["other_se"].append(abs(errors(alt)[2]))
        print(f"{head} {res.family} | " + " | ".join(_pct(errs[n]) for n in RMS)
              + f" | {_pct(me)} ({mse:+.1f}) | {short(ref)} | {short(alt)} |")  # fmt: skip
    return out


def _own_summary(out, count):
    return (f"The closure solves {len(out['worst'])} of {count} designs and meets the bar on "
            f"{out['meets']}: its worst RMS error {100 * min(out['worst']):.2f}–"
            f"{100 * max(out['worst']):.2f} %, its mean {_pct(min(out['means']))} to "
            f"{_pct(max(out['means']))} %. The paper's method on the same car: worst RMS error "
            f"{100 * min(out['paper_worst']):.1f}–{100 * max(out['paper_worst']):.1f} %, mean "
            f"{_pct(min(out['paper_means']))} to {_pct(max(out['paper_means']))} %.")  # fmt: skip


def taylor():
    """The paper's own model, its two-term Taylor spring: the closure with ``spring="taylor"``
    against a Monte Carlo of that car (``simulate(..., spring="taylor")``, made here)."""
    heading("The paper's own model: the two-term Taylor spring", "taylor")
    print("The paper linearizes the car with the Taylor spring k1 z2 + k2 z2² (Eq. 17). The "
          "derived closure takes that spring as the model's law (`spring=\"taylor\"`), and a "
          f"Monte Carlo of the same car ({OWN_RUNS} runs × {OWN_DURATION:g} s, seed "
          f"{OWN_SEED}, `simulate(..., spring=\"taylor\")`, made here; bilateral tire) is "
          "its reference. Beside it, the paper's method (the Gaussian linearization of the "
          "same spring) and the derived closure of the exact gas law, each against the same "
          "Monte Carlo. Errors in %; the mean's in standard errors too.\n")  # fmt: skip
    out = _against_own_monte_carlo(
        TAYLOR_DESIGNS, lambda s, road: derived_closure(s, road, spring="taylor"),
        lambda s, road: st.linearize(s, road, spring="taylor"),
        lambda s, road: derived_closure(s, road), "gas-law closure", simulated="taylor")  # fmt: skip
    print(f"\n{_own_summary(out, len(TAYLOR_DESIGNS))} The gas law's closure is "
          f"{min(out['other_se']):.1f}–{max(out['other_se']):.1f} standard errors from this "
          "car's mean: the two laws are two cars, and the closure follows the one it is given "
          "(`tests/test_derived_closure.py::test_the_taylor_spring_is_closed_as_its_own_model`)."
          "\n")  # fmt: skip


def damper_tables():
    """Damper tables (``DamperTable``: piecewise linear, extended with the end slopes) against
    their own Monte Carlo."""
    heading("Damper tables", "tables")
    print("A measured damper is a force–velocity table, piecewise linear; the grid's rule is "
          "split at its rows (the section `breaks`). The paper's truck with the orifice tabled "
          "(its law R ż2|ż2| on 31 rows over ±1.5 m/s) and with digressive dampers (a slope up "
          "to a knee velocity, a share of it beyond, the rebound side a multiple of the "
          "compression side: five rows over ±1.5 m/s), against "
          f"a Monte Carlo of each ({OWN_RUNS} runs × {OWN_DURATION:g} s, seed {OWN_SEED}, made "
          "here), beside the paper's method (the Gaussian linearization, Taylor spring) and "
          "the derived closure of the paper's own orifice (R = 1.7e5 N·s²/m², untabled). "
          "Errors in %; the mean's in standard errors too.\n")  # fmt: skip

    def orifice(s, road):
        return derived_closure(dataclasses.replace(s, damper_table=None, hydraulic_damping=1.7e5),
                               road)  # fmt: skip

    out = _against_own_monte_carlo(TABLE_DESIGNS, derived_closure, st.linearize, orifice,
                                   "the paper's orifice's closure")  # fmt: skip
    digressive = [row for row in out["rows"] if row[0].startswith("digressive")]
    solved = [row for row in digressive if row[1] is not None]
    print(f"\n{_own_summary(out, len(TABLE_DESIGNS))} On the {len(digressive)} digressive "
          f"tables it solves {len(solved)} and meets the bar on "
          f"{sum(row[2] for row in solved)}; where it has no solution it says so "
          "(`ConvergenceError`), and the Gaussian linearization is then the only one, with the "
          "errors of its column.\n")  # fmt: skip


def damped():
    """A damped tire (``tire_damping`` > 0, bilateral) against its own Monte Carlo."""
    heading("A damped tire", "damped")
    print("The tire's damping ct żt takes the road's white velocity straight to the wheel: a "
          "noise on ż2 in the closure's system (docs/theory.md, section 7). The paper's truck "
          f"with a damped tire against a Monte Carlo of it ({OWN_RUNS} runs × "
          f"{OWN_DURATION:g} s, seed {OWN_SEED}, made here; the tire's impulse ct Δzr exact), "
          "beside the paper's method (the Gaussian linearization, Taylor spring) and the "
          "derived closure of the same car with the undamped tire. Errors in %; the mean's in "
          "standard errors too; the relative dynamic load is the tire's elastic part.\n")  # fmt: skip

    def undamped(s, road):
        return derived_closure(dataclasses.replace(s, tire_damping=0.0), road)

    out = _against_own_monte_carlo(DAMPED_DESIGNS, derived_closure, st.linearize, undamped,
                                   "undamped tire's closure")  # fmt: skip
    print(f"\n{_own_summary(out, len(DAMPED_DESIGNS))} Tests: "
          "`tests/test_derived_closure.py::test_a_damped_tire_is_closed_against_its_monte_carlo`, "
          "`tests/test_derived_closure.py::"
          "test_with_linear_forces_a_damped_tire_closes_to_the_linear_cars_lyapunov`.\n")  # fmt: skip


STEP_FACTOR = 4
STEP_RUNS = 16
STEP_DURATION = 60.0
STEP_SEED = 11
STEP_LIFT = 1e-3


def timestep():
    """The Monte Carlo's own time step where the wheel leaves the road: each stored design at
    its dt against dt/STEP_FACTOR on the same road paths (``check_time_step``)."""
    from suspension_tf.simulation import check_time_step

    heading("The reference's time step where the wheel leaves the road", "timestep")
    designs = [(f"lift-off {label}", s, road, mc) for label, s, road, mc in liftoff_grid()]
    designs += [(f"test {label}", s, road, mc) for label, s, road, mc in test_grid()
                if mc["lift_off_fraction"] > STEP_LIFT]  # fmt: skip
    print(f"Every lift-off development design, and every test-grid design off the road more "
          f"than {100 * STEP_LIFT:g} % of the time in its Monte Carlo: {STEP_RUNS} runs × "
          f"{STEP_DURATION:g} s (seed {STEP_SEED}) at the stored time step dt and at "
          f"dt/{STEP_FACTOR}, on the same road paths (`check_time_step`, factor "
          f"{STEP_FACTOR}: the coarse run takes each road step from the fine run's draws), so "
          "their difference is the integrator's, nearly free of the road's noise. The mean "
          "deflection's difference is in % of the fine run's mean, ± the standard error of "
          "the paired per-run differences, and as a share of the bar on the mean (5 % of the "
          "stored Monte Carlo's mean or 3 of its standard errors, whichever is larger); the "
          "RMS difference is the largest of the five, rms(dt)/rms(dt/"
          f"{STEP_FACTOR}) − 1.\n")  # fmt: skip
    print(f"| design | dt, ms | off road: dt / dt/{STEP_FACTOR} | mean, mm: dt / dt/"
          f"{STEP_FACTOR} | mean difference, % (SE) | share of the bar | worst RMS "
          "difference, % |")  # fmt: skip
    print("|---" * 7 + "|")
    lifts, means, shares, worst = [], [], [], []
    for label, s, road, mc in designs:
        chk = check_time_step(s, road, dt=mc["dt"], duration=STEP_DURATION, runs=STEP_RUNS,
                              seed=STEP_SEED, factor=STEP_FACTOR)  # fmt: skip
        fine = chk.mean_deflection_fine
        bar = max(0.05 * abs(mc["mean_deflection"]), 3 * mc["mean_deflection_stderr"])
        rel = {n: chk.relative_difference[n] for n in RMS}
        name = max(rel, key=lambda n: abs(rel[n]))
        lifts.append(chk.lift_off_fraction / chk.lift_off_fraction_fine - 1.0)
        means.append(chk.mean_difference / abs(fine))
        shares.append(abs(chk.mean_difference) / bar)
        worst.append(abs(rel[name]))
        print(f"| {label} | {1e3 * mc['dt']:.3f} | {chk.lift_off_fraction:.4f} / "
              f"{chk.lift_off_fraction_fine:.4f} | {1e3 * chk.mean_deflection:+.4f} / "
              f"{1e3 * fine:+.4f} | {_pct(chk.mean_difference / abs(fine))} "
              f"({100 * chk.mean_difference_stderr / abs(fine):.2f}) | {shares[-1]:.3f} | "
              f"{_pct(rel[name])} ({SHORT[RMS.index(name)]}) |")  # fmt: skip
    print(f"\nOver these {len(designs)} designs, the time off the road at dt is "
          f"{_pct(min(lifts))} to {_pct(max(lifts))} % of that at dt/{STEP_FACTOR}; the mean "
          f"deflection {_pct(min(means))} to {_pct(max(means))} % (at most "
          f"{max(shares):.3f} of the bar on the mean); every RMS value within "
          f"{100 * max(worst):.2f} %. The stored references are converged in their step "
          "where the wheel leaves the road: what the closure misses there is its own.\n")  # fmt: skip


def _flight_row(label, s, road, mc):
    """One design's row of :func:`flights` (printed), and its numbers for the summary."""
    from suspension_tf.simulation import time_history

    runs = [time_history(s, road, duration=FLIGHT_DURATION, dt=mc["dt"], run=r, seed=0)
            for r in range(FLIGHT_RUNS)]  # fmt: skip
    m1, m2 = s.unsprung_mass, s.sprung_mass
    static = m2 * s.gravity
    flight = [s.tire_stiffness * h.tire_deflection < -(m1 + m2) * s.gravity for h in runs]
    starts = sum(int(np.sum(f[1:] & ~f[:-1]) + f[0]) for f in flight)
    z2 = np.concatenate([h.suspension_deflection for h in runs])
    v = np.concatenate([h.suspension_velocity for h in runs])
    fl = np.concatenate(flight)
    vt = terminal_velocity(s, z2[fl])
    share = float(np.mean(np.abs(v[fl] / vt - 1.0) < FLIGHT_BAND))
    h = 1e-4 * np.abs(vt)
    slope = (s.strut.force(z2[fl], vt + h, static)
             - s.strut.force(z2[fl], vt - h, static)) / (2 * h)  # fmt: skip
    with np.errstate(divide="ignore"):  # a flat force (friction's plateau): no time
        tau = np.median(m1 * m2 / (m1 + m2) / slope)
    mean_flight = np.sum(fl) * mc["dt"] / max(starts, 1)
    damper = s.strut.force(z2, v, static) - s.strut.force(z2, np.zeros_like(v), static)
    contact, airborne = damper[~fl].sum() / v.size, damper[fl].sum() / v.size
    # to first order a closure whose damper's mean force is off by ΔD puts the mean
    # deflection off by ΔD over the spring's mean stiffness: the bar on the mean, as a force
    dz = 1e-6
    rest = np.zeros_like(z2)
    stiffness = np.mean(s.strut.force(z2 + dz, rest, static)
                        - s.strut.force(z2 - dz, rest, static)) / (2 * dz)  # fmt: skip
    bar = stiffness * max(0.05 * abs(mc["mean_deflection"]), 3.0 * mc["mean_deflection_stderr"])
    res, _ = _timed(lambda: derived_closure(s, road))
    error = None if isinstance(res, Exception) else res.mean_deflection / mc["mean_deflection"] - 1
    first_order = None  # the closure's error in the damper's mean force over its prediction
    if error is not None:

        def damper_of(x):
            return (s.strut.force(x[:, 0], x[:, 1], static)
                    - s.strut.force(x[:, 0], np.zeros(len(x)), static))  # fmt: skip

        miss = float(res.moments.expect_grid(damper_of)) - (contact + airborne)
        first_order = miss / (-stiffness * (res.mean_deflection - mc["mean_deflection"]))
    print(f"| {label} | {np.mean(fl):.3f} | {share:.2f} | {np.median(vt):+.3f} | "
          f"{1e3 * tau:.1f} | {1e3 * mean_flight:.0f} | {v.std():.3f} | "
          f"{contact:+.0f} / {airborne:+.0f} / {contact + airborne:+.0f} | {bar:.1f} | "
          f"{'–' if error is None else _pct(error)} |")  # fmt: skip
    return {"share": share, "ratio": tau / mean_flight, "contact": contact,
            "whole": contact + airborne, "error": error, "bar": bar,
            "first_order": first_order}  # fmt: skip


FLIGHT_RUNS = 4
FLIGHT_DURATION = 50.0
FLIGHT_RIDGE = 0.85
CANCEL = 5.0


def mixture_diagnostic(s, road, x):
    """Can a Gaussian mixture carry this density? Mixtures of K components fitted by EM to
    the Monte Carlo samples of (z2, ż2, zt): a test of the family, not a closure (a closure
    must not see Monte Carlo), against the series' own values of what sets the mean."""
    static = s.sprung_mass * s.gravity

    def needs(e_vv, e_f, sd):
        return f"{1e3 * e_vv:.3f} | {e_f:+.1f} | {1e3 * sd:.2f} |"

    def sample_needs(y):
        f = s.strut.force(y[:, 0], y[:, 1], static)
        return needs(np.mean(y[:, 1] * np.abs(y[:, 1])), np.mean(f), y[:, 0].std())

    print("What sets the mean deflection: E[ż2 |ż2|] (the orifice's mean force over R), the "
          "strut's mean force beyond the static load (0 in any stationary state) and the "
          "deflection's RMS, evaluated under each density. The mixtures are fitted by EM to "
          f"every {MIXTURE_STRIDE}th Monte Carlo sample (seed {MIXTURE_SEED}) and integrated "
          f"by {MIXTURE_DRAWS} draws: they test whether that family can carry the density, "
          "and are not a closure (a closure must not see Monte Carlo).\n")  # fmt: skip
    print("| density | E[ż2 abs(ż2)], 10⁻³ m²/s² | E[F] − m2 g, N | z2 RMS, mm |")
    print("|---|---|---|---|")
    print(f"| Monte Carlo | {sample_needs(x)}")
    res = derived_closure(s, road, order=8)
    e = res.moments.expect_grid
    f_mean = e(lambda y: s.strut.force(y[:, 0], y[:, 1], static))
    e_vv = e(lambda y: y[:, 1] * np.abs(y[:, 1]))
    print(f"| the series, order {res.order} | "
          f"{needs(e_vv, f_mean, res.rms['suspension_deflection'])}")  # fmt: skip
    rng = np.random.default_rng(MIXTURE_SEED)
    data = x[::MIXTURE_STRIDE]
    for k in (1, 2, 3):
        w, mu, cov = _em(data, k, rng)
        pick = rng.choice(k, MIXTURE_DRAWS, p=w)
        draws = np.concatenate([rng.multivariate_normal(mu[j], cov[j], size=int(np.sum(pick == j)))
                                for j in range(k)])  # fmt: skip
        weights = ", ".join(f"{v:.2f}" for v in sorted(w, reverse=True))
        print(f"| mixture of {k} (weights {weights}) | {sample_needs(draws)}")
    print()


MIXTURE_STRIDE = 20
MIXTURE_SEED = 3
MIXTURE_DRAWS = 400_000


def _em(x, k, rng, iterations=200):
    """A k-component Gaussian mixture fitted to the rows of x by expectation-maximization,
    in standardized coordinates: (weights, means, covariances)."""
    loc, scale = x.mean(axis=0), x.std(axis=0)
    z = (x - loc) / scale
    n, p = z.shape
    w, mu, cov = np.full(k, 1.0 / k), z[rng.choice(n, k, replace=False)], np.array([np.eye(p)] * k)
    for _ in range(iterations):
        log = np.empty((n, k))
        for j in range(k):
            dz = z - mu[j]
            sol = np.linalg.solve(cov[j], dz.T).T
            log[:, j] = (np.log(w[j]) - 0.5 * np.sum(dz * sol, axis=1)
                         - 0.5 * np.linalg.slogdet(cov[j])[1])  # fmt: skip
        r = np.exp(log - log.max(axis=1, keepdims=True))
        r /= r.sum(axis=1, keepdims=True)
        nk = r.sum(axis=0)
        w, mu = nk / n, (r.T @ z) / nk[:, None]
        for j in range(k):
            dz = z - mu[j]
            cov[j] = (r[:, j, None] * dz).T @ dz / nk[j] + 1e-9 * np.eye(p)
    return w, loc + mu * scale, cov * np.outer(scale, scale)


ORDERS_DESIGN = 5
ORIFICE_LIFT = 0.02
ORIFICE_RUNS = 4
ORIFICE_DURATION = 100.0
ORIFICE_SEED = 2
FLIGHT_BAND = 0.1
ORDERS_SEED = 0


UNILATERAL_QUADRATURES = {
    "quasi-moment": (("27³ grid ± 7 sd", {}), ("41³ grid ± 7 sd", {"nodes": 41}),
                     ("55³ grid ± 7 sd", {"nodes": 55}),
                     ("55³ grid ± 8 sd", {"nodes": 55, "width": 8.0})),
}  # fmt: skip


QUADRATURES = {
    "quasi-moment": (("41² grid ± 7 sd", {}), ("61² grid ± 8 sd", {"nodes": 61, "width": 8.0}),
                     ("81² grid ± 9 sd", {"nodes": 81, "width": 9.0}),
                     ("order 6", {"order": 6}), ("order 10", {"order": 10})),
    "maximum-entropy": (("2 grid + 5 Hermite", {}), ("2 grid + 7 Hermite", {"hermite_nodes": 7}),
                        ("3 grid + 5 Hermite", {"grid_states": 3})),
}  # fmt: skip
QUADRATURE_NOTE = {
    "quasi-moment": "A wider, finer grid (the only quadrature: the other states are "
                    "integrated exactly), and the series' order; with the unilateral tire "
                    "on class E the tire deflection is on the grid too (its default there, "
                    "27³ nodes, against 41³ and 55³).",
    "maximum-entropy": "`grid_states = 3` puts the tire deflection on the trapezoid grid (27 "
                       "nodes per state) instead of Gauss–Hermite nodes.",
}  # fmt: skip
HEADERS = {
    "quasi-moment": "`derived_closure` with its defaults (the quasi-moment series of order 8, "
                    "continued from orders 4 and 6; the force on 41 × 41 trapezoid nodes on ± 7 "
                    "reference standard deviations of the deflection and its velocity, the "
                    "other states exact, the series of degree ≤ 4 in the tire deflection and ≤ "
                    "2 in the other two (the section `degree`), the grid split at the strut's kinks "
                    "(the section `breaks`); 27³ nodes with the tire "
                    "deflection on the grid too, "
                    "for a unilateral tire that the Gaussian lifts off the road more than 1e-6 "
                    "of the time; where order 8 has not settled, continued to the grid-led "
                    "series of order 14, family `grid-led`: the section `led`). The cost column is the closure's time over the paper's "
                    "Gaussian linearization's, one call each, the series' fixed tables built "
                    "beforehand (once per process; the time it took is printed below). The "
                    "order change is the closure's own error estimate, measured on no Monte "
                    "Carlo: the largest relative change of the five RMS values from the "
                    "series' order below (6, solved to the same tolerance, or 4 where 6 has "
                    "no solution; 12 for the grid-led series) to its last",
    "maximum-entropy": "`derived_closure` with `method=\"maximum-entropy\"` and its defaults "
                       "(order 4, 41 × 41 trapezoid nodes on the deflection and its velocity, 5 "
                       "Gauss–Hermite nodes on each other state; 27³ × 5² for a unilateral tire "
                       "that the Gaussian lifts off the road more than 1e-6 of the time)",
}  # fmt: skip


GAS_RUNS, GAS_DURATION, GAS_SEED = 64, 120.0, 3
"""The light truck's own Monte Carlo in section ``gas`` (it is in no stored grid)."""


def _light_truck():
    """The design of tests/test_derived_closure.py's coarser-rule test: a light truck drawn
    like the test grid's, 0.27 L of gas, class D at 21 m/s, with its own Monte Carlo."""
    from suspension_tf.simulation import simulate

    s = st.HydropneumaticSuspension(sprung_mass=1257.0, unsprung_mass=118.0,
                                    tire_stiffness=5.24e5, piston_area=3.42e-3,
                                    gas_volume=2.7e-4, hydraulic_damping=5.26e4,
                                    friction_force=127.0, tire_contact="unilateral")  # fmt: skip
    road = st.ISO8608Road("D", speed=21.0)
    mc = simulate(s, road, duration=GAS_DURATION, runs=GAS_RUNS, seed=GAS_SEED)
    record = {"rms": mc.rms, "mean_deflection": mc.mean["suspension_deflection"],
              "mean_deflection_stderr": mc.mean_stderr["suspension_deflection"],
              "lift_off_fraction": mc.events["lift_off_fraction"]}  # fmt: skip
    return "light truck 0.27 L, D 21 m/s", s, road, record


def _first_rule(s, road):
    """The most nodes (of 20 and the reference's coarser rules) on which the Gaussian with
    the full gas law solves, or None."""
    from suspension_tf.linearization.evaluation import REFERENCE_NODES

    for n in (20, *REFERENCE_NODES):
        try:
            st.linearize(s, road, spring="gaussian", quadrature_nodes=n)
            return n
        except st.SuspensionTFError:  # as the reference's ladder, on to the next rule
            continue
    return None


def gas():
    """Designs whose reference leaves the 20-node rule (the gas limit within its reach), and
    the share of E[F²] from beyond V0/(2A) (``derived-gas-tail``) over every stored set."""
    from suspension_tf.linearization.evaluation import REFERENCE_NODES

    heading("The gas limit: a coarser rule for the reference, and the series' tail", "gas")
    print("The Gaussian linearization with the full gas law integrates it on a 20-node "
          "Gauss–Hermite rule, whose top node lies 7.62 σ above the mean; where that passes "
          "V0/A it refuses the design (GasVolumeExhaustedError), although the nonlinear "
          "model's Monte Carlo runs. The derived closure only starts from that Gaussian (its "
          "fixed point moves the reference to the density's own mean and covariance), so it "
          f"starts from the rules of {', '.join(map(str, REFERENCE_NODES))} nodes in turn "
          "instead. 'Rule': the most nodes on which the Gaussian solves; 'tail': the share of "
          "E[F²] (the body acceleration's) from z2 > V0/(2A) under the closure's density. "
          "The development designs and the test grid and replicates where the 20-node rule "
          "refuses, and the light truck of the tests (its own Monte Carlo: "
          f"{GAS_RUNS} runs × {GAS_DURATION:g} s, seed {GAS_SEED}).\n")  # fmt: skip
    sets = {"development grid": development, "paper's truck": paper_truck,
            "real struts": real_struts, "lift-off grid": liftoff_grid, "test grid": test_grid,
            **{f"replicate {n.split('_')[-1].split('.')[0]}": (lambda n=n: _drawn_grid(n))
               for n in REPLICATES}}  # fmt: skip
    development_sets = ("development grid", "paper's truck", "real struts", "lift-off grid")
    print("| set | design | rule | " + " | ".join(f"{s} %" for s in SHORT) + " | mean % (SE) | "
          "tail | warnings |")  # fmt: skip
    print("|---" * 11 + "|")
    shares = {}
    for name, gen in [*sets.items(), ("tests", lambda: [_light_truck()])]:
        for design in gen():
            label, s, road = design[:3]
            row = measure(*design)
            try:
                share = derived_closure(s, road).gas_tail_share
            except st.SuspensionTFError:
                share = None
            shares.setdefault(name, []).append((row, share))
            rule = _first_rule(s, road)
            if rule == 20:
                continue
            rule = "none" if rule is None else str(rule)
            if "error" in row:
                print(f"| {name} | {label} | {rule} | {row['error']} |" + " |" * 7)
                continue
            errs = " | ".join(_pct(e) for e in row["errors"])
            tail = "–" if share is None else f"{share:+.3f}"
            print(f"| {name} | {label} | {rule} | {errs} | {_pct(row['mean'])} "
                  f"({row['mean_se']:+.1f}) | {tail} | {', '.join(row.get('warned', []))} |")  # fmt: skip
    print()
    dev = [x for n in development_sets for x in shares[n] if "error" not in x[0]]
    met = [abs(sh) for r, sh in dev if r["meets"] and sh is not None]
    big = [(r, sh) for r, sh in dev if sh is not None and abs(sh) > THRESHOLDS["derived-gas-tail"]]
    print(f"- Over the {len(dev)} solved designs of the development sets (the first four) the "
          f"tail's share is at most {max(met):.3f} in magnitude where the closure meets the bar "
          f"({len(met)} designs); beyond {THRESHOLDS['derived-gas-tail']:g} "
          f"(`derived-gas-tail`) on {len(big)}: "
          + "; ".join(f"{r['label']}, {sh:+.2f}, body acceleration {_pct(r['errors'][0])} %, "
                      f"the other RMS values within {100 * max(abs(e) for e in r['errors'][1:]):.2f} %"
                      for r, sh in big) + ".")  # fmt: skip
    for name in [n for n in shares if n not in development_sets]:
        got = [(r, sh) for r, sh in shares[name] if "error" not in r and sh is not None]
        over = [(r, sh) for r, sh in got if abs(sh) > THRESHOLDS["derived-gas-tail"]]
        print(f"- {name.capitalize()}: the share beyond {THRESHOLDS['derived-gas-tail']:g} on "
              f"{len(over)} of {len(got)} solved"
              + "".join(f" ({r['label']}, {sh:+.2f}, body acceleration {_pct(r['errors'][0])} %)"
                        for r, sh in over) + ".")  # fmt: skip
    print()


LED_CANDIDATES = ((12, 12, 8), (12, 12, 12), (14, 12, 10))
"""Grid-led families tried (the highest degree of a term with 0, 1, 2 Hermite factors; every
term of order 8 kept); the last is GRID_LED_ORDER's."""

LED_TRIAL = ("4", "28", "30")
"""The lift-off development designs the families were tried on: on the road at least 98 % of
the time, the deflection's RMS their worst miss (the `orifice` section)."""


@contextlib.contextmanager
def _led_family(degrees):
    """Above order 8 the series keeps the terms with j Hermite factors up to ``degrees[j]``."""
    from suspension_tf.linearization import hermite_tables as ht

    kept = ht._kept

    def led(y, degree, order, hermite_degree, lead_degree):
        if order <= 8:
            return kept(y, degree, order, hermite_degree, lead_degree)
        if degree <= 8:
            return kept(y, degree, 8, hermite_degree, lead_degree)
        return sum(y) <= 2 and degree <= min(order, degrees[sum(y)])

    ht._kept, _ = led, ht.tables.cache_clear()
    try:
        yield
    finally:
        ht._kept, _ = kept, ht.tables.cache_clear()


def _led_row(s, road, mc, degrees=None):
    """The errors and order change of order 8, or of the grid-led family ``degrees``
    (continued from order 4: the same fixed point as from order 8)."""
    context = contextlib.nullcontext() if degrees is None else _led_family(degrees)
    with context:
        try:
            r = derived_closure(s, road, order=8 if degrees is None else max(degrees))
        except st.SuspensionTFError as err:
            return {"error": type(err).__name__}
    errors = [r.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
    mean = r.mean_deflection / mc["mean_deflection"] - 1.0
    se = (r.mean_deflection - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
    return {"errors": errors, "mean": mean, "se": se, "change": r.largest_order_change,
            "flag": not_settled(r.largest_order_change, r.mean_change,
                                r.rms["suspension_deflection"]),
            "meets": max(abs(e) for e in errors) < 0.02 and (abs(mean) < 0.05 or abs(se) < 3)}  # fmt: skip


def _led_cells(row):
    if "error" in row:
        return f"{row['error']} | | | | |"
    worst = max(row["errors"], key=abs)
    return (f"{_pct(row['errors'][1])} | {_pct(worst)} | {_pct(row['mean'])} | "
            f"{100 * row['change']:.2f} | {'yes' if row['meets'] else 'no'} |")  # fmt: skip


def led():
    """The grid-led series: the families tried, and the rule that keeps it, on the
    development sets (the test grid and its replicates only measured, in their tables)."""
    heading("The grid-led series where order 8 has not settled (development sets)", "led")
    print("The forces act on the grid states alone, and the series' departure from Gaussian is "
          "largest there. Where order 8 has not settled (`derived-order-change`), the series "
          "is continued from its fixed point to a series that goes further in the grid states "
          "than in the others: every term of order 8, and the terms with j Hermite factors up "
          "to a degree that falls with j. Families tried (the highest degree with 0, 1, 2 "
          "Hermite factors) on lift-off development designs "
          f"{', '.join(LED_TRIAL)}, whose worst miss is the deflection's RMS (each cell: z2 % "
          "| worst RMS % | mean % | order change % | meets the bar):\n")  # fmt: skip
    trial = [d for d in liftoff_grid() if d[0].split(":")[0] in LED_TRIAL]
    print("| design | order 8 | " + " | ".join(f"{a}/{b}/{c}" for a, b, c in LED_CANDIDATES)
          + " |")  # fmt: skip
    print("|---" * (2 + len(LED_CANDIDATES)) + "|")
    for label, s, road, mc in trial:
        cells = [_led_row(s, road, mc)] + [_led_row(s, road, mc, c) for c in LED_CANDIDATES]
        print(f"| {label} | " + " | ".join(
            f"{_pct(c['errors'][1])}, {_pct(max(c['errors'], key=abs))}, {_pct(c['mean'])}, "
            f"{100 * c['change']:.2f}, {'meets' if c['meets'] else 'misses'}"
            if "error" not in c else c["error"] for c in cells) + " |")  # fmt: skip
    chosen = LED_CANDIDATES[-1]
    print(f"\nThe family {'/'.join(map(str, chosen))} (degree 14 − 2 j: `GRID_LED_ORDER`) is "
          "kept. On every development design where order 8 is flagged, order 8 beside it (each "
          "cell: z2 % | worst RMS % | mean % | largest RMS change from the order below % | "
          "meets the bar):\n")  # fmt: skip
    print("| set | design | order 8: z2 | worst | mean | change | meets | grid-led: z2 | worst | "
          "mean | change | meets |")  # fmt: skip
    print("|---" * 12 + "|")
    sets = {"development grid": development, "paper's truck": paper_truck,
            "real struts": real_struts, "lift-off grid": liftoff_grid}  # fmt: skip
    rules = {"always": lambda a, b: True,
             "its change smaller (the rule kept)": lambda a, b: b["change"] < a["change"],
             "itself settled": lambda a, b: not b["flag"]}  # fmt: skip
    counts = {name: {rule: [0, 0] for rule in ("order 8", *rules)} for name in sets}
    for name, gen in sets.items():
        for label, s, road, mc in gen():
            eight = _led_row(s, road, mc)
            if "error" in eight:
                continue
            picks = {"order 8": eight}
            if eight["flag"]:
                grid = _led_row(s, road, mc, chosen)
                print(f"| {name} | {label} | {_led_cells(eight)} {_led_cells(grid)}")
                for rule, keep in rules.items():
                    picks[rule] = grid if "error" not in grid and keep(eight, grid) else eight
            for rule in counts[name]:
                row = picks.get(rule, eight)
                counts[name][rule][0] += 1
                counts[name][rule][1] += row["meets"]
    print("\nDesigns meeting the bar per set (of those order 8 solves), with the grid-led series "
          "taken where order 8 is flagged and it solves, by rule:\n")  # fmt: skip
    names = list(next(iter(counts.values())))
    print("| set | " + " | ".join(names) + " |")
    print("|---" * (1 + len(names)) + "|")
    for name, per in counts.items():
        print(f"| {name} | " + " | ".join(f"{per[r][1]} of {per[r][0]}" for r in names) + " |")
    print()


def lower():
    """On the test grid and its replicates, the designs ``closure="non-gaussian"`` refuses:
    what the error offers (a lower order that solved) and what ``closure_order=6`` gives.
    Only measured: nothing is chosen on these sets."""
    heading("Where the default has no solution: order 6 on the test grids", "lower")
    print("The designs of the test grid and its ten replicates on which "
          "`linearize(..., closure=\"non-gaussian\")` raises, and, where its error says order "
          "6 solved on the way and that `closure_order=6` gives a linearization (it tries it), "
          "that linearization's errors against Monte Carlo beside the paper's Gaussian "
          "linearization's worst RMS error, in %. Only measured: nothing was chosen on these "
          "sets.\n")  # fmt: skip
    print("| design | off road, MC | order 6: " + " | ".join(SHORT) + " | mean % (SE) | "
          "meets the bar | Gaussian's worst RMS % |")  # fmt: skip
    print("|---" * (len(SHORT) + 5) + "|")
    refused, offered, worse, worst6, gauss_worst, meets, better = 0, 0, 0, [], [], 0, 0
    sets = [("test", test_grid())] + [(n.split("_")[-1][:4], _drawn_grid(n)) for n in REPLICATES]
    for seed, designs in sets:
        for label, s, road, mc in designs:
            try:
                st.linearize(s, road, closure="non-gaussian")
                continue
            except st.SuspensionTFError as err:
                text = str(err)
            refused += 1
            offered += "order 6 has a solution" in text
            if "closure_order=6) gives that series" not in text:
                worse += "closure_order=6) fails too" in text
                continue
            r = st.linearize(s, road, closure="non-gaussian", closure_order=6)
            e6 = [r.rms[n] / mc["rms"][n] - 1.0 for n in RMS]
            m6 = r.mean_deflection / mc["mean_deflection"] - 1.0
            se = (r.mean_deflection - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
            ok = max(map(abs, e6)) < 0.02 and (abs(m6) < 0.05 or abs(se) < 3.0)
            g = st.linearize(s, road)
            gw = max(abs(g.rms[n] / mc["rms"][n] - 1.0) for n in RMS)
            worst6.append(max(map(abs, e6)))
            gauss_worst.append(gw)
            meets += ok
            better += worst6[-1] < gw
            print(f"| {seed} {label} | {mc.get('lift_off_fraction', 0.0):.3f} | "
                  + " | ".join(_pct(e) for e in e6) + f" | {_pct(m6)} ({se:+.1f}) | "
                  f"{'yes' if ok else 'no'} | {100 * gw:.1f} |")  # fmt: skip
    print(f"\n{refused} designs refused; the error offers order 6 on {offered}; "
          f"`closure_order=6` gives a linearization on {len(worst6)} (on {worse} it fails too). "
          f"Of those {len(worst6)}, the bar is met on {meets}; the worst RMS error is "
          f"{100 * min(worst6):.1f}–{100 * max(worst6):.1f} %, below the Gaussian "
          f"linearization's ({100 * min(gauss_worst):.1f}–{100 * max(gauss_worst):.1f} %) on "
          f"{better}.\n")  # fmt: skip


SECTIONS = ("development", "paper", "struts", "liftoff", "test", "quadrature", "breaks",
            "degree", "unsolved", "orders", "order10", "flights", "timestep", "taylor",
            "damped", "tables", "orifice", "replicates", "gas", "led", "lower")  # fmt: skip


def main(sections):
    """Print the named sections (default all, in order; the header with the first)."""
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    built = {}
    if METHOD == "quasi-moment":  # the series' tables, built once per process
        from suspension_tf.linearization.hermite_tables import tables

        for k, nodes in ((2, 41), (3, 27)):
            t0 = time.perf_counter()
            for order in (4, 6, 8):
                tables(5, k, order, 2, nodes, 7.0, TIRE_DEGREE if k == 2 else None)
            built[k] = time.perf_counter() - t0
            t0 = time.perf_counter()
            for order in (GRID_LED_ORDER - 2, GRID_LED_ORDER):
                tables(5, k, order, 2, nodes, 7.0, TIRE_DEGREE if k == 2 else None, DEFAULT_ORDER)
            built[k, "led"] = time.perf_counter() - t0
    if sections[0] == SECTIONS[0]:
        title = {"quasi-moment": "", "maximum-entropy": " (maximum entropy)"}[METHOD]
        flag = "" if METHOD == "quasi-moment" else f" --method {METHOD}"
        print(f"# The derived closure of the quarter car against Monte Carlo{title}\n")
        how = (
            "some twenty minutes on two cores"
            if METHOD == "quasi-moment"
            else "it takes long; sections by "
            "name, e.g. `... development paper` then `... test quadrature`, concatenated"
        )
        print(f"Made by `python docs/make_derived_closure.py{flag}` (run by hand: {how}). "
              f"{HEADERS[METHOD]}; errors are closure / Monte Carlo − 1. The method is in "
              "docs/theory.md, section 9.\n")  # fmt: skip
        if built:
            print(
                f"The series' tables took {built[2]:.2f} s to build (two grid states, "
                f"orders 4, 6, 8) and {built[3]:.2f} s (three), and those of the grid-led "
                f"series (orders {GRID_LED_ORDER - 2} and {GRID_LED_ORDER}) "
                f"{built[2, 'led']:.2f} s and {built[3, 'led']:.2f} s, once for the run.\n"
            )
    tables = {"development": ("Development grid (the paper's bilateral tire)", development),
              "paper": ("The paper's truck, either tire", paper_truck),
              "struts": ("Real struts (the paper's truck at 20 m/s, bilateral tire; "
                         "docs/strut_validation.json)", real_struts),
              "liftoff": ("Lift-off development grid (unilateral tires off the road; "
                          "docs/liftoff_grid.json)", liftoff_grid),
              "test": ("Test grid (unilateral tires; never used to choose)", test_grid)}  # fmt: skip
    for name in sections:
        if name == "quadrature":
            quadrature()
        elif name == "orders":
            orders()
        elif name == "order10":
            order_ten()
        elif name == "breaks":
            breaks()
        elif name == "degree":
            degree()
        elif name == "unsolved":
            unsolved()
        elif name == "flights":
            flights()
        elif name == "timestep":
            timestep()
        elif name == "taylor":
            taylor()
        elif name == "damped":
            damped()
        elif name == "tables":
            damper_tables()
        elif name == "orifice":
            orifice()
        elif name == "replicates":
            replicates()
        elif name == "gas":
            gas()
        elif name == "led":
            led()
        elif name == "lower":
            lower()
        else:
            title, designs = tables[name]
            table(title, [measure(*d) for d in designs()], name)


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--method"]:
        METHOD, args = args[1], args[2:]
        if METHOD not in ("quasi-moment", "maximum-entropy"):
            sys.exit(f"--method must be quasi-moment or maximum-entropy, got {METHOD}")
    chosen = args or list(SECTIONS)
    unknown = [s for s in chosen if s not in SECTIONS]
    if unknown:
        sys.exit(f"sections must be among {SECTIONS}, got {unknown}")
    main(chosen)
