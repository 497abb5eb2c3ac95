"""What a tuner reads from one corner's time history, and the drive of any car's
:class:`~olley.physics.nonlinear.model.CarSpec` over its roads (Gillespie ch. 5; Wong §7.2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from olley.physics.nonlinear.engine import BatchRun, run_batch, sub_steps
from olley.physics.nonlinear.model import CarSpec, stack
from olley.physics.roads import Road, road_elevation_m, road_slope
from olley.physics.simulation.extremes import SignalExtremes

FloatArray = NDArray[np.float64]

HISTOGRAM_BINS = 20
"""Bins of the damper-velocity histogram, symmetric about 0 (10 in compression, 10 in rebound)."""


@dataclass(frozen=True)
class CornerReadouts:
    """A corner's contact, stop and damper figures over the samples t_k = k h.

    Attributes
    ----------
    in_contact : ndarray of bool
        The total tire load W + F is positive.
    airborne_time_s, bump_stop_contact_time_s, rebound_stop_contact_time_s : float
        Samples airborne (on the stop) times h [s].
    first_lift_off_time_s : float or None
        The first sample airborne [s].
    damper_energy_j : float
        ∫ F v_d dt at the damper [J].
    histogram_edges_m_s, histogram_time_fraction : ndarray
        The damper velocity's histogram (:data:`HISTOGRAM_BINS` bins, the fractions sum to 1).
    """

    in_contact: NDArray[np.bool_]
    airborne_time_s: float
    first_lift_off_time_s: float | None
    bump_stop_contact_time_s: float
    rebound_stop_contact_time_s: float
    damper_energy_j: float
    histogram_edges_m_s: FloatArray
    histogram_time_fraction: FloatArray


def corner_readouts(
    time_s: FloatArray,
    damper_velocity_m_s: FloatArray,
    bump_stop_force_n: FloatArray,
    rebound_stop_force_n: FloatArray,
    tire_force_n: FloatArray,
    static_load_n: float,
    damper_energy_j: float,
) -> CornerReadouts:
    """The readouts of one corner's samples (the histogram's bins 1 cm/s wide or wider, to
    the largest |v_d| rounded up)."""
    h = float(time_s[1] - time_s[0])
    in_contact = static_load_n + tire_force_n > 0.0
    airborne = ~in_contact
    reach = max(0.01, math.ceil(float(np.max(np.abs(damper_velocity_m_s))) / 0.01) * 0.01)
    edges = np.linspace(-reach, reach, HISTOGRAM_BINS + 1)
    counts, _ = np.histogram(damper_velocity_m_s, bins=edges)
    return CornerReadouts(
        in_contact=in_contact,
        airborne_time_s=float(np.count_nonzero(airborne) * h),
        first_lift_off_time_s=float(time_s[np.argmax(airborne)]) if airborne.any() else None,
        bump_stop_contact_time_s=float(np.count_nonzero(bump_stop_force_n > 0.0) * h),
        rebound_stop_contact_time_s=float(np.count_nonzero(rebound_stop_force_n > 0.0) * h),
        damper_energy_j=damper_energy_j,
        histogram_edges_m_s=edges,
        histogram_time_fraction=counts / time_s.size,
    )


def drive(
    spec: CarSpec,
    roads: Sequence[Road | None],
    offsets_m: Sequence[float],
    speed_m_s: float,
    samples: int,
    time_step_s: float,
    start_m: float,
    initial_q: FloatArray,
) -> BatchRun:
    """One car over its roads: tire t on ``roads[t]`` at x_0 + V t + ``offsets_m[t]`` (None: a
    flat road), from rest at ``initial_q`` (the static state on the road at t = 0), every signal
    recorded."""
    model = stack([spec])
    steps = samples - 1
    sub = sub_steps(model, time_step_s, steps)
    fine = np.arange(2 * steps * sub + 1, dtype=np.float64) * (time_step_s / (2 * sub))
    z = np.empty((1, fine.size, len(roads)))
    zd = np.empty_like(z)
    for t, (road, offset) in enumerate(zip(roads, offsets_m, strict=True)):
        x = start_m + offset + speed_m_s * fine
        z[0, :, t] = 0.0 if road is None else road_elevation_m(road, x)
        zd[0, :, t] = 0.0 if road is None else speed_m_s * road_slope(road, x)
    zd[0, 0] = 0.0  # at rest on the road, held at its height before the start
    n = spec.mass.size
    x0 = np.zeros((1, 2 * n))
    x0[0, :n] = initial_q
    return run_batch(model, x0, z, zd, np.zeros(1, np.int64), time_step_s, steps, sub)


def sampled_extremes(time_s: FloatArray, values: FloatArray) -> SignalExtremes:
    """A signal's smallest and largest sample, and when (the first time, for a tie)."""
    low, high = int(np.argmin(values)), int(np.argmax(values))
    return SignalExtremes(
        float(values[low]), float(values[high]), float(time_s[low]), float(time_s[high])
    )
