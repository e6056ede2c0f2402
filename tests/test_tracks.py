"""road.tracks: an ensemble of track realisations is each run's own realisation, on any threads."""

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import ParameterError
from suspension_tf.road.tracks import track_ensemble, track_profiles


@pytest.mark.parametrize("tracks, width, coherence", [(1, None, "identical"),
                                                       (2, 1.6, "loehe-zehelein"),
                                                       (2, None, "uncorrelated")])  # fmt: skip
def test_an_ensemble_is_each_runs_own_realisation_on_any_number_of_threads(tracks, width,
                                                                           coherence):  # fmt: skip
    road = st.ISO8608Road("D", speed=15.0, coherence=coherence)
    seeds = np.random.SeedSequence(7).spawn(5)
    one = track_ensemble(road, 300.0, 0.03, seeds, tracks, width, samples=9000, workers=1)
    two = track_ensemble(road, 300.0, 0.03, seeds, tracks, width, samples=9000, workers=2)
    assert one.shape == (5, tracks, 9000)
    assert np.array_equal(one, two)
    for r, seed in enumerate(seeds):
        alone = track_profiles(road, 300.0, 0.03, tracks, width, rng=seed)
        assert np.array_equal(one[r], alone[:, :9000])
    assert not np.array_equal(one[0], one[1])  # the runs are independent draws


def test_an_ensemble_refuses_what_a_single_realisation_refuses():
    seeds = np.random.SeedSequence(0).spawn(2)
    with pytest.raises(ParameterError, match="tracks must be 1 or 2"):
        track_ensemble(st.ISO8608Road("C"), 100.0, 0.05, seeds, tracks=3)
    with pytest.raises(ParameterError, match="track_width"):
        track_ensemble(st.ISO8608Road("C", coherence="loehe-zehelein"), 100.0, 0.05, seeds, 2)
