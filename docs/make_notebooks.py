"""Write the notebooks of notebooks/ (without outputs) from the cells below.

Run:  python docs/make_notebooks.py

The notebooks are the product's narrative: each says what the paper does, computes it, and ends
with asserts on the claims its text makes, so that CI (which runs them through the README's test
command, nbmake) fails when a claim stops being true. The Monte Carlo parts run short unless
SUSPENSION_TF_FULL=1 is set (see the README). Editing a notebook in Jupyter is fine too; this
script is how they were made, and regenerating overwrites such edits.
"""

from __future__ import annotations

import pathlib

import nbformat

OUT = pathlib.Path(__file__).resolve().parents[1] / "notebooks"
SETUP = """%matplotlib inline
import warnings
import numpy as np
import suspension_tf as st
"""


def md(text):
    return nbformat.v4.new_markdown_cell(text.strip())


def code(text):
    return nbformat.v4.new_code_cell(text.strip())


NOTEBOOKS = {}

NOTEBOOKS["01_quickstart"] = [
    md("""
# Quickstart: the paper's heavy vehicle on an ISO 8608 class C road

Zhang, Cao & Ruan (2018) replace each nonlinearity of a hydropneumatic strut (gas spring,
quadratic orifice, Coulomb friction) by its Gaussian equivalent and iterate to a fixed point. Here
that takes one call. The vehicle is the paper's Table 2 (sprung mass 3250 kg, unsprung 650 kg:
the table swaps the labels, docs/errata.md E2); the road is ISO 8608 class C at 20 m/s, with the
ISO one-sided spatial PSD (the paper's Eq. 31 doubles it, errata E11).
"""),
    code(
        SETUP
        + """
susp = st.HydropneumaticSuspension.paper()
road = st.ISO8608Road("C", speed=20.0)
res = st.linearize(susp, road)
print(f"equivalent damping   lambda = {res.equivalent_damping:9.0f} N*s/m")
print(f"equivalent stiffness k      = {res.equivalent_stiffness:9.0f} N/m")
print(f"mean deflection      m_z2   = {res.mean_deflection * 1e3:9.3f} mm (the strut rides extended)")
print(f"damping ratio xi_e = {res.damping_ratio:.3f}, frequency ratio gamma = {res.frequency_ratio:.3f}")
units = {"body_acceleration": "m/s^2", "suspension_deflection": "m", "suspension_velocity": "m/s",
         "tire_deflection": "m", "relative_dynamic_load": "1 (of the static load)",
         "weighted_body_acceleration": "m/s^2 (ISO 2631-1 Wk)"}
for name, value in res.rms.items():
    print(f"  RMS {name:28s} {value:.4g} {units[name]}")
"""
    ),
    md("""
### What the numbers mean

**Comfort.** ISO 2631-1 weights the vertical acceleration with Wk before its RMS is compared
with the reactions of its Annex C. **Road holding.** The relative dynamic tire load is the
dynamic tire force over the static load; below −1 the tire would leave the road, which a
Gaussian response does a fraction of the time. **Rattle space.** The deflection's RMS, and the
rate at which a given stroke is hit (Rice's formula), size the bump stops.
"""),
    code("""
from suspension_tf.linear import comfort_reaction
aw = res.rms["weighted_body_acceleration"]
print(f"Wk-weighted acceleration {aw:.3f} m/s^2: {comfort_reaction(aw)}")
print(f"tire lift-off probability {res.lift_off_probability:.2e} (a fraction of the time)")
stroke = st.linearize(susp, road, stroke=0.03)
print(f"a 30 mm stroke is hit {stroke.bump_stop_rate:.3g} times per km")
"""),
    md("""
The RMS values come from closed forms of the equivalent linear system; the Lyapunov equation and
numerical quadrature of the PSD give the same numbers:
"""),
    code("""
methods = {m: res.car.rms(road, method=m) for m in ("lyapunov", "james", "quadrature")}
for name in st.RESPONSES:
    print(f"{name:24s}" + "".join(f"{methods[m][name]:14.8g}" for m in methods))
"""),
    md("""
### Claims of this notebook
The fixed point converges to 1e-10; the damping ratio is about 0.51 (the paper's Section VI
works at 0.3–0.5); the three RMS methods agree to 1e-8; the ride is "fairly uncomfortable to
uncomfortable" by ISO 2631-1 Annex C; the tire stays on the road (lift-off below 1e-3).
"""),
    code("""
assert res.converged and res.residual < 1e-10
assert 0.50 < res.damping_ratio < 0.53
for name in st.RESPONSES:
    ref = methods["lyapunov"][name]
    assert all(abs(methods[m][name] / ref - 1) < 1e-8 for m in methods), name
assert comfort_reaction(aw) == "fairly uncomfortable to uncomfortable"
assert res.lift_off_probability < 1e-3
"""),
]

NOTEBOOKS["02_nonlinear_characteristics"] = [
    md("""
# The strut's nonlinear forces (Figs. 3–7)

The paper's strut force is the sum of three elements of the deflection z2 = zu − zs (positive in
compression) and its velocity: the gas spring `F_k = [(V0/(V0 − A z2))^n − 1] m2 g` (Eq. 6), the
orifice `R ż2|ż2|` (Eq. 3–5) and the seals' Coulomb friction `Ff sign(ż2)`. Figures 3–5 draw
them; Figs. 6–7 the force over a sinusoidal deflection (its loops). The paper's vehicle, with
Ff = 500 N here to show the friction.
"""),
    code(
        SETUP
        + """
from suspension_tf.plots import force_characteristics_plot, hysteresis_plot
susp = st.HydropneumaticSuspension.paper(friction_force=500.0)
force_characteristics_plot(susp)
"""
    ),
    md("""
The gas spring stiffens in compression: the two-term Taylor series the paper linearizes
(Eq. 18) follows it closely only over small strokes.
"""),
    code("""
z = np.linspace(-0.06, 0.06, 1200)  # (an even count: z = 0, where both forces vanish, is skipped)
k1, k2, _ = susp.taylor_coefficients
rel = np.abs((k1 * z + k2 * z**2) / susp.spring_force(z) - 1)
within = np.min(np.abs(z[rel > 0.01]))
print(f"Taylor within 1 % of the gas law for |z2| < {within * 1e3:.1f} mm")
print(f"F_k(+40 mm) = {susp.spring_force(0.04):.0f} N, -F_k(-40 mm) = {-susp.spring_force(-0.04):.0f} N")
"""),
    md("""
### Force loops under a sinusoidal deflection (Figs. 6–7)

`z2 = a sin(2π f t)`. The orifice dissipates `(8/3) R a³ ω²` per cycle and an equivalent
linear damper `π λ a² ω`: they agree at one amplitude only, `a = 3π λ / (8 R ω)`, which is why
statistical linearization weights the amplitudes by their probability. Dashed: the equivalent
linear force of the class C road's linearization.
"""),
    code("""
road = st.ISO8608Road("C", speed=20.0)
res = st.linearize(susp, road)
hysteresis_plot(susp, [0.005, 0.01, 0.02], 1.5, equivalent=res)
"""),
    md("""
At a higher frequency the orifice force (quadratic in the velocity) fattens the loops:
"""),
    code("""
hysteresis_plot(susp, [0.005, 0.01, 0.02], 3.0, equivalent=res)
"""),
    code("""
w = 2 * np.pi * 1.5
lam2 = res.hydraulic_equivalent_damping
a_eq = 3 * np.pi * lam2 / (8 * susp.hydraulic_damping * w)
t = np.linspace(0, 1 / 1.5, 4001)
def orifice_work(a):
    v = a * w * np.cos(w * t)
    return np.trapezoid(susp.hydraulic_damping * v * np.abs(v) * v, t)
print(f"equal dissipation at a = {a_eq * 1e3:.2f} mm")
"""),
    md("""
### Claims of this notebook
The Taylor series is within 1 % of the gas law only for strokes below about 14 mm; the gas
spring pushes harder in compression than it pulls in extension; the orifice's dissipation per
cycle is `(8/3) R a³ ω²` and equals the equivalent damper's `π λ2 a² ω` at `a = 3π λ2/(8 R ω)`.
"""),
    code("""
assert 0.012 < within < 0.016
assert susp.spring_force(0.04) > -susp.spring_force(-0.04)
for a in (0.005, 0.02):
    assert abs(orifice_work(a) / (8 / 3 * susp.hydraulic_damping * a**3 * w**2) - 1) < 1e-6
assert abs(orifice_work(a_eq) / (np.pi * lam2 * a_eq**2 * w) - 1) < 1e-6
"""),
]

NOTEBOOKS["03_transfer_functions_and_psd"] = [
    md("""
# Transfer functions and PSDs of the equivalent linear car (Eq. 24–31)

Once linearized, the quarter car is linear (Eq. 24): its transfer functions from the road
displacement (Eq. 25–26) and the road's PSD give every response's PSD (Eq. 30) and RMS
(Eq. 31). The PSDs here are ISO 8608 one-sided, per Hz, temporal (the spatial PSD Gd(n) times
1/v at f = v n).
"""),
    code(
        SETUP
        + """
from suspension_tf.plots import bode_plot, psd_plot
road = st.ISO8608Road("C", speed=20.0)
res = st.linearize(st.HydropneumaticSuspension.paper(), road)
car = res.car
bode_plot(car)
"""
    ),
    code("""
psd_plot(car, road)
"""),
    md("""
The coupled modes of the equivalent car, and what the gains do at their ends: the suspension
deflection vanishes at low frequency (the car follows the road), the tire deflection tends to
the road itself above the wheel hop (the wheel no longer follows), and the body acceleration's
gain peaks between the two modes (the wheel hop is damped at 0.7, so its own peak is broad).
"""),
    code("""
(fb, zb), (fw, zw) = car.modes()
print(f"body {fb:.3f} Hz (damping ratio {zb:.3f}), wheel hop {fw:.3f} Hz (damping ratio {zw:.3f})")
f = np.logspace(-1, 2, 3001)
h = car.transfer_functions()
gain = {n: np.abs([complex(h[n](2j * np.pi * x)) for x in f]) for n in st.RESPONSES}
acc_peak = f[np.argmax(gain["body_acceleration"])]
print(f"at 0.1 Hz: suspension deflection gain {gain['suspension_deflection'][0]:.4f}; "
      f"at 100 Hz: tire deflection gain {gain['tire_deflection'][-1]:.4f}; "
      f"body acceleration gain peaks at {acc_peak:.2f} Hz")
"""),
    md("""
### The RMS three ways, and the convention of Eq. 31

The RMS follows from the Lyapunov equation, from the James integral table (closed form per
order) and from quadrature of the PSD. Eq. 31 as printed integrates a one-sided PSD over
(−∞, ∞): every variance doubles (errata E11); `convention="paper"` reproduces it.
"""),
    code("""
rms = {m: car.rms(road, method=m) for m in ("lyapunov", "james", "quadrature")}
paper = car.rms(st.ISO8608Road("C", speed=20.0, convention="paper"))
for n in st.RESPONSES:
    print(f"{n:24s} " + " ".join(f"{rms[m][n]:.8g}" for m in rms) + f"   paper's Eq. 31: x{paper[n] / rms['lyapunov'][n]:.4f}")
"""),
    md("""
### Claims of this notebook
The three RMS methods agree to 1e-8; Eq. 31 as printed multiplies every RMS by √2; the
suspension deflection's gain is below 0.05 at 0.1 Hz, the tire deflection's within 1 % of 1 at
100 Hz, and the body acceleration's peaks between the body and the wheel-hop modes.
"""),
    code("""
for n in st.RESPONSES:
    assert abs(rms["james"][n] / rms["lyapunov"][n] - 1) < 1e-8
    assert abs(rms["quadrature"][n] / rms["lyapunov"][n] - 1) < 1e-8
    assert abs(paper[n] / rms["lyapunov"][n] - np.sqrt(2)) < 1e-10
assert gain["suspension_deflection"][0] < 0.05
assert abs(gain["tire_deflection"][-1] - 1) < 0.01
assert fb < acc_peak < fw
"""),
]

NOTEBOOKS["04_statistical_linearization"] = [
    md("""
# The fixed point, step by step (Section IV, Figs. 8–9)

Each nonlinearity is replaced by its Gaussian equivalent: `λ2 = sqrt(8/π) R σ_ż2`,
`λ3 = sqrt(2/π) Ff/σ_ż2`, and for the Taylor spring `k = sqrt(k1² − 4 k2² σ_z2²)` with the mean
deflection that makes the expected spring force zero (Eq. 20–22). The variances come from the
linear car, which depends on λ and k: a fixed point. suspension_tf solves it by Newton's method
on (log λ, log k).
"""),
    code(
        SETUP
        + """
from suspension_tf.plots import iteration_plot
susp = st.HydropneumaticSuspension.paper(friction_force=500.0)
road = st.ISO8608Road("C", speed=20.0)
res = st.linearize(susp, road)
for i, (lam, k, r) in enumerate(res.history):
    print(f"iteration {i}: lambda = {lam:10.1f} N*s/m, k = {k:9.0f} N/m, residual {r:.2e}")
iteration_plot(res)
"""
    ),
    md("""
### Taylor spring against the full gas law

The full gas law (`spring="gaussian"`: `k = E[F_k']` by Gauss–Hermite quadrature) stiffens with
the stroke, the two-term Taylor spring softens: errata E21.
"""),
    code("""
with warnings.catch_warnings():
    # expected: on class E the paper's tire leaves the road (tire-lift-off), printed below
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    stiffness = {spring: [st.linearize(susp, st.ISO8608Road(c, speed=20.0),
                                       spring=spring).equivalent_stiffness for c in "ABCDE"]
                 for spring in ("taylor", "gaussian")}
    rough = st.linearize(susp, st.ISO8608Road("E"), spring="gaussian")
for spring, ks in stiffness.items():
    print(spring, [f"{k / 1e3:.1f}" for k in ks], "kN/m for classes A-E")
print("class E:", rough.warnings[0])
taylor, gas = stiffness["taylor"], stiffness["gaussian"]
"""),
    md("""
### Where the method has no answer

The Taylor spring has no real equivalent stiffness once σ_z2 exceeds k1/(2 k2); the full gas
law runs out of gas volume. Each is its own exception, with the numbers:
"""),
    code("""
small = st.HydropneumaticSuspension.paper(gas_volume=4e-4)
for spring in ("taylor", "gaussian"):
    try:
        st.linearize(small, st.ISO8608Road("E"), spring=spring)
    except st.LinearizationError as exc:
        print(f"{spring}: {type(exc).__name__}: {str(exc)[:160]}...")
        last_error = exc
"""),
    md("""
### Fig. 8: the friction's share of the damping; Fig. 9: the stiffness against roughness

The paper's Fig. 8 uses a shortcut (σ from a linear car at ξe = 0.3, γ = 0.2, and S0 in the
wrong units: errata E20); here the closed loop, with the white road the paper's Fig. 8 assumes.
"""),
    code("""
from suspension_tf.plots import friction_share_plot, stiffness_plot
from suspension_tf.design import friction_share, stiffness_study
share = friction_share(roughness=np.geomspace(1e-6, 1e-2, 25))
friction_share_plot(share)
"""),
    code("""
sty = stiffness_study(roughness=np.geomspace(1e-6, 1e-3, 13))
stiffness_plot(sty)
"""),
    md("""
### Beyond the paper: the non-Gaussian closure

The paper's Gaussian velocity makes the damper too strong: on its own vehicle the deflection
comes out 5 % low against Monte Carlo (docs/validation.md). `closure="non-gaussian"` closes
the moment equations of the whole nonlinear car instead, with a non-Gaussian density derived
from them (a Gram–Charlier series of order 8; nothing fitted, docs/theory.md section 9):
"""),
    code("""
from suspension_tf.simulation import simulate
paper = st.HydropneumaticSuspension.paper()
mc = simulate(paper, road, duration=60.0, runs=32, seed=0)  # the nonlinear car, Monte Carlo
g = st.linearize(paper, road)
ng = st.linearize(paper, road, closure="non-gaussian")
for n in ("suspension_deflection", "suspension_velocity"):
    print(f"{n}: Gaussian {100 * (g.rms[n] / mc.rms[n] - 1):+.2f} %, "
          f"non-Gaussian {100 * (ng.rms[n] / mc.rms[n] - 1):+.2f} % of Monte Carlo "
          f"(standard error {100 * mc.rms_stderr[n] / mc.rms[n]:.2f} %)")
# the closure's own error estimate, with no Monte Carlo: the change from the series' order 6 to 8
print(f"the non-Gaussian RMS values moved by up to {100 * ng.order_change:.2f} % from order 6 to 8")
"""),
    md("""
### Claims of this notebook
Newton converges in at most 4 iterations to 1e-10; the Taylor stiffness falls and the gas-law
stiffness rises with roughness; a 0.4 L gas volume on a class E road has no Gaussian-spring
solution; the friction's share falls with roughness; the stiffness grows with the load; the
non-Gaussian closure puts the deflection within 1 % of Monte Carlo where the paper's is 5 % low,
and its own error estimate (the change from the series' order 6 to 8) stays below the 2 % at which
it would warn (`derived-order-change`).
"""),
    code("""
assert res.converged and res.iterations <= 4 and res.residual < 1e-10
assert all(np.diff(taylor) < 0) and all(np.diff(gas) > 0)
assert isinstance(last_error, st.GasVolumeExhaustedError)
assert np.all(np.diff(share.share, axis=1) < 0)
assert np.all(np.diff(sty.stiffness, axis=0) > 0)
n = "suspension_deflection"
se = 3 * mc.rms_stderr[n] / mc.rms[n]
assert abs(ng.rms[n] / mc.rms[n] - 1) < 0.01 + se and g.rms[n] / mc.rms[n] - 1 < -0.04 + se
assert ng.order_change < 0.02 and "derived-order-change" not in [w.code for w in ng.warnings]
"""),
]

NOTEBOOKS["05_design_study"] = [
    md("""
# Design studies (Figs. 10–15, Section VI)

**A change of vehicle.** Figs. 10–15 of the paper are drawn for the dimensionless car of its
Table 1: ωt = 60 rad/s, μ from 6 to 18, class C at 40 km/h, the damping ratio ξe and the
frequency ratio γ varied directly (no strut). The first part of this notebook uses that car; the
sweep and the match at the end go back to the paper's strut (Table 2).
"""),
    code(
        SETUP
        + """
from suspension_tf.plots import design_chart_plot
from suspension_tf.design import design_chart
by_xi = design_chart(damping_ratio=np.linspace(0.05, 1.0, 96))
by_gamma = design_chart(frequency_ratio=np.linspace(0.05, 0.6, 111))
road = by_xi.road
print(f"class {road.road_class} at {road.speed:.4g} m/s ({3.6 * road.speed:.0f} km/h), {road.model} model")
design_chart_plot(by_xi, "relative_dynamic_load", "damping_ratio")
"""
    ),
    code("""
design_chart_plot(by_gamma, "relative_dynamic_load", "frequency_ratio")
"""),
    code("""
design_chart_plot(by_xi, "body_acceleration", "damping_ratio")
"""),
    code("""
design_chart_plot(by_gamma, "body_acceleration", "frequency_ratio")
"""),
    code("""
design_chart_plot(by_xi, "suspension_deflection", "damping_ratio")
"""),
    code("""
design_chart_plot(by_gamma, "suspension_deflection", "frequency_ratio")
"""),
    md("""
The paper's design rule: the dynamic tire load is smallest near ξe ≈ 0.3–0.5 and γ ≈ 0.1–0.2.
"""),
    code("""
x, y = by_xi.curve("relative_dynamic_load", "damping_ratio", frequency_ratio=0.2, mass_ratio=10.0)
best_xi = x[np.argmin(y)]
x, y = by_gamma.curve("relative_dynamic_load", "frequency_ratio", damping_ratio=0.3, mass_ratio=10.0)
best_gamma = x[np.argmin(y)]
print(f"smallest dynamic load at xi_e = {best_xi:.2f} (gamma 0.2) and gamma = {best_gamma:.3f} (xi_e 0.3)")
"""),
    md("""
### Back to the paper's strut: a sweep and a design match

A sweep over the orifice coefficient R and the gas volume V0 (the paper's Table 2 vehicle, class C
at 20 m/s), with comfort (Wk-weighted acceleration) and road holding beside each other; then the
R and V0 that give a target ξe and γ.
"""),
    code("""
from suspension_tf.plots import sweep_tradeoff_plot
sweep = st.sweep({"hydraulic_damping": np.linspace(0.6e5, 4e5, 30), "gas_volume": [1.5e-3, 2e-3, 3e-3]})
sweep_tradeoff_plot(sweep, "weighted_body_acceleration", "relative_dynamic_load",
                    along="hydraulic_damping", by="gas_volume")
"""),
    code("""
from suspension_tf.design import match
design = match(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"), damping_ratio=0.35,
               frequency_ratio=0.25)
check = st.linearize(design, st.ISO8608Road("C"))
print(f"R = {design.hydraulic_damping:.4g} N*s^2/m^2, V0 = {design.gas_volume * 1e3:.3f} L:"
      f" xi_e = {check.damping_ratio:.6f}, gamma = {check.frequency_ratio:.6f}")
"""),
    md("""
### Claims of this notebook
The dynamic tire load is smallest at ξe in 0.3–0.5 and γ in 0.1–0.2 (the paper's rule); on the
paper's strut a larger V0 (a softer spring) lowers the weighted acceleration at every R of the
sweep; the match hits its targets to 1e-6.
"""),
    code("""
assert 0.3 <= best_xi <= 0.5 and 0.1 <= best_gamma <= 0.2
aw = sweep.grid("weighted_body_acceleration")
assert np.all(aw[:, 2] < aw[:, 0])
assert abs(check.damping_ratio - 0.35) < 1e-6 and abs(check.frequency_ratio - 0.25) < 1e-6
"""),
]

NOTEBOOKS["06_monte_carlo_validation"] = [
    md("""
# Monte Carlo validation (Figs. 16–20, and what the paper does not do)

The paper shows time histories of its linear model (Figs. 16–20) but never checks the
linearization against the nonlinear one. Here the nonlinear quarter car (exact gas law,
orifice, friction) runs in time on ISO 8608 road realisations, and its ensemble RMS values,
with standard errors, stand beside the linearization. The runs are short unless
`SUSPENSION_TF_FULL=1` is set; docs/validation.md has the full-length grid.
"""),
    code(
        SETUP
        + """
import os
from suspension_tf.simulation import simulate, time_history, check_time_step
from suspension_tf.plots import time_history_plot, monte_carlo_plot
FULL = os.environ.get("SUSPENSION_TF_FULL") == "1"
RUNS, DURATION = (256, 300.0) if FULL else (32, 60.0)
susp = st.HydropneumaticSuspension.paper()
road = st.ISO8608Road("C", speed=20.0)
print(f"{road.describe()}; {RUNS} runs x {DURATION:g} s")
"""
    ),
    md("""
### Time histories of one run (Figs. 16–20)

The nonlinear model's, where the paper plots its linear model's. The road velocity is shown as
its mean over 10 ms: the sampled white-noise velocity itself is a solid block.
"""),
    code("""
time_history_plot(time_history(susp, road, duration=10.0, seed=1))
"""),
    md("""
### Monte Carlo against the linearization: the paper's closure and the non-Gaussian one
"""),
    code("""
mc = simulate(susp, road, duration=DURATION, runs=RUNS, seed=2026)
print(f"{mc.steps_per_second:.3g} trajectory-steps/s")
monte_carlo_plot(mc)
"""),
    code("""
ng = st.linearize(susp, road, closure="non-gaussian")
g = st.linearize(susp, road)
print(f"{'response':24s} {'Monte Carlo':>12s} {'SE %':>6s} {'Gaussian %':>11s} {'non-Gaussian %':>15s}")
for n in st.RESPONSES:
    se = 100 * mc.rms_stderr[n] / mc.rms[n]
    print(f"{n:24s} {mc.rms[n]:12.5g} {se:6.2f} {100 * (g.rms[n] / mc.rms[n] - 1):+11.2f} "
          f"{100 * (ng.rms[n] / mc.rms[n] - 1):+15.2f}")
"""),
    md("""
### The simulator itself: a linear car against its Lyapunov RMS

Road, integrator and statistics together: a linear car's Monte Carlo must match the Lyapunov
RMS within its standard errors.
"""),
    code("""
car = st.QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                    stiffness=2.7e5, damping=3.0e4)
zscores = {}
for model in ("filtered", "white"):
    m = simulate(car, st.ISO8608Road("C", model=model), duration=DURATION, runs=RUNS, seed=7)
    zscores[model] = {n: (m.rms[n] - m.prediction[n]) / m.rms_stderr[n] for n in st.RESPONSES}
    print(model, {n: round(v, 2) for n, v in zscores[model].items()})
"""),
    md("""
### Integrator error: dt against dt/2 on the same road paths
"""),
    code("""
c = check_time_step(susp, road, dt=1e-3, duration=30.0, runs=4)
for n in st.RESPONSES:
    print(f"{n:24s} {100 * c.relative_difference[n]:+.4f} % +/- {100 * c.stderr[n]:.4f} %")
"""),
    md("""
### Claims of this notebook
The paper's closure is 4–7 % low on the deflection and its velocity; the non-Gaussian closure is
within 2 % (plus three standard errors) on every response; the linear car's Monte Carlo matches
Lyapunov within 4 standard errors (ten numbers: 3 would fail by chance too often); halving dt
moves no RMS by more than 0.2 %.
"""),
    code("""
for n in ("suspension_deflection", "suspension_velocity"):
    assert -0.07 < g.rms[n] / mc.rms[n] - 1 < -0.04, n
for n in st.RESPONSES:
    assert abs(ng.rms[n] / mc.rms[n] - 1) < 0.02 + 3 * mc.rms_stderr[n] / mc.rms[n], n
assert all(abs(z) < 4 for zs in zscores.values() for z in zs.values())
assert all(abs(v) < 0.002 for v in c.relative_difference.values())
"""),
]


NOTEBOOKS["07_whole_vehicle"] = [
    md("""
# A whole vehicle: pitch and bounce of a two-axle truck

The paper linearizes one strut. A truck has a strut at every wheel, and what its engineer must
know — how the body pitches and bounces, what the driver feels in the cab far ahead of the
centre of gravity, the load on each strut — depends on the wheelbase delay: the rear wheels
meet the front wheels' road (a + b)/v later. Here every strut of a two-axle truck on one track
(a half car) is linearized at once, the delay exact (matrix exponentials, no Padé), and checked
against Monte Carlo of the nonlinear truck. SI units throughout; PSDs are one-sided, per Hz.
"""),
    code(
        SETUP
        + """
import os
import matplotlib.pyplot as plt
from suspension_tf import Axle, Strut, Vehicle
from suspension_tf.simulation.vehicle import simulate_vehicle
FULL = os.environ.get("SUSPENSION_TF_FULL") == "1"
road = st.ISO8608Road("C", speed=20.0)
front = Strut.paper()
rear = Strut.paper(gas_volume=0.0025, hydraulic_damping=1.5e5, friction_force=300.0)
truck = Vehicle(6500.0, 2.2e4, [Axle(1.8, 650.0, 7.8e5, front), Axle(-2.2, 650.0, 7.8e5, rear)],
                points={"driver": (2.6, 0.0)})
print([f"{w.name}: W = {w.static_load:.0f} N" for w in truck.wheels])
"""
    ),
    md("""
## Wheelbase filtering

The body's heave is driven by the mean of the two wheels' roads and its pitch by their
difference. With the rear input the front's delayed by τ = L/v, the heave input
(1 + e^(−jωτ))/2 vanishes at f = (2k + 1) v/(2L) and the pitch input (1 − e^(−jωτ))/L at
f = k v/L. On a truck symmetric about its centre of gravity (a = b, equal axles) heave and pitch
decouple, and the notches show in the responses themselves:
"""),
    code("""
L = 4.0
sym = Vehicle(6500.0, 2.2e4, [Axle(L / 2, 650.0, 7.8e5, front), Axle(-L / 2, 650.0, 7.8e5, front)])
res_sym = st.linearize(sym, road)
f = np.linspace(0.2, 16.0, 4000)
heave = res_sym.psd("heave_acceleration", f)
pitch = res_sym.psd("pitch_acceleration", f)
heave_zeros = [(2 * k + 1) * road.speed / (2 * L) for k in range(3)]
pitch_zeros = [k * road.speed / L for k in range(1, 4)]
fig, ax = plt.subplots(figsize=(8, 4))
ax.semilogy(f, heave, label="heave acceleration, (m/s²)²/Hz")
ax.semilogy(f, pitch, label="pitch acceleration, (rad/s²)²/Hz")
for z in heave_zeros:
    ax.axvline(z, color="C0", ls=":")
for z in pitch_zeros:
    ax.axvline(z, color="C1", ls=":")
ax.set_xlabel("frequency f, Hz")
ax.set_ylabel("one-sided PSD per Hz")
ax.set_title(f"wheelbase filtering at {road.speed:g} m/s, L = {L:g} m (dotted: predicted zeros)")
ax.legend()
plt.show()
"""),
    md("""
The dips are deep but not exact zeros: even on the symmetric truck the rear strut is not the
front strut's mirror image statistically — the front meets each bump first, the rear meets it
with the body already pitching (a causal system is not time-reversible) — so the rear strut
moves more, linearizes with other equivalents, and heave and pitch stay slightly coupled:
"""),
    code("""
for n in ("front", "rear"):
    print(f"{n}: k = {res_sym.equivalent_stiffness[n]:.5g} N/m, lambda = "
          f"{res_sym.equivalent_damping[n]:.5g} N s/m, deflection "
          f"{1e3 * res_sym.rms[n + '.suspension_deflection']:.3f} mm RMS")
"""),
    md("""
## The driver's comfort against his position

Body points are outputs: their vertical acceleration z̈ + x θ̈ and its ISO 2631-1 Wk-weighted RMS
(the weighting filter in series with each partial response, so the delay stays exact). One
linearization gives them all:
"""),
    code("""
xs = np.arange(-3.0, 3.51, 0.25)
seats = Vehicle(truck.body_mass, truck.pitch_inertia, truck.axles,
                points={f"x={x:+.2f}": (float(x), 0.0) for x in xs})
res_seats = st.linearize(seats, road)
comfort = np.array([res_seats.rms[f"x={x:+.2f}.weighted_acceleration"] for x in xs])
best = xs[np.argmin(comfort)]
res = st.linearize(truck, road)
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(xs, comfort, "o-")
ax.axvline(2.6, color="k", ls="--", label="the cab, x = 2.6 m")
ax.set_xlabel("position x forward of the centre of gravity, m")
ax.set_ylabel("Wk-weighted acceleration, m/s² RMS")
ax.legend()
plt.show()
print(f"smoothest seat at x = {best:+.2f} m: {comfort.min():.3f} m/s²; the cab: "
      f"{res.rms['driver.weighted_acceleration']:.3f} m/s² (ISO 2631-1 Wk)")
"""),
    md("""
## The struts front and rear

Each strut is charged for its own static load (the lever rule), and linearized at its own
deflection and velocity: the equivalent stiffness and damping differ front and rear, and so do
the dynamic tire loads.
"""),
    code("""
print(f"{'wheel':6s} {'W (N)':>8s} {'k (N/m)':>10s} {'lambda (N s/m)':>15s} {'dyn. tire load (N RMS)':>23s} {'P(lift-off)':>12s}")
for w in truck.wheels:
    n = w.name
    force = res.rms[f"{n}.relative_dynamic_load"] * (w.static_load + w.unsprung_mass * truck.gravity)
    print(f"{n:6s} {w.static_load:8.0f} {res.equivalent_stiffness[n]:10.4g} "
          f"{res.equivalent_damping[n]:15.4g} {force:23.4g} {res.lift_off_probability[n]:12.3g}")
"""),
    md("""
## Linearization against Monte Carlo

The nonlinear truck in time: each run draws its own road in space, the rear axle reading exactly
the profile the front read τ earlier. The runs are short unless `SUSPENSION_TF_FULL=1`;
docs/validation.md has twelve vehicles at full length.
"""),
    code("""
runs, duration = (128, 120.0) if FULL else (32, 60.0)
mc = simulate_vehicle(truck, road, duration=duration, runs=runs, seed=3)
keys = list(mc.rms)
err = np.array([100 * (mc.prediction[k] / mc.rms[k] - 1) for k in keys])
se = np.array([100 * mc.rms_stderr[k] / mc.rms[k] for k in keys])
fig, ax = plt.subplots(figsize=(8, 4))
ax.barh(keys, err, xerr=3 * se, color="C2")
ax.axvline(0, color="k", lw=0.8)
ax.set_xlabel("linearized / Monte Carlo − 1, % (bars: ±3 standard errors)")
plt.tight_layout()
plt.show()
for k, e, s in zip(keys, err, se):
    print(f"{k:32s} {e:+6.2f} % ± {s:.2f} %")
"""),
    md("""
The errors are the Gaussian closure's, strut by strut: the deflection and its velocity low by
about 5 %, the accelerations and the tire within about 2 % — the quarter car's documented
accuracy.

## The corner closure

`closure="non-gaussian"` takes each strut's force as the derived closure (nothing fitted) finds
it in the strut's corner — the strut, wheel and tire under the strut's static load, on the same
track — regressed on every state of the corner and put back in the truck, the force it leaves
added to the body's accelerations (docs/theory.md, section 10; docs/vehicle-closure.md measures
it on a development set and a test set of whole vehicles). Against the same Monte Carlo:
"""),
    code("""
ng = st.linearize(truck, road, closure="non-gaussian")
err_ng = np.array([100 * (ng.rms[k] / mc.rms[k] - 1) for k in keys])
fig, ax = plt.subplots(figsize=(8, 4))
y = np.arange(len(keys))
ax.barh(y + 0.2, err, height=0.4, xerr=3 * se, color="C2", label="Gaussian (the paper's method)")
ax.barh(y - 0.2, err_ng, height=0.4, xerr=3 * se, color="C1", label="corner closure")
ax.set_yticks(y, keys)
ax.axvline(0, color="k", lw=0.8)
ax.set_xlabel("linearized / Monte Carlo − 1, % (bars: ±3 standard errors)")
ax.legend()
plt.tight_layout()
plt.show()
for k, e, g, s in zip(keys, err_ng, err, se):
    print(f"{k:32s} corner {e:+6.2f} %, Gaussian {g:+6.2f} % (± {s:.2f} %)")
for n in truck.wheel_names:
    m, sm = mc.mean[n + ".suspension_deflection"], mc.mean_stderr[n + ".suspension_deflection"]
    print(f"{n} mean deflection: Monte Carlo {1e3 * m:+.3f} ± {1e3 * sm:.3f} mm, corner "
          f"{1e3 * ng.mean_deflection[n]:+.3f} mm, Gaussian {1e3 * res.mean_deflection[n]:+.3f} mm")
"""),
    code("""
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY
acc = DOCUMENTED_ACCURACY["gaussian"]
half = road.speed / (2 * L)  # from a zero of one input to the next zero of the other
for z in heave_zeros:  # each PSD dips at its predicted zeros, against its level between
    assert res_sym.psd("heave_acceleration", [z])[0] < 1e-2 * res_sym.psd("heave_acceleration", [z + half])[0]
for z in pitch_zeros:
    assert res_sym.psd("pitch_acceleration", [z])[0] < 1e-2 * res_sym.psd("pitch_acceleration", [z - half])[0]
assert res_sym.equivalent_damping["front"] < res_sym.equivalent_damping["rear"]
assert -3.0 < best < 3.5 and res.rms["driver.weighted_acceleration"] > 1.1 * comfort.min()
assert res.equivalent_stiffness["front"] != res.equivalent_stiffness["rear"]
for k, e, s in zip(keys, err, se):
    kind = k.split(".")[-1]
    tol = 100 * acc.get(kind, acc["body_acceleration"]) + 3 * s
    assert abs(e) < tol, (k, e, tol)
for k, e, g, s in zip(keys, err_ng, err, se):  # the corner closure: the quarter car's 2 %
    assert abs(e) < 2.0 + 3 * s, (k, e)
    if k.endswith(("suspension_deflection", "suspension_velocity")):
        assert abs(e) < abs(g), (k, e, g)
"""),
]


NOTEBOOKS["08_measured_roads"] = [
    md("""
# Measured roads: class, IRI, spectrum, and the suspension's response on that very road

A ride engineer has measured longitudinal profiles, not ISO 8608 classes. Here a profile is read,
classified (its ISO 8608 fit: roughness Gd(n0), waviness w, class), rated (its International
Roughness Index, ASTM E1926), and then drives the paper's suspension: in the frequency domain on
its *measured* spectrum, on the ISO road fitted to it, and in Monte Carlo replaying the profile
itself. The profile shipped with the package is synthetic (made by
`docs/make_example_profile.py`, a Gaussian class C road, 5 km at 0.25 m); `st.RoadProfile.read`
reads a real one the same way. PSDs here are ISO 8608's: one-sided, spatial, m³ per cycle/m.
"""),
    code("""
%matplotlib inline
import numpy as np
import suspension_tf as st
from suspension_tf.road import example_profile, spectral_iri
from suspension_tf.plots import profile_plot, profile_psd_plot, iri_plot

profile = example_profile()  # or st.RoadProfile.read("my_profile.csv", units=("m", "mm"))
fit = profile.fit_iso8608(two_slope=True)
rated = profile.iri(segment_length=500.0)
print(f"{profile.length:.0f} m at {profile.spacing} m spacing")
print(f"ISO 8608 class {fit.road_class}: Gd(n0) = {fit.roughness * 1e6:.0f}e-6 m^3, "
      f"w = {fit.waviness:.2f} (95 % {fit.waviness_interval[0]:.2f}-{fit.waviness_interval[1]:.2f}), "
      f"over {fit.band[0]:.3f}-{fit.band[1]:.2f} cycles/m")
print(f"two slopes: w1 = {fit.waviness_low:.2f} below n0, w2 = {fit.waviness_high:.2f} above")
print(f"IRI = {rated.iri:.2f} m/km over the whole profile")
profile_plot(profile)
"""),
    code("""
profile_psd_plot(profile.psd(), fit)
"""),
    md("""
### IRI per segment, and the IRI the spectrum predicts

For a Gaussian profile the golden car's rectified slope is Gaussian too, so its mean is √(2/π)
times its standard deviation: the spectrum alone predicts the IRI. Segment by segment the IRI
scatters about it, as any 500 m of a random road does.
"""),
    code("""
n0 = 0.1
# the IRI of the fitted road sampled as this profile is (folded about 1/h, interpolated)
predicted = spectral_iri(lambda n: fit.roughness * (n / n0) ** -fit.waviness,
                         band=(0.011, 2.83), spacing=profile.spacing)
print(f"IRI measured {rated.iri:.2f} m/km, predicted from the fitted spectrum {predicted:.2f} m/km")
for start, end, value in rated.segments:
    print(f"  {start:6.0f}-{end:6.0f} m   {value:.2f} m/km")
iri_plot(rated)
"""),
    md("""
### The suspension on this road

`st.MeasuredRoad` turns the profile into the road under the wheel at a speed: its measured
one-sided PSD G(f) = Gd(f/v)/v (m²/Hz). That spectrum is not rational, so `linearize` integrates
the response spectra over frequency (quadrature) at every step of the fixed point; the fitted
ISO 8608 road (w = 2, the classes' slope) is one argument away, and shows what the idealisation
costs. `simulate` replays the profile itself: each run drives the nonlinear car over the next
stretch of the road.
"""),
    code("""
susp = st.HydropneumaticSuspension.paper()
road = st.MeasuredRoad(profile, speed=20.0)
measured = st.linearize(susp, road, spring="gaussian")
fitted = st.linearize(susp, road.iso8608(), spring="gaussian")

from suspension_tf.simulation import simulate
mc = simulate(susp, road, duration=30.0, runs=8, transient=5.0)  # 8 consecutive 600 m stretches
names = ["body_acceleration", "suspension_deflection", "suspension_velocity", "tire_deflection",
         "relative_dynamic_load"]
units = {"body_acceleration": "m/s^2", "suspension_deflection": "m", "suspension_velocity": "m/s",
         "tire_deflection": "m", "relative_dynamic_load": "1"}
print(f"{'RMS':24s} {'measured spectrum':>18s} {'fitted ISO road':>16s} {'Monte Carlo':>16s}")
for n in names:
    print(f"{n:24s} {measured.rms[n]:14.4g} {units[n]:>3s} {fitted.rms[n]:12.4g} {units[n]:>3s} "
          f"{mc.rms[n]:9.4g} ± {mc.rms_stderr[n]:.2g} {units[n]}")
"""),
    md("""
The Gaussian linearization's known errors (docs/validation.md: the deflection and its velocity
low by 5–7 %, the body acceleration and tire within about 2 %) are the same on the measured road
as on ISO roads; the fitted ISO road differs from the measured spectrum by what the profile's
own spectrum departs from the class line.
"""),
    code("""
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY
assert fit.road_class == "C" and abs(fit.waviness - 2.0) < 0.15
assert abs(rated.iri / predicted - 1) < 0.05
assert len(rated.segments) == 10
for n in names:
    tol = DOCUMENTED_ACCURACY["gaussian"][n] + 3 * mc.rms_stderr[n] / mc.rms[n]
    assert abs(measured.rms[n] / mc.rms[n] - 1) < tol, n
    assert abs(measured.rms[n] / fitted.rms[n] - 1) < 0.05, n
"""),
]


NOTEBOOKS["09_tire_lift_off"] = [
    md("""
# When the wheel leaves the road: the unilateral tire and the derived closure's limits

The paper's tire pulls the wheel down as readily as it pushes it up. A real tire only pushes:
`tire_contact="unilateral"` clips its force at zero, and on rough roads the wheel then spends
part of the time in the air. Here two passenger-car corners on a class D road (both from the
lift-off development grid of docs/derived-closure.md, rounded): one off the road under 2 % of the
time, one about 8 %. Each runs in Monte Carlo (the nonlinear car with the clipped tire), through
the paper's Gaussian linearization with the full gas law, and through the derived closure
(`closure="non-gaussian"`, docs/theory.md section 9), whose warnings say where its accuracy has
not been shown. The Monte Carlo runs are short unless `SUSPENSION_TF_FULL=1` is set.
"""),
    code(
        SETUP
        + """
import os
import matplotlib.pyplot as plt
from suspension_tf.simulation import simulate, time_history, max_time_step
FULL = os.environ.get("SUSPENSION_TF_FULL") == "1"
RUNS, DURATION = (128, 240.0) if FULL else (32, 60.0)
designs = {
    "8 % off the road": (st.HydropneumaticSuspension(
        sprung_mass=409.2, unsprung_mass=46.06, tire_stiffness=2.895e5, piston_area=5.476e-4,
        gas_volume=2.424e-4, hydraulic_damping=26605.0, friction_force=78.68,
        tire_contact="unilateral"), st.ISO8608Road("D", speed=22.15)),
    "2 % off the road": (st.HydropneumaticSuspension(
        sprung_mass=307.3, unsprung_mass=56.69, tire_stiffness=2.090e5, piston_area=5.652e-4,
        gas_volume=3.280e-4, compression_damping=3457.7, rebound_damping=6951.8,
        friction_force=82.39, tire_contact="unilateral"), st.ISO8608Road("D", speed=15.65)),
}
print(f"{RUNS} runs x {DURATION:g} s of Monte Carlo per design")
"""
    ),
    md("""
### Monte Carlo, the Gaussian linearization and the derived closure

Errors against Monte Carlo in %, with the Monte Carlo's standard error; the mean deflection
(m) is the strut's mean extension under the ride, the time off the road a fraction. The
warnings are what `linearize` attaches to its result (docs/validity.md).
"""),
    code("""
rows = {}
for name, (susp, road) in designs.items():
    dt = min(1e-3, 0.5 * max_time_step(susp, road))
    with warnings.catch_warnings():
        # expected: these light corners lie outside the paper's truck's box, and the warnings
        # the derived closure attaches to its result are printed below
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        mc = simulate(susp, road, duration=DURATION, runs=RUNS, dt=dt, seed=5)
        gauss = st.linearize(susp, road, spring="gaussian")
        derived = st.linearize(susp, road, closure="non-gaussian")
    rows[name] = (mc, gauss, derived)
    print(f"{name}: Monte Carlo off the road {mc.events['lift_off_fraction']:.4f}, "
          f"the derived closure {derived.lift_off_fraction:.4f}")
    print(f"  {'response':24s} {'SE %':>6s} {'Gaussian %':>11s} {'derived %':>10s}")
    for n in st.RESPONSES:
        print(f"  {n:24s} {100 * mc.rms_stderr[n] / mc.rms[n]:6.2f} "
              f"{100 * (gauss.rms[n] / mc.rms[n] - 1):+11.2f} "
              f"{100 * (derived.rms[n] / mc.rms[n] - 1):+10.2f}")
    print(f"  mean deflection: Monte Carlo {mc.mean_deflection:+.5f} ± "
          f"{mc.mean_stderr['suspension_deflection']:.1e} m, Gaussian {gauss.mean_deflection:+.5f} m, "
          f"derived {derived.mean_deflection:+.5f} m")
    print("  the derived closure warns:", ", ".join(w.code for w in derived.warnings))
"""),
    code("""
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), sharey=True)
labels = [n.replace("_", " ") for n in st.RESPONSES] + ["mean deflection"]
x = np.arange(len(labels))
for ax, (name, (mc, gauss, derived)) in zip(axes, rows.items()):
    for shift, res, label in ((-0.2, gauss, "Gaussian linearization"),
                              (0.2, derived, "derived closure")):
        err = [100 * (res.rms[n] / mc.rms[n] - 1) for n in st.RESPONSES]
        err.append(100 * (res.mean_deflection / mc.mean_deflection - 1))
        ax.bar(x + shift, np.clip(err, -60, 60), width=0.4, label=label)
        for xi, e in zip(x + shift, err):
            if abs(e) > 60:  # the clipped bars carry their value
                ax.text(xi, 52 * np.sign(e), f"{e:+.0f} %", ha="center", va="center",
                        fontsize=8, rotation=90, color="w")
    ax.axhspan(-2, 2, color="0.85", zorder=0, label="the 2 % bar (RMS)")
    ax.set_xticks(x, labels, rotation=35, ha="right")
    ax.set_title(name)
    ax.set_ylim(-60, 60)
axes[0].set_ylabel("error against Monte Carlo, % (clipped at ±60)")
axes[0].legend(fontsize=8)
fig.tight_layout()
"""),
    md("""
On the design that stays on the road 98 % of the time the derived closure meets the bar on every
output, the mean deflection included, where the Gaussian linearization misses the deflection by
more than a tenth. With the wheel off the road 8 % of the time its RMS values stay within a few
per cent, but its mean deflection is about twice Monte Carlo's; it says so (`derived-lift-off`,
`derived-order-change`). The next cell shows why.

### The flight: a ridge in the density

In the air the tire carries nothing, so both masses fall freely and the strut's whole force
vanishes: its gas spring is balanced by the orifice, and the strut extends at the terminal
velocity v_t(z2) at which that balance holds, reached within the orifice's time constant (about
2 ms here). The Monte Carlo samples in flight lie on that curve: a ridge of the joint density
that a smooth series about one Gaussian smears, and with it the orifice's mean force, which sets
the mean deflection.
"""),
    code("""
susp, road = designs["8 % off the road"]
h = time_history(susp, road, duration=10.0, dt=min(1e-3, 0.5 * max_time_step(susp, road)), seed=3)
weight = (susp.sprung_mass + susp.unsprung_mass) * susp.gravity
flight = susp.tire_stiffness * h.tire_deflection < -weight
z2, v = h.suspension_deflection, h.suspension_velocity

# the strut's extension velocity where its whole force vanishes, m/s
on_ridge = np.mean(np.abs(v[flight] / susp.terminal_velocity(z2[flight]) - 1) < 0.1)
grid = np.linspace(z2.min(), z2.max(), 200)
fig, ax = plt.subplots(figsize=(6.5, 4.2))
ax.plot(1e3 * z2[~flight], v[~flight], ".", ms=1, color="0.7", label="on the road")
ax.plot(1e3 * z2[flight], v[flight], ".", ms=2, color="tab:red", label="in the air")
ax.plot(1e3 * grid, susp.terminal_velocity(grid), color="k", lw=1.2, label="terminal velocity v_t(z2)")
ax.set_xlabel("suspension deflection z2, mm")
ax.set_ylabel("suspension velocity dz2/dt, m/s")
ax.set_title("8 % off the road: 10 s of one Monte Carlo run")
ax.legend(markerscale=6, fontsize=8)
print(f"off the road {flight.mean():.3f} of these 10 s; {100 * on_ridge:.0f} % of the flight "
      "samples within 10 % of v_t")
"""),
    md("""
### Claims of this notebook
On the design off the road 2 % of the time the derived closure puts every RMS value within 2 %
and the mean deflection within 5 % of Monte Carlo (each plus three standard errors), and the time
off the road within a fifth, where the Gaussian linearization misses the deflection by more than
10 %; on the design off the road 8 % of the time its mean deflection is more than 50 % too large
and it warns `derived-lift-off` and `derived-order-change`; there at least 85 % of the flight
samples lie within 10 % of the terminal velocity.
"""),
    code("""
mc, gauss, derived = rows["2 % off the road"]
for n in st.RESPONSES:
    assert abs(derived.rms[n] / mc.rms[n] - 1) < 0.02 + 3 * mc.rms_stderr[n] / mc.rms[n], n
se = mc.mean_stderr["suspension_deflection"]
assert abs(derived.mean_deflection - mc.mean_deflection) < 0.05 * abs(mc.mean_deflection) + 3 * se
assert abs(derived.lift_off_fraction / mc.events["lift_off_fraction"] - 1) < 0.2
assert gauss.rms["suspension_deflection"] / mc.rms["suspension_deflection"] - 1 < -0.10
mc, gauss, derived = rows["8 % off the road"]
assert derived.mean_deflection / mc.mean_deflection - 1 > 0.5
assert {"derived-lift-off", "derived-order-change"} <= {w.code for w in derived.warnings}
assert on_ridge >= 0.85
"""),
]


def main():
    OUT.mkdir(exist_ok=True)
    for name, cells in NOTEBOOKS.items():
        nb = nbformat.v4.new_notebook()
        nb.cells = cells
        for i, cell in enumerate(nb.cells):
            # ids from the notebook's name and the cell's place: no diff when nothing changed
            cell["id"] = f"{name[:2]}-{i:03d}"
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                     "language": "python"}  # fmt: skip
        nbformat.write(nb, OUT / f"{name}.ipynb")
        print(f"wrote notebooks/{name}.ipynb")
    for old in ("monte_carlo_validation.ipynb",):
        path = OUT / old
        if path.exists():
            path.unlink()
            print(f"removed notebooks/{old} (now 06_monte_carlo_validation)")


if __name__ == "__main__":
    main()
