import math

import numpy as np
import pytest
from scipy.signal import welch

from suspension_tf import ISO8608Road, ParameterError
from suspension_tf.road.realisation import road_profile, road_step_parameters, sinusoid_profile


def ar1_psd(phi, s, f, dt):
    """One-sided PSD per Hz of z[k] = phi z[k-1] + s ξ[k] sampled at dt (aliasing included)."""
    return 2 * dt * s**2 / np.abs(1 - phi * np.exp(-2j * math.pi * f * dt)) ** 2


def test_step_parameters_preserve_the_stationary_variance():
    road = ISO8608Road("D", speed=12.0)
    for dt in (1e-4, 1e-3, 0.1):
        phi, s = road_step_parameters(road, dt)
        assert s**2 / (1 - phi**2) == pytest.approx(road.displacement_variance, rel=1e-12)
    white = ISO8608Road("D", speed=12.0, model="white")
    phi, s = road_step_parameters(white, 0.01)
    assert phi == 1.0 and s**2 == pytest.approx(white.velocity_intensity * 0.01)


def test_discrete_psd_tends_to_iso_psd():
    road = ISO8608Road("C")
    dt = 1e-3
    phi, s = road_step_parameters(road, dt)
    f = np.linspace(0.05, 20.0, 100)  # well below fs / 2 = 500 Hz
    assert np.allclose(ar1_psd(phi, s, f, dt), road.temporal_psd(f), rtol=1e-2)


@pytest.mark.parametrize("road_class, speed", [("C", 20.0), ("E", 8.0)])
def test_filtered_realisation_welch_matches_model(road_class, speed):
    road = ISO8608Road(road_class, speed=speed)
    dt = 0.005
    prof = road_profile(road, duration=4000.0, dt=dt, seed=11)
    f, p = welch(prof.displacement, fs=1 / dt, nperseg=4096)  # one-sided density per Hz
    phi, s = road_step_parameters(road, dt)
    band = (f > 0.2) & (f < 40.0)
    ratio = p[band] / ar1_psd(phi, s, f[band], dt)
    # ~390 Welch segments. Standard deviations measured over 40 seeds (both roads): band
    # average 0.28 %, low band 0.69 %, sample variance 1.8-3.0 %; each bound is 4 of them
    assert ratio.mean() == pytest.approx(1.0, abs=4 * 0.0028)
    low = (f > 0.2) & (f < 5.0)
    assert (p[low] / road.temporal_psd(f[low])).mean() == pytest.approx(1.0, abs=4 * 0.0069)
    assert prof.displacement.var() == pytest.approx(road.displacement_variance, rel=4 * 0.030)


def test_white_realisation_velocity_is_white_at_the_iso_level():
    road = ISO8608Road("B", speed=25.0, model="white")
    dt = 0.002
    prof = road_profile(road, duration=2000.0, dt=dt, seed=4)
    f, p = welch(prof.velocity, fs=1 / dt, nperseg=2048)
    band = (f > 0.5) & (f < 200.0)
    assert (p[band] / road.velocity_psd(f[band])).mean() == pytest.approx(1.0, abs=0.01)
    assert prof.displacement[0] == 0.0


def test_sinusoids_match_the_spatial_psd_band_by_band():
    road = ISO8608Road("C", speed=20.0)
    dt = 0.005  # Nyquist 100 Hz > 2.83 cycles/m × 20 m/s
    prof = sinusoid_profile(road, duration=2000.0, dt=dt, seed=2)
    import scipy.integrate

    target = scipy.integrate.quad(road.spatial_psd, 0.011, 2.83, limit=200)[0]
    assert prof.displacement.var() == pytest.approx(target, rel=0.01)
    f, p = welch(prof.displacement, fs=1 / dt, nperseg=8192)
    for lo, hi in ((0.3, 1.0), (1.0, 3.0), (3.0, 10.0), (10.0, 30.0), (30.0, 50.0)):
        m = (f >= lo) & (f < hi)
        expected = scipy.integrate.quad(road.temporal_psd, f[m][0], f[m][-1])[0]
        assert np.trapezoid(p[m], f[m]) == pytest.approx(expected, rel=0.06)


def test_seeded_and_reproducible():
    road = ISO8608Road("C")
    a = road_profile(road, 5.0, 0.01, seed=3).displacement
    b = road_profile(road, 5.0, 0.01, seed=3).displacement
    c = road_profile(road, 5.0, 0.01, seed=4).displacement
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    s1 = sinusoid_profile(road, 5.0, 0.01, band=(0.05, 1.0), seed=1).displacement
    s2 = sinusoid_profile(road, 5.0, 0.01, band=(0.05, 1.0), seed=1).displacement
    assert np.array_equal(s1, s2)


def test_sinusoids_are_the_direct_sum():
    """The inverse FFT equals Σ A cos(2π f t + φ) summed term by term."""
    road = ISO8608Road("C", speed=10.0)
    dt, duration = 0.01, 4.0
    prof = sinusoid_profile(road, duration, dt, band=(0.1, 2.0), seed=5)
    n = prof.displacement.size
    f = np.arange(n // 2 + 1) / duration
    phase = np.random.default_rng(5).uniform(0.0, 2 * math.pi, f.size)
    inside = (f >= 1.0) & (f <= 20.0)
    amp = np.sqrt(2 * road.temporal_psd(f[inside]) / duration)
    t = np.arange(n) * dt
    direct = (amp[:, None] * np.cos(2 * math.pi * f[inside, None] * t + phase[inside, None])).sum(0)
    assert np.allclose(prof.displacement, direct, rtol=0, atol=1e-12 * np.abs(direct).max())


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda r: road_profile(r, -1.0, 0.01), "duration"),
        (lambda r: road_profile(r, 1.0, 0.0), "dt"),
        (lambda r: road_profile(r, 1.0, 0.01, seed=1.5), "seed"),
        (lambda r: road_profile(r, 1.0, 0.01, seed="a"), "seed"),
        (lambda r: road_profile(r, 1.0, 0.01, seed=True), "seed"),
        (lambda r: road_profile(r, 1.0, 0.01, seed=-3), "seed"),
        (lambda r: road_profile(r, 0.01, 0.01), "at least 2 steps"),
        (lambda r: sinusoid_profile(r, 10.0, 0.01), "Nyquist"),
        (lambda r: sinusoid_profile(r, 10.0, 0.001, band=(1.0, 0.5)), "band"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ParameterError, match=match):
        call(ISO8608Road("C"))
