"""Extremes and tire lift-off between the samples: each output's cubic Hermite interpolant on
the inner steps, its stationary points and its first crossing of −static load (lecture slide
"Pitch and bounce", Gillespie Fig 5.35; Wong Fig 7.3).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from olley.physics.simulation.stepping import BoolArray, FloatArray, InnerSteps, LinearModel, Run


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


class _Ends(NamedTuple):
    """Every output y and its rate ẏ at both ends of every inner step, shape (outputs, steps)."""

    y_lo: FloatArray
    m_lo: FloatArray
    y_hi: FloatArray
    m_hi: FloatArray


KinkValues = tuple[NDArray[np.intp], FloatArray, FloatArray]
"""The outputs the road drives, and their values just before and just after each kink."""


def _step_ends(model: LinearModel, steps: InnerSteps) -> _Ends:
    """y = C x + D u and ẏ = C (A x + B u) + D u̇ at both ends of every step, in one product."""
    outputs = model.c.shape[0]
    n, p = model.a.shape[0], model.d.shape[1]
    ends = np.zeros((2 * outputs, n + 2 * p))
    ends[:outputs, :n], ends[:outputs, n : n + p] = model.c, model.d
    ends[outputs:, :n], ends[outputs:, n : n + p] = model.c @ model.a, model.c @ model.b
    ends[outputs:, n + p :] = model.d
    lo = ends @ np.hstack([steps.x_lo, steps.u_lo, steps.du_lo]).T
    hi = ends @ np.hstack([steps.x_hi, steps.u_hi, steps.du_hi]).T
    return _Ends(lo[:outputs], lo[outputs:], hi[:outputs], hi[outputs:])


def _open_steps(e: _Ends, length: FloatArray, floor: FloatArray) -> BoolArray:
    """The steps whose Hermite piece may pass the ends' extreme or the floor: the cubic stays
    within max(|ℓm0 − Δ|, |ℓm1 − Δ|)/4 of the chord between its ends (Δ = y1 − y0)."""
    chord = e.y_hi - e.y_lo
    reach = 0.25 * np.maximum(np.abs(length * e.m_lo - chord), np.abs(length * e.m_hi - chord))
    end_low, end_high = np.minimum(e.y_lo, e.y_hi), np.maximum(e.y_lo, e.y_hi)
    open_: BoolArray = (
        (end_high + reach > end_high.max(axis=1, keepdims=True))
        | (end_low - reach < end_low.min(axis=1, keepdims=True))
        | ((end_low - reach < floor) & (end_low >= floor))
    )
    return open_


def _kink_candidates(
    model: LinearModel,
    run: Run,
    e: _Ends,
    length: FloatArray,
    open_: BoolArray,
    step_low: FloatArray,
    extremes: _Candidates,
) -> KinkValues:
    """The outputs the road drives (D ≠ 0) at each kink, on both sides.

    Their smooth part C x is the step's cubic Hermite piece (the state is smooth there, only its
    acceleration jumps), plus D u on each side of the kink. Those steps' interiors are closed to
    the stationary-point search (``open_``), and their lowest values go into ``step_low``.
    """
    steps, kinks = run.steps, run.kinks
    assert kinks is not None
    driven = np.flatnonzero(np.any(model.d != 0.0, axis=1))
    j = kinks.step
    open_[np.ix_(driven, j)] = False
    d = model.d[driven]
    smooth = hermite_at(
        (kinks.t - steps.t_lo[j]) / length[j],
        length[j],
        e.y_lo[driven][:, j] - d @ steps.u_lo[j].T,
        e.y_hi[driven][:, j] - d @ steps.u_hi[j].T,
        e.m_lo[driven][:, j] - d @ steps.du_lo[j].T,
        e.m_hi[driven][:, j] - d @ steps.du_hi[j].T,
    )
    before, after = smooth + d @ kinks.u_before.T, smooth + d @ kinks.u_after.T
    extremes.add(driven, np.hstack([before, after]), np.concatenate([kinks.t, kinks.t]))
    order = np.argsort(j, kind="stable")
    starts = np.flatnonzero(np.diff(j[order], prepend=-1))
    lowest_there = np.minimum.reduceat(np.minimum(before, after)[:, order], starts, axis=1)
    held = j[order][starts]
    step_low[np.ix_(driven, held)] = np.minimum(step_low[np.ix_(driven, held)], lowest_there)
    return driven, before, after


def _interior_candidates(
    steps: InnerSteps,
    e: _Ends,
    length: FloatArray,
    open_: BoolArray,
    step_low: FloatArray,
    extremes: _Candidates,
) -> None:
    """The stationary points of the Hermite pieces of the open steps."""
    rows = np.arange(e.y_lo.shape[0])
    cols = np.flatnonzero(open_.any(axis=0))
    if not cols.size:
        return
    span, start = length[cols], steps.t_lo[cols]
    y_lo = e.y_lo[:, cols]
    low, high, s_low, s_high = _hermite_range(
        span, y_lo, e.y_hi[:, cols], e.m_lo[:, cols], e.m_hi[:, cols]
    )
    shut = ~open_[:, cols]  # their interior is not a candidate: stand in the step's start
    low, high = np.where(shut, y_lo, low), np.where(shut, y_lo, high)
    s_low, s_high = np.where(shut, 0.0, s_low), np.where(shut, 0.0, s_high)
    step_low[:, cols] = np.minimum(step_low[:, cols], low)
    extremes.add(
        rows,
        np.hstack([low, high]),
        np.tile(start, 2) + np.hstack([s_low, s_high]) * np.tile(span, 2),
    )


def _below_floors(
    run: Run,
    e: _Ends,
    length: FloatArray,
    below: BoolArray,
    at_kinks: KinkValues | None,
    floors: FloatArray,
    samples: int,
) -> tuple[BoolArray, list[float | None]]:
    """Per sample, whether each output went below its floor in the time step ending there, and
    the first time it did (None if never)."""
    steps = run.steps
    outputs = below.shape[0]
    flags = np.zeros((outputs, samples), dtype=bool)
    first_times: list[float | None] = [None] * outputs
    for k in np.flatnonzero(below.any(axis=1)):
        hits = np.flatnonzero(below[k])
        flags[k, np.unique(steps.sample[hits])] = True
        i = int(hits[np.argmin(steps.t_lo[hits])])
        crossing = None
        if at_kinks is not None and k in at_kinks[0]:
            crossing = _first_crossing_through_kinks(
                run, i, (e.y_lo[k, i], e.y_hi[k, i]), at_kinks, int(k), float(floors[k])
            )
        if crossing is None:
            crossing = _first_crossing(
                float(steps.t_lo[i]),
                float(length[i]),
                (e.y_lo[k, i], e.m_lo[k, i], e.y_hi[k, i], e.m_hi[k, i]),
                float(floors[k]),
            )
        first_times[k] = crossing
    return flags.T, first_times


def search_extremes(
    model: LinearModel, run: Run, floors: FloatArray, samples: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, BoolArray, list[float | None]]:
    """Extremes of every output over the inner steps, and where outputs go below ``floors``.

    ``floors`` holds, per output, the level to watch (−static load for the tire forces, −inf for
    the others). Returns the minima, maxima, the first times they occur, per sample whether an
    output went below its floor in the time step ending there, and the first time it did (None
    if never).

    Notes
    -----
    Only the steps whose Hermite bound passes the ends' extreme, or the floor, are solved for
    their stationary points (:func:`_open_steps`). On a step that holds kinks of the road, an
    output that the road drives directly (a tire force) is not smooth: its candidates there are
    the step's ends and both sides of each kink, between which the road is linear.
    """
    steps = run.steps
    e = _step_ends(model, steps)
    length = steps.t_hi - steps.t_lo
    floor = floors[:, None]
    open_ = _open_steps(e, length, floor)
    step_low = np.minimum(e.y_lo, e.y_hi)
    extremes = _Candidates(model.c.shape[0])
    extremes.add(
        np.arange(model.c.shape[0]),
        np.hstack([e.y_lo, e.y_hi]),
        np.concatenate([steps.t_lo, steps.t_hi]),
    )
    at_kinks = None
    if run.kinks is not None:
        at_kinks = _kink_candidates(model, run, e, length, open_, step_low, extremes)
    _interior_candidates(steps, e, length, open_, step_low, extremes)
    flags, first_times = _below_floors(run, e, length, step_low < floor, at_kinks, floors, samples)
    return (
        extremes.lowest,
        extremes.highest,
        extremes.t_low,
        extremes.t_high,
        flags,
        first_times,
    )


def hermite_at(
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
    run: Run,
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
