"""The Lecture tab's tour and "Your turn" exercises: data and pure logic (no viser, no HTTP).

The tour follows the chapters of MECA0525 "Comfort and road holding" in order: road roughness
(ISO 8608), tire and wheel non-uniformities, human response (Janeway, ISO 2631, absorbed
power), the quarter car, the pitch-bounce model with Olley's rules, and wheelbase filtering.
Each :class:`Step` says how to set the dashboard up (a preset by its key, then values by setup
path, as the sliders and pickers set them, in SI units), which plot tab to open and which
readout to look at (by the ``id`` of its element in the page), with two or three sentences and
the slides it follows.

Some steps carry :class:`Exercise`\\ s, the lecture's worked examples: the student types an
answer and :func:`check` compares it with the value the API computed for the step's setup
(read from the report by :func:`report_value`), within a relative tolerance.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Final

from olley_ui import setup as su

TOLERANCE: Final = 0.02
"""Default relative tolerance of an exercise's answer (±2 %)."""
TAB_COMFORT: Final = "Comfort"
TAB_ROAD_HOLDING: Final = "Road holding"
TAB_WHEELBASE: Final = "Wheelbase"
TAB_ROAD_COMFORT: Final = "Road & comfort"
TAB_STUDY: Final = "Study"
TAB_TIME: Final = "Time"
PLOT_TABS: Final[tuple[str, ...]] = (
    TAB_COMFORT,
    TAB_ROAD_HOLDING,
    TAB_WHEELBASE,
    TAB_ROAD_COMFORT,
    TAB_STUDY,
    TAB_TIME,
)
"""The plot-panel tabs a step may open (their labels in :func:`olley_ui.layout.make_gui`)."""


@dataclass(frozen=True)
class Readout:
    """A readout a step points at: the ``id`` of its element in the page, and where it is."""

    element_id: str
    place: str
    """Where it is shown: the floating Readouts panel or a plot tab."""
    label: str
    """What it is, in words."""


READOUTS: Final[dict[str, Readout]] = {
    r.element_id: r
    for r in (
        Readout("olley-aw", TAB_ROAD_COMFORT, "a_w, the weighted seat acceleration"),
        Readout("olley-comfort-words", TAB_ROAD_COMFORT, "the comfort words (ISO 2631-1)"),
        Readout("olley-absorbed-w", TAB_ROAD_COMFORT, "the absorbed power"),
        Readout("olley-tire", TAB_ROAD_COMFORT, "the tire table and its critical speeds"),
        Readout("olley-front-body-hz", "Readouts", "Body (ride), front axle"),
        Readout("olley-front-wheel-hz", "Readouts", "Wheel hop, front axle"),
        Readout("olley-front-body-zeta", "Readouts", "ζ of the body mode, front axle"),
        Readout("olley-mode0-hz", "Readouts", "Pitch and bounce: the first (bounce) mode"),
        Readout("olley-mode1-hz", "Readouts", "Pitch and bounce: the second (pitch) mode"),
        Readout("olley-rule1", "Readouts", "Olley's rule 1"),
    )
}
"""Every readout a step may point at, by element id."""


@dataclass(frozen=True)
class Exercise:
    """A worked example of the lecture: a value the student computes by hand."""

    key: str
    name: str
    """Its short name in the question picker, e.g. "Body f_n1"."""
    prompt: str
    """The question, e.g. "Body frequency f_n1 (exact)"."""
    unit: str
    source: str
    """Where the API's value is in the ``HalfCarReport``: a dotted path whose numeric parts
    index lists, e.g. ``"pitch_bounce.modes.0.frequency_hz"``."""
    lecture_value: float
    """The lecture's own figure (for the tests: an independent reference)."""
    lecture: str = ""
    """What the lecture says of it, shown on "Show" (e.g. "1.0442 Hz on the slide")."""
    tolerance: float = TOLERANCE
    """Relative tolerance of a right answer."""
    hint: str = ""


@dataclass(frozen=True)
class Step:
    """One step of the tour."""

    chapter: str
    """The lecture's chapter, e.g. "Quarter car"."""
    title: str
    text: str
    """Two or three sentences (plain text; the tab escapes it)."""
    slide: str
    """The slides it follows, e.g. "Quarter car model — natural frequencies"."""
    preset: str | None
    """The key of the preset whose car the step drives (``GET /presets``), or None."""
    values: tuple[tuple[str, Any], ...]
    """Setup values by path (SI), applied after the preset, in order."""
    plot_tab: str
    readout: str
    """The element id of the readout to look at (a key of :data:`READOUTS`)."""
    exercises: tuple[Exercise, ...] = ()

    @property
    def setup_values(self) -> dict[str, Any]:
        """The values by path, as a mapping."""
        return dict(self.values)


BASE_VALUES: Final[dict[str, Any]] = {
    "model": "half",
    "road_kind": "bump",
    "speed_m_s": 30.0 / 3.6,
    "bump.height_m": 0.08,
    "bump.length_m": 3.7,
    "sine.amplitude_m": 0.02,
    "sine.wavelength_m": 8.0,
    "psd_kind": "iso8608",
    "iso8608.road_class": "C",
    "study_parameter": "unsprung_mass_kg",
    "tire.imbalance_kg_m": 0.004,
    "tire.radial_runout_m": 0.0005,
}
"""What every step sets before its own values: so a step's setup does not depend on the steps
before it (whatever the tour moved is put back)."""


def _step(
    chapter: str,
    title: str,
    text: str,
    slide: str,
    preset: str | None,
    values: Mapping[str, Any],
    plot_tab: str,
    readout: str,
    exercises: Sequence[Exercise] = (),
) -> Step:
    merged = {**BASE_VALUES, **values}
    return Step(
        chapter,
        title,
        text,
        slide,
        preset,
        tuple(merged.items()),
        plot_tab,
        readout,
        tuple(exercises),
    )


def _kmh(v: float) -> float:
    return v / 3.6


PITCH_BOUNCE_WHEELBASE_M: Final = 1.267 + 1.548
"""L of the lecture's pitch-bounce car [m]."""

QUARTER_CAR_EXERCISES: Final = (
    Exercise(
        "body",
        "Body f_n1",
        "Body frequency f_n1 (exact, undamped)",
        "Hz",
        "front_quarter_car.body_frequency_hz",
        1.0445,
        lecture="the slide gives 1.0442 Hz (exact) and 1.0451 Hz (approximate)",
        hint="ω⁴ m_s m_us − ω² (m_s k_s + m_s k_tr + m_us k_s) + k_s k_tr = 0, the lower root.",
    ),
    Exercise(
        "wheel",
        "Wheel hop f_n2",
        "Wheel-hop frequency f_n2 (exact, undamped)",
        "Hz",
        "front_quarter_car.wheel_hop_frequency_hz",
        10.534,
        lecture="the slide gives 10.534 Hz (exact) and 10.528 Hz (approximate)",
        hint="The same characteristic equation, the upper root.",
    ),
)
PITCH_BOUNCE_EXERCISES: Final = (
    Exercise(
        "f1",
        "Frequency f_n1",
        "First coupled frequency f_n1",
        "Hz",
        "pitch_bounce.modes.0.frequency_hz",
        0.889,
        lecture="the slide gives 0.89 Hz (ω² = 31.17 s⁻²)",
        hint="ω² = (D1 + D3)/2 ∓ √((D1 − D3)²/4 + D2²/r_y²).",
    ),
    Exercise(
        "f2",
        "Frequency f_n2",
        "Second coupled frequency f_n2",
        "Hz",
        "pitch_bounce.modes.1.frequency_hz",
        1.038,
        lecture="the slide gives 1.04 Hz (ω² = 42.52 s⁻²)",
        hint="The + root of the same equation.",
    ),
    Exercise(
        "l01",
        "Centre l_01",
        "Oscillation centre l_01 of mode 1 (+ ahead of the CG)",
        "m",
        "pitch_bounce.modes.0.oscillation_centre_m",
        -2.095,
        lecture="the slide gives −2.09 m (behind the CG)",
        hint="l_0 = D2/(ω_n² − D1).",
    ),
    Exercise(
        "l02",
        "Centre l_02",
        "Oscillation centre l_02 of mode 2 (+ ahead of the CG)",
        "m",
        "pitch_bounce.modes.1.oscillation_centre_m",
        0.844,
        lecture="the slide gives +0.84 m (ahead of the CG)",
        hint="l_0 = D2/(ω_n² − D1).",
    ),
)
OLLEY_EXERCISES: Final = (
    Exercise(
        "ratio",
        "Ratio f_r/f_f",
        "Rule 1: rear to front ride frequency ratio f_r/f_f",
        "-",
        "pitch_bounce.rear_to_front_ride_frequency_ratio",
        math.sqrt(38.0 * 1.548 / (35.0 * 1.267)),
        lecture="the slides give no figure: from their data, √(38·1.548/(35·1.267)) = 1.152",
        hint="f = √(k/m_axle)/2π, m_f = m l_r/L, m_r = m l_f/L: f_r/f_f = √(k_r l_r/(k_f l_f)).",
    ),
)

STEPS: Final[tuple[Step, ...]] = (
    _step(
        "Road roughness",
        "Road roughness: the road's PSD",
        "A road is a random profile, described by its power spectral density S(n) over the "
        "spatial frequency n [cycle/m]. ISO 8608 sorts roads into classes A (very good) to H by "
        "S at n0 = 0.1 cycle/m, with S falling as n⁻². Here a typical sedan drives an average "
        "road (class C) at 90 km/h.",
        "Road profile — power spectral density; generic law S(n) = G n^−p",
        "sedan",
        {"road_kind": "random", "speed_m_s": _kmh(90.0)},
        TAB_ROAD_COMFORT,
        "olley-aw",
    ),
    _step(
        "Road roughness",
        "Speed acts as roughness",
        "At speed V a road wavelength is felt at f = n V, and S(f) = S(n)/V = G V^(p−1)/f^p: "
        "driving faster has the same effect on the suspension as a rougher road. The same road "
        "at 130 km/h: compare a_w with the last step's, then try class D at 90 km/h.",
        "Road profile — from S(n) to S(f) at a constant speed",
        "sedan",
        {"road_kind": "random", "speed_m_s": _kmh(130.0)},
        TAB_ROAD_COMFORT,
        "olley-aw",
    ),
    _step(
        "Tires and wheels",
        "Tire and wheel non-uniformities",
        "A static imbalance m·r makes a force (m r) ω² turning at the wheel's rotation "
        "frequency, 10–15 Hz on a highway. A radial runout makes a radial force of about "
        "0.7 × runout × tire rate, its harmonics falling some 30 % per order. The table gives "
        "the speeds at which an order k meets the body or wheel-hop frequency.",
        "Tire / wheel assembly — imbalances, radial force variations (Gillespie Fig 5.6)",
        "sedan",
        {"speed_m_s": _kmh(100.0), "tire.imbalance_kg_m": 0.010, "tire.radial_runout_m": 0.001},
        TAB_ROAD_COMFORT,
        "olley-tire",
    ),
    _step(
        "Human response",
        "Human response: Janeway and ISO 2631",
        "Janeway's criterion (SAE J6a) bounds the amplitude of a vertical sinusoid (jerk below "
        "12.6 m/s³ from 1 to 6 Hz, acceleration below 0.33 m/s² from 6 to 20 Hz); ISO 2631 "
        "bounds the r.m.s. acceleration per band for an exposure time. The ride plot puts the "
        "seat's third-octave bands against both, on a poor road (class D) at 90 km/h.",
        "Human response to vibrations — Janeway (Wong Fig 7.1), ISO 2631 (Wong Fig 7.2)",
        "sedan",
        {"road_kind": "random", "speed_m_s": _kmh(90.0), "iso8608.road_class": "D"},
        TAB_ROAD_COMFORT,
        "olley-comfort-words",
    ),
    _step(
        "Human response",
        "Absorbed power and the ride-limiting speed",
        "For off-road vehicles the tolerance is 6 W absorbed at the driver's seat (US Army, "
        "NATO Reference Mobility Model). A light truck on a very poor road (class E) at "
        "60 km/h: read the absorbed power, and the ride-limiting speed at which it reaches 6 W.",
        "Human response — absorbed power, 6 W tolerance",
        "light-truck",
        {"road_kind": "random", "speed_m_s": _kmh(60.0), "iso8608.road_class": "E"},
        TAB_ROAD_COMFORT,
        "olley-absorbed-w",
    ),
    _step(
        "Quarter car",
        "Quarter car: natural frequencies",
        "The lecture's example: m_s = 1814 kg, m_us = 181 kg, k_s = 88 kN/m, k_tr = 704 kN/m, "
        "without damping. Solve the characteristic equation for the body and wheel-hop "
        "frequencies, and compare them with the approximations √(k*/m_s)/2π and "
        "√((k_s + k_tr)/m_us)/2π (the dashboard splits the car over two axles with the same "
        "frequencies).",
        'Quarter car model — exercise: "exact" and approximate body and wheel hop frequencies',
        "lecture-quarter-car",
        {"vehicle.front.damping_n_s_per_m": 0.0, "vehicle.rear.damping_n_s_per_m": 0.0},
        TAB_COMFORT,
        "olley-front-body-hz",
        QUARTER_CAR_EXERCISES,
    ),
    _step(
        "Quarter car",
        "Quarter car: damping",
        "The same car with dampers (ζ ≈ 0.3). More damping lowers the transmissibility at the "
        "natural frequencies but raises it between them: the lecture's compromise is ζ between "
        "0.2 and 0.4. The Study tab draws the car with ½× to 2× the damping.",
        "Two-dof model: transmissibility ratio — effect of the suspension damping ratio",
        "lecture-quarter-car",
        {"study_parameter": "damping_n_s_per_m"},
        TAB_STUDY,
        "olley-front-body-zeta",
    ),
    _step(
        "Quarter car",
        "Quarter car: unsprung mass and road holding",
        "A light unsprung mass (m_us < m_s/10) isolates the body better below the wheel hop, "
        "and lowers the dynamic tire load, so the tire holds the road. The Study tab varies "
        'the unsprung mass: pick the curve "Dynamic tire load" to see the road holding.',
        "Two-dof model: road holding k_t (Z2 − Z0) — effect of the unsprung mass",
        "lecture-quarter-car",
        {"study_parameter": "unsprung_mass_kg"},
        TAB_STUDY,
        "olley-front-wheel-hz",
    ),
    _step(
        "Pitch and bounce",
        "Pitch and bounce: coupled modes",
        "The lecture's exercise: m_s = 2120 kg, r_y = 1.33 m, l_f = 1.267 m, l_r = 1.548 m, "
        "k_f = 35 kN/m, k_r = 38 kN/m. With D1, D2 and D3, find the two coupled frequencies and "
        "their oscillation centres; the car drives over a bump at 30 km/h and its centres are "
        "drawn in the 3D view.",
        "Vehicle model for pitch and bounce motions — exercise (Wong Fig 7.7, 7.19)",
        "lecture-pitch-bounce",
        {},
        TAB_TIME,
        "olley-mode0-hz",
        PITCH_BOUNCE_EXERCISES,
    ),
    _step(
        "Pitch and bounce",
        "Olley's rules",
        "Rule 1: a front ride rate lower than the rear's (the stiffness centre at least 6.5 % "
        "of the wheelbase behind the CG); rule 2: bounce below 1.2 × the pitch frequency; "
        "rule 3: no frequency above 1.3 Hz; rule 4: roll close to pitch and bounce. Over a "
        "bump the rear then catches up with the front and the body bounces flat (Gillespie "
        "Fig 5.35).",
        "Olley's rules (1930s) and the flat ride over a bump",
        "lecture-pitch-bounce",
        {"speed_m_s": _kmh(50.0)},
        TAB_TIME,
        "olley-rule1",
        OLLEY_EXERCISES,
    ),
    _step(
        "Wheelbase filtering",
        "Wheelbase filtering: bounce only (λ = L)",
        "The rear wheels see the front's road L/V later. On a sine road of wavelength λ = L "
        "(or L/k) both axles move in phase: only bounce is excited, the pitch gain "
        "|sin(πL/λ)| is zero. At 9 km/h, f = V/λ ≈ 0.89 Hz meets the bounce mode.",
        "Wheelbase filtering — λ = L/k, bounce only (Gillespie Fig 5.29)",
        "lecture-pitch-bounce",
        {
            "road_kind": "sine",
            "sine.wavelength_m": PITCH_BOUNCE_WHEELBASE_M,
            "speed_m_s": _kmh(9.0),
        },
        TAB_WHEELBASE,
        "olley-mode0-hz",
    ),
    _step(
        "Wheelbase filtering",
        "Wheelbase filtering: pitch only (λ = 2L)",
        "At λ = 2L (or 2L/k, k odd) the axles move in opposition: only pitch is excited, the "
        "bounce gain |cos(πL/λ)| is zero. At 21 km/h, f = V/λ ≈ 1.04 Hz meets the pitch mode: "
        "the body pitches about its CG.",
        "Wheelbase filtering — λ = 2L/k, pitch only (Gillespie Fig 5.29)",
        "lecture-pitch-bounce",
        {
            "road_kind": "sine",
            "sine.wavelength_m": 2.0 * PITCH_BOUNCE_WHEELBASE_M,
            "speed_m_s": _kmh(21.0),
        },
        TAB_WHEELBASE,
        "olley-mode1-hz",
    ),
)
"""The tour, in the lecture's order."""


# --- Navigation -----------------------------------------------------------------------------


@dataclass
class Tour:
    """Where the tour is: ``index`` −1 before the first step (the introduction)."""

    steps: tuple[Step, ...] = STEPS
    index: int = -1

    @property
    def step(self) -> Step | None:
        """The current step (None before the first)."""
        return self.steps[self.index] if 0 <= self.index < len(self.steps) else None

    @property
    def label(self) -> str:
        """ "Step k of n" (or the tour's length before it starts)."""
        n = len(self.steps)
        return f"Step {self.index + 1} of {n}" if self.step is not None else f"{n} steps"

    def go(self, index: int) -> Step:
        """Go to step ``index`` (clamped to the tour) and return it."""
        self.index = min(max(index, 0), len(self.steps) - 1)
        return self.steps[self.index]

    def next(self) -> Step:
        return self.go(self.index + 1)

    def previous(self) -> Step:
        return self.go(self.index - 1)

    @property
    def at_end(self) -> bool:
        return self.index >= len(self.steps) - 1


def step_setup(
    step: Step,
    vehicle: Any = None,
    roll_frequency_hz: float | None = None,
    base: su.Setup | None = None,
) -> su.Setup:
    """The setup a step makes from ``base`` (default: the default setup): the preset's half car
    ``vehicle`` with its roll frequency (when given), then the step's values."""
    setup = base if base is not None else su.Setup()
    if vehicle is not None:
        setup = su.setup_from_half_car(vehicle, roll_frequency_hz, setup)
    return su.set_values(setup, step.setup_values)


# --- Your turn --------------------------------------------------------------------------------


def report_value(report: Any, source: str) -> float | None:
    """The number at ``source`` in a report (None where a part is missing or not a number)."""
    obj: Any = report
    for part in source.split("."):
        if obj is None:
            return None
        if part.isdigit():
            try:
                obj = obj[int(part)]
            except (IndexError, TypeError, KeyError):
                return None
        else:
            obj = getattr(obj, part, None)
    if isinstance(obj, bool) or not isinstance(obj, int | float) or not math.isfinite(obj):
        return None
    return float(obj)


_NUMBER = re.compile(r"^[+\-−]?(\d+([.,]\d*)?|[.,]\d+)([eE][+\-]?\d+)?$")


def parse_answer(text: str, unit: str = "") -> float | None:
    """A typed answer as a number: ``"1.0445"``, ``"1,0445"`` (decimal comma), ``"−2.09"``,
    ``"10.53 Hz"`` (the unit may follow); None when it is not one number."""
    s = text.replace("\u2212", "-").replace("\u00a0", " ").strip()
    if unit and unit != "-" and s.lower().endswith(unit.lower()):
        s = s[: -len(unit)].rstrip()
    if not _NUMBER.match(s):
        return None
    value = float(s.replace(",", "."))
    return value if math.isfinite(value) else None


@dataclass(frozen=True)
class Verdict:
    """The outcome of a check."""

    kind: str
    """"right", "wrong", "unreadable" (not a number) or "unavailable" (no computed value)."""
    message: str
    computed: float | None = None
    answer: float | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def right(self) -> bool:
        return self.kind == "right"


def within(answer: float, computed: float, tolerance: float) -> bool:
    """Whether ``answer`` lies within ``tolerance`` (relative) of ``computed``."""
    return abs(answer - computed) <= tolerance * abs(computed) + 1e-12


def fmt_value(value: float, unit: str) -> str:
    """A value as the check says it: 4 significant digits, with its unit."""
    text = f"{value:.4g}".replace("-", "−")
    return text if unit in ("", "-") else f"{text} {unit}"


def check(exercise: Exercise, text: str, computed: float | None) -> Verdict:
    """Check a typed answer against the API's ``computed`` value (±``exercise.tolerance``)."""
    answer = parse_answer(text, exercise.unit)
    tol = f"±{100 * exercise.tolerance:g} %"
    if answer is None:
        return Verdict("unreadable", f"Type one number (e.g. 1.23 or 1,23), in {exercise.unit}.")
    if computed is None:
        return Verdict(
            "unavailable",
            "The API's value for this setup is not in yet: wait for the readouts, then check.",
            answer=answer,
        )
    if within(answer, computed, exercise.tolerance):
        return Verdict(
            "right",
            f"The API computes {fmt_value(computed, exercise.unit)}: yours is within {tol}.",
            computed,
            answer,
        )
    return Verdict(
        "wrong",
        f"{fmt_value(answer, exercise.unit)} is off by more than {tol}: the API computes "
        f"{fmt_value(computed, exercise.unit)}.",
        computed,
        answer,
    )


def show(exercise: Exercise, computed: float | None) -> Verdict:
    """The API's value, without an answer ("Show")."""
    if computed is None:
        return Verdict("unavailable", "The API's value for this setup is not in yet.")
    return Verdict(
        "shown",
        f"The API computes {fmt_value(computed, exercise.unit)}"
        + (f"; {exercise.lecture}." if exercise.lecture else "."),
        computed,
    )
