"""Benchmark: Monte Carlo speed of real struts against the paper's strut, and of the paper's strut
against the simulator before the real-strut elements (the aim: within 20 %).

Run by hand:  python benchmarks/bench_struts.py [--baseline-rev REV]

Every figure is trajectory-steps per second (dt = 1 ms, class C at 20 m/s, 32 runs x 60 s,
best of 3), measured in this run. The baseline is the package at git revision REV (default
86c358b, the last commit before the elements entered the kernel), checked out into a temporary
worktree; it and the present package are timed in fresh processes, alternately, three times
each (best kept), since the load of a shared machine drifts.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
TIMER = """
import json, sys, time
import suspension_tf as st
from suspension_tf.simulation import simulate
def rate(s):
    road = st.ISO8608Road("C", speed=20.0)
    simulate(s, road, duration=2.0, transient=0.5, runs=2, seed=0)  # compile
    best = 0.0
    for _ in range(3):
        t = time.perf_counter()
        mc = simulate(s, road, duration=60.0, transient=1.0, runs=32, seed=1)
        best = max(best, mc.steps_per_second)
    return best
print(json.dumps({"paper": rate(st.HydropneumaticSuspension.paper())}))
"""


def ours():
    """Best steps/s of each strut here (in this process)."""
    import warnings

    sys.path.insert(0, str(ROOT))
    import suspension_tf as st

    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    from suspension_tf.model.damper_table import DamperTable
    from suspension_tf.simulation import simulate

    road = st.ISO8608Road("C", speed=20.0)
    paper = st.HydropneumaticSuspension.paper()
    v = [-2.0, -1.0, -0.5, -0.2, 0.0, 0.2, 0.5, 1.0, 2.0]
    table = DamperTable.sampled(lambda x: 1.7e5 * x * abs(x), v)
    cases = {
        "paper": paper,
        "asymmetric Rr/Rc = 3": st.HydropneumaticSuspension.paper(
            compression_damping=0.85e5, rebound_damping=2.55e5
        ),
        "bump stops at 1.5 sigma": st.HydropneumaticSuspension.paper(
            bump_stop_compression=0.012, bump_stop_extension=0.012, bump_stop_stiffness=2e6
        ),
        "damper table (9 rows)": st.HydropneumaticSuspension.paper(
            hydraulic_damping=0.0, damper_table=table
        ),
    }
    out = {}
    for name, s in cases.items():
        simulate(s, road, duration=2.0, transient=0.5, runs=2, seed=0)
        best = 0.0
        for _ in range(3):
            mc = simulate(s, road, duration=60.0, transient=1.0, runs=32, seed=1)
            best = max(best, mc.steps_per_second)
        out[name] = best
    return out


def paper_rate(tree):
    """Best steps/s of the paper's strut with the package in ``tree``, in a fresh process."""
    run = subprocess.run([sys.executable, "-c", TIMER], cwd=tree, check=True,
                         capture_output=True, text=True,
                         env={"PYTHONPATH": str(tree), "PATH": ""})  # fmt: skip
    return json.loads(run.stdout.splitlines()[-1])["paper"]


def baseline(rev, rounds=3):
    """(before, now): the paper's strut at ``rev`` and here, alternated ``rounds`` times."""
    with tempfile.TemporaryDirectory() as tmp:
        tree = pathlib.Path(tmp) / "base"
        subprocess.run(["git", "worktree", "add", "--detach", str(tree), rev], cwd=ROOT,
                       check=True, capture_output=True)  # fmt: skip
        try:
            before, now = [], []
            for _ in range(rounds):  # alternated: the machine's load drifts
                before.append(paper_rate(tree))
                now.append(paper_rate(ROOT))
            return max(before), max(now)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                           capture_output=True)  # fmt: skip


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline-rev", default="86c358b")
    args = ap.parse_args()
    t0 = time.perf_counter()
    base, now = baseline(args.baseline_rev)
    rates = ours()
    paper = rates["paper"]
    print(f"paper's strut, before the elements ({args.baseline_rev}): {base / 1e6:7.2f} M steps/s")
    print(f"paper's strut, now:                              {now / 1e6:7.2f} M steps/s "
          f"(ratio now/before {now / base:.3f}; the aim is >= 0.8)")  # fmt: skip
    for name, r in rates.items():
        if name != "paper":
            print(f"{name:48s} {r / 1e6:7.2f} M steps/s (ratio to the paper's strut "
                  f"{r / paper:.3f})")  # fmt: skip
    print(f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
