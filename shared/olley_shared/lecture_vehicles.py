"""The lecture's example vehicles as plain dictionaries (no pydantic), in the schemas' field names.

The shared schemas re-export them under the same names (e.g.
:data:`olley_shared.schemas.half_car.LECTURE_HALF_CAR`) as their /docs examples; the physics-side
package :mod:`olley.vehicles` reads them here, so that it does not depend on the web stack.
Every value is a float in SI units; rates and masses of the half car's axles are axle totals,
those of the full car are per wheel.

References
----------
Lecture MECA0525 "Comfort and road holding": the quarter-car exercise (Wong's example, values
"COMBINED") and the pitch-bounce exercise (Wong, *Theory of Ground Vehicles*, Fig 7.7).
"""

from __future__ import annotations

from typing import TypedDict


class QuarterCarValues(TypedDict):
    """A quarter car's values (the fields of ``QuarterCarVehicle``)."""

    sprung_mass_kg: float
    unsprung_mass_kg: float
    spring_rate_n_per_m: float
    tire_rate_n_per_m: float
    damping_n_s_per_m: float
    tire_damping_n_s_per_m: float


class PitchBounceValues(TypedDict):
    """A pitch-bounce vehicle's values (the fields of ``PitchBounceVehicle``)."""

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front_ride_rate_n_per_m: float
    rear_ride_rate_n_per_m: float


class AxleValues(TypedDict):
    """A half car's axle, both wheels (the fields of ``Axle``)."""

    unsprung_mass_kg: float
    spring_rate_n_per_m: float
    damping_n_s_per_m: float
    tire_rate_n_per_m: float
    tire_damping_n_s_per_m: float


class HalfCarValues(TypedDict):
    """A half car's values (the fields of ``HalfCarVehicle``)."""

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front: AxleValues
    rear: AxleValues


class FullCarAxleValues(AxleValues):
    """A full car's axle, one wheel (the fields of ``FullCarAxle``)."""

    anti_roll_bar_rate_n_m_per_rad: float


class FullCarValues(TypedDict):
    """A full car's values (the fields of ``FullCarVehicle``)."""

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    roll_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front_track_m: float
    rear_track_m: float
    front: FullCarAxleValues
    rear: FullCarAxleValues


LECTURE_QUARTER_CAR: QuarterCarValues = {
    "sprung_mass_kg": 1814.0,
    "unsprung_mass_kg": 181.0,
    "spring_rate_n_per_m": 88_000.0,
    "tire_rate_n_per_m": 704_000.0,
    "damping_n_s_per_m": 0.0,
    "tire_damping_n_s_per_m": 0.0,
}
"""The lecture's quarter-car worked example (1.044 Hz body, 10.53 Hz wheel hop)."""

LECTURE_PITCH_BOUNCE: PitchBounceValues = {
    "sprung_mass_kg": 2120.0,
    "pitch_radius_of_gyration_m": 1.33,
    "front_axle_to_cg_m": 1.267,
    "rear_axle_to_cg_m": 1.548,
    "front_ride_rate_n_per_m": 35_000.0,
    "rear_ride_rate_n_per_m": 38_000.0,
}
"""The lecture's pitch-bounce worked example (0.89 Hz and 1.04 Hz; l0 −2.095 m and +0.844 m)."""

LECTURE_HALF_CAR: HalfCarValues = {
    "sprung_mass_kg": 2120.0,
    "pitch_radius_of_gyration_m": 1.33,
    "front_axle_to_cg_m": 1.267,
    "rear_axle_to_cg_m": 1.548,
    "front": {
        "unsprung_mass_kg": 80.0,
        "spring_rate_n_per_m": 38_356.0,
        "damping_n_s_per_m": 4_000.0,
        "tire_rate_n_per_m": 400_000.0,
        "tire_damping_n_s_per_m": 0.0,
    },
    "rear": {
        "unsprung_mass_kg": 80.0,
        "spring_rate_n_per_m": 41_989.0,
        "damping_n_s_per_m": 3_800.0,
        "tire_rate_n_per_m": 400_000.0,
        "tire_damping_n_s_per_m": 0.0,
    },
}
"""The lecture's pitch-bounce example completed into a half car (see the preset's sources):
springs chosen so that spring and tire in series give the lecture's ride rates 35/38 kN/m."""

LECTURE_FULL_CAR: FullCarValues = {
    "sprung_mass_kg": 1200.0,
    "pitch_radius_of_gyration_m": 1.2,
    "roll_radius_of_gyration_m": 0.55,
    "front_axle_to_cg_m": 1.15,
    "rear_axle_to_cg_m": 1.45,
    "front_track_m": 1.50,
    "rear_track_m": 1.48,
    "front": {
        "unsprung_mass_kg": 40.0,
        "spring_rate_n_per_m": 22_000.0,
        "damping_n_s_per_m": 1_500.0,
        "tire_rate_n_per_m": 200_000.0,
        "tire_damping_n_s_per_m": 0.0,
        "anti_roll_bar_rate_n_m_per_rad": 15_000.0,
    },
    "rear": {
        "unsprung_mass_kg": 38.0,
        "spring_rate_n_per_m": 26_000.0,
        "damping_n_s_per_m": 1_400.0,
        "tire_rate_n_per_m": 200_000.0,
        "tire_damping_n_s_per_m": 0.0,
        "anti_roll_bar_rate_n_m_per_rad": 5_000.0,
    },
}
"""A compact sedan's corners (per wheel), the example of /docs."""
