"""The 4-dof half car (Wong Fig 7.3, side view): its axles and body, the mass, damping and
stiffness matrices (lecture slide "Equation of system dynamics"), the state space, one design or
many at once, and the static axle loads.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from olley.physics._checks import (
    finite_result,
    non_negative,
    positive,
    store_floats,
)
from olley.physics.constants import GRAVITY_M_S2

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
