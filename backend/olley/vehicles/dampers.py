"""Real dampers, as tables, with their sources: the presets a request names by key."""

from __future__ import annotations

from dataclasses import dataclass

from olley.physics.nonlinear import TableDamper

CHRONO_HMMWV = (
    "Project Chrono, data/vehicle/hmmwv/suspension/HMMWV_DoubleWishbone{}_mapShock.json (BSD-3 "
    "licence): the shock's force map at its first deformation, 0.2733 m (near full extension, "
    "where the map's forces are the largest); Chrono's own force convention, positive resisting "
    "extension."
)


@dataclass(frozen=True)
class DamperPreset:
    """A named damper curve and where it comes from."""

    key: str
    name: str
    description: str
    damper: TableDamper
    source: str


DAMPERS: tuple[DamperPreset, ...] = (
    DamperPreset(
        key="hmmwv-front-shock",
        name="HMMWV front shock",
        description="The front shock absorber of the HMMWV (AM General M1097) of Project "
        "Chrono's vehicle models: digressive in compression, five times stiffer in rebound.",
        damper=TableDamper(
            (-0.666667, -0.333333, 0.0, 0.333333, 0.666667),
            (-3931.01, -1965.51, 0.0, 20022.8, 40045.7),
        ),
        source=CHRONO_HMMWV.format("Front"),
    ),
    DamperPreset(
        key="hmmwv-rear-shock",
        name="HMMWV rear shock",
        description="The rear shock absorber of the same HMMWV model, for the heavier rear axle.",
        damper=TableDamper(
            (-0.666667, -0.333333, 0.0, 0.333333, 0.666667),
            (-5691.62, -2845.81, 0.0, 21307.1, 42614.2),
        ),
        source=CHRONO_HMMWV.format("Rear"),
    ),
)
"""The damper presets, by key."""


def damper_preset(key: str) -> DamperPreset:
    """The damper preset of this key; ValueError that lists the keys for another."""
    for item in DAMPERS:
        if item.key == key:
            return item
    keys = ", ".join(item.key for item in DAMPERS)
    raise ValueError(f"damper {key!r} is not a damper preset; the dampers are: {keys}")
