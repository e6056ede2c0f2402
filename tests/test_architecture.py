"""The layout: layers import only downward, no import circles, the public names stay put."""

import ast
import importlib
import pathlib

import pytest

import suspension_tf

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "suspension_tf"

# the layers, bottom up (docs/architecture.md); a module may import its own layer and below
LAYERS = {
    "errors": 0, "progress": 0, "_threads": 0,
    "model": 1, "road": 2, "linear": 3, "linearization": 4, "simulation": 5, "design": 6,
    "report": 7, "plots": 7, "cli": 7, "__main__": 7,
}  # fmt: skip

# every name users import today, where they import it (a contract: notebooks, README, users)
PUBLIC = {
    "suspension_tf": [
        "REFERENCE_SPATIAL_FREQUENCY", "RESPONSES", "ROAD_CLASSES", "STANDARD_GRAVITY", "Axle",
        "BatchResult", "ConvergenceError", "Covariance", "DamperTable", "DimensionlessParameters",
        "GasVolumeExhaustedError", "HydropneumaticSuspension", "ISO8608Road",
        "LinearizationError", "LinearizationResult", "MeasuredRoad", "MissingDependencyError",
        "NoRealSolutionError", "ParameterError", "QuarterCar", "ResponseSpectra", "RoadProfile",
        "Strut",
        "SuspensionTFError", "SuspensionTFWarning", "UnstableSystemError", "Vehicle", "batch_rms",
        "car_variances", "covar", "iri", "james_integral", "linearize", "linearize_batch",
        "output_covariance", "response_psd", "rms_james", "rms_lyapunov", "rms_quadrature",
        "sweep", "transfer_polynomials", "weighted_rms", "white_road_damping",
        "white_road_variances",
    ],
    "suspension_tf.simulation": [
        "MonteCarloResult", "SimulationError", "TimeHistory", "check_time_step", "max_time_step",
        "simulate", "time_history",
    ],
    "suspension_tf.design": [
        "OBJECTIVES", "TABLE_1", "OptimizationResult", "design_chart", "friction_share", "match",
        "optimize", "stiffness_study",
    ],
    "suspension_tf.model": ["DamperTable", "HydropneumaticSuspension", "Strut", "StrutArrays"],
    "suspension_tf.road": ["ISO8608Road", "ROAD_CLASSES", "road_profile", "sinusoid_profile",
                           "RoadProfile", "MeasuredRoad", "iri", "spectral_iri", "fit_iso8608",
                           "synthetic_profile"],
    "suspension_tf.linear": ["QuarterCar", "RESPONSES", "RMS_NAMES", "comfort_reaction",
                             "frequency_weighting", "weighting_filter", "weighted_variance"],
    "suspension_tf.linearization": ["LinearizationResult", "linearize", "linearize_batch",
                                    "sweep", "DOCUMENTED_ACCURACY", "THRESHOLDS"],
    "suspension_tf.plots": [
        "bode_plot", "psd_plot", "time_history_plot", "monte_carlo_plot",
        "force_characteristics_plot", "hysteresis_plot", "iteration_plot", "friction_share_plot",
        "stiffness_plot", "design_chart_plot",
    ],
    "suspension_tf.cli": ["main", "build_parser"],
}  # fmt: skip


def _modules():
    out = {}
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = rel.parts[:-1] if rel.parts[-1] == "__init__" else rel.parts
        out[".".join(parts)] = path
    return out


def _imports(name, path, modules, text=None):
    """Package modules imported by ``name``, at top level or inside functions alike."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    text = path.read_text(encoding="utf-8") if text is None else text
    found = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                found.add(sub if sub in modules else target)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return {t for t in found if t in modules and t != name}


def _graph(modules, replace=None):
    """Module → the package modules it imports (a package's __init__ re-exporting its children
    is not a circle); ``replace`` maps a module to a text read instead of its file."""
    graph = {}
    for name, path in modules.items():
        if path.name == "__init__.py":
            graph[name] = set()
            continue
        text = (replace or {}).get(name)
        graph[name] = _imports(name, path, modules, text)
    return graph


def _circle(graph):
    """One import circle of ``graph`` as a list of modules, or None."""
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                return [*stack[stack.index(nxt) :], nxt]
            if nxt not in state:
                found = visit(nxt, [*stack, nxt])
                if found:
                    return found
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node, [node])
            if found:
                return found
    return None


def _layer(name):
    parts = name.split(".")
    return LAYERS[parts[1]] if len(parts) > 1 else None


def test_every_module_belongs_to_a_layer():
    for name in _modules():
        if name != "suspension_tf":
            assert name.split(".")[1] in LAYERS, f"{name} is in no layer of docs/architecture.md"


def test_layers_import_only_downward():
    modules = _modules()
    for name, path in modules.items():
        if name == "suspension_tf":
            continue  # the package's __init__ curates the names of every layer
        for target in _imports(name, path, modules):
            if target == "suspension_tf":
                continue  # __version__
            assert _layer(target) <= _layer(name), f"{name} (a lower layer) imports {target}"


def test_no_import_circles():
    circle = _circle(_graph(_modules()))
    assert circle is None, "import circle: " + " -> ".join(circle)


def test_a_deferred_import_back_makes_a_circle():
    """The walker sees imports inside functions: one from transfer back to spectra is a circle."""
    modules = _modules()
    name = "suspension_tf.linear.transfer"
    text = (
        modules[name].read_text(encoding="utf-8") + "\n\ndef _x():\n    from .spectra import rms\n"
    )
    circle = _circle(_graph(modules, {name: text}))
    assert circle is not None and name in circle and "suspension_tf.linear.spectra" in circle


@pytest.mark.parametrize("module", sorted(PUBLIC))
def test_public_names_stay_where_users_import_them(module):
    mod = importlib.import_module(module)
    missing = [n for n in PUBLIC[module] if not hasattr(mod, n)]
    assert not missing, f"{module} lost {missing}"
    if module == "suspension_tf":
        assert sorted(suspension_tf.__all__) == sorted(PUBLIC[module])


def _layer_table(text):
    start = text.index("<!-- layer table")
    return text[text.index("\n", start) + 1 : text.index("<!-- end of layer table -->")]


def test_readme_shows_the_layer_table_of_the_architecture_doc():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    doc = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    assert _layer_table(readme) == _layer_table(doc)
