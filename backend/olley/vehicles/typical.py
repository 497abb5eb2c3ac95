"""Five typical cars, built from the design targets the ride literature quotes for such vehicles.

Each :class:`Design` holds a few targets (sprung mass, wheelbase, weight distribution, ride
frequencies, tire rate, unsprung mass, damping ratio, roll gradient, tracks and body size), and
:func:`typical_preset` builds the vehicle as the physics core's objects, with these relations:

- ``l_r = (front share of the sprung weight) · L`` and ``l_f = L − l_r``;
- pitch radius of gyration ``r_y = √(DI · l_f · l_r)`` with the dynamic index DI
  (Gillespie §5, "dynamic index"; DI ≈ 1 for most cars);
- axle sprung mass ``m_f = m_s l_r / L`` (front), ``m_r = m_s l_f / L`` (rear);
- ride rate for a target ride frequency f: ``k_ride = m_axle (2π f)²`` and the spring rate from
  spring and tire in series, ``1/k_ride = 1/k_s + 1/k_tr`` (lecture, approximate body frequency);
- damping ``c = 2 ζ √(k_s m_axle)`` for a target damping ratio ζ (lecture: ζ between 0.2 and 0.4);
- the quarter car is one front corner: half the front axle and its share of the body;
- the full car has the half car's axles per wheel, the roll inertia of a uniform box the size of
  the body, and anti-roll bars for the target roll gradient, ``φ/a_y = W h1/(K_φ − W h1)``
  (Gillespie ch. 8), split between the axles by a chosen front share.

Springs, dampers and anti-roll bars are rounded to 10 N/m, 10 N·s/m and 10 N·m/rad, lengths to
1 mm. Every derived value comes from the physics core: the spring of a ride rate and the damping
of a ratio (:mod:`olley.physics.sdof`), the pitch-bounce equivalent and the quarter car of an
axle (:mod:`olley.physics.half_car`), the roll frequency (:mod:`olley.physics.full_car`).

References
----------
MECA0525 "Comfort and road holding": "ζ between 0.2 and 0.4"; Olley's rules (front ride rate
lower than rear, frequencies below 1.3 Hz).
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, ch. 5 (ride rates, dynamic index,
typical ride frequencies around 1 Hz for cars, 1.5-2 Hz for sports cars; wheel hop 10-12 Hz) and
ch. 8 (roll gradient).
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, ch. 7.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

from olley.physics import sdof
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.full_car import FullCar, FullCarAxle, full_car_modes
from olley.physics.half_car import Axle, HalfCar
from olley.vehicles.preset import DERIVED_SOURCES, Preset, front_corner, pitch_bounce_of


def _round(value: float, step: float) -> float:
    return round(value / step) * step


@dataclass(frozen=True)
class Design:
    """Design targets of a typical vehicle (the values its sources quote).

    Masses in kg, lengths in m, frequencies in Hz, tire rates in N/m per wheel, the roll
    gradient in °/g with the CG ``roll_arm_m`` above the roll axis; ``basis`` names the kind of
    vehicle the assumptions are typical of; ``front_roll_share`` is the front axle's share of
    the roll stiffness.
    """

    key: str
    aliases: tuple[str, ...]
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


def _half_car(design: Design) -> HalfCar:
    """The half car of the targets: the CG from the weight split, r_y from the dynamic index,
    each axle's spring and damper from its ride frequency and the damping ratio."""
    wheelbase = design.wheelbase_m
    rear_to_cg = round(design.front_weight_fraction * wheelbase, 3)
    front_to_cg = round(wheelbase - rear_to_cg, 3)
    radius = round(math.sqrt(design.dynamic_index * front_to_cg * rear_to_cg), 3)
    front_share = design.sprung_mass_kg * rear_to_cg / wheelbase
    rear_share = design.sprung_mass_kg * front_to_cg / wheelbase
    return HalfCar(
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


def _half_car_sources(design: Design) -> dict[str, str]:
    """The sources of every value of :func:`_half_car`."""
    wheelbase = design.wheelbase_m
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
    return sources


def _full_car(car: HalfCar, design: Design) -> FullCar:
    """The full car of a typical preset: the half car's axles per wheel, the tracks, the roll
    inertia of a uniform box the size of the body, and anti-roll bars that give the target roll
    gradient with the chosen front share of the roll stiffness."""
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

    return FullCar(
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


def _full_car_sources(design: Design) -> dict[str, str]:
    """The sources of every value of :func:`_full_car`."""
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
    return sources


def typical_preset(design: Design) -> Preset:
    """The preset of these design targets: every model of the vehicle and every value's source.

    The roll frequency is the roll mode of the full car
    (:func:`olley.physics.full_car.full_car_modes`), to 0.01 Hz.
    """
    car = _half_car(design)
    full = _full_car(car, design)
    roll_hz = round(full_car_modes(full).roll_frequency_hz, 2)
    sources = _half_car_sources(design) | dict(DERIVED_SOURCES) | _full_car_sources(design)
    sources["roll_frequency_hz"] = (
        f"The roll mode of full_car (its springs, tracks, bars and roll inertia): {roll_hz:g} Hz."
    )
    return Preset(
        key=design.key,
        aliases=design.aliases,
        name=design.name,
        description=design.description,
        quarter_car=front_corner(car),
        half_car=car,
        pitch_bounce=pitch_bounce_of(car),
        full_car=full,
        roll_frequency_hz=roll_hz,
        sources=MappingProxyType(sources),
    )


DESIGNS: tuple[Design, ...] = (
    Design(
        key="small-car",
        aliases=("small-hatchback", "b-segment"),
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
    Design(
        key="sedan",
        aliases=("saloon", "d-segment"),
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
    Design(
        key="sports-car",
        aliases=("mid-engined-two-seater",),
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
    Design(
        key="suv",
        aliases=("sport-utility-vehicle",),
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
    Design(
        key="light-truck",
        aliases=("pickup", "pickup-truck"),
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
"""The typical cars' design targets: a small car, a sedan, a sports car, an SUV, a light truck."""
