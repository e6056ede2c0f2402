import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings

from suspension_tf import DimensionlessParameters, ParameterError, QuarterCar, transfer_polynomials
from suspension_tf.linear.quarter_car import DISPLACEMENT_OUTPUTS, RESPONSES

from .strategies import quarter_cars


def test_eq25_derived_from_eq24_with_sympy():
    """Solve Eq. 24 in the Laplace domain and compare with the paper's Eq. 25 (re-derivation)."""
    s, m1, m2, kt, k, lam, zr = sp.symbols("s m1 m2 kt k lam Zr", positive=True)
    zu, zs = sp.symbols("Zu Zs")
    sol = sp.solve(
        [
            m1 * s**2 * zu + lam * s * (zu - zs) + kt * zu + k * (zu - zs) - kt * zr,
            m2 * s**2 * zs - lam * s * (zu - zs) - k * (zu - zs),
        ],
        [zu, zs],
    )
    xi, g, mu, wt = sp.symbols("xi gamma mu omega_t", positive=True)
    # m1 = 1 loses no generality: the transfer functions depend on ratios only
    phys = {m1: 1, m2: mu, kt: wt**2, k: mu * g**2 * wt**2, lam: 2 * xi * mu * g * wt}
    d = s**4 + 2 * g * xi * wt * (1 + mu) * s**3 + (1 + g**2 + mu * g**2) * wt**2 * s**2
    d += 2 * g * xi * wt**3 * s + g**2 * wt**4
    hzu = sp.simplify((sol[zu] / zr).subs(phys))
    hzs = sp.simplify((sol[zs] / zr).subs(phys))
    paper = {
        "Hz1": (s**4 + 2 * g * xi * wt * (1 + mu) * s**3 + g**2 * wt**2 * (1 + mu) * s**2) / d,
        "Hzu": wt**2 * (s**2 + 2 * g * xi * wt * s + g**2 * wt**2) / d,
        "Hz2": wt**2 * s**2 / d,
        "Hzs": g * wt**3 * (2 * xi * s + g * wt) / d,
    }
    assert sp.simplify(1 - hzu - paper["Hz1"]) == 0
    assert sp.simplify(hzu - paper["Hzu"]) == 0
    assert sp.simplify(hzu - hzs - paper["Hz2"]) == 0
    assert sp.simplify(hzs - paper["Hzs"]) == 0
    # Eq. 26: P/G = kt z1 / ((m1 + m2) g) = ωt² H_z1 / ((1 + μ) g)
    grav = sp.Symbol("g", positive=True)
    load = (kt * (1 - sol[zu] / zr) / ((m1 + m2) * grav)).subs(phys)
    assert sp.simplify(load - wt**2 * paper["Hz1"] / ((1 + mu) * grav)) == 0
    # the package's polynomials and transfer functions are these, at numeric points
    derived = {
        "tire_deflection": 1 - hzu, "unsprung_displacement": hzu, "sprung_displacement": hzs,
        "suspension_deflection": hzu - hzs, "suspension_velocity": s * (hzu - hzs),
        "body_acceleration": s**2 * hzs, "relative_dynamic_load": load,
    }  # fmt: skip
    for xi_, g_, mu_, wt_ in ((0.3, 0.2, 5.0, 60.0), (0.77, 0.41, 12.0, 33.0)):
        vals = {xi: xi_, g: g_, mu: mu_, wt: wt_, grav: 9.80665}
        polys = transfer_polynomials(DimensionlessParameters(xi_, g_, mu_, wt_), 9.80665)
        tfs = QuarterCar.from_dimensionless(xi_, g_, mu_, wt_).transfer_functions()
        for s_num in (0.7j, 3.1 + 20j, 140j):
            for name, expr in derived.items():
                ref = complex(expr.subs(vals).subs(s, s_num))
                mine = np.polyval(polys[name], s_num) / np.polyval(polys["denominator"], s_num)
                assert mine == pytest.approx(ref, rel=1e-12), name
                assert complex(tfs[name](s_num)) == pytest.approx(ref, rel=1e-12), name


def _freq_response(sys, f):
    return np.array([sys(2j * math.pi * fi) for fi in f])[:, :, 0]


@settings(max_examples=40)
@given(quarter_cars())
def test_state_space_forms_and_transfer_functions_agree(car):
    f = np.logspace(-1.5, 2, 25)
    disp = car.state_space("road_displacement")
    vel = car.state_space("road_velocity")
    tfs = car.transfer_functions()
    hd = _freq_response(disp, f)
    hv = _freq_response(vel, f)
    s = 2j * math.pi * f
    for i, name in enumerate(RESPONSES):
        h_tf = np.array([complex(tfs[name](si)) for si in s])
        assert np.allclose(hd[:, i], h_tf, rtol=1e-8, atol=0)
        # from velocity: H_v = H_d / s
        assert np.allclose(hv[:, i] * s, h_tf, rtol=1e-8, atol=0)
    for j, name in enumerate(DISPLACEMENT_OUTPUTS):
        h_tf = np.array([complex(tfs[name](si)) for si in s])
        assert np.allclose(hd[:, len(RESPONSES) + j], h_tf, rtol=1e-8, atol=0)


@given(quarter_cars())
def test_dimensionless_round_trip(car):
    p = car.dimensionless
    back = QuarterCar.from_dimensionless(
        p.damping_ratio,
        p.frequency_ratio,
        p.mass_ratio,
        p.tire_frequency,
        unsprung_mass=car.unsprung_mass,
    )
    for field in ("sprung_mass", "unsprung_mass", "tire_stiffness", "stiffness", "damping"):
        assert getattr(back, field) == pytest.approx(getattr(car, field), rel=1e-12)


def test_dimensionless_definitions():
    car = QuarterCar(
        sprung_mass=3250.0,
        unsprung_mass=650.0,
        tire_stiffness=7.8e5,
        stiffness=2.7e5,
        damping=3.0e4,
    )
    p = car.dimensionless
    w0 = math.sqrt(2.7e5 / 3250)
    assert p.mass_ratio == 5.0
    assert p.tire_frequency == pytest.approx(math.sqrt(1200.0))
    assert p.frequency_ratio == pytest.approx(w0 / math.sqrt(1200.0))
    assert p.damping_ratio == pytest.approx(3.0e4 / (2 * 3250 * w0))
    assert p.body_frequency == pytest.approx(w0)


def test_named_signals():
    sys = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0).state_space()
    assert sys.input_labels == ["road_displacement"]
    assert sys.output_labels == list(RESPONSES + DISPLACEMENT_OUTPUTS)
    assert sys.state_labels[0] == "unsprung_displacement"
    # the body follows a static road offset: zs/zr -> 1, deflections -> 0
    dc = sys(0.0)[:, 0]
    assert dc[RESPONSES.index("suspension_deflection")] == pytest.approx(0.0, abs=1e-12)
    assert dc[len(RESPONSES) + 1] == pytest.approx(1.0)


def test_transfer_polynomials_denominator_is_hurwitz():
    p = DimensionlessParameters(0.3, 0.2, 5.0, 60.0)
    den = transfer_polynomials(p)["denominator"]
    assert np.all(np.roots(den).real < 0)


def test_bad_quarter_car():
    with pytest.raises(ParameterError, match="damping"):
        QuarterCar(
            sprung_mass=1.0, unsprung_mass=1.0, tire_stiffness=1.0, stiffness=1.0, damping=0.0
        )
    with pytest.raises(ParameterError, match="frequency_ratio"):
        QuarterCar.from_dimensionless(0.3, -0.2, 5.0, 60.0)
    with pytest.raises(ParameterError, match="input"):
        QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0).state_space("road_acceleration")
