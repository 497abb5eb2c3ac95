"""Monte Carlo: the quarter car, linear or nonlinear, over many road realisations synthesised
from a PSD, by the batched engine (lecture "Road profile": "for non linear models … recreate a
road profile on which one drives"; ISO 2631-1 for the weighted acceleration).

Each realisation is a road of ``length_m`` synthesised from the PSD in the band [n_min, n_max]
with its own seed (random phases, :func:`olley.physics.road_psd.synthesize_profile`), driven at
constant speed; its figures are time averages after a run-in (the first 2 s, or a tenth of the
run if shorter). The answer is their mean and its 95 % confidence interval, mean ± t₀.₉₇₅,ₙ₋₁
s/√n (Student's t). For a linear car the interval holds the closed-form random response.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from olley_shared.vocabulary import MAX_MONTE_CARLO_SAMPLES, MAX_PROFILE_SAMPLES
from scipy import stats
from scipy.interpolate import CubicSpline

from olley.physics._checks import positive
from olley.physics.comfort import weighted_rms
from olley.physics.nonlinear.elements import Nonlinear
from olley.physics.nonlinear.engine import run_batch, sub_steps
from olley.physics.nonlinear.quarter_car import batch_model
from olley.physics.quarter_car import QuarterCar
from olley.physics.road_psd import RoadPsd, synthesize_profile

FloatArray = NDArray[np.float64]

RUN_IN_S = 2.0
"""The run-in left out of every average [s] (at most a tenth of the run)."""
_CHUNK = 16  # realisations per engine call: the roads of a chunk in memory at once
_CHUNK_STEPS = 4_000_000  # and RK4 steps per call at most (its roads: 128 MB)
METRICS: tuple[str, ...] = (
    "body_acceleration_rms_m_s2",
    "weighted_body_acceleration_rms_m_s2",
    "suspension_travel_rms_m",
    "dynamic_tire_load_rms_n",
    "airborne_fraction",
    "bump_stop_fraction",
)
"""The figures of every realisation, in this order."""


@dataclass(frozen=True)
class Estimate:
    """A figure's mean over the realisations and its 95 % confidence interval."""

    mean: float
    ci95_low: float
    ci95_high: float


@dataclass(frozen=True)
class MonteCarlo:
    """The figures of every realisation and their estimates.

    Attributes
    ----------
    metrics : dict of str to Estimate
        Each of :data:`METRICS`.
    per_realization : dict of str to ndarray
        Each figure per realisation.
    seeds : tuple of int
        The realisations' road seeds.
    sub_steps : int
        RK4 steps per sample.
    """

    metrics: dict[str, Estimate]
    per_realization: dict[str, FloatArray]
    seeds: tuple[int, ...]
    sub_steps: int


def road_seeds(seed: int, realizations: int) -> tuple[int, ...]:
    """The realisations' seeds, drawn from one SeedSequence of ``seed``: the same seed, the same
    roads (and realisation k the same whatever their number)."""
    sequence = np.random.SeedSequence(seed)
    return tuple(int(child.generate_state(1)[0]) for child in sequence.spawn(realizations))


def _estimate(values: FloatArray) -> Estimate:
    mean = float(np.mean(values))
    if values.size < 2:
        return Estimate(mean, mean, mean)
    half = float(
        stats.t.ppf(0.975, values.size - 1) * np.std(values, ddof=1) / math.sqrt(values.size)
    )
    return Estimate(mean, mean - half, mean + half)


def quarter_car_monte_carlo(
    car: QuarterCar,
    road: RoadPsd,
    speed_m_s: float,
    band_cycles_per_m: tuple[float, float],
    realizations: int = 20,
    length_m: float = 1000.0,
    time_step_s: float = 0.001,
    seed: int = 0,
    nonlinear: Nonlinear | None = None,
) -> MonteCarlo:
    """The quarter car over ``realizations`` roads of a PSD: each one's figures and their mean.

    Parameters
    ----------
    car : QuarterCar
        The linear car.
    road : RoadPsd
        The road's PSD (ISO 8608 class or power law).
    speed_m_s : float
        V [m/s].
    band_cycles_per_m : (float, float)
        The synthesised band [n_min, n_max] [cycle/m].
    realizations, length_m, time_step_s, seed : int, float, float, int
        How many roads, each of length_m [m], the sample step [s] and the seed of the roads.
    nonlinear : Nonlinear, optional
        The corner; None: the linear car (a linear corner, the tire glued to the road).

    Returns
    -------
    MonteCarlo

    References
    ----------
    Lecture "Road profile" (random phases; a time simulation for nonlinear models); ISO 2631-1
    (Wk weighting); Shinozuka & Jan (1972).
    """
    positive("speed_m_s", speed_m_s)
    positive("length_m", length_m)
    positive("time_step_s", time_step_s)
    if not 1 <= realizations <= 1000:
        raise ValueError(f"realizations must be 1 to 1000, got {realizations}")
    steps = math.floor(length_m / speed_m_s / time_step_s + 1e-9)
    if steps < 10:
        raise ValueError("length_m / speed_m_s must hold at least 10 time steps")
    if realizations * (steps + 1) > MAX_MONTE_CARLO_SAMPLES:
        raise ValueError(
            f"realizations × samples = {realizations} × {steps + 1} exceeds the limit of "
            f"{MAX_MONTE_CARLO_SAMPLES}; use fewer realizations, a shorter road or a longer "
            "time step"
        )
    block = nonlinear if nonlinear is not None else Nonlinear(tire_lift_off=False)
    n_min, n_max = band_cycles_per_m
    # ten samples per shortest wavelength, within the synthesis's sample cap
    step_m = max(min(0.05, 0.1 / n_max), length_m / (MAX_PROFILE_SAMPLES - 1))
    skip = min(round(RUN_IN_S / time_step_s), steps // 10)
    seeds = road_seeds(seed, realizations)
    values: dict[str, list[float]] = {name: [] for name in METRICS}
    sub = sub_steps(batch_model([car] * realizations, [block] * realizations), time_step_s, steps)
    chunk_size = max(1, min(_CHUNK, _CHUNK_STEPS // (steps * sub)))
    for start in range(0, realizations, chunk_size):
        chunk = seeds[start : start + chunk_size]
        _drive(car, block, road, speed_m_s, (n_min, n_max), chunk, length_m, step_m,
               time_step_s, steps, sub, skip, values)  # fmt: skip
    per = {name: np.asarray(v, dtype=np.float64) for name, v in values.items()}
    for name, v in per.items():
        if not np.all(np.isfinite(v)):
            raise ValueError(f"{name}: the response overflows a float; use less extreme values")
    return MonteCarlo({name: _estimate(v) for name, v in per.items()}, per, seeds, sub)


def _drive(
    car: QuarterCar,
    block: Nonlinear,
    road: RoadPsd,
    speed_m_s: float,
    band: tuple[float, float],
    seeds: tuple[int, ...],
    length_m: float,
    step_m: float,
    time_step_s: float,
    steps: int,
    sub: int,
    skip: int,
    values: dict[str, list[float]],
) -> None:
    """One batch of realisations: synthesise their roads, drive them (``sub`` RK4 steps per
    sample), append their figures to ``values``."""
    model = batch_model([car] * len(seeds), [block] * len(seeds))
    fine = np.arange(2 * steps * sub + 1, dtype=np.float64) * (time_step_s / (2 * sub))
    x = speed_m_s * fine
    z = np.empty((len(seeds), fine.size, 1))
    zd = np.empty_like(z)
    for k, s in enumerate(seeds):
        profile = synthesize_profile(
            road, length_m, step_m, s, n_min_cycles_per_m=band[0], n_max_cycles_per_m=band[1]
        )
        # The synthesised road is band-limited: a cubic spline through its samples follows it
        # to ~1e-4 at the top of the band, where a polyline loses a few per cent.
        spline = CubicSpline(profile.distance_m, profile.elevation_m)
        z[k, :, 0] = spline(x)
        zd[k, :, 0] = speed_m_s * spline(x, 1)
    zd[:, 0] = 0.0  # at rest on the road at t = 0
    x0 = np.zeros((len(seeds), 4))
    x0[:, :2] = z[:, :1, 0]
    index = np.arange(len(seeds), dtype=np.int64)
    run = run_batch(model, x0, z, zd, index, time_step_s, steps, sub, full=False, skip=skip)
    counted = steps + 1 - skip
    body = run.body_acceleration_m_s2[:, skip:]
    for k in range(len(seeds)):
        summary = run.summary[k, 0]
        values["body_acceleration_rms_m_s2"].append(float(np.sqrt(np.mean(body[k] ** 2))))
        values["weighted_body_acceleration_rms_m_s2"].append(
            weighted_rms(body[k], 1.0 / time_step_s)
        )
        values["suspension_travel_rms_m"].append(math.sqrt(summary[0] / counted))
        values["dynamic_tire_load_rms_n"].append(math.sqrt(summary[1] / counted))
        values["airborne_fraction"].append(summary[2] / counted)
        values["bump_stop_fraction"].append(summary[3] / counted)
