"""Human response to vibration: Janeway, ISO 2631-1 weightings, ISO 2631:1978, absorbed power."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray
from olley.physics.comfort import (
    absorbed_power_from_psd_w,
    absorbed_power_gain_w_per_m2_s4,
    absorbed_power_w,
    band_integrals,
    comfort_rating,
    crest_factor,
    evaluate_time_history,
    iso2631_1978_boundaries,
    janeway_check,
    janeway_limits,
    third_octave_bands,
    vibration_dose_value,
    weight_time_history,
    weighted_rms,
    weighted_rms_from_psd,
    weighting_gain,
)

# ISO 2631-1:1997 Table 3 (weighting factors × 1000 at the one-third-octave centres), as
# transcribed in the public ISO2631Analyzer script (search corpus "code", "Exact frequency
# weightings from ISO 2631-1 Tables 3 and 4").
THIRD_OCTAVES_HZ = np.array(
    [0.5, 0.63, 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10, 12.5, 16, 20, 25, 31.5, 40,
     50, 63, 80]
)  # fmt: skip
TABLE3_WK = np.array(
    [418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054, 1036, 988, 902, 768, 636, 513,
     405, 314, 246, 186, 132]
) / 1000.0  # fmt: skip
TABLE3_WD = np.array(
    [853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323, 253, 212, 161, 125, 100, 80.0,
     63.2, 49.4, 38.8, 29.5, 21.1]
) / 1000.0  # fmt: skip
# ±0.5 dB ≈ 5.9 %: the standard's own tolerance could not be found with the search tool, so
# this is an assumed bound (instrument weighting tolerances are of that order); the stricter
# 0.4 % checks below (the table's rounding) are the real test.
HALF_DB = 10 ** (0.5 / 20) - 1
FloatArray = NDArray[np.float64]


def test_wk_against_table3() -> None:
    gain = weighting_gain("Wk", THIRD_OCTAVES_HZ)
    np.testing.assert_allclose(gain, TABLE3_WK, rtol=HALF_DB)
    # In fact every entry agrees to the table's rounding (≤ 0.3 %).
    np.testing.assert_allclose(gain, TABLE3_WK, rtol=4e-3)


def test_wd_against_table3() -> None:
    gain = weighting_gain("Wd", THIRD_OCTAVES_HZ)
    np.testing.assert_allclose(gain, TABLE3_WD, rtol=HALF_DB)
    # All but the 10 Hz entry agree to 0.3 %; the table's 0.212 at 10 Hz sits 5 % above the
    # filter (and above its neighbours' 1/f trend, 0.253 × 8/10 = 0.202): within tolerance.
    others = THIRD_OCTAVES_HZ != 10
    np.testing.assert_allclose(gain[others], TABLE3_WD[others], rtol=4e-3)


def test_janeway_lecture_example() -> None:
    # Lecture: 12.6 / (2π · 1 Hz)³ = 0.0508 m.
    limits = janeway_limits([1.0, 10.0, 40.0])
    np.testing.assert_allclose(limits.max_amplitude_m[0], 0.0508, rtol=1e-3)
    # 6–20 Hz: acceleration 0.33 m/s²; 20–60 Hz: velocity 2.7 mm/s → A = 2.7e-3/(2π·40).
    np.testing.assert_allclose(limits.max_acceleration_m_s2[1], 0.33, rtol=1e-12)
    np.testing.assert_allclose(limits.max_amplitude_m[2], 2.7e-3 / (2 * math.pi * 40.0))
    assert limits.criterion == ("jerk", "acceleration", "velocity")


def test_janeway_check() -> None:
    check = janeway_check([1.0, 10.0], [0.02, 2 * 0.33 / (2 * math.pi * 10.0) ** 2])
    np.testing.assert_allclose(check.ratio, [0.02 / 0.05079617, 2.0], rtol=1e-4)
    assert not check.passed
    assert check.worst_frequency_hz == 10.0


@settings(max_examples=80, deadline=None)
@given(f=st.floats(0.01, 1000.0), name=st.sampled_from(["Wk", "Wd"]))
def test_weighting_positive_finite(f: float, name: str) -> None:
    gain = weighting_gain(name, [f])
    assert np.all(np.isfinite(gain)) and np.all(gain > 0)
    assert gain[0] < 1.2  # no weighting exceeds +1.6 dB anywhere (Table 3 maximum 1.054)


@settings(max_examples=30, deadline=None)
@given(
    amplitude=st.floats(0.01, 10.0),
    frequency=st.floats(0.8, 50.0),
    name=st.sampled_from(["Wk", "Wd"]),
)
def test_aw_of_sine_is_amplitude_over_root_two_times_gain(
    amplitude: float, frequency: float, name: str
) -> None:
    # Steady state: a_w of A sin(2πft) is A/√2 · |W(f)|. fs = 1000 Hz, 20 s after 10 s of
    # settling; tolerance 1 %: the part-cycle at the end of the record (≤ 1/(2 f T) ≈ 0.3 % at
    # 0.8 Hz) and the ringing where the record stops.
    fs = 1000.0
    t = np.arange(0.0, 30.0, 1.0 / fs)
    a = amplitude * np.sin(2 * math.pi * frequency * t)
    expected = amplitude / math.sqrt(2) * weighting_gain(name, [frequency])[0]
    np.testing.assert_allclose(weighted_rms(a, fs, name, settling_time_s=10.0), expected, rtol=1e-2)


# ISO 2631-1:1997 Annex A, written out here apart from the module (ω_i = 2π f_i, s = j2πf):
#   band-limiting high-pass  H_h = 1 / (1 + √2 ω1/s + (ω1/s)²)
#   band-limiting low-pass   H_l = 1 / (1 + √2 s/ω2 + (s/ω2)²)
#   a–v transition           H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + (s/ω4)²)
#   upward step              H_s = (1 + s/(Q5 ω5) + (s/ω5)²) / (1 + s/(Q6 ω6) + (s/ω6)²) · (ω5/ω6)²
# with the parameters of Annex A (ISO 8041 Table 3.1): f1 = 0.4, f2 = 100 Hz for both;
# Wk: f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91;
# Wd: f3 = f4 = 2 Hz, Q4 = 0.63, no step (H_s = 1). The (ω5/ω6)² makes the step unity at high
# frequency; with it these reproduce Table 3 (checked below).
ANNEX_A_PARAMETERS: dict[str, dict[str, float]] = {
    "Wk": {"f3": 12.5, "f4": 12.5, "q4": 0.63, "f5": 2.37, "q5": 0.91, "f6": 3.35, "q6": 0.91},
    "Wd": {"f3": 2.0, "f4": 2.0, "q4": 0.63},
}


def annex_a_response(name: str, frequency_hz: float) -> complex:
    """H(j2πf) = H_h H_l H_t H_s of ISO 2631-1 Annex A (complex: gain and phase)."""
    par = ANNEX_A_PARAMETERS[name]
    s = 2j * math.pi * frequency_hz
    w1, w2 = 2 * math.pi * 0.4, 2 * math.pi * 100.0
    w3, w4 = 2 * math.pi * par["f3"], 2 * math.pi * par["f4"]
    h_h = 1 / (1 + math.sqrt(2) * w1 / s + (w1 / s) ** 2)
    h_l = 1 / (1 + math.sqrt(2) * s / w2 + (s / w2) ** 2)
    h_t = (1 + s / w3) / (1 + s / (par["q4"] * w4) + (s / w4) ** 2)
    h_s: complex = 1.0
    if "f5" in par:
        w5, w6 = 2 * math.pi * par["f5"], 2 * math.pi * par["f6"]
        h_s = (1 + s / (par["q5"] * w5) + (s / w5) ** 2) / (
            1 + s / (par["q6"] * w6) + (s / w6) ** 2
        )
        h_s *= (w5 / w6) ** 2
    return complex(h_h * h_l * h_t * h_s)


def absorbed_power_response(frequency_hz: float) -> complex:
    """H_ap(j2πf), H_ap(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750)), ft/s² in, √W out."""
    s = 2j * math.pi * frequency_hz
    return complex(14.5 * s * (s + 44) / ((s + 63) * (s**2 + 24 * s + 750)))


# Sample rates of the checks; the API accepts 50 Hz to 1e5 Hz. The weighting must hold up to
# ISO 2631-1's 80 Hz upper band edge or fs/2.5 (Nyquist/1.25), whichever is lower.
CHECK_RATES_HZ = (50.0, 100.0, 200.0, 1000.0)


def check_frequencies_hz(sample_rate_hz: float) -> FloatArray:
    """The Table 3 frequencies up to min(80 Hz, fs/2.5)."""
    f = THIRD_OCTAVES_HZ
    return f[f <= min(80.0, sample_rate_hz / 2 / 1.25)]


def sine_record(frequency_hz: float, sample_rate_hz: float, settling_s: float) -> FloatArray:
    """A unit sine: settling_s, then a whole number of cycles lasting at least 40 s."""
    cycles = math.ceil(40.0 * frequency_hz)
    t = np.arange(0.0, settling_s + cycles / frequency_hz, 1.0 / sample_rate_hz)
    return np.sin(2 * math.pi * frequency_hz * t)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_weighted_rms_of_sines_is_the_annex_a_gain_at_every_rate(name: str) -> None:
    # At 50 Hz a bilinear filter would be 16 % (Wk, 16 Hz), 48 % (Wk, 20 Hz)
    # and 13 % (Wd, 10 Hz) low. a_w of a unit sine after 10 s of settling (the 0.4 Hz high-pass
    # decays as e^(−1.78 t)) must be |H(j2πf)|/√2 within 2 % from 0.5 Hz to the band limit.
    # The reference first: it reproduces Table 3 to the table's rounding (Wd 10 Hz: see above).
    table = {"Wk": TABLE3_WK, "Wd": TABLE3_WD}[name]
    gain = np.array([abs(annex_a_response(name, f)) for f in THIRD_OCTAVES_HZ])
    keep = (THIRD_OCTAVES_HZ != 10) | (name == "Wk")
    np.testing.assert_allclose(gain[keep], table[keep], rtol=4e-3)
    errors = {}
    for fs in CHECK_RATES_HZ:
        for f in check_frequencies_hz(fs):
            a = sine_record(f, fs, settling_s=10.0)
            expected = abs(annex_a_response(name, f)) / math.sqrt(2)
            got = weighted_rms(a, fs, name, settling_time_s=10.0)
            errors[(fs, float(f))] = got / expected - 1
    worst = max(errors, key=lambda key: abs(errors[key]))
    assert abs(errors[worst]) < 0.02, f"{name} at (fs, f) = {worst}: {100 * errors[worst]:+.1f} %"
    assert len(errors) == 17 + 20 + 23 + 23  # every Table 3 frequency up to each band limit


def test_absorbed_power_of_sines_is_h_ap_squared_at_every_rate() -> None:
    # A sine of r.m.s. a [m/s²] absorbs |H_ap(j2πf)|² (a/0.3048)² watts; the bilinear filter was
    # 25–58 % low at 10–16 Hz at 50 Hz. Band limit: 80 Hz (ISO 2631-1's upper band edge, the
    # same seat vibration) or fs/2.5. H_ap's transient (slowest pole −12 s⁻¹) lasts well under
    # 1 s of the ≥ 40 s record, and the power is averaged over all of it.
    amplitude = 1.5
    errors = {}
    for fs in CHECK_RATES_HZ:
        for f in check_frequencies_hz(fs):
            a = amplitude * sine_record(f, fs, settling_s=0.0)
            a_rms_ft_s2 = amplitude / math.sqrt(2) / 0.3048
            expected = abs(absorbed_power_response(f)) ** 2 * a_rms_ft_s2**2
            errors[(fs, float(f))] = absorbed_power_w(a, fs) / expected - 1
    worst = max(errors, key=lambda key: abs(errors[key]))
    assert abs(errors[worst]) < 0.02, f"(fs, f) = {worst}: {100 * errors[worst]:+.1f} %"


@pytest.mark.parametrize(
    ("name", "fs", "f"),
    [("Wk", 50.0, 4.0), ("Wk", 50.0, 16.0), ("Wk", 50.0, 20.0), ("Wd", 50.0, 10.0),
     ("Wk", 100.0, 40.0), ("Wd", 200.0, 80.0)],
)  # fmt: skip
def test_weighted_time_history_of_a_sine_is_the_analog_steady_state(
    name: str, fs: float, f: float
) -> None:
    # Sample by sample, in gain and phase: a_w(t) = |H| sin(2πft + arg H) once the start
    # transient has gone (10 s) and before the last second (where the record stops and the
    # band-limited reading rings), within 2 % of the weighted amplitude |H|. This is what VDV
    # and crest factor are computed on.
    t = np.arange(0.0, 40.0, 1.0 / fs)
    h = annex_a_response(name, f)
    aw = weight_time_history(np.sin(2 * math.pi * f * t), fs, name)
    steady = (t >= 10.0) & (t <= t[-1] - 1.0)
    expected = abs(h) * np.sin(2 * math.pi * f * t[steady] + np.angle(h))
    np.testing.assert_allclose(aw[steady], expected, rtol=0, atol=0.02 * abs(h))


def test_time_history_rates_outside_50_hz_to_1e5_hz_are_refused() -> None:
    # the zero pad of the frequency-domain weighting is a fixed duration (7.8 s for Wk), so the
    # rate is capped as in the API to bound it
    a = np.ones(10)
    for call in (
        lambda fs: weight_time_history(a, fs, "Wk"),
        lambda fs: absorbed_power_w(a, fs),
        lambda fs: evaluate_time_history(a, fs),
    ):
        with pytest.raises(ValueError, match=r"≤ 100000 Hz"):
            call(2e5)
        with pytest.raises(ValueError, match=r"≥ 50\.0 Hz"):
            call(40.0)
        call(1e5)
        call(50.0)


def test_psd_and_time_history_agree_for_white_noise() -> None:
    # Band-limited white noise of PSD S0 [(m/s²)²/Hz] up to 100 Hz: a_w² = S0 ∫|W|² df, and the
    # time-domain a_w of a long record agrees (statistical scatter ≈ 1 % for 200 s).
    fs, s0 = 400.0, 0.02
    rng = np.random.default_rng(1)
    a = rng.normal(0.0, math.sqrt(s0 * fs / 2), int(200 * fs))  # variance S0 · fs/2
    f = np.linspace(0.01, fs / 2, 40001)
    expected = weighted_rms_from_psd(f, np.full_like(f, s0), "Wk")
    np.testing.assert_allclose(weighted_rms(a, fs, "Wk", settling_time_s=5.0), expected, rtol=0.03)


def test_vdv_and_crest_factor_of_a_sine() -> None:
    # Closed forms for a_w(t) = A sin ωt over T (integer cycles): VDV = A (3T/8)^¼,
    # crest factor = √2.
    fs, amplitude, duration = 1000.0, 2.0, 10.0
    t = np.arange(0.0, duration, 1.0 / fs)
    aw = amplitude * np.sin(2 * math.pi * 4.0 * t)
    np.testing.assert_allclose(
        vibration_dose_value(aw, fs), amplitude * (3 * duration / 8) ** 0.25, rtol=1e-6
    )
    # the sampled peak misses the true one by ≤ 1 − cos(π · 4/1000) ≈ 8e-5
    np.testing.assert_allclose(crest_factor(aw), math.sqrt(2), rtol=2e-4)
    assert crest_factor(np.zeros(10)) is None


# ISO 2631-1:1997 Annex C, C.2.3: the lower bound of each band, in m/s² (the bands overlap:
# 0.315–0.63, 0.5–1, 0.8–1.6, 1.25–2.5, > 2); a value takes the highest band it has reached.
ANNEX_C_LOWER_BOUNDS = [
    (0.315, "a little uncomfortable"),
    (0.5, "fairly uncomfortable"),
    (0.8, "uncomfortable"),
    (1.25, "very uncomfortable"),
    (2.0, "extremely uncomfortable"),
]
ANNEX_C_WORDS = ["not uncomfortable"] + [words for _, words in ANNEX_C_LOWER_BOUNDS]


@pytest.mark.parametrize(("bound", "words"), ANNEX_C_LOWER_BOUNDS)
def test_comfort_scale_switches_at_annex_c_lower_bounds(bound: float, words: str) -> None:
    below = ANNEX_C_WORDS[ANNEX_C_WORDS.index(words) - 1]
    assert comfort_rating(bound) == words  # lower bound inclusive
    assert comfort_rating(math.nextafter(bound, 0.0)) == below
    assert comfort_rating(bound * 1.01) == words


def test_comfort_scale_ends() -> None:
    # The scale: "from 'not uncomfortable' below 0.315 m/s² to 'extremely uncomfortable' above
    # 2 m/s²" — 2.1 m/s² lies in Annex C's 1.25–2.5 overlap, but above 2 it is extremely.
    assert comfort_rating(0.0) == "not uncomfortable"
    assert comfort_rating(0.3) == "not uncomfortable"
    assert comfort_rating(2.1) == "extremely uncomfortable"
    assert comfort_rating(50.0) == "extremely uncomfortable"
    # inside overlaps, the higher band: 0.55 (0.315–0.63 and 0.5–1) is fairly uncomfortable
    assert comfort_rating(0.55) == "fairly uncomfortable"
    assert comfort_rating(1.5) == "very uncomfortable"  # 0.8–1.6 and 1.25–2.5
    with pytest.raises(ValueError):
        comfort_rating(-0.1)


@settings(max_examples=60, deadline=None)
@given(st.floats(0.0, 10.0), st.floats(0.0, 10.0))
def test_comfort_scale_is_monotonic(a: float, b: float) -> None:
    low, high = sorted((a, b))
    assert ANNEX_C_WORDS.index(comfort_rating(low)) <= ANNEX_C_WORDS.index(comfort_rating(high))


def test_iso2631_1978_boundaries() -> None:
    # ISO 2631:1978 FDP table as reproduced in Wong Fig 7.2a: 8 h FDP is 0.315 m/s² at
    # 4–8 Hz, 0.63 at 1 Hz (∝ f^-½ below 4 Hz), 3.15 at 80 Hz (∝ f above 8 Hz); 1 min: 2.8 at
    # 4–8 Hz; 1 h: 1.18.
    b = iso2631_1978_boundaries([1.0, 4.0, 6.3, 8.0, 16.0, 80.0], 8.0)
    np.testing.assert_allclose(
        b.fatigue_decreased_proficiency_m_s2, [0.63, 0.315, 0.315, 0.315, 0.63, 3.15], rtol=1e-12
    )
    np.testing.assert_allclose(b.exposure_limit_m_s2, 2 * b.fatigue_decreased_proficiency_m_s2)
    np.testing.assert_allclose(b.reduced_comfort_m_s2, b.fatigue_decreased_proficiency_m_s2 / 3.15)
    np.testing.assert_allclose(
        iso2631_1978_boundaries([5.0], 1 / 60).fatigue_decreased_proficiency_m_s2, [2.8]
    )
    np.testing.assert_allclose(
        iso2631_1978_boundaries([5.0], 1.0).fatigue_decreased_proficiency_m_s2, [1.18]
    )
    # shorter exposures allow more
    levels = [
        iso2631_1978_boundaries([5.0], h).fatigue_decreased_proficiency_m_s2[0]
        for h in (0.1, 0.5, 2.0, 6.0, 20.0)
    ]
    assert levels == sorted(levels, reverse=True)
    with pytest.raises(ValueError):
        iso2631_1978_boundaries([0.5], 1.0)
    with pytest.raises(ValueError):
        iso2631_1978_boundaries([5.0], 30.0)


def test_absorbed_power_time_and_psd_agree() -> None:
    # A 5 Hz sine of r.m.s. a absorbs K(5 Hz) a² watts; the time-domain filter agrees within
    # 1 % at fs = 1000 Hz.
    fs, amplitude = 1000.0, 1.5
    t = np.arange(0.0, 40.0, 1.0 / fs)
    a = amplitude * np.sin(2 * math.pi * 5.0 * t)
    expected = absorbed_power_gain_w_per_m2_s4([5.0])[0] * amplitude**2 / 2
    np.testing.assert_allclose(absorbed_power_w(a, fs), expected, rtol=1e-2)
    # and the PSD form with a narrow band around 5 Hz of the same mean square
    f = np.linspace(4.99, 5.01, 201)
    psd = np.full_like(f, amplitude**2 / 2 / 0.02)
    np.testing.assert_allclose(absorbed_power_from_psd_w(f, psd), expected, rtol=1e-3)


def test_evaluate_time_history() -> None:
    fs = 200.0
    t = np.arange(0.0, 60.0, 1.0 / fs)
    a = 0.7 * np.sin(2 * math.pi * 5.0 * t)
    result = evaluate_time_history(a, fs)
    aw = weight_time_history(a, fs, "Wk")
    np.testing.assert_allclose(result.weighted_rms_m_s2, np.sqrt(np.mean(aw**2)))
    np.testing.assert_allclose(
        result.weighted_rms_m_s2, 0.7 / math.sqrt(2) * 1.039, rtol=0.02
    )  # Table 3: 1.039
    assert result.comfort == "fairly uncomfortable"  # 0.514 m/s², Annex C 0.5–1


@pytest.mark.parametrize(
    "signal_, fs",
    [([], 100.0), ([1.0, float("nan")], 100.0), ([1.0, 2.0], 0.0), ([1.0, 2.0], 10.0)],
)
def test_bad_time_history(signal_: list[float], fs: float) -> None:
    with pytest.raises(ValueError):
        evaluate_time_history(signal_, fs)


def test_unknown_weighting() -> None:
    with pytest.raises(ValueError):
        weighting_gain("Wz", [1.0])


def test_band_integrals_of_a_piecewise_linear_psd_are_exact() -> None:
    # On S(f) = 2 + 3 f (linear, so exactly its own interpolant) ∫ S df over [a, b] is
    # 2 (b − a) + 1.5 (b² − a²): the band edges between grid points are inserted exactly.
    f = np.array([1.0, 2.0, 4.0, 7.0])
    s = 2.0 + 3.0 * f
    lo, hi = np.array([1.3, 2.0, 1.0]), np.array([3.1, 6.5, 7.0])
    expected = 2.0 * (hi - lo) + 1.5 * (hi**2 - lo**2)
    np.testing.assert_allclose(band_integrals(f, s, lo, hi), expected, rtol=1e-14)
    with pytest.raises(ValueError, match="within the PSD"):
        band_integrals(f, s, [0.5], [2.0])


def test_third_octave_bands_cover_only_whole_bands() -> None:
    # IEC 61260: centres 10^(k/10), edges f_c 10^(∓1/20); a band not inside the PSD's range is
    # left out. A flat PSD of 1 (m/s²)²/Hz has the band r.m.s. √(f_c (10^(1/20) − 10^(−1/20))).
    f = np.geomspace(0.85, 30.0, 50)
    bands = third_octave_bands(f, np.ones_like(f))
    assert bands.nominal_centre_hz[0] == 1.0 and bands.nominal_centre_hz[-1] == 25.0
    c = bands.centre_hz
    np.testing.assert_allclose(c, 10.0 ** (np.arange(0, 15) / 10.0), rtol=1e-15)
    width = c * (10.0 ** (1 / 20) - 10.0 ** (-1 / 20))
    np.testing.assert_allclose(bands.rms, np.sqrt(width), rtol=1e-12)


def test_janeway_limit_as_an_rms_is_the_sinusoids() -> None:
    # A sinusoid of peak acceleration A ω² has the r.m.s. A ω²/√2 (closed form); at 10 Hz
    # Janeway allows 0.33 m/s² peak, so 0.233 m/s² r.m.s.
    limits = janeway_limits([2.0, 10.0, 30.0])
    np.testing.assert_allclose(
        limits.max_acceleration_rms_m_s2, limits.max_acceleration_m_s2 / math.sqrt(2.0)
    )
    np.testing.assert_allclose(limits.max_acceleration_rms_m_s2[1], 0.33 / math.sqrt(2.0))
