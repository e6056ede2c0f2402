"""The validated domain is the development grid's box, and designs outside it are told so."""

import json
import pathlib
import warnings

import pytest

import suspension_tf as st
from suspension_tf.linearization.domain import VALIDATED_DOMAIN, domain_features

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_the_domain_is_the_box_of_the_development_grid():
    """Each (low, high) of VALIDATED_DOMAIN is the grid's extreme, to its 5 digits."""
    grid = json.loads((ROOT / "docs" / "validation_grid.json").read_text(encoding="utf-8"))
    seen = {name: [] for name in VALIDATED_DOMAIN}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        for row in grid["designs"]:
            inp = row["inputs"]
            s = st.HydropneumaticSuspension.paper(
                **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
            )
            res = st.linearize(s, st.ISO8608Road(inp["road_class"], speed=inp["speed"]))
            wt = (s.tire_stiffness / s.unsprung_mass) ** 0.5
            w0 = (res.equivalent_stiffness / s.sprung_mass) ** 0.5
            feats = domain_features(s.sprung_mass / s.unsprung_mass, w0 / wt, res.damping_ratio,
                                    res.hydraulic_equivalent_damping,
                                    res.friction_equivalent_damping, res.mean_deflection,
                                    res.deflection_std, s.gas_limit_deflection,
                                    res.rms["relative_dynamic_load"])  # fmt: skip
            for name in seen:
                seen[name].append(float(feats[name]))
    for name, (lo, hi) in VALIDATED_DOMAIN.items():
        assert lo == pytest.approx(min(seen[name]), rel=5e-5, abs=1e-12), name
        assert hi == pytest.approx(max(seen[name]), rel=5e-5), name


def test_outside_the_domain_a_design_is_warned_with_the_feature_and_its_range():
    paper = st.linearize(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
    assert not any(w.code == "outside-validated-domain" for w in paper.warnings)
    corner = st.HydropneumaticSuspension.paper(sprung_mass=450.0, unsprung_mass=40.0,
                                               tire_stiffness=2e5, piston_area=9.6e-4,
                                               gas_volume=4e-4, hydraulic_damping=1e4)  # fmt: skip
    with pytest.warns(st.SuspensionTFWarning, match="outside-validated-domain"):
        res = st.linearize(corner, st.ISO8608Road("C"))
    (w,) = [w for w in res.warnings if w.code == "outside-validated-domain"]
    assert "mass_ratio = 11.2 (validated 3.13–7.96)" in w.message
    batch = st.linearize_batch({"sprung_mass": [3250.0, 450.0], "unsprung_mass": [650.0, 40.0]})
    assert ["outside-validated-domain" in str(x) for x in batch["warnings"]] == [False, True]


def test_the_input_box_is_that_of_the_development_grid():
    """Each (low, high) of VALIDATED_INPUTS is the grid's extreme, to its 5 digits; the fields
    the grid did not vary are the paper's."""
    from suspension_tf.linearization.domain import VALIDATED_INPUTS, VALIDATED_ROAD_CLASSES

    grid = json.loads((ROOT / "docs" / "validation_grid.json").read_text(encoding="utf-8"))
    rows = [row["inputs"] for row in grid["designs"]]
    paper = st.HydropneumaticSuspension.paper()
    for name, (lo, hi) in VALIDATED_INPUTS.items():
        values = [row.get(name, getattr(paper, name, None)) for row in rows]
        assert lo == pytest.approx(min(values), rel=5e-5, abs=1e-12), name
        assert hi == pytest.approx(max(values), rel=5e-5), name
    assert set(VALIDATED_ROAD_CLASSES) == {row["road_class"] for row in rows}


def test_the_warning_names_the_inputs_outside_the_grid_with_their_units():
    corner = st.HydropneumaticSuspension.paper(sprung_mass=450.0, unsprung_mass=40.0,
                                               tire_stiffness=2e5, piston_area=9.6e-4,
                                               gas_volume=4e-4, hydraulic_damping=1e4)  # fmt: skip
    with pytest.warns(st.SuspensionTFWarning, match="outside-validated-domain"):
        res = st.linearize(corner, st.ISO8608Road("C", speed=20.0))
    (w,) = [w for w in res.warnings if w.code == "outside-validated-domain"]
    assert "in its inputs: sprung_mass = 450 kg (grid 2.32e+03–4.19e+03 kg)" in w.message
    assert "tire_stiffness = 2e+05 N/m (grid 7.8e+05 N/m only)" in w.message
    assert "speed" not in w.message.split("in its inputs:")[1]  # 20 m/s is inside
