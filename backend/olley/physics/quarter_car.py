"""Two-dof quarter car: modes, frequency responses and parameter studies.

Equations of motion (lecture MECA0525, slide "Quarter car model: dynamic equations of the two
dof system"), z1 the body (sprung mass), z2 the wheel (unsprung mass), z0 the road, all up
positive and measured from static equilibrium::

    m_s z1'' + c_sh (z1' − z2') + k_s (z1 − z2) = 0
    m_us z2'' + c_sh (z2' − z1') + k_s (z2 − z1) + c_t z2' + k_tr z2 = c_t z0' + k_tr z0

Symbols: m_s = ``sprung_mass_kg``, m_us = ``unsprung_mass_kg``, k_s = ``spring_rate_n_per_m``,
k_tr = ``tire_rate_n_per_m``, c_sh = ``damping_n_s_per_m``, c_t = ``tire_damping_n_s_per_m``.

References
----------
Lecture MECA0525 "Comfort and road holding", quarter-car slides; J.Y. Wong, *Theory of Ground
Vehicles*, Fig 7.6 (2-dof quarter-car model) and section 7.2.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import QUARTER_CAR_PARAMETERS, QuarterCarParameter

from olley.physics._checks import finite_result, frequencies_hz, non_negative, positive
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.peaks import state_space_magnitudes
from olley.physics.sdof import series_rate_n_per_m
from olley.physics.spectral import PoleResidue

ComplexArray = NDArray[np.complex128]
FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class QuarterCar:
    """Quarter-car parameters (lecture slide "Quarter car model").

    Attributes
    ----------
    sprung_mass_kg : float
        Sprung mass m_s [kg], > 0.
    unsprung_mass_kg : float
        Unsprung mass m_us [kg], > 0.
    spring_rate_n_per_m : float
        Suspension spring rate k_s [N/m], > 0.
    tire_rate_n_per_m : float
        Tire vertical stiffness k_tr [N/m], > 0.
    damping_n_s_per_m : float
        Suspension (shock absorber) damping c_sh [N·s/m], >= 0.
    tire_damping_n_s_per_m : float
        Tire damping c_t [N·s/m], >= 0.

    Raises
    ------
    ValueError
        If a value is not finite, a mass or rate is not > 0, or a damping is negative.
    """

    sprung_mass_kg: float
    unsprung_mass_kg: float
    spring_rate_n_per_m: float
    tire_rate_n_per_m: float
    damping_n_s_per_m: float = 0.0
    tire_damping_n_s_per_m: float = 0.0

    def __post_init__(self) -> None:
        for field in fields(self):
            check = non_negative if "damping" in field.name else positive
            # stored as float: numpy scalars become plain floats
            object.__setattr__(self, field.name, check(field.name, getattr(self, field.name)))


QUARTER_CAR_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(QuarterCar))
"""The fields of :class:`QuarterCar`, in the order of :func:`quarter_car_state_space_batch`."""


@dataclass(frozen=True)
class Mode:
    """One damped vibration mode.

    Attributes
    ----------
    natural_frequency_hz : float
        Natural frequency ω_n/2π [Hz]; |λ|/2π for a complex eigenvalue pair λ, λ̄.
    damping_ratio : float
        Damping ratio ζ [-]; −Re λ/|λ| for a complex pair, > 1 for an overdamped mode.
    """

    natural_frequency_hz: float
    damping_ratio: float


@dataclass(frozen=True)
class QuarterCarModes:
    """Natural frequencies and modes of a quarter car.

    Attributes
    ----------
    body_frequency_hz : float
        Exact undamped body (sprung-mass) frequency f_n1 [Hz], from the characteristic equation.
    wheel_hop_frequency_hz : float
        Exact undamped wheel-hop frequency f_n2 [Hz].
    body_frequency_approx_hz : float
        Approximate body frequency (1/2π)√(k*/m_s), k* = k_s k_tr/(k_s + k_tr) [Hz].
    wheel_hop_frequency_approx_hz : float
        Approximate wheel-hop frequency (1/2π)√((k_s + k_tr)/m_us) [Hz].
    modes : tuple of Mode
        The two damped modes, the lower natural frequency (body) first.
    """

    body_frequency_hz: float
    wheel_hop_frequency_hz: float
    body_frequency_approx_hz: float
    wheel_hop_frequency_approx_hz: float
    modes: tuple[Mode, Mode]


@dataclass(frozen=True)
class QuarterCarResponse:
    """Complex frequency responses of a quarter car to a road displacement Z0.

    Every array has the shape of ``frequency_hz`` and is per metre of road amplitude. Use
    :func:`magnitude_and_phase` for magnitude and phase.

    Attributes
    ----------
    frequency_hz : ndarray
        Excitation frequencies [Hz].
    body : ndarray of complex
        Body transmissibility Z1/Z0 [m/m].
    wheel : ndarray of complex
        Wheel transmissibility Z2/Z0 [m/m].
    suspension_travel : ndarray of complex
        Suspension travel (Z1 − Z2)/Z0 [m/m], positive = extension.
    tire_deflection : ndarray of complex
        (Z2 − Z0)/Z0 [m/m], negative = tire compressed.
    dynamic_tire_load : ndarray of complex
        Dynamic tire load (k_tr + jω c_t)(Z0 − Z2)/Z0 [N/m], positive = more load on the road.
    body_acceleration : ndarray of complex
        Body acceleration (jω)² Z1/Z0 = −ω² Z1/Z0 [(m/s²)/m].
    """

    frequency_hz: FloatArray
    body: ComplexArray
    wheel: ComplexArray
    suspension_travel: ComplexArray
    tire_deflection: ComplexArray
    dynamic_tire_load: ComplexArray
    body_acceleration: ComplexArray


QUARTER_CAR_STATES: tuple[str, ...] = (
    "body_displacement_m",
    "wheel_displacement_m",
    "body_velocity_m_s",
    "wheel_velocity_m_s",
)
"""State order of :func:`quarter_car_state_space`: x = [z1, z2, z1', z2']."""

QUARTER_CAR_INPUTS: tuple[str, ...] = ("road_displacement_m", "road_velocity_m_s")
"""Input order of :func:`quarter_car_state_space`: u = [z0, z0']."""

QUARTER_CAR_OUTPUTS: tuple[str, ...] = (
    "body_displacement_m",
    "wheel_displacement_m",
    "suspension_travel_m",
    "tire_deflection_m",
    "dynamic_tire_load_n",
    "body_acceleration_m_s2",
)
"""Output order of :func:`quarter_car_state_space`; the fields of :class:`QuarterCarResponse`."""


def _characteristic_coefficients(car: QuarterCar) -> tuple[float, float, float]:
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    a1 = m_s * m_us
    b1 = m_s * k_s + m_s * k_tr + m_us * k_s
    c1 = k_s * k_tr
    return a1, b1, c1


@finite_result("the undamped frequencies")
def undamped_frequencies_rad_s2(car: QuarterCar) -> tuple[float, float]:
    """Squared undamped natural frequencies (ω_n1², ω_n2²) of the quarter car.

    Parameters
    ----------
    car : QuarterCar
        The quarter car (its damping is ignored).

    Returns
    -------
    tuple of float
        (ω_n1², ω_n2²) [rad²/s²], ω_n1 < ω_n2.

    Notes
    -----
    Roots of the characteristic equation A1 ω⁴ − B1 ω² + C1 = 0 with A1 = m_s m_us,
    B1 = m_s k_s + m_s k_tr + m_us k_s and C1 = k_s k_tr. The lecture's formula
    ω_n1² = (B1 − ρ)/(2A1) cancels catastrophically when 4 A1 C1 ≪ B1², so the code uses

        ω_n2² = (B1 + ρ)/(2 A1),   ω_n1² = 2 C1/(B1 + ρ),

    and the discriminant written as a sum of squares, which cannot cancel:

        ρ² = B1² − 4 A1 C1 = (m_s (k_s + k_tr) − m_us k_s)² + 4 m_s m_us k_s².

    References
    ----------
    Lecture MECA0525, slides "Characteristic equation" and '"Exact" body and wheel hop
    frequencies'.
    """
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    a1, b1, c1 = _characteristic_coefficients(car)
    rho = math.hypot(m_s * (k_s + k_tr) - m_us * k_s, 2.0 * k_s * math.sqrt(m_s * m_us))
    return 2.0 * c1 / (b1 + rho), (b1 + rho) / (2.0 * a1)


def _polished_roots(coefficients: list[float], roots: ComplexArray) -> ComplexArray:
    """Roots of the polynomial (highest power first), each polished by three Newton steps.

    The eigenvalues of the state matrix are exact to ε‖A‖ in absolute terms, so an overdamped
    car's slow root (≈ −k_s k_tr/(c (k_s + k_tr)), far below ‖A‖ ≈ c/m_us) can lose every digit,
    down to 0; Newton's method on D(s), whose coefficients are exact to ε each, gives it back to
    full relative precision (a root that was 0 starts from −D(0)/D'(0)).
    """
    slope = [c * (len(coefficients) - 1 - i) for i, c in enumerate(coefficients[:-1])]
    polished = []
    for root in roots.tolist():
        s = complex(root)
        for _ in range(3):
            value = derivative = 0j
            for c in coefficients:
                value = value * s + c
            for c in slope:
                derivative = derivative * s + c
            if derivative == 0 or not cmath.isfinite(value / derivative):
                break
            s -= value / derivative
        polished.append(s)
    return np.array(polished, dtype=np.complex128)


def _modes_from_eigenvalues(eigenvalues: ComplexArray) -> tuple[Mode, Mode]:
    # Group the 4 eigenvalues into two second-order factors s² + 2ζω_n s + ω_n²:
    # a complex pair λ, λ̄ gives ω_n = |λ| and ζ = −Re λ/|λ|; two real (overdamped)
    # eigenvalues a, b give ω_n = √(ab) and ζ = −(a + b)/(2√(ab)) > 1 (same formulas, as
    # a factor's roots are either conjugate or both real). Real eigenvalues are paired in
    # order of magnitude. The modes are then sorted by ω_n.
    scale = float(np.max(np.abs(eigenvalues)))
    is_real = np.abs(eigenvalues.imag) <= 1e-12 * scale
    pairs: list[tuple[complex, complex]] = [
        (complex(lam), complex(np.conj(lam)))
        for lam in eigenvalues[~is_real & (eigenvalues.imag > 0)]
    ]
    reals = sorted(eigenvalues[is_real].real.tolist(), key=abs)
    pairs.extend((complex(reals[i]), complex(reals[i + 1])) for i in range(0, len(reals) - 1, 2))
    if len(pairs) != 2:
        raise ValueError("could not group the eigenvalues into two modes")
    modes = []
    for a, b in pairs:
        omega_n = math.sqrt(abs((a * b).real))
        # Passive damping cannot make ζ negative; a value like −1e-13 is eigenvalue round-off
        # (absolute error ε‖A‖) on a mode whose damper barely moves, so it is reported as 0.
        zeta = max(-((a + b).real) / (2.0 * omega_n), 0.0)
        modes.append(Mode(natural_frequency_hz=omega_n / (2.0 * math.pi), damping_ratio=zeta))
    modes.sort(key=lambda mode: mode.natural_frequency_hz)
    return modes[0], modes[1]


@finite_result("the quarter-car modes")
def quarter_car_modes(car: QuarterCar) -> QuarterCarModes:
    """Exact and approximate undamped frequencies and the damped modes of a quarter car.

    Parameters
    ----------
    car : QuarterCar
        The quarter car.

    Returns
    -------
    QuarterCarModes
        Undamped exact and approximate body and wheel-hop frequencies [Hz], and the two damped
        modes (natural frequency [Hz], damping ratio [-]), the lower natural frequency first.

    Notes
    -----
    Exact undamped frequencies: see :func:`undamped_frequencies_rad_s2`. Approximate ones
    (lecture remark "given that m_s > m_us and k_s < k_tr ..."):

        f_body ≈ (1/2π) √(k*/m_s),  k* = k_s k_tr/(k_s + k_tr),
        f_wheel ≈ (1/2π) √((k_s + k_tr)/m_us).

    Damped modes: the eigenvalues λ of the state matrix A of :func:`quarter_car_state_space`.
    A complex pair gives f_n = |λ|/2π and ζ = −Re λ/|λ|. If a mode is overdamped its two
    eigenvalues a, b are real; it is reported as the second-order factor
    s² + 2ζω_n s + ω_n² with those roots, ω_n = √(ab) and ζ = −(a + b)/(2ω_n) > 1. When the car
    has no damping at all, the modes are the exact undamped frequencies with ζ = 0. A damping
    ratio below zero by round-off (a mode whose damper hardly moves) is reported as 0.

    References
    ----------
    Lecture MECA0525, slides "Characteristic equation", '"Exact" body and wheel hop
    frequencies' and "Approximate body and wheel hop frequencies"; Wong, *Theory of Ground
    Vehicles*, section 7.2.
    """
    w1_sq, w2_sq = undamped_frequencies_rad_s2(car)
    f1 = math.sqrt(w1_sq) / (2.0 * math.pi)
    f2 = math.sqrt(w2_sq) / (2.0 * math.pi)
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    series_rate = series_rate_n_per_m(k_s, k_tr)
    f1_approx = math.sqrt(series_rate / car.sprung_mass_kg) / (2.0 * math.pi)
    f2_approx = math.sqrt((k_s + k_tr) / car.unsprung_mass_kg) / (2.0 * math.pi)
    if car.damping_n_s_per_m == 0.0 and car.tire_damping_n_s_per_m == 0.0:
        modes = (Mode(f1, 0.0), Mode(f2, 0.0))
    else:
        a, _, _, _ = quarter_car_state_space(car)
        eigenvalues = np.linalg.eigvals(a).astype(np.complex128)
        d = _denominator(
            car.sprung_mass_kg,
            car.unsprung_mass_kg,
            car.spring_rate_n_per_m,
            car.tire_rate_n_per_m,
            car.damping_n_s_per_m,
            car.tire_damping_n_s_per_m,
        )
        modes = _modes_from_eigenvalues(_polished_roots(d, eigenvalues))
    return QuarterCarModes(
        body_frequency_hz=f1,
        wheel_hop_frequency_hz=f2,
        body_frequency_approx_hz=f1_approx,
        wheel_hop_frequency_approx_hz=f2_approx,
        modes=modes,
    )


def quarter_car_response(car: QuarterCar, frequency_hz: ArrayLike) -> QuarterCarResponse:
    """Complex frequency responses of the quarter car to a road displacement Z0 e^{jωt}.

    Parameters
    ----------
    car : QuarterCar
        The quarter car, damping and tire damping included.
    frequency_hz : array_like
        1-D array of frequencies f [Hz], finite and >= 0.

    Returns
    -------
    QuarterCarResponse
        Body, wheel, suspension travel, tire deflection [m/m], dynamic tire load [N/m] and body
        acceleration [(m/s²)/m], complex, per metre of road amplitude.

    Raises
    ------
    ValueError
        On invalid frequencies, or if an undamped car is excited exactly at a natural
        frequency (the response is infinite there).

    Notes
    -----
    With s = jω, z_s = k_s + s c_sh and z_t = k_tr + s c_t, the equations of motion become the
    2×2 complex system

        [m_s s² + z_s      −z_s         ] [Z1]   [  0     ]
        [   −z_s       m_us s² + z_s + z_t] [Z2] = [z_t Z0 ],

    solved for every frequency at once by Cramer's rule, with the determinant

        Δ = (m_s s² + z_s)(m_us s² + z_t) + m_s s² z_s

    (for c_sh = c_t = 0, Δ = m_s m_us (ω_n1² − ω²)(ω_n2² − ω²), the lecture's form):

        Z1/Z0 = z_s z_t / Δ,          Z2/Z0 = z_t (m_s s² + z_s) / Δ.

    Subtracting the road from the wheel and the wheel from the body would cancel digits at low
    frequency, so the same system written in u = Z1 − Z2 and v = Z2 − Z0 is solved as well:

        (Z1 − Z2)/Z0 = −m_s s² z_t / Δ,
        (Z2 − Z0)/Z0 = −s² (m_s m_us s² + z_s (m_s + m_us)) / Δ,

    and the dynamic tire load is −z_t (Z2 − Z0)/Z0, the body acceleration s² Z1/Z0.

    References
    ----------
    Lecture MECA0525, slides "Dynamic equations of the two dof system", "Transmissibility
    ratios when neglecting the damping", and the "Two-dof model" figures (transmissibility,
    suspension travel Z1 − Z2, road holding k_t (Z2 − Z0)); Wong, *Theory of Ground
    Vehicles*, section 7.2.
    """
    f = frequencies_hz(frequency_hz)
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    s = 2j * np.pi * f
    s2 = s * s
    z_s = car.spring_rate_n_per_m + s * car.damping_n_s_per_m
    z_t = car.tire_rate_n_per_m + s * car.tire_damping_n_s_per_m
    body_block = m_s * s2 + z_s
    determinant = body_block * (m_us * s2 + z_t) + m_s * s2 * z_s
    if np.any(determinant == 0.0):
        raise ValueError("an undamped quarter car is excited exactly at a natural frequency")
    # Extreme (valid) parameters can overflow here; :func:`_finite_response` turns that into a
    # ValueError, so numpy's own warning would only be noise.
    with np.errstate(over="ignore", invalid="ignore"):
        body = z_s * z_t / determinant
        wheel = z_t * body_block / determinant
        travel = -m_s * s2 * z_t / determinant
        tire_deflection = -s2 * (m_s * m_us * s2 + z_s * (m_s + m_us)) / determinant
        result = QuarterCarResponse(
            frequency_hz=f.copy(),
            body=body.astype(np.complex128),
            wheel=wheel.astype(np.complex128),
            suspension_travel=travel.astype(np.complex128),
            tire_deflection=tire_deflection.astype(np.complex128),
            dynamic_tire_load=(-z_t * tire_deflection).astype(np.complex128),
            body_acceleration=(s2 * body).astype(np.complex128),
        )
    return _finite_response(result)


def _finite_response(result: QuarterCarResponse) -> QuarterCarResponse:
    """The response, once every field is checked finite (an overflow becomes a ValueError)."""
    for name in QuarterCarResponse.__dataclass_fields__:
        if not np.all(np.isfinite(getattr(result, name))):
            raise ValueError("the response overflows: check the parameters and frequencies")
    return result


def magnitude_and_phase(values: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Magnitude and unwrapped phase of a complex frequency response.

    Parameters
    ----------
    values : array_like of complex
        A response such as ``QuarterCarResponse.body``, ordered by increasing frequency.

    Returns
    -------
    magnitude : ndarray
        |H| [same unit as the response].
    phase_rad : ndarray
        arg H [rad], unwrapped along the frequency axis (``numpy.unwrap``).

    Notes
    -----
    For H = |H| e^{jφ}: |H| = √(Re² H + Im² H) and φ = atan2(Im H, Re H), with jumps of 2π
    between successive frequencies removed.

    References
    ----------
    Wong, *Theory of Ground Vehicles*, section 7.2 (response written as amplitude and phase).
    """
    h = np.asarray(values, dtype=np.complex128)
    magnitude: FloatArray = np.abs(h).astype(np.float64)
    phase: FloatArray = np.unwrap(np.angle(h)).astype(np.float64)
    return magnitude, phase


def parameter_study(
    car: QuarterCar,
    parameter: QuarterCarParameter,
    values: Sequence[float],
    frequency_hz: ArrayLike,
) -> tuple[QuarterCarResponse, ...]:
    """The quarter-car responses for a list of values of one parameter.

    Parameters
    ----------
    car : QuarterCar
        The reference car; every other parameter keeps its value.
    parameter : {"unsprung_mass_kg", "spring_rate_n_per_m", "damping_n_s_per_m"}
        The parameter that varies.
    values : sequence of float
        Its values [kg, N/m or N·s/m], at least one.
    frequency_hz : array_like
        Frequencies [Hz].

    Returns
    -------
    tuple of QuarterCarResponse
        One response per value, in the order of ``values``.

    Notes
    -----
    Each response is :func:`quarter_car_response` of ``dataclasses.replace(car, **{parameter:
    value})``.

    References
    ----------
    Lecture MECA0525, slides "Two-dof model: Transmissibility Ratio / Suspension travel / Road
    Holding", effect of the unsprung mass, of the suspension stiffness and of the damping.
    """
    if parameter not in QUARTER_CAR_PARAMETERS:
        raise ValueError(f"unknown parameter {parameter!r}")
    if len(values) == 0:
        raise ValueError("values must not be empty")
    f = frequencies_hz(frequency_hz)
    return tuple(
        quarter_car_response(replace(car, **{parameter: float(value)}), f) for value in values
    )


def quarter_car_state_space(
    car: QuarterCar,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """State-space model (A, B, C, D) of the quarter car.

    Parameters
    ----------
    car : QuarterCar
        The quarter car.

    Returns
    -------
    A : ndarray, shape (4, 4)
        State matrix [1/s, 1/s²].
    B : ndarray, shape (4, 2)
        Input matrix.
    C : ndarray, shape (6, 4)
        Output matrix.
    D : ndarray, shape (6, 2)
        Feedthrough matrix.

    Notes
    -----
    States x = [z1, z2, z1', z2'] (``QUARTER_CAR_STATES``) [m, m, m/s, m/s]. The tire damper
    needs the road velocity, so the road enters through two inputs u = [z0, z0']
    (``QUARTER_CAR_INPUTS``) [m, m/s] and no input derivative appears. The response to a road
    displacement Z0 e^{jωt} is G(jω)[:, 0] + jω G(jω)[:, 1].

    x' = A x + B u from the equations of motion:

        z1'' = [−k_s (z1 − z2) − c_sh (z1' − z2')] / m_s
        z2'' = [k_s (z1 − z2) + c_sh (z1' − z2') − k_tr (z2 − z0) − c_t (z2' − z0')] / m_us

    Outputs y = C x + D u (``QUARTER_CAR_OUTPUTS``): body z1 [m], wheel z2 [m], suspension
    travel z1 − z2 [m], tire deflection z2 − z0 [m], dynamic tire load
    k_tr (z0 − z2) + c_t (z0' − z2') [N] and body acceleration z1'' [m/s²].

    References
    ----------
    Lecture MECA0525, slide "Dynamic equations of the two dof system"; Wong, *Theory of Ground
    Vehicles*, section 7.2.
    """
    a, b, c, d = quarter_car_state_space_batch(
        *(np.array([getattr(car, name)]) for name in QUARTER_CAR_FIELDS)
    )
    return a[0], b[0], c[0], d[0]


def quarter_car_state_space_batch(
    sprung_mass_kg: ArrayLike,
    unsprung_mass_kg: ArrayLike,
    spring_rate_n_per_m: ArrayLike,
    tire_rate_n_per_m: ArrayLike,
    damping_n_s_per_m: ArrayLike,
    tire_damping_n_s_per_m: ArrayLike,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The state-space model of :func:`quarter_car_state_space` for N quarter cars at once.

    Parameters
    ----------
    sprung_mass_kg, unsprung_mass_kg, spring_rate_n_per_m, tire_rate_n_per_m, damping_n_s_per_m,
    tire_damping_n_s_per_m : array_like, shape (N,)
        The parameters of each car (the fields of :class:`QuarterCar`, checked by the caller).

    Returns
    -------
    A : ndarray, shape (N, 4, 4)
    B : ndarray, shape (N, 4, 2)
    C : ndarray, shape (N, 6, 4)
    D : ndarray, shape (N, 6, 2)

    References
    ----------
    Lecture MECA0525, slide "Dynamic equations of the two dof system"; Wong §7.2.
    """
    m_s, m_us, k_s, k_tr, c_sh, c_t = np.broadcast_arrays(
        *(
            np.atleast_1d(np.asarray(v, dtype=np.float64))
            for v in (
                sprung_mass_kg,
                unsprung_mass_kg,
                spring_rate_n_per_m,
                tire_rate_n_per_m,
                damping_n_s_per_m,
                tire_damping_n_s_per_m,
            )
        )
    )
    n = m_s.shape[0]
    one = np.ones(n)
    body_accel = np.stack([-k_s / m_s, k_s / m_s, -c_sh / m_s, c_sh / m_s], axis=-1)
    wheel_accel = np.stack(
        [k_s / m_us, -(k_s + k_tr) / m_us, c_sh / m_us, -(c_sh + c_t) / m_us], axis=-1
    )
    a = np.zeros((n, 4, 4))
    a[:, 0, 2] = a[:, 1, 3] = 1.0
    a[:, 2], a[:, 3] = body_accel, wheel_accel
    b = np.zeros((n, 4, 2))
    b[:, 3, 0], b[:, 3, 1] = k_tr / m_us, c_t / m_us
    c = np.zeros((n, 6, 4))
    c[:, 0, 0] = c[:, 1, 1] = c[:, 2, 0] = c[:, 3, 1] = one
    c[:, 2, 1] = -one
    c[:, 4, 1], c[:, 4, 3] = -k_tr, -c_t
    c[:, 5] = body_accel
    d = np.zeros((n, 6, 2))
    d[:, 3, 0] = -one
    d[:, 4, 0], d[:, 4, 1] = k_tr, c_t
    return a, b, c, d


@finite_result("the static tire load")
def static_tire_load_n(car: QuarterCar, gravity_m_s2: float = GRAVITY_M_S2) -> float:
    """Static load of the tire on the road.

    Parameters
    ----------
    car : QuarterCar
        The quarter car.
    gravity_m_s2 : float
        Acceleration of gravity g [m/s²], default the standard 9.80665.

    Returns
    -------
    float
        Static tire load (m_s + m_us) g [N].

    Notes
    -----
    The tire leaves the ground when the dynamic tire load falls below minus this value.

    References
    ----------
    Lecture MECA0525, slide "Two-dof model: Road Holding k_t (Z2 − Z0)" (warning: the tire
    leaves the ground when the dynamic deflection exceeds the static deflection).
    """
    positive("gravity_m_s2", gravity_m_s2)
    return (car.sprung_mass_kg + car.unsprung_mass_kg) * gravity_m_s2


def _denominator(m_s: Any, m_us: Any, k_s: Any, k_tr: Any, c_sh: Any, c_t: Any) -> list[Any]:
    """D(s) = det(M s² + C s + K), coefficients of s⁴ ... s⁰, for floats or arrays alike
    (lecture slide "Dynamic equations of the two dof system")."""
    return [
        m_s * m_us,
        m_s * (c_sh + c_t) + m_us * c_sh,
        m_s * (k_s + k_tr) + m_us * k_s + c_sh * c_t,
        c_sh * k_tr + k_s * c_t,
        k_s * k_tr,
    ]


def _polynomials(
    m_s: FloatArray,
    m_us: FloatArray,
    k_s: FloatArray,
    k_tr: FloatArray,
    c_sh: FloatArray,
    c_t: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """The coefficients of D(s), shape (N, 5), and of the numerators of travel, load and
    acceleration, shape (N, 3, 6), highest power first (see :func:`quarter_car_pole_residue`;
    lecture slide "Dynamic equations of the two dof system")."""
    total = m_s + m_us
    d = np.stack(_denominator(m_s, m_us, k_s, k_tr, c_sh, c_t), axis=-1)
    zero = np.zeros(d.shape[0])
    numerators = np.stack(  # (N, 3 outputs, 6 coefficients of s⁵ ... s⁰)
        [
            np.stack([zero, zero, -m_s * c_t, -m_s * k_tr, zero, zero], axis=-1),
            np.stack(
                [
                    c_t * m_s * m_us,
                    c_t * total * c_sh + k_tr * m_s * m_us,
                    c_t * total * k_s + k_tr * total * c_sh,
                    k_tr * total * k_s,
                    zero,
                    zero,
                ],
                axis=-1,
            ),
            np.stack([zero, c_sh * c_t, c_sh * k_tr + k_s * c_t, k_s * k_tr, zero, zero], axis=-1),
        ],
        axis=1,
    )
    return d, numerators


def quarter_car_pole_residue(
    sprung_mass_kg: FloatArray,
    unsprung_mass_kg: FloatArray,
    spring_rate_n_per_m: FloatArray,
    tire_rate_n_per_m: FloatArray,
    damping_n_s_per_m: FloatArray,
    tire_damping_n_s_per_m: FloatArray,
) -> PoleResidue:
    """The responses of N quarter cars to a road displacement, in pole–residue form.

    Parameters
    ----------
    sprung_mass_kg, unsprung_mass_kg, spring_rate_n_per_m, tire_rate_n_per_m, damping_n_s_per_m,
    tire_damping_n_s_per_m : ndarray, shape (N,)
        The cars (checked by the caller).

    Returns
    -------
    PoleResidue
        Outputs (suspension travel [m], dynamic tire load [N], body acceleration [m/s²]) per metre
        of road, on the four roots of the characteristic polynomial.

    Notes
    -----
    From the equations of motion (module docstring), with M = m_s + m_us::

        D(s)   = m_s m_us s⁴ + (m_s (c_sh + c_t) + m_us c_sh) s³
                 + (m_s (k_s + k_tr) + m_us k_s + c_sh c_t) s² + (c_sh k_tr + k_s c_t) s + k_s k_tr
        travel = −m_s s² (c_t s + k_tr) / D
        load   = s² (c_t s + k_tr)(m_s m_us s² + M (c_sh s + k_s)) / D
        accel  = s² (c_sh s + k_s)(c_t s + k_tr) / D

    The poles are the roots of D (:func:`quartic_roots`), the residues N(p)/D'(p),
    and the polynomial part (the load's slope c_t and the acceleration's c_sh c_t/(m_s m_us))
    comes from the leading coefficients. Half the work of the general modal form
    (:func:`olley.physics.spectral.state_space_pole_residue`, which gives the same functions).

    References
    ----------
    Lecture slide "Dynamic equations of the two dof system"; Wong §7.2 (Fig 7.6); Newland,
    Appendix 1 (residues N(p)/D'(p) of simple poles).
    """
    d, numerators = _polynomials(
        sprung_mass_kg,
        unsprung_mass_kg,
        spring_rate_n_per_m,
        tire_rate_n_per_m,
        damping_n_s_per_m,
        tire_damping_n_s_per_m,
    )
    poles = quartic_roots(d)  # (N, 4)
    powers = poles[:, :, None] ** np.arange(5, -1, -1)  # (N, 4, 6)
    at_poles = np.einsum("noc,nkc->nok", numerators, powers)  # N_o(p_k)
    derivative = d[:, None, :4] * np.array([4.0, 3.0, 2.0, 1.0]) * powers[:, :, 2:]
    residues = at_poles / np.sum(derivative, axis=-1)[:, None, :]
    # polynomial part: N = (q1 s + q0) D + R
    q1 = numerators[:, :, 0] / d[:, None, 0]
    q0 = (numerators[:, :, 1] - q1 * d[:, None, 1]) / d[:, None, 0]
    return PoleResidue(
        poles=poles,
        residues=residues.astype(np.complex128),
        direct=q0.astype(np.complex128),
        slope=q1.astype(np.complex128),
    )


QUARTIC_CHECK_RTOL: Final[float] = 1e-9
"""Vieta's sum and product of the roots of :func:`quartic_roots` agree with the coefficients to
this relative tolerance, or the row's roots come from its companion matrix instead."""


def quartic_roots(coefficients: FloatArray) -> ComplexArray:
    """The four roots of each quartic d₀ s⁴ + d₁ s³ + d₂ s² + d₃ s + d₄, rows of an (N, 5) array.

    Parameters
    ----------
    coefficients : ndarray, shape (N, 5)
        d₀ … d₄, d₀ ≠ 0.

    Returns
    -------
    ndarray of complex, shape (N, 4)

    Notes
    -----
    Ferrari's method (the depressed quartic y⁴ + p y² + q y + r, s = y − d₁/(4 d₀), split into two
    quadratics by a root m of the resolvent cubic m³ + p m² + (p²/4 − r) m − q²/8 = 0, found by
    Cardano), then three Newton steps on the quartic itself. A row whose roots do not give back
    the coefficients' sum and product (Vieta) within :data:`QUARTIC_CHECK_RTOL`, as when Cardano's
    root is nearly zero, takes the eigenvalues of its companion matrix instead. Four times faster
    than ``numpy.linalg.eigvals`` on 4096 companion matrices, with residuals |D(s)| below 1e-15 of
    the polynomial's scale.

    References
    ----------
    Abramowitz & Stegun 3.8.3 (solution of quartic equations, the resolvent cubic) and 3.8.2
    (Cardano); Press et al., *Numerical Recipes*, §9.5 (polishing roots by Newton's method).
    """
    d = np.asarray(coefficients, dtype=np.float64)
    a3, a2, a1, a0 = (d[:, i] / d[:, 0] for i in range(1, 5))
    b = a3 / 4.0
    p = a2 - 6.0 * b * b
    q = a1 - 2.0 * a2 * b + 8.0 * b**3
    r = a0 - a1 * b + a2 * b * b - 3.0 * b**4
    # the resolvent cubic m³ + A m² + B m + C, depressed (m = t − A/3) to t³ + P t + Q
    big_a, big_b, big_c = p, p * p / 4.0 - r, -q * q / 8.0
    big_p = big_b - big_a * big_a / 3.0
    big_q = 2.0 * big_a**3 / 27.0 - big_a * big_b / 3.0 + big_c
    root = np.sqrt((big_q / 2.0 + 0j) ** 2 + (big_p / 3.0 + 0j) ** 3)
    u = (-big_q / 2.0 + root) ** (1.0 / 3.0)
    u = np.where(np.abs(u) < 1e-300, (-big_q / 2.0 - root) ** (1.0 / 3.0), u)
    with np.errstate(divide="ignore", invalid="ignore"):  # such rows fail the check below
        m = u - big_p / (3.0 * u) - big_a / 3.0
        half = np.sqrt(2.0 * m + 0j)
        s1 = np.sqrt(-(2.0 * p + 2.0 * m + 2.0 * q / half) + 0j)
        s2 = np.sqrt(-(2.0 * p + 2.0 * m - 2.0 * q / half) + 0j)
        s = np.stack([half + s1, half - s1, -half + s2, -half - s2], axis=1) / 2.0 - b[:, None]
        for _ in range(3):
            value = (((s + a3[:, None]) * s + a2[:, None]) * s + a1[:, None]) * s + a0[:, None]
            slope = ((4.0 * s + 3.0 * a3[:, None]) * s + 2.0 * a2[:, None]) * s + a1[:, None]
            s = s - value / slope
    total, product = np.sum(s, axis=1), np.prod(s, axis=1)
    bad = ~(
        np.all(np.isfinite(s), axis=1)
        & (np.abs(total + a3) <= QUARTIC_CHECK_RTOL * np.max(np.abs(s), axis=1))
        & (np.abs(product - a0) <= QUARTIC_CHECK_RTOL * np.abs(a0))
    )
    if np.any(bad):
        companion = np.zeros((int(bad.sum()), 4, 4))
        companion[:, 1:, :3] = np.eye(3)
        companion[:, :, 3] = -d[bad, :0:-1] / d[bad, :1]
        s[bad] = np.linalg.eigvals(companion)
    roots: ComplexArray = s.astype(np.complex128)
    return roots


_RESPONSE_ROWS: Final[dict[str, int]] = {
    "body": 0,
    "wheel": 1,
    "suspension_travel": 2,
    "tire_deflection": 3,
    "dynamic_tire_load": 4,
    "body_acceleration": 5,
}
"""The rows of :func:`quarter_car_state_space`'s outputs of each :class:`QuarterCarResponse`
curve."""


def quarter_car_magnitudes(
    car: QuarterCar, curves: Sequence[str]
) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    """|H(f)| of the :class:`QuarterCarResponse` curves named ``curves``, at any frequencies.

    Parameters
    ----------
    car : QuarterCar
        The quarter car.
    curves : sequence of str
        Attribute names of :class:`QuarterCarResponse` (``"body"``, ``"dynamic_tire_load"``...).

    Returns
    -------
    callable
        f [Hz] → the magnitudes, one row per curve: the same responses as
        :func:`quarter_car_response`, from the state space (cheap at any f, for the peaks).

    References
    ----------
    Lecture MECA0525, slide "Dynamic equations of the two dof system" (the transmissibility);
    Wong section 7.2.
    """
    a, b, c, d = quarter_car_state_space(car)
    rows = [_RESPONSE_ROWS[name] for name in curves]

    def road(omega: NDArray[np.float64]) -> NDArray[np.complex128]:
        return np.stack([np.ones_like(omega), 1j * omega])

    return state_space_magnitudes(a, b, c[rows], d[rows], road)
