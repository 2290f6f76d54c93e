"""Short physical runs of the fluid examples, bad input, and the watchdog."""

import glob
import os

import numpy as np
import pytest

from sph_dem.analysis import read_results
from sph_dem.analytic import poiseuille_series
from sph_dem.geometry import ball_volume, block, box_walls

from conftest import load_example


def test_poiseuille_series_limits():
    y = np.linspace(0.0, 1.0, 11)
    assert np.abs(poiseuille_series(y, 0.0, 1e-5, 0.01, 1.0)).max() < 1e-9
    steady = 1e-5 / (2 * 0.01) * y * (1 - y)
    np.testing.assert_allclose(poiseuille_series(y, 1e4, 1e-5, 0.01, 1.0),
                               steady, atol=1e-15)
    # At t = 10 s, mid-channel, by hand: the steady 1.25e-4 m/s less the
    # first two modes (k = 1, 3) of 4 F L^2 / (nu pi^3 k^3) sin(k pi / 2)
    # exp(-k^2 pi^2 nu t / L^2); the others add less than 1e-16.
    decay = np.exp(-np.pi ** 2 * 0.01 * 10.0)
    mid = 1.25e-4 - 4e-5 / (0.01 * np.pi ** 3) * (decay - decay ** 9 / 27)
    assert mid == pytest.approx(7.6919e-5, rel=1e-4)
    assert poiseuille_series([0.5], 10.0, 1e-5, 0.01, 1.0)[0] == \
        pytest.approx(mid, rel=1e-10)


def test_block_and_walls_tile_space():
    dx = 0.1
    fluid = block(dx, (0.0, 0.0), (1.0, 0.5))
    walls = box_walls(dx, (0.0, 0.0), (1.0, 0.8), 3, ('-x', '+x', '-y'))
    assert fluid[0].size == 50
    assert fluid[0].min() == pytest.approx(0.05)
    # 3 layers under 16 columns, 3 layers beside 8 rows on each side.
    assert walls[0].size == 3 * 16 + 2 * 3 * 8
    pts = {(round(x, 6), round(y, 6)) for x, y in zip(*walls)}
    assert len(pts) == walls[0].size
    assert not pts & {(round(x, 6), round(y, 6)) for x, y in zip(*fluid)}
    walls3d = box_walls(dx, (0, 0, 0), (0.5, 0.5, 0.5), 3,
                        ('-x', '+x', '-y', '+y', '-z'))
    assert walls3d[0].size == 11 * 11 * 8 - 5 * 5 * 5
    for face in ('-xy', '-', '+z'):     # '+z' in 2D
        with pytest.raises(ValueError, match='is not a face of a 2D box; '
                           'use -x, \\+x, -y, \\+y'):
            box_walls(dx, (0.0, 0.0), (1.0, 0.8), 3, (face,))
    with pytest.raises(ValueError, match="not the string '-y'"):
        box_walls(dx, (0.0, 0.0), (1.0, 0.8), 3, '-y')


@pytest.mark.parametrize('example, cls, args, word', [
    ('poiseuille', 'Poiseuille', ['--dx', '-0.1'], '--dx'),
    ('poiseuille', 'Poiseuille', ['--dx', '0'], '--dx'),
    ('poiseuille', 'Poiseuille', ['--nu', '-0.01'], '--nu'),
    ('poiseuille', 'Poiseuille', ['--dx', '0.013'],
     'not whole multiples of dx'),
    ('poiseuille', 'Poiseuille', ['--kernel', 'Gaussian'], 'kernel'),
    # The quintic spline reaches 3 h = 7.5 dx at --hdx 2.5: 9 spacings.
    ('poiseuille', 'Poiseuille', ['--hdx', '2.5', '--nx', '7'],
     '--nx must be at least 9'),
    ('hydrostatic_tank', 'HydrostaticTank',
     ['--height', '2', '--tank-height', '1'], 'fluid block'),
    ('hydrostatic_tank', 'HydrostaticTank', ['--alpha', '-1'], 'alpha'),
])
def test_bad_input_is_a_clear_value_error(run_example, example, cls, args,
                                          word):
    with pytest.raises(ValueError, match=word):
        run_example(example, cls, *args)


def test_ball_volume_is_the_disk_area_in_2d():
    assert ball_volume(0.5, 2) == pytest.approx(np.pi / 4, rel=1e-15)
    assert ball_volume(0.5, 3) == pytest.approx(np.pi / 6, rel=1e-15)
    np.testing.assert_allclose(ball_volume(np.array([1.0, 2.0]), 3),
                               [4.18879020479, 33.5103216383], rtol=1e-11)


def test_an_example_that_is_not_there_is_named():
    with pytest.raises(FileNotFoundError, match="no example 'poiseuile'"):
        load_example('poiseuile')
    assert load_example('poiseuille').__name__ == 'poiseuille'


@pytest.mark.slow
def test_poiseuille_short_run_matches_series(run_example):
    app = run_example('poiseuille', 'Poiseuille', '--dx', '0.05', '--tf', '5')
    res = read_results(app.output_dir)
    assert res['n_steps'] == 160
    assert res['n_particles'] == 12 * 20 + 2 * 3 * 12
    assert res['errors']['linf_rel_t5'] < 0.01     # measured 0.0034
    curve = res['curves']['u_vs_y_t5']
    centre = np.interp(0.5, curve['y'], curve['u_sph'])
    assert centre == pytest.approx(
        poiseuille_series([0.5], 5.0, 1e-5, 0.01, 1.0)[0], rel=0.03)
    assert os.path.exists(os.path.join(app.output_dir, 'u_vs_y.png'))
    assert glob.glob(os.path.join(app.output_dir, '*.hdf5'))


@pytest.mark.slow
def test_hydrostatic_tank_coarse(run_example):
    app = run_example('hydrostatic_tank', 'HydrostaticTank', '--dx', '0.1',
                      '--tf', '1.5')
    errors = read_results(app.output_dir)['errors']
    assert errors['bottom_pressure_rel'] < 0.01    # measured 0.0063
    assert errors['spurious_speed_rel'] < 0.005
    assert errors['surface_drift_rel'] < 0.004     # measured 0.0017


@pytest.mark.slow
def test_unstable_run_stops_and_keeps_outputs(tmp_path):
    app = load_example('hydrostatic_tank').HydrostaticTank()
    out = str(tmp_path / 'unstable')
    with pytest.raises(SystemExit, match='run stopped'):
        app.run(['-q', '-d', out, '--dx', '0.1', '--tf', '1.0',
                 '--timestep', '0.02'])
    res = read_results(out)
    assert res['status'] == 'unstable'
    assert 'hydrostatic' in res['case'] and res['message']
    assert res['run_time_s'] > 0.0       # the time spent before the stop
    assert len(glob.glob(os.path.join(out, '*.hdf5'))) >= 2


def test_watchdog_catches_nan_and_escape():
    from pysph.base.utils import get_particle_array
    from sph_dem.validation import SimulationUnstable, Watchdog
    pa = get_particle_array(name='fluid', x=[0.1, 0.2], y=[0.1, 0.1])
    dog = Watchdog({'fluid': ((0.0, 0.0), (1.0, 1.0))})
    dog.check([pa], 0.0)
    pa.u[1] = np.nan
    with pytest.raises(SimulationUnstable, match="non-finite values of 'u'"):
        dog.check([pa], 0.5)
    pa.u[1] = 0.0
    pa.y[0] = -0.01
    with pytest.raises(SimulationUnstable, match='left the domain along y'):
        dog.check([pa], 0.5)
