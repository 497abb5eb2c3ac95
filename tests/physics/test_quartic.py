"""quartic_roots (Ferrari, Newton polishing, a companion-matrix fallback) against known roots."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.quarter_car import quartic_roots


def _matches(got: np.ndarray, expected: np.ndarray, rtol: float) -> bool:
    """Whether two sets of four roots agree (greedy nearest matching), relative to the largest."""
    left = list(got)
    scale = float(np.max(np.abs(expected)))
    for z in expected:
        j = int(np.argmin([abs(z - w) for w in left]))
        if abs(z - left[j]) > rtol * scale:
            return False
        left.pop(j)
    return True


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-50.0, -0.01), st.floats(0.0, 80.0)), min_size=2, max_size=2),
    st.floats(0.1, 1e4),
)
def test_roots_of_stable_quartics(pairs: list[tuple[float, float]], lead: float) -> None:
    """Two root pairs σ ± jω (real pairs when ω = 0), as a quarter car's, multiplied out: the
    roots found equal the known roots. A root of multiplicity m moves by ~ε^(1/m) under the
    rounding of the coefficients, so the tolerance grows as roots come close: 1e-9/δ³ of the
    largest root, δ the smallest distance between two roots over the largest, at most 1e-3
    (at least what numpy.roots, the eigenvalues of the companion matrix, achieves)."""
    roots = []
    for sigma, omega in pairs:
        roots += [complex(sigma, omega), complex(sigma, -omega)]
    known = np.array(roots)
    coefficients = lead * np.real(np.poly(known))
    got = quartic_roots(coefficients[None, :])[0]
    scale = float(np.max(np.abs(known)))
    gaps = [abs(a - b) / scale for i, a in enumerate(known) for b in known[i + 1 :]]
    rtol = min(1e-3, 1e-9 / max(min(gaps), 1e-12) ** 3)
    assert _matches(got, known, max(rtol, 1e-9)), (got, known)
    assert _matches(np.roots(coefficients), known, max(rtol, 1e-9)) or _matches(
        got, np.roots(coefficients), max(rtol, 1e-9)
    )


@pytest.mark.parametrize(
    ("roots", "rtol"),
    [
        ([-1.0, -1.0, -1.0, -1.0], 1e-3),  # quadruple: ε^(1/4); Cardano's root is 0 (fallback)
        ([-2.0 + 3j, -2.0 - 3j, -2.0 + 3j, -2.0 - 3j], 1e-6),  # two double pairs: ε^(1/2)
        ([-1e-3, -1e3, -1.0 + 1j, -1.0 - 1j], 1e-12),  # spread over six decades
    ],
)
def test_degenerate_quartics(roots: list[complex], rtol: float) -> None:
    """Repeated and widely spread roots, within the accuracy the rounding allows."""
    known = np.array(roots)
    got = quartic_roots(np.real(np.poly(known))[None, :])[0]
    assert _matches(got, known, rtol), got
