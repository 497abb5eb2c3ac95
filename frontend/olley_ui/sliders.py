"""The setup's sliders: which field of the setup each one drives (by its path) and how it is
shown (label, unit, range, step, hint), in the order of the panels.

Pure Python (no viser). The slider shows a value in its display unit; the setup and the API hold
SI (:meth:`SliderSpec.to_display`, :meth:`SliderSpec.to_si`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final, Literal

from olley_shared.vocabulary import RoadKind


@dataclass(frozen=True)
class SliderSpec:
    """One slider: the setup field it drives (by path), and how it is shown.

    The slider shows ``value_si / display_factor`` in ``display_unit``; the API always receives
    SI (e.g. a spring shown in kN/m is sent in N/m).
    """

    path: str
    label: str
    display_unit: str
    display_factor: float
    minimum: float
    maximum: float
    step: float
    hint: str

    @property
    def gui_label(self) -> str:
        """The slider's label with its unit, e.g. ``"Spring k_s [kN/m]"``."""
        return f"{self.label} [{self.display_unit}]"

    def to_display(self, value_si: float) -> float:
        """SI value → slider value, rounded to the slider's step and clamped to its range."""
        shown = value_si / self.display_factor
        shown = round(shown / self.step) * self.step
        shown = min(max(shown, self.minimum), self.maximum)
        return float(f"{shown:.10g}")

    def to_si(self, shown: float) -> float:
        """Slider value → SI value."""
        return float(shown) * self.display_factor

    @property
    def range_si(self) -> tuple[float, float]:
        """The slider's range in SI units."""
        return self.to_si(self.minimum), self.to_si(self.maximum)


def _axle_sliders(axle: Literal["front", "rear"]) -> tuple[SliderSpec, ...]:
    p = f"vehicle.{axle}"
    name = axle.capitalize()
    return (
        SliderSpec(
            f"{p}.spring_rate_n_per_m",
            "Spring k_s",
            "kN/m",
            1000.0,
            5.0,
            300.0,
            0.5,
            f"{name} suspension springs, both wheels.",
        ),
        SliderSpec(
            f"{p}.damping_n_s_per_m",
            "Damper c_sh",
            "N·s/m",
            1.0,
            0.0,
            20_000.0,
            50.0,
            f"{name} dampers, both wheels.",
        ),
        SliderSpec(
            f"{p}.unsprung_mass_kg",
            "Unsprung m_us",
            "kg",
            1.0,
            10.0,
            400.0,
            1.0,
            f"{name} wheels, hubs, brakes and part of the links.",
        ),
        SliderSpec(
            f"{p}.tire_rate_n_per_m",
            "Tire k_tr",
            "kN/m",
            1000.0,
            50.0,
            2000.0,
            5.0,
            f"{name} tires, both wheels.",
        ),
    )


def _height(path: str, label: str, hint: str) -> SliderSpec:
    return SliderSpec(path, label, "cm", 0.01, 0.5, 20.0, 0.5, hint)


SLIDERS: Final[tuple[SliderSpec, ...]] = (
    SliderSpec(
        "vehicle.sprung_mass_kg",
        "Sprung mass",
        "kg",
        1.0,
        300.0,
        4000.0,
        10.0,
        "The body: everything the springs carry.",
    ),
    SliderSpec(
        "vehicle.pitch_radius_of_gyration_m",
        "Pitch gyration r_y",
        "m",
        1.0,
        0.5,
        2.5,
        0.01,
        "I_y = m_s r_y²; Olley's r_y² ≈ l_f l_r makes the axles independent.",
    ),
    SliderSpec(
        "vehicle.front_axle_to_cg_m",
        "CG→front axle l_f",
        "m",
        1.0,
        0.5,
        3.0,
        0.01,
        "Distance from the centre of gravity to the front axle.",
    ),
    SliderSpec(
        "vehicle.rear_axle_to_cg_m",
        "CG→rear axle l_r",
        "m",
        1.0,
        0.5,
        3.0,
        0.01,
        "Distance from the centre of gravity to the rear axle.",
    ),
    SliderSpec(
        "roll_frequency_hz",
        "Roll freq.",
        "Hz",
        1.0,
        0.0,
        3.0,
        0.05,
        "Roll natural frequency, only for Olley's rule 4; 0 = unknown (rule 4 not assessed).",
    ),
    SliderSpec(
        "full.roll_radius_of_gyration_m",
        "Roll gyration r_x",
        "m",
        1.0,
        0.2,
        1.5,
        0.01,
        "I_x = m_s r_x² (full car).",
    ),
    SliderSpec(
        "full.front_track_m",
        "Front track t_f",
        "m",
        1.0,
        0.8,
        2.2,
        0.01,
        "Between the front wheel centres (full car).",
    ),
    SliderSpec(
        "full.rear_track_m",
        "Rear track t_r",
        "m",
        1.0,
        0.8,
        2.2,
        0.01,
        "Between the rear wheel centres (full car).",
    ),
    SliderSpec(
        "full.front_anti_roll_bar_n_m_per_rad",
        "Front anti-roll bar",
        "kN·m/rad",
        1000.0,
        0.0,
        100.0,
        0.5,
        "Moment per radian of body roll relative to the front axle (full car).",
    ),
    SliderSpec(
        "full.rear_anti_roll_bar_n_m_per_rad",
        "Rear anti-roll bar",
        "kN·m/rad",
        1000.0,
        0.0,
        100.0,
        0.5,
        "Moment per radian of body roll relative to the rear axle (full car).",
    ),
    *_axle_sliders("front"),
    *_axle_sliders("rear"),
    SliderSpec(
        "speed_m_s",
        "Speed V",
        "km/h",
        1.0 / 3.6,
        5.0,
        180.0,
        1.0,
        "Forward speed; the m/s value is shown below.",
    ),
    _height("bump.height_m", "Bump height", "Height of the bump (a cosine hump)."),
    SliderSpec("bump.length_m", "Bump length", "m", 1.0, 0.1, 5.0, 0.05, "Length of the bump."),
    _height("pothole.depth_m", "Pothole depth", "Depth of the pothole (a cosine dip)."),
    SliderSpec(
        "pothole.length_m",
        "Pothole length",
        "m",
        1.0,
        0.1,
        5.0,
        0.05,
        "Length of the pothole along the road.",
    ),
    _height("step.height_m", "Step height", "Height of the step up."),
    SliderSpec(
        "step.rise_length_m",
        "Rise length",
        "cm",
        0.01,
        0.0,
        50.0,
        1.0,
        "Length over which the step rises. A tire envelops a step over its contact length, "
        "about 10 cm on a car. 0 is an exact jump, which a tire with damping cannot take (an "
        "impulse: the API refuses it).",
    ),
    _height("sine.amplitude_m", "Amplitude", "Amplitude of the sine road (half its peak-to-peak)."),
    SliderSpec(
        "sine.wavelength_m",
        "Wavelength λ",
        "m",
        1.0,
        0.5,
        40.0,
        0.1,
        "Wavelength of the sine road; it excites f = V/λ.",
    ),
    SliderSpec(
        "power_law.g_m3",
        "G = S(n0 = 0.1)",
        "10⁻⁶ m³",
        1e-6,
        1.0,
        4000.0,
        1.0,
        "Power-law road PSD S(n) = G (n/n0)^-w at n0 = 0.1 cycle/m; ISO 8608 class C is 256.",
    ),
    SliderSpec(
        "power_law.p1",
        "Waviness w",
        "-",
        1.0,
        1.0,
        4.0,
        0.05,
        "Slope of the power law; ISO 8608 uses w = 2.",
    ),
    SliderSpec(
        "tire.rolling_radius_m",
        "Rolling radius R",
        "m",
        1.0,
        0.15,
        0.6,
        0.005,
        "The wheel turns at V/(2πR).",
    ),
    SliderSpec(
        "tire.imbalance_kg_m",
        "Imbalance m·r",
        "g·m",
        1e-3,
        0.0,
        40.0,
        0.5,
        "Static imbalance of one wheel: mass times radius (20 g at 0.2 m = 4 g·m).",
    ),
    SliderSpec(
        "tire.radial_runout_m",
        "Radial runout",
        "mm",
        1e-3,
        0.0,
        3.0,
        0.05,
        "Radial runout of one tire. Free runout: F1 ≈ 0.7 × runout × tire rate; loaded runout:"
        " F1 = runout × tire rate (lecture, Gillespie Fig 5.6).",
    ),
    SliderSpec(
        "tire.tire_rate_n_per_m",
        "Tire radial rate",
        "kN/m",
        1000.0,
        50.0,
        1000.0,
        5.0,
        "Radial rate of one tire, for the runout.",
    ),
    SliderSpec(
        "tire_first_harmonic_force_n",
        "First harmonic F1",
        "N",
        1.0,
        0.0,
        1000.0,
        5.0,
        "First-harmonic radial force variation of one tire; further orders fall 30 % each.",
    ),
)
SLIDER_BY_PATH: Final[dict[str, SliderSpec]] = {spec.path: spec for spec in SLIDERS}
ROAD_SLIDERS: Final[dict[RoadKind, tuple[str, ...]]] = {
    "bump": ("bump.height_m", "bump.length_m"),
    "pothole": ("pothole.depth_m", "pothole.length_m"),
    "step": ("step.height_m", "step.rise_length_m"),
    "sine": ("sine.amplitude_m", "sine.wavelength_m"),
    "random": (),
}
"""The sliders shown for each road."""
FULL_CAR_SLIDERS: Final[tuple[str, ...]] = tuple(
    spec.path for spec in SLIDERS if spec.path.startswith("full.")
)
"""The sliders shown only with the full car."""
