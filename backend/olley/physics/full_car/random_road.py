"""The full car on a random road under two parallel tracks: identical, independent or
isotropically coherent (Dodds & Robson 1973; Newland ch. 7; Cebon 1999 §3.3; Wong §7.2).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike
from olley_shared.vocabulary import (
    TrackCoherence,
)

from olley.physics._checks import (
    finite,
    finite_result,
    positive,
)
from olley.physics.comfort.weightings import FEET_PER_METRE, absorbed_power_zpk, weighting_zpk
from olley.physics.full_car.model import (
    FloatArray,
    FullCar,
    corner_outputs,
    full_car_matrices,
    full_car_state_space,
    static_corner_loads_n,
)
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
from olley.physics.spectral import PoleResidue, state_space_pole_residue, weighted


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
def _checked_inputs(
    road: RoadPsd,
    speed_m_s: float,
    coherence: TrackCoherence,
    seat_position_m: tuple[float, float],
) -> tuple[float, float]:
    """The seat position (x, y), once the speed, the coherence and the road are checked: the
    isotropic model (Dodds & Robson) holds for waviness 2 without a cut-off only."""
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
    return x, y


def _track_parts(car: FullCar, x: float, y: float) -> list[PoleResidue]:
    """The pole–residue forms of the outputs (seat, pitch and roll acceleration, 4 travels,
    4 tire loads, the seat's Wk- and absorbed-power-weighted forms) for the inputs front and rear
    × (the same road on both tracks, opposite roads), on shared poles (Wong Fig 7.3)."""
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
    return [parts[0], *(replace(p, poles=parts[0].poles, cache=parts[0].cache) for p in parts[1:])]


def _mean_square(
    car: FullCar,
    parts: list[PoleResidue],
    road: RoadPsd,
    speed_m_s: float,
    coherence: TrackCoherence,
    band_cycles_per_m: tuple[float, float],
) -> FloatArray:
    """Each output's mean square over the band: exact for identical tracks (the half car's
    integrals), the refined trapezoid rule otherwise (Newland ch. 7)."""
    speed = np.array([float(speed_m_s)])
    tau = np.array([car.wheelbase_m / speed_m_s])
    segments = road_segments(road, speed, spatial_band(band_cycles_per_m))
    if coherence == "identical":
        result: FloatArray = mean_squares(parts[0], parts[1], tau, segments, None)[0][0]
        return result
    track = (car.front_track_m + car.rear_track_m) / 2.0
    mean_square = np.zeros(parts[0].direct.shape[1])
    for segment in segments:
        mean_square += _two_track_mean_squares(
            parts, tau, segment, speed_m_s, track if coherence == "isotropic" else None
        )
    return mean_square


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
    x, y = _checked_inputs(road, speed_m_s, coherence, seat_position_m)
    parts = _track_parts(car, x, y)
    mean_square = _mean_square(car, parts, road, speed_m_s, coherence, band_cycles_per_m)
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
    seg: RoadSegment,
    speed_m_s: float,
    track_m: float | None,
) -> FloatArray:
    """∫ (|H_s|² (1 + γ) + |H_a|² (1 − γ))/2 S df over one segment of the road, γ the isotropic
    coherency over ``track_m`` (None: independent tracks, γ = 0), by the trapezoid rule of
    :mod:`olley.physics.random_response` on a log grid refined at every resonance.

    The opposite-road part needs it even with γ = 0: its front and rear halves do not vanish at
    ω = 0 apart (a static twist of one axle loads the tires of a four-wheeled car), only their
    delayed sum does, so |H_a|²/ω² has no partial fractions of rational functions alone."""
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
