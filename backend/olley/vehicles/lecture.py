"""The lecture's two worked examples, as the physics core's objects and as presets.

The values are those of :mod:`olley_shared.lecture_vehicles` (plain dictionaries, which the
shared schemas re-export as their /docs examples), converted to floats here. The functions
:func:`lecture_quarter_car`, :func:`lecture_pitch_bounce` and :func:`lecture_half_car` give the
vehicles the ``olley lecture`` figures use; :func:`quarter_car_preset` and
:func:`pitch_bounce_preset` complete each example into a preset with the source of every value.

References
----------
Lecture MECA0525 "Comfort and road holding": the quarter-car exercise (m_s = 1814 kg,
m_us = 181 kg, k_s = 88 kN/m, k_tr = 704 kN/m, "COMBINED") and the pitch-bounce exercise
(m_s = 2120 kg, r_y = 1.33 m, l_f = 1.267 m, l_r = 1.548 m, k_f = 35 kN/m, k_r = 38 kN/m).
"""

from __future__ import annotations

from dataclasses import replace
from types import MappingProxyType

from olley_shared.lecture_vehicles import (
    LECTURE_HALF_CAR,
    LECTURE_PITCH_BOUNCE,
    LECTURE_QUARTER_CAR,
    AxleValues,
)

from olley.physics.half_car import Axle, HalfCar
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar
from olley.physics.sdof import damping_for_ratio_n_s_per_m
from olley.vehicles.preset import (
    DERIVED_SOURCES,
    LECTURE,
    NO_ROLL,
    Preset,
    front_corner,
    pitch_bounce_of,
)

QUARTER_CAR_DAMPING_RATIO = 0.3
"""Damping ratio given to the lecture's (undamped) quarter car for its response curves [-]: the
middle of the lecture's "ζ between 0.2 and 0.4", as the shared preset assumes."""


def _quarter_car(damping_n_s_per_m: float) -> QuarterCar:
    values = LECTURE_QUARTER_CAR
    return QuarterCar(
        sprung_mass_kg=float(values["sprung_mass_kg"]),
        unsprung_mass_kg=float(values["unsprung_mass_kg"]),
        spring_rate_n_per_m=float(values["spring_rate_n_per_m"]),
        tire_rate_n_per_m=float(values["tire_rate_n_per_m"]),
        damping_n_s_per_m=float(damping_n_s_per_m),
        tire_damping_n_s_per_m=float(values["tire_damping_n_s_per_m"]),
    )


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
    car = _quarter_car(LECTURE_QUARTER_CAR["damping_n_s_per_m"])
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
    values = LECTURE_PITCH_BOUNCE
    return PitchBounceVehicle(
        sprung_mass_kg=float(values["sprung_mass_kg"]),
        pitch_radius_of_gyration_m=float(values["pitch_radius_of_gyration_m"]),
        front_axle_to_cg_m=float(values["front_axle_to_cg_m"]),
        rear_axle_to_cg_m=float(values["rear_axle_to_cg_m"]),
        front_ride_rate_n_per_m=float(values["front_ride_rate_n_per_m"]),
        rear_ride_rate_n_per_m=float(values["rear_ride_rate_n_per_m"]),
    )


def _axle(values: AxleValues) -> Axle:
    return Axle(
        unsprung_mass_kg=float(values["unsprung_mass_kg"]),
        spring_rate_n_per_m=float(values["spring_rate_n_per_m"]),
        damping_n_s_per_m=float(values["damping_n_s_per_m"]),
        tire_rate_n_per_m=float(values["tire_rate_n_per_m"]),
        tire_damping_n_s_per_m=float(values["tire_damping_n_s_per_m"]),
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
    values = LECTURE_HALF_CAR
    return HalfCar(
        sprung_mass_kg=float(values["sprung_mass_kg"]),
        pitch_radius_of_gyration_m=float(values["pitch_radius_of_gyration_m"]),
        front_axle_to_cg_m=float(values["front_axle_to_cg_m"]),
        rear_axle_to_cg_m=float(values["rear_axle_to_cg_m"]),
        front=_axle(values["front"]),
        rear=_axle(values["rear"]),
    )


def _quarter_car_sources() -> dict[str, str]:
    example = f"{LECTURE}, quarter-car exercise (Wong's example, values 'COMBINED')"
    split = "Lecture value split evenly over the two axles (assumption: 50/50 car)"
    sources = {
        "quarter_car.sprung_mass_kg": f"{example}: m_s = 1814 kg (4000 lb).",
        "quarter_car.unsprung_mass_kg": f"{example}: m_us = 181 kg (400 lb).",
        "quarter_car.spring_rate_n_per_m": f"{example}: k_s = 88 kN/m (500 lb/in).",
        "quarter_car.tire_rate_n_per_m": f"{example}: k_tr = 704 kN/m (4000 lb/in).",
        "quarter_car.damping_n_s_per_m": "Assumption: the lecture's example is undamped; "
        "c = 2 ζ √(k_s m_s) with ζ = 0.3 (lecture: ζ between 0.2 and 0.4). The undamped "
        "frequencies 1.044 Hz and 10.53 Hz do not depend on it.",
        "quarter_car.tire_damping_n_s_per_m": "Lecture example: no tire damping.",
        "half_car.sprung_mass_kg": f"{example}: m_s = 1814 kg.",
        "half_car.pitch_radius_of_gyration_m": "Assumption: r_y = √(l_f l_r) = 1.35 m "
        "(dynamic index 1; the lecture gives no pitch inertia for this example).",
        "half_car.front_axle_to_cg_m": "Assumption: wheelbase 2.7 m, CG mid-wheelbase (the "
        "lecture gives no geometry for this example).",
        "half_car.rear_axle_to_cg_m": "Assumption: wheelbase 2.7 m, CG mid-wheelbase.",
    }
    for side in ("front", "rear"):
        sources |= {
            f"half_car.{side}.unsprung_mass_kg": f"{split}: 181/2 kg.",
            f"half_car.{side}.spring_rate_n_per_m": f"{split}: 88/2 kN/m.",
            f"half_car.{side}.damping_n_s_per_m": f"{split}: 7580/2 N·s/m (ζ = 0.3 assumed).",
            f"half_car.{side}.tire_rate_n_per_m": f"{split}: 704/2 kN/m.",
            f"half_car.{side}.tire_damping_n_s_per_m": "Lecture example: no tire damping.",
        }
    sources |= {k: v for k, v in DERIVED_SOURCES.items() if k.startswith("pitch_bounce.")}
    sources["roll_frequency_hz"] = NO_ROLL
    return sources


def quarter_car_preset() -> Preset:
    """The quarter-car exercise as a preset, extended to a half car.

    The lecture's values are "COMBINED": the whole car lumped onto one wheel. The half car splits
    them evenly over two axles (a 50/50 car, wheelbase 2.7 m, dynamic index 1), so each axle's
    quarter car has the same frequencies; the damper is c = 7580 N·s/m (ζ = 0.3, lecture: "ζ
    between 0.2 and 0.4").

    References
    ----------
    Lecture MECA0525, quarter-car exercise; Wong, *Theory of Ground Vehicles*, ch. 7.
    """
    quarter = _quarter_car(7580.0)
    axle = Axle(
        unsprung_mass_kg=quarter.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=quarter.spring_rate_n_per_m / 2.0,
        damping_n_s_per_m=quarter.damping_n_s_per_m / 2.0,
        tire_rate_n_per_m=quarter.tire_rate_n_per_m / 2.0,
        tire_damping_n_s_per_m=0.0,
    )
    car = HalfCar(
        sprung_mass_kg=quarter.sprung_mass_kg,
        pitch_radius_of_gyration_m=1.35,
        front_axle_to_cg_m=1.35,
        rear_axle_to_cg_m=1.35,
        front=axle,
        rear=axle,
    )
    return Preset(
        key="lecture-quarter-car",
        aliases=("lecture-quarter-car-exercise", "wong-quarter-car"),
        name="Lecture quarter car (1814/181 kg, 88/704 kN/m)",
        description="The lecture's quarter-car worked example: body 1.044 Hz and wheel hop "
        "10.53 Hz exact (1.045 Hz and 10.53 Hz approximate), extended to a half car.",
        quarter_car=quarter,
        half_car=car,
        pitch_bounce=pitch_bounce_of(car),
        full_car=None,
        roll_frequency_hz=None,
        sources=MappingProxyType(_quarter_car_sources()),
    )


def _pitch_bounce_sources(car: HalfCar) -> dict[str, str]:
    example = f"{LECTURE}, pitch-bounce exercise"
    sources = {
        "pitch_bounce.sprung_mass_kg": f"{example}: m_s = 2120 kg.",
        "pitch_bounce.pitch_radius_of_gyration_m": f"{example}: r_y = 1.33 m.",
        "pitch_bounce.front_axle_to_cg_m": f"{example}: l_f = 1.267 m.",
        "pitch_bounce.rear_axle_to_cg_m": f"{example}: l_r = 1.548 m.",
        "pitch_bounce.front_ride_rate_n_per_m": f"{example}: k_f = 35 kN/m (a ride rate).",
        "pitch_bounce.rear_ride_rate_n_per_m": f"{example}: k_r = 38 kN/m (a ride rate).",
        "half_car.sprung_mass_kg": f"{example}: m_s = 2120 kg.",
        "half_car.pitch_radius_of_gyration_m": f"{example}: r_y = 1.33 m.",
        "half_car.front_axle_to_cg_m": f"{example}: l_f = 1.267 m.",
        "half_car.rear_axle_to_cg_m": f"{example}: l_r = 1.548 m.",
    }
    for side, axle, ride in (("front", car.front, 35), ("rear", car.rear, 38)):
        sources |= {
            f"half_car.{side}.unsprung_mass_kg": "Assumption: 40 kg per wheel, 2 wheels (the "
            "lecture's pitch-bounce model ignores the unsprung mass); wheel hop ≈ 11.8 Hz.",
            f"half_car.{side}.spring_rate_n_per_m": "Chosen so that spring and tire in series "
            f"give the lecture's {side} ride rate {ride} kN/m: k_s = k_ride k_tr/(k_tr − k_ride)"
            f" = {axle.spring_rate_n_per_m:g} N/m.",
            f"half_car.{side}.damping_n_s_per_m": "Assumption: c ≈ 2 ζ √(k_s m_axle) with "
            "ζ = 0.3 (lecture: ζ between 0.2 and 0.4; the lecture neglects damping here).",
            f"half_car.{side}.tire_rate_n_per_m": "Assumption: 200 kN/m per tire, 2 tires "
            "(a typical passenger-car tire).",
            f"half_car.{side}.tire_damping_n_s_per_m": "Assumption: tire damping neglected.",
        }
    sources |= {k: v for k, v in DERIVED_SOURCES.items() if k.startswith("quarter_car.")}
    sources["roll_frequency_hz"] = NO_ROLL
    return sources


def pitch_bounce_preset() -> Preset:
    """The pitch-bounce exercise as a preset: the lecture's car, completed into a half car.

    References
    ----------
    Lecture MECA0525, pitch-bounce exercise (D1 34.43, D2 6.83, D3 39.26; 0.89 Hz and 1.04 Hz;
    oscillation centres −2.095 m and +0.844 m).
    """
    car = lecture_half_car()
    return Preset(
        key="lecture-pitch-bounce",
        aliases=("lecture-half-car", "lecture-pitch-bounce-exercise"),
        name="Lecture pitch-bounce car (2120 kg, 35/38 kN/m)",
        description="The lecture's pitch-bounce worked example: D1 34.43, D2 6.83, D3 39.26; "
        "0.89 Hz and 1.04 Hz; oscillation centres −2.095 m and +0.844 m; completed into a half "
        "car.",
        quarter_car=front_corner(car),
        half_car=car,
        pitch_bounce=lecture_pitch_bounce(),
        full_car=None,
        roll_frequency_hz=None,
        sources=MappingProxyType(_pitch_bounce_sources(car)),
    )
