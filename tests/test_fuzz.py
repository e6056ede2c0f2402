"""Fuzz the public API: every input gives a finite result or a SuspensionTFError, nothing else
(no NaN, no inf, no stray ValueError from numpy or scipy)."""

import math
import warnings

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import suspension_tf as sttf

WILD = st.one_of(
    st.floats(-24.0, 24.0).map(lambda e: 10.0**e),  # log-uniform over 48 decades
    st.sampled_from([0.0, -1.0, -1e-3, math.nan, math.inf, -math.inf, 1e308, 5e-324]),
    st.sampled_from([True, "20", None, [1.0, 2.0]]),
)
FIELDS = ("sprung_mass", "unsprung_mass", "tire_stiffness", "piston_area", "gas_volume",
          "polytropic_index", "hydraulic_damping", "friction_force", "gravity")  # fmt: skip


def _finite(value):
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return all(_finite(v) for v in value)
    if isinstance(value, (float, int, np.floating)) and not isinstance(value, bool):
        return math.isfinite(value)
    return True


@st.composite
def perturbed_paper(draw):
    """The paper's vehicle and road with one to three inputs replaced by wild values."""
    susp = dict(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                piston_area=0.0123, gas_volume=0.002, polytropic_index=1.4,
                hydraulic_damping=1.7e5, friction_force=0.0, gravity=9.80665)  # fmt: skip
    road = dict(roughness=256e-6, speed=20.0, cutoff=0.011)
    names = draw(st.lists(st.sampled_from((*FIELDS, *road)), min_size=1, max_size=3,
                          unique=True))  # fmt: skip
    for name in names:
        (susp if name in susp else road)[name] = draw(WILD)
    return susp, road, draw(st.sampled_from(["filtered", "white"])), draw(
        st.sampled_from(["taylor", "gaussian"]))  # fmt: skip


@settings(max_examples=1500, deadline=None)
@given(perturbed_paper())
def test_suspension_road_and_linearize_give_finite_results_or_our_errors(case):
    susp, road, model, spring = case
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sttf.SuspensionTFWarning)
        warnings.simplefilter("error", RuntimeWarning)  # a numpy overflow is a finding too
        try:
            s = sttf.HydropneumaticSuspension(**susp)
            r = sttf.ISO8608Road(model=model, **road)
            res = sttf.linearize(s, r, spring=spring)
        except sttf.SuspensionTFError:
            return
    values = res.as_dict()
    assert _finite(values), values
    assert all(v > 0 for v in res.rms.values())


@settings(max_examples=200, deadline=None)
@given(st.lists(perturbed_paper(), min_size=1, max_size=8))
def test_batch_marks_every_row_or_rejects_the_input(cases):
    cols = {name: [] for name in (*FIELDS, "roughness", "speed")}
    for susp, road, _, _ in cases:
        for name in FIELDS:
            cols[name].append(susp[name])
        cols["roughness"].append(road["roughness"])
        cols["speed"].append(road["speed"])
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            res = sttf.linearize_batch({k: np.asarray(v, dtype=object) if any(
                isinstance(x, (str, bool, list, type(None))) for x in v) else np.asarray(v)
                for k, v in cols.items()})  # fmt: skip
        except sttf.SuspensionTFError:
            return
    ok = res["converged"]
    for name in ("equivalent_damping", "equivalent_stiffness", "body_acceleration",
                 "weighted_body_acceleration"):  # fmt: skip
        assert np.all(np.isfinite(res[name][ok])) and np.all(np.isnan(res[name][~ok]))
    assert all(e == "" for e in res["error"][ok]) and all(e for e in res["error"][~ok])


@settings(max_examples=300, deadline=None)
@given(
    st.lists(WILD, min_size=5, max_size=5),
    st.sampled_from(["white", "filtered"]),
    st.sampled_from(["lyapunov", "james"]),
)
def test_quarter_car_rms_finite_or_our_errors(values, model, method):
    names = ("sprung_mass", "unsprung_mass", "tire_stiffness", "stiffness", "damping")
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            car = sttf.QuarterCar(**dict(zip(names, values)))
            out = sttf.batch_rms(sttf.ISO8608Road("C", model=model),
                                 **dict(zip(names, values)), weighted=True)  # fmt: skip
            ref = car.rms(sttf.ISO8608Road("C", model=model), method=method)
        except sttf.SuspensionTFError:
            return
    assert all(np.all(np.isfinite(v)) for v in out.values())
    assert _finite(ref)


@st.composite
def plausible_designs(draw):
    """A quarter car drawn over the test grid's span and beyond (passenger car to heavy
    truck, small and large gas volumes, asymmetric orifices, bump stops, either tire) on
    roads of classes A–E at 5–40 m/s."""

    def log_uniform(lo, hi):
        return draw(st.floats(math.log(lo), math.log(hi)).map(math.exp))

    m2 = log_uniform(250.0, 6000.0)
    kw = dict(sprung_mass=m2, unsprung_mass=m2 / log_uniform(4.0, 18.0),
              tire_stiffness=log_uniform(1.5e5, 2e6), piston_area=log_uniform(5e-4, 2e-2),
              gas_volume=log_uniform(1e-4, 8e-3),
              friction_force=draw(st.sampled_from([0.0, log_uniform(10.0, 1500.0)])),
              tire_contact=draw(st.sampled_from(["bilateral", "unilateral"])))  # fmt: skip
    orifice = log_uniform(5e3, 5e5)
    if draw(st.booleans()):
        kw.update(compression_damping=orifice, rebound_damping=orifice * log_uniform(1.0, 4.0))
    else:
        kw["hydraulic_damping"] = orifice
    if draw(st.booleans()):
        kw.update(bump_stop_compression=log_uniform(0.01, 0.1),
                  bump_stop_extension=log_uniform(0.01, 0.1),
                  bump_stop_stiffness=log_uniform(1e5, 5e6))  # fmt: skip
    road = sttf.ISO8608Road(draw(st.sampled_from("ABCDE")), speed=log_uniform(5.0, 40.0))
    return sttf.HydropneumaticSuspension(**kw), road


@settings(max_examples=150, deadline=None)
@given(plausible_designs())
def test_the_derived_closure_gives_finite_results_or_our_errors(design):
    """closure="non-gaussian" on plausible designs: finite, positive RMS values, or one of
    the package's errors with a message (a ConvergenceError of the series, an exhausted gas
    volume of its reference), never a stray exception from numpy or scipy."""
    s, road = design
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sttf.SuspensionTFWarning)
        warnings.simplefilter("error", RuntimeWarning)
        try:
            res = sttf.linearize(s, road, closure="non-gaussian")
        except sttf.SuspensionTFError as err:
            assert str(err)
            return
    assert _finite(res.as_dict())
    assert all(v > 0 for v in res.rms.values()) and math.isfinite(res.mean_deflection)
