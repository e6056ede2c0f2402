"""Hypothesis strategies for valid quarter-car parameters, over the range of road vehicles."""

from hypothesis import strategies as st

from suspension_tf import QuarterCar

damping_ratio = st.floats(0.05, 1.5)
frequency_ratio = st.floats(0.05, 0.6)
mass_ratio = st.floats(2.0, 15.0)
tire_frequency = st.floats(30.0, 120.0)  # rad/s
unsprung_mass = st.floats(20.0, 1000.0)  # kg


@st.composite
def quarter_cars(draw):
    return QuarterCar.from_dimensionless(
        draw(damping_ratio),
        draw(frequency_ratio),
        draw(mass_ratio),
        draw(tire_frequency),
        unsprung_mass=draw(unsprung_mass),
    )
