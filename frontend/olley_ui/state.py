"""The setup's names that ``benchmarks/bench_load.py`` and ``benchmarks/bench_report.py`` import
from one place (``from olley_ui import state as st``).

The package itself imports them from where they live: the setup from :mod:`olley_ui.setup`, the
report request and its sections from :mod:`olley_ui.report_request`.
"""

from olley_ui.report_request import LATER_SECTIONS, SLIDER_SECTIONS, report_request
from olley_ui.setup import Setup, set_value

__all__ = ["LATER_SECTIONS", "SLIDER_SECTIONS", "Setup", "report_request", "set_value"]
