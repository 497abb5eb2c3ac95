"""Design-space exploration: grids of designs, the comfort–road-holding Pareto front, constraints,
the best design of a grid and a continuous optimum.

A sweep evaluates the random response of every design of a cartesian grid at once
(:func:`olley.physics.random_response.quarter_car_random_figures` and its half-car twin), then
looks at the trade-off the ride literature draws as carpet plots: comfort (the Wk-weighted r.m.s.
body or seat acceleration) against road holding (the r.m.s. dynamic tire load over the static
load), under limits such as the r.m.s. suspension travel.

References
----------
- Sharp, R. S. & Crolla, D. A. (1987), "Road vehicle suspension system design — a review",
  Vehicle System Dynamics 16(3) (the conflicting demands of comfort, road holding and working
  space, and carpet plots of spring rate and damping).
- Gobbi, M. & Mastinu, G. (2001), "Analytical description and optimization of the dynamic
  behaviour of passively suspended road vehicles", J. Sound Vib. 245(3) (Pareto-optimal quarter
  cars on a white-velocity road).
- Deb, K., *Multi-Objective Optimization using Evolutionary Algorithms*, §2.4 (non-dominated sets;
  the sort-and-scan algorithm for two objectives).
- Kraft, D. (1988), "A software package for sequential quadratic programming", DFVLR-FB 88-28
  (SLSQP, as in ``scipy.optimize.minimize``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import (
    HALF_CAR_FIGURES,
    QUARTER_CAR_FIGURES,
    ROAD_CLASS_PARAMETER,
)
from scipy import optimize

from olley.physics.half_car.model import HALF_CAR_FIELDS
from olley.physics.quarter_car import QUARTER_CAR_FIELDS
from olley.physics.random_response.half_car_random import half_car_random_figures
from olley.physics.random_response.quarter_car_random import quarter_car_random_figures
from olley.physics.road_psd import (
    DEFAULT_BAND_CYCLES_PER_M,
    ISO8608_CLASSES,
    RoadPsd,
    iso8608_psd,
)

FloatArray = NDArray[np.float64]
Figures = dict[str, FloatArray]
"""Figure name → one value per design."""
Evaluate = Callable[[Mapping[str, FloatArray]], Figures]
"""Maps designs (parameter name → N values) to their figures (figure name → N values)."""

OPTIMUM_MAX_ITERATIONS: Final[int] = 60
"""Iterations of SLSQP for the continuous optimum."""

OPTIMUM_STEP: Final[float] = 1e-6
"""Central-difference step of the optimum's gradients, as a fraction of each parameter's range."""


def cartesian(parameters: Mapping[str, Sequence[float]]) -> dict[str, FloatArray]:
    """Return every combination of the parameters' values, the last parameter varying fastest.

    Parameters
    ----------
    parameters : mapping of str to sequence of float
        Each parameter's values.

    Returns
    -------
    dict of str to ndarray
        Each parameter's value in every design; N = the product of the lengths.

    References
    ----------
    ``itertools.product`` order (row-major, as ``numpy.meshgrid(..., indexing="ij")``).
    """
    names = list(parameters)
    if not names:
        return {}
    grids = np.meshgrid(
        *(np.asarray(parameters[n], dtype=np.float64) for n in names), indexing="ij"
    )
    return {name: grid.ravel() for name, grid in zip(names, grids, strict=True)}


def grid_size(lengths: Sequence[int]) -> int:
    """The number of designs of a grid with these list lengths (an exact int, however large)."""
    return int(np.prod([int(n) for n in lengths], dtype=object)) if lengths else 1


def pareto_front(first: ArrayLike, second: ArrayLike, mask: ArrayLike | None = None) -> list[int]:
    """Return the indices of the designs that no other design dominates, both objectives minimised.

    Parameters
    ----------
    first, second : array_like, shape (N,)
        The two objectives (e.g. the weighted acceleration and the dynamic-to-static load ratio).
    mask : array_like of bool, shape (N,), optional
        Only these designs compete (e.g. the feasible ones).

    Returns
    -------
    list of int
        Indices of the non-dominated designs, by increasing first objective. Of designs with equal
        objectives, the first index is kept.

    Notes
    -----
    Design a dominates b when a ≤ b in both objectives and a < b in one. Sorted by (first,
    second), a design is on the front when its second objective is below that of every design
    before it: one pass after an O(N log N) sort.

    References
    ----------
    Deb, *Multi-Objective Optimization using Evolutionary Algorithms*, §2.4.
    """
    f1 = np.asarray(first, dtype=np.float64)
    f2 = np.asarray(second, dtype=np.float64)
    if f1.shape != f2.shape or f1.ndim != 1:
        raise ValueError("the two objectives must be 1-D arrays of the same length")
    candidates = np.arange(f1.size) if mask is None else np.flatnonzero(np.asarray(mask, bool))
    order = candidates[np.lexsort((candidates, f2[candidates], f1[candidates]))]
    front: list[int] = []
    best = np.inf
    for index in order:
        if f2[index] < best:
            front.append(int(index))
            best = f2[index]
    return front


def feasible(
    figures: Mapping[str, FloatArray], limits: Mapping[str, tuple[float | None, float | None]]
) -> NDArray[np.bool_]:
    """Return which designs meet every limit (min ≤ figure ≤ max; None for no bound).

    References
    ----------
    Sharp & Crolla (1987) (a working-space limit on the suspension travel).
    """
    n = len(next(iter(figures.values())))
    ok = np.ones(n, dtype=bool)
    for name, (low, high) in limits.items():
        values = figures[name]
        if low is not None:
            ok &= values >= low
        if high is not None:
            ok &= values <= high
    return ok


def best_design(objective: FloatArray, mask: NDArray[np.bool_]) -> int | None:
    """The index of the lowest objective among the designs of ``mask``, or None if none is."""
    if not mask.any():
        return None
    candidates = np.flatnonzero(mask)
    return int(candidates[np.argmin(objective[candidates])])


@dataclass(frozen=True)
class Optimum:
    """A continuous optimum over the parameters' ranges.

    Attributes
    ----------
    design : dict of str to float
        The parameters' values (those not optimised keep the start's values).
    figures : dict of str to float
        Every figure at the design.
    feasible : bool
        Whether the design meets every limit (within 1e-9 relative).
    success : bool
        Whether SLSQP converged.
    message : str
        SLSQP's message, and which design is better when the grid's best beats it.
    iterations : int
        SLSQP iterations.
    """

    design: dict[str, float]
    figures: dict[str, float]
    feasible: bool
    success: bool
    message: str
    iterations: int


class _ScaledProblem:
    """The optimisation in parameters scaled to [0, 1] over their ranges: the objective and the
    limits, each (max − figure)/scale ≥ 0 or (figure − min)/scale ≥ 0 with scale = |bound| or
    1, with their central-difference gradients from one batch of 1 + 2d designs (Kraft 1988)."""

    def __init__(
        self,
        evaluate: Evaluate,
        start: Mapping[str, float],
        ranges: Mapping[str, tuple[float, float]],
        objective: str,
        limits: Mapping[str, tuple[float | None, float | None]],
    ) -> None:
        self.evaluate, self.objective = evaluate, objective
        self.names = list(ranges)
        self.low = np.array([ranges[n][0] for n in self.names])
        self.span = np.array([ranges[n][1] - ranges[n][0] for n in self.names])
        if np.any(self.span <= 0):
            raise ValueError("each optimised parameter needs a range low < high")
        self.fixed = {k: float(v) for k, v in start.items()}
        self.checks = [
            (name, bound, sign)
            for name, (lo, hi) in limits.items()
            for bound, sign in ((lo, -1.0), (hi, 1.0))
            if bound is not None
        ]
        self.cache: dict[bytes, tuple[FloatArray, FloatArray, FloatArray, FloatArray]] = {}

    def designs(self, x: FloatArray) -> tuple[dict[str, FloatArray], FloatArray]:
        """The point x and its central differences as designs, and the points after clipping."""
        d = len(self.names)
        h = OPTIMUM_STEP
        points = np.repeat(x[None, :], 1 + 2 * d, axis=0)
        for i in range(d):
            points[1 + 2 * i, i] += h
            points[2 + 2 * i, i] -= h
        points = np.clip(points, 0.0, 1.0)
        values = {k: np.full(points.shape[0], v) for k, v in self.fixed.items()}
        for i, name in enumerate(self.names):
            values[name] = self.low[i] + self.span[i] * points[:, i]
        return values, points

    def evaluated(self, x: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """(objective, its gradient, constraints ≥ 0, their Jacobian) at x, cached."""
        key = np.asarray(x, dtype=np.float64).tobytes()
        if key not in self.cache:
            batch, points = self.designs(np.asarray(x, dtype=np.float64))
            figures = self.evaluate(batch)
            columns = [figures[self.objective]] + [
                sign * (figures[name] - bound) / (abs(bound) or 1.0)
                for name, bound, sign in self.checks
            ]
            table = np.vstack(columns)  # (1 + C, 1 + 2d)
            steps = points[1::2, :].diagonal() - points[2::2, :].diagonal()
            gradient = (table[:, 1::2] - table[:, 2::2]) / np.where(steps > 0, steps, 1.0)
            self.cache[key] = (table[0, 0:1], gradient[0], -table[1:, 0], -gradient[1:])
        return self.cache[key]

    def design_at(self, x: FloatArray) -> dict[str, float]:
        """The design at the scaled point x (the other parameters as the start's)."""
        design = dict(self.fixed)
        for i, name in enumerate(self.names):
            design[name] = float(self.low[i] + self.span[i] * x[i])
        return design


def _within_limits(
    figures: Mapping[str, float], limits: Mapping[str, tuple[float | None, float | None]]
) -> bool:
    """Every limited figure within its bounds, to 1e-9 of the bound's size."""
    return all(
        (lo is None or figures[name] >= lo - 1e-9 * (abs(lo) or 1.0))
        and (hi is None or figures[name] <= hi + 1e-9 * (abs(hi) or 1.0))
        for name, (lo, hi) in limits.items()
    )


def continuous_optimum(
    evaluate: Evaluate,
    start: Mapping[str, float],
    ranges: Mapping[str, tuple[float, float]],
    objective: str,
    limits: Mapping[str, tuple[float | None, float | None]],
) -> Optimum:
    """Minimise one figure over a box of parameters under limits on others, by SLSQP.

    Parameters
    ----------
    evaluate : callable
        Designs → figures (one batch call per iteration: the point and its central differences).
    start : mapping of str to float
        The starting design (every parameter, e.g. the best design of the grid).
    ranges : mapping of str to (float, float)
        The parameters to optimise and their bounds, low < high.
    objective : str
        The figure to minimise.
    limits : mapping of str to (min or None, max or None)
        Bounds on figures.

    Returns
    -------
    Optimum
        The design, its figures, whether it is feasible and SLSQP's report.

    Notes
    -----
    The parameters are scaled to [0, 1] over their ranges. The objective and each limit (as
    (max − figure)/scale ≥ 0 and (figure − min)/scale ≥ 0, scale = |bound| or 1) are evaluated
    with their gradients by central differences of step 1e-6 of the range, the 1 + 2d designs in
    one batch.

    References
    ----------
    Kraft (1988), SLSQP; ``scipy.optimize.minimize(method="SLSQP")``; Sharp & Crolla (1987).
    """
    problem = _ScaledProblem(evaluate, start, ranges, objective, limits)
    evaluated = problem.evaluated
    scaled = (np.array([start[n] for n in problem.names]) - problem.low) / problem.span
    x0 = np.clip(scaled, 0.0, 1.0)
    constraints = (
        [
            {
                "type": "ineq",
                "fun": lambda x: evaluated(x)[2],
                "jac": lambda x: evaluated(x)[3],
            }
        ]
        if problem.checks
        else []
    )
    result = optimize.minimize(
        lambda x: float(evaluated(x)[0][0]),
        x0,
        jac=lambda x: evaluated(x)[1],
        method="SLSQP",
        bounds=[(0.0, 1.0)] * len(problem.names),
        constraints=constraints,
        options={"maxiter": OPTIMUM_MAX_ITERATIONS, "ftol": 1e-10},
    )
    design = problem.design_at(np.clip(np.asarray(result.x, dtype=np.float64), 0.0, 1.0))
    figures = {
        k: float(v[0]) for k, v in evaluate({k: np.array([v]) for k, v in design.items()}).items()
    }
    return Optimum(
        design=design,
        figures=figures,
        feasible=_within_limits(figures, limits),
        success=bool(result.success),
        message=str(result.message),
        iterations=int(result.nit),
    )


def sweep_parameters(designs: Mapping[str, FloatArray]) -> dict[str, tuple[float, float]]:
    """The parameters of a grid that take more than one value, with their (min, max)."""
    return {
        name: (float(values.min()), float(values.max()))
        for name, values in designs.items()
        if values.size and values.max() > values.min()
    }


def chunks(n: int, size: int) -> list[tuple[int, int]]:
    """The [start, stop) slices that cut ``n`` designs into chunks of at most ``size``."""
    return [(i, min(i + size, n)) for i in range(0, n, size)] if n else []


AXLE_FIGURES: Final[tuple[str, ...]] = tuple(
    name.split(".", 1)[1] for name in HALF_CAR_FIGURES if name.startswith("front.")
)
"""The figures of one axle of a half car in a sweep."""

COMFORT_FIGURE: Final[dict[str, str]] = {
    "quarter_car": "weighted_body_acceleration_rms_m_s2",
    "half_car": "weighted_seat_acceleration_rms_m_s2",
}
"""The comfort objective of the Pareto front (ISO 2631-1 a_w)."""

ROAD_HOLDING_FIGURE: Final[str] = "dynamic_to_static_load_ratio"
"""The road-holding objective of the Pareto front (the worse axle's, for the half car)."""


def quarter_car_figures(
    designs: Mapping[str, FloatArray],
    road: RoadPsd,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
) -> Figures:
    """The sweep figures of quarter cars: ``designs`` holds every :class:`QuarterCar` field and
    ``speed_m_s``, N values each (see :func:`quarter_car_random_figures`)."""
    r = quarter_car_random_figures(
        {k: designs[k] for k in QUARTER_CAR_FIELDS}, road, designs["speed_m_s"], band_cycles_per_m
    )
    return {name: np.asarray(getattr(r, name), dtype=np.float64) for name in QUARTER_CAR_FIGURES}


def half_car_figures(
    designs: Mapping[str, FloatArray],
    road: RoadPsd,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    seat_position_m: float = 0.0,
) -> Figures:
    """The sweep figures of half cars: ``designs`` holds every name of :data:`HALF_CAR_FIELDS`
    and ``speed_m_s``, N values each (see :func:`half_car_random_figures`)."""
    r = half_car_random_figures(
        {k: designs[k] for k in HALF_CAR_FIELDS},
        road,
        designs["speed_m_s"],
        seat_position_m,
        band_cycles_per_m,
    )
    figures: Figures = {
        "seat_acceleration_rms_m_s2": r.seat_acceleration_rms_m_s2,
        "weighted_seat_acceleration_rms_m_s2": r.weighted_seat_acceleration_rms_m_s2,
        "pitch_acceleration_rms_rad_s2": r.pitch_acceleration_rms_rad_s2,
        "absorbed_power_w": r.absorbed_power_w,
    }
    for axle, values in (("front", r.front), ("rear", r.rear)):
        for name in AXLE_FIGURES:
            figures[f"{axle}.{name}"] = np.asarray(getattr(values, name), dtype=np.float64)
    for name in ("suspension_travel_rms_m", "dynamic_to_static_load_ratio", "lift_off_probability"):
        figures[name] = np.maximum(figures[f"front.{name}"], figures[f"rear.{name}"])
    return {name: figures[name] for name in HALF_CAR_FIGURES}


def by_road_class(
    figures_of: Callable[[Mapping[str, FloatArray], RoadPsd], Figures], road: RoadPsd
) -> Evaluate:
    """An :data:`Evaluate` that computes each ISO 8608 class of the designs' ``road_class`` (if
    any, carried as the class's index 0..7 for A..H) on its own road, else every design on
    ``road``."""

    def evaluate(designs: Mapping[str, FloatArray]) -> Figures:
        if ROAD_CLASS_PARAMETER not in designs:
            return figures_of(designs, road)
        classes = np.rint(designs[ROAD_CLASS_PARAMETER]).astype(int)
        n = classes.size
        out: Figures = {}
        for k in np.unique(classes):
            where = np.flatnonzero(classes == k)
            part = {name: values[where] for name, values in designs.items()}
            result = figures_of(part, iso8608_psd(ISO8608_CLASSES[int(k)]))
            for name, values in result.items():
                out.setdefault(name, np.empty(n))[where] = values
        return out

    return evaluate


@dataclass(frozen=True)
class SweepResult:
    """A sweep's answer.

    Attributes
    ----------
    designs : dict of str to ndarray
        Every swept parameter's value in each design (``road_class`` as index 0..7).
    figures : dict of str to ndarray
        Every figure of each design.
    pareto_front : list of int
        Designs not dominated in (comfort, road holding).
    feasible : ndarray of bool or None
        Designs meeting every limit (None without limits).
    feasible_pareto_front : list of int or None
        The front among the feasible designs (None without limits).
    best : int or None
        The feasible design of lowest objective (None when no design is feasible).
    optimum : Optimum or None
        The continuous optimum, when asked for and there is a range to search.
    """

    designs: dict[str, FloatArray]
    figures: Figures
    pareto_front: list[int]
    feasible: NDArray[np.bool_] | None
    feasible_pareto_front: list[int] | None
    best: int | None
    optimum: Optimum | None


def grid_designs(
    base: Mapping[str, float], parameters: Mapping[str, Sequence[float]]
) -> dict[str, FloatArray]:
    """Every design of the grid of ``parameters`` (cartesian product), with the values of
    ``base`` for the parameters that are not swept: N values per name."""
    swept = cartesian(parameters)
    n = grid_size([len(v) for v in parameters.values()])
    designs = {k: np.full(n, float(v)) for k, v in base.items()}
    designs.update(swept)
    return designs


def analyse(
    designs: Mapping[str, FloatArray],
    swept: Sequence[str],
    figures: Figures,
    evaluate: Evaluate,
    comfort: str,
    objective: str,
    limits: Mapping[str, tuple[float | None, float | None]],
    optimise: bool,
    road_holding: str = ROAD_HOLDING_FIGURE,
) -> SweepResult:
    """The Pareto front, the feasible designs, the best design and the optimum of evaluated designs.

    Parameters
    ----------
    designs : mapping of str to ndarray
        Every parameter of every design (:func:`grid_designs`).
    swept : sequence of str
        The swept parameters (the answer's ``designs``; the optimum searches their ranges).
    figures : mapping of str to ndarray
        The designs' figures (``evaluate(designs)``, perhaps computed in chunks elsewhere).
    evaluate : callable
        Designs → figures, for the optimum's iterations.
    comfort : str
        The comfort figure of the Pareto front.
    objective : str
        The figure the best design and the optimum minimise.
    limits : mapping of str to (min or None, max or None)
        Bounds on figures that make a design feasible.
    optimise : bool
        Also search the continuous optimum over the swept numeric ranges (SLSQP), from the best
        design (no optimum when no design is feasible or nothing numeric is swept).
    road_holding : str
        The road-holding figure of the Pareto front.

    Returns
    -------
    SweepResult

    References
    ----------
    Sharp & Crolla (1987); Gobbi & Mastinu (2001); Deb §2.4.
    """
    n = len(figures[comfort])
    front = pareto_front(figures[comfort], figures[road_holding])
    ok = feasible(figures, limits) if limits else None
    mask = np.ones(n, dtype=bool) if ok is None else ok
    best = best_design(figures[objective], mask)
    optimum = None
    ranges = {
        k: v
        for k, v in sweep_parameters({k: designs[k] for k in swept}).items()
        if k != ROAD_CLASS_PARAMETER
    }
    if optimise and best is not None and ranges:
        start = {k: float(v[best]) for k, v in designs.items()}
        optimum = continuous_optimum(evaluate, start, ranges, objective, limits)
    return SweepResult(
        designs={k: np.asarray(designs[k]) for k in swept},
        figures=dict(figures),
        pareto_front=front,
        feasible=ok,
        feasible_pareto_front=None
        if ok is None
        else pareto_front(figures[comfort], figures[road_holding], ok),
        best=best,
        optimum=optimum,
    )


def run_sweep(
    evaluate: Evaluate,
    base: Mapping[str, float],
    parameters: Mapping[str, Sequence[float]],
    comfort: str,
    objective: str,
    limits: Mapping[str, tuple[float | None, float | None]],
    optimise: bool,
    road_holding: str = ROAD_HOLDING_FIGURE,
) -> SweepResult:
    """Evaluate the grid of ``parameters`` around ``base`` in one call, then :func:`analyse` it.

    Parameters
    ----------
    evaluate : callable
        Designs → figures (e.g. :func:`by_road_class` of :func:`quarter_car_figures`).
    base : mapping of str to float
        The values of every parameter that is not swept (the vehicle, the speed).
    parameters : mapping of str to sequence of float
        The swept parameters' values; the designs are their cartesian product.
    comfort, objective, limits, optimise, road_holding
        As for :func:`analyse`.

    Returns
    -------
    SweepResult

    References
    ----------
    Sharp & Crolla (1987); Gobbi & Mastinu (2001); Deb §2.4.
    """
    designs = grid_designs(base, parameters)
    return analyse(
        designs,
        list(parameters),
        evaluate(designs),
        evaluate,
        comfort,
        objective,
        limits,
        optimise,
        road_holding,
    )
