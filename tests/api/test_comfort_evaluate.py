"""``POST /api/v1/comfort/evaluate`` at the lowest accepted rate, 50 Hz.

The references are independent of the core: the ISO 2631-1:1997 Table 3 weighting factors, the
closed form of a sine's VDV, and the absorbed-power transfer function written out here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.api.conftest import TestClient, post_ok

EVALUATE = "/api/v1/comfort/evaluate"
FS_HZ = 50.0
DURATION_S = 60.0


def _h_ap(frequency_hz: float) -> complex:
    """H_ap(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750)) at s = j2πf (ft/s² in)."""
    s = 2j * math.pi * frequency_hz
    return complex(14.5 * s * (s + 44) / ((s + 63) * (s**2 + 24 * s + 750)))


@pytest.mark.parametrize(
    ("weighting", "frequency_hz", "table3"),
    # ISO 2631-1 Table 3: Wk 0.768 at 16 Hz, Wd 0.253 at 8 Hz; the bilinear filter gave
    # a_w 16 % and 8 % low, and the absorbed power 58 % and 18 % low.
    [("Wk", 16.0, 0.768), ("Wd", 8.0, 0.253)],
)
def test_evaluate_at_50_hz_matches_table3_and_h_ap(
    client: TestClient, weighting: str, frequency_hz: float, table3: float
) -> None:
    amplitude = 1.0
    t = np.arange(0.0, DURATION_S, 1.0 / FS_HZ)
    a = amplitude * np.sin(2 * math.pi * frequency_hz * t)
    body = {"sample_rate_hz": FS_HZ, "acceleration_m_s2": a.tolist(), "weighting": weighting}
    data = post_ok(client, EVALUATE, body)
    # a_w = A/√2 · W(f): Table 3's three digits (±0.07 %) and the start transient (the 0.4 Hz
    # high-pass settles within the first seconds of 60 s) are well inside 1 %.
    aw = amplitude / math.sqrt(2) * table3
    np.testing.assert_allclose(data["weighted_rms_m_s2"], aw, rtol=0.01)
    # VDV of a_w(t) = A W sin(ωt) over T: A W (3T/8)^¼ (ISO 2631-1 6.3.2 for a sine)
    vdv = amplitude * table3 * (3 * DURATION_S / 8) ** 0.25
    np.testing.assert_allclose(data["vdv_m_s1_75"], vdv, rtol=0.02)
    # absorbed power: |H_ap(j2πf)|² times the mean square in ft/s²
    power = abs(_h_ap(frequency_hz)) ** 2 * (amplitude / math.sqrt(2) / 0.3048) ** 2
    np.testing.assert_allclose(data["absorbed_power_w"], power, rtol=0.02)
