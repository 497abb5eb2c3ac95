"""Olley's named vehicles as the physics core's objects, each value with its source.

The lecture's two worked examples and five typical cars, as
:class:`~olley.vehicles.preset.Preset` (quarter car, half car, pitch-bounce model, full car where
roll data is known, and the origin of, or assumption behind, every value). Plain Python on
:mod:`olley.physics`: nothing here imports pydantic or the API, which converts these presets to
its schema (``GET /api/v1/presets``).

Modules
-------
preset   the Preset dataclass; the pitch-bounce model and quarter car every preset derives alike
lecture  the lecture's quarter-car and pitch-bounce examples, as core objects and as presets
typical  the design targets of the typical cars and the builder of their presets
dampers  real dampers as tables (Project Chrono's HMMWV shocks), with their sources

References
----------
MECA0525 "Comfort and road holding" (quarter-car and pitch-bounce worked examples); T. D.
Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, ch. 5 and 8; J. Y. Wong, *Theory of
Ground Vehicles*, 3rd ed., Wiley, 2001, ch. 7.
"""

from __future__ import annotations

from olley.vehicles.dampers import DAMPERS, DamperPreset, damper_preset
from olley.vehicles.lecture import pitch_bounce_preset, quarter_car_preset
from olley.vehicles.preset import Preset
from olley.vehicles.typical import DESIGNS, typical_preset

PRESETS: tuple[Preset, ...] = (
    quarter_car_preset(),
    pitch_bounce_preset(),
    *(typical_preset(design) for design in DESIGNS),
)
"""Every preset, the lecture's examples first."""


def preset(key: str) -> Preset:
    """The preset with this ``key`` (e.g. ``"sedan"``); raises KeyError for an unknown key."""
    for item in PRESETS:
        if item.key == key:
            return item
    raise KeyError(key)


__all__ = ["DAMPERS", "PRESETS", "DamperPreset", "Preset", "damper_preset", "preset"]
