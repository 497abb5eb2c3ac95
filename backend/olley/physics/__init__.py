"""Olley's physics core: the lecture MECA0525 "Comfort and road holding".

Plain numpy/scipy. Nothing here imports fastapi, starlette, pydantic, viser,
httpx or uvicorn (``tests/physics/test_core_imports.py`` enforces it), so a
notebook or a script can use the core directly.

Modules
-------
constants           physical constants (standard gravity)
grid                frequency grids shared by every curve
sdof                single-dof natural frequency, damping ratio, transmissibility
quarter_car         2-dof quarter car: modes, frequency responses, parameter studies
pitch_bounce        2-dof pitch-bounce model (Wong Fig 7.7), oscillation centres
olley_rules         Olley's four rules, and the ride frequencies behind rule 1
wheelbase           wheelbase filtering (Gillespie Fig 5.29)
peaks               the maxima of frequency-response curves, refined on the model
half_car            4-dof half car: modes, frequency responses with the wheelbase delay
                    (package: model, equivalents, modes, frequency response)
roads               deterministic road inputs (bump, pothole, step, sine, samples)
simulation          exact time-domain response of the half and full car over the continuous road
                    (package: entry points, engine, stepping, road inputs, extremes)
road_psd            road PSDs, ISO 8608 classes, profile synthesis and classification
tire_nonuniformity  imbalance, radial force harmonics from runout, critical speeds
comfort             Janeway, ISO 2631-1 Wk/Wd, a_w, VDV, ISO 2631 (1978), absorbed power
                    (package: weightings, record evaluation, third-octave bands, limits)
spectral            exact band integrals of rational spectra (pole–residue form), batched
full_car            7-dof full car: roll from springs, tracks and anti-roll bars; modes, responses
                    (package: model, modes, frequency response, random road on two tracks)
random_response     quarter and half car on a road PSD, one or many designs; ride-limiting speed
                    (package: per model, the ride-limiting speed, the band integrals)
nonlinear           the nonlinear corner (damper curves, stops, motion ratio, tire lift-off) and
                    its batched RK4 engine (package: elements, engine, the quarter car)
sweeps              design grids, the comfort–road-holding Pareto front, the best design, optimum
"""
