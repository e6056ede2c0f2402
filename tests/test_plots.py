import re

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
    assert axes[-1].get_xlabel() == "Frequency f (Hz)"
    assert "m/s² per m" in axes[0].get_ylabel()
    # the plotted magnitude is the transfer function's
    line = axes[0].lines[0]
    f, mag = line.get_xdata(), line.get_ydata()
    h = CAR.transfer_functions()["body_acceleration"]
    assert abs(abs(complex(h(2j * 3.141592653589793 * f[100]))) / mag[100] - 1) < 1e-12


def test_psd_plot_has_road_and_responses():
    road = ISO8608Road("C")
    fig = psd_plot(CAR, road, outputs=["body_acceleration", "tire_deflection"])
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3
    assert visible[0].get_ylabel() == "PSD (m²/Hz)"
    assert visible[1].get_ylabel() == "PSD ((m/s²)²/Hz)"
    assert "One-sided PSDs per Hz" in fig._suptitle.get_text()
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
    assert [ax.get_ylabel() for ax in fig.axes] == ["(mm)", "(m/s)", "(mm)", "(mm)", "(m/s²)",
                                                    "(1)"]  # fmt: skip
    assert fig.axes[-1].get_xlabel() == "Time t (s)"
    # the plotted road is the history's, in mm
    assert abs(fig.axes[0].lines[0].get_ydata()[5] - hist.road_displacement[5] * 1e3) < 1e-12
    mc = simulate(susp, duration=2.0, transient=0.2, runs=3)
    fig = monte_carlo_plot(mc)
    ax = fig.axes[0]
    assert ax.get_ylabel() == "RMS / Monte Carlo RMS (-)"
    heights = [p.get_height() for p in ax.patches]
    assert heights[:5] == [1.0] * 5
    pred = [mc.prediction[n] / mc.rms[n] for n in mc.rms]
    assert heights[5:] == pytest.approx(pred)
