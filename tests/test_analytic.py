"""The quasi-steady sinking model against its hand-worked limits."""

import numpy as np
import pytest

from sph_dem.analytic import quasi_steady_sinking

RHO_B, RHO_F, G = 2120.0, 1000.0, 9.81
SIDE = 0.02
CUBE = dict(rho_b=RHO_B, rho_f=RHO_F, height=SIDE, volume=SIDE ** 3,
            area=SIDE ** 2, g=G)


def test_a_submerged_body_without_drag_falls_at_its_reduced_gravity():
    # Surface far above: V_s = V, so dv/dt = (rho_b - rho_f) g /
    # (rho_b + C_m rho_f) = 1120 * 9.81 / 2820 = 3.8962 m/s^2.
    t = np.array([0.0, 0.05, 0.1])
    y = quasi_steady_sinking(t, y0=0.0, surface=1.0, drag=0.0,
                             added_mass=0.7, **CUBE)
    a = (RHO_B - RHO_F) * G / (RHO_B + 0.7 * RHO_F)
    assert abs(a - 3.8962) < 1e-4
    np.testing.assert_allclose(y, -0.5 * a * t ** 2, rtol=1e-6, atol=1e-12)


def test_a_submerged_body_reaches_its_terminal_speed():
    # 1120 * 9.81 * 8e-6 = 0.5 * 1000 * 1.05 * 4e-4 * v^2: v = 0.6470 m/s.
    t = np.array([2.0, 2.1])
    y = quasi_steady_sinking(t, y0=0.0, surface=10.0, **CUBE)
    v_terminal = np.sqrt((RHO_B - RHO_F) * G * SIDE ** 3 /
                         (0.5 * RHO_F * 1.05 * SIDE ** 2))
    assert abs(v_terminal - 0.6470) < 1e-4
    assert abs((y[0] - y[1]) / 0.1 - v_terminal) < 1e-4


def test_a_body_in_air_falls_freely_and_stops_at_its_resting_height():
    # Centre more than half a height above the surface: V_s = 0 and no
    # drag, so it falls at g.
    t = np.array([0.01, 0.02, 5.0])
    y = quasi_steady_sinking(t, y0=1.0, surface=0.0, y_stop=0.9, **CUBE)
    np.testing.assert_allclose(y[:2], 1.0 - 0.5 * G * t[:2] ** 2,
                               rtol=1e-9)
    assert y[2] == 0.9


def test_the_cube_released_on_the_surface_lands_as_a_drag_balance_says():
    # Wu et al.'s cube with the steady coefficients: it lands (centre at
    # 10 mm + 2 spacings of 3.33 mm) at about 0.265 s, a tenth of a second
    # before the experiment.
    t = np.linspace(0.0, 0.4, 4001)
    y = quasi_steady_sinking(t, y0=0.13, surface=0.13, y_stop=0.0167,
                             **CUBE)
    t_land = t[np.argmax(y <= 0.0167)]
    assert t_land == pytest.approx(0.265, abs=1e-3)
    assert np.all(np.diff(y) <= 0.0)
