"""A profile's spectrum (one-sided, spatial, per cycle/m), its ISO 8608 fit and its class."""

import numpy as np
import pytest

from suspension_tf import ParameterError, RoadProfile, SuspensionTFWarning
from suspension_tf.road import (
    ROAD_CLASSES,
    fit_iso8608,
    profile_psd,
    road_class_of,
    synthetic_profile,
)


def test_a_sinusoid_puts_half_its_squared_amplitude_at_its_frequency():
    """One-sided, per cycle/m: ∫ Gd dn over the peak is A²/2 (a two-sided or per-rad/s
    convention would give A²/4 or A²/(4π))."""
    x = np.arange(0.0, 2000.0, 0.25)
    amp, n1 = 0.01, 0.2
    s = profile_psd(RoadProfile(x, amp * np.sin(2 * np.pi * n1 * x)), segment_length=200.0)
    dn = s.spatial_frequency[1] - s.spatial_frequency[0]
    near = np.abs(s.spatial_frequency - n1) < 0.05
    assert np.sum(s.psd[near]) * dn == pytest.approx(amp**2 / 2, rel=0.01)


def test_psd_integrates_to_the_variance_over_the_band():
    band = (0.05, 1.5)
    g0 = 256e-6
    p = synthetic_profile(g0, 4000.0, spacing=0.25, band=band, seed=7)
    s = profile_psd(p)
    dn = s.spatial_frequency[1] - s.spatial_frequency[0]
    inside = (s.spatial_frequency >= band[0]) & (s.spatial_frequency <= band[1])
    integral = float(np.sum(s.psd[inside]) * dn)
    analytic = g0 * 0.1**2 * (1 / band[0] - 1 / band[1])  # ∫ Gd(n0) (n/n0)^-2 dn
    assert integral == pytest.approx(np.var(p.elevation), rel=0.05)
    assert integral == pytest.approx(analytic, rel=0.1)


@pytest.mark.parametrize("waviness", [1.5, 2.0, 2.5])
def test_fit_recovers_roughness_and_waviness_of_synthetic_profiles(waviness):
    """Over 30 profiles of 3 km: unbiased, and 95 % of them within ±10 % and ±0.05."""
    g0 = 256e-6
    fits = [synthetic_profile(g0, 3000.0, spacing=0.25, waviness=waviness, seed=s).fit_iso8608()
            for s in range(30)]  # fmt: skip
    g_err = np.array([f.roughness / g0 - 1 for f in fits])
    w_err = np.array([f.waviness - waviness for f in fits])
    assert abs(np.mean(g_err)) < 0.03 and abs(np.mean(w_err)) < 0.02
    assert np.quantile(np.abs(g_err), 0.95) < 0.10
    assert np.quantile(np.abs(w_err), 0.95) < 0.05
    # the stated confidence intervals cover the truth about 95 % of the time
    covered = np.mean([f.waviness_interval[0] <= waviness <= f.waviness_interval[1] for f in fits])
    assert covered >= 0.8


def test_fixed_waviness_and_two_slopes():
    g0 = 1e-4
    lo = synthetic_profile(g0, 4000.0, spacing=0.1, waviness=3.0, band=(0.011, 0.1), seed=1)
    hi = synthetic_profile(g0, 4000.0, spacing=0.1, waviness=1.5, band=(0.1, 2.83), seed=2)
    p = RoadProfile(lo.distance, lo.elevation + hi.elevation)
    fit = p.fit_iso8608(two_slope=True)
    assert fit.waviness_low == pytest.approx(3.0, abs=0.25)
    assert fit.waviness_high == pytest.approx(1.5, abs=0.1)
    fixed = synthetic_profile(g0, 3000.0, seed=3).fit_iso8608(waviness=2.0)
    assert fixed.waviness == 2.0 and fixed.roughness == pytest.approx(g0, rel=0.1)


def test_class_limits():
    for letter, mean in ROAD_CLASSES.items():
        assert road_class_of(mean) == letter
        assert road_class_of(mean * 1.999) == letter
    assert road_class_of(32e-6) == "B" and road_class_of(31.99e-6) == "A"
    assert road_class_of(1e3) == "H"
    with pytest.raises(ParameterError, match="roughness"):
        road_class_of(-1.0)


def test_irregular_profiles_are_interpolated_and_say_so():
    p = synthetic_profile(256e-6, 1000.0, spacing=0.25, seed=4)
    x = p.distance + np.random.default_rng(0).uniform(-0.05, 0.05, p.distance.size)
    x[0] = 0.0
    irregular = RoadProfile(np.sort(x), p.elevation)
    with pytest.warns(SuspensionTFWarning, match="interpolated linearly"):
        s = profile_psd(irregular)
    assert s.interpolated


def test_fit_refuses_too_short_a_band():
    p = synthetic_profile(256e-6, 100.0, seed=5)
    with pytest.raises(ParameterError, match="octave band"):
        fit_iso8608(profile_psd(p), band=(0.1, 0.2))
    with pytest.raises(ParameterError, match="segment_length"):
        profile_psd(p, segment_length=1.0)
