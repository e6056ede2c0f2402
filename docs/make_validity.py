"""Regenerate docs/validity.md: the validity checks, their thresholds and reasons.

Run:  python docs/make_validity.py > docs/validity.md
The thresholds are read from suspension_tf.linearization.validity, so the page cannot drift
from the code.
"""

from __future__ import annotations

import warnings

import suspension_tf as st
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY, THRESHOLDS

REASONS = {
    "friction-holds-load": (
        "Ff ≥ {t:g} × m2 g",
        "seal friction that can carry the static load makes the strut stick for long spells; "
        "the Gaussian equivalent √(2/π)·Ff/σ assumes it slides almost always",
    ),
    "tire-lift-off": (
        "P(relative dynamic load < −1) > {t:g}",
        "the linear tire pulls the wheel down when the real one leaves the road; beyond 0.1 % "
        "of the time the load statistics, and road holding, are outside the model",
    ),
    "gas-volume-limit": (
        "abs(m_z2) + 3 σ_z2 > {t:g} × V0/A",
        "three-sigma strokes compress more than half the gas volume, where the gas law's "
        "stiffness has grown 2^(n+1)-fold (5.3 for n = 1.4): a Gaussian linearization of it is "
        "questionable",
    ),
    "taylor-limit": (
        "σ_z2 > {t:g} × k1/(2 k2) (Taylor spring)",
        "half-way to the deflection beyond which the Taylor spring has no real equivalent "
        "stiffness; the truncation error is no longer small (errata E21)",
    ),
    "damping-ratio": (
        "ξe < {lo:g} or ξe > {hi:g}",
        "far outside the 0.1–1 of vehicle suspensions: a unit or input error more likely "
        "than a design",
    ),
    "body-acceleration": (
        "body acceleration RMS > {t:g} m/s²",
        "about 1 g RMS: a body on a road cannot sustain it with the tire on the road",
    ),
    "derived-lift-off": (
        '`closure="non-gaussian"`, unilateral tire: the closure\'s time off the road > {t:g}, '
        "or below 0",
        "the truncated series' tails carry the lift-off; on the lift-off development grid of "
        "docs/derived-closure.md most designs off the road that often miss the accuracy bar, "
        "the mean deflection most, and the truncated density can go negative: in flight the "
        "strut extends at the velocity where its orifice balances its gas spring, a ridge of "
        "the density that the series smears",
    ),
    "derived-order-change": (
        '`closure="non-gaussian"`: an RMS value moved > {pct:g} % from the series\' order '
        "below to its last (6 to 8; 12 to 14 for the grid-led series that continues an order 8 "
        "not settled), or the mean deflection > {t:g} of the deflection's RMS; or no order "
        "below 8 (or below the order asked for, from 6) has a solution to compare with",
        "the series has not settled in its order and its error is likely of that size: the "
        "truncation's own estimate, no Monte Carlo; docs/derived-closure.md counts the designs "
        "it flags among those that miss the accuracy bar and those that meet it. Without a "
        "lower order the series has no such estimate (a digressive damper table: "
        "docs/derived-closure.md, section `tables`)",
    ),
    "derived-friction-stick": (
        '`closure="non-gaussian"`: the friction\'s Gaussian equivalent √(2/π) Ff/σ_ż2 > {t:g} '
        "of the closure's equivalent damping",
        "the strut sticks often (in Monte Carlo ż2 held at 0 up to 22 % of the time), mass "
        "on ż2 = 0 that a smooth series cannot hold; the body acceleration came out 1.3–2.6 % "
        "high on the development designs beyond the threshold, against at most 1.1 % below it "
        "(docs/derived-closure.md, section `breaks`)",
    ),
    "derived-gas-tail": (
        '`closure="non-gaussian"`: more than {t:g} of E[F²] (the strut force\'s second moment, '
        "the body acceleration's) from deflections beyond V0/(2A)",
        "the true density vanishes toward V0/A, where the gas spring's potential diverges; a "
        "truncated series' tail does not, and the gas force there is large, so the body "
        "acceleration is the tail's; on the development sets the share is at most 0.02 where "
        "the closure meets the accuracy bar, and 0.42 on the design whose body acceleration "
        "came out 32 % high (docs/derived-closure.md, section `gas`)",
    ),
    "bump-stop-contact": (
        "time on either bump stop > {t:g} (Gaussian deflection)",
        "a stop is a kink the Gaussian equivalent smooths over; with more contact the RMS "
        "errors grow past those of the stop-free strut (docs/validation.md, bump stops)",
    ),
    "damping-asymmetry": (
        "max/min of the damper force at ±σ_v ≥ {t:g} (Rr/Rc for an orifice; the same measure "
        "for a damper table)",
        "the Gaussian velocity's mean orifice force (Rc − Rr) σ²/2 overstates the jacking, and "
        "the deflection error grows with the ratio (docs/validation.md, asymmetric orifice); "
        '`closure="non-gaussian"` does not raise it for an orifice (its real struts meet the '
        "accuracy bar up to Rr/Rc = 4: docs/derived-closure.md), only for a damper table",
    ),
    "stroke-exceeded": (
        "P(deflection beyond ±stroke) > {t:g} (with a stroke)",
        "the strut would spend that share of the time on its stops, which a strut without bump "
        "stops does not have: the responses are outside the model",
    ),
    "table-extrapolated": (
        "P(ż2 outside the damper table's velocities) > {t:g}",
        "beyond its rows a table is its end slopes continued: the damper there is a guess",
    ),
    "implausible-tire-deflection": (
        "static tire deflection (m1 + m2) g / kt > {t:g} m",
        "no tire deflects that far under its static load: a tire stiffness or mass off by a unit",
    ),
    "implausible-gas-pressure": (
        "static gas pressure m2 g / A > {t:g} Pa",
        "hydropneumatic struts run at a few MPa to some 20 MPa: a piston area or mass off by a "
        "unit",
    ),
    "implausible-speed": (
        "speed > {t:g} m/s",
        "faster than road vehicles drive: a speed in km/h, or off by a unit",
    ),
}


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    print("# Validity checks\n")
    print(
        "Made by `python docs/make_validity.py` from `suspension_tf.linearization.validity`. A linearization "
        "that fails a check is still returned, with a warning: a `SuspensionTFWarning` in Python "
        "(also in `LinearizationResult.warnings`), a line on stderr and an entry in `warnings` "
        "from the command line (exit code 0), and the codes in the `warnings` column of "
        "`linearize_batch`.\n"
    )
    print("| code | warns when | why |")
    print("|---|---|---|")
    for code, (when, why) in REASONS.items():
        t = THRESHOLDS[code]
        cond = (
            when.format(lo=t[0], hi=t[1]) if isinstance(t, tuple) else when.format(t=t, pct=100 * t)
        )
        print(f"| `{code}` | {cond} | {why} |")
    from suspension_tf.linearization.domain import (
        DERIVED_DOMAIN,
        VALIDATED_DOMAIN,
        VALIDATED_INPUTS,
    )

    inputs = ", ".join(f"{k} {lo:.3g}" + ("" if lo == hi else f"–{hi:.3g}")
                       for k, (lo, hi) in VALIDATED_INPUTS.items())  # fmt: skip
    box = ", ".join(f"{k} {lo:.3g}–{hi:.3g}" for k, (lo, hi) in VALIDATED_DOMAIN.items())
    derived = ", ".join(f"{k} {lo:.3g}–{hi:.3g}" for k, (lo, hi) in DERIVED_DOMAIN.items())
    print(f"| `outside-validated-domain` | a dimensionless feature more than 5 % of its range "
          f"outside the development grid's box: {box}; the message also names the inputs "
          f"outside the grid's own (SI units: {inputs}) | the documented accuracy was measured "
          "inside that box; docs/validation.md's test grid shows how far the errors grow "
          "outside it. With `closure=\"non-gaussian\"` the box is the derived closure's own, "
          f"that of the designs docs/derived-closure.md measures it on: {derived} (inputs: "
          "`domain.DERIVED_INPUTS`); where the series has no solution there, its error says "
          "so too |")  # fmt: skip
    print(
        "| `prediction-disagrees` | `simulate`: a linearized RMS differs from the Monte Carlo "
        "by more than the documented accuracy plus 3 standard errors | the accuracy "
        "docs/validation.md measures, per closure and response: "
        + "; ".join(
            f"{closure}: "
            + ", ".join(f"{k.replace('_', ' ')} ±{100 * v:g} %" for k, v in acc.items())
            for closure, acc in DOCUMENTED_ACCURACY.items()
            if closure != "linear"
        )
        + " |"
    )
    res = st.linearize(st.HydropneumaticSuspension.paper())
    cases = {
        "--friction 40000": (st.HydropneumaticSuspension.paper(friction_force=4e4), {}),
        "--road-roughness 1e-2": (st.HydropneumaticSuspension.paper(), {"roughness": 1e-2}),
        "--tire-stiffness 1e12": (st.HydropneumaticSuspension.paper(tire_stiffness=1e12), {}),
        "--sprung-mass 1e-3": (st.HydropneumaticSuspension.paper(sprung_mass=1e-3), {}),
        "--bump-stop-clearance 0.01 --bump-stop-stiffness 2e6": (
            st.HydropneumaticSuspension.paper(bump_stop_compression=0.01,
                                              bump_stop_extension=0.01,
                                              bump_stop_stiffness=2e6), {}),
        "--compression-damping 1e5 --rebound-damping 3e5": (
            st.HydropneumaticSuspension.paper(compression_damping=1e5, rebound_damping=3e5), {}),
        "--damper-table (rows -1, 0, 1 m/s: -2.5e5, 0, 1e5 N)": (
            st.HydropneumaticSuspension.paper(hydraulic_damping=0.0, damper_table=st.DamperTable(
                velocity=[-1.0, 0.0, 1.0], force=[-2.5e5, 0.0, 1e5])), {}),
        "--damper-table (rows -1, 0, 1 mm/s: -10, 0, 10 N)": (
            st.HydropneumaticSuspension.paper(damper_table=st.DamperTable(
                velocity=[-1e-3, 0.0, 1e-3], force=[-10.0, 0.0, 10.0])), {}),
        "--stroke 0.001": (st.HydropneumaticSuspension.paper(), {}, {"stroke": 0.001}),
        "--tire-stiffness 1e3": (st.HydropneumaticSuspension.paper(tire_stiffness=1e3), {}),
        "--piston-area 1e-9": (st.HydropneumaticSuspension.paper(piston_area=1e-9), {}),
        "--speed 1e6": (st.HydropneumaticSuspension.paper(), {"speed": 1e6}),
    }  # fmt: skip
    listed = []
    for flag, (susp, road, *more) in cases.items():
        kwargs = more[0] if more else {}
        codes = [w.code for w in st.linearize(susp, st.ISO8608Road(**road), **kwargs).warnings]
        listed.append(f"`analyze {flag}`: {', '.join(codes)}")
    print(
        f"\nThe paper's vehicle on class C at 20 m/s raises {len(res.warnings)} warnings. "
        "Out-of-range cases and the checks they fail: " + "; ".join(listed) + " "
        "(`tests/test_cli.py::test_out_of_range_cases_warn_on_stderr_with_exit_0`)."
    )


if __name__ == "__main__":
    main()
