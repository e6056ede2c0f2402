import math

import control
import numpy as np
import pytest
import scipy.integrate

from suspension_tf import ROAD_CLASSES, ISO8608Road, ParameterError

# ISO 8608's class table, Gd(n0) in 1e-6 m³ at n0 = 0.1 cycles/m (docs/reference.md):
# (lower bound, geometric mean, upper bound)
ISO_TABLE = {
    "A": (None, 16, 32), "B": (32, 64, 128), "C": (128, 256, 512), "D": (512, 1024, 2048),
    "E": (2048, 4096, 8192), "F": (8192, 16384, 32768), "G": (32768, 65536, 131072),
    "H": (131072, 262144, None),
}  # fmt: skip


def test_classes_geometric_means_and_bounds():
    assert list(ROAD_CLASSES) == list(ISO_TABLE)
    for c, (lo, mean, hi) in ISO_TABLE.items():
        assert ROAD_CLASSES[c] == pytest.approx(mean * 1e-6, rel=1e-15)
        if lo and hi:  # the value used is the geometric mean of the class's bounds
            assert ROAD_CLASSES[c] == pytest.approx(math.sqrt(lo * hi) * 1e-6, rel=1e-15)


def test_reference_spatial_frequency_is_isos_0_1_not_the_papers_0_01():
    """Errata E1: with n0 = 0.1 cycles/m, class C at 20 m/s has G(1 Hz) = Gd n0² v / f²
    = 256e-6 · 0.01 · 20 = 5.12e-5 m²/Hz (by hand); n0 = 0.01 would give 100 times less."""
    from suspension_tf import REFERENCE_SPATIAL_FREQUENCY

    assert REFERENCE_SPATIAL_FREQUENCY == 0.1
    road = ISO8608Road("C", speed=20.0, model="white")
    assert float(road.temporal_psd(1.0)) == pytest.approx(5.12e-5, rel=1e-14)
    # and the spatial PSD has its class value at n = n0, falling as n^-2
    assert float(road.spatial_psd(0.1)) == pytest.approx(256e-6, rel=1e-15)
    assert float(road.spatial_psd(0.2)) == pytest.approx(64e-6, rel=1e-15)


def test_angular_spatial_class_values():
    # Φ(Ω0 = 1 rad/m) = Gd(n0) n0² 2π ≈ Gd(n0)/16: A 1, B 4, C 16 (×1e-6 m³)
    for c, phi in (("A", 1.0), ("B", 4.0), ("C", 16.0)):
        g = ROAD_CLASSES[c] * 0.1**2 * 2 * math.pi
        assert g / 1e-6 == pytest.approx(phi, rel=0.01)


def test_white_temporal_psd_is_iso_line():
    road = ISO8608Road("C", speed=20.0, model="white")
    f = np.array([0.5, 1.0, 4.0])
    assert np.allclose(road.temporal_psd(f), 256e-6 * 0.1**2 * 20.0 / f**2, rtol=1e-15)
    # per rad/s is per Hz / 2π, and integrates to the same variance over a band
    lo, hi = 1.0, 10.0
    v_hz = scipy.integrate.quad(road.temporal_psd, lo, hi)[0]
    v_rad = scipy.integrate.quad(road.temporal_psd_angular, 2 * math.pi * lo, 2 * math.pi * hi)[0]
    assert v_rad == pytest.approx(v_hz, rel=1e-10)
    # the paper's S0 = 2π Gd n0² v: G(ω) = S0/ω² per rad/s
    w = 2 * math.pi * f
    assert np.allclose(road.temporal_psd_angular(w), road.paper_road_coefficient / w**2)


def test_filtered_variance_matches_integral():
    road = ISO8608Road("D", speed=15.0, cutoff=0.011)
    var = scipy.integrate.quad(road.temporal_psd, 0, np.inf, epsrel=1e-12)[0]
    assert var == pytest.approx(road.displacement_variance, rel=1e-9)
    var_n = scipy.integrate.quad(road.spatial_psd, 0, np.inf, epsrel=1e-12)[0]
    assert var_n == pytest.approx(road.displacement_variance, rel=1e-9)


@pytest.mark.parametrize("model", ["white", "filtered"])
def test_shaping_filter_reproduces_psd(model):
    """|H(jω)|² × (one-sided per-Hz level of unit-intensity noise, 2) = G(f)."""
    road = ISO8608Road("B", speed=25.0, model=model)
    sys = road.shaping_filter()
    f = np.logspace(-2, 2, 30)
    h = np.array([sys(2j * math.pi * fi) for fi in f])  # (n, 2 outputs, 1 input)
    g_disp = np.abs(h[:, 0, 0]) ** 2 * 2.0
    g_vel = np.abs(h[:, 1, 0]) ** 2 * 2.0
    assert np.allclose(g_disp, road.temporal_psd(f), rtol=1e-12)
    assert np.allclose(g_vel, road.velocity_psd(f), rtol=1e-12)
    assert sys.input_labels == ["white_noise"]


def test_intensity_is_half_the_one_sided_level():
    road = ISO8608Road("C", speed=20.0, model="white")
    assert road.velocity_intensity == pytest.approx(road.velocity_psd(3.0) / 2, rel=1e-15)
    # ISO one-sided: W = π S0
    assert road.velocity_intensity == pytest.approx(math.pi * road.paper_road_coefficient)


def test_paper_convention_doubles_levels():
    iso = ISO8608Road("C", model="white")
    pap = ISO8608Road("C", model="white", convention="paper")
    assert pap.temporal_psd(2.0) == pytest.approx(2 * iso.temporal_psd(2.0))
    assert pap.velocity_intensity == pytest.approx(2 * iso.velocity_intensity)
    # paper: intensity 2π S0 (S0/ω² read as a two-sided PSD)
    assert pap.velocity_intensity == pytest.approx(2 * math.pi * pap.paper_road_coefficient)


def test_velocity_filter_matrices_match_shaping_filter():
    road = ISO8608Road("C")
    a, b, c, d = road.velocity_filter_matrices()
    sys = road.shaping_filter()
    ref = control.ss(a, b, c, d)
    for f in (0.1, 1.0, 10.0):
        s = 2j * math.pi * f
        assert complex(ref(s)) == pytest.approx(complex(sys(s)[1, 0]), rel=1e-13)


def test_explicit_roughness_and_describe():
    road = ISO8608Road(roughness=1e-4, speed=10.0)
    assert road.road_class is None and road.roughness_coefficient == 1e-4
    assert "explicit roughness" in road.describe()
    assert "class C" in ISO8608Road().describe()
    assert ISO8608Road("c").road_class == "C"


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(road_class="Z"), "road_class must be one of"),
        (dict(road_class="C", roughness=1e-4), "not both"),
        (dict(roughness=-1.0), "roughness"),
        (dict(speed=0.0), "speed"),
        (dict(speed=math.nan), "speed"),
        (dict(cutoff=0.0), "cutoff"),
        (dict(model="pink"), "model"),
        (dict(convention="two-sided"), "convention"),
    ],
)
def test_bad_road(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        ISO8608Road(**kwargs)
