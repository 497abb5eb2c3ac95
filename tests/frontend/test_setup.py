"""The dashboard's setup: fields by path, the share-URL round trip (and old links), the report
request.

The setup holds the shared request models; the report request is validated by the shared
schema (the model the API validates with) and, in the pipeline's tests, answered by the API.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs
from olley_shared.schemas.half_car import HalfCarVehicle
from olley_shared.schemas.report import FULL_CAR_SECTIONS, REPORT_SECTIONS, HalfCarReportRequest
from olley_shared.vocabulary import QUARTER_CAR_PARAMETERS, ROAD_KINDS
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import share_link
from olley_ui import sliders as sl


def test_slider_units_and_conversion() -> None:
    spring = sl.SLIDER_BY_PATH["vehicle.front.spring_rate_n_per_m"]
    assert spring.gui_label == "Spring k_s [kN/m]"
    assert spring.to_si(44.0) == 44_000.0  # shown in kN/m, sent in N/m
    assert spring.to_display(44_000.0) == 44.0
    speed = sl.SLIDER_BY_PATH["speed_m_s"]
    assert speed.display_unit == "km/h"
    np.testing.assert_allclose(speed.to_si(36.0), 10.0, rtol=1e-15)
    for spec in sl.SLIDERS:
        assert spec.display_unit, spec.path
        assert spec.minimum < spec.maximum
        # Each slider names a field of the setup, and the default lies on its range.
        default = su.get_value(su.Setup(), spec.path)
        assert spec.minimum <= spec.to_display(default) <= spec.maximum


def test_a_path_names_a_field_of_the_shared_models() -> None:
    s = su.set_value(su.Setup(), "vehicle.front.spring_rate_n_per_m", 52_000.0)
    assert isinstance(s.vehicle, HalfCarVehicle)
    assert s.vehicle.front.spring_rate_n_per_m == 52_000.0
    assert s.vehicle.rear == su.Setup().vehicle.rear  # the rest is untouched
    assert su.Setup().vehicle.front.spring_rate_n_per_m == 44_000.0  # and the default too
    with pytest.raises(KeyError):
        su.set_value(su.Setup(), "vehicle.front.spring_rate", 1.0)


def test_the_vocabulary_is_the_shared_one() -> None:
    assert set(su.DASHBOARD_ROAD_KINDS) == set(ROAD_KINDS) - {"samples"}
    assert ("none", *QUARTER_CAR_PARAMETERS) == su.STUDY_PARAMETERS
    assert set(sl.ROAD_SLIDERS) == set(su.DASHBOARD_ROAD_KINDS)
    assert set(rq.SLIDER_SECTIONS) | set(rq.LATER_SECTIONS) == set(REPORT_SECTIONS)
    assert not set(rq.SLIDER_SECTIONS) & set(rq.LATER_SECTIONS)


def _setups() -> hs.SearchStrategy[su.Setup]:
    values: dict[str, hs.SearchStrategy[object]] = {}
    for spec in sl.SLIDERS:
        low, high = spec.range_si
        values[spec.path] = hs.floats(min_value=low, max_value=high, allow_nan=False).map(
            lambda v: float(f"{v:.6g}")
        )
    for path, choices in su.CHOICES.items():
        values[path] = hs.sampled_from(choices)
    return hs.fixed_dictionaries(values).map(lambda v: su.set_values(su.Setup(), v))


@settings(max_examples=60, deadline=None)
@given(setup=_setups())
def test_share_query_round_trip(setup: su.Setup) -> None:
    # Values are written with 6 significant digits, the strategy draws such values, so the
    # round trip is exact (up to a clamp of 1 ulp at the range ends, checked with rtol 1e-12).
    query = share_link.setup_to_query(setup)
    back, problems = share_link.setup_from_query(query)
    assert problems == []
    for path in [*su.CHOICES, *sl.SLIDER_BY_PATH]:
        a, b = su.get_value(setup, path), su.get_value(back, path)
        if isinstance(a, str):
            assert a == b, path
        else:
            np.testing.assert_allclose(b, a, rtol=1e-12, err_msg=path)


def test_default_setup_has_an_empty_query() -> None:
    assert share_link.setup_to_query(su.Setup()) == ""


def test_a_link_names_the_paths() -> None:
    s = su.set_values(su.Setup(), {"road_kind": "sine", "sine.wavelength_m": 9.0})
    assert share_link.setup_to_query(s) == "road_kind=sine&sine.wavelength_m=9"


def test_links_made_before_the_paths_still_open_their_setup() -> None:
    # A link of the flat setup (one field per slider, one road height for every road).
    old = (
        "front_spring_rate_n_per_m=46000&sprung_mass_kg=1500&road_kind=sine&road_height_m=0.03"
        "&road_wavelength_m=9&road_class=D&psd_waviness=2.5&tire_radial_rate_n_per_m=210000"
        "&tire_force_source=loaded_runout"
    )
    s, problems = share_link.setup_from_query(old)
    assert problems == []
    assert s.vehicle.front.spring_rate_n_per_m == 46_000.0 and s.vehicle.sprung_mass_kg == 1500.0
    assert s.road_kind == "sine" and s.sine.amplitude_m == 0.03 and s.sine.wavelength_m == 9.0
    assert s.bump.height_m == 0.03 and s.step.height_m == 0.03  # the one height of every road
    assert s.iso8608.road_class == "D" and s.power_law.p1 == 2.5
    assert s.tire.tire_rate_n_per_m == 210_000.0
    assert s.tire_force_source == "loaded_runout" and s.tire.radial_runout_kind == "loaded"


def test_bad_query_parameters_are_reported_and_ignored() -> None:
    setup, problems = share_link.setup_from_query(
        "?vehicle.sprung_mass_kg=abc&road_kind=moon&speed_m_s=1000&websocket=ws://x"
        "&vehicle.front.damping_n_s_per_m=nan&road_kind=samples"
    )
    assert setup.vehicle == su.Setup().vehicle
    assert setup.road_kind == su.Setup().road_kind
    assert setup.speed_m_s == pytest.approx(180.0 / 3.6)  # clamped to the slider's maximum
    # abc, moon, 1000 clamped, nan, samples (not a road one picks); viser's parameter is not ours
    assert len(problems) == 5


@pytest.mark.parametrize("kind", su.DASHBOARD_ROAD_KINDS)
def test_the_report_request_is_a_valid_shared_request(kind: str) -> None:
    s = su.set_values(su.Setup(), {"road_kind": kind, "roll_frequency_hz": 1.1})
    for psd_kind in ("iso8608", "power_law"):
        p = su.set_value(s, "psd_kind", psd_kind)
        request = HalfCarReportRequest.model_validate_json(rq.report_request(p).model_dump_json())
        assert request.road is not None and request.road.kind == kind
        assert request.psd.kind == psd_kind
        assert request.roll_frequency_hz == 1.1
        assert request.study is not None and request.study.parameter == "unsprung_mass_kg"
        assert set(request.sections) == set(rq.SLIDER_SECTIONS) - set(FULL_CAR_SECTIONS)
        full = rq.report_request(su.set_value(p, "model", "full"))
        assert set(full.sections) == set(rq.SLIDER_SECTIONS) and full.full_car is not None
        assert full.full_car.vehicle == rq.full_car_vehicle(p)
    off = rq.report_request(su.set_value(s, "study_parameter", "none"))
    assert off.study is None and "parameter_study" not in off.sections
    assert rq.report_request(su.Setup(), ["ride_limit"]).sections == ["ride_limit"]


def test_a_random_road_is_of_the_chosen_psd() -> None:
    s = su.set_values(su.Setup(), {"road_kind": "random", "psd_kind": "power_law"})
    road = rq.road_input(s)
    assert road.kind == "random" and road.psd == s.power_law
    # The road starts 5 m behind the rear wheel's start at −L, and is longer than what the
    # front wheel covers in the simulated time.
    start = rq.random_road_start_m(s)
    assert road.start_m == start == -round(s.wheelbase_m + 5.0, 1)
    assert road.length_m > s.speed_m_s * rq.RANDOM_DURATION_S - start


def test_each_runout_goes_with_its_rule_and_a_force_has_none() -> None:
    # Free: 0.7 × runout × rate, loaded: runout × rate (lecture, Gillespie Fig 5.6); the
    # request says which, and a force given directly has no runout.
    for source, kind in (("free_runout", "free"), ("loaded_runout", "loaded"), ("force", None)):
        tire = rq.report_request(su.with_tire_source(su.Setup(), source)).tire  # type: ignore[arg-type]
        assert tire is not None and tire.radial_runout_kind == kind
        assert (tire.first_harmonic_force_n is not None) == (source == "force")


def test_simulation_covers_the_obstacle_and_settling() -> None:
    s = su.set_values(su.Setup(), {"speed_m_s": 10.0, "bump.length_m": 0.5})
    # Rear wheel leaves the bump at (3 + 0.5 + L)/V, then 3.5 s of settling.
    expected = (su.BUMP_START_M + 0.5 + s.wheelbase_m) / 10.0 + rq.SETTLE_TIME_S
    np.testing.assert_allclose(rq.simulation_duration_s(s), expected)
    # The slowest speed stays far below the API's cap of 20 000 samples.
    slow = su.set_values(
        s, {"speed_m_s": sl.SLIDER_BY_PATH["speed_m_s"].range_si[0], "pothole.length_m": 5.0}
    )
    assert rq.simulation_duration_s(su.set_value(slow, "road_kind", "pothole")) < 100.0


def test_preset_fills_the_vehicle_and_keeps_the_road() -> None:
    vehicle = HalfCarVehicle.model_validate(
        {
            "sprung_mass_kg": 2120.0,
            "pitch_radius_of_gyration_m": 1.33,
            "front_axle_to_cg_m": 1.267,
            "rear_axle_to_cg_m": 1.548,
            "front": {
                "unsprung_mass_kg": 80.0,
                "spring_rate_n_per_m": 38356.0,
                "damping_n_s_per_m": 4000.0,
                "tire_rate_n_per_m": 4e5,
            },
            "rear": {
                "unsprung_mass_kg": 81.0,
                "spring_rate_n_per_m": 41989.0,
                "damping_n_s_per_m": 3800.0,
                "tire_rate_n_per_m": 4.1e5,
            },
        }
    )
    base = su.set_values(su.Setup(), {"speed_m_s": 20.0, "road_kind": "sine"})
    s = su.setup_from_half_car(vehicle, 1.1, base)
    assert s.vehicle == vehicle and s.roll_frequency_hz == 1.1
    assert s.speed_m_s == 20.0 and s.road_kind == "sine"  # road and speed stay
    assert su.setup_from_half_car(vehicle, None, base).roll_frequency_hz == 0.0


def test_same_excitation_holds_exactly_when_the_api_excites_the_same_frequency() -> None:
    # Reference: the API's own excitation frequency (its simulation section), in-process.
    from fastapi.testclient import TestClient
    from olley.api.main import create_app

    base = su.set_value(su.Setup(), "road_kind", "sine")
    variants = {
        "spring": su.set_value(base, "vehicle.front.spring_rate_n_per_m", 52_000.0),
        "mass": su.set_value(base, "vehicle.sprung_mass_kg", 1250.0),
        "speed": su.set_value(base, "speed_m_s", 12.0),
        "wavelength": su.set_value(base, "sine.wavelength_m", 5.0),
        "kind": su.set_value(base, "road_kind", "bump"),
    }
    with TestClient(create_app()) as client:

        def excitation_hz(s: su.Setup) -> float | None:
            body = rq.report_request(s, ["simulation"]).model_dump(mode="json")
            answer = client.post("/api/v1/half-car/report", json=body)
            assert answer.status_code == 200, answer.text
            value = answer.json()["simulation"]["excitation_frequency_hz"]
            return None if value is None else float(value)

        reference = excitation_hz(base)
        assert reference == pytest.approx(base.speed_m_s / base.sine.wavelength_m)
        for name, s in variants.items():
            same = excitation_hz(s) == reference
            assert rq.same_excitation(base, s) is same, name
    assert rq.same_excitation(base, variants["spring"])
    assert not rq.same_excitation(base, variants["speed"])
