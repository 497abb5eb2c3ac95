"""The half car's four modes, each named by its energy share: bounce, pitch and the two wheel
hops (lecture slide "Pitch and bounce"; Wong Fig 7.3 and Fig 7.7).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.optimize import linear_sum_assignment

from olley.physics._checks import (
    finite_result,
)
from olley.physics.half_car.model import (
    ComplexArray,
    FloatArray,
    HalfCar,
    HalfCarModeCharacter,
    half_car_matrices,
    half_car_state_space,
)


@dataclass(frozen=True)
class HalfCarMode:
    """One vibration mode of the half car.

    Attributes
    ----------
    natural_frequency_hz : float
        Damped-mode natural frequency |λ|/2π [Hz] (for an overdamped mode, √(λ_a λ_b)/2π of its
        two real eigenvalues).
    damping_ratio : float
        Damping ratio −Re λ/|λ| [-] (overdamped: −(λ_a + λ_b)/(2√(λ_a λ_b)) > 1).
    undamped_frequency_hz : float
        Frequency of the undamped mode, from K v = ω² M v [Hz].
    shape : tuple of 4 float
        Undamped mode shape (bounce [m], pitch [rad], front wheel [m], rear wheel [m]), scaled so
        that its largest-magnitude component is +1.
    character : {"bounce", "pitch", "front wheel hop", "rear wheel hop"}
        What the mode mostly is.
    oscillation_centre_m : float or None
        Position x of the body point that stands still in the undamped mode, positive towards the
        front [m]; None when the body does not pitch (pure bounce, centre at infinity).
    """

    natural_frequency_hz: float
    damping_ratio: float
    undamped_frequency_hz: float
    shape: tuple[float, float, float, float]
    character: HalfCarModeCharacter
    oscillation_centre_m: float | None = None


@dataclass(frozen=True)
class HalfCarModes:
    """The four modes of the half car.

    Attributes
    ----------
    modes : tuple of HalfCarMode
        Four modes by increasing undamped frequency: normally bounce and pitch (in either order)
        then the two wheel hops.

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce"; Wong Fig 7.3.
    """

    modes: tuple[HalfCarMode, ...]


def pair_eigenvalues(
    eigenvalues: ComplexArray, scores: FloatArray
) -> list[tuple[complex, complex]]:
    """Give each undamped mode (column of ``scores``) two eigenvalues of the state matrix.

    ``scores[i, j]`` is the share of undamped mode j in the displacement part of eigenvector i.
    A complex pair goes to one mode as a whole; real (overdamped) eigenvalues go two per mode.
    """
    n_modes = scores.shape[1]
    pairs: list[tuple[complex, complex] | None] = [None] * n_modes
    upper = np.flatnonzero(eigenvalues.imag > 0.0)
    real = np.flatnonzero(eigenvalues.imag == 0.0)
    rows, cols = linear_sum_assignment(-scores[upper])
    for row, col in zip(rows, cols, strict=True):
        lam = complex(eigenvalues[upper[row]])
        pairs[col] = (lam, lam.conjugate())
    free = [j for j in range(n_modes) if pairs[j] is None]
    if free:
        doubled = np.repeat(np.asarray(free), 2)
        rows, cols = linear_sum_assignment(-scores[np.ix_(real, doubled)])
        chosen: dict[int, list[complex]] = {j: [] for j in free}
        for row, col in zip(rows, cols, strict=True):
            chosen[int(doubled[col])].append(complex(eigenvalues[real[row]]))
        for j in free:
            first, second = chosen[j]
            pairs[j] = (first, second)
    return [p for p in pairs if p is not None]


def _oscillation_centres(car: HalfCar, vectors: FloatArray) -> list[float | None]:
    """Each mode's oscillation centre x = z/θ [m] (None: pure bounce, θ = 0), Wong Fig 7.7."""
    centres: list[float | None] = []
    for j in range(4):
        z, theta = vectors[0, j], vectors[1, j]
        scale = abs(z) + abs(theta) * car.pitch_radius_of_gyration_m
        centres.append(
            None
            if abs(theta) * car.pitch_radius_of_gyration_m <= 1e-12 * scale
            else float(z / theta)
        )
    return centres


def _characters(
    car: HalfCar, masses: FloatArray, vectors: FloatArray, centres: list[float | None]
) -> dict[int, HalfCarModeCharacter]:
    """Name each mode by its kinetic energy and oscillation centre (see :func:`half_car_modes`,
    lecture slide "Pitch and bounce")."""
    energy = masses[:, None] * vectors**2  # (dof, mode)
    body_share = (energy[0] + energy[1]) / energy.sum(axis=0)
    body_modes = sorted(np.argsort(body_share)[-2:].tolist())
    wheel_modes = [j for j in range(4) if j not in body_modes]
    characters: dict[int, HalfCarModeCharacter] = {}
    l_f, l_r = car.front_axle_to_cg_m, car.rear_axle_to_cg_m

    def inside(centre: float | None) -> bool:
        return centre is not None and -l_r <= centre <= l_f

    first, second = body_modes
    if inside(centres[first]) != inside(centres[second]):
        for j in body_modes:
            characters[j] = "pitch" if inside(centres[j]) else "bounce"
    else:

        def distance(j: int) -> float:
            centre = centres[j]
            return math.inf if centre is None else abs(centre)

        far, near = sorted(body_modes, key=distance, reverse=True)
        characters[far], characters[near] = "bounce", "pitch"
    front_share = energy[2, wheel_modes] / (energy[2, wheel_modes] + energy[3, wheel_modes])
    front_hop = wheel_modes[int(np.argmax(front_share))]
    for j in wheel_modes:
        characters[j] = "front wheel hop" if j == front_hop else "rear wheel hop"
    return characters


@finite_result("the half-car modes")
def half_car_modes(car: HalfCar) -> HalfCarModes:
    """Return the four modes of the half car: frequencies, damping ratios, shapes, characters.

    Parameters
    ----------
    car : HalfCar
        The vehicle.

    Returns
    -------
    HalfCarModes
        Four :class:`HalfCarMode` (natural and undamped frequencies [Hz], damping ratio [-],
        shape (bounce [m], pitch [rad], front wheel [m], rear wheel [m]), character and
        oscillation centre [m]), by increasing undamped frequency.

    Notes
    -----
    Undamped modes: the generalised eigenproblem K v = ω² M v (``scipy.linalg.eigh``), with M, K of
    :func:`half_car_matrices`. Damped modes: the eigenvalues λ of the state matrix A of
    :func:`half_car_state_space`; a complex pair gives the natural frequency |λ|/2π and the damping
    ratio −Re λ/|λ|. Each eigenvalue is matched to the undamped mode that dominates its
    eigenvector (projection on the M-orthonormal undamped modes, one-to-one assignment).

    Character: the two modes whose kinetic energy is most in the body (m_s z² + I_y θ² against
    m_uf z_wf² + m_ur z_wr²) are the body modes. Like the pitch-bounce model, a body mode is
    bounce-like when its oscillation centre x = z/θ lies outside the wheelbase (−l_r ≤ x ≤ l_f is
    inside) or at infinity, and pitch-like when it lies inside; if both centres fall on the same
    side, the mode with the farther centre is called bounce and the other pitch. Of the two wheel
    modes, the one with the larger share of front-wheel kinetic energy is the front wheel hop.

    References
    ----------
    Lecture slides "Quarter car model" (body and wheel-hop modes) and "Pitch and bounce"
    (oscillation centres, Wong Fig 7.7 and Fig 7.19); Wong Fig 7.3.
    """
    mats = half_car_matrices(car)
    omega2, vectors = scipy.linalg.eigh(mats.stiffness, mats.mass)  # M-orthonormal columns
    omega2 = np.maximum(omega2, 0.0)
    a, _, _, _ = half_car_state_space(car)
    eigenvalues, eigenvectors = scipy.linalg.eig(a)
    projection = np.abs(vectors.T @ mats.mass @ eigenvectors[:4, :]).T ** 2  # (8, 4)
    projection /= projection.sum(axis=1, keepdims=True)
    pairs = pair_eigenvalues(eigenvalues, projection)

    centres = _oscillation_centres(car, vectors)
    characters = _characters(car, np.diag(mats.mass), vectors, centres)
    modes = []
    for j in range(4):
        lam_a, lam_b = pairs[j]
        omega_n = math.sqrt(max((lam_a * lam_b).real, 0.0))
        zeta = -(lam_a + lam_b).real / (2.0 * omega_n) if omega_n > 0.0 else 1.0
        shape = vectors[:, j] / vectors[int(np.argmax(np.abs(vectors[:, j]))), j]
        modes.append(
            HalfCarMode(
                natural_frequency_hz=omega_n / (2.0 * math.pi),
                damping_ratio=float(zeta),
                undamped_frequency_hz=math.sqrt(float(omega2[j])) / (2.0 * math.pi),
                shape=(float(shape[0]), float(shape[1]), float(shape[2]), float(shape[3])),
                character=characters[j],
                oscillation_centre_m=centres[j],
            )
        )
    return HalfCarModes(modes=tuple(modes))
