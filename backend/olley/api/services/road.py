"""Roads: ISO 8608 classes, ``/road/psd``, ``/road/profile`` and ``/road/classify``.

References: lecture "Road profile"; ISO 8608:1995 (see :mod:`olley.physics.road_psd`).
"""

from __future__ import annotations

import io
from typing import cast

import numpy as np
from olley_shared.schemas.road import (
    Iso8608ClassOut,
    RoadClassifyRequest,
    RoadClassifyResponse,
    RoadProfileRequest,
    RoadProfileResponse,
    RoadPsdRequest,
    RoadPsdResponse,
)
from olley_shared.vocabulary import MAX_PROFILE_SAMPLES, RoadClass

from olley.api.services import convert
from olley.api.services.convert import finite, finite_list
from olley.api.services.errors import InputError
from olley.physics import road_psd
from olley.physics.grid import frequency_grid


def iso8608_classes() -> list[Iso8608ClassOut]:
    """``GET /road/iso8608-classes``: Gd(n0 = 0.1 cycle/m) = 16·4^k × 10⁻⁶ m³ (k = 0..7),
    bounds half and twice."""
    return [
        Iso8608ClassOut(
            road_class=cast(RoadClass, c.road_class),
            gd_n0_m3=c.gd_n0_m3,
            lower_m3=c.lower_m3,
            upper_m3=c.upper_m3,
        )
        for c in road_psd.iso8608_classes()
    ]


def psd(body: RoadPsdRequest) -> RoadPsdResponse:
    """``POST /road/psd``: S(n) on a log grid; with ``speed_m_s``, also f = nV and S(f) = S(n)/V."""
    model = convert.psd_model(body.model)
    n = frequency_grid(body.n_min_cycles_per_m, body.n_max_cycles_per_m, body.points, "log")
    response = RoadPsdResponse.model_construct(
        spatial_frequency_cycles_per_m=finite_list(n, "spatial_frequency_cycles_per_m"),
        psd_m3=finite_list(road_psd.spatial_psd_m3(model, n), "psd_m3"),
        frequency_hz=None,
        psd_m2_s=None,
    )
    if body.speed_m_s is not None:
        temporal = road_psd.temporal_psd(model, body.speed_m_s, n * body.speed_m_s)
        response.frequency_hz = finite_list(temporal.frequency_hz, "frequency_hz")
        response.psd_m2_s = finite_list(temporal.psd_m2_s, "psd_m2_s")
    return response


def profile(body: RoadProfileRequest) -> RoadProfileResponse:
    """``POST /road/profile``: a seeded synthesis by inverse FFT or a sum of harmonics."""
    result = road_psd.synthesize_profile(
        convert.psd_model(body.model),
        body.length_m,
        body.step_m,
        seed=body.seed,
        method=body.method,
        n_min_cycles_per_m=body.n_min_cycles_per_m,
        n_max_cycles_per_m=body.n_max_cycles_per_m,
    )
    return RoadProfileResponse.model_construct(
        distance_m=finite_list(result.distance_m, "distance_m"),
        elevation_m=finite_list(result.elevation_m, "elevation_m"),
    )


CSV_FORMAT = (
    "two columns: distance_m, elevation_m (numbers in m, one sample per line, separated by a "
    "comma, a semicolon or spaces; an optional header line)"
)
"""The profile CSV format, as the 422 messages state it."""


def _csv_problem(numbered: list[tuple[int, str]]) -> str:
    """The first line that is not two numbers, in words (for a CSV numpy could not read)."""
    for number, line in numbered:
        cells = line.split()
        if len(cells) < 2:
            return f"line {number} has {len(cells)} column"
        for cell in cells[:2]:
            try:
                float(cell)
            except ValueError:
                shown = cell if len(cell) <= 20 else cell[:17] + "..."
                return f"line {number} holds {shown!r}, not a number"
    return "the lines do not all have the same number of columns"


def parse_profile_csv(text: str) -> tuple[np.ndarray, np.ndarray]:
    """Distance and elevation columns of a CSV text (comma, semicolon or whitespace separated;
    an optional non-numeric header line). ValueError (-> 422) naming the expected format and
    the first bad line if it cannot be read."""
    numbered = [
        (number, line.replace(";", " ").replace(",", " "))
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip()
    ]
    if numbered:
        try:
            float(numbered[0][1].split()[0])
        except (ValueError, IndexError):
            numbered = numbered[1:]  # a header line
    if not numbered:
        raise ValueError(f"csv: no data lines; expected {CSV_FORMAT}")
    try:
        data = np.loadtxt(
            io.StringIO("\n".join(line for _, line in numbered)), dtype=np.float64, ndmin=2
        )
    except ValueError:
        raise ValueError(
            f"csv: cannot read the profile ({_csv_problem(numbered)}); expected {CSV_FORMAT}"
        ) from None
    if data.shape[1] < 2:
        raise ValueError(f"csv: only one column; expected {CSV_FORMAT}")
    bad = np.flatnonzero(~np.isfinite(data[:, :2]).all(axis=1))
    if bad.size:
        number, line = numbered[int(bad[0])]
        raise ValueError(f"csv: line {number} is not finite ({line.strip()[:40]!r})")
    if data.shape[0] > MAX_PROFILE_SAMPLES:
        rows = data.shape[0]
        raise ValueError(f"csv: {rows} samples, more than the cap of {MAX_PROFILE_SAMPLES}")
    return data[:, 0], data[:, 1]


def classify(body: RoadClassifyRequest) -> RoadClassifyResponse:
    """``POST /road/classify``: Welch PSD of the profile, least-squares log-log fit of G (at
    n0 = 0.1 cycle/m) and p over the fit band, and the ISO 8608 class of G."""
    if body.csv is not None:
        try:
            distance, elevation = parse_profile_csv(body.csv)
        except ValueError as error:
            raise InputError(("body", "csv"), str(error).removeprefix("csv: ")) from None
    else:
        distance = np.asarray(body.distance_m, dtype=np.float64)
        elevation = np.asarray(body.elevation_m, dtype=np.float64)
    result = road_psd.estimate_profile_psd(
        distance, elevation, body.fit_min_cycles_per_m, body.fit_max_cycles_per_m
    )
    return RoadClassifyResponse.model_construct(
        g_m3=finite(result.g_m3, "g_m3"),
        exponent=finite(result.exponent, "exponent"),
        road_class=cast(RoadClass, result.road_class),
        fit_min_cycles_per_m=result.fit_min_cycles_per_m,
        fit_max_cycles_per_m=result.fit_max_cycles_per_m,
        spatial_frequency_cycles_per_m=finite_list(
            result.spatial_frequency_cycles_per_m, "spatial_frequency_cycles_per_m"
        ),
        psd_m3=finite_list(result.psd_m3, "psd_m3"),
    )


def example_profile() -> tuple[list[float], list[float]]:
    """The /docs example: 100 m of a synthesised ISO 8608 class B road, 0.25 m steps, seed 3,
    elevations rounded to 0.01 mm (as a profilometer would give them)."""
    result = road_psd.synthesize_profile(road_psd.iso8608_psd("B"), 100.0, 0.25, seed=3)
    return (
        [round(float(x), 2) for x in result.distance_m],
        [round(float(z), 5) for z in result.elevation_m],
    )
