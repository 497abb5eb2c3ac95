"""The nonlinear car: damper curves, bump and rebound stops, motion ratios and a tire that
leaves the road, integrated by one batched engine (Gillespie ch. 5; Wong §7.2).

Modules
-------
elements     the corner's parts: table and digressive dampers, bump and rebound stops, the block
engine       the batched fixed-step RK4 loop, compiled, for any car of masses, springs and corners
model        every car (quarter, half, full) as the engine's model, and N designs side by side
corners      one car's drive over its roads, and what a tuner reads from each corner
quarter_car  the quarter car on it (and, without a block, on the exact linear engine)
half_car     the half car with nonlinear axles, and the readouts of a run's corner
full_car     the full car with nonlinear axles
monte_carlo  the quarter car over many road realisations of a PSD: means and confidence intervals
"""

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
