"""Exact time-domain response of the half car driving over a road.

The front wheel is at x_f(t) = x_start + V t and the rear wheel at x_f(t) − L, so the rear wheel
sees the front road delayed by L/V (lecture slide "wheelbase filtering"; the bump response of
Gillespie Fig 5.35).

The values returned at the sample times t_k = k h are those of the continuous road, whatever the
time step h:

- A bump, pothole, step or sine is a few analytic pieces (:func:`olley.physics.roads.road_pieces`).
  On each piece the road under a wheel is c0 + c1 τ + cc cos ωτ + cs sin ωτ, the output of a small
  linear generator; the car and the generator are integrated together by one block matrix
  exponential per piece, and a time step in which a piece begins or ends is split there. Nothing
  is sampled, so a bump shorter than a time step, or a sine whose wavelength is a multiple of
  V h, still drives the car.
- A sampled (or random) profile is linear between its own samples. It is integrated with a
  first-order hold on an inner grid fine enough that each wheel meets every profile interval.

Between the samples the state is also known on an inner grid (at least 8 points per period of
the fastest mode and of the road) and at every piece boundary, with the time derivatives of the
outputs; the extremes of each signal and the lift-off of each tire are found there, between grid
points by a cubic Hermite interpolant. So the peaks do not depend on h either.

References
----------
MECA0525 "Comfort and road holding", slides "Pitch and bounce" (vehicle passing over a road bump)
and "wheelbase filtering".
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, Fig 5.29 and Fig 5.35.
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, Fig 7.3 and Fig 7.7.
C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans. Automatic
Control 23(3), 1978, 395-404 (the block exponential, here with the road generator in the block).
G. F. Franklin, J. D. Powell, M. Workman, *Digital Control of Dynamic Systems*, 3rd ed., 1998
(exact discretisation with an input produced by an exogenous linear system).
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg
from numpy.typing import NDArray
from olley_shared.vocabulary import (
    FULL_CAR_CORNERS,
    FULL_CAR_SIGNAL_NAMES,
    MAX_SIMULATION_SAMPLES,
    Tracks,
)

from olley.physics._checks import finite, positive
from olley.physics.full_car import (
    FullCar,
    corner_outputs,
    full_car_matrices,
    full_car_state_space,
    static_corner_loads_n,
)
from olley.physics.half_car import (
    HalfCar,
    half_car_matrices,
    half_car_state_space,
    static_axle_loads_n,
)
from olley.physics.roads import (
    ImpulsiveStepError,
    Road,
    RoadPiece,
    SampledProfile,
    Step,
    road_elevation_m,
    road_pieces,
)

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

_BLOCK_STEPS = 16  # steps per block of the recursion (fastest of 8, 16, 32, √N measured)
_SMALL_PRODUCT = 200_000  # multiply-adds per matrix product, below OpenBLAS's threading threshold


SIGNAL_NAMES: tuple[str, ...] = (
    "bounce_m",
    "pitch_rad",
    "front_wheel_m",
    "rear_wheel_m",
    "front_suspension_travel_m",
    "rear_suspension_travel_m",
    "front_tire_force_n",
    "rear_tire_force_n",
)
"""The simulated signals, in the order of the first 8 outputs of
:func:`olley.physics.half_car.half_car_state_space`."""

MAX_INNER_STEPS = 100_000
"""Most steps of the inner grid; above it the grid is coarsened (the samples stay exact, the
extremes between them are then found on fewer points)."""
_POINTS_PER_PERIOD = 8  # inner grid: points per period of the fastest mode and of the road
_RAMP_TABLE_POINTS = 16  # intervals of the table of ramp responses over one grid step


@dataclass(frozen=True)
class SignalExtremes:
    """The smallest and largest value of a signal over the whole simulated time.

    Attributes
    ----------
    minimum, maximum : float
        The extremes [the signal's unit], over the continuous time, not only at the samples.
    time_of_minimum_s, time_of_maximum_s : float
        When they occur [s] (the first time, for a tie).
    """

    minimum: float
    maximum: float
    time_of_minimum_s: float
    time_of_maximum_s: float


@dataclass(frozen=True)
class HalfCarSimulation:
    """Time history of the half car driving over a road (deviations from static equilibrium).

    Attributes
    ----------
    time_s : ndarray
        Time t [s], from 0 in steps of the time step.
    front_distance_m : ndarray
        Position of the front wheel along the road x_f = x_start + V t [m].
    road_front_m, road_rear_m : ndarray
        Road elevation under the front wheel (at x_f) and the rear wheel (at x_f − L) [m].
    bounce_m : ndarray
        Bounce of the CG z [m], up positive.
    pitch_rad : ndarray
        Pitch θ [rad]; a body point at x (positive towards the front) moves z − x θ.
    front_wheel_m, rear_wheel_m : ndarray
        Wheel hop z_wf, z_wr [m], up positive.
    front_suspension_travel_m, rear_suspension_travel_m : ndarray
        z − l_f θ − z_wf and z + l_r θ − z_wr [m] (positive = extension).
    front_tire_force_n, rear_tire_force_n : ndarray
        Dynamic tire force k_t (z0 − z_w) + c_t (ż0 − ż_w) [N], compression positive. ż0 is the
        road's velocity just before the sample (its left limit, where a step's rise begins or
        ends); at t = 0 it is 0, the road being taken as held at its initial height before the
        start, where the car is at rest.
    front_static_load_n, rear_static_load_n : float
        Static tire loads [N] (:func:`olley.physics.half_car.static_axle_loads_n`).
    front_lift_off, rear_lift_off : ndarray of bool
        True for a sample when, at some time in the step that ends there, (t_{k−1}, t_k], the
        dynamic tire force was below minus the static load: the total tire load would be
        negative, the tire would leave the ground. A lift-off shorter than a step is not missed.
        (The linear model keeps the tire in contact; the flag marks where that assumption fails.)
    extremes : dict of str to SignalExtremes
        The extremes of each signal of :data:`SIGNAL_NAMES` over the continuous time.
    front_lift_off_time_s, rear_lift_off_time_s : float or None
        When the tire first leaves the ground [s]; None if it never does.
    """

    time_s: FloatArray
    front_distance_m: FloatArray
    road_front_m: FloatArray
    road_rear_m: FloatArray
    bounce_m: FloatArray
    pitch_rad: FloatArray
    front_wheel_m: FloatArray
    rear_wheel_m: FloatArray
    front_suspension_travel_m: FloatArray
    rear_suspension_travel_m: FloatArray
    front_tire_force_n: FloatArray
    rear_tire_force_n: FloatArray
    front_static_load_n: float
    rear_static_load_n: float
    front_lift_off: BoolArray
    rear_lift_off: BoolArray
    extremes: dict[str, SignalExtremes]
    front_lift_off_time_s: float | None
    rear_lift_off_time_s: float | None


def first_order_hold_matrices(
    state_matrix: FloatArray,
    displacement_input: FloatArray,
    velocity_input: FloatArray,
    time_step_s: float,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Discretise ẋ = A x + B0 r + B1 ṙ exactly for a piecewise-linear input r(t).

    Parameters
    ----------
    state_matrix : ndarray, shape (n, n)
        A.
    displacement_input : ndarray, shape (n, m)
        B0, multiplies the input r.
    velocity_input : ndarray, shape (n, m)
        B1, multiplies the input's derivative ṙ.
    time_step_s : float
        Time step h [s], > 0.

    Returns
    -------
    Phi, P, Q : ndarray
        x_{k+1} = Phi x_k + P r_k + Q r_{k+1}, exact when r is linear between samples.

    Notes
    -----
    With s_k = (r_{k+1} − r_k)/h, x_{k+1} = Φ x_k + Γ1 r_k + Γ2 s_k, where Φ, Γ1 and Γ2 are the
    top blocks of expm([[A, B0, B1], [0, 0, I], [0, 0, 0]] h); the block-matrix derivation is in
    the comment in the body.

    References
    ----------
    C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23(3), 1978;
    G. F. Franklin, J. D. Powell, M. Workman, *Digital Control of Dynamic Systems*, 3rd ed., 1998,
    §6.3.2 (triangle / first-order hold equivalent).
    """
    # Over one step t_k ≤ t ≤ t_k + h the road is r(t) = r_k + τ s_k with τ = t − t_k and the slope
    # s_k = (r_{k+1} − r_k)/h, so ṙ = s_k is constant. Augment the state with a = r and s:
    #
    #     d/dτ | x |   | A  B0  B1 | | x |
    #          | a | = | 0  0   I  | | a |        a(0) = r_k,  s(0) = s_k,
    #          | s |   | 0  0   0  | | s |
    #
    # (ẋ = A x + B0 a + B1 s, ȧ = s, ṡ = 0 reproduce ẋ = A x + B0 r + B1 ṙ exactly.) The solution
    # is the exponential of the constant block matrix F over one step:
    #
    #     exp(F h) = | Φ  Γ1  Γ2  |       Φ  = e^{A h}
    #                | 0  I   h I |       Γ1 = ∫_0^h e^{A(h−τ)} B0 dτ
    #                | 0  0   I   |       Γ2 = ∫_0^h e^{A(h−τ)} (B0 τ + B1) dτ
    #
    # so x_{k+1} = Φ x_k + Γ1 r_k + Γ2 s_k = Φ x_k + (Γ1 − Γ2/h) r_k + (Γ2/h) r_{k+1}.
    # With B1 = 0 this is the classic first-order-hold (Van Loan) block [[A, B, 0], [0, 0, I],
    # [0, 0, 0]]; B1 carries the tire damping, driven by the piecewise-constant road velocity.
    positive("time_step_s", time_step_s)
    n, m = displacement_input.shape
    block = np.zeros((n + 2 * m, n + 2 * m))
    block[:n, :n] = state_matrix
    block[:n, n : n + m] = displacement_input
    block[:n, n + m :] = velocity_input
    block[n : n + m, n + m :] = np.eye(m)
    exponential = scipy.linalg.expm(block * time_step_s)
    phi = exponential[:n, :n]
    gamma1 = exponential[:n, n : n + m]
    gamma2 = exponential[:n, n + m :]
    q = gamma2 / time_step_s
    return phi, gamma1 - q, q


def _propagate(phi: FloatArray, x0: FloatArray, forced: FloatArray) -> FloatArray:
    """Return x_1 … x_N of the recursion x_{k+1} = Φ x_k + f_k, in blocks of m steps.

    A plain loop costs one small matrix-vector product (and its Python overhead) per step. Here
    the N steps are cut into blocks of m steps; inside a block starting at x_c,

        x_{c+i+1} = Φ^{i+1} x_c + Σ_{j=0}^{i} Φ^{i−j} f_{c+j},    i = 0 … m−1,

    the sums of every block are a product with the block-Toeplitz matrix T[i, j] = Φ^{i−j}
    (j ≤ i, else 0), and only the N/m block starts are chained in Python. This is the same
    recursion summed in a different order (it agrees with the loop to rounding). The products are
    done a few blocks at a time, small enough that BLAS runs them on the calling thread:
    multithreading such small products costs more than it saves, all the more in a busy server.
    """
    steps, n = forced.shape
    m = min(_BLOCK_STEPS, steps)
    blocks = -(-steps // m)
    powers = np.empty((m + 1, n, n))
    powers[0] = np.eye(n)
    for i in range(1, m + 1):
        powers[i] = phi @ powers[i - 1]
    lag = np.arange(m)[:, None] - np.arange(m)[None, :]
    toeplitz = powers[np.maximum(lag, 0)] * (lag >= 0)[:, :, None, None]  # (i, j, n, n)
    toeplitz_t = np.ascontiguousarray(toeplitz.transpose(0, 2, 1, 3).reshape(m * n, m * n).T)
    padded = np.zeros((blocks * m, n))
    padded[:steps] = forced
    rows = padded.reshape(blocks, m * n)
    sums = np.empty_like(rows)
    group = max(1, _SMALL_PRODUCT // (m * n) ** 2)
    for first in range(0, blocks, group):
        np.matmul(rows[first : first + group], toeplitz_t, out=sums[first : first + group])
    sums3 = sums.reshape(blocks, m, n)
    # Only the block starts are chained in Python (x_{c+1} = Φ^m x_c + the block's last sum);
    # every state inside the blocks then follows at once from its block's start.
    jump = powers[m]
    starts = np.empty((blocks, n))
    x = x0
    for c in range(blocks):
        starts[c] = x
        x = jump @ x + sums3[c, -1]
    out: FloatArray = np.einsum("mij,cj->cmi", powers[1:], starts) + sums3  # Φ^{i+1} x_c + sums
    return out.reshape(blocks * m, n)[:steps]


@dataclass(frozen=True)
class _Model:
    """A linear model ẋ = A x + B u, y = C x + D u driven by the road under m wheels.

    u = (r_1 … r_m, ṙ_1 … ṙ_m): the road elevation under each wheel and its velocity.
    """

    a: FloatArray
    b: FloatArray
    c: FloatArray
    d: FloatArray


@dataclass(frozen=True)
class _Steps:
    """Steps of the inner grid over which the road is smooth, with the data at both ends.

    ``u``/``du`` are the inputs and their time derivatives just after ``t_lo`` and just before
    ``t_hi``; ``sample`` is the index k of the sample that ends the time step (t_{k−1}, t_k]
    holding the step.
    """

    t_lo: FloatArray
    t_hi: FloatArray
    x_lo: FloatArray
    x_hi: FloatArray
    u_lo: FloatArray
    u_hi: FloatArray
    du_lo: FloatArray
    du_hi: FloatArray
    sample: NDArray[np.intp]


@dataclass(frozen=True)
class _Kinks:
    """Points inside inner steps where the road's velocity jumps (a sampled profile's samples).

    ``step`` is the inner step that holds each; ``u_before``/``u_after`` the inputs just before
    and after it (the same elevation, the two one-sided velocities).
    """

    t: FloatArray
    u_before: FloatArray
    u_after: FloatArray
    step: NDArray[np.intp]


@dataclass(frozen=True)
class _Run:
    """The state at the samples, the road velocity there (left limits), the inner steps and the
    kinks inside them (None for an analytic road, whose steps are cut at its piece boundaries)."""

    states: FloatArray
    road_velocity: FloatArray
    steps: _Steps
    kinks: _Kinks | None = None


@dataclass(frozen=True)
class _Interval:
    """A stretch of time over which every wheel stays on one analytic road piece.

    The road is u(τ) = D g(τ), τ = t − start, with the generator ġ = S g,
    g = (1, τ, cos ω_1 τ, sin ω_1 τ, …); F is the block [[A, B D], [0, S]].
    """

    start_s: float
    end_s: float
    d: FloatArray
    d_rate: FloatArray
    omegas: tuple[float, ...]
    block: FloatArray | None

    def basis(self, tau: FloatArray) -> FloatArray:
        """g(τ) for each τ, shape (len(τ), 2 + 2·len(omegas))."""
        g = np.empty((tau.size, 2 + 2 * len(self.omegas)))
        g[:, 0] = 1.0
        g[:, 1] = tau
        for k, omega in enumerate(self.omegas):
            g[:, 2 + 2 * k] = np.cos(omega * tau)
            g[:, 3 + 2 * k] = np.sin(omega * tau)
        return g

    def road(self, t_s: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """g, u = D g and u̇ = D S g at the time t_s."""
        tau = t_s - self.start_s
        values = [1.0, tau]
        for omega in self.omegas:
            values += [math.cos(omega * tau), math.sin(omega * tau)]
        g = np.array(values)
        return g, self.d @ g, self.d_rate @ g

    def exponential(self, length_s: float, a: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        """(Φ, Ψ) over ``length_s``: x(τ0 + ℓ) = Φ x(τ0) + Ψ g(τ0); Ψ is None on a flat road."""
        if self.block is None:
            return scipy.linalg.expm(a * length_s), None
        n = a.shape[0]
        e = scipy.linalg.expm(self.block * length_s)
        return e[:n, :n], e[:n, n:]


def _interval(
    model: _Model,
    pieces: list[RoadPiece],
    wheel_start_m: list[float],
    speed_m_s: float,
    start_s: float,
    end_s: float,
) -> _Interval:
    """The road under each wheel over [start_s, end_s] in the generator's local form.

    A piece z(x) = c0 + c1 (x − x_r) + cc cos κ(x − x_r) + cs sin κ(x − x_r) driven at V from
    x(start) = x_a becomes, with φ = κ (x_a − x_r) and ω = κ V,
    r(τ) = [c0 + c1 (x_a − x_r)] + c1 V τ + [cc cos φ + cs sin φ] cos ωτ
    + [cs cos φ − cc sin φ] sin ωτ, and ṙ = (row of r) · S g.
    """
    omegas = tuple(sorted({p.wavenumber_rad_per_m * speed_m_s for p in pieces} - {0.0}))
    size = 2 + 2 * len(omegas)
    generator = np.zeros((size, size))
    generator[1, 0] = 1.0
    for k, omega in enumerate(omegas):
        generator[2 + 2 * k, 3 + 2 * k] = -omega
        generator[3 + 2 * k, 2 + 2 * k] = omega
    m = len(pieces)
    d = np.zeros((2 * m, size))
    for w, (piece, x0) in enumerate(zip(pieces, wheel_start_m, strict=True)):
        offset = x0 + speed_m_s * start_s - piece.origin_m
        d[w, 0] = piece.constant_m + piece.slope * offset
        d[w, 1] = piece.slope * speed_m_s
        if piece.wavenumber_rad_per_m != 0.0:
            k = 2 + 2 * omegas.index(piece.wavenumber_rad_per_m * speed_m_s)
            phase = piece.wavenumber_rad_per_m * offset
            cos, sin = math.cos(phase), math.sin(phase)
            d[w, k] = piece.cosine_m * cos + piece.sine_m * sin
            d[w, k + 1] = piece.sine_m * cos - piece.cosine_m * sin
    if not d.any():  # a flat road under every wheel: no input, nothing to integrate
        return _Interval(start_s, end_s, d, d, omegas, None)
    d[m:] = d[:m] @ generator
    n = model.a.shape[0]
    block = np.zeros((n + size, n + size))
    block[:n, :n] = model.a
    block[:n, n:] = model.b @ d
    block[n:, n:] = generator
    return _Interval(start_s, end_s, d, d @ generator, omegas, block)


class _Part(NamedTuple):
    """One part of a split grid step: where it starts and ends, its Φ, the forcing Ψ g0 it adds,
    and the road (u, u̇) at both ends."""

    start_s: float
    end_s: float
    phi: FloatArray
    push: FloatArray
    u_start: FloatArray
    u_end: FloatArray
    du_start: FloatArray
    du_end: FloatArray


def _piece_at(pieces: tuple[RoadPiece, ...], distance_m: float) -> RoadPiece:
    starts = [piece.start_m for piece in pieces]
    return pieces[max(0, bisect.bisect_right(starts, distance_m) - 1)]


def _analytic_run(
    model: _Model,
    pieces: list[tuple[RoadPiece, ...]],
    wheel_start_m: list[float],
    speed_m_s: float,
    x0: FloatArray,
    samples: int,
    inner_step_s: float,
    per_sample: int,
) -> _Run:
    """Integrate the car and the road generator exactly over every piece (see module notes)."""
    a = model.a
    n, m = a.shape[0], len(wheel_start_m)
    delta = inner_step_s
    steps = (samples - 1) * per_sample
    t_end = steps * delta

    # Where a wheel passes from one piece to the next, snapped onto the grid when within 1e-9.
    crossings: set[float] = set()
    for x_wheel, wheel_pieces in zip(wheel_start_m, pieces, strict=True):
        for piece in wheel_pieces[1:]:
            t = (piece.start_m - x_wheel) / speed_m_s
            if 0.0 < t < t_end:
                k = round(t / delta)
                crossings.add(k * delta if abs(t - k * delta) <= 1e-9 * delta else t)
    edges = [0.0, *sorted(crossings), t_end]
    intervals = []
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        under = [
            _piece_at(wheel_pieces, x + speed_m_s * mid)
            for x, wheel_pieces in zip(wheel_start_m, pieces, strict=True)
        ]
        intervals.append(_interval(model, under, wheel_start_m, speed_m_s, lo, hi))

    # Grid steps that hold a crossing (off the grid) are split there.
    split = sorted({math.floor(c / delta) for c in crossings if c / delta != round(c / delta)})
    forced = np.zeros((steps, n))
    phi_step: FloatArray | None = None
    u_lo, u_hi = np.zeros((steps, 2 * m)), np.zeros((steps, 2 * m))
    du_lo, du_hi = np.zeros((steps, 2 * m)), np.zeros((steps, 2 * m))
    for iv in intervals:
        j_lo = math.ceil(iv.start_s / delta - 1e-9)
        j_hi = math.floor(iv.end_s / delta + 1e-9)
        if iv.block is None or j_hi <= j_lo:
            continue  # a flat road: no forcing, u and u̇ stay 0 (ṙ = 0, r = 0)
        tau = np.arange(j_lo, j_hi, dtype=np.float64) * delta - iv.start_s
        g_lo, g_hi = iv.basis(tau), iv.basis(tau + delta)
        u_lo[j_lo:j_hi], u_hi[j_lo:j_hi] = g_lo @ iv.d.T, g_hi @ iv.d.T
        du_lo[j_lo:j_hi], du_hi[j_lo:j_hi] = g_lo @ iv.d_rate.T, g_hi @ iv.d_rate.T
        phi_step, psi = iv.exponential(delta, a)  # Φ(δ) = e^{Aδ} is the same on every piece
        assert psi is not None
        forced[j_lo:j_hi] = g_lo @ psi.T

    # A split step chains its parts: f = Φ(ℓ2) (Ψ1 g1) + Ψ2 g2, and so on.
    parts_of: dict[int, list[_Part]] = {}
    for j in split:
        t0, t1 = j * delta, (j + 1) * delta
        cuts = [t0, *[c for c in edges[1:-1] if t0 < c < t1], t1]
        f = np.zeros(n)
        parts = []
        for lo, hi in itertools.pairwise(cuts):
            iv = intervals[bisect.bisect_right(edges, 0.5 * (lo + hi)) - 1]
            phi_p, psi_p = iv.exponential(hi - lo, a)
            g0, u0, du0 = iv.road(lo)
            _, u1, du1 = iv.road(hi)
            push = psi_p @ g0 if psi_p is not None else np.zeros(n)
            f = phi_p @ f + push
            parts.append(_Part(lo, hi, phi_p, push, u0, u1, du0, du1))
        forced[j] = f
        parts_of[j] = parts

    x = np.empty((steps + 1, n))
    x[0] = x0
    if phi_step is None:
        phi_step = scipy.linalg.expm(a * delta)
    x[1:] = _propagate(phi_step, x0, forced)

    # The steps of the extreme search: the grid steps, where a split step holds its first part,
    # and after them the other parts of the split steps.
    t_lo = np.arange(steps, dtype=np.float64) * delta
    t_hi = t_lo + delta
    x_lo, x_hi = x[:-1], x[1:].copy()
    owner = np.arange(steps)
    velocity = np.zeros((samples, m))
    velocity[1:] = u_hi[per_sample - 1 :: per_sample, m:]
    later: list[tuple[int, _Part, FloatArray, FloatArray]] = []
    for j, parts in parts_of.items():
        state = x[j]
        for number, part in enumerate(parts):
            end = part.phi @ state + part.push
            if number == 0:
                t_hi[j], x_hi[j] = part.end_s, end
                u_lo[j], u_hi[j], du_lo[j], du_hi[j] = part[4:]
            else:
                later.append((j, part, state, end))
            state = end
        if (j + 1) % per_sample == 0:  # the sample that ends this step: the road just before it
            velocity[(j + 1) // per_sample] = parts[-1].u_end[m:]
    if later:
        t_lo = np.concatenate([t_lo, [part.start_s for _, part, _, _ in later]])
        t_hi = np.concatenate([t_hi, [part.end_s for _, part, _, _ in later]])
        owner = np.concatenate([owner, [j for j, _, _, _ in later]])
        x_lo = np.concatenate([x_lo, [start for _, _, start, _ in later]])
        x_hi = np.concatenate([x_hi, [end for _, _, _, end in later]])
        u_lo = np.concatenate([u_lo, [part.u_start for _, part, _, _ in later]])
        u_hi = np.concatenate([u_hi, [part.u_end for _, part, _, _ in later]])
        du_lo = np.concatenate([du_lo, [part.du_start for _, part, _, _ in later]])
        du_hi = np.concatenate([du_hi, [part.du_end for _, part, _, _ in later]])
    inner = _Steps(t_lo, t_hi, x_lo, x_hi, u_lo, u_hi, du_lo, du_hi, sample=owner // per_sample + 1)
    return _Run(x[::per_sample].copy(), velocity, inner)


_SAME_POINT_M = 1e-9  # positions closer than this are the same point of a profile [m]


def _profile_slope(profile: SampledProfile, distance_m: FloatArray, side: str) -> FloatArray:
    """dz/dx of a profile just before (``side="left"``) or after ("right") each distance; 0
    beyond its ends, where it is held. A sample within 1 nm counts as reached (the wheel's
    position carries round-off), so both sides of a breakpoint are told apart robustly."""
    d, e = profile.distance_array_m, profile.elevation_array_m
    nudged = distance_m - _SAME_POINT_M if side == "left" else distance_m + _SAME_POINT_M
    i = np.searchsorted(d, nudged, side=side) - 1  # type: ignore[call-overload]
    inside = (i >= 0) & (i < d.size - 1)
    j = np.clip(i, 0, d.size - 2)
    return np.where(inside, (e[j + 1] - e[j]) / (d[j + 1] - d[j]), 0.0)


def _ramp_responses(model: _Model, step_s: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """A table of J_w(ℓ): the state at ℓ after a unit ramp r_w(σ) = σ starts under wheel w.

    J_w(ℓ) = ∫_0^ℓ e^{A(ℓ−σ)} (B0_w σ + B1_w) dσ for ℓ = k·step/K, k = 0 … K, with its rate
    J′ = A J + B0_w ℓ + B1_w; returns (ℓ, J, J′), J and J′ of shape (K + 1, n, m). Each table
    step is a first-order hold of the ramp, which is exact.
    """
    n, m = model.a.shape[0], model.b.shape[1] // 2
    b0, b1 = model.b[:, :m], model.b[:, m:]
    h = step_s / _RAMP_TABLE_POINTS
    phi, p, q = first_order_hold_matrices(model.a, b0, b1, h)
    lengths = np.arange(_RAMP_TABLE_POINTS + 1, dtype=np.float64) * h
    table = np.zeros((lengths.size, n, m))
    for k in range(_RAMP_TABLE_POINTS):  # the input is ℓ·I over the table step
        table[k + 1] = phi @ table[k] + lengths[k] * p + lengths[k + 1] * q
    rate: FloatArray = model.a @ table + b0 * lengths[:, None, None] + b1
    return lengths, table, rate


def _hermite_rows(
    grid: FloatArray, values: FloatArray, rates: FloatArray, at: FloatArray, table: NDArray[np.intp]
) -> FloatArray:
    """Cubic Hermite interpolation of tabulated vectors at the points ``at``.

    ``values`` and ``rates`` have shape (tables, len(grid), n), ``grid`` is uniform, and point i
    is read from table ``table[i]``; returns shape (len(at), n).
    """
    h = grid[1] - grid[0]
    k = np.clip(np.floor(at / h).astype(np.intp), 0, grid.size - 2)
    s = ((at - grid[k]) / h)[:, None]
    s2, s3 = s * s, s * s * s
    rows: FloatArray = (
        (2 * s3 - 3 * s2 + 1) * values[table, k]
        + (s3 - 2 * s2 + s) * h * rates[table, k]
        + (3 * s2 - 2 * s3) * values[table, k + 1]
        + (s3 - s2) * h * rates[table, k + 1]
    )
    return rows


def _sampled_run(
    model: _Model,
    profile: SampledProfile,
    wheel_start_m: list[float],
    speed_m_s: float,
    x0: FloatArray,
    samples: int,
    inner_step_s: float,
    per_sample: int,
) -> _Run:
    """Exact response to a profile that is linear between its own samples.

    Over a grid step the road under wheel w is piecewise linear, with kinks at the profile's
    samples (and its ends, beyond which it is held). A first-order hold on the grid takes it as
    its chord r_j + s_c τ; the exact forcing adds, per wheel,

        (s_0 − s_c) J_w(δ) + Σ_k Δs_k J_w(δ − τ_k),

    s_0 the slope just after the grid point, Δs_k the change of slope at the kink τ_k into the
    step and J_w(ℓ) the response to a unit ramp (:func:`_ramp_responses`, interpolated to 1e-9
    of its size). Only the kinks of the step matter: on a step without one, s_0 = s_c. For the
    extremes, the steps are cut at the kinks, where the state is the cubic Hermite interpolant
    between the grid points (the state is smooth there; only its acceleration jumps) and the
    road and its one-sided velocities are the profile's own.
    """
    n, m = model.a.shape[0], len(wheel_start_m)
    delta = inner_step_s
    steps = (samples - 1) * per_sample
    t = np.arange(steps + 1, dtype=np.float64) * delta
    where = np.stack([x + speed_m_s * t for x in wheel_start_m], axis=1)
    r = road_elevation_m(profile, where)
    phi, p, q = first_order_hold_matrices(model.a, model.b[:, :m], model.b[:, m:], delta)
    forced = r[:-1] @ p.T + r[1:] @ q.T
    after = speed_m_s * _profile_slope(profile, where[:-1], "right")  # ṙ just after t_j
    before = speed_m_s * _profile_slope(profile, where[1:], "left")  # ṙ just before t_{j+1}
    chord = np.diff(r, axis=0) / delta
    lengths, table, rate = _ramp_responses(model, delta)
    forced += np.einsum("nw,jw->jn", table[-1], after - chord)

    # The kinks: every profile sample (and the profile's ends) that a wheel passes within a step.
    distance, elevation = profile.distance_array_m, profile.elevation_array_m
    slopes = np.concatenate([[0.0], np.diff(elevation) / np.diff(distance), [0.0]])
    kink_step, kink_tau, kink_wheel, kink_jump = [], [], [], []
    tolerance_s = _SAME_POINT_M / speed_m_s
    for w, x_start in enumerate(wheel_start_m):
        lo = np.searchsorted(distance, x_start + _SAME_POINT_M, side="right")
        hi = np.searchsorted(distance, x_start + speed_m_s * t[-1] - _SAME_POINT_M, side="left")
        at = (distance[lo:hi] - x_start) / speed_m_s
        j = np.minimum(np.floor(at / delta).astype(np.intp), steps - 1)
        tau = at - j * delta
        inside = (tau > tolerance_s) & (tau < delta - tolerance_s)
        kink_step.append(j[inside])
        kink_tau.append(tau[inside])
        kink_wheel.append(np.full(int(inside.sum()), w))
        kink_jump.append(speed_m_s * np.diff(slopes)[lo:hi][inside])
    k_step, k_tau = np.concatenate(kink_step), np.concatenate(kink_tau)
    k_wheel, k_jump = np.concatenate(kink_wheel), np.concatenate(kink_jump)
    if k_step.size:
        by_wheel = table.transpose(2, 0, 1), rate.transpose(2, 0, 1)  # (m, K + 1, n)
        ramp = _hermite_rows(lengths, by_wheel[0], by_wheel[1], delta - k_tau, k_wheel)
        push = ramp * k_jump[:, None]  # (kinks, n)
        for column in range(n):
            forced[:, column] += np.bincount(k_step, push[:, column], minlength=steps)

    x = np.empty((steps + 1, n))
    x[0] = x0
    x[1:] = _propagate(phi, x0, forced)
    velocity = np.zeros((samples, m))
    velocity[1:] = before[per_sample - 1 :: per_sample]

    u_lo = np.concatenate([r[:-1], after], axis=1)
    u_hi = np.concatenate([r[1:], before], axis=1)
    zeros = np.zeros_like(after)
    inner = _Steps(
        t_lo=t[:-1],
        t_hi=t[1:],
        x_lo=x[:-1],
        x_hi=x[1:],
        u_lo=u_lo,
        u_hi=u_hi,
        du_lo=np.concatenate([after, zeros], axis=1),
        du_hi=np.concatenate([before, zeros], axis=1),
        sample=np.arange(steps) // per_sample + 1,
    )
    kinks = None
    if k_step.size:
        at = k_step * delta + k_tau
        spot = np.stack([x_wheel + speed_m_s * at for x_wheel in wheel_start_m], axis=1)
        elevation_at = road_elevation_m(profile, spot)
        kinks = _Kinks(
            t=at,
            u_before=np.concatenate(
                [elevation_at, speed_m_s * _profile_slope(profile, spot, "left")], axis=1
            ),
            u_after=np.concatenate(
                [elevation_at, speed_m_s * _profile_slope(profile, spot, "right")], axis=1
            ),
            step=k_step,
        )
    return _Run(x[::per_sample].copy(), velocity, inner, kinks)


def _hermite_range(
    length: FloatArray, y0: FloatArray, y1: FloatArray, m0: FloatArray, m1: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Lowest and highest values, and where on the step (s in [0, 1]), of cubic Hermite pieces.

    On a step of length ℓ the interpolant through the values y0, y1 and slopes m0, m1 of its ends
    is p(s) = (2s³ − 3s² + 1) y0 + (s³ − 2s² + s) ℓ m0 + (3s² − 2s³) y1 + (s³ − s²) ℓ m1
    = c0 + c1 s + c2 s² + c3 s³; its extremes lie at an end or where p′(s) = 0, a quadratic.
    The earlier point wins a tie.
    """
    c1 = length * m0
    c2 = 3.0 * (y1 - y0) - 2.0 * c1 - length * m1
    c3 = 2.0 * (y0 - y1) + c1 + length * m1
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        root = np.sqrt(c2 * c2 - 3.0 * c3 * c1)  # p′ = 3c3 s² + 2c2 s + c1; NaN: no real root
        q = -(c2 + np.copysign(root, c2))
        s = np.stack([np.zeros_like(y0), q / (3.0 * c3), c1 / q, np.ones_like(y0)])
        s = np.where((s >= 0.0) & (s <= 1.0), s, 0.0)  # no root inside: stand in the start
        value = ((c3 * s + c2) * s + c1) * s + y0
    i_low = np.argmin(value, axis=0)[None]
    i_high = np.argmax(value, axis=0)[None]
    low, high = np.take_along_axis(value, i_low, 0)[0], np.take_along_axis(value, i_high, 0)[0]
    return low, high, np.take_along_axis(s, i_low, 0)[0], np.take_along_axis(s, i_high, 0)[0]


class _Candidates:
    """The running extremes of each output over groups of candidate points, and when they
    occur (on a tie, the earliest)."""

    def __init__(self, outputs: int) -> None:
        self.lowest, self.highest = np.full(outputs, np.inf), np.full(outputs, -np.inf)
        self.t_low, self.t_high = np.full(outputs, np.inf), np.full(outputs, np.inf)

    def add(self, rows: NDArray[np.intp], values: FloatArray, times: FloatArray) -> None:
        """Candidates ``values`` (rows × points) of the outputs ``rows``, at ``times`` (points,
        or rows × points)."""
        index = np.arange(rows.size)
        for extreme, moment, pick, better in (
            (self.lowest, self.t_low, np.argmin, np.less),
            (self.highest, self.t_high, np.argmax, np.greater),
        ):
            i = pick(values, axis=1)
            value = values[index, i]
            t = times[i] if times.ndim == 1 else times[index, i]
            new = better(value, extreme[rows]) | ((value == extreme[rows]) & (t < moment[rows]))
            extreme[rows[new]], moment[rows[new]] = value[new], t[new]


def _extremes(
    model: _Model, run: _Run, floors: FloatArray, samples: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, BoolArray, list[float | None]]:
    """Extremes of every output over the inner steps, and where outputs go below ``floors``.

    ``floors`` holds, per output, the level to watch (−static load for the tire forces, −inf for
    the others). Returns the minima, maxima, the first times they occur, per sample whether an
    output went below its floor in the time step ending there, and the first time it did (None
    if never).

    Notes
    -----
    The cubic Hermite piece of a step stays within s(1 − s)·max(|ℓm0 − Δ|, |ℓm1 − Δ|) ≤
    max(|ℓm0 − Δ|, |ℓm1 − Δ|)/4 of the chord between its ends (Δ = y1 − y0), so only the steps
    whose bound passes the ends' extreme, or the floor, are solved for their stationary points.
    On a step that holds kinks of the road, an output that the road drives directly (a tire
    force) is not smooth: its candidates there are the step's ends and both sides of each kink,
    between which the road is linear.
    """
    steps, kinks = run.steps, run.kinks
    outputs = model.c.shape[0]
    rows = np.arange(outputs)
    # y = C x + D u and ẏ = C (A x + B u) + D u̇ at both ends of every step, in one product.
    n, p = model.a.shape[0], model.d.shape[1]
    ends = np.zeros((2 * outputs, n + 2 * p))
    ends[:outputs, :n], ends[:outputs, n : n + p] = model.c, model.d
    ends[outputs:, :n], ends[outputs:, n : n + p] = model.c @ model.a, model.c @ model.b
    ends[outputs:, n + p :] = model.d
    lo = ends @ np.hstack([steps.x_lo, steps.u_lo, steps.du_lo]).T
    hi = ends @ np.hstack([steps.x_hi, steps.u_hi, steps.du_hi]).T
    y_lo, m_lo, y_hi, m_hi = lo[:outputs], lo[outputs:], hi[:outputs], hi[outputs:]
    length = steps.t_hi - steps.t_lo
    chord = y_hi - y_lo
    reach = 0.25 * np.maximum(np.abs(length * m_lo - chord), np.abs(length * m_hi - chord))
    end_low, end_high = np.minimum(y_lo, y_hi), np.maximum(y_lo, y_hi)
    floor = floors[:, None]
    open_ = (
        (end_high + reach > end_high.max(axis=1, keepdims=True))
        | (end_low - reach < end_low.min(axis=1, keepdims=True))
        | ((end_low - reach < floor) & (end_low >= floor))
    )
    step_low = end_low.copy()
    extremes = _Candidates(outputs)
    extremes.add(rows, np.hstack([y_lo, y_hi]), np.concatenate([steps.t_lo, steps.t_hi]))
    at_kinks: tuple[NDArray[np.intp], FloatArray, FloatArray] | None = None
    if kinks is not None:
        # Outputs the road drives (D ≠ 0) are evaluated at each kink: their smooth part C x is
        # the step's cubic Hermite piece (the state is smooth there, only its acceleration
        # jumps), plus D u on each side of the kink.
        driven = np.flatnonzero(np.any(model.d != 0.0, axis=1))
        j = kinks.step
        open_[np.ix_(driven, j)] = False
        d = model.d[driven]
        smooth = _hermite_at(
            (kinks.t - steps.t_lo[j]) / length[j],
            length[j],
            y_lo[driven][:, j] - d @ steps.u_lo[j].T,
            y_hi[driven][:, j] - d @ steps.u_hi[j].T,
            m_lo[driven][:, j] - d @ steps.du_lo[j].T,
            m_hi[driven][:, j] - d @ steps.du_hi[j].T,
        )
        before, after = smooth + d @ kinks.u_before.T, smooth + d @ kinks.u_after.T
        at_kinks = (driven, before, after)
        extremes.add(driven, np.hstack([before, after]), np.concatenate([kinks.t, kinks.t]))
        order = np.argsort(j, kind="stable")
        starts = np.flatnonzero(np.diff(j[order], prepend=-1))
        lowest_there = np.minimum.reduceat(np.minimum(before, after)[:, order], starts, axis=1)
        held = j[order][starts]
        step_low[np.ix_(driven, held)] = np.minimum(step_low[np.ix_(driven, held)], lowest_there)
    cols = np.flatnonzero(open_.any(axis=0))
    if cols.size:
        span, start = length[cols], steps.t_lo[cols]
        low, high, s_low, s_high = _hermite_range(
            span, y_lo[:, cols], y_hi[:, cols], m_lo[:, cols], m_hi[:, cols]
        )
        shut = ~open_[:, cols]  # their interior is not a candidate: stand in the step's start
        low, high = np.where(shut, y_lo[:, cols], low), np.where(shut, y_lo[:, cols], high)
        s_low, s_high = np.where(shut, 0.0, s_low), np.where(shut, 0.0, s_high)
        step_low[:, cols] = np.minimum(step_low[:, cols], low)
        extremes.add(
            rows,
            np.hstack([low, high]),
            np.tile(start, 2) + np.hstack([s_low, s_high]) * np.tile(span, 2),
        )
    lowest, highest, t_low, t_high = (
        extremes.lowest,
        extremes.highest,
        extremes.t_low,
        extremes.t_high,
    )
    below = step_low < floor
    flags = np.zeros((outputs, samples), dtype=bool)
    first_times: list[float | None] = [None] * outputs
    for k in np.flatnonzero(below.any(axis=1)):
        hits = np.flatnonzero(below[k])
        flags[k, np.unique(steps.sample[hits])] = True
        i = int(hits[np.argmin(steps.t_lo[hits])])
        crossing = None
        if at_kinks is not None and k in at_kinks[0]:
            crossing = _first_crossing_through_kinks(
                run, i, (y_lo[k, i], y_hi[k, i]), at_kinks, int(k), float(floors[k])
            )
        if crossing is None:
            crossing = _first_crossing(
                float(steps.t_lo[i]),
                float(length[i]),
                (y_lo[k, i], m_lo[k, i], y_hi[k, i], m_hi[k, i]),
                float(floors[k]),
            )
        first_times[k] = crossing
    return lowest, highest, t_low, t_high, flags.T, first_times


def _hermite_at(
    s: FloatArray,
    length: FloatArray,
    y0: FloatArray,
    y1: FloatArray,
    m0: FloatArray,
    m1: FloatArray,
) -> FloatArray:
    """The cubic Hermite piece through (y0, m0) and (y1, m1) over ``length``, at s ∈ [0, 1]."""
    s2, s3 = s * s, s * s * s
    return (
        (2 * s3 - 3 * s2 + 1) * y0
        + (s3 - 2 * s2 + s) * length * m0
        + (3 * s2 - 2 * s3) * y1
        + (s3 - s2) * length * m1
    )


def _first_crossing_through_kinks(
    run: _Run,
    i: int,
    ends: tuple[float, float],
    at_kinks: tuple[NDArray[np.intp], FloatArray, FloatArray],
    k: int,
    floor: float,
) -> float | None:
    """The first time output k is below ``floor`` on step i when the step holds kinks: along
    the step's start, both sides of each kink and its end, linear between them (the road is
    linear there). None when the step holds no kink."""
    steps, kinks = run.steps, run.kinks
    assert kinks is not None
    inside = np.flatnonzero(kinks.step == i)
    if inside.size == 0:
        return None
    inside = inside[np.argsort(kinks.t[inside])]
    row = int(np.flatnonzero(at_kinks[0] == k)[0])
    points = [(float(steps.t_lo[i]), float(ends[0]))]
    for j in inside:
        for side in (at_kinks[1], at_kinks[2]):
            points.append((float(kinks.t[j]), float(side[row, j])))
    points.append((float(steps.t_hi[i]), float(ends[1])))
    for (t0, y0), (t1, y1) in itertools.pairwise(points):
        if y1 < floor:
            if y0 < floor or t1 == t0:
                return t0 if y0 < floor else t1
            return t0 + (t1 - t0) * (y0 - floor) / (y0 - y1)
    return None


def _first_crossing(
    t0: float, length: float, ends: tuple[float, float, float, float], floor: float
) -> float:
    """The first time a step's cubic Hermite piece is below ``floor``.

    ``ends`` = (y0, m0, y1, m1). The cubic is scanned at 64 points for the first one below the
    floor, then the crossing before it is found by bisection (to 1e-12 of the step).
    """
    y0, m0, y1, m1 = (float(v) for v in ends)
    b0, b1 = m0 * length, m1 * length
    c2 = -3.0 * y0 - 2.0 * b0 + 3.0 * y1 - b1
    c3 = 2.0 * y0 + b0 - 2.0 * y1 + b1
    if y0 < floor:
        return t0
    scan = np.linspace(0.0, 1.0, 65)
    under = np.flatnonzero(((c3 * scan + c2) * scan + b0) * scan + y0 < floor)
    if under.size == 0:  # below the floor only between scan points: take the lowest one
        return t0 + length * float(scan[np.argmin(((c3 * scan + c2) * scan + b0) * scan)])
    lo, hi = float(scan[under[0] - 1]), float(scan[under[0]])
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if ((c3 * mid + c2) * mid + b0) * mid + y0 < floor:
            hi = mid
        else:
            lo = mid
    return t0 + length * hi


def _inner_grid(
    model: _Model,
    pieces: tuple[RoadPiece, ...] | None,
    speed_m_s: float,
    samples: int,
    time_step_s: float,
) -> int:
    """Inner steps per time step: at least 8 per period of the fastest mode and of an analytic
    road (V/ℓ, V/λ); at most MAX_INNER_STEPS in all. (A sampled profile needs no finer grid:
    its kinks are integrated exactly wherever they fall, :func:`_sampled_run`.)"""
    with np.errstate(over="ignore", invalid="ignore"):
        fastest = float(np.max(np.abs(np.linalg.eigvals(model.a))))
    shortest = 2.0 * math.pi / fastest if fastest > 0.0 else math.inf
    if pieces is not None:
        wavenumber = max(piece.wavenumber_rad_per_m for piece in pieces)
        if wavenumber > 0.0:
            shortest = min(shortest, 2.0 * math.pi / (wavenumber * speed_m_s))
    target = shortest / _POINTS_PER_PERIOD
    cap = max(1, MAX_INNER_STEPS // (samples - 1))
    if not math.isfinite(target) or target <= 0.0:
        return cap
    return max(1, min(cap, math.ceil(time_step_s / target - 1e-9)))


@dataclass(frozen=True)
class _Simulated:
    """What :func:`_simulate` gives: the samples, the road, the outputs and their extremes."""

    time_s: FloatArray
    front_distance_m: FloatArray
    road_inputs_m: FloatArray
    outputs: FloatArray
    lowest: FloatArray
    highest: FloatArray
    t_low: FloatArray
    t_high: FloatArray
    flags: BoolArray
    lift_off: list[float | None]


def _simulate(
    model: _Model,
    static_state: Callable[[FloatArray], FloatArray],
    roads: list[Road],
    offsets_m: list[float],
    tire_damped: bool,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float,
    start_distance_m: float,
    floors: FloatArray,
) -> _Simulated:
    """Drive a model whose inputs are roads under its wheels, exactly: the engine of
    :func:`simulate_half_car` and :func:`simulate_full_car`.

    Input w of the model is ``roads[w]`` at x_f + ``offsets_m[w]`` (the rear wheels L behind).
    ``static_state`` maps the inputs at t = 0 to the static displacements q (the first half of
    the state); ``floors`` are the outputs' lift-off bounds. A sampled profile must be the road of
    every input (one profile, the wheels L apart).
    """
    positive("speed_m_s", speed_m_s)
    positive("duration_s", duration_s)
    positive("time_step_s", time_step_s)
    finite("start_distance_m", start_distance_m)
    steps = duration_s / time_step_s
    if steps < 1.0 - 1e-9:
        raise ValueError("duration_s must be at least one time_step_s")
    if not steps + 1e-9 < MAX_SIMULATION_SAMPLES:
        raise ValueError(
            f"duration_s/time_step_s + 1 = {math.floor(steps + 1e-9) + 1} samples exceeds the "
            f"limit of {MAX_SIMULATION_SAMPLES}; use a longer time step or a shorter duration"
        )
    samples = math.floor(steps + 1e-9) + 1
    pieces = [road_pieces(road) for road in roads]
    for road, road_piece_list in zip(roads, pieces, strict=True):
        zero_rise = road_piece_list is not None and len(road_piece_list) == 2
        if isinstance(road, Step) and tire_damped and zero_rise:
            raise ImpulsiveStepError()
    sampled = [p is None for p in pieces]
    if any(sampled) and not all(road is roads[0] for road in roads):
        raise ValueError(
            "a sampled or random profile must be the road under every wheel (one profile); "
            "two different roads must both be analytic (bump, pothole, step, sine)"
        )

    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    front_distance = start_distance_m + speed_m_s * time_s
    elevations = np.stack(
        [
            road_elevation_m(road, front_distance + o)
            for road, o in zip(roads, offsets_m, strict=True)
        ],
        axis=1,
    )
    wheels = [start_distance_m + o for o in offsets_m]
    every_piece = None if any(sampled) else tuple(p for wheel in pieces if wheel for p in wheel)
    per_sample = _inner_grid(model, every_piece, speed_m_s, samples, time_step_s)
    inner_step = time_step_s / per_sample
    n = model.a.shape[0] // 2
    with np.errstate(over="ignore", invalid="ignore"):  # checked below
        x0 = np.zeros(2 * n)
        x0[:n] = static_state(elevations[0])
        if any(sampled):
            road = roads[0]
            assert isinstance(road, SampledProfile)
            run = _sampled_run(model, road, wheels, speed_m_s, x0, samples, inner_step, per_sample)
        else:
            analytic = [p for p in pieces if p is not None]
            run = _analytic_run(
                model, analytic, wheels, speed_m_s, x0, samples, inner_step, per_sample
            )
        inputs = np.concatenate([elevations, run.road_velocity], axis=1)
        outputs = run.states @ model.c.T + inputs @ model.d.T
        lowest, highest, t_low, t_high, flags, lift_off = _extremes(model, run, floors, samples)
    if not (
        np.all(np.isfinite(run.states))
        and np.all(np.isfinite(outputs))
        and np.all(np.isfinite(lowest))
        and np.all(np.isfinite(highest))
    ):
        raise ValueError("the simulated response overflows a float; use less extreme values")
    flags[0] = outputs[0] < floors  # the first sample: the state itself, no step before it
    return _Simulated(
        time_s,
        front_distance,
        elevations,
        outputs,
        lowest,
        highest,
        t_low,
        t_high,
        flags,
        lift_off,
    )


def simulate_half_car(
    car: HalfCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float = 0.005,
    start_distance_m: float = 0.0,
) -> HalfCarSimulation:
    """Simulate the half car driving over a road at constant speed.

    Parameters
    ----------
    car : HalfCar
        The vehicle.
    road : Road
        The road (:mod:`olley.physics.roads`).
    speed_m_s : float
        Speed V [m/s], > 0.
    duration_s : float
        Simulated time T [s], > 0.
    time_step_s : float
        Time step h [s], > 0; there are floor(T/h) + 1 samples, at most
        :data:`MAX_SIMULATION_SAMPLES`.
    start_distance_m : float
        Position of the front wheel at t = 0 [m]; the rear wheel starts at start − L.

    Returns
    -------
    HalfCarSimulation
        Time histories sampled at t_k = k h, and the extremes over the continuous time.

    Raises
    ------
    ImpulsiveStepError
        For a step with no rise length on a tire with damping (no finite tire force).

    Notes
    -----
    Model: M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 of :func:`olley.physics.half_car.half_car_matrices`
    with z_0 = (z(x_f), z(x_f − L)), x_f = x_start + V t, as the state space ẋ = A x + B u of
    :func:`olley.physics.half_car.half_car_state_space`, u = (z_0, ż_0).

    Bump, pothole, step and sine: on each analytic piece of the road (a stretch where it is
    c0 + c1 x + cc cos κx + cs sin κx under each wheel), u = D g(τ) with ġ = S g, and
    x(τ0 + ℓ) = Φ x(τ0) + Ψ g(τ0), where Φ and Ψ are the top blocks of expm([[A, B D], [0, S]] ℓ)
    (Van Loan). Over a whole grid step this is x_{k+1} = Φ x_k + f_k, summed by
    :func:`_propagate`; a step in which a wheel reaches a new piece is cut there and its forcing
    f_k chains the parts (Φ(ℓ2) Ψ1 g1 + Ψ2 g2, …). The result is exact at every t_k, whatever h.

    Sampled profile: linear between its samples; first-order hold
    (:func:`first_order_hold_matrices`) on an inner grid with at least one point per profile
    interval under each wheel.

    Extremes: on an inner grid with at least 8 points per period of the fastest mode (|λ|max of
    A) and of the road (V/ℓ, V/λ), and at each piece boundary (both sides), the outputs and
    their time derivatives ẏ = C (A x + B u) + D u̇ are known exactly; between two such points
    each output is taken as the cubic Hermite interpolant of the two ends (error of the order of
    (ω δ)⁴/384 of the amplitude, 1e-3 at 8 points per period), whose stationary points give the
    extremes and whose first crossing of −static load gives the lift-off time.

    The car starts at rest in its static equilibrium on the road under its wheels at t = 0
    (q = K⁻¹ K_0 z_0(0), q̇ = 0): zero deviations when that road is flat, as for the bump, pothole
    and step, which start ahead of the car by default.

    References
    ----------
    Lecture slides "Pitch and bounce" (vehicle passing over a road bump, Gillespie Fig 5.35) and
    "wheelbase filtering" (rear input delayed by L/V, Gillespie Fig 5.29); Wong Fig 7.3 and
    Fig 7.7; Van Loan (1978) for the discretisation.
    """
    tire_damped = car.front.tire_damping_n_s_per_m > 0.0 or car.rear.tire_damping_n_s_per_m > 0.0
    a, b, c, d = half_car_state_space(car)
    model = _Model(a, b, c[: len(SIGNAL_NAMES)], d[: len(SIGNAL_NAMES)])
    mats = half_car_matrices(car)
    front_static, rear_static = static_axle_loads_n(car)
    floors = np.full(len(SIGNAL_NAMES), -np.inf)
    floors[6], floors[7] = -front_static, -rear_static
    run = _simulate(
        model,
        lambda z0: np.asarray(
            np.linalg.solve(mats.stiffness, mats.road_stiffness @ z0), dtype=np.float64
        ),
        [road, road],
        [0.0, -car.wheelbase_m],
        tire_damped,
        speed_m_s,
        duration_s,
        time_step_s,
        start_distance_m,
        floors,
    )
    time_s, front_distance = run.time_s, run.front_distance_m
    road_front, road_rear = run.road_inputs_m[:, 0].copy(), run.road_inputs_m[:, 1].copy()
    outputs, lowest, highest, t_low, t_high, flags, lift_off = (
        run.outputs,
        run.lowest,
        run.highest,
        run.t_low,
        run.t_high,
        run.flags,
        run.lift_off,
    )
    signals = {name: outputs[:, k].copy() for k, name in enumerate(SIGNAL_NAMES)}
    return HalfCarSimulation(
        time_s=time_s,
        front_distance_m=front_distance,
        road_front_m=road_front,
        road_rear_m=road_rear,
        **signals,
        front_static_load_n=front_static,
        rear_static_load_n=rear_static,
        front_lift_off=flags[:, 6].copy(),
        rear_lift_off=flags[:, 7].copy(),
        extremes={
            name: SignalExtremes(
                float(lowest[k]), float(highest[k]), float(t_low[k]), float(t_high[k])
            )
            for k, name in enumerate(SIGNAL_NAMES)
        },
        front_lift_off_time_s=lift_off[6],
        rear_lift_off_time_s=lift_off[7],
    )


@dataclass(frozen=True)
class FullCarSimulation:
    """Time history of the full car driving with a road under one or both tracks.

    Attributes
    ----------
    time_s, front_distance_m : ndarray
        As :class:`HalfCarSimulation`'s.
    road_front_m, road_rear_m : ndarray
        The road under the front wheels (x_f) and the rear wheels (x_f − L) of its track(s), the
        left track's when each track has its own road [m].
    tracks : {"both", "left", "right"}
        Which wheels the road is under.
    signals : dict of str to ndarray
        Each signal of :data:`FULL_CAR_SIGNAL_NAMES` at the samples.
    static_loads_n : tuple of 4 float
        Each corner's static tire load [N].
    lift_off : dict of str to ndarray of bool
        Per corner: the tire left the ground in the step that ends at the sample.
    lift_off_time_s : dict of str to float or None
        Per corner: when the tire first leaves the ground [s].
    extremes : dict of str to SignalExtremes
        Each signal's extremes over the continuous time.
    """

    time_s: FloatArray
    front_distance_m: FloatArray
    road_front_m: FloatArray
    road_rear_m: FloatArray
    tracks: Tracks
    signals: dict[str, FloatArray]
    static_loads_n: tuple[float, float, float, float]
    lift_off: dict[str, BoolArray]
    lift_off_time_s: dict[str, float | None]
    extremes: dict[str, SignalExtremes]


TRACK_INPUTS: dict[str, tuple[tuple[float, float], ...]] = {
    "both": ((1.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.0, 1.0)),
    "left": ((1.0, 0.0), (0.0, 0.0), (0.0, 1.0), (0.0, 0.0)),
    "right": ((0.0, 0.0), (1.0, 0.0), (0.0, 0.0), (0.0, 1.0)),
}
"""For each choice of tracks, the corners' roads from the (front, rear) road inputs."""


def simulate_full_car(
    car: FullCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    tracks: Tracks = "both",
    time_step_s: float = 0.005,
    start_distance_m: float = 0.0,
    right_road: Road | None = None,
) -> FullCarSimulation:
    """Simulate the full car driving over a road under both tracks, or one (the other flat).

    Parameters
    ----------
    car : FullCar
        The vehicle.
    road : Road
        Bump, pothole, step, sine or sampled profile (as :func:`simulate_half_car`).
    speed_m_s, duration_s, time_step_s, start_distance_m : float
        As :func:`simulate_half_car`.
    tracks : {"both", "left", "right"}
        The wheels the road is under; "left" puts a bump under the left wheels only.
    right_road : Road, optional
        A road of its own under the right wheels (``road`` then under the left ones, ``tracks``
        "both"); both must be analytic (bump, pothole, step, sine).

    Returns
    -------
    FullCarSimulation

    Notes
    -----
    The front wheels meet the road at x_f, the rear wheels L later; each corner's road is the
    front or the rear input or nothing (:data:`TRACK_INPUTS`), so the full car's state space
    ẋ = A x + B u (:func:`olley.physics.full_car.full_car_state_space`) with its input columns
    combined is driven by the same two inputs as the half car, by the same exact engine
    (:func:`_simulate`): exact at every sample for an analytic road whatever the time step, a
    profile linear between its own samples, extremes and lift-off found between the samples.
    With the road under both tracks a symmetric car does not roll and equals the half car of
    :func:`olley.physics.full_car.full_car_equivalents`.

    References
    ----------
    Wong Fig 7.3; lecture "Pitch and bounce" (a vehicle passing over a bump, Gillespie Fig 5.35);
    Van Loan (1978).
    """
    if tracks not in TRACK_INPUTS:
        raise ValueError('tracks must be "both", "left" or "right"')
    length = car.wheelbase_m
    if right_road is None:  # one road: the (front, rear) inputs to the corners of the tracks
        combo = np.array(TRACK_INPUTS[tracks])  # (corner, input)
        roads, offsets = [road, road], [0.0, -length]
    else:  # a road per track: each corner its own input
        if tracks != "both":
            raise ValueError('a right_road goes with tracks "both" (road left, right_road right)')
        combo = np.eye(4)
        roads, offsets = [road, right_road, road, right_road], [0.0, 0.0, -length, -length]
    a, b = full_car_state_space(car)
    mats = full_car_matrices(car)
    c = np.zeros((15, 14))
    d = np.zeros((15, 8))
    c[:7, :7] = np.eye(7)
    c[7:], d[7:] = corner_outputs(mats)
    model = _Model(
        a,
        np.concatenate([b[:, :4] @ combo, b[:, 4:] @ combo], axis=1),
        c,
        np.concatenate([d[:, :4] @ combo, d[:, 4:] @ combo], axis=1),
    )
    static = static_corner_loads_n(car)
    floors = np.full(15, -np.inf)
    floors[11:] = -static
    tire_damped = bool(np.any(mats.road_damping > 0.0))
    run = _simulate(
        model,
        lambda z0: np.asarray(
            np.linalg.solve(mats.stiffness, mats.road_stiffness @ (combo @ z0)), dtype=np.float64
        ),
        roads,
        offsets,
        tire_damped,
        speed_m_s,
        duration_s,
        time_step_s,
        start_distance_m,
        floors,
    )
    names = FULL_CAR_SIGNAL_NAMES
    corner_names = FULL_CAR_CORNERS
    return FullCarSimulation(
        time_s=run.time_s,
        front_distance_m=run.front_distance_m,
        road_front_m=run.road_inputs_m[:, 0].copy(),
        road_rear_m=run.road_inputs_m[:, -2 if right_road is not None else 1].copy(),
        tracks=tracks,
        signals={name: run.outputs[:, k].copy() for k, name in enumerate(names)},
        static_loads_n=(float(static[0]), float(static[1]), float(static[2]), float(static[3])),
        lift_off={corner: run.flags[:, 11 + i].copy() for i, corner in enumerate(corner_names)},
        lift_off_time_s={corner: run.lift_off[11 + i] for i, corner in enumerate(corner_names)},
        extremes={
            name: SignalExtremes(
                float(run.lowest[k]),
                float(run.highest[k]),
                float(run.t_low[k]),
                float(run.t_high[k]),
            )
            for k, name in enumerate(names)
        },
    )
