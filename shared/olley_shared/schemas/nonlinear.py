"""The nonlinear corner (damper curves, stops, motion ratio, tire lift-off) and the quarter
car's time simulation with it (``POST /api/v1/quarter-car/simulate``)."""

from __future__ import annotations

from typing import Self

from pydantic import ConfigDict, Field, model_validator

from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import ApiModel, quantity
from olley_shared.schemas.corner import DamperVelocityHistogram, NonlinearIn
from olley_shared.schemas.half_car import SignalExtremesOut, SimulationRun
from olley_shared.schemas.quarter_car import QuarterCarVehicle
from olley_shared.schemas.random_response import SpatialBand
from olley_shared.schemas.road import PsdModel
from olley_shared.vocabulary import MAX_MONTE_CARLO_SAMPLES


class QuarterCarNonlinearVehicle(QuarterCarVehicle):
    """The quarter car with its optional nonlinear corner."""

    nonlinear: NonlinearIn | None = Field(
        default=None,
        description="The corner's damper curve, stops, motion ratio and tire lift-off. Default "
        "null: today's linear car, integrated exactly.",
    )


class QuarterCarSimulationRequest(CarRequest, SimulationRun):
    """Body of ``POST /api/v1/quarter-car/simulate``: the quarter car over a road."""

    PRESET_MODEL = "quarter_car"

    vehicle: QuarterCarNonlinearVehicle = Field(description="The quarter car.")
    time_step_s: float = quantity(
        "Output time step (the nonlinear car's RK4 step, cut finer where a stop or the damper "
        "is stiff)",
        "s",
        default=0.001,
        gt=0.0,
        le=1.0,
    )


class QuarterCarSimulationResponse(ApiModel):
    """Answer of ``POST /api/v1/quarter-car/simulate``: time histories at t_k = k·time_step_s."""

    time_s: list[float] = Field(description="Time t [s].")
    distance_m: list[float] = Field(description="The wheel's position along the road [m].")
    road_m: list[float] = Field(description="The road under the wheel [m].")
    body_m: list[float] = Field(description="Body z_s [m], up positive.")
    wheel_m: list[float] = Field(description="Wheel z_u [m], up positive.")
    suspension_travel_m: list[float] = Field(description="x = z_s − z_u [m], extension +.")
    body_acceleration_m_s2: list[float] = Field(
        description="z̈_s from the equations of motion [m/s²]."
    )
    damper_velocity_m_s: list[float] = Field(
        description="At the damper, r ẋ [m/s], extension positive."
    )
    damper_force_n: list[float] = Field(
        description="At the damper [N], positive resisting extension."
    )
    bump_stop_force_n: list[float] = Field(description="At the stop [N], ≥ 0.")
    rebound_stop_force_n: list[float] = Field(description="At the stop [N], ≥ 0.")
    tire_force_n: list[float] = Field(
        description="Dynamic tire force [N], compression positive; −W while the wheel flies."
    )
    in_contact: list[bool] = Field(description="The total tire load W + F is positive.")
    static_tire_load_n: float = Field(description="W = (m_s + m_u) g [N].")
    airborne_time_s: float = Field(description="Samples airborne × time_step_s [s].")
    first_lift_off_time_s: float | None = Field(
        description="The first sample airborne [s]; null if the wheel never leaves the road."
    )
    bump_stop_contact_time_s: float = Field(description="Samples on the bump stop × step [s].")
    rebound_stop_contact_time_s: float = Field(
        description="Samples on the rebound stop × step [s]."
    )
    damper_energy_j: float = Field(description="∫ F v dt at the damper [J].")
    damper_velocity_histogram: DamperVelocityHistogram = Field(
        description="The damper velocity's histogram over the samples."
    )
    extremes: dict[str, SignalExtremesOut] = Field(
        description="Each signal's extremes (between the samples for the linear car, over the "
        "samples for the nonlinear one)."
    )
    sub_steps: int = Field(
        description="RK4 steps per sample for the nonlinear car; 0 for the linear car, "
        "integrated exactly."
    )


class QuarterCarMonteCarloRequest(CarRequest, SpatialBand):
    """Body of ``POST /api/v1/quarter-car/monte-carlo``: the quarter car over realizations of a
    road PSD."""

    PRESET_MODEL = "quarter_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "preset": "sedan",
                    "road": {"kind": "iso8608", "road_class": "C"},
                    "speed_m_s": 20.0,
                    "realizations": 8,
                    "length_m": 400.0,
                }
            ]
        }
    )

    vehicle: QuarterCarNonlinearVehicle = Field(description="The quarter car.")
    road: PsdModel = Field(description='The road\'s PSD model, chosen by "kind".')
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=100.0)
    realizations: int = Field(
        default=20,
        ge=1,
        le=1000,
        strict=True,
        description="Roads synthesised from the PSD, each with its own seed [-]; 1 to 1000. "
        f"realizations × length_m / (speed_m_s · time_step_s) ≤ {MAX_MONTE_CARLO_SAMPLES}.",
        json_schema_extra={"unit": "-"},
    )
    length_m: float = quantity("Length of each road", "m", default=1000.0, gt=0.0, le=1e5)
    time_step_s: float = quantity("Time step", "s", default=0.001, ge=1e-4, le=0.01)
    seed: int = Field(
        default=0,
        ge=0,
        le=2**63 - 1,
        strict=True,
        description="Seed of the roads [-]: the same seed gives the same roads and answer.",
        json_schema_extra={"unit": "-"},
    )

    @model_validator(mode="after")
    def _work(self) -> Self:
        samples = self.length_m / (self.speed_m_s * self.time_step_s)
        if samples < 10:
            raise ValueError(
                f"length_m / speed_m_s = {self.length_m / self.speed_m_s:g} s holds fewer than 10 "
                f"time steps of {self.time_step_s:g} s; lengthen the road"
            )
        if self.realizations * (samples + 1) > MAX_MONTE_CARLO_SAMPLES:
            raise ValueError(
                f"realizations × samples = {self.realizations} × {samples + 1:.0f} exceeds the "
                f"limit of {MAX_MONTE_CARLO_SAMPLES}; use fewer realizations, a shorter road or "
                "a longer time_step_s"
            )
        return self


class EstimateOut(ApiModel):
    """A figure's mean over the realizations and its 95 % confidence interval (Student's t)."""

    mean: float = Field(description="Mean over the realizations [the figure's unit].")
    ci95_low: float = Field(description="Lower end of the 95 % confidence interval.")
    ci95_high: float = Field(description="Upper end of the 95 % confidence interval.")


class MonteCarloMetrics(ApiModel):
    """The figures, each as its mean and 95 % confidence interval over the realizations."""

    body_acceleration_rms_m_s2: EstimateOut = Field(description="R.m.s. body acceleration.")
    weighted_body_acceleration_rms_m_s2: EstimateOut = Field(
        description="ISO 2631-1 Wk-weighted r.m.s. body acceleration a_w."
    )
    suspension_travel_rms_m: EstimateOut = Field(description="R.m.s. suspension travel.")
    dynamic_tire_load_rms_n: EstimateOut = Field(description="R.m.s. dynamic tire load.")
    airborne_fraction: EstimateOut = Field(description="Share of the time the wheel flies [-].")
    bump_stop_fraction: EstimateOut = Field(description="Share of the time on the bump stop [-].")


class QuarterCarMonteCarloResponse(ApiModel):
    """Answer of ``POST /api/v1/quarter-car/monte-carlo``."""

    method: str = Field(description='"Monte Carlo: N realisations".')
    realizations: int = Field(description="N, the roads driven.")
    metrics: MonteCarloMetrics = Field(
        description="Each figure's mean and 95 % confidence interval; time averages after a "
        "run-in of 2 s (a tenth of the run if shorter)."
    )
    per_realization: dict[str, list[float]] = Field(
        description="Each figure of every realization, by the metrics' names."
    )
    seeds: list[int] = Field(description="Each realization's road seed (from the request's seed).")
    sub_steps: int = Field(description="RK4 steps per time step.")
