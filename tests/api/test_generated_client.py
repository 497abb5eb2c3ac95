"""A typed client generated from ``/api/v1/openapi.json`` with openapi-python-client, as a
script's author makes one, works: the generator takes the spec without a warning, each
operation's function is named by its short operation id, and the generated functions get the
lecture's numbers from the API (in-process: the generated client's httpx client is the app's
``TestClient``)."""

from __future__ import annotations

import importlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest
from olley.api.main import create_app
from olley_shared.schemas.half_car import LECTURE_HALF_CAR

from tests.api.conftest import TestClient

GENERATOR = Path(sys.executable).parent / "openapi-python-client"
pytestmark = [
    pytest.mark.slow,  # generating the client takes a few seconds
    pytest.mark.skipif(
        not GENERATOR.exists(), reason="openapi-python-client is not installed (a test extra)"
    ),
]


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> tuple[ModuleType, str]:
    tmp = tmp_path_factory.mktemp("client")
    spec = tmp / "openapi.json"
    spec.write_text(json.dumps(create_app().openapi()))
    env = {**os.environ, "PATH": f"{GENERATOR.parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    command = [str(GENERATOR), "generate", "--path", str(spec), "--meta", "none"]
    run = subprocess.run(
        [*command, "--output-path", str(tmp / "olley_client")],
        capture_output=True,
        text=True,
        env=env,
        timeout=240,
        check=False,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    sys.path.insert(0, str(tmp))
    try:
        yield importlib.import_module("olley_client"), run.stdout + run.stderr  # type: ignore[misc]
    finally:
        sys.path.remove(str(tmp))
        for name in [m for m in sys.modules if m.split(".")[0] == "olley_client"]:
            del sys.modules[name]
        shutil.rmtree(tmp, ignore_errors=True)


def test_the_spec_generates_a_client_without_a_warning(generated: tuple[ModuleType, str]) -> None:
    _, output = generated
    assert "warning" not in output.lower(), output


def test_each_operation_is_a_function_named_by_its_id(generated: tuple[ModuleType, str]) -> None:
    spec = create_app().openapi()
    for path, methods in spec["paths"].items():
        for operation in methods.values():
            tag = operation["tags"][0].replace(" ", "_").replace("-", "_")
            module = importlib.import_module(f"olley_client.api.{tag}.{operation['operationId']}")
            assert callable(module.sync), path
    ids = [o["operationId"] for m in spec["paths"].values() for o in m.values()]
    assert len(ids) == len(set(ids))
    assert "half_car_report" in ids and "quarter_car_frequency_response" in ids


def _client(package: ModuleType) -> Any:
    client = package.Client(base_url="http://testserver")
    return client.set_httpx_client(TestClient(create_app()))


def test_the_generated_client_gets_the_lecture_numbers(generated: tuple[ModuleType, str]) -> None:
    package, _ = generated
    client = _client(package)
    models = importlib.import_module("olley_client.models")
    modes = importlib.import_module("olley_client.api.quarter_car.quarter_car_modes")
    # Lecture exercise: 1814/181 kg, 88/704 kN/m → 1.0442 Hz and 10.534 Hz (the slide's rounding).
    car = models.QuarterCarVehicle(
        sprung_mass_kg=1814.0,
        unsprung_mass_kg=181.0,
        spring_rate_n_per_m=88e3,
        tire_rate_n_per_m=704e3,
    )
    answer = modes.sync(client=client, body=car)
    assert answer.body_frequency_hz == pytest.approx(1.0442, rel=1e-3)
    assert answer.wheel_hop_frequency_hz == pytest.approx(10.534, rel=1e-3)
    # The report of the lecture's half car: the pitch-bounce exercise's 0.89 and 1.04 Hz.
    report = importlib.import_module("olley_client.api.half_car.half_car_report")
    body = models.HalfCarReportRequest.from_dict(
        {"vehicle": LECTURE_HALF_CAR, "speed_m_s": 20.0, "sections": ["pitch_bounce"]}
    )
    got = report.sync(client=client, body=body)
    frequencies = [m.frequency_hz for m in got.pitch_bounce.modes]
    assert frequencies == pytest.approx([0.89, 1.04], abs=0.005)
