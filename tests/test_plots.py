import re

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
