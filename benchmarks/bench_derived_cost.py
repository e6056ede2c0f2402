"""Benchmark: the derived closure's cost per design over drawn designs, against the Gaussian one.

Run by hand:  python benchmarks/bench_derived_cost.py [COUNT] [SEED]
Designs are drawn as the test grid's are (``docs/make_test_grid.py``: passenger cars, light and
heavy trucks, real struts, classes B-E, the unilateral tire; default 120 designs from seed
9001, a seed no stored grid uses), and not simulated: only the cost is measured. Per design,
``linearize(closure="non-gaussian")`` (its second call: the series' tables are built once per
process) over the Gaussian closure with the same gas law (``spring="gaussian"``, best of 3),
both in this run. The issue's bar is 20x per design.
"""

from __future__ import annotations

import pathlib
import sys
import timeit
import warnings

import numpy as np

import suspension_tf as st

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "docs"))
from make_test_grid import draw, road_of, suspension_of


def one(s, road):
    """(ratio, family or error name) of one design; ratio None where either closure fails."""
    try:
        t_gl = min(timeit.repeat(lambda: st.linearize(s, road, spring="gaussian"), number=1,
                                 repeat=3))  # fmt: skip
    except st.SuspensionTFError as err:
        return None, f"Gaussian: {type(err).__name__}"
    try:
        st.linearize(s, road, closure="non-gaussian")
        t0 = timeit.default_timer()
        st.linearize(s, road, closure="non-gaussian")
        t_ng = timeit.default_timer() - t0
    except st.SuspensionTFError as err:
        return None, type(err).__name__
    return t_ng / t_gl, st.linearization.derived_closure(s, road).family  # not timed


def main(count=120, seed=9001):
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(count):
        d = draw(rng)
        try:
            s = suspension_of(d)
        except st.SuspensionTFError as err:  # the stops' clearance needs the Gaussian's σ
            rows.append((None, f"Gaussian: {type(err).__name__}"))
            continue
        rows.append(one(s, road_of(d)))
    ratios = np.array([r for r, _ in rows if r is not None])
    families = {}
    for r, fam in rows:
        families.setdefault(fam, []).append(r)
    print(f"{count} designs drawn (seed {seed}); {ratios.size} solved by both closures")
    print(f"  ratio derived/Gaussian closure: median {np.median(ratios):.1f}x, 90th percentile "
          f"{np.percentile(ratios, 90):.1f}x, largest {ratios.max():.0f}x")  # fmt: skip
    print(f"  designs at or below the 20x bar: {np.sum(ratios <= 20.0)} of {ratios.size}")
    for fam, rs in sorted(families.items(), key=lambda x: -len(x[1])):
        got = [r for r in rs if r is not None]
        span = f", ratio median {np.median(got):.1f}x, largest {max(got):.0f}x" if got else ""
        print(f"  {fam}: {len(rs)} designs{span}")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
