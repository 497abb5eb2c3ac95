"""The nonlinear parts of one suspension corner: damper curves, bump and rebound stops, the
motion ratio and a tire that may leave the road (Gillespie ch. 5 "Suspension damping";
Dixon, *The Shock Absorber Handbook*, 2nd ed., 2007, ch. 4; Wong §7.2).

Conventions, as everywhere in Olley: positions from static equilibrium, up positive; the
suspension's extension x = z_s − z_u is positive in extension. A damper's velocity is positive in
extension (rebound) and its force positive when it resists extension. The motion ratio r is the
damper's (and the stops') travel per unit of wheel travel: the damper sees v_d = r ẋ and acts at
the wheel as r F(v_d); a stop's deflection is measured at the stop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from olley_shared.damper_rules import table_problem

from olley.physics._checks import finite, non_negative, positive

FloatArray = NDArray[np.float64]

MAX_MOTION_RATIO = 3.0
"""Largest motion ratio r (damper travel per wheel travel)."""


@dataclass(frozen=True)
class TableDamper:
    """A damper's force against its velocity, from a dyno table.

    Attributes
    ----------
    velocity_m_s : tuple of float
        Damper velocities [m/s], strictly increasing, extension positive; one of them 0.
    force_n : tuple of float
        The forces there [N], non-decreasing, positive resisting extension; 0 at v = 0.

    Notes
    -----
    Linear between the points; outside the table, extended along the end segments' slopes.
    Dixon ch. 4 (force–velocity characteristics); Chrono::Vehicle's map shock.
    """

    velocity_m_s: tuple[float, ...]
    force_n: tuple[float, ...]

    def __post_init__(self) -> None:
        v = [finite(f"velocity_m_s[{i}]", x) for i, x in enumerate(self.velocity_m_s)]
        f = [finite(f"force_n[{i}]", x) for i, x in enumerate(self.force_n)]
        problem = table_problem(v, f)
        if problem is not None:
            raise ValueError(problem)
        object.__setattr__(self, "velocity_m_s", tuple(v))
        object.__setattr__(self, "force_n", tuple(f))

    def force(self, velocity_m_s: FloatArray | float) -> FloatArray:
        """F(v) [N]: the table, linear between its points and beyond its ends."""
        return table_force(np.asarray(velocity_m_s, np.float64), self.velocity_m_s, self.force_n)

    def table(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The (velocity, force) points of the piecewise-linear curve."""
        return self.velocity_m_s, self.force_n


@dataclass(frozen=True)
class DigressiveDamper:
    """A damper of two slopes on each side, the low one up to a knee (a digressive valve).

    Attributes
    ----------
    compression_n_s_per_m, rebound_n_s_per_m : (float, float)
        (c_low, c_high) in compression and in rebound [N·s/m], ≥ 0.
    compression_knee_m_s, rebound_knee_m_s : float
        The knee velocities [m/s], > 0.

    Notes
    -----
    F = c_low |v| up to the knee, then c_low·knee + c_high (|v| − knee), with the sign of v
    (Dixon ch. 4: digressive and progressive valving; Chrono::Vehicle's degressive damper).
    """

    compression_n_s_per_m: tuple[float, float]
    rebound_n_s_per_m: tuple[float, float]
    compression_knee_m_s: float
    rebound_knee_m_s: float

    def __post_init__(self) -> None:
        for name in ("compression_n_s_per_m", "rebound_n_s_per_m"):
            low, high = getattr(self, name)
            object.__setattr__(
                self,
                name,
                (non_negative(f"{name}[0]", low), non_negative(f"{name}[1]", high)),
            )
        for name in ("compression_knee_m_s", "rebound_knee_m_s"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))

    def table(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The same curve as a table: the knees and one point beyond each (the high slope)."""
        (c_low, c_high), (r_low, r_high) = self.compression_n_s_per_m, self.rebound_n_s_per_m
        kc, kr = self.compression_knee_m_s, self.rebound_knee_m_s
        velocity = (-2.0 * kc, -kc, 0.0, kr, 2.0 * kr)
        force = (
            -(c_low * kc + c_high * kc),
            -c_low * kc,
            0.0,
            r_low * kr,
            r_low * kr + r_high * kr,
        )
        return velocity, force

    def force(self, velocity_m_s: FloatArray | float) -> FloatArray:
        """F(v) [N]."""
        velocity, force = self.table()
        return table_force(np.asarray(velocity_m_s, np.float64), velocity, force)


@dataclass(frozen=True)
class BumpStop:
    """A bump stop: with δ = r (z_u − z_s) − gap > 0 it pushes apart with k δ + k₃ δ³.

    Attributes
    ----------
    gap_m : float
        Free travel before contact, at the stop [m], ≥ 0.
    rate_n_per_m : float
        k [N/m], ≥ 0.
    cubic_rate_n_per_m3 : float
        k₃ [N/m³], ≥ 0 (default 0).

    Notes
    -----
    Gillespie ch. 5 (jounce bumpers); Chrono::Vehicle's bistop.
    """

    gap_m: float
    rate_n_per_m: float
    cubic_rate_n_per_m3: float = 0.0

    def __post_init__(self) -> None:
        non_negative("gap_m", self.gap_m)
        non_negative("rate_n_per_m", self.rate_n_per_m)
        non_negative("cubic_rate_n_per_m3", self.cubic_rate_n_per_m3)


@dataclass(frozen=True)
class ReboundStop:
    """A rebound stop: with δ = r (z_s − z_u) − gap > 0 it pulls together with k δ.

    Attributes
    ----------
    gap_m : float
        Free extension before contact, at the stop [m], ≥ 0.
    rate_n_per_m : float
        k [N/m], ≥ 0.
    """

    gap_m: float
    rate_n_per_m: float

    def __post_init__(self) -> None:
        non_negative("gap_m", self.gap_m)
        non_negative("rate_n_per_m", self.rate_n_per_m)


Damper = TableDamper | DigressiveDamper


@dataclass(frozen=True)
class Nonlinear:
    """The nonlinear parts of one corner.

    Attributes
    ----------
    motion_ratio : float
        r, damper and stop travel per unit of wheel travel, 0 < r ≤ 3 (default 1).
    damper : TableDamper or DigressiveDamper or None
        Replaces the corner's linear damping; None keeps it (c at the wheel, as before).
    bump_stop, rebound_stop : BumpStop or ReboundStop or None
        The stops, if any.
    tire_lift_off : bool
        The tire leaves the road instead of pulling it (default True): the total tire load is
        max(0, W + k_t (z_r − z_u) + c_t (ż_r − ż_u)).
    """

    motion_ratio: float = 1.0
    damper: Damper | None = None
    bump_stop: BumpStop | None = None
    rebound_stop: ReboundStop | None = None
    tire_lift_off: bool = field(default=True)

    def __post_init__(self) -> None:
        r = positive("motion_ratio", self.motion_ratio)
        if r > MAX_MOTION_RATIO:
            raise ValueError(f"motion_ratio must be ≤ {MAX_MOTION_RATIO:g}, got {r:g}")
        object.__setattr__(self, "motion_ratio", r)


def table_force(
    velocity_m_s: FloatArray, velocity: Sequence[float], force: Sequence[float]
) -> FloatArray:
    """A piecewise-linear damper curve at any velocities, extended along its end slopes."""
    v, f = np.asarray(velocity, np.float64), np.asarray(force, np.float64)
    inside = np.interp(velocity_m_s, v, f)
    low = f[0] + (f[1] - f[0]) / (v[1] - v[0]) * (velocity_m_s - v[0])
    high = f[-1] + (f[-1] - f[-2]) / (v[-1] - v[-2]) * (velocity_m_s - v[-1])
    return np.asarray(
        np.where(velocity_m_s < v[0], low, np.where(velocity_m_s > v[-1], high, inside)),
        dtype=np.float64,
    )


def stop_rate_bound_n_per_m(stop: BumpStop | ReboundStop | None, reach_m: float = 0.05) -> float:
    """A stop's largest rate over ``reach_m`` of deflection, k + 3 k₃ δ² [N/m] (0 without)."""
    if stop is None:
        return 0.0
    cubic = stop.cubic_rate_n_per_m3 if isinstance(stop, BumpStop) else 0.0
    return float(stop.rate_n_per_m + 3.0 * cubic * reach_m**2)
