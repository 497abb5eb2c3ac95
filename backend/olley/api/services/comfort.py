"""Comfort: ``/comfort/weighting``, ``/janeway``, ``/iso2631-boundaries`` and ``/evaluate``."""

from __future__ import annotations

from typing import cast

from olley_shared.schemas.comfort import (
    ComfortWords,
    Criterion,
    EvaluateRequest,
    EvaluateResponse,
    Iso2631BoundariesRequest,
    Iso2631BoundariesResponse,
    JanewayRequest,
    JanewayResponse,
    WeightingRequest,
    WeightingResponse,
)

from olley.api.services.convert import finite, finite_list, optional_finite
from olley.physics import comfort as core_comfort


def weighting(body: WeightingRequest) -> WeightingResponse:
    """``POST /comfort/weighting``: |W(j2πf)| of the ISO 2631-1 Annex A filter."""
    gain = core_comfort.weighting_gain(body.weighting, body.frequency_hz)
    return WeightingResponse.model_construct(
        frequency_hz=list(body.frequency_hz), gain=finite_list(gain, "gain")
    )


def janeway(body: JanewayRequest) -> JanewayResponse:
    """``POST /comfort/janeway``."""
    limits = core_comfort.janeway_limits(body.frequency_hz)
    return JanewayResponse.model_construct(
        frequency_hz=list(body.frequency_hz),
        max_amplitude_m=finite_list(limits.max_amplitude_m, "max_amplitude_m"),
        max_acceleration_m_s2=finite_list(limits.max_acceleration_m_s2, "max_acceleration_m_s2"),
        max_acceleration_rms_m_s2=finite_list(
            limits.max_acceleration_rms_m_s2, "max_acceleration_rms_m_s2"
        ),
        criterion=cast(list[Criterion], list(limits.criterion)),
        within_range=[bool(v) for v in limits.within_range],
    )


def iso2631_boundaries(body: Iso2631BoundariesRequest) -> Iso2631BoundariesResponse:
    """``POST /comfort/iso2631-boundaries``."""
    b = core_comfort.iso2631_1978_boundaries(body.frequency_hz, body.exposure_time_h)
    return Iso2631BoundariesResponse.model_construct(
        frequency_hz=list(body.frequency_hz),
        fatigue_decreased_proficiency_m_s2=finite_list(
            b.fatigue_decreased_proficiency_m_s2, "fatigue_decreased_proficiency_m_s2"
        ),
        exposure_limit_m_s2=finite_list(b.exposure_limit_m_s2, "exposure_limit_m_s2"),
        reduced_comfort_m_s2=finite_list(b.reduced_comfort_m_s2, "reduced_comfort_m_s2"),
    )


def evaluate(body: EvaluateRequest) -> EvaluateResponse:
    """``POST /comfort/evaluate``: a_w, the ISO 2631-1 words, VDV, crest factor and absorbed
    power of a record."""
    result = core_comfort.evaluate_time_history(
        body.acceleration_m_s2, body.sample_rate_hz, body.weighting
    )
    return EvaluateResponse.model_construct(
        weighted_rms_m_s2=finite(result.weighted_rms_m_s2, "weighted_rms_m_s2"),
        comfort=cast(ComfortWords, result.comfort),
        vdv_m_s1_75=finite(result.vdv_m_s1_75, "vdv_m_s1_75"),
        crest_factor=optional_finite(result.crest_factor),
        absorbed_power_w=finite(result.absorbed_power_w, "absorbed_power_w"),
    )
