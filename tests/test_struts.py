"""Real struts: asymmetric orifice, damper table, bump stops — closed forms against quadrature,
the engine, the simulator, the batch and the command line."""

import dataclasses
import itertools
import json
import math
import warnings

import numpy as np
import pytest
import scipy.integrate
import scipy.stats
from hypothesis import given, settings
from hypothesis import strategies as hs

import suspension_tf as st
from suspension_tf.cli import main
from suspension_tf.design import match, optimize
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linearization.elements import (
    SQRT_8_OVER_PI,
    AsymmetricOrificeDamper,
    BumpStops,
    SpringWithStops,
    TabulatedDamper,
    TaylorGasSpring,
)
from suspension_tf.model.damper_table import DamperTable
from suspension_tf.simulation.monte_carlo import (
    _events,
    _force_bin,
    _force_tail,
    _run_chunk,
    _seed_states,
    _spec,
    simulate,
    time_history,
)

PAPER = st.HydropneumaticSuspension.paper()
R = PAPER.hydraulic_damping
ONE = np.array([0])


def gauss(f, sigma, mean=0.0, breaks=()):
    """E[f(x)] for x ~ N(mean, σ²) by adaptive quadrature, split at the kinks."""
    pts = sorted({mean - 12 * sigma, mean + 12 * sigma, *[b for b in breaks
                  if abs(b - mean) < 12 * sigma]})  # fmt: skip
    pdf = scipy.stats.norm(mean, sigma).pdf
    return sum(scipy.integrate.quad(lambda x: f(x) * pdf(x), a, b, epsabs=0, epsrel=1e-13,
                                    limit=200)[0] for a, b in itertools.pairwise(pts))  # fmt: skip


# --- the elements' Gaussian expectations against quadrature (1e-10) ---------------------------
@pytest.mark.parametrize("rc, rr, sigma", [(1e5, 2.5e5, 0.12), (3e5, 1e5, 0.05), (R, R, 0.2)])
def test_asymmetric_orifice_equals_quadrature(rc, rr, sigma):
    force = lambda v: rc * v * v if v > 0 else -rr * v * v  # noqa: E731
    slope = lambda v: 2 * rc * v if v > 0 else -2 * rr * v  # noqa: E731
    lam, mean = AsymmetricOrificeDamper(rc, rr).damping(ONE, np.array([sigma]))
    assert lam[0] == pytest.approx(gauss(slope, sigma, breaks=[0.0]), rel=1e-10)
    assert mean[0] == pytest.approx(gauss(force, sigma, breaks=[0.0]), rel=1e-10, abs=1e-9)
    if rc == rr:  # the paper's orifice, to the last bit
        assert lam[0] == SQRT_8_OVER_PI * rc * sigma and mean[0] == 0.0


@settings(max_examples=40, deadline=None)
@given(
    knots=hs.lists(hs.floats(-2.0, 2.0), min_size=2, max_size=8, unique=True),
    slopes=hs.lists(hs.floats(100.0, 1e5), min_size=8, max_size=8),
    sigma=hs.floats(0.02, 1.0),
)
def test_table_equals_quadrature(knots, slopes, sigma):
    v = np.sort(np.array(knots))
    if np.min(np.diff(v)) < 1e-3:
        return
    f = np.concatenate([[0.0], np.cumsum(np.diff(v) * np.array(slopes[: v.size - 1]))])
    f -= np.interp(0.0, v, f) if v[0] <= 0 <= v[-1] else f[0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        table = DamperTable(velocity=v, force=f)
    lam, mean = TabulatedDamper(table).damping(ONE, np.array([sigma]))
    s = table.slopes
    slope = lambda x: s[min(max(np.searchsorted(v, x) - 1, 0), s.size - 1)]  # noqa: E731
    scale = float(np.max(np.abs(f))) + float(np.max(s)) * sigma
    assert lam[0] == pytest.approx(gauss(slope, sigma, breaks=v), rel=1e-10)
    assert mean[0] == pytest.approx(gauss(lambda x: float(table.force_at(x)), sigma, breaks=v),
                                    rel=1e-10, abs=1e-10 * scale)  # fmt: skip


@pytest.mark.parametrize("sc, se, m, sigma", [(0.02, 0.03, -0.001, 0.012), (0.01, np.inf, 0.002,
                         0.02), (np.inf, 0.005, 0.0, 0.01), (0.0, 0.0, 0.001, 0.01)])  # fmt: skip
def test_bump_stops_equal_quadrature(sc, se, m, sigma):
    kb = 3e6
    force = lambda z: kb * (z - sc) if z > sc else (kb * (z + se) if z < -se else 0.0)  # noqa: E731
    slope = lambda z: kb if (z > sc or z < -se) else 0.0  # noqa: E731
    stops = BumpStops(kb, sc, se)
    fb, kbar, qc, pe = stops.statistics(ONE, np.array([m]), np.array([sigma]))
    breaks = [b for b in (sc, -se) if np.isfinite(b)]
    assert fb[0] == pytest.approx(gauss(force, sigma, m, breaks), rel=1e-10, abs=1e-9)
    assert kbar[0] == pytest.approx(gauss(slope, sigma, m, breaks), rel=1e-10, abs=1e-9)
    assert qc[0] == pytest.approx(gauss(lambda z: float(z > sc), sigma, m, breaks), rel=1e-10,
                                  abs=1e-15)  # fmt: skip
    assert pe[0] == pytest.approx(gauss(lambda z: float(z < -se), sigma, m, breaks), rel=1e-10,
                                  abs=1e-15)  # fmt: skip


def test_spring_with_stops_balances_the_mean_force():
    k1, k2, _ = PAPER.taylor_coefficients
    base = TaylorGasSpring(k1, k2, PAPER.gas_volume, PAPER.piston_area, 1.4)
    stops = BumpStops(4e6, 0.012, 0.02)
    spring = SpringWithStops(base, stops)
    sigma, load = np.array([0.01]), np.array([-300.0])
    m, k, failures = spring.solve_mean(ONE, sigma, load)
    assert not failures
    m = float(m[0])
    total = gauss(lambda z: k1 * z + k2 * z * z + float(stops.statistics(ONE, np.array([z]),
                  np.array([1e-300]))[0][0]), 0.01, m, [0.012, -0.02])  # fmt: skip
    assert total == pytest.approx(-300.0, abs=1e-6)
    kq = k1 + 2 * k2 * m + float(stops.statistics(ONE, np.array([m]), sigma)[1][0])
    assert k[0] == pytest.approx(kq, rel=1e-12)


def test_table_of_the_orifice_reproduces_it_to_the_interpolation_error():
    # a table sampled from R v|v| at spacing h (a knot at 0): each chord's slope is F' at its
    # midpoint, so E[F'] is a midpoint rule of 2R E|v|; its error is +h²/(12 σ²) relative,
    # to leading order (derivation: suspension_tf.linearization.elements.TabulatedDamper)
    sigma = 0.12
    for h in (0.012, 0.024, 0.048):
        v = np.arange(-40, 41) * h
        table = DamperTable.sampled(lambda x: R * x * abs(x), v)
        lam, mean = TabulatedDamper(table).damping(ONE, np.array([sigma]))
        exact = SQRT_8_OVER_PI * R * sigma
        assert lam[0] / exact - 1 == pytest.approx(h * h / (12 * sigma**2), rel=0.03)
        assert abs(mean[0]) < 1e-9 * R * sigma**2  # odd table: no mean force
    # the whole linearization: the table alone against the orifice alone
    v = np.arange(-300, 301) * 0.01
    table = DamperTable.sampled(lambda x: R * x * abs(x), v)
    ref = st.linearize(PAPER)
    tab = st.linearize(st.HydropneumaticSuspension.paper(hydraulic_damping=0.0,
                                                         damper_table=table))  # fmt: skip
    bound = 0.01**2 / (12 * ref.velocity_std**2)
    assert abs(tab.equivalent_damping / ref.equivalent_damping - 1) < bound
    assert tab.rms["suspension_deflection"] == pytest.approx(
        ref.rms["suspension_deflection"], rel=bound
    )


# --- the linearization of a real strut ----------------------------------------------------------
def test_paper_strut_is_unchanged():
    ref = st.linearize(PAPER)
    same = st.linearize(st.HydropneumaticSuspension.paper(compression_damping=R,
                                                          rebound_damping=R))  # fmt: skip
    assert same.rms == ref.rms and same.mean_deflection == ref.mean_deflection
    assert ref.damper_mean_force is None and ref.bump_stop_contact_fraction is None
    plain = st.linearize_batch({"hydraulic_damping": [1e5, R]})
    strut = st.linearize_batch({"hydraulic_damping": [1e5, R], "bump_stop_stiffness": 0.0})
    for name in ("equivalent_damping", "mean_deflection", *RESPONSES):
        np.testing.assert_array_equal(plain[name], strut[name])


def test_heavier_rebound_sinks_the_strut():
    sym = st.linearize(PAPER)
    asym = st.linearize(st.HydropneumaticSuspension.paper(compression_damping=0.8e5,
                                                          rebound_damping=2.6e5))  # fmt: skip
    sv = asym.velocity_std
    assert asym.damper_mean_force == pytest.approx((0.8e5 - 2.6e5) * sv**2 / 2, rel=1e-12)
    assert asym.asymmetry_mean_shift > 0 and asym.mean_deflection > sym.mean_deflection
    # to first order the spring carries the mean damper force: Δm ≈ -E[F_d] / k
    approx = -asym.damper_mean_force / asym.equivalent_stiffness
    assert asym.asymmetry_mean_shift == pytest.approx(approx, rel=0.05)
    # (Rc + Rr)/2 = R: the same equivalent damping law, a (slightly) different fixed point
    assert asym.equivalent_damping == pytest.approx(sym.equivalent_damping, rel=0.01)


def test_stops_stiffen_and_report_their_contact():
    far = st.linearize(st.HydropneumaticSuspension.paper(
        bump_stop_compression=1.0, bump_stop_extension=1.0, bump_stop_stiffness=5e6))  # fmt: skip
    ref = st.linearize(PAPER)
    assert far.equivalent_stiffness == pytest.approx(ref.equivalent_stiffness, rel=1e-12)
    assert far.bump_stop_contact_fraction < 1e-300 or far.bump_stop_contact_fraction == 0.0
    sz = ref.deflection_std
    near = st.linearize(st.HydropneumaticSuspension.paper(
        bump_stop_compression=1.5 * sz, bump_stop_extension=1.5 * sz,
        bump_stop_stiffness=5e6))  # fmt: skip
    assert near.equivalent_stiffness > 1.3 * ref.equivalent_stiffness
    assert 0.01 < near.bump_stop_contact_fraction < 0.2
    assert near.bump_stop_contact_fraction == pytest.approx(
        near.compression_stop_fraction + near.extension_stop_fraction, rel=1e-15
    )
    assert near.rms["body_acceleration"] > ref.rms["body_acceleration"]  # a stiffer ride
    out = near.as_dict()
    assert out["bump_stop_contact_fraction"] == near.bump_stop_contact_fraction


def test_real_strut_refuses_the_fitted_closure_and_match():
    s = st.HydropneumaticSuspension.paper(rebound_damping=3e5)
    with pytest.raises(st.ParameterError, match="closure='fitted' is fitted to the paper's"):
        st.linearize(s, closure="fitted")
    with pytest.raises(st.ParameterError, match="match inverts the paper's strut"):
        match(s, st.ISO8608Road("C"), damping_ratio=0.4, frequency_ratio=0.25)


def test_the_derived_closure_takes_a_real_strut():
    """closure="non-gaussian" (derived, not fitted) closes an asymmetric orifice with stops and
    a damper table, in the scalar call and in a batch alike."""
    table = DamperTable(velocity=(-1.0, 0.0, 1.0), force=(-6e4, 0.0, 2e4))
    s = st.HydropneumaticSuspension.paper(rebound_damping=3e5, bump_stop_compression=0.02,
                                          bump_stop_extension=0.02, bump_stop_stiffness=2e6,
                                          damper_table=table)  # fmt: skip
    res = st.linearize(s, closure="non-gaussian")
    ref = st.linearization.derived_closure(s, st.ISO8608Road("C", speed=20.0))
    assert res.rms == ref.rms and res.mean_deflection == ref.mean_deflection
    gauss = st.linearize(s, spring="gaussian")
    assert res.mean_deflection != gauss.mean_deflection  # the asymmetry's jacking, its own
    batch = st.linearize_batch({"rebound_damping": [3e5], "bump_stop_compression": [0.02],
                                "bump_stop_extension": [0.02], "bump_stop_stiffness": [2e6]},
                               damper_table=table, closure="non-gaussian")  # fmt: skip
    for name in RESPONSES:
        assert float(batch[name][0]) == pytest.approx(res.rms[name], rel=1e-12)


def test_batch_and_sweep_equal_the_scalar_calls():
    table = DamperTable(velocity=(-1.0, 0.0, 1.0), force=(-6e4, 0.0, 2e4))
    res = st.sweep({"rebound_damping": [1.7e5, 4e5], "bump_stop_clearance": [0.01, 0.03],
                    "bump_stop_stiffness": [2e6]}, damper_table=table)  # fmt: skip
    assert res.shape == (2, 2, 1)
    for i in range(4):
        row = res.row(i)
        s = st.HydropneumaticSuspension.paper(
            rebound_damping=row["rebound_damping"],
            bump_stop_compression=row["bump_stop_clearance"],
            bump_stop_extension=row["bump_stop_clearance"], bump_stop_stiffness=2e6,
            damper_table=table)  # fmt: skip
        one = st.linearize(s)
        assert row["mean_deflection"] == one.mean_deflection
        assert row["bump_stop_contact_fraction"] == one.bump_stop_contact_fraction
        assert row["damper_mean_force"] == one.damper_mean_force
        for n in RESPONSES:
            assert row[n] == one.rms[n]


def test_optimize_over_the_rebound_coefficient():
    s = st.HydropneumaticSuspension.paper(compression_damping=1e5, rebound_damping=2e5)
    opt = optimize(s, st.ISO8608Road("C"), objective="relative_dynamic_load",
                   over=("rebound_damping",), bounds={"rebound_damping": (5e4, 6e5)})  # fmt: skip
    grid = st.linearize_batch({"compression_damping": 1e5,
                               "rebound_damping": np.linspace(5e4, 6e5, 400)})  # fmt: skip
    assert opt.objective <= np.nanmin(grid["relative_dynamic_load"]) * (1 + 1e-6)


# --- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize("velocity, force, needle", [
    ((0.0, 1.0, 0.5), (0.0, 1.0, 2.0), "row 3: velocity 0.5 m/s does not increase"),
    ((0.0, 1.0, 2.0), (0.0, 100.0, 50.0), "row 3: force 50.0 N .* does not decrease"),
    ((0.0,), (0.0,), "at least two rows"),
    ((0.0, 1.0), (0.0, math.nan), "row 2: force nan N is not finite"),
    ((0.0, math.inf), (0.0, 1.0), "row 2: velocity inf m/s is not finite"),
    ((0.0, 1.0), (5.0, 5.0), "constant"),
])  # fmt: skip
def test_bad_tables_name_the_row(velocity, force, needle):
    with pytest.raises(st.ParameterError, match=needle):
        DamperTable(velocity=velocity, force=force)


def test_table_with_a_static_force_warns():
    with pytest.warns(st.SuspensionTFWarning, match="force at zero velocity is 100 N"):
        DamperTable(velocity=(-1.0, 0.0, 1.0), force=(-900.0, 100.0, 1000.0))


def test_csv_reader(tmp_path):
    p = tmp_path / "d.csv"
    p.write_text("# dynamometer run 3\nvelocity_m_s,force_N\n-1, -2000\n\n0,0\n1,800\n")
    t = DamperTable.from_csv(p)
    assert t.velocity == (-1.0, 0.0, 1.0) and t.force == (-2000.0, 0.0, 800.0)
    p.write_text("0,0\n1,2,3\n")
    with pytest.raises(st.ParameterError, match="row 2: 3 columns"):
        DamperTable.from_csv(p)
    p.write_text("0,0\nfast,2\n")
    with pytest.raises(st.ParameterError, match="row 2: 'fast,2' is not two numbers"):
        DamperTable.from_csv(p)


@pytest.mark.parametrize("changes, needle", [
    ({"bump_stop_compression": -0.01, "bump_stop_stiffness": 1e6}, "bump_stop_compression"),
    ({"bump_stop_compression": 0.01, "bump_stop_stiffness": -1.0}, "bump_stop_stiffness"),
    ({"bump_stop_compression": 0.01}, "bump_stop_stiffness must be > 0"),
    ({"bump_stop_stiffness": 1e6}, "needs a clearance"),
    ({"rebound_damping": -5.0}, "rebound_damping"),
    ({"damper_table": [(0, 0), (1, 1)]}, "damper_table must be a DamperTable"),
    ({"hydraulic_damping": 0.0, "compression_damping": 0.0, "rebound_damping": 0.0},
     "undamped"),
])  # fmt: skip
def test_bad_strut_parameters(changes, needle):
    with pytest.raises(st.ParameterError, match=needle):
        st.HydropneumaticSuspension.paper(**changes)


def test_bad_batch_strut_parameters():
    with pytest.raises(st.ParameterError, match=r"bump_stop_extension must be .* index 1"):
        st.linearize_batch({"bump_stop_extension": [0.01, -0.01], "bump_stop_stiffness": 1e6})
    with pytest.raises(st.ParameterError, match="bump_stop_stiffness must be > 0"):
        st.linearize_batch({"bump_stop_compression": [0.01, 0.02]})
    with pytest.raises(st.ParameterError, match=r"bump_stop_clearance .* not both"):
        st.sweep({"bump_stop_clearance": [0.01], "bump_stop_compression": [0.02]})


# --- the simulator -------------------------------------------------------------------------------
def test_simulator_counts_the_stops_and_the_force_tail():
    s = st.HydropneumaticSuspension.paper(compression_damping=1e5, rebound_damping=2.5e5,
                                          bump_stop_compression=0.01, bump_stop_extension=0.012,
                                          bump_stop_stiffness=2e6)  # fmt: skip
    road = st.ISO8608Road("C")
    # one run through the Monte Carlo's chunk runner, and the same run as a time history
    spec = _spec(s, road, "exact", 1e-3, 20.0, 1.0)
    width = _force_bin(s, road)
    spec = dataclasses.replace(spec, p=(*spec.p[:-1], width))
    acc, _, _ = _run_chunk(spec, _seed_states(5, 1))
    events = _events(acc, 1e-3, road.speed, None, stops=True)[0]
    events.update(_force_tail(acc, width))
    hist = time_history(s, road, duration=20.0, transient=1.0, seed=5)
    z2 = hist.suspension_deflection
    assert events["compression_stop_fraction"] == np.mean(z2 > 0.01) > 0
    assert events["extension_stop_fraction"] == np.mean(z2 < -0.012) > 0
    # the strut force of the recorded samples, from the element definitions
    force = np.abs(s.spring_force(z2) + s.bump_stop_force(z2)
                   + s.damper_force(hist.suspension_velocity))  # fmt: skip
    assert events["strut_force_peak"] == pytest.approx(force.max(), rel=1e-9)
    assert abs(events["strut_force_p999"] - np.percentile(force, 99.9)) < 2 * width


def test_asymmetric_damper_in_time_sinks_as_predicted():
    road = st.ISO8608Road("C")
    sym = simulate(PAPER, road, duration=60.0, runs=8, seed=2)
    s = st.HydropneumaticSuspension.paper(compression_damping=0.8e5, rebound_damping=2.6e5)
    asym = simulate(s, road, duration=60.0, runs=8, seed=2)
    shift = asym.mean_deflection - sym.mean_deflection
    pred = st.linearize(s).asymmetry_mean_shift
    se = math.hypot(asym.mean_stderr["suspension_deflection"],
                    sym.mean_stderr["suspension_deflection"])  # fmt: skip
    assert shift > 0
    assert abs(shift - pred) < 0.15 * pred + 4 * se  # the Gaussian mean force: docs/validation.md


# --- the command line ----------------------------------------------------------------------------
def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_analyze_real_strut_json(capsys, tmp_path):
    p = tmp_path / "d.csv"
    p.write_text("velocity,force\n-1,-3000\n0,0\n1,1200\n")
    code, out, _ = run(capsys, "analyze", "--json", "--compression-damping", "1e5",
                         "--rebound-damping", "2.5e5", "--bump-stop-clearance", "0.02",
                         "--bump-stop-stiffness", "2e6", "--damper-table", str(p))  # fmt: skip
    assert code == 0
    d = json.loads(out)
    s = st.HydropneumaticSuspension.paper(
        hydraulic_damping=1.75e5, compression_damping=1e5, rebound_damping=2.5e5,
        bump_stop_compression=0.02, bump_stop_extension=0.02, bump_stop_stiffness=2e6,
        damper_table=DamperTable.from_csv(p))  # fmt: skip
    ref = st.linearize(s)
    assert d["bump_stop_contact_fraction"] == ref.bump_stop_contact_fraction
    assert d["damper_mean_force"] == ref.damper_mean_force
    assert d["inputs"]["rebound_damping"] == 2.5e5 and d["units"]["bump_stop_contact_fraction"]
    assert d["inputs"]["damper_table"][2] == [1.0, 1200.0]


def test_cli_simulate_reports_stops_and_force(capsys):
    code, out, _ = run(capsys, "simulate", "--json", "--runs", "2", "--duration", "5",
                       "--bump-stop-compression", "0.01",
                       "--bump-stop-stiffness", "1e6")  # fmt: skip
    d = json.loads(out)
    assert code == 0 and "bump_stop_contact_fraction" in d and d["strut_force_peak"] > 0
    assert d["units"]["strut_force_peak"] == "N"


def test_cli_sweep_over_clearance(capsys):
    code, out, _ = run(capsys, "sweep", "--bump-stop-clearance", "0.01,0.02",
                       "--bump-stop-stiffness", "2e6", "--json")  # fmt: skip
    rows = json.loads(out)["rows"]
    assert code == 0 and [r["bump_stop_clearance"] for r in rows] == [0.01, 0.02]
    assert rows[0]["bump_stop_contact_fraction"] > rows[1]["bump_stop_contact_fraction"]


@pytest.mark.parametrize("args, needle", [
    (["--hydraulic-damping", "1e5", "--compression-damping", "1e5", "--rebound-damping", "2e5"],
     "not both"),
    (["--compression-damping", "1e5"], "together"),
    (["--bump-stop-clearance", "0.02"], "bump_stop_stiffness must be > 0"),
    (["--bump-stop-clearance", "-0.02", "--bump-stop-stiffness", "1e6"], "bump_stop_compression"),
    (["--bump-stop-clearance", "0.02", "--bump-stop-extension", "0.01", "--bump-stop-stiffness",
      "1e6"], "not both"),
    (["--bump-stop-stiffness=-1e6", "--bump-stop-clearance", "0.02"], "bump_stop_stiffness"),
    (["--damper-table", "/nonexistent/d.csv"], "cannot be read"),
])  # fmt: skip
@pytest.mark.parametrize("cmd", ["analyze", "simulate"])
def test_cli_bad_strut_input_exit_2_one_line(capsys, cmd, args, needle):
    code, _, err = run(capsys, cmd, *args)
    assert code == 2 and err.count("\n") == 1 and needle in err, err


def test_cli_table_warning_one_line(capsys, tmp_path):
    p = tmp_path / "w.csv"
    p.write_text("-1,-900\n0,100\n1,1000\n")
    code, _, err = run(capsys, "analyze", "--damper-table", str(p))
    assert code == 0
    assert "warning: damper table: the force at zero velocity is 100 N" in err


def test_damper_table_refuses_a_two_dimensional_column_and_hints_at_the_sign():
    from suspension_tf import DamperTable, ParameterError

    with pytest.raises(ParameterError, match="one-dimensional"):
        DamperTable(velocity=[[0.0, 1.0]], force=[[0.0, 1.0]])
    with pytest.raises(ParameterError, match="velocity positive in compression"):
        DamperTable(velocity=[-1.0, 0.0, 1.0], force=[2e3, 0.0, 1e3])


def test_damper_table_help_states_the_sign_convention(capsys):
    with pytest.raises(SystemExit):
        main(["analyze", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "velocity positive in compression" in text and "masses unswapped" not in text


def test_a_table_only_damper_is_reported_as_the_table(tmp_path, capsys):
    path = tmp_path / "d.csv"
    path.write_text("velocity,force\n-1,-2e5\n0,0\n1,1e5\n")
    assert main(["analyze", "--damper-table", str(path)]) == 0
    out = capsys.readouterr().out
    assert "orifice area inf" not in out and "orifice coefficient R 0" not in out
    assert "the whole damper" in out and "(damper table " in out
