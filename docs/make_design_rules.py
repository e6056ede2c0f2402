"""Regenerate docs/design-rules.md: the paper's design rules (Section VI) against our numbers.

Run:  python docs/make_design_rules.py > docs/design-rules.md
"""

from __future__ import annotations

import numpy as np

import suspension_tf as st
from suspension_tf.design.studies import TABLE_1, design_chart, friction_share, stiffness_study

XI = np.round(np.linspace(0.05, 1.2, 231), 4)  # steps of 0.005
GAMMA = np.round(np.linspace(0.05, 0.5, 181), 4)  # steps of 0.0025


def argmin_along(chart, response, against, **fixed):
    return chart.minimum(response, against, **fixed)[0]


def printed_tire_load_minimum(gamma, mu):
    """ξe of the minimum of the paper's printed Eq. 31 tire-load form (too large by 2/ξe)."""
    p = [st.DimensionlessParameters(x, gamma, mu, 60.0) for x in XI]
    var = np.array([st.white_road_variances(q, 1.0, 9.80665)["relative_dynamic_load"] for q in p])
    return float(XI[np.argmin(var * 2.0 / XI)])


def verdict(ok):
    return "agree" if ok else "**disagree**"


def main():
    chart = design_chart(damping_ratio=XI, frequency_ratio=GAMMA)
    white = design_chart(st.ISO8608Road("C", speed=TABLE_1["speed"][1], model="white"),
                         damping_ratio=XI, frequency_ratio=GAMMA)  # fmt: skip
    print("# The paper's design rules against suspension_tf\n")
    print(
        "Made by `python docs/make_design_rules.py` (suspension_tf "
        f"{st.__version__}). The car is the paper's Table 1: ωt = 60 rad/s, the four values of\n"
        "γ, ξe and μ, and (where one is held) its second row, γ = 0.2, ξe = 0.2, μ = 10; the road\n"
        "ISO 8608 class C at 40 km/h, filtered model, ISO one-sided PSD. Grids: ξe from 0.05 to\n"
        "1.2 in steps of 0.005, γ from 0.05 to 0.5 in steps of 0.0025. An optimum's location does\n"
        "not depend on the road's level or on the PSD convention (every variance scales with\n"
        "the road intensity W); the road *model* moves it a little, so the white road (the\n"
        "paper's Eq. 31) is given beside.\n"
    )

    print("## Damping ratio (Figs. 10, 12, 14)\n")
    print(
        "| γ (μ = 10) | min tire load at ξe | (white road) | printed Eq. 31 form | "
        "min body acc. at ξe | (white road) | min Wk-weighted acc. at ξe |"
    )
    print("|---|---|---|---|---|---|---|")
    load_in, acc_in, wacc_in = [], [], []
    for g in TABLE_1["frequency_ratio"]:
        lo = argmin_along(chart, "relative_dynamic_load", "damping_ratio", frequency_ratio=g)
        low = argmin_along(white, "relative_dynamic_load", "damping_ratio", frequency_ratio=g)
        pr = printed_tire_load_minimum(g, 10.0)
        ac = argmin_along(chart, "body_acceleration", "damping_ratio", frequency_ratio=g)
        acw = argmin_along(white, "body_acceleration", "damping_ratio", frequency_ratio=g)
        wa = argmin_along(chart, "weighted_body_acceleration", "damping_ratio",
                          frequency_ratio=g)  # fmt: skip
        load_in.append(0.3 <= lo <= 0.5)
        acc_in.append(0.2 <= ac <= 0.3)
        wacc_in.append(0.2 <= wa <= 0.3)
        print(f"| {g:g} | {lo:.3g} | {low:.3g} | {pr:.3g} | {ac:.3g} | {acw:.3g} | {wa:.3g} |")
    below = {}
    for name in ("relative_dynamic_load", "body_acceleration", "suspension_deflection"):
        x, y = chart.curve(name, "damping_ratio", frequency_ratio=0.2)
        at = {v: float(y[np.argmin(np.abs(x - v))]) for v in (0.1, 0.2, 0.35)}
        below[name] = at
    dfl = [chart.curve("suspension_deflection", "damping_ratio", frequency_ratio=g)[1]
           for g in TABLE_1["frequency_ratio"]]  # fmt: skip
    dfl_monotone = all(np.all(np.diff(d) < 0) for d in dfl)
    print()
    printed = [printed_tire_load_minimum(g, 10.0) for g in TABLE_1["frequency_ratio"]]
    at_edge = all(p >= XI[-1] for p in printed)
    gammas = TABLE_1["frequency_ratio"]
    held = [g for g, ok in zip(gammas, load_in) if ok]
    print(f"- *Minimum tire load for ξe in [0.3, 0.5]* — {verdict(all(load_in))}: it holds for "
          f"γ = {', '.join(f'{g:g}' for g in held)}; at γ = 0.4 the optimum moves to ξe ≈ "
          f"{argmin_along(chart, 'relative_dynamic_load', 'damping_ratio', frequency_ratio=0.4):.2f}."
          " The optimum damping for road holding grows with the frequency ratio. The printed "
          "Eq. 31 form (errata E13: too large by 2/ξe) "
          + ("falls monotonically up to ξe = 1.2, the end of the grid, for every γ: a figure "
             "computed with it would show no optimum, so the paper's Fig. 10 was not."
             if at_edge else
             "has its minima at ξe ≈ " + ", ".join(f"{p:.2f}" for p in printed) + "."))  # fmt: skip
    acc_held = [g for g, ok in zip(gammas, acc_in) if ok]
    wacc_held = [g for g, ok in zip(gammas, wacc_in) if ok]
    print(f"- *Minimum body acceleration for ξe in [0.2, 0.3]* — {verdict(all(acc_in))}: the "
          "unweighted RMS is least at ξe ≈ "
          + ", ".join(f"{argmin_along(chart, 'body_acceleration', 'damping_ratio', frequency_ratio=g):.2f}"
                      for g in gammas)
          + " for γ = 0.1 … 0.4 (inside the interval for γ = "
          + (", ".join(f"{g:g}" for g in acc_held) or "none")
          + "). The ISO 2631-1 Wk-weighted acceleration, which discounts the wheel-hop band "
          "above about 8 Hz, is least at ξe ≈ "
          + ", ".join(f"{argmin_along(chart, 'weighted_body_acceleration', 'damping_ratio', frequency_ratio=g):.2f}"
                      for g in gammas)
          + " (inside for γ = " + (", ".join(f"{g:g}" for g in wacc_held) or "none")
          + "): comfort as the standard weighs it asks for less damping than the unweighted "
          "RMS, and both optima grow with γ.")  # fmt: skip
    print(f"- *Below ξe = 0.2 the tire load, acceleration and deflection are higher* — "
          f"{verdict(all(v[0.1] > v[0.35] for v in below.values()))}: at γ = 0.2, ξe = 0.1 "
          "against 0.35: tire load "
          f"{below['relative_dynamic_load'][0.1]:.3g} vs {below['relative_dynamic_load'][0.35]:.3g}, "
          f"acceleration {below['body_acceleration'][0.1]:.3g} vs {below['body_acceleration'][0.35]:.3g} m/s², "
          f"deflection {1e3 * below['suspension_deflection'][0.1]:.3g} vs "
          f"{1e3 * below['suspension_deflection'][0.35]:.3g} mm. The deflection keeps falling "
          f"with damping ({'monotone' if dfl_monotone else 'not monotone'} over the grid): it "
          "has no optimum of its own.")  # fmt: skip

    print("\n## Frequency ratio (Figs. 11, 13, 15)\n")
    print(
        "| ξe (μ = 10) | min tire load at γ | body acc. at γ = 0.1, 0.2, 0.4 (m/s²) | "
        "deflection at γ = 0.1, 0.2, 0.4 (mm) |"
    )
    print("|---|---|---|---|")
    g_in, lin = [], []
    for x in TABLE_1["damping_ratio"]:
        gm = argmin_along(chart, "relative_dynamic_load", "frequency_ratio", damping_ratio=x)
        g_in.append(0.1 <= gm <= 0.2)
        gx, acc = chart.curve("body_acceleration", "frequency_ratio", damping_ratio=x)
        _, dfl = chart.curve("suspension_deflection", "frequency_ratio", damping_ratio=x)
        pick = [int(np.argmin(np.abs(gx - v))) for v in (0.1, 0.2, 0.4)]
        # how close to a straight line the acceleration is over γ in [0.1, 0.4]
        sel = (gx >= 0.1) & (gx <= 0.4)
        fit = np.polyfit(gx[sel], acc[sel], 1)
        lin.append(float(np.max(np.abs(np.polyval(fit, gx[sel]) / acc[sel] - 1))))
        print(f"| {x:g} | {gm:.3g} | " + ", ".join(f"{acc[i]:.3g}" for i in pick) + " | "
              + ", ".join(f"{1e3 * dfl[i]:.3g}" for i in pick) + " |")  # fmt: skip
    print()
    print(f"- *Minimum tire load for γ in [0.1, 0.2]* — {verdict(all(g_in))}; the lighter the "
          "damping, the higher the optimum γ.")  # fmt: skip
    print(f"- *The body acceleration grows about linearly with γ* — {verdict(max(lin) < 0.15)}: "
          f"a straight line over γ = 0.1 … 0.4 is within {100 * max(lin):.0f} % of it for each "
          "ξe of Table 1 (it bends upward at light damping).")  # fmt: skip
    x1, d1 = chart.curve("suspension_deflection", "frequency_ratio", damping_ratio=0.2)
    ratio = float(d1[np.argmin(np.abs(x1 - 0.1))] / d1[np.argmin(np.abs(x1 - 0.3))])
    print(
        f"- *The deflection is much higher below γ = 0.2* — {verdict(ratio > 1.3)}: at "
        f"ξe = 0.2 it is {ratio:.2f} times larger at γ = 0.1 than at γ = 0.3."
    )

    print("\n## Load (mass ratio μ; panels (b))\n")
    mus = TABLE_1["mass_ratio"]
    rows = []
    for name, label in (("relative_dynamic_load", "tire load"), ("body_acceleration",
                        "body acc. (m/s²)"), ("suspension_deflection", "deflection (mm)")):  # fmt: skip
        vals = []
        for mu in mus:
            x, y = chart.curve(name, "damping_ratio", frequency_ratio=0.2, mass_ratio=mu)
            vals.append(float(y[np.argmin(np.abs(x - 0.3))]) * (1e3 if "deflection" in name else 1))
        rows.append((label, vals))
    print("| at γ = 0.2, ξe = 0.3 | " + " | ".join(f"μ = {m:g}" for m in mus) + " |")
    print("|---|" + "---|" * len(mus))
    for label, vals in rows:
        print(f"| {label} | " + " | ".join(f"{v:.4g}" for v in vals) + " |")
    acc = rows[1][1]
    print(f"\n- *A heavier load (larger μ) lowers the body acceleration* — "
          f"{verdict(acc[-1] < acc[0])}, but by {100 * (1 - acc[-1] / acc[0]):.0f} % only from "
          "μ = 6 to 18 at fixed (ξe, γ): in these dimensionless terms the hydropneumatic\n"
          "  spring's load-dependence is already inside γ. The tire load falls with μ as the "
          "paper says; the deflection barely changes.")  # fmt: skip

    print("\n## Friction and stiffness (Figs. 8, 9)\n")
    fs = friction_share()
    classes = {c: st.ROAD_CLASSES[c] for c in "ABCDE"}

    def at(share_row, gd):
        return float(share_row[int(np.argmin(np.abs(fs.roughness - gd)))])

    print("Share λ3/λ of Coulomb friction in the equivalent damping, the paper's strut "
          "(Table 2, R = 1.7e5 N·s²/m²) at 20 m/s, white road (Eq. 32), fixed point:\n")  # fmt: skip
    print("| Ff (N) | " + " | ".join(f"class {c}" for c in classes) + " |")
    print("|---|" + "---|" * len(classes))
    for ff, row in zip(fs.values, fs.share):
        print(f"| {ff:g} | " + " | ".join(f"{at(row, g):.3f}" for g in classes.values()) + " |")
    fading = all(np.all(np.diff(row) < 0) for row in fs.share)
    one_kn = fs.share[list(fs.values).index(1000.0)]
    small = [c for c, g in classes.items() if at(one_kn, g) < 0.05]
    base = st.HydropneumaticSuspension.paper(friction_force=500.0)
    load = friction_share(base, sprung_masses=(2000.0, 3250.0, 4500.0))
    load_spread = float(np.max(np.abs(load.share / load.share[1] - 1)[:, :]))
    print(f"\n- *Friction dominates on smooth roads and fades with roughness* — "
          f"{verdict(fading)}. *The load has little influence on it* — "
          f"{verdict(load_spread < 0.5)}: from m2 = 2000 to 4500 kg (Ff = "
          f"{base.friction_force:g} N) the share changes by up to "
          f"{100 * load_spread:.2g} %"
          + (" (exactly nothing: on the white road σ_ż2² = W kt/(2λ) whatever the masses, so "
             "the fixed point of λ does not see them)" if load_spread < 1e-12 else "")
          + ". *Ff ≤ 1 kN is negligible on rough roads* — at 1 kN it is "
          + ", ".join(f"{100 * at(one_kn, g):.0f} %" for g in classes.values())
          + " of the damping on classes A to E: below 5 % only on class "
          + (", ".join(small) or "none")
          + ". The paper's threshold \"S0 ≥ 1.0 × 10^3\" has no consistent unit (errata E20).")  # fmt: skip
    sty = stiffness_study(roughness=list(classes.values()))
    dev = np.abs(sty.stiffness / sty.linear_stiffness[:, None] - 1)
    f_body = sty.body_frequency[:, 2]
    print(f"- *Roughness barely changes the stiffness; load raises it, keeping the body "
          f"frequency stable* — {verdict(dev[:, :3].max() < 0.02)}: the equivalent stiffness "
          f"is within {100 * dev[:, :3].max():.1f} % of k1 on classes A to C and "
          f"{100 * dev.max():.1f} % on E (Taylor spring, white road); k1 is proportional to "
          "m2, so the body frequency sqrt(k/m2) on class C is "
          + ", ".join(f"{f:.3f}" for f in f_body)
          + " Hz for m2 = " + ", ".join(f"{m:g}" for m in sty.sprung_mass) + " kg.")  # fmt: skip
    return {
        "load_in": load_in, "acc_in": acc_in, "wacc_in": wacc_in, "g_in": g_in,
        "linear": max(lin) < 0.15, "fading": fading, "small": small,
    }  # fmt: skip


def summary(found):
    print("\n## Where we stand\n")
    held = sum(found["load_in"]), sum(found["acc_in"]), sum(found["wacc_in"])
    print(
        f"Of the four frequency ratios of Table 1, the paper's road-holding interval "
        f"ξe ∈ [0.3, 0.5] holds for {held[0]}, its comfort interval [0.2, 0.3] for {held[1]} "
        f"(unweighted) and {held[2]} (ISO 2631-1 weighted): the optima move with γ, which the "
        "paper's fixed intervals do not say. Its frequency-ratio rules "
        + ("hold" if all(found["g_in"]) else "hold only in part")
        + ", except that the body acceleration is "
        + ("" if found["linear"] else "not ")
        + "linear in γ. Friction fades with roughness as it says, but 1 kN is below 5 % of "
        "the damping only on class "
        + (", ".join(found["small"]) or "none")
        + ". The magnitudes in "
        "the paper's figures depend on its doubled PSD (errata E11); the locations above do not."
    )


if __name__ == "__main__":
    summary(main())
