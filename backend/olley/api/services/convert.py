"""Conversions between the shared schemas and the physics core, at the edge of the API.

Requests -> core inputs (frozen dataclasses, frequency grids); core results -> response models.
Every number leaving the API passes :func:`finite_list` or :func:`finite`: a non-finite result
(only reachable with extreme inputs that overflow a float) is refused with a ``ValueError``,
which the API answers 422, so no response ever carries NaN or Infinity. An undefined value the
core reports as ``None`` stays ``null``.

Curve models are built with ``model_construct``: their numbers come from the core, have just been
checked finite here, and validating some thousands of floats again would cost more than the
physics (see ``benchmarks/bench_api.py``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.schemas.common import FrequencyGrid, PeakOut
from olley_shared.schemas.corner import (
    DigressiveDamperIn,
    NonlinearIn,
    PresetDamperIn,
    TableDamperIn,
)
from olley_shared.schemas.full_car import FullCarAxle, FullCarVehicle
from olley_shared.schemas.half_car import (
    Axle,
    BumpRoad,
    HalfCarEquivalentsResponse,
    HalfCarFrequencyResponse,
    HalfCarModeOut,
    HalfCarModeShape,
    HalfCarModesResponse,
    HalfCarSimulationResponse,
    HalfCarVehicle,
    PotholeRoad,
    RandomRoad,
    RoadInput,
    SamplesRoad,
    SignalExtremesOut,
    SimulationExtremes,
    SineRoad,
    StepRoad,
)
from olley_shared.schemas.pitch_bounce import (
    OlleyRuleOut,
    PitchBounceModeOut,
    PitchBounceModesResponse,
    PitchBounceVehicle,
)
from olley_shared.schemas.quarter_car import (
    ModeOut,
    QuarterCarFrequencyResponse,
    QuarterCarModesResponse,
    QuarterCarParameterStudyResponse,
    QuarterCarStudyItem,
    QuarterCarVehicle,
)
from olley_shared.schemas.road import Iso8608Model, PsdModel
from olley_shared.schemas.wheelbase import WheelbaseFilterResponse
from olley_shared.vocabulary import QuarterCarParameter
from pydantic import BaseModel

from olley.api.services.errors import InputError
from olley.physics import full_car as core_full_car
from olley.physics import half_car as core_half_car
from olley.physics import nonlinear as core_nonlinear
from olley.physics import pitch_bounce as core_pitch_bounce
from olley.physics import quarter_car as core_quarter_car
from olley.physics import road_psd as core_road_psd
from olley.physics import roads as core_roads
from olley.physics.grid import frequency_grid
from olley.physics.nonlinear.half_car import CornerRun
from olley.physics.olley_rules import OlleyRule, RideFrequencyBalance
from olley.physics.peaks import curve_peaks
from olley.physics.simulation import HalfCarSimulation
from olley.physics.wheelbase import WheelbaseFilter
from olley.vehicles import damper_preset

FloatArray = NDArray[np.float64]

# --- checks ---------------------------------------------------------------------------------


VehicleSchema = TypeVar("VehicleSchema", bound=BaseModel)


def finite(value: float, name: str) -> float:
    """``value`` as a float; ValueError (-> 422) if it is not finite."""
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(
            f"{name}: the result is not finite for these inputs (a float overflowed); "
            "use less extreme values"
        )
    return number


def damped_frequency_hz(natural_frequency_hz: float, damping_ratio: float) -> float:
    """Im(λ)/2π of an eigenvalue λ given |λ|/2π and ζ = −Re λ/|λ|: |λ|/2π·√(1 − ζ²), 0 for an
    overdamped (real) mode (Wong §7.2, the damped natural frequency ω_n√(1 − ζ²))."""
    if damping_ratio >= 1.0:
        return 0.0
    return finite(natural_frequency_hz * math.sqrt(1.0 - damping_ratio**2), "damped_frequency_hz")


def optional_finite(value: float | None) -> float | None:
    """``None`` for an undefined or non-finite value, else the float."""
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def finite_list(values: ArrayLike, name: str) -> list[float]:
    """A real array as a list of floats; ValueError (-> 422) if any is not finite."""
    array = np.asarray(values, dtype=np.float64)
    if not np.isfinite(array).all():
        raise ValueError(
            f"{name}: the result is not finite for these inputs (a float overflowed); "
            "use less extreme values"
        )
    result: list[float] = array.tolist()
    return result


def magnitude_phase(values: ArrayLike, name: str) -> tuple[list[float], list[float]]:
    """Magnitude and unwrapped phase [deg] of a complex response, both checked finite."""
    curves = complex_curves([(name, f"{name}_phase_deg", values)])
    return curves[name], curves[f"{name}_phase_deg"]


def complex_curves(
    curves: Sequence[tuple[str, str, ArrayLike]],
) -> dict[str, list[float]]:
    """Magnitudes and unwrapped phases [deg] of several complex responses of one grid.

    Parameters
    ----------
    curves : sequence of (magnitude_name, phase_name, values)
        Each complex response, ordered by increasing frequency.

    Returns
    -------
    dict
        ``{magnitude_name: |H|, phase_name: unwrap(arg H) in degrees}`` as lists of floats.

    Notes
    -----
    The same as :func:`olley.physics.quarter_car.magnitude_and_phase` per curve (|H| and
    ``numpy.unwrap(numpy.angle(H))``), done on all curves stacked into one array: numpy's
    ``unwrap`` costs ~50 µs per call whatever the length, more than the physics of a 400-point
    quarter car, so one call for all curves keeps the route fast.
    """
    stacked = np.stack([np.asarray(values, dtype=np.complex128) for _, _, values in curves])
    magnitude = np.abs(stacked)
    phase_deg = np.degrees(np.unwrap(np.angle(stacked), axis=-1))
    if not (np.isfinite(magnitude).all() and np.isfinite(phase_deg).all()):
        bad = [m for i, (m, _, _) in enumerate(curves) if not np.isfinite(magnitude[i]).all()]
        raise ValueError(
            f"{', '.join(bad) or 'phase'}: the result is not finite for these inputs "
            "(a float overflowed); use less extreme values"
        )
    magnitudes: list[list[float]] = magnitude.tolist()
    phases: list[list[float]] = phase_deg.tolist()
    out: dict[str, list[float]] = {}
    for index, (magnitude_name, phase_name, _) in enumerate(curves):
        out[magnitude_name] = magnitudes[index]
        out[phase_name] = phases[index]
    return out


# --- requests -> core -----------------------------------------------------------------------


def grid(request: FrequencyGrid) -> NDArray[np.float64]:
    """The request's frequency grid [Hz] (exact end points)."""
    return frequency_grid(request.f_min_hz, request.f_max_hz, request.points, request.spacing)


def quarter_car(vehicle: QuarterCarVehicle) -> core_quarter_car.QuarterCar:
    """The core's quarter car of the schema's."""
    return core_quarter_car.QuarterCar(
        **vehicle.model_dump(include=set(QuarterCarVehicle.model_fields))
    )


def nonlinear(block: NonlinearIn, loc: tuple[str | int, ...]) -> core_nonlinear.Nonlinear:
    """The core's nonlinear corner of the schema's (a damper preset resolved by its key); an
    InputError at ``loc`` (the block's place in the request) for a key that names none."""
    damper: core_nonlinear.Damper | None = None
    if isinstance(block.damper, TableDamperIn):
        damper = core_nonlinear.TableDamper(
            tuple(block.damper.velocity_m_s), tuple(block.damper.force_n)
        )
    elif isinstance(block.damper, DigressiveDamperIn):
        low_c, high_c = block.damper.compression_n_s_per_m
        low_r, high_r = block.damper.rebound_n_s_per_m
        damper = core_nonlinear.DigressiveDamper(
            (low_c, high_c),
            (low_r, high_r),
            block.damper.compression_knee_m_s,
            block.damper.rebound_knee_m_s,
        )
    elif isinstance(block.damper, PresetDamperIn):
        try:
            damper = damper_preset(block.damper.key).damper
        except ValueError as error:
            raise InputError((*loc, "damper", "key"), str(error)) from None
    bump, rebound = block.bump_stop, block.rebound_stop
    return core_nonlinear.Nonlinear(
        motion_ratio=block.motion_ratio,
        damper=damper,
        bump_stop=None
        if bump is None
        else core_nonlinear.BumpStop(bump.gap_m, bump.rate_n_per_m, bump.cubic_rate_n_per_m3),
        rebound_stop=None
        if rebound is None
        else core_nonlinear.ReboundStop(rebound.gap_m, rebound.rate_n_per_m),
        tire_lift_off=block.tire_lift_off,
    )


def pitch_bounce_vehicle(vehicle: PitchBounceVehicle) -> core_pitch_bounce.PitchBounceVehicle:
    """The core's pitch-bounce vehicle (``roll_frequency_hz`` and other extras left out)."""
    return core_pitch_bounce.PitchBounceVehicle(
        **vehicle.model_dump(include=set(PitchBounceVehicle.model_fields))
    )


def half_car(vehicle: HalfCarVehicle) -> core_half_car.HalfCar:
    """The core's half car of the schema's."""
    return core_half_car.HalfCar(
        sprung_mass_kg=vehicle.sprung_mass_kg,
        pitch_radius_of_gyration_m=vehicle.pitch_radius_of_gyration_m,
        front_axle_to_cg_m=vehicle.front_axle_to_cg_m,
        rear_axle_to_cg_m=vehicle.rear_axle_to_cg_m,
        front=core_half_car.Axle(**vehicle.front.model_dump(include=_AXLE_FIELDS)),
        rear=core_half_car.Axle(**vehicle.rear.model_dump(include=_AXLE_FIELDS)),
    )


_AXLE_FIELDS = set(Axle.model_fields)
_FULL_AXLE_FIELDS = set(FullCarAxle.model_fields)
"""The linear axle's fields (a nonlinear axle's block is converted by :func:`nonlinear`)."""


def full_car(vehicle: FullCarVehicle) -> core_full_car.FullCar:
    """The core's full car of the schema's."""
    return core_full_car.FullCar(
        sprung_mass_kg=vehicle.sprung_mass_kg,
        pitch_radius_of_gyration_m=vehicle.pitch_radius_of_gyration_m,
        roll_radius_of_gyration_m=vehicle.roll_radius_of_gyration_m,
        front_axle_to_cg_m=vehicle.front_axle_to_cg_m,
        rear_axle_to_cg_m=vehicle.rear_axle_to_cg_m,
        front_track_m=vehicle.front_track_m,
        rear_track_m=vehicle.rear_track_m,
        front=core_full_car.FullCarAxle(**vehicle.front.model_dump(include=_FULL_AXLE_FIELDS)),
        rear=core_full_car.FullCarAxle(**vehicle.rear.model_dump(include=_FULL_AXLE_FIELDS)),
    )


def psd_model(model: PsdModel) -> core_road_psd.RoadPsd:
    """The core's PSD model of the schema's (chosen by ``kind``)."""
    if isinstance(model, Iso8608Model):
        return core_road_psd.iso8608_psd(model.road_class)
    return core_road_psd.RoadPsd(
        g_m3=model.g_m3,
        n0_cycles_per_m=model.n0_cycles_per_m,
        p1=model.p1,
        p2=model.p2,
        cutoff_cycles_per_m=model.cutoff_cycles_per_m,
    )


def road(road_input: RoadInput) -> core_roads.Road:
    """The core's road of the schema's road input (chosen by ``kind``)."""
    if isinstance(road_input, BumpRoad):
        return core_roads.CosineBump(road_input.height_m, road_input.length_m, road_input.start_m)
    if isinstance(road_input, PotholeRoad):
        return core_roads.Pothole(road_input.depth_m, road_input.length_m, road_input.start_m)
    if isinstance(road_input, StepRoad):
        return core_roads.Step(road_input.height_m, road_input.start_m, road_input.rise_length_m)
    if isinstance(road_input, SineRoad):
        return core_roads.Sine(road_input.amplitude_m, road_input.wavelength_m)
    if isinstance(road_input, SamplesRoad):
        return core_roads.SampledProfile(road_input.distance_m, road_input.elevation_m)
    if isinstance(road_input, RandomRoad):
        if road_input.psd is not None:
            psd = psd_model(road_input.psd)
        elif road_input.road_class is not None:
            psd = core_road_psd.iso8608_psd(road_input.road_class)
        else:  # the schema refuses it
            raise ValueError("a random road needs road_class or psd")
        return core_road_psd.random_sampled_profile(
            psd,
            road_input.length_m,
            road_input.step_m,
            road_input.seed,
            road_input.start_m,
        )
    raise ValueError(f"unknown road kind {road_input!r}")


# --- core -> responses ----------------------------------------------------------------------


def vehicle_out(schema: type[VehicleSchema], car: object) -> VehicleSchema:
    """The schema's vehicle of the core's, field by field (the core's dataclasses name their
    fields as the schemas do), every number checked finite, nested axles alike."""
    values: dict[str, Any] = {}
    for name, field in schema.model_fields.items():
        value = getattr(car, name)
        nested = field.annotation
        if isinstance(nested, type) and issubclass(nested, BaseModel):
            values[name] = vehicle_out(nested, value)
        else:
            values[name] = finite(value, name)
    return schema(**values)


def quarter_car_vehicle(car: core_quarter_car.QuarterCar) -> QuarterCarVehicle:
    """The schema's quarter car of the core's."""
    return vehicle_out(QuarterCarVehicle, car)


def pitch_bounce_vehicle_out(vehicle: core_pitch_bounce.PitchBounceVehicle) -> PitchBounceVehicle:
    """The schema's pitch-bounce vehicle of the core's."""
    return vehicle_out(PitchBounceVehicle, vehicle)


def half_car_vehicle(car: core_half_car.HalfCar) -> HalfCarVehicle:
    """The schema's half car of the core's (axle totals)."""
    return vehicle_out(HalfCarVehicle, car)


def full_car_vehicle(car: core_full_car.FullCar) -> FullCarVehicle:
    """The schema's full car of the core's (per-wheel axles)."""
    return vehicle_out(FullCarVehicle, car)


def half_car_equivalents(result: core_half_car.HalfCarEquivalents) -> HalfCarEquivalentsResponse:
    """Response of ``/half-car/equivalents``."""
    return HalfCarEquivalentsResponse(
        front_quarter_car=quarter_car_vehicle(result.front_quarter_car),
        rear_quarter_car=quarter_car_vehicle(result.rear_quarter_car),
        pitch_bounce=pitch_bounce_vehicle_out(result.pitch_bounce),
    )


def quarter_car_modes(result: core_quarter_car.QuarterCarModes) -> QuarterCarModesResponse:
    """Response of ``/quarter-car/modes``."""
    return QuarterCarModesResponse(
        body_frequency_hz=finite(result.body_frequency_hz, "body_frequency_hz"),
        wheel_hop_frequency_hz=finite(result.wheel_hop_frequency_hz, "wheel_hop_frequency_hz"),
        body_frequency_approx_hz=finite(
            result.body_frequency_approx_hz, "body_frequency_approx_hz"
        ),
        wheel_hop_frequency_approx_hz=finite(
            result.wheel_hop_frequency_approx_hz, "wheel_hop_frequency_approx_hz"
        ),
        modes=[
            ModeOut(
                natural_frequency_hz=finite(mode.natural_frequency_hz, "natural_frequency_hz"),
                damped_frequency_hz=damped_frequency_hz(
                    mode.natural_frequency_hz, mode.damping_ratio
                ),
                damping_ratio=finite(mode.damping_ratio, "damping_ratio"),
            )
            for mode in result.modes
        ],
    )


Peaks = dict[str, list[PeakOut]]
"""The ``peaks`` of an answer: each magnitude curve's maxima."""


def peaks_out(
    names: Sequence[str],
    magnitudes: Callable[[FloatArray], FloatArray],
    frequency_hz: ArrayLike,
    zero_below: ArrayLike = 0.0,
) -> Peaks:
    """The ``peaks`` of the curves ``names``: :func:`olley.physics.peaks.curve_peaks` of the
    model's magnitudes (one row per name) over the grid's range."""
    found = curve_peaks(magnitudes, frequency_hz, zero_below)
    return {
        name: [
            PeakOut.model_construct(
                frequency_hz=finite(peak.frequency_hz, name), value=finite(peak.value, name)
            )
            for peak in peaks
        ]
        for name, peaks in zip(names, found, strict=True)
    }


QUARTER_CAR_CURVES: tuple[tuple[str, str, str], ...] = (
    ("body_transmissibility", "body_transmissibility_phase_deg", "body"),
    ("wheel_transmissibility", "wheel_transmissibility_phase_deg", "wheel"),
    ("suspension_travel_m_per_m", "suspension_travel_phase_deg", "suspension_travel"),
    ("tire_deflection_m_per_m", "tire_deflection_phase_deg", "tire_deflection"),
    ("body_acceleration_m_s2_per_m", "body_acceleration_phase_deg", "body_acceleration"),
    ("dynamic_tire_load_n_per_m", "dynamic_tire_load_phase_deg", "dynamic_tire_load"),
)
"""The quarter car's answer curves: (magnitude name, phase name, attribute of the core's
:class:`~olley.physics.quarter_car.QuarterCarResponse`)."""

HALF_CAR_CURVES: tuple[tuple[str, str, str], ...] = (
    ("bounce_transmissibility", "bounce_phase_deg", "bounce"),
    ("pitch_rad_per_m", "pitch_phase_deg", "pitch"),
    ("seat_acceleration_m_s2_per_m", "seat_acceleration_phase_deg", "seat_acceleration"),
    ("front_wheel_transmissibility", "front_wheel_phase_deg", "front_wheel"),
    ("rear_wheel_transmissibility", "rear_wheel_phase_deg", "rear_wheel"),
    (
        "front_suspension_travel_m_per_m",
        "front_suspension_travel_phase_deg",
        "front_suspension_travel",
    ),
    (
        "rear_suspension_travel_m_per_m",
        "rear_suspension_travel_phase_deg",
        "rear_suspension_travel",
    ),
    (
        "front_dynamic_tire_load_n_per_m",
        "front_dynamic_tire_load_phase_deg",
        "front_dynamic_tire_load",
    ),
    (
        "rear_dynamic_tire_load_n_per_m",
        "rear_dynamic_tire_load_phase_deg",
        "rear_dynamic_tire_load",
    ),
)
"""The half car's answer curves: (magnitude name, phase name, attribute of the core's
:class:`~olley.physics.half_car.HalfCarResponse`)."""


def table_curves(
    table: Sequence[tuple[str, str, str]], result: object
) -> list[tuple[str, str, ArrayLike]]:
    """The (magnitude name, phase name, complex values) of :func:`complex_curves` for a table
    of curves and the core's result that holds them."""
    return [(magnitude, phase, getattr(result, name)) for magnitude, phase, name in table]


def _quarter_car_curves(result: core_quarter_car.QuarterCarResponse) -> dict[str, Any]:
    curves: dict[str, Any] = {"frequency_hz": finite_list(result.frequency_hz, "frequency_hz")}
    curves |= complex_curves(table_curves(QUARTER_CAR_CURVES, result))
    return curves


def quarter_car_curves(
    result: core_quarter_car.QuarterCarResponse, peaks: Peaks
) -> QuarterCarFrequencyResponse:
    """Response of ``/quarter-car/frequency-response``: magnitudes and phases [deg], and peaks."""
    return QuarterCarFrequencyResponse.model_construct(**_quarter_car_curves(result), peaks=peaks)


def quarter_car_study(
    parameter: QuarterCarParameter,
    values: Sequence[float],
    results: Sequence[core_quarter_car.QuarterCarResponse],
    peaks: Sequence[Peaks],
) -> QuarterCarParameterStudyResponse:
    """Response of ``/quarter-car/parameter-study``: one set of curves per value."""
    items = [
        QuarterCarStudyItem.model_construct(
            value=float(value), **_quarter_car_curves(result), peaks=found
        )
        for value, result, found in zip(values, results, peaks, strict=True)
    ]
    return QuarterCarParameterStudyResponse.model_construct(
        parameter=parameter,
        values=[float(v) for v in values],
        frequency_hz=items[0].frequency_hz if items else [],
        responses=items,
    )


def pitch_bounce_modes(
    result: core_pitch_bounce.PitchBounceModes,
    rules: Sequence[OlleyRule],
    balance: RideFrequencyBalance,
) -> PitchBounceModesResponse:
    """Response of ``/pitch-bounce/modes``: coefficients, modes, Olley's rules and the numbers of
    rule 1."""
    return PitchBounceModesResponse(
        d1_per_s2=finite(result.d1_per_s2, "d1_per_s2"),
        d2_m_per_s2=finite(result.d2_m_per_s2, "d2_m_per_s2"),
        d3_per_s2=finite(result.d3_per_s2, "d3_per_s2"),
        uncoupled_bounce_frequency_hz=finite(
            result.uncoupled_bounce_frequency_hz, "uncoupled_bounce_frequency_hz"
        ),
        uncoupled_pitch_frequency_hz=finite(
            result.uncoupled_pitch_frequency_hz, "uncoupled_pitch_frequency_hz"
        ),
        modes=[
            PitchBounceModeOut(
                frequency_hz=finite(mode.frequency_hz, "frequency_hz"),
                oscillation_centre_m=optional_finite(mode.oscillation_centre_m),
                character=mode.character,
            )
            for mode in result.modes
        ],
        olley=[
            OlleyRuleOut(rule=rule.rule, passed=rule.passed, message=rule.message) for rule in rules
        ],
        front_ride_frequency_hz=finite(balance.front_ride_frequency_hz, "front_ride_frequency"),
        rear_ride_frequency_hz=finite(balance.rear_ride_frequency_hz, "rear_ride_frequency"),
        rear_to_front_ride_frequency_ratio=finite(
            balance.rear_to_front_ride_frequency_ratio, "ride frequency ratio"
        ),
        stiffness_centre_behind_cg_m=finite(
            balance.stiffness_centre_behind_cg_m, "stiffness centre"
        ),
        stiffness_centre_behind_cg_fraction=finite(
            balance.stiffness_centre_behind_cg_fraction, "stiffness centre fraction"
        ),
    )


def wheelbase(result: WheelbaseFilter, peaks: Peaks) -> WheelbaseFilterResponse:
    """Response of ``/wheelbase-filter``."""
    return WheelbaseFilterResponse.model_construct(
        peaks=peaks,
        frequency_hz=finite_list(result.frequency_hz, "frequency_hz"),
        wavelength_m=finite_list(result.wavelength_m, "wavelength_m"),
        bounce_gain=finite_list(result.bounce_gain, "bounce_gain"),
        pitch_gain=finite_list(result.pitch_gain, "pitch_gain"),
        bounce_only_wavelengths_m=finite_list(
            result.bounce_only_wavelengths_m, "bounce_only_wavelengths_m"
        ),
        pitch_only_wavelengths_m=finite_list(
            result.pitch_only_wavelengths_m, "pitch_only_wavelengths_m"
        ),
    )


def half_car_modes(result: core_half_car.HalfCarModes) -> HalfCarModesResponse:
    """Response of ``/half-car/modes``."""
    modes = []
    for mode in result.modes:
        bounce, pitch, front, rear = (finite(v, "shape") for v in mode.shape)
        modes.append(
            HalfCarModeOut(
                natural_frequency_hz=finite(mode.natural_frequency_hz, "natural_frequency_hz"),
                damped_frequency_hz=damped_frequency_hz(
                    mode.natural_frequency_hz, mode.damping_ratio
                ),
                damping_ratio=finite(mode.damping_ratio, "damping_ratio"),
                undamped_frequency_hz=finite(mode.undamped_frequency_hz, "undamped_frequency_hz"),
                shape=HalfCarModeShape(
                    bounce_m=bounce, pitch_rad=pitch, front_wheel_m=front, rear_wheel_m=rear
                ),
                character=mode.character,
                oscillation_centre_m=optional_finite(mode.oscillation_centre_m),
            )
        )
    return HalfCarModesResponse(modes=modes)


def half_car_curves(
    result: core_half_car.HalfCarResponse, speed_m_s: float, peaks: Peaks
) -> HalfCarFrequencyResponse:
    """Response of ``/half-car/frequency-response``: magnitudes and phases [deg], and peaks."""
    curves: dict[str, Any] = {
        "frequency_hz": finite_list(result.frequency_hz, "frequency_hz"),
        "speed_m_s": float(speed_m_s),
        "seat_position_m": float(result.seat_position_m),
        "peaks": peaks,
    }
    curves |= complex_curves(table_curves(HALF_CAR_CURVES, result))
    return HalfCarFrequencyResponse.model_construct(**curves)


def half_car_simulation(
    result: HalfCarSimulation, excitation_frequency_hz: float | None
) -> HalfCarSimulationResponse:
    """Response of ``/half-car/simulate``."""
    curves: dict[str, Any] = {
        name: finite_list(getattr(result, name), name)
        for name in (
            "time_s",
            "front_distance_m",
            "road_front_m",
            "road_rear_m",
            "bounce_m",
            "pitch_rad",
            "front_wheel_m",
            "rear_wheel_m",
            "front_suspension_travel_m",
            "rear_suspension_travel_m",
            "front_tire_force_n",
            "rear_tire_force_n",
            "body_acceleration_m_s2",
            "front_body_acceleration_m_s2",
            "rear_body_acceleration_m_s2",
        )
    }
    seat = result.seat_acceleration_m_s2
    return HalfCarSimulationResponse.model_construct(
        **curves,
        seat_acceleration_m_s2=None if seat is None else finite_list(seat, "seat_acceleration"),
        front_static_load_n=finite(result.front_static_load_n, "front_static_load_n"),
        rear_static_load_n=finite(result.rear_static_load_n, "rear_static_load_n"),
        front_lift_off=np.asarray(result.front_lift_off, dtype=bool).tolist(),
        rear_lift_off=np.asarray(result.rear_lift_off, dtype=bool).tolist(),
        front_lift_off_time_s=optional_finite(result.front_lift_off_time_s),
        rear_lift_off_time_s=optional_finite(result.rear_lift_off_time_s),
        extremes=SimulationExtremes.model_construct(
            None,
            **{
                name: SignalExtremesOut.model_construct(
                    minimum=finite(e.minimum, name),
                    maximum=finite(e.maximum, name),
                    time_of_minimum_s=finite(e.time_of_minimum_s, name),
                    time_of_maximum_s=finite(e.time_of_maximum_s, name),
                )
                for name, e in result.extremes.items()
            },
        ),
        excitation_frequency_hz=optional_finite(excitation_frequency_hz),
    )


def corner_answer(run: CornerRun) -> dict[str, Any]:
    """A nonlinear corner's answer fields, without the corner's prefix, as plain data (every
    number finite)."""
    r = run.readouts
    return {
        "damper_velocity_m_s": finite_list(run.damper_velocity_m_s, "damper_velocity_m_s"),
        "damper_force_n": finite_list(run.damper_force_n, "damper_force_n"),
        "bump_stop_force_n": finite_list(run.bump_stop_force_n, "bump_stop_force_n"),
        "rebound_stop_force_n": finite_list(run.rebound_stop_force_n, "rebound_stop_force_n"),
        "in_contact": r.in_contact.tolist(),
        "airborne_time_s": r.airborne_time_s,
        "bump_stop_contact_time_s": r.bump_stop_contact_time_s,
        "rebound_stop_contact_time_s": r.rebound_stop_contact_time_s,
        "damper_energy_j": finite(r.damper_energy_j, "damper_energy_j"),
        # plain data: the full car's answer is a dict
        "damper_velocity_histogram": histogram(r.histogram_edges_m_s, r.histogram_time_fraction),
    }


def histogram(edges_m_s: ArrayLike, time_fraction: ArrayLike) -> dict[str, list[float]]:
    """A damper-velocity histogram's fields (every number finite)."""
    return {
        "edges_m_s": finite_list(edges_m_s, "histogram edges"),
        "time_fraction": finite_list(time_fraction, "histogram"),
    }
