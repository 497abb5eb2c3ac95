"""The lecture's figures in its order, each with its title, note, source and slide."""

from __future__ import annotations

from olley.lecture.figures.common import LectureFigure
from olley.lecture.figures.human import absorbed_power, iso2631_1978, janeway, weightings
from olley.lecture.figures.pitch_bounce import (
    bump_response,
    pitch_bounce_mode_shapes,
    wheelbase_filtering,
)
from olley.lecture.figures.quarter_car import (
    quarter_car_transmissibility,
    sdof_transmissibility,
    study_damping,
    study_stiffness,
    study_unsprung_mass,
)
from olley.lecture.figures.road import road_psd_classes, synthesised_profile
from olley.lecture.figures.tires import critical_speeds, tire_harmonics

FIGURES: tuple[LectureFigure, ...] = (
    LectureFigure(
        "road_psd_iso8608",
        "Road profile: PSD of the ISO 8608 classes",
        "The displacement PSD of the eight ISO 8608 road classes, Gd(n) = Gd(n0)·(n/n0)^−2 with "
        "n0 = 0.1 cycle/m; each class is four times rougher than the one before.",
        "ISO 8608:2016",
        "Road profile (S(n) = G n^−p)",
        road_psd_classes,
    ),
    LectureFigure(
        "road_profile_class_c",
        "Road profile: a synthesised class-C road",
        "A 200 m road of class C synthesised from its PSD with random phases (seed 8608, the same "
        "road on every run); the class is found back from the samples' own PSD.",
        "ISO 8608:2016",
        "Road profile (recreate a road profile on which one drives)",
        synthesised_profile,
    ),
    LectureFigure(
        "tire_radial_force_harmonics",
        "Wheels and tires: radial force harmonics",
        "The radial force variation of a tire with 0.5 mm free runout, falling 30 % per order, "
        "and an imbalance force at 100 km/h; order k excites at k times the wheel rotation.",
        "Gillespie Fig. 5.6",
        "Tire / wheel assembly: radial forces",
        tire_harmonics,
    ),
    LectureFigure(
        "tire_critical_speeds",
        "Wheels and tires: critical speeds",
        "The excitation frequency of each harmonic grows with speed; where it meets the wheel hop "
        "(or body) frequency of the lecture's quarter car, that speed is critical.",
        "Gillespie Fig. 5.6 (harmonics of the rotation)",
        "Tire / wheel assembly: eccentricity, ovality, higher orders",
        critical_speeds,
    ),
    LectureFigure(
        "janeway_limits",
        "Human response: Janeway comfort criterion",
        "The largest comfortable amplitude of a vertical sinusoid: a jerk limit from 1 to 6 Hz, an "
        "acceleration limit from 6 to 20 Hz and a velocity limit from 20 to 60 Hz.",
        "SAE J6a (Janeway); Wong Fig. 7.1",
        "Ride simulator tests: Janeway comfort criterion",
        janeway,
    ),
    LectureFigure(
        "iso2631_weightings",
        "Human response: ISO 2631-1 frequency weightings Wk and Wd",
        "The weightings applied to a seat acceleration before its r.m.s. is taken: Wk (vertical) "
        "favours 4–12.5 Hz, Wd (horizontal) the frequencies below 2 Hz.",
        "ISO 2631-1:1997 Annex A",
        "Human response to vibrations: ISO 2631",
        weightings,
    ),
    LectureFigure(
        "iso2631_1978_boundaries",
        "Human response: ISO 2631 fatigue-decreased proficiency boundaries",
        "The older ISO 2631 boundaries for vertical vibration, lowest at 4–8 Hz, for exposures "
        "from 1 min to 24 h; the exposure limit is twice and reduced comfort 1/3.15 of them.",
        "ISO 2631:1978; Wong Fig. 7.2(a)",
        "Human response to vibrations: ISO 2631 limits",
        iso2631_1978,
    ),
    LectureFigure(
        "absorbed_power_weighting",
        "Human response: absorbed power",
        "The power a seated person absorbs per squared r.m.s. vertical acceleration, most around "
        "4–5 Hz, and the acceleration that reaches the 6 W tolerance at each frequency.",
        "Pradko & Lee (1966), SAE 660139",
        "Human response to vibrations: absorbed power (6 W tolerance)",
        absorbed_power,
    ),
    LectureFigure(
        "sdof_transmissibility",
        "Single dof: transmissibility ratio",
        "The ratio of the mass's amplitude to the base's: resonance at r = 1, every curve through "
        "1 at r = √2, and above √2 an isolation that improves with less damping.",
        "Wong Fig. 7.8",
        "Quarter car model (Wong Fig 7.8)",
        sdof_transmissibility,
    ),
    LectureFigure(
        "quarter_car_transmissibility",
        "Quarter car: transmissibility of the sprung and unsprung masses",
        "Body and wheel responses of the lecture's quarter car to a sinusoidal road, with the body "
        "and wheel-hop resonances, undamped and with a damper of ζ = 0.3.",
        "Wong §7.2 (Fig. 7.6 model)",
        "Quarter car: transmissibility ratios",
        quarter_car_transmissibility,
    ),
    LectureFigure(
        "study_unsprung_mass",
        "Two-dof model: effect of the unsprung mass",
        "A lighter unsprung mass lowers body transmissibility, suspension travel and dynamic tire "
        "load below wheel hop, with a small penalty above it.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the non suspended mass",
        study_unsprung_mass,
    ),
    LectureFigure(
        "study_stiffness",
        "Two-dof model: effect of the suspension stiffness",
        "A softer spring (k_tr/k_s high) isolates the body between the two resonances; a stiffer "
        "one holds the road better around wheel hop.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the suspension stiffness",
        study_stiffness,
    ),
    LectureFigure(
        "study_damping",
        "Two-dof model: effect of the suspension damping",
        "More damping tames both resonances and the suspension travel but transmits more between "
        "them: the compromise is ζ between 0.2 and 0.4.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the suspension damping",
        study_damping,
    ),
    LectureFigure(
        "pitch_bounce_modes",
        "Pitch and bounce: mode shapes and oscillation centres",
        "The exercise car's two coupled modes: in the lower, bounce-like one the body turns about "
        "a point behind the rear axle, in the higher, pitch-like one about a point between the "
        "axles.",
        "Wong Fig. 7.19",
        "Pitch and bounce: oscillation center, exercise",
        pitch_bounce_mode_shapes,
    ),
    LectureFigure(
        "bump_response_half_car",
        "Olley: a vehicle passing over a road bump",
        "The body above each axle after a bump at 55 mph: the rear, with the higher ride "
        "frequency, catches up with the front, and the body then bounces more than it pitches.",
        "Gillespie Fig. 5.35",
        "Olley's rules: oscillations of a vehicle passing over a road bump",
        bump_response,
    ),
    LectureFigure(
        "wheelbase_filtering",
        "Wheelbase filtering",
        "The rear wheels see the front's road L/V later: at λ = L/k the road excites only bounce, "
        "at λ = 2L/(2k+1) only pitch.",
        "Gillespie Fig. 5.29",
        "Wheelbase filtering (Δt = L/V)",
        wheelbase_filtering,
    ),
)
"""Every figure, in the order of the lecture."""
