"""The response to a sampled (or random) profile, linear between its own samples: a
first-order hold on the inner grid plus the exact ramp responses of the kinks inside each step
(Franklin, Powell, Workman §6.3.2; lecture slide "wheelbase filtering", Gillespie Fig 5.29).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from olley.physics.roads import (
    SampledProfile,
    road_elevation_m,
)
from olley.physics.simulation.stepping import (
    FloatArray,
    InnerSteps,
    Kinks,
    LinearModel,
    Run,
    first_order_hold_matrices,
    propagate,
)

_RAMP_TABLE_POINTS = 16  # intervals of the table of ramp responses over one grid step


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


def _ramp_responses(model: LinearModel, step_s: float) -> tuple[FloatArray, FloatArray, FloatArray]:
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


class _ProfileKinks(NamedTuple):
    """The profile samples a wheel passes strictly inside a grid step: the step j, the time τ
    into it, the wheel, and the jump of the road velocity there (V Δs)."""

    step: NDArray[np.intp]
    tau: FloatArray
    wheel: NDArray[np.intp]
    jump: FloatArray


def _profile_kinks(
    profile: SampledProfile,
    wheel_start_m: list[float],
    speed_m_s: float,
    delta: float,
    steps: int,
    t_last: float,
) -> _ProfileKinks:
    """Every profile sample (and the profile's ends) that a wheel passes within a grid step."""
    distance, elevation = profile.distance_array_m, profile.elevation_array_m
    slopes = np.concatenate([[0.0], np.diff(elevation) / np.diff(distance), [0.0]])
    kink_step, kink_tau, kink_wheel, kink_jump = [], [], [], []
    tolerance_s = _SAME_POINT_M / speed_m_s
    for w, x_start in enumerate(wheel_start_m):
        lo = np.searchsorted(distance, x_start + _SAME_POINT_M, side="right")
        hi = np.searchsorted(distance, x_start + speed_m_s * t_last - _SAME_POINT_M, side="left")
        at = (distance[lo:hi] - x_start) / speed_m_s
        j = np.minimum(np.floor(at / delta).astype(np.intp), steps - 1)
        tau = at - j * delta
        inside = (tau > tolerance_s) & (tau < delta - tolerance_s)
        kink_step.append(j[inside])
        kink_tau.append(tau[inside])
        kink_wheel.append(np.full(int(inside.sum()), w))
        kink_jump.append(speed_m_s * np.diff(slopes)[lo:hi][inside])
    return _ProfileKinks(
        np.concatenate(kink_step),
        np.concatenate(kink_tau),
        np.concatenate(kink_wheel),
        np.concatenate(kink_jump),
    )


def _search_kinks(
    profile: SampledProfile,
    kinks: _ProfileKinks,
    wheel_start_m: list[float],
    speed_m_s: float,
    delta: float,
) -> Kinks:
    """The kinks for the extreme search: when, and the road with its one-sided velocities."""
    at = kinks.step * delta + kinks.tau
    spot = np.stack([x_wheel + speed_m_s * at for x_wheel in wheel_start_m], axis=1)
    elevation_at = road_elevation_m(profile, spot)
    return Kinks(
        t=at,
        u_before=np.concatenate(
            [elevation_at, speed_m_s * _profile_slope(profile, spot, "left")], axis=1
        ),
        u_after=np.concatenate(
            [elevation_at, speed_m_s * _profile_slope(profile, spot, "right")], axis=1
        ),
        step=kinks.step,
    )


def sampled_run(
    model: LinearModel,
    profile: SampledProfile,
    wheel_start_m: list[float],
    speed_m_s: float,
    x0: FloatArray,
    samples: int,
    inner_step_s: float,
    per_sample: int,
) -> Run:
    """Exact response to a profile that is linear between its own samples.

    Over a grid step the road under wheel w is piecewise linear, with kinks at the profile's
    samples (and its ends, beyond which it is held). A first-order hold on the grid takes it as
    its chord r_j + s_c τ; the exact forcing adds, per wheel,

        (s_0 − s_c) J_w(δ) + Σ_k Δs_k J_w(δ − τ_k),

    s_0 the slope just after the grid point, Δs_k the change of slope at the kink τ_k into the
    step and J_w(ℓ) the response to a unit ramp (:func:`_ramp_responses`, interpolated to 1e-9
    of its size). For the extremes, the steps are cut at the kinks, where the state is the cubic
    Hermite interpolant between the grid points and the road and its one-sided velocities are
    the profile's own (Franklin, Powell, Workman §6.3.2).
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
    kinks = _profile_kinks(profile, wheel_start_m, speed_m_s, delta, steps, t[-1])
    if kinks.step.size:
        by_wheel = table.transpose(2, 0, 1), rate.transpose(2, 0, 1)  # (m, K + 1, n)
        ramp = _hermite_rows(lengths, by_wheel[0], by_wheel[1], delta - kinks.tau, kinks.wheel)
        push = ramp * kinks.jump[:, None]  # (kinks, n)
        for column in range(n):
            forced[:, column] += np.bincount(kinks.step, push[:, column], minlength=steps)

    x = np.empty((steps + 1, n))
    x[0] = x0
    x[1:] = propagate(phi, x0, forced)
    velocity = np.zeros((samples, m))
    velocity[1:] = before[per_sample - 1 :: per_sample]
    zeros = np.zeros_like(after)
    inner = InnerSteps(
        t_lo=t[:-1],
        t_hi=t[1:],
        x_lo=x[:-1],
        x_hi=x[1:],
        u_lo=np.concatenate([r[:-1], after], axis=1),
        u_hi=np.concatenate([r[1:], before], axis=1),
        du_lo=np.concatenate([after, zeros], axis=1),
        du_hi=np.concatenate([before, zeros], axis=1),
        sample=np.arange(steps) // per_sample + 1,
    )
    searched = None
    if kinks.step.size:
        searched = _search_kinks(profile, kinks, wheel_start_m, speed_m_s, delta)
    return Run(x[::per_sample].copy(), velocity, inner, searched)
