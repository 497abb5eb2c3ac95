"""Pure geometry of the drawn half car: no viser, no HTTP, only numpy.

The dashboard draws the half car of the lecture (Wong Fig 7.7, slide "Vehicle model for pitch and
bounce motions") seen from the side. This module turns numbers that the API computed (bounce,
pitch, wheel displacements, road elevation under each wheel, lift-off flags) into poses of scene
nodes, so that the mapping can be unit-tested without a browser.

Scene frame (viser's default, z up): x along the road, positive towards the front of the car;
y lateral, the camera looks from negative y, so the front of the car is on the right of the
screen; z up. The car's centre of gravity (CG) stays at x = 0 and the road moves under it, which
is the same picture as a camera that follows the car.

Sign convention (lecture slide "Equation of system dynamics", contract): bounce z of the CG is up
positive, pitch θ is positive nose down, so a point of the body at x moves z − x·θ (to first order
in θ). The front suspension deflection is z − l_f θ, the rear one z + l_r θ. The drawn body is
rotated exactly, by θ about +y: a point (x, 0, 0) of the body goes to (x cos θ, 0, −x sin θ).

Everything drawn that is not a number of the API (wheel radius, body size, spring coil) is a
drawing constant of this module.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
Wxyz = tuple[float, float, float, float]
Xyz = tuple[float, float, float]

WHEEL_RADIUS_M = 0.31
"""Drawn (undeformed) tire radius [m]; a typical passenger-car tire, 205/55 R16 ≈ 0.316 m."""
TIRE_WIDTH_M = 0.22
"""Drawn tire width [m]."""
WHEEL_PLANE_Y_M = -0.92
"""Lateral position of the drawn wheels [m]: the near side, towards the camera."""
STRUT_PLANE_Y_M = -0.62
"""Lateral position of the drawn struts [m]: inboard of the wheels, under the body."""
BODY_WIDTH_M = 1.62
"""Drawn body width [m]."""
BODY_HEIGHT_M = 0.5
"""Drawn body (box) height [m]."""
STRUT_GAP_M = 0.34
"""Static vertical gap between the tire top and the body underside [m] (where the struts show)."""
FRONT_OVERHANG_M = 0.85
"""Body length ahead of the front axle [m]."""
REAR_OVERHANG_M = 0.95
"""Body length behind the rear axle [m]."""
ROAD_WIDTH_M = 3.2
"""Drawn road width [m]."""
ROAD_CENTRE_Y_M = -0.1
"""Lateral position of the road's centre line [m]."""


@dataclass(frozen=True)
class CarDrawing:
    """Dimensions of the drawn half car, at static equilibrium, in the scene frame.

    Attributes
    ----------
    front_axle_x_m, rear_axle_x_m : float
        Axle positions [m]: +l_f and −l_r (the CG is at x = 0).
    wheel_radius_m : float
        Undeformed tire radius R [m].
    front_static_tire_deflection_m, rear_static_tire_deflection_m : float
        Static tire compressions δ = F_static / k_t [m]: the tire is drawn sunk by δ into the road
        at rest, so that it just touches the road when the dynamic load cancels the static one
        (lift-off).
    cg_height_m : float
        Static height of the CG above the road datum [m].
    body_length_m, body_height_m, body_width_m : float
        Box dimensions [m].
    body_centre_x_m : float
        x of the box centre in the body frame [m] (the box is not centred on the CG when the
        overhangs differ or l_f ≠ l_r).
    """

    front_axle_x_m: float
    rear_axle_x_m: float
    wheel_radius_m: float
    front_static_tire_deflection_m: float
    rear_static_tire_deflection_m: float
    cg_height_m: float
    body_length_m: float
    body_height_m: float
    body_width_m: float
    body_centre_x_m: float

    @property
    def wheelbase_m(self) -> float:
        """Wheelbase L = l_f + l_r [m]."""
        return self.front_axle_x_m - self.rear_axle_x_m

    @property
    def body_bottom_z_local_m(self) -> float:
        """z of the body underside in the body frame (relative to the CG) [m]."""
        return -0.5 * self.body_height_m


def car_drawing(
    front_axle_to_cg_m: float,
    rear_axle_to_cg_m: float,
    *,
    front_static_tire_deflection_m: float = 0.0,
    rear_static_tire_deflection_m: float = 0.0,
    wheel_radius_m: float = WHEEL_RADIUS_M,
) -> CarDrawing:
    """The drawn car for the axle positions l_f, l_r.

    Parameters
    ----------
    front_axle_to_cg_m, rear_axle_to_cg_m : float
        l_f and l_r [m], > 0.
    front_static_tire_deflection_m, rear_static_tire_deflection_m : float
        Static tire compressions [m], ≥ 0 (static load / tire rate).
    wheel_radius_m : float
        Tire radius [m].

    Returns
    -------
    CarDrawing
        The body is a box from l_f + front overhang to −(l_r + rear overhang); its CG (the box
        centre in height) sits STRUT_GAP_M + half the box height above the tire tops.

    Raises
    ------
    ValueError
        If l_f, l_r or the radius is not > 0, or a deflection is negative.
    """
    for name, value in (
        ("front_axle_to_cg_m", front_axle_to_cg_m),
        ("rear_axle_to_cg_m", rear_axle_to_cg_m),
        ("wheel_radius_m", wheel_radius_m),
    ):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    for name, value in (
        ("front_static_tire_deflection_m", front_static_tire_deflection_m),
        ("rear_static_tire_deflection_m", rear_static_tire_deflection_m),
    ):
        if not (math.isfinite(value) and value >= 0.0):
            raise ValueError(f"{name} must be finite and ≥ 0, got {value!r}")
    front_end = front_axle_to_cg_m + FRONT_OVERHANG_M
    rear_end = -(rear_axle_to_cg_m + REAR_OVERHANG_M)
    return CarDrawing(
        front_axle_x_m=front_axle_to_cg_m,
        rear_axle_x_m=-rear_axle_to_cg_m,
        wheel_radius_m=wheel_radius_m,
        front_static_tire_deflection_m=front_static_tire_deflection_m,
        rear_static_tire_deflection_m=rear_static_tire_deflection_m,
        cg_height_m=2.0 * wheel_radius_m + STRUT_GAP_M + 0.5 * BODY_HEIGHT_M,
        body_length_m=front_end - rear_end,
        body_height_m=BODY_HEIGHT_M,
        body_width_m=BODY_WIDTH_M,
        body_centre_x_m=0.5 * (front_end + rear_end),
    )


def point_vertical_displacement_m(x_m: float, bounce_m: float, pitch_rad: float) -> float:
    """Vertical displacement of the body point at x, to first order: z − x·θ [m].

    Parameters
    ----------
    x_m : float
        Longitudinal position of the point from the CG, positive towards the front [m].
    bounce_m : float
        Bounce z of the CG, up positive [m].
    pitch_rad : float
        Pitch θ, nose down positive [rad].

    Returns
    -------
    float
        z − x θ [m].

    References
    ----------
    Lecture slide "Equation of system dynamics" (Wong Fig 7.7): front deflection z − l_f θ,
    rear z + l_r θ.
    """
    return bounce_m - x_m * pitch_rad


def pitch_quaternion_wxyz(pitch_rad: float) -> Wxyz:
    """Unit quaternion (w, x, y, z) of the rotation by θ about +y.

    With z up and x forward, the rotation by +θ about +y takes (x, 0, 0) to (x cos θ, 0,
    −x sin θ): the nose goes down for θ > 0, as in the lecture's convention.
    """
    half = 0.5 * pitch_rad
    return (math.cos(half), 0.0, math.sin(half), 0.0)


def quaternion_multiply(a: Wxyz, b: Wxyz) -> Wxyz:
    """Hamilton product a ⊗ b of two quaternions (w, x, y, z): rotation b first, then a."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def rotate_vector(q: Wxyz, v: Xyz) -> Xyz:
    """Rotate the vector v by the unit quaternion q (w, x, y, z)."""
    w, x, y, z = q
    vx, vy, vz = v
    # v' = v + 2 w (u × v) + 2 u × (u × v), u = (x, y, z)
    cx = y * vz - z * vy
    cy = z * vx - x * vz
    cz = x * vy - y * vx
    ccx = y * cz - z * cy
    ccy = z * cx - x * cz
    ccz = x * cy - y * cx
    return (vx + 2.0 * (w * cx + ccx), vy + 2.0 * (w * cy + ccy), vz + 2.0 * (w * cz + ccz))


def quaternion_from_z_to(direction: Xyz) -> Wxyz:
    """Shortest-arc unit quaternion that turns +z onto ``direction`` (need not be unit).

    Raises
    ------
    ValueError
        If ``direction`` has zero length.
    """
    dx, dy, dz = direction
    norm = math.sqrt(dx * dx + dy * dy + dz * dz)
    if norm == 0.0 or not math.isfinite(norm):
        raise ValueError("direction must be a finite non-zero vector")
    dx, dy, dz = dx / norm, dy / norm, dz / norm
    # q = (1 + z·d, z × d) normalised; z × d = (−dy, dx, 0).
    w = 1.0 + dz
    if w < 1e-12:  # d = −z: half turn about x
        return (0.0, 1.0, 0.0, 0.0)
    qx, qy, qz = -dy, dx, 0.0
    n = math.sqrt(w * w + qx * qx + qy * qy + qz * qz)
    return (w / n, qx / n, qy / n, qz / n)


WHEEL_AXIS_WXYZ: Wxyz = (math.cos(math.pi / 4.0), math.sin(math.pi / 4.0), 0.0, 0.0)
"""Rotation by 90° about +x: takes a cylinder's +z axis to −y, the wheel's spin axis."""


def wheel_spin_quaternion_wxyz(distance_m: float, wheel_radius_m: float) -> Wxyz:
    """Orientation of a wheel frame that has rolled ``distance_m`` forward without slip.

    Rolling towards +x, the contact point is at rest when the spin is +v/R about +y, so the wheel
    has turned by s/R about +y after a distance s.
    """
    return pitch_quaternion_wxyz(distance_m / wheel_radius_m)


def body_point_world(drawing: CarDrawing, bounce_m: float, pitch_rad: float, p: Xyz) -> Xyz:
    """World position of the body-frame point p = (x, y, z) (relative to the CG) [m]."""
    rx, ry, rz = rotate_vector(pitch_quaternion_wxyz(pitch_rad), p)
    return (rx, ry, rz + drawing.cg_height_m + bounce_m)


def body_corners(drawing: CarDrawing, bounce_m: float, pitch_rad: float) -> FloatArray:
    """World coordinates of the 8 corners of the drawn body box, shape (8, 3) [m].

    Corner order: x (rear, front) slowest, then y (−, +), then z (bottom, top).
    """
    xs = (
        drawing.body_centre_x_m - 0.5 * drawing.body_length_m,
        drawing.body_centre_x_m + 0.5 * drawing.body_length_m,
    )
    ys = (-0.5 * drawing.body_width_m, 0.5 * drawing.body_width_m)
    zs = (-0.5 * drawing.body_height_m, 0.5 * drawing.body_height_m)
    out = [
        body_point_world(drawing, bounce_m, pitch_rad, (x, y, z))
        for x in xs
        for y in ys
        for z in zs
    ]
    return np.asarray(out, dtype=np.float64)


@dataclass(frozen=True)
class Pose:
    """Position [m] and orientation (unit quaternion w, x, y, z) of a scene node."""

    position: Xyz
    wxyz: Wxyz


@dataclass(frozen=True)
class StrutPose:
    """A strut (spring with the damper inside it) from the wheel hub to the body.

    ``pose`` is placed at the lower mount (wheel hub) with its +z axis pointing at the upper
    mount; ``length_m`` is the mount-to-mount distance.
    """

    pose: Pose
    length_m: float


@dataclass(frozen=True)
class CarSample:
    """The car's state at one instant, as the API's simulation gives it (SI, lecture signs).

    Attributes
    ----------
    front_distance_m : float
        Distance travelled by the front wheel along the road [m].
    bounce_m, pitch_rad : float
        Body bounce (up +) [m] and pitch (nose down +) [rad] from static equilibrium.
    front_wheel_m, rear_wheel_m : float
        Wheel-centre displacements from static equilibrium, up positive [m].
    road_front_m, road_rear_m : float
        Road elevation under each wheel [m].
    front_lift_off, rear_lift_off : bool
        Whether that tire has left the ground (dynamic load cancels the static load).
    """

    front_distance_m: float
    bounce_m: float
    pitch_rad: float
    front_wheel_m: float
    rear_wheel_m: float
    road_front_m: float
    road_rear_m: float
    front_lift_off: bool
    rear_lift_off: bool


@dataclass(frozen=True)
class CarTransforms:
    """Poses of every moving scene node for one animation frame."""

    body: Pose
    front_wheel: Pose
    rear_wheel: Pose
    front_strut: StrutPose
    rear_strut: StrutPose
    road_offset_x_m: float
    """x of the road node: road distance s is drawn at x = s + road_offset_x_m."""
    front_lift_off: bool
    rear_lift_off: bool


def wheel_centre_z_m(drawing: CarDrawing, wheel_m: float, static_deflection_m: float) -> float:
    """Height of a wheel centre above the road datum [m]: R − δ_static + z_wheel."""
    return drawing.wheel_radius_m - static_deflection_m + wheel_m


def strut_pose(lower: Xyz, upper: Xyz) -> StrutPose:
    """The strut from ``lower`` (wheel hub) to ``upper`` (body mount)."""
    d = (upper[0] - lower[0], upper[1] - lower[1], upper[2] - lower[2])
    length = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    return StrutPose(Pose(lower, quaternion_from_z_to(d)), length)


def car_transforms(
    drawing: CarDrawing, sample: CarSample, motion_scale: float = 1.0
) -> CarTransforms:
    """Map one state of the simulation onto the poses of the scene nodes.

    Parameters
    ----------
    drawing : CarDrawing
        The drawn car.
    sample : CarSample
        Bounce, pitch, wheel displacements, road elevations and lift-off flags at one instant.
    motion_scale : float
        Drawing-only magnification of every vertical motion (bounce, pitch, wheels, road), > 0;
        1 draws the true motion. Horizontal distances are never scaled.

    Returns
    -------
    CarTransforms
        The body sits at height cg_height + s·z and pitches by s·θ; each wheel centre is at
        R − δ_static + s·z_wheel above the road datum, at its axle's x, and has spun by the
        distance it rolled; each strut runs from the wheel hub to the body underside above the
        axle (which moves with the body's rotation). The road node is shifted so that the road
        distance under the front wheel is drawn at the front axle's x.

    Raises
    ------
    ValueError
        If motion_scale is not > 0.
    """
    if not (math.isfinite(motion_scale) and motion_scale > 0.0):
        raise ValueError(f"motion_scale must be finite and > 0, got {motion_scale!r}")
    s = motion_scale
    bounce = s * sample.bounce_m
    pitch = s * sample.pitch_rad
    body = Pose((0.0, 0.0, drawing.cg_height_m + bounce), pitch_quaternion_wxyz(pitch))

    def axle(
        x_axle: float, wheel_m: float, deflection: float, distance: float
    ) -> tuple[Pose, StrutPose]:
        z_hub = wheel_centre_z_m(drawing, s * wheel_m, deflection)
        spin = wheel_spin_quaternion_wxyz(distance, drawing.wheel_radius_m)
        top = body_point_world(
            drawing, bounce, pitch, (x_axle, STRUT_PLANE_Y_M, drawing.body_bottom_z_local_m)
        )
        lower = (x_axle, STRUT_PLANE_Y_M, z_hub)
        return Pose((x_axle, WHEEL_PLANE_Y_M, z_hub), spin), strut_pose(lower, top)

    front_distance = sample.front_distance_m
    rear_distance = front_distance - drawing.wheelbase_m
    front_wheel, front_strut = axle(
        drawing.front_axle_x_m,
        sample.front_wheel_m,
        drawing.front_static_tire_deflection_m,
        front_distance,
    )
    rear_wheel, rear_strut = axle(
        drawing.rear_axle_x_m,
        sample.rear_wheel_m,
        drawing.rear_static_tire_deflection_m,
        rear_distance,
    )
    return CarTransforms(
        body=body,
        front_wheel=front_wheel,
        rear_wheel=rear_wheel,
        front_strut=front_strut,
        rear_strut=rear_strut,
        road_offset_x_m=drawing.front_axle_x_m - front_distance,
        front_lift_off=sample.front_lift_off,
        rear_lift_off=sample.rear_lift_off,
    )


@dataclass(frozen=True)
class SimulationTrack:
    """Time histories of a half-car simulation, the arrays the animation plays.

    All arrays have the same length n ≥ 2 and ``time_s`` increases strictly.
    """

    time_s: FloatArray
    front_distance_m: FloatArray
    bounce_m: FloatArray
    pitch_rad: FloatArray
    front_wheel_m: FloatArray
    rear_wheel_m: FloatArray
    road_front_m: FloatArray
    road_rear_m: FloatArray
    front_lift_off: NDArray[np.bool_]
    rear_lift_off: NDArray[np.bool_]

    def __post_init__(self) -> None:
        n = len(self.time_s)
        if n < 2:
            raise ValueError("a simulation track needs at least 2 samples")
        for name in (
            "front_distance_m",
            "bounce_m",
            "pitch_rad",
            "front_wheel_m",
            "rear_wheel_m",
            "road_front_m",
            "road_rear_m",
            "front_lift_off",
            "rear_lift_off",
        ):
            if len(getattr(self, name)) != n:
                raise ValueError(f"{name} has {len(getattr(self, name))} samples, expected {n}")
        if not np.all(np.diff(self.time_s) > 0.0):
            raise ValueError("time_s must increase strictly")

    @property
    def duration_s(self) -> float:
        """Length of the simulated time span [s]."""
        return float(self.time_s[-1] - self.time_s[0])


def sample_track(track: SimulationTrack, t_s: float) -> CarSample:
    """The car's state at time t, linearly interpolated between simulation samples.

    t is clamped to the simulated span. The lift-off flags are those of the last sample at or
    before t (a flag is a state of the sample, not something to interpolate).
    """
    t0 = float(track.time_s[0])
    t = min(max(t_s, t0), float(track.time_s[-1]))
    i = int(np.searchsorted(track.time_s, t, side="right")) - 1
    i = min(max(i, 0), len(track.time_s) - 2)
    ta, tb = float(track.time_s[i]), float(track.time_s[i + 1])
    w = (t - ta) / (tb - ta)

    def lerp(a: FloatArray) -> float:
        return float(a[i] + w * (a[i + 1] - a[i]))

    j = i + 1 if w >= 1.0 else i
    return CarSample(
        front_distance_m=lerp(track.front_distance_m),
        bounce_m=lerp(track.bounce_m),
        pitch_rad=lerp(track.pitch_rad),
        front_wheel_m=lerp(track.front_wheel_m),
        rear_wheel_m=lerp(track.rear_wheel_m),
        road_front_m=lerp(track.road_front_m),
        road_rear_m=lerp(track.road_rear_m),
        front_lift_off=bool(track.front_lift_off[j]),
        rear_lift_off=bool(track.rear_lift_off[j]),
    )


def flags_between(
    time_s: FloatArray, flags: Sequence[NDArray[np.bool_]], t0_s: float, t1_s: float
) -> tuple[bool, ...]:
    """Whether each of ``flags`` (one per tire, on the samples ``time_s``) is set at any sample
    in [t0, t1].

    A lift-off lasts a few milliseconds; an animation frame every 40-80 ms would miss it if it
    only looked at the sample under the frame, so the frame shows every flag since the last.
    """
    lo, hi = min(t0_s, t1_s), max(t0_s, t1_s)
    i0 = max(int(np.searchsorted(time_s, lo, side="right")) - 1, 0)
    i1 = int(np.searchsorted(time_s, hi, side="right"))
    return tuple(bool(np.any(f[i0:i1])) for f in flags)


def lift_off_between(track: SimulationTrack, t0_s: float, t1_s: float) -> tuple[bool, bool]:
    """Whether the front / rear tire left the ground at any sample in [t0, t1] (see
    :func:`flags_between`)."""
    front, rear = flags_between(
        track.time_s, (track.front_lift_off, track.rear_lift_off), t0_s, t1_s
    )
    return front, rear


def road_profile(track: SimulationTrack, wheelbase_m: float) -> tuple[FloatArray, FloatArray]:
    """The road's elevation against distance, from what the wheels saw in the simulation.

    The front wheel samples the road at distance s (``road_front_m``), the rear wheel at
    s − L (``road_rear_m``); merging both covers [s0 − L, s_end]. Where both wheels saw the same
    distance the front sample is kept.

    Returns
    -------
    distance_m, elevation_m : ndarray
        Strictly increasing distances [m] and the road elevation there [m].
    """
    front_d = np.asarray(track.front_distance_m, dtype=np.float64)
    rear_d = front_d - wheelbase_m
    keep_rear = rear_d < front_d[0]
    d = np.concatenate([rear_d[keep_rear], front_d])
    z = np.concatenate(
        [np.asarray(track.road_rear_m, dtype=np.float64)[keep_rear], track.road_front_m]
    )
    order = np.argsort(d, kind="stable")
    d, z = d[order], z[order]
    unique = np.concatenate([[True], np.diff(d) > 0.0])
    return d[unique], z[unique]


def resample_profile(
    distance_m: FloatArray, elevation_m: FloatArray, spacing_m: float, margin_m: float
) -> tuple[FloatArray, FloatArray]:
    """Resample a road profile on a regular grid, extended flat by ``margin_m`` at both ends.

    The ribbon mesh does not need the simulation's time resolution; a regular spacing keeps
    the mesh small. Outside the simulated span the road keeps its end elevations.
    """
    if spacing_m <= 0.0:
        raise ValueError("spacing_m must be > 0")
    start = float(distance_m[0]) - margin_m
    stop = float(distance_m[-1]) + margin_m
    n = max(2, math.ceil((stop - start) / spacing_m) + 1)
    grid = np.linspace(start, stop, n)
    return grid, np.interp(grid, distance_m, elevation_m)


def road_ribbon(
    distance_m: FloatArray,
    elevation_m: FloatArray,
    *,
    width_m: float = ROAD_WIDTH_M,
    centre_y_m: float = ROAD_CENTRE_Y_M,
    motion_scale: float = 1.0,
) -> tuple[NDArray[np.float32], NDArray[np.uint32]]:
    """Triangle mesh of the road: a flat ribbon across y that follows z(s) along x.

    Parameters
    ----------
    distance_m, elevation_m : ndarray
        Profile samples, n ≥ 2, distances increasing [m].
    width_m, centre_y_m : float
        Ribbon width and lateral centre [m].
    motion_scale : float
        Drawing-only magnification of the elevation (same factor as the car's motion).

    Returns
    -------
    vertices : ndarray, shape (2n, 3), float32
        Vertex 2i at (s_i, y_min, s·z_i), vertex 2i+1 at (s_i, y_max, s·z_i).
    faces : ndarray, shape (2(n−1), 3), uint32
        Two triangles per interval, counter-clockwise seen from above (normals up).
    """
    d = np.asarray(distance_m, dtype=np.float64)
    z = motion_scale * np.asarray(elevation_m, dtype=np.float64)
    n = len(d)
    if n < 2 or len(z) != n:
        raise ValueError("need at least 2 profile samples of equal length")
    y0 = centre_y_m - 0.5 * width_m
    y1 = centre_y_m + 0.5 * width_m
    vertices = np.empty((2 * n, 3), dtype=np.float32)
    vertices[0::2, 0] = d
    vertices[1::2, 0] = d
    vertices[0::2, 1] = y0
    vertices[1::2, 1] = y1
    vertices[0::2, 2] = z
    vertices[1::2, 2] = z
    return vertices, strip_faces(n)


def strip_faces(n: int) -> NDArray[np.uint32]:
    """Faces of a strip of quads whose vertices 2i and 2i+1 are its two edges at sample i.

    Two triangles per interval, (2i, 2i+2, 2i+3) then (2i, 2i+3, 2i+1): rows 0..n−2 hold the
    first triangle of each interval and rows n−1..2n−3 the second. Seen with edge 2i at the
    bottom and 2i+1 at the top, both run counter-clockwise.
    """
    i = np.arange(n - 1, dtype=np.uint32)
    a, b, c, e = 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1
    return np.concatenate([np.stack([a, b, c], axis=1), np.stack([a, c, e], axis=1)], axis=0)


LANE_LINE_WIDTH_M = 0.06
LANE_LINE_LIFT_M = 0.005
"""Lane lines float this far over the road surface, so the surface never hides them [m]."""
EDGE_LINE_Y_M = ROAD_CENTRE_Y_M - 0.5 * ROAD_WIDTH_M + 0.12
CENTRE_LINE_Y_M = ROAD_CENTRE_Y_M + 0.6
DASH_LENGTH_M = 1.5
"""Dashes and gaps of the centre line [m]."""
POST_SPACING_M = 5.0
"""Distance posts beside the road, so its motion reads even on flat road [m]."""
POST_WIDTH_M = 0.05
POST_HEIGHT_M = 0.45
POST_Y_M = ROAD_CENTRE_Y_M - 0.5 * ROAD_WIDTH_M - 0.05


def road_marks(
    distance_m: FloatArray, elevation_m: FloatArray, *, motion_scale: float = 1.0
) -> tuple[NDArray[np.float32], NDArray[np.uint32]]:
    """One triangle mesh of the road's white marks: edge line, dashed centre line, posts.

    The lines are narrow ribbons (:func:`road_ribbon`) lifted LANE_LINE_LIFT_M over the
    surface; the centre line keeps the intervals whose start lies in an even DASH_LENGTH_M
    stretch. Each post is a vertical quad (draw it double-sided) standing on the profile at
    every multiple of POST_SPACING_M. One mesh, so the browser draws all marks in one call.
    """
    d = np.asarray(distance_m, dtype=np.float64)
    z_drawn = motion_scale * np.asarray(elevation_m, dtype=np.float64)
    parts: list[tuple[NDArray[np.float32], NDArray[np.uint32]]] = []
    dash = np.floor(d[:-1] / DASH_LENGTH_M) % 2 == 0
    for y, keep in ((EDGE_LINE_Y_M, None), (CENTRE_LINE_Y_M, dash)):
        v, f = road_ribbon(d, z_drawn + LANE_LINE_LIFT_M, width_m=LANE_LINE_WIDTH_M, centre_y_m=y)
        if keep is not None:  # the two faces of interval i are rows i and n - 1 + i
            f = f[np.concatenate([keep, keep])]
        parts.append((v, f))
    posts = np.arange(math.ceil(d[0] / POST_SPACING_M) * POST_SPACING_M, d[-1], POST_SPACING_M)
    if len(posts):
        base = np.interp(posts, d, z_drawn)
        v = np.empty((4 * len(posts), 3), dtype=np.float32)
        v[:, 1] = POST_Y_M
        for corner, (dx, dz) in enumerate(((-0.5, 0.0), (0.5, 0.0), (0.5, 1.0), (-0.5, 1.0))):
            v[corner::4, 0] = posts + dx * POST_WIDTH_M
            v[corner::4, 2] = base + dz * POST_HEIGHT_M
        q = 4 * np.arange(len(posts), dtype=np.uint32)[:, None]
        f = np.concatenate([q + np.array([0, 1, 2]), q + np.array([0, 2, 3])]).astype(np.uint32)
        parts.append((v, f))
    vertices = np.concatenate([v for v, _ in parts]).astype(np.float32)
    offsets = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
    faces = np.concatenate([f + np.uint32(o) for (_, f), o in zip(parts, offsets, strict=True)])
    return vertices, faces.astype(np.uint32)


COIL_TURNS = 6
"""Turns of the drawn coil spring."""
COIL_END_M = 0.02
"""Gap between a strut mount and the first or last turn of the coil [m]."""


def coil_turn_tube(
    pitch_m: float,
    radius_m: float = 0.085,
    wire_radius_m: float = 0.011,
    points_per_turn: int = 20,
    sides: int = 6,
) -> tuple[NDArray[np.float32], NDArray[np.uint32]]:
    """Triangle mesh of one helical turn of the coil's wire, from z = 0 up to z = pitch.

    Returns (vertices (N, 3), faces (M, 3)), wound so that every face normal points out of the
    wire. The wire's centre line is the helix (R cos 2πu, R sin 2πu, pitch·u), u ∈ [0, 1];
    each ring of ``sides`` vertices lies at ``wire_radius_m`` from it, in the plane spanned by
    the helix's principal normal (towards the axis) and binormal.

    The spring is drawn as COIL_TURNS such turns, one batched mesh per strut (see
    :func:`coil_turn_bases_m`): only the turns' positions change from frame to frame, and the
    browser draws all of a strut's turns in one call. A mesh, not screen-space lines: under
    software WebGL each fat line costs about four times a mesh's draw.
    """
    if not (pitch_m > 0.0 and radius_m > 0.0 and 0.0 < wire_radius_m < radius_m):
        raise ValueError("pitch_m and radius_m must be > 0, 0 < wire_radius_m < radius_m")
    if points_per_turn < 3 or sides < 3:
        raise ValueError("points_per_turn and sides must be >= 3")
    u = np.linspace(0.0, 1.0, points_per_turn + 1)
    a = 2.0 * math.pi * u
    centre = np.stack([radius_m * np.cos(a), radius_m * np.sin(a), pitch_m * u], axis=1)
    tangent = np.stack(
        [-radius_m * np.sin(a), radius_m * np.cos(a), np.full_like(a, pitch_m / (2.0 * math.pi))],
        axis=1,
    )
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.stack([-np.cos(a), -np.sin(a), np.zeros_like(a)], axis=1)  # towards the axis
    binormal = np.cross(tangent, normal)
    phi = 2.0 * math.pi * np.arange(sides) / sides
    offsets = (
        np.cos(phi)[None, :, None] * normal[:, None, :]
        + np.sin(phi)[None, :, None] * binormal[:, None, :]
    )
    vertices = (centre[:, None, :] + wire_radius_m * offsets).reshape(-1, 3)
    ring = np.arange(points_per_turn, dtype=np.uint32)[:, None] * sides
    k = np.arange(sides, dtype=np.uint32)[None, :]
    k1 = (k + 1) % sides
    v00, v01 = ring + k, ring + k1  # ring j
    v10, v11 = ring + sides + k, ring + sides + k1  # ring j + 1
    faces = np.concatenate(
        [np.stack([v00, v11, v10], -1).reshape(-1, 3), np.stack([v00, v01, v11], -1).reshape(-1, 3)]
    )
    return vertices.astype(np.float32), faces.astype(np.uint32)


def coil_turn_bases_m(
    length_m: float, turns: int = COIL_TURNS, end_m: float = COIL_END_M
) -> FloatArray:
    """Where each turn of the coil starts along a strut of length L [m].

    The turns share the strut evenly between the two end gaps: turn i starts at
    end + i (L − 2 end)/turns, so the coil compresses and extends with the suspension.
    """
    usable = max(length_m - 2.0 * end_m, 0.0)
    return end_m + usable * np.arange(turns, dtype=np.float64) / turns


def excitation_index(frequency_hz: FloatArray, excitation_hz: float | None) -> int | None:
    """Index of the grid frequency nearest (in log) to the road's excitation frequency.

    Returns None when there is no excitation frequency or it lies outside the grid.
    """
    if excitation_hz is None or not math.isfinite(excitation_hz) or excitation_hz <= 0.0:
        return None
    f = np.asarray(frequency_hz, dtype=np.float64)
    if excitation_hz < f[0] or excitation_hz > f[-1]:
        return None
    return int(np.argmin(np.abs(np.log(f) - math.log(excitation_hz))))


# --- The full car (roll) ------------------------------------------------------------------------


def roll_quaternion_wxyz(roll_rad: float) -> Wxyz:
    """Unit quaternion (w, x, y, z) of the rotation by φ about +x (forward).

    With y to the left and z up, it takes (0, y, 0) to (0, y cos φ, y sin φ): the left side
    goes up for φ > 0, as the full car's roll (a body point at y moves + y φ).
    """
    half = 0.5 * roll_rad
    return (math.cos(half), math.sin(half), 0.0, 0.0)


@dataclass(frozen=True)
class FullCarTrack:
    """What the full car adds to the :class:`SimulationTrack` of its right (near) wheels: the
    roll, the left (far) wheels and the tracks. Arrays have the simulation's length."""

    roll_rad: FloatArray
    front_left_wheel_m: FloatArray
    rear_left_wheel_m: FloatArray
    front_track_m: float
    rear_track_m: float
    tracks: str = "both"
    """Which wheels the road is under: "both", "left" or "right"."""
    front_left_lift_off: NDArray[np.bool_] | None = None
    rear_left_lift_off: NDArray[np.bool_] | None = None
    """Whether the left (far) tires left the ground at each sample (None: never)."""

    def far_lift_off_between(
        self, time_s: FloatArray, t0_s: float, t1_s: float
    ) -> tuple[bool, bool]:
        """Whether the front / rear left tire left the ground at any sample in [t0, t1]."""
        none = np.zeros(len(time_s), dtype=bool)
        front, rear = flags_between(
            time_s,
            (
                none if self.front_left_lift_off is None else self.front_left_lift_off,
                none if self.rear_left_lift_off is None else self.rear_left_lift_off,
            ),
            t0_s,
            t1_s,
        )
        return front, rear


@dataclass(frozen=True)
class FullCarSample:
    """The full car's extra state at one instant (see :class:`FullCarTrack`)."""

    roll_rad: float
    front_left_wheel_m: float
    rear_left_wheel_m: float


def sample_full_track(track: SimulationTrack, full: FullCarTrack, t_s: float) -> FullCarSample:
    """The roll and the left wheels at time t, linearly interpolated (t clamped to the span)."""
    t = min(max(t_s, float(track.time_s[0])), float(track.time_s[-1]))
    return FullCarSample(
        roll_rad=float(np.interp(t, track.time_s, full.roll_rad)),
        front_left_wheel_m=float(np.interp(t, track.time_s, full.front_left_wheel_m)),
        rear_left_wheel_m=float(np.interp(t, track.time_s, full.rear_left_wheel_m)),
    )


@dataclass(frozen=True)
class FullCarTransforms:
    """The poses of the full car: the half car's nodes (the body rolled too, the right wheels
    at −t/2) and the left wheels at +t/2."""

    car: CarTransforms
    front_left_wheel: Pose
    rear_left_wheel: Pose
    front_left_lift_off: bool = False
    rear_left_lift_off: bool = False


def full_car_transforms(
    drawing: CarDrawing,
    sample: CarSample,
    full_sample: FullCarSample,
    front_track_m: float,
    rear_track_m: float,
    motion_scale: float = 1.0,
    full_lift_off: tuple[bool, bool] = (False, False),
) -> FullCarTransforms:
    """Map one state of the full car's simulation onto the scene's poses (``full_lift_off``:
    whether the front and rear left tires are drawn lifted off).

    ``sample`` holds the right (near) wheels as its front and rear wheels. The body sits as in
    :func:`car_transforms` and rolls by s·φ about its x axis after its pitch; each wheel centre is
    at ±t/2 (left +, right −) of its axle; the near struts run up to the rolled body.
    """
    s = motion_scale
    # The near struts' tops sit at y = STRUT_PLANE_Y_M: roll moves them by y·φ.
    strut_sample = dataclasses.replace(
        sample, bounce_m=sample.bounce_m + STRUT_PLANE_Y_M * full_sample.roll_rad
    )
    t = car_transforms(drawing, strut_sample, s)
    body = Pose(
        (0.0, 0.0, drawing.cg_height_m + s * sample.bounce_m),
        quaternion_multiply(
            pitch_quaternion_wxyz(s * sample.pitch_rad),
            roll_quaternion_wxyz(s * full_sample.roll_rad),
        ),
    )
    fw, rw = t.front_wheel, t.rear_wheel
    front_right = Pose((fw.position[0], -0.5 * front_track_m, fw.position[2]), fw.wxyz)
    rear_right = Pose((rw.position[0], -0.5 * rear_track_m, rw.position[2]), rw.wxyz)
    front_left = Pose(
        (
            fw.position[0],
            0.5 * front_track_m,
            wheel_centre_z_m(
                drawing, s * full_sample.front_left_wheel_m, drawing.front_static_tire_deflection_m
            ),
        ),
        fw.wxyz,
    )
    rear_left = Pose(
        (
            rw.position[0],
            0.5 * rear_track_m,
            wheel_centre_z_m(
                drawing, s * full_sample.rear_left_wheel_m, drawing.rear_static_tire_deflection_m
            ),
        ),
        rw.wxyz,
    )
    car = dataclasses.replace(t, body=body, front_wheel=front_right, rear_wheel=rear_right)
    return FullCarTransforms(
        car=car,
        front_left_wheel=front_left,
        rear_left_wheel=rear_left,
        front_left_lift_off=full_lift_off[0],
        rear_left_lift_off=full_lift_off[1],
    )
