"""linearize_batch and sweep: every row is the scalar linearize, inputs are checked first."""

import concurrent.futures
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_tf import (
    HydropneumaticSuspension,
    ISO8608Road,
    ParameterError,
    SuspensionTFError,
    linearize,
    linearize_batch,
    sweep,
)
from suspension_tf.linear.metrics import RMS_NAMES
from suspension_tf.linearization.batch import BATCH_COLUMNS, SUSPENSION_FIELDS, UNITS

DESIGN = st.fixed_dictionaries(
    {
        "sprung_mass": st.floats(200.0, 8000.0),
        "mass_ratio": st.floats(2.0, 15.0),
        "tire_frequency": st.floats(30.0, 120.0),
        "piston_area": st.floats(2e-3, 3e-2),
        "gas_volume": st.floats(2e-5, 1e-2),  # small volumes fail on rough roads
        "polytropic_index": st.floats(1.05, 1.67),
        "hydraulic_damping": st.floats(1e3, 1e6),
        "friction_fraction": st.floats(0.0, 0.05),
        "road_class": st.sampled_from("ABCDEFG"),
        "speed": st.floats(3.0, 35.0),
    }
)


def _columns(designs):
    m2 = np.array([d["sprung_mass"] for d in designs])
    m1 = m2 / np.array([d["mass_ratio"] for d in designs])
    return {
        "sprung_mass": m2,
        "unsprung_mass": m1,
        "tire_stiffness": m1 * np.array([d["tire_frequency"] for d in designs]) ** 2,
        "piston_area": np.array([d["piston_area"] for d in designs]),
        "gas_volume": np.array([d["gas_volume"] for d in designs]),
        "polytropic_index": np.array([d["polytropic_index"] for d in designs]),
        "hydraulic_damping": np.array([d["hydraulic_damping"] for d in designs]),
        "friction_force": np.array([d["friction_fraction"] for d in designs]) * m2 * 9.80665,
        "road_class": np.array([d["road_class"] for d in designs]),
        "speed": np.array([d["speed"] for d in designs]),
    }


# (the deflection's and velocity's std are the RMS columns, compared below)
COMPARED = ("equivalent_damping", "equivalent_stiffness", "mean_deflection", "damping_ratio",
            "frequency_ratio")  # fmt: skip


@settings(max_examples=25, deadline=None)
@given(
    st.lists(DESIGN, min_size=40, max_size=60),
    st.sampled_from(["taylor", "gaussian"]),
    st.sampled_from(["filtered", "white"]),
)
def test_rows_equal_scalar_linearize(designs, spring, model):
    """25 batches of 40-60 designs (1000-1500 in all), failing ones included."""
    cols = _columns(designs)
    res = linearize_batch(cols, spring=spring, model=model)
    assert len(res) == len(designs)
    for i in range(len(designs)):
        susp = HydropneumaticSuspension(**{k: float(cols[k][i]) for k in SUSPENSION_FIELDS
                                           if k in cols})  # fmt: skip
        road = ISO8608Road(str(cols["road_class"][i]), speed=float(cols["speed"][i]), model=model)
        try:
            ref = linearize(susp, road, spring=spring)
        except SuspensionTFError as exc:
            assert not res["converged"][i]
            assert res["error"][i] == f"{type(exc).__name__}: {exc}"
            assert math.isnan(res["equivalent_damping"][i])
            continue
        assert res["converged"][i] and res["error"][i] == ""
        # one engine: a row is the scalar call bit for bit, not merely to 1e-9
        assert res["iterations"][i] == ref.iterations
        for key in COMPARED:
            assert res[key][i] == getattr(ref, key), key
        for name in RMS_NAMES:
            assert res[name][i] == pytest.approx(ref.rms[name], rel=1e-14, abs=0)
        assert res["lift_off_probability"][i] == pytest.approx(ref.lift_off_probability,
                                                               rel=1e-9, abs=1e-300)  # fmt: skip


def test_columns_units_and_shape():
    res = linearize_batch({"hydraulic_damping": [[1e5], [2e5]], "speed": [10.0, 20.0, 30.0]})
    assert res.shape == (2, 3) and len(res) == 6
    for name in BATCH_COLUMNS:
        assert name in res.keys() and name in UNITS
    for name in (*SUSPENSION_FIELDS, "roughness", "speed"):
        assert name in res.keys()
    grid = res.grid("hydraulic_damping")
    assert np.all(grid[0] == 1e5) and np.all(grid[1] == 2e5)
    assert np.all(res.grid("speed")[:, 2] == 30.0)
    # defaults: the paper's vehicle, class C
    assert np.all(res["sprung_mass"] == 3250.0) and np.all(res["roughness"] == 256e-6)
    ref = linearize(HydropneumaticSuspension.paper(hydraulic_damping=2e5),
                    ISO8608Road("C", speed=30.0))  # fmt: skip
    assert res.grid("equivalent_damping")[1, 2] == pytest.approx(ref.equivalent_damping, 1e-12)


def test_pandas_in_and_out():
    pd = pytest.importorskip("pandas")
    df = pd.DataFrame({"gas_volume": [1.5e-3, 2e-3], "road_class": ["B", "D"]})
    res = linearize_batch(df)
    out = res.to_pandas()
    assert list(out["road_class"]) == ["B", "D"]
    assert out.shape[0] == 2 and "weighted_body_acceleration" in out.columns
    assert res.row(1)["road_class"] == "D"


def test_failures_do_not_stop_the_batch():
    res = linearize_batch({"road_class": ["C", "H", "C"], "gas_volume": [2e-3, 2e-3, 1e-7]})
    assert list(res["converged"]) == [True, False, False]
    assert res["error"][0] == ""
    assert res["error"][1].startswith("NoRealSolutionError: ")
    assert "gas volume V0 = 1e-07 m^3 is too small" in res["error"][2]
    assert np.isnan(res["body_acceleration"][1:]).all()
    assert res.failed.tolist() == [False, True, True]


def test_stroke_columns():
    res = linearize_batch({"road_class": ["C", "D"]}, stroke=[0.02, 0.03])
    ref = linearize(HydropneumaticSuspension.paper(), ISO8608Road("D"), stroke=0.03)
    assert res["bump_stop_rate"][1] == pytest.approx(ref.bump_stop_rate, rel=1e-9)
    assert res["stroke_exceedance_probability"][1] == pytest.approx(
        ref.stroke_exceedance_probability, rel=1e-9)  # fmt: skip
    inside = linearize_batch({}, stroke=1e-4)  # inside |m_z2| = 0.46 mm
    assert not inside["converged"][0] or np.isnan(inside["bump_stop_rate"][0])
    assert "stroke must exceed the magnitude of the mean deflection" in inside["error"][0]


def test_executor_and_chunks_give_the_same_rows():
    params = {"hydraulic_damping": np.geomspace(3e4, 1e6, 37), "friction_force": [[0.0], [400.0]]}
    ref = linearize_batch(params)
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        other = linearize_batch(params, executor=ex, chunk_size=10)
    for k in ("equivalent_damping", "equivalent_stiffness", "weighted_body_acceleration"):
        assert np.array_equal(ref[k], other[k])


def test_sweep_is_the_cartesian_product():
    grid = {"road_class": ["B", "C", "D"], "hydraulic_damping": [1e5, 2e5], "speed": [10.0, 25.0]}
    res = sweep(grid, chunk_size=5)
    assert res.shape == (3, 2, 2) and len(res) == 12
    assert list(res["road_class"][:4]) == ["B"] * 4
    assert list(res["speed"][:4]) == [10.0, 25.0, 10.0, 25.0]  # the last varies fastest
    ref = linearize(HydropneumaticSuspension.paper(hydraulic_damping=2e5),
                    ISO8608Road("D", speed=10.0))  # fmt: skip
    assert res.grid("equivalent_stiffness")[2, 1, 0] == pytest.approx(ref.equivalent_stiffness,
                                                                        rel=1e-12)  # fmt: skip


@pytest.mark.parametrize(
    "params, match",
    [
        ({"sprung_masss": 1.0}, r"unknown parameter name\(s\) 'sprung_masss'; the valid names"),
        ({"sprung_mass": [1.0, 2.0], "speed": [1.0, 2.0, 3.0]},
         r"do not broadcast together: sprung_mass \(2,\), speed \(3,\)"),
        ({"gas_volume": [1e-3, np.nan, -1.0]}, r"gas_volume must be finite and > 0 m\^3; 2 "
         r"value\(s\) are not, first at index 1: nan; offending indices \[1, 2\]"),
        ({"sprung_mass": True}, "sprung_mass must be numeric"),
        ({"speed": "20"}, "speed must be numeric"),
        ({"polytropic_index": [1.4, 1.0]}, r"polytropic_index must be finite and > 1"),
        ({"road_class": ["C", "Z"]}, r"road_class must be one of A, B, .*'Z' at index \(1,\)"),
        ({"road_class": "C", "roughness": 1e-4}, "not both"),
    ],
)  # fmt: skip
def test_bad_input_is_rejected_before_any_work(params, match):
    with pytest.raises(ParameterError, match=match):
        linearize_batch(params)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(spring="cubic"), "spring"),
        (dict(model="pink"), "model"),
        (dict(convention="two"), "convention"),
        (dict(cutoff=-1.0), "cutoff"),
        (dict(chunk_size=0), "chunk_size"),
        (dict(stroke=-0.01), "stroke"),
    ],
)
def test_bad_options(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        linearize_batch({}, **kwargs)


def test_sweep_bad_input():
    with pytest.raises(ParameterError, match=r"grid\['speed'\] must be a non-empty list"):
        sweep({"speed": []})
    with pytest.raises(ParameterError, match="speed must be finite and > 0"):
        sweep({"speed": [10.0, -1.0]})
    with pytest.raises(ParameterError, match="unknown sweep option"):
        sweep({"speed": [10.0]}, colour="red")


def test_undamped_designs_are_marked_rows_not_an_abort():
    """A grid that reaches R = 0 with Ff = 0 marks those rows; the others are solved."""
    res = sweep({"hydraulic_damping": [0.0, 1.7e5], "friction_force": [0.0, 300.0]})
    assert res["converged"].tolist() == [False, False, True, True]
    assert res["error"][0].startswith("ParameterError: hydraulic_damping and friction_force")
    assert res["error"][1].startswith("NoRealSolutionError")  # friction alone: its own failure
    assert math.isnan(res["equivalent_damping"][0]) and res["hydraulic_damping"][0] == 0.0
    alone = linearize_batch({"hydraulic_damping": [1.7e5], "friction_force": [300.0]})
    assert res["equivalent_damping"][3] == alone["equivalent_damping"][0]  # unaffected


def test_tables_carry_their_settings_and_units_without_pandas(tmp_path):
    import csv

    from suspension_tf import DamperTable

    table = DamperTable(velocity=[-1.0, 0.0, 1.0], force=[-2e3, 0.0, 1e3])
    res = linearize_batch({"hydraulic_damping": [0.0, 1e5]}, damper_table=table,
                          closure="gaussian", spring="gaussian")  # fmt: skip
    path = tmp_path / "t.csv"
    text = res.to_csv(path)
    assert path.read_text() == text
    lines = text.splitlines()
    settings = [line for line in lines if line.startswith("# setting ")]
    assert "# setting spring: gaussian" in settings and "# setting closure: gaussian" in settings
    assert any(line.startswith("# setting damper_table: [[-1.0, -2000.0]") for line in settings)
    units = next(line for line in lines if line.startswith("# units: "))
    assert "equivalent_stiffness [N/m]" in units and "damping_ratio [1]" in units
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    assert float(rows[1]["equivalent_damping"]) == res["equivalent_damping"][1]
    whole = res.to_json()
    assert whole["settings"]["damper_table"][0] == [-1.0, -2000.0]
    assert whole["units"]["mean_deflection"] == "m" and len(whole["rows"]) == 2
    # no column twice under two names
    assert "deflection_std" not in res.keys() and "velocity_std" not in res.keys()


def test_progress_moves_within_a_chunk_and_logs_lines_off_a_terminal(monkeypatch):
    """One chunk of many designs still moves the bar several times (pieces of about half a
    second), with rows equal to the run without progress; off a terminal it writes lines."""
    import io

    from suspension_tf import progress

    updates = []

    class Recorder:
        def update(self, n=1):
            updates.append(n)

        def close(self):
            pass

    grid = {
        "hydraulic_damping": np.linspace(1e5, 3e5, 40),
        "gas_volume": np.linspace(1.5e-3, 3e-3, 50),
    }
    quiet = sweep(grid, progress=False, chunk_size=10_000)
    import suspension_tf.linearization.batch as batch_module

    def bar(**kw):  # the sweep's own bar records; the inner batches run silent
        return progress._Silent() if kw.get("enabled") is False else Recorder()

    monkeypatch.setattr(batch_module, "progress_bar", bar)
    shown = sweep(grid, progress=True, chunk_size=10_000)
    assert len(updates) > 1 and sum(updates) == 2000  # one chunk, several moves
    np.testing.assert_array_equal(shown["equivalent_damping"], quiet["equivalent_damping"])
    stream = io.StringIO()
    line = progress.LineProgress(100, unit="design", desc="sweep", every=0.0, stream=stream)
    line.update(40)
    assert stream.getvalue().startswith("sweep: 40/100 designs (40 %)")


def test_jupyter_shows_the_batch_size_its_failures_and_its_ranges():
    """A notebook cell shows how many designs, failed and warned, and each RMS response's
    range over the solved designs, in SI units; not thousands of array entries."""
    from IPython.lib.pretty import pretty

    res = linearize_batch({"speed": [10.0, 20.0, 30.0], "road_class": [["C"], ["H"]]})
    text = pretty(res)
    failed = int(np.count_nonzero(res.failed))
    assert failed >= 1 and not res.failed.all()
    assert text.startswith("BatchResult (6 designs, shape (2, 3), ")
    assert f"{failed} without a linearization" in text
    ok = ~res.failed
    for name in RMS_NAMES:
        line = next(row for row in text.splitlines() if row.split()[:1] == [name])
        low, high = np.min(res[name][ok]), np.max(res[name][ok])
        assert f"{low:.4g} … {high:.4g}" in line
    big = linearize_batch({"speed": np.linspace(10.0, 30.0, 2000)})
    assert len(pretty(big)) < 1200
