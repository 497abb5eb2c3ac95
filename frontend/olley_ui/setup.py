"""The dashboard's setup: what one browser tab has chosen, held in the shared request models.

Pure Python (no viser, no HTTP). A :class:`Setup` is one frozen snapshot of a tab's choices. It
holds the shared pydantic models (``olley_shared.schemas``) that the tab's report request is
made of: the :class:`HalfCarVehicle`, a road of each kind (the chosen one is the simulation's),
a road PSD model of each kind (the chosen one is the random response's and the random road's)
and the tire's :class:`TireParameters`. Every field has a path in the setup
(``"vehicle.front.spring_rate_n_per_m"``, ``"sine.wavelength_m"``), and :func:`get_value` and
:func:`set_value` read and write a field by that path; the sliders (:mod:`olley_ui.sliders`)
and the share link (:mod:`olley_ui.share_link`) name the fields by it. The choices (dropdowns)
and their labels are here too. Axle quantities are axle totals, both wheels together, as in the
half-car schema.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import reduce
from typing import Any, Final, Literal, get_args

from olley_shared.schemas.half_car import (
    Axle,
    BumpRoad,
    HalfCarVehicle,
    PotholeRoad,
    SineRoad,
    StepRoad,
)
from olley_shared.schemas.road import Iso8608Model, PowerLawModel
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
