"""Random response on a road PSD: quarter car and half car at constant speed."""

from __future__ import annotations

from typing import Any, Literal, Self

from pydantic import ConfigDict, Field, model_validator

from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.comfort import ComfortWords
from olley_shared.schemas.common import ApiModel, RenamedFields, curve, quantity, renamed
from olley_shared.schemas.half_car import LECTURE_HALF_CAR, HalfCarVehicle
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR, QuarterCarVehicle
from olley_shared.schemas.road import PsdModel

MAX_RESPONSE_POINTS = 10_000
"""Largest number of points of the log frequency grid of the PSD curves."""


def seat_position_field() -> Any:
    """The seat's position of a half-car request (random response, sweep) [m]."""
    return quantity(
        "Seat position from the CG, positive towards the front", "m", default=0.0, ge=-20.0, le=20.0
    )


class SpatialBand(ApiModel):
    """The spatial-frequency band of a random response or a sweep."""

    n_min_cycles_per_m: float = quantity(
        "Lowest spatial frequency integrated", "cycle/m", default=0.01, gt=0.0, le=100.0
    )
    n_max_cycles_per_m: float = quantity(
        "Highest spatial frequency integrated", "cycle/m", default=10.0, gt=0.0, le=100.0
    )

    @model_validator(mode="after")
    def _band(self) -> Self:
        if self.n_max_cycles_per_m <= self.n_min_cycles_per_m:
            raise ValueError(
                f"n_max_cycles_per_m must be > n_min_cycles_per_m = {self.n_min_cycles_per_m:g} "
                f"cycle/m (got {self.n_max_cycles_per_m:g} cycle/m)"
            )
        return self


class RandomBand(SpatialBand):
    """The band and grid of a random response: what ``/quarter-car/random-response``,
    ``/half-car/random-response`` and the report's ``random`` share."""

    points: int = Field(
        default=2000,
        ge=16,
        le=MAX_RESPONSE_POINTS,
        strict=True,
        description=f"Points of the log frequency grid of the PSD curves [-]; 16 to "
        f"{MAX_RESPONSE_POINTS}. Default 2000. The r.m.s. values do not depend on it: they are "
        "exact integrals over the band.",
        json_schema_extra={"unit": "-"},
    )


class _RandomBase(RandomBand):
    road: PsdModel = Field(description='The road PSD model, chosen by "kind".')
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=200.0)
    include_psd: bool = Field(
        default=False, description="Also return the response PSD curves. Default false."
    )
    include_ride_limiting_speed: bool = Field(
        default=False,
        description="Also find the ride-limiting speed, the speed at which the driver's absorbed "
        "power reaches 6 W (quarter car: body; half car: seat at the CG), searched over 1–60 "
        "m/s and, when 6 W is already exceeded at 1 m/s, down to 0.001 m/s; see "
        "ride_limiting_speed in the answer. Default false.",
    )


class QuarterCarRandomRequest(CarRequest, _RandomBase):
    """Body of ``POST /api/v1/quarter-car/random-response``."""

    PRESET_MODEL = "quarter_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0},
                    "road": {"kind": "iso8608", "road_class": "C"},
                    "speed_m_s": 20.0,
                }
            ]
        }
    )

    vehicle: QuarterCarVehicle = Field(description="The quarter car.")


class RandomPsdCurves(RenamedFields):
    """Response PSD curves (only with ``include_psd``)."""

    frequency_hz: list[float] = Field(description="Frequency grid f = nV [Hz].")
    road_psd_m2_s: list[float] = curve("Road PSD S(f)", "m²/Hz")
    body_acceleration_psd_m2_s4_per_hz: list[float] = curve(
        "Body (seat) acceleration PSD", "(m/s²)²/Hz"
    )
    body_acceleration_psd: list[float] = renamed("body_acceleration_psd_m2_s4_per_hz")
    suspension_travel_psd_m2_per_hz: list[float] = curve(
        "Suspension travel PSD (front for a half car)", "m²/Hz"
    )
    suspension_travel_psd: list[float] = renamed("suspension_travel_psd_m2_per_hz")
    dynamic_tire_load_psd_n2_per_hz: list[float] = curve(
        "Dynamic tire load PSD (front for a half car)", "N²/Hz"
    )
    dynamic_tire_load_psd: list[float] = renamed("dynamic_tire_load_psd_n2_per_hz")


class HalfCarRandomPsdCurves(RandomPsdCurves):
    """Response PSD curves of the half car: the seat, the front axle (the fields it shares with
    the quarter car) and the rear axle."""

    rear_suspension_travel_psd_m2_per_hz: list[float] = curve("Rear suspension travel PSD", "m²/Hz")
    rear_suspension_travel_psd: list[float] = renamed("rear_suspension_travel_psd_m2_per_hz")
    rear_dynamic_tire_load_psd_n2_per_hz: list[float] = curve("Rear dynamic tire load PSD", "N²/Hz")
    rear_dynamic_tire_load_psd: list[float] = renamed("rear_dynamic_tire_load_psd_n2_per_hz")


RideLimitingCase = Literal["below", "within", "above"]
"""Where the ride-limiting speed lies relative to the searched range."""


class RideLimitingSpeedOut(ApiModel):
    """Ride-limiting speed: where the driver's average absorbed power reaches 6 W."""

    speed_m_s: float | None = Field(
        description="Lowest speed at which the absorbed power reaches 6 W [m/s]; null when it is "
        'not found: not reached up to search_high_m_s (case "above"), or already exceeded at '
        '0.001 m/s, the lowest speed searched (case "below").'
    )
    case: RideLimitingCase = Field(
        description='Where the speed lies [-]: "below" when 6 W is already exceeded at '
        "search_low_m_s, so the speed, if any, lies below the searched range (it is then searched "
        'down to 0.001 m/s); "within" the range; "above" when 6 W is not reached up to '
        "search_high_m_s."
    )
    search_low_m_s: float = Field(description="Low end of the searched range, 1 m/s [m/s].")
    search_high_m_s: float = Field(description="High end of the searched range, 60 m/s [m/s].")
    absorbed_power_w: float | None = Field(
        description="Absorbed power at speed_m_s, 6 W within the root finder's accuracy [W]; null "
        "when there is no speed."
    )
    message: str = Field(
        description='One plain sentence for the user (text, no unit), e.g. "6 W is reached at '
        '23.4 m/s (84.2 km/h)." or "6 W is not reached up to 60 m/s (216 km/h)."'
    )


class ThirdOctaveOut(ApiModel):
    """R.m.s. acceleration per third-octave band (the bands 0.5–80 Hz that the response covers
    whole), integrated exactly over each band: the values to set beside the
    ISO 2631 (1978) boundaries, which are band r.m.s. values, and beside Janeway's limit as an
    r.m.s. (``max_acceleration_rms_m_s2`` of ``/comfort/janeway``)."""

    centre_hz: list[float] = Field(description="Exact band centres 10^(k/10) [Hz].")
    nominal_centre_hz: list[float] = Field(
        description="Their nominal names, 1, 1.25, 1.6, … (IEC 61260) [Hz]."
    )
    rms_m_s2: list[float] = curve("R.m.s. acceleration in the band", "m/s²")


class QuarterCarRandomResponse(ApiModel):
    """Answer of ``POST /api/v1/quarter-car/random-response``."""

    body_acceleration_rms_m_s2: float = Field(description="R.m.s. body acceleration [m/s²].")
    weighted_body_acceleration_rms_m_s2: float = Field(
        description="ISO 2631-1 Wk-weighted r.m.s. body acceleration a_w [m/s²]."
    )
    suspension_travel_rms_m: float = Field(description="R.m.s. suspension travel [m].")
    dynamic_tire_load_rms_n: float = Field(description="R.m.s. dynamic tire load [N].")
    static_tire_load_n: float = Field(description="Static tire load (m_s + m_us) g [N].")
    dynamic_to_static_load_ratio: float = Field(description="Dynamic r.m.s. / static [-].")
    lift_off_probability: float = Field(
        description="P(dynamic load < −static load) for a Gaussian load [-]."
    )
    comfort: ComfortWords = Field(description="ISO 2631-1 Annex C words for a_w.")
    absorbed_power_w: float = Field(description="Absorbed power of the body acceleration [W].")
    third_octave: ThirdOctaveOut = Field(
        description="R.m.s. body acceleration per third-octave band."
    )
    psd: RandomPsdCurves | None = Field(
        default=None, description="Response PSDs when include_psd was true, else null."
    )
    ride_limiting_speed: RideLimitingSpeedOut | None = Field(
        default=None,
        description="Speed at which the absorbed power of the body acceleration reaches 6 W on "
        "this road, with where it lies relative to the searched 1–60 m/s; null when "
        "include_ride_limiting_speed was false.",
    )


class HalfCarRandomRequest(CarRequest, _RandomBase):
    """Body of ``POST /api/v1/half-car/random-response`` (rear input delayed by L/V)."""

    PRESET_MODEL = "half_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "road": {"kind": "iso8608", "road_class": "C"},
                    "speed_m_s": 20.0,
                    "seat_position_m": 0.0,
                }
            ]
        }
    )

    vehicle: HalfCarVehicle = Field(description="The half car.")
    seat_position_m: float = seat_position_field()


class AxleRandomOut(ApiModel):
    """Road holding of one axle."""

    suspension_travel_rms_m: float = Field(description="R.m.s. suspension travel [m].")
    dynamic_tire_load_rms_n: float = Field(description="R.m.s. dynamic tire load [N].")
    static_tire_load_n: float = Field(description="Static tire load [N].")
    dynamic_to_static_load_ratio: float = Field(description="Dynamic r.m.s. / static [-].")
    lift_off_probability: float = Field(description="P(dynamic < −static), Gaussian [-].")


class HalfCarRandomResponse(ApiModel):
    """Answer of ``POST /api/v1/half-car/random-response``."""

    seat_acceleration_rms_m_s2: float = Field(description="R.m.s. seat acceleration [m/s²].")
    weighted_seat_acceleration_rms_m_s2: float = Field(description="Wk-weighted a_w [m/s²].")
    pitch_acceleration_rms_rad_s2: float = Field(description="R.m.s. pitch acceleration [rad/s²].")
    front: AxleRandomOut = Field(description="Front axle.")
    rear: AxleRandomOut = Field(description="Rear axle.")
    comfort: ComfortWords = Field(description="ISO 2631-1 Annex C words for a_w.")
    absorbed_power_w: float = Field(description="Absorbed power at the seat [W].")
    third_octave: ThirdOctaveOut = Field(
        description="R.m.s. seat acceleration per third-octave band."
    )
    psd: HalfCarRandomPsdCurves | None = Field(
        default=None,
        description="Response PSDs when include_psd was true, else null: the seat acceleration "
        "(body_acceleration_psd), the front axle (suspension_travel_psd, "
        "dynamic_tire_load_psd) and the rear axle (rear_suspension_travel_psd, "
        "rear_dynamic_tire_load_psd).",
    )
    ride_limiting_speed: RideLimitingSpeedOut | None = Field(
        default=None,
        description="Speed at which the absorbed power at a seat at the CG reaches 6 W on this "
        "road (whatever seat_position_m), with where it lies relative to the searched 1–60 m/s; "
        "null when include_ride_limiting_speed was false.",
    )
