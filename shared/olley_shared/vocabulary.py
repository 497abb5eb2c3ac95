"""Olley's vocabulary: the names and caps that the physics core, the API and the dashboard share.

Each is defined here once. Plain Python (no pydantic), so the physics core can import it too and
stay free of the web stack.
"""

from __future__ import annotations

from typing import Final, Literal, get_args

QuarterCarParameter = Literal["unsprung_mass_kg", "spring_rate_n_per_m", "damping_n_s_per_m"]
"""A quarter-car parameter that the lecture's parameter studies vary."""
QUARTER_CAR_PARAMETERS: Final[tuple[QuarterCarParameter, ...]] = get_args(QuarterCarParameter)

RoadKind = Literal["bump", "pothole", "step", "sine", "samples", "random"]
"""A road input of the time-domain simulation (the ``kind`` of a road)."""
ROAD_KINDS: Final[tuple[RoadKind, ...]] = get_args(RoadKind)

RoadClass = Literal["A", "B", "C", "D", "E", "F", "G", "H"]
"""An ISO 8608 road class, A (smoothest) to H."""
ROAD_CLASSES: Final[tuple[RoadClass, ...]] = get_args(RoadClass)

PsdKind = Literal["iso8608", "power_law"]
"""A road PSD model: an ISO 8608 class, or a (broken) power law."""
PSD_KINDS: Final[tuple[PsdKind, ...]] = get_args(PsdKind)

RunoutKind = Literal["free", "loaded"]
"""Which radial runout of a tire is given: free (dimensional) or loaded."""
RUNOUT_KINDS: Final[tuple[RunoutKind, ...]] = get_args(RunoutKind)

MAX_SIMULATION_SAMPLES: Final[int] = 20_000
"""Largest number of time samples of a simulation."""
MAX_MONTE_CARLO_SAMPLES: Final[int] = 5_000_000
"""Most realisations × samples of one Monte Carlo run (a few seconds of the engine per core)."""

MAX_PROFILE_SAMPLES: Final[int] = 100_000
"""Largest number of samples of a road profile that is taken, synthesised or classified."""

STEP_RISE_LENGTH_M: Final[float] = 0.1
"""Default length over which a road step rises [m]: a passenger-car tire's contact length.

A tire does not follow a road step at a point: it envelops it, and its centre rises over about the
length of its contact patch (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012, ch. 10, "Dynamic
tire response to short road unevennesses": the effective road of a tire averages the road over the
contact length). A compact car's contact patch holds about 25 in² = 160 cm² (Tire Rack, "What is a
tire contact patch?"), which is also the load over the inflation pressure of a 3.5 kN wheel at
220 kPa (159 cm²); over a tread about 0.16 m wide that is a contact length of about 0.1 m.
"""

THIRD_OCTAVE_CENTRES_HZ: Final[tuple[float, ...]] = tuple(10.0 ** (k / 10.0) for k in range(-3, 20))
"""Exact base-10 third-octave band centres from 0.5 Hz to 80 Hz (IEC 61260, f_c = 10^(k/10))."""
NOMINAL_CENTRES_HZ: Final[tuple[float, ...]] = (
    0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3,
    8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
)  # fmt: skip
"""The nominal names of the same bands (IEC 61260 Annex E)."""

QuarterCarFigure = Literal[
    "body_acceleration_rms_m_s2",
    "weighted_body_acceleration_rms_m_s2",
    "suspension_travel_rms_m",
    "dynamic_tire_load_rms_n",
    "static_tire_load_n",
    "dynamic_to_static_load_ratio",
    "lift_off_probability",
    "absorbed_power_w",
]
"""A figure of the quarter car's random response, one value per design of a sweep."""
QUARTER_CAR_FIGURES: Final[tuple[QuarterCarFigure, ...]] = get_args(QuarterCarFigure)

HalfCarFigure = Literal[
    "seat_acceleration_rms_m_s2",
    "weighted_seat_acceleration_rms_m_s2",
    "pitch_acceleration_rms_rad_s2",
    "absorbed_power_w",
    "suspension_travel_rms_m",
    "dynamic_to_static_load_ratio",
    "lift_off_probability",
    "front.suspension_travel_rms_m",
    "front.dynamic_tire_load_rms_n",
    "front.static_tire_load_n",
    "front.dynamic_to_static_load_ratio",
    "front.lift_off_probability",
    "rear.suspension_travel_rms_m",
    "rear.dynamic_tire_load_rms_n",
    "rear.static_tire_load_n",
    "rear.dynamic_to_static_load_ratio",
    "rear.lift_off_probability",
]
"""A figure of the half car's random response: per axle ("front.suspension_travel_rms_m"), and
the worse axle's travel, load ratio and lift-off probability without a prefix."""
HALF_CAR_FIGURES: Final[tuple[HalfCarFigure, ...]] = get_args(HalfCarFigure)

ROAD_CLASS_PARAMETER: Final[str] = "road_class"
"""The name of a swept ISO 8608 class in a sweep's parameters."""

SPEED_PARAMETER: Final[str] = "speed_m_s"
"""The name of a swept speed in a sweep's parameters."""

MAX_FOREGROUND_DESIGNS: Final[int] = 100_000
"""Largest sweep answered in the request itself; a larger one needs ``"run": "background"``."""

MAX_BACKGROUND_DESIGNS: Final[int] = 2_000_000
"""Largest sweep of a background job (its answer holds ~20 numbers per design)."""

MAX_SWEEP_VALUES: Final[int] = 100_000
"""Largest number of values of one swept parameter."""

FullCarModeName = Literal[
    "bounce",
    "pitch",
    "roll",
    "front wheel hop, in phase",
    "front wheel hop, anti-phase",
    "rear wheel hop, in phase",
    "rear wheel hop, anti-phase",
]
"""What a mode of the full car mostly is: a body motion, or an axle's wheels moving together (in
phase, the axle's bounce) or against each other (anti-phase, the axle's roll, "axle tramp")."""
FULL_CAR_MODE_NAMES: Final[tuple[FullCarModeName, ...]] = get_args(FullCarModeName)

FullCarInputs = Literal["in_phase", "anti_phase"]
"""The road inputs of a full car's frequency response: the same under both tracks (bounce), or
opposite (roll)."""

TrackCoherence = Literal["identical", "independent", "isotropic"]
"""How the left and right tracks of a random road relate: the same road, unrelated roads of the
same PSD, or the two tracks of an isotropic surface (Dodds & Robson 1973)."""

FULL_CAR_CORNERS: Final[tuple[str, ...]] = ("front_left", "front_right", "rear_left", "rear_right")
"""The corners of the full car, in the order of its wheels' coordinates and road inputs."""

FULL_CAR_SIGNAL_NAMES: Final[tuple[str, ...]] = (
    "bounce_m",
    "pitch_rad",
    "roll_rad",
    *(f"{corner}_wheel_m" for corner in FULL_CAR_CORNERS),
    *(f"{corner}_suspension_travel_m" for corner in FULL_CAR_CORNERS),
    *(f"{corner}_tire_force_n" for corner in FULL_CAR_CORNERS),
    "body_acceleration_m_s2",
    "front_body_acceleration_m_s2",
    "rear_body_acceleration_m_s2",
    *(f"{corner}_body_acceleration_m_s2" for corner in FULL_CAR_CORNERS),
)
"""The simulated signals of the full car: the body, the four wheels, each corner's travel and
dynamic tire force (compression positive), then the body's vertical acceleration at the CG, over
the middle of each axle and over each wheel."""

Tracks = Literal["both", "left", "right"]
"""Which wheels a simulated road is under: both tracks, or the left or the right wheels only (the
other track flat)."""


RENAMED_FIELDS: Final[dict[str, str]] = {
    "suspension_travel": "suspension_travel_m_per_m",
    "tire_deflection": "tire_deflection_m_per_m",
    "body_acceleration": "body_acceleration_m_s2_per_m",
    "front_suspension_travel": "front_suspension_travel_m_per_m",
    "rear_suspension_travel": "rear_suspension_travel_m_per_m",
    **{f"{c}_suspension_travel": f"{c}_suspension_travel_m_per_m" for c in FULL_CAR_CORNERS},
    "body_acceleration_psd": "body_acceleration_psd_m2_s4_per_hz",
    "suspension_travel_psd": "suspension_travel_psd_m2_per_hz",
    "dynamic_tire_load_psd": "dynamic_tire_load_psd_n2_per_hz",
    "rear_suspension_travel_psd": "rear_suspension_travel_psd_m2_per_hz",
    "rear_dynamic_tire_load_psd": "rear_dynamic_tire_load_psd_n2_per_hz",
}
"""Answer fields renamed to carry their unit, old name → new name. The old name stays in the
answers, marked deprecated in the schema and holding the same values, for one release."""

UNIT_SUFFIXES: Final[tuple[str, ...]] = (
    "m", "s", "h", "hz", "n", "kg", "w", "j", "rad", "deg",
    "m2", "m3", "kg_m2", "m_s", "m_s2", "rad_s", "rad_s2", "m_s1_75",
    "per_m", "per_s2", "n_per_m", "n_s_per_m", "n_m_per_rad", "rad_per_m", "cycles_per_m",
    "m_per_m", "m_per_s2", "m_s2_per_m", "n_per_m3", "m2_s", "m2_per_hz", "n2_per_hz",
    "m2_s4_per_hz",
)  # fmt: skip
"""The unit suffixes of numeric field names, SI: ``_m_s2`` is m/s², ``_n_s_per_m`` N·s/m,
``_m_per_m`` m per metre of road, ``_m2_s4_per_hz`` (m/s²)²/Hz, ``_m_s1_75`` m/s^1.75 (VDV)."""

DIMENSIONLESS_SUFFIXES: Final[tuple[str, ...]] = (
    "transmissibility", "ratio", "gain", "share", "fraction", "probability", "crest_factor",
    "exponent",
)  # fmt: skip
"""Names ending so are ratios of like quantities, [-] (a transmissibility is m per m)."""

DIMENSIONLESS_NAMES: Final[frozenset[str]] = frozenset(
    {
        "p1", "p2",  # a road PSD's slopes
        "count", "index", "iterations", "harmonics", "order", "points", "rule", "seed",
        "progress", "loc", "pareto_front", "feasible_pareto_front", "sub_steps",  # counts
        "realizations", "seeds",
    }
)  # fmt: skip
"""Numeric fields without a unit: slopes, counts, indices, a job's progress in [0, 1]."""

UNIT_BY_CONTEXT: Final[frozenset[str]] = frozenset(
    {
        "minimum", "maximum", "min", "max",  # a signal's or a figure's, named by its key
        "value", "values",  # a peak's (its curve's unit), a study's (its parameter's)
        "mean", "ci95_low", "ci95_high", "per_realization",  # a Monte Carlo figure's
        "design", "designs", "figures",  # keyed by unit-bearing field names
        *FULL_CAR_CORNERS,  # a corner figure, in the unit of the field that holds it
    }
)  # fmt: skip
"""Numeric fields whose unit is that of the name that holds or keys them."""
