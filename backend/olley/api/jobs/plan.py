"""A sweep in the core's terms: what a job evaluates, built by :mod:`olley.api.services.sweeps`."""

from __future__ import annotations

from dataclasses import dataclass

from olley.physics import sweeps as core_sweeps


@dataclass(frozen=True)
class SweepPlan:
    """A sweep request in the core's terms.

    Attributes
    ----------
    kind : {"quarter_car", "half_car"}
        The model.
    base : dict of str to float
        Every vehicle field (dotted for the half car's axles) and ``speed_m_s``.
    parameters : dict of str to list of float
        The swept parameters (``road_class`` as indices 0..7).
    evaluate : callable
        Designs → figures, each road class on its own road.
    figures : tuple of str
        The figures of the answer, in order.
    comfort, objective : str
        The Pareto front's comfort figure; the figure the best design and the optimum minimise.
    limits : dict of str to (min, max)
        The constraints.
    optimise : bool
        Whether to search the continuous optimum.
    """

    kind: str
    base: dict[str, float]
    parameters: dict[str, list[float]]
    evaluate: core_sweeps.Evaluate
    figures: tuple[str, ...]
    comfort: str
    objective: str
    limits: dict[str, tuple[float | None, float | None]]
    optimise: bool

    @property
    def count(self) -> int:
        """Number of designs."""
        return core_sweeps.grid_size([len(v) for v in self.parameters.values()])
