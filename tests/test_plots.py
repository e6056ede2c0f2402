import re

import numpy as np
import pytest

from suspension_tf import ISO8608Road, QuarterCar
from suspension_tf.plots import bode_plot, psd_plot

CAR = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0, unsprung_mass=650.0)
UNIT = re.compile(r"\(.+\)")


def test_bode_axes_are_labelled_in_si():
    fig = bode_plot(CAR)
    axes = fig.axes
    assert len(axes) == 10
    for ax in axes:
        assert UNIT.search(ax.get_ylabel())
    gain, phase_ax = fig.bode_axes["body_acceleration"]
    assert phase_ax.get_xlabel() == "Frequency f (Hz)"
    assert gain.get_ylabel() == "Gain |H| (m/s² per m)"
    assert gain.get_title() == "Body acceleration / road"
    # at most three panels a row
    assert len({round(ax.get_position().x0, 3) for ax in axes}) <= 3
    # the phase is wrapped, and is the transfer function's
    f = phase_ax.lines[0].get_xdata()
    phase = phase_ax.lines[0].get_ydata()
    assert np.nanmin(phase) >= -180.0 and np.nanmax(phase) <= 180.0
    h = CAR.transfer_functions()["body_acceleration"]
    assert phase[300] == pytest.approx(np.degrees(np.angle(complex(h(2j * np.pi * f[300])))))
    velocity = fig.bode_axes["suspension_velocity"][1].lines[0].get_ydata()
    assert np.nanmin(velocity) >= -180.0  # unwrapped it reached -440
    # no line across a wrap: every step of the drawn phase is under 180 degrees
    for _, ax in fig.bode_axes.values():
        y = ax.lines[0].get_ydata()
        steps = np.abs(np.diff(y))
        assert np.all(steps[np.isfinite(steps)] < 180.0)
    # the two modes are marked
    modes = [fn for fn, _ in CAR.modes()]
    marked = [ln.get_xdata()[0] for ln in gain.lines[1:]]
    assert marked == pytest.approx(modes)
    # the plotted magnitude is the transfer function's
    line = gain.lines[0]
    f, mag = line.get_xdata(), line.get_ydata()
    h = CAR.transfer_functions()["body_acceleration"]
    assert abs(abs(complex(h(2j * 3.141592653589793 * f[100]))) / mag[100] - 1) < 1e-12


def test_psd_plot_has_road_and_responses():
    road = ISO8608Road("C")
    fig = psd_plot(CAR, road, outputs=["body_acceleration", "tire_deflection"])
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3
    assert visible[0].get_ylabel() == "Road displacement PSD (m²/Hz)"
    assert visible[1].get_ylabel() == "Body acceleration PSD ((m/s²)²/Hz)"
    title = fig._suptitle.get_text()
    assert "one-sided per Hz" in title and "m²/Hz" in title and "m^3" not in title
    assert visible[0].get_xlim()[1] >= 80.0  # the Wk weighting's band
    wk = visible[1].lines[1]  # the Wk-weighted body acceleration beside it
    assert wk.get_label() == "ISO 2631-1 Wk-weighted"
    for ax in visible:  # no decades of empty tail
        lo, hi = ax.get_ylim()
        assert hi / lo <= 3e6 + 1
    from suspension_tf.linear.spectra import response_psd

    f = visible[2].lines[0].get_xdata()
    assert np.allclose(visible[2].lines[0].get_ydata(),
                       response_psd(CAR, road, f)["tire_deflection"], rtol=1e-12)  # fmt: skip
    for ax in visible:
        assert ax.get_xlabel() == "Frequency f (Hz)"


def test_time_history_and_monte_carlo_plots():
    from suspension_tf import HydropneumaticSuspension
    from suspension_tf.plots import monte_carlo_plot, time_history_plot
    from suspension_tf.simulation import simulate, time_history

    susp = HydropneumaticSuspension.paper()
    hist = time_history(susp, duration=1.0, transient=0.2)
    fig = time_history_plot(hist)
    assert len(fig.axes) == 6
    assert [ax.get_ylabel() for ax in fig.axes] == [
        "Road displacement (mm)", "Road velocity (m/s)", "Displacement (mm)", "Deflection (mm)",
        "Body acceleration (m/s²)", "Relative dynamic load (-)"]  # fmt: skip
    # the road velocity is the 10 ms mean (the displacement's change over the window), not the
    # raw sampled white noise
    tv, vr = fig.axes[1].lines[0].get_xdata(), fig.axes[1].lines[0].get_ydata()
    zr, dt = hist.road_displacement, hist.time[1] - hist.time[0]
    assert vr[3] == pytest.approx((zr[40] - zr[30]) / (10 * dt), rel=1e-12)
    assert tv.size == (hist.time.size - 1) // 10
    assert np.std(vr) < 0.5 * np.std(hist.road_velocity)
    assert fig.axes[-1].get_xlabel() == "Time t (s)"
    # the plotted road is the history's, in mm
    assert abs(fig.axes[0].lines[0].get_ydata()[5] - hist.road_displacement[5] * 1e3) < 1e-12
    mc = simulate(susp, duration=2.0, transient=0.2, runs=3)
    fig = monte_carlo_plot(mc)
    ax = fig.axes[0]
    assert ax.get_ylabel() == "Linearized RMS / Monte Carlo RMS − 1 (%)"
    assert not ax.patches  # points with error bars, no bars of Monte Carlo at 1
    points = ax.lines[1].get_ydata()  # (the zero line is the first)
    pred = [100 * (mc.prediction[n] / mc.rms[n] - 1) for n in mc.rms]
    assert list(points) == pytest.approx(pred)
    # the labels stand beside the points, not on the error bars' caps
    assert all(t.get_position() != t.xy and t.get_ha() == "left" for t in ax.texts)
    absolute = monte_carlo_plot(mc, absolute=True)
    first = absolute.axes[0]
    assert first.get_ylabel() == "RMS (m/s²)" and len(absolute.axes) == 5
    assert first.lines[0].get_ydata()[0] == pytest.approx(mc.rms["body_acceleration"])


def test_study_plots_label_and_plot_the_data():
    from suspension_tf.design.studies import design_chart, friction_share, stiffness_study
    from suspension_tf.plots import design_chart_plot, friction_share_plot, stiffness_plot

    fs = friction_share(roughness=np.geomspace(1e-5, 1e-2, 9), friction_forces=[500.0, 1000.0])
    fig = friction_share_plot(fs)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_ylim() == (0.0, 1.0)
    assert ax.get_xlabel() == "Road roughness Gd(n0) at n0 = 0.1 cycles/m (m³)"
    assert ax.get_ylabel() == "Friction share of damping λ3/λ (-)"
    assert "Fig. 8" in ax.get_title() and "friction" in ax.get_title()
    assert np.allclose(ax.lines[1].get_ydata(), fs.share[1])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["Ff = 500 N", "Ff = 1000 N"]

    sty = stiffness_study(roughness=np.geomspace(1e-5, 1e-3, 5), sprung_masses=[3250.0])
    ax = stiffness_plot(sty).axes[0]
    assert ax.get_ylabel() == "Equivalent stiffness k (kN/m)"
    assert np.allclose(ax.lines[0].get_ydata(), sty.stiffness[0] / 1e3)

    chart = design_chart(damping_ratio=np.linspace(0.1, 0.8, 8))
    fig = design_chart_plot(chart, "suspension_deflection", "damping_ratio")
    a, b = fig.axes[:2]
    assert a.get_ylabel() == "Suspension deflection RMS (mm)"
    assert a.get_xlabel() == b.get_xlabel() == "Damping ratio ξe (-)"
    assert "[Fig. 14]" in fig._suptitle.get_text()
    _, y = chart.curve("suspension_deflection", "damping_ratio", frequency_ratio=0.3)
    assert np.allclose(a.lines[2].get_ydata(), y * 1e3)  # γ = 0.3 is Table 1's third value
    _, y = chart.curve("suspension_deflection", "damping_ratio", frequency_ratio=0.2,
                       mass_ratio=18.0)  # fmt: skip
    assert np.allclose(b.lines[3].get_ydata(), y * 1e3)
    # legends sit outside the axes (right of them), not over the data
    for ax in (a, b):
        assert ax.get_legend()._bbox_to_anchor.x0 > ax.get_window_extent().x1 - 1


def test_force_characteristics_plot_draws_the_element_forces():
    from suspension_tf import HydropneumaticSuspension
    from suspension_tf.plots import force_characteristics_plot

    s = HydropneumaticSuspension.paper(friction_force=400.0)
    fig = force_characteristics_plot(s)
    a, b = fig.axes[:2]
    assert a.get_xlabel() == "Suspension deflection z2 (mm, + compression)"
    assert a.get_ylabel() == "Spring force F_k (kN)"
    assert b.get_ylabel() == "Damper force F_d (kN)"
    z = a.lines[0].get_xdata() / 1e3
    assert np.allclose(a.lines[0].get_ydata(), s.spring_force(z) / 1e3, rtol=1e-12)
    k1, k2, _ = s.taylor_coefficients
    assert np.allclose(a.lines[1].get_ydata(), (k1 * z + k2 * z * z) / 1e3, rtol=1e-12)
    v = b.lines[-1].get_xdata()
    total = s.hydraulic_damping * v * np.abs(v) + 400.0 * np.sign(v)
    assert np.allclose(b.lines[-1].get_ydata(), total / 1e3, rtol=1e-12)
    assert [t.get_text() for t in b.get_legend().get_texts()][-1] == "total damper force"
    for ax in (a, b):  # legends inside the axes: no white gap beside them
        assert ax.get_legend()._bbox_to_anchor is None
    # the friction, tiny beside the orifice at 0.5 m/s, shows in its own zoom
    inset = b.child_axes[0]
    friction = inset.lines[0].get_ydata()
    assert np.nanmax(np.abs(friction)) == pytest.approx(0.4)
    lo, hi = inset.get_ylim()
    assert hi - lo < 5 * 0.4  # the zoom's range is of the friction's size


def test_iteration_ticks_are_integers_and_stiffness_trend_shows():
    from suspension_tf import HydropneumaticSuspension, linearize
    from suspension_tf.design import stiffness_study
    from suspension_tf.plots import iteration_plot, stiffness_plot

    fig = iteration_plot(linearize(HydropneumaticSuspension.paper()))
    ticks = fig.axes[0].get_xticks()
    assert np.allclose(ticks, np.round(ticks))
    sty = stiffness_study(roughness=np.geomspace(1e-6, 1e-3, 7))
    fig = stiffness_plot(sty)
    rel = fig.axes[1]
    assert rel.get_ylabel() == "k / k1 − 1 (%)"
    y = np.concatenate([ln.get_ydata() for ln in rel.lines if len(ln.get_ydata()) == 7])
    lo, hi = rel.get_ylim()
    assert (np.ptp(y)) > 0.3 * (hi - lo)  # the trend fills the axis


def test_sweep_tradeoff_plot_draws_each_curve_with_an_arrow():
    import suspension_tf as st
    from suspension_tf.plots import sweep_tradeoff_plot

    res = st.sweep({"hydraulic_damping": [1e5, 2e5, 3e5], "gas_volume": [1.5e-3, 3e-3]})
    fig = sweep_tradeoff_plot(res)
    ax = fig.axes[0]
    assert len(ax.lines) == 2 and len(ax.texts) == 2  # two curves, an arrow each
    assert np.allclose(ax.lines[0].get_xdata(), res.grid("weighted_body_acceleration")[:, 0])
    assert "arrows: hydraulic damping increasing" in ax.get_title()


def test_hysteresis_plot_loops_and_equivalent():
    from suspension_tf import HydropneumaticSuspension, linearize
    from suspension_tf.plots import hysteresis_plot

    s = HydropneumaticSuspension.paper()
    res = linearize(s)
    fig = hysteresis_plot(s, [0.01, 0.02], 1.5, equivalent=res)
    ax = fig.axes[0]
    assert ax.get_ylabel() == "Strut force F (kN)" and "Figs. 6–7" in ax.get_title()
    assert len(ax.lines) == 4
    z, f = ax.lines[2].get_xdata() / 1e3, ax.lines[2].get_ydata() * 1e3  # a = 20 mm, nonlinear
    t = np.linspace(0, 1 / 1.5, z.size)
    v = 0.02 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * t)
    assert np.allclose(f, s.spring_force(z) + s.damper_force(v), rtol=1e-10)
    # the dissipated energy per cycle (the loop's area) of the orifice: (8/3) R a³ ω²
    area = np.trapezoid(f, z)  # ∮ F dz = ∫ F ż dt
    w = 2 * np.pi * 1.5
    assert area == pytest.approx(8 / 3 * s.hydraulic_damping * 0.02**3 * w**2, rel=2e-3)
    lin = ax.lines[3].get_ydata() * 1e3
    assert np.allclose(lin, res.equivalent_stiffness * z + res.equivalent_damping * v)


def test_iteration_plot_shows_the_history():
    from suspension_tf import HydropneumaticSuspension, linearize
    from suspension_tf.plots import iteration_plot

    res = linearize(HydropneumaticSuspension.paper())
    fig = iteration_plot(res)
    a, b, c = fig.axes[:3]
    hist = np.array(res.history)
    assert np.allclose(a.lines[0].get_ydata(), hist[:, 0] / 1e3)
    assert np.allclose(b.lines[0].get_ydata(), hist[:, 1] / 1e3)
    assert c.get_yscale() == "log" and c.get_ylabel() == "Relative residual (-)"
    assert a.get_xlabel() == "Newton iteration"
