"""Random response of the quarter car and the half car to a road PSD at constant speed.

A linear model with frequency response H(f) per metre of road, driven at speed V over a road of
spatial PSD S(n), responds with the PSD |H(f)|² S(f), S(f) = S(n = f/V)/V. Integrating over the
band gives the mean squares; the tire load is Gaussian (linear model, Gaussian road), so the
probability that the dynamic load falls below minus the static load (the tire leaves the
ground) follows from its r.m.s. value.

References
----------
- Lecture MECA0525, "Road profile" (S(f) = S(n)/V; "for linear models the considered loading
  can be used as input for the frequency analysis") and "Comfort and road holding".
- Wong, Theory of Ground Vehicles, §7.1–7.2 (response PSD = |H|² × input PSD, Fig 7.14).
- Newland, An Introduction to Random Vibrations, Spectral and Wavelet Analysis, ch. 7
  (S_y = |H|² S_x; correlated inputs with a delay: S_y = |H_f + H_r e^{−jωL/V}|² S_x).

Modules
-------
quarter_car_random  the quarter car: one design's PSDs and figures, many designs' figures
half_car_random     the half car (rear input delayed by L/V): the same for its seat and axles
ride_limiting       the speed at which the absorbed power reaches 6 W
band_integrals      exact band integrals of |H|² S over a road PSD, in chunks of designs
common              undamped-mode refusal, Gaussian lift-off probability, checks of the inputs
"""

from olley.physics.random_response.band_integrals import (
    CHUNK_DESIGNS,
    EXACT_EXPONENTS,
    QUADRATURE_LOG_POINTS,
    QUADRATURE_POINTS_PER_POLE,
    REFINEMENT_REACH,
)
from olley.physics.random_response.common import (
    DEFAULT_POINTS,
    UNDAMPED_DAMPING_RATIO,
    UndampedModeError,
    lift_off_probability,
)
from olley.physics.random_response.half_car_random import (
    AxleRandomFigures,
    AxleRandomResponse,
    HalfCarRandomFigures,
    HalfCarRandomResponse,
    half_car_random_figures,
    half_car_random_response,
)
from olley.physics.random_response.quarter_car_random import (
    QuarterCarRandomFigures,
    QuarterCarRandomResponse,
    quarter_car_random_figures,
    quarter_car_random_response,
)
from olley.physics.random_response.ride_limiting import (
    RIDE_LIMITING_GRID_POINTS_PER_DECADE,
    RIDE_LIMITING_SPEED_FLOOR_M_S,
    RIDE_LIMITING_SPEED_RANGE_M_S,
    RIDE_LIMITING_SPEED_RTOL,
    RideLimitingCase,
    RideLimitingSpeed,
    absorbed_power_at_speed_w,
    absorbed_power_at_speeds_w,
    ride_limiting_speed,
)

__all__ = [
    "CHUNK_DESIGNS",
    "DEFAULT_POINTS",
    "EXACT_EXPONENTS",
    "QUADRATURE_LOG_POINTS",
    "QUADRATURE_POINTS_PER_POLE",
    "REFINEMENT_REACH",
    "RIDE_LIMITING_GRID_POINTS_PER_DECADE",
    "RIDE_LIMITING_SPEED_FLOOR_M_S",
    "RIDE_LIMITING_SPEED_RANGE_M_S",
    "RIDE_LIMITING_SPEED_RTOL",
    "UNDAMPED_DAMPING_RATIO",
    "AxleRandomFigures",
    "AxleRandomResponse",
    "HalfCarRandomFigures",
    "HalfCarRandomResponse",
    "QuarterCarRandomFigures",
    "QuarterCarRandomResponse",
    "RideLimitingCase",
    "RideLimitingSpeed",
    "UndampedModeError",
    "absorbed_power_at_speed_w",
    "absorbed_power_at_speeds_w",
    "half_car_random_figures",
    "half_car_random_response",
    "lift_off_probability",
    "quarter_car_random_figures",
    "quarter_car_random_response",
    "ride_limiting_speed",
]
