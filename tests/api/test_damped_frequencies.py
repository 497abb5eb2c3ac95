"""``modes[].damped_frequency_hz`` is Im(λ)/2π of each eigenvalue, beside |λ|/2π.

The reference is the eigenvalues of a state matrix written here from the equations of motion
(Wong Fig 7.6 for the quarter car, the lecture's half car with z − l_f θ at the front), by
``numpy.linalg.eigvals``: nothing of Olley's core is used.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from olley_shared.schemas.half_car import LECTURE_HALF_CAR

from tests.api.conftest import post_ok

QUARTER = {"sprung_mass_kg": 400.0, "unsprung_mass_kg": 40.0, "spring_rate_n_per_m": 2e4,
           "tire_rate_n_per_m": 2e5, "damping_n_s_per_m": 1500.0}  # fmt: skip


def _state(m: np.ndarray, c: np.ndarray, k: np.ndarray) -> np.ndarray:
    n = len(m)
    inverse = np.linalg.inv(m)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-inverse @ k, -inverse @ c]])


def _pairs(a: np.ndarray) -> list[tuple[float, float]]:
    """(|λ|/2π, Im λ/2π) of each oscillating pair, by |λ|."""
    lam = [x for x in np.linalg.eigvals(a) if x.imag > 0]
    return sorted((abs(x) / (2 * math.pi), x.imag / (2 * math.pi)) for x in lam)


def test_quarter_car_damped_frequencies_are_the_eigenvalues_imaginary_parts(client: Any) -> None:
    names = ("sprung_mass_kg", "unsprung_mass_kg", "spring_rate_n_per_m", "tire_rate_n_per_m",
             "damping_n_s_per_m")  # fmt: skip
    ms, mu, ks, kt, c = (QUARTER[k] for k in names)
    a = _state(
        np.diag([ms, mu]), np.array([[c, -c], [-c, c]]), np.array([[ks, -ks], [-ks, ks + kt]])
    )
    modes = post_ok(client, "/api/v1/quarter-car/modes", QUARTER)["modes"]
    for mode, (natural, damped) in zip(modes, _pairs(a), strict=True):
        assert mode["natural_frequency_hz"] == pytest.approx(natural, rel=1e-9)
        assert mode["damped_frequency_hz"] == pytest.approx(damped, rel=1e-9)
        assert mode["damped_frequency_hz"] < mode["natural_frequency_hz"]


def _half_car_state(v: dict[str, Any]) -> np.ndarray:
    lf, lr, m = v["front_axle_to_cg_m"], v["rear_axle_to_cg_m"], v["sprung_mass_kg"]
    iy = m * v["pitch_radius_of_gyration_m"] ** 2
    f, r = v["front"], v["rear"]
    # coordinates (z, θ, z_uf, z_ur); front deflection z − l_f θ − z_uf, rear z + l_r θ − z_ur
    arms = np.array([[1.0, -lf, -1.0, 0.0], [1.0, lr, 0.0, -1.0]])
    k = arms.T @ np.diag([f["spring_rate_n_per_m"], r["spring_rate_n_per_m"]]) @ arms
    c = arms.T @ np.diag([f["damping_n_s_per_m"], r["damping_n_s_per_m"]]) @ arms
    k[2, 2] += f["tire_rate_n_per_m"]
    k[3, 3] += r["tire_rate_n_per_m"]
    c[2, 2] += f["tire_damping_n_s_per_m"]
    c[3, 3] += r["tire_damping_n_s_per_m"]
    return _state(np.diag([m, iy, f["unsprung_mass_kg"], r["unsprung_mass_kg"]]), c, k)


def test_half_car_damped_frequencies_are_the_eigenvalues_imaginary_parts(client: Any) -> None:
    modes = post_ok(client, "/api/v1/half-car/modes", LECTURE_HALF_CAR)["modes"]
    got = sorted((m["natural_frequency_hz"], m["damped_frequency_hz"]) for m in modes)
    for (natural, damped), (ref_natural, ref_damped) in zip(
        got, _pairs(_half_car_state(LECTURE_HALF_CAR)), strict=True
    ):
        assert natural == pytest.approx(ref_natural, rel=1e-9)
        assert damped == pytest.approx(ref_damped, rel=1e-9)


def test_an_overdamped_mode_has_no_damped_frequency(client: Any) -> None:
    heavy = {**QUARTER, "damping_n_s_per_m": 60_000.0}  # ζ of the body mode well above 1
    modes = post_ok(client, "/api/v1/quarter-car/modes", heavy)["modes"]
    overdamped = [m for m in modes if m["damping_ratio"] >= 1.0]
    assert overdamped and all(m["damped_frequency_hz"] == 0.0 for m in overdamped)


def test_the_full_car_modes_carry_it_too(client: Any) -> None:
    from olley_shared.schemas.full_car import LECTURE_FULL_CAR

    for mode in post_ok(client, "/api/v1/full-car/modes", LECTURE_FULL_CAR)["modes"]:
        zeta = mode["damping_ratio"]
        expected = mode["natural_frequency_hz"] * math.sqrt(max(0.0, 1 - zeta**2))
        assert math.isclose(mode["damped_frequency_hz"], expected, rel_tol=1e-12)
