"""The share link: a setup as a URL query string and back.

:func:`setup_to_query` writes every slider and choice that differs from the default by its path
in the setup (``vehicle.sprung_mass_kg=1500&road_kind=sine``); :func:`setup_from_query` reads
such a query, or the flat keys of older links (:data:`LEGACY_KEYS`), and says in words what it
ignored or clamped. The drawing-only motion scale rides along as ``motion_scale``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any, Final
from urllib.parse import parse_qsl, urlencode

from olley_ui.setup import CHOICES, Setup, get_value, set_value, with_tire_source
from olley_ui.sliders import SLIDER_BY_PATH

MOTION_SCALE_RANGE = (1.0, 10.0)
"""Range of the drawing-only motion scale [×]."""

LEGACY_KEYS: Final[dict[str, tuple[str, ...]]] = {
    **{
        f"{axle}_{name}": (f"vehicle.{axle}.{name}",)
        for axle in ("front", "rear")
        for name in (
            "unsprung_mass_kg",
            "spring_rate_n_per_m",
            "damping_n_s_per_m",
            "tire_rate_n_per_m",
        )
    },
    **{
        name: (f"vehicle.{name}",)
        for name in (
            "sprung_mass_kg",
            "pitch_radius_of_gyration_m",
            "front_axle_to_cg_m",
            "rear_axle_to_cg_m",
        )
    },
    "road_height_m": ("bump.height_m", "pothole.depth_m", "step.height_m", "sine.amplitude_m"),
    "road_length_m": ("bump.length_m", "pothole.length_m"),
    "road_rise_length_m": ("step.rise_length_m",),
    "road_wavelength_m": ("sine.wavelength_m",),
    "road_class": ("iso8608.road_class",),
    "psd_g_m3": ("power_law.g_m3",),
    "psd_waviness": ("power_law.p1",),
    "tire_rolling_radius_m": ("tire.rolling_radius_m",),
    "tire_imbalance_kg_m": ("tire.imbalance_kg_m",),
    "tire_radial_runout_m": ("tire.radial_runout_m",),
    "tire_radial_rate_n_per_m": ("tire.tire_rate_n_per_m",),
}
"""The flat keys of older share links (one key per slider, one height for every road) and the
setup paths each one sets, so that such links still open."""


def motion_scale_from_query(query: str) -> float:
    """The drawing-only ``motion_scale`` of a share link (1 when absent or invalid)."""
    for key, raw in parse_qsl(query.lstrip("?")):
        if key == "motion_scale":
            try:
                value = float(raw)
            except ValueError:
                return 1.0
            if math.isfinite(value):
                return min(max(value, MOTION_SCALE_RANGE[0]), MOTION_SCALE_RANGE[1])
    return 1.0


def _link_paths() -> Iterable[str]:
    yield from CHOICES
    yield from SLIDER_BY_PATH


def setup_to_query(setup: Setup, *, motion_scale: float = 1.0) -> str:
    """The URL query string that reopens ``setup``: every slider and choice that differs from
    the default, by path.

    Values in SI with up to 6 significant digits, e.g.
    ``vehicle.sprung_mass_kg=1500&road_kind=sine``; the drawing-only motion scale is appended
    as ``motion_scale`` when it is not 1.
    """
    default = Setup()
    items: list[tuple[str, str]] = []
    for path in _link_paths():
        value = get_value(setup, path)
        if value == get_value(default, path):
            continue
        items.append((path, value if isinstance(value, str) else f"{value:.6g}"))
    if motion_scale != 1.0:
        items.append(("motion_scale", f"{motion_scale:g}"))
    return urlencode(items)


def _parse(path: str, key: str, raw: str) -> tuple[Any, str | None]:
    """The value of one link parameter for ``path``, and a problem in words (or None)."""
    allowed = CHOICES.get(path)
    if allowed is not None:
        if raw in allowed:
            return raw, None
        return None, f"{key}={raw!r} is not one of {', '.join(allowed)}"
    try:
        value = float(raw)
    except ValueError:
        return None, f"{key}={raw!r} is not a number"
    if not math.isfinite(value):
        return None, f"{key}={raw!r} is not a finite number"
    low, high = SLIDER_BY_PATH[path].range_si
    if not low - 1e-9 * abs(low) <= value <= high + 1e-9 * abs(high):
        clamped = min(max(value, low), high)
        problem = (
            f"{key}={value:g} is outside the slider's range [{low:g}, {high:g}]; using {clamped:g}"
        )
        return clamped, problem
    return value, None


def setup_from_query(
    query: str | Mapping[str, str], base: Setup | None = None
) -> tuple[Setup, list[str]]:
    """Parse a share URL's query string (with or without the leading ``?``) into a Setup.

    The keys are the paths of :func:`setup_to_query`, or the flat keys of older links
    (:data:`LEGACY_KEYS`). Unknown keys, unparsable numbers and values outside a slider's range
    are ignored or clamped, and each such problem is reported in plain words; the other fields
    keep ``base`` (default: the default Setup).

    Returns
    -------
    setup : Setup
        The setup the URL describes.
    problems : list of str
        One sentence per ignored or clamped parameter (empty when the URL was clean).
    """
    if isinstance(query, str):
        pairs = parse_qsl(query.lstrip("?"), keep_blank_values=True)
    else:
        pairs = list(query.items())
    setup = base if base is not None else Setup()
    problems: list[str] = []
    known = set(_link_paths())
    for key, raw in pairs:
        paths = (key,) if key in known else LEGACY_KEYS.get(key, ())
        for i, path in enumerate(paths):  # (other parameters of the page are not ours)
            value, problem = _parse(path, key, raw)
            if problem is not None and i == 0:
                problems.append(problem)
            if value is not None:
                setup = (
                    with_tire_source(setup, value)
                    if path == "tire_force_source"
                    else set_value(setup, path, value)
                )
    return setup, problems
