"""Full car, 7 dof: body bounce, pitch and roll, and four wheel hops.

Wong's 7-dof vehicle model (Wong Fig 7.3): the body on four corners, each a quarter car's
suspension (spring, damper) and tire, with an anti-roll bar per axle. The half car
(:mod:`olley.physics.half_car`) is its side view; the full car adds the roll of the body, the
tracks and the bars, so the roll frequency that Olley's fourth rule compares with the pitch and
bounce frequencies is computed from what a designer sets, and one wheel's bump can be followed.

Coordinates: z is the bounce of the CG, up positive; θ the pitch, as in the half car (a body point
at x, positive towards the front, moves z − x θ); φ the roll, positive when the left side rises (a
body point at y, positive to the left, moves + y φ). So the body point at (x, y) moves
z − x θ + y φ. The corners are front left (l_f, +t_f/2), front right (l_f, −t_f/2), rear left
(−l_r, +t_r/2) and rear right (−l_r, −t_r/2); z_w is each wheel's displacement, up positive, and
z_0 the road under it. All are deviations from the static equilibrium on a flat road.

Each axle's values are those of one wheel (where the half car's axles hold both wheels): the wheel
rate at the wheel, its damper, its unsprung mass and tire. The anti-roll bar of an axle resists
the body's roll relative to that axle with a moment K_arb per radian; between the left and right
suspension deflections d_L, d_R it stores ½ (K_arb/t²)(d_L − d_R)², a rate K_arb/t² on their
difference.

References
----------
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., 2001, §7.2 and Fig 7.3 (the 7-dof vehicle
model). T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, ch. 8 "Roll moment
distribution" (roll stiffness K_φ = k t²/2 + K_arb per axle; the front share of the roll
stiffness). W. F. Milliken & D. L. Milliken, *Race Car Vehicle Dynamics*, 1995, ch. 16 (ride and
roll rates, anti-roll bars as a rate on the left-right difference). Lecture MECA0525, "Pitch and
bounce" and Olley's rules (rule 4: the roll frequency close to the pitch and bounce frequencies).

Modules
-------
model        the parameters, matrices, state space, corner outputs, roll stiffness, static loads
modes        the modes by energy share, and the half car and quarter cars it is equivalent to
response     the frequency response to the road under one or both tracks
random_road  the random response on two parallel tracks (identical, independent, isotropic)
"""

from olley.physics.full_car.model import (
    CORNERS,
    MODE_NAMES,
    STATE_NAMES,
    FullCar,
    FullCarAxle,
    FullCarMatrices,
    corner_outputs,
    full_car_matrices,
    full_car_state_space,
    roll_stiffness_n_m_per_rad,
    static_corner_loads_n,
)
from olley.physics.full_car.modes import (
    FullCarEquivalents,
    FullCarMode,
    FullCarModes,
    full_car_equivalents,
    full_car_modes,
)
from olley.physics.full_car.random_road import (
    FullCarRandomResponse,
    IsotropicRoadError,
    full_car_random_response,
    isotropic_coherency,
)
from olley.physics.full_car.response import (
    FullCarResponse,
    InputKind,
    full_car_magnitudes,
    full_car_response,
)

__all__ = [
    "CORNERS",
    "MODE_NAMES",
    "STATE_NAMES",
    "FullCar",
    "FullCarAxle",
    "FullCarEquivalents",
    "FullCarMatrices",
    "FullCarMode",
    "FullCarModes",
    "FullCarRandomResponse",
    "FullCarResponse",
    "InputKind",
    "IsotropicRoadError",
    "corner_outputs",
    "full_car_equivalents",
    "full_car_magnitudes",
    "full_car_matrices",
    "full_car_modes",
    "full_car_random_response",
    "full_car_response",
    "full_car_state_space",
    "isotropic_coherency",
    "roll_stiffness_n_m_per_rad",
    "static_corner_loads_n",
]
