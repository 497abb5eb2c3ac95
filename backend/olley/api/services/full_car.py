"""The full car: ``/full-car/modes``, ``/equivalents``, ``/frequency-response``,
``/random-response`` and ``/simulate``. Each answer has a ``*_of`` twin that takes the core's car,
which the report calls with the car it converted once."""

from __future__ import annotations

from typing import Any, cast

import numpy as np
from olley_shared.schemas.comfort import ComfortWords
from olley_shared.schemas.corner import corner_fields
from olley_shared.schemas.full_car import (
    CornerFigure,
    FullCarCorners,
    FullCarEquivalentsResponse,
    FullCarFrequencyRequest,
    FullCarFrequencyResponse,
    FullCarModeOut,
    FullCarModeShape,
    FullCarModesResponse,
    FullCarRandomRequest,
    FullCarRandomResponse,
    FullCarSimulationRequest,
    FullCarVehicleRequest,
)
from olley_shared.schemas.half_car import Axle, HalfCarVehicle
from olley_shared.schemas.pitch_bounce import OlleyRuleOut

from olley.api.services import convert
from olley.api.services.convert import FloatArray, finite
from olley.api.services.errors import InputError
from olley.api.services.half_car import check_samples
from olley.physics import full_car as core
from olley.physics.comfort import comfort_rating
from olley.physics.nonlinear.full_car import simulate_full_car_nonlinear
from olley.physics.nonlinear.half_car import CornerRun
from olley.physics.random_response import UndampedModeError
from olley.physics.roads import ImpulsiveStepError
from olley.physics.simulation import simulate_full_car


def modes(body: FullCarVehicleRequest) -> FullCarModesResponse:
    """``POST /full-car/modes``."""
    return modes_of(convert.full_car(body.vehicle))


def modes_of(car: core.FullCar) -> FullCarModesResponse:
    result = core.full_car_modes(car)
    front, rear = result.roll_stiffness_n_m_per_rad
    return FullCarModesResponse(
        modes=[
            FullCarModeOut(
                natural_frequency_hz=finite(m.natural_frequency_hz, "natural_frequency_hz"),
                damped_frequency_hz=convert.damped_frequency_hz(
                    m.natural_frequency_hz, m.damping_ratio
                ),
                damping_ratio=finite(m.damping_ratio, "damping_ratio"),
                undamped_frequency_hz=finite(m.undamped_frequency_hz, "undamped_frequency_hz"),
                name=m.name,
                shape=FullCarModeShape(
                    **{
                        name: finite(value, name)
                        for name, value in zip(core.STATE_NAMES, m.shape, strict=True)
                    }
                ),
            )
            for m in result.modes
        ],
        roll_frequency_hz=finite(result.roll_frequency_hz, "roll_frequency_hz"),
        front_roll_stiffness_n_m_per_rad=finite(front, "front roll stiffness"),
        rear_roll_stiffness_n_m_per_rad=finite(rear, "rear roll stiffness"),
        front_roll_stiffness_share=finite(result.front_roll_stiffness_share, "roll share"),
        olley_rules=[
            OlleyRuleOut(rule=rule.rule, passed=rule.passed, message=rule.message)
            for rule in result.olley_rules
        ],
    )


def equivalents(body: FullCarVehicleRequest) -> FullCarEquivalentsResponse:
    """``POST /full-car/equivalents``."""
    result = core.full_car_equivalents(convert.full_car(body.vehicle))
    half = result.half_car

    def axle(a: object) -> Axle:
        return Axle(**{k: getattr(a, k) for k in Axle.model_fields})

    corners = [convert.quarter_car_vehicle(c) for c in result.corners]
    return FullCarEquivalentsResponse(
        half_car=HalfCarVehicle(
            sprung_mass_kg=half.sprung_mass_kg,
            pitch_radius_of_gyration_m=half.pitch_radius_of_gyration_m,
            front_axle_to_cg_m=half.front_axle_to_cg_m,
            rear_axle_to_cg_m=half.rear_axle_to_cg_m,
            front=axle(half.front),
            rear=axle(half.rear),
        ),
        corners=FullCarCorners(**dict(zip(core.CORNERS, corners, strict=True))),
    )


def frequency_response(body: FullCarFrequencyRequest) -> FullCarFrequencyResponse:
    """``POST /full-car/frequency-response``."""
    return frequency_response_of(convert.full_car(body.vehicle), body)


_BODY_CURVES: tuple[tuple[str, str, str], ...] = (
    ("bounce_transmissibility", "bounce_phase_deg", "bounce"),
    ("pitch_rad_per_m", "pitch_phase_deg", "pitch"),
    ("roll_rad_per_m", "roll_phase_deg", "roll"),
    ("seat_acceleration_m_s2_per_m", "seat_acceleration_phase_deg", "seat_acceleration"),
)
"""The full car's body curves: (magnitude name, phase name, attribute of the core's result)."""
_CORNER_CURVES = (
    *(f"{corner}_suspension_travel_m_per_m" for corner in core.CORNERS),
    *(f"{corner}_dynamic_tire_load_n_per_m" for corner in core.CORNERS),
)
"""The corner curves (magnitudes only): the travels, then the dynamic tire loads."""


def _corner_magnitudes(r: core.FullCarResponse) -> FloatArray:
    stacked = np.concatenate([r.suspension_travel, r.dynamic_tire_load])
    return np.asarray(np.abs(stacked), dtype=np.float64)


def frequency_response_of(
    car: core.FullCar, body: FullCarFrequencyRequest
) -> FullCarFrequencyResponse:
    grid, seat = convert.grid(body), (body.seat_x_m, body.seat_y_m)
    r = core.full_car_response(car, body.speed_m_s, grid, body.inputs, seat)
    curves = [*(name for _, _, name in _BODY_CURVES), "suspension_travel", "dynamic_tire_load"]
    magnitudes = core.full_car_magnitudes(car, body.speed_m_s, body.inputs, seat, curves)
    corners = _corner_magnitudes(r)
    # A symmetric car's roll on one road, and its bounce, pitch and centred seat on opposite
    # roads, vanish: below 1e-9 of the travels (per metre of road; ω² more for the seat) a
    # curve is rounding noise, without peaks.
    travel = 1e-9 * float(np.max(corners[:4]))
    omega = 2.0 * np.pi * float(grid[-1])
    zero_below = [travel, travel, travel, travel * omega**2, *[0.0] * len(_CORNER_CURVES)]
    return FullCarFrequencyResponse(
        frequency_hz=convert.finite_list(r.frequency_hz, "frequency_hz"),
        speed_m_s=body.speed_m_s,
        inputs=body.inputs,
        **convert.complex_curves(convert.table_curves(_BODY_CURVES, r)),
        **{name: convert.finite_list(corners[i], name) for i, name in enumerate(_CORNER_CURVES)},
        peaks=convert.peaks_out(
            [*(name for name, _, _ in _BODY_CURVES), *_CORNER_CURVES],
            magnitudes,
            grid,
            zero_below,
        ),
    )


def random_response(body: FullCarRandomRequest) -> FullCarRandomResponse:
    """``POST /full-car/random-response``."""
    return random_response_of(convert.full_car(body.vehicle), body)


def random_response_of(car: core.FullCar, body: FullCarRandomRequest) -> FullCarRandomResponse:
    try:
        r = core.full_car_random_response(
            car,
            convert.psd_model(body.road),
            body.speed_m_s,
            body.coherence,
            (body.seat_x_m, body.seat_y_m),
            (body.n_min_cycles_per_m, body.n_max_cycles_per_m),
        )
    except UndampedModeError as error:
        raise InputError(("body", "vehicle", "front", "damping_n_s_per_m"), str(error)) from None
    except core.IsotropicRoadError as error:
        raise InputError(("body", "coherence"), str(error)) from None

    def corners(values: tuple[float, float, float, float], name: str) -> CornerFigure:
        return CornerFigure(
            **{c: finite(v, name) for c, v in zip(core.CORNERS, values, strict=True)}
        )

    weighted = finite(r.weighted_seat_acceleration_rms_m_s2, "weighted_seat_acceleration")
    return FullCarRandomResponse(
        seat_acceleration_rms_m_s2=finite(r.seat_acceleration_rms_m_s2, "seat_acceleration"),
        weighted_seat_acceleration_rms_m_s2=weighted,
        comfort=cast(ComfortWords, comfort_rating(weighted)),
        pitch_acceleration_rms_rad_s2=finite(r.pitch_acceleration_rms_rad_s2, "pitch"),
        roll_acceleration_rms_rad_s2=finite(r.roll_acceleration_rms_rad_s2, "roll"),
        absorbed_power_w=finite(r.absorbed_power_w, "absorbed_power_w"),
        suspension_travel_rms_m=corners(r.suspension_travel_rms_m, "suspension_travel"),
        dynamic_tire_load_rms_n=corners(r.dynamic_tire_load_rms_n, "dynamic_tire_load"),
        static_tire_load_n=corners(r.static_tire_load_n, "static_tire_load"),
        dynamic_to_static_load_ratio=corners(r.dynamic_to_static_load_ratio, "load ratio"),
        lift_off_probability=corners(r.lift_off_probability, "lift_off_probability"),
    )


def simulate(body: FullCarSimulationRequest, max_samples: int) -> dict[str, Any]:
    """``POST /full-car/simulate``, within this server's sample cap."""
    check_samples(body.duration_s, body.time_step_s, max_samples, ("body", "duration_s"))
    return simulate_of(convert.full_car(body.vehicle), body)


def seat_of(body: FullCarSimulationRequest) -> tuple[float, float] | None:
    """The simulated seat (x, y): None when neither coordinate is given, a missing one 0."""
    if body.seat_x_m is None and body.seat_y_m is None:
        return None
    return (body.seat_x_m or 0.0, body.seat_y_m or 0.0)


def simulate_of(car: core.FullCar, body: FullCarSimulationRequest) -> dict[str, Any]:
    """A dict by the response model's fields (the signals' lists are many; built once, not
    validated twice)."""
    blocks = {
        name: None
        if axle.nonlinear is None
        else convert.nonlinear(axle.nonlinear, ("body", "vehicle", name, "nonlinear"))
        for name, axle in (("front", body.vehicle.front), ("rear", body.vehicle.rear))
    }
    road = convert.road(body.road)
    right = None if body.right_road is None else convert.road(body.right_road)
    corners: dict[str, CornerRun] = {}
    try:
        if any(block is not None for block in blocks.values()):
            r, corners = simulate_full_car_nonlinear(
                car, road, body.speed_m_s, body.duration_s, body.tracks, body.time_step_s,
                body.start_distance_m, right, seat_of(body), blocks["front"], blocks["rear"],
            )  # fmt: skip
        else:
            r = simulate_full_car(
                car, road, body.speed_m_s, body.duration_s, body.tracks, body.time_step_s,
                body.start_distance_m, right, seat_of(body),
            )  # fmt: skip
    except ImpulsiveStepError as error:
        raise InputError(("body", "road", "rise_length_m"), str(error)) from None
    out: dict[str, Any] = {
        name: convert.finite_list(getattr(r, name), name)
        for name in ("time_s", "front_distance_m", "road_front_m", "road_rear_m")
    }
    out.update({name: convert.finite_list(v, name) for name, v in r.signals.items()})
    out.setdefault("seat_acceleration_m_s2", None)
    out.update({f"{c}_lift_off": r.lift_off[c].tolist() for c in core.CORNERS})
    out["tracks"] = r.tracks
    out["static_tire_load_n"] = dict(zip(core.CORNERS, r.static_loads_n, strict=True))
    out["lift_off_time_s"] = {
        c: convert.optional_finite(r.lift_off_time_s[c]) for c in core.CORNERS
    }
    out["extremes"] = {
        name: {
            "minimum": finite(e.minimum, name),
            "maximum": finite(e.maximum, name),
            "time_of_minimum_s": finite(e.time_of_minimum_s, name),
            "time_of_maximum_s": finite(e.time_of_maximum_s, name),
        }
        for name, e in r.extremes.items()
    }
    for corner in core.CORNERS:
        fields = convert.corner_answer(corners[corner]) if corners else dict.fromkeys(_CORNER_KEYS)
        out.update({f"{corner}_{key}": value for key, value in fields.items()})
    out["sub_steps"] = next(iter(corners.values())).sub_steps if corners else 0
    return out


_CORNER_KEYS = tuple(corner_fields(""))
"""The per-corner answer fields, without the corner's prefix."""
