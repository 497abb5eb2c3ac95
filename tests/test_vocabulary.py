"""The shared vocabulary: each name and cap is defined once, and the schemas, the core
and the dashboard use that one definition."""

from __future__ import annotations

import typing

import olley.physics.quarter_car as core_quarter_car
import olley.physics.road_psd as core_road_psd
import olley.physics.roads as core_roads
import olley.physics.simulation as core_simulation
import olley_shared.schemas.half_car as half_car_schemas
from olley_shared import vocabulary as v
from olley_shared.schemas.half_car import RoadInput, StepRoad
from olley_shared.schemas.quarter_car import QuarterCarParameterStudyRequest
from olley_shared.schemas.road import PsdModel


def _kinds(union: object) -> tuple[str, ...]:
    members = typing.get_args(typing.get_args(union)[0])
    return tuple(typing.get_args(m.model_fields["kind"].annotation)[0] for m in members)


def test_the_schema_unions_hold_the_vocabulary_kinds() -> None:
    assert _kinds(RoadInput) == v.ROAD_KINDS
    assert _kinds(PsdModel) == v.PSD_KINDS


def test_the_core_uses_the_shared_caps_and_names() -> None:
    # The same objects, not copies that could drift apart.
    assert core_simulation.MAX_SIMULATION_SAMPLES is v.MAX_SIMULATION_SAMPLES
    assert half_car_schemas.MAX_SIMULATION_SAMPLES is v.MAX_SIMULATION_SAMPLES
    assert core_road_psd.MAX_PROFILE_SAMPLES is v.MAX_PROFILE_SAMPLES
    assert core_road_psd.ISO8608_CLASSES is v.ROAD_CLASSES
    assert core_roads.Step(0.05).rise_length_m == StepRoad(kind="step", height_m=0.05).rise_length_m
    assert core_roads.STEP_RISE_LENGTH_M is v.STEP_RISE_LENGTH_M
    assert core_quarter_car.QUARTER_CAR_PARAMETERS is v.QUARTER_CAR_PARAMETERS
    field = QuarterCarParameterStudyRequest.model_fields["parameter"]
    assert typing.get_args(field.annotation) == v.QUARTER_CAR_PARAMETERS
