"""The response to an analytic road (bump, pothole, step, sine), integrated exactly piece by
piece: on each piece the road under a wheel is the output of a small linear generator, and the
car and the generator are stepped together by one block matrix exponential (Van Loan 1978;
lecture slide "Pitch and bounce", Gillespie Fig 5.35).
"""

from __future__ import annotations

import bisect
import itertools
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg

from olley.physics.roads import (
    RoadPiece,
)
from olley.physics.simulation.stepping import FloatArray, InnerSteps, LinearModel, Run, propagate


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
    model: LinearModel,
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


def _piece_crossings(
    pieces: list[tuple[RoadPiece, ...]],
    wheel_start_m: list[float],
    speed_m_s: float,
    delta: float,
    t_end: float,
) -> set[float]:
    """Where a wheel passes from one piece to the next, snapped onto the grid when within 1e-9
    of a grid step."""
    crossings: set[float] = set()
    for x_wheel, wheel_pieces in zip(wheel_start_m, pieces, strict=True):
        for piece in wheel_pieces[1:]:
            t = (piece.start_m - x_wheel) / speed_m_s
            if 0.0 < t < t_end:
                k = round(t / delta)
                crossings.add(k * delta if abs(t - k * delta) <= 1e-9 * delta else t)
    return crossings


def _intervals(
    model: LinearModel,
    pieces: list[tuple[RoadPiece, ...]],
    wheel_start_m: list[float],
    speed_m_s: float,
    edges: list[float],
) -> list[_Interval]:
    """The road in generator form between each pair of consecutive ``edges``."""
    intervals = []
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        under = [
            _piece_at(wheel_pieces, x + speed_m_s * mid)
            for x, wheel_pieces in zip(wheel_start_m, pieces, strict=True)
        ]
        intervals.append(_interval(model, under, wheel_start_m, speed_m_s, lo, hi))
    return intervals


@dataclass
class _GridForcing:
    """Per grid step: the forcing f_j of x_{j+1} = Φ x_j + f_j, the road (u, u̇) at both ends,
    and Φ = e^{Aδ} (None when the road is flat throughout)."""

    forced: FloatArray
    u_lo: FloatArray
    u_hi: FloatArray
    du_lo: FloatArray
    du_hi: FloatArray
    phi_step: FloatArray | None


def _grid_forcing(
    intervals: list[_Interval], a: FloatArray, delta: float, steps: int, m: int
) -> _GridForcing:
    """The forcing Ψ g(τ_j) and the road at both ends of every whole grid step of each piece."""
    n = a.shape[0]
    grid = _GridForcing(
        forced=np.zeros((steps, n)),
        u_lo=np.zeros((steps, 2 * m)),
        u_hi=np.zeros((steps, 2 * m)),
        du_lo=np.zeros((steps, 2 * m)),
        du_hi=np.zeros((steps, 2 * m)),
        phi_step=None,
    )
    for iv in intervals:
        j_lo = math.ceil(iv.start_s / delta - 1e-9)
        j_hi = math.floor(iv.end_s / delta + 1e-9)
        if iv.block is None or j_hi <= j_lo:
            continue  # a flat road: no forcing, u and u̇ stay 0 (ṙ = 0, r = 0)
        tau = np.arange(j_lo, j_hi, dtype=np.float64) * delta - iv.start_s
        g_lo, g_hi = iv.basis(tau), iv.basis(tau + delta)
        grid.u_lo[j_lo:j_hi], grid.u_hi[j_lo:j_hi] = g_lo @ iv.d.T, g_hi @ iv.d.T
        grid.du_lo[j_lo:j_hi] = g_lo @ iv.d_rate.T
        grid.du_hi[j_lo:j_hi] = g_hi @ iv.d_rate.T
        phi_step, psi = iv.exponential(delta, a)  # Φ(δ) = e^{Aδ} is the same on every piece
        assert psi is not None
        grid.phi_step = phi_step
        grid.forced[j_lo:j_hi] = g_lo @ psi.T
    return grid


def _split_steps(
    split: list[int],
    edges: list[float],
    intervals: list[_Interval],
    a: FloatArray,
    delta: float,
    forced: FloatArray,
) -> dict[int, list[_Part]]:
    """Cut the grid steps that hold a crossing there; each one's forcing chains its parts,
    f = Φ(ℓ2) (Ψ1 g1) + Ψ2 g2, and so on (written into ``forced``)."""
    n = a.shape[0]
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
    return parts_of


def _search_steps(
    x: FloatArray,
    grid: _GridForcing,
    parts_of: dict[int, list[_Part]],
    delta: float,
    samples: int,
    per_sample: int,
    m: int,
) -> tuple[InnerSteps, FloatArray]:
    """The steps of the extreme search and the road velocity at the samples (left limits).

    The steps are the grid steps, where a split step holds its first part, and after them the
    other parts of the split steps.
    """
    steps = x.shape[0] - 1
    t_lo = np.arange(steps, dtype=np.float64) * delta
    t_hi = t_lo + delta
    x_lo, x_hi = x[:-1], x[1:].copy()
    u_lo, u_hi, du_lo, du_hi = grid.u_lo, grid.u_hi, grid.du_lo, grid.du_hi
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
    inner = InnerSteps(
        t_lo, t_hi, x_lo, x_hi, u_lo, u_hi, du_lo, du_hi, sample=owner // per_sample + 1
    )
    return inner, velocity


def analytic_run(
    model: LinearModel,
    pieces: list[tuple[RoadPiece, ...]],
    wheel_start_m: list[float],
    speed_m_s: float,
    x0: FloatArray,
    samples: int,
    inner_step_s: float,
    per_sample: int,
) -> Run:
    """Integrate the car and the road generator exactly over every piece (Van Loan block
    exponential, see :mod:`olley.physics.simulation`)."""
    a = model.a
    n, m = a.shape[0], len(wheel_start_m)
    delta = inner_step_s
    steps = (samples - 1) * per_sample
    t_end = steps * delta
    crossings = _piece_crossings(pieces, wheel_start_m, speed_m_s, delta, t_end)
    edges = [0.0, *sorted(crossings), t_end]
    intervals = _intervals(model, pieces, wheel_start_m, speed_m_s, edges)
    grid = _grid_forcing(intervals, a, delta, steps, m)
    # Grid steps that hold a crossing (off the grid) are split there.
    split = sorted({math.floor(c / delta) for c in crossings if c / delta != round(c / delta)})
    parts_of = _split_steps(split, edges, intervals, a, delta, grid.forced)
    x = np.empty((steps + 1, n))
    x[0] = x0
    phi_step = grid.phi_step if grid.phi_step is not None else scipy.linalg.expm(a * delta)
    x[1:] = propagate(phi_step, x0, grid.forced)
    inner, velocity = _search_steps(x, grid, parts_of, delta, samples, per_sample, m)
    return Run(x[::per_sample].copy(), velocity, inner)
