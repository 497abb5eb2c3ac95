"""Exact band integrals of rational spectra (olley.physics.spectral) against independent references.

The references are written here from the definitions: the transfer function of a state-space model
H(s) = C (sI − A)⁻¹ (b₀ + s b₁) + d₀ + s d₁ evaluated with ``numpy.linalg.solve`` (no
eigendecomposition, no partial fractions), its band integrals by adaptive Gauss–Kronrod quadrature
(``scipy.integrate.quad``, QUADPACK), and e^z E₁(z) by ``mpmath`` at 30 significant digits.

The random models are seeded (reproducible). Each has a lightly damped pair of poles (ζ = 0.01), a
well-damped pair and a real pole, hidden behind a random similarity transform so that A is a full
matrix; a direct term comes from d₀ and from C b₁.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import mpmath
import numpy as np
import pytest
from numpy.typing import NDArray
from olley.physics.spectral import (
    ASYMPTOTIC_E1_RADIUS,
    PoleResidue,
    delayed_cross_antiderivative,
    over_s,
    power_antiderivative,
    scaled_exp1,
    state_space_pole_residue,
    weighted,
)
from scipy import integrate

QUAD_RTOL = 1e-12
"""Requested relative accuracy of the reference quadratures."""

RTOL = 1e-9
"""Accepted relative difference between a closed-form band integral and its quadrature."""

LIGHT_DAMPING_RATIO = 0.01

STATES = 5
IDENTITY = np.eye(STATES)


@dataclass(frozen=True)
class Model:
    """ẋ = A x + b₀ u + b₁ u̇ (in the form of a road input and its rate), y = C x + d₀ u + d₁ u̇."""

    a: NDArray[np.float64]
    b0: NDArray[np.float64]
    b1: NDArray[np.float64]
    c: NDArray[np.float64]
    d0: NDArray[np.float64]
    d1: NDArray[np.float64]
    poles: tuple[complex, ...]
    """The eigenvalues of A that the model was built with (upper-half-plane member of each pair
    and the real ones)."""

    def transfer(self, s: complex) -> NDArray[np.complex128]:
        """H(s) = C (sI − A)⁻¹ (b₀ + s b₁) + d₀ + s d₁, shape (outputs, inputs)."""
        x = np.linalg.solve(s * IDENTITY - self.a, self.b0 + s * self.b1)
        value: NDArray[np.complex128] = self.c @ x + self.d0 + s * self.d1
        return value

    def resonances_rad_s(self) -> list[float]:
        """±Im p of every pole: where |H(jω)|² peaks (the quadratures split there)."""
        return sorted({x for p in self.poles for x in (p.imag, -p.imag)})

    @property
    def light_damped_frequency(self) -> float:
        """Im p of the lightly damped pole [rad/s]."""
        return self.poles[0].imag

    @property
    def largest_pole(self) -> float:
        return max(abs(p) for p in self.poles)


def random_model(
    rng: np.random.Generator, inputs: int = 2, outputs: int = 2, with_slope: bool = False
) -> Model:
    """A stable model with 5 states: poles ζ = 0.01 (ω_n 2–50 rad/s), ζ 0.1–0.7 (1–100 rad/s),
    and one real pole (−0.3 to −100 rad/s), behind a similarity T of condition number ≤ 16."""
    wn = 10 ** rng.uniform(0.3, 1.7)
    light = complex(-LIGHT_DAMPING_RATIO * wn, wn * math.sqrt(1 - LIGHT_DAMPING_RATIO**2))
    wn2, zeta2 = 10 ** rng.uniform(0.0, 2.0), rng.uniform(0.1, 0.7)
    damped = complex(-zeta2 * wn2, wn2 * math.sqrt(1 - zeta2**2))
    real = -(10 ** rng.uniform(-0.5, 2.0))
    j = np.zeros((STATES, STATES))
    for i, p in enumerate((light, damped)):
        j[2 * i : 2 * i + 2, 2 * i : 2 * i + 2] = [[p.real, p.imag], [-p.imag, p.real]]
    j[4, 4] = real
    q1, _ = np.linalg.qr(rng.normal(size=(STATES, STATES)))
    q2, _ = np.linalg.qr(rng.normal(size=(STATES, STATES)))
    t = q1 @ np.diag(rng.uniform(0.5, 2.0, STATES)) @ q2
    return Model(
        a=t @ j @ np.linalg.inv(t),
        b0=rng.normal(size=(STATES, inputs)),
        b1=0.05 * rng.normal(size=(STATES, inputs)),
        c=rng.normal(size=(outputs, STATES)),
        d0=rng.normal(size=(outputs, inputs)),
        d1=rng.normal(size=(outputs, inputs)) if with_slope else np.zeros((outputs, inputs)),
        poles=(light, damped, complex(real)),
    )


def pole_residue(models: list[Model]) -> PoleResidue:
    """The models of one batch in pole–residue form (the function under test's input)."""
    return state_space_pole_residue(
        *(np.stack([getattr(m, k) for m in models]) for k in ("a", "b0", "b1", "c", "d0", "d1"))
    )


def quad(
    function: Callable[[float], float],
    low: float,
    high: float,
    resonances: list[float],
    period: float | None = None,
) -> float:
    """∫_low^high function(ω) dω by QUADPACK (``scipy.integrate.quad``), split at the resonances
    inside the band and, for an oscillating integrand of that period, every 4 periods (one
    adaptive quadrature over a thousand periods loses accuracy to round-off)."""
    edges = {low, high, *(x for x in resonances if low < x < high)}
    if period is not None:
        pieces = math.ceil((high - low) / (4.0 * period))
        edges.update(np.linspace(low, high, pieces + 1).tolist())
    ordered = sorted(edges)
    total = 0.0
    for a, b in itertools.pairwise(ordered):
        value, _ = integrate.quad(function, a, b, epsabs=0.0, epsrel=QUAD_RTOL, limit=2000)
        total += value
    return total


def cached(
    function: Callable[[float], NDArray[np.float64]],
) -> Callable[[float], NDArray[np.float64]]:
    """``function`` remembered per ω: the quadratures of several outputs share evaluations."""
    return functools.cache(function)


def bands_of(model: Model, wide: float = 20.0) -> list[tuple[float, float]]:
    """Bands that contain the lightly damped resonance, that lie clear of every resonance (no
    Im p inside), that span both signs of ω (crossing Im p and −Im p), and a wide one from 0 to
    ``wide`` × the largest |p|."""
    wd = model.light_damped_frequency
    resonances = [x for x in model.resonances_rad_s() if x > 0]
    gaps = [(a, b) for a, b in itertools.pairwise(resonances) if b > 1.5 * a]
    clear = (
        (1.1 * gaps[0][0], 0.9 * gaps[0][1]) if gaps else (1.2 * resonances[-1], 3 * resonances[-1])
    )
    assert not any(clear[0] < x < clear[1] for x in resonances)
    return [(0.7 * wd, 1.4 * wd), clear, (-3.0 * wd, 2.0 * wd), (0.0, wide * model.largest_pole)]


# --------------------------------------------------------------------------------------------
# Pole–residue form
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(4))
def test_pole_residue_form_equals_the_state_space_transfer_function(seed: int) -> None:
    """G(s) of state_space_pole_residue (and the slope term d₁) against C (sI − A)⁻¹ (b₀ + s b₁)
    + d₀ + s d₁ by numpy.linalg.solve, at s = jω and at complex s off the axis."""
    rng = np.random.default_rng(seed)
    models = [random_model(rng, inputs=2, outputs=3, with_slope=True) for _ in range(3)]
    g = pole_residue(models)
    s = np.stack(
        [
            np.concatenate(
                [
                    1j * np.geomspace(0.01, 1e3, 40),
                    rng.normal(size=10) * 30 + 1j * rng.normal(size=10) * 30,
                ]
            )
            for _ in models
        ]
    )
    got = g.at(s)  # (N, outputs, inputs, F)
    for n, model in enumerate(models):
        expected = np.stack([model.transfer(complex(x)) for x in s[n]], axis=-1)
        np.testing.assert_allclose(
            got[n], expected, rtol=1e-10, atol=1e-12 * np.abs(expected).max()
        )


def test_over_s_divides_by_s_and_refuses_a_pole_at_the_origin() -> None:
    """over_s(G) = G(s)/s for G(s) = C (sI − A)⁻¹ s b₁ + s d₁ (G(0) = 0), against the solve
    reference divided by s; a G with G(0) ≠ 0 raises ValueError (Newland, Appendix 1)."""
    rng = np.random.default_rng(10)
    model = random_model(rng, inputs=1, outputs=2, with_slope=True)
    # b₀ = 0, d₀ = 0: G(0) = C (−A)⁻¹ · 0 + 0 = 0, a response to ż₀ only
    vanishing = Model(model.a, 0 * model.b0, model.b1, model.c, 0 * model.d0, model.d1, model.poles)
    g = over_s(pole_residue([vanishing]))
    s = 1j * np.geomspace(0.01, 1e3, 30)
    expected = np.stack([vanishing.transfer(complex(x)) / x for x in s], axis=-1)
    np.testing.assert_allclose(g.at(s[None])[0], expected, rtol=1e-9)
    with pytest.raises(ValueError, match="pole at s = 0"):
        over_s(pole_residue([model]))


def test_weighted_appends_the_weighted_outputs() -> None:
    """weighted(G, i, [W]) appends W(s) G_i(s): against the solve reference times a weighting
    W(s) = k (s − z) / ((s − μ₁)(s − μ₂)(s − μ₃)) evaluated directly."""
    rng = np.random.default_rng(11)
    models = [random_model(rng, inputs=1, outputs=2) for _ in range(2)]
    g = pole_residue(models)[:, 0]  # outputs (2,)
    zeros, poles, gain = [-3.0], [-1.0 + 4.0j, -1.0 - 4.0j, -20.0], 50.0
    wg = weighted(g, 1, [(zeros, poles, gain)])
    s = 1j * np.geomspace(0.01, 1e3, 30)
    got = wg.at(np.stack([s, s]))
    for n, model in enumerate(models):
        h = np.stack([model.transfer(complex(x))[:, 0] for x in s], axis=-1)
        w = gain * (s - zeros[0]) / np.prod([s - p for p in poles], axis=0)
        np.testing.assert_allclose(got[n, :2], h, rtol=1e-10)
        np.testing.assert_allclose(got[n, 2], w * h[1], rtol=1e-9)


def test_band_integrals_of_weighted_outputs_against_quadrature() -> None:
    """∫ |W G|² dω and ∫ 2 Re[W G₁ conj(W G₂) e^{jωτ}] dω of outputs appended by weighted() (whose
    weighting poles are shared by every model of the batch) against scipy.integrate.quad of the
    solve reference times W evaluated directly; two weightings at once, one with a zero at s = 0
    (relative 1e-9)."""
    rng = np.random.default_rng(12)
    models = [random_model(rng) for _ in range(3)]
    taus = np.array([0.05, 1.0, 4.0])
    g = pole_residue(models)
    filters = [
        ([-3.0], [-1.0 + 4.0j, -1.0 - 4.0j, -20.0], 50.0),
        ([0.0, -44.0], [-63.0, -12.0 + 24.5j, -12.0 - 24.5j], 14.5),
    ]
    front, rear = weighted(g[:, 0], 1, filters), weighted(g[:, 1], 1, filters)

    def weighting(s: complex, zeros: list[float], poles: list[complex], gain: float) -> complex:
        return complex(gain * np.prod([s - z for z in zeros]) / np.prod([s - p for p in poles]))

    bands = [bands_of(m, wide=2.0) for m in models]
    omega = np.array([[x for band in b for x in band] for b in bands])
    power = power_antiderivative(front, omega)  # (N, 2 + 2, E)
    cross = delayed_cross_antiderivative(front, rear, taus, omega)
    for n, model in enumerate(models):
        tau = float(taus[n])

        @functools.cache
        def integrands(w: float, model: Model = model, tau: float = tau) -> tuple[float, ...]:
            h = model.transfer(1j * w)[1]  # output 1, inputs (front, rear)
            values = []
            for zeros, poles, gain in filters:
                wf, wr = (weighting(1j * w, zeros, poles, gain) * x for x in h)
                values += [abs(wf) ** 2, 2.0 * (wf * np.conj(wr) * np.exp(1j * w * tau)).real]
            return tuple(values)

        resonances = sorted({*model.resonances_rad_s(), 4.0, -4.0, 24.5, -24.5})
        for k, (low, high) in enumerate(bands[n]):
            for i in range(len(filters)):
                expected_power = quad(
                    lambda w, i=i, f=integrands: f(w)[2 * i], low, high, resonances
                )
                expected_cross = quad(
                    lambda w, i=i, f=integrands: f(w)[2 * i + 1],
                    low,
                    high,
                    resonances,
                    period=2.0 * math.pi / tau,
                )
                got_power = power[n, 2 + i, 2 * k + 1] - power[n, 2 + i, 2 * k]
                got_cross = cross[n, 2 + i, 2 * k + 1] - cross[n, 2 + i, 2 * k]
                assert got_power == pytest.approx(expected_power, rel=RTOL), (n, k, i)
                assert got_cross == pytest.approx(expected_cross, rel=RTOL), (n, k, i)


# --------------------------------------------------------------------------------------------
# ∫ |G(jω)|² dω
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("slope", [False, True], ids=["proper", "with s term"])
@pytest.mark.parametrize("seed", range(3))
def test_power_antiderivative_against_quadrature(seed: int, slope: bool) -> None:
    """F(b) − F(a) = ∫_a^b |G(jω)|² dω, against scipy.integrate.quad of |H(jω)|² with H from
    numpy.linalg.solve, for 4 models in one batch, 2 outputs × 2 inputs, over bands around a
    ζ = 0.01 resonance, clear of every resonance, across ω = 0 and wide (relative 1e-9); with and
    without a term s d₁ (a tire damper's c_t s in the tire load: |G|² grows like ω², integrable
    over a finite band)."""
    rng = np.random.default_rng(100 + seed)
    models = [random_model(rng, with_slope=slope) for _ in range(4)]
    g = pole_residue(models)
    assert np.all(g.direct != 0)  # d₀ + C b₁: the constant term |d|² ω is exercised
    bands = [bands_of(m) for m in models]
    omega = np.array([[x for band in b for x in band] for b in bands])  # (N, 2 × bands)
    f = power_antiderivative(g, omega)  # (N, outputs, inputs, E)
    for n, model in enumerate(models):
        power = cached(lambda w, model=model: np.abs(model.transfer(1j * w)) ** 2)
        for k, (low, high) in enumerate(bands[n]):
            got = f[n, ..., 2 * k + 1] - f[n, ..., 2 * k]
            for o, i in np.ndindex(2, 2):
                expected = quad(
                    lambda w, o=o, i=i, power=power: float(power(w)[o, i]),
                    low,
                    high,
                    model.resonances_rad_s(),
                )
                assert got[o, i] == pytest.approx(expected, rel=RTOL), (n, low, high, o, i)


# --------------------------------------------------------------------------------------------
# ∫ 2 Re[G₁(jω) conj G₂(jω) e^{jωτ}] dω
# --------------------------------------------------------------------------------------------


def cross_term(model: Model, tau: float, w: float) -> NDArray[np.float64]:
    """2 Re[H₁(jω) conj(H₂(jω)) e^{jωτ}] per output, H₁ and H₂ the model's first and second
    inputs (numpy.linalg.solve)."""
    h = model.transfer(1j * w)
    product = h[:, 0] * np.conj(h[:, 1])
    value: NDArray[np.float64] = 2.0 * (product * np.exp(1j * w * tau)).real
    return value


# QUADPACK reports round-off on the few pieces of 4 periods whose integral nearly cancels
# (epsabs = 0): the comparison at 1e-9 below is the check that counts.
@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("slope", [False, True], ids=["proper", "with s term"])
@pytest.mark.parametrize("seed", range(2))
def test_delayed_cross_antiderivative_against_quadrature(seed: int, slope: bool) -> None:
    """F(b) − F(a) = ∫_a^b 2 Re[G₁ conj(G₂) e^{jωτ}] dω against scipy.integrate.quad of the same
    integrand with G₁, G₂ from numpy.linalg.solve (relative 1e-9).

    G₁ and G₂ are the two inputs of one model, as the half car's front and rear wheels (same
    poles), with and without a term s d₁. The delays τ = 0.01–4 s put |u| = |(q − jω)τ| at the
    band edges both below and above 40 (scipy's exp1 and the asymptotic series of scaled_exp1),
    and the bands both contain Im q of poles with Re q < 0 (E₁'s branch cut is crossed inside the
    band) and exclude them.
    """
    rng = np.random.default_rng(200 + seed)
    taus = [0.01, 0.5, 4.0, 4.0]
    models = [random_model(rng, with_slope=slope) for _ in taus]
    g = pole_residue(models)
    g1, g2 = g[:, 0], g[:, 1]  # outputs (2,)
    bands = [bands_of(m, wide=2.0) for m in models]
    omega = np.array([[x for band in b for x in band] for b in bands])
    f = delayed_cross_antiderivative(g1, g2, np.array(taus), omega)  # (N, outputs, E)

    # what the bands exercise: both branches of scaled_exp1, and crossings of the cut
    q = np.concatenate([g1.poles, -np.conj(g2.poles)], axis=1)  # (N, K + L)
    u = (q[:, None, :] - 1j * omega[:, :, None]) * np.array(taus)[:, None, None]
    assert np.any(np.abs(u) > ASYMPTOTIC_E1_RADIUS) and np.any(np.abs(u) < ASYMPTOTIC_E1_RADIUS)
    crossings = [
        sum(1 for p in g1.poles[n] if low < p.imag < high)
        for n in range(len(taus))
        for low, high in bands[n]
    ]
    assert 0 in crossings and max(crossings) >= 2

    for n, (model, tau) in enumerate(zip(models, taus, strict=True)):
        cross = cached(lambda w, model=model, tau=tau: cross_term(model, tau, w))
        for k, (low, high) in enumerate(bands[n]):
            got = f[n, :, 2 * k + 1] - f[n, :, 2 * k]
            for o in range(2):
                expected = quad(
                    lambda w, o=o, cross=cross: float(cross(w)[o]),
                    low,
                    high,
                    model.resonances_rad_s(),
                    period=2.0 * math.pi / tau,
                )
                assert got[o] == pytest.approx(expected, rel=RTOL), (n, tau, low, high, o)


def test_delayed_cross_antiderivative_refuses_different_poles() -> None:
    """The cross term is for G₁ and G₂ on the same poles (the half car's two inputs): G₁, G₂ of
    two different models are refused with a ValueError, not integrated wrongly."""
    rng = np.random.default_rng(301)
    g1, g2 = pole_residue([random_model(rng)]), pole_residue([random_model(rng)])
    with pytest.raises(ValueError, match="same poles"):
        delayed_cross_antiderivative(g1[:, 0], g2[:, 1], np.array([1.0]), np.array([[0.0, 1.0]]))


def test_delayed_cross_antiderivative_is_continuous_at_the_branch_cut() -> None:
    """At ω = Im q the argument u = (q − jω)τ of E₁ crosses its cut (A&S 5.1.7); F must not jump
    there: F(Im q ± ε) differ by about 2ε × the integrand, as the quadrature of the integrand over
    [Im q − ε, Im q + ε] (both sides of the asymptotic radius: τ = 0.05 s and 5 s)."""
    rng = np.random.default_rng(300)
    for tau in (0.05, 5.0):
        model = random_model(rng)
        g = pole_residue([model])
        wd, eps = model.light_damped_frequency, 1e-6 * model.light_damped_frequency
        f = delayed_cross_antiderivative(
            g[:, 0], g[:, 1], np.array([tau]), np.array([[wd - eps, wd + eps]])
        )

        for o in range(2):
            expected = quad(
                lambda w, model=model, tau=tau, o=o: float(cross_term(model, tau, w)[o]),
                wd - eps,
                wd + eps,
                [],
            )
            jump = f[0, o, 1] - f[0, o, 0]
            scale = abs(cross_term(model, tau, wd)[o]) * 2 * eps
            assert abs(jump - expected) <= 1e-6 * scale + 1e-9 * abs(f[0, o, 0]), (tau, o)


# --------------------------------------------------------------------------------------------
# e^z E₁(z)
# --------------------------------------------------------------------------------------------


def _mpmath_scaled_exp1(z: complex) -> complex:
    with mpmath.workdps(30):
        x = mpmath.mpc(z.real, z.imag)
        return complex(mpmath.exp(x) * mpmath.e1(x))


def test_scaled_exp1_against_mpmath() -> None:
    """e^z E₁(z) on the principal branch against mpmath.exp(z) · mpmath.e1(z) at 30 digits,
    relative error ≤ 1e-10, at ~4000 points: |z| log-uniform over 1e-3 … 1e3 and arg z uniform;
    just above and below the negative real axis (arg z = ±(π − δ), δ = 1e-12 … 0.1, E₁'s cut);
    on the negative and positive real and imaginary axes; and around |z| = 40, where the
    implementation switches from scipy's exp1 to the asymptotic series (A&S 5.1.51)."""
    rng = np.random.default_rng(400)
    radius = 10 ** rng.uniform(-3, 3, 2500)
    anywhere = radius * np.exp(1j * rng.uniform(-np.pi, np.pi, radius.size))
    delta = 10 ** rng.uniform(-12, -1, 1000) * rng.choice([-1.0, 1.0], 1000)
    near_cut = 10 ** rng.uniform(-3, 3, delta.size) * np.exp(
        1j * np.sign(delta) * (np.pi - np.abs(delta))
    )
    switch = rng.uniform(39.0, 41.0, 300) * np.exp(1j * rng.uniform(-np.pi, np.pi, 300))
    line = np.geomspace(1e-3, 1e3, 50)
    axes = np.concatenate([-line + 0j, line + 0j, 1j * line, -1j * line])
    z = np.concatenate([anywhere, near_cut, switch, axes])
    assert np.any(np.abs(z) > ASYMPTOTIC_E1_RADIUS) and np.any(np.abs(z) < ASYMPTOTIC_E1_RADIUS)
    expected = np.array([_mpmath_scaled_exp1(complex(x)) for x in z])
    got = scaled_exp1(z)
    error = np.abs(got - expected) / np.abs(expected)
    worst = int(np.argmax(error))
    assert error[worst] <= 1e-10, (z[worst], got[worst], expected[worst])


def test_scaled_exp1_keeps_the_input_shape() -> None:
    """An (N, E, K) array in gives (N, E, K) out, the same values as point by point."""
    z = np.array([[[0.5 + 1j, -60.0 + 0.1j], [3.0 - 4.0j, 1e-3j]]])
    got = scaled_exp1(z)
    assert got.shape == z.shape
    for index in np.ndindex(z.shape):
        assert got[index] == pytest.approx(_mpmath_scaled_exp1(complex(z[index])), rel=1e-10)
