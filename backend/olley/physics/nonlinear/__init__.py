"""The nonlinear car: damper curves, bump and rebound stops, motion ratios and a tire that
leaves the road, integrated by one batched engine (Gillespie ch. 5; Wong §7.2)."""

from olley.physics.nonlinear.elements import (
    BumpStop,
    Damper,
    DigressiveDamper,
    Nonlinear,
    ReboundStop,
    TableDamper,
)
from olley.physics.nonlinear.engine import BatchModel, BatchRun, run_batch, sub_steps

__all__ = [
    "BatchModel",
    "BatchRun",
    "BumpStop",
    "Damper",
    "DigressiveDamper",
    "Nonlinear",
    "ReboundStop",
    "TableDamper",
    "run_batch",
    "sub_steps",
]
