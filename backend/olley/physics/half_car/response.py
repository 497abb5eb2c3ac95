"""The half car's frequency response with the wheelbase delay L/V between the front and rear
road inputs (slide "wheelbase filtering", Gillespie Fig 5.29; Wong Fig 7.3).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from olley.physics._checks import (
    finite,
    finite_result,
    frequencies_hz,
    positive,
)
from olley.physics.half_car.model import (
    ComplexArray,
    FloatArray,
    HalfCar,
    half_car_matrices,
    half_car_state_space,
)
from olley.physics.peaks import state_space_magnitudes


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


_RESPONSE_ROWS: dict[str, int] = {
    "bounce": 0,
    "pitch": 1,
    "front_wheel": 2,
    "rear_wheel": 3,
    "front_suspension_travel": 4,
    "rear_suspension_travel": 5,
    "front_dynamic_tire_load": 6,
    "rear_dynamic_tire_load": 7,
}
"""The rows of :func:`half_car_state_space`'s outputs of each :class:`HalfCarResponse` curve
(the seat's acceleration is z̈ − x θ̈, rows 8 and 9)."""


def half_car_magnitudes(
    car: HalfCar, speed_m_s: float, seat_position_m: float, curves: Sequence[str]
) -> Callable[[FloatArray], FloatArray]:
    """|H(f)| of the :class:`HalfCarResponse` curves named ``curves``, at any frequencies.

    The same responses as :func:`half_car_response` (per metre of front road, the rear input
    delayed by L/V), from the state space of :func:`half_car_state_space` with the inputs
    u = (1, e^{−jωL/V}, jω, jω e^{−jωL/V}): cheap at any f, for the peaks.

    References
    ----------
    Lecture slides "Pitch and bounce" and "wheelbase filtering" (Gillespie Fig 5.29); Wong
    Fig 7.3 and Fig 7.7.
    """
    positive("speed_m_s", speed_m_s)
    x = finite("seat_position_m", seat_position_m)
    a, b, c, d = half_car_state_space(car)
    seat_c, seat_d = c[8] - x * c[9], d[8] - x * d[9]
    pick_c = [seat_c if name == "seat_acceleration" else c[_RESPONSE_ROWS[name]] for name in curves]
    pick_d = [seat_d if name == "seat_acceleration" else d[_RESPONSE_ROWS[name]] for name in curves]
    delay_s = car.wheelbase_m / speed_m_s

    def road(omega: FloatArray) -> ComplexArray:
        rear = np.exp(-1j * omega * delay_s)
        return np.stack([np.ones_like(rear), rear, 1j * omega, 1j * omega * rear])

    return state_space_magnitudes(a, b, np.stack(pick_c), np.stack(pick_d), road)
