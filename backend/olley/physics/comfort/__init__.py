"""Human response to vibration: Janeway, ISO 2631 weightings and boundaries, absorbed power.

References
----------
- Lecture MECA0525, "Human response to vibrations": Janeway (SAE J6a) limits, the ISO 2631
  boundaries (fatigue-decreased proficiency, exposure limit ×2, reduced comfort ÷3.15), absorbed
  power and the 6 W tolerance (US Army AMM-75, NATO Reference Mobility Model).
- Wong, Theory of Ground Vehicles, §7.2, Figs 7.1 (Janeway) and 7.2 (ISO 2631).
- ISO 2631-1:1997, Annex A (weighting transfer functions), Table 3 (Wk, Wd values), 6.2.1 (crest
  factor), 6.3.2 (VDV), Annex C (comfort reactions).
- ISO 8041:2005, Table 3.1 as reproduced in the Larson Davis HVM200 Reference Manual
  (parameters f1…f6, Q1…Q6 of Wk and Wd).

Time histories are weighted in the frequency domain with the analog transfer functions (see
:func:`weight_time_history`), so the weighting is the standard's at every sample rate.

Modules
-------
weightings  ISO 2631-1 Wk and Wd, and the absorbed-power filter: zeros, poles, gains
records     weighted time histories, a_w, VDV, crest factor, absorbed power; one-call evaluation
bands       third-octave bands and their exact mean squares
limits      Janeway, ISO 2631 (1978) boundaries, the Annex C comfort scale, the 6 W tolerance
inputs      checks of the arrays, sample rates and PSDs given to the above
"""

from olley.physics.comfort.bands import (
    BAND_HALF_WIDTH,
    ThirdOctaveBands,
    band_integrals,
    covered_third_octaves,
    third_octave_bands,
    with_band_mean_squares,
)
from olley.physics.comfort.inputs import (
    MIN_SAMPLE_RATE_HZ,
)
from olley.physics.comfort.limits import (
    ABSORBED_POWER_TOLERANCE_W,
    COMFORT_SCALE,
    FDP_EXPOSURE_TIMES_H,
    FDP_LEVEL_4_TO_8_HZ_M_S2,
    JANEWAY_ACCELERATION_M_S2,
    JANEWAY_JERK_M_S3,
    JANEWAY_VELOCITY_M_S,
    Iso2631Boundaries,
    JanewayCheck,
    JanewayLimits,
    comfort_rating,
    iso2631_1978_boundaries,
    janeway_check,
    janeway_limits,
)
from olley.physics.comfort.records import (
    IMPULSE_RESPONSE_DECAY,
    MAX_SAMPLE_RATE_HZ,
    TimeHistoryEvaluation,
    absorbed_power_from_psd_w,
    absorbed_power_w,
    crest_factor,
    evaluate_time_history,
    rms,
    vibration_dose_value,
    weight_time_history,
    weighted_rms,
    weighted_rms_from_psd,
)
from olley.physics.comfort.weightings import (
    FEET_PER_METRE,
    Q_BAND_LIMIT,
    WEIGHTINGS,
    Weighting,
    WeightingParameters,
    ZeroPoleGain,
    absorbed_power_gain_w_per_m2_s4,
    absorbed_power_zpk,
    weighting_gain,
    weighting_zpk,
)

__all__ = [
    "ABSORBED_POWER_TOLERANCE_W",
    "BAND_HALF_WIDTH",
    "COMFORT_SCALE",
    "FDP_EXPOSURE_TIMES_H",
    "FDP_LEVEL_4_TO_8_HZ_M_S2",
    "FEET_PER_METRE",
    "IMPULSE_RESPONSE_DECAY",
    "JANEWAY_ACCELERATION_M_S2",
    "JANEWAY_JERK_M_S3",
    "JANEWAY_VELOCITY_M_S",
    "MAX_SAMPLE_RATE_HZ",
    "MIN_SAMPLE_RATE_HZ",
    "Q_BAND_LIMIT",
    "WEIGHTINGS",
    "Iso2631Boundaries",
    "JanewayCheck",
    "JanewayLimits",
    "ThirdOctaveBands",
    "TimeHistoryEvaluation",
    "Weighting",
    "WeightingParameters",
    "ZeroPoleGain",
    "absorbed_power_from_psd_w",
    "absorbed_power_gain_w_per_m2_s4",
    "absorbed_power_w",
    "absorbed_power_zpk",
    "band_integrals",
    "comfort_rating",
    "covered_third_octaves",
    "crest_factor",
    "evaluate_time_history",
    "iso2631_1978_boundaries",
    "janeway_check",
    "janeway_limits",
    "rms",
    "third_octave_bands",
    "vibration_dose_value",
    "weight_time_history",
    "weighted_rms",
    "weighted_rms_from_psd",
    "weighting_gain",
    "weighting_zpk",
    "with_band_mean_squares",
]
