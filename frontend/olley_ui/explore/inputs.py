"""What the Explore tab sweeps and the requests it makes of it (no threads, no requests sent:
:mod:`olley_ui.explore.runs` sends them).

The tab picks two of the half car's slider parameters (``"vehicle.front.spring_rate_n_per_m"``,
swept by the API under the dotted name ``"front.spring_rate_n_per_m"``), each with a range and a
number of values (an :class:`Axis`), an ISO 8608 road and a speed (both taken from the setup,
editable) and a limit on the r.m.s. suspension travel: its :class:`SweepInputs`.
:func:`sweep_request` makes the one ``POST /half-car/sweep`` of the grid and
:func:`current_request` the sweep of the current design alone (its own point on the carpet,
computed as the grid's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np
from olley_shared.schemas.road import Iso8608Model
from olley_shared.schemas.sweep import (
    FigureBounds,
    HalfCarSweepRequest,
)
from olley_shared.vocabulary import RoadClass
from pydantic import ValidationError

from olley_ui import setup as su
from olley_ui import sliders as sl

COMFORT: Final = "weighted_seat_acceleration_rms_m_s2"
"""The comfort figure (x): the Wk-weighted seat acceleration a_w [m/s²], the sweep's objective."""
ROAD_HOLDING: Final = "dynamic_to_static_load_ratio"
"""The road-holding figure (y): r.m.s. dynamic over static tire load of the worse axle [-]."""
TRAVEL: Final = "suspension_travel_rms_m"
"""The constrained figure: r.m.s. suspension travel of the worse axle [m]."""
N_MIN_CYCLES_PER_M = 0.01
N_MAX_CYCLES_PER_M = 10.0
"""The band of the random response, as the dashboard's report (Road & comfort tab)."""
MIN_VALUES = 2
MAX_VALUES = 25
"""Values per parameter: the carpet draws every line (2 × 25 × 25 points stay well below
uPlot's decimation threshold, four points per pixel of the chart's width)."""
DEFAULT_VALUES = 12
BACKGROUND_FROM_DESIGNS = 400
"""Grids of this many designs and more run as a background job with its progress (20 × 20 and
up); smaller ones answer in the request (a few tenths of a second)."""
DEFAULT_TRAVEL_LIMIT_MM = 20.0
TRAVEL_LIMIT_MAX_MM = 60.0
DEFAULT_PARAMETERS: Final = ("vehicle.rear.spring_rate_n_per_m", "vehicle.rear.damping_n_s_per_m")
"""The first pair: the springs and dampers of the rear axle, the default car's worse axle for
road holding (the y figure is the worse axle's: a sweep of the better axle alone moves it only
where that axle becomes the worse one)."""
PARAMETER_PATHS: Final[tuple[str, ...]] = tuple(
    s.path for s in sl.SLIDERS if s.path.startswith("vehicle.")
)
"""The sweepable parameters: every slider of the half car."""
DEFAULT_SPAN: Final[dict[str, tuple[float, float]]] = {
    "vehicle.sprung_mass_kg": (0.7, 1.4),
    "vehicle.pitch_radius_of_gyration_m": (0.8, 1.25),
    "vehicle.front_axle_to_cg_m": (0.8, 1.25),
    "vehicle.rear_axle_to_cg_m": (0.8, 1.25),
}
"""A new parameter's range, as factors of its current value (the axles' parameters: ½× to 2×)."""
AXLE_SPAN = (0.5, 2.0)


class SweepInputError(ValueError):
    """The tab's inputs make no sweep (the message says why, in words)."""


# --- Parameters -------------------------------------------------------------------------------


def sweep_name(path: str) -> str:
    """The sweep's name of a setup path: ``"vehicle.front.damping_n_s_per_m"`` →
    ``"front.damping_n_s_per_m"``."""
    return path.removeprefix("vehicle.")


def setup_path(name: str) -> str:
    """The setup path of a swept vehicle parameter (the inverse of :func:`sweep_name`)."""
    return f"vehicle.{name}"


def parameter_label(path: str) -> str:
    """The parameter in words with its axle, without the unit: ``"Front spring k_s"``."""
    spec = sl.SLIDER_BY_PATH[path]
    parts = path.split(".")
    return f"{parts[1].capitalize()} {spec.label.lower()}" if len(parts) == 3 else spec.label


def unit(path: str) -> str:
    """The unit the parameter is shown in (the slider's)."""
    return sl.SLIDER_BY_PATH[path].display_unit


PARAMETER_LABELS: Final[dict[str, str]] = {parameter_label(p): p for p in PARAMETER_PATHS}
"""The parameter pickers' options: the path of each label."""


def fmt_value(path: str, value_si: float) -> str:
    """A parameter's value in its slider's unit, e.g. ``"44 kN/m"``."""
    spec = sl.SLIDER_BY_PATH[path]
    return f"{value_si / spec.display_factor:.4g} {spec.display_unit}"


@dataclass(frozen=True)
class Axis:
    """One swept parameter: its range in the slider's unit and how many values."""

    path: str
    low: float
    high: float
    count: int

    def values(self) -> list[float]:
        """The values sent [SI]: ``count`` evenly spaced from ``low`` to ``high``, each on the
        slider's step (so that a design of the grid sets its slider exactly); duplicates that
        the rounding makes are dropped."""
        spec = sl.SLIDER_BY_PATH[self.path]
        shown = np.linspace(self.low, self.high, self.count)
        stepped = sorted({float(f"{round(v / spec.step) * spec.step:.10g}") for v in shown})
        return [float(f"{spec.to_si(v):.10g}") for v in stepped]


def default_axis(setup: su.Setup, path: str, count: int = DEFAULT_VALUES) -> Axis:
    """A parameter's default range around its current value (within its slider's range)."""
    spec = sl.SLIDER_BY_PATH[path]
    shown = su.get_value(setup, path) / spec.display_factor
    lo_f, hi_f = DEFAULT_SPAN.get(path, AXLE_SPAN)
    low, high = shown * lo_f, shown * hi_f
    if shown <= 0.0:  # (no damper): a quarter of the slider's range
        low, high = spec.minimum, spec.minimum + 0.25 * (spec.maximum - spec.minimum)
    return Axis(path, spec.to_display(spec.to_si(low)), spec.to_display(spec.to_si(high)), count)


@dataclass(frozen=True)
class SweepInputs:
    """What the tab's widgets ask for."""

    first: Axis
    second: Axis
    road_class: RoadClass
    speed_m_s: float
    travel_limit_m: float | None
    """The limit on the r.m.s. suspension travel of the worse axle [m]; None for none."""

    @property
    def axes(self) -> tuple[Axis, Axis]:
        return self.first, self.second


def default_inputs(setup: su.Setup) -> SweepInputs:
    """The tab's first inputs: :data:`DEFAULT_PARAMETERS` on the setup's road and speed."""
    road_class: RoadClass = setup.iso8608.road_class
    return SweepInputs(
        default_axis(setup, DEFAULT_PARAMETERS[0]),
        default_axis(setup, DEFAULT_PARAMETERS[1]),
        road_class,
        setup.speed_m_s,
        DEFAULT_TRAVEL_LIMIT_MM / 1000.0,
    )


# --- Requests ---------------------------------------------------------------------------------


def _rejected(error: ValidationError) -> SweepInputError:
    first = error.errors()[0]
    where = ".".join(str(p) for p in first["loc"])
    return SweepInputError(f"{where}: {first['msg']}")


def check_inputs(inputs: SweepInputs) -> None:
    """Raise :class:`SweepInputError` when the inputs make no sweep."""
    if inputs.first.path == inputs.second.path:
        raise SweepInputError("Pick two different parameters.")
    for i, axis in enumerate(inputs.axes, start=1):
        name = parameter_label(axis.path).lower()
        if not (math.isfinite(axis.low) and math.isfinite(axis.high)) or axis.low >= axis.high:
            raise SweepInputError(f"Parameter {i} ({name}): the range must go from low to high.")
        if not MIN_VALUES <= axis.count <= MAX_VALUES:
            raise SweepInputError(
                f"Parameter {i} ({name}): {MIN_VALUES} to {MAX_VALUES} values, not {axis.count}."
            )
        if len(axis.values()) < MIN_VALUES:
            raise SweepInputError(
                f"Parameter {i} ({name}): the range is narrower than two steps of its slider."
            )


def _constraints(inputs: SweepInputs) -> dict[str, FigureBounds]:
    limit = inputs.travel_limit_m
    return {TRAVEL: FigureBounds(max=limit)} if limit is not None else {}


def _request(
    setup: su.Setup, inputs: SweepInputs, parameters: dict[str, list[float]], *, grid: bool
) -> HalfCarSweepRequest:
    count = math.prod(len(v) for v in parameters.values())
    try:
        return HalfCarSweepRequest.model_validate(
            {
                "vehicle": setup.vehicle,
                "road": Iso8608Model(kind="iso8608", road_class=inputs.road_class),
                "speed_m_s": float(inputs.speed_m_s),
                "seat_position_m": 0.0,
                "n_min_cycles_per_m": N_MIN_CYCLES_PER_M,
                "n_max_cycles_per_m": N_MAX_CYCLES_PER_M,
                "parameters": parameters,
                "constraints": _constraints(inputs),
                "objective": COMFORT,
                "optimize": grid,
                "run": "background" if count >= BACKGROUND_FROM_DESIGNS else "foreground",
            }
        )
    except ValidationError as error:
        raise _rejected(error) from None


def sweep_request(setup: su.Setup, inputs: SweepInputs) -> HalfCarSweepRequest:
    """The sweep of the grid: the setup's half car with the two parameters swept, on the chosen
    ISO 8608 road at the chosen speed (seat over the CG, 0.01-10 cycle/m, as the dashboard's
    report), the travel limit as a constraint, the optimum of a_w asked for; in the background
    from :data:`BACKGROUND_FROM_DESIGNS` designs.

    Raises
    ------
    SweepInputError
        When the inputs make no sweep (or the shared schema refuses it), in words.
    """
    check_inputs(inputs)
    return _request(setup, inputs, {sweep_name(a.path): a.values() for a in inputs.axes}, grid=True)


def current_request(setup: su.Setup, inputs: SweepInputs) -> HalfCarSweepRequest:
    """The sweep of the setup's own design alone (its two parameters at their current values)
    on the same road, speed and limit: the current design's point, computed as the grid's."""
    parameters = {sweep_name(a.path): [float(su.get_value(setup, a.path))] for a in inputs.axes}
    return _request(setup, inputs, parameters, grid=False)
