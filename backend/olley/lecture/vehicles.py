"""The lecture's two example vehicles, as the physics core's dataclasses.

The values are the shared presets' (:data:`olley_shared.schemas.quarter_car.LECTURE_QUARTER_CAR`,
:data:`olley_shared.schemas.pitch_bounce.LECTURE_PITCH_BOUNCE`,
:data:`olley_shared.schemas.half_car.LECTURE_HALF_CAR`), read through the shared schemas so that
they are validated once and converted by the API's own conversions (:mod:`olley.api.convert`).

References
----------
Lecture MECA0525 "Comfort and road holding": the quarter-car exercise (m_s = 1814 kg,
m_us = 181 kg, k_s = 88 kN/m, k_tr = 704 kN/m, "COMBINED") and the pitch-bounce exercise
(m_s = 2120 kg, r_y = 1.33 m, l_f = 1.267 m, l_r = 1.548 m, k_f = 35 kN/m, k_r = 38 kN/m).
"""

from __future__ import annotations

from dataclasses import replace

from olley_shared.schemas.half_car import LECTURE_HALF_CAR, HalfCarVehicle
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE
from olley_shared.schemas.pitch_bounce import PitchBounceVehicle as PitchBounceSchema
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR, QuarterCarVehicle

from olley.api import convert
from olley.physics.half_car.model import HalfCar
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar
from olley.physics.sdof import damping_for_ratio_n_s_per_m

QUARTER_CAR_DAMPING_RATIO = 0.3
"""Damping ratio given to the lecture's (undamped) quarter car for its response curves [-]: the
middle of the lecture's "ζ between 0.2 and 0.4", as the shared preset assumes."""


def lecture_quarter_car(damping_ratio: float = 0.0) -> QuarterCar:
    """The lecture's quarter car (1814/181 kg, 88/704 kN/m), with a damper of ratio ζ.

    Parameters
    ----------
    damping_ratio : float
        ζ [-] of the suspension damper, c = 2 ζ √(k_s m_s)
        (:func:`olley.physics.sdof.damping_for_ratio_n_s_per_m`); 0 is the lecture's undamped car.

    Returns
    -------
    QuarterCar
        The core's quarter car.

    References
    ----------
    Lecture MECA0525, quarter-car exercise ("COMBINED" values of Wong's example).
    """
    car = convert.quarter_car(QuarterCarVehicle.model_validate(LECTURE_QUARTER_CAR))
    damping = damping_for_ratio_n_s_per_m(
        damping_ratio, car.spring_rate_n_per_m, car.sprung_mass_kg
    )
    return replace(car, damping_n_s_per_m=damping)


def lecture_pitch_bounce() -> PitchBounceVehicle:
    """The lecture's pitch-bounce exercise car (2120 kg, r_y 1.33 m, 35/38 kN/m).

    References
    ----------
    Lecture MECA0525, pitch-bounce exercise; Wong, *Theory of Ground Vehicles*, Fig 7.7.
    """
    return convert.pitch_bounce_vehicle(PitchBounceSchema.model_validate(LECTURE_PITCH_BOUNCE))


def lecture_half_car() -> HalfCar:
    """The pitch-bounce exercise car completed into a half car (the shared preset).

    Springs chosen so that spring and tire in series give the lecture's ride rates 35/38 kN/m;
    40 kg and 200 kN/m per wheel, dampers for ζ ≈ 0.3 (assumptions of the preset: the lecture's
    pitch-bounce model has no unsprung mass and no damping).

    References
    ----------
    Lecture MECA0525, pitch-bounce exercise and the bump of Gillespie Fig 5.35.
    """
    return convert.half_car(HalfCarVehicle.model_validate(LECTURE_HALF_CAR))
