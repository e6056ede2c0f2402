"""The command line as a new user meets it: no flag silently ignored, errors that say the truth."""

import json

import pytest

from suspension_tf import cli
from suspension_tf.cli import main


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_bare_command_prints_usage(capsys):
    code, out, err = run(capsys)
    assert code == 2 and "usage: suspension-tf" in out and "analyze" in out and err == ""


@pytest.mark.parametrize("command", ["analyze", "simulate", "sweep", "match", "road"])
def test_every_help_fits_a_100_column_terminal(capsys, command):
    """argparse wraps help texts but not group titles nor a mutually exclusive group in the
    usage line: those are kept short."""
    with pytest.raises(SystemExit):
        main([command, "--help"])
    out = capsys.readouterr().out
    assert max(len(line) for line in out.splitlines()) <= 100, max(out.splitlines(), key=len)


def test_top_level_description_wraps(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    assert max(len(line) for line in out.splitlines()) <= 100


@pytest.mark.parametrize(
    "args, needle",
    [
        (["analyze", "--road-roughness", "-1e-6"], "roughness must be finite and > 0"),
        (["analyze", "--gas-volume", "-2.5E-3"], "gas_volume"),
        (["analyze", "--speed", "10", "--speed", "20"], "--speed is given twice"),
        (["sweep", "--speed", "10,20", "--speed=30"], "--speed is given twice"),
        (["analyze", "--road-model", "white", "--cutoff", "0.02"], "--cutoff"),
        (
            [
                "match",
                "--damping-ratio",
                "0.3",
                "--frequency-ratio",
                "0.25",
                "--hydraulic-damping",
                "2e5",
            ],
            "--hydraulic-damping is what match computes",
        ),
        (
            [
                "match",
                "--damping-ratio",
                "0.3",
                "--frequency-ratio",
                "0.25",
                "--gas-volume",
                "0.003",
            ],
            "--gas-volume is what match computes",
        ),
    ],
)
def test_flags_are_never_silently_ignored(capsys, args, needle):
    code, out, err = run(capsys, *args)
    assert code == 2 and out == "" and needle in err and err.count("\n") == 1, err


def test_road_class_letters_either_case_everywhere(capsys):
    code, out, _ = run(capsys, "analyze", "--road-class", "c", "--json")
    assert code == 0 and json.loads(out)["inputs"]["road_class"] == "C"
    code, out, _ = run(capsys, "sweep", "--road-class", "c,D", "--json")
    assert code == 0


def test_match_takes_a_closure(capsys):
    code, out, _ = run(capsys, "match", "--damping-ratio", "0.3", "--frequency-ratio", "0.25",
                       "--closure", "non-gaussian", "--json")  # fmt: skip
    assert code == 0
    res = json.loads(out)
    assert res["damping_ratio"] == pytest.approx(0.3, rel=1e-8)
    assert res["frequency_ratio"] == pytest.approx(0.25, rel=1e-8)


def test_messages_use_flags_not_python_syntax():
    assert cli._cli_words("the Taylor spring is stiff; prefer spring='gaussian'") == (
        "the Taylor spring is stiff; prefer --spring gaussian")  # fmt: skip
    assert "--closure gaussian" in cli._cli_words("use closure='gaussian' for this strut")
    assert "--loop-profile" in cli._cli_words("a longer profile, or loop=True to repeat it")


def test_user_errors_exit_2_defects_exit_1(capsys, monkeypatch):
    code, _, err = run(capsys, "analyze", "--gas-volume", "0")  # a user error: exit 2
    assert code == 2 and "gas_volume" in err

    def broken(args):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(cli, "_analyze", broken)
    code, _, err = run(capsys, "analyze")
    assert code == 1 and "internal error" in err and "ZeroDivisionError" in err
    assert err.count("\n") == 1 and "Traceback" not in err
    code, _, err = run(capsys, "analyze", "--debug")
    assert code == 1 and "Traceback" in err


def test_closure_order_reaches_every_command_that_takes_a_closure(capsys):
    """--closure-order is the series' order of --closure non-gaussian in analyze, match,
    simulate and sweep (each run compared with the library at that order), and refused
    where it would be ignored."""
    import warnings

    import suspension_tf as st

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        want = st.linearize(st.HydropneumaticSuspension.paper(), closure="non-gaussian",
                            closure_order=4)  # fmt: skip
    assert want.closure_order == 4
    code, out, _ = run(capsys, "analyze", "--closure", "non-gaussian", "--closure-order", "4",
                       "--json")  # fmt: skip
    res = json.loads(out)
    assert code == 0 and res["closure_order"] == 4 and res["inputs"]["closure_order"] == 4
    assert res["units"]["closure_order"] == "1"
    assert res["rms"]["body_acceleration"] == pytest.approx(want.rms["body_acceleration"], 1e-12)
    code, out, _ = run(capsys, "analyze", "--closure", "non-gaussian")
    assert code == 0 and "the series of order 8:" in out
    code, out, _ = run(capsys, "sweep", "--closure", "non-gaussian", "--closure-order", "4",
                       "--json")  # fmt: skip
    table = json.loads(out)
    assert code == 0 and table["rows"][0]["closure_order"] == 4
    assert table["settings"]["closure_order"] == 4
    assert table["rows"][0]["body_acceleration"] == pytest.approx(
        want.rms["body_acceleration"], 1e-12)  # fmt: skip
    code, out, _ = run(capsys, "simulate", "--closure", "non-gaussian", "--closure-order", "4",
                       "--runs", "2", "--duration", "2", "--transient", "1", "--json")  # fmt: skip
    sim = json.loads(out)
    assert code == 0 and sim["inputs"]["closure_order"] == 4
    assert sim["prediction"]["body_acceleration"] == pytest.approx(
        want.rms["body_acceleration"], 1e-12)  # fmt: skip
    code, out, _ = run(capsys, "match", "--damping-ratio", "0.3", "--frequency-ratio", "0.25",
                       "--closure", "non-gaussian", "--closure-order", "4", "--json")  # fmt: skip
    matched = json.loads(out)
    assert code == 0 and matched["closure_order"] == 4
    assert matched["damping_ratio"] == pytest.approx(0.3, rel=1e-8)
    for bad, needle in ((["--closure-order", "6"], "--closure-order = 6 applies to --closure "
                         "non-gaussian"),
                        (["--closure", "non-gaussian", "--closure-order", "7"],
                         "--closure-order must be an even int in [2, 10]"),
                        (["--closure", "non-gaussian", "--closure-order", "12"],
                         "--closure-order must be an even int in [2, 10]"),
                        (["--closure", "non-gaussian", "--closure-order", "six"],
                         "--closure-order: must be an even integer")):  # fmt: skip
        code, out, err = run(capsys, "analyze", *bad)
        assert code == 2 and out == "" and needle in err and err.count("\n") == 1, err


def test_no_solution_hint_is_a_flag_on_the_command_line(capsys):
    """The paper's truck on class E at 30 m/s with a unilateral tire has no order-8 series
    (docs/derived-closure.md, 'Where order 8 has no solution'); the one-line error names the
    flag that gets order 6, and that flag then solves it."""
    args = ("analyze", "--closure", "non-gaussian", "--tire-contact", "unilateral",
            "--road-class", "E", "--speed", "30")  # fmt: skip
    code, out, err = run(capsys, *args)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "order 6 has a solution, a coarser truncation (docs/derived-closure.md" in err
    assert "--closure-order 6 gives that series" in err
    assert "derived_closure(" not in err and "closure_order=" not in err
    code, out, _ = run(capsys, *args, "--closure-order", "6", "--json")
    assert code == 0 and json.loads(out)["closure_order"] == 6
