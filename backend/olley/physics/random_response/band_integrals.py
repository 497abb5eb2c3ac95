"""Exact band integrals of |H|² S over a road PSD for many designs at once: the band cut
where the road's slope changes, closed forms for S ∝ ω^0 and ω^−2, a refined trapezoid rule
for the other slopes, and the chunking of large batches (lecture "Road profile",
S(f) = S(n)/V; Newland ch. 7 and Appendix 1).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Final

import numpy as np

from olley.physics.random_response.common import ComplexArray, FloatArray
from olley.physics.road_psd import (
    RoadPsd,
    spatial_psd_m3,
)
from olley.physics.spectral import (
    PoleResidue,
    delayed_cross_antiderivative,
    over_s,
    power_antiderivative,
)

REFINEMENT_REACH: Final[float] = 0.5
"""The refinement grid reaches ± this fraction of the damped frequency on each side [-]."""


EXACT_EXPONENTS: Final[tuple[float, ...]] = (0.0, 2.0)
"""Road PSD slopes p (S ∝ n^−p) integrated in closed form; other slopes use the quadrature."""

CHUNK_DESIGNS: Final[int] = 4096
"""Designs computed together; larger batches run slower here (they leave the cache)."""

QUADRATURE_LOG_POINTS: Final[int] = 600
"""Log-grid points of the quadrature used for the other slopes, per design."""

QUADRATURE_POINTS_PER_POLE: Final[int] = 121
"""Points of the sinh grid at each resonance of the quadrature (spacing ≤ 0.12 half-power
half-bandwidths for ζ ≥ 0.001)."""


@dataclass(frozen=True)
class RoadSegment:
    """Part of the band where S(f) df = coef ω^−p dω (ω = 2πf) [m²/Hz · Hz]."""

    low_rad_s: FloatArray
    high_rad_s: FloatArray
    exponent: float
    coefficient: FloatArray


def road_segments(
    road: RoadPsd, speed_m_s: FloatArray, band_cycles_per_m: tuple[float, float]
) -> list[RoadSegment]:
    """The band [n_min V, n_max V] cut where the road's slope changes (cut-off, n0).

    S(n) = c n^−p on a segment gives S(f) = S(n)/V = c V^{p−1} f^{−p}, hence
    S(f) df = c V^{p−1} (2π)^{p−1} ω^{−p} dω (lecture "Road profile", S(f) = S(n)/V, f = nV).
    """
    n_min, n_max = band_cycles_per_m
    p2 = road.p1 if road.p2 is None else road.p2
    n0, cutoff = road.n0_cycles_per_m, road.cutoff_cycles_per_m
    pieces: list[tuple[float, float, float, float]] = []  # n_lo, n_hi, p, c (S = c n^-p)
    lowest = n_min
    if cutoff is not None and cutoff > n_min:
        flat = float(spatial_psd_m3(road, np.array([cutoff]))[0])
        pieces.append((n_min, min(cutoff, n_max), 0.0, flat))
        lowest = cutoff
    if lowest < min(n0, n_max):
        pieces.append((lowest, min(n0, n_max), road.p1, road.g_m3 * n0**road.p1))
    if max(lowest, n0) < n_max:
        pieces.append((max(lowest, n0), n_max, p2, road.g_m3 * n0**p2))
    merged: list[tuple[float, float, float, float]] = []
    for piece in pieces:  # one segment where the slope and the law go on (ISO 8608 at n0)
        if merged and merged[-1][2:] == piece[2:] and merged[-1][1] == piece[0]:
            merged[-1] = (merged[-1][0], piece[1], piece[2], piece[3])
        else:
            merged.append(piece)
    two_pi = 2.0 * np.pi
    return [
        RoadSegment(
            low_rad_s=two_pi * lo * speed_m_s,
            high_rad_s=two_pi * hi * speed_m_s,
            exponent=p,
            coefficient=c * speed_m_s ** (p - 1.0) * two_pi ** (p - 1.0),
        )
        for lo, hi, p, c in merged
        if hi > lo
    ]


def quadrature_antiderivative(
    integrand: Callable[[FloatArray], FloatArray],
    poles: ComplexArray,
    low: FloatArray,
    high: FloatArray,
    points: FloatArray,
) -> FloatArray:
    """∫_low^x integrand dω at x = ``points`` (N, E), by the trapezoid rule per design on a log
    grid merged with a sinh grid at each pole (spacing ~0.1 half-power half-bandwidth at the
    peak, reaching ±50 % of the damped frequency) and the points; ``integrand`` maps ω (N, F)
    to (N, *outputs, F)."""
    base = low[:, None] * (high / low)[:, None] ** np.linspace(0.0, 1.0, QUADRATURE_LOG_POINTS)
    omega_d = np.abs(poles.imag)
    width = np.maximum(-poles.real, 1e-300)
    reach = np.arcsinh(REFINEMENT_REACH * np.maximum(omega_d, width) / width)
    t = np.linspace(-1.0, 1.0, QUADRATURE_POINTS_PER_POLE)
    local = omega_d[..., None] + width[..., None] * np.sinh(reach[..., None] * t)
    grid = np.sort(
        np.clip(
            np.concatenate([base, local.reshape(local.shape[0], -1)], axis=1),
            low[:, None],
            high[:, None],
        ),
        axis=1,
    )
    values = integrand(grid)  # (N, *outputs, F)
    extra = (1,) * (values.ndim - 2)
    steps = np.diff(grid, axis=1).reshape(grid.shape[0], *extra, -1)
    cumulative = np.concatenate(
        [
            np.zeros((*values.shape[:-1], 1)),
            np.cumsum(0.5 * (values[..., 1:] + values[..., :-1]) * steps, axis=-1),
        ],
        axis=-1,
    )
    # each point's interval, by one search over the rows laid end to end (row i shifted by i·L)
    n, f = grid.shape
    span = float(np.max(high) * 4.0 + 1.0)
    shift = span * np.arange(n)[:, None]
    x = np.clip(points, low[:, None], high[:, None])
    flat = np.searchsorted((grid + shift).ravel(), (x + shift).ravel(), side="right")
    i = np.clip(flat.reshape(x.shape) - 1 - f * np.arange(n)[:, None], 0, f - 2)
    g0 = np.take_along_axis(grid, i, axis=1)
    g1 = np.take_along_axis(grid, i + 1, axis=1)
    t = np.where(g1 > g0, (x - g0) / np.where(g1 > g0, g1 - g0, 1.0), 0.0)
    index = np.broadcast_to(i.reshape(n, *extra, -1), (*values.shape[:-1], i.shape[1]))
    v0 = np.take_along_axis(values, index, axis=-1)
    v1 = np.take_along_axis(values, index + 1, axis=-1)
    c0 = np.take_along_axis(cumulative, index, axis=-1)
    h = (x - g0).reshape(n, *extra, -1)
    tt = t.reshape(n, *extra, -1)
    # the trapezoid from the interval's start to x, the integrand linear in between
    at: FloatArray = c0 + h * (v0 + 0.5 * tt * (v1 - v0))
    return at


def _segment_power(
    front: PoleResidue,
    rear: PoleResidue | None,
    tau_s: FloatArray | None,
    segment: RoadSegment,
    points: FloatArray,
) -> FloatArray:
    """∫^x |G_f + G_r e^{−jωτ}|² ω^−p dω at x = points (N, E) clipped to the segment, for each
    output: an array (N, *outputs, E), up to a constant per design and output."""
    x = np.clip(points, segment.low_rad_s[:, None], segment.high_rad_s[:, None])
    p = segment.exponent
    if p in EXACT_EXPONENTS:
        gf = front if p == 0.0 else over_s(front)
        total = power_antiderivative(gf, x)
        if rear is not None and tau_s is not None:
            gr = rear if p == 0.0 else over_s(rear)
            total = (
                total + power_antiderivative(gr, x) + delayed_cross_antiderivative(gf, gr, tau_s, x)
            )
        return total

    def integrand(omega: FloatArray) -> FloatArray:
        h = front.at(1j * omega)
        if rear is not None and tau_s is not None:
            h = h + rear.at(1j * omega) * front.expanded(np.exp(-1j * omega * tau_s[:, None]))
        value: FloatArray = np.abs(h) ** 2 * front.expanded(omega**-p)
        return value

    return quadrature_antiderivative(
        integrand, front.poles, segment.low_rad_s, segment.high_rad_s, x
    )


def mean_squares(
    front: PoleResidue,
    rear: PoleResidue | None,
    tau_s: FloatArray | None,
    segments: list[RoadSegment],
    bands_rad_s: FloatArray | None,
) -> tuple[FloatArray, FloatArray | None]:
    """Mean squares (N, *outputs) over the whole band, and (N, *outputs, B) over each [lower,
    upper] of ``bands_rad_s`` (B, 2)."""
    n = front.poles.shape[0]
    total = np.zeros(front.direct.shape)
    b = 0 if bands_rad_s is None else bands_rad_s.shape[0]
    in_bands = np.zeros((*front.direct.shape, b))
    # adjacent bands share an edge: evaluate each edge once
    edges, where = (
        (np.zeros(0), np.zeros((0, 2), dtype=np.intp))
        if bands_rad_s is None
        else np.unique(bands_rad_s, return_inverse=True)
    )
    where = where.reshape(-1, 2)
    for segment in segments:
        points = np.column_stack([segment.low_rad_s, segment.high_rad_s])
        if edges.size:
            points = np.concatenate([points, np.broadcast_to(edges, (n, edges.size))], axis=1)
        f = _segment_power(front, rear, tau_s, segment, points)
        coefficient = segment.coefficient.reshape(n, *(1,) * len(front.outputs))
        total += coefficient * (f[..., 1] - f[..., 0])
        at_edges = f[..., 2:]
        in_bands += coefficient[..., None] * (
            at_edges[..., where[:, 1]] - at_edges[..., where[:, 0]]
        )
    return np.maximum(total, 0.0), None if bands_rad_s is None else np.maximum(in_bands, 0.0)


def in_chunks(
    compute: Callable[[dict[str, FloatArray], FloatArray], tuple[FloatArray, FloatArray | None]],
    arrays: dict[str, FloatArray],
    speed: FloatArray,
) -> tuple[FloatArray, FloatArray | None]:
    """``compute`` on slices of :data:`CHUNK_DESIGNS` designs, the results joined: the arrays of
    a slice stay in the processor's cache, where one pass over 10⁵ designs would not."""
    n = speed.shape[0]
    parts = [
        compute(
            {k: v[i : i + CHUNK_DESIGNS] for k, v in arrays.items()}, speed[i : i + CHUNK_DESIGNS]
        )
        for i in range(0, n, CHUNK_DESIGNS)
    ]
    totals = np.concatenate([total for total, _ in parts], axis=0)
    bands = [band for _, band in parts]
    joined = None if bands[0] is None else np.concatenate([b for b in bands if b is not None])
    return totals, joined
