"""Unit tests of the 1D Reynolds solver (pigfem.lubrication.reynolds)."""

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.lubrication.reynolds import couette_poiseuille_flux, reynolds_pressure, slider_pressure

L, H0, H1, U, ETA = 1.0, 1e-3, 2e-3, 5.0, 1e-3


def _slider_error(solver, x):
    h = H1 - (H1 - H0) * x / L
    ref = slider_pressure(x, L, H0, H1, U, ETA)
    return np.max(np.abs(solver(x, h, ETA, U, 0.0, 0.0) - ref)) / ref.max()


def test_slider_second_order_on_random_nonuniform_mesh():
    rng = np.random.default_rng(1)
    errs = []
    ns = (40, 80, 160, 320)
    for n in ns:
        # a rough mesh (random spacing up to 3:1): the midpoint flux stays second order
        dx = rng.uniform(1.0, 3.0, n - 1)
        x = np.concatenate(([0.0], np.cumsum(dx))) / dx.sum() * L
        errs.append(_slider_error(reynolds_pressure, x))
    p = -np.polyfit(np.log(ns), np.log(errs), 1)[0]
    assert p > 1.8
    assert errs[-1] < 2e-5


def test_uniform_film_gives_linear_pressure_and_constant_flux():
    x = np.sort(np.random.default_rng(2).uniform(0.0, 1e-3, 50))
    h = np.full_like(x, 2e-6)
    p = reynolds_pressure(x, h, ETA, -3.0, 1e5, 0.0)
    lin = 1e5 * (x[-1] - x) / (x[-1] - x[0])
    np.testing.assert_allclose(p, lin, rtol=0, atol=1e-6)
    q = couette_poiseuille_flux(h[:-1], np.diff(p) / np.diff(x), ETA, -3.0)
    np.testing.assert_allclose(q, q[0], rtol=1e-10)


def test_reversing_the_surface_speed_flips_the_pressure():
    x = np.linspace(0, L, 60)
    h = H1 - (H1 - H0) * x / L
    np.testing.assert_allclose(
        reynolds_pressure(x, h, ETA, -U, 0, 0), -reynolds_pressure(x, h, ETA, U, 0, 0), atol=1e-9
    )


@pytest.mark.parametrize(
    "x, h",
    [
        (np.array([0.0, 1.0, 0.5]), np.ones(3)),  # not increasing
        (np.linspace(0, 1, 4), np.array([1.0, 0.0, 1.0, 1.0])),  # h = 0
        (np.linspace(0, 1, 4), np.ones(3)),  # shapes differ
        (np.linspace(0, 1, 2), np.ones(2)),  # too short
    ],
)
def test_bad_grid_raises_input_error(x, h):
    with pytest.raises(InputError):
        reynolds_pressure(x, h, ETA, U, 0.0, 0.0)


def test_bad_viscosity_and_slider_inputs():
    x = np.linspace(0, 1, 5)
    with pytest.raises(InputError):
        reynolds_pressure(x, np.ones(5), 0.0, U, 0.0, 0.0)
    with pytest.raises(InputError):
        slider_pressure(x, 1.0, -1e-3, 2e-3, U, ETA)
