import math

import numpy as np
import pytest
import sympy as sp

from suspension_tf import HydropneumaticSuspension, ParameterError
from suspension_tf.model.suspension import PAPER_GAS_PRESSURE


def test_paper_values_with_masses_unswapped(paper):
    assert paper.sprung_mass == 3250.0 and paper.unsprung_mass == 650.0
    assert paper.tire_stiffness == 7.8e5
    assert paper.hydraulic_damping == 1.7e5 and paper.friction_force == 0.0


def test_static_pressure_follows_eq6_not_table2(paper):
    # Eq. 6: p0 A = m2 g
    assert paper.static_gas_pressure == pytest.approx(3250 * 9.80665 / 0.0123, rel=1e-15)
    assert paper.static_gas_pressure == pytest.approx(2.5912e6, rel=1e-4)
    # Table 2 prints 5 MPa: 5e6 / 2.59119e6 = 1.92962 (by hand)
    assert PAPER_GAS_PRESSURE == 5e6
    assert paper.paper_pressure_discrepancy == pytest.approx(1.92962, rel=1e-5)


def test_taylor_coefficients_match_sympy_series(paper):
    z = sp.symbols("z")
    n, w, a, v0 = sp.Rational(7, 5), sp.Symbol("W"), sp.Symbol("A"), sp.Symbol("V0")
    f = ((v0 / (v0 - a * z)) ** n - 1) * w
    series = sp.series(f, z, 0, 4).removeO()
    subs = {w: paper.sprung_mass * paper.gravity, a: paper.piston_area, v0: paper.gas_volume}
    expected = [float(series.coeff(z, j).subs(subs)) for j in (1, 2, 3)]
    assert np.allclose(paper.taylor_coefficients, expected, rtol=1e-14)
    # the paper's printed factors 1.4, 1.68 and 1.9 (rounded from 1.904)
    k1, k2, k3 = paper.taylor_coefficients
    base = paper.sprung_mass * paper.gravity
    assert k1 == pytest.approx(1.4 * base * paper.piston_area / paper.gas_volume, 1e-14)
    assert k2 == pytest.approx(1.68 * base * (paper.piston_area / paper.gas_volume) ** 2, 1e-14)
    assert k3 == pytest.approx(1.904 * base * (paper.piston_area / paper.gas_volume) ** 3, 1e-14)


def test_spring_force_and_stiffness(paper):
    z = np.linspace(-0.05, 0.05, 11)
    f = paper.spring_force(z)
    v = paper.gas_volume / (paper.gas_volume - paper.piston_area * z)
    assert np.allclose(f, (v**1.4 - 1) * paper.sprung_mass * paper.gravity, rtol=1e-14)
    h = 1e-6
    numeric = (paper.spring_force(z + h) - paper.spring_force(z - h)) / (2 * h)
    assert np.allclose(paper.spring_stiffness(z), numeric, rtol=1e-7)
    assert paper.spring_stiffness(0.0) == pytest.approx(paper.linear_stiffness, rel=1e-14)
    assert np.isinf(paper.spring_force(paper.gas_limit_deflection))
    assert np.isinf(paper.spring_stiffness(1.0))


def test_from_orifice_derives_r():
    """R from Eq. 2 solved by sympy (not the formula restated), evaluated at two orifices."""
    a, cd, ac, rho, v, dp = sp.symbols("A C_d A_c rho v Delta_p", positive=True)
    drop = sp.solve(sp.Eq(a * v, cd * ac * sp.sqrt(2 * dp / rho)), dp)[0]
    r_expr = sp.simplify(drop * a / v**2)  # the force Δp A is R v²
    kw = dict(
        sprung_mass=3250.0,
        unsprung_mass=650.0,
        tire_stiffness=7.8e5,
        piston_area=0.0123,
        gas_volume=0.002,
    )
    for area_c, density, coeff in ((2e-4, 880.0, 0.65), (7e-5, 850.0, 0.8)):
        s = HydropneumaticSuspension.from_orifice(orifice_area=area_c, oil_density=density,
                                                  flow_coefficient=coeff, **kw)  # fmt: skip
        ref = float(r_expr.subs({a: 0.0123, cd: coeff, ac: area_c, rho: density}))
        assert s.hydraulic_damping == pytest.approx(ref, rel=1e-14)
        assert s.orifice_area(density, coeff) == pytest.approx(area_c, rel=1e-14)
    with pytest.raises(ParameterError, match="flow_coefficient"):
        HydropneumaticSuspension.from_orifice(orifice_area=2e-4, flow_coefficient=1.5, **kw)
    with pytest.raises(ParameterError, match="orifice_area"):
        HydropneumaticSuspension.from_orifice(orifice_area=0.0, **kw)


@pytest.mark.parametrize(
    "field, value, match",
    [
        ("sprung_mass", 0.0, "sprung_mass"),
        ("unsprung_mass", -1.0, "unsprung_mass"),
        ("tire_stiffness", math.nan, "tire_stiffness"),
        ("piston_area", math.inf, "piston_area"),
        ("gas_volume", -0.002, "gas_volume"),
        ("polytropic_index", 1.0, "polytropic_index must be > 1"),
        ("polytropic_index", 0.9, "polytropic_index"),
        ("hydraulic_damping", -1.0, "hydraulic_damping"),
        ("friction_force", math.nan, "friction_force"),
        ("gravity", 0.0, "gravity"),
    ],
)
def test_bad_parameters_are_named(field, value, match):
    with pytest.raises(ParameterError, match=match):
        HydropneumaticSuspension.paper(**{field: value})


def test_undamped_is_rejected():
    with pytest.raises(ParameterError, match="both 0"):
        HydropneumaticSuspension.paper(hydraulic_damping=0.0, friction_force=0.0)


def test_frozen(paper):
    with pytest.raises(AttributeError):
        paper.sprung_mass = 1.0


def test_orifice_coefficient_derived_from_eq2():
    """A ż2 = Cd Ac sqrt(2 Δp / ρ)  =>  Δp A = (A/(Cd Ac))² ρ A / 2 · ż2²  (Eq. 5's R)."""
    a, cd, ac, rho, v, dp = sp.symbols("A C_d A_c rho v Delta_p", positive=True)
    sol = sp.solve(sp.Eq(a * v, cd * ac * sp.sqrt(2 * dp / rho)), dp)[0]
    r = (a / (cd * ac)) ** 2 * rho * a / 2
    assert sp.simplify(sol * a - r * v**2) == 0
