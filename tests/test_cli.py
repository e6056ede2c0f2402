import json
import math
import shutil
import subprocess
import sys

import pytest

from suspension_tf import HydropneumaticSuspension, ISO8608Road, linearize
from suspension_tf.cli import main
from suspension_tf.linear.metrics import RMS_NAMES
from suspension_tf.linear.quarter_car import RESPONSES


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_analyze_defaults_report(capsys):
    code, raw, err = run(capsys, "analyze")
    assert code == 0 and err == ""  # the default case warns of nothing
    out = " ".join(raw.split())  # the report wraps its long lines
    ref = linearize(HydropneumaticSuspension.paper(), ISO8608Road("C"))
    # the inputs used, the static quantities, the modes of the equivalent system
    for needle in ("sprung mass m2 3250 kg", "unsprung mass m1 650 kg", "piston area A 0.0123",
                   "class C", "v = 20 m/s", "filtered model", "ISO 8608 one-sided PSD",
                   "two-term Taylor", "2.591 MPa", "5 MPa", "Taylor limit", "gas-volume limit",
                   "uncoupled frequencies", "validity: no warning"):  # fmt: skip
        assert needle in out, needle
    (fb, zb), (fw, _) = ref.car.modes()
    assert f"body {fb:.4g} Hz, damping ratio {zb:.3g}" in out
    assert f"wheel hop {fw:.4g} Hz" in out and 5.7 < fw < 5.9  # coupled, not sqrt(kt/m1)
    # displacements in mm, definitions once, the comfort reaction
    assert f"{ref.mean_deflection * 1e3:.5g} mm" in out
    assert f"{ref.rms['suspension_deflection'] * 1e3:.5g} mm" in out
    assert "rides extended" in out
    for word in ("mu = m2/m1", "gamma = omega_0/omega_t", "xi_e = lambda/(2 m2 omega_0)",
                 "relative dynamic load = dynamic tire force / static load"):  # fmt: skip
        assert word in out
    assert "ISO 2631-1 Annex C: fairly uncomfortable" in out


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
    # the inputs echoed, and a unit for every key
    assert data["inputs"]["friction_force"] == 400.0 and data["inputs"]["road_class"] == "D"
    assert data["inputs"]["spring"] == "gaussian" and data["inputs"]["model"] == "white"
    _every_key_has_a_unit(data, data["units"])
    assert data["units"]["equivalent_damping"] == "N*s/m"
    assert data["units"]["rms"]["suspension_deflection"] == "m"
    assert data["units"]["inputs"]["sprung_mass"] == "kg"
    assert data["warnings"] == []
    for name in RMS_NAMES:
        assert data["rms"][name] == pytest.approx(ref.rms[name], rel=1e-12)


def _every_key_has_a_unit(obj, units):
    for key, value in obj.items():
        if key == "units":
            continue
        assert key in units, key
        if isinstance(value, dict):
            _every_key_has_a_unit(value, units[key])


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
    assert "Monte Carlo" in out and "linearized" in out and "std. err." in out
    assert "sprung mass m2 3250 kg" in out and "mean deflection m_z2 (mm)" in out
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


def test_help_shows_every_default_and_version(capsys):
    import re

    for command in ("analyze", "simulate", "sweep", "match", "road"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        out = capsys.readouterr().out.split("options:", 1)[1]  # after the usage lines
        # one block per flag: its line and the indented lines below it
        blocks = re.split(r"^\s{2}(?=--[a-z])", out, flags=re.M)[1:]
        assert len(blocks) > (5 if command == "road" else 10)
        for block in blocks:
            flag = block.split()[0].rstrip(",")
            if flag in ("--help", "--json", "--plots", "--output", "--damping-ratio",
                        "--frequency-ratio"):  # fmt: skip
                continue
            assert "default" in block, (command, flag, block)
    with pytest.raises(SystemExit):
        main(["--version"])
    assert capsys.readouterr().out.strip() == "suspension-tf 0.2.0"


def test_python_dash_m_runs_the_cli():
    out = subprocess.run([sys.executable, "-m", "suspension_tf", "analyze", "--json"],
                         capture_output=True, text=True)  # fmt: skip
    assert out.returncode == 0 and "equivalent_stiffness" in json.loads(out.stdout)


@pytest.mark.parametrize(
    "args, code",
    [
        (["--friction", "40000"], "friction-holds-load"),
        (["--road-roughness", "1e-2"], "tire-lift-off"),
        (["--tire-stiffness", "1e12"], "body-acceleration"),
        (["--sprung-mass", "1e-3"], "damping-ratio"),
        (["--bump-stop-clearance", "0.01", "--bump-stop-stiffness", "2e6"], "bump-stop-contact"),
        (["--compression-damping", "1e5", "--rebound-damping", "3e5"], "damping-asymmetry"),
        (["--stroke", "0.001"], "stroke-exceeded"),
        (["--tire-stiffness", "1e3"], "implausible-tire-deflection"),
        (["--piston-area", "1e-9"], "implausible-gas-pressure"),
        (["--speed", "1e6"], "implausible-speed"),
    ],
)
def test_out_of_range_cases_warn_on_stderr_with_exit_0(capsys, args, code):
    rc, out, err = run(capsys, "analyze", "--json", *args)
    assert rc == 0
    lines = err.strip().splitlines()
    assert lines and all(line.startswith("suspension-tf: warning: ") for line in lines)
    assert any(f"warning: {code}: " in line for line in lines)
    assert code in [w["code"] for w in json.loads(out)["warnings"]]


def test_exact_messages(capsys, tmp_path):
    rc, _, err = run(capsys, "analyze", "--gas-volume", "1e-7")
    assert rc == 2 and "gas volume V0 = 1e-07 m^3 is too small" in err
    rc, _, err = run(capsys, "analyze", "--spring", "gaussian", "--gas-volume", "1e-6")
    assert rc == 2 and "gas volume V0 = 1e-06 m^3 is too small for this load and road" in err
    assert "mean about" in err  # the Taylor estimate of the mean, not a diverged iterate
    target = tmp_path / "README.md"
    target.write_text("x")
    rc, _, err = run(capsys, "analyze", "--plots", str(target))
    assert rc == 2 and "exists and is not a directory" in err and "Errno" not in err
    rc, _, err = run(capsys, "simulate", "--transient", "1e9")
    assert rc == 2 and "trajectory-steps, above max_steps" in err and err.count("\n") == 1


def test_analyze_stroke(capsys):
    rc, out, _ = run(capsys, "analyze", "--json", "--stroke", "0.03", "--road-class", "D")
    data = json.loads(out)
    ref = linearize(HydropneumaticSuspension.paper(), ISO8608Road("D"), stroke=0.03)
    assert data["bump_stop_rate"] == pytest.approx(ref.bump_stop_rate, rel=1e-12)
    assert data["units"]["bump_stop_rate"] == "1/km" and data["inputs"]["stroke"] == 0.03
    rc, out, _ = run(capsys, "analyze", "--stroke", "0.03")
    assert "bump-stop contacts" in out
    rc, _, err = run(capsys, "analyze", "--stroke", "1e-5")
    assert rc == 2 and "stroke must exceed the magnitude of the mean deflection" in err


def test_sweep_takes_the_tire_contact_and_records_it(capsys):
    """--tire-contact unilateral reaches every row (the wheel leaves the road on class E at
    20 m/s, the Gaussian's share equal to linearize's) and the CSV's settings say so."""
    import csv as csv_module

    import suspension_tf as st

    rc, out, _ = run(capsys, "sweep", "--road-class", "C,E", "--speed", "20",
                     "--tire-contact", "unilateral")  # fmt: skip
    assert rc == 0
    lines = out.splitlines()
    assert "# setting tire_contact: unilateral" in lines
    rows = list(csv_module.DictReader(line for line in lines if not line.startswith("#")))
    s = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    one = st.linearize(s, st.ISO8608Road("E", speed=20.0))
    assert float(rows[1]["lift_off_fraction"]) == pytest.approx(one.lift_off_fraction, rel=1e-9)
    assert float(rows[1]["lift_off_fraction"]) > 0.05 > float(rows[0]["lift_off_fraction"])
    rc, out, _ = run(capsys, "sweep", "--road-class", "E", "--speed", "20")
    assert "# setting tire_contact: bilateral" in out.splitlines()


def test_sweep_csv_values_lists_and_ranges(capsys, tmp_path):
    import csv as csv_module

    from suspension_tf import sweep

    rc, out, err = run(capsys, "sweep", "--hydraulic-damping", "1e5,2e5", "--speed", "10:30:3",
                       "--road-class", "B,D", "--friction", "100")  # fmt: skip
    assert rc == 0
    assert all(line.startswith("suspension-tf: warning: ") for line in err.splitlines())
    lines = out.splitlines()
    header = [line for line in lines if line.startswith("#")]  # settings and units
    assert "# setting spring: taylor" in header and any("equivalent_damping [N*s/m]" in h
                                                         for h in header)  # fmt: skip
    rows = list(csv_module.DictReader(line for line in lines if not line.startswith("#")))
    assert len(rows) == 12
    ref = sweep({"hydraulic_damping": [1e5, 2e5], "friction_force": [100.0],
                 "road_class": ["B", "D"], "speed": [10.0, 20.0, 30.0]})  # fmt: skip
    for i, row in enumerate(rows):
        assert float(row["friction_force"]) == 100.0
        assert row["road_class"] == ref["road_class"][i]
        assert float(row["equivalent_damping"]) == ref["equivalent_damping"][i]
        assert row["converged"] == "true" and row["error"] == ""
    path = tmp_path / "out.json"
    rc, out, _ = run(capsys, "sweep", "--json", "--gas-volume", "1e-3,2e-3", "--road-class",
                     "C,H", "--output", str(path))  # fmt: skip
    assert rc == 0 and out == ""
    whole = json.loads(path.read_text())
    assert whole["settings"]["road_model"] == "filtered" and whole["units"]["gas_volume"] == "m^3"
    data = whole["rows"]
    assert len(data) == 4 and {r["road_class"] for r in data} == {"C", "H"}
    assert "deflection_std" not in data[0] and "suspension_deflection" in data[0]
    failed = [r for r in data if not r["converged"]]
    assert failed and all(r["equivalent_damping"] is None and r["error"] for r in failed)


@pytest.mark.parametrize(
    "args, needle",
    [
        (["sweep", "--speed", "10:20"], "start:stop:num"),
        (["sweep", "--speed", "10,x"], "invalid float"),
        (["sweep", "--speed", "10,-1"], "speed must be finite and > 0"),
        (["sweep", "--road-class", "C,Q"], "--road-class must be a comma list"),
        (["sweep", "--oil-density", "900"], "--oil-density needs --orifice-area"),
        (["match", "--damping-ratio", "0.3"], "required"),
        (["match", "--damping-ratio", "0.3", "--frequency-ratio", "5"], "Taylor gas spring"),
    ],
)
def test_sweep_and_match_bad_input(capsys, args, needle):
    rc, out, err = run(capsys, *args)
    assert rc == 2 and out == "" and err.count("\n") == 1 and needle in err


def test_match_prints_hardware_and_hits_the_target(capsys):
    rc, out, _ = run(capsys, "match", "--damping-ratio", "0.3", "--frequency-ratio", "0.25",
                     "--json")  # fmt: skip
    assert rc == 0
    data = json.loads(out)
    assert data["damping_ratio"] == pytest.approx(0.3, rel=1e-8)
    assert data["frequency_ratio"] == pytest.approx(0.25, rel=1e-8)
    m = data["matched"]
    assert m["orifice_area"] > 0 and m["gas_volume"] > 0 and data["units"]["matched"]
    rc, out, _ = run(capsys, "match", "--damping-ratio", "0.3", "--frequency-ratio", "0.25")
    assert "orifice area Ac" in out and "gas volume V0" in out and "mm^2" in out
