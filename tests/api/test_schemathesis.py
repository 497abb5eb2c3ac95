"""schemathesis against the app's own OpenAPI spec: no 500, every response fits its schema.

All of schemathesis's default checks run (no server error, status code, content type and
response schema conformance, schema-invalid data rejected) except ``positive_data_acceptance``:
some schema-valid bodies are invalid by design and get 422, because JSON Schema cannot state
the cross-field rules (f_max_hz > f_min_hz, duration_s / time_step_s under the cap, a profile's
strictly increasing distances, values × points) and because a result that overflows a float
(a 5e-324 kg mass) is refused rather than sent as NaN.

Bounded in time: at most 25 generated examples per operation (plus the documented examples),
no deadline, slow-generation health checks off.
"""

from __future__ import annotations

import tempfile
import warnings

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from olley.api.config import Settings
from olley.api.main import create_app
from schemathesis.specs.openapi.checks import positive_data_acceptance

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    # background sweeps in the API's own process, in a directory of their own
    _settings = Settings(sweep_engine="local", jobs_dir=tempfile.mkdtemp(prefix="olley-jobs-"))
    schema = schemathesis.openapi.from_asgi("/api/v1/openapi.json", create_app(_settings))

pytestmark = pytest.mark.slow  # up to 25 examples of each of 33 operations: about 90 s


@schema.parametrize()
@settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
def test_api_conforms_to_its_schema(case: schemathesis.Case) -> None:
    response = case.call_and_validate(excluded_checks=[positive_data_acceptance])
    assert response.status_code < 500
