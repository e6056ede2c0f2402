"""The docs agree with the code: errata references resolve, cited tests exist, generated docs
are current, and nothing in the repository points outside it."""

import ast
import json
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
ERRATA = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")


def _errata_rows():
    rows = {}
    for line in ERRATA.splitlines():
        m = re.match(r"\| (E\d+) \| (.*)", line)
        if m:
            rows[m.group(1)] = m.group(2)
    return rows


def _repo_text_files():
    for path in ROOT.rglob("*"):
        if any(part.startswith(".") for part in path.relative_to(ROOT).parts):
            continue
        if path.suffix in (".py", ".md", ".ipynb", ".toml") and path.is_file():
            yield path


def test_every_erratum_cites_tests_that_exist():
    rows = _errata_rows()
    assert len(rows) >= 21
    for key, row in rows.items():
        cited = re.findall(r"`(?:tests/)?(test_\w+\.py)::(\w+)`|`::(\w+)`", row)
        current = None
        for file, name, short in cited:
            if file:
                current = file
            name = name or short
            assert current, f"{key}: '::{name}' with no file before it"
            source = (ROOT / "tests" / current).read_text(encoding="utf-8")
            names = {n.name for n in ast.walk(ast.parse(source)) if isinstance(n, ast.FunctionDef)}
            assert name in names, f"{key} cites {current}::{name}, which does not exist"


def test_errata_references_in_the_code_resolve_to_the_same_equation():
    rows = _errata_rows()
    for path in _repo_text_files():
        text = path.read_text(encoding="utf-8")
        for ref in re.findall(r"errata (E\d+)", text):
            assert ref in rows, f"{path.name} cites {ref}, which docs/errata.md lacks"
        for eq, ref in re.findall(r"Eq\. (\d+)[^.()]*\(errata (E\d+)\)", text):
            assert f"Eq. {eq}" in rows[ref] or f"Eq. {eq}–" in rows[ref], (path.name, eq, ref)


def test_nothing_points_outside_the_repository():
    shared = "sha" + "red"  # spelled apart so that this file does not match itself
    needles = ("../" + shared, shared + "/reference", shared + "/seed", "/wo" + "rk/")
    for path in _repo_text_files():
        text = path.read_text(encoding="utf-8")
        for needle in needles:
            assert needle not in text, f"{path.relative_to(ROOT)} mentions {needle!r}"


@pytest.mark.parametrize(
    "script, target",
    [
        ("make_convergence.py", "convergence.md"),
        ("make_design_rules.py", "design-rules.md"),
        ("make_validity.py", "validity.md"),
        ("make_validation.py", "validation.md"),
        ("make_closure_candidates.py", "closure-candidates.md"),
        ("make_road_profiles.py", "road-profiles.md"),
        ("make_moment_closure.py", "moment-closure.md"),
    ],
)
def test_generated_docs_are_current(script, target):
    """Each number these docs quote comes from their script: regenerate and compare."""
    out = subprocess.run([sys.executable, str(ROOT / "docs" / script)], capture_output=True,
                         text=True, check=True, cwd=ROOT).stdout  # fmt: skip
    assert out == (ROOT / "docs" / target).read_text(encoding="utf-8"), (
        f"docs/{target} is stale: run python docs/{script} > docs/{target}"
    )


def test_closure_coefficients_are_the_fit_of_the_training_data():
    """linearization/closure_coefficients.py is what docs/make_closure_fit.py makes."""
    run = subprocess.run([sys.executable, str(ROOT / "docs" / "make_closure_fit.py"), "--check"],
                         capture_output=True, text=True, cwd=ROOT)  # fmt: skip
    assert run.returncode == 0, run.stdout + run.stderr


def test_example_profile_is_what_its_script_makes():
    """suspension_tf/road/data/synthetic_class_c.csv is what docs/make_example_profile.py makes."""
    run = subprocess.run([sys.executable, str(ROOT / "docs" / "make_example_profile.py"),
                          "--check"], capture_output=True, text=True, cwd=ROOT)  # fmt: skip
    assert run.returncode == 0, run.stdout + run.stderr


def test_documented_accuracy_holds_on_the_validation_grid():
    """The accuracy the code claims (validity.DOCUMENTED_ACCURACY) covers the measured errors."""
    text = (ROOT / "docs" / "validation.md").read_text(encoding="utf-8")
    table = text[text.index("The accuracy the code claims") :]
    assert "(holds)" in table and "VIOLATED" not in table


def test_theory_names_tests_that_exist():
    """Each formula of docs/theory.md sits beside a test that exists."""
    text = (ROOT / "docs" / "theory.md").read_text(encoding="utf-8")
    cited = re.findall(r"`tests/(test_\w+\.py)::(\w+)`", text)
    assert len(cited) >= 40
    for file, name in cited:
        source = (ROOT / "tests" / file).read_text(encoding="utf-8")
        names = {n.name for n in ast.walk(ast.parse(source)) if isinstance(n, ast.FunctionDef)}
        assert name in names, f"docs/theory.md cites tests/{file}::{name}, which does not exist"


def test_notebooks_are_stored_without_outputs_and_as_generated():
    """The notebooks exist, carry no outputs, and are what docs/make_notebooks.py writes."""
    import json

    sys.path.insert(0, str(ROOT / "docs"))
    import make_notebooks

    names = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
    assert names == sorted(make_notebooks.NOTEBOOKS) and len(names) >= 7
    for name, cells in make_notebooks.NOTEBOOKS.items():
        nb = json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text(encoding="utf-8"))
        stored = ["".join(c["source"]) for c in nb["cells"]]
        assert stored == [c.source for c in cells], f"{name} differs from docs/make_notebooks.py"
        assert all(not c.get("outputs") for c in nb["cells"] if c["cell_type"] == "code")
        assert "assert " in stored[-1], f"{name} does not end with its asserts"


def test_readme_images_come_from_the_figure_script():
    """The README's images exist and are the ones docs/make_figures.py writes."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    images = re.findall(r"\]\((docs/images/[\w.]+)\)", readme)
    script = (ROOT / "docs" / "make_figures.py").read_text(encoding="utf-8")
    assert len(images) >= 2 and "python docs/make_figures.py" in readme
    for image in images:
        assert (ROOT / image).is_file(), image
        assert f'"{pathlib.Path(image).name}"' in script, image


def test_readme_python_example_runs(capsys):
    """The README's Python block runs as printed."""
    import warnings

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = re.search(r"## In Python\n\n```python\n(.*?)```", readme, re.S).group(1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        namespace = {}
        exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["res"].converged and namespace["table"].shape == (3, 2)
    import suspension_tf as st

    check = st.linearize(namespace["design"], namespace["road"])
    assert abs(check.damping_ratio - 0.35) < 1e-8 and abs(check.frequency_ratio - 0.25) < 1e-8


def test_notebooks_silence_no_warning_wholesale_and_read_no_outside_file():
    """Each notebook catches the warnings a cell expects, in that cell; none reads a file
    outside notebooks/ by a relative path (it would break when the notebook is copied)."""
    for path in (ROOT / "notebooks").glob("*.ipynb"):
        nb = json.loads(path.read_text(encoding="utf-8"))
        first = "".join(nb["cells"][1]["source"]) if len(nb["cells"]) > 1 else ""
        assert 'simplefilter("ignore"' not in first.split("\n\n")[0], path.name
        for cell in nb["cells"]:
            text = "".join(cell["source"])
            assert "../" not in text, f"{path.name} reads outside notebooks/"
            if 'simplefilter("ignore"' in text:
                assert "catch_warnings" in text, f"{path.name} silences warnings for good"


def test_notebook_cells_have_deterministic_ids_and_say_their_units():
    """Regenerating the notebooks changes nothing (ids from name and place); notebook 01 prints
    units with its RMS values, notebook 05 no title promising arrows it does not draw and its
    speed in km/h too."""
    sys.path.insert(0, str(ROOT / "docs"))
    import make_notebooks

    for name in make_notebooks.NOTEBOOKS:
        nb = json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text(encoding="utf-8"))
        assert [c["id"] for c in nb["cells"]] == [f"{name[:2]}-{i:03d}"
                                                  for i in range(len(nb["cells"]))]  # fmt: skip
    first = "".join(
        "".join(c["source"])
        for c in json.loads(
            (ROOT / "notebooks" / "01_quickstart.ipynb").read_text(encoding="utf-8")
        )["cells"]
    )
    assert "{value:.4g} {units[name]}" in first
    design = "".join(
        "".join(c["source"])
        for c in json.loads(
            (ROOT / "notebooks" / "05_design_study.ipynb").read_text(encoding="utf-8")
        )["cells"]
    )
    assert "arrows of R increase" not in design and "sweep_tradeoff_plot" in design
    assert "km/h" in design
