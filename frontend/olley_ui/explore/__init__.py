"""The Explore tab: a sweep of two of the car's parameters, drawn as a carpet of comfort against
road holding.

- :mod:`~olley_ui.explore.inputs`: what the tab sweeps (two parameters with their ranges, the
  road, the speed, the travel limit) and the ``POST /half-car/sweep`` requests made of it;
- :mod:`~olley_ui.explore.carpet`: the API's answer as a carpet (lines of constant value, the
  Pareto front, the current design, the optimum) and its uPlot drawing;
- :mod:`~olley_ui.explore.panel`: the tab's widgets and the words they show;
- :mod:`~olley_ui.explore.runs`: the tab's sweeps at run time (started, polled as a background
  job, cancelled when stale) and the :class:`~olley_ui.explore.runs.Explorer` that wires the
  widgets to them.
"""
