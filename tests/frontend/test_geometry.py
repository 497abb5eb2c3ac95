"""The dashboard's car geometry and the mapping of a simulation onto scene transforms.

Expected values are closed forms of rigid-body kinematics (a rotation by θ about +y, the
lecture's small-angle displacement z − xθ) and of the drawing constants of olley_ui.geometry.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs
from olley_ui import geometry as geo

ANGLES = hs.floats(min_value=-0.3, max_value=0.3, allow_nan=False)
LENGTHS = hs.floats(min_value=0.5, max_value=3.0, allow_nan=False)
SMALL = hs.floats(min_value=-0.2, max_value=0.2, allow_nan=False)


def _rot_y(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_pitch_quaternion_is_rotation_about_y_with_nose_down_positive() -> None:
    # Rotating (x, 0, 0) by θ about +y gives (x cos θ, 0, −x sin θ): the front (x > 0)
    # goes down for θ > 0, the lecture's sign (front deflection z − l_f θ).
    q = geo.pitch_quaternion_wxyz(0.1)
    out = geo.rotate_vector(q, (1.0, 0.0, 0.0))
    np.testing.assert_allclose(out, (math.cos(0.1), 0.0, -math.sin(0.1)), atol=1e-15)


@settings(max_examples=60, deadline=None)
@given(theta=ANGLES, v=hs.tuples(SMALL, SMALL, SMALL))
def test_rotate_vector_matches_rotation_matrix(theta: float, v: tuple[float, float, float]) -> None:
    # The quaternion rotation must equal the matrix R_y(θ) v (to round-off, 1e-12).
    out = geo.rotate_vector(geo.pitch_quaternion_wxyz(theta), v)
    np.testing.assert_allclose(out, _rot_y(theta) @ np.array(v), atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(z=SMALL, theta=hs.floats(min_value=-0.02, max_value=0.02), x=LENGTHS)
def test_body_point_moves_z_minus_x_theta_to_first_order(z: float, theta: float, x: float) -> None:
    # Exact rigid rotation vs the lecture's linearisation z − xθ: they differ by
    # x(θ − sin θ) ≤ x θ³/6 ≤ 3 · 0.02³ / 6 = 4e-6 m; tolerance 5e-6 m.
    d = geo.car_drawing(1.2, 1.4)
    world = geo.body_point_world(d, z, theta, (x, 0.0, 0.0))
    moved = world[2] - d.cg_height_m
    np.testing.assert_allclose(moved, geo.point_vertical_displacement_m(x, z, theta), atol=5e-6)


def test_point_vertical_displacement_is_the_lecture_formula() -> None:
    # Front suspension deflection z − l_f θ and rear z + l_r θ (slide "Equation of system
    # dynamics"): at l_f = 1.267 m, z = 0.01 m, θ = 0.002 rad → 0.01 − 0.002534 = 0.007466 m.
    assert geo.point_vertical_displacement_m(1.267, 0.01, 0.002) == pytest.approx(0.007466)
    assert geo.point_vertical_displacement_m(-1.548, 0.01, 0.002) == pytest.approx(0.013096)


def test_car_drawing_places_axles_at_lf_and_minus_lr() -> None:
    d = geo.car_drawing(1.267, 1.548)
    assert d.front_axle_x_m == 1.267
    assert d.rear_axle_x_m == -1.548
    np.testing.assert_allclose(d.wheelbase_m, 2.815, rtol=1e-15)
    # The body spans both axles plus the overhangs.
    front = d.body_centre_x_m + 0.5 * d.body_length_m
    rear = d.body_centre_x_m - 0.5 * d.body_length_m
    np.testing.assert_allclose(front, 1.267 + geo.FRONT_OVERHANG_M, rtol=1e-12)
    np.testing.assert_allclose(rear, -1.548 - geo.REAR_OVERHANG_M, rtol=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_car_drawing_rejects_non_positive_lengths(bad: float) -> None:
    with pytest.raises(ValueError):
        geo.car_drawing(bad, 1.4)
    with pytest.raises(ValueError):
        geo.car_drawing(1.2, bad)


def test_body_corners_at_rest_are_the_box() -> None:
    d = geo.car_drawing(1.0, 1.5)
    corners = geo.body_corners(d, 0.0, 0.0)
    assert corners.shape == (8, 3)
    np.testing.assert_allclose(corners[:, 0].max() - corners[:, 0].min(), d.body_length_m)
    np.testing.assert_allclose(corners[:, 2].min(), d.cg_height_m - 0.5 * d.body_height_m)
    np.testing.assert_allclose(corners[:, 2].max(), d.cg_height_m + 0.5 * d.body_height_m)


@settings(max_examples=50, deadline=None)
@given(z=SMALL, theta=ANGLES)
def test_body_corners_are_a_rigid_motion(z: float, theta: float) -> None:
    # Pairwise distances between corners do not change under bounce and pitch (1e-9 m).
    d = geo.car_drawing(1.2, 1.4)
    a = geo.body_corners(d, 0.0, 0.0)
    b = geo.body_corners(d, z, theta)
    da = np.linalg.norm(a[:, None, :] - a[None, :, :], axis=-1)
    db = np.linalg.norm(b[:, None, :] - b[None, :, :], axis=-1)
    np.testing.assert_allclose(db, da, atol=1e-9)


def test_quaternion_from_z_to_turns_z_onto_the_direction() -> None:
    for d in [(0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.1, -0.2, 0.9), (0.0, 0.0, -1.0)]:
        q = geo.quaternion_from_z_to(d)
        np.testing.assert_allclose(np.linalg.norm(q), 1.0, atol=1e-12)
        out = geo.rotate_vector(q, (0.0, 0.0, 1.0))
        np.testing.assert_allclose(out, np.array(d) / np.linalg.norm(d), atol=1e-12)
    with pytest.raises(ValueError):
        geo.quaternion_from_z_to((0.0, 0.0, 0.0))


def test_wheel_spin_rolls_without_slip() -> None:
    # After rolling one circumference 2πR the wheel has turned exactly once (q = −1 ≡ identity
    # rotation); after πR half a turn about +y: the top point (0, 0, R) goes to (0, 0, −R).
    r = geo.WHEEL_RADIUS_M
    q = geo.wheel_spin_quaternion_wxyz(math.pi * r, r)
    np.testing.assert_allclose(geo.rotate_vector(q, (0.0, 0.0, r)), (0.0, 0.0, -r), atol=1e-12)
    # Rolling forward (+x): the top of the wheel moves forward, the bottom backwards.
    q = geo.wheel_spin_quaternion_wxyz(0.01, r)
    top = geo.rotate_vector(q, (0.0, 0.0, r))
    assert top[0] > 0.0


def _sample(**kw: float | bool) -> geo.CarSample:
    base: dict[str, float | bool] = dict(
        front_distance_m=0.0,
        bounce_m=0.0,
        pitch_rad=0.0,
        front_wheel_m=0.0,
        rear_wheel_m=0.0,
        road_front_m=0.0,
        road_rear_m=0.0,
        front_lift_off=False,
        rear_lift_off=False,
    )
    base.update(kw)
    return geo.CarSample(**base)  # type: ignore[arg-type]


def test_transforms_at_rest() -> None:
    d = geo.car_drawing(1.2, 1.4, front_static_tire_deflection_m=0.012)
    t = geo.car_transforms(d, _sample())
    assert t.body.position == (0.0, 0.0, d.cg_height_m)
    assert t.body.wxyz == (1.0, 0.0, 0.0, 0.0)
    # Wheel centre sunk by the static tire deflection: R − δ.
    np.testing.assert_allclose(
        t.front_wheel.position, (1.2, geo.WHEEL_PLANE_Y_M, d.wheel_radius_m - 0.012)
    )
    np.testing.assert_allclose(t.rear_wheel.position, (-1.4, geo.WHEEL_PLANE_Y_M, d.wheel_radius_m))
    # Static strut: vertical, from the hub to the body underside.
    expected = d.cg_height_m - 0.5 * d.body_height_m - (d.wheel_radius_m - 0.012)
    np.testing.assert_allclose(t.front_strut.length_m, expected, rtol=1e-12)
    np.testing.assert_allclose(t.front_strut.pose.wxyz, (1.0, 0.0, 0.0, 0.0), atol=1e-12)
    # Road: the distance 0 under the front wheel is drawn at the front axle.
    assert t.road_offset_x_m == 1.2


def test_transforms_follow_bounce_pitch_and_wheels() -> None:
    d = geo.car_drawing(1.2, 1.4)
    s = _sample(
        front_distance_m=7.0,
        bounce_m=0.02,
        pitch_rad=0.01,
        front_wheel_m=0.005,
        rear_wheel_m=-0.004,
        front_lift_off=True,
    )
    t = geo.car_transforms(d, s)
    np.testing.assert_allclose(t.body.position[2], d.cg_height_m + 0.02)
    np.testing.assert_allclose(t.body.wxyz, geo.pitch_quaternion_wxyz(0.01))
    np.testing.assert_allclose(t.front_wheel.position[2], d.wheel_radius_m + 0.005)
    np.testing.assert_allclose(t.rear_wheel.position[2], d.wheel_radius_m - 0.004)
    # Strut length = static length + (body mount displacement − wheel displacement); the
    # mount at x = l_f moves z − l_f θ = 0.02 − 0.012 = 0.008 m to first order (θ = 0.01,
    # second-order terms ≤ h θ²/2 + x θ³/6 ≈ 2e-5 m; tolerance 1e-4 m).
    static = geo.car_transforms(d, _sample()).front_strut.length_m
    np.testing.assert_allclose(t.front_strut.length_m, static + 0.008 - 0.005, atol=1e-4)
    rear_static = geo.car_transforms(d, _sample()).rear_strut.length_m
    np.testing.assert_allclose(
        t.rear_strut.length_m, rear_static + (0.02 + 0.014) + 0.004, atol=1e-4
    )
    assert t.road_offset_x_m == pytest.approx(1.2 - 7.0)
    assert t.front_lift_off and not t.rear_lift_off


@settings(max_examples=50, deadline=None)
@given(z=SMALL, theta=ANGLES, zw=SMALL)
def test_strut_ends_on_the_hub_and_the_body(z: float, theta: float, zw: float) -> None:
    # The strut's far end (pose · (0, 0, L)) must be the body mount above the axle (1e-9 m).
    d = geo.car_drawing(1.1, 1.6)
    t = geo.car_transforms(d, _sample(bounce_m=z, pitch_rad=theta, front_wheel_m=zw))
    strut = t.front_strut
    tip = np.add(
        strut.pose.position, geo.rotate_vector(strut.pose.wxyz, (0.0, 0.0, strut.length_m))
    )
    mount = geo.body_point_world(d, z, theta, (1.1, geo.STRUT_PLANE_Y_M, d.body_bottom_z_local_m))
    np.testing.assert_allclose(tip, mount, atol=1e-9)
    assert strut.pose.position[2] == pytest.approx(t.front_wheel.position[2])


def test_motion_scale_magnifies_vertical_motion_only() -> None:
    d = geo.car_drawing(1.2, 1.4)
    s = _sample(front_distance_m=3.0, bounce_m=0.01, pitch_rad=0.002, front_wheel_m=0.003)
    t1 = geo.car_transforms(d, s, 1.0)
    t5 = geo.car_transforms(d, s, 5.0)
    np.testing.assert_allclose(
        t5.body.position[2] - d.cg_height_m, 5 * (t1.body.position[2] - d.cg_height_m)
    )
    np.testing.assert_allclose(t5.body.wxyz, geo.pitch_quaternion_wxyz(0.01))
    assert t5.road_offset_x_m == t1.road_offset_x_m  # distances are never scaled
    assert t5.front_wheel.position[0] == t1.front_wheel.position[0]
    with pytest.raises(ValueError):
        geo.car_transforms(d, s, 0.0)


def _track(n: int = 5) -> geo.SimulationTrack:
    t = np.linspace(0.0, 0.4, n)
    return geo.SimulationTrack(
        time_s=t,
        front_distance_m=10.0 * t,
        bounce_m=0.1 * t,
        pitch_rad=0.01 * t,
        front_wheel_m=0.2 * t,
        rear_wheel_m=-0.2 * t,
        road_front_m=np.sin(t),
        road_rear_m=np.cos(t),
        front_lift_off=np.array([False, False, True, False, False][:n]),
        rear_lift_off=np.zeros(n, dtype=bool),
    )


def test_sample_track_interpolates_linearly_and_holds_flags() -> None:
    track = _track()
    s = geo.sample_track(track, 0.15)  # between samples 1 (0.1 s) and 2 (0.2 s)
    np.testing.assert_allclose(s.front_distance_m, 1.5, rtol=1e-12)
    np.testing.assert_allclose(s.bounce_m, 0.015, rtol=1e-12)
    assert s.front_lift_off is False  # flag of sample 1 (last sample at or before t)
    assert geo.sample_track(track, 0.2).front_lift_off is True
    # Clamped outside the simulated span.
    np.testing.assert_allclose(geo.sample_track(track, 9.0).front_distance_m, 4.0)
    np.testing.assert_allclose(geo.sample_track(track, -1.0).front_distance_m, 0.0)


def test_lift_off_between_catches_short_lift_offs() -> None:
    track = _track()  # front lift-off only at sample 2 (t = 0.2 s)
    assert geo.lift_off_between(track, 0.12, 0.28) == (True, False)
    assert geo.lift_off_between(track, 0.21, 0.29) == (True, False)  # sample 2 holds to 0.3 s
    assert geo.lift_off_between(track, 0.31, 0.4) == (False, False)
    assert geo.lift_off_between(track, 0.0, 0.1) == (False, False)


def test_simulation_track_validates_lengths_and_time() -> None:
    t = np.linspace(0, 1, 3)
    z = np.zeros(3)
    with pytest.raises(ValueError):
        geo.SimulationTrack(t, z, z, z, z, z, z, np.zeros(2), z.astype(bool), z.astype(bool))
    with pytest.raises(ValueError):
        geo.SimulationTrack(t[::-1].copy(), z, z, z, z, z, z, z, z.astype(bool), z.astype(bool))


def test_road_profile_merges_front_and_rear_samples() -> None:
    # Front wheel sees s = 0..4 m, the rear wheel the same road L = 2 m behind: the merged
    # profile starts at −2 m with the rear samples.
    t = np.linspace(0.0, 0.4, 5)
    d = 10.0 * t
    track = geo.SimulationTrack(
        t,
        d,
        t,
        t,
        t,
        t,
        road_front_m=d * 0.01,
        road_rear_m=(d - 2.0) * 0.01,
        front_lift_off=np.zeros(5, bool),
        rear_lift_off=np.zeros(5, bool),
    )
    dist, elev = geo.road_profile(track, 2.0)
    np.testing.assert_allclose(dist, [-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0])
    np.testing.assert_allclose(elev, 0.01 * dist)


def test_road_ribbon_mesh() -> None:
    d = np.array([0.0, 1.0, 2.0])
    z = np.array([0.0, 0.1, 0.0])
    v, f = geo.road_ribbon(d, z, width_m=2.0, centre_y_m=0.0, motion_scale=2.0)
    assert v.shape == (6, 3) and f.shape == (4, 3)
    np.testing.assert_allclose(v[2], (1.0, -1.0, 0.2))  # elevation scaled like the car
    np.testing.assert_allclose(v[3], (1.0, 1.0, 0.2))
    # Normals of every triangle point up (+z).
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    normals = np.cross(b - a, c - a)
    assert np.all(normals[:, 2] > 0.0)
    assert f.max() == 5


def test_resample_profile_extends_flat() -> None:
    grid, z = geo.resample_profile(np.array([0.0, 1.0]), np.array([0.0, 0.2]), 0.5, 1.0)
    np.testing.assert_allclose(grid, [-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0])
    np.testing.assert_allclose(z, [0.0, 0.0, 0.0, 0.1, 0.2, 0.2, 0.2])


def _face_normals(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    a, b, c = v[f[:, 0]].astype(float), v[f[:, 1]].astype(float), v[f[:, 2]].astype(float)
    return np.cross(b - a, c - a)


def test_coil_turn_tube_wraps_one_helix_of_the_pitch() -> None:
    # Reference: the helix (R cos 2πu, R sin 2πu, p·u), u ∈ [0, 1], in closed form.
    radius, wire, pitch, points, sides = 0.1, 0.01, 0.07, 20, 6
    v, f = geo.coil_turn_tube(pitch, radius, wire, points, sides)
    assert v.shape == ((points + 1) * sides, 3) and f.shape == (2 * points * sides, 3)
    assert f.min() == 0 and f.max() == len(v) - 1
    u = np.repeat(np.linspace(0.0, 1.0, points + 1), sides)
    centre = np.stack(
        [radius * np.cos(2 * np.pi * u), radius * np.sin(2 * np.pi * u), pitch * u], axis=1
    )
    np.testing.assert_allclose(np.linalg.norm(v - centre, axis=1), wire, rtol=1e-5)
    # Each ring lies across the wire: perpendicular to the helix's tangent.
    tangent = np.stack(
        [
            -np.sin(2 * np.pi * u),
            np.cos(2 * np.pi * u),
            np.full_like(u, pitch / (2 * np.pi * radius)),
        ],
        axis=1,
    )
    np.testing.assert_allclose(np.sum((v - centre) * tangent, axis=1), 0.0, atol=1e-7)
    # The tube starts at (R, 0, 0) and ends one pitch higher.
    np.testing.assert_allclose(v[:sides].mean(axis=0), (radius, 0.0, 0.0), atol=1e-6)
    np.testing.assert_allclose(v[-sides:].mean(axis=0), (radius, 0.0, pitch), atol=1e-6)


def test_coil_turn_tube_faces_point_out_of_the_wire() -> None:
    pitch, sides = 0.07, 6
    v, f = geo.coil_turn_tube(pitch, sides=sides)
    ring = f[:, 0] // sides  # the ring j of each face's first vertex; the face spans j..j+1
    centres = np.stack(
        [v[j * sides : (j + 1) * sides].mean(axis=0) for j in range(len(v) // sides)]
    )
    axis_point = 0.5 * (centres[ring] + centres[ring + 1])
    outward = v[f].mean(axis=1) - axis_point
    assert np.all(np.sum(_face_normals(v, f) * outward, axis=1) > 0.0)


def test_coil_turn_tube_refuses_bad_sizes() -> None:
    for args in ((0.0,), (0.07, 0.0), (0.07, 0.05, 0.06), (0.07, 0.08, 0.01, 2)):
        with pytest.raises(ValueError):
            geo.coil_turn_tube(*args)


def test_road_marks_on_a_flat_road() -> None:
    d = np.round(np.arange(0.0, 20.0 + 1e-9, 0.05), 10)
    z = np.zeros_like(d)
    v, f = geo.road_marks(d, z)
    n = len(d)
    dash_intervals = int(np.sum(np.floor(d[:-1] / geo.DASH_LENGTH_M) % 2 == 0))
    posts = [0.0, 5.0, 10.0, 15.0]  # every 5 m from the start, short of the end
    assert len(f) == 2 * (n - 1) + 2 * dash_intervals + 2 * len(posts)
    assert f.min() >= 0 and f.max() < len(v)
    used = np.unique(f)
    line_v = v[used[used < 4 * n]]
    np.testing.assert_allclose(line_v[:, 2], geo.LANE_LINE_LIFT_M, atol=1e-7)
    edge = np.abs(line_v[:, 1] - geo.EDGE_LINE_Y_M) <= 0.5 * geo.LANE_LINE_WIDTH_M + 1e-6
    centre = np.abs(line_v[:, 1] - geo.CENTRE_LINE_Y_M) <= 0.5 * geo.LANE_LINE_WIDTH_M + 1e-6
    assert np.all(edge | centre)
    # The lines face up; the centre line has a gap in (1.5, 3) m.
    line_faces = f[: 2 * (n - 1) + 2 * dash_intervals]
    assert np.all(_face_normals(v, line_faces)[:, 2] > 0.0)
    centre_faces = line_faces[2 * (n - 1) :]
    x = v[centre_faces].mean(axis=1)[:, 0]
    assert not np.any((x > 1.5 + 0.05) & (x < 3.0 - 0.05))
    assert np.any((x > 0.0) & (x < 1.5)) and np.any((x > 3.0) & (x < 4.5))
    post_v = v[4 * n :]
    np.testing.assert_allclose(post_v[:, 1], geo.POST_Y_M)
    np.testing.assert_allclose(
        np.unique(np.round(post_v[:, 0], 6)),
        sorted({round(p + s * 0.5 * geo.POST_WIDTH_M, 6) for p in posts for s in (-1, 1)}),
    )
    np.testing.assert_allclose(np.unique(np.round(post_v[:, 2], 6)), [0.0, geo.POST_HEIGHT_M])


def test_road_marks_follow_the_drawn_profile() -> None:
    # A 10 cm ramp drawn ×3: the lines ride 5 mm over 3·z, a post stands on 3·z(5 m).
    d = np.linspace(0.0, 10.0, 201)
    z = 0.01 * d
    v, _ = geo.road_marks(d, z, motion_scale=3.0)
    n = len(d)
    np.testing.assert_allclose(v[: 2 * n : 2, 2], 3.0 * z + geo.LANE_LINE_LIFT_M, rtol=1e-6)
    post_v = v[4 * n :]
    assert len(post_v) == 8  # posts at 0 and 5 m
    np.testing.assert_allclose(post_v[4:, 2].min(), 3.0 * 0.05, rtol=1e-6)
    np.testing.assert_allclose(post_v[4:, 2].max(), 3.0 * 0.05 + geo.POST_HEIGHT_M, rtol=1e-6)


def test_coil_turns_share_the_strut() -> None:
    # L = 0.5 m, 6 turns, 2 cm end gaps: turns every (0.5 − 0.04)/6 m from 0.02 m; the last
    # turn of that pitch ends exactly at L − 0.02 m.
    z = geo.coil_turn_bases_m(0.5, turns=6, end_m=0.02)
    np.testing.assert_allclose(z, 0.02 + 0.46 * np.arange(6) / 6)
    np.testing.assert_allclose(z[-1] + 0.46 / 6, 0.48)


def test_excitation_index() -> None:
    f = np.geomspace(0.1, 30.0, 300)
    i = geo.excitation_index(f, 2.0)
    assert i is not None and abs(math.log(f[i] / 2.0)) <= 0.5 * math.log(f[1] / f[0]) + 1e-12
    assert geo.excitation_index(f, None) is None
    assert geo.excitation_index(f, 100.0) is None
