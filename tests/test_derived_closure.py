"""linearization.derived_closure: the quarter car closed over its whole state, by the
quasi-moment-neglect series (the default) or by maximum entropy.

References are independent of the closure: the Monte Carlo of the nonlinear model stored in
docs/validation_grid.json (128 runs of the exact gas law per design, made by
docs/make_validation_grid.py), and the paper's Gaussian statistical linearization, which the
closure of order 2 must reproduce (the moment equations of degree 2 are its Eq. 24 with the
Gaussian expectations of the forces).
"""

import dataclasses
import itertools
import json
import math
import pathlib
import warnings

import numpy as np
import pytest
import scipy.special

import suspension_tf as st
import suspension_tf.linearization.quarter_car_closure as qc
from suspension_tf.design import match
from suspension_tf.linearization.quarter_car_closure import derived_closure
from suspension_tf.linearization.quasi_moment import quasi_moment_closure
from suspension_tf.road import synthetic_profile
from suspension_tf.simulation import simulate

ROOT = pathlib.Path(__file__).resolve().parents[1]
GRID = json.loads((ROOT / "docs" / "validation_grid.json").read_text(encoding="utf-8"))
RMS = ("body_acceleration", "suspension_deflection", "suspension_velocity", "tire_deflection",
       "relative_dynamic_load")  # fmt: skip


def _design(i):
    d = GRID["designs"][i]
    inp = d["inputs"]
    s = st.HydropneumaticSuspension.paper(
        **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
    )
    return s, st.ISO8608Road(inp["road_class"], speed=inp["speed"]), d


@pytest.mark.parametrize("method", ["quasi-moment", "maximum-entropy"])
@pytest.mark.parametrize("index", [0, 4])  # the paper's truck; Ff = 861 N on a 1.46 L strut
def test_every_rms_within_two_percent_of_monte_carlo(index, method):
    s, road, mc = _design(index)
    res = derived_closure(s, road, method=method)
    gauss = st.linearize(s, road, spring="gaussian")
    for name in RMS:
        err = res.rms[name] / mc["rms"][name] - 1.0
        assert abs(err) < 0.02, (name, err)
    # where the paper's closure misses the deflection and its velocity by 3-6 %, this one
    # is at least three times closer
    for name in ("suspension_deflection", "suspension_velocity"):
        ours = abs(res.rms[name] / mc["rms"][name] - 1.0)
        paper = abs(gauss.rms[name] / mc["rms"][name] - 1.0)
        assert ours < paper / 3.0, (name, ours, paper)
    mean_err = abs(res.mean_deflection / mc["mean_deflection"] - 1.0)
    paper_mean = abs(gauss.mean_deflection / mc["mean_deflection"] - 1.0)
    assert mean_err < paper_mean / 1.5
    assert res.method == method
    if method == "quasi-moment":  # the bar on the mean: 5 %
        assert mean_err < 0.05
        # a linear solve: the equations hold to round-off of the imbalance it corrects
        assert res.moments.moment_residual < 1e-10 * res.moments.moment_scale
    else:
        assert res.family == "full" and res.moments.moment_residual < 1e-10


def test_the_tire_deflection_to_degree_four_solves_where_degree_two_has_no_solution():
    """Development design 9 (694 N of friction on class D): with the tire deflection at degree
    2 like the other Hermite states the series has no positive definite fixed point at order
    8; carried to degree 4 (``TIRE_DEGREE``) it has one, which meets the bar there."""
    s, road, mc = _design(9)
    res = derived_closure(s, road)
    assert (res.order, res.compared_order) == (8, 6)
    assert max(al[2] for al in res.moments.exponents) == qc.TIRE_DEGREE == 4
    for name in RMS:
        assert abs(res.rms[name] / mc["rms"][name] - 1.0) < 0.02, name
    assert abs(res.mean_deflection / mc["mean_deflection"] - 1.0) < 0.05
    a, b, force, g = qc._system(s, road, False)
    for bad in (1, 2.5):
        with pytest.raises(st.ParameterError, match=f"tire_degree must be an integer >= 2, "
                                                    f"got {bad}"):  # fmt: skip
            derived_closure(dataclasses.replace(s, tire_contact="unilateral"), road,
                            grid_states=3, tire_degree=bad)  # fmt: skip
    with pytest.raises(st.ParameterError, match="tire_degree = 4 is for method='quasi-moment'"):
        derived_closure(s, road, method="maximum-entropy", tire_degree=4)
    with pytest.raises(st.ConvergenceError, match="not positive definite"):
        quasi_moment_closure(a, b, force, g, order=8, nodes=41, width=7.0, grid_states=2,
                             reference=(res.moments.mean, res.moments.covariance),
                             hermite_degree=2, identities=qc._exact_identities,
                             tol=1e-5, max_iter=100)  # fmt: skip


def test_the_series_has_the_quasi_moments_theory_md_counts():
    """docs/theory.md, section 9: 416 quasi-moments at order 8 with two grid states (320 with
    the tire deflection at degree 2), 656 with the tire deflection on the grid; counted here
    from the rule as stated (degree 1 … 8; ≤ 2 in the Hermite states, or ≤ 4 there with ≤ 2 in
    żs and zr in the terms of degree ≤ 6)."""

    def count(k, lead):
        n = 0
        for al in itertools.product(range(9), repeat=5):
            y = al[k:]
            if not 1 <= sum(al) <= 8:
                continue
            n += sum(y) <= 2 or (lead and sum(y) <= 4 and sum(y[1:]) <= 2 and sum(al) <= 6)
        return n

    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("C", speed=20.0)
    assert len(derived_closure(s, road).moments.exponents) == count(2, True) == 416
    assert len(derived_closure(s, road, tire_degree=2).moments.exponents) == count(2, False) == 320
    uni = dataclasses.replace(s, tire_contact="unilateral")
    res = derived_closure(uni, st.ISO8608Road("E", speed=20.0))
    assert len(res.moments.exponents) == count(3, False) == 656


def test_real_struts_meet_the_bar_with_the_tire_deflection_to_degree_four():
    """The paper's truck with an asymmetric orifice, Rr/Rc = 4, on class C at 20 m/s (Monte
    Carlo of docs/strut_validation.json: 256 runs × 300 s, docs/make_strut_validation.py):
    every RMS within 1 % and the mean deflection (the jacking) within 4.5 %; with the tire
    deflection at degree 2 like the other Hermite states, the deflection and the tire are
    1-2 % low and the mean 5 %."""
    struts = json.loads((ROOT / "docs" / "strut_validation.json").read_text(encoding="utf-8"))
    d = next(d for d in struts["designs"] if d.get("ratio") == 4.0 and d["road_class"] == "C")
    s = st.HydropneumaticSuspension.paper(compression_damping=d["compression_damping"],
                                          rebound_damping=d["rebound_damping"])  # fmt: skip
    res = derived_closure(s, st.ISO8608Road("C", speed=20.0))
    for name in RMS:
        assert abs(res.rms[name] / d["rms"][name] - 1.0) < 0.01, name
    assert abs(res.mean_deflection / d["mean_deflection"] - 1.0) < 0.045


@pytest.mark.parametrize("clearance", [1.5, 2.0])
def test_a_bump_stops_mean_deflection_does_not_move_with_the_grid(clearance):
    """Bump stops at 1.5 and 2 σz on class C (docs/strut_validation.json): the grid split at
    the stops' contacts gives the same mean deflection at 41 and 81 nodes (to 0.1 % of
    itself), within 2 % of Monte Carlo. On the uniform rule, whose kink falls between nodes,
    it moved by 9.5 and 8 % of itself between those counts and missed Monte Carlo by 18.5 and
    2.9 % at 41 (docs/derived-closure.md, section `breaks`)."""
    struts = json.loads((ROOT / "docs" / "strut_validation.json").read_text(encoding="utf-8"))
    d = next(d for d in struts["designs"] if d.get("clearance_sigmas") == clearance
             and d["road_class"] == "C")  # fmt: skip
    keys = ("bump_stop_compression", "bump_stop_extension", "bump_stop_stiffness")
    s = st.HydropneumaticSuspension.paper(**{k: d[k] for k in keys})
    road = st.ISO8608Road("C", speed=20.0)
    means = [derived_closure(s, road, nodes=n).mean_deflection for n in (41, 81)]
    assert means[0] == pytest.approx(means[1], rel=1e-3)
    assert means[0] == pytest.approx(d["mean_deflection"], rel=0.02)


def test_the_series_follows_a_wheel_that_leaves_the_road():
    """The paper's truck with the unilateral tire on class D at 30 m/s, where Monte Carlo
    (docs/tire_validation.json, 128 runs × 120 s, made by docs/make_tire_validation.py) keeps
    the wheel off the road 0.58 % of the time: the series with zt on the grid, where the
    maximum-entropy closure stalls, gets every RMS within 2 % and the time off the road within
    5 %; the Gaussian closure's unilateral tire is 3 % out on the deflection."""
    mc = next(d for d in json.loads((ROOT / "docs" / "tire_validation.json").read_text(
        encoding="utf-8"))["designs"] if d["road_class"] == "D" and d["speed"] == 30.0
        and d["tire_contact"] == "unilateral")  # fmt: skip
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    road = st.ISO8608Road("D", speed=30.0)
    res = derived_closure(s, road)
    for name in RMS:
        err = res.rms[name] / mc["rms"][name] - 1.0
        assert abs(err) < 0.02, (name, err)
    assert res.lift_off_fraction == pytest.approx(mc["lift_off_fraction"], rel=0.05)
    # in closed form along zt: the grid's rule, first order across the oblique jump, moved it
    # by 11 % between 41 and 55 nodes (docs/derived-closure.md, section `breaks`)
    finer = derived_closure(s, road, nodes=55)
    assert finer.lift_off_fraction == pytest.approx(res.lift_off_fraction, rel=1e-3)
    assert finer.rms["relative_dynamic_load"] == pytest.approx(
        res.rms["relative_dynamic_load"], rel=1e-4
    )
    mean = mc["mean"]["suspension_deflection"]
    assert abs(res.mean_deflection / mean - 1.0) < 0.05
    gauss = st.linearize(s, road, spring="gaussian")
    paper = abs(gauss.rms["suspension_deflection"] / mc["rms"]["suspension_deflection"] - 1.0)
    assert paper > 0.03


def test_the_clip_is_integrated_along_the_tire_deflection():
    """On class E at 20 m/s (off the road 9 % of the time) the tire's clip, a kink oblique to
    the grid, is integrated along zt in the moment equations (``ridges``): the default 27
    nodes and 55 give the same RMS values and mean to 1e-4; on the grid's rule 27 nodes had
    no solution there (docs/derived-closure.md, section `quadrature`, which also widens the
    grid: from ± 7 to ± 8 standard deviations the body acceleration moves by 0.2 %, the
    series' tails)."""
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    road = st.ISO8608Road("E", speed=20.0)
    res, finer = derived_closure(s, road), derived_closure(s, road, nodes=55)
    for name in RMS:
        assert finer.rms[name] == pytest.approx(res.rms[name], rel=1e-4), name
    assert finer.mean_deflection == pytest.approx(res.mean_deflection, rel=1e-4)


@pytest.mark.parametrize("method", ["quasi-moment", "maximum-entropy"])
def test_order_two_is_the_papers_gaussian_linearization_with_the_gas_law(method):
    """Equal up to the grid's quadrature. Maximum entropy's uniform grid has the orifice's
    |ż2| kink on a line of nodes, and its error falls as h⁴: doubling the nodes cuts it by more
    than 8. The series' grid is split at ż2 = 0 (the orifice's two branches integrated each to
    high order): already at 41 nodes within 1e-9. Both closures of degree 2 are the Gaussian
    closure (the exponent's, or the series re-centred to its fixed point)."""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("D", speed=15.0)
    lin = st.linearize(s, road, spring="gaussian", quadrature_nodes=40)
    errors = []
    for nodes in (41, 81):
        res = derived_closure(s, road, method=method, order=2, nodes=nodes, tol=1e-12)
        errors.append(abs(res.rms["suspension_deflection"] / lin.rms["suspension_deflection"] - 1))
    if method == "maximum-entropy":
        assert errors[1] < 5e-6 and errors[1] < errors[0] / 8.0
    else:
        assert max(errors) < 1e-9
    for name in ("suspension_velocity", "tire_deflection"):
        assert res.rms[name] == pytest.approx(lin.rms[name], rel=5e-6), name
    assert res.mean_deflection == pytest.approx(lin.mean_deflection, rel=5e-6)
    # the regression on z2 and ż2 is the Gaussian equivalent stiffness and damping
    assert res.regression[0] == pytest.approx(lin.equivalent_stiffness, rel=5e-6)
    assert res.regression[1] == pytest.approx(lin.equivalent_damping, rel=5e-6)
    assert np.allclose(res.regression[2:], 0.0, atol=1e-6 * lin.equivalent_stiffness)


@pytest.mark.parametrize("method", ["quasi-moment", "maximum-entropy"])
def test_order_two_with_a_unilateral_tire_is_the_gaussian_linearization_of_that_tire(method):
    """Class D at 30 m/s, where the Gaussian puts the wheel off the road 0.43 % of the time: the
    closure's clip max(kt zt, −W) on the grid against the closed-form equivalent tire of
    linearization.tire (kt Φ(α) and its mean shift). The bilateral tire is 7e-4 to 2e-3 away,
    so the clip is what is tested."""
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    road = st.ISO8608Road("D", speed=30.0)
    lin = st.linearize(s, road, spring="gaussian", quadrature_nodes=40)
    both = st.linearize(dataclasses.replace(s, tire_contact="bilateral"), road,
                        spring="gaussian", quadrature_nodes=40)  # fmt: skip
    res = derived_closure(s, road, method=method, order=2, nodes=41, tol=1e-12)
    for name in ("suspension_deflection", "suspension_velocity", "tire_deflection",
                 "relative_dynamic_load"):  # fmt: skip
        assert res.rms[name] == pytest.approx(lin.rms[name], rel=1e-4), name
    assert max(abs(both.rms[n] / lin.rms[n] - 1.0) for n in RMS) > 5e-4
    assert res.mean_deflection == pytest.approx(lin.mean_deflection, rel=2e-4)
    # the time off the road is an indicator's mean: the trapezoid rule is first order across
    # its jump, so only to 2 %
    assert res.lift_off_fraction == pytest.approx(lin.lift_off_fraction, rel=0.02)
    assert res.lift_off_fraction > 1e-3


def test_a_unilateral_tire_that_never_lifts_is_closed_like_the_bilateral_one():
    """Class B at 10 m/s: the Gaussian puts the wheel off the road far less than 1e-6 of the
    time, so the tire deflection goes on Gauss–Hermite nodes as the bilateral tire's does (the
    grid, with its 27³ nodes, stalls on most such designs) and the answer is the bilateral one;
    the time off the road is the Gaussian closure's, in closed form."""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("B", speed=10.0)
    both = derived_closure(s, road)
    one = derived_closure(dataclasses.replace(s, tire_contact="unilateral"), road)
    for name in RMS:
        assert one.rms[name] == pytest.approx(both.rms[name], rel=1e-12), name
    weight = (s.sprung_mass + s.unsprung_mass) * s.gravity
    lin = st.linearize(dataclasses.replace(s, tire_contact="unilateral"), road, spring="gaussian")
    sd = lin.rms["tire_deflection"]
    expected = scipy.special.ndtr(-weight / s.tire_stiffness / sd)
    assert 0.0 < one.lift_off_fraction < 1e-6
    assert one.lift_off_fraction == pytest.approx(expected, rel=1e-3)


def test_bad_input_is_named():
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("C", speed=20.0)
    with pytest.raises(st.ParameterError, match="family must be one of"):
        derived_closure(s, road, family="cubic")
    with pytest.raises(st.ParameterError, match="method must be one of"):
        derived_closure(s, road, method="edgeworth")
    with pytest.raises(st.ParameterError, match="hermite_nodes = 5 is for method='maximum"):
        derived_closure(s, road, hermite_nodes=5)
    with pytest.raises(st.ParameterError, match="grid_states must be 2 or 3, got 4"):
        derived_closure(s, road, grid_states=4)
    measured = st.MeasuredRoad(synthetic_profile(256e-6, 500.0, seed=1), speed=20.0)
    with pytest.raises(st.ParameterError, match="needs an ISO8608Road"):
        derived_closure(s, measured)


def test_the_gaussian_asymmetry_warning_is_not_the_derived_closures():
    """``damping-asymmetry`` names the Gaussian closure's error on an asymmetric orifice, which
    the derived closure does not share (the real struts above): closure="non-gaussian" drops
    it, in the scalar call and the batch, and keeps it for a damper table, which no Monte Carlo
    has measured it on."""
    s = st.HydropneumaticSuspension.paper(compression_damping=68e3, rebound_damping=272e3)
    codes = {c: [w.code for w in st.linearize(s, closure=c).warnings]
             for c in ("gaussian", "non-gaussian")}  # fmt: skip
    assert codes == {"gaussian": ["damping-asymmetry"], "non-gaussian": []}
    grid = {"compression_damping": [68e3], "rebound_damping": [272e3]}
    assert list(st.linearize_batch(grid, closure="non-gaussian")["warnings"]) == [""]
    table = st.DamperTable(velocity=[-1.0, 0.0, 1.0], force=[-2.5e5, 0.0, 1e5])
    tabled = st.HydropneumaticSuspension.paper(hydraulic_damping=0.0, damper_table=table)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        got = st.linearize(tabled, closure="non-gaussian")
    assert "damping-asymmetry" in [w.code for w in got.warnings]


def test_no_solution_says_why_and_what_to_do_instead(monkeypatch):
    """The paper's truck with a 2.4x orifice on class E at 20 m/s, unilateral tire, has no
    positive definite series at order 8: the error says what else solves it, and, with the
    wheel off the road (the Gaussian closure's 13 %), that the flight is why. Order 6 solves
    there (at 41 and at 55 nodes: a 3x orifice's order 6 solved at 41 uniform nodes and not
    at 47, and has no solution on the split rule). No bilateral design measured lacks a
    solution any more (docs/derived-closure.md); made to fail here, its error has the same
    hint and no flight."""
    s = st.HydropneumaticSuspension.paper(hydraulic_damping=4e5, tire_contact="unilateral")
    road = st.ISO8608Road("E", speed=20.0)
    with pytest.raises(st.ConvergenceError) as got:
        st.linearize(s, road, closure="non-gaussian")
    text = str(got.value)
    assert "off the road 0.13 of the time" in text and "terminal velocity" in text
    assert "closure='gaussian' gives the Gaussian linearization" in text and "simulate" in text
    # order 6 has a series there, but its equivalent car has a negative stiffness: the error
    # offers it to derived_closure and says why linearize fails at it too; with a 3x orifice
    # order 6 has none
    assert "order 6 has a solution" in text and "derived_closure(..., order=6)" in text
    assert ("linearize(..., closure_order=6) fails too (the derived closure's equivalent "
            "stiffness -") in text  # fmt: skip
    assert derived_closure(s, road, order=6).regression[0] < 0.0
    with pytest.raises(st.ConvergenceError, match="equivalent stiffness -"):
        st.linearize(s, road, closure="non-gaussian", closure_order=6)
    # on class E at 30 m/s (the paper's strut) order 6 gives a car: the hint is one the
    # caller can follow, linearize at that order being the series of order 6
    road30 = st.ISO8608Road("E", speed=30.0)
    paper = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    with pytest.raises(st.ConvergenceError) as got:
        st.linearize(paper, road30, closure="non-gaussian")
    text = str(got.value)
    assert "order 6 has a solution" in text and "derived_closure(..., order=6)" in text
    assert "linearize(..., closure_order=6) gives that series" in text
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        lower = st.linearize(paper, road30, closure="non-gaussian", closure_order=6)
    assert lower.closure_order == 6 and lower.as_dict()["closure_order"] == 6
    assert lower.rms == pytest.approx(derived_closure(paper, road30, order=6).rms, rel=1e-12)
    rougher = dataclasses.replace(s, hydraulic_damping=5e5)
    with pytest.raises(st.ConvergenceError) as got:
        derived_closure(rougher, road)
    assert "not positive definite" in str(got.value) and "order 6 has" not in str(got.value)
    with pytest.raises(st.ConvergenceError):
        derived_closure(rougher, road, order=6)

    def none(*args, **kw):
        raise st.ConvergenceError("the quasi-moment closure's covariance is not positive definite")

    monkeypatch.setattr(qc, "quasi_moment_closure", none)
    with pytest.raises(st.ConvergenceError) as got:
        st.linearize(dataclasses.replace(s, tire_contact="bilateral"), road,
                     closure="non-gaussian")  # fmt: skip
    assert "off the road" not in str(got.value)
    assert "closure='gaussian' gives the Gaussian linearization" in str(got.value)


def _light_truck(gas_volume):
    """A light truck drawn like the test grid's designs, with a unilateral tire."""
    return st.HydropneumaticSuspension(sprung_mass=1257.0, unsprung_mass=118.0,
                                       tire_stiffness=5.24e5, piston_area=3.42e-3,
                                       gas_volume=gas_volume, hydraulic_damping=5.26e4,
                                       friction_force=127.0, tire_contact="unilateral")  # fmt: skip


def _batch_of(s, road_class, speed):
    fields = ("sprung_mass", "unsprung_mass", "tire_stiffness", "piston_area", "gas_volume",
              "hydraulic_damping", "friction_force")  # fmt: skip
    return st.linearize_batch({**{k: getattr(s, k) for k in fields}, "road_class": road_class,
                               "speed": speed}, closure="non-gaussian",
                              tire_contact="unilateral")  # fmt: skip


def test_an_exhausted_gas_volume_is_named_as_the_references_failure():
    """The light truck with a 0.15 L gas volume on class D at 21 m/s: the Gaussian
    linearization with the full gas law puts even the 8-node rule (4.14 σ) beyond
    V0/A = 44 mm, so the derived closure, which starts from it, cannot run; the error says
    it is the reference's failure, which rules were tried, and that the Monte Carlo may still
    run, which here it does (the nonlinear gas force keeps z2 inside). The Gaussian's own
    error is unchanged."""
    s = _light_truck(1.5e-4)
    road = st.ISO8608Road("D", speed=21.0)
    prefix = r"^non-gaussian closure: its reference, the Gaussian linearization with the full gas"
    for call in (lambda: st.linearize(s, road, closure="non-gaussian"),
                 lambda: derived_closure(s, road)):  # fmt: skip
        with pytest.raises(st.GasVolumeExhaustedError, match=prefix) as got:
            call()
        assert "8-node Gauss-Hermite rule" in str(got.value)
        assert str(got.value).endswith("(rules of 20, 16, 12, 10, 8 nodes tried); the nonlinear "
                                       "model's Monte Carlo (simulate) may still run: its gas "
                                       "force keeps z2 below V0/A")  # fmt: skip
    batch = _batch_of(s, "D", 21.0)
    assert batch["error"][0].startswith("GasVolumeExhaustedError: non-gaussian closure: its ")
    with pytest.raises(st.GasVolumeExhaustedError, match=r"^the gas volume V0 = 0\.00015 m.*20-"):
        st.linearize(s, road, spring="gaussian")
    mc = simulate(s, road, duration=10.0, runs=2, seed=1)
    assert mc.rms["suspension_deflection"] < 0.5 * s.gas_limit_deflection


def test_a_reference_beyond_the_gas_limit_is_started_on_a_coarser_rule():
    """The light truck with 0.27 L on class D at 21 m/s: the 20-node rule's top node (7.62 σ)
    passes V0/A = 79 mm, so the Gaussian with the full gas law refuses it; the derived
    closure starts on a coarser rule and solves, in the scalar call and in a batch alike.
    Against the nonlinear model's Monte Carlo its deflection, velocity, tire deflection and
    load are within 2 % and its mean deflection within 5 % (docs/derived-closure.md, section
    `gas`, measures them). Its body acceleration, some 19 % low there, is carried by the
    series' tail toward V0/A: the closure says so (``derived-gas-tail``)."""
    s = _light_truck(2.7e-4)
    road = st.ISO8608Road("D", speed=21.0)
    with pytest.raises(st.GasVolumeExhaustedError, match="20-node"):
        st.linearize(s, road, spring="gaussian")
    with pytest.warns(st.SuspensionTFWarning, match="derived-gas-tail") as got:
        lin = st.linearize(s, road, closure="non-gaussian")
    tail = next(str(w.message) for w in got if "derived-gas-tail" in str(w.message))
    assert "half the gas limit V0/(2A) contribute" in tail
    batch = _batch_of(s, "D", 21.0)
    assert "derived-gas-tail" in batch["warnings"][0].split(";")
    for name in RMS:
        assert batch[name][0] == pytest.approx(lin.rms[name], rel=1e-12)
    mc = simulate(s, road, duration=120.0, runs=32, seed=3)
    for name in ("suspension_deflection", "suspension_velocity", "tire_deflection",
                 "relative_dynamic_load"):  # fmt: skip
        assert lin.rms[name] == pytest.approx(mc.rms[name], rel=0.02), name
    assert lin.mean_deflection == pytest.approx(mc.mean["suspension_deflection"], rel=0.05)
    assert abs(lin.rms["body_acceleration"] / mc.rms["body_acceleration"] - 1.0) > 0.1


def test_the_derived_closure_does_not_depend_on_its_references_rule(monkeypatch):
    """The reference only starts the series, whose fixed point moves it to the density's own
    mean and covariance: started from the Gaussian on a 2-node rule instead of 20 (its mean
    deflection 1.5 % off), or from a reference moved by 0.3 of the deflection's standard
    deviation and widened by 30 %, the paper's truck on class D at 20 m/s (either tire)
    comes out the same to the fixed point's tolerance (a move of 1e-5 standard deviations)."""
    paper = st.HydropneumaticSuspension.paper()
    road = st.ISO8608Road("D", speed=20.0)
    exact = qc._reference

    def moved(s, road, a, b, g, spring="gaussian"):
        mean, cov = exact(s, road, a, b, g, spring)
        return mean + 0.3 * np.sqrt(cov[0, 0]) * np.eye(mean.size)[0], 1.3 * cov

    for s in (paper, dataclasses.replace(paper, tire_contact="unilateral")):
        fine = derived_closure(s, road)
        starts = {}
        for rule, reference in ((2, exact), (20, moved)):
            monkeypatch.setattr(qc, "REFERENCE_RULE", rule)
            monkeypatch.setattr(qc, "_reference", reference)
            starts[rule] = qc._reference(s, road, *_abg(s, road))
            other = derived_closure(s, road)
            for name in RMS:
                assert other.rms[name] == pytest.approx(fine.rms[name], rel=1e-6), name
            assert other.mean_deflection == pytest.approx(fine.mean_deflection, rel=1e-6)
        monkeypatch.setattr(qc, "REFERENCE_RULE", 20)
        monkeypatch.setattr(qc, "_reference", exact)
        start = qc._reference(s, road, *_abg(s, road))
        # the starts differ by far more than the results do
        assert abs(starts[2][0][0] / start[0][0] - 1.0) > 0.01
        assert starts[20][1][0, 0] == pytest.approx(1.3 * start[1][0, 0], rel=1e-12)


def _abg(s, road):
    a, b, _, g = qc._system(s, road, s.tire_contact == "unilateral")
    return a, b, g


def test_non_gaussian_warns_where_the_wheel_is_off_the_road_often():
    """Beyond 1 % of the time off the road the derived closure's accuracy is not established
    (the lift-off development grid of docs/derived-closure.md): it says so, in the scalar call
    and in a batch; at 0.6 % (the paper's truck on class D at 30 m/s) it does not."""
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    with pytest.warns(st.SuspensionTFWarning, match="derived-lift-off"):
        rough = st.linearize(s, st.ISO8608Road("E", speed=20.0), closure="non-gaussian")
    assert rough.lift_off_fraction > 0.01
    with warnings.catch_warnings():
        warnings.simplefilter("error", st.SuspensionTFWarning)
        quiet = st.linearize(s, st.ISO8608Road("D", speed=30.0), closure="non-gaussian")
    assert 0.001 < quiet.lift_off_fraction < 0.01
    batch = st.linearize_batch({"road_class": ["D", "E"], "speed": [30.0, 20.0]},
                               closure="non-gaussian", tire_contact="unilateral")  # fmt: skip
    assert ["derived-lift-off" in str(w) for w in batch["warnings"]] == [False, True]


def test_non_gaussian_warns_where_friction_makes_the_strut_stick():
    """Development design 10 (a heavy truck on class B at 10 m/s, Ff = 811 N; Monte Carlo of
    docs/validation_grid.json): the friction's equivalent is 0.55 of the closure's damping,
    the strut sticks in Monte Carlo, and the closure's body acceleration is 2.6 % high: it
    warns, in the scalar call and in a batch. Design 7 (Ff = 922 N on class B at 30 m/s,
    share 0.32, acceleration within 0.5 %) and the paper's truck do not."""
    grid = json.loads((ROOT / "docs" / "validation_grid.json").read_text(encoding="utf-8"))
    designs = []
    for i in (10, 7):
        inp = dict(grid["designs"][i]["inputs"])
        road = st.ISO8608Road(inp.pop("road_class"), speed=inp.pop("speed"))
        designs.append((st.HydropneumaticSuspension.paper(**inp), road, grid["designs"][i]))
    (stuck, road, mc), (sliding, road7, _) = designs
    with pytest.warns(st.SuspensionTFWarning, match="derived-friction-stick"):
        res = st.linearize(stuck, road, closure="non-gaussian")
    assert res.rms["body_acceleration"] / mc["rms"]["body_acceleration"] - 1.0 > 0.02
    with warnings.catch_warnings():
        warnings.simplefilter("error", st.SuspensionTFWarning)
        st.linearize(sliding, road7, closure="non-gaussian")
        st.linearize(st.HydropneumaticSuspension.paper(), st.ISO8608Road("B", speed=10.0),
                     closure="non-gaussian")  # fmt: skip
    inputs = grid["designs"][10]["inputs"]
    batch = st.linearize_batch({k: [v] for k, v in inputs.items()}, closure="non-gaussian")
    assert "derived-friction-stick" in str(batch["warnings"][0])


@pytest.mark.parametrize("where, match", [
    (("liftoff", 9), "equivalent stiffness -[0-9.]+e\\+05 N/m and damping"),
    (("drawn", None), "equivalent linear car .* is unstable"),
])  # fmt: skip
def test_a_series_far_from_a_density_is_refused_with_why(where, match):
    """Wheels off the road 19 and 15 % of the time (by Monte Carlo, and by the Gaussian
    closure) where the series solves its equations but is far from a density (negative mass
    in the hundreds): a negative equivalent stiffness (lift-off design 9) and an unstable
    equivalent car (a heavy truck on class E, drawn like the test grid by a robustness sweep)
    had failed deep inside (a ParameterError of the linear car, a math domain error); each is
    a ConvergenceError that says which and why, and closure='non-gaussian' adds what to do
    instead. A negative equivalent tire stiffness, forced here, is refused the same way."""
    import sys

    sys.path.insert(0, str(ROOT / "docs"))
    from make_test_grid import road_of, suspension_of

    kind, i = where
    if kind == "liftoff":
        grid = json.loads((ROOT / "docs" / "liftoff_grid.json").read_text(encoding="utf-8"))
        d = grid["designs"][i]
    else:
        d = {"sprung_mass": 4627.228, "unsprung_mass": 486.543, "tire_stiffness": 1072312.1,
             "piston_area": 0.0060236346, "gas_volume": 0.0014610918,
             "hydraulic_damping": 380176.98, "friction_force": 394.564, "road_class": "E",
             "speed": 15.746}  # fmt: skip
    s, road = suspension_of(d), road_of(d)
    with pytest.raises(st.ConvergenceError, match=match) as got:
        st.linearize(s, road, closure="non-gaussian")
    assert "far from a density" in str(got.value) and "closure='gaussian'" in str(got.value)


def test_a_reference_that_overshoots_is_settled_by_shorter_moves(monkeypatch):
    """A heavy truck on class C at 26 m/s with bump stops at 1.5 σz and 1179 N of friction
    (drawn like the test grid by a robustness sweep): the full reference moves alternate and
    do not shrink (0.11 standard deviations after 100), so the closure had no answer. Halved
    moves where they stop contracting reach the fixed point, whose moment equations hold; the
    answer carries the stops' and the friction's warnings."""
    import suspension_tf.linearization.quasi_moment as qm

    s = st.HydropneumaticSuspension(
        sprung_mass=5272.562842, unsprung_mass=870.55641, tire_stiffness=765146.243066,
        piston_area=0.008364, gas_volume=0.00276, hydraulic_damping=66197.840431,
        friction_force=1179.117238, bump_stop_compression=0.019675321,
        bump_stop_extension=0.019675321, bump_stop_stiffness=2193782.998,
        tire_contact="unilateral",
    )  # fmt: skip
    road = st.ISO8608Road("C", speed=25.796389)
    res = derived_closure(s, road)
    assert res.moments.moment_residual < 1e-8 * res.moments.moment_scale
    codes = {w.code for w in st.linearize(s, road, closure="non-gaussian").warnings}
    assert {"bump-stop-contact", "derived-friction-stick"} <= codes
    monkeypatch.setattr(qm, "CONTRACTION", np.inf)  # always the full move
    with pytest.raises(st.ConvergenceError, match="did not settle in 100 moves"):
        derived_closure(s, road)


def test_a_variance_that_is_not_positive_is_refused():
    """A truncated series' variance can come out ≤ 0 (its E[F²] below E[F]²); the RMS of it
    would be a math domain error. It is a ConvergenceError that names the response."""
    res = derived_closure(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C")).moments
    qc._check_positive(res, body_acceleration=1.0, relative_dynamic_load=2.0)
    with pytest.raises(st.ConvergenceError, match=r"relative_dynamic_load variance is -0\.5, "
                                                  r"not positive.*far from a density"):  # fmt: skip
        qc._check_positive(res, body_acceleration=1.0, relative_dynamic_load=-0.5)


def test_a_negative_equivalent_tire_stiffness_is_refused(monkeypatch):
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    road = st.ISO8608Road("D", speed=30.0)
    closure = qc.derived_closure

    def pulled(*args, **kw):
        r = closure(*args, **kw)
        c = r.moments.force_regression.copy()
        c[2, 1] = -2.0 * s.tire_stiffness
        return dataclasses.replace(r, moments=dataclasses.replace(r.moments, force_regression=c))

    monkeypatch.setattr(qc, "derived_closure", pulled)
    with pytest.raises(st.ConvergenceError, match=r"equivalent tire stiffness -[0-9.e+]+ N/m"):
        st.linearize(s, road, closure="non-gaussian")


def test_order_change_is_the_change_from_the_order_below():
    """The series' own error estimate: its outputs against those of order 6 solved on its
    own (a separate call, continued from order 4 only), and none where there is no lower
    order (order 4 is continued from nothing)."""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("D", speed=20.0)
    r, r6 = derived_closure(s, road), derived_closure(s, road, order=6)
    assert (r.order, r.compared_order, r6.order, r6.compared_order) == (8, 6, 6, 4)
    for name in r.rms:
        want = r.rms[name] / r6.rms[name] - 1.0
        assert r.order_change[name] == pytest.approx(want, abs=1e-4), name
    assert r.mean_change == pytest.approx(r.mean_deflection - r6.mean_deflection,
                                          abs=1e-4 * r.rms["suspension_deflection"])  # fmt: skip
    assert r.largest_order_change == max(abs(r.order_change[n]) for n in RMS)
    assert 0.0 < r.largest_order_change < 0.02
    low = derived_closure(s, road, order=4)
    assert (low.order, low.compared_order, low.order_change, low.largest_order_change) == (
        4, None, None, None)  # fmt: skip


def test_non_gaussian_warns_where_the_series_has_not_settled_in_its_order():
    """Beyond a 2 % change from order 6 to 8 (the paper's truck, unilateral, on class E at
    20 m/s: 2.8 %, where the measured error is 3.1 %) the closure says so, with the numbers,
    in the scalar call, a batch (its ``order_change`` column equal to the scalar's) and the
    JSON of ``as_dict``; on class D at 30 m/s (1.2 %) it does not."""
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    moved = r"derived-order-change: .* moved by up to 2\.8 %"
    with pytest.warns(st.SuspensionTFWarning, match=moved):
        rough = st.linearize(s, st.ISO8608Road("E", speed=20.0), closure="non-gaussian")
    assert 0.02 < rough.order_change < 0.04
    assert rough.as_dict()["order_change"] == rough.order_change
    assert rough.as_dict()["order_mean_change"] == rough.order_mean_change
    quiet = st.linearize(s, st.ISO8608Road("D", speed=30.0), closure="non-gaussian")
    assert quiet.order_change < 0.02
    assert "derived-order-change" not in [w.code for w in quiet.warnings]
    batch = st.linearize_batch({"road_class": ["D", "E"], "speed": [30.0, 20.0]},
                               closure="non-gaussian", tire_contact="unilateral")  # fmt: skip
    assert ["derived-order-change" in str(w) for w in batch["warnings"]] == [False, True]
    assert batch["order_change"] == pytest.approx([quiet.order_change, rough.order_change])
    assert batch["order_mean_change"] == pytest.approx(
        [quiet.order_mean_change, rough.order_mean_change])  # fmt: skip
    gaussian = st.linearize(s, st.ISO8608Road("E", speed=20.0), closure="gaussian")
    assert gaussian.order_change is None and "order_change" not in gaussian.as_dict()


def test_the_order_change_rule_on_either_side_of_each_threshold():
    """2 % of an RMS value (relative), 2 % of the deflection's RMS for the mean (absolute)."""
    from suspension_tf.linearization.quarter_car_closure import not_settled

    assert not not_settled(0.0199, 1.99e-4, 0.01)
    assert not_settled(0.0201, 0.0, 0.01)
    assert not_settled(0.0, 2.01e-4, 0.01)
    assert not_settled(0.0, -2.01e-4, 0.01)
    assert not not_settled(0.0, -1.99e-4, 0.01)


def test_where_order_six_has_no_solution_order_eight_is_compared_with_order_four(monkeypatch):
    """Where order 6 has no solution (its reference does not settle: made so here, no
    development design does since the tire deflection went to degree 4), the estimate compares
    order 8 with order 4, solved to the full tolerance: the same as order 4 on its own. (The
    order is asked for: by default, a change this large continues to the grid-led series.)"""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("D", speed=20.0)
    series = qc.quasi_moment_closure

    def no_order_six(*args, **kw):
        if kw["order"] == 6:
            raise st.ConvergenceError("the quasi-moment closure's reference did not settle")
        return series(*args, **kw)

    monkeypatch.setattr(qc, "quasi_moment_closure", no_order_six)
    r, r4 = derived_closure(s, road, order=8), derived_closure(s, road, order=4)
    with pytest.raises(st.ConvergenceError, match="did not settle"):
        derived_closure(s, road, order=6)
    assert (r.order, r.compared_order) == (8, 4)
    for name in r.rms:
        assert r.order_change[name] == pytest.approx(r.rms[name] / r4.rms[name] - 1.0, abs=1e-6)
    assert r.mean_change == pytest.approx(r.mean_deflection - r4.mean_deflection,
                                          abs=1e-6 * r.rms["suspension_deflection"])  # fmt: skip


def test_a_series_with_no_lower_order_to_compare_with_warns(monkeypatch):
    """Where neither order 4 nor 6 solves (made so here; a digressive damper table does it,
    docs/derived-closure.md, section `tables`), order 8 has no estimate of its own error:
    ``derived-order-change`` says so, in the scalar call and in the batch, and a series asked
    for at order 4, which has no lower order by construction, does not."""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("D", speed=20.0)
    series = qc.quasi_moment_closure

    def only_eight(*args, **kw):
        if kw["order"] in (4, 6):
            raise st.ConvergenceError("the quasi-moment closure's reference did not settle")
        return series(*args, **kw)

    monkeypatch.setattr(qc, "quasi_moment_closure", only_eight)
    with pytest.warns(st.SuspensionTFWarning, match=r"derived-order-change: the derived "
                      r"closure has no estimate of its own error.*below 8"):  # fmt: skip
        r = st.linearize(s, road, closure="non-gaussian")
    assert r.order_change is None or math.isnan(r.order_change)
    batch = st.linearize_batch({"road_class": ["D"]}, closure="non-gaussian")
    assert "derived-order-change" in str(batch["warnings"][0])
    monkeypatch.setattr(qc, "quasi_moment_closure", series)
    with warnings.catch_warnings():
        warnings.simplefilter("error", st.SuspensionTFWarning)
        st.linearize(s, road, closure="non-gaussian", closure_order=4)


def _liftoff_design(i):
    import sys

    sys.path.insert(0, str(ROOT / "docs"))
    from make_test_grid import road_of, suspension_of

    grid = json.loads((ROOT / "docs" / "liftoff_grid.json").read_text(encoding="utf-8"))
    d = grid["designs"][i]
    return suspension_of(d), road_of(d), d


def _errors(r, mc):
    return {name: r.rms[name] / mc["rms"][name] - 1.0 for name in RMS}


def test_where_order_eight_has_not_settled_the_grid_led_series_continues_it():
    """Lift-off development designs (docs/liftoff_grid.json, their stored Monte Carlo): on
    design 4 (a heavy truck, class D at 23 m/s) order 8 moves 4.7 % from order 6 and misses
    the deflection by 4.8 %; the default continues to the grid-led series of order 14, which
    moves less from its order 12 and meets the bar (the deflection within 0.6 %), in the
    scalar call, in linearize and in a batch alike. On design 2 the grid-led series moves
    more from its order below than order 8 did, so order 8 is kept; the paper's truck, which
    has settled at order 8, is not continued."""
    s, road, mc = _liftoff_design(4)
    eight, led = derived_closure(s, road, order=8), derived_closure(s, road)
    assert (eight.order, eight.family) == (8, "hermite-2") and eight.largest_order_change > 0.04
    assert abs(_errors(eight, mc)["suspension_deflection"]) > 0.04
    assert (led.order, led.compared_order, led.family) == (14, 12, "grid-led")
    assert led.largest_order_change < eight.largest_order_change
    assert max(abs(e) for e in _errors(led, mc).values()) < 0.02
    assert abs(led.mean_deflection / mc["mean_deflection"] - 1.0) < 0.05
    lin = st.linearize(s, road, closure="non-gaussian")
    assert lin.rms["suspension_deflection"] == led.rms["suspension_deflection"]
    assert lin.closure_order == 14  # the result says which series it is of
    asked = st.linearize(s, road, closure="non-gaussian", closure_order=8)  # not continued
    assert asked.closure_order == 8
    assert asked.rms["suspension_deflection"] == eight.rms["suspension_deflection"]
    s2, road2, _ = _liftoff_design(2)
    kept = derived_closure(s2, road2)
    assert (kept.order, kept.family) == (8, "hermite-2") and kept.largest_order_change > 0.02
    paper = derived_closure(st.HydropneumaticSuspension.paper(), st.ISO8608Road("D", speed=20.0))
    assert paper.order == 8 and paper.largest_order_change < 0.02


def test_the_grid_led_continuation_gives_up_after_its_moves(monkeypatch):
    """Each order of the grid-led continuation has ``GRID_LED_MOVES`` reference moves (40),
    fewer than the series' own 100: lift-off development design 4 settles its orders 12 and
    14 in about 6 and 11, so with 5 the continuation is given up and order 8 kept, and with the
    default it is kept; the series' own ``max_iter`` bounds it too (9: orders 4-12 settle in
    at most 7 moves, order 14 does not)."""
    s, road, _ = _liftoff_design(4)
    assert derived_closure(s, road).family == "grid-led"
    monkeypatch.setattr(qc, "GRID_LED_MOVES", 5)
    fallback = derived_closure(s, road)
    assert (fallback.order, fallback.family) == (8, "hermite-2")
    assert fallback.rms == derived_closure(s, road, order=8).rms
    monkeypatch.setattr(qc, "GRID_LED_MOVES", 500)  # the series' own max_iter still bounds it
    assert derived_closure(s, road, max_iter=9).family == "hermite-2"


@pytest.mark.parametrize("bad", [7, 0, 12, -2, 6.0, True, "6"])
def test_closure_order_is_checked_before_any_work(bad):
    """``closure_order`` is an even int in [2, 10], for the non-Gaussian closure only: each
    bad value is refused with its name, its value and the valid range, by linearize,
    linearize_batch, sweep, simulate and match alike."""
    s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("C")
    calls = (lambda o: st.linearize(s, road, closure="non-gaussian", closure_order=o),
             lambda o: st.linearize_batch({"speed": [20.0]}, closure="non-gaussian",
                                          closure_order=o),
             lambda o: st.sweep({"speed": [20.0]}, closure="non-gaussian", closure_order=o),
             lambda o: simulate(s, road, closure="non-gaussian", closure_order=o),
             lambda o: match(s, road, damping_ratio=0.3, frequency_ratio=0.25,
                             closure="non-gaussian", closure_order=o))  # fmt: skip
    for call in calls:
        with pytest.raises(st.ParameterError, match=r"closure_order must be an even int in "
                           rf"\[2, 10\].*got {bad!r}"):  # fmt: skip
            call(bad)
    with pytest.raises(st.ParameterError, match=r"closure_order = 6 applies to "
                       r"closure='non-gaussian'.*not to closure='gaussian'"):  # fmt: skip
        st.linearize(s, road, closure_order=6)
    with pytest.raises(st.ParameterError, match=r"closure_order = 6 applies to "
                       r"closure='non-gaussian' \(the corners' series\), not to "
                       r"closure='gaussian'"):  # fmt: skip
        st.linearize(st.Vehicle.half_car(1300.0, 2000.0, 1.1, 1.5, st.Strut.paper(), 38.0,
                                          2.0e5), road, closure_order=6)  # fmt: skip


def test_closure_order_in_a_batch_is_the_scalar_series_of_that_order():
    """A batch at ``closure_order`` equals derived_closure of that order row by row, and every
    column of the non-Gaussian batch with a unilateral tire has its SI unit."""
    s = dataclasses.replace(st.HydropneumaticSuspension.paper(), tire_contact="unilateral")
    batch = st.linearize_batch({"road_class": ["C", "D"]}, closure="non-gaussian",
                               tire_contact="unilateral", closure_order=4)  # fmt: skip
    assert list(batch["closure_order"]) == [4.0, 4.0]
    for i, c in enumerate("CD"):
        ref = derived_closure(s, st.ISO8608Road(c), order=4)
        for name in RMS:
            assert batch[name][i] == pytest.approx(ref.rms[name], rel=1e-12)
    assert batch.settings()["closure_order"] == 4
    assert "closure_order" not in st.linearize_batch({"speed": [20.0]}).settings()
    units = batch.units()
    labels = ("warnings", "converged", "error", "road_class")  # not quantities
    missing = [n for n, u in units.items() if u == "" and n not in labels]
    assert missing == []
    assert units["closure_order"] == "1" and units["order_mean_change"] == "m"


def test_jupyter_shows_the_series_its_estimate_and_the_regression():
    """A notebook cell shows the series' order and own error estimate, the RMS responses,
    the mean and the force's regression per state with its unit, not the density's arrays."""
    from IPython.lib.pretty import pretty

    r = derived_closure(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
    lines = pretty(r).splitlines()
    moved = f"RMS moved up to {100 * r.largest_order_change:.2g} % from order 6"
    assert lines[0] == f"DerivedClosureResult (quasi-moment of order 8, family hermite-2; {moved})"
    cut = lines.index("the strut force's regression on each state")
    rows = {line.split()[0]: line.split()[1:] for line in lines[1:cut]}
    for name in RMS:
        assert rows[name][0] == f"{r.rms[name]:.4g}"
    assert rows["mean_deflection"] == [f"{r.mean_deflection:.4g}", "m"]
    rows = {line.split()[0]: line.split()[1:] for line in lines[cut + 1 :]}
    assert list(rows) == list(qc.STATES)
    assert rows["suspension_velocity"] == [f"{r.regression[1]:.4g}", "N*s/m"]
    assert rows["road_displacement"] == [f"{r.regression[4]:.4g}", "N/m"]
    assert len(pretty(r)) < len(repr(r)) / 10


def test_the_taylor_spring_is_closed_as_its_own_model():
    """spring="taylor": the car with the paper's two-term Taylor spring, closed by the series,
    against that car's own Monte Carlo (simulate(..., spring="taylor")). A small gas volume
    on class D, where the two laws' mean deflections differ by some 7 %: the closure follows
    the Taylor car, not the gas law's, and where the paper's Gaussian linearization of the same
    spring misses the deflection by more than 4 %, it is within 2 % on every RMS value."""
    s = st.HydropneumaticSuspension.paper(gas_volume=1.2e-3)
    road = st.ISO8608Road("D", speed=20.0)
    mc = simulate(s, road, spring="taylor", duration=200.0, runs=64, seed=3)
    se = mc.mean_stderr["suspension_deflection"]
    taylor = derived_closure(s, road, spring="taylor")
    gas = derived_closure(s, road)
    for name in RMS:
        assert abs(taylor.rms[name] / mc.rms[name] - 1.0) < 0.02, name
    assert abs(taylor.mean_deflection - mc.mean_deflection) < max(0.05 * abs(mc.mean_deflection),
                                                                   3 * se)  # fmt: skip
    assert abs(gas.mean_deflection - mc.mean_deflection) > 5 * se  # the other law's car
    paper = st.linearize(s, road, spring="taylor")
    assert paper.rms["suspension_deflection"] / mc.rms["suspension_deflection"] - 1.0 < -0.04
    # linearize and the batch close the same model
    lin = st.linearize(s, road, spring="taylor", closure="non-gaussian")
    assert lin.spring == "taylor"
    assert lin.rms["suspension_deflection"] == pytest.approx(taylor.rms["suspension_deflection"],
                                                             rel=1e-12)  # fmt: skip
    batch = st.linearize_batch({"gas_volume": [1.2e-3], "road_class": "D", "speed": 20.0},
                               spring="taylor", closure="non-gaussian")  # fmt: skip
    assert float(batch["mean_deflection"][0]) == pytest.approx(taylor.mean_deflection, rel=1e-9)


def test_the_derived_closure_refuses_an_unknown_spring():
    with pytest.raises(st.ParameterError, match=r"spring must be one of .*got 'exact'"):
        derived_closure(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"), spring="exact")


@pytest.mark.parametrize("model", ["filtered", "white"])
def test_with_linear_forces_a_damped_tire_closes_to_the_linear_cars_lyapunov(model):
    """The damped tire's terms in the closure's system (ct żt on the wheel, the road's white
    velocity a noise on ż2): with a linear strut k z2 + c ż2 the series is the Lyapunov
    Gaussian of the linear car, here against the independent state space of
    ``QuarterCar(..., tire_damping=ct)`` (``rms_lyapunov``)."""
    from suspension_tf.linear.spectra import rms_lyapunov

    ct, k, c = 4000.0, 2.6e5, 3.0e4
    s = st.HydropneumaticSuspension.paper(tire_damping=ct)
    road = st.ISO8608Road("D", speed=20.0, model=model)
    a, b, _, g = qc._system(s, road, False)

    def linear(x):
        return np.column_stack([k * x[:, 0] + c * x[:, 1], np.zeros(len(x))])

    res = quasi_moment_closure(a, b, linear, g, order=4, nodes=41, width=7.0, grid_states=2,
                               hermite_degree=2, tol=1e-10)  # fmt: skip
    car = st.QuarterCar(sprung_mass=s.sprung_mass, unsprung_mass=s.unsprung_mass,
                        tire_stiffness=s.tire_stiffness, stiffness=k, damping=c,
                        tire_damping=ct)  # fmt: skip
    ref = rms_lyapunov(car, road)
    got = dict(zip(("suspension_deflection", "suspension_velocity", "tire_deflection"),
                   np.sqrt(np.diag(res.covariance)[:3])))  # fmt: skip
    for name, value in got.items():
        assert value == pytest.approx(ref[name], rel=1e-8), name
    acc = np.sqrt(res.force_second_moment[0, 0] - res.force_mean[0] ** 2) / s.sprung_mass
    assert acc == pytest.approx(ref["body_acceleration"], rel=1e-8)


def test_a_damped_tire_is_closed_against_its_monte_carlo():
    """A damped tire (3000 N·s/m on the paper's truck, class D): every RMS value within 2 % of
    the Monte Carlo of the nonlinear car (which takes the tire's impulse ct Δzr exactly) and the
    mean within its bar, where the Gaussian linearization misses the deflection by > 4 %."""
    s = st.HydropneumaticSuspension.paper(tire_damping=3000.0)
    road = st.ISO8608Road("D", speed=20.0)
    mc = simulate(s, road, duration=200.0, runs=64, seed=3)
    res = derived_closure(s, road)
    for name in RMS:
        assert abs(res.rms[name] / mc.rms[name] - 1.0) < 0.02, name
    se = mc.mean_stderr["suspension_deflection"]
    assert abs(res.mean_deflection - mc.mean_deflection) < max(0.05 * abs(mc.mean_deflection),
                                                               3 * se)  # fmt: skip
    gauss = st.linearize(s, road)
    assert gauss.rms["suspension_deflection"] / mc.rms["suspension_deflection"] - 1.0 < -0.04
    lin = st.linearize(s, road, closure="non-gaussian")
    assert lin.rms["tire_deflection"] == pytest.approx(res.rms["tire_deflection"], rel=1e-12)
    undamped = derived_closure(st.HydropneumaticSuspension.paper(), road)
    assert res.rms["tire_deflection"] < 0.99 * undamped.rms["tire_deflection"]
