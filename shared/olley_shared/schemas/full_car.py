"""Full car with roll (7 dof): the vehicle, its modes and equivalents, its responses.

The names are pinned: scripts rely on them. Each axle holds the values of one wheel (where the
half car's axles hold both wheels); ``/full-car/equivalents`` gives the half car of a full car.
"""

from __future__ import annotations

from typing import Any, Self, cast

from pydantic import ConfigDict, Field, create_model, model_validator
from pydantic.config import JsonDict

from olley_shared import lecture_vehicles
from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.comfort import ComfortWords
from olley_shared.schemas.common import (
    ApiModel,
    FrequencyGrid,
    PeakOut,
    RenamedFields,
    curve,
    peaks_field,
    phase,
    quantity,
    renamed,
)
from olley_shared.schemas.corner import NonlinearIn, corner_fields
from olley_shared.schemas.half_car import (
    HalfCarVehicle,
    RoadInput,
    SignalExtremesOut,
    SimulationRun,
)
from olley_shared.schemas.pitch_bounce import OlleyRuleOut
from olley_shared.schemas.quarter_car import DAMPED_FREQUENCY, NATURAL_FREQUENCY, QuarterCarVehicle
from olley_shared.schemas.random_response import SpatialBand
from olley_shared.schemas.road import PsdModel
from olley_shared.vocabulary import (
    FULL_CAR_CORNERS,
    FULL_CAR_SIGNAL_NAMES,
    FullCarInputs,
    FullCarModeName,
    TrackCoherence,
    Tracks,
)

LECTURE_FULL_CAR: JsonDict = cast(JsonDict, lecture_vehicles.LECTURE_FULL_CAR)
"""A compact sedan's corners (per wheel), the example of /docs.

The dictionary of :mod:`olley_shared.lecture_vehicles` (plain data, no pydantic)."""


class FullCarAxle(ApiModel):
    """One axle of the full car, as the values of one of its two wheels."""

    unsprung_mass_kg: float = quantity("Unsprung mass of one wheel", "kg", gt=0.0, le=1e5)
    spring_rate_n_per_m: float = quantity(
        "Wheel rate of one corner's spring, at the wheel", "N/m", gt=0.0, le=1e10
    )
    damping_n_s_per_m: float = quantity(
        "One corner's damper, at the wheel", "N·s/m", default=0.0, ge=0.0, le=1e9
    )
    tire_rate_n_per_m: float = quantity("One tire's vertical rate", "N/m", gt=0.0, le=1e10)
    tire_damping_n_s_per_m: float = quantity(
        "One tire's damping", "N·s/m", default=0.0, ge=0.0, le=1e9
    )
    anti_roll_bar_rate_n_m_per_rad: float = quantity(
        "The axle's anti-roll bar: moment per radian of body roll relative to the axle (a rate "
        "K_arb/t² on the left-right difference of the suspension deflections)",
        "N·m/rad",
        default=0.0,
        ge=0.0,
        le=1e9,
    )


class FullCarVehicle(ApiModel):
    """The full car: the body (mass, pitch and roll inertia, CG position, tracks) on two axles."""

    model_config = ConfigDict(json_schema_extra={"examples": [LECTURE_FULL_CAR]})

    sprung_mass_kg: float = quantity("Sprung mass m_s", "kg", gt=0.0, le=1e6)
    pitch_radius_of_gyration_m: float = quantity(
        "Pitch radius of gyration r_y (I_y = m_s r_y²)", "m", gt=0.0, le=20.0
    )
    roll_radius_of_gyration_m: float = quantity(
        "Roll radius of gyration r_x (I_x = m_s r_x²)", "m", gt=0.0, le=20.0
    )
    front_axle_to_cg_m: float = quantity(
        "Distance l_f from the front axle to the CG", "m", gt=0.0, le=20.0
    )
    rear_axle_to_cg_m: float = quantity(
        "Distance l_r from the rear axle to the CG", "m", gt=0.0, le=20.0
    )
    front_track_m: float = quantity(
        "Front track t_f (between the wheel centres)", "m", gt=0.0, le=10.0
    )
    rear_track_m: float = quantity(
        "Rear track t_r (between the wheel centres)", "m", gt=0.0, le=10.0
    )
    front: FullCarAxle = Field(description="The front axle, per wheel.")
    rear: FullCarAxle = Field(description="The rear axle, per wheel.")


class FullCarNonlinearAxle(FullCarAxle):
    """A full-car axle (per wheel) whose two corners may be nonlinear."""

    nonlinear: NonlinearIn | None = Field(
        default=None,
        description="Both corners of the axle, nonlinear: damper curve, stops, motion ratio, tire "
        "lift-off; only the simulation reads it. Default null: the linear axle.",
    )


class FullCarNonlinearVehicle(FullCarVehicle):
    """The full car whose axles may be nonlinear (for ``/full-car/simulate``)."""

    front: FullCarNonlinearAxle = Field(description="The front axle, per wheel.")
    rear: FullCarNonlinearAxle = Field(description="The rear axle, per wheel.")


class FullCarVehicleRequest(CarRequest):
    """Body of ``POST /api/v1/full-car/modes`` and ``/full-car/equivalents``: the full car, or a
    preset's."""

    PRESET_MODEL = "full_car"
    LEGACY_FIELDS = frozenset(FullCarVehicle.model_fields)

    model_config = ConfigDict(json_schema_extra={"examples": [{"vehicle": LECTURE_FULL_CAR}]})

    vehicle: FullCarVehicle = Field(description="The full car, per wheel.")


class FullCarModeShape(ApiModel):
    """An undamped mode shape, its largest-magnitude component +1."""

    bounce_m: float = Field(description="Bounce of the CG.")
    pitch_rad: float = Field(description="Pitch (a body point at x moves z − x θ).")
    roll_rad: float = Field(description="Roll (left side up positive: a point at y moves + y φ).")
    front_left_wheel_m: float = Field(description="Front left wheel.")
    front_right_wheel_m: float = Field(description="Front right wheel.")
    rear_left_wheel_m: float = Field(description="Rear left wheel.")
    rear_right_wheel_m: float = Field(description="Rear right wheel.")


class FullCarModeOut(ApiModel):
    """One mode of the full car."""

    natural_frequency_hz: float = Field(description=NATURAL_FREQUENCY)
    damped_frequency_hz: float = Field(description=DAMPED_FREQUENCY)
    damping_ratio: float = Field(description="Damping ratio −Re λ/|λ| [-].")
    undamped_frequency_hz: float = Field(description="Undamped natural frequency [Hz].")
    name: FullCarModeName = Field(description="What the mode mostly is.")
    shape: FullCarModeShape = Field(description="Normalised undamped shape.")


class FullCarModesResponse(ApiModel):
    """Answer of ``POST /api/v1/full-car/modes``."""

    modes: list[FullCarModeOut] = Field(description="The seven modes, by undamped frequency.")
    roll_frequency_hz: float = Field(description="Undamped frequency of the roll mode [Hz].")
    front_roll_stiffness_n_m_per_rad: float = Field(
        description="Front suspension roll stiffness k t²/2 + K_arb [N·m/rad]."
    )
    rear_roll_stiffness_n_m_per_rad: float = Field(
        description="Rear suspension roll stiffness k t²/2 + K_arb [N·m/rad]."
    )
    front_roll_stiffness_share: float = Field(
        description="The roll-stiffness distribution: the front's share K_φf/(K_φf + K_φr) [-]."
    )
    olley_rules: list[OlleyRuleOut] = Field(
        description="Olley's four rules: 1–3 on the half car of /full-car/equivalents, rule 4 on "
        "the computed roll frequency."
    )


class FullCarCorners(ApiModel):
    """One quarter car per corner."""

    front_left: QuarterCarVehicle
    front_right: QuarterCarVehicle
    rear_left: QuarterCarVehicle
    rear_right: QuarterCarVehicle


class FullCarEquivalentsResponse(ApiModel):
    """Answer of ``POST /api/v1/full-car/equivalents``."""

    half_car: HalfCarVehicle = Field(
        description="Both wheels of each axle together (per-wheel values doubled): the car's "
        "side view, which it equals on identical left and right roads."
    )
    corners: FullCarCorners = Field(
        description="Each corner's quarter car: its static share of the body on its wheel."
    )


class FullCarFrequencyRequest(CarRequest, FrequencyGrid):
    """Body of ``POST /api/v1/full-car/frequency-response``."""

    PRESET_MODEL = "full_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_FULL_CAR,
                    "speed_m_s": 20.0,
                    "inputs": "anti_phase",
                    "f_min_hz": 0.1,
                    "f_max_hz": 30.0,
                    "points": 400,
                    "spacing": "log",
                }
            ]
        }
    )

    vehicle: FullCarVehicle = Field(description="The full car.")
    speed_m_s: float = quantity(
        "Forward speed V (the rear wheels see the front inputs delayed by L/V)",
        "m/s",
        gt=0.0,
        le=200.0,
    )
    inputs: FullCarInputs = Field(
        default="in_phase",
        description='"in_phase": the same road under both tracks (bounce and pitch); '
        '"anti_phase": opposite roads, the right track −1 × the left (roll). Per metre of the '
        "left front road.",
    )
    seat_x_m: float = quantity(
        "Seat position from the CG, positive forward", "m", default=0.0, ge=-20.0, le=20.0
    )
    seat_y_m: float = quantity(
        "Seat position from the CG, positive to the left", "m", default=0.0, ge=-10.0, le=10.0
    )


class FullCarFrequencyResponse(RenamedFields):
    """Full-car responses per metre of left front road (rear inputs delayed by L/V)."""

    frequency_hz: list[float] = Field(description="The requested grid [Hz], ends exact.")
    speed_m_s: float = Field(description="The forward speed [m/s].")
    inputs: FullCarInputs = Field(description="The road inputs of the response.")
    bounce_transmissibility: list[float] = curve("Bounce of the CG |Z/Z0|", "m/m")
    bounce_phase_deg: list[float] = phase("Z/Z0")
    pitch_rad_per_m: list[float] = curve("Pitch |Θ/Z0|", "rad/m")
    pitch_phase_deg: list[float] = phase("Θ/Z0")
    roll_rad_per_m: list[float] = curve("Roll |Φ/Z0|", "rad/m")
    roll_phase_deg: list[float] = phase("Φ/Z0")
    seat_acceleration_m_s2_per_m: list[float] = curve(
        "Vertical acceleration at the seat ω²|Z − x Θ + y Φ|/|Z0|", "(m/s²)/m"
    )
    seat_acceleration_phase_deg: list[float] = phase("the seat acceleration")
    front_left_suspension_travel_m_per_m: list[float] = curve("Front left suspension travel", "m/m")
    front_left_suspension_travel: list[float] = renamed("front_left_suspension_travel_m_per_m")
    front_right_suspension_travel_m_per_m: list[float] = curve(
        "Front right suspension travel", "m/m"
    )
    front_right_suspension_travel: list[float] = renamed("front_right_suspension_travel_m_per_m")
    rear_left_suspension_travel_m_per_m: list[float] = curve("Rear left suspension travel", "m/m")
    rear_left_suspension_travel: list[float] = renamed("rear_left_suspension_travel_m_per_m")
    rear_right_suspension_travel_m_per_m: list[float] = curve("Rear right suspension travel", "m/m")
    rear_right_suspension_travel: list[float] = renamed("rear_right_suspension_travel_m_per_m")
    front_left_dynamic_tire_load_n_per_m: list[float] = curve("Front left dynamic tire load", "N/m")
    front_right_dynamic_tire_load_n_per_m: list[float] = curve(
        "Front right dynamic tire load", "N/m"
    )
    rear_left_dynamic_tire_load_n_per_m: list[float] = curve("Rear left dynamic tire load", "N/m")
    rear_right_dynamic_tire_load_n_per_m: list[float] = curve("Rear right dynamic tire load", "N/m")
    peaks: dict[str, list[PeakOut]] = peaks_field()


class FullCarRandomRequest(CarRequest, SpatialBand):
    """Body of ``POST /api/v1/full-car/random-response``."""

    PRESET_MODEL = "full_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_FULL_CAR,
                    "road": {"kind": "iso8608", "road_class": "C"},
                    "speed_m_s": 20.0,
                    "coherence": "isotropic",
                }
            ]
        }
    )

    vehicle: FullCarVehicle = Field(description="The full car.")
    road: PsdModel = Field(description='Each track\'s PSD model, chosen by "kind".')
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=200.0)
    coherence: TrackCoherence = Field(
        default="isotropic",
        description='The left and right tracks: "identical" (the same road: the half car), '
        '"independent" (unrelated roads of the same PSD) or "isotropic" (the two tracks of an '
        "isotropic surface, coherency γ(n) = x K₁(x), x = 2π n t, t the mean track: Dodds & "
        "Robson 1973, J. Sound Vib. 31(2); for roads of waviness 2 without a cut-off, as ISO "
        "8608's). Default isotropic.",
    )
    seat_x_m: float = quantity(
        "Seat position from the CG, positive forward", "m", default=0.0, ge=-20.0, le=20.0
    )
    seat_y_m: float = quantity(
        "Seat position from the CG, positive to the left", "m", default=0.0, ge=-10.0, le=10.0
    )


class CornerFigure(ApiModel):
    """One value per corner."""

    front_left: float
    front_right: float
    rear_left: float
    rear_right: float


class FullCarRandomResponse(ApiModel):
    """Answer of ``POST /api/v1/full-car/random-response``."""

    seat_acceleration_rms_m_s2: float = Field(description="R.m.s. seat acceleration [m/s²].")
    weighted_seat_acceleration_rms_m_s2: float = Field(
        description="ISO 2631-1 Wk-weighted a_w at the seat [m/s²]."
    )
    comfort: ComfortWords = Field(description="ISO 2631-1 Annex C words for a_w.")
    pitch_acceleration_rms_rad_s2: float = Field(description="R.m.s. pitch acceleration [rad/s²].")
    roll_acceleration_rms_rad_s2: float = Field(description="R.m.s. roll acceleration [rad/s²].")
    absorbed_power_w: float = Field(description="Absorbed power at the seat [W].")
    suspension_travel_rms_m: CornerFigure = Field(description="R.m.s. travel per corner [m].")
    dynamic_tire_load_rms_n: CornerFigure = Field(description="R.m.s. dynamic load [N].")
    static_tire_load_n: CornerFigure = Field(description="Static load per corner [N].")
    dynamic_to_static_load_ratio: CornerFigure = Field(description="Per corner [-].")
    lift_off_probability: CornerFigure = Field(
        description="P(dynamic load < −static) per corner, for a Gaussian load [-]."
    )


class FullCarSimulationRequest(CarRequest, SimulationRun):
    """Body of ``POST /api/v1/full-car/simulate``: the full car over a road under one or both
    tracks."""

    PRESET_MODEL = "full_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_FULL_CAR,
                    "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 2.0},
                    "tracks": "left",
                    "speed_m_s": 10.0,
                    "duration_s": 2.0,
                    "time_step_s": 0.005,
                }
            ]
        }
    )

    vehicle: FullCarNonlinearVehicle = Field(
        description="The full car; an axle's ``nonlinear`` block makes the run nonlinear (RK4 at "
        "time_step_s, 1 ms advised), else it is the linear car, exact."
    )
    tracks: Tracks = Field(
        default="both",
        description='"both" (the road under both tracks: the half car), "left" or "right" (the '
        "road under those wheels only, the other track flat: a one-sided bump rolls the body). "
        'Default "both".',
    )
    right_road: RoadInput | None = Field(
        default=None,
        description="A road of its own under the right wheels (then `road` is under the left "
        'ones, and tracks is "both"): a bump left and a pothole right. Both analytic (bump, '
        "pothole, step, sine). Default null: `road` as `tracks` says.",
    )
    seat_x_m: float | None = quantity(
        "Seat position from the CG, positive forward; with seat_x_m or seat_y_m the seat's "
        "vertical acceleration is simulated too (the other coordinate 0). Default null: no seat",
        "m",
        default=None,
        ge=-20.0,
        le=20.0,
    )
    seat_y_m: float | None = quantity(
        "Seat position from the CG, positive to the left (see seat_x_m). Default null",
        "m",
        default=None,
        ge=-10.0,
        le=10.0,
    )

    @model_validator(mode="after")
    def _right_road(self) -> Self:
        check_track_roads(self.tracks, self.road, self.right_road)
        return self


def check_track_roads(tracks: Tracks, road: RoadInput | None, right_road: RoadInput | None) -> None:
    """Refuse a right road with one-sided tracks, or beside a sampled or random road (a
    ValueError that says why): a road per track is two analytic roads under both tracks."""
    if right_road is None:
        return
    if tracks != "both":
        raise ValueError(
            f'right_road goes with tracks "both" (road left, right_road right), got '
            f'tracks "{tracks}"'
        )
    for name, one in (("road", road), ("right_road", right_road)):
        if one is not None and one.kind in ("samples", "random"):
            raise ValueError(
                f'with a right_road both roads must be analytic: {name} is "{one.kind}"'
            )


def _signal_lists() -> dict[str, Any]:
    def describe(name: str) -> str:
        if name.endswith("acceleration_m_s2"):
            return f"{name} at each sample, from the equations of motion [m/s²]."
        return f"{name} at each sample, a deviation from static."

    return {
        name: (list[float], Field(description=describe(name))) for name in FULL_CAR_SIGNAL_NAMES
    }


class _FullCarSimulationBase(ApiModel):
    time_s: list[float] = Field(description="Sample times t_k = k h [s].")
    front_distance_m: list[float] = Field(description="Front wheels' position x_f [m].")
    road_front_m: list[float] = Field(description="The road under the front wheels [m].")
    road_rear_m: list[float] = Field(description="The road under the rear wheels (x_f − L) [m].")
    front_left_lift_off: list[bool] = Field(description="The front left tire left the ground.")
    front_right_lift_off: list[bool] = Field(description="The front right tire left the ground.")
    rear_left_lift_off: list[bool] = Field(description="The rear left tire left the ground.")
    rear_right_lift_off: list[bool] = Field(description="The rear right tire left the ground.")
    tracks: Tracks = Field(description="Which wheels the road was under.")
    static_tire_load_n: CornerFigure = Field(description="Static load per corner [N].")
    lift_off_time_s: dict[str, float | None] = Field(
        description="Per corner, when the tire first leaves the ground [s]; null if never."
    )
    extremes: dict[str, SignalExtremesOut] = Field(
        description="Each signal's extremes over the continuous time, found between the samples."
    )
    seat_acceleration_m_s2: list[float] | None = Field(
        default=None,
        description="Vertical acceleration at the seat z̈ − x θ̈ + y φ̈ [m/s²], from the equations "
        "of motion; null without seat_x_m or seat_y_m.",
    )
    sub_steps: int = Field(
        default=0,
        description="RK4 steps per time step of a nonlinear run; 0 for the linear car, exact.",
    )


FullCarSimulationResponse: type[_FullCarSimulationBase] = create_model(
    "FullCarSimulationResponse",
    __base__=_FullCarSimulationBase,
    __doc__="Answer of ``POST /api/v1/full-car/simulate``.",
    **_signal_lists(),
    **{k: v for corner in FULL_CAR_CORNERS for k, v in corner_fields(f"{corner}_").items()},
)
