"""The dashboard's full car against the API app in-process: the setup → FullCarVehicle
conversion (per-wheel values = the half car's axle values / 2), the full-car requests of the
pipeline (each only when its input moved), the roll readouts and rule 4, and the poses of the
four wheels and the rolled body."""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from olley.api.main import create_app
from olley.api.services import report
from olley_shared.schemas.report import FULL_CAR_SECTIONS
from olley_ui import geometry as geo
from olley_ui import layout, share_link, views
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.animation import full_car_tracks
from olley_ui.client import OlleyApi
from olley_ui.pipeline import Pipeline
from olley_ui.readouts import fmt_hz

FULL = su.set_value(su.Setup(), "model", "full")


@pytest.fixture(scope="module")
def http() -> TestClient:
    return TestClient(create_app())


def _api(http: TestClient) -> OlleyApi:
    return OlleyApi("http://testserver", http=http, cache_size=0)


def test_full_car_wheels_are_half_the_half_cars_axles(http: TestClient) -> None:
    setup = su.set_values(
        FULL,
        {
            "full.front_track_m": 1.55,
            "full.rear_track_m": 1.52,
            "full.roll_radius_of_gyration_m": 0.6,
            "full.front_anti_roll_bar_n_m_per_rad": 12_000.0,
            "full.rear_anti_roll_bar_n_m_per_rad": 3_000.0,
        },
    )
    car = rq.full_car_vehicle(setup)
    v = setup.vehicle
    for axle, half in ((car.front, v.front), (car.rear, v.rear)):
        assert axle.unsprung_mass_kg == half.unsprung_mass_kg / 2
        assert axle.spring_rate_n_per_m == half.spring_rate_n_per_m / 2
        assert axle.damping_n_s_per_m == half.damping_n_s_per_m / 2
        assert axle.tire_rate_n_per_m == half.tire_rate_n_per_m / 2
    assert car.front.anti_roll_bar_rate_n_m_per_rad == 12_000.0
    assert car.rear.anti_roll_bar_rate_n_m_per_rad == 3_000.0
    assert (car.front_track_m, car.rear_track_m, car.roll_radius_of_gyration_m) == (1.55, 1.52, 0.6)
    assert car.sprung_mass_kg == v.sprung_mass_kg
    # The API's half car of this full car is the setup's half car: switching model keeps the ride.
    response = http.post("/api/v1/full-car/equivalents", json=car.model_dump(mode="json"))
    assert response.status_code == 200, response.text
    half = response.json()["half_car"]
    for axle in ("front", "rear"):
        for name, value in getattr(v, axle).model_dump().items():
            assert half[axle][name] == pytest.approx(value), (axle, name)
    assert half["sprung_mass_kg"] == pytest.approx(v.sprung_mass_kg)


def _simulation_request(setup: su.Setup) -> Any:
    """The /full-car/simulate request that the setup's report implies."""
    return report.full_car_simulation_request(rq.report_request(setup))


def test_simulation_request_follows_the_road_and_its_tracks() -> None:
    left = su.set_value(FULL, "full.tracks", "left")
    request = _simulation_request(left)
    assert request.tracks == "left" and request.road == left.bump
    assert request.duration_s == pytest.approx(rq.simulation_duration_s(left), abs=1e-3)
    random = su.set_value(left, "road_kind", "random")
    assert _simulation_request(random).tracks == "both"
    # The half car's report has no full car, and asks for none of its sections.
    half = rq.report_request(su.Setup())
    assert half.full_car is None and not set(half.sections) & set(FULL_CAR_SECTIONS)


def test_share_link_keeps_the_full_car() -> None:
    setup = su.set_values(
        FULL, {"full.tracks": "right", "full.front_anti_roll_bar_n_m_per_rad": 20_000.0}
    )
    query = share_link.setup_to_query(setup)
    assert "model=full" in query
    back, problems = share_link.setup_from_query(query)
    assert problems == [] and back == setup


def test_pipeline_asks_for_what_the_full_car_change_moves(http: TestClient) -> None:
    # The full car rides in the same reports: one request a change, asking only for the
    # sections whose inputs moved, and its random response in the later request (the two
    # requests of a change hold for the full car too).
    api = _api(http)
    pipeline = Pipeline(api)
    pipeline.report(su.Setup())
    assert api.requests_sent == 1
    slider = set(FULL_CAR_SECTIONS) - {"full_car_random_response"}
    answer = pipeline.report(FULL)  # the half car's sections are in hand
    assert api.requests_sent == 2 and answer.changed == slider
    assert answer.report.full_car_modes is not None and answer.report.simulation is not None
    assert pipeline.needs(FULL, rq.LATER_SECTIONS) == list(rq.LATER_SECTIONS)
    later = pipeline.later(FULL)
    assert api.requests_sent == 3 and later.report.full_car_random_response is not None
    # The road's tracks: the full car's simulation alone.
    left = su.set_value(FULL, "full.tracks", "left")
    answer = pipeline.report(left)
    assert api.requests_sent == 4 and answer.changed == {"full_car_simulation"}
    assert pipeline.needs(left, rq.LATER_SECTIONS) == []
    # An anti-roll bar: the full car's sections (the half car does not see it).
    bar = su.set_value(left, "full.front_anti_roll_bar_n_m_per_rad", 30_000.0)
    answer = pipeline.report(bar)
    assert api.requests_sent == 5 and answer.changed == set(FULL_CAR_SECTIONS)
    assert answer.report.full_car_random_response is None  # (not the old bar's)
    # The random tracks' coherence: the full car's random response alone, later.
    coherent = su.set_value(bar, "full.coherence", "independent")
    answer = pipeline.report(coherent)
    # (the bar moves neither the half car's study nor its ride-limiting speed)
    assert answer.requests == 0
    assert pipeline.needs(coherent, rq.LATER_SECTIONS) == ["full_car_random_response"]
    back = pipeline.report(su.set_value(bar, "model", "half"))
    assert back.requests == 0 and back.changed >= slider
    assert back.report.full_car_modes is None


def _gui() -> Any:
    return SimpleNamespace(readouts_html=SimpleNamespace(content=""))


def test_readouts_show_the_roll_and_rule_4_of_the_full_car(http: TestClient) -> None:
    api = _api(http)
    pipeline = Pipeline(api)
    passed = {}
    for bar in (0.0, 60_000.0):
        setup = su.set_value(FULL, "full.front_anti_roll_bar_n_m_per_rad", bar)
        answer = pipeline.report(setup)
        gui = _gui()
        views.draw_readouts(gui, answer)
        html = gui.readouts_html.content
        modes = http.post(
            "/api/v1/full-car/modes", json=rq.full_car_vehicle(setup).model_dump(mode="json")
        ).json()
        assert f'id="olley-roll-hz">{fmt_hz(modes["roll_frequency_hz"])}<' in html
        share = 100 * modes["front_roll_stiffness_share"]
        assert f'id="olley-roll-share">{share:.1f}<' in html
        rule4 = modes["olley_rules"][3]
        assert f'id="olley-rule4" data-passed="{str(rule4["passed"]).lower()}"' in html
        passed[bar] = rule4["passed"]
    # The default full car passes rule 4 without bars; a stiff front bar makes it fail.
    assert passed == {0.0: True, 60_000.0: False}
    # The half car's readouts show no roll block.
    gui = _gui()
    views.draw_readouts(gui, pipeline.report(su.Setup()))
    assert "olley-roll-hz" not in gui.readouts_html.content


def test_a_left_bump_rolls_the_drawn_body(http: TestClient) -> None:
    setup = su.set_value(FULL, "full.tracks", "left")
    sim = _api(http).full_car_simulate(_simulation_request(setup))
    track, full = full_car_tracks(sim, setup)
    assert np.max(np.abs(full.roll_rad)) > 1e-3
    assert np.max(full.front_left_wheel_m) > 10 * np.max(np.abs(track.front_wheel_m))
    drawing = geo.car_drawing(setup.vehicle.front_axle_to_cg_m, setup.vehicle.rear_axle_to_cg_m)
    k = int(np.argmax(np.abs(full.roll_rad)))
    t_s = float(track.time_s[k])
    sample = geo.sample_track(track, t_s)
    full_sample = geo.sample_full_track(track, full, t_s)
    assert full_sample.roll_rad == pytest.approx(full.roll_rad[k])
    t = geo.full_car_transforms(drawing, sample, full_sample, 1.5, 1.48)
    # The body turns about +x by the roll (after the pitch): its left side goes up.
    w, x, y, z = t.car.body.wxyz
    left_up = geo.rotate_vector(t.car.body.wxyz, (0.0, 1.0, 0.0))[2]
    assert left_up == pytest.approx(math.sin(full_sample.roll_rad), abs=2e-3)
    assert math.isclose(w * w + x * x + y * y + z * z, 1.0)
    # Four wheels at ±t/2.
    assert t.front_left_wheel.position[1] == 0.75 and t.car.front_wheel.position[1] == -0.75
    assert t.rear_left_wheel.position[1] == 0.74 and t.car.rear_wheel.position[1] == -0.74
    # Without roll, the body is the half car's.
    still = geo.full_car_transforms(drawing, sample, geo.FullCarSample(0.0, 0.0, 0.0), 1.5, 1.48)
    half = geo.car_transforms(drawing, sample)
    assert still.car.body == half.body and still.car.front_strut == half.front_strut


def test_layout_hides_the_roll_frequency_slider_for_the_full_car() -> None:
    handles: dict[str, Any] = {path: SimpleNamespace(visible=True) for path in sl.SLIDER_BY_PATH}
    choices: dict[str, Any] = {path: SimpleNamespace(visible=True) for path in su.CHOICES}
    gui: Any = SimpleNamespace(
        sliders=handles,
        choices=choices,
        class_html=SimpleNamespace(visible=True),
        random_button=SimpleNamespace(visible=True),
        full_folder=SimpleNamespace(visible=True),
        full_note_html=SimpleNamespace(visible=True),
    )
    layout.show_road_widgets(gui, su.Setup())
    assert handles["roll_frequency_hz"].visible and not gui.full_folder.visible
    assert not choices["full.tracks"].visible
    layout.show_road_widgets(gui, FULL)
    assert not handles["roll_frequency_hz"].visible and gui.full_folder.visible
    assert choices["full.tracks"].visible and gui.full_note_html.visible


def test_the_far_tires_turn_red_while_they_are_off_the_ground() -> None:
    # The far (left) tires' flags are the API's front_left_lift_off and rear_left_lift_off:
    # every flag since the last frame shows, as the near tires'.
    t = np.linspace(0.0, 1.0, 11)
    flags = np.zeros(11, dtype=bool)
    front_left = flags.copy()
    front_left[4] = True  # off the ground at 0.4 s only
    full = geo.FullCarTrack(
        roll_rad=np.zeros(11),
        front_left_wheel_m=np.zeros(11),
        rear_left_wheel_m=np.zeros(11),
        front_track_m=1.5,
        rear_track_m=1.48,
        front_left_lift_off=front_left,
        rear_left_lift_off=flags,
    )
    assert full.far_lift_off_between(t, 0.32, 0.48) == (True, False)
    assert full.far_lift_off_between(t, 0.41, 0.49) == (True, False)  # sample 4 holds to 0.5
    assert full.far_lift_off_between(t, 0.51, 0.9) == (False, False)
    drawing = geo.car_drawing(1.2, 1.4)
    sample = geo.CarSample(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, False, False)
    pose = geo.full_car_transforms(
        drawing, sample, geo.FullCarSample(0.0, 0.0, 0.0), 1.5, 1.48, 1.0, (True, False)
    )
    assert (pose.front_left_lift_off, pose.rear_left_lift_off) == (True, False)
