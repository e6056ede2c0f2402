"""ISO 2631-1 weighting: the standard's table, the cascade, and three routes to a_w."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from suspension_tf import ISO8608Road, ParameterError, QuarterCar, weighted_rms
from suspension_tf.linear.weighting import (
    comfort_reaction,
    frequency_weighting,
    weighted_variance,
    weighting_filter,
    weighting_sections,
)

from .strategies import quarter_cars

# ISO 2631-1:1997, Wk at the nominal one-third-octave band centres, x 1000 (rounded), as
# collected in docs/reference.md.
WK_TABLE = {
    0.5: 418, 0.63: 459, 0.8: 477, 1.0: 482, 1.25: 484, 1.6: 494, 2.0: 531, 2.5: 631,
    3.15: 804, 4.0: 967, 5.0: 1039, 6.3: 1054, 8.0: 1036, 10.0: 988, 12.5: 902, 16.0: 768,
    20.0: 636, 25.0: 513, 31.5: 405, 40.0: 314, 50.0: 246, 63.0: 186, 80.0: 132,
}  # fmt: skip


def test_wk_matches_the_standards_table_to_its_rounding():
    f = np.array(list(WK_TABLE))
    got = 1000 * np.abs(frequency_weighting(f))
    table = np.array(list(WK_TABLE.values()))
    # one unit of the last printed digit: the table is rounded and uses nominal centres
    assert np.max(np.abs(got - table)) <= 1.0
    assert np.mean(np.abs(got - table)) < 0.5


def test_wk_formula_from_the_four_factors():
    """Hh Hl Ht Hs written from the standard's factor definitions, independently."""
    f = np.logspace(-1, 2.5, 40)
    s = 2j * np.pi * f
    w = {i: 2 * np.pi * fi for i, fi in zip(range(1, 7), (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))}
    hh = 1 / (1 + math.sqrt(2) * w[1] / s + (w[1] / s) ** 2)
    hl = 1 / (1 + math.sqrt(2) * s / w[2] + (s / w[2]) ** 2)
    ht = (1 + s / w[3]) / (1 + s / (0.63 * w[4]) + (s / w[4]) ** 2)
    hs = (
        (w[5] / w[6]) ** 2
        * (1 + s / (0.91 * w[5]) + (s / w[5]) ** 2)
        / (1 + s / (0.91 * w[6]) + (s / w[6]) ** 2)
    )
    assert np.allclose(frequency_weighting(f), hh * hl * ht * hs, rtol=1e-13)
    assert len(weighting_sections("d")) == 3  # Wd has no upward step


@pytest.mark.parametrize("weighting", ["k", "d"])
def test_cascade_realisation_has_the_weightings_response(weighting):
    sys = weighting_filter(weighting)
    f = np.logspace(-2, 3, 30)
    h = np.array([complex(sys(2j * np.pi * fi)) for fi in f])
    assert np.allclose(h, frequency_weighting(f, weighting), rtol=1e-11, atol=0)
    assert np.all(np.linalg.eigvals(sys.A).real < 0)


roads = st.builds(
    ISO8608Road,
    road_class=st.sampled_from("ABCDE"),
    speed=st.floats(3.0, 35.0),
    model=st.sampled_from(["white", "filtered"]),
)


@settings(max_examples=40)
@given(quarter_cars(), roads)
# a light, lightly damped car (body mode damping ratio 0.012) that hypothesis found: without
# balancing, the cascade's Lyapunov solve lost digits to 1.3e-8
@example(QuarterCar(sprung_mass=77.5, unsprung_mass=20.0, tire_stiffness=253125.0,
                    stiffness=353109.3749999999, damping=572.1679687499999),
         ISO8608Road("A", speed=3.0, model="filtered"))  # fmt: skip
def test_weighted_rms_three_routes_agree(car, road):
    """Lyapunov of the cascade vs quadrature to 1e-8; the causal solve vs quadrature to 1e-10."""
    quad = weighted_rms(car, road, method="quadrature")
    assert weighted_rms(car, road, method="lyapunov") == pytest.approx(quad, rel=1e-8)
    assert weighted_rms(car, road, method="closed_form") == pytest.approx(quad, rel=1e-10)
    # weighting can only lower the RMS where |Wk| < 1 carries the power; never raise it by
    # more than the peak gain of Wk (1.055)
    plain = car.rms(road)["body_acceleration"]
    assert quad < 1.06 * plain


def test_weighted_variance_of_a_first_order_spectrum_by_hand():
    """n/d = 1/(s + b): σ_w² = (1/π) ∫_0^∞ |Wk(jω)|² / (ω² + b²) dω, by direct quadrature."""
    import scipy.integrate

    b = 8.0

    def integrand(w):
        return abs(frequency_weighting(w / (2 * np.pi))) ** 2 / (w * w + b * b) / np.pi

    ref = (
        sum(
            scipy.integrate.quad(integrand, lo, hi, epsrel=1e-13, epsabs=0, limit=300)[0]
            for lo, hi in ((0, 2), (2, 20), (20, 100), (100, 1000))
        )
        + scipy.integrate.quad(integrand, 1000, np.inf, epsrel=1e-13, epsabs=0)[0]
    )
    # in the scaled variable x = s / 4: n/d = (1/4) / (x + b/4)
    got = weighted_variance([[0.25]], [[1.0, b / 4]], [4.0])[0]
    assert got == pytest.approx(ref, rel=1e-11)


def test_car_rms_with_weighted_key():
    car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
    road = ISO8608Road("C")
    r = car.rms(road, weighted=True)
    assert r["weighted_body_acceleration"] == pytest.approx(weighted_rms(car, road))
    j = car.rms(road, method="james", weighted=True)
    assert j["weighted_body_acceleration"] == pytest.approx(r["weighted_body_acceleration"],
                                                            rel=1e-9)  # fmt: skip


_NAMES = [
    "not uncomfortable",
    "a little uncomfortable",
    "fairly uncomfortable",
    "uncomfortable",
    "very uncomfortable",
    "extremely uncomfortable",
]


@pytest.mark.parametrize(
    "aw, reaction",
    [
        (0.0, "not uncomfortable"),
        (0.3, "not uncomfortable"),
        (0.4, "a little uncomfortable"),
        (0.55, "a little uncomfortable to fairly uncomfortable"),
        (0.7, "fairly uncomfortable"),
        (0.9, "fairly uncomfortable to uncomfortable"),
        (1.3, "uncomfortable to very uncomfortable"),
        (2.2, "very uncomfortable to extremely uncomfortable"),
        (3.0, "extremely uncomfortable"),
    ],
)
def test_comfort_reactions_annex_c(aw, reaction):
    assert comfort_reaction(aw) == reaction


def test_comfort_band_edges():
    """Just below and above each edge of Annex C's bands."""
    edges = [0.315, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5]
    bands = [(0.0, 0.315), (0.315, 0.63), (0.5, 1.0), (0.8, 1.6), (1.25, 2.5), (2.0, math.inf)]
    for e in edges:
        for x in (e * (1 - 1e-6), e * (1 + 1e-6)):
            inside = [i for i, (lo, hi) in enumerate(bands) if lo <= x < hi]
            got = comfort_reaction(x)
            assert got.count(" to ") == (len(inside) == 2), (x, got)
            for i in (inside[0], inside[-1]):
                assert _NAMES[i] in got


def test_bad_weighting_input():
    with pytest.raises(ParameterError, match="weighting"):
        frequency_weighting(1.0, "x")
    with pytest.raises(ParameterError, match="weighted_rms"):
        comfort_reaction(-1.0)
    with pytest.raises(ParameterError, match="method"):
        weighted_rms(QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0), ISO8608Road(), "fft")
