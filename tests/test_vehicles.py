"""olley.vehicles: the presets as the core's objects, free of the web stack, equal to the API's."""

from __future__ import annotations

import dataclasses
import json
import pkgutil
import subprocess
import sys
from collections.abc import Iterator

import olley.vehicles
import pytest
from olley.physics.half_car import HalfCar
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar
from olley.vehicles import PRESETS, preset
from olley.vehicles.lecture import lecture_half_car, lecture_pitch_bounce, lecture_quarter_car
from olley_shared import lecture_vehicles
from olley_shared.schemas.full_car import LECTURE_FULL_CAR
from olley_shared.schemas.half_car import LECTURE_HALF_CAR
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR

from tests.api.conftest import TestClient, strict_json

FORBIDDEN = ("fastapi", "starlette", "pydantic", "viser", "httpx", "uvicorn")


def _module_names() -> list[str]:
    names = [olley.vehicles.__name__]
    names += [
        info.name
        for info in pkgutil.walk_packages(olley.vehicles.__path__, prefix="olley.vehicles.")
    ]
    return sorted(names)


def _web(name: str) -> bool:
    return name.split(".")[0] in FORBIDDEN or name == "olley.api" or name.startswith("olley.api.")


def _loaded_after_importing(names: list[str]) -> list[str]:
    script = (
        "import importlib, json, sys\n"
        f"for name in {names!r}:\n"
        "    importlib.import_module(name)\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True, timeout=120
    )
    loaded: list[str] = json.loads(completed.stdout.strip().splitlines()[-1])
    return loaded


def test_the_walk_finds_the_modules() -> None:
    names = _module_names()
    for expected in ("olley.vehicles.preset", "olley.vehicles.lecture", "olley.vehicles.typical"):
        assert expected in names


def test_importing_every_module_loads_neither_pydantic_nor_the_api() -> None:
    # Fresh interpreter: import every module of olley.vehicles, then look at sys.modules.
    loaded = _loaded_after_importing(_module_names())
    bad = sorted(name for name in loaded if _web(name))
    assert not bad, f"importing olley.vehicles loads {bad}"
    # The check can fail: the same subprocess does see what it imports.
    assert "olley.physics.half_car" in loaded
    assert "olley_shared.lecture_vehicles" in loaded


@pytest.mark.slow  # matplotlib's import in a fresh interpreter: over 2 s
def test_the_lecture_package_loads_neither_pydantic_nor_the_api() -> None:
    loaded = _loaded_after_importing(["olley.lecture"])
    bad = sorted(name for name in loaded if _web(name))
    assert not bad, f"importing olley.lecture loads {bad}"
    assert "olley.vehicles.lecture" in loaded


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    from olley.api.config import Settings
    from olley.api.main import create_app

    with TestClient(create_app(Settings()), raise_server_exceptions=False) as test_client:
        yield test_client


def test_the_converted_presets_are_the_api_answer(client: TestClient) -> None:
    from olley.api.services.presets import DAMPERS, preset_of
    from olley_shared.schemas.presets import PresetsResponse

    response = client.get("/api/v1/presets")
    assert response.status_code == 200
    answer = strict_json(response.content)
    converted = PresetsResponse(
        presets=[preset_of(item) for item in PRESETS], dampers=list(DAMPERS)
    )
    assert answer == strict_json(converted.model_dump_json())
    # The sources keep their order through the conversion.
    for item, served in zip(PRESETS, answer["presets"], strict=True):
        assert list(served["sources"]) == list(item.sources)


def test_presets_are_the_cores_objects() -> None:
    keys = [item.key for item in PRESETS]
    assert len(set(keys)) == len(keys)
    assert keys[:2] == ["lecture-quarter-car", "lecture-pitch-bounce"]
    for item in PRESETS:
        assert isinstance(item.quarter_car, QuarterCar)
        assert isinstance(item.half_car, HalfCar)
        assert isinstance(item.pitch_bounce, PitchBounceVehicle)
        assert (item.full_car is None) == (item.roll_frequency_hz is None)
        assert preset(item.key) is item
    with pytest.raises(KeyError):
        preset("no-such-car")


def test_a_preset_and_its_sources_are_read_only() -> None:
    item = preset("sedan")
    with pytest.raises(dataclasses.FrozenInstanceError):
        item.key = "other"  # type: ignore[misc]
    with pytest.raises(TypeError):
        item.sources["roll_frequency_hz"] = "changed"  # type: ignore[index]


def test_the_schemas_re_export_the_plain_dictionaries() -> None:
    # The same objects, so /docs examples and olley.vehicles read one set of values.
    assert LECTURE_QUARTER_CAR is lecture_vehicles.LECTURE_QUARTER_CAR
    assert LECTURE_PITCH_BOUNCE is lecture_vehicles.LECTURE_PITCH_BOUNCE
    assert LECTURE_HALF_CAR is lecture_vehicles.LECTURE_HALF_CAR
    assert LECTURE_FULL_CAR is lecture_vehicles.LECTURE_FULL_CAR


def test_the_lecture_vehicles_hold_the_dictionaries_floats() -> None:
    quarter = dataclasses.asdict(lecture_quarter_car())
    assert quarter == dict(lecture_vehicles.LECTURE_QUARTER_CAR)
    assert dataclasses.asdict(lecture_pitch_bounce()) == dict(lecture_vehicles.LECTURE_PITCH_BOUNCE)
    assert dataclasses.asdict(lecture_half_car()) == dict(lecture_vehicles.LECTURE_HALF_CAR)
    for car in (lecture_quarter_car(), lecture_pitch_bounce(), lecture_half_car()):
        assert all(type(value) is float for value in _leaves(dataclasses.asdict(car)))


def _leaves(values: dict[str, object]) -> list[object]:
    found: list[object] = []
    for value in values.values():
        found += _leaves(value) if isinstance(value, dict) else [value]
    return found
