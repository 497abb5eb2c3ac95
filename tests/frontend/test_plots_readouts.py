"""uPlot configuration and data, and the HTML of the readouts and the status banner."""

from __future__ import annotations

import numpy as np
from olley_shared.schemas.pitch_bounce import PitchBounceModesResponse
from olley_shared.schemas.quarter_car import QuarterCarModesResponse
from olley_ui import plots, readouts


def test_marker_is_a_line_within_one_grid_step() -> None:
    f = np.geomspace(0.1, 30.0, 300)
    m = plots.marker_values(f, [2.0, 100.0])  # 100 Hz is off the grid: not drawn
    idx = np.flatnonzero(~np.isnan(m))
    assert len(idx) == 2 and idx[1] == idx[0] + 1
    assert f[idx[0]] <= 2.0 < f[idx[1]]
    assert m[idx[0]] == 0.0 and m[idx[1]] == 1.0  # bottom to top of the 0..1 marker scale


def test_log_axes_and_data() -> None:
    spec = plots.PlotSpec(
        "t", "y", curves=(plots.Curve("a", "#000"),), markers=(plots.Marker("m", "#111"),)
    )
    scales = plots.scales_config(spec)
    assert scales["x"]["distr"] == 3 and scales["y"]["distr"] == 3  # log-log
    assert scales["marker"]["range"] == (0.0, 1.0)
    series = plots.series_config(spec)
    assert [s["label"] for s in series] == ["f [Hz]", "a", "m"]
    data = plots.plot_data([1.0, 2.0, 3.0], [[1.0, 0.0, -1.0]], [[2.5]])
    assert len(data) == 3
    assert np.isnan(data[1][1]) and np.isnan(data[1][2])  # a log axis cannot draw ≤ 0
    linear = plots.plot_data([1.0, 2.0], [[0.0, -1.0]], [], log_y=False)
    np.testing.assert_array_equal(linear[1], [0.0, -1.0])


def _modes(body: float, wheel: float) -> QuarterCarModesResponse:
    return QuarterCarModesResponse.model_validate(
        {
            "body_frequency_hz": body,
            "wheel_hop_frequency_hz": wheel,
            "body_frequency_approx_hz": body,
            "wheel_hop_frequency_approx_hz": wheel,
            "modes": [
                {
                    "natural_frequency_hz": body,
                    "damped_frequency_hz": body * (1 - 0.25**2) ** 0.5,
                    "damping_ratio": 0.25,
                },
                {
                    "natural_frequency_hz": wheel,
                    "damped_frequency_hz": wheel * (1 - 0.3**2) ** 0.5,
                    "damping_ratio": 0.3,
                },
            ],
        }
    )


def test_readouts_show_the_api_numbers_and_word_badges() -> None:
    pb = PitchBounceModesResponse.model_validate(
        {
            "d1_per_s2": 34.43,
            "d2_m_per_s2": 6.83,
            "d3_per_s2": 39.26,
            "uncoupled_bounce_frequency_hz": 0.934,
            "uncoupled_pitch_frequency_hz": 0.997,
            "modes": [
                {"frequency_hz": 0.8886, "oscillation_centre_m": -2.09, "character": "bounce"},
                {"frequency_hz": 1.0378, "oscillation_centre_m": None, "character": "pitch"},
            ],
            "olley": [
                {"rule": 1, "passed": True, "message": "ok <b>"},
                {"rule": 2, "passed": False, "message": "too far"},
                {"rule": 3, "passed": True, "message": "fine"},
                {"rule": 4, "passed": None, "message": "no roll frequency"},
            ],
            "front_ride_frequency_hz": 0.85,
            "rear_ride_frequency_hz": 0.99,
            "rear_to_front_ride_frequency_ratio": 1.16,
            "stiffness_centre_behind_cg_m": 0.198,
            "stiffness_centre_behind_cg_fraction": 0.0705,
        }
    )
    html = readouts.readouts_html(
        readouts.Readouts(_modes(1.0442, 10.534), _modes(1.2, 11.0), pb, 2.815)
    )
    assert '<b id="olley-front-body-hz">1.044</b>' in html
    assert '<b id="olley-front-wheel-hz">10.53</b>' in html
    assert "PASS" in html and "FAIL" in html and "N/A" in html
    assert "ok &lt;b&gt;" in html  # API text is escaped
    assert "at infinity" in html and "-2.09 m (behind the CG)" in html
    assert 'data-passed="null"' in html


def test_status_banner_kinds() -> None:
    down = readouts.status_html("down", "Cannot reach the API at http://x (connection refused).")
    assert 'data-status="down"' in down and "API not reachable" in down
    ok = readouts.status_html("ok", "Connected")
    assert 'data-status="ok"' in ok
    assert "Setup rejected" in readouts.status_html("rejected", "body.x: must be > 0 kg")


def test_formatting() -> None:
    assert readouts.fmt_hz(1.04418) == "1.044"
    assert readouts.fmt_hz(10.534) == "10.53"
    assert readouts.fmt_centre(None, 2.8) == "at infinity (pure bounce)"
    assert readouts.fmt_centre(0.84, 2.8) == "+0.84 m (ahead of the CG)"


def test_half_car_line() -> None:
    from olley_shared.schemas.half_car import HalfCarModesResponse

    shape = {"bounce_m": 1.0, "pitch_rad": 0.0, "front_wheel_m": 0.1, "rear_wheel_m": 0.1}
    modes = HalfCarModesResponse.model_validate(
        {
            "modes": [
                {
                    "natural_frequency_hz": 1.1,
                    "damped_frequency_hz": 1.1 * (1 - 0.25**2) ** 0.5,
                    "damping_ratio": 0.25,
                    "undamped_frequency_hz": 1.13,
                    "shape": shape,
                    "character": "bounce",
                },
                {
                    "natural_frequency_hz": 11.5,
                    "damped_frequency_hz": 11.5 * (1 - 0.3**2) ** 0.5,
                    "damping_ratio": 0.3,
                    "undamped_frequency_hz": 12.0,
                    "shape": shape,
                    "character": "front wheel hop",
                },
            ]
        }
    )
    line = readouts.half_car_html(modes)
    assert '<b id="olley-hc0-hz">1.100</b>' in line and "front wheel hop" in line
    assert readouts.half_car_html(None) == ""


def test_an_undamped_modes_ratio_shows_as_zero_not_minus_zero() -> None:
    # An undamped mode's eigenvalue has a real part of ±1e-17 (rounding): ζ shows as 0.00.
    assert readouts.fmt_ratio(-1e-17) == "0.00" and readouts.fmt_ratio(1e-17) == "0.00"
    assert readouts.fmt_ratio(0.254) == "0.25" and readouts.fmt_ratio(-0.3) == "-0.30"
