"""The 7-dof full car (Wong Fig 7.3): its parameters, the mass, damping and stiffness
matrices with the anti-roll bars, the state space, the corner outputs, the roll stiffness
(Gillespie ch. 8) and the static corner loads.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import NDArray
from olley_shared.vocabulary import (
    FULL_CAR_CORNERS,
    FULL_CAR_MODE_NAMES,
    FullCarModeName,
)

from olley.physics._checks import (
    non_negative,
    positive,
    store_floats,
)
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.half_car.model import check_suspension_fields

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
