"""Write the example road profile shipped with the package (suspension_tf/road/data/).

Run:  python docs/make_example_profile.py          (--check: compare with the shipped file)

The profile is synthetic, made here and free to redistribute: a Gaussian random road with the
ISO 8608 class C spectrum Gd(n) = 256e-6 (n/0.1)^-2 m^3 over 0.011-2.83 cycles/m, 5 km at 0.25 m
spacing (seed 2026), written as a profilometer's two-column CSV (distance m, elevation mm). It
stands in for a measured profile in the notebook, the README and the tests.
"""

import pathlib
import sys

import numpy as np

from suspension_tf.road import synthetic_profile

ROOT = pathlib.Path(__file__).resolve().parents[1]
TARGET = ROOT / "suspension_tf" / "road" / "data" / "synthetic_class_c.csv"


def text():
    p = synthetic_profile(256e-6, 5000.0, spacing=0.25, seed=2026)
    lines = [
        "# synthetic road profile made by docs/make_example_profile.py (suspension_tf): free to",
        "# redistribute. ISO 8608 class C spectrum, Gd(n0) = 256e-6 m^3, w = 2, 0.011-2.83",
        "# cycles/m, 5 km at 0.25 m, seed 2026.",
        "distance_m,elevation_mm",
    ]
    lines += [f"{x:.2f},{1e3 * y:.5f}" for x, y in zip(p.distance, p.elevation)]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    new = text()
    if "--check" in sys.argv:
        if TARGET.read_text(encoding="utf-8") != new:
            sys.exit(
                f"{TARGET.relative_to(ROOT)} is stale: run python docs/make_example_profile.py"
            )
        print(f"{TARGET.relative_to(ROOT)} is current")
    else:
        TARGET.write_text(new, encoding="utf-8")
        print(f"wrote {TARGET.relative_to(ROOT)} ({np.char.count(new, chr(10))} lines)")
