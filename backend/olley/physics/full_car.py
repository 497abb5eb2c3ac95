"""Full car, 7 dof: body bounce, pitch and roll, and four wheel hops (issue 13).

Wong's 7-dof vehicle model (Wong Fig 7.3): the body on four corners, each a quarter car's
suspension (spring, damper) and tire, with an anti-roll bar per axle. The half car
(:mod:`olley.physics.half_car`) is its side view; the full car adds the roll of the body, the
tracks and the bars, so the roll frequency that Olley's fourth rule compares with the pitch and
bounce frequencies is computed from what a designer sets, and one wheel's bump can be followed.

Coordinates: z is the bounce of the CG, up positive; θ the pitch, as in the half car (a body point
at x, positive towards the front, moves z − x θ); φ the roll, positive when the left side rises (a
body point at y, positive to the left, moves + y φ). So the body point at (x, y) moves
z − x θ + y φ. The corners are front left (l_f, +t_f/2), front right (l_f, −t_f/2), rear left
(−l_r, +t_r/2) and rear right (−l_r, −t_r/2); z_w is each wheel's displacement, up positive, and
z_0 the road under it. All are deviations from the static equilibrium on a flat road.

Each axle's values are those of one wheel (where the half car's axles hold both wheels): the wheel
rate at the wheel, its damper, its unsprung mass and tire. The anti-roll bar of an axle resists
the body's roll relative to that axle with a moment K_arb per radian; between the left and right
suspension deflections d_L, d_R it stores ½ (K_arb/t²)(d_L − d_R)², a rate K_arb/t² on their
difference.

References
----------
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., 2001, §7.2 and Fig 7.3 (the 7-dof vehicle
model). T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, ch. 8 "Roll moment
distribution" (roll stiffness K_φ = k t²/2 + K_arb per axle; the front share of the roll
stiffness). W. F. Milliken & D. L. Milliken, *Race Car Vehicle Dynamics*, 1995, ch. 16 (ride and
roll rates, anti-roll bars as a rate on the left-right difference). Lecture MECA0525, "Pitch and
bounce" and Olley's rules (rule 4: the roll frequency close to the pitch and bounce frequencies).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Final

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import (
    FULL_CAR_CORNERS,
    FULL_CAR_MODE_NAMES,
    FullCarInputs,
    FullCarModeName,
    TrackCoherence,
)
from scipy.optimize import linear_sum_assignment

from olley.physics._checks import (
    finite,
    finite_result,
    frequencies_hz,
    non_negative,
    positive,
    store_floats,
)
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.half_car import (
    Axle,
    HalfCar,
    _pair_eigenvalues,
    check_suspension_fields,
    pitch_bounce_equivalent,
)
from olley.physics.olley_rules import OlleyRule, olley_rules
from olley.physics.quarter_car import QuarterCar
from olley.physics.random_response.band_integrals import (
    RoadSegment,
    mean_squares,
    quadrature_antiderivative,
    road_segments,
)
from olley.physics.random_response.common import (
    lift_off_probabilities,
    refuse_undamped,
    spatial_band,
)
from olley.physics.road_psd import DEFAULT_BAND_CYCLES_PER_M, RoadPsd
from olley.physics.spectral import PoleResidue

ComplexArray = NDArray[np.complex128]
FloatArray = NDArray[np.float64]

MODE_NAMES: Final[tuple[FullCarModeName, ...]] = FULL_CAR_MODE_NAMES
"""The names of the modes, in the order of :func:`_characters`'s energy rows."""

CORNERS: Final[tuple[str, ...]] = FULL_CAR_CORNERS
"""The corners, in the order of the wheels' coordinates and of the road inputs."""

STATE_NAMES: Final[tuple[str, ...]] = (
    "bounce_m",
    "pitch_rad",
    "roll_rad",
    *(f"{c}_wheel_m" for c in CORNERS),
)
"""The full car's coordinates q (and, as their rates, the second half of the state)."""


@dataclass(frozen=True)
class FullCarAxle:
    """One axle of the full car, as the values of one of its two (equal) wheels.

    Attributes
    ----------
    unsprung_mass_kg : float
        Unsprung mass of one wheel [kg], > 0.
    spring_rate_n_per_m : float
        Wheel rate of one corner's suspension spring, at the wheel [N/m], > 0.
    damping_n_s_per_m : float
        One corner's damper, at the wheel [N·s/m], ≥ 0.
    tire_rate_n_per_m : float
        One tire's vertical rate [N/m], > 0.
    tire_damping_n_s_per_m : float
        One tire's damping [N·s/m], ≥ 0.
    anti_roll_bar_rate_n_m_per_rad : float
        The axle's anti-roll bar, as a moment per radian of body roll relative to the axle
        [N·m/rad], ≥ 0.

    References
    ----------
    Wong Fig 7.3; Gillespie ch. 8 (anti-roll bars); Milliken & Milliken ch. 16.
    """

    unsprung_mass_kg: float
    spring_rate_n_per_m: float
    damping_n_s_per_m: float
    tire_rate_n_per_m: float
    tire_damping_n_s_per_m: float = 0.0
    anti_roll_bar_rate_n_m_per_rad: float = 0.0

    def __post_init__(self) -> None:
        check_suspension_fields(self)
        store_floats(self, "anti_roll_bar_rate_n_m_per_rad")
        non_negative("anti_roll_bar_rate_n_m_per_rad", self.anti_roll_bar_rate_n_m_per_rad)


@dataclass(frozen=True)
class FullCar:
    """Full-car parameters.

    Attributes
    ----------
    sprung_mass_kg : float
        Body mass m_s [kg], > 0.
    pitch_radius_of_gyration_m, roll_radius_of_gyration_m : float
        r_y and r_x [m], > 0: I_y = m_s r_y², I_x = m_s r_x².
    front_axle_to_cg_m, rear_axle_to_cg_m : float
        l_f and l_r [m], > 0.
    front_track_m, rear_track_m : float
        t_f and t_r, the distances between the wheel centres of an axle [m], > 0.
    front, rear : FullCarAxle
        Each axle's values, per wheel.

    References
    ----------
    Wong Fig 7.3.
    """

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    roll_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front_track_m: float
    rear_track_m: float
    front: FullCarAxle
    rear: FullCarAxle

    def __post_init__(self) -> None:
        names = (
            "sprung_mass_kg",
            "pitch_radius_of_gyration_m",
            "roll_radius_of_gyration_m",
            "front_axle_to_cg_m",
            "rear_axle_to_cg_m",
            "front_track_m",
            "rear_track_m",
        )
        store_floats(self, *names)
        for name in names:
            positive(name, getattr(self, name))
        if not (isinstance(self.front, FullCarAxle) and isinstance(self.rear, FullCarAxle)):
            raise ValueError("front and rear must be FullCarAxle instances")

    @property
    def wheelbase_m(self) -> float:
        """L = l_f + l_r [m]."""
        return self.front_axle_to_cg_m + self.rear_axle_to_cg_m

    def corners(self) -> tuple[tuple[float, float, FullCarAxle, float], ...]:
        """(x [m], y [m], axle, track [m]) of each corner, in :data:`CORNERS` order."""
        l_f, l_r = self.front_axle_to_cg_m, self.rear_axle_to_cg_m
        t_f, t_r = self.front_track_m, self.rear_track_m
        return (
            (l_f, t_f / 2.0, self.front, t_f),
            (l_f, -t_f / 2.0, self.front, t_f),
            (-l_r, t_r / 2.0, self.rear, t_r),
            (-l_r, -t_r / 2.0, self.rear, t_r),
        )


@dataclass(frozen=True)
class FullCarMatrices:
    """M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 for q of :data:`STATE_NAMES`, z_0 per corner.

    Attributes
    ----------
    mass, damping, stiffness : ndarray, shape (7, 7)
    road_stiffness, road_damping : ndarray, shape (7, 4)
    deflection : ndarray, shape (4, 7)
        S: the corners' suspension deflections d = S q.
    """

    mass: FloatArray
    damping: FloatArray
    stiffness: FloatArray
    road_stiffness: FloatArray
    road_damping: FloatArray
    deflection: FloatArray


def full_car_matrices(car: FullCar) -> FullCarMatrices:
    """Build the mass, damping and stiffness matrices of the full car.

    Parameters
    ----------
    car : FullCar
        The vehicle.

    Returns
    -------
    FullCarMatrices

    Notes
    -----
    With the corners' deflections d = S q, row i of S = (1, −x_i, y_i, −e_i), e_i the unit
    vector of wheel i, the potential energy is::

        V = ½ Σ_i k_i d_i² + ½ Σ_axles (K_arb/t²)(d_L − d_R)² + ½ Σ_i k_t,i (z_w,i − z_0,i)²

    hence K = Sᵀ diag(k) S + Σ_axles (K_arb/t²)(s_L − s_R)ᵀ(s_L − s_R) + the tires on the
    wheels' diagonal; C the same with the dampers (no damping in the bars) and the tires'
    damping; M = diag(m_s, m_s r_y², m_s r_x², m_u,i); K_0 and C_0 put k_t,i z_0,i and
    c_t,i ż_0,i on wheel i.

    References
    ----------
    Wong Fig 7.3 (7-dof model); Milliken & Milliken ch. 16 (the bar as a rate on d_L − d_R).
    """
    corners = car.corners()
    s = np.zeros((4, 7))
    for i, (x, y, _, _) in enumerate(corners):
        s[i, :3] = (1.0, -x, y)
        s[i, 3 + i] = -1.0
    k = np.array([axle.spring_rate_n_per_m for _, _, axle, _ in corners])
    c = np.array([axle.damping_n_s_per_m for _, _, axle, _ in corners])
    k_t = np.array([axle.tire_rate_n_per_m for _, _, axle, _ in corners])
    c_t = np.array([axle.tire_damping_n_s_per_m for _, _, axle, _ in corners])
    stiffness = s.T @ np.diag(k) @ s
    for left, right, axle, track in (
        (0, 1, car.front, car.front_track_m),
        (2, 3, car.rear, car.rear_track_m),
    ):
        difference = s[left] - s[right]
        stiffness += (
            axle.anti_roll_bar_rate_n_m_per_rad / track**2 * np.outer(difference, difference)
        )
    damping = s.T @ np.diag(c) @ s
    wheels = np.arange(3, 7)
    stiffness[wheels, wheels] += k_t
    damping[wheels, wheels] += c_t
    m_s = car.sprung_mass_kg
    mass = np.diag(
        [
            m_s,
            m_s * car.pitch_radius_of_gyration_m**2,
            m_s * car.roll_radius_of_gyration_m**2,
            *(axle.unsprung_mass_kg for _, _, axle, _ in corners),
        ]
    )
    road_stiffness = np.zeros((7, 4))
    road_damping = np.zeros((7, 4))
    road_stiffness[wheels, np.arange(4)] = k_t
    road_damping[wheels, np.arange(4)] = c_t
    return FullCarMatrices(mass, damping, stiffness, road_stiffness, road_damping, s)


def full_car_state_space(car: FullCar) -> tuple[FloatArray, FloatArray]:
    """The state matrix A (14 × 14) and input matrix B (14 × 8: z_0 then ż_0 per corner).

    References
    ----------
    Wong Fig 7.3; the second-order form M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 as
    ẋ = A x + B u with x = (q, q̇).
    """
    m = full_car_matrices(car)
    inverse = 1.0 / np.diag(m.mass)
    a = np.zeros((14, 14))
    a[:7, 7:] = np.eye(7)
    a[7:, :7] = -inverse[:, None] * m.stiffness
    a[7:, 7:] = -inverse[:, None] * m.damping
    b = np.zeros((14, 8))
    b[7:, :4] = inverse[:, None] * m.road_stiffness
    b[7:, 4:] = inverse[:, None] * m.road_damping
    return a, b


def corner_outputs(mats: FullCarMatrices) -> tuple[FloatArray, FloatArray]:
    """The output rows of each corner's suspension travel and dynamic tire force.

    Returns
    -------
    c : ndarray, shape (8, 14)
        On the state x = (q, q̇): the four travels d = S q, then the four tire forces.
    d : ndarray, shape (8, 8)
        On the input u = (z_0, ż_0) per corner.

    Notes
    -----
    The travel is S q; the tire force k_t (z_0 − z_w) + c_t (ż_0 − ż_w) = K_0ᵀ (u_z − q) +
    C_0ᵀ (u_ż − q̇), K_0 and C_0 holding each tire on its wheel's row (compression positive).

    References
    ----------
    Wong Fig 7.3; lecture slide "Quarter car model" (the dynamic tire load).
    """
    c = np.zeros((8, 14))
    d = np.zeros((8, 8))
    c[:4, :7] = mats.deflection
    c[4:, :7] = -mats.road_stiffness.T
    c[4:, 7:] = -mats.road_damping.T
    d[4:, :4] = mats.road_stiffness.T[:, 3:]
    d[4:, 4:] = mats.road_damping.T[:, 3:]
    return c, d


def roll_stiffness_n_m_per_rad(car: FullCar) -> tuple[float, float]:
    """The suspension roll stiffness of the front and rear axles [N·m/rad].

    Notes
    -----
    K_φ = 2 k (t/2)² + K_arb = k t²/2 + K_arb: the two springs at ±t/2 and the bar, for a body
    roll relative to the axle (the tires not included).

    References
    ----------
    Gillespie ch. 8 ("Roll moment distribution"); Milliken & Milliken ch. 16.
    """
    front = car.front.spring_rate_n_per_m * car.front_track_m**2 / 2.0
    rear = car.rear.spring_rate_n_per_m * car.rear_track_m**2 / 2.0
    return (
        front + car.front.anti_roll_bar_rate_n_m_per_rad,
        rear + car.rear.anti_roll_bar_rate_n_m_per_rad,
    )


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
    pairs = _pair_eigenvalues(eigenvalues, projection)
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


def static_corner_loads_n(car: FullCar, gravity_m_s2: float = GRAVITY_M_S2) -> FloatArray:
    """The static tire load of each corner, in :data:`CORNERS` order [N].

    References
    ----------
    Wong §7.2 (static loads from the CG position); symmetric left and right.
    """
    length = car.wheelbase_m
    front = car.sprung_mass_kg * car.rear_axle_to_cg_m / length / 2 + car.front.unsprung_mass_kg
    rear = car.sprung_mass_kg * car.front_axle_to_cg_m / length / 2 + car.rear.unsprung_mass_kg
    loads_kg: FloatArray = np.array([front, front, rear, rear], dtype=np.float64)
    return loads_kg * gravity_m_s2


InputKind = FullCarInputs


@dataclass(frozen=True)
class FullCarResponse:
    """Responses of the full car per metre of left front road input.

    Attributes
    ----------
    frequency_hz : ndarray
    bounce, pitch, roll : ndarray of complex
        [m/m], [rad/m], [rad/m].
    seat_acceleration : ndarray of complex
        Vertical acceleration at the seat (x, y) [(m/s²)/m].
    suspension_travel : ndarray of complex, shape (4, F)
        Each corner's deflection d, :data:`CORNERS` order [m/m].
    dynamic_tire_load : ndarray of complex, shape (4, F)
        Each corner's k_t (z_0 − z_w) + c_t (ż_0 − ż_w) [N/m].
    """

    frequency_hz: FloatArray
    bounce: ComplexArray
    pitch: ComplexArray
    roll: ComplexArray
    seat_acceleration: ComplexArray
    suspension_travel: ComplexArray
    dynamic_tire_load: ComplexArray


@finite_result("the full-car frequency response")
def full_car_response(
    car: FullCar,
    speed_m_s: float,
    frequency_hz: ArrayLike,
    inputs: InputKind,
    seat_position_m: tuple[float, float] = (0.0, 0.0),
) -> FullCarResponse:
    """Return the full car's frequency responses to in-phase or anti-phase road inputs at speed V.

    Parameters
    ----------
    car : FullCar
        The vehicle.
    speed_m_s : float
        V [m/s], > 0.
    frequency_hz : array_like
        Frequencies [Hz], finite and ≥ 0.
    inputs : {"in_phase", "anti_phase"}
        "in_phase": both tracks the same road (z_0L = z_0R, the car's bounce and pitch);
        "anti_phase": opposite roads (z_0R = −z_0L, its roll).
    seat_position_m : (float, float)
        Seat (x forward, y left) from the CG [m].

    Returns
    -------
    FullCarResponse
        Per metre of left road input.

    Notes
    -----
    (K − ω² M + jω C) Q = (K_0 + jω C_0) Z_0 with Z_0 = (1, ±1, e, ±e), e = e^{−jωL/V} the
    wheelbase delay of the rear wheels (lecture, "wheelbase filtering"). The seat at (x, y)
    accelerates −ω² (Z − x Θ + y Φ).

    References
    ----------
    Wong Fig 7.3; lecture "wheelbase filtering" (Gillespie Fig 5.29).
    """
    positive("speed_m_s", speed_m_s)
    x, y = (finite("seat_position_m", v) for v in seat_position_m)
    freq = frequencies_hz(frequency_hz)
    if inputs not in ("in_phase", "anti_phase"):
        raise ValueError('inputs must be "in_phase" or "anti_phase"')
    sign = 1.0 if inputs == "in_phase" else -1.0
    mats = full_car_matrices(car)
    omega = 2.0 * np.pi * freq
    s = 1j * omega
    dynamic = (
        mats.stiffness[None]
        + s[:, None, None] * mats.damping[None]
        - (omega**2)[:, None, None] * mats.mass[None]
    )
    delay = np.exp(-1j * omega * car.wheelbase_m / speed_m_s)
    road = np.stack([np.ones_like(delay), sign * np.ones_like(delay), delay, sign * delay], axis=1)
    forcing = road @ mats.road_stiffness.T + s[:, None] * (road @ mats.road_damping.T)
    q = np.asarray(np.linalg.solve(dynamic, forcing[:, :, None])[:, :, 0], dtype=np.complex128)
    travel = mats.deflection @ q.T  # (4, F)
    k_t, c_t = np.diag(mats.road_stiffness[3:]), np.diag(mats.road_damping[3:])
    tire = k_t[:, None] + s[None, :] * c_t[:, None]
    load = tire * (road.T - q[:, 3:].T)
    return FullCarResponse(
        frequency_hz=freq.copy(),
        bounce=q[:, 0],
        pitch=q[:, 1],
        roll=q[:, 2],
        seat_acceleration=-(omega**2) * (q[:, 0] - x * q[:, 1] + y * q[:, 2]),
        suspension_travel=travel,
        dynamic_tire_load=load,
    )


# --------------------------------------------------------------------------------------------
# Random response on two parallel tracks
# --------------------------------------------------------------------------------------------


class IsotropicRoadError(ValueError):
    """The isotropic coherency model was asked for a road it does not describe."""


def isotropic_coherency(spatial_frequency_cycles_per_m: ArrayLike, track_m: float) -> FloatArray:
    """The ratio S_LR(n)/S(n) of two parallel tracks of an isotropic road with waviness 2.

    Parameters
    ----------
    spatial_frequency_cycles_per_m : array_like
        n [cycle/m], ≥ 0.
    track_m : float
        Distance between the tracks [m], > 0.

    Returns
    -------
    ndarray
        γ(n) = x K₁(x), x = 2π n b: 1 at long wavelengths, falling to 0.60 at x = 1 and 0.12 at
        x = 3 (wavelengths short against the track); real, as the surface is isotropic.

    Notes
    -----
    An isotropic surface whose profiles have the PSD S(n) ∝ n^−2 (ISO 8608's w = 2) has the
    cross-spectral density between parallel tracks b apart S_LR = S · x K₁(x), K₁ the modified
    Bessel function of the second kind (Dodds & Robson 1973; Cebon 1999, §3.3).

    References
    ----------
    Dodds, C. J. & Robson, J. D. (1973), "The description of road surface roughness", J. Sound
    Vib. 31(2), 175–183; Cebon, D., *Handbook of Vehicle-Road Interaction*, 1999, §3.3;
    ``scipy.special.k1``.
    """
    from scipy.special import k1

    positive("track_m", track_m)
    x = 2.0 * np.pi * np.asarray(spatial_frequency_cycles_per_m, dtype=np.float64) * track_m
    with np.errstate(invalid="ignore", over="ignore"):
        value = np.where(x > 0, x * k1(np.where(x > 0, x, 1.0)), 1.0)
    result: FloatArray = np.where(np.isfinite(value), value, 0.0)
    return result


@dataclass(frozen=True)
class FullCarRandomResponse:
    """Random response of the full car on two parallel tracks.

    Attributes
    ----------
    seat_acceleration_rms_m_s2, weighted_seat_acceleration_rms_m_s2 : float
        At the seat (x, y) [m/s²]; the second Wk-weighted (a_w).
    pitch_acceleration_rms_rad_s2, roll_acceleration_rms_rad_s2 : float
        [rad/s²].
    absorbed_power_w : float
        At the seat [W].
    suspension_travel_rms_m, dynamic_tire_load_rms_n, static_tire_load_n,
    dynamic_to_static_load_ratio, lift_off_probability : tuple of 4 float
        Per corner, :data:`CORNERS` order.
    """

    seat_acceleration_rms_m_s2: float
    weighted_seat_acceleration_rms_m_s2: float
    pitch_acceleration_rms_rad_s2: float
    roll_acceleration_rms_rad_s2: float
    absorbed_power_w: float
    suspension_travel_rms_m: tuple[float, float, float, float]
    dynamic_tire_load_rms_n: tuple[float, float, float, float]
    static_tire_load_n: tuple[float, float, float, float]
    dynamic_to_static_load_ratio: tuple[float, float, float, float]
    lift_off_probability: tuple[float, float, float, float]


@finite_result("the full car's random response")
def full_car_random_response(
    car: FullCar,
    road: RoadPsd,
    speed_m_s: float,
    coherence: TrackCoherence = "isotropic",
    seat_position_m: tuple[float, float] = (0.0, 0.0),
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
) -> FullCarRandomResponse:
    """Return the r.m.s. figures of the full car on two parallel random tracks at speed V.

    Parameters
    ----------
    car : FullCar
        The vehicle.
    road : RoadPsd
        Each track's PSD.
    speed_m_s : float
        V [m/s], > 0.
    coherence : {"identical", "independent", "isotropic"}
        The tracks' relation: γ = S_LR/S = 1, 0, or :func:`isotropic_coherency` over the mean
        track (then the road must have waviness 2, as ISO 8608's).
    seat_position_m : (float, float)
        Seat (x forward, y left) from the CG [m].
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m].

    Returns
    -------
    FullCarRandomResponse

    Raises
    ------
    UndampedModeError
        If a mode has no damping.
    ValueError
        If the isotropic model is asked for a road of another waviness.

    Notes
    -----
    The tracks split into their half sum z_s and half difference z_a, uncorrelated when the two
    tracks have the same PSD: S_s = S (1 + γ)/2, S_a = S (1 − γ)/2, and a response
    y = H_s z_s + H_a z_a (H_s: both tracks the same road, the rear wheels delayed by L/V; H_a:
    opposite roads) has S_y = |H_s|² S_s + |H_a|² S_a. Identical tracks (γ = 1) are integrated
    exactly, by the half car's machinery (:func:`olley.physics.random_response.
    half_car_random_figures`); otherwise the trapezoid rule on a log grid refined at every
    resonance (the isotropic γ(n) is not rational, and the opposite-road part is not a sum of
    rational functions that vanish at 0, see :func:`_two_track_mean_squares`).
    The front and rear wheels are taken on the same two tracks, their distance
    the mean of the two axles' tracks.

    References
    ----------
    Newland ch. 7 (responses to several correlated inputs); Dodds & Robson (1973); Cebon (1999)
    §3.3; Wong §7.2 and Fig 7.3; ISO 2631-1 Annex A.
    """
    from olley.physics.comfort import FEET_PER_METRE, absorbed_power_zpk, weighting_zpk
    from olley.physics.spectral import state_space_pole_residue, weighted

    positive("speed_m_s", speed_m_s)
    x, y = (finite("seat_position_m", v) for v in seat_position_m)
    if coherence not in ("identical", "independent", "isotropic"):
        raise ValueError('coherence must be "identical", "independent" or "isotropic"')
    p2 = road.p1 if road.p2 is None else road.p2
    if coherence == "isotropic" and not (
        road.p1 == 2.0 and p2 == 2.0 and road.cutoff_cycles_per_m is None
    ):
        raise IsotropicRoadError(
            'coherence "isotropic" (Dodds & Robson) holds for a road of waviness 2 without a '
            'cut-off, as ISO 8608\'s: use "identical" or "independent" for this road'
        )
    a, b = full_car_state_space(car)
    mats = full_car_matrices(car)
    # outputs: seat, pitch and roll acceleration, 4 travels, 4 tire loads
    c = np.zeros((11, 14))
    d = np.zeros((11, 8))
    c[0] = a[7] - x * a[8] + y * a[9]
    d[0] = b[7] - x * b[8] + y * b[9]
    c[1], d[1] = a[8], b[8]
    c[2], d[2] = a[9], b[9]
    c[3:], d[3:] = corner_outputs(mats)
    # inputs: (front, rear) × (same road on both tracks, opposite roads)
    combos = np.array(
        [[1.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0], [1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -1.0]]
    ).T  # (corner, input)
    g = state_space_pole_residue(
        a[None],
        (b[:, :4] @ combos)[None],
        (b[:, 4:] @ combos)[None],
        c[None],
        (d[:, :4] @ combos)[None],
        (d[:, 4:] @ combos)[None],
    )
    refuse_undamped(g.poles)
    filters = [weighting_zpk("Wk"), absorbed_power_zpk()]
    parts = [weighted(g[:, i], 0, filters) for i in range(4)]
    parts = [parts[0], *(replace(p, poles=parts[0].poles, cache=parts[0].cache) for p in parts[1:])]
    speed = np.array([float(speed_m_s)])
    tau = np.array([car.wheelbase_m / speed_m_s])
    segments = road_segments(road, speed, spatial_band(band_cycles_per_m))
    if coherence == "identical":
        mean_square = mean_squares(parts[0], parts[1], tau, segments, None)[0][0]
    else:
        track = (car.front_track_m + car.rear_track_m) / 2.0
        mean_square = np.zeros(parts[0].direct.shape[1])
        for segment in segments:
            mean_square += _two_track_mean_squares(
                parts, tau, segment, speed_m_s, track if coherence == "isotropic" else None
            )
    rms = np.sqrt(np.maximum(mean_square, 0.0))
    static = static_corner_loads_n(car)
    loads = rms[7:11]
    lift = lift_off_probabilities(loads, static)

    def four(values: FloatArray) -> tuple[float, float, float, float]:
        return (float(values[0]), float(values[1]), float(values[2]), float(values[3]))

    return FullCarRandomResponse(
        seat_acceleration_rms_m_s2=float(rms[0]),
        weighted_seat_acceleration_rms_m_s2=float(rms[11]),
        pitch_acceleration_rms_rad_s2=float(rms[1]),
        roll_acceleration_rms_rad_s2=float(rms[2]),
        absorbed_power_w=float(FEET_PER_METRE**2 * mean_square[12]),
        suspension_travel_rms_m=four(rms[3:7]),
        dynamic_tire_load_rms_n=four(loads),
        static_tire_load_n=four(static),
        dynamic_to_static_load_ratio=four(loads / static),
        lift_off_probability=four(lift),
    )


def _two_track_mean_squares(
    parts: list[PoleResidue],
    tau: FloatArray,
    segment: object,
    speed_m_s: float,
    track_m: float | None,
) -> FloatArray:
    """∫ (|H_s|² (1 + γ) + |H_a|² (1 − γ))/2 S df over one segment of the road, γ the isotropic
    coherency over ``track_m`` (None: independent tracks, γ = 0), by the trapezoid rule of
    :mod:`olley.physics.random_response` on a log grid refined at every resonance.

    The opposite-road part needs it even with γ = 0: its front and rear halves do not vanish at
    ω = 0 apart (a static twist of one axle loads the tires of a four-wheeled car), only their
    delayed sum does, so |H_a|²/ω² has no partial fractions of rational functions alone."""
    seg: RoadSegment = segment  # type: ignore[assignment]
    front_s, rear_s, front_a, rear_a = parts
    delay = tau[:, None]

    def integrand(omega: FloatArray) -> FloatArray:
        s = 1j * omega
        shift = np.exp(-1j * omega * delay)[:, None, :]
        same = front_s.at(s) + rear_s.at(s) * shift
        opposite = front_a.at(s) + rear_a.at(s) * shift
        gamma = (
            np.zeros((omega.shape[0], 1, omega.shape[1]))
            if track_m is None
            else isotropic_coherency(omega / (2.0 * np.pi * speed_m_s), track_m)[:, None, :]
        )
        value: FloatArray = (
            (np.abs(same) ** 2 * (1.0 + gamma) + np.abs(opposite) ** 2 * (1.0 - gamma))
            / 2.0
            * omega[:, None, :] ** -seg.exponent
        )
        return value

    points = np.column_stack([seg.low_rad_s, seg.high_rad_s])
    cumulative = quadrature_antiderivative(
        integrand, front_s.poles, seg.low_rad_s, seg.high_rad_s, points
    )
    result: FloatArray = (seg.coefficient[:, None] * (cumulative[..., 1] - cumulative[..., 0]))[0]
    return result
