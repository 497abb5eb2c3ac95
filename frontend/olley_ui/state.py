"""The dashboard's setup: what one browser tab has chosen, held in the shared request models.

Pure Python (no viser, no HTTP). A :class:`Setup` is one frozen snapshot of a tab's choices. It
holds the shared pydantic models (``olley_shared.schemas``) that the tab's report request is
made of: the :class:`HalfCarVehicle`, a road of each kind (the chosen one is the simulation's),
a road PSD model of each kind (the chosen one is the random response's and the random road's)
and the tire's :class:`TireParameters`. Each slider names the field it drives by its path in
the setup (``"vehicle.front.spring_rate_n_per_m"``, ``"sine.wavelength_m"``), and
:func:`get_value` and :func:`set_value` read and write a field by that path; the share link is
those paths too.

:func:`report_request` turns a setup into the one ``HalfCarReportRequest`` of the slider path.
Axle quantities are axle totals, both wheels together, as in the half-car schema; the quarter
car of each axle, the pitch-bounce vehicle and every other number come from the API.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import reduce
from typing import Any, Final, Literal, get_args
from urllib.parse import parse_qsl, urlencode

from olley_shared.schemas.full_car import FullCarAxle, FullCarVehicle
from olley_shared.schemas.half_car import (
    Axle,
    BumpRoad,
    HalfCarVehicle,
    PotholeRoad,
    RandomRoad,
    SineRoad,
    StepRoad,
)
from olley_shared.schemas.report import (
    FULL_CAR_SECTIONS,
    REPORT_SECTIONS,
    HalfCarReportRequest,
    ReportFullCar,
    ReportRandom,
    ReportSection,
    ReportSimulation,
    ReportStudy,
)
from olley_shared.schemas.road import Iso8608Model, PowerLawModel, PsdModel
from olley_shared.schemas.tire import TireParameters
from olley_shared.vocabulary import (
    PSD_KINDS,
    QUARTER_CAR_PARAMETERS,
    ROAD_CLASSES,
    ROAD_KINDS,
    STEP_RISE_LENGTH_M,
    PsdKind,
    QuarterCarParameter,
    RoadKind,
    TrackCoherence,
    Tracks,
)
from pydantic import BaseModel

DASHBOARD_ROAD_KINDS: Final[tuple[RoadKind, ...]] = tuple(k for k in ROAD_KINDS if k != "samples")
"""The roads a person picks in the dashboard: every road kind but a measured profile."""
ROAD_LABELS: Final[dict[RoadKind, str]] = {
    "bump": "Bump",
    "pothole": "Pothole",
    "step": "Step up",
    "sine": "Sine wave (wavelength λ)",
    "random": "Random (road PSD below)",
}
TireForceSource = Literal["free_runout", "loaded_runout", "force"]
TIRE_FORCE_SOURCES: Final[tuple[TireForceSource, ...]] = ("free_runout", "loaded_runout", "force")
"""Where the first radial-force harmonic comes from: a free (dimensional) runout, a loaded
radial runout (each with the tire rate and the lecture's rule for it), or the force itself."""
StudyParameter = Literal["none"] | QuarterCarParameter
STUDY_PARAMETERS: Final[tuple[StudyParameter, ...]] = ("none", *QUARTER_CAR_PARAMETERS)
STUDY_LABELS: Final[dict[StudyParameter, str]] = {
    "none": "Off",
    "unsprung_mass_kg": "Unsprung mass",
    "spring_rate_n_per_m": "Spring stiffness",
    "damping_n_s_per_m": "Damping",
}
ModelKind = Literal["half", "full"]
MODEL_KINDS: Final[tuple[ModelKind, ...]] = ("half", "full")
MODEL_LABELS: Final[dict[ModelKind, str]] = {"half": "Half car", "full": "Full car"}
"""The vehicle model of the 3D view and of the roll readouts: the half car (the side view) or
the 7-dof full car with roll (``/full-car/...``)."""
ROAD_TRACKS: Final[tuple[Tracks, ...]] = ("both", "left", "right")
TRACK_LABELS: Final[dict[Tracks, str]] = {
    "both": "Both tracks",
    "left": "Left wheels only",
    "right": "Right wheels only",
}
"""Which wheels of the full car the road (bump, pothole, step, sine) is under."""
TRACK_COHERENCES: Final[tuple[TrackCoherence, ...]] = get_args(TrackCoherence)
COHERENCE_LABELS: Final[dict[TrackCoherence, str]] = {
    "identical": "Identical tracks",
    "independent": "Independent tracks",
    "isotropic": "Isotropic surface (Dodds & Robson)",
}
"""How the full car's left and right random tracks relate (its random response)."""
DRIVER_SEAT_Y_M: Final = 0.35
"""The seat of the full car's curves and random response: the driver's, 0.35 m left of the
centre line (a left-hand-drive car; half a seat's spacing of some 0.7 m), over the CG: there
the body's roll is felt as well as its bounce."""
CHOICES: Final[dict[str, tuple[str, ...]]] = {
    "model": MODEL_KINDS,
    "full.tracks": ROAD_TRACKS,
    "full.coherence": TRACK_COHERENCES,
    "road_kind": DASHBOARD_ROAD_KINDS,
    "psd_kind": PSD_KINDS,
    "iso8608.road_class": ROAD_CLASSES,
    "study_parameter": STUDY_PARAMETERS,
    "tire_force_source": TIRE_FORCE_SOURCES,
}
"""The setup's choices (dropdowns) by path, and their allowed values (for share links)."""

BUMP_START_M = 3.0
"""Distance from the front wheel's start to the obstacle [m] (the car settles on flat road)."""
SETTLE_TIME_S = 3.5
"""Time simulated after the rear wheel has passed the obstacle [s]."""
SINE_DURATION_S = 6.0
"""Simulated duration on a sine road [s]."""
RANDOM_DURATION_S = 8.0
"""Simulated duration on a random road [s]."""
RANDOM_SEED = 1
"""Seed of the random road of the animation (the same seed gives the same road)."""
RANDOM_STEP_M = 0.05
"""Sample spacing of the random road [m] (up to 10 cycle/m, the band of the random response)."""
RESPONSE_POINTS = 400
"""Points of the random-response grid: 0.01-10 cycle/m on a log grid (the PSD plot)."""
ISO2631_EXPOSURE_H = 1.0
"""Exposure time of the ISO 2631 (1978) boundaries drawn on the ride plot [h]."""
TIME_STEP_S = 0.005
"""Output time step of the simulation [s] (wheel hop at ~10 Hz: 20 samples per period)."""
FREQUENCY_GRID: Final[dict[str, Any]] = {
    "f_min_hz": 0.1,
    "f_max_hz": 30.0,
    "points": 300,
    "spacing": "log",
}
"""Frequency grid of every curve: 0.1 to 30 Hz covers the body (~1 Hz) and wheel-hop (~10 Hz)
modes of road vehicles (lecture: ride is 0-25 Hz)."""
STUDY_GRID: Final[dict[str, Any]] = {
    "f_min_hz": 0.1,
    "f_max_hz": 30.0,
    "points": 200,
    "spacing": "log",
}
LATER_SECTIONS: Final[tuple[ReportSection, ...]] = (
    "parameter_study",
    "ride_limit",
    "full_car_random_response",
)
"""The sections asked for in a change's later request, once the sliders rest: the
ride-limiting speed (a search over speeds, some 8 ms), the parameter study (five frequency
responses, the largest section: a quarter of the report's bytes) and the full car's random
response (two tracks and their coherence, some 12 ms: as long as the half car's whole report)."""
SLIDER_SECTIONS: Final[tuple[ReportSection, ...]] = tuple(
    s for s in REPORT_SECTIONS if s not in LATER_SECTIONS
)
"""The sections of a change's report: everything else the dashboard shows."""


def _axle(unsprung_kg: float, spring_n_per_m: float, damping_n_s_per_m: float) -> Axle:
    return Axle(
        unsprung_mass_kg=unsprung_kg,
        spring_rate_n_per_m=spring_n_per_m,
        damping_n_s_per_m=damping_n_s_per_m,
        tire_rate_n_per_m=400_000.0,
        tire_damping_n_s_per_m=0.0,
    )


def _default_vehicle() -> HalfCarVehicle:
    return HalfCarVehicle(
        sprung_mass_kg=1400.0,
        pitch_radius_of_gyration_m=1.2,
        front_axle_to_cg_m=1.15,
        rear_axle_to_cg_m=1.45,
        front=_axle(80.0, 44_000.0, 3_200.0),
        rear=_axle(75.0, 46_000.0, 2_800.0),
    )


@dataclass(frozen=True)
class FullCarExtras:
    """What the full car adds to the half car of the setup (the rest is derived from it)."""

    front_track_m: float = 1.50
    rear_track_m: float = 1.48
    roll_radius_of_gyration_m: float = 0.70
    """I_x = m_s r_x²: with no anti-roll bar the default car's roll frequency is close to its
    bounce and pitch frequencies (Olley's rule 4 passes); a stiff bar makes it fail."""
    front_anti_roll_bar_n_m_per_rad: float = 0.0
    rear_anti_roll_bar_n_m_per_rad: float = 0.0
    tracks: Tracks = "both"
    """Which wheels the road is under (a random road is under both)."""
    coherence: TrackCoherence = "isotropic"
    """How the left and right tracks of the random response relate."""


@dataclass(frozen=True)
class Setup:
    """Everything one browser tab has chosen, in SI units (see the module docstring).

    The default road is a speed hump of 8 cm over 3.7 m taken at 30 km/h (a common
    traffic-calming profile): it excites the body near 2 Hz, so the motion is plain to see.
    """

    vehicle: HalfCarVehicle = field(default_factory=_default_vehicle)
    roll_frequency_hz: float = 0.0
    """Roll frequency for Olley's rule 4 [Hz]; 0 means unknown (rule 4 not assessed)."""
    speed_m_s: float = 30.0 / 3.6
    road_kind: RoadKind = "bump"
    """Which road the car drives: one of :data:`DASHBOARD_ROAD_KINDS`."""
    bump: BumpRoad = field(
        default_factory=lambda: BumpRoad(
            kind="bump", height_m=0.08, length_m=3.7, start_m=BUMP_START_M
        )
    )
    pothole: PotholeRoad = field(
        default_factory=lambda: PotholeRoad(
            kind="pothole", depth_m=0.08, length_m=3.7, start_m=BUMP_START_M
        )
    )
    step: StepRoad = field(
        default_factory=lambda: StepRoad(
            kind="step", height_m=0.08, start_m=BUMP_START_M, rise_length_m=STEP_RISE_LENGTH_M
        )
    )
    sine: SineRoad = field(
        default_factory=lambda: SineRoad(kind="sine", amplitude_m=0.08, wavelength_m=8.0)
    )
    psd_kind: PsdKind = "iso8608"
    """Road PSD of the random response and of the random road: an ISO 8608 class or a power law."""
    iso8608: Iso8608Model = field(
        default_factory=lambda: Iso8608Model(kind="iso8608", road_class="C")
    )
    power_law: PowerLawModel = field(
        default_factory=lambda: PowerLawModel(
            kind="power_law", g_m3=256e-6, n0_cycles_per_m=0.1, p1=2.0
        )
    )
    """S(n) = G (n/n0)^-w at n0 = 0.1 cycle/m (class C's geometric mean by default)."""
    tire: TireParameters = field(
        default_factory=lambda: TireParameters(
            rolling_radius_m=0.3,
            imbalance_kg_m=0.004,
            radial_runout_m=0.0005,
            radial_runout_kind="free",
            tire_rate_n_per_m=200_000.0,
            harmonics=4,
        )
    )
    """One wheel's tire, its first harmonic from a runout (see ``tire_force_source``)."""
    tire_force_source: TireForceSource = "free_runout"
    tire_first_harmonic_force_n: float = 100.0
    """The first harmonic when ``tire_force_source`` is ``"force"`` [N]."""
    study_parameter: StudyParameter = "unsprung_mass_kg"
    model: ModelKind = "half"
    """The half car or the full car (see :func:`full_car_vehicle`)."""
    full: FullCarExtras = field(default_factory=FullCarExtras)

    @property
    def wheelbase_m(self) -> float:
        """L = l_f + l_r [m]."""
        return self.vehicle.front_axle_to_cg_m + self.vehicle.rear_axle_to_cg_m


# --- Fields by path ---------------------------------------------------------------------------


def get_value(setup: Setup, path: str) -> Any:
    """The value at ``path`` (e.g. ``"vehicle.front.spring_rate_n_per_m"``)."""
    return reduce(getattr, path.split("."), setup)


def _with(obj: Any, name: str, value: Any) -> Any:
    if not hasattr(obj, name):
        raise KeyError(name)
    if isinstance(obj, BaseModel):
        return obj.model_copy(update={name: value})
    return dataclasses.replace(obj, **{name: value})


def _set(obj: Any, names: Sequence[str], value: Any) -> Any:
    if len(names) == 1:
        return _with(obj, names[0], value)
    return _with(obj, names[0], _set(getattr(obj, names[0]), names[1:], value))


def set_value(setup: Setup, path: str, value: Any) -> Setup:
    """A copy of ``setup`` with the field at ``path`` set to ``value``.

    The models are copied, not validated again: the API validates the request and answers a
    value it refuses with its own message.
    """
    return _set(setup, path.split("."), value)  # type: ignore[no-any-return]


def set_values(setup: Setup, values: Mapping[str, Any]) -> Setup:
    """``setup`` with several fields set by path."""
    for path, value in values.items():
        setup = set_value(setup, path, value)
    return setup


def with_tire_source(setup: Setup, source: TireForceSource) -> Setup:
    """``setup`` with the first harmonic taken from ``source`` (a runout's kind goes into the
    tire model)."""
    setup = set_value(setup, "tire_force_source", source)
    if source != "force":
        setup = set_value(setup, "tire.radial_runout_kind", source.removesuffix("_runout"))
    return setup


def setup_from_half_car(
    vehicle: HalfCarVehicle, roll_frequency_hz: float | None, base: Setup
) -> Setup:
    """The setup of a preset: its half car (and roll frequency) over ``base``'s road and speed."""
    return dataclasses.replace(
        base, vehicle=vehicle, roll_frequency_hz=float(roll_frequency_hz or 0.0)
    )


# --- Sliders ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SliderSpec:
    """One slider: the setup field it drives (by path), and how it is shown.

    The slider shows ``value_si / display_factor`` in ``display_unit``; the API always receives
    SI (e.g. a spring shown in kN/m is sent in N/m).
    """

    path: str
    label: str
    display_unit: str
    display_factor: float
    minimum: float
    maximum: float
    step: float
    hint: str

    @property
    def gui_label(self) -> str:
        """The slider's label with its unit, e.g. ``"Spring k_s [kN/m]"``."""
        return f"{self.label} [{self.display_unit}]"

    def to_display(self, value_si: float) -> float:
        """SI value → slider value, rounded to the slider's step and clamped to its range."""
        shown = value_si / self.display_factor
        shown = round(shown / self.step) * self.step
        shown = min(max(shown, self.minimum), self.maximum)
        return float(f"{shown:.10g}")

    def to_si(self, shown: float) -> float:
        """Slider value → SI value."""
        return float(shown) * self.display_factor

    @property
    def range_si(self) -> tuple[float, float]:
        """The slider's range in SI units."""
        return self.to_si(self.minimum), self.to_si(self.maximum)


def _axle_sliders(axle: Literal["front", "rear"]) -> tuple[SliderSpec, ...]:
    p = f"vehicle.{axle}"
    name = axle.capitalize()
    return (
        SliderSpec(
            f"{p}.spring_rate_n_per_m",
            "Spring k_s",
            "kN/m",
            1000.0,
            5.0,
            300.0,
            0.5,
            f"{name} suspension springs, both wheels.",
        ),
        SliderSpec(
            f"{p}.damping_n_s_per_m",
            "Damper c_sh",
            "N·s/m",
            1.0,
            0.0,
            20_000.0,
            50.0,
            f"{name} dampers, both wheels.",
        ),
        SliderSpec(
            f"{p}.unsprung_mass_kg",
            "Unsprung m_us",
            "kg",
            1.0,
            10.0,
            400.0,
            1.0,
            f"{name} wheels, hubs, brakes and part of the links.",
        ),
        SliderSpec(
            f"{p}.tire_rate_n_per_m",
            "Tire k_tr",
            "kN/m",
            1000.0,
            50.0,
            2000.0,
            5.0,
            f"{name} tires, both wheels.",
        ),
    )


def _height(path: str, label: str, hint: str) -> SliderSpec:
    return SliderSpec(path, label, "cm", 0.01, 0.5, 20.0, 0.5, hint)


SLIDERS: Final[tuple[SliderSpec, ...]] = (
    SliderSpec(
        "vehicle.sprung_mass_kg",
        "Sprung mass",
        "kg",
        1.0,
        300.0,
        4000.0,
        10.0,
        "The body: everything the springs carry.",
    ),
    SliderSpec(
        "vehicle.pitch_radius_of_gyration_m",
        "Pitch gyration r_y",
        "m",
        1.0,
        0.5,
        2.5,
        0.01,
        "I_y = m_s r_y²; Olley's r_y² ≈ l_f l_r makes the axles independent.",
    ),
    SliderSpec(
        "vehicle.front_axle_to_cg_m",
        "CG→front axle l_f",
        "m",
        1.0,
        0.5,
        3.0,
        0.01,
        "Distance from the centre of gravity to the front axle.",
    ),
    SliderSpec(
        "vehicle.rear_axle_to_cg_m",
        "CG→rear axle l_r",
        "m",
        1.0,
        0.5,
        3.0,
        0.01,
        "Distance from the centre of gravity to the rear axle.",
    ),
    SliderSpec(
        "roll_frequency_hz",
        "Roll freq.",
        "Hz",
        1.0,
        0.0,
        3.0,
        0.05,
        "Roll natural frequency, only for Olley's rule 4; 0 = unknown (rule 4 not assessed).",
    ),
    SliderSpec(
        "full.roll_radius_of_gyration_m",
        "Roll gyration r_x",
        "m",
        1.0,
        0.2,
        1.5,
        0.01,
        "I_x = m_s r_x² (full car).",
    ),
    SliderSpec(
        "full.front_track_m",
        "Front track t_f",
        "m",
        1.0,
        0.8,
        2.2,
        0.01,
        "Between the front wheel centres (full car).",
    ),
    SliderSpec(
        "full.rear_track_m",
        "Rear track t_r",
        "m",
        1.0,
        0.8,
        2.2,
        0.01,
        "Between the rear wheel centres (full car).",
    ),
    SliderSpec(
        "full.front_anti_roll_bar_n_m_per_rad",
        "Front anti-roll bar",
        "kN·m/rad",
        1000.0,
        0.0,
        100.0,
        0.5,
        "Moment per radian of body roll relative to the front axle (full car).",
    ),
    SliderSpec(
        "full.rear_anti_roll_bar_n_m_per_rad",
        "Rear anti-roll bar",
        "kN·m/rad",
        1000.0,
        0.0,
        100.0,
        0.5,
        "Moment per radian of body roll relative to the rear axle (full car).",
    ),
    *_axle_sliders("front"),
    *_axle_sliders("rear"),
    SliderSpec(
        "speed_m_s",
        "Speed V",
        "km/h",
        1.0 / 3.6,
        5.0,
        180.0,
        1.0,
        "Forward speed; the m/s value is shown below.",
    ),
    _height("bump.height_m", "Bump height", "Height of the bump (a cosine hump)."),
    SliderSpec("bump.length_m", "Bump length", "m", 1.0, 0.1, 5.0, 0.05, "Length of the bump."),
    _height("pothole.depth_m", "Pothole depth", "Depth of the pothole (a cosine dip)."),
    SliderSpec(
        "pothole.length_m",
        "Pothole length",
        "m",
        1.0,
        0.1,
        5.0,
        0.05,
        "Length of the pothole along the road.",
    ),
    _height("step.height_m", "Step height", "Height of the step up."),
    SliderSpec(
        "step.rise_length_m",
        "Rise length",
        "cm",
        0.01,
        0.0,
        50.0,
        1.0,
        "Length over which the step rises. A tire envelops a step over its contact length, "
        "about 10 cm on a car. 0 is an exact jump, which a tire with damping cannot take (an "
        "impulse: the API refuses it).",
    ),
    _height("sine.amplitude_m", "Amplitude", "Amplitude of the sine road (half its peak-to-peak)."),
    SliderSpec(
        "sine.wavelength_m",
        "Wavelength λ",
        "m",
        1.0,
        0.5,
        40.0,
        0.1,
        "Wavelength of the sine road; it excites f = V/λ.",
    ),
    SliderSpec(
        "power_law.g_m3",
        "G = S(n0 = 0.1)",
        "10⁻⁶ m³",
        1e-6,
        1.0,
        4000.0,
        1.0,
        "Power-law road PSD S(n) = G (n/n0)^-w at n0 = 0.1 cycle/m; ISO 8608 class C is 256.",
    ),
    SliderSpec(
        "power_law.p1",
        "Waviness w",
        "-",
        1.0,
        1.0,
        4.0,
        0.05,
        "Slope of the power law; ISO 8608 uses w = 2.",
    ),
    SliderSpec(
        "tire.rolling_radius_m",
        "Rolling radius R",
        "m",
        1.0,
        0.15,
        0.6,
        0.005,
        "The wheel turns at V/(2πR).",
    ),
    SliderSpec(
        "tire.imbalance_kg_m",
        "Imbalance m·r",
        "g·m",
        1e-3,
        0.0,
        40.0,
        0.5,
        "Static imbalance of one wheel: mass times radius (20 g at 0.2 m = 4 g·m).",
    ),
    SliderSpec(
        "tire.radial_runout_m",
        "Radial runout",
        "mm",
        1e-3,
        0.0,
        3.0,
        0.05,
        "Radial runout of one tire. Free runout: F1 ≈ 0.7 × runout × tire rate; loaded runout:"
        " F1 = runout × tire rate (lecture, Gillespie Fig 5.6).",
    ),
    SliderSpec(
        "tire.tire_rate_n_per_m",
        "Tire radial rate",
        "kN/m",
        1000.0,
        50.0,
        1000.0,
        5.0,
        "Radial rate of one tire, for the runout.",
    ),
    SliderSpec(
        "tire_first_harmonic_force_n",
        "First harmonic F1",
        "N",
        1.0,
        0.0,
        1000.0,
        5.0,
        "First-harmonic radial force variation of one tire; further orders fall 30 % each.",
    ),
)
SLIDER_BY_PATH: Final[dict[str, SliderSpec]] = {spec.path: spec for spec in SLIDERS}
ROAD_SLIDERS: Final[dict[RoadKind, tuple[str, ...]]] = {
    "bump": ("bump.height_m", "bump.length_m"),
    "pothole": ("pothole.depth_m", "pothole.length_m"),
    "step": ("step.height_m", "step.rise_length_m"),
    "sine": ("sine.amplitude_m", "sine.wavelength_m"),
    "random": (),
}
"""The sliders shown for each road."""


# --- Share URL --------------------------------------------------------------------------------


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
"""The keys of share links made before the setup held the shared models (one flat field per
slider, one height for every road), and the paths each one sets now: old links keep working."""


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


# --- The report request -----------------------------------------------------------------------


def psd_model(setup: Setup) -> PsdModel:
    """The chosen road PSD model: an ISO 8608 class or the power law."""
    return setup.iso8608 if setup.psd_kind == "iso8608" else setup.power_law


def psd_label(setup: Setup) -> str:
    """The road PSD in words, e.g. ``"ISO 8608 class C"``."""
    if setup.psd_kind == "iso8608":
        return f"ISO 8608 class {setup.iso8608.road_class}"
    law = setup.power_law
    return f"power law G = {law.g_m3 * 1e6:.4g}·10⁻⁶ m³, w = {law.p1:.3g}"


def random_road_start_m(setup: Setup) -> float:
    """Where the random road begins [m]: 5 m behind the rear wheel's start (at −L)."""
    return -round(setup.wheelbase_m + 5.0, 1)


def random_road_length_m(setup: Setup) -> float:
    """Length of the random road [m]: what the front wheel covers, plus 10 m (whole metres, so
    that small speed changes keep the same road)."""
    covered = setup.speed_m_s * RANDOM_DURATION_S - random_road_start_m(setup)
    return float(math.ceil(covered + 10.0))


def road_input(setup: Setup) -> BumpRoad | PotholeRoad | StepRoad | SineRoad | RandomRoad:
    """The road of the simulation: the chosen kind's model (a random road of the chosen PSD)."""
    kind = setup.road_kind
    if kind == "random":
        return RandomRoad(
            kind="random",
            psd=psd_model(setup),
            seed=RANDOM_SEED,
            length_m=random_road_length_m(setup),
            step_m=RANDOM_STEP_M,
            start_m=random_road_start_m(setup),
        )
    road: BumpRoad | PotholeRoad | StepRoad | SineRoad = getattr(setup, kind)
    return road


def simulation_duration_s(setup: Setup) -> float:
    """How long to simulate: until the car has settled after the obstacle (or 6 s on a sine)."""
    kind = setup.road_kind
    if kind == "random":
        return RANDOM_DURATION_S
    if kind == "sine" or setup.speed_m_s <= 0.0:  # (no speed: the request is refused for it)
        return SINE_DURATION_S
    length = 0.0 if kind == "step" else getattr(setup, kind).length_m
    return (BUMP_START_M + length + setup.wheelbase_m) / setup.speed_m_s + SETTLE_TIME_S


def tire_parameters(setup: Setup) -> TireParameters:
    """The tire of the report: the setup's, its first harmonic from the chosen source."""
    if setup.tire_force_source == "force":
        t = setup.tire
        return TireParameters(
            rolling_radius_m=t.rolling_radius_m,
            imbalance_kg_m=t.imbalance_kg_m,
            first_harmonic_force_n=setup.tire_first_harmonic_force_n,
            harmonics=t.harmonics,
        )
    return setup.tire


def report_request(
    setup: Setup, sections: Iterable[ReportSection] = SLIDER_SECTIONS
) -> HalfCarReportRequest:
    """The ``HalfCarReportRequest`` of the setup: everything the dashboard shows, or the parts in
    ``sections`` (the parameter study only when one is chosen, the full car's sections only with
    the full car).

    The seat is over the CG; the random response is integrated over 0.01-10 cycle/m.
    """
    study = (
        None
        if setup.study_parameter == "none"
        else ReportStudy(parameter=setup.study_parameter, axle="front", **STUDY_GRID)
    )
    full = setup.model == "full"
    return HalfCarReportRequest(
        vehicle=setup.vehicle,
        speed_m_s=setup.speed_m_s,
        seat_position_m=0.0,
        roll_frequency_hz=setup.roll_frequency_hz if setup.roll_frequency_hz > 0.0 else None,
        road=road_input(setup),
        simulation=ReportSimulation(
            duration_s=round(simulation_duration_s(setup), 3), time_step_s=TIME_STEP_S
        ),
        psd=psd_model(setup),
        random=ReportRandom(
            n_min_cycles_per_m=0.01,
            n_max_cycles_per_m=10.0,
            points=RESPONSE_POINTS,
            include_psd=False,  # the ride plot shows the third-octave bands, not the PSD
        ),
        limits_exposure_time_h=ISO2631_EXPOSURE_H,
        study=study,
        tire=tire_parameters(setup),
        full_car=ReportFullCar(
            vehicle=full_car_vehicle(setup),
            tracks=road_tracks(setup),
            coherence=setup.full.coherence,
            seat_y_m=DRIVER_SEAT_Y_M,
        )
        if full
        else None,
        sections=[
            s
            for s in sections
            if (s != "parameter_study" or study is not None)
            and (full or s not in FULL_CAR_SECTIONS)
        ],
        **FREQUENCY_GRID,
    )


# --- The full car -------------------------------------------------------------------------------

FULL_CAR_SLIDERS: Final[tuple[str, ...]] = tuple(
    spec.path for spec in SLIDERS if spec.path.startswith("full.")
)
"""The sliders shown only with the full car."""


def _per_wheel(axle: Axle, anti_roll_bar_n_m_per_rad: float) -> FullCarAxle:
    return FullCarAxle(
        unsprung_mass_kg=axle.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=axle.spring_rate_n_per_m / 2.0,
        damping_n_s_per_m=axle.damping_n_s_per_m / 2.0,
        tire_rate_n_per_m=axle.tire_rate_n_per_m / 2.0,
        tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m / 2.0,
        anti_roll_bar_rate_n_m_per_rad=anti_roll_bar_n_m_per_rad,
    )


def full_car_vehicle(setup: Setup) -> FullCarVehicle:
    """The full car of the setup: each axle's wheel gets half the half car's axle values (the
    half car's axles hold both wheels), so the full car on identical tracks rides as the half
    car; the tracks, the roll inertia and the anti-roll bars are the full car's own."""
    v, f = setup.vehicle, setup.full
    return FullCarVehicle(
        sprung_mass_kg=v.sprung_mass_kg,
        pitch_radius_of_gyration_m=v.pitch_radius_of_gyration_m,
        roll_radius_of_gyration_m=f.roll_radius_of_gyration_m,
        front_axle_to_cg_m=v.front_axle_to_cg_m,
        rear_axle_to_cg_m=v.rear_axle_to_cg_m,
        front_track_m=f.front_track_m,
        rear_track_m=f.rear_track_m,
        front=_per_wheel(v.front, f.front_anti_roll_bar_n_m_per_rad),
        rear=_per_wheel(v.rear, f.rear_anti_roll_bar_n_m_per_rad),
    )


def road_tracks(setup: Setup) -> Tracks:
    """The tracks the road is under: the chosen ones, both for a random road."""
    return "both" if setup.road_kind == "random" else setup.full.tracks


def same_excitation(a: Setup, b: Setup) -> bool:
    """True when two setups drive the same road at the same speed.

    The road's excitation frequency (V/λ, or V/length of a bump) depends on nothing else, so
    the API's figure for one setup holds for the other: a spring or a mass slider does not
    make the dashboard forget it while the new setup computes.
    """
    return a.speed_m_s == b.speed_m_s and road_input(a) == road_input(b)
