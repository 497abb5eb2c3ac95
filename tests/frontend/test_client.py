"""The dashboard's API client against the real API app, in-process (no network).

A request model goes out, the API's own validation takes it, and the answer comes back as the
shared response model; the numbers are cross-checked with the lecture's worked examples.
"""

from __future__ import annotations

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient
from olley.api.main import create_app
from olley_shared.schemas.quarter_car import QuarterCarModesResponse, QuarterCarVehicle
from olley_shared.vocabulary import ROAD_CLASSES
from olley_ui import readouts as ro
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui.client import ApiRejected, ApiUnavailable, OlleyApi

LECTURE_QUARTER_CAR = QuarterCarVehicle(
    sprung_mass_kg=1814.0,
    unsprung_mass_kg=181.0,
    spring_rate_n_per_m=88e3,
    tire_rate_n_per_m=704e3,
)


@pytest.fixture(scope="module")
def api() -> OlleyApi:
    return OlleyApi("http://testserver", http=TestClient(create_app()))


def test_health_and_presets(api: OlleyApi) -> None:
    assert api.health().status == "ok"
    presets = api.presets().presets
    assert len(presets) >= 7  # two lecture examples and five typical vehicles
    assert [c.road_class for c in api.iso8608_classes()] == list(ROAD_CLASSES)


def test_a_request_model_in_a_response_model_out(api: OlleyApi) -> None:
    # Lecture exercise: 1814/181 kg, 88/704 kN/m → 1.0442 Hz and 10.534 Hz (rtol 1e-3, the
    # slide's rounding).
    m = api.post("/quarter-car/modes", LECTURE_QUARTER_CAR, QuarterCarModesResponse)
    assert isinstance(m, QuarterCarModesResponse)
    np.testing.assert_allclose(m.body_frequency_hz, 1.0442, rtol=1e-3)
    np.testing.assert_allclose(m.wheel_hop_frequency_hz, 10.534, rtol=1e-3)


def test_lecture_pitch_bounce_through_the_dashboard_report(api: OlleyApi) -> None:
    # Lecture example: ride rates 35/38 kN/m → 0.89 Hz and 1.04 Hz, centres −2.09 and +0.84 m.
    # The API puts springs and tires in series, so choose springs k_s = k k_t/(k_t − k) with
    # k_t = 400 kN/m.
    kt = 400e3
    s = su.set_values(
        su.Setup(),
        {
            "vehicle.sprung_mass_kg": 2120.0,
            "vehicle.pitch_radius_of_gyration_m": 1.33,
            "vehicle.front_axle_to_cg_m": 1.267,
            "vehicle.rear_axle_to_cg_m": 1.548,
            "vehicle.front.spring_rate_n_per_m": 35e3 * kt / (kt - 35e3),
            "vehicle.front.tire_rate_n_per_m": kt,
            "vehicle.rear.spring_rate_n_per_m": 38e3 * kt / (kt - 38e3),
            "vehicle.rear.tire_rate_n_per_m": kt,
        },
    )
    pb = api.report(rq.report_request(s, ["pitch_bounce"])).pitch_bounce
    assert pb is not None
    np.testing.assert_allclose([m.frequency_hz for m in pb.modes], [0.89, 1.04], atol=0.005)
    np.testing.assert_allclose([m.oscillation_centre_m for m in pb.modes], [-2.09, 0.84], atol=0.01)


def test_rejection_carries_the_api_message(api: OlleyApi) -> None:
    bad = LECTURE_QUARTER_CAR.model_copy(update={"sprung_mass_kg": -5.0})  # not validated here
    with pytest.raises(ApiRejected) as info:
        api.post("/quarter-car/modes", bad, QuarterCarModesResponse)
    assert info.value.status_code == 422
    assert "sprung_mass_kg" in info.value.message and "kg" in info.value.message
    body = rq.report_request(su.Setup(), ["simulation"])
    body = body.model_copy(
        update={"simulation": body.simulation.model_copy(update={"duration_s": 1000.0})}
    )  # 200 000 samples at 5 ms: over the cap
    with pytest.raises(ApiRejected) as info:
        api.report(body)
    assert "20000" in info.value.message.replace(" ", "").replace(",", "")


def test_unreachable_api_is_said_plainly() -> None:
    # Port 9 (discard) on loopback: nothing listens there on a normal machine.
    api = OlleyApi("http://127.0.0.1:9", timeout_s=1.0)
    with pytest.raises(ApiUnavailable) as info:
        api.health()
    assert "127.0.0.1:9" in str(info.value)
    api.close()


def test_server_error_is_unavailable() -> None:
    def handler(request: httpx.Request) -> httpx.Response:
        return httpx.Response(503, text="maintenance")

    api = OlleyApi(
        "http://x", http=httpx.Client(base_url="http://x", transport=httpx.MockTransport(handler))
    )
    with pytest.raises(ApiUnavailable, match="503"):
        api.health()


def test_answer_that_breaks_the_schema_is_reported() -> None:
    def handler(request: httpx.Request) -> httpx.Response:
        return httpx.Response(200, json={"status": "ok"})  # no version

    api = OlleyApi(
        "http://x", http=httpx.Client(base_url="http://x", transport=httpx.MockTransport(handler))
    )
    with pytest.raises(ApiUnavailable, match="schema"):
        api.health()


def test_identical_requests_are_answered_from_the_cache() -> None:
    calls: list[str] = []

    def handler(request: httpx.Request) -> httpx.Response:
        calls.append(request.content.decode())
        return httpx.Response(
            200,
            json={
                "body_frequency_hz": 1.0,
                "wheel_hop_frequency_hz": 10.0,
                "body_frequency_approx_hz": 1.0,
                "wheel_hop_frequency_approx_hz": 10.0,
                "modes": [
                    {
                        "natural_frequency_hz": 1.0,
                        "damped_frequency_hz": 1.0 * (1 - 0.2**2) ** 0.5,
                        "damping_ratio": 0.2,
                    },
                    {
                        "natural_frequency_hz": 10.0,
                        "damped_frequency_hz": 10.0 * (1 - 0.3**2) ** 0.5,
                        "damping_ratio": 0.3,
                    },
                ],
            },
        )

    api = OlleyApi(
        "http://x",
        http=httpx.Client(base_url="http://x", transport=httpx.MockTransport(handler)),
        cache_size=2,
    )
    a = LECTURE_QUARTER_CAR
    b, c = (a.model_copy(update={"sprung_mass_kg": m}) for m in (2.0, 3.0))

    def ask(car: QuarterCarVehicle) -> None:
        api.post("/quarter-car/modes", car, QuarterCarModesResponse)

    ask(a)
    ask(QuarterCarVehicle.model_validate(a.model_dump()))  # an equal model
    assert len(calls) == 1 and api.cache_hits == 1 and api.requests_sent == 1
    ask(b)
    ask(c)  # evicts a (cache of 2)
    ask(a)
    assert len(calls) == 4 and api.requests_sent == 4


def test_the_runs_extremes_are_the_apis(api: OlleyApi) -> None:
    # A 12 cm, 0.6 m bump at 72 km/h: both tires leave the ground. The "Over the whole run"
    # table shows the API's extremes between the samples: the travel, the lowest
    # load static + min dynamic, and the first lift-off time.
    s = su.set_values(su.Setup(), {"bump.height_m": 0.12, "bump.length_m": 0.6, "speed_m_s": 20.0})
    sim = api.report(rq.report_request(s, ["simulation"])).simulation
    assert sim is not None
    assert sim.front_lift_off_time_s is not None
    page = ro.extremes_html(sim)
    e = sim.extremes
    assert f">{1000 * e.front_suspension_travel_m.minimum:+.1f}</b>" in page
    assert f">{1000 * e.rear_suspension_travel_m.maximum:+.1f}</b>" in page
    lowest = sim.front_static_load_n + e.front_tire_force_n.minimum
    assert lowest < 0.0 and f'id="olley-front-min-load-n">{lowest:.0f}</b>' in page
    assert f"at {sim.front_lift_off_time_s:.3f} s" in page
    # The lift-off flags hold the first lift-off's sample.
    first = np.searchsorted(sim.time_s, sim.front_lift_off_time_s - 1e-12)
    assert sim.front_lift_off[first]
