"""The simpler models of a half car: the effective ride rate, the pitch-bounce body (Wong
Fig 7.7) and a quarter car per axle (Wong Fig 7.6), for lecture slides "Quarter car model" and
"Pitch and bounce".
"""

from __future__ import annotations

from dataclasses import dataclass

from olley.physics.half_car.model import (
    Axle,
    AxleName,
    HalfCar,
)
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar
from olley.physics.sdof import series_rate_n_per_m


def effective_ride_rate_n_per_m(axle: Axle) -> float:
    """Return the ride rate of an axle: suspension spring and tire in series.

    Parameters
    ----------
    axle : Axle
        The axle.

    Returns
    -------
    float
        Ride rate k = k_s k_t / (k_s + k_t) [N/m].

    Notes
    -----
    The pitch-bounce model considers "the effective stiffness of the suspension and of the tires
    together" and ignores the unsprung mass; a massless wheel between two springs in series gives
    this rate (lecture, quarter car: f_n,s = (1/2π) √((k_s k_tr/(k_s + k_tr))/m_s)).

    References
    ----------
    Lecture slides "Quarter car model" (approximate body frequency) and "Pitch and bounce"
    (2 dof model assumptions); Wong Fig 7.7.
    """
    return series_rate_n_per_m(axle.spring_rate_n_per_m, axle.tire_rate_n_per_m)


def pitch_bounce_equivalent(car: HalfCar) -> PitchBounceVehicle:
    """Return the 2-dof pitch-bounce vehicle that approximates the half car's body modes.

    Parameters
    ----------
    car : HalfCar
        The vehicle.

    Returns
    -------
    PitchBounceVehicle
        Same body (m_s [kg], r_y [m], l_f [m], l_r [m]) with the ride rates [N/m] of
        :func:`effective_ride_rate_n_per_m`.

    Notes
    -----
    Valid when the wheel-hop frequencies are far above the body frequencies: the unsprung masses
    are then ignored and each axle acts as its spring and tire in series (lecture slide "Pitch and
    bounce", model assumptions).

    References
    ----------
    Lecture slide "Pitch and bounce" (Wong Fig 7.7).
    """
    return PitchBounceVehicle(
        sprung_mass_kg=car.sprung_mass_kg,
        pitch_radius_of_gyration_m=car.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=car.front_axle_to_cg_m,
        rear_axle_to_cg_m=car.rear_axle_to_cg_m,
        front_ride_rate_n_per_m=effective_ride_rate_n_per_m(car.front),
        rear_ride_rate_n_per_m=effective_ride_rate_n_per_m(car.rear),
    )


def quarter_car_of_axle(car: HalfCar, axle: AxleName) -> QuarterCar:
    """Return the quarter car (2 dof) of one axle, with its static share of the sprung mass.

    Parameters
    ----------
    car : HalfCar
        The vehicle.
    axle : {"front", "rear"}
        Which axle.

    Returns
    -------
    QuarterCar
        Sprung mass m_s l_r/L (front) or m_s l_f/L (rear) [kg], the axle's unsprung mass, spring,
        damper and tire.

    Notes
    -----
    The static share of the sprung mass on an axle follows from the moment balance about the other
    axle. The quarter car is exact for the half car when r_y² = l_f l_r (the body's mass is then
    dynamically equivalent to two point masses over the axles, and the axles decouple).

    References
    ----------
    Lecture slide "Quarter car model" (Wong Fig 7.6); Gillespie ch. 5 (dynamic index
    r_y²/(l_f l_r)).
    """
    if axle == "front":
        share, a = car.rear_axle_to_cg_m / car.wheelbase_m, car.front
    elif axle == "rear":
        share, a = car.front_axle_to_cg_m / car.wheelbase_m, car.rear
    else:
        raise ValueError(f"axle must be 'front' or 'rear', got {axle!r}")
    return QuarterCar(
        sprung_mass_kg=car.sprung_mass_kg * share,
        unsprung_mass_kg=a.unsprung_mass_kg,
        spring_rate_n_per_m=a.spring_rate_n_per_m,
        tire_rate_n_per_m=a.tire_rate_n_per_m,
        damping_n_s_per_m=a.damping_n_s_per_m,
        tire_damping_n_s_per_m=a.tire_damping_n_s_per_m,
    )


@dataclass(frozen=True)
class HalfCarEquivalents:
    """The simpler models of one half car: a quarter car per axle and the pitch-bounce body.

    Attributes
    ----------
    front_quarter_car : QuarterCar
        Quarter car of the front axle (both wheels): sprung mass m_s l_r/L [kg], the axle's
        unsprung mass [kg], spring [N/m], damper [N·s/m] and tire [N/m].
    rear_quarter_car : QuarterCar
        Quarter car of the rear axle: sprung mass m_s l_f/L [kg] and the rear axle's parts.
    pitch_bounce : PitchBounceVehicle
        The 2-dof body on the ride rates of spring and tire in series [N/m].

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce" (Wong Fig 7.6, Fig 7.7).
    """

    front_quarter_car: QuarterCar
    rear_quarter_car: QuarterCar
    pitch_bounce: PitchBounceVehicle


def half_car_equivalents(car: HalfCar) -> HalfCarEquivalents:
    """Return the per-axle quarter cars and the pitch-bounce vehicle of a half car.

    Parameters
    ----------
    car : HalfCar
        The vehicle (axle totals: both wheels of an axle together).

    Returns
    -------
    HalfCarEquivalents
        :func:`quarter_car_of_axle` of each axle and :func:`pitch_bounce_equivalent`.

    Notes
    -----
    Each quarter car is one axle with its static share of the body, from the moment balance
    about the other axle:

        m_s,f = m_s l_r / L,   m_s,r = m_s l_f / L,   L = l_f + l_r,

    and the pitch-bounce ride rates are spring and tire in series, k = k_s k_tr / (k_s + k_tr).
    The quarter cars are per axle, not per wheel: a corner (half an axle and half its share of
    the body) has the same natural frequencies and damping ratios, since every mass, rate and
    damping is halved, but half the loads.

    References
    ----------
    Lecture slides "Quarter car model" (Wong Fig 7.6) and "Pitch and bounce" (Wong Fig 7.7,
    model assumptions: "the effective stiffness of the suspension and of the tires are
    considered together"); Gillespie ch. 5 (dynamic index r_y²/(l_f l_r)).
    """
    return HalfCarEquivalents(
        front_quarter_car=quarter_car_of_axle(car, "front"),
        rear_quarter_car=quarter_car_of_axle(car, "rear"),
        pitch_bounce=pitch_bounce_equivalent(car),
    )
