"""What makes a damper table valid: one rule for the core and the API's schema (plain Python)."""

from __future__ import annotations

from collections.abc import Sequence

MIN_TABLE_POINTS, MAX_TABLE_POINTS = 2, 200
"""Fewest and most points of a damper table."""


def table_problem(velocity_m_s: Sequence[float], force_n: Sequence[float]) -> str | None:
    """What is wrong with a damper table (velocities and forces), or None if nothing is.

    A table has 2 to 200 points, one force per velocity, velocities strictly increasing, forces
    non-decreasing (a damper never pushes with the motion), and the point v = 0 with F = 0.
    """
    v, f = list(velocity_m_s), list(force_n)
    if len(v) != len(f):
        return f"velocity_m_s has {len(v)} points and force_n {len(f)}: give one force per velocity"
    if not MIN_TABLE_POINTS <= len(v) <= MAX_TABLE_POINTS:
        return f"a damper table has {MIN_TABLE_POINTS} to {MAX_TABLE_POINTS} points, got {len(v)}"
    for i in range(1, len(v)):
        if not v[i] > v[i - 1]:
            return (
                f"velocity_m_s must increase strictly: point {i} ({v[i]:g} m/s) is not above "
                f"point {i - 1} ({v[i - 1]:g} m/s)"
            )
        if f[i] < f[i - 1]:
            return (
                f"force_n must not decrease: point {i} ({f[i]:g} N) is below point {i - 1} "
                f"({f[i - 1]:g} N); a damper never pushes with the motion"
            )
    if 0.0 not in v or f[v.index(0.0)] != 0.0:
        return "a damper table needs the point velocity_m_s = 0 with force_n = 0"
    return None
