"""Regenerate docs/road-profiles.md: how well the ISO 8608 fit recovers a known road.

Run:  python docs/make_road_profiles.py > docs/road-profiles.md      (about 20 s)

Synthetic Gaussian profiles of known Gd(n0) and w (suspension_tf.road.synthetic_profile,
0.011-2.83 cycles/m), 40 seeds each, fitted by RoadProfile.fit_iso8608 with its defaults.
"""

import numpy as np

import suspension_tf
from suspension_tf.road import synthetic_profile

SEEDS = 40
G0 = 256e-6


def row(length, spacing, waviness):
    fits = [synthetic_profile(G0, length, spacing=spacing, waviness=waviness, seed=s)
            .fit_iso8608() for s in range(SEEDS)]  # fmt: skip
    g = np.array([f.roughness / G0 - 1 for f in fits])
    w = np.array([f.waviness - waviness for f in fits])
    inside = np.mean((np.abs(g) <= 0.10) & (np.abs(w) <= 0.05))
    return inside, (f"| {length / 1e3:g} km | {spacing:g} m | {waviness:g} | {100 * g.mean():+.1f} % "
            f"| {100 * g.std(ddof=1):.1f} % | {100 * np.quantile(np.abs(g), 0.95):.1f} % "
            f"| {w.mean():+.3f} | {w.std(ddof=1):.3f} | {np.quantile(np.abs(w), 0.95):.3f} "
            f"| {100 * inside:.0f} % |")  # fmt: skip


def main():
    print("# Road profiles: how well the ISO 8608 fit recovers a known road\n")
    print(
        f"Made by `python docs/make_road_profiles.py` (suspension_tf "
        f"{suspension_tf.__version__}). Each row: {SEEDS} synthetic Gaussian profiles of "
        f"Gd(n0) = {G0 * 1e6:g}e-6 m³ (class C) and waviness w over 0.011–2.83 cycles/m, fitted "
        "with `RoadProfile.fit_iso8608()`'s defaults (octave bands weighted by their Welch "
        "bins; docs/theory.md §6). Errors are fit/truth − 1 for Gd(n0) and fit − truth for w; "
        "*both within* is the share of profiles with Gd(n0) within ±10 % and w within ±0.05.\n"
    )
    print(
        "| length | spacing | w | Gd(n0) bias | Gd(n0) s.d. | Gd(n0) 95th pct. of \\|error\\| "
        "| w bias | w s.d. | w 95th pct. | both within |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    long_enough = []
    for length, spacing, waviness in ((1000.0, 0.25, 2.0), (1000.0, 0.1, 2.0),
                                      (2000.0, 0.25, 2.0), (3000.0, 0.25, 2.0),
                                      (5000.0, 0.25, 2.0), (3000.0, 0.25, 1.5),
                                      (3000.0, 0.25, 2.5)):  # fmt: skip
        inside, text = row(length, spacing, waviness)
        print(text)
        if length >= 3000.0:
            long_enough.append(inside)
    print(
        "\nThe spread is the road's, not the method's: the octave band around n0 = 0.1 "
        "cycles/m holds only some 70 periodogram bins of a 1 km profile (2 degrees of freedom "
        "each), so the road's own spectrum there scatters by about √(2/140) = 12 %, and the "
        "slope's uncertainty moves the fitted Gd(n0) with it. A profile of "
        "3 km or more recovers Gd(n0) within ±10 % and w within ±0.05 for at least "
        f"{100 * min(long_enough):.0f} % of these roads; for a 1 km profile quote the fit's own "
        "95 % intervals "
        "(`ISO8608Fit.roughness_interval`, `waviness_interval`), which it reports."
    )


if __name__ == "__main__":
    main()
