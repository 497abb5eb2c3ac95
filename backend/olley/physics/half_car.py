"""Half car, 4 dof: body bounce and pitch, front and rear wheel hop.

The side view of Wong's 7-dof vehicle model (Wong Fig 7.3): the pitch-bounce body of Wong Fig 7.7
on two quarter-car axles. It links the quarter car (one axle) and the pitch-bounce model (rigid
tires, no unsprung mass) of the lecture, and adds the wheelbase delay L/V between the front and
rear road inputs (slide "wheelbase filtering", Gillespie Fig 5.29).

Coordinates (lecture slide "Equation of system dynamics"): z is the bounce of the CG, up positive;
θ is the pitch, such that a body point at x (positive towards the front) moves z − x θ, hence the
front suspension deflection z − l_f θ − z_wf and the rear z + l_r θ − z_wr. z_wf and z_wr are the
wheel (unsprung mass) displacements, up positive. All coordinates are deviations from the static
equilibrium on a flat road, so gravity does not appear in the equations of motion.

References
----------
MECA0525 "Comfort and road holding", slides "Quarter car model", "Pitch and bounce" (equation of
system dynamics) and "wheelbase filtering".
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, Fig 7.3 (7-dof vehicle model),
Fig 7.7 (2-dof pitch-bounce model).
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, Fig 5.29 (wheelbase filtering),
Fig 5.35 (vehicle passing over a bump).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray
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
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar
from olley.physics.sdof import series_rate_n_per_m

AxleName = Literal["front", "rear"]
HalfCarModeCharacter = Literal["bounce", "pitch", "front wheel hop", "rear wheel hop"]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

STATE_NAMES: tuple[str, ...] = (
    "bounce_m",
    "pitch_rad",
    "front_wheel_m",
    "rear_wheel_m",
    "bounce_velocity_m_s",
    "pitch_rate_rad_s",
    "front_wheel_velocity_m_s",
    "rear_wheel_velocity_m_s",
)
"""Order of the states of :func:`half_car_state_space`."""

INPUT_NAMES: tuple[str, ...] = (
    "road_front_m",
    "road_rear_m",
    "road_front_velocity_m_s",
    "road_rear_velocity_m_s",
)
"""Order of the inputs of :func:`half_car_state_space`."""

OUTPUT_NAMES: tuple[str, ...] = (
    "bounce_m",
    "pitch_rad",
    "front_wheel_m",
    "rear_wheel_m",
    "front_suspension_travel_m",
    "rear_suspension_travel_m",
    "front_dynamic_tire_force_n",
    "rear_dynamic_tire_force_n",
    "bounce_acceleration_m_s2",
    "pitch_acceleration_rad_s2",
)
"""Order of the outputs of :func:`half_car_state_space`."""


@dataclass(frozen=True)
class Axle:
    """One axle of the half car: both wheels of that axle lumped together.

    Attributes
    ----------
    unsprung_mass_kg : float
        Unsprung mass of the axle m_u [kg], > 0.
    spring_rate_n_per_m : float
        Suspension spring rate of the axle k_s [N/m] (both wheels), > 0.
    damping_n_s_per_m : float
        Shock-absorber damping of the axle c_s [N·s/m], ≥ 0.
    tire_rate_n_per_m : float
        Tire vertical stiffness of the axle k_t [N/m], > 0.
    tire_damping_n_s_per_m : float
        Tire damping of the axle c_t [N·s/m], ≥ 0.

    References
    ----------
    Lecture slide "Quarter car model" (m_us, k_s, c_sh, k_tr, c_t); Wong Fig 7.3.
    """

    unsprung_mass_kg: float
    spring_rate_n_per_m: float
    damping_n_s_per_m: float
    tire_rate_n_per_m: float
    tire_damping_n_s_per_m: float = 0.0

    def __post_init__(self) -> None:
        check_suspension_fields(self)


def check_suspension_fields(axle: object) -> None:
    """Check and store as floats the suspension fields of an axle (of the half car, or one wheel
    of the full car): masses and rates > 0, dampers ≥ 0, each error naming its field."""
    store_floats(
        axle,
        "unsprung_mass_kg",
        "spring_rate_n_per_m",
        "damping_n_s_per_m",
        "tire_rate_n_per_m",
        "tire_damping_n_s_per_m",
    )
    for name in ("unsprung_mass_kg", "spring_rate_n_per_m", "tire_rate_n_per_m"):
        positive(name, getattr(axle, name))
    for name in ("damping_n_s_per_m", "tire_damping_n_s_per_m"):
        non_negative(name, getattr(axle, name))


@dataclass(frozen=True)
class HalfCar:
    """Half-car (side view) parameters.

    Attributes
    ----------
    sprung_mass_kg : float
        Sprung (body) mass m_s [kg], > 0.
    pitch_radius_of_gyration_m : float
        Pitch radius of gyration r_y [m], > 0; I_y = m_s r_y².
    front_axle_to_cg_m : float
        Distance l_f from the CG to the front axle [m], > 0.
    rear_axle_to_cg_m : float
        Distance l_r from the CG to the rear axle [m], > 0.
    front, rear : Axle
        The front and rear axles.

    References
    ----------
    Lecture slide "Pitch and bounce" (m_s, r_y, l_f, l_r; Wong Fig 7.7) and "Quarter car model".
    """

    sprung_mass_kg: float
    pitch_radius_of_gyration_m: float
    front_axle_to_cg_m: float
    rear_axle_to_cg_m: float
    front: Axle
    rear: Axle

    def __post_init__(self) -> None:
        store_floats(
            self,
            "sprung_mass_kg",
            "pitch_radius_of_gyration_m",
            "front_axle_to_cg_m",
            "rear_axle_to_cg_m",
        )
        positive("sprung_mass_kg", self.sprung_mass_kg)
        positive("pitch_radius_of_gyration_m", self.pitch_radius_of_gyration_m)
        positive("front_axle_to_cg_m", self.front_axle_to_cg_m)
        positive("rear_axle_to_cg_m", self.rear_axle_to_cg_m)
        if not (isinstance(self.front, Axle) and isinstance(self.rear, Axle)):
            raise ValueError("front and rear must be Axle instances")

    @property
    def wheelbase_m(self) -> float:
        """Wheelbase L = l_f + l_r [m]."""
        return self.front_axle_to_cg_m + self.rear_axle_to_cg_m

    @property
    def pitch_inertia_kg_m2(self) -> float:
        """Pitch moment of inertia I_y = m_s r_y² [kg·m²]."""
        return self.sprung_mass_kg * self.pitch_radius_of_gyration_m**2


@dataclass(frozen=True)
class HalfCarMatrices:
    """Second-order matrices of the half car, M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0.

    Attributes
    ----------
    mass : ndarray, shape (4, 4)
        M [kg, kg·m²].
    damping : ndarray, shape (4, 4)
        C [N·s/m, N·m·s/rad, ...].
    stiffness : ndarray, shape (4, 4)
        K [N/m, N·m/rad, ...].
    road_stiffness : ndarray, shape (4, 2)
        K_0 [N/m], maps the road displacements (z0f, z0r) to forces.
    road_damping : ndarray, shape (4, 2)
        C_0 [N·s/m], maps the road velocities (ż0f, ż0r) to forces.
    """

    mass: FloatArray
    damping: FloatArray
    stiffness: FloatArray
    road_stiffness: FloatArray
    road_damping: FloatArray


def _coupling(l_f: FloatArray, l_r: FloatArray, front: FloatArray, rear: FloatArray) -> FloatArray:
    """Suspension (spring or damper) matrices (N, 4, 4) of the body and wheels for rates (front,
    rear), each of shape (N,)."""
    zero = np.zeros_like(front)
    rows = [
        [front + rear, -front * l_f + rear * l_r, -front, -rear],
        [-front * l_f + rear * l_r, front * l_f**2 + rear * l_r**2, front * l_f, -rear * l_r],
        [-front, front * l_f, front, zero],
        [-rear, -rear * l_r, zero, rear],
    ]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def half_car_matrices(car: HalfCar) -> HalfCarMatrices:
    """Build the mass, damping and stiffness matrices of the half car.

    Parameters
    ----------
    car : HalfCar
        The vehicle.

    Returns
    -------
    HalfCarMatrices
        M, C, K, K_0 and C_0 for q = (z [m], θ [rad], z_wf [m], z_wr [m]).

    Notes
    -----
    With the front suspension deflection d_f = z − l_f θ − z_wf, the rear d_r = z + l_r θ − z_wr,
    and the road under the wheels z0f, z0r, the equations of motion are (lecture slide "Equation of
    system dynamics" for the body, slide "Quarter car model" for each wheel)::

        m_s z̈     + c_f ḋ_f + k_f d_f + c_r ḋ_r + k_r d_r = 0
        I_y θ̈     − l_f (c_f ḋ_f + k_f d_f) + l_r (c_r ḋ_r + k_r d_r) = 0
        m_uf z̈_wf − (c_f ḋ_f + k_f d_f) + c_tf (ż_wf − ż0f) + k_tf (z_wf − z0f) = 0
        m_ur z̈_wr − (c_r ḋ_r + k_r d_r) + c_tr (ż_wr − ż0r) + k_tr (z_wr − z0r) = 0

    where k_f, c_f are the front spring and damper, k_tf, c_tf the front tire. In matrix form
    M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 with z_0 = (z0f, z0r)::

        M = diag(m_s, I_y = m_s r_y², m_uf, m_ur)

            | k_f + k_r           −k_f l_f + k_r l_r     −k_f          −k_r        |
        K = | −k_f l_f + k_r l_r   k_f l_f² + k_r l_r²    k_f l_f      −k_r l_r     |
            | −k_f                  k_f l_f               k_f + k_tf    0           |
            | −k_r                 −k_r l_r               0             k_r + k_tr  |

        C = the same with (c_f, c_r, c_tf, c_tr) in place of (k_f, k_r, k_tf, k_tr)

              | 0     0    |          | 0     0    |
        K_0 = | 0     0    |    C_0 = | 0     0    |
              | k_tf  0    |          | c_tf  0    |
              | 0     k_tr |          | 0     c_tr |

    With rigid tires and no unsprung mass the body rows reduce to the lecture's pitch-bounce
    equations with the ride rates k_f, k_r (Wong Fig 7.7).

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce" (equation of system dynamics);
    Wong Fig 7.3 (7-dof model, of which this is the side view) and Fig 7.7.
    """
    batch = half_car_matrices_batch(half_car_arrays(car))
    return HalfCarMatrices(*(getattr(batch, name)[0] for name in HALF_CAR_MATRIX_NAMES))


HALF_CAR_FIELDS: tuple[str, ...] = (
    "sprung_mass_kg",
    "pitch_radius_of_gyration_m",
    "front_axle_to_cg_m",
    "rear_axle_to_cg_m",
    *(
        f"{axle}.{name}"
        for axle in ("front", "rear")
        for name in (
            "unsprung_mass_kg",
            "spring_rate_n_per_m",
            "damping_n_s_per_m",
            "tire_rate_n_per_m",
            "tire_damping_n_s_per_m",
        )
    ),
)
"""The half car's fields, the axles' with dotted names ("front.spring_rate_n_per_m")."""

HALF_CAR_MATRIX_NAMES: tuple[str, ...] = (
    "mass",
    "damping",
    "stiffness",
    "road_stiffness",
    "road_damping",
)


def half_car_arrays(car: HalfCar) -> dict[str, FloatArray]:
    """The fields of one half car as arrays of one value, keyed by :data:`HALF_CAR_FIELDS`."""
    values: dict[str, FloatArray] = {}
    for name in HALF_CAR_FIELDS:
        owner: object = car
        *path, leaf = name.split(".")
        for part in path:
            owner = getattr(owner, part)
        values[name] = np.array([float(getattr(owner, leaf))])
    return values


def half_car_matrices_batch(params: Mapping[str, ArrayLike]) -> HalfCarMatrices:
    """The matrices of :func:`half_car_matrices` for N half cars at once.

    Parameters
    ----------
    params : mapping of str to array_like, shape (N,)
        Every name of :data:`HALF_CAR_FIELDS` (values checked by the caller).

    Returns
    -------
    HalfCarMatrices
        With a leading axis N: M, C, K of shape (N, 4, 4), K_0 and C_0 of shape (N, 4, 2).

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce"; Wong Fig 7.3 and Fig 7.7.
    """
    p = dict(
        zip(
            HALF_CAR_FIELDS,
            np.broadcast_arrays(
                *(np.atleast_1d(np.asarray(params[k], dtype=np.float64)) for k in HALF_CAR_FIELDS)
            ),
            strict=True,
        )
    )
    n = p["sprung_mass_kg"].shape[0]
    l_f, l_r = p["front_axle_to_cg_m"], p["rear_axle_to_cg_m"]
    mass = np.zeros((n, 4, 4))
    mass[:, 0, 0] = p["sprung_mass_kg"]
    mass[:, 1, 1] = p["sprung_mass_kg"] * p["pitch_radius_of_gyration_m"] ** 2
    mass[:, 2, 2] = p["front.unsprung_mass_kg"]
    mass[:, 3, 3] = p["rear.unsprung_mass_kg"]
    stiffness = _coupling(l_f, l_r, p["front.spring_rate_n_per_m"], p["rear.spring_rate_n_per_m"])
    stiffness[:, 2, 2] += p["front.tire_rate_n_per_m"]
    stiffness[:, 3, 3] += p["rear.tire_rate_n_per_m"]
    damping = _coupling(l_f, l_r, p["front.damping_n_s_per_m"], p["rear.damping_n_s_per_m"])
    damping[:, 2, 2] += p["front.tire_damping_n_s_per_m"]
    damping[:, 3, 3] += p["rear.tire_damping_n_s_per_m"]
    road_stiffness = np.zeros((n, 4, 2))
    road_stiffness[:, 2, 0] = p["front.tire_rate_n_per_m"]
    road_stiffness[:, 3, 1] = p["rear.tire_rate_n_per_m"]
    road_damping = np.zeros((n, 4, 2))
    road_damping[:, 2, 0] = p["front.tire_damping_n_s_per_m"]
    road_damping[:, 3, 1] = p["rear.tire_damping_n_s_per_m"]
    return HalfCarMatrices(mass, damping, stiffness, road_stiffness, road_damping)


def half_car_state_space(
    car: HalfCar,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Return the half car as a continuous state-space model ẋ = A x + B u, y = C x + D u.

    Parameters
    ----------
    car : HalfCar
        The vehicle.

    Returns
    -------
    A : ndarray, shape (8, 8)
        State matrix [1/s, 1/s²].
    B : ndarray, shape (8, 4)
        Input matrix.
    C : ndarray, shape (10, 8)
        Output matrix.
    D : ndarray, shape (10, 4)
        Feed-through matrix.

    Notes
    -----
    States (:data:`STATE_NAMES`) x = (z [m], θ [rad], z_wf [m], z_wr [m], ż [m/s], θ̇ [rad/s],
    ż_wf [m/s], ż_wr [m/s]).

    Inputs (:data:`INPUT_NAMES`) u = (z0f [m], z0r [m], ż0f [m/s], ż0r [m/s]): the road
    displacement and the road vertical velocity under each wheel. Tire damping is the only term
    driven by the road velocity: the ż0 columns of B are C_0 and vanish when c_t = 0, so a road
    displacement then enters without its derivative. With tire damping, a piecewise-linear road
    (as in :mod:`olley.physics.simulation`) has a piecewise-constant velocity, which this form
    takes exactly. In the frequency domain, u = (1, e^{−jωL/V}, jω, jω e^{−jωL/V}) per metre of
    front road input.

    Outputs (:data:`OUTPUT_NAMES`) y = (z, θ, z_wf, z_wr, front suspension travel z − l_f θ − z_wf
    [m], rear suspension travel z + l_r θ − z_wr [m], front and rear dynamic tire forces
    k_t (z0 − z_w) + c_t (ż0 − ż_w) [N] (compression positive), z̈ [m/s²], θ̈ [rad/s²]). The
    vertical acceleration of a seat at x is z̈ − x θ̈.

    With M, C, K, K_0, C_0 of :func:`half_car_matrices`::

        A = | 0         I        |     B = | 0          0          |
            | −M⁻¹ K   −M⁻¹ C    |         | M⁻¹ K_0    M⁻¹ C_0    |

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce"; Wong Fig 7.3 and Fig 7.7.
    """
    a, b, c, d = half_car_state_space_batch(half_car_arrays(car))
    return a[0], b[0], c[0], d[0]


def half_car_state_space_batch(
    params: Mapping[str, ArrayLike],
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The state-space model of :func:`half_car_state_space` for N half cars at once.

    Parameters
    ----------
    params : mapping of str to array_like, shape (N,)
        Every name of :data:`HALF_CAR_FIELDS`.

    Returns
    -------
    A (N, 8, 8), B (N, 8, 4), C (N, 10, 8), D (N, 10, 4)

    References
    ----------
    Lecture slides "Quarter car model" and "Pitch and bounce"; Wong Fig 7.3 and Fig 7.7.
    """
    mats = half_car_matrices_batch(params)
    diagonal = np.diagonal(mats.mass, axis1=-2, axis2=-1)
    with np.errstate(over="ignore", divide="ignore"):  # checked just below
        inverse = 1.0 / diagonal
    if not np.all(np.isfinite(inverse)):
        raise ValueError(
            "1/mass overflows a float: a mass or the pitch inertia m_s r_y² is too small"
        )
    n = diagonal.shape[0]
    a = np.zeros((n, 8, 8))
    a[:, :4, 4:] = np.eye(4)
    a[:, 4:, :4] = -inverse[:, :, None] * mats.stiffness
    a[:, 4:, 4:] = -inverse[:, :, None] * mats.damping
    b = np.zeros((n, 8, 4))
    b[:, 4:, :2] = inverse[:, :, None] * mats.road_stiffness
    b[:, 4:, 2:] = inverse[:, :, None] * mats.road_damping

    l_f = np.asarray(params["front_axle_to_cg_m"], dtype=np.float64) * np.ones(n)
    l_r = np.asarray(params["rear_axle_to_cg_m"], dtype=np.float64) * np.ones(n)
    k_tf, c_tf = mats.road_stiffness[:, 2, 0], mats.road_damping[:, 2, 0]
    k_tr, c_tr = mats.road_stiffness[:, 3, 1], mats.road_damping[:, 3, 1]
    c = np.zeros((n, 10, 8))
    d = np.zeros((n, 10, 4))
    c[:, :4, :4] = np.eye(4)
    c[:, 4, 0], c[:, 4, 1], c[:, 4, 2] = 1.0, -l_f, -1.0
    c[:, 5, 0], c[:, 5, 1], c[:, 5, 3] = 1.0, l_r, -1.0
    c[:, 6, 2], c[:, 6, 6] = -k_tf, -c_tf
    d[:, 6, 0], d[:, 6, 2] = k_tf, c_tf
    c[:, 7, 3], c[:, 7, 7] = -k_tr, -c_tr
    d[:, 7, 1], d[:, 7, 3] = k_tr, c_tr
    c[:, 8:10] = a[:, 4:6]
    d[:, 8:10] = b[:, 4:6]
    return a, b, c, d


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


@finite_result("the static axle loads")
def static_axle_loads_n(car: HalfCar, gravity_m_s2: float = GRAVITY_M_S2) -> tuple[float, float]:
    """Return the static tire loads of the front and rear axles.

    Parameters
    ----------
    car : HalfCar
        The vehicle.
    gravity_m_s2 : float
        Acceleration of gravity g [m/s²], > 0.

    Returns
    -------
    tuple of float
        (front, rear) static tire loads [N]: m_s g l_r/L + m_uf g and m_s g l_f/L + m_ur g.

    Notes
    -----
    Moment balance of the body about each axle, plus the weight of the axle's unsprung mass. A
    tire leaves the ground when its dynamic load falls below minus this static load.

    References
    ----------
    Gillespie ch. 5 (road holding: dynamic tire load against the static load); lecture slide
    "Quarter car model" (road holding, dynamic tire load).
    """
    positive("gravity_m_s2", gravity_m_s2)
    front, rear = static_axle_loads_batch_n(half_car_arrays(car), gravity_m_s2)
    return float(front[0]), float(rear[0])


def static_axle_loads_batch_n(
    params: Mapping[str, ArrayLike], gravity_m_s2: float = GRAVITY_M_S2
) -> tuple[FloatArray, FloatArray]:
    """The static axle loads of :func:`static_axle_loads_n` for N half cars [N].

    Parameters
    ----------
    params : mapping of str to array_like, shape (N,)
        The masses and CG distances of :data:`HALF_CAR_FIELDS`.
    gravity_m_s2 : float
        g [m/s²].

    Returns
    -------
    front, rear : ndarray
        (m_s l_r/L + m_uf) g and (m_s l_f/L + m_ur) g [N].

    References
    ----------
    Wong §7.2 (static load per axle from the CG position); lecture slide "Pitch and bounce".
    """
    m_s = np.asarray(params["sprung_mass_kg"], dtype=np.float64)
    l_f = np.asarray(params["front_axle_to_cg_m"], dtype=np.float64)
    l_r = np.asarray(params["rear_axle_to_cg_m"], dtype=np.float64)
    length = l_f + l_r
    front = (m_s * l_r / length + np.asarray(params["front.unsprung_mass_kg"])) * gravity_m_s2
    rear = (m_s * l_f / length + np.asarray(params["rear.unsprung_mass_kg"])) * gravity_m_s2
    return np.asarray(front, dtype=np.float64), np.asarray(rear, dtype=np.float64)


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


def _pair_eigenvalues(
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
    pairs = _pair_eigenvalues(eigenvalues, projection)

    masses = np.diag(mats.mass)
    energy = masses[:, None] * vectors**2  # (dof, mode)
    body_share = (energy[0] + energy[1]) / energy.sum(axis=0)
    body_modes = sorted(np.argsort(body_share)[-2:].tolist())
    wheel_modes = [j for j in range(4) if j not in body_modes]

    centres: list[float | None] = []
    for j in range(4):
        z, theta = vectors[0, j], vectors[1, j]
        scale = abs(z) + abs(theta) * car.pitch_radius_of_gyration_m
        centres.append(
            None
            if abs(theta) * car.pitch_radius_of_gyration_m <= 1e-12 * scale
            else float(z / theta)
        )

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


@dataclass(frozen=True)
class HalfCarResponse:
    """Complex frequency responses of the half car, per metre of road under the front wheel.

    The rear wheel sees the front input delayed by L/V: Z0r = Z0f e^{−jωL/V}.

    Attributes
    ----------
    frequency_hz : ndarray
        Frequencies f [Hz].
    bounce : ndarray of complex
        Z/Z0f [m/m].
    pitch : ndarray of complex
        Θ/Z0f [rad/m].
    seat_acceleration : ndarray of complex
        Vertical acceleration of the body point at ``seat_position_m``, −ω² (Z − x Θ)/Z0f
        [(m/s²)/m].
    front_wheel, rear_wheel : ndarray of complex
        Z_wf/Z0f, Z_wr/Z0f [m/m].
    front_suspension_travel, rear_suspension_travel : ndarray of complex
        (Z − l_f Θ − Z_wf)/Z0f and (Z + l_r Θ − Z_wr)/Z0f [m/m] (body point above the axle minus
        the wheel; positive = extension).
    front_dynamic_tire_load, rear_dynamic_tire_load : ndarray of complex
        (k_t + jω c_t)(Z0 − Z_w)/Z0f [N/m] (tire compression force, positive = more load).
    seat_position_m : float
        Seat position x along the body, from the CG, positive towards the front [m].
    """

    frequency_hz: FloatArray
    bounce: ComplexArray
    pitch: ComplexArray
    seat_acceleration: ComplexArray
    front_wheel: ComplexArray
    rear_wheel: ComplexArray
    front_suspension_travel: ComplexArray
    rear_suspension_travel: ComplexArray
    front_dynamic_tire_load: ComplexArray
    rear_dynamic_tire_load: ComplexArray
    seat_position_m: float


@finite_result("the half-car response")
def half_car_response(
    car: HalfCar,
    speed_m_s: float,
    frequency_hz: ArrayLike,
    seat_position_m: float = 0.0,
) -> HalfCarResponse:
    """Return the frequency responses of the half car driven at speed V over a road.

    Parameters
    ----------
    car : HalfCar
        The vehicle.
    speed_m_s : float
        Vehicle speed V [m/s], > 0.
    frequency_hz : array_like
        Frequencies f [Hz], one-dimensional, finite and ≥ 0.
    seat_position_m : float
        Seat position x from the CG, positive towards the front [m].

    Returns
    -------
    HalfCarResponse
        Complex responses per metre of front road input.

    Notes
    -----
    With q = Q e^{jωt} and the road inputs Z0 = (Z0f, Z0r) = (1, e^{−jωL/V}) (wheelbase delay,
    lecture slide "wheelbase filtering")::

        (K − ω² M + jω C) Q = (K_0 + jω C_0) Z0

    with M, C, K, K_0, C_0 of :func:`half_car_matrices`. The seat acceleration is −ω² (Z − x Θ)
    (a body point at x moves z − x θ), the suspension travels Z − l_f Θ − Z_wf and
    Z + l_r Θ − Z_wr, the dynamic tire loads (k_t + jω c_t)(Z0 − Z_w).

    References
    ----------
    Lecture slides "Pitch and bounce" and "wheelbase filtering" (Δt = L/V; Gillespie Fig 5.29);
    Wong Fig 7.3 and Fig 7.7.
    """
    positive("speed_m_s", speed_m_s)
    finite("seat_position_m", seat_position_m)
    freq = frequencies_hz(frequency_hz)

    mats = half_car_matrices(car)
    omega = 2.0 * np.pi * freq
    s = 1j * omega
    dynamic = (
        mats.stiffness[None, :, :]
        + s[:, None, None] * mats.damping[None, :, :]
        - (omega**2)[:, None, None] * mats.mass[None, :, :]
    )
    with np.errstate(over="ignore"):  # checked just below
        delay_phase = omega * car.wheelbase_m / speed_m_s  # ω L/V [rad]
    if not np.all(np.isfinite(delay_phase)):
        raise ValueError("the wheelbase delay ω L/V overflows a float; use a higher speed_m_s")
    road = np.stack([np.ones_like(s), np.exp(-1j * delay_phase)], axis=1)
    forcing = road @ mats.road_stiffness.T.astype(np.complex128) + s[:, None] * (
        road @ mats.road_damping.T.astype(np.complex128)
    )
    q: ComplexArray = np.linalg.solve(dynamic, forcing[:, :, None])[:, :, 0]
    bounce, pitch, front_wheel, rear_wheel = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    f, r = car.front, car.rear
    front_tire = f.tire_rate_n_per_m + s * f.tire_damping_n_s_per_m
    rear_tire = r.tire_rate_n_per_m + s * r.tire_damping_n_s_per_m
    return HalfCarResponse(
        frequency_hz=freq.copy(),  # not the caller's array: the result stays as computed
        bounce=bounce,
        pitch=pitch,
        seat_acceleration=-(omega**2) * (bounce - seat_position_m * pitch),
        front_wheel=front_wheel,
        rear_wheel=rear_wheel,
        front_suspension_travel=bounce - car.front_axle_to_cg_m * pitch - front_wheel,
        rear_suspension_travel=bounce + car.rear_axle_to_cg_m * pitch - rear_wheel,
        front_dynamic_tire_load=front_tire * (road[:, 0] - front_wheel),
        rear_dynamic_tire_load=rear_tire * (road[:, 1] - rear_wheel),
        seat_position_m=float(seat_position_m),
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
