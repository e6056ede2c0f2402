"""Regenerate the README's figures in docs/images/ from the library's plot functions.

Run:  python docs/make_figures.py        (about 20 s)

Every figure is the paper's vehicle (Table 2) on ISO 8608 class C at 20 m/s: the strut's force
loops with the equivalent linear force over them, the response PSDs of the equivalent car, and
the linearization against a seeded Monte Carlo run (64 runs x 120 s).
"""

from __future__ import annotations

import pathlib
import warnings

import suspension_tf as st
from suspension_tf.plots import hysteresis_plot, monte_carlo_plot, psd_plot
from suspension_tf.simulation import simulate

OUT = pathlib.Path(__file__).with_name("images")


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    OUT.mkdir(exist_ok=True)
    susp = st.HydropneumaticSuspension.paper(friction_force=500.0)
    road = st.ISO8608Road("C", speed=20.0)
    res = st.linearize(susp, road)
    mc = simulate(
        st.HydropneumaticSuspension.paper(),
        road,
        duration=120.0,
        runs=64,
        seed=1,
        closure="non-gaussian",
    )
    figures = {
        "force_loops.png": hysteresis_plot(susp, [0.005, 0.01, 0.02], 1.5, equivalent=res),
        "psd.png": psd_plot(res.car, road),
        "monte_carlo.png": monte_carlo_plot(mc),
    }
    for name, fig in figures.items():
        # fixed metadata: the same inputs give the same bytes
        fig.savefig(OUT / name, dpi=90, metadata={"Software": None})
        print(f"wrote docs/images/{name}")


if __name__ == "__main__":
    main()
