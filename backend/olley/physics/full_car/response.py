"""The full car's frequency response to the road under one or both tracks (Wong Fig 7.3;
lecture "Pitch and bounce").
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from olley_shared.vocabulary import (
    FullCarInputs,
)

from olley.physics._checks import (
    finite,
    finite_result,
    frequencies_hz,
    positive,
)
from olley.physics.full_car.model import (
    ComplexArray,
    FloatArray,
    FullCar,
    corner_outputs,
    full_car_matrices,
    full_car_state_space,
)
from olley.physics.peaks import state_space_magnitudes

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


def full_car_magnitudes(
    car: FullCar,
    speed_m_s: float,
    inputs: InputKind,
    seat_position_m: tuple[float, float],
    curves: Sequence[str],
) -> Callable[[FloatArray], FloatArray]:
    """|H(f)| of the :class:`FullCarResponse` curves named ``curves``, at any frequencies.

    ``"suspension_travel"`` and ``"dynamic_tire_load"`` give four rows each (the corners, in
    :data:`CORNERS` order), the others one. The same responses as :func:`full_car_response`,
    from the state space of :func:`full_car_state_space` with the corner inputs
    z_0 = (1, ±1, e, ±e), e = e^{−jωL/V}, and their rates jω z_0: cheap at any f, for the peaks.

    References
    ----------
    Wong Fig 7.3; lecture "wheelbase filtering" (Gillespie Fig 5.29).
    """
    positive("speed_m_s", speed_m_s)
    x, y = (finite("seat_position_m", v) for v in seat_position_m)
    if inputs not in ("in_phase", "anti_phase"):
        raise ValueError('inputs must be "in_phase" or "anti_phase"')
    a, b = full_car_state_space(car)
    corner_c, corner_d = corner_outputs(full_car_matrices(car))
    unit = np.eye(14)
    rows: dict[str, tuple[FloatArray, FloatArray]] = {
        "bounce": (unit[:1], np.zeros((1, 8))),
        "pitch": (unit[1:2], np.zeros((1, 8))),
        "roll": (unit[2:3], np.zeros((1, 8))),
        "seat_acceleration": (
            (a[7] - x * a[8] + y * a[9])[None],
            (b[7] - x * b[8] + y * b[9])[None],
        ),
        "suspension_travel": (corner_c[:4], corner_d[:4]),
        "dynamic_tire_load": (corner_c[4:], corner_d[4:]),
    }
    c = np.concatenate([rows[name][0] for name in curves])
    d = np.concatenate([rows[name][1] for name in curves])
    sign = 1.0 if inputs == "in_phase" else -1.0
    delay_s = car.wheelbase_m / speed_m_s

    def road(omega: FloatArray) -> ComplexArray:
        rear = np.exp(-1j * omega * delay_s)
        z0 = np.stack([np.ones_like(rear), sign * np.ones_like(rear), rear, sign * rear])
        return np.concatenate([z0, 1j * omega * z0])

    return state_space_magnitudes(a, b, c, d, road)
