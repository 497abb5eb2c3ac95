"""The full car's modes (bounce, pitch, roll and the wheel hops, by energy share) and its
equivalents: the half car of its side view and each corner's quarter car, for Olley's rules
(Wong Fig 7.3 and Fig 7.7; lecture "Pitch and bounce" and Olley's rules).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from olley_shared.vocabulary import (
    FullCarModeName,
)
from scipy.optimize import linear_sum_assignment

from olley.physics._checks import (
    finite_result,
)
from olley.physics.full_car.model import (
    MODE_NAMES,
    FloatArray,
    FullCar,
    FullCarAxle,
    full_car_matrices,
    full_car_state_space,
    roll_stiffness_n_m_per_rad,
)
from olley.physics.half_car.equivalents import pitch_bounce_equivalent
from olley.physics.half_car.model import Axle, HalfCar
from olley.physics.half_car.modes import pair_eigenvalues
from olley.physics.olley_rules import OlleyRule, olley_rules
from olley.physics.quarter_car import QuarterCar


@dataclass(frozen=True)
class FullCarMode:
    """One vibration mode of the full car.

    Attributes
    ----------
    natural_frequency_hz : float
        Damped-mode natural frequency |λ|/2π [Hz] (overdamped: √(λ_a λ_b)/2π).
    damping_ratio : float
        −Re λ/|λ| [-] (overdamped: > 1).
    undamped_frequency_hz : float
        From K v = ω² M v [Hz].
    name : str
        One of :data:`MODE_NAMES`.
    shape : tuple of 7 float
        The undamped shape in :data:`STATE_NAMES` order, its largest component +1.
    """

    natural_frequency_hz: float
    damping_ratio: float
    undamped_frequency_hz: float
    name: FullCarModeName
    shape: tuple[float, ...]


@dataclass(frozen=True)
class FullCarModes:
    """The seven modes of the full car, with the roll figures and Olley's rules.

    Attributes
    ----------
    modes : tuple of FullCarMode
        By increasing undamped frequency.
    roll_frequency_hz : float
        Undamped frequency of the roll mode [Hz].
    roll_stiffness_n_m_per_rad : (float, float)
        Front and rear suspension roll stiffness [N·m/rad].
    front_roll_stiffness_share : float
        K_φf/(K_φf + K_φr) [-].
    olley_rules : tuple of OlleyRule
        Rules 1–3 on the half car of :func:`full_car_equivalents` (its pitch-bounce vehicle),
        rule 4 on the computed roll frequency.
    """

    modes: tuple[FullCarMode, ...]
    roll_frequency_hz: float
    roll_stiffness_n_m_per_rad: tuple[float, float]
    front_roll_stiffness_share: float
    olley_rules: tuple[OlleyRule, OlleyRule, OlleyRule, OlleyRule]


def _characters(car: FullCar, vectors: FloatArray, mass: FloatArray) -> list[FullCarModeName]:
    """Name the undamped modes: one-to-one by the largest share of kinetic energy in the body's
    bounce, pitch and roll and in each axle's in-phase and anti-phase wheel motion."""
    m = np.diag(mass)
    # wheel pairs as their half sum (in phase) and half difference (anti-phase): m_u(a² + b²) =
    # 2 m_u ((a+b)/2)² + 2 m_u ((a−b)/2)²
    fl, fr, rl, rr = vectors[3], vectors[4], vectors[5], vectors[6]
    energy = np.vstack(
        [
            m[0] * vectors[0] ** 2,
            m[1] * vectors[1] ** 2,
            m[2] * vectors[2] ** 2,
            2 * m[3] * ((fl + fr) / 2) ** 2,
            2 * m[3] * ((fl - fr) / 2) ** 2,
            2 * m[5] * ((rl + rr) / 2) ** 2,
            2 * m[5] * ((rl - rr) / 2) ** 2,
        ]
    )
    share = energy / energy.sum(axis=0, keepdims=True)  # (name, mode)
    rows, cols = linear_sum_assignment(-share)
    names: list[FullCarModeName] = ["bounce"] * vectors.shape[1]
    for row, col in zip(rows, cols, strict=True):
        names[col] = MODE_NAMES[row]
    # bounce and pitch share the body's symmetric motion: as for the half car, the mode whose
    # oscillation centre lies inside the wheelbase is the pitch
    body = [j for j, n in enumerate(names) if n in ("bounce", "pitch")]
    if len(body) == 2:

        def inside(j: int) -> bool:
            z, theta = vectors[0, j], vectors[1, j]
            if abs(theta) * car.pitch_radius_of_gyration_m <= 1e-12 * (abs(z) + abs(theta)):
                return False
            return bool(-car.rear_axle_to_cg_m <= z / theta <= car.front_axle_to_cg_m)

        a, b = body
        if inside(a) != inside(b):
            names[a], names[b] = ("pitch", "bounce") if inside(a) else ("bounce", "pitch")
    return names


@finite_result("the full-car modes")
def full_car_modes(car: FullCar) -> FullCarModes:
    """Return the seven modes of the full car, its roll frequency and roll-stiffness split.

    Parameters
    ----------
    car : FullCar
        The vehicle.

    Returns
    -------
    FullCarModes

    Notes
    -----
    Undamped modes from K v = ω² M v (``scipy.linalg.eigh``, M-orthonormal); damped modes from the
    eigenvalues of the state matrix, each matched to the undamped mode that dominates its
    eigenvector (as :func:`olley.physics.half_car.half_car_modes`). A symmetric car's modes split
    into symmetric ones (bounce, pitch, in-phase wheel hops) and antisymmetric ones (roll,
    anti-phase wheel hops); with rigid tires the roll mode is the body alone on its roll
    stiffness, f = √(K_φ/I_x)/2π, K_φ = K_φf + K_φr (:func:`roll_stiffness_n_m_per_rad`).

    References
    ----------
    Wong Fig 7.3; Gillespie ch. 8; lecture, Olley's rule 4.
    """
    mats = full_car_matrices(car)
    omega2, vectors = scipy.linalg.eigh(mats.stiffness, mats.mass)
    omega2 = np.maximum(omega2, 0.0)
    a, _ = full_car_state_space(car)
    eigenvalues, eigenvectors = scipy.linalg.eig(a)
    projection = np.abs(vectors.T @ mats.mass @ eigenvectors[:7, :]).T ** 2
    projection /= projection.sum(axis=1, keepdims=True)
    pairs = pair_eigenvalues(eigenvalues, projection)
    names = _characters(car, vectors, mats.mass)
    modes = []
    for j in range(7):
        lam_a, lam_b = pairs[j]
        omega_n = math.sqrt(max((lam_a * lam_b).real, 0.0))
        zeta = -(lam_a + lam_b).real / (2.0 * omega_n) if omega_n > 0.0 else 1.0
        shape = vectors[:, j] / vectors[int(np.argmax(np.abs(vectors[:, j]))), j]
        modes.append(
            FullCarMode(
                natural_frequency_hz=omega_n / (2.0 * math.pi),
                damping_ratio=float(zeta),
                undamped_frequency_hz=math.sqrt(float(omega2[j])) / (2.0 * math.pi),
                name=names[j],
                shape=tuple(float(v) for v in shape),
            )
        )
    roll = next(mode for mode in modes if mode.name == "roll")
    front, rear = roll_stiffness_n_m_per_rad(car)
    half = full_car_equivalents(car).half_car
    return FullCarModes(
        modes=tuple(modes),
        roll_frequency_hz=roll.undamped_frequency_hz,
        roll_stiffness_n_m_per_rad=(front, rear),
        front_roll_stiffness_share=front / (front + rear),
        olley_rules=olley_rules(pitch_bounce_equivalent(half), roll.undamped_frequency_hz),
    )


@dataclass(frozen=True)
class FullCarEquivalents:
    """The half car of a full car, and each corner's quarter car.

    Attributes
    ----------
    half_car : HalfCar
        Both wheels of each axle together: masses, rates and dampers doubled, the body's mass,
        pitch inertia and CG kept (its roll and the bars drop out).
    corners : tuple of 4 QuarterCar
        Each corner's quarter car in :data:`CORNERS` order: the corner's static share of the body,
        m_s l_r/(2L) at the front and m_s l_f/(2L) at the rear, on that wheel.
    """

    half_car: HalfCar
    corners: tuple[QuarterCar, QuarterCar, QuarterCar, QuarterCar]


def full_car_equivalents(car: FullCar) -> FullCarEquivalents:
    """Return the half car and the four corner quarter cars of a full car.

    Notes
    -----
    With identical left and right roads a symmetric full car does not roll, its left and right
    wheels move together, and it is exactly the half car whose axles hold both wheels (twice each
    per-wheel value); the bars, acting on d_L − d_R only, do nothing.

    References
    ----------
    Wong Fig 7.3 (the 7-dof model) and Fig 7.7 (its side view); lecture, "Quarter car model".
    """

    def both(axle: FullCarAxle) -> Axle:
        return Axle(
            unsprung_mass_kg=2.0 * axle.unsprung_mass_kg,
            spring_rate_n_per_m=2.0 * axle.spring_rate_n_per_m,
            damping_n_s_per_m=2.0 * axle.damping_n_s_per_m,
            tire_rate_n_per_m=2.0 * axle.tire_rate_n_per_m,
            tire_damping_n_s_per_m=2.0 * axle.tire_damping_n_s_per_m,
        )

    half = HalfCar(
        sprung_mass_kg=car.sprung_mass_kg,
        pitch_radius_of_gyration_m=car.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=car.front_axle_to_cg_m,
        rear_axle_to_cg_m=car.rear_axle_to_cg_m,
        front=both(car.front),
        rear=both(car.rear),
    )
    length = car.wheelbase_m

    def corner(axle: FullCarAxle, share: float) -> QuarterCar:
        return QuarterCar(
            sprung_mass_kg=car.sprung_mass_kg * share / 2.0,
            unsprung_mass_kg=axle.unsprung_mass_kg,
            spring_rate_n_per_m=axle.spring_rate_n_per_m,
            tire_rate_n_per_m=axle.tire_rate_n_per_m,
            damping_n_s_per_m=axle.damping_n_s_per_m,
            tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m,
        )

    front = corner(car.front, car.rear_axle_to_cg_m / length)
    rear = corner(car.rear, car.front_axle_to_cg_m / length)
    return FullCarEquivalents(half_car=half, corners=(front, front, rear, rear))
