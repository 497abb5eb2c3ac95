"""Every car as the engine's model: masses, linear springs and dampers, corners and tires
(Wong §7.2 and Fig 7.3; lecture slides "Quarter car model" and "Pitch and bounce").

A car is one :class:`CarSpec`: M q̈ = −K q − C q̇ + Σ_c m_c S_c g_c + Σ_t F_t e_t with K and C
the linear parts without the tires (and C without the linear damping of a corner whose damper
is a curve), g_c each corner's extension row, m_c how many identical corners it stands for. The
half car's axles are axle totals, each two corners of its block (m = 2); the full car's corners
are single wheels (m = 1). :func:`stack` lays N designs side by side for the compiled loop.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from olley.physics.full_car.model import FullCar, full_car_matrices, static_corner_loads_n
from olley.physics.half_car.model import HalfCar, half_car_matrices, static_axle_loads_n
from olley.physics.nonlinear.elements import Nonlinear, stop_rate_bound_n_per_m
from olley.physics.nonlinear.engine import BatchModel
from olley.physics.quarter_car import QuarterCar, static_tire_load_n

FloatArray = NDArray[np.float64]

LINEAR_CORNER = Nonlinear(tire_lift_off=False)
"""A corner without damper curve, stops or lift-off: the linear one."""


@dataclass(frozen=True)
class CarSpec:
    """One design of a car for the engine (n coordinates, c corners, a tire per corner).

    Attributes
    ----------
    mass : ndarray, shape (n,)
        The diagonal of M [kg, kg·m²].
    stiffness, damping : ndarray, shape (n, n)
        K and C without the tires, C without the linear damping of the corners with a curve.
    extension : ndarray, shape (c, n)
        g_c, each corner's extension x_c = g_c·q (at the wheel) [m].
    multiplicity : ndarray, shape (c,)
        m_c.
    corners : tuple of Nonlinear
        Each corner's block (:data:`LINEAR_CORNER` for a linear one).
    tire_coordinate : ndarray of int, shape (c,)
        The wheel coordinate of each corner's tire.
    tire_rate_n_per_m, tire_damping_n_s_per_m, static_load_n : ndarray, shape (c,)
        k_t, c_t and W of each tire (axle totals for the half car).
    """

    mass: FloatArray
    stiffness: FloatArray
    damping: FloatArray
    extension: FloatArray
    multiplicity: FloatArray
    corners: tuple[Nonlinear, ...]
    tire_coordinate: NDArray[np.int64]
    tire_rate_n_per_m: FloatArray
    tire_damping_n_s_per_m: FloatArray
    static_load_n: FloatArray


def _without_tires_and_curves(
    stiffness: FloatArray,
    damping: FloatArray,
    extension: FloatArray,
    corner_damping: FloatArray,
    corners: Sequence[Nonlinear],
    tire_coordinate: NDArray[np.int64],
    tire_rate: FloatArray,
    tire_damping: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """K and C less the tires (the engine adds them, held at −W) and less c g gᵀ of each corner
    whose damper is a curve (the engine adds the curve)."""
    k, c = stiffness.copy(), damping.copy()
    for t, u in enumerate(tire_coordinate):
        k[u, u] -= tire_rate[t]
        c[u, u] -= tire_damping[t]
    for g, value, corner in zip(extension, corner_damping, corners, strict=True):
        if corner.damper is not None:
            c -= value * np.outer(g, g)
    return k, c


def quarter_car_spec(car: QuarterCar, corner: Nonlinear) -> CarSpec:
    """The quarter car: q = (z_s, z_u), x = z_s − z_u, the tire on z_u."""
    unit = np.array([[1.0, -1.0], [-1.0, 1.0]])
    damping = 0.0 if corner.damper is not None else car.damping_n_s_per_m
    return CarSpec(
        mass=np.array([car.sprung_mass_kg, car.unsprung_mass_kg]),
        stiffness=car.spring_rate_n_per_m * unit,
        damping=damping * unit,
        extension=np.array([[1.0, -1.0]]),
        multiplicity=np.ones(1),
        corners=(corner,),
        tire_coordinate=np.array([1], np.int64),
        tire_rate_n_per_m=np.array([car.tire_rate_n_per_m]),
        tire_damping_n_s_per_m=np.array([car.tire_damping_n_s_per_m]),
        static_load_n=np.array([static_tire_load_n(car)]),
    )


def half_car_spec(car: HalfCar, front: Nonlinear, rear: Nonlinear) -> CarSpec:
    """The half car: q = (z, θ, z_wf, z_wr), x_f = z − l_f θ − z_wf, x_r = z + l_r θ − z_wr,
    each axle two corners of its block (its values axle totals)."""
    mats = half_car_matrices(car)
    extension = np.array(
        [[1.0, -car.front_axle_to_cg_m, -1.0, 0.0], [1.0, car.rear_axle_to_cg_m, 0.0, -1.0]]
    )
    tires = np.array([2, 3], np.int64)
    kt = np.array([car.front.tire_rate_n_per_m, car.rear.tire_rate_n_per_m])
    ct = np.array([car.front.tire_damping_n_s_per_m, car.rear.tire_damping_n_s_per_m])
    k, c = _without_tires_and_curves(
        mats.stiffness, mats.damping, extension,
        np.array([car.front.damping_n_s_per_m, car.rear.damping_n_s_per_m]), (front, rear),
        tires, kt, ct,
    )  # fmt: skip
    return CarSpec(
        mass=np.diag(mats.mass).copy(),
        stiffness=k,
        damping=c,
        extension=extension,
        multiplicity=np.full(2, 2.0),
        corners=(front, rear),
        tire_coordinate=tires,
        tire_rate_n_per_m=kt,
        tire_damping_n_s_per_m=ct,
        static_load_n=np.array(static_axle_loads_n(car)),
    )


def full_car_spec(car: FullCar, front: Nonlinear, rear: Nonlinear) -> CarSpec:
    """The full car: q = (z, θ, φ, four wheels), each corner's extension the row of the
    deflection matrix S, the anti-roll bars in K; the front block on both front corners."""
    mats = full_car_matrices(car)
    tires = np.arange(3, 7, dtype=np.int64)
    axles = [axle for _, _, axle, _ in car.corners()]
    kt = np.array([a.tire_rate_n_per_m for a in axles])
    ct = np.array([a.tire_damping_n_s_per_m for a in axles])
    corners = (front, front, rear, rear)
    k, c = _without_tires_and_curves(
        mats.stiffness, mats.damping, mats.deflection,
        np.array([a.damping_n_s_per_m for a in axles]), corners, tires, kt, ct,
    )  # fmt: skip
    return CarSpec(
        mass=np.diag(mats.mass).copy(),
        stiffness=k,
        damping=c,
        extension=mats.deflection.copy(),
        multiplicity=np.ones(4),
        corners=corners,
        tire_coordinate=tires,
        tire_rate_n_per_m=kt,
        tire_damping_n_s_per_m=ct,
        static_load_n=np.asarray(static_corner_loads_n(car), dtype=np.float64),
    )


def stack(specs: Sequence[CarSpec]) -> BatchModel:
    """N designs of one car's structure, side by side (damper tables padded with their last
    point)."""
    first = specs[0]
    tables = [
        [b.damper.table() if b.damper is not None else ((), ()) for b in s.corners] for s in specs
    ]
    points = max(2, max(len(v) for design in tables for v, _ in design))
    shape = (len(specs), len(first.corners))
    table_v, table_f = np.zeros((*shape, points)), np.zeros((*shape, points))
    table_n = np.zeros(shape, np.int64)
    for i, design in enumerate(tables):
        for c, (v, f) in enumerate(design):
            if v:
                table_v[i, c, : len(v)], table_v[i, c, len(v) :] = v, v[-1]
                table_f[i, c, : len(f)], table_f[i, c, len(f) :] = f, f[-1]
                table_n[i, c] = len(v)

    def per_corner(value: Callable[[Nonlinear], float]) -> FloatArray:
        return np.array([[value(b) for b in s.corners] for s in specs], dtype=np.float64)

    return BatchModel(
        inverse_mass=np.array([1.0 / s.mass for s in specs]),
        stiffness=np.array([s.stiffness for s in specs]),
        damping=np.array([s.damping for s in specs]),
        extension=np.array([s.extension for s in specs]),
        multiplicity=np.array([s.multiplicity for s in specs]),
        motion_ratio=per_corner(lambda b: b.motion_ratio),
        table_velocity_m_s=table_v,
        table_force_n=table_f,
        table_points=table_n,
        bump_gap_m=per_corner(lambda b: math.inf if b.bump_stop is None else b.bump_stop.gap_m),
        bump_rate_n_per_m=per_corner(
            lambda b: 0.0 if b.bump_stop is None else b.bump_stop.rate_n_per_m
        ),
        bump_cubic_n_per_m3=per_corner(
            lambda b: 0.0 if b.bump_stop is None else b.bump_stop.cubic_rate_n_per_m3
        ),
        rebound_gap_m=per_corner(
            lambda b: math.inf if b.rebound_stop is None else b.rebound_stop.gap_m
        ),
        rebound_rate_n_per_m=per_corner(
            lambda b: 0.0 if b.rebound_stop is None else b.rebound_stop.rate_n_per_m
        ),
        tire_coordinate=first.tire_coordinate,
        tire_rate_n_per_m=np.array([s.tire_rate_n_per_m for s in specs]),
        tire_damping_n_s_per_m=np.array([s.tire_damping_n_s_per_m for s in specs]),
        static_load_n=np.array([s.static_load_n for s in specs]),
        lift_off=np.array([[b.tire_lift_off for b in s.corners] for s in specs]),
        stop_rate_bound_n_per_m=per_corner(
            lambda b: max(
                stop_rate_bound_n_per_m(b.bump_stop), stop_rate_bound_n_per_m(b.rebound_stop)
            )
        ),
    )
