"""The lecture's two example vehicles, as the physics core's dataclasses.

The values are the shared presets' (:data:`olley_shared.schemas.quarter_car.LECTURE_QUARTER_CAR`,
:data:`olley_shared.schemas.pitch_bounce.LECTURE_PITCH_BOUNCE`,
:data:`olley_shared.schemas.half_car.LECTURE_HALF_CAR`), read through the shared schemas so that
they are validated once, the same way the API reads them.

References
----------
Lecture MECA0525 "Comfort and road holding": the quarter-car exercise (m_s = 1814 kg,
m_us = 181 kg, k_s = 88 kN/m, k_tr = 704 kN/m, "COMBINED") and the pitch-bounce exercise
(m_s = 2120 kg, r_y = 1.33 m, l_f = 1.267 m, l_r = 1.548 m, k_f = 35 kN/m, k_r = 38 kN/m).
"""

from __future__ import annotations

from olley_shared.schemas.half_car import LECTURE_HALF_CAR, HalfCarVehicle
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE
from olley_shared.schemas.pitch_bounce import PitchBounceVehicle as PitchBounceSchema
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR, QuarterCarVehicle

from olley.physics.half_car import Axle, HalfCar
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
    vehicle = QuarterCarVehicle.model_validate(LECTURE_QUARTER_CAR)
    damping = damping_for_ratio_n_s_per_m(
        damping_ratio, vehicle.spring_rate_n_per_m, vehicle.sprung_mass_kg
    )
    return QuarterCar(
        sprung_mass_kg=vehicle.sprung_mass_kg,
        unsprung_mass_kg=vehicle.unsprung_mass_kg,
        spring_rate_n_per_m=vehicle.spring_rate_n_per_m,
        tire_rate_n_per_m=vehicle.tire_rate_n_per_m,
        damping_n_s_per_m=damping,
        tire_damping_n_s_per_m=vehicle.tire_damping_n_s_per_m,
    )


def lecture_pitch_bounce() -> PitchBounceVehicle:
    """The lecture's pitch-bounce exercise car (2120 kg, r_y 1.33 m, 35/38 kN/m).

    References
    ----------
    Lecture MECA0525, pitch-bounce exercise; Wong, *Theory of Ground Vehicles*, Fig 7.7.
    """
    vehicle = PitchBounceSchema.model_validate(LECTURE_PITCH_BOUNCE)
    return PitchBounceVehicle(
        sprung_mass_kg=vehicle.sprung_mass_kg,
        pitch_radius_of_gyration_m=vehicle.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=vehicle.front_axle_to_cg_m,
        rear_axle_to_cg_m=vehicle.rear_axle_to_cg_m,
        front_ride_rate_n_per_m=vehicle.front_ride_rate_n_per_m,
        rear_ride_rate_n_per_m=vehicle.rear_ride_rate_n_per_m,
    )


def lecture_half_car() -> HalfCar:
    """The pitch-bounce exercise car completed into a half car (the shared preset).

    Springs chosen so that spring and tire in series give the lecture's ride rates 35/38 kN/m;
    40 kg and 200 kN/m per wheel, dampers for ζ ≈ 0.3 (assumptions of the preset: the lecture's
    pitch-bounce model has no unsprung mass and no damping).

    References
    ----------
    Lecture MECA0525, pitch-bounce exercise and the bump of Gillespie Fig 5.35.
    """
    vehicle = HalfCarVehicle.model_validate(LECTURE_HALF_CAR)
    front, rear = (
        Axle(
            unsprung_mass_kg=axle.unsprung_mass_kg,
            spring_rate_n_per_m=axle.spring_rate_n_per_m,
            damping_n_s_per_m=axle.damping_n_s_per_m,
            tire_rate_n_per_m=axle.tire_rate_n_per_m,
            tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m,
        )
        for axle in (vehicle.front, vehicle.rear)
    )
    return HalfCar(
        sprung_mass_kg=vehicle.sprung_mass_kg,
        pitch_radius_of_gyration_m=vehicle.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=vehicle.front_axle_to_cg_m,
        rear_axle_to_cg_m=vehicle.rear_axle_to_cg_m,
        front=front,
        rear=rear,
    )
