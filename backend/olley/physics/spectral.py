"""Exact band integrals of rational response spectra, for a whole batch of linear models at once.

A linear vehicle model's response to the road, y = H(s) z_0, and its weighted forms (ISO 2631-1
Wk, the absorbed-power filter) are rational functions of s. With stable, simple poles each is a
pole–residue sum

    G(s) = d + e s + Σ_k r_k / (s − p_k),

and the integrands of a random response have closed-form antiderivatives in ω:

- |G(jω)|² = |d|² + 2 Re Σ_k β_k / (jω − p_k), β_k = r_k (d̄ + c_k), c_k = −Σ_l r̄_l / (p_k + p̄_l)
  (partial fractions of G(s) G(−s) on s = jω), so ∫ |G|² dω is a sum of complex logarithms;
- G₁(jω) conj(G₂(jω)) e^{jωτ}, the cross term of two inputs τ apart (the half car's front and rear
  wheels on the same track), integrates to exponential integrals E₁ of complex argument.

So the mean square of a response over any band [ω_a, ω_b] costs O(K²) operations per model, with
no frequency grid, for roads whose PSD is a power law ω^−p with p = 0 or 2 on each segment (ISO
8608's w = 2, a constant PSD below a cut-off). All functions broadcast over leading batch axes.

References
----------
- Newland, *An Introduction to Random Vibrations, Spectral and Wavelet Analysis*, §7
  (S_y = |H|² S_x; correlated inputs with a delay, S_y = |H_f + H_r e^{−jωτ}|² S_x) and Appendix 1
  (integrals of rational spectra by partial fractions).
- Kailath, *Linear Systems*, §2.1 (the modal, pole–residue form C (sI − A)⁻¹ B = Σ c v_k w_kᵀ b /
  (s − λ_k) of a state-space model with simple eigenvalues).
- Abramowitz & Stegun, *Handbook of Mathematical Functions*, 5.1.1 (E₁), 5.1.7 (its branch cut on
  the negative real axis), 5.1.51 (asymptotic expansion e^z E₁(z) ~ Σ (−1)ⁿ n!/z^{n+1}).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Final, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

ComplexArray = NDArray[np.complex128]
FloatArray = NDArray[np.float64]
ScalarT = TypeVar("ScalarT", bound=np.generic)

ASYMPTOTIC_E1_RADIUS: Final[float] = 40.0
"""Above this |z|, e^z E₁(z) comes from its asymptotic series (30 terms: relative error < 1e-16)."""

ASYMPTOTIC_E1_TERMS: Final[int] = 30
"""Terms of the asymptotic series of e^z E₁(z)."""

ZERO_AT_ORIGIN_RTOL: Final[float] = 1e-7
"""G(0) counts as zero, so G(s)/s has no pole at 0, when |G(0)| ≤ this × (Σ |r_k/p_k| + |d|),
that scale taken at least 1e-6 of the model's largest output's."""


@dataclass(frozen=True)
class PoleResidue:
    """A batch of rational functions G(s) = d + e s + Σ_k r_k / (s − p_k).

    N models, each with K poles shared by all of its outputs (the eigenvalues of its state
    matrix), and residues per output.

    Attributes
    ----------
    poles : ndarray of complex, shape (N, K)
        p_k [rad/s], Re p_k < 0 (stable, simple).
    residues : ndarray of complex, shape (N, *outputs, K)
        r_k [unit·rad/s].
    direct : ndarray of complex, shape (N, *outputs)
        d, the value at infinity of G − e s [unit].
    slope : ndarray of complex, shape (N, *outputs)
        e, the coefficient of s [unit·s].
    """

    poles: ComplexArray
    residues: ComplexArray
    direct: ComplexArray
    slope: ComplexArray
    fixed_poles: ComplexArray | None = field(default=None, repr=False, compare=False)
    """The last M poles when they are the same for every model (a weighting's): the pair matrix
    1/(p_k + p̄_l) then has a block shared by all models."""
    weighted_outputs: tuple[tuple[int, int, int], ...] = field(
        default=(), repr=False, compare=False
    )
    """(output, start, size): the only fixed poles at which that (flattened) output has residues;
    every other output has residues at the models' own poles only. Empty: no such knowledge."""
    cache: dict[str, ComplexArray] = field(default_factory=dict, repr=False, compare=False)
    """Blocks of the pair matrix, which depend on the poles only: shared by the functions made
    from these on the same poles (:func:`over_s`, indexing)."""

    def _pairs(self, key: str, first: ComplexArray, second: ComplexArray) -> ComplexArray:
        if key not in self.cache:
            self.cache[key] = 1.0 / (first + second)
        return self.cache[key]

    def times_pairs(self, r: ComplexArray) -> ComplexArray:
        """r @ P for r of shape (N, O, K) and the pair matrix P_kl = 1/(p_k + p̄_l) (Hermitian:
        conj(r @ P)_k = Σ_l r̄_l P_kl), by blocks when the last poles are fixed; where an output
        has no residue the result is left 0 (it is only ever multiplied by that residue)."""
        fixed = 0 if self.fixed_poles is None else self.fixed_poles.size
        k = self.poles.shape[1] - fixed
        own = self.poles[:, :k]
        pairs = self._pairs("own", own[:, :, None], np.conj(own)[:, None, :])  # (N, K, K)
        if not fixed:
            product: ComplexArray = np.matmul(r, pairs)
            return product
        assert self.fixed_poles is not None
        blocks = self.weighted_outputs or tuple(
            (o, k, fixed) for o in range(r.shape[1])
        )  # without the knowledge: every output on every fixed pole
        out = np.zeros_like(r)
        special = sorted({o for o, _, _ in blocks})
        plain = [o for o in range(r.shape[1]) if o not in special]
        if plain:
            out[:, plain, :k] = np.matmul(r[:, plain, :k], pairs)
        for o, start, size in blocks:
            mu = self.fixed_poles[start - k : start - k + size]
            # P_km (N, K, M), and P_mm' (M, M), one for all
            cross = self._pairs(f"cross{start}", own[:, :, None], np.conj(mu)[None, None, :])
            fixed_pairs = self._pairs(f"fixed{start}", mu[:, None], np.conj(mu)[None, :])
            rc, rm = r[:, o : o + 1, :k], r[:, o : o + 1, start : start + size]
            # column l of the own poles: Σ_k r_k P_kl + Σ_m r_m P_ml, with P_ml = conj(P_lm)
            out[:, o : o + 1, :k] = np.matmul(rc, pairs) + np.matmul(
                rm, np.conj(np.swapaxes(cross, 1, 2))
            )
            out[:, o : o + 1, start : start + size] = np.matmul(rc, cross) + rm @ fixed_pairs
        return out

    def __getitem__(self, index: int | tuple[int | slice, ...]) -> PoleResidue:
        """The outputs at ``index`` of the output axes (every model kept)."""
        key = (slice(None), *(index if isinstance(index, tuple) else (index,)))
        return PoleResidue(
            self.poles,
            self.residues[key],
            self.direct[key],
            self.slope[key],
            self.fixed_poles,
            cache=self.cache,
        )

    @property
    def outputs(self) -> tuple[int, ...]:
        """The shape of the output axes."""
        return tuple(self.direct.shape[1:])

    def expanded(self, values: NDArray[ScalarT]) -> NDArray[ScalarT]:
        """An array of shape (N, K) reshaped to broadcast against the residues (N, *outputs, K)."""
        return values.reshape(values.shape[0], *(1,) * len(self.outputs), values.shape[-1])

    def at(self, s: ArrayLike) -> ComplexArray:
        """G(s) for s of shape (N, F): an array (N, *outputs, F) [unit]."""
        s_ = np.asarray(s, dtype=np.complex128)
        n, k = self.poles.shape
        flat = self.residues.reshape(n, -1, k)  # (N, O, K)
        inverse = 1.0 / (s_[:, :, None] - self.poles[:, None, :])  # (N, F, K)
        total = np.matmul(flat, np.swapaxes(inverse, 1, 2)).reshape(*self.residues.shape[:-1], -1)
        ones = (..., None)
        value: ComplexArray = (
            self.direct[ones]
            + self.slope[ones] * s_.reshape(n, *(1,) * len(self.outputs), -1)
            + total
        )
        return value


def state_space_pole_residue(
    a: ArrayLike, b0: ArrayLike, b1: ArrayLike, c: ArrayLike, d0: ArrayLike, d1: ArrayLike
) -> PoleResidue:
    """Return H(s) = C (sI − A)⁻¹ (B₀ + s B₁) + D₀ + s D₁ of a batch of state-space models.

    Parameters
    ----------
    a : array_like, shape (N, n, n)
        State matrices, with simple eigenvalues.
    b0, b1 : array_like, shape (N, n, I)
        Input matrices of each road displacement z_0 and of its derivative ż_0.
    c : array_like, shape (N, O, n)
        Output matrices.
    d0, d1 : array_like, shape (N, O, I)
        Feed-through of z_0 and ż_0.

    Returns
    -------
    PoleResidue
        Outputs of shape (O, I): the response of each output to each road displacement.

    Notes
    -----
    With A = V Λ V⁻¹ and s (sI − A)⁻¹ = I + A (sI − A)⁻¹::

        H(s) = (D₀ + C B₁) + D₁ s + Σ_k (C v_k)(w_kᵀ (B₀ + λ_k B₁)) / (s − λ_k)

    with v_k the columns of V and w_kᵀ the rows of V⁻¹ (one eigendecomposition per model).

    References
    ----------
    Kailath, *Linear Systems*, §2.1 (modal form of a state-space model).
    """
    a_ = np.asarray(a, dtype=np.float64)
    b0_, b1_ = np.asarray(b0, dtype=np.float64), np.asarray(b1, dtype=np.float64)
    c_ = np.asarray(c, dtype=np.float64)
    lam, v = np.linalg.eig(a_)
    lam = lam.astype(np.complex128)
    try:
        w = np.linalg.inv(v)
    except np.linalg.LinAlgError:
        raise ValueError(
            "a state matrix has a repeated eigenvalue without a full set of eigenvectors "
            "(defective): the modal form does not exist for these values; move one of them a "
            "little"
        ) from None
    cv = c_ @ v  # (N, O, n)
    wb = w @ b0_ + lam[:, :, None] * (w @ b1_)  # (N, n, I)
    residues = cv[:, :, None, :] * np.swapaxes(wb, 1, 2)[:, None, :, :]  # (N, O, I, n)
    shape = residues.shape[:-1]
    return PoleResidue(
        poles=lam,
        residues=residues.astype(np.complex128),
        direct=(np.asarray(d0, dtype=np.float64) + c_ @ b1_).astype(np.complex128),
        slope=np.broadcast_to(np.asarray(d1, dtype=np.float64), shape).astype(np.complex128),
    )


def over_s(g: PoleResidue) -> PoleResidue:
    """Return G(s)/s for functions that vanish at s = 0 (so G/s has no pole there).

    Notes
    -----
    G(s)/s = e + d/s + Σ_k (r_k/p_k) (1/(s − p_k) − 1/s); the residue at 0 is G(0), which is zero
    for every response of a vehicle to a road displacement (a constant road height moves nothing
    but the static equilibrium), so it is dropped. A ValueError says if it is not zero.

    References
    ----------
    Newland, Appendix 1 (partial fractions).
    """
    scaled = g.residues / g.expanded(g.poles)
    at_zero = g.direct - np.sum(scaled, axis=-1)
    scale = np.sum(np.abs(scaled), axis=-1) + np.abs(g.direct)
    # against the largest output of the model: an output that hardly responds at all (the front
    # of a half car whose axles are uncoupled, r_y² = l_f l_r) carries the others' round-off
    largest = np.max(scale.reshape(scale.shape[0], -1), axis=1)
    scale = np.maximum(scale, largest.reshape(-1, *(1,) * (scale.ndim - 1)) * 1e-6)
    if np.any(np.abs(at_zero) > ZERO_AT_ORIGIN_RTOL * scale):
        raise ValueError("G(0) ≠ 0: G(s)/s has a pole at s = 0")
    return PoleResidue(
        g.poles,
        scaled,
        g.slope.copy(),
        np.zeros_like(g.slope),
        g.fixed_poles,
        g.weighted_outputs,
        g.cache,
    )


def zpk_pole_residue(
    zeros: ArrayLike, poles: ArrayLike, gain: float
) -> tuple[ComplexArray, ComplexArray]:
    """Return the poles and residues of a strictly proper W(s) = k Π (s − z_i) / Π (s − μ_m).

    Parameters
    ----------
    zeros, poles : array_like of complex
        Zeros z_i and simple poles μ_m [rad/s], fewer zeros than poles.
    gain : float
        k.

    Returns
    -------
    poles, residues : ndarray of complex
        μ_m and w_m = k Π_i (μ_m − z_i) / Π_{m'≠m} (μ_m − μ_m').

    References
    ----------
    Newland, Appendix 1 (residues of simple poles).
    """
    z = np.asarray(zeros, dtype=np.complex128)
    mu = np.asarray(poles, dtype=np.complex128)
    if z.size >= mu.size:
        raise ValueError("the weighting must be strictly proper (fewer zeros than poles)")
    others = mu[:, None] - mu[None, :]
    np.fill_diagonal(others, 1.0)
    residues = gain * np.prod(mu[:, None] - z[None, :], axis=1) / np.prod(others, axis=1)
    return mu, residues.astype(np.complex128)


def weighted(
    g: PoleResidue, index: int, filters: Sequence[tuple[ArrayLike, ArrayLike, float]]
) -> PoleResidue:
    """Return G with the outputs W_i(s) G_index(s) appended, for fixed, strictly proper weightings.

    Parameters
    ----------
    g : PoleResidue
        Functions with one output axis and no slope term.
    index : int
        The output to weight.
    filters : sequence of (zeros, poles, gain)
        The weightings W_i (simple poles, fewer zeros than poles).

    Returns
    -------
    PoleResidue
        Outputs (O + len(filters),) on the poles of G followed by those of every W_i: the
        outputs of G have zero residues at the weightings' poles.

    Notes
    -----
    With W = Σ_m w_m/(s − μ_m) and G = d + Σ_k r_k/(s − p_k), the product has the poles p_k with
    residues r_k W(p_k), the poles μ_m with residues w_m G(μ_m), and no direct term.

    References
    ----------
    Newland, Appendix 1; ISO 2631-1:1997 Annex A (the weightings as rational functions of s).
    """
    if len(g.outputs) != 1 or np.any(g.slope[:, index] != 0):
        raise ValueError("weighted() needs G with one output axis, and no slope term to weight")
    n, k = g.poles.shape
    o = g.outputs[0]
    parts = [
        (np.asarray(z, np.complex128), *zpk_pole_residue(z, p, gain), gain)
        for z, p, gain in filters
    ]
    mus = [mu for _, mu, _, _ in parts]
    total = k + sum(mu.size for mu in mus)
    residues = np.zeros((n, o + len(parts), total), dtype=np.complex128)
    residues[:, :o, :k] = g.residues
    chosen = g[index]
    start = k
    for i, (z, mu, w, gain) in enumerate(parts):
        at_poles = (
            gain
            * np.prod(g.poles[..., None] - z, axis=-1)
            / np.prod(g.poles[..., None] - mu, axis=-1)
        )  # W(p_k), (N, K)
        residues[:, o + i, :k] = chosen.residues * at_poles
        residues[:, o + i, start : start + mu.size] = w * chosen.at(
            np.broadcast_to(mu, (n, mu.size))
        )
        start += mu.size
    mu_all = np.concatenate(mus)
    offsets = np.concatenate([[0], np.cumsum([mu.size for mu in mus])[:-1]]).astype(int).tolist()
    poles = np.concatenate([g.poles, np.broadcast_to(mu_all, (n, mu_all.size))], axis=-1)
    zeros = np.zeros((n, len(parts)), dtype=np.complex128)
    return PoleResidue(
        poles=poles,
        residues=residues,
        direct=np.concatenate([g.direct, zeros], axis=1),
        slope=np.concatenate([g.slope, zeros], axis=1),
        fixed_poles=mu_all if g.fixed_poles is None else np.concatenate([g.fixed_poles, mu_all]),
        weighted_outputs=tuple(
            (o + i, k + offset, mu.size)
            for i, (mu, offset) in enumerate(zip(mus, offsets, strict=True))
        )
        if g.fixed_poles is None
        else (),
    )


def _log(z: ComplexArray) -> ComplexArray:
    """The principal complex logarithm from real functions (7× faster than numpy's complex log
    here; |z| stays far from the overflow of z·z̄ for the frequencies of a vehicle)."""
    out = np.empty_like(z)
    out.real = 0.5 * np.log(z.real**2 + z.imag**2)
    out.imag = np.arctan2(z.imag, z.real)
    return out


def _flat(g: PoleResidue, values: ComplexArray) -> ComplexArray:
    """(N, *outputs, K) → (N, O, K) with O the product of the output axes."""
    return values.reshape(values.shape[0], -1, values.shape[-1])


def power_antiderivative(g: PoleResidue, omega_rad_s: ArrayLike) -> FloatArray:
    """Return F(ω) with dF/dω = |G(jω)|², at ω of shape (N, E), for each output: (N, *out, E).

    Notes
    -----
    With G = d + e s + Σ_k r_k/(s − p_k), on s = jω (partial fractions of G(s) G(−s))::

        |G|² = |e|² ω² − 2 Im(d̄ e) ω + |d|² − 2 Re(ē Σ_k r_k) + 2 Re Σ_k β_k/(jω − p_k)
        β_k = r_k (d̄ − ē p_k + c_k),   c_k = −Σ_l r̄_l/(p_k + p̄_l)

    and ∫ dω/(jω − p) = −j Log(jω − p), continuous in ω because Re(jω − p) = −Re p > 0, so
    ∫_a^b |G|² dω = F(b) − F(a) exactly. (A slope e, the tire damper's c_t s in the tire load,
    is integrable over a finite band only.)

    References
    ----------
    Newland, Appendix 1 (mean square of a rational spectrum by partial fractions).
    """
    omega = np.asarray(omega_rad_s, dtype=np.float64)  # (N, E)
    r = _flat(g, g.residues)  # (N, O, K)
    c = -np.conj(g.times_pairs(r))  # c_k = −Σ_l r̄_l/(p_k + p̄_l)
    d = g.direct.reshape(g.direct.shape[0], -1)  # (N, O)
    e = g.slope.reshape(g.slope.shape[0], -1)
    beta = r * (np.conj(d)[..., None] - np.conj(e)[..., None] * g.poles[:, None, :] + c)
    logs = _log(1j * omega[:, :, None] - g.poles[:, None, :])  # (N, E, K)
    total = np.matmul(-1j * beta, np.swapaxes(logs, 1, 2))  # (N, O, E)
    constant = np.abs(d) ** 2 - 2.0 * (np.conj(e) * np.sum(r, axis=-1)).real
    w = omega[:, None, :]
    result = (
        (np.abs(e) ** 2 / 3.0)[..., None] * w**3
        - (np.conj(d) * e).imag[..., None] * w**2
        + constant[..., None] * w
        + 2.0 * total.real
    )
    shaped: FloatArray = result.reshape(*g.direct.shape, omega.shape[-1])
    return shaped


def scaled_exp1(z: ArrayLike) -> ComplexArray:
    """Return e^z E₁(z) on the principal branch, for complex z ≠ 0.

    Notes
    -----
    ``scipy.special.exp1`` times e^z for |z| < 40 (within 1e-12 of mpmath's e1 there); the
    asymptotic series Σ_{n<30} (−1)ⁿ n!/z^{n+1} beyond, where e^z alone would overflow or underflow
    (its terms fall below 1e-16 of the first; it omits the exponentially small ±iπ e^z of the
    branch cut, below 1e-17 there).

    References
    ----------
    Abramowitz & Stegun 5.1.1, 5.1.51; ``scipy.special.exp1``.
    """
    z_ = np.asarray(z, dtype=np.complex128)
    out = np.empty_like(z_)
    near = np.abs(z_) < ASYMPTOTIC_E1_RADIUS
    zn = z_[near]
    out[near] = np.exp(zn) * special.exp1(zn)
    zf = z_[~near]
    if zf.size:
        term = 1.0 / zf
        total = term.copy()
        for n in range(1, ASYMPTOTIC_E1_TERMS):
            term = term * (-n / zf)
            total += term
        out[~near] = total
    return out


def _delayed_pole_antiderivative(
    q: ComplexArray, tau_s: FloatArray, omega: FloatArray
) -> ComplexArray:
    """A continuous antiderivative of e^{jωτ}/(jω − q) in ω: q (N, K), τ (N,), ω (N, E) →
    (N, E, K)."""
    t = tau_s[:, None, None]
    w = omega[:, :, None]
    qq = q[:, None, :]
    u = (qq - 1j * w) * t
    value = 1j * np.exp(1j * w * t) * scaled_exp1(u)
    # the principal E₁ jumps by 2πi where u crosses its cut (Re q < 0, at ω = Im q): add it back
    crossed = (qq.real < 0) & (w > qq.imag)
    result: ComplexArray = value + np.where(
        crossed, 2.0 * np.pi * np.exp(np.where(crossed, qq * t, 0.0)), 0.0
    )
    return result


def delayed_cross_antiderivative(
    g1: PoleResidue, g2: PoleResidue, tau_s: ArrayLike, omega_rad_s: ArrayLike
) -> FloatArray:
    """Return F(ω) with dF/dω = 2 Re[G₁(jω) conj(G₂(jω)) e^{jωτ}], ω of shape (N, E), τ (N,) > 0.

    Notes
    -----
    The cross term of |G₁ + G₂ e^{−jωτ}|². On s = jω, with x = jω::

        G₁ conj G₂ = κ₀ + κ₁ x + κ₂ ω² + Σ_k α_k/(x − p_k) + Σ_l γ_l/(x − q_l),  q_l = −P̄_l
        α_k = r_k (d̄₂ − ē₂ p_k − Σ_l R̄_l/(p_k + P̄_l))
        γ_l = −R̄_l (d₁ + e₁ q_l − Σ_k r_k/(p_k + P̄_l))
        κ₀ = d₁ d̄₂ − e₁ Σ R̄_l − ē₂ Σ r_k,  κ₁ = e₁ d̄₂ − d₁ ē₂,  κ₂ = e₁ ē₂

    (p, r, d, e: poles, residues, direct and slope of G₁; P, R of G₂). With u = (q − jω)τ,
    d/dω [j e^{jωτ} e^u E₁(u)] = e^{jωτ}/(jω − q); e^{jωτ} e^u E₁(u) = e^{qτ} E₁(u). Where
    Re q < 0, u crosses E₁'s cut at ω = Im q and the principal value jumps; the term 2π e^{qτ} for
    ω > Im q makes the antiderivative continuous (on the whole line it is the residue 2π e^{qτ}
    that closing the contour in the upper half plane gives). The polynomial part times e^{jωτ}
    integrates by parts: ∫ e^{jωτ} = e^{jωτ}/(jτ), ∫ ω e^{jωτ} = e^{jωτ}(ω/(jτ) + 1/τ²),
    ∫ ω² e^{jωτ} = e^{jωτ}(ω²/(jτ) + 2ω/τ² − 2/(jτ³)).

    References
    ----------
    Newland §7 (response to two inputs τ apart); Abramowitz & Stegun 5.1.1, 5.1.7.
    """
    tau = np.asarray(tau_s, dtype=np.float64)
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if not (g1.poles is g2.poles or np.array_equal(g1.poles, g2.poles)):
        raise ValueError("the cross term needs G₁ and G₂ on the same poles")
    r1, r2 = _flat(g1, g1.residues), _flat(g2, g2.residues)  # (N, O, K)
    d1 = g1.direct.reshape(g1.direct.shape[0], -1)
    d2 = g2.direct.reshape(g2.direct.shape[0], -1)
    e1 = g1.slope.reshape(g1.slope.shape[0], -1)
    e2 = g2.slope.reshape(g2.slope.shape[0], -1)
    p = g1.poles[:, None, :]
    q = -np.conj(g2.poles)[:, None, :]
    # Σ_l R̄_l/(p_k + p̄_l) = conj(R @ P)_k and Σ_k r_k/(p_k + p̄_l) = (r @ P)_l
    alpha = r1 * (np.conj(d2)[..., None] - np.conj(e2)[..., None] * p - np.conj(g1.times_pairs(r2)))
    gamma = -np.conj(r2) * (d1[..., None] + e1[..., None] * q - g1.times_pairs(r1))
    poles = np.concatenate([g1.poles, -np.conj(g2.poles)], axis=-1)
    weights = np.concatenate([alpha, gamma], axis=-1)  # (N, O, K + L)
    fixed = 0 if g1.fixed_poles is None else g1.fixed_poles.size
    if fixed and np.all(tau == tau[0]) and np.all(omega == omega[:1]):
        # the weightings' poles with one delay and one band for every design (a sweep at one
        # speed and wheelbase): their terms are the same for all, computed once
        k = g1.poles.shape[1]
        own = np.r_[0 : k - fixed, k : 2 * k - fixed]
        shared = np.r_[k - fixed : k, 2 * k - fixed : 2 * k]
        terms = np.empty((*omega.shape, 2 * k), dtype=np.complex128)
        terms[..., own] = _delayed_pole_antiderivative(poles[:, own], tau, omega)
        terms[..., shared] = _delayed_pole_antiderivative(poles[:1, shared], tau[:1], omega[:1])
    else:
        terms = _delayed_pole_antiderivative(poles, tau, omega)  # (N, E, K + L)
    # the polynomial part κ₀ + κ₁ jω + κ₂ ω² times e^{jωτ}, integrated in closed form
    kappa0 = (
        d1 * np.conj(d2) - e1 * np.sum(np.conj(r2), axis=-1) - np.conj(e2) * np.sum(r1, axis=-1)
    )
    kappa1 = e1 * np.conj(d2) - d1 * np.conj(e2)
    kappa2 = e1 * np.conj(e2)
    t = tau[:, None, None]
    w = omega[:, None, :]
    phase = np.exp(1j * w * t)
    polynomial = phase * (
        kappa0[..., None] / (1j * t)
        + 1j * kappa1[..., None] * (w / (1j * t) + 1.0 / t**2)
        + kappa2[..., None] * (w**2 / (1j * t) + 2.0 * w / t**2 - 2.0 / (1j * t**3))
    )
    total = polynomial + np.matmul(weights, np.swapaxes(terms, 1, 2))
    result: FloatArray = (2.0 * total.real).reshape(*g1.direct.shape, omega.shape[-1])
    return result


def undamped_frequency_hz(poles: ComplexArray, rtol: float) -> FloatArray:
    """Natural frequency [Hz] of the least damped pole of each model, NaN when all ζ > ``rtol``.

    Parameters
    ----------
    poles : ndarray of complex, shape (..., K)
        Poles [rad/s].
    rtol : float
        Damping ratio ζ = −Re p/|p| at or below which a pole counts as undamped.

    References
    ----------
    Newland §7.2 (the mean square of an undamped oscillator driven by a wide band is unbounded).
    """
    magnitude = np.abs(poles)
    zeta = np.where(magnitude > 0, -poles.real / np.where(magnitude > 0, magnitude, 1.0), 0.0)
    worst = np.argmin(zeta, axis=-1)
    least = np.take_along_axis(zeta, worst[..., None], axis=-1)[..., 0]
    frequency = np.take_along_axis(magnitude, worst[..., None], axis=-1)[..., 0] / (2 * math.pi)
    result: FloatArray = np.where(least <= rtol, frequency, np.nan)
    return result
