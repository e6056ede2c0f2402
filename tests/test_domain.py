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
