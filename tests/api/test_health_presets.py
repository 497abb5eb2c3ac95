"""``GET /api/v1/health`` and ``GET /api/v1/presets``; the presets' plausibility and sources."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from olley import __version__
from olley.api.services import convert
from olley.api.services.presets import PRESETS, preset
from olley.physics.half_car import effective_ride_rate_n_per_m, half_car_modes
from olley.physics.quarter_car import quarter_car_modes
from olley_shared.schemas.presets import Preset, PresetsResponse
from olley_shared.schemas.quarter_car import QuarterCarVehicle

from tests.api.conftest import TestClient, strict_json


def test_health(client: TestClient) -> None:
    response = client.get("/api/v1/health")
    assert response.status_code == 200
    assert strict_json(response.content) == {"status": "ok", "version": __version__}


def test_presets_parse_with_the_shared_schema(client: TestClient) -> None:
    response = client.get("/api/v1/presets")
    assert response.status_code == 200
    parsed = PresetsResponse.model_validate(strict_json(response.content))
    keys = [p.key for p in parsed.presets]
    assert keys == [
        "lecture-quarter-car",
        "lecture-pitch-bounce",
        "small-car",
        "sedan",
        "sports-car",
        "suv",
        "light-truck",
    ]
    assert parsed.presets == list(PRESETS)


def _leaves(data: Any, prefix: str = "") -> list[str]:
    if isinstance(data, dict):
        return [leaf for k, v in data.items() for leaf in _leaves(v, f"{prefix}{k}.")]
    return [prefix.rstrip(".")]


@pytest.mark.parametrize("item", PRESETS, ids=lambda p: p.key)
def test_every_value_has_a_source(item: Preset) -> None:
    dumped = item.model_dump(include={"quarter_car", "half_car", "pitch_bounce"})
    paths = set(_leaves(dumped)) | {"roll_frequency_hz"}
    assert paths <= set(item.sources), sorted(paths - set(item.sources))
    assert all(text.strip() for text in item.sources.values())


@pytest.mark.parametrize("item", PRESETS, ids=lambda p: p.key)
def test_presets_are_plausible(item: Preset) -> None:
    # Targets of the presets module: body 0.85-1.5 Hz (lecture: ~1 Hz; sports cars firmer),
    # wheel hop 10-12.5 Hz and damping ratio 0.2-0.4 (lecture: "ζ between 0.2 and 0.4").
    modes = quarter_car_modes(convert.quarter_car(item.quarter_car))
    assert 0.85 <= modes.body_frequency_hz <= 1.5
    assert 10.0 <= modes.wheel_hop_frequency_hz <= 12.5
    q = item.quarter_car
    zeta = q.damping_n_s_per_m / (2.0 * math.sqrt(q.spring_rate_n_per_m * q.sprung_mass_kg))
    assert 0.2 <= zeta <= 0.4
    half = half_car_modes(convert.half_car(item.half_car))
    assert [m.character for m in half.modes][2:] in (
        ["front wheel hop", "rear wheel hop"],
        ["rear wheel hop", "front wheel hop"],
    )
    assert all(0.75 <= m.undamped_frequency_hz <= 1.6 for m in half.modes[:2])


@pytest.mark.parametrize("item", PRESETS, ids=lambda p: p.key)
def test_pitch_bounce_rates_are_the_half_cars_ride_rates(item: Preset) -> None:
    # The pitch-bounce model's rates are spring and tire in series (lecture); the lecture's
    # 35/38 kN/m are met by the rounded springs to 0.01 %.
    car = convert.half_car(item.half_car)
    np.testing.assert_allclose(
        [effective_ride_rate_n_per_m(car.front), effective_ride_rate_n_per_m(car.rear)],
        [item.pitch_bounce.front_ride_rate_n_per_m, item.pitch_bounce.rear_ride_rate_n_per_m],
        rtol=1e-4,
    )
    for name in ("sprung_mass_kg", "pitch_radius_of_gyration_m"):
        assert getattr(item.pitch_bounce, name) == getattr(item.half_car, name)


def test_lecture_presets_hold_the_lecture_values() -> None:
    quarter = preset("lecture-quarter-car").quarter_car
    assert (quarter.sprung_mass_kg, quarter.unsprung_mass_kg) == (1814.0, 181.0)
    assert (quarter.spring_rate_n_per_m, quarter.tire_rate_n_per_m) == (88_000.0, 704_000.0)
    pitch = preset("lecture-pitch-bounce").pitch_bounce
    assert pitch.model_dump() == {
        "sprung_mass_kg": 2120.0,
        "pitch_radius_of_gyration_m": 1.33,
        "front_axle_to_cg_m": 1.267,
        "rear_axle_to_cg_m": 1.548,
        "front_ride_rate_n_per_m": 35_000.0,
        "rear_ride_rate_n_per_m": 38_000.0,
    }
    assert preset("lecture-pitch-bounce").roll_frequency_hz is None


def test_unknown_preset_key() -> None:
    with pytest.raises(KeyError):
        preset("hovercraft")


def test_preset_quarter_car_is_valid_request() -> None:
    for item in PRESETS:
        data = item.quarter_car.model_dump()
        # validation raises on an invalid preset; the round trip keeps every value
        assert QuarterCarVehicle.model_validate(data).model_dump() == data, item.key
