"""``/tire/nonuniformity``: imbalance, radial force harmonics and critical speeds."""

from __future__ import annotations

from olley_shared.schemas.tire import (
    CriticalSpeedOut,
    ForceHarmonicOut,
    TireNonuniformityRequest,
    TireNonuniformityResponse,
)

from olley.api.services.convert import finite
from olley.physics import tire_nonuniformity as core_tire


def _first_harmonic_n(body: TireNonuniformityRequest) -> float:
    """F1 [N]: given, or from the runout by the rule of its kind (the request checks the fields)."""
    if body.first_harmonic_force_n is not None:
        return body.first_harmonic_force_n
    if body.radial_runout_m is None or body.tire_rate_n_per_m is None:
        raise ValueError("give first_harmonic_force_n, or radial_runout_m with tire_rate_n_per_m")
    if body.radial_runout_kind is None:
        raise ValueError("radial_runout_kind is required with radial_runout_m")
    return core_tire.first_harmonic_from_runout_n(
        body.radial_runout_m, body.tire_rate_n_per_m, body.radial_runout_kind
    )


def nonuniformity(body: TireNonuniformityRequest) -> TireNonuniformityResponse:
    """``POST /tire/nonuniformity``."""
    result = core_tire.tire_nonuniformity(
        body.speed_m_s,
        body.rolling_radius_m,
        body.imbalance_kg_m,
        _first_harmonic_n(body),
        harmonics=body.harmonics,
        given_forces_n=body.higher_harmonic_forces_n,
    )
    speeds = core_tire.critical_speeds(
        body.rolling_radius_m, body.body_frequency_hz, body.wheel_hop_frequency_hz, body.harmonics
    )
    return TireNonuniformityResponse(
        wheel_rotation_hz=finite(result.wheel_rotation_hz, "wheel_rotation_hz"),
        imbalance_force_n=finite(result.imbalance_force_n, "imbalance_force_n"),
        harmonics=[
            ForceHarmonicOut(order=h.order, frequency_hz=h.frequency_hz, force_n=h.force_n)
            for h in result.harmonics
        ],
        critical_speeds=[
            CriticalSpeedOut(
                order=s.order,
                mode=s.mode,
                mode_frequency_hz=s.mode_frequency_hz,
                speed_m_s=s.speed_m_s,
            )
            for s in speeds
        ],
    )
