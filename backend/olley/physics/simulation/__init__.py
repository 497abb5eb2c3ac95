"""Exact time-domain response of the half car driving over a road.

The front wheel is at x_f(t) = x_start + V t and the rear wheel at x_f(t) − L, so the rear wheel
sees the front road delayed by L/V (lecture slide "wheelbase filtering"; the bump response of
Gillespie Fig 5.35).

The values returned at the sample times t_k = k h are those of the continuous road, whatever the
time step h:

- A bump, pothole, step or sine is a few analytic pieces (:func:`olley.physics.roads.road_pieces`).
  On each piece the road under a wheel is c0 + c1 τ + cc cos ωτ + cs sin ωτ, the output of a small
  linear generator; the car and the generator are integrated together by one block matrix
  exponential per piece, and a time step in which a piece begins or ends is split there. Nothing
  is sampled, so a bump shorter than a time step, or a sine whose wavelength is a multiple of
  V h, still drives the car.
- A sampled (or random) profile is linear between its own samples. It is integrated with a
  first-order hold on an inner grid fine enough that each wheel meets every profile interval.

Between the samples the state is also known on an inner grid (at least 8 points per period of
the fastest mode and of the road) and at every piece boundary, with the time derivatives of the
outputs; the extremes of each signal and the lift-off of each tire are found there, between grid
points by a cubic Hermite interpolant. So the peaks do not depend on h either.

References
----------
MECA0525 "Comfort and road holding", slides "Pitch and bounce" (vehicle passing over a road bump)
and "wheelbase filtering".
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, Fig 5.29 and Fig 5.35.
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, Fig 7.3 and Fig 7.7.
C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans. Automatic
Control 23(3), 1978, 395-404 (the block exponential, here with the road generator in the block).
G. F. Franklin, J. D. Powell, M. Workman, *Digital Control of Dynamic Systems*, 3rd ed., 1998
(exact discretisation with an input produced by an exogenous linear system).

Modules
-------
half_car_simulation  :func:`simulate_half_car` and its result
full_car_simulation  :func:`simulate_full_car` and its result, the tracks' road inputs
engine               the checks, the inner grid and the run shared by both cars
stepping             first-order hold, the blocked recursion x_{k+1} = Φ x_k + f_k, run data
analytic_road        exact stepping over the pieces of a bump, pothole, step or sine
sampled_road         exact stepping over a sampled profile and its kinks
extremes             extremes and lift-off between the samples (cubic Hermite search)
"""

from olley_shared.vocabulary import MAX_SIMULATION_SAMPLES

from olley.physics.simulation.engine import MAX_INNER_STEPS
from olley.physics.simulation.extremes import SignalExtremes
from olley.physics.simulation.full_car_simulation import (
    TRACK_INPUTS,
    FullCarSimulation,
    simulate_full_car,
)
from olley.physics.simulation.half_car_simulation import (
    SIGNAL_NAMES,
    HalfCarSimulation,
    simulate_half_car,
)
from olley.physics.simulation.stepping import first_order_hold_matrices

__all__ = [
    "MAX_INNER_STEPS",
    "MAX_SIMULATION_SAMPLES",
    "SIGNAL_NAMES",
    "TRACK_INPUTS",
    "FullCarSimulation",
    "HalfCarSimulation",
    "SignalExtremes",
    "first_order_hold_matrices",
    "simulate_full_car",
    "simulate_half_car",
]
