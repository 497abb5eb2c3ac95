"""Deterministic road inputs: closed-form elevations, interpolation, validation."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.roads import (
    CosineBump,
    Pothole,
    Road,
    SampledProfile,
    Sine,
    Step,
    excitation_frequency_hz,
    road_elevation_m,
    road_pieces,
)
from olley_shared.vocabulary import STEP_RISE_LENGTH_M

# Exact arithmetic on a few float operations: the closed forms below are evaluated the same way
# up to the last bits, so 1e-12 relative (plus 1e-15 m absolute near zero) is ample.
RTOL = 1e-12
ATOL_M = 1e-15


def test_cosine_bump_closed_form() -> None:
    # z = h/2 (1 − cos(2π(x − x0)/ℓ)) on [x0, x0 + ℓ] (contract / lecture "Pitch and bounce"):
    # 0 at both ends, h/2 at the quarter points, h at the middle, 0 outside.
    bump = CosineBump(height_m=0.08, length_m=2.0, start_m=3.0)
    x = np.array([0.0, 2.999, 3.0, 3.5, 4.0, 4.5, 5.0, 5.001, 40.0])
    expected = np.array([0.0, 0.0, 0.0, 0.04, 0.08, 0.04, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(road_elevation_m(bump, x), expected, rtol=RTOL, atol=ATOL_M)


def test_pothole_is_negative_bump() -> None:
    # The contract defines the pothole as the negative of the cosine bump.
    x = np.linspace(-1.0, 10.0, 1001)
    pothole = road_elevation_m(Pothole(depth_m=0.05, length_m=0.7, start_m=4.2), x)
    bump = road_elevation_m(CosineBump(height_m=0.05, length_m=0.7, start_m=4.2), x)
    np.testing.assert_allclose(pothole, -bump, rtol=0, atol=0)
    assert pothole.min() == pytest.approx(-0.05, rel=1e-3)  # grid point within 5.5 mm of centre


def test_step_closed_form() -> None:
    # z = 0 for x < x0, h (x − x0)/ℓ_r over the rise, h after it (ℓ_r: a tire's contact
    # length); with ℓ_r = 0 it is the exact jump, h for x >= x0.
    ramp = Step(height_m=-0.03, start_m=2.0, rise_length_m=0.2)
    x = np.array([-3.0, 1.999999, 2.0, 2.05, 2.1, 2.2, 2.5, 100.0])
    np.testing.assert_allclose(
        road_elevation_m(ramp, x),
        [0.0, 0.0, 0.0, -0.0075, -0.015, -0.03, -0.03, -0.03],
        rtol=RTOL,
        atol=ATOL_M,
    )
    jump = Step(height_m=-0.03, start_m=2.0, rise_length_m=0.0)
    np.testing.assert_array_equal(
        road_elevation_m(jump, x[[0, 1, 2, 6, 7]]), [0.0, 0.0, -0.03, -0.03, -0.03]
    )


def test_step_rises_over_a_tire_contact_length_by_default() -> None:
    # About 25 in² (161 cm²) of contact patch on a ~0.16 m tread, or 3.5 kN / 220 kPa = 159 cm²:
    # a contact length of about 0.1 m (the default's source, STEP_RISE_LENGTH_M).
    assert Step(0.05).rise_length_m == STEP_RISE_LENGTH_M
    np.testing.assert_allclose(25 * 0.0254**2 / 0.16, STEP_RISE_LENGTH_M, rtol=0.01)
    np.testing.assert_allclose(3500.0 / 220e3 / 0.16, STEP_RISE_LENGTH_M, rtol=0.01)


@pytest.mark.parametrize(
    "road",
    [
        CosineBump(0.05, 0.7, 3.0),
        Pothole(0.04, 2.5, -1.0),
        Step(0.03, 1.0),
        Step(-0.02, 4.0, 0.0),
        Sine(0.01, 3.3),
    ],
    ids=lambda road: type(road).__name__,
)
def test_road_pieces_are_the_road(road: Road) -> None:
    # The analytic pieces c0 + c1 (x − x_r) + cc cos κ(x − x_r) + cs sin κ(x − x_r) that the
    # simulation integrates give the closed forms of road_elevation_m (tested above) at every
    # point, and they cover the whole road in order.
    pieces = road_pieces(road)
    assert pieces is not None
    assert pieces[0].start_m == -math.inf and pieces[-1].end_m == math.inf
    assert all(a.end_m == b.start_m for a, b in itertools.pairwise(pieces))
    x = np.linspace(-10.0, 20.0, 3001)
    z = np.empty_like(x)
    for piece in pieces:
        inside = (x >= piece.start_m) & (x < piece.end_m)
        u = x[inside] - piece.origin_m
        k = piece.wavenumber_rad_per_m
        z[inside] = (
            piece.constant_m
            + piece.slope * u
            + piece.cosine_m * np.cos(k * u)
            + piece.sine_m * np.sin(k * u)
        )
    np.testing.assert_allclose(z, road_elevation_m(road, x), rtol=0, atol=1e-15)
    assert road_pieces(SampledProfile([0.0, 1.0], [0.0, 1.0])) is None


def test_sine_closed_form() -> None:
    # z = a sin(2πx/λ): 0 at x = 0, a at λ/4, 0 at λ/2, −a at 3λ/4, periodic for negative x too.
    sine = Sine(amplitude_m=0.01, wavelength_m=4.0)
    x = np.array([0.0, 1.0, 2.0, 3.0, -1.0, 9.0])
    np.testing.assert_allclose(
        road_elevation_m(sine, x), [0.0, 0.01, 0.0, -0.01, -0.01, 0.01], rtol=RTOL, atol=ATOL_M
    )


def test_sampled_profile_interpolates_linearly_and_holds_ends() -> None:
    profile = SampledProfile(distance_m=[0.0, 1.0, 3.0], elevation_m=[0.0, 0.02, -0.02])
    x = np.array([-5.0, 0.0, 0.5, 1.0, 2.0, 2.5, 3.0, 7.0])
    # Hand interpolation: 0.5 -> 0.01; 2.0 -> 0.0 (midway 0.02 .. -0.02); 2.5 -> -0.01; ends held.
    expected = [0.0, 0.0, 0.01, 0.02, 0.0, -0.01, -0.02, -0.02]
    np.testing.assert_allclose(road_elevation_m(profile, x), expected, rtol=RTOL, atol=ATOL_M)


def test_sampled_profile_is_stored_immutably() -> None:
    distance = np.array([0.0, 1.0, 2.0])
    elevation = np.array([0.0, 0.01, 0.0])
    profile = SampledProfile(distance_m=distance, elevation_m=elevation)
    elevation[1] = 5.0  # the caller's array changes; the road must not
    assert profile.elevation_m == (0.0, 0.01, 0.0)
    assert profile == SampledProfile([0.0, 1.0, 2.0], [0.0, 0.01, 0.0])


def test_elevation_keeps_shape() -> None:
    x = np.zeros((3, 4))
    assert road_elevation_m(Sine(0.01, 2.0), x).shape == (3, 4)


@pytest.mark.parametrize(
    ("factory", "message"),
    [
        (lambda: CosineBump(height_m=0.0, length_m=1.0), "height"),
        (lambda: CosineBump(height_m=0.1, length_m=-1.0), "length"),
        (lambda: CosineBump(height_m=0.1, length_m=1.0, start_m=math.inf), "start"),
        (lambda: Pothole(depth_m=-0.1, length_m=1.0), "depth"),
        (lambda: Pothole(depth_m=0.1, length_m=math.nan), "length"),
        (lambda: Step(height_m=0.0), "non-zero"),
        (lambda: Step(height_m=math.nan), "height"),
        (lambda: Step(0.05, 1.0, -0.1), "rise_length_m"),
        (lambda: Step(0.05, 1.0, math.inf), "rise_length_m"),
        (lambda: Sine(amplitude_m=0.0, wavelength_m=1.0), "amplitude"),
        (lambda: Sine(amplitude_m=0.01, wavelength_m=0.0), "wavelength"),
        (lambda: Sine(amplitude_m="0.01", wavelength_m=1.0), "number"),  # type: ignore[arg-type]
        (lambda: SampledProfile([0.0, 1.0], [0.0]), "same length"),
        (lambda: SampledProfile([0.0], [0.0]), "at least 2"),
        (lambda: SampledProfile([0.0, 1.0, 1.0], [0.0, 0.0, 0.0]), "strictly increasing"),
        (lambda: SampledProfile([0.0, 2.0, 1.0], [0.0, 0.0, 0.0]), "strictly increasing"),
        (lambda: SampledProfile([0.0, math.nan], [0.0, 0.0]), "finite"),
        (lambda: SampledProfile([[0.0, 1.0]], [[0.0, 1.0]]), "one-dimensional"),
    ],
)
def test_invalid_roads_raise(factory: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        factory()  # type: ignore[operator]


def test_invalid_distance_raises() -> None:
    with pytest.raises(ValueError, match="finite"):
        road_elevation_m(Sine(0.01, 1.0), np.array([0.0, np.nan]))


def test_excitation_frequency() -> None:
    # f = V/λ (lecture "wheelbase filtering"); for a bump of length ℓ, f = V/ℓ.
    assert excitation_frequency_hz(Sine(0.01, 5.0), 20.0) == pytest.approx(4.0, rel=RTOL)
    assert excitation_frequency_hz(CosineBump(0.05, 0.5), 10.0) == pytest.approx(20.0, rel=RTOL)
    assert excitation_frequency_hz(Pothole(0.05, 2.0), 10.0) == pytest.approx(5.0, rel=RTOL)
    assert excitation_frequency_hz(Step(0.05), 10.0) is None
    assert excitation_frequency_hz(SampledProfile([0.0, 1.0], [0.0, 1.0]), 10.0) is None
    with pytest.raises(ValueError, match="speed"):
        excitation_frequency_hz(Sine(0.01, 5.0), -1.0)


@settings(max_examples=60, deadline=None)
@given(
    height=st.floats(1e-4, 0.5),
    length=st.floats(0.05, 20.0),
    start=st.floats(-50.0, 50.0),
    x=st.lists(st.floats(-100.0, 100.0), min_size=1, max_size=20),
)
def test_bump_stays_between_zero_and_height(
    height: float, length: float, start: float, x: list[float]
) -> None:
    # 0 <= (1 − cos)/2 <= 1, so the bump is bounded by 0 and h and vanishes off [x0, x0 + ℓ].
    bump = CosineBump(height, length, start)
    z = road_elevation_m(bump, np.array(x))
    assert np.all(z >= 0.0)
    assert np.all(z <= height * (1 + 1e-15))
    off = (np.array(x) < start) | (np.array(x) > start + length)
    assert np.all(z[off] == 0.0)


def test_numpy_scalars_are_stored_as_float() -> None:
    # Values read from arrays (np.float32, np.int64) are accepted and stored as plain floats,
    # so the road compares and prints like one built from Python numbers.
    bump = CosineBump(np.float32(0.25), np.int64(2), np.float64(1.0))  # type: ignore[arg-type]
    assert bump == CosineBump(0.25, 2.0, 1.0)
    assert all(type(v) is float for v in (bump.height_m, bump.length_m, bump.start_m))
    with pytest.raises(ValueError, match="number"):
        Step(True)  # type: ignore[arg-type]
