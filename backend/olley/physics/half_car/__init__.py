"""Half car, 4 dof: body bounce and pitch, front and rear wheel hop.

The side view of Wong's 7-dof vehicle model (Wong Fig 7.3): the pitch-bounce body of Wong Fig 7.7
on two quarter-car axles. It links the quarter car (one axle) and the pitch-bounce model (rigid
tires, no unsprung mass) of the lecture, and adds the wheelbase delay L/V between the front and
rear road inputs (slide "wheelbase filtering", Gillespie Fig 5.29).

Coordinates (lecture slide "Equation of system dynamics"): z is the bounce of the CG, up positive;
θ is the pitch, such that a body point at x (positive towards the front) moves z − x θ, hence the
front suspension deflection z − l_f θ − z_wf and the rear z + l_r θ − z_wr. z_wf and z_wr are the
wheel (unsprung mass) displacements, up positive. All coordinates are deviations from the static
equilibrium on a flat road, so gravity does not appear in the equations of motion.

References
----------
MECA0525 "Comfort and road holding", slides "Quarter car model", "Pitch and bounce" (equation of
system dynamics) and "wheelbase filtering".
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, Fig 7.3 (7-dof vehicle model),
Fig 7.7 (2-dof pitch-bounce model).
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, Fig 5.29 (wheelbase filtering),
Fig 5.35 (vehicle passing over a bump).

Modules
-------
model        axles, body, matrices and state space (one design or many), static axle loads
equivalents  the effective ride rate, the pitch-bounce body and the quarter car of each axle
modes        the four modes named by energy share
response     the frequency response with the wheelbase delay
"""

from olley.physics.half_car.equivalents import (
    HalfCarEquivalents,
    effective_ride_rate_n_per_m,
    half_car_equivalents,
    pitch_bounce_equivalent,
    quarter_car_of_axle,
)
from olley.physics.half_car.model import (
    HALF_CAR_FIELDS,
    HALF_CAR_MATRIX_NAMES,
    INPUT_NAMES,
    OUTPUT_NAMES,
    STATE_NAMES,
    Axle,
    AxleName,
    HalfCar,
    HalfCarMatrices,
    HalfCarModeCharacter,
    check_suspension_fields,
    half_car_arrays,
    half_car_matrices,
    half_car_matrices_batch,
    half_car_state_space,
    half_car_state_space_batch,
    static_axle_loads_batch_n,
    static_axle_loads_n,
)
from olley.physics.half_car.modes import (
    HalfCarMode,
    HalfCarModes,
    half_car_modes,
)
from olley.physics.half_car.response import (
    HalfCarResponse,
    half_car_magnitudes,
    half_car_response,
)

__all__ = [
    "HALF_CAR_FIELDS",
    "HALF_CAR_MATRIX_NAMES",
    "INPUT_NAMES",
    "OUTPUT_NAMES",
    "STATE_NAMES",
    "Axle",
    "AxleName",
    "HalfCar",
    "HalfCarEquivalents",
    "HalfCarMatrices",
    "HalfCarMode",
    "HalfCarModeCharacter",
    "HalfCarModes",
    "HalfCarResponse",
    "check_suspension_fields",
    "effective_ride_rate_n_per_m",
    "half_car_arrays",
    "half_car_equivalents",
    "half_car_magnitudes",
    "half_car_matrices",
    "half_car_matrices_batch",
    "half_car_modes",
    "half_car_response",
    "half_car_state_space",
    "half_car_state_space_batch",
    "pitch_bounce_equivalent",
    "quarter_car_of_axle",
    "static_axle_loads_batch_n",
    "static_axle_loads_n",
]
