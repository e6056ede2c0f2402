"""Regenerate docs/validation.md: the linearization against Monte Carlo on the paper's defaults.

Run:  python docs/make_validation.py > docs/validation.md
"""

from __future__ import annotations

import platform

import suspension_tf as st
from suspension_tf.quarter_car import RESPONSES
from suspension_tf.simulation import check_time_step, simulate

RUNS, DURATION, DT, SEED = 256, 300.0, 1e-3, 2026
SHORT = {
    "body_acceleration": "body acc.",
    "suspension_deflection": "susp. defl.",
    "suspension_velocity": "susp. vel.",
    "tire_deflection": "tire defl.",
    "relative_dynamic_load": "dyn. load",
}


def row(label, mc, pred):
    cells = []
    for n in RESPONSES:
        r = pred[n] / mc.rms[n]
        se = r * mc.rms_stderr[n] / mc.rms[n]
        cells.append(f"{100 * (r - 1):+.2f} ± {100 * se:.2f}")
    return f"| {label} | " + " | ".join(cells) + " |"


def main():
    road = st.ISO8608Road("C", speed=20.0)
    print("# Statistical linearization against Monte Carlo\n")
    print("Paper's vehicle (Table 2, R = 1.7e5 N·s²/m²) on an ISO 8608 class C road at 20 m/s,")
    print(
        "filtered model (n00 = 0.011 cycles/m), ISO one-sided PSD. Monte Carlo: "
        f"{RUNS} runs × {DURATION:g} s after a 5 s transient, dt = {DT:g} s, seed {SEED}."
    )
    print("Entries: linearized RMS / Monte Carlo RMS − 1, in %, ± one standard error (of the")
    print(
        "Monte Carlo). Made by `python docs/make_validation.py` "
        f"(suspension_tf {st.__version__}, Python {platform.python_version()}).\n"
    )
    print("| simulated model → linearization | " + " | ".join(SHORT.values()) + " |")
    print("|---|" + "---|" * len(RESPONSES))
    notes = []
    for ff in (0.0, 500.0):
        susp = st.HydropneumaticSuspension.paper(friction_force=ff)
        preds = {s: st.linearize(susp, road, spring=s) for s in ("taylor", "gaussian")}
        for sim in ("exact", "taylor"):
            mc = simulate(susp, road, duration=DURATION, dt=DT, runs=RUNS, seed=SEED, spring=sim)
            for s, res in preds.items():
                print(row(f"Ff = {ff:g} N, {sim} gas law → {s} spring", mc, res.rms))
            notes.append(
                f"| Ff = {ff:g} N, {sim} | {mc.mean_deflection * 1e3:.4f} ± "
                f"{mc.mean_stderr['suspension_deflection'] * 1e3:.4f} | "
                f"{preds['taylor'].mean_deflection * 1e3:.4f} | "
                f"{preds['gaussian'].mean_deflection * 1e3:.4f} |"
            )
    print("\n## Mean suspension deflection m_z2 (mm)\n")
    print("| simulated | Monte Carlo | Taylor linearization | Gaussian linearization |")
    print("|---|---|---|---|")
    print("\n".join(notes))
    print("\n## Integrator error at the default dt = 1 ms\n")
    print("RMS at dt / RMS at dt/2 − 1 on the same road paths (8 runs × 60 s), in %:\n")
    print("| model | " + " | ".join(SHORT.values()) + " |")
    print("|---|" + "---|" * len(RESPONSES))
    for ff in (0.0, 500.0):
        for model in ("filtered", "white"):
            susp = st.HydropneumaticSuspension.paper(friction_force=ff)
            c = check_time_step(susp, st.ISO8608Road("C", model=model), dt=DT, runs=8)
            cells = [f"{100 * c.relative_difference[n]:+.3f} ± {100 * c.stderr[n]:.3f}"
                     for n in RESPONSES]  # fmt: skip
            print(f"| Ff = {ff:g} N, {model} | " + " | ".join(cells) + " |")
    print("""
## Reading the table

- Body acceleration, tire deflection and dynamic tire load are linearized to within 1 %
  (within 0.4 % without friction, with the paper's Taylor spring). The suspension deflection
  and its velocity come out low: by 5.5 % without friction and 4.1 % with Ff = 500 N.
  Simulating the Taylor spring instead of the gas law leaves these two errors unchanged, so
  they come from the Gaussian equivalent of the quadratic orifice damping, not from the
  truncated spring: the real deflection velocity is not Gaussian.
- The Gaussian (full gas law) spring changes the predictions by under 0.3 % here: at
  σ_z2 ≈ 8 mm against V0/A = 163 mm the spring is nearly linear.
- The mean deflection (the strut rides extended) is predicted with the right sign and
  order, but 12–16 % too small in magnitude.""")


if __name__ == "__main__":
    main()
