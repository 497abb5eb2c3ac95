"""``/pitch-bounce/modes`` (Olley's rules beside the modes) and ``/wheelbase-filter``."""

from __future__ import annotations

import numpy as np
from olley_shared.schemas.pitch_bounce import PitchBounceModesRequest, PitchBounceModesResponse
from olley_shared.schemas.wheelbase import WheelbaseFilterRequest, WheelbaseFilterResponse

from olley.api.services import convert
from olley.api.services.convert import FloatArray
from olley.physics.olley_rules import olley_rules, ride_frequency_balance
from olley.physics.pitch_bounce import PitchBounceVehicle
from olley.physics.pitch_bounce import pitch_bounce_modes as core_pitch_bounce_modes
from olley.physics.wheelbase import wheelbase_filter


def modes(body: PitchBounceModesRequest) -> PitchBounceModesResponse:
    """``POST /pitch-bounce/modes``: the modes, Olley's rules and the numbers of rule 1."""
    return modes_of(convert.pitch_bounce_vehicle(body.vehicle), body.roll_frequency_hz)


def modes_of(
    vehicle: PitchBounceVehicle, roll_frequency_hz: float | None
) -> PitchBounceModesResponse:
    return convert.pitch_bounce_modes(
        core_pitch_bounce_modes(vehicle),
        olley_rules(vehicle, roll_frequency_hz),
        ride_frequency_balance(vehicle),
    )


def wheelbase_filter_answer(body: WheelbaseFilterRequest) -> WheelbaseFilterResponse:
    """``POST /wheelbase-filter``."""
    grid = convert.grid(body)

    def gains(f: FloatArray) -> FloatArray:
        at = wheelbase_filter(body.wheelbase_m, body.speed_m_s, f)
        return np.stack([at.bounce_gain, at.pitch_gain])

    peaks = convert.peaks_out(["bounce_gain", "pitch_gain"], gains, grid)
    return convert.wheelbase(wheelbase_filter(body.wheelbase_m, body.speed_m_s, grid), peaks)
