"""Maurice Olley's four ride rules, checked on a pitch-bounce vehicle.

References
----------
Lecture MECA0525 "Comfort and road holding", slides "Olley's rules" (Rules 1 to 4);
T.D. Gillespie, *Fundamentals of Vehicle Dynamics*, chapter 5 "Ride" (Olley's criteria)
and Fig 5.35.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from olley.physics._checks import finite_result
from olley.physics.pitch_bounce import (
    UNCOUPLED_RELATIVE_TOLERANCE,
    PitchBounceMode,
    PitchBounceVehicle,
    pitch_bounce_modes,
)

STIFFNESS_CENTRE_MIN_FRACTION = 0.065
"""Rule 1: the stiffness centre lies at least 6.5 % of the wheelbase behind the CG [-]."""
BOUNCE_TO_PITCH_MAX_RATIO = 1.2
"""Rule 2: the bounce frequency is below 1.2 × the pitch frequency."""
MAX_FREQUENCY_HZ = 1.3
"""Rule 3: no pitch or bounce frequency above 1.3 Hz [Hz]."""
ROLL_TOLERANCE_FRACTION = 0.20
"""Rule 4: the roll frequency lies within ±20 % of the pitch and of the bounce frequency."""


@dataclass(frozen=True)
class OlleyRule:
    """The verdict on one of Olley's rules.

    Attributes
    ----------
    rule : int
        Rule number, 1 to 4.
    passed : bool or None
        True if the vehicle follows the rule, False if not, None if not assessed.
    message : str
        One or two plain sentences with the numbers behind the verdict.
    """

    rule: int
    passed: bool | None
    message: str


@dataclass(frozen=True)
class RideFrequencyBalance:
    """The numbers behind Olley's rule 1: front and rear ride frequencies, stiffness centre.

    Attributes
    ----------
    front_ride_frequency_hz : float
        f_f = √(k_f/m_f)/2π with m_f = m_s l_r/L, the front axle's static share of the body [Hz].
    rear_ride_frequency_hz : float
        f_r = √(k_r/m_r)/2π with m_r = m_s l_f/L [Hz].
    rear_to_front_ride_frequency_ratio : float
        f_r/f_f = √(k_r l_r/(k_f l_f)) [-].
    stiffness_centre_behind_cg_m : float
        e = (k_r l_r − k_f l_f)/(k_f + k_r) = D2/D1 [m], positive behind the CG (towards the
        rear axle); 0.0 when |e| <= 1e-12 L (k_f l_f = k_r l_r up to round-off, the uncoupled
        case of :func:`olley.physics.pitch_bounce.pitch_bounce_modes`).
    stiffness_centre_behind_cg_fraction : float
        e/L [-]; rule 1 asks for at least 0.065.
    """

    front_ride_frequency_hz: float
    rear_ride_frequency_hz: float
    rear_to_front_ride_frequency_ratio: float
    stiffness_centre_behind_cg_m: float
    stiffness_centre_behind_cg_fraction: float


@finite_result("the ride frequencies and the stiffness centre")
def ride_frequency_balance(vehicle: PitchBounceVehicle) -> RideFrequencyBalance:
    """Return the front and rear ride frequencies and the stiffness centre (Olley's rule 1).

    Parameters
    ----------
    vehicle : PitchBounceVehicle
        The vehicle (ride rates k_f, k_r, geometry l_f, l_r and sprung mass m_s).

    Returns
    -------
    RideFrequencyBalance
        f_f, f_r [Hz], f_r/f_f [-], the stiffness centre's distance behind the CG e [m] and e/L.

    Notes
    -----
    Each axle carries its static share of the body, m_f = m_s l_r/L and m_r = m_s l_f/L
    (moments about the axles, L = l_f + l_r), and bounces on its ride rate:
    f_f = √(k_f/m_f)/2π, f_r = √(k_r/m_r)/2π. Hence

        f_r/f_f = √((k_r/k_f)(m_f/m_r)) = √(k_r l_r/(k_f l_f)).

    The stiffness centre, the point where a vertical force produces pure bounce, lies
    e = (k_r l_r − k_f l_f)/(k_f + k_r) = D2/D1 behind the CG. Since

        (2π)² (f_r² − f_f²) = L (k_r l_r − k_f l_f)/(m_s l_f l_r) = L (k_f + k_r) e/(m_s l_f l_r),

    f_r > f_f exactly when e > 0: the rear ride frequency is above the front one exactly when
    the stiffness centre is behind the CG.

    References
    ----------
    Lecture MECA0525, slide "Olley's rules", rule 1 ("the spring stiffness center should be at
    least 6,5% of the wheelbase behind the CG [...] rear suspension frequency must be greater
    than the front one"); slide "Let's define D1, D2, D3"; Gillespie, *Fundamentals of Vehicle
    Dynamics*, chapter 5 "Ride" (Olley's criteria).
    """
    m = vehicle.sprung_mass_kg
    k_f, k_r = vehicle.front_ride_rate_n_per_m, vehicle.rear_ride_rate_n_per_m
    l_f, l_r = vehicle.front_axle_to_cg_m, vehicle.rear_axle_to_cg_m
    wheelbase = vehicle.wheelbase_m
    front = math.sqrt(k_f / (m * l_r / wheelbase)) / (2.0 * math.pi)
    rear = math.sqrt(k_r / (m * l_f / wheelbase)) / (2.0 * math.pi)
    offset = (k_r * l_r - k_f * l_f) / (k_f + k_r)
    if abs(offset) <= UNCOUPLED_RELATIVE_TOLERANCE * wheelbase:
        offset = 0.0
    return RideFrequencyBalance(
        front_ride_frequency_hz=front,
        rear_ride_frequency_hz=rear,
        rear_to_front_ride_frequency_ratio=math.sqrt((k_r * l_r) / (k_f * l_f)),
        stiffness_centre_behind_cg_m=offset,
        stiffness_centre_behind_cg_fraction=offset / wheelbase,
    )


def _shown(value: float, decimals: int, agrees: Callable[[float], bool]) -> str:
    # ``value`` with ``decimals`` decimals, or more until the printed number itself agrees with
    # the comparison the message states (e.g. 6.49999 %, not 6.5 %, below a 6.5 % bound).
    for places in range(decimals, 17):
        text = f"{value:.{places}f}"
        if agrees(float(text)):
            return text
    return repr(value)


def _sign(value: float) -> int:
    return (value > 0.0) - (value < 0.0)


def _rule1(balance: RideFrequencyBalance) -> OlleyRule:
    """Rule 1, verdict and message from the same numbers (lecture slide on Olley's rule 1).

    Since f_r/f_f = √(k_r l_r/(k_f l_f)), f_r > f_f exactly when e > 0, so the second condition
    implies the first; the comparison f_r against f_f is therefore made on the sign of e (the
    same number as the second condition, free of the round-off of two square roots). The message
    states both: the two frequencies and their ratio with "above", "equal to" or "below", and the
    stiffness centre's distance and share of the wheelbase with "behind" ("at least" or "only"
    6.5 %), "at" or "ahead of" the CG; a printed number gets more decimals when needed to agree
    with its word (6.49999 % is "only", not 6.5 %).

    The lecture's "30 % lower ride rate" assumes a 50/50 car (l_f = l_r = L/2). There
    e/L = (k_r − k_f)/(2 (k_f + k_r)) >= 0.065 means k_r >= 1.13/0.87 k_f = 1.30 k_f: the rear
    rate 30 % above the front, i.e. the front about 23 % lower, and f_r/f_f >= √1.30 = 1.14. With
    another mass distribution the ratio of the rates alone says nothing: a nose-heavy car can pass
    with a front rate higher than the rear, so the message does not compare the rates.
    """
    f_f, f_r = balance.front_ride_frequency_hz, balance.rear_ride_frequency_hz
    offset = balance.stiffness_centre_behind_cg_m
    fraction = balance.stiffness_centre_behind_cg_fraction
    side = _sign(offset)  # +1 behind the CG, 0 at it, -1 ahead of it
    far_enough = fraction >= STIFFNESS_CENTRE_MIN_FRACTION
    rear_above = side > 0  # f_r > f_f exactly when e > 0

    bound = f"{STIFFNESS_CENTRE_MIN_FRACTION * 100:g}"
    for places in range(3, 17):
        front_text, rear_text = f"{f_f:.{places}f}", f"{f_r:.{places}f}"
        if _sign(float(rear_text) - float(front_text)) == side:
            break
    else:
        front_text, rear_text = repr(f_f), repr(f_r)
    ratio_text = _shown(
        balance.rear_to_front_ride_frequency_ratio, 2, lambda x: _sign(x - 1.0) == side
    )
    comparison = {1: "above", 0: "equal to", -1: "below"}[side]
    frequencies = (
        f"The rear ride frequency ({rear_text} Hz) is {comparison} the front one "
        f"({front_text} Hz), f_r/f_f = {ratio_text}"
        + (", as Olley asks." if rear_above else ", where Olley asks for the rear above the front.")
    )

    if side == 0:
        centre = (
            "The stiffness centre is at the CG (k_f l_f = k_r l_r), where Olley asks for at "
            f"least {bound} % of the wheelbase behind it."
        )
    else:
        distance = _shown(abs(offset), 3, lambda x: x > 0.0)
        percent = _shown(
            abs(fraction) * 100.0,
            1,
            lambda x: x > 0.0 and (side < 0 or (x >= float(bound)) == far_enough),
        )
        if side < 0:
            centre = (
                f"The stiffness centre is {distance} m ({percent} % of the wheelbase) ahead of "
                f"the CG, where Olley asks for at least {bound} % behind it."
            )
        elif far_enough:
            centre = (
                f"The stiffness centre is {distance} m ({percent} % of the wheelbase) behind the "
                f"CG, at least the {bound} % Olley asks for."
            )
        else:
            centre = (
                f"The stiffness centre is {distance} m behind the CG, only {percent} % of the "
                f"wheelbase where Olley asks for at least {bound} %."
            )
    return OlleyRule(rule=1, passed=rear_above and far_enough, message=f"{frequencies} {centre}")


def _bounce_and_pitch(modes: tuple[PitchBounceMode, PitchBounceMode]) -> tuple[float, float]:
    bounce = next(mode for mode in modes if mode.character == "bounce")
    pitch = next(mode for mode in modes if mode.character == "pitch")
    return bounce.frequency_hz, pitch.frequency_hz


def _rule2(f_bounce: float, f_pitch: float) -> OlleyRule:
    """Rule 2: the bounce frequency below 1.2 × the pitch frequency (lecture; Gillespie ch. 5)."""
    ratio = f_bounce / f_pitch
    return OlleyRule(
        rule=2,
        passed=ratio < BOUNCE_TO_PITCH_MAX_RATIO,
        message=(
            f"The bounce frequency ({f_bounce:.3f} Hz) is {ratio:.2f} times the pitch frequency "
            f"({f_pitch:.3f} Hz); Olley asks for less than {BOUNCE_TO_PITCH_MAX_RATIO:.1f}."
        ),
    )


def _rule3(modes: tuple[PitchBounceMode, PitchBounceMode]) -> OlleyRule:
    """Rule 3: no coupled frequency above 1.3 Hz (lecture; Gillespie ch. 5)."""
    highest = max(modes, key=lambda mode: mode.frequency_hz)
    return OlleyRule(
        rule=3,
        passed=highest.frequency_hz <= MAX_FREQUENCY_HZ,
        message=(
            f"The highest frequency is {highest.frequency_hz:.3f} Hz ({highest.character}); "
            f"Olley asks for none above {MAX_FREQUENCY_HZ:.1f} Hz."
        ),
    )


def _rule4(roll_frequency_hz: float | None, f_bounce: float, f_pitch: float) -> OlleyRule:
    """Rule 4: the roll frequency within ±20 % of the bounce and pitch frequencies (lecture;
    not assessed without a roll frequency)."""
    if roll_frequency_hz is None:
        return OlleyRule(
            rule=4,
            passed=None,
            message="No roll frequency was given, so rule 4 is not assessed.",
        )
    f_roll = float(roll_frequency_hz)
    close = all(abs(f_roll - f) <= ROLL_TOLERANCE_FRACTION * f for f in (f_bounce, f_pitch))
    return OlleyRule(
        rule=4,
        passed=close,
        message=(
            f"The roll frequency ({f_roll:.3f} Hz) is {(f_roll / f_bounce - 1) * 100:+.1f} % "
            f"from the bounce frequency ({f_bounce:.3f} Hz) and "
            f"{(f_roll / f_pitch - 1) * 100:+.1f} % from the pitch frequency "
            f"({f_pitch:.3f} Hz); Olley asks for both within "
            f"±{ROLL_TOLERANCE_FRACTION * 100:.0f} %."
        ),
    )


def olley_rules(
    vehicle: PitchBounceVehicle, roll_frequency_hz: float | None = None
) -> tuple[OlleyRule, OlleyRule, OlleyRule, OlleyRule]:
    """Check Olley's four rules on a vehicle.

    Parameters
    ----------
    vehicle : PitchBounceVehicle
        The vehicle (ride rates, geometry, mass and pitch inertia).
    roll_frequency_hz : float or None
        Roll natural frequency [Hz], > 0; None when unknown (rule 4 is then not assessed).

    Returns
    -------
    tuple of OlleyRule
        Rules 1 to 4, in order.

    Notes
    -----
    Rule 1. The lecture: "The front suspension should have a 30% lower ride rate than the rear
    suspension in other words, the spring stiffness center should be at least 6,5% of the
    wheelbase behind the CG. This does not prescribe the natural frequencies of the suspension,
    because the mass distribution between front and rear is close to 50-50, but it tells us that
    rear suspension frequency must be greater than the front one." The rule is checked in those
    terms (:func:`ride_frequency_balance`): the rear ride frequency f_r = √(k_r/m_r)/2π must be
    above the front one f_f = √(k_f/m_f)/2π (m_f = m_s l_r/L, m_r = m_s l_f/L the axles' static
    shares of the body), and the stiffness centre e = (k_r l_r − k_f l_f)/(k_f + k_r) = D2/D1
    must lie at least 6.5 % of the wheelbase behind the CG: passed = (f_r > f_f) and
    (e/L >= 0.065).

    Rule 2. f_bounce < 1.2 f_pitch, with the bounce-like and pitch-like coupled modes of
    :func:`olley.physics.pitch_bounce.pitch_bounce_modes`.

    Rule 3. Neither coupled frequency exceeds 1.3 Hz (static deflection of roughly 15 cm).

    Rule 4. |f_roll − f| <= 20 % · f for f the bounce-like and the pitch-like frequency. The
    lecture says only "approximately equal"; the ±20 % band is this implementation's reading.
    Not assessed (passed None) without a roll frequency.

    References
    ----------
    Lecture MECA0525, slides on Olley's rules 1 to 4 and the exercise vehicle; Gillespie,
    *Fundamentals of Vehicle Dynamics*, chapter 5 "Ride" (Olley's criteria).
    """
    if roll_frequency_hz is not None and not (
        isinstance(roll_frequency_hz, (int, float))
        and math.isfinite(roll_frequency_hz)
        and roll_frequency_hz > 0.0
    ):
        raise ValueError(f"roll_frequency_hz must be finite and > 0, got {roll_frequency_hz!r}")
    result = pitch_bounce_modes(vehicle)

    # Rule 1: rear ride frequency above the front one, stiffness centre >= 6.5 % of L behind.
    rule1 = _rule1(ride_frequency_balance(vehicle))

    f_bounce, f_pitch = _bounce_and_pitch(result.modes)
    return (
        rule1,
        _rule2(f_bounce, f_pitch),
        _rule3(result.modes),
        _rule4(roll_frequency_hz, f_bounce, f_pitch),
    )
