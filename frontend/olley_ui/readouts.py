"""HTML of the dashboard's readouts and status banner (pure: strings in, strings out).

Every number shown comes from an API answer (``olley_shared.schemas``). Badges are words on a
coloured background, not emoji (headless Chromium and many school PCs have no emoji font).
Elements carry ``id`` attributes so that the end-to-end tests can read them.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from typing import Any, Literal

from olley_shared.schemas.full_car import FullCarModesResponse, FullCarRandomResponse
from olley_shared.schemas.half_car import (
    HalfCarModesResponse,
    HalfCarSimulationResponse,
    SignalExtremesOut,
)
from olley_shared.schemas.pitch_bounce import PitchBounceModesResponse
from olley_shared.schemas.quarter_car import QuarterCarModesResponse
from olley_shared.schemas.random_response import HalfCarRandomResponse, RideLimitingSpeedOut
from olley_shared.schemas.road import Iso8608ClassOut
from olley_shared.schemas.tire import TireNonuniformityResponse

StatusKind = Literal["connecting", "ok", "down", "rejected"]

FONT = "font-family: system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif;"

PAGE_STYLE_HTML = (
    "<style>.mantine-ScrollArea-viewport:has(#olley-status) { will-change: transform; }</style>"
)
"""A stylesheet for the page, sent once as an HTML element of the left panel.

It gives the left panel's scroll area a compositing layer of its own. Without one, the left
and right panels are painted into the page's full-window layer, and every small change in
either (the slider's thumb, the status line, a chart's title) re-rasters large tiles of that
layer. Under software rendering (SwiftShader, ``benchmarks/bench_frame_cost.py``), such a
frame cost the GPU process 62-72 ms instead of 25-28 ms. A browser that lacks ``:has`` just
skips the rule.
"""


def fmt_hz(value: float) -> str:
    """A frequency as shown: 3 decimals below 10 Hz, 2 above (e.g. ``1.044``, ``10.53``)."""
    return f"{value:.3f}" if abs(value) < 10.0 else f"{value:.2f}"


def fmt_ratio(value: float) -> str:
    """A damping ratio as shown: 2 decimals, and an undamped mode's ±1e-17 as 0.00 (not -0.00)."""
    return f"{abs(value):.2f}" if abs(value) < 0.005 else f"{value:.2f}"


def fmt_centre(x_m: float | None, wheelbase_m: float) -> str:
    """Where an oscillation centre lies, in words."""
    if x_m is None:
        return "at infinity (pure bounce)"
    if abs(x_m) < 0.005:
        return "at the CG"
    side = "ahead of" if x_m > 0 else "behind"
    return f"{x_m:+.2f} m ({side} the CG)"


def _json_bool(value: bool | None) -> str:
    return "null" if value is None else ("true" if value else "false")


def _badge(passed: bool | None) -> str:
    text, bg = {True: ("PASS", "#15803d"), False: ("FAIL", "#b91c1c"), None: ("N/A", "#6b7280")}[
        passed
    ]
    return (
        f'<span style="display:inline-block;min-width:38px;text-align:center;background:{bg};'
        f"color:white;border-radius:4px;padding:1px 5px;font-size:11px;font-weight:700;"
        f'letter-spacing:0.04em">{text}</span>'
    )


@dataclass(frozen=True)
class Readouts:
    """The API answers the readouts show."""

    front: QuarterCarModesResponse
    rear: QuarterCarModesResponse
    pitch_bounce: PitchBounceModesResponse
    wheelbase_m: float
    half_car: HalfCarModesResponse | None = None
    full_car: FullCarModesResponse | None = None
    """With the full car: its roll readouts, and Olley's rules of ``/full-car/modes`` (rule 4
    judged on the computed roll frequency)."""


def full_car_html(modes: FullCarModesResponse) -> str:
    """The full car's roll: its roll frequency and the front's share of the roll stiffness."""
    share = 100.0 * modes.front_roll_stiffness_share
    return (
        '<div style="font-weight:700;margin:6px 0 2px">Full car roll'
        ' <span style="font-weight:400;color:#6b7280">(7 dof, anti-roll bars)</span></div>'
        f'<div style="padding:1px 0">Roll frequency <b id="olley-roll-hz">'
        f"{fmt_hz(modes.roll_frequency_hz)}</b> Hz"
        f'<span style="color:#4b5563"> · front share of roll stiffness '
        f'<b id="olley-roll-share">{share:.1f}</b> %'
        f" ({modes.front_roll_stiffness_n_m_per_rad / 1000:.1f} / "
        f"{modes.rear_roll_stiffness_n_m_per_rad / 1000:.1f} kN·m/rad)</span></div>"
    )


def readouts_html(r: Readouts) -> str:
    """The readout block: quarter-car frequencies, coupled modes and Olley's rules."""

    def qc_cell(m: QuarterCarModesResponse, which: int, key: str) -> str:
        mode = m.modes[which]
        return (
            f'<td style="text-align:right;padding:2px 6px"><b id="olley-{key}-hz">'
            f"{fmt_hz(mode.natural_frequency_hz)}</b> Hz"
            f'<span style="color:#6b7280"> &nbsp;ζ <span id="olley-{key}-zeta">'
            f"{fmt_ratio(mode.damping_ratio)}</span></span></td>"
        )

    th = 'style="text-align:right;padding:2px 6px;color:#374151;font-weight:600"'
    rows = [
        f"<tr><td></td><th {th}>Front axle</th><th {th}>Rear axle</th></tr>",
        '<tr><td style="padding:2px 0">Body (ride)</td>'
        + qc_cell(r.front, 0, "front-body")
        + qc_cell(r.rear, 0, "rear-body")
        + "</tr>",
        '<tr><td style="padding:2px 0">Wheel hop</td>'
        + qc_cell(r.front, 1, "front-wheel")
        + qc_cell(r.rear, 1, "rear-wheel")
        + "</tr>",
    ]
    pb = r.pitch_bounce
    mode_rows = []
    for i, mode in enumerate(pb.modes):
        colour = "#ea580c" if mode.character == "bounce" else "#9333ea"
        mode_rows.append(
            f'<div style="padding:1px 0"><span style="color:{colour};font-weight:700">'
            f"{html.escape(mode.character.capitalize())}</span> "
            f'<b id="olley-mode{i}-hz">{fmt_hz(mode.frequency_hz)}</b> Hz'
            f'<span style="color:#4b5563"> · centre <span id="olley-mode{i}-centre">'
            f"{html.escape(fmt_centre(mode.oscillation_centre_m, r.wheelbase_m))}</span></span>"
            "</div>"
        )
    by_character = {m.character: m.frequency_hz for m in pb.modes}
    ratio_text = ""
    if "bounce" in by_character and "pitch" in by_character and by_character["pitch"] > 0:
        ratio_text = f"; f_bounce/f_pitch = {by_character['bounce'] / by_character['pitch']:.2f}"
    rules = []
    for rule in r.full_car.olley_rules if r.full_car is not None else pb.olley:
        rules.append(
            f'<div id="olley-rule{rule.rule}" data-passed="{_json_bool(rule.passed)}" '
            'style="display:flex;gap:6px;align-items:flex-start;padding:2px 0">'
            f"{_badge(rule.passed)}"
            f'<span style="font-size:12px;line-height:1.3"><b>Rule {rule.rule}.</b> '
            f"{html.escape(rule.message)}</span></div>"
        )
    return (
        f'<div style="{FONT}font-size:13px;color:#111827">'
        '<div style="font-weight:700;margin-bottom:2px">Quarter car of each axle'
        ' <span style="font-weight:400;color:#6b7280">(natural frequency, damping ratio)</span>'
        "</div>"
        f'<table style="border-collapse:collapse;width:100%">{"".join(rows)}</table>'
        '<div style="font-weight:700;margin:6px 0 2px">Pitch and bounce'
        ' <span style="font-weight:400;color:#6b7280">(ride rates: springs and tires in series'
        f"{ratio_text})</span></div>"
        f"{''.join(mode_rows)}{half_car_html(r.half_car)}"
        f"{full_car_html(r.full_car) if r.full_car is not None else ''}"
        '<div style="font-weight:700;margin:6px 0 2px">Olley\'s rules</div>'
        f"{''.join(rules)}</div>"
    )


def half_car_html(modes: HalfCarModesResponse | None) -> str:
    """One line with the four damped modes of the 4-dof half car (dampers included)."""
    if modes is None or not modes.modes:
        return ""
    parts = [
        f'{html.escape(m.character)} <b id="olley-hc{i}-hz">{fmt_hz(m.natural_frequency_hz)}</b>'
        f" Hz ζ {fmt_ratio(m.damping_ratio)}"
        for i, m in enumerate(modes.modes)
    ]
    return (
        '<div style="padding:1px 0;font-size:12px;color:#4b5563">Half car, 4 dof, with dampers: '
        + " · ".join(parts)
        + "</div>"
    )


def extremes_html(sim: HalfCarSimulationResponse) -> str:
    """The run's extremes per axle, from the API (found between the samples too): suspension
    travel, the largest tire force, the smallest total tire load, and when a tire leaves the
    ground."""
    e = sim.extremes
    td = 'style="text-align:right;padding:1px 6px"'
    th = 'style="text-align:right;padding:1px 6px;color:#374151;font-weight:600"'

    def travel(x: SignalExtremesOut, axle: str) -> str:
        return (
            f'<b id="olley-{axle}-travel-min-mm">{1000 * x.minimum:+.1f}</b> / '
            f'<b id="olley-{axle}-travel-max-mm">{1000 * x.maximum:+.1f}</b> mm'
        )

    def lowest_load(force: SignalExtremesOut, static_n: float, axle: str) -> str:
        return f'<b id="olley-{axle}-min-load-n">{static_n + force.minimum:.0f}</b> N'

    def leaves(time_s: float | None, axle: str) -> str:
        if time_s is None:
            return '<span style="color:#15803d">never</span>'
        return f'<b id="olley-{axle}-lift-off-s" style="color:#b91c1c">at {time_s:.3f} s</b>'

    rows = [
        (
            "Suspension travel, min / max",
            travel(e.front_suspension_travel_m, "front"),
            travel(e.rear_suspension_travel_m, "rear"),
        ),
        (
            "Largest tire force",
            f"{e.front_tire_force_n.maximum + sim.front_static_load_n:.0f} N",
            f"{e.rear_tire_force_n.maximum + sim.rear_static_load_n:.0f} N",
        ),
        (
            "Smallest tire load",
            lowest_load(e.front_tire_force_n, sim.front_static_load_n, "front"),
            lowest_load(e.rear_tire_force_n, sim.rear_static_load_n, "rear"),
        ),
        (
            "Tire leaves the ground",
            leaves(sim.front_lift_off_time_s, "front"),
            leaves(sim.rear_lift_off_time_s, "rear"),
        ),
    ]
    body = "".join(
        f'<tr><td style="padding:1px 0">{label}</td><td {td}>{front}</td><td {td}>{rear}</td></tr>'
        for label, front, rear in rows
    )
    return (
        f'<div style="{FONT}font-size:12.5px;color:#111827;padding:2px">'
        '<div style="font-weight:700;margin-bottom:1px">Over the whole run</div>'
        f'<table style="border-collapse:collapse;width:100%"><tr><td></td><th {th}>Front axle</th>'
        f"<th {th}>Rear axle</th></tr>{body}</table>"
        '<div style="font-size:11px;color:#6b7280;margin-top:2px">Found between the samples '
        "too, so they do not depend on the time step. Loads are both tires of the axle, static "
        "plus dynamic.</div></div>"
    )


FULL_CAR_CORNER_LABELS: dict[str, str] = {
    "front_left": "Front left",
    "front_right": "Front right",
    "rear_left": "Rear left",
    "rear_right": "Rear right",
}


def full_extremes_html(sim: Any) -> str:
    """The full car's run (a ``FullCarSimulationResponse``): per corner, the travel's extremes,
    the smallest tire load and when the tire leaves the ground; the body's largest roll."""
    td = 'style="text-align:right;padding:1px 5px"'
    th = 'style="text-align:right;padding:1px 5px;color:#374151;font-weight:600"'
    corners = list(FULL_CAR_CORNER_LABELS)
    e = sim.extremes

    def leaves(corner: str) -> str:
        time_s = sim.lift_off_time_s.get(corner)
        if time_s is None:
            return '<span style="color:#15803d">never</span>'
        return f'<b id="olley-{corner}-lift-off-s" style="color:#b91c1c">{time_s:.3f} s</b>'

    rows = [
        (
            "Travel min / max [mm]",
            [
                f"{1000 * e[f'{c}_suspension_travel_m'].minimum:+.0f} / "
                f"{1000 * e[f'{c}_suspension_travel_m'].maximum:+.0f}"
                for c in corners
            ],
        ),
        (
            "Smallest tire load [N]",
            [
                f"{getattr(sim.static_tire_load_n, c) + e[f'{c}_tire_force_n'].minimum:.0f}"
                for c in corners
            ],
        ),
        ("Tire leaves the ground", [leaves(c) for c in corners]),
    ]
    head = "".join(f"<th {th}>{FULL_CAR_CORNER_LABELS[c]}</th>" for c in corners)
    body = "".join(
        f'<tr><td style="padding:1px 0">{label}</td>'
        + "".join(f"<td {td}>{cell}</td>" for cell in cells)
        + "</tr>"
        for label, cells in rows
    )
    roll = e["roll_rad"]
    largest = max(abs(roll.minimum), abs(roll.maximum))
    return (
        f'<div style="{FONT}font-size:12.5px;color:#111827;padding:2px">'
        '<div style="font-weight:700;margin-bottom:1px">Over the whole run (full car)</div>'
        f'<div>Largest roll <b id="olley-full-max-roll-deg">{math.degrees(largest):.2f}</b>°'
        "</div>"
        f'<table style="border-collapse:collapse;width:100%"><tr><td></td>{head}</tr>{body}'
        "</table>"
        '<div style="font-size:11px;color:#6b7280;margin-top:2px">Found between the samples '
        "too. Loads are one tire's, static plus dynamic.</div></div>"
    )


def waiting_html(text: str = "Waiting for the API's first answer…") -> str:
    """Placeholder of the readouts before the first answer."""
    return (
        f'<div style="{FONT}font-size:13px;color:#6b7280;padding:6px 0">{html.escape(text)}</div>'
    )


def status_html(
    kind: StatusKind,
    text: str,
    detail: str = "",
    latency_ms: float | None = None,
    updates: int | None = None,
) -> str:
    """The status banner: a calm line when all is well, a coloured box when it is not.

    ``latency_ms``: time from the last slider change to its answers sent, shown on the calm
    line; ``updates``: how many setups have been drawn (kept in the page for the benchmark,
    which watches for the next one).
    """
    if kind == "ok":
        latency = (
            f' · updated in <span id="olley-latency-ms">{latency_ms:.0f}</span> ms'
            if latency_ms is not None
            else ""
        )
        count = f' data-updates="{updates}"' if updates is not None else ""
        return (
            f'<div id="olley-status" data-status="ok"{count} style="{FONT}font-size:11.5px;'
            'color:#166534;padding:2px 2px 4px">'
            '<span style="display:inline-block;width:8px;height:8px;border-radius:4px;'
            'background:#16a34a;margin-right:6px"></span>'
            f"{html.escape(text)}{latency}</div>"
        )
    bg, border, fg, title = {
        "connecting": ("#eff6ff", "#93c5fd", "#1e3a8a", "Connecting"),
        "down": ("#fef2f2", "#f87171", "#7f1d1d", "API not reachable"),
        "rejected": ("#fffbeb", "#f59e0b", "#78350f", "Setup rejected by the API"),
    }[kind]
    extra = (
        f'<div style="margin-top:3px;font-size:11.5px;opacity:0.9">{html.escape(detail)}</div>'
        if detail
        else ""
    )
    return (
        f'<div id="olley-status" data-status="{kind}" style="{FONT}background:{bg};'
        f"border:1px solid {border};border-left:5px solid {border};color:{fg};border-radius:6px;"
        'padding:6px 8px;font-size:12.5px;margin-bottom:4px">'
        f'<div style="font-weight:700">{title}</div>'
        f'<div id="olley-status-text">{html.escape(text)}</div>{extra}</div>'
    )


def speed_html(
    speed_m_s: float,
    wheelbase_m: float,
    excitation_hz: float | None,
    random: bool = False,
    known: bool = True,
) -> str:
    """The line under the speed slider: m/s, the wheelbase delay, the excited frequency.

    ``known``: False while the API's excitation frequency of this setup is not in yet.
    """
    if not known:
        exc = ""
    elif excitation_hz is not None:
        exc = f" · road excites <b>{fmt_hz(excitation_hz)} Hz</b>"
    elif random:
        exc = f" · a random road excites f = n·V, {0.01 * speed_m_s:.2g}–{10 * speed_m_s:.3g} Hz"
    else:
        exc = " · a step excites every frequency"
    return (
        f'<div id="olley-speed" style="{FONT}font-size:12px;color:#374151;padding:0 2px 4px">'
        f'= <b id="olley-speed-m-s">{speed_m_s:.2f}</b> m/s · rear wheel delay L/V = '
        f"{wheelbase_m / speed_m_s:.3f} s{exc}</div>"
    )


# --- Road & comfort ------------------------------------------------------------------------------

COMFORT_COLOURS: dict[str, str] = {
    "not uncomfortable": "#15803d",
    "a little uncomfortable": "#65a30d",
    "fairly uncomfortable": "#ca8a04",
    "uncomfortable": "#ea580c",
    "very uncomfortable": "#dc2626",
    "extremely uncomfortable": "#7f1d1d",
}
"""Badge colours of the ISO 2631-1 Annex C comfort scale, green to dark red."""
ABSORBED_POWER_TOLERANCE_W = 6.0
"""The 6 W absorbed-power tolerance (US Army / NATO Reference Mobility Model), for the words."""


def fmt_speed(speed_m_s: float) -> str:
    """A speed as km/h with m/s, e.g. ``"52 km/h (14.5 m/s)"``; walking pace keeps its digits,
    ``"1.7 km/h (0.47 m/s)"``."""
    if speed_m_s < 1.0:
        return f"{speed_m_s * 3.6:.2g} km/h ({speed_m_s:.2g} m/s)"
    return f"{speed_m_s * 3.6:.0f} km/h ({speed_m_s:.1f} m/s)"


def fmt_probability(p: float) -> str:
    """A probability as shown: a percentage, or "< 0.01 %" / "≈ 0" when tiny."""
    if p >= 1e-4:
        return f"{100.0 * p:.2f} %"
    if p >= 1e-9:
        return "< 0.01 %"
    return "≈ 0"


def _ride_limit_html(ride_limit: RideLimitingSpeedOut | None) -> str:
    """The ride-limiting speed and the API's words for it ("computing…" while it is None)."""
    if ride_limit is None:
        return '<span style="color:#6b7280">computing…</span>'
    limit = ""
    if ride_limit.speed_m_s is not None:
        speed = fmt_speed(ride_limit.speed_m_s)
        limit = f'<b id="olley-ride-limit">{html.escape(speed)}</b> '
    words_colour = "#b91c1c" if ride_limit.case == "below" else "#4b5563"
    limit += (
        f'<div id="olley-ride-limit-words" style="color:{words_colour};font-size:11.5px">'
        f"{html.escape(ride_limit.message)}</div>"
    )
    return limit


def _road_holding_rows(rr: HalfCarRandomResponse) -> str:
    """The road-holding table's rows: travel, dynamic load and lift-off of each axle."""
    td = 'style="text-align:right;padding:1px 6px"'
    th = 'style="text-align:right;padding:1px 6px;color:#374151;font-weight:600"'

    def row(label: str, front: str, rear: str) -> str:
        return (
            f'<tr><td style="padding:1px 0">{label}</td><td {td}>{front}</td>'
            f"<td {td}>{rear}</td></tr>"
        )

    f, r = rr.front, rr.rear
    return "".join(
        [
            f"<tr><td></td><th {th}>Front axle</th><th {th}>Rear axle</th></tr>",
            row(
                "Suspension travel, r.m.s.",
                f'<b id="olley-front-travel-mm">{1000 * f.suspension_travel_rms_m:.1f}</b> mm',
                f'<b id="olley-rear-travel-mm">{1000 * r.suspension_travel_rms_m:.1f}</b> mm',
            ),
            row(
                "Dynamic tire load / static",
                f'<b id="olley-front-load-ratio">{100 * f.dynamic_to_static_load_ratio:.1f}</b> %',
                f'<b id="olley-rear-load-ratio">{100 * r.dynamic_to_static_load_ratio:.1f}</b> %',
            ),
            row(
                '<span style="color:#6b7280">(r.m.s. / static, both tires)</span>',
                f'<span style="color:#6b7280">{f.dynamic_tire_load_rms_n:.0f} / '
                f"{f.static_tire_load_n:.0f} N</span>",
                f'<span style="color:#6b7280">{r.dynamic_tire_load_rms_n:.0f} / '
                f"{r.static_tire_load_n:.0f} N</span>",
            ),
            row(
                "Tire lift-off probability",
                f'<b id="olley-front-lift-off">{fmt_probability(f.lift_off_probability)}</b>',
                f'<b id="olley-rear-lift-off">{fmt_probability(r.lift_off_probability)}</b>',
            ),
        ]
    )


def comfort_html(
    rr: HalfCarRandomResponse,
    road_label: str,
    speed_m_s: float,
    ride_limit: RideLimitingSpeedOut | None,
) -> str:
    """The comfort verdict and the road-holding figures of a half-car random response.

    ``ride_limit``: the API's ride-limiting speed, or None while it is still being computed (it
    is the slower request). Where it lies below or above the searched range is said in words.
    """
    colour = COMFORT_COLOURS.get(rr.comfort, "#374151")
    words = (
        f'<span id="olley-comfort-words" style="display:inline-block;background:{colour};'
        'color:white;border-radius:4px;padding:1px 7px;font-weight:700;font-size:12px">'
        f"{html.escape(rr.comfort)}</span>"
    )
    power = rr.absorbed_power_w
    over = power > ABSORBED_POWER_TOLERANCE_W
    power_words = (
        '<b style="color:#b91c1c">above</b>' if over else '<b style="color:#15803d">below</b>'
    )
    limit = _ride_limit_html(ride_limit)
    holding = _road_holding_rows(rr)
    return (
        f'<div style="{FONT}font-size:12.5px;color:#111827;padding:2px">'
        f'<div style="color:#4b5563;margin-bottom:3px">{html.escape(road_label)} at '
        f"{html.escape(fmt_speed(speed_m_s))}, seat over the CG</div>"
        '<div style="display:flex;align-items:baseline;gap:8px;flex-wrap:wrap">'
        "<span>a<sub>w</sub> (Wk-weighted r.m.s.)</span>"
        f'<b id="olley-aw" style="font-size:16px">{rr.weighted_seat_acceleration_rms_m_s2:.3f}</b>'
        f" m/s² {words}</div>"
        f'<div style="color:#4b5563">unweighted r.m.s. {rr.seat_acceleration_rms_m_s2:.3f} m/s²'
        f" · pitch {rr.pitch_acceleration_rms_rad_s2:.3f} rad/s²</div>"
        f'<div style="margin-top:3px">Absorbed power <b id="olley-absorbed-w">{power:.2f}</b> W, '
        f"{power_words} the 6 W tolerance</div>"
        f"<div>Ride-limiting speed (6 W): {limit}</div>"
        '<div style="font-weight:700;margin:6px 0 1px">Road holding</div>'
        f'<table style="border-collapse:collapse;width:100%">{holding}</table>'
        '<div style="font-size:11px;color:#6b7280;margin-top:2px">Gaussian load: lift-off '
        "when the dynamic load falls below minus the static load.</div></div>"
    )


def full_car_random_html(
    rr: FullCarRandomResponse, road_label: str, coherence_label: str, speed_m_s: float
) -> str:
    """The full car's comfort and road-holding figures on two random tracks, per corner."""
    colour = COMFORT_COLOURS.get(rr.comfort, "#374151")
    words = (
        f'<span style="display:inline-block;background:{colour};color:white;border-radius:4px;'
        f'padding:1px 7px;font-weight:700;font-size:12px">{html.escape(rr.comfort)}</span>'
    )
    td = 'style="text-align:right;padding:1px 5px"'
    th = 'style="text-align:right;padding:1px 5px;color:#374151;font-weight:600"'
    corners = list(FULL_CAR_CORNER_LABELS)
    head = "".join(f"<th {th}>{FULL_CAR_CORNER_LABELS[c]}</th>" for c in corners)

    def row(label: str, key: str, cells: list[str]) -> str:
        tds = "".join(
            f'<td {td} id="olley-full-{key}-{c}">{cell}</td>'
            for c, cell in zip(corners, cells, strict=True)
        )
        return f'<tr><td style="padding:1px 0">{label}</td>{tds}</tr>'

    travel = rr.suspension_travel_rms_m
    ratio = rr.dynamic_to_static_load_ratio
    lift = rr.lift_off_probability
    table = "".join(
        [
            f"<tr><td></td>{head}</tr>",
            row(
                "Travel r.m.s. [mm]",
                "travel",
                [f"{1000 * getattr(travel, c):.1f}" for c in corners],
            ),
            row(
                "Dynamic / static load [%]",
                "load",
                [f"{100 * getattr(ratio, c):.1f}" for c in corners],
            ),
            row(
                "Lift-off probability",
                "lift",
                [html.escape(fmt_probability(getattr(lift, c))) for c in corners],
            ),
        ]
    )
    return (
        f'<div id="olley-full-random" style="{FONT}font-size:12.5px;color:#111827;padding:2px">'
        f'<div style="color:#4b5563;margin-bottom:3px">{html.escape(road_label)}, '
        f"{html.escape(coherence_label[:1].lower() + coherence_label[1:])}, "
        f"at {html.escape(fmt_speed(speed_m_s))}; "
        "the driver's seat</div>"
        '<div style="display:flex;align-items:baseline;gap:8px;flex-wrap:wrap">'
        "<span>a<sub>w</sub></span>"
        f'<b id="olley-full-aw" style="font-size:15px">'
        f"{rr.weighted_seat_acceleration_rms_m_s2:.3f}</b> m/s² {words}</div>"
        f'<div style="color:#4b5563">roll <b id="olley-full-roll-acc">'
        f"{rr.roll_acceleration_rms_rad_s2:.3f}</b> rad/s² · pitch "
        f"{rr.pitch_acceleration_rms_rad_s2:.3f} rad/s² r.m.s. · absorbed power "
        f"{rr.absorbed_power_w:.2f} W</div>"
        f'<table style="border-collapse:collapse;width:100%;margin-top:4px">{table}</table></div>'
    )


def road_class_html(classes: list[Iso8608ClassOut], road_class: str) -> str:
    """One line: the chosen ISO 8608 class's Gd(n0) and bounds, from the API."""
    for c in classes:
        if c.road_class == road_class:
            return (
                f'<div style="{FONT}font-size:11.5px;color:#4b5563;padding:0 2px 4px">'
                f"Class {c.road_class}: Gd(0.1 cycle/m) = {c.gd_n0_m3 * 1e6:.0f}·10⁻⁶ m³ "
                f"(bounds {c.lower_m3 * 1e6:.0f}–{c.upper_m3 * 1e6:.0f}), w = 2</div>"
            )
    return ""


def tire_html(axles: list[tuple[str, TireNonuniformityResponse]], speed_m_s: float) -> str:
    """The tire table: forces at the current speed, and the critical speeds of each axle."""
    if not axles:
        return ""
    first = axles[0][1]
    th = 'style="text-align:right;padding:1px 6px;color:#374151;font-weight:600"'
    td = 'style="text-align:right;padding:1px 6px"'
    forces = "".join(
        f"<tr><td {td}>{h.order}</td><td {td}>{h.frequency_hz:.2f} Hz</td>"
        f"<td {td}>{h.force_n:.0f} N</td></tr>"
        for h in first.harmonics
    )
    # One row per order, one column per (axle, mode): the speed at which order k meets it.
    columns: list[tuple[str, str, float]] = []
    speeds: dict[tuple[int, str, str], float] = {}
    for axle, answer in axles:
        for c in answer.critical_speeds:
            if (axle, c.mode, c.mode_frequency_hz) not in columns:
                columns.append((axle, c.mode, c.mode_frequency_hz))
            speeds[(c.order, axle, c.mode)] = c.speed_m_s
    columns.sort(key=lambda col: (col[1] != "body", col[0] != "front"))
    head = "".join(
        f"<th {th}>{html.escape(axle)} {html.escape(mode)}<br>"
        f'<span style="font-weight:400;color:#6b7280">{f_hz:.2f} Hz</span></th>'
        for axle, mode, f_hz in columns
    )
    body_rows = []
    for h in first.harmonics:
        cells = []
        for axle, mode, _f in columns:
            v = speeds.get((h.order, axle, mode))
            if v is None:
                cells.append(f"<td {td}>–</td>")
                continue
            near = abs(v - speed_m_s) <= 0.1 * speed_m_s
            style = "text-align:right;padding:1px 6px" + (
                ";background:#fef3c7;font-weight:700" if near else ""
            )
            cells.append(f'<td style="{style}">{v * 3.6:.0f}</td>')
        body_rows.append(f"<tr><td {td}>{h.order}</td>{''.join(cells)}</tr>")
    return (
        f'<div id="olley-tire" style="{FONT}font-size:12.5px;color:#111827;padding:2px">'
        f"<div>Wheel turns at <b>{first.wheel_rotation_hz:.2f} Hz</b> at "
        f"{html.escape(fmt_speed(speed_m_s))}; imbalance force "
        f"<b>{first.imbalance_force_n:.0f} N</b> at that frequency.</div>"
        '<table style="border-collapse:collapse;margin:3px 0">'
        f"<tr><th {th}>order k</th><th {th}>frequency</th><th {th}>radial force</th></tr>"
        f"{forces}</table>"
        '<div style="font-weight:700;margin:4px 0 1px">Critical speeds [km/h] '
        '<span style="font-weight:400;color:#6b7280">(order k meets a mode at V = 2πR f/k; '
        "highlighted: within 10 % of the current speed)</span></div>"
        '<table id="olley-critical" style="border-collapse:collapse;width:100%">'
        f"<tr><th {th}>k</th>{head}</tr>{''.join(body_rows)}</table></div>"
    )


def ride_note_html(over_comfort_hz: list[float], over_janeway_hz: list[float]) -> str:
    """The line under the ride plot: how the comparison is made, and which bands exceed."""

    def bands(values: list[float]) -> str:
        return ", ".join(f"{v:g}" for v in values) + " Hz"

    verdicts = []
    if over_janeway_hz:
        verdicts.append(f"above Janeway at {bands(over_janeway_hz)}")
    if over_comfort_hz:
        verdicts.append(f"above ISO reduced comfort at {bands(over_comfort_hz)}")
    verdict = (
        "; ".join(verdicts)[:1].upper() + "; ".join(verdicts)[1:] + "."
        if verdicts
        else "Every band is below both comfort limits."
    )
    return (
        f'<div style="{FONT}font-size:11px;color:#6b7280;padding:0 2px">'
        f'<span id="olley-ride-verdict" style="color:#111827;font-weight:600">'
        f"{html.escape(verdict)}</span> The API's r.m.s. seat acceleration in each third-octave "
        "band, against the limits as r.m.s. values: the ISO 2631 (1978) boundaries are band "
        "r.m.s. values; Janeway's sinusoid amplitude A is drawn as its r.m.s. A/√2.</div>"
    )


def comfort_rejected_html(messages: list[str]) -> str:
    """What the Road & comfort tab says when the API refuses its requests for this setup."""
    return (
        f'<div id="olley-comfort-rejected" style="{FONT}background:#fffbeb;border:1px solid '
        "#f59e0b;border-left:5px solid #f59e0b;color:#78350f;border-radius:6px;padding:6px 8px;"
        'font-size:12.5px"><div style="font-weight:700">Not computed for this setup</div>'
        f"<div>{html.escape(' '.join(messages))}</div></div>"
    )
