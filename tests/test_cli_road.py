"""suspension-tf road, and analyze/simulate --road-profile."""

import json

import pytest

from suspension_tf.cli import main
from suspension_tf.road import synthetic_profile


@pytest.fixture(scope="module")
def profile_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("road") / "class_c.csv"
    synthetic_profile(256e-6, 2000.0, spacing=0.25, seed=42).write(path)
    return path


def test_road_json_has_the_contract_keys(profile_file, capsys):
    assert main(["road", str(profile_file), "--segment-length", "500", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("iri", "segments", "roughness", "waviness", "road_class", "band", "units"):
        assert key in out, key
    assert out["road_class"] == "C"
    assert [s["start"] for s in out["segments"]] == [0.0, 500.0, 1000.0, 1500.0]
    assert set(out["segments"][0]) == {"start", "end", "iri"}
    assert out["units"]["iri"] == "m/km" and out["units"]["band"] == "cycles/m"
    assert 1.5 < out["waviness"] < 2.5 and len(out["band"]) == 2


def test_road_text_and_plots(profile_file, tmp_path, capsys):
    folder = tmp_path / "plots"
    assert main(["road", str(profile_file), "--plots", str(folder), "--two-slope"]) == 0
    text = capsys.readouterr().out
    assert "class C" in text and "m/km" in text and "two slopes" in text
    assert {p.name for p in folder.iterdir()} == {"profile.png", "psd.png", "iri.png"}


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["road", "missing.csv"], "cannot read the profile file"),
        (["road", "{f}", "--units", "yd"], "units must be among"),
        (["road", "{f}", "--columns", "0,x"], "--columns must be two integers"),
        (["road", "{f}", "--segment-length", "-5"], "segment_length"),
        (["analyze", "--road-profile", "{f}", "--road-model", "white"], "--road-model"),
        (["analyze", "--road-profile", "{f}", "--road-class", "C"], "not allowed with"),
        (["simulate", "--road-profile", "{f}", "--duration", "200", "--runs", "8"], "need"),
    ],
)
def test_road_errors_are_one_line_exit_2(profile_file, tmp_path, capsys, argv, needle, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = [a.replace("{f}", str(profile_file)) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1, err


def test_analyze_and_simulate_on_a_profile(profile_file, capsys):
    assert main(["analyze", "--road-profile", str(profile_file), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["inputs"]["model"] == "measured" and out["inputs"]["road_class"] == "C"
    assert main(["simulate", "--road-profile", str(profile_file), "--runs", "4",
                 "--duration", "15", "--json"]) == 0  # fmt: skip
    sim = json.loads(capsys.readouterr().out)
    assert sim["rms"]["body_acceleration"] > 0
    assert (
        main(
            [
                "simulate",
                "--road-profile",
                str(profile_file),
                "--runs",
                "8",
                "--duration",
                "20",
                "--loop-profile",
            ]
        )
        == 0
    )  # 3.3 km on a 2 km profile
    capsys.readouterr()


def test_profile_units_are_applied(profile_file, tmp_path, capsys):
    mm = tmp_path / "mm.csv"
    lines = profile_file.read_text().splitlines()
    mm.write_text("\n".join([lines[0]] + [f"{a},{1e3 * float(b)}" for a, b in
                                          (ln.split(",") for ln in lines[1:])]) + "\n")  # fmt: skip
    assert main(["analyze", "--road-profile", str(profile_file), "--json"]) == 0
    in_m = json.loads(capsys.readouterr().out)["rms"]["body_acceleration"]
    assert main(["analyze", "--road-profile", str(mm), "--profile-units", "m,mm", "--json"]) == 0
    in_mm = json.loads(capsys.readouterr().out)["rms"]["body_acceleration"]
    assert in_mm == pytest.approx(in_m, rel=1e-9)
