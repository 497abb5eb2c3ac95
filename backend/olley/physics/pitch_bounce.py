"""Two-dof pitch-bounce model of the sprung body (lecture; Wong Fig 7.7).

Equations of motion (lecture MECA0525, slide "Equation of system dynamics"), z the bounce of the
CG (up positive), θ the pitch, the front suspension deflecting z − l_f θ and the rear z + l_r θ::

    m_s z'' + k_f (z − l_f θ − z_f) + k_r (z + l_r θ − z_r) = 0
    I_y θ'' − k_f l_f (z − l_f θ − z_f) + k_r l_r (z + l_r θ − z_r) = 0

A point at x along the body (positive towards the front) moves z − x θ.

References
----------
Lecture MECA0525 "Comfort and road holding", slides "Vehicle model for pitch and bounce motions"
to the exercise; J.Y. Wong, *Theory of Ground Vehicles*, Fig 7.7 (two dof model for bounce and
pitch) and Fig 7.19 (oscillation centres).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal

from olley.physics._checks import finite_result, positive

Character = Literal["bounce", "pitch"]

UNCOUPLED_RELATIVE_TOLERANCE = 1e-12
"""|D2| <= this × D1 × wheelbase counts as D2 = 0 (k_f l_f = k_r l_r): uncoupled motions."""


@dataclass(frozen=True)
class PitchBounceVehicle:
    """Pitch-bounce vehicle parameters (lecture slide "Equation of system dynamics", Wong Fig 7.7).

    Attributes
    ----------
    sprung_mass_kg : float
        Sprung mass m_s [kg], > 0.
    pitch_radius_of_gyration_m : float
        Pitch radius of gyration r_y [m], > 0; I_y = m_s r_y².
    front_axle_to_cg_m : float
        Distance l_f from the front axle to the CG [m], > 0.
    rear_axle_to_cg_m : float
        Distance l_r from the rear axle to the CG [m], > 0.
    front_ride_rate_n_per_m : float
        Front ride rate k_f (the axle's spring and tire in series) [N/m], > 0.
    rear_ride_rate_n_per_m : float
        Rear ride rate k_r [N/m], > 0.

    Raises
    ------
    ValueError
        If a value is not finite or not > 0.
    """

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front_ride_rate_n_per_m: float
    rear_ride_rate_n_per_m: float

    def __post_init__(self) -> None:
        for field in fields(self):
            # stored as float: numpy scalars become plain floats
            object.__setattr__(self, field.name, positive(field.name, getattr(self, field.name)))

    @property
    def wheelbase_m(self) -> float:
        """Wheelbase L = l_f + l_r [m]."""
        return self.front_axle_to_cg_m + self.rear_axle_to_cg_m


@dataclass(frozen=True)
class PitchBounceMode:
    """One coupled pitch-bounce mode.

    Attributes
    ----------
    frequency_hz : float
        Undamped natural frequency [Hz].
    oscillation_centre_m : float or None
        Signed distance of the node (the point that stands still) from the CG [m], positive
        towards the front axle; None when the node is at infinity (pure bounce).
    character : {"bounce", "pitch"}
        "bounce" when the centre lies outside the wheelbase (or at infinity), "pitch" inside.
    """

    frequency_hz: float
    oscillation_centre_m: float | None
    character: Character


@dataclass(frozen=True)
class PitchBounceModes:
    """Pitch-bounce coefficients, uncoupled and coupled frequencies.

    Attributes
    ----------
    d1_per_s2 : float
        D1 = (k_f + k_r)/m_s [1/s²].
    d2_m_per_s2 : float
        D2 = (k_r l_r − k_f l_f)/m_s [m/s²].
    d3_per_s2 : float
        D3 = (k_f l_f² + k_r l_r²)/I_y [1/s²].
    uncoupled_bounce_frequency_hz : float
        √D1/2π [Hz].
    uncoupled_pitch_frequency_hz : float
        √D3/2π [Hz].
    modes : tuple of PitchBounceMode
        The two coupled modes, lowest frequency first.
    """

    d1_per_s2: float
    d2_m_per_s2: float
    d3_per_s2: float
    uncoupled_bounce_frequency_hz: float
    uncoupled_pitch_frequency_hz: float
    modes: tuple[PitchBounceMode, PitchBounceMode]


@finite_result("D1, D2 and D3")
def pitch_bounce_coefficients(vehicle: PitchBounceVehicle) -> tuple[float, float, float]:
    """The lecture's coefficients D1, D2, D3.

    Parameters
    ----------
    vehicle : PitchBounceVehicle
        The vehicle.

    Returns
    -------
    tuple of float
        (D1 [1/s²], D2 [m/s²], D3 [1/s²]).

    Notes
    -----
    D1 = (k_f + k_r)/m_s,  D2 = (k_r l_r − k_f l_f)/m_s,  D3 = (k_f l_f² + k_r l_r²)/(m_s r_y²),
    so that z'' + D1 z + D2 θ = 0 and θ'' + D3 θ + (D2/r_y²) z = 0.

    References
    ----------
    Lecture MECA0525, slide "Let's define D1, D2, D3"; Wong, *Theory of Ground Vehicles*,
    Fig 7.7.
    """
    m = vehicle.sprung_mass_kg
    k_f, k_r = vehicle.front_ride_rate_n_per_m, vehicle.rear_ride_rate_n_per_m
    l_f, l_r = vehicle.front_axle_to_cg_m, vehicle.rear_axle_to_cg_m
    r_y = vehicle.pitch_radius_of_gyration_m
    d1 = (k_f + k_r) / m
    d2 = (k_r * l_r - k_f * l_f) / m
    d3 = (k_f * l_f**2 + k_r * l_r**2) / (m * r_y**2)
    return d1, d2, d3


def _outside_measure(vehicle: PitchBounceVehicle, centre_m: float) -> float:
    # (l0 − l_f)(l0 + l_r) / (l0² + L²): > 0 when the node lies outside the wheelbase (both
    # axles move the same way), < 0 inside, bounded by 1 in magnitude.
    l_f, l_r, wheelbase = vehicle.front_axle_to_cg_m, vehicle.rear_axle_to_cg_m, vehicle.wheelbase_m
    return (centre_m - l_f) * (centre_m + l_r) / (centre_m**2 + wheelbase**2)


def _characters(
    vehicle: PitchBounceVehicle, centres_m: tuple[float, float]
) -> tuple[Character, Character]:
    measures = [_outside_measure(vehicle, centre) for centre in centres_m]
    if max(abs(m) for m in measures) <= 1e-9:
        # Both nodes on the axles (r_y² = l_f l_r): the farther node from the CG is "bounce".
        bounce = 0 if abs(centres_m[0]) >= abs(centres_m[1]) else 1
    else:
        bounce = 0 if measures[0] > measures[1] else 1
    return ("bounce", "pitch") if bounce == 0 else ("pitch", "bounce")


def _coupled_modes(
    vehicle: PitchBounceVehicle, d1: float, d2: float, d3: float, r_y_sq: float
) -> list[PitchBounceMode]:
    """The two coupled modes: ω² = (D1 + D3)/2 ∓ √((D1 − D3)²/4 + D2²/r_y²) and the centres
    l0 = D2/(ω² − D1), without cancellation (see :func:`pitch_bounce_modes`; lecture slides
    "Characteristic equation" and "oscillation center", Wong Fig 7.7)."""
    half_gap = 0.5 * (d3 - d1)
    coupling_sq = d2 * d2 / r_y_sq
    root = math.hypot(half_gap, d2 / vehicle.pitch_radius_of_gyration_m)
    # ω² − D1 = half_gap ∓ root: the one with the sign of half_gap has no cancellation.
    large = half_gap + math.copysign(root, half_gap)
    small = -coupling_sq / large
    shifts = sorted((large, small))  # ω1² − D1 < 0 < ω2² − D1
    centres = (d2 / shifts[0], d2 / shifts[1])
    characters = _characters(vehicle, centres)
    # ω2² = D1 + (ω2² − D1) adds two positive numbers; ω1² from the product of the roots,
    # D1 D3 − D2²/r_y² = k_f k_r L²/(m_s² r_y²) (Lagrange's identity, no cancellation).
    w2_sq = d1 + shifts[1]
    product = (
        vehicle.front_ride_rate_n_per_m
        * vehicle.rear_ride_rate_n_per_m
        * (vehicle.wheelbase_m / (vehicle.sprung_mass_kg * vehicle.pitch_radius_of_gyration_m)) ** 2
    )
    frequencies = (math.sqrt(product / w2_sq), math.sqrt(w2_sq))
    return [
        PitchBounceMode(frequency / (2.0 * math.pi), centre, character)
        for frequency, centre, character in zip(frequencies, centres, characters, strict=True)
    ]


@finite_result("the pitch-bounce modes")
def pitch_bounce_modes(vehicle: PitchBounceVehicle) -> PitchBounceModes:
    """Coupled pitch and bounce frequencies and oscillation centres.

    Parameters
    ----------
    vehicle : PitchBounceVehicle
        The vehicle.

    Returns
    -------
    PitchBounceModes
        D1, D2, D3, the uncoupled frequencies [Hz] and the two coupled modes, lowest frequency
        first, each with its oscillation centre [m] and its character.

    Notes
    -----
    Derivation. With z = Z cos ωt and θ = Θ cos ωt the equations of motion give

        (D1 − ω²) Z + D2 Θ = 0,    (D2/r_y²) Z + (D3 − ω²) Θ = 0,

    and the determinant of this system is the characteristic equation

        ω⁴ − (D1 + D3) ω² + (D1 D3 − D2²/r_y²) = 0.

    (The lecture slide prints D1 D3 − D2/r_y²; the determinant has D2 · D2/r_y², and the slide's
    own root formulas and its exercise, 0.89 and 1.04 Hz, use D2²/r_y².) Its roots are

        ω² = (D1 + D3)/2 ∓ √((D1 − D3)²/4 + D2²/r_y²).

    The first equation gives Z/Θ = D2/(ω² − D1): the point x = Z/Θ stands still
    (z − x θ = 0), so the oscillation centre is l0 = D2/(ω² − D1). To avoid cancellation, the
    larger of the two values ω² − D1 is computed directly and the smaller from their product
    (ω1² − D1)(ω2² − D1) = −D2²/r_y²; likewise ω1² = (k_f k_r L²/(m_s² r_y²))/ω2², the
    constant term written by Lagrange's identity. Consequence: l01 l02 = −r_y² (the two mode
    shapes are orthogonal with respect to the mass matrix).

    Character: "bounce" when the centre lies outside the wheelbase (l0 < −l_r or l0 > l_f:
    both axles move the same way), "pitch" inside. In axle coordinates the stiffness matrix is
    diag(k_f, k_r), and the modes are orthogonal with respect to it:
    k_f a1 a2 + k_r b1 b2 = 0 for the front (a) and rear (b) axle motions. So if one mode moves
    both axles the same way, the other moves them oppositely: there is always exactly one
    bounce-like and one pitch-like mode. The code labels "bounce" the mode with the larger
    (l0 − l_f)(l0 + l_r)/(l0² + L²), which is robust to round-off. The one exception is
    r_y² = l_f l_r (Olley's dynamic index 1), where both nodes sit on the axles (l01 = −l_r,
    l02 = l_f); the mode whose node is farther from the CG is then called "bounce".

    Uncoupled case: when |D2| <= 1e-12 · D1 · L (k_f l_f = k_r l_r up to round-off) the modes
    are pure bounce at √D1 (centre None, at infinity) and pure pitch at √D3 (centre 0.0, the
    CG).

    References
    ----------
    Lecture MECA0525, slides "Equation of system dynamics", "Characteristic equation",
    "oscillation center" and the exercise (2120 kg, r_y 1.33 m: 0.89 and 1.04 Hz,
    l01 = −2.09 m, l02 = +0.84 m); Wong, *Theory of Ground Vehicles*, Fig 7.7 and Fig 7.19.
    """
    d1, d2, d3 = pitch_bounce_coefficients(vehicle)
    r_y_sq = vehicle.pitch_radius_of_gyration_m**2
    f_bounce = math.sqrt(d1) / (2.0 * math.pi)
    f_pitch = math.sqrt(d3) / (2.0 * math.pi)

    modes: list[PitchBounceMode]
    if abs(d2) <= UNCOUPLED_RELATIVE_TOLERANCE * d1 * vehicle.wheelbase_m:
        modes = [
            PitchBounceMode(f_bounce, None, "bounce"),
            PitchBounceMode(f_pitch, 0.0, "pitch"),
        ]
    else:
        modes = _coupled_modes(vehicle, d1, d2, d3, r_y_sq)
    modes.sort(key=lambda mode: mode.frequency_hz)
    return PitchBounceModes(
        d1_per_s2=d1,
        d2_m_per_s2=d2,
        d3_per_s2=d3,
        uncoupled_bounce_frequency_hz=f_bounce,
        uncoupled_pitch_frequency_hz=f_pitch,
        modes=(modes[0], modes[1]),
    )
