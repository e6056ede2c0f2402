"""A real Dask cluster on loopback runs an ensemble unchanged, with identical numbers."""

import numpy as np
import pytest

from suspension_tf import HydropneumaticSuspension, ISO8608Road
from suspension_tf.simulation import simulate

distributed = pytest.importorskip("distributed")


def test_dask_local_cluster_gives_the_local_numbers():
    susp = HydropneumaticSuspension.paper(friction_force=300.0)
    road = ISO8608Road("C", speed=20.0)
    kw = dict(duration=5.0, transient=1.0, runs=6, seed=2026)
    local = simulate(susp, road, **kw)
    with (
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = simulate(susp, road, executor=client.get_executor(), chunk_size=2, **kw)
    assert np.array_equal(remote.per_run_mean_square, local.per_run_mean_square)
    assert remote.rms == local.rms and remote.rms_stderr == local.rms_stderr
