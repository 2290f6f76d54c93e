"""Stirrer kinematics: the paddle's strokes end where they should, with
finite accelerations; the impeller spins up smoothly."""

import numpy as np
import pytest

from sph_dem.stirrers import (PaddleMotion, RotatingImpeller, smooth_ramp,
                              stirrer_power)


def _integrate(motion, t_end, dt=1e-4):
    t = np.arange(0.0, t_end, dt)
    v = np.array([motion(s)[0][0] for s in t])
    return t, v, np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) *
                                                   dt)])


def test_paddle_reverses_at_the_ends_of_its_stroke():
    m = PaddleMotion(speed=3.0, x_start=0.33, x_end=2.97, start=1.0,
                     ramp=0.2)
    t, v, x = _integrate(m, 1.0 + 3 * m.stroke_time)
    assert np.all(v[t < 1.0] == 0.0)
    assert np.abs(v).max() == pytest.approx(3.0)
    # Out to the far end, back, and out again.
    end_1 = np.searchsorted(t, 1.0 + m.stroke_time)
    end_2 = np.searchsorted(t, 1.0 + 2 * m.stroke_time)
    assert x[end_1] == pytest.approx(2.64, abs=1e-3)
    assert x[end_2] == pytest.approx(0.0, abs=1e-3)
    assert x.max() <= 2.64 + 1e-3 and x.min() >= -1e-9
    # The acceleration stays finite: at most 1.5 speed / ramp.
    a = np.diff(v) / np.diff(t)
    assert np.abs(a).max() <= 1.5 * 3.0 / 0.2 * 1.01


def test_paddle_refuses_a_stroke_too_short_for_its_ramps():
    with pytest.raises(ValueError, match='stroke'):
        PaddleMotion(speed=5.0, x_start=0.0, x_end=0.5, ramp=0.2)


def test_impeller_spins_up_smoothly():
    m = RotatingImpeller(rate=4.0, start=0.5, ramp=1.0)
    assert m(0.4)[1] == (0.0, 0.0, 0.0)
    assert m(1.0)[1][2] == pytest.approx(4.0 * smooth_ramp(0.5))
    assert m(2.0)[1][2] == 4.0
    assert m(2.0)[0] == (0.0, 0.0, 0.0)


def test_stirrer_power():
    # The fluid pushes back with -10 N on a paddle moving at +2 m/s: 20 W in.
    assert stirrer_power([-10.0, 0, 0], [0, 0, -1.0], [2.0, 0, 0],
                         [0, 0, 3.0]) == pytest.approx(23.0)
