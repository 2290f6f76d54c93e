"""The observed order of convergence from three resolutions; the standard
error of a time mean."""

import numpy as np
import pytest

from sph_dem.analysis import observed_order, read_csv, time_mean_error

SPACINGS = (1 / 4, 1 / 5, 1 / 6)   # dx / D at D/dx = 4, 5, 6


def test_three_second_order_solutions_give_order_two_and_the_limit():
    # f = 3 + 0.5 h^2: 3.03125, 3.02, 3.0138889; the refinement ratios
    # (1.25, 1.2) differ, so p is not log((f1 - f2) / (f2 - f3)) / log(r).
    values = [3 + 0.5 * h ** 2 for h in SPACINGS]
    assert abs(values[0] - 3.03125) < 1e-12
    p, limit = observed_order(SPACINGS, values)
    assert abs(p - 2.0) < 1e-8
    assert abs(limit - 3.0) < 1e-10


def test_first_order_solutions_decreasing_towards_the_limit():
    # f = 1 - 2 h: 0.5, 0.6, 0.6667.
    p, limit = observed_order(SPACINGS, [1 - 2 * h for h in SPACINGS])
    assert abs(p - 1.0) < 1e-8
    assert abs(limit - 1.0) < 1e-10


def test_oscillating_or_diverging_solutions_have_no_order():
    # Oscillating: the differences change sign. Diverging: they grow
    # (0.1 then 0.2), while any p > 0 makes them shrink.
    for values in ([1.0, 1.2, 1.1], [1.0, 1.1, 1.3]):
        p, limit = observed_order(SPACINGS, values)
        assert np.isnan(p) and np.isnan(limit)


def autoregressive(phi, n, rng):
    """x_k = phi x_(k-1) + e_k, unit normal e_k, started stationary: its
    mean's standard error is sqrt((1 + phi) / (1 - phi) / (1 - phi^2) / n)
    for large n."""
    from scipy.signal import lfilter
    e = rng.standard_normal(n)
    e[0] /= np.sqrt(1 - phi ** 2)
    return lfilter([1.0], [1.0, -phi], e)


def test_time_mean_error_of_correlated_and_uncorrelated_series():
    """The standard error of a time mean: the exact value for a long
    first-order autoregressive series (phi = 0.8, tau = 4.5 samples), the
    spread of the means of 400 short ones (1,000 samples), s / sqrt(N) for
    white noise, and 16 % low at T = 22 tau (100 samples)."""
    rng = np.random.default_rng(1)
    phi = 0.8

    def exact(n):
        return np.sqrt((1 + phi) / (1 - phi) / (1 - phi ** 2) / n)
    n = 200_000
    assert time_mean_error(autoregressive(phi, n, rng)) == \
        pytest.approx(exact(n), rel=0.03)
    runs = [autoregressive(phi, 1000, rng) for _ in range(400)]
    estimated = np.mean([time_mean_error(x) for x in runs])
    spread = np.std([x.mean() for x in runs])
    assert estimated == pytest.approx(spread, rel=0.08)
    assert estimated == pytest.approx(exact(1000), rel=0.04)
    short = np.mean([time_mean_error(autoregressive(phi, 100, rng))
                     for _ in range(400)])
    assert 0.78 < short / exact(100) < 0.9
    white = rng.standard_normal(n)
    assert time_mean_error(white) == pytest.approx(
        np.std(white) / np.sqrt(n), rel=0.03)
    assert time_mean_error(np.ones(5)) == 0.0
    assert np.isnan(time_mean_error([1.0, 2.0]))


def test_reference_csv_is_read_in_its_order_or_sorted_by_x(tmp_path):
    path = tmp_path / 'curve.csv'
    path.write_text('0.2,5\n0.1,4\n0.3,6\n')
    x, y = read_csv(str(path))
    assert list(x) == [0.2, 0.1, 0.3] and list(y) == [5, 4, 6]
    x, y = read_csv(str(path), sort=True)
    assert list(x) == [0.1, 0.2, 0.3] and list(y) == [4, 5, 6]


def test_impeller_flow_of_a_hand_built_output(tmp_path):
    """One output of an impeller turning at 2 rad/s about (1, 1): fluid
    turning rigidly at 1.5 rad/s inside the blades' circle (r < 0.5) and a
    particle at r = 0.6 moving at 1 m/s across its radius outside it;
    dummy particles at r = 0.2 and 0.45 pushed back by 10 N and 4 N across
    the blade (torques x' f_y = 0.2 x -10 = -2 and 0.45 x -4 = -1.8 N m);
    disks whose centres lie 0.7 and 1.3 m from the shaft. A ghost copy
    (``tag`` 1) of each kind, a fluid particle, a dummy particle and a disk
    0.1 m from the shaft, must not count."""
    from pysph.base.utils import get_particle_array
    from pysph.solver.utils import dump

    from sph_dem.analysis import impeller_flow

    r = np.array([0.1, 0.3, 0.4, 0.6, 0.2])
    x, y = 1.0 + r, np.ones(5)
    v = np.where(r < 0.5, 1.5 * r, 1.0)
    fluid = get_particle_array(name='fluid', x=x, y=y, v=v, m=np.full(5, 2.0))
    fluid.tag[4] = 1
    stirrer = get_particle_array(name='stirrer', x=[1.2, 1.45, 1.35],
                                 y=[1.0, 1.0, 1.0], fx=[0.0, 0.0, 0.0],
                                 fy=[-10.0, -4.0, 50.0])
    stirrer.tag[2] = 1
    body = get_particle_array(name='stirrer_body', x=[1.0], y=[1.0])
    body.add_property('wz')
    body.wz[0] = 2.0
    disks = get_particle_array(name='disk_bodies', x=[1.7, 1.0, 1.1],
                               y=[1.0, 2.3, 1.0])
    disks.tag[2] = 1
    dump(str(tmp_path / 'tank_00000.hdf5'), [fluid, stirrer, body, disks],
         dict(t=3.0, dt=1e-4, count=0), detailed_output=True,
         only_real=False)
    out = impeller_flow(str(tmp_path), 'tank', 0.5, (0.0, 0.3, 0.5))
    assert out['t'] == [3.0] and out['omega'] == [2.0]
    assert out['fluid_rate_inside'] == pytest.approx([1.5])
    # L = sum m r v = 2 x 1.5 (0.01 + 0.09 + 0.16) inside, + 2 x 0.6 x 1.
    assert out['fluid_L'] == pytest.approx([1.98])
    assert out['nearest_disk_r'] == pytest.approx([0.7])
    assert out['T_fluid_0-0.3m'] == pytest.approx([-2.0])
    assert out['T_fluid_0.3-0.5m'] == pytest.approx([-1.8])
