"""The maxima of frequency-response curves, located on the model between the grid's points
(lecture slides "Quarter car model: transmissibility" and "Pitch and bounce": the resonance
peaks of |H(f)|).

A script that takes the largest value of a sampled curve gets an answer that depends on the grid
(1.221 Hz at 400 points for a peak at 1.225 Hz). :func:`curve_peaks` finds every local maximum of
each curve on a fine search grid, then refines each one by successive parabolic interpolation on
the model itself, so that a peak's frequency and value depend on the model only.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

SEARCH_POINTS = 512
"""Points of the search grid, log-spaced over the requested range (from f_max·1e-6 above 0 Hz
when the range starts at 0)."""
_ITERATIONS = 2  # parabolic steps; the stencil, first the search grid's spacing, then 30-fold
_SHRINK = 30.0  # smaller: the vertex within ~1e-7 of f, the value within ~1e-12


@dataclass(frozen=True)
class Peak:
    """A local maximum of a curve: where it lies and its value.

    Attributes
    ----------
    frequency_hz : float
        Frequency of the maximum [Hz].
    value : float
        The curve's value there [the curve's unit].
    """

    frequency_hz: float
    value: float


@functools.lru_cache(maxsize=64)
def _search_grid(f_min_hz: float, f_max_hz: float) -> FloatArray:
    """:data:`SEARCH_POINTS` points over the range, log-spaced (from 0 Hz: 0, then log-spaced
    from f_max·1e-6). It depends on the range only, not on the answer's points: merging the
    two would put points 1e-12 apart, whose rounding noise makes false maxima."""
    if f_min_hz > 0.0:
        grid = np.geomspace(f_min_hz, f_max_hz, SEARCH_POINTS)
    else:
        low = f_max_hz * 1e-6
        grid = np.concatenate([[0.0], np.geomspace(low, f_max_hz, SEARCH_POINTS - 1)])
    grid.flags.writeable = False  # shared by every call with this range
    return grid


def curve_peaks(
    magnitudes: Callable[[FloatArray], FloatArray],
    frequency_hz: ArrayLike,
    zero_below: ArrayLike = 0.0,
) -> list[list[Peak]]:
    """Every interior local maximum of each of K curves |H_k(f)| over the range of a grid.

    Parameters
    ----------
    magnitudes : callable
        f [Hz] (shape (F,)) → the K curves at f, shape (K, F), real and ≥ 0; the model itself
        (a frequency response evaluated anew), not a sampled curve.
    frequency_hz : array_like
        The answer's grid [Hz], increasing; its first and last points bound the search.
    zero_below : array_like, optional
        Per curve (or one for all), the value below which the whole curve counts as zero, so
        has no peak: a response that vanishes by symmetry (the roll of a symmetric car on the
        same road under both tracks) is rounding noise of ~1e-17, whose wiggles are no peaks.

    Returns
    -------
    list of list of Peak
        For each curve, its maxima in increasing frequency. A maximum at an end of the range is
        not a peak (the curve may go on rising beyond it), and is left out.

    Notes
    -----
    Each curve is evaluated on a search grid of :data:`SEARCH_POINTS` log-spaced points over
    the answer's range, not on the answer's points, so the peaks do not depend on them. A point
    higher than both its neighbours brackets a maximum, which successive parabolic
    interpolation on the model (a parabola through three points, its vertex the next centre,
    the stencil shrunk 30-fold) locates to ~1e-7 relative in frequency, and so, the curve being
    flat there, to ~1e-12 relative in value, all brackets at once. Two peaks closer than about
    twice the search grid's spacing (1.1 % of the frequency over 2.5 decades) are seen as one.

    References
    ----------
    Lecture slides "Quarter car model" (transmissibility, its resonance peaks), "Pitch and
    bounce"; W. H. Press et al., *Numerical Recipes*, 3rd ed., 2007, §10.3 (parabolic
    interpolation).
    """
    grid = np.asarray(frequency_hz, dtype=np.float64).ravel()
    if grid.size < 2 or not np.all(np.isfinite(grid)):
        return []
    search = _search_grid(float(grid[0]), float(grid[-1]))
    values = np.asarray(magnitudes(search), dtype=np.float64)
    inner = (values[:, 1:-1] > values[:, :-2]) & (values[:, 1:-1] >= values[:, 2:])
    zero = values.max(axis=1) < np.broadcast_to(np.asarray(zero_below, np.float64), len(values))
    inner[zero] = False
    curve, index = np.nonzero(inner)
    index = index + 1
    # Successive parabolic interpolation on every bracket at once: the curve at x − h, x and
    # x + h, x moved to the vertex of their parabola (within the three points), h shrunk. The
    # answer is the highest point evaluated (the last vertex, but for a flat top).
    x = search[index]
    h = 0.5 * (search[index + 1] - search[index - 1])
    rows = np.concatenate([curve, curve, curve])
    tried_f, tried_v = [x], [values[curve, index]]
    for _ in range(_ITERATIONS):
        f3 = np.concatenate([x - h, x, x + h])
        y = _at(magnitudes, rows, f3).reshape(3, -1)
        tried_f.append(f3.reshape(3, -1))
        tried_v.append(y)
        curvature = y[0] - 2.0 * y[1] + y[2]
        with np.errstate(divide="ignore", invalid="ignore"):
            shift = np.where(curvature < 0.0, 0.5 * h * (y[0] - y[2]) / curvature, 0.0)
        x = x + np.clip(shift, -h, h)
        h = h / _SHRINK
    tried_f.append(x)
    tried_v.append(_at(magnitudes, curve, x))
    all_f, all_v = np.vstack(tried_f), np.vstack(tried_v)
    best = np.argmax(all_v, axis=0)
    columns = np.arange(curve.size)
    best_f, best_value = all_f[best, columns].tolist(), all_v[best, columns].tolist()
    found: list[list[Peak]] = [[] for _ in range(values.shape[0])]
    for k, f, v in zip(curve.tolist(), best_f, best_value, strict=True):
        found[k].append(Peak(f, v))
    return found


def _at(
    magnitudes: Callable[[FloatArray], FloatArray], curve: NDArray[np.intp], f: FloatArray
) -> FloatArray:
    """Curve ``curve[i]`` at ``f[i]``, for every i (the model evaluated once for all)."""
    if f.size == 0:
        return np.zeros(0)
    return np.asarray(magnitudes(f), dtype=np.float64)[curve, np.arange(f.size)]


ComplexArray = NDArray[np.complex128]
_MODAL_CONDITION = 1e8  # above it the eigenvectors are too close to dependent: solve instead


def state_space_magnitudes(
    a: FloatArray,
    b: FloatArray,
    c: FloatArray,
    d: FloatArray,
    road: Callable[[FloatArray], ComplexArray],
) -> Callable[[FloatArray], FloatArray]:
    """|Y(jω)| of ẋ = A x + B u, y = C x + D u, for the road input u = road(ω), at any f.

    Parameters
    ----------
    a, b, c, d : ndarray
        The model, shapes (n, n), (n, m), (K, n), (K, m).
    road : callable
        ω [rad/s] (shape (F,)) → the inputs per unit road, shape (m, F) (e.g. (1, jω) for a
        road displacement that also enters through its velocity).

    Returns
    -------
    callable
        f [Hz] (shape (F,)) → |Y|, shape (K, F): the magnitudes :func:`curve_peaks` needs.

    Notes
    -----
    With A = V Λ V⁻¹, X = V (jω − Λ)⁻¹ V⁻¹ B u: after one eigen-decomposition each frequency
    costs O(n (m + K)), so the search grid and the refinement are cheap. When V is
    ill-conditioned (a nearly defective A, such as two equal critically damped modes), each
    frequency is solved directly, (jω I − A) X = B u.

    References
    ----------
    Franklin, Powell & Emami-Naeini, *Feedback Control of Dynamic Systems*, §7.2 (the transfer
    function C (sI − A)⁻¹ B + D); lecture slide "Quarter car model" (the frequency response).
    """
    if not all(np.all(np.isfinite(m)) for m in (a, b, c, d)):
        raise ValueError("the model's matrices overflow a float; use less extreme values")
    eigenvalues, vectors = np.linalg.eig(a)
    modal = bool(np.linalg.cond(vectors) < _MODAL_CONDITION)
    if modal:
        into = np.linalg.solve(vectors, b.astype(np.complex128))
        out = c @ vectors

    def magnitudes(frequency_hz: FloatArray) -> FloatArray:
        omega = 2.0 * np.pi * np.asarray(frequency_hz, dtype=np.float64)
        u = road(omega)
        s = 1j * omega
        if modal:
            x = out @ ((into @ u) / (s[None, :] - eigenvalues[:, None]))
        else:
            pencil = s[:, None, None] * np.eye(a.shape[0]) - a[None]
            states = np.linalg.solve(pencil, (b @ u).T[:, :, None])[:, :, 0].T
            x = c @ states
        return np.asarray(np.abs(x + d @ u), dtype=np.float64)

    return magnitudes
