"""IRI (ASTM E1926): exact for sinusoids, any spacing, against the spectrum of a Gaussian road."""

import math

import numpy as np
import pytest
import scipy.linalg

from suspension_tf import ParameterError, iri
from suspension_tf.road import synthetic_profile
from suspension_tf.road.iri import GOLDEN_CAR, _relative_velocity, golden_car_matrices, spectral_iri

V = 80.0 / 3.6
K1, K2, C, MU = 653.0, 63.3, 6.0, 0.15


def golden_relative_velocity_gain(omega):
    """żs - żu over y for y = e^{jωt}, from the golden car's equations (not the code's matrices).

    -ω² Zs = -K2 (Zs - Zu) - jωC (Zs - Zu);  -μω² Zu = K2 (Zs - Zu) + jωC (Zs - Zu) - K1 (Zu - 1)
    """
    s = 1j * omega
    c = K2 + C * s  # suspension impedance per unit sprung mass
    # Zs (s² + c) = c Zu ;  Zu (μ s² + c + K1) - c Zs = K1
    zu = K1 / (MU * s * s + c + K1 - c * c / (s * s + c))
    zs = c * zu / (s * s + c)
    return s * (zs - zu)


@pytest.mark.parametrize("wavelength", [1.0, 2.0, 5.0, 10.0, 20.0, 50.0])
def test_iri_of_a_sinusoid_follows_from_the_transfer_function(wavelength):
    n_per = 4000  # samples a wavelength: the linear interpolation's error is (π/N)²/3 ~ 2e-7
    dx = wavelength / n_per
    length = 400.0 + 100.0 * wavelength  # the start-up transient dies out in the first 300 m
    x = dx * np.arange(round(length / dx) + 1)
    amp = 2e-3
    res = iri(x, amp * np.sin(2 * np.pi * x / wavelength), segment_length=50.0 * wavelength)
    omega = 2 * np.pi * V / wavelength
    k = max(1, round(0.25 / dx))  # the standard's k-point moving average, centred
    theta = np.pi * dx / wavelength
    gain_ma = 1.0 if k == 1 else math.sin(k * theta) / (k * math.sin(theta))
    h = golden_relative_velocity_gain(omega)
    # at the (centred) smoothed samples the steady state is U sin(ω x / V + arg h); averaged
    # over the samples of the last whole segment
    xs = x if k == 1 else 0.5 * (x[: x.size - k + 1] + x[k - 1 :])
    start, end, value = res.segments[-2]
    sel = (xs[1:] >= start) & (xs[1:] < end)
    expected = 1e3 / V * np.mean(np.abs(amp * gain_ma * abs(h) * np.sin(
        2 * np.pi * xs[1:][sel] / wavelength + np.angle(h))))  # fmt: skip
    assert value == pytest.approx(expected, rel=1e-6)
    # and the plain mean of |sin| (2/π), as the standard's theory has it, to 1e-6 as well
    assert value == pytest.approx(1e3 / V * amp * gain_ma * abs(h) * 2 / np.pi, rel=1e-6)


def test_transitions_equal_a_matrix_exponential_loop_on_irregular_spacing():
    """The modal scan equals the plain per-interval recursion (Van Loan's augmented exponential)."""
    rng = np.random.default_rng(4)
    x = np.sort(np.concatenate([[0.0], rng.uniform(0, 200, 800), [200.0]]))
    y = np.cumsum(rng.normal(0, 1e-3, x.size))
    a, b, c = golden_car_matrices()
    v = GOLDEN_CAR["speed"]
    yy = y - y[0]
    s0 = np.interp(11.0, x, yy) / 11.0
    state = np.array([0.0, s0 * v, 0.0, s0 * v])
    ref = [c @ state]
    for i in range(x.size - 1):
        h = (x[i + 1] - x[i]) / v
        m = np.zeros((6, 6))
        m[:4, :4], m[:4, 4], m[4, 5] = a, b, 1.0
        e = scipy.linalg.expm(m * h)
        state = e[:4, :4] @ state + e[:4, 4] * yy[i] + e[:4, 5] * (yy[i + 1] - yy[i]) / h
        ref.append(c @ state)
    u = _relative_velocity(x, y)
    np.testing.assert_allclose(u, ref, rtol=0, atol=1e-10 * np.max(np.abs(ref)))


def test_regular_and_irregular_sampling_of_a_smooth_profile_agree():
    def profile(x):
        return sum(
            a * np.sin(2 * np.pi * x / lw + ph)
            for a, lw, ph in (
                (3e-3, 40.0, 0.3),
                (1e-3, 9.0, 1.0),
                (4e-4, 3.1, 2.0),
                (2e-4, 1.7, 0.5),
            )
        )

    # the standard's 10-point average at 25 mm spans 250 mm; the irregular profile (25 mm ± 60 %)
    # is averaged over 250 mm of its piecewise-linear form: they differ by (π h/L)²/2 at most
    x_reg = np.arange(0.0, 1000.0 + 1e-9, 0.025)
    rng = np.random.default_rng(0)
    x_irr = np.concatenate([[0.0], np.cumsum(rng.uniform(0.01, 0.04, 50000))])
    x_irr = x_irr[x_irr <= 1000.0]
    r_reg = iri(x_reg, profile(x_reg), segment_length=100.0)
    r_irr = iri(x_irr, profile(x_irr), segment_length=100.0)
    assert r_reg.smoothed and r_irr.smoothed
    assert r_irr.iri == pytest.approx(r_reg.iri, rel=1e-3)
    for a, b in zip(r_reg.segments[1:-1], r_irr.segments[1:-1]):
        assert b[2] == pytest.approx(a[2], rel=1e-3)


def test_regular_profiles_get_the_standards_k_point_average():
    from suspension_tf.road.iri import _smoothed

    x = np.arange(0.0, 20.0, 0.05)
    y = np.random.default_rng(1).normal(size=x.size)
    xs, ys, applied = _smoothed(x, y, True)
    k = 5
    assert applied and xs[0] == pytest.approx(0.1) and ys.size == x.size - k + 1
    np.testing.assert_allclose(ys, [y[i : i + k].mean() for i in range(ys.size)], rtol=1e-12)
    _, _, applied = _smoothed(np.arange(0.0, 20.0, 0.25), np.zeros(80), True)
    assert not applied  # no smoothing at 0.25 m and coarser


@pytest.mark.parametrize("spacing", [0.25, 0.1, 0.05])
def test_spectral_iri_matches_long_realisations(spacing):
    """The spectrum of the sampled road (folded, k-point averaged, interpolated) predicts the
    IRI of its realisations; at 0.1 m the standard averages 3 points (0.25/0.1 rounded up)."""
    g0, band = 256e-6, (0.011, 2.83)

    def psd(n):
        return g0 * (n / 0.1) ** -2.0

    expected = spectral_iri(psd, band=band, spacing=spacing)
    values = [synthetic_profile(g0, 2000.0, spacing=spacing, band=band, seed=s).iri().iri
              for s in range(16)]  # fmt: skip
    mean, se = np.mean(values), np.std(values, ddof=1) / np.sqrt(len(values))
    assert abs(mean - expected) < 3 * se, (mean, se, expected)
    assert se / mean < 0.02  # a real check: the realisations pin it to a few per cent
    if spacing == 0.05:  # fine sampling: the continuous road's IRI, with the 250 mm average
        assert spectral_iri(psd, band=band) == pytest.approx(expected, rel=2e-3)


def test_segments_carry_the_state_and_cover_the_profile():
    p = synthetic_profile(256e-6, 1050.0, spacing=0.25, seed=9)
    r = p.iri(segment_length=100.0)
    starts = [s[0] for s in r.segments]
    assert starts == pytest.approx([100.0 * i for i in range(11)])
    assert r.segments[-1][1] == pytest.approx(p.length)
    # the whole profile's IRI is the length-weighted mean of its segments'
    lengths = np.array([e - s for s, e, _ in r.segments])
    assert r.iri == pytest.approx(np.sum(lengths * [v for *_, v in r.segments]) / lengths.sum(),
                                  rel=1e-3)  # fmt: skip


@pytest.mark.parametrize(
    "x, y, kwargs, needle",
    [
        (np.arange(0, 10, 0.25), np.zeros(40), {}, "longer than 11 m"),
        (np.arange(0, 50, 0.25), np.zeros(200), {"segment_length": 0.0}, "segment_length"),
        ([0.0, 1.0, 1.0], [0.0, 0.0, 0.0], {}, "duplicate distance at sample 2"),
        ([0.0, 2.0, 1.0], [0.0, 0.0, 0.0], {}, "decreasing"),
        ([0.0, 1.0, 2.0], [0.0, np.nan, 0.0], {}, "elevation must be finite"),
    ],
)
def test_iri_rejects_bad_profiles(x, y, kwargs, needle):
    with pytest.raises(ParameterError, match=needle):
        iri(x, y, **kwargs)
