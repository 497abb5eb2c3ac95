"""Road PSD models, ISO 8608 classes, profile synthesis and PSD estimation."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.road_psd import (
    RoadPsd,
    estimate_profile_psd,
    iso8608_class_of,
    iso8608_classes,
    iso8608_psd,
    power_law_psd,
    spatial_psd_m3,
    synthesize_profile,
    temporal_psd,
)
from olley_shared.vocabulary import MAX_PROFILE_SAMPLES


def test_iso8608_class_values() -> None:
    # ISO 8608:1995 Table 1: Gd(n0 = 0.1 cycle/m) = 16, 64, 256, 1024, 4096, 16384, 65536,
    # 262144 × 1e-6 m³ for A..H, bounds half and twice (A: 8..32, B: 32..128 …).
    expected = [16, 64, 256, 1024, 4096, 16384, 65536, 262144]
    classes = iso8608_classes()
    assert [c.road_class for c in classes] == list("ABCDEFGH")
    np.testing.assert_allclose([c.gd_n0_m3 for c in classes], np.array(expected) * 1e-6, rtol=1e-12)
    np.testing.assert_allclose([c.lower_m3 for c in classes], np.array(expected) * 0.5e-6)
    np.testing.assert_allclose([c.upper_m3 for c in classes], np.array(expected) * 2e-6)
    # consecutive classes share a bound
    for a, b in itertools.pairwise(classes):
        assert a.upper_m3 == pytest.approx(b.lower_m3)


def test_iso8608_psd_slope_two() -> None:
    # Gd(n) = Gd(n0) (n/n0)^-2: at n = 1 cycle/m the class C value falls 100-fold.
    model = iso8608_psd("c")
    np.testing.assert_allclose(spatial_psd_m3(model, [0.1, 1.0]), [256e-6, 2.56e-6], rtol=1e-12)


def test_classification_by_bounds() -> None:
    assert iso8608_class_of(16e-6) == "A"
    assert iso8608_class_of(1e-9) == "A"  # below A's lower bound
    assert iso8608_class_of(31.9e-6) == "A"
    assert iso8608_class_of(32.1e-6) == "B"
    assert iso8608_class_of(300e-6) == "C"
    assert iso8608_class_of(10.0) == "H"
    with pytest.raises(ValueError):
        iso8608_psd("Z")


def test_two_slopes_and_cutoff() -> None:
    # Lecture: S = G (n/n0)^-p1 below n0 and G (n/n0)^-p2 above; constant below n_co.
    model = RoadPsd(g_m3=1e-4, n0_cycles_per_m=0.2, p1=3.0, p2=1.5, cutoff_cycles_per_m=0.02)
    s = spatial_psd_m3(model, [0.01, 0.02, 0.1, 0.2, 0.8])
    np.testing.assert_allclose(
        s, [1e-4 * 10**3, 1e-4 * 10**3, 1e-4 * 2**3, 1e-4, 1e-4 * 4**-1.5], rtol=1e-12
    )


def test_power_law_closed_form() -> None:
    # S(n) = G n^-p and S(f) = G V^(p-1) / f^p (lecture "Road profile").
    model = power_law_psd(g_m3=2e-6, exponent=2.5)
    f = np.array([0.5, 2.0, 10.0])
    v = 25.0
    np.testing.assert_allclose(
        temporal_psd(model, v, f).psd_m2_s, 2e-6 * v**1.5 / f**2.5, rtol=1e-12
    )


@settings(max_examples=60, deadline=None)
@given(
    speed=st.floats(1.0, 60.0),
    p1=st.floats(1.0, 3.5),
    p2=st.floats(1.0, 3.5),
    lo=st.floats(0.01, 0.1),
)
def test_energy_conserved_under_speed_conversion(
    speed: float, p1: float, p2: float, lo: float
) -> None:
    # ∫ S(f) df over [n1 V, n2 V] equals ∫ S(n) dn over [n1, n2] (f = nV, df = V dn).
    model = RoadPsd(g_m3=1e-4, p1=p1, p2=p2)
    n = np.geomspace(lo, 5.0, 3000)
    spatial = np.trapezoid(spatial_psd_m3(model, n), n)
    f = n * speed
    temporal = np.trapezoid(temporal_psd(model, speed, f).psd_m2_s, f)
    np.testing.assert_allclose(temporal, spatial, rtol=1e-10)  # same nodes: exact up to rounding


def test_same_seed_same_profile() -> None:
    model = iso8608_psd("B")
    for method in ("ifft", "harmonics"):
        a = synthesize_profile(model, 200.0, 0.1, seed=7, method=method, harmonics=300)
        b = synthesize_profile(model, 200.0, 0.1, seed=7, method=method, harmonics=300)
        c = synthesize_profile(model, 200.0, 0.1, seed=8, method=method, harmonics=300)
        np.testing.assert_array_equal(a.elevation_m, b.elevation_m)
        assert not np.allclose(a.elevation_m, c.elevation_m)
        np.testing.assert_allclose(a.distance_m[[0, -1]], [0.0, 200.0])


def _octave_errors(method: str, seed: int) -> list[float]:
    model = iso8608_psd("C")
    profile = synthesize_profile(model, 2000.0, 0.1, seed=seed, method=method)
    segment = 8192
    estimate = estimate_profile_psd(
        profile.distance_m, profile.elevation_m, segment_samples=segment
    )
    n, s = estimate.spatial_frequency_cycles_per_m, estimate.psd_m3
    # Valid band: from 100 Welch bins per octave (100 / segment length ≈ 0.12 cycle/m; relative
    # scatter ≈ 1/√(bins × segments) ≈ 5 %, so 15 % is about 3 σ) to 0.8 × Nyquist (4 cycle/m).
    edges = 0.125 * 2.0 ** np.arange(6)  # 0.125 … 4 cycle/m, five octaves
    errors = []
    for lo, hi in itertools.pairwise(edges):
        inside = (n >= lo) & (n < hi)
        measured = np.trapezoid(s[inside], n[inside])
        expected = np.trapezoid(spatial_psd_m3(model, n[inside]), n[inside])
        errors.append(measured / expected - 1.0)
    return errors


@pytest.mark.parametrize("method", ["ifft", "harmonics"])
@pytest.mark.parametrize("seed", [0, 1])
def test_welch_psd_matches_model_per_octave(method: str, seed: int) -> None:
    # The Welch PSD of a long synthesised profile within 15 % in every octave.
    errors = _octave_errors(method, seed)
    np.testing.assert_array_less(np.abs(errors), 0.15)


def test_estimate_recovers_class_and_slope() -> None:
    # A class-D profile must fit back to G within the class (factor 2) and p ≈ 2.
    model = iso8608_psd("D")
    profile = synthesize_profile(model, 4000.0, 0.1, seed=3)
    estimate = estimate_profile_psd(profile.distance_m, profile.elevation_m)
    assert estimate.road_class == "D"
    np.testing.assert_allclose(estimate.g_m3, 1024e-6, rtol=0.15)  # Welch scatter, ~5 % here
    np.testing.assert_allclose(estimate.exponent, 2.0, atol=0.1)


def test_non_uniform_profile_is_resampled() -> None:
    model = iso8608_psd("C")
    profile = synthesize_profile(model, 1000.0, 0.05, seed=4)
    keep = np.ones(profile.distance_m.size, dtype=bool)
    keep[1::7] = False  # drop samples: non-uniform spacing
    estimate = estimate_profile_psd(profile.distance_m[keep], profile.elevation_m[keep])
    assert estimate.road_class == "C"


def test_variance_of_profile_equals_psd_integral() -> None:
    # Closed form: σ² = ∫ S dn over the synthesised band = G n0² (1/n_min − 1/n_max) for w = 2.
    model = iso8608_psd("C")
    profile = synthesize_profile(model, 4000.0, 0.05, seed=5, n_min_cycles_per_m=0.05)
    n0 = 0.1
    expected = 256e-6 * n0**2 * (1 / 0.05 - 1 / 10.0)
    # ifft: deterministic amplitudes on the FFT grid, so only the grid's Riemann sum differs.
    np.testing.assert_allclose(np.var(profile.elevation_m), expected, rtol=0.02)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"length_m": -1.0, "step_m": 0.1},
        {"length_m": 100.0, "step_m": -0.1},
        {"length_m": 100.0, "step_m": 0.0},
        {"length_m": MAX_PROFILE_SAMPLES * 1.0, "step_m": 1.0},
        {"length_m": 100.0, "step_m": 0.1, "method": "wavelet"},
    ],
)
def test_bad_synthesis_input(kwargs: dict[str, object]) -> None:
    with pytest.raises(ValueError):
        synthesize_profile(iso8608_psd("A"), seed=0, **kwargs)  # type: ignore[arg-type]


def test_bad_estimation_input() -> None:
    with pytest.raises(ValueError):
        estimate_profile_psd([0.0, 1.0], [0.0, 1.0])
    x = np.arange(100.0)
    with pytest.raises(ValueError):
        estimate_profile_psd(x, np.full(100, np.nan))
    with pytest.raises(ValueError):
        estimate_profile_psd(x[::-1], np.zeros(100))
