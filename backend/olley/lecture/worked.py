"""The lecture's worked examples, with the lecture's printed numbers beside the core's.

Three examples: the quarter car (1814/181 kg, 88/704 kN/m), the pitch-bounce exercise (2120 kg,
r_y 1.33 m, 35/38 kN/m) and Olley's four rules on the exercise car. Each value of Olley's comes
from the core (:mod:`olley.physics.quarter_car`, :mod:`olley.physics.sdof`,
:mod:`olley.physics.pitch_bounce`, :mod:`olley.physics.olley_rules`); ω is written from a
frequency as 2πf, or from ω² as its square root, nothing more.

A lecture value *agrees* when Olley's value rounds to it: the difference is at most half a unit
of the last digit the slide prints.

References
----------
Lecture MECA0525 "Comfort and road holding": quarter car, "Exercise", '"Exact" body and wheel
hop frequencies', "Approximate body and wheel hop frequencies"; pitch and bounce,
"Characteristic equation", "Exercise"; Olley's rules 1 to 4.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from decimal import Decimal

from olley.physics.olley_rules import olley_rules, ride_frequency_balance
from olley.physics.pitch_bounce import PitchBounceModes, pitch_bounce_modes
from olley.physics.quarter_car import (
    QuarterCar,
    QuarterCarModes,
    quarter_car_modes,
    undamped_frequencies_rad_s2,
)
from olley.physics.sdof import series_rate_n_per_m
from olley.vehicles.lecture import lecture_pitch_bounce, lecture_quarter_car

CHARACTERISTIC_EQUATION_NOTE = (
    "With z = Z cos ωt and θ = Θ cos ωt the equations of motion give "
    "(D1 − ω²) Z + D2 Θ = 0 and (D2/r_y²) Z + (D3 − ω²) Θ = 0, and the determinant of this "
    "system is the characteristic equation ω⁴ − (D1 + D3) ω² + (D1 D3 − D2²/r_y²) = 0. "
    "The slide prints the constant term as D1 D3 − D2/r_y²; the determinant has D2 · D2/r_y², "
    "and the slide's own root formulas, ω² = (D1 + D3)/2 ∓ √((D1 − D3)²/4 + D2²/r_y²), and its "
    "exercise (0.89 and 1.04 Hz) use D2²/r_y². Olley solves the corrected equation; the "
    "oscillation centres are then l0 = D2/(ω² − D1), and l01 · l02 = −r_y²."
)
"""The corrected characteristic equation, after the docstring of
:func:`olley.physics.pitch_bounce.pitch_bounce_modes` (its Notes, "Derivation")."""


@dataclass(frozen=True)
class WorkedValue:
    """One number of a worked example.

    Attributes
    ----------
    example : str
        "quarter car" or "pitch-bounce".
    quantity : str
        What the number is.
    symbol : str
        The lecture's symbol.
    unit : str
        Its unit.
    lecture : str
        The value as the slide prints it (decimal point, "" if the slide gives none).
    olley : float
        The core's value, unrounded.
    agrees : bool or None
        Olley's value rounds to the lecture's printed digits; None without a lecture value.
    comment : str
        Why a value does not agree, or where it comes from.
    """

    example: str
    quantity: str
    symbol: str
    unit: str
    lecture: str
    olley: float
    agrees: bool | None
    comment: str

    @property
    def olley_shown(self) -> str:
        """Olley's value with one digit more than the lecture prints (4 significant if none)."""
        if not self.lecture:
            return f"{self.olley:.4g}"
        return f"{self.olley:.{_decimals(self.lecture) + 1}f}"


def _decimals(printed: str) -> int:
    """Number of decimals of a printed number ("1.0442" → 4, "10.5" → 1, "-2.09" → 2)."""
    exponent = Decimal(printed).as_tuple().exponent
    if not isinstance(exponent, int):
        raise ValueError(f"not a finite number: {printed!r}")
    return max(-exponent, 0)


def _value(
    example: str,
    quantity: str,
    symbol: str,
    unit: str,
    lecture: str,
    olley: float,
    comment: str = "",
) -> WorkedValue:
    agrees: bool | None = None
    if lecture:
        half_unit = Decimal(5).scaleb(-_decimals(lecture) - 1)
        agrees = abs(Decimal(repr(olley)) - Decimal(lecture)) <= half_unit
    return WorkedValue(example, quantity, symbol, unit, lecture, olley, agrees, comment)


def _quarter_car_exact(car: QuarterCar, modes: QuarterCarModes) -> tuple[WorkedValue, ...]:
    """The exercise's summary and its "exact" frequencies (the quartic's roots)."""
    w1_sq, w2_sq = undamped_frequencies_rad_s2(car)
    q = "quarter car"
    cancellation = (
        "The slide computes ω_n1² = (B1 − ρ)/(2A1) with ρ rounded to 5 digits (1.4243e9): "
        "B1 − ρ keeps only 3 of them, so its 43.043 and 1.0442 Hz are low by 0.06 % and 0.03 %. "
        "Olley's exact value does not cancel (ω_n1² = 2C1/(B1 + ρ))."
    )
    return (
        _value(
            q, "body frequency (exercise summary)", "f_n1", "Hz", "1.04", modes.body_frequency_hz
        ),
        _value(
            q,
            "wheel-hop frequency (exercise summary)",
            "f_n2",
            "Hz",
            "10.5",
            modes.wheel_hop_frequency_hz,
        ),
        _value(q, "body ω² (exact)", "ω_n1²", "rad²/s²", "43.043", w1_sq, cancellation),
        _value(
            q,
            "body ω (exact)",
            "ω_n1",
            "rad/s",
            "6.5008",
            math.sqrt(w1_sq),
            "A misprint on the slide: √43.043 = 6.5607, which gives its own 1.0442 Hz.",
        ),
        _value(
            q,
            "body frequency (exact)",
            "f_n1",
            "Hz",
            "1.0442",
            modes.body_frequency_hz,
            cancellation,
        ),
        _value(q, "wheel-hop ω² (exact)", "ω_n2²", "rad²/s²", "4381.1", w2_sq),
        _value(q, "wheel-hop ω (exact)", "ω_n2", "rad/s", "66.19", math.sqrt(w2_sq)),
        _value(
            q, "wheel-hop frequency (exact)", "f_n2", "Hz", "10.534", modes.wheel_hop_frequency_hz
        ),
    )


def _quarter_car_approximate(car: QuarterCar, modes: QuarterCarModes) -> tuple[WorkedValue, ...]:
    """The approximate frequencies: spring and tire in series, and the wheel on both rates."""
    q = "quarter car"
    return (
        _value(
            q,
            "spring and tire in series",
            "k*",
            "N/m",
            "78222.2",
            series_rate_n_per_m(car.spring_rate_n_per_m, car.tire_rate_n_per_m),
        ),
        _value(
            q,
            "body frequency (approximate)",
            "f_body",
            "Hz",
            "1.0451",
            modes.body_frequency_approx_hz,
            "√(k*/m_s)/2π: 0.06 % above the exact value.",
        ),
        _value(
            q,
            "wheel-hop frequency (approximate)",
            "f_wheel",
            "Hz",
            "10.528",
            modes.wheel_hop_frequency_approx_hz,
            "√((k_s + k_tr)/m_us)/2π: 0.06 % below the exact value.",
        ),
    )


def quarter_car_values() -> tuple[WorkedValue, ...]:
    """The quarter-car exercise: exact and approximate body and wheel-hop frequencies.

    References
    ----------
    Lecture MECA0525, quarter car, "Exercise" (f_n1 = 1.04 Hz, f_n2 = 10.5 Hz), '"Exact" body
    and wheel hop frequencies' (ρ = 1.4243e9, ω_n1² = 43.043, f_n1 = 1.0442 Hz,
    ω_n2² = 4381.1, f_n2 = 10.534 Hz), "Approximate body and wheel hop frequencies"
    (k* = 78 222 N/m, 1.0451 Hz, 10.528 Hz); core
    :func:`olley.physics.quarter_car.undamped_frequencies_rad_s2`,
    :func:`~olley.physics.quarter_car.quarter_car_modes`,
    :func:`olley.physics.sdof.series_rate_n_per_m`.
    """
    car = lecture_quarter_car()
    modes = quarter_car_modes(car)
    return (*_quarter_car_exact(car, modes), *_quarter_car_approximate(car, modes))


def _pitch_bounce_coefficients(result: PitchBounceModes) -> tuple[WorkedValue, ...]:
    """D1, D2, D3 and the uncoupled frequencies of the pitch-bounce exercise (Wong Fig 7.7)."""
    p = "pitch-bounce"
    return (
        _value(p, "(k_f + k_r)/m_s", "D1", "1/s²", "34.43", result.d1_per_s2),
        _value(p, "(k_r l_r − k_f l_f)/m_s", "D2", "m/s²", "6.83", result.d2_m_per_s2),
        _value(p, "(k_f l_f² + k_r l_r²)/I_y", "D3", "1/s²", "39.26", result.d3_per_s2),
        _value(
            p,
            "uncoupled bounce frequency √D1/2π",
            "f_z",
            "Hz",
            "",
            result.uncoupled_bounce_frequency_hz,
            "Not on the slide.",
        ),
        _value(
            p,
            "uncoupled pitch frequency √D3/2π",
            "f_θ",
            "Hz",
            "",
            result.uncoupled_pitch_frequency_hz,
            "Not on the slide.",
        ),
    )


def _pitch_bounce_mode_values(result: PitchBounceModes) -> tuple[WorkedValue, ...]:
    """The coupled modes of the pitch-bounce exercise: ω², frequencies, oscillation centres."""
    first, second = result.modes
    p = "pitch-bounce"
    l01 = first.oscillation_centre_m
    l02 = second.oscillation_centre_m
    if l01 is None or l02 is None:
        raise ValueError("the exercise car is coupled: both oscillation centres are finite")
    return (
        _value(
            p,
            "first mode ω²",
            "ω_n1²",
            "rad²/s²",
            "31.17",
            (2.0 * math.pi * first.frequency_hz) ** 2,
            "The slide's unit reads s⁻¹; ω² is in s⁻².",
        ),
        _value(
            p,
            f"first mode frequency ({first.character}-like)",
            "f_n1",
            "Hz",
            "0.89",
            first.frequency_hz,
        ),
        _value(
            p,
            "second mode ω²",
            "ω_n2²",
            "rad²/s²",
            "42.52",
            (2.0 * math.pi * second.frequency_hz) ** 2,
        ),
        _value(
            p,
            f"second mode frequency ({second.character}-like)",
            "f_n2",
            "Hz",
            "1.04",
            second.frequency_hz,
        ),
        _value(
            p,
            "first oscillation centre (from the CG, + towards the front)",
            "l01",
            "m",
            "-2.09",
            l01,
            "The slide truncates: −2.0953 m rounds to −2.10 m.",
        ),
        _value(
            p,
            "second oscillation centre (from the CG, + towards the front)",
            "l02",
            "m",
            "0.84",
            l02,
        ),
    )


def pitch_bounce_values() -> tuple[WorkedValue, ...]:
    """The pitch-bounce exercise: D1, D2, D3, the coupled frequencies, the oscillation centres.

    References
    ----------
    Lecture MECA0525, pitch and bounce, "Exercise" (D1 = 34.43 s⁻², D2 = 6.83 m s⁻²,
    D3 = 39.26 s⁻², ω_n1² = 31.17, f_n1 = 0.89 Hz, ω_n2² = 42.52, f_n2 = 1.04 Hz,
    l01 = −2.09 m, l02 = +0.84 m); core :func:`olley.physics.pitch_bounce.pitch_bounce_modes`.
    """
    result = pitch_bounce_modes(lecture_pitch_bounce())
    return (*_pitch_bounce_coefficients(result), *_pitch_bounce_mode_values(result))


@dataclass(frozen=True)
class RuleVerdict:
    """Olley's verdict on one rule for the exercise car.

    Attributes
    ----------
    rule : int
        1 to 4.
    statement : str
        The rule as the lecture states it.
    passed : bool or None
        The core's verdict (None: not assessed).
    message : str
        The core's message, with its numbers.
    """

    rule: int
    statement: str
    passed: bool | None
    message: str


RULE_STATEMENTS = (
    "The front suspension should have a 30 % lower ride rate than the rear: the spring "
    "stiffness centre at least 6.5 % of the wheelbase behind the CG.",
    "The pitch and bounce frequencies close together: the bounce frequency less than 1.2 times "
    "the pitch frequency.",
    "No frequency greater than 1.3 Hz (a static deflection of roughly 15 cm).",
    "The roll frequency approximately equal to the pitch and bounce frequencies.",
)
"""Olley's rules 1 to 4, in the lecture's words (slide "Olley's rules")."""


def olley_rule_verdicts() -> tuple[RuleVerdict, ...]:
    """Olley's four rules on the lecture's pitch-bounce exercise car (no roll data: rule 4 open).

    References
    ----------
    Lecture MECA0525, Olley's rules 1 to 4; Gillespie ch. 5 (Olley's criteria); core
    :func:`olley.physics.olley_rules.olley_rules`.
    """
    rules = olley_rules(lecture_pitch_bounce(), roll_frequency_hz=None)
    return tuple(
        RuleVerdict(rule.rule, statement, rule.passed, rule.message)
        for rule, statement in zip(rules, RULE_STATEMENTS, strict=True)
    )


def worked_examples_json(
    quarter_car: Sequence[WorkedValue],
    pitch_bounce: Sequence[WorkedValue],
    rules: Sequence[RuleVerdict],
) -> dict[str, object]:
    """Every worked example as one JSON-ready dictionary: the vehicles, and the values of
    :func:`quarter_car_values`, :func:`pitch_bounce_values` and :func:`olley_rule_verdicts`."""
    balance = ride_frequency_balance(lecture_pitch_bounce())
    return {
        "quarter_car": {
            "vehicle": asdict(lecture_quarter_car()),
            "values": [_row(v) for v in quarter_car],
        },
        "pitch_bounce": {
            "vehicle": asdict(lecture_pitch_bounce()),
            "values": [_row(v) for v in pitch_bounce],
            "characteristic_equation": CHARACTERISTIC_EQUATION_NOTE,
        },
        "olley_rules": {
            "vehicle": "pitch-bounce exercise car",
            "ride_frequency_balance": asdict(balance),
            "rules": [asdict(verdict) for verdict in rules],
        },
    }


def _row(value: WorkedValue) -> dict[str, object]:
    row = asdict(value)
    row["olley_shown"] = value.olley_shown
    return row


WORKED_CSV_HEADERS = (
    "example [-]",
    "quantity [-]",
    "symbol [-]",
    "unit [-]",
    "lecture [unit]",
    "olley [unit]",
    "olley_shown [unit]",
    "agrees [-]",
    "comment [-]",
)
"""Headers of ``worked_examples.csv``: the values of both examples, one per row."""


def worked_csv_rows(values: Sequence[WorkedValue]) -> list[list[str]]:
    """The rows of ``worked_examples.csv`` of ``values`` (strings, full precision for Olley's
    values)."""
    rows: list[list[str]] = []
    for value in values:
        rows.append(
            [
                value.example,
                value.quantity,
                value.symbol,
                value.unit,
                value.lecture,
                repr(value.olley),
                value.olley_shown,
                "" if value.agrees is None else str(value.agrees).lower(),
                value.comment,
            ]
        )
    return rows
