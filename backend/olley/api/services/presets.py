"""Preset vehicles: the lecture's two worked examples and five typical cars.

Each preset holds the quarter-car, half-car and pitch-bounce parameters of one vehicle, a roll
frequency where one is known or assumed, and in ``sources`` the origin of, or the assumption
behind, every value (keyed by the value's path, e.g. ``"half_car.front.spring_rate_n_per_m"``).

The typical cars are built from a few design targets (sprung mass, wheelbase, weight
distribution, ride frequencies, tire rate, unsprung mass, damping ratio), which are the values
the ride literature quotes for such vehicles, with these relations:

- ``l_r = (front share of the sprung weight) · L`` and ``l_f = L − l_r``;
- pitch radius of gyration ``r_y = √(DI · l_f · l_r)`` with the dynamic index DI
  (Gillespie §5, "dynamic index"; DI ≈ 1 for most cars);
- axle sprung mass ``m_f = m_s l_r / L`` (front), ``m_r = m_s l_f / L`` (rear);
- ride rate for a target ride frequency f: ``k_ride = m_axle (2π f)²`` and the spring rate from
  spring and tire in series, ``1/k_ride = 1/k_s + 1/k_tr`` (lecture, approximate body frequency);
- damping ``c = 2 ζ √(k_s m_axle)`` for a target damping ratio ζ (lecture: ζ between 0.2 and 0.4);
- the quarter car is one front corner: half the front axle and its share of the body.

Springs and dampers are rounded to 10 N/m and 10 N·s/m, lengths to 1 mm. Every derived value
comes from the physics core: the spring of a ride rate and the damping of a ratio
(:mod:`olley.physics.sdof`), the pitch-bounce equivalent and the quarter car of an axle
(:mod:`olley.physics.half_car`).

References
----------
MECA0525 "Comfort and road holding": quarter-car and pitch-bounce worked examples; "ζ between
0.2 and 0.4"; Olley's rules (front ride rate lower than rear, frequencies below 1.3 Hz).
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, ch. 5 (ride rates, dynamic index,
typical ride frequencies around 1 Hz for cars, 1.5-2 Hz for sports cars; wheel hop 10-12 Hz).
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, ch. 7.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from olley_shared.schemas.full_car import FullCarAxle, FullCarVehicle
from olley_shared.schemas.half_car import LECTURE_HALF_CAR, Axle, HalfCarVehicle
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE, PitchBounceVehicle
from olley_shared.schemas.presets import Preset
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR, QuarterCarVehicle

from olley.api.services import convert
from olley.api.services.full_car import vehicle as full_car_vehicle
from olley.physics import sdof
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.full_car import full_car_modes
from olley.physics.half_car import pitch_bounce_equivalent, quarter_car_of_axle

_LECTURE = "MECA0525 'Comfort and road holding'"
_NO_ROLL = "Not known: the lecture gives no roll data (Olley's rule 4 not assessed)."


def _round(value: float, step: float) -> float:
    return round(value / step) * step


@dataclass(frozen=True)
class _Design:
    """Design targets of a typical vehicle (the values the sources dict quotes)."""

    key: str
    name: str
    description: str
    sprung_mass_kg: float
    wheelbase_m: float
    front_weight_fraction: float
    dynamic_index: float
    front_ride_frequency_hz: float
    rear_ride_frequency_hz: float
    front_tire_rate_per_wheel_n_per_m: float
    rear_tire_rate_per_wheel_n_per_m: float
    front_unsprung_per_wheel_kg: float
    rear_unsprung_per_wheel_kg: float
    damping_ratio: float
    roll_gradient_deg_per_g: float
    roll_arm_m: float
    basis: str
    front_track_m: float
    rear_track_m: float
    body_width_m: float
    body_height_m: float
    front_roll_share: float = 0.6


def _axle(
    axle_sprung_kg: float,
    ride_hz: float,
    tire_per_wheel: float,
    unsprung_per_wheel: float,
    zeta: float,
) -> Axle:
    tire = 2.0 * tire_per_wheel
    ride = axle_sprung_kg * (2.0 * math.pi * ride_hz) ** 2
    spring = _round(sdof.spring_for_series_rate_n_per_m(ride, tire), 10.0)
    damping = _round(sdof.damping_for_ratio_n_s_per_m(zeta, spring, axle_sprung_kg), 10.0)
    return Axle(
        unsprung_mass_kg=2.0 * unsprung_per_wheel,
        spring_rate_n_per_m=spring,
        damping_n_s_per_m=damping,
        tire_rate_n_per_m=tire,
        tire_damping_n_s_per_m=0.0,
    )


def _pitch_bounce_of(car: HalfCarVehicle) -> PitchBounceVehicle:
    """The core's pitch-bounce equivalent (springs and tires in series), rates to 0.1 N/m."""
    core = pitch_bounce_equivalent(convert.half_car(car))
    return PitchBounceVehicle(
        sprung_mass_kg=core.sprung_mass_kg,
        pitch_radius_of_gyration_m=core.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=core.front_axle_to_cg_m,
        rear_axle_to_cg_m=core.rear_axle_to_cg_m,
        front_ride_rate_n_per_m=round(core.front_ride_rate_n_per_m, 1),
        rear_ride_rate_n_per_m=round(core.rear_ride_rate_n_per_m, 1),
    )


def _front_corner(car: HalfCarVehicle) -> QuarterCarVehicle:
    """One front corner: the core's quarter car of the front axle, halved (same frequencies)."""
    axle = quarter_car_of_axle(convert.half_car(car), "front")
    return QuarterCarVehicle(
        sprung_mass_kg=round(axle.sprung_mass_kg / 2.0, 1),
        unsprung_mass_kg=axle.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=axle.spring_rate_n_per_m / 2.0,
        tire_rate_n_per_m=axle.tire_rate_n_per_m / 2.0,
        damping_n_s_per_m=axle.damping_n_s_per_m / 2.0,
        tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m / 2.0,
    )


_DERIVED_SOURCES = {
    "pitch_bounce.sprung_mass_kg": "= half_car.sprung_mass_kg.",
    "pitch_bounce.pitch_radius_of_gyration_m": "= half_car.pitch_radius_of_gyration_m.",
    "pitch_bounce.front_axle_to_cg_m": "= half_car.front_axle_to_cg_m.",
    "pitch_bounce.rear_axle_to_cg_m": "= half_car.rear_axle_to_cg_m.",
    "pitch_bounce.front_ride_rate_n_per_m": "Front spring and tire in series: "
    "k_s k_tr/(k_s + k_tr) of half_car.front (lecture, pitch-bounce model).",
    "pitch_bounce.rear_ride_rate_n_per_m": "Rear spring and tire in series: "
    "k_s k_tr/(k_s + k_tr) of half_car.rear.",
    "quarter_car.sprung_mass_kg": "Front corner: half the front axle's share m_s l_r/L.",
    "quarter_car.unsprung_mass_kg": "Front corner: half_car.front.unsprung_mass_kg / 2.",
    "quarter_car.spring_rate_n_per_m": "Front corner: half_car.front.spring_rate_n_per_m / 2.",
    "quarter_car.tire_rate_n_per_m": "Front corner: half_car.front.tire_rate_n_per_m / 2.",
    "quarter_car.damping_n_s_per_m": "Front corner: half_car.front.damping_n_s_per_m / 2.",
    "quarter_car.tire_damping_n_s_per_m": "Front corner: half_car.front.tire_damping_n_s_per_m/2.",
}


def _full_car_of(car: HalfCarVehicle, design: _Design) -> tuple[FullCarVehicle, dict[str, str]]:
    """The full car of a typical preset: the half car's axles per wheel, the tracks, the roll
    inertia of a uniform box the size of the body, and anti-roll bars that give the preset's roll
    frequency with the chosen front share of the roll stiffness."""
    roll_radius = round(math.sqrt((design.body_width_m**2 + design.body_height_m**2) / 12.0), 3)
    weight_arm = design.sprung_mass_kg * GRAVITY_M_S2 * design.roll_arm_m
    # roll gradient φ/a_y = W h1/(K_φ − W h1) [rad/g] (Gillespie ch. 8) for the target gradient
    target = weight_arm * (1.0 + 1.0 / math.radians(design.roll_gradient_deg_per_g))
    springs = {
        "front": car.front.spring_rate_n_per_m / 2.0 * design.front_track_m**2 / 2.0,
        "rear": car.rear.spring_rate_n_per_m / 2.0 * design.rear_track_m**2 / 2.0,
    }
    shares = {"front": design.front_roll_share, "rear": 1.0 - design.front_roll_share}
    bars = {side: _round(max(0.0, shares[side] * target - springs[side]), 10.0) for side in shares}

    def axle(side: str, half: Axle) -> FullCarAxle:
        return FullCarAxle(
            unsprung_mass_kg=half.unsprung_mass_kg / 2.0,
            spring_rate_n_per_m=half.spring_rate_n_per_m / 2.0,
            damping_n_s_per_m=half.damping_n_s_per_m / 2.0,
            tire_rate_n_per_m=half.tire_rate_n_per_m / 2.0,
            tire_damping_n_s_per_m=half.tire_damping_n_s_per_m / 2.0,
            anti_roll_bar_rate_n_m_per_rad=bars[side],
        )

    full = FullCarVehicle(
        sprung_mass_kg=car.sprung_mass_kg,
        pitch_radius_of_gyration_m=car.pitch_radius_of_gyration_m,
        roll_radius_of_gyration_m=roll_radius,
        front_axle_to_cg_m=car.front_axle_to_cg_m,
        rear_axle_to_cg_m=car.rear_axle_to_cg_m,
        front_track_m=design.front_track_m,
        rear_track_m=design.rear_track_m,
        front=axle("front", car.front),
        rear=axle("rear", car.rear),
    )
    basis = f"Assumption, typical of {design.basis}"
    sources = {
        "full_car.front_track_m": f"{basis}: front track {design.front_track_m:g} m.",
        "full_car.rear_track_m": f"{basis}: rear track {design.rear_track_m:g} m.",
        "full_car.roll_radius_of_gyration_m": "The body as a uniform box of width "
        f"{design.body_width_m:g} m and height {design.body_height_m:g} m ({basis}): "
        "r_x = √((w² + h²)/12), the moment of inertia of a cuboid about its long axis.",
        "full_car.front.anti_roll_bar_rate_n_m_per_rad": "Chosen for a roll gradient of "
        f"{design.roll_gradient_deg_per_g:g}°/g with the CG {design.roll_arm_m:g} m above the "
        f"roll axis ({basis}) and {design.front_roll_share:.0%} of the roll stiffness at the "
        "front (assumption: a front-heavy split makes a car understeer): the roll gradient "
        "φ/a_y = W h1/(K_φ − W h1) (Gillespie ch. 8) gives K_φ = W h1 (1 + 1/gradient), and "
        "K_arb = share · K_φ − k t²/2 (no less than 0).",
        "full_car.rear.anti_roll_bar_rate_n_m_per_rad": "As the front bar, with the rear's "
        f"{1 - design.front_roll_share:.0%} share of K_φ.",
    }
    for key in (
        "sprung_mass_kg",
        "pitch_radius_of_gyration_m",
        "front_axle_to_cg_m",
        "rear_axle_to_cg_m",
    ):
        sources[f"full_car.{key}"] = f"= half_car.{key}."
    for side in ("front", "rear"):
        for key in (
            "unsprung_mass_kg",
            "spring_rate_n_per_m",
            "damping_n_s_per_m",
            "tire_rate_n_per_m",
            "tire_damping_n_s_per_m",
        ):
            sources[f"full_car.{side}.{key}"] = f"Per wheel: half_car.{side}.{key} / 2."
    return full, sources


def _typical(design: _Design) -> Preset:
    wheelbase = design.wheelbase_m
    rear_to_cg = round(design.front_weight_fraction * wheelbase, 3)
    front_to_cg = round(wheelbase - rear_to_cg, 3)
    radius = round(math.sqrt(design.dynamic_index * front_to_cg * rear_to_cg), 3)
    front_share = design.sprung_mass_kg * rear_to_cg / wheelbase
    rear_share = design.sprung_mass_kg * front_to_cg / wheelbase
    car = HalfCarVehicle(
        sprung_mass_kg=design.sprung_mass_kg,
        pitch_radius_of_gyration_m=radius,
        front_axle_to_cg_m=front_to_cg,
        rear_axle_to_cg_m=rear_to_cg,
        front=_axle(
            front_share,
            design.front_ride_frequency_hz,
            design.front_tire_rate_per_wheel_n_per_m,
            design.front_unsprung_per_wheel_kg,
            design.damping_ratio,
        ),
        rear=_axle(
            rear_share,
            design.rear_ride_frequency_hz,
            design.rear_tire_rate_per_wheel_n_per_m,
            design.rear_unsprung_per_wheel_kg,
            design.damping_ratio,
        ),
    )
    basis = f"Assumption, typical of {design.basis}"
    sources = {
        "half_car.sprung_mass_kg": f"{basis}: sprung mass {design.sprung_mass_kg:g} kg.",
        "half_car.front_axle_to_cg_m": f"{basis}: wheelbase {wheelbase:g} m with "
        f"{design.front_weight_fraction:.0%} of the sprung weight on the front axle, "
        "l_f = L − l_r.",
        "half_car.rear_axle_to_cg_m": f"l_r = {design.front_weight_fraction:g} · L "
        f"(front weight share), L = {wheelbase:g} m.",
        "half_car.pitch_radius_of_gyration_m": f"r_y = √(DI l_f l_r) with dynamic index "
        f"DI = {design.dynamic_index:g} (assumption; Gillespie ch. 5).",
    }
    for axle, ride_hz, tire, unsprung in (
        (
            "front",
            design.front_ride_frequency_hz,
            design.front_tire_rate_per_wheel_n_per_m,
            design.front_unsprung_per_wheel_kg,
        ),
        (
            "rear",
            design.rear_ride_frequency_hz,
            design.rear_tire_rate_per_wheel_n_per_m,
            design.rear_unsprung_per_wheel_kg,
        ),
    ):
        sources |= {
            f"half_car.{axle}.unsprung_mass_kg": f"{basis}: {unsprung:g} kg per wheel, 2 wheels.",
            f"half_car.{axle}.spring_rate_n_per_m": f"Chosen for a {axle} ride frequency of "
            f"{ride_hz:g} Hz (assumption, {design.basis}): k_ride = m_axle (2π f)², "
            "1/k_s = 1/k_ride − 1/k_tr.",
            f"half_car.{axle}.damping_n_s_per_m": f"c = 2 ζ √(k_s m_axle) with ζ = "
            f"{design.damping_ratio:g} (assumption; lecture: ζ between 0.2 and 0.4).",
            f"half_car.{axle}.tire_rate_n_per_m": f"{basis}: {tire / 1000:g} kN/m per tire, "
            "2 tires.",
            f"half_car.{axle}.tire_damping_n_s_per_m": "Assumption: tire damping neglected "
            "(lecture: small compared with the shock absorber's).",
        }
    sources |= _DERIVED_SOURCES
    full, full_sources = _full_car_of(car, design)
    sources |= full_sources
    roll_hz = round(full_car_modes(full_car_vehicle(full)).roll_frequency_hz, 2)
    sources["roll_frequency_hz"] = (
        f"The roll mode of full_car (its springs, tracks, bars and roll inertia): {roll_hz:g} Hz."
    )
    return Preset(
        key=design.key,
        name=design.name,
        description=design.description,
        quarter_car=_front_corner(car),
        half_car=car,
        pitch_bounce=_pitch_bounce_of(car),
        full_car=full,
        roll_frequency_hz=roll_hz,
        sources=sources,
    )


def _lecture_quarter_car() -> Preset:
    # The lecture's values are "COMBINED": the whole car lumped onto one wheel. The half car
    # splits them evenly over two axles, so each axle's quarter car has the same frequencies.
    quarter = QuarterCarVehicle.model_validate({**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0})
    axle = Axle(
        unsprung_mass_kg=quarter.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=quarter.spring_rate_n_per_m / 2.0,
        damping_n_s_per_m=quarter.damping_n_s_per_m / 2.0,
        tire_rate_n_per_m=quarter.tire_rate_n_per_m / 2.0,
        tire_damping_n_s_per_m=0.0,
    )
    car = HalfCarVehicle(
        sprung_mass_kg=quarter.sprung_mass_kg,
        pitch_radius_of_gyration_m=1.35,
        front_axle_to_cg_m=1.35,
        rear_axle_to_cg_m=1.35,
        front=axle,
        rear=axle,
    )
    example = f"{_LECTURE}, quarter-car exercise (Wong's example, values 'COMBINED')"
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
    sources |= {k: v for k, v in _DERIVED_SOURCES.items() if k.startswith("pitch_bounce.")}
    sources["roll_frequency_hz"] = _NO_ROLL
    return Preset(
        key="lecture-quarter-car",
        name="Lecture quarter car (1814/181 kg, 88/704 kN/m)",
        description="The lecture's quarter-car worked example: body 1.044 Hz and wheel hop "
        "10.53 Hz exact (1.045 Hz and 10.53 Hz approximate), extended to a half car.",
        quarter_car=quarter,
        half_car=car,
        pitch_bounce=_pitch_bounce_of(car),
        roll_frequency_hz=None,
        sources=sources,
    )


def _lecture_pitch_bounce() -> Preset:
    car = HalfCarVehicle.model_validate(LECTURE_HALF_CAR)
    example = f"{_LECTURE}, pitch-bounce exercise"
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
    for side, ride in (("front", 35), ("rear", 38)):
        axle: Axle = getattr(car, side)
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
    sources |= {k: v for k, v in _DERIVED_SOURCES.items() if k.startswith("quarter_car.")}
    sources["roll_frequency_hz"] = _NO_ROLL
    return Preset(
        key="lecture-pitch-bounce",
        name="Lecture pitch-bounce car (2120 kg, 35/38 kN/m)",
        description="The lecture's pitch-bounce worked example: D1 34.43, D2 6.83, D3 39.26; "
        "0.89 Hz and 1.04 Hz; oscillation centres −2.095 m and +0.844 m; completed into a half "
        "car.",
        quarter_car=_front_corner(car),
        half_car=car,
        pitch_bounce=PitchBounceVehicle.model_validate(LECTURE_PITCH_BOUNCE),
        roll_frequency_hz=None,
        sources=sources,
    )


_TYPICAL = (
    _Design(
        key="small-car",
        name="Typical small car",
        description="A front-engined B-segment hatchback, two occupants.",
        sprung_mass_kg=950.0,
        wheelbase_m=2.50,
        front_weight_fraction=0.62,
        dynamic_index=0.95,
        front_ride_frequency_hz=1.20,
        rear_ride_frequency_hz=1.35,
        front_tire_rate_per_wheel_n_per_m=180_000.0,
        rear_tire_rate_per_wheel_n_per_m=180_000.0,
        front_unsprung_per_wheel_kg=38.0,
        rear_unsprung_per_wheel_kg=32.0,
        damping_ratio=0.30,
        roll_gradient_deg_per_g=6.0,
        roll_arm_m=0.4,
        basis="a small hatchback",
        front_track_m=1.46,
        rear_track_m=1.44,
        body_width_m=1.7,
        body_height_m=1.25,
    ),
    _Design(
        key="sedan",
        name="Typical sedan",
        description="A front-engined D-segment saloon, two occupants.",
        sprung_mass_kg=1400.0,
        wheelbase_m=2.80,
        front_weight_fraction=0.56,
        dynamic_index=1.0,
        front_ride_frequency_hz=1.10,
        rear_ride_frequency_hz=1.25,
        front_tire_rate_per_wheel_n_per_m=220_000.0,
        rear_tire_rate_per_wheel_n_per_m=220_000.0,
        front_unsprung_per_wheel_kg=45.0,
        rear_unsprung_per_wheel_kg=42.0,
        damping_ratio=0.30,
        roll_gradient_deg_per_g=5.0,
        roll_arm_m=0.45,
        basis="a mid-size sedan",
        front_track_m=1.56,
        rear_track_m=1.56,
        body_width_m=1.82,
        body_height_m=1.3,
    ),
    _Design(
        key="sports-car",
        name="Typical sports car",
        description="A mid-engined two-seater with a firm suspension.",
        sprung_mass_kg=1250.0,
        wheelbase_m=2.45,
        front_weight_fraction=0.44,
        dynamic_index=0.9,
        front_ride_frequency_hz=1.40,
        rear_ride_frequency_hz=1.50,
        front_tire_rate_per_wheel_n_per_m=260_000.0,
        rear_tire_rate_per_wheel_n_per_m=280_000.0,
        front_unsprung_per_wheel_kg=48.0,
        rear_unsprung_per_wheel_kg=52.0,
        damping_ratio=0.38,
        roll_gradient_deg_per_g=3.0,
        roll_arm_m=0.35,
        basis="a sports car",
        front_track_m=1.6,
        rear_track_m=1.58,
        body_width_m=1.9,
        body_height_m=1.1,
    ),
    _Design(
        key="suv",
        name="Typical SUV",
        description="A mid-size sport-utility vehicle on independent suspension.",
        sprung_mass_kg=1900.0,
        wheelbase_m=2.85,
        front_weight_fraction=0.54,
        dynamic_index=1.0,
        front_ride_frequency_hz=1.15,
        rear_ride_frequency_hz=1.30,
        front_tire_rate_per_wheel_n_per_m=250_000.0,
        rear_tire_rate_per_wheel_n_per_m=250_000.0,
        front_unsprung_per_wheel_kg=55.0,
        rear_unsprung_per_wheel_kg=55.0,
        damping_ratio=0.30,
        roll_gradient_deg_per_g=6.0,
        roll_arm_m=0.6,
        basis="a mid-size SUV",
        front_track_m=1.62,
        rear_track_m=1.62,
        body_width_m=1.88,
        body_height_m=1.55,
    ),
    _Design(
        key="light-truck",
        name="Typical light truck",
        description="An unladen pickup with a solid rear axle on leaf springs.",
        sprung_mass_kg=1800.0,
        wheelbase_m=3.30,
        front_weight_fraction=0.58,
        dynamic_index=1.05,
        front_ride_frequency_hz=1.25,
        rear_ride_frequency_hz=1.45,
        front_tire_rate_per_wheel_n_per_m=300_000.0,
        rear_tire_rate_per_wheel_n_per_m=300_000.0,
        front_unsprung_per_wheel_kg=60.0,
        rear_unsprung_per_wheel_kg=85.0,
        damping_ratio=0.25,
        roll_gradient_deg_per_g=6.5,
        roll_arm_m=0.6,
        basis="an unladen pickup truck",
        front_track_m=1.7,
        rear_track_m=1.7,
        body_width_m=1.95,
        body_height_m=1.5,
    ),
)

PRESETS: tuple[Preset, ...] = (
    _lecture_quarter_car(),
    _lecture_pitch_bounce(),
    *(_typical(design) for design in _TYPICAL),
)
"""Every preset, the lecture's examples first."""


def preset(key: str) -> Preset:
    """The preset with this ``key`` (e.g. ``"sedan"``); raises KeyError for an unknown key."""
    for item in PRESETS:
        if item.key == key:
            return item
    raise KeyError(key)
