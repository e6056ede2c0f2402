import json
import math
import shutil
import subprocess
import sys

import pytest

from suspension_tf import HydropneumaticSuspension, ISO8608Road, linearize
from suspension_tf.cli import main
from suspension_tf.metrics import RMS_NAMES
from suspension_tf.quarter_car import RESPONSES


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_analyze_defaults_report(capsys):
    code, out, err = run(capsys, "analyze")
    assert code == 0 and err == ""
    assert "equivalent linear suspension" in out and "N*s/m" in out
    for name in RESPONSES:
        assert name in out
    assert "5 MPa" in out  # the pressure discrepancy is reported


def test_analyze_json_matches_library(capsys):
    code, out, _ = run(
        capsys,
        "analyze",
        "--json",
        "--spring",
        "gaussian",
        "--friction",
        "400",
        "--road-class",
        "D",
        "--speed",
        "15",
        "--road-model",
        "white",
    )
    assert code == 0
    data = json.loads(out)
    ref = linearize(
        HydropneumaticSuspension.paper(friction_force=400.0),
        ISO8608Road("D", speed=15.0, model="white"),
        spring="gaussian",
    )
    for key in (
        "equivalent_damping",
        "equivalent_stiffness",
        "mean_deflection",
        "damping_ratio",
        "frequency_ratio",
        "mass_ratio",
    ):
        assert data[key] == pytest.approx(getattr(ref, key), rel=1e-12)
    assert data["iterations"] == ref.iterations and data["converged"] is True
    assert set(data["rms"]) == set(RMS_NAMES)
    for name in RMS_NAMES:
        assert data["rms"][name] == pytest.approx(ref.rms[name], rel=1e-12)


def test_every_parameter_flag(capsys):
    code, out, _ = run(
        capsys,
        "analyze",
        "--json",
        "--sprung-mass",
        "3000",
        "--unsprung-mass",
        "600",
        "--tire-stiffness",
        "8e5",
        "--piston-area",
        "0.012",
        "--gas-volume",
        "0.0025",
        "--polytropic-index",
        "1.3",
        "--hydraulic-damping",
        "1.5e5",
        "--friction",
        "100",
        "--road-roughness",
        "1e-4",
        "--speed",
        "25",
        "--road-model",
        "filtered",
        "--cutoff",
        "0.02",
        "--spring",
        "taylor",
        "--convention",
        "paper",
    )
    assert code == 0
    susp = HydropneumaticSuspension(
        sprung_mass=3000.0,
        unsprung_mass=600.0,
        tire_stiffness=8e5,
        piston_area=0.012,
        gas_volume=0.0025,
        polytropic_index=1.3,
        hydraulic_damping=1.5e5,
        friction_force=100.0,
    )
    road = ISO8608Road(roughness=1e-4, speed=25.0, cutoff=0.02, convention="paper")
    ref = linearize(susp, road)
    assert json.loads(out)["equivalent_stiffness"] == pytest.approx(ref.equivalent_stiffness)


def test_orifice_area_flag(capsys):
    code, out, _ = run(capsys, "analyze", "--json", "--orifice-area", "3e-4")
    assert code == 0
    assert json.loads(out)["equivalent_damping"] > 0


@pytest.mark.parametrize(
    "args, needle",
    [
        (["analyze", "--sprung-mass", "-1"], "sprung_mass"),
        (["analyze", "--tire-stiffness", "nan"], "tire_stiffness"),
        (["analyze", "--speed", "inf"], "speed"),
        (["analyze", "--polytropic-index", "1.0"], "polytropic_index"),
        (["analyze", "--road-class", "Z"], "--road-class"),
        (["analyze", "--road-class", "C", "--road-roughness", "1e-4"], "not allowed"),
        (["analyze", "--road-class", "H", "--road-model", "white"], "imaginary"),
        (["analyze", "--road-class", "F", "--spring", "gaussian"], "gas-volume limit"),
        (["analyze", "--speed", "fast"], "invalid float"),
        (["analyze", "--hydraulic-damping", "0"], "both 0"),
        (["frobnicate"], "invalid choice"),
        ([], "required"),
    ],
)
def test_bad_input_exit_2_one_line(capsys, args, needle):
    code, out, err = run(capsys, *args)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and needle in err
    assert "Traceback" not in err


def test_plots_written(tmp_path, capsys):
    code, _, _ = run(capsys, "analyze", "--plots", str(tmp_path / "figs"))
    assert code == 0
    for name in ("bode.png", "psd.png"):
        assert (tmp_path / "figs" / name).stat().st_size > 10_000


@pytest.mark.skipif(shutil.which("suspension-tf") is None, reason="entry point not installed")
def test_installed_entry_point():
    ok = subprocess.run(["suspension-tf", "analyze", "--json"], capture_output=True, text=True)
    assert ok.returncode == 0 and math.isfinite(json.loads(ok.stdout)["equivalent_stiffness"])
    bad = subprocess.run(
        ["suspension-tf", "analyze", "--gas-volume", "-1"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and bad.stdout == "" and bad.stderr.count("\n") == 1


def test_module_help_lists_units():
    out = subprocess.run(
        [sys.executable, "-m", "suspension_tf.cli", "analyze", "--help"],
        capture_output=True,
        text=True,
    ).stdout
    for unit in ("kg", "N/m", "m^2", "m^3", "m/s", "cycles/m", "N*s^2/m^2"):
        assert unit in out


def test_simulate_json_keys_and_reproducible(capsys):
    args = ("simulate", "--json", "--runs", "3", "--duration", "2", "--transient", "0.5",
            "--seed", "11", "--friction", "200")  # fmt: skip
    code, out, err = run(capsys, *args)
    assert code == 0 and err == ""
    data = json.loads(out)
    assert set(data["rms"]) == set(RESPONSES) == set(data["rms_stderr"])
    for key in ("mean_deflection", "mean_deflection_stderr", "prediction", "runs", "seed"):
        assert key in data
    assert data["runs"] == 3 and data["seed"] == 11
    again = json.loads(run(capsys, *args)[1])
    assert again["rms"] == data["rms"]  # same seed, same numbers


def test_simulate_report_and_plots(tmp_path, capsys):
    code, out, _ = run(capsys, "simulate", "--runs", "2", "--duration", "2", "--transient",
                       "0.5", "--plots", str(tmp_path))  # fmt: skip
    assert code == 0
    assert "Monte Carlo RMS" in out and "linearized" in out
    for name in ("monte_carlo.png", "time_history.png"):
        assert (tmp_path / name).stat().st_size > 10_000


@pytest.mark.parametrize(
    "args, needle",
    [
        (["simulate", "--runs", "0"], "runs"),
        (["simulate", "--runs", "1"], "runs"),
        (["simulate", "--duration", "-1"], "duration"),
        (["simulate", "--duration", "0"], "duration"),
        (["simulate", "--seed", "abc"], "--seed"),
        (["simulate", "--seed", "-4"], "seed"),
        (["simulate", "--dt", "0.05"], "tire mode"),
        (["simulate", "--transient", "-2"], "transient"),
        (["simulate", "--spring", "gaussian"], "--spring"),
    ],
)
def test_simulate_bad_input_exit_2(capsys, args, needle):
    code, out, err = run(capsys, *args)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and needle in err
