"""A named vehicle as the physics core's objects, and the models every preset derives alike.

A :class:`Preset` holds one vehicle as each of the core's models (quarter car, half car,
pitch-bounce, optionally the full car with roll), its roll frequency where known, and in
``sources`` the origin of, or the assumption behind, every value, keyed by the value's path in
the API's preset (e.g. ``"half_car.front.spring_rate_n_per_m"``).

The pitch-bounce model and the quarter car of a preset come from its half car in the same way
for every preset (:func:`pitch_bounce_of`, :func:`front_corner`), with the sources in
:data:`DERIVED_SOURCES`.

References
----------
MECA0525 "Comfort and road holding": the pitch-bounce model on the axles' ride rates (spring and
tire in series); the quarter car of one corner.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from olley.physics.full_car import FullCar
from olley.physics.half_car import HalfCar, pitch_bounce_equivalent, quarter_car_of_axle
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.quarter_car import QuarterCar


@dataclass(frozen=True)
class Preset:
    """A named vehicle with every model's parameters and the source of every value.

    Attributes
    ----------
    key : str
        Stable identifier, e.g. ``"lecture-pitch-bounce"``.
    name, description : str
        Human name; what the vehicle is and where it comes from.
    quarter_car : QuarterCar
        One front corner (half the front axle, its share of the body).
    half_car : HalfCar
        The body on its two axles (axle totals).
    pitch_bounce : PitchBounceVehicle
        The body on the axles' ride rates (spring and tire in series).
    full_car : FullCar or None
        The full car with roll (per wheel), ``None`` where no roll data is known.
    roll_frequency_hz : float or None
        Roll natural frequency [Hz] where known (Olley's rule 4), else ``None``.
    sources : Mapping[str, str]
        Source of, or assumption behind, every value, keyed by its path.
    aliases : tuple of str
        Other keys that name the preset by what it is (``"lecture-half-car"``); a request may
        name it by any of them.
    """

    key: str
    name: str
    description: str
    quarter_car: QuarterCar
    half_car: HalfCar
    pitch_bounce: PitchBounceVehicle
    full_car: FullCar | None
    roll_frequency_hz: float | None
    sources: Mapping[str, str]
    aliases: tuple[str, ...] = ()

    @property
    def models(self) -> tuple[str, ...]:
        """The car models the preset fills, by their field names."""
        models = ("quarter_car", "half_car", "pitch_bounce")
        return models if self.full_car is None else (*models, "full_car")


LECTURE = "MECA0525 'Comfort and road holding'"
"""How the sources name the lecture."""

NO_ROLL = "Not known: the lecture gives no roll data (Olley's rule 4 not assessed)."
"""Source of ``roll_frequency_hz`` for the lecture's examples."""


def pitch_bounce_of(car: HalfCar) -> PitchBounceVehicle:
    """The core's pitch-bounce equivalent (springs and tires in series), rates to 0.1 N/m."""
    core = pitch_bounce_equivalent(car)
    return replace(
        core,
        front_ride_rate_n_per_m=round(core.front_ride_rate_n_per_m, 1),
        rear_ride_rate_n_per_m=round(core.rear_ride_rate_n_per_m, 1),
    )


def front_corner(car: HalfCar) -> QuarterCar:
    """One front corner: the core's quarter car of the front axle, halved (same frequencies)."""
    axle = quarter_car_of_axle(car, "front")
    return QuarterCar(
        sprung_mass_kg=round(axle.sprung_mass_kg / 2.0, 1),
        unsprung_mass_kg=axle.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=axle.spring_rate_n_per_m / 2.0,
        tire_rate_n_per_m=axle.tire_rate_n_per_m / 2.0,
        damping_n_s_per_m=axle.damping_n_s_per_m / 2.0,
        tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m / 2.0,
    )


DERIVED_SOURCES: Mapping[str, str] = {
    "pitch_bounce.sprung_mass_kg": "= half_car.sprung_mass_kg.",
    "pitch_bounce.pitch_radius_of_gyration_m": "= half_car.pitch_radius_of_gyration_m.",
    "pitch_bounce.front_axle_to_cg_m": "= half_car.front_axle_to_cg_m.",
    "pitch_bounce.rear_axle_to_cg_m": "= half_car.rear_axle_to_cg_m.",
    "pitch_bounce.front_ride_rate_n_per_m": "Front spring and tire in series: "
    "k_s k_tr/(k_s + k_tr) of half_car.front (lecture, pitch-bounce model).",
    "pitch_bounce.rear_ride_rate_n_per_m": "Rear spring and tire in series: "
    "k_s k_tr/(k_s + k_tr) of half_car.rear.",
    "quarter_car.sprung_mass_kg": "Front corner: half the front axle's share m_s l_r/L.",
    "quarter_car.unsprung_mass_kg": "Front corner: half_car.front.unsprung_mass_kg / 2.",
    "quarter_car.spring_rate_n_per_m": "Front corner: half_car.front.spring_rate_n_per_m / 2.",
    "quarter_car.tire_rate_n_per_m": "Front corner: half_car.front.tire_rate_n_per_m / 2.",
    "quarter_car.damping_n_s_per_m": "Front corner: half_car.front.damping_n_s_per_m / 2.",
    "quarter_car.tire_damping_n_s_per_m": "Front corner: half_car.front.tire_damping_n_s_per_m/2.",
}
"""Sources of the values :func:`pitch_bounce_of` and :func:`front_corner` derive."""
