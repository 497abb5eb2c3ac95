"""Road roughness (lecture "Road profile"): PSD models, ISO 8608 classes, profiles, classification.

A PSD model is a discriminated union on ``kind``:

- ``{"kind": "iso8608", "road_class": "C"}``: Gd(n) = Gd(n0)(n/n0)^-2, n0 = 0.1 cycle/m;
- ``{"kind": "power_law", "g_m3", "n0_cycles_per_m", "p1", "p2", "cutoff_cycles_per_m"}``:
  S(n) = G (n/n0)^-p1 for n ≤ n0, G (n/n0)^-p2 above, constant below the optional cut-off.
"""

from __future__ import annotations

from typing import Annotated, Literal, Self

from pydantic import ConfigDict, Field, model_validator

from olley_shared.schemas.common import (
    ApiModel,
    check_profile_samples,
    curve,
    quantity,
)
from olley_shared.vocabulary import MAX_PROFILE_SAMPLES, RoadClass

MAX_PSD_POINTS = 10_000
"""Largest number of points of a PSD curve."""


class Iso8608Model(ApiModel):
    """An ISO 8608 class: Gd(n0 = 0.1 cycle/m) = 16·4^k × 10⁻⁶ m³ (k = 0..7 for A..H), w = 2."""

    kind: Literal["iso8608"] = Field(description='"iso8608".')
    road_class: RoadClass = Field(description='ISO 8608 class, "A" (smoothest) to "H".')


class PowerLawModel(ApiModel):
    """S(n) = G (n/n0)^-p1 (n ≤ n0), G (n/n0)^-p2 (n > n0); S(n) = S(n_co) below the cut-off.

    The plain law S = G n^-p is n0 = 1, p1 = p2 = p (lecture, "Road profile").
    """

    kind: Literal["power_law"] = Field(description='"power_law".')
    g_m3: float = quantity("G, the PSD at n0", "m³", gt=0.0, le=1.0, examples=[256e-6])
    n0_cycles_per_m: float = quantity(
        "Break spatial frequency n0", "cycle/m", default=0.1, gt=0.0, le=100.0
    )
    p1: float = quantity("Slope below n0", "-", default=2.0, ge=0.0, le=10.0)
    p2: float | None = quantity("Slope above n0; null means p1", "-", default=None, ge=0.0, le=10.0)
    cutoff_cycles_per_m: float | None = quantity(
        "Cut-off n_co below which S is constant; null for none",
        "cycle/m",
        default=None,
        gt=0.0,
        le=100.0,
    )


PsdModel = Annotated[Iso8608Model | PowerLawModel, Field(discriminator="kind")]
"""A road PSD model, chosen by ``kind``."""


class Iso8608ClassOut(ApiModel):
    """One ISO 8608 class (ISO 8608:1995 Table 1)."""

    road_class: RoadClass = Field(description="The class.")
    gd_n0_m3: float = Field(description="Gd(n0 = 0.1 cycle/m), geometric mean of the bounds [m³].")
    lower_m3: float = Field(description="Lower bound, half of gd_n0_m3 [m³].")
    upper_m3: float = Field(description="Upper bound, twice gd_n0_m3 [m³].")


class RoadPsdRequest(ApiModel):
    """Body of ``POST /api/v1/road/psd``."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "model": {"kind": "iso8608", "road_class": "C"},
                    "n_min_cycles_per_m": 0.01,
                    "n_max_cycles_per_m": 10.0,
                    "points": 200,
                    "speed_m_s": 20.0,
                }
            ]
        }
    )

    model: PsdModel = Field(description='The PSD model, chosen by "kind".')
    n_min_cycles_per_m: float = quantity(
        "Lowest spatial frequency", "cycle/m", default=0.01, gt=0.0, le=100.0
    )
    n_max_cycles_per_m: float = quantity(
        "Highest spatial frequency, > n_min_cycles_per_m", "cycle/m", default=10.0, gt=0.0, le=100.0
    )
    points: int = Field(
        default=200,
        ge=2,
        le=MAX_PSD_POINTS,
        strict=True,
        description=f"Number of log-spaced points [-]; ≥ 2 and ≤ {MAX_PSD_POINTS}. Default 200.",
        json_schema_extra={"unit": "-"},
    )
    speed_m_s: float | None = quantity(
        "Speed V for the temporal form f = nV, S(f) = S(n)/V; null for the spatial PSD only",
        "m/s",
        default=None,
        gt=0.0,
        le=200.0,
    )

    @model_validator(mode="after")
    def _band(self) -> Self:
        if self.n_max_cycles_per_m <= self.n_min_cycles_per_m:
            raise ValueError(
                f"n_max_cycles_per_m must be > n_min_cycles_per_m = {self.n_min_cycles_per_m:g} "
                f"cycle/m (got {self.n_max_cycles_per_m:g} cycle/m)"
            )
        return self


class RoadPsdResponse(ApiModel):
    """Answer of ``POST /api/v1/road/psd``."""

    spatial_frequency_cycles_per_m: list[float] = Field(
        description="Spatial frequencies n [cycle/m], log-spaced, ends exact."
    )
    psd_m3: list[float] = curve("Displacement PSD S(n)", "m³")
    frequency_hz: list[float] | None = Field(
        default=None, description="f = nV [Hz] when speed_m_s was given, else null."
    )
    psd_m2_s: list[float] | None = Field(
        default=None, description="S(f) = S(n)/V [m²/Hz] when speed_m_s was given, else null."
    )


class RoadProfileRequest(ApiModel):
    """Body of ``POST /api/v1/road/profile``: a seeded random profile with the model's PSD."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "model": {"kind": "iso8608", "road_class": "C"},
                    "length_m": 200.0,
                    "step_m": 0.1,
                    "seed": 1,
                    "method": "ifft",
                }
            ]
        }
    )

    model: PsdModel = Field(description='The PSD model, chosen by "kind".')
    length_m: float = quantity("Profile length", "m", gt=0.0, le=1e6)
    step_m: float = quantity(
        f"Sample spacing; length_m / step_m + 1 ≤ {MAX_PROFILE_SAMPLES} samples",
        "m",
        gt=0.0,
        le=100.0,
    )
    seed: int = Field(
        default=0,
        ge=0,
        le=2**63 - 1,
        strict=True,
        description="Seed of the random phases [-]: the same seed gives the same profile.",
    )
    method: Literal["ifft", "harmonics"] = Field(
        default="ifft",
        description='"ifft" (inverse FFT of a random-phase spectrum) or "harmonics" (a sum of '
        "harmonics with random phases). Default ifft.",
    )
    n_min_cycles_per_m: float = quantity(
        "Lowest spatial frequency synthesised", "cycle/m", default=0.01, gt=0.0, le=100.0
    )
    n_max_cycles_per_m: float | None = quantity(
        "Highest spatial frequency; null: min(10 cycle/m, 1/(2 step_m))",
        "cycle/m",
        default=None,
        gt=0.0,
        le=1000.0,
    )

    @model_validator(mode="after")
    def _under_cap(self) -> Self:
        check_profile_samples(self.length_m, self.step_m)
        return self


class RoadProfileResponse(ApiModel):
    """Answer of ``POST /api/v1/road/profile``."""

    distance_m: list[float] = Field(description="Distance x = k·step_m [m].")
    elevation_m: list[float] = curve("Elevation z(x), zero mean", "m")


ProfileDistance = Annotated[float, Field(strict=True, ge=-1e7, le=1e7)]
ProfileElevation = Annotated[float, Field(strict=True, ge=-100.0, le=100.0)]


class RoadClassifyRequest(ApiModel):
    """Body of ``POST /api/v1/road/classify``: a measured profile, as two lists or as CSV text.

    Give either ``distance_m`` and ``elevation_m``, or ``csv`` (two columns distance [m],
    elevation [m], comma- or whitespace-separated, an optional header line).
    """

    distance_m: list[ProfileDistance] | None = Field(
        default=None,
        min_length=16,
        max_length=MAX_PROFILE_SAMPLES,
        description=f"Distances [m], strictly increasing, 16 to {MAX_PROFILE_SAMPLES} samples.",
    )
    elevation_m: list[ProfileElevation] | None = Field(
        default=None,
        min_length=16,
        max_length=MAX_PROFILE_SAMPLES,
        description="Elevation at each distance [m], same length.",
    )
    csv: str | None = Field(
        default=None,
        max_length=4_000_000,
        description="The profile as CSV text: distance [m], elevation [m] per line.",
    )
    fit_min_cycles_per_m: float = quantity(
        "Lowest spatial frequency of the fit", "cycle/m", default=0.02, gt=0.0, le=100.0
    )
    fit_max_cycles_per_m: float = quantity(
        "Highest spatial frequency of the fit", "cycle/m", default=2.0, gt=0.0, le=100.0
    )

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        lists = self.distance_m is not None or self.elevation_m is not None
        if lists == (self.csv is not None):
            raise ValueError("give either distance_m and elevation_m, or csv (exactly one)")
        if lists:
            if self.distance_m is None or self.elevation_m is None:
                raise ValueError("distance_m and elevation_m go together")
            if len(self.distance_m) != len(self.elevation_m):
                raise ValueError(
                    f"distance_m ({len(self.distance_m)} samples) and elevation_m "
                    f"({len(self.elevation_m)} samples) must have the same length"
                )
        if self.fit_max_cycles_per_m <= self.fit_min_cycles_per_m:
            raise ValueError(
                f"fit_max_cycles_per_m must be > fit_min_cycles_per_m = "
                f"{self.fit_min_cycles_per_m:g} cycle/m (got {self.fit_max_cycles_per_m:g} cycle/m)"
            )
        return self


class RoadClassifyResponse(ApiModel):
    """Answer of ``POST /api/v1/road/classify``."""

    g_m3: float = Field(description="Fitted G = S(n0 = 0.1 cycle/m) [m³].")
    exponent: float = Field(description="Fitted slope p, S ∝ n^-p [-].")
    road_class: RoadClass = Field(description="ISO 8608 class of g_m3.")
    fit_min_cycles_per_m: float = Field(description="Lowest frequency used by the fit [cycle/m].")
    fit_max_cycles_per_m: float = Field(description="Highest frequency used by the fit [cycle/m].")
    spatial_frequency_cycles_per_m: list[float] = Field(
        description="Welch frequencies n [cycle/m]."
    )
    psd_m3: list[float] = curve("Welch PSD S(n) of the profile", "m³")
