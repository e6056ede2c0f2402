"""Tests that pin formulas a mutation once slipped past: the orifice law in sweeps, the gas-limit
probability, the prediction-disagrees threshold, lift-off and Rice's rate."""

import json
import math
import warnings

import pytest
import scipy.stats

import suspension_tf as st
from suspension_tf.cli import main
from suspension_tf.linear.metrics import lift_off_probability, stroke_metrics
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY, monte_carlo_warnings
from suspension_tf.simulation import simulate


def test_sweep_orifice_area_is_the_one_orifice_law(capsys):
    assert main(["sweep", "--orifice-area", "1e-4,2e-4", "--oil-density", "900", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["rows"]
    for row, area in zip(rows, (1e-4, 2e-4)):
        ref = st.HydropneumaticSuspension.from_orifice(
            orifice_area=area, oil_density=900.0, sprung_mass=3250.0, unsprung_mass=650.0,
            tire_stiffness=7.8e5, piston_area=0.0123, gas_volume=0.002)  # fmt: skip
        assert row["hydraulic_damping"] == ref.hydraulic_damping
        # and Eq. 5 itself, written out: R = (A / (Cd Ac))² ρ A / 2
        assert row["hydraulic_damping"] == pytest.approx(
            (0.0123 / (0.65 * area)) ** 2 * 900.0 * 0.0123 / 2, rel=1e-14)  # fmt: skip


def test_gas_limit_probability_is_the_normal_tail_beyond_the_gas_volume():
    s = st.HydropneumaticSuspension.paper(gas_volume=5e-4)  # a small gas volume, class D
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        res = st.linearize(s, st.ISO8608Road("D"))
    limit = s.gas_volume / s.piston_area
    expected = scipy.stats.norm.sf(limit, loc=res.mean_deflection, scale=res.deflection_std)
    assert expected > 1e-5  # a design where the tail is not negligible
    assert res.gas_limit_probability == pytest.approx(expected, rel=1e-9)


def test_prediction_disagrees_exactly_beyond_the_documented_accuracy_plus_3_se():
    acc = DOCUMENTED_ACCURACY["gaussian"]["body_acceleration"]
    rms, se = {"body_acceleration": 1.0}, {"body_acceleration": 0.004}
    edge = acc + 3 * 0.004
    assert monte_carlo_warnings({"body_acceleration": edge * 1.01}, rms, se)
    assert not monte_carlo_warnings({"body_acceleration": edge * 0.99}, rms, se)
    assert monte_carlo_warnings({"body_acceleration": -edge * 1.01}, rms, se)


def test_simulate_warns_when_the_linearization_misses():
    """Bump stops hit 45 % of the time: the linearization is far off, and simulate says so."""
    s = st.HydropneumaticSuspension.paper(bump_stop_compression=0.006, bump_stop_extension=0.006,
                                          bump_stop_stiffness=3e6)  # fmt: skip
    with pytest.warns(st.SuspensionTFWarning, match="prediction-disagrees"):
        mc = simulate(s, st.ISO8608Road("C"), duration=20.0, runs=8, seed=1)
    assert "prediction-disagrees" in [w.code for w in mc.warnings]


@pytest.mark.parametrize("sigma", [0.05, 0.3, 0.5, 1.0, 3.0])
def test_lift_off_probability_of_a_gaussian_load(sigma):
    assert float(lift_off_probability(sigma)) == pytest.approx(scipy.stats.norm.cdf(-1.0 / sigma),
                                                               rel=1e-12)  # fmt: skip


@pytest.mark.parametrize("stroke, mean", [(0.02, 0.0), (0.03, -0.002), (0.015, 0.004)])
def test_rice_rate_and_exceedance_of_a_gaussian_deflection(stroke, mean):
    sz, sv, v = 0.01, 0.12, 20.0
    rate, exceed = stroke_metrics(stroke, mean, sz, sv, v)
    # Rice: up-crossings of a level u per second are (σv / (2π σz)) exp(-(u - m)²/(2σz²))
    nu = sum(sv / (2 * math.pi * sz) * math.exp(-((u - mean) ** 2) / (2 * sz**2))
             for u in (stroke, -stroke))  # fmt: skip
    assert float(rate) == pytest.approx(nu / v * 1000.0, rel=1e-12)
    norm = scipy.stats.norm(mean, sz)
    assert float(exceed) == pytest.approx(norm.sf(stroke) + norm.cdf(-stroke), rel=1e-12)


def test_damper_tables_warn_like_orifices():
    """An asymmetric table warns as the same asymmetric orifice does; a table driven far beyond
    its rows warns with the share of the velocity outside it."""
    from suspension_tf import DamperTable

    road = st.ISO8608Road("C")
    asymmetric = DamperTable(velocity=[-1.0, 0.0, 1.0], force=[-2.5e5, 0.0, 1e5])
    with pytest.warns(st.SuspensionTFWarning, match="damping-asymmetry"):
        st.linearize(st.HydropneumaticSuspension.paper(hydraulic_damping=0.0,
                                                       damper_table=asymmetric), road)  # fmt: skip
    tiny = DamperTable(velocity=[-1e-3, 0.0, 1e-3], force=[-10.0, 0.0, 10.0])
    with pytest.warns(st.SuspensionTFWarning, match=r"table-extrapolated: .* 99\.\d % of the"):
        st.linearize(st.HydropneumaticSuspension.paper(damper_table=tiny), road)
    res = st.linearize_batch({"hydraulic_damping": [1.7e5]}, damper_table=tiny)
    assert "table-extrapolated" in res["warnings"][0]


def test_taylor_failure_messages_name_the_true_cause():
    from suspension_tf.linearization.elements import _taylor_message

    k1, k2 = 2.744e5, 2.025e6  # the paper's strut: limit k1/(2 k2) = 0.0678 m
    limit = k1 / (2 * k2)
    big_sigma = _taylor_message(k1, k2, 0.1, 0.0, limit, 2e-3, 0.0123, 1.4)
    assert "exceeds the Taylor limit" in big_sigma and "gas volume V0 = 0.002" in big_sigma
    pulled = _taylor_message(k1, k2, 0.003, -1e5, limit, 2e-3, 0.0123, 1.4)
    assert "exceeds" not in pulled and "the mean force it must carry, L = -1e+05 N" in pulled
    tiny = _taylor_message(5e-298, 0.0, 0.0075, 0.0, float("inf"), 1e300, 0.0123, 1.4)
    assert "outside double precision" in tiny and "too small" not in tiny


def test_reports_say_what_the_strut_is(capsys):
    assert main(["analyze", "--compression-damping", "1e5", "--rebound-damping", "2e5"]) == 0
    out = capsys.readouterr().out
    assert "compression Rc 100000" in out and "orifice coefficient R" not in out
    assert main(["analyze", "--sprung-mass", "3000"]) == 0
    assert "Table 2 prints 5 MPa" not in capsys.readouterr().out  # not the paper's vehicle
    assert main(["analyze"]) == 0
    assert "Table 2 prints 5 MPa" in capsys.readouterr().out
    assert main(["analyze", "--gas-volume", "1e300", "--spring", "gaussian"]) == 0  # no crash
    capsys.readouterr()
