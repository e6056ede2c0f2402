import math

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_tf import (
    ISO8608Road,
    ParameterError,
    QuarterCar,
    UnstableSystemError,
    covar,
    response_psd,
    rms_james,
    rms_lyapunov,
    rms_quadrature,
)
from suspension_tf.linear.quarter_car import RESPONSES

from .strategies import quarter_cars

roads = st.builds(
    ISO8608Road,
    road_class=st.sampled_from("ABCDEFGH"),
    speed=st.floats(2.0, 40.0),
    model=st.sampled_from(["white", "filtered"]),
    cutoff=st.floats(0.005, 0.05),
)


@settings(max_examples=200)
@given(quarter_cars(), roads)
def test_three_methods_agree(car, road):
    lyap = rms_lyapunov(car, road)
    james = rms_james(car, road)
    quad = rms_quadrature(car, road)
    for name in RESPONSES:
        assert james[name] == pytest.approx(lyap[name], rel=1e-8)
        assert quad[name] == pytest.approx(lyap[name], rel=1e-8)


# GNU Octave 7.3.0 with Debian's octave-control, covar(); the script that made these values is
# tests/reference/octave_covar.m (its whole output is pasted here, order of RESPONSES):
OCTAVE_CASES = [  # m2, m1, kt, k, c, Gd(n0), v, n00
    (3250, 650, 7.8e5, 2.7e5, 3.0e4, 256e-6, 20, 0.011),
    (400, 45, 2.0e5, 2.0e4, 1.5e3, 64e-6, 25, 0.011),
    (1200, 150, 5.0e5, 6.0e4, 3.0e3, 1024e-6, 10, 0.02),
]
OCTAVE_OUTPUT = """
filtered 1: 1.245358182296503e+00 8.001268426639398e-03 1.140880811076916e-01 6.379121849770540e-03 1.300978794954555e-01
white    1: 1.254144514776369e+00 8.105065508288860e-03 1.146229356574443e-01 6.416760501334696e-03 1.308654943601474e-01
filtered 2: 6.366715822178197e-01 6.667198554455347e-03 1.446459247047185e-01 2.386117623632397e-03 1.093556326692281e-01
white    2: 6.428121324246100e-01 6.844539591808870e-03 1.451039491387373e-01 2.393526986105794e-03 1.096952033227989e-01
filtered 3: 1.466844344731008e+00 2.100695033535932e-02 4.095660973642660e-01 7.253043400925331e-03 2.739276277539309e-01
white    3: 1.479775736315652e+00 2.132583810316097e-02 4.104159456518158e-01 7.269925070086503e-03 2.745652022630337e-01
"""  # noqa: E501


def _octave_reference():
    out = {}
    for line in OCTAVE_OUTPUT.strip().splitlines():
        head, values = line.split(":")
        model, case = head.split()
        out[(model, int(case) - 1)] = [float(v) for v in values.split()]
    return out


@pytest.mark.parametrize("model", ["filtered", "white"])
@pytest.mark.parametrize("case", range(len(OCTAVE_CASES)))
@pytest.mark.parametrize("method", ["lyapunov", "james", "quadrature"])
def test_against_octave_covar(model, case, method):
    m2, m1, kt, k, c, gd, v, n00 = OCTAVE_CASES[case]
    car = QuarterCar(sprung_mass=m2, unsprung_mass=m1, tire_stiffness=kt, stiffness=k, damping=c)
    road = ISO8608Road(roughness=gd, speed=v, model=model, cutoff=n00)
    got = car.rms(road, method=method)
    ref = _octave_reference()[(model, case)]
    for name, r in zip(RESPONSES, ref):
        assert got[name] == pytest.approx(r, rel=1e-10)


def test_covar_like_matlab():
    # first-order: var = W / (2a); with feedthrough the output variance is infinite
    cov = covar(control.ss([[-2.0]], [[1.0]], [[3.0]], [[0.0]]), 0.5)
    assert cov.output[0, 0] == pytest.approx(9 * 0.5 / 4)
    assert cov.state[0, 0] == pytest.approx(0.5 / 4)
    cov = covar(control.ss([[-2.0]], [[1.0]], [[1.0], [1.0]], [[0.0], [1.0]]), 1.0)
    assert np.isfinite(cov.output[0, 0]) and np.isinf(cov.output[1, 1])
    with pytest.raises(UnstableSystemError, match="not asymptotically stable"):
        covar(control.ss([[1.0]], [[1.0]], [[1.0]], [[0.0]]), 1.0)
    with pytest.raises(ParameterError, match="intensity"):
        covar(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]]), np.eye(2))
    with pytest.raises(ParameterError, match="continuous"):
        covar(control.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], 0.1), 1.0)


def test_covar_on_python_control_series_equals_rms():
    """The road filter in series with Eq. 24, built with python-control, through covar()."""
    car = QuarterCar.from_dimensionless(0.3, 0.25, 6.0, 50.0, unsprung_mass=100.0)
    road = ISO8608Road("D", speed=15.0)
    filt = road.shaping_filter()[0, 0]  # white noise -> road displacement
    full = control.series(filt, car.state_space())
    y = covar(full, 1.0).output
    ref = rms_lyapunov(car, road)
    for i, name in enumerate(RESPONSES):
        assert math.sqrt(y[i, i]) == pytest.approx(ref[name], rel=1e-10)


def test_covar_symmetrizes_nearly_symmetric_q():
    a = np.array([[-1.0, 0.3], [0.0, -2.0]])
    b = np.array([[1.0, 0.0], [0.2, 1.0]])
    w = np.array([[1.0, 0.1], [0.1 + 1e-15, 2.0]])  # asymmetric by round-off
    cov = covar(control.ss(a, b, np.eye(2), np.zeros((2, 2))), w)
    p = cov.state
    assert np.allclose(a @ p + p @ a.T + b @ (w + w.T) / 2 @ b.T, 0, atol=1e-14)
    assert np.array_equal(p, p.T)


def test_psd_integrates_to_rms_and_convention():
    car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    road = ISO8608Road("C")
    f = np.linspace(0.0, 200.0, 400001)
    spec = response_psd(car, road, f)
    assert "one-sided, per Hz" in spec.convention
    ref = rms_lyapunov(car, road)
    for name in ("body_acceleration", "suspension_velocity"):
        assert math.sqrt(np.trapezoid(spec[name], f)) == pytest.approx(ref[name], rel=2e-4)
    paper = ISO8608Road("C", convention="paper")
    assert np.allclose(
        response_psd(car, paper, f[1:50])["tire_deflection"], 2 * spec["tire_deflection"][1:50]
    )
    assert rms_lyapunov(car, paper)["tire_deflection"] == pytest.approx(
        math.sqrt(2) * ref["tire_deflection"]
    )


def test_bad_spectra_inputs():
    car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    with pytest.raises(ParameterError, match="frequencies"):
        response_psd(car, ISO8608Road(), [-1.0])
    with pytest.raises(ParameterError, match="method"):
        car.rms(ISO8608Road(), method="monte-carlo")
