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


def test_the_derived_box_is_that_of_the_designs_it_was_measured_on():
    """DERIVED_DOMAIN, DERIVED_INPUTS and DERIVED_ROAD_CLASSES are what
    docs/make_derived_domain.py finds over the three sets of docs/derived-closure.md."""
    import sys

    from suspension_tf.linearization.domain import (
        DERIVED_DOMAIN,
        DERIVED_INPUTS,
        DERIVED_ROAD_CLASSES,
    )

    sys.path.insert(0, str(ROOT / "docs"))
    import make_derived_domain

    feats, inputs, classes = make_derived_domain.boxes()
    for box, seen in ((DERIVED_DOMAIN, feats), (DERIVED_INPUTS, inputs)):
        assert set(box) == set(seen)
        for name, (lo, hi) in box.items():
            assert lo == pytest.approx(seen[name][0], rel=5e-5, abs=1e-12), name
            assert hi == pytest.approx(seen[name][1], rel=5e-5), name
    assert DERIVED_ROAD_CLASSES == classes


def test_the_derived_closure_warns_outside_its_own_box():
    light = st.HydropneumaticSuspension.paper(sprung_mass=1200.0)  # m2/m1 = 1.85
    with pytest.warns(st.SuspensionTFWarning, match="outside-validated-domain"):
        res = st.linearize(light, closure="non-gaussian")
    (w,) = [w for w in res.warnings if w.code == "outside-validated-domain"]
    assert "docs/derived-closure.md" in w.message
    assert "mass_ratio = 1.85 (validated 2.62–15.7)" in w.message
    # a passenger-car corner: outside the development grid, inside the derived closure's box
    corner = st.HydropneumaticSuspension.paper(sprung_mass=450.0, unsprung_mass=40.0,
                                               tire_stiffness=2e5, piston_area=9.6e-4,
                                               gas_volume=4e-4, hydraulic_damping=1e4)  # fmt: skip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        codes = {c: [w.code for w in st.linearize(corner, closure=c).warnings]
                 for c in ("gaussian", "non-gaussian")}  # fmt: skip
    assert "outside-validated-domain" in codes["gaussian"]
    assert "outside-validated-domain" not in codes["non-gaussian"]
    # where the series has no solution outside its box, the error says where the design lies
    # (a 12x orifice, the unilateral tire, class D at 20 m/s: off the road 5 % of the time)
    stiff = st.HydropneumaticSuspension.paper(hydraulic_damping=2e6, tire_contact="unilateral")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        with pytest.raises(st.ConvergenceError, match=r"damping_ratio = 4.12 \(validated 0.269"):
            st.linearize(stiff, st.ISO8608Road("D", speed=20.0), closure="non-gaussian")
        batch = st.linearize_batch({"sprung_mass": [3250.0, 1200.0]}, closure="non-gaussian")
    assert ["outside-validated-domain" in str(x) for x in batch["warnings"]] == [False, True]
