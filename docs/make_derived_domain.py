"""Print the derived closure's validated box: the designs its accuracy was measured on.

Run:  python docs/make_derived_domain.py        (a few seconds)

The derived closure (``closure="non-gaussian"``) is measured against Monte Carlo on the three
stored sets of docs/derived-closure.md: the development grid, the paper's truck with either
tire, and the test grid. Its box is theirs: in the dimensionless features of
``suspension_tf.linearization.domain`` (from the Gaussian linearization with the gas law, the
solution the engine starts the closure from) and in the vehicle's inputs. The output is what
``domain.DERIVED_DOMAIN``, ``DERIVED_INPUTS`` and ``DERIVED_ROAD_CLASSES`` hold
(tests/test_domain.py keeps them equal).
"""

from __future__ import annotations

import sys
import warnings

import suspension_tf as st
from suspension_tf.linearization.domain import domain_features

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from make_derived_closure import development, paper_truck, test_grid

INPUTS = ("sprung_mass", "unsprung_mass", "tire_stiffness", "piston_area", "gas_volume",
          "compression_coefficient", "rebound_coefficient", "friction_force")  # fmt: skip


def boxes():
    """(features box, inputs box, road classes) over every design the Gaussian start solves."""
    feats, inputs, classes = {}, {}, set()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        for gen in (development, paper_truck, test_grid):
            for _, s, road, _ in gen():
                try:
                    res = st.linearize(s, road, spring="gaussian")
                except st.SuspensionTFError:
                    continue  # the closure is refused there too (its Gaussian start)
                d = res.car.dimensionless
                f = domain_features(d.mass_ratio, d.frequency_ratio, d.damping_ratio,
                                    res.hydraulic_equivalent_damping,
                                    res.friction_equivalent_damping, res.mean_deflection,
                                    res.deflection_std, s.gas_limit_deflection,
                                    res.rms["relative_dynamic_load"])  # fmt: skip
                for k, v in f.items():
                    feats.setdefault(k, []).append(float(v))
                for k in INPUTS:
                    inputs.setdefault(k, []).append(float(getattr(s, k)))
                inputs.setdefault("speed", []).append(road.speed)
                classes.add(road.road_class)
    return (
        {k: (min(v), max(v)) for k, v in feats.items()},
        {k: (min(v), max(v)) for k, v in inputs.items()},
        tuple(sorted(classes)),
    )


def main():
    feats, inputs, classes = boxes()
    print("DERIVED_DOMAIN = {")
    for k, (lo, hi) in feats.items():
        print(f'    "{k}": ({lo:.5g}, {hi:.5g}),')
    print("}\nDERIVED_INPUTS = {")
    for k, (lo, hi) in inputs.items():
        print(f'    "{k}": ({lo:.5g}, {hi:.5g}),')
    print(f"}}\nDERIVED_ROAD_CLASSES = {classes!r}")


if __name__ == "__main__":
    main()
