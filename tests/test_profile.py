"""Road profiles: construction, validation and the file reader."""

import numpy as np
import pytest

from suspension_tf import ParameterError, RoadProfile


def write(tmp_path, text, name="p.txt"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "text",
    [
        "0 1.0\n0.25 2.0\n0.5 3.0\n",
        "0,1.0\n0.25,2.0\n0.5,3.0\n",
        "0;1.0\n0.25;2.0\n0.5;3.0\n",
        "0\t1.0\n0.25\t2.0\n0.5\t3.0\n",
        "distance elevation\n0 1.0\n0.25 2.0\n0.5 3.0\n",
        "# a comment\n\ndistance_m,elevation_m\n0,1.0\n\n0.25,2.0\n0.5,3.0\n",
    ],
)
def test_reader_detects_the_delimiter_and_skips_one_header(tmp_path, text):
    p = RoadProfile.read(write(tmp_path, text), units=("m", "mm"))
    assert p.distance.tolist() == [0.0, 0.25, 0.5]
    np.testing.assert_allclose(p.elevation, [1e-3, 2e-3, 3e-3])


def test_reader_skiprows_columns_and_units(tmp_path):
    text = "profiler XYZ\nrun 3\nt,x,left,right\n0,0,5,6\n1,1,7,8\n2,2,9,10\n"
    p = RoadProfile.read(write(tmp_path, text), skiprows=2, columns=(1, 3), units="ft")
    np.testing.assert_allclose(p.distance, [0.0, 0.3048, 0.6096])
    np.testing.assert_allclose(p.elevation, [6 * 0.3048, 8 * 0.3048, 10 * 0.3048])
    assert p.name == "p.txt"


@pytest.mark.parametrize(
    "text, needle",
    [
        ("0 1\n0.25 x\n0.5 3\n", "line 2: expected numbers"),
        ("d e\n0 1\nfoo bar\n0.5 3\n", "line 3: expected numbers"),
        ("0 1\n0.25\n", "line 2"),
        ("0 1\n0 2\n", "duplicate distance at sample 1"),
        ("0 1\n1 2\n0.5 3\n", "decreasing distance at sample 2"),
        ("0 1\n0.25 nan\n", "elevation must be finite"),
        ("0 1\n", "at least 2 samples"),
        ("# only a comment\n", "no data lines"),
    ],
)
def test_reader_errors_name_the_line_or_sample(tmp_path, text, needle):
    with pytest.raises(ParameterError, match=needle):
        RoadProfile.read(write(tmp_path, text))


def test_reader_argument_errors(tmp_path):
    path = write(tmp_path, "0 1\n1 2\n")
    with pytest.raises(ParameterError, match="units must be among"):
        RoadProfile.read(path, units="yards")
    with pytest.raises(ParameterError, match="columns must be two"):
        RoadProfile.read(path, columns=(0,))
    with pytest.raises(ParameterError, match="skiprows"):
        RoadProfile.read(path, skiprows=-1)
    with pytest.raises(ParameterError, match="cannot read the profile file"):
        RoadProfile.read(tmp_path / "missing.csv")


def test_write_then_read_is_the_same_profile(tmp_path):
    x = np.sort(np.random.default_rng(2).uniform(0, 50, 200))
    p = RoadProfile(x, np.sin(x), name="r")
    p.write(tmp_path / "out.csv")
    q = RoadProfile.read(tmp_path / "out.csv")
    np.testing.assert_array_equal(q.distance, p.distance)
    np.testing.assert_array_equal(q.elevation, p.elevation)


def test_regularity_and_resampling():
    x = np.array([0.0, 0.1, 0.3, 0.4, 0.6])
    p = RoadProfile(x, 2 * x)
    assert not p.is_regular and p.spacing == pytest.approx(0.15)
    r = p.regular(0.05)
    assert r.is_regular and r.distance[-1] == pytest.approx(0.6)
    np.testing.assert_allclose(r.elevation, 2 * r.distance)  # linear between samples
    assert RoadProfile(np.arange(5.0), np.zeros(5)).regular() is not None
    assert np.isnan(p.at(1.0)) and p.at(0.2) == pytest.approx(0.4)


def test_constructor_validation():
    with pytest.raises(ParameterError, match="same length"):
        RoadProfile([0, 1, 2], [0, 1])
    with pytest.raises(ParameterError, match="one-dimensional"):
        RoadProfile([[0, 1]], [[0, 1]])
    with pytest.raises(ParameterError, match="array of numbers"):
        RoadProfile(["a", "b"], [0, 1])
