"""Half car (4 dof: bounce, pitch, front and rear wheel hop): modes, frequency response and
time-domain simulation over a road input.

Road inputs are a discriminated union on ``kind``: ``"bump"``, ``"pothole"``, ``"step"``,
``"sine"``, ``"samples"`` or ``"random"`` (an ISO 8608 class with a seed).
"""

from __future__ import annotations

import itertools
from typing import Annotated, Literal, cast

from pydantic import (
    ConfigDict,
    Field,
    ValidationInfo,
    create_model,
    field_validator,
    model_validator,
)
from pydantic.config import JsonDict

from olley_shared import lecture_vehicles
from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import (
    ApiModel,
    FrequencyGrid,
    PeakOut,
    RenamedFields,
    check_profile_samples,
    curve,
    peaks_field,
    phase,
    quantity,
    renamed,
)
from olley_shared.schemas.corner import NonlinearIn, corner_fields
from olley_shared.schemas.pitch_bounce import PitchBounceVehicle
from olley_shared.schemas.quarter_car import DAMPED_FREQUENCY, NATURAL_FREQUENCY, QuarterCarVehicle
from olley_shared.schemas.road import PsdModel
from olley_shared.vocabulary import (
    MAX_PROFILE_SAMPLES,
    MAX_SIMULATION_SAMPLES,
    STEP_RISE_LENGTH_M,
    RoadClass,
)

LECTURE_HALF_CAR: JsonDict = cast(JsonDict, lecture_vehicles.LECTURE_HALF_CAR)
"""The lecture's pitch-bounce example completed into a half car (see the preset's sources):
springs chosen so that spring and tire in series give the lecture's ride rates 35/38 kN/m.

The dictionary of :mod:`olley_shared.lecture_vehicles` (plain data, no pydantic)."""


class Axle(ApiModel):
    """One axle of the half car: both wheels together (rates and masses are axle totals)."""

    unsprung_mass_kg: float = quantity("Unsprung mass of the axle m_us", "kg", gt=0.0, le=1e6)
    spring_rate_n_per_m: float = quantity(
        "Suspension spring rate of the axle k_s", "N/m", gt=0.0, le=1e10
    )
    damping_n_s_per_m: float = quantity(
        "Suspension damping of the axle c_sh", "N·s/m", default=0.0, ge=0.0, le=1e9
    )
    tire_rate_n_per_m: float = quantity("Tire rate of the axle k_tr", "N/m", gt=0.0, le=1e10)
    tire_damping_n_s_per_m: float = quantity(
        "Tire damping of the axle c_t", "N·s/m", default=0.0, ge=0.0, le=1e9
    )


class HalfCarVehicle(ApiModel):
    """The half car: the sprung body (mass, pitch inertia, CG position) on two axles."""

    model_config = ConfigDict(json_schema_extra={"examples": [LECTURE_HALF_CAR]})

    sprung_mass_kg: float = quantity("Sprung mass m_s", "kg", gt=0.0, le=1e6)
    pitch_radius_of_gyration_m: float = quantity(
        "Pitch radius of gyration r_y (I_y = m_s r_y²)", "m", gt=0.0, le=20.0
    )
    front_axle_to_cg_m: float = quantity(
        "Distance l_f from the front axle to the CG", "m", gt=0.0, le=20.0
    )
    rear_axle_to_cg_m: float = quantity(
        "Distance l_r from the rear axle to the CG", "m", gt=0.0, le=20.0
    )
    front: Axle = Field(description="The front axle.")
    rear: Axle = Field(description="The rear axle.")


class NonlinearAxle(Axle):
    """An axle (axle totals) whose two corners may be nonlinear."""

    nonlinear: NonlinearIn | None = Field(
        default=None,
        description="One of the axle's two identical corners (its forces count twice): damper "
        "curve, stops, motion ratio, tire lift-off; only the simulation reads it. Default null: "
        "the linear axle.",
    )


class HalfCarNonlinearVehicle(HalfCarVehicle):
    """The half car whose axles may be nonlinear (for ``/half-car/simulate``)."""

    front: NonlinearAxle = Field(description="The front axle.")
    rear: NonlinearAxle = Field(description="The rear axle.")


class HalfCarVehicleRequest(CarRequest):
    """Body of ``POST /api/v1/half-car/modes`` and ``/half-car/equivalents``: the half car, or a
    preset's."""

    PRESET_MODEL = "half_car"
    LEGACY_FIELDS = frozenset(HalfCarVehicle.model_fields)

    model_config = ConfigDict(json_schema_extra={"examples": [{"vehicle": LECTURE_HALF_CAR}]})

    vehicle: HalfCarVehicle = Field(description="The half car.")


class HalfCarModeShape(ApiModel):
    """An undamped mode shape, scaled so that its largest-magnitude component is +1."""

    bounce_m: float = Field(description="Bounce of the CG component (up positive).")
    pitch_rad: float = Field(description="Pitch component (front down positive: z − l_f θ).")
    front_wheel_m: float = Field(description="Front wheel hop component.")
    rear_wheel_m: float = Field(description="Rear wheel hop component.")


class HalfCarModeOut(ApiModel):
    """One mode of the half car."""

    natural_frequency_hz: float = Field(description=NATURAL_FREQUENCY)
    damped_frequency_hz: float = Field(description=DAMPED_FREQUENCY)
    damping_ratio: float = Field(description="Damping ratio −Re λ/|λ| [-].")
    undamped_frequency_hz: float = Field(description="Undamped natural frequency [Hz].")
    shape: HalfCarModeShape = Field(description="Normalised mode shape.")
    character: Literal["bounce", "pitch", "front wheel hop", "rear wheel hop"] = Field(
        description="Which motion dominates the mode."
    )
    oscillation_centre_m: float | None = Field(
        default=None,
        description="Body point x that stands still in the undamped mode, from the CG, positive "
        "towards the front [m]; null when the body does not pitch (centre at infinity).",
    )


class HalfCarModesResponse(ApiModel):
    """Answer of ``POST /api/v1/half-car/modes``."""

    modes: list[HalfCarModeOut] = Field(description="The 4 modes, by increasing frequency.")


class HalfCarEquivalentsResponse(ApiModel):
    """Answer of ``POST /api/v1/half-car/equivalents``: the half car's simpler models.

    The quarter cars are per axle (both wheels, the axle's static share of the body); a single
    corner has the same frequencies and damping ratios but half the masses, rates and loads.
    """

    front_quarter_car: QuarterCarVehicle = Field(
        description="Quarter car of the front axle: sprung mass m_s l_r/L and the front axle's "
        "unsprung mass, spring, damper and tire (axle totals)."
    )
    rear_quarter_car: QuarterCarVehicle = Field(
        description="Quarter car of the rear axle: sprung mass m_s l_f/L and the rear axle's "
        "parts (axle totals)."
    )
    pitch_bounce: PitchBounceVehicle = Field(
        description="The 2-dof pitch-bounce body on the ride rates k_s k_tr/(k_s + k_tr) of "
        "each axle (spring and tire in series)."
    )


class HalfCarFrequencyRequest(CarRequest, FrequencyGrid):
    """Body of ``POST /api/v1/half-car/frequency-response``."""

    PRESET_MODEL = "half_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "speed_m_s": 20.0,
                    "seat_position_m": 0.0,
                    "f_min_hz": 0.1,
                    "f_max_hz": 30.0,
                    "points": 400,
                    "spacing": "log",
                }
            ]
        }
    )

    vehicle: HalfCarVehicle = Field(description="The half car.")
    speed_m_s: float = quantity(
        "Forward speed V (the rear wheel sees the front input delayed by L/V)",
        "m/s",
        gt=0.0,
        le=200.0,
    )
    seat_position_m: float = quantity(
        "Seat position x along the body from the CG, positive towards the front",
        "m",
        default=0.0,
        ge=-20.0,
        le=20.0,
    )


class HalfCarFrequencyResponse(RenamedFields):
    """Half-car response per metre of road at the front wheel (rear input delayed by L/V)."""

    frequency_hz: list[float] = Field(description="The requested grid [Hz], ends exact.")
    speed_m_s: float = Field(description="The forward speed of the response [m/s].")
    seat_position_m: float = Field(description="The seat position of seat_acceleration [m].")
    bounce_transmissibility: list[float] = curve("Bounce of the CG |Z/Z0f|", "m/m")
    bounce_phase_deg: list[float] = phase("Z/Z0f")
    pitch_rad_per_m: list[float] = curve("Pitch |Θ/Z0f|", "rad/m")
    pitch_phase_deg: list[float] = phase("Θ/Z0f")
    seat_acceleration_m_s2_per_m: list[float] = curve(
        "Vertical acceleration at the seat ω²|Z − x Θ|/|Z0f|", "(m/s²)/m"
    )
    seat_acceleration_phase_deg: list[float] = phase("the seat acceleration")
    front_wheel_transmissibility: list[float] = curve("Front wheel |Z2f/Z0f|", "m/m")
    front_wheel_phase_deg: list[float] = phase("Z2f/Z0f")
    rear_wheel_transmissibility: list[float] = curve("Rear wheel |Z2r/Z0f|", "m/m")
    rear_wheel_phase_deg: list[float] = phase("Z2r/Z0f")
    front_suspension_travel_m_per_m: list[float] = curve("Front suspension travel per road", "m/m")
    front_suspension_travel: list[float] = renamed("front_suspension_travel_m_per_m")
    front_suspension_travel_phase_deg: list[float] = phase("the front suspension travel")
    rear_suspension_travel_m_per_m: list[float] = curve("Rear suspension travel per road", "m/m")
    rear_suspension_travel: list[float] = renamed("rear_suspension_travel_m_per_m")
    rear_suspension_travel_phase_deg: list[float] = phase("the rear suspension travel")
    front_dynamic_tire_load_n_per_m: list[float] = curve(
        "Front dynamic tire load per metre of road (compression positive)", "N/m"
    )
    front_dynamic_tire_load_phase_deg: list[float] = phase("the front dynamic tire load")
    rear_dynamic_tire_load_n_per_m: list[float] = curve(
        "Rear dynamic tire load per metre of road (compression positive)", "N/m"
    )
    rear_dynamic_tire_load_phase_deg: list[float] = phase("the rear dynamic tire load")
    peaks: dict[str, list[PeakOut]] = peaks_field()


# --- Road inputs (discriminated union on "kind") -------------------------------------------


class BumpRoad(ApiModel):
    """A cosine bump: z = h/2 (1 − cos(2π(x − x0)/ℓ)) on [x0, x0 + ℓ]."""

    kind: Literal["bump"] = Field(description='"bump".')
    height_m: float = quantity("Bump height h", "m", gt=0.0, le=1.0)
    length_m: float = quantity("Bump length ℓ along the road", "m", gt=0.0, le=1000.0)
    start_m: float = quantity(
        "Distance x0 where the bump begins", "m", default=5.0, ge=-1e4, le=1e4
    )


class PotholeRoad(ApiModel):
    """A cosine-shaped pothole: the negative of a bump of height ``depth_m``."""

    kind: Literal["pothole"] = Field(description='"pothole".')
    depth_m: float = quantity("Pothole depth d", "m", gt=0.0, le=1.0)
    length_m: float = quantity("Pothole length ℓ along the road", "m", gt=0.0, le=1000.0)
    start_m: float = quantity(
        "Distance x0 where the pothole begins", "m", default=5.0, ge=-1e4, le=1e4
    )


class StepRoad(ApiModel):
    """A step of height h that rises linearly over ``rise_length_m``: z = 0 for x < x0,
    h (x − x0)/ℓ_r over the rise, h beyond it.

    A tire envelops a step over about its contact length (Pacejka, *Tire and Vehicle Dynamics*,
    ch. 10), hence the default of 0.1 m: a compact car's contact patch is about 25 in² (160 cm²,
    Tire Rack) over a tread about 0.16 m wide, the load over the inflation pressure of a 3.5 kN
    wheel at 220 kPa. A rise of 0 is an exact jump: with tire damping its road velocity is an
    impulse and so is the tire force (no finite peak), so that combination is refused (422).
    """

    kind: Literal["step"] = Field(description='"step".')
    height_m: float = quantity(
        "Step height h, non-zero, negative for a step down", "m", ge=-1.0, le=1.0
    )
    start_m: float = quantity("Distance x0 of the step", "m", default=5.0, ge=-1e4, le=1e4)
    rise_length_m: float = quantity(
        "Length ℓ_r over which the step rises (default: a tire's contact length; 0: an exact "
        "jump, refused when a tire has damping)",
        "m",
        default=STEP_RISE_LENGTH_M,
        ge=0.0,
        le=100.0,
    )

    @field_validator("height_m")
    @classmethod
    def _non_zero(cls, value: float) -> float:
        if value == 0.0:
            raise ValueError("must be non-zero m, ≥ -1 m and ≤ 1 m (got 0)")
        return value


class SineRoad(ApiModel):
    """A sinusoidal road z = a sin(2πx/λ), exciting the car at f = V/λ."""

    kind: Literal["sine"] = Field(description='"sine".')
    amplitude_m: float = quantity("Amplitude a (half the peak-to-peak)", "m", gt=0.0, le=1.0)
    wavelength_m: float = quantity("Wavelength λ", "m", gt=0.0, le=1e4)


ProfileDistance = Annotated[float, Field(strict=True, ge=-1e6, le=1e6)]
ProfileElevation = Annotated[float, Field(strict=True, ge=-10.0, le=10.0)]


class SamplesRoad(ApiModel):
    """A profile given as samples: the road is linear between its own samples (whatever the
    time step) and held at its end values."""

    kind: Literal["samples"] = Field(description='"samples".')
    distance_m: list[ProfileDistance] = Field(
        min_length=2,
        max_length=MAX_PROFILE_SAMPLES,
        description=(
            f"Distances along the road [m], strictly increasing, 2 to {MAX_PROFILE_SAMPLES} "
            "samples, each ≥ -1e+06 m and ≤ 1e+06 m."
        ),
    )
    elevation_m: list[ProfileElevation] = Field(
        min_length=2,
        max_length=MAX_PROFILE_SAMPLES,
        description="Elevation at each distance [m], same length, each ≥ -10 m and ≤ 10 m.",
    )

    @field_validator("distance_m")
    @classmethod
    def _increasing(cls, values: list[float]) -> list[float]:
        for index, (a, b) in enumerate(itertools.pairwise(values)):
            if not b > a:
                raise ValueError(
                    f"must be strictly increasing [m] (distance_m[{index + 1}] = {b:g} "
                    f"≤ distance_m[{index}] = {a:g})"
                )
        return values

    @model_validator(mode="after")
    def _same_length(self) -> SamplesRoad:
        if len(self.distance_m) != len(self.elevation_m):
            raise ValueError(
                f"distance_m ({len(self.distance_m)} samples) and elevation_m "
                f"({len(self.elevation_m)} samples) must have the same length"
            )
        return self


class RandomRoad(ApiModel):
    """A random road synthesised with a seed: of an ISO 8608 class (``road_class``) or
    of any road PSD model (``psd``, e.g. a power law); give one of the two.

    The profile (inverse FFT with random phases, 0.01 cycle/m up to min(10, 1/(2 step)))
    covers [start_m, start_m + length_m], linear between its samples; beyond it the elevation
    is held at its end values.
    """

    kind: Literal["random"] = Field(description='"random".')
    road_class: RoadClass | None = Field(
        default=None,
        description='ISO 8608 class, "A" (smoothest) to "H"; or null with psd.',
    )
    psd: PsdModel | None = Field(
        default=None,
        description='The road PSD model, chosen by "kind" (an ISO 8608 class or a power law); '
        "or null with road_class.",
    )
    seed: int = Field(
        default=0,
        ge=0,
        le=2**63 - 1,
        strict=True,
        description="Seed of the random phases [-]: the same seed gives the same road.",
    )
    length_m: float = quantity(
        "Length of the synthesised road", "m", default=1000.0, gt=0.0, le=1e5
    )
    step_m: float = quantity(
        f"Sample spacing; length_m / step_m + 1 ≤ {MAX_PROFILE_SAMPLES} samples",
        "m",
        default=0.05,
        gt=0.0,
        le=10.0,
    )
    start_m: float = quantity(
        "Distance where the synthesised road begins (the rear wheel starts at −L)",
        "m",
        default=-20.0,
        ge=-1e4,
        le=1e4,
    )

    @model_validator(mode="after")
    def _under_cap(self) -> RandomRoad:
        if (self.road_class is None) == (self.psd is None):
            raise ValueError("give either road_class or psd (one of the two)")
        check_profile_samples(self.length_m, self.step_m)
        return self


RoadInput = Annotated[
    BumpRoad | PotholeRoad | StepRoad | SineRoad | SamplesRoad | RandomRoad,
    Field(discriminator="kind"),
]
"""Any road input of the simulation, chosen by its ``kind``."""


class SimulationRun(ApiModel):
    """A drive over a road at constant speed: what ``/half-car/simulate`` and
    ``/full-car/simulate`` share (the road, the speed, the time step and the duration)."""

    road: RoadInput = Field(description='The road input, chosen by "kind".')
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=200.0)
    time_step_s: float = quantity(
        "Output time step",
        "s",
        default=0.005,
        gt=0.0,
        le=1.0,
    )
    duration_s: float = quantity(
        f"Simulated duration; duration_s / time_step_s ≤ {MAX_SIMULATION_SAMPLES}",
        "s",
        gt=0.0,
        le=3600.0,
    )
    start_distance_m: float = quantity(
        "Distance of the front wheel along the road at t = 0", "m", default=0.0, ge=-1e4, le=1e4
    )

    @field_validator("duration_s")
    @classmethod
    def _under_cap(cls, value: float, info: ValidationInfo) -> float:
        time_step = info.data.get("time_step_s")
        if time_step is not None and value / time_step > MAX_SIMULATION_SAMPLES:
            raise ValueError(
                f"duration_s / time_step_s = {value:g} s / {time_step:g} s = "
                f"{value / time_step:.0f} samples exceeds the cap of {MAX_SIMULATION_SAMPLES} "
                "samples; shorten duration_s or lengthen time_step_s"
            )
        return value


class HalfCarSimulationRequest(CarRequest, SimulationRun):
    """Body of ``POST /api/v1/half-car/simulate``: the half car driving over a road."""

    PRESET_MODEL = "half_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
                    "speed_m_s": 10.0,
                    "duration_s": 3.0,
                    "time_step_s": 0.005,
                },
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "road": {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 10.0},
                    "speed_m_s": 10.0,
                    "duration_s": 5.0,
                    "time_step_s": 0.005,
                },
            ]
        }
    )

    vehicle: HalfCarNonlinearVehicle = Field(
        description="The half car; an axle's ``nonlinear`` block makes the run nonlinear (RK4 at "
        "time_step_s, 1 ms advised), else it is the linear car, exact."
    )
    seat_position_m: float | None = quantity(
        "Seat position x along the body from the CG, positive towards the front; its vertical "
        "acceleration is simulated too. Default null: no seat",
        "m",
        default=None,
        ge=-20.0,
        le=20.0,
    )


class SignalExtremesOut(ApiModel):
    """The smallest and largest value of a signal over the whole simulated time, found between
    the samples too, so that they do not depend on time_step_s."""

    minimum: float = Field(description="Smallest value [the signal's unit].")
    maximum: float = Field(description="Largest value [the signal's unit].")
    time_of_minimum_s: float = Field(description="When it is smallest (the first time) [s].")
    time_of_maximum_s: float = Field(description="When it is largest (the first time) [s].")


class SimulationExtremes(ApiModel):
    """The extremes of every signal of the simulation (units as in the time histories)."""

    bounce_m: SignalExtremesOut = Field(description="Bounce of the CG [m].")
    pitch_rad: SignalExtremesOut = Field(description="Pitch θ [rad].")
    front_wheel_m: SignalExtremesOut = Field(description="Front wheel hop [m].")
    rear_wheel_m: SignalExtremesOut = Field(description="Rear wheel hop [m].")
    front_suspension_travel_m: SignalExtremesOut = Field(
        description="Front suspension travel [m] (the rattle space it needs)."
    )
    rear_suspension_travel_m: SignalExtremesOut = Field(
        description="Rear suspension travel [m] (the rattle space it needs)."
    )
    front_tire_force_n: SignalExtremesOut = Field(
        description="Front dynamic tire force, compression positive [N]."
    )
    rear_tire_force_n: SignalExtremesOut = Field(
        description="Rear dynamic tire force, compression positive [N]."
    )
    body_acceleration_m_s2: SignalExtremesOut = Field(
        description="Vertical acceleration of the body at the CG [m/s²]."
    )
    front_body_acceleration_m_s2: SignalExtremesOut = Field(
        description="Vertical acceleration of the body over the front axle [m/s²]."
    )
    rear_body_acceleration_m_s2: SignalExtremesOut = Field(
        description="Vertical acceleration of the body over the rear axle [m/s²]."
    )
    seat_acceleration_m_s2: SignalExtremesOut | None = Field(
        default=None,
        description="Vertical acceleration at the seat [m/s²]; null without seat_position_m.",
    )


class _HalfCarSimulationBase(ApiModel):
    """The time histories of ``/half-car/simulate`` (see :class:`HalfCarSimulationResponse`)."""

    time_s: list[float] = Field(description="Time [s], from 0 by time_step_s.")
    front_distance_m: list[float] = curve("Distance of the front wheel along the road", "m")
    road_front_m: list[float] = curve("Road elevation under the front wheel (at x)", "m")
    road_rear_m: list[float] = curve("Road elevation under the rear wheel (at x − L)", "m")
    bounce_m: list[float] = curve("Bounce of the CG (up positive)", "m")
    pitch_rad: list[float] = curve("Pitch θ (front deflection z − l_f θ)", "rad")
    front_wheel_m: list[float] = curve("Front wheel hop", "m")
    rear_wheel_m: list[float] = curve("Rear wheel hop", "m")
    front_suspension_travel_m: list[float] = curve("Front suspension travel", "m")
    rear_suspension_travel_m: list[float] = curve("Rear suspension travel", "m")
    front_tire_force_n: list[float] = curve("Front dynamic tire force (compression +)", "N")
    rear_tire_force_n: list[float] = curve("Rear dynamic tire force (compression +)", "N")
    body_acceleration_m_s2: list[float] = curve(
        "Vertical acceleration of the body at the CG z̈, from the equations of motion", "m/s²"
    )
    front_body_acceleration_m_s2: list[float] = curve(
        "Vertical acceleration of the body over the front axle z̈ − l_f θ̈", "m/s²"
    )
    rear_body_acceleration_m_s2: list[float] = curve(
        "Vertical acceleration of the body over the rear axle z̈ + l_r θ̈", "m/s²"
    )
    seat_acceleration_m_s2: list[float] | None = Field(
        default=None,
        description="Vertical acceleration at the seat z̈ − x θ̈ [m/s²], x = seat_position_m; "
        "null without a seat.",
    )
    front_static_load_n: float = Field(description="Front static tire load [N].")
    rear_static_load_n: float = Field(description="Rear static tire load [N].")
    front_lift_off: list[bool] = Field(
        description="True where the front tire leaves the ground (dynamic < −static) at some time "
        "in the time step that ends at this sample, (t − time_step_s, t]."
    )
    rear_lift_off: list[bool] = Field(
        description="True where the rear tire leaves the ground (dynamic < −static) at some time "
        "in the time step that ends at this sample, (t − time_step_s, t]."
    )
    front_lift_off_time_s: float | None = Field(
        description="When the front tire first leaves the ground [s]; null if it never does."
    )
    rear_lift_off_time_s: float | None = Field(
        description="When the rear tire first leaves the ground [s]; null if it never does."
    )
    extremes: SimulationExtremes = Field(
        description="Smallest and largest value of each signal over the continuous time, and "
        "when: they do not depend on time_step_s."
    )
    excitation_frequency_hz: float | None = Field(
        description="V/λ for a sine, V/ℓ for a bump or pothole [Hz]; null for a step or samples."
    )
    sub_steps: int = Field(
        default=0,
        description="RK4 steps per time step of a nonlinear run; 0 for the linear car, exact.",
    )


_HalfCarCorners: type[ApiModel] = create_model(
    "_HalfCarCorners", __base__=ApiModel, **corner_fields("front_"), **corner_fields("rear_")
)


class HalfCarSimulationResponse(_HalfCarCorners, _HalfCarSimulationBase):
    """Answer of ``POST /api/v1/half-car/simulate``: time histories, one value per ``time_s``.

    The values at each ``time_s`` are those of the continuous road, whatever time_step_s: a
    bump, pothole, step or sine is integrated in closed form, a sampled or random profile as the
    line between its own samples. ``extremes`` and the lift-off times are found between the
    samples too.

    Then each axle's corner fields (``front_damper_force_n``, ``rear_airborne_time_s``...) of a
    nonlinear run; null for the linear car.
    """
