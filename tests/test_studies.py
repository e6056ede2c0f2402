"""The paper's studies (Figs. 8-15) against the scalar API and the paper's formulas."""

import math

import numpy as np
import pytest

from suspension_tf import HydropneumaticSuspension, ISO8608Road, QuarterCar, linearize
from suspension_tf.design.studies import TABLE_1, design_chart, friction_share, stiffness_study

PAPER = HydropneumaticSuspension.paper()


def test_friction_share_is_lambda3_over_lambda_of_the_fixed_point():
    fs = friction_share(roughness=[32e-6, 512e-6], friction_forces=[300.0, 1200.0], speed=15.0)
    for i, ff in enumerate(fs.values):
        for j, gd in enumerate(fs.roughness):
            res = linearize(PAPER.__class__.paper(friction_force=ff),
                            ISO8608Road(roughness=gd, speed=15.0, model="white"))  # fmt: skip
            assert fs.share[i, j] == pytest.approx(
                res.friction_equivalent_damping / res.equivalent_damping, rel=1e-12
            )
    # S0 = 2π Gd n0² v (Eq. 29)
    assert fs.paper_road_coefficient[1] == pytest.approx(2 * math.pi * 512e-6 * 0.01 * 15.0)


def test_friction_share_paper_shortcut_is_eq31_at_fixed_ratios():
    """The paper's Fig. 8: σ_ż2² = π S0 ωt / (2 μ ξe γ) (paper convention) at ξe = 0.3,
    γ = 0.2, ωt = 60 rad/s; λ2 = sqrt(8/π) R σ, λ3 = sqrt(2/π) Ff / σ."""
    gd, ff = 256e-6, 1000.0
    fs = friction_share(roughness=[gd], friction_forces=[ff], closed_loop=False,
                        convention="paper")  # fmt: skip
    s0 = 2 * math.pi * gd * 0.01 * 20.0
    sigma = math.sqrt(math.pi * s0 * 60.0 / (2 * 5.0 * 0.3 * 0.2))
    lam2, lam3 = math.sqrt(8 / math.pi) * 1.7e5 * sigma, math.sqrt(2 / math.pi) * ff / sigma
    assert fs.share[0, 0] == pytest.approx(lam3 / (lam2 + lam3), rel=1e-12)
    with pytest.raises(ValueError, match="white-road shortcut"):
        friction_share(closed_loop=False, model="filtered")


def test_stiffness_study_is_the_fixed_point_stiffness():
    sty = stiffness_study(roughness=[64e-6, 1024e-6], sprung_masses=[2000.0, 4500.0])
    for i, m2 in enumerate(sty.sprung_mass):
        s = PAPER.__class__.paper(sprung_mass=m2)
        assert sty.linear_stiffness[i] == pytest.approx(s.linear_stiffness, rel=1e-14)
        for j, gd in enumerate(sty.roughness):
            res = linearize(s, ISO8608Road(roughness=gd, model="white"))
            assert sty.stiffness[i, j] == pytest.approx(res.equivalent_stiffness, rel=1e-12)
            assert sty.body_frequency[i, j] == pytest.approx(
                res.body_frequency / (2 * math.pi), rel=1e-12)  # fmt: skip


def test_design_chart_equals_quarter_car_rms():
    road = ISO8608Road("C", speed=40 / 3.6)
    chart = design_chart(road, damping_ratio=[0.2, 0.45], frequency_ratio=[0.15, 0.3],
                         mass_ratio=[6.0, 18.0])  # fmt: skip
    for a, xi in enumerate(chart.damping_ratio):
        for b, g in enumerate(chart.frequency_ratio):
            for c, mu in enumerate(chart.mass_ratio):
                ref = QuarterCar.from_dimensionless(xi, g, mu, 60.0).rms(road, weighted=True)
                for name, value in ref.items():
                    assert chart.rms[name][a, b, c] == pytest.approx(value, rel=1e-10)


def test_design_chart_curves_and_minima():
    chart = design_chart()
    x, y = chart.curve("relative_dynamic_load", "damping_ratio", frequency_ratio=0.2)
    assert np.array_equal(x, chart.damping_ratio) and y.shape == x.shape
    i = int(np.argmin(np.abs(chart.mass_ratio - 10.0)))
    j = int(np.argmin(np.abs(chart.frequency_ratio - 0.2)))
    assert np.array_equal(y, chart.rms["relative_dynamic_load"][:, j, i])
    xmin, ymin = chart.minimum("relative_dynamic_load", "damping_ratio", frequency_ratio=0.2)
    assert ymin == y.min() and x[np.argmin(y)] == xmin
    assert TABLE_1["speed"][1] == pytest.approx(40 / 3.6)
    with pytest.raises(ValueError, match="against"):
        chart.curve("body_acceleration", "speed")
