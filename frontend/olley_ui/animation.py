"""The animation of one tab: the car driving the API's simulation, on a thread of its own.

:class:`Animation` plays the last simulation in a loop, slowed down or paused as the View tab
says, and holds its frames while a change is computed: under software WebGL a 3D frame costs
the browser tens of milliseconds, and a pose update queued in front of the answers makes them
wait for it.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
import viser
from olley_shared.schemas.half_car import HalfCarSimulationResponse
from pydantic import BaseModel

from olley_ui import geometry as geo
from olley_ui import setup as su
from olley_ui.geometry import FloatArray
from olley_ui.scene import CarScene, RenderMode

FRAME_RATE_HZ: Final[dict[RenderMode, float]] = {"full": 30.0, "light": 10.0}
"""Animation frames sent per second per tab. Light mode is for software WebGL, which draws a
few frames per second: sending more only queues scene updates in front of the readouts."""
SCENE_HOLD_MAX_S = 0.3
"""While a change computes, the animation sends no frame, at most this long from the first
change of a drag [s] (viser applies a batch that touches the scene at the next frame, and a
GUI-only batch at once only when nothing is queued before it)."""
SCENE_HOLD_AFTER_S = 0.04
"""...and this long after the change's answers were sent, so the browser draws the new readouts
and curves before it draws the next animation frame [s]."""
LIFT_OFF_HOLD_S = 0.7
"""A tire that left the ground stays red at least this long on screen [s]."""
LOOP_PAUSE_S = 0.6
"""Pause at the end of each loop over the road before starting again [s] (simulated time)."""


@dataclass(frozen=True)
class Track:
    """What the animation plays: a simulation and the drawing of the car it belongs to."""

    track: geo.SimulationTrack
    drawing: geo.CarDrawing
    full: geo.FullCarTrack | None = None
    """With the full car: its roll, left wheels and tracks (``track`` holds its right wheels)."""


def simulation_track(sim: HalfCarSimulationResponse) -> geo.SimulationTrack:
    """The arrays of the API's simulation that the animation plays."""
    return geo.SimulationTrack(
        time_s=np.asarray(sim.time_s),
        front_distance_m=np.asarray(sim.front_distance_m),
        bounce_m=np.asarray(sim.bounce_m),
        pitch_rad=np.asarray(sim.pitch_rad),
        front_wheel_m=np.asarray(sim.front_wheel_m),
        rear_wheel_m=np.asarray(sim.rear_wheel_m),
        road_front_m=np.asarray(sim.road_front_m),
        road_rear_m=np.asarray(sim.road_rear_m),
        front_lift_off=np.asarray(sim.front_lift_off, dtype=bool),
        rear_lift_off=np.asarray(sim.rear_lift_off, dtype=bool),
    )


def _field(sim: BaseModel, name: str) -> Any:
    """A field of a ``FullCarSimulationResponse`` (a model built at run time: read by name)."""
    return getattr(sim, name)


def _signal(sim: BaseModel, name: str) -> FloatArray:
    return np.asarray(_field(sim, name), dtype=float)


def full_car_tracks(
    sim: BaseModel, setup: su.Setup
) -> tuple[geo.SimulationTrack, geo.FullCarTrack]:
    """The arrays of the API's full-car simulation (a ``FullCarSimulationResponse``) that the
    animation plays: its right (near) wheels as the half car's track, the rest beside."""
    track = geo.SimulationTrack(
        time_s=_signal(sim, "time_s"),
        front_distance_m=_signal(sim, "front_distance_m"),
        bounce_m=_signal(sim, "bounce_m"),
        pitch_rad=_signal(sim, "pitch_rad"),
        front_wheel_m=_signal(sim, "front_right_wheel_m"),
        rear_wheel_m=_signal(sim, "rear_right_wheel_m"),
        road_front_m=_signal(sim, "road_front_m"),
        road_rear_m=_signal(sim, "road_rear_m"),
        front_lift_off=np.asarray(_field(sim, "front_right_lift_off"), dtype=bool),
        rear_lift_off=np.asarray(_field(sim, "rear_right_lift_off"), dtype=bool),
    )
    full = geo.FullCarTrack(
        roll_rad=_signal(sim, "roll_rad"),
        front_left_wheel_m=_signal(sim, "front_left_wheel_m"),
        rear_left_wheel_m=_signal(sim, "rear_left_wheel_m"),
        front_track_m=setup.full.front_track_m,
        rear_track_m=setup.full.rear_track_m,
        tracks=str(_field(sim, "tracks")),
        front_left_lift_off=np.asarray(_field(sim, "front_left_lift_off"), dtype=bool),
        rear_left_lift_off=np.asarray(_field(sim, "rear_left_lift_off"), dtype=bool),
    )
    return track, full


class Animation:
    """Plays one tab's simulation on ``scene`` (call :meth:`stop` when the tab closes).

    ``lock`` is the tab's lock: a frame is posed under it, so a frame and a batch of answers
    never interleave.
    """

    def __init__(
        self,
        client: viser.ClientHandle,
        scene: CarScene,
        lock: Any,
        render_mode: RenderMode,
        motion_scale: float,
    ) -> None:
        self._client = client
        self._scene = scene
        self._lock = lock
        self.render_mode: RenderMode = render_mode
        self.motion_scale = motion_scale
        self.playback_speed = 1.0
        self.paused = False
        self._track: Track | None = None
        self._road: tuple[Any, ...] | None = None
        self._time_s = 0.0
        self._hold_until = 0.0
        """perf_counter time until which no frame is sent (see SCENE_HOLD_MAX_S)."""
        self._alive = True
        self._thread = threading.Thread(
            target=self._run, name=f"olley-anim-{client.client_id}", daemon=True
        )
        self._thread.start()

    def stop(self) -> None:
        self._alive = False

    def hold(self) -> None:
        """A change is being computed: send no frame for a while (a drag does not freeze the
        car for good)."""
        now = time.perf_counter()
        if now >= self._hold_until:
            self._hold_until = now + SCENE_HOLD_MAX_S

    def release(self) -> None:
        """The change's answers are out: frames again shortly."""
        self._hold_until = min(self._hold_until, time.perf_counter() + SCENE_HOLD_AFTER_S)

    def play(self, setup: su.Setup, sim: HalfCarSimulationResponse) -> None:
        """Play ``sim`` of ``setup`` from now on. Call under the tab's lock, in the batch of the
        change's answers: the new pose goes out with them, so the browser draws one round of
        3D frames per change (viser keeps drawing for 250 ms after each scene change)."""
        self._scene.show_full_car(False)
        track = simulation_track(sim)
        v = setup.vehicle
        # Static tire deflection = static load / tire rate (axle totals), so a tire just
        # touches the road when the API flags lift-off.
        drawing = geo.car_drawing(
            v.front_axle_to_cg_m,
            v.rear_axle_to_cg_m,
            front_static_tire_deflection_m=max(0.0, sim.front_static_load_n)
            / v.front.tire_rate_n_per_m,
            rear_static_tire_deflection_m=max(0.0, sim.rear_static_load_n)
            / v.rear.tire_rate_n_per_m,
        )
        old = self._track
        if old is None or (old.drawing.front_axle_x_m, old.drawing.rear_axle_x_m) != (
            drawing.front_axle_x_m,
            drawing.rear_axle_x_m,
        ):
            self._scene.rebuild_car(drawing)
        self._start(Track(track=track, drawing=drawing))

    def play_full(self, setup: su.Setup, sim: BaseModel) -> None:
        """Play the full car's simulation (a ``FullCarSimulationResponse``) of ``setup``, its
        four wheels drawn and its body rolling (call as :meth:`play`)."""
        track, full = full_car_tracks(sim, setup)
        v = setup.vehicle
        static = _field(sim, "static_tire_load_n")
        # Per wheel: a wheel's static load over its tire's rate (half the axle's).
        drawing = geo.car_drawing(
            v.front_axle_to_cg_m,
            v.rear_axle_to_cg_m,
            front_static_tire_deflection_m=max(0.0, float(static.front_right))
            / (0.5 * v.front.tire_rate_n_per_m),
            rear_static_tire_deflection_m=max(0.0, float(static.rear_right))
            / (0.5 * v.rear.tire_rate_n_per_m),
        )
        old = self._track
        if old is None or (old.drawing.front_axle_x_m, old.drawing.rear_axle_x_m) != (
            drawing.front_axle_x_m,
            drawing.rear_axle_x_m,
        ):
            self._scene.rebuild_car(drawing)
        self._scene.show_full_car(True)
        self._start(Track(track=track, drawing=drawing, full=full))

    def _start(self, new: Track) -> None:
        self._draw_road(new)
        self._track = new
        if self._time_s > new.track.duration_s:
            self._time_s = 0.0
        self._pose(new, self._time_s, self._scene.lift_off)

    def set_motion_scale(self, motion_scale: float) -> None:
        """Draw every vertical motion ``motion_scale`` times larger (the drawing only)."""
        self.motion_scale = motion_scale
        self._scene.set_motion_scale_note(motion_scale)
        track = self._track
        if track is not None:
            with self._lock:
                self._draw_road(track)

    def _draw_road(self, track: Track) -> None:
        """Draw the road the wheels see, unless it is the one drawn already (a spring change
        keeps the road: its mesh is the largest scene message)."""
        d, z = geo.road_profile(track.track, track.drawing.wheelbase_m)
        tracks = "both" if track.full is None else track.full.tracks
        key = (d.tobytes(), z.tobytes(), self.motion_scale, tracks)
        if key != self._road:
            self._scene.set_road(d, z, self.motion_scale, tracks)
            self._road = key

    def _pose(self, track: Track, t_s: float, lift_off: tuple[bool, ...]) -> None:
        """Pose the car at time ``t_s`` of ``track``, the tires red as ``lift_off`` says (front,
        rear, and with the full car its front and rear left tires)."""
        sample = geo.sample_track(track.track, t_s)
        sample = dataclasses.replace(sample, front_lift_off=lift_off[0], rear_lift_off=lift_off[1])
        full = track.full
        if full is None:
            self._scene.apply(geo.car_transforms(track.drawing, sample, self.motion_scale))
            return
        self._scene.apply_full(
            geo.full_car_transforms(
                track.drawing,
                sample,
                geo.sample_full_track(track.track, full, t_s),
                full.front_track_m,
                full.rear_track_m,
                self.motion_scale,
                (lift_off[2], lift_off[3]) if len(lift_off) == 4 else (False, False),
            )
        )

    def _run(self) -> None:
        last = time.perf_counter()
        next_frame = last
        lift_until = [0.0, 0.0, 0.0, 0.0]
        while self._alive:
            period = 1.0 / FRAME_RATE_HZ[self.render_mode]
            now = time.perf_counter()
            dt = now - last
            last = now
            track = self._track
            if track is not None:
                t_prev = self._time_s
                if not self.paused:
                    self._time_s += dt * self.playback_speed
                if self._time_s > track.track.duration_s + LOOP_PAUSE_S:
                    self._time_s = 0.0
                    t_prev = 0.0
                # Red tires: every lift-off since the last frame, held long enough to be seen
                # (the near front and rear tires, then the full car's far ones).
                flags: tuple[bool, ...] = geo.lift_off_between(track.track, t_prev, self._time_s)
                if track.full is not None:
                    flags += track.full.far_lift_off_between(
                        track.track.time_s, t_prev, self._time_s
                    )
                for i, flag in enumerate(flags):
                    if flag:
                        lift_until[i] = now + LIFT_OFF_HOLD_S
                if now >= self._hold_until:  # else a change computes: keep the page free
                    lift = tuple(now < until for until in lift_until)
                    try:
                        with self._lock, self._client.atomic():
                            self._pose(track, self._time_s, lift)
                    except Exception:
                        if not self._alive:
                            return
            next_frame += period
            delay = next_frame - time.perf_counter()
            if delay < -period:  # fell behind (slow machine): do not try to catch up
                next_frame = time.perf_counter()
                delay = 0.0
            time.sleep(max(delay, 0.001))
