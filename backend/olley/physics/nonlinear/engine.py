"""One batched time-stepping engine for the nonlinear quarter, half and full car: many designs
(and many road realisations) at once, a compiled inner loop (numba).

The model of every car is the same form (Wong §7.2, Fig 7.3; Gillespie ch. 5):

    M q̈ = −K q − C q̇ + Σ_c m_c S_c g_c + Σ_t F_t e_t

q the coordinates (deviations from static equilibrium, up positive), M diagonal, K and C the
linear springs and dampers (a corner with a damper curve has its linear damping taken out of C),
g_c the row with x_c = g_c·q, the corner's extension, m_c the number of identical corners it
stands for (2 for a half-car axle, whose values are axle totals), S_c the corner's nonlinear
force on the body (damper curve, bump and rebound stops, through the motion ratio r), and F_t
the dynamic tire force on wheel coordinate e_t: k_t (z_r − z_u) + c_t (ż_r − ż_u), held at −W
(the static load) when the tire may leave the road and the total load would be negative.

Scheme: classical fourth-order Runge–Kutta at a fixed step. Each output step is cut into n
sub-steps so that h·ρ ≤ 1, ρ a bound on the stiffest local linearisation (Gershgorin: for each
coordinate the damping rates Σ|C|/m plus the damper curves' steepest slopes r² dF/dv m_c/m, and
the square root of the rates Σ|K|/m plus the stops' and the tire's): the eigenvalues of every
linearisation then lie where |h λ| ≤ 1, inside RK4's stability region (which reaches 2.78 on the
negative real axis and 2.83 on the imaginary one), however stiff a stop is. The damper energy
∫F·v dt is a state of its own, integrated by the same steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

_RHO_STEP = 1.0  # h·ρ per sub-step
MAX_RK4_STEPS = 20_000_000
"""Most RK4 steps of one call, designs × samples × sub-steps (some 5 s here): a stiffer or
longer run is refused rather than left to run for minutes."""
MAX_DESIGN_STEPS = 4_000_000
"""Most RK4 steps of one design (its road is held at every half step: 64 MB)."""


@dataclass(frozen=True)
class BatchModel:
    """N designs of one car's structure, as the arrays the compiled loop reads.

    Attributes
    ----------
    inverse_mass : ndarray, shape (N, n)
        1/M, the diagonal mass matrix's inverse [1/kg, 1/(kg·m²)].
    stiffness, damping : ndarray, shape (N, n, n)
        K [N/m ...] and C [N·s/m ...], the linear parts.
    extension : ndarray, shape (N, c, n)
        g_c: the corner's extension x_c = g_c·q [m].
    multiplicity, motion_ratio : ndarray, shape (N, c)
        m_c and r_c.
    table_velocity_m_s, table_force_n : ndarray, shape (N, c, P)
        The damper curves, padded with their last point; ``table_points`` (N, c) of them used,
        0 for a corner without a curve.
    bump_gap_m, bump_rate_n_per_m, bump_cubic_n_per_m3 : ndarray, shape (N, c)
        The bump stops (gap inf: none).
    rebound_gap_m, rebound_rate_n_per_m : ndarray, shape (N, c)
        The rebound stops (gap inf: none).
    tire_coordinate : ndarray of int, shape (t,)
        e_t, the wheel coordinate of each tire.
    tire_rate_n_per_m, tire_damping_n_s_per_m, static_load_n : ndarray, shape (N, t)
        k_t, c_t and W.
    lift_off : ndarray of bool, shape (N, t)
        Whether the tire may leave the road.
    """

    inverse_mass: FloatArray
    stiffness: FloatArray
    damping: FloatArray
    extension: FloatArray
    multiplicity: FloatArray
    motion_ratio: FloatArray
    table_velocity_m_s: FloatArray
    table_force_n: FloatArray
    table_points: IntArray
    bump_gap_m: FloatArray
    bump_rate_n_per_m: FloatArray
    bump_cubic_n_per_m3: FloatArray
    rebound_gap_m: FloatArray
    rebound_rate_n_per_m: FloatArray
    tire_coordinate: IntArray
    tire_rate_n_per_m: FloatArray
    tire_damping_n_s_per_m: FloatArray
    static_load_n: FloatArray
    lift_off: NDArray[np.bool_]
    stop_rate_bound_n_per_m: FloatArray

    @property
    def designs(self) -> int:
        return int(self.inverse_mass.shape[0])

    def params(self) -> Params:
        """The arrays in the order the compiled loop reads them."""
        return (
            self.inverse_mass,
            self.stiffness,
            self.damping,
            self.extension,
            self.multiplicity,
            self.motion_ratio,
            self.table_velocity_m_s,
            self.table_force_n,
            self.table_points,
            self.bump_gap_m,
            self.bump_rate_n_per_m,
            self.bump_cubic_n_per_m3,
            self.rebound_gap_m,
            self.rebound_rate_n_per_m,
            self.tire_coordinate,
            self.tire_rate_n_per_m,
            self.tire_damping_n_s_per_m,
            self.static_load_n,
            self.lift_off,
        )


@dataclass(frozen=True)
class BatchRun:
    """What :func:`run_batch` gives, at the output steps t_k = k h, k = 0 … steps.

    Attributes
    ----------
    state : ndarray, shape (N, steps + 1, 2n)
        (q, q̇) (with ``full``; without, every record below has one sample, the last).
    acceleration : ndarray, shape (N, steps + 1, n)
        q̈ from the equations of motion.
    corner : ndarray, shape (N, steps + 1, c, 5)
        Per corner: damper velocity v_d [m/s], damper force F(v_d) [N] (at the damper), bump
        and rebound stop forces [N] (at the stops, ≥ 0), extension x [m] (at the wheel).
    tire : ndarray, shape (N, steps + 1, t)
        The dynamic tire force [N], compression positive (−W while airborne).
    damper_energy_j : ndarray, shape (N, steps + 1, c)
        ∫F·v_d dt of one corner's damper since t = 0 [J].
    body_acceleration_m_s2 : ndarray, shape (N, steps + 1)
        q̈ of the first coordinate (the body's bounce), always recorded.
    summary : ndarray, shape (N, c, :data:`SUMMARY_COLUMNS`)
        The running sums over the samples from ``skip`` on (corner c with its tire, tire c).
    sub_steps : int
        RK4 steps per output step.
    """

    state: FloatArray
    acceleration: FloatArray
    corner: FloatArray
    tire: FloatArray
    damper_energy_j: FloatArray
    body_acceleration_m_s2: FloatArray
    summary: FloatArray
    sub_steps: int


def sub_steps(model: BatchModel, time_step_s: float, steps: int = 1) -> int:
    """RK4 steps per output step: h·ρ ≤ 1 for the stiffest design (see the module's notes);
    ValueError when ``steps`` output steps of every design would take more than
    :data:`MAX_DESIGN_STEPS` or :data:`MAX_RK4_STEPS` RK4 steps."""
    inv_m = model.inverse_mass
    damping = np.abs(model.damping).sum(axis=2) * inv_m
    stiffness = np.abs(model.stiffness).sum(axis=2) * inv_m
    slopes = np.zeros(model.table_points.shape)
    for index in np.ndindex(*model.table_points.shape):
        p = int(model.table_points[index])
        if p >= 2:
            v = model.table_velocity_m_s[index][:p]
            f = model.table_force_n[index][:p]
            slopes[index] = float(np.max(np.diff(f) / np.diff(v)))
    r2m = model.motion_ratio**2 * model.multiplicity
    g = np.abs(model.extension)  # (N, c, n)
    damping = damping + np.einsum("dc,dcn->dn", r2m * slopes, g) * inv_m
    stiffness = stiffness + np.einsum("dc,dcn->dn", r2m * model.stop_rate_bound_n_per_m, g) * inv_m
    for t, coordinate in enumerate(model.tire_coordinate):
        damping[:, coordinate] += model.tire_damping_n_s_per_m[:, t] * inv_m[:, coordinate]
        stiffness[:, coordinate] += model.tire_rate_n_per_m[:, t] * inv_m[:, coordinate]
    rho = float(np.max(damping + np.sqrt(stiffness)))
    if not math.isfinite(rho):
        raise ValueError("the model's rates overflow a float; use less extreme values")
    sub = max(1, math.ceil(time_step_s * rho / _RHO_STEP - 1e-9))
    if steps * sub > MAX_DESIGN_STEPS or model.designs * steps * sub > MAX_RK4_STEPS:
        raise ValueError(_too_stiff(sub, time_step_s))
    return sub


def _too_stiff(sub: int, time_step_s: float) -> str:
    return (
        f"the car is too stiff for its masses at this step: {sub} RK4 steps per time step of "
        f"{time_step_s:g} s (a stop's or the tire's rate, or a damper's slope, against a small "
        f"mass), more than {MAX_DESIGN_STEPS} in a run; use softer stops, heavier masses or "
        "fewer samples"
    )


@numba.njit(cache=True, inline="always", error_model="numpy")
def _table(v: float, tv: FloatArray, tf: FloatArray, i: int, c: int, count: int) -> float:
    """Damper curve (i, c) at v: linear between its points, along the end slopes beyond."""
    if v <= tv[i, c, 0]:
        slope = (tf[i, c, 1] - tf[i, c, 0]) / (tv[i, c, 1] - tv[i, c, 0])
        return float(tf[i, c, 0] + slope * (v - tv[i, c, 0]))
    last = count - 1
    if v >= tv[i, c, last]:
        slope = (tf[i, c, last] - tf[i, c, last - 1]) / (tv[i, c, last] - tv[i, c, last - 1])
        return float(tf[i, c, last] + slope * (v - tv[i, c, last]))
    lo, hi = 0, last
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tv[i, c, mid] <= v:
            lo = mid
        else:
            hi = mid
    rise = (tf[i, c, hi] - tf[i, c, lo]) * (v - tv[i, c, lo])
    return float(tf[i, c, lo] + rise / (tv[i, c, hi] - tv[i, c, lo]))


Params = tuple[
    FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray,
    FloatArray, IntArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, IntArray,
    FloatArray, FloatArray, FloatArray, NDArray[np.bool_],
]  # fmt: skip
"""The model's arrays in the compiled loop's order (:meth:`BatchModel.params`)."""


@numba.njit(cache=True, inline="always", error_model="numpy")
def _forces(
    i: int,
    q: FloatArray,
    qd: FloatArray,
    zr: FloatArray,
    zrd: FloatArray,
    ri: int,
    j: int,
    p: Params,
    acc: FloatArray,
    corner: FloatArray,
    tire: FloatArray,
) -> None:
    """q̈ of design i into ``acc``, the road being sample j of realisation ri; each corner's
    (v_d, F_d, F_bump, F_rebound, x) into ``corner``; each tire's dynamic force into ``tire``."""
    inv_m, kk, cc, gg, mult, ratio, tv, tf, tn, bgap, bk, bk3, rgap, rk, tdof, kt, ct, w, lift = p
    n = q.shape[0]
    for a in range(n):
        total = 0.0
        for k in range(n):
            total -= kk[i, a, k] * q[k] + cc[i, a, k] * qd[k]
        acc[a] = total
    for c in range(gg.shape[1]):
        x = 0.0
        xd = 0.0
        for k in range(n):
            x += gg[i, c, k] * q[k]
            xd += gg[i, c, k] * qd[k]
        r = ratio[i, c]
        vd = r * xd
        fd = 0.0
        if tn[i, c] >= 2:
            fd = _table(vd, tv, tf, i, c, tn[i, c])
        fb = 0.0
        delta = -r * x - bgap[i, c]
        if delta > 0.0:
            fb = bk[i, c] * delta + bk3[i, c] * delta * delta * delta
        fr = 0.0
        delta = r * x - rgap[i, c]
        if delta > 0.0:
            fr = rk[i, c] * delta
        s = mult[i, c] * r * (fb - fd - fr)
        for k in range(n):
            acc[k] += s * gg[i, c, k]
        corner[c, 0] = vd
        corner[c, 1] = fd
        corner[c, 2] = fb
        corner[c, 3] = fr
        corner[c, 4] = x
    for t in range(tdof.shape[0]):
        u = tdof[t]
        f = kt[i, t] * (zr[ri, j, t] - q[u]) + ct[i, t] * (zrd[ri, j, t] - qd[u])
        if lift[i, t] and f < -w[i, t]:
            f = -w[i, t]
        acc[u] += f
        tire[t] = f
    for a in range(n):
        acc[a] *= inv_m[i, a]


SUMMARY_COLUMNS = 6
"""Per corner (and its tire), over the output samples: the sums of the extension² and of the
dynamic tire force², the samples airborne, in bump-stop and in rebound-stop contact, and the
damper energy at the end."""


@numba.njit(cache=True, error_model="numpy")
def _record(
    i: int,
    k: int,
    full: bool,
    q: FloatArray,
    qd: FloatArray,
    acc: FloatArray,
    corner: FloatArray,
    tire: FloatArray,
    e: FloatArray,
    out: Outputs,
    w: FloatArray,
    skip: int,
) -> None:
    """Sample k of design i: the records (with ``full``), the first coordinate's acceleration,
    and, from sample ``skip`` on, the running sums of :data:`SUMMARY_COLUMNS`."""
    out_state, out_acc, out_corner, out_tire, out_energy, out_body, out_summary = out
    n = q.shape[0]
    if full:  # without ``full`` the records have one sample: the first, then the last
        r = k if out_state.shape[1] > 1 else 0
        out_state[i, r, :n] = q
        out_state[i, r, n:] = qd
        out_acc[i, r] = acc
        out_corner[i, r] = corner
        out_tire[i, r] = tire
        out_energy[i, r] = e
    out_body[i, k] = acc[0]
    if k < skip:
        return
    for c in range(corner.shape[0]):
        out_summary[i, c, 0] += corner[c, 4] * corner[c, 4]
        if corner[c, 2] > 0.0:
            out_summary[i, c, 3] += 1.0
        if corner[c, 3] > 0.0:
            out_summary[i, c, 4] += 1.0
        out_summary[i, c, 5] = e[c]
    for t in range(tire.shape[0]):
        out_summary[i, t, 1] += tire[t] * tire[t]
        if tire[t] <= -w[i, t]:
            out_summary[i, t, 2] += 1.0


Outputs = tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]
"""The records (state, acceleration, corner, tire, energy), the body's acceleration, the sums."""


@numba.njit(cache=True, parallel=True, error_model="numpy")
def _run(
    x0: FloatArray,
    road_z: FloatArray,
    road_zd: FloatArray,
    road_index: IntArray,
    h: float,
    sub: int,
    steps: int,
    p: Params,
    full: bool,
    out: Outputs,
    skip: int,
) -> None:
    designs = x0.shape[0]
    n = p[0].shape[1]
    nc = p[3].shape[1]
    nt = p[14].shape[0]
    w = p[17]
    for i in numba.prange(designs):
        ri = road_index[i]
        q = x0[i, :n].copy()
        qd = x0[i, n:].copy()
        e = np.zeros(nc)
        acc = np.zeros(n)
        corner = np.zeros((nc, 5))
        tire = np.zeros(nt)
        kq, kv, ke = np.zeros((4, n)), np.zeros((4, n)), np.zeros((4, nc))
        qs, vs = np.zeros(n), np.zeros(n)
        half = 0.5 * h
        _forces(i, q, qd, road_z, road_zd, ri, 0, p, acc, corner, tire)
        _record(i, 0, True, q, qd, acc, corner, tire, e, out, w, skip)
        for k in range(steps):
            for s in range(sub):
                j = 2 * (k * sub + s)  # road samples every h/2: stages at j, j+1, j+1, j+2
                qs[:] = q
                vs[:] = qd
                for st in range(4):
                    _forces(i, qs, vs, road_z, road_zd, ri, j + (st + 1) // 2, p, acc, corner, tire)
                    for m in range(n):
                        kq[st, m] = vs[m]
                        kv[st, m] = acc[m]
                    for c in range(nc):
                        ke[st, c] = corner[c, 0] * corner[c, 1]
                    if st < 3:  # the next stage's state: half a step, half a step, a step
                        f = half if st < 2 else h
                        for m in range(n):
                            qs[m] = q[m] + f * kq[st, m]
                            vs[m] = qd[m] + f * kv[st, m]
                for m in range(n):
                    q[m] += h / 6.0 * (kq[0, m] + 2.0 * kq[1, m] + 2.0 * kq[2, m] + kq[3, m])
                    qd[m] += h / 6.0 * (kv[0, m] + 2.0 * kv[1, m] + 2.0 * kv[2, m] + kv[3, m])
                for c in range(nc):
                    e[c] += h / 6.0 * (ke[0, c] + 2.0 * ke[1, c] + 2.0 * ke[2, c] + ke[3, c])
            j = 2 * (k + 1) * sub
            _forces(i, q, qd, road_z, road_zd, ri, j, p, acc, corner, tire)
            _record(i, k + 1, full or k + 1 == steps, q, qd, acc, corner, tire, e, out, w, skip)


def run_batch(
    model: BatchModel,
    initial_state: FloatArray,
    road_elevation_m: FloatArray,
    road_velocity_m_s: FloatArray,
    road_index: IntArray,
    time_step_s: float,
    steps: int,
    sub: int,
    full: bool = True,
    skip: int = 0,
) -> BatchRun:
    """Integrate N designs over ``steps`` output steps of ``time_step_s``.

    Parameters
    ----------
    model : BatchModel
        The N designs.
    initial_state : ndarray, shape (N, 2n)
        (q, q̇) at t = 0.
    road_elevation_m, road_velocity_m_s : ndarray, shape (R, 2·steps·sub + 1, t)
        Each road realisation under each tire, and its vertical velocity, every h/(2 sub) (the
        RK4 stages' times).
    road_index : ndarray of int, shape (N,)
        The realisation each design drives on.
    time_step_s, steps, sub : float, int, int
        Output step, number of output steps, RK4 steps per output step (:func:`sub_steps`).
    full : bool
        Record every signal at every sample (default); else only the body's acceleration and
        the summaries (a batch of thousands of designs).
    skip : int
        The summaries start at this sample (a run-in left out; default 0).

    Returns
    -------
    BatchRun
    """
    n = model.inverse_mass.shape[1]
    nc = model.extension.shape[1]
    nt = model.tire_coordinate.shape[0]
    if nt != nc:
        raise ValueError(f"one tire per corner: {nc} corners, {nt} tires")
    if steps * sub > MAX_DESIGN_STEPS or model.designs * steps * sub > MAX_RK4_STEPS:
        raise ValueError(_too_stiff(sub, time_step_s))
    designs, samples = model.designs, steps + 1 if full else 1
    state = np.zeros((designs, samples, 2 * n))
    acc = np.zeros((designs, samples, n))
    corner = np.zeros((designs, samples, nc, 5))
    tire = np.zeros((designs, samples, nt))
    energy = np.zeros((designs, samples, nc))
    body = np.zeros((designs, steps + 1))
    summary = np.zeros((designs, nc, SUMMARY_COLUMNS))
    _run(
        np.ascontiguousarray(initial_state, np.float64),
        np.ascontiguousarray(road_elevation_m, np.float64),
        np.ascontiguousarray(road_velocity_m_s, np.float64),
        np.ascontiguousarray(road_index, np.int64),
        time_step_s / sub,
        sub,
        steps,
        model.params(),
        full,
        (state, acc, corner, tire, energy, body, summary),
        skip,
    )
    return BatchRun(state, acc, corner, tire, energy, body, summary, sub)
