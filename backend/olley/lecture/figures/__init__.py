"""The lecture's figures, each drawn from the physics core's own functions.

Every figure is a :class:`LectureFigure`: its title, a short note, the textbook or standard figure
it reproduces, the lecture slide it belongs to, and a function that computes the data with
:mod:`olley.physics` and draws it on a matplotlib :class:`~matplotlib.figure.Figure` (no pyplot,
so no backend is chosen and nothing needs a display). :data:`FIGURES` lists them in the order of
the lecture.

Nothing here re-derives the physics: the numbers are the core's, this module only samples,
labels and plots them (and converts units for the axes: mm, kN/m, km/h).

References
----------
Lecture MECA0525 "Comfort and road holding" (after J.Y. Wong, *Theory of Ground Vehicles*, and
T.D. Gillespie, *Fundamentals of Vehicle Dynamics*), in its order: road profile, wheels and tires,
human response to vibrations, quarter car, pitch and bounce, Olley's rules, wheelbase filtering.

Modules
-------
common        the figure and table types, the figure size and the drawing helpers
road          figures 1–2: the ISO 8608 classes and a synthesised road
tires         figures 3–4: tire radial force harmonics and critical speeds
human         figures 5–8: Janeway, the ISO 2631-1 weightings and 1978 boundaries, absorbed power
quarter_car   figures 9–13: transmissibilities and parameter studies
pitch_bounce  figures 14–16: mode shapes, the bump response, wheelbase filtering
catalogue     :data:`FIGURES`, the list in the lecture's order
"""

from olley.lecture.figures.catalogue import (
    FIGURES,
)
from olley.lecture.figures.common import (
    FIGURE_DPI,
    FIGURE_WIDTH_IN,
    Cell,
    ColumnValues,
    LectureFigure,
    Table,
    new_figure,
)
from olley.lecture.figures.human import (
    absorbed_power,
    iso2631_1978,
    janeway,
    weightings,
)
from olley.lecture.figures.pitch_bounce import (
    BUMP,
    LIGHT_DAMPING,
    US_SPEED_M_S,
    WHEELBASE_SPEED_M_S,
    bump_response,
    pitch_bounce_mode_shapes,
    wheelbase_filtering,
)
from olley.lecture.figures.quarter_car import (
    QC_GRID_HZ,
    SDOF_DAMPING_RATIOS,
    quarter_car_transmissibility,
    sdof_transmissibility,
    study_damping,
    study_stiffness,
    study_unsprung_mass,
)
from olley.lecture.figures.road import (
    PROFILE_CLASS,
    PROFILE_SEED,
    road_psd_classes,
    synthesised_profile,
)
from olley.lecture.figures.tires import (
    FREE_RUNOUT_M,
    HARMONICS,
    IMBALANCE_KG_M,
    ROLLING_RADIUS_M,
    TIRE_RATE_N_PER_M,
    TIRE_SPEED_M_S,
    critical_speeds,
    tire_harmonics,
)

__all__ = [
    "BUMP",
    "FIGURES",
    "FIGURE_DPI",
    "FIGURE_WIDTH_IN",
    "FREE_RUNOUT_M",
    "HARMONICS",
    "IMBALANCE_KG_M",
    "LIGHT_DAMPING",
    "PROFILE_CLASS",
    "PROFILE_SEED",
    "QC_GRID_HZ",
    "ROLLING_RADIUS_M",
    "SDOF_DAMPING_RATIOS",
    "TIRE_RATE_N_PER_M",
    "TIRE_SPEED_M_S",
    "US_SPEED_M_S",
    "WHEELBASE_SPEED_M_S",
    "Cell",
    "ColumnValues",
    "LectureFigure",
    "Table",
    "absorbed_power",
    "bump_response",
    "critical_speeds",
    "iso2631_1978",
    "janeway",
    "new_figure",
    "pitch_bounce_mode_shapes",
    "quarter_car_transmissibility",
    "road_psd_classes",
    "sdof_transmissibility",
    "study_damping",
    "study_stiffness",
    "study_unsprung_mass",
    "synthesised_profile",
    "tire_harmonics",
    "weightings",
    "wheelbase_filtering",
]
