"""Exact stepping of a linear model driven by the road: the block-exponential
discretisations and the blocked recursion x_{k+1} = Φ x_k + f_k, with the data of a run.

References
----------
C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans. Automatic
Control 23(3), 1978, 395-404; G. F. Franklin, J. D. Powell, M. Workman, *Digital Control of
Dynamic Systems*, 3rd ed., 1998, §6.3.2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from olley.physics._checks import positive

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

_BLOCK_STEPS = 16  # steps per block of the recursion (fastest of 8, 16, 32, √N measured)
_SMALL_PRODUCT = 200_000  # multiply-adds per matrix product, below OpenBLAS's threading threshold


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


def propagate(phi: FloatArray, x0: FloatArray, forced: FloatArray) -> FloatArray:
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
class LinearModel:
    """A linear model ẋ = A x + B u, y = C x + D u driven by the road under m wheels.

    u = (r_1 … r_m, ṙ_1 … ṙ_m): the road elevation under each wheel and its velocity.
    """

    a: FloatArray
    b: FloatArray
    c: FloatArray
    d: FloatArray


@dataclass(frozen=True)
class InnerSteps:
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
class Kinks:
    """Points inside inner steps where the road's velocity jumps (a sampled profile's samples).

    ``step`` is the inner step that holds each; ``u_before``/``u_after`` the inputs just before
    and after it (the same elevation, the two one-sided velocities).
    """

    t: FloatArray
    u_before: FloatArray
    u_after: FloatArray
    step: NDArray[np.intp]


@dataclass(frozen=True)
class Run:
    """The state at the samples, the road velocity there (left limits), the inner steps and the
    kinks inside them (None for an analytic road, whose steps are cut at its piece boundaries)."""

    states: FloatArray
    road_velocity: FloatArray
    steps: InnerSteps
    kinks: Kinks | None = None
