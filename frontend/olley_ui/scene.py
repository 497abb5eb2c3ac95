"""The 3D scene of one browser tab: the half car on its road, built on ``client.scene``.

All poses come from :mod:`olley_ui.geometry`; this module only creates viser nodes and assigns
their poses, colours and visibility.
"""

from __future__ import annotations

import math
import threading
from typing import Any, Literal

import numpy as np
import viser
from numpy.typing import NDArray

from olley_ui import geometry as geo

RenderMode = Literal["light", "full"]

BODY_COLOR = (47, 104, 168)
CABIN_COLOR = (170, 205, 235)
TIRE_COLOR = (38, 38, 42)
TIRE_LIFT_OFF_COLOR = (220, 38, 38)
HUB_COLOR = (196, 200, 208)
SPRING_COLOR = (245, 158, 11)
DAMPER_COLOR = (75, 85, 99)
ROD_COLOR = (210, 214, 220)
ROAD_COLOR = (96, 99, 106)
ROAD_SIDE_COLOR = (150, 123, 94)
GROUND_COLOR = (178, 204, 160)
LINE_COLOR = (250, 250, 250)
BOUNCE_CENTRE_COLOR = (234, 88, 12)
PITCH_CENTRE_COLOR = (147, 51, 234)
CG_COLOR = (17, 24, 39)

ROAD_SPACING_M = 0.05
"""Sampling of the drawn road ribbon [m]."""
ROAD_MARGIN_M = 25.0
"""Flat road drawn beyond the simulated span, so the road never ends on screen [m]."""
ROAD_SKIRT_DEPTH_M = 0.35
"""Depth of the road's near side face below the datum [m] (shows the profile as a cut)."""
FAR_WHEELS = ("front_left_wheel", "rear_left_wheel")
"""The full car's left (far) wheels; the near wheels are the half car's (its right ones)."""
CENTRE_MARKER_MAX_M = 6.0
"""Oscillation centres farther than this from the CG are not drawn (they are off the car)."""


def sky_gradient(height: int = 64) -> NDArray[np.uint8]:
    """A vertical sky gradient for the background (light blue at the top, haze at the horizon)."""
    top = np.array([148.0, 190.0, 232.0])
    horizon = np.array([232.0, 240.0, 248.0])
    t = np.linspace(0.0, 1.0, height)[:, None] ** 1.4
    rows = (1.0 - t) * top + t * horizon
    return np.repeat(rows[:, None, :], 4, axis=1).astype(np.uint8)


def _coil_positions(bases_m: geo.FloatArray) -> NDArray[np.float32]:
    """Instance positions of a strut's coil turns: each turn starts at its base, on the axis."""
    positions = np.zeros((len(bases_m), 3), dtype=np.float32)
    positions[:, 2] = bases_m
    return positions


def _near_side_y_m(d: geo.CarDrawing) -> float:
    """y of the markers on the body's near side [m]: just outside its face."""
    return -0.5 * d.body_width_m - 0.012


def _road_surface(
    d: geo.FloatArray, z: geo.FloatArray, motion_scale: float, tracks: str
) -> tuple[NDArray[np.float32], NDArray[np.uint32]]:
    """The road ribbon's mesh: one ribbon under both tracks, or two halves split under the car's
    centre line (y = 0) with the profile under the left (far, y > 0) or the right (near) half
    only, the other half flat."""
    if tracks == "both":
        return geo.road_ribbon(d, z, motion_scale=motion_scale)
    flat = np.zeros_like(z)
    z_left = flat if tracks == "right" else z
    z_right = flat if tracks == "left" else z
    y0 = geo.ROAD_CENTRE_Y_M - 0.5 * geo.ROAD_WIDTH_M
    y1 = geo.ROAD_CENTRE_Y_M + 0.5 * geo.ROAD_WIDTH_M
    near_v, near_f = geo.road_ribbon(
        d, z_right, width_m=-y0, centre_y_m=0.5 * y0, motion_scale=motion_scale
    )
    far_v, far_f = geo.road_ribbon(
        d, z_left, width_m=y1, centre_y_m=0.5 * y1, motion_scale=motion_scale
    )
    return np.concatenate([near_v, far_v]), np.concatenate([near_f, far_f + np.uint32(len(near_v))])


def _road_side_face(
    d: geo.FloatArray, z: geo.FloatArray, motion_scale: float
) -> tuple[NDArray[np.float32], NDArray[np.uint32]]:
    """The road's near side face: from the profile ``z`` down to a flat bottom."""
    n = len(d)
    y_near = geo.ROAD_CENTRE_Y_M - 0.5 * geo.ROAD_WIDTH_M
    side_v = np.empty((2 * n, 3), dtype=np.float32)
    side_v[0::2, 0] = d
    side_v[1::2, 0] = d
    side_v[:, 1] = y_near
    side_v[0::2, 2] = -ROAD_SKIRT_DEPTH_M
    side_v[1::2, 2] = motion_scale * z
    return side_v, geo.strip_faces(n)


class CarScene:
    """Scene nodes of the car and the road for one client, and their per-frame update."""

    def __init__(self, scene: viser.SceneApi, drawing: geo.CarDrawing) -> None:
        self._scene = scene
        self._lock = threading.Lock()
        self._drawing = drawing
        self._lift_off = (False, False)
        self._far_lift_off = (False, False)
        self._road_mesh_key: tuple[Any, ...] | None = None
        self._full_car = False
        """Whether the far (left) wheels of the full car are shown."""
        self._nodes: dict[str, Any] = {}
        self._build_static()
        self.rebuild_car(drawing)
        # A flat road until the first simulation arrives.
        self.set_road(np.array([-5.0, 5.0]), np.zeros(2), 1.0)

    # --- construction ---------------------------------------------------------------------

    def _build_static(self) -> None:
        s = self._scene
        s.set_up_direction("+z")
        s.set_background_image(sky_gradient(), format="jpeg", jpeg_quality=90)
        self._nodes["ambient"] = s.add_light_ambient("/lights/ambient", intensity=1.0)
        self._nodes["sun"] = s.add_light_directional(
            "/lights/sun", intensity=1.5, position=(3.0, -8.0, 9.0), cast_shadow=False
        )
        # Ground behind the road (the near side is left open so the road's cut shows).
        far_y0 = geo.ROAD_CENTRE_Y_M + 0.5 * geo.ROAD_WIDTH_M
        ground_v = np.array(
            [
                [-60, far_y0, -0.002],
                [60, far_y0, -0.002],
                [60, far_y0 + 30, -0.002],
                [-60, far_y0 + 30, -0.002],
            ],
            dtype=np.float32,
        )
        ground_f = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)
        self._nodes["ground"] = s.add_mesh_simple(
            "/ground",
            ground_v,
            ground_f,
            color=GROUND_COLOR,
            flat_shading=True,
            cast_shadow=False,
            receive_shadow=True,
        )
        near_y0 = geo.ROAD_CENTRE_Y_M - 0.5 * geo.ROAD_WIDTH_M
        z_low = -ROAD_SKIRT_DEPTH_M
        near_v = np.array(
            [
                [-60, near_y0 - 40, z_low],
                [60, near_y0 - 40, z_low],
                [60, near_y0, z_low],
                [-60, near_y0, z_low],
            ],
            dtype=np.float32,
        )
        self._nodes["ground_near"] = s.add_mesh_simple(
            "/ground_near",
            near_v,
            ground_f,
            color=GROUND_COLOR,
            flat_shading=True,
            cast_shadow=False,
            receive_shadow=True,
        )
        self._nodes["road"] = s.add_frame("/road", show_axes=False)

    def rebuild_car(self, drawing: geo.CarDrawing) -> None:
        """(Re)create the car's nodes for new dimensions (l_f, l_r, static tire deflections)."""
        with self._lock:
            self._drawing = drawing
            self._build_body()
            self._build_centre_markers()
            for axle in ("front", "rear"):
                self._build_axle(axle)
            for name in FAR_WHEELS:
                self._build_wheel(name, visible=self._full_car)
            self.apply(
                geo.car_transforms(
                    drawing, geo.CarSample(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, False, False)
                )
            )

    def _build_body(self) -> None:
        """The car's frame, the body (shell, cabin, lights) and its CG marker with its label."""
        s = self._scene
        d = self._drawing
        n = self._nodes
        n["car"] = s.add_frame("/car", show_axes=False)
        n["body"] = s.add_frame("/car/body", show_axes=False)
        s.add_box(
            "/car/body/shell",
            color=BODY_COLOR,
            dimensions=(d.body_length_m, d.body_width_m, d.body_height_m),
            position=(d.body_centre_x_m, 0.0, 0.0),
        )
        cabin_front = d.front_axle_x_m - 0.25
        cabin_rear = d.rear_axle_x_m + 0.1
        s.add_box(
            "/car/body/cabin",
            color=CABIN_COLOR,
            dimensions=(cabin_front - cabin_rear, 0.9 * d.body_width_m, 0.36),
            position=(0.5 * (cabin_front + cabin_rear), 0.0, 0.5 * d.body_height_m + 0.18),
        )
        front_x = d.body_centre_x_m + 0.5 * d.body_length_m
        s.add_box(
            "/car/body/headlight",
            color=(253, 224, 71),
            dimensions=(0.04, 0.3, 0.12),
            position=(front_x + 0.01, -0.5 * d.body_width_m + 0.25, 0.08),
            cast_shadow=False,
        )
        rear_x = d.body_centre_x_m - 0.5 * d.body_length_m
        s.add_box(
            "/car/body/taillight",
            color=(220, 38, 38),
            dimensions=(0.04, 0.3, 0.1),
            position=(rear_x - 0.01, -0.5 * d.body_width_m + 0.25, 0.1),
            cast_shadow=False,
        )
        near = _near_side_y_m(d)
        s.add_icosphere(
            "/car/body/cg",
            radius=0.05,
            color=CG_COLOR,
            position=(0.0, near, 0.0),
            cast_shadow=False,
        )
        n["cg_label"] = s.add_label(
            "/car/body/cg/label",
            "CG",
            position=(0.0, -0.02, -0.07),
            anchor="top-center",
            font_screen_scale=0.85,
        )

    def _build_centre_markers(self) -> None:
        """The bounce and pitch oscillation centres (a dot, a pin and a label each), hidden until
        :meth:`set_centres` places them."""
        s = self._scene
        d = self._drawing
        n = self._nodes
        near = _near_side_y_m(d)
        for i, color in ((0, BOUNCE_CENTRE_COLOR), (1, PITCH_CENTRE_COLOR)):
            n[f"centre{i}"] = s.add_frame(
                f"/car/body/centre{i}",
                show_axes=False,
                position=(0.0, near, 0.0),
                visible=False,
            )
            s.add_icosphere(
                f"/car/body/centre{i}/dot",
                radius=0.075,
                color=color,
                subdivisions=2,
                cast_shadow=False,
            )
            s.add_cylinder(
                f"/car/body/centre{i}/pin",
                radius=0.012,
                height=d.body_height_m + 0.5,
                color=color,
                cast_shadow=False,
                position=(0.0, -0.01, 0.0),
            )
            n[f"centre{i}_label"] = s.add_label(
                f"/car/body/centre{i}/label",
                "",
                position=(0.0, 0.0, 0.5 * d.body_height_m + 0.28),
                anchor="bottom-center",
                font_screen_scale=0.85,
            )

    def _build_wheel(self, name: str, visible: bool = True) -> None:
        """One wheel (tire, rim, spokes) in the frame ``/car/{name}``."""
        s = self._scene
        d = self._drawing
        n = self._nodes
        r = d.wheel_radius_m
        n[name] = s.add_frame(f"/car/{name}", show_axes=False, visible=visible)
        axle = name.removesuffix("_wheel")
        n[f"{axle}_tire"] = s.add_cylinder(
            f"/car/{axle}_wheel/tire",
            radius=r,
            height=geo.TIRE_WIDTH_M,
            color=TIRE_COLOR,
            radial_segments=40,
            wxyz=geo.WHEEL_AXIS_WXYZ,
        )
        s.add_cylinder(
            f"/car/{axle}_wheel/rim",
            radius=0.62 * r,
            height=geo.TIRE_WIDTH_M + 0.012,
            color=HUB_COLOR,
            radial_segments=32,
            wxyz=geo.WHEEL_AXIS_WXYZ,
            cast_shadow=False,
        )
        # Two dark spokes show the wheel turning.
        for k in range(3):
            angle = k * math.pi / 3.0
            q = geo.quaternion_multiply(geo.pitch_quaternion_wxyz(angle), (1.0, 0.0, 0.0, 0.0))
            s.add_box(
                f"/car/{axle}_wheel/spoke{k}",
                color=(90, 96, 108),
                dimensions=(1.2 * r, 0.02, 0.05),
                wxyz=q,
                position=(0.0, -0.5 * geo.TIRE_WIDTH_M - 0.012, 0.0),
                cast_shadow=False,
            )

    def _build_axle(self, axle: str) -> None:
        s = self._scene
        d = self._drawing
        n = self._nodes
        self._build_wheel(f"{axle}_wheel")
        n[f"{axle}_strut"] = s.add_frame(f"/car/{axle}_strut", show_axes=False)
        static = geo.car_transforms(
            d, geo.CarSample(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, False, False)
        )
        length = (static.front_strut if axle == "front" else static.rear_strut).length_m
        pitch = (length - 2.0 * geo.COIL_END_M) / geo.COIL_TURNS
        turn_v, turn_f = geo.coil_turn_tube(pitch)
        bases = geo.coil_turn_bases_m(length)
        n[f"{axle}_coil"] = s.add_batched_meshes_simple(
            f"/car/{axle}_strut/coil",
            turn_v,
            turn_f,
            batched_wxyzs=np.tile(
                np.array([1.0, 0.0, 0.0, 0.0], dtype=np.float32), (len(bases), 1)
            ),
            batched_positions=_coil_positions(bases),
            batched_colors=SPRING_COLOR,
            lod="off",
            cast_shadow=False,
            receive_shadow=False,
        )
        n[f"{axle}_damper"] = s.add_cylinder(
            f"/car/{axle}_strut/damper",
            radius=0.032,
            height=0.34,
            color=DAMPER_COLOR,
            position=(0.0, 0.0, 0.19),
            radial_segments=16,
        )
        n[f"{axle}_rod"] = s.add_cylinder(
            f"/car/{axle}_strut/rod",
            radius=0.013,
            height=0.36,
            color=ROD_COLOR,
            position=(0.0, 0.0, 0.5),
            radial_segments=12,
        )

    def set_road(
        self,
        distance_m: geo.FloatArray,
        elevation_m: geo.FloatArray,
        motion_scale: float,
        tracks: str = "both",
    ) -> None:
        """Redraw the road ribbon for a new profile (only when it changed).

        ``tracks`` (the full car's): the profile under both halves of the road, or under the
        left (far, y > 0) or the right (near) half only, the other half flat."""
        d, z = geo.resample_profile(distance_m, elevation_m, ROAD_SPACING_M, ROAD_MARGIN_M)
        key = (
            len(d),
            float(d[0]),
            float(d[-1]),
            float(np.sum(z)),
            float(np.max(np.abs(z))),
            motion_scale,
            tracks,
        )
        if key == self._road_mesh_key:
            return
        self._road_mesh_key = key
        vertices, faces = _road_surface(d, z, motion_scale, tracks)
        near_z = np.zeros_like(z) if tracks == "left" else z  # (the near side face and the marks)
        side_v, side_f = _road_side_face(d, near_z, motion_scale)
        marks_v, marks_f = geo.road_marks(d, near_z, motion_scale=motion_scale)
        s = self._scene
        with self._lock:
            s.add_mesh_simple(
                "/road/surface",
                vertices,
                faces,
                color=ROAD_COLOR,
                flat_shading=False,
                side="double",
                cast_shadow=False,
                receive_shadow=True,
            )
            s.add_mesh_simple(
                "/road/side",
                side_v,
                side_f,
                color=ROAD_SIDE_COLOR,
                side="double",
                flat_shading=True,
                cast_shadow=False,
                receive_shadow=False,
            )
            s.add_mesh_simple(
                "/road/marks",
                marks_v,
                marks_f,
                color=LINE_COLOR,
                side="double",
                flat_shading=True,
                cast_shadow=False,
                receive_shadow=False,
            )

    # --- per frame ---------------------------------------------------------------------------

    @property
    def lift_off(self) -> tuple[bool, bool, bool, bool]:
        """Whether the front and rear tires, then the far front and rear tires of the full car,
        are drawn red (lifted off) now."""
        return (*self._lift_off, *self._far_lift_off)

    def apply(self, t: geo.CarTransforms) -> None:
        """Assign one frame's poses (call inside ``client.atomic()`` for a tear-free frame)."""
        n = self._nodes
        n["body"].position = t.body.position
        n["body"].wxyz = t.body.wxyz
        for axle, wheel, strut in (
            ("front", t.front_wheel, t.front_strut),
            ("rear", t.rear_wheel, t.rear_strut),
        ):
            n[f"{axle}_wheel"].position = wheel.position
            n[f"{axle}_wheel"].wxyz = wheel.wxyz
            n[f"{axle}_strut"].position = strut.pose.position
            n[f"{axle}_strut"].wxyz = strut.pose.wxyz
            coil = n[f"{axle}_coil"]
            positions = _coil_positions(geo.coil_turn_bases_m(strut.length_m))
            if not np.allclose(positions, coil.batched_positions):
                coil.batched_positions = positions
            n[f"{axle}_rod"].position = (0.0, 0.0, strut.length_m - 0.18)
        n["road"].position = (t.road_offset_x_m, 0.0, 0.0)
        lift = (t.front_lift_off, t.rear_lift_off)
        if lift != self._lift_off:
            self._lift_off = lift
            n["front_tire"].color = TIRE_LIFT_OFF_COLOR if lift[0] else TIRE_COLOR
            n["rear_tire"].color = TIRE_LIFT_OFF_COLOR if lift[1] else TIRE_COLOR

    def show_full_car(self, full: bool) -> None:
        """Show the full car's left wheels (or hide them for the half car)."""
        if full != self._full_car:
            self._full_car = full
            for name in FAR_WHEELS:
                self._nodes[name].visible = full

    @property
    def full_car(self) -> bool:
        """Whether the full car's four wheels are shown."""
        return self._full_car

    def apply_full(self, t: geo.FullCarTransforms) -> None:
        """Assign one frame's poses of the full car (call inside ``client.atomic()``): its far
        tires red while they are off the ground, as the near ones."""
        self.apply(t.car)
        n = self._nodes
        for name, pose in (
            ("front_left_wheel", t.front_left_wheel),
            ("rear_left_wheel", t.rear_left_wheel),
        ):
            n[name].position = pose.position
            n[name].wxyz = pose.wxyz
        far = (t.front_left_lift_off, t.rear_left_lift_off)
        if far != self._far_lift_off:
            self._far_lift_off = far
            n["front_left_tire"].color = TIRE_LIFT_OFF_COLOR if far[0] else TIRE_COLOR
            n["rear_left_tire"].color = TIRE_LIFT_OFF_COLOR if far[1] else TIRE_COLOR

    def set_centres(self, centres: list[tuple[float | None, str, float]]) -> None:
        """Show the oscillation centres: (x from the CG [m] or None, character, frequency [Hz])."""
        n = self._nodes
        for i in range(2):
            frame = n[f"centre{i}"]
            if i >= len(centres):
                frame.visible = False
                continue
            x, character, f_hz = centres[i]
            if x is None or abs(x) > CENTRE_MARKER_MAX_M:
                frame.visible = False
                continue
            frame.position = (x, -0.5 * self._drawing.body_width_m - 0.02, 0.0)
            n[f"centre{i}_label"].text = f"{character} centre {x:+.2f} m ({f_hz:.2f} Hz)"
            frame.visible = True

    def set_motion_scale_note(self, motion_scale: float) -> None:
        """Say in the scene when the vertical motion is drawn magnified."""
        note = self._nodes.get("motion_note")
        if note is None:
            note = self._scene.add_label(
                "/motion_note",
                "",
                position=(0.0, -1.9, -0.05),
                anchor="top-center",
                font_screen_scale=1.1,
            )
            self._nodes["motion_note"] = note
        note.text = f"vertical motion drawn ×{motion_scale:g} (drawing only; numbers are true)"
        note.visible = motion_scale != 1.0

    def configure_rendering(self, mode: RenderMode) -> None:
        """Light: no environment map, no shadows (fast under software WebGL). Full: both."""
        s = self._scene
        if mode == "light":
            s.configure_environment_map(None)
            # Software WebGL pays per light per pixel: only an ambient and one sun.
            s.configure_default_lights(enabled=False, cast_shadow=False)
            self._nodes["ambient"].intensity = 1.5
            self._nodes["sun"].intensity = 2.2
        else:
            s.configure_environment_map("city", environment_intensity=0.7)
            s.configure_default_lights(enabled=True, cast_shadow=True)
            self._nodes["ambient"].intensity = 0.25
            self._nodes["sun"].intensity = 0.8
